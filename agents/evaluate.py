"""Compare a learned scheduler with the baselines: ``python -m agents.evaluate``.

    python -m agents.evaluate --model models/ppo_scheduler.zip --train-draws 4000

Runs the agent, the fuzzy scheduler, ``best_fixed`` and plain EDOBC on the
validation set (the paper's Figs. 11-14 and ``--train-draws`` seeded draws of
``train`` from seed 5000 on, sensor noise on) and prints the mean of ``cost``,
``velocity_rmse_mm_s`` and ``force_violation_rms_kN`` with 95 % bootstrap
confidence intervals, and whether the agent's cost interval lies below each
baseline's.
"""

from __future__ import annotations

import argparse
import sys
import time
from typing import Any

from baselines import FuzzyScheduler, load_best_fixed
from hydro_env.stats import bootstrap_ci

from .scheduler import load_scheduler, validation_metrics

KEYS = ("cost", "velocity_rmse_mm_s", "force_violation_rms_kN")


def compare(model: str, train_draws: int = 1000) -> dict[str, dict[str, tuple[float, float, float]]]:
    """Mean and 95 % CI of each key for the agent and each baseline."""
    seeds = range(5000, 5000 + train_draws)
    runs: dict[str, tuple[Any, dict[str, Any]]] = {
        "agent": (load_scheduler(model), {}),
        "fuzzy": (FuzzyScheduler(), {}),
        "best_fixed": (load_best_fixed(), {}),
        "edobc": (None, {"impedance": False}),
    }
    out = {}
    for name, (policy, kwargs) in runs.items():
        metrics = validation_metrics(policy, seeds, **kwargs)
        out[name] = {k: bootstrap_ci([m[k] for m in metrics]) for k in KEYS}
    return out


def main(argv: list[str] | None = None) -> int:
    """Command line."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default="models/ppo_scheduler.zip")
    parser.add_argument("--train-draws", type=int, default=4000)
    args = parser.parse_args(argv)
    if args.train_draws < 1:
        parser.error("--train-draws must be >= 1")
    t0 = time.perf_counter()
    try:
        res = compare(args.model, args.train_draws)
    except FileNotFoundError as exc:
        print(f"agents.evaluate: {exc}", file=sys.stderr)
        return 2
    n = 4 + args.train_draws
    print(f"validation: paper Figs. 11-14 + {args.train_draws} train draws ({n} episodes), "
          "sensor noise on; mean [95 % bootstrap CI]")
    print("| scheduler | " + " | ".join(KEYS) + " |")
    print("|---|" + "---|" * len(KEYS))
    for name, row in res.items():
        cells = [f"{m:.3f} [{lo:.3f}, {hi:.3f}]" for m, lo, hi in (row[k] for k in KEYS)]
        print(f"| {name} | " + " | ".join(cells) + " |")
    a = res["agent"]["cost"]
    for base in ("fuzzy", "best_fixed"):
        b = res[base]["cost"]
        print(f"agent vs {base}: mean cost {100 * (a[0] / b[0] - 1):+.1f} %, "
              f"CIs {'do not overlap' if a[2] < b[1] else 'OVERLAP'}")
    print(f"({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
