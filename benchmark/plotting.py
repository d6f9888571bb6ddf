"""Paper-style figures of closed-loop traces (matplotlib).

The figures are plain :class:`matplotlib.figure.Figure` objects, not pyplot ones: they
render and save without a GUI, and importing this module leaves the caller's
matplotlib backend alone.
"""

from __future__ import annotations

import textwrap
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

#: policies drawn first, under the others (references that would hide them)
DRAWN_FIRST = ("oracle_const", "edobc")

#: A fixed colour for each named policy, the same in every figure; none is grey or black,
#: which belong to the constant grid, the commands and F_Ld.
POLICY_COLORS = {"edobc": "#bcbd22", "fuzzy": "#d62728", "best_fixed_paper": "#ff7f0e",
                 "best_fixed": "#1f77b4", "switching": "#9467bd", "fuzzy_tuned": "#17becf",
                 "fuzzy_distilled": "#e377c2", "ppo": "#2ca02c", "oracle_const": "#7b4173",
                 "best_fixed_per_preference": "#1f77b4", "ppo_preference": "#393b79"}
_SPARE_COLORS = ("#8c564b", "#ad494a", "#637939", "#843c39", "#3182bd", "#e6550d", "#31a354")
#: A marker for each named policy in the scatter figures, so that points that overlap stay
#: apart (others: a circle)
POLICY_MARKERS = {"edobc": "s", "fuzzy": "*", "best_fixed_paper": "v", "best_fixed": "P",
                  "switching": "X", "fuzzy_tuned": "D", "fuzzy_distilled": "d", "ppo": "o",
                  "oracle_const": "h", "best_fixed_per_preference": "P", "ppo_preference": "o"}
#: A line style for each named policy in the trace figures (others: solid)
POLICY_LINES = {"edobc": "-.", "best_fixed": "--", "best_fixed_paper": "--", "oracle_const": ":"}
#: The policies of a trace figure's first page, in this order, where the run has them: the
#: paper's table, the strongest constant, the shipped learned scheduler, plain EDOBC
TRACE_FIRST_PAGE = ("fuzzy", "best_fixed", "ppo", "edobc")


def policy_color(name: str) -> str:
    """The colour of a policy in every figure: fixed for the named ones, and for any other
    name one of a spare palette chosen by a stable hash of the name."""
    if name in POLICY_COLORS:
        return POLICY_COLORS[name]
    import zlib

    return _SPARE_COLORS[zlib.crc32(name.encode()) % len(_SPARE_COLORS)]


def policy_marker(name: str) -> str:
    """The marker of a policy in every scatter figure."""
    return POLICY_MARKERS.get(name, "o")


def new_figure(figsize: tuple[float, float], **subplots: Any) -> tuple[Figure, Any]:
    """A constrained-layout figure outside pyplot and its axes (``Figure.subplots`` args)."""
    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.subplots(**subplots)


#: the modules whose code draws the figures: a PNG written by :func:`save_png` carries their
#: digest, and ``tests/test_readme.py`` fails when a README image's digest is not today's
DRAWING_MODULES = ("benchmark/plotting.py", "benchmark/reference_plots.py", "tools/fronts.py",
                   "tools/fuzzy_cli.py")
#: the PNG text key of that digest
STAMP_KEY = "hydro-impedance drawing code"


def drawing_digest() -> str:
    """sha256 (16 hex digits) of the figure-drawing modules' sources (:data:`DRAWING_MODULES`)."""
    import hashlib

    # this module is ``benchmark/`` of the checkout or ``hydro_env/benchmark`` installed; the
    # commands are ``hydro_tools/`` or ``hydro_env/tools``
    root = Path(__file__).resolve().parent.parent
    folders = {"benchmark": "benchmark",
               "tools": "hydro_tools" if (root / "hydro_tools").is_dir() else "tools"}

    def source(name: str) -> bytes:
        folder, file = name.split("/")
        return (root / folders[folder] / file).read_bytes()

    return hashlib.sha256(b"".join(source(n) for n in DRAWING_MODULES)).hexdigest()[:16]


def save_png(fig: Figure, path: str | Path, dpi: int = 100) -> Path:
    """Write ``fig`` as a PNG stamped with :func:`drawing_digest` (a text chunk), so that an
    image can be told to come from today's drawing code; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, metadata={STAMP_KEY: drawing_digest()})
    return path


def scenario_title(scenario: str) -> str:
    """A plain title for a scenario: "Fig. 11: load -1 → -0.7 → -1 V, 20 mm/s" for a paper
    figure (its command and load steps), else its name."""
    from hydro_env.scenario import load_scenario

    try:
        sc = load_scenario(scenario)
    except (ValueError, FileNotFoundError, TypeError):
        return str(scenario)
    name = Path(str(scenario)).stem
    head = f"Fig. {name.removeprefix('paper_fig')}" if name.startswith("paper_fig") else name
    vel, load = sc.velocity, sc.load
    if vel.kind == "sine" and vel.amplitude == 0.0:
        speed = f"{1e3 * vel.offset:g} mm/s"
    elif vel.kind == "sine":
        speed = f"{1e3 * vel.offset:g} ± {1e3 * vel.amplitude:g} mm/s sine"
    else:
        speed = f"{vel.kind} velocity command"
    levels = [v for _, v in load.steps] if load.kind == "steps" else [load.offset]
    if len(levels) > 1:
        return f"{head}: load step {' → '.join(f'{v:g}' for v in levels)} V, {speed}"
    return f"{head}: load {levels[0]:g} V, {speed}"


def trace_figure(runs: Mapping[str, Mapping[str, np.ndarray]], title: str,
                 delta_frac: float = 0.1, valve: bool = True, u_max: float | None = None
                 ) -> Figure:
    """Stacked panels, runs overlaid, laid out like the paper's Figs. 11-14: (a) load
    command, (b) velocity command and velocity (with each policy's adjusted command where
    it bends it), (c) velocity tracking error, (d) load force with its band, and (e) the
    valve command with its saturation.

    Each run has its policy's colour and line style (:func:`policy_color`, the same in
    every figure); ``oracle_const`` and ``edobc`` are drawn first, under the others; one
    legend, outside the panels on the right, names the policies and the line styles. Keep
    ``runs`` to a few policies (:data:`TRACE_FIRST_PAGE`): more hide each other.

    Args:
        runs: label -> traces (the keys of ``run_scenario(...).traces``).
        title: figure title (:func:`scenario_title`).
        delta_frac: half-width of the allowed force band as a fraction of F_Ld.
        valve: False drops panel (e), as in the paper.
        u_max: V, the servo valve's saturation, drawn in panel (e) with the share of the
            time each run spends there (default: ``ActuatorParams.default().u_max``).
    """
    if u_max is None:
        from hydro_env.params import ActuatorParams

        u_max = ActuatorParams.default().u_max
    n = 5 if valve else 4
    fig, axes = new_figure((9.5, 1.9 * n), nrows=n, ncols=1, sharex=True)
    first = next(iter(runs.values()))
    t = first["t"]
    axes[0].plot(t, first["load_command"], color="k")
    axes[0].set_ylabel("(a) load cmd\nu_l [V]")
    handles = axes[1].plot(t, 1e3 * first["velocity_command"], color="k", ls="--", lw=1.2,
                           label="velocity command")
    fd = 1e-3 * first["load_force_nominal"]
    handles.append(axes[3].fill_between(t, fd * (1 - delta_frac), fd * (1 + delta_frac),
                                        color="0.88", label="allowed band F_Ld ± δ"))
    handles += axes[3].plot(t, fd, color="0.5", lw=0.8, ls=(0, (1, 2)), label="F_Ld")
    adjusted = False
    order = sorted(runs, key=lambda name: name not in DRAWN_FIRST)  # stable: else as given
    saturated = []
    for label in order:
        tr = runs[label]
        color, ls = policy_color(label), POLICY_LINES.get(label, "-")
        handles += axes[1].plot(t, 1e3 * tr["velocity"], lw=0.9, color=color, ls=ls, label=label)
        if not np.array_equal(tr["velocity_adjusted"], tr["velocity_command"]):
            axes[1].plot(t, 1e3 * tr["velocity_adjusted"], lw=0.8, ls=":", color=color, alpha=0.8)
            adjusted = True
        axes[2].plot(t, 1e3 * (tr["velocity_command"] - tr["velocity"]), lw=0.8, color=color, ls=ls)
        axes[3].plot(t, 1e-3 * tr["load_force"], lw=0.8, color=color, ls=ls)
        if valve:
            axes[4].plot(t, tr["valve"], lw=0.6, color=color, ls=ls)
            at_limit = int(np.sum(np.abs(tr["valve"]) >= 0.999 * u_max))
            if at_limit:
                dt_ms = 1e3 * float(t[1] - t[0]) if len(t) > 1 else 1.0
                saturated.append(f"{label} {at_limit * dt_ms:.0f} ms")
    if adjusted:
        handles += axes[1].plot([], [], color="0.3", ls=":", lw=0.8,
                                label="adjusted command (dotted, its policy's colour)")
    axes[1].set_ylabel("(b) velocity\n[mm/s]")
    axes[2].set_ylabel("(c) error ẋd − x2\n[mm/s]")
    axes[3].set_ylabel("(d) load force\n[kN]")
    if valve:
        axes[4].set_ylabel("(e) valve u [V]")
        for sign in (-1, 1):
            axes[4].axhline(sign * u_max, color="k", lw=0.6, ls=(0, (4, 2)))
        note = (f"valve at its ±{u_max:g} V limit: " + ", ".join(saturated)) if saturated else \
            f"the valve never reaches its ±{u_max:g} V limit"
        axes[4].text(0.01, 0.04, note, transform=axes[4].transAxes,
                     fontsize=7, va="bottom", bbox={"fc": "white", "ec": "none", "alpha": 0.8})
    axes[-1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, lw=0.3)
    fig.legend(handles=handles, loc="outside lower center", ncols=4, fontsize=7)
    fig.suptitle(title)
    return fig


def save_trace_figure(path: str | Path, runs: Mapping[str, Mapping[str, np.ndarray]],
                      title: str, delta_frac: float = 0.1, valve: bool = True) -> Path:
    """Write :func:`trace_figure` to a stamped PNG (:func:`save_png`); returns the path."""
    return save_png(trace_figure(runs, title, delta_frac, valve), path, dpi=110)


def trace_pages(names: Sequence[str]) -> list[list[str]]:
    """The policies of a scenario's trace figures: the first page holds those of
    :data:`TRACE_FIRST_PAGE` the run has (the first policies run, when it has none), the
    second every policy; a run of at most four policies has one page."""
    names = list(names)
    if len(names) <= len(TRACE_FIRST_PAGE):
        return [names]
    first = [n for n in TRACE_FIRST_PAGE if n in names] or names[:len(TRACE_FIRST_PAGE)]
    return [first, names]


def region_of_interest(xs: np.ndarray, ys: np.ndarray, log_x: bool = True
                       ) -> tuple[tuple[float, float], tuple[float, float]]:
    """Axis limits around the points that matter (the policies and the front of the
    constants), with a margin: the grid's oscillating constants, decades to the right,
    stay outside."""
    xs, ys = np.asarray(xs, float), np.asarray(ys, float)
    ok = np.isfinite(xs) & np.isfinite(ys)
    xs, ys = xs[ok], ys[ok]
    if log_x:
        xlim = (float(xs.min()) / 1.4, float(xs.max()) * 1.6)
    else:
        span = float(xs.max() - xs.min()) or 1.0
        xlim = (float(xs.min()) - 0.08 * span, float(xs.max()) + 0.08 * span)
    top = float(ys.max()) or 1.0
    return xlim, (-0.04 * top, 1.12 * top)


def mark_better(ax: Any, grid_v: np.ndarray, grid_f: np.ndarray) -> None:
    """An arrow to the lower left, "better (lower on both)", and a note of how many of the
    grid's constants (``grid_v``, ``grid_f``) lie beyond the axes' limits, set before."""
    (x0, x1), (_, y1) = ax.get_xlim(), ax.get_ylim()
    grid_outside = int(np.sum((grid_v < x0) | (grid_v > x1) | (grid_f > y1)))
    ax.annotate("better: lower on both", xy=(0.015, 0.02), xytext=(0.07, 0.13),
                xycoords="axes fraction", textcoords="axes fraction", fontsize=8,
                arrowprops={"arrowstyle": "->", "color": "0.2"}, color="0.2")
    if grid_outside:
        ax.text(0.99, 0.99, f"{grid_outside} constants of the grid lie beyond the axes\n"
                "(they oscillate: decades more velocity error)", transform=ax.transAxes,
                ha="right", va="top", fontsize=7, color="0.4")


#: The axes of the objectives' figures (the Pareto plot and the fronts).
VELOCITY_AXIS = "velocity_nrms: RMS velocity error / v_ref (log scale)"
FORCE_AXIS = "force_nrms: RMS band violation / delta"

#: what oracle_const is, where it is drawn among the suite means
ORACLE_NOTE = "oracle_const (hindsight, not a policy)"
#: why it can lie off the front of the constants, under the figures that show it
ORACLE_FOOTNOTE = ("oracle_const takes each episode's cheapest constant in hindsight: the mean of "
                   "those episodes' points need not lie on the front of the constants' means.")


def pareto_figure(grid_v: np.ndarray, grid_f: np.ndarray, front: tuple[np.ndarray, np.ndarray],
                  points: Mapping[str, tuple[tuple[float, float, float], tuple[float, float, float]]],
                  title: str) -> Figure:
    """The two objectives, velocity_nrms against force_nrms (the normalized RMS velocity error
    and band violation, ``hydro_env.metrics.OBJECTIVE_NAMES``): every constant of the grid, the front of the
    constants (``front``: its velocities and forces, ``hydro_env.tools.fronts.grid_front``),
    and each policy's mean with its 95 % CI whiskers (``points``: name ->
    ((mean, low, high) velocity, (mean, low, high) force)), each with its own colour and
    marker; axes on the region of interest, an arrow to "better", and where points crowd,
    a panel of its own beside the whole that zooms on them."""
    fv, ff = front
    px = np.array([v[0] for v, _ in points.values()] + list(fv))
    py = np.array([f[0] for _, f in points.values()] + list(ff))
    xlim, ylim = region_of_interest(px, py)
    crowd = _crowded(points, xlim, ylim)
    if len(crowd) >= 2:  # the zoom, a panel of its own beside the whole
        fig, (ax, zoom) = new_figure((11.0, 5.6), ncols=2, width_ratios=(1.7, 1.0))
    else:
        fig, ax = new_figure((8.0, 5.6))
        zoom = None

    def draw(a: Any, small: bool = False) -> None:
        a.scatter(grid_v, grid_f, s=8, color="0.78", zorder=1,
                  label=f"constant (m_c, b_c), {len(grid_v)}-point log grid")
        a.plot(fv, ff, color="0.45", lw=1.0, zorder=1, label="front of the constants")
        for name, (v, f) in points.items():
            a.errorbar(v[0], f[0], xerr=[[v[0] - v[1]], [v[2] - v[0]]],
                       yerr=[[f[0] - f[1]], [f[2] - f[0]]], fmt=policy_marker(name),
                       capsize=2 if small else 3, ms=7, lw=0.8, elinewidth=0.7,
                       color=policy_color(name), mec="white", mew=0.5, zorder=3,
                       label=ORACLE_NOTE if name == "oracle_const" else name)
        a.set_xscale("log")
        a.grid(True, lw=0.3)

    draw(ax)
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.set_xlabel(VELOCITY_AXIS)
    ax.set_ylabel(FORCE_AXIS)
    ax.set_title(title, fontsize=10)
    mark_better(ax, grid_v, grid_f)
    if zoom is not None:
        cv = np.array([points[n][0][0] for n in crowd])
        cf = np.array([points[n][1][0] for n in crowd])
        draw(zoom, small=True)
        zoom.set_xscale("linear")  # a narrow range: plain ticks
        zoom.set_xlim(cv.min() / 1.15, cv.max() * 1.15)
        pad = 0.3 * max(float(cf.max() - cf.min()), 0.05 * float(cf.mean()))
        zoom.set_ylim(cf.min() - pad, cf.max() + pad)
        zoom.set_title("zoom on the crowded means (the whiskers run off)", fontsize=9)
        zoom.set_xlabel("velocity_nrms, multiples of v_ref")
        ax.indicate_inset_zoom(zoom, edgecolor="0.4")
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=4, fontsize=8)
    if "oracle_const" in points:
        ax.text(0.99, 0.86, textwrap.fill(ORACLE_FOOTNOTE, 60), transform=ax.transAxes,
                ha="right", va="top", fontsize=7, color="0.4")
    return fig


def _crowded(points: Mapping[str, Any], xlim: tuple[float, float], ylim: tuple[float, float]
             ) -> list[str]:
    """The policies whose means lie within 4 % of the axes' span of another's (log x)."""
    names = list(points)
    lx = np.log10([points[n][0][0] for n in names])
    y = np.array([points[n][1][0] for n in names])
    sx = np.log10(xlim[1]) - np.log10(xlim[0])
    sy = ylim[1] - ylim[0]
    out = []
    for i, n in enumerate(names):
        near = np.hypot((lx - lx[i]) / sx, (y - y[i]) / sy) < 0.04
        if near.sum() > 1:
            out.append(n)
    return out


def format_table(rows: Sequence[Mapping[str, object]], columns: Sequence[str]) -> str:
    """A Markdown table of ``rows`` (floats with 4 significant digits)."""
    def fmt(v: object) -> str:
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(fmt(r[c]) for c in columns) + " |" for r in rows]
    return "\n".join(lines)
