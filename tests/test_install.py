"""A non-editable install, used from outside the repository: configs, models, CLIs, namespace."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parent.parent

CHECK = """
import importlib.util, sys
import gymnasium as gym
import hydro_env
repo = sys.argv[1]
assert not hydro_env.__file__.startswith(repo), hydro_env.__file__
assert not str(hydro_env.config_dir()).startswith(repo), hydro_env.config_dir()
names = hydro_env.builtin_scenarios()
assert {"train", "paper_fig7", "paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14"} <= set(names)
for name in names:
    env = gym.make("HydroImpedance-v1", scenario=name)
    env.reset(seed=0)
    env.step(env.action_space.sample())
# the repository's folders live under the hydro_env namespace, nothing generic at the top
for top in ("agents", "baselines", "hydro_tools"):
    assert importlib.util.find_spec(top) is None, top
import hydro_env.agents, hydro_env.baselines, hydro_env.tools.hydro_bench
for mod in (hydro_env.agents, hydro_env.baselines, hydro_env.tools.hydro_bench):
    assert not mod.__file__.startswith(repo), mod.__file__
assert (hydro_env.config_dir() / "agents" / "ppo.yaml").is_file()
from hydro_env.agents.shipped import models_dir
assert not str(models_dir()).startswith(repo), models_dir()
assert (models_dir() / "ppo_scheduler.vecnormalize.pkl").is_file()  # SB3's format
from hydro_env.agents.zoo import ZOO_ALGOS, zoo_path
assert all(zoo_path(a).is_file() for a in ZOO_ALGOS)  # rl-zoo3's files ship too
# the documented loader of the shipped scheduler
import numpy as np
from hydro_env.agents import load_shipped
env = gym.make("HydroImpedance-v1", scenario="paper_fig11")
obs, _ = env.reset(seed=0)
policy = load_shipped("ppo")
for _ in range(20):
    action, _ = policy.predict(obs, deterministic=True)
    obs, reward, terminated, truncated, info = env.step(action)
assert np.all(np.abs(action) <= 1) and np.isfinite(reward)
print("ok", len(names), hydro_env.config_dir())
"""

# a console script as pip would run it: the entry point the wheel declares
SCRIPT = """
import sys
from importlib.metadata import entry_points
name = sys.argv[1]
(ep,) = [e for e in entry_points(group="console_scripts") if e.name == name]
sys.argv = [name, *sys.argv[2:]]
sys.exit(ep.load()())
"""


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict[str, str]]:
    """A venv holding only the wheel (dependencies added as a plain path), and a work folder."""
    tmp = tmp_path_factory.mktemp("install")
    wheels = tmp / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(wheels), str(REPO)], check=True, timeout=600)
    wheel = next(wheels.glob("hydro_impedance-*.whl"))
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    py = venv / "bin" / "python"
    site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "-q",
                    "--target", site, str(wheel)], check=True, timeout=600)
    # the dependencies come from this environment's site-packages, added as a plain path
    # (a .pth line of a directory: its own .pth files, e.g. the editable install, are not run)
    Path(site, "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    installed_tops = {p.name for p in Path(site).iterdir()}
    assert not installed_tops & {"agents", "baselines", "hydro_tools"}, installed_tops
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    work = tmp / "work"
    work.mkdir()
    return py, work, env


def test_wheel_install_outside_the_repo(installed: tuple[Path, Path, dict[str, str]]) -> None:
    py, work, env = installed
    out = subprocess.run([str(py), "-c", CHECK, str(REPO)], cwd=work, env=env,
                         capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.startswith("ok 6")


def test_installed_hydro_train_runs_its_default_config(
        installed: tuple[Path, Path, dict[str, str]]) -> None:
    """No --config: the agent config ships with the package."""
    py, work, env = installed
    out = subprocess.run([str(py), "-c", SCRIPT, "hydro-train", "--timesteps", "2048",
                          "--n-envs", "2", "--eval-freq", "1000000", "--validation-draws", "8",
                          "--out", "run", "--no-progress"],
                         cwd=work, env=env, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, (out.stdout[-2000:], out.stderr[-3000:])
    side = (work / "run" / "model.yaml").read_text()
    assert "n_timesteps: 4000000" in side  # the shipped configs/agents/ppo.yaml
    assert (work / "run" / "model.vecnormalize.pkl").is_file()
    assert "train_seeds:\n  - 5000" in side  # the first 8 validation draws


def test_installed_hydro_bench_runs_the_shipped_scheduler_by_alias(
        installed: tuple[Path, Path, dict[str, str]]) -> None:
    py, work, env = installed
    scen = work / "fig11.yaml"
    scen.write_text((REPO / "configs" / "scenarios" / "paper_fig11.yaml").read_text())
    out = subprocess.run([str(py), "-c", SCRIPT, "hydro-bench", "--policies",
                          "fuzzy,best_fixed,ppo", "--suite", str(scen), "--out", "bench",
                          "--no-figures"],
                         cwd=work, env=env, capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, (out.stdout[-2000:], out.stderr[-3000:])
    summary = (work / "bench" / "summary.csv").read_text()
    for name in ("fuzzy", "best_fixed", "ppo", "oracle_const"):
        assert f"\n{name}," in summary, summary


def test_installed_hydro_export_writes_the_shipped_scheduler(
        installed: tuple[Path, Path, dict[str, str]]) -> None:
    pytest.importorskip("onnx", reason="the export extra: pip install -e '.[export]'")
    py, work, env = installed
    out = subprocess.run([str(py), "-c", SCRIPT, "hydro-export", "ppo", "--out", "ppo.onnx"],
                         cwd=work, env=env, capture_output=True, text=True, timeout=600)
    assert out.returncode == 0, (out.stdout[-2000:], out.stderr[-3000:])
    assert (work / "ppo.onnx").stat().st_size > 10_000
