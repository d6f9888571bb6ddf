"""Headroom above 100: hindsight ceilings of richer impedance schedules.

``oracle_const``, the 100 of the normalized score, is the best constant (m_c, b_c)
of each episode, chosen in hindsight. A scheduler scores above 100 only by varying
the impedance within an episode, and doing that better than the best constant of
that very episode. How much room is there? This module measures two non-causal
ceilings on the same episodes as ``oracle_const``:

- ``oracle_switching``: per episode, the best rule of ``switching``'s class
  (b_over while F_L > F_Ld, b_under otherwise, one m_c) on a grid, in hindsight.
- ``oracle_segments``: per episode, a piecewise-constant schedule over ``K`` equal
  time segments, found greedily: segment k takes the grid constant that makes the
  whole episode cheapest when it is held from segment k to the end, the earlier
  segments fixed. Segment 0 alone is exactly ``oracle_const``, and no later
  segment can make the episode dearer.

Neither is a policy: both see the episode's future. Neither is a bound on every
scheduler either, since a state-dependent policy can do things outside both
classes. They tell how much these two ways of varying the impedance can gain over
the best constant when the future is known, which is more than any causal
scheduler of the same class gets. The run also prints the fuzzy scheduler, the
stored ``best_fixed`` and ``switching`` and the shipped agent on the same episodes,
with the score of each against the fuzzy scheduler and ``oracle_const`` there::

    python -m hydro_env.tools.headroom --seeds 100 --segments 5

The episodes are ``train`` draws of the tuning seeds (``TUNING_SEEDS``), which
``best_fixed`` and ``switching`` are tuned on, so the run touches neither the
validation nor the test suite. The default run took 37 minutes on 2 cores on a quiet
host and 54 on a busy one.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np
from tqdm import tqdm

from hydro_env.action import ActionMap
from hydro_env.baselines.grid import constant_actions, grid_metrics, log_grid, pair_metrics_many, wide_pairs
from hydro_env.baselines.oracle import GRID_B, GRID_M
from hydro_env.baselines.switching import SwitchingTable
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import Executor, add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import TUNING_SEEDS, score
from hydro_env.benchmark.stats import bootstrap_ci
from hydro_env.env import OBS_NAMES
from hydro_env.evaluation import episode_metrics_batch
from hydro_env.policy import Policy

_TIME = OBS_NAMES.index("time")
#: Masses of the default ``oracle_switching`` grid, N*s^2/m (decades over the wide range).
SWITCH_MASSES = (1.0, 10.0, 100.0, 1e3, 1e4, 1e5)
#: Log points along b_over and along b_under in the default ``oracle_switching`` grid.
SWITCH_GRID_B = 13


class SegmentSchedule:
    """Environment i plays ``schedule[i, k]`` during time segment k of K (a hindsight schedule).

    The segment is read from the observation's elapsed-time entry: ``k = floor(K*t/T)``,
    clipped to K - 1.
    """

    def __init__(self, schedule: np.ndarray) -> None:
        self.schedule = np.asarray(schedule, dtype=np.float32)  # (n_envs, K, 2)
        if self.schedule.ndim != 3 or self.schedule.shape[2] != 2:
            raise ValueError(f"schedule must have shape (n_envs, K, 2), got {self.schedule.shape}")

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The current segment's action of every environment (shape (n, 2))."""
        obs = np.asarray(observation)
        n_seg = self.schedule.shape[1]
        k = np.minimum((obs[:, _TIME] * n_seg).astype(np.int64), n_seg - 1)
        return self.schedule[np.arange(obs.shape[0]), k], state


def switching_costs(scenario: str, seeds: Sequence[int],
                    triples: Sequence[tuple[float, float, float]],
                    progress: bool = False, executor: Executor | None = None) -> np.ndarray:
    """Cost of every (seed, (m_c, b_over, b_under)) pair, shape (len(seeds), len(triples))."""
    amap = ActionMap.named("wide")
    rows = np.array([np.concatenate([amap.to_action(m, bo), amap.to_action(m, bu)])
                     for m, bo, bu in triples])
    return grid_metrics(scenario, seeds, rows, policy_of=SwitchingTable, progress=progress,
                        desc="oracle_switching", executor=executor)["total_cost"]


def segment_search(scenario: str, seeds: Sequence[int], pairs: Sequence[tuple[float, float]],
                   n_segments: int, progress: bool = False, executor: Executor | None = None
                   ) -> dict[str, np.ndarray]:
    """The greedy hindsight piecewise-constant schedule of each episode.

    Returns:
        ``cost`` (n,): the final schedule's episode cost; ``first`` (n,): the cost after
        segment 0 alone, which is the best constant of ``pairs`` (``oracle_const``);
        ``schedule`` (n, K): indices into ``pairs``.
    """
    if n_segments < 1:
        raise ValueError(f"need at least one segment, got {n_segments}")
    actions = constant_actions(pairs, ActionMap.named("wide"))
    n, n_pts = len(seeds), len(pairs)
    best = np.zeros((n, n_segments), dtype=np.int64)
    best_cost = np.full(n, np.inf)
    first = np.zeros(n)
    jobs = [(i, j) for i in range(n) for j in range(n_pts)]
    bar = tqdm(total=n_segments * len(jobs), desc="oracle_segments", unit="episode",
               disable=not progress)
    for k in range(n_segments):
        sched = np.empty((len(jobs), n_segments, 2), dtype=np.float32)
        for r, (i, j) in enumerate(jobs):
            sched[r, :k] = actions[best[i, :k]]
            sched[r, k:] = actions[j]
        flat = pair_metrics_many([(scenario, [seeds[i] for i, _ in jobs], sched)],
                                 policy_of=SegmentSchedule, desc=f"oracle_segments {k}",
                                 executor=executor, bar=bar)[0]["total_cost"]
        cost = flat.reshape(n, n_pts)
        j = cost.argmin(axis=1)
        better = cost[np.arange(n), j] < best_cost  # the held schedule is a candidate too
        best[better, k:] = j[better, None]
        best_cost[better] = cost[better, j[better]]
        if k == 0:
            first = best_cost.copy()
    bar.close()
    return {"total_cost": best_cost, "first": first, "schedule": best}


def policy_costs(scenario: str, seeds: Sequence[int]) -> dict[str, np.ndarray]:
    """Per-episode costs of the fuzzy scheduler, the stored constants and the shipped agent."""
    from hydro_env.agents import load_shipped
    from hydro_env.baselines import load_best_fixed, load_fuzzy, load_switching

    policies: dict[str, Policy] = {"fuzzy (paper)": load_fuzzy(), "best_fixed": load_best_fixed(),
                "switching": load_switching(), "PPO agent (ppo)": load_shipped("ppo")}
    return {name: np.array([m["total_cost"] for m in episode_metrics_batch(pol, scenario, seeds)])
            for name, pol in policies.items()}


def report(costs: dict[str, np.ndarray], fuzzy: str, oracle: str) -> str:
    """A Markdown table: mean cost [95 % CI], score, and gain over ``oracle``, per row."""
    f, o = costs[fuzzy].mean(), costs[oracle].mean()
    lines = ["| schedule | mean total_cost [95 % CI] | score | vs oracle_const "
             "| episodes below oracle_const |",
             "|---|---|---|---|---|"]
    for name, c in costs.items():
        _, lo, hi = bootstrap_ci(c)
        below = int(np.sum(c < costs[oracle] - 1e-12))
        lines.append(f"| {name} | {c.mean():.3f} [{lo:.3f}, {hi:.3f}] | {score(c.mean(), f, o):.1f} "
                     f"| {100.0 * (c.mean() / o - 1.0):+.1f} % | {below} of {c.size} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    """Command line: measure the hindsight ceilings and print the table."""
    p = OneLineParser(prog="python -m hydro_env.tools.headroom",
                      description="Hindsight ceilings above oracle_const (the score's 100).")
    p.add_argument("--seeds", type=int, default=100, help="train draws of the tuning seeds")
    p.add_argument("--segments", type=int, default=5, help="time segments of oracle_segments")
    p.add_argument("--grid-m", type=int, default=GRID_M, help="masses of the constant grid")
    p.add_argument("--grid-b", type=int, default=GRID_B, help="dampings of the constant grid")
    p.add_argument("--switch-masses", default=",".join(f"{m:g}" for m in SWITCH_MASSES),
                   help="comma list of m_c values of the switching grid, N*s^2/m")
    p.add_argument("--switch-grid-b", type=int, default=SWITCH_GRID_B,
                   help="log points along b_over and b_under (>= 2)")
    add_backend_arguments(p)
    a = p.parse_args(argv)
    try:
        masses = [float(m) for m in a.switch_masses.split(",") if m.strip()]
    except ValueError:
        p.error(f"--switch-masses: expected numbers, got {a.switch_masses!r}")
    amap = ActionMap.named("wide")
    if not masses or any(not amap.m_c[0] <= m <= amap.m_c[1] for m in masses):
        p.error(f"--switch-masses: need values in the wide range {amap.m_c}, got {a.switch_masses!r}")
    n_tune = len(TUNING_SEEDS)
    if not 1 <= a.seeds <= n_tune or a.segments < 1 or a.grid_m < 1 or a.grid_b < 1 \
            or a.switch_grid_b < 2:
        p.error(f"need --seeds in 1..{n_tune}, --segments >= 1, --grid-m, --grid-b >= 1 and "
                "--switch-grid-b >= 2")
    executor = executor_from_args(a, p)
    seeds = list(TUNING_SEEDS[:a.seeds])
    t0 = time.perf_counter()
    bs = [float(b) for b in log_grid(*amap.b_c, a.switch_grid_b)]
    triples = [(m, bo, bu) for m in masses for bo in bs for bu in bs]
    with executor:
        seg = segment_search("train", seeds, wide_pairs(amap, a.grid_m, a.grid_b), a.segments,
                             progress=True, executor=executor)
        switch = switching_costs("train", seeds, triples, progress=True,
                                 executor=executor).min(axis=1)
    costs = policy_costs("train", seeds)
    costs["oracle_const"] = seg["first"]
    costs["oracle_switching (hindsight)"] = switch
    costs[f"oracle_segments, K = {a.segments} (hindsight)"] = seg["total_cost"]
    costs["best of the three oracles"] = np.minimum.reduce([seg["first"], switch, seg["total_cost"]])
    wall = time.perf_counter() - t0
    print(f"{a.seeds} train draws (seeds {seeds[0]}..{seeds[-1]}); constants: {a.grid_m} x "
          f"{a.grid_b} log grid; switching: m_c in {{{a.switch_masses}}} x {a.switch_grid_b} x "
          f"{a.switch_grid_b}; score 0 = fuzzy, 100 = oracle_const on these episodes\n")
    print(report(costs, "fuzzy (paper)", "oracle_const"))
    print(f"\n({wall:.0f} s)")
    return 0


if __name__ == "__main__":
    run_command(main, "headroom")
