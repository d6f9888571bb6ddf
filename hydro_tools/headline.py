"""Which statistic of the episode cost should head the tables: the mean or the IQM?

    python -m hydro_env.tools.headline results/demo/test/metrics.csv \
        results/demo/shift/metrics.csv results/seeds/test/metrics.csv \
        results/seeds/shift/metrics.csv --group ppo=ppo_s

reads ``hydro-bench`` runs on several suites, each ``metrics.csv`` in a folder named after
its suite (the files of one folder name are one suite: their policies are pooled, the
first file's rows where two have the same policy), with the seeds of a training recipe
among them (``--group NAME=PREFIX``, as ``seed_report`` takes it), and prints, for the
mean and for the interquartile mean (IQM) of the episode cost, how stable each is:

- **across training seeds**: per suite, the coefficient of variation (std/mean) of the
  statistic over the group's seeds, and its range relative to the median seed;
- **across suites**: Kendall's tau between the suites' orderings of every policy of the
  files (1: the same ladder on every suite);
- **against a few episodes**: per suite, the largest relative change of any policy's
  statistic when its costliest 5 % of episodes are left out.

The more stable statistic is the better headline; docs/benchmark.md "The headline" has
the measurement and the choice.
"""

from __future__ import annotations

import sys
from itertools import combinations
from pathlib import Path

import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import iqm
from hydro_env.tools.seed_report import episode_costs

#: The share of an episode set, costliest first, whose removal the tail check measures.
TAIL = 0.05
STATISTICS = {"mean": lambda x: float(np.mean(x)), "IQM": iqm}


def kendall_tau(a: list[float], b: list[float]) -> float:
    """Kendall's tau-a of two scorings of the same items (pairs tied in either count 0)."""
    n = len(a)
    if n < 2:
        raise ValueError("need at least two items")
    s = sum(np.sign(a[i] - a[j]) * np.sign(b[i] - b[j]) for i, j in combinations(range(n), 2))
    return float(s / (n * (n - 1) / 2))


def without_tail(x: np.ndarray, share: float = TAIL) -> np.ndarray:
    """``x`` without its costliest ``share`` (at least one value when there are 20 or more)."""
    k = int(np.floor(share * x.size))
    return np.sort(x)[: x.size - k] if k else x


def stability(suites: dict[str, dict[str, np.ndarray]], prefix: str) -> list[dict[str, object]]:
    """One row per statistic: the seeds' coefficient of variation and relative range per
    suite, the suites' Kendall tau, and the largest tail change per suite."""
    common = sorted(set.intersection(*(set(c) for c in suites.values())))
    seeds = [p for p in common if p.startswith(prefix)]
    if len(seeds) < 2:
        raise ValueError(f"fewer than two policies named {prefix}* in every file")
    rows = []
    for name, stat in STATISTICS.items():
        row: dict[str, object] = {"statistic": name}
        ladders = {}
        for label, costs in suites.items():
            vals = np.array([stat(costs[p]) for p in seeds])
            row[f"{label} seed CV"] = float(vals.std(ddof=1) / vals.mean())
            row[f"{label} seed range / median"] = float(np.ptp(vals) / np.median(vals))
            ladders[label] = [stat(costs[p]) for p in common]
            row[f"{label} tail change"] = max(
                abs(stat(without_tail(costs[p])) / stat(costs[p]) - 1.0) for p in common)
        labels = list(suites)
        taus = [kendall_tau(ladders[x], ladders[y]) for x, y in combinations(labels, 2)]
        row["suites' Kendall tau"] = float(np.mean(taus)) if taus else float("nan")
        rows.append(row)
    return rows


def main(argv: list[str] | None = None) -> int:
    """Command line: print the stability table."""
    p = OneLineParser(prog="python -m hydro_env.tools.headline",
                      description="Mean or IQM of the episode cost: which is stabler across "
                                  "training seeds, suites and a few episodes.")
    p.add_argument("metrics", type=Path, nargs="+", help="hydro-bench metrics.csv, one per suite")
    p.add_argument("--group", required=True, help="NAME=PREFIX of the training seeds' policies")
    a = p.parse_args(argv)
    missing = [str(m) for m in a.metrics if not m.is_file()]
    if missing:
        print(f"headline: not found: {', '.join(missing)}", file=sys.stderr)
        return 2
    name, _, prefix = a.group.partition("=")
    if not prefix:
        print(f"headline: --group wants NAME=PREFIX, got {a.group!r}", file=sys.stderr)
        return 2
    suites: dict[str, dict[str, np.ndarray]] = {}
    for m in a.metrics:  # pooled by the suite folder's name, the first file's rows first
        pooled = suites.setdefault(m.parent.name or str(m), {})
        for policy, costs in episode_costs(m).items():
            pooled.setdefault(policy, costs)
    try:
        rows = stability(suites, prefix)
    except ValueError as exc:
        print(f"headline: {exc}", file=sys.stderr)
        return 2
    cols = list(rows[0])
    print(f"group {name} ({prefix}*): {len([q for q in suites[next(iter(suites))] if q.startswith(prefix)])} "
          f"seeds; policies in every file: {len(set.intersection(*(set(c) for c in suites.values())))}")
    print("| " + " | ".join(cols) + " |")
    print("|" + "---|" * len(cols))
    for r in rows:
        print("| " + " | ".join(f"{v:.3f}" if isinstance(v, float) else str(v) for v in r.values())
              + " |")
    return 0


if __name__ == "__main__":
    run_command(main, "headline")
