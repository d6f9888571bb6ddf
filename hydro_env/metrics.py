"""Episode metrics and the per-tick cost that defines "better".

All metrics are computed at the 1 kHz control rate from the true plant traces.
The per-tick cost is the environment's reward with the sign flipped::

    cost_t = w_v*rho((e_v/v_ref)^2) + w_F*rho((viol/delta)^2) + w_a*|da|^2
    rho(q) = q                    (bounded=False, the default since v2; w_a = 0)
    rho(q) = q/(1 + q/K)          (bounded=True, v1's; K = term_bound = 25, w_a = 0.01)

With rho(q) = q and w_a = 0 an episode's mean cost is w_v*velocity_term +
w_F*force_term (+ the termination penalty): the weighted sum of the benchmark's two
objectives (:data:`OBJECTIVE_TERMS`), so a schedule lower on both is always cheaper.
v1's saturation bounded a tick's cost by ``(w_v + w_F)*K + 8*w_a`` (|da|^2 <= 8), 50.08,
but made a short, huge error cheap: it ranked schedules below others that were lower on
both RMS errors (tests/test_metrics.py).

with e_v = xd_dot - x2 (against the operator's original command),
viol = max(0, |F_L - F_Ld| - delta), v_ref = max(0.1*|nominal command|, v_ref_floor),
and da the change of the scheduler's action in [-1, 1]^2 since the previous
decision. ``delta`` in the denominator is floored at ``delta_floor`` = 770 N, the
load-force sensor's static error bound (A_L * 2e5 Pa): the cost stays finite when
F_Ld = 0, and a band narrower than what the sensor can resolve does not dominate it.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from .formulas import band_half_width, band_violation, floored_half_width

METRIC_NAMES = ("velocity_rmse_mm_s", "velocity_rmse_adjusted_mm_s", "force_violation_rms_kN",
                "force_violation_peak_kN", "time_out_of_band_frac", "valve_rms_V", "total_cost",
                "constraint_cost", "constraint_rate", "velocity_term", "force_term",
                "action_term", "penalty_term")
#: The metrics the cost is a weighted sum of, each a mean per step without its weight
#: (:func:`cost_at`): total_cost = w_v*velocity_term + w_F*force_term + w_a*action_term +
#: penalty_term.
TERM_NAMES = ("velocity_term", "force_term", "action_term", "penalty_term")
#: The benchmark's two objectives, both lower-is-better: per episode the cost's unweighted
#: velocity and force terms (in v2 the mean squared normalized velocity error (e_v/v_ref)^2
#: and band violation (viol/delta)^2), over a set of episodes their means. So a set's cost
#: at any preference is the weighted sum of its objectives, and a schedule cheaper than
#: another at some preference is not worse on both. They are shown as normalized RMS
#: (:data:`OBJECTIVE_NAMES`), the square roots of those means, in multiples of v_ref and
#: delta (docs/benchmark.md "The cost").
OBJECTIVE_TERMS = ("velocity_term", "force_term")
#: The objectives as shown: the normalized RMS velocity error and band violation.
OBJECTIVE_NAMES = ("velocity_nrms", "force_nrms")

#: Budgets of the constraint, in constraint cost per 1000 steps (the metric
#: ``constraint_rate``): an episode satisfies budget b when the sum of its steps'
#: ``info["cost"]`` is at most b * steps / 1000. 25 is Safety-Gym's 25 per 1000 steps
#: (there a step's cost is 0 or 1, here (viol/delta)^2 >= 0: 25 per 1000 steps is a
#: mean of 0.025, a band violation of 0.16 delta RMS); 250 is a loose budget (0.5 delta
#: RMS). docs/benchmark.md "Constraint" explains the choice.
CONSTRAINT_BUDGETS = (25.0, 250.0)


def budget_column(budget: float) -> str:
    """The name of the fraction of episodes within ``budget``: ``within_budget_25``."""
    return f"within_budget_{budget:g}"


def within_budget(metrics: Mapping[str, float], budget: float) -> bool:
    """Whether an episode's constraint cost is within ``budget`` per 1000 steps."""
    return bool(metrics["constraint_rate"] <= budget)


@dataclass(frozen=True)
class RewardWeights:
    """Weights and shape of the per-tick cost (see the module docstring)."""

    # -, the three weights; bounded so that a step's reward stays finite (ours)
    w_v: float = field(default=1.0, metadata={"ge": 0.0, "le": 1e6})  # velocity-error weight
    w_F: float = field(default=1.0, metadata={"ge": 0.0, "le": 1e6})  # band-violation weight
    # action-change weight: 0 from v2 on, so that the episode cost is the weighted sum of the
    # two objectives alone (docs/benchmark.md "The cost"); v1 had 0.01 (V1_DEFAULTS)
    w_a: float = field(default=0.0, metadata={"ge": 0.0, "le": 1e6})
    v_ref_frac: float = field(default=0.1, metadata={"gt": 0.0})  # -, v_ref = frac*|nominal cmd|
    v_ref_floor: float = field(default=1e-3, metadata={"gt": 0.0})  # m/s, floor of v_ref
    # N, floor of delta in viol/delta: the load-force sensor's static error bound,
    # A_L * 2e5 Pa = 770 N (docs/model.md "Parameters"). A narrower band cannot be enforced on measurements.
    delta_floor: float = field(default=770.0, metadata={"gt": 0.0})
    # -, saturate each cost term at term_bound (rho above, v1); False: the quadratic (v2)
    bounded: bool = field(default=False, metadata={"type": bool})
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
                    t_start: float = 0.0, ticks_per_step: int = 1) -> dict[str, float]:
    """Episode metrics over the ticks with ``t >= t_start`` (default: the whole episode).

    ``ticks_per_step``: 1 kHz ticks per scheduler decision (1 for a scheduler acting at
    every tick, as ``run_scenario``'s), which counts the steps of ``constraint_cost``.
    """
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
    # the constraint: the force term without its weight (info["cost"] of each step)
    delta = floored_half_width(delta_frac, tr["load_force_nominal"], weights.delta_floor)
    constraint = float(np.sum(saturate((viol / delta) ** 2, weights.saturation))) / ticks_per_step
    sums = {"n": float(e_v.size), "ev2": float(np.sum(e_v**2)), "eadj2": float(np.sum(e_adj**2)),
            "viol2": float(np.sum(viol**2)), "viol_max": float(np.max(viol)),
            "n_out": float(np.sum(viol > 0.0)), "u2": float(np.sum(tr["valve"] ** 2)),
            "steps": e_v.size / ticks_per_step, "constraint": constraint,
            "velocity_term": float(np.sum(saturate((e_v / v_ref) ** 2, weights.saturation)))
            / ticks_per_step,
            "action_term": float(np.sum(np.broadcast_to(action_change_sq, e_v.shape))),
            "penalty": 0.0}
    return metrics_from_sums(sums, float(np.mean(cost)))


def metrics_from_sums(sums: Mapping[str, float], cost: float) -> dict[str, float]:
    """The episode metrics from per-tick sums: the one definition of the metrics.

    ``sums`` holds ``n`` (ticks), ``ev2``, ``eadj2`` and ``viol2`` (sums of the squared
    velocity error, adjusted-velocity error and band violation), ``viol_max``, ``n_out``
    (ticks out of the band), ``u2`` (sum of the squared valve command), ``steps`` (the
    scheduler's decisions), ``constraint`` (the sum over the steps of each step's
    constraint cost ``info["cost"]``, the mean over its ticks of rho((viol/delta)^2)),
    ``velocity_term`` (the same of rho((e_v/v_ref)^2)), ``action_term`` (the sum of the
    squared action changes) and ``penalty`` (the termination penalty paid); the
    compiled kernel accumulates the same sums (``hydro_env._kernel.score_ticks`` and
    ``_report``). ``cost`` is the mean per-tick cost (``total_cost``).

    ``constraint_cost`` is the episode's constraint cost as Safety-Gymnasium sums it (the
    sum of ``info["cost"]``); ``constraint_rate`` is the same per 1000 steps, the unit of
    the constraint budgets (:data:`CONSTRAINT_BUDGETS`), which does not depend on the
    agent's step (``info["cost"]`` is a mean over the step's ticks).
    """
    n = max(sums["n"], 1.0)
    steps = max(sums["steps"], 1.0)
    return {
        "velocity_rmse_mm_s": 1e3 * math.sqrt(sums["ev2"] / n),
        "velocity_rmse_adjusted_mm_s": 1e3 * math.sqrt(sums["eadj2"] / n),
        "force_violation_rms_kN": 1e-3 * math.sqrt(sums["viol2"] / n),
        "force_violation_peak_kN": 1e-3 * sums["viol_max"],
        "time_out_of_band_frac": sums["n_out"] / n,
        "valve_rms_V": math.sqrt(sums["u2"] / n),
        "total_cost": cost,
        "constraint_cost": sums["constraint"],
        "constraint_rate": 1000.0 * sums["constraint"] / steps,
        "velocity_term": sums["velocity_term"] / steps,
        "force_term": sums["constraint"] / steps,
        "action_term": sums["action_term"] / steps,
        "penalty_term": sums["penalty"] / steps,
    }


def objective_point(rows: Sequence[Mapping[str, Any]]) -> tuple[float, float]:
    """The two objectives of a set of episodes (their metrics), as normalized RMS:
    (sqrt(mean velocity_term), sqrt(mean force_term)) (:data:`OBJECTIVE_TERMS`)."""
    if not rows:
        raise ValueError("no episodes")
    return tuple(math.sqrt(max(float(np.mean([r[t] for r in rows])), 0.0))  # type: ignore[return-value]
                 for t in OBJECTIVE_TERMS)


def weights_of(preference: float) -> tuple[float, float]:
    """(w_v, w_F) of a preference lambda in [0, 1]: (2(1 - lambda), 2 lambda); 0.5 gives
    the default weights (1, 1), and w_v + w_F = 2 at every preference."""
    return 2.0 * (1.0 - preference), 2.0 * preference


def preference_of(w_v: float, w_F: float) -> float:
    """The preference lambda = w_F/(w_v + w_F) of two weights (0.5 where both are 0)."""
    total = w_v + w_F
    return 0.5 if total <= 0.0 else w_F / total


def cost_at(metrics: Mapping[str, Any], preference: float, w_a: float = RewardWeights.w_a
            ) -> Any:
    """An episode's total cost under another preference lambda (:func:`weights_of`):
    w_v*velocity_term + w_F*force_term + w_a*action_term + penalty_term. The episode itself
    does not depend on the weights, so one run gives its cost at every preference. The
    terms may be arrays (a grid run's, one per episode and grid point): so is the cost."""
    w_v, w_F = weights_of(preference)
    return (w_v * metrics["velocity_term"] + w_F * metrics["force_term"]
            + w_a * metrics["action_term"] + metrics["penalty_term"])
