"""The one command boundary (hydro_env.benchmark.command.run_command): every command runs
through it, and what it promises holds: input errors in one line, bugs with their
traceback, Ctrl-C delivered and answered in one line at every moment (while the modules
import, inside a compiled library's callback, while main runs)."""

from __future__ import annotations

import ast
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import tomllib

ROOT = Path(__file__).resolve().parents[1]
#: the folders whose modules may be commands (``if __name__ == "__main__":``)
FOLDERS = ("hydro_tools", "agents", "baselines", "benchmark", "hydro_env")


def _main_block(tree: ast.Module) -> list[ast.stmt] | None:
    for node in tree.body:
        if (isinstance(node, ast.If) and isinstance(node.test, ast.Compare)
                and isinstance(node.test.left, ast.Name) and node.test.left.id == "__name__"):
            return node.body
    return None


def _calls(body: list[ast.stmt]) -> list[str]:
    return [ast.unparse(n.value.func) for n in body
            if isinstance(n, ast.Expr) and isinstance(n.value, ast.Call)]


def _function(tree: ast.Module, name: str) -> ast.FunctionDef:
    found = [n for n in tree.body if isinstance(n, ast.FunctionDef) and n.name == name]
    assert found, name
    return found[0]


def _command_modules() -> dict[Path, list[ast.stmt]]:
    out = {}
    for folder in FOLDERS:
        for path in sorted((ROOT / folder).glob("*.py")):
            body = _main_block(ast.parse(path.read_text()))
            if body is not None:
                out[path] = body
    return out


def test_every_command_module_runs_its_main_through_the_boundary() -> None:
    """Each module run as a command calls run_command(main, ...) (directly, or through a
    ``cli`` whose only work is that call), or says where its command moved."""
    modules = _command_modules()
    assert len(modules) >= 30, sorted(p.name for p in modules)
    for path, body in modules.items():
        calls = _calls(body)
        assert len(body) == len(calls) == 1 or (len(calls) == 1 and "moved_command" in calls), (
            f"{path.name}: its __main__ block is not one call")
        if calls == ["moved_command"]:
            continue
        if calls == ["cli"]:
            cli = _function(ast.parse(path.read_text()), "cli")
            calls = _calls(cli.body)
        assert calls == ["run_command"], f"{path.name}: runs {calls}, not run_command"


def test_every_console_script_reaches_the_boundary() -> None:
    """pyproject's console scripts: each entry function is a ``cli`` that calls run_command,
    or one of hydro_tools/entry.py's, which import a module and call its ``cli``."""
    scripts = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["scripts"]
    folders = {"tools": "hydro_tools", "agents": "agents"}
    for name, target in scripts.items():
        module, func = target.split(":")
        path = ROOT / folders[module.split(".")[1]] / f"{module.split('.')[-1]}.py"
        tree = ast.parse(path.read_text())
        calls = [ast.unparse(n.func) for n in ast.walk(_function(tree, func))
                 if isinstance(n, ast.Call)]
        if "run_command" in calls:
            continue
        assert path.name == "entry.py" and calls == ["_run"], (name, calls)
        runner = [ast.unparse(n.func) for n in ast.walk(_function(tree, "_run"))
                  if isinstance(n, ast.Call)]
        assert "importlib.import_module(module).cli" in runner, runner


def _python(code: str, *args: str, cwd: Path | None = None,
            pythonpath: str = str(ROOT)) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, *args] if args else
                          [sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=300, cwd=cwd,
                          env={**os.environ, "PYTHONPATH": pythonpath})


def test_a_ctrl_c_that_a_ctypes_callback_swallowed_is_delivered() -> None:
    """A KeyboardInterrupt raised inside a C library's callback into Python (llvmlite's,
    while numba compiles) is lost to CPython ("Exception ignored on calling ctypes callback
    function"); with hydro_env imported it is raised again once the callback has returned,
    and nothing is printed."""
    done = _python("""
        import ctypes, signal, time
        import hydro_env
        callback = ctypes.CFUNCTYPE(None)(lambda: signal.raise_signal(signal.SIGINT))
        try:
            callback()
            start = time.process_time()
            while time.process_time() < start + 5.0:  # 5 s of CPU: the interrupt ends it
                pass
            print("lost")
        except KeyboardInterrupt:
            print("delivered")
    """)
    assert done.stdout.split() == ["delivered"], done.stdout + done.stderr
    assert "Exception ignored" not in done.stderr, done.stderr


def test_other_unraisable_exceptions_still_reach_the_previous_hook() -> None:
    done = _python("""
        import hydro_env
        class Noisy:
            def __del__(self):
                raise RuntimeError("from __del__")
        Noisy()
        print("went on")
    """)
    assert done.stdout.splitlines() == ["went on"]
    assert "Exception ignored" in done.stderr and "from __del__" in done.stderr


def test_a_ctrl_c_while_a_command_imports_its_modules_is_one_line_and_130(
        tmp_path: Path) -> None:
    """``python -m <package>.<tool>``: hydro_env is imported while the tool's packages
    import (sys.argv[0] is still ``-m``); a Ctrl-C then, before main, is one line and 130,
    not a KeyboardInterrupt traceback from the middle of some import."""
    pkg = tmp_path / "probe_pkg"
    pkg.mkdir()
    (pkg / "__init__.py").write_text(textwrap.dedent("""
        import os, signal, time
        import hydro_env
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(30)  # an import that takes long
    """))
    (pkg / "tool.py").write_text("print('main ran')\n")
    done = _python("", "-m", "probe_pkg.tool", cwd=tmp_path,
                   pythonpath=f"{ROOT}{os.pathsep}{tmp_path}")
    assert done.returncode == 130, done.stderr
    assert done.stderr.splitlines() == ["hydro-impedance: interrupted while starting"]
    assert "main ran" not in done.stdout


def test_a_process_that_is_not_a_command_keeps_its_ctrl_c() -> None:
    """Imported by a program of its own (here ``-c``), hydro_env leaves SIGINT alone."""
    done = _python("""
        import signal
        import hydro_env
        print(signal.getsignal(signal.SIGINT) is signal.default_int_handler)
    """)
    assert done.stdout.split() == ["True"], done.stderr


@pytest.mark.parametrize("case", ["input", "bug", "traceback_variable"])
def test_an_input_error_is_one_line_and_2_and_a_bug_keeps_its_traceback(case: str) -> None:
    raised = "RuntimeError('a bug')" if case == "bug" else "ValueError('bad --thing: 3\\nmore')"
    done = subprocess.run([sys.executable, "-c", textwrap.dedent(f"""
        from hydro_env.benchmark.command import run_command
        def main():
            raise {raised}
        run_command(main, "tool")
    """)], capture_output=True, text=True, timeout=120,
        env={**os.environ, "PYTHONPATH": str(ROOT),
             "HYDRO_IMPEDANCE_TRACEBACK": "1" if case == "traceback_variable" else "0"})
    if case == "input":
        assert (done.returncode, done.stderr.splitlines()) == (2, ["tool: bad --thing: 3"])
    else:
        assert done.returncode == 1 and "Traceback" in done.stderr, done.stderr


def test_an_os_error_names_its_file(tmp_path: Path) -> None:
    done = _python(f"""
        from hydro_env.benchmark.command import run_command
        def main():
            open({str(tmp_path / 'missing' / 'x.csv')!r}).read()
        run_command(main, "tool")
    """)
    assert done.returncode == 2
    assert done.stderr.splitlines() == [
        f"tool: No such file or directory ({tmp_path / 'missing' / 'x.csv'})"]


def test_headline_on_a_metrics_file_without_total_cost_is_one_line(tmp_path: Path) -> None:
    metrics = tmp_path / "metrics.csv"
    metrics.write_text("policy,scenario,velocity_rmse\nfuzzy,a,0.1\n")
    done = _python("", "-m", "hydro_env.tools.headline", str(metrics), "--group", "p=ppo")
    assert done.returncode == 2, done.stderr
    assert len(done.stderr.splitlines()) == 1 and "Traceback" not in done.stderr
    assert "total_cost" in done.stderr and "metrics.csv" in done.stderr
