"""Parameter sets: the documented defaults, unknown keys, non-physical values."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from hydro_env import ActuatorParams, EdobcParams, ImpedanceParams, SensorParams, SimParams
from hydro_env.params import build, load

# docs/model.md's parameter table ("Parameters"), typed in independently of configs/actuator.yaml.
DOC_ACTUATOR = {
    "m": 175.0, "A1": 5.0265e-3, "A2": 3.0631e-3, "eta": 100.0, "g": 9.8, "Ps": 21e6, "Pt": 0.0,
    "Ct": 0.0, "kqx": 3.5635e-8, "kqxL": 3.5635e-8, "A_L": 3.8485e-3, "PL_max": 20e6,
    "beta_e": 7e8, "stroke": 1.0, "s0": 0.1, "V_d": 1.5e-4, "b1": 3000.0, "b3": 400.0,
    "dp_lin": 1e5, "u_max": 10.0, "valve_dynamics": False,
}


def test_actuator_defaults_are_the_spec_values() -> None:
    p = ActuatorParams.default()
    for name, value in DOC_ACTUATOR.items():
        assert getattr(p, name) == value, name
    assert p.V01 == pytest.approx(p.A1 * 0.1 + 1.5e-4)
    assert p.V02 == pytest.approx(p.A2 * 0.9 + 1.5e-4)
    assert p.VL0 == pytest.approx(p.A_L * 0.9 + 1.5e-4)
    assert (p.x_min, p.x_max) == (-0.1, pytest.approx(0.9))


def test_spec_provenance_checks() -> None:
    p = ActuatorParams.default()
    # kqx from the valve data sheet: 40 L/min at 35 bar per land, 10 V
    assert p.kqx == pytest.approx(40e-3 / 60 / (10 * math.sqrt(35e5)), rel=1e-4)
    assert p.A_L == pytest.approx(math.pi / 4 * 0.07**2, rel=1e-4)
    assert p.A_L * p.PL_max == pytest.approx(76970, rel=1e-4)  # Table 5 dF_Lmax


def test_impedance_defaults_are_table5() -> None:
    imp = ImpedanceParams.default()
    assert (imp.m_c_min, imp.m_c_max, imp.b_c_min, imp.b_c_max) == (100, 1000, 8e5, 4e6)
    assert (imp.v_min, imp.v_max, imp.dFdt_max, imp.dF_Lmax) == (0.0, 0.05, 1e5, 76970)
    assert imp.delta_frac == 0.1
    # the env's wide range (ours) holds the Table 5 box
    assert imp.wide_m_c_min <= imp.m_c_min < imp.m_c_max <= imp.wide_m_c_max
    assert imp.wide_b_c_min <= imp.b_c_min < imp.b_c_max <= imp.wide_b_c_max


def test_other_defaults_load() -> None:
    assert SimParams.default().dt_control == 1e-3
    assert SensorParams.default().noise is True
    assert SensorParams.default().pressure_offset == 2e5
    assert SensorParams.default().pressure_noise_std == 2e4
    assert EdobcParams.default().load_model == "measured"


@pytest.mark.parametrize(("field", "value"), [("m", -175.0), ("A1", 0.0), ("A_L", 0.0),
                                               ("beta_e", -1.0), ("kqx", math.nan),
                                               ("b1", -1.0), ("stroke", math.inf)])
def test_non_physical_override_names_the_field(field: str, value: float) -> None:
    with pytest.raises(ValueError, match=rf"ActuatorParams\.{field}\b"):
        ActuatorParams.default().replace(**{field: value})


def test_unknown_override_names_the_key() -> None:
    with pytest.raises(ValueError, match="masss"):
        ActuatorParams.default().replace(masss=1.0)


def test_wrong_type_is_rejected() -> None:
    with pytest.raises(ValueError, match="valve_dynamics"):
        ActuatorParams.default().replace(valve_dynamics="yes")
    with pytest.raises(ValueError, match="m "):
        ActuatorParams.default().replace(m="heavy")
    with pytest.raises(ValueError, match="load_model"):
        EdobcParams.default().replace(load_model="guess")


def test_cross_field_constraints() -> None:
    with pytest.raises(ValueError, match="A2"):
        ActuatorParams.default().replace(A2=6e-3)
    with pytest.raises(ValueError, match="s0"):
        ActuatorParams.default().replace(s0=2.0)
    with pytest.raises(ValueError, match="m_c_min"):
        ImpedanceParams.default().replace(m_c_min=2000.0)


def test_yaml_unknown_key_names_file_and_key(tmp_path) -> None:  # noqa: ANN001
    src = tmp_path / "bad.yaml"
    src.write_text("dt_control: 1.0e-3\nn_substeps: 10\nstability_margin: 2.0\nsubsteps: 3\n")
    with pytest.raises(ValueError, match=r"bad\.yaml.*substeps"):
        load(SimParams, src)


def test_yaml_missing_key() -> None:
    with pytest.raises(ValueError, match="n_substeps"):
        build(SimParams, {"dt_control": 1e-3})


def test_params_are_frozen() -> None:
    p = ActuatorParams.default()
    with pytest.raises(AttributeError):
        p.m = 1.0  # type: ignore[misc]


def test_substeps_auto_or_integer() -> None:
    sim = SimParams.default()
    assert sim.n_substeps == "auto"
    assert sim.substeps_for(ActuatorParams.default()) == 4  # 5.26e3 1/s, margin 2 -> h = 2.5e-4
    fixed = build(SimParams, {"dt_control": 1e-3, "n_substeps": 10, "stability_margin": 2.0,
                               "max_substeps": 1000})
    assert fixed.substeps_for(ActuatorParams.default()) == 10
    for bad in (0, -3, 2.5, "fast", True):
        with pytest.raises(ValueError, match="n_substeps"):
            build(SimParams, {"dt_control": 1e-3, "n_substeps": bad, "stability_margin": 2.0,
                              "max_substeps": 1000})


# --------------------------------------------------------------------------- property tests



_WILD = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 1e-300, -1e-300, 1e300, -1e300, 1e-12, 1e12, 1.0, -1.0]),
    st.integers(-10**6, 10**6), st.booleans(), st.text(max_size=5), st.none(),
    st.lists(st.floats(), max_size=3),
)


def _fields(cls: type) -> list[str]:
    return [f.name for f in dataclasses.fields(cls)]


def _plausible(cls: type, name: str) -> st.SearchStrategy:
    """Values inside a field's documented range, log-uniform where it spans decades."""
    meta = next(f.metadata for f in dataclasses.fields(cls) if f.name == name)
    if meta.get("type") is bool:
        return st.booleans()
    lo, hi = meta["ge"], meta["le"]
    if lo > 0.0:
        return st.floats(math.log10(lo), math.log10(hi)).map(lambda e: 10.0**e)
    return st.floats(lo, hi)


_SHORT = {"name": "prop", "duration": 0.3, "velocity": {"kind": "constant", "value": 0.02},
          "load": {"value": -1.0}, "start": "rest"}


def _run_bounded(plant: dict | None = None, sensors: SensorParams | None = None,
                 scenario: dict | None = None) -> None:
    """A short closed loop: finite traces, and bounded work. The work is counted, not
    timed (the machine is shared): at most ``SimParams.max_substeps`` RK4 substeps per
    1 ms tick, which at the measured cost of a substep (docs/model.md "Speed") keeps any
    accepted plant faster than real time."""
    from hydro_env import parse_scenario
    from hydro_env.episode import make_episode, run_fast

    sc = parse_scenario(scenario or _SHORT)
    ep = make_episode(sc, plant_overrides=plant, sensors=sensors, seed=0)
    trace, flag = run_fast(ep, (500.0, 1e6))
    assert flag in (0, 1)  # ok or an end stop, never non-finite
    assert np.all(np.isfinite(trace))
    assert 1 <= ep.n_substeps <= ep.sim.max_substeps
    assert trace.shape[0] == ep.n_ticks == round(sc.duration / ep.sim.dt_control)


def _clear(exc: Exception, names: list[str]) -> bool:
    """A clear error names one of the keys it is about (or says why no state exists)."""
    text = str(exc)
    return any(n in text for n in names) or "steady state" in text or "equilibrium" in text




@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.dictionaries(st.sampled_from(_fields(ActuatorParams)), _WILD, min_size=1, max_size=3))
def test_any_plant_override_is_a_clear_error_or_a_bounded_finite_run(overrides: dict) -> None:
    try:
        ActuatorParams.default().replace(**overrides)
    except (ValueError, TypeError) as exc:
        assert _clear(exc, list(overrides)), str(exc)
        return
    try:
        _run_bounded(plant=overrides)
    except ValueError as exc:  # e.g. a plant stiffer than SimParams.max_substeps allows
        assert _clear(exc, list(overrides) + ["substeps"]), str(exc)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_any_plausible_plant_runs_or_is_refused_clearly(data: st.DataObject) -> None:
    """Inside every field's documented range: a bounded finite run, or a clear refusal."""
    names = data.draw(st.lists(st.sampled_from(_fields(ActuatorParams)), min_size=1,
                               max_size=6, unique=True))
    overrides = {n: data.draw(_plausible(ActuatorParams, n)) for n in names}
    try:
        ActuatorParams.default().replace(**overrides)
    except ValueError as exc:  # cross-field rules: A2 < A1, Pt < Ps, s0 < stroke
        assert _clear(exc, list(overrides)), str(exc)
        return
    try:
        _run_bounded(plant=overrides)
    except ValueError as exc:
        assert _clear(exc, list(overrides) + ["substeps"]), str(exc)


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.dictionaries(st.sampled_from(_fields(SensorParams)), _WILD, min_size=1, max_size=3))
def test_any_sensor_override_is_a_clear_error_or_a_bounded_finite_run(overrides: dict) -> None:
    try:
        sensors = SensorParams.default().replace(**overrides)
    except (ValueError, TypeError) as exc:
        assert _clear(exc, list(overrides)), str(exc)
        return
    _run_bounded(sensors=sensors)


@settings(max_examples=100, deadline=None)
@given(st.dictionaries(st.sampled_from(_fields(SimParams)), _WILD, min_size=1, max_size=2))
def test_any_numerics_override_is_a_clear_error_or_valid(overrides: dict) -> None:
    try:
        sim = SimParams.default().replace(**overrides)
    except (ValueError, TypeError) as exc:
        assert _clear(exc, list(overrides)), str(exc)
        return
    try:
        n = sim.substeps_for(ActuatorParams.default())
    except ValueError as exc:  # a cap below what the plant needs (or a finer dt_control)
        assert "max_substeps" in str(exc), str(exc)
        return
    assert 1 <= n <= sim.max_substeps


def test_every_field_has_a_plausible_range() -> None:
    """Every number of ActuatorParams, SensorParams and SimParams has both bounds."""
    for cls in (ActuatorParams, SensorParams, SimParams):
        for f in dataclasses.fields(cls):
            if f.metadata.get("type") in (bool, "substeps"):
                continue
            assert "ge" in f.metadata and "le" in f.metadata, f"{cls.__name__}.{f.name}"


def test_a_plant_too_stiff_for_the_substep_cap_is_refused() -> None:
    with pytest.raises(ValueError, match=r"needs .* RK4 substeps .*max_substeps = 1000"):
        SimParams.default().substeps_for(ActuatorParams.default().replace(V_d=1e-8))


def test_duplicate_yaml_keys_are_refused(tmp_path) -> None:  # noqa: ANN001
    from hydro_env.yaml_files import read_yaml

    path = tmp_path / "dup.yaml"
    path.write_text("m: 175.0\nA1: 5e-3\nm: 200.0\n")
    with pytest.raises(ValueError, match=r"duplicate key 'm'"):
        read_yaml(path)
    path.write_text("m: [1, 2\n")
    with pytest.raises(ValueError, match="not valid YAML"):
        read_yaml(path)


def test_the_documented_ranges_are_the_code_ranges() -> None:
    """docs/model.md "Plausible ranges" lists every bounded field with the code's range."""
    from pathlib import Path

    from hydro_env.metrics import RewardWeights

    text = (Path(__file__).resolve().parents[1] / "docs" / "model.md").read_text()
    for cls in (ActuatorParams, SensorParams, SimParams, RewardWeights):
        for f in dataclasses.fields(cls):
            m = f.metadata
            if "ge" in m and "le" in m:
                cell = f"`{cls.__name__}.{f.name}` | [{m['ge']:g}, {m['le']:g}]"
                assert cell in text, cell


HUGE = 10**400  # an integer beyond every float: math.isfinite(HUGE) raises OverflowError


@pytest.mark.parametrize("value", [HUGE, -HUGE, math.inf, math.nan, True, "1", None, np.float64("nan")])
def test_one_number_test_refuses_what_no_float_holds(value: object) -> None:
    from hydro_env.params import is_finite_number

    assert not is_finite_number(value)


def test_numbers_beyond_a_float_are_refused_in_one_line_everywhere(tmp_path) -> None:  # noqa: ANN001
    """Huge integers as environment arguments, parameter overrides and scenario values: a
    ValueError whose message quotes a bounded part of the value (OverflowError before)."""
    from hydro_env import HydroImpedanceEnv
    from hydro_env.scenario import load_scenario

    for kw in ({"agent_dt": HUGE}, {"w_v": HUGE}, {"w_F": -HUGE}, {"w_a": HUGE},
               {"termination_penalty": HUGE}, {"preference": HUGE}):
        with pytest.raises(ValueError, match=next(iter(kw))) as info:
            HydroImpedanceEnv(**kw)
        assert len(str(info.value)) < 200 and "characters)" in str(info.value)
    with pytest.raises(ValueError, match="ActuatorParams.m"):
        ActuatorParams.default().replace(m=HUGE)
    path = tmp_path / "s.yaml"
    path.write_text("name: s\nduration: 2.0\nvelocity: {kind: constant, value: 1.0e400}\n"
                    "load: {nominal: -1.0, steps: [[0.0, -1.0]], ramp: 0.05}\n")
    with pytest.raises(ValueError, match="expected a finite number"):
        load_scenario(str(path))


def test_the_environments_weighting_and_impedance_arguments_are_checked() -> None:
    """A preference beside the weights it sets is refused even when they are the defaults
    (one of them would be ignored); impedance_params of another type is a TypeError that
    names it (an AttributeError before)."""
    from hydro_env import EnvConfig, HydroImpedanceEnv

    for kw in ({"w_v": 1.0, "preference": 0.5}, {"w_F": 1.0, "preference": "random"},
               {"config": {"w_v": 1.0, "preference": 0.5}},
               {"config": EnvConfig(w_v=3.0), "preference": 0.5}):
        with pytest.raises(ValueError, match="give one or the other"):
            HydroImpedanceEnv(**kw)
    with pytest.raises(TypeError, match="impedance_params must be"):
        HydroImpedanceEnv(impedance_params="junk")
    env = HydroImpedanceEnv(preference=0.9)  # alone it sets the weights
    assert env.core.weights.w_F == pytest.approx(1.8)
