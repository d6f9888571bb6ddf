"""A stable-baselines3 ``VecEnv`` on the batched core: ``make_sb3_vec_env(n_envs, ...)``."""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.utils import seeding
from stable_baselines3.common.vec_env.base_vec_env import VecEnv, VecEnvIndices, VecEnvStepReturn

from ._layout import R
from .batch import BatchCore
from .config import ConfigLike
from .env import action_space, observation_space


class HydroImpedanceSB3VecEnv(VecEnv):
    """``n_envs`` actuators in one compiled call, with SB3's ``VecEnv`` semantics.

    Episodes reset in the same step that ends them: the returned observation is
    the new episode's, the final one is in ``infos[i]["terminal_observation"]``,
    ``infos[i]["TimeLimit.truncated"]`` marks time-limit ends, and
    ``infos[i]["metrics"]`` holds the episode metrics of the ended episode, and
    ``infos[i]["episode"]`` its return, length and wall time (``{"r", "l", "t"}``, as SB3's
    ``Monitor`` and ``VecMonitor`` write them), so that SB3 logs ``ep_rew_mean`` and
    ``ep_len_mean`` and ``evaluate_policy`` counts whole episodes: ``env_is_wrapped(Monitor)``
    is True, the statistics being recorded here. ``seed(s)`` seeds environment i with s + i
    at the next ``reset()``, exactly as a single :class:`~hydro_env.env.HydroImpedanceEnv`
    reset with that seed.

    Takes the keyword arguments of :class:`~hydro_env.env.HydroImpedanceEnv`
    (without ``render_mode``).
    """

    def __init__(self, n_envs: int = 1, *, config: ConfigLike = None,
                 render_mode: str | None = None, **overrides: Any) -> None:
        if render_mode is not None:
            raise ValueError("HydroImpedanceSB3VecEnv does not render; use HydroImpedanceEnv")
        self.core = BatchCore(n_envs, config=config, **overrides)
        self.config = self.core.config
        self.render_mode = None
        super().__init__(self.core.num_envs, observation_space(self.core.observation),
                         action_space())
        self._actions = np.zeros((self.num_envs, 2))
        self._all = np.ones(self.num_envs, dtype=bool)
        self._started = False
        # Monitor's episode statistics: return and length so far, and the start time
        self._returns = np.zeros(self.num_envs)
        self._lengths = np.zeros(self.num_envs, dtype=np.int64)
        self._t_start = time.time()

    # ------------------------------------------------------------------ VecEnv API

    def reset(self) -> np.ndarray:
        for i in range(self.num_envs):
            rng, _ = seeding.np_random(self._seeds[i])
            self.core.reset_env(i, rng)
        self._reset_seeds()
        self._reset_options()
        self._started = True
        self._returns[:] = 0.0
        self._lengths[:] = 0
        return self.core.observe()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = self.core.check_actions(actions)

    def step_wait(self) -> VecEnvStepReturn:
        if not self._started:
            raise RuntimeError("call reset() before step()")
        core = self.core
        core.step(self._actions, self._all)
        obs = core.observe()
        rewards = core.RES[:, R.reward].astype(np.float32)
        terminated = core.terminated()
        truncated = core.truncated()
        dones = terminated | truncated
        infos = core.step_infos()
        self._returns += rewards
        self._lengths += 1
        for i in np.flatnonzero(dones):
            info = infos[i]
            info["terminal_observation"] = obs[i].copy()
            info["TimeLimit.truncated"] = bool(truncated[i])
            info["metrics"] = core.metrics(int(i))
            info["episode"] = {"r": float(self._returns[i]), "l": int(self._lengths[i]),
                               "t": round(time.time() - self._t_start, 6)}
            self._returns[i], self._lengths[i] = 0.0, 0
            obs[i] = core.reset_env(int(i), core.rng(int(i)))
        return obs, rewards, dones, infos

    def close(self) -> None:
        return None

    def get_attr(self, attr_name: str, indices: VecEnvIndices = None) -> list[Any]:
        if attr_name == "render_mode":
            return [None for _ in self._get_indices(indices)]
        if attr_name in ("observation_space", "action_space"):
            return [getattr(self, attr_name) for _ in self._get_indices(indices)]
        if attr_name == "scenario":
            return [self.core.scenarios[i] for i in self._get_indices(indices)]
        if hasattr(self.core, attr_name):
            return [getattr(self.core, attr_name) for _ in self._get_indices(indices)]
        raise AttributeError(f"HydroImpedanceSB3VecEnv has no attribute {attr_name!r}")

    def set_attr(self, attr_name: str, value: Any, indices: VecEnvIndices = None) -> None:
        raise AttributeError(f"cannot set {attr_name!r}: the batched core is configured at "
                             "construction; make a new HydroImpedanceSB3VecEnv instead")

    def env_method(self, method_name: str, *method_args: Any, indices: VecEnvIndices = None,
                   **method_kwargs: Any) -> list[Any]:
        raise AttributeError(f"HydroImpedanceSB3VecEnv has no per-env method {method_name!r}")

    def env_is_wrapped(self, wrapper_class: type[gym.Wrapper],
                       indices: VecEnvIndices = None) -> list[bool]:
        from stable_baselines3.common.monitor import Monitor

        # each environment records Monitor's episode statistics itself (infos["episode"])
        wrapped = isinstance(wrapper_class, type) and issubclass(wrapper_class, Monitor)
        return [wrapped for _ in self._get_indices(indices)]

    def get_images(self) -> Sequence[np.ndarray | None]:
        return [None for _ in range(self.num_envs)]

    def _get_indices(self, indices: VecEnvIndices) -> Iterable[int]:
        if indices is None:
            return range(self.num_envs)
        if isinstance(indices, int):
            return [indices]
        return indices


def make_sb3_vec_env(n_envs: int = 1, seed: int | None = None, *,
                     config: ConfigLike = None, **overrides: Any) -> HydroImpedanceSB3VecEnv:
    """An SB3 ``VecEnv`` of ``n_envs`` actuators on the batched compiled core.

    Args:
        n_envs: number of environments.
        seed: if given, environment i is seeded with seed + i at the first reset.
        config: the environment's :class:`~hydro_env.config.EnvConfig` (default: the
            registered defaults).
        **overrides: fields of the config to replace, the keyword arguments of
            :class:`~hydro_env.env.HydroImpedanceEnv` (``scenario``, ``agent_dt`` ...).

    Example:
        >>> from stable_baselines3 import PPO
        >>> venv = make_sb3_vec_env(16, seed=0)
        >>> model = PPO("MlpPolicy", venv).learn(10_000)  # doctest: +SKIP
    """
    venv = HydroImpedanceSB3VecEnv(n_envs, config=config, **overrides)
    if seed is not None:
        venv.seed(seed)
    return venv
