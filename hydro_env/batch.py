"""The batched environment core: N actuators advanced in lockstep by one compiled call.

:class:`BatchCore` owns the packed state of N environments and one random
generator per environment. The single environment (:class:`hydro_env.env.HydroImpedanceEnv`),
the Gymnasium vector environment and the SB3 ``VecEnv`` all run on it, so N
environments seeded alike give exactly what N single environments give.

Per environment, random numbers are drawn in this order: at reset the scenario
sample (randomized scenarios only), the three pressure-sensor offsets, then a
chunk of :data:`NOISE_CHUNK` ticks of sensor noise; during the episode a fresh
chunk whenever the current one is used up. With ideal sensors nothing is drawn
but the scenario.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from . import _kernel
from ._layout import (
    A_EADJ2,
    A_EV2,
    A_N,
    A_NOUT,
    A_REWARD,
    A_STEPS,
    A_U2,
    A_VIOL2,
    A_VIOLMAX,
    B_ACC,
    B_APREV,
    B_C,
    B_DIST,
    B_E,
    B_FZ,
    B_GP,
    B_IMP,
    B_LOAD,
    B_MP,
    B_NSUB,
    B_OBS,
    B_OFF,
    B_P,
    B_RES,
    B_USEFZ,
    B_VEL,
    B_X,
    E_AMAX,
    E_BCMAX,
    E_BCMIN,
    E_DELTAFRAC,
    E_DFLMAX,
    E_DFLOOR,
    E_DFMAX,
    E_DFMIN,
    E_DURATION,
    E_LOGACT,
    E_MCMAX,
    E_MCMIN,
    E_PENALTY,
    E_SAT,
    E_UMAX,
    E_VMAX,
    E_VMIN,
    E_VREF,
    E_WA,
    E_WF,
    E_WV,
    N_BLOCK,
    N_TR,
    R_ACTION,
    R_COST,
    R_FL,
    R_FLAG,
    R_FLD,
    R_FORCE,
    R_U,
    R_V,
    R_VADJ,
    R_VCMD,
    R_VEL,
    TR_ACMD,
    TR_FLD,
    TR_FLM,
    TR_U,
    TR_VADJ,
    TR_VCMD,
    TR_VM,
)
from .action import ActionMap
from .core import in_loop_schedule, initial_controller_state, pack_gains, pack_plant, start_state
from .impedance import nominal_load_force
from .metrics import RewardWeights, reference_velocity
from .params import ActuatorParams, EdobcParams, ImpedanceParams, SensorParams, SimParams
from .plant import relief_force
from .randomize import ScenarioDistribution, load_scenario_source, sample_scenario
from .scenario import Scenario
from .sensors import N_NOISE, N_OFFSETS

#: Batches at least this large step in parallel threads; smaller ones serially.
PARALLEL_MIN = 8
#: Ticks of sensor noise drawn at a time per environment.
NOISE_CHUNK = 1000

#: The entries of a step's ``info`` and their columns in the per-step results (``R_*``):
#: reward components, the safety cost, and the raw signals at the step's last tick.
INFO_COLUMNS = {"reward_velocity": R_VEL, "reward_force": R_FORCE, "reward_action": R_ACTION,
                "cost": R_COST, "velocity_command": R_VCMD, "velocity_adjusted": R_VADJ,
                "velocity": R_V, "load_force": R_FL, "load_force_nominal": R_FLD, "valve": R_U}


_INFO_KEYS = tuple(INFO_COLUMNS)
_INFO_COLS = list(INFO_COLUMNS.values())


class BatchCore:
    """N closed-loop actuators in lockstep.

    Args:
        num_envs: number of actuators.
        scenario: built-in name, YAML path, :class:`Scenario` or :class:`ScenarioDistribution`.
        impedance: False gives plain EDOBC (the action is then ignored).
        sensor_noise: False gives ideal sensors; None defers to the scenario.
        agent_dt: scheduler period, s; a whole multiple of the 1 ms control period.
        weights: reward weights.
        termination_penalty: subtracted from the reward of a terminating step.
        impedance_params: action ranges and fuzzy scaling (default ``configs/impedance.yaml``).
        inner_scheduler: an in-loop scheduler (an object with ``pack()``, e.g.
            ``baselines.FuzzyScheduler()``) that sets (m_c, b_c) at every 1 ms tick inside
            the compiled loop; the action is then ignored.
        action_range: ``"wide"`` (log-scaled, the default), ``"paper"`` (Table 5, linear)
            or an :class:`~hydro_env.action.ActionMap`.
    """

    def __init__(self, num_envs: int, scenario: str | Path | Scenario | ScenarioDistribution = "train",
                 impedance: bool = True, sensor_noise: bool | None = True, agent_dt: float = 0.01,
                 weights: RewardWeights | None = None, termination_penalty: float = 100.0,
                 impedance_params: ImpedanceParams | None = None,
                 inner_scheduler: object | None = None,
                 action_range: str | ActionMap = "wide") -> None:
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}")
        self.sim = SimParams.default()
        dt = self.sim.dt_control
        if not (isinstance(agent_dt, (int, float)) and math.isfinite(agent_dt) and agent_dt > 0):
            raise ValueError(f"agent_dt must be a positive number of seconds, got {agent_dt!r}")
        ticks = agent_dt / dt
        if abs(ticks - round(ticks)) > 1e-6 or round(ticks) < 1:
            raise ValueError(f"agent_dt = {agent_dt} s must be a whole multiple of the control "
                             f"period {dt} s")
        if not (math.isfinite(termination_penalty) and termination_penalty >= 0.0):
            raise ValueError(f"termination_penalty must be >= 0, got {termination_penalty}")
        self.num_envs = int(num_envs)
        self.n_ticks = int(round(ticks))
        self.agent_dt = self.n_ticks * dt
        self.source = load_scenario_source(scenario)
        self.impedance = bool(impedance)
        self.sensor_noise = sensor_noise
        self.weights = weights or RewardWeights()
        self.penalty = float(termination_penalty)
        self.imp = impedance_params or ImpedanceParams.default()
        self.action_map = ActionMap.named(action_range, self.imp)
        self.model = ActuatorParams.default()
        self.gains = EdobcParams.default()
        self.sensors_base = SensorParams.default()
        n = self.num_envs
        # one contiguous float64 block per environment; the named arrays are views into it
        self.S = np.zeros((n, N_BLOCK))
        self.NOISE = np.zeros((n, max(NOISE_CHUNK, self.n_ticks), N_NOISE))
        self.NIDX = np.zeros(n, dtype=np.int64)
        self.TRACE = np.zeros((n, self.n_ticks, N_TR))
        self._make_views()
        self.MP[:] = pack_plant(self.model)
        self.S[:, B_IMP] = float(self.impedance)
        self.inner_scheduler = inner_scheduler
        if inner_scheduler is not None:
            fz = in_loop_schedule(inner_scheduler)
            if fz is None:
                raise ValueError("inner_scheduler must have a pack() method (e.g. "
                                 "baselines.FuzzyScheduler())")
            self.S[:, B_FZ:B_FZ + fz.size] = fz
            self.S[:, B_USEFZ] = 1.0
        self.noisy = np.zeros(n, dtype=bool)
        self.steps = np.zeros(n, dtype=np.int64)
        self.max_steps = np.zeros(n, dtype=np.int64)
        self.scenarios: list[Scenario | None] = [None] * n
        self.rngs: list[np.random.Generator | None] = [None] * n


    def _make_views(self) -> None:
        """The named parts of the per-environment blocks, as numpy views into ``S``."""
        self.X = self.S[:, B_X:B_C]
        self.C = self.S[:, B_C:B_P]
        self.P = self.S[:, B_P:B_MP]
        self.MP = self.S[:, B_MP:B_GP]
        self.GP = self.S[:, B_GP:B_VEL]
        self.VEL = self.S[:, B_VEL:B_LOAD]
        self.LOAD = self.S[:, B_LOAD:B_DIST]
        self.DIST = self.S[:, B_DIST:B_OFF]
        self.OFF = self.S[:, B_OFF:B_APREV]
        self.APREV = self.S[:, B_APREV:B_E]
        self.E = self.S[:, B_E:B_ACC]
        self.ACC = self.S[:, B_ACC:B_RES]
        self.RES = self.S[:, B_RES:B_OBS]
        self.OBS = self.S[:, B_OBS:B_NSUB]
        # views of slot 0 for the single environment's fast path
        self._s0, self._noise0, self._trace0 = self.S[0], self.NOISE[0], self.TRACE[0]

    def __getstate__(self) -> dict[str, object]:
        # views are not pickled as views; rebuild them on load
        skip = {"X", "C", "P", "MP", "GP", "VEL", "LOAD", "DIST", "OFF", "APREV", "E", "ACC", "RES",
                "OBS", "_s0", "_noise0", "_trace0"}
        return {k: v for k, v in self.__dict__.items() if k not in skip}

    def __setstate__(self, state: dict[str, object]) -> None:
        self.__dict__.update(state)
        self._make_views()

    # ------------------------------------------------------------------ episodes

    def max_episode_steps(self, scenario: Scenario) -> int:
        """Steps of an episode of ``scenario``: floor(duration / agent_dt)."""
        return max(1, int(math.floor(scenario.duration / self.agent_dt + 1e-9)))

    def reset_env(self, i: int, rng: np.random.Generator) -> np.ndarray:
        """Start a new episode in slot ``i`` drawing from ``rng``; returns its observation."""
        sc = sample_scenario(self.source, rng)
        plant = sc.actuator()
        noise_on = self.sensor_noise
        if noise_on is None:
            noise_on = bool(sc.sensors.get("noise", self.sensors_base.noise))
        sensors = self.sensors_base.replace(noise=bool(noise_on))
        b2_nom = self.model.b2(sc.load_nominal)
        f_max = relief_force(self.model)
        self.rngs[i] = rng
        self.scenarios[i] = sc
        self.noisy[i] = sensors.noise
        x0, v0 = start_state(sc, plant)
        self.X[i] = x0
        self.C[i] = initial_controller_state(self.gains, b2_nom, v0, sensors, self.sim.dt_control)
        self.P[i] = pack_plant(plant)
        self.GP[i] = pack_gains(self.gains, sensors, self.imp, self.sim.dt_control, b2_nom, f_max)
        self.VEL[i] = sc.velocity.pack()
        self.LOAD[i] = sc.load.pack()
        self.DIST[i] = sc.disturbance.profile().pack()
        self.S[i, B_NSUB] = self.sim.substeps_for(plant)
        if sensors.noise:
            self.OFF[i] = sensors.pressure_offset * rng.uniform(-1.0, 1.0, N_OFFSETS)
            self.NOISE[i] = rng.standard_normal(self.NOISE[i].shape)
        else:
            self.OFF[i] = 0.0
            self.NOISE[i] = 0.0
        self.NIDX[i] = 0
        self.APREV[i] = 0.0
        self.ACC[i] = 0.0
        self.RES[i] = 0.0
        self.steps[i] = 0
        self.max_steps[i] = self.max_episode_steps(sc)
        e = self.E[i]
        imp = self.imp
        e[E_WV], e[E_WF], e[E_WA] = self.weights.w_v, self.weights.w_F, self.weights.w_a
        e[E_VREF] = reference_velocity(sc.velocity_nominal, self.weights)
        e[E_DFLOOR] = self.weights.delta_floor
        e[E_DELTAFRAC] = imp.delta_frac
        e[E_VMIN], e[E_VMAX] = imp.v_min, imp.v_max
        e[E_DFMIN], e[E_DFMAX] = imp.dFdt_min, imp.dFdt_max
        e[E_DFLMAX] = imp.dF_Lmax
        am = self.action_map
        e[E_MCMIN], e[E_MCMAX] = am.m_c
        e[E_BCMIN], e[E_BCMAX] = am.b_c
        e[E_LOGACT] = float(am.log)
        e[E_SAT] = self.weights.saturation
        e[E_UMAX] = self.model.u_max
        e[E_DURATION] = self.max_steps[i] * self.agent_dt
        e[E_PENALTY] = self.penalty
        e[E_AMAX] = imp.v_max  # acceleration commands are scaled by v_max per second
        # the observation before the first tick: the sensors have seen nothing yet, so the
        # force reads the start's chamber pressure plus the offset, and the velocity
        # estimate is the start's velocity (0 at rest)
        row = np.zeros(N_TR)
        v_cmd, a_cmd, _ = sc.velocity.evaluate(0.0)
        row[TR_VCMD] = v_cmd
        row[TR_VADJ] = v_cmd
        row[TR_ACMD] = a_cmd
        row[TR_VM] = v0
        row[TR_U] = x0[5]  # the valve command that holds a steady start (0 at rest)
        row[TR_FLD] = nominal_load_force(v_cmd, b2_nom, f_max)
        row[TR_FLM] = self.model.A_L * (x0[4] + self.OFF[i, 2])
        _kernel.fill_obs(row, self.APREV[i], 0.0, e, self.OBS[i])
        return self.OBS[i]

    # ------------------------------------------------------------------ stepping

    def check_actions(self, actions: np.ndarray, rows: Sequence[int] | np.ndarray | None = None
                      ) -> np.ndarray:
        """Actions as a float64 (N, 2) array; NaN or inf raises ``ValueError``."""
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != (self.num_envs, 2):
            if a.size == 2 * self.num_envs:
                a = a.reshape(self.num_envs, 2)
            else:
                raise ValueError(f"expected actions of shape ({self.num_envs}, 2), got {a.shape}")
        check = a if rows is None else a[rows]
        if not np.all(np.isfinite(check)):
            raise ValueError(f"action contains NaN or inf: {check.tolist()}")
        return a

    def _refill_noise(self, active: np.ndarray) -> None:
        exhausted = active & (self.NIDX + self.n_ticks > self.NOISE.shape[1])
        if not exhausted.any():
            return
        for i in np.flatnonzero(exhausted):
            if self.noisy[i]:  # ideal sensors read zeros: only the index wraps
                self.NOISE[i] = self.rngs[i].standard_normal(self.NOISE[i].shape)
            self.NIDX[i] = 0

    def step(self, actions: np.ndarray, active: np.ndarray) -> None:
        """Advance the ``active`` environments by one agent step (results in OBS, RES, ...)."""
        self._refill_noise(active)
        # small batches do not pay for waking the thread pool
        step = _kernel.env_step_blocks if self.num_envs >= PARALLEL_MIN else _kernel.env_step_blocks_serial
        step(self.S, self.NOISE, self.NIDX, self.n_ticks, actions, self.TRACE, active)
        self.NIDX[active] += self.n_ticks
        self.steps[active] += 1

    def step_one(self, a0: float, a1: float) -> None:
        """:meth:`step` for slot 0 alone, without the parallel dispatch (single env)."""
        j = int(self.NIDX[0])
        if j + self.n_ticks > self._noise0.shape[0]:
            if self.noisy[0]:
                self._noise0[:] = self.rngs[0].standard_normal(self._noise0.shape)
            j = 0
        _kernel.env_step_block(self._s0, self._noise0, j, self.n_ticks, a0, a1, self._trace0)
        self.NIDX[0] = j + self.n_ticks
        self.steps[0] += 1

    def terminated(self) -> np.ndarray:
        """True where the last step reached an end stop or a non-physical state."""
        return self.RES[:, R_FLAG] != 0

    def truncated(self) -> np.ndarray:
        """True where the last step reached the scenario's time limit (and did not terminate)."""
        return (self.steps >= self.max_steps) & ~self.terminated()

    # ------------------------------------------------------------------ reporting

    def step_info(self, i: int, res: list[float] | None = None) -> dict[str, float]:
        """``info`` of slot ``i``'s last step: reward components, cost, raw signals.

        ``res`` is ``self.RES[i].tolist()`` when the caller already has it.
        """
        if res is None:
            res = self.RES[i].tolist()
        return {key: res[col] for key, col in INFO_COLUMNS.items()}

    def step_infos(self) -> list[dict[str, float]]:
        """:meth:`step_info` of every slot (one list of dicts, as SB3 wants it)."""
        rows = self.RES[:, _INFO_COLS].tolist()
        return [dict(zip(_INFO_KEYS, row, strict=True)) for row in rows]

    def metrics(self, i: int) -> dict[str, float]:
        """Episode metrics of slot ``i``'s episode so far."""
        acc = self.ACC[i].tolist()
        n = max(acc[A_N], 1.0)
        return {
            "velocity_rmse_mm_s": 1e3 * math.sqrt(acc[A_EV2] / n),
            "velocity_rmse_adjusted_mm_s": 1e3 * math.sqrt(acc[A_EADJ2] / n),
            "force_violation_rms_kN": 1e-3 * math.sqrt(acc[A_VIOL2] / n),
            "force_violation_peak_kN": 1e-3 * acc[A_VIOLMAX],
            "time_out_of_band_frac": acc[A_NOUT] / n,
            "valve_rms_V": math.sqrt(acc[A_U2] / n),
            "cost": -acc[A_REWARD] / max(acc[A_STEPS], 1.0),
        }


