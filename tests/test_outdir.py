"""Output folders: a Ctrl-C during the swap never leaves a run half in place."""

from __future__ import annotations

import os
import signal
import threading
from pathlib import Path

import pytest

from hydro_env.outdir import OutputFolder


def test_ctrl_c_taken_by_another_thread_during_commit_waits_for_the_swap(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """SIGINT arriving mid-swap, handled by a worker thread (as numba's or torch's would):
    the swap completes, then KeyboardInterrupt is raised with ``committed`` true, the new
    run is in place, nothing is left beside it, and the SIGINT handler is restored."""
    out = tmp_path / "run"
    out.mkdir()
    (out / "old.txt").write_text("old")
    handler = signal.getsignal(signal.SIGINT)
    real_rename = Path.rename
    calls: list[Path] = []

    def rename(self: Path, target: str | Path) -> Path:
        calls.append(self)
        if len(calls) == 1:  # between moving the old run aside and moving the new one in
            worker = threading.Thread(target=os.kill, args=(os.getpid(), signal.SIGINT))
            worker.start()
            worker.join()
        return real_rename(self, target)

    folder = OutputFolder(out, overwrite=True)
    with pytest.raises(KeyboardInterrupt):
        with folder as work:
            (work / "new.txt").write_text("new")
            monkeypatch.setattr(Path, "rename", rename)
            folder.commit()
    monkeypatch.undo()
    assert len(calls) == 2 and folder.committed
    assert sorted(p.name for p in out.iterdir()) == ["new.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]  # no .old, .tmp or lock
    assert signal.getsignal(signal.SIGINT) is handler


def test_commit_without_ctrl_c_swaps_and_restores_the_handler(tmp_path: Path) -> None:
    out = tmp_path / "run"
    handler = signal.getsignal(signal.SIGINT)
    with OutputFolder(out) as work:
        (work / "a.txt").write_text("a")
    assert not out.exists()  # never committed: the work folder is dropped
    folder = OutputFolder(out)
    with folder as work:
        (work / "a.txt").write_text("a")
        folder.commit()
    assert [p.name for p in out.iterdir()] == ["a.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]
    assert signal.getsignal(signal.SIGINT) is handler
