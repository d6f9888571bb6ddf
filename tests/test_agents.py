"""Learned schedulers: smoke training (tiny nets), save/load/predict, residual, resume, sweeps."""

from __future__ import annotations

import importlib.util
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import proc_work
import pytest
import yaml
from crafted import with_policy_kwargs

from hydro_env import HydroImpedanceEnv
from hydro_env.agents import load_scheduler
from hydro_env.agents.train import RunOptions, main, sweep, train
from hydro_env.baselines import FuzzyScheduler
from hydro_env.yaml_files import read_yaml

TINY = {
    "ppo": {"policy": "MlpPolicy", "n_envs": 2, "policy_kwargs": {"net_arch": [8, 8]},
            "normalize": {"norm_obs": True, "norm_reward": True}, "n_steps": 64,
            "batch_size": 64, "n_epochs": 1, "eval_freq": 256},
    "sac": {"policy": "MlpPolicy", "n_envs": 2, "policy_kwargs": {"net_arch": [8, 8]},
            "normalize": False, "learning_starts": 64, "batch_size": 32, "buffer_size": 2000,
            "train_freq": 4, "gradient_steps": 1, "eval_freq": 256},
}
FAST = RunOptions(validation_train_seeds=(5000,), validation_paper=(), progress_bar=False,
                  verbose=False)


def tiny_config(tmp_path: Path, algo: str, **extra: object) -> Path:
    path = tmp_path / f"{algo}.yaml"
    path.write_text(yaml.safe_dump({**TINY[algo], **extra}))
    return path


@pytest.mark.parametrize("algo", ["ppo", "sac"])
def test_train_save_load_predict(tmp_path: Path, algo: str) -> None:
    out = tmp_path / "run"
    meta = train(algo, tiny_config(tmp_path, algo), timesteps=384, seed=1, out=out,
                 options=replace(FAST, command="test"))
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


def _raw_observations(n: int = 512) -> np.ndarray:
    """Observations of a fuzzy rollout and wide uniform draws (beyond the clip of 10)."""
    env, fuzzy = HydroImpedanceEnv(scenario="train"), FuzzyScheduler()
    obs, _ = env.reset(seed=3)
    rows = []
    for _ in range(n // 2):
        rows.append(obs)
        obs, *_ = env.step(fuzzy.predict(obs)[0])
    wide = np.random.default_rng(0).normal(0.0, 30.0, size=(n // 2, obs.size))
    return np.concatenate([np.array(rows), wide]).astype(np.float32)


def test_normalization_is_applied(tmp_path: Path) -> None:
    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, options=FAST)
    sched = load_scheduler(out / "model.zip")
    obs = np.linspace(-1, 1, 13).astype(np.float32)
    z = (obs - sched.obs_mean) / np.sqrt(sched.obs_var + sched.epsilon)
    assert np.allclose(sched.normalize(obs), np.clip(z, -10, 10), atol=1e-6)
    assert sched.in_policy  # the policy normalizes: predict hands it the raw observation
    direct, _ = sched.model.predict(obs, deterministic=True)
    np.testing.assert_array_equal(sched.predict(obs)[0], direct)


def test_a_plain_sb3_load_acts_right_on_raw_observations(tmp_path: Path) -> None:
    """``PPO.load`` of a hydro-train model, fed the env's raw observations, gives the
    scheduler's actions bit for bit: the policy normalizes with the sidecar's statistics
    as VecNormalize does (float64, clipped, cast to float32), and no weights change."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import DummyVecEnv

    from hydro_env.agents.model_files import load_vecnormalize
    from hydro_env.agents.normalizing import NormalizedObs, set_normalizing

    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, options=FAST)
    obs = _raw_observations()
    sched = load_scheduler(out / "model.zip")
    plain = PPO.load(str(out / "model.zip"), device="cpu")  # SB3's own loading (our file)
    assert isinstance(plain.policy.features_extractor, NormalizedObs)
    a, _ = plain.predict(obs, deterministic=True)
    np.testing.assert_array_equal(a, sched.predict(obs)[0])
    # the same as SB3's VecNormalize in front of the network with its normalizer off
    vn = load_vecnormalize(out / "model.vecnormalize.json",
                           DummyVecEnv([lambda: HydroImpedanceEnv()]))
    vn.training = False
    assert set_normalizing(plain.policy, False) == 1  # PPO shares one extractor
    np.testing.assert_array_equal(plain.predict(vn.normalize_obs(obs), deterministic=True)[0], a)
    assert not list(out.glob("*.pkl"))  # no VecNormalize file to apply a second time


def test_a_resumed_run_normalizes_once(tmp_path: Path) -> None:
    """A resumed run trains on VecNormalize's observations with the policy's own
    normalization off: its actions on them are the checkpoint's on raw observations."""
    from hydro_env.agents.normalizing import NormalizedObs
    from hydro_env.agents.train import TrainSpec, _vecnormalize_of, build_model, load_agent_config

    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, options=FAST)
    ckpt = next((out / "checkpoints").glob("rl_model_*_steps.zip"))
    cfg, cfg_path = load_agent_config("ppo", tiny_config(tmp_path, "ppo"))
    spec = TrainSpec(algo="ppo", config=cfg, config_file=cfg_path, scenario="train", seed=0,
                     n_envs=2, timesteps=64, eval_freq=256, resume=ckpt,
                     vecnormalize=_vecnormalize_of(ckpt))
    model, venv = build_model(spec, tmp_path / "work")
    extractors = [m for m in model.policy.modules() if isinstance(m, NormalizedObs)]
    assert extractors and not any(m.active for m in extractors)
    obs = _raw_observations()
    resumed, _ = model.predict(venv.normalize_obs(obs), deterministic=True)
    np.testing.assert_array_equal(resumed, load_scheduler(ckpt).predict(obs)[0])
    venv.close()


def test_a_model_whose_normalization_disagrees_with_its_sidecar_is_refused(
        tmp_path: Path) -> None:
    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, options=FAST)
    side = read_yaml(out / "model.yaml")
    side["normalization"]["obs_mean"][0] += 1.0
    (out / "model.yaml").write_text(yaml.safe_dump(side))
    with pytest.raises(ValueError, match="differ from those its sidecar"):
        load_scheduler(out / "model.zip")


def test_residual_mode(tmp_path: Path) -> None:
    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, residual=True, options=FAST)
    sched = load_scheduler(out / "model.zip")
    assert sched.residual
    obs = HydroImpedanceEnv(scenario="paper_fig11").reset(seed=0)[0]
    raw, _ = sched.model.predict(obs, deterministic=True)  # the policy normalizes
    base, _ = FuzzyScheduler().predict(obs)
    assert np.allclose(sched.predict(obs)[0], np.clip(raw + base, -1, 1), atol=1e-6)


def test_residual_on_best_fixed_per_preference(tmp_path: Path) -> None:
    """A conditioned run residual on each preference's best_fixed: the sidecar records the
    table, the scheduler adds the constant of the observation's preference, and the ONNX
    graph does the same."""
    from hydro_env.action import ActionMap
    from hydro_env.agents.train import RESIDUAL_CHOICES
    from hydro_env.agents.wrappers import RESIDUAL_BASES
    from hydro_env.baselines.preferences import best_fixed_rows

    assert RESIDUAL_CHOICES == RESIDUAL_BASES  # the parser's copy
    out = tmp_path / "run"
    cfg = tiny_config(tmp_path, "ppo", env_kwargs={"observation": "instant+preference",
                                                   "preference": "random"})
    train("ppo", cfg, timesteps=256, out=out, residual="best_fixed_per_preference", options=FAST)
    side = read_yaml(out / "model.yaml")
    rows = best_fixed_rows()
    assert side["residual"] == "best_fixed_per_preference"
    assert [r["preference"] for r in side["residual_table"]] == [r["preference"] for r in rows]
    sched = load_scheduler(out / "model.zip")
    amap = ActionMap.named("wide")
    env = HydroImpedanceEnv(observation="instant+preference")
    for row in rows:
        obs = env.reset(seed=0, options={"preference": row["preference"]})[0]
        raw, _ = sched.model.predict(obs, deterministic=True)
        base = amap.to_action(row["m_c"], row["b_c"])
        assert np.allclose(sched.predict(obs)[0], np.clip(raw + base, -1, 1), atol=1e-6)
    if importlib.util.find_spec("onnxruntime") and importlib.util.find_spec("onnx"):
        from hydro_env.agents.export import export_onnx, max_action_difference

        onnx = export_onnx(out / "model.zip", tmp_path / "model.onnx")
        assert max_action_difference(onnx, out / "model.zip", n=2000) <= 1e-5
    with pytest.raises(ValueError, match="needs a '\\+preference' observation"):
        train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=tmp_path / "no",
              residual="best_fixed_per_preference", options=FAST)
    side["residual_table"] = [{"preference": 0.5, "m_c": 1e9, "b_c": 1e5}]
    (out / "model.yaml").write_text(yaml.safe_dump(side))
    with pytest.raises(ValueError, match="bad residual_table row"):
        load_scheduler(out / "model.zip")


def test_residual_on_best_fixed(tmp_path: Path) -> None:
    """A run residual on best_fixed: the sidecar records its constant, the scheduler adds
    that constant's action (the record's, not the stored file's), the ONNX graph does the
    same, and a bad record or another action range is refused."""
    from hydro_env.action import ActionMap
    from hydro_env.baselines import load_best_fixed

    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, residual="best_fixed",
          options=FAST)
    side = read_yaml(out / "model.yaml")
    const = load_best_fixed()
    assert side["residual"] == "best_fixed"
    assert side["residual_table"] == [{"m_c": const.m_c, "b_c": const.b_c}]
    env = HydroImpedanceEnv()
    obs = np.stack([env.reset(seed=s)[0] for s in range(8)])
    sched = load_scheduler(out / "model.zip")
    raw, _ = sched.model.predict(obs, deterministic=True)
    amap = ActionMap.named("wide")
    base = amap.to_action(const.m_c, const.b_c)
    assert np.allclose(sched.predict(obs)[0], np.clip(raw + base, -1, 1), atol=1e-6)
    side["residual_table"] = [{"m_c": const.m_c * 10, "b_c": const.b_c}]  # the record rules
    (out / "model.yaml").write_text(yaml.safe_dump(side))
    moved = amap.to_action(const.m_c * 10, const.b_c)
    assert not np.allclose(moved, base)
    assert np.allclose(load_scheduler(out / "model.zip").predict(obs)[0],
                       np.clip(raw + moved, -1, 1), atol=1e-6)
    if importlib.util.find_spec("onnxruntime") and importlib.util.find_spec("onnx"):
        from hydro_env.agents.export import export_onnx, max_action_difference

        onnx = export_onnx(out / "model.zip", tmp_path / "model.onnx")
        assert max_action_difference(onnx, out / "model.zip", n=2000) <= 1e-5
    side["residual_table"] = [{"m_c": 1e9, "b_c": const.b_c}]
    (out / "model.yaml").write_text(yaml.safe_dump(side))
    with pytest.raises(ValueError, match="a residual on best_fixed needs residual_table"):
        load_scheduler(out / "model.zip")
    with pytest.raises(ValueError, match="its constant is of the wide action range"):
        train("ppo", tiny_config(tmp_path, "ppo", env_kwargs={"action_range": "paper"}),
              timesteps=256, out=tmp_path / "no", residual="best_fixed", options=FAST)


def test_the_preference_reward_scale_divides_each_episode_by_its_own_preference() -> None:
    """reward_scale best_fixed_per_preference: every reward is the environment's, divided by
    best_fixed's tuning cost at that episode's lambda, also on the step that ends an
    episode (whose next observation already shows the new episode's lambda)."""
    from hydro_env.agents.wrappers import PreferenceRewardScale
    from hydro_env.baselines.preferences import best_fixed_rows
    from hydro_env.sb3_vec import make_sb3_vec_env

    # 0.5 s steps: a 10 s train episode ends every 20 steps
    kw = {"observation": "instant+preference", "preference": "random", "agent_dt": 0.5}
    raw = make_sb3_vec_env(3, seed=4, scenario="train", **kw)
    scaled = PreferenceRewardScale(make_sb3_vec_env(3, seed=4, scenario="train", **kw),
                                   best_fixed_rows())
    rows = {float(r["preference"]): float(r["total_cost"]) for r in best_fixed_rows()}
    assert np.allclose(scaled.scale_of(np.array(sorted(rows))), [rows[k] for k in sorted(rows)])
    assert scaled.scale_of(np.array([0.0]))[0] == rows[min(rows)]  # held at the ends
    assert np.isclose(scaled.scale_of(np.array([0.3]))[0],
                      rows[0.25] + (rows[0.5] - rows[0.25]) * 0.2)
    obs_r, obs_s = raw.reset(), scaled.reset()
    preference = obs_r[:, -1].copy()
    ends = 0
    rng = np.random.default_rng(0)
    for _ in range(45):
        act = rng.uniform(-1, 1, size=(3, 2))
        obs_r, rew_r, done, _ = raw.step(act)
        obs_s, rew_s, done_s, _ = scaled.step(act)
        assert np.array_equal(obs_r, obs_s) and np.array_equal(done, done_s)
        assert np.allclose(rew_s, rew_r / scaled.scale_of(preference), rtol=1e-12)
        ends += int(done.sum())
        preference = np.where(done, obs_r[:, -1], preference)
    assert ends == 6
    with pytest.raises(ValueError, match="positive total_cost"):
        PreferenceRewardScale(raw, [{"preference": 0.5, "total_cost": 0.0}])


@pytest.mark.parametrize(("extra", "needle"), [
    ({"reward_scale": "per_lambda"}, "reward_scale must be one of"),
    ({"reward_scale": "best_fixed_per_preference"}, "needs a '+preference' observation"),
])
def test_a_bad_reward_scale_is_refused(tmp_path: Path, extra: dict, needle: str) -> None:
    from hydro_env.agents.train import check_config, load_agent_config

    cfg, where = load_agent_config("ppo", tiny_config(tmp_path, "ppo", **extra))
    with pytest.raises(ValueError, match=re.escape(needle)):
        check_config("ppo", cfg, where)


def test_resume_from_checkpoint(tmp_path: Path) -> None:
    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=512, out=out, options=FAST)
    ckpt = sorted((out / "checkpoints").glob("rl_model_*_steps.zip"))[0]
    steps0 = int(ckpt.stem.split("_")[2])
    meta = train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, out=out, resume=ckpt, options=FAST)
    assert meta["steps"] >= steps0 + 256 and meta["resumed_from"] == str(ckpt)


def test_a_resumed_run_validates_once_per_eval_freq(tmp_path: Path) -> None:
    """Resuming a model far past eval_freq validates at the next multiples of eval_freq only
    (it used to validate at every step until its counter caught up with the model's)."""
    old = tmp_path / "old"
    train("ppo", tiny_config(tmp_path, "ppo", eval_freq=100_000), timesteps=1024, out=old, options=FAST)
    new = tmp_path / "new"
    meta = train("ppo", tiny_config(tmp_path, "ppo", eval_freq=256), timesteps=512, out=new,
                 resume=old / "model.zip", options=FAST)
    steps = sorted(int(p.stem.split("_")[2]) for p in (new / "checkpoints").glob("rl_model_*.zip"))
    assert meta["steps"] >= 1024 + 512
    assert len(steps) == len({s // 256 for s in steps}) <= 3, steps  # one per crossing
    assert steps[0] >= 1024 + 256 - 128, steps  # none before the first multiple past 1024


def test_the_checkpoint_and_final_costs_are_named_apart(tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    """At eval_freq = the run's length, the checkpoint is validated inside the last rollout,
    before its update, and the final model after it: the log names them apart and says
    why, and the two zips do hold different weights."""
    from stable_baselines3 import PPO

    out = tmp_path / "run"
    meta = train("ppo", tiny_config(tmp_path, "ppo", eval_freq=256), timesteps=256, out=out,
                 options=replace(FAST, verbose=True))
    text = capsys.readouterr().out
    ckpt = next((out / "checkpoints").glob("rl_model_*_steps.zip"))
    side = read_yaml(ckpt.with_suffix(".yaml"))
    assert f"checkpoint validation cost {side['validation_result']['total_cost']:.3f}" in text
    assert f"validation cost: final model {meta['validation_result']['total_cost']:.3f}" in text
    assert "weights are those before that rollout's update" in text
    before = PPO.load(ckpt, device="cpu").policy.state_dict()
    after = PPO.load(out / "model.zip", device="cpu").policy.state_dict()
    assert any(not np.array_equal(before[k].numpy(), after[k].numpy()) for k in before)


@pytest.mark.parametrize("limit", [3_000, pytest.param(20_000, marks=pytest.mark.slow)])
def test_a_full_disk_is_one_line_and_exit_2(tmp_path: Path, limit: int) -> None:
    """Writes that fail as on a full disk (a file-size limit, RLIMIT_FSIZE, at two sizes that
    stop different writes): one line, exit 2, no traceback, nothing left beside --out."""
    import resource
    import signal
    import subprocess
    import sys

    def limited() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # the write fails instead of the process
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))

    cfg = tiny_config(tmp_path, "ppo")
    out = subprocess.run([sys.executable, "-m", "hydro_env.agents.train", "--config", str(cfg),
                          "--timesteps", "512", "--validation-draws", "2", "--out",
                          str(tmp_path / "run"), "--no-progress"], preexec_fn=limited,
                         cwd=tmp_path, capture_output=True, text=True, timeout=600)
    assert out.returncode == 2, out.stderr[-2000:]
    lines = [ln for ln in out.stderr.splitlines() if ln.strip()]
    assert lines == [lines[-1]] and lines[-1].startswith("hydro-train: File too large"), lines
    assert sorted(p.name for p in tmp_path.iterdir()) == ["ppo.yaml"]


def test_ctrl_c_saves(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    import stable_baselines3

    original = stable_baselines3.PPO.learn

    def interrupted_learn(self, total_timesteps, **kw):  # noqa: ANN001, ANN202
        original(self, 128, **kw)
        raise KeyboardInterrupt

    monkeypatch.setattr(stable_baselines3.PPO, "learn", interrupted_learn)
    out = tmp_path / "run"
    with pytest.raises(KeyboardInterrupt):
        train("ppo", tiny_config(tmp_path, "ppo"), timesteps=10_000, out=out, options=FAST)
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
    assert lines[0].startswith("seed,total_cost") and len(lines) == 3
    assert all((tmp_path / backend / f"seed{s}" / "model.zip").is_file() for s in (0, 1))


@pytest.mark.slow  # 16 s; test_sweep_in_process_equals_pool runs the pool in the default run
def test_sweep_local_pool(tmp_path: Path) -> None:
    _tiny_sweep(tmp_path, "local")


@pytest.mark.slow  # a real Ray cluster: 13 s on a quiet machine, over 200 s on a busy one
def test_sweep_ray(tmp_path: Path) -> None:
    pytest.importorskip("ray")
    _tiny_sweep(tmp_path, "ray")


def test_sweep_ray_backend_dispatches_the_pools_jobs(tmp_path: Path,
                                                      monkeypatch: pytest.MonkeyPatch) -> None:
    """The faster equivalent of test_sweep_ray (slow): the Ray path starts a cluster of
    --jobs CPUs with one numba thread per task, sends every seed's job, gets the same
    rows as the local pool, and shuts the cluster down."""
    import sys

    from fake_ray import FakeRay

    fake = FakeRay()
    monkeypatch.setitem(sys.modules, "ray", fake)
    _tiny_sweep(tmp_path, "ray")
    assert [c[0] for c in fake.calls] == ["init", "remote", "shutdown"]
    assert fake.calls[0][1]["num_cpus"] == 2
    assert fake.calls[0][1]["runtime_env"]["env_vars"]["NUMBA_NUM_THREADS"] == "1"
    assert fake.calls[1][1] == {"num_cpus": 1, "max_retries": 1, "retry_exceptions": True}


def test_sweep_in_process_equals_pool(tmp_path: Path) -> None:
    """--jobs 1 trains in this process, one seed after the other: the same models as a pool."""
    kw = {"config": str(tiny_config(tmp_path, "ppo")), "timesteps": 192,
          "validation_train_seeds": (5000,), "validation_paper": ()}
    one = sweep("ppo", [3], tmp_path / "one", jobs=1, **kw)
    pool = sweep("ppo", [3], tmp_path / "pool", jobs=2, **kw)
    assert one[0]["total_cost"] == pool[0]["total_cost"]
    a = load_scheduler(tmp_path / "one" / "seed3" / "model.zip")
    b = load_scheduler(tmp_path / "pool" / "seed3" / "model.zip")
    obs = np.linspace(-1, 1, 13).astype(np.float32)
    assert np.array_equal(a.predict(obs)[0], b.predict(obs)[0])


def test_linear_schedules() -> None:
    from hydro_env.agents.train import schedule_of

    f = schedule_of("learning_rate", "lin_3e-4")
    assert f(1.0) == pytest.approx(3e-4) and f(0.5) == pytest.approx(1.5e-4) and f(0.0) == 0.0
    assert schedule_of("clip_range", 0.2) == 0.2
    for bad in ("lin_x", "fast", True):
        with pytest.raises(ValueError, match="learning_rate"):
            schedule_of("learning_rate", bad)


def test_a_model_trained_with_linear_schedules_loads_and_resumes_safely(tmp_path: Path) -> None:
    """lin_ schedules are pickled into the zip; the safe loader replaces them (by a constant
    for inference, by the config's own schedule on resume) and unpickles nothing."""
    from hydro_env.agents.model_files import pickled_entries

    cfg = tiny_config(tmp_path, "ppo", learning_rate="lin_3e-4", clip_range="lin_0.2")
    run = tmp_path / "run"
    train("ppo", cfg, timesteps=256, out=run, options=FAST)
    assert {"learning_rate", "clip_range"} <= set(pickled_entries(run / "model.zip"))
    load_scheduler(run / "model.zip").predict(np.zeros(13, np.float32))
    meta = train("ppo", cfg, timesteps=128, resume=run / "model.zip", options=FAST)
    assert meta["resumed_from"] == str(run / "model.zip")


# --------------------------------------------------------------------------- hardening


@pytest.mark.parametrize(("extra", "needle"), [
    ({"env_kwargs": {"agent_dtt": 0.01}}, "agent_dtt"),
    ({"normalize": {"norm_obbs": True}}, "norm_obbs"),
    ({"normalize": {"norm_obs": "false"}}, "norm_obs"),
    ({"action_noise": 5}, "action_noise"),
    ({"learning_rate": "abc"}, "learning_rate"),
    ({"eval_freq": 0}, "eval_freq"),
])
def test_bad_configs_exit_2_before_anything_is_written(tmp_path: Path, extra: dict,
                                                       needle: str,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "run"
    code = main(["--config", str(tiny_config(tmp_path, "ppo", **extra)), "--timesteps", "64",
                 "--out", str(out), "--no-progress"])
    err = capsys.readouterr().err
    assert code == 2 and needle in err and err.count("\n") == 1, err
    assert not out.exists() and not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


def test_resume_checks_and_writes_into_its_own_run(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=512, out=run, options=FAST)
    ckpt = sorted((run / "checkpoints").glob("rl_model_*_steps.zip"))[0]
    assert ckpt.with_suffix(".vecnormalize.json").is_file()  # plain JSON, not a pickle
    assert ckpt.with_suffix(".yaml").is_file()  # every saved model has its sidecar
    load_scheduler(ckpt).predict(np.zeros(13, np.float32))
    # --algo sac on a PPO checkpoint
    assert main(["--algo", "sac", "--config", str(tiny_config(tmp_path, "sac")), "--resume",
                 str(ckpt), "--no-progress"]) == 2
    assert "trained with ppo" in capsys.readouterr().err
    # into a different existing run: refused without --overwrite
    other = tmp_path / "other"
    other.mkdir()
    (other / "keep.txt").write_text("mine")
    assert main(["--config", str(tiny_config(tmp_path, "ppo")), "--resume", str(ckpt),
                 "--out", str(other), "--timesteps", "64", "--no-progress"]) == 2
    assert (other / "keep.txt").read_text() == "mine"
    # without --out: into the run it resumes, keeping what was there
    before = set(p.name for p in (run / "checkpoints").iterdir())
    meta = train("ppo", tiny_config(tmp_path, "ppo"), timesteps=256, resume=ckpt, options=FAST)
    assert meta["resumed_from"] == str(ckpt)
    assert before <= set(p.name for p in (run / "checkpoints").iterdir())
    assert read_yaml(run / "model.yaml")["resumed_from"] == str(ckpt)


def test_sweeps_refuse_duplicate_seeds_and_existing_folders(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"seed\(s\) \[0\] given twice"):
        sweep("ppo", [0, 0], tmp_path / "s", jobs=1, config=str(tiny_config(tmp_path, "ppo")))
    (tmp_path / "s").mkdir()
    from hydro_env.benchmark.outdir import OutputError

    with pytest.raises(OutputError, match="--overwrite"):
        sweep("ppo", [0], tmp_path / "s", jobs=1, config=str(tiny_config(tmp_path, "ppo")))


def _planted(tmp_path: Path, key: str, marker: Path) -> Path:
    """A copy of the shipped model whose pickled entry ``key`` runs ``touch marker``."""
    import base64
    import json
    import shutil
    import zipfile

    import cloudpickle

    class Payload:
        def __reduce__(self):  # noqa: ANN204
            import os

            return (os.system, (f"touch {marker}",))

    src = Path(__file__).resolve().parents[1] / "models" / "ppo_scheduler.zip"
    dst = tmp_path / f"evil_{key}.zip"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.namelist():
            data = zin.read(item)
            if item == "data":
                d = json.loads(data)
                # the payload in the pickle; the plain JSON beside it kept, as an attacker would
                plain = {k: v for k, v in d.get(key, {}).items() if not k.startswith(":")}
                d[key] = {**plain, ":type:": "<class 'object'>",
                          ":serialized:": base64.b64encode(cloudpickle.dumps(Payload())).decode()}
                data = json.dumps(d).encode()
            zout.writestr(item, data)
    shutil.copy(src.with_suffix(".yaml"), dst.with_suffix(".yaml"))
    return dst


def test_a_planted_payload_never_runs(tmp_path: Path) -> None:
    """A model file with a cloudpickle payload, in an entry SB3 unpickles on load: loading it
    as a scheduler, benchmarking it and resuming from it never run the payload."""
    from hydro_env.tools.hydro_bench import main as bench

    marker = tmp_path / "PWNED"
    replaced = _planted(tmp_path, "policy_class", marker)  # an entry the loader replaces
    extra = _planted(tmp_path, "evil", marker)  # an entry it does not know
    sched = load_scheduler(replaced)  # loads, with the project's own policy class
    assert sched.predict(np.zeros(13, np.float32))[0].shape == (2,)
    load_scheduler(_planted(tmp_path, "train_freq", marker))  # SAC's pickled entry, replaced
    # the policy's kwargs (a pickle, for the extractor that normalizes): rebuilt from the JSON
    planted = _planted(tmp_path, "policy_kwargs", marker)
    np.testing.assert_array_equal(load_scheduler(planted).predict(np.ones(13, np.float32))[0],
                                  sched.predict(np.ones(13, np.float32))[0])
    with pytest.raises(ValueError, match="never writes"):
        load_scheduler(extra)
    assert bench(["--policies", str(extra), "--suite", "paper_fig11", "--out",
                  str(tmp_path / "b"), "--no-figures"]) == 2
    assert main(["--resume", str(extra), "--out", str(tmp_path / "r"), "--timesteps", "64",
                 "--no-progress"]) == 2
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=64, resume=replaced,
          out=tmp_path / "r2", options=FAST)  # resumes safely, with the project's policy class
    assert not marker.exists()


@pytest.mark.parametrize("key,value,match", [
    ("features_extractor_class", "<class 'evil.Extractor'>", "not the project's"),
    ("activation_fn", "<class 'torch.nn.modules.activation.ReLU'>", "never writes")])
def test_policy_kwargs_with_foreign_objects_are_refused_unread(tmp_path: Path, key: str,
                                                               value: str, match: str) -> None:
    """The safe loader rebuilds policy_kwargs from the JSON: the project's extractor only."""
    import json
    import shutil
    import zipfile

    src = Path(__file__).resolve().parents[1] / "models" / "ppo_scheduler.zip"
    dst = tmp_path / "m.zip"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w") as zout:
        for item in zin.namelist():
            data = zin.read(item)
            if item == "data":
                d = json.loads(data)
                d["policy_kwargs"][key] = value
                data = json.dumps(d).encode()
            zout.writestr(item, data)
    shutil.copy(src.with_suffix(".yaml"), dst.with_suffix(".yaml"))
    with pytest.raises(ValueError, match=match):
        load_scheduler(dst)


def test_a_model_without_its_sidecar_is_refused(tmp_path: Path) -> None:
    import shutil

    src = Path(__file__).resolve().parents[1] / "models" / "ppo_scheduler.zip"
    shutil.copy(src, tmp_path / "m.zip")
    with pytest.raises(FileNotFoundError, match="sidecar"):
        load_scheduler(tmp_path / "m.zip")
    shutil.copy(src.with_suffix(".yaml"), tmp_path / "m.yaml")
    side = read_yaml(tmp_path / "m.yaml")
    side["residual"] = "false"
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(side))
    with pytest.raises(ValueError, match="residual must be true or false"):
        load_scheduler(tmp_path / "m.zip")


@pytest.mark.skipif(not proc_work.AVAILABLE, reason="reads the CPU time in /proc")
def test_ctrl_c_stops_hydro_train_within_a_second_of_work(tmp_path: Path) -> None:
    """SIGINT while hydro-train works ends it within 1 s of its own CPU time (proc_work), exit
    130: before training
    nothing is left behind; during training the run so far is in place, its model saved as
    interrupted.zip with its sidecar and statistics. No temporary folder or lock remains."""
    import signal
    import subprocess
    import sys
    import time

    root = Path(__file__).resolve().parents[1]
    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "hydro_env.agents.train", "--config",
                             str(tiny_config(tmp_path, "ppo")), "--timesteps", "100000",
                             "--out", str(out), "--no-progress"], cwd=root,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    time.sleep(6.0)  # imports, the environment, and into the validation
    assert proc.poll() is None
    code, after, err = proc_work.signal_and_reap(proc, signal.SIGINT)
    print(f"CPU time from SIGINT to exit: {after:.3f} s")
    assert after < 1.0, err[-2000:]
    assert code in (130, -signal.SIGINT), err[-2000:]
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []
    if out.exists():
        names = {p.name for p in out.iterdir()}
        assert {"interrupted.zip", "interrupted.yaml", "interrupted.vecnormalize.json"} <= names
        assert "model.zip" not in names
        load_scheduler(out / "interrupted.zip").predict(np.zeros(13, np.float32))


def test_a_learned_action_barely_depends_on_its_batch() -> None:
    """The shipped scheduler on 3200 observations of its own rollouts, predicted one at a
    time, in batches of 7 and of 64: the actions agree to float32 rounding (measured up to
    6e-7 of the [-1, 1] range; torch picks other matrix kernels for other batch sizes)."""
    from hydro_env import HydroImpedanceVectorEnv

    pol = load_scheduler(Path(__file__).resolve().parents[1] / "models" / "ppo_scheduler.zip")
    venv = HydroImpedanceVectorEnv(num_envs=64)
    obs, _ = venv.reset(seed=list(range(64)))
    seen = []
    for _ in range(50):
        a, _ = pol.predict(obs)
        seen.append(obs.copy())
        obs, *_ = venv.step(a)
    x = np.concatenate(seen)
    full = pol.predict(x)[0]
    for size in (1, 7, 64):
        parts = np.concatenate([pol.predict(x[i:i + size])[0] for i in range(0, len(x), size)])
        assert np.max(np.abs(parts - full)) <= 2e-6, size


def _kill_training_at_moments(tmp_path: Path, sig: int, moments: int) -> None:
    """``sig`` at ``moments`` moments of an --overwrite hydro-train over an existing run:
    each time the folder is the old run untouched, or the new run (complete, or stopped in
    training with interrupted.zip, or stopped in its final validation with model.zip, each
    with its sidecar); the signal's exit code within 5 s of the command's own CPU time
    (proc_work); nothing left aside."""
    import signal
    import subprocess
    import sys
    import time

    root = Path(__file__).resolve().parents[1]
    cfg = tiny_config(tmp_path, "ppo", eval_freq=10_000)
    out = tmp_path / "run"
    # 8 validation draws: the moments fall on the imports, the training, the saves and
    # the final validation
    cmd = [sys.executable, "-m", "hydro_env.agents.train", "--config", str(cfg), "--timesteps",
           "512", "--validation-draws", "8", "--out", str(out), "--no-progress"]
    t0 = time.perf_counter()
    subprocess.run(cmd, cwd=root, check=True, capture_output=True, timeout=600)
    full = time.perf_counter() - t0
    (out / "marker.txt").write_text("old run")
    old = {p.name for p in out.iterdir()}
    assert "model.zip" in old
    code_of = {signal.SIGINT: 130, signal.SIGTERM: 143}[sig]
    for k in range(moments):
        proc = subprocess.Popen([*cmd, "--overwrite"], cwd=root, stdout=subprocess.DEVNULL,
                                stderr=subprocess.PIPE, text=True)
        time.sleep(full * (0.1 + 0.85 * k / moments))
        _, after, err = proc_work.signal_and_reap(proc, sig)
        assert after < 5.0, err[-2000:]  # CPU seconds from the signal to the exit
        assert proc.returncode in (0, code_of, -sig)
        names = {p.name for p in out.iterdir()}
        if "marker.txt" in names:  # the previous run (which may itself be an interrupted one), untouched
            assert proc.returncode != 0 and names == old
            assert (out / "marker.txt").read_text() == "old run"
        else:  # the new run as a whole: finished (also if the signal came during the
            # swap), interrupted in training, or in its final validation
            pair = "interrupted" if "interrupted.zip" in names else "model"
            assert {f"{pair}.zip", f"{pair}.yaml", f"{pair}.vecnormalize.json"} <= names
            if proc.returncode == code_of:  # the tool's own message says so
                assert "in place" in err, err
            (out / "marker.txt").write_text("old run")
            old = {p.name for p in out.iterdir()}
        assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


@pytest.mark.slow  # 55 s; by default: test_sigterm_during_training_commits_the_run_like_ctrl_c
# and test_ctrl_c_stops_hydro_train_within_a_second_of_work signal a training
def test_sigint_during_an_overwrite_training_leaves_the_old_or_the_new_run(
        tmp_path: Path) -> None:
    """SIGINT at four moments of an --overwrite training, from the imports to the final
    validation (_kill_training_at_moments); 20 of each signal in the next test."""
    import signal

    _kill_training_at_moments(tmp_path, signal.SIGINT, 4)


@pytest.mark.slow
@pytest.mark.parametrize("sig_name", ["SIGINT", "SIGTERM"])
def test_either_signal_at_twenty_moments_of_a_training(tmp_path: Path, sig_name: str) -> None:
    import signal

    _kill_training_at_moments(tmp_path, getattr(signal, sig_name), 20)


def test_sigterm_during_training_commits_the_run_like_ctrl_c(tmp_path: Path) -> None:
    """SIGTERM in the middle of training: the run so far is in place with interrupted.zip
    and its sidecar, exit 143 (not a lost .tmp folder)."""
    import signal
    import subprocess
    import sys
    import time

    root = Path(__file__).resolve().parents[1]
    cfg = tiny_config(tmp_path, "ppo", eval_freq=10_000_000)
    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "hydro_env.agents.train", "--config", str(cfg),
                             "--timesteps", "10000000", "--validation-draws", "0", "--out",
                             str(out)], cwd=root, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.perf_counter() + 120
    while not list(tmp_path.glob(".run.tmp-*/tb/*")) and time.perf_counter() < deadline:
        time.sleep(0.2)  # training has begun: TensorBoard's folder exists
    time.sleep(2.0)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err
    assert "terminated" in err and "interrupted.zip" in err
    assert {"interrupted.zip", "interrupted.yaml", ".hydro-output.json"} <= {
        p.name for p in out.iterdir()}
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


@pytest.mark.slow  # 34 s: a validation of 100 draws before the moment it waits for
def test_ctrl_c_during_the_final_validation_keeps_the_finished_training(tmp_path: Path) -> None:
    """Ctrl-C once the trained model is saved, during the final validation: the run is in
    place with model.zip, its sidecar and its checkpoints (it was discarded before)."""
    import signal
    import subprocess
    import sys
    import time

    root = Path(__file__).resolve().parents[1]
    cfg = tiny_config(tmp_path, "ppo", eval_freq=256)
    out = tmp_path / "r"
    proc = subprocess.Popen([sys.executable, "-m", "hydro_env.agents.train", "--config", str(cfg),
                             "--timesteps", "512", "--validation-draws", "100", "--out", str(out),
                             "--no-progress"], cwd=root, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    deadline = time.perf_counter() + 300
    while not list(tmp_path.glob(".r.tmp-*/model.zip")) and time.perf_counter() < deadline:
        time.sleep(0.05)
    assert proc.poll() is None, "the run ended before its final validation"
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and "final validation" in err and "in place" in err, err
    names = {p.name for p in out.iterdir()}
    assert {"model.zip", "model.yaml", "model.vecnormalize.json", "checkpoints"} <= names
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_second_concurrent_training_is_refused(tmp_path: Path) -> None:
    """While another writer holds the output folder's lock (a flock, here this test's
    own), hydro-train exits 2 and leaves the lock to its holder; a lock file that nobody
    holds (its writer died) is taken over."""
    import fcntl
    import os

    lock = tmp_path / ".run.lock"
    fd = os.open(lock, os.O_CREAT | os.O_RDWR)
    fcntl.flock(fd, fcntl.LOCK_EX)
    try:
        code = main(["--config", str(tiny_config(tmp_path, "ppo")), "--out",
                     str(tmp_path / "run"), "--timesteps", "64", "--no-progress"])
        assert code == 2 and not (tmp_path / "run").exists() and lock.exists()
    finally:
        os.close(fd)
    lock.write_text("12345")  # a dead writer's file
    code = main(["--config", str(tiny_config(tmp_path, "ppo")), "--out", str(tmp_path / "run"),
                 "--timesteps", "64", "--validation-draws", "0", "--no-progress"])
    assert code == 0 and (tmp_path / "run" / "model.zip").is_file() and not lock.exists()


#: Each config of configs/agents/ and the algorithm it is for
SHIPPED_CONFIGS = {"ppo": "ppo", "sac": "sac", "td3": "td3", "tqc": "tqc",
                   "recurrent_ppo": "recurrent_ppo", "ppo_lagrangian": "ppo_lagrangian",
                   "ppo_lagrangian_25": "ppo_lagrangian",
                   "ppo_lagrangian_clipped": "ppo_lagrangian",
                   "ppo_lagrangian_residual": "ppo_lagrangian", "ppo_preference": "ppo",
                   "ppo_preference_residual": "ppo", "ppo_preference_history": "ppo",
                   "capql": "capql"}


@pytest.mark.parametrize("name", SHIPPED_CONFIGS)
def test_every_shipped_agent_config_passes_its_own_check(name: str) -> None:
    """Each config of configs/agents/ is accepted as it ships by its algorithm's check
    (CAPQL's: the MORL-Baselines constructor's keys)."""
    from hydro_env.agents.train import check_config, load_agent_config
    from hydro_env.yaml_files import config_dir

    assert sorted(p.stem for p in (config_dir() / "agents").glob("*.yaml")) == sorted(
        SHIPPED_CONFIGS)
    algo = SHIPPED_CONFIGS[name]
    if algo == "capql":
        from hydro_env.agents.morl import capql_arguments

        assert capql_arguments(config_dir() / "agents" / "capql.yaml")["gamma"] == 0.99
        return
    cfg, where = load_agent_config(algo, config_dir() / "agents" / f"{name}.yaml")
    check_config(algo, cfg, where)


def test_a_conditioned_run_validates_over_the_preferences_and_reads_its_own(
        tmp_path: Path) -> None:
    """A "+preference" run: validation at every preference of the set against best_fixed
    of each; the trained policy's action depends on the preference it is shown."""
    from hydro_env.benchmark.protocol import PREFERENCES

    cfg = tiny_config(tmp_path, "ppo", env_kwargs={"observation": "instant+preference",
                                                   "preference": "random"})
    out = tmp_path / "run"
    train("ppo", cfg, timesteps=512, out=out, options=FAST)
    side = read_yaml(out / "model.yaml")
    assert side["env_kwargs"]["observation"] == "instant+preference"
    sched = load_scheduler(out / "model.zip")
    env = HydroImpedanceEnv(observation="instant+preference", preference=0.1, scenario="paper_fig11")
    obs, _ = env.reset(seed=0)
    for _ in range(30):
        obs, *_ = env.step(sched.predict(obs)[0])
    shown = {preference: sched.predict(np.concatenate([obs[:-1], [preference]]).astype(np.float32))[0]
             for preference in PREFERENCES}
    assert len({tuple(a) for a in shown.values()}) == len(PREFERENCES)  # it reads it
    # the bar: each preference's best_fixed, chosen by the preference the observation shows
    from hydro_env.agents.train import TrainSpec, load_agent_config

    config, where = load_agent_config("ppo", cfg)
    spec = TrainSpec(algo="ppo", config=config, config_file=where, scenario="train", seed=0,
                     n_envs=2, timesteps=64, eval_freq=256, validation_train_seeds=(5000,),
                     validation_paper=())
    assert spec.preferences == PREFERENCES
    rows = spec.validate(spec.best_fixed())
    assert len(rows) == len(PREFERENCES)
    assert side["best_fixed_validation"]["total_cost"] == pytest.approx(
        float(np.mean([r["total_cost"] for r in rows])), rel=1e-9)


def test_select_reads_the_sidecars_of_earlier_versions(tmp_path: Path) -> None:
    """Sidecars written when the metric was named ``cost`` rank as they did."""
    from hydro_env.agents.model_files import sidecar_path
    from hydro_env.agents.train import select

    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=512, out=out, options=FAST)
    now = select([out])
    for path in [*(out / "checkpoints").glob("*.zip"), out / "model.zip"]:
        side = sidecar_path(path)
        side.write_text(side.read_text().replace("total_cost:", "cost:"))
    assert "total_cost" not in sidecar_path(out / "model.zip").read_text()
    before = select([out])
    assert [(r["checkpoint"], r["total_cost"]) for r in before] == \
        [(r["checkpoint"], r["total_cost"]) for r in now]


def test_the_selection_prefers_the_lower_cost_then_fewer_dominated_figures() -> None:
    """best_model.zip: the lowest validation cost; among equal costs, fewer figures
    dominated by a constant (an unchecked checkpoint counts none)."""
    from hydro_env.agents.train import selection_key

    ckpts = {"off": {"total_cost": 6.2, "figures_dominated": []},
             "cheap_dominated": {"total_cost": 4.0, "figures_dominated": ["paper_fig11", "paper_fig14"]},
             "tie_fewer": {"total_cost": 4.0, "figures_dominated": ["paper_fig11"]},
             "fair_one": {"total_cost": 4.2, "figures_dominated": ["paper_fig11"]},
             "unchecked": {"total_cost": 5.1, "figures_dominated": None}}
    order = sorted(ckpts, key=lambda k: selection_key(ckpts[k]))
    assert order == ["tie_fewer", "cheap_dominated", "fair_one", "unchecked", "off"]


def test_dominated_figures_reads_the_paper_front() -> None:
    """A point on a figure's front is dominated by no constant; a point 10 % above a
    constant on both axes is; another agent step cannot be checked against the front."""
    from hydro_env.agents.scheduler import dominated_figures
    from hydro_env.baselines.oracle import load_front

    front = load_front("paper")
    assert front is not None
    grid = front["scenarios"]["paper_fig11"]
    v, f = np.array(grid["velocity_term"]), np.array(grid["force_term"])
    best_v = int(np.argmin(v))  # the lowest velocity error of the grid: nothing beats it there
    on_front = {"velocity_term": float(v[best_v]), "force_term": float(f[best_v])}
    j = int(np.argmin(f + v))
    # 10 % above on both normalized RMS objectives: 1.21 x on both terms
    above = {"velocity_term": 1.21 * float(v[j]), "force_term": 1.21 * float(f[j])}
    assert dominated_figures([on_front], ["paper_fig11"]) == []
    assert dominated_figures([above], ["paper_fig11"]) == ["paper_fig11"]
    assert dominated_figures([above], ["paper_fig11"], {"agent_dt": 0.001}) is None


def test_a_model_is_evaluated_with_the_interface_it_was_trained_with(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """A model trained with action_range: paper and agent_dt: 0.001 is validated and
    benchmarked in that environment (the protocol's reward), and refused at another rate;
    before, both ignored the sidecar's env_kwargs."""
    import csv

    from hydro_env.evaluation import episode_metrics_batch
    from hydro_env.tools.hydro_bench import main as bench

    cfg = tiny_config(tmp_path, "ppo", env_kwargs={"action_range": "paper", "agent_dt": 0.001,
                                                   "w_a": 0.5})
    out = tmp_path / "run"
    meta = train("ppo", cfg, timesteps=128, seed=0, out=out,
                 options=replace(FAST, command="test", validation_train_seeds=(5000,)))
    sched = load_scheduler(out / "model.zip")
    assert sched.env_kwargs == {"observation": "instant", "action_range": "paper",
                                "agent_dt": 0.001}  # the interface, not the reward weight
    own = episode_metrics_batch(sched, "train", [5000], **sched.env_kwargs)
    assert meta["validation_result"]["total_cost"] == pytest.approx(
        float(np.mean([m["total_cost"] for m in own])), rel=1e-9)
    suite = tmp_path / "s.yaml"
    suite.write_text(yaml.safe_dump({"name": "s", "duration": 1.0,
                                     "velocity": {"kind": "constant", "value": 0.02},
                                     "load": {"steps": [[0.0, -1.0], [0.5, -0.7]], "ramp": 0.05}}))
    args = ["--policies", str(out / "model.zip"), "--suite", str(suite), "--no-figures"]
    assert bench([*args, "--out", str(tmp_path / "b100")]) == 2
    assert "--rate 1000" in capsys.readouterr().err and not (tmp_path / "b100").exists()
    assert bench([*args, "--rate", "1000", "--out", str(tmp_path / "b")]) == 0
    row = next(r for r in csv.DictReader((tmp_path / "b" / "metrics.csv").open())
               if r["policy"] == "model")
    direct = episode_metrics_batch(sched, str(suite), [0], **sched.env_kwargs)[0]
    assert float(row["total_cost"]) == pytest.approx(direct["total_cost"], rel=1e-9)


@pytest.mark.parametrize(("extra", "match"), [
    ({"use_sde": "false"}, "use_sde must be true or false"),
    ({"normalize_advantage": "no"}, "normalize_advantage must be true or false"),
    ({"env_kwargs": {"agent_dt": True}}, "agent_dt"),
    ({"env_kwargs": {"scenario": "x"}}, "--scenario"),
    ({"env_kwargs": {"impedance": "yes"}}, "impedance must be True or False"),
    ({"n_steps": 0}, "n_steps must be a whole number"),
    ({"gamma": "abc"}, "gamma must be a number"),
    ({"gamma": 1.5}, "gamma must be a number"),
    ({"policy": "CnnPolicy"}, "policy must be MlpPolicy"),
    ({"device": "cuda"}, "set by hydro-train"),
    ({"policy_kwargs": {"net_arch": [8, "x"]}}, "net_arch"),
    ({"policy_kwargs": {"activation_fn": "ReLU"}}, "activation_fn cannot be set"),
    ({"learning_rate": "lin_x"}, "lin_<number>"),
    ({"normalize": {"clip_obs": -1.0}}, "normalize.clip_obs"),
    ({"batch_size": 10_000}, "exceeds n_steps x n_envs"),
])
def test_every_hyperparameter_is_type_and_range_checked(tmp_path: Path, extra: dict,
                                                        match: str) -> None:
    """Mistyped or out-of-range hyperparameters are an error naming the key, before
    anything is built (they trained with a string read as true, or crashed)."""
    from hydro_env.agents.train import check_config

    cfg = {**TINY["ppo"], **extra}
    with pytest.raises(ValueError, match=match):
        check_config("ppo", cfg, "cfg")
    code = main(["--config", str(tiny_config(tmp_path, "ppo", **extra)), "--out",
                 str(tmp_path / "run"), "--no-progress"])
    assert code == 2 and not (tmp_path / "run").exists()


@pytest.mark.parametrize(("change", "match"), [
    ({"normalization": {"obs_mean": [0.0] * 3}}, "normalization must hold"),
    ("short_mean", r"13 finite numbers"),
    ("nan_var", r"13 finite numbers"),
    ("negative_var", "obs_var must be >= 0"),
    ({"algo": "dqn"}, "algo must be one of"),
    ({"env_kwargs": {"observation": "full"}}, "observation must be one of"),
    ({"env_kwargs": {"agent_dt": "x"}}, "agent_dt"),
    ({"residual": "no"}, "residual must be true or false"),
])
def test_a_broken_sidecar_is_refused_before_the_model_loads(tmp_path: Path, change: object,
                                                             match: str) -> None:
    import shutil

    from hydro_env.agents import shipped_model_path
    from hydro_env.agents.model_files import sidecar_path

    src = shipped_model_path("ppo")
    target = tmp_path / "m.zip"
    shutil.copyfile(src, target)
    meta = read_yaml(sidecar_path(src))
    norm = meta["normalization"]
    if change == "short_mean":
        norm["obs_mean"] = norm["obs_mean"][:3]
    elif change == "nan_var":
        norm["obs_var"][0] = float("nan")
    elif change == "negative_var":
        norm["obs_var"][0] = -1.0
    else:
        meta.update(change)  # type: ignore[arg-type]
    (tmp_path / "m.yaml").write_text(yaml.safe_dump(meta))
    with pytest.raises(ValueError, match=match):
        load_scheduler(target)


def test_a_model_zip_that_unpacks_to_too_much_is_refused_unread(tmp_path: Path) -> None:
    """A small zip whose data entry unpacks to hundreds of MB is refused from the sizes in
    its directory (it loaded for 8 s with 0.9 GB before)."""
    import zipfile

    from hydro_env.agents.model_files import ZIP_LIMITS, load_model

    bomb = tmp_path / "bomb.zip"
    with zipfile.ZipFile(bomb, "w", compression=zipfile.ZIP_DEFLATED) as z:
        z.writestr("data", b" " * (ZIP_LIMITS["data"] + 1))
    assert bomb.stat().st_size < 100_000
    with pytest.raises(ValueError, match="unpacks to"):
        load_model(bomb, "ppo")


def test_a_resume_without_its_statistics_file_takes_the_sidecars(tmp_path: Path) -> None:
    """A checkpoint whose .vecnormalize.json is gone resumes with the observation
    statistics its sidecar records, not with fresh ones."""
    from hydro_env.agents.model_files import sidecar_path
    from hydro_env.agents.train import _vecnormalize_of

    out = tmp_path / "run"
    train("ppo", tiny_config(tmp_path, "ppo"), timesteps=512, seed=0, out=out, options=FAST)
    ckpt = next((out / "checkpoints").glob("rl_model_*_steps.zip"))
    for p in ckpt.parent.glob(ckpt.stem + ".vecnormalize.*"):
        p.unlink()
    state = _vecnormalize_of(ckpt)
    side = read_yaml(sidecar_path(ckpt))["normalization"]
    assert state["obs_rms"]["mean"] == side["obs_mean"] and state["obs_rms"]["var"] == side["obs_var"]
    meta = train("ppo", tiny_config(tmp_path, "ppo"), timesteps=640, resume=ckpt,
                 out=tmp_path / "cont", options=FAST)
    assert meta["steps"] >= 640


@pytest.mark.parametrize(("changes", "says"), [
    ({"net_arch": [20000, 20000]}, "layer widths in 1..4096"),
    ({"net_arch": [4096] * 4}, "at most 16,777,216 weights"),
    ({"net_arch": [8] * 9}, "at most 8 hidden layers"),
    ({"net_arch": {"pi": [64], "vf": "x"}}, "a list of whole layer widths"),
    ({"n_critics": 10**6}, "n_critics must be a whole number in [1, 10]"),
    ({"log_std_init": 1e300}, "log_std_init must be a number"),
    ({"optimizer_kwargs": {"eps": 1}}, "policy_kwargs.optimizer_kwargs cannot be set"),
])
def test_a_model_files_policy_kwargs_keep_the_agent_configs_bounds(
        tmp_path: Path, changes: dict[str, object], says: str) -> None:
    """A model file sets its network's policy_kwargs through the agent configs' bounds table
    (hydro_env.agents.model_files.POLICY_KWARGS): a 426 KB zip asking for [20000, 20000] took
    hydro-bench to 8 GB before. Refused with one line, exit 2, before anything is built."""
    from hydro_env.agents.model_files import load_model
    from hydro_env.tools.hydro_bench import main as bench

    path = with_policy_kwargs(tmp_path, "crafted", **changes)
    with pytest.raises(ValueError, match=re.escape(says)):
        load_model(path, "ppo")
    assert bench(["--policies", str(path), "--suite", "paper", "--out", str(tmp_path / "r"),
                  "--no-figures"]) == 2
    assert not (tmp_path / "r").exists()


def test_an_agent_config_and_a_model_file_share_one_bounds_table(tmp_path: Path) -> None:
    """The same net_arch is refused in both, with the same reason."""
    from hydro_env.agents.train import check_config, load_agent_config

    cfg, where = load_agent_config("ppo", tiny_config(tmp_path, "ppo"))
    cfg["policy_kwargs"] = {"net_arch": [20000, 20000]}
    with pytest.raises(ValueError, match=re.escape("layer widths in 1..4096")):
        check_config("ppo", cfg, where)


def test_a_config_cannot_ask_for_more_memory_than_a_machine_has(tmp_path: Path) -> None:
    """n_steps: 1000000000000 passed the checks and failed with MemoryError inside training;
    now the hyperparameter's range and the rollout buffer's size (n_steps x n_envs) refuse it."""
    from hydro_env.agents.train import MAX_ROLLOUT, check_config, load_agent_config

    cfg, where = load_agent_config("ppo", tiny_config(tmp_path, "ppo"))
    with pytest.raises(ValueError, match=re.escape("n_steps must be a whole number in [1, 1048576]")):
        check_config("ppo", {**cfg, "n_steps": 10**12}, where)
    with pytest.raises(ValueError, match=f"exceeds {MAX_ROLLOUT:,}"):
        check_config("ppo", {**cfg, "n_steps": 2**20, "n_envs": 64}, where)


def test_hydro_train_names_where_a_write_without_a_file_name_failed(
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    """ENOSPC from a write names no file; hydro-train's one line names the run's folder."""
    import errno

    from hydro_env.agents import train as train_module

    def full(*args: object, **kwargs: object) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(train_module, "train", full)
    assert main(["--algo", "ppo", "--out", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err.strip()
    assert err == f"hydro-train: No space left on device (writing into {tmp_path / 'run'})"
