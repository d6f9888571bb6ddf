"""Named layouts of the flat float64 arrays shared by the packers and the compiled kernel.

numba cannot take dataclasses, so every parameter set travels to the kernel as a
flat float64 array. Each array has a :class:`Layout`: an ordered tuple of names,
from which the indices are generated. The kernel reads ``p[P.A1]``, ``x[X.x2]``
or ``g[G.lam]``, where ``P``, ``X``, ``G`` ... are the ``ix`` namedtuples below
(numba folds them to constants).

The parameter layouts are generated from the dataclasses of :mod:`hydro_env.params`
(:func:`flatten`): a new field of ``ActuatorParams``, ``EdobcParams`` or
``SensorParams`` gets a slot, is packed and can be read in the kernel as
``p[P.<name>]`` without touching this file. Intervals ``(lo, hi)`` give two slots
``<name>_lo`` and ``<name>_hi``, a choice gives the index of its value, a bool 0 or 1.
Quantities the kernel needs but no field holds (derived volumes, filter coefficients,
per-episode settings) are listed once here, as ``*_DERIVED``.

One environment is one contiguous block (:data:`BLOCK`), so that a compiled step
takes a handful of arrays; ``BLOCK.views`` gives its parts as named numpy views.
The reference implementation (:mod:`hydro_env.reference`) uses none of this beyond
the trace channels.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections import namedtuple
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from ._fuzzy import FZ_LEN, SCRATCH_LEN  # the packed fuzzy scheduler's layout has one owner
from .config import EnvConfig
from .params import ActuatorParams, EdobcParams, SensorParams
from .scenario import PROFILE_HEAD, PROFILE_LEN
from .sensors import N_OFFSETS


def _named(typename: str, names: Sequence[str], values: Any) -> Any:
    """A namedtuple instance of ``values`` with fields ``names`` (numba folds it to constants)."""
    return namedtuple(typename, names)._make(values)  # type: ignore[attr-defined]


class Layout:
    """An ordered set of named slots of a flat float64 array.

    Args:
        typename: name of the generated index namedtuple.
        names: the slot names, in array order.
    """

    def __init__(self, typename: str, names: Sequence[str]) -> None:
        self.typename = typename
        self.names = tuple(names)
        if len(set(self.names)) != len(self.names):
            raise ValueError(f"{typename}: duplicate slot names in {self.names}")
        #: the indices, one field per slot (``ix.A1`` is the index of ``A1``)
        self.ix: Any = _named(typename, self.names, range(len(self.names)))
        self.size = len(self.names)

    def pack(self, values: Mapping[str, float]) -> np.ndarray:
        """A new array holding ``values`` (exactly one value per slot, else ``ValueError``)."""
        missing = [n for n in self.names if n not in values]
        unknown = sorted(set(values) - set(self.names))
        if missing or unknown:
            raise ValueError(f"{self.typename} layout: missing slots {missing}, unknown {unknown}")
        return np.array([float(values[n]) for n in self.names], dtype=np.float64)

    def unpack(self, a: np.ndarray) -> dict[str, float]:
        """The slots of ``a`` by name."""
        return {n: float(a[i]) for i, n in enumerate(self.names)}


# --------------------------------------------------------------------------- dataclasses


def field_slots(cls: type) -> list[str]:
    """Slot names of a parameter dataclass (see the module docstring for the rules)."""
    names: list[str] = []
    for f in dataclasses.fields(cls):
        if f.metadata.get("interval"):
            names += [f"{f.name}_lo", f"{f.name}_hi"]
        else:
            names.append(f.name)
    return names


def flatten(obj: Any) -> dict[str, float]:
    """The slots of a parameter dataclass instance as floats (:func:`field_slots` order)."""
    out: dict[str, float] = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if f.metadata.get("interval"):
            out[f"{f.name}_lo"], out[f"{f.name}_hi"] = float(value[0]), float(value[1])
        elif "choices" in f.metadata:
            out[f.name] = float(f.metadata["choices"].index(value))
        else:
            out[f.name] = float(value)
    return out


#: plant slots that no ActuatorParams field holds (filled by ``core.pack_plant``)
PLANT_DERIVED = ("V01", "V02", "VL0", "x_min", "x_max", "wv")
#: EDOBC slots beyond EdobcParams: the alpha3_dot low-pass pole, the control period,
#: b2 of the nominal load command, the band fraction and the cap of F_Ld
GAINS_DERIVED = ("a_alpha_dot", "dt", "b2_nominal", "delta_frac", "f_ld_max")
#: sensor slots beyond SensorParams: Butterworth coefficients and low-pass poles
SENSORS_DERIVED = ("vb0", "vb1", "vb2", "va1", "va2", "a_p", "a_f", "a_r")

PLANT = Layout("Plant", field_slots(ActuatorParams) + list(PLANT_DERIVED))
GAINS = Layout("Gains", field_slots(EdobcParams) + list(GAINS_DERIVED))
SENSORS = Layout("Sensors", field_slots(SensorParams) + list(SENSORS_DERIVED))

# --------------------------------------------------------------------------- states

#: plant state: position, velocity, chamber pressures, spool position and velocity
STATE = Layout("State", ("x1", "x2", "P1", "P2", "PL", "xv", "vv"))
#: controller + sensor state (``v0``: the velocity of a steady start, which the first
#: backward difference assumes)
CONTROLLER = Layout("Controller", (
    "tick", "started", "y_prev", "z1", "z2", "P1f", "P2f", "F_f", "F_prev", "F_rate",
    "x2p_hat", "b1_hat", "b2_hat", "b3_hat", "d_hat", "integral", "alpha3_prev", "alpha3_dot",
    "ebar", "v0"))

#: trace channels, one row per control tick (the names of :data:`TRACE_NAMES`)
TRACE = Layout("Trace", (
    "t", "velocity_command", "velocity_adjusted", "velocity", "load_force",
    "load_force_nominal", "valve", "position", "p1", "p2", "p_load", "load_force_measured",
    "load_force_rate_measured", "velocity_measured", "velocity_adjustment", "load_command",
    "acceleration_command"))
TRACE_NAMES = TRACE.names

# --------------------------------------------------------------------------- environment

#: environment-setting slots beyond EnvConfig's (whose numeric fields the kernel reads come
#: first: the reward weights and the termination penalty, EnvConfig.slots): the velocity
#: error's scale, the fuzzy inputs' scaling (Table 5), the action range (log-scaled where
#: ``log_action`` is 1, hydro_env.action), the bound of each saturated cost term
#: (``saturation``; 0: the unbounded quadratic), the episode's length (``duration``, s, and
#: the same in control ticks, ``max_ticks``), the history features' switch and poles, and
#: the episode's preference lambda = w_F/(w_v + w_F) (hydro_env.config.preference_of), and the
#: controller entries' switch (``controller``: 1 for the controller observation kinds)
ENV_DERIVED = (
    "v_ref", "delta_floor", "delta_frac", "v_min", "v_max", "dFdt_min", "dFdt_max", "dF_Lmax",
    "m_c_min", "m_c_max", "b_c_min", "b_c_max", "u_max", "duration", "max_ticks", "a_max",
    "log_action", "saturation", "history", "a_fast", "a_slow", "preference", "controller")
#: environment settings, as the plant's slots are generated from its parameters
ENV = Layout("Env", EnvConfig.slots() + ENV_DERIVED)
#: the observation's history features (``hydro_env.features``): 1 kHz low-passes of measured
#: signals, with the poles ``a_fast``, ``a_slow`` of the environment settings, run only where
#: ``history`` is 1 (the ``history`` observation kind)
FEAT = Layout("Feat", ("band_ratio_lp", "band_excess_lp", "velocity_error_lp", "adjustment_lp"))
#: per-episode accumulators of the episode metrics; ``constraint`` sums the steps'
#: constraint costs (``info["cost"]``, the force term), ``velocity_term`` the steps' mean
#: velocity terms, ``action_term`` their squared action changes, ``penalty`` the
#: termination penalty paid: the cost at any preference follows (metrics.cost_at)
ACCUM = Layout("Accum", ("n", "ev2", "eadj2", "viol2", "viol_max", "n_out", "u2", "reward",
                         "steps", "constraint", "velocity_term", "action_term", "penalty"))
#: per-step results; ``flag`` != 0 terminates, ``truncated`` is 1 when the episode's time is
#: up and it did not terminate. From ``reward_velocity`` on, the slots are the step's ``info``
#: in order (:data:`INFO_START`): the reward terms, the safety cost, and the raw signals of
#: the step's last tick
RESULT = Layout("Result", (
    "reward", "flag", "truncated", "ticks", "reward_velocity", "reward_force", "reward_action",
    "cost",
    "velocity_command", "velocity_adjusted", "velocity", "load_force", "load_force_nominal",
    "valve"))
INFO_START = RESULT.names.index("reward_velocity")
#: observation entries: every entry of every observation kind, under the public names that
#: ``OBS_NAMES`` gives (``hydro_env.features.OBSERVATIONS`` selects each kind's entries;
#: HydroImpedanceEnv's docstring has the table)
OBS = Layout("Obs", (
    "V_c", "dF_c", "abs_dF_c_dt", "velocity_error", "adjusted_error", "band_ratio",
    "adjustment", "nominal_force", "valve", "prev_action_M", "prev_action_B", "time",
    "acceleration_command", "band_ratio_lp", "band_excess_lp", "velocity_error_lp",
    "adjustment_lp", "force_rate", "disturbance_estimate", "preference",
    # the controller kinds' entries (hydro_env.features.CONTROLLER_ENTRIES): what the rig's
    # controller holds, scaled (_kernel.fill_controller_obs)
    "position", "velocity_measured", "pressure_1", "pressure_2", "load_force", "load_command",
    "observer_velocity", "b1_estimate", "b2_estimate", "b3_estimate", "integral_state",
    "alpha3", "alpha3_rate", "velocity_filter_1", "velocity_filter_2",
))


class Block:
    """The parts of one environment's contiguous block, in order, with their sizes."""

    def __init__(self, parts: Sequence[tuple[str, int]]) -> None:
        names = [n for n, _ in parts]
        starts = np.cumsum([0] + [size for _, size in parts])
        #: offset of each part (``start.p`` is where the true plant begins)
        self.start: Any = _named("BlockStart", names, (int(v) for v in starts[:-1]))
        #: end of each part (exclusive)
        self.stop: Any = _named("BlockStop", names, (int(v) for v in starts[1:]))
        self.size = int(starts[-1])
        self.names = tuple(names)
        self._views_type = namedtuple("BlockViews", self.names)  # type: ignore[misc]
        self._bounds = tuple(zip(self.start, self.stop, strict=True))

    def views(self, S: np.ndarray) -> Any:
        """Named numpy views of every part along the last axis of ``S``."""
        return self._views_type._make(S[..., a:b] for a, b in self._bounds)  # type: ignore[attr-defined]


BLOCK = Block((
    ("x", STATE.size), ("c", CONTROLLER.size),
    ("p", PLANT.size),  # the true plant
    ("mp", PLANT.size),  # the controller's nominal model
    ("g", GAINS.size), ("s", SENSORS.size),
    ("vel", PROFILE_LEN), ("load", PROFILE_LEN), ("dist", PROFILE_LEN),  # xd_dot, u_l, d
    ("off", N_OFFSETS),  # pressure-sensor offsets of P1, P2, PL
    ("a_prev", 2), ("e", ENV.size), ("acc", ACCUM.size), ("res", RESULT.size), ("obs", OBS.size),
    ("feat", FEAT.size),  # the history features' filter states
    ("n_sub", 1),  # RK4 substeps per tick
    ("impedance", 1),  # 0: plain EDOBC
    ("in_loop_table", 1),  # 1: the packed fuzzy scheduler below sets (m_c, b_c) at every tick
    ("fz", FZ_LEN),  # the packed fuzzy scheduler (hydro_env._fuzzy)
    ("scratch", SCRATCH_LEN),  # its work space
))

#: one tick's measurements, as ``measure`` returns them: position, velocity, the filtered
#: chamber pressures, the filtered load force and its rate
MEAS = Layout("Meas", ("x1", "x2", "P1", "P2", "F_L", "F_rate"))
#: one tick's standard normals: the position sensor's, then the three pressure sensors'
NORMALS = Layout("Normals", ("x1", "P1", "P2", "PL"))
#: the pressure-sensor offsets, in this order (the block's ``off`` part)
OFFSETS = Layout("Offsets", ("P1", "P2", "PL"))
if OFFSETS.size != N_OFFSETS:
    raise RuntimeError("hydro_env.sensors.N_OFFSETS and the OFFSETS layout disagree")

#: the rows of the lanes kernel's work buffer (``hydro_env._kernel``, lane l of row r at
#: ``W[r*LANES + l]``), one part per quantity; a part of several rows is read through its
#: layout, so ``(W_Y + M.F_L)`` is the row of the filtered load force
LANE_ROWS = Block((
    ("p", PLANT.size),  # the true plant of each lane (layout P)
    ("x", STATE.size),  # the plant state (layout X)
    ("z", STATE.size),  # an RK4 stage's state
    ("k", STATE.size),  # a stage's derivative
    ("ksum", STATE.size),  # k1 + 2 k2 + 2 k3 so far
    ("u", 1),  # drive-valve command, held over the tick
    ("ul", 1),  # load-valve command
    ("d", 1),  # disturbance force, N
    ("h", 1),  # RK4 step, s
    ("n_sub", 1),  # RK4 substeps per tick
    ("stop", 1),  # 1 where a substep of this tick touched an end stop
    ("th", 1),  # tanh(eta*x2) of the stage
    ("sqrt_dp_lin", 1),  # sqrt(dp_lin), Pa^0.5, once per call rather than per flow and stage
    # the controllers: their states and settings for the call, then one tick's signals
    ("c", CONTROLLER.size),  # controller and sensor states (layout C)
    ("g", GAINS.size),  # EDOBC gains (layout G)
    ("s", SENSORS.size),  # sensor settings (layout S)
    ("mp", PLANT.size),  # the controller's model of the plant (layout P)
    ("off", OFFSETS.size),  # pressure-sensor offsets (layout OF)
    ("imp", 1),  # 1: the impedance rule runs, 0: plain EDOBC
    ("nz", NORMALS.size),  # this tick's standard normals (layout NZ)
    ("y", MEAS.size),  # the measurements of measure (layout M)
    ("vcmd", 1),  # velocity command
    ("acmd", 1),  # and its rate
    ("fld", 1),  # F_Ld (Eq. 21)
    ("mc", 1),  # the impedance (m_c, b_c) of the tick
    ("bc", 1),
    ("decay", 1),  # exp(-dt b_c/m_c) of the impedance rule
    ("ebar", 1),  # ebar after the impedance rule
    ("ebar_dot", 1),  # and its rate
    ("tanh", 1),  # EDOBC's tanh(eta*x2) of the measured velocity
    ("uout", 1),  # EDOBC's saturated command (the plant's is row u)
))

# the index namedtuples the kernel reads
P, G, S, X, C, TR, E, A, R, O, F = (PLANT.ix, GAINS.ix, SENSORS.ix, STATE.ix, CONTROLLER.ix,
                                    TRACE.ix, ENV.ix, ACCUM.ix, RESULT.ix, OBS.ix, FEAT.ix)
M, NZ, OF = MEAS.ix, NORMALS.ix, OFFSETS.ix
B0, B1 = BLOCK.start, BLOCK.stop
N_X, N_TR, N_OBS, N_BLOCK = STATE.size, TRACE.size, OBS.size, BLOCK.size

#: a digest of every layout: the compiled kernel's cache is keyed on it (numba keys its
#: cache on the kernel's source only, and these indices are compiled in as constants)
SIGNATURE = hashlib.sha256(repr([
    (lay.typename, lay.names) for lay in (PLANT, GAINS, SENSORS, STATE, CONTROLLER, TRACE, ENV,
                                          ACCUM, RESULT, OBS, FEAT, MEAS, NORMALS, OFFSETS)]
    + [PROFILE_HEAD, tuple(BLOCK.start), BLOCK.size, tuple(LANE_ROWS.start), LANE_ROWS.size]
).encode()).hexdigest()[:16]

# --- kernel status flags ---------------------------------------------------------------
FLAG_OK = 0
FLAG_STOP = 1  # an end stop was reached
FLAG_NONPHYSICAL = 2  # a state became non-finite (never expected; guarded anyway)
