"""Learned schedulers: the validation set, ``LearnedScheduler``, ``load_scheduler`` and the shipped
models (their files: :mod:`hydro_env.agents.model_files`; the training wrappers:
:mod:`hydro_env.agents.wrappers`).

A trained scheduler is an SB3 model ``<name>.zip`` plus a sidecar ``<name>.yaml``
that records how it was made (command, config, seed, steps, wall time), whether
it is residual (its action is added to the fuzzy scheduler's), and the
``VecNormalize`` observation statistics it was trained with. The model normalizes its
own input with those statistics (:mod:`hydro_env.agents.normalizing`), so a plain SB3
``PPO.load`` acts right on raw observations; ``load_scheduler`` returns a policy with the
baselines' ``predict`` shape that also applies the residual mode.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.agents.model_files import (
    ALGOS,
    algorithm_class,
    checked_normalization,
    checked_residual_table,
    load_model,
    sidecar_path,
    trained_env_kwargs,
    zip_algorithm,
)
from hydro_env.agents.normalizing import policy_normalization
from hydro_env.agents.shipped import SHIPPED_MODELS, model_file
from hydro_env.agents.wrappers import residual_base, residual_name
from hydro_env.benchmark.protocol import PAPER_LOAD_FIGS, VALIDATION_SEEDS, validation_suite
from hydro_env.evaluation import suite_metrics
from hydro_env.policy import Policy
from hydro_env.yaml_files import read_yaml


def validation_metrics(policy: Policy | None, train_seeds: Sequence[int] = VALIDATION_SEEDS,
                       paper: Sequence[str] = PAPER_LOAD_FIGS,
                       **env_kwargs: Any) -> list[dict[str, float]]:
    """Episode metrics of ``policy`` on every episode of the ``validation`` suite
    (``hydro_env.benchmark.protocol.validation_suite``; paper figures first)."""
    return suite_metrics(policy, validation_suite(train_seeds, paper), **env_kwargs)


def dominated_figures(metrics: Sequence[dict[str, float]], paper: Sequence[str],
                      interface: dict[str, Any] | None = None) -> list[str] | None:
    """The paper figures of a validation run on which a constant dominates the scheduler.

    ``metrics`` are :func:`validation_metrics`' rows (the figures first, one episode each,
    at noise seed 0: the ``paper`` suite's episodes), ``paper`` the figures' names. A
    figure counts when a constant of the 11 x 25 grid is lower on both objectives (the
    normalized RMS velocity error and band violation) by more than
    ``hydro_env.benchmark.protocol.DOMINANCE_MARGIN`` (the
    stored front of the ``paper`` suite, ``configs/oracle_const_paper.yaml``). None when
    that front does not hold for the run's interface (another step or action range).
    """
    from hydro_env.baselines.oracle import ENV, front_objectives, load_front
    from hydro_env.benchmark.protocol import DOMINANCE_MARGIN, dominance_margins
    from hydro_env.metrics import objective_point

    interface = interface or {}
    if (float(interface.get("agent_dt", ENV["agent_dt"])) != ENV["agent_dt"]
            or interface.get("action_range", ENV["action_range"]) != ENV["action_range"]):
        return None
    front = load_front("paper")
    if front is None:
        return None
    out = []
    for fig, m in zip(paper, metrics, strict=False):
        grid = front["scenarios"].get(fig)
        if grid is None:
            return None
        others = front_objectives(grid)
        point = objective_point([m])
        if np.any(dominance_margins(point, others) > DOMINANCE_MARGIN):
            out.append(fig)
    return out


@dataclass
class LearnedScheduler:
    """An SB3 model as a scheduler: normalization and residual mode applied in ``predict``.

    ``env_kwargs`` are the interface it was trained with (:data:`INTERFACE_KWARGS`: its
    observation kind, action range and step); every evaluation runs it with them.
    ``in_policy``: the model's policy normalizes its own input (:class:`NormalizedObs`,
    every model this version saves) with ``obs_mean``/``obs_var``, so ``predict`` hands it
    the raw observation; otherwise (models saved before) ``predict`` normalizes first.
    ``residual``: False, or the base scheduler whose action the model's is added to
    (:data:`RESIDUAL_BASES`; True is ``"fuzzy"``), with ``residual_table`` the constant of
    ``best_fixed`` or the rows of ``best_fixed_per_preference`` (the sidecar's record).
    """

    model: Any
    obs_mean: np.ndarray | None = None
    obs_var: np.ndarray | None = None
    clip_obs: float = 10.0
    epsilon: float = 1e-8
    residual: bool | str = False
    meta: dict[str, Any] | None = None
    env_kwargs: dict[str, Any] | None = None
    in_policy: bool = False
    residual_table: list[dict[str, Any]] | None = None

    def __post_init__(self) -> None:
        self._base = residual_base(self.residual, self.residual_table,
                                   str((self.env_kwargs or {}).get("action_range", "wide")))

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        """The observation as the network's layers saw it in training (VecNormalize's)."""
        if self.obs_mean is None or self.obs_var is None:
            return obs
        z = (obs - self.obs_mean) / np.sqrt(self.obs_var + self.epsilon)
        return np.clip(z, -self.clip_obs, self.clip_obs).astype(np.float32)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """SB3-style ``predict`` on one observation (n_obs,) or a batch (n, n_obs)."""
        obs = np.asarray(observation, dtype=np.float32)
        action, state = self.model.predict(obs if self.in_policy else self.normalize(obs),
                                           state=state,
                                           episode_start=episode_start,
                                           deterministic=deterministic)
        if self._base is not None:
            base, _ = self._base.predict(obs)
            action = np.clip(action + base, -1.0, 1.0)
        return np.asarray(action, dtype=np.float32), state


def load_scheduler(path: str | Path, device: str = "cpu", trust: bool = False
                   ) -> LearnedScheduler:
    """Load a trained scheduler (``.zip`` with its ``.yaml`` sidecar) as a policy.

    Nothing in the file is executed (:func:`load_model`) unless ``trust``.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no model at {path}")
    side = sidecar_path(path)
    if not side.is_file():  # without it the model would run without its normalization
        raise FileNotFoundError(f"{path}: its sidecar {side.name} is missing; hydro-train writes "
                                "one beside every model (normalization statistics, residual mode)")
    meta = read_yaml(side)
    if not isinstance(meta, dict):
        raise ValueError(f"{side}: expected a mapping")
    algo = meta.get("algo", "ppo")
    if not isinstance(algo, str) or algo.lower() not in ALGOS:
        raise ValueError(f"{side}: algo must be one of {list(ALGOS)}, got {algo!r}")
    saved_by = zip_algorithm(path)
    if saved_by is not None and algorithm_class(saved_by) is not algorithm_class(algo.lower()):
        raise ValueError(f"{side}: says algo {algo}, but {path.name} was saved by {saved_by}")
    env_kwargs = trained_env_kwargs(meta, side)
    residual = meta.get("residual", False)
    kwargs: dict[str, Any] = {"residual": residual, "meta": meta, "env_kwargs": env_kwargs}
    base = residual_name(residual, side)
    if base in ("best_fixed", "best_fixed_per_preference"):
        kwargs["residual_table"] = checked_residual_table(meta.get("residual_table"), env_kwargs,
                                                          side, base)
    norm = meta.get("normalization")
    if norm:
        kwargs.update(checked_normalization(norm, env_kwargs["observation"], side))
    model = load_model(path, algo.lower(), device=device, trust=trust,
                       observation=env_kwargs["observation"])
    own = policy_normalization(model)
    if own is not None:  # the policy normalizes its input: it must be the sidecar's record
        mine = checked_normalization(own, env_kwargs["observation"], path)
        if not norm or any(not np.array_equal(mine[k], kwargs[k]) for k in mine):
            raise ValueError(f"{path}: the model normalizes its input with statistics that "
                             f"differ from those its sidecar {side.name} records")
        kwargs["in_policy"] = True
    return LearnedScheduler(model, **kwargs)


#: The shipped schedulers' aliases (``hydro_env.agents.shipped.SHIPPED_MODELS``).
SHIPPED = SHIPPED_MODELS


def load_learned(path: str | Path) -> Any:
    """The learned scheduler of a file: an SB3 ``.zip`` with its sidecar
    (:func:`load_scheduler`), or a cost-to-go network's ``.pt``
    (:func:`hydro_env.agents.amortized.load`); both have ``predict`` and ``env_kwargs``."""
    if Path(path).suffix == ".pt":
        from .amortized import load  # torch's modules: loaded where a network is

        return load(path)
    return load_scheduler(path)


def shipped_model_path(name: str = "ppo") -> Path:
    """The file of a shipped scheduler, by alias (:data:`SHIPPED`), installed or in a checkout."""
    if name not in SHIPPED:
        raise ValueError(f"no shipped scheduler {name!r}; the shipped ones are {sorted(SHIPPED)}")
    return model_file(name)


@dataclass
class AtPreference:
    """A scheduler conditioned on the preference, held at one preference lambda.

    ``predict`` takes the observation of the environment without the preference (the
    ``instant`` or ``history`` kind the scheduler's ``"+preference"`` kind extends, e.g.
    ``HydroImpedance-v2``'s default) and appends lambda; an observation that already ends in
    the preference must show this lambda. So a deployed scheduler runs at the operator's
    preference on the plain observation.
    """

    scheduler: LearnedScheduler
    preference: float

    def __post_init__(self) -> None:
        from hydro_env.config import is_preference
        from hydro_env.features import OBSERVATIONS

        kind = str((self.scheduler.env_kwargs or {}).get("observation", "instant"))
        if not kind.endswith("+preference"):
            raise ValueError(f"a preference needs a scheduler conditioned on it (a "
                             f"'+preference' observation); this one observes {kind!r}")
        if not is_preference(self.preference):
            raise ValueError(f"preference must be a number in [0, 1], got {self.preference!r}")
        self.preference = float(self.preference)
        self.n_obs = len(OBSERVATIONS[kind])

    @property
    def env_kwargs(self) -> dict[str, Any]:
        """The scheduler's interface at this preference (its episodes' weights too)."""
        return {**(self.scheduler.env_kwargs or {}), "preference": self.preference}

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The scheduler's action at this preference, on one observation or a batch."""
        obs = np.asarray(observation, dtype=np.float32)
        if obs.shape[-1] == self.n_obs - 1:
            preference = np.full(obs.shape[:-1] + (1,), self.preference, dtype=np.float32)
            obs = np.concatenate([obs, preference], axis=-1)
        elif obs.shape[-1] == self.n_obs:
            if not np.allclose(obs[..., -1], self.preference, atol=1e-6):
                raise ValueError(f"the observation shows the preference {obs[..., -1].ravel()[0]:g}"
                                 f", not this scheduler's {self.preference:g}")
        else:
            raise ValueError(f"expected observations of {self.n_obs - 1} entries (or "
                             f"{self.n_obs} ending in the preference), got shape {obs.shape}")
        return self.scheduler.predict(obs, state, episode_start, deterministic)


def load_shipped(name: str = "ppo", device: str = "cpu", preference: float | None = None
                 ) -> LearnedScheduler | AtPreference:
    """A shipped scheduler as a policy: ``load_scheduler(shipped_model_path(name))``; with a
    ``preference``, a conditioned one (``ppo_preference``) held at that lambda
    (:class:`AtPreference`: it takes the plain observation).

    >>> from hydro_env.agents import load_shipped
    >>> policy = load_shipped("ppo")
    >>> action, _ = policy.predict(obs, deterministic=True)
    >>> force_first = load_shipped("ppo_preference", preference=0.9)
    """
    sched = load_scheduler(shipped_model_path(name), device=device)
    return sched if preference is None else AtPreference(sched, preference)
