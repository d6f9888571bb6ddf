"""The map between the agent's action in [-1, 1]^2 and the impedance (m_c, b_c).

Two ranges ship (``action_range`` of the environment):

- ``"wide"`` (the default of ``HydroImpedance-v2``): log-scaled in both m_c and b_c,
  ``m_c = m_lo * (m_hi/m_lo)**((a0 + 1)/2)``, over ``configs/impedance.yaml``'s
  ``wide_*`` bounds. It reaches far below the paper's box, down past the damping at
  which the impedance loop oscillates.
- ``"paper"``: the paper's Table 5 box, linear as Eqs. 25-26,
  ``m_c = m_c_min + (a0 + 1)/2 * (m_c_max - m_c_min)``.

:meth:`ActionMap.to_impedance` is the exact formula of the compiled step
(``hydro_env._kernel.scale_action``), and :meth:`ActionMap.to_action` its
inverse, so a scheduler that wants a given (m_c, b_c), such as the paper's fuzzy
table, emits the action that gives it in either range.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .params import ImpedanceParams

#: The named action ranges of the environment.
ACTION_RANGES = ("wide", "paper")


def _wide(name: str) -> tuple[float, float]:
    """The wide range of ``name`` ("m_c" or "b_c"), from ``configs/impedance.yaml``."""
    imp = ImpedanceParams.default()
    return getattr(imp, f"wide_{name}_min"), getattr(imp, f"wide_{name}_max")


@dataclass(frozen=True)
class ActionMap:
    """An action range: ``kind`` ("log" or "linear") over ``m_c`` and ``b_c`` intervals.
    ``ActionMap()`` is the environment's default, the wide log-scaled range.

    Args:
        kind: "log" (log-scaled) or "linear" (Eqs. 25-26).
        m_c: (low, high) impedance mass, N*s^2/m (default: the wide range's).
        b_c: (low, high) impedance damping, N*s/m (default: the wide range's).
    """

    kind: str = "log"
    m_c: tuple[float, float] = field(default_factory=lambda: _wide("m_c"))
    b_c: tuple[float, float] = field(default_factory=lambda: _wide("b_c"))

    def __post_init__(self) -> None:
        if self.kind not in ("log", "linear"):
            raise ValueError(f"ActionMap.kind must be 'log' or 'linear', got {self.kind!r}")
        for name in ("m_c", "b_c"):
            pair = getattr(self, name)
            if (not isinstance(pair, (tuple, list)) or len(pair) != 2
                    or not all(isinstance(v, (int, float, np.integer, np.floating))
                               and not isinstance(v, bool) for v in pair)):
                raise TypeError(f"ActionMap.{name} must be a (low, high) pair of numbers, "
                                f"got {pair!r}")
            object.__setattr__(self, name, (float(pair[0]), float(pair[1])))
        for name, (lo, hi) in (("m_c", self.m_c), ("b_c", self.b_c)):
            if not (math.isfinite(lo) and math.isfinite(hi) and 0.0 < lo < hi):
                raise ValueError(f"ActionMap.{name} must be an interval 0 < low < high, "
                                 f"got {(lo, hi)}")

    @staticmethod
    def named(name: str | ActionMap, impedance: ImpedanceParams | None = None) -> ActionMap:
        """The action range ``"wide"`` or ``"paper"`` (an ``ActionMap`` passes through)."""
        if isinstance(name, ActionMap):
            return name
        imp = impedance or ImpedanceParams.default()
        if name == "wide":
            return ActionMap("log", (imp.wide_m_c_min, imp.wide_m_c_max),
                             (imp.wide_b_c_min, imp.wide_b_c_max))  # ActionMap() for the default
        if name == "paper":
            return ActionMap("linear", (imp.m_c_min, imp.m_c_max), (imp.b_c_min, imp.b_c_max))
        raise ValueError(f"action_range must be one of {list(ACTION_RANGES)} or an ActionMap, "
                         f"got {name!r}")

    @property
    def log(self) -> bool:
        """True for a log-scaled range."""
        return self.kind == "log"

    def to_impedance(self, action: np.ndarray | tuple[float, float]) -> tuple[float, float]:
        """(m_c, b_c) of one action (clipped to [-1, 1]^2, as the environment does)."""
        a0 = min(max(float(action[0]), -1.0), 1.0)
        a1 = min(max(float(action[1]), -1.0), 1.0)
        return _scale(a0, *self.m_c, self.log), _scale(a1, *self.b_c, self.log)

    def to_action(self, m_c: float, b_c: float) -> np.ndarray:
        """The action that gives (m_c, b_c); ``ValueError`` outside the range."""
        for name, value, (lo, hi) in (("m_c", m_c, self.m_c), ("b_c", b_c, self.b_c)):
            value = float(value)
            if not (math.isfinite(value) and lo * (1 - 1e-12) <= value <= hi * (1 + 1e-12)):
                raise ValueError(f"{name} = {value:g} is outside the action range "
                                 f"[{lo:g}, {hi:g}] ({self.kind})")
        return self._fractions(np.array([float(m_c)]), np.array([float(b_c)]))[0]

    def actions_of(self, m_c: np.ndarray, b_c: np.ndarray) -> np.ndarray:
        """Vectorized :meth:`to_action`, clipped to [-1, 1]^2 without checks: shape (n, 2), float32."""
        return self._fractions(np.asarray(m_c, float), np.asarray(b_c, float)).astype(np.float32)

    def _fractions(self, m_c: np.ndarray, b_c: np.ndarray) -> np.ndarray:
        """The inverse map, float64, clipped to [-1, 1]: shape (n, 2)."""
        out = np.empty(np.broadcast_shapes(m_c.shape, b_c.shape) + (2,))
        for k, (value, (lo, hi)) in enumerate(((m_c, self.m_c), (b_c, self.b_c))):
            frac = np.log(value / lo) / math.log(hi / lo) if self.log else (value - lo) / (hi - lo)
            # np.minimum/np.maximum: np.clip costs microseconds on the one-row calls of predict
            out[..., k] = np.minimum(np.maximum(2.0 * frac - 1.0, -1.0), 1.0)
        return out

    def contains(self, m_c: float, b_c: float) -> bool:
        """True if (m_c, b_c) lies in the range."""
        return (self.m_c[0] <= m_c <= self.m_c[1]) and (self.b_c[0] <= b_c <= self.b_c[1])


def _scale(a: float, lo: float, hi: float, log: bool) -> float:
    """Mirror of ``hydro_env._kernel.scale_action``: a in [-1, 1] to [lo, hi]."""
    frac = 0.5 * (a + 1.0)
    if log:
        return lo * math.exp(frac * math.log(hi / lo))
    return lo + frac * (hi - lo)
