"""The packages' import graph: each source folder is one layer, and imports go down only.

Every import counts, those inside functions included: a lazy import is a cycle all the
same (it only fails later). The runtime (``hydro_env``: what ``gym.make`` needs) imports
none of the others; the shared benchmark library (``benchmark/``: suites, output folders,
statistics, plots, the executor) the runtime only; the baselines those two; the agents
those three; the commands (``hydro_tools/``) any. The folder alone says a module's layer.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: source folder -> its package layer, lowest first
LAYERS = {"hydro_env": 0, "benchmark": 1, "baselines": 2, "agents": 3, "hydro_tools": 4}
#: the installed name of each satellite folder (pyproject.toml's package-dir)
INSTALLED = {"benchmark": "benchmark", "baselines": "baselines", "agents": "agents",
             "tools": "hydro_tools"}


def layer_of(module: str) -> str | None:
    """The source folder of an absolute module name of the project (None: not ours)."""
    parts = module.split(".")
    if parts[0] != "hydro_env":
        return None
    if len(parts) > 1 and parts[1] in INSTALLED:
        return INSTALLED[parts[1]]
    return "hydro_env"


def layer_of_file(path: Path) -> str:
    """The layer of a source file of the project: its folder."""
    return path.relative_to(ROOT).parts[0]


def imports(path: Path) -> list[tuple[int, str]]:
    """(line, absolute module) of every project import in ``path``, at any depth."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.lineno, node.module))
            if node.module == "hydro_env":  # ``from hydro_env import agents``
                out += [(node.lineno, f"hydro_env.{a.name}") for a in node.names]
    return out


def test_every_import_goes_down_the_layers() -> None:
    upward = []
    for folder in LAYERS:
        for path in sorted((ROOT / folder).rglob("*.py")):
            layer = layer_of_file(path)
            for line, module in imports(path):
                target = layer_of(module)
                if target is not None and target != layer and LAYERS[target] >= LAYERS[layer]:
                    upward.append(f"{path.relative_to(ROOT)}:{line} imports {module}")
    assert upward == [], "imports against the layers:\n" + "\n".join(upward)


def test_the_walk_sees_lazy_and_package_imports(tmp_path: Path) -> None:
    """The checker itself: imports inside functions and ``from hydro_env import x``."""
    f = tmp_path / "m.py"
    f.write_text("def f():\n    from hydro_env.agents import load_shipped\n"
                 "from hydro_env import tools\nimport hydro_env.baselines.grid\n"
                 "from hydro_env.benchmark.outdir import OneLineParser\n")
    found = {layer_of(m) for _, m in imports(f)}
    assert found == {"agents", "hydro_tools", "baselines", "hydro_env", "benchmark"}


def test_no_module_name_is_in_two_folders() -> None:
    """One file per name: a module's name says which it is, whatever its folder."""
    seen: dict[str, list[str]] = {}
    for folder in LAYERS:
        for path in (ROOT / folder).glob("*.py"):
            if path.stem != "__init__":
                seen.setdefault(path.stem, []).append(folder)
    assert {k: v for k, v in seen.items() if len(v) > 1} == {}


def test_gym_make_imports_no_reference_twin() -> None:
    """The plain-Python twins (``hydro_env.reference``) are for the tests: making, resetting
    and stepping the environment, and the vector env, import none of them."""
    import subprocess
    import sys

    code = ("import sys, gymnasium as gym, hydro_env\n"
            "env = gym.make('HydroImpedance-v2'); env.reset(seed=0); env.step(env.action_space.sample())\n"
            "v = hydro_env.HydroImpedanceVectorEnv(num_envs=2); v.reset(seed=0)\n"
            "print(sorted(m for m in sys.modules if m.startswith('hydro_env.reference')))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600,
                         check=True)
    assert out.stdout.strip() == "[]", out.stdout


def _functions() -> list[tuple[Path, ast.FunctionDef | ast.AsyncFunctionDef]]:
    out = []
    for folder in LAYERS:
        for path in sorted((ROOT / folder).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text())):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    out.append((path, node))
    return out


def test_functions_stay_short_and_signatures_narrow() -> None:
    """No function over 80 lines outside the compiled kernel (``hydro_env/_kernel.py``, whose
    loops numba wants whole), and no signature over 10 parameters anywhere (``self`` and
    ``cls`` not counted): a run with many settings takes a settings dataclass."""
    long, wide = [], []
    for path, fn in _functions():
        where = f"{path.relative_to(ROOT)}:{fn.lineno} {fn.name}"
        a = fn.args
        params = [*a.posonlyargs, *a.args, *a.kwonlyargs, *filter(None, (a.vararg, a.kwarg))]
        if params and params[0].arg in ("self", "cls"):
            params = params[1:]
        if len(params) > 10:
            wide.append(f"{where} ({len(params)} parameters)")
        if path.name != "_kernel.py" and fn.end_lineno is not None \
                and fn.end_lineno - fn.lineno + 1 > 80:
            long.append(f"{where} ({fn.end_lineno - fn.lineno + 1} lines)")
    assert not wide, wide
    assert not long, long
