"""Imitation of mpc: the labels are its decisions, the fit learns them, and the saved network
acts on raw observations as the trained one does."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hydro_env.agents.imitate import ImitationSpec, actor, collect, imitate, save, sidecar_meta
from hydro_env.agents.scheduler import load_scheduler
from hydro_env.baselines.mpc import MpcScheduler, MpcSettings

SMALL = dict(observation="instant+preference", bc_episodes=2, dagger_rounds=1, dagger_episodes=2,
             epochs=30, batch_size=64, learning_rate=3e-3, net_arch=(32, 32))


def teacher() -> MpcScheduler:
    return MpcScheduler(MpcSettings(horizon=2, interval=25, grid=(2, 2), refine=0))


def test_labels_are_the_teachers_decisions() -> None:
    """Driven by mpc, each label is the action mpc took at that step, one per decision."""
    mpc = teacher()
    x, y = collect(None, mpc, [3, 4], "instant+preference")
    assert x.shape[1] == 14 and len(x) == len(y)
    assert len(y) == 2 * -(-(1000 - 1) // 25)  # two 10 s train draws, a decision every 25 steps
    assert set(map(tuple, y)) <= set(map(tuple, mpc.candidates.astype(np.float32)))
    # every label's observation shows the episode's preference lambda, drawn per episode
    assert len(np.unique(x[:, -1])) == 2


def test_fit_saves_and_loads_the_same_network(tmp_path: Path) -> None:
    """The rounds are logged, and the saved file (its policy normalizing its own input)
    acts on raw observations as the trained network does."""
    spec = ImitationSpec(**SMALL)
    model, stats, log = imitate(spec, progress=False, teacher=teacher())
    assert [r["round"] for r in log["rounds"]] == [0, 1]
    assert log["labels"] == sum(r["labels"] for r in log["rounds"])
    path = save(model, stats, tmp_path / "m.zip", sidecar_meta(spec, log, "test"))
    sched = load_scheduler(path)
    assert sched.env_kwargs == {"observation": "instant+preference"}
    obs = np.random.default_rng(0).normal(size=(5, 14)).astype(np.float32) * 3.0
    a, _ = sched.predict(obs)
    np.testing.assert_allclose(a, actor(model, stats)(obs), atol=1e-6)


def test_spec_errors(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="preference"):
        ImitationSpec(**{**SMALL, "observation": "instant"})
    with pytest.raises(ValueError, match="below 1000"):
        ImitationSpec(**SMALL, seed=5)
    bad = tmp_path / "r.yaml"
    bad.write_text("observation: instant+preference\nepochz: 3\n")
    with pytest.raises(ValueError, match="epochz"):
        ImitationSpec.stored(0, bad)
    assert ImitationSpec.stored(4).draws()[0][0] == 4 * 190
