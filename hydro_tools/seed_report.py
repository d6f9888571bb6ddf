"""Aggregate training seeds from a ``hydro-bench`` run, in the manner of rliable.

    python -m hydro_env.tools.seed_report results/seeds/metrics.csv --group ppo=ppo_s --group sac=sac_s

Each ``--group NAME=PREFIX`` collects the policies whose names start with PREFIX
(one per training seed). For each seed it takes the suite's mean episode cost and
its normalized score (against the ``fuzzy`` and ``oracle_const`` rows of the same
file); across seeds it prints the mean and the interquartile mean with 95 %
percentile-bootstrap intervals over the seeds (Agarwal et al., 2021, stratified
here by resampling whole runs), the worst seed, and how many seeds beat each
baseline row of the file.
"""

from __future__ import annotations

import csv
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import bootstrap_iqm, score
from hydro_env.benchmark.stats import bootstrap_ci


def episode_costs(path: Path) -> dict[str, np.ndarray]:
    """Per-policy episode costs of a metrics.csv, in (scenario, seed) order."""
    rows: dict[str, list[tuple[str, int, float]]] = defaultdict(list)
    with path.open() as fh:
        for r in csv.DictReader(fh):
            rows[r["policy"]].append((r["scenario"], int(r["seed"]), float(r["total_cost"])))
    return {p: np.array([c for *_, c in sorted(v)]) for p, v in rows.items()}


def main(argv: list[str] | None = None) -> int:
    """Command line: print one table per group."""
    p = OneLineParser(prog="python -m hydro_env.tools.seed_report",
                      description="Aggregate training seeds (mean, IQM, bootstrap CIs).")
    p.add_argument("metrics", type=Path, help="a hydro-bench metrics.csv")
    p.add_argument("--group", action="append", required=True, help="NAME=PREFIX of the seeds' policies")
    a = p.parse_args(argv)
    if not a.metrics.is_file():
        print(f"seed_report: {a.metrics} not found", file=sys.stderr)
        return 2
    costs = episode_costs(a.metrics)
    if "fuzzy" not in costs or "oracle_const" not in costs:
        print("seed_report: the file needs fuzzy and oracle_const rows", file=sys.stderr)
        return 2
    baselines = [q for q in costs if q in ("edobc", "fuzzy", "best_fixed_paper", "best_fixed",
                                           "switching")]
    print("| group | seeds | mean total_cost [95 % CI] | IQM total_cost [95 % CI] | worst seed | mean score "
          "[95 % CI] | worst score | " + " | ".join(f"seeds below {b}" for b in baselines) + " |")
    print("|---|---|---|---|---|---|---|" + "---|" * len(baselines))
    for spec in a.group:
        name, _, prefix = spec.partition("=")
        members = sorted(q for q in costs if q.startswith(prefix))
        if not members:
            print(f"seed_report: no policy starts with {prefix!r}", file=sys.stderr)
            return 2
        per_seed = np.array([costs[q].mean() for q in members])
        scores = np.array([score(costs[q].mean(), costs["fuzzy"].mean(),
                                 costs["oracle_const"].mean()) for q in members])
        m = bootstrap_ci(per_seed)
        iq = bootstrap_iqm(per_seed)
        sm = bootstrap_ci(scores)
        beats = [f"{int(np.sum(per_seed < costs[b].mean()))} of {len(members)}" for b in baselines]
        print(f"| {name} | {len(members)} | {m[0]:.4g} [{m[1]:.4g}, {m[2]:.4g}] | "
              f"{iq[0]:.4g} [{iq[1]:.4g}, {iq[2]:.4g}] | {per_seed.max():.4g} | "
              f"{sm[0]:.4g} [{sm[1]:.4g}, {sm[2]:.4g}] | {scores.min():.4g} | " + " | ".join(beats) + " |")
    for b in baselines:
        print(f"{b}: mean total_cost {costs[b].mean():.4g}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
