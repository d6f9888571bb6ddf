"""Per-decision latency of an exported scheduler: ``python -m hydro_env.tools.bench_export``.

Exports each scheduler of ``--models`` (default: every shipped one) with ``hydro-export``'s
code to a temporary file, then times one decision (one observation in, one action out) with
onnxruntime on one CPU thread, as a rig's controller would call it every 10 ms, and,
for comparison, the SB3 scheduler's ``predict`` (torch on one thread). Prints the
median, the 99th percentile and the worst of ``--calls`` timed calls after a warm-up.
Needs the ``export`` extra.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.features import is_conditioned
from hydro_env.tools.speed import Table, add_results_flag, command_line, record


def _latencies(fn, obs: np.ndarray, calls: int) -> np.ndarray:  # noqa: ANN001
    for k in range(min(calls, 500)):  # warm-up
        fn(obs[k % len(obs)])
    out = np.empty(calls)
    for k in range(calls):
        o = obs[k % len(obs)]
        t0 = time.perf_counter()
        fn(o)
        out[k] = time.perf_counter() - t0
    return out * 1e6


def main(argv: list[str] | None = None) -> None:
    """Run the benchmark and print its table."""
    import onnxruntime as ort
    import torch

    from hydro_env.agents.shipped import SHIPPED_MODELS, model_file

    prog = "python -m hydro_env.tools.bench_export"
    p = OneLineParser(prog=prog, description="Latency of exported schedulers.")
    p.add_argument("--models", default=",".join(SHIPPED_MODELS),
                   help="comma list of shipped aliases, .zip models or .pt cost-to-go networks "
                        "(default: every shipped one)")
    p.add_argument("--calls", type=int, default=20_000, help="timed calls of each (default 20000)")
    add_results_flag(p)
    a = p.parse_args(argv)
    if a.calls < 1:
        p.error("--calls must be >= 1")
    names = [m.strip() for m in a.models.split(",") if m.strip()]
    if not names:
        p.error("--models: no models given")
    torch.set_num_threads(1)  # as a rig's controller would run it
    rows: list[tuple[str, ...]] = []
    for name in names:
        model = model_file(name)
        if not model.is_file():
            p.error(f"--models: no model file {model}")
        onnx_us, sb3_us = _model_latencies(model, a.calls)
        rows += [(f"{model.stem}: {what}", f"{np.median(us):.1f}", f"{np.percentile(us, 99):.1f}",
                  f"{us.max():.0f}")
                 for what, us in (("onnxruntime, exported graph", onnx_us),
                                  ("SB3 scheduler predict (torch)", sb3_us))]
    record(a.results, "bench_export", command_line(prog, argv), Table(
        "One decision of an exported scheduler (bench_export)",
        ("model: one decision (1 observation -> 1 action), 1 thread", "median µs", "p99 µs",
         "max µs"),
        tuple(rows), (f"The agent period is 10 ms = 10000 µs; {a.calls} timed calls each, after "
                      f"a warm-up; onnxruntime {ort.__version__}, torch {torch.__version__}.",)))


def _model_latencies(model: Path, calls: int) -> tuple[np.ndarray, np.ndarray]:
    """Per-call latencies (µs) of the exported graph and of SB3's predict on one model."""
    from hydro_env.agents.export import export_onnx, obs_dim, onnx_session
    from hydro_env.agents.scheduler import load_learned

    sched = load_learned(model)
    n_obs = obs_dim(sched)
    # the observation the model takes (a conditioned one ends in the preference, in [0, 1])
    obs = np.random.default_rng(0).uniform(-1, 1, size=(1000, 1, n_obs)).astype(np.float32)
    if is_conditioned(sched.env_kwargs or {}):
        obs[..., -1] = np.abs(obs[..., -1])
    with tempfile.TemporaryDirectory() as tmp:
        path = export_onnx(model, Path(tmp) / "scheduler.onnx")
        session = onnx_session(path, threads=1)
        onnx_us = _latencies(lambda o: session.run(["action"], {"obs": o}), obs, calls)
    return onnx_us, _latencies(lambda o: sched.predict(o[0]), obs, calls)

if __name__ == "__main__":
    run_command(main, "bench_export")
