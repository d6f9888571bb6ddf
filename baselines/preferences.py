"""The baselines at every preference of the benchmark's set, from one grid run each.

The trade-off lambda only weighs an episode (hydro_env.config.weights_of): the episode
and its unweighted cost terms are the same at every preference, so one run of the
11 x 25 constant grid over a set of episodes gives every constant's cost at every
preference (:func:`hydro_env.metrics.cost_at`). From the ``train`` tuning draws it gives
``best_fixed`` per preference; from a reporting suite (``test``, ``shift``) it gives
``oracle_const`` per preference (the best constant of each episode, in hindsight) and
what each preference's ``best_fixed`` costs there.

    python -m hydro_env.tools.preference_tables --suite tuning   # configs/preferences_tuning.yaml
    python -m hydro_env.tools.preference_tables --suite test     # configs/preferences_test.yaml
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.benchmark.executor import Executor
from hydro_env.benchmark.protocol import PREFERENCES, Suite, scenario_label
from hydro_env.metrics import cost_at
from hydro_env.yaml_files import config_dir, read_yaml

from .grid import constant_actions, grid_metrics_many, wide_pairs
from .oracle import GRID_B, GRID_M

#: The metrics one grid run keeps per (episode, grid point): the cost's unweighted terms
#: and the two objectives.
KEPT = ("velocity_term", "force_term", "action_term", "penalty_term", "velocity_rmse_mm_s",
        "force_violation_rms_kN")


def table_path(name: str) -> Path:
    """The stored table of ``name``: ``tuning`` (best_fixed per preference), ``test`` or
    ``shift`` (oracle_const per preference), ``configs/preferences_<name>.yaml``."""
    return config_dir() / f"preferences_{name}.yaml"


def best_fixed_rows(path: str | Path | None = None) -> list[dict[str, Any]]:
    """``best_fixed`` of each preference (``preference``, ``m_c``, ``b_c``, its cost and
    objectives), from the stored tuning table (or ``path``)."""
    p = Path(path) if path is not None else table_path("tuning")
    if not p.is_file():
        raise FileNotFoundError(f"{p}: no per-preference table; run python -m "
                                "hydro_env.tools.preference_tables --suite tuning")
    return list(read_yaml(p)["best_fixed"])


def grid_run(entries: Suite, n_m: int = GRID_M, n_b: int = GRID_B, progress: bool = True,
             executor: Executor | None = None
             ) -> tuple[list[tuple[float, float]], list[tuple[str, int]], dict[str, np.ndarray]]:
    """The constant grid on every episode of ``entries`` (on ``executor``, default this
    process): its (m_c, b_c) points, the episodes (scenario label, seed), and :data:`KEPT`
    as (episodes, points) arrays."""
    amap = ActionMap.named("wide")
    pairs = wide_pairs(amap, n_m, n_b)
    actions = constant_actions(pairs, amap)
    results = grid_metrics_many([(sc, list(seeds)) for sc, seeds in entries], actions,
                                progress=progress, desc="constant grid", executor=executor)
    episodes, res = kept_of(entries, results)
    return pairs, episodes, res


def kept_of(entries: Suite, results: Sequence[dict[str, np.ndarray]]
            ) -> tuple[list[tuple[str, int]], dict[str, np.ndarray]]:
    """The episodes (scenario label, seed) and :data:`KEPT` as (episodes, points) arrays of a
    grid run's per-entry results (``grid_metrics_many``'s, or
    ``hydro_env.baselines.oracle.grid_results``')."""
    episodes: list[tuple[str, int]] = []
    parts: dict[str, list[np.ndarray]] = {k: [] for k in KEPT}
    for (scenario, seeds), res in zip(entries, results, strict=True):
        label = scenario_label(scenario)
        episodes += [(label, int(s)) for s in seeds]
        for k in KEPT:
            parts[k].append(res[k])
    return episodes, {k: np.concatenate(v) for k, v in parts.items()}


def best_fixed_per_preference(pairs: Sequence[tuple[float, float]], res: dict[str, np.ndarray],
                              preferences: Sequence[float] = PREFERENCES) -> list[dict[str, Any]]:
    """Per preference, the constant of lowest mean cost over the run's episodes (the first
    in grid order on ties), with that cost, its two objectives (normalized RMS) and their
    physical view (mean RMS in mm/s and kN)."""
    out = []
    for preference in preferences:
        mean = cost_at(res, preference).mean(axis=0)
        j = int(np.argmin(mean))
        out.append({"preference": float(preference), "m_c": pairs[j][0], "b_c": pairs[j][1],
                    "total_cost": float(mean[j]),
                    "velocity_nrms": float(np.sqrt(res["velocity_term"][:, j].mean())),
                    "force_nrms": float(np.sqrt(res["force_term"][:, j].mean())),
                    "velocity_rmse_mm_s": float(res["velocity_rmse_mm_s"][:, j].mean()),
                    "force_violation_rms_kN": float(res["force_violation_rms_kN"][:, j].mean())})
    return out


def suite_per_preference(pairs: Sequence[tuple[float, float]], episodes: Sequence[tuple[str, int]],
                         res: dict[str, np.ndarray], best_fixed: Sequence[dict[str, Any]]
                         ) -> list[dict[str, Any]]:
    """Per preference of ``best_fixed`` (its tuned constants): on the run's episodes, each
    episode's ``oracle_const`` (best constant in hindsight, its cost) and the cost of that
    preference's ``best_fixed``, and their means."""
    index = {(float(m), float(b)): j for j, (m, b) in enumerate(pairs)}
    out = []
    for bf in best_fixed:
        preference = bf["preference"]
        cost = cost_at(res, preference)
        best = np.argmin(cost, axis=1)
        j = index[(float(bf["m_c"]), float(bf["b_c"]))]
        rows = [{"scenario": sc, "seed": seed, "m_c": pairs[int(k)][0], "b_c": pairs[int(k)][1],
                 "total_cost": float(cost[i, k]), "best_fixed_cost": float(cost[i, j])}
                for i, ((sc, seed), k) in enumerate(zip(episodes, best, strict=True))]
        oracle = float(np.mean(cost[np.arange(len(rows)), best]))
        fixed = float(np.mean(cost[:, j]))
        out.append({"preference": preference, "oracle_const": oracle, "best_fixed": fixed,
                    "ratio": oracle / fixed, "episodes": rows})
    return out


class PreferenceTable:
    """A constant per preference, chosen by the preference the observation shows (its last
    entry, in the ``"+preference"`` observation kinds): the nearest preference of the
    table. ``best_fixed`` at every preference, as one deployable policy.

    Args:
        rows: ``{"preference", "m_c", "b_c"}`` mappings (``best_fixed`` of
            ``configs/preferences_tuning.yaml``).
        action_range: the environment's action range.
    """

    def __init__(self, rows: Sequence[dict[str, Any]],
                 action_range: str | ActionMap = "wide") -> None:
        if not rows:
            raise ValueError("PreferenceTable needs at least one preference")
        amap = ActionMap.named(action_range) if isinstance(action_range, str) else action_range
        self.preferences = np.array([float(r["preference"]) for r in rows])
        self.actions = np.array([amap.to_action(float(r["m_c"]), float(r["b_c"])) for r in rows],
                                dtype=np.float32)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The action of the constant of the preference nearest the observation's last entry."""
        obs = np.asarray(observation, dtype=np.float64)
        preference = obs[..., -1]
        k = np.argmin(np.abs(preference[..., None] - self.preferences), axis=-1)
        return self.actions[k].copy(), state


def load_preference_table(path: str | Path | None = None,
                          action_range: str | ActionMap = "wide") -> PreferenceTable:
    """``best_fixed`` per preference, stored by ``python -m hydro_env.tools.preference_tables``."""
    return PreferenceTable(best_fixed_rows(path), action_range)
