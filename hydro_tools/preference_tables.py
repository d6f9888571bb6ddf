"""``python -m hydro_env.tools.preference_tables``: the baselines at every preference of the set.

    python -m hydro_env.tools.preference_tables --suite tuning   # best_fixed per preference
    python -m hydro_env.tools.preference_tables --suite test     # oracle_const per preference
    python -m hydro_env.tools.preference_tables --suite shift

One run of the 11 x 25 constant grid over the suite's episodes serves every preference
(:mod:`hydro_env.baselines.preferences`). ``tuning`` (the ``train`` tuning draws,
seeds 1000-1199) chooses each preference's ``best_fixed`` and writes
``configs/preferences_tuning.yaml``; a reporting suite needs that file and writes, per
preference, every episode's ``oracle_const`` and the suite's cost of that preference's
``best_fixed`` to ``configs/preferences_<suite>.yaml``, with which preferences are *open*
(``oracle_const`` at most 0.85 x ``best_fixed``).

    python -m hydro_env.tools.preference_tables --evaluate runs/ppo_pref_s0/best_model.zip --suite test

runs one scheduler at every preference of the stored table of the suite (the episodes'
weights set to that preference; a conditioned scheduler is shown it) and prints, per
preference, its mean cost beside that preference's ``best_fixed`` and ``oracle_const``
with 95 % bootstrap intervals, the share of the gap from ``best_fixed`` to
``oracle_const`` it recovers, and its two objectives.

    python -m hydro_env.tools.preference_tables --figures ppo_preference

runs a conditioned scheduler at the preferences 0.05, 0.10, ..., 0.95 on each load-step
figure (Figs. 11-14 at the test noise seeds 100-103) and prints, per figure, the fuzzy
table's point (velocity_nrms, force_nrms: the two objectives), the preferences at which the scheduler
is lower on both axes, and its closest point.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

from hydro_env.baselines.grid import write_yaml
from hydro_env.baselines.oracle import ENV, GRID_B, GRID_M
from hydro_env.baselines.preferences import (
    best_fixed_per_preference,
    best_fixed_rows,
    grid_run,
    suite_per_preference,
    table_path,
)
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import OPEN_RATIO, PREFERENCES, TUNING_SEEDS, suite
from hydro_env.metrics import objective_point
from hydro_env.yaml_files import read_yaml

CHOICES = ("tuning", "test", "shift")


def evaluate(policy_name: str, suite_name: str) -> int:
    """Print one policy's comparison at every preference of a suite's stored table."""
    import numpy as np

    from hydro_env.agents.policies import PolicyError, build_policy, parse_policy
    from hydro_env.benchmark.protocol import scenario_label
    from hydro_env.benchmark.stats import bootstrap_ci
    from hydro_env.evaluation import suite_metrics

    source = table_path(suite_name)
    if not source.is_file():
        print(f"preferences: {source} is missing: run --suite {suite_name} first", file=sys.stderr)
        return 2
    try:
        policy, env_kwargs = build_policy(parse_policy(policy_name))
    except (PolicyError, ValueError, FileNotFoundError) as exc:
        print(f"preferences: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    entries = suite(suite_name)
    print(f"| preference | {policy_name} | best_fixed | oracle_const | vs best_fixed | "
          "gap recovered | velocity_nrms | force_nrms | velocity_rmse_mm_s | "
          "force_violation_rms_kN | open |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for row in read_yaml(source)["per_preference"]:
        preference = float(row["preference"])
        ms = suite_metrics(policy, entries, **{**env_kwargs, "preference": preference})
        keys = [(scenario_label(sc), int(s)) for sc, seeds in entries for s in seeds]
        ref = {(r["scenario"], int(r["seed"])): r for r in row["episodes"]}
        mine = np.array([m["total_cost"] for m in ms])
        fixed = np.array([ref[k]["best_fixed_cost"] for k in keys])
        oracle = np.array([ref[k]["total_cost"] for k in keys])
        c, bf, orc = bootstrap_ci(mine), bootstrap_ci(fixed), bootstrap_ci(oracle)
        # the gap is the measure where there is one to close (open); elsewhere the ratio
        # "-0 %" where the policy is that preference's best_fixed: the table's cost and the
        # run's differ in the last bits (a sum of the weighted terms against the mean cost)
        gap = (f"{100 * (bf[0] - c[0]) / (bf[0] - orc[0]):.0f} %".replace("-0 %", "0 %")
               if row["open"] else "-")
        vn, fn = objective_point(ms)
        v = np.mean([m["velocity_rmse_mm_s"] for m in ms])
        f = np.mean([m["force_violation_rms_kN"] for m in ms])
        print(f"| {preference:g} | {c[0]:.4g} [{c[1]:.4g}, {c[2]:.4g}] | {bf[0]:.4g} [{bf[1]:.4g}, "
              f"{bf[2]:.4g}] | {orc[0]:.4g} | {c[0] / bf[0]:.3f}x | {gap} | {vn:.3g} | "
              f"{fn:.3g} | {v:.3g} | {f:.3g} | "
              f"{'yes' if row['open'] else 'no'} |", flush=True)
    return 0


#: The preferences the figure check sweeps: the set's range in steps of 0.05.
FIGURE_SWEEP = tuple(round(0.05 * k, 2) for k in range(1, 20))


def figures(policy_name: str, sweep: tuple[float, ...] = FIGURE_SWEEP) -> int:
    """Print, per load-step figure (Figs. 11-14 at the test noise seeds), the fuzzy table's
    point and the conditioned policy's at each preference of ``sweep``, whether one of them
    is lower on both axes, and otherwise the closest (the largest dominance margin)."""
    import numpy as np

    from hydro_env.agents.policies import PolicyError, build_policy, parse_policy
    from hydro_env.baselines import FuzzyScheduler
    from hydro_env.benchmark.protocol import PAPER_LOAD_FIGS, TEST_NOISE_SEEDS, dominance_margins
    from hydro_env.evaluation import episode_metrics_batch

    try:
        policy, env_kwargs = build_policy(parse_policy(policy_name))
    except (PolicyError, ValueError, FileNotFoundError) as exc:
        print(f"preferences: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    if not str(env_kwargs.get("observation", "")).endswith("+preference"):
        print(f"preferences: {policy_name} is not conditioned on the preference", file=sys.stderr)
        return 2
    seeds = list(TEST_NOISE_SEEDS)

    point = objective_point

    print(f"| figure | fuzzy (velocity_nrms, force_nrms) | {policy_name}: lower on both "
          "axes at | closest (lambda: velocity_nrms, force_nrms; margin) |")
    print("|---|---|---|---|")
    met = 0
    for fig in PAPER_LOAD_FIGS:
        fz = point(episode_metrics_batch(FuzzyScheduler(), fig, seeds))
        pts = {preference: point(episode_metrics_batch(policy, fig, seeds,
                                                **{**env_kwargs, "preference": preference}))
               for preference in sweep}
        margins = dominance_margins(fz, np.array(list(pts.values())))
        preferences = list(pts)
        wins = [preferences[k] for k in np.flatnonzero(margins > 0)]
        k = int(np.argmax(margins))
        met += bool(wins)
        print(f"| {fig} | ({fz[0]:.3g}, {fz[1]:.3g}) | {', '.join(f'{x:g}' for x in wins) or 'none'} "
              f"| {preferences[k]:g}: ({pts[preferences[k]][0]:.3g}, {pts[preferences[k]][1]:.3g}); "
              f"{100 * margins[k]:+.1f} % |", flush=True)
    print(f"{met} of {len(PAPER_LOAD_FIGS)} figures: some preference is lower than fuzzy on both "
          f"axes (means over noise seeds {seeds[0]}-{seeds[-1]}; margin: the smaller relative "
          "gain of the two axes, positive when lower on both)")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Command line: compute and store one suite's table."""
    p = OneLineParser(prog="python -m hydro_env.tools.preference_tables",
                      description="best_fixed and oracle_const at every preference of the set, "
                                  "from one run of the constant grid.")
    p.add_argument("--suite", choices=CHOICES, default="tuning",
                   help="tuning (choose best_fixed per preference), test or shift (default tuning)")
    p.add_argument("--out", type=Path, default=None,
                   help="output YAML (default configs/preferences_<suite>.yaml)")
    p.add_argument("--evaluate", metavar="POLICY", default=None,
                   help="instead: run POLICY (a name of hydro-bench's --policies or a model "
                        "file) at every preference of the suite's stored table and print the "
                        "comparison")
    p.add_argument("--figures", metavar="POLICY", default=None,
                   help="instead: a conditioned POLICY at preferences 0.05 ... 0.95 on each of "
                        "Figs. 11-14 (test noise seeds) against the fuzzy table's point")
    add_backend_arguments(p)
    a = p.parse_args(argv)
    executor = executor_from_args(a, p)
    if executor.backend == "ray" and (a.figures is not None or a.evaluate is not None):
        p.error("--backend ray distributes the constant grid; --evaluate and --figures run here "
                "(hydro-bench --preferences --backend ray runs a policy at every preference)")
    if a.figures is not None:
        return figures(a.figures)
    if a.evaluate is not None:
        if a.suite == "tuning":
            p.error("--evaluate needs a reporting suite: --suite test or shift")
        return evaluate(a.evaluate, a.suite)
    out = a.out or Path("configs") / f"preferences_{a.suite}.yaml"
    command = f"python -m hydro_env.tools.preference_tables --suite {a.suite} --out {out}"
    tuned = None
    if a.suite != "tuning":
        try:
            tuned = best_fixed_rows()
        except FileNotFoundError as exc:
            print(f"preferences: {exc}", file=sys.stderr)
            return 2
    entries = [("train", list(TUNING_SEEDS))] if a.suite == "tuning" else suite(a.suite)
    t0 = time.perf_counter()
    with executor:
        pairs, episodes, res = grid_run(entries, executor=executor)
    write_table(a.suite, out, command, pairs, episodes, res, tuned,
                time.perf_counter() - t0)
    return 0


def write_table(suite_name: str, out: Path, command: str, pairs: list[tuple[float, float]],
                episodes: list[tuple[str, int]], res: dict[str, Any],
                tuned: list[dict] | None, wall: float) -> None:
    """Write one suite's per-preference table from a grid run (``tuned``: best_fixed per
    preference, for a reporting suite; None for the tuning draws) and print its lines."""
    body: dict = {"command": command, "suite": suite_name, "grid": [GRID_M, GRID_B], "env": ENV,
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
        what = (f"oracle_const and best_fixed per preference on the {suite_name} suite; open: "
                f"oracle_const <= {OPEN_RATIO:g} x best_fixed")
    header = (f"# {what}.\n# One run of the {GRID_M} x {GRID_B} constant grid serves every "
              "preference (the weights do not change an episode).\n"
              f"# Produced by: {command} ({wall:.0f} s wall).\n")
    write_yaml(out, header, body)
    print("\n".join(lines))
    print(f"wrote {out} ({wall:.0f} s)")


if __name__ == "__main__":
    run_command(main, "preference_tables")
