"""The benchmark protocol: disjoint suites, the IQM and the normalized score."""

from __future__ import annotations

import numpy as np
import pytest

from hydro_env import protocol


def test_suites_are_disjoint() -> None:
    val = dict(protocol.suite("validation"))
    test = dict(protocol.suite("test"))
    tuning = set(protocol.TUNING_SEEDS)
    assert not set(val["train"]) & set(test["train"])
    assert not (set(val["train"]) | set(test["train"])) & tuning
    # the trainers seed their vector envs below 1000 (hydro-train --seed s: envs s .. s+n-1)
    assert min(test["train"]) >= 1000 and min(val["train"]) >= 1000
    for fig in protocol.PAPER_LOAD_FIGS:  # paper figures: other noise seeds than validation's
        assert not set(val[fig]) & set(test[fig])
    assert [name for name, _ in protocol.suite("paper")] == list(protocol.PAPER_FIGS)
    with pytest.raises(ValueError, match="unknown suite"):
        protocol.suite("tests")


def test_iqm() -> None:
    assert protocol.iqm([1, 2, 3, 4, 100, 200, 5, 6]) == pytest.approx(np.mean([3, 4, 5, 6]))
    assert protocol.iqm([7.0]) == 7.0
    x = np.random.default_rng(0).standard_cauchy(400)
    v, lo, hi = protocol.bootstrap_iqm(x)
    assert lo <= v <= hi and abs(v) < 0.5  # robust where the mean of a Cauchy sample is not


def test_normalized_score() -> None:
    rng = np.random.default_rng(0)
    fuzzy = rng.uniform(5, 10, 300)
    oracle = fuzzy - rng.uniform(1, 3, 300)
    assert protocol.normalized_score(fuzzy, fuzzy, oracle)[0] == pytest.approx(0.0)
    assert protocol.normalized_score(oracle, fuzzy, oracle)[0] == pytest.approx(100.0)
    better = oracle - 0.5
    s, lo, hi = protocol.normalized_score(better, fuzzy, oracle)
    gap = fuzzy.mean() - oracle.mean()
    assert s == pytest.approx(100.0 * (1 + 0.5 / gap)) and lo <= s <= hi and lo > 100.0
    with pytest.raises(ValueError, match="same"):
        protocol.normalized_score(fuzzy[:3], fuzzy, oracle)
