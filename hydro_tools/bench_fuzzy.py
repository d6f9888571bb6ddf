"""Speed of the fuzzy scheduler: ``python -m hydro_env.tools.bench_fuzzy``.

Prints, side by side: one scikit-fuzzy control-API evaluation (the reference),
one ``FuzzyScheduler.predict`` on a single observation from Python, the batched
``infer`` per input, and one decision inside the compiled loop (a compiled loop of
decisions, and the extra cost per tick of a 10 s closed loop with the fuzzy
scheduler at 1 kHz over the same loop with a constant schedule).
"""

from __future__ import annotations

import time
from pathlib import Path

import numba as nb
import numpy as np

from hydro_env import _fuzzy, _kernel
from hydro_env._layout import N_TR, TR
from hydro_env.baselines.fuzzy import TABLES, FuzzyScheduler, load_fuzzy
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.episode import make_episode, pack_episode
from hydro_env.scenario import parse_scenario
from hydro_env.tools.bench_sim import BENCH_SCENARIO
from hydro_env.tools.speed import Table, add_results_flag, command_line, record


@nb.njit(cache=True)
def _decide_loop(fz, inputs, out):  # noqa: ANN001, ANN202
    s = np.zeros(_fuzzy.SCRATCH_LEN)
    acc = 0.0
    for i in range(inputs.shape[0]):
        m_c, b_c = _fuzzy.decide(fz, inputs[i, 0], inputs[i, 1], inputs[i, 2], s)
        acc += m_c + b_c
    out[0] = acc


def _best(f, repeat: int) -> float:  # noqa: ANN001
    f()
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        best = min(best, time.perf_counter() - t0)
    return best


def main(argv: list[str] | None = None) -> None:
    """Run the benchmark and print its table."""
    prog = "python -m hydro_env.tools.bench_fuzzy"
    parser = OneLineParser(prog=prog, description="Speed of the fuzzy scheduler.")
    parser.add_argument("--repeat", type=int, default=5, help="timed runs (best is reported)")
    parser.add_argument("--table", default="fuzzy",
                        help="fuzzy (the paper's), fuzzy_tuned, fuzzy_distilled or a YAML path")
    add_results_flag(parser)
    args = parser.parse_args(argv)
    fs = load_fuzzy(args.table) if args.table in TABLES else FuzzyScheduler(args.table)
    rng = np.random.default_rng(0)
    pts = rng.uniform([0, -1, 0], [1, 1, 1], (200, 3))
    sim = fs.reference_system()
    n_ref = 20
    t_ref = _best(lambda: [fs.reference_infer(sim, *p) for p in pts[:n_ref]], 1) / n_ref
    obs = np.zeros(13, dtype=np.float32)
    obs[:3] = (0.4, 0.2, 0.1)
    n_pred = 20_000
    t_pred = _best(lambda: [fs.predict(obs) for _ in range(n_pred)], args.repeat) / n_pred
    big = rng.uniform([0, -1, 0], [1, 1, 1], (100_000, 3))
    t_batch = _best(lambda: fs.infer(big[:, 0], big[:, 1], big[:, 2]), args.repeat) / len(big)
    phys = np.column_stack([big[:, 0] * 0.05, big[:, 1] * 76970.0, big[:, 2] * 1e5])
    out = np.zeros(1)
    fz = fs.in_loop_table()
    t_loop = _best(lambda: _decide_loop(fz, phys, out), args.repeat) / len(phys)
    ep = make_episode(parse_scenario(BENCH_SCENARIO), seed=0)
    trace = np.zeros((ep.n_ticks, N_TR))

    def closed(use_fuzzy: bool) -> None:
        block = pack_episode(ep, impedance=True, fz=fz if use_fuzzy else None)
        if use_fuzzy:  # the kernel's variant with the in-loop table compiled in
            _kernel.closed_loop(block, ep.noise, ep.n_ticks, 550.0, 2.4e6, trace, True)
        else:
            _kernel.closed_loop(block, ep.noise, ep.n_ticks, 550.0, 2.4e6, trace)

    t_const = _best(lambda: closed(False), args.repeat)
    t_fuzzy = _best(lambda: closed(True), args.repeat)
    per_tick = (t_fuzzy - t_const) / ep.n_ticks
    # the closed loop's own inputs (measured, as the 1 kHz scheduler saw them), decided again
    seen = np.column_stack([trace[:, TR.velocity_command],
                            trace[:, TR.load_force_measured] - trace[:, TR.load_force_nominal],
                            trace[:, TR.load_force_rate_measured]])
    t_seen = _best(lambda: _decide_loop(fz, seen, out), args.repeat) / len(seen)
    rows = (("scikit-fuzzy control API, one evaluation (reference)", f"{1e3 * t_ref:.2f} ms"),
            ("FuzzyScheduler.predict, one observation, from Python", f"{1e6 * t_pred:.2f} µs"),
            ("FuzzyScheduler.infer, batch of 1e5, per input", f"{1e9 * t_batch:.0f} ns"),
            ("one decision in a compiled loop (decide)", f"{1e9 * t_loop:.0f} ns"),
            (f"one decision on the closed loop's own inputs ({BENCH_SCENARIO['name']})",
             f"{1e9 * t_seen:.0f} ns"),
            ("extra time per tick of the 1 kHz fuzzy in the closed loop, against a constant "
             "schedule", f"{1e9 * per_tick:.0f} ns"))
    stem = Path(args.table).stem
    section = "bench_fuzzy" if stem == "fuzzy" else f"bench_fuzzy_{stem.removeprefix('fuzzy_')}"
    record(args.results, section, command_line(prog, argv), Table(
        f"The fuzzy scheduler, table {Path(fs.config.source).stem} (bench_fuzzy)",
        ("operation", "time"), rows,
        (f"Closed loop 10 s: constant schedule {1e3 * t_const:.2f} ms, fuzzy at 1 kHz "
         f"{1e3 * t_fuzzy:.2f} ms; predict is {t_ref / t_pred:,.0f}× faster than scikit-fuzzy. "
         f"Best of {args.repeat} after a warm-up.",)))


if __name__ == "__main__":
    run_command(main, "bench_fuzzy")
