"""Episode metrics and the per-tick cost that defines "better".

All metrics are computed at the 1 kHz control rate from the true plant traces.
The per-tick cost is the environment's reward with the sign flipped::

    cost_t = w_v*rho((e_v/v_ref)^2) + w_F*rho((viol/delta)^2) + w_a*|da|^2
    rho(q) = q/(1 + q/K)          (bounded, the default; K = term_bound = 25)
    rho(q) = q                    (bounded=False: the unbounded quadratic)

rho is quadratic near the band (rho(1) = 0.96) and saturates at K far from it,
so the per-tick cost is at most ``(w_v + w_F)*K + 8*w_a`` (|da|^2 <= 8), 50.08 with
the defaults: no handful of episodes decides an average.

with e_v = xd_dot - x2 (against the operator's original command),
viol = max(0, |F_L - F_Ld| - delta), v_ref = max(0.1*|nominal command|, v_ref_floor),
and da the change of the scheduler's action in [-1, 1]^2 since the previous
decision. ``delta`` in the denominator is floored at ``delta_floor`` = 770 N, the
load-force sensor's static error bound (A_L * 2e5 Pa): the cost stays finite when
F_Ld = 0, and a band narrower than what the sensor can resolve does not dominate it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from .formulas import band_half_width, band_violation, floored_half_width

METRIC_NAMES = ("velocity_rmse_mm_s", "velocity_rmse_adjusted_mm_s", "force_violation_rms_kN",
                "force_violation_peak_kN", "time_out_of_band_frac", "valve_rms_V", "cost")


@dataclass(frozen=True)
class RewardWeights:
    """Weights and shape of the per-tick cost (see the module docstring)."""

    # -, the three weights; bounded so that a step's reward stays finite (ours)
    w_v: float = field(default=1.0, metadata={"ge": 0.0, "le": 1e6})  # velocity-error weight
    w_F: float = field(default=1.0, metadata={"ge": 0.0, "le": 1e6})  # band-violation weight
    w_a: float = field(default=0.01, metadata={"ge": 0.0, "le": 1e6})  # action-change weight
    v_ref_frac: float = field(default=0.1, metadata={"gt": 0.0})  # -, v_ref = frac*|nominal cmd|
    v_ref_floor: float = field(default=1e-3, metadata={"gt": 0.0})  # m/s, floor of v_ref
    # N, floor of delta in viol/delta: the load-force sensor's static error bound,
    # A_L * 2e5 Pa = 770 N (docs/model.md "Parameters"). A narrower band cannot be enforced on measurements.
    delta_floor: float = field(default=770.0, metadata={"gt": 0.0})
    # -, saturate each cost term at term_bound (rho above); False: the unbounded quadratic
    bounded: bool = field(default=True, metadata={"type": bool})
    term_bound: float = field(default=25.0, metadata={"gt": 0.0})  # -, K of rho (ours)

    @property
    def saturation(self) -> float:
        """K of :func:`saturate`, 0 for the unbounded quadratic."""
        return self.term_bound if self.bounded else 0.0

    def tick_cost_bound(self) -> float:
        """Upper bound of the per-tick cost (inf when unbounded)."""
        if not self.bounded:
            return float("inf")
        return (self.w_v + self.w_F) * self.term_bound + 8.0 * self.w_a

    def __post_init__(self) -> None:
        from .params import validate_fields

        validate_fields(self)


#: The ``reward`` argument of the environment: bounded (saturated) or quadratic cost terms.
REWARD_FORMS = ("bounded", "quadratic")


def band_excess(force: np.ndarray, force_nominal: np.ndarray, delta_frac: float) -> np.ndarray:
    """viol = max(0, |F_L - F_Ld| - delta), N, with delta = delta_frac*|F_Ld|."""
    return band_violation(force, force_nominal,
                          band_half_width(delta_frac, force_nominal))


def saturate(q: np.ndarray | float, bound: float) -> np.ndarray | float:
    """rho(q) = q/(1 + q/K) for K = ``bound`` > 0, q itself for K = 0 (see the module doc)."""
    if bound > 0.0:
        return q / (1.0 + q / bound)
    return q


def cost_terms(traces: Mapping[str, np.ndarray], delta_frac: float, v_ref: float,
               weights: RewardWeights, action_change_sq: np.ndarray | float = 0.0
               ) -> dict[str, np.ndarray]:
    """Per-tick cost components: ``velocity``, ``force``, ``action`` and their sum ``total``."""
    e_v = traces["velocity_command"] - traces["velocity"]
    viol = band_excess(traces["load_force"], traces["load_force_nominal"], delta_frac)
    delta = floored_half_width(delta_frac, traces["load_force_nominal"], weights.delta_floor)
    c_v = weights.w_v * saturate((e_v / v_ref) ** 2, weights.saturation)
    c_f = weights.w_F * saturate((viol / delta) ** 2, weights.saturation)
    c_a = weights.w_a * np.broadcast_to(np.asarray(action_change_sq, dtype=float), np.shape(c_v))
    return {"velocity": np.asarray(c_v), "force": np.asarray(c_f), "action": c_a,
            "total": np.asarray(c_v + c_f + c_a)}


def reference_velocity(nominal_command: float, weights: RewardWeights) -> float:
    """v_ref = max(v_ref_frac*|nominal command|, v_ref_floor), m/s."""
    return max(weights.v_ref_frac * abs(nominal_command), weights.v_ref_floor)


def episode_metrics(traces: Mapping[str, np.ndarray], delta_frac: float, v_ref: float,
                    weights: RewardWeights | None = None,
                    action_change_sq: np.ndarray | float = 0.0,
                    t_start: float = 0.0) -> dict[str, float]:
    """Episode metrics over the ticks with ``t >= t_start`` (default: the whole episode)."""
    weights = weights or RewardWeights()
    keep = traces["t"] >= t_start - 1e-12
    tr = {k: np.asarray(v)[keep] for k, v in traces.items() if np.ndim(v) == 1}
    if not np.any(keep):
        raise ValueError(f"no samples at or after t_start = {t_start} s")
    if np.ndim(action_change_sq):
        action_change_sq = np.asarray(action_change_sq)[keep]
    e_v = tr["velocity_command"] - tr["velocity"]
    e_adj = tr["velocity_adjusted"] - tr["velocity"]
    viol = band_excess(tr["load_force"], tr["load_force_nominal"], delta_frac)
    cost = cost_terms(tr, delta_frac, v_ref, weights, action_change_sq)["total"]
    sums = {"n": float(e_v.size), "ev2": float(np.sum(e_v**2)), "eadj2": float(np.sum(e_adj**2)),
            "viol2": float(np.sum(viol**2)), "viol_max": float(np.max(viol)),
            "n_out": float(np.sum(viol > 0.0)), "u2": float(np.sum(tr["valve"] ** 2))}
    return metrics_from_sums(sums, float(np.mean(cost)))


def metrics_from_sums(sums: Mapping[str, float], cost: float) -> dict[str, float]:
    """The episode metrics from per-tick sums: the one definition of the metrics.

    ``sums`` holds ``n`` (ticks), ``ev2``, ``eadj2`` and ``viol2`` (sums of the squared
    velocity error, adjusted-velocity error and band violation), ``viol_max``, ``n_out``
    (ticks out of the band) and ``u2`` (sum of the squared valve command); the compiled
    kernel accumulates the same sums (``hydro_env._kernel.score_ticks``). ``cost`` is
    the mean per-tick cost.
    """
    n = max(sums["n"], 1.0)
    return {
        "velocity_rmse_mm_s": 1e3 * math.sqrt(sums["ev2"] / n),
        "velocity_rmse_adjusted_mm_s": 1e3 * math.sqrt(sums["eadj2"] / n),
        "force_violation_rms_kN": 1e-3 * math.sqrt(sums["viol2"] / n),
        "force_violation_peak_kN": 1e-3 * sums["viol_max"],
        "time_out_of_band_frac": sums["n_out"] / n,
        "valve_rms_V": math.sqrt(sums["u2"] / n),
        "cost": cost,
    }
