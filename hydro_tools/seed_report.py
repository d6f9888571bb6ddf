"""Aggregate training seeds from a ``hydro-bench`` run with rliable, as the reference table
does.

    python -m hydro_env.tools.seed_report results/seeds/metrics.csv --group ppo=ppo_s --group sac=sac_s

Each ``--group NAME=PREFIX`` collects the policies whose names start with PREFIX (one per
training seed). The file needs the ``fuzzy`` and ``oracle_const`` rows of the same
episodes (``fuzzy`` is a baseline and sets the scenarios, ``oracle_const`` the oracle
ratio's 1); ``best_fixed`` rows, when present, are the second baseline. The table is the reference table's
(:func:`hydro_env.benchmark.reference_results.table_text`), computed by the same code
(:func:`hydro_env.benchmark.reference_results.suite_stats`): per seed and scenario the
oracle ratio of its mean cost; over seeds x scenarios rliable's IQM, mean and optimality gap with
stratified bootstrap intervals; the mean cost over seeds; the probability of improvement
over each baseline. It needs the ``[stats]`` extra (rliable).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser

#: The suite name the rows of one metrics.csv are filed under
SUITE = "metrics"


def read_metrics(path: Path, metrics: tuple[str, ...] | None = None
                 ) -> dict[str, dict[tuple[str, int], dict[str, float]]]:
    """Per-policy episodes of a hydro-bench metrics.csv: {policy: {(scenario, seed): metrics}}
    (the reference results' reader,
    :func:`hydro_env.benchmark.reference_results.read_episodes`), ``metrics`` the columns it
    must have (default: those of an evaluation.csv)."""
    from hydro_env.benchmark.reference_results import EVALUATION_REQUIRED, read_episodes

    return read_episodes(path, "policy", EVALUATION_REQUIRED[3:] if metrics is None else metrics)


def episode_costs(path: Path) -> dict[str, np.ndarray]:
    """Per-policy episode costs of a metrics.csv, in (scenario, seed) order."""
    return {p: np.array([m["total_cost"] for _, m in sorted(eps.items())])
            for p, eps in read_metrics(path, ("total_cost",)).items()}


def main(argv: list[str] | None = None) -> int:
    """Command line: print the table of the groups."""
    p = OneLineParser(prog="python -m hydro_env.tools.seed_report",
                      description="Aggregate training seeds with rliable (IQM, mean, optimality "
                                  "gap, probability of improvement).")
    p.add_argument("metrics", type=Path, help="a hydro-bench metrics.csv")
    p.add_argument("--group", action="append", required=True, help="NAME=PREFIX of the seeds' policies")
    a = p.parse_args(argv)
    if not a.metrics.is_file():
        print(f"seed_report: {a.metrics} not found", file=sys.stderr)
        return 2
    try:
        from hydro_env.benchmark.reference_results import Algorithm, Run, suite_stats, table_text

        policies = read_metrics(a.metrics)
        if "fuzzy" not in policies or "oracle_const" not in policies:
            raise ValueError("the file needs fuzzy and oracle_const rows")
        groups: dict[str, Algorithm] = {}
        for spec in a.group:
            name, _, prefix = spec.partition("=")
            members = sorted(q for q in policies if q.startswith(prefix))
            if not name or not members:
                raise ValueError(f"--group {spec!r}: no policy starts with {prefix!r}")
            groups[name] = Algorithm(name, [Run(q, [], {SUITE: policies[q]}) for q in members])
        bases: dict[str, Algorithm] = {b: Algorithm(b, [Run(b, [], {SUITE: policies[b]})])
                 for b in ("best_fixed", "fuzzy") if b in policies}
        st = suite_stats(groups, bases, SUITE, Run("oracle_const", [], {
            SUITE: policies["oracle_const"]}))
        print(table_text(groups, {a.metrics.name: st}))
    except (ValueError, ImportError) as exc:
        print(f"seed_report: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    run_command(main, "seed_report")
