"""``best_fixed``: the best constant (m_c, b_c) on ``train`` draws, by grid search.

Two searches ship, both over the ``train`` draws of the tuning seeds
(``hydro_env.benchmark.protocol.TUNING_SEEDS``, sensor noise on), minimizing the mean
episode ``cost``:

- ``best_fixed`` (``configs/best_fixed.yaml``): a log grid over the wide action
  range (``--range wide``, ``--grid-m`` by ``--grid-b`` points, ends included);
- ``best_fixed_paper`` (``configs/best_fixed_paper.yaml``): an even grid over the
  paper's Table 5 box (``--range paper``).

    python -m hydro_env.tools.search_best_fixed --range wide --grid-m 11 --grid-b 25 --seeds 200
    python -m hydro_env.tools.search_best_fixed --range paper --grid-m 8 --grid-b 8 --seeds 200

Each file records the winner, its cost, every grid point's mean metrics (the
Pareto front of ``hydro-bench``) and the command. The same seeds give the same
result; ties are broken by grid order. ``load_best_fixed()`` returns the winner as
a :class:`~hydro_env.baselines.fixed.FixedImpedance`.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.benchmark.executor import Executor
from hydro_env.benchmark.protocol import TUNING_SEEDS
from hydro_env.yaml_files import config_dir, read_yaml

from .fixed import FixedImpedance
from .grid import constant_actions, grid_metrics, wide_pairs

#: Stored searches: file name of each named constant baseline.
FILES = {"best_fixed": "best_fixed.yaml", "best_fixed_paper": "best_fixed_paper.yaml"}


def grid_pairs(action_range: str, n_m: int, n_b: int) -> list[tuple[float, float]]:
    """The search grid: log-spaced over the wide range, evenly spaced over Table 5."""
    amap = ActionMap.named(action_range)
    if amap.log:
        return wide_pairs(amap, n_m, n_b)
    return [(float(m), float(b)) for m in np.linspace(*amap.m_c, n_m)
            for b in np.linspace(*amap.b_c, n_b)]


def grid_search(action_range: str = "wide", n_m: int = 11, n_b: int = 25,
                seeds: Sequence[int] = TUNING_SEEDS, scenario: str = "train",
                progress: bool = True, executor: Executor | None = None) -> dict[str, Any]:
    """Evaluate the grid (on ``executor``, default this process); returns the winner and
    every grid point's mean metrics."""
    if n_m < 2 or n_b < 2 or len(seeds) < 1:
        raise ValueError("need at least 2 points per axis and 1 seed")
    pairs = grid_pairs(action_range, n_m, n_b)
    # evaluated in the env's default (wide) action range, which holds both grids
    res = grid_metrics(scenario, list(seeds), constant_actions(pairs, ActionMap.named("wide")),
                       progress=progress, desc=f"best_fixed ({action_range})",
                       executor=executor)
    points = []
    for j, (m_c, b_c) in enumerate(pairs):
        points.append({"m_c": m_c, "b_c": b_c,
                       **{k: float(v[:, j].mean()) for k, v in res.items()}})
    best = min(points, key=lambda p: p["total_cost"])  # first minimum in grid order
    return {"m_c": best["m_c"], "b_c": best["b_c"], "total_cost": best["total_cost"],
            "action_range": action_range, "scenario": scenario, "grid": [n_m, n_b],
            "seeds": f"{min(seeds)}..{max(seeds)}", "points": points}


def load_best_fixed(path: str | Path | None = None, name: str = "best_fixed",
                    action_range: str | ActionMap = "wide") -> FixedImpedance:
    """A stored grid-search winner as a policy in the env's ``action_range``.

    Args:
        path: a YAML written by this module (default: the shipped file of ``name``).
        name: ``best_fixed`` (wide search) or ``best_fixed_paper`` (Table 5 box).
        action_range: the action range of the environment the policy acts in.
    """
    if path is None:
        if name not in FILES:
            raise ValueError(f"unknown constant baseline {name!r}; choose one of {list(FILES)}")
        path = config_dir() / FILES[name]
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found; run `python -m hydro_env.tools.search_best_fixed`")
    data = read_yaml(path)
    return FixedImpedance(float(data["m_c"]), float(data["b_c"]), action_range=action_range)


if __name__ == "__main__":  # the command moved (docs/changes.md)
    from hydro_env._startup import moved_command

    moved_command("hydro_env.baselines.best_fixed", "hydro_env.tools.search_best_fixed")
