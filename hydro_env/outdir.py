"""Output folders that are entirely the old run or entirely the new one.

The command-line tools (``hydro-bench``, ``hydro-train``) write their results through
:class:`OutputFolder`: the run builds everything in a private temporary folder beside
the target, and :meth:`OutputFolder.commit` swaps it into place at the end, replacing
the whole target with ``overwrite``. A lock file beside the target refuses a second
concurrent writer. An interrupted run (Ctrl-C) removes its temporary folder and leaves
the target as it was.
"""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import sys
import threading
from pathlib import Path
from types import TracebackType
from typing import NoReturn


class OutputError(Exception):
    """The output folder cannot be used (exists, is a file, unwritable, or locked)."""


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # alive, someone else's
        return True
    return True


def check_output(out: Path, overwrite: bool) -> None:
    """Raise :class:`OutputError` unless ``out`` can receive a run (nothing is created)."""
    if out.exists() and not out.is_dir():
        raise OutputError(f"output {out} exists and is not a directory")
    if out.exists() and not overwrite:
        raise OutputError(f"output directory {out} exists; pass --overwrite to replace it")
    parent = out.resolve().parent
    while not parent.exists():
        parent = parent.parent
    if not os.access(parent, os.W_OK | os.X_OK):
        raise OutputError(f"output {out}: {parent} is not writable")


class OutputFolder:
    """A run's output folder, built aside and swapped into place by :meth:`commit`.

    Use as a context manager; ``with OutputFolder(out, overwrite) as work:`` gives the
    temporary folder to write into.

    Args:
        out: the target folder.
        overwrite: replace an existing target at commit (else it must not exist).
    """

    def __init__(self, out: str | Path, overwrite: bool = False) -> None:
        self.out = Path(out)
        self.overwrite = overwrite
        check_output(self.out, overwrite)
        name = self.out.name
        self.lock = self.out.parent / f".{name}.lock"
        self.work = self.out.parent / f".{name}.tmp-{os.getpid()}"
        self._old = self.out.parent / f".{name}.old-{os.getpid()}"
        self._locked = False
        self.committed = False

    def _acquire(self) -> None:
        self.out.parent.mkdir(parents=True, exist_ok=True)
        for _ in range(2):
            try:
                fd = os.open(self.lock, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                try:
                    pid = int(self.lock.read_text().strip() or "0")
                except (OSError, ValueError):
                    pid = 0
                if pid and _pid_alive(pid):
                    raise OutputError(f"output {self.out} is being written by process {pid} "
                                      f"(lock file {self.lock})") from None
                self.lock.unlink(missing_ok=True)  # a stale lock of a dead process
                continue
            with os.fdopen(fd, "w") as fh:
                fh.write(str(os.getpid()))
            self._locked = True
            return
        raise OutputError(f"cannot take the lock {self.lock}")

    def __enter__(self) -> Path:
        self._acquire()
        # the target may have appeared since the check (another run finished)
        check_output(self.out, self.overwrite)
        shutil.rmtree(self.work, ignore_errors=True)
        self.work.mkdir()
        return self.work

    def commit(self) -> None:
        """Swap the finished work folder into place; a Ctrl-C meanwhile is held until it is done.

        The Python-level SIGINT handler is deferred rather than the signal masked: the
        kernel hands a process-directed signal to any thread that does not block it
        (numba's and torch's workers), and CPython then raises KeyboardInterrupt in the
        main thread whatever that thread's own mask. After the swap, a deferred Ctrl-C
        raises KeyboardInterrupt with :attr:`committed` already true.
        """
        pending: list[int] = []
        previous = None
        if threading.current_thread() is threading.main_thread():
            previous = signal.getsignal(signal.SIGINT)
            if previous is not None:  # None: a handler set from C, which cannot be restored
                signal.signal(signal.SIGINT, lambda signum, frame: pending.append(signum))
        try:
            if self.out.exists():
                self.out.rename(self._old)
            self.work.rename(self.out)
            self.committed = True
            shutil.rmtree(self._old, ignore_errors=True)
        finally:
            if previous is not None:
                signal.signal(signal.SIGINT, previous)
        if pending and callable(previous):
            previous(signal.SIGINT, None)  # Python's default handler raises KeyboardInterrupt
        elif pending and previous == signal.SIG_DFL:
            os.kill(os.getpid(), signal.SIGINT)

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if not self.committed:
            shutil.rmtree(self.work, ignore_errors=True)
        if self._locked:
            with contextlib.suppress(OSError):
                self.lock.unlink()
            self._locked = False


def exit_with(code: int) -> NoReturn:
    """End a command-line tool with ``code``; after Ctrl-C (130) at once.

    After an interrupt every file is closed and the output folder settled; skipping the
    interpreter's teardown (numba's and torch's thread pools take most of a second)
    keeps Ctrl-C within a second.
    """
    sys.stdout.flush()
    sys.stderr.flush()
    if code == 130:
        os._exit(130)
    sys.exit(code)
