"""``python -m hydro_env.tools.switching``: tune the switching impedance of
:mod:`hydro_env.baselines.switching` and write ``configs/switching.yaml``.

    python -m hydro_env.tools.switching --seeds 200
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from hydro_env.baselines.grid import write_yaml
from hydro_env.baselines.switching import DEFAULT_PATH, tune
from hydro_env.tools.outdir import OneLineParser
from hydro_env.tools.protocol import TUNING_SEEDS


def main(argv: list[str] | None = None) -> int:
    """Command line: tune the rule and write the YAML."""
    p = OneLineParser(prog="python -m hydro_env.tools.switching",
                      description="Grid-tune the two-constant switching impedance.")
    p.add_argument("--masses", default="1,3,10,30,100,300,1000,3000,10000",
                   help="comma list of m_c values, N*s^2/m")
    p.add_argument("--grid-b", type=int, default=13, help="log points along b_c (>= 2)")
    p.add_argument("--seeds", type=int, default=len(TUNING_SEEDS), help="train draws")
    p.add_argument("--sweeps", type=int, default=3, help="coordinate sweeps at most")
    p.add_argument("--out", type=Path, default=Path("configs") / DEFAULT_PATH,
                   help=f"output YAML (default configs/{DEFAULT_PATH})")
    a = p.parse_args(argv)
    try:
        masses = [float(m) for m in a.masses.split(",") if m.strip()]
    except ValueError:
        p.error(f"--masses: expected numbers, got {a.masses!r}")
    n = len(TUNING_SEEDS)
    if not masses or a.grid_b < 2 or not 1 <= a.seeds <= n or a.sweeps < 1:
        p.error(f"need masses, --grid-b >= 2, --seeds in 1..{n} and --sweeps >= 1")
    t0 = time.perf_counter()
    result = tune(masses, a.grid_b, a.seeds, a.sweeps)
    wall = time.perf_counter() - t0
    command = (f"python -m hydro_env.tools.switching --masses {a.masses} --grid-b {a.grid_b} "
               f"--seeds {a.seeds} --sweeps {a.sweeps} --out {a.out}")
    header = ("# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.\n"
              f"# Produced by: {command}\n"
              f"# Tuned on train draws only, HydroImpedance-v1 defaults ({wall:.0f} s wall).\n")
    write_yaml(a.out, header, {"command": command, **result})
    print(f"switching: m_c = {result['m_c']:g}, b_over = {result['b_over']:g}, "
          f"b_under = {result['b_under']:g}, mean cost {result['total_cost']:.4g} ({wall:.0f} s); "
          f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
