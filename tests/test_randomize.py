"""The randomized `train` distribution."""

from __future__ import annotations

import numpy as np
import pytest

from hydro_env import ScenarioDistribution, load_scenario_source
from hydro_env.randomize import parse_distribution
from hydro_env.scenario import Scenario


def draws(n: int = 300, seed: int = 0) -> list[Scenario]:
    dist = load_scenario_source("train")
    assert isinstance(dist, ScenarioDistribution)
    rng = np.random.default_rng(seed)
    return [dist.sample(rng) for _ in range(n)]


def test_train_distribution_ranges() -> None:
    scs = draws()
    kinds = {"constant": 0, "steps": 0, "sine": 0}
    n_load_steps = set()
    for sc in scs:
        assert sc.duration == 10.0
        t = np.linspace(0, sc.duration, 1001)
        v = np.array([sc.velocity.evaluate(ti)[0] for ti in t])
        assert np.all(v >= 0.01 - 1e-12) and np.all(v <= 0.05 + 1e-12)
        if sc.velocity.kind == "steps":
            kinds["steps"] += 1
            assert 2 <= len(sc.velocity.steps) <= 4
        elif sc.velocity.amplitude == 0.0:
            kinds["constant"] += 1
        else:
            kinds["sine"] += 1
        u = [val for _, val in sc.load.steps]
        assert all(-4.0 <= x <= -0.5 for x in u)
        assert sc.load_nominal == u[0]
        n_load_steps.add(len(u) - 1)
        times = [tt for tt, _ in sc.load.steps]
        gaps = np.diff(times)
        assert np.all(gaps >= 0.05)
        for name in ("m", "beta_e", "b1", "b3"):
            base = {"m": 175.0, "beta_e": 7e8, "b1": 3000.0, "b3": 400.0}[name]
            assert 0.8 * base <= sc.plant[name] <= 1.2 * base
        d = sc.disturbance
        assert abs(d.bias) <= 1000.0 and 0.0 <= d.amplitude <= 2000.0
    assert all(count > 50 for count in kinds.values()), kinds
    assert n_load_steps == {0, 1, 2, 3}
    with_dist = sum(sc.disturbance.amplitude > 0 or sc.disturbance.bias != 0 for sc in scs)
    assert 100 < with_dist < 200  # probability 0.5


def test_sampling_is_reproducible() -> None:
    a, b, c = draws(20, 5), draws(20, 5), draws(20, 6)
    assert a == b
    assert a != c


@pytest.mark.parametrize(("patch", "message"), [
    ({"velocity": {"kinds": ["constant", "ramp"]}}, "kinds"),
    ({"velocity": {"rang": [0.0, 0.1]}}, "rang"),
    ({"load": {"range": [-4.0, 1.0]}}, r"load\.range"),
    ({"plant": {"mass": 0.2}}, "mass"),
    ({"plant": {"m": 1.5}}, r"plant\.m"),
    ({"disturbance": {"probability": 2.0}}, "probability"),
    ({"load": {"steps": [0, 40]}}, r"load\.steps"),
])
def test_bad_distributions_name_the_key(patch: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        parse_distribution({"name": "x", "duration": 10.0, "randomize": patch})


def _widest_train() -> ScenarioDistribution:
    """The built-in ``train`` distribution with every plant spread at its allowed limit."""
    import copy

    from hydro_env.randomize import SPREAD_LIMITS
    from hydro_env.yaml_files import config_dir, read_yaml

    data = copy.deepcopy(read_yaml(config_dir() / "scenarios" / "train.yaml"))
    data["randomize"]["plant"] = dict(SPREAD_LIMITS)
    return parse_distribution(data)


def test_every_corner_of_the_widest_spread_has_a_steady_state() -> None:
    """All 2^8 corners of the allowed plant box, at the train ranges' extreme commands, load
    commands and disturbances: the steady start exists (plant.steady_state does not raise)."""
    import itertools

    from hydro_env.params import ActuatorParams
    from hydro_env.plant import steady_state
    from hydro_env.randomize import SPREAD_LIMITS

    base = ActuatorParams.default()
    for signs in itertools.product((-1.0, 1.0), repeat=len(SPREAD_LIMITS)):
        p = base.replace(**{k: getattr(base, k) * (1.0 + s * lim)
                            for (k, lim), s in zip(SPREAD_LIMITS.items(), signs, strict=True)})
        for v, u_l, d in itertools.product((0.01, 0.05), (-4.0, -0.5), (-3000.0, 3000.0)):
            steady_state(p, v, u_l, d)


def test_ten_thousand_resets_at_the_widest_spread_all_start() -> None:
    """reset() of the train distribution never fails: 10,000 draws at the widest spreads."""
    from hydro_env.episode import start_state

    dist = _widest_train()
    rng = np.random.default_rng(2026)
    for _ in range(10_000):
        sc = dist.sample(rng)
        x0, _ = start_state(sc, sc.actuator())
        assert np.all(np.isfinite(x0))


def test_a_spread_beyond_its_limit_is_refused() -> None:
    with pytest.raises(ValueError, match=r"randomize\.plant\.Ps"):
        parse_distribution({"name": "x", "duration": 10.0, "randomize": {"plant": {"Ps": 0.3}}})


def test_sensor_noise_in_a_distribution_must_be_a_bool() -> None:
    with pytest.raises(ValueError, match=r"sensors\.noise must be true or false"):
        parse_distribution({"name": "x", "duration": 10.0, "randomize": {},
                            "sensors": {"noise": "false"}})


from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.dictionaries(
    st.sampled_from(["m", "beta_e", "b1", "b3", "V_d", "kqx", "kqxL", "Ps", "eta", "mass"]),
    st.one_of(st.floats(0.0, 1.0), st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=3),
              st.booleans()), max_size=5), st.integers(0, 2**32 - 1))
def test_any_train_spread_is_a_clear_error_or_always_resets(spread: dict, seed: int) -> None:
    """Random plant spreads of the train distribution: refused naming the key, or 30 draws
    that all start (a steady state exists) and are finite."""
    import copy

    from hydro_env.episode import start_state
    from hydro_env.yaml_files import config_dir, read_yaml

    data = copy.deepcopy(read_yaml(config_dir() / "scenarios" / "train.yaml"))
    data["randomize"]["plant"] = spread
    try:
        dist = parse_distribution(data)
    except ValueError as exc:
        assert any(k in str(exc) for k in spread), str(exc)
        return
    rng = np.random.default_rng(seed)
    for _ in range(30):
        sc = dist.sample(rng)
        x0, _ = start_state(sc, sc.actuator())
        assert np.all(np.isfinite(x0))


#: SHA-256 over the first 200 train draws (profiles at 101 instants, plant, nominal load):
#: the draws of `train` never change, whatever options the distribution format grows.
TRAIN_DIGEST = "8fdc90fc9a08727c3ad355ed4ad2adbc550b926e91d0851af6a416ff1bd8ae09"


def test_train_draws_are_unchanged() -> None:
    import hashlib

    src = load_scenario_source("train")
    h = hashlib.sha256()
    for seed in range(200):
        sc = src.sample(np.random.default_rng(seed))
        for prof in (sc.velocity, sc.load, sc.disturbance.profile()):
            h.update(np.array([prof.evaluate(t)
                               for t in np.linspace(0, sc.duration, 101)]).tobytes())
        h.update(repr(sorted(sc.plant.items())).encode() + repr(sc.load_nominal).encode())
    assert h.hexdigest() == TRAIN_DIGEST


def test_the_distribution_options_draw_inside_their_ranges() -> None:
    dist = parse_distribution({
        "name": "x", "duration": 12.0, "sensors": {"pressure_noise_std": 4e4},
        "randomize": {
            "velocity": {"kinds": ["chirp", "steps"], "range": [0.01, 0.04], "chirp": [0.1, 0.8],
                         "steps": [1, 2], "ramp": [1.0, 3.0]},
            "load": {"kinds": ["chirp", "steps"], "range": [-3.0, -1.0], "chirp": [0.05, 0.3],
                     "steps": [1, 3], "ramp": [0.5, 2.0]},
            "disturbance": {"probability": 1.0, "kinds": ["steps"], "steps": [2, 4],
                            "bias": [-3000.0, 3000.0], "ramp": 0.1}}})
    rng = np.random.default_rng(0)
    kinds = set()
    for _ in range(300):
        sc = dist.sample(rng)
        kinds |= {("v", sc.velocity.kind), ("l", sc.load.kind)}
        t = np.linspace(0.0, sc.duration, 401)
        v = np.array([sc.velocity.evaluate(x)[0] for x in t])
        u = np.array([sc.load.evaluate(x)[0] for x in t])
        assert v.min() >= 0.01 - 1e-12 and v.max() <= 0.04 + 1e-12
        assert u.min() >= -3.0 - 1e-12 and u.max() <= -1.0 + 1e-12
        assert sc.load_nominal == u[0]
        for prof, (lo, hi) in ((sc.velocity, (1.0, 3.0)), (sc.load, (0.5, 2.0))):
            if prof.kind == "steps":
                assert lo <= prof.ramp <= hi
            else:  # the start and end frequencies inside the chirp interval
                f0 = prof.omega / (2 * np.pi)
                f1 = (prof.omega + prof.sweep * sc.duration) / (2 * np.pi)
                flo, fhi = (0.1, 0.8) if prof is sc.velocity else (0.05, 0.3)
                assert flo - 1e-12 <= f0 <= fhi + 1e-12 and flo - 1e-12 <= f1 <= fhi + 1e-12
        d = sc.disturbance.steps
        assert 3 <= len(d) <= 5 and all(-3000.0 <= x <= 3000.0 for _, x in d)
        assert sc.sensors == {"pressure_noise_std": 4e4}
    assert kinds == {("v", "chirp"), ("v", "steps"), ("l", "chirp"), ("l", "steps")}


@pytest.mark.parametrize(("patch", "message"), [
    ({"velocity": {"kinds": ["ramp"]}}, "velocity.kinds"),
    ({"velocity": {"kinds": "sine"}}, "velocity.kinds"),
    ({"load": {"kinds": ["sine"]}}, "load.kinds"),
    ({"load": {"ramp": [0.0, 1.0]}}, "load.ramp"),
    ({"load": {"ramp": [2.0, 1.0]}}, "load.ramp"),
    ({"velocity": None, "load": 5}, "randomize.load"),
    ({"disturbance": {"kinds": ["chirp"]}}, "disturbance.kinds"),
    ({"velocity": {"chirp": [0.1, 50.0]}}, "velocity.chirp"),
])
def test_bad_distribution_options_name_the_key(patch: dict, message: str) -> None:
    with pytest.raises(ValueError, match=message):
        parse_distribution({"name": "x", "duration": 10.0, "randomize": patch})


@pytest.mark.parametrize("draws", [4, pytest.param(None, marks=pytest.mark.slow)],
                         ids=["first_4", "all"])
def test_every_shift_draw_resets_and_runs(draws: int | None) -> None:
    """Each family of the shift suite: its episodes start (a steady state exists) and run
    under plain EDOBC to finite metrics; the first ``draws`` of each family in the default
    run, every one (32 a family) in the slow run."""
    from hydro_env.benchmark import protocol
    from hydro_env.evaluation import episode_metrics_batch

    for scenario, all_seeds in protocol.suite("shift"):
        seeds = all_seeds[:draws]
        ms = episode_metrics_batch(None, scenario, seeds, impedance=False)
        assert len(ms) == len(seeds)
        assert all(np.isfinite(m["total_cost"]) for m in ms)
