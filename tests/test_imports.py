"""The packages' import graph: the runtime, the baselines, the agents and the tools are layers.

Every import counts, those inside functions included: a lazy import is a cycle all the
same (it only fails later). The runtime (``hydro_env``: what ``gym.make`` needs) imports
none of the others. The tools' shared modules (output folders, protocol and suites,
statistics, plotting, the executor: :data:`TOOL_BASE`) import only the runtime, so that
the baselines and agents commands can use them; the baselines import those two, the
agents those three, and the tool commands any.
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: source folder -> its package layer, lowest first
LAYERS = {"hydro_env": 0, "tool_base": 1, "baselines": 2, "agents": 3, "hydro_tools": 4}
#: the modules of the tools' folder that form the layer below the baselines
TOOL_BASE = ("executor", "outdir", "plotting", "protocol", "stats")
#: the installed name of each satellite folder (pyproject.toml's package-dir)
INSTALLED = {"baselines": "baselines", "agents": "agents", "tools": "hydro_tools"}


def layer_of(module: str) -> str | None:
    """The source folder of an absolute module name of the project (None: not ours)."""
    parts = module.split(".")
    if parts[0] != "hydro_env":
        return None
    if len(parts) > 2 and parts[1] == "tools" and parts[2] in TOOL_BASE:
        return "tool_base"
    if len(parts) > 1 and parts[1] in INSTALLED:
        return INSTALLED[parts[1]]
    return "hydro_env"


def layer_of_file(path: Path) -> str:
    """The layer of a source file of the project."""
    folder = path.relative_to(ROOT).parts[0]
    if folder == "hydro_tools" and path.stem in TOOL_BASE:
        return "tool_base"
    return folder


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
    for folder in ("hydro_env", "baselines", "agents", "hydro_tools"):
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
                 "from hydro_env.tools.outdir import OneLineParser\n")
    found = {layer_of(m) for _, m in imports(f)}
    assert found == {"agents", "hydro_tools", "baselines", "hydro_env", "tool_base"}


def test_the_runtime_holds_no_tool_module() -> None:
    """The tools' shared modules live in the tools' folder only (no copy left behind)."""
    assert [m for m in TOOL_BASE if (ROOT / "hydro_env" / f"{m}.py").exists()] == []
    assert all((ROOT / "hydro_tools" / f"{m}.py").exists() for m in TOOL_BASE)
