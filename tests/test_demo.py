"""`make demo` entry point: writes the figures, rejects unknown scenarios."""

from __future__ import annotations

from pathlib import Path

import pytest

from hydro_env import bench_env, bench_sim, demo


def test_demo_writes_figures(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert demo.main(["--out", str(tmp_path), "--scenarios", "paper_fig11"]) == 0
    png = tmp_path / "paper_fig11.png"
    assert png.is_file() and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    out = capsys.readouterr().out
    assert "| paper_fig11 | EDOBC |" in out and "force_violation_rms_kN" in out


def test_demo_unknown_scenario(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert demo.main(["--out", str(tmp_path), "--scenarios", "paper_fig99"]) == 2
    assert "paper_fig99" in capsys.readouterr().err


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
