"""``python -m hydro_env.tools.mpc_runs``: choose, evaluate and time the receding-horizon scheduler.

    python -m hydro_env.tools.mpc_runs tune                      # on validation: configs/mpc.yaml
    python -m hydro_env.tools.mpc_runs evaluate --suite test     # configs/mpc_test.yaml
    python -m hydro_env.tools.mpc_runs timing --results docs/speed.json   # per decision, one core
    python -m hydro_env.tools.mpc_runs report --suite test       # the stored runs as tables

``tune`` evaluates each candidate search (``--settings``, ``H:D:G:R:L:T`` for horizon,
interval, grid points per axis, refinement rounds, the damping axis' lower corner and
the tie fraction) as ``mpc`` on the validation suite's four figures and its first
``--draws`` train draws, and stores the cheapest. ``evaluate`` runs policies (default
``mpc`` and ``mpc_privileged`` with the stored search; :data:`BASELINES` for the
comparison) on ``test`` or ``shift`` at each ``--preferences`` lambda, and stores every
episode's metrics in ``configs/mpc_<suite>.yaml`` beside that lambda's ``best_fixed``
(``configs/preferences_<suite>.yaml``); ``report`` reads them back as the tables of
docs/benchmark.md, "Causal headroom", and ``timing`` measures the compute per decision.
"""

from __future__ import annotations

import csv
import io
import sys
import time
from collections.abc import Callable
from dataclasses import asdict
from datetime import date
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from hydro_env.agents.policies import build_policy, parse_policy
from hydro_env.baselines.grid import write_yaml
from hydro_env.baselines.mpc import MpcScheduler, MpcSettings, read_settings
from hydro_env.baselines.oracle import front_means, front_objectives, load_front
from hydro_env.baselines.preferences import best_fixed_rows
from hydro_env.baselines.switching import load_switching
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import (
    PAPER_LOAD_FIGS,
    VALIDATION_SEEDS,
    iqm,
    oracle_ratio,
    scenario_label,
    suite,
)
from hydro_env.benchmark.results_files import SCHEMAS, read_rows
from hydro_env.benchmark.stats import bootstrap_ci
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.metrics import OBJECTIVE_NAMES, OBJECTIVE_TERMS, cost_at, objective_point
from hydro_env.tools.hydro_bench import dominance_markdown, dominance_rows
from hydro_env.tools.speed import Table, add_results_flag, command_line, record
from hydro_env.yaml_files import config_dir, read_yaml

#: the searches ``tune`` compares by default (horizon:interval:grid:refine:low:tie)
DEFAULT_SWEEP = ("100:10:5:1:-1:0.001,100:10:5:1:-0.5:0.01,100:10:5:1:-0.25:0.01,"
                 "50:10:5:1:-0.5:0.01")
#: the metrics an evaluation stores per episode
STORED = ("total_cost", *OBJECTIVE_TERMS, "action_term", "penalty_term", "velocity_rmse_mm_s",
          "force_violation_rms_kN", "constraint_rate")
VARIANTS = ("mpc", "mpc_privileged")
#: the deployable baselines a scheduler is compared with at every preference (their episodes
#: do not depend on lambda: one run gives their cost at each, ``hydro_env.metrics.cost_at``),
#: and the switching rules tuned at one lambda (``configs/switching_preference_<lambda>.yaml``)
BASELINES = ("edobc", "fuzzy", "best_fixed_paper", "best_fixed", "switching", "fuzzy_tuned",
             "fuzzy_distilled", "switching_preference_0.75", "switching_preference_0.9")


def parse_settings(text: str) -> list[MpcSettings]:
    """``H:D:G:R:L:T`` entries, comma separated, as searches: horizon, interval, grid points
    per axis, refinement rounds (integers), the damping axis' lower corner ``low`` and the
    tie fraction (``ValueError`` naming a bad entry)."""
    out = []
    for tok in (t.strip() for t in text.split(",") if t.strip()):
        try:
            parts = tok.split(":")
            if len(parts) != 6:
                raise ValueError("six fields")
            h, d, g, r = (int(v) for v in parts[:4])
            out.append(MpcSettings(horizon=h, interval=d, grid=(g, g), refine=r,
                                   low=(-1.0, float(parts[4])), tie=float(parts[5])))
        except ValueError as exc:
            raise ValueError(f"--settings entry {tok!r}: expected H:D:G:R:L:T ({exc})") from None
    if not out:
        raise ValueError("--settings: no entries")
    return out


def named_policy(name: str) -> tuple[Any, dict[str, Any]]:
    """A policy by its registry name (``hydro_env.agents.policies``) or a
    ``switching_preference_<lambda>`` of ``configs/``, with the env arguments it needs."""
    if name.startswith("switching_preference_"):
        return load_switching(config_dir() / f"{name}.yaml"), {}
    policy, kwargs = build_policy(parse_policy(name))
    if kwargs.get("preference") == "random":  # a conditioned network runs at the given lambda
        kwargs.pop("preference")
    return policy, kwargs


def run_entries(policy: Any, entries: list[tuple[str, list[int]]],
                preference: float | None = None, desc: str = "",
                env_kwargs: dict[str, Any] | None = None) -> list[dict[str, Any]]:
    """One row per episode of ``entries`` (scenario, seed, the :data:`STORED` metrics)."""
    rows: list[dict[str, Any]] = []
    kw = dict(env_kwargs or {})
    if preference is not None:
        kw["preference"] = preference
    # a torch network's float32 kernels depend on the batch: it runs every episode to the end
    elementwise = not hasattr(policy, "model")
    for scenario, seeds in tqdm(entries, desc=desc, unit="scenario", leave=False):
        for k in range(0, len(seeds), 100):  # at most 100 environments side by side
            chunk = seeds[k:k + 100]
            ms = episode_metrics_batch(policy, scenario, chunk, elementwise=elementwise, **kw)
            rows += [{"scenario": scenario_label(scenario), "seed": int(s),
                      **{m: float(r[m]) for m in STORED}} for s, r in zip(chunk, ms, strict=True)]
    return rows


def summary_of(rows: list[dict[str, Any]]) -> dict[str, float]:
    """Suite means of the cost and the objectives (:func:`hydro_env.metrics.objective_point`)."""
    return {"total_cost": float(np.mean([r["total_cost"] for r in rows])),
            **dict(zip(OBJECTIVE_NAMES, objective_point(rows), strict=True))}


def tune(settings: list[MpcSettings], draws: int) -> dict[str, Any]:
    """Every search on the validation figures and first ``draws`` draws; the cheapest wins."""
    entries = [(f, [0]) for f in PAPER_LOAD_FIGS] + [("train", list(VALIDATION_SEEDS[:draws]))]
    table: list[dict[str, Any]] = []
    for st in tqdm(settings, desc="mpc tune", unit="search"):
        pol = MpcScheduler(st)
        t0 = time.perf_counter()
        rows = run_entries(pol, entries, desc=f"search {len(table) + 1} of {len(settings)}")
        table.append({**{k: v for k, v in asdict(st).items() if k != "privileged"},
                      **summary_of(rows), "wall_s": round(time.perf_counter() - t0, 1)})
        print(f"mpc tune: {table[-1]}", file=sys.stderr, flush=True)
    best = min(table, key=lambda r: r["total_cost"])
    keep = {k: (list(best[k]) if k in ("grid", "low") else best[k])
            for k in ("horizon", "interval", "grid", "low", "refine", "tie")}
    seeds = f"{VALIDATION_SEEDS[0]}..{VALIDATION_SEEDS[draws - 1]}"
    return {"settings": keep, "validation": {"figures": list(PAPER_LOAD_FIGS), "train_seeds": seeds},
            "sweep": [{**r, "grid": list(r["grid"]), "low": list(r["low"])} for r in table]}


def csv_path(yaml_path: Path) -> Path:
    """The episodes' file beside a stored evaluation: ``mpc_<suite>.yaml`` -> ``.csv``."""
    return yaml_path.with_suffix(".csv")


def write_runs(path: Path, header: str, body: dict[str, Any]) -> None:
    """A stored evaluation: the runs' summaries in ``path`` (YAML) and every episode in the
    CSV beside it (policy, preference, scenario, seed, the :data:`STORED` metrics), both
    written atomically, the CSV first."""
    cols = ["policy", "preference", "scenario", "seed", *STORED]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(cols)
    for run in body["runs"]:
        for e in run["episodes"]:
            w.writerow([run["policy"], run["preference"], e["scenario"], e["seed"],
                        *(repr(float(e[m])) for m in STORED)])
    out = csv_path(path)
    tmp = out.with_suffix(".csv.tmp")
    tmp.write_text(buf.getvalue())
    tmp.replace(out)
    runs = [{k: v for k, v in r.items() if k != "episodes"} | {"episodes": len(r["episodes"])}
            for r in body["runs"]]
    write_yaml(path, header, {**body, "runs": runs})


def read_runs(path: Path) -> dict[str, Any]:
    """A stored evaluation with each run's episodes read back from its CSV (a file whose
    runs still hold their episodes inline is read as it is)."""
    data = read_yaml(path)
    if all(isinstance(r.get("episodes"), list) for r in data["runs"]):
        return data
    eps: dict[tuple[str, float], list[dict[str, Any]]] = {}
    for row in read_rows(csv_path(path), SCHEMAS["runs.csv"], required=STORED):
        key = (row["policy"], row["preference"])
        eps.setdefault(key, []).append({"scenario": row["scenario"], "seed": row["seed"],
                                        **{m: row[m] for m in STORED}})
    for r in data["runs"]:
        got = eps.get((r["policy"], float(r["preference"])), [])
        if len(got) != r["episodes"]:
            raise ValueError(f"{csv_path(path)}: {len(got)} episodes of {r['policy']} at "
                             f"{r['preference']}, the summary says {r['episodes']}")
        r["episodes"] = got
    return data


def best_fixed_costs(suite_name: str, preference: float) -> dict[tuple[str, int], float]:
    """Each episode's cost of that lambda's best_fixed (``configs/preferences_<suite>.yaml``)."""
    data = read_yaml(config_dir() / f"preferences_{suite_name}.yaml")
    for block in data["per_preference"]:
        if float(block["preference"]) == preference:
            return {(e["scenario"], int(e["seed"])): float(e["best_fixed_cost"])
                    for e in block["episodes"]}
    raise ValueError(f"preference {preference:g} is not in preferences_{suite_name}.yaml")


def hindsight_costs(suite_name: str, preference: float) -> dict[tuple[str, int], float]:
    """Each episode's cost of that lambda's ``oracle_const`` (``configs/preferences_<suite>.yaml``)."""
    data = read_yaml(config_dir() / f"preferences_{suite_name}.yaml")
    for block in data["per_preference"]:
        if float(block["preference"]) == preference:
            return {(e["scenario"], int(e["seed"])): float(e["total_cost"]) for e in block["episodes"]}
    raise ValueError(f"preference {preference:g} is not in preferences_{suite_name}.yaml")


def typical(suite_name: str, extra: Path | None = None) -> str:
    """The typical episode of every stored run (and of the runs in ``extra``, a file of
    ``evaluate --out``): per episode against that lambda's ``oracle_const`` and
    ``best_fixed`` and the stored ``mpc``, the mean cost, the IQM over episodes of the
    oracle ratio (``oracle_const``'s cost over the run's), P(cost < ``best_fixed``) and the
    median cost over ``oracle_const``'s."""
    runs = list(read_runs(config_dir() / f"mpc_{suite_name}.yaml")["runs"])
    if extra is not None:
        runs += [r for r in read_runs(extra)["runs"] if r["policy"] != "mpc"]
    mpc_mean = {float(r["preference"]): float(np.mean([e["total_cost"] for e in r["episodes"]]))
                for r in runs if r["policy"] == "mpc"}
    lines = [f"**{suite_name}**", "",
             "| lambda | policy | mean cost | x mpc's mean | IQM oracle ratio | "
             "P(cost < best_fixed) | median cost / oracle_const |", "|---|---|---|---|---|---|---|"]
    for r in sorted(runs, key=lambda r: (float(r["preference"]), r["policy"] != "mpc")):
        lam = float(r["preference"])
        orc, base = hindsight_costs(suite_name, lam), best_fixed_costs(suite_name, lam)
        c = np.array([e["total_cost"] for e in r["episodes"]])
        o = np.array([orc[(e["scenario"], e["seed"])] for e in r["episodes"]])
        b = np.array([base[(e["scenario"], e["seed"])] for e in r["episodes"]])
        ratio = f"{c.mean() / mpc_mean[lam]:.3f}" if lam in mpc_mean else "—"
        lines.append(f"| {lam:g} | {r['policy']} | {c.mean():.4g} | {ratio} | {iqm(o / c):.3f} | "
                     f"{np.mean(c < b):.3f} | {np.median(c / o):.3f} |")
    return "\n".join(lines)


def evaluate(suite_name: str, preferences: list[float], variants: list[str],
             previous: dict[str, Any] | None = None,
             save: Callable[[dict[str, Any]], None] | None = None, command: str = ""
             ) -> dict[str, Any]:
    """``variants`` (``mpc``, ``mpc_privileged``) at each preference on a suite, stored per
    episode; the runs of ``previous`` (the file's earlier content) that these do not
    replace are kept, so one file gathers runs made at different times. ``save`` is given
    the content after every run, so an interrupted command keeps the runs it finished."""
    entries = suite(suite_name)
    settings = {k: (list(v) if isinstance(v, tuple) else v)  # as the YAML holds them
                for k, v in asdict(read_settings()).items() if k != "privileged"}
    out: dict[str, Any] = {"suite": suite_name, "settings": settings, "runs": []}
    if previous is not None:
        if previous.get("settings") != settings or previous.get("suite") != suite_name:
            raise ValueError("the output file holds runs of another search or suite; give "
                             "another --out")
        done = {(v, preference) for v in variants for preference in preferences}
        out["runs"] = [r for r in previous["runs"] if (r["policy"], r["preference"]) not in done]
    for preference in preferences:
        fixed = best_fixed_costs(suite_name, preference)
        for name in variants:
            policy, kwargs = named_policy(name)
            t0 = time.perf_counter()
            rows = run_entries(policy, entries, preference, desc=f"{name} at {preference:g}",
                               env_kwargs=kwargs)
            s = summary_of(rows)
            bf = float(np.mean([fixed[(r["scenario"], r["seed"])] for r in rows]))
            run = {"policy": name, "preference": preference, "command": command,
                   "date": date.today().isoformat(), **s, "best_fixed": bf,
                   "ratio": s["total_cost"] / bf, "wall_s": round(time.perf_counter() - t0, 1),
                   "episodes": rows}
            print(f"mpc evaluate: {suite_name} {name} lambda={preference:g}: cost {s['total_cost']:.3f}"
                  f" best_fixed {bf:.3f} ratio {run['ratio']:.3f}", file=sys.stderr, flush=True)
            out["runs"].append(run)
            out["runs"].sort(key=lambda r: (r["preference"], r["policy"]))
            if save is not None:
                save(out)
    return out


#: the dominance axes: the physical suite means, and the objectives
PHYSICAL = ("velocity_rmse_mm_s", "force_violation_rms_kN")
OBJECTIVES = OBJECTIVE_NAMES


def constant_point(front: dict[str, Any], m_c: float, b_c: float) -> dict[str, float]:
    """A grid constant's suite means (the objectives and the physical RMS) from a stored
    constant front: its scenarios' means weighted by their episodes."""
    pts = np.asarray(front["points"], dtype=float)
    j = int(np.argmin(np.abs(np.log(pts[:, 0] / m_c)) + np.abs(np.log(pts[:, 1] / b_c))))
    if not np.allclose(pts[j], (m_c, b_c), rtol=1e-9):
        raise ValueError(f"({m_c:g}, {b_c:g}) is not a point of the stored grid")
    means = front_means(front)  # every grid point's suite means, weighted by episodes
    out = dict(zip(OBJECTIVE_NAMES, map(float, front_objectives(means)[j]), strict=True))
    out.update({k: float(means[k][j]) for k in PHYSICAL})
    return out


def points_of(rows: list[dict[str, Any]]) -> dict[str, float]:
    """Suite means of a run's episodes: the objectives and the physical RMS."""
    out = summary_of(rows)
    out.pop("total_cost")
    out.update({k: float(np.mean([r[k] for r in rows])) for k in PHYSICAL})
    return out


def dominating(point: dict[str, float], others: dict[str, dict[str, float]],
               axes: tuple[str, str]) -> list[str]:
    """The names of ``others`` lower than ``point`` on both ``axes``."""
    return [n for n, o in others.items() if all(o[a] < point[a] for a in axes)]


def headroom_rows(data: dict[str, Any], preference: float) -> list[dict[str, Any]]:
    """At ``preference``: each stored scheduler's cost with its CI, its ratio to that lambda's
    best_fixed, its points, and the deployable baselines that dominate it."""
    suite_name = data["suite"]
    front = load_front(suite_name)
    if front is None:
        raise ValueError(f"no stored constant front of {suite_name}")
    bf_row = next(r for r in best_fixed_rows() if r["preference"] == preference)
    fixed = best_fixed_costs(suite_name, preference)
    runs = {(r["policy"], r["preference"]): r["episodes"] for r in data["runs"]}
    baselines = {name: points_of(runs[(name, 0.5)]) for name in BASELINES if (name, 0.5) in runs}
    baselines["best_fixed at lambda"] = constant_point(front, bf_row["m_c"], bf_row["b_c"])
    bf = bootstrap_ci(list(fixed.values()))
    orc = hindsight_costs(suite_name, preference)
    keys = list(fixed)
    out = [{"policy": "best_fixed at lambda", "total_cost": bf, "ratio": 1.0,
            "oracle_ratio": oracle_ratio([fixed[k] for k in keys], [orc[k] for k in keys]),
            **baselines["best_fixed at lambda"], "by_objectives": [], "by_physical": []}]
    named = (*BASELINES, "mpc", "mpc_privileged", "mpc_imitation")
    others_stored = [r["policy"] for r in data["runs"] if r["policy"] not in named]
    for name in (*named, *dict.fromkeys(others_stored)):  # e.g. model files, in stored order
        if (name, preference) in runs:
            rows = runs[(name, preference)]
            costs = [r["total_cost"] for r in rows]
        elif name in BASELINES and (name, 0.5) in runs:
            rows = runs[(name, 0.5)]
            costs = [float(cost_at(r, preference)) for r in rows]
        else:
            continue
        pt = points_of(rows)
        ci = bootstrap_ci(costs)
        others = {k: v for k, v in baselines.items() if k != name}
        ratio = oracle_ratio(costs, [orc[(r["scenario"], r["seed"])] for r in rows])
        out.append({"policy": name, "total_cost": ci, "ratio": ci[0] / bf[0],
                    "oracle_ratio": ratio, **pt,
                    "by_objectives": dominating(pt, others, OBJECTIVES),
                    "by_physical": dominating(pt, others, PHYSICAL)})
    return out


def report(suite_name: str, preferences: tuple[float, ...] = (0.5, 0.75, 0.9)) -> str:
    """Markdown: the causal headroom on a suite at each preference, from the stored files."""
    data = read_runs(config_dir() / f"mpc_{suite_name}.yaml")
    lines = ["| lambda | policy | total_cost [95 % CI] | x best_fixed | velocity_nrms | force_nrms | "
             "velocity_rmse_mm_s | force_violation_rms_kN | dominated by |",
             "|---|---|---|---|---|---|---|---|---|"]
    for preference in preferences:
        for r in headroom_rows(data, preference):
            if r["policy"] in BASELINES and r["policy"] not in ("switching", "fuzzy_tuned") \
                    and not r["policy"].endswith(f"{preference:g}"):
                continue  # the table keeps the strongest baselines; the check uses all
            m, lo, hi = r["total_cost"]
            dom = sorted(set(r["by_objectives"]) | set(r["by_physical"]))
            lines.append(f"| {preference:g} | {r['policy']} | {m:.4g} [{lo:.4g}, {hi:.4g}] | "
                         f"{r['ratio']:.3f} | {r['velocity_nrms']:.3g} | {r['force_nrms']:.3g} | "
                         f"{r['velocity_rmse_mm_s']:.3g} | {r['force_violation_rms_kN']:.3g} | "
                         f"{', '.join(dom) or 'none'} |")
    return "\n".join(lines)


def readme_table(preference: float = 0.5) -> str:
    """Markdown: the causal reference beside the strongest baselines on both suites at one
    preference (the README's table), from the stored files."""
    lines = ["| suite | policy | oracle ratio, IQM [95 % CI] | total_cost [95 % CI] | "
             "x best_fixed | velocity_nrms | force_nrms |", "|---|---|---|---|---|---|---|"]
    shown = ("fuzzy", "best_fixed at lambda", "switching", "fuzzy_tuned", "mpc",
             "mpc_privileged", "mpc_imitation")
    for suite_name in ("test", "shift"):
        rows = headroom_rows(read_runs(config_dir() / f"mpc_{suite_name}.yaml"), preference)
        for r in sorted((r for r in rows if r["policy"] in shown),
                        key=lambda r: shown.index(r["policy"])):
            name = {"best_fixed at lambda": "best_fixed", "fuzzy": "fuzzy (the paper's table)",
                    "mpc_privileged": "mpc_privileged (not deployable)"}.get(r["policy"], r["policy"])
            m, lo, hi = r["total_cost"]
            q, q_lo, q_hi = r["oracle_ratio"]
            lines.append(f"| {suite_name} | {name} | {q:.3f} [{q_lo:.3f}, {q_hi:.3f}] | "
                         f"{m:.4g} [{lo:.4g}, {hi:.4g}] | {r['ratio']:.3f} | "
                         f"{r['velocity_nrms']:.3g} | {r['force_nrms']:.3g} |")
    return "\n".join(lines)


def figure_dominance(suite_name: str = "test") -> str:
    """Markdown: per paper figure, the grid constants that dominate the stored schedulers
    at lambda = 0.5 by more than 2 % on both objectives (hydro-bench's dominance rows)."""
    data = read_runs(config_dir() / f"mpc_{suite_name}.yaml")
    rows = [{**e, "policy": r["policy"]} for r in data["runs"] if r["preference"] == 0.5
            and r["policy"] in ("mpc", "mpc_privileged", "mpc_imitation") for e in r["episodes"]]
    front = load_front(suite_name)
    if front is None:
        raise ValueError(f"no stored constant front of {suite_name}")
    names = list(dict.fromkeys(r["policy"] for r in rows))
    dom = [d for d in dominance_rows(rows, names, front) if d["scenario"] in PAPER_LOAD_FIGS]
    return dominance_markdown(dom)


def timing(scenario: str, threads: int) -> Table:
    """Compute per decision of ``mpc`` and ``mpc_privileged`` on one episode each (noise
    seed 0), every decision made for that environment alone, on ``threads`` numba threads."""
    import numba

    numba.set_num_threads(threads)
    rows = []
    for privileged in (False, True):
        pol = MpcScheduler(read_settings(privileged=privileged))
        episode_metrics_batch(pol, scenario, [0], elementwise=True)
        t = np.array(pol.decision_times) * 1e3
        rows.append((pol.settings.name, str(t.size), f"{np.median(t):.2f}", f"{np.percentile(t, 99):.2f}",
                     f"{np.max(t):.2f}"))
    st = read_settings()
    return Table(f"Receding-horizon scheduling: compute per decision (mpc timing, {scenario}, "
                 f"{threads} thread{'s' if threads > 1 else ''})",
                 ("policy", "decisions", "median, ms", "p99, ms", "max, ms"), tuple(rows),
                 (f"Each decision rolls out {st.grid[0] * st.grid[1]} + 8 candidates over "
                  f"{st.horizon} agent steps ({st.horizon * 10} control ticks); one decision "
                  f"every {st.interval} steps ({st.interval * 10} ms of the episode).",))


def _add_report_commands(sub: Any) -> None:
    """The subcommands that read the stored runs: ``report`` and ``typical``."""
    r = sub.add_parser("report", help="the stored evaluations as markdown tables")
    r.add_argument("--suite", choices=("test", "shift"), default="test",
                   help="the suite whose stored runs to show (default test)")
    r.add_argument("--figures", action="store_true",
                   help="the per-figure dominance by the grid's constants instead")
    r.add_argument("--readme", action="store_true",
                   help="the README's table (both suites at lambda = 0.5) instead")
    y = sub.add_parser("typical", help="the typical episode of the stored runs: the IQM oracle "
                                       "ratio, P(cost < best_fixed), the median")
    y.add_argument("--suite", choices=("test", "shift"), default="test",
                   help="the suite whose stored runs to show (default test)")
    y.add_argument("--runs", type=Path, default=None,
                   help="also the runs of this evaluate --out file")


def _typical_command(a: Any, p: OneLineParser) -> int:
    """``typical``: the table of :func:`typical`, a bad ``--runs`` one line and exit 2."""
    if a.runs is not None and not a.runs.is_file():
        p.error(f"--runs: no file at {a.runs}")
    try:
        print(typical(a.suite, a.runs))
    except (ValueError, KeyError) as exc:
        p.error(f"{a.runs or 'the stored runs'}: {exc}")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Command line (see the module docstring)."""
    p = OneLineParser(prog="python -m hydro_env.tools.mpc_runs",
                      description="Choose, evaluate and time the receding-horizon scheduler.")
    sub = p.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("tune", help="choose the search on validation; writes configs/mpc.yaml")
    t.add_argument("--settings", default=DEFAULT_SWEEP, help="comma list of H:D:G:R:L:T "
                   "searches (horizon, interval, grid points, refinement rounds, the damping "
                   "axis' lower corner in action units, tie fraction)")
    t.add_argument("--draws", type=int, default=128, help="validation train draws (1..500)")
    t.add_argument("--out", type=Path, default=Path("configs/mpc.yaml"),
                   help="the stored search (default configs/mpc.yaml)")
    e = sub.add_parser("evaluate", help="mpc and mpc_privileged on a suite at preferences")
    e.add_argument("--suite", choices=("test", "shift"), required=True,
                   help="the suite to run every episode of")
    e.add_argument("--preferences", default="0.5,0.75,0.9", help="comma list of lambdas")
    e.add_argument("--variants", default=",".join(VARIANTS), help="comma list of policies "
                   f"(default {','.join(VARIANTS)}; the baselines: {','.join(BASELINES)})")
    e.add_argument("--out", type=Path, default=None, help="default configs/mpc_<suite>.yaml; "
                   "its other runs are kept")
    _add_report_commands(sub)
    m = sub.add_parser("timing", help="compute per decision on one episode (a speed table)")
    m.add_argument("--scenario", default="paper_fig11", help="the episode to time (noise seed 0)")
    m.add_argument("--threads", type=int, default=1, help="numba threads (default one core)")
    add_results_flag(m)
    a = p.parse_args(argv)
    cmd = "python -m hydro_env.tools.mpc_runs " + " ".join(sys.argv[1:] if argv is None else argv)
    t0 = time.perf_counter()
    if a.cmd == "report":
        print(readme_table() if a.readme else figure_dominance(a.suite) if a.figures
              else report(a.suite))
        return 0
    if a.cmd == "typical":
        return _typical_command(a, p)
    if a.cmd == "timing":
        if a.threads < 1:
            p.error(f"--threads must be >= 1, got {a.threads}")
        record(a.results, "bench_mpc", command_line("python -m hydro_env.tools.mpc_runs", argv),
               timing(a.scenario, a.threads))
        return 0
    if a.cmd == "tune":
        if not 1 <= a.draws <= len(VALIDATION_SEEDS):
            p.error(f"--draws must be in 1..{len(VALIDATION_SEEDS)}, got {a.draws}")
        try:
            sweep = parse_settings(a.settings)
        except ValueError as exc:
            p.error(str(exc))
        body, out = tune(sweep, a.draws), a.out
        what = "the receding-horizon search of mpc and mpc_privileged, chosen on validation"
    else:
        try:
            prefs = [float(v) for v in a.preferences.split(",") if v.strip()]
        except ValueError:
            p.error(f"--preferences: expected numbers, got {a.preferences!r}")
        variants = [v.strip() for v in a.variants.split(",") if v.strip()]
        if not variants:
            p.error("--variants: no policies given")
        out = a.out or Path("configs") / f"mpc_{a.suite}.yaml"
        previous = read_runs(out) if out.is_file() else None
        header = (f"# Schedulers on the {a.suite} suite, every episode, at each preference; each "
                  "run records its command and wall time.\n")

        def save(body: dict[str, Any]) -> None:
            write_runs(out, header, body)

        try:
            evaluate(a.suite, prefs, variants, previous, save, cmd)
        except ValueError as exc:
            p.error(str(exc))
        print(f"wrote {out} ({time.perf_counter() - t0:.0f} s)")
        return 0
    wall = time.perf_counter() - t0
    header = (f"# {what}.\n# Produced by: {cmd} ({wall:.0f} s wall, {date.today().isoformat()}).\n")
    write_yaml(out, header, {"command": cmd, **body})
    print(f"wrote {out} ({wall:.0f} s)")
    return 0


if __name__ == "__main__":
    run_command(main, "mpc_runs")
