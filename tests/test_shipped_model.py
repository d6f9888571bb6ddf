"""The shipped scheduler models/ppo_scheduler.zip (issue #5)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from agents import load_scheduler, validation_metrics
from agents.evaluate import compare
from baselines import FuzzyScheduler, load_best_fixed
from hydro_env.params import read_yaml

MODEL = Path(__file__).resolve().parent.parent / "models" / "ppo_scheduler.zip"


def test_shipped_model_and_sidecar() -> None:
    assert MODEL.is_file() and MODEL.stat().st_size < 5_000_000
    side = read_yaml(MODEL.with_suffix(".yaml"))
    for key in ("command", "config", "seed", "steps", "wall_time_s", "normalization"):
        assert key in side, key
    assert side["command"].startswith("hydro-train ")
    assert side["wall_time_s"] <= 30 * 60  # the training budget of issue #5
    sched = load_scheduler(MODEL)
    a, _ = sched.predict(np.zeros(13, dtype=np.float32))
    assert a.shape == (2,) and np.all(np.abs(a) <= 1)


def test_shipped_model_beats_the_baselines_on_average() -> None:
    """200 validation draws (quick): mean cost below best_fixed and >= 20 % below fuzzy."""
    seeds = range(5000, 5200)
    cost = {}
    for name, pol in (("agent", load_scheduler(MODEL)), ("fuzzy", FuzzyScheduler()),
                      ("best_fixed", load_best_fixed())):
        cost[name] = np.mean([m["cost"] for m in validation_metrics(pol, seeds)])
    print({k: round(float(v), 3) for k, v in cost.items()})
    assert cost["agent"] <= 0.8 * cost["fuzzy"]
    assert cost["agent"] < cost["best_fixed"]


@pytest.mark.slow
def test_shipped_model_beats_the_baselines_with_confidence() -> None:
    """Figs. 11-14 + 4000 train draws: 95 % bootstrap CIs of the mean cost do not overlap."""
    res = compare(str(MODEL), train_draws=4000)
    agent = res["agent"]["cost"]
    for base in ("fuzzy", "best_fixed"):
        print(base, res[base]["cost"], "agent", agent)
        assert agent[2] < res[base]["cost"][1]
    assert agent[0] <= 0.8 * res["fuzzy"]["cost"][0]
