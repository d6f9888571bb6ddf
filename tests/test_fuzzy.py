"""The fuzzy scheduler: fast path against scikit-fuzzy, tables, policy shape."""

from __future__ import annotations

import itertools
import math
import tempfile
from pathlib import Path

import numpy as np
import pytest
import yaml

from hydro_env import ActionMap, HydroImpedanceEnv
from hydro_env._fuzzy import centroid
from hydro_env.baselines import FuzzyScheduler, load_fuzzy_config
from hydro_env.yaml_files import config_dir


@pytest.fixture(scope="module")
def fuzzy() -> FuzzyScheduler:
    return FuzzyScheduler()


def _reference_outputs(args: tuple[str, list]) -> list[tuple[float, float]]:
    """scikit-fuzzy's (M, B) of a table (given by its YAML text) at each point (pool worker)."""
    text, pts = args
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "table.yaml"
        path.write_text(text)
        sim = FuzzyScheduler(path).reference_system()
    return [FuzzyScheduler.reference_infer(sim, *p) for p in pts]


def worst_reference_gap(table: FuzzyScheduler, pts: list) -> float:
    """Largest |dM|, |dB| of the fast path against scikit-fuzzy over ``pts`` (printed).

    scikit-fuzzy takes about 0.3 s a point, so the points are split over two processes.
    """
    from concurrent.futures import ProcessPoolExecutor
    from multiprocessing import get_context

    from hydro_env.baselines.fuzzy import write_fuzzy_config

    with tempfile.TemporaryDirectory() as tmp:
        text = write_fuzzy_config(table.config, Path(tmp) / "t.yaml", "reference").read_text()
    pts = [tuple(float(x) for x in p) for p in pts]
    halves = [pts[0::2], pts[1::2]]
    with ProcessPoolExecutor(2, mp_context=get_context("spawn")) as pool:
        refs = list(pool.map(_reference_outputs, [(text, h) for h in halves]))
    worst = 0.0
    for half, ref in zip(halves, refs, strict=True):
        for p, (m_ref, b_ref) in zip(half, ref, strict=True):
            m, b = table.infer(*p)
            worst = max(worst, abs(float(m) - m_ref), abs(float(b) - b_ref))
    print(f"{len(pts)} inputs: max |dM|, |dB| = {worst:.3g}")
    return worst


#: every input in the slow run; every sixth in the default one (scikit-fuzzy is slow: the
#: default run's time on a busy machine, docs/speed.md)
STRIDES = [6, pytest.param(1, marks=pytest.mark.slow)]


@pytest.mark.parametrize("stride", STRIDES, ids=["sixth", "all"])
def test_fast_path_matches_scikit_fuzzy(fuzzy: FuzzyScheduler, stride: int) -> None:
    """>= 500 inputs (every sixth of each kind in the default run, the corners all):
    random, on the universes' edges, corners and set peaks; |dM|, |dB| <= 1e-3."""
    rng = np.random.default_rng(2024)
    kinds = [list(rng.uniform([0, -1, 0], [1, 1, 1], (300, 3)))]
    corners = list(itertools.product([0.0, 1.0], [-1.0, 1.0], [0.0, 1.0]))
    edge = rng.uniform([0, -1, 0], [1, 1, 1], (60, 3))
    for k in range(60):  # one coordinate pinned to a universe edge
        j = k % 3
        edge[k, j] = [0.0, 1.0][k % 2] if j != 1 else [-1.0, 1.0][k % 2]
    kinds.append(list(edge))
    kinds.append([(a / 6, b / 3 - 1, c / 6) for a in range(7) for b in range(7) for c in (0, 3, 6)])
    kinds.append(list(rng.uniform([-0.5, -2, -0.5], [1.5, 2, 1.5], (20, 3))))  # outside: clipped
    assert sum(map(len, kinds)) + len(corners) >= 500
    pts = corners + [p for kind in kinds for p in kind[::stride]]
    assert worst_reference_gap(fuzzy, pts) <= 1e-3


def test_centroid_is_exact() -> None:
    """A single fully active set: the centroid of a triangle (or a shoulder) is known."""
    from hydro_env._fuzzy import SCRATCH_LEN

    even = np.linspace(0.0, 1.0, 7)
    s = np.zeros(SCRATCH_LEN)
    s[3] = 1.0  # the middle of 7 sets: symmetric triangle around 0.5
    assert centroid(s, even, 0, 7) == pytest.approx(0.5, abs=1e-15)
    s[:] = 0.0
    s[0] = 1.0  # left shoulder inside [0, 1]: triangle 0 .. 1/6, centroid 1/18
    assert centroid(s, even, 0, 7) == pytest.approx(1 / 18, rel=1e-12)
    s[:] = 0.0
    s[2] = 0.5  # clipped triangle around 1/3: still symmetric
    assert centroid(s, even, 0, 7) == pytest.approx(1 / 3, rel=1e-12)
    # moved peaks: the triangle (0.1, 0.25, 0.7) has its centroid at the mean of its corners
    moved = np.array([0.0, 0.1, 0.25, 0.7, 1.0])
    s[:] = 0.0
    s[2] = 1.0
    assert centroid(s, moved, 0, 5) == pytest.approx((0.1 + 0.25 + 0.7) / 3, rel=1e-12)
    s[2] = 0.5  # clipped at 1/2: a trapezoid, centroid by hand
    xs = np.array([0.1, 0.175, 0.475, 0.7])  # corners of the trapezoid, heights 0, .5, .5, 0
    area = 0.5 * 0.5 * ((xs[3] - xs[0]) + (xs[2] - xs[1]))
    moment = (0.5 * 0.5 * 0.075 * (xs[0] + 2 * (xs[1] - xs[0]) / 3)
              + 0.5 * 0.3 * (xs[1] + xs[2]) / 2
              + 0.5 * 0.5 * 0.225 * (xs[2] + (xs[3] - xs[2]) / 3))
    assert centroid(s, moved, 0, 5) == pytest.approx(moment / area, rel=1e-12)


def test_table2_is_the_spec_reconstruction() -> None:
    cfg = load_fuzzy_config()
    for r in range(7):
        for i in range(7):
            assert cfg.table_B[r, i] == 7 - round(4 * i / 6) - abs(r - 3)
    # Table 1 from the paper, first and last rows (labels LS..LB = 0..6)
    assert list(cfg.table_M[0]) == [6, 6, 5, 5, 4, 4, 3]
    assert list(cfg.table_M[6]) == [3, 2, 2, 1, 1, 0, 0]


def test_infer_arrays_and_monotonicity(fuzzy: FuzzyScheduler) -> None:
    vc = np.linspace(0, 1, 11)
    M, B = fuzzy.infer(vc, 0.0, 0.0)
    assert M.shape == (11,) and np.all((M >= 0) & (M <= 1)) and np.all((B >= 0) & (B <= 1))
    # "B was chosen smaller when the discrepancy of load force or velocity command became larger"
    assert np.all(np.diff(B) <= 1e-12)
    _, B_df = fuzzy.infer(0.3, np.linspace(0, 1, 11), 0.0)
    assert np.all(np.diff(B_df) <= 1e-12)
    with pytest.raises(ValueError, match="finite"):
        fuzzy.infer(np.nan, 0.0, 0.0)


def test_predict_shapes(fuzzy: FuzzyScheduler) -> None:
    obs = np.zeros(13, dtype=np.float32)
    obs[:3] = (0.4, 0.2, 0.1)
    a, state = fuzzy.predict(obs)
    M, B = fuzzy.infer(0.4, 0.2, 0.1)
    assert a.shape == (2,) and a.dtype == np.float32 and state is None
    # the action gives the table's (m_c, b_c) (Eqs. 25-26) in the env's wide range ...
    imp = fuzzy.impedance
    m_c = imp.m_c_min + float(M) * (imp.m_c_max - imp.m_c_min)
    b_c = imp.b_c_min + float(B) * (imp.b_c_max - imp.b_c_min)
    assert ActionMap.named("wide").to_impedance(a) == pytest.approx((m_c, b_c), rel=1e-6)
    # ... and is 2*(M, B) - 1 in the paper's range
    paper = FuzzyScheduler(action_range="paper").predict(obs)[0]
    assert paper == pytest.approx([2 * M - 1, 2 * B - 1], abs=1e-6)
    batch = np.tile(obs, (5, 1))
    ab, _ = fuzzy.predict(batch, episode_start=np.ones(5, bool), deterministic=True)
    assert ab.shape == (5, 2) and np.allclose(ab, a)
    with pytest.raises(ValueError, match="shape"):
        fuzzy.predict(np.zeros((2, 2)))


def test_predict_in_the_env_is_a_function_of_the_observation(fuzzy: FuzzyScheduler) -> None:
    """Along an episode, each action is the table's (m_c, b_c) at that observation's entries
    0-2, whatever came before: replayed shuffled and as one batch, the actions are equal."""
    env = HydroImpedanceEnv(scenario="paper_fig11")
    obs, _ = env.reset(seed=0)
    seen, acts = [], []
    for _ in range(200):
        a, _ = fuzzy.predict(obs)
        seen.append(obs)
        acts.append(a)
        obs, *_ = env.step(a)
    seen_arr, acts_arr = np.array(seen), np.array(acts)
    assert len({tuple(a) for a in acts_arr.round(6)}) > 5  # the episode moves the table
    order = np.random.default_rng(1).permutation(len(seen))
    replay = np.array([fuzzy.predict(seen_arr[i])[0] for i in order])
    assert np.array_equal(replay, acts_arr[order])
    assert np.allclose(fuzzy.predict(seen_arr)[0], acts_arr, rtol=0, atol=1e-6)
    M, B = fuzzy.infer(seen_arr[:, 0], seen_arr[:, 1], seen_arr[:, 2])
    m_c, b_c = fuzzy.impedance_of(M, B)
    got = np.array([ActionMap.named("wide").to_impedance(a) for a in acts_arr])
    assert np.allclose(got[:, 0], m_c, rtol=2e-6) and np.allclose(got[:, 1], b_c, rtol=2e-6)


def test_edited_tables_are_used(tmp_path: Path) -> None:
    data = yaml.safe_load((config_dir() / "fuzzy.yaml").read_text())
    for row in data["rules"]["B"]["table"]:
        data["rules"]["B"]["table"][row] = ["LB"] * 7
    path = tmp_path / "fuzzy.yaml"
    path.write_text(yaml.safe_dump(data))
    _, B = FuzzyScheduler(path).infer(0.5, 0.0, 0.2)  # one rule at full strength
    assert B == pytest.approx(1 - 1 / 21, rel=1e-9)  # right shoulder of 8 sets: centroid 20/21


@pytest.mark.parametrize(("edit", "message"), [
    (lambda d: d["rules"]["M"]["table"].__setitem__("LS", ["LB"] * 6), "7 entries"),
    (lambda d: d["rules"]["B"]["table"]["ZO"].__setitem__(0, "XL"), "XL"),
    (lambda d: d.__setitem__("rulez", {}), "rulez"),
    (lambda d: d["inputs"].__setitem__("speed", {}), "speed"),
    (lambda d: d["inputs"]["V_c"].__setitem__("peaks", [0, 0.5, 0.4, 0.6, 0.7, 0.8, 1]),
     "peaks must increase"),
    (lambda d: d["inputs"]["dF_c"].__setitem__("peaks", [-0.9, -0.5, -0.2, 0, 0.2, 0.5, 1]),
     "low end"),
    (lambda d: d.__setitem__("scaling", {"dF_Lmax": 5e3}), "missing"),
    (lambda d: d.__setitem__("scaling", {"v_cmd": [0, 0.05], "force_rate": [0, 1e5],
                                         "dF_Lmax": 5e3, "m_c": [0, 1e5], "b_c": [1e2, 1e8],
                                         "output_map": "log"}), "scaling.m_c"),
    (lambda d: d.__setitem__("scaling", {"v_cmd": [0, 0.05], "force_rate": [0, 1e5],
                                         "dF_Lmax": 5e3, "m_c": [1, 1e5], "b_c": [1e2, 1e8],
                                         "output_map": "cubic"}), "output_map"),
])
def test_bad_fuzzy_files_name_the_problem(tmp_path: Path, edit, message: str) -> None:  # noqa: ANN001
    data = yaml.safe_load((config_dir() / "fuzzy.yaml").read_text())
    edit(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=message):
        load_fuzzy_config(path)


# --------------------------------------------------------------------------- any table


@pytest.fixture(scope="module")
def learned_like() -> FuzzyScheduler:
    """A table with every learnable part moved: peaks, per-rule output sets, scaling, log map."""
    from hydro_env.baselines.fuzzy_learn import TableCoder
    from hydro_env.params import ImpedanceParams

    coder = TableCoder(ImpedanceParams.default())
    x = np.random.default_rng(7).uniform(0.0, 1.0, coder.size)
    return FuzzyScheduler(coder.decode(x))


@pytest.mark.parametrize("stride", STRIDES, ids=["sixth", "all"])
def test_any_table_matches_scikit_fuzzy(learned_like: FuzzyScheduler, stride: int) -> None:
    """Moved peaks and 61 output sets: the exact centroid against scikit-fuzzy, <= 1e-3, on
    every moved peak and 60 random inputs (every sixth of them in the default run)."""
    cfg = learned_like.config
    assert len(cfg.sets["B"]) == 61 and "dF_c" in cfg.peaks
    rng = np.random.default_rng(3)
    pts = list(rng.uniform([0, -1, 0], [1, 1, 1], (60, 3)))[::stride]
    for name, j in (("V_c", 0), ("dF_c", 1), ("abs_dF_c_dt", 2)):  # on every moved peak
        lo, hi = cfg.universes[name]
        for f in cfg.peaks[name]:
            p = rng.uniform([0, -1, 0], [1, 1, 1])
            p[j] = lo + f * (hi - lo)
            pts.append(p)
    assert worst_reference_gap(learned_like, pts) <= 1e-3


def test_table_yaml_round_trip(learned_like: FuzzyScheduler, tmp_path: Path) -> None:
    from hydro_env.baselines.fuzzy import write_fuzzy_config

    path = write_fuzzy_config(learned_like.config, tmp_path / "t.yaml", "a header\nline two")
    assert path.read_text().startswith("# a header\n# line two\n")
    again = FuzzyScheduler(path)
    assert np.array_equal(again.in_loop_table(), learned_like.in_loop_table())


def test_rescaled_predict_is_the_compiled_decision(learned_like: FuzzyScheduler) -> None:
    """predict (obs in Table 5's scaling, rescaled) == the in-loop decide on physical signals."""
    from hydro_env import _fuzzy

    imp = learned_like.impedance
    rng = np.random.default_rng(11)
    v = rng.uniform(imp.v_min, imp.v_max, 200)
    d_force = rng.uniform(-20e3, 20e3, 200)
    rate = rng.uniform(0.0, imp.dFdt_max, 200)
    obs = np.zeros((200, 13))
    obs[:, 0] = (v - imp.v_min) / (imp.v_max - imp.v_min)
    obs[:, 1] = d_force / imp.dF_Lmax
    obs[:, 2] = (rate - imp.dFdt_min) / (imp.dFdt_max - imp.dFdt_min)
    a, _ = learned_like.predict(obs)
    got = np.array([learned_like.action_map.to_impedance(row) for row in a])
    fz, s = learned_like.in_loop_table(), np.zeros(_fuzzy.SCRATCH_LEN)
    want = np.array([_fuzzy.decide(fz, v[i], d_force[i], rate[i], s) for i in range(200)])
    # actions are float32 (2^-24 relative), and 6 decades of b_c span the action's [-1, 1]
    assert np.allclose(got, want, rtol=2e-6, atol=0.0)
    # and the rescaling matters: the table's own dF_Lmax is not Table 5's
    assert learned_like.scaling.dF_Lmax != pytest.approx(imp.dF_Lmax)


def test_paper_table_needs_no_rescaling(fuzzy: FuzzyScheduler) -> None:
    obs = np.random.default_rng(0).uniform(0, 1, (20, 13))
    assert all(np.array_equal(a, obs[:, j]) for j, a in enumerate(fuzzy.table_inputs(obs)))


def test_output_ranges_must_fit_the_action_range(learned_like: FuzzyScheduler) -> None:
    with pytest.raises(ValueError, match="leaves the action range"):
        FuzzyScheduler(learned_like.config, action_range="paper")


@pytest.mark.parametrize("bad", ["zeros", "nan", "counts", "peaks", "consequent"])
def test_a_malformed_packed_scheduler_is_refused(bad: str) -> None:
    """An in-loop table whose in_loop_table() is not a well-formed table is refused up front
    (the compiled loop trusts the layout: zeros or NaN would end every episode at once)."""
    from hydro_env import _fuzzy

    fz = FuzzyScheduler().in_loop_table().copy()
    if bad == "zeros":
        fz[:] = 0.0
    elif bad == "nan":
        fz[12] = math.nan
    elif bad == "counts":
        fz[0] = 99.0
    elif bad == "peaks":
        fz[_fuzzy.FZ_PEAKS + 1] = 0.0
    else:
        fz[_fuzzy.FZ_TABLES] = 12.0

    class Bad:
        def in_loop_table(self) -> np.ndarray:
            return fz

    with pytest.raises(ValueError, match="in_loop_table|fuzzy table"):
        HydroImpedanceEnv(scenario="paper_fig11", in_loop_table=Bad())


@pytest.mark.parametrize("which", ["paper_wide", "paper_paper", "learned"])
def test_one_observation_is_the_batch_row(which: str, learned_like: FuzzyScheduler) -> None:
    """predict's compiled single-observation path gives, bit for bit, the batch path's row:
    the paper's table in both action ranges (log and linear maps) and a rescaled table with
    a log output map; inputs beyond the universes included (they are clipped)."""
    fs = {"paper_wide": FuzzyScheduler(), "paper_paper": FuzzyScheduler(action_range="paper"),
          "learned": learned_like}[which]
    rng = np.random.default_rng(5)
    obs = rng.uniform([-0.2, -1.3, -0.2], [1.2, 1.3, 1.2], (2000, 3))
    obs = np.column_stack([obs, np.zeros((2000, 10))]).astype(np.float32)
    batch, _ = fs.predict(obs)
    one = np.array([fs.predict(row)[0] for row in obs])
    assert one.dtype == np.float32 and np.array_equal(one, batch)
    assert np.array_equal(fs.predict(obs[0].astype(np.float64))[0], batch[0])  # any real dtype
    bad = obs[0].copy()
    bad[1] = np.nan
    with pytest.raises(ValueError, match="finite"):
        fs.predict(bad)
