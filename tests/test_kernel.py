"""The compiled kernel against the plain-Python reference (1e-9 relative over 1 s)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from hydro_env._layout import TRACE_NAMES
from hydro_env.episode import make_episode, run_fast
from hydro_env.params import EdobcParams
from hydro_env.reference import run_reference


def assert_traces_agree(fast: np.ndarray, ref: np.ndarray, rtol: float = 1e-9) -> None:
    assert fast.shape == ref.shape
    for i, name in enumerate(TRACE_NAMES):
        scale = max(np.max(np.abs(ref[:, i])), 1e-30)
        err = np.max(np.abs(fast[:, i] - ref[:, i])) / scale
        assert err <= rtol, f"{name}: relative difference {err:.3g}"


def test_fast_tanh_equals_tanh() -> None:
    from hydro_env._kernel import fast_tanh

    ys = np.concatenate([np.linspace(-40, 40, 200001), [-800.0, -1e-300, 0.0, 1e-300, 800.0]])
    err = max(abs(fast_tanh(float(y)) - math.tanh(y)) for y in ys)
    assert err <= 2 * np.finfo(float).eps  # 2 ulp of 1.0


def test_exp_clamped_is_libm_exp_to_one_ulp() -> None:
    """The kernel's vectorizable exp against libm's over its whole range, and at the edges."""
    from hydro_env._kernel import exp_clamped

    xs = np.concatenate([np.linspace(-708.0, 709.0, 400001), np.linspace(-1.0, 1.0, 100001),
                         [0.0, -0.0, 1e-300, -1e-300, 0.5 * math.log(2.0), -0.5 * math.log(2.0)]])
    got = np.array([exp_clamped(float(x)) for x in xs])
    want = np.exp(xs)
    assert np.max(np.abs(got - want) / np.spacing(want)) <= 1.0
    assert exp_clamped(0.0) == 1.0
    # beyond the interval: clamped, not inf or 0; NaN stays NaN
    assert exp_clamped(1e4) == exp_clamped(709.0) and math.isfinite(exp_clamped(1e4))
    assert exp_clamped(-1e4) == exp_clamped(-708.0) > 0.0
    assert math.isnan(exp_clamped(math.nan))


def varying_schedule(t: float, signals: dict[str, float]) -> tuple[float, float]:
    """(m_c, b_c) that changes at every tick and depends on the measured force."""
    return 100.0 + 900.0 * (0.5 + 0.5 * np.sin(40.0 * t)), 8e5 + 10.0 * abs(
        signals["load_force_measured"])


@pytest.mark.parametrize("scenario", ["paper_fig11", "paper_fig7"])
def test_fast_matches_reference_1s_noise_impedance(scenario: str) -> None:
    ep = make_episode(scenario, sensor_noise=True, seed=3)
    fast, flag_f = run_fast(ep, (300.0, 1.0e6), impedance=True)
    ref, flag_r = run_reference(ep, (300.0, 1.0e6), impedance=True, n_ticks=1000)
    assert flag_f == flag_r == 0
    assert_traces_agree(fast[:1000], ref)


def test_fast_matches_reference_with_tick_varying_schedule() -> None:
    # a load step inside the first second, so that the impedance rule is active
    from hydro_env import parse_scenario

    sc = parse_scenario({"name": "step", "duration": 1.0,
                         "velocity": {"kind": "constant", "value": 0.03},
                         "load": {"steps": [[0.0, -1.0], [0.4, -0.6]], "ramp": 0.05}})
    ep = make_episode(sc, sensor_noise=True, seed=5)
    fast, _ = run_fast(ep, varying_schedule, impedance=True)
    ref, _ = run_reference(ep, varying_schedule, impedance=True)
    assert np.max(np.abs(ref[:, TRACE_NAMES.index("velocity_adjustment")])) > 1e-4
    assert_traces_agree(fast, ref)


def test_fast_matches_reference_b2_model_and_valve_dynamics() -> None:
    gains = EdobcParams.default().replace(load_model="b2", k12=1e10)
    ep = make_episode("paper_fig13", sensor_noise=True, seed=1, gains=gains,
                      plant_overrides={"valve_dynamics": True})
    fast, _ = run_fast(ep, (550.0, 2.4e6), impedance=True)
    ref, _ = run_reference(ep, (550.0, 2.4e6), impedance=True, n_ticks=1000)
    assert_traces_agree(fast[:1000], ref)


def test_fast_matches_reference_ideal_sensors_no_impedance() -> None:
    ep = make_episode("paper_fig12", sensor_noise=False)
    fast, _ = run_fast(ep, (550.0, 2.4e6), impedance=False)
    ref, _ = run_reference(ep, (550.0, 2.4e6), impedance=False, n_ticks=1000)
    assert_traces_agree(fast[:1000], ref)


def test_fast_matches_reference_with_the_in_loop_fuzzy_scheduler() -> None:
    from hydro_env.baselines import FuzzyScheduler

    ep = make_episode("paper_fig11", sensor_noise=True, seed=2)
    fast, _ = run_fast(ep, FuzzyScheduler(), impedance=True)
    ref, _ = run_reference(ep, FuzzyScheduler(), impedance=True, n_ticks=1000)
    assert_traces_agree(fast[:1000], ref)


def test_fast_matches_reference_with_tank_pressure() -> None:
    """Pt != 0 in the true plant (the controller's model keeps Pt = 0): the load force,
    its measurement and the flows agree between kernel and reference."""
    ep = make_episode("paper_fig12", sensor_noise=True, seed=4, plant_overrides={"Pt": 2e5})
    fast, _ = run_fast(ep, (550.0, 2.4e6), impedance=True)
    ref, _ = run_reference(ep, (550.0, 2.4e6), impedance=True, n_ticks=1000)
    assert_traces_agree(fast[:1000], ref)


def test_fast_matches_reference_with_a_learned_table_in_the_loop() -> None:
    """Moved peaks, per-rule output sets, its own scaling and the log map, at 1 kHz."""
    from hydro_env.baselines import FuzzyScheduler
    from hydro_env.baselines.fuzzy_learn import TableCoder
    from hydro_env.params import ImpedanceParams

    coder = TableCoder(ImpedanceParams.default())
    table = FuzzyScheduler(coder.decode(np.random.default_rng(5).uniform(0, 1, coder.size)))
    ep = make_episode("paper_fig13", sensor_noise=True, seed=3)
    fast, _ = run_fast(ep, table, impedance=True)
    ref, _ = run_reference(ep, table, impedance=True, n_ticks=1000)
    assert_traces_agree(fast[:1000], ref)


def test_fast_matches_reference_with_disturbance_and_a_perturbed_true_plant() -> None:
    """d(t) != 0 and a true plant that differs from the controller's model, drawn at random:
    traces agree, and so do the controller's estimator states at the end."""
    from hydro_env import parse_scenario
    from hydro_env.episode import pack_episode
    from hydro_env.params import ActuatorParams

    rng = np.random.default_rng(17)
    base = ActuatorParams.default()
    plant = {k: float(getattr(base, k) * rng.uniform(0.8, 1.2)) for k in ("m", "beta_e", "b1",
                                                                           "b3")}
    sc = parse_scenario({"name": "dist", "duration": 1.0,
                         "velocity": {"kind": "constant", "value": 0.03},
                         "load": {"steps": [[0.0, -1.2], [0.5, -0.8]], "ramp": 0.05},
                         "disturbance": {"bias": 600.0, "amplitude": 1500.0, "omega": 9.0,
                                         "phase": 0.3}})
    ep = make_episode(sc, sensor_noise=True, seed=8, plant_overrides=plant)
    assert ep.plant.m != ep.model.m
    fast, flag_f = run_fast(ep, (300.0, 1.0e6), impedance=True)
    ref, flag_r = run_reference(ep, (300.0, 1.0e6), impedance=True)
    assert flag_f == flag_r == 0
    assert_traces_agree(fast, ref)
    # the estimator states at the end: the kernel's controller block against the Edobc object
    from hydro_env import _kernel
    from hydro_env import _layout as L

    block = pack_episode(ep)
    trace = np.zeros((ep.n_ticks, L.N_TR))
    _kernel.closed_loop(block, ep.noise, ep.n_ticks, 300.0, 1.0e6, trace)
    assert np.array_equal(trace, fast)
    c = L.CONTROLLER.unpack(block[L.B0.c:L.B1.c])
    box: list = []
    run_reference(ep, (300.0, 1.0e6), impedance=True, controller_out=box)
    ctl = box[0]
    for name in ("x2p_hat", "b1_hat", "b2_hat", "b3_hat", "d_hat", "integral", "alpha3_dot"):
        want = getattr(ctl, name)
        assert c[name] == pytest.approx(want, rel=1e-9, abs=1e-12 * max(1.0, abs(want))), name
    assert ctl.d_hat != ep.gains.d_hat0  # the observer moved under d(t)


def test_a_run_in_chunks_equals_one_call(monkeypatch: pytest.MonkeyPatch) -> None:
    """Long runs go through the kernel in chunks (so that Ctrl-C is handled between them);
    the chunks continue each other exactly: the same trace, bit for bit."""
    from hydro_env import episode

    ep = make_episode("paper_fig11", sensor_noise=True, seed=2)
    whole, flag = run_fast(ep, (400.0, 1.2e6))
    monkeypatch.setattr(episode, "CHUNK_SUBSTEPS", 4 * 377)  # 377 ticks a chunk, uneven
    chunked, flag2 = run_fast(ep, (400.0, 1.2e6))
    assert flag == flag2 and np.array_equal(whole, chunked)
    from hydro_env import sim

    u = np.random.default_rng(0).uniform(-2, 2, 3000)
    one = sim.simulate_open_loop(u, -1.0)
    monkeypatch.setattr(sim, "CHUNK_SUBSTEPS", 4 * 101)
    assert all(np.array_equal(one[k], v) for k, v in sim.simulate_open_loop(u, -1.0).items())


def test_the_kernel_cache_is_keyed_on_the_layouts_and_the_sources_compiled_in() -> None:
    """Every cached function of the kernel carries CACHE_KEY in its on-disk index key, so
    an edited layout, fuzzy kernel or shared formula never loads stale machine code. This
    is the one private numba access (``_cache._index_key``): a numba that moves it fails
    here, not silently."""
    from numba.core.registry import CPUDispatcher

    from hydro_env import _fuzzy, _kernel, formulas

    own = [f for f in vars(_kernel).values()
           if isinstance(f, CPUDispatcher) and f.py_func.__module__ == _kernel.__name__]
    assert len(own) > 20 and _kernel.KEYED == len(own)
    assert set(_kernel.COMPILED_IN) == {_fuzzy.__file__, formulas.__file__}
    _kernel.sroot(2e5, 1e5)
    f = _kernel.sroot
    key = f._cache._index_key(f.signatures[0], f.targetctx.codegen())
    assert key[-1] == _kernel.CACHE_KEY


def test_the_shared_formulas_from_python_and_numpy() -> None:
    """The formulas take numbers and arrays alike and are the textbook expressions."""
    from hydro_env.formulas import band_half_width, band_violation, floored_half_width, load_force

    assert load_force(3.85e-3, 2.5e6, 5e5) == 3.85e-3 * (2.5e6 - 5e5)
    f = np.array([900.0, 1000.0, 1200.0, 700.0])
    assert np.array_equal(band_violation(f, 1000.0, band_half_width(0.1, 1000.0)),
                          [0.0, 0.0, 100.0, 200.0])
    assert floored_half_width(0.1, 0.0, 770.0) == 770.0
    assert floored_half_width(0.1, -2e4, 770.0) == 2000.0
