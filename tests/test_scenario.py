"""Scenario files (docs/env.md "Scenarios"): built-ins, validation, profiles."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from hydro_env import builtin_scenarios, load_scenario, parse_scenario, run_scenario
from hydro_env._kernel import profile_eval

BASE = {"name": "x", "duration": 3.0, "velocity": {"kind": "constant", "value": 0.02},
        "load": {"nominal": -1.0, "steps": [[0.0, -1.0], [1.0, -0.7]], "ramp": 0.05}}


def test_builtins_exist() -> None:
    names = builtin_scenarios()
    for n in ("paper_fig7", "paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14"):
        assert n in names


@pytest.mark.parametrize(("name", "v", "seq"), [
    ("paper_fig11", 0.02, (-1.0, -0.7, -1.0)), ("paper_fig12", 0.02, (-1.0, -2.0, -1.0)),
    ("paper_fig13", 0.04, (-1.6, -2.2, -1.6)), ("paper_fig14", 0.04, (-3.5, -2.2, -3.5))])
def test_paper_step_scenarios(name: str, v: float, seq: tuple[float, ...]) -> None:
    sc = load_scenario(name)
    assert sc.velocity.evaluate(7.0) == (v, 0.0, 0.0)
    assert sc.load_nominal == seq[0]
    d = sc.duration
    assert [t for t, _ in sc.load.steps] == [0.0, d / 3, 2 * d / 3]
    assert tuple(u for _, u in sc.load.steps) == seq
    assert sc.load.ramp == 0.05


def test_paper_fig7_sine() -> None:
    sc = load_scenario("paper_fig7")
    for t in (0.0, 1.3, 7.7):
        v, a, _ = sc.velocity.evaluate(t)
        assert v == pytest.approx(0.02 * math.sin(math.pi / 5 * t + 1.5 * math.pi) + 0.03)
        assert a == pytest.approx(0.02 * math.pi / 5 * math.cos(math.pi / 5 * t + 1.5 * math.pi))
    assert sc.load.evaluate(3.0)[0] == -2.0


def test_step_ramp_profile() -> None:
    sc = parse_scenario(BASE)
    assert sc.load.evaluate(0.5) == (-1.0, 0.0, 0.0)
    v, rate, _ = sc.load.evaluate(1.025)
    assert v == pytest.approx(-0.85) and rate == pytest.approx(0.3 / 0.05)
    assert sc.load.evaluate(2.0)[0] == pytest.approx(-0.7)


def test_kernel_profile_matches_reference() -> None:
    for sc in (load_scenario("paper_fig7"), load_scenario("paper_fig13"), parse_scenario(BASE)):
        for prof in (sc.velocity, sc.load):
            packed = prof.to_array()
            for t in np.linspace(0.0, sc.duration, 997):
                assert profile_eval(packed, t) == pytest.approx(prof.evaluate(t), abs=1e-15)


@pytest.mark.parametrize(("patch", "message"), [
    ({"durration": 3.0}, "durration"),
    ({"velocity": {"kind": "sine", "offset": 0.02, "amplitud": 0.01, "omega": 1.0}}, "amplitud"),
    ({"velocity": {"kind": "ramp"}}, "velocity.kind"),
    ({"load": {"nominal": -1.0, "value": -1.0, "rampp": 0.1}}, "rampp"),
    ({"plant": {"mass": 200.0}}, "mass"),
    ({"plant": {"m": -1.0}}, r"ActuatorParams\.m"),
    ({"sensors": {"noise": True, "sigma": 1.0}}, "sigma"),
    ({"disturbance": {"bias": 10.0, "freq": 1.0}}, "freq"),
    ({"duration": -1.0}, "duration"),
    ({"velocity": {"kind": "constant", "value": 2.0}}, "velocity.value"),
    ({"load": {"value": 1.5}}, "load.value"),
    ({"load": {"steps": [[0.0, -1.0], [1.0, -0.7], [1.02, -1.0]], "ramp": 0.05}}, r"steps\[2\]"),
    ({"load": {"steps": [[0.5, -1.0]]}}, "t = 0"),
    ({"load": {"steps": [[0.0, -1.0], [9.0, -0.7]]}}, r"steps\[1\]\[0\]"),
])
def test_bad_scenarios_name_the_key(patch: dict, message: str) -> None:
    data = {**BASE, **patch}
    with pytest.raises(ValueError, match=message):
        parse_scenario(data)


def test_scenario_by_path(tmp_path: Path) -> None:
    path = tmp_path / "mine.yaml"
    data = {**BASE, "name": "mine", "plant": {"m": 200.0}, "sensors": {"noise": False}}
    path.write_text(yaml.safe_dump(data))
    sc = load_scenario(path)
    assert sc.name == "mine" and sc.actuator().m == 200.0
    res = run_scenario(str(path))
    assert res.traces["t"].size == 3000
    assert res.episode.plant.m == 200.0
    # an explicit sensor_noise argument wins; None defers to the scenario's sensors.noise
    assert res.episode.sensors.noise is True
    assert run_scenario(str(path), sensor_noise=None).episode.sensors.noise is False


def test_unknown_scenario_name() -> None:
    with pytest.raises(ValueError, match="paper_fig99"):
        load_scenario("paper_fig99")
    with pytest.raises(FileNotFoundError, match="nowhere.yaml"):
        load_scenario("nowhere.yaml")


def test_scientific_floats_in_yaml(tmp_path: Path) -> None:
    path = tmp_path / "sci.yaml"
    path.write_text("name: sci\nduration: 2.0\nvelocity: {kind: constant, value: 2.0e-2}\n"
                    "load: {value: -1.0}\nplant: {beta_e: 5.0e8}\n")
    assert load_scenario(path).actuator().beta_e == 5e8


def test_a_nominal_load_command_near_zero_is_refused() -> None:
    """A nearly closed nominal load valve has no finite F_Ld (b2 ~ 1/u_l^2)."""
    from hydro_env import parse_scenario

    for nominal in (-1e-200, -0.001):
        with pytest.raises(ValueError, match=r"load\.nominal"):
            parse_scenario({"name": "x", "duration": 1.0,
                            "velocity": {"kind": "constant", "value": 0.02},
                            "load": {"value": -1.0, "nominal": nominal}})


# --------------------------------------------------------------------------- property tests

from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

_JUNK = st.one_of(st.none(), st.booleans(), st.text(max_size=4), st.integers(-5, 5),
                  st.floats(allow_nan=True, allow_infinity=True), st.lists(st.integers(), max_size=2))
_VELOCITY = st.one_of(
    st.fixed_dictionaries({"kind": st.just("constant"), "value": st.floats(-0.6, 0.6)}),
    st.fixed_dictionaries({"kind": st.just("sine"), "offset": st.floats(-0.1, 0.1),
                           "amplitude": st.floats(0, 0.1), "omega": st.floats(0, 20)}),
    st.dictionaries(st.sampled_from(["kind", "value", "ramp", "steps", "omega"]), _JUNK,
                    max_size=3))
_LOAD = st.one_of(
    st.fixed_dictionaries({"value": st.floats(-11, 1)}),
    st.fixed_dictionaries({"steps": st.lists(st.tuples(st.floats(0, 2), st.floats(-5, 0)),
                                             min_size=1, max_size=3).map(
        lambda s: [[0.0, s[0][1]], *[list(p) for p in s[1:]]])}),
    st.dictionaries(st.sampled_from(["value", "steps", "nominal", "ramp"]), _JUNK, max_size=3))
_SCENARIO = st.fixed_dictionaries(
    {"name": st.one_of(st.just("prop"), _JUNK), "duration": st.one_of(st.floats(0, 1.5), _JUNK),
     "velocity": _VELOCITY, "load": _LOAD},
    optional={"plant": st.dictionaries(st.sampled_from(["m", "beta_e", "Ps", "V_d", "mass"]),
                                       st.one_of(st.floats(1e-3, 1e12), _JUNK), max_size=2),
              "sensors": st.dictionaries(st.sampled_from(["noise", "nois"]), _JUNK, max_size=1),
              "start": st.one_of(st.sampled_from(["steady", "rest"]), _JUNK),
              "disturbance": st.dictionaries(st.sampled_from(["bias", "amplitude", "omega"]),
                                             st.one_of(st.floats(-1e5, 1e5), _JUNK), max_size=2),
              "surprise": _JUNK})


#: mostly valid files (the structure right, the values anywhere in or near their ranges)
_VALIDISH = st.fixed_dictionaries(
    {"name": st.just("prop"), "duration": st.floats(0.05, 1.5),
     "velocity": st.one_of(
         st.fixed_dictionaries({"kind": st.just("constant"), "value": st.floats(-0.1, 0.1)}),
         st.fixed_dictionaries({"kind": st.just("sine"), "offset": st.floats(0.0, 0.05),
                                "amplitude": st.floats(0, 0.05), "omega": st.floats(0, 20)})),
     "load": st.fixed_dictionaries({"value": st.floats(-10.0, -0.01)})},
    optional={"plant": st.dictionaries(st.sampled_from(["m", "beta_e", "Ps", "V_d", "b1"]),
                                       st.floats(0.5, 2.0), max_size=2).map(
        lambda d: {k: v * {"m": 175.0, "beta_e": 7e8, "Ps": 21e6, "V_d": 1.5e-4,
                           "b1": 3000.0}[k] for k, v in d.items()}),
              "start": st.sampled_from(["steady", "rest"]),
              "disturbance": st.fixed_dictionaries({"bias": st.floats(-3e3, 3e3)})})


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(_VALIDISH, _SCENARIO))
def test_any_scenario_mapping_is_a_clear_error_or_a_bounded_finite_run(data: dict) -> None:
    """Random scenario files: a ValueError or TypeError that names a key of the file (or
    says why no start exists), or an episode whose traces are finite and whose wall time
    stays below its duration."""

    from hydro_env import parse_scenario, run_scenario

    keys = set(data) | {f"{k}.{kk}" for k, v in data.items() if isinstance(v, dict) for kk in v}
    keys |= {kk for v in data.values() if isinstance(v, dict) for kk in v}
    try:
        sc = parse_scenario(data, source="prop.yaml")
        res = run_scenario(sc, (500.0, 1e6))
    except (ValueError, TypeError) as exc:
        text = str(exc)
        assert any(k in text for k in keys) or "steady state" in text or "substeps" in text \
            or "equilibrium" in text, text
        return
    # bounded work, counted rather than timed: at most max_substeps RK4 substeps a tick
    assert 1 <= res.episode.n_substeps <= res.episode.sim.max_substeps
    assert all(np.all(np.isfinite(v)) for v in res.traces.values())


def test_chirp_profile_is_its_formula_and_the_kernel_agrees() -> None:
    """A chirp sweeps f0 -> f1 Hz over the episode; its derivatives are the analytic ones,
    and the compiled kernel evaluates the same numbers."""
    sc = parse_scenario({**BASE, "duration": 10.0,
                         "velocity": {"kind": "chirp", "offset": 0.03, "amplitude": 0.01,
                                      "f0": 0.1, "f1": 1.1, "phase": 0.3},
                         "load": {"chirp": {"offset": -2.0, "amplitude": 1.0, "f0": 0.5,
                                            "f1": 0.05}}})
    prof = sc.velocity
    for t in (0.0, 2.5, 9.9):
        phase = 0.3 + 2 * math.pi * (0.1 * t + 0.5 * (1.1 - 0.1) / 10.0 * t * t)
        assert prof.evaluate(t)[0] == pytest.approx(0.03 + 0.01 * math.sin(phase), abs=1e-15)
        h = 1e-5  # the rate and acceleration against central differences
        v_m, v_p = prof.evaluate(t + h)[0], prof.evaluate(t - h)[0]
        assert prof.evaluate(t)[1] == pytest.approx((v_m - v_p) / (2 * h), rel=1e-6)
        a_m, a_p = prof.evaluate(t + h)[1], prof.evaluate(t - h)[1]
        assert prof.evaluate(t)[2] == pytest.approx((a_m - a_p) / (2 * h), rel=1e-5, abs=1e-9)
    assert sc.velocity_nominal == 0.03
    assert sc.load_nominal == sc.load.evaluate(0.0)[0] == -2.0
    for p in (sc.velocity, sc.load):
        packed = p.to_array()
        for t in np.linspace(0.0, 10.0, 501):
            assert profile_eval(packed, t) == pytest.approx(p.evaluate(t), abs=1e-15)


def test_disturbance_steps_reach_the_plant() -> None:
    """A stepped disturbance is a step profile of d(t), run by the kernel like the sine."""
    sc = parse_scenario({**BASE, "disturbance": {"steps": [[0.0, 0.0], [1.0, 3000.0]],
                                                 "ramp": 0.1}})
    d = sc.disturbance.profile()
    assert d.evaluate(0.5)[0] == 0.0 and d.evaluate(2.0)[0] == 3000.0
    assert profile_eval(d.to_array(), 1.05) == pytest.approx(d.evaluate(1.05), abs=1e-12)
    plain = run_scenario(parse_scenario(BASE), impedance=False, sensor_noise=False)
    pushed = run_scenario(sc, impedance=False, sensor_noise=False)
    t = plain.traces["t"]
    before, after = t < 0.99, t > 2.0
    assert np.array_equal(plain.traces["velocity"][before], pushed.traces["velocity"][before])
    assert not np.allclose(plain.traces["valve"][after], pushed.traces["valve"][after])


def test_sensor_overrides_scale_the_noise() -> None:
    """``sensors:`` takes SensorParams overrides: twice the white noise doubles the noise
    on the measured position (same draws, so exactly twice)."""
    quiet = {**BASE, "sensors": {"pos_resolution": 0.0}}
    loud = {**BASE, "sensors": {"pos_resolution": 0.0, "pos_noise_std": 1.0e-6}}
    runs = [run_scenario(parse_scenario(d), impedance=False, sensor_noise=True, seed=4)
            for d in (quiet, loud)]
    assert runs[1].episode.sensors.pos_noise_std == 2 * runs[0].episode.sensors.pos_noise_std
    # the first tick's measured position differs from the true one by exactly the noise
    errs = [r.traces["velocity_measured"][0] - r.traces["velocity"][0] for r in runs]
    assert errs[1] == pytest.approx(2 * errs[0], rel=1e-9)


@pytest.mark.parametrize(("patch", "message"), [
    ({"velocity": {"kind": ["sine"]}}, "velocity.kind"),  # unhashable: a clear error
    ({"velocity": {"kind": "chirp", "offset": 0.03, "amplitude": 0.6, "f0": 0.1, "f1": 1.0}},
     "leaves"),
    ({"velocity": {"kind": "chirp", "offset": 0.03, "amplitude": 0.01, "f0": 0.1, "f1": 99.0}},
     "f1"),
    ({"load": {"chirp": {"offset": -2.0, "amplitude": 1.0, "f0": 0.1, "f1": 0.2},
               "value": -1.0}}, "exactly one"),
    ({"disturbance": {"steps": [[0.0, 0.0]], "bias": 1.0}}, "not both"),
    ({"disturbance": {"ramp": 0.2}}, "ramp"),
    ({"sensors": {"pressure_noise_std": -1.0}}, "pressure_noise_std"),
    ({"sensors": {"noize": True}}, "noize"),
    ({"sensors": 5}, "sensors"),
])
def test_new_scenario_keys_are_checked(patch: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        parse_scenario({**BASE, **patch})
