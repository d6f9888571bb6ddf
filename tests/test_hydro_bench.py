"""hydro-bench: end to end on a tiny suite, statistics, the score, bad input."""

from __future__ import annotations

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import gymnasium as gym
import numpy as np
import proc_work
import pytest
import yaml

from hydro_env.agents.policies import build_policy
from hydro_env.benchmark.stats import bootstrap_ci
from hydro_env.metrics import METRIC_NAMES
from hydro_env.tools import hydro_bench
from hydro_env.tools.hydro_bench import main, parse_policies

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture()
def tiny_suite(tmp_path: Path) -> Path:
    folder = tmp_path / "suite"
    folder.mkdir()
    for name, v, steps in (("tiny_a", 0.02, [[0.0, -1.0], [1.0, -0.7]]),
                           ("tiny_b", 0.04, [[0.0, -2.0]])):
        (folder / f"{name}.yaml").write_text(yaml.safe_dump({
            "name": name, "duration": 2.0, "velocity": {"kind": "constant", "value": v},
            "load": {"steps": steps, "ramp": 0.05}}))
    return folder


def direct_rollout(spec_text: str, scenario: Path, seed: int) -> dict[str, float]:
    policy, kwargs = build_policy(parse_policies(spec_text)[0])
    env = gym.make("HydroImpedance-v2", scenario=str(scenario), **kwargs)
    obs, _ = env.reset(seed=seed)
    while True:
        a = np.zeros(2, np.float32) if policy is None else policy.predict(obs)[0]
        obs, _, term, trunc, info = env.step(a)
        if term or trunc:
            return info["metrics"]


def test_end_to_end(tiny_suite: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out"
    code = main(["--policies", "fuzzy,fixed:300,1.5e6,edobc", "--suite", str(tiny_suite),
                 "--seeds", "2", "--jobs", "2", "--out", str(out)])
    assert code == 0
    printed = capsys.readouterr().out
    assert "| fuzzy |" in printed and "**" in printed
    # the terminal gets the headline, the mean and the objectives in at most 100 columns, and
    # is told which references were added and why; every metric is in the files
    assert max(len(line) for line in printed.splitlines()) <= hydro_bench.TERMINAL_WIDTH, [
        line for line in printed.splitlines() if len(line) > hydro_bench.TERMINAL_WIDTH]
    assert "Added to every run: oracle_const (each episode's best constant" in printed
    assert "fuzzy (the paper" not in printed  # asked for, not added
    assert "velocity_rmse_mm_s" in (out / "report.md").read_text()
    with (out / "metrics.csv").open() as fh:
        reader = csv.DictReader(fh)
        assert reader.fieldnames == ["policy", "scenario", "seed", *METRIC_NAMES]
        rows = list(reader)
    assert len(rows) == 4 * 2 * 2  # oracle_const joins every run: the 100 of the score
    specs = {"fuzzy": "fuzzy", "fixed:300,1.5e+06": "fixed:300,1.5e6", "edobc": "edobc"}
    for row in rows:
        if row["policy"] == "oracle_const":
            continue
        ref = direct_rollout(specs[row["policy"]], tiny_suite / f"{row['scenario']}.yaml",
                             int(row["seed"]))
        for m in METRIC_NAMES:
            assert float(row[m]) == pytest.approx(ref[m], rel=1e-9, abs=1e-12), (row["policy"], m)
    # the oracle is the cheapest constant of its grid on each episode: no constant beats it
    oracle = {(r["scenario"], r["seed"]): float(r["total_cost"]) for r in rows
              if r["policy"] == "oracle_const"}
    for r in rows:
        if r["policy"] == "fixed:300,1.5e+06":
            assert oracle[(r["scenario"], r["seed"])] <= float(r["total_cost"])
    summary = list(csv.DictReader((out / "summary.csv").open()))
    assert [r["policy"] for r in summary] == ["fuzzy", "fixed:300,1.5e+06", "edobc",
                                              "oracle_const"]
    score = {r["policy"]: float(r["score"]) for r in summary}
    assert score["fuzzy"] == pytest.approx(0.0, abs=1e-9)
    assert score["oracle_const"] == pytest.approx(100.0)
    assert "total_cost_ci_low" in summary[0] and "total_cost_iqm" in summary[0]
    report = (out / "report.md").read_text()
    assert "95 % bootstrap CI" in report
    for png in ("traces_tiny_a.png", "traces_tiny_b.png", "pareto.png"):
        assert (out / png).stat().st_size > 10_000


def test_bootstrap_ci_coverage() -> None:
    """On samples of a known distribution the 95 % interval covers the mean ~95 % of the time."""
    rng = np.random.default_rng(11)
    trials, hits = 400, 0
    for k in range(trials):
        x = rng.exponential(2.0, size=60)  # skewed, like episode costs; true mean 2
        _, lo, hi = bootstrap_ci(x, n_resamples=2000, seed=k)
        hits += lo <= 2.0 <= hi
    coverage = hits / trials
    print(f"coverage {coverage:.3f}")
    assert 0.90 <= coverage <= 0.98
    m, lo, hi = bootstrap_ci([1.0, 2.0, 3.0, 4.0])
    assert m == 2.5 and lo < m < hi
    with pytest.raises(ValueError):
        bootstrap_ci([])


@pytest.mark.parametrize(("args", "needle"), [
    (["--policies", "fuzzy,magic"], "magic"),
    (["--policies", "nothere.zip"], "nothere.zip"),
    (["--policies", "fixed:0.5,1e6"], "fixed:0.5"),
    (["--suite", "paper_fig99"], "paper_fig99"),
    (["--suite", "missing.yaml"], "missing.yaml"),
])
def test_bad_input_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture[str], args: list[str],
                           needle: str) -> None:
    assert main([*args, "--out", str(tmp_path / "o"), "--no-figures"]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and err.startswith("hydro-bench:") and "\n" not in err


def test_existing_output_needs_overwrite(tiny_suite: Path, tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "exists"
    out.mkdir()
    args = ["--policies", "edobc", "--suite", str(tiny_suite / "tiny_b.yaml"), "--out", str(out),
            "--no-figures"]
    assert main(args) == 2
    assert "--overwrite" in capsys.readouterr().err
    assert main([*args, "--overwrite"]) == 0


def test_interrupt_leaves_the_folder_as_it_was(tiny_suite: Path, tmp_path: Path,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    calls = {"n": 0}
    original = hydro_bench.run_job

    def flaky(job):  # noqa: ANN001, ANN202
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return original(job)

    monkeypatch.setattr(hydro_bench, "run_job", flaky)
    out = tmp_path / "out"
    code = main(["--policies", "edobc,fuzzy", "--suite", str(tiny_suite), "--out", str(out),
                 "--no-figures"])
    assert code == 130
    assert not out.exists()  # nothing was swapped in
    assert sorted(p.name for p in tmp_path.iterdir()) == ["suite"]  # no temporary or lock left


def _bench_cmd(suite: Path, out: Path, *extra: str) -> list[str]:
    return [sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies", "edobc,fuzzy",
            "--suite", str(suite), "--out", str(out), "--no-figures", *extra]


def _folder_state(out: Path) -> dict[str, str]:
    return {p.name: p.read_text() for p in sorted(out.iterdir())} if out.exists() else {}


def _kill_at_moments(tiny_suite: Path, tmp_path: Path, sig: int, moments: int) -> None:
    """``sig`` at ``moments`` moments of an --overwrite run over an existing folder: each
    time the folder is entirely the old run or entirely a new one, the exit code is the
    signal's (130 for SIGINT, 143 for SIGTERM; 0 if the run finished first) within 5 s of
    the command's own CPU time (proc_work), and no temporary folder or lock is left."""
    out = tmp_path / "res"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    subprocess.run(_bench_cmd(tiny_suite, out), env=env, check=True, capture_output=True,
                   timeout=300)
    t0 = time.perf_counter()
    subprocess.run(_bench_cmd(tiny_suite, out, "--overwrite"), env=env, check=True,
                   capture_output=True, timeout=300)
    full = time.perf_counter() - t0
    old = _folder_state(out)  # the timed run replaced the first one
    interrupted = 0
    code_of = {signal.SIGINT: 130, signal.SIGTERM: 143}[sig]
    for k in range(moments):
        proc = subprocess.Popen(_bench_cmd(tiny_suite, out, "--overwrite"), env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        time.sleep(full * (0.1 + 0.9 * k / moments))
        code, after, err = proc_work.signal_and_reap(proc, sig)
        assert after < 5.0, err[-2000:]  # CPU seconds from the signal to the exit
        # the tool's own code; -sig if the signal came while Python was still importing,
        # before the handlers are set
        assert code in (0, code_of, -sig), code
        interrupted += code != 0
        state = _folder_state(out)
        assert set(state) == set(old)  # a complete run, never a mixture of files
        assert state["metrics.csv"] == old["metrics.csv"]  # every row there (runs are seeded)
        if code == code_of and "complete results" not in err:
            assert state == old, err  # untouched, report.md (with its run time) included
        # -sig: the signal's default action, before the handlers are set (no run yet) or
        # while the interpreter shuts down after the run (in place): complete either way
        old = state
        assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []
    assert interrupted >= moments // 3


def test_sigint_at_any_moment_leaves_the_old_or_the_new_run(tiny_suite: Path,
                                                            tmp_path: Path) -> None:
    """SIGINT at five moments: entirely the old run or entirely a new one (_kill_at_moments;
    20 of each signal in the slow run)."""
    _kill_at_moments(tiny_suite, tmp_path, signal.SIGINT, 5)


@pytest.mark.slow  # 11 s; the SIGINT twin above runs in the default run
def test_sigterm_at_any_moment_leaves_the_old_or_the_new_run(tiny_suite: Path,
                                                             tmp_path: Path) -> None:
    """SIGTERM (kill, timeout, docker stop) at three moments: handled as Ctrl-C, exit 143."""
    _kill_at_moments(tiny_suite, tmp_path, signal.SIGTERM, 3)


@pytest.mark.slow
@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_either_signal_at_twenty_moments(tiny_suite: Path, tmp_path: Path, sig: int) -> None:
    _kill_at_moments(tiny_suite, tmp_path, sig, 20)


def test_a_second_concurrent_run_is_refused(tiny_suite: Path, tmp_path: Path) -> None:
    out = tmp_path / "res"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    first = subprocess.Popen(_bench_cmd(tiny_suite, out), env=env, stdout=subprocess.DEVNULL,
                             stderr=subprocess.PIPE, text=True)
    lock = tmp_path / ".res.lock"
    deadline = time.perf_counter() + 60
    while not lock.exists() and first.poll() is None and time.perf_counter() < deadline:
        time.sleep(0.05)
    # the first run holds its lock, stopped, while the second starts: on a quiet machine the
    # tiny suite's run could otherwise end before the second's imports do
    first.send_signal(signal.SIGSTOP)
    try:
        second = subprocess.run(_bench_cmd(tiny_suite, out, "--overwrite"), env=env,
                                capture_output=True, text=True, timeout=300)
    finally:
        first.send_signal(signal.SIGCONT)
    assert first.wait(timeout=300) == 0
    assert second.returncode == 2 and "being written by process" in second.stderr
    assert {"metrics.csv", "summary.csv", "report.md"} <= set(_folder_state(out))


@pytest.mark.skipif(not proc_work.AVAILABLE, reason="reads the CPU time in /proc")
def test_ctrl_c_with_two_jobs_ends_within_a_second_of_work(tiny_suite: Path, tmp_path: Path
                                                           ) -> None:
    """--jobs 2: SIGINT while the workers compute ends hydro-bench within 1 s of CPU time (its
    own and its reaped workers': proc_work), exit 130."""
    out = tmp_path / "res"
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    cmd = [sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies", "edobc", "--suite",
           "test", "--jobs", "2", "--out", str(out), "--no-figures"]  # minutes of work
    proc = subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    time.sleep(5.0)  # into the jobs: the test suite's oracle table is stored
    assert proc.poll() is None
    code, after, err = proc_work.signal_and_reap(proc, signal.SIGINT)
    print(f"CPU time from SIGINT to exit: {after:.3f} s")
    assert after < 1.0, err
    assert code in (130, -signal.SIGINT), err
    assert not out.exists() and [p.name for p in tmp_path.iterdir()] == ["suite"]


def _pendulum_model(tmp_path: Path) -> Path:
    """A PPO model for Pendulum-v1 (another observation space), with a sidecar."""
    from stable_baselines3 import PPO

    model = PPO("MlpPolicy", "Pendulum-v1", n_steps=64, batch_size=64, n_epochs=1,
                policy_kwargs={"net_arch": [4]}, seed=0)
    path = tmp_path / "pendulum.zip"
    model.save(str(path))
    path.with_suffix(".yaml").write_text("algo: ppo\nresidual: false\n")
    return path


@pytest.mark.parametrize("case", ["corrupt_zip", "pendulum", "no_sidecar", "yaml_syntax",
                                  "bad_distribution", "out_is_file", "short_scenario"])
def test_every_bad_input_is_found_before_computing(case: str, tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str],
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    """Exit 2 with one line, before any simulation and without creating any folder."""

    def computing(*args: object, **kwargs: object) -> None:
        raise AssertionError("the run computed before its inputs were checked")

    monkeypatch.setattr(hydro_bench, "_run_into", computing)
    out = tmp_path / "out"
    policies, suite = "edobc", "paper_fig11"
    if case == "corrupt_zip":
        (tmp_path / "bad.zip").write_bytes(b"not a zip at all")
        (tmp_path / "bad.yaml").write_text("algo: ppo\n")
        policies, needle = str(tmp_path / "bad.zip"), "bad.zip"
    elif case == "pendulum":
        policies, needle = str(_pendulum_model(tmp_path)), "(13,)"
    elif case == "no_sidecar":
        import shutil

        shutil.copy(ROOT / "models" / "ppo_scheduler.zip", tmp_path / "lone.zip")
        policies, needle = str(tmp_path / "lone.zip"), "sidecar"
    elif case == "yaml_syntax":
        (tmp_path / "broken.yaml").write_text("name: broken\nduration: [1, \n")
        suite, needle = str(tmp_path / "broken.yaml"), "not valid YAML"
    elif case == "bad_distribution":
        (tmp_path / "dist.yaml").write_text(yaml.safe_dump(
            {"name": "dist", "duration": 5.0, "randomize": {"plant": {"Ps": 0.5}}}))
        suite, needle = str(tmp_path / "dist.yaml"), "randomize.plant.Ps"
    elif case == "out_is_file":
        out.write_text("a file")
        needle = "not a directory"
    else:
        (tmp_path / "short.yaml").write_text(yaml.safe_dump(
            {"name": "short", "duration": 0.005, "velocity": {"kind": "constant", "value": 0.02},
             "load": {"value": -1.0}}))
        suite, needle = str(tmp_path / "short.yaml"), "shorter than one scheduler step"
    before = sorted(p.name for p in tmp_path.iterdir())
    code = main(["--policies", policies, "--suite", suite, "--out", str(out), "--no-figures"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and needle in err and "\n" not in err, err
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # nothing created


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write anywhere")
def test_an_unwritable_output_is_found_before_computing(tmp_path: Path,
                                                        capsys: pytest.CaptureFixture[str]) -> None:
    locked = tmp_path / "ro"
    locked.mkdir()
    locked.chmod(0o500)
    try:
        assert main(["--policies", "edobc", "--suite", "paper_fig11", "--out",
                     str(locked / "out"), "--no-figures"]) == 2
        assert "not writable" in capsys.readouterr().err
    finally:
        locked.chmod(0o700)


def test_tradeoff_off_counts_and_dominance_hold_their_definitions(
        tiny_suite: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """The trade-off table's off counts and the per-scenario dominance follow the protocol's
    definitions, recomputed here from metrics.csv and from a fresh run of the grid."""
    from hydro_env.action import ActionMap
    from hydro_env.baselines.grid import constant_actions, grid_metrics, wide_pairs
    from hydro_env.baselines.oracle import GRID_B, GRID_M
    from hydro_env.benchmark.protocol import DOMINANCE_MARGIN, impedance_off

    out = tmp_path / "out"
    assert main(["--policies", "fuzzy,fixed:3000,1e8,best_fixed", "--suite", str(tiny_suite),
                 "--seeds", "2", "--out", str(out), "--no-figures", "--dominance"]) == 0
    printed = capsys.readouterr().out
    assert hydro_bench.DOMINANCE_HEADING in printed  # asked for; the trade-offs: report.md
    assert hydro_bench.TRADEOFF_HEADING in (out / "report.md").read_text()
    rows = list(csv.DictReader((out / "metrics.csv").open()))
    assert {r["policy"] for r in rows} >= {"edobc", "fuzzy", "oracle_const"}  # references
    summary = {r["policy"]: r for r in csv.DictReader((out / "summary.csv").open())}
    key = lambda r: (r["scenario"], int(r["seed"]))  # noqa: E731
    edobc = {key(r): float(r["force_violation_rms_kN"]) for r in rows if r["policy"] == "edobc"}
    for p, s in summary.items():
        mine = {key(r): float(r["force_violation_rms_kN"]) for r in rows if r["policy"] == p}
        ks = sorted(edobc)
        want = impedance_off([mine[k] for k in ks], [edobc[k] for k in ks])
        assert (int(s["impedance_off"]), int(s["off_eligible"])) == want, p
    # holding the impedance off (b_c = 1e8) keeps EDOBC's violation: off wherever eligible
    off, eligible = int(summary["fixed:3000,1e+08"]["impedance_off"]), int(
        summary["fixed:3000,1e+08"]["off_eligible"])
    assert eligible > 0 and off == eligible
    # every "dominated" cell: that constant's objectives are lower by more than the margin;
    # every "none" cell: no constant of the grid is
    amap = ActionMap.named("wide")
    pairs = wide_pairs(amap, GRID_M, GRID_B)
    dom = list(csv.DictReader((out / "dominance.csv").open()))
    assert {d["scenario"] for d in dom} == {"tiny_a", "tiny_b"}
    for label in ("tiny_a", "tiny_b"):
        res = grid_metrics(str(tiny_suite / f"{label}.yaml"), [0, 1],
                           constant_actions(pairs, amap))
        # the objectives: the normalized RMS of the scenario's means of the cost's terms
        gv, gf = np.sqrt(res["velocity_term"].mean(0)), np.sqrt(res["force_term"].mean(0))
        for d in (d for d in dom if d["scenario"] == label):
            v, f = float(d["velocity_nrms"]), float(d["force_nrms"])
            beats = (gv < (1 - DOMINANCE_MARGIN) * v) & (gf < (1 - DOMINANCE_MARGIN) * f)
            assert (d["dominated"] == "True") == bool(beats.any()), (label, d["policy"])
            if beats.any():
                j = pairs.index((float(d["m_c"]), float(d["b_c"])))
                assert beats[j] and int(d["n_dominating"]) == int(beats.sum())


def test_a_model_file_never_takes_a_reference_name(tmp_path: Path) -> None:
    """A model saved as fuzzy.zip or oracle_const.zip is named by its path: the rows of
    the score's references stay the built-ins."""
    import shutil

    from hydro_env.agents import shipped_model_path
    from hydro_env.agents.model_files import sidecar_path

    src = shipped_model_path("ppo")
    for name in ("fuzzy", "oracle_const", "edobc", "ppo"):
        target = tmp_path / "hij" / f"{name}.zip"
        target.parent.mkdir(exist_ok=True)
        shutil.copyfile(src, target)
        shutil.copyfile(sidecar_path(src), sidecar_path(target))
        specs = parse_policies(f"edobc,{target}")
        model = [s for s in specs if s.kind == "model"]
        assert len(model) == 1 and model[0].name == str(target)
        refs = {s.name: s.kind for s in specs if s.kind != "model"}
        assert refs == {"edobc": "edobc", "fuzzy": "fuzzy", "oracle_const": "oracle_const"}


def test_overwrite_never_replaces_an_input_or_a_folder_no_tool_wrote(
        tiny_suite: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    """--overwrite onto the folder of the model being benchmarked, onto the suite being
    run, onto the user's own folder, onto the working directory or through a symbolic
    link: exit 2 and one line before anything is computed, every file as it was."""
    import shutil

    from hydro_env.agents import shipped_model_path
    from hydro_env.agents.model_files import sidecar_path

    runs = tmp_path / "runs" / "x"
    runs.mkdir(parents=True)
    src = shipped_model_path("ppo")
    shutil.copyfile(src, runs / "model.zip")
    shutil.copyfile(sidecar_path(src), runs / "model.yaml")
    (runs / "NOTES.md").write_text("mine")
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "NOTES.md").write_text("mine")
    (tmp_path / "link").symlink_to(mine)
    (tmp_path / "dangling").symlink_to(tmp_path / "nowhere")

    def snapshot() -> dict[str, bytes]:
        return {str(p): p.read_bytes() for p in sorted(tmp_path.rglob("*"))
                if p.is_file() and not p.is_symlink()}

    before = snapshot()
    cases = [
        (["--policies", str(runs / "model.zip"), "--suite", str(tiny_suite), "--out", str(runs)],
         "input of this run"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", str(tiny_suite)],
         "input of this run"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", str(mine)],
         "was not written by"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", str(tmp_path / "link")],
         "symbolic link"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", str(tmp_path / "dangling")],
         "symbolic link"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", "."], "folder name"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", str(tmp_path)],
         "working directory"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", "x" * 300], "longer than"),
        (["--policies", "fuzzy", "--suite", str(tiny_suite), "--out", "/proc/x/y"], "/proc"),
    ]
    monkeypatch.chdir(tmp_path)
    for argv, message in cases:
        assert main([*argv, "--overwrite", "--no-figures"]) == 2, argv
        err = capsys.readouterr().err.strip()
        assert len(err.splitlines()) == 1 and message in err, (argv, err)
        assert snapshot() == before, argv
    assert not (tmp_path / "nowhere").exists()


@pytest.mark.slow  # a timing: on a busy 2-core host even CPU time stretches (7.2 s seen)
@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads the CPU time in /proc")
def test_no_five_seconds_of_work_pass_without_a_word(tmp_path: Path) -> None:
    """hydro-bench on the paper suite with --jobs 1 says what it does: between two writes to
    stderr (a stage's line or a bar's step) at most 5 s of its own work pass. The gaps are
    counted in the command's CPU time (one numba thread), so a busy machine, which
    stretches wall time, does not change them; the wall gaps are in the message."""
    import selectors

    env = {**os.environ, "PYTHONPATH": str(ROOT), "NUMBA_NUM_THREADS": "1"}
    proc = subprocess.Popen([sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies",
                             "fuzzy,best_fixed,ppo", "--suite", "paper", "--jobs", "1", "--out",
                             str(tmp_path / "b")], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE)
    assert proc.stderr is not None
    os.set_blocking(proc.stderr.fileno(), False)
    sel = selectors.DefaultSelector()
    sel.register(proc.stderr, selectors.EVENT_READ)
    marks = [(0.0, time.perf_counter(), b"(start)")]
    cpu = 0.0
    while proc.poll() is None:
        with_data = sel.select(timeout=0.1)
        try:
            cpu = proc_work.cpu_seconds(proc.pid)
        except (FileNotFoundError, ProcessLookupError):
            break
        if with_data and (data := proc.stderr.read()):
            marks.append((cpu, time.perf_counter(), data[-80:]))
    rest = proc.stderr.read() or b""
    assert proc.wait(timeout=60) == 0, rest.decode(errors="replace")[-2000:]
    gaps = [(b[0] - a[0], b[1] - a[1], a[2]) for a, b in zip(marks, marks[1:], strict=False)]
    worst = max(gaps)
    assert worst[0] < 5.0, (f"{worst[0]:.1f} s of work ({worst[1]:.1f} s of wall time) after "
                            f"{worst[2].decode(errors='replace')!r}")
    assert len(marks) > 20  # the stages and the bars did write


def test_trace_figures_have_stable_colours_and_one_legend_outside() -> None:
    """Each policy has its colour of every figure, the references are drawn under the
    others, and the one legend sits outside every panel."""
    import matplotlib.colors as mcolors
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from hydro_env import run_scenario
    from hydro_env.benchmark.plotting import policy_color, trace_figure

    tr = run_scenario("paper_fig11", schedule=(550.0, 2.4e6)).traces
    runs = {"ppo": tr, "oracle_const": tr, "fuzzy": tr}
    fig = trace_figure(runs, "three runs")
    FigureCanvasAgg(fig).draw()
    assert all(ax.get_legend() is None for ax in fig.axes)
    (legend,) = fig.legends
    box = legend.get_window_extent()
    assert not any(box.overlaps(ax.get_window_extent()) for ax in fig.axes)
    lines = [ln for ln in fig.axes[1].get_lines() if ln.get_label() in runs]
    assert [ln.get_label() for ln in lines] == ["oracle_const", "ppo", "fuzzy"]
    assert all(mcolors.same_color(ln.get_color(), policy_color(ln.get_label())) for ln in lines)
    assert {t.get_text() for t in legend.get_texts()} >= {"ppo", "fuzzy", "oracle_const", "F_Ld"}


def test_trace_policies_choose_a_subset_of_the_run(tiny_suite: Path, tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    specs = parse_policies("fuzzy,best_fixed")
    assert hydro_bench._traced(specs, None) == {s.name for s in specs}
    assert hydro_bench._traced(specs, "fuzzy") == {"fuzzy"}
    assert main(["--policies", "fuzzy,best_fixed", "--suite", str(tiny_suite), "--out",
                 str(tmp_path / "o"), "--trace-policies", "fuzzy,ppo"]) == 2
    err = capsys.readouterr().err.strip()
    assert "--trace-policies: ppo: not among this run's policies" in err and "\n" not in err
    assert not (tmp_path / "o").exists()


@pytest.fixture()
def small_test_suite(monkeypatch: pytest.MonkeyPatch) -> None:
    """The ``test`` suite cut to two episodes each of Fig. 11 and of the train draws (its
    stored per-preference tables hold them)."""
    from hydro_env.benchmark import protocol

    full = protocol.suite
    monkeypatch.setattr(protocol, "suite", lambda name: [
        (sc, seeds[:2]) for sc, seeds in full(name) if sc in ("paper_fig11", "train")])


def test_preferences_section_replays_the_stored_baselines(small_test_suite: None, tmp_path: Path,
                                                          capsys: pytest.CaptureFixture[str]) -> None:
    """--preferences: at each preference, best_fixed_per_preference and oracle_const cost
    per episode what the stored tables say, a preference-free policy costs its terms at
    that preference, and the fronts file holds every policy's points and hypervolume."""
    from hydro_env.benchmark.protocol import PREFERENCES
    from hydro_env.metrics import cost_at
    from hydro_env.tools.hydro_bench_preferences import BEST_FIXED, ORACLE
    from hydro_env.yaml_files import read_yaml

    out = tmp_path / "out"
    assert main(["--policies", "fuzzy", "--suite", "test", "--out", str(out), "--preferences",
                 "--trace-policies", "fuzzy"]) == 0
    printed = capsys.readouterr().out
    assert "## Per preference" in printed and "### Hypervolume" in printed
    with (out / "preferences_metrics.csv").open() as fh:
        rows = list(csv.DictReader(fh))
    with (out / "metrics.csv").open() as fh:
        main_rows = {(r["policy"], r["scenario"], r["seed"]): r for r in csv.DictReader(fh)}
    table = read_yaml(ROOT / "configs" / "preferences_test.yaml")
    for block in table["per_preference"]:
        preference = float(block["preference"])
        stored = {(e["scenario"], str(e["seed"])): e for e in block["episodes"]}
        mine = [r for r in rows if float(r["preference"]) == preference]
        # fuzzy and edobc (a reference of every run), best_fixed_per_preference, oracle_const
        assert len(mine) == 4 * 4
        for r in mine:
            e = stored[(r["scenario"], r["seed"])]
            cost = float(r["total_cost"])
            if r["policy"] == BEST_FIXED:
                assert cost == pytest.approx(e["best_fixed_cost"], rel=1e-9)
            elif r["policy"] == ORACLE:
                assert cost == pytest.approx(e["total_cost"], rel=1e-9)
            else:
                terms = {k: float(v) for k, v in main_rows[(r["policy"], r["scenario"], r["seed"])].items()
                         if k not in ("policy", "scenario", "seed")}
                assert cost == pytest.approx(cost_at(terms, preference), rel=1e-9)
    fronts = read_yaml(out / "fronts.yaml")
    assert [p["preference"] for p in fronts["policies"][BEST_FIXED]["points"]] == list(PREFERENCES)
    assert len(fronts["policies"]["fuzzy"]["points"]) == 1
    assert set(fronts["scenarios"]) == {"paper_fig11"}
    for pol in fronts["policies"].values():
        hv, lo, hi = pol["hypervolume"]
        assert lo <= hv <= hi
    assert (out / "fronts_test.png").is_file() and (out / "fronts_test_paper_fig11.png").is_file()
    with (out / "preferences.csv").open() as fh:
        summary = list(csv.DictReader(fh))
    opened = {float(b["preference"]): b["open"] for b in table["per_preference"]}
    for r in summary:
        assert (r["open"] == "True") == opened[float(r["preference"])]
        if r["policy"] == BEST_FIXED:
            assert float(r["vs_best_fixed"]) == 1.0


@pytest.mark.parametrize(("args", "needle"), [
    (["--preferences", "--suite", "paper"], "stored per-preference baselines"),
    (["--preferences", "--suite", "test", "--rate", "1000"], "--rate 100"),
])
def test_preferences_need_a_stored_suite_at_100_hz(tmp_path: Path, capsys: pytest.CaptureFixture[str],
                                                   args: list[str], needle: str) -> None:
    assert main(["--policies", "fuzzy", *args, "--out", str(tmp_path / "o"), "--no-figures"]) == 2
    err = capsys.readouterr().err.strip()
    assert needle in err and err.startswith("hydro-bench:") and "\n" not in err


@pytest.mark.slow  # 40 s; the section's machinery: test_preferences_section_replays_the_stored_baselines
def test_a_conditioned_policy_turns_the_preferences_on_and_runs_at_each(
        small_test_suite: None, tmp_path: Path) -> None:
    """The shipped conditioned scheduler: hydro-bench runs the per-preference section by
    itself, and reruns it at each preference (its points differ), while its main rows run
    at the default weights."""
    out = tmp_path / "out"
    assert main(["--policies", "ppo_preference", "--suite", "test", "--out", str(out),
                 "--no-figures"]) == 0
    with (out / "preferences_metrics.csv").open() as fh:
        rows = [r for r in csv.DictReader(fh) if r["policy"] == "ppo_preference"]
    with (out / "metrics.csv").open() as fh:
        main_rows = [r for r in csv.DictReader(fh) if r["policy"] == "ppo_preference"]
    at = {preference: sorted((r["scenario"], r["seed"], r["force_violation_rms_kN"]) for r in rows
                      if float(r["preference"]) == preference) for preference in (0.1, 0.5, 0.9)}
    assert at[0.1] != at[0.9]  # another preference, another episode
    default = sorted((r["scenario"], r["seed"], r["force_violation_rms_kN"]) for r in main_rows)
    assert default == at[0.5]  # the main rows: lambda = 0.5, the default weights


def test_trace_pages_show_four_policies_then_all() -> None:
    """The first page holds the paper's table, best_fixed, the shipped agent and EDOBC, in
    that order, where the run has them; the second every policy; four or fewer: one page."""
    from hydro_env.benchmark.plotting import trace_pages

    run = ["edobc", "fuzzy", "best_fixed_paper", "best_fixed", "switching", "ppo", "oracle_const"]
    assert trace_pages(run) == [["fuzzy", "best_fixed", "ppo", "edobc"], run]
    assert trace_pages(["fuzzy", "ppo"]) == [["fuzzy", "ppo"]]
    five = ["a", "b", "c", "d", "e"]
    assert trace_pages(five) == [five[:4], five]


def test_trace_figure_flags_the_valve_limit_and_titles_plainly() -> None:
    """Panel (e) draws the ±u_max lines and says how long each run sat at the limit; the
    title of a paper figure is plain ("Fig. 11: load step ... V, 20 mm/s")."""
    from hydro_env import run_scenario
    from hydro_env.benchmark.plotting import scenario_title, trace_figure

    tr = dict(run_scenario("paper_fig11", schedule=(550.0, 2.4e6)).traces)
    assert scenario_title("paper_fig11") == "Fig. 11: load step -1 → -0.7 → -1 V, 20 mm/s"
    clipped = dict(tr)
    clipped["valve"] = np.where(np.arange(len(tr["valve"])) < 7, 10.0, tr["valve"])
    fig = trace_figure({"fuzzy": tr, "ppo": clipped}, scenario_title("paper_fig11"))
    valve = fig.axes[4]
    assert sorted(ln.get_ydata()[0] for ln in valve.get_lines() if ln.get_label().startswith("_")
                  and len(set(ln.get_ydata())) == 1)[-1] == 10.0
    note = next(t.get_text() for t in valve.texts)
    assert "ppo 7 ms" in note and "fuzzy" not in note


def test_the_pareto_figure_keeps_to_the_region_of_interest_and_zooms_on_a_crowd() -> None:
    """Grid points far right are counted in a note, not drawn into the axes' range; two
    policies whose means nearly coincide get a zoom panel; every policy has its own marker;
    the arrow says which way is better; oracle_const is explained."""
    from hydro_env.benchmark.plotting import ORACLE_NOTE, pareto_figure, policy_marker
    from hydro_env.tools.fronts import grid_front

    gv = np.array([0.8, 2.0, 5.0, 10.0, 300.0, 600.0])
    gf = np.array([10.0, 6.0, 3.0, 0.3, 5.0, 6.0])
    ci = lambda m: (m, 0.9 * m, 1.1 * m)  # noqa: E731
    points = {"fuzzy": (ci(3.6), ci(6.9)), "switching": (ci(5.3), ci(5.28)),
              "ppo": (ci(5.4), ci(5.25)), "oracle_const": (ci(8.5), ci(3.9))}
    front = grid_front(gv, gf)
    fig = pareto_figure(gv, gf, front, points, "t")
    ax, zoom = fig.axes[0], fig.axes[1]
    assert ax.get_xlim()[1] < 300
    assert any("2 constants of the grid lie beyond" in t.get_text() for t in ax.texts)
    assert any("better" in t.get_text() for t in ax.texts)
    (x0, x1), (y0, y1) = zoom.get_xlim(), zoom.get_ylim()
    inside = [n for n, (v, f) in points.items() if x0 <= v[0] <= x1 and y0 <= f[0] <= y1]
    assert inside == ["switching", "ppo"]
    labels = [t.get_text() for t in fig.legends[0].get_texts()]
    assert ORACLE_NOTE in labels
    assert len({policy_marker(n) for n in points}) == len(points)
    single = pareto_figure(gv, gf, front, {"fuzzy": points["fuzzy"]}, "t")
    assert len(single.axes) == 1


def test_a_full_disk_is_one_line_and_leaves_the_target_as_it_was(tmp_path: Path) -> None:
    """A write that fails for want of space (here a file-size limit: ulimit -f) gave a
    traceback and exit 1; now one line that says where the run was writing, exit 2, and
    nothing left beside the target."""
    import resource

    def small_files() -> None:
        resource.setrlimit(resource.RLIMIT_FSIZE, (2048, 2048))

    out = subprocess.run([sys.executable, "-m", "hydro_env.tools.hydro_bench", "--policies",
                          "edobc", "--suite", "paper", "--out", str(tmp_path / "r"),
                          "--no-figures"], capture_output=True, text=True,
                         preexec_fn=small_files, check=False)
    assert out.returncode == 2, out.stderr[-2000:]
    last = out.stderr.strip().splitlines()[-1]
    assert "File too large" in last and f"writing the results for {tmp_path / 'r'}" in last
    assert "Traceback" not in out.stderr and sorted(tmp_path.iterdir()) == []


def test_the_headline_is_defined_where_the_scores_denominator_vanishes(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """On ``paper`` fuzzy (0.05847) costs less than oracle_const (0.0586): the normalized
    score's denominator is about zero, and best_fixed's score was 2.184e+04, in bold. Now
    the score is *undefined* there (NaN in summary.csv, no numpy warning) and the headline,
    the oracle ratio, is defined for every policy: in (0, 1.5], 1 for oracle_const."""
    import warnings

    from hydro_env.benchmark.protocol import oracle_ratio, score

    out = tmp_path / "x"
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert main(["--policies", "best_fixed", "--suite", "paper", "--episodes", "1",
                     "--no-figures", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "e+04" not in printed and "| undefined |" in (out / "report.md").read_text()
    summary = {r["policy"]: r for r in csv.DictReader((out / "summary.csv").open())}
    assert set(summary) == {"best_fixed", "edobc", "fuzzy", "oracle_const"}
    for p, r in summary.items():
        assert np.isnan(float(r["score"])), p
        assert 0.0 < float(r["oracle_ratio"]) <= 1.5, p
    assert float(summary["oracle_const"]["oracle_ratio"]) == 1.0
    assert list(summary["fuzzy"])[2] == "oracle_ratio"  # the first statistic of the table
    assert np.isnan(score(0.06, 0.05847, 0.0586)) and score(1.0, 2.0, 0.5) == pytest.approx(
        200.0 / 3)
    assert oracle_ratio([2.0, 2.0, 4.0, 1.0], [1.0, 1.0, 1.0, 1.0])[0] == pytest.approx(0.5)
    with pytest.raises(ValueError, match="non-negative"):
        oracle_ratio([-50.0, 1.0], [1.0, 1.0])
