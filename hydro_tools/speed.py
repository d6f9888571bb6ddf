"""The speed results file: what ``make bench`` measured, with the date and the machine.

Every speed benchmark (``bench_sim``, ``bench_env``, ``bench_fuzzy``, ``bench_train``,
``bench_export``, ``bench_make``) prints its table, and with ``--results FILE`` also records
it in ``FILE`` (JSON): one section per benchmark, which its next run replaces, with the
command, the time (UTC) and the machine it was measured on (CPU, cores, the load average
as it finished, the versions that matter). This command renders the file as Markdown::

    python -m hydro_env.tools.speed --results docs/speed.json --out docs/speed.md

``make bench`` (and ``make bench-tests``, the test suite's run time) write
``docs/speed.json`` and ``docs/speed.md``; the README and the other docs quote no speed
figure of their own but point there (``tests/test_benchmarks.py`` holds them to it).
"""

from __future__ import annotations

import datetime as _dt
import json
import os
import platform
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser

__all__ = ["Table", "add_results_flag", "command_line", "machine", "record", "render",
           "table_text"]

#: the results file's format (a section holds these keys)
SECTION_KEYS = ("title", "command", "measured_utc", "machine", "header", "rows", "notes")
#: the sections in the order the page shows them
ORDER = ("bench_first_use", "bench_sim", "bench_env", "bench_env_compare", "bench_executor", "bench_fuzzy",
         "bench_fuzzy_tuned", "bench_fuzzy_distilled", "bench_mpc", "bench_train", "bench_export",
         "make_test",
         "make_demo")


@dataclass(frozen=True)
class Table:
    """One benchmark's result: a Markdown table and the lines printed under it."""

    title: str
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    notes: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        bad = [r for r in self.rows if len(r) != len(self.header)]
        if bad:
            raise ValueError(f"{self.title}: rows {bad} do not have {len(self.header)} columns")


def add_results_flag(parser: Any) -> None:
    """The ``--results FILE`` flag every speed benchmark takes."""
    parser.add_argument("--results", type=Path, default=None, metavar="FILE",
                        help="also record the table in this speed results file (JSON; "
                             "make bench: docs/speed.json)")


def command_line(prog: str, argv: Sequence[str] | None) -> str:
    """The command that measured a section: ``prog`` and its arguments, without
    ``--results`` (where the table went, not what was measured)."""
    args = list(sys.argv[1:] if argv is None else argv)
    kept: list[str] = []
    skip = False
    for arg in args:
        if skip:
            skip = False
        elif arg == "--results":
            skip = True
        elif not arg.startswith("--results="):
            kept.append(arg)
    return " ".join([prog, *kept])


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def _version(module: str) -> str | None:
    mod = sys.modules.get(module)
    return getattr(mod, "__version__", None) if mod is not None else None


def machine() -> dict[str, Any]:
    """The machine a measurement runs on: CPU, cores, load, OS and the loaded versions."""
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    versions = {name: v for name in ("numpy", "numba", "gymnasium", "torch",
                                     "stable_baselines3", "onnxruntime")
                if (v := _version(name)) is not None}
    return {"cpu": _cpu_model(), "cores": os.cpu_count(), "load_1min": round(load[0], 2),
            "os": f"{platform.system()} {platform.release()}",
            "python": platform.python_version(), **versions}


def table_text(table: Table) -> str:
    """The table as Markdown, with its notes under it."""
    lines = [f"| {' | '.join(table.header)} |", "|" + "---|" * len(table.header)]
    lines += [f"| {' | '.join(row)} |" for row in table.rows]
    return "\n".join(lines + (["", *table.notes] if table.notes else []))


def record(path: str | Path | None, section: str, command: str, table: Table) -> None:
    """Print ``table``; with ``path``, also store it as ``section`` of the results file
    (created if missing; the section's earlier result is replaced; written atomically)."""
    print(table_text(table), flush=True)
    if path is None:
        return
    path = Path(path)
    data = read(path) if path.exists() else {"sections": {}}
    data["sections"][section] = {
        "title": table.title, "command": command,
        "measured_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M"),
        "machine": machine(), "header": list(table.header),
        "rows": [list(r) for r in table.rows], "notes": list(table.notes)}
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(data, indent=1, ensure_ascii=False) + "\n")
    tmp.replace(path)
    print(f"(recorded as {section!r} in {path})")


def read(path: str | Path) -> dict[str, Any]:
    """A results file, checked: a ``ValueError`` naming the file and the bad part."""
    path = Path(path)
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        raise ValueError(f"{path}: not a speed results file ({exc})") from None
    sections = data.get("sections") if isinstance(data, dict) else None
    if not isinstance(sections, dict):
        raise ValueError(f"{path}: no 'sections' mapping")
    for name, sec in sections.items():
        missing = [k for k in SECTION_KEYS if not isinstance(sec, dict) or k not in sec]
        if missing:
            raise ValueError(f"{path}: section {name!r} lacks {missing}")
    return data


def _machine_line(m: dict[str, Any]) -> str:
    versions = ", ".join(f"{k} {v}" for k, v in m.items()
                         if k not in ("cpu", "cores", "load_1min", "os", "python"))
    return (f"{m['cpu']}, {m['cores']} cores, 1-min load average {m['load_1min']}; "
            f"{m['os']}, Python {m['python']}" + (f", {versions}" if versions else ""))


def render(data: dict[str, Any], source: str = "docs/speed.json") -> str:
    """The Markdown page of a results file."""
    sections = data["sections"]
    names = [n for n in ORDER if n in sections] + sorted(set(sections) - set(ORDER))
    out = ["# Speed", "",
           f"Written by `python -m hydro_env.tools.speed` from `{source}`, which `make bench`",
           "(the speed benchmarks) and `make bench-tests` (the test suite's run time) fill in;",
           "each section says when, on which machine and with which command it was measured.",
           "Shared machines are noisy: compare the rows of one section, measured in one run.",
           "Do not edit this page by hand; run the commands again.", ""]
    for name in names:
        sec = sections[name]
        table = Table(sec["title"], tuple(sec["header"]), tuple(tuple(r) for r in sec["rows"]),
                      tuple(sec["notes"]))
        out += [f"## {sec['title']}", "", f"`{sec['command']}`, {sec['measured_utc']} UTC, on "
                f"{_machine_line(sec['machine'])}.", "", table_text(table), ""]
    return "\n".join(out)


def main(argv: Sequence[str] | None = None) -> int:
    """Render a results file as Markdown."""
    p = OneLineParser(prog="python -m hydro_env.tools.speed",
                      description="Render the speed results file as Markdown.")
    p.add_argument("--results", type=Path, default=Path("docs/speed.json"),
                   help="the results file (default docs/speed.json)")
    p.add_argument("--out", type=Path, default=None, help="the page (default: print it)")
    a = p.parse_args(argv)
    try:
        text = render(read(a.results), a.results.as_posix())
    except ValueError as exc:
        p.error(str(exc))
    if a.out is None:
        print(text, end="")
    else:
        a.out.write_text(text)
        print(f"wrote {a.out}")
    return 0


if __name__ == "__main__":
    run_command(main, "speed")
