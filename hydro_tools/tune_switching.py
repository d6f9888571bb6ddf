"""``python -m hydro_env.tools.tune_switching``: tune the switching impedance of
:mod:`hydro_env.baselines.switching` and write ``configs/switching.yaml``.

    python -m hydro_env.tools.tune_switching --seeds 200
"""

from __future__ import annotations

import time
from pathlib import Path

from hydro_env.baselines.grid import write_yaml
from hydro_env.baselines.switching import DEFAULT_PATH, tune
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import TUNING_SEEDS


def main(argv: list[str] | None = None) -> int:
    """Command line: tune the rule and write the YAML."""
    p = OneLineParser(prog="python -m hydro_env.tools.tune_switching",
                      description="Grid-tune the two-constant switching impedance.")
    p.add_argument("--masses", default="1,3,10,30,100,300,1000,3000,10000",
                   help="comma list of m_c values, N*s^2/m")
    p.add_argument("--grid-b", type=int, default=13, help="log points along b_c (>= 2)")
    p.add_argument("--seeds", type=int, default=len(TUNING_SEEDS), help="train draws")
    p.add_argument("--sweeps", type=int, default=3, help="coordinate sweeps at most")
    p.add_argument("--preference", type=float, default=None,
                   help="tune for this trade-off lambda in [0, 1] (w_v = 2(1 - lambda), w_F = "
                        "2 lambda), starting from its best_fixed in configs/preferences_tuning.yaml "
                        "(default: the default weighting, from configs/best_fixed.yaml)")
    p.add_argument("--out", type=Path, default=None,
                   help=f"output YAML (default configs/{DEFAULT_PATH}, or with --preference "
                        "configs/switching_preference_<lambda>.yaml)")
    add_backend_arguments(p)
    a = p.parse_args(argv)
    executor = executor_from_args(a, p)
    start = None
    if a.preference is not None:
        if not 0.0 <= a.preference <= 1.0:
            p.error(f"--preference must be in [0, 1], got {a.preference:g}")
        from hydro_env.baselines.preferences import best_fixed_rows, table_path

        try:
            rows = [r for r in best_fixed_rows() if r["preference"] == a.preference]
        except FileNotFoundError as exc:
            p.error(str(exc))
        if not rows:
            p.error(f"--preference {a.preference:g} is not in {table_path('tuning')}'s "
                    "preference set")
        start = (rows[0]["m_c"], rows[0]["b_c"], rows[0]["b_c"])
    if a.out is None:
        a.out = Path("configs") / (DEFAULT_PATH if a.preference is None
                                   else f"switching_preference_{a.preference:g}.yaml")
    try:
        masses = [float(m) for m in a.masses.split(",") if m.strip()]
    except ValueError:
        p.error(f"--masses: expected numbers, got {a.masses!r}")
    n = len(TUNING_SEEDS)
    if not masses or a.grid_b < 2 or not 1 <= a.seeds <= n or a.sweeps < 1:
        p.error(f"need masses, --grid-b >= 2, --seeds in 1..{n} and --sweeps >= 1")
    t0 = time.perf_counter()
    with executor:
        result = tune(masses, a.grid_b, a.seeds, a.sweeps, start=start, preference=a.preference,
                      executor=executor)
    wall = time.perf_counter() - t0
    command = (f"python -m hydro_env.tools.tune_switching --masses {a.masses} --grid-b {a.grid_b} "
               f"--seeds {a.seeds} --sweeps {a.sweeps}"
               + (f" --preference {a.preference:g}" if a.preference is not None else "")
               + f" --out {a.out}")
    header = ("# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.\n"
              f"# Produced by: {command}\n"
              "# Tuned on train draws only, HydroImpedance-v2 defaults"
              + ("" if a.preference is None else f" at preference {a.preference:g}")
              + f" ({wall:.0f} s wall).\n")
    body = {"command": command, **({} if a.preference is None else {"preference": a.preference}),
            **result}
    write_yaml(a.out, header, body)
    print(f"switching: m_c = {result['m_c']:g}, b_over = {result['b_over']:g}, "
          f"b_under = {result['b_under']:g}, mean cost {result['total_cost']:.4g} ({wall:.0f} s); "
          f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    run_command(main, "tune_switching")
