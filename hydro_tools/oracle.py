"""``python -m hydro_env.tools.oracle``: compute and store the ``oracle_const`` table of a named suite.

    python -m hydro_env.tools.oracle --suite test
    python -m hydro_env.tools.oracle --suite shift

The table (:mod:`hydro_env.baselines.oracle`) goes to ``configs/oracle_const_<suite>.yaml``.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from hydro_env.baselines.grid import write_yaml
from hydro_env.baselines.oracle import ENV, GRID_B, GRID_M, grid_survey
from hydro_env.tools.executor import add_backend_arguments, executor_from_args
from hydro_env.tools.outdir import OneLineParser
from hydro_env.tools.protocol import SUITES, suite


def main(argv: list[str] | None = None) -> int:
    """Command line: compute and store the table of a named suite."""
    p = OneLineParser(prog="python -m hydro_env.tools.oracle",
                      description="Best constant impedance per episode, in hindsight.")
    p.add_argument("--suite", choices=SUITES, default="test", help="the named suite (default test)")
    p.add_argument("--out", type=Path, default=None,
                   help="output YAML (default configs/oracle_const_<suite>.yaml)")
    add_backend_arguments(p)
    a = p.parse_args(argv)
    executor = executor_from_args(a, p)
    out = a.out or Path("configs") / f"oracle_const_{a.suite}.yaml"
    t0 = time.perf_counter()
    with executor:
        rows, front = grid_survey(suite(a.suite), executor=executor)
    wall = time.perf_counter() - t0
    command = f"python -m hydro_env.tools.oracle --suite {a.suite} --out {out}"
    header = (f"# oracle_const on the {a.suite} suite: the best constant of a {GRID_M} x {GRID_B} "
              "log grid over the wide range, per episode, in hindsight.\n"
              f"# Produced by: {command} ({wall:.0f} s wall). Not a policy: the 100 of the score.\n"
              "# front: every grid point's mean metrics per scenario (the constant front).\n")
    body = {"command": command, "suite": a.suite, "grid": [GRID_M, GRID_B], "env": ENV,
            "mean_total_cost": float(np.mean([r["total_cost"] for r in rows])), "episodes": rows,
            "front": front}
    write_yaml(out, header, body)
    print(f"oracle_const on {a.suite}: mean cost {body['mean_total_cost']:.4g} over {len(rows)} episodes "
          f"({wall:.0f} s); wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
