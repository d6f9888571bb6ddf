"""A Ctrl-C while the package imports its compiled dependencies: recorded, then acted on.

A KeyboardInterrupt raised inside an extension module's initialisation (torch's
pybind11 code) makes C++ terminate the process with SIGABRT instead of a clean exit.
While :func:`deferred_sigint` is active, Ctrl-C only sets a flag; when the imports are
done it acts: in an interactive session it raises KeyboardInterrupt as usual, in a
program (the command-line tools) it prints one line and exits 130. Only the standard
library is imported here, so that the deferral starts before anything heavy.
"""

from __future__ import annotations

import _thread
import contextlib
import os
import signal
import sys
import threading
import time
from collections.abc import Iterator


def _interactive() -> bool:
    return bool(hasattr(sys, "ps1") or sys.flags.interactive or "IPython" in sys.modules)


@contextlib.contextmanager
def deferred_sigint() -> Iterator[None]:
    """Record Ctrl-C during the block instead of raising it; act on it afterwards.

    Does nothing off the main thread, or when the SIGINT handler is not Python's default
    (someone else handles it already).
    """
    if (threading.current_thread() is not threading.main_thread()
            or signal.getsignal(signal.SIGINT) is not signal.default_int_handler):
        yield
        return
    pending: list[int] = []
    signal.signal(signal.SIGINT, lambda signum, frame: pending.append(signum))
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    if pending:
        if _interactive():
            raise KeyboardInterrupt
        print("hydro-impedance: interrupted while starting", file=sys.stderr, flush=True)
        os._exit(130)



def deliver_swallowed_interrupts() -> None:
    """Deliver a Ctrl-C that a compiled library's callback swallowed.

    CPython runs a Python signal handler at the next bytecode of the main thread. When that
    thread is inside a C library that calls back into Python (llvmlite while numba
    compiles, ctypes callbacks generally), the KeyboardInterrupt is raised inside the
    callback, where it cannot propagate: CPython prints "Exception ignored on calling
    ctypes callback function" and goes on, and the compilation runs to its end. This hook
    (``sys.unraisablehook``, installed once, at import) takes such an interrupt instead and
    has a helper thread signal the main thread again a few milliseconds later, once the
    hook has returned, so that it is raised where it can propagate: at the next bytecode
    outside a callback (inside another one, the same happens again). Every other
    unraisable exception goes to the hook that was there before.
    """
    previous = sys.unraisablehook
    if getattr(previous, "_hydro_redelivers", False):
        return

    def hook(unraisable: sys.UnraisableHookArgs) -> None:
        exc_type = unraisable.exc_type
        if isinstance(exc_type, type) and issubclass(exc_type, KeyboardInterrupt):
            # _thread's own start, which does not wait for the thread (threading's waits,
            # and the signal would then land in this hook, where it is lost again)
            _thread.start_new_thread(_interrupt_main_soon,
                                     (int(getattr(exc_type, "signum", signal.SIGINT)),))
            return
        previous(unraisable)

    hook._hydro_redelivers = True  # type: ignore[attr-defined]
    sys.unraisablehook = hook


#: how long the helper thread of :func:`deliver_swallowed_interrupts` waits (s)
REDELIVERY_DELAY = 0.005


def _interrupt_main_soon(signum: int) -> None:
    time.sleep(REDELIVERY_DELAY)
    _thread.interrupt_main(signal.Signals(signum))


#: the console scripts, whose processes :func:`early_interrupts` serves
CONSOLE_SCRIPTS = ("hydro-bench", "hydro-train", "hydro-fuzzy", "hydro-export")


def running_a_command() -> bool:
    """Whether this process is one of the package's commands, still importing it: a console
    script, or ``python -m hydro_env...`` (while ``-m`` imports the parent packages of its
    module, ``sys.argv[0]`` is still ``-m``)."""
    argv0 = sys.argv[0] if sys.argv else ""
    return argv0 == "-m" or os.path.basename(argv0) in CONSOLE_SCRIPTS


def early_interrupts() -> None:
    """In a command's process, from the package's import until its ``main`` starts: Ctrl-C
    or SIGTERM prints one line and exits 130 or 143 at once. Nothing has been written yet,
    and a KeyboardInterrupt raised inside an import (torch's, SB3's) would be a traceback
    or an abort. :func:`hydro_env.benchmark.command.run_command` puts the usual handlers
    back before ``main``. Does nothing in any other process (a notebook, a test)."""
    if not running_a_command() or threading.current_thread() is not threading.main_thread():
        return

    def starting(signum: int, frame: object) -> None:
        word = "terminated" if signum == signal.SIGTERM else "interrupted"
        print(f"hydro-impedance: {word} while starting", file=sys.stderr, flush=True)
        os._exit(128 + signum)

    for sig in (signal.SIGINT, signal.SIGTERM):
        if signal.getsignal(sig) in (signal.default_int_handler, signal.SIG_DFL):
            signal.signal(sig, starting)


#: what the first compilation of each part costs, as measured cold on a quiet 2-core
#: machine (docs/speed.md, "First use"); said once, when numba starts compiling it
COMPILE_NOTICE = ("hydro-impedance: compiling the simulator for this machine (numba), once: "
                  "about 10 s for the environment and 20 s more for the batched vector env on "
                  "a quiet 2-core machine; later runs load it from {cache}")
#: set to 1 to keep the notice quiet
QUIET_VARIABLE = "HYDRO_IMPEDANCE_QUIET_COMPILE"

#: the modules of the compiled simulator (the baselines' own compiled helpers are quick)
SIMULATOR_MODULES = ("hydro_env._kernel", "hydro_env._fuzzy", "hydro_env.formulas")

_announced: list[bool] = []


def announce_compilation() -> None:
    """Print :data:`COMPILE_NOTICE` to stderr the first time numba compiles a function of
    this package in this process (numba's ``numba:compile`` event fires only for a real
    compilation, not for a function loaded from its on-disk cache), so that a cold first
    use says what it is doing instead of a silent minute. Installed once, at import."""
    if _announced:
        return
    _announced.append(True)
    from numba.core import event

    class _Notice(event.Listener):
        said = False

        def on_start(self, ev: event.Event) -> None:
            if self.said or os.environ.get(QUIET_VARIABLE) == "1":
                return
            disp = (ev.data or {}).get("dispatcher")
            module = getattr(getattr(disp, "py_func", None), "__module__", "") or ""
            if module not in SIMULATOR_MODULES:
                return
            self.said = True
            cache = getattr(getattr(disp, "_cache", None), "cache_path", None)
            where = cache if cache else "numba's cache (NUMBA_CACHE_DIR)"
            print(COMPILE_NOTICE.format(cache=where), file=sys.stderr, flush=True)

        def on_end(self, ev: event.Event) -> None:
            pass

    event.register("numba:compile", _Notice())


def moved_command(old: str, new: str) -> None:
    """What a library module run as a command (``python -m OLD``, a command it was in an
    earlier checkout) says: where the command is now, on stderr, and exit 2, rather than
    doing nothing with exit 0."""
    print(f"hydro-impedance: 'python -m {old}' is not a command (any more); run "
          f"'python -m {new}' (docs/changes.md lists what moved)", file=sys.stderr, flush=True)
    raise SystemExit(2)
