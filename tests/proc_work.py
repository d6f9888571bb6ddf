"""The work a child process does, counted in its own CPU time, not in wall time.

A test that a tool stops "within a second" of Ctrl-C measures what the tool does after the
signal. On a loaded machine the wall clock also counts the time the process waits for a
core, which is no delay of its own, so these tests read the CPU time the process (and the
children it reaped) used from the signal to its exit (Linux ``/proc`` and ``wait4``).
"""

from __future__ import annotations

import os
import subprocess
import threading
from pathlib import Path

#: whether this platform has what :func:`signal_and_reap` reads
AVAILABLE = Path("/proc/self/stat").exists() and hasattr(os, "wait4")


def _stat(pid: int) -> list[str]:
    return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of a running process so far, with that of the children it
    has reaped (``/proc/PID/stat``: utime, stime, cutime, cstime) and of its live
    descendants (worker processes, whose time reaches it only when it reaps them)."""
    tree, found = {pid}, True
    stats: dict[int, list[str]] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stats[int(entry.name)] = _stat(int(entry.name))
            except OSError:  # gone meanwhile
                continue
    while found:  # descendants: parent (field 2 after the name) in the tree
        found = False
        for p, fields in stats.items():
            if p not in tree and int(fields[1]) in tree:
                tree.add(p)
                found = True
    ticks = sum(int(f) for p in tree if p in stats for f in stats[p][11:15])
    return ticks / os.sysconf("SC_CLK_TCK")


def signal_and_reap(proc: subprocess.Popen[str], sig: int) -> tuple[int, float, str]:
    """Send ``sig`` to ``proc``, wait for it to end, and return its exit code (as
    ``Popen.returncode`` gives it), the CPU seconds it used after the signal, and what it
    wrote to its piped stderr (read on a thread meanwhile, so that a full pipe cannot stall
    it; empty when stderr is not piped)."""
    at_signal = cpu_seconds(proc.pid)
    err: list[str] = []
    reader = None
    if proc.stderr is not None:
        stream = proc.stderr
        reader = threading.Thread(target=lambda: err.append(stream.read()), daemon=True)
        reader.start()
    # os.kill, not Popen.send_signal, which polls first and so may reap a child that has
    # just finished (wait4 would then find none); unreaped, its pid cannot be reused
    os.kill(proc.pid, sig)
    _, status, usage = os.wait4(proc.pid, 0)
    proc.returncode = os.waitstatus_to_exitcode(status)
    if reader is not None:
        reader.join(timeout=60)
    return proc.returncode, usage.ru_utime + usage.ru_stime - at_signal, "".join(err)
