"""Worker processes for the tools' grid studies: one numba thread each, Ctrl-C to the parent."""

from __future__ import annotations

import os
import signal
from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["pool_map", "single_threaded_worker"]


def single_threaded_worker() -> None:
    """Process-pool initializer: one numba thread and one torch thread per worker (the
    workers share the cores; two workers with a thread pool each per core ran a learned
    policy four times slower than one thread each)."""
    import sys

    import numba

    # numba.set_num_threads, not the NUMBA_NUM_THREADS variable: numba is imported already,
    # and a variable changed after its import makes the worker's first compilation (a cold
    # cache) fail ("Cannot set NUMBA_NUM_THREADS to a different value once the threads
    # have been launched")
    numba.set_num_threads(1)
    # torch (and its OpenMP) read these when imported, which a worker does later, if at all
    os.environ["OMP_NUM_THREADS"] = "1"
    os.environ["MKL_NUM_THREADS"] = "1"
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(1)


def _pool_worker() -> None:
    """Pool initializer: one numba thread, and Ctrl-C is left to the parent."""
    single_threaded_worker()
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def pool_map(fn: Callable[[Any], Any], items: Sequence[Any], jobs: int,
             on_result: Callable[[Any], None] | None = None) -> list[Any]:
    """``[fn(x) for x in items]`` in ``jobs`` spawned worker processes, in order.

    The workers run one numba thread each and ignore SIGINT; on Ctrl-C (or any error)
    in the parent they are terminated at once (``multiprocessing.Pool.terminate``)
    instead of awaited, so an interrupted command exits promptly. ``on_result`` sees
    each result as it arrives.
    """
    import multiprocessing as mp

    out: list[Any] = []
    pool = mp.get_context("spawn").Pool(processes=jobs, initializer=_pool_worker)
    try:
        for result in pool.imap(fn, items):
            out.append(result)
            if on_result is not None:
                on_result(result)
    except BaseException:
        pool.terminate()
        pool.join()
        raise
    pool.close()
    pool.join()
    return out
