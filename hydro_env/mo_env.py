"""The multi-objective environment ``mo-hydro-impedance-v2``, in MO-Gymnasium's convention.

MO-Gymnasium (and MORL-Baselines on top of it) expects the environment class itself to
return a vector reward and to carry ``reward_space`` and ``reward_dim``; it is not a
wrapper. :class:`HydroImpedanceMOEnv` is :class:`~hydro_env.env.HydroImpedanceEnv` with
that reward, registered as ``mo-hydro-impedance-v2`` (``gym.make`` it, or
``mo_gymnasium.make``, which is the same registry).
"""

from __future__ import annotations

from typing import Any

import numpy as np
from gymnasium import spaces

from .config import ConfigLike, EnvConfig
from .env import HydroImpedanceEnv
from .metrics import RewardWeights

#: A step's term at the hypervolume reference: 100, an error of 10 references (v_ref,
#: delta) RMS over the whole step (ours). v1's terms were at most 25 (the saturation).
REFERENCE_TERM = 100.0


def reference_point(gamma: float) -> tuple[float, float]:
    """A hypervolume reference point in the space of this env's vector returns discounted
    with ``gamma`` (what MORL-Baselines' ``ref_point`` is): -REFERENCE_TERM/(1 - gamma) per
    objective, the discounted return of steps that all sit at :data:`REFERENCE_TERM`.

    The discount is the MORL algorithm's; a result states it beside its hypervolume. The
    quadratic terms of v2 have no lower bound, so a policy that errs by more than 10
    references RMS for a whole horizon falls outside the point. The benchmark's own fronts
    are in its two objectives, the suite means of the same terms, with their own point
    (``hydro_env.tools.fronts.HYPERVOLUME_REFERENCE``; docs/env.md "Multi-objective use").

    Raises:
        ValueError: ``gamma`` is not a number in [0, 1).
    """
    if isinstance(gamma, bool) or not isinstance(gamma, (int, float, np.integer, np.floating)) \
            or not 0.0 <= float(gamma) < 1.0:
        raise ValueError(f"gamma must be a discount in [0, 1), got {gamma!r}")
    point = -REFERENCE_TERM / (1.0 - float(gamma))
    return point, point


class HydroImpedanceMOEnv(HydroImpedanceEnv):
    """``HydroImpedance-v2`` with a two-objective reward.

    ## Rewards

    ``step`` returns the vector ``[r_velocity, r_force]`` (float32): the negated mean
    over the step's ticks of (e_v/v_ref)^2 and of (viol/delta)^2, the two terms of the
    scalar env's reward *without* their weights, each in [-inf, 0] (``reward_space``; in
    [-25, 0] with v1's saturated shape, ``reward="bounded"``). Summed over an episode and
    divided by its steps, they are the benchmark's two objectives (negated). A preference
    is the weight vector ``(w_v, w_F)``: with MO-Gymnasium's
    ``LinearReward(env, weight=np.array([w_v, w_F]))`` the scalar reward is that of
    ``HydroImpedance-v2`` with those weights, less the two parts that lie outside the
    preference and are the same for every one: the action-change term
    ``-w_a*|a - a_prev|^2`` (0 with v2's default w_a = 0) and, on a terminating step,
    ``-termination_penalty``. Their sum is ``info["reward_outside"]`` on every step, so
    ``LinearReward``'s reward plus it is the scalar env's. The weights ``w_v``, ``w_F`` and
    ``preference`` are the MO algorithm's: passing them is a ``TypeError``, and a
    ``reset(options={"preference": ...})`` a ``ValueError``.

    Everything else (observation, action, dynamics, starting state, episode end, the
    other arguments, ``info``) is ``HydroImpedance-v2``'s.

    ## Version History

    - v2: on ``HydroImpedance-v2``: the terms are quadratic, unbounded below; the
      hypervolume reference point moved from -25/(1 - gamma) to -100/(1 - gamma).
    - v1: first version, on ``HydroImpedance-v1`` (saturated terms in [-25, 0]).
    """

    def __init__(self, *, config: ConfigLike = None, render_mode: str | None = None,
                 **overrides: Any) -> None:
        taken = sorted({"w_v", "w_F", "preference"} & set(overrides))
        if taken:
            raise TypeError(f"mo-hydro-impedance-v2 takes no {taken}: the preference is the MO "
                            "algorithm's weight vector over the two objectives")
        cfg = EnvConfig.make(config, **overrides)
        if (cfg.w_v, cfg.w_F, cfg.preference) != (RewardWeights.w_v, RewardWeights.w_F, None):
            raise ValueError("mo-hydro-impedance-v2 needs a config with w_v = w_F = 1 and no "
                             "preference: the objectives are the unweighted terms")
        super().__init__(config=cfg, render_mode=render_mode)
        bound = self.core.weights.saturation  # 0: the unbounded quadratic
        low = -bound if bound > 0 else -np.inf
        self.reward_space = spaces.Box(low=np.array([low, low], dtype=np.float32),
                                       high=np.zeros(2, dtype=np.float32), dtype=np.float32)
        self.reward_dim = 2

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        """``HydroImpedanceEnv.reset``; ``options["preference"]`` is refused: the vector
        reward is the unweighted terms for every episode, and a preference is the MO
        algorithm's weight vector (``LinearReward``), not the environment's."""
        if options is not None and "preference" in options:
            raise ValueError("mo-hydro-impedance-v2 takes no preference in reset's options: its "
                             "vector reward is unweighted, and the weights are the MO "
                             "algorithm's (mo_gymnasium's LinearReward)")
        return super().reset(seed=seed, options=options)

    def step(self, action: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool, bool,
                                                 dict[str, Any]]:
        obs, reward, terminated, truncated, info = super().step(action)
        r_v, r_f = info["reward_velocity"], info["reward_force"]  # w_v = w_F = 1
        info["reward_outside"] = float(reward) - r_v - r_f
        return obs, np.array([r_v, r_f], dtype=np.float32), terminated, truncated, info
