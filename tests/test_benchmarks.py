"""The speed benchmarks (``hydro_env.tools.bench_*``) print their tables, and the numbers
in them agree with each other (never with a wall-clock threshold: the machine is shared)."""

from __future__ import annotations

import re

import pytest

from hydro_env.tools import bench_env, bench_fuzzy, bench_sim


def test_bench_sim_prints_its_figures(capsys: pytest.CaptureFixture[str],
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("sys.argv", ["bench_sim", "--repeat", "1"])
    bench_sim.main()
    out = capsys.readouterr().out
    wall_ms = _number(out, r"10 s episode: wall time\s+([\d.]+) ms")
    factor = _number(out, r"real-time factor\s+([\d,]+) x")
    tick_us = _number(out, r"per control tick\s+([\d.]+) us")
    substep_ns = _number(out, r"plant RK4 substep .*?\s([\d.]+) ns")
    assert factor == pytest.approx(10.0 / (wall_ms * 1e-3), rel=0.01)  # 10 s simulated
    assert tick_us == pytest.approx(wall_ms * 1e3 / 10_000, rel=0.01)  # 10,000 ticks
    assert substep_ns > 0.0


def test_bench_env_prints_its_table(capsys: pytest.CaptureFixture[str]) -> None:
    bench_env.main(["--steps", "300", "--vector-steps", "200", "--sizes", "1,16", "--repeat", "1"])
    out = capsys.readouterr().out
    rows = re.findall(r"^\| (.+?) \| ([\d,]+) \| ([\d.]+)x \|$", out, re.M)
    assert [r[0] for r in rows] == [
        "gym.make('Pendulum-v1')", "gym.make('HydroImpedance-v1')",
        "make_vec('HydroImpedance-v1', num_envs=1)", "make_vec('HydroImpedance-v1', num_envs=16)"]
    pendulum = float(rows[0][1].replace(",", ""))
    for _, rate, ratio in rows:  # the ratio column is each rate over Pendulum's
        assert float(ratio) == pytest.approx(float(rate.replace(",", "")) / pendulum, abs=0.006)
    step = re.search(r"num_envs=16, one step = ([\d.]+) ms: kernel ([\d.]+) ms \((\d+)%\), "
                     r"noise ([\d.]+) ms \((\d+)%\), python ([\d.]+) ms \((\d+)%\); the compiled "
                     r"call alone would give ([\d,]+) env-steps/s", out)
    assert step, out
    total, kernel, _, noise, _, python, _, alone = step.groups()
    assert float(kernel) + float(noise) + float(python) == pytest.approx(float(total), abs=0.0021)
    assert float(alone.replace(",", "")) == pytest.approx(16 / (float(kernel) * 1e-3), rel=0.02)


def test_vector_step_breakdown_times_each_part() -> None:
    # the timers wrap what the vector env's step really calls: a part it stopped calling
    # would read 0 (the kernel part, core minus noise, even below 0)
    parts = bench_env.vector_step_breakdown(4, 200)
    assert set(parts) == {"kernel", "noise", "python"}
    assert all(v > 0.0 for v in parts.values()), parts


def test_bench_fuzzy_prints(capsys: pytest.CaptureFixture[str]) -> None:
    bench_fuzzy.main(["--repeat", "1"])
    out = capsys.readouterr().out
    reference_ms = _number(out, r"scikit-fuzzy control API, one evaluation \(reference\) \| ([\d.]+) ms")
    predict_us = _number(out, r"FuzzyScheduler.predict, one observation, from Python \| ([\d.]+) us")
    extra_ns = _number(out, r"extra cost per tick of the 1 kHz fuzzy in the closed loop \| (-?[\d.]+) ns")
    constant_ms = _number(out, r"constant schedule ([\d.]+) ms")
    fuzzy_ms = _number(out, r"fuzzy at 1 kHz ([\d.]+) ms")
    speedup = _number(out, r"speed-up of predict over scikit-fuzzy ([\d,]+)x")
    assert speedup == pytest.approx(reference_ms * 1e3 / predict_us, rel=0.01)
    # the extra per tick is the difference of the two 10 s loops over their 10,000 ticks
    assert extra_ns == pytest.approx((fuzzy_ms - constant_ms) * 1e6 / 10_000, abs=1.6)


def _number(text: str, pattern: str) -> float:
    """The number the pattern's group finds in a benchmark's output (thousands commas)."""
    found = re.search(pattern, text)
    assert found, (pattern, text)
    return float(found.group(1).replace(",", ""))
