"""Scenario files (docs/env.md "Scenarios"): command profiles, load schedules, plant overrides.

A scenario is a YAML file; the built-in ones live in ``configs/scenarios/``.
:func:`load_scenario` accepts a built-in name or a path. Unknown keys and
out-of-range values raise ``ValueError`` naming the offending key.

Profiles are evaluated with :meth:`Profile.evaluate` (reference) and, inside the
compiled kernel, from the flat array of :meth:`Profile.pack`.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from .params import ActuatorParams, config_dir, read_yaml

#: Maximum number of breakpoints of a ``steps`` profile (size of the packed array).
MAX_STEPS = 16
#: Packed profile layout: [kind, ramp, offset, amplitude, omega, phase, n, t_0, v_0, ..., t_15, v_15].
PROFILE_LEN = 7 + 2 * MAX_STEPS
KIND_SINE = 0.0  # constant profiles are sines of zero amplitude
KIND_STEPS = 1.0

#: Physical range of velocity commands, m/s (beyond it the drive cannot follow).
VELOCITY_RANGE = (-0.5, 0.5)
#: Range of load-valve commands, V (negative as in the paper).
LOAD_RANGE = (-10.0, 0.0)
#: V, the nominal load command's upper bound (it defines F_Ld, so the valve must be open)
NOMINAL_LOAD_MAX = -0.01


@dataclass(frozen=True)
class Profile:
    """A scalar time profile: ``offset + amplitude*sin(omega*t + phase)``, or steps.

    Steps are ``[[t_i, v_i], ...]``: the value is ``v_0`` until ``t_1``, then moves
    linearly to ``v_1`` over ``ramp`` seconds, and so on.
    """

    kind: str  # "sine" (constant: amplitude 0) or "steps"
    offset: float = 0.0
    amplitude: float = 0.0
    omega: float = 0.0  # rad/s
    phase: float = 0.0  # rad
    steps: tuple[tuple[float, float], ...] = ()
    ramp: float = 0.05  # s

    def evaluate(self, t: float) -> tuple[float, float, float]:
        """Return the value and its first two time derivatives at ``t``."""
        if self.kind == "sine":
            arg = self.omega * t + self.phase
            return (self.offset + self.amplitude * math.sin(arg),
                    self.amplitude * self.omega * math.cos(arg),
                    -self.amplitude * self.omega**2 * math.sin(arg))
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

    def pack(self) -> np.ndarray:
        """Flat float64 array read by the compiled kernel."""
        out = np.zeros(PROFILE_LEN)
        out[0] = KIND_SINE if self.kind == "sine" else KIND_STEPS
        out[1] = self.ramp
        out[2:6] = (self.offset, self.amplitude, self.omega, self.phase)
        out[6] = len(self.steps)
        for i, (t_i, v_i) in enumerate(self.steps):
            out[7 + 2 * i] = t_i
            out[8 + 2 * i] = v_i
        return out

    def values(self) -> tuple[float, float]:
        """Smallest and largest value the profile takes."""
        if self.kind == "sine":
            return self.offset - abs(self.amplitude), self.offset + abs(self.amplitude)
        vs = [v for _, v in self.steps]
        return min(vs), max(vs)


@dataclass(frozen=True)
class Disturbance:
    """Slowly varying disturbance force d(t) = bias + amplitude*sin(omega*t + phase), N (Eq. 1)."""

    bias: float = 0.0
    amplitude: float = 0.0
    omega: float = 0.0
    phase: float = 0.0

    def profile(self) -> Profile:
        """The same signal as a :class:`Profile`."""
        return Profile("sine", self.bias, self.amplitude, self.omega, self.phase)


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
        """Nominal velocity command, m/s: the constant, the sine's offset, or the first step."""
        return self.velocity.offset if self.velocity.kind == "sine" else self.velocity.steps[0][1]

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
_VEL_KEYS = {"constant": {"kind", "value"},
             "sine": {"kind", "offset", "amplitude", "omega", "phase"},
             "steps": {"kind", "steps", "ramp"}}
_LOAD_KEYS = {"nominal", "steps", "ramp", "value"}
_DIST_KEYS = {"bias", "amplitude", "omega", "phase"}
_SENSOR_KEYS = {"noise"}


def builtin_scenarios() -> list[str]:
    """Names of the scenarios shipped in ``configs/scenarios/``."""
    return sorted(p.stem for p in (config_dir() / "scenarios").glob("*.yaml"))


def resolve_scenario_path(scenario: str | Path) -> Path:
    """Return the YAML path of a built-in name or an explicit path."""
    path = Path(scenario)
    if path.suffix in (".yaml", ".yml"):
        if not path.is_file():
            raise FileNotFoundError(f"scenario file not found: {path}")
        return path
    builtin = config_dir() / "scenarios" / f"{scenario}.yaml"
    if builtin.is_file():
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
    unknown = sorted(set(got) - allowed)
    if unknown:
        raise ValueError(f"{where}: unknown key(s) {unknown}; allowed keys are {sorted(allowed)}")


def _num(where: str, value: Any, lo: float = -math.inf, hi: float = math.inf,
         lo_open: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ValueError(f"{where}: expected a finite number, got {value!r}")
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

    vel = data["velocity"]
    if not isinstance(vel, Mapping) or vel.get("kind") not in _VEL_KEYS:
        raise ValueError(f"{source}: velocity.kind must be one of {sorted(_VEL_KEYS)}")
    kind = vel["kind"]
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
    else:
        ramp = _num(f"{source}: velocity.ramp", vel.get("ramp", 0.05), 0.0, 10.0, lo_open=True)
        velocity = Profile("steps", steps=_steps(f"{source}: velocity.steps", vel.get("steps"),
                                                  vlo, vhi, ramp, duration), ramp=ramp)

    load = data["load"]
    if not isinstance(load, Mapping):
        raise ValueError(f"{source}: load must be a mapping")
    _check_keys(f"{source}: load", load, _LOAD_KEYS)
    llo, lhi = LOAD_RANGE
    if "steps" in load and "value" in load:
        raise ValueError(f"{source}: load takes either 'value' or 'steps', not both")
    ramp = _num(f"{source}: load.ramp", load.get("ramp", 0.05), 0.0, 10.0, lo_open=True)
    if "value" in load:
        steps: tuple[tuple[float, float], ...] = (
            (0.0, _num(f"{source}: load.value", load["value"], llo, lhi)),)
    elif "steps" in load:
        steps = _steps(f"{source}: load.steps", load["steps"], llo, lhi, ramp, duration)
    else:
        raise ValueError(f"{source}: load needs 'value' or 'steps'")
    load_profile = Profile("steps", steps=steps, ramp=ramp)
    # F_Ld = b2*v^2 with b2 = A_L^3/(kqxL*u_l)^2: a nominal command near 0 V (a closed
    # load valve) has no finite nominal load force
    nominal = _num(f"{source}: load.nominal", load.get("nominal", steps[0][1]), llo,
                   NOMINAL_LOAD_MAX)
    if load_profile.values()[1] >= 0.0 or nominal >= 0.0:
        raise ValueError(f"{source}: load commands must be negative volts (the paper's "
                         "convention), e.g. -1.0")

    plant = data.get("plant") or {}
    if not isinstance(plant, Mapping):
        raise ValueError(f"{source}: plant must be a mapping of ActuatorParams overrides")
    try:
        ActuatorParams.default().replace(**dict(plant))
    except ValueError as exc:
        raise ValueError(f"{source}: plant: {exc}") from None
    sensors = data.get("sensors") or {}
    if not isinstance(sensors, Mapping):
        raise ValueError(f"{source}: sensors must be a mapping")
    _check_keys(f"{source}: sensors", sensors, _SENSOR_KEYS)
    if "noise" in sensors and not isinstance(sensors["noise"], bool):
        raise ValueError(f"{source}: sensors.noise must be true or false")

    dist = data.get("disturbance") or {}
    if not isinstance(dist, Mapping):
        raise ValueError(f"{source}: disturbance must be a mapping")
    _check_keys(f"{source}: disturbance", dist, _DIST_KEYS)
    disturbance = Disturbance(
        bias=_num(f"{source}: disturbance.bias", dist.get("bias", 0.0), -5e4, 5e4),
        amplitude=_num(f"{source}: disturbance.amplitude", dist.get("amplitude", 0.0), 0.0, 5e4),
        omega=_num(f"{source}: disturbance.omega", dist.get("omega", 0.0), 0.0, 100.0),
        phase=_num(f"{source}: disturbance.phase", dist.get("phase", 0.0)),
    )
    return Scenario(name=name, duration=duration, velocity=velocity, load=load_profile,
                    load_nominal=nominal, plant=dict(plant), sensors=dict(sensors),
                    disturbance=disturbance, source=source, start=parse_start(source, data))
