"""``hydro-train``: train SB3 impedance schedulers on the batched HydroImpedance core.

    hydro-train --algo ppo --config configs/agents/ppo.yaml --scenario train \\
        --timesteps 3000000 --seed 0 --n-envs 32 --out runs/ppo_s0
    hydro-train --algo ppo --residual ...          # act on top of the fuzzy scheduler
    hydro-train --resume runs/ppo_s0/checkpoints/rl_model_800000_steps.zip --out runs/ppo_s0
    hydro-train sweep --algo ppo --seeds 0,1,2 --timesteps 500000 --jobs 2 --out runs/sweep
    hydro-train sweep ... --backend ray            # the same jobs on a Ray cluster (.[ray])

Also ``python -m agents.train``. Writes ``OUT/model.zip`` and its sidecar
``OUT/model.yaml`` (command, config, seed, steps, wall time, normalization),
``OUT/best_model.zip`` (best validation cost), ``OUT/checkpoints/``,
TensorBoard logs in ``OUT/tb/``, and on Ctrl-C ``OUT/interrupted.zip``.
The periodic validation (``eval_freq`` steps) runs the paper's Figs. 11-14 and 500
seeded draws of ``train`` and logs the fuzzy baseline's score beside the agent's.
"""

from __future__ import annotations

import argparse
import json
import os
import shlex
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.params import config_dir, read_yaml
from hydro_env.policy import Policy
from hydro_env.protocol import PAPER_LOAD_FIGS, VALIDATION_SEEDS

from .scheduler import (
    ALGOS,
    LearnedScheduler,
    algorithm_class,
    validation_metrics,
    write_sidecar,
)

#: Keys of an agent config that the train command consumes itself.
OWN_KEYS = {"policy", "n_envs", "n_timesteps", "normalize", "policy_kwargs", "env_kwargs",
            "eval_freq", "action_noise"}


def load_agent_config(algo: str, path: str | Path | None = None) -> tuple[dict[str, Any], str]:
    """An agent config (default ``configs/agents/<algo>.yaml``) and its path."""
    p = Path(path) if path is not None else config_dir() / "agents" / f"{algo}.yaml"
    if not p.is_file():
        raise FileNotFoundError(f"agent config not found: {p}")
    cfg = read_yaml(p) or {}
    if not isinstance(cfg, dict):
        raise ValueError(f"{p}: an agent config must be a mapping")
    return cfg, str(p)


def schedule_of(key: str, value: Any, where: str = "config") -> Any:
    """A number as it is; ``lin_<x>`` (rl-zoo3's notation) as x decaying linearly to 0."""
    if isinstance(value, str) and value.startswith("lin_"):
        try:
            start = float(value[4:])
        except ValueError:
            raise ValueError(f"{where}: {key}: expected lin_<number>, got {value!r}") from None

        def linear(progress_remaining: float) -> float:
            return progress_remaining * start

        return linear
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"{where}: {key} must be a number or lin_<number>, got {value!r}")
    return float(value)


def _summary(metrics: list[dict[str, float]]) -> dict[str, float]:
    keys = ("cost", "velocity_rmse_mm_s", "force_violation_rms_kN")
    return {k: float(np.mean([m[k] for m in metrics])) for k in keys}


def make_training_env(n_envs: int, seed: int, scenario: str, residual: bool,
                      env_kwargs: dict[str, Any], normalize: dict[str, Any] | bool | None,
                      vecnorm_path: Path | None = None) -> Any:
    """The SB3 training VecEnv: batched core [+ residual] + VecMonitor [+ VecNormalize]."""
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    from hydro_env.sb3_vec import make_sb3_vec_env

    from .scheduler import ResidualVecEnv

    venv: Any = make_sb3_vec_env(n_envs, seed=seed, scenario=scenario, **env_kwargs)
    if residual:
        venv = ResidualVecEnv(venv)
    venv = VecMonitor(venv)
    if vecnorm_path is not None and vecnorm_path.is_file():
        venv = VecNormalize.load(str(vecnorm_path), venv)
        venv.training = True
    elif normalize:
        venv = VecNormalize(venv, **(normalize if isinstance(normalize, dict) else {}))
    return venv


def train(algo: str = "ppo", config: str | Path | None = None, scenario: str = "train",
          timesteps: int | None = None, seed: int = 0, n_envs: int | None = None,
          out: str | Path = "runs/run", residual: bool = False, resume: str | Path | None = None,
          overwrite: bool = False, progress_bar: bool = True, eval_freq: int | None = None,
          command: str | None = None, verbose: bool = True,
          validation_train_seeds: Sequence[int] = VALIDATION_SEEDS,
          validation_paper: Sequence[str] = PAPER_LOAD_FIGS) -> dict[str, Any]:
    """Train one scheduler; returns the sidecar metadata (with the final validation).

    ``validation_train_seeds`` and ``validation_paper`` shrink the validation set
    (for smoke tests); the defaults are the ``validation`` suite of :mod:`hydro_env.protocol`.
    """
    import torch
    from stable_baselines3.common.callbacks import BaseCallback, CallbackList, CheckpointCallback
    from stable_baselines3.common.noise import NormalActionNoise
    from stable_baselines3.common.vec_env import VecNormalize

    from baselines import FuzzyScheduler, load_best_fixed

    if algo not in ALGOS:
        raise ValueError(f"unknown algorithm {algo!r}; choose one of {list(ALGOS)}")
    cfg, cfg_path = load_agent_config(algo, config)
    out = Path(out)
    if out.exists() and any(out.iterdir()) and not (overwrite or resume):
        raise FileExistsError(f"{out} exists; pass --overwrite or --resume")
    out.mkdir(parents=True, exist_ok=True)
    n_envs = int(n_envs if n_envs is not None else cfg.get("n_envs", 16))
    timesteps = int(timesteps if timesteps is not None else cfg.get("n_timesteps", 1_000_000))
    eval_freq = int(eval_freq if eval_freq is not None else cfg.get("eval_freq", 200_000))
    if n_envs < 1 or timesteps < 1:
        raise ValueError("n_envs and timesteps must be >= 1")
    env_kwargs = dict(cfg.get("env_kwargs") or {})
    hyper = {k: v for k, v in cfg.items() if k not in OWN_KEYS}
    policy_kwargs = cfg.get("policy_kwargs") or {}
    if isinstance(policy_kwargs, str):
        policy_kwargs = json.loads(policy_kwargs)
    for key in ("learning_rate", "clip_range"):
        if key in hyper:
            hyper[key] = schedule_of(key, hyper[key], cfg_path)
    if "action_noise" in cfg:
        noise = cfg["action_noise"]
        hyper["action_noise"] = NormalActionNoise(np.zeros(2), float(noise["sigma"]) * np.ones(2))
    torch.set_num_threads(max(1, int(os.environ.get("HYDRO_TORCH_THREADS", "1"))))
    model_cls = algorithm_class(algo)
    resume = Path(resume) if resume else None
    vecnorm_path = None
    if resume is not None:
        vecnorm_path = _vecnormalize_of(resume)
    venv = make_training_env(n_envs, seed, scenario, residual, env_kwargs, cfg.get("normalize"),
                             vecnorm_path)
    if resume is not None:
        model = model_cls.load(str(resume), env=venv, device="cpu",
                               tensorboard_log=str(out / "tb"))
    else:
        try:
            model = model_cls(cfg.get("policy", "MlpPolicy"), venv, seed=seed, verbose=0,
                              device="cpu", tensorboard_log=str(out / "tb"),
                              policy_kwargs=policy_kwargs, **hyper)
        except TypeError as exc:
            raise ValueError(f"{cfg_path}: {exc}") from None

    def as_scheduler() -> LearnedScheduler:
        vn = venv if isinstance(venv, VecNormalize) else None
        return LearnedScheduler(model, obs_mean=None if vn is None else vn.obs_rms.mean.copy(),
                                obs_var=None if vn is None else vn.obs_rms.var.copy(),
                                clip_obs=10.0 if vn is None else vn.clip_obs,
                                epsilon=1e-8 if vn is None else vn.epsilon, residual=residual)

    def validate(policy: Policy) -> list[dict[str, float]]:
        return validation_metrics(policy, validation_train_seeds, validation_paper)

    fuzzy_val = _summary(validate(FuzzyScheduler()))
    meta: dict[str, Any] = {
        "algo": algo, "command": command or "agents.train.train(...)", "config_file": cfg_path,
        "config": cfg, "scenario": scenario, "seed": seed, "n_envs": n_envs,
        "residual": residual, "env_kwargs": env_kwargs, "resumed_from": str(resume) if resume else None,
        "validation": {"paper": list(validation_paper),
                       "train_seeds": [int(s) for s in validation_train_seeds]
                       if len(validation_train_seeds) <= 20 else
                       f"{min(validation_train_seeds)}..{max(validation_train_seeds)}"},
        "fuzzy_validation": fuzzy_val,
    }
    best = {"cost": np.inf}
    clock = {"t0": time.perf_counter()}

    class Validation(BaseCallback):
        def __init__(self) -> None:
            super().__init__()
            self.next_at = eval_freq

        def _on_step(self) -> bool:
            if self.num_timesteps >= self.next_at:
                self.next_at += eval_freq
                res = _summary(validate(as_scheduler()))
                for k, v in res.items():
                    self.logger.record(f"validation/{k}", v)
                    self.logger.record(f"validation/fuzzy_{k}", fuzzy_val[k])
                if res["cost"] < best["cost"]:
                    best.update(res)
                    model.save(str(out / "best_model.zip"))
                    wall_so_far = time.perf_counter() - clock["t0"]
                    write_sidecar(out / "best_model.zip",
                                  {**meta, "steps": self.num_timesteps, "validation_result": res,
                                   "wall_time_s": round(wall_so_far, 1),
                                   "selected_on": "the validation suite (lowest mean cost of "
                                                  "the periodic validation runs)"},
                                  venv if isinstance(venv, VecNormalize) else None)
                if verbose:
                    print(f"[{self.num_timesteps:>9d} steps] validation cost {res['cost']:.3f} "
                          f"(fuzzy {fuzzy_val['cost']:.3f})", flush=True)
            return True

    save_freq = max(eval_freq // n_envs, 1)
    callbacks = CallbackList([
        CheckpointCallback(save_freq=save_freq, save_path=str(out / "checkpoints"),
                           save_vecnormalize=isinstance(venv, VecNormalize)),
        Validation(),
    ])
    t0 = clock["t0"] = time.perf_counter()
    start_steps = model.num_timesteps
    interrupted = False
    try:
        model.learn(total_timesteps=timesteps, callback=callbacks, progress_bar=progress_bar,
                    reset_num_timesteps=resume is None, tb_log_name="run")
    except KeyboardInterrupt:
        interrupted = True
    wall = time.perf_counter() - t0
    steps = model.num_timesteps - start_steps
    vn = venv if isinstance(venv, VecNormalize) else None
    target = out / ("interrupted.zip" if interrupted else "model.zip")
    model.save(str(target))
    if vn is not None:
        vn.save(str(target.with_suffix(".vecnormalize.pkl")))
    final = _summary(validate(as_scheduler()))
    meta.update({"steps": int(model.num_timesteps), "steps_this_run": int(steps),
                 "wall_time_s": round(wall, 1), "steps_per_s": round(steps / max(wall, 1e-9), 1),
                 "validation_result": final, "interrupted": interrupted,
                 "best_fixed_validation": _summary(validate(load_best_fixed())),
                 "torch": str(torch.__version__)})
    write_sidecar(target, meta, vn)
    if verbose:
        print(f"{'interrupted, saved' if interrupted else 'saved'} {target} (+ sidecar)")
        print(f"trained {steps} steps in {wall:.1f} s: {steps / max(wall, 1e-9):,.0f} steps/s")
        print(f"validation cost: agent {final['cost']:.3f}, fuzzy {fuzzy_val['cost']:.3f}, "
              f"best_fixed {meta['best_fixed_validation']['cost']:.3f}")
    venv.close()
    if interrupted:
        raise KeyboardInterrupt
    return meta


def _vecnormalize_of(checkpoint: Path) -> Path | None:
    """The VecNormalize statistics saved next to a checkpoint, if any."""
    cands = [checkpoint.with_suffix(".vecnormalize.pkl")]
    name = checkpoint.stem  # rl_model_800000_steps
    if name.startswith("rl_model_") and name.endswith("_steps"):
        cands.append(checkpoint.with_name(f"rl_model_vecnormalize_{name[9:-6]}_steps.pkl"))
    for c in cands:
        if c.is_file():
            return c
    return None


# --------------------------------------------------------------------------- sweeps


def _sweep_job(job: dict[str, Any]) -> dict[str, Any]:
    meta = train(**job, progress_bar=False, verbose=False)
    return {"seed": job["seed"], "out": str(job["out"]), **meta["validation_result"],
            "steps_per_s": meta["steps_per_s"], "wall_time_s": meta["wall_time_s"]}


def sweep(algo: str, seeds: Sequence[int], out: str | Path, jobs: int = 2, backend: str = "local",
          **train_kwargs: Any) -> list[dict[str, Any]]:
    """Train one scheduler per seed, in a local process pool or on Ray; one result table."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    job_list = [{"algo": algo, "seed": int(s), "out": out / f"seed{s}", **train_kwargs}
                for s in seeds]
    if backend == "local" and jobs == 1:
        # in this process, one after the other: each training gets every core (numba's
        # threads), which on a small machine beats sharing the cores between trainings
        rows = [_sweep_job(j) for j in job_list]
    elif backend == "local":
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor

        from hydro_env.evaluation import single_threaded_worker

        with ProcessPoolExecutor(max_workers=jobs, mp_context=mp.get_context("spawn"),
                                 initializer=single_threaded_worker) as pool:
            rows = list(pool.map(_sweep_job, job_list))
    elif backend == "ray":
        try:
            import ray
        except ImportError as exc:
            raise ValueError("--backend ray needs Ray: pip install 'hydro-impedance[ray]'") from exc
        started = not ray.is_initialized()
        if started:
            ray.init(num_cpus=jobs, include_dashboard=False, log_to_driver=False,
                     runtime_env={"env_vars": {"NUMBA_NUM_THREADS": "1"}})
        try:
            remote = ray.remote(num_cpus=1)(_sweep_job)
            rows = ray.get([remote.remote(j) for j in job_list])
        finally:
            if started:
                ray.shutdown()
    else:
        raise ValueError(f"unknown backend {backend!r}; choose local or ray")
    rows.sort(key=lambda r: r["seed"])
    cols = ["seed", "cost", "velocity_rmse_mm_s", "force_violation_rms_kN", "steps_per_s",
            "wall_time_s", "out"]
    lines = [",".join(cols)] + [",".join(str(r[c]) for c in cols) for r in rows]
    (out / "sweep.csv").write_text("\n".join(lines) + "\n")
    return rows


# --------------------------------------------------------------------------- CLI


def _train_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="hydro-train", description="Train an impedance scheduler.")
    p.add_argument("--algo", choices=ALGOS, default="ppo")
    p.add_argument("--config", help="agent config YAML (default configs/agents/<algo>.yaml)")
    p.add_argument("--scenario", default="train", help="built-in scenario name or YAML path")
    p.add_argument("--timesteps", type=int, help="total env steps (default: the config's)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--n-envs", type=int, help="parallel actuators (default: the config's)")
    p.add_argument("--out", default=None, help="output folder (default runs/<algo>_s<seed>)")
    p.add_argument("--residual", action="store_true",
                   help="add the policy's action to the fuzzy scheduler's")
    p.add_argument("--resume", help="checkpoint .zip to continue from")
    p.add_argument("--overwrite", action="store_true", help="reuse an existing --out folder")
    p.add_argument("--eval-freq", type=int, help="env steps between validation runs")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    return p


def _sweep_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="hydro-train sweep", description="Multi-seed sweep.")
    p.add_argument("--algo", choices=ALGOS, default="ppo")
    p.add_argument("--config")
    p.add_argument("--scenario", default="train")
    p.add_argument("--timesteps", type=int)
    p.add_argument("--n-envs", type=int)
    p.add_argument("--seeds", default="0,1,2", help="comma list of seeds")
    p.add_argument("--jobs", type=int, default=2, help="parallel trainings")
    p.add_argument("--backend", choices=("local", "ray"), default="local")
    p.add_argument("--residual", action="store_true")
    p.add_argument("--eval-freq", type=int)
    p.add_argument("--out", default="runs/sweep")
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``hydro-train``."""
    argv = list(sys.argv[1:] if argv is None else argv)
    command = "hydro-train " + " ".join(shlex.quote(a) for a in argv)
    try:
        if argv and argv[0] == "sweep":
            a = _sweep_parser().parse_args(argv[1:])
            seeds = [int(s) for s in a.seeds.split(",") if s]
            rows = sweep(a.algo, seeds, a.out, jobs=a.jobs, backend=a.backend, config=a.config,
                         scenario=a.scenario, timesteps=a.timesteps, n_envs=a.n_envs,
                         residual=a.residual, eval_freq=a.eval_freq, overwrite=True,
                         command=command)
            print("| seed | validation cost | velocity_rmse_mm_s | force_violation_rms_kN | steps/s |")
            print("|---|---|---|---|---|")
            for r in rows:
                print(f"| {r['seed']} | {r['cost']:.3f} | {r['velocity_rmse_mm_s']:.3f} | "
                      f"{r['force_violation_rms_kN']:.3f} | {r['steps_per_s']:,.0f} |")
            costs = [r["cost"] for r in rows]
            print(f"mean validation cost over {len(rows)} seeds: {np.mean(costs):.3f} "
                  f"(std {np.std(costs):.3f}); table in {Path(a.out) / 'sweep.csv'}")
            return 0
        a = _train_parser().parse_args(argv)
        out = a.out or f"runs/{a.algo}_s{a.seed}"
        train(a.algo, a.config, a.scenario, a.timesteps, a.seed, a.n_envs, out, a.residual,
              a.resume, a.overwrite, not a.no_progress, a.eval_freq, command)
        return 0
    except KeyboardInterrupt:
        print("hydro-train: interrupted; the model so far is saved", file=sys.stderr)
        return 130
    except (ValueError, FileNotFoundError, FileExistsError) as exc:
        print(f"hydro-train: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
