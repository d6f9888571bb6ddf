"""``best_fixed``: the best constant (m_c, b_c) on ``train`` draws, by grid search.

Two searches ship, both over the ``train`` draws of the tuning seeds
(``hydro_env.tools.protocol.TUNING_SEEDS``, sensor noise on), minimizing the mean
episode ``cost``:

- ``best_fixed`` (``configs/best_fixed.yaml``): a log grid over the wide action
  range (``--range wide``, ``--grid-m`` by ``--grid-b`` points, ends included);
- ``best_fixed_paper`` (``configs/best_fixed_paper.yaml``): an even grid over the
  paper's Table 5 box (``--range paper``).

    python -m hydro_env.baselines.best_fixed --range wide --grid-m 11 --grid-b 25 --seeds 200
    python -m hydro_env.baselines.best_fixed --range paper --grid-m 8 --grid-b 8 --seeds 200

Each file records the winner, its cost, every grid point's mean metrics (the
Pareto front of ``hydro-bench``) and the command. The same seeds give the same
result; ties are broken by grid order. ``load_best_fixed()`` returns the winner as
a :class:`~hydro_env.baselines.fixed.FixedImpedance`.
"""

from __future__ import annotations

import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.tools.outdir import OneLineParser
from hydro_env.tools.protocol import TUNING_SEEDS
from hydro_env.yaml_files import config_dir, read_yaml

from .fixed import FixedImpedance
from .grid import constant_actions, grid_metrics, wide_pairs, write_yaml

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
                progress: bool = True) -> dict[str, Any]:
    """Evaluate the grid; returns the winner and every grid point's mean metrics."""
    if n_m < 2 or n_b < 2 or len(seeds) < 1:
        raise ValueError("need at least 2 points per axis and 1 seed")
    pairs = grid_pairs(action_range, n_m, n_b)
    # evaluated in the env's default (wide) action range, which holds both grids
    res = grid_metrics(scenario, list(seeds), constant_actions(pairs, ActionMap.named("wide")),
                       progress=progress, desc=f"best_fixed ({action_range})")
    points = []
    for j, (m_c, b_c) in enumerate(pairs):
        points.append({"m_c": m_c, "b_c": b_c,
                       **{k: float(v[:, j].mean()) for k, v in res.items()}})
    best = min(points, key=lambda p: p["cost"])  # first minimum in grid order
    return {"m_c": best["m_c"], "b_c": best["b_c"], "cost": best["cost"],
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
        raise FileNotFoundError(f"{path} not found; run `python -m hydro_env.baselines.best_fixed`")
    data = read_yaml(path)
    return FixedImpedance(float(data["m_c"]), float(data["b_c"]), action_range=action_range)


def main(argv: list[str] | None = None) -> int:
    """Command line: run the grid search and write the YAML."""
    parser = OneLineParser(prog="python -m hydro_env.baselines.best_fixed",
                           description="Grid search of the best constant impedance.")
    parser.add_argument("--range", dest="action_range", choices=("wide", "paper"), default="wide",
                        help="wide: log grid over the wide action range; paper: Table 5 box")
    parser.add_argument("--grid-m", type=int, default=11, help="points along m_c (>= 2)")
    parser.add_argument("--grid-b", type=int, default=25, help="points along b_c (>= 2)")
    parser.add_argument("--seeds", type=int, default=len(TUNING_SEEDS),
                        help=f"train draws (the first N tuning seeds, at most {len(TUNING_SEEDS)})")
    parser.add_argument("--out", type=Path, default=None,
                        help="output YAML (default configs/best_fixed.yaml or best_fixed_paper.yaml)")
    args = parser.parse_args(argv)
    if args.grid_m < 2 or args.grid_b < 2 or not 1 <= args.seeds <= len(TUNING_SEEDS):
        parser.error(f"--grid-m and --grid-b must be >= 2, --seeds in 1..{len(TUNING_SEEDS)}")
    name = "best_fixed" if args.action_range == "wide" else "best_fixed_paper"
    out = args.out or Path("configs") / FILES[name]
    seeds = TUNING_SEEDS[: args.seeds]
    t0 = time.perf_counter()
    result = grid_search(args.action_range, args.grid_m, args.grid_b, seeds)
    wall = time.perf_counter() - t0
    command = (f"python -m hydro_env.baselines.best_fixed --range {args.action_range} --grid-m {args.grid_m} "
               f"--grid-b {args.grid_b} --seeds {args.seeds} --out {out}")
    header = (f"# {name}: the best constant (m_c, b_c) on the train scenario.\n"
              f"# Produced by: {command}\n"
              f"# Grid {args.grid_m} x {args.grid_b} over the {args.action_range} range, mean "
              f"episode cost over train seeds {seeds[0]}..{seeds[-1]}, sensor noise on, "
              f"HydroImpedance-v1 defaults ({wall:.0f} s wall).\n")
    write_yaml(out, header, {"command": command, **result})
    print(f"{name}: m_c = {result['m_c']:g} N*s^2/m, b_c = {result['b_c']:g} N*s/m, "
          f"mean cost {result['cost']:.4g} ({wall:.1f} s); wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
