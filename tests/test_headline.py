"""The headline measurement: Kendall's tau, the tail cut and the stability rows."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from hydro_env.tools.headline import kendall_tau, main, stability, without_tail


def test_kendall_tau_matches_scipy_and_its_ends() -> None:
    stats = pytest.importorskip("scipy.stats")
    rng = np.random.default_rng(0)
    a, b = rng.normal(size=9), rng.normal(size=9)
    assert kendall_tau(list(a), list(b)) == pytest.approx(stats.kendalltau(a, b).statistic)
    assert kendall_tau([1, 2, 3], [10, 20, 30]) == 1.0
    assert kendall_tau([1, 2, 3], [3, 2, 1]) == -1.0


def test_without_tail_drops_the_costliest_five_percent() -> None:
    x = np.arange(40.0)[::-1]
    assert sorted(without_tail(x)) == list(np.arange(38.0))  # 2 of 40 left out
    assert without_tail(np.arange(10.0)).size == 10  # fewer than 20: nothing to leave out


def test_a_heavy_tail_moves_the_mean_and_not_the_iqm() -> None:
    """Three seeds equal but for one huge episode each of a different size: the mean's seed
    spread and tail change are large, the IQM's zero."""
    base = np.ones(100)
    costs = {f"ppo_s{k}": np.concatenate([base, [100.0 * (k + 1)]]) for k in range(3)}
    costs["fixed"] = np.full(101, 2.0)
    rows = {r["statistic"]: r for r in stability({"test": costs, "shift": costs}, "ppo_s")}
    assert rows["IQM"]["test seed CV"] == 0.0 and rows["IQM"]["test tail change"] == 0.0
    assert rows["mean"]["test seed CV"] > 0.2 and rows["mean"]["test tail change"] > 0.5
    assert rows["mean"]["suites' Kendall tau"] == 1.0


def test_the_command_reads_two_runs_and_names_a_missing_file(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rng = np.random.default_rng(1)
    files = []
    for suite in ("test", "shift"):
        d = tmp_path / suite
        d.mkdir()
        with (d / "metrics.csv").open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["policy", "scenario", "seed", "total_cost"])
            for pol in ("ppo_s0", "ppo_s1", "fuzzy"):
                for s in range(30):
                    w.writerow([pol, "train", s, rng.lognormal()])
        files.append(str(d / "metrics.csv"))
    assert main([*files, "--group", "ppo=ppo_s"]) == 0
    out = capsys.readouterr().out
    assert "| mean |" in out and "| IQM |" in out and "2 seeds" in out
    # a second run of the same suites, with another seed: pooled by the folder's name
    extra = tmp_path / "more"
    for suite in ("test", "shift"):
        (extra / suite).mkdir(parents=True)
        with (extra / suite / "metrics.csv").open("w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(["policy", "scenario", "seed", "total_cost"])
            for s in range(30):
                w.writerow(["ppo_s2", "train", s, rng.lognormal()])
    more = [str(extra / s / "metrics.csv") for s in ("test", "shift")]
    assert main([*files, *more, "--group", "ppo=ppo_s"]) == 0
    assert "3 seeds" in capsys.readouterr().out
    assert main([files[0], str(tmp_path / "nope.csv"), "--group", "ppo=ppo_s"]) == 2
    assert "nope.csv" in capsys.readouterr().err
