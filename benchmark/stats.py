"""Bootstrap confidence intervals of a mean (percentile method)."""

from __future__ import annotations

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
