"""Ray's API as :class:`hydro_env.benchmark.executor.RayExecutor` uses it, run in this process
(the tests of the executor and of the commands that use it)."""

from __future__ import annotations

import importlib.machinery
import os
import signal
import types
from typing import Any


class _TaskError(Exception):
    """Stands in for ``ray.exceptions.RayTaskError``: the task's own exception as ``cause``."""

    def __init__(self, cause: BaseException) -> None:
        super().__init__(str(cause))
        self.cause = cause


class _Ref:
    def __init__(self, fn: Any, item: Any, tries: int) -> None:
        self.fn, self.item, self.tries = fn, item, tries
        self.result: Any = None
        self.error: BaseException | None = None
        self.ran = 0

    def run(self) -> None:
        while self.ran < self.tries:  # Ray's retries: max_retries more tries after a failure
            self.ran += 1
            try:
                self.result, self.error = self.fn(self.item), None
                return
            except Exception as exc:  # noqa: BLE001 - kept as the task's failure
                self.error = _TaskError(exc)


class FakeRay(types.ModuleType):
    """Ray's API as :class:`RayExecutor` uses it; each task runs when it is waited for.
    ``interrupt_after``: send this process SIGINT from inside the n-th ``wait``."""

    def __init__(self, interrupt_after: int | None = None) -> None:
        super().__init__("ray")
        self.__spec__ = importlib.machinery.ModuleSpec("ray", None)
        self.calls: list[tuple[str, Any]] = []
        self.initialized = False
        self.interrupt_after = interrupt_after
        self.waits = 0
        self.exceptions = types.SimpleNamespace(
            RayTaskError=_TaskError, WorkerCrashedError=type("WorkerCrashedError", (Exception,), {}),
            RayActorError=type("RayActorError", (Exception,), {}),
            NodeDiedError=type("NodeDiedError", (Exception,), {}),
            ObjectLostError=type("ObjectLostError", (Exception,), {}),
            TaskCancelledError=type("TaskCancelledError", (Exception,), {}))

    def is_initialized(self) -> bool:
        return self.initialized

    def init(self, **kwargs: Any) -> None:
        self.calls.append(("init", kwargs))
        self.initialized = True

    def shutdown(self) -> None:
        self.calls.append(("shutdown", None))
        self.initialized = False

    def cluster_resources(self) -> dict[str, float]:
        return {"CPU": 6.0}

    def remote(self, **kwargs: Any) -> Any:
        self.calls.append(("remote", kwargs))
        tries = 1 + int(kwargs.get("max_retries", 0))

        def wrap(fn: Any) -> Any:
            return types.SimpleNamespace(remote=lambda item: _Ref(fn, item, tries))

        return wrap

    def wait(self, pending: list[_Ref], num_returns: int, timeout: float,
             fetch_local: bool = True) -> tuple[list[_Ref], list[_Ref]]:
        self.waits += 1
        if self.interrupt_after is not None and self.waits == self.interrupt_after:
            os.kill(os.getpid(), signal.SIGINT)  # a Ctrl-C while Ray's C++ code waits
        done = pending[:2]  # two at a time, the last first: results arrive out of order
        for ref in done:
            ref.run()
        return done[::-1], pending[2:]

    def get(self, ref: _Ref) -> Any:
        if ref.error is not None:
            raise ref.error
        return ref.result

    def cancel(self, ref: _Ref, force: bool = False) -> None:
        self.calls.append(("cancel", ref.item))
