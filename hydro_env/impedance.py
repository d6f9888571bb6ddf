"""Impedance rule m_c*ebar' + b_c*ebar = e_F (paper Eq. 21, SPEC §5), reference code.

ebar is the velocity adjustment: the adjusted command is xs_dot = xd_dot - ebar.
e_F passes a continuous soft deadband of half-width delta = delta_frac*F_Ld, so
the rule acts only when the load force leaves its allowed band F_Ld ± delta.
The rule is integrated exactly over a control tick with e_F held (zero-order
hold): its time constant m_c/b_c can be as small as 1.25e-4 s, below the tick.
"""

from __future__ import annotations

import math


def nominal_load_force(velocity_command: float, b2_nominal: float) -> float:
    """F_Ld = b2(u_l,nominal)*s_g(v)*v^2, N: the load at the commanded velocity (SPEC §5)."""
    return b2_nominal * velocity_command * velocity_command if velocity_command > 0.0 else 0.0


def soft_deadband(error: float, delta: float) -> float:
    """e - clip(e, -delta, delta): zero inside the band, continuous at its edges."""
    return error - min(max(error, -delta), delta)


def zoh_step(ebar: float, e_F: float, m_c: float, b_c: float, dt: float) -> float:
    """Exact solution of m_c*ebar' + b_c*ebar = e_F after ``dt`` with e_F held."""
    if m_c <= 0.0 or b_c <= 0.0:
        raise ValueError(f"impedance parameters must be positive, got m_c={m_c}, b_c={b_c}")
    target = e_F / b_c
    return target + (ebar - target) * math.exp(-dt * b_c / m_c)
