"""The formulas that the compiled kernel and the Python code share, one home each.

Each is a numba ``@njit`` function of numbers or numpy arrays (numba compiles one
version per argument type). The kernel (:mod:`hydro_env._kernel`) calls them inside its
loops, and the plant, sensor and metric code calls them from Python, so a formula is
written once. The kernel's on-disk cache is keyed on this file's source as well
(``hydro_env._kernel.cache_key``), so that an edit here reaches the compiled loop.

The deliberate twins stay apart: :mod:`hydro_env.reference` restates the closed loop
operation by operation so that the kernel can be held to it.
"""

from __future__ import annotations

import numba as nb
import numpy as np

_jit = nb.njit(cache=True, fastmath=False, error_model="numpy")
# inlined into the kernel's loops at numba's level, so that the lanes' stage stays one
# vectorizable loop body (tests/test_kernel.py checks its vector instructions)
_inline = nb.njit(cache=True, fastmath=False, error_model="numpy", inline="always")


@_jit
def load_force(A_L, PL, Pt):  # noqa: ANN001, ANN201
    """F_L = A_L*(PL - Pt), N: the load cylinder's force on the drive, the load piston's
    other side vented to tank (docs/model.md, the plant); at PL = Pt there is none."""
    return A_L * (PL - Pt)


@_inline
def chamber_rates(x1, x2, P1, P2, flows, chambers):  # noqa: ANN001, ANN201
    """(dP1/dt, dP2/dt, dPL/dt), Pa/s: the pressure-build-up (continuity) equations of the
    drive's cap chamber (Eq. 2), its rod chamber (Eq. 3) and the load chamber, compressed as
    x1 grows (docs/model.md, the plant).

    Args:
        x1, x2: piston position, m, and velocity, m/s.
        P1, P2: cap- and rod-side pressures, Pa (their difference drives the leakage).
        flows: (Q1, Q2, QL), m^3/s: into the cap side, out of the rod side, and out of the
            load chamber through the load valve.
        chambers: (A1, A2, A_L, V01, V02, VL0, Ct, beta_e): the piston areas, m^2, the dead
            volumes at x1 = 0, m^3, the leakage coefficient, m^3/(s Pa), and the bulk
            modulus, Pa.

    The relief and anti-cavitation limits are the caller's (they differ in form between
    the plant's branches and the lanes' selects).
    """
    q1, q2, qL = flows
    A1, A2, A_L, V01, V02, VL0, Ct, beta = chambers
    V1 = V01 + A1 * x1
    V2 = V02 - A2 * x1
    VL = VL0 - A_L * x1
    leak = Ct * (P1 - P2)
    return (beta / V1 * (q1 - A1 * x2 - leak),  # Eq. 2
            beta / V2 * (-q2 + A2 * x2 + leak),  # Eq. 3
            beta / VL * (A_L * x2 - qL))


@_jit
def band_half_width(delta_frac, F_Ld):  # noqa: ANN001, ANN201
    """delta = delta_frac*|F_Ld|, N: the half-width of the allowed load-force band, the
    deadband of the impedance rule's input e_F (Eq. 21; docs/model.md, the impedance)."""
    return delta_frac * np.abs(F_Ld)


@_jit
def floored_half_width(delta_frac, F_Ld, floor):  # noqa: ANN001, ANN201
    """max(delta_frac*|F_Ld|, floor), N: the band half-width as the cost and the band
    observation divide by it, floored at the load-force sensor's static error bound
    (``RewardWeights.delta_floor``) so that a vanishing band keeps them finite."""
    return np.maximum(delta_frac * np.abs(F_Ld), floor)


@_jit
def band_violation(F_L, F_Ld, delta):  # noqa: ANN001, ANN201
    """viol = max(0, |F_L - F_Ld| - delta), N: how far the load force is outside its band."""
    return np.maximum(0.0, np.abs(F_L - F_Ld) - delta)
