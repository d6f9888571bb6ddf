"""A non-editable install, used from outside the repository, ships the configs."""

from __future__ import annotations

import os
import subprocess
import sys
import sysconfig
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent

CHECK = """
import sys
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
print("ok", len(names), hydro_env.config_dir())
"""


def test_wheel_install_outside_the_repo(tmp_path: Path) -> None:
    wheels = tmp_path / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(wheels), str(REPO)], check=True, timeout=600)
    wheel = next(wheels.glob("hydro_impedance-*.whl"))
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    py = venv / "bin" / "python"
    site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "-q",
                    "--target", site, str(wheel)], check=True, timeout=600)
    # the dependencies come from this environment's site-packages, added as a plain path
    # (a .pth line of a directory: its own .pth files, e.g. the editable install, are not run)
    Path(site, "deps.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    out = subprocess.run([str(py), "-c", CHECK, str(REPO)], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.startswith("ok 6")
