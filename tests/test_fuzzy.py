"""The fuzzy scheduler: fast path against scikit-fuzzy, tables, policy shape."""

from __future__ import annotations

import itertools
from pathlib import Path

import numpy as np
import pytest
import yaml

from baselines import FuzzyScheduler, load_fuzzy_config
from hydro_env import ActionMap, HydroImpedanceEnv
from hydro_env._fuzzy import centroid
from hydro_env.params import config_dir


@pytest.fixture(scope="module")
def fuzzy() -> FuzzyScheduler:
    return FuzzyScheduler()


def test_fast_path_matches_scikit_fuzzy(fuzzy: FuzzyScheduler) -> None:
    """>= 500 inputs: random, on the universes' edges, corners and set peaks; |dM|, |dB| <= 1e-3."""
    rng = np.random.default_rng(2024)
    pts = list(rng.uniform([0, -1, 0], [1, 1, 1], (300, 3)))
    pts += list(itertools.product([0.0, 1.0], [-1.0, 1.0], [0.0, 1.0]))  # corners
    edge = rng.uniform([0, -1, 0], [1, 1, 1], (60, 3))
    for k in range(60):  # one coordinate pinned to a universe edge
        j = k % 3
        edge[k, j] = [0.0, 1.0][k % 2] if j != 1 else [-1.0, 1.0][k % 2]
    pts += list(edge)
    pts += [(a / 6, b / 3 - 1, c / 6) for a in range(7) for b in range(7) for c in (0, 3, 6)]
    pts += list(rng.uniform([-0.5, -2, -0.5], [1.5, 2, 1.5], (20, 3)))  # outside: clipped
    assert len(pts) >= 500
    sim = fuzzy.reference_system()
    worst = 0.0
    for p in pts:
        m_ref, b_ref = FuzzyScheduler.reference_infer(sim, *p)
        m, b = fuzzy.infer(*p)
        worst = max(worst, abs(float(m) - m_ref), abs(float(b) - b_ref))
    print(f"{len(pts)} inputs: max |dM|, |dB| = {worst:.3g}")
    assert worst <= 1e-3


def test_centroid_is_exact() -> None:
    """A single fully active set: the centroid of a triangle (or a shoulder) is known."""
    s = np.zeros(16)
    s[3] = 1.0  # the middle of 7 sets: symmetric triangle around 0.5
    assert centroid(s, 7) == pytest.approx(0.5, abs=1e-15)
    s[:] = 0.0
    s[0] = 1.0  # left shoulder inside [0, 1]: triangle 0 .. 1/6, centroid 1/18
    assert centroid(s, 7) == pytest.approx(1 / 18, rel=1e-12)
    s[:] = 0.0
    s[2] = 0.5  # clipped triangle around 1/3: still symmetric
    assert centroid(s, 7) == pytest.approx(1 / 3, rel=1e-12)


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
    env = HydroImpedanceEnv(scenario="paper_fig11")
    obs, _ = env.reset(seed=0)
    for _ in range(50):
        a, _ = fuzzy.predict(obs)
        obs, *_ = env.step(a)
        assert np.all(np.abs(a) <= 1.0)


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
])
def test_bad_fuzzy_files_name_the_problem(tmp_path: Path, edit, message: str) -> None:  # noqa: ANN001
    data = yaml.safe_load((config_dir() / "fuzzy.yaml").read_text())
    edit(data)
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(data))
    with pytest.raises(ValueError, match=message):
        load_fuzzy_config(path)
