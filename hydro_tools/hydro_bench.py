"""``hydro-bench``: compare impedance schedulers with statistics and pictures.

    hydro-bench --policies edobc,fuzzy,best_fixed_paper,best_fixed,switching,ppo,oracle_const \
        --suite test --jobs 2 --out results/bench

Policies (``--policies``, comma list): ``edobc`` (plain EDOBC, impedance off),
``fuzzy`` (the paper's table), ``best_fixed`` (the best constant over the wide
range, ``configs/best_fixed.yaml``), ``best_fixed_paper`` (the best constant in
the paper's Table 5 box), ``switching`` (``configs/switching.yaml``),
``fixed:<m_c>,<b_c>``, ``oracle_const`` (the best constant per episode in
hindsight: a reference row, not a policy), ``ppo`` (the shipped scheduler, by its
alias; ``hydro_env.agents.shipped.SHIPPED_MODELS``), or a path to an SB3 model ``.zip``
(with its sidecar). Every run also evaluates ``fuzzy`` and ``oracle_const``, the 0
and 100 of the normalized score, and lists them.

Suites (``--suite``): ``paper``, ``validation``, ``test`` and ``shift`` of
:mod:`hydro_env.benchmark.protocol`, a directory of scenario YAMLs, or one YAML (each file
runs with noise seeds 0 .. ``--seeds`` - 1). ``validation`` is for tuning and
model selection; report on ``test``.

Writes, atomically (the run builds its folder aside and swaps it into place at the
end, so ``--out`` is always entirely the old run or entirely the new one; a lock
refuses a second run into the same folder): ``metrics.csv`` (one row per policy x scenario x
seed, the episode metrics), ``summary.csv`` and ``report.md`` (per-policy means
and IQMs with 95 % bootstrap CIs, the normalized score, per-scenario mean costs;
the best of each column in bold), ``traces_<scenario>.png`` (paper-style panels,
all policies overlaid, first seed) and ``pareto.png`` (velocity RMSE against force
violation, each policy with CI whiskers, and a log grid of constant impedances as
a front, on the same episodes).

With ``--preferences`` (on by itself when a policy is conditioned on the preference, a
model trained with a ``"+preference"`` observation; suites ``test`` and ``shift``, whose
per-preference baselines are stored), the run also compares the policies at every
preference lambda of the set (:mod:`hydro_env.tools.hydro_bench_preferences`) and writes
``preferences.csv`` (per preference and policy: cost, score, both objectives, ratio to
that preference's best_fixed, gap recovered, with CIs), ``preferences_metrics.csv`` (the
episodes), ``fronts.yaml`` (the points, hypervolumes and the constant grid's front) and
``fronts_<suite>.png`` with one ``fronts_<suite>_<figure>.png`` per paper figure.
"""

from __future__ import annotations

import argparse
import contextlib
import csv
import io
import os
import platform
import sys
import textwrap
import time
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

import numpy as np
from tqdm import tqdm

from hydro_env.agents.policies import NAMED, NOT_DEPLOYABLE
from hydro_env.agents.shipped import SHIPPED_MODELS as SHIPPED
from hydro_env.benchmark.executor import (
    BackendUnavailable,
    Executor,
    TaskFailed,
    add_backend_arguments,
    executor_for,
)
from hydro_env.benchmark.outdir import OneLineParser, path_is
from hydro_env.benchmark.protocol import (
    STORED_AGENT_DT,
    SUITES,
    episode_keys,
    is_stored_rate,
    scenario_label,
)
from hydro_env.metrics import (
    CONSTRAINT_BUDGETS,
    METRIC_NAMES,
    OBJECTIVE_NAMES,
    OBJECTIVE_TERMS,
    TERM_NAMES,
    budget_column,
    objective_point,
    within_budget,
)
from hydro_env.policy import Policy
from hydro_env.scenario import builtin_scenarios

if TYPE_CHECKING:
    from hydro_env.agents.policies import PolicySpec

PARETO_EPISODES = 50  # episodes of the suite used for the Pareto plot and its grid front
#: The references evaluated in every run: the score's 0 and 100 (fuzzy, oracle_const) and
#: plain EDOBC, against which "impedance off" is counted.
REFERENCES = ("edobc", "fuzzy", "oracle_const")


class Interrupted(KeyboardInterrupt):
    """Ctrl-C or SIGTERM; ``committed`` tells whether the new results were already in
    place, ``code`` is the exit code (130 after Ctrl-C, 143 after SIGTERM)."""

    def __init__(self, committed: bool, code: int = 130) -> None:
        super().__init__()
        self.committed = committed
        self.code = code


class BenchError(Exception):
    """A bad argument: reported on one line with exit code 2."""


def parse_policies(text: str, trust: bool = False) -> list[PolicySpec]:
    """The ``--policies`` list (:func:`hydro_env.agents.policies.parse_policies`), with the
    references every run needs (:data:`REFERENCES`) added; a bad entry is a BenchError.

    ``trust``: model files load the plain SB3 way (unpickling), see ``--trust-model``.
    """
    # the registry lives with the agents (it loads models): imported when first needed, so
    # that the tool starts without torch
    from hydro_env.agents.policies import PolicyError, PolicySpec
    from hydro_env.agents.policies import parse_policies as parse_named

    try:
        specs = parse_named(text, trust)
    except PolicyError as exc:
        raise BenchError(str(exc)) from None
    for ref in REFERENCES:  # the score and the off counts need them
        if ref not in [sp.name for sp in specs]:
            specs.append(PolicySpec(ref, ref))
    return specs


def parse_suite(suite: str, seeds: int) -> list[tuple[str, list[int]]]:
    """(scenario, seeds) pairs of a suite; unknown names and missing paths raise BenchError."""
    from hydro_env.benchmark.protocol import suite as named_suite

    noise_seeds = list(range(seeds))
    if suite in SUITES:
        return named_suite(suite)
    path = Path(suite)
    if path_is(path, "is_dir"):
        files = sorted(path.glob("*.yaml")) + sorted(path.glob("*.yml"))
        if not files:
            raise BenchError(f"suite {suite!r}: no .yaml files in that directory")
        stems = [f.stem for f in files]
        twins = sorted({s for s in stems if stems.count(s) > 1})
        if twins:  # x.yaml and x.yml would be two rows of one name and one figure
            raise BenchError(f"suite {suite!r}: scenario names must be unique; "
                             f"{', '.join(twins)} appear as both .yaml and .yml")
        return [(str(f), noise_seeds) for f in files]
    if path.suffix in (".yaml", ".yml"):
        if not path_is(path, "is_file"):
            raise BenchError(f"suite {suite!r}: file not found")
        return [(str(path), noise_seeds)]
    if suite in builtin_scenarios():
        return [(suite, noise_seeds)]
    raise BenchError(f"unknown suite {suite!r} ({', '.join(SUITES)}, a directory of YAMLs, or a "
                     "YAML file)")


def first_episodes(entries: list[tuple[str, list[int]]], n: int | None
                   ) -> list[tuple[str, list[int]]]:
    """The suite's first ``n`` episodes in its order (all of them for None)."""
    if n is None:
        return entries
    total = sum(len(seeds) for _, seeds in entries)
    if not 1 <= n <= total:
        raise BenchError(f"--episodes must be in 1..{total} (the suite's episodes), got {n}")
    out = []
    for scenario, seeds in entries:
        if n <= 0:
            break
        out.append((scenario, list(seeds[:n])))
        n -= len(out[-1][1])
    return out


def _check_scenarios(entries: list[tuple[str, list[int]]]) -> None:
    """Every scenario file parses, and every episode of the suite can start."""
    from hydro_env.batch import check_starts
    from hydro_env.randomize import load_scenario_source

    for name, seeds in entries:
        try:
            check_starts(load_scenario_source(name), seeds)
        except (ValueError, FileNotFoundError) as exc:
            raise BenchError(f"scenario {name!r}: {exc}") from None


#: the policies this process has built (:func:`policy_for`)
_BUILT: dict[tuple[Any, ...], tuple[Policy | None, dict[str, Any]]] = {}


def built_policy(spec: PolicySpec) -> tuple[Policy | None, dict[str, Any]]:
    """The registry's policy of ``spec`` (:func:`hydro_env.agents.policies.build_policy`),
    built once per process: a process runs many jobs of one policy (a model loads in about a
    second), and no policy's predict keeps state between episodes. A model file replaced at
    the same path is loaded again (its files' times and sizes are part of the key)."""
    from hydro_env.agents.policies import build_policy

    key: tuple[Any, ...] = (spec.name, spec.kind, spec.arg)
    if spec.kind in ("model", "trusted_model"):
        for path in (Path(spec.arg), Path(spec.arg).with_suffix(".yaml")):
            # a missing file is left to build_policy, which says what it needs
            st = path.stat() if path.is_file() else None
            key += (None,) if st is None else (st.st_mtime_ns, st.st_size)
    if key not in _BUILT:
        _BUILT[key] = build_policy(spec)
    return _BUILT[key]


def policy_for(spec: PolicySpec, scenario: str, seeds: list[int]
               ) -> tuple[Policy | None, dict[str, Any]]:
    """:func:`built_policy`, and for ``oracle_const`` the table of each seed's own constant."""
    if spec.kind != "oracle_const":
        return built_policy(spec)
    from hydro_env.action import ActionMap
    from hydro_env.baselines.grid import TablePolicy

    amap = ActionMap.named("wide")
    best = [spec.arg[(scenario_label(scenario), s)] for s in seeds]
    return TablePolicy(np.array([amap.to_action(b["m_c"], b["b_c"]) for b in best])), {}


#: episodes of one job at most (a job runs them side by side in one vector env)
JOB_EPISODES = 100


class Job(NamedTuple):
    """One job of a run: a policy on one scenario's seeds, side by side."""

    spec: PolicySpec
    scenario: str  # a built-in name or a YAML path
    seeds: list[int]
    agent_dt: float  # s, the agent step the episodes run at
    preference: float | None  # the lambda the episodes run at (--preferences); None: default weights


def jobs_of(specs: Sequence[PolicySpec], entries: list[tuple[str, list[int]]], agent_dt: float,
            preference: float | None = None) -> list[Job]:
    """Every policy on every scenario, at most :data:`JOB_EPISODES` episodes a job (the bar
    moves every few seconds, and --jobs shares the work evenly; each episode is its own
    seed, so the rows do not depend on the split)."""
    return [Job(spec, scenario, s[k:k + JOB_EPISODES], agent_dt, preference) for spec in specs
            for scenario, s in entries for k in range(0, len(s), JOB_EPISODES)]


def run_job(job: Job) -> list[dict[str, Any]]:
    """One policy on one scenario, all its seeds side by side; one row per seed.

    ``oracle_const`` replays each episode's own best constant (``spec.arg`` maps
    (scenario, seed) to it), so its rows carry every metric of that constant. A job with
    a preference runs the episodes at that lambda (a conditioned policy sees it); a
    conditioned policy trained on random preferences runs at the default weights
    (lambda = 0.5) otherwise. Rows of a job with a preference carry it.
    """
    from hydro_env.evaluation import episode_metrics_batch

    policy, kwargs = policy_for(job.spec, job.scenario, job.seeds)
    # a model runs in the environment it was trained for (validate() checked its rate)
    env_kwargs = {**kwargs, "agent_dt": job.agent_dt}
    if job.preference is not None:
        env_kwargs["preference"] = job.preference
    elif env_kwargs.get("preference") == "random":
        env_kwargs.pop("preference")
    metrics = episode_metrics_batch(policy, job.scenario, job.seeds, **env_kwargs)
    extra = {} if job.preference is None else {"preference": job.preference}
    return [{"policy": job.spec.name, "scenario": scenario_label(job.scenario), "seed": s, **m,
             **extra} for s, m in zip(job.seeds, metrics, strict=True)]


def _csv(rows: list[dict[str, Any]], cols: list[str]) -> str:
    buf = io.StringIO()
    w = csv.DictWriter(buf, fieldnames=cols, lineterminator="\n")
    w.writeheader()
    for r in rows:
        w.writerow({c: r[c] for c in cols})
    return buf.getvalue()


def summarize(rows: list[dict[str, Any]], policies: list[str], progress: bool = False
              ) -> list[dict[str, Any]]:
    """Per-policy means with 95 % bootstrap CIs of every metric, the IQM of the cost, the
    headline oracle ratio (the IQM over episodes of oracle_const's cost / the policy's,
    :func:`hydro_env.benchmark.protocol.oracle_ratio`) and the normalized score (0 =
    fuzzy, 100 = oracle_const, paired over episodes; NaN where it is undefined); a bar
    over the policies with ``progress``."""
    from hydro_env.benchmark.protocol import bootstrap_iqm, normalized_score, oracle_ratio
    from hydro_env.benchmark.stats import bootstrap_ci, nrms_ci

    def costs(p: str) -> np.ndarray:
        mine = sorted((r for r in rows if r["policy"] == p), key=lambda r: (r["scenario"], r["seed"]))
        return np.array([r["total_cost"] for r in mine])

    fuzzy, oracle = costs("fuzzy"), costs("oracle_const")
    out = []
    for p in tqdm(policies, desc="hydro-bench: bootstrap intervals", unit="policy",
                  disable=not progress):
        mine = [r for r in rows if r["policy"] == p]
        row: dict[str, Any] = {"policy": p, "episodes": len(mine)}
        for m in SUMMARY_METRICS:
            mean, lo, hi = bootstrap_ci([r[m] for r in mine])
            row[m], row[f"{m}_ci_low"], row[f"{m}_ci_high"] = mean, lo, hi
        row["total_cost_iqm"], row["total_cost_iqm_ci_low"], row["total_cost_iqm_ci_high"] = bootstrap_iqm(
            [r["total_cost"] for r in mine])
        for name, term in zip(OBJECTIVE_NAMES, OBJECTIVE_TERMS, strict=True):  # the objectives
            row[name], row[f"{name}_ci_low"], row[f"{name}_ci_high"] = nrms_ci(
                [r[term] for r in mine])
        for b in CONSTRAINT_BUDGETS:  # the constraint's satisfaction: episodes within budget
            c = budget_column(b)
            row[c], row[f"{c}_ci_low"], row[f"{c}_ci_high"] = bootstrap_ci(
                [float(within_budget(r, b)) for r in mine])
        paired = fuzzy.size == oracle.size == len(mine) > 0
        score = normalized_score(costs(p), fuzzy, oracle) if paired else (np.nan,) * 3
        row["score"], row["score_ci_low"], row["score_ci_high"] = score
        ratio = oracle_ratio(costs(p), oracle) if paired else (np.nan,) * 3
        row["oracle_ratio"], row["oracle_ratio_ci_low"], row["oracle_ratio_ci_high"] = ratio
        row["impedance_off"], row["off_eligible"] = _off_count(rows, p)
        out.append(row)
    return out


def _off_count(rows: list[dict[str, Any]], policy: str) -> tuple[int, int]:
    """:func:`hydro_env.benchmark.protocol.impedance_off` of a policy against the run's edobc rows."""
    from hydro_env.benchmark.protocol import impedance_off

    edobc = {(r["scenario"], r["seed"]): r["force_violation_rms_kN"] for r in rows
             if r["policy"] == "edobc"}
    mine = {(r["scenario"], r["seed"]): r["force_violation_rms_kN"] for r in rows
            if r["policy"] == policy}
    if set(mine) != set(edobc):
        return 0, 0
    keys = sorted(edobc)
    return impedance_off([mine[k] for k in keys], [edobc[k] for k in keys])


#: Columns of the summary table, in order (each with its 95 % CI).
#: The metrics the summary has a mean and CI of (the cost's unweighted terms stay in
#: metrics.csv, where hydro_env.metrics.cost_at turns them into any preference's cost).
SUMMARY_METRICS = tuple(m for m in METRIC_NAMES if m not in TERM_NAMES)
SUMMARY_COLUMNS = ("oracle_ratio", "total_cost", "total_cost_iqm", "score", *OBJECTIVE_NAMES,
                   *[m for m in SUMMARY_METRICS if m != "total_cost"],
                   *[budget_column(b) for b in CONSTRAINT_BUDGETS])
#: What the headline is, in one sentence (the report's and the terminal's first words)
HEADLINE_TEXT = ("The headline is the *oracle ratio*: per episode, oracle_const's cost (the best "
                 "constant of that episode in hindsight) divided by the policy's, its IQM over "
                 "the episodes (1 = oracle_const, higher is better).")
#: The summary columns where higher is better (lower is, in every other one).
HIGHER_IS_BETTER = ("oracle_ratio", "score", *[budget_column(b) for b in CONSTRAINT_BUDGETS])


#: Why each reference joins every run (hydro-bench says so when it adds one)
REFERENCE_REASONS = {"edobc": "plain EDOBC, against which 'impedance off' is counted",
                     "fuzzy": "the paper's table, the normalized score's 0",
                     "oracle_const": "each episode's best constant in hindsight, the oracle "
                                     "ratio's 1 and the score's 100"}
#: The widest line hydro-bench prints to the terminal
TERMINAL_WIDTH = 100


def terminal_summary(summary: list[dict[str, Any]], title: str, added: Sequence[str]) -> str:
    """What hydro-bench prints: the run, the references it added and why, and per policy the
    headline (the oracle ratio), the mean cost, each with its 95 % CI, and the two
    objectives, in lines of at most :data:`TERMINAL_WIDTH` characters (a policy's name is
    cut to fit); the best deployable oracle ratio in bold. The full table is report.md's."""
    lines = textwrap.wrap(title, TERMINAL_WIDTH, break_long_words=True)
    if added:
        why = "; ".join(f"{r} ({REFERENCE_REASONS[r]})" for r in added)
        lines += textwrap.wrap(f"Added to every run: {why}.", TERMINAL_WIDTH)
    lines += textwrap.wrap(HEADLINE_TEXT, TERMINAL_WIDTH)
    lines += ["", "| policy | oracle ratio [95 % CI] | mean cost [95 % CI] | velocity_nrms | "
              "force_nrms |", "|---|---|---|---|---|"]
    deployable = [r for r in summary if r["policy"] not in NOT_DEPLOYABLE] or summary
    finite = [r["oracle_ratio"] for r in deployable if np.isfinite(r["oracle_ratio"])]
    best = max(finite) if finite else np.nan
    for r in summary:
        ratio = (f"{r['oracle_ratio']:.3f} [{r['oracle_ratio_ci_low']:.3f}, "
                 f"{r['oracle_ratio_ci_high']:.3f}]" if np.isfinite(r["oracle_ratio"])
                 else "undefined")
        if r["oracle_ratio"] == best and r in deployable:
            ratio = f"**{ratio}**"
        rest = (f" | {ratio} | {r['total_cost']:.3g} [{r['total_cost_ci_low']:.3g}, "
                f"{r['total_cost_ci_high']:.3g}] | {r['velocity_nrms']:.3g} | "
                f"{r['force_nrms']:.3g} |")
        name = r["policy"]
        room = TERMINAL_WIDTH - len(rest) - 2
        if len(name) > room:
            name = "…" + name[-(room - 1):]
        lines.append(f"| {name}{rest}")
    return "\n".join(lines)


def per_scenario(rows: list[dict[str, Any]], policies: list[str]
                 ) -> tuple[list[str], dict[str, dict[str, float]]]:
    """Mean cost of each policy on each scenario label: (labels, {policy: {label: cost}})."""
    labels = list(dict.fromkeys(r["scenario"] for r in rows))
    table = {p: {lab: float(np.mean([r["total_cost"] for r in rows if r["policy"] == p
                                     and r["scenario"] == lab])) for lab in labels}
             for p in policies}
    return labels, table


def report_markdown(summary: list[dict[str, Any]], title: str,
                    rows: list[dict[str, Any]] | None = None) -> str:
    """Markdown tables of the summary (and per-scenario costs); the best of each column in bold."""
    lines = [f"# {title}", "", f"{HEADLINE_TEXT} Mean (or IQM) [95 % bootstrap CI] over all "
             "episodes; lower is better except the oracle ratio, the score (0 = fuzzy, 100 = "
             "oracle_const, higher is better; *undefined* on a suite where fuzzy costs less "
             "than 5 % more than oracle_const) and the fractions of episodes within a "
             "constraint budget (within_budget_<b>: constraint_rate, the episode's sum of "
             "info['cost'] per 1000 steps, at most b); the best deployable policy of each "
             "column in **bold**.", "",
             "| policy | episodes | " + " | ".join(SUMMARY_COLUMNS) + " |",
             "|---|---|" + "---|" * len(SUMMARY_COLUMNS)]
    deployable = [r for r in summary if r["policy"] not in NOT_DEPLOYABLE] or summary
    best = {}
    for m in SUMMARY_COLUMNS:
        values = [r[m] for r in deployable if np.isfinite(r[m])]
        best[m] = (max if m in HIGHER_IS_BETTER else min)(values) if values else np.nan
    for r in summary:
        cells = []
        for m in SUMMARY_COLUMNS:
            if not np.isfinite(r[m]):
                cells.append("undefined")
                continue
            cell = f"{r[m]:.4g} [{r[f'{m}_ci_low']:.4g}, {r[f'{m}_ci_high']:.4g}]"
            cells.append(f"**{cell}**" if r[m] == best[m] and r in deployable else cell)
        lines.append(f"| {r['policy']} | {r['episodes']} | " + " | ".join(cells) + " |")
    if rows:
        policies = [r["policy"] for r in summary]
        labels, table = per_scenario(rows, policies)
        lines += ["", "Mean total_cost per scenario:", "",
                  "| policy | " + " | ".join(labels) + " |", "|---|" + "---|" * len(labels)]
        for p in policies:
            lines.append(f"| {p} | " + " | ".join(f"{table[p][lab]:.4g}" for lab in labels) + " |")
    return "\n".join(lines) + "\n"


def _cell(r: dict[str, Any], m: str, fmt: str = ".4g") -> str:
    return f"{r[m]:{fmt}} [{r[f'{m}_ci_low']:{fmt}}, {r[f'{m}_ci_high']:{fmt}}]"


def policy_points(rows: list[dict[str, Any]], policies: list[str], label: str | None = None
                  ) -> dict[str, tuple[float, float]]:
    """Each policy's two objectives (``hydro_env.metrics.objective_point``: the normalized
    RMS velocity error and band violation) over the run's episodes, or over one scenario's;
    a policy without episodes there (one that runs only at the preferences) is left out."""
    out = {}
    for p in policies:
        mine = [r for r in rows if r["policy"] == p and (label is None or r["scenario"] == label)]
        if mine:
            out[p] = objective_point(mine)
    return out


def tradeoff_markdown(summary: list[dict[str, Any]], rows: list[dict[str, Any]]) -> str:
    """The two objectives of every policy with their CIs, its constraint satisfaction (the
    mean constraint cost per 1000 steps and the fraction of episodes within each budget),
    how often it held the impedance off, and which deployable policies are lower on both
    suite means."""
    from hydro_env.benchmark.protocol import dominance_margins

    policies = [r["policy"] for r in summary]
    points = policy_points(rows, policies)
    deployable = [p for p in policies if p not in NOT_DEPLOYABLE]
    budgets = [budget_column(b) for b in CONSTRAINT_BUDGETS]
    lines = ["| policy | total_cost | velocity_nrms | force_nrms | velocity_rmse_mm_s | "
             "force_violation_rms_kN | force_violation_peak_kN | constraint_rate | "
             + " | ".join(budgets) + " | impedance off | dominated by |",
             "|---|---|---|---|---|---|---|---|" + "---|" * len(budgets) + "---|---|"]
    for r in summary:
        p = r["policy"]
        others = [q for q in deployable if q != p]
        margins = dominance_margins(points[p], np.array([points[q] for q in others])) \
            if others else np.array([])
        by = [f"{q} ({100 * m:.1f} %)" for q, m in zip(others, margins, strict=True) if m > 0]
        lines.append(f"| {p} | {_cell(r, 'total_cost')} | {_cell(r, 'velocity_nrms')} | "
                     f"{_cell(r, 'force_nrms')} | {_cell(r, 'velocity_rmse_mm_s')} | "
                     f"{_cell(r, 'force_violation_rms_kN')} | "
                     f"{_cell(r, 'force_violation_peak_kN')} | {_cell(r, 'constraint_rate')} | "
                     + "".join(f"{_cell(r, c, '.2f')} | " for c in budgets)
                     + f"{r['impedance_off']} of {r['off_eligible']} | {', '.join(by) or 'none'} |")
    return "\n".join(lines) + "\n"


def dominance_rows(rows: list[dict[str, Any]], policies: list[str], front: dict[str, Any]
                   ) -> list[dict[str, Any]]:
    """Per scenario and policy: the constant of the grid that dominates it by the most
    (lower by more than ``DOMINANCE_MARGIN`` on both objectives, the normalized RMS of the
    means over the scenario's episodes), or none."""
    from hydro_env.baselines.oracle import front_objectives
    from hydro_env.benchmark.protocol import DOMINANCE_MARGIN, dominance_margins

    out = []
    pts = np.array(front["points"])
    for label, grid in front["scenarios"].items():
        others = front_objectives(grid)
        for p, point in policy_points(rows, policies, label).items():
            margins = dominance_margins(point, others)
            j = int(np.argmax(margins))
            row = {"scenario": label, "policy": p, "velocity_nrms": point[0],
                   "force_nrms": point[1], "dominated": bool(margins[j] > DOMINANCE_MARGIN)}
            if row["dominated"]:
                row.update(m_c=float(pts[j, 0]), b_c=float(pts[j, 1]),
                           its_velocity=float(others[j, 0]), its_force=float(others[j, 1]),
                           n_dominating=int(np.sum(margins > DOMINANCE_MARGIN)))
            out.append(row)
    return out


def dominance_markdown(dom: list[dict[str, Any]]) -> str:
    """:func:`dominance_rows` as a table: a cell per scenario and policy."""
    from hydro_env.benchmark.protocol import DOMINANCE_MARGIN

    labels = list(dict.fromkeys(d["scenario"] for d in dom))
    policies = [p for p in dict.fromkeys(d["policy"] for d in dom) if p != "oracle_const"]
    cell = {(d["scenario"], d["policy"]): d for d in dom}
    lines = [f"A constant dominates a policy on a scenario when both of its objectives "
             "(velocity_nrms, force_nrms: the normalized RMS over the scenario's episodes) are "
             f"lower by more than {100 * DOMINANCE_MARGIN:g} % (the 11 x 25 grid of "
             "oracle_const). Each cell: the policy's point (velocity_nrms, force_nrms), then "
             "the constant that dominates it by the most, its point, and how many constants "
             "dominate it.", "",
             "| scenario | " + " | ".join(policies) + " |", "|---|" + "---|" * len(policies)]
    for lab in labels:
        cells = []
        for p in policies:
            d = cell[(lab, p)]
            c = f"({d['velocity_nrms']:.3g}, {d['force_nrms']:.3g})"
            if d["dominated"]:
                c += (f": by ({d['m_c']:.3g}, {d['b_c']:.3g}) at ({d['its_velocity']:.3g}, "
                      f"{d['its_force']:.3g}), {d['n_dominating']} in all")
            else:
                c += ": none"
            cells.append(c)
        lines.append(f"| {lab} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def _traced(specs: list[PolicySpec], names: str | None) -> set[str]:
    """The policies of the trace figures: ``names`` (a comma list of the run's), or all."""
    run = [s.name for s in specs]
    if names is None:
        return set(run)
    chosen = [n.strip() for n in names.split(",") if n.strip()]
    unknown = [n for n in chosen if n not in run]
    if not chosen or unknown:
        raise BenchError(f"--trace-policies: {', '.join(unknown) or 'empty'}: not among this "
                         f"run's policies ({', '.join(run)})")
    return set(chosen)


def _trace_figures(specs: list[PolicySpec], entries: list[tuple[str, list[int]]], out: Path,
                   agent_dt: float) -> list[Path]:
    """Per scenario, ``traces_<scenario>.png`` with at most four policies (the paper's
    table, best_fixed, the shipped agent and EDOBC where the run has them:
    ``plotting.trace_pages``) and, when the run has more, ``traces_<scenario>_all.png``
    with every policy."""
    from hydro_env import HydroImpedanceEnv
    from hydro_env.benchmark.plotting import save_trace_figure, scenario_title, trace_pages
    from hydro_env.randomize import ScenarioDistribution, load_scenario_source

    paths = []
    for scenario, seeds in entries:
        if isinstance(load_scenario_source(scenario), ScenarioDistribution):
            continue  # a distribution: no single trace to show
        runs = {}
        for spec in specs:
            policy, kwargs = policy_for(spec, scenario, seeds[:1])
            env = HydroImpedanceEnv(scenario=scenario, render_mode="rgb_array",
                                    **{**kwargs, "agent_dt": agent_dt})
            obs, _ = env.reset(seed=seeds[0])
            while True:
                a = np.zeros(2, np.float32) if policy is None else policy.predict(obs)[0]
                obs, _, term, trunc, _ = env.step(a)
                if term or trunc:
                    break
            runs[spec.name] = env.traces()
        label = scenario_label(scenario)
        title = f"{scenario_title(scenario)} (sensor noise seed {seeds[0]})"
        pages = trace_pages(list(runs))
        for k, names in enumerate(pages):
            last = k == len(pages) - 1 and len(pages) > 1
            paths.append(save_trace_figure(
                out / f"traces_{label}{'_all' if last else ''}.png",
                {n: runs[n] for n in names}, title + (": every policy" if last else "")))
    return paths


def _pareto(rows: list[dict[str, Any]], specs: list[PolicySpec], front: dict[str, Any],
            out: Path, suite: str) -> Path:
    """The two objectives over the whole suite (velocity_nrms against force_nrms): every
    constant of the grid (the stored or just computed front), the grid's Pareto front, and
    each policy with 95 % CI whiskers (``plotting.pareto_figure``)."""
    from hydro_env.baselines.oracle import front_means, front_objectives
    from hydro_env.benchmark.plotting import pareto_figure, save_png
    from hydro_env.benchmark.stats import nrms_ci
    from hydro_env.tools.fronts import grid_front

    grid = front_means(front)
    points = {}
    for spec in specs:
        mine = [r for r in rows if r["policy"] == spec.name]
        points[spec.name] = (nrms_ci([r["velocity_term"] for r in mine]),
                             nrms_ci([r["force_term"] for r in mine]))
    n = len({(r["scenario"], r["seed"]) for r in rows})
    gv, gf = front_objectives(grid).T
    fig = pareto_figure(gv, gf, grid_front(gv, gf), points,
                        f"suite {Path(suite).name}: means over {n} episodes, 95 % CI whiskers")
    return save_png(fig, out / "pareto.png")


def _with_oracle(specs: list[PolicySpec], suite: str, entries: list[tuple[str, list[int]]],
                 agent_dt: float, progress: bool, executor: Executor | None = None
                 ) -> tuple[list[PolicySpec], dict[str, Any]]:
    """Attach the per-episode best constants to the ``oracle_const`` spec; also return the
    constant front (:func:`hydro_env.baselines.oracle.grid_survey`).

    The named suites' tables are stored (``hydro_env.baselines.oracle``); anything else is
    computed here, over the same grid, with a progress bar.
    """
    from hydro_env.baselines.oracle import grid_survey, load_front, load_oracle

    stored = is_stored_rate(agent_dt)
    table = load_oracle(suite) if stored else None
    front = load_front(suite) if stored else None
    needed = episode_keys(entries)
    if table is None or front is None or not needed <= set(table):
        if progress:
            print(f"hydro-bench: running the {len(needed)} episodes under every constant of the "
                  "grid (oracle_const and the constant front)", file=sys.stderr, flush=True)
        rows, front = grid_survey(entries, progress=progress, agent_dt=agent_dt,
                                  executor=executor)
        table = {(r["scenario"], r["seed"]): r for r in rows}
    return ([replace(sp, arg=table) if sp.kind == "oracle_const" else sp for sp in specs],
            front)


def _check_models(specs: list[PolicySpec], agent_dt: float, progress: bool = False) -> None:
    """Every model loads (with its sidecar), has the spaces of the environment it was
    trained in, and can run at the suite's rate (its own ``agent_dt``)."""
    from hydro_env.env import action_space, observation_space

    models = [spec for spec in specs if spec.kind in ("model", "trusted_model")]
    if not models:
        return
    from hydro_env.agents.policies import PolicyError, require_learners

    try:
        require_learners(f"policy {models[0].name}")
    except PolicyError as exc:
        raise BenchError(str(exc)) from None
    _status(progress, "importing torch and stable-baselines3 for the learned models")
    import stable_baselines3  # noqa: F401 - imported here so that the line above tells the wait

    for spec in models:
        _status(progress, f"loading {spec.name} ({Path(spec.arg).name}) to check its interface")
        try:
            policy, env_kwargs = built_policy(spec)  # the one the jobs of this process use
        except Exception as exc:  # noqa: BLE001 - any failure to load is the same bad input
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise BenchError(f"policy {spec.arg}: cannot load it as a scheduler: {first}") from None
        model = getattr(policy, "model", None)
        kind = env_kwargs.get("observation", "instant")
        want = (observation_space(kind).shape, action_space().shape)
        obs = getattr(getattr(model, "observation_space", None), "shape", None)
        act = getattr(getattr(model, "action_space", None), "shape", None)
        if (obs, act) != want:
            raise BenchError(f"policy {spec.arg}: a model for observations {obs} and actions "
                             f"{act}; its sidecar's environment ({kind!r} observation) has "
                             f"{want[0]} and {want[1]}")
        trained_dt = float(env_kwargs.get("agent_dt", STORED_AGENT_DT))
        if abs(trained_dt - agent_dt) > 1e-12:
            raise BenchError(f"policy {spec.arg}: trained at agent_dt = {trained_dt} s, so it "
                             f"runs at --rate {round(1.0 / trained_dt)}, not "
                             f"{round(1.0 / agent_dt)}")


def _check_durations(entries: list[tuple[str, list[int]]], agent_dt: float) -> None:
    from hydro_env.randomize import load_scenario_source

    for name, _ in entries:
        duration = load_scenario_source(name).duration
        if duration < agent_dt - 1e-12:
            raise BenchError(f"scenario {name!r}: its duration {duration} s is shorter than one "
                             f"scheduler step ({agent_dt} s)")


def conditioned_specs(specs: list[PolicySpec]) -> list[PolicySpec]:
    """The policies conditioned on the preference (models with a ``"+preference"``
    observation; their sidecars say so)."""
    from hydro_env.features import is_conditioned

    return [sp for sp in specs if sp.kind in ("model", "trusted_model")
            and is_conditioned(built_policy(sp)[1])]


def check_preferences(specs: list[PolicySpec], suite: str, entries: list[tuple[str, list[int]]],
                      agent_dt: float, wanted: bool) -> dict[str, Any] | None:
    """The suite's stored per-preference table when the per-preference section runs
    (``wanted``, or a conditioned policy among ``specs``), else None; BenchError when it
    cannot run."""
    from hydro_env.tools.hydro_bench_preferences import reference_specs, stored_table

    conditioned = conditioned_specs(specs)
    if not (wanted or conditioned):
        return None
    why = "--preferences" if wanted else f"the conditioned policy {conditioned[0].name}"
    table = stored_table(suite)
    if table is None:
        raise BenchError(f"{why} needs a suite with stored per-preference baselines (test or "
                         f"shift; python -m hydro_env.tools.preference_tables --suite <suite>), not "
                         f"{suite!r}")
    if not is_stored_rate(agent_dt):
        raise BenchError(f"{why}: the stored per-preference baselines are at --rate "
                         f"{round(1.0 / STORED_AGENT_DT)}")
    try:
        reference_specs(table)  # every preference of the set, with its best_fixed
    except (ValueError, FileNotFoundError) as exc:
        raise BenchError(str(exc)) from None
    stored = {(e["scenario"], int(e["seed"])) for row in table["per_preference"]
              for e in row["episodes"]}
    if not episode_keys(entries) <= stored:
        raise BenchError(f"the stored per-preference table of {suite!r} lacks episodes of the "
                         "suite: recompute it (python -m hydro_env.tools.preference_tables)")
    return table


@dataclass(frozen=True)
class BenchRun:
    """The settings of one benchmark run (``hydro-bench``'s arguments; :func:`run`).

    ``policies``, ``suite``: as ``--policies`` and ``--suite``; ``seeds``: noise seeds per
    paper figure; ``rate``: the scheduler's rate, Hz (100 or 1000; the stored tables are at
    100); ``jobs``, ``backend``, ``address``: where the jobs and the grid run
    (:mod:`hydro_env.benchmark.executor`; the numbers do not depend on it); ``out``,
    ``overwrite``: the results folder; ``figures``, ``progress``: draw figures, show bars;
    ``trust``: load model files the plain SB3 way (``--trust-model``; by default nothing in a
    model file is executed); ``trace_policies``: a comma list of the policies the trace
    figures show (default all); ``preferences``: also compare every policy at every
    preference of the set (:mod:`hydro_env.tools.hydro_bench_preferences`; on by itself
    when a policy is conditioned on the preference); ``episodes``: only the suite's first so
    many episodes, in its order (a quick look; not the protocol's score).
    """

    policies: str
    suite: str
    seeds: int = 1
    rate: int = 100  # Hz
    jobs: int = 1
    out: str | Path = "results/bench"
    overwrite: bool = False
    figures: bool = True
    progress: bool = True
    trust: bool = False
    trace_policies: str | None = None
    preferences: bool = False
    backend: str = "local"
    address: str | None = None
    episodes: int | None = None

    @property
    def agent_dt(self) -> float:
        """The scheduler's step, s (``--rate`` is its inverse, in Hz)."""
        return 1.0 / self.rate


def validate(bench: BenchRun) -> tuple[list[PolicySpec], list[tuple[str, list[int]]]]:
    """Every argument, scenario, model and the output path, before anything is computed or
    created; the first problem raises :class:`BenchError`."""
    from hydro_env.benchmark.outdir import OutputError, check_output

    if not 1 <= bench.seeds <= 10_000:
        raise BenchError(f"--seeds must be in 1..10000, got {bench.seeds}")
    if not 1 <= bench.jobs <= 64:
        raise BenchError(f"--jobs must be in 1..64, got {bench.jobs}")
    if bench.rate not in (100, 1000):
        raise BenchError(f"--rate must be 100 or 1000, got {bench.rate}")
    specs = parse_policies(bench.policies, bench.trust)
    entries = first_episodes(parse_suite(bench.suite, bench.seeds), bench.episodes)
    try:
        check_output(Path(bench.out), bench.overwrite, run_inputs(specs, entries))
    except OutputError as exc:
        raise BenchError(str(exc)) from None
    _check_scenarios(entries)
    labels = [scenario_label(sc) for sc, _ in entries]
    if len(set(labels)) != len(labels):
        raise BenchError(f"suite {bench.suite!r}: two scenarios share a name in {labels}")
    _check_durations(entries, bench.agent_dt)
    _check_models(specs, bench.agent_dt, bench.progress)
    return specs, entries


def run_inputs(specs: list[PolicySpec], entries: list[tuple[str, list[int]]]) -> list[Path]:
    """The files a run reads: model files with their sidecars, and scenario files."""
    from hydro_env.scenario import resolve_scenario_path

    out: list[Path] = []
    for spec in specs:
        if spec.kind in ("model", "trusted_model"):
            zip_path = Path(spec.arg)
            out += [zip_path, zip_path.with_suffix(".yaml")]
    for scenario, _ in entries:
        with contextlib.suppress(ValueError, FileNotFoundError):  # reported by the checks
            out.append(resolve_scenario_path(scenario))
    return out


def job_name(job: Job) -> str:
    """A job in a message: its policy, scenario, seeds (and preference)."""
    at = "" if job.preference is None else f" at preference {job.preference:g}"
    return f"{job.spec.name} on {scenario_label(job.scenario)}, seeds {job.seeds[0]}..{job.seeds[-1]}{at}"


def _portable(job: Job) -> Job:
    """The job with its scenario file and model file as absolute paths: a Ray worker's
    working directory is not this process's."""
    path, spec = Path(job.scenario), job.spec
    scenario = str(path.resolve()) if path.suffix in (".yaml", ".yml") and path.is_file() \
        else job.scenario
    if spec.kind in ("model", "trusted_model"):
        spec = replace(spec, arg=str(Path(spec.arg).resolve()))
    return job._replace(spec=spec, scenario=scenario)


def _run_jobs(job_list: Sequence[Job], executor: Executor, progress: bool,
              desc: str = "hydro-bench") -> list[dict[str, Any]]:
    """Every job on ``executor``, one bar over them all; the rows in job order."""
    if executor.backend == "ray":
        job_list = [_portable(j) for j in job_list]
    with tqdm(total=len(job_list), desc=desc, unit="job", disable=not progress) as bar:
        results = executor.map(run_job, job_list, names=[job_name(j) for j in job_list],
                               on_result=lambda _: bar.update())
    return [row for rows in results for row in rows]


def run(bench: BenchRun) -> list[dict[str, Any]]:
    """Run the benchmark; returns the summary rows. Raises BenchError on bad input, and
    :class:`hydro_env.benchmark.executor.TaskFailed` for a job that failed twice on Ray.

    Everything is checked first (:func:`validate`); the results are built in a private
    folder beside ``out`` and swapped into place at the end (:mod:`hydro_env.benchmark.outdir`), so
    ``out`` is always entirely the old run or entirely the new one.
    """
    from hydro_env.benchmark.outdir import OutputError, OutputFolder, describe_leftovers, interrupt_code

    specs, entries = validate(bench)
    progress, address = bench.progress, bench.address
    try:
        executor = executor_for(bench.backend, bench.jobs, address)
    except ValueError as exc:
        raise BenchError(str(exc)) from None
    table = check_preferences(specs, bench.suite, entries, bench.agent_dt, bench.preferences)
    traced = _traced(specs, bench.trace_policies)
    folder: OutputFolder | None = None
    try:
        folder = OutputFolder(Path(bench.out), bench.overwrite, inputs=run_inputs(specs, entries),
                              tool="hydro-bench")
        for line in describe_leftovers(folder.leftovers):
            print(f"hydro-bench: note: {line}", file=sys.stderr)
        with folder as work:
            if executor.backend == "ray":
                _status(progress, "starting Ray" if address is None else f"connecting to {address}")
            try:
                with executor:
                    _clear_status()
                    _stage(progress, f"running on {executor.describe()}")
                    summary = _run_into(work, bench, _Plan(specs, entries, executor, traced,
                                                           table))
            except BackendUnavailable as exc:
                raise BenchError(str(exc)) from None
            folder.commit()
    except OutputError as exc:
        raise BenchError(str(exc)) from None
    except KeyboardInterrupt as exc:
        raise Interrupted(folder is not None and folder.committed, interrupt_code(exc)) from None
    return summary


#: Section headings of report.md (``main`` prints the first ones, and dominance on request).
TRADEOFF_HEADING = "## The trade-off: both objectives, and the impedance held off"
PREFERENCES_HEADING = "## Per preference: the ladder at each lambda, and the fronts"
DOMINANCE_HEADING = "## Dominance by a constant, per scenario"


#: the length of the status line on stderr now (0: none)
_STATUS = [0]


def _status(progress: bool, text: str) -> None:
    """A transient status line on stderr, as a progress bar is: the next line (a bar, a
    stage or an error) replaces it, so bad input found behind it is still one line. Only
    on a terminal: in a log or a pipe a carriage return does not erase, and the error's one
    line would come after the status lines."""
    if progress and sys.stderr.isatty():
        line = f"hydro-bench: {text}"
        print(f"\r{line:<{_STATUS[0]}}", end="", file=sys.stderr, flush=True)
        _STATUS[0] = len(line)


def _clear_status() -> None:
    """Blank the status line, if there is one, and go back to its start."""
    if _STATUS[0]:
        print("\r" + " " * _STATUS[0] + "\r", end="", file=sys.stderr, flush=True)
        _STATUS[0] = 0


def _stage(progress: bool, text: str) -> None:
    """One line on stderr saying what a stage of the run does (none without progress)."""
    _clear_status()
    if progress:
        print(f"hydro-bench: {text}", file=sys.stderr, flush=True)


class _Plan(NamedTuple):
    """What :func:`run` validated and built for the computation: the policies, the
    suite's entries, the executor, the traced policies' names and, when the
    per-preference section runs, the suite's stored per-preference table."""

    specs: list[PolicySpec]
    entries: list[tuple[str, list[int]]]
    executor: Executor
    traced: set[str]
    table: dict[str, Any] | None


def _run_into(work: Path, bench: BenchRun, plan: _Plan) -> list[dict[str, Any]]:
    """Compute the benchmark and write every result file into ``work`` (with the plan's
    ``table``, the suite's stored per-preference baselines, also the per-preference
    section)."""
    _clear_status()
    from hydro_env.benchmark.protocol import DOMINANCE_MARGIN, OFF_EDOBC_MIN_KN, OFF_RATIO

    entries, executor, traced, table = plan.entries, plan.executor, plan.traced, plan.table
    suite, progress, agent_dt = bench.suite, bench.progress, bench.agent_dt
    specs, front = _with_oracle(plan.specs, suite, entries, agent_dt, progress, executor)
    t0 = time.perf_counter()
    rows = _run_jobs(jobs_of(specs, entries, agent_dt), executor, progress)
    cols = ["policy", "scenario", "seed", *METRIC_NAMES]
    (work / "metrics.csv").write_text(_csv(rows, cols))
    names = [s.name for s in specs]
    summary = summarize(rows, names, progress)
    scols = ["policy", "episodes"] + [c for m in SUMMARY_COLUMNS
                                      for c in (m, f"{m}_ci_low", f"{m}_ci_high")] + [
        "impedance_off", "off_eligible"]
    (work / "summary.csv").write_text(_csv(summary, scols))
    dom = dominance_rows(rows, names, front)
    dcols = ["scenario", "policy", "velocity_nrms", "force_nrms", "dominated",
             "m_c", "b_c", "its_velocity", "its_force", "n_dominating"]
    (work / "dominance.csv").write_text(_csv([{c: d.get(c, "") for c in dcols} for d in dom],
                                             dcols))
    title = (f"hydro-bench: suite {suite}, {len(rows) // len(specs)} episodes per policy, "
             f"{bench.rate} Hz, {time.strftime('%Y-%m-%d')}, {platform.machine()} "
             f"{os.cpu_count()} cores")
    text = report_markdown(summary, title, rows)
    budgets = ", ".join(f"{b:g}" for b in CONSTRAINT_BUDGETS)
    text += (f"\n{TRADEOFF_HEADING}\n\nMean [95 % bootstrap CI] of the cost, the two "
             "objectives (*velocity_nrms*, *force_nrms*: the normalized RMS velocity error and "
             "band violation, the square roots of the means of the cost's two terms, so that "
             "the cost is their weighted sum of squares) and their physical views (RMS in "
             "mm/s and kN, the violation's peak); *constraint_rate*: the episode's constraint "
             "cost (the sum of "
             "info['cost'], the unweighted force term) per 1000 steps, and *within_budget_b*: "
             f"the fraction of episodes with constraint_rate <= b, for the budgets {budgets} "
             "(docs/benchmark.md \"The constraint\"); *impedance off*: in how many of the "
             "episodes where plain EDOBC leaves "
             f"the band by more than {OFF_EDOBC_MIN_KN:g} kN RMS the policy keeps at least "
             f"{OFF_RATIO:g} of EDOBC's force violation; *dominated by*: the deployable "
             "policies with both suite means lower (and by how much, the smaller of the two "
             "relative margins).\n\n" + tradeoff_markdown(summary, rows))
    fronts = None
    if table is not None:
        fronts, section = _preference_section(work, specs, entries, rows, front, suite,
                                              executor, progress, agent_dt, table)
        text += f"\n{PREFERENCES_HEADING}\n\n" + section
    text += (f"\n{DOMINANCE_HEADING}\n\n" + dominance_markdown(dom)
             + f"\n(margin {100 * DOMINANCE_MARGIN:g} %; dominance.csv has every cell)\n")
    if bench.figures:
        _stage(progress, "drawing the trace figures and the Pareto plot")
        pics = _trace_figures([s for s in specs if s.name in traced], entries, work, agent_dt)
        pics.append(_pareto(rows, specs, front, work, suite))
        if fronts is not None:
            from hydro_env.tools.fronts import draw_fronts

            pics += draw_fronts(fronts, work)
        text += "\n" + "\n".join(f"![{p.stem}]({p.name})" for p in pics) + "\n"
    text += f"\n({time.perf_counter() - t0:.0f} s)\n"
    (work / "report.md").write_text(text)
    return summary


def _preference_section(work: Path, specs: list[PolicySpec], entries: list[tuple[str, list[int]]],
                        rows: list[dict[str, Any]], front: dict[str, Any], suite: str,
                        executor: Executor, progress: bool, agent_dt: float, table: dict[str, Any]
                        ) -> tuple[dict[str, Any], str]:
    """Run the conditioned policies and the references at every preference; write
    ``preferences.csv``, ``preferences_metrics.csv`` and ``fronts.yaml``; return the fronts
    and the report's section."""
    from hydro_env.baselines.grid import write_yaml
    from hydro_env.benchmark.protocol import PREFERENCES
    from hydro_env.tools import hydro_bench_preferences as bp

    conditioned = conditioned_specs(specs)
    refs = bp.reference_specs(table)
    _stage(progress, f"running {', '.join(sp.name for sp in conditioned) or 'the references'} "
                     f"at each of the {len(refs)} preferences")
    job_list = [job for preference in PREFERENCES
                for job in jobs_of([*conditioned, *refs[preference]], entries, agent_dt, float(preference))]
    pref_rows = _run_jobs(job_list, executor, progress, desc="hydro-bench: preferences")
    free = [sp.name for sp in specs if sp not in conditioned and sp.name not in bp.NOT_DERIVED]
    pref_rows += bp.derived_rows(rows, free)
    cols = ["preference", "policy", "scenario", "seed", *METRIC_NAMES]
    (work / "preferences_metrics.csv").write_text(_csv(pref_rows, cols))
    names = [sp.name for sp in specs if sp.name not in bp.NOT_DERIVED]
    summary = bp.summarize_preferences(pref_rows, names, table)
    (work / "preferences.csv").write_text(_csv(summary, bp.SUMMARY_COLUMNS))
    fronts = bp.fronts_data(pref_rows, names, {sp.name for sp in conditioned}, front, suite)
    write_yaml(work / "fronts.yaml", f"# The fronts of a hydro-bench run on suite {suite} "
               "(python -m hydro_env.tools.fronts draws them).\n", fronts)
    return fronts, bp.preferences_markdown(summary, fronts)


def _print_results(a: argparse.Namespace, summary: list[dict[str, Any]]) -> None:
    """What a finished run prints: :func:`terminal_summary`, the sections asked for
    (``--dominance``, the per-preference one), as report.md has them, and where the files are."""
    report = (Path(a.out) / "report.md").read_text().split("\n\n![")[0]
    given = {x.strip() for x in a.policies.split(",")}
    print(terminal_summary(summary, report.split("\n", 1)[0].lstrip("# "),
                           [r for r in REFERENCES if r not in given]))
    for heading, asked in ((DOMINANCE_HEADING, a.dominance),
                           (PREFERENCES_HEADING, PREFERENCES_HEADING in report)):
        if asked and heading in report:
            print("\n" + heading + report.split(heading, 1)[1].split("\n## ", 1)[0])
    print("\n".join(textwrap.wrap(
        f"wrote {a.out}/metrics.csv, summary.csv, report.md" +
        ("" if a.no_figures else " and figures") + " (every metric, the trade-offs, the costs "
        "per scenario)", TERMINAL_WIDTH, break_long_words=False)))


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``hydro-bench``."""
    p = OneLineParser(prog="hydro-bench", description="Compare impedance schedulers.")
    p.add_argument("--policies", default=",".join(NAMED),
                   help=f"comma list: {', '.join(NAMED + tuple(SHIPPED))}, fixed:<m_c>,<b_c>, or a "
                        ".zip model")
    p.add_argument("--suite", default="paper",
                   help=f"{', '.join(SUITES)}, a directory of scenario YAMLs, or one YAML")
    p.add_argument("--seeds", type=int, default=1,
                   help="noise seeds per scenario file (named suites fix their own seeds)")
    p.add_argument("--rate", type=int, default=100, choices=(100, 1000),
                   help="scheduler rate, Hz (the env's agent_dt = 1/rate)")
    add_backend_arguments(p, jobs_help="parallel worker processes")
    p.add_argument("--episodes", type=int, default=None, metavar="N",
                   help="only the suite's first N episodes, in its order (a quick look, or a "
                        "check of a backend; not the protocol's score)")
    p.add_argument("--out", default="results/bench", help="output directory")
    p.add_argument("--overwrite", action="store_true",
                   help="replace an existing --out (as a whole, at the end of the run)")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    p.add_argument("--trace-policies", default=None, metavar="A,B,...",
                   help="the policies the trace figures show, a subset of --policies "
                        "(default: all; the tables and the Pareto plot always have all)")
    p.add_argument("--preferences", action="store_true",
                   help="also compare the policies at every preference of the set, with their "
                        "fronts and hypervolumes (suites test and shift; on by itself for a "
                        "policy conditioned on the preference)")
    p.add_argument("--dominance", action="store_true",
                   help="also print, per scenario, the constant of the grid that dominates each "
                        "policy on both objectives (report.md and dominance.csv always have it)")
    p.add_argument("--trust-model", action="store_true",
                   help="load model files the plain SB3 way, unpickling them: a planted file can "
                        "then run code; by default nothing in a model file is executed")
    a = p.parse_args(argv)
    finished = False  # the results are in place (a Ctrl-C while printing them loses nothing)
    try:
        summary = run(BenchRun(a.policies, a.suite, a.seeds, a.rate, a.jobs, a.out, a.overwrite,
                               not a.no_figures, trust=a.trust_model,
                               trace_policies=a.trace_policies, preferences=a.preferences,
                               backend=a.backend, address=a.address, episodes=a.episodes))
        finished = True
        _print_results(a, summary)
        del summary
    except BenchError as exc:
        _clear_status()
        print(f"hydro-bench: {' '.join(str(exc).split())}", file=sys.stderr)  # one line
        return 2
    except OSError as exc:  # a full disk, a file too large for a quota, a folder that vanished
        from hydro_env.benchmark.outdir import os_error_line

        _clear_status()
        where = "" if getattr(exc, "filename", None) else f" (writing the results for {a.out})"
        print(f"hydro-bench: {os_error_line(exc)}{where}; {a.out} is as it was before this run",
              file=sys.stderr)
        return 2
    except TaskFailed as exc:
        _clear_status()
        print(f"hydro-bench: {' '.join(str(exc).split())}; {a.out} is as it was before this run",
              file=sys.stderr)
        return 1
    except KeyboardInterrupt as exc:
        from hydro_env.benchmark.outdir import report_interrupt

        _clear_status()
        done = finished or (isinstance(exc, Interrupted) and exc.committed)
        return report_interrupt("hydro-bench", exc, f"{a.out} " + (
            "holds this run's complete results" if done else "is as it was before this run"),
            exc.code if isinstance(exc, Interrupted) else None)
    return 0


def cli() -> None:
    """Console entry point: :func:`main`, exiting at once after Ctrl-C or SIGTERM."""
    from hydro_env.benchmark.command import run_command

    run_command(main, "hydro-bench")


if __name__ == "__main__":
    cli()
