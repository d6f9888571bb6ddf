"""The speed benchmarks (``hydro_env.tools.bench_*``) record their tables in the results
file, the numbers in them agree with each other (never with a wall-clock threshold: the
machine is shared), and the docs quote speed only from the page rendered from that file."""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from hydro_env.tools import bench_env, bench_fuzzy, bench_make, bench_sim, speed

ROOT = Path(__file__).resolve().parents[1]


def _section(path: Path, name: str) -> dict[str, Any]:
    return speed.read(path)["sections"][name]


def _value(text: str) -> float:
    """The number of a table cell (``1,234``, ``8.09 ms``, ``1236×``, ``13.6 %``)."""
    found = re.match(r"-?[\d,]+(?:\.\d+)?", text)
    assert found, text
    return float(found.group(0).replace(",", ""))


def _rows(sec: dict[str, Any]) -> dict[str, list[str]]:
    return {row[0]: row[1:] for row in sec["rows"]}


def test_bench_sim_records_figures_that_agree(tmp_path: Path) -> None:
    results = tmp_path / "speed.json"
    bench_sim.main(["--repeat", "1", "--results", str(results)])
    sec = _section(results, "bench_sim")
    assert sec["command"] == "python -m hydro_env.tools.bench_sim --repeat 1"
    assert sec["machine"]["cores"] >= 1 and sec["machine"]["numba"]
    rows = _rows(sec)
    wall_ms = _value(rows["closed loop, 10 s episode: wall time"][0])
    factor = _value(rows["closed loop: real-time factor"][0])
    tick_us = _value(rows["closed loop: per control tick"][0])
    substep = [v for k, v in rows.items() if k.startswith("plant RK4 substep")]
    assert factor == pytest.approx(10.0 / (wall_ms * 1e-3), rel=0.01)  # 10 s simulated
    assert tick_us == pytest.approx(wall_ms * 1e3 / 10_000, rel=0.01)  # 10,000 ticks
    assert _value(substep[0][0]) > 0.0
    # the lane rows: three times per tick and the two throughput ratios they give
    lanes = 8
    scalar = _value(rows["one actuator, scalar kernel: per control tick"][0])
    one = _value(rows[f"lane group, 1 of {lanes} lanes running: per control tick"][0])
    full = _value(rows[f"lane group, {lanes} of {lanes} lanes running: per control tick"][0])
    assert _value(rows[f"{lanes} lanes against {lanes}× one actuator (scalar): throughput"][0]) \
        == pytest.approx(lanes * scalar / full, rel=0.01)
    assert _value(rows[f"{lanes} lanes against {lanes}× one lane: throughput"][0]) \
        == pytest.approx(lanes * one / full, rel=0.01)


def test_bench_env_records_its_table(tmp_path: Path) -> None:
    results = tmp_path / "speed.json"
    bench_env.main(["--steps", "300", "--vector-steps", "200", "--sizes", "1,16", "--repeat", "1",
                    "--results", str(results)])
    sec = _section(results, "bench_env")
    assert [r[0] for r in sec["rows"]] == [
        "gym.make('Pendulum-v1')", "gym.make('HydroImpedance-v2')",
        "make_vec('HydroImpedance-v2', num_envs=1)", "make_vec('HydroImpedance-v2', num_envs=16)"]
    pendulum = _value(sec["rows"][0][1])
    for _, rate, ratio in sec["rows"]:  # the ratio column is each rate over Pendulum's
        assert _value(ratio) == pytest.approx(_value(rate) / pendulum, abs=0.006)
    step = re.search(r"num_envs=16, one step = ([\d.]+) ms: kernel ([\d.]+) ms \((\d+)%\), "
                     r"noise ([\d.]+) ms \((\d+)%\), python ([\d.]+) ms \((\d+)%\); the compiled "
                     r"call alone would give ([\d,]+) env-steps/s", " ".join(sec["notes"]))
    assert step, sec["notes"]
    total, kernel, _, noise, _, python, _, alone = step.groups()
    assert float(kernel) + float(noise) + float(python) == pytest.approx(float(total), abs=0.0021)
    assert float(alone.replace(",", "")) == pytest.approx(16 / (float(kernel) * 1e-3), rel=0.02)


def test_bench_env_compare_records_both_kernels_and_their_ratio(tmp_path: Path) -> None:
    results = tmp_path / "speed.json"
    bench_env.main(["--compare", "--no-grid", "--sizes", "16", "--vector-steps", "50",
                    "--repeat", "2", "--results", str(results)])
    sec = _section(results, "bench_env_compare")
    assert [r[0] for r in sec["rows"]] == ["1", "2"]
    for _, workload, before, now, ratio in sec["rows"]:
        assert workload == "make_vec(num_envs=16), env-steps/s"
        assert _value(ratio) == pytest.approx(_value(now) / _value(before), abs=0.006)
    assert "vector env: speed-up" in " ".join(sec["notes"]) and "over 2 rounds" in " ".join(sec["notes"])
    with pytest.raises(SystemExit):
        bench_env.main(["--no-grid"])  # only with --compare


@pytest.mark.slow  # 17 s; test_bench_fuzzy_records_figures_that_agree measures by default
def test_bench_executor_times_each_setup_on_the_same_numbers(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """On a small grid: a row per setup with one time per round, each run's metrics checked
    against the first's, and the ratios of two workers against one in the notes."""
    from fake_ray import FakeRay

    from hydro_env.tools import bench_executor

    monkeypatch.setattr(bench_executor, "GRID_SHAPE", (2, 3))
    monkeypatch.setattr(bench_executor, "GRID_SEEDS", (1000, 1001))
    monkeypatch.setitem(sys.modules, "ray", FakeRay())  # Ray's path, run in this process
    results = tmp_path / "speed.json"
    bench_executor.main(["--rounds", "2", "--results", str(results)])
    sec = _section(results, "bench_executor")
    assert [r[0] for r in sec["rows"]] == list(bench_executor.SETUPS)
    for _, times, _, ratios in sec["rows"]:
        assert len(times.split(" / ")) == 2 and len(ratios.split(" / ")) == 2
    assert sec["rows"][0][3] == "1.00× / 1.00×"
    notes = " ".join(sec["notes"])
    assert "Ray, 2 workers x 1 numba thread against Ray, 1 worker x 1 numba thread" in notes
    assert "6 constants × 2 train draws = 12 episodes" in notes
    bench_executor.main(["--rounds", "1", "--no-ray", "--results", str(results)])
    assert len(_section(results, "bench_executor")["rows"]) == 2


def test_the_grid_engine_before_lanes_gives_todays_metrics() -> None:
    """bench_env --compare's rebuilt previous grid engine (scalar kernel, ended episodes
    restarted, starts solved anew) computes what today's does, so its time is a fair
    "before"."""
    before = bench_env.grid_run(True, (1001, 1001), shape=(4, 9))
    now = bench_env.grid_run(False, (1001, 1001), shape=(4, 9))
    assert before.keys() == now.keys()
    assert all(np.array_equal(before[k], now[k]) for k in now)
    assert np.sum(now["penalty_term"] > 0) >= 4  # episodes that end early are among them
    assert np.sum(now["penalty_term"] == 0) >= 4


def test_vector_step_breakdown_times_each_part() -> None:
    # the timers wrap what the vector env's step really calls: a part it stopped calling
    # would read 0 (the kernel part, core minus noise, even below 0)
    parts = bench_env.vector_step_breakdown(4, 200)
    assert set(parts) == {"kernel", "noise", "python"}
    assert all(v > 0.0 for v in parts.values()), parts


def test_bench_fuzzy_records_figures_that_agree(tmp_path: Path) -> None:
    results = tmp_path / "speed.json"
    bench_fuzzy.main(["--repeat", "1", "--results", str(results)])
    sec = _section(results, "bench_fuzzy")
    rows = _rows(sec)
    reference_ms = _value(rows["scikit-fuzzy control API, one evaluation (reference)"][0])
    predict_us = _value(rows["FuzzyScheduler.predict, one observation, from Python"][0])
    extra_ns = _value(rows["extra time per tick of the 1 kHz fuzzy in the closed loop, against "
                           "a constant schedule"][0])
    note = " ".join(sec["notes"])
    constant_ms = float(re.search(r"constant schedule ([\d.]+) ms", note).group(1))  # type: ignore[union-attr]
    fuzzy_ms = float(re.search(r"fuzzy at 1 kHz ([\d.]+) ms", note).group(1))  # type: ignore[union-attr]
    speedup = _value(re.search(r"predict is ([\d,]+)×", note).group(1))  # type: ignore[union-attr]
    assert speedup == pytest.approx(reference_ms * 1e3 / predict_us, rel=0.01)
    # the extra per tick is the difference of the two 10 s loops over their 10,000 ticks
    assert extra_ns == pytest.approx((fuzzy_ms - constant_ms) * 1e6 / 10_000, abs=1.6)


def test_a_section_is_replaced_and_the_others_kept(tmp_path: Path) -> None:
    results = tmp_path / "speed.json"
    one = speed.Table("one", ("a", "b"), (("x", "1"),))
    speed.record(results, "s1", "cmd one", one)
    speed.record(results, "s2", "cmd two", speed.Table("two", ("a",), (("y",),), ("a note",)))
    speed.record(results, "s1", "cmd one again", speed.Table("one", ("a", "b"), (("x", "2"),)))
    data = speed.read(results)
    assert list(data["sections"]) == ["s1", "s2"]
    assert data["sections"]["s1"]["rows"] == [["x", "2"]]
    assert data["sections"]["s1"]["command"] == "cmd one again"
    page = speed.render(data)
    assert "## one" in page and "## two" in page and "| x | 2 |" in page and "a note" in page
    with pytest.raises(ValueError, match="2 columns"):
        speed.Table("bad", ("a", "b"), (("x",),))
    (tmp_path / "bad.json").write_text(json.dumps({"sections": {"s": {"title": "t"}}}))
    with pytest.raises(ValueError, match="lacks"):
        speed.read(tmp_path / "bad.json")
    assert speed.command_line("prog", ["--repeat", "2", "--results", "f.json"]) == "prog --repeat 2"
    assert speed.command_line("prog", ["--results=f.json", "-x"]) == "prog -x"


def test_bench_make_times_each_run_of_a_target(tmp_path: Path) -> None:
    (tmp_path / "Makefile").write_text("test:\n\tsleep 0.2\n\techo 3 passed in 0.2s\n")
    results = tmp_path / "speed.json"
    assert bench_make.main(["--target", "test", "--runs", "2", "--busy", "--dir", str(tmp_path),
                            "--results", str(results)]) == 0
    sec = _section(results, "make_test")
    assert [r[0] for r in sec["rows"]] == ["1", "2"]
    assert all(r[1] == "yes" and r[4] == "3 passed in 0.2s" for r in sec["rows"])
    assert all(float(re.search(r"\(([\d.]+) s\)", r[2]).group(1)) >= 0.0  # type: ignore[union-attr]
               for r in sec["rows"])
    assert (tmp_path / "build" / "bench" / "make_test_2.log").is_file()
    (tmp_path / "Makefile").write_text("test:\n\texit 3\n")
    assert bench_make.main(["--runs", "1", "--dir", str(tmp_path), "--results",
                            str(tmp_path / "other.json")]) == 1
    assert not (tmp_path / "other.json").exists()  # a failed run records nothing


def test_the_speed_page_is_the_rendered_results_file() -> None:
    """docs/speed.md is exactly what the command renders from docs/speed.json (no hand edits),
    and every benchmark of ``make bench`` and ``make bench-tests`` has its section."""
    data = speed.read(ROOT / "docs" / "speed.json")
    assert (ROOT / "docs" / "speed.md").read_text() == speed.render(data, "docs/speed.json")
    makefile = (ROOT / "Makefile").read_text()
    for name in data["sections"]:
        assert name in speed.ORDER
    for tool in re.findall(r"-m hydro_env\.tools\.(bench_(?!make)\w+)", makefile):
        assert tool in data["sections"], tool
    # every make target that make bench-tests times, but the test run itself: that one is
    # recorded only once a whole run (this test included) has passed, so it cannot be asked
    # for here; its section, when there, is held to the rendering like every other
    for target in re.findall(r"-m hydro_env\.tools\.bench_make --target (\w+)", makefile):
        if target != "test":
            assert f"make_{target}" in data["sections"], target


#: a speed figure: a number with a rate or a time per operation
SPEED_FIGURE = re.compile(r"\d[\d,.]*\s*(?:steps/s|env-steps/s|frames/s|µs|ns\b|× real time|x real "
                          r"time|min \d+ s)")


def test_the_docs_quote_speed_only_from_the_speed_page() -> None:
    """No speed figure is hand-copied into the README or the docs: they link docs/speed.md."""
    found = []
    for path in [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]:
        if path.name == "speed.md":
            continue
        for k, line in enumerate(path.read_text().splitlines(), 1):
            found += [f"{path.relative_to(ROOT)}:{k}: {m.group(0)}" for m in SPEED_FIGURE.finditer(line)]
    assert found == [], "speed figures outside docs/speed.md:\n" + "\n".join(found)


def test_bench_export_times_every_shipped_model_on_its_own_observation(tmp_path: Path) -> None:
    """One table, two rows per shipped model (the conditioned ones take 14 entries), every
    latency a positive number of microseconds; a bad model is one line and exit 2."""
    pytest.importorskip("onnxruntime", reason="the export extra: pip install -e '.[export]'")
    from hydro_env.agents.shipped import SHIPPED_MODELS
    from hydro_env.tools import bench_export

    results = tmp_path / "speed.json"
    bench_export.main(["--calls", "5", "--results", str(results)])
    rows = _section(results, "bench_export")["rows"]
    assert [r[0].split(":")[0] for r in rows] == [
        Path(f).stem for f in SHIPPED_MODELS.values() for _ in range(2)]
    assert all(_value(cell) > 0 for r in rows for cell in r[1:])
    with pytest.raises(SystemExit) as info:
        bench_export.main(["--models", str(tmp_path / "none.zip"), "--calls", "5"])
    assert info.value.code == 2
