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


@_jit
def load_force(A_L, PL, Pt):  # noqa: ANN001, ANN201
    """F_L = A_L*(PL - Pt), N: the load cylinder's force on the drive, the load piston's
    other side vented to tank (docs/model.md, the plant); at PL = Pt there is none."""
    return A_L * (PL - Pt)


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
