"""Every command's ``--help`` names itself as it is run and documents every option."""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[1]
#: module -> (the command a user types, the arguments that reach its parser)
COMMANDS: dict[str, tuple[str, list[str]]] = {
    "hydro_env.agents.train": ("hydro-train", []),
    "hydro_env.agents.export": ("hydro-export", []),
}
COMMANDS |= {f"hydro_env.tools.{p.stem}": (f"python -m hydro_env.tools.{p.stem}", [])
             for p in sorted((ROOT / "hydro_tools").glob("*.py"))
             if '__name__ == "__main__"' in p.read_text()}
COMMANDS["hydro_env.tools.hydro_bench"] = ("hydro-bench", [])
COMMANDS["hydro_env.tools.fuzzy_cli"] = ("hydro-fuzzy", [])
#: subcommands, each a parser of its own
SUBCOMMANDS = {"hydro-train": ["sweep", "select"]}


class _Caught(Exception):
    pass


def parsers_of(module: str, argv: list[str], monkeypatch: pytest.MonkeyPatch
               ) -> list[argparse.ArgumentParser]:
    """The parser a command's ``main`` builds, and each subcommand's."""
    seen: list[argparse.ArgumentParser] = []

    def capture(self: argparse.ArgumentParser, *args: Any, **kwargs: Any) -> Any:
        seen.append(self)
        raise _Caught

    monkeypatch.setattr(argparse.ArgumentParser, "parse_args", capture)
    monkeypatch.setattr(argparse.ArgumentParser, "parse_known_args", capture)
    monkeypatch.setattr("sys.argv", [module, *argv])
    main = importlib.import_module(module).main
    try:
        main(argv) if main.__code__.co_argcount else main()
    except _Caught:
        pass
    assert seen, f"{module}.main builds no parser"
    parser = seen[0]
    subs = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return [parser, *[p for a in subs for p in a.choices.values()]]


@pytest.mark.parametrize("module", sorted(COMMANDS))
def test_every_option_has_help_and_the_usage_names_the_command(
        module: str, monkeypatch: pytest.MonkeyPatch) -> None:
    prog, argv = COMMANDS[module]
    parsers = parsers_of(module, argv, monkeypatch)
    for sub in SUBCOMMANDS.get(prog, []):
        monkeypatch.undo()
        parsers += parsers_of(module, [sub], monkeypatch)
    assert parsers[0].prog == prog
    for parser in parsers:
        assert parser.prog.startswith(prog), parser.prog
        bare = [a.dest for a in parser._actions
                if not isinstance(a, (argparse._HelpAction, argparse._SubParsersAction))
                and not a.help]
        assert bare == [], f"{parser.prog}: options without help: {bare}"


@pytest.mark.parametrize(("old", "new"), [
    ("hydro_env.baselines.best_fixed", "hydro_env.tools.search_best_fixed"),
    ("hydro_env.baselines.switching", "hydro_env.tools.tune_switching"),
    ("hydro_env.baselines.oracle", "hydro_env.tools.oracle_tables"),
    ("hydro_env.agents.zoo", "hydro_env.tools.zoo_files"),
])
def test_an_old_command_name_says_where_it_went(old: str, new: str) -> None:
    """The library modules that were commands in an earlier checkout (docs/changes.md) exit 2
    naming the command's new place, instead of exit 0 doing nothing; the new one answers
    --help."""
    out = subprocess.run([sys.executable, "-W", "ignore", "-m", old, "--help"],
                         capture_output=True, text=True, timeout=120)
    assert out.returncode == 2 and f"python -m {new}" in out.stderr, out.stderr
    assert subprocess.run([sys.executable, "-m", new, "--help"], capture_output=True,
                          timeout=120).returncode == 0
