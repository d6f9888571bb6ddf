"""Paper-style figures of closed-loop traces (matplotlib).

The figures are plain :class:`matplotlib.figure.Figure` objects, not pyplot ones: they
render and save without a GUI, and importing this module leaves the caller's
matplotlib backend alone.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

#: A fixed colour for each named policy, the same in every figure (tab10, then others).
POLICY_COLORS = {"edobc": "#7f7f7f", "fuzzy": "#d62728", "best_fixed_paper": "#ff7f0e",
                 "best_fixed": "#1f77b4", "switching": "#9467bd", "fuzzy_tuned": "#8c564b",
                 "fuzzy_distilled": "#e377c2", "ppo": "#2ca02c", "oracle_const": "#000000",
                 "best_fixed_per_preference": "#1f77b4", "ppo_preference": "#17becf"}
_SPARE_COLORS = ("#bcbd22", "#393b79", "#ad494a", "#637939", "#843c39", "#7b4173",
                 "#3182bd", "#e6550d", "#31a354")


def policy_color(name: str) -> str:
    """The colour of a policy in every figure: fixed for the named ones, and for any other
    name one of a spare palette chosen by a stable hash of the name."""
    if name in POLICY_COLORS:
        return POLICY_COLORS[name]
    import zlib

    return _SPARE_COLORS[zlib.crc32(name.encode()) % len(_SPARE_COLORS)]


def new_figure(figsize: tuple[float, float], **subplots: Any) -> tuple[Figure, Any]:
    """A constrained-layout figure outside pyplot and its axes (``Figure.subplots`` args)."""
    fig = Figure(figsize=figsize, layout="constrained")
    return fig, fig.subplots(**subplots)


#: policies drawn first, under the others (references that would hide them)
DRAWN_FIRST = ("oracle_const", "edobc")


def trace_figure(runs: Mapping[str, Mapping[str, np.ndarray]], title: str,
                 delta_frac: float = 0.1, valve: bool = True) -> Figure:
    """Stacked panels, runs overlaid, laid out like the paper's Figs. 11-14: (a) load
    command, (b) velocity command, adjusted command and velocity, (c) velocity
    tracking error, (d) load force with its band, and (e) the valve command.

    Each run has its policy's colour (:func:`policy_color`, the same in every figure);
    ``oracle_const`` and ``edobc`` are drawn first, under the others; one legend, outside
    the panels on the right, names the policies and the line styles.

    Args:
        runs: label -> traces (the keys of ``run_scenario(...).traces``).
        title: figure title.
        delta_frac: half-width of the allowed force band as a fraction of F_Ld.
        valve: False drops panel (e), as in the paper.
    """
    n = 5 if valve else 4
    fig, axes = new_figure((9.5, 2.0 * n), nrows=n, ncols=1, sharex=True)
    first = next(iter(runs.values()))
    t = first["t"]
    axes[0].plot(t, first["load_command"], color="k")
    axes[0].set_ylabel("(a) load cmd\nu_l [V]")
    handles = axes[1].plot(t, 1e3 * first["velocity_command"], color="k", ls="--", lw=1.2,
                           label="velocity command")
    fd = 1e-3 * first["load_force_nominal"]
    handles.append(axes[3].fill_between(t, fd * (1 - delta_frac), fd * (1 + delta_frac),
                                        color="0.85", label="allowed band F_Ld ± δ"))
    handles += axes[3].plot(t, fd, color="0.4", lw=0.8, ls="--", label="F_Ld")
    adjusted = False
    order = sorted(runs, key=lambda name: name not in DRAWN_FIRST)  # stable: else as given
    for label in order:
        tr = runs[label]
        color = policy_color(label)
        handles += axes[1].plot(t, 1e3 * tr["velocity"], lw=0.8, color=color, label=label)
        if not np.array_equal(tr["velocity_adjusted"], tr["velocity_command"]):
            axes[1].plot(t, 1e3 * tr["velocity_adjusted"], lw=1.2, ls=":", color=color)
            adjusted = True
        axes[2].plot(t, 1e3 * (tr["velocity_command"] - tr["velocity"]), lw=0.8, color=color)
        axes[3].plot(t, 1e-3 * tr["load_force"], lw=0.8, color=color)
        if valve:
            axes[4].plot(t, tr["valve"], lw=0.6, color=color)
    if adjusted:
        handles += axes[1].plot([], [], color="0.3", ls=":", lw=1.2,
                                label="adjusted command (dotted, its policy's colour)")
    axes[1].set_ylabel("(b) velocity\n[mm/s]")
    axes[2].set_ylabel("(c) error ẋd − x2\n[mm/s]")
    axes[3].set_ylabel("(d) load force\n[kN]")
    if valve:
        axes[4].set_ylabel("(e) valve u [V]")
    axes[-1].set_xlabel("time [s]")
    for ax in axes:
        ax.grid(True, lw=0.3)
    fig.legend(handles=handles, loc="outside right upper", fontsize=7)
    fig.suptitle(title)
    return fig


def save_trace_figure(path: str | Path, runs: Mapping[str, Mapping[str, np.ndarray]],
                      title: str, delta_frac: float = 0.1, valve: bool = True) -> Path:
    """Write :func:`trace_figure` to a PNG; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig = trace_figure(runs, title, delta_frac, valve)
    fig.savefig(path, dpi=110)
    return path


def format_table(rows: Sequence[Mapping[str, object]], columns: Sequence[str]) -> str:
    """A Markdown table of ``rows`` (floats with 4 significant digits)."""
    def fmt(v: object) -> str:
        return f"{v:.4g}" if isinstance(v, float) else str(v)

    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(fmt(r[c]) for c in columns) + " |" for r in rows]
    return "\n".join(lines)
