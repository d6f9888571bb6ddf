"""The two interfaces a scheduler can implement.

- :class:`Policy`: stable-baselines3's ``predict`` shape, on a batch of observations.
  SB3 models, ``hydro_env.agents.LearnedScheduler`` and every ``baselines`` class have it, so one
  evaluation loop (:func:`hydro_env.evaluation.episode_metrics_batch`) serves them all.
- :class:`InLoopTable`: an object whose ``in_loop_table()`` returns its Mamdani table as a flat array
  (the layout of :mod:`hydro_env._fuzzy`), which the compiled loop evaluates at every
  1 ms tick (``in_loop_table=`` of the environments, or a schedule of
  :func:`hydro_env.run_scenario`). ``hydro_env.baselines.FuzzyScheduler`` has both.

Both are ``runtime_checkable``: ``isinstance(x, Policy)`` tests for the method.
"""

from __future__ import annotations

from typing import Any, Protocol, runtime_checkable

import numpy as np


@runtime_checkable
class Policy(Protocol):
    """SB3's policy shape: actions in [-1, 1]^2 for a batch of observations."""

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """Return ``(actions, state)`` for ``observation`` of shape (n, 13) or (13,)."""
        ...


@runtime_checkable
class InLoopTable(Protocol):
    """A fuzzy table the compiled loop evaluates at every control tick."""

    def in_loop_table(self) -> np.ndarray:
        """The table as a flat float64 array (layout of :mod:`hydro_env._fuzzy`)."""
        ...
