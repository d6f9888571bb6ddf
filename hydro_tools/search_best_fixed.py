"""``python -m hydro_env.tools.search_best_fixed``: the grid search of :mod:`hydro_env.baselines.best_fixed`,
written to its YAML.

    python -m hydro_env.tools.search_best_fixed --range wide --grid-m 11 --grid-b 25 --seeds 200
    python -m hydro_env.tools.search_best_fixed --range paper --grid-m 8 --grid-b 8 --seeds 200
"""

from __future__ import annotations

import time
from pathlib import Path

from hydro_env.baselines.best_fixed import FILES, grid_search
from hydro_env.baselines.grid import write_yaml
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import TUNING_SEEDS


def main(argv: list[str] | None = None) -> int:
    """Command line: run the grid search and write the YAML."""
    parser = OneLineParser(prog="python -m hydro_env.tools.search_best_fixed",
                           description="Grid search of the best constant impedance.")
    parser.add_argument("--range", dest="action_range", choices=("wide", "paper"), default="wide",
                        help="wide: log grid over the wide action range; paper: Table 5 box")
    parser.add_argument("--grid-m", type=int, default=11, help="points along m_c (>= 2)")
    parser.add_argument("--grid-b", type=int, default=25, help="points along b_c (>= 2)")
    parser.add_argument("--seeds", type=int, default=len(TUNING_SEEDS),
                        help=f"train draws (the first N tuning seeds, at most {len(TUNING_SEEDS)})")
    parser.add_argument("--out", type=Path, default=None,
                        help="output YAML (default configs/best_fixed.yaml or best_fixed_paper.yaml)")
    add_backend_arguments(parser)
    args = parser.parse_args(argv)
    if args.grid_m < 2 or args.grid_b < 2 or not 1 <= args.seeds <= len(TUNING_SEEDS):
        parser.error(f"--grid-m and --grid-b must be >= 2, --seeds in 1..{len(TUNING_SEEDS)}")
    executor = executor_from_args(args, parser)
    name = "best_fixed" if args.action_range == "wide" else "best_fixed_paper"
    out = args.out or Path("configs") / FILES[name]
    seeds = TUNING_SEEDS[: args.seeds]
    t0 = time.perf_counter()
    with executor:
        result = grid_search(args.action_range, args.grid_m, args.grid_b, seeds,
                             executor=executor)
    wall = time.perf_counter() - t0
    command = (f"python -m hydro_env.tools.search_best_fixed --range {args.action_range} "
               f"--grid-m {args.grid_m} --grid-b {args.grid_b} --seeds {args.seeds} --out {out}")
    header = (f"# {name}: the best constant (m_c, b_c) on the train scenario.\n"
              f"# Produced by: {command}\n"
              f"# Grid {args.grid_m} x {args.grid_b} over the {args.action_range} range, mean "
              f"episode cost over train seeds {seeds[0]}..{seeds[-1]}, sensor noise on, "
              f"HydroImpedance-v2 defaults ({wall:.0f} s wall).\n")
    write_yaml(out, header, {"command": command, **result})
    print(f"{name}: m_c = {result['m_c']:g} N*s^2/m, b_c = {result['b_c']:g} N*s/m, "
          f"mean cost {result['total_cost']:.4g} ({wall:.1f} s); wrote {out}")
    return 0


if __name__ == "__main__":
    run_command(main, "search_best_fixed")
