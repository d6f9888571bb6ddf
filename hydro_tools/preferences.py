"""``python -m hydro_env.tools.preferences``: the baselines at every preference of the set.

    python -m hydro_env.tools.preferences --suite tuning   # best_fixed per preference
    python -m hydro_env.tools.preferences --suite test     # oracle_const per preference
    python -m hydro_env.tools.preferences --suite shift

One run of the 11 x 25 constant grid over the suite's episodes serves every preference
(:mod:`hydro_env.baselines.preferences`). ``tuning`` (the ``train`` tuning draws,
seeds 1000-1199) chooses each preference's ``best_fixed`` and writes
``configs/preferences_tuning.yaml``; a reporting suite needs that file and writes, per
preference, every episode's ``oracle_const`` and the suite's cost of that preference's
``best_fixed`` to ``configs/preferences_<suite>.yaml``, with which preferences are *open*
(``oracle_const`` at most 0.85 x ``best_fixed``).
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from hydro_env.baselines.grid import write_yaml
from hydro_env.baselines.oracle import ENV, GRID_B, GRID_M
from hydro_env.baselines.preferences import (
    best_fixed_per_preference,
    grid_run,
    suite_per_preference,
)
from hydro_env.tools.outdir import OneLineParser
from hydro_env.tools.protocol import OPEN_RATIO, PREFERENCES, TUNING_SEEDS, suite
from hydro_env.yaml_files import config_dir, read_yaml

CHOICES = ("tuning", "test", "shift")


def stored_path(name: str) -> Path:
    """The stored table of ``name`` (``tuning``, ``test`` or ``shift``)."""
    return config_dir() / f"preferences_{name}.yaml"


def main(argv: list[str] | None = None) -> int:
    """Command line: compute and store one suite's table."""
    p = OneLineParser(prog="python -m hydro_env.tools.preferences",
                      description="best_fixed and oracle_const at every preference of the set, "
                                  "from one run of the constant grid.")
    p.add_argument("--suite", choices=CHOICES, default="tuning",
                   help="tuning (choose best_fixed per preference), test or shift (default tuning)")
    p.add_argument("--out", type=Path, default=None,
                   help="output YAML (default configs/preferences_<suite>.yaml)")
    a = p.parse_args(argv)
    out = a.out or Path("configs") / f"preferences_{a.suite}.yaml"
    command = f"python -m hydro_env.tools.preferences --suite {a.suite} --out {out}"
    tuned = None
    if a.suite != "tuning":
        source = stored_path("tuning")
        if not source.is_file():
            print(f"preferences: {source} is missing: run --suite tuning first", file=sys.stderr)
            return 2
        tuned = read_yaml(source)["best_fixed"]
    entries = [("train", list(TUNING_SEEDS))] if a.suite == "tuning" else suite(a.suite)
    t0 = time.perf_counter()
    pairs, episodes, res = grid_run(entries)
    wall = time.perf_counter() - t0
    body: dict = {"command": command, "suite": a.suite, "grid": [GRID_M, GRID_B], "env": ENV,
                  "preferences": list(PREFERENCES)}
    if tuned is None:
        body["best_fixed"] = best_fixed_per_preference(pairs, res)
        lines = [f"  preference {r['preference']:g}: best_fixed ({r['m_c']:.4g}, {r['b_c']:.4g}) "
                 f"cost {r['total_cost']:.4g}" for r in body["best_fixed"]]
        what = "best_fixed per preference, on the train tuning draws (seeds 1000..1199)"
    else:
        rows = suite_per_preference(pairs, episodes, res, tuned)
        for r in rows:
            r["open"] = bool(r["ratio"] <= OPEN_RATIO)
        body["per_preference"] = rows
        lines = [f"  preference {r['preference']:g}: oracle_const {r['oracle_const']:.4g}, "
                 f"best_fixed {r['best_fixed']:.4g} ({r['ratio']:.3f}x){', open' if r['open'] else ''}"
                 for r in rows]
        what = (f"oracle_const and best_fixed per preference on the {a.suite} suite; open: "
                f"oracle_const <= {OPEN_RATIO:g} x best_fixed")
    header = (f"# {what}.\n# One run of the {GRID_M} x {GRID_B} constant grid serves every "
              "preference (the weights do not change an episode).\n"
              f"# Produced by: {command} ({wall:.0f} s wall).\n")
    write_yaml(out, header, body)
    print("\n".join(lines))
    print(f"wrote {out} ({wall:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
