"""One place that distributes work: local worker processes, or a Ray cluster.

Every command that runs many independent pieces of work (``hydro-bench``'s jobs, the grid
engine behind ``best_fixed``, ``switching``, ``oracle_const``, ``action_range``, the
headroom study and the per-preference baselines, ``hydro-fuzzy tune``'s CMA-ES
evaluations, ``hydro-train sweep``'s trainings, the EDOBC gain search) hands it to an
:class:`Executor`:

    with executor_for("ray", jobs=2) as ex:          # or "local"
        results = ex.map(fn, items, names=[...], on_result=bar_update)

``map`` returns ``[fn(x) for x in items]`` in the order of ``items`` whatever the number of
workers, and calls ``on_result`` as each result arrives (in any order: for a progress bar).
``fn`` and the items are pickled, so ``fn`` is a module-level function.

Two implementations:

* :class:`LocalExecutor`: ``jobs = 1`` runs the items one after the other in this process
  (numba's thread pool then uses every core); ``jobs > 1`` runs them in that many spawned
  worker processes with one numba thread each.
* :class:`RayExecutor`: a Ray cluster, started here with ``jobs`` worker CPUs, or an existing
  one at ``address`` (``ray start --head``; every free CPU of it takes tasks). Each task
  takes one CPU and runs one numba thread. A task whose worker dies is retried once, as is
  one that raises; a task that fails twice stops the map with :class:`TaskFailed`, naming it.
  On Ctrl-C (or any error) the outstanding tasks are cancelled (``ray.cancel(force=True)``,
  which ends the processes running them) and a cluster started here is shut down before the
  ``KeyboardInterrupt`` goes on, so the command exits 130 with no Ray process left.

Ray is an optional extra (``pip install 'hydro-impedance[ray]'``); without it
:func:`executor_for` raises :class:`BackendUnavailable` with that command, which the
command-line tools turn into exit code 2.
"""

from __future__ import annotations

import argparse
import importlib.util
import logging
import os
import signal
import socket
import sys
import threading
import time
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from hydro_env.benchmark.outdir import held_signals

__all__ = ["BACKENDS", "BackendUnavailable", "Executor", "LocalExecutor", "RayExecutor",
           "TaskFailed", "add_backend_arguments", "executor_for", "executor_from_args",
           "single_threaded_worker"]

T = TypeVar("T")
R = TypeVar("R")

#: The backends of ``--backend``.
BACKENDS = ("local", "ray")

#: What a user without the extra is told to run.
RAY_INSTALL = "pip install 'hydro-impedance[ray]'"

#: The environment of every Ray task: one numba (and BLAS/OpenMP) thread per CPU it holds.
RAY_ENV_VARS = {"NUMBA_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}

#: How often a task is run again after its worker died or it raised (once: "fails twice").
RAY_RETRIES = 1


class BackendUnavailable(ValueError):
    """``--backend ray`` without Ray installed, or a cluster that cannot be reached."""


class TaskFailed(RuntimeError):
    """A task failed on every try; ``name`` says which one, ``cause`` what it raised."""

    def __init__(self, name: str, cause: str, tries: int) -> None:
        super().__init__(f"task {name!r} failed {'twice' if tries == 2 else f'{tries} times'}: "
                         f"{cause}")
        self.name, self.cause, self.tries = name, cause, tries


class Executor:
    """``map(fn, items)`` over workers, in order; a context manager that owns the workers."""

    #: ``local`` or ``ray``
    backend: str = ""

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, *exc: object) -> None:
        return None

    @property
    def workers(self) -> int:
        """How many items run at once."""
        raise NotImplementedError

    def describe(self) -> str:
        """A few words for a progress line: where the work runs."""
        raise NotImplementedError

    def map(self, fn: Callable[[T], R], items: Sequence[T], *,
            names: Sequence[str] | None = None,
            on_result: Callable[[R], None] | None = None) -> list[R]:
        """``[fn(x) for x in items]``, in order; ``on_result`` sees each result as it arrives.

        Args:
            fn: a module-level (picklable) function of one item.
            items: the work; each item is pickled to a worker (except for one local job).
            names: one name per item, used when a task fails (default ``item <i>``).
            on_result: called with each result as it arrives (for a progress bar).
        """
        raise NotImplementedError


def _names(names: Sequence[str] | None, n: int) -> list[str]:
    if names is None:
        return [f"item {i}" for i in range(n)]
    if len(names) != n:
        raise ValueError(f"{len(names)} names for {n} items")
    return list(names)


def single_threaded_worker() -> None:
    """One numba thread and one torch thread in this worker process (the workers share the
    cores; two workers with a thread pool each per core ran a learned policy four times
    slower than one thread each)."""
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


class LocalExecutor(Executor):
    """This process (``jobs = 1``) or ``jobs`` spawned worker processes, one numba thread each.

    The workers ignore SIGINT; on Ctrl-C (or any error) in the parent they are terminated at
    once (``multiprocessing.Pool.terminate``) instead of awaited, so an interrupted command
    exits promptly. Entered as a context, the pool serves every ``map`` (a search that maps a
    generation at a time keeps its workers); otherwise each ``map`` has a pool of its own.
    """

    backend = "local"

    def __init__(self, jobs: int = 1) -> None:
        if not 1 <= jobs <= 64:
            raise ValueError(f"jobs must be in 1..64, got {jobs}")
        self.jobs = jobs
        self._pool: Any = None

    @property
    def workers(self) -> int:
        return self.jobs

    def describe(self) -> str:
        return ("this process" if self.jobs == 1 else f"{self.jobs} local worker processes")

    def __enter__(self) -> LocalExecutor:
        if self.jobs > 1 and self._pool is None:
            import multiprocessing as mp

            self._pool = mp.get_context("spawn").Pool(processes=self.jobs,
                                                      initializer=_pool_worker)
        return self

    def __exit__(self, *exc: object) -> None:
        pool, self._pool = self._pool, None
        if pool is None:
            return
        if exc and exc[0] is not None:
            pool.terminate()
        else:
            pool.close()
        pool.join()

    def map(self, fn: Callable[[T], R], items: Sequence[T], *,
            names: Sequence[str] | None = None,
            on_result: Callable[[R], None] | None = None) -> list[R]:
        labels = _names(names, len(items))
        out: list[R] = []
        if self.jobs == 1:
            for item, name in zip(items, labels, strict=True):
                try:
                    result = fn(item)
                except Exception as exc:
                    exc.add_note(f"in task {name!r}")
                    raise
                out.append(result)
                if on_result is not None:
                    on_result(result)
            return out
        if self._pool is None:
            with self:
                return self.map(fn, items, names=labels, on_result=on_result)
        try:
            for result in self._pool.imap(fn, items):
                out.append(result)
                if on_result is not None:
                    on_result(result)
        except BaseException:
            pool, self._pool = self._pool, None
            pool.terminate()
            pool.join()
            raise
        return out


class RayExecutor(Executor):
    """Tasks on a Ray cluster: started here with ``jobs`` CPUs, or the one at ``address``.

    A cluster this executor started is shut down when it exits (after an error or Ctrl-C
    too); one it connected to is left running, with this run's outstanding tasks cancelled.
    """

    backend = "ray"

    def __init__(self, jobs: int = 1, address: str | None = None) -> None:
        if importlib.util.find_spec("ray") is None:
            raise BackendUnavailable(f"--backend ray needs Ray: {RAY_INSTALL}")
        if not 1 <= jobs <= 64:
            raise ValueError(f"jobs must be in 1..64, got {jobs}")
        self.jobs, self.address = jobs, address
        self._ray: Any = None
        self._started = False
        self._remotes: dict[Callable[..., Any], Any] = {}

    @property
    def workers(self) -> int:
        if self._ray is not None and self.address is not None:
            return max(1, int(self._ray.cluster_resources().get("CPU", 1)))
        return self.jobs

    def describe(self) -> str:
        where = f"the Ray cluster at {self.address}" if self.address else "a local Ray cluster"
        return f"{where}, {self.workers} workers"

    def __enter__(self) -> RayExecutor:
        if self.address is not None:
            probe_address(self.address)  # bounded, and Ctrl-C works (ray.init's may not)
        import ray

        self._ray = ray
        if ray.is_initialized():
            return self
        kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False,
                                  "logging_level": "WARNING",
                                  "runtime_env": {"env_vars": dict(RAY_ENV_VARS)}}
        if self.address is not None:
            self._connect(ray, kwargs)
            return self
        # Starting a cluster here, Ctrl-C and SIGTERM are held around Ray's calls (a
        # KeyboardInterrupt raised inside them can leave its client half-way, and a shutdown
        # after that can hang); the handlers are put back at the block's end, the tools'
        # SIGTERM one too, which ray.init replaces. A signal while Ray starts stops it once
        # it has started.
        with held_signals() as caught:
            try:
                # "local": a new cluster here, even where `ray start` runs one already
                ray.init(address="local", num_cpus=self.jobs, **kwargs)
            except (ConnectionError, RuntimeError, ValueError) as exc:
                first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
                raise BackendUnavailable(f"cannot start Ray here: {first}") from None
            self._started = True
            if caught:
                self.__exit__(KeyboardInterrupt)
        return self

    def _connect(self, ray: Any, kwargs: dict[str, Any]) -> None:
        """Join the cluster at ``address``. Ctrl-C is not held here: nothing of this run is
        started yet, so an interrupt ends the connection attempt at once (an address that
        answers but is no Ray cluster kept ray.init waiting); the signal handlers, which
        ray.init replaces, are put back either way."""
        handlers = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}
        outcome: list[BaseException | None] = []

        def connect() -> None:
            try:
                ray.init(address=self.address, **kwargs)
                outcome.append(None)
            except BaseException as exc:  # noqa: BLE001 - handed to the main thread
                outcome.append(exc)

        # ray.init blocks in C++ for as long as the cluster takes to answer (half a minute
        # where none does), where no Python signal handler runs: it runs in a daemon thread,
        # and the main thread waits for it in short, interruptible steps
        logging.getLogger("ray._private.worker").addFilter(_NO_THREAD_NOTE)
        thread = threading.Thread(target=connect, name="ray-connect", daemon=True)
        try:
            thread.start()
            deadline = time.monotonic() + RAY_INIT_TIMEOUT
            while thread.is_alive() and time.monotonic() < deadline:
                thread.join(0.1)
        finally:
            for sig, handler in handlers.items():
                if handler is not None and threading.current_thread() is threading.main_thread():
                    signal.signal(sig, handler)
        if not outcome:
            raise BackendUnavailable(f"cannot reach the Ray cluster at {self.address}: no "
                                     f"answer within {RAY_INIT_TIMEOUT:g} s")
        exc = outcome[0]
        if isinstance(exc, (ConnectionError, RuntimeError, ValueError)):
            first = str(exc).splitlines()[0] if str(exc) else type(exc).__name__
            raise BackendUnavailable(f"cannot reach the Ray cluster at {self.address}: "
                                     f"{first}") from None
        if exc is not None:
            raise exc
        self._started = True

    def __exit__(self, *exc: object) -> None:
        if self._ray is not None and self._started:
            self._ray.shutdown()
            self._started = False
        self._ray = None
        self._remotes.clear()

    def _remote(self, fn: Callable[..., Any]) -> Any:
        if fn not in self._remotes:
            self._remotes[fn] = self._ray.remote(num_cpus=1, max_retries=RAY_RETRIES,
                                                 retry_exceptions=True)(fn)
        return self._remotes[fn]

    def map(self, fn: Callable[[T], R], items: Sequence[T], *,
            names: Sequence[str] | None = None,
            on_result: Callable[[R], None] | None = None) -> list[R]:
        if self._ray is None:
            with self:
                return self.map(fn, items, names=names, on_result=on_result)
        ray = self._ray
        labels = _names(names, len(items))
        remote = self._remote(fn)
        refs = [remote.remote(item) for item in items]
        index = {ref: i for i, ref in enumerate(refs)}
        out: list[Any] = [None] * len(refs)
        pending = list(refs)
        try:
            with held_signals() as caught:  # as in __enter__; raised when the block ends
                while pending and not caught:
                    done, pending = ray.wait(pending, num_returns=len(pending), timeout=0.2,
                                             fetch_local=False)
                    for ref in done:
                        i = index[ref]
                        out[i] = self._get(ref, labels[i])
                        if on_result is not None:
                            on_result(out[i])
                if caught:
                    self._cancel(pending)
                    pending = []
        except BaseException:
            self._cancel(pending)
            raise
        return out

    def _get(self, ref: Any, name: str) -> Any:
        """A finished task's result; its failure (after the retry) as :class:`TaskFailed`."""
        ray = self._ray
        try:
            return ray.get(ref)
        except (ray.exceptions.RayTaskError, ray.exceptions.WorkerCrashedError,
                ray.exceptions.RayActorError, ray.exceptions.NodeDiedError,
                ray.exceptions.ObjectLostError, ray.exceptions.TaskCancelledError) as exc:
            cause = getattr(exc, "cause", None)
            text = (f"{type(cause).__name__}: {cause}" if isinstance(cause, BaseException)
                    else str(exc).strip().splitlines()[0])
            raise TaskFailed(name, text, RAY_RETRIES + 1) from None

    def _cancel(self, refs: Sequence[Any]) -> None:
        """Cancel the outstanding tasks (their worker processes end); and, for a cluster
        started here, shut it down now, so that nothing runs on after an interrupt."""
        ray = self._ray
        for ref in refs:
            try:
                ray.cancel(ref, force=True)
            except Exception:  # noqa: BLE001 - a task that finished meanwhile cannot be cancelled
                pass
        if self._started:
            ray.shutdown()
            self._started = False


class _NoThreadNote(logging.Filter):
    """Drops Ray's note that a driver joined from another thread sets no SIGTERM handler
    (the tools handle SIGTERM themselves: hydro_env.benchmark.outdir.handle_sigterm)."""

    def filter(self, record: logging.LogRecord) -> bool:
        return "SIGTERM handler is not set" not in record.getMessage()


_NO_THREAD_NOTE = _NoThreadNote()

#: Seconds a TCP connection to a Ray cluster's address may take before it is given up
RAY_CONNECT_TIMEOUT = 5.0
#: Seconds ray.init may take to join a cluster at an address that answers
RAY_INIT_TIMEOUT = 120.0


def probe_address(address: str, timeout: float = RAY_CONNECT_TIMEOUT) -> None:
    """Open and close a TCP connection to a Ray cluster's ``host:port`` (``ray://`` too),
    within ``timeout`` s and outside Ray: ray.init retries an address where nothing listens
    for ever, with Ctrl-C held (it retried 127.0.0.1:1 for more than 90 s). ``auto`` and an
    address that is not ``host:port`` are left to Ray. Raises :class:`BackendUnavailable`
    in one line; a Ctrl-C meanwhile raises KeyboardInterrupt at once."""
    host, _, port = address.removeprefix("ray://").rpartition(":")
    if not host or not port.isdigit():
        return
    try:
        with socket.create_connection((host.strip("[]"), int(port)), timeout=timeout):
            pass
    except TimeoutError:
        raise BackendUnavailable(f"cannot reach the Ray cluster at {address}: no answer within "
                                 f"{timeout:g} s") from None
    except OSError as exc:
        raise BackendUnavailable(f"cannot reach the Ray cluster at {address}: "
                                 f"{exc.strerror or exc}") from None


def executor_for(backend: str = "local", jobs: int = 1, address: str | None = None) -> Executor:
    """The executor of ``--backend`` / ``--jobs`` / ``--address``.

    Raises:
        BackendUnavailable: ``ray`` without Ray installed.
        ValueError: an unknown backend, ``jobs`` outside 1..64, or an address without Ray.
    """
    if backend not in BACKENDS:
        raise ValueError(f"unknown backend {backend!r}; choose one of {', '.join(BACKENDS)}")
    if backend == "local":
        if address is not None:
            raise ValueError("--address needs --backend ray")
        return LocalExecutor(jobs)
    return RayExecutor(jobs, address)


def add_backend_arguments(parser: argparse.ArgumentParser, jobs_default: int = 1,
                          jobs_help: str = "parallel worker processes") -> None:
    """``--jobs``, ``--backend`` and ``--address``, the same in every command."""
    parser.add_argument("--jobs", type=int, default=jobs_default,
                        help=f"{jobs_help} (default {jobs_default}; with --backend ray and no "
                             "--address, the CPUs of the Ray cluster started here)")
    parser.add_argument("--backend", choices=BACKENDS, default="local",
                        help=f"local: this machine's processes; ray: a Ray cluster ({RAY_INSTALL})")
    parser.add_argument("--address", default=None, metavar="HOST:PORT",
                        help="with --backend ray: the running cluster to use (ray start --head "
                             "prints it; 'auto' finds a local one); without it Ray starts here")


def executor_from_args(args: argparse.Namespace, parser: argparse.ArgumentParser) -> Executor:
    """The executor of the parsed ``--jobs/--backend/--address``; bad ones end the parse
    with exit code 2 (``parser.error``), Ray missing included, with the install command."""
    try:
        return executor_for(args.backend, args.jobs, args.address)
    except ValueError as exc:
        parser.error(str(exc))

