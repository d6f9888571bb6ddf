"""Teacher data: mpc's decisions with every grid candidate's cost, its file and its Minari
dataset (hydro_env.agents.teacher, python -m hydro_env.tools.teacher_data)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from hydro_env import HydroImpedanceVectorEnv
from hydro_env.agents.teacher import Labels, label, read_labels, write_labels
from hydro_env.baselines.mpc import load_mpc
from hydro_env.evaluation import episode_metrics_batch

SEEDS = [3, 4]


#: each labelled episode's metrics, by seed (filled by the fixture)
METRICS: dict[int, dict[str, float]] = {}


@pytest.fixture(scope="module")
def labels() -> Labels:
    return label(None, load_mpc(), SEEDS, "controller+preference", metrics=METRICS)


def test_the_grid_costs_choose_mpcs_decision(labels: Labels) -> None:
    """At every decision the recorded grid costs pick, by mpc's own rule, a candidate
    within one refinement step of mpc's decision: the costs are the ones it chose by."""
    mpc = load_mpc()
    mpc.bind(HydroImpedanceVectorEnv(num_envs=1, observation="controller+preference").core)
    pick = labels.candidates[mpc.choose(labels.costs.astype(np.float64))]
    half = mpc.settings.spacing() / 2.0
    assert np.all(np.abs(labels.action - pick) <= half[None, :] + 1e-6)
    assert labels.costs.shape == (len(labels), 25) and len(labels) == 200
    assert np.all(labels.costs > 0) and np.all(np.isin(labels.episode, SEEDS))
    # decisions at step 1, then every interval, as mpc decides
    steps = labels.step[labels.episode == SEEDS[0]]
    assert steps[0] == 1 and np.all(np.diff(steps) == mpc.settings.interval)


def test_mpc_driving_the_labels_is_mpc(labels: Labels) -> None:
    """The labelled episodes are mpc's own, bit for bit: the same metrics as mpc evaluated
    by the one evaluation loop (the same decisions on the same rollout noise), and the
    rewards that followed its decisions sum to the episode's return less its first step."""
    rows = episode_metrics_batch(load_mpc(), "train", SEEDS, observation="controller+preference",
                                 preference="random")
    for seed, m in zip(SEEDS, rows, strict=True):
        assert METRICS[seed] == m
        steps = int(labels.step[labels.episode == seed].max()) + load_mpc().settings.interval
        total = -m["total_cost"] * steps
        mine = float(labels.reward[labels.episode == seed].astype(float).sum())
        assert total < mine < 0 and mine == pytest.approx(total, rel=0.02)


def test_the_file_round_trips_and_refuses_bad_ones(labels: Labels, tmp_path: Path) -> None:
    path = write_labels(tmp_path / "l.npz", labels, {"seeds": "3,4"})
    back = read_labels(path)
    assert back.observation == labels.observation
    for name in ("obs", "costs", "action", "preference", "episode", "step", "reward", "terminal"):
        assert np.array_equal(getattr(back, name), getattr(labels, name)), name
    np.savez(tmp_path / "other.npz", x=np.zeros(3))
    with pytest.raises(ValueError, match="not a teacher-labels file"):
        read_labels(tmp_path / "other.npz")
    bad = dict(np.load(path, allow_pickle=False))
    bad["costs"] = bad["costs"].copy()
    bad["costs"][0, 0] = np.nan
    np.savez(tmp_path / "nan.npz", **bad)
    with pytest.raises(ValueError, match="costs holds a NaN"):
        read_labels(tmp_path / "nan.npz")
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(ValueError, match="cannot read teacher labels"):
        read_labels(tmp_path / "junk.npz")


def test_the_minari_dataset_loads(labels: Labels, tmp_path: Path,
                                  monkeypatch: pytest.MonkeyPatch) -> None:
    """minari.load_dataset gives back every decision, its grid costs, and an environment."""
    minari = pytest.importorskip("minari")
    from hydro_env.agents.teacher import to_minari

    monkeypatch.setenv("MINARI_DATASETS_PATH", str(tmp_path / "minari"))
    to_minari(labels, "hydro-impedance/test-v0")
    ds = minari.load_dataset("hydro-impedance/test-v0")
    assert ds.total_episodes == 2 and ds.total_steps == len(labels)
    assert ds.observation_space.shape == (30,)
    for ep in ds.iterate_episodes():
        rows = np.flatnonzero(labels.episode == SEEDS[ep.id])
        assert np.array_equal(ep.actions, labels.action[rows])
        assert np.array_equal(ep.infos["candidate_costs"][:-1], labels.costs[rows])
        assert np.array_equal(ep.observations[:-1], labels.obs[rows])
        assert ep.truncations[-1] or ep.terminations[-1]
    env = ds.recover_environment()
    assert env.observation_space.shape == (30,)


def test_the_command_refuses_other_draws_in_one_line(tmp_path: Path) -> None:
    r = subprocess.run([sys.executable, "-m", "hydro_env.tools.teacher_data", "generate",
                        "--seeds", "990:1010", "--out", str(tmp_path / "x.npz")],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "train draws are seeds 0..999" in r.stderr
    assert len(r.stderr.strip().splitlines()) <= 2
