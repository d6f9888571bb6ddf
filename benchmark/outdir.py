"""Output folders that are entirely the old run or entirely the new one.

The command-line tools (``hydro-bench``, ``hydro-train``) write their results through
:class:`OutputFolder`: the run builds everything in a private temporary folder beside
the target, and :meth:`OutputFolder.commit` swaps it into place at the end, replacing
the whole target with ``overwrite``. What it guarantees (docs/tools.md "Reliability"):

- ``overwrite`` replaces only a folder that one of these tools wrote (it holds the
  marker file :data:`MANIFEST`) or an empty one, and never the working directory or
  one of its ancestors, a symbolic link, or a folder that is, holds or contains an
  input of the run. Anything else is refused before anything is computed.
- An advisory lock (``fcntl.flock`` on a lock file beside the target) refuses a second
  concurrent writer; only the process that holds the lock removes the file.
- Ctrl-C and SIGTERM (:func:`handle_sigterm`) during a swap or a save are held until it
  is done (:func:`held_signals`); an interrupted run removes its temporary folder and
  leaves the target as it was.
- The commit cannot clobber: at the moment of the swap the target is checked again, and
  the swap is one ``renameat2`` (``RENAME_NOREPLACE`` where the target is new,
  ``RENAME_EXCHANGE`` where it is replaced) where the system has it. A folder that
  appeared at the target while the run computed, or that lost its marker, is left alone;
  the results are kept beside it (``<name>.new-<token>``) and the error says where.
- Inputs are compared with the target after resolving symbolic links, on both sides.
- A run's private folders are named ``.<name>.tmp-<pid>-<token>`` and
  ``.<name>.old-<pid>-<token>``, with a random token, so no later run (a new process that
  gets the same pid, as in a fresh container) takes one for its own. Only the run that made
  one removes it; what a *killed* run left is named by the next run
  (:attr:`OutputFolder.leftovers`), with a shell-quoted command to remove it.
"""

from __future__ import annotations

import argparse
import contextlib
import ctypes
import errno
import fcntl
import json
import os
import re
import secrets
import shlex
import shutil
import signal
import sys
import tempfile
import threading
import time
from collections.abc import Iterable, Iterator
from pathlib import Path
from types import TracebackType
from typing import Any, NoReturn

#: The marker file in every folder a tool commits: ``--overwrite`` replaces only these.
MANIFEST = ".hydro-output.json"


class OutputError(Exception):
    """The output folder cannot be used (exists, is a file, unwritable, locked, an input)."""


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Ctrl-C would be (:func:`handle_sigterm`): the same clean-up."""

    #: the signal it stands for (a swallowed one is sent again as this one:
    #: :func:`hydro_env._startup.deliver_swallowed_interrupts`)
    signum = signal.SIGTERM


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # alive, someone else's
        return True
    return True


def _resolved(path: Path) -> Path:
    """``path`` made absolute with its parent's links resolved (the path itself kept)."""
    path = Path(os.path.abspath(path))
    return path.parent.resolve() / path.name


def _probe_writable(folder: Path, out: Path) -> None:
    """Raise OutputError unless a folder can be made in ``folder`` (made and removed)."""
    try:
        probe = tempfile.mkdtemp(prefix=f".{out.name[:40]}.probe-", dir=folder)
    except OSError as exc:
        raise OutputError(f"output {out}: cannot create a folder in {folder}: "
                          f"{exc.strerror or exc}") from None
    os.rmdir(probe)


def _lock_is_free(lock: Path) -> bool:
    """Whether no process holds the advisory lock of a target (probed, not kept)."""
    try:
        fd = os.open(lock, os.O_RDONLY)
    except OSError:
        return True  # no lock file: no writer
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError:
        return False
    finally:
        os.close(fd)  # closing releases a lock taken here
    return True


def leftovers(out: str | Path, own: Iterable[Path] = ()) -> list[Path]:
    """What killed runs left beside ``out``: ``.<name>.tmp-<pid>[-<token>]`` (a run's partial
    results, for hydro-train its checkpoints) and ``.<name>.old-<pid>[-<token>]`` (the
    previous run, moved aside by a run killed mid-swap). A writer holds the target's lock
    for as long as its folders exist, so while no process holds it every such folder but
    ``own`` is a leftover; while one does, none is named (that run may be using them).
    Names without a token (of an earlier version) count where their pid is this process's
    or not running."""
    out = Path(out)
    if not _lock_is_free(out.parent / f".{out.name}.lock"):
        return []
    pattern = re.compile(rf"^\.{re.escape(out.name)}\.(tmp|old)-(\d+)(-[0-9a-f]+)?$")
    mine = {Path(p).name for p in own}
    found = []
    with contextlib.suppress(OSError):
        for p in out.parent.iterdir():
            m = pattern.match(p.name)
            if not m or p.name in mine:
                continue
            pid = int(m.group(2))
            # a name without a token is never this run's (its own have one)
            if m.group(3) or pid == os.getpid() or not _pid_alive(pid):
                found.append(p)
    return sorted(found)


def describe_leftovers(found: Iterable[Path]) -> list[str]:
    """One line per leftover, saying what it is and how to remove it."""
    lines = []
    for p in found:
        what = ("the results (for hydro-train: the checkpoints) of a run that was killed"
                if ".tmp-" in p.name else
                "the run that was in place when a run was killed while swapping; move it "
                "back if the target is missing")
        lines.append(f"{p}: {what}; nothing of it is used: remove it with rm -r {shlex.quote(str(p))}")
    return lines


def check_output(out: Path, overwrite: bool, inputs: Iterable[str | Path] = ()) -> None:
    """Raise :class:`OutputError` unless ``out`` can receive a run; nothing is left created.

    Args:
        out: the target folder.
        overwrite: whether an existing target may be replaced (only one a tool wrote).
        inputs: files and folders the run reads: the target may not be, hold or
            contain any of them.
    """
    try:
        _check_output(Path(out), overwrite, inputs)
    except OSError as exc:  # a name too long, a path through a file ...
        raise OutputError(f"output {out}: {exc.strerror or exc}") from None
    except ValueError as exc:  # a NUL byte in a path, which no system call takes
        raise OutputError(f"output {str(out)!r}: not a usable path ({exc})") from None


def _check_output(out: Path, overwrite: bool, inputs: Iterable[str | Path]) -> None:
    if not out.name or out.name in (".", ".."):
        raise OutputError(f"output {out}: give a folder name, not {str(out)!r}")
    if len(out.name.encode()) > 200:
        raise OutputError(f"output {out}: the folder name is longer than 200 bytes")
    if out.is_symlink():
        raise OutputError(f"output {out} is a symbolic link (to {os.readlink(out)}); the "
                          "tools replace folders, not links: give the folder itself")
    target = _resolved(out)
    here = Path.cwd().resolve()
    if target == here or target in here.parents:
        raise OutputError(f"output {out} is the working directory or holds it; give a "
                          "folder inside it")
    targets = {target, target.resolve()}
    for item in inputs:
        # the input as named and where its links lead, against the target as named and
        # resolved: a link to a file inside the target is inside it
        for p in {_resolved(Path(item)), Path(item).resolve()}:
            if any(p == t or t in p.parents for t in targets):
                raise OutputError(f"output {out} is or holds {item}, an input of this run; "
                                  "give another --out")
    if out.exists() and not out.is_dir():
        raise OutputError(f"output {out} exists and is not a directory")
    if out.exists():
        if not overwrite:
            raise OutputError(f"output directory {out} exists; pass --overwrite to replace it")
        if not (out / MANIFEST).is_file() and any(out.iterdir()):
            raise OutputError(f"output {out} was not written by hydro-bench or hydro-train "
                              f"(it has no {MANIFEST}); --overwrite replaces only such "
                              "folders: move or remove it yourself")
    parent = target.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise OutputError(f"output {out}: {parent} is not a directory")
    _probe_writable(parent, out)


@contextlib.contextmanager
def held_signals() -> Iterator[list[int]]:
    """Hold Ctrl-C (SIGINT) and SIGTERM until the block is done, then act on them.

    The Python-level handlers are deferred rather than the signals masked: the kernel
    hands a process-directed signal to any thread that does not block it (numba's and
    torch's workers), and CPython then runs the handler in the main thread whatever that
    thread's own mask. After the block, a held signal runs its handler (KeyboardInterrupt
    for Ctrl-C, :class:`Terminated` under :func:`handle_sigterm`, the default action
    otherwise). Off the main thread it does nothing.

    It yields the list of the signals held so far, for a block that polls it between
    calls and winds its work down first (:class:`hydro_env.benchmark.executor.RayExecutor`
    cancels its tasks). An ignored signal stays ignored and is never listed.
    """
    pending: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield pending
        return
    previous: dict[int, Any] = {}
    for sig in (signal.SIGINT, signal.SIGTERM):
        handler = signal.getsignal(sig)
        # None: a handler set from C, which cannot be restored; SIG_IGN: nothing to hold
        if handler is not None and handler != signal.SIG_IGN:
            previous[sig] = handler
            signal.signal(sig, lambda signum, frame: pending.append(signum))
    try:
        yield pending
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    for signum in dict.fromkeys(pending):
        handler = previous.get(signum)
        if callable(handler):
            handler(signum, None)  # raises KeyboardInterrupt (or Terminated)
        elif handler == signal.SIG_DFL:
            os.kill(os.getpid(), signum)


def handle_sigterm() -> None:
    """From now on SIGTERM raises :class:`Terminated` (a KeyboardInterrupt) in the main
    thread, so a tool cleans up after ``kill``, ``timeout`` or ``docker stop`` as after
    Ctrl-C. The command-line tools call it first thing."""
    def raise_terminated(signum: int, frame: object) -> None:
        raise Terminated

    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, raise_terminated)


def path_is(path: Path, test: str) -> bool:
    """``path.exists()``, ``is_file()`` or ``is_dir()``, False for a path the system cannot
    even look up (a name too long, a component that is a file)."""
    try:
        return bool(getattr(path, test)())
    except OSError:
        return False


def interrupt_code(exc: BaseException) -> int:
    """The exit code of an interrupted tool: 143 after SIGTERM, 130 after Ctrl-C."""
    return 143 if isinstance(exc, Terminated) else 130


def report_interrupt(tool: str, exc: BaseException, state: str, code: int | None = None) -> int:
    """Print the one line of an interrupted tool, ``<tool>: interrupted; <state>``
    (``terminated`` after SIGTERM), and return its exit code: ``code``, or
    :func:`interrupt_code` of ``exc``."""
    code = interrupt_code(exc) if code is None else code
    print(f"{tool}: {'terminated' if code == 143 else 'interrupted'}; {state}", file=sys.stderr)
    return code


def os_error_line(exc: OSError) -> str:
    """An OSError (a full disk, a path too long, a folder that vanished ...) in one line,
    with the file it names."""
    where = f" ({exc.filename})" if getattr(exc, "filename", None) else ""
    return f"{exc.strerror or exc}{where}"


RENAME_NOREPLACE, RENAME_EXCHANGE = 1, 2  # linux/fs.h


def _renameat2(src: Path, dst: Path, flags: int) -> bool:
    """``renameat2(src, dst, flags)``; False where the system or the file system lacks it
    (the caller then checks and renames in two steps). Raises the OSError of a refusal
    (``EEXIST``: ``dst`` exists under RENAME_NOREPLACE)."""
    try:
        fn = ctypes.CDLL(None, use_errno=True).renameat2
    except (AttributeError, OSError):
        return False
    at_fdcwd = -100
    if fn(at_fdcwd, os.fsencode(src), at_fdcwd, os.fsencode(dst), flags) == 0:
        return True
    err = ctypes.get_errno()
    if err in (errno.ENOSYS, errno.EINVAL, errno.ENOTSUP):
        return False
    raise OSError(err, os.strerror(err), str(dst))


def _replaceable(out: Path) -> bool:
    """Whether ``out`` is a folder a tool wrote (it holds :data:`MANIFEST`) or an empty one."""
    try:
        return not out.is_symlink() and out.is_dir() and (
            (out / MANIFEST).is_file() or not any(out.iterdir()))
    except OSError:
        return False


class OutputFolder:
    """A run's output folder, built aside and swapped into place by :meth:`commit`.

    Use as a context manager; ``with OutputFolder(out, overwrite) as work:`` gives the
    temporary folder to write into.

    Args:
        out: the target folder.
        overwrite: replace an existing target at commit (else it must not exist); only a
            folder a tool wrote (:data:`MANIFEST`) or an empty one.
        inputs: what the run reads (:func:`check_output`).
        own: the target is the run's own earlier state, copied into the work folder
            first (a resumed training): it may hold inputs and need no marker.
        tool: the tool's name, recorded in :data:`MANIFEST`.
    """

    def __init__(self, out: str | Path, overwrite: bool = False,
                 inputs: Iterable[str | Path] = (), own: bool = False,
                 tool: str = "hydro-env") -> None:
        self.out = Path(out)
        self.overwrite = overwrite
        self.inputs = [] if own else list(inputs)
        self.own = own
        self.tool = tool
        self._check()
        name = self.out.name
        token = f"{os.getpid()}-{secrets.token_hex(6)}"  # never the name of another run's
        self.lock = self.out.parent / f".{name}.lock"
        self.work = self.out.parent / f".{name}.tmp-{token}"
        self._old = self.out.parent / f".{name}.old-{token}"
        #: where the results are kept when the target cannot be replaced at the commit
        self.kept = self.out.parent / f"{name}.new-{token}"
        self._fd: int | None = None
        self.committed = False
        self._keep = False
        #: what killed runs left beside the target (:func:`leftovers`)
        self.leftovers = leftovers(self.out)

    def _check(self) -> None:
        if self.own and self.out.is_dir() and not self.out.is_symlink():
            _probe_writable(_resolved(self.out).parent, self.out)  # it is replaced there
            return
        check_output(self.out, self.overwrite, self.inputs)

    def _acquire(self) -> None:
        """Take the advisory lock: open, flock, then check that the file locked is still
        the one at the path (a holder removes it on release), and write the pid."""
        self.out.parent.mkdir(parents=True, exist_ok=True)
        deadline = time.monotonic() + 5.0
        while True:
            fd = os.open(self.lock, os.O_CREAT | os.O_RDWR, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError as exc:
                os.close(fd)
                if exc.errno not in (errno.EAGAIN, errno.EACCES):
                    raise OutputError(f"cannot lock {self.lock}: {exc.strerror}") from None
                try:
                    pid = self.lock.read_text().strip() or "another process"
                except OSError:
                    pid = "another process"
                raise OutputError(f"output {self.out} is being written by process {pid} "
                                  f"(lock file {self.lock})") from None
            try:
                same = os.fstat(fd).st_ino == os.stat(self.lock).st_ino
            except FileNotFoundError:
                same = False
            if same:
                os.ftruncate(fd, 0)
                os.write(fd, str(os.getpid()).encode())
                self._fd = fd
                return
            os.close(fd)  # locked a file its holder had just removed: try the new one
            if time.monotonic() > deadline:
                raise OutputError(f"cannot take the lock {self.lock}")

    def _release(self) -> None:
        if self._fd is None:
            return
        with contextlib.suppress(OSError):
            self.lock.unlink()  # still ours: we hold the flock on this very file
        os.close(self._fd)
        self._fd = None

    def __enter__(self) -> Path:
        self._acquire()
        try:
            # the target may have appeared since the check (another run finished)
            self._check()
            self.work.mkdir()  # a name no other run has (the token): nothing to clear
        except BaseException:
            self._release()
            raise
        return self.work

    def commit(self) -> None:
        """Swap the finished work folder into place; Ctrl-C or SIGTERM meanwhile is held
        until it is done (:func:`held_signals`), then raised with :attr:`committed` true."""
        with held_signals():
            (self.work / MANIFEST).write_text(json.dumps(
                {"tool": self.tool, "pid": os.getpid(),
                 "written": time.strftime("%Y-%m-%dT%H:%M:%S%z")}) + "\n")
            if self.out.exists() or self.out.is_symlink():
                self._replace()
            else:
                self._place()
            self.committed = True
            shutil.rmtree(self._old, ignore_errors=True)

    def _refuse(self, why: str) -> NoReturn:
        """Keep the results beside the target, leave the target alone, and say so."""
        self.work.rename(self.kept)
        self._keep = True
        raise OutputError(f"output {self.out} {why}; it was left as it is, and this run's "
                          f"results are in {self.kept}")

    def _place(self) -> None:
        """The work folder becomes the target, which must still not exist."""
        try:
            if _renameat2(self.work, self.out, RENAME_NOREPLACE):
                return
        except FileExistsError:
            self._refuse("appeared while the run was computing")
        if self.out.exists() or self.out.is_symlink():  # the two-step fallback
            self._refuse("appeared while the run was computing")
        self.work.rename(self.out)

    def _replace(self) -> None:
        """The work folder takes the target's place; the target, checked again now, moves
        to the old folder's name and is removed after."""
        if not self.overwrite and not self.own:
            self._refuse("appeared while the run was computing (without --overwrite)")
        if not self.own and not _replaceable(self.out):
            self._refuse(f"changed while the run was computing: it is no folder with {MANIFEST} "
                         "or empty")
        if _renameat2(self.work, self.out, RENAME_EXCHANGE):
            self.work.rename(self._old)  # the work folder's name now holds the old target
            return
        self.out.rename(self._old)
        self.work.rename(self.out)

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if not self.committed and not self._keep:
            shutil.rmtree(self.work, ignore_errors=True)
        self._release()


class StagedFiles:
    """Files written into a folder as one commit: all of them or none.

    ``path(name)`` gives the temporary path to write ``name`` to (``.<stem>.tmp-<token>
    <suffix>`` in the folder, so that a writer that goes by the suffix still does);
    leaving the ``with`` block normally renames every one into place, which needs no disk
    space and so cannot fail half way for a full disk; leaving it by an exception (a full
    disk, Ctrl-C) removes them, and the folder's files stay as they were. The renames run
    with Ctrl-C held (:func:`held_signals`).
    """

    def __init__(self, folder: str | Path) -> None:
        self.folder = Path(folder)
        self._token = secrets.token_hex(4)
        self._staged: dict[Path, Path] = {}

    def path(self, name: str) -> Path:
        """Where to write the file ``name`` of the folder."""
        final = self.folder / name
        tmp = self.folder / f".{final.stem}.tmp-{self._token}{final.suffix}"
        self._staged[final] = tmp
        return tmp

    def __enter__(self) -> StagedFiles:
        self._made = not self.folder.exists()
        self.folder.mkdir(parents=True, exist_ok=True)
        return self

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        if exc_type is None:
            with held_signals():
                for final, tmp in self._staged.items():
                    os.replace(tmp, final)
            return
        for tmp in self._staged.values():
            with contextlib.suppress(OSError):
                tmp.unlink()
        if self._made:  # a folder made for these files goes with them
            with contextlib.suppress(OSError):
                self.folder.rmdir()


class OneLineParser(argparse.ArgumentParser):
    """An ``ArgumentParser`` whose errors are one line and exit 2, like every other bad
    input of the tools (argparse prints the whole usage first)."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {' '.join(message.split())} (see --help)\n")


def exit_with(code: int, tool: str = "hydro-env") -> NoReturn:
    """End a command-line tool with ``code``; after Ctrl-C (130) or SIGTERM (143) at once.

    After an interrupt every file is closed and the output folder settled; skipping the
    interpreter's teardown (numba's and torch's thread pools take most of a second)
    keeps Ctrl-C within a second. After a successful run (0) the teardown runs, and a
    Ctrl-C or SIGTERM during it ends the process at once with one line saying the
    results are complete (not a traceback).
    """
    sys.stdout.flush()
    sys.stderr.flush()
    if code in (130, 143):
        os._exit(code)
    if code == 0 and threading.current_thread() is threading.main_thread():
        def late(signum: int, frame: object) -> None:
            word = "terminated" if signum == signal.SIGTERM else "interrupted"
            print(f"{tool}: {word} while exiting; the run had finished, its complete "
                  "results are in place", file=sys.stderr, flush=True)
            os._exit(128 + signum)

        signal.signal(signal.SIGINT, late)
        signal.signal(signal.SIGTERM, late)
    sys.exit(code)
