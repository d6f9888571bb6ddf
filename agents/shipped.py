"""The shipped schedulers: their aliases and the folder that holds them.

Installed as ``hydro_env.agents.shipped``; without torch (the policy registry and
``hydro-bench`` resolve aliases through it before loading anything).
"""

from __future__ import annotations

from pathlib import Path

__all__ = ["SHIPPED_MODELS", "model_file", "models_dir"]

#: The shipped schedulers: alias -> model file in :func:`models_dir` (each with its ``.yaml``
#: sidecar; the model normalizes its own input), e.g. ``hydro-bench --policies ppo``.
#: ``mpc_imitation`` is a network that acts as the receding-horizon ``mpc`` does (behaviour
#: cloning, then DAgger: ``hydro_env.agents.imitate``), conditioned on the preference lambda
#: (its observation ends in it; ``load_shipped("mpc_imitation", preference=...)``); it is
#: shipped for comparison, below the strongest baselines at lambda = 0.5 (docs/tools.md).
#: ``ppo`` (the default everywhere) trades at the default weights; ``ppo_preference`` is
#: PPO conditioned on lambda.
SHIPPED_MODELS = {"mpc_imitation": "mpc_imitation_scheduler.zip", "ppo": "ppo_scheduler.zip",
                  "ppo_preference": "ppo_preference_scheduler.zip"}


def models_dir() -> Path:
    """Return the folder holding the shipped scheduler models and their sidecars.

    In a source checkout this is the top-level ``models/``; in an installed
    (non-editable) package it is ``hydro_env/models`` (see ``pyproject.toml``).
    :func:`model_file` resolves a model's alias in it.
    """
    # this package is ``agents/`` of the checkout or ``hydro_env/agents`` installed
    candidate = Path(__file__).resolve().parent.parent / "models"
    if candidate.is_dir() and any(candidate.glob("*.zip")):
        return candidate
    raise FileNotFoundError(f"cannot find the shipped models at {candidate}")


def model_file(name_or_path: str | Path) -> Path:
    """A shipped scheduler's file by its alias (:data:`SHIPPED_MODELS`), or the path as given."""
    if str(name_or_path) in SHIPPED_MODELS:
        return models_dir() / SHIPPED_MODELS[str(name_or_path)]
    return Path(name_or_path)
