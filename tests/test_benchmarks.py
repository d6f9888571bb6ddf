"""The speed benchmarks (``hydro_env.tools.bench_*``) print their tables."""

from __future__ import annotations

import pytest

from hydro_env.tools import bench_env, bench_fuzzy, bench_sim


def test_bench_sim_prints_its_figures(capsys: pytest.CaptureFixture[str],
                                      monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("sys.argv", ["bench_sim", "--repeat", "1"])
    bench_sim.main()
    out = capsys.readouterr().out
    assert "real-time factor" in out and "substep" in out


def test_bench_env_prints_its_table(capsys: pytest.CaptureFixture[str]) -> None:
    bench_env.main(["--steps", "300", "--vector-steps", "200", "--sizes", "1,16", "--repeat", "1"])
    out = capsys.readouterr().out
    assert "Pendulum-v1" in out and "num_envs=16" in out and "steps/s" in out
    assert "the compiled call alone would give" in out


def test_vector_step_breakdown_times_each_part() -> None:
    # the timers wrap what the vector env's step really calls: a part it stopped calling
    # would read 0 (the kernel part, core minus noise, even below 0)
    parts = bench_env.vector_step_breakdown(4, 200)
    assert set(parts) == {"kernel", "noise", "python"}
    assert all(v > 0.0 for v in parts.values()), parts


def test_bench_fuzzy_prints(capsys: pytest.CaptureFixture[str]) -> None:
    bench_fuzzy.main(["--repeat", "1"])
    out = capsys.readouterr().out
    assert "scikit-fuzzy" in out and "compiled loop" in out
