"""PPO-Lagrangian on ``info["cost"]``: the constrained learner (``--algo ppo_lagrangian``).

The constrained problem is the one Safety-Gymnasium poses: maximize the return while the
expected constraint rate (the sum of the steps' ``info["cost"]`` per 1000 steps, the
metric ``constraint_rate``) stays within a budget b (``hydro_env.CONSTRAINT_BUDGETS``:
25 or 250). Its Lagrangian relaxation trains SB3's PPO on

    r'_t = r_t - mu * c_t,    c_t = info["cost"] of step t (or min(info["cost"], kappa)),

and updates the multiplier mu >= 0 by projected dual ascent after every rollout, on the
rollout's own constraint rate R:

    mu <- clip(mu + eta * ln(R / b), 0, mu_max).

The violation is measured as the log of the rate over the budget: its sign is that of
R - b, so the fixed point is the constraint's boundary, and one step size ``eta`` serves
both budgets, also for a first policy whose rate is a hundred times the budget (a step
of ``eta * (R / b - 1)`` took mu to 34 after one rollout in a first try). This is the
penalty form of PPO-Lagrangian (Ray, Achiam and Amodei, 2019, "Benchmarking Safe
Exploration in Deep RL"), with one critic of the penalized return
rather than a second critic of the cost: ``c_t`` is a term of the reward already (the
force term without its weight), so the penalized reward is the reward with the force
weight raised by mu.

**The clipped cost** (``cost_clip`` kappa, optional). On v2 the expected rate is far above
either budget for every scheduler: on the validation suite ``best_fixed``'s mean rate is
12,226 and ``fuzzy``'s 60,672 per 1000 steps, driven by the episodes where the load
leaves the band whatever the impedance. The plain recipe's mu then only grows, and the
penalty weighs those episodes most. With kappa, each step's cost counts at most kappa
in both the penalty and the rate, so that the episodes a scheduler can bring within the
budget weigh as much as the ones it cannot.

:class:`LagrangianPenalty` is the ``VecEnv`` wrapper that applies the penalty (below
``VecNormalize``, so that the normalization sees the reward PPO learns from) and counts the
rollout's cost; :class:`DualAscent` is the SB3 callback that updates mu at each rollout's
end and logs it (``lagrangian/multiplier``, ``lagrangian/constraint_rate``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np

from hydro_env._startup import deferred_sigint
from hydro_env.params import is_finite_number

with deferred_sigint():
    from stable_baselines3.common.callbacks import BaseCallback
    from stable_baselines3.common.vec_env import VecEnv, VecEnvWrapper


@dataclass(frozen=True)
class LagrangianSettings:
    """The dual ascent of a ``ppo_lagrangian`` agent config (its own keys)."""

    cost_budget: float  # b: constraint cost per 1000 steps (hydro_env.CONSTRAINT_BUDGETS)
    lagrangian_lr: float = 0.1  # eta: the step of mu per unit of ln(rate / budget)
    lagrangian_init: float = 0.0  # mu at the start of training
    lagrangian_max: float = 100.0  # mu_max: the projection's upper end
    cost_clip: float | None = None  # kappa: a step's cost counts at most this (None: all of it)

    def __post_init__(self) -> None:
        for name, lo in (("cost_budget", 0.0), ("lagrangian_lr", 0.0), ("lagrangian_max", 0.0)):
            v = getattr(self, name)
            if not is_finite_number(v) or not v > lo:
                raise ValueError(f"{name} must be a finite number above {lo:g}, got {v!r}")
        c = self.cost_clip
        if c is not None and not (is_finite_number(c) and c > 0):
            raise ValueError(f"cost_clip must be a finite number above 0 or null, got {c!r}")
        v = self.lagrangian_init
        if not is_finite_number(v) or not 0.0 <= v <= self.lagrangian_max:
            raise ValueError(f"lagrangian_init must be in [0, lagrangian_max], got {v!r}")


#: an agent config's keys for the dual ascent (the fields of :class:`LagrangianSettings`)
LAGRANGIAN_KEYS = ("cost_budget", "lagrangian_lr", "lagrangian_init", "lagrangian_max",
                   "cost_clip")


def settings_of(cfg: dict[str, Any], where: str) -> LagrangianSettings:
    """The :class:`LagrangianSettings` of a ``ppo_lagrangian`` config (``cost_budget``
    required), or a ``ValueError`` naming the config file."""
    if "cost_budget" not in cfg:
        raise ValueError(f"{where}: a ppo_lagrangian config needs cost_budget (constraint cost "
                         "per 1000 steps, e.g. 25 or 250)")
    try:
        return LagrangianSettings(**{k: cfg[k] for k in LAGRANGIAN_KEYS if k in cfg})
    except ValueError as exc:
        raise ValueError(f"{where}: {exc}") from None


class LagrangianPenalty(VecEnvWrapper):
    """Rewards ``r - mu * c`` with ``c = info["cost"]`` (at most ``cost_clip``); counts
    ``c`` since the last :meth:`take_rate`.

    Args:
        venv: the training ``VecEnv`` (its infos carry ``"cost"``).
        multiplier: mu at the start.
        cost_clip: kappa, or None.
    """

    def __init__(self, venv: VecEnv, multiplier: float = 0.0,
                 cost_clip: float | None = None) -> None:
        super().__init__(venv)
        self.multiplier = float(multiplier)
        self.cost_clip = None if cost_clip is None else float(cost_clip)
        self._cost_sum = 0.0
        self._steps = 0

    def reset(self) -> Any:
        return self.venv.reset()

    def step_wait(self) -> Any:
        obs, rewards, dones, infos = self.venv.step_wait()
        cost = np.array([info["cost"] for info in infos], dtype=np.float64)
        if self.cost_clip is not None:
            cost = np.minimum(cost, self.cost_clip)
        self._cost_sum += float(cost.sum())
        self._steps += cost.size
        return obs, (rewards - self.multiplier * cost).astype(rewards.dtype), dones, infos

    def take_rate(self) -> float | None:
        """The constraint rate (cost per 1000 steps) since the last call, and start again;
        None when no step was taken."""
        if self._steps == 0:
            return None
        rate = 1000.0 * self._cost_sum / self._steps
        self._cost_sum, self._steps = 0.0, 0
        return rate


class DualAscent(BaseCallback):
    """SB3 callback: after every rollout, ``mu <- clip(mu + eta ln(R / b), 0, mu_max)``
    on the rollout's constraint rate R, written into the :class:`LagrangianPenalty` the
    training env holds.

    Args:
        penalty: the wrapper of the training env.
        settings: b, eta, mu_max.
        record: a mapping that gets the latest ``multiplier`` and ``constraint_rate`` (the
            run's sidecar record, so that every checkpoint notes them).
    """

    def __init__(self, penalty: LagrangianPenalty, settings: LagrangianSettings,
                 record: dict[str, Any]) -> None:
        super().__init__()
        self.penalty, self.settings, self.record = penalty, settings, record
        self.record["lagrangian"] = {"multiplier": penalty.multiplier, "constraint_rate": None}

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        rate = self.penalty.take_rate()
        if rate is None:
            return
        s = self.settings
        # a rollout without any violation (R = 0) counts as R = b / e**4: mu falls by 4 eta
        mu = self.penalty.multiplier + s.lagrangian_lr * np.log(max(rate / s.cost_budget,
                                                                    np.exp(-4.0)))
        self.penalty.multiplier = float(np.clip(mu, 0.0, s.lagrangian_max))
        self.logger.record("lagrangian/multiplier", self.penalty.multiplier)
        self.logger.record("lagrangian/constraint_rate", rate)
        self.record["lagrangian"] = {"multiplier": round(self.penalty.multiplier, 6),
                                     "constraint_rate": round(rate, 4)}
