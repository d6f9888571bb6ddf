"""PPO-Lagrangian: the penalty wrapper, the dual ascent, its settings and one short run."""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from hydro_env.agents.lagrangian import (
    DualAscent,
    LagrangianPenalty,
    LagrangianSettings,
    settings_of,
)
from hydro_env.agents.train import CURVE_COLUMNS, EVALUATION_COLUMNS, RunOptions, check_config, train
from hydro_env.sb3_vec import make_sb3_vec_env


def _steps(venv, n: int, seed: int = 0) -> list[tuple[np.ndarray, np.ndarray]]:
    """Rewards and costs of n steps of fixed random actions."""
    rng = np.random.default_rng(seed)
    venv.seed(3)
    venv.reset()
    out = []
    for _ in range(n):
        venv.step_async(rng.uniform(-1, 1, size=(venv.num_envs, 2)).astype(np.float32))
        _, rew, _, infos = venv.step_wait()
        out.append((rew.copy(), np.array([i["cost"] for i in infos])))
    return out


@pytest.mark.parametrize("clip", [None, 0.05])
def test_the_penalty_is_the_multiplier_times_the_cost(clip: float | None) -> None:
    """Same actions on two copies of the env: the wrapper's reward is the plain reward
    minus mu * info["cost"] (clipped at kappa), and its rate is the mean cost per 1000 steps."""
    plain = _steps(make_sb3_vec_env(3, seed=7), 20)
    penalty = LagrangianPenalty(make_sb3_vec_env(3, seed=7), multiplier=2.5, cost_clip=clip)
    wrapped = _steps(penalty, 20)
    costs = np.array([c for _, c in plain])
    counted = costs if clip is None else np.minimum(costs, clip)
    assert np.any(costs > 0.05)  # the clip binds somewhere
    for (r0, _), (r1, _), c in zip(plain, wrapped, counted, strict=True):
        np.testing.assert_allclose(r1, r0 - 2.5 * c, rtol=1e-6, atol=1e-6)
    rate = penalty.take_rate()
    assert rate == pytest.approx(1000.0 * counted.mean(), rel=1e-9)
    assert penalty.take_rate() is None  # counted afresh after each call


class _Logger:
    def __init__(self) -> None:
        self.values: dict[str, float] = {}

    def record(self, key: str, value: float) -> None:
        self.values[key] = value


def _ascent(mu: float, rate: float, **kw: float) -> tuple[float, dict]:
    """mu after one rollout end at the given rate."""

    class Stub:
        multiplier = mu

        def take_rate(self) -> float:
            return rate

    record: dict = {}
    cb = DualAscent(Stub(), LagrangianSettings(**{"cost_budget": 250.0, **kw}), record)
    logger = _Logger()

    class Model:  # BaseCallback.logger is the model's
        pass

    Model.logger = logger  # type: ignore[attr-defined]
    cb.model = Model()  # type: ignore[assignment]
    cb._on_rollout_end()
    return cb.penalty.multiplier, logger.values


def test_dual_ascent_steps_by_the_log_of_the_rate_over_the_budget() -> None:
    mu, logged = _ascent(1.0, 250.0 * math.e ** 2, lagrangian_lr=0.1)
    assert mu == pytest.approx(1.2) and logged["lagrangian/multiplier"] == pytest.approx(1.2)
    assert _ascent(1.0, 250.0)[0] == pytest.approx(1.0)  # at the budget: unchanged
    assert _ascent(1.0, 250.0 / math.e, lagrangian_lr=0.5)[0] == pytest.approx(0.5)
    assert _ascent(0.1, 10.0, lagrangian_lr=0.5)[0] == 0.0  # projected on mu >= 0
    assert _ascent(0.0, 0.0, lagrangian_lr=0.5)[0] == 0.0  # no violation at all
    assert _ascent(4.0, 0.0, lagrangian_lr=0.5)[0] == pytest.approx(2.0)  # counted as b/e^4
    assert _ascent(99.0, 1e9, lagrangian_max=100.0)[0] == 100.0  # and on mu <= mu_max


@pytest.mark.parametrize("cfg, needle", [
    ({}, "needs cost_budget"),
    ({"cost_budget": 0}, "cost_budget must be"),
    ({"cost_budget": True}, "cost_budget must be"),
    ({"cost_budget": 250, "lagrangian_lr": float("nan")}, "lagrangian_lr must be"),
    ({"cost_budget": 250, "lagrangian_init": -1}, "lagrangian_init must be"),
    ({"cost_budget": 250, "lagrangian_init": 200}, "lagrangian_init must be"),
    ({"cost_budget": 250, "cost_clip": 0}, "cost_clip must be"),
])
def test_bad_lagrangian_settings_are_refused_with_the_file_named(cfg: dict, needle: str) -> None:
    with pytest.raises(ValueError, match=needle) as err:
        settings_of(cfg, "my.yaml")
    assert "my.yaml" in str(err.value)


def test_the_lagrangian_keys_belong_to_ppo_lagrangian_only() -> None:
    with pytest.raises(ValueError, match="belong to --algo ppo_lagrangian"):
        check_config("ppo", {"cost_budget": 250}, "x.yaml")
    with pytest.raises(ValueError, match="policy must be MlpLstmPolicy"):
        check_config("recurrent_ppo", {"policy": "MlpPolicy"}, "x.yaml")


def test_a_short_ppo_lagrangian_run_writes_its_multiplier_curve_and_evaluation(
        tmp_path: Path) -> None:
    """Two validations, the final row, the multiplier in the curve and the sidecar, and
    the final model's episodes of the paper suite."""
    cfg = tmp_path / "lag.yaml"
    cfg.write_text(yaml.safe_dump({
        "policy": "MlpPolicy", "n_envs": 2, "policy_kwargs": {"net_arch": [8, 8]},
        "normalize": {"norm_obs": True, "norm_reward": True}, "n_steps": 64, "batch_size": 64,
        "n_epochs": 1, "cost_budget": 1e6, "lagrangian_lr": 0.1, "lagrangian_init": 1.0}))
    out = tmp_path / "run"
    meta = train("ppo_lagrangian", cfg, timesteps=256, seed=0, out=out, options=RunOptions(
        eval_freq=128, validation_train_seeds=(5000,), validation_paper=(), progress_bar=False,
        verbose=False, evaluate=("paper",)))
    with (out / "curve.csv").open() as fh:
        curve = list(csv.DictReader(fh))
    assert tuple(curve[0]) == CURVE_COLUMNS
    assert [r["final"] for r in curve] == ["0", "0", "1"]
    assert [int(r["steps"]) for r in curve] == [128, 256, 256]
    mus = [float(r["multiplier"]) for r in curve]
    # a validation runs inside a rollout, before its end's update: the first sees mu's
    # start. Far below the budget, each rollout's rate counts as b / e^4: mu falls by 4 eta
    assert mus == pytest.approx([1.0, 0.6, 0.2])
    assert meta["lagrangian"]["multiplier"] == pytest.approx(mus[-1])
    assert float(curve[-1]["training_time_s"]) <= float(curve[-1]["wall_time_s"])
    with (out / "evaluation.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    assert tuple(rows[0]) == EVALUATION_COLUMNS
    assert [r["scenario"] for r in rows] == ["paper_fig7", "paper_fig11", "paper_fig12",
                                             "paper_fig13", "paper_fig14"]
    assert {r["suite"] for r in rows} == {"paper"}


def test_an_unknown_evaluation_suite_is_refused_before_training(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="--evaluate: unknown suite 'tset'"):
        train("ppo", None, timesteps=64, out=tmp_path / "run",
              options=RunOptions(evaluate=("tset",)))
    assert not (tmp_path / "run").exists()


@pytest.mark.slow
def test_a_short_capql_run_writes_the_same_files(tmp_path: Path) -> None:
    """CAPQL (MORL-Baselines) in steps of eval_freq: curve.csv with its final row, and
    the final network's episodes at lambda = 0.5 and at every preference of the set."""
    pytest.importorskip("morl_baselines")
    from hydro_env.agents.morl import train_capql
    from hydro_env.benchmark.protocol import PREFERENCES
    from hydro_env.yaml_files import config_dir

    out = tmp_path / "capql"
    train_capql(config_dir() / "agents" / "capql.yaml", 300, 150, 0, out, ("paper",),
                validation_train_seeds=(5000,))
    with (out / "curve.csv").open() as fh:
        curve = list(csv.DictReader(fh))
    assert [(r["steps"], r["final"]) for r in curve] == [("150", "0"), ("300", "1")]
    with (out / "evaluation.csv").open() as fh:
        assert len(list(csv.DictReader(fh))) == 5
    with (out / "evaluation_preferences.csv").open() as fh:
        prefs = [float(r["preference"]) for r in csv.DictReader(fh)]
    assert sorted(set(prefs)) == sorted(PREFERENCES) and len(prefs) == 5 * len(PREFERENCES)
