"""Reproduce the paper's experiments: ``python -m hydro_env.tools.reproduce --out results/paper``.

Runs Figs. 7 and 11-14 (``configs/scenarios/paper_fig*.yaml``) with EDOBC alone and
with FICEDOB (the fuzzy scheduler at every 1 ms tick inside the compiled loop, as
in the paper), sensor noise on, and writes

- ``fig7.png``, ``fig11.png`` ... ``fig14.png``: panels laid out like the paper's
  (a) load command, (b) adjusted velocity command, (c) velocity tracking error,
  (d) load force with its band, EDOBC and FICEDOB overlaid;
- ``table6.md``: in the spirit of the paper's Table 6, per scenario and phase the
  velocity command, the stable adjusted velocity command and the stable load force
  (means over the last second of each phase), and the episode metrics;

and prints the table.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from tqdm import tqdm

from hydro_env import run_scenario
from hydro_env.baselines.fuzzy import FuzzyScheduler
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.plotting import format_table, save_trace_figure
from hydro_env.metrics import METRIC_NAMES
from hydro_env.sim import ScenarioResult

FIGURES = ("paper_fig7", "paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14")


def phases(res: ScenarioResult) -> list[tuple[float, float]]:
    """(start, end) of each constant-load phase of a scenario, s."""
    sc = res.episode.scenario
    times = [t for t, _ in sc.load.steps] + [sc.duration]
    return list(zip(times[:-1], times[1:], strict=True))


def phase_rows(name: str, runs: dict[str, ScenarioResult]) -> list[dict[str, object]]:
    """Stable values per phase: means over the last second of each phase."""
    rows = []
    first = next(iter(runs.values()))
    for k, (t0, t1) in enumerate(phases(first)):
        row: dict[str, object] = {"scenario": name, "phase": k + 1}
        tr = first.traces
        keep = (tr["t"] >= max(t0, t1 - 1.0)) & (tr["t"] < t1)
        row["u_l [V]"] = float(np.mean(tr["load_command"][keep]))
        row["command [mm/s]"] = 1e3 * float(np.mean(tr["velocity_command"][keep]))
        row["F_Ld [kN]"] = 1e-3 * float(np.mean(tr["load_force_nominal"][keep]))
        for label, res in runs.items():
            tr = res.traces
            row[f"{label} adjusted [mm/s]"] = 1e3 * float(np.mean(tr["velocity_adjusted"][keep]))
            row[f"{label} F_L [kN]"] = 1e-3 * float(np.mean(tr["load_force"][keep]))
        rows.append(row)
    return rows


def run_all(seed: int = 0, figures: tuple[str, ...] = FIGURES) -> dict[str, dict[str, ScenarioResult]]:
    """EDOBC and FICEDOB on each figure's scenario (noise on)."""
    fuzzy = FuzzyScheduler()
    out = {}
    for name in tqdm(figures, desc="paper figures", unit="scenario"):
        out[name] = {"EDOBC": run_scenario(name, impedance=False, seed=seed),
                     "FICEDOB": run_scenario(name, schedule=fuzzy, seed=seed)}
    return out


def main(argv: list[str] | None = None) -> int:
    """Command line."""
    parser = OneLineParser(prog="python -m hydro_env.tools.reproduce",
                           description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("results/paper"),
                        help="folder of the figures and table6.md (default results/paper)")
    parser.add_argument("--seed", type=int, default=0, help="sensor-noise seed")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    results = run_all(args.seed)
    stable, metrics = [], []
    for name, runs in results.items():
        short = name.replace("paper_", "")
        title = (f"{short}: EDOBC" if name == "paper_fig7" else f"{short}: EDOBC vs FICEDOB") + \
            " (sensor noise on)"
        shown = {"EDOBC": runs["EDOBC"].traces} if name == "paper_fig7" else \
            {label: r.traces for label, r in runs.items()}
        save_trace_figure(args.out / f"{short}.png", shown, title, valve=False)
        stable += phase_rows(short, runs)
        for label, res in runs.items():
            metrics.append({"scenario": short, "controller": label, **res.metrics})
    cols = list(stable[0].keys())
    text = ("# Paper reproduction (Table 6 style)\n\nStable values: means over the last second "
            "of each load phase, sensor noise on, seed "
            f"{args.seed}.\n\n{format_table(stable, cols)}\n\n## Episode metrics\n\n"
            f"{format_table(metrics, ['scenario', 'controller', *METRIC_NAMES])}\n")
    (args.out / "table6.md").write_text(text)
    print(text)
    print(f"figures and table6.md in {args.out}/")
    return 0


if __name__ == "__main__":
    run_command(main, "reproduce")
