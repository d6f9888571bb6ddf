"""Constant impedance schedulers: ``FixedImpedance`` and the grid-searched ``best_fixed``."""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from hydro_env.params import ImpedanceParams
from hydro_env.sim import action_of


class FixedImpedance:
    """A constant (m_c, b_c), as a policy with SB3's ``predict`` shape.

    Args:
        m_c: impedance mass, N*s^2/m, within the Table 5 range [100, 1000].
        b_c: impedance damping, N*s/m, within the Table 5 range [8e5, 4e6].
        impedance: the ranges that map actions to (m_c, b_c) (``configs/impedance.yaml``).

    Raises:
        ValueError: for a value outside the range, which no action could represent.
    """

    def __init__(self, m_c: float, b_c: float, impedance: ImpedanceParams | None = None) -> None:
        imp = impedance or ImpedanceParams.default()
        for name, value, lo, hi in (("m_c", m_c, imp.m_c_min, imp.m_c_max),
                                    ("b_c", b_c, imp.b_c_min, imp.b_c_max)):
            if not (isinstance(value, (int, float)) and math.isfinite(value) and lo <= value <= hi):
                raise ValueError(f"{name} = {value!r} is outside the action range [{lo:g}, {hi:g}]")
        self.m_c, self.b_c = float(m_c), float(b_c)
        self.action = np.array(action_of(self.m_c, self.b_c, imp), dtype=np.float32)

    def __repr__(self) -> str:
        return f"FixedImpedance(m_c={self.m_c:g}, b_c={self.b_c:g})"

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The constant action, for one observation (13,) or a batch (n, 13)."""
        obs = np.asarray(observation)
        if obs.ndim == 1:
            return self.action.copy(), state
        return np.tile(self.action, (obs.shape[0], 1)), state
