"""``best_fixed``: the best constant (m_c, b_c) on the ``train`` distribution.

Grid search over the Table 5 ranges (``--grid`` points per axis, evenly spaced,
ends included), minimizing the mean episode ``cost`` over ``--seeds`` seeded draws
of the ``train`` scenario (seeds ``--seed0 ... --seed0 + n - 1``, sensor noise on).
The same seeds give the same result: the grid is evaluated with fixed seeds and
ties are broken by grid order.

    python -m baselines.best_fixed --grid 8 --seeds 20 --out configs/best_fixed.yaml

writes the winner, its cost, the whole grid (cost, velocity RMSE and force
violation per point: the Pareto front of ``hydro-bench``) and the command.
``baselines.load_best_fixed()`` returns the winner as a ``FixedImpedance``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from tqdm import tqdm

from hydro_env.evaluation import episode_metrics_batch
from hydro_env.params import ImpedanceParams, config_dir, read_yaml

from .fixed import FixedImpedance

DEFAULT_PATH = "best_fixed.yaml"


def grid_search(grid: int = 8, seeds: int = 20, seed0: int = 1000, scenario: str = "train",
                progress: bool = True) -> dict[str, Any]:
    """Evaluate the grid; returns the winner and every grid point's mean metrics."""
    if grid < 2 or seeds < 1:
        raise ValueError("need grid >= 2 and seeds >= 1")
    imp = ImpedanceParams.default()
    m_values = np.linspace(imp.m_c_min, imp.m_c_max, grid)
    b_values = np.linspace(imp.b_c_min, imp.b_c_max, grid)
    seed_list = list(range(seed0, seed0 + seeds))
    points = []
    pairs = [(m, b) for m in m_values for b in b_values]
    for m_c, b_c in tqdm(pairs, desc="best_fixed grid", unit="point", disable=not progress):
        metrics = episode_metrics_batch(FixedImpedance(m_c, b_c), scenario, seed_list)
        mean = {k: float(np.mean([m[k] for m in metrics])) for k in metrics[0]}
        points.append({"m_c": float(m_c), "b_c": float(b_c), **mean})
    best = min(points, key=lambda p: p["cost"])  # first minimum in grid order
    return {"m_c": best["m_c"], "b_c": best["b_c"], "cost": best["cost"],
            "scenario": scenario, "grid": grid, "seeds": seed_list, "points": points}


def load_best_fixed(path: str | Path | None = None) -> FixedImpedance:
    """The grid-search winner stored in ``configs/best_fixed.yaml`` as a policy."""
    path = Path(path) if path is not None else config_dir() / DEFAULT_PATH
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found; run `python -m baselines.best_fixed`")
    data = read_yaml(path)
    return FixedImpedance(float(data["m_c"]), float(data["b_c"]))


def main(argv: list[str] | None = None) -> int:
    """Command line: run the grid search and write the YAML."""
    parser = argparse.ArgumentParser(description="Grid search of the best constant impedance.")
    parser.add_argument("--grid", type=int, default=8, help="points per axis (>= 2)")
    parser.add_argument("--seeds", type=int, default=20, help="train episodes per grid point")
    parser.add_argument("--seed0", type=int, default=1000, help="first seed")
    parser.add_argument("--out", type=Path, default=Path("configs") / DEFAULT_PATH)
    args = parser.parse_args(argv)
    if args.grid < 2 or args.seeds < 1:
        parser.error("--grid must be >= 2 and --seeds >= 1")
    t0 = time.perf_counter()
    result = grid_search(args.grid, args.seeds, args.seed0)
    wall = time.perf_counter() - t0
    command = (f"python -m baselines.best_fixed --grid {args.grid} --seeds {args.seeds} "
               f"--seed0 {args.seed0} --out {args.out}")
    header = ("# best_fixed: the best constant (m_c, b_c) on the train scenario (issue #4).\n"
              f"# Produced by: {command}\n"
              f"# Grid {args.grid} x {args.grid} over the Table 5 ranges, mean episode cost over "
              f"seeds {args.seed0}..{args.seed0 + args.seeds - 1}, sensor noise on "
              f"({wall:.0f} s wall).\n")
    body = {"command": command, **result}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = args.out.with_suffix(".yaml.tmp")
    tmp.write_text(header + yaml.safe_dump(body, sort_keys=False))
    tmp.replace(args.out)
    print(f"best_fixed: m_c = {result['m_c']:g} N*s^2/m, b_c = {result['b_c']:g} N*s/m, "
          f"mean cost {result['cost']:.4g} ({wall:.1f} s); wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
