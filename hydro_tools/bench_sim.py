"""Speed benchmark of the simulator core: ``python -m hydro_env.tools.bench_sim``.

Prints the closed-loop real-time factor of one actuator (1 kHz control, RK4
substeps as configured (4 per tick by default), sensors with noise, EDOBC and the impedance rule all inside
the compiled call), the cost of one plant substep, and the time per control tick of one
actuator in the scalar kernel, of one lane of a lane group and of a full group
(``hydro_env._kernel.LANES`` actuators in lock-step), with the throughput ratios. Each figure is the best
of ``--repeat`` timed runs after a warm-up run (which also triggers compilation).
"""

from __future__ import annotations

import time

import numpy as np

from hydro_env import _kernel
from hydro_env._layout import N_TR
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.episode import make_episode, pack_episode, pack_plant
from hydro_env.params import ActuatorParams, SimParams
from hydro_env.plant import equilibrium
from hydro_env.scenario import parse_scenario
from hydro_env.tools.speed import Table, add_results_flag, command_line, record

#: 10 s at constant speed with two load steps (as the paper's Figs. 11-14).
BENCH_SCENARIO = {"name": "bench_10s", "duration": 10.0,
                  "velocity": {"kind": "constant", "value": 0.03},
                  "load": {"steps": [[0.0, -1.5], [3.3, -1.0], [6.6, -1.5]], "ramp": 0.05}}


def time_closed_loop(repeat: int) -> tuple[float, float]:
    """Best wall time of one 10 s closed-loop episode, and the simulated duration."""
    ep = make_episode(parse_scenario(BENCH_SCENARIO), sensor_noise=True, seed=0)
    n = ep.n_ticks
    trace = np.zeros((n, N_TR))
    best = np.inf
    for _ in range(repeat + 1):  # the first run warms up (and compiles)
        block = pack_episode(ep)
        t0 = time.perf_counter()
        _kernel.closed_loop(block, ep.noise, n, 550.0, 2.4e6, trace)
        best = min(best, time.perf_counter() - t0)
    return best, ep.scenario.duration


def time_lanes(repeat: int, n_ticks: int = 2000) -> tuple[float, float, float]:
    """Best wall time per control tick of: one actuator in the scalar kernel
    (``closed_loop``), one lane of a lane group (the others empty), and a full group of
    ``_kernel.LANES`` lanes (``closed_loop_lanes``); the BENCH_SCENARIO's first ticks."""
    L = _kernel.LANES
    ep = make_episode(parse_scenario(BENCH_SCENARIO), sensor_noise=True, seed=0)
    S = np.stack([pack_episode(ep)] * L)
    NOISE = np.stack([ep.noise[:n_ticks]] * L)
    TRACE = np.zeros((L, n_ticks, N_TR))
    MB = np.tile([550.0, 2.4e6], (L, 1))
    W, flags, done = np.zeros(_kernel.W_LEN), np.zeros(L, np.int64), np.zeros(L, np.int64)
    nidx = np.zeros(L, np.int64)

    def group(rows: np.ndarray) -> float:
        blocks = S.copy()
        t0 = time.perf_counter()
        _kernel.closed_loop_lanes(blocks, rows, NOISE, nidx, n_ticks, MB, TRACE, W, (flags, done))
        return time.perf_counter() - t0

    def scalar() -> float:
        block = S[0].copy()
        t0 = time.perf_counter()
        _kernel.closed_loop(block, NOISE[0], n_ticks, 550.0, 2.4e6, TRACE[0])
        return time.perf_counter() - t0

    one = np.full(L, -1, np.int64)
    one[0] = 0
    full = np.arange(L, dtype=np.int64)
    best = [np.inf, np.inf, np.inf]
    for r in range(repeat + 1):  # in turns; the first round warms up (and compiles)
        for k, f in enumerate((scalar, lambda: group(one), lambda: group(full))):
            t = f()
            if r > 0:
                best[k] = min(best[k], t)
    return best[0] / n_ticks, best[1] / n_ticks, best[2] / n_ticks


def time_substep(repeat: int, n_samples: int = 20_000) -> float:
    """Best wall time of one RK4 plant substep, s."""
    p = ActuatorParams.default()
    pp = pack_plant(p)
    sim = SimParams.default()
    n_sub = sim.substeps_for(p)
    h = sim.dt_control / n_sub
    u = np.full(n_samples, 1.0)
    ul = np.full(n_samples, -1.0)
    out = np.zeros((n_samples + 1, 7))
    best = np.inf
    for _ in range(repeat + 1):
        x = equilibrium(p)
        t0 = time.perf_counter()
        _kernel.open_loop(x, u, ul, h, n_sub, pp, out)
        best = min(best, time.perf_counter() - t0)
    return best / (n_samples * n_sub)


def main(argv: list[str] | None = None) -> None:
    """Run the benchmark and print its table (and record it with ``--results``)."""
    prog = "python -m hydro_env.tools.bench_sim"
    parser = OneLineParser(prog=prog, description="Speed benchmark of the hydro-impedance core.")
    parser.add_argument("--repeat", type=int, default=5, help="timed runs (best is reported)")
    add_results_flag(parser)
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be >= 1")
    t0 = time.perf_counter()
    wall, sim_t = time_closed_loop(args.repeat)
    ns = 1e9 * time_substep(args.repeat)
    t_scalar, t_one, t_full = time_lanes(args.repeat)
    total = time.perf_counter() - t0
    L = _kernel.LANES
    sim = SimParams.default()
    n_sub = sim.substeps_for(ActuatorParams.default())
    rows = (("closed loop, 10 s episode: wall time", f"{1e3 * wall:.2f} ms"),
            ("closed loop: real-time factor", f"{sim_t / wall:.0f}×"),
            ("closed loop: per control tick", f"{1e6 * wall / (sim_t / sim.dt_control):.3f} µs"),
            (f"plant RK4 substep (h = {sim.dt_control / n_sub:.2e} s, {n_sub} per tick)",
             f"{ns:.1f} ns"),
            ("one actuator, scalar kernel: per control tick", f"{1e6 * t_scalar:.3f} µs"),
            (f"lane group, 1 of {L} lanes running: per control tick", f"{1e6 * t_one:.3f} µs"),
            (f"lane group, {L} of {L} lanes running: per control tick", f"{1e6 * t_full:.3f} µs"),
            (f"{L} lanes against {L}× one actuator (scalar): throughput", f"{L * t_scalar / t_full:.2f}×"),
            (f"{L} lanes against {L}× one lane: throughput", f"{L * t_one / t_full:.2f}×"))
    record(args.results, "bench_sim", command_line(prog, argv), Table(
        "The compiled closed loop (bench_sim)", ("quantity", "value"), rows,
        (f"Best of {args.repeat} after a warm-up; the whole benchmark, compilation included, "
         f"took {total:.1f} s. One actuator: 1 kHz control, RK4 substeps, sensors with noise, "
         "EDOBC and the impedance rule, all in one compiled call. A lane group steps "
         f"{L} actuators in lock-step in one thread (the batch kernel); an empty lane costs "
         f"what a running one does in the vectorized parts, so {L} lanes give at most {L}× the "
         "throughput of one lane.",)))


if __name__ == "__main__":
    run_command(main, "bench_sim")
