"""Episode metrics (SPEC §9) and the per-tick cost that defines "better".

All metrics are computed at the 1 kHz control rate from the true plant traces.
The per-tick cost is the environment's reward with the sign flipped::

    cost_t = w_v*(e_v/v_ref)^2 + w_F*(viol/delta)^2 + w_a*|da|^2

with e_v = xd_dot - x2 (against the operator's original command),
viol = max(0, |F_L - F_Ld| - delta), v_ref = max(0.1*|nominal command|, v_ref_floor),
and da the change of the scheduler's action in [-1, 1]^2 since the previous
decision. ``delta`` in the denominator is floored at ``delta_floor`` = 770 N, the
load-force sensor's static error bound (A_L * 2e5 Pa): the cost stays finite when
F_Ld = 0, and a band narrower than what the sensor can resolve does not dominate it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

METRIC_NAMES = ("velocity_rmse_mm_s", "velocity_rmse_adjusted_mm_s", "force_violation_rms_kN",
                "force_violation_peak_kN", "time_out_of_band_frac", "valve_rms_V", "cost")


@dataclass(frozen=True)
class RewardWeights:
    """Weights of the per-tick cost (issue #3 defaults)."""

    w_v: float = field(default=1.0, metadata={"ge": 0.0})  # -, velocity-error weight
    w_F: float = field(default=1.0, metadata={"ge": 0.0})  # -, band-violation weight
    w_a: float = field(default=0.01, metadata={"ge": 0.0})  # -, action-change weight
    v_ref_frac: float = field(default=0.1, metadata={"gt": 0.0})  # -, v_ref = frac*|nominal cmd|
    v_ref_floor: float = field(default=1e-3, metadata={"gt": 0.0})  # m/s, floor of v_ref
    # N, floor of delta in viol/delta: the load-force sensor's static error bound,
    # A_L * 2e5 Pa = 770 N (SPEC §3). A narrower band cannot be enforced on measurements.
    delta_floor: float = field(default=770.0, metadata={"gt": 0.0})

    def __post_init__(self) -> None:
        from .params import _validate

        _validate(self)


def band_excess(force: np.ndarray, force_nominal: np.ndarray, delta_frac: float) -> np.ndarray:
    """viol = max(0, |F_L - F_Ld| - delta), N, with delta = delta_frac*F_Ld."""
    delta = delta_frac * np.abs(force_nominal)
    return np.maximum(0.0, np.abs(force - force_nominal) - delta)


def cost_terms(traces: Mapping[str, np.ndarray], delta_frac: float, v_ref: float,
               weights: RewardWeights, action_change_sq: np.ndarray | float = 0.0
               ) -> dict[str, np.ndarray]:
    """Per-tick cost components: ``velocity``, ``force``, ``action`` and their sum ``total``."""
    e_v = traces["velocity_command"] - traces["velocity"]
    viol = band_excess(traces["load_force"], traces["load_force_nominal"], delta_frac)
    delta = np.maximum(delta_frac * np.abs(traces["load_force_nominal"]), weights.delta_floor)
    c_v = weights.w_v * (e_v / v_ref) ** 2
    c_f = weights.w_F * (viol / delta) ** 2
    c_a = weights.w_a * np.broadcast_to(np.asarray(action_change_sq, dtype=float), c_v.shape)
    return {"velocity": c_v, "force": c_f, "action": c_a, "total": c_v + c_f + c_a}


def reference_velocity(nominal_command: float, weights: RewardWeights) -> float:
    """v_ref = max(v_ref_frac*|nominal command|, v_ref_floor), m/s."""
    return max(weights.v_ref_frac * abs(nominal_command), weights.v_ref_floor)


def episode_metrics(traces: Mapping[str, np.ndarray], delta_frac: float, v_ref: float,
                    weights: RewardWeights | None = None,
                    action_change_sq: np.ndarray | float = 0.0,
                    t_start: float = 0.0) -> dict[str, float]:
    """SPEC §9 metrics over the ticks with ``t >= t_start`` (default: the whole episode)."""
    weights = weights or RewardWeights()
    keep = traces["t"] >= t_start - 1e-12
    tr = {k: np.asarray(v)[keep] for k, v in traces.items() if np.ndim(v) == 1}
    if not np.any(keep):
        raise ValueError(f"no samples at or after t_start = {t_start} s")
    if np.ndim(action_change_sq):
        action_change_sq = np.asarray(action_change_sq)[keep]
    e_v = tr["velocity_command"] - tr["velocity"]
    e_adj = tr["velocity_adjusted"] - tr["velocity"]
    dev = np.abs(tr["load_force"] - tr["load_force_nominal"])
    delta = delta_frac * np.abs(tr["load_force_nominal"])
    viol = np.maximum(0.0, dev - delta)
    cost = cost_terms(tr, delta_frac, v_ref, weights, action_change_sq)["total"]
    return {
        "velocity_rmse_mm_s": 1e3 * float(np.sqrt(np.mean(e_v**2))),
        "velocity_rmse_adjusted_mm_s": 1e3 * float(np.sqrt(np.mean(e_adj**2))),
        "force_violation_rms_kN": 1e-3 * float(np.sqrt(np.mean(viol**2))),
        "force_violation_peak_kN": 1e-3 * float(np.max(viol)),
        "time_out_of_band_frac": float(np.mean(dev > delta)),
        "valve_rms_V": float(np.sqrt(np.mean(tr["valve"] ** 2))),
        "cost": float(np.mean(cost)),
    }
