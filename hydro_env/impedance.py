"""Impedance rule m_c*ebar' + b_c*ebar = e_F (paper Eq. 21), reference code.

ebar is the velocity adjustment: the adjusted command is xs_dot = xd_dot - ebar.
e_F passes a continuous soft deadband of half-width delta = delta_frac*F_Ld, so
the rule acts only when the load force leaves its allowed band F_Ld ± delta.
The rule is integrated exactly over a control tick with e_F held (zero-order
hold): its time constant m_c/b_c can be as small as 1.25e-4 s, below the tick.
"""

from __future__ import annotations

import math


def nominal_load_force(velocity_command: float, b2_nominal: float,
                       f_max: float = math.inf) -> float:
    """F_Ld = min(b2(u_l,nominal)*v^2, f_max) for v > 0, else 0, N (paper Eq. 21).

    The load the load cylinder gives at the commanded velocity with the nominal
    load command, "measured in advance": its steady state b2*v^2, capped at the
    relief force f_max = A_L*(PL_max - Pt) that the chamber can actually hold.
    """
    if velocity_command <= 0.0:
        return 0.0
    return min(b2_nominal * velocity_command * velocity_command, f_max)


def soft_deadband(error: float, delta: float) -> float:
    """e - clip(e, -delta, delta): zero inside the band, continuous at its edges."""
    return error - min(max(error, -delta), delta)


def zoh_step(ebar: float, e_F: float, m_c: float, b_c: float, dt: float) -> float:
    """Exact solution of m_c*ebar' + b_c*ebar = e_F after ``dt`` with e_F held."""
    if m_c <= 0.0 or b_c <= 0.0:
        raise ValueError(f"impedance parameters must be positive, got m_c={m_c}, b_c={b_c}")
    target = e_F / b_c
    return target + (ebar - target) * math.exp(-dt * b_c / m_c)
