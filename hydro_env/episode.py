"""Episode set-up and the fast (compiled) closed loop.

An :class:`Episode` bundles everything one closed-loop run needs: the scenario,
the true plant, the controller's nominal model, gains, sensor settings, and the
random draws (pressure offsets, per-tick noise). The same episode runs through
the compiled kernel (:func:`run_fast`) or the reference
(:func:`hydro_env.reference.run_reference`); both return a trace array with
one row per control tick and the channels of :data:`hydro_env._layout.TRACE_NAMES`.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from . import _fuzzy, _kernel
from ._layout import (
    BLOCK,
    CONTROLLER,
    FLAG_NONPHYSICAL,
    FZ_LEN,
    GAINS,
    N_BLOCK,
    N_TR,
    PLANT,
    SENSORS,
    TR,
    TRACE_NAMES,
    flatten,
)
from .formulas import load_force
from .impedance import nominal_load_force
from .params import (
    ActuatorParams,
    EdobcParams,
    ImpedanceParams,
    SensorParams,
    SimParams,
    is_finite_number,
    quoted,
)
from .plant import equilibrium, relief_force, steady_state
from .policy import InLoopTable
from .scenario import Scenario, load_scenario
from .sensors import N_NOISE, N_OFFSETS, butter2_coefs, butter2_settled, lowpass_coef

#: A schedule: constant (m_c, b_c), a callable (t, signals) -> (m_c, b_c), or an in-loop
#: scheduler (:class:`hydro_env.policy.InLoopTable`).
Schedule = (tuple[float, float] | Callable[[float, Mapping[str, float]], tuple[float, float]]
            | InLoopTable)


@dataclass(frozen=True)
class Episode:
    """Everything that defines one closed-loop run (deterministic given its fields)."""

    scenario: Scenario
    plant: ActuatorParams  # the true plant (scenario and user overrides applied)
    model: ActuatorParams  # the controller's nominal model
    gains: EdobcParams
    sensors: SensorParams
    impedance: ImpedanceParams
    sim: SimParams
    b2_nominal: float  # N*s^2/m^2, b2 of the nominal load command (controller model)
    offsets: np.ndarray  # (3,) Pa, pressure-sensor offsets of P1, P2, PL
    noise: np.ndarray  # (n_ticks, 4) standard normals: position, P1, P2, PL
    n_substeps: int  # RK4 substeps per control tick for this plant (SimParams.substeps_for)
    x0: np.ndarray  # (7,) initial plant state (start_state: steady motion or rest)
    v0: float  # m/s, velocity of the start (0 at rest)

    @property
    def n_ticks(self) -> int:
        """Number of control ticks."""
        return self.noise.shape[0]

    def first_row(self) -> np.ndarray:
        """The trace row that the episode's first observation reads (:func:`first_row`)."""
        return first_row(self.scenario, self.model, self.b2_nominal, self.x0, self.v0,
                         self.offsets)


def make_episode(
    scenario: str | Path | Scenario,
    sensor_noise: bool | None = None,
    seed: int | None = 0,
    plant_overrides: Mapping[str, Any] | None = None,
    gains: EdobcParams | None = None,
    sensors: SensorParams | None = None,
    impedance: ImpedanceParams | None = None,
    sim: SimParams | None = None,
) -> Episode:
    """Build an :class:`Episode`.

    Args:
        scenario: built-in name, YAML path, or a :class:`Scenario`.
        sensor_noise: overrides the scenario's ``sensors.noise`` (default: noise on).
        seed: seed of the episode's random draws (offsets first, then per-tick noise).
        plant_overrides: ``ActuatorParams`` overrides applied after the scenario's own.
    """
    sc = load_scenario(scenario)
    true_plant = sc.actuator()
    if plant_overrides:
        true_plant = true_plant.replace(**dict(plant_overrides))
    model = ActuatorParams.default()
    if sensor_noise is not None and not isinstance(sensor_noise, (bool, np.bool_)):
        raise TypeError(f"sensor_noise must be True, False or None, got {sensor_noise!r}")
    sensors = episode_sensors(sensors or SensorParams.default(), sc, sensor_noise)
    sim = sim or SimParams.default()
    n = sc.n_ticks(sim.dt_control)
    offsets, noise = draw_sensor_errors(np.random.default_rng(seed), sensors, n)
    x0, v0 = start_state(sc, true_plant)
    return Episode(scenario=sc, plant=true_plant, model=model, gains=gains or EdobcParams.default(),
                   sensors=sensors, impedance=impedance or ImpedanceParams.default(), sim=sim,
                   b2_nominal=model.b2(sc.load_nominal), offsets=offsets, noise=noise,
                   n_substeps=sim.substeps_for(true_plant), x0=x0, v0=v0)


def episode_sensors(base: SensorParams, sc: Scenario, sensor_noise: bool | None) -> SensorParams:
    """The sensors of an episode: ``base`` with the scenario's overrides (twice the noise,
    say), then the noise switch (None: the scenario's, else ``base``'s)."""
    noise = sensor_noise if sensor_noise is not None else sc.sensors.get("noise", base.noise)
    return base.replace(**{**sc.sensors, "noise": bool(noise)})


def draw_sensor_errors(rng: np.random.Generator, sensors: SensorParams, n_ticks: int
                       ) -> tuple[np.ndarray, np.ndarray]:
    """An episode's sensor errors, in the order every path draws them: the pressure
    sensors' offsets (uniform within ``pressure_offset``), then ``n_ticks`` rows of
    standard-normal noise; zeros for ideal sensors (nothing drawn)."""
    if not sensors.noise:
        return np.zeros(N_OFFSETS), np.zeros((n_ticks, N_NOISE))
    offsets = sensors.pressure_offset * rng.uniform(-1.0, 1.0, N_OFFSETS)
    return offsets, rng.standard_normal((n_ticks, N_NOISE))


def first_row(sc: Scenario, model: ActuatorParams, b2_nominal: float, x0: np.ndarray,
              v0: float, offsets: np.ndarray) -> np.ndarray:
    """The trace row (:data:`hydro_env._layout.TRACE_NAMES`) that the first observation reads,
    before the first tick: the commands at t = 0, and sensors that have seen nothing yet. The
    force reads the start's load-chamber pressure plus its offset (``offsets``: P1, P2, PL),
    the velocity estimate is the start's velocity (0 at rest) and the valve the command that
    holds a steady start; ``model`` is the controller's nominal model."""
    row = np.zeros(N_TR)
    v_cmd, a_cmd, _ = sc.velocity.evaluate(0.0)
    row[TR.velocity_command] = v_cmd
    row[TR.velocity_adjusted] = v_cmd
    row[TR.acceleration_command] = a_cmd
    row[TR.velocity_measured] = v0
    row[TR.valve] = x0[5]
    row[TR.load_force_nominal] = nominal_load_force(v_cmd, b2_nominal, relief_force(model))
    row[TR.load_force_measured] = load_force(model.A_L, x0[4] + offsets[2], model.Pt)
    return row


def start_state(sc: Scenario, plant: ActuatorParams) -> tuple[np.ndarray, float]:
    """The initial plant state of a scenario and its velocity: ``(x0, v0)``.

    ``start: steady`` (the default) starts in the steady motion of the command at
    t = 0 under the load command at t = 0 and the disturbance at t = 0
    (:func:`hydro_env.plant.steady_state`): no start-up transient. ``start: rest``
    starts in static equilibrium at rest (:func:`hydro_env.plant.equilibrium`).
    """
    if sc.start == "rest":
        return equilibrium(plant), 0.0
    v0 = sc.velocity.evaluate(0.0)[0]
    u_load0 = sc.load.evaluate(0.0)[0]
    d0 = sc.disturbance.profile().evaluate(0.0)[0]
    try:
        x0 = _steady_start(plant, float(v0), float(u_load0), float(d0))
    except ValueError as exc:
        raise ValueError(f"scenario {sc.name}: {exc}; use `start: rest`") from None
    return x0.copy(), float(v0)


@functools.lru_cache(maxsize=4096)
def _steady_start(plant: ActuatorParams, v0: float, u_load0: float, d0: float) -> np.ndarray:
    """:func:`hydro_env.plant.steady_state`'s state, remembered: a grid study resets the
    same draws once per grid point, and the bisection is most of a reset's time. A pure
    function of its (frozen, hashable) arguments, so the result is the same either way."""
    x0, _ = steady_state(plant, v0, u_load0, d0)
    x0.flags.writeable = False  # the cached array is only ever copied out
    return x0


# --------------------------------------------------------------------------- packing


def pack_plant(p: ActuatorParams) -> np.ndarray:
    """Flat array of plant parameters (layout ``_layout.PLANT``: every field, then derived)."""
    return PLANT.pack({**flatten(p), "V01": p.V01, "V02": p.V02, "VL0": p.VL0,
                       "x_min": p.x_min, "x_max": p.x_max, "wv": 2.0 * math.pi * p.valve_freq})


def pack_gains(g: EdobcParams, dt: float, b2_nominal: float, delta_frac: float,
               f_ld_max: float) -> np.ndarray:
    """Flat array of EDOBC gains and the loop's per-episode constants (``_layout.GAINS``)."""
    return GAINS.pack({**flatten(g), "a_alpha_dot": lowpass_coef(g.alpha_dot_cutoff, dt),
                       "dt": dt, "b2_nominal": b2_nominal, "delta_frac": delta_frac,
                       "f_ld_max": f_ld_max})


def pack_sensors(s: SensorParams, dt: float) -> np.ndarray:
    """Flat array of sensor settings and filter coefficients (``_layout.SENSORS``)."""
    for name in ("velocity_cutoff", "pressure_cutoff", "force_cutoff", "force_rate_cutoff"):
        if not getattr(s, name) < 0.5 / dt:
            raise ValueError(f"SensorParams.{name} = {getattr(s, name)} Hz is not below the "
                             f"{0.5 / dt:g} Hz Nyquist frequency of the {dt:g} s control period")
    b0, b1, b2, a1, a2 = butter2_coefs(s.velocity_cutoff, dt)
    return SENSORS.pack({**flatten(s), "vb0": b0, "vb1": b1, "vb2": b2, "va1": a1, "va2": a2,
                         "a_p": lowpass_coef(s.pressure_cutoff, dt),
                         "a_f": lowpass_coef(s.force_cutoff, dt),
                         "a_r": lowpass_coef(s.force_rate_cutoff, dt)})


def initial_controller_state(g: EdobcParams, b2_nominal: float, v0: float = 0.0,
                             sensors: SensorParams | None = None, dt: float = 1e-3) -> np.ndarray:
    """Controller + sensor state at the start of an episode (``_layout.CONTROLLER``).

    ``v0`` is the velocity of a steady start: the velocity filter (of ``sensors``,
    sampled every ``dt``) starts settled there, and so does the observer, exactly as
    :class:`hydro_env.sensors.Sensors` and :class:`hydro_env.reference.edobc.Edobc` with ``v0``.
    """
    values = dict.fromkeys(CONTROLLER.names, 0.0)
    if v0 != 0.0:
        s = sensors or SensorParams.default()
        values["z1"], values["z2"] = butter2_settled(butter2_coefs(s.velocity_cutoff, dt), v0)
        values["x2p_hat"] = values["v0"] = v0
    values["b1_hat"] = g.b1_hat0
    values["b2_hat"] = min(max(b2_nominal, g.b2_bounds[0]), g.b2_bounds[1])
    values["b3_hat"] = g.b3_hat0
    values["d_hat"] = g.d_hat0
    values["alpha3_prev"] = math.nan  # "no previous alpha3 yet"
    return CONTROLLER.pack(values)


class LoopSetup(NamedTuple):
    """What one closed loop's block holds of its run: the parts of an :class:`Episode`
    that :func:`pack_loop` writes (the batched core has them without an Episode)."""

    scenario: Scenario
    plant: ActuatorParams  # the true plant
    model: ActuatorParams  # the controller's nominal model
    gains: EdobcParams
    sensors: SensorParams
    impedance: ImpedanceParams
    sim: SimParams
    x0: np.ndarray  # (7,) initial plant state
    v0: float  # m/s, velocity of the start
    offsets: np.ndarray  # (3,) Pa, pressure-sensor offsets of P1, P2, PL


def pack_loop(block: np.ndarray, setup: LoopSetup) -> None:
    """Write one closed loop's parameters and initial states into an environment block.

    The one packer of the compiled loop, used by :func:`pack_episode` and by the batched
    environment core. The environment settings, accumulators and the in-loop table
    parts of the block are left alone.
    """
    v = BLOCK.views(block)
    sc, model, gains, sensors = setup.scenario, setup.model, setup.gains, setup.sensors
    dt = setup.sim.dt_control
    b2_nominal = model.b2(sc.load_nominal)
    v.x[:] = setup.x0
    v.c[:] = initial_controller_state(gains, b2_nominal, setup.v0, sensors, dt)
    v.p[:] = pack_plant(setup.plant)
    v.mp[:] = pack_plant(model)
    v.g[:] = pack_gains(gains, dt, b2_nominal, setup.impedance.delta_frac, relief_force(model))
    v.s[:] = pack_sensors(sensors, dt)
    v.vel[:] = sc.velocity.to_array()
    v.load[:] = sc.load.to_array()
    v.dist[:] = sc.disturbance.profile().to_array()
    v.off[:] = setup.offsets
    v.n_sub[:] = setup.sim.substeps_for(setup.plant)


def pack_episode(ep: Episode, impedance: bool = True, fz: np.ndarray | None = None
                 ) -> np.ndarray:
    """An episode as one block for :func:`hydro_env._kernel.closed_loop`.

    ``fz``: a packed in-loop table (:func:`pack_in_loop_table`), which then decides
    (m_c, b_c) at every tick.
    """
    block = np.zeros(N_BLOCK)
    pack_loop(block, LoopSetup(ep.scenario, ep.plant, ep.model, ep.gains, ep.sensors,
                               ep.impedance, ep.sim, ep.x0, ep.v0, ep.offsets))
    set_in_loop_table(block, impedance, fz)
    return block


def set_in_loop_table(block: np.ndarray, impedance: bool, fz: np.ndarray | None) -> None:
    """Set a block's impedance switch and its in-loop table (None: the action decides)."""
    v = BLOCK.views(block)
    v.impedance[...] = float(impedance)
    v.in_loop_table[...] = 0.0 if fz is None else 1.0
    v.fz[...] = 0.0
    if fz is not None:
        v.fz[..., :fz.size] = fz


def check_schedule_value(m_c: float, b_c: float) -> tuple[float, float]:
    """Validate one (m_c, b_c) pair: both finite and positive, else ``ValueError``."""
    if not (is_finite_number(m_c) and m_c > 0.0):
        raise ValueError(f"impedance mass m_c must be finite and > 0 N*s^2/m, got {quoted(m_c)}")
    if not (is_finite_number(b_c) and b_c > 0.0):
        raise ValueError(f"impedance damping b_c must be finite and > 0 N*s/m, got {quoted(b_c)}")
    m_c, b_c = float(m_c), float(b_c)
    return m_c, b_c


def constant_schedule(schedule: object) -> tuple[float, float]:
    """A constant schedule's validated (m_c, b_c); anything but a pair raises ``TypeError``."""
    if not isinstance(schedule, (tuple, list)) or len(schedule) != 2:
        raise TypeError("a schedule is an (m_c, b_c) pair, a callable (t, signals) -> (m_c, b_c) "
                        f"or an in-loop table (in_loop_table()); got {schedule!r}")
    return check_schedule_value(*schedule)


def signals_of(row: np.ndarray) -> dict[str, float]:
    """A trace row as the ``signals`` mapping handed to schedule callables."""
    return {name: float(row[i]) for i, name in enumerate(TRACE_NAMES)}


def pack_in_loop_table(schedule: object) -> np.ndarray | None:
    """The packed scheduler of an in-loop table (an object with ``in_loop_table()``), else None."""
    table = getattr(schedule, "in_loop_table", None)
    if table is None or isinstance(schedule, tuple):
        return None
    fz = np.asarray(table(), dtype=float)
    if fz.ndim != 1 or fz.size > FZ_LEN:
        raise ValueError("an in-loop table's in_loop_table() must return the flat layout of "
                         "hydro_env._fuzzy")
    _fuzzy.check_table(fz)
    return fz


def run_fast(ep: Episode, schedule: Schedule, impedance: bool = True) -> tuple[np.ndarray, int]:
    """Run the episode through the compiled kernel; return (trace, flag).

    A constant schedule runs in compiled calls of about 10 ms each (:data:`CHUNK_SUBSTEPS`,
    so that Ctrl-C is handled between them); so does an in-loop table (an object with
    ``in_loop_table()``, such as ``hydro_env.baselines.FuzzyScheduler``), which decides at every tick inside
    the kernel. A callable schedule is asked before
    every tick with the previous tick's signals (the initial row before the first)
    and then advances the kernel by one tick.
    """
    fz = pack_in_loop_table(schedule)
    block = pack_episode(ep, impedance, fz)
    n = ep.n_ticks
    trace = np.zeros((n, N_TR))
    if fz is not None:
        return trace, _chunked(block, ep, 1.0, 1.0, trace, fuzzy=True)
    if callable(schedule):
        flag = 0
        prev = np.zeros(N_TR)
        for k in range(n):
            m_c, b_c = check_schedule_value(*schedule(k * ep.sim.dt_control, signals_of(prev)))
            f = _kernel.closed_loop(block, ep.noise[k:k + 1], 1, m_c, b_c, trace[k:k + 1])
            flag = max(flag, f)
            prev = trace[k]
            if f == FLAG_NONPHYSICAL:
                break
        return trace, flag
    m_c, b_c = constant_schedule(schedule)
    return trace, _chunked(block, ep, m_c, b_c, trace)


#: RK4 substeps per compiled call of a long run (about 10 ms of wall time): between calls
#: Python handles signals, so Ctrl-C stops any run within a fraction of a second.
CHUNK_SUBSTEPS = 80_000


def _chunked(block: np.ndarray, ep: Episode, m_c: float, b_c: float, trace: np.ndarray,
             fuzzy: bool = False) -> int:
    """:func:`hydro_env._kernel.closed_loop` over the whole episode, in interruptible chunks
    (``fuzzy``: the block has an in-loop table)."""
    n = ep.n_ticks
    step = max(1, CHUNK_SUBSTEPS // max(ep.n_substeps, 1))
    flag = 0
    for k0 in range(0, n, step):
        k1 = min(n, k0 + step)
        if fuzzy:
            f = int(_kernel.closed_loop(block, ep.noise[k0:k1], k1 - k0, m_c, b_c, trace[k0:k1],
                                        True))
        else:
            f = int(_kernel.closed_loop(block, ep.noise[k0:k1], k1 - k0, m_c, b_c, trace[k0:k1]))
        flag = max(flag, f)
        if f == FLAG_NONPHYSICAL:
            break
    return flag
