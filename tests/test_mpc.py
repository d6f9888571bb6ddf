"""The receding-horizon scheduler: its rollouts against the environment, what the deployable
variant may read, its decisions, and its stored search."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hydro_env._layout import BLOCK, SENSORS
from hydro_env.agents.policies import NOT_DEPLOYABLE, build_policy, parse_policies
from hydro_env.baselines import MpcScheduler, MpcSettings, load_best_fixed, load_mpc
from hydro_env.baselines.mpc import read_settings, rollout_blocks, rollout_costs
from hydro_env.env import HydroImpedanceVectorEnv
from hydro_env.evaluation import episode_metrics_batch

B0, B1 = BLOCK.start, BLOCK.stop
_NOISE_SLOT = SENSORS.ix.noise
#: a load plateau of Fig. 11: the commands are constant over steps 600..640
PLATEAU = 600
CANDIDATES = np.array([[-1.0, -0.5], [-0.4, 0.0], [0.2, 0.4], [1.0, 1.0]])  # not all float32


@pytest.fixture(scope="module")
def plateau() -> HydroImpedanceVectorEnv:
    """Fig. 11 with ideal sensors, stepped to the load plateau with best_fixed."""
    venv = HydroImpedanceVectorEnv(num_envs=1, scenario="paper_fig11", sensor_noise=False)
    obs, _ = venv.reset(seed=[0])
    pol = load_best_fixed()
    for _ in range(PLATEAU):
        a, _ = pol.predict(obs)
        obs, *_ = venv.step(a)
    return venv


def continuation_cost(venv: HydroImpedanceVectorEnv, action: np.ndarray, steps: int) -> float:
    """The environment's own cost of holding ``action`` for ``steps`` steps; state restored."""
    core = venv.core
    saved = core.S.copy(), core.NIDX.copy()
    total = 0.0
    for _ in range(steps):
        _, r, *_ = venv.step(action[None].astype(np.float32))
        total -= float(r[0])
    core.S[:], core.NIDX[:] = saved
    return total


def test_privileged_rollout_is_the_environment(plateau: HydroImpedanceVectorEnv) -> None:
    """Where the commands are constant, a privileged rollout is the environment's own future:
    the same cost for every candidate, to rounding."""
    core = plateau.core
    start = rollout_blocks(core.S, core.TRACE[:, -1], privileged=True, nominal_substeps=4)
    rolled = rollout_costs(start, CANDIDATES, 40, core.n_ticks)[0]
    true = [continuation_cost(plateau, a, 40) for a in CANDIDATES]
    np.testing.assert_allclose(rolled, true, rtol=1e-12)
    assert np.ptp(true) > 0.1 * min(true)  # the candidates differ: the test can tell them apart


def test_per_start_candidates_match_shared(plateau: HydroImpedanceVectorEnv) -> None:
    """Candidates given per start (the refinement's) cost what shared ones do."""
    core = plateau.core
    start = rollout_blocks(core.S, core.TRACE[:, -1], privileged=True, nominal_substeps=4)
    two = np.repeat(start, 2, axis=0)
    shared = rollout_costs(two, CANDIDATES, 10, core.n_ticks)
    own = rollout_costs(two, np.stack([CANDIDATES, CANDIDATES[::-1]]), 10, core.n_ticks)
    np.testing.assert_array_equal(own[0], shared[0])
    np.testing.assert_array_equal(own[1], shared[1][::-1])


def test_deployable_reads_no_truth(plateau: HydroImpedanceVectorEnv) -> None:
    """mpc's rollout start does not change with the true plant, its true state, the sensor
    offsets or the true disturbance: it is built from what a rig has."""
    core = plateau.core
    S, last = core.S.copy(), core.TRACE[:, -1].copy()
    base = rollout_blocks(S, last, privileged=False, nominal_substeps=4)
    other = S.copy()
    rng = np.random.default_rng(0)
    for part in ("x", "p", "off", "dist"):
        a, b = getattr(B0, part), getattr(B1, part)
        other[:, a:b] *= 1.0 + 0.3 * rng.random(b - a)
    np.testing.assert_array_equal(rollout_blocks(other, last, privileged=False,
                                                 nominal_substeps=4), base)
    assert not np.array_equal(rollout_blocks(other, last, privileged=True, nominal_substeps=4),
                              rollout_blocks(S, last, privileged=True, nominal_substeps=4))
    # and its plant is the nominal model
    np.testing.assert_array_equal(base[:, B0.p:B1.p], S[:, B0.mp:B1.mp])


def test_ties_go_to_the_stored_constant() -> None:
    """Candidates that cost the same (inside the band) are settled by the one nearest
    best_fixed; a real difference wins."""
    st = MpcSettings(grid=(3, 3), tie=0.01)
    pol = MpcScheduler(st)
    pol.bind(HydroImpedanceVectorEnv(num_envs=1).core)
    near = int(np.argmin(np.linalg.norm(pol.candidates - load_best_fixed().action, axis=1)))
    assert near != 0
    flat = np.full((1, 9), 5.0)
    assert pol.choose(flat)[0] == near
    flat[0, 0] = 5.0 * (1 - 0.5 * st.tie)  # within the tie: still the stored constant
    assert pol.choose(flat)[0] == near
    flat[0, 0] = 5.0 * (1 - 2 * st.tie)  # a real gain wins
    assert pol.choose(flat)[0] == 0


def test_decision_count_and_first_step() -> None:
    """Decisions at steps 1, 1 + interval, ... (step 0 has no measurement and takes
    best_fixed): the work done is counted, not timed."""
    st = MpcSettings(horizon=2, interval=300, grid=(2, 2), refine=1)
    pol = MpcScheduler(st)
    venv = HydroImpedanceVectorEnv(num_envs=2, scenario="paper_fig11")
    pol.bind(venv.core)
    obs, _ = venv.reset(seed=[0, 1])
    a0, _ = pol.predict(obs)
    np.testing.assert_array_equal(a0, np.tile(load_best_fixed().action, (2, 1)))
    steps = venv.core.max_steps[0]
    m = episode_metrics_batch(pol, "paper_fig11", [0, 1], elementwise=True)
    assert len(m) == 2
    assert len(pol.decision_times) == -(-(int(steps) - 1) // st.interval)


def test_mpc_errors() -> None:
    with pytest.raises(RuntimeError, match="bind"):
        MpcScheduler().predict(np.zeros((1, 13)))
    for bad in ({"horizon": 0}, {"interval": 1.5}, {"grid": (1, 3)}, {"refine": -1},
                {"grid": [3, 3]}, {"tie": 1.0}, {"tie": -0.1}, {"low": (-1.0, 1.0)},
                {"low": (-2.0, 0.0)}, {"low": [-1.0, 0.0]}):
        with pytest.raises(ValueError, match="MpcSettings"):
            MpcSettings(**bad)  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="impedance"):
        MpcScheduler().bind(HydroImpedanceVectorEnv(num_envs=1, impedance=False).core)


def test_candidates_span_the_box() -> None:
    """The grid runs from ``low`` to 1 on each axis; refinement stays inside the box."""
    st = MpcSettings(grid=(3, 5), low=(-1.0, -0.5))
    c = st.candidates()
    assert c.shape == (15, 2)
    np.testing.assert_array_equal(np.unique(c[:, 0]), [-1.0, 0.0, 1.0])
    np.testing.assert_array_equal(np.unique(c[:, 1]), [-0.5, -0.125, 0.25, 0.625, 1.0])
    np.testing.assert_array_equal(st.spacing(), [1.0, 0.375])


def test_rollout_noise_is_shared_and_matters(plateau: HydroImpedanceVectorEnv) -> None:
    """One noise path per start, the same for its candidates: a candidate repeated costs the
    same; the noisy rollout differs from the ideal one where the sensors are noisy."""
    core = plateau.core
    start = rollout_blocks(core.S, core.TRACE[:, -1], privileged=True, nominal_substeps=4)
    start[:, B0.s + _NOISE_SLOT] = 1.0  # noisy sensors in the rollout
    noise = np.random.default_rng(0).standard_normal((1, 10 * core.n_ticks, 4))
    twice = np.stack([CANDIDATES[1], CANDIDATES[1]])
    c = rollout_costs(start, twice, 10, core.n_ticks, noise)[0]
    assert c[0] == c[1]
    ideal = rollout_costs(start, twice, 10, core.n_ticks)[0]
    assert ideal[0] != c[0]
    with pytest.raises(ValueError, match="noise must have shape"):
        rollout_costs(start, twice, 10, core.n_ticks, noise[:, :5])


def test_stored_settings(tmp_path: Path) -> None:
    """configs/mpc.yaml loads; an unknown key is refused by name."""
    st = read_settings()
    assert not st.privileged and read_settings(privileged=True).privileged
    assert isinstance(load_mpc(), MpcScheduler)
    bad = tmp_path / "mpc.yaml"
    bad.write_text("settings: {horizon: 5, horizn: 3}\n")
    with pytest.raises(ValueError, match="horizn"):
        read_settings(bad)


def test_registered_names() -> None:
    specs = parse_policies("mpc,mpc_privileged")
    assert [s.name for s in specs] == ["mpc", "mpc_privileged"]
    pol, kwargs = build_policy(specs[1])
    assert isinstance(pol, MpcScheduler) and pol.settings.privileged and kwargs == {}
    assert "mpc_privileged" in NOT_DEPLOYABLE and "mpc" not in NOT_DEPLOYABLE


# --------------------------------------------------------------------------- stored results


def stored(suite: str) -> dict:
    from hydro_env.tools.mpc_runs import read_runs
    from hydro_env.yaml_files import config_dir

    return read_runs(config_dir() / f"mpc_{suite}.yaml")


@pytest.mark.slow  # 30 s and 24 s; test_docs_show_the_report reads the same stored files by default
@pytest.mark.parametrize("suite", ["test", "shift"])
def test_stored_runs_agree_with_the_stored_tables(suite: str) -> None:
    """The stored evaluation of a suite holds every episode of it once per run; its
    best_fixed runs agree with the stored constant front (the same episodes), and each
    run's recorded ratio is its cost over that lambda's best_fixed of the preference table."""
    from hydro_env.baselines.oracle import load_front
    from hydro_env.benchmark.protocol import episode_keys
    from hydro_env.benchmark.protocol import suite as suite_entries
    from hydro_env.tools.mpc_runs import best_fixed_costs, constant_point, points_of

    data = stored(suite)
    keys = episode_keys(suite_entries(suite))
    runs = {(r["policy"], r["preference"]): r for r in data["runs"]}
    assert ("mpc", 0.5) in runs and ("mpc_privileged", 0.5) in runs
    for r in data["runs"]:
        assert {(e["scenario"], e["seed"]) for e in r["episodes"]} == keys
        assert len(r["episodes"]) == len(keys)
        fixed = best_fixed_costs(suite, r["preference"])
        assert r["best_fixed"] == pytest.approx(np.mean([fixed[k] for k in keys]), rel=1e-12)
        assert r["ratio"] == pytest.approx(r["total_cost"] / r["best_fixed"], rel=1e-12)
    front = load_front(suite)
    bf = load_best_fixed()
    point = constant_point(front, bf.m_c, bf.b_c)
    mine = points_of(runs[("best_fixed", 0.5)]["episodes"])
    for k, v in point.items():
        assert mine[k] == pytest.approx(v, rel=1e-12)


def test_docs_show_the_report() -> None:
    """docs/benchmark.md's causal-headroom tables and the README's are what `mpc report`
    prints from the stored files."""
    from hydro_env.tools.mpc_runs import figure_dominance, readme_table, report

    root = Path(__file__).resolve().parent.parent
    text = (root / "docs" / "benchmark.md").read_text()
    for table in (report("test"), report("shift"), figure_dominance("test")):
        assert table in text
    assert readme_table() in (root / "README.md").read_text()


def test_typical_shows_the_stored_runs_typical_episode() -> None:
    """``mpc_runs typical``: the IQM oracle ratio and P(cost < best_fixed) of the stored
    runs, as docs/benchmark.md quotes them for mpc and its learners' baselines."""
    from hydro_env.tools.mpc_runs import typical

    rows = {tuple(c.strip() for c in line.strip("|").split("|")[:2]): line
            for line in typical("test").splitlines() if line.startswith("| 0.")}
    mpc = [c.strip() for c in rows[("0.5", "mpc")].strip("|").split("|")]
    assert mpc[2:7] == ["11.27", "1.000", "0.979", "0.654", "1.012"]
    imitation = [c.strip() for c in rows[("0.5", "mpc_imitation")].strip("|").split("|")]
    assert imitation[4:6] == ["0.844", "0.473"]
