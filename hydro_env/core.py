"""Episode set-up and the fast (compiled) closed loop.

An :class:`Episode` bundles everything one closed-loop run needs: the scenario,
the true plant, the controller's nominal model, gains, sensor settings, and the
random draws (pressure offsets, per-tick noise). The same episode runs through
the compiled kernel (:func:`run_fast`) or the reference
(:func:`hydro_env.reference.run_reference`); both return a trace array with
one row per control tick and the channels of :data:`hydro_env._layout.TRACE_NAMES`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import _kernel
from ._layout import (
    C_APREV,
    C_B1H,
    C_B2H,
    C_B3H,
    C_DH,
    C_V0,
    C_X2P,
    C_Z1,
    C_Z2,
    FZ_LEN,
    G_AAD,
    G_B1HI,
    G_B1LO,
    G_B2HI,
    G_B2LO,
    G_B2NOM,
    G_B3HI,
    G_B3LO,
    G_C1,
    G_C2,
    G_DELTA,
    G_DHI,
    G_DLO,
    G_DPMIN,
    G_DT,
    G_FLDMAX,
    G_ILIM,
    G_K2,
    G_K3,
    G_K11,
    G_K12,
    G_K13,
    G_K14,
    G_LAM,
    G_LOADMODEL,
    G_W1,
    N_C,
    N_GAINS,
    N_PLANT,
    N_TR,
    P_A1,
    P_A2,
    P_AL,
    P_B1,
    P_B3,
    P_BETA,
    P_CT,
    P_DPLIN,
    P_ETA,
    P_G,
    P_KQX,
    P_KQXL,
    P_M,
    P_PLMAX,
    P_PS,
    P_PT,
    P_UMAX,
    P_V01,
    P_V02,
    P_VALVE,
    P_VL0,
    P_WV,
    P_XMAX,
    P_XMIN,
    P_ZETA,
    S_A1,
    S_A2,
    S_AF,
    S_AP,
    S_AR,
    S_B0,
    S_B1,
    S_B2,
    S_NOISE,
    S_POSSTD,
    S_PSTD,
    S_RES,
    TRACE_NAMES,
)
from .params import ActuatorParams, EdobcParams, ImpedanceParams, SensorParams, SimParams
from .plant import equilibrium, relief_force, steady_state
from .scenario import Scenario, load_scenario
from .sensors import N_NOISE, N_OFFSETS, butter2_coefs, butter2_settled, lowpass_coef

#: A schedule: constant (m_c, b_c), a callable (t, signals) -> (m_c, b_c), or an in-loop
#: scheduler (any object with ``pack()`` returning the layout of :mod:`hydro_env._fuzzy`).
Schedule = (tuple[float, float] | Callable[[float, Mapping[str, float]], tuple[float, float]]
            | Any)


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


def make_episode(
    scenario: str | Path | Scenario,
    sensor_noise: bool | None = None,
    seed: int | None = 0,
    plant: Mapping[str, Any] | None = None,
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
        plant: ``ActuatorParams`` overrides applied after the scenario's own.
    """
    sc = load_scenario(scenario)
    true_plant = sc.actuator()
    if plant:
        true_plant = true_plant.replace(**dict(plant))
    model = ActuatorParams.default()
    sensors = sensors or SensorParams.default()
    if "noise" in sc.sensors:
        sensors = sensors.replace(noise=sc.sensors["noise"])
    if sensor_noise is not None:
        sensors = sensors.replace(noise=bool(sensor_noise))
    sim = sim or SimParams.default()
    n = sc.n_ticks(sim.dt_control)
    rng = np.random.default_rng(seed)
    if sensors.noise:
        offsets = sensors.pressure_offset * rng.uniform(-1.0, 1.0, N_OFFSETS)
        noise = rng.standard_normal((n, N_NOISE))
    else:
        offsets = np.zeros(N_OFFSETS)
        noise = np.zeros((n, N_NOISE))
    x0, v0 = start_state(sc, true_plant)
    return Episode(scenario=sc, plant=true_plant, model=model, gains=gains or EdobcParams.default(),
                   sensors=sensors, impedance=impedance or ImpedanceParams.default(), sim=sim,
                   b2_nominal=model.b2(sc.load_nominal), offsets=offsets, noise=noise,
                   n_substeps=sim.substeps_for(true_plant), x0=x0, v0=v0)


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
        x0, _ = steady_state(plant, v0, u_load0, d0)
    except ValueError as exc:
        raise ValueError(f"scenario {sc.name}: {exc}; use `start: rest`") from None
    return x0, float(v0)


# --------------------------------------------------------------------------- packing


def pack_plant(p: ActuatorParams) -> np.ndarray:
    """Flat array of plant parameters (layout ``P_*``)."""
    a = np.zeros(N_PLANT)
    for idx, value in ((P_M, p.m), (P_A1, p.A1), (P_A2, p.A2), (P_ETA, p.eta), (P_G, p.g),
                       (P_PS, p.Ps), (P_PT, p.Pt), (P_CT, p.Ct), (P_KQX, p.kqx),
                       (P_KQXL, p.kqxL), (P_AL, p.A_L), (P_PLMAX, p.PL_max), (P_BETA, p.beta_e),
                       (P_V01, p.V01), (P_V02, p.V02), (P_VL0, p.VL0), (P_XMIN, p.x_min),
                       (P_XMAX, p.x_max), (P_B1, p.b1), (P_B3, p.b3), (P_DPLIN, p.dp_lin),
                       (P_UMAX, p.u_max), (P_VALVE, float(p.valve_dynamics)),
                       (P_WV, 2.0 * math.pi * p.valve_freq), (P_ZETA, p.valve_damping)):
        a[idx] = value
    return a


def pack_gains(g: EdobcParams, s: SensorParams, imp: ImpedanceParams, dt: float,
               b2_nominal: float, f_ld_max: float) -> np.ndarray:
    """Flat array of gains, sensor and impedance settings (layout ``G_*``, ``S_*``)."""
    a = np.zeros(N_GAINS)
    b0, b1, b2, a1, a2 = butter2_coefs(s.velocity_cutoff, dt)
    for idx, value in (
        (G_LOADMODEL, 0.0 if g.load_model == "measured" else 1.0), (G_LAM, g.lam), (G_C1, g.c1),
        (G_C2, g.c2), (G_K2, g.k2), (G_K3, g.k3), (G_W1, g.w1), (G_K11, g.k11), (G_K12, g.k12),
        (G_K13, g.k13), (G_K14, g.k14), (G_AAD, lowpass_coef(g.alpha_dot_cutoff, dt)),
        (G_B1LO, g.b1_bounds[0]), (G_B1HI, g.b1_bounds[1]), (G_B2LO, g.b2_bounds[0]),
        (G_B2HI, g.b2_bounds[1]), (G_B3LO, g.b3_bounds[0]), (G_B3HI, g.b3_bounds[1]),
        (G_DLO, g.d_bounds[0]), (G_DHI, g.d_bounds[1]), (G_ILIM, g.integral_limit),
        (G_DPMIN, g.dp_min), (G_B2NOM, b2_nominal), (G_DELTA, imp.delta_frac), (G_DT, dt),
        (S_NOISE, float(s.noise)), (S_RES, s.pos_resolution), (S_POSSTD, s.pos_noise_std),
        (S_PSTD, s.pressure_noise_std), (S_B0, b0), (S_B1, b1), (S_B2, b2), (S_A1, a1),
        (S_A2, a2), (S_AP, lowpass_coef(s.pressure_cutoff, dt)),
        (S_AF, lowpass_coef(s.force_cutoff, dt)), (S_AR, lowpass_coef(s.force_rate_cutoff, dt)),
        (G_FLDMAX, f_ld_max),
    ):
        a[idx] = value
    return a


def initial_controller_state(g: EdobcParams, b2_nominal: float, v0: float = 0.0,
                             sensors: SensorParams | None = None, dt: float = 1e-3) -> np.ndarray:
    """Controller + sensor state at the start of an episode (layout ``C_*``).

    ``v0`` is the velocity of a steady start: the velocity filter (of ``sensors``,
    sampled every ``dt``) starts settled there, and so does the observer, exactly as
    :class:`hydro_env.sensors.Sensors` and :class:`hydro_env.edobc.Edobc` with ``v0``.
    """
    c = np.zeros(N_C)
    if v0 != 0.0:
        s = sensors or SensorParams.default()
        c[C_Z1], c[C_Z2] = butter2_settled(butter2_coefs(s.velocity_cutoff, dt), v0)
        c[C_X2P] = v0
        c[C_V0] = v0
    c[C_B1H] = g.b1_hat0
    c[C_B2H] = min(max(b2_nominal, g.b2_bounds[0]), g.b2_bounds[1])
    c[C_B3H] = g.b3_hat0
    c[C_DH] = g.d_hat0
    c[C_APREV] = math.nan  # "no previous alpha3 yet"
    return c


@dataclass
class FastState:
    """Packed arrays of one episode for the compiled kernel."""

    x: np.ndarray
    c: np.ndarray
    p: np.ndarray
    mp: np.ndarray
    gp: np.ndarray
    vel: np.ndarray
    load: np.ndarray
    dist: np.ndarray
    offsets: np.ndarray


def pack_episode(ep: Episode) -> FastState:
    """Pack an episode for :func:`hydro_env._kernel.closed_loop`."""
    return FastState(
        x=ep.x0.copy(), c=initial_controller_state(ep.gains, ep.b2_nominal, ep.v0, ep.sensors,
                                                   ep.sim.dt_control),
        p=pack_plant(ep.plant), mp=pack_plant(ep.model),
        gp=pack_gains(ep.gains, ep.sensors, ep.impedance, ep.sim.dt_control, ep.b2_nominal,
                      relief_force(ep.model)),
        vel=ep.scenario.velocity.pack(), load=ep.scenario.load.pack(),
        dist=ep.scenario.disturbance.profile().pack(), offsets=np.array(ep.offsets, dtype=float),
    )


def check_schedule_value(m_c: float, b_c: float) -> tuple[float, float]:
    """Validate one (m_c, b_c) pair: both finite and positive, else ``ValueError``."""
    m_c, b_c = float(m_c), float(b_c)
    if not (math.isfinite(m_c) and m_c > 0.0):
        raise ValueError(f"impedance mass m_c must be finite and > 0 N*s^2/m, got {m_c}")
    if not (math.isfinite(b_c) and b_c > 0.0):
        raise ValueError(f"impedance damping b_c must be finite and > 0 N*s/m, got {b_c}")
    return m_c, b_c


def signals_of(row: np.ndarray) -> dict[str, float]:
    """A trace row as the ``signals`` mapping handed to schedule callables."""
    return {name: float(row[i]) for i, name in enumerate(TRACE_NAMES)}


def in_loop_schedule(schedule: object) -> np.ndarray | None:
    """The packed scheduler of an in-loop schedule (an object with ``pack()``), else None."""
    pack = getattr(schedule, "pack", None)
    if pack is None or isinstance(schedule, tuple):
        return None
    fz = np.asarray(pack(), dtype=float)
    if fz.ndim != 1 or fz.size > FZ_LEN:
        raise ValueError("an in-loop schedule's pack() must return the flat layout of "
                         "hydro_env._fuzzy")
    return fz


#: Placeholder scheduler array for kernel calls without an in-loop scheduler.
_NO_FZ = np.zeros(1)


def run_fast(ep: Episode, schedule: Schedule, impedance: bool = True) -> tuple[np.ndarray, int]:
    """Run the episode through the compiled kernel; return (trace, flag).

    A constant schedule runs all ticks in one compiled call; so does an in-loop
    scheduler (an object with ``pack()``, such as ``baselines.FuzzyScheduler``), which
    decides at every tick inside the kernel. A callable schedule is asked before
    every tick with the previous tick's signals (the initial row before the first)
    and then advances the kernel by one tick.
    """
    st = pack_episode(ep)
    fz = in_loop_schedule(schedule)
    if fz is not None:
        trace = np.zeros((ep.n_ticks, N_TR))
        flag = _kernel.closed_loop(st.x, st.c, st.p, st.mp, st.gp, st.vel, st.load, st.dist,
                                   st.offsets, ep.noise, ep.n_ticks, ep.n_substeps, 1.0, 1.0,
                                   impedance, trace, fz, True)
        return trace, int(flag)
    n = ep.n_ticks
    trace = np.zeros((n, N_TR))
    n_sub = ep.n_substeps
    if callable(schedule):
        flag = 0
        prev = np.zeros(N_TR)
        for k in range(n):
            m_c, b_c = check_schedule_value(*schedule(k * ep.sim.dt_control, signals_of(prev)))
            f = _kernel.closed_loop(st.x, st.c, st.p, st.mp, st.gp, st.vel, st.load, st.dist,
                                    st.offsets, ep.noise[k:k + 1], 1, n_sub, m_c, b_c,
                                    impedance, trace[k:k + 1], _NO_FZ, False)
            flag = max(flag, f)
            prev = trace[k]
            if f == 2:
                break
        return trace, flag
    m_c, b_c = check_schedule_value(*schedule)
    flag = _kernel.closed_loop(st.x, st.c, st.p, st.mp, st.gp, st.vel, st.load, st.dist,
                               st.offsets, ep.noise, n, n_sub, m_c, b_c, impedance, trace, _NO_FZ,
                               False)
    return trace, int(flag)
