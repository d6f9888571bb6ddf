"""Output folders: a Ctrl-C during the swap never leaves a run half in place."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import threading
from collections.abc import Callable
from pathlib import Path

import pytest

from hydro_env.benchmark.outdir import MANIFEST, OutputError, OutputFolder

ROOT = Path(__file__).resolve().parents[1]


def _commit(out: Path, files: dict[str, str], overwrite: bool = False) -> None:
    """A run committed into ``out`` the way the tools do it."""
    folder = OutputFolder(out, overwrite)
    with folder as work:
        for name, text in files.items():
            (work / name).write_text(text)
        folder.commit()


def _commit_signalled_mid_swap(out: Path, monkeypatch: pytest.MonkeyPatch,
                               send: Callable[[], None], raised: type[BaseException]
                               ) -> tuple[OutputFolder, list[Path]]:
    """Commit a new run over ``out``, calling ``send`` (a signal) between moving the old
    run aside and moving the new one in; the commit must raise ``raised`` afterwards.
    Returns the folder and the paths renamed."""
    real_rename = Path.rename
    calls: list[Path] = []

    def rename(self: Path, target: str | Path) -> Path:
        calls.append(self)
        if len(calls) == 1:
            send()
        return real_rename(self, target)

    folder = OutputFolder(out, overwrite=True)
    with pytest.raises(raised):
        with folder as work:
            (work / "new.txt").write_text("new")
            monkeypatch.setattr(Path, "rename", rename)
            folder.commit()
    monkeypatch.undo()
    return folder, calls


@pytest.mark.parametrize("exchange", [True, False], ids=["renameat2", "two-renames"])
def test_ctrl_c_taken_by_another_thread_during_commit_waits_for_the_swap(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, exchange: bool) -> None:
    """SIGINT arriving mid-swap, handled by a worker thread (as numba's or torch's would):
    the swap completes, then KeyboardInterrupt is raised with ``committed`` true, the new
    run is in place, nothing is left beside it, and the SIGINT handler is restored. With
    renameat2 the swap is one exchange and one rename of the old run aside; without it
    (another system), two renames."""
    from hydro_env.benchmark import outdir

    out = tmp_path / "run"
    _commit(out, {"old.txt": "old"})
    if not exchange:
        monkeypatch.setattr(outdir, "_renameat2", lambda *a: False)
    handler = signal.getsignal(signal.SIGINT)

    def from_a_worker() -> None:
        worker = threading.Thread(target=os.kill, args=(os.getpid(), signal.SIGINT))
        worker.start()
        worker.join()

    folder, calls = _commit_signalled_mid_swap(out, monkeypatch, from_a_worker,
                                               KeyboardInterrupt)
    assert len(calls) == (1 if exchange else 2) and folder.committed
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST, "new.txt"]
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
    assert sorted(p.name for p in out.iterdir()) == [MANIFEST, "a.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["run"]
    assert signal.getsignal(signal.SIGINT) is handler


def test_overwrite_replaces_only_a_folder_a_tool_wrote(tmp_path: Path) -> None:
    """--overwrite: a folder without the marker (the user's own, or an input's) is never
    replaced; an empty one and a tool's own run are."""
    mine = tmp_path / "notes"
    mine.mkdir()
    (mine / "NOTES.md").write_text("precious")
    with pytest.raises(OutputError, match="was not written by"):
        OutputFolder(mine, overwrite=True)
    assert (mine / "NOTES.md").read_text() == "precious"
    (tmp_path / "empty").mkdir()
    _commit(tmp_path / "empty", {"a.txt": "a"}, overwrite=True)
    _commit(tmp_path / "run", {"a.txt": "a"})
    _commit(tmp_path / "run", {"b.txt": "b"}, overwrite=True)
    assert sorted(p.name for p in (tmp_path / "run").iterdir()) == [MANIFEST, "b.txt"]


def test_an_input_the_working_directory_and_links_are_refused(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    run = tmp_path / "run"
    _commit(run, {"model.zip": "m"})
    for inputs in ([run / "model.zip"], [run], [run / "sub" / "x.yaml"]):
        with pytest.raises(OutputError, match="an input of this run"):
            OutputFolder(run, overwrite=True, inputs=inputs)
    OutputFolder(tmp_path / "other", inputs=[run / "model.zip"])  # elsewhere: fine
    monkeypatch.chdir(run)
    for out in (Path("."), run, tmp_path):
        with pytest.raises(OutputError, match="working directory|folder name"):
            OutputFolder(out, overwrite=True)
    monkeypatch.chdir(tmp_path)
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")
    (tmp_path / "link").symlink_to(run)
    for out in (tmp_path / "dangling", tmp_path / "link"):
        with pytest.raises(OutputError, match="symbolic link"):
            OutputFolder(out, overwrite=True)
    with pytest.raises(OutputError, match="longer than"):
        OutputFolder(tmp_path / ("x" * 300))
    with pytest.raises(OutputError, match="not a directory"):
        (tmp_path / "file").write_text("")
        OutputFolder(tmp_path / "file" / "out")
    assert not (tmp_path / "nowhere").exists()


def test_only_the_holder_releases_the_lock(tmp_path: Path) -> None:
    out = tmp_path / "run"
    first = OutputFolder(out)
    second = OutputFolder(out)
    with first:
        with pytest.raises(OutputError, match="being written by process"):
            second.__enter__()
        assert first.lock.is_file()  # the refused second writer left the lock alone
    assert not first.lock.exists()


def test_sigterm_is_held_like_ctrl_c_during_a_commit(tmp_path: Path,
                                                    monkeypatch: pytest.MonkeyPatch) -> None:
    """Under handle_sigterm, SIGTERM mid-swap waits for the swap, then raises Terminated
    (a KeyboardInterrupt: the tools' clean-up path), and the handler is restored."""
    from hydro_env.benchmark.outdir import Terminated, handle_sigterm

    previous = signal.getsignal(signal.SIGTERM)
    handle_sigterm()
    try:
        handler = signal.getsignal(signal.SIGTERM)
        out = tmp_path / "run"
        _commit(out, {"old.txt": "old"})
        folder, _ = _commit_signalled_mid_swap(
            out, monkeypatch, lambda: os.kill(os.getpid(), signal.SIGTERM), Terminated)
        assert folder.committed and sorted(p.name for p in out.iterdir()) == [MANIFEST, "new.txt"]
        assert signal.getsignal(signal.SIGTERM) is handler
    finally:
        signal.signal(signal.SIGTERM, previous)


def test_the_next_run_names_what_a_killed_run_left(tmp_path: Path) -> None:
    import subprocess
    import sys

    dead = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                          capture_output=True, text=True, check=True).stdout.strip()
    (tmp_path / f".run.tmp-{dead}").mkdir()
    (tmp_path / f".run.old-{dead}").mkdir()
    (tmp_path / f".other.tmp-{dead}").mkdir()
    folder = OutputFolder(tmp_path / "run")
    assert [p.name for p in folder.leftovers] == [f".run.old-{dead}", f".run.tmp-{dead}"]
    from hydro_env.benchmark.outdir import describe_leftovers

    lines = describe_leftovers(folder.leftovers)
    assert len(lines) == 2 and all("rm -r" in line for line in lines)


_RACER = """
import importlib.util, os, sys, time
from pathlib import Path
spec = importlib.util.spec_from_file_location("outdir", sys.argv[1])
m = importlib.util.module_from_spec(spec)
spec.loader.exec_module(m)
start = float(sys.argv[3])
while time.time() < start:
    pass
try:
    folder = m.OutputFolder(sys.argv[2])
    with folder as work:
        (Path(work) / "who").write_text(str(os.getpid()))
        folder.commit()
except m.OutputError:
    sys.exit(2)
"""


@pytest.mark.parametrize("trials", [50, pytest.param(200, marks=pytest.mark.slow)],
                         ids=["50", "200"])
def test_of_four_writers_started_together_exactly_one_commits(tmp_path: Path,
                                                              trials: int) -> None:
    """4 processes race for one output folder, ``trials`` times (50 in the default run, 200
    in the slow one): each time exactly one commits (exit 0, its pid in the folder) and the
    three others exit 2; nothing else is left."""
    import subprocess
    import sys
    import time

    import hydro_env.benchmark.outdir as outdir

    source = outdir.__file__
    for trial in range(trials):
        base = tmp_path / f"t{trial}"
        base.mkdir()
        start = time.time() + 0.15
        procs = [subprocess.Popen([sys.executable, "-c", _RACER, source, str(base / "run"),
                                   repr(start)]) for _ in range(4)]
        codes = [p.wait(timeout=30) for p in procs]
        assert sorted(codes) == [0, 2, 2, 2], (trial, codes)
        winner = procs[codes.index(0)].pid
        assert (base / "run" / "who").read_text() == str(winner)
        assert sorted(p.name for p in base.iterdir()) == ["run"], trial


def _python(code: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True,
                          text=True, timeout=120, env={**os.environ, "PYTHONPATH": str(ROOT)})


def test_ctrl_c_while_the_package_imports_is_one_line_and_130() -> None:
    """A Ctrl-C inside ``deferred_sigint`` (which wraps the imports of torch and numba, whose
    C++ code aborts on a KeyboardInterrupt) lets the block finish, then ends the process
    with exit 130 and one line, no traceback and no abort."""
    done = _python("""
        import os, signal
        from hydro_env._startup import deferred_sigint
        with deferred_sigint():
            os.kill(os.getpid(), signal.SIGINT)
            print("the block finished")
        print("after the block")
    """)
    assert done.returncode == 130
    assert done.stdout.splitlines() == ["the block finished"]
    assert done.stderr.splitlines() == ["hydro-impedance: interrupted while starting"]


def test_ctrl_c_while_a_finished_tool_exits_says_its_results_are_complete() -> None:
    """``exit_with(0)`` runs the interpreter's teardown; a Ctrl-C there (here from an atexit
    hook) ends the process at once with 130 and one line saying the results are in place."""
    done = _python("""
        import atexit, os, signal, time
        from hydro_env.benchmark.outdir import exit_with
        atexit.register(lambda: (os.kill(os.getpid(), signal.SIGINT), time.sleep(5)))
        exit_with(0, "tool")
    """)
    assert done.returncode == 130
    assert done.stderr.splitlines() == [
        "tool: interrupted while exiting; the run had finished, its complete results are in place"]


def test_run_command_turns_a_stray_ctrl_c_into_one_line() -> None:
    """A KeyboardInterrupt that escapes a tool's ``main`` (while its arguments are parsed):
    exit 130 and one line; a Terminated one exits 143."""
    for raised, code, word in (("KeyboardInterrupt", 130, "interrupted"),
                               ("Terminated", 143, "terminated")):
        done = _python(f"""
            from hydro_env.benchmark.command import run_command
            from hydro_env.benchmark.outdir import Terminated
            def main():
                raise {raised}
            run_command(main, "tool")
        """)
        assert (done.returncode, done.stderr.splitlines()) == (code, [f"tool: {word}"])


@pytest.mark.parametrize("exchange", [True, False], ids=["renameat2", "two-renames"])
def test_a_folder_that_appears_at_the_target_during_the_run_is_left_alone(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, exchange: bool) -> None:
    """The target is checked again at the swap: a folder made there while the run computed
    (not written by a tool) keeps its files, the commit is refused, and the results are kept
    beside it under a name the error gives. Also with --overwrite, and when the target was
    a tool's folder whose marker went away meanwhile."""
    from hydro_env.benchmark import outdir
    from hydro_env.benchmark.outdir import OutputError

    if not exchange:
        monkeypatch.setattr(outdir, "_renameat2", lambda *a: False)
    for overwrite in (False, True):
        out = tmp_path / f"res{overwrite}"
        folder = OutputFolder(out, overwrite)
        with folder as work:
            (work / "metrics.csv").write_text("new")
            out.mkdir()
            (out / "notes.txt").write_text("notes")
            with pytest.raises(OutputError, match="appeared while the run was computing|changed") as info:
                folder.commit()
        assert (out / "notes.txt").read_text() == "notes" and not folder.committed
        assert str(folder.kept) in str(info.value)
        assert (folder.kept / "metrics.csv").read_text() == "new"
    out = tmp_path / "tool"
    _commit(out, {"old.txt": "old"})
    folder = OutputFolder(out, overwrite=True)
    with folder as work:
        (work / "new.txt").write_text("new")
        (out / MANIFEST).unlink()  # someone made it their own
        with pytest.raises(OutputError, match="changed while the run was computing"):
            folder.commit()
    assert (out / "old.txt").read_text() == "old"


def test_an_input_reached_through_a_link_is_never_overwritten(tmp_path: Path) -> None:
    """--suite a link to a file inside --out: the input check resolves links on both sides,
    so --overwrite refuses it as it refuses the direct path (the linked one was deleted)."""
    from hydro_env.benchmark.outdir import OutputError, check_output

    out = tmp_path / "res"
    _commit(out, {"scenario.yaml": "name: x\n"})
    link = tmp_path / "suite.yaml"
    link.symlink_to(out / "scenario.yaml")
    for given in (out / "scenario.yaml", link):
        with pytest.raises(OutputError, match="an input of this run"):
            check_output(out, True, [given])
    linked_out = tmp_path / "alias"
    linked_out.symlink_to(out)
    with pytest.raises(OutputError, match="symbolic link"):
        check_output(linked_out, True, [])
    assert (out / "scenario.yaml").exists()


def test_a_leftover_of_a_process_with_the_same_pid_is_named_not_removed(tmp_path: Path) -> None:
    """In a fresh PID namespace every run may get the same pid: a leftover named with this
    process's pid (the older form) or with another run's token is not this run's, so it is
    named and kept, checkpoints included; this run's own folders carry a token of their own."""
    pid = os.getpid()
    old_style = tmp_path / f".run.tmp-{pid}"
    other = tmp_path / f".run.tmp-{pid}-0123456789ab"
    for leftover in (old_style, other):
        (leftover / "checkpoints").mkdir(parents=True)
        (leftover / "checkpoints" / "rl_model_1_steps.zip").write_text("ckpt")
    folder = OutputFolder(tmp_path / "run")
    assert folder.leftovers == sorted([old_style, other])
    assert folder.work not in (old_style, other) and folder.work.name.startswith(f".run.tmp-{pid}-")
    with folder as work:
        (work / "x").write_text("x")
        folder.commit()
    for leftover in (old_style, other):
        assert (leftover / "checkpoints" / "rl_model_1_steps.zip").read_text() == "ckpt"


def test_the_suggested_removal_is_shell_quoted(tmp_path: Path) -> None:
    """A quote in the target's name cannot turn the pasted rm -r into another command."""
    import shlex

    from hydro_env.benchmark.outdir import describe_leftovers

    odd = tmp_path / ".it's; touch pwned.tmp-1-abcdef"
    line = describe_leftovers([odd])[0]
    command = line.split("remove it with ", 1)[1]
    assert shlex.split(command) == ["rm", "-r", str(odd)]


def test_a_nul_byte_in_the_output_path_is_one_clear_refusal(tmp_path: Path) -> None:
    """--out '\\x00' raised ValueError (embedded null byte) from a link resolution; it is an
    OutputError, which the tools print in one line."""
    from hydro_env.benchmark.outdir import OutputError, check_output

    for out, inputs in ((Path("\x00"), []), (tmp_path / "r", ["a\x00b"])):
        with pytest.raises(OutputError, match="not a usable path"):
            check_output(out, False, inputs)
