"""The training-side ``VecEnv`` wrappers of learned schedulers: the residual mode (the
policy's action added to a base scheduler's, :class:`ResidualVecEnv`) and the
per-preference reward scale (:class:`PreferenceRewardScale`)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env._startup import deferred_sigint

# torch's pybind11 code aborts on a Ctrl-C raised inside its import: deferred until it is in
with deferred_sigint():
    from stable_baselines3.common.running_mean_std import RunningMeanStd
    from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper

from hydro_env.baselines import FuzzyScheduler
from hydro_env.policy import Policy


def obs_statistics(vecnorm: Any) -> RunningMeanStd:
    """The observation statistics of a ``VecNormalize`` over the env's flat ``Box``
    observation (SB3 types them as a dict too, for dict observations)."""
    rms = vecnorm.obs_rms
    if not isinstance(rms, RunningMeanStd):
        raise TypeError("expected the statistics of a flat Box observation, got a dict")
    return rms


#: The schedulers a residual policy can act on top of (its action is added to theirs):
#: the paper's fuzzy table, or for a conditioned policy (a ``"+preference"`` observation)
#: ``best_fixed`` of the preference its observation shows (the nearest of the set;
#: :class:`hydro_env.baselines.preferences.PreferenceTable`).
RESIDUAL_BASES = ("fuzzy", "best_fixed", "best_fixed_per_preference")


def residual_name(residual: Any, where: str | Path = "residual") -> str | None:
    """The base of a residual mode: None (not residual), or one of :data:`RESIDUAL_BASES`
    (``True`` is ``"fuzzy"``, as sidecars wrote it before the choice existed)."""
    if residual is False:
        return None
    if residual is True:
        return "fuzzy"
    if isinstance(residual, str) and residual in RESIDUAL_BASES:
        return residual
    raise ValueError(f"{where}: residual must be true or false, or a base "
                     f"({', '.join(RESIDUAL_BASES)}), got {residual!r}")


def residual_base(residual: Any, table: Sequence[dict[str, Any]] | None = None,
                  action_range: str = "wide") -> Policy | None:
    """The scheduler a residual policy acts on top of, or None. ``table``: the
    ``{"preference", "m_c", "b_c"}`` rows of ``best_fixed_per_preference``, or the one
    ``{"m_c", "b_c"}`` row of ``best_fixed`` (a sidecar records them; default the stored
    tuning results)."""
    name = residual_name(residual)
    if name is None:
        return None
    if name == "fuzzy":
        return FuzzyScheduler()
    if name == "best_fixed":
        from hydro_env.baselines import FixedImpedance, load_best_fixed

        if table is None:
            return load_best_fixed(action_range=action_range)
        (row,) = table
        return FixedImpedance(row["m_c"], row["b_c"], action_range=action_range)
    from hydro_env.baselines.preferences import PreferenceTable, best_fixed_rows

    return PreferenceTable(list(table) if table is not None else best_fixed_rows(), action_range)


class ResidualVecEnv(VecEnvWrapper):
    """The policy's action is added to a base scheduler's (the fuzzy one unless given),
    then clipped to [-1, 1].

    Wraps the raw (unnormalized) environment, so the base scheduler sees the true
    observation; ``VecNormalize`` goes outside it.
    """

    def __init__(self, venv: VecEnv, base: Policy | None = None) -> None:
        super().__init__(venv)
        self.base: Policy = base if base is not None else FuzzyScheduler()
        self._obs: np.ndarray | None = None

    def reset(self) -> np.ndarray:
        obs = np.asarray(self.venv.reset())  # a flat Box observation
        self._obs = obs
        return obs

    def step_async(self, actions: np.ndarray) -> None:
        if self._obs is None:
            raise RuntimeError("call reset() before step_async()")
        base, _ = self.base.predict(self._obs)
        self.venv.step_async(np.clip(np.asarray(actions) + base, -1.0, 1.0))

    def step_wait(self) -> Any:
        obs, rewards, dones, infos = self.venv.step_wait()
        self._obs = np.asarray(obs)
        return obs, rewards, dones, infos


#: The training-side reward scales (an agent config's ``reward_scale``): ``none``, or
#: ``best_fixed_per_preference``, which divides a conditioned episode's rewards by what
#: best_fixed of its preference costs on the tuning draws (:class:`PreferenceRewardScale`).
REWARD_SCALES = ("none", "best_fixed_per_preference")


class PreferenceRewardScale(VecEnvWrapper):
    """Divides each episode's rewards by a scale of its preference lambda: the per-episode
    cost of ``best_fixed`` at lambda (``rows``: the tuning table's ``best_fixed``, linearly
    interpolated between its preferences and held at its ends).

    A conditioned environment's cost ranges over a factor of four across the preference set
    (best_fixed's: 1.27 at lambda = 0.1, 5.43 at 0.5, on the tuning draws), so with one return
    normalization the mid preferences' advantages drown out the force-first and
    velocity-first ones. A positive factor per episode changes no episode's optimal
    policy; it only weighs the preferences equally in the gradient. Training only: the
    validation and every evaluation use the environment's own cost.

    Wraps the raw environment of a ``"+preference"`` observation (the last entry is
    lambda), inside ``VecNormalize``; each environment's lambda is read from its first
    observation, so the reward of an episode's last step is scaled by that episode's.
    """

    def __init__(self, venv: VecEnv, rows: Sequence[dict[str, Any]]) -> None:
        super().__init__(venv)
        pts = sorted((float(r["preference"]), float(r["total_cost"])) for r in rows)
        if len(pts) < 1 or any(not (c > 0 and np.isfinite(c)) for _, c in pts):
            raise ValueError(f"PreferenceRewardScale needs rows with a positive total_cost, "
                             f"got {[c for _, c in pts]}")
        self.preferences = np.array([p for p, _ in pts])
        self.costs = np.array([c for _, c in pts])
        self._scale = np.ones(self.num_envs)

    def scale_of(self, preference: np.ndarray) -> np.ndarray:
        """The reward divisor at each of ``preference``."""
        return np.interp(np.asarray(preference, dtype=float), self.preferences, self.costs)

    def reset(self) -> np.ndarray:
        obs = np.asarray(self.venv.reset())
        self._scale = self.scale_of(obs[:, -1])
        return obs

    def step_wait(self) -> Any:
        obs, rewards, dones, infos = self.venv.step_wait()
        rewards = np.asarray(rewards) / self._scale
        ended = np.flatnonzero(dones)
        if ended.size:  # a new episode, with its own preference, starts there
            self._scale[ended] = self.scale_of(np.asarray(obs)[ended, -1])
        return obs, rewards, dones, infos
