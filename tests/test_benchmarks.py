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


def test_bench_fuzzy_prints(capsys: pytest.CaptureFixture[str]) -> None:
    bench_fuzzy.main(["--repeat", "1"])
    out = capsys.readouterr().out
    assert "scikit-fuzzy" in out and "compiled loop" in out
