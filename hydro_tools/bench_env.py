"""Environment throughput: ``python -m hydro_env.tools.bench_env``.

Measures, in one run and on the same machine:

- steps/s of ``gym.make("HydroImpedance-v2")`` (with gym.make's wrappers) and of
  ``gym.make("Pendulum-v1")``, both driven by the same kind of precomputed random
  actions, resetting when an episode ends;
- aggregate env-steps/s of the native vector env (``gym.make_vec(...,
  vectorization_mode="vector_entry_point")``) for N = 1, 16, 64 and 256;
- for the largest N, how one vector step splits into the compiled call, the
  sensor-noise draws and Python.

``--compare`` instead times, in turns in the same process and per round, the vector env
at N = 256 with the scalar kernel (one environment per thread at a time, the kernel
before lanes) and with the lane kernel (``hydro_env._kernel.LANES`` environments per
thread in lock-step), and the grid engine over the wide grid and 32 ``train`` draws as it
was before lanes and as it is (:func:`grid_run`), with the ratios.

Each figure is the best of ``--repeat`` timed runs after a warm-up (which also
triggers numba's compilation).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

import gymnasium as gym
import numpy as np

import hydro_env  # noqa: F401  (registers HydroImpedance-v2)
from hydro_env._kernel import LANES
from hydro_env.batch import BatchCore
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.env import HydroImpedanceVectorEnv
from hydro_env.tools.speed import Table, add_results_flag, command_line, record


def _single_env_run(env: gym.Env, actions: np.ndarray, seed: int) -> float:
    """Steps/s of one pass over ``actions``, resetting where an episode ends."""
    env.reset(seed=seed)
    t0 = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(a)
        if terminated or truncated:
            env.reset()
    return len(actions) / (time.perf_counter() - t0)


def single_env_rates(env_ids: list[str], steps: int, repeat: int) -> list[float]:
    """Best steps/s of each env over ``steps`` random actions.

    The envs take turns, one timed pass each per round, so that a slow spell of the
    machine weighs on all of them alike; the first round warms up (and compiles).
    """
    envs = [gym.make(env_id) for env_id in env_ids]
    rng = np.random.default_rng(0)
    actions = []
    for env_id, e in zip(env_ids, envs, strict=True):
        box = e.action_space
        if not isinstance(box, gym.spaces.Box):
            raise TypeError(f"{env_id}: a continuous (Box) action space is needed")
        actions.append(rng.uniform(box.low, box.high, size=(steps, *box.shape)).astype(np.float32))
    best = [0.0] * len(envs)
    for r in range(repeat + 1):
        for k, env in enumerate(envs):
            rate = _single_env_run(env, actions[k], r)
            if r > 0:
                best[k] = max(best[k], rate)
    for env in envs:
        env.close()
    return best


def render_rate(repeat: int, steps: int = 1000) -> float:
    """Best steps/s of the single env stepping and rendering an rgb_array frame each step."""
    env = gym.make("HydroImpedance-v2", scenario="paper_fig11", render_mode="rgb_array")
    best = 0.0
    for r in range(repeat + 1):
        env.reset(seed=r)
        t0 = time.perf_counter()
        for _ in range(steps):
            env.step(env.action_space.sample())
            env.render()
        if r > 0:
            best = max(best, steps / (time.perf_counter() - t0))
    env.close()
    return best


def _vector_pass(venv: Any, actions: np.ndarray, seed: int) -> float:
    """Aggregate env-steps/s of one pass of a vector env over ``actions`` (steps, N, 2)."""
    venv.reset(seed=seed)
    t0 = time.perf_counter()
    for a in actions:
        venv.step(a)
    return actions.shape[0] * actions.shape[1] / (time.perf_counter() - t0)


def vector_env_rate(num_envs: int, steps: int, repeat: int) -> float:
    """Best aggregate env-steps/s of the native vector env."""
    venv = gym.make_vec("HydroImpedance-v2", num_envs=num_envs,
                        vectorization_mode="vector_entry_point")
    rng = np.random.default_rng(0)
    actions = rng.uniform(-1, 1, size=(steps, num_envs, 2)).astype(np.float32)
    best = 0.0
    for r in range(repeat + 1):
        rate = _vector_pass(venv, actions, r)
        if r > 0:
            best = max(best, rate)
    venv.close()
    return best


def vector_step_breakdown(num_envs: int, steps: int) -> dict[str, float]:
    """Where a native vector step's time goes: mean seconds per step in each part.

    ``"kernel"`` is the batch core's ``step`` less its noise draws: the compiled,
    parallel call that advances every environment, and one index update;
    ``"noise"`` the sensor-noise draws (numpy, one chunk per environment every
    1000 ticks); ``"python"`` the rest of ``step``: action check, ``infos``,
    float32 observation and autoreset. Timers wrap the batch core's own methods, so
    the code timed is the code a user runs.
    """
    venv = gym.make_vec("HydroImpedance-v2", num_envs=num_envs,
                        vectorization_mode="vector_entry_point")
    native = venv.unwrapped
    assert isinstance(native, HydroImpedanceVectorEnv), type(native)
    core = native.core
    spent = {"core": 0.0, "noise": 0.0}

    def timed(fn: Callable[..., None], key: str) -> Callable[..., None]:
        def run(*args: Any) -> None:
            t = time.perf_counter()
            fn(*args)
            spent[key] += time.perf_counter() - t
        return run

    core.step = timed(core.step, "core")  # type: ignore[method-assign]
    core.refill_noise = timed(core.refill_noise, "noise")  # type: ignore[method-assign]
    actions = np.random.default_rng(0).uniform(-1, 1, size=(steps, num_envs, 2))
    venv.reset(seed=0)
    for a in actions[: steps // 4]:  # warm-up
        venv.step(a)
    spent.update(core=0.0, noise=0.0)
    t0 = time.perf_counter()
    for a in actions:
        venv.step(a)
    total = time.perf_counter() - t0
    venv.close()
    return {"kernel": (spent["core"] - spent["noise"]) / steps, "noise": spent["noise"] / steps,
            "python": (total - spent["core"]) / steps}


#: The grid engine's workload of ``--compare``: the wide grid (11 masses x 25 dampings)
#: over 32 tuning draws of ``train`` (the seeds best_fixed tunes on begin at 1000).
GRID_SHAPE = (11, 25)
GRID_SEEDS = tuple(range(1000, 1032))


def grid_seconds(previous: bool, seeds: tuple[int, ...] = GRID_SEEDS) -> float:
    """Wall time of :func:`grid_run`."""
    t0 = time.perf_counter()
    grid_run(previous, seeds)
    return time.perf_counter() - t0


def grid_run(previous: bool, seeds: tuple[int, ...] = GRID_SEEDS,
             shape: tuple[int, int] = GRID_SHAPE) -> dict[str, np.ndarray]:
    """``baselines.grid.grid_metrics`` over the wide grid (``shape``: masses by dampings)
    and ``seeds``: its metrics.

    ``previous``: the engine as it was before lanes, rebuilt here from today's parts: the
    scalar kernel, an episode that ends early restarted and stepped on until its batch
    ends (``elementwise=False``), each reset's steady start solved anew, every noise
    chunk drawn, and units of 512 environments. Otherwise the engine as it is. Both give the same metrics.
    """
    from unittest import mock

    from hydro_env import episode
    from hydro_env.action import ActionMap
    from hydro_env.baselines import grid
    from hydro_env.evaluation import episode_metrics_batch

    amap = ActionMap.named("wide")
    actions = grid.constant_actions(grid.wide_pairs(amap, *shape), amap)
    if not previous:
        return grid.grid_metrics("train", list(seeds), actions, progress=False)

    def unremembered(plant: Any, v0: float, u_load0: float, d0: float) -> np.ndarray:
        return episode.steady_state(plant, v0, u_load0, d0)[0]

    def restarting(policy: Any, scenario: Any, batch_seeds: Any, **kwargs: Any) -> Any:
        kwargs.pop("elementwise", None)
        return episode_metrics_batch(policy, scenario, batch_seeds, **kwargs)

    def drawn(core: BatchCore, i: int, rng: np.random.Generator) -> None:
        rng.standard_normal(out=core.NOISE[i])

    with mock.patch.object(episode, "_steady_start", unremembered), \
            mock.patch.object(grid, "episode_metrics_batch", restarting), \
            mock.patch.object(grid, "BATCH", 512), \
            mock.patch.object(BatchCore, "kernel", "scalar"), \
            mock.patch.object(BatchCore, "draw_noise", drawn):
        return grid.grid_metrics("train", list(seeds), actions, progress=False)


def compare(num_envs: int, steps: int, rounds: int, grid: bool) -> Table:
    """The scalar kernel against the lane kernel, in turns in this one process: per round,
    the vector env's env-steps/s with each (best of 3 passes, the kernels alternating) and,
    with ``grid``, the grid engine's wall time before lanes and now; and the ratios."""
    from tqdm import tqdm

    rows = []
    ratios: dict[str, list[float]] = {"env": [], "grid": []}
    kernels = ("scalar", "lanes")
    venvs = {k: gym.make_vec("HydroImpedance-v2", num_envs=num_envs,
                             vectorization_mode="vector_entry_point") for k in kernels}
    for k in kernels:
        venvs[k].unwrapped.core.use_kernel(k)  # type: ignore[attr-defined]
    actions = np.random.default_rng(0).uniform(-1, 1, (steps, num_envs, 2)).astype(np.float32)
    for k in kernels:  # warm-up: compile both
        _vector_pass(venvs[k], actions, 0)
    if grid:
        for previous in (True, False):
            grid_seconds(previous, GRID_SEEDS[:1])
    for r in tqdm(range(1, rounds + 1), desc="compare", unit="round"):
        # three passes each, the kernels in turns, so that a slow spell weighs on both
        rate = dict.fromkeys(kernels, 0.0)
        for p in range(3):
            for k in kernels:
                rate[k] = max(rate[k], _vector_pass(venvs[k], actions, 3 * r + p))
        ratios["env"].append(rate["lanes"] / rate["scalar"])
        rows.append((f"{r}", f"make_vec(num_envs={num_envs}), env-steps/s", f"{rate['scalar']:,.0f}",
                     f"{rate['lanes']:,.0f}", f"{ratios['env'][-1]:.2f}×"))
        if grid:
            before, now = grid_seconds(True), grid_seconds(False)
            ratios["grid"].append(before / now)
            rows.append((f"{r}", f"grid_metrics, {GRID_SHAPE[0] * GRID_SHAPE[1]} constants × "
                         f"{len(GRID_SEEDS)} train draws, s", f"{before:.1f}", f"{now:.1f}",
                         f"{ratios['grid'][-1]:.2f}×"))
    for venv in venvs.values():
        venv.close()
    notes = [f"{what}: speed-up {min(v):.2f}×–{max(v):.2f}× over {len(v)} rounds"
             for what, v in (("vector env", ratios["env"]), ("grid engine", ratios["grid"])) if v]
    notes.append("The two take turns in one process (the same machine state) and give the "
                 "same results bit for bit (tests/test_kernel.py, tests/test_evaluation.py). "
                 "Vector env: the scalar kernel against the lane kernel "
                 f"({LANES} environments per thread in lock-step). Grid engine: as it was "
                 "before lanes (the scalar kernel; an episode that ends early restarted and "
                 "stepped on until its batch ends; every steady start solved anew; every noise "
                 "chunk drawn) against today's (lanes; ended episodes left alone; the starts "
                 "and noise chunks of the draws remembered).")
    return Table("The lane kernel against the scalar kernel (bench_env --compare)",
                 ("round", "workload", "before (scalar)", "now (lanes)", "speed-up"),
                 tuple(rows), tuple(notes))


def _vector_steps(total: int, num_envs: int) -> int:
    """Steps of a vector-env run: ``total`` shared out per 16 environments, at least 200."""
    return max(total // max(num_envs // 16, 1), 200)


def main(argv: list[str] | None = None) -> None:
    """Run the benchmark and print its table."""
    prog = "python -m hydro_env.tools.bench_env"
    parser = OneLineParser(prog=prog, description="Throughput of HydroImpedance-v2.")
    parser.add_argument("--steps", type=int, default=20_000, help="steps of the single-env runs")
    parser.add_argument("--vector-steps", type=int, default=2_000,
                        help="steps of each vector-env run")
    parser.add_argument("--sizes", default="1,16,64,256", help="vector-env sizes")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs (best is reported)")
    parser.add_argument("--compare", action="store_true",
                        help="instead: the scalar kernel against the lane kernel, in turns, "
                             "--repeat rounds (the vector env at the largest of --sizes, and "
                             "the grid engine)")
    parser.add_argument("--no-grid", action="store_true",
                        help="with --compare: leave the grid engine out (about a minute a round)")
    add_results_flag(parser)
    args = parser.parse_args(argv)
    if args.steps < 1 or args.vector_steps < 1 or args.repeat < 1:
        parser.error("--steps, --vector-steps and --repeat must be >= 1")
    if args.no_grid and not args.compare:
        parser.error("--no-grid goes with --compare")
    if args.compare:
        n = max(int(s) for s in args.sizes.split(",") if s)
        record(args.results, "bench_env_compare", command_line(prog, argv),
               compare(n, _vector_steps(args.vector_steps, n), args.repeat, not args.no_grid))
        return
    sizes = [int(s) for s in args.sizes.split(",") if s]
    hydro, pendulum = single_env_rates(["HydroImpedance-v2", "Pendulum-v1"], args.steps,
                                       args.repeat)
    rows = [("gym.make('Pendulum-v1')", f"{pendulum:,.0f}", "1.00×"),
            ("gym.make('HydroImpedance-v2')", f"{hydro:,.0f}", f"{hydro / pendulum:.2f}×")]
    for n in sizes:
        rate = vector_env_rate(n, _vector_steps(args.vector_steps, n), args.repeat)
        rows.append((f"make_vec('HydroImpedance-v2', num_envs={n})", f"{rate:,.0f}",
                     f"{rate / pendulum:.2f}×"))
    notes = []
    if sizes:
        n = max(sizes)
        parts = vector_step_breakdown(n, _vector_steps(args.vector_steps, n))
        total = sum(parts.values())
        notes.append(f"num_envs={n}, one step = {total * 1e3:.3f} ms: "
                     + ", ".join(f"{k} {v * 1e3:.3f} ms ({v / total:.0%})" for k, v in parts.items())
                     + f"; the compiled call alone would give {n / parts['kernel']:,.0f} "
                     "env-steps/s.")
    notes.append(f"render_mode='rgb_array': {render_rate(args.repeat):,.0f} steps/s with a frame "
                 "each.")
    notes.append(f"Best of {args.repeat} after a warm-up. One HydroImpedance-v2 step = 10 control "
                 "ticks of 1 ms, each with 4 RK4 plant substeps, sensors, EDOBC and the impedance "
                 "rule.")
    record(args.results, "bench_env", command_line(prog, argv), Table(
        "Environment steps against Pendulum-v1 (bench_env)",
        ("environment", "steps/s", "vs Pendulum-v1"), tuple(rows), tuple(notes)))


if __name__ == "__main__":
    run_command(main, "bench_env")
