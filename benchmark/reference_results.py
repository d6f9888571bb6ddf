"""The reference results: read a results folder, compute rliable's statistics over seeds,
write the reference table and its figures (``python -m hydro_env.tools.reference_runs report``).

A results folder holds one folder per algorithm, ``<label>/``, with one folder per seed,
``seed_<n>/``, each with two CSV files (docs/benchmark.md "Reference results"):

- ``curve.csv`` (hydro_env.agents.train.CURVE_COLUMNS): one row per validation;
- ``evaluation.csv`` (hydro_env.agents.train.EVALUATION_COLUMNS): the final model's
  episodes on ``test`` and ``shift``.

``baselines/<name>/evaluation.csv`` holds the baselines (``best_fixed``, ``fuzzy``) on the
same episodes, and on ``validation`` for the curves' horizontal lines. An optional
``<label>/about.yaml`` describes the runs (recipe, budget, command, date, machine).

Per suite, each run's score on a task (a scenario of the suite) is the **oracle ratio**:
``oracle_const``'s mean cost there (the best constant per episode in hindsight,
``configs/oracle_const_<suite>.yaml``) divided by the run's. It is 1 at ``oracle_const``,
0.5 at twice its cost, above 1 for a scheduler that varies the impedance better than any
constant, and never below 0, so that tasks of different scales can be pooled. (The
protocol's normalized score, 0 = ``fuzzy`` and 100 = ``oracle_const`` over a whole suite,
is unbounded per task: on the ``shift`` family ``slow_light`` ``fuzzy`` costs 0.295 and
``oracle_const`` 0.277, and a TD3 seed that cost 208.8 there scored -1.16 million.)
rliable gives the IQM, mean and
optimality gap over runs x tasks, the probability of improvement over each baseline and
the performance profiles, all with stratified bootstrap intervals
(:mod:`hydro_env.benchmark.stats`).
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.metrics import CONSTRAINT_BUDGETS, METRIC_NAMES, within_budget

from . import stats
from .outdir import StagedFiles
from .results_files import SCHEMAS, read_about, read_rows

#: The suites of the reference table, in its order
SUITES = ("test", "shift")
#: The baselines every algorithm is compared with
BASELINES = ("best_fixed", "fuzzy")
#: The columns a curve.csv must have (the rest of hydro_env.agents.train.CURVE_COLUMNS may
#: be absent or empty in an outside group's files)
CURVE_REQUIRED = ("steps", "training_time_s", "total_cost", "velocity_term", "force_term")
#: The columns an evaluation.csv must have
EVALUATION_REQUIRED = ("suite", "scenario", "seed", "total_cost", "velocity_term", "force_term",
                       "velocity_rmse_mm_s", "constraint_rate")


@dataclass
class Run:
    """One seed of one algorithm, as its files hold it."""

    seed: str  # the folder's name, seed_<n>
    curve: list[dict[str, float]]  # rows of curve.csv (numbers)
    episodes: dict[str, dict[tuple[str, int], dict[str, float]]]  # suite -> episode -> metrics


@dataclass
class Algorithm:
    """The runs of one algorithm (or one baseline: a single run without a curve)."""

    label: str
    runs: list[Run] = field(default_factory=list)
    about: dict[str, Any] = field(default_factory=dict)


def read_curve(path: Path) -> list[dict[str, float]]:
    """A curve.csv as numbers (an empty cell of an optional column is NaN), rows by steps,
    read by the results files' one reader (:func:`~.results_files.read_rows`); a bad file
    is a ValueError naming it and the line."""
    rows = read_rows(path, SCHEMAS["curve.csv"], required=CURVE_REQUIRED)
    return sorted(({k: float(v) for k, v in r.items()} for r in rows), key=lambda r: r["steps"])


def read_episodes(path: Path, by: str = "suite",
                  metrics: tuple[str, ...] = EVALUATION_REQUIRED[3:]
                  ) -> dict[str, dict[tuple[str, int], dict[str, float]]]:
    """A file of episodes (an evaluation.csv, ``by="suite"``; hydro-bench's metrics.csv,
    ``by="policy"``) grouped by column ``by`` and episode (scenario, seed): every column of
    ``metrics`` present and a finite, non-negative number (the other metrics as the file
    has them, checked alike where given), no episode twice in a group. Read by the
    results files' one reader (:func:`~.results_files.read_rows`); a bad file is a
    ValueError naming it and the line."""
    schema = SCHEMAS["evaluation.csv" if by == "suite" else "metrics.csv"]
    out: dict[str, dict[tuple[str, int], dict[str, float]]] = defaultdict(dict)
    for i, r in enumerate(read_rows(path, schema, required=(by, "scenario", "seed", *metrics))):
        key = (r["scenario"], r["seed"])
        if key in out[r[by]]:
            raise ValueError(f"{path}: line {i + 2}: episode {key} of {r[by]} appears twice")
        out[r[by]][key] = {k: float(r[k]) for k in METRIC_NAMES if k in r}
    return dict(out)


def read_evaluation(path: Path) -> dict[str, dict[tuple[str, int], dict[str, float]]]:
    """An evaluation.csv by suite and episode (:func:`read_episodes`)."""
    return read_episodes(path, "suite")


def load_results(folder: Path) -> tuple[dict[str, Algorithm], dict[str, Algorithm]]:
    """The algorithms and the baselines of a results folder (folders without runs are
    skipped; a run without both files is a ValueError naming it)."""
    folder = Path(folder)
    if not folder.is_dir():
        raise FileNotFoundError(f"{folder}: no such results folder")
    algos: dict[str, Algorithm] = {}
    for d in sorted(p for p in folder.iterdir() if p.is_dir() and not p.name.startswith(".")):
        if d.name == "baselines":
            continue
        runs = []
        for s in sorted((p for p in d.iterdir() if p.is_dir() and p.name.startswith("seed_")),
                        key=lambda p: (len(p.name), p.name)):
            files = [s / "curve.csv", s / "evaluation.csv"]
            missing = [f.name for f in files if not f.is_file()]
            if missing:
                raise ValueError(f"{s}: lacks {', '.join(missing)} (an unfinished run? "
                                 "finish it or move it out of the folder)")
            runs.append(Run(s.name, read_curve(files[0]), read_evaluation(files[1])))
        if runs:
            about = read_about(d / "about.yaml") if (d / "about.yaml").is_file() else {}
            algos[d.name] = Algorithm(d.name, runs, about)
    bases: dict[str, Algorithm] = {}
    for name in BASELINES:
        path = folder / "baselines" / name / "evaluation.csv"
        if not path.is_file():
            raise FileNotFoundError(f"{path}: the baselines are missing (the run command "
                                    "writes them last)")
        bases[name] = Algorithm(name, [Run("seed_0", [], read_evaluation(path))])
    if not algos:
        raise ValueError(f"{folder}: no algorithm folder with runs")
    return algos, bases


# --------------------------------------------------------------------------- statistics


def tasks_of(bases: dict[str, Algorithm], suite: str) -> dict[str, list[tuple[str, int]]]:
    """The tasks of a suite (its scenarios, in the baselines' file order) and their
    episodes."""
    out: dict[str, list[tuple[str, int]]] = {}
    for key in bases["fuzzy"].runs[0].episodes[suite]:
        out.setdefault(key[0], []).append(key)
    return out


def task_means(run: Run, suite: str, tasks: dict[str, list[tuple[str, int]]],
               metric: str, where: str) -> np.ndarray:
    """A run's mean of ``metric`` on each task; its episodes must be the suite's."""
    eps = run.episodes.get(suite, {})
    want = {k for keys in tasks.values() for k in keys}
    if set(eps) != want:
        raise ValueError(f"{where}/{run.seed}: its {suite} episodes are not the suite's "
                         f"({len(eps)} of {len(want)}, {len(set(eps) - want)} foreign)")
    return np.array([np.mean([eps[k][metric] for k in keys]) for keys in tasks.values()])


def suite_mean(run: Run, suite: str, metric: str) -> float:
    """The mean of ``metric`` over every episode of a suite (the protocol's aggregate)."""
    return float(np.mean([m[metric] for m in run.episodes[suite].values()]))


def within_fraction(run: Run, suite: str, budget: float) -> float:
    """The fraction of a run's episodes within a constraint budget."""
    return float(np.mean([within_budget(m, budget) for m in run.episodes[suite].values()]))


@dataclass
class SuiteStats:
    """Everything the table shows of one suite."""

    scores: dict[str, np.ndarray]  # (runs, tasks) normalized scores, algorithms and baselines
    aggregates: dict[str, dict[str, tuple[float, float, float]]]
    cost: dict[str, dict[str, tuple[float, float, float]]]  # IQM and mean over seeds of the
    # suite's mean cost (the aggregates of a (seeds, 1) matrix)
    objectives: dict[str, tuple[float, float, float]]  # velocity_nrms, force_nrms, velocity mm/s
    within: dict[str, tuple[float, ...]]  # fraction within each budget, mean over seeds
    improvement: dict[str, dict[str, tuple[float, float, float]]]  # baseline -> algo -> P


def suite_stats(algos: dict[str, Algorithm], bases: dict[str, Algorithm], suite: str,
                oracle: Run, reps: int = stats.RLIABLE_REPS) -> SuiteStats:
    """rliable's statistics of every algorithm (and the baselines: ``fuzzy`` and any of
    :data:`BASELINES`) on one suite. ``oracle``: oracle_const's episodes of the suite (its
    ``total_cost``; the stored table, ``configs/oracle_const_<suite>.yaml``)."""
    tasks = tasks_of(bases, suite)
    oracle_costs = task_means(oracle, suite, tasks, "total_cost", "oracle_const")
    everyone = {**algos, **bases}
    scores = {name: np.stack([oracle_costs / task_means(r, suite, tasks, "total_cost", name)
                              for r in a.runs])
              for name, a in everyone.items()}
    costs = {name: np.array([suite_mean(r, suite, "total_cost") for r in a.runs])
             for name, a in everyone.items()}
    objectives = {}
    for name, a in everyone.items():
        v = np.mean([math.sqrt(suite_mean(r, suite, "velocity_term")) for r in a.runs])
        f = np.mean([math.sqrt(suite_mean(r, suite, "force_term")) for r in a.runs])
        mm = np.mean([suite_mean(r, suite, "velocity_rmse_mm_s") for r in a.runs])
        objectives[name] = (float(v), float(f), float(mm))
    within = {name: tuple(float(np.mean([within_fraction(r, suite, b) for r in a.runs]))
                          for b in CONSTRAINT_BUDGETS) for name, a in everyone.items()}
    improvement = {b: stats.probability_of_improvement(
        {name: (scores[name], scores[b]) for name in algos}, reps=reps) for b in bases}
    cost = stats.aggregates({k: v.reshape(-1, 1) for k, v in costs.items()}, reps=reps)
    return SuiteStats(scores, stats.aggregates(scores, reps=reps), cost, objectives, within,
                      improvement)


# --------------------------------------------------------------------------- the table


def _ci(v: tuple[float, float, float], fmt: str = ".3g") -> str:
    return f"{v[0]:{fmt}} [{v[1]:{fmt}}, {v[2]:{fmt}}]"


def _training(a: Algorithm) -> tuple[int, float]:
    """The budget (steps of the final rows; they must agree) and the mean wall time per
    seed in minutes (validations excluded)."""
    finals = [r.curve[-1] for r in a.runs if r.curve]
    steps = {int(f["steps"]) for f in finals}
    return (max(steps) if steps else 0,
            float(np.mean([f["training_time_s"] for f in finals])) / 60.0 if finals else 0.0)


#: The line above the reference table
TABLE_NOTE = ("Oracle ratio: oracle_const's mean total_cost on a scenario divided by the run's "
              "(1 = oracle_const). IQM, mean and optimality gap over seeds x scenarios, and the "
              "probability of improvement P(> X) per scenario averaged over them, with 95 % "
              f"stratified bootstrap intervals ({stats.RLIABLE_REPS} resamples; rliable). "
              "total_cost: the suite's mean over its episodes, IQM and mean over seeds. The "
              "objectives and the fractions within each budget: means over seeds. Minutes: "
              "training wall time per seed, validations excluded.")


def table_text(algos: dict[str, Algorithm], per_suite: dict[str, SuiteStats]) -> str:
    """The reference table (Markdown): one block per suite, one row per algorithm, then
    the baselines."""
    lines = [TABLE_NOTE, ""]
    for suite, st in per_suite.items():
        lines += [f"**{suite}**", "",
                  "| algorithm | seeds | steps | minutes per seed | IQM oracle ratio [95 % CI] | "
                  "mean oracle ratio [95 % CI] | optimality gap [95 % CI] | "
                  "IQM total_cost [95 % CI] | mean total_cost [95 % CI] | "
                  "velocity_rmse_mm_s | velocity_nrms | force_nrms | within 25 | within 250 | "
                  "P(> best_fixed) [95 % CI] | P(> fuzzy) [95 % CI] |",
                  "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
        for name in [*algos, *(b for b in BASELINES if b in st.aggregates)]:
            ag, obj, wi = st.aggregates[name], st.objectives[name], st.within[name]
            if name in algos:
                steps, minutes = _training(algos[name])
                head = (f"| {name} | {len(algos[name].runs)} | {steps:,} | {minutes:.1f} |"
                        if steps else f"| {name} | {len(algos[name].runs)} | | |")
                pis = " | ".join(_ci(st.improvement[b][name], ".2f") if b in st.improvement
                                 else "" for b in BASELINES)
            else:
                head = f"| {name} (baseline) | 1 | | |"
                pis = " | "
            lines.append(f"{head} {_ci(ag['iqm'])} | {_ci(ag['mean'])} | "
                         f"{_ci(ag['optimality_gap'])} | {_ci(st.cost[name]['iqm'], '.4g')} | "
                         f"{_ci(st.cost[name]['mean'], '.4g')} | "
                         f"{obj[2]:.3g} | {obj[0]:.3g} | {obj[1]:.3g} | {wi[0]:.2f} | {wi[1]:.2f} | "
                         f"{pis} |")
        lines.append("")
    return "\n".join(lines)


def reference_name(a: Algorithm) -> str:
    """An algorithm's name in docs/results.md's reference table, ``ppo (reference, 500k)``: its
    label and budget, so that a reference run never reads as the shipped model of the same
    algorithm (``ppo``, 4M steps)."""
    budget = a.about.get("timesteps")
    if isinstance(budget, int) and budget > 0:
        size = f"{budget / 1e6:g}M" if budget >= 1_000_000 else f"{budget / 1e3:g}k"
        return f"{a.label} (reference, {size})"
    return f"{a.label} (reference)"


def readme_table(algos: dict[str, Algorithm], per_suite: dict[str, SuiteStats]) -> str:
    """docs/results.md's reference table (Markdown): one row per algorithm, then the baselines,
    with both suites side by side (``test`` and ``shift``, in that order)."""
    t, sh = per_suite["test"], per_suite["shift"]
    lines = ["| algorithm | seeds | steps | min per seed | test: IQM oracle ratio | test: "
             "total_cost, IQM / mean [95 % CI] | shift: IQM oracle ratio | shift: total_cost, "
             "IQM / mean | test: velocity / force nrms | test: within 25 / 250 | P(> best_fixed): "
             "test / shift |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name in [*algos, *(b for b in BASELINES if b in t.aggregates)]:
        if name in algos:
            steps, minutes = _training(algos[name])
            head = (f"| {reference_name(algos[name])} | {len(algos[name].runs)} | {steps:,} | "
                    f"{minutes:.1f} |")
            pis = f"{t.improvement['best_fixed'][name][0]:.2f} / " \
                  f"{sh.improvement['best_fixed'][name][0]:.2f}"
        else:
            head, pis = f"| {name} (baseline) | 1 | | |", ""
        lines.append(
            f"{head} {_ci(t.aggregates[name]['iqm'], '.2f')} | "
            f"{t.cost[name]['iqm'][0]:.4g} / {_ci(t.cost[name]['mean'], '.4g')} | "
            f"{_ci(sh.aggregates[name]['iqm'], '.2f')} | "
            f"{sh.cost[name]['iqm'][0]:.4g} / {_ci(sh.cost[name]['mean'], '.4g')} | "
            f"{t.objectives[name][0]:.3g} / {t.objectives[name][1]:.3g} | "
            f"{t.within[name][0]:.2f} / {t.within[name][1]:.2f} | {pis} |")
    return "\n".join(lines) + "\n"


def preference_table(folder: Path, bases: dict[str, Algorithm]) -> str:
    """CAPQL (or any run with ``evaluation_preferences.csv``) at each preference: mean
    total_cost over seeds on each suite, beside best_fixed's at that preference (its
    metrics re-weighted: the objectives do not depend on the preference)."""
    from hydro_env.metrics import cost_at

    lines = []
    for d in sorted(folder.iterdir()):
        files = sorted(d.glob("seed_*/evaluation_preferences.csv"))
        if not files:
            continue
        per: dict[tuple[str, float], list[float]] = defaultdict(list)
        for f in files:
            sums: dict[tuple[str, float], list[float]] = defaultdict(list)
            for r in read_rows(f, SCHEMAS["evaluation_preferences.csv"]):
                sums[(r["suite"], r["preference"])].append(r["total_cost"])
            for k, v in sums.items():
                per[k].append(float(np.mean(v)))
        lines += [f"**{d.name} at each preference** (mean total_cost over {len(files)} seeds; "
                  "best_fixed's constant at lambda = 0.5, re-weighted)", "",
                  "| suite | preference | " + d.name + " | best_fixed |", "|---|---|---|---|"]
        for (suite, pref), v in sorted(per.items()):
            bf = np.mean([cost_at(m, pref) for m in bases["best_fixed"].runs[0].episodes[suite].values()])
            lines.append(f"| {suite} | {pref:g} | {np.mean(v):.4g} | {bf:.4g} |")
        lines.append("")
    return "\n".join(lines)


def write_report(folder: Path, out: Path, oracles: dict[str, Run], figures: bool = True,
                 reps: int = stats.RLIABLE_REPS, progress: bool = False) -> str:
    """``table.md`` and ``readme_table.md`` (and, with ``figures``, the learning curves and
    the performance profiles) from the results files of ``folder`` into ``out``, as one
    commit (:class:`~hydro_env.benchmark.outdir.StagedFiles`: all or none); returns
    the table. ``oracles``: oracle_const's episodes of each suite of :data:`SUITES`;
    ``progress``: a bar over the report's stages (rliable's bootstrap takes minutes)."""
    from tqdm import tqdm

    stages = ["results files", *(f"statistics of {s}" for s in SUITES),
              *(["figures"] if figures else [])]
    bar = tqdm(total=len(stages), desc="reference report", unit="stage", disable=not progress)
    with bar:
        bar.set_postfix_str(stages[0])
        algos, bases = load_results(folder)
        bar.update(1)
        per_suite = {}
        for s in SUITES:
            bar.set_postfix_str(f"statistics of {s}")
            per_suite[s] = suite_stats(algos, bases, s, oracles[s], reps)
            bar.update(1)
        text = table_text(algos, per_suite) + preference_table(Path(folder), bases)
        with StagedFiles(out) as files:  # every file of the report, or none (a full disk)
            files.path("table.md").write_text(text)
            files.path("readme_table.md").write_text(readme_table(algos, per_suite))
            if figures:
                from .reference_plots import plot_curves, plot_profiles

                bar.set_postfix_str("figures")
                plot_curves(algos, bases, files.path("curves_validation.png"), reps)
                for s, st in per_suite.items():
                    plot_profiles(st.scores, s, files.path(f"profile_{s}.png"), reps)
                bar.update(1)
    return text
