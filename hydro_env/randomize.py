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
    LOAD_RANGE,
    VELOCITY_RANGE,
    Disturbance,
    Profile,
    Scenario,
    _check_keys,
    _num,
    load_scenario_dict,
    parse_scenario,
    parse_start,
)

_TOP = {"name", "duration", "description", "sensors", "randomize", "start"}
_RAND = {"velocity", "load", "plant", "disturbance"}
_VEL = {"kinds", "range", "steps", "ramp", "period"}
_LOAD = {"range", "steps", "ramp"}
_DIST = {"probability", "bias", "amplitude", "period"}
_KINDS = ("constant", "steps", "sine")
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


@dataclass(frozen=True)
class ScenarioDistribution:
    """A distribution over scenarios; see the module docstring for the file format."""

    name: str
    duration: float
    velocity_kinds: tuple[str, ...]
    velocity_range: tuple[float, float]
    velocity_steps: tuple[int, int]
    velocity_ramp: float
    velocity_period: tuple[float, float]
    load_range: tuple[float, float]
    load_steps: tuple[int, int]
    load_ramp: float
    plant_spread: Mapping[str, float]
    disturbance_probability: float
    disturbance_bias: tuple[float, float]
    disturbance_amplitude: tuple[float, float]
    disturbance_period: tuple[float, float]
    sensors: Mapping[str, Any]
    source: str = "<dict>"
    start: str = "steady"  # the drawn scenarios' start (see Scenario.start)

    def sample(self, rng: np.random.Generator) -> Scenario:
        """Draw one scenario; every random number comes from ``rng``."""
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
        else:
            n = int(rng.integers(self.velocity_steps[0], self.velocity_steps[1] + 1))
            times = self._step_times(rng, n, self.velocity_ramp)
            values = rng.uniform(vlo, vhi, size=n + 1)
            velocity = Profile("steps", steps=tuple(zip([0.0, *times], map(float, values),
                                                        strict=True)),
                               ramp=self.velocity_ramp)
        n = int(rng.integers(self.load_steps[0], self.load_steps[1] + 1))
        times = self._step_times(rng, n, self.load_ramp)
        loads = rng.uniform(*self.load_range, size=n + 1)
        load = Profile("steps", steps=tuple(zip([0.0, *times], map(float, loads), strict=True)),
                       ramp=self.load_ramp)
        base = ActuatorParams.default()
        plant = {k: float(getattr(base, k) * rng.uniform(1.0 - s, 1.0 + s))
                 for k, s in self.plant_spread.items()}
        disturbance = Disturbance()
        if rng.uniform() < self.disturbance_probability:
            period = float(rng.uniform(*self.disturbance_period))
            disturbance = Disturbance(bias=float(rng.uniform(*self.disturbance_bias)),
                                      amplitude=float(rng.uniform(*self.disturbance_amplitude)),
                                      omega=2.0 * math.pi / period,
                                      phase=float(rng.uniform(0.0, 2.0 * math.pi)))
        return Scenario(name=self.name, duration=d, velocity=velocity, load=load,
                        load_nominal=float(loads[0]), plant=plant, sensors=dict(self.sensors),
                        disturbance=disturbance, source=self.source, start=self.start)

    def _step_times(self, rng: np.random.Generator, n: int, ramp: float) -> list[float]:
        """n step times, one uniform in each of n equal slots of [EDGE, duration - EDGE - ramp]."""
        if n == 0:
            return []
        span = self.duration - 2 * EDGE - ramp
        width = span / n
        return [float(EDGE + i * width + rng.uniform(0.0, max(width - ramp, 0.0)))
                for i in range(n)]


def parse_distribution(data: Mapping[str, Any], source: str = "<dict>") -> ScenarioDistribution:
    """Validate a randomized scenario mapping."""
    _check_keys(source, data, _TOP)
    for key in ("name", "duration", "randomize"):
        if key not in data:
            raise ValueError(f"{source}: missing required key {key!r}")
    duration = _num(f"{source}: duration", data["duration"], 2.0, 3600.0)
    rand = data["randomize"]
    if not isinstance(rand, Mapping):
        raise ValueError(f"{source}: randomize must be a mapping")
    _check_keys(f"{source}: randomize", rand, _RAND)
    vel = rand.get("velocity", {})
    _check_keys(f"{source}: randomize.velocity", vel, _VEL)
    kinds = tuple(vel.get("kinds", _KINDS))
    bad = [k for k in kinds if k not in _KINDS]
    if bad or not kinds:
        raise ValueError(f"{source}: randomize.velocity.kinds must be a non-empty subset of "
                         f"{list(_KINDS)}, got {list(kinds)}")
    load = rand.get("load", {})
    _check_keys(f"{source}: randomize.load", load, _LOAD)
    plant = rand.get("plant", {}) or {}
    _check_keys(f"{source}: randomize.plant", plant, set(RANDOMIZABLE))
    spread = {k: _num(f"{source}: randomize.plant.{k}", v, 0.0, SPREAD_LIMITS[k])
              for k, v in plant.items()}
    dist = rand.get("disturbance", {}) or {}
    _check_keys(f"{source}: randomize.disturbance", dist, _DIST)
    sensors = data.get("sensors") or {}
    _check_keys(f"{source}: sensors", sensors, {"noise"})
    if "noise" in sensors and not isinstance(sensors["noise"], bool):
        raise ValueError(f"{source}: sensors.noise must be true or false, got {sensors['noise']!r}")
    w = f"{source}: randomize"
    out = ScenarioDistribution(
        name=str(data["name"]), duration=duration, velocity_kinds=kinds,
        velocity_range=_interval(f"{w}.velocity.range", vel.get("range", [0.01, 0.05]),
                                 *VELOCITY_RANGE),
        velocity_steps=_int_interval(f"{w}.velocity.steps", vel.get("steps", [1, 3]), 0, 15),
        velocity_ramp=_num(f"{w}.velocity.ramp", vel.get("ramp", 0.2), 0.0, 5.0, lo_open=True),
        velocity_period=_interval(f"{w}.velocity.period", vel.get("period", [4.0, 20.0]),
                                  0.1, 1e4),
        load_range=_interval(f"{w}.load.range", load.get("range", [-4.0, -0.5]), *LOAD_RANGE),
        load_steps=_int_interval(f"{w}.load.steps", load.get("steps", [0, 3]), 0, 15),
        load_ramp=_num(f"{w}.load.ramp", load.get("ramp", 0.05), 0.0, 5.0, lo_open=True),
        plant_spread=spread,
        disturbance_probability=_num(f"{w}.disturbance.probability",
                                     dist.get("probability", 0.0), 0.0, 1.0),
        disturbance_bias=_interval(f"{w}.disturbance.bias", dist.get("bias", [0.0, 0.0]),
                                   -5e4, 5e4),
        disturbance_amplitude=_interval(f"{w}.disturbance.amplitude",
                                        dist.get("amplitude", [0.0, 0.0]), 0.0, 5e4),
        disturbance_period=_interval(f"{w}.disturbance.period",
                                     dist.get("period", [1.0, 10.0]), 0.01, 1e4),
        sensors=dict(sensors), source=source, start=parse_start(source, data),
    )
    if out.load_range[1] >= 0.0:
        raise ValueError(f"{w}.load.range: load commands must be negative volts")
    for n_max, ramp, what in ((out.velocity_steps[1], out.velocity_ramp, "velocity"),
                              (out.load_steps[1], out.load_ramp, "load")):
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
