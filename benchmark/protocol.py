"""The benchmark protocol: the fixed suites, the normalized score and robust averages.

Suites are lists of ``(scenario, seeds)`` entries; each seed is one episode, exactly
as a single environment reset with that seed (for ``train``, the seed also draws
the scenario).

- ``paper``: the paper's Figs. 7 and 11-14, noise seed 0.
- ``validation``: Figs. 11-14 (noise seed 0) and 500 draws of ``train`` (seeds
  5000-5499). Tuning and model selection use it, and nothing else.
- ``test``: Figs. 7 and 11-14 at noise seeds 100-103, and 500 draws of ``train``
  (seeds 10000-10499). Disjoint from every seed used for training (the trainers'
  vector envs are seeded below 1000), tuning (``best_fixed`` and ``switching``:
  seeds 1000-1199) and selection (``validation``). Report results on it.
- ``shift``: ten scenario families that ``train`` never draws (``configs/shift/``:
  other profile shapes, commands and loads beyond ``train``'s ranges, the plant spread
  to its limits, twice the sensor noise, other disturbances), 32 draws each (seeds
  71000-71031): 320 episodes. For reporting only: nothing is tuned or selected on it
  (``tests/test_protocol.py`` holds its seeds and files apart).

The **headline** of a policy on a suite is its **oracle ratio** (:func:`oracle_ratio`):
per episode, ``oracle_const``'s cost (the best constant impedance of that episode in
hindsight) divided by the policy's, and the IQM of that over the suite's episodes, with a
bootstrap interval. It is 1 at ``oracle_const``, 0.5 at twice its cost, above 1 only
for a schedule that beats every constant, never below 0, and defined on every suite.

The **normalized score**, ``100 * (C_fuzzy - C) / (C_fuzzy - C_oracle)`` with C the
mean episode cost over the suite (0 is the paper's fuzzy scheduler, 100
``oracle_const``), is reported beside it where it is defined: its denominator vanishes
on a suite where ``fuzzy`` is about as cheap as ``oracle_const`` (``paper``), so it is
NaN ("undefined") unless ``fuzzy`` costs at least :data:`SCORE_MIN_GAP` more. Its
confidence interval is a paired bootstrap over episodes.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from hydro_env.config import EnvConfig

#: The agent step, s, at which the stored tables (``configs/oracle_*``, ``fronts_*``,
#: ``preferences_*``, ``mpc_*``) were computed: the environment's default, 100 Hz.
STORED_AGENT_DT: float = EnvConfig.agent_dt


def is_stored_rate(agent_dt: float) -> bool:
    """Whether runs at ``agent_dt`` (s) can use the stored tables."""
    return abs(agent_dt - STORED_AGENT_DT) <= 1e-12


#: Paper figures with a load sequence (the impedance experiments, Figs. 11-14).
PAPER_LOAD_FIGS = ("paper_fig11", "paper_fig12", "paper_fig13", "paper_fig14")
#: All the paper's figures (Fig. 7 is the EDOBC tracking experiment).
PAPER_FIGS = ("paper_fig7", *PAPER_LOAD_FIGS)
#: Train draws a trainer or a labeller may seed: below the first tuning seed.
TRAIN_SEED_END = 1000
#: Seeds of the train draws used to tune baselines (best_fixed, switching).
TUNING_SEEDS = tuple(range(1000, 1200))
#: Seeds of the train draws in the validation suite.
VALIDATION_SEEDS = tuple(range(5000, 5500))
#: Seeds of the train draws in the test suite.
TEST_SEEDS = tuple(range(10000, 10500))
#: Noise seeds of the paper figures in the test suite.
TEST_NOISE_SEEDS = (100, 101, 102, 103)
#: Seeds of the draws of each family of the shift suite.
SHIFT_SEEDS = tuple(range(71000, 71032))
#: The benchmark's preferences lambda (hydro_env.config.weights_of: w_v = 2(1 - lambda),
#: w_F = 2 lambda), from velocity first to force first; 0.5 is the default weighting.
PREFERENCES = (0.1, 0.25, 0.5, 0.75, 0.9)
#: A preference is *open* when oracle_const costs at most this fraction of best_fixed's
#: cost on test: there is something to schedule.
OPEN_RATIO = 0.85
#: The shift suite's scenario families (``configs/shift/<name>.yaml``), in report order.
SHIFT_FAMILIES = ("load_ramps", "chirps", "step_sequences", "velocity_shapes", "fast",
                  "slow_heavy", "slow_light", "plant_spread", "noise_x2", "disturbances")


def shift_file(family: str) -> Path:
    """The distribution file of a family of the shift suite."""
    from hydro_env.yaml_files import config_dir

    if family not in SHIFT_FAMILIES:
        raise ValueError(f"unknown shift family {family!r}; the families are {list(SHIFT_FAMILIES)}")
    return config_dir() / "shift" / f"{family}.yaml"

Suite = list[tuple[str, list[int]]]


def validation_suite(train_seeds: Sequence[int] = VALIDATION_SEEDS,
                     paper: Sequence[str] = PAPER_LOAD_FIGS) -> Suite:
    """The ``validation`` suite; other arguments give a smaller one of its shape (smoke tests)."""
    entries: Suite = [(fig, [0]) for fig in paper]
    if len(train_seeds):
        entries.append(("train", [int(s) for s in train_seeds]))
    return entries


def suite(name: str) -> Suite:
    """The entries of a named suite: ``paper``, ``validation``, ``test`` or ``shift``."""
    if name == "paper":
        return [(fig, [0]) for fig in PAPER_FIGS]
    if name == "validation":
        return validation_suite()
    if name == "test":
        return [(fig, list(TEST_NOISE_SEEDS)) for fig in PAPER_FIGS] + [("train", list(TEST_SEEDS))]
    if name == "shift":
        return [(str(shift_file(f)), list(SHIFT_SEEDS)) for f in SHIFT_FAMILIES]
    raise ValueError(f"unknown suite {name!r}; named suites are {list(SUITES)}")


#: The named suites.
SUITES = ("paper", "validation", "test", "shift")


def scenario_label(scenario: str) -> str:
    """A scenario's name in result tables: a built-in name, or a path's stem."""
    return Path(scenario).stem


def episode_keys(entries: Suite) -> set[tuple[str, int]]:
    """The episodes of a suite as result tables key them: (scenario label, seed)."""
    return {(scenario_label(sc), int(s)) for sc, seeds in entries for s in seeds}


def _middle_half(n: int) -> slice:
    """The indices of the middle 50 % of n sorted samples (at least one)."""
    lo, hi = int(np.floor(0.25 * n)), int(np.ceil(0.75 * n))
    return slice(lo, max(hi, lo + 1))


def iqm(x: np.ndarray | Sequence[float]) -> float:
    """Interquartile mean: the mean of the middle 50 % (Agarwal et al., 2021)."""
    a = np.sort(np.asarray(x, dtype=float).ravel())
    if a.size == 0:
        raise ValueError("no samples")
    return float(a[_middle_half(a.size)].mean())


def bootstrap_iqm(x: np.ndarray | Sequence[float], n_resamples: int = 2000, seed: int = 0,
                  confidence: float = 0.95) -> tuple[float, float, float]:
    """IQM and its percentile-bootstrap confidence interval: ``(iqm, low, high)``."""
    a = np.asarray(x, dtype=float).ravel()
    if a.size < 2:
        v = iqm(a)
        return v, v, v
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, a.size, size=(n_resamples, a.size))
    vals = np.sort(a[idx], axis=1)[:, _middle_half(a.size)].mean(axis=1)
    alpha = (1.0 - confidence) / 2.0
    q = np.quantile(vals, [alpha, 1.0 - alpha])
    return iqm(a), float(q[0]), float(q[1])


def oracle_ratios(cost: np.ndarray | Sequence[float], oracle: np.ndarray | Sequence[float]
                  ) -> np.ndarray:
    """Per episode, ``oracle_const``'s cost divided by the policy's: 1 at the best constant
    of the episode in hindsight, 0.5 at twice its cost, above 1 only for a schedule that
    beats every constant there, never below 0. An episode both price at 0 is 1; a
    negative or non-finite cost, or lists of other lengths, is a ValueError."""
    c, o = (np.asarray(v, dtype=float).ravel() for v in (cost, oracle))
    if c.size != o.size or c.size == 0:
        raise ValueError(f"cost and oracle need the same, non-zero number of episodes, got "
                         f"{c.size} and {o.size}")
    if not (np.all(np.isfinite(c)) and np.all(np.isfinite(o)) and c.min() >= 0 and o.min() >= 0):
        raise ValueError("episode costs must be finite and non-negative")
    out = np.ones_like(c)
    priced = c > 0
    out[priced] = o[priced] / c[priced]
    out[~priced & (o > 0)] = np.inf  # cheaper than free: cannot happen for a cost >= 0 oracle
    return out


def oracle_ratio(cost: np.ndarray | Sequence[float], oracle: np.ndarray | Sequence[float],
                 n_resamples: int = 2000, seed: int = 0) -> tuple[float, float, float]:
    """**The headline**: the IQM over episodes of :func:`oracle_ratios`, with its 95 %
    percentile-bootstrap interval, ``(iqm, low, high)``. Bounded and defined on every
    suite (no denominator that two baselines can make vanish), and, being an IQM of
    per-episode ratios, the statistic of the typical episode rather than of the few
    heaviest ones."""
    return bootstrap_iqm(oracle_ratios(cost, oracle), n_resamples, seed)


#: The normalized score is defined only on suites where ``fuzzy``'s mean cost exceeds
#: ``oracle_const``'s by at least this fraction of ``fuzzy``'s (on ``paper``, ``fuzzy``
#: costs 0.05847 and ``oracle_const`` 0.0586: the score's denominator is about zero there)
SCORE_MIN_GAP = 0.05


def score_defined(fuzzy: float, oracle: float) -> bool:
    """Whether the normalized score of a suite whose mean costs are these is defined."""
    return bool(np.isfinite(fuzzy) and np.isfinite(oracle)
                and fuzzy - oracle >= SCORE_MIN_GAP * abs(fuzzy) and fuzzy > oracle)


def score(cost: float | np.ndarray, fuzzy: float | np.ndarray,
          oracle: float | np.ndarray) -> float | np.ndarray:
    """The normalized score of mean costs: 100*(fuzzy - cost)/(fuzzy - oracle); NaN where
    it is undefined (:data:`SCORE_MIN_GAP`), without a warning."""
    c, f, o = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (cost, fuzzy, oracle)))
    span = f - o
    ok = np.isfinite(span) & (span >= SCORE_MIN_GAP * np.abs(f)) & (span > 0)
    out = np.full(c.shape, np.nan)
    out[ok] = 100.0 * (f[ok] - c[ok]) / span[ok]
    return float(out) if out.ndim == 0 else out


def normalized_score(cost: np.ndarray, fuzzy: np.ndarray, oracle: np.ndarray,
                     n_resamples: int = 10_000, seed: int = 0,
                     confidence: float = 0.95) -> tuple[float, float, float]:
    """The normalized score of per-episode costs and its paired bootstrap CI.

    Args:
        cost, fuzzy, oracle: per-episode costs of the policy, the fuzzy scheduler and
            ``oracle_const`` on the same episodes, in the same order.

    Returns:
        ``(score, low, high)``; 0 = fuzzy, 100 = oracle_const; all NaN on a suite where the
        score is undefined (:func:`score_defined`), the interval over the resamples where
        it is defined.
    """
    c, f, o = (np.asarray(v, dtype=float).ravel() for v in (cost, fuzzy, oracle))
    if not (c.size == f.size == o.size) or c.size == 0:
        raise ValueError("cost, fuzzy and oracle need the same, non-zero number of episodes")
    if not score_defined(float(f.mean()), float(o.mean())):
        return (np.nan,) * 3
    point = float(score(c.mean(), f.mean(), o.mean()))
    if c.size == 1:
        return point, point, point
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, c.size, size=(n_resamples, c.size))
    vals = score(c[idx].mean(axis=1), f[idx].mean(axis=1), o[idx].mean(axis=1))
    alpha = (1.0 - confidence) / 2.0
    q = np.nanquantile(vals, [alpha, 1.0 - alpha])
    return point, float(q[0]), float(q[1])


# --------------------------------------------------------------------------- trade-offs

#: kN: an episode where plain EDOBC's force-violation RMS exceeds this counts toward
#: "impedance off" (docs/benchmark.md "Trade-offs").
OFF_EDOBC_MIN_KN = 0.5
#: A scheduler has switched the impedance off in such an episode when its force-violation
#: RMS is at least this fraction of EDOBC's.
OFF_RATIO = 0.8
#: Dominance on the two axes counts only beyond this relative margin on both, so that
#: ties do not count (docs/benchmark.md "Trade-offs").
DOMINANCE_MARGIN = 0.02


def impedance_off(force_violation: np.ndarray | Sequence[float],
                  edobc_violation: np.ndarray | Sequence[float]) -> tuple[int, int]:
    """How often a scheduler switched the impedance off: ``(off, eligible)``.

    ``eligible`` counts the episodes where plain EDOBC leaves the band by more than
    :data:`OFF_EDOBC_MIN_KN` (force-violation RMS, kN); ``off`` those of them where the
    scheduler's force-violation RMS is at least :data:`OFF_RATIO` times EDOBC's. Both
    arguments are per-episode values on the same episodes, in the same order.
    """
    f = np.asarray(force_violation, dtype=float).ravel()
    e = np.asarray(edobc_violation, dtype=float).ravel()
    if f.shape != e.shape:
        raise ValueError(f"need the same episodes, got {f.size} and {e.size} values")
    eligible = e > OFF_EDOBC_MIN_KN
    return int(np.sum(eligible & (f >= OFF_RATIO * e))), int(np.sum(eligible))


def dominance_margins(point: tuple[float, float], others: np.ndarray) -> np.ndarray:
    """How far each of ``others`` (shape (n, 2)) lies below ``point`` on both axes.

    The margin of other k is min over the two axes of 1 - other/point: positive when
    other k is lower on both; it *dominates* ``point`` when the margin exceeds
    :data:`DOMINANCE_MARGIN`.
    """
    p = np.asarray(point, dtype=float)
    o = np.atleast_2d(np.asarray(others, dtype=float))
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(p > 0, 1.0 - o / p, np.where(o < p, np.inf, -np.inf))
    return rel.min(axis=1)
