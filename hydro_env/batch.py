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
from collections import OrderedDict
from collections.abc import Sequence
from typing import Any

import numpy as np

from . import _kernel
from ._layout import ACCUM, BLOCK, ENV, INFO_START, N_BLOCK, N_TR, RESULT, TR, R
from .action import ActionMap
from .config import PREFERENCE_DRAW, ConfigLike, EnvConfig, is_preference, preference_of, weights_of
from .episode import (
    LoopSetup,
    draw_sensor_errors,
    episode_sensors,
    first_row,
    pack_in_loop_table,
    pack_loop,
    pack_plant,
    set_in_loop_table,
    start_state,
)
from .features import TAU_FAST, TAU_SLOW, check_observation, obs_index, pole
from .metrics import RewardWeights, metrics_from_sums, reference_velocity
from .params import ActuatorParams, EdobcParams, ImpedanceParams, SensorParams, SimParams
from .randomize import ScenarioDistribution, load_scenario_source, sample_scenario
from .scenario import Scenario
from .sensors import N_NOISE

_env_step = _kernel.env_step

#: Batches at least this large step in parallel threads; smaller ones serially.
PARALLEL_MIN = 8

#: The compiled batch steps: ``"lanes"`` (the default) steps the environments in groups of
#: ``_kernel.LANES`` in lock-step, one group per thread at a time; ``"scalar"``, the kernel
#: before lanes, one environment per thread at a time (kept for ``bench_env --compare`` and
#: the tests that hold the two equal, which select it with :meth:`BatchCore.use_kernel`; it
#: is not an environment argument). Both give the same results bit for bit. Each: (serial
#: step, parallel step, the batch size from which the parallel one is used).
KERNELS: dict[str, tuple[Any, Any, int]] = {
    "lanes": (_kernel.env_step_blocks_lanes_serial, _kernel.env_step_blocks_lanes,
              _kernel.LANES + 1),
    "scalar": (_kernel.env_step_blocks_serial, _kernel.env_step_blocks, PARALLEL_MIN),
}
#: Ticks of sensor noise drawn at a time per environment.
NOISE_CHUNK = 1000
#: Noise chunks a core remembers by the generator state they were drawn from (32 KB each).
NOISE_MEMO = 64

#: The entries of a step's ``info`` and their columns in the per-step results (layout
#: ``_layout.RESULT``, from ``INFO_START`` on): reward components, the safety cost, and the
#: raw signals at the step's last tick.
INFO_COLUMNS = {key: INFO_START + k for k, key in enumerate(RESULT.names[INFO_START:])}

INFO_KEYS = tuple(INFO_COLUMNS)

_E = ENV.ix  # the environment settings' slots


def check_starts(source: Scenario | ScenarioDistribution, seeds: Sequence[int]) -> None:
    """Raise ``ValueError`` (naming the seed) unless every episode of ``source`` at ``seeds``
    can start: the same scenario draw a reset makes, its steady start and its substeps.

    A scenario without a steady state (a command the valve cannot pass against its load)
    or a plant too stiff for the substep cap is then found before anything is computed.
    """
    from gymnasium.utils import seeding

    sim = SimParams.default()
    fixed = not isinstance(source, ScenarioDistribution)
    for seed in ([0] if fixed else seeds):
        rng, _ = seeding.np_random(int(seed))
        sc = sample_scenario(source, rng)
        plant = sc.actuator()
        where = f"scenario {sc.name}" + ("" if fixed else f", seed {seed}")
        try:
            start_state(sc, plant)
            sim.substeps_for(plant)
        except ValueError as exc:
            raise ValueError(f"{where}: {exc}") from None


class BatchCore:
    """N closed-loop actuators in lockstep.

    Args:
        num_envs: number of actuators.
        config: the environment's :class:`~hydro_env.config.EnvConfig` (default
            ``EnvConfig()``, the registered defaults).
        **overrides: fields of the config to replace (``scenario``, ``agent_dt`` ...).

    The config's ``scenario`` is loaded here (a built-in name, a YAML path, a
    :class:`Scenario` or a :class:`ScenarioDistribution`), its ``action_range`` resolved
    to an :class:`~hydro_env.action.ActionMap`, and its ``observation`` kind to the
    entries :meth:`observe` gives (``hydro_env.features``). With an ``in_loop_table``
    (an object with ``in_loop_table()``, e.g. ``hydro_env.baselines.FuzzyScheduler()``), it sets
    (m_c, b_c) at every 1 ms tick inside the compiled loop and the action is ignored.
    """

    #: the compiled batch step, a key of :data:`KERNELS` (:meth:`use_kernel` selects another)
    kernel: str = "lanes"

    def __init__(self, num_envs: int, *, config: ConfigLike = None, **overrides: Any) -> None:
        cfg = EnvConfig.make(config, **overrides)
        self.config = cfg
        self.observation = check_observation(cfg.observation)
        self.obs_index = obs_index(cfg.observation)
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive integer, got {num_envs!r}")
        self.sim = SimParams.default()
        dt = self.sim.dt_control
        ticks = cfg.agent_dt / dt
        if abs(ticks - round(ticks)) > 1e-6 or round(ticks) < 1:
            raise ValueError(f"agent_dt = {cfg.agent_dt} s must be a whole multiple of the "
                             f"control period {dt} s")
        self.num_envs = int(num_envs)
        self.n_ticks = int(round(ticks))
        self.agent_dt = self.n_ticks * dt
        self.source = load_scenario_source(cfg.scenario)
        self.impedance = bool(cfg.impedance)
        self.sensor_noise = None if cfg.sensor_noise is None else bool(cfg.sensor_noise)
        self.weights = cfg.weights()
        self.imp = cfg.impedance_params or ImpedanceParams.default()
        self.action_map = ActionMap.named(cfg.action_range, self.imp)
        self.model = ActuatorParams.default()
        self.gains = EdobcParams.default()
        self.sensors_base = SensorParams.default()
        n = self.num_envs
        # one contiguous float64 block per environment; the named arrays are views into it
        self.S = np.zeros((n, N_BLOCK))
        self.NOISE = np.zeros((n, max(NOISE_CHUNK, self.n_ticks), N_NOISE))
        self.NIDX = np.zeros(n, dtype=np.int64)
        self._j0 = 0  # slot 0's noise index on the single-env path (step_one)
        self.TRACE = np.zeros((n, self.n_ticks, N_TR))
        self._make_views()
        self.MP[:] = pack_plant(self.model)
        self.in_loop_table = in_loop_table = cfg.in_loop_table
        fz = None
        if in_loop_table is not None:
            fz = pack_in_loop_table(in_loop_table)
            if fz is None:
                raise ValueError("in_loop_table must have a in_loop_table() method (e.g. "
                                 "hydro_env.baselines.FuzzyScheduler())")
        set_in_loop_table(self.S, self.impedance, fz)
        self.noisy = np.zeros(n, dtype=bool)
        self.max_steps = np.zeros(n, dtype=np.int64)
        self.scenarios: list[Scenario | None] = [None] * n
        self.rngs: list[np.random.Generator | None] = [None] * n
        #: noise chunks by the generator state they were drawn from (draw_noise)
        self._noise_memo: OrderedDict[str, tuple[np.ndarray, Any]] = OrderedDict()


    def _make_views(self) -> None:
        """The named parts of the per-environment blocks, as numpy views into ``S``."""
        self.parts = BLOCK.views(self.S)
        self.X, self.C, self.P, self.MP = self.parts.x, self.parts.c, self.parts.p, self.parts.mp
        self.OFF, self.APREV, self.E = self.parts.off, self.parts.a_prev, self.parts.e
        self.ACC, self.RES, self.OBS = self.parts.acc, self.parts.res, self.parts.obs
        self.FEAT = self.parts.feat
        # views of slot 0 for the single environment's fast path
        self._s0, self._noise0, self._trace0 = self.S[0], self.NOISE[0], self.TRACE[0]
        self._obs0, self._res0, self._noise_len = self.OBS[0], self.RES[0], self.NOISE.shape[1]

    _VIEWS = ("parts", "X", "C", "P", "MP", "OFF", "APREV", "E", "ACC", "RES", "OBS", "FEAT", "_s0",
              "_noise0", "_trace0", "_obs0", "_res0", "_noise_len")

    def __getstate__(self) -> dict[str, object]:
        # views are not pickled as views; rebuild them on load (the noise memo starts empty)
        return {k: v for k, v in self.__dict__.items()
                if k not in self._VIEWS and k != "_noise_memo"}

    def __setstate__(self, state: dict[str, object]) -> None:
        self.__dict__.update(state)
        self._noise_memo = OrderedDict()
        self._make_views()

    # ------------------------------------------------------------------ episodes

    def max_episode_steps(self, scenario: Scenario | ScenarioDistribution) -> int:
        """Steps of an episode of ``scenario``: floor(duration / agent_dt).

        Raises:
            ValueError: when ``agent_dt`` is longer than the episode.
        """
        steps = int(math.floor(scenario.duration / self.agent_dt + 1e-9))
        if steps < 1:
            raise ValueError(f"agent_dt = {self.agent_dt} s is longer than scenario "
                             f"{scenario.name}'s duration of {scenario.duration} s")
        return steps

    def reset_env(self, i: int, rng: np.random.Generator, preference: float | None = None
                  ) -> np.ndarray:
        """Start a new episode in slot ``i`` drawing from ``rng``; returns its observation.

        ``preference``: the episode's trade-off lambda in [0, 1] (its weights
        ``weights_of(lambda)``); None: the config's, or with ``preference="random"`` a draw
        from :data:`~hydro_env.config.PREFERENCE_DRAW`, made after the episode's other draws.
        """
        if preference is not None and not is_preference(preference):
            raise ValueError(f"preference must be a number in [0, 1], got {preference!r}")
        cfg = self.config
        if preference is not None and cfg.preference is None and (
                (cfg.w_v, cfg.w_F) != (RewardWeights.w_v, RewardWeights.w_F)):
            # the same refusal as EnvConfig(preference=..., w_v=...): one or the other
            raise ValueError(f"options['preference'] sets w_v and w_F (w_v = 2(1 - preference), "
                             f"w_F = 2 preference), and this environment was made with "
                             f"w_v={cfg.w_v!r}, w_F={cfg.w_F!r}; give one or the other")
        sc = sample_scenario(self.source, rng)
        plant = sc.actuator()
        sensors = episode_sensors(self.sensors_base, sc, self.sensor_noise)
        b2_nom = self.model.b2(sc.load_nominal)
        self.rngs[i] = rng
        self.scenarios[i] = sc
        self.noisy[i] = sensors.noise
        x0, v0 = start_state(sc, plant)
        offsets, _ = draw_sensor_errors(rng, sensors, 0)  # the offsets, then the noise
        if sensors.noise:
            self.draw_noise(i, rng)
        else:
            self.NOISE[i] = 0.0
        pack_loop(self.S[i], LoopSetup(sc, plant, self.model, self.gains, sensors, self.imp,
                                       self.sim, x0, v0, offsets))
        self.NIDX[i] = 0
        self.APREV[i] = 0.0
        self.ACC[i] = 0.0
        self.RES[i] = 0.0
        if i == 0:
            self._j0 = 0
        self.max_steps[i] = self.max_episode_steps(sc)
        self.E[i] = self.env_settings(sc, int(self.max_steps[i]))
        if preference is None and self.config.preference == "random":
            preference = float(rng.uniform(*PREFERENCE_DRAW))
        if preference is not None:  # this episode's weights
            self.E[i, _E.w_v], self.E[i, _E.w_F] = weights_of(float(preference))
            self.E[i, _E.preference] = float(preference)
        row = first_row(sc, self.model, b2_nom, x0, v0, self.OFF[i])
        _kernel.reset_features(row, self.E[i], self.FEAT[i])
        _kernel.fill_obs(row, self.APREV[i], 0.0, self.E[i], self.FEAT[i], self.gains.d_hat0,
                         self.OBS[i])
        if self.E[i, ENV.ix.controller] > 0.5:
            # before the first tick the controller has measured nothing: its entries read the
            # start (the first observation's row, the pressures with their offsets)
            _kernel.fill_controller_obs(
                (x0[0], v0, x0[2] + self.OFF[i, 0], x0[3] + self.OFF[i, 1],
                 row[TR.load_force_measured], sc.load.evaluate(0.0)[0]),
                self.C[i], self.MP[i], self.parts.g[i], self.E[i], self.OBS[i])
        return self.OBS[i, self.obs_index]

    def observe(self) -> np.ndarray:
        """Every environment's observation (of this core's kind), float32, shape (N, n_obs)."""
        return self.OBS[:, self.obs_index].astype(np.float32)

    def observe_one(self) -> np.ndarray:
        """Slot 0's observation, float32 (the single environment's)."""
        return self._obs0[self.obs_index].astype(np.float32)

    def env_settings(self, sc: Scenario, steps: int) -> np.ndarray:
        """The environment-settings part of a block (``_layout.ENV``): ``sc`` over ``steps``."""
        imp, am, w = self.imp, self.action_map, self.weights
        return ENV.pack({
            **self.config.slot_values(),  # the reward weights and the termination penalty
            "v_ref": reference_velocity(sc.velocity_nominal, w), "delta_floor": w.delta_floor,
            "delta_frac": imp.delta_frac, "v_min": imp.v_min, "v_max": imp.v_max,
            "dFdt_min": imp.dFdt_min, "dFdt_max": imp.dFdt_max, "dF_Lmax": imp.dF_Lmax,
            "m_c_min": am.m_c[0], "m_c_max": am.m_c[1], "b_c_min": am.b_c[0],
            "b_c_max": am.b_c[1], "log_action": float(am.log), "saturation": w.saturation,
            "u_max": self.model.u_max, "duration": steps * self.agent_dt,
            "max_ticks": steps * self.n_ticks,
            "a_max": imp.v_max,  # acceleration commands are scaled by v_max per second
            # run the history features (the history kinds)
            "history": float(self.observation.startswith("history")),
            "preference": preference_of(*self.config.velocity_force_weights()),
            # fill the controller entries (the controller kinds)
            "controller": float(self.observation.startswith("controller")),
            "a_fast": pole(TAU_FAST, self.sim.dt_control),  # the history features' poles
            "a_slow": pole(TAU_SLOW, self.sim.dt_control),
        })

    # ------------------------------------------------------------------ stepping

    def rng(self, i: int) -> np.random.Generator:
        """The random generator of slot ``i`` (set by its first :meth:`reset_env`)."""
        rng = self.rngs[i]
        if rng is None:
            raise RuntimeError(f"environment {i} was never reset")
        return rng

    def check_actions(self, actions: np.ndarray, rows: Sequence[int] | np.ndarray | None = None
                      ) -> np.ndarray:
        """Actions as a float64 (N, 2) array. Any other shape (a transposed (2, N) batch
        included), a non-real dtype, NaN or inf raises ``ValueError``."""
        raw = np.asarray(actions)
        if raw.shape != (self.num_envs, 2) or raw.dtype.kind not in "fiub":
            raise ValueError(f"expected real-valued actions of shape ({self.num_envs}, 2), got "
                             f"shape {raw.shape} of {raw.dtype}")
        a = raw.astype(np.float64)
        check = a if rows is None else a[rows]
        if not np.all(np.isfinite(check)):
            raise ValueError(f"action contains NaN or inf: {check.tolist()}")
        return a

    def refill_noise(self, active: np.ndarray) -> None:
        """Draw a new noise buffer for each active slot whose next step would run past its
        own (ideal sensors only wrap the index)."""
        exhausted = active & (self.NIDX + self.n_ticks > self.NOISE.shape[1])
        if not exhausted.any():
            return
        for i in np.flatnonzero(exhausted):
            if self.noisy[i]:  # ideal sensors read zeros: only the index wraps
                self.draw_noise(int(i), self.rng(int(i)))
            self.NIDX[i] = 0

    def draw_noise(self, i: int, rng: np.random.Generator) -> None:
        """Fill slot ``i``'s noise buffer with ``rng``'s next standard normals.

        Remembered by the generator's state: where another slot's generator stood in the
        same state (a grid study replays each draw once per grid point), its chunk is
        copied and ``rng`` is set to the state the draw would have left, which is the
        same buffer and the same generator afterwards as drawing; only the time differs.
        """
        out = self.NOISE[i]
        key = repr(rng.bit_generator.state)
        hit = self._noise_memo.get(key)
        if hit is not None:
            self._noise_memo.move_to_end(key)
            out[:] = hit[0]
            rng.bit_generator.state = hit[1]
            return
        rng.standard_normal(out=out)
        self._noise_memo[key] = (out.copy(), rng.bit_generator.state)
        if len(self._noise_memo) > NOISE_MEMO:
            self._noise_memo.popitem(last=False)

    def use_kernel(self, name: str) -> None:
        """Step with the compiled batch step ``name``, a key of :data:`KERNELS` (the
        benchmark and the tests compare them; the results are equal bit for bit)."""
        if name not in KERNELS:
            raise ValueError(f"kernel must be one of {list(KERNELS)}, got {name!r}")
        self.kernel = name

    def step(self, actions: np.ndarray, active: np.ndarray) -> None:
        """Advance the ``active`` environments by one agent step (results in OBS, RES, ...)."""
        self.refill_noise(active)
        serial, parallel, parallel_min = KERNELS[self.kernel]
        # small batches do not pay for waking the thread pool
        step = parallel if self.num_envs >= parallel_min else serial
        if self.in_loop_table is None:  # the in-loop table's code is not compiled in
            step(self.S, self.NOISE, self.NIDX, self.n_ticks, actions, self.TRACE, active)
        else:
            step(self.S, self.NOISE, self.NIDX, self.n_ticks, actions, self.TRACE, active, True)
        self.NIDX[active] += self.n_ticks

    def step_one(self, a0: float, a1: float) -> list[float]:
        """:meth:`step` for slot 0 alone, without the parallel dispatch (single env).

        Returns slot 0's step results (``RES[0]``, layout ``_layout.RESULT``) as a list.
        Slot 0's noise index lives in the Python int ``_j0`` on this path (``NIDX`` is the
        vector path's), which saves numpy scalar traffic on every step.
        """
        j = self._j0
        n = self.n_ticks
        if j + n > self._noise_len:
            if self.noisy[0]:
                self.draw_noise(0, self.rng(0))
            j = 0
        if self.in_loop_table is None:  # the in-loop table's code is not compiled in
            _env_step(self._s0, self._noise0, j, n, a0, a1, self._trace0)
        else:
            _env_step(self._s0, self._noise0, j, n, a0, a1, self._trace0, True)
        self._j0 = j + n
        return self._res0.tolist()

    def terminated(self) -> np.ndarray:
        """True where the last step reached an end stop or a non-physical state."""
        return self.RES[:, R.flag] != 0

    def truncated(self) -> np.ndarray:
        """True where the last step reached the scenario's time limit (and did not terminate)."""
        return self.RES[:, R.truncated] != 0

    # ------------------------------------------------------------------ reporting

    def step_info(self, i: int, res: list[float] | None = None) -> dict[str, Any]:
        """``info`` of slot ``i``'s last step: reward components, cost, raw signals.

        ``res`` is ``self.RES[i].tolist()`` when the caller already has it.
        """
        if res is None:
            res = self.RES[i].tolist()
        return dict(zip(INFO_KEYS, res[INFO_START:], strict=True))

    def step_infos(self) -> list[dict[str, Any]]:
        """:meth:`step_info` of every slot (one list of dicts, as SB3 wants it)."""
        rows = self.RES[:, INFO_START:].tolist()
        return [dict(zip(INFO_KEYS, row, strict=True)) for row in rows]

    def metrics(self, i: int) -> dict[str, float]:
        """Episode metrics of slot ``i``'s episode so far."""
        acc = ACCUM.unpack(self.ACC[i])
        return metrics_from_sums(acc, -acc["reward"] / max(acc["steps"], 1.0))


