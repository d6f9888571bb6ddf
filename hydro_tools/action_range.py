"""The evidence behind the wide action range: where the best constants and the oscillations lie.

    python -m hydro_env.tools.action_range --train-draws 100

Runs a log grid of constant impedances that is one decade *wider* than the wide
action range on every side, on each built-in load-step scenario (noise seed 0) and
on ``--train-draws`` draws of ``train`` (tuning seeds). It prints

- for each scenario (and for the train draws), the best constant and whether it
  lies inside the wide range, and for draws whose best lies outside, how much more
  the best constant inside costs;
- the oscillation boundary: for each m_c, the largest b_c at which the loop
  oscillates on some built-in scenario (velocity RMSE above ``--osc-mm-s``,
  against a few mm/s where it is calm).

The wide range must hold every best constant and reach below the boundary.
"""

from __future__ import annotations

import time

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.baselines.grid import constant_actions, grid_metrics_many, log_grid
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import PAPER_FIGS, TUNING_SEEDS


def main(argv: list[str] | None = None) -> int:
    """Command line: print the table."""
    p = OneLineParser(prog="python -m hydro_env.tools.action_range",
                      description="Best constants and oscillation boundary.")
    p.add_argument("--train-draws", type=int, default=100, help="train draws (tuning seeds)")
    p.add_argument("--osc-mm-s", type=float, default=50.0,
                   help="velocity RMSE above which the loop counts as oscillating, mm/s")
    add_backend_arguments(p)
    a = p.parse_args(argv)
    if not 1 <= a.train_draws <= len(TUNING_SEEDS):
        p.error(f"--train-draws must be in 1..{len(TUNING_SEEDS)}")
    executor = executor_from_args(a, p)
    wide = ActionMap.named("wide")
    probe = ActionMap("log", (wide.m_c[0] / 10, wide.m_c[1] * 10), (wide.b_c[0] / 10, wide.b_c[1] * 10))
    ms = log_grid(*probe.m_c, 8)  # decades
    bs = log_grid(*probe.b_c, 17)  # half-decades
    pairs = [(float(m), float(b)) for m in ms for b in bs]
    actions = constant_actions(pairs, probe)
    t0 = time.perf_counter()
    runs = [(name, [0]) for name in PAPER_FIGS] + [("train", list(TUNING_SEEDS[: a.train_draws]))]
    with executor:
        results = grid_metrics_many(runs, actions, progress=True, desc="action_range grid",
                                    executor=executor, action_range=probe)
    print(f"grid: m_c {ms[0]:g} .. {ms[-1]:g} (decades), b_c {bs[0]:g} .. {bs[-1]:g} "
          f"(half-decades); wide range m_c {wide.m_c}, b_c {wide.b_c}\n")
    print("| scenario | best m_c | best b_c | its cost | inside wide |")
    print("|---|---|---|---|---|")
    boundary = np.zeros((len(ms), len(bs)), dtype=bool)
    inside_all = True
    for name, r in zip(PAPER_FIGS, results, strict=False):
        cost = r["total_cost"][0]
        j = int(np.argmin(cost))
        inside = wide.contains(*pairs[j])
        inside_all &= inside
        print(f"| {name} | {pairs[j][0]:g} | {pairs[j][1]:.3g} | {cost[j]:.3f} | {inside} |")
        boundary |= (r["velocity_rmse_mm_s"][0] > a.osc_mm_s).reshape(len(ms), len(bs))
    r = results[-1]
    best = np.argmin(r["total_cost"], axis=1)
    per_draw = [wide.contains(*pairs[j]) for j in best]
    inside_all &= all(per_draw)
    j = int(np.argmin(r["total_cost"].mean(axis=0)))
    in_wide = np.array([wide.contains(*pr) for pr in pairs])
    gaps = [r["total_cost"][i, in_wide].min() / r["total_cost"][i, best[i]] - 1.0
            for i in range(len(best)) if not per_draw[i]]
    print(f"| train ({a.train_draws} draws), per draw | | | | {sum(per_draw)} of {len(per_draw)} |")
    print(f"| train, mean over draws | {pairs[j][0]:g} | {pairs[j][1]:.3g} | "
          f"{r['total_cost'].mean(axis=0)[j]:.3f} | {wide.contains(*pairs[j])} |")
    if gaps:
        print(f"\ndraws whose best lies outside: the best constant inside the wide range costs at "
              f"most {100 * max(gaps):.3g} % more (median {100 * float(np.median(gaps)):.3g} %)")
    print(f"\noscillation boundary (velocity RMSE > {a.osc_mm_s:g} mm/s on a paper figure):\n")
    print("| m_c | largest oscillating b_c | inside wide |")
    print("|---|---|---|")
    reaches = False
    for i, m in enumerate(ms):
        osc = np.flatnonzero(boundary[i])
        if osc.size:
            b = bs[osc.max()]
            ok = wide.contains(m, b)
            reaches |= ok
            print(f"| {m:g} | {b:.3g} | {ok} |")
        else:
            print(f"| {m:g} | none on the grid | |")
    print(f"\nevery best constant inside the wide range: {inside_all}; the wide range reaches "
          f"oscillating constants: {reaches} ({time.perf_counter() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    run_command(main, "action_range")
