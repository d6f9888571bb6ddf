"""The one executor interface: local processes and Ray give the same numbers in the same
order, a failing task is named, Ctrl-C cancels, and Ray stays an optional extra.

Most tests run Ray's API on an in-process stand-in (:class:`FakeRay`); the ones marked
``ray_cluster`` start real Ray processes (a head on loopback, or ``ray.init``).
"""

from __future__ import annotations

import importlib.util
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import proc_work
import pytest
from fake_ray import FakeRay

from hydro_env.benchmark import executor as ex
from hydro_env.benchmark.executor import (
    LocalExecutor,
    RayExecutor,
    TaskFailed,
    executor_for,
)

BIN = Path(sys.executable).parent


# --------------------------------------------------------------------------- workers


def _compile_and_count(n: int) -> tuple[float, int]:
    """Compile a function no cache holds (as a worker does on a fresh checkout) and run it."""
    import numba

    @numba.njit(cache=False)
    def total(a: np.ndarray) -> float:
        return a.sum()

    return float(total(np.ones(n))), int(numba.get_num_threads())


def _square_or_fail(x: int) -> int:
    if x < 0:
        raise ValueError(f"negative item {x}")
    return x * x


def test_local_workers_compile_and_run_one_numba_thread() -> None:
    """A worker's first compilation works (it failed once the initializer changed
    NUMBA_NUM_THREADS after numba's import), and each worker runs one numba thread."""
    assert LocalExecutor(2).map(_compile_and_count, [3, 5]) == [(3.0, 1), (5.0, 1)]


def test_local_executor_keeps_order_and_names_a_failing_item() -> None:
    seen: list[int] = []
    with LocalExecutor(2) as pool:
        assert pool.map(_square_or_fail, list(range(7)), on_result=seen.append) == \
            [x * x for x in range(7)]
        assert pool.map(_square_or_fail, [4, 1]) == [16, 1]  # the same workers serve again
    assert sorted(seen) == [x * x for x in range(7)]
    with pytest.raises(ValueError, match="negative item -2") as info:
        LocalExecutor(1).map(_square_or_fail, [1, -2], names=["first", "second"])
    assert "in task 'second'" in info.value.__notes__


def test_executor_for_refuses_bad_settings() -> None:
    with pytest.raises(ValueError, match="unknown backend 'dask'"):
        executor_for("dask")
    with pytest.raises(ValueError, match="--address needs --backend ray"):
        executor_for("local", 1, "127.0.0.1:6379")
    with pytest.raises(ValueError, match="jobs must be in 1..64"):
        executor_for("local", 0)


# --------------------------------------------------------------------------- Ray's API, in process


@pytest.fixture
def fake_ray(monkeypatch: pytest.MonkeyPatch) -> FakeRay:
    from hydro_env.benchmark import executor

    fake = FakeRay()
    monkeypatch.setitem(sys.modules, "ray", fake)
    monkeypatch.setattr(executor, "probe_address", lambda *a, **k: None)  # no real cluster
    return fake


def _flaky(x: int, _failed: set[int] = set()) -> int:  # noqa: B006 - remembers across tries
    """Fails on the first try of every odd item, then works (a worker that died once)."""
    if x % 2 and x not in _failed:
        _failed.add(x)
        raise RuntimeError(f"worker of {x} died")
    return 10 * x


def test_ray_executor_starts_one_thread_workers_retries_once_and_keeps_order(
        fake_ray: FakeRay) -> None:
    seen: list[int] = []
    with RayExecutor(jobs=2) as ray_ex:
        assert ray_ex.map(_flaky, list(range(7)), on_result=seen.append) == \
            [10 * x for x in range(7)]
        assert ray_ex.describe() == "a local Ray cluster, 2 workers"
    assert seen != sorted(seen) and sorted(seen) == [10 * x for x in range(7)]
    kinds = [c[0] for c in fake_ray.calls]
    assert kinds == ["init", "remote", "shutdown"]
    init = fake_ray.calls[0][1]
    assert init["num_cpus"] == 2 and init["address"] == "local"
    assert init["runtime_env"]["env_vars"]["NUMBA_NUM_THREADS"] == "1"
    assert fake_ray.calls[1][1] == {"num_cpus": 1, "max_retries": 1, "retry_exceptions": True}


def test_ray_executor_connects_to_a_cluster_and_leaves_a_users_session_alone(
        fake_ray: FakeRay) -> None:
    """With an address it connects (no CPUs of its own; the cluster's count), and
    disconnects at the end (Ray's shutdown of a connected driver); inside a session the
    user started (ray.init before), it neither starts nor ends one."""
    with RayExecutor(jobs=1, address="10.0.0.1:6379") as ray_ex:
        assert ray_ex.map(_square_or_fail, [2, 3]) == [4, 9]
        assert ray_ex.workers == 6  # the cluster's CPUs, not --jobs
    assert fake_ray.calls[0][1]["address"] == "10.0.0.1:6379"
    assert "num_cpus" not in fake_ray.calls[0][1]
    fake_ray.initialized = True
    with RayExecutor(jobs=1) as ray_ex:
        ray_ex.map(_square_or_fail, [1])
    assert [c[0] for c in fake_ray.calls] == ["init", "remote", "shutdown", "remote"]


def test_a_task_failing_twice_is_reported_by_name_and_the_rest_cancelled(
        fake_ray: FakeRay) -> None:
    with pytest.raises(TaskFailed) as info, RayExecutor(jobs=2) as ray_ex:
        ray_ex.map(_square_or_fail, [1, -2, 3, 4, 5, 6],
                   names=["a", "b", "c", "d", "e", "f"])
    assert info.value.name == "b" and info.value.tries == 2
    assert str(info.value) == "task 'b' failed twice: ValueError: negative item -2"
    assert [c[1] for c in fake_ray.calls if c[0] == "cancel"] == [3, 4, 5, 6]
    assert fake_ray.calls[-1][0] == "shutdown"


def test_ctrl_c_inside_a_ray_wait_cancels_the_tasks_and_stops_the_cluster(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """SIGINT while Ray's wait runs is held until the wait returns; then the outstanding
    tasks are cancelled, the cluster started here stops, and KeyboardInterrupt follows."""
    fake = FakeRay(interrupt_after=2)
    monkeypatch.setitem(sys.modules, "ray", fake)
    with pytest.raises(KeyboardInterrupt), RayExecutor(jobs=2) as ray_ex:
        ray_ex.map(_square_or_fail, list(range(8)))
    assert [c[1] for c in fake.calls if c[0] == "cancel"] == [4, 5, 6, 7]
    assert [c[0] for c in fake.calls][-1] == "shutdown" and not fake.initialized
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler


def test_without_ray_every_command_exits_2_with_the_install_command(
        monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Ray not installed: ``--backend ray`` ends every command with exit code 2 and the
    install command, before any work."""
    from hydro_env.agents.train import main as train_main
    from hydro_env.tools import (
        action_range,
        headroom,
        oracle_tables,
        preference_tables,
        search_best_fixed,
        tune_switching,
    )
    from hydro_env.tools.fuzzy_cli import main as fuzzy_main
    from hydro_env.tools.hydro_bench import main as bench_main

    real = importlib.util.find_spec
    monkeypatch.setattr(ex.importlib.util, "find_spec",
                        lambda name, *a: None if name == "ray" else real(name, *a))
    monkeypatch.delitem(sys.modules, "ray", raising=False)
    ray = ["--backend", "ray"]
    assert bench_main(["--policies", "edobc", "--out", str(tmp_path / "b"), *ray]) == 2
    assert "pip install 'hydro-impedance[ray]'" in capsys.readouterr().err
    assert not (tmp_path / "b").exists()
    assert fuzzy_main(["tune", "--checkpoint", str(tmp_path / "t.pkl"), *ray]) == 2
    assert "pip install 'hydro-impedance[ray]'" in capsys.readouterr().err
    assert train_main(["sweep", "--seeds", "0", "--out", str(tmp_path / "s"), *ray]) == 2
    assert "pip install 'hydro-impedance[ray]'" in capsys.readouterr().err
    writers = (search_best_fixed, tune_switching, oracle_tables, preference_tables)
    for module in (*writers, action_range, headroom):
        with pytest.raises(SystemExit) as info:
            module.main([*ray, "--out", str(tmp_path / "x.yaml")] if module in writers else ray)
        assert info.value.code == 2
        assert "pip install 'hydro-impedance[ray]'" in capsys.readouterr().err, module
    assert bench_main(["--policies", "edobc", "--out", str(tmp_path / "b"),
                       "--address", "127.0.0.1:1"]) == 2
    assert "--address needs --backend ray" in capsys.readouterr().err


# --------------------------------------------------------------------------- the grid engine


def _grid(**kwargs: Any) -> dict[str, np.ndarray]:
    from hydro_env.action import ActionMap
    from hydro_env.baselines.grid import constant_actions, grid_metrics, wide_pairs

    amap = ActionMap.named("wide")
    return grid_metrics("train", [1000, 1001], constant_actions(wide_pairs(amap, 5, 5), amap),
                        **kwargs)


def test_grid_engine_numbers_do_not_depend_on_units_workers_or_backend(
        monkeypatch: pytest.MonkeyPatch) -> None:
    """A 25-point grid on two draws: this process, two worker processes, Ray's path (on
    the stand-in) and units of 7 environments give the same numbers to the last digit."""
    from hydro_env.baselines import grid

    here = _grid()
    assert here["total_cost"].shape == (2, 25)
    runs = {"two workers": _grid(executor=LocalExecutor(2))}
    monkeypatch.setitem(sys.modules, "ray", FakeRay())
    runs["ray path"] = _grid(executor=RayExecutor(2))
    monkeypatch.setattr(grid, "BATCH", 7)
    runs["units of 7"] = _grid()
    for name, res in runs.items():
        for metric, values in here.items():
            assert np.array_equal(values, res[metric]), (name, metric)


# --------------------------------------------------------------------------- real Ray processes


def _ray_processes() -> set[int]:
    """Pids of this machine's Ray processes (workers name themselves ray::...)."""
    out = subprocess.run(["ps", "-eo", "pid=,args="], capture_output=True, text=True).stdout
    pids = set()
    for line in out.splitlines():
        pid, _, args = line.strip().partition(" ")
        if re.search(r"ray::|raylet|gcs_server|ray/_private|default_worker\.py", args):
            pids.add(int(pid))
    return pids - {os.getpid()}


def _bench(out: Path, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(BIN / "hydro-bench"), "--policies",
                           "edobc,fuzzy,best_fixed,oracle_const", "--out", str(out),
                           "--no-figures", *args], capture_output=True, text=True, timeout=900)


@pytest.mark.slow  # 19 s (a Ray cluster starts and stops); the in-process Ray Ctrl-C runs by default
def test_ctrl_c_during_a_ray_run_exits_130_and_leaves_no_ray_process(tmp_path: Path) -> None:
    """A real local Ray cluster (2 workers): SIGINT while its jobs run ends hydro-bench
    with 130 within seconds of its own work; the previous results stay, and no Ray process is left."""
    pytest.importorskip("ray")
    from hydro_env.tools.hydro_bench import BenchRun, run

    out = tmp_path / "bench"
    run(BenchRun("edobc", "paper", out=out, figures=False, progress=False))  # the previous results
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    already = _ray_processes()
    err = tmp_path / "err.txt"
    with err.open("w") as stderr:
        proc = subprocess.Popen([str(BIN / "hydro-bench"), "--policies", "edobc,fuzzy,best_fixed",
                                 "--suite", "test", "--out", str(out), "--overwrite",
                                 "--no-figures", "--backend", "ray", "--jobs", "2"],
                                stdout=subprocess.DEVNULL, stderr=stderr)
        deadline = time.monotonic() + 300
        while "job/s]" not in err.read_text() and time.monotonic() < deadline:
            assert proc.poll() is None, err.read_text()
            time.sleep(0.2)
        time.sleep(1.0)  # jobs are running on both workers
        code, after, _ = proc_work.signal_and_reap(proc, signal.SIGINT)
    assert code == 130, err.read_text()[-2000:]
    # hydro-bench's own CPU seconds from the signal to its exit: the cancel and the cluster's
    # shutdown (proc_work: counted in work, which a loaded machine does not stretch)
    assert after < 15, after
    assert "is as it was before this run" in err.read_text()
    assert {p.name: p.read_bytes() for p in out.iterdir()} == before
    deadline = time.monotonic() + 120  # a wait for Ray's own processes to go, not a timing
    while _ray_processes() - already and time.monotonic() < deadline:
        time.sleep(0.5)
    assert not _ray_processes() - already


@pytest.mark.slow  # a Ray head, two suites on it and locally: about 3 min on 2 busy cores
def test_a_ray_cluster_gives_the_local_numbers(tmp_path: Path) -> None:
    """``ray start --head`` on loopback with 2 CPUs; hydro-bench --backend ray --address on
    the paper suite and on 64 test episodes writes the local run's metrics.csv byte for
    byte, and so do the grid engine on a 25-point grid and oracle_const's survey; then the
    cluster stops."""
    pytest.importorskip("ray")
    from hydro_env.baselines.oracle import grid_survey
    from hydro_env.benchmark.protocol import suite

    env = {**os.environ, "RAY_USAGE_STATS_ENABLED": "0"}
    start = subprocess.run([str(BIN / "ray"), "start", "--head", "--port=0", "--num-cpus=2",
                            "--include-dashboard=false", "--disable-usage-stats"],
                           capture_output=True, text=True, timeout=300, env=env)
    found = re.search(r"ray start --address='([^']+)'", start.stdout + start.stderr)
    assert start.returncode == 0 and found, start.stdout + start.stderr
    address = found.group(1)
    try:
        for name, args in (("paper", ["--suite", "paper"]),
                           ("test64", ["--suite", "test", "--episodes", "64"])):
            local = _bench(tmp_path / f"{name}_local", *args, "--jobs", "2")
            remote = _bench(tmp_path / f"{name}_ray", *args, "--backend", "ray", "--address",
                            address)
            assert local.returncode == 0 and remote.returncode == 0, remote.stderr[-2000:]
            assert "running on the Ray cluster at" in remote.stderr
            assert (tmp_path / f"{name}_ray" / "metrics.csv").read_bytes() == \
                (tmp_path / f"{name}_local" / "metrics.csv").read_bytes()
        with RayExecutor(address=address) as cluster:
            remote_grid = _grid(executor=cluster)
            entries = [(sc, seeds[:2]) for sc, seeds in suite("test")[:2]]
            remote_survey = grid_survey(entries, progress=False, executor=cluster)
        for metric, values in _grid().items():
            assert np.array_equal(values, remote_grid[metric]), metric
        assert grid_survey(entries, progress=False) == remote_survey
    finally:
        subprocess.run([str(BIN / "ray"), "stop", "--force"], capture_output=True, timeout=120)


def test_an_address_where_nothing_listens_is_one_line_at_once(
        capsys: pytest.CaptureFixture[str]) -> None:
    """--address 127.0.0.1:1 (a local port with no server) made ray.init retry for ever with
    Ctrl-C held; a bounded TCP probe refuses it first, in one line and exit 2."""
    from hydro_env.benchmark.executor import BackendUnavailable, probe_address
    from hydro_env.tools.hydro_bench import main as bench_main

    with pytest.raises(BackendUnavailable, match="cannot reach the Ray cluster at 127.0.0.1:1"):
        probe_address("127.0.0.1:1")
    probe_address("auto")  # left to Ray
    pytest.importorskip("ray")
    assert bench_main(["--policies", "edobc", "--suite", "paper", "--out", "/tmp/never-made",
                       "--backend", "ray", "--address", "127.0.0.1:1"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert "cannot reach the Ray cluster at 127.0.0.1:1" in err[-1]


_SILENT_SERVER = """
import socket, sys, time
s = socket.socket()
s.bind(("127.0.0.1", 0))
s.listen(8)
print(s.getsockname()[1], flush=True)
held = []
while True:
    c, _ = s.accept()
    held.append(c)  # never answers
    print("accepted", flush=True)
"""


def test_ctrl_c_ends_a_connection_to_an_address_that_never_answers(tmp_path: Path) -> None:
    """A port that accepts and never speaks Ray: while ray.init waits for a cluster there
    (it gives up after half a minute or more), SIGINT ends hydro-bench with 130 and no
    traceback (ray.init held Ctrl-C for more than 90 s before)."""

    pytest.importorskip("ray")
    server = subprocess.Popen([sys.executable, "-c", _SILENT_SERVER], stdout=subprocess.PIPE,
                              text=True)
    try:
        assert server.stdout is not None
        port = int(server.stdout.readline())
        bench = subprocess.Popen(
            [sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies", "edobc",
             "--suite", "paper", "--out", str(tmp_path / "r"), "--no-figures",
             "--backend", "ray", "--address", f"127.0.0.1:{port}"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        assert server.stdout.readline().strip() == "accepted"  # the probe passed
        assert bench.stderr is not None
        seen = b""
        while b"Failed to connect to GCS" not in seen:  # Ray's own note, 5 s into ray.init
            chunk = bench.stderr.read1(256)
            if not chunk:
                # Ray 2.61 may refuse such an address at once (its token-authentication
                # check fails on a peer that never speaks): then there is no wait to cut,
                # and the refusal must be hydro-bench's one line and exit 2, no traceback
                err = seen.decode(errors="replace")
                assert bench.wait(timeout=60) == 2, err[-2000:]
                lines = err.strip().splitlines()
                assert "Traceback" not in err and len(lines) == 1, err[-2000:]
                assert f"cannot reach the Ray cluster at 127.0.0.1:{port}" in lines[0]
                return
            seen += chunk
        bench.send_signal(signal.SIGINT)
        _, rest = bench.communicate(timeout=60)  # a guard against a hang, not a speed claim
        err = (seen + rest).decode(errors="replace")
        assert bench.returncode == 130, err[-2000:]
        assert "Traceback" not in err and "interrupted" in err
        # it ended inside the wait, not when Ray gave up on the cluster half a minute later
        assert "Failed to get cluster ID" not in err
    finally:
        server.kill()
        server.wait()
