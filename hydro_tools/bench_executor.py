"""The grid engine on each backend: ``python -m hydro_env.tools.bench_executor``.

Times ``baselines.grid.grid_metrics`` over the wide grid (11 masses x 25 dampings) and 32
``train`` draws (the workload of ``bench_env --compare``) on

- the local default: this process, numba's thread pool over every core (``--jobs 1``);
- 2 local worker processes with one numba thread each (``--jobs 2``);
- a local Ray cluster of 1 worker, and of 2 workers, each with one numba thread
  (``--backend ray --jobs 1`` and ``--jobs 2``).

The four take turns within each round, so that a slow spell of the shared machine weighs on
all of them alike. Each timing starts with the workers up and warm: the pool or cluster is
started, and every worker has run one small unit (imports, numba's cache), before the clock
starts; the start-up is printed beside it. Every run's metrics are checked to be equal to
the local default's, to the last digit.

    python -m hydro_env.tools.bench_executor --rounds 3
"""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import Executor, LocalExecutor, RayExecutor
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.tools import bench_env
from hydro_env.tools.speed import Table, add_results_flag, command_line, record

#: The workload: bench_env --compare's, the wide grid over these train draws.
GRID_SHAPE = bench_env.GRID_SHAPE
GRID_SEEDS = bench_env.GRID_SEEDS

#: label -> how to build the executor
SETUPS: dict[str, Callable[[], Executor]] = {
    "local default (1 process, numba threads on every core)": lambda: LocalExecutor(1),
    "local, 2 worker processes x 1 numba thread": lambda: LocalExecutor(2),
    "Ray, 1 worker x 1 numba thread": lambda: RayExecutor(1),
    "Ray, 2 workers x 1 numba thread": lambda: RayExecutor(2),
}


def workload() -> tuple[np.ndarray, list[int]]:
    """The constant actions of the grid and the draws' seeds."""
    from hydro_env.action import ActionMap
    from hydro_env.baselines.grid import constant_actions, wide_pairs

    amap = ActionMap.named("wide")
    return constant_actions(wide_pairs(amap, *GRID_SHAPE), amap), list(GRID_SEEDS)


def timed_grid(make: Callable[[], Executor], actions: np.ndarray, seeds: list[int]
               ) -> tuple[float, float, dict[str, np.ndarray]]:
    """(start-up seconds, grid seconds, metrics) of the grid on a fresh executor."""
    from hydro_env.baselines.grid import grid_metrics

    t0 = time.perf_counter()
    with make() as ex:
        # warm every worker: one tiny unit each (imports and numba's cached machine code)
        grid_metrics("train", seeds[:1], actions[: 2 * ex.workers], executor=ex)
        t1 = time.perf_counter()
        res = grid_metrics("train", seeds, actions, executor=ex)
        t2 = time.perf_counter()
    return t1 - t0, t2 - t1, res


def run(rounds: int, setups: dict[str, Callable[[], Executor]] | None = None,
        progress: bool = True) -> Table:
    """The table of :func:`timed_grid` over ``rounds`` rounds of every setup."""
    from tqdm import tqdm

    setups = SETUPS if setups is None else setups
    actions, seeds = workload()
    labels = list(setups)
    seconds: dict[str, list[float]] = {k: [] for k in labels}
    startup: dict[str, list[float]] = {k: [] for k in labels}
    reference: dict[str, np.ndarray] | None = None
    with tqdm(total=rounds * len(labels), desc="bench_executor", unit="run",
              disable=not progress) as bar:
        for r in range(rounds):
            order = labels if r % 2 == 0 else labels[::-1]
            for label in order:
                up, took, res = timed_grid(setups[label], actions, seeds)
                if reference is None:
                    reference = res
                elif any(not np.array_equal(reference[m], res[m]) for m in reference):
                    raise AssertionError(f"{label}: the metrics differ from the first run's")
                seconds[label].append(took)
                startup[label].append(up)
                bar.update()
    base = labels[0]
    rows = []
    for label in labels:
        s = seconds[label]
        rows.append((label, " / ".join(f"{v:.1f}" for v in s), f"{np.median(startup[label]):.1f}",
                     " / ".join(f"{b / v:.2f}×" for b, v in zip(seconds[base], s, strict=True))))
    notes = []
    pairs = [("Ray, 2 workers x 1 numba thread", "Ray, 1 worker x 1 numba thread"),
             ("local, 2 worker processes x 1 numba thread",
              "local default (1 process, numba threads on every core)")]
    for two, one in pairs:
        if two in seconds and one in seconds:
            ratio = [a / b for a, b in zip(seconds[one], seconds[two], strict=True)]
            notes.append(f"{two} against {one}: {min(ratio):.2f}×–{max(ratio):.2f}× per round")
    from hydro_env.baselines.grid import BATCH

    notes.append(f"Grid: {GRID_SHAPE[0] * GRID_SHAPE[1]} constants × {len(seeds)} train draws "
                 f"= {GRID_SHAPE[0] * GRID_SHAPE[1] * len(seeds)} episodes in units of {BATCH} "
                 "environments, on a 2-core machine's local processes. Timed with the workers up and warm; "
                 "start-up: the pool or cluster started and each worker's first unit run. "
                 "Every run's metrics equal the first run's to the last digit.")
    return Table("The grid engine on each backend (bench_executor)",
                 ("setup", "grid, s (per round)", "start-up, s (median)",
                  "vs local default (per round)"), tuple(rows), tuple(notes))


def main(argv: list[str] | None = None) -> None:
    """Run the benchmark and print its table."""
    prog = "python -m hydro_env.tools.bench_executor"
    parser = OneLineParser(prog=prog, description="The grid engine on each backend.")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of every setup (default 3)")
    parser.add_argument("--no-ray", action="store_true",
                        help="only the local setups (so too when Ray is not installed)")
    add_results_flag(parser)
    args = parser.parse_args(argv)
    if args.rounds < 1:
        parser.error("--rounds must be >= 1")
    import importlib.util

    no_ray = args.no_ray or importlib.util.find_spec("ray") is None
    setups = {k: v for k, v in SETUPS.items() if not (no_ray and k.startswith("Ray"))}
    record(args.results, "bench_executor", command_line(prog, argv), run(args.rounds, setups))


if __name__ == "__main__":
    run_command(main, "bench_executor")
