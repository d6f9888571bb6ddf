"""The Gymnasium environment ``HydroImpedance-v2`` (v1 stays registered) and its native vector
version."""

from __future__ import annotations

import math
from typing import Any, SupportsFloat

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ._layout import N_OBS, TRACE_NAMES, C, E, R
from .batch import INFO_COLUMNS, BatchCore
from .config import ConfigLike, EnvConfig, is_preference
from .features import OBSERVATIONS, obs_bounds, obs_names
from .formulas import floored_half_width
from .metrics import METRIC_NAMES
from .params import quoted
from .scenario import Scenario

_FLAG, _TRUNCATED = R.flag, R.truncated  # plain ints on the hot path

#: Observation names of the default (``instant``) observation, in index order (the table in
#: HydroImpedanceEnv's docstring); ``hydro_env.features.obs_names(kind)`` for either kind.
OBS_NAMES = obs_names("instant")
assert N_OBS == len(set().union(*OBSERVATIONS.values()))


def observation_space(observation: str = EnvConfig.observation) -> spaces.Box:
    """The flat observation Box of one environment with observation kind ``observation``."""
    low, high = obs_bounds(observation)
    return spaces.Box(low, high, dtype=np.float32)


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

    ``Box(-1, 1, (2,), float32)``, held for the whole step. With the default
    ``action_range="wide"`` both entries are log-scaled over ``configs/impedance.yaml``'s
    ``wide_*`` bounds:

    | index | action | maps to | range |
    |---|---|---|---|
    | 0 | a0 | m_c = m_lo*(m_hi/m_lo)^((a0 + 1)/2) | 1 ... 1e5 N*s^2/m |
    | 1 | a1 | b_c = b_lo*(b_hi/b_lo)^((a1 + 1)/2) | 1e2 ... 1e8 N*s/m |

    The range holds every per-scenario best constant of the built-in scenarios and
    of the ``train`` draws, and reaches deep into the region where the impedance
    loop **oscillates** (the paper's "acute oscillation"): at m_c = 1000, any
    b_c below about 2e4 N*s/m makes the loop ring on every load-step figure, with
    velocity errors of 70-150 mm/s. Learning where that boundary lies is part of
    the task. The states stay bounded there: the valve saturates, the pressures
    stay in [Pt, Ps], and a piston driven into an end stop ends the episode
    (``terminated``). ``action_range="paper"`` gives the paper's Table 5 box, linear
    as Eqs. 25-26 (m_c in 100 ... 1000, b_c in 8e5 ... 4e6).
    ``hydro_env.ActionMap.named(name).to_impedance(a)`` and ``.to_action(m_c, b_c)``
    are the map and its inverse. An action outside the box is **clipped** to it; a
    NaN or infinite action raises ``ValueError``. With ``impedance=False`` the
    action is ignored (plain EDOBC).

    ## Observation Space

    One flat ``Box`` of float32, of the kind chosen by ``observation``: ``Box(13,)`` for
    ``"instant"`` (the default), ``Box(18,)`` for ``"history"``, ``Box(29,)`` for
    ``"controller"``; ``"instant+preference"``, ``"history+preference"`` and
    ``"controller+preference"`` append the episode's preference lambda in [0, 1] (see
    ``preference``). Signals are what the
    controller measures; each entry is clipped to its bounds. The instant entries are
    read at the step's last 1 ms tick:

    | history | instant | name | meaning | scaling | bounds |
    |---|---|---|---|---|---|
    | 0 | 0 | V_c | fuzzy input V_c (Eq. 22): velocity command | (xd_dot - v_min)/(v_max - v_min) | [0, 1] |
    | 1 | 1 | dF_c | fuzzy input dF_c (Eq. 24): measured F_L - F_Ld | / dF_Lmax = 76970 N | [-1, 1] |
    | 2 | 2 | abs_dF_c_dt | fuzzy input (Eq. 23): filtered rate of measured F_L | abs(rate)/1e5 N/s | [0, 1] |
    | 3 | 3 | velocity_error | xd_dot - x2_measured (original command) | / v_ref | [-10, 10] |
    | 4 | 4 | adjusted_error | xs_dot - x2_measured (adjusted command) | / v_ref | [-10, 10] |
    | 5 | 5 | band_ratio | measured F_L - F_Ld in band half-widths | / max(delta, 770 N) | [-10, 10] |
    | 6 | 6 | adjustment | the impedance adjustment ebar = xd_dot - xs_dot | / v_ref | [-10, 10] |
    | 7 | 7 | nominal_force | F_Ld | / dF_Lmax | [0, 1] |
    | 8 | 8 | valve | valve command u | / 10 V | [-1, 1] |
    | 9, 10 | 9, 10 | prev_action_M, _B | the previous action (0 at reset) | as the action | [-1, 1] |
    | | 11 | time | elapsed fraction of the episode | t / (steps*agent_dt) | [0, 1] |
    | 11 | 12 | acceleration_command | xd_ddot | / (0.05 m/s per s) | [-1, 1] |

    The history entries (``observation="history"`` only) carry the episode's recent past:
    1 kHz first-order low-passes of measured signals, started settled on the first
    observation (``hydro_env.features`` has the definitions and the reference code). With
    the shipped PPO recipe they trained worse than the instant entries (docs/benchmark.md),
    so they are an option for schedulers that identify the episode online:

    | history | name | meaning | scaling | bounds |
    |---|---|---|---|---|
    | 12 | band_ratio_lp | band_ratio, low-passed, tau = 0.5 s | as band_ratio | [-10, 10] |
    | 13 | band_excess_lp | max(abs(band_ratio) - 1, 0), low-passed, tau = 2 s | band half-widths | [0, 9] |
    | 14 | velocity_error_lp | velocity_error, low-passed, tau = 0.5 s | as velocity_error | [-10, 10] |
    | 15 | adjustment_lp | adjustment, low-passed, tau = 0.5 s | as adjustment | [-10, 10] |
    | 16 | force_rate | the signed filtered rate of measured F_L | / 1e5 N/s | [-1, 1] |
    | 17 | disturbance_estimate | EDOBC's lumped-disturbance estimate d_hat (Eq. 32) | / dF_Lmax | [-1, 1] |

    The controller kind (``observation="controller"``) is the history kind's first twelve
    entries, then ``force_rate`` and ``disturbance_estimate`` (entries 12, 13), then fifteen
    entries of what the rig's controller holds (entries 14-28): the measured position and
    velocity, the filtered pressures and load force, the load valve's command, EDOBC's
    observer, adaptive estimates, integral and virtual control, and the velocity filter's
    states; every input from which the ``mpc`` scheduler rebuilds its rollouts, never the
    true plant state, its parameters or the sensor offsets. ``hydro_env.features`` has the
    table of their scalings and bounds, and the reference code.

    v_ref = max(10 % of the scenario's nominal velocity command, 1 mm/s). Entries
    0-2 are exactly the fuzzy scheduler's inputs (Eqs. 22-24) in both kinds, so the
    paper's scheduler is a function of the observation (``baselines``). ``OBS_NAMES``
    lists the default kind's names in index order, ``hydro_env.features.obs_names(kind)``
    either kind's.

    ## Rewards

    ``reward = -mean over the step's ticks of cost_t`` with
    ``cost_t = w_v*(e_v/v_ref)^2 + w_F*(viol/delta)^2 + w_a*|a - a_prev|^2``,
    where e_v = xd_dot - x2 (true velocity against the *original* command),
    viol = max(0, |F_L - F_Ld| - delta) (true load force), delta floored at 770 N
    (the load-force sensor's static error bound, A_L*2e5 Pa) in the ratio, and the
    defaults w_v = w_F = 1, w_a = 0. The reward is unbounded below. Over an episode, the
    mean cost is ``w_v*J_v + w_F*J_F`` (plus ``w_a`` times the mean squared action change
    and, on a terminating step, ``termination_penalty``, default 100), where
    J_v = mean (e_v/v_ref)^2 and J_F = mean (viol/delta)^2 are the **two objectives** the
    benchmark reports (the metrics ``velocity_term`` and ``force_term``; their square
    roots are normalized RMS errors, in multiples of v_ref and delta). So a schedule that
    is lower on both objectives is always cheaper: the cost never prefers a schedule that
    is worse on both (docs/benchmark.md "The cost"). ``reward="bounded"`` gives v1's
    saturated terms, rho(q) = q/(1 + q/25) in place of q, each at most 25.
    ``info`` carries the terms
    ``reward_velocity``, ``reward_force``, ``reward_action``, the constraint cost
    ``cost`` = mean (viol/delta)^2 over the step (the force term without its
    weight, for constrained RL: Safety-Gymnasium's ``info["cost"]``; under
    ``reward="bounded"`` the mean of the saturated rho((viol/delta)^2), at most 25), and the raw
    signals at the step's last tick: ``velocity_command``, ``velocity_adjusted``,
    ``velocity``, ``load_force``, ``load_force_nominal`` (N, m/s) and ``valve`` (V).
    On the last step of an episode, ``info["metrics"]`` holds the episode metrics:
    ``total_cost`` is the episode's negated mean reward, ``constraint_cost`` the sum
    of its steps' ``info["cost"]`` and ``constraint_rate`` that sum per 1000 steps.

    ## Constraint

    An episode satisfies the constraint budget b when its ``constraint_rate`` is at
    most b, i.e. the sum of its ``info["cost"]`` is at most b per 1000 steps
    (``hydro_env.CONSTRAINT_BUDGETS``: 25, Safety-Gym's number, and 250, a loose one;
    ``docs/benchmark.md``). The rate does not depend on ``agent_dt``.

    ## Starting State

    By default (scenario key ``start: steady``, every built-in scenario and
    ``train``) the actuator starts **in steady motion**: the velocity command at
    t = 0 under the load command at t = 0, with both chamber pressures, the load
    chamber and the valve command from the orifice balance
    (``hydro_env.plant.steady_state``), the velocity filter and the observer settled
    there, and ebar = 0. There is no start-up transient. A scenario with
    ``start: rest`` starts in static equilibrium at x1 = 0 (0.1 m from the retracted
    end), at rest, load chamber at tank pressure. ``reset`` draws a scenario (for
    randomized ones such as ``train``), the pressure-sensor offsets and the sensor
    noise from ``self.np_random``; ``reset(seed=...)`` makes the episode reproducible.

    ## Episode End

    - **truncated**: the scenario's duration is over (``floor(duration/agent_dt)``
      steps; ``max_episode_steps``). The environment truncates by itself, because
      the duration depends on the scenario; ``gym.make(..., max_episode_steps=N)``
      can shorten it further.
    - **terminated**: the piston reached an end stop, or a state left its physical
      range. The step's reward includes ``-termination_penalty``.

    ## Arguments

    The keyword arguments are the fields of :class:`hydro_env.EnvConfig`, which holds
    their defaults (registered as ``config``, in plain values, ``EnvConfig().plain()``:
    ``gym.spec("HydroImpedance-v2").kwargs`` shows them, and the spec round-trips through
    ``EnvSpec.to_json`` and ``from_json``); ``config=`` passes a whole one, or a mapping of
    some of its fields, and keywords beside it replace its fields:

    ```python
    gym.make("HydroImpedance-v2", scenario="paper_fig11", agent_dt=0.001)
    gym.make("HydroImpedance-v2", config=hydro_env.EnvConfig(scenario="paper_fig11"))
    gym.make("HydroImpedance-v2", config={"scenario": "paper_fig11"})
    ```

    - ``scenario``: a built-in name (``hydro_env.builtin_scenarios()``: ``train``,
      ``paper_fig7``, ``paper_fig11`` ... ``paper_fig14``) or a path to a YAML file.
      ``train`` is a randomized distribution (``configs/scenarios/train.yaml``).
    - ``impedance``: False gives plain EDOBC.
    - ``sensor_noise``: False gives ideal sensors; None defers to the scenario.
    - ``agent_dt``: scheduler period in s, a whole multiple of 1 ms, at most 1 s.
    - ``w_v``, ``w_F``, ``w_a``: reward weights; ``termination_penalty``.
    - ``impedance_params``: an ``ImpedanceParams`` with other Table 5 ranges.
    - ``in_loop_table``: an in-loop table such as ``hydro_env.baselines.FuzzyScheduler()``
      that sets (m_c, b_c) at every 1 ms tick inside the compiled loop (the paper's
      1 kHz fuzzy impedance); the action is then ignored.
    - ``action_range``: ``"wide"`` (log-scaled), ``"paper"`` (Table 5) or a
      ``hydro_env.ActionMap``.
    - ``reward``: ``"quadratic"`` (the default) or ``"bounded"`` (v1's saturated terms).
    - ``observation``: ``"instant"``, ``"history"`` or ``"controller"``, each also
      ``"+preference"``; see above.
    - ``preference``: the trade-off lambda in [0, 1] between the velocity and the force
      term: w_v = 2(1 - lambda), w_F = 2 lambda (0.5: the default weights); ``"random"``
      draws it per episode from [0.05, 0.95] (or takes ``reset(options={"preference":
      lambda})``). docs/env.md "The trade-off as an input".
    - ``render_mode``: ``"rgb_array"`` returns a 288 x 464 frame of the last 400 steps,
      drawn with numpy in about 1 ms (``hydro_env.frame``: the force deviation over
      its allowed band and the velocity error, with their scale, a time axis, a
      legend, the scenario and the time); ``"human"`` shows
      the same frame in a matplotlib window. ``metadata["render_fps"]`` is the agent
      rate, so a recorded video plays in real time. ``traces()`` returns the 1 kHz
      traces of the episode for a paper-style figure (``hydro_env.benchmark.plotting``).

    Unknown keyword arguments raise ``TypeError`` naming them.

    ## Version History

    - v2: the per-tick cost is quadratic in the two normalized errors (``reward="quadratic"``)
      and has no action-change term (``w_a=0``), so the episode cost is the weighted sum
      of the two objectives the benchmark reports: v1's saturation made a short, huge
      error cheap, and schedules that were worse on both objectives cost less.
      Everything else is v1's. ``gym.make("HydroImpedance-v1")`` still makes v1
      (``EnvConfig.make(hydro_env.V1_DEFAULTS)``, with a deprecation warning); its results
      are in docs/benchmark.md's version history. A later addition that changes no
      episode of the defaults: the optional ``"controller"`` observation kinds (rewards and
      metrics are identical for the same seed and actions).
    - v1: episodes start in steady motion (``start: steady``); the default action
      range is wide and log-scaled (``action_range="wide"``); the per-tick cost
      terms saturate (``reward="bounded"``). The old behaviour is
      ``action_range="paper"``, ``reward="quadratic"`` and scenarios with
      ``start: rest``. Later additions that change no episode of the defaults: the
      optional ``observation="history"`` (18 entries, the instant ones without the
      elapsed fraction plus six history entries; rewards and metrics are identical for
      the same seed and actions); chirp profiles, stepped disturbances and sensor
      overrides in scenario files. The episode metrics' ``cost`` is named
      ``total_cost`` (``info["cost"]`` is the step's constraint cost), and the metrics gained
      ``constraint_cost`` and ``constraint_rate``, and the cost's unweighted terms
      (``velocity_term``, ``force_term``, ``action_term``, ``penalty_term``); no value
      changed. The optional ``preference`` and the ``"+preference"`` observation kinds.
    - v1 (as first released): episodes start in steady motion (``start: steady``); the default action
      range is wide and log-scaled (``action_range="wide"``); the per-tick cost
      terms saturate (``reward="bounded"``). The old behaviour is
      ``action_range="paper"``, ``reward="quadratic"`` and scenarios with
      ``start: rest``.
    - v0: initial version (Table 5 action box, start at rest, quadratic cost).
      Removed: no published result depends on it, and its start-up transient
      weighed on every metric. ``gym.make("HydroImpedance-v0")`` now fails with
      Gymnasium's "deprecated environment" error.

    The rule: the version is bumped whenever a change alters what an episode returns
    for the same seed and arguments (dynamics, defaults, reward, observation, action
    map, episode length). Speed, rendering, error messages and new optional arguments
    do not bump it.
    """

    metadata = {"render_modes": ["human", "rgb_array"], "render_fps": 10}

    def __init__(self, *, config: ConfigLike = None, render_mode: str | None = None,
                 **overrides: Any) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, "
                             f"got {render_mode!r}")
        self.render_mode = render_mode
        self.core = BatchCore(1, config=config, **overrides)
        self.config = self.core.config
        observation = self.config.observation
        self.observation_space = observation_space(observation)
        self.action_space = action_space()
        # the agent rate: a recorded video plays in real time
        self.metadata = {**self.metadata, "render_fps": int(round(1.0 / self.core.agent_dt))}
        self._history: list[np.ndarray] = []
        self._strip: list[tuple[float, float]] = []
        self._figure: Any = None
        self._image: Any = None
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
        """Steps of the current episode; before the first reset, of the scenario's duration
        (a randomized scenario's draws all share it)."""
        if self.core.scenarios[0] is None:
            return self.core.max_episode_steps(self.core.source)
        return int(self.core.max_steps[0])

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None
              ) -> tuple[np.ndarray, dict[str, Any]]:
        if isinstance(seed, np.integer):  # numpy's integers seed as Python's do
            seed = int(seed)
        super().reset(seed=seed)
        obs = self.core.reset_env(0, self.np_random, preference=_preference_option(options))
        self._needs_reset = False
        self._history = []
        self._strip = []
        if self.render_mode == "human":
            self.render()
        return obs.astype(np.float32), {}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, SupportsFloat, bool, bool, dict[str, Any]]:
        if self._needs_reset:
            raise RuntimeError("call reset() before step() (and after an episode ends)")
        if type(action) is np.ndarray and action.shape == (2,) and action.dtype in _FAST_DTYPES:
            a0, a1 = action.tolist()  # the common case, fast: Python floats
        else:  # as the vector env converts a batch (BatchCore.check_actions): to float64
            a = np.asarray(action)
            if a.shape != (2,) or a.dtype.kind not in "fiub":
                raise ValueError(f"expected a real-valued action of shape (2,), got {action!r}")
            a0, a1 = a.astype(np.float64).tolist()
        if not (math.isfinite(a0) and math.isfinite(a1)):
            raise ValueError(f"action contains NaN or inf: {[a0, a1]}")
        core = self.core
        res = core.step_one(a0, a1)
        terminated = res[_FLAG] != 0.0
        truncated = res[_TRUNCATED] != 0.0
        info = core.step_info(0, res)
        if terminated or truncated:
            info["metrics"] = core.metrics(0)
            self._needs_reset = True
        if self.render_mode is not None:
            self._history.append(core.TRACE[0, : int(res[R.ticks])].copy())
            self._strip.append(self._strip_values(res))
            if self.render_mode == "human":
                self.render()
        return core.observe_one(), res[R.reward], terminated, truncated, info

    def last_step_traces(self) -> dict[str, np.ndarray]:
        """The 1 kHz traces of the last step's ticks (true and measured signals)."""
        rows = self.core.TRACE[0, : int(self.core.RES[0, R.ticks])]
        return {name: rows[:, i].copy() for i, name in enumerate(TRACE_NAMES)}

    # ------------------------------------------------------------------ rendering

    def traces(self) -> dict[str, np.ndarray]:
        """1 kHz traces of the episode so far (recorded only when rendering)."""
        if not self._history:
            return {name: np.zeros(0) for name in TRACE_NAMES}
        rows = np.concatenate(self._history)
        return {name: rows[:, i] for i, name in enumerate(TRACE_NAMES)}

    def _strip_values(self, res: list[float]) -> tuple[float, float]:
        """(F_L - F_Ld)/delta and (xd_dot - x2)/v_ref at a step's last tick (the frame's)."""
        core = self.core
        f_ld = res[R.load_force_nominal]
        delta = floored_half_width(core.imp.delta_frac, f_ld, core.weights.delta_floor)
        return ((res[R.load_force] - f_ld) / delta,
                (res[R.velocity_command] - res[R.velocity]) / core.E[0, E.v_ref])

    def frame(self) -> np.ndarray:
        """The ``rgb_array`` frame of the episode so far (:mod:`hydro_env.frame`)."""
        from .frame import WIDTH, draw_frame

        done = len(self._strip)
        strip = np.asarray(self._strip[-WIDTH:], dtype=float).reshape(-1, 2)  # what is drawn
        steps = max(self.max_episode_steps, 1)
        dt = self.core.agent_dt
        return draw_frame(strip[:, 0], strip[:, 1], done / steps, time_s=done * dt,
                          duration_s=steps * dt, agent_dt=dt,
                          title=self.scenario.name if self.scenario else "", steps=done)

    def render(self) -> np.ndarray | None:
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' "
                            "or 'human' to gym.make")
            return None
        img = self.frame()
        if self.render_mode == "rgb_array":
            return img
        import matplotlib.pyplot as plt  # only for a window, and only when asked

        if self._figure is None or not plt.fignum_exists(self._figure.number):
            self._figure = plt.figure("HydroImpedance-v2", figsize=(6.96, 4.32))  # 1.5 px a pixel
            ax = self._figure.add_axes((0, 0, 1, 1))
            ax.set_axis_off()
            self._image = ax.imshow(img)
            plt.show(block=False)
        else:
            self._image.set_data(img)
        self._title()
        self._figure.canvas.draw_idle()
        plt.pause(0.001)
        return None

    def _title(self) -> None:
        sc = self.scenario
        t = self.core.C[0, C.tick] * self.core.sim.dt_control
        self._figure.canvas.manager.set_window_title(
            f"HydroImpedance-v2 {sc.name if sc else ''}: t = {t:.2f} s "
            "(red: force deviation over its green band; blue: velocity error)")

    def close(self) -> None:
        if self._figure is not None:
            import matplotlib.pyplot as plt

            plt.close(self._figure)
            self._figure = None


#: action dtypes whose ``tolist()`` gives Python floats (every other real dtype, the integers
#: and ``longdouble`` included, is converted to float64 first, as the vector env does)
_FAST_DTYPES = (np.dtype(np.float32), np.dtype(np.float64))


def _preference_option(options: dict[str, Any] | None, n: int | None = None) -> Any:
    """The preference of ``reset``'s ``options`` (its only key): None without one; one
    number, or with ``n`` environments also one per environment."""
    if not options:
        return None
    unknown = sorted(set(options) - {"preference"})
    if unknown:
        raise ValueError(f"unknown reset options {unknown}; the only option is 'preference', a "
                         "number in [0, 1] (the trade-off, EnvConfig.preference)")
    value = options["preference"]
    if n is not None and np.ndim(value) == 1:
        if np.shape(value) != (n,):
            raise ValueError(f"options['preference'] must be one number or {n}, one per "
                             f"environment, got shape {np.shape(value)}")
        values = list(value)
        bad = [i for i, v in enumerate(values) if not is_preference(v)]
        if bad:  # every one checked before any environment is reset
            raise ValueError(f"options['preference'][{bad[0]}] must be a number in [0, 1], got "
                             f"{quoted(values[bad[0]])}")
        return [float(v) for v in values]
    if np.ndim(value) != 0:
        raise ValueError(f"options['preference'] must be a number in [0, 1], got {quoted(value)}")
    if not is_preference(value):
        raise ValueError(f"options['preference'] must be a number in [0, 1], got {quoted(value)}")
    return value


def _vector_seeds(seed: Any, n: int) -> list[int | None]:
    """The seed of each of ``n`` environments: None for all, one integer s (s + i for the
    i-th), or a sequence of ``n`` integers or None; anything else is refused first, with the
    form it should take (a float seed gave "object of type 'float' has no len()")."""
    def whole(s: Any) -> bool:
        return bool(isinstance(s, (int, np.integer)) and not isinstance(s, (bool, np.bool_))
                    and s >= 0)

    if seed is None:
        return [None] * n
    if whole(seed):
        return [int(seed) + i for i in range(n)]
    if isinstance(seed, (list, tuple, np.ndarray)) and len(seed) == n \
            and all(s is None or whole(s) for s in seed):
        return [None if s is None else int(s) for s in seed]
    raise TypeError(f"seed must be None, a whole number >= 0, or a list of {n} of them (or "
                    f"None), one per environment; got {quoted(seed)}")


class HydroImpedanceVectorEnv(VectorEnv):
    """``num_envs`` actuators advanced by one compiled, parallel call per step.

    Created by ``gym.make_vec("HydroImpedance-v2", num_envs=N,
    vectorization_mode="vector_entry_point", **env_kwargs)``. Takes the arguments
    of :class:`HydroImpedanceEnv` (without ``render_mode``). Environment i seeded
    with ``reset(seed=s)`` behaves exactly as a single ``HydroImpedanceEnv`` reset
    with seed s + i (a list of seeds sets each one).

    ``autoreset_mode`` (an ``AutoresetMode`` or its value) chooses Gymnasium's convention;
    it is passed as an env argument, ``gym.make_vec(..., vectorization_mode=
    "vector_entry_point", autoreset_mode=AutoresetMode.SAME_STEP)``, because
    ``make_vec`` refuses ``vector_kwargs`` for a vector entry point:

    - ``NEXT_STEP`` (default): the step after an episode ended resets that
      environment (its action is ignored, its reward is 0). ``infos["metrics"]``
      (masked by ``infos["_metrics"]``) holds the metrics of the episodes that just ended.
    - ``SAME_STEP`` (what torchrl expects): an environment whose episode ends is reset
      within the same step and returns its first observation; the last observation
      and the step's info are in ``infos["final_obs"]`` and ``infos["final_info"]``
      (masked by ``_final_obs`` / ``_final_info``; the metrics are
      ``infos["final_info"]["metrics"]``), as ``SyncVectorEnv`` does.

    Either way, ``infos`` holds arrays of the single env's ``info`` entries, and every
    environment's episodes are bit for bit those of a single env.
    """

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}
    #: the autoreset modes offered
    AUTORESET_MODES = (AutoresetMode.NEXT_STEP, AutoresetMode.SAME_STEP)

    def __init__(self, num_envs: int = 1, *, config: ConfigLike = None,
                 render_mode: str | None = None,
                 autoreset_mode: str | AutoresetMode = AutoresetMode.NEXT_STEP,
                 **overrides: Any) -> None:
        if render_mode is not None:
            raise ValueError("the native vector env does not render; use HydroImpedanceEnv")
        try:
            mode = AutoresetMode(autoreset_mode)
        except ValueError:
            mode = None
        if mode not in self.AUTORESET_MODES:
            offered = ", ".join(f"{m.name} ({m.value!r})" for m in self.AUTORESET_MODES)
            raise ValueError(f"autoreset_mode must be one of {offered}, got {autoreset_mode!r}")
        self.autoreset_mode = mode
        self.metadata = {**type(self).metadata, "autoreset_mode": mode}
        self.core = BatchCore(num_envs, config=config, **overrides)
        self.config = self.core.config
        self.num_envs = self.core.num_envs
        self.render_mode = None
        self.single_observation_space = observation_space(self.config.observation)
        self.single_action_space = action_space()
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._autoreset = np.zeros(self.num_envs, dtype=bool)
        self._reset_done = False

    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict[str, Any] | None = None) -> tuple[np.ndarray, dict[str, Any]]:
        n = self.num_envs
        pref = _preference_option(options, n)  # for this reset's episodes (not the autoresets)
        prefs = pref if isinstance(pref, list) else [pref] * n
        seeds = _vector_seeds(seed, n)
        if isinstance(seed, (int, np.integer)):
            self._np_random, self._np_random_seed = seeding.np_random(int(seed))
        for i, s in enumerate(seeds):
            rng, _ = seeding.np_random(s)
            self.core.reset_env(i, rng, preference=prefs[i])
        self._autoreset[:] = False
        self._reset_done = True
        return self.core.observe(), {}

    def step(self, actions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray,
                                                 dict[str, Any]]:
        if not self._reset_done:
            raise RuntimeError("call reset() before step()")
        core = self.core
        active = ~self._autoreset
        a = core.check_actions(actions, active)
        for i in np.flatnonzero(self._autoreset):
            core.reset_env(int(i), core.rng(int(i)))
        if active.any():
            core.step(a, active)
        rewards = np.where(active, core.RES[:, R.reward], 0.0)
        terminated = active & core.terminated()
        truncated = active & core.truncated()
        done = terminated | truncated
        if self.autoreset_mode is AutoresetMode.NEXT_STEP:
            infos = self._infos(active, done)
            self._autoreset = done
            return core.observe(), rewards, terminated, truncated, infos
        # SAME_STEP: the ended episodes' last observation and info go to final_obs and
        # final_info, and their environments start again at once
        infos = self._infos(active & ~done, np.zeros_like(done))
        if done.any():
            final_obs = np.where(done[:, None], core.observe(), np.float32(0.0))
            infos["final_info"] = self._infos(done, done)
            infos["_final_info"] = done.copy()
            for i in np.flatnonzero(done):
                core.reset_env(int(i), core.rng(int(i)))
            infos["final_obs"] = final_obs
            infos["_final_obs"] = done.copy()
        return core.observe(), rewards, terminated, truncated, infos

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
            metrics = {name: np.zeros(self.num_envs) for name in METRIC_NAMES}  # one array per metric
            for i in np.flatnonzero(done):
                for name, value in core.metrics(int(i)).items():
                    metrics[name][i] = value
            infos["metrics"] = metrics
            infos["_metrics"] = done.copy()
        return infos
