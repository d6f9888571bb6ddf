"""The reference runs' off-policy learners on SB3-JAX (``sbx-rl``, the ``[sbx]`` extra).

    python -m hydro_env.tools.reference_runs run --sbx --out runs/reference_sbx
    python -m hydro_env.tools.reference_runs report runs/reference_sbx

SB3-JAX has a JAX twin of SAC, TD3 and TQC with SB3's interface; on this benchmark's
batched VecEnv it trained 4.9-12.7 times faster than the torch classes in the same run
(docs/speed.md, ``bench_train --sbx``). :func:`train_sbx` trains one of them with the
algorithm's recipe (``configs/agents/<algo>.yaml``) on the ``train`` scenario exactly as a
reference run (the same VecEnv, ``VecNormalize``, budget and validation), and writes the
same two results files: ``curve.csv`` (a row per validation,
:data:`hydro_env.agents.train.CURVE_COLUMNS`) and ``evaluation.csv`` (the final model on
each suite). Its model file is SB3-JAX's own (``model.zip``, with the normalization in
``model.vecnormalize.json``); ``hydro-bench``, ``load_scheduler`` and ``hydro-export``
read only the torch models, so an SB3-JAX run is a results folder, not a shipped
scheduler.
"""

from __future__ import annotations

import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.benchmark.protocol import PAPER_LOAD_FIGS, VALIDATION_SEEDS
from hydro_env.config import EnvConfig

#: The algorithms SB3-JAX has a twin of (bench_train --sbx measures them all)
SBX_TWINS = ("ppo", "sac", "td3", "tqc")
#: The ones the reference runs train with it (its PPO was slower than torch's)
SBX_ALGOS = ("sac", "td3", "tqc")


def one_xla_thread() -> None:
    """XLA on one CPU thread, as torch here (takes effect when set before jax is imported)."""
    flags = os.environ.get("XLA_FLAGS", "")
    if "xla_cpu_multi_thread_eigen" not in flags:
        os.environ["XLA_FLAGS"] = (flags + " --xla_cpu_multi_thread_eigen=false "
                                   "intra_op_parallelism_threads=1").strip()


def sbx_class(algo: str) -> Any:
    """SB3-JAX's class of ``algo`` (one of :data:`SBX_TWINS`), XLA on one thread
    (:func:`one_xla_thread`); an ImportError naming the extra without sbx-rl."""
    one_xla_thread()
    try:
        import sbx
    except ImportError as exc:
        raise ImportError("SB3-JAX runs need sbx-rl: pip install 'hydro-impedance[sbx]'") from exc
    if algo not in SBX_TWINS:
        raise ValueError(f"SB3-JAX: algo must be one of {list(SBX_TWINS)}, got {algo!r}")
    return {"ppo": sbx.PPO, "sac": sbx.SAC, "td3": sbx.TD3, "tqc": sbx.TQC}[algo]


class JaxScheduler:
    """An SB3-JAX model as a policy with the baselines' ``predict`` shape: the observation
    normalized with the training ``VecNormalize``'s statistics, the deterministic action."""

    def __init__(self, model: Any, vecnorm: Any | None) -> None:
        self.model, self.vecnorm = model, vecnorm

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The action of one observation (n_obs,) or a batch (n, n_obs)."""
        obs = np.asarray(observation, dtype=np.float32)
        if self.vecnorm is not None:
            obs = self.vecnorm.normalize_obs(obs).astype(np.float32)
        action, _ = self.model.predict(obs, deterministic=True)
        return np.asarray(action, dtype=np.float32), state


def train_sbx(algo: str, config: Path, timesteps: int, eval_freq: int, seed: int, out: Path,
              suites: Sequence[str], validation_train_seeds: Sequence[int] = VALIDATION_SEEDS
              ) -> None:
    """Train SB3-JAX's ``algo`` for ``timesteps`` steps into ``out`` (its curve.csv, its
    evaluation.csv on ``suites``, its model), validating every ``eval_freq`` steps on the
    ``validation`` suite (``validation_train_seeds``: fewer draws, for smoke tests). ``out``
    is replaced at the end, as a whole (as a CAPQL run's)."""
    import shutil

    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecNormalize

    from .model_files import interface_kwargs, save_vecnormalize
    from .scheduler import validation_metrics
    from .train import (
        EVALUATION_COLUMNS,
        _csv_row,
        _summary,
        append_curve,
        check_config,
        evaluation_rows,
        load_agent_config,
        make_training_env,
        model_arguments,
    )

    cls = sbx_class(algo)
    cfg, where = load_agent_config(algo, config)
    check_config(algo, cfg, where)
    hyper, policy_kwargs = model_arguments(cfg, where)
    env_kwargs = {"observation": EnvConfig.observation, **dict(cfg.get("env_kwargs") or {})}
    venv = make_training_env(int(cfg.get("n_envs", 1)), seed, "train", False, env_kwargs,
                             cfg.get("normalize"))
    vecnorm = venv if isinstance(venv, VecNormalize) else None
    work = out.parent / f".{out.name}.tmp-{os.getpid()}"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    model = cls(cfg.get("policy", "MlpPolicy"), venv, seed=seed, verbose=0,
                policy_kwargs=policy_kwargs, **hyper)
    seeds, t0 = tuple(validation_train_seeds), time.perf_counter()
    clock = {"next": eval_freq, "validating": 0.0}

    def validate(final: bool) -> None:
        entered = time.perf_counter()
        summary = _summary(validation_metrics(JaxScheduler(model, vecnorm), seeds,
                                              PAPER_LOAD_FIGS))
        append_curve(work / "curve.csv", {
            "steps": int(model.num_timesteps), "wall_time_s": round(entered - t0, 1),
            "training_time_s": round(entered - t0 - clock["validating"], 1)}, summary, final)
        clock["validating"] += time.perf_counter() - entered

    class Validate(BaseCallback):
        """A validation each time ``eval_freq`` more steps are done."""

        def _on_step(self) -> bool:
            if self.num_timesteps >= clock["next"]:
                validate(final=False)
                clock["next"] += eval_freq
            return True

    model.learn(total_timesteps=timesteps, callback=Validate(), progress_bar=False)
    validate(final=True)
    model.save(str(work / "model.zip"))
    if vecnorm is not None:
        save_vecnormalize(vecnorm, work / "model.vecnormalize.json")
    for name in suites:
        for row in evaluation_rows(JaxScheduler(model, vecnorm), name,
                                   **interface_kwargs(env_kwargs)):
            _csv_row(work / "evaluation.csv", EVALUATION_COLUMNS, row)
    venv.close()
    if out.exists():
        shutil.rmtree(out)
    work.rename(out)
