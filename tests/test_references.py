"""Every ``hydro_env.<name>`` that the code's docstrings and the docs cite exists."""

from __future__ import annotations

import importlib
import re
from pathlib import Path

import tomllib

ROOT = Path(__file__).resolve().parents[1]
#: the docs, but the list of changes (which names the old, removed names on purpose)
DOCS = [p for p in sorted((ROOT / "docs").glob("*.md")) if p.name != "changes.md"]
#: a dotted name of the project, not inside a longer dotted name
NAME = re.compile(r"(?<![\w.])(hydro_env(?:\.[A-Za-z_][A-Za-z0-9_]*)+)")


def data_packages() -> set[str]:
    """The installed packages that hold only data (configs, models): pyproject's package-dir
    entries whose folder has no ``__init__.py``."""
    setup = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]
    return {name for name, folder in setup["package-dir"].items()
            if not (ROOT / folder / "__init__.py").exists()}


def resolves(name: str) -> bool:
    """Whether ``name`` is a module, or an attribute chain under the longest module prefix."""
    parts = name.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for part in parts[i:]:
                obj = getattr(obj, part)
        except AttributeError:
            return False
        return True
    return False


def test_every_cited_name_exists() -> None:
    files = [p for folder in ("hydro_env", "agents", "baselines", "hydro_tools")
             for p in sorted((ROOT / folder).rglob("*.py"))]
    files += DOCS + [ROOT / "README.md"]
    data = data_packages()
    missing = sorted({f"{path.relative_to(ROOT)}: {name}"
                      for path in files for name in NAME.findall(path.read_text())
                      if name not in data and not resolves(name)})
    assert missing == [], "cited names that do not exist:\n" + "\n".join(missing)


def test_the_check_sees_a_missing_name() -> None:
    assert resolves("hydro_env.metrics.metrics_from_sums")
    assert resolves("hydro_env.tools.hydro_bench")
    assert not resolves("hydro_env.metrics.from_sums")
    assert not resolves("hydro_env.no_such_module")
    assert data_packages() >= {"hydro_env.configs", "hydro_env.models"}


def test_each_command_is_named_one_way() -> None:
    """The docs, the code and the Makefile run an installed entry point by its script name
    only, and every other command as ``python -m hydro_env.tools.<name>``, a module that
    exists and runs as ``__main__``."""
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    script_modules = {target.split(":")[0] for target in scripts.values()}
    files = [p for folder in ("hydro_env", "agents", "baselines", "hydro_tools", "configs")
             for p in sorted((ROOT / folder).rglob("*")) if p.suffix in (".py", ".yaml", ".yml")]
    files += DOCS + [ROOT / "README.md", ROOT / "Makefile"]
    wrong = []
    for path in files:
        for module in re.findall(r"-m (hydro_env[\w.]*)", path.read_text()):
            if module.endswith("."):  # the pattern itself: ``-m hydro_env.tools.<name>``
                continue
            if module in script_modules or not module.startswith("hydro_env.tools."):
                wrong.append(f"{path.relative_to(ROOT)}: -m {module}")
            elif "__main__" not in (ROOT / "hydro_tools" / f"{module.split('.')[2]}.py").read_text():
                wrong.append(f"{path.relative_to(ROOT)}: {module} does not run as a command")
    assert wrong == [], "commands named another way:\n" + "\n".join(sorted(set(wrong)))
