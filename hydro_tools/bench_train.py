"""Training throughput: ``python -m hydro_env.tools.bench_train [--algos ...] [--sbx]``.

Trains each algorithm with the settings of its recipe (``configs/agents/<algo>.yaml``) on
HydroImpedance-v2 (the batched SB3 VecEnv, ``make_sb3_vec_env``) and on ``Pendulum-v1``
(SB3's ``make_vec_env``, the same number of envs and settings), in one process, one after
the other, and prints steps/s and the share of wall time spent inside the environment's
``step`` (measured by a timing wrapper). The off-policy algorithms start learning after
at most 1000 steps here, so that their short runs measure learning, not warm-up.

``--sbx``: also train the JAX twin of each algorithm that SB3-JAX (``sbx-rl``) has (PPO,
SAC, TD3, TQC) on HydroImpedance-v2, in the same run, with the same settings.
``ppo_lagrangian`` is PPO with a reward wrapper and ``capql`` runs MORL-Baselines' own
single-env loop, so neither has a row (docs/speed.md says so).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.vec_env import VecEnvWrapper, VecNormalize

from hydro_env.agents.model_files import ON_POLICY, algorithm_class
from hydro_env.agents.sbx_runs import SBX_TWINS, one_xla_thread, sbx_class
from hydro_env.agents.train import load_agent_config, model_arguments
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.sb3_vec import make_sb3_vec_env
from hydro_env.tools.speed import Table, add_results_flag, command_line, record

#: The algorithms measured by default
ALGOS = ("ppo", "recurrent_ppo", "sac", "td3", "tqc")
#: Default steps per measurement: on-policy (16 updates of ppo.yaml's 4096-step rollouts),
#: RecurrentPPO (2 updates: an update whose minibatch holds an episode start runs
#: sb3-contrib's LSTM step by step, about 100 s here, and Pendulum's 200-step episodes put
#: one in every update) and off-policy
STEPS = {"on": 65_536, "recurrent_ppo": 8192, "off": 10_000}


class TimedVecEnv(VecEnvWrapper):
    """Accumulates the wall time spent in the wrapped VecEnv's step and reset."""

    def __init__(self, venv: Any) -> None:
        super().__init__(venv)
        self.seconds = 0.0

    def reset(self) -> np.ndarray:
        t0 = time.perf_counter()
        obs = np.asarray(self.venv.reset())  # the env's flat Box observation
        self.seconds += time.perf_counter() - t0
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        t0 = time.perf_counter()
        self.venv.step_async(actions)
        self.seconds += time.perf_counter() - t0

    def step_wait(self) -> Any:
        t0 = time.perf_counter()
        out = self.venv.step_wait()
        self.seconds += time.perf_counter() - t0
        return out


def measure(venv: Any, timesteps: int, cfg: dict[str, Any], path: str,
            cls: Callable[..., Any]) -> tuple[float, float]:
    """(steps/s, fraction of wall time in the env) of ``cls`` trained on ``venv`` with
    the recipe ``cfg``."""
    timed = TimedVecEnv(venv)
    norm = cfg.get("normalize")
    env = VecNormalize(timed, **(norm if isinstance(norm, dict) else {})) if norm else timed
    hyper, policy_kwargs = model_arguments(cfg, path)
    if "action_noise" in cfg:  # of the env's action size (Pendulum's is 1)
        from stable_baselines3.common.noise import NormalActionNoise

        dim = int(np.prod(env.action_space.shape or (1,)))
        hyper["action_noise"] = NormalActionNoise(
            np.zeros(dim), float(cfg["action_noise"]["sigma"]) * np.ones(dim))
    if "learning_starts" in hyper:
        hyper["learning_starts"] = min(int(hyper["learning_starts"]), 1000)
    model = cls(cfg.get("policy", "MlpPolicy"), env, seed=0, verbose=0, device="cpu",
                policy_kwargs=policy_kwargs, **hyper)
    t0 = time.perf_counter()
    model.learn(total_timesteps=timesteps)
    wall = time.perf_counter() - t0
    return model.num_timesteps / wall, timed.seconds / wall


def _row(name: str, result: tuple[float, float] | str) -> tuple[str, str, str]:
    if isinstance(result, str):
        return name, result, ""
    return name, f"{result[0]:,.0f}", f"{100 * result[1]:.1f} %"


def main(argv: list[str] | None = None) -> None:
    """Run the trainings and print the table."""
    import torch

    prog = "python -m hydro_env.tools.bench_train"
    parser = OneLineParser(prog=prog, description="Training throughput of each algorithm, "
                                                  "HydroImpedance-v2 vs Pendulum-v1.")
    parser.add_argument("--algos", default=",".join(ALGOS),
                        help=f"comma list of {', '.join(ALGOS)} (default: all)")
    parser.add_argument("--timesteps", type=int, default=None,
                        help=f"steps per training (default {STEPS['on']} on-policy, "
                             f"{STEPS['recurrent_ppo']} RecurrentPPO, {STEPS['off']} off-policy)")
    parser.add_argument("--sbx", action="store_true",
                        help="also train SB3-JAX's twin (pip install sbx-rl) on HydroImpedance-v2")
    add_results_flag(parser)
    args = parser.parse_args(argv)
    algos = [a for a in args.algos.split(",") if a]
    bad = [a for a in algos if a not in ALGOS]
    if bad or not algos:
        parser.error(f"--algos: choose from {', '.join(ALGOS)}, got {args.algos!r}")
    if args.timesteps is not None and args.timesteps < 1:
        parser.error("--timesteps must be >= 1")
    torch.set_num_threads(1)
    one_xla_thread()
    rows, notes = [], []
    for algo in algos:
        cfg, path = load_agent_config(algo)
        n, cls = int(cfg.get("n_envs", 16)), algorithm_class(algo)
        steps = args.timesteps or STEPS.get(algo, STEPS["on" if algo in ON_POLICY else "off"])
        hydro = measure(make_sb3_vec_env(n, seed=0), steps, cfg, path, cls)
        rows.append(_row(f"{algo}: HydroImpedance-v2 (batched SB3 VecEnv)", hydro))
        if args.sbx and algo in SBX_TWINS:  # right after its torch twin: the same load
            try:
                jax = measure(make_sb3_vec_env(n, seed=0), steps, cfg, path, sbx_class(algo))
                rows.append(_row(f"{algo}: HydroImpedance-v2, sbx-rl (JAX)", jax))
                notes.append(f"{algo}: sbx-rl / SB3 on HydroImpedance-v2 = "
                             f"{jax[0] / hydro[0]:.2f}x")
            except Exception as exc:  # noqa: BLE001  (a row saying why, not a crash)
                rows.append(_row(f"{algo}: HydroImpedance-v2, sbx-rl (JAX)",
                                 f"failed: {type(exc).__name__}: {str(exc)[:80]}"))
        pend = measure(make_vec_env("Pendulum-v1", n_envs=n, seed=0), steps, cfg, path, cls)
        rows.append(_row(f"{algo}: Pendulum-v1 (make_vec_env)", pend))
        notes.append(f"{algo}: {Path(path).name}, {n} envs, {steps} steps")
    record(args.results, "bench_train", command_line(prog, argv), Table(
        "Training throughput (bench_train)",
        ("algorithm: environment", "steps/s", "share of wall time in env.step"), tuple(rows),
        (*notes, "torch and XLA on 1 thread; off-policy learning starts after at most 1000 "
                  "steps.")))


if __name__ == "__main__":
    run_command(main, "bench_train")
