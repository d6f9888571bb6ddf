"""The one boundary every command runs through: :func:`run_command`.

Each console script (``hydro-bench``, ``hydro-train``, ``hydro-fuzzy``, ``hydro-export``) and
each ``python -m hydro_env.tools.<name>`` ends in::

    if __name__ == "__main__":
        run_command(main, "<tool>")

and ``tests/test_commands.py`` walks every command module to hold it to that, so a new tool
inherits the guards without knowing them:

- an input error that ``main`` did not answer itself (a ``ValueError``, a missing file or
  extra, an ``OSError`` on a path, an output folder refused) is one line on stderr and
  exit 2: ``<tool>: <what>``, with the file the system names. Set
  ``HYDRO_IMPEDANCE_TRACEBACK=1`` to see its traceback instead;
- a bug (any other exception) still shows its traceback;
- Ctrl-C is one line and exit 130, SIGTERM one line and 143, at any moment: while the
  command's modules import (:func:`hydro_env._startup.early_interrupts`), while numba
  compiles (a KeyboardInterrupt that a compiled library's callback swallowed is delivered
  again, :func:`hydro_env._startup.deliver_swallowed_interrupts`) and while ``main`` runs.
  After an interrupt the process ends at once (:func:`~hydro_env.benchmark.outdir.exit_with`).
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from collections.abc import Callable
from typing import NoReturn

from hydro_env.benchmark.outdir import OutputError, exit_with, handle_sigterm, interrupt_code

__all__ = ["INPUT_ERRORS", "TRACEBACK_VARIABLE", "error_line", "run_command"]

#: What a command answers in one line with exit 2: its inputs (values, files, extras) or the
#: system refusing a path. Anything else is a bug and keeps its traceback.
INPUT_ERRORS: tuple[type[BaseException], ...] = (ValueError, OSError, ImportError, OutputError)

#: set to 1 to see the traceback of an input error
TRACEBACK_VARIABLE = "HYDRO_IMPEDANCE_TRACEBACK"


def error_line(exc: BaseException) -> str:
    """An input error in one line: its first line, with the file an ``OSError`` names."""
    if isinstance(exc, OSError) and exc.strerror:
        where = f" ({exc.filename})" if exc.filename else ""
        return f"{exc.strerror}{where}"
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def run_command(main: Callable[[], int | None], tool: str) -> NoReturn:
    """Run a command's ``main()`` and exit with its code, after the guards above.

    Args:
        main: the command, reading ``sys.argv``; returns its exit code (``None`` is 0).
        tool: the name its lines start with (``hydro-bench``,
            ``python -m hydro_env.tools.headline`` ...).
    """
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.default_int_handler)  # ends early_interrupts
    handle_sigterm()
    try:
        code = main()
    except KeyboardInterrupt as exc:
        code = interrupt_code(exc)
        word = "terminated" if code == 143 else "interrupted"
        print(f"{tool}: {word}", file=sys.stderr, flush=True)
    except INPUT_ERRORS as exc:
        if os.environ.get(TRACEBACK_VARIABLE) == "1":
            raise
        print(f"{tool}: {error_line(exc)}", file=sys.stderr, flush=True)
        code = 2
    exit_with(0 if code is None else int(code), tool)
