"""The shipped scheduler models/ppo_scheduler.zip."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from hydro_env.agents import load_scheduler, validation_metrics
from hydro_env.baselines import FuzzyScheduler, load_best_fixed, load_switching
from hydro_env.yaml_files import read_yaml

MODEL = Path(__file__).resolve().parent.parent / "models" / "ppo_scheduler.zip"


def test_shipped_model_and_sidecar() -> None:
    assert MODEL.is_file() and MODEL.stat().st_size < 5_000_000
    side = read_yaml(MODEL.with_suffix(".yaml"))
    for key in ("command", "config", "seed", "steps", "wall_time_s", "normalization"):
        assert key in side, key
    assert side["command"].startswith("hydro-train ")
    assert side["wall_time_s"] <= 30 * 60  # a training budget of 30 minutes on 2 cores
    sched = load_scheduler(MODEL)
    a, _ = sched.predict(np.zeros(13, dtype=np.float32))
    assert a.shape == (2,) and np.all(np.abs(a) <= 1)


def test_shipped_alias_and_loader_find_the_shipped_file() -> None:
    from hydro_env.agents import load_shipped, shipped_model_path

    assert shipped_model_path("ppo").resolve() == MODEL.resolve()
    obs = np.random.default_rng(0).uniform(-1, 1, size=(64, 13)).astype(np.float32)
    a, _ = load_shipped("ppo").predict(obs)
    b, _ = load_scheduler(MODEL).predict(obs)
    np.testing.assert_array_equal(a, b)
    with pytest.raises(ValueError, match="no shipped scheduler 'sac'"):
        shipped_model_path("sac")


def test_a_plain_sb3_load_of_the_shipped_scheduler_gives_its_actions() -> None:
    """``PPO.load`` of the shipped zip, given the env's raw observations, acts as
    ``load_shipped`` does, bit for bit: the policy normalizes its own input with the
    sidecar's statistics. No VecNormalize file ships beside it to apply them twice."""
    import gymnasium as gym
    from stable_baselines3 import PPO

    from hydro_env.agents.normalizing import NormalizedObs, policy_normalization

    model = PPO.load(str(MODEL), device="cpu")  # the repository's own file: trusted
    assert isinstance(model.policy.features_extractor, NormalizedObs)
    side = read_yaml(MODEL.with_suffix(".yaml"))["normalization"]
    assert policy_normalization(model) == side
    sched = load_scheduler(MODEL)
    env = gym.make("HydroImpedance-v2", scenario="paper_fig11")
    obs, _ = env.reset(seed=0)
    rows = []
    for _ in range(300):
        rows.append(obs)
        obs, *_ = env.step(sched.predict(obs)[0])
    raw = np.concatenate([np.array(rows, dtype=np.float32),
                          np.random.default_rng(1).normal(0, 30, size=(256, 13)).astype(np.float32)])
    a, _ = model.predict(raw, deterministic=True)
    np.testing.assert_array_equal(a, sched.predict(raw)[0])
    assert not list(MODEL.parent.glob("*.pkl"))


def test_shipped_model_beats_the_baselines_on_average() -> None:
    """100 validation draws and Figs. 11-14 (quick): below switching and best_fixed."""
    seeds = range(5000, 5100)
    cost = {}
    for name, pol in (("agent", load_scheduler(MODEL)), ("fuzzy", FuzzyScheduler()),
                      ("best_fixed", load_best_fixed()), ("switching", load_switching())):
        cost[name] = np.mean([m["total_cost"] for m in validation_metrics(pol, seeds)])
    print({k: round(float(v), 3) for k, v in cost.items()})
    assert cost["agent"] < cost["switching"] < cost["best_fixed"] < cost["fuzzy"]


def _test_suite_run() -> tuple[dict, dict]:
    """The shipped agent, best_fixed and switching on the test suite: summary and per-scenario."""
    import csv
    import tempfile

    from hydro_env.tools.hydro_bench import BenchRun, per_scenario, run

    out = Path(tempfile.mkdtemp()) / "bench"
    summary = run(BenchRun(f"best_fixed,switching,{MODEL}", "test", jobs=2, out=out,
                           figures=False, progress=False))
    rows = [{**r, "total_cost": float(r["total_cost"])} for r in csv.DictReader((out / "metrics.csv").open())]
    s = {r["policy"]: r for r in summary}
    print({p: (round(r["total_cost"], 3), round(r["score"], 1)) for p, r in s.items()})
    return s, per_scenario(rows, list(s))[1]


@pytest.mark.slow
def test_shipped_model_on_the_test_suite() -> None:
    """The test protocol: <= 0.85 x best_fixed with disjoint CIs, and <= switching."""
    s, _ = _test_suite_run()
    agent, bf, sw = s[MODEL.stem], s["best_fixed"], s["switching"]
    assert agent["total_cost"] <= 0.85 * bf["total_cost"]
    assert agent["total_cost_ci_high"] < bf["total_cost_ci_low"]
    assert agent["total_cost"] <= sw["total_cost"]


@pytest.mark.slow
@pytest.mark.xfail(strict=True, reason="not reached yet: measured score 80.8 [78.0, 83.4] "
                   "(81.0 [78.1, 83.6] on another CPU), and costs above best_fixed's on "
                   "Figs. 11, 13 and 14 of the test suite")
def test_shipped_model_beats_every_constant() -> None:
    """Targets not reached yet: a score above 100 (below oracle_const), and no more than
    best_fixed on each of Figs. 11-14."""
    s, table = _test_suite_run()
    assert s[MODEL.stem]["score"] > 100.0
    for fig in ("paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14"):
        assert table[MODEL.stem][fig] <= table["best_fixed"][fig], fig


def test_the_conditioned_scheduler_reads_the_preference_in_its_observation() -> None:
    """The shipped conditioned scheduler: the preference it observes reaches the policy (the
    same state at another lambda gives another action), and ``load_shipped(...,
    preference=lambda)`` is it held at lambda on the plain observation."""
    from hydro_env import HydroImpedanceEnv
    from hydro_env.agents import load_shipped
    from hydro_env.benchmark.protocol import PREFERENCES

    sched = load_shipped("ppo_preference")
    assert sched.env_kwargs["observation"] == "instant+preference"
    env = HydroImpedanceEnv(scenario="paper_fig11", observation="instant+preference")
    plain = HydroImpedanceEnv(scenario="paper_fig11")
    obs = env.reset(seed=0, options={"preference": 0.5})[0]
    for _ in range(150):  # into the first load step
        obs = env.step(sched.predict(obs)[0])[0]
    actions = []
    for preference in PREFERENCES:
        shown = obs.copy()
        shown[-1] = preference
        actions.append(sched.predict(shown)[0])
    assert len({tuple(np.round(a, 6)) for a in actions}) == len(PREFERENCES)
    held = load_shipped("ppo_preference", preference=0.9)
    assert np.allclose(held.predict(obs[:-1])[0], actions[-1], atol=1e-6)  # lambda appended
    assert np.allclose(held.predict(np.tile(obs[:-1], (3, 1)))[0][1], actions[-1], atol=1e-6)
    with pytest.raises(ValueError, match="shows the preference 0.5"):
        held.predict(obs)
    with pytest.raises(ValueError, match="expected observations of 13 entries"):
        held.predict(obs[:5])
    with pytest.raises(ValueError, match="conditioned"):
        load_shipped("ppo", preference=0.5)
    with pytest.raises(ValueError, match="number in \\[0, 1\\]"):
        load_shipped("ppo_preference", preference=1.5)
    obs0 = plain.reset(seed=0)[0]
    assert held.predict(obs0)[0].shape == (2,)
