"""Training throughput: ``python -m hydro_env.tools.bench_train``.

Trains PPO with the settings of ``configs/agents/ppo.yaml`` for ``--timesteps``
steps on HydroImpedance-v2 (the batched SB3 VecEnv) and on ``Pendulum-v1``
(SB3's ``make_vec_env``, the same number of envs, the same settings), on the same
machine, and prints steps/s and the share of wall time spent inside the
environment's ``step`` (measured by a timing wrapper).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env
from stable_baselines3.common.vec_env import VecEnvWrapper, VecNormalize

from hydro_env.agents.train import OWN_KEYS, load_agent_config
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.sb3_vec import make_sb3_vec_env
from hydro_env.tools.speed import Table, add_results_flag, command_line, record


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


def measure(venv: Any, timesteps: int, cfg: dict[str, Any]) -> tuple[float, float]:
    """(steps/s, fraction of wall time in the env) of PPO on ``venv``."""
    timed = TimedVecEnv(venv)
    env = VecNormalize(timed, **(cfg.get("normalize") or {}))
    hyper = {k: v for k, v in cfg.items() if k not in OWN_KEYS}
    model = PPO(cfg.get("policy", "MlpPolicy"), env, seed=0, verbose=0, device="cpu",
                policy_kwargs=cfg.get("policy_kwargs") or {}, **hyper)
    t0 = time.perf_counter()
    model.learn(total_timesteps=timesteps)
    wall = time.perf_counter() - t0
    return model.num_timesteps / wall, timed.seconds / wall


def main(argv: list[str] | None = None) -> None:
    """Run both trainings and print the table."""
    import torch

    prog = "python -m hydro_env.tools.bench_train"
    parser = OneLineParser(prog=prog, description="PPO training throughput, Hydro vs Pendulum.")
    parser.add_argument("--timesteps", type=int, default=200_000,
                        help="PPO steps on each env (default 200000)")
    add_results_flag(parser)
    args = parser.parse_args(argv)
    if args.timesteps < 1:
        parser.error("--timesteps must be >= 1")
    torch.set_num_threads(1)
    cfg, path = load_agent_config("ppo")
    n = int(cfg.get("n_envs", 16))
    hydro = measure(make_sb3_vec_env(n, seed=0), args.timesteps, cfg)
    pend = measure(make_vec_env("Pendulum-v1", n_envs=n, seed=0), args.timesteps, cfg)
    record(args.results, "bench_train", command_line(prog, argv), Table(
        "PPO training throughput (bench_train)",
        ("environment", "steps/s", "share of wall time in env.step"),
        (("HydroImpedance-v2 (batched SB3 VecEnv)", f"{hydro[0]:,.0f}", f"{100 * hydro[1]:.1f} %"),
         ("Pendulum-v1 (make_vec_env)", f"{pend[0]:,.0f}", f"{100 * pend[1]:.1f} %")),
        (f"PPO with {Path(path).name} ({n} envs), {args.timesteps} steps, torch threads 1.",)))


if __name__ == "__main__":
    main()
