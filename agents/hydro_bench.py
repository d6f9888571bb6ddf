"""``hydro-bench``: compare impedance schedulers with statistics and pictures.

    hydro-bench --policies fuzzy,edobc,best_fixed,models/ppo_scheduler.zip \\
        --suite validation --seeds 1 --jobs 2 --out results/bench

Policies (``--policies``, comma list): ``fuzzy`` (the paper's table), ``edobc``
(plain EDOBC, impedance off), ``best_fixed`` (``configs/best_fixed.yaml``),
``fixed:<m_c>,<b_c>``, or a path to an SB3 model ``.zip`` (with its sidecar).

Suites (``--suite``): ``paper`` (Figs. 7 and 11-14), ``validation`` (Figs. 11-14
and ``--train-draws`` seeded draws of ``train``, seeds 5000 on), a directory of
scenario YAMLs, or one YAML. Each fixed scenario runs with noise seeds
0 .. ``--seeds`` - 1; each train draw is one episode.

Writes, atomically (a temporary file renamed into place, so an interrupted run
leaves no half-written file): ``metrics.csv`` (one row per policy x scenario x
seed, the SPEC §9 metrics), ``summary.csv`` and ``report.md`` (per-policy means
with 95 % bootstrap CIs, the best of each column in bold), ``traces_<scenario>.png``
(paper-style panels, all policies overlaid, seed 0) and ``pareto.png``
(velocity RMSE against force violation, each policy with CI whiskers, and the
8 x 8 constant-impedance grid as a front, on the same episodes).
"""

from __future__ import annotations

import argparse
import csv
import io
import multiprocessing as mp
import os
import platform
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from hydro_env.metrics import METRIC_NAMES
from hydro_env.scenario import builtin_scenarios

PAPER = ("paper_fig7", "paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14")
VALIDATION_FIGS = ("paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14")
PARETO_EPISODES = 50  # episodes of the suite used for the Pareto plot and its grid front


class BenchError(Exception):
    """A bad argument: reported on one line with exit code 2."""


@dataclass(frozen=True)
class PolicySpec:
    """A parsed ``--policies`` entry."""

    name: str  # as shown in the tables
    kind: str  # fuzzy | edobc | best_fixed | fixed | model
    arg: Any = None


def parse_policies(text: str) -> list[PolicySpec]:
    """Parse the ``--policies`` list (``fixed:<m_c>,<b_c>`` spans two comma fields)."""
    tokens = [t.strip() for t in text.split(",") if t.strip()]
    specs: list[PolicySpec] = []
    i = 0
    while i < len(tokens):
        tok = tokens[i]
        if tok in ("fuzzy", "edobc", "best_fixed"):
            specs.append(PolicySpec(tok, tok))
        elif tok.startswith("fixed:"):
            if i + 1 >= len(tokens):
                raise BenchError(f"policy {tok!r}: expected fixed:<m_c>,<b_c>")
            try:
                m_c, b_c = float(tok[6:]), float(tokens[i + 1])
            except ValueError:
                raise BenchError(f"policy {tok},{tokens[i + 1]}: expected fixed:<m_c>,<b_c> with "
                                 "numbers") from None
            from baselines import FixedImpedance

            try:
                FixedImpedance(m_c, b_c)
            except ValueError as exc:
                raise BenchError(f"policy {tok},{tokens[i + 1]}: {exc}") from None
            specs.append(PolicySpec(f"fixed:{m_c:g},{b_c:g}", "fixed", (m_c, b_c)))
            i += 1
        elif tok.endswith(".zip") or Path(tok).exists():
            if not Path(tok).is_file():
                raise BenchError(f"policy {tok!r}: model file not found")
            specs.append(PolicySpec(Path(tok).stem, "model", str(Path(tok).resolve())))
        else:
            raise BenchError(f"unknown policy {tok!r} (fuzzy, edobc, best_fixed, "
                             "fixed:<m_c>,<b_c>, or a path to a .zip model)")
        i += 1
    if not specs:
        raise BenchError("no policies given")
    names = [s.name for s in specs]
    if len(set(names)) != len(names):
        raise BenchError(f"duplicate policies in {names}")
    return specs


def build_policy(spec: PolicySpec) -> tuple[Any, dict[str, Any]]:
    """The policy object and the env arguments it needs."""
    if spec.kind == "edobc":
        return None, {"impedance": False}
    if spec.kind == "fuzzy":
        from baselines import FuzzyScheduler

        return FuzzyScheduler(), {}
    if spec.kind == "best_fixed":
        from baselines import load_best_fixed

        return load_best_fixed(), {}
    if spec.kind == "fixed":
        from baselines import FixedImpedance

        return FixedImpedance(*spec.arg), {}
    from .scheduler import load_scheduler

    return load_scheduler(spec.arg), {}


def parse_suite(suite: str, seeds: int, train_draws: int) -> list[tuple[str, list[int]]]:
    """(scenario, seeds) pairs of a suite; unknown names and missing paths raise BenchError."""
    noise_seeds = list(range(seeds))
    if suite == "paper":
        return [(name, noise_seeds) for name in PAPER]
    if suite == "validation":
        return [(name, noise_seeds) for name in VALIDATION_FIGS] + \
            [("train", list(range(5000, 5000 + train_draws)))]
    path = Path(suite)
    if path.is_dir():
        files = sorted(path.glob("*.yaml")) + sorted(path.glob("*.yml"))
        if not files:
            raise BenchError(f"suite {suite!r}: no .yaml files in that directory")
        return [(str(f), noise_seeds) for f in files]
    if path.suffix in (".yaml", ".yml"):
        if not path.is_file():
            raise BenchError(f"suite {suite!r}: file not found")
        return [(str(path), noise_seeds)]
    if suite in builtin_scenarios():
        return [(suite, noise_seeds)]
    raise BenchError(f"unknown suite {suite!r} (paper, validation, a directory of YAMLs, or a "
                     "YAML file)")


def _check_scenarios(entries: list[tuple[str, list[int]]]) -> None:
    from hydro_env.randomize import load_scenario_source

    for name, _ in entries:
        try:
            load_scenario_source(name)
        except (ValueError, FileNotFoundError) as exc:
            raise BenchError(f"scenario {name!r}: {exc}") from None


def _scenario_label(name: str) -> str:
    return Path(name).stem


def single_threaded_worker() -> None:
    """Worker initializer: one numba thread per process (the processes share the cores)."""
    os.environ["NUMBA_NUM_THREADS"] = "1"


def run_job(job: tuple[PolicySpec, str, list[int], float]) -> list[dict[str, Any]]:
    """One policy on one scenario, all its seeds side by side; one row per seed."""
    from hydro_env.evaluation import episode_metrics_batch

    spec, scenario, seeds, agent_dt = job
    policy, kwargs = build_policy(spec)
    metrics = episode_metrics_batch(policy, scenario, seeds, agent_dt=agent_dt, **kwargs)
    return [{"policy": spec.name, "scenario": _scenario_label(scenario), "seed": s, **m}
            for s, m in zip(seeds, metrics, strict=True)]


def _atomic_write(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def _csv(rows: list[dict[str, Any]], cols: list[str]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({c: r[c] for c in cols})
    return buf.getvalue()


def summarize(rows: list[dict[str, Any]], policies: list[str]) -> list[dict[str, Any]]:
    """Per-policy means with 95 % bootstrap CIs of every metric."""
    from hydro_env.stats import bootstrap_ci

    out = []
    for p in policies:
        mine = [r for r in rows if r["policy"] == p]
        row: dict[str, Any] = {"policy": p, "episodes": len(mine)}
        for m in METRIC_NAMES:
            mean, lo, hi = bootstrap_ci([r[m] for r in mine])
            row[m], row[f"{m}_ci_low"], row[f"{m}_ci_high"] = mean, lo, hi
        out.append(row)
    return out


def report_markdown(summary: list[dict[str, Any]], title: str) -> str:
    """Markdown table of the summary; the best (lowest) mean of each column in bold."""
    lines = [f"# {title}", "", "Mean [95 % bootstrap CI] over all episodes; lower is better; "
             "the best of each column in **bold**.", "",
             "| policy | episodes | " + " | ".join(METRIC_NAMES) + " |",
             "|---|---|" + "---|" * len(METRIC_NAMES)]
    best = {m: min(r[m] for r in summary) for m in METRIC_NAMES}
    for r in summary:
        cells = []
        for m in METRIC_NAMES:
            cell = f"{r[m]:.4g} [{r[f'{m}_ci_low']:.4g}, {r[f'{m}_ci_high']:.4g}]"
            cells.append(f"**{cell}**" if r[m] == best[m] else cell)
        lines.append(f"| {r['policy']} | {r['episodes']} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _trace_figures(specs: list[PolicySpec], entries: list[tuple[str, list[int]]], out: Path,
                   agent_dt: float) -> list[Path]:
    from hydro_env import HydroImpedanceEnv
    from hydro_env.plotting import save_trace_figure

    paths = []
    for scenario, _ in entries:
        if scenario == "train":
            continue  # a distribution: no single trace to show
        runs = {}
        for spec in specs:
            policy, kwargs = build_policy(spec)
            env = HydroImpedanceEnv(scenario=scenario, render_mode="rgb_array", agent_dt=agent_dt,
                                    **kwargs)
            obs, _ = env.reset(seed=0)
            while True:
                a = np.zeros(2, np.float32) if policy is None else policy.predict(obs)[0]
                obs, _, term, trunc, _ = env.step(a)
                if term or trunc:
                    break
            runs[spec.name] = env.traces()
        label = _scenario_label(scenario)
        paths.append(save_trace_figure(out / f"traces_{label}.png", runs,
                                       f"{label}: all policies (seed 0)", valve=True))
    return paths


def _pareto(rows: list[dict[str, Any]], specs: list[PolicySpec],
            entries: list[tuple[str, list[int]]], out: Path, agent_dt: float) -> Path:
    """Velocity RMSE vs force violation on the suite's first PARETO_EPISODES episodes."""
    from baselines import FixedImpedance
    from hydro_env.evaluation import episode_metrics_batch
    from hydro_env.params import ImpedanceParams
    from hydro_env.plotting import plt
    from hydro_env.stats import bootstrap_ci

    chosen: list[tuple[str, int]] = []
    for scenario, seeds in entries:
        for s in seeds:
            if len(chosen) < PARETO_EPISODES:
                chosen.append((_scenario_label(scenario), s))
    keep = set(chosen)
    imp = ImpedanceParams.default()
    grid = [(m, b) for m in np.linspace(imp.m_c_min, imp.m_c_max, 8)
            for b in np.linspace(imp.b_c_min, imp.b_c_max, 8)]
    front_v = np.zeros(len(grid))
    front_f = np.zeros(len(grid))
    count = 0
    for scenario, seeds in entries:
        label = _scenario_label(scenario)
        use = [s for s in seeds if (label, s) in keep]
        if not use:
            continue
        for s in use:  # all 64 grid points side by side, one env per point
            policy = _GridPolicy([FixedImpedance(m, b).action for m, b in grid])
            ms = episode_metrics_batch(policy, scenario, [s] * len(grid), agent_dt=agent_dt)
            front_v += [m["velocity_rmse_mm_s"] for m in ms]
            front_f += [m["force_violation_rms_kN"] for m in ms]
            count += 1
    front_v /= count
    front_f /= count
    fig, ax = plt.subplots(figsize=(7.0, 5.0), constrained_layout=True)
    ax.scatter(front_v, front_f, s=12, color="0.6", label="constant (m_c, b_c), 8 x 8 grid")
    order = np.argsort(front_v)
    pareto_v, pareto_f, best = [], [], np.inf
    for i in order:
        if front_f[i] < best:
            best = front_f[i]
            pareto_v.append(front_v[i])
            pareto_f.append(front_f[i])
    ax.plot(pareto_v, pareto_f, color="0.3", lw=1.0, label="front of the grid")
    for spec in specs:
        mine = [r for r in rows if r["policy"] == spec.name and (r["scenario"], r["seed"]) in keep]
        v = bootstrap_ci([r["velocity_rmse_mm_s"] for r in mine])
        f = bootstrap_ci([r["force_violation_rms_kN"] for r in mine])
        ax.errorbar(v[0], f[0], xerr=[[v[0] - v[1]], [v[2] - v[0]]],
                    yerr=[[f[0] - f[1]], [f[2] - f[0]]], fmt="o", capsize=3, label=spec.name)
    ax.set_xlabel("velocity_rmse_mm_s")
    ax.set_ylabel("force_violation_rms_kN")
    ax.set_title(f"Pareto plot on the suite's first {len(chosen)} episodes (95 % CI whiskers)")
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=8)
    path = out / "pareto.png"
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


class _GridPolicy:
    """Environment i gets constant action i (the grid front in one vector run)."""

    def __init__(self, actions: list[np.ndarray]) -> None:
        self.actions = np.array(actions, dtype=np.float32)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        return self.actions, state


def run(policies: str, suite: str, seeds: int = 1, rate: int = 100, jobs: int = 1,
        out: str | Path = "results/bench", overwrite: bool = False, train_draws: int = 1000,
        figures: bool = True, progress: bool = True) -> list[dict[str, Any]]:
    """Run the benchmark; returns the summary rows. Raises BenchError on bad input."""
    if seeds < 1:
        raise BenchError(f"--seeds must be >= 1, got {seeds}")
    if jobs < 1:
        raise BenchError(f"--jobs must be >= 1, got {jobs}")
    if rate not in (100, 1000):
        raise BenchError(f"--rate must be 100 or 1000, got {rate}")
    specs = parse_policies(policies)
    entries = parse_suite(suite, seeds, train_draws)
    _check_scenarios(entries)
    out = Path(out)
    if out.exists() and not overwrite:
        raise BenchError(f"output directory {out} exists; pass --overwrite to replace its files")
    out.mkdir(parents=True, exist_ok=True)
    agent_dt = 1.0 / rate
    job_list = [(spec, scenario, s, agent_dt) for spec in specs for scenario, s in entries]
    rows: list[dict[str, Any]] = []
    t0 = time.perf_counter()
    bar = tqdm(total=len(job_list), desc="hydro-bench", unit="job", disable=not progress)
    if jobs == 1:
        for job in job_list:
            rows += run_job(job)
            bar.update()
    else:
        with ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn"),
                                 initializer=single_threaded_worker) as pool:
            for result in pool.map(run_job, job_list):
                rows += result
                bar.update()
    bar.close()
    cols = ["policy", "scenario", "seed", *METRIC_NAMES]
    _atomic_write(out / "metrics.csv", _csv(rows, cols))
    summary = summarize(rows, [s.name for s in specs])
    scols = ["policy", "episodes"] + [c for m in METRIC_NAMES
                                      for c in (m, f"{m}_ci_low", f"{m}_ci_high")]
    _atomic_write(out / "summary.csv", _csv(summary, scols))
    title = (f"hydro-bench: suite {suite}, {len(rows) // len(specs)} episodes per policy, "
             f"{rate} Hz, {time.strftime('%Y-%m-%d')}, {platform.machine()} "
             f"{os.cpu_count()} cores")
    text = report_markdown(summary, title)
    if figures:
        pics = _trace_figures(specs, entries, out, agent_dt)
        pics.append(_pareto(rows, specs, entries, out, agent_dt))
        text += "\n" + "\n".join(f"![{p.stem}]({p.name})" for p in pics) + "\n"
    text += f"\n({time.perf_counter() - t0:.0f} s)\n"
    _atomic_write(out / "report.md", text)
    return summary


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``hydro-bench``."""
    p = argparse.ArgumentParser(prog="hydro-bench", description="Compare impedance schedulers.")
    p.add_argument("--policies", default="fuzzy,edobc,best_fixed",
                   help="comma list: fuzzy, edobc, best_fixed, fixed:<m_c>,<b_c>, or a .zip model")
    p.add_argument("--suite", default="paper",
                   help="paper, validation, a directory of scenario YAMLs, or one YAML")
    p.add_argument("--seeds", type=int, default=1, help="noise seeds per fixed scenario")
    p.add_argument("--train-draws", type=int, default=1000,
                   help="train draws in the validation suite (seeds 5000 on)")
    p.add_argument("--rate", type=int, default=100, choices=(100, 1000),
                   help="scheduler rate, Hz (the env's agent_dt = 1/rate)")
    p.add_argument("--jobs", type=int, default=1, help="parallel worker processes")
    p.add_argument("--out", default="results/bench", help="output directory")
    p.add_argument("--overwrite", action="store_true", help="write into an existing --out")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    a = p.parse_args(argv)
    try:
        summary = run(a.policies, a.suite, a.seeds, a.rate, a.jobs, a.out, a.overwrite,
                      a.train_draws, not a.no_figures)
    except BenchError as exc:
        print(f"hydro-bench: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("hydro-bench: interrupted; no result file was written half-way", file=sys.stderr)
        return 130
    print((Path(a.out) / "report.md").read_text().split("\n\n![")[0])
    print(f"wrote {a.out}/metrics.csv, summary.csv, report.md" +
          ("" if a.no_figures else " and figures"))
    del summary
    return 0


if __name__ == "__main__":
    sys.exit(main())
