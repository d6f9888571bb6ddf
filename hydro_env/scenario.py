"""Scenario files (docs/env.md "Scenarios"): command profiles, load schedules, plant overrides.

A scenario is a YAML file; the built-in ones live in ``configs/scenarios/``.
:func:`load_scenario` accepts a built-in name or a path. Unknown keys and
out-of-range values raise ``ValueError`` naming the offending key.

Profiles are evaluated with :meth:`Profile.evaluate` (reference) and, inside the
compiled kernel, from the flat array of :meth:`Profile.to_array`.
"""

from __future__ import annotations

import math
from collections import namedtuple
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .params import ActuatorParams, SensorParams, is_finite_number, quoted
from .yaml_files import config_dir, read_yaml

#: Maximum number of breakpoints of a ``steps`` profile (size of the packed array).
MAX_STEPS = 16
#: Packed profile layout: a head of the slots below, in this order, then the breakpoints
#: [t_0, v_0, ..., t_15, v_15] (``n`` of them used).
PROFILE_HEAD = ("kind", "ramp", "offset", "amplitude", "omega", "phase", "n", "sweep")
#: the head's indices by name (``PH.omega``; numba folds them to constants)
PH: Any = namedtuple("ProfileHead", PROFILE_HEAD)._make(range(len(PROFILE_HEAD)))  # type: ignore[attr-defined]
#: Index of the first breakpoint time in a packed profile.
STEPS_START = len(PROFILE_HEAD)
PROFILE_LEN = STEPS_START + 2 * MAX_STEPS
KIND_SINE = 0.0  # constant profiles are sines of zero amplitude
KIND_STEPS = 1.0
KIND_CHIRP = 2.0
#: The kinds of :class:`Profile` and their packed codes.
PROFILE_KINDS = {"sine": KIND_SINE, "steps": KIND_STEPS, "chirp": KIND_CHIRP}

#: Physical range of velocity commands, m/s (beyond it the drive cannot follow).
VELOCITY_RANGE = (-0.5, 0.5)
#: Range of load-valve commands, V (negative as in the paper).
LOAD_RANGE = (-10.0, 0.0)
#: V, the nominal load command's upper bound (it defines F_Ld, so the valve must be open)
NOMINAL_LOAD_MAX = -0.01


@dataclass(frozen=True)
class Profile:
    """A scalar time profile: a sine, a linear chirp, or steps.

    - ``sine``: ``offset + amplitude*sin(omega*t + phase)`` (a constant has amplitude 0);
    - ``chirp``: ``offset + amplitude*sin(phase + omega*t + sweep*t^2/2)``, whose frequency
      rises linearly from ``omega`` at rate ``sweep`` (rad/s^2);
    - ``steps``: ``[[t_i, v_i], ...]``: the value is ``v_0`` until ``t_1``, then moves
      linearly to ``v_1`` over ``ramp`` seconds, and so on.
    """

    kind: str  # "sine", "chirp" or "steps"
    offset: float = 0.0
    amplitude: float = 0.0
    omega: float = 0.0  # rad/s (the chirp's at t = 0)
    phase: float = 0.0  # rad
    steps: tuple[tuple[float, float], ...] = ()
    ramp: float = 0.05  # s
    sweep: float = 0.0  # rad/s^2, the chirp's rate of angular frequency

    def __post_init__(self) -> None:
        if self.kind not in PROFILE_KINDS:
            raise ValueError(f"Profile.kind must be one of {list(PROFILE_KINDS)}, got {self.kind!r}")

    def evaluate(self, t: float) -> tuple[float, float, float]:
        """Return the value and its first two time derivatives at ``t``."""
        if self.kind == "sine":
            arg = self.omega * t + self.phase
            return (self.offset + self.amplitude * math.sin(arg),
                    self.amplitude * self.omega * math.cos(arg),
                    -self.amplitude * self.omega**2 * math.sin(arg))
        if self.kind == "chirp":
            arg = self.phase + self.omega * t + 0.5 * self.sweep * t * t
            w = self.omega + self.sweep * t  # the instantaneous angular frequency
            return (self.offset + self.amplitude * math.sin(arg),
                    self.amplitude * w * math.cos(arg),
                    self.amplitude * (self.sweep * math.cos(arg) - w * w * math.sin(arg)))
        value = self.steps[0][1]
        rate = 0.0
        for i in range(1, len(self.steps)):
            t_i, v_i = self.steps[i]
            jump = v_i - self.steps[i - 1][1]
            if t >= t_i + self.ramp:
                value += jump
            elif t >= t_i:
                value += jump * (t - t_i) / self.ramp
                rate += jump / self.ramp
        return value, rate, 0.0

    def to_array(self) -> np.ndarray:
        """Flat float64 array read by the compiled kernel (layout: :data:`PROFILE_LEN`)."""
        out = np.zeros(PROFILE_LEN)
        out[PH.kind] = PROFILE_KINDS[self.kind]
        out[PH.ramp] = self.ramp
        out[PH.offset], out[PH.amplitude] = self.offset, self.amplitude
        out[PH.omega], out[PH.phase] = self.omega, self.phase
        out[PH.n] = len(self.steps)
        out[PH.sweep] = self.sweep
        for i, (t_i, v_i) in enumerate(self.steps):
            out[STEPS_START + 2 * i] = t_i
            out[STEPS_START + 1 + 2 * i] = v_i
        return out

    def values(self) -> tuple[float, float]:
        """Smallest and largest value the profile takes (a sine's or chirp's bounds)."""
        if self.kind in ("sine", "chirp"):
            return self.offset - abs(self.amplitude), self.offset + abs(self.amplitude)
        vs = [v for _, v in self.steps]
        return min(vs), max(vs)


@dataclass(frozen=True)
class Disturbance:
    """The disturbance force d(t) of Eq. 1, N.

    By default ``bias + amplitude*sin(omega*t + phase)``; with ``sweep`` != 0 a chirp
    (see :class:`Profile`); with ``steps`` a sequence of ramped steps ``[[t_i, d_i], ...]``
    (the sine's fields are then unused).
    """

    bias: float = 0.0  # N
    amplitude: float = 0.0  # N
    omega: float = 0.0  # rad/s
    phase: float = 0.0  # rad
    sweep: float = 0.0  # rad/s^2 (a chirp)
    steps: tuple[tuple[float, float], ...] = ()  # [[t, N], ...] (steps)
    ramp: float = 0.05  # s, ramp of each step

    def profile(self) -> Profile:
        """The same signal as a :class:`Profile`."""
        if self.steps:
            return Profile("steps", steps=self.steps, ramp=self.ramp)
        kind = "chirp" if self.sweep != 0.0 else "sine"
        return Profile(kind, self.bias, self.amplitude, self.omega, self.phase, sweep=self.sweep)


@dataclass(frozen=True)
class Scenario:
    """One deterministic experiment (docs/env.md "Scenarios")."""

    name: str
    duration: float  # s
    velocity: Profile  # m/s, the operator's command xd_dot(t)
    load: Profile  # V, the load-valve command u_l(t)
    load_nominal: float  # V, defines the nominal load force F_Ld
    plant: Mapping[str, Any] = field(default_factory=dict)  # ActuatorParams overrides
    sensors: Mapping[str, Any] = field(default_factory=dict)  # SensorParams overrides
    disturbance: Disturbance = Disturbance()
    source: str = "<dict>"
    #: "steady": start in the steady motion of the initial command under the nominal load
    #: (:func:`hydro_env.plant.steady_state`); "rest": static equilibrium at rest.
    start: str = "steady"

    @property
    def velocity_nominal(self) -> float:
        """Nominal velocity command, m/s: the constant, the sine's or chirp's offset, or the
        first step."""
        return self.velocity.steps[0][1] if self.velocity.kind == "steps" else self.velocity.offset

    def n_ticks(self, dt: float) -> int:
        """Number of control ticks in the episode."""
        return int(round(self.duration / dt))

    def actuator(self, base: ActuatorParams | None = None) -> ActuatorParams:
        """Plant parameters with this scenario's overrides applied."""
        base = base or ActuatorParams.default()
        return base.replace(**dict(self.plant)) if self.plant else base


# --------------------------------------------------------------------------- parsing

_TOP_KEYS = {"name", "duration", "velocity", "load", "plant", "sensors", "disturbance",
             "description", "start"}
#: Values of a scenario's ``start`` key (default ``steady``).
START_MODES = ("steady", "rest")


def parse_start(where: str, data: Mapping[str, Any]) -> str:
    """The validated ``start`` key of a scenario mapping (default ``steady``)."""
    start = data.get("start", "steady")
    if start not in START_MODES:
        raise ValueError(f"{where}: start must be one of {list(START_MODES)}, got {start!r}")
    return str(start)
_CHIRP_KEYS = {"offset", "amplitude", "f0", "f1", "phase"}
_VEL_KEYS = {"constant": {"kind", "value"},
             "sine": {"kind", "offset", "amplitude", "omega", "phase"},
             "chirp": {"kind"} | _CHIRP_KEYS,
             "steps": {"kind", "steps", "ramp"}}
_LOAD_KEYS = {"nominal", "steps", "ramp", "value", "chirp"}
_DIST_KEYS = {"bias", "amplitude", "omega", "phase", "steps", "ramp"}
#: Highest frequency of a chirp, Hz (the impedance loop reacts within about a second).
CHIRP_MAX_HZ = 20.0


def chirp_profile(where: str, raw: Any, duration: float, lo: float, hi: float) -> Profile:
    """A chirp from ``{offset, amplitude, f0, f1, phase}``: f0 Hz at t = 0 rising (or
    falling) linearly to f1 Hz at ``duration``; its values must stay inside [lo, hi]."""
    if not isinstance(raw, Mapping):
        raise ValueError(f"{where}: expected a mapping with keys {sorted(_CHIRP_KEYS)}")
    _check_keys(where, raw, _CHIRP_KEYS)
    f0 = _num(f"{where}.f0", raw.get("f0"), 0.0, CHIRP_MAX_HZ)
    f1 = _num(f"{where}.f1", raw.get("f1"), 0.0, CHIRP_MAX_HZ)
    prof = Profile("chirp", offset=_num(f"{where}.offset", raw.get("offset"), lo, hi),
                   amplitude=_num(f"{where}.amplitude", raw.get("amplitude"), 0.0, hi - lo),
                   omega=2.0 * math.pi * f0, phase=_num(f"{where}.phase", raw.get("phase", 0.0)),
                   sweep=2.0 * math.pi * (f1 - f0) / duration)
    v_lo, v_hi = prof.values()
    if v_lo < lo or v_hi > hi:
        raise ValueError(f"{where}: offset ± amplitude leaves [{lo}, {hi}]")
    return prof


def check_sensors(where: str, sensors: Any) -> dict[str, Any]:
    """A scenario's ``sensors`` block: overrides of :class:`~hydro_env.params.SensorParams`
    (``noise``, ``pos_noise_std``, ``pressure_noise_std`` ...), validated against it."""
    if not isinstance(sensors, Mapping):
        raise ValueError(f"{where}: sensors must be a mapping of SensorParams overrides")
    if "noise" in sensors and not isinstance(sensors["noise"], bool):
        raise ValueError(f"{where}: sensors.noise must be true or false, got {sensors['noise']!r}")
    try:
        SensorParams.default().replace(**dict(sensors))
    except (ValueError, TypeError) as exc:
        raise ValueError(f"{where}: sensors: {exc}") from None
    return dict(sensors)


def builtin_scenarios() -> list[str]:
    """Names of the scenarios shipped in ``configs/scenarios/``."""
    return sorted(p.stem for p in (config_dir() / "scenarios").glob("*.yaml"))


def resolve_scenario_path(scenario: str | Path) -> Path:
    """Return the YAML path of a built-in name or an explicit path."""
    path = Path(scenario)

    def is_file(p: Path) -> bool:
        try:
            return p.is_file()
        except OSError:  # a name the system cannot look up (too long ...)
            return False

    if path.suffix in (".yaml", ".yml"):
        if not is_file(path):
            raise FileNotFoundError(f"scenario file not found: {path}")
        return path
    builtin = config_dir() / "scenarios" / f"{scenario}.yaml"
    if is_file(builtin):
        return builtin
    raise ValueError(f"unknown scenario {str(scenario)!r}; built-in scenarios are "
                     f"{builtin_scenarios()}, or pass a path to a .yaml file")


def load_scenario_dict(scenario: str | Path) -> tuple[dict[str, Any], str]:
    """Read a scenario YAML (built-in name or path) into a dict, with its source path."""
    path = resolve_scenario_path(scenario)
    data = read_yaml(path)
    if not isinstance(data, Mapping):
        raise ValueError(f"{path}: a scenario must be a mapping")
    return dict(data), str(path)


def load_scenario(scenario: str | Path | Scenario) -> Scenario:
    """Load a :class:`Scenario` from a built-in name, a YAML path, or pass one through."""
    if isinstance(scenario, Scenario):
        return scenario
    data, source = load_scenario_dict(scenario)
    if "randomize" in data:
        raise ValueError(f"{source}: this is a randomized scenario; sample it with "
                         "hydro_env.load_scenario_source(...).sample(rng) (the environment "
                         "does this)")
    return parse_scenario(data, source)


def _check_keys(where: str, got: Mapping[str, Any], allowed: set[str]) -> None:
    unknown = sorted(map(str, set(got) - allowed))  # keys of any type: numbers too
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown}; allowed keys are {sorted(allowed)}")


def _num(where: str, value: Any, lo: float = -math.inf, hi: float = math.inf,
         lo_open: bool = False) -> float:
    if not is_finite_number(value):
        raise ValueError(f"{where}: expected a finite number, got {quoted(value)}")
    value = float(value)
    if value < lo or value > hi or (lo_open and value == lo):
        bracket = "(" if lo_open else "["
        raise ValueError(f"{where} = {value} is out of range {bracket}{lo}, {hi}]")
    return value


def _steps(where: str, raw: Any, lo: float, hi: float, ramp: float,
           duration: float) -> tuple[tuple[float, float], ...]:
    if not isinstance(raw, Sequence) or isinstance(raw, str) or not raw:
        raise ValueError(f"{where}: expected a non-empty list of [t, value] pairs")
    if len(raw) > MAX_STEPS:
        raise ValueError(f"{where}: at most {MAX_STEPS} breakpoints, got {len(raw)}")
    out: list[tuple[float, float]] = []
    for i, pair in enumerate(raw):
        if not isinstance(pair, Sequence) or isinstance(pair, str) or len(pair) != 2:
            raise ValueError(f"{where}[{i}]: expected [t, value], got {pair!r}")
        t_i = _num(f"{where}[{i}][0] (time)", pair[0], 0.0, duration)
        v_i = _num(f"{where}[{i}][1] (value)", pair[1], lo, hi)
        if out and t_i < out[-1][0] + ramp:
            raise ValueError(f"{where}[{i}]: breakpoint at t = {t_i} s is earlier than the "
                             f"previous one plus the ramp ({out[-1][0]} + {ramp} s)")
        out.append((t_i, v_i))
    if out[0][0] != 0.0:
        raise ValueError(f"{where}[0]: the first breakpoint must be at t = 0, got {out[0][0]}")
    return tuple(out)


def _parse_velocity(source: str, vel: Any, duration: float) -> Profile:
    """The scenario's ``velocity`` block as a :class:`Profile` (docs/env.md "Scenarios")."""
    kind = vel.get("kind") if isinstance(vel, Mapping) else None
    if not isinstance(kind, str) or kind not in _VEL_KEYS:
        raise ValueError(f"{source}: velocity.kind must be one of {sorted(_VEL_KEYS)}")
    _check_keys(f"{source}: velocity", vel, _VEL_KEYS[kind])
    vlo, vhi = VELOCITY_RANGE
    if kind == "constant":
        velocity = Profile("sine", offset=_num(f"{source}: velocity.value",
                                               vel.get("value"), vlo, vhi))
    elif kind == "sine":
        velocity = Profile(
            "sine",
            offset=_num(f"{source}: velocity.offset", vel.get("offset", 0.0), vlo, vhi),
            amplitude=_num(f"{source}: velocity.amplitude", vel.get("amplitude"), 0.0, vhi),
            omega=_num(f"{source}: velocity.omega", vel.get("omega"), 0.0, 100.0),
            phase=_num(f"{source}: velocity.phase", vel.get("phase", 0.0)),
        )
        lo_v, hi_v = velocity.values()
        if lo_v < vlo or hi_v > vhi:
            raise ValueError(f"{source}: velocity sine leaves {VELOCITY_RANGE} m/s")
    elif kind == "chirp":
        velocity = chirp_profile(f"{source}: velocity", {k: v for k, v in vel.items()
                                                         if k != "kind"}, duration, vlo, vhi)
    else:
        ramp = _num(f"{source}: velocity.ramp", vel.get("ramp", 0.05), 0.0, 10.0, lo_open=True)
        velocity = Profile("steps", steps=_steps(f"{source}: velocity.steps", vel.get("steps"),
                                                  vlo, vhi, ramp, duration), ramp=ramp)
    return velocity


def _parse_load(source: str, load: Any, duration: float) -> tuple[Profile, float]:
    """The scenario's ``load`` block: the load valve's command and its nominal value."""
    if not isinstance(load, Mapping):
        raise ValueError(f"{source}: load must be a mapping")
    _check_keys(f"{source}: load", load, _LOAD_KEYS)
    llo, lhi = LOAD_RANGE
    given = [k for k in ("value", "steps", "chirp") if k in load]
    if len(given) != 1:
        raise ValueError(f"{source}: load takes exactly one of 'value', 'steps' or 'chirp', "
                         f"got {given or 'none'}")
    ramp = _num(f"{source}: load.ramp", load.get("ramp", 0.05), 0.0, 10.0, lo_open=True)
    if "value" in load:
        load_profile = Profile("steps", steps=(
            (0.0, _num(f"{source}: load.value", load["value"], llo, lhi)),), ramp=ramp)
    elif "steps" in load:
        load_profile = Profile("steps", steps=_steps(f"{source}: load.steps", load["steps"], llo,
                                                     lhi, ramp, duration), ramp=ramp)
    else:
        load_profile = chirp_profile(f"{source}: load.chirp", load["chirp"], duration, llo, lhi)
    # F_Ld = b2*v^2 with b2 = A_L^3/(kqxL*u_l)^2: a nominal command near 0 V (a closed
    # load valve) has no finite nominal load force; by default the command at t = 0
    nominal = _num(f"{source}: load.nominal", load.get("nominal", load_profile.evaluate(0.0)[0]),
                   llo, NOMINAL_LOAD_MAX)
    if load_profile.values()[1] >= 0.0 or nominal >= 0.0:
        raise ValueError(f"{source}: load commands must be negative volts (the paper's "
                         "convention), e.g. -1.0")
    return load_profile, nominal


def _parse_disturbance(source: str, dist: Any, duration: float) -> Disturbance:
    """The scenario's ``disturbance`` block (steps, or a bias and a sine)."""
    if not isinstance(dist, Mapping):
        raise ValueError(f"{source}: disturbance must be a mapping")
    _check_keys(f"{source}: disturbance", dist, _DIST_KEYS)
    if "steps" in dist:
        mixed = sorted(set(dist) - {"steps", "ramp"})
        if mixed:
            raise ValueError(f"{source}: disturbance takes either steps (and ramp) or the sine's "
                             f"keys, not both; got {mixed} with steps")
        d_ramp = _num(f"{source}: disturbance.ramp", dist.get("ramp", 0.05), 0.0, 10.0,
                      lo_open=True)
        disturbance = Disturbance(steps=_steps(f"{source}: disturbance.steps", dist["steps"],
                                               -5e4, 5e4, d_ramp, duration), ramp=d_ramp)
    else:
        if "ramp" in dist:
            raise ValueError(f"{source}: disturbance.ramp belongs to disturbance.steps")
        disturbance = Disturbance(
            bias=_num(f"{source}: disturbance.bias", dist.get("bias", 0.0), -5e4, 5e4),
            amplitude=_num(f"{source}: disturbance.amplitude", dist.get("amplitude", 0.0), 0.0,
                           5e4),
            omega=_num(f"{source}: disturbance.omega", dist.get("omega", 0.0), 0.0, 100.0),
            phase=_num(f"{source}: disturbance.phase", dist.get("phase", 0.0)),
        )
    return disturbance


def parse_scenario(data: Mapping[str, Any], source: str = "<dict>") -> Scenario:
    """Validate a scenario mapping (docs/env.md "Scenarios") and build a :class:`Scenario`."""
    _check_keys(source, data, _TOP_KEYS)
    for key in ("name", "duration", "velocity", "load"):
        if key not in data:
            raise ValueError(f"{source}: missing required key {key!r}")
    name = data["name"]
    if not isinstance(name, str) or not name:
        raise ValueError(f"{source}: name must be a non-empty string")
    duration = _num(f"{source}: duration", data["duration"], 0.0, 3600.0, lo_open=True)

    velocity = _parse_velocity(source, data["velocity"], duration)
    load_profile, nominal = _parse_load(source, data["load"], duration)
    plant = data.get("plant") or {}
    if not isinstance(plant, Mapping):
        raise ValueError(f"{source}: plant must be a mapping of ActuatorParams overrides")
    try:
        ActuatorParams.default().replace(**dict(plant))
    except ValueError as exc:
        raise ValueError(f"{source}: plant: {exc}") from None
    sensors = check_sensors(source, data.get("sensors") or {})

    disturbance = _parse_disturbance(source, data.get("disturbance") or {}, duration)
    return Scenario(name=name, duration=duration, velocity=velocity, load=load_profile,
                    load_nominal=nominal, plant=dict(plant), sensors=dict(sensors),
                    disturbance=disturbance, source=source, start=parse_start(source, data))
