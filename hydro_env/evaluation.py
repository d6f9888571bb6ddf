"""One evaluation loop for every scheduler: baselines and SB3 models alike.

A *policy* is anything with SB3's ``predict(observation, state, episode_start,
deterministic) -> (action, state)`` working on a batch of observations: an SB3
model, ``hydro_env.baselines.FuzzyScheduler``, ``hydro_env.baselines.FixedImpedance``...
:func:`episode_metrics_batch` runs one episode per seed, all seeds side by side
in the native vector env, and returns each episode's metrics.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from .env import HydroImpedanceVectorEnv
from .policy import Policy
from .randomize import ScenarioDistribution
from .scenario import Scenario

__all__ = ["Policy", "episode_metrics_batch", "suite_metrics"]


def episode_metrics_batch(policy: Policy | None,
                          scenario: str | Path | Scenario | ScenarioDistribution,
                          seeds: Sequence[int], *, elementwise: bool = False,
                          **env_kwargs: Any) -> list[dict[str, float]]:
    """Episode metrics of one episode per seed (environment i is reset with ``seeds[i]``).

    Args:
        policy: the scheduler; None sends zero actions (for ``impedance=False`` or an
            ``in_loop_table``, where the action is ignored).
        scenario: scenario name, path or object.
        seeds: one episode per seed, exactly as a single env reset with that seed.
        elementwise: the policy's action for environment i depends on environment i's
            observations alone (constants, tables, the baselines; not a torch network,
            whose float32 kernels differ with the batch). An episode that ends early is
            then left alone until the last one ends, instead of restarting and stepping
            on: the same metrics, with less work.
        **env_kwargs: further arguments of ``HydroImpedanceEnv``.
    """
    if len(seeds) == 0:
        raise ValueError("no seeds given")
    venv = HydroImpedanceVectorEnv(num_envs=len(seeds), scenario=scenario, **env_kwargs)
    bind = getattr(policy, "bind", None)
    if callable(bind):  # a scheduler that reads the simulator (baselines.mpc) gets its core
        bind(venv.core)
    obs, _ = venv.reset(seed=[int(s) for s in seeds])
    n = len(seeds)
    results: list[dict[str, float] | None] = [None] * n
    state = None
    starts = np.ones(n, dtype=bool)
    zeros = np.zeros((n, 2), dtype=np.float32)
    if elementwise:
        core = venv.core
        running = np.ones(n, dtype=bool)
        while running.any():
            if policy is None:
                actions = zeros
            else:
                actions, state = policy.predict(obs, state=state, episode_start=starts,
                                                deterministic=True)
            core.step(core.check_actions(np.asarray(actions, dtype=np.float32), running), running)
            starts = running & (core.terminated() | core.truncated())
            for i in np.flatnonzero(starts):
                results[i] = dict(core.metrics(int(i)))
            running &= ~starts
            obs = core.observe()
        return results  # type: ignore[return-value]
    while any(r is None for r in results):
        if policy is None:
            actions = zeros
        else:
            actions, state = policy.predict(obs, state=state, episode_start=starts,
                                            deterministic=True)
        obs, _, term, trunc, infos = venv.step(np.asarray(actions, dtype=np.float32))
        starts = term | trunc
        for i in np.flatnonzero(starts):
            if results[i] is None:
                results[i] = {k: float(v[i]) for k, v in infos["metrics"].items()}
    return results  # type: ignore[return-value]


def suite_metrics(policy: Policy | None, entries: Sequence[tuple[str, Sequence[int]]],
                  **env_kwargs: Any) -> list[dict[str, float]]:
    """Episode metrics over the entries of a suite (``hydro_env.benchmark.protocol``), in order."""
    out: list[dict[str, float]] = []
    for scenario, seeds in entries:
        out += episode_metrics_batch(policy, scenario, seeds, **env_kwargs)
    return out
