"""The first use, cold and warm: ``python -m hydro_env.tools.bench_first_use``.

    python -m hydro_env.tools.bench_first_use --results docs/speed.json

Runs the README's two quickstart blocks (the env's seeded rollout, then PPO on the batched
core) in a fresh Python process, first with an empty numba cache (``NUMBA_CACHE_DIR`` set to
a new folder: what a new install sees, which compiles the simulator), then ``--warm`` more
times with that cache filled. Reports, from the process's start, when the compile notice
reached stderr and when each block had finished. The blocks are read from the README of the
checkout (``--readme``), as ``tests/test_readme.py`` reads them.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from hydro_env._startup import COMPILE_NOTICE
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.tools.speed import Table, add_results_flag, command_line, record

#: the README's blocks, in the order they run
BLOCKS = ("quickstart", "quickstart-train")
#: the notice's first words (hydro_env._startup.COMPILE_NOTICE)
NOTICE_START = COMPILE_NOTICE.split(":")[0]


def readme_block(readme: Path, name: str) -> str:
    """The code of the README's block marked ``<!-- name ... -->`` ... ``<!-- /name -->``
    (``tests/test_readme.py`` runs the same blocks)."""
    m = re.search(rf"<!-- {name}[:]?[^>]*-->\s*```python\n(.*?)```\s*<!-- /{name} -->",
                  readme.read_text(), re.S)
    if m is None:
        raise ValueError(f"{readme} has no {name} block")
    return m.group(1)


def readme_blocks(readme: Path) -> list[str]:
    """The code of the README's quickstart blocks (:data:`BLOCKS`), in order."""
    return [readme_block(readme, name) for name in BLOCKS]


def one_run(blocks: list[str], cache: Path) -> tuple[float | None, list[float]]:
    """Seconds from the start of a fresh process to the compile notice (None: none came)
    and to the end of each block, with numba's cache in ``cache``."""
    script = "".join(f"{code}\nprint('#block {k} done', flush=True)\n"
                     for k, code in enumerate(blocks))
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache)}
    env.pop("HYDRO_IMPEDANCE_QUIET_COMPILE", None)
    t0 = time.perf_counter()
    proc = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)
    assert proc.stdout is not None and proc.stderr is not None
    notice: list[float] = []
    err_lines: list[str] = []

    def read_err(stream: object) -> None:
        for line in stream:  # type: ignore[attr-defined]
            err_lines.append(line)
            if not notice and line.startswith(NOTICE_START):
                notice.append(time.perf_counter() - t0)

    reader = threading.Thread(target=read_err, args=(proc.stderr,), daemon=True)
    reader.start()
    done = []
    for line in proc.stdout:
        if line.startswith("#block "):
            done.append(time.perf_counter() - t0)
    code = proc.wait()
    reader.join(timeout=30)
    if code != 0 or len(done) != len(blocks):
        raise RuntimeError(f"the quickstart failed (exit {code}):\n{''.join(err_lines)[-2000:]}")
    return (notice[0] if notice else None), done


def main(argv: list[str] | None = None) -> int:
    """Time the cold run and the warm ones; print (and record) the table."""
    prog = "python -m hydro_env.tools.bench_first_use"
    p = OneLineParser(prog=prog, description="The README quickstart's first run, cold and warm.")
    p.add_argument("--readme", type=Path, default=Path("README.md"),
                   help="the README whose quickstart blocks run (default ./README.md)")
    p.add_argument("--warm", type=int, default=2, help="warm runs after the cold one (1..10)")
    add_results_flag(p)
    a = p.parse_args(argv)
    if not 1 <= a.warm <= 10:
        p.error("--warm must be in 1..10")
    if not a.readme.is_file():
        p.error(f"--readme {a.readme}: no such file")
    blocks = readme_blocks(a.readme)
    rows = []
    with tempfile.TemporaryDirectory(prefix="numba-cache-") as cache:
        for k in range(1 + a.warm):
            kind = "cold (empty numba cache)" if k == 0 else f"warm {k}"
            print(f"bench_first_use: {kind} ...", file=sys.stderr, flush=True)
            notice, done = one_run(blocks, Path(cache))
            rows.append((kind, "-" if notice is None else f"{notice:.1f}",
                         f"{done[0]:.1f}", f"{done[1] - done[0]:.1f}", f"{done[1]:.1f}"))
    table = Table(
        title="First use: the README's quickstart in a fresh process",
        header=("run", "compile notice, s", "quickstart, s", "then the training block, s",
                "both, s"),
        rows=tuple(rows),
        notes=("Seconds of wall time from the process's start. Cold: numba's cache is empty, "
               "so the simulator compiles (the env's kernel in the quickstart, the batched "
               "kernel in the training block); warm: it loads from that cache.",))
    record(a.results, "bench_first_use", command_line(prog, argv), table)
    return 0


if __name__ == "__main__":
    run_command(main, "bench_first_use")
