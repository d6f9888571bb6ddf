"""Observation normalization inside the policy: a plain SB3 ``load`` of a saved scheduler
gives the right actions on the environment's raw observations.

hydro-train normalizes observations with SB3's ``VecNormalize`` while it trains (running
statistics, outside the network). Every model it saves records the statistics of that
moment in the model's own ``policy_kwargs``, as the policy's features extractor
:class:`NormalizedObs`. ``PPO.load(path)`` (or SAC's, TD3's) then builds a policy that applies

    z = clip((obs - obs_mean) / sqrt(obs_var + epsilon), -clip_obs, clip_obs)

itself, in float64 as ``VecNormalize`` does and then cast to float32, before the trained
network. The extractor has no weights (its statistics are constructor arguments, not
parameters), so a saved file's parameters are exactly those of the network trained with
SB3's ``FlattenExtractor``, which has none either.

A resumed run turns the extractors off (:func:`set_normalizing`): ``VecNormalize`` goes on
normalizing, with the statistics it continues from.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from typing import Any

import gymnasium as gym
import numpy as np

from hydro_env._startup import deferred_sigint

with deferred_sigint():  # torch's import must not be cut by a Ctrl-C (hydro_env._startup)
    import torch
    from stable_baselines3.common.preprocessing import get_flattened_obs_dim
    from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

__all__ = ["CLASS_TEXT", "STAT_KEYS", "NormalizedObs", "checked_statistics", "normalization_of",
           "policy_normalization", "saved_with", "set_normalizing", "vecnormalize_statistics",
           "with_normalization"]

#: The keys of a normalization record (a sidecar's ``normalization``, the extractor's arguments).
STAT_KEYS = ("obs_mean", "obs_var", "clip_obs", "epsilon")


def checked_statistics(norm: Any, n: int, where: str, entries: str = "the observation's entries"
                       ) -> dict[str, Any]:
    """A normalization record (:data:`STAT_KEYS`) checked, as float64 arrays and floats, or
    ``ValueError`` naming ``where``: ``n`` finite means and variances (``entries`` says
    which), variances >= 0, ``clip_obs`` and ``epsilon`` positive."""
    if not isinstance(norm, Mapping) or not set(STAT_KEYS) <= set(norm):
        raise ValueError(f"{where}: normalization must hold obs_mean, obs_var, clip_obs and "
                         "epsilon")
    out: dict[str, Any] = {}
    for key in ("obs_mean", "obs_var"):
        try:
            v = np.asarray(norm[key], dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"{where}: normalization.{key} must be a list of numbers") from None
        if v.shape != (n,) or not np.all(np.isfinite(v)):
            raise ValueError(f"{where}: normalization.{key} must be {n} finite numbers "
                             f"({entries}), got shape {v.shape}")
        out[key] = v
    if np.any(out["obs_var"] < 0):
        raise ValueError(f"{where}: normalization.obs_var must be >= 0")
    for key in ("clip_obs", "epsilon"):
        v = norm[key]
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (
                np.isfinite(v) and v > 0):
            raise ValueError(f"{where}: normalization.{key} must be a positive number, got {v!r}")
        out[key] = float(v)
    return out


class NormalizedObs(BaseFeaturesExtractor):
    """A features extractor that normalizes a flat ``Box`` observation with fixed statistics.

    ``forward`` is ``clip((obs - obs_mean) / sqrt(obs_var + epsilon), -clip_obs, clip_obs)``
    computed in float64 and returned as float32: bit for bit what
    ``VecNormalize.normalize_obs`` gives (followed by SB3's float32 cast). While
    ``active`` is False (a resumed training run, where ``VecNormalize`` normalizes) it
    only flattens, as SB3's ``FlattenExtractor``.

    Args:
        observation_space: the env's observation space (a flat ``Box``).
        obs_mean: one mean per observation entry (``VecNormalize.obs_rms.mean``).
        obs_var: one variance per entry, each >= 0 (``obs_rms.var``).
        clip_obs: the bound of the normalized observation (``VecNormalize.clip_obs``).
        epsilon: added to the variance (``VecNormalize.epsilon``).
    """

    def __init__(self, observation_space: gym.Space, obs_mean: Any, obs_var: Any,
                 clip_obs: float = 10.0, epsilon: float = 1e-8) -> None:
        n = get_flattened_obs_dim(observation_space)
        super().__init__(observation_space, n)
        stats = checked_statistics({"obs_mean": obs_mean, "obs_var": obs_var,
                                    "clip_obs": clip_obs, "epsilon": epsilon}, n, "NormalizedObs")
        mean, var = stats["obs_mean"], stats["obs_var"]
        self.clip_obs, self.epsilon = stats["clip_obs"], stats["epsilon"]
        self.active = True
        # buffers follow the policy's device; not persistent: the statistics are arguments
        self.obs_mean: torch.Tensor
        self.obs_scale: torch.Tensor
        self.register_buffer("obs_mean", torch.from_numpy(mean), persistent=False)
        self.register_buffer("obs_scale", torch.from_numpy(np.sqrt(var + self.epsilon)),
                             persistent=False)

    def forward(self, observations: torch.Tensor) -> torch.Tensor:
        x = torch.flatten(observations, start_dim=1)
        if not self.active:
            return x
        z = (x.double() - self.obs_mean) / self.obs_scale
        return torch.clamp(z, -self.clip_obs, self.clip_obs).float()


def vecnormalize_statistics(vecnorm: Any | None) -> dict[str, Any] | None:
    """The observation statistics of a ``VecNormalize`` as a normalization record (plain
    floats: a sidecar's ``normalization``, :class:`NormalizedObs`'s arguments), or None
    without one or when it does not normalize observations."""
    if vecnorm is None or not getattr(vecnorm, "norm_obs", False):
        return None
    return {"obs_mean": vecnorm.obs_rms.mean.astype(float).tolist(),
            "obs_var": vecnorm.obs_rms.var.astype(float).tolist(),
            "clip_obs": float(vecnorm.clip_obs), "epsilon": float(vecnorm.epsilon)}


def _own_kwargs(policy_kwargs: Mapping[str, Any] | None) -> dict[str, Any]:
    """``policy_kwargs`` without a :class:`NormalizedObs` extractor."""
    out = dict(policy_kwargs or {})
    if out.get("features_extractor_class") is NormalizedObs:
        out.pop("features_extractor_class")
        out.pop("features_extractor_kwargs", None)
    return out


def with_normalization(policy_kwargs: Mapping[str, Any] | None,
                       stats: Mapping[str, Any] | None) -> dict[str, Any]:
    """``policy_kwargs`` with the extractor :class:`NormalizedObs` of ``stats`` (without any
    with ``stats`` None)."""
    out = _own_kwargs(policy_kwargs)
    if stats is not None:
        out["features_extractor_class"] = NormalizedObs
        out["features_extractor_kwargs"] = {k: stats[k] for k in STAT_KEYS}
    return out


@contextmanager
def saved_with(model: Any, stats: Mapping[str, Any] | None) -> Iterator[None]:
    """While inside, ``model.save`` records :class:`NormalizedObs` with ``stats`` as the
    policy's extractor (none with ``stats`` None); the model in memory is not changed."""
    original = model.policy_kwargs
    model.policy_kwargs = with_normalization(original, stats)
    try:
        yield
    finally:
        model.policy_kwargs = original


def normalization_of(policy_kwargs: Mapping[str, Any] | None) -> dict[str, Any] | None:
    """The statistics of the :class:`NormalizedObs` in ``policy_kwargs`` (None without one)."""
    kwargs = dict(policy_kwargs or {})
    if kwargs.get("features_extractor_class") is not NormalizedObs:
        return None
    return dict(kwargs["features_extractor_kwargs"])


def policy_normalization(model: Any) -> dict[str, Any] | None:
    """The statistics a loaded model's policy normalizes its input with (None: it takes
    observations as they come)."""
    return normalization_of(getattr(model, "policy_kwargs", None))


def set_normalizing(policy: torch.nn.Module, active: bool) -> int:
    """Turn every :class:`NormalizedObs` of ``policy`` on or off; returns how many it has."""
    found = [m for m in policy.modules() if isinstance(m, NormalizedObs)]
    for m in found:
        m.active = active
    return len(found)


#: How SB3 writes the class in a saved model's JSON (``str`` of the class).
CLASS_TEXT = str(NormalizedObs)
