"""``oracle_const``: the best constant impedance of each episode, in hindsight.

For every episode of a suite, every constant (m_c, b_c) of a log grid over the
wide action range is run on that very episode (same draw, same noise), and the
cheapest is kept. No deployable constant policy can do better on average: it is
the ceiling of the constant schedulers and the 100 of the normalized score
(``hydro_env.benchmark.protocol``). It is a reference row, not a policy.

The same run measures every constant of the grid on every episode, so it also yields
the **constant front**: each grid point's mean velocity RMSE, force-violation RMS and
cost per scenario (``grid`` in the stored file). ``hydro-bench`` draws its Pareto plots
from it and answers ``--dominance`` (which constant, if any, beats a policy on both
axes) without running the grid again.

The named suites' tables are expensive (episodes x grid points), so they are
stored in ``configs/oracle_const_<suite>.yaml``:

    python -m hydro_env.tools.oracle_tables --suite test
    python -m hydro_env.tools.oracle_tables --suite shift

Each table records the grid and the environment settings it holds for; other
suites (or settings) are computed on demand by ``hydro-bench``.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.benchmark.executor import Executor
from hydro_env.benchmark.protocol import Suite, scenario_label
from hydro_env.config import EnvConfig
from hydro_env.metrics import OBJECTIVE_TERMS
from hydro_env.yaml_files import config_dir, read_yaml

from .grid import constant_actions, grid_metrics_many, wide_pairs

#: The oracle's grid: half-decades of m_c by quarter-decades of b_c over the wide range.
GRID_M, GRID_B = 11, 25
#: The environment settings the stored tables hold for (the HydroImpedance-v2 defaults).
ENV = {k: getattr(EnvConfig(), k)
       for k in ("agent_dt", "action_range", "reward", "w_a", "sensor_noise")}


#: The metrics of the constant front, per scenario and grid point.
FRONT_METRICS = ("velocity_rmse_mm_s", "force_violation_rms_kN", "total_cost", "velocity_term",
                 "force_term")


def grid_survey(entries: Suite, n_m: int = GRID_M, n_b: int = GRID_B, progress: bool = True,
                agent_dt: float = EnvConfig.agent_dt, executor: Executor | None = None
                ) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """Every constant of the grid on every episode of ``entries``, all scenarios' work at
    once on ``executor`` (default: this process).

    Returns:
        ``(rows, grid)``: one row per episode (``scenario``, ``seed``, its best ``m_c``,
        ``b_c`` and that ``cost``), and the constant front: ``grid["points"]`` the
        (m_c, b_c) pairs, ``grid["scenarios"][label]`` the episode count and each
        :data:`FRONT_METRICS` entry's mean per grid point over that scenario's episodes.
    """
    pairs, results = grid_results(entries, n_m, n_b, progress, agent_dt, executor)
    return survey_of(entries, pairs, results)


def grid_results(entries: Suite, n_m: int = GRID_M, n_b: int = GRID_B, progress: bool = True,
                 agent_dt: float = EnvConfig.agent_dt, executor: Executor | None = None
                 ) -> tuple[list[tuple[float, float]], list[dict[str, np.ndarray]]]:
    """The grid's (m_c, b_c) points and, per (scenario, seeds) entry, every metric of every
    (episode, point) pair as (episodes, points) arrays: the one run that
    :func:`survey_of` and the per-preference tables (``hydro_env.baselines.preferences``)
    both read."""
    amap = ActionMap.named("wide")
    pairs = wide_pairs(amap, n_m, n_b)
    actions = constant_actions(pairs, amap)
    results = grid_metrics_many(entries, actions, progress=progress, desc="constant grid",
                                executor=executor, agent_dt=agent_dt)
    return pairs, results


def survey_of(entries: Suite, pairs: list[tuple[float, float]],
              results: list[dict[str, np.ndarray]]) -> tuple[list[dict[str, Any]], dict[str, Any]]:
    """:func:`grid_survey`'s ``(rows, grid)`` from :func:`grid_results`' output."""
    rows = []
    front: dict[str, Any] = {}
    for (scenario, seeds), res in zip(entries, results, strict=True):
        label = scenario_label(scenario)
        cost = res["total_cost"]
        for i, s in enumerate(seeds):
            j = int(np.argmin(cost[i]))
            rows.append({"scenario": label, "seed": int(s), "m_c": pairs[j][0],
                         "b_c": pairs[j][1], "total_cost": float(cost[i, j])})
        front[label] = {"episodes": len(seeds),
                        **{m: [float(v) for v in res[m].mean(axis=0)] for m in FRONT_METRICS}}
    grid = {"points": [[float(m), float(b)] for m, b in pairs], "scenarios": front}
    return rows, grid


def oracle_costs(entries: Suite, n_m: int = GRID_M, n_b: int = GRID_B, progress: bool = True,
                 agent_dt: float = 0.01, executor: Executor | None = None) -> list[dict[str, Any]]:
    """One row per episode: ``scenario``, ``seed``, the best ``m_c``, ``b_c`` and its ``cost``."""
    return grid_survey(entries, n_m, n_b, progress, agent_dt, executor)[0]


def front_means(grid: dict[str, Any], labels: list[str] | None = None) -> dict[str, np.ndarray]:
    """Each grid point's mean of every :data:`FRONT_METRICS` entry over the episodes of
    ``labels`` (default: every scenario of the survey), weighted by their episode counts."""
    scen = grid["scenarios"]
    labels = list(scen) if labels is None else labels
    n = np.array([scen[lab]["episodes"] for lab in labels], dtype=float)
    return {m: np.average(np.array([scen[lab][m] for lab in labels]), axis=0, weights=n)
            for m in FRONT_METRICS}


def front_objectives(grid: Mapping[str, Any]) -> np.ndarray:
    """Each grid point's two objectives, (velocity_nrms, force_nrms), shape (points, 2), from
    a front's per-point means of the terms (one scenario's part, or :func:`front_means`)."""
    return np.sqrt(np.column_stack([np.asarray(grid[t], dtype=float) for t in OBJECTIVE_TERMS]))


def oracle_path(suite_name: str) -> Path:
    """Where the stored table of a named suite lives."""
    return config_dir() / f"oracle_const_{suite_name}.yaml"


def _stored(suite_name: str) -> dict[str, Any] | None:
    path = oracle_path(suite_name)
    if not path.is_file():
        return None
    data = read_yaml(path)
    if data.get("env") != ENV or data.get("grid") != [GRID_M, GRID_B]:
        return None
    return data


def load_oracle(suite_name: str) -> dict[tuple[str, int], dict[str, Any]] | None:
    """The stored table of a named suite, keyed by (scenario, seed); None if absent."""
    data = _stored(suite_name)
    if data is None:
        return None
    return {(r["scenario"], int(r["seed"])): r for r in data["episodes"]}


def load_front(suite_name: str) -> dict[str, Any] | None:
    """The stored constant front of a named suite (:func:`grid_survey`'s ``grid``); None if
    absent."""
    data = _stored(suite_name)
    return None if data is None else data.get("front")


if __name__ == "__main__":  # the command moved (docs/changes.md)
    from hydro_env._startup import moved_command

    moved_command("hydro_env.baselines.oracle", "hydro_env.tools.oracle_tables")
