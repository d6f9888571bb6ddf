"""Constant impedances on a grid, evaluated side by side: the engine of ``best_fixed``,
``switching`` and ``oracle_const``.

One vector run holds every (episode, grid point) pair: environment ``k`` replays the
episode of seed ``seeds[k // n_points]`` (the same scenario draw and sensor noise as a
single env reset with that seed) under the constant action of grid point
``k % n_points``. The costs are therefore exactly what ``hydro-bench`` measures for
a ``fixed`` policy on the same episode.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from tqdm import tqdm

from hydro_env.action import ActionMap
from hydro_env.benchmark.executor import Executor, LocalExecutor
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.metrics import METRIC_NAMES
from hydro_env.yaml_files import NoAliasDumper

#: Environments advanced together in one vector run, the grid engine's unit of work
#: (memory: ~ 40 kB each). 256 keeps both threads of a local run busy (32 lane groups) and
#: gives a cluster tens of units for a 275-point grid on 32 draws.
BATCH = 256


class TablePolicy:
    """Environment i gets row i of a fixed action table (one vector run over a grid)."""

    def __init__(self, actions: np.ndarray) -> None:
        self.actions = np.asarray(actions, dtype=np.float32)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The table's first n rows for a batch of n observations (shape (n, 2)); its first
        row for one observation (shape (2,), as SB3's ``predict`` gives)."""
        obs = np.asarray(observation)
        if obs.ndim == 1:
            return self.actions[0], state
        return self.actions[: obs.shape[0]], state


def log_grid(lo: float, hi: float, n: int) -> np.ndarray:
    """``n`` points from ``lo`` to ``hi``, evenly spaced in log, ends included."""
    if n < 1 or not 0.0 < lo <= hi:
        raise ValueError(f"need n >= 1 and 0 < lo <= hi, got n={n}, lo={lo}, hi={hi}")
    return np.geomspace(lo, hi, n) if n > 1 else np.array([lo])


#: One unit of grid work: (scenario, seeds, per-pair rows, policy_of, env kwargs).
GridUnit = tuple["str | Path", list[int], np.ndarray, Any, dict[str, Any]]


def _grid_unit(unit: GridUnit) -> dict[str, np.ndarray]:
    """One work unit of the grid engine: a vector run of up to :data:`BATCH` (seed, grid
    row) pairs; every metric as an array over the pairs."""
    scenario, seeds, actions, policy_of, env_kwargs = unit
    policy = policy_of(actions) if policy_of is not None else TablePolicy(actions)
    # each row's action depends on its own environment alone (a table, or the batched
    # elementwise rules of policy_of), so a pair's metrics do not depend on its unit
    metrics = episode_metrics_batch(policy, scenario, seeds, elementwise=True, **env_kwargs)
    return {name: np.array([m[name] for m in metrics]) for name in METRIC_NAMES}


def pair_metrics_many(runs: Sequence[tuple[str | Path, Sequence[int], np.ndarray]],
                      policy_of: Any = None, progress: bool = False, desc: str = "grid",
                      executor: Executor | None = None, bar: Any = None, **env_kwargs: Any
                      ) -> list[dict[str, np.ndarray]]:
    """The grid engine itself: for each run ``(scenario, seeds, rows)``, the metrics of
    every pair ``(seeds[k], rows[k])`` (arrays over k), where environment k replays the
    episode of ``seeds[k]`` under ``policy_of(rows)``'s row k (default: the constant
    actions ``rows``).

    The pairs of all runs go out at once, in work units of at most :data:`BATCH` (a unit
    never mixes runs), to ``executor`` (default: this process); the numbers do not depend
    on it, nor on how the pairs fall into units. ``bar``: a tqdm bar to advance by the
    episodes done, instead of a bar of this call's own (``progress``).
    """
    units: list[GridUnit] = []
    names: list[str] = []
    spans: list[tuple[int, int]] = []
    for scenario, seeds, rows in runs:
        if len(seeds) != len(rows):
            raise ValueError(f"{len(seeds)} seeds for {len(rows)} rows")
        first = len(units)
        for start in range(0, len(seeds), BATCH):
            stop = min(start + BATCH, len(seeds))
            units.append((scenario, [int(s) for s in seeds[start:stop]], np.asarray(rows[start:stop]),
                          policy_of, env_kwargs))
            names.append(f"{desc}: {Path(str(scenario)).stem}, pairs {start}..{stop - 1}")
        spans.append((first, len(units)))
    ex = executor if executor is not None else LocalExecutor(1)
    own = bar is None
    if own:
        bar = tqdm(total=sum(len(u[1]) for u in units), desc=desc, unit="episode",
                   disable=not progress)
    try:
        parts = ex.map(_grid_unit, units, names=names,
                       on_result=lambda r: bar.update(len(r[METRIC_NAMES[0]])))
    finally:
        if own:
            bar.close()
    return [{m: np.concatenate([parts[k][m] for k in range(a, b)]) if b > a else np.zeros(0)
             for m in METRIC_NAMES} for a, b in spans]


def grid_metrics_many(runs: Sequence[tuple[str | Path, Sequence[int]]], actions: np.ndarray,
                      policy_of: Any = None, progress: bool = False, desc: str = "grid",
                      executor: Executor | None = None, **env_kwargs: Any
                      ) -> list[dict[str, np.ndarray]]:
    """:func:`grid_metrics` of several (scenario, seeds) runs over one grid, all their work
    units sent at once (one progress bar; a cluster stays busy across the runs)."""
    actions = np.asarray(actions)
    n_pts = actions.shape[0]
    flat = [(scenario, [int(s) for s in seeds for _ in range(n_pts)],
             np.concatenate([actions] * len(seeds)) if len(seeds) else actions[:0])
            for scenario, seeds in runs]
    out = pair_metrics_many(flat, policy_of, progress, desc, executor, **env_kwargs)
    return [{m: v.reshape(len(seeds), n_pts) for m, v in res.items()}
            for (_, seeds), res in zip(runs, out, strict=True)]


def grid_metrics(scenario: str | Path, seeds: Sequence[int], actions: np.ndarray,
                 policy_of: Any = None, progress: bool = False, desc: str = "grid",
                 executor: Executor | None = None, **env_kwargs: Any) -> dict[str, np.ndarray]:
    """Metrics of every (seed, grid point) pair: arrays of shape (len(seeds), n_points).

    The pairs run in work units of :data:`BATCH` environments (one vector run each), on
    ``executor`` (default: this process); the numbers do not depend on it.

    Args:
        scenario: scenario name or path (a randomized one draws per seed).
        seeds: episode seeds.
        actions: (n_points, 2) constant actions; or, with ``policy_of``, any per-point data.
        policy_of: optional ``f(rows) -> policy`` building a batched policy whose env i
            plays grid row ``rows[i]`` (for state-dependent rules such as ``switching``); a
            module-level class or function, so that it reaches worker processes.
        executor: where the units run (:mod:`hydro_env.benchmark.executor`).
        **env_kwargs: arguments of the environment (``action_range`` ...).
    """
    return grid_metrics_many([(scenario, seeds)], actions, policy_of, progress, desc, executor,
                             **env_kwargs)[0]


def constant_actions(pairs: Sequence[tuple[float, float]], action_map: ActionMap) -> np.ndarray:
    """The actions of constant (m_c, b_c) pairs in ``action_map``, shape (n, 2)."""
    return np.array([action_map.to_action(m, b) for m, b in pairs], dtype=np.float32)


def wide_pairs(action_map: ActionMap, n_m: int, n_b: int) -> list[tuple[float, float]]:
    """The log grid over a range: ``n_m`` masses by ``n_b`` dampings, ends included."""
    ms = log_grid(*action_map.m_c, n_m)
    bs = log_grid(*action_map.b_c, n_b)
    return [(float(m), float(b)) for m in ms for b in bs]


class _Dumper(NoAliasDumper):
    """Flat lists of numbers on one line (a grid's hundreds of values stay readable); no
    aliases, as every file the project writes (:func:`hydro_env.yaml_files.dump_yaml`)."""


def _represent_list(dumper: yaml.SafeDumper, data: list[Any]) -> yaml.Node:
    flat = bool(data) and all(isinstance(v, (int, float)) and not isinstance(v, bool)
                              for v in data)
    return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flat)


_Dumper.add_representer(list, _represent_list)


def write_yaml(out: Path, header: str, body: dict[str, Any]) -> None:
    """Write a stored baseline (``header`` comment lines, then ``body``) atomically."""
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_suffix(".yaml.tmp")
    tmp.write_text(header + yaml.dump(body, Dumper=_Dumper, sort_keys=False, width=200))
    tmp.replace(out)
