"""The reference results' figures (matplotlib, no GUI): the learning curves on the
validation suite and the performance profiles of each suite
(:func:`hydro_env.benchmark.reference_results.write_report`)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from . import stats
from .plotting import policy_color, save_png

#: The colours of the algorithms, in the order of the results folder (tab10 without
#: best_fixed's blue and fuzzy's red, which mark the baselines)
_ALGO_COLORS = ("#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22",
                "#17becf", "#393b79", "#637939", "#ad494a", "#3182bd")


def _colors(names: list[str]) -> dict[str, str]:
    """A distinct colour per algorithm, the baselines' own colours for them."""
    algos = [n for n in names if n not in ("best_fixed", "fuzzy")]
    out = {n: _ALGO_COLORS[i % len(_ALGO_COLORS)] for i, n in enumerate(algos)}
    return {**out, **{n: policy_color(n) for n in names if n not in out}}


#: The curves' panels: a curve.csv column (or the square root of one) and its label
_PANELS = (("total_cost", "validation total_cost (lambda = 0.5)", False),
           ("velocity_term", "velocity_nrms", True), ("force_term", "force_nrms", True))


def _baseline_value(bases: dict[str, Any], name: str, key: str, root: bool) -> float:
    eps = bases[name].runs[0].episodes["validation"].values()
    v = float(np.mean([m[key] for m in eps]))
    return float(np.sqrt(v)) if root else v


def _band(values: np.ndarray, reps: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean over seeds (rows) at each point (columns), with rliable's 95 % bootstrap
    interval over the seeds."""
    mean, low, high = [], [], []
    for j in range(values.shape[1]):
        m, lo, hi = stats.mean_over_runs({"x": values[:, j]}, reps=reps)["x"]
        mean.append(m)
        low.append(lo)
        high.append(hi)
    return np.array(mean), np.array(low), np.array(high)


def plot_curves(algos: dict[str, Any], bases: dict[str, Any], path: Path,
                reps: int = stats.RLIABLE_REPS) -> None:
    """Validation total_cost, velocity_nrms and force_nrms against environment steps (top)
    and training wall time (bottom, validations excluded), mean and 95 % interval over
    seeds, with best_fixed and fuzzy as horizontal lines."""
    fig = Figure(figsize=(15, 8.5), layout="constrained")
    axes = fig.subplots(2, len(_PANELS))
    colors = _colors(list(algos))
    for label, a in algos.items():
        n = min(len(r.curve) for r in a.runs)  # the validations every seed has
        color = colors[label]
        for col, (key, _, root) in enumerate(_PANELS):
            y = np.array([[row[key] for row in r.curve[:n]] for r in a.runs])
            y = np.sqrt(y) if root else y
            mean, low, high = _band(y, reps)
            steps = np.array([row["steps"] for row in a.runs[0].curve[:n]])
            minutes = np.mean([[row["training_time_s"] / 60 for row in r.curve[:n]]
                               for r in a.runs], axis=0)
            for ax, x in ((axes[0, col], steps), (axes[1, col], minutes)):
                ax.plot(x, mean, color=color, label=f"{label} ({len(a.runs)} seeds)")
                ax.fill_between(x, low, high, color=color, alpha=0.2, linewidth=0)
    for col, (key, title, root) in enumerate(_PANELS):
        for row, xlabel in enumerate(("environment steps", "training wall time per seed, min")):
            ax = axes[row, col]
            for name, style in (("best_fixed", "--"), ("fuzzy", ":")):
                ax.axhline(_baseline_value(bases, name, key, root), color=policy_color(name),
                           linestyle=style, linewidth=1.2, label=name)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(xlabel)
            ax.set_ylabel(title)
            ax.grid(True, which="both", alpha=0.3)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside right upper", fontsize=9)
    fig.suptitle("Reference runs on the validation suite: mean and 95 % bootstrap interval "
                 "over seeds (rliable); lower is better")
    save_png(fig, path, dpi=90)


#: The thresholds of the performance profiles: oracle ratios (1 = oracle_const's cost)
PROFILE_TAUS = np.linspace(0.0, 1.2, 49)


def plot_profiles(scores: dict[str, np.ndarray], suite: str, path: Path,
                  reps: int = stats.RLIABLE_REPS) -> None:
    """The performance profile of every algorithm and baseline on one suite: the fraction
    of runs x tasks whose oracle ratio exceeds tau, with 95 % bands."""
    profiles = stats.performance_profiles(scores, PROFILE_TAUS, reps=reps)
    fig = Figure(figsize=(8.5, 5.5), layout="constrained")
    ax = fig.subplots()
    colors = _colors(list(profiles))
    for name, (p, low, high) in profiles.items():
        color = colors[name]
        ax.plot(PROFILE_TAUS, p, color=color, label=name,
                linestyle="--" if name in ("best_fixed", "fuzzy") else "-")
        ax.fill_between(PROFILE_TAUS, low, high, color=color, alpha=0.15, linewidth=0)
    ax.set_xlabel("oracle ratio tau (oracle_const's cost / the run's, per scenario)")
    ax.set_ylabel("fraction of runs x scenarios with score > tau")
    ax.set_title(f"Performance profiles on {suite} (rliable score distributions)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="lower left")
    save_png(fig, path, dpi=90)
