"""Two-objective fronts: Pareto sets, hypervolume with a bootstrap CI, and their figures.

The benchmark's two objectives are the normalized RMS velocity error against the original
command and band violation over a suite's episodes (``velocity_nrms``, ``force_nrms``:
the square roots of the means of the cost's two terms, ``hydro_env.metrics``), both
lower-is-better. A scheduler conditioned on the preference lambda (docs/env.md "The
trade-off as an input") gives one point per preference of the set (:data:`PREFERENCES`):
its objectives over a suite's episodes at that lambda. Its *hypervolume* is the area
those points dominate inside the box up to :data:`HYPERVOLUME_REFERENCE`.

    python -m hydro_env.tools.fronts configs/fronts_test.yaml configs/fronts_shift.yaml \
        --out results/fronts

draws the stored fronts (``hydro-bench --preferences`` writes one ``fronts.yaml`` per
run; the shipped agent's on ``test`` and ``shift`` are stored as
``configs/fronts_<suite>.yaml``) and prints each policy's hypervolume with its CI.
"""

from __future__ import annotations

import sys
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.protocol import PREFERENCES
from hydro_env.metrics import OBJECTIVE_NAMES

#: The hypervolume's reference point, (velocity_nrms, force_nrms): in multiples of v_ref and
#: delta. It is worse on both axes than every point of the 11 x 25 constant grid's fronts
#: on ``test`` (nadir 7.6, 12.1) and ``shift`` (15.3, 10.9), so that every sensible
#: scheduler's point counts, and round. Points beyond it (oscillating constants, hundreds
#: of v_ref) add nothing. v1's was (20 mm/s, 12 kN), in its RMS objectives.
HYPERVOLUME_REFERENCE = (20.0, 15.0)
#: The objectives, in axis order.
OBJECTIVES = OBJECTIVE_NAMES


def pareto_mask(points: np.ndarray | Sequence[Sequence[float]]) -> np.ndarray:
    """Which of ``points`` (shape (n, 2), both axes minimized) no other point dominates
    (lower or equal on both axes and lower on one); equal points are all kept."""
    p = np.atleast_2d(np.asarray(points, dtype=float))
    le = np.all(p[None, :, :] <= p[:, None, :], axis=2)  # [i, j]: j is <= i on both
    lt = np.any(p[None, :, :] < p[:, None, :], axis=2)
    return ~np.any(le & lt, axis=1)


def hypervolume(points: np.ndarray | Sequence[Sequence[float]],
                reference: Sequence[float] = HYPERVOLUME_REFERENCE) -> float:
    """The area (in the objectives' units, multiples of v_ref x multiples of delta)
    dominated by ``points`` (shape (n, 2), minimized) and bounded
    by ``reference``: the union of the boxes [x, ref_x] x [y, ref_y]. Points not below the
    reference on both axes add nothing."""
    p = np.atleast_2d(np.asarray(points, dtype=float))
    if p.size == 0:
        return 0.0
    if p.shape[1] != 2 or not np.all(np.isfinite(p)):
        raise ValueError(f"points must be finite (n, 2), got shape {p.shape}")
    rx, ry = (float(r) for r in reference)
    p = p[(p[:, 0] < rx) & (p[:, 1] < ry)]
    area, level = 0.0, ry
    for x, y in p[np.lexsort((p[:, 1], p[:, 0]))]:  # by x, then y
        if y < level:  # a point of the front: it adds the strip above it, below the last
            area += (rx - x) * (level - y)
            level = y
    return float(area)


def hypervolume_ci(velocity: np.ndarray, force: np.ndarray,
                   reference: Sequence[float] = HYPERVOLUME_REFERENCE, confidence: float = 0.95,
                   n_resamples: int = 2000, seed: int = 0) -> tuple[float, float, float]:
    """The hypervolume of a policy's points and its percentile-bootstrap CI.

    Args:
        velocity, force: per-episode terms (``velocity_term``, ``force_term``), shape
            (episodes, points): column k holds the policy's episodes at its k-th preference
            (one column for a preference-free policy). The episodes are resampled together
            across the columns (they are the same episodes), and each resample's points are
            the objectives of the columns, the square roots of their means.

    Returns:
        ``(hypervolume, low, high)`` of the points of the means.
    """
    v, f = (np.atleast_2d(np.asarray(a, dtype=float)) for a in (velocity, force))
    if v.shape != f.shape or v.size == 0:
        raise ValueError(f"velocity and force need one equal, non-empty shape, got {v.shape} "
                         f"and {f.shape}")
    point = hypervolume(np.sqrt(np.column_stack([v.mean(axis=0), f.mean(axis=0)])), reference)
    n = v.shape[0]
    if n == 1:
        return point, point, point
    idx = np.random.default_rng(seed).integers(0, n, size=(n_resamples, n))
    vals = [hypervolume(np.sqrt(np.column_stack([v[i].mean(axis=0), f[i].mean(axis=0)])),
                        reference) for i in idx]
    alpha = (1.0 - confidence) / 2.0
    lo, hi = np.quantile(vals, [alpha, 1.0 - alpha])
    return point, float(lo), float(hi)


def grid_front(velocity: np.ndarray, force: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The Pareto front of a grid's mean points, sorted by velocity: (velocity, force)."""
    v, f = np.asarray(velocity, dtype=float), np.asarray(force, dtype=float)
    keep = pareto_mask(np.column_stack([v, f]))
    order = np.argsort(v[keep])
    return v[keep][order], f[keep][order]


# --------------------------------------------------------------------------- figures

#: The per-preference references of a front figure and how they are drawn.
_REFERENCE_STYLE = {"oracle_const": {"marker": "D", "ls": ":"},
                    "best_fixed_per_preference": {"marker": "s", "ls": "--"}}


def _label_preferences(ax: Any, pending: list[tuple[float, float, float, str]],
                       xlim: tuple[float, float], ylim: tuple[float, float]) -> None:
    """The lambda labels of conditioned policies' points ``(lambda, velocity, force,
    colour)``: one per point, skipped where it would overlap one already placed (in axes
    fractions, the velocity axis logarithmic)."""
    labelled: list[tuple[float, float]] = []
    lx = np.log10(xlim)
    for preference, vm, fm, color in pending:
        at = ((np.log10(vm) - lx[0]) / (lx[1] - lx[0]), (fm - ylim[0]) / (ylim[1] - ylim[0]))
        if any(abs(at[0] - a) < 0.06 and abs(at[1] - b) < 0.04 for a, b in labelled):
            continue
        labelled.append(at)
        ax.annotate(f"λ {preference:g}", (vm, fm), textcoords="offset points", xytext=(6, 5),
                    fontsize=7, color=color)


def front_figure(fronts: Mapping[str, Any], path: str | Path, label: str | None = None) -> Path:
    """One suite's fronts (``label`` None) or one scenario's, from a ``fronts.yaml``
    mapping (:func:`hydro_env.tools.hydro_bench` writes it): the constant grid's points
    and front, each conditioned policy's points at the preferences (markers, not joined:
    a straight segment on the log axis is no schedule's point; labelled with lambda where
    the labels do not collide, 95 % CI whiskers on the suite's figure), ``best_fixed`` and
    ``oracle_const`` at each preference, and the preference-free policies as points; the
    axes on the region of interest, with an arrow to "better"."""
    from hydro_env.benchmark.plotting import (
        FORCE_AXIS,
        VELOCITY_AXIS,
        mark_better,
        new_figure,
        policy_color,
        policy_marker,
        region_of_interest,
        save_png,
    )

    part = fronts if label is None else fronts["scenarios"][label]
    fig, ax = new_figure((9.0, 5.2))
    g = part["grid"]
    gv, gf = np.asarray(g["velocity_nrms"]), np.asarray(g["force_nrms"])
    ax.scatter(gv, gf, s=8, color="0.8", label=f"constant (m_c, b_c), {len(gv)}-point log grid")
    fv, ff = grid_front(gv, gf)
    ax.plot(fv, ff, color="0.5", lw=1.0, label="front of the constants")
    px, py = list(fv), list(ff)
    pending = []
    for name, pol in part["policies"].items():
        pts = pol["points"]
        v = np.array([p["velocity_nrms"] for p in pts])
        f = np.array([p["force_nrms"] for p in pts])
        px += list(v)
        py += list(f)
        color = policy_color(name)
        style = _REFERENCE_STYLE.get(name, {"marker": policy_marker(name), "ls": "-"})
        if pol["conditioned"]:
            preferences = ", ".join(f"{p['preference']:g}" for p in pts)
            ax.plot(v, f, color=color, ls="none", marker=style["marker"], ms=6,
                    mec="white", mew=0.5, label=f"{name}, at lambda = {preferences}", zorder=3)
            if name not in _REFERENCE_STYLE:
                pending += [(p["preference"], p["velocity_nrms"],
                             p["force_nrms"], color) for p in pts]
        else:
            ax.plot(v, f, ls="none", marker=policy_marker(name), ms=10, color=color,
                    mec="white", mew=0.5, label=f"{name} (preference-free)", zorder=4)
        if label is None and "velocity_ci" in pts[0]:
            for p in pts:
                (vl, vh), (fl, fh) = p["velocity_ci"], p["force_ci"]
                vm, fm = p["velocity_nrms"], p["force_nrms"]
                ax.errorbar(vm, fm, xerr=[[vm - vl], [vh - vm]], yerr=[[fm - fl], [fh - fm]],
                            fmt="none", ecolor=color, lw=0.8, capsize=2, zorder=2)
    rx, ry = fronts["reference_point"]
    if label is None:  # the suite's hypervolume is taken against it: in view
        px, py = [*px, rx], [*py, ry]
    xlim, ylim = region_of_interest(np.array(px), np.array(py))
    ax.set_xscale("log")
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    _label_preferences(ax, pending, xlim, ylim)
    if label is None:
        ax.plot([rx], [ry], marker="x", color="k", ls="none", ms=8,
                label=f"hypervolume reference ({rx:g}, {ry:g})")
    ax.set_xlabel(VELOCITY_AXIS)
    ax.set_ylabel(FORCE_AXIS)
    where = f"suite {fronts['suite']}" if label is None else f"{label} (suite {fronts['suite']})"
    ax.set_title(f"{where}: means over {part['episodes']} episodes at each preference"
                 + (", 95 % CI whiskers" if label is None else ""), fontsize=10)
    ax.grid(True, lw=0.3)
    mark_better(ax, gv, gf)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)
    return save_png(fig, path)


def draw_fronts(fronts: Mapping[str, Any], out: str | Path, prefix: str = "fronts"
                ) -> list[Path]:
    """The suite's figure ``<prefix>_<suite>.png`` and one per paper figure of the suite
    (``<prefix>_<suite>_<label>.png``)."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    suite = Path(str(fronts["suite"])).name
    paths = [front_figure(fronts, out / f"{prefix}_{suite}.png")]
    for label in fronts.get("scenarios", {}):
        paths.append(front_figure(fronts, out / f"{prefix}_{suite}_{label}.png", label))
    return paths


def hypervolume_markdown(fronts: Mapping[str, Any]) -> str:
    """Each policy's hypervolume [95 % CI] against the reference point, and the constant
    grid's (its whole front, no CI: stored means)."""
    rx, ry = fronts["reference_point"]
    lines = [f"| policy | points | hypervolume (velocity_nrms x force_nrms, reference ({rx:g}, "
             f"{ry:g})) |",
             "|---|---|---|"]
    for name, pol in fronts["policies"].items():
        hv, lo, hi = pol["hypervolume"]
        lines.append(f"| {name} | {len(pol['points'])} | {hv:.4g} [{lo:.4g}, {hi:.4g}] |")
    g = fronts["grid"]
    hv = hypervolume(np.column_stack([g["velocity_nrms"], g["force_nrms"]]),
                     (rx, ry))
    lines.append(f"| constant grid (its front) | {len(g['velocity_nrms'])} | {hv:.4g} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Command line: draw stored fronts and print their hypervolumes."""
    from hydro_env.benchmark.outdir import OneLineParser
    from hydro_env.yaml_files import read_yaml

    p = OneLineParser(prog="python -m hydro_env.tools.fronts",
                      description="Draw stored two-objective fronts (fronts.yaml of hydro-bench "
                                  "--preferences) and print their hypervolumes.")
    p.add_argument("files", nargs="+", type=Path, help="fronts YAML files")
    p.add_argument("--out", type=Path, default=Path("results/fronts"), help="figure folder")
    a = p.parse_args(argv)
    for f in a.files:
        if not f.is_file():
            print(f"fronts: {f}: no such file", file=sys.stderr)
            return 2
    for f in a.files:
        data = read_yaml(f)
        missing = [k for k in ("suite", "reference_point", "grid", "policies", "episodes")
                   if k not in data]
        if missing:
            print(f"fronts: {f}: not a fronts file (no {', '.join(missing)})", file=sys.stderr)
            return 2
        print(f"## suite {data['suite']} (preferences {', '.join(f'{x:g}' for x in PREFERENCES)})"
              f"\n\n{hypervolume_markdown(data)}")
        for path in draw_fronts(data, a.out):
            print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    run_command(main, "fronts")
