"""CAPQL (MORL-Baselines) on ``mo-hydro-impedance-v2`` for the reference runs, and a CAPQL
network at one preference as a policy of the evaluation loop.

CAPQL learns one network for every weight vector of the vector reward
``[r_velocity, r_force]``. At a preference lambda its weights are ``(1 - lambda, lambda)``
(:func:`hydro_env.metrics.weights_of`, halved), scaled to unit length as CAPQL's own weight
sampler draws them. :func:`train_capql` trains it in steps of ``eval_freq``, validating at
the protocol's default weighting (lambda = 0.5) after each, and writes the same
``curve.csv`` and ``evaluation.csv`` as ``hydro-train`` (hydro_env.agents.train.CURVE_COLUMNS,
EVALUATION_COLUMNS), plus ``evaluation_preferences.csv``: the final network on each suite at
every preference of the set (the columns of evaluation.csv after ``preference``).
"""

from __future__ import annotations

import inspect
import os
import shutil
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.benchmark.protocol import VALIDATION_SEEDS
from hydro_env.yaml_files import read_yaml


class CapqlAtPreference:
    """A CAPQL agent held at one preference: SB3's ``predict`` shape on a batch."""

    def __init__(self, agent: Any, preference: float) -> None:
        from hydro_env.metrics import weights_of

        w = np.asarray(weights_of(preference), dtype=np.float32)
        self.agent, self.weights = agent, w / np.linalg.norm(w)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        import torch as th

        obs = np.asarray(observation, dtype=np.float32)
        batch = obs.reshape(-1, obs.shape[-1])
        w = np.broadcast_to(self.weights, (batch.shape[0], 2))
        with th.no_grad():
            action = self.agent.eval(batch, np.ascontiguousarray(w))
        action = np.clip(np.asarray(action, dtype=np.float32), -1.0, 1.0)
        return action.reshape(obs.shape[:-1] + (2,)), state


def capql_arguments(config: Path) -> dict[str, Any]:
    """The CAPQL keyword arguments of a recipe; a key CAPQL does not take is a ValueError."""
    from morl_baselines.multi_policy.capql.capql import CAPQL

    cfg = read_yaml(config) or {}
    if not isinstance(cfg, dict):
        raise ValueError(f"{config}: a recipe must be a mapping")
    allowed = set(inspect.signature(CAPQL.__init__).parameters) - {
        "self", "env", "log", "seed", "device", "project_name", "experiment_name", "wandb_entity"}
    bad = sorted(str(k) for k in cfg if k not in allowed)
    if bad:
        raise ValueError(f"{config}: CAPQL takes no {bad}; its keys are {sorted(allowed)}")
    return cfg


def _write_runs(out: Path, agent: Any, suites: Sequence[str]) -> None:
    """The final network's episodes: at lambda = 0.5 into evaluation.csv, at every
    preference of the set into evaluation_preferences.csv."""
    from hydro_env.benchmark.protocol import PREFERENCES

    from .train import EVALUATION_COLUMNS, _csv_row, evaluation_rows

    for name in suites:
        for preference in sorted({0.5, *PREFERENCES}):
            for row in evaluation_rows(CapqlAtPreference(agent, preference), name,
                                       preference=preference):
                if preference == 0.5:
                    _csv_row(out / "evaluation.csv", EVALUATION_COLUMNS, row)
                if preference in PREFERENCES:
                    _csv_row(out / "evaluation_preferences.csv",
                             ("preference", *EVALUATION_COLUMNS), {"preference": preference, **row})


def train_capql(config: Path, timesteps: int, eval_freq: int, seed: int, out: Path,
                suites: Sequence[str], validation_train_seeds: Sequence[int] = VALIDATION_SEEDS
                ) -> None:
    """Train CAPQL for ``timesteps`` steps of the ``train`` scenario into ``out``
    (replaced at the end, as a whole), validating every ``eval_freq`` steps on the
    ``validation`` suite (``validation_train_seeds``: fewer draws, for smoke tests)."""
    import mo_gymnasium as mo
    import torch as th
    from morl_baselines.multi_policy.capql.capql import CAPQL

    import hydro_env  # noqa: F401  (registers the envs)
    from hydro_env.mo_env import reference_point

    from .scheduler import validation_metrics
    from .train import _summary, append_curve

    kwargs = capql_arguments(config)
    th.set_num_threads(1)
    work = out.parent / f".{out.name}.tmp-{os.getpid()}"
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    env = mo.make("mo-hydro-impedance-v2", scenario="train")
    env.reset(seed=seed)
    env.action_space.seed(seed)
    agent = CAPQL(env, log=False, seed=seed, device="cpu", **kwargs)
    ref = np.array(reference_point(float(kwargs.get("gamma", 0.99))))
    t0, validation_s, steps = time.perf_counter(), 0.0, 0
    while steps < timesteps:
        chunk = min(eval_freq, timesteps - steps)
        agent.train(chunk, eval_env=env, ref_point=ref, reset_num_timesteps=steps == 0)
        steps += chunk
        entered = time.perf_counter()
        res = _summary(validation_metrics(CapqlAtPreference(agent, 0.5), validation_train_seeds))
        record = {"steps": steps, "wall_time_s": round(entered - t0, 1),
                  "training_time_s": round(entered - t0 - validation_s, 1)}
        validation_s += time.perf_counter() - entered
        append_curve(work / "curve.csv", record, res, final=steps >= timesteps)
    env.close()
    _write_runs(work, agent, suites)
    if out.exists():
        shutil.rmtree(out)
    work.rename(out)
