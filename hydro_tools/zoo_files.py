"""``python -m hydro_env.tools.zoo_files``: write, check or lay out the rl-zoo3 files of
:mod:`hydro_env.agents.zoo`.

    python -m hydro_env.tools.zoo_files --write      # regenerate configs/zoo/*.yml
    python -m hydro_env.tools.zoo_files --check      # exit 1 if a file differs
    python -m hydro_env.tools.zoo_files --path ppo   # the installed file, for rl_zoo3.train -conf
    python -m hydro_env.tools.zoo_files --layout logs  # the shipped scheduler as an rl-zoo3 run
"""

from __future__ import annotations

import sys

from hydro_env.agents.zoo import ZOO_ALGOS, zoo_layout, zoo_path, zoo_text
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser


def main(argv: list[str] | None = None) -> int:
    """Write or check the zoo files."""
    p = OneLineParser(prog="python -m hydro_env.tools.zoo_files",
                                description="rl-zoo3 files from configs/agents/.")
    group = p.add_mutually_exclusive_group(required=True)
    group.add_argument("--write", action="store_true", help="regenerate configs/zoo/*.yml")
    group.add_argument("--check", action="store_true", help="exit 1 if a file is out of date")
    group.add_argument("--path", metavar="ALGO", choices=ZOO_ALGOS,
                       help="print the installed zoo file of ALGO (for rl_zoo3.train -conf)")
    group.add_argument("--layout", metavar="DIR",
                       help="lay the shipped scheduler (--model) out as an rl-zoo3 run in DIR")
    p.add_argument("--model", default="ppo", help="the shipped scheduler's alias (--layout)")
    a = p.parse_args(argv)
    if a.path:
        print(zoo_path(a.path))
        return 0
    if a.layout:
        try:
            print(zoo_layout(a.layout, a.model))
        except (FileExistsError, ValueError) as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 2
        return 0
    stale = []
    for algo in ZOO_ALGOS:
        path, text = zoo_path(algo), zoo_text(algo)
        if a.write:
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_text(text)
            print(f"wrote {path}")
        elif not path.is_file() or path.read_text() != text:
            stale.append(str(path))
    if stale:
        print("out of date (run python -m hydro_env.tools.zoo_files --write): " + ", ".join(stale),
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    run_command(main, "zoo_files")
