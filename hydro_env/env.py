"""The Gymnasium environment ``HydroImpedance-v0`` and its native vector version."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ._layout import N_OBS, R_FLAG, R_REWARD, R_TICKS, TRACE_NAMES
from .batch import INFO_COLUMNS, BatchCore
from .metrics import METRIC_NAMES, RewardWeights
from .params import ImpedanceParams
from .randomize import ScenarioDistribution
from .scenario import Scenario

#: Observation names, in index order (see the table in HydroImpedanceEnv's docstring).
OBS_NAMES = ("V_c", "dF_c", "abs_dF_c_dt", "velocity_error", "adjusted_error", "band_ratio",
             "adjustment", "nominal_force", "valve", "prev_action_M", "prev_action_B",
             "time", "acceleration_command")
OBS_LOW = np.array([0, -1, 0, -10, -10, -10, -10, 0, -1, -1, -1, 0, -1], dtype=np.float32)
OBS_HIGH = np.array([1, 1, 1, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1], dtype=np.float32)
assert len(OBS_NAMES) == N_OBS == OBS_LOW.size


def observation_space() -> spaces.Box:
    """The flat observation Box of one environment."""
    return spaces.Box(OBS_LOW, OBS_HIGH, dtype=np.float32)


def action_space() -> spaces.Box:
    """The action Box of one environment: (M, B) scaled to [-1, 1]."""
    return spaces.Box(-1.0, 1.0, shape=(2,), dtype=np.float32)


class HydroImpedanceEnv(gym.Env[np.ndarray, np.ndarray]):
    """
    ## Description

    An electro-hydraulic drive (80/50 mm cylinder, servo valve, 175 kg) moves against
    a throttled load cylinder, after Li et al., "Fuzzy impedance control of an
    electro-hydraulic actuator with an extended disturbance observer" (FITEE 2019).
    The paper's EDOBC inner loop tracks a velocity command at 1 kHz. Above it, the
    impedance rule ``m_c*ebar' + b_c*ebar = F_L - F_Ld`` slows the command down when
    the load force leaves its allowed band ``F_Ld ± delta`` (delta = 10 % of F_Ld).
    The agent is the **impedance scheduler**: every ``agent_dt`` it chooses
    (m_c, b_c), which the paper picks with a fuzzy table. The plant, sensors and
    inner loop run in one compiled call per step (``hydro_env._kernel``).

    ## Action Space

    ``Box(-1, 1, (2,), float32)``, held for the whole step:

    | index | action | maps to | range |
    |---|---|---|---|
    | 0 | M scaled, a0 = 2M - 1 | m_c = m_c_min + M*(m_c_max - m_c_min) (Eq. 25) | 100 ... 1000 N*s^2/m |
    | 1 | B scaled, a1 = 2B - 1 | b_c = b_c_min + B*(b_c_max - b_c_min) (Eq. 26) | 8e5 ... 4e6 N*s/m |

    The ranges are the paper's Table 5 (``configs/impedance.yaml``, or the
    ``impedance_params`` argument). An action outside the box is **clipped** to it;
    a NaN or infinite action raises ``ValueError``. With ``impedance=False`` the
    action is ignored (plain EDOBC).

    ## Observation Space

    One flat ``Box(13,)`` of float32. Signals are what the controller measures at
    the step's last 1 ms tick; each entry is clipped to its bounds.

    | index | name | meaning | scaling | bounds |
    |---|---|---|---|---|
    | 0 | V_c | fuzzy input V_c (Eq. 22): velocity command | (xd_dot - v_min)/(v_max - v_min) | [0, 1] |
    | 1 | dF_c | fuzzy input dF_c (Eq. 24): measured F_L - F_Ld | / dF_Lmax = 76970 N | [-1, 1] |
    | 2 | abs_dF_c_dt | fuzzy input (Eq. 23): filtered rate of measured F_L | abs(rate)/1e5 N/s | [0, 1] |
    | 3 | velocity_error | xd_dot - x2_measured (original command) | / v_ref | [-10, 10] |
    | 4 | adjusted_error | xs_dot - x2_measured (adjusted command) | / v_ref | [-10, 10] |
    | 5 | band_ratio | measured F_L - F_Ld in band half-widths | / max(delta, 770 N) | [-10, 10] |
    | 6 | adjustment | the impedance adjustment ebar = xd_dot - xs_dot | / v_ref | [-10, 10] |
    | 7 | nominal_force | F_Ld | / dF_Lmax | [0, 1] |
    | 8 | valve | valve command u | / 10 V | [-1, 1] |
    | 9, 10 | prev_action_M, prev_action_B | the previous action (0 at reset) | as the action | [-1, 1] |
    | 11 | time | elapsed fraction of the episode | t / (steps*agent_dt) | [0, 1] |
    | 12 | acceleration_command | xd_ddot | / (0.05 m/s per s) | [-1, 1] |

    v_ref = max(10 % of the scenario's nominal velocity command, 1 mm/s). Entries
    0-2 are exactly the fuzzy scheduler's inputs of SPEC §6, so the paper's
    scheduler is a function of the observation (``baselines``). ``OBS_NAMES`` lists
    the names in index order.

    ## Rewards

    ``reward = -mean over the step's ticks of cost_t`` with
    ``cost_t = w_v*(e_v/v_ref)^2 + w_F*(viol/delta)^2 + w_a*|a - a_prev|^2``, where
    e_v = xd_dot - x2 (true velocity against the *original* command),
    viol = max(0, |F_L - F_Ld| - delta) (true load force), and delta floored at 770 N
    (the load-force sensor's static error bound, A_L*2e5 Pa)
    in the ratio. Defaults w_v = w_F = 1, w_a = 0.01. A terminating step also
    subtracts ``termination_penalty`` (default 100). ``info`` carries the terms
    ``reward_velocity``, ``reward_force``, ``reward_action``, the safety cost
    ``cost`` = mean (viol/delta)^2 over the step (unweighted, for constrained RL),
    and the raw signals at the step's last tick: ``velocity_command``,
    ``velocity_adjusted``, ``velocity``, ``load_force``, ``load_force_nominal``
    (N, m/s) and ``valve`` (V). On the last step of an episode, ``info["metrics"]``
    holds the SPEC §9 metrics of the whole episode (their ``cost`` is the
    episode's negated mean reward).

    ## Starting State

    Static equilibrium at x1 = 0 (0.1 m from the retracted end), at rest, load chamber
    at tank pressure. ``reset`` draws a scenario (for randomized ones such as
    ``train``), the pressure-sensor offsets and the sensor noise from
    ``self.np_random``; ``reset(seed=...)`` makes the episode reproducible.

    ## Episode End

    - **truncated**: the scenario's duration is over (``floor(duration/agent_dt)``
      steps; ``max_episode_steps``). The environment truncates by itself, because
      the duration depends on the scenario; ``gym.make(..., max_episode_steps=N)``
      can shorten it further.
    - **terminated**: the piston reached an end stop, or a state left its physical
      range. The step's reward includes ``-termination_penalty``.

    ## Arguments

    ```python
    gym.make("HydroImpedance-v0", scenario="train", impedance=True, sensor_noise=True,
             agent_dt=0.01, w_v=1.0, w_F=1.0, w_a=0.01, termination_penalty=100.0,
             render_mode=None)
    ```

    - ``scenario``: a built-in name (``hydro_env.builtin_scenarios()``: ``train``,
      ``paper_fig7``, ``paper_fig11`` ... ``paper_fig14``) or a path to a YAML file.
      ``train`` is a randomized distribution (``configs/scenarios/train.yaml``).
    - ``impedance``: False gives plain EDOBC.
    - ``sensor_noise``: False gives ideal sensors; None defers to the scenario.
    - ``agent_dt``: scheduler period in s, a whole multiple of 1 ms (default 10 ticks).
    - ``w_v``, ``w_F``, ``w_a``: reward weights; ``termination_penalty``.
    - ``impedance_params``: an ``ImpedanceParams`` with other Table 5 ranges.
    - ``inner_scheduler``: an in-loop scheduler such as ``baselines.FuzzyScheduler()``
      that sets (m_c, b_c) at every 1 ms tick inside the compiled loop (the paper's
      1 kHz fuzzy impedance); the action is then ignored.
    - ``render_mode``: ``"rgb_array"`` returns a paper-style figure of the episode so
      far (velocities, load force with its band, valve); ``"human"`` shows it.

    Unknown keyword arguments raise ``TypeError`` naming them.

    ## Version History

    - v0: initial version.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 10}

    def __init__(self, scenario: str | Path | Scenario | ScenarioDistribution = "train",
                 impedance: bool = True, sensor_noise: bool | None = True, agent_dt: float = 0.01,
                 w_v: float = 1.0, w_F: float = 1.0, w_a: float = 0.01,
                 termination_penalty: float = 100.0,
                 impedance_params: ImpedanceParams | None = None,
                 inner_scheduler: object | None = None,
                 render_mode: str | None = None) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"got {render_mode!r}")
        self.render_mode = render_mode
        self.core = BatchCore(1, scenario, impedance=impedance, sensor_noise=sensor_noise,
                              agent_dt=agent_dt, weights=RewardWeights(w_v=w_v, w_F=w_F, w_a=w_a),
                              termination_penalty=termination_penalty,
                              impedance_params=impedance_params, inner_scheduler=inner_scheduler)
        self.observation_space = observation_space()
        self.action_space = action_space()
        self._history: list[np.ndarray] = []
        self._figure: Any = None
        self._needs_reset = True

    @property
    def agent_dt(self) -> float:
        """Scheduler period, s."""
        return self.core.agent_dt

    @property
    def scenario(self) -> Scenario | None:
        """The scenario of the current episode (a draw, for randomized scenarios)."""
        return self.core.scenarios[0]

    @property
    def max_episode_steps(self) -> int:
        """Steps of the current episode."""
        return int(self.core.max_steps[0])

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        super().reset(seed=seed)
        if options:
            raise ValueError(f"reset options are not supported, got {sorted(options)}")
        obs = self.core.reset_env(0, self.np_random).astype(np.float32)
        self._needs_reset = False
        self._steps, self._max_steps = 0, int(self.core.max_steps[0])
        self._history = []
        if self.render_mode == "human":
            self.render()
        return obs, {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        if self._needs_reset:
            raise RuntimeError("call reset() before step() (and after an episode ends)")
        if type(action) is np.ndarray and action.shape == (2,):
            a0, a1 = action.tolist()  # the common case, fast
        else:
            try:
                a0, a1 = np.asarray(action, dtype=np.float64).reshape(2).tolist()
            except (TypeError, ValueError):
                raise ValueError(f"expected an action of shape (2,), got {action!r}") from None
        if not (math.isfinite(a0) and math.isfinite(a1)):
            raise ValueError(f"action contains NaN or inf: {[a0, a1]}")
        core = self.core
        core.step_one(a0, a1)
        res = core.RES[0].tolist()
        terminated = res[R_FLAG] != 0.0
        self._steps += 1
        truncated = not terminated and self._steps >= self._max_steps
        info = core.step_info(0, res)
        if terminated or truncated:
            info["metrics"] = core.metrics(0)
            self._needs_reset = True
        if self.render_mode is not None:
            self._history.append(core.TRACE[0, : int(res[R_TICKS])].copy())
            if self.render_mode == "human":
                self.render()
        return core.OBS[0].astype(np.float32), res[R_REWARD], terminated, truncated, info

    def last_step_traces(self) -> dict[str, np.ndarray]:
        """The 1 kHz traces of the last step's ticks (true and measured signals)."""
        rows = self.core.TRACE[0, : int(self.core.RES[0, R_TICKS])]
        return {name: rows[:, i].copy() for i, name in enumerate(TRACE_NAMES)}

    # ------------------------------------------------------------------ rendering

    def traces(self) -> dict[str, np.ndarray]:
        """1 kHz traces of the episode so far (recorded only when rendering)."""
        if not self._history:
            return {name: np.zeros(0) for name in TRACE_NAMES}
        rows = np.concatenate(self._history)
        return {name: rows[:, i] for i, name in enumerate(TRACE_NAMES)}

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' "
                            "or 'human' to gym.make")
            return None
        from .plotting import plt, trace_figure

        sc = self.scenario
        title = f"{sc.name if sc else ''}: t = {self.core.steps[0] * self.agent_dt:.2f} s"
        tr = self.traces()
        if tr["t"].size == 0:  # nothing simulated yet: draw the initial point
            tr = {k: np.zeros(1) for k in TRACE_NAMES}
        fig = trace_figure({"agent": tr}, title, self.core.imp.delta_frac)
        if self.render_mode == "rgb_array":
            fig.canvas.draw()
            img = np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()
            plt.close(fig)
            return img
        if self._figure is not None:
            plt.close(self._figure)
        self._figure = fig
        plt.show(block=False)
        plt.pause(0.001)
        return None

    def close(self) -> None:
        if self._figure is not None:
            from .plotting import plt

            plt.close(self._figure)
            self._figure = None


class HydroImpedanceVectorEnv(VectorEnv):
    """``num_envs`` actuators advanced by one compiled, parallel call per step.

    Created by ``gym.make_vec("HydroImpedance-v0", num_envs=N,
    vectorization_mode="vector_entry_point", **env_kwargs)``. Takes the arguments
    of :class:`HydroImpedanceEnv` (without ``render_mode``). Environment i seeded
    with ``reset(seed=s)`` behaves exactly as a single ``HydroImpedanceEnv`` reset
    with seed s + i (a list of seeds sets each one).

    Autoreset is ``AutoresetMode.NEXT_STEP``: the step after an episode ended resets
    that environment (its action is ignored, its reward is 0). ``infos`` holds
    arrays of the single env's ``info`` entries; ``infos["metrics"]`` (masked by
    ``infos["_metrics"]``) the SPEC §9 metrics of the episodes that just ended.
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, num_envs: int = 1,
                 scenario: str | Path | Scenario | ScenarioDistribution = "train",
                 impedance: bool = True, sensor_noise: bool | None = True, agent_dt: float = 0.01,
                 w_v: float = 1.0, w_F: float = 1.0, w_a: float = 0.01,
                 termination_penalty: float = 100.0,
                 impedance_params: ImpedanceParams | None = None,
                 inner_scheduler: object | None = None,
                 render_mode: str | None = None) -> None:
        if render_mode is not None:
            raise ValueError("the native vector env does not render; use HydroImpedanceEnv")
        self.core = BatchCore(num_envs, scenario, impedance=impedance, sensor_noise=sensor_noise,
                              agent_dt=agent_dt, weights=RewardWeights(w_v=w_v, w_F=w_F, w_a=w_a),
                              termination_penalty=termination_penalty,
                              impedance_params=impedance_params, inner_scheduler=inner_scheduler)
        self.num_envs = self.core.num_envs
        self.render_mode = None
        self.single_observation_space = observation_space()
        self.single_action_space = action_space()
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._reset_done = False

    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        if options:
            raise ValueError(f"reset options are not supported, got {sorted(options)}")
        n = self.num_envs
        if seed is None:
            seeds: list[int | None] = [None] * n
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(n)]
            self._np_random, self._np_random_seed = seeding.np_random(int(seed))
        else:
            if len(seed) != n:
                raise ValueError(f"expected {n} seeds, got {len(seed)}")
            seeds = list(seed)
        for i, s in enumerate(seeds):
            rng, _ = seeding.np_random(s)
            self.core.reset_env(i, rng)
        self._autoreset[:] = False
        self._reset_done = True
        return self.core.OBS.astype(np.float32), {}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                                 dict[str, Any]]:
        if not self._reset_done:
            raise RuntimeError("call reset() before step()")
        core = self.core
        active = ~self._autoreset
        a = core.check_actions(actions, active)
        for i in np.flatnonzero(self._autoreset):
            core.reset_env(i, core.rngs[i])
        if active.any():
            core.step(a, active)
        rewards = np.where(active, core.RES[:, R_REWARD], 0.0)
        terminated = active & core.terminated()
        truncated = active & core.truncated()
        done = terminated | truncated
        infos = self._infos(active, done)
        self._autoreset = done
        return core.OBS.astype(np.float32), rewards, terminated, truncated, infos

    def _infos(self, active: np.ndarray, done: np.ndarray) -> dict[str, Any]:
        core = self.core
        infos: dict[str, Any] = {}
        values = np.where(active[:, None], core.RES, 0.0)
        mask = active.copy()
        mask.flags.writeable = False  # one read-only mask shared by all keys
        for key, col in INFO_COLUMNS.items():
            infos[key] = values[:, col]
            infos["_" + key] = mask
        if done.any():
            metrics = {name: np.zeros(self.num_envs) for name in METRIC_NAMES}
            for i in np.flatnonzero(done):
                for name, value in core.metrics(i).items():
                    metrics[name][i] = value
            infos["metrics"] = metrics
            infos["_metrics"] = done.copy()
        return infos
