"""``make demo``: the paper's scenarios, EDOBC against EDOBC + impedance, as PNG plots.

Run ``python -m hydro_env.demo --out results/demo``. Writes one figure per scenario
and prints the SPEC §9 metrics. The impedance runs use the constant default schedule
(m_c = 550 N*s^2/m, b_c = 2.4e6 N*s/m); the fuzzy scheduler comes with the baselines.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from tqdm import tqdm

from .metrics import METRIC_NAMES
from .plotting import format_table, save_trace_figure
from .scenario import builtin_scenarios
from .sim import run_scenario

DEFAULT_SCENARIOS = ("paper_fig7", "paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14")


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit code."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("results/demo"), help="output folder")
    parser.add_argument("--scenarios", default=",".join(DEFAULT_SCENARIOS),
                        help="comma list of built-in names or YAML paths")
    parser.add_argument("--seed", type=int, default=0, help="sensor-noise seed")
    parser.add_argument("--ideal-sensors", action="store_true", help="turn sensor noise off")
    args = parser.parse_args(argv)
    names = [s for s in args.scenarios.split(",") if s]
    for name in names:
        if not name.endswith((".yaml", ".yml")) and name not in builtin_scenarios():
            print(f"hydro_env.demo: unknown scenario {name!r}", file=sys.stderr)
            return 2
    args.out.mkdir(parents=True, exist_ok=True)
    rows = []
    t0 = time.perf_counter()
    for name in tqdm(names, desc="scenarios", unit="scenario"):
        runs = {}
        for label, impedance in (("EDOBC", False), ("EDOBC + impedance", True)):
            res = run_scenario(name, impedance=impedance, sensor_noise=not args.ideal_sensors,
                               seed=args.seed)
            runs[label] = res.traces
            rows.append({"scenario": res.episode.scenario.name, "controller": label,
                         **res.metrics})
        png = save_trace_figure(args.out / f"{Path(name).stem}.png", runs,
                                f"{Path(name).stem}: EDOBC vs EDOBC + impedance (constant "
                                "m_c = 550, b_c = 2.4e6)")
        tqdm.write(f"wrote {png}")
    print(format_table(rows, ["scenario", "controller", *METRIC_NAMES]))
    print(f"done in {time.perf_counter() - t0:.1f} s; figures in {args.out}/")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
