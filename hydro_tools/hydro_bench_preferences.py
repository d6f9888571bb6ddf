"""``hydro-bench --preferences``: every policy at every preference of the set, and the fronts.

The preference lambda weighs an episode's two cost terms (w_v = 2(1 - lambda),
w_F = 2 lambda; ``hydro_env.metrics.weights_of``). At each lambda of
:data:`~hydro_env.benchmark.protocol.PREFERENCES` the section compares:

- each *conditioned* policy (a model trained with a ``"+preference"`` observation): run
  again with the episodes' preference set to lambda, which its observation shows;
- the references of that lambda, run again: ``best_fixed_per_preference`` (the constant
  chosen for lambda on the tuning draws, ``configs/preferences_tuning.yaml``) and
  ``oracle_const`` (each episode's best constant at lambda, in hindsight, from the
  suite's stored table ``configs/preferences_<suite>.yaml``);
- every other policy (preference-free: ``fuzzy``, plain EDOBC, constants, single-preference
  models): its episodes do not depend on lambda, so its cost at lambda comes from the
  main run's rows (``hydro_env.metrics.cost_at`` of their terms), and its front is one
  point.

Per lambda and policy: the mean cost with its 95 % bootstrap CI, the normalized score
(0 = fuzzy, 100 = oracle_const, both at lambda), the two objectives, the ratio to
``best_fixed_per_preference`` and, where lambda is *open* (oracle_const at most 0.85 x
best_fixed), the share of the gap recovered. Per policy: the hypervolume of its points
(:mod:`hydro_env.tools.fronts`) with a bootstrap CI.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from hydro_env.benchmark.protocol import OPEN_RATIO, PREFERENCES
from hydro_env.metrics import cost_at
from hydro_env.tools.fronts import HYPERVOLUME_REFERENCE, OBJECTIVES, hypervolume_ci

if TYPE_CHECKING:
    from hydro_env.agents.policies import PolicySpec

#: The per-preference references' names in the tables.
BEST_FIXED = "best_fixed_per_preference"
ORACLE = "oracle_const"
#: The preference-free policies' rows whose cost at lambda the section does not derive:
#: the main run's oracle_const is the best constant at lambda = 0.5 only.
NOT_DERIVED = ("oracle_const",)


def stored_table(suite: str) -> dict[str, Any] | None:
    """The suite's stored per-preference table (``configs/preferences_<suite>.yaml``), or
    None when the suite has none."""
    from hydro_env.baselines.preferences import table_path
    from hydro_env.yaml_files import read_yaml

    if suite not in ("test", "shift") or not table_path(suite).is_file():
        return None
    return read_yaml(table_path(suite))


def open_preferences(table: dict[str, Any]) -> dict[float, bool]:
    """Which preferences are open: by the ``test`` suite's stored table (the definition:
    oracle_const at most 0.85 x best_fixed on ``test``), whichever suite ``table`` is of."""
    test = stored_table("test") or table
    return {float(r["preference"]): bool(r["open"]) for r in test["per_preference"]}


def reference_specs(table: dict[str, Any]) -> dict[float, list[PolicySpec]]:
    """Per preference of the table: ``best_fixed_per_preference`` (a constant) and
    ``oracle_const`` (each episode's constant), as policy specs."""
    from hydro_env.agents.policies import PolicySpec
    from hydro_env.baselines.preferences import best_fixed_rows

    fixed = {float(r["preference"]): (float(r["m_c"]), float(r["b_c"])) for r in best_fixed_rows()}
    stored = {float(r["preference"]) for r in table["per_preference"]}
    missing = [p for p in PREFERENCES if float(p) not in stored or float(p) not in fixed]
    if missing:
        raise ValueError(f"the stored per-preference tables lack the preferences {missing}")
    out = {}
    for row in table["per_preference"]:
        preference = float(row["preference"])
        episodes = {(r["scenario"], int(r["seed"])): r for r in row["episodes"]}
        out[preference] = [PolicySpec(BEST_FIXED, "fixed", fixed[preference]),
                    PolicySpec(ORACLE, "oracle_const", episodes)]
    return out


def derived_rows(rows: list[dict[str, Any]], names: list[str]) -> list[dict[str, Any]]:
    """The main run's rows of preference-free policies, at every preference: the same
    episodes, with ``total_cost`` at that preference."""
    out = []
    for preference in PREFERENCES:
        for r in rows:
            if r["policy"] in names:
                out.append({**r, "preference": float(preference),
                            "total_cost": float(cost_at(r, preference))})
    return out


def _by_episode(rows: list[dict[str, Any]]) -> dict[tuple[str, float], list[dict[str, Any]]]:
    """The rows of each (policy, preference), in episode order (scenario, seed): the same
    episodes line up across policies and preferences."""
    out: dict[tuple[str, float], list[dict[str, Any]]] = {}
    for r in sorted(rows, key=lambda r: (r["scenario"], r["seed"])):
        out.setdefault((r["policy"], r["preference"]), []).append(r)
    return out


def _in_table_order(policies: Sequence[str]) -> list[str]:
    """The references of each preference first, then the run's policies."""
    return [BEST_FIXED, ORACLE, *[p for p in policies if p not in (BEST_FIXED, ORACLE)]]


def summarize_preferences(rows: list[dict[str, Any]], policies: list[str],
                          table: dict[str, Any]) -> list[dict[str, Any]]:
    """One row per preference and policy (the references first): the mean cost, the score,
    the two objectives (each with a 95 % CI), the ratio to best_fixed_per_preference, the
    gap recovered where the preference is open, and the impedance-off count."""
    from hydro_env.benchmark.protocol import impedance_off, normalized_score
    from hydro_env.benchmark.stats import bootstrap_ci, nrms_ci
    from hydro_env.metrics import OBJECTIVE_TERMS

    opened = open_preferences(table)
    runs = _by_episode(rows)
    out = []
    for preference in map(float, PREFERENCES):
        fuzzy = np.array([r["total_cost"] for r in runs[("fuzzy", preference)]])
        oracle = np.array([r["total_cost"] for r in runs[(ORACLE, preference)]])
        fixed = np.array([r["total_cost"] for r in runs[(BEST_FIXED, preference)]])
        edobc = [r["force_violation_rms_kN"] for r in runs[("edobc", preference)]]
        for p in _in_table_order(policies):
            mine = runs[(p, preference)]
            cost = np.array([r["total_cost"] for r in mine])
            row: dict[str, Any] = {"preference": preference, "policy": p, "episodes": len(mine),
                                   "open": opened[preference]}
            row["total_cost"], row["total_cost_ci_low"], row["total_cost_ci_high"] = bootstrap_ci(cost)
            row["score"], row["score_ci_low"], row["score_ci_high"] = normalized_score(
                cost, fuzzy, oracle)
            for m, term in zip(OBJECTIVES, OBJECTIVE_TERMS, strict=True):
                row[m], row[f"{m}_ci_low"], row[f"{m}_ci_high"] = nrms_ci(
                    [r[term] for r in mine])
            for m in PHYSICAL:
                row[m], row[f"{m}_ci_low"], row[f"{m}_ci_high"] = bootstrap_ci(
                    [r[m] for r in mine])
            row["vs_best_fixed"] = float(cost.mean() / fixed.mean())
            gap = fixed.mean() - oracle.mean()
            row["gap_recovered"] = (float((fixed.mean() - cost.mean()) / gap)
                                    if opened[preference] and gap > 0 else float("nan"))
            row["impedance_off"], row["off_eligible"] = impedance_off(
                [r["force_violation_rms_kN"] for r in mine], edobc)
            out.append(row)
    return out


#: The physical view of the objectives, beside them in every table.
PHYSICAL = ("velocity_rmse_mm_s", "force_violation_rms_kN", "force_violation_peak_kN")
#: Columns of ``preferences.csv``.
SUMMARY_COLUMNS = ["preference", "open", "policy", "episodes", "total_cost", "total_cost_ci_low",
                   "total_cost_ci_high", "score", "score_ci_low", "score_ci_high",
                   *[c for m in (*OBJECTIVES, *PHYSICAL)
                     for c in (m, f"{m}_ci_low", f"{m}_ci_high")],
                   "vs_best_fixed", "gap_recovered", "impedance_off", "off_eligible"]


def _objective_matrix(runs: dict[tuple[str, float], list[dict[str, Any]]], policy: str,
                      preferences: list[float], label: str | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Per-episode terms of the objectives of a policy (velocity_term, force_term), shape
    (episodes, preferences)."""
    cols = [[r for r in runs[(policy, preference)] if label is None or r["scenario"] == label]
            for preference in preferences]
    v = np.array([[r["velocity_term"] for r in c] for c in cols]).T
    f = np.array([[r["force_term"] for r in c] for c in cols]).T
    return v, f


def _points(v: np.ndarray, f: np.ndarray, preferences: Sequence[float | None], with_ci: bool
            ) -> list[dict[str, Any]]:
    """The objectives' points (normalized RMS) of per-episode terms, with their CIs."""
    from hydro_env.benchmark.stats import nrms_ci

    pts = []
    for k, preference in enumerate(preferences):
        p: dict[str, Any] = {"preference": preference, "velocity_nrms": float(np.sqrt(v[:, k].mean())),
                             "force_nrms": float(np.sqrt(f[:, k].mean()))}
        if with_ci:
            p["velocity_ci"] = list(nrms_ci(v[:, k])[1:])
            p["force_ci"] = list(nrms_ci(f[:, k])[1:])
        pts.append(p)
    return pts


def fronts_data(rows: list[dict[str, Any]], policies: list[str], conditioned: set[str],
                front: dict[str, Any], suite: str) -> dict[str, Any]:
    """The run's fronts, as ``fronts.yaml`` stores them: per policy its points (a
    conditioned policy and the references at every preference, a preference-free policy
    once) with CIs and its hypervolume [CI]; the constant grid's mean points; and the
    same, without CIs, per paper figure of the suite."""
    from hydro_env.baselines.oracle import front_means, front_objectives

    preferences = [float(x) for x in PREFERENCES]
    runs = _by_episode(rows)

    def part(label: str | None) -> dict[str, Any]:
        grid = front_means(front, None if label is None else [label])
        body: dict[str, Any] = {"grid": {m: [float(x) for x in col]
                                         for m, col in zip(OBJECTIVES, front_objectives(grid).T,
                                                           strict=True)},
                                "policies": {}}
        if label is None:  # the grid's (m_c, b_c), once: the same for every scenario
            body["grid"] = {"points": [list(map(float, p)) for p in front["points"]],
                            **body["grid"]}
        for p in _in_table_order(policies):
            multi = p in conditioned or p in (BEST_FIXED, ORACLE)
            v, f = _objective_matrix(runs, p, preferences if multi else preferences[:1], label)
            body["episodes"] = int(v.shape[0])
            entry: dict[str, Any] = {"conditioned": multi,
                                     "points": _points(v, f, preferences if multi else [None], label is None)}
            if label is None:
                entry["hypervolume"] = list(hypervolume_ci(v, f))
            body["policies"][p] = entry
        return body

    labels = list(dict.fromkeys(r["scenario"] for r in rows))
    figures = [lab for lab in labels if lab.startswith("paper_fig")]
    return {"suite": suite, "reference_point": list(HYPERVOLUME_REFERENCE),
            "preferences": preferences, **part(None),
            "scenarios": {lab: part(lab) for lab in figures}}


def preferences_markdown(summary: list[dict[str, Any]], fronts: dict[str, Any]) -> str:
    """The per-preference ladder (one table per preference) and the hypervolumes."""
    from hydro_env.tools.fronts import hypervolume_markdown

    def cell(r: dict[str, Any], m: str) -> str:
        return f"{r[m]:.4g} [{r[f'{m}_ci_low']:.4g}, {r[f'{m}_ci_high']:.4g}]"

    opened = [f"{r['preference']:g}" for r in summary if r["policy"] == BEST_FIXED and r["open"]]
    lines = [f"A preference is *open* when oracle_const costs at most {OPEN_RATIO:g} x "
             f"{BEST_FIXED} on the test suite; open: {', '.join(opened) or 'none'}. "
             "Costs and scores are at the preference's weights; preference-free policies "
             "run once and are weighed at each preference.", ""]
    for preference in dict.fromkeys(r["preference"] for r in summary):
        mine = [r for r in summary if r["preference"] == preference]
        lines += [f"### lambda = {preference:g}{' (open)' if mine[0]['open'] else ''}", "",
                  "| policy | total_cost | vs best_fixed | gap recovered | score | "
                  "velocity_nrms | force_nrms | velocity_rmse_mm_s | force_violation_rms_kN | "
                  "force_violation_peak_kN | impedance off |",
                  "|---|---|---|---|---|---|---|---|---|---|---|"]
        for r in mine:
            gap = "-" if np.isnan(r["gap_recovered"]) else f"{100 * r['gap_recovered']:.0f} %"
            lines.append(f"| {r['policy']} | {cell(r, 'total_cost')} | {r['vs_best_fixed']:.3f}x | "
                         f"{gap} | {cell(r, 'score')} | {cell(r, 'velocity_nrms')} | "
                         f"{cell(r, 'force_nrms')} | {cell(r, 'velocity_rmse_mm_s')} | "
                         f"{cell(r, 'force_violation_rms_kN')} | "
                         f"{cell(r, 'force_violation_peak_kN')} | {r['impedance_off']} of "
                         f"{r['off_eligible']} |")
        lines.append("")
    lines += ["### Hypervolume", "", "Of each policy's points (a conditioned policy and the "
              "references: one per preference; a preference-free policy: one), means over "
              "the suite's episodes; 95 % bootstrap CI over the episodes.", "",
              hypervolume_markdown(fronts)]
    return "\n".join(lines)

