"""The reference results: the stored table regenerated from the stored files, rliable's
aggregates against hand computations, the results format's checks, the run plan, and
seed_report on the same code."""

from __future__ import annotations

import csv
import importlib.util
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from hydro_env.benchmark import reference_results as reference
from hydro_env.benchmark import stats
from hydro_env.benchmark.protocol import suite as protocol_suite
from hydro_env.tools import reference_runs as tool
from hydro_env.tools import seed_report

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "results" / "reference"
STORED = ROOT / "docs" / "reference"


def test_the_command_reproduces_the_stored_table_and_the_readme_shows_it(tmp_path: Path) -> None:
    """``reference_runs report results/reference`` writes, from the stored files alone, the
    tables docs/reference/ holds, and docs/results.md's reference table is its short one."""
    code = tool.main(["report", str(RESULTS), "--out", str(tmp_path), "--no-figures"])
    assert code == 0
    for name in ("table.md", "readme_table.md"):
        assert (tmp_path / name).read_text() == (STORED / name).read_text(), name
    readme = (ROOT / "docs" / "results.md").read_text()
    block = readme.split("<!-- reference-table -->\n")[1].split("<!-- /reference-table -->")[0]
    assert block == (tmp_path / "readme_table.md").read_text()
    algos, _ = reference.load_results(RESULTS)
    # every seed configs/reference.yaml asks for is stored
    assert {k: len(a.runs) for k, a in algos.items()} == {
        a.label: a.seeds for a in tool.load_reference_config()}


SMALL = np.array([[0.1, 0.9, 0.5], [0.3, 0.7, 0.2], [0.8, 0.4, 0.6], [0.0, 1.2, 0.35]])


def test_the_aggregates_equal_hand_computations() -> None:
    """IQM: the mean of the middle half of the 12 sorted values; mean: of the task means;
    optimality gap: 1 minus the mean of the scores clipped at 1."""
    values = sorted(SMALL.ravel().tolist())
    iqm = sum(values[3:9]) / 6
    mean = sum(sum(SMALL[:, j]) / 4 for j in range(3)) / 3
    gap = 1 - sum(min(v, 1.0) for v in values) / 12
    got = stats.aggregates({"x": SMALL}, reps=500)["x"]
    assert got["iqm"][0] == pytest.approx(iqm, rel=1e-12)
    assert got["mean"][0] == pytest.approx(mean, rel=1e-12)
    assert got["optimality_gap"][0] == pytest.approx(gap, rel=1e-12)
    for point, low, high in got.values():
        assert low <= point <= high and low < high
    assert stats.aggregates({"x": SMALL}, reps=500) == {"x": got}  # seeded: the same again
    assert stats.mean_over_runs({"x": SMALL[:, 0]}, reps=500)["x"][0] == pytest.approx(0.3)


def test_the_vectorized_improvement_equals_rliables() -> None:
    from rliable import metrics

    rng = np.random.default_rng(0)
    for _ in range(300):
        x = rng.integers(0, 4, size=(rng.integers(1, 7), 4)).astype(float)
        y = rng.integers(0, 4, size=(rng.integers(1, 7), 4)).astype(float)
        assert stats.improvement(x, y) == pytest.approx(
            metrics.probability_of_improvement(x, y), abs=1e-12)
    # by hand: 3 of the 4 pairs of task 0 and both pairs of task 1, one a tie
    x, y = np.array([[2.0, 1.0], [3.0, 1.0]]), np.array([[1.0, 1.0], [2.5, 0.0]])
    assert stats.improvement(x, y) == pytest.approx((3 / 4 + (0.5 + 1) / 2 * 1) / 2)


def test_a_matrix_of_the_wrong_shape_or_with_nan_is_refused() -> None:
    with pytest.raises(ValueError, match="expected a \\(runs, tasks\\) matrix"):
        stats.aggregates({"x": np.ones(3)})
    with pytest.raises(ValueError, match="finite"):
        stats.aggregates({"x": np.array([[1.0, np.nan]])})
    with pytest.raises(ValueError, match="X has 2 tasks and Y 3"):
        stats.probability_of_improvement({"p": (np.ones((2, 2)), np.ones((1, 3)))})


def _small_results(tmp_path: Path, labels: tuple[str, ...] = ("ppo", "td3"),
                   seeds: int = 2) -> Path:
    """A copy of part of the stored results."""
    out = tmp_path / "results"
    shutil.copytree(RESULTS / "baselines", out / "baselines")
    for label in labels:
        for k in range(seeds):
            shutil.copytree(RESULTS / label / f"seed_{k}", out / label / f"seed_{k}")
    return out


def test_the_report_draws_the_curves_and_the_profiles(tmp_path: Path) -> None:
    folder = _small_results(tmp_path)
    text = reference.write_report(folder, tmp_path / "out", tool.stored_oracles(), reps=50)
    assert "| ppo | 2 |" in text and "| td3 | 2 |" in text
    for name in ("curves_validation.png", "profile_test.png", "profile_shift.png"):
        image = np.asarray(Image.open(tmp_path / "out" / name).convert("L"), dtype=float)
        assert image.shape[0] > 300 and image.std() > 10  # drawn, not blank


def _rewrite(path: Path, edit) -> None:
    with path.open(newline="") as fh:
        reader = csv.DictReader(fh)
        rows, fields = list(reader), list(reader.fieldnames or [])
    rows, fields = edit(rows, fields)
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)


def test_bad_results_files_are_refused_with_the_file_named(tmp_path: Path) -> None:
    folder = _small_results(tmp_path, ("ppo",), 1)
    ev = folder / "ppo" / "seed_0" / "evaluation.csv"
    _rewrite(ev, lambda rows, f: (rows[:-1], f))  # one episode short
    with pytest.raises(ValueError, match=r"ppo/seed_0: its test|ppo/seed_0: its shift"):
        reference.write_report(folder, tmp_path / "out", tool.stored_oracles(), figures=False,
                               reps=20)
    _rewrite(ev, lambda rows, f: ([{k: v for k, v in r.items() if k != "force_term"}
                                   for r in rows], [k for k in f if k != "force_term"]))
    with pytest.raises(ValueError, match="evaluation.csv: lacks the column"):
        reference.load_results(folder)
    _rewrite(folder / "ppo" / "seed_0" / "curve.csv",
             lambda rows, f: ([{**r, "total_cost": "x"} for r in rows], f))
    with pytest.raises(ValueError, match="curve.csv: line 2: total_cost is not a number"):
        reference.load_results(folder)
    shutil.rmtree(folder / "ppo" / "seed_0")
    shutil.copytree(RESULTS / "ppo" / "seed_0", folder / "ppo" / "seed_0")
    (folder / "ppo" / "seed_1").mkdir()
    (folder / "ppo" / "seed_1" / "curve.csv").write_text("steps\n")
    with pytest.raises(ValueError, match="seed_1: lacks evaluation.csv"):
        reference.load_results(folder)
    shutil.rmtree(folder / "ppo" / "seed_1")
    shutil.rmtree(folder / "baselines" / "fuzzy")
    with pytest.raises(FileNotFoundError, match="the baselines are missing"):
        reference.load_results(folder)


def _first_row_edit(path: Path, key: str, value: str) -> None:
    _rewrite(path, lambda rows, f: ([{**rows[0], key: value}, *rows[1:]], f))


@pytest.mark.parametrize("case", ["negative_cost", "negative_term", "nan_preference_cost",
                                  "inf_preference_cost", "long_field", "not_utf8",
                                  "short_row", "seed_fraction", "preference_range"])
def test_impossible_results_are_refused_by_the_report_naming_file_and_line(
        case: str, tmp_path: Path) -> None:
    """What a hand-edited or damaged results file holds is refused by the one reader, with
    the file and the line, before anything is written: a negative total_cost (it moved the
    IQM oracle ratio from 0.631 to 0.582 before) or velocity_term (a "math domain error"
    before), nan or inf in evaluation_preferences.csv (written into table.md before), a
    200 kB field (a _csv.Error traceback before), a byte that is not UTF-8, a row short
    of fields, a fractional seed, a preference outside [0, 1]."""
    folder = _small_results(tmp_path, ("ppo",), 1)
    seed = folder / "ppo" / "seed_0"
    ev = seed / "evaluation.csv"
    prefs = seed / "evaluation_preferences.csv"
    if case in ("nan_preference_cost", "inf_preference_cost", "preference_range"):
        shutil.copy(RESULTS / "capql" / "seed_0" / "evaluation_preferences.csv", prefs)
    target, needle = ev, "line 2"
    if case == "negative_cost":
        _first_row_edit(ev, "total_cost", "-50")
        needle = "line 2: total_cost must not be negative"
    elif case == "negative_term":
        _first_row_edit(ev, "velocity_term", "-1")
        needle = "line 2: velocity_term must not be negative"
    elif case in ("nan_preference_cost", "inf_preference_cost"):
        target = prefs
        _first_row_edit(prefs, "total_cost", "nan" if case.startswith("nan") else "inf")
        needle = "line 2: total_cost must be a finite number"
    elif case == "preference_range":
        target = prefs
        _first_row_edit(prefs, "preference", "1.5")
        needle = "line 2: preference must be in [0, 1]"
    elif case == "long_field":
        _first_row_edit(ev, "scenario", "x" * 200_000)
        needle = "line 2: field larger than field limit"
    elif case == "not_utf8":
        ev.write_bytes(ev.read_bytes().replace(b"test", b"t\xffst", 1))
        needle = "not UTF-8 text"
    elif case == "short_row":
        lines = ev.read_text().splitlines()
        ev.write_text("\n".join([lines[0], lines[1].rsplit(",", 1)[0], *lines[2:]]) + "\n")
        needle = "line 2: 10 fields, the header has 11"
    elif case == "seed_fraction":
        _first_row_edit(ev, "seed", "0.5")
        needle = "line 2: seed must be a whole number"
    out = tmp_path / "out"
    with pytest.raises(ValueError) as caught:
        reference.write_report(folder, out, tool.stored_oracles(), figures=False, reps=20)
    message = str(caught.value)
    assert message.startswith(str(target)) and needle in message, message
    assert not out.exists()


def test_a_byte_order_mark_is_read_as_the_spreadsheet_meant_it(tmp_path: Path) -> None:
    """curve.csv saved by a spreadsheet with a UTF-8 byte-order mark: read as without it
    (before: "lacks column ['steps']")."""
    folder = _small_results(tmp_path, ("ppo",), 1)
    curve = folder / "ppo" / "seed_0" / "curve.csv"
    plain = reference.read_curve(curve)
    curve.write_bytes(b"\xef\xbb\xbf" + curve.read_bytes())
    assert reference.read_curve(curve) == plain


def test_stored_evaluations_keep_the_reports_columns_at_six_digits(tmp_path: Path) -> None:
    path = tmp_path / "evaluation.csv"
    shutil.copy(RESULTS / "ppo" / "seed_0" / "evaluation.csv", path)
    before = reference.read_evaluation(path)
    tool.compact(path)
    with path.open() as fh:
        assert next(csv.reader(fh)) == list(tool.STORED_COLUMNS)
    after = reference.read_evaluation(path)
    assert after.keys() == before.keys()
    for suite in after:
        for key, m in after[suite].items():
            for k, v in m.items():
                assert v == pytest.approx(before[suite][key][k], rel=5e-6)  # half the 6th digit


def test_the_run_plan_takes_every_algorithms_seed_in_turn_and_skips_finished_runs(
        tmp_path: Path) -> None:
    algos = tool.load_reference_config()
    assert {a.label for a in algos} >= {"ppo", "sac", "td3", "tqc", "recurrent_ppo",
                                        "ppo_lagrangian_25", "ppo_lagrangian_250", "capql"}
    assert {a.label: a.seeds for a in algos}["ppo"] == 10
    assert all(a.seeds >= 5 for a in algos)
    assert {a.label: a.residual for a in algos}["ppo_lagrangian_residual"] == "best_fixed"
    assert {a.label: a.residual for a in algos}["ppo"] is False
    jobs = tool.plan(algos, tmp_path, "cmd")
    assert len(jobs) == sum(a.seeds for a in algos)
    first = [(j.algorithm.label, j.seed) for j in jobs[:len(algos)]]
    assert first == [(a.label, 0) for a in algos]
    shutil.copytree(RESULTS / "ppo" / "seed_0", tmp_path / "ppo" / "seed_0")
    assert tool.is_complete(tmp_path / "ppo" / "seed_0")
    assert ("ppo", 0) not in [(j.algorithm.label, j.seed) for j in tool.plan(algos, tmp_path, "c")]
    for family in {a.family for a in algos}:  # one budget per family
        assert len({(a.timesteps, a.eval_freq) for a in algos if a.family == family}) == 1


@pytest.mark.parametrize("text, needle", [
    ("families: {}\n", "expected the keys families and algorithms"),
    ("families: {f: {timesteps: 10}}\nalgorithms: {}\n", "families.f: expected the keys"),
    ("families: {f: {timesteps: 0, eval_freq: 1}}\nalgorithms: {}\n", "timesteps must be"),
    ("families: {f: {timesteps: 10, eval_freq: 1}}\nalgorithms: {a: {algo: dqn, config: "
     "ppo.yaml, family: f, seeds: 1}}\n", "algo must be one of"),
    ("families: {f: {timesteps: 10, eval_freq: 1}}\nalgorithms: {a: {algo: ppo, config: "
     "nope.yaml, family: f, seeds: 1}}\n", "no recipe"),
    ("families: {f: {timesteps: 10, eval_freq: 1}}\nalgorithms: {a: {algo: ppo, config: "
     "ppo.yaml, family: g, seeds: 1}}\n", "family must be one of"),
    ("families: {f: {timesteps: 10, eval_freq: 1}}\nalgorithms: {a: {algo: ppo, config: "
     "ppo.yaml, family: f, seeds: 1, residual: switching}}\n", "a: residual must be one of"),
    ("families: {f: {timesteps: 10, eval_freq: 1}}\nalgorithms: {a: {algo: capql, config: "
     "capql.yaml, family: f, seeds: 1, residual: fuzzy}}\n", "a: residual must be one of"),
    ("families: {f: {timesteps: 10, eval_freq: 1}}\nalgorithms: {a: {algo: ppo, config: "
     "ppo.yaml, family: f, seeds: 1, base: fuzzy}}\n", "optionally \\['residual'\\]"),
])
def test_a_bad_reference_config_names_its_field(tmp_path: Path, text: str, needle: str) -> None:
    path = tmp_path / "reference.yaml"
    path.write_text(text)
    with pytest.raises(ValueError, match=needle):
        tool.load_reference_config(path)


def test_seed_report_aggregates_a_metrics_file_with_the_same_code(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Two PPO seeds, fuzzy and oracle_const as hydro-bench rows of the test suite: the
    group's mean total_cost is the mean of the two seeds' means."""
    from hydro_env.baselines.oracle import load_oracle

    path = tmp_path / "metrics.csv"
    seeds = [reference.read_evaluation(RESULTS / "ppo" / f"seed_{k}" / "evaluation.csv")["test"]
             for k in (0, 1)]
    fuzzy = reference.read_evaluation(RESULTS / "baselines" / "fuzzy" / "evaluation.csv")["test"]
    oracle = load_oracle("test")
    assert oracle is not None
    cols = ["policy", "scenario", "seed", *tool.STORED_COLUMNS[3:]]
    with path.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        for name, eps in (("ppo_s0", seeds[0]), ("ppo_s1", seeds[1]), ("fuzzy", fuzzy),
                          ("oracle_const", {k: {**m, "total_cost": float(
                              oracle[k]["total_cost"])} for k, m in fuzzy.items()})):
            for (scenario, seed), m in eps.items():
                w.writerow({"policy": name, "scenario": scenario, "seed": seed,
                            **{k: m[k] for k in cols[3:]}})
    assert seed_report.main([str(path), "--group", "ppo=ppo_s"]) == 0
    out = capsys.readouterr().out
    row = next(line for line in out.splitlines() if line.startswith("| ppo | 2 |"))
    cells = [c.strip() for c in row.strip("|").split("|")]
    mean = np.mean([np.mean([m["total_cost"] for m in s.values()]) for s in seeds])
    assert cells[8].startswith(f"{mean:.4g} [")
    assert seed_report.main([str(path), "--group", "x=nope"]) == 2


def test_sbx_twins_train_and_write_the_results_files(tmp_path: Path) -> None:
    """SB3-JAX's SAC trained as a reference run (the [sbx] extra): the curve has a row per
    validation and a final one, the evaluation every episode of the suite, and the report
    reads the folder as an algorithm of its own."""
    pytest.importorskip("sbx", reason="the sbx extra: pip install -e '.[sbx]'")
    from hydro_env.agents.sbx_runs import train_sbx
    from hydro_env.yaml_files import config_dir

    out = tmp_path / "sac_sbx" / "seed_0"
    train_sbx("sac", config_dir() / "agents" / "sac.yaml", 600, 300, 0, out, ("paper",),
              validation_train_seeds=(5000, 5001))
    curve = reference.read_curve(out / "curve.csv")
    assert [(r["steps"], r["final"]) for r in curve] == [(304, 0), (600, 0), (640, 1)]
    episodes = reference.read_evaluation(out / "evaluation.csv")["paper"]
    assert len(episodes) == len(protocol_suite("paper"))
    assert all(np.isfinite(m["total_cost"]) for m in episodes.values())


def test_run_sbx_without_the_extra_names_it(tmp_path: Path) -> None:
    """``run --sbx`` without sbx-rl installed: one line naming the extra, exit 2, nothing
    trained."""
    if importlib.util.find_spec("sbx") is not None:
        pytest.skip("sbx-rl is installed here")
    code = tool.main(["run", "--sbx", "--algos", "sac", "--out", str(tmp_path / "r")])
    assert code == 2 and not (tmp_path / "r").exists()


@pytest.mark.skipif(not Path("/proc/self/stat").exists(), reason="reads the CPU time in /proc")
def test_ctrl_c_during_a_reference_run_ends_it_and_sets_the_partial_model_aside(
        tmp_path: Path) -> None:
    """``reference_runs run`` started with SIGINT ignored (as a script's background job is),
    in its own process group; SIGINT to the group once the first training has begun: exit
    130 with one line that says where the partial model is, no traceback, within 2 s of the
    command's CPU time (proc_work); the results folder holds no unfinished run (before,
    the run went on with no line, or gave a traceback and left seed_0/interrupted.zip among
    the results)."""
    import os
    import signal
    import subprocess
    import sys
    import time

    import proc_work

    out = tmp_path / "R"
    proc = subprocess.Popen(
        [sys.executable, "-m", "hydro_env.tools.reference_runs", "run", "--out", str(out),
         "--algos", "ppo", "--jobs", "1"], cwd=tmp_path, stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE, text=True, start_new_session=True,
        env={**os.environ, "PYTHONPATH": str(ROOT)},
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_IGN))
    deadline = time.monotonic() + 600
    folder = out / "ppo"  # hydro-train works in .seed_0.tmp-<pid>-<token> until it commits

    def training() -> bool:
        return folder.is_dir() and any(p.name.startswith(".seed_0.tmp-") and (p / "tb").is_dir()
                                       for p in folder.iterdir())  # SB3's learn has begun

    while not training() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)
    assert proc.poll() is None and training()
    time.sleep(1.0)
    code, after, err = proc_work.signal_and_reap(proc, signal.SIGINT)
    print(f"CPU time from SIGINT to exit: {after:.3f} s")
    lines = [x for x in err.replace("\r", "\n").splitlines() if x.strip()
             and not x.startswith(("reference runs:", "reference: "))]
    assert code == 130, err[-2000:]
    assert "Traceback" not in err and len(lines) == 1, lines
    aside = tmp_path / "R.interrupted" / "ppo" / "seed_0"
    assert lines[0] == (f"reference_runs: interrupted; the complete runs are in {out}; the "
                        f"unfinished runs' partial models are in {aside.parent.parent} (run "
                        "again to redo them)")
    assert (aside / "interrupted.zip").is_file()
    assert not (out / "ppo" / "seed_0").exists()
    assert after < 2.0, err[-2000:]


def test_a_second_reference_run_on_one_folder_is_one_line(tmp_path: Path) -> None:
    """Two ``reference_runs run`` on one --out: the second finds the first's lock on the run
    it would train and ends with exit 2 and one line naming the other process (before: an
    OutputError traceback); the first goes on, untouched (then it is stopped here)."""
    import os
    import signal
    import subprocess
    import sys
    import time

    out = tmp_path / "R"
    cmd = [sys.executable, "-m", "hydro_env.tools.reference_runs", "run", "--out", str(out),
           "--algos", "ppo", "--jobs", "1"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    first = subprocess.Popen(cmd, cwd=tmp_path, stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, env=env)
    try:
        deadline = time.monotonic() + 600
        while not list(out.glob("ppo/.seed_0.lock*")) and first.poll() is None \
                and time.monotonic() < deadline:
            time.sleep(0.2)
        assert first.poll() is None, "the first run ended before the second started"
        second = subprocess.run(cmd, cwd=tmp_path, capture_output=True, text=True, timeout=600,
                                env=env)
        lines = [x for x in second.stderr.replace("\r", "\n").splitlines() if x.strip()
                 and not x.startswith(("reference runs:", "reference: "))]
        assert second.returncode == 2, second.stderr[-2000:]
        assert "Traceback" not in second.stderr and len(lines) == 1, lines
        assert "being written by process" in lines[0] and str(first.pid) in lines[0], lines
        assert first.poll() is None
    finally:
        first.send_signal(signal.SIGINT)
        first.wait(timeout=300)


@pytest.mark.parametrize("fails", ["table", "figure"])
def test_a_report_that_cannot_be_written_leaves_the_folder_as_it_was(
        fails: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    """A full disk while the report writes (its second file, or its last figure): no
    partial table.md, the folder's earlier files as they were and no temporary file left;
    the command says so in one line, exit 2 (before: an OSError traceback with table.md
    already written)."""
    import errno
    import functools

    from hydro_env.benchmark import reference_plots

    folder = _small_results(tmp_path, ("ppo",), 1)
    out = tmp_path / "report"
    out.mkdir()
    (out / "table.md").write_text("the earlier table\n")
    before = sorted(p.name for p in out.iterdir())

    def full(path: Path, *args: object) -> None:
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    if fails == "table":
        real = Path.write_text
        monkeypatch.setattr(Path, "write_text", lambda self, text, *a, **k: full(self) if
                            "readme_table" in self.name else real(self, text, *a, **k))
    else:
        monkeypatch.setattr(reference_plots, "plot_profiles", lambda s, su, path, reps: full(path))
    monkeypatch.setattr(reference, "write_report",  # few bootstrap draws: the files matter
                        functools.partial(reference.write_report, reps=20))
    code = tool.main(["report", str(folder), "--out", str(out)] +
                     (["--no-figures"] if fails == "table" else []))
    err = [x for x in capsys.readouterr().err.replace("\r", "\n").splitlines()
           if x.strip() and not x.startswith("reference report")]  # the progress bar
    assert code == 2 and len(err) == 1, err
    assert "No space left on device" in err[0] and err[0].endswith(f"{out} is as it was")
    assert sorted(p.name for p in out.iterdir()) == before
    assert (out / "table.md").read_text() == "the earlier table\n"
