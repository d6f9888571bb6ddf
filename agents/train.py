"""``hydro-train``: train SB3 impedance schedulers on the batched HydroImpedance core.

    hydro-train --algo ppo --config configs/agents/ppo.yaml --scenario train \\
        --timesteps 3000000 --seed 0 --n-envs 32 --out runs/ppo_s0
    hydro-train --algo ppo --residual ...          # act on top of the fuzzy scheduler
    hydro-train --algo ppo_lagrangian --residual best_fixed ...  # on top of best_fixed
    hydro-train --config configs/agents/ppo_preference.yaml \
        --residual best_fixed_per_preference        # conditioned, on top of best_fixed(lambda)
    hydro-train --resume runs/ppo_s0/checkpoints/rl_model_800000_steps.zip --out runs/ppo_s0
    hydro-train sweep --algo ppo --seeds 0,1,2 --timesteps 500000 --jobs 2 --out runs/sweep
    hydro-train sweep ... --backend ray            # the same jobs on a Ray cluster (.[ray])

Writes ``OUT/model.zip`` and its sidecar
``OUT/model.yaml`` (command, config, seed, steps, wall time, normalization),
``OUT/best_model.zip`` (best validation cost), ``OUT/checkpoints/``,
TensorBoard logs in ``OUT/tb/``, and on Ctrl-C ``OUT/interrupted.zip``.
The periodic validation (``eval_freq`` steps) runs the paper's Figs. 11-14 and 500
seeded draws of ``train`` and logs the fuzzy baseline's score beside the agent's.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import shlex
import shutil
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NoReturn

import numpy as np

from hydro_env._startup import deferred_sigint
from hydro_env.benchmark.executor import Executor, TaskFailed, add_backend_arguments, executor_for
from hydro_env.benchmark.outdir import OneLineParser, OutputError
from hydro_env.benchmark.protocol import PAPER_LOAD_FIGS, PREFERENCES, VALIDATION_SEEDS
from hydro_env.config import EnvConfig
from hydro_env.metrics import METRIC_NAMES
from hydro_env.params import is_finite_number
from hydro_env.policy import Policy
from hydro_env.yaml_files import config_dir, read_yaml

from .lagrangian import LAGRANGIAN_KEYS, settings_of
from .model_files import (
    ALGOS,
    ON_POLICY,
    POLICY_ALIASES,
    algorithm_class,
    check_policy_kwargs,
    interface_kwargs,
    save_model,
    write_sidecar,
    zip_algorithm,
)
from .scheduler import LearnedScheduler, dominated_figures, validation_metrics
from .wrappers import RESIDUAL_BASES, REWARD_SCALES, obs_statistics, residual_base, residual_name

# after .scheduler, which imports SB3 (and torch) with Ctrl-C deferred: kept under the
# same guard so that no import order makes this the first one (hydro_env._startup)
with deferred_sigint():
    from stable_baselines3.common.callbacks import BaseCallback

#: How best_model.zip is chosen, as its sidecar records it (:func:`selection_key`).
SELECTED_ON = ("the validation suite: the lowest mean validation cost, then the fewest of its "
               "Figs. 11-14 (noise seed 0) on which a constant of the 11 x 25 grid dominates "
               "the checkpoint on both objectives")


def selection_key(result: dict[str, Any]) -> tuple[float, float]:
    """The key hydro-train minimizes to choose ``best_model.zip`` (:data:`SELECTED_ON`).

    ``result`` is a checkpoint's validation summary (``total_cost`` and
    ``figures_dominated``, None where the figures could not be checked). The lower cost
    ranks first: since v2 the cost is the weighted sum of the two objectives, so a cheaper
    checkpoint is never worse on both over the validation suite. The figures a constant
    dominates only break ties; every checkpoint's sidecar records them.

    v1's rule put the figures first among the checkpoints at most 0.85 x best_fixed's
    cost, because v1's cost preferred schedules that a constant beat on both RMS errors.
    On v2 it would pass over much cheaper checkpoints: in the first v2 run of
    ``configs/agents/ppo.yaml`` (seed 0) it kept 500k steps (validation cost 24.23, no
    figure dominated) over 3M steps (14.06, Fig. 11 dominated), best_fixed 31.03.
    """
    figs = result.get("figures_dominated")
    return (float(result["total_cost"]), 0.0 if figs is None else float(len(figs)))


#: The most environments one training steps side by side.
MAX_ENVS = 4096
#: Steps a PPO rollout buffer may hold (n_steps x n_envs): 2**22 steps of this environment's
#: observations and values are about a third of a GB.
MAX_ROLLOUT = 2**22

#: Keys of an agent config that the train command consumes itself.
OWN_KEYS = {"policy", "n_envs", "n_timesteps", "normalize", "policy_kwargs", "env_kwargs",
            "eval_freq", "action_noise", "reward_scale", *LAGRANGIAN_KEYS}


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


#: The means a validation summary holds (:func:`_summary`), beside the fractions of its
#: episodes within each constraint budget (``within_budget_25``, ``within_budget_250``)
SUMMARY_KEYS = ("total_cost", "velocity_rmse_mm_s", "force_violation_rms_kN", "velocity_term",
                "force_term", "constraint_rate")


def _summary(metrics: list[dict[str, float]]) -> dict[str, float]:
    from hydro_env.metrics import CONSTRAINT_BUDGETS, budget_column, within_budget

    out = {k: float(np.mean([m[k] for m in metrics])) for k in SUMMARY_KEYS}
    for b in CONSTRAINT_BUDGETS:
        out[budget_column(b)] = float(np.mean([within_budget(m, b) for m in metrics]))
    return out


def make_training_env(n_envs: int, seed: int, scenario: str, residual: bool | str,
                      env_kwargs: dict[str, Any], normalize: dict[str, Any] | bool | None,
                      vecnorm_path: Any = None, reward_scale: str = "none",
                      penalty: tuple[float, float | None] | None = None) -> Any:
    """The SB3 training VecEnv: batched core [+ residual] [+ reward scale] [+ Lagrangian
    penalty] [+ VecNormalize].
    The core records Monitor's episode statistics itself (``infos[i]["episode"]``, the
    environment's own return), so no ``VecMonitor``.

    ``vecnorm_path``: a normalization file of :func:`hydro_env.agents.model_files.save_vecnormalize`
    (JSON) to continue from. ``reward_scale``: one of
    :data:`~hydro_env.agents.wrappers.REWARD_SCALES` (a config's ``reward_scale``).
    ``penalty``: for ``ppo_lagrangian``, the multiplier the
    :class:`~hydro_env.agents.lagrangian.LagrangianPenalty` starts at and its cost clip
    (None: no penalty).
    """
    from stable_baselines3.common.vec_env import VecNormalize

    from hydro_env.sb3_vec import make_sb3_vec_env

    from .model_files import load_vecnormalize
    from .wrappers import PreferenceRewardScale, ResidualVecEnv

    venv: Any = make_sb3_vec_env(n_envs, seed=seed, scenario=scenario, **env_kwargs)
    base = residual_base(residual, action_range=str(env_kwargs.get("action_range", "wide")))
    if base is not None:
        venv = ResidualVecEnv(venv, base)
    if reward_scale == "best_fixed_per_preference":
        from hydro_env.baselines.preferences import best_fixed_rows

        venv = PreferenceRewardScale(venv, best_fixed_rows())
    if penalty is not None:
        from .lagrangian import LagrangianPenalty

        venv = LagrangianPenalty(venv, *penalty)
    if vecnorm_path is not None:
        venv = load_vecnormalize(vecnorm_path, venv)
        venv.training = True
    elif normalize:
        venv = VecNormalize(venv, **(normalize if isinstance(normalize, dict) else {}))
    return venv


def _signature_keys(fn: Any, drop: tuple[str, ...] = ("self",)) -> set[str]:
    import inspect

    return {n for n in inspect.signature(fn).parameters if n not in drop}


#: Hyperparameters a config may set, with their kind and range (SB3's defaults are of
#: these kinds): ``int``, ``float`` (finite), ``bool``, ``rate`` (a number or lin_<x>, > 0),
#: ``opt_float`` (a float or null), ``ent_coef`` (a number, or SAC's "auto"/"auto_<x>"),
#: ``entropy`` (a number or "auto"), ``train_freq`` (an int or [n, step|episode]).
#: Each range is (low, high, low_open); None is unbounded.
HYPER_RULES: dict[str, tuple[str, float | None, float | None, bool]] = {
    "learning_rate": ("rate", 0.0, None, True), "n_steps": ("int", 1, 2**20, False),
    "batch_size": ("int", 1, 2**22, False), "n_epochs": ("int", 1, 10**4, False),
    "gamma": ("float", 0.0, 1.0, True), "gae_lambda": ("float", 0.0, 1.0, False),
    "clip_range": ("rate", 0.0, None, True), "clip_range_vf": ("opt_float", 0.0, None, True),
    "normalize_advantage": ("bool", None, None, False), "ent_coef": ("ent_coef", 0.0, None, False),
    "vf_coef": ("float", 0.0, None, False), "max_grad_norm": ("float", 0.0, None, True),
    "use_sde": ("bool", None, None, False), "sde_sample_freq": ("int", -1, None, False),
    "target_kl": ("opt_float", 0.0, None, True), "stats_window_size": ("int", 1, None, False),
    "buffer_size": ("int", 1, 10**7, False), "learning_starts": ("int", 0, 10**10, False),
    "tau": ("float", 0.0, 1.0, True), "train_freq": ("train_freq", 1, None, False),
    "gradient_steps": ("int", -1, None, False), "optimize_memory_usage": ("bool", None, None, False),
    "target_update_interval": ("int", 1, None, False), "target_entropy": ("entropy", None, None, False),
    "use_sde_at_warmup": ("bool", None, None, False), "policy_delay": ("int", 1, None, False),
    "target_policy_noise": ("float", 0.0, None, False), "target_noise_clip": ("float", 0.0, None, False),
}
#: HydroImpedanceEnv arguments that a YAML config cannot hold or that hydro-train sets.
_ENV_KWARGS_NOT_FROM_YAML = {"scenario": "give the scenario with --scenario",
                             "render_mode": "training does not render",
                             "impedance_params": "an object, not data",
                             "in_loop_table": "an object, not data",
                             "config": "an object, not data: give its fields"}


def _is_number(v: Any) -> bool:
    return is_finite_number(v)


def _check_value(where: str, key: str, value: Any, kind: str, lo: float | None,
                 hi: float | None, lo_open: bool) -> None:
    """One hyperparameter against its kind and range (:data:`HYPER_RULES`)."""
    def in_range(v: float) -> bool:
        return ((lo is None or (v > lo if lo_open else v >= lo)) and (hi is None or v <= hi))

    span = f"{'(' if lo_open else '['}{lo if lo is not None else '-inf'}, " \
           f"{hi if hi is not None else 'inf'}]"
    if kind == "bool":
        if not isinstance(value, bool):
            raise ValueError(f"{where}: {key} must be true or false, got {value!r}")
    elif kind == "int":
        if isinstance(value, bool) or not isinstance(value, int) or not in_range(value):
            raise ValueError(f"{where}: {key} must be a whole number in {span}, got {value!r}")
        if key == "sde_sample_freq" and value == 0 or key == "gradient_steps" and value == 0:
            raise ValueError(f"{where}: {key} must be -1 or >= 1, got 0")
    elif kind == "rate":
        if isinstance(value, str):
            schedule_of(key, value, where)
        elif not _is_number(value) or not in_range(value):
            raise ValueError(f"{where}: {key} must be a number in {span} or lin_<number>, "
                             f"got {value!r}")
    elif kind == "opt_float":
        if value is not None and (not _is_number(value) or not in_range(value)):
            raise ValueError(f"{where}: {key} must be null or a number in {span}, got {value!r}")
    elif kind == "ent_coef":
        ok = _is_number(value) and in_range(value) or (
            isinstance(value, str) and (value == "auto" or value.startswith("auto_")
                                        and _is_float_text(value[5:])))
        if not ok:
            raise ValueError(f"{where}: {key} must be a number >= 0 or auto / auto_<number>, "
                             f"got {value!r}")
    elif kind == "entropy":
        if not (_is_number(value) or value == "auto"):
            raise ValueError(f"{where}: {key} must be a number or auto, got {value!r}")
    elif kind == "train_freq":
        pair = (isinstance(value, list) and len(value) == 2 and not isinstance(value[0], bool)
                and isinstance(value[0], int) and value[0] >= 1 and value[1] in ("step", "episode"))
        if not (pair or not isinstance(value, bool) and isinstance(value, int) and value >= 1):
            raise ValueError(f"{where}: {key} must be a whole number >= 1 or [n, step|episode], "
                             f"got {value!r}")
    else:  # float
        if not _is_number(value) or not in_range(value):
            raise ValueError(f"{where}: {key} must be a number in {span}, got {value!r}")


def _is_float_text(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False


def _checked_env_kwargs(env_kwargs: Any, where: str) -> dict[str, Any]:
    """A config's ``env_kwargs``: known arguments only, none of those a YAML may not set,
    and the environment they describe built once (its own checks run)."""
    from hydro_env.env import HydroImpedanceEnv

    if not isinstance(env_kwargs, dict):
        raise ValueError(f"{where}: env_kwargs must be a mapping")
    for key in env_kwargs:
        if key in _ENV_KWARGS_NOT_FROM_YAML:
            raise ValueError(f"{where}: env_kwargs.{key}: {_ENV_KWARGS_NOT_FROM_YAML[key]}")
    bad = sorted(map(str, set(env_kwargs) - set(EnvConfig.names())))
    if bad:
        raise ValueError(f"{where}: env_kwargs: unknown HydroImpedanceEnv argument(s) {bad}")
    try:
        HydroImpedanceEnv(**env_kwargs).close()  # its own checks: types, ranges, choices
    except (ValueError, TypeError) as exc:
        raise ValueError(f"{where}: env_kwargs: {' '.join(str(exc).split())}") from None
    return env_kwargs


def _check_normalize(norm: Any, where: str) -> None:
    """A config's ``normalize``: true, false, or VecNormalize's own arguments in range."""
    from stable_baselines3.common.vec_env import VecNormalize

    if norm is not None and not isinstance(norm, (bool, dict)):
        raise ValueError(f"{where}: normalize must be true, false or a mapping, got {norm!r}")
    if isinstance(norm, dict):
        bad = sorted(map(str, set(norm) - _signature_keys(VecNormalize.__init__, ("self", "venv"))))
        if bad:
            raise ValueError(f"{where}: normalize: unknown VecNormalize argument(s) {bad}")
        for key in ("training", "norm_obs", "norm_reward"):
            if key in norm and not isinstance(norm[key], bool):
                raise ValueError(f"{where}: normalize.{key} must be true or false, "
                                 f"got {norm[key]!r}")
        for key, low, high, open_low in (("clip_obs", 0.0, None, True),
                                         ("clip_reward", 0.0, None, True),
                                         ("gamma", 0.0, 1.0, True), ("epsilon", 0.0, 1.0, True)):
            if key in norm:
                _check_value(where, f"normalize.{key}", norm[key], "float", low, high, open_low)
        if "norm_obs_keys" in norm:
            raise ValueError(f"{where}: normalize.norm_obs_keys is for dict observations")


def check_config(algo: str, cfg: dict[str, Any], where: str) -> None:
    """Every key and value of an agent config, before anything is built (``ValueError``):
    the train command's own keys, each hyperparameter's kind and range (:data:`HYPER_RULES`;
    only the algorithm's own), ``policy_kwargs``, ``normalize``, ``action_noise``, and the
    environment ``env_kwargs`` describe (built once, so its own checks run)."""
    if not isinstance(cfg, dict):
        raise ValueError(f"{where}: an agent config must be a mapping")
    bad_keys = sorted(repr(k) for k in cfg if not isinstance(k, str))
    if bad_keys:
        raise ValueError(f"{where}: keys must be names, got {', '.join(bad_keys)}")
    policy, want = cfg.get("policy", "MlpPolicy"), POLICY_ALIASES.get(algo, "MlpPolicy")
    if policy != want:
        raise ValueError(f"{where}: policy must be {want} (the observation is a flat "
                         f"vector), got {policy!r}")
    own = sorted(k for k in LAGRANGIAN_KEYS if k in cfg)
    if algo == "ppo_lagrangian":
        settings_of(cfg, where)
    elif own:
        raise ValueError(f"{where}: {', '.join(own)} belong to --algo ppo_lagrangian, not {algo}")
    env_kwargs = _checked_env_kwargs(cfg.get("env_kwargs") or {}, where)
    _check_normalize(cfg.get("normalize"), where)
    if "action_noise" in cfg:
        noise = cfg["action_noise"]
        if (not isinstance(noise, dict) or set(noise) != {"sigma"}
                or not _is_number(noise["sigma"]) or not noise["sigma"] > 0):
            raise ValueError(f"{where}: action_noise must be {{sigma: <positive number>}}, "
                             f"got {noise!r}")
    if "reward_scale" in cfg:
        scale = cfg["reward_scale"]
        if scale not in REWARD_SCALES:
            raise ValueError(f"{where}: reward_scale must be one of {list(REWARD_SCALES)}, "
                             f"got {scale!r}")
        observation = str(env_kwargs.get("observation", EnvConfig.observation))
        if scale != "none" and not observation.endswith("+preference"):
            raise ValueError(f"{where}: reward_scale {scale} weighs each episode by its "
                             f"preference; it needs a '+preference' observation, got "
                             f"{observation!r}")
    if "policy_kwargs" in cfg and cfg["policy_kwargs"] is not None:
        heads = frozenset({"pi", "vf"} if algo in ON_POLICY else {"pi", "qf"})
        check_policy_kwargs(where, cfg["policy_kwargs"], heads)
    hyper = {k: v for k, v in cfg.items() if k not in OWN_KEYS}
    allowed = _signature_keys(algorithm_class(algo).__init__, ("self", "policy", "env"))
    bad = sorted(set(hyper) - allowed)
    if bad:
        raise ValueError(f"{where}: unknown {algo.upper()} hyperparameter(s) {bad}")
    for key, value in hyper.items():
        if key not in HYPER_RULES:
            raise ValueError(f"{where}: {key} is set by hydro-train, not by a config")
        kind, lo, hi, lo_open = HYPER_RULES[key]
        if kind == "ent_coef" and algo in ON_POLICY:
            kind = "float"
        _check_value(where, key, value, kind, lo, hi, lo_open)
    for key, hi in (("n_envs", MAX_ENVS), ("n_timesteps", 10**10), ("eval_freq", 10**10)):
        v = cfg.get(key)
        if v is not None and (isinstance(v, bool) or not isinstance(v, int) or not 1 <= v <= hi):
            raise ValueError(f"{where}: {key} must be a whole number in 1..{hi}, got {v!r}")
    n_envs, n_steps, batch = cfg.get("n_envs", 16), hyper.get("n_steps"), hyper.get("batch_size")
    if algo in ON_POLICY and isinstance(n_steps, int) and isinstance(n_envs, int) \
            and n_steps * n_envs > MAX_ROLLOUT:
        raise ValueError(f"{where}: n_steps x n_envs = {n_steps * n_envs} exceeds {MAX_ROLLOUT:,} "
                         "(the rollout buffer holds that many steps in memory)")
    if algo in ON_POLICY and isinstance(n_steps, int) and isinstance(batch, int) and isinstance(
            n_envs, int) and batch > n_steps * n_envs:
        raise ValueError(f"{where}: batch_size {batch} exceeds n_steps x n_envs = "
                         f"{n_steps * n_envs}")


def run_dir_of(checkpoint: Path) -> Path:
    """The run folder a model or checkpoint belongs to (``OUT/checkpoints/x.zip`` -> ``OUT``)."""
    parent = checkpoint.resolve().parent
    return parent.parent if parent.name == "checkpoints" else parent


def _vecnormalize_of(checkpoint: Path, trust: bool = False) -> Any:
    """The normalization statistics saved next to a checkpoint (the JSON's path), or else
    those its sidecar records (a state mapping), or None.

    A pickled ``.pkl`` of SB3's own format is refused unless ``trust`` (it would be
    unpickled); it is then converted to JSON beside it.
    """
    name = checkpoint.stem  # rl_model_800000_steps
    bases = [checkpoint.with_suffix(".vecnormalize")]  # x.zip -> x.vecnormalize.json
    if name.startswith("rl_model_") and name.endswith("_steps"):  # SB3's checkpoint naming
        bases.append(checkpoint.with_name(f"rl_model_vecnormalize_{name[9:-6]}_steps"))
    for base in bases:
        if base.with_name(base.name + ".json").is_file():
            return base.with_name(base.name + ".json")
    for base in bases:
        pkl = base.with_name(base.name + ".pkl")
        if pkl.is_file():
            if not trust:
                raise ValueError(f"--resume: the normalization statistics {pkl} are a pickle, "
                                 "which could run code; pass --trust-model for a file you trust")
            from stable_baselines3.common.vec_env import VecNormalize

            from .model_files import save_vecnormalize

            with open(pkl, "rb") as fh:
                import pickle

                vn = pickle.load(fh)  # noqa: S301 - trusted by the caller
            if not isinstance(vn, VecNormalize):
                raise ValueError(f"{pkl}: not VecNormalize statistics")
            return save_vecnormalize(vn, base.with_name(base.name + ".json"))
    return _normalization_of_sidecar(checkpoint)


def _normalization_of_sidecar(checkpoint: Path) -> Any:
    """Without a statistics file, the observation statistics the checkpoint's sidecar
    records (its reward statistics start afresh, as a sidecar keeps none), as the state
    :func:`hydro_env.agents.model_files.load_vecnormalize` reads; None without them."""
    from .model_files import checked_normalization, sidecar_path, trained_env_kwargs

    side = sidecar_path(checkpoint)
    meta = read_yaml(side) if side.is_file() else None
    if not isinstance(meta, dict) or not meta.get("normalization"):
        return None
    norm = checked_normalization(meta["normalization"],
                                 trained_env_kwargs(meta, side)["observation"], side)
    raw = meta.get("config")
    config: dict[str, Any] = raw if isinstance(raw, dict) else {}
    raw = config.get("normalize")
    settings: dict[str, Any] = raw if isinstance(raw, dict) else {}
    steps = meta.get("steps")
    count = float(steps) if isinstance(steps, int) and steps > 0 else 1e4
    return {"norm_obs": True, "norm_reward": bool(settings.get("norm_reward", True)),
            "clip_obs": norm["clip_obs"], "clip_reward": float(settings.get("clip_reward", 10.0)),
            "gamma": float(config.get("gamma", 0.99)), "epsilon": norm["epsilon"],
            "obs_rms": {"mean": norm["obs_mean"].tolist(), "var": norm["obs_var"].tolist(),
                        "count": count},
            "ret_rms": {"mean": 0.0, "var": 1.0, "count": 1e-4}}


def _commit(folder: Any, note: str) -> None:
    """Commit the run; a Ctrl-C or SIGTERM held during the swap is raised after it with
    ``note`` (what is now in place) attached for the message."""
    try:
        folder.commit()
    except KeyboardInterrupt as exc:
        exc.hydro_note = note  # type: ignore[attr-defined]
        raise


def _check_scenario(scenario: str, seed: int, n_envs: int) -> None:
    """The training scenario parses and its first episode in every environment can start
    (hydro_env.batch.check_starts), before anything is built."""
    from hydro_env.batch import check_starts
    from hydro_env.randomize import load_scenario_source

    try:
        check_starts(load_scenario_source(scenario), range(seed, seed + n_envs))
    except FileNotFoundError as exc:
        raise ValueError(f"--scenario: {exc}") from None
    except ValueError as exc:
        raise ValueError(f"--scenario {scenario}: {exc}") from None


def _check_run_folder(run: Path) -> None:
    """A run folder a resume copies into its new version: only files, folders and links."""
    for p in run.rglob("*"):
        if not (p.is_symlink() or p.is_file() or p.is_dir()):
            raise ValueError(f"--resume: {p} in the run folder is neither a file, a folder nor "
                             "a link (a pipe or a device); move it out first")


def _copy_run(run: Path, work: Path) -> None:
    """Copy a run into the work folder of its continuation, links as links."""
    shutil.copytree(run, work, symlinks=True, dirs_exist_ok=True)


@dataclass(frozen=True)
class RunOptions:
    """How a training run is validated, kept and reported (:func:`train`'s ``options``).

    ``eval_freq``: environment steps between validations (default: the agent config's
    ``eval_freq``, else 200,000). ``overwrite``: replace an existing run folder.
    ``progress_bar``, ``verbose``: SB3's bar and the log lines. ``command``: the command
    line the sidecar records. ``trust_model``: let ``resume`` unpickle what it needs.
    ``validation_train_seeds`` and ``validation_paper`` shrink the validation set (for
    smoke tests); the defaults are the ``validation`` suite of
    :mod:`hydro_env.benchmark.protocol`. ``evaluate``: suites of the protocol (``test``,
    ``shift``, ...) on which the final model is run, episode by episode, into
    ``evaluation.csv`` (:data:`EVALUATION_COLUMNS`).
    """

    eval_freq: int | None = None
    overwrite: bool = False
    progress_bar: bool = True
    verbose: bool = True
    command: str | None = None
    trust_model: bool = False
    validation_train_seeds: Sequence[int] = VALIDATION_SEEDS
    validation_paper: Sequence[str] = PAPER_LOAD_FIGS
    evaluate: Sequence[str] = ()


#: the keyword names of :class:`RunOptions` (a sweep's keywords are split by them)
RUN_OPTIONS = tuple(f.name for f in dataclasses.fields(RunOptions))


def train(algo: str = "ppo", config: str | Path | None = None, scenario: str = "train",
          timesteps: int | None = None, seed: int = 0, n_envs: int | None = None,
          out: str | Path | None = None, residual: bool | str = False,
          resume: str | Path | None = None, options: RunOptions | None = None
          ) -> dict[str, Any]:
    """Train one scheduler; returns the sidecar metadata (with the final validation).

    ``out`` defaults to ``runs/<algo>_s<seed>``, or with ``resume`` to the run being
    resumed. Everything is checked before anything is built; the run is written into a
    private folder and swapped into place at the end (:mod:`hydro_env.benchmark.outdir`), also on
    Ctrl-C (with ``interrupted.zip``). ``options``: validation, output and logging
    (:class:`RunOptions`; default ``RunOptions()``).
    """
    from hydro_env.benchmark.outdir import OutputFolder, describe_leftovers

    opt = RunOptions() if options is None else options
    eval_freq, trust_model = opt.eval_freq, opt.trust_model

    if algo not in ALGOS:
        raise ValueError(f"unknown algorithm {algo!r}; choose one of {list(ALGOS)}")
    cfg, cfg_path = load_agent_config(algo, config)
    check_config(algo, cfg, cfg_path)
    resume = Path(resume) if resume else None
    same_run = False
    if resume is not None:
        if not resume.is_file():
            raise FileNotFoundError(f"--resume {resume}: no such file")
        saved_by = zip_algorithm(resume)
        if saved_by is not None and algorithm_class(saved_by) is not algorithm_class(algo):
            raise ValueError(f"--resume {resume} was trained with {saved_by}, not --algo {algo}")
        out = out if out is not None else run_dir_of(resume)
        same_run = Path(out).resolve() == run_dir_of(resume)
    out = Path(out if out is not None else f"runs/{algo}_s{seed}")
    for name, value, hi in (("--eval-freq", eval_freq, 10**10), ("--n-envs", n_envs, MAX_ENVS),
                            ("--timesteps", timesteps, 10**10)):
        if value is not None and not 1 <= value <= hi:
            raise ValueError(f"{name} must be in 1..{hi}, got {value}")
    if not 0 <= seed < 2**32:
        raise ValueError(f"--seed must be in 0..{2**32 - 1}, got {seed}")
    from hydro_env.benchmark.protocol import SUITES

    unknown = [str(n)[:40] for n in opt.evaluate if n not in SUITES]
    if unknown:
        raise ValueError(f"--evaluate: unknown suite {unknown[0]!r}; the suites are {list(SUITES)}")
    spec = TrainSpec(
        algo=algo, config=cfg, config_file=cfg_path, scenario=scenario, seed=seed,
        n_envs=int(n_envs if n_envs is not None else cfg.get("n_envs", 16)),
        timesteps=int(timesteps if timesteps is not None else cfg.get("n_timesteps", 1_000_000)),
        eval_freq=int(eval_freq if eval_freq is not None else cfg.get("eval_freq", 200_000)),
        residual=residual, resume=resume, trust_model=trust_model,
        vecnormalize=_vecnormalize_of(resume, trust_model) if resume is not None else None,
        command=opt.command, verbose=opt.verbose, progress_bar=opt.progress_bar,
        validation_train_seeds=tuple(int(x) for x in opt.validation_train_seeds),
        validation_paper=tuple(opt.validation_paper), evaluate=tuple(opt.evaluate))
    _check_scenario(scenario, seed, spec.n_envs)
    _check_residual(spec)
    if same_run and out.is_dir():
        _check_run_folder(out)
    inputs = [Path(cfg_path)]
    if Path(scenario).suffix in (".yaml", ".yml"):
        inputs.append(Path(scenario))
    if resume is not None:
        inputs += [resume, resume.with_suffix(".yaml")]
    folder = OutputFolder(out, opt.overwrite or same_run, inputs=inputs, own=same_run,
                          tool="hydro-train")
    for line in describe_leftovers(folder.leftovers):
        print(f"hydro-train: note: {line}", file=sys.stderr)
    with folder as work:
        if same_run and out.is_dir():
            _copy_run(out, work)
        # an interrupt during training or the final validation commits the run so far
        # (inside _train_into); one before leaves the old folder as it was
        meta = _train_into(work, folder, spec)
        _commit(folder, "the run is complete and in place (the signal came as it was committed)")
    return meta


#: ``--residual``'s bases (hydro_env.agents.wrappers.RESIDUAL_BASES)
RESIDUAL_CHOICES = RESIDUAL_BASES


def _check_residual(spec: TrainSpec) -> None:
    """The residual base fits the run: ``best_fixed`` is a constant of the wide range;
    ``best_fixed_per_preference`` reads the preference from the observation, so it needs a
    conditioned run over the wide range."""
    name = residual_name(spec.residual, "--residual")
    if name == "best_fixed" and spec.env_kwargs.get("action_range", "wide") != "wide":
        raise ValueError("--residual best_fixed: its constant is of the wide action range")
    if name == "best_fixed_per_preference" and not spec.preferences:
        raise ValueError(f"--residual best_fixed_per_preference needs a '+preference' "
                         f"observation (env_kwargs of {spec.config_file})")
    if name == "best_fixed_per_preference" and spec.env_kwargs.get("action_range",
                                                                   "wide") != "wide":
        raise ValueError("--residual best_fixed_per_preference: its constants are of the wide "
                         "action range")


def model_arguments(cfg: dict[str, Any], cfg_path: str) -> tuple[dict[str, Any], dict[str, Any]]:
    """The SB3 keyword arguments of a checked config (:func:`check_config`): its
    hyperparameters (``lin_<x>`` rates as schedules, ``action_noise`` as SB3's noise, a
    ``[n, step]`` train frequency as a tuple) and its ``policy_kwargs``."""
    from stable_baselines3.common.noise import NormalActionNoise

    hyper = {k: v for k, v in cfg.items() if k not in OWN_KEYS}
    policy_kwargs = cfg.get("policy_kwargs") or {}
    if isinstance(policy_kwargs, str):
        policy_kwargs = json.loads(policy_kwargs)
    for key in ("learning_rate", "clip_range"):
        if key in hyper:
            hyper[key] = schedule_of(key, hyper[key], cfg_path)
    if isinstance(hyper.get("train_freq"), list):
        hyper["train_freq"] = tuple(hyper["train_freq"])
    if "action_noise" in cfg:
        sigma = float(cfg["action_noise"]["sigma"])
        hyper["action_noise"] = NormalActionNoise(np.zeros(2), sigma * np.ones(2))
    return hyper, dict(policy_kwargs)


def scheduler_of(model: Any, residual: bool | str) -> LearnedScheduler:
    """A model in training as a scheduler, with the statistics of its ``VecNormalize`` as
    they are now (copied), so that it sees observations as the network does."""
    vn = model.get_vec_normalize_env()
    rms = None if vn is None else obs_statistics(vn)
    return LearnedScheduler(model, obs_mean=None if rms is None else rms.mean.copy(),
                            obs_var=None if rms is None else rms.var.copy(),
                            clip_obs=10.0 if vn is None else vn.clip_obs,
                            epsilon=1e-8 if vn is None else vn.epsilon, residual=residual)


#: The columns of a run's ``curve.csv``, one row per validation: the step count, the wall
#: time since training started (``wall_time_s``, validations included;
#: ``training_time_s`` without them), whether the row is the final model's (``final``: 1,
#: else a checkpoint's, 0), the Lagrangian multiplier (``ppo_lagrangian``; empty
#: otherwise), then the validation summary (:data:`SUMMARY_KEYS` and the within-budget
#: fractions). docs/benchmark.md "Reference results" documents the format.
CURVE_COLUMNS = ("steps", "wall_time_s", "training_time_s", "final", "multiplier",
                 *SUMMARY_KEYS, "within_budget_25", "within_budget_250")

#: The columns of a run's ``evaluation.csv``: the suite, the episode (scenario label and
#: noise seed, as in hydro-bench's metrics.csv), then its metrics (hydro_env.METRIC_NAMES).
EVALUATION_COLUMNS = ("suite", "scenario", "seed", *METRIC_NAMES)


def _csv_row(path: Path, columns: Sequence[str], row: dict[str, Any]) -> None:
    """Append ``row`` to the CSV at ``path``, with the header when the file is new."""
    import csv

    new = not path.exists()
    with path.open("a", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(columns))
        if new:
            w.writeheader()
        w.writerow({k: row.get(k, "") for k in columns})


def append_curve(path: Path, record: dict[str, Any], result: dict[str, Any],
                 final: bool = False) -> None:
    """One validation's row of ``curve.csv`` (:data:`CURVE_COLUMNS`)."""
    lag = record.get("lagrangian") or {}
    _csv_row(path, CURVE_COLUMNS, {"steps": record["steps"], "wall_time_s": record["wall_time_s"],
                                   "training_time_s": record["training_time_s"],
                                   "final": int(final), "multiplier": lag.get("multiplier", ""),
                                   **{k: result[k] for k in CURVE_COLUMNS[5:]}})


def evaluation_rows(policy: Policy, suite_name: str, **kwargs: Any) -> list[dict[str, Any]]:
    """``policy``'s episodes on the protocol suite ``suite_name`` as rows of
    :data:`EVALUATION_COLUMNS` (metrics as ``repr`` of floats: written back, they read as the
    same numbers); ``kwargs`` go to :func:`hydro_env.evaluation.suite_metrics` (the interface,
    the preference)."""
    from hydro_env.benchmark.protocol import scenario_label, suite
    from hydro_env.evaluation import suite_metrics

    entries = suite(suite_name)
    rows = suite_metrics(policy, entries, **kwargs)
    keys = [(scenario_label(sc), seed) for sc, seeds in entries for seed in seeds]
    return [{"suite": suite_name, "scenario": label, "seed": seed,
             **{k: repr(float(m[k])) for k in METRIC_NAMES}}
            for (label, seed), m in zip(keys, rows, strict=True)]


def write_evaluation(path: Path, spec: TrainSpec, policy: Policy) -> None:
    """The final model's episodes on each suite of ``spec.evaluate`` (:data:`EVALUATION_COLUMNS`),
    with the run's interface and the protocol's cost."""
    kwargs = interface_kwargs(spec.env_kwargs)
    for name in spec.evaluate:
        for row in evaluation_rows(policy, name, **kwargs):
            _csv_row(path, EVALUATION_COLUMNS, row)


class ValidationCallback(BaseCallback):
    """Every ``every`` steps: a checkpoint, a validation run, and ``best_model.zip`` kept.

    An SB3 callback (the shape of ``EvalCallback``, with the project's validation suite
    and selection rule). At each multiple of ``every`` it saves
    ``checkpoints/rl_model_<steps>_steps.zip`` with its sidecar and normalization, runs
    ``validate`` on the model as a scheduler (:func:`scheduler_of`), logs the result
    (``validation/*``), records it in the sidecar, and replaces ``best_model.zip`` when
    :func:`selection_key` says the checkpoint is better (docs/tools.md "Training").

    Args:
        work: the run's folder.
        meta: the run's sidecar record, copied into every checkpoint's.
        every: steps between validations.
        validate: a scheduler's validation summary (``cost`` ..., ``figures_dominated``).
        residual: False, or the base the policy acts on top of (scheduler.RESIDUAL_BASES).
        verbose: print a line per validation.
        t0: ``time.perf_counter()`` at the start of training (the sidecars' wall time).
    """

    def __init__(self, work: Path, meta: dict[str, Any], every: int,
                 validate: Callable[[Policy], dict[str, Any]], residual: bool | str,
                 verbose: bool, t0: float) -> None:
        super().__init__()
        self.work, self.meta, self.every = work, meta, int(every)
        self.validate, self.residual = validate, residual
        self.print_lines, self.t0 = verbose, t0
        self.next_at = 0
        #: the selection key of best_model.zip so far
        self.best_key: tuple[float, float] = (np.inf, np.inf)
        #: seconds spent in this callback (checkpoints and validations) so far
        self.validation_s = 0.0

    def _init_callback(self) -> None:
        # a resumed model starts at its own step count
        self.next_at = self.after(self.model.num_timesteps)

    def after(self, steps: int) -> int:
        """The first multiple of ``every`` past ``steps``."""
        return (steps // self.every + 1) * self.every

    def _on_step(self) -> bool:
        if self.num_timesteps < self.next_at:
            return True
        self.next_at = self.after(self.num_timesteps)  # once per crossing
        entered = time.perf_counter()
        steps = self.num_timesteps
        vn = self.model.get_vec_normalize_env()
        ckpt = self.work / "checkpoints"
        ckpt.mkdir(exist_ok=True)
        record = {**self.meta, "steps": steps,
                  "wall_time_s": round(entered - self.t0, 1),
                  "training_time_s": round(entered - self.t0 - self.validation_s, 1)}
        save_model(self.model, ckpt / f"rl_model_{steps}_steps.zip",
                   {**record, "checkpoint": True}, vn)
        res = self.validate(scheduler_of(self.model, self.residual))
        fuzzy_val = self.meta["fuzzy_validation"]
        for k in fuzzy_val:
            self.logger.record(f"validation/{k}", res[k])
            self.logger.record(f"validation/fuzzy_{k}", fuzzy_val[k])
        figs = res["figures_dominated"]
        if figs is not None:
            self.logger.record("validation/figures_dominated", len(figs))
        write_sidecar(ckpt / f"rl_model_{steps}_steps.zip",
                      {**record, "checkpoint": True, "validation_result": res}, vn)
        key = selection_key(res)
        if key < self.best_key:
            self.best_key = key
            save_model(self.model, self.work / "best_model.zip",
                       {**record, "validation_result": res, "selected_on": SELECTED_ON}, vn)
        append_curve(self.work / "curve.csv", record, res)
        self.validation_s += time.perf_counter() - entered
        if self.print_lines:
            dom = "" if figs is None else (
                f", figures a constant dominates: {', '.join(figs) or 'none'}")
            print(f"[{steps:>9d} steps] checkpoint validation cost {res['total_cost']:.3f} "
                  f"(fuzzy {fuzzy_val['total_cost']:.3f}){dom}", flush=True)
        return True


@dataclass(frozen=True)
class TrainSpec:
    """One training run, every default resolved: what :func:`train` has checked, and what
    the sidecar of each of its models records (:func:`sidecar_record`)."""

    algo: str  # one of ALGOS
    config: dict[str, Any]  # the checked agent config (check_config)
    config_file: str  # where it was read from
    scenario: str  # a built-in name or a YAML file (checked by _check_scenario)
    seed: int  # the model's and the training envs' seed
    n_envs: int  # training environments side by side
    timesteps: int  # steps to train (on top of a resumed model's)
    eval_freq: int  # steps between validations
    residual: bool | str = False  # act on top of a base scheduler (scheduler.RESIDUAL_BASES)
    resume: Path | None = None  # the checkpoint continued
    vecnormalize: Any = None  # the resumed run's normalization (_vecnormalize_of)
    trust_model: bool = False  # the resumed zip may be unpickled
    command: str | None = None  # the command line, for the sidecar
    verbose: bool = True  # a line per validation and a summary
    progress_bar: bool = True  # SB3's progress bar
    validation_train_seeds: tuple[int, ...] = VALIDATION_SEEDS  # the validation's draws
    validation_paper: tuple[str, ...] = PAPER_LOAD_FIGS  # and its paper figures
    evaluate: tuple[str, ...] = ()  # suites the final model is run on (evaluation.csv)

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """The environment the run trains in, recorded in full in every sidecar (with its
        observation kind), so that validation and every later evaluation use the same one."""
        return {"observation": EnvConfig.observation, **dict(self.config.get("env_kwargs") or {})}

    @property
    def preferences(self) -> tuple[float, ...]:
        """The preferences a run is validated at: the benchmark's set for a conditioned
        observation (``"+preference"``: one network for every preference), else none (the
        protocol's default weighting)."""
        return PREFERENCES if self.env_kwargs["observation"].endswith("+preference") else ()

    def validate(self, policy: Policy) -> list[dict[str, float]]:
        """The validation episodes' metrics of ``policy``, with the run's interface
        (observation, action range, step) and the protocol's cost, whatever reward the run
        trains on. A conditioned run's: the suite at each of :attr:`preferences` in turn
        (the observation showing it), so that their mean is the mean over the preferences."""
        kwargs = interface_kwargs(self.env_kwargs)
        if not self.preferences:
            return validation_metrics(policy, self.validation_train_seeds, self.validation_paper,
                                      **kwargs)
        return [m for preference in self.preferences
                for m in validation_metrics(policy, self.validation_train_seeds,
                                            self.validation_paper, preference=preference, **kwargs)]

    def checked(self, policy: Policy) -> dict[str, Any]:
        """The validation summary of ``policy``, with the figures a constant dominates (a
        conditioned run's: at the default weighting's block, preference 0.5)."""
        metrics = self.validate(policy)
        res: dict[str, Any] = _summary(metrics)
        block = metrics
        if self.preferences:
            n = len(metrics) // len(self.preferences)
            k = self.preferences.index(0.5) if 0.5 in self.preferences else 0
            block = metrics[k * n:(k + 1) * n]
        res["figures_dominated"] = dominated_figures(block, self.validation_paper,
                                                     interface_kwargs(self.env_kwargs))
        return res

    def best_fixed(self) -> Policy:
        """The run's reference: the best constant of the run's action range (``best_fixed``,
        or ``best_fixed_paper`` in Table 5's box), or for a conditioned run ``best_fixed`` of
        each preference (hydro_env.baselines.preferences.PreferenceTable)."""
        from hydro_env.baselines import load_best_fixed

        action_range = self.env_kwargs.get("action_range", "wide")
        if not self.preferences:
            if action_range == "paper":
                return load_best_fixed(name="best_fixed_paper", action_range="paper")
            return load_best_fixed()
        from hydro_env.baselines.preferences import load_preference_table

        try:
            return load_preference_table(action_range=action_range)
        except ValueError as exc:  # a constant of the wide grid outside the run's range
            raise ValueError(f"{self.config_file}: a conditioned run's bar is best_fixed of "
                             f"each preference, over the wide range; {exc}") from None


def sidecar_record(spec: TrainSpec, fuzzy_val: dict[str, float],
                   best_fixed_val: dict[str, float]) -> dict[str, Any]:
    """What every sidecar of the run records of it: the spec and the baselines' validation."""
    seeds = spec.validation_train_seeds
    return {
        "algo": spec.algo, "command": spec.command or "hydro_env.agents.train.train(...)",
        "config_file": spec.config_file, "config": spec.config, "scenario": spec.scenario,
        "seed": spec.seed, "n_envs": spec.n_envs, "residual": spec.residual,
        "env_kwargs": spec.env_kwargs,
        "resumed_from": str(spec.resume) if spec.resume else None,
        "validation": {"paper": list(spec.validation_paper),
                       "train_seeds": list(seeds) if len(seeds) <= 20 else
                       f"{min(seeds)}..{max(seeds)}"},
        "fuzzy_validation": fuzzy_val,
        "best_fixed_validation": best_fixed_val,
        **_residual_record(spec.residual),
    }


def _residual_record(residual: bool | str) -> dict[str, Any]:
    """The sidecar's record of a residual base that is a constant or a table of them: its
    rows, so that the model acts the same whatever the stored tuning results become."""
    if residual == "best_fixed":
        from hydro_env.baselines import load_best_fixed

        const = load_best_fixed()
        return {"residual_table": [{"m_c": const.m_c, "b_c": const.b_c}]}
    if residual != "best_fixed_per_preference":
        return {}
    from hydro_env.baselines.preferences import best_fixed_rows

    return {"residual_table": [{k: float(r[k]) for k in ("preference", "m_c", "b_c")}
                               for r in best_fixed_rows()]}


def build_model(spec: TrainSpec, work: Path) -> tuple[Any, Any]:
    """The SB3 model of a run (new, or the resumed checkpoint) and its training VecEnv."""
    from .model_files import load_model

    hyper, policy_kwargs = model_arguments(spec.config, spec.config_file)
    venv = make_training_env(spec.n_envs, spec.seed, spec.scenario, spec.residual,
                             spec.env_kwargs, spec.config.get("normalize"), spec.vecnormalize,
                             spec.config.get("reward_scale", "none"), _penalty_of(spec))
    if spec.resume is not None:
        schedules: dict[str, Any] = {k: hyper[k] for k in ("learning_rate", "clip_range",
                                                           "train_freq") if k in hyper}
        model = load_model(spec.resume, spec.algo, device="cpu", trust=spec.trust_model,
                           schedules=schedules, observation=spec.env_kwargs["observation"],
                           # VecNormalize normalizes while it trains, not the policy
                           normalizing=False, env=venv, tensorboard_log=str(work / "tb"))
        return model, venv
    try:
        model = algorithm_class(spec.algo)(
            spec.config.get("policy", "MlpPolicy"), venv, seed=spec.seed, verbose=0,
            device="cpu", tensorboard_log=str(work / "tb"), policy_kwargs=policy_kwargs, **hyper)
    except TypeError as exc:
        raise ValueError(f"{spec.config_file}: {exc}") from None
    return model, venv


def _penalty_of(spec: TrainSpec) -> tuple[float, float | None] | None:
    """The Lagrangian multiplier a ``ppo_lagrangian`` run starts at (the config's
    ``lagrangian_init``, or a resumed checkpoint's last one, from its sidecar) and its
    ``cost_clip``; None for the other algorithms."""
    if spec.algo != "ppo_lagrangian":
        return None
    clip = settings_of(spec.config, spec.config_file).cost_clip
    start = settings_of(spec.config, spec.config_file).lagrangian_init
    if spec.resume is not None:
        side = spec.resume.with_suffix(".yaml")
        meta = read_yaml(side) if side.is_file() else None
        lag = meta.get("lagrangian") if isinstance(meta, dict) else None
        if isinstance(lag, dict) and is_finite_number(lag.get("multiplier")):
            start = min(max(float(lag["multiplier"]), 0.0),
                        settings_of(spec.config, spec.config_file).lagrangian_max)
    return start, clip


def _extra_callbacks(spec: TrainSpec, venv: Any, meta: dict[str, Any]) -> list[Any]:
    """The callbacks of the algorithm besides the validation: ``ppo_lagrangian``'s dual
    ascent (:class:`~hydro_env.agents.lagrangian.DualAscent`)."""
    if spec.algo != "ppo_lagrangian":
        return []
    from .lagrangian import DualAscent, LagrangianPenalty

    penalty = venv
    while not isinstance(penalty, LagrangianPenalty):
        penalty = penalty.venv
    return [DualAscent(penalty, settings_of(spec.config, spec.config_file), meta)]


#: The baselines' validation summaries of this process, by interface and validation set
#: (they are deterministic: a sweep's runs in one worker compute them once)
_BASELINE_VALIDATION: dict[str, tuple[dict[str, float], dict[str, float]]] = {}


def _baseline_validation(spec: TrainSpec) -> tuple[dict[str, float], dict[str, float]]:
    """The fuzzy scheduler's and the run's ``best_fixed``'s validation summaries."""
    from hydro_env.baselines import FuzzyScheduler

    key = json.dumps([spec.env_kwargs, spec.validation_train_seeds, spec.validation_paper],
                     sort_keys=True, default=str)
    if key not in _BASELINE_VALIDATION:
        _BASELINE_VALIDATION[key] = (_summary(spec.validate(FuzzyScheduler())),
                                     _summary(spec.validate(spec.best_fixed())))
    fuzzy, best = _BASELINE_VALIDATION[key]
    return dict(fuzzy), dict(best)


def _stop(folder: Any, venv: Any, exc: KeyboardInterrupt, note: str) -> NoReturn:
    """Commit the run as it is, then raise the interrupt with ``note`` for the message."""
    _commit(folder, note)
    venv.close()
    exc.hydro_note = note  # type: ignore[attr-defined]
    raise exc


def _train_into(work: Path, folder: Any, spec: TrainSpec) -> dict[str, Any]:
    """The training itself, writing into the work folder ``work``: the baselines'
    validation, SB3's ``learn`` with the :class:`ValidationCallback`, the final model and
    its validation. An interrupt commits what is done (``interrupted.zip``, or
    ``model.zip`` when only the final validation was left)."""
    import torch
    from stable_baselines3.common.callbacks import CallbackList
    from stable_baselines3.common.vec_env import VecNormalize

    torch.set_num_threads(max(1, int(os.environ.get("HYDRO_TORCH_THREADS", "1"))))
    model, venv = build_model(spec, work)
    vn = venv if isinstance(venv, VecNormalize) else None
    fuzzy_val, best_fixed_val = _baseline_validation(spec)  # best_fixed: the selection's bar
    meta = sidecar_record(spec, fuzzy_val, best_fixed_val)
    extra = _extra_callbacks(spec, venv, meta)
    t0 = time.perf_counter()
    validation = ValidationCallback(work, meta, spec.eval_freq, spec.checked, spec.residual,
                                    spec.verbose, t0)
    start_steps = model.num_timesteps
    interrupted_by: KeyboardInterrupt | None = None
    try:
        model.learn(total_timesteps=spec.timesteps, callback=CallbackList([*extra, validation]),
                    progress_bar=spec.progress_bar, reset_num_timesteps=spec.resume is None,
                    tb_log_name="run")
    except KeyboardInterrupt as exc:  # Ctrl-C or SIGTERM (hydro_env.benchmark.outdir.Terminated)
        interrupted_by = exc
    wall = time.perf_counter() - t0
    steps = model.num_timesteps - start_steps
    interrupted = interrupted_by is not None
    target = work / ("interrupted.zip" if interrupted else "model.zip")
    meta.update({"steps": int(model.num_timesteps), "steps_this_run": int(steps),
                 "wall_time_s": round(wall, 1),
                 "training_time_s": round(wall - validation.validation_s, 1),
                 "steps_per_s": round(steps / max(wall, 1e-9), 1),
                 "interrupted": interrupted, "torch": str(torch.__version__)})
    save_model(model, target, meta, vn)  # saved with its sidecar before anything else
    if interrupted_by is not None:
        _stop(folder, venv, interrupted_by, f"the run is in place with {target.name} (training "
              f"stopped at {model.num_timesteps} steps)")
    try:
        final = spec.checked(scheduler_of(model, spec.residual))
        if spec.evaluate:
            write_evaluation(work / "evaluation.csv", spec, scheduler_of(model, spec.residual))
    except KeyboardInterrupt as exc:  # the training is done: keep it
        _stop(folder, venv, exc, f"stopped during the final validation; the trained run is in "
              f"place with {target.name} (its sidecar lacks the final validation result)")
    meta["validation_result"] = final
    write_sidecar(target, meta, vn)
    append_curve(work / "curve.csv", meta, final, final=True)
    if spec.verbose:
        print(f"saved {target.name} (+ sidecar)")
        print(f"trained {steps} steps in {wall:.1f} s: {steps / max(wall, 1e-9):,.0f} steps/s")
        print(f"validation cost: final model {final['total_cost']:.3f}, fuzzy {fuzzy_val['total_cost']:.3f}, "
              f"best_fixed {meta['best_fixed_validation']['total_cost']:.3f}")
        print("(a checkpoint is validated as its step count is reached, inside a rollout, so "
              "its weights are those before that rollout's update; the final model has had "
              "it: the two costs differ even at the same step count)")
    venv.close()
    return meta


# --------------------------------------------------------------------------- selection


#: Summary keys of sidecars written before a metric was renamed, old -> new
#: (docs/changes.md: ``cost`` became ``total_cost``)
RENAMED_METRICS = {"cost": "total_cost"}


def renamed_summaries(meta: dict[str, Any]) -> dict[str, Any]:
    """A sidecar with its validation summaries in today's names: a sidecar written before
    the metric ``cost`` was named ``total_cost`` (:data:`RENAMED_METRICS`) reads as one
    written now."""
    for key in ("validation_result", "fuzzy_validation", "best_fixed_validation"):
        summary = meta.get(key)
        if isinstance(summary, dict):
            for old, new in RENAMED_METRICS.items():
                if old in summary and new not in summary:
                    summary[new] = summary.pop(old)
    return meta


def run_checkpoints(run: str | Path) -> list[tuple[Path, dict[str, Any]]]:
    """The checkpoints of a hydro-train run with their sidecars (validated ones only), in
    step order; sidecars of earlier versions read in today's names (:func:`renamed_summaries`)."""
    from .model_files import sidecar_path

    run = Path(run)
    if not (run / "checkpoints").is_dir():
        raise FileNotFoundError(f"{run}: no checkpoints/ folder (not a hydro-train run)")
    # the run's own record of best_fixed's validation cost, for checkpoints saved without it
    final = read_yaml(run / "model.yaml") if (run / "model.yaml").is_file() else {}
    final = renamed_summaries(final) if isinstance(final, dict) else {}
    out = []
    for zip_path in (run / "checkpoints").glob("rl_model_*_steps.zip"):
        meta = read_yaml(sidecar_path(zip_path)) if sidecar_path(zip_path).is_file() else None
        if not isinstance(meta, dict) or not isinstance(meta.get("validation_result"), dict):
            continue
        meta = renamed_summaries(meta)
        meta.setdefault("best_fixed_validation", (final or {}).get("best_fixed_validation"))
        if isinstance(meta["best_fixed_validation"], dict):
            out.append((zip_path, meta))
    return sorted(out, key=lambda pm: int(pm[1]["steps"]))


def select(runs: Sequence[str | Path]) -> list[dict[str, Any]]:
    """Rank every checkpoint of ``runs`` by :func:`selection_key`; one row per checkpoint,
    best first (``rank`` 1 is the pick across the runs, ``best_of_run`` marks each run's)."""
    rows = []
    for run in runs:
        for path, meta in run_checkpoints(run):
            res = meta["validation_result"]
            rows.append({"run": str(run), "checkpoint": str(path), "steps": int(meta["steps"]),
                         "total_cost": float(res["total_cost"]),
                         "figures_dominated": res.get("figures_dominated"),
                         "best_fixed_cost": float(meta["best_fixed_validation"]["total_cost"]),
                         "key": selection_key(res)})
    if not rows:
        raise ValueError("no validated checkpoints in " + ", ".join(map(str, runs)))
    rows.sort(key=lambda r: r["key"])
    seen: set[str] = set()
    for rank, r in enumerate(rows, 1):
        r["rank"] = rank
        r["best_of_run"] = r["run"] not in seen
        seen.add(r["run"])
    return rows


# --------------------------------------------------------------------------- sweeps


def _sweep_job(job: dict[str, Any]) -> dict[str, Any]:
    kwargs = {k: v for k, v in job.items() if k not in RUN_OPTIONS}
    options = RunOptions(**{k: v for k, v in job.items() if k in RUN_OPTIONS},
                         progress_bar=False, verbose=False)
    meta = train(**kwargs, options=options)
    return {"seed": job["seed"], "out": str(job["out"]), **meta["validation_result"],
            "steps_per_s": meta["steps_per_s"], "wall_time_s": meta["wall_time_s"]}


def sweep(algo: str, seeds: Sequence[int], out: str | Path, jobs: int = 2, backend: str = "local",
          overwrite: bool = False, address: str | None = None, **train_kwargs: Any
          ) -> list[dict[str, Any]]:
    """Train one scheduler per seed, in a local process pool or on Ray
    (:mod:`hydro_env.benchmark.executor`; ``address``: a running cluster); one result table.
    On a multi-node cluster ``out`` must be a folder every node sees at that path.

    The sweep's folder is built aside and swapped into place at the end, like a run's
    (:mod:`hydro_env.benchmark.outdir`); an existing one needs ``overwrite``, and a seed given twice
    is refused.
    """
    from hydro_env.benchmark.outdir import OutputFolder

    seeds = [int(s) for s in seeds]
    if not seeds:
        raise ValueError("sweep: no seeds given")
    twice = sorted({s for s in seeds if seeds.count(s) > 1})
    if twice:
        raise ValueError(f"sweep: seed(s) {twice} given twice")
    if not 1 <= jobs <= 64:
        raise ValueError(f"--jobs must be in 1..64, got {jobs}")
    bad_seeds = [s for s in seeds if not 0 <= s < 2**32]
    if bad_seeds:
        raise ValueError(f"sweep: seeds must be in 0..{2**32 - 1}, got {bad_seeds}")
    executor = executor_for(backend, jobs, address)  # Ray installed, an address only with it
    cfg, cfg_path = load_agent_config(algo, train_kwargs.get("config"))
    check_config(algo, cfg, cfg_path)
    folder = OutputFolder(out, overwrite, inputs=[Path(cfg_path)], tool="hydro-train sweep")
    with folder as work:
        with executor:
            rows = _sweep_into(work, algo, seeds, executor, train_kwargs)
        folder.commit()
    return rows


def _sweep_into(work: Path, algo: str, seeds: list[int], executor: Executor,
                train_kwargs: dict[str, Any]) -> list[dict[str, Any]]:
    # --jobs 1 trains in this process, one seed after the other: each training gets every
    # core (numba's threads), which on a small machine beats sharing the cores
    job_list = [{"algo": algo, "seed": s, "out": work / f"seed{s}", **train_kwargs}
                for s in seeds]
    rows = executor.map(_sweep_job, job_list, names=[f"{algo} seed {s}" for s in seeds])
    rows.sort(key=lambda r: r["seed"])
    cols = ["seed", "total_cost", "velocity_rmse_mm_s", "force_violation_rms_kN", "steps_per_s",
            "wall_time_s", "out"]
    for r in rows:  # the seed folders' final place
        r["out"] = str(Path(r["out"]).name)
    lines = [",".join(cols)] + [",".join(str(r[c]) for c in cols) for r in rows]
    (work / "sweep.csv").write_text("\n".join(lines) + "\n")
    return rows


# --------------------------------------------------------------------------- CLI


def _train_parser() -> argparse.ArgumentParser:
    p = OneLineParser(
        prog="hydro-train", description="Train an impedance scheduler.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog="other commands:\n"
               "  hydro-train sweep --algo ppo --seeds 0,1,2 --out runs/sweep   several seeds, "
               "in parallel (sweep --help)\n"
               "  hydro-train select RUN [RUN ...]   the checkpoints of runs, ranked as the "
               "validation selects (select --help)")
    p.add_argument("--algo", choices=ALGOS, default="ppo", help="the SB3 algorithm (default ppo)")
    p.add_argument("--config", help="agent config YAML (default configs/agents/<algo>.yaml)")
    p.add_argument("--scenario", default="train", help="built-in scenario name or YAML path")
    p.add_argument("--timesteps", type=int, help="total env steps (default: the config's)")
    p.add_argument("--seed", type=int, default=0,
                   help="seed of the model and of the training envs (env i gets seed + i)")
    p.add_argument("--n-envs", type=int, help="parallel actuators (default: the config's)")
    p.add_argument("--out", default=None, help="output folder (default runs/<algo>_s<seed>)")
    _add_residual_argument(p)
    p.add_argument("--resume", help="checkpoint .zip to continue from")
    p.add_argument("--overwrite", action="store_true",
                   help="replace an existing --out folder (as a whole, at the end)")
    p.add_argument("--eval-freq", type=int, help="env steps between validation runs")
    p.add_argument("--validation-draws", type=int, default=len(VALIDATION_SEEDS),
                   help="train draws of the validation suite (its first N seeds, with Figs. "
                        f"11-14); fewer only for quick trials (default {len(VALIDATION_SEEDS)})")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--evaluate", default="", metavar="SUITE,...",
                   help="run the final model on these suites of the protocol (test, shift, "
                        "...) into OUT/evaluation.csv, episode by episode")
    p.add_argument("--trust-model", action="store_true",
                   help="let --resume unpickle what the file holds (only for files you trust: "
                        "a pickle can run code)")
    return p


def _add_residual_argument(p: argparse.ArgumentParser) -> None:
    """``--residual [BASE]`` of a training and of a sweep."""
    p.add_argument("--residual", nargs="?", const="fuzzy", default=False,
                   choices=RESIDUAL_CHOICES, metavar="BASE",
                   help="add the policy's action to a base scheduler's: fuzzy (the default "
                        "base), best_fixed (the stored constant) or best_fixed_per_preference "
                        "(a conditioned run)")


def _sweep_parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="hydro-train sweep", description="Multi-seed sweep.")
    p.add_argument("--algo", choices=ALGOS, default="ppo", help="the SB3 algorithm (default ppo)")
    p.add_argument("--config", help="agent config YAML (default configs/agents/<algo>.yaml)")
    p.add_argument("--scenario", default="train", help="built-in scenario name or YAML path")
    p.add_argument("--timesteps", type=int, help="env steps per seed (default: the config's)")
    p.add_argument("--n-envs", type=int, help="parallel actuators per run (default: the config's)")
    p.add_argument("--seeds", default="0,1,2", help="comma list of seeds")
    add_backend_arguments(p, jobs_default=2, jobs_help="parallel trainings")
    _add_residual_argument(p)
    p.add_argument("--eval-freq", type=int, help="env steps between validation runs")
    p.add_argument("--out", default="runs/sweep",
                   help="output folder: a run per seed and sweep.csv (default runs/sweep)")
    p.add_argument("--overwrite", action="store_true", help="replace an existing --out folder")
    return p


def _select_main(argv: list[str]) -> int:
    p = OneLineParser(
        prog="hydro-train select",
        description="Rank the checkpoints of hydro-train runs by the validation selection "
                    "(the rule of best_model.zip) and name the pick.")
    p.add_argument("runs", nargs="+", help="hydro-train output folders")
    a = p.parse_args(argv)
    rows = select(a.runs)
    print("| rank | run | steps | validation cost | / best_fixed | figures a constant dominates |")
    print("|---|---|---|---|---|---|")
    for r in sorted(rows, key=lambda r: (r["run"], r["steps"])):
        figs = r["figures_dominated"]
        mark = " **(pick)**" if r["rank"] == 1 else (" (best of run)" if r["best_of_run"] else "")
        print(f"| {r['rank']}{mark} | {r['run']} | {r['steps']} | {r['total_cost']:.3f} | "
              f"{r['total_cost'] / r['best_fixed_cost']:.3f} | "
              f"{'not checked' if figs is None else (', '.join(figs) or 'none')} |")
    print(f"pick: {rows[0]['checkpoint']} ({SELECTED_ON})")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``hydro-train``."""
    argv = list(sys.argv[1:] if argv is None else argv)
    command = "hydro-train " + " ".join(shlex.quote(a) for a in argv)
    try:
        if argv and argv[0] == "select":
            return _select_main(argv[1:])
        if argv and argv[0] == "sweep":
            a = _sweep_parser().parse_args(argv[1:])
            try:
                seeds = [int(s) for s in a.seeds.split(",") if s.strip()]
            except ValueError:
                raise ValueError(f"--seeds must be a comma list of integers, got {a.seeds!r}") from None
            rows = sweep(a.algo, seeds, a.out, jobs=a.jobs, backend=a.backend, address=a.address,
                         overwrite=a.overwrite, config=a.config, scenario=a.scenario,
                         timesteps=a.timesteps, n_envs=a.n_envs, residual=a.residual,
                         eval_freq=a.eval_freq, command=command)
            print("| seed | validation cost | velocity_rmse_mm_s | force_violation_rms_kN | steps/s |")
            print("|---|---|---|---|---|")
            for r in rows:
                print(f"| {r['seed']} | {r['total_cost']:.3f} | {r['velocity_rmse_mm_s']:.3f} | "
                      f"{r['force_violation_rms_kN']:.3f} | {r['steps_per_s']:,.0f} |")
            costs = [r["total_cost"] for r in rows]
            print(f"mean validation cost over {len(rows)} seeds: {np.mean(costs):.3f} "
                  f"(std {np.std(costs):.3f}); table in {Path(a.out) / 'sweep.csv'}")
            return 0
        a = _train_parser().parse_args(argv)
        if not 0 <= a.validation_draws <= len(VALIDATION_SEEDS):
            raise ValueError(f"--validation-draws must be in 0..{len(VALIDATION_SEEDS)}, "
                             f"got {a.validation_draws}")
        options = RunOptions(eval_freq=a.eval_freq, overwrite=a.overwrite,
                             progress_bar=not a.no_progress, command=command,
                             trust_model=a.trust_model,
                             validation_train_seeds=list(VALIDATION_SEEDS)[:a.validation_draws],
                             evaluate=tuple(n for n in a.evaluate.split(",") if n))
        train(a.algo, a.config, a.scenario, a.timesteps, a.seed, a.n_envs, a.out, a.residual,
              a.resume, options)
        return 0
    except KeyboardInterrupt as exc:
        from hydro_env.benchmark.outdir import report_interrupt

        return report_interrupt("hydro-train", exc, getattr(
            exc, "hydro_note", "the output folder is as it was before this run"))
    except (ValueError, FileNotFoundError, FileExistsError, OutputError) as exc:
        print(f"hydro-train: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 2
    except TaskFailed as exc:  # a sweep's training that failed on both of its tries (Ray)
        print(f"hydro-train: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 1
    except OSError as exc:  # a full disk, a folder that vanished ...
        from hydro_env.benchmark.outdir import os_error_line

        # a write that failed names no file (ENOSPC, EFBIG): name the run's folder
        where = "" if getattr(exc, "filename", None) else f" (writing into {_out_of(argv)})"
        print(f"hydro-train: {os_error_line(exc)}{where}", file=sys.stderr)
        return 2


def _out_of(argv: list[str]) -> str:
    """The output folder a command line names (its --out, else the default's form)."""
    for i, word in enumerate(argv):
        if word == "--out" and i + 1 < len(argv):
            return argv[i + 1]
        if word.startswith("--out="):
            return word.split("=", 1)[1]
    return "the run's folder (runs/<algo>_s<seed> by default)"


def cli() -> None:
    """Console entry point: :func:`main`, exiting at once after Ctrl-C or SIGTERM."""
    from hydro_env.benchmark.command import run_command

    run_command(main, "hydro-train")


if __name__ == "__main__":
    cli()
