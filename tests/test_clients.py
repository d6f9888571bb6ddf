"""Third-party clients: rl-zoo3, torchrl, ONNX export, video.

Each test needs its optional extra (``pip install -e ".[clients]"``, which ``make test``
installs) and is skipped, saying which, without it.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest

import hydro_env  # noqa: F401
from hydro_env.agents import load_shipped, shipped_model_path

ROOT = Path(__file__).resolve().parent.parent


def _run(args: list[str], cwd: Path, timeout: int = 600) -> str:
    out = subprocess.run([sys.executable, *args], cwd=cwd, capture_output=True, text=True,
                         timeout=timeout, env={**os.environ, "MPLBACKEND": "Agg"})
    assert out.returncode == 0, (out.stdout[-2000:], out.stderr[-3000:])
    return out.stdout


def test_zoo_files_are_the_agent_configs_in_rl_zoo3_format() -> None:
    """configs/zoo/*.yml are generated from configs/agents/*.yaml: one source of truth."""
    import yaml

    from hydro_env.agents.zoo import ENV_ID, ZOO_ALGOS, zoo_path, zoo_text
    from hydro_env.tools.zoo_files import main

    for algo in ZOO_ALGOS:
        assert zoo_path(algo).read_text() == zoo_text(algo), f"{algo}: run --write"
        hyper = yaml.safe_load(zoo_path(algo).read_text())
        assert list(hyper) == [ENV_ID]  # rl-zoo3 looks the env id up as the top key
        assert "eval_freq" not in hyper[ENV_ID]
    assert yaml.safe_load(zoo_path("td3").read_text())[ENV_ID]["noise_type"] == "normal"
    assert main(["--check"]) == 0


@pytest.mark.parametrize("alias", ["ppo", pytest.param("mpc_imitation", marks=pytest.mark.slow)])
def test_rl_zoo3_enjoy_replays_the_shipped_scheduler_exactly(tmp_path: Path, alias: str) -> None:
    """The zoo's replay of a shipped model earns what load_shipped earns on the same seed, in
    the interface it was trained with (mpc_imitation: the preference drawn per episode)."""
    pytest.importorskip("rl_zoo3", reason="the zoo extra: pip install -e '.[zoo]'")
    from hydro_env.agents.model_files import sidecar_path, trained_env_kwargs
    from hydro_env.yaml_files import read_yaml

    _run(["-m", "hydro_env.tools.zoo_files", "--layout", "ship", "--model", alias], tmp_path)
    out = _run(["-m", "rl_zoo3.enjoy", "--algo", "ppo", "--env", "HydroImpedance-v2",
                "--gym-packages", "hydro_env", "-f", "ship", "--exp-id", "1", "-n", "1000",
                "--no-render", "--deterministic", "--seed", "7"], tmp_path)
    assert "Loading running average" not in out  # the policy normalizes, not a VecNormalize
    zoo_return = float(re.search(r"Episode Reward: (-?[\d.]+)", out).group(1))
    kwargs = trained_env_kwargs(read_yaml(sidecar_path(shipped_model_path(alias))))
    env = gym.make("HydroImpedance-v2", **kwargs)
    obs, _ = env.reset(seed=7)
    policy, total = load_shipped(alias), 0.0
    for _ in range(1000):
        obs, reward, terminated, truncated, _ = env.step(policy.predict(obs)[0])
        total += float(reward)
        if terminated or truncated:
            break
    assert zoo_return == pytest.approx(total, abs=0.01)  # the zoo prints two decimals


def test_torchrl_check_env_specs_over_the_native_vector_env() -> None:
    pytest.importorskip("torchrl", reason="the torchrl extra: pip install -e '.[torchrl]'")
    from gymnasium.vector import AutoresetMode
    from torchrl.envs import GymWrapper
    from torchrl.envs.utils import check_env_specs

    n = 4
    venv = gym.make_vec("HydroImpedance-v2", num_envs=n, vectorization_mode="vector_entry_point",
                        autoreset_mode=AutoresetMode.SAME_STEP)
    env = GymWrapper(venv)
    assert tuple(env.batch_size) == (n,)
    check_env_specs(env)
    env.set_seed(0)
    td = env.rollout(1100, break_when_any_done=False)  # the train episodes end at step 1000
    assert td.batch_size == (n, 1100)
    done = td["next", "done"].squeeze(-1).numpy()
    assert done.any(axis=1).all()  # every env ended an episode (truncated at 1000 at the latest)
    assert not done[:, -50:].all(axis=1).any()  # and went on stepping in its next one
    assert np.isfinite(td["next", "reward"].numpy()).all()
    assert np.all(np.abs(td["next", "observation"].numpy()) <= 10.0)
    env.close()


def test_onnx_export_equals_sb3_to_1e5_over_ten_thousand_observations(tmp_path: Path) -> None:
    pytest.importorskip("onnxruntime", reason="the export extra: pip install -e '.[export]'")
    pytest.importorskip("onnx", reason="the export extra: pip install -e '.[export]'")
    from hydro_env.agents.export import main, max_action_difference

    out = tmp_path / "ppo.onnx"
    assert main(["ppo", "--out", str(out)]) == 0
    diff = max_action_difference(out, "ppo", n=10_000)
    print(f"max |action difference| over 10000 observations: {diff:.2e}")
    assert diff <= 1e-5
    assert main(["ppo", "--out", str(out)]) == 2  # exists: refused without --overwrite
    assert main(["nope", "--out", str(tmp_path / "x.onnx")]) == 2
    assert not (tmp_path / "x.onnx").exists()


def test_onnx_export_of_the_conditioned_schedulers(tmp_path: Path) -> None:
    """The shipped conditioned schedulers export too: the graph takes the 14-entry
    observation, the preference last, and acts as the scheduler to 1e-5."""
    pytest.importorskip("onnxruntime", reason="the export extra: pip install -e '.[export]'")
    pytest.importorskip("onnx", reason="the export extra: pip install -e '.[export]'")
    from hydro_env.agents.export import main, max_action_difference

    for alias in ("ppo_preference", "mpc_imitation"):
        out = tmp_path / f"{alias}.onnx"
        assert main([alias, "--out", str(out)]) == 0
        assert max_action_difference(out, alias, n=4000) <= 1e-5


def test_onnx_export_refuses_a_residual_scheduler() -> None:
    pytest.importorskip("onnx", reason="the export extra: pip install -e '.[export]'")
    from hydro_env.agents.export import _torch_module

    policy = load_shipped("ppo")
    policy.residual = True
    with pytest.raises(ValueError, match="residual"):
        _torch_module(policy)


def test_record_video_of_a_1000_step_episode(tmp_path: Path) -> None:
    pytest.importorskip("moviepy", reason="the video extra: pip install -e '.[video]'")
    from gymnasium.wrappers import RecordVideo

    env = RecordVideo(gym.make("HydroImpedance-v2", render_mode="rgb_array"), str(tmp_path / "v"),
                      episode_trigger=lambda _: True, disable_logger=True)
    assert env.metadata["render_fps"] == 100  # played at the agent rate
    policy = load_shipped("ppo")
    t0 = time.perf_counter()
    obs, _ = env.reset(seed=0)
    steps = 0
    while True:
        obs, _, terminated, truncated, _ = env.step(policy.predict(obs)[0])
        steps += 1
        if terminated or truncated:
            break
    env.close()
    wall = time.perf_counter() - t0
    print(f"RecordVideo: {steps} steps in {wall:.2f} s, {(steps + 1) / wall:.0f} frames/s")
    assert steps == 1000
    (video,) = (tmp_path / "v").glob("*.mp4")
    assert video.stat().st_size > 10_000


def test_record_tool_writes_one_policy_and_refuses_the_rest(tmp_path: Path) -> None:
    pytest.importorskip("moviepy", reason="the video extra: pip install -e '.[video]'")
    from hydro_env.tools.record import main

    scen = tmp_path / "short.yaml"
    scen.write_text((ROOT / "configs" / "scenarios" / "paper_fig7.yaml").read_text()
                    .replace("duration: 20.0", "duration: 2.0"))
    assert main(["--policy", "fixed:1000,8e5", "--scenario", str(scen),
                 "--out", str(tmp_path / "a.mp4")]) == 0
    assert (tmp_path / "a.mp4").stat().st_size > 1000
    for bad in ("ppo,fuzzy", "oracle_const", "nope"):
        assert main(["--policy", bad, "--scenario", str(scen),
                     "--out", str(tmp_path / "b.mp4")]) == 2, bad
    assert not (tmp_path / "b.mp4").exists()


def test_hydro_export_checks_every_input_before_writing(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]) -> None:
    """A missing sidecar, a weights file torch refuses, a bad opset, a missing folder or a
    folder as --out: one line, exit 2, nothing written (no .onnx.tmp left)."""
    pytest.importorskip("onnx", reason="the export extra: pip install -e '.[export]'")
    import shutil
    import zipfile

    from hydro_env.agents.export import main
    from hydro_env.agents.model_files import sidecar_path

    src = shipped_model_path("ppo")
    lonely = tmp_path / "lonely.zip"
    shutil.copyfile(src, lonely)  # no sidecar beside it
    evil = tmp_path / "evil.zip"
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(evil, "w") as zout:
        for item in zin.infolist():  # policy.pth replaced by bytes torch cannot read
            zout.writestr(item, b"not a torch file" if item.filename == "policy.pth"
                          else zin.read(item.filename))
    shutil.copyfile(sidecar_path(src), tmp_path / "evil.yaml")
    (tmp_path / "folder").mkdir()
    cases = [(["ppo", "--out", str(tmp_path / "x.onnx"), "--opset", "99"], "--opset"),
             (["ppo", "--out", str(tmp_path / "no" / "x.onnx")], "does not exist"),
             (["ppo", "--out", str(tmp_path / "folder")], "is a folder"),
             ([str(lonely), "--out", str(tmp_path / "x.onnx")], "sidecar"),
             ([str(evil), "--out", str(tmp_path / "x.onnx")], "cannot load it"),
             (["ppo", "--out", str(tmp_path / "x.onnx"), "--bogus"], "unrecognized")]
    before = sorted(tmp_path.rglob("*"))
    for argv, message in cases:
        with pytest.raises(SystemExit) if "--bogus" in argv else _no_exit():
            code = main(argv)
            assert code == 2, argv
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and message in err, (argv, err)
        assert sorted(tmp_path.rglob("*")) == before, argv


def _no_exit():  # noqa: ANN202 - a do-nothing context for the cases that return
    import contextlib

    return contextlib.nullcontext()
