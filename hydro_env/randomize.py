"""Randomized scenario distributions (the built-in ``train`` scenario).

A randomized scenario file has the keys of a plain scenario (``name``,
``duration``, optional ``sensors``, ``description``) and a ``randomize`` block
that replaces ``velocity``, ``load``, ``plant`` and ``disturbance``::

    randomize:
      velocity: {kinds: [constant, steps, sine], range: [0.01, 0.05], steps: [1, 3],
                 ramp: 0.2, period: [4.0, 20.0]}
      load: {range: [-4.0, -0.5], steps: [0, 3], ramp: 0.05}
      plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}     # uniform factor 1 ± value
      disturbance: {probability: 0.5, bias: [-1000, 1000], amplitude: [0, 2000],
                    period: [2.0, 20.0]}

Further options (none of them in ``train``): ``velocity.kinds`` may hold ``chirp`` and
``load.kinds`` may be ``[steps, chirp]``, with ``chirp: [f_lo, f_hi]`` Hz (the start
and end frequencies are each drawn from it); any ``ramp`` may be an interval
``[lo, hi]`` drawn per step sequence (slow ramps instead of steps); ``disturbance.kinds``
may hold ``steps`` (``disturbance.steps: [n_lo, n_hi]`` ramped steps with values drawn
from ``bias``, ``disturbance.ramp`` s); the top-level ``sensors`` takes
:class:`~hydro_env.params.SensorParams` overrides, as in a plain scenario.

:meth:`ScenarioDistribution.sample` draws one concrete :class:`Scenario` from a
``numpy.random.Generator`` (the environment passes its own ``np_random``).
Unknown keys and out-of-range values raise ``ValueError`` naming the key.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from .params import ActuatorParams
from .scenario import (
    CHIRP_MAX_HZ,
    LOAD_RANGE,
    VELOCITY_RANGE,
    Disturbance,
    Profile,
    Scenario,
    _check_keys,
    _num,
    check_sensors,
    load_scenario_dict,
    parse_scenario,
    parse_start,
)

_TOP = {"name", "duration", "description", "sensors", "randomize", "start"}
_RAND = {"velocity", "load", "plant", "disturbance"}
_VEL = {"kinds", "range", "steps", "ramp", "period", "chirp"}
_LOAD = {"kinds", "range", "steps", "ramp", "chirp"}
_DIST = {"kinds", "probability", "bias", "amplitude", "period", "steps", "ramp"}
_KINDS = ("constant", "steps", "sine", "chirp")
_LOAD_KINDS = ("steps", "chirp")
_DIST_KINDS = ("sine", "steps")
#: Plant fields that may be randomized, each with the widest relative half-width allowed.
#: At these limits every draw of the built-in ``train`` ranges (commands up to 0.05 m/s,
#: load commands down to -0.5 V, |d(0)| up to 3 kN) has a steady state, so ``reset()``
#: never fails: the valve still passes the flow against the relief-capped load with the
#: supply 10 % low and the valve gain 20 % low (``tests/test_randomize.py`` checks every
#: corner of the box and 10,000 draws).
SPREAD_LIMITS = {"m": 0.5, "beta_e": 0.5, "b1": 0.5, "b3": 0.5, "V_d": 0.5, "kqx": 0.2,
                 "kqxL": 0.2, "Ps": 0.1}
RANDOMIZABLE = tuple(SPREAD_LIMITS)
#: Margin kept free of steps at both ends of an episode, s.
EDGE = 0.5


def _interval(where: str, value: Any, lo: float, hi: float) -> tuple[float, float]:
    if not isinstance(value, Sequence) or isinstance(value, str) or len(value) != 2:
        raise ValueError(f"{where}: expected [low, high], got {value!r}")
    a = _num(f"{where}[0]", value[0], lo, hi)
    b = _num(f"{where}[1]", value[1], lo, hi)
    if a > b:
        raise ValueError(f"{where}: low {a} is above high {b}")
    return a, b


def _int_interval(where: str, value: Any, lo: int, hi: int) -> tuple[int, int]:
    a, b = _interval(where, value, lo, hi)
    if a != int(a) or b != int(b):
        raise ValueError(f"{where}: expected whole numbers, got {value!r}")
    return int(a), int(b)


def _number_or_interval(where: str, value: Any, lo: float, hi: float) -> tuple[float, float]:
    """A number ``x`` (kept as ``(x, x)``: nothing is drawn) or an interval ``[a, b]``."""
    if isinstance(value, Sequence) and not isinstance(value, str):
        a, b = _interval(where, value, lo, hi)
        if a <= lo:
            raise ValueError(f"{where}: must be > {lo}, got {value!r}")
        return a, b
    x = _num(where, value, lo, hi, lo_open=True)
    return x, x


def _kinds(where: str, value: Any, allowed: tuple[str, ...]) -> tuple[str, ...]:
    if not isinstance(value, Sequence) or isinstance(value, str) or not value or not all(
            isinstance(k, str) and k in allowed for k in value):
        raise ValueError(f"{where}: must be a non-empty list drawn from {list(allowed)}, "
                         f"got {value!r}")
    return tuple(value)


def _draw(rng: np.random.Generator, interval: tuple[float, float]) -> float:
    """A uniform draw from ``interval``; a fixed value ``(x, x)`` draws nothing."""
    lo, hi = interval
    return lo if lo == hi else float(rng.uniform(lo, hi))


def _chirp(rng: np.random.Generator, lo: float, hi: float, freq: tuple[float, float],
           duration: float) -> Profile:
    """A chirp inside [lo, hi]: offset, amplitude (inside the range), phase, f0 and f1."""
    offset = float(rng.uniform(lo, hi))
    amplitude = float(rng.uniform(0.0, min(offset - lo, hi - offset)))
    f0, f1 = (float(f) for f in rng.uniform(*freq, size=2))
    return Profile("chirp", offset=offset, amplitude=amplitude, omega=2.0 * math.pi * f0,
                   phase=float(rng.uniform(0.0, 2.0 * math.pi)),
                   sweep=2.0 * math.pi * (f1 - f0) / duration)


@dataclass(frozen=True)
class ScenarioDistribution:
    """A distribution over scenarios; see the module docstring for the file format."""

    name: str
    duration: float  # s
    velocity_kinds: tuple[str, ...]
    velocity_range: tuple[float, float]  # m/s
    velocity_steps: tuple[int, int]
    velocity_ramp: tuple[float, float]  # s, (x, x) for a fixed ramp
    velocity_period: tuple[float, float]  # s, of a sine
    load_range: tuple[float, float]  # V
    load_steps: tuple[int, int]
    load_ramp: tuple[float, float]  # s, (x, x) for a fixed ramp
    plant_spread: Mapping[str, float]
    disturbance_probability: float
    disturbance_bias: tuple[float, float]  # N
    disturbance_amplitude: tuple[float, float]  # N
    disturbance_period: tuple[float, float]  # s
    sensors: Mapping[str, Any]  # SensorParams overrides of every draw
    source: str = "<dict>"
    start: str = "steady"  # the drawn scenarios' start (see Scenario.start)
    velocity_chirp: tuple[float, float] = (0.05, 1.0)  # Hz, a chirp's start and end frequencies
    load_kinds: tuple[str, ...] = ("steps",)
    load_chirp: tuple[float, float] = (0.05, 1.0)  # Hz
    disturbance_kinds: tuple[str, ...] = ("sine",)
    disturbance_steps: tuple[int, int] = (1, 3)
    disturbance_ramp: float = 0.05  # s

    def sample(self, rng: np.random.Generator) -> Scenario:
        """Draw one scenario; every random number comes from ``rng``.

        The draws come in a fixed order (velocity, load, plant, disturbance); options that
        a distribution does not use draw nothing, so ``train``'s draws never change.
        """
        d = self.duration
        kind = self.velocity_kinds[int(rng.integers(len(self.velocity_kinds)))]
        vlo, vhi = self.velocity_range
        if kind == "constant":
            velocity = Profile("sine", offset=float(rng.uniform(vlo, vhi)))
        elif kind == "sine":
            offset = float(rng.uniform(vlo, vhi))
            amplitude = float(rng.uniform(0.0, min(offset - vlo, vhi - offset)))
            period = float(rng.uniform(*self.velocity_period))
            velocity = Profile("sine", offset=offset, amplitude=amplitude,
                               omega=2.0 * math.pi / period,
                               phase=float(rng.uniform(0.0, 2.0 * math.pi)))
        elif kind == "chirp":
            velocity = _chirp(rng, vlo, vhi, self.velocity_chirp, d)
        else:
            velocity = self._steps(rng, self.velocity_steps, self.velocity_range,
                                   self.velocity_ramp)
        load_kind = "steps"
        if len(self.load_kinds) > 1:
            load_kind = self.load_kinds[int(rng.integers(len(self.load_kinds)))]
        elif self.load_kinds:
            load_kind = self.load_kinds[0]
        if load_kind == "chirp":
            load = _chirp(rng, *self.load_range, self.load_chirp, d)
        else:
            load = self._steps(rng, self.load_steps, self.load_range, self.load_ramp)
        base = ActuatorParams.default()
        plant = {k: float(getattr(base, k) * rng.uniform(1.0 - s, 1.0 + s))
                 for k, s in self.plant_spread.items()}
        disturbance = Disturbance()
        if rng.uniform() < self.disturbance_probability:
            dist_kind = self.disturbance_kinds[0]
            if len(self.disturbance_kinds) > 1:
                dist_kind = self.disturbance_kinds[int(rng.integers(len(self.disturbance_kinds)))]
            if dist_kind == "steps":
                prof = self._steps(rng, self.disturbance_steps, self.disturbance_bias,
                                   (self.disturbance_ramp, self.disturbance_ramp))
                disturbance = Disturbance(steps=prof.steps, ramp=prof.ramp)
            else:
                period = float(rng.uniform(*self.disturbance_period))
                disturbance = Disturbance(bias=float(rng.uniform(*self.disturbance_bias)),
                                          amplitude=float(rng.uniform(*self.disturbance_amplitude)),
                                          omega=2.0 * math.pi / period,
                                          phase=float(rng.uniform(0.0, 2.0 * math.pi)))
        return Scenario(name=self.name, duration=d, velocity=velocity, load=load,
                        load_nominal=float(load.evaluate(0.0)[0]), plant=plant,
                        sensors=dict(self.sensors), disturbance=disturbance, source=self.source,
                        start=self.start)

    def _steps(self, rng: np.random.Generator, count: tuple[int, int],
               values: tuple[float, float], ramp_range: tuple[float, float]) -> Profile:
        """A step profile: ``count`` changes at :meth:`_step_times`, values uniform in ``values``.

        The draws: the number of changes, the ramp (only if ``ramp_range`` is an interval),
        the times, then the values.
        """
        n = int(rng.integers(count[0], count[1] + 1))
        ramp = _draw(rng, ramp_range)
        times = self._step_times(rng, n, ramp)
        vals = rng.uniform(*values, size=n + 1)
        return Profile("steps", steps=tuple(zip([0.0, *times], map(float, vals), strict=True)),
                       ramp=ramp)

    def _step_times(self, rng: np.random.Generator, n: int, ramp: float) -> list[float]:
        """n step times, one uniform in each of n equal slots of [EDGE, duration - EDGE - ramp]."""
        if n == 0:
            return []
        span = self.duration - 2 * EDGE - ramp
        width = span / n
        return [float(EDGE + i * width + rng.uniform(0.0, max(width - ramp, 0.0)))
                for i in range(n)]


def _mapping(where: str, value: Any) -> Mapping[str, Any]:
    """An optional block: absent or null is empty, anything but a mapping is an error."""
    if value is None:
        return {}
    if not isinstance(value, Mapping):
        raise ValueError(f"{where}: must be a mapping, got {value!r}")
    return value


def parse_distribution(data: Mapping[str, Any], source: str = "<dict>") -> ScenarioDistribution:
    """Validate a randomized scenario mapping."""
    _check_keys(source, data, _TOP)
    for key in ("name", "duration", "randomize"):
        if key not in data:
            raise ValueError(f"{source}: missing required key {key!r}")
    duration = _num(f"{source}: duration", data["duration"], 2.0, 3600.0)
    w = f"{source}: randomize"
    rand = _mapping(w, data["randomize"])
    _check_keys(w, rand, _RAND)
    vel = _mapping(f"{w}.velocity", rand.get("velocity"))
    _check_keys(f"{w}.velocity", vel, _VEL)
    load = _mapping(f"{w}.load", rand.get("load"))
    _check_keys(f"{w}.load", load, _LOAD)
    plant = _mapping(f"{w}.plant", rand.get("plant"))
    _check_keys(f"{w}.plant", plant, set(RANDOMIZABLE))
    spread = {k: _num(f"{w}.plant.{k}", v, 0.0, SPREAD_LIMITS[k]) for k, v in plant.items()}
    dist = _mapping(f"{w}.disturbance", rand.get("disturbance"))
    _check_keys(f"{w}.disturbance", dist, _DIST)
    sensors = check_sensors(source, data.get("sensors") or {})
    out = ScenarioDistribution(
        name=str(data["name"]), duration=duration,
        velocity_kinds=_kinds(f"{w}.velocity.kinds",
                              vel.get("kinds", ["constant", "steps", "sine"]), _KINDS),
        velocity_range=_interval(f"{w}.velocity.range", vel.get("range", [0.01, 0.05]),
                                 *VELOCITY_RANGE),
        velocity_steps=_int_interval(f"{w}.velocity.steps", vel.get("steps", [1, 3]), 0, 15),
        velocity_ramp=_number_or_interval(f"{w}.velocity.ramp", vel.get("ramp", 0.2), 0.0, 5.0),
        velocity_period=_interval(f"{w}.velocity.period", vel.get("period", [4.0, 20.0]),
                                  0.1, 1e4),
        velocity_chirp=_interval(f"{w}.velocity.chirp", vel.get("chirp", [0.05, 1.0]), 0.0,
                                 CHIRP_MAX_HZ),
        load_kinds=_kinds(f"{w}.load.kinds", load.get("kinds", ["steps"]), _LOAD_KINDS),
        load_range=_interval(f"{w}.load.range", load.get("range", [-4.0, -0.5]), *LOAD_RANGE),
        load_steps=_int_interval(f"{w}.load.steps", load.get("steps", [0, 3]), 0, 15),
        load_ramp=_number_or_interval(f"{w}.load.ramp", load.get("ramp", 0.05), 0.0, 5.0),
        load_chirp=_interval(f"{w}.load.chirp", load.get("chirp", [0.05, 1.0]), 0.0,
                             CHIRP_MAX_HZ),
        plant_spread=spread,
        disturbance_probability=_num(f"{w}.disturbance.probability",
                                     dist.get("probability", 0.0), 0.0, 1.0),
        disturbance_kinds=_kinds(f"{w}.disturbance.kinds", dist.get("kinds", ["sine"]),
                                 _DIST_KINDS),
        disturbance_bias=_interval(f"{w}.disturbance.bias", dist.get("bias", [0.0, 0.0]),
                                   -5e4, 5e4),
        disturbance_amplitude=_interval(f"{w}.disturbance.amplitude",
                                        dist.get("amplitude", [0.0, 0.0]), 0.0, 5e4),
        disturbance_period=_interval(f"{w}.disturbance.period",
                                     dist.get("period", [1.0, 10.0]), 0.01, 1e4),
        disturbance_steps=_int_interval(f"{w}.disturbance.steps", dist.get("steps", [1, 3]),
                                        0, 15),
        disturbance_ramp=_num(f"{w}.disturbance.ramp", dist.get("ramp", 0.05), 0.0, 5.0,
                              lo_open=True),
        sensors=sensors, source=source, start=parse_start(source, data),
    )
    if out.load_range[1] >= 0.0:
        raise ValueError(f"{w}.load.range: load commands must be negative volts")
    for n_max, ramp, what in ((out.velocity_steps[1], out.velocity_ramp[1], "velocity"),
                              (out.load_steps[1], out.load_ramp[1], "load"),
                              (out.disturbance_steps[1], out.disturbance_ramp, "disturbance")):
        if n_max and (duration - 2 * EDGE - ramp) / n_max < ramp:
            raise ValueError(f"{w}.{what}.steps: {n_max} steps with {ramp} s ramps do not fit "
                             f"in {duration} s")
    return out


def load_scenario_source(scenario: str | Path | Scenario | ScenarioDistribution
                         ) -> Scenario | ScenarioDistribution:
    """A fixed :class:`Scenario` or a :class:`ScenarioDistribution`, from a name or path."""
    if isinstance(scenario, (Scenario, ScenarioDistribution)):
        return scenario
    data, source = load_scenario_dict(scenario)
    if "randomize" in data:
        return parse_distribution(data, source)
    return parse_scenario(data, source)


def sample_scenario(source: Scenario | ScenarioDistribution, rng: np.random.Generator) -> Scenario:
    """A fixed scenario as it is, or a draw from a distribution."""
    return source.sample(rng) if isinstance(source, ScenarioDistribution) else source
