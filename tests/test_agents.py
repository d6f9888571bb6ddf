"""Learned schedulers: smoke training (tiny nets), save/load/predict, residual, resume, sweeps."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import yaml

from agents import load_scheduler
from agents.train import main, sweep, train
from baselines import FuzzyScheduler
from hydro_env import HydroImpedanceEnv
from hydro_env.params import read_yaml

TINY = {
    "ppo": {"policy": "MlpPolicy", "n_envs": 2, "policy_kwargs": {"net_arch": [8, 8]},
            "normalize": {"norm_obs": True, "norm_reward": True}, "n_steps": 64,
            "batch_size": 64, "n_epochs": 1, "eval_freq": 256},
    "sac": {"policy": "MlpPolicy", "n_envs": 2, "policy_kwargs": {"net_arch": [8, 8]},
            "normalize": False, "learning_starts": 64, "batch_size": 32, "buffer_size": 2000,
            "train_freq": 4, "gradient_steps": 1, "eval_freq": 256},
}
FAST = {"validation_train_seeds": (5000,), "validation_paper": (), "progress_bar": False,
        "verbose": False}


def tiny_config(tmp_path: Path, algo: str, **extra: object) -> Path:
    path = tmp_path / f"{algo}.yaml"
    path.write_text(yaml.safe_dump({**TINY[algo], **extra}))
    return path


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_train_save_load_predict(tmp_path: Path, algo: str) -> None:
    out = tmp_path / "run"
    meta = train(algo, tiny_config(tmp_path, algo), timesteps=384, seed=1, out=out,
                 command="test", **FAST)
    assert (out / "model.zip").is_file() and (out / "model.yaml").is_file()
    side = read_yaml(out / "model.yaml")
    for key in ("command", "config", "seed", "steps", "wall_time_s", "steps_per_s",
                "validation_result", "fuzzy_validation", "best_fixed_validation"):
        assert key in side, key
    assert side["steps"] >= 384 and side["seed"] == 1 and meta["algo"] == algo
    assert ("normalization" in side) == (algo == "ppo")
    sched = load_scheduler(out / "model.zip")
    env = HydroImpedanceEnv(scenario="paper_fig11")
    obs, _ = env.reset(seed=0)
    a, _ = sched.predict(obs)
    assert a.shape == (2,) and np.all(np.abs(a) <= 1.0)
    batch, _ = sched.predict(np.tile(obs, (3, 1)))
    assert batch.shape == (3, 2) and np.allclose(batch[0], a, atol=1e-6)
    assert list((out / "checkpoints").glob("*.zip"))


def test_normalization_is_applied(tmp_path: Path) -> None:
    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, **FAST)
    sched = load_scheduler(out / "model.zip")
    obs = np.linspace(-1, 1, 13).astype(np.float32)
    z = (obs - sched.obs_mean) / np.sqrt(sched.obs_var + sched.epsilon)
    assert np.allclose(sched.normalize(obs), np.clip(z, -10, 10), atol=1e-6)
    direct, _ = sched.model.predict(sched.normalize(obs), deterministic=True)
    assert np.allclose(sched.predict(obs)[0], direct, atol=1e-6)


def test_residual_mode(tmp_path: Path) -> None:
    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, residual=True, **FAST)
    sched = load_scheduler(out / "model.zip")
    assert sched.residual
    obs = HydroImpedanceEnv(scenario="paper_fig11").reset(seed=0)[0]
    raw, _ = sched.model.predict(sched.normalize(obs), deterministic=True)
    base, _ = FuzzyScheduler().predict(obs)
    assert np.allclose(sched.predict(obs)[0], np.clip(raw + base, -1, 1), atol=1e-6)


def test_resume_from_checkpoint(tmp_path: Path) -> None:
    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=512, out=out, **FAST)
    ckpt = sorted((out / "checkpoints").glob("rl_model_*_steps.zip"))[0]
    steps0 = int(ckpt.stem.split("_")[2])
    meta = train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, resume=ckpt, **FAST)
    assert meta["steps"] >= steps0 + 256 and meta["resumed_from"] == str(ckpt)


def test_ctrl_c_saves(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import stable_baselines3

    original = stable_baselines3.PPO.learn

    def interrupted_learn(self, total_timesteps, **kw):  # noqa: ANN001, ANN202
        original(self, 128, **kw)
        raise KeyboardInterrupt

    monkeypatch.setattr(stable_baselines3.PPO, "learn", interrupted_learn)
    out = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        train("ppo", tiny_config(tmp_path, "ppo"), timesteps=10_000, out=out, **FAST)
    assert (out / "interrupted.zip").is_file()
    assert read_yaml(out / "interrupted.yaml")["interrupted"] is True
    load_scheduler(out / "interrupted.zip").predict(np.zeros(13, np.float32))


def test_cli_errors(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--algo", "ppo", "--config", str(tmp_path / "nope.yaml")]) == 2
    assert "nope.yaml" in capsys.readouterr().err
    bad = tiny_config(tmp_path, "ppo", learning_rat=1e-3)
    assert main(["--config", str(bad), "--timesteps", "64", "--out", str(tmp_path / "a"),
                 "--no-progress"]) == 2
    assert "learning_rat" in capsys.readouterr().err
    (tmp_path / "b").mkdir()
    (tmp_path / "b" / "x").write_text("")
    assert main(["--config", str(tiny_config(tmp_path, "ppo")), "--out", str(tmp_path / "b")]) == 2
    assert "exists" in capsys.readouterr().err


def _tiny_sweep(tmp_path: Path, backend: str) -> None:
    rows = sweep("ppo", [0, 1], tmp_path / backend, jobs=2, backend=backend,
                 config=str(tiny_config(tmp_path, "ppo")), timesteps=192,
                 validation_train_seeds=(5000,), validation_paper=())
    assert [r["seed"] for r in rows] == [0, 1]
    lines = (tmp_path / backend / "sweep.csv").read_text().splitlines()
    assert lines[0].startswith("seed,cost") and len(lines) == 3
    assert all((tmp_path / backend / f"seed{s}" / "model.zip").is_file() for s in (0, 1))


def test_sweep_local_pool(tmp_path: Path) -> None:
    _tiny_sweep(tmp_path, "local")


def test_sweep_ray(tmp_path: Path) -> None:
    pytest.importorskip("ray")
    _tiny_sweep(tmp_path, "ray")


def test_sweep_in_process_equals_pool(tmp_path: Path) -> None:
    """--jobs 1 trains in this process, one seed after the other: the same models as a pool."""
    kw = {"config": str(tiny_config(tmp_path, "ppo")), "timesteps": 192,
          "validation_train_seeds": (5000,), "validation_paper": ()}
    one = sweep("ppo", [3], tmp_path / "one", jobs=1, **kw)
    pool = sweep("ppo", [3], tmp_path / "pool", jobs=2, **kw)
    assert one[0]["cost"] == pool[0]["cost"]
    a = load_scheduler(tmp_path / "one" / "seed3" / "model.zip")
    b = load_scheduler(tmp_path / "pool" / "seed3" / "model.zip")
    obs = np.linspace(-1, 1, 13).astype(np.float32)
    assert np.array_equal(a.predict(obs)[0], b.predict(obs)[0])


def test_linear_schedules() -> None:
    from agents.train import schedule_of

    f = schedule_of("learning_rate", "lin_3e-4")
    assert f(1.0) == pytest.approx(3e-4) and f(0.5) == pytest.approx(1.5e-4) and f(0.0) == 0.0
    assert schedule_of("clip_range", 0.2) == 0.2
    for bad in ("lin_x", "fast", True):
        with pytest.raises(ValueError, match="learning_rate"):
            schedule_of("learning_rate", bad)
