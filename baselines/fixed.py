"""Constant impedance schedulers: ``FixedImpedance`` and the grid-searched ``best_fixed``."""

from __future__ import annotations

from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.config import EnvConfig
from hydro_env.params import ImpedanceParams


class FixedImpedance:
    """A constant (m_c, b_c), as a policy with SB3's ``predict`` shape.

    Args:
        m_c: impedance mass, N*s^2/m, within the action range.
        b_c: impedance damping, N*s/m, within the action range.
        impedance: the ranges of ``configs/impedance.yaml``.
        action_range: the environment's action range (``"wide"``, the default of
            ``HydroImpedance-v2``, ``"paper"`` for Table 5, or an ``ActionMap``).

    Raises:
        ValueError: for a value outside the range, which no action could represent.
    """

    def __init__(self, m_c: float, b_c: float, impedance: ImpedanceParams | None = None,
                 action_range: str | ActionMap = EnvConfig.action_range) -> None:
        for name, value in (("m_c", m_c), ("b_c", b_c)):
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating)):
                raise ValueError(f"{name} must be a number, got {value!r}")
        self.action_map = ActionMap.named(action_range, impedance)
        self.m_c, self.b_c = float(m_c), float(b_c)
        self.action = self.action_map.to_action(self.m_c, self.b_c).astype(np.float32)

    def __repr__(self) -> str:
        return f"FixedImpedance(m_c={self.m_c:g}, b_c={self.b_c:g})"

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The constant action, for one observation (13,) or a batch (n, 13)."""
        obs = np.asarray(observation)
        if obs.ndim == 1:
            return self.action.copy(), state
        return np.tile(self.action, (obs.shape[0], 1)), state
