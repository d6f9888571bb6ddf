"""How long a ``make`` target takes: ``python -m hydro_env.tools.bench_make``.

    python -m hydro_env.tools.bench_make --target test --runs 3 --busy 2 --results docs/speed.json

Runs ``make TARGET`` in the checkout ``--runs`` times in a row and reports each run's wall
time and the last line it printed (pytest's summary, for ``test``). With ``--busy N`` every
run has N CPU-bound jobs beside it (Python processes spinning), as on a shared machine, and
the table shows the load average over each run; ``--busy 2`` beside ``make test``'s two
workers is how the README's time of ``make test`` is measured (a load of about 4). A run that fails stops the
benchmark (exit 1) and records nothing. Each run's output goes to
``build/bench/make_<target>_<k>.log``. Needs the repository's checkout (the Makefile).
"""

from __future__ import annotations

import contextlib
import os
import shutil
import subprocess
import sys
import threading
import time
from collections.abc import Iterator
from pathlib import Path

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.tools.speed import Table, add_results_flag, command_line, record

#: the targets whose time the docs quote
TARGETS = ("test", "demo")


@contextlib.contextmanager
def cpu_bound_job(jobs: int) -> Iterator[None]:
    """``jobs`` processes that each spin on a core while the block runs (none: nothing)."""
    procs = [subprocess.Popen([sys.executable, "-c", "while True: pass"]) for _ in range(int(jobs))]
    try:
        yield
    finally:
        for proc in procs:
            proc.kill()
            proc.wait()


def run_target(folder: Path, target: str, log: Path, busy: int) -> tuple[float, str, str]:
    """Wall time (s) of ``make target`` in ``folder`` beside ``busy`` CPU-bound jobs, its
    last printed line, and the machine's 1-minute load average over the run (mean and
    highest of samples every 5 s).

    Raises:
        RuntimeError: when the run fails (its log is named).
    """
    log.parent.mkdir(parents=True, exist_ok=True)
    loads: list[float] = []
    stop = threading.Event()

    def sample() -> None:
        while not stop.wait(5.0):
            loads.append(os.getloadavg()[0])

    sampler = threading.Thread(target=sample, daemon=True)
    with cpu_bound_job(busy), log.open("w") as out:
        sampler.start()
        t0 = time.perf_counter()
        # --no-print-directory: under another make (make bench-tests) the last line stays
        # the target's own, not make's "Leaving directory"
        code = subprocess.run(["make", "--no-print-directory", target], cwd=folder, stdout=out,
                              stderr=subprocess.STDOUT, check=False).returncode
        wall = time.perf_counter() - t0
    stop.set()
    sampler.join()
    load = f"{sum(loads) / len(loads):.1f}, {max(loads):.1f}" if loads else "-"
    lines = [ln.strip() for ln in log.read_text(errors="replace").splitlines() if ln.strip()]
    if code != 0:
        raise RuntimeError(f"make {target} failed with exit {code} after {wall:.0f} s; see {log}")
    return wall, (lines[-1].strip("= ") if lines else ""), load


def _minutes(seconds: float) -> str:
    return f"{int(seconds // 60)} min {seconds % 60:.0f} s ({seconds:.0f} s)"


def main(argv: list[str] | None = None) -> int:
    """Time the target's runs and print (and record) the table."""
    prog = "python -m hydro_env.tools.bench_make"
    p = OneLineParser(prog=prog, description="Wall time of make targets, quiet or busy.")
    p.add_argument("--target", choices=TARGETS, default="test", help="the make target (default test)")
    p.add_argument("--runs", type=int, default=3, help="runs in a row (1..10)")
    p.add_argument("--busy", nargs="?", const="1", default="0", metavar="JOBS",
                   help="CPU-bound jobs beside every run (--busy alone: one; two with make "
                        "test's two workers make a load of about 4), or a comma list, one "
                        "count per run in turn (2,1: the first run beside two, the next one)")
    p.add_argument("--dir", type=Path, default=Path("."), help="the checkout (its Makefile)")
    add_results_flag(p)
    a = p.parse_args(argv)
    try:
        busy = [int(x) for x in str(a.busy).split(",")]
    except ValueError:
        p.error(f"--busy takes a count of jobs or a comma list of counts, got {a.busy!r}")
    if any(not 0 <= b <= 8 for b in busy):
        p.error(f"--busy counts must be in 0..8, got {a.busy!r}")
    if not 1 <= a.runs <= 10:
        p.error("--runs must be in 1..10")
    if not (a.dir / "Makefile").is_file():
        p.error(f"--dir {a.dir}: no Makefile there; run this in the repository's checkout")
    if shutil.which("make") is None:
        p.error("make is not installed")
    rows = []
    for k in range(1, a.runs + 1):
        jobs = busy[(k - 1) % len(busy)]
        log = a.dir / "build" / "bench" / f"make_{a.target}_{k}.log"
        print(f"run {k} of {a.runs}: make {a.target}"
              + (f" beside {jobs} CPU-bound job(s)" if jobs else "")
              + f", its output in {log} (minutes)", file=sys.stderr, flush=True)
        try:
            wall, last, load = run_target(a.dir, a.target, log, jobs)
        except RuntimeError as exc:
            print(f"{prog}: {exc}", file=sys.stderr)
            return 1
        print(f"run {k}: {_minutes(wall)}: {last}", flush=True)
        rows.append((str(k), ("yes" if jobs == 1 else f"yes, {jobs}") if jobs else "no",
                     _minutes(wall), load, last))
    record(a.results, f"make_{a.target}", command_line(prog, argv), Table(
        f"make {a.target}", ("run", "beside CPU-bound jobs", "wall time",
                             "load average (1 min): mean, highest", "last line"),
        tuple(rows), (f"`make {a.target}` with the virtual environment in place, runs in a row"
                      + (", beside the processes spinning on a core that the table counts."
                         if any(busy) else "."),)))
    return 0


if __name__ == "__main__":
    run_command(main, "bench_make")
