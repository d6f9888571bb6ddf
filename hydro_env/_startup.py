"""A Ctrl-C while the package imports its compiled dependencies: recorded, then acted on.

A KeyboardInterrupt raised inside an extension module's initialisation (torch's
pybind11 code) makes C++ terminate the process with SIGABRT instead of a clean exit.
While :func:`deferred_sigint` is active, Ctrl-C only sets a flag; when the imports are
done it acts: in an interactive session it raises KeyboardInterrupt as usual, in a
program (the command-line tools) it prints one line and exits 130. Only the standard
library is imported here, so that the deferral starts before anything heavy.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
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
