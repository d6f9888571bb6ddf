"""The compiled kernel against the plain-Python reference (1e-9 relative over 1 s)."""

from __future__ import annotations

import math
import subprocess
import sys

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


# ------------------------------------------------------------------------------- lanes


def _lane_episodes() -> list[tuple[object, object, bool]]:
    """Seven different episodes for the lanes, with their schedules and impedance switch:
    noise, ideal sensors, plain EDOBC, the b2 model with valve dynamics, tank pressure,
    a perturbed plant with a disturbance at 5 substeps, the paper's table and a learned
    one in the loop."""
    from hydro_env import parse_scenario
    from hydro_env.baselines import FuzzyScheduler
    from hydro_env.baselines.fuzzy_learn import TableCoder
    from hydro_env.params import ImpedanceParams, SimParams

    coder = TableCoder(ImpedanceParams.default())
    learned = FuzzyScheduler(coder.decode(np.random.default_rng(5).uniform(0, 1, coder.size)))
    dist = parse_scenario({"name": "dist", "duration": 1.0,
                           "velocity": {"kind": "constant", "value": 0.03},
                           "load": {"steps": [[0.0, -1.2], [0.5, -0.8]], "ramp": 0.05},
                           "disturbance": {"bias": 600.0, "amplitude": 1500.0, "omega": 9.0,
                                           "phase": 0.3}})
    b2 = EdobcParams.default().replace(load_model="b2", k12=1e10)
    return [
        (make_episode("paper_fig11", sensor_noise=True, seed=3), (300.0, 1.0e6), True),
        (make_episode("paper_fig12", sensor_noise=False), (550.0, 2.4e6), False),
        (make_episode("paper_fig13", sensor_noise=True, seed=1, gains=b2,
                      plant_overrides={"valve_dynamics": True}), (550.0, 2.4e6), True),
        (make_episode("paper_fig12", sensor_noise=True, seed=4, plant_overrides={"Pt": 2e5}),
         (550.0, 2.4e6), True),
        (make_episode(dist, sensor_noise=True, seed=8, plant_overrides={"m": 190.0, "b3": 900.0},
                      sim=SimParams.default().replace(n_substeps=5)), (300.0, 1.0e6), True),
        (make_episode("paper_fig11", sensor_noise=True, seed=2), FuzzyScheduler(), True),
        (make_episode("paper_fig14", sensor_noise=True, seed=3), learned, True),
    ]


def _lanes_setup(episodes: list, n_ticks: int) -> tuple[np.ndarray, ...]:
    """Blocks, noise, schedules and traces of ``episodes`` for closed_loop_lanes; a block
    beyond the episodes holds a copy of the first and is left out of the lanes."""
    from hydro_env import _kernel
    from hydro_env._layout import N_TR
    from hydro_env.episode import pack_episode, pack_in_loop_table

    n = len(episodes) + 1
    S = np.stack([pack_episode(ep, imp, pack_in_loop_table(sch)) for ep, sch, imp in episodes]
                 + [pack_episode(episodes[0][0])])
    NOISE = np.stack([ep.noise[:n_ticks] for ep, _, _ in episodes] + [episodes[0][0].noise[:n_ticks]])
    MB = np.ones((_kernel.LANES, 2))
    for k, (_, sch, _) in enumerate(episodes):
        if isinstance(sch, tuple):
            MB[k] = sch
    TRACE = np.zeros((n, n_ticks, N_TR))
    return S, NOISE, MB, TRACE


def test_lanes_match_the_reference_lane_by_lane() -> None:
    """Seven different actuators in one lane group (one lane empty), 1 s: every lane's
    trace agrees with the Python reference to 1e-9, and equals the scalar kernel's bit for
    bit, as do the blocks' final states; the empty lane's block is not touched."""
    from hydro_env import _kernel

    assert _kernel.LANES >= 8
    episodes = _lane_episodes()
    n = 1000
    S, NOISE, MB, TRACE = _lanes_setup(episodes, n)
    S_scalar = S.copy()
    rows = np.full(_kernel.LANES, -1, dtype=np.int64)
    rows[:len(episodes)] = np.arange(len(episodes))
    flags = np.zeros(_kernel.LANES, dtype=np.int64)
    done = np.zeros(_kernel.LANES, dtype=np.int64)
    untouched = S[-1].copy()
    _kernel.closed_loop_lanes(S, rows, NOISE, np.zeros(len(S), dtype=np.int64), n, MB, TRACE,
                              np.zeros(_kernel.W_LEN), (flags, done), True)  # in-loop tables
    assert np.array_equal(S[-1], untouched, equal_nan=True)
    for k, (ep, sch, imp) in enumerate(episodes):
        ref, flag_r = run_reference(ep, sch, impedance=imp, n_ticks=n)
        assert flags[k] == flag_r and done[k] == n
        assert_traces_agree(TRACE[k], ref)
        trace = np.zeros_like(TRACE[k])
        flag_s = _kernel.closed_loop(S_scalar[k], NOISE[k], n, MB[k, 0], MB[k, 1], trace, True)
        assert flag_s == flags[k]
        assert np.array_equal(trace, TRACE[k]) and np.array_equal(S_scalar[k], S[k], equal_nan=True), k


def test_a_lane_that_stops_or_turns_nonphysical_leaves_the_others_alone() -> None:
    """One lane driven into its end stop (FLAG_STOP, it runs on), one that turns
    non-physical (it stops at that tick), the rest running: each lane ends as the scalar
    kernel leaves it, bit for bit."""
    from hydro_env import _kernel
    from hydro_env._layout import B0, P, X

    episodes = [(make_episode("paper_fig11", sensor_noise=True, seed=s), (300.0, 1e6), True)
                for s in range(8)]
    n = 200
    S, NOISE, MB, TRACE = _lanes_setup(episodes, n)
    S[2, B0.x + X.x1] = S[2, B0.p + P.x_max] - 1e-4  # 0.1 mm from the stop, moving at it
    S[5, B0.x + X.P1] = np.nan
    S_scalar, TRACE_scalar = S.copy(), TRACE.copy()
    rows = np.arange(_kernel.LANES, dtype=np.int64)
    flags = np.zeros(_kernel.LANES, dtype=np.int64)
    done = np.zeros(_kernel.LANES, dtype=np.int64)
    _kernel.closed_loop_lanes(S, rows, NOISE, np.zeros(len(S), dtype=np.int64), n, MB, TRACE,
                              np.zeros(_kernel.W_LEN), (flags, done))
    assert flags[2] == _kernel.FLAG_STOP and done[2] == n
    assert flags[5] == _kernel.FLAG_NONPHYSICAL and done[5] == 1
    assert all(flags[k] == _kernel.FLAG_OK and done[k] == n for k in (0, 1, 3, 4, 6, 7))
    for k in range(_kernel.LANES):
        flag = _kernel.closed_loop(S_scalar[k], NOISE[k], n, MB[k, 0], MB[k, 1], TRACE_scalar[k])
        assert flag == flags[k]
        assert np.array_equal(S_scalar[k], S[k], equal_nan=True), k
        assert np.array_equal(TRACE_scalar[k], TRACE[k], equal_nan=True), k


def test_a_block_with_an_in_loop_table_needs_the_fuzzy_variant() -> None:
    """The kernel's variant without the in-loop table (``fuzzy`` left out) refuses a block
    that has one, in the scalar kernel and in lanes, rather than run it without its
    scheduler."""
    from hydro_env import _kernel
    from hydro_env.episode import pack_in_loop_table

    episodes = _lane_episodes()
    n = 5
    S, NOISE, MB, TRACE = _lanes_setup(episodes, n)
    with_table = [k for k, (_, sch, _) in enumerate(episodes) if pack_in_loop_table(sch) is not None]
    assert with_table
    with pytest.raises(ValueError, match="needs fuzzy=True"):
        _kernel.closed_loop(S[with_table[0]].copy(), NOISE[0], n, 1.0, 1.0, TRACE[0].copy())
    rows = np.arange(_kernel.LANES, dtype=np.int64)
    rows[len(episodes):] = -1
    with pytest.raises(ValueError, match="needs fuzzy=True"):
        _kernel.closed_loop_lanes(S.copy(), rows, NOISE, np.zeros(len(S), dtype=np.int64), n, MB,
                                  TRACE.copy(), np.zeros(_kernel.W_LEN),
                                  (np.zeros(_kernel.LANES, dtype=np.int64),
                                   np.zeros(_kernel.LANES, dtype=np.int64)))


def test_a_default_env_calls_the_variant_without_the_in_loop_table() -> None:
    """In a fresh process, a default env's steps (single, and vector in lanes) call only the
    kernel's variant with ``fuzzy`` left out, whose table code numba prunes (the test above
    shows that variant refusing a block with a table); an env with an in-loop table brings
    in the variant with it. Read from the dispatchers' signatures, which hold compiled and
    cache-loaded variants alike."""
    code = ("import numpy as np, gymnasium as gym, hydro_env\n"
            "from hydro_env import _kernel\n"
            "def last():\n"
            "    return sorted({str(s[-1]) for d in (_kernel.env_step, _kernel.step_group)\n"
            "                   for s in d.signatures})\n"
            "env = gym.make('HydroImpedance-v2'); env.reset(seed=0); env.step(np.zeros(2))\n"
            "v = hydro_env.HydroImpedanceVectorEnv(12); v.reset(seed=0); v.step(np.zeros((12, 2)))\n"
            "print(last())\n"
            "from hydro_env.baselines import FuzzyScheduler\n"
            "env = gym.make('HydroImpedance-v2', in_loop_table=FuzzyScheduler())\n"
            "env.reset(seed=0); env.step(np.zeros(2))\n"
            "print(last())\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         timeout=600).stdout.splitlines()
    assert out == ["['omitted(default=None)']", "['bool', 'omitted(default=None)']"], out


@pytest.mark.parametrize("num_envs", [2, 5, 21])
def test_batch_steps_in_lanes_equal_the_scalar_kernel(num_envs: int) -> None:
    """Randomized episodes (plants that need 4 or 5 substeps, mixed in the lanes), each
    environment active or not at random per step, so that lanes end at different ticks and
    groups change: the lane kernel leaves every block, observation and result exactly as
    the scalar one does."""
    from hydro_env._layout import B0
    from hydro_env.batch import KERNELS, BatchCore

    cores = {}
    for kernel in KERNELS:
        core = BatchCore(num_envs, scenario="train")
        core.use_kernel(kernel)
        for i in range(num_envs):
            core.reset_env(i, np.random.default_rng(100 + i))
        cores[kernel] = core
    assert len(np.unique(cores["lanes"].S[:, B0.n_sub])) > 1 or num_envs < 8
    rng = np.random.default_rng(0)
    for _ in range(60):
        actions = rng.uniform(-1, 1, (num_envs, 2))
        active = rng.uniform(size=num_envs) < 0.7
        for core in cores.values():
            core.step(actions, active)
    a, b = cores["lanes"], cores["scalar"]
    assert np.array_equal(a.S, b.S, equal_nan=True) and np.array_equal(a.observe(), b.observe())
    with pytest.raises(ValueError, match="kernel must be one of"):
        a.use_kernel("simd")
    with pytest.raises(TypeError, match="kernel"):  # an internal choice, not an env argument
        BatchCore(2, kernel="scalar")


def test_the_lane_loops_are_vectorized() -> None:
    """The lanes' plant derivative, sensors and EDOBC compile to packed (SIMD) arithmetic:
    a numba or code change that turns a hot loop back into scalar code fails here.
    (Compiled anew: numba does not show the machine code of a cached function.)"""
    import platform
    import re

    import numba

    from hydro_env import _kernel

    if platform.machine() not in ("x86_64", "AMD64"):
        pytest.skip("the instruction names checked are x86-64's")
    need = {"rhs_lanes": {"divpd": 4, "sqrtpd": 2, "mulpd": 8},
            "measure_lanes": {"mulpd": 8, "divpd": 2},
            "edobc_lanes": {"divpd": 4, "sqrtpd": 2, "mulpd": 8}}
    for name, counts in need.items():
        f = numba.njit(error_model="numpy")(getattr(_kernel, name).py_func)
        f(np.ones(_kernel.W_LEN))
        packed = re.findall(r"^\s+v?(divpd|sqrtpd|mulpd)\s", f.inspect_asm(f.signatures[0]), re.M)
        for op, n in counts.items():
            assert packed.count(op) >= n, (name, op, packed.count(op))
