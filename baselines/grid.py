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
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.metrics import METRIC_NAMES

#: Environments advanced together in one vector run (memory: ~ 40 kB each).
BATCH = 512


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


def grid_metrics(scenario: str | Path, seeds: Sequence[int], actions: np.ndarray,
                 policy_of: Any = None, progress: bool = False, desc: str = "grid",
                 **env_kwargs: Any) -> dict[str, np.ndarray]:
    """Metrics of every (seed, grid point) pair: arrays of shape (len(seeds), n_points).

    Args:
        scenario: scenario name or path (a randomized one draws per seed).
        seeds: episode seeds.
        actions: (n_points, 2) constant actions; or, with ``policy_of``, any per-point data.
        policy_of: optional ``f(rows) -> policy`` building a batched policy whose env i
            plays grid row ``rows[i]`` (for state-dependent rules such as ``switching``).
        **env_kwargs: arguments of the environment (``action_range`` ...).
    """
    actions = np.asarray(actions)
    n_pts = actions.shape[0]
    pairs = [(s, j) for s in seeds for j in range(n_pts)]
    out = {m: np.zeros(len(pairs)) for m in METRIC_NAMES}
    with tqdm(total=len(pairs), desc=desc, unit="episode", disable=not progress) as bar:
        for start in range(0, len(pairs), BATCH):
            chunk = pairs[start:start + BATCH]
            rows = np.array([j for _, j in chunk])
            policy = policy_of(actions[rows]) if policy_of is not None else TablePolicy(actions[rows])
            # each row's action depends on its own environment alone (a table, or the
            # batched elementwise rules of policy_of)
            metrics = episode_metrics_batch(policy, scenario, [s for s, _ in chunk],
                                            elementwise=True, **env_kwargs)
            for k, m in enumerate(metrics):
                for name in METRIC_NAMES:
                    out[name][start + k] = m[name]
            bar.update(len(chunk))
    return {m: v.reshape(len(seeds), n_pts) for m, v in out.items()}


def constant_actions(pairs: Sequence[tuple[float, float]], action_map: ActionMap) -> np.ndarray:
    """The actions of constant (m_c, b_c) pairs in ``action_map``, shape (n, 2)."""
    return np.array([action_map.to_action(m, b) for m, b in pairs], dtype=np.float32)


def wide_pairs(action_map: ActionMap, n_m: int, n_b: int) -> list[tuple[float, float]]:
    """The log grid over a range: ``n_m`` masses by ``n_b`` dampings, ends included."""
    ms = log_grid(*action_map.m_c, n_m)
    bs = log_grid(*action_map.b_c, n_b)
    return [(float(m), float(b)) for m in ms for b in bs]


class _Dumper(yaml.SafeDumper):
    """Flat lists of numbers on one line (a grid's hundreds of values stay readable)."""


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
