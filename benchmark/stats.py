"""Bootstrap confidence intervals of a mean (percentile method)."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import Any

import numpy as np


def bootstrap_ci(samples: np.ndarray | list[float], confidence: float = 0.95,
                 n_resamples: int = 10_000, seed: int = 0) -> tuple[float, float, float]:
    """Mean of ``samples`` and its percentile-bootstrap confidence interval.

    Returns ``(mean, low, high)``. Deterministic for a given ``seed``.
    """
    x = np.asarray(samples, dtype=float).ravel()
    if x.size == 0:
        raise ValueError("no samples")
    if not np.all(np.isfinite(x)):
        raise ValueError("samples must be finite")
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    if x.size == 1:
        return float(x[0]), float(x[0]), float(x[0])
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, x.size, size=(n_resamples, x.size))
    means = x[idx].mean(axis=1)
    alpha = (1.0 - confidence) / 2.0
    low, high = np.quantile(means, [alpha, 1.0 - alpha])
    return float(x.mean()), float(low), float(high)


def nrms_ci(terms: np.ndarray | list[float], confidence: float = 0.95, n_resamples: int = 10_000,
            seed: int = 0) -> tuple[float, float, float]:
    """A normalized RMS objective of per-episode terms (``velocity_term`` or ``force_term``)
    and its CI: the square roots of :func:`bootstrap_ci` of their mean (the square root is
    monotone, so the interval is the mean's, in the objective's unit)."""
    mean, low, high = bootstrap_ci(terms, confidence, n_resamples, seed)
    return (float(np.sqrt(max(mean, 0.0))), float(np.sqrt(max(low, 0.0))),
            float(np.sqrt(max(high, 0.0))))


# --------------------------------------------------------------------------- over seeds
# Statistics over training seeds come from rliable (Agarwal et al., 2021, "Deep RL at the
# edge of the statistical precipice"; the ``[stats]`` extra): score matrices of shape
# (runs, tasks), one row per seed and one column per scenario of a suite, and stratified
# bootstrap intervals (runs resampled within each task). The per-episode bootstrap above
# stays for one policy's episodes (hydro-bench's tables), where the episodes of a suite's
# scenarios are of unequal numbers (4 noise seeds of a figure, 500 draws of train) and so
# form no (runs, tasks) matrix.

#: Bootstrap resamples of the statistics over seeds, and their random state's seed
RLIABLE_REPS = 2000
RLIABLE_SEED = 0


def _rliable() -> tuple[Any, Any]:
    """rliable's ``library`` and ``metrics``, or an ImportError naming the extra."""
    try:
        from rliable import library, metrics
    except ImportError as exc:
        raise ImportError("statistics over seeds need rliable: pip install "
                          "'hydro-impedance[stats]' (rliable with pandas<3; docs/benchmark.md "
                          f"\"Reference results\"): {exc}") from None
    return library, metrics


@contextlib.contextmanager
def _seeded(seed: int) -> Iterator[None]:
    """NumPy's global random state seeded for the block, then put back: rliable's
    stratified bootstraps draw their indices with ``np.random.choice`` (the ``random_state``
    they pass on reaches only arch's own generator), so a seeded global state is what makes
    their intervals repeatable."""
    state = np.random.get_state()  # noqa: NPY002 - rliable samples from numpy's global RNG
    np.random.seed(seed)  # noqa: NPY002 - rliable samples from numpy's global RNG
    try:
        yield
    finally:
        np.random.set_state(state)  # noqa: NPY002 - rliable samples from numpy's global RNG


#: The aggregates of :func:`aggregates`, by name (rliable.metrics)
AGGREGATES = ("iqm", "mean", "optimality_gap")


def _check_matrix(name: str, scores: np.ndarray) -> np.ndarray:
    x = np.asarray(scores, dtype=float)
    if x.ndim != 2 or 0 in x.shape:
        raise ValueError(f"{name}: expected a (runs, tasks) matrix, got shape {x.shape}")
    if not np.all(np.isfinite(x)):
        raise ValueError(f"{name}: scores must be finite")
    return x


def aggregates(scores: dict[str, np.ndarray], reps: int = RLIABLE_REPS,
               seed: int = RLIABLE_SEED) -> dict[str, dict[str, tuple[float, float, float]]]:
    """IQM, mean and optimality gap (at 1) of each (runs, tasks) score matrix, with 95 %
    stratified bootstrap intervals: ``{name: {aggregate: (point, low, high)}}``."""
    library, metrics = _rliable()
    mats = {k: _check_matrix(k, v) for k, v in scores.items()}

    def func(x: np.ndarray) -> np.ndarray:
        return np.array([metrics.aggregate_iqm(x), metrics.aggregate_mean(x),
                         metrics.aggregate_optimality_gap(x, 1.0)])

    with _seeded(seed):
        points, cis = library.get_interval_estimates(mats, func, reps=reps)
    return {k: {a: (float(points[k][i]), float(cis[k][0][i]), float(cis[k][1][i]))
                for i, a in enumerate(AGGREGATES)} for k in mats}


def mean_over_runs(values: dict[str, np.ndarray], reps: int = RLIABLE_REPS,
                   seed: int = RLIABLE_SEED) -> dict[str, tuple[float, float, float]]:
    """The mean over runs of one number per run (a vector per name), with rliable's 95 %
    bootstrap interval over the runs: ``{name: (mean, low, high)}``."""
    library, metrics = _rliable()
    mats = {k: _check_matrix(k, np.asarray(v, dtype=float).reshape(-1, 1))
            for k, v in values.items()}
    with _seeded(seed):
        points, cis = library.get_interval_estimates(
            mats, lambda x: np.array([metrics.aggregate_mean(x)]), reps=reps)
    return {k: (float(points[k][0]), float(cis[k][0][0]), float(cis[k][1][0])) for k in mats}


def improvement(x: np.ndarray, y: np.ndarray) -> float:
    """rliable's ``metrics.probability_of_improvement`` of two (runs, tasks) matrices,
    vectorized: per task the Mann-Whitney U of X over Y divided by the pairs, i.e. the
    fraction of pairs (x, y) with x > y, ties counting half; then the mean over tasks.
    rliable calls scipy's ``mannwhitneyu`` once per task and resample, about 1 ms each:
    2000 resamples of the reference table took minutes. The bootstrap around it stays
    rliable's, and a test holds the two equal."""
    gt = (x[:, None, :] > y[None, :, :]).mean(axis=(0, 1))
    eq = (x[:, None, :] == y[None, :, :]).mean(axis=(0, 1))
    return float(np.mean(gt + 0.5 * eq))


def probability_of_improvement(pairs: dict[str, tuple[np.ndarray, np.ndarray]],
                               reps: int = RLIABLE_REPS, seed: int = RLIABLE_SEED
                               ) -> dict[str, tuple[float, float, float]]:
    """P(X > Y) of each pair of (runs, tasks) score matrices (higher is better), averaged
    over the tasks (:func:`improvement`), with rliable's 95 % stratified independent
    bootstrap interval."""
    library, _ = _rliable()
    mats = {k: (_check_matrix(f"{k} (X)", x), _check_matrix(f"{k} (Y)", y))
            for k, (x, y) in pairs.items()}
    for k, (x, y) in mats.items():
        if x.shape[1] != y.shape[1]:
            raise ValueError(f"{k}: X has {x.shape[1]} tasks and Y {y.shape[1]}")
    with _seeded(seed):
        points, cis = library.get_interval_estimates(
            mats, lambda x, y: np.array([improvement(x, y)]), reps=reps)
    return {k: (float(points[k][0]), float(cis[k][0][0]), float(cis[k][1][0])) for k in mats}


def performance_profiles(scores: dict[str, np.ndarray], taus: np.ndarray,
                         reps: int = RLIABLE_REPS, seed: int = RLIABLE_SEED
                         ) -> dict[str, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The score distribution of each (runs, tasks) matrix: the fraction of its runs x
    tasks scoring above each tau, with 95 % stratified bootstrap bands: what rliable's
    ``create_performance_profile`` computes (its ``score_distributions`` under its
    ``get_interval_estimates``), here inside :func:`_seeded`: ``{name: (profile, low, high)}``."""
    library, _ = _rliable()
    mats = {k: _check_matrix(k, v) for k, v in scores.items()}
    tau = np.asarray(taus, dtype=float)
    with _seeded(seed):
        points, cis = library.get_interval_estimates(
            mats, lambda x: library.score_distributions(x, tau), reps=reps)
    return {k: (np.asarray(points[k]), np.asarray(cis[k][0]), np.asarray(cis[k][1]))
            for k in mats}
