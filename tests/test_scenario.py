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
            packed = prof.pack()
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
