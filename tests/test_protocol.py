"""The benchmark protocol: disjoint suites, the IQM and the normalized score."""

from __future__ import annotations

import numpy as np
import pytest

from hydro_env.benchmark import protocol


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


def test_the_shift_suite_is_apart_from_everything_tuned_or_selected() -> None:
    """shift: at least 300 episodes on fixed seeds, none shared with train, tuning,
    validation or test, and no code but the protocol (and the reporting that reads it)
    names its seeds or its files."""
    import ast
    from pathlib import Path

    entries = protocol.suite("shift")
    assert sum(len(seeds) for _, seeds in entries) >= 300
    assert [Path(sc).stem for sc, _ in entries] == list(protocol.SHIFT_FAMILIES)
    assert all(Path(sc).is_file() for sc, _ in entries)
    shift = set(protocol.SHIFT_SEEDS)
    others = (set(protocol.TUNING_SEEDS) | set(protocol.VALIDATION_SEEDS)
              | set(protocol.TEST_SEEDS) | set(protocol.TEST_NOISE_SEEDS) | set(range(1000)))
    assert not shift & others
    # no module but protocol.py mentions the suite's seeds, files or folder, and nothing
    # imports SHIFT_* but hydro-bench and the oracle's command line (which report on it)
    repo = Path(__file__).resolve().parents[1]
    readers = {"hydro_tools/hydro_bench.py", "baselines/oracle.py"}
    for path in sorted(repo.glob("*/*.py")):
        rel = path.relative_to(repo).as_posix()
        if rel.startswith(("tests/", ".venv/")) or rel == "benchmark/protocol.py":
            continue
        text = path.read_text()
        assert "configs/shift" not in text and "SHIFT_SEEDS" not in text, rel
        assert "SHIFT_FAMILIES" not in text or rel in readers, rel
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.Constant) and isinstance(node.value, int):
                assert not min(shift) <= node.value <= max(shift), f"{rel}: {node.value}"
    # the training and tuning commands never take a named suite other than their own
    for rel in ("agents/train.py", "baselines/fuzzy_learn.py", "baselines/best_fixed.py",
                "baselines/switching.py", "hydro_tools/fuzzy_cli.py"):
        assert "\"shift\"" not in (repo / rel).read_text(), rel


def test_impedance_off_follows_its_definition() -> None:
    # EDOBC out of the band by more than 0.5 kN in episodes 0, 1, 3; the policy keeps at
    # least 0.8 of it in 0 and 1
    off, eligible = protocol.impedance_off([1.0, 4.0, 0.1, 3.9], [1.0, 5.0, 0.4, 5.0])
    assert (off, eligible) == (2, 3)
    assert protocol.impedance_off([0.79, 0.8], [1.0, 1.0]) == (1, 2)
    with pytest.raises(ValueError, match="same episodes"):
        protocol.impedance_off([1.0], [1.0, 2.0])


def test_dominance_needs_both_axes_beyond_the_margin() -> None:
    point = (3.79, 0.42)
    others = np.array([[3.11, 0.13], [3.79 * 0.99, 0.1], [0.52, 6.63], [3.0, 0.42]])
    m = protocol.dominance_margins(point, others)
    assert m[0] == pytest.approx(min(1 - 3.11 / 3.79, 1 - 0.13 / 0.42))
    dominated = m > protocol.DOMINANCE_MARGIN
    assert dominated.tolist() == [True, False, False, False]  # a 1 % or a tie never counts
