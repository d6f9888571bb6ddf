"""``python -m hydro_env.tools.oracle_tables``: compute and store the ``oracle_const`` table of a named suite.

    python -m hydro_env.tools.oracle_tables --suite test
    python -m hydro_env.tools.oracle_tables --suite shift

The table (:mod:`hydro_env.baselines.oracle`) goes to ``configs/oracle_const_<suite>.yaml``.
For ``test`` and ``shift`` the same run of the grid also gives the suite's per-preference
table (``configs/preferences_<suite>.yaml``, as ``python -m hydro_env.tools.preference_tables
--suite <suite>`` writes it), unless ``--no-preferences``: it needs the stored
``configs/preferences_tuning.yaml``.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from hydro_env.baselines.grid import write_yaml
from hydro_env.baselines.oracle import ENV, GRID_B, GRID_M, grid_results, survey_of
from hydro_env.baselines.preferences import best_fixed_rows, kept_of
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import SUITES, suite


def main(argv: list[str] | None = None) -> int:
    """Command line: compute and store the table of a named suite."""
    p = OneLineParser(prog="python -m hydro_env.tools.oracle_tables",
                      description="Best constant impedance per episode, in hindsight.")
    p.add_argument("--suite", choices=SUITES, default="test", help="the named suite (default test)")
    p.add_argument("--out", type=Path, default=None,
                   help="output YAML (default configs/oracle_const_<suite>.yaml)")
    p.add_argument("--no-preferences", action="store_true",
                   help="do not also write configs/preferences_<suite>.yaml (test and shift)")
    add_backend_arguments(p)
    a = p.parse_args(argv)
    executor = executor_from_args(a, p)
    out = a.out or Path("configs") / f"oracle_const_{a.suite}.yaml"
    tuned = None
    if a.suite in ("test", "shift") and not a.no_preferences:
        try:
            tuned = best_fixed_rows()
        except FileNotFoundError as exc:
            p.error(f"{exc} (or pass --no-preferences)")
    entries = suite(a.suite)
    t0 = time.perf_counter()
    with executor:
        pairs, results = grid_results(entries, executor=executor)
    rows, front = survey_of(entries, pairs, results)
    wall = time.perf_counter() - t0
    command = f"python -m hydro_env.tools.oracle_tables --suite {a.suite} --out {out}"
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
    if tuned is not None:
        from hydro_env.tools.preference_tables import write_table

        pref_out = Path("configs") / f"preferences_{a.suite}.yaml"
        episodes, res = kept_of(entries, results)
        write_table(a.suite, pref_out, f"{command} (the same grid run)", pairs, episodes, res,
                    tuned, wall)
    return 0


if __name__ == "__main__":
    run_command(main, "oracle_tables")
