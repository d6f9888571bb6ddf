"""A non-editable install, used from outside the repository: configs, models, CLIs, namespace,
and docs/integrations.md's "Use with" blocks, with exactly the distributions ``pip install
hydro-impedance[clients]`` brings (no ``[dev]``)."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from importlib import metadata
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
    env = gym.make("HydroImpedance-v2", scenario=name)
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
# the model normalizes its own input: no VecNormalize file to apply a second time
assert not list(models_dir().glob("*.pkl")), list(models_dir().glob("*"))
from hydro_env.agents.zoo import ZOO_ALGOS, zoo_path
assert all(zoo_path(a).is_file() for a in ZOO_ALGOS)  # rl-zoo3's files ship too
# the documented loader of the shipped scheduler
import numpy as np
from hydro_env.agents import load_shipped
env = gym.make("HydroImpedance-v2", scenario="paper_fig11")
obs, _ = env.reset(seed=0)
policy = load_shipped("ppo")
for _ in range(20):
    action, _ = policy.predict(obs, deterministic=True)
    obs, reward, terminated, truncated, info = env.step(action)
assert np.all(np.abs(action) <= 1) and np.isfinite(reward)
# the conditioned scheduler, held at a preference, on the same plain observation
force_first = load_shipped("ppo_preference", preference=0.9)
assert np.all(np.abs(force_first.predict(obs)[0]) <= 1)
# plain SB3 loading of the installed zip acts the same on the raw observation
from stable_baselines3 import PPO
plain = PPO.load(str(models_dir() / "ppo_scheduler.zip"), device="cpu")
assert np.array_equal(plain.predict(obs, deterministic=True)[0], policy.predict(obs)[0])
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


#: the extras a user installs (docs/integrations.md)
USER_EXTRAS = frozenset({"clients"})


def wheel_requirements(wheel: Path) -> list[str]:
    """The ``Requires-Dist`` lines of a wheel's METADATA."""
    with zipfile.ZipFile(wheel) as z:
        name = next(n for n in z.namelist() if n.endswith(".dist-info/METADATA"))
        text = z.read(name).decode()
    return [ln.split(":", 1)[1].strip() for ln in text.splitlines()
            if ln.startswith("Requires-Dist:")]


def requirement_closure(requirements: list[str], extras: frozenset[str],
                        own: str = "hydro-impedance") -> dict[str, frozenset[str]]:
    """The distributions pip would install for ``own[extras]`` (name -> extras asked of
    it), resolved against this environment's installed versions: every requirement whose
    marker holds, followed through each installed distribution's own requirements."""
    from packaging.requirements import Requirement
    from packaging.utils import canonicalize_name

    def holds(req: Requirement, asked: frozenset[str]) -> bool:
        return req.marker is None or any(req.marker.evaluate({"extra": e})
                                         for e in asked | {""})

    reqs = [Requirement(r) for r in requirements]
    while True:  # the project's own extras may name others (clients = export, zoo, ...)
        more = frozenset(e for r in reqs if canonicalize_name(r.name) == own and holds(r, extras)
                         for e in r.extras) | extras
        if more == extras:
            break
        extras = more
    todo = [(r.name, frozenset(r.extras)) for r in reqs
            if canonicalize_name(r.name) != own and holds(r, extras)]
    seen: dict[str, frozenset[str]] = {}
    while todo:
        name, asked = todo.pop()
        key = str(canonicalize_name(name))
        if key in seen and asked <= seen[key]:
            continue
        seen[key] = seen.get(key, frozenset()) | asked
        for text in metadata.distribution(name).requires or []:
            r = Requirement(text)
            if holds(r, seen[key]):
                todo.append((r.name, frozenset(r.extras)))
    return seen


def link_distributions(names: list[str], site: Path) -> None:
    """Each installed distribution's files (its RECORD), linked into ``site``."""
    for name in names:
        dist = metadata.distribution(name)
        for f in dist.files or []:
            if str(f).startswith(".."):  # scripts outside site-packages
                continue
            src, dst = Path(str(dist.locate_file(f))), site / str(f)
            if src.is_file() and not dst.exists():
                dst.parent.mkdir(parents=True, exist_ok=True)
                dst.symlink_to(src)


def source_tree(dst: Path) -> Path:
    """The repository's files as a clean clone has them (git's tracked files, or without
    git everything but the build output): a wheel built in the checkout itself would
    also pack what a stale ``build/`` kept of files deleted since."""
    import shutil

    try:
        files = subprocess.run(["git", "-C", str(REPO), "ls-files", "-z", "--cached", "--others",
                                "--exclude-standard"], capture_output=True, check=True,
                               timeout=60).stdout.decode().split("\0")
    except (OSError, subprocess.CalledProcessError):
        shutil.copytree(REPO, dst, ignore=shutil.ignore_patterns(
            ".git", ".venv", "build", "dist", "*.egg-info", "__pycache__", "runs", "results"))
        return dst
    for name in filter(None, files):
        if (REPO / name).is_file():
            (dst / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / name, dst / name)
    return dst


def install_wheel(tmp: Path, extras: frozenset[str]) -> tuple[Path, Path, dict[str, str]]:
    """A venv in ``tmp`` holding the wheel and exactly the distributions ``extras`` bring
    (this environment's files, linked), and a work folder outside the repository."""
    wheels = tmp / "wheels"
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation",
                    "-q", "-w", str(wheels), str(source_tree(tmp / "src"))], check=True,
                   timeout=600)
    wheel = next(wheels.glob("hydro_impedance-*.whl"))
    venv = tmp / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    py = venv / "bin" / "python"
    site = subprocess.run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                          capture_output=True, text=True, check=True).stdout.strip()
    subprocess.run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "-q",
                    "--target", site, str(wheel)], check=True, timeout=600)
    deps = requirement_closure(wheel_requirements(wheel), extras)
    assert "ray" not in deps and "pytest" not in deps, sorted(deps)  # nothing of [dev]
    link_distributions(sorted(deps), Path(site))
    installed_tops = {p.name for p in Path(site).iterdir()}
    assert not installed_tops & {"agents", "baselines", "hydro_tools"}, installed_tops
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PATH"] = f"{venv / 'bin'}{os.pathsep}{env['PATH']}"  # its python first, as activated
    work = tmp / "work"
    work.mkdir()
    return py, work, env


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, dict[str, str]]:
    """The wheel with its ``[clients]`` install (:func:`install_wheel`)."""
    return install_wheel(tmp_path_factory.mktemp("install"), USER_EXTRAS)


BASE_CHECK = """
import importlib.util, sys
import numpy as np
import gymnasium as gym
import hydro_env
for name in ("torch", "stable_baselines3", "skfuzzy", "scipy"):
    assert importlib.util.find_spec(name) is None, name  # not in the base install
gym.make("HydroImpedance-v2").reset(seed=0)
gym.make("HydroImpedance-v1").reset(seed=0)
from hydro_env.baselines import FuzzyScheduler, load_best_fixed
from hydro_env.evaluation import episode_metrics_batch
for policy in (FuzzyScheduler(), load_best_fixed()):
    (m,) = episode_metrics_batch(policy, "paper_fig11", [0])
    assert np.isfinite(m["total_cost"])
# the learners' Python names say which extra to install
for get in (lambda: hydro_env.make_sb3_vec_env, lambda: __import__("hydro_env.agents").agents.load_shipped):
    try:
        get()
        raise AssertionError("a learner's name resolved without the agents extra")
    except ImportError as exc:
        assert "pip install 'hydro-impedance[agents]'" in str(exc), exc
print("ok")
"""


def test_the_base_install_runs_the_env_and_the_baselines_without_torch(
        tmp_path_factory: pytest.TempPathFactory) -> None:
    """``pip install hydro-impedance`` (no extra): gym.make and the fuzzy and stored
    baselines work, and torch, SB3, scikit-fuzzy and scipy are not installed; a
    learner's command says which extra to install, in one line."""
    py, work, env = install_wheel(tmp_path_factory.mktemp("base"), frozenset())
    out = subprocess.run([str(py), "-c", BASE_CHECK], cwd=work, env=env, capture_output=True,
                         text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.strip().endswith("ok")
    for name in ("hydro-train", "hydro-export"):
        out = subprocess.run([str(py), "-c", SCRIPT, name, "--help"], cwd=work, env=env,
                             capture_output=True, text=True, timeout=300)
        assert out.returncode == 2, (name, out.stdout[-500:], out.stderr[-2000:])
        assert "pip install 'hydro-impedance[agents]'" in out.stderr and "Traceback" not in out.stderr
    out = subprocess.run([str(py), "-c", SCRIPT, "hydro-bench", "--policies", "fuzzy,ppo", "--out",
                          str(work / "b")], cwd=work, env=env, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 2 and "Traceback" not in out.stderr, out.stderr[-2000:]
    assert "pip install 'hydro-impedance[agents]'" in out.stderr and not (work / "b").exists()


def test_the_closure_follows_extras_and_markers() -> None:
    """The resolver of the test itself: the project's own extras expand, markers hold."""
    deps = requirement_closure(["numpy>=1", "pytest; extra == 'dev'",
                                "hydro-impedance[video]; extra == 'clients'",
                                "moviepy>=1.0; extra == 'video'"], frozenset({"clients"}))
    assert "numpy" in deps and "moviepy" in deps and "pytest" not in deps


def test_wheel_install_outside_the_repo(installed: tuple[Path, Path, dict[str, str]]) -> None:
    py, work, env = installed
    out = subprocess.run([str(py), "-c", CHECK, str(REPO)], cwd=work, env=env,
                         capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, out.stderr[-3000:]
    assert out.stdout.startswith("ok 6")


@pytest.mark.slow  # 42 s; the repository's own hydro-train tests run in the default run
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
    assert (work / "run" / "model.vecnormalize.json").is_file()  # what --resume reads
    assert not list((work / "run").glob("*.pkl"))  # the model normalizes its own input
    assert "train_seeds:\n  - 5000" in side  # the first 8 validation draws


@pytest.mark.slow  # 37 s; test_wheel_install_outside_the_repo runs the installed package by default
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


#: what each "Use with" block (docs/integrations.md) must leave behind, run after it in the same process
USE_WITH_CHECKS = {
    "sb3": "import numpy as np\nassert model.num_timesteps >= 2000 and np.isfinite(mean)\n",
    "torchrl": "assert tuple(rollout.batch_size) == (8, 1000)\n",
    "cleanrl": "import numpy as np\nassert len(returns) >= 8 and np.all(np.isfinite(returns))\n",
    "mo": "assert vector_reward.shape == (2,) and np.isfinite(reward)\n",
    "morl": "assert agent.global_step == 300 and vec_return.shape == (2,)\n"
            "assert np.all(disc_return <= 0) and np.all(disc_return >= reference_point(gamma))\n",
}


#: the blocks of the clients that take longest (rl-zoo3 trains and replays, MORL-Baselines and
#: torchrl import their stacks) in the slow run only; test_clients runs each client in the
#: repository's environment in the default run
@pytest.mark.parametrize("name", ["sb3", pytest.param("zoo", marks=pytest.mark.slow),
                                  pytest.param("torchrl", marks=pytest.mark.slow), "cleanrl", "mo",
                                  pytest.param("morl", marks=pytest.mark.slow)])
def test_readme_use_with_block_runs_in_the_clients_install(
        installed: tuple[Path, Path, dict[str, str]], name: str, tmp_path: Path) -> None:
    """Every "Use with" block of docs/integrations.md, as written, in the venv of the wheel and
    exactly ``[clients]``: a dependency that only ``[dev]`` brings fails here."""
    from test_readme import use_with_blocks

    py, _, env = installed
    lang, code = use_with_blocks()[name]
    env = {**env, "MPLBACKEND": "Agg"}
    if lang == "python":
        out = subprocess.run([str(py), "-c", code + USE_WITH_CHECKS[name]], cwd=tmp_path, env=env,
                             capture_output=True, text=True, timeout=900)
        assert out.returncode == 0, (out.stdout[-2000:], out.stderr[-3000:])
        return
    assert (name, lang) == ("zoo", "bash")
    out = subprocess.run(["bash", "-euo", "pipefail", "-c", code], cwd=tmp_path, env=env,
                         capture_output=True, text=True, timeout=900)
    assert out.returncode == 0, (out.stdout[-2000:], out.stderr[-3000:])
    run = tmp_path / "logs" / "ppo" / "HydroImpedance-v2_1"  # rl-zoo3's own layout
    assert (run / "HydroImpedance-v2.zip").is_file()
    assert (run / "HydroImpedance-v2" / "vecnormalize.pkl").is_file()
    assert "ep_rew_mean" in out.stdout  # the training's episodes end, and SB3 logs them
    assert "Loading running average" in out.stdout and "Episode Reward" in out.stdout
