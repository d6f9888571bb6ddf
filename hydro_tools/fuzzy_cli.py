"""``hydro-fuzzy``: learn Mamdani tables and show what they learned.

    hydro-fuzzy tune                          # CMA-ES -> configs/fuzzy_tuned.yaml
    hydro-fuzzy tune --resume                 # continue from the checkpoint
    hydro-fuzzy tune --preference 0.9 --start configs/switching_preference_0.9.yaml \
        --out T.yaml --checkpoint T.json       # a table minimizing the cost at one lambda
    hydro-fuzzy distill                       # the shipped agent -> configs/fuzzy_distilled.yaml
    hydro-fuzzy show                          # rule tables in the paper's form + heat maps

``tune`` fits on ``train`` draws of the tuning seeds and selects on ``validation``;
``test`` is never touched (``docs/benchmark.md``). Bad arguments exit with code 2
and one line.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.baselines.fuzzy import (
    TABLES,
    FuzzyConfig,
    FuzzyScheduler,
    load_fuzzy_config,
    table_path,
    write_fuzzy_config,
)
from hydro_env.benchmark.executor import add_backend_arguments
from hydro_env.benchmark.outdir import OneLineParser

# --------------------------------------------------------------------------- show


def _label_or_value(cfg: FuzzyConfig, out: str, k: int, scheduler: FuzzyScheduler) -> str:
    """A consequent: the paper's label where the table keeps the paper's sets, else its value."""
    lab = cfg.sets[out][k]
    if not lab[1:].isdigit():
        return lab
    p = cfg.peaks_of(out)[k]
    m, b = scheduler.impedance_of(np.array(p), np.array(p))
    return f"{float(m if out == 'M' else b):.3g}"


def rule_tables(cfg: FuzzyConfig, title: str) -> str:
    """Both rule tables in the paper's Table 1 / Table 2 layout (Markdown)."""
    sch = FuzzyScheduler(cfg)
    lines = [f"### {title}", ""]
    for out, rows, table, unit in (("M", "abs_dF_c_dt", cfg.table_M, "m_c, N*s^2/m"),
                                   ("B", "dF_c", cfg.table_B, "b_c, N*s/m")):
        cols = cfg.sets["V_c"]
        lines.append(f"{out} ({unit}) from ({rows}, V_c); rows {rows}, columns V_c:")
        lines.append("")
        lines.append("| " + " | ".join([f"{rows} \\ V_c", *cols]) + " |")
        lines.append("|" + "---|" * (len(cols) + 1))
        for r, lab in enumerate(cfg.sets[rows]):
            cells = [_label_or_value(cfg, out, int(k), sch) for k in table[r]]
            lines.append("| " + " | ".join([lab, *cells]) + " |")
        lines.append("")
    sc = sch.scaling
    lines.append(f"Scaling: V_c over [{sc.v_cmd[0]:g}, {sc.v_cmd[1]:g}] m/s, |dF_c/dt| over "
                 f"[{sc.force_rate[0]:g}, {sc.force_rate[1]:.4g}] N/s, dF_Lmax = "
                 f"{sc.dF_Lmax:.4g} N; m_c in [{sc.m_c[0]:.3g}, {sc.m_c[1]:.3g}], b_c in "
                 f"[{sc.b_c[0]:.3g}, {sc.b_c[1]:.3g}], {sc.output_map} output map.")
    for name in ("V_c", "dF_c", "abs_dF_c_dt"):
        if name in cfg.peaks:
            lo, hi = cfg.universes[name]
            pk = ", ".join(f"{lo + f * (hi - lo):.3g}" for f in cfg.peaks[name])
            lines.append(f"{name} set peaks: {pk}.")
    return "\n".join(lines) + "\n"


def heatmap_figure(tables: dict[str, FuzzyConfig], path: str | Path,
                   rate_levels: Sequence[float] = (0.0, 0.2, 0.6), n: int = 121) -> Path:
    """:func:`heatmaps`, written to ``path`` (PNG)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    from hydro_env.benchmark.plotting import save_png

    save_png(heatmaps(tables, rate_levels, n), path, dpi=110)
    return path


def heatmaps(tables: dict[str, FuzzyConfig], rate_levels: Sequence[float] = (0.0, 0.2, 0.6),
             n: int = 121) -> Any:
    """log10 m_c at a few |dF_c/dt| levels and log10 b_c, over (V_c, dF_c), a row per table.

    The grid is in the paper's scaled inputs (Table 5's constants), so the tables are
    compared on the same signals: V_c on the x axis, dF_c = (F_L - F_Ld)/76970 N on y.
    M's rules read (|dF_c/dt|, V_c) and B's (dF_c, V_c), as in the paper's Tables 1 and
    2, so m_c changes with the level and b_c does not: one b_c panel per table.
    """
    from hydro_env.benchmark.plotting import new_figure

    v = np.linspace(0.0, 1.0, n)
    f = np.linspace(-0.25, 0.25, n)
    V, F = np.meshgrid(v, f)
    cols = len(rate_levels) + 1
    fig, axes = new_figure((3.0 * cols + 1.2, 2.5 * len(tables) + 0.6), nrows=len(tables),
                           ncols=cols, squeeze=False, sharex=True, sharey=True)
    im_m = im_b = None
    for row, (name, cfg) in enumerate(tables.items()):
        sch = FuzzyScheduler(cfg)
        for j, level in enumerate((*rate_levels, None)):
            obs = np.zeros((V.size, 3), dtype=np.float32)
            obs[:, 0], obs[:, 1], obs[:, 2] = V.ravel(), F.ravel(), level or 0.0
            m_c, b_c = sch.impedance_of(*sch.infer(*sch.table_inputs(obs)))
            ax = axes[row, j]
            if level is None:
                im_b = ax.pcolormesh(V, F, np.log10(b_c).reshape(V.shape), vmin=2, vmax=8,
                                     cmap="viridis", shading="auto")
            else:
                im_m = ax.pcolormesh(V, F, np.log10(m_c).reshape(V.shape), vmin=0, vmax=5,
                                     cmap="magma", shading="auto")
            if row == 0:  # one title per column
                ax.set_title("b_c" if level is None else f"m_c at |dF_c/dt| = {level:g}",
                             fontsize=9)
            if row == len(tables) - 1:
                ax.set_xlabel("V_c")
            if j == 0:  # the table's name labels its row
                ax.set_ylabel(f"{name}\ndF_c", fontsize=9)
    # one colour bar per quantity, beside the columns it colours
    if im_m is not None:
        bar = fig.colorbar(im_m, ax=axes[:, :-1], fraction=0.03, pad=0.01)
        bar.set_label("log10 m_c, N*s^2/m", fontsize=8)
    if im_b is not None:
        bar = fig.colorbar(im_b, ax=axes[:, -1], fraction=0.08, pad=0.02)
        bar.set_label("log10 b_c, N*s/m", fontsize=8)
    fig.suptitle("The tables' impedance over the scaled inputs (rows: tables)", fontsize=10)
    return fig


# --------------------------------------------------------------------------- CLI


class CliError(Exception):
    """A bad argument: one line, exit code 2."""


def _header(kind: str, command: str, seconds: float, extra: Sequence[str]) -> str:
    return "\n".join([f"{kind} Mamdani table (hydro_env.baselines.fuzzy_learn), same format as fuzzy.yaml",
                      "plus peaks and a scaling block.",
                      f"Produced by: {command} ({seconds:.0f} s wall)", *extra])


#: hydro-fuzzy tune's search settings a checkpoint records, with their defaults for a new search
SEARCH_DEFAULTS = {"popsize": 16, "sigma0": 0.15, "seed": 0, "train_draws": 64}


def _search_settings(a: argparse.Namespace, ckpt: Path) -> Any:
    """Fill ``a``'s search settings: on --resume the checkpoint's, refusing one given with
    another value (it would change the objective mid-search); else the defaults. Returns
    the checkpoint's state on --resume (read once, before anything is created), else None."""
    if not (a.resume and ckpt.is_file()):
        for name, default in SEARCH_DEFAULTS.items():
            if getattr(a, name) is None:
                setattr(a, name, default)
        return None
    from hydro_env.baselines.fuzzy_learn import load_state

    try:
        state = load_state(ckpt)
    except (ValueError, OSError) as exc:
        raise CliError(str(exc)) from None
    started = state.start
    for name in SEARCH_DEFAULTS:
        given, kept = getattr(a, name), started[name]
        if given is not None and given != kept:
            flag = "--" + name.replace("_", "-")
            raise CliError(f"{ckpt} was started with {flag} {kept:g}, not {given:g}: a resume "
                           "keeps the search's settings (or start again with --overwrite)")
        setattr(a, name, kept)
    return state


def _check_writable_file(path: Path, flag: str) -> None:
    """A file ``path`` can be written: not a folder, and its nearest existing folder is one
    this user can write in (checked before the work, not after it)."""
    if path.is_dir():
        raise CliError(f"{flag} {path} is a folder; give a file")
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise CliError(f"{flag} {path}: {parent} is not a folder")
    if not os.access(parent, os.W_OK | os.X_OK):
        raise CliError(f"{flag} {path}: cannot write in {parent}")


def _tune(a: argparse.Namespace, command: str) -> int:
    from hydro_env.baselines.fuzzy_learn import TuneSettings, tune

    ckpt = Path(a.checkpoint)
    if ckpt.resolve() == Path(a.out).resolve():
        raise CliError(f"--checkpoint and --out are one file ({ckpt}): the table would "
                       "overwrite the search's state")
    _check_writable_file(Path(a.out), "--out")  # before the search, not after its hours
    _check_writable_file(ckpt, "--checkpoint")
    if a.resume and not ckpt.is_file():
        raise CliError(f"--resume: no checkpoint at {ckpt}")
    if not a.resume and ckpt.exists() and not a.overwrite:
        raise CliError(f"{ckpt} exists: pass --resume to continue it or --overwrite to restart")
    resumed = _search_settings(a, ckpt)
    for name, value, lo, hi in (("--generations", a.generations, 1, 100_000),
                                ("--popsize", a.popsize, 4, 1024), ("--jobs", a.jobs, 1, 64),
                                ("--select-every", a.select_every, 1, 100_000),
                                ("--train-draws", a.train_draws, 1, 200)):  # the tuning seeds
        if not lo <= value <= hi:
            raise CliError(f"{name} must be in {lo}..{hi}, got {value}")
    if resumed is not None:
        began = resumed.preference
        if began != a.preference:
            label = "no --preference" if began is None else f"--preference {began:g}"
            raise CliError(f"{ckpt} was started with {label}: resume it with the same")
        if a.start is not None:
            raise CliError("--start begins a new search; --resume continues from the checkpoint")
    if not 0 < a.sigma0 <= 0.5:
        raise CliError(f"--sigma0 must be in (0, 0.5], got {a.sigma0}")
    if a.preference is not None and not 0.0 <= a.preference <= 1.0:
        raise CliError(f"--preference must be in [0, 1], got {a.preference}")
    if a.start is not None:
        from hydro_env.baselines.switching import load_switching

        try:
            load_switching(a.start)  # before anything is created
        except (OSError, KeyError, ValueError) as exc:
            raise CliError(f"--start: {a.start} is not a switching rule's YAML ({exc})") from None
    from hydro_env.benchmark.executor import executor_for

    try:
        executor_for(a.backend, a.jobs, a.address)  # Ray installed, an address only with it
    except ValueError as exc:
        raise CliError(str(exc)) from None
    ckpt.parent.mkdir(parents=True, exist_ok=True)
    t0 = time.time()
    settings = TuneSettings(generations=a.generations, popsize=a.popsize, sigma0=a.sigma0,
                            seed=a.seed, train_draws=a.train_draws, select_every=a.select_every,
                            preference=a.preference, start=a.start, jobs=a.jobs,
                            backend=a.backend, address=a.address)
    cfg, state = tune(ckpt, settings, resume=a.resume, progress=not a.no_progress)
    seconds = time.time() - t0
    last = state.history[-1] if state.history else {}
    cost = ("the environment's cost" if a.preference is None
            else f"the cost at preference {a.preference:g}")
    extra = [f"seed {a.seed}, {state.generation} generations x {a.popsize}, "
             f"{a.train_draws} train draws per evaluation, {cost};",
             f"validation cost of the selected table: {state.best_validation:.4f}; "
             f"last generation's best train cost: {last.get('best', float('nan')):.4f}"]
    write_fuzzy_config(cfg, a.out, _header("Tuned", command, seconds, extra))
    print(f"wrote {a.out}: validation cost {state.best_validation:.4f} ({seconds:.0f} s)")
    return 0


def _distill(a: argparse.Namespace, command: str) -> int:
    from hydro_env.agents.policies import PolicyError, model_path
    from hydro_env.agents.scheduler import AtPreference, load_scheduler
    from hydro_env.baselines.fuzzy_learn import DistillSettings, distill
    from hydro_env.features import is_conditioned

    try:
        model = model_path(a.model)  # a shipped alias or a model file (the policy registry)
    except PolicyError as exc:
        raise CliError(f"--model: {exc}") from None
    for name, value in (("--rounds", a.rounds), ("--iterations", a.iterations),
                        ("--draws", a.draws)):
        if value < 1:
            raise CliError(f"{name} must be >= 1, got {value}")
    if not 0.0 <= a.preference <= 1.0:
        raise CliError(f"--preference must be in [0, 1], got {a.preference:g}")
    _check_writable_file(Path(a.out), "--out")
    teacher: Any = load_scheduler(model)
    if is_conditioned(teacher.env_kwargs or {}):  # held at one lambda on the table's input
        teacher = AtPreference(teacher, a.preference)
    t0 = time.time()
    cfg, hist = distill(teacher, DistillSettings(rounds=a.rounds, draws=a.draws,
                                                 iterations=a.iterations, seed=a.seed),
                        progress=not a.no_progress)
    seconds = time.time() - t0
    extra = [f"teacher {model.name}, seed {a.seed}, {a.rounds} DAgger rounds x {a.iterations} "
             f"CMA-ES generations on {a.draws} train draws;"]
    extra += [f"round {h['round']}: {h['states']} states, imitation loss {h['loss']:.4f}, "
              f"validation cost {h['validation']:.4f}" for h in hist]
    write_fuzzy_config(cfg, a.out, _header("Distilled", command, seconds, extra))
    print(f"wrote {a.out} ({seconds:.0f} s)")
    return 0


def _show(a: argparse.Namespace) -> int:
    tables: dict[str, FuzzyConfig] = {}
    for name in [t.strip() for t in a.tables.split(",") if t.strip()]:
        path = table_path(name) if name in TABLES else Path(name)
        if not path.is_file():
            raise CliError(f"table {name!r}: no file at {path}")
        try:
            tables[name if name in TABLES else path.stem] = load_fuzzy_config(path)
        except ValueError as exc:
            raise CliError(str(exc)) from None
    if not tables:
        raise CliError("no tables given")
    text = "\n".join(rule_tables(cfg, name) for name, cfg in tables.items())
    print(text)
    if a.markdown:
        Path(a.markdown).write_text(
            "# Rule tables\n\nWritten by `hydro-fuzzy show --markdown`: each table in the paper's "
            "Table 1 / Table 2 layout, in the paper's labels where the consequents are the "
            "paper's sets and in values (m_c in N*s^2/m, b_c in N*s/m) otherwise.\n\n" + text)
    if a.figure:
        print(f"wrote {heatmap_figure(tables, a.figure)}")
    return 0


def _parser() -> argparse.ArgumentParser:
    p = OneLineParser(prog="hydro-fuzzy", description="Learned Mamdani tables.")
    sub = p.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("tune", help="CMA-ES on the closed-loop cost (train draws)")
    t.add_argument("--out", default=str(table_path("fuzzy_tuned")),
                   help="the table's YAML (default: the shipped fuzzy_tuned)")
    t.add_argument("--checkpoint", default="runs/fuzzy_tune/state.json",
                   help="the search's state (JSON), written after every generation; --resume "
                        "continues it")
    t.add_argument("--generations", type=int, default=100, help="CMA-ES generations (default 100)")
    t.add_argument("--popsize", type=int, default=None,
                   help="CMA-ES population (default 16; a resume keeps the checkpoint's)")
    t.add_argument("--sigma0", type=float, default=None,
                   help="CMA-ES initial step, in the table's coded space (default 0.15; a "
                        "resume keeps the checkpoint's)")
    t.add_argument("--seed", type=int, default=None,
                   help="seed of the search (default 0; a resume keeps the checkpoint's)")
    t.add_argument("--preference", type=float, default=None,
                   help="minimize the cost at this lambda in [0, 1] (w_v = 2(1 - lambda), "
                        "w_F = 2 lambda); default the environment's own cost")
    t.add_argument("--start", default=None,
                   help="a switching rule's YAML to start from, as a table (default "
                        "configs/switching.yaml; e.g. configs/switching_preference_0.9.yaml)")
    t.add_argument("--train-draws", type=int, default=None,
                   help="train draws (the first N tuning seeds) per evaluation (default 64; a "
                        "resume keeps the checkpoint's)")
    add_backend_arguments(t, jobs_default=2, jobs_help="parallel evaluations")
    t.add_argument("--select-every", type=int, default=5,
                   help="generations between validation runs of the search's mean")
    t.add_argument("--resume", action="store_true", help="continue from --checkpoint")
    t.add_argument("--overwrite", action="store_true", help="restart over an old checkpoint")
    t.add_argument("--no-progress", action="store_true", help="no progress bar")
    d = sub.add_parser("distill", help="fit a table to a learned scheduler (DAgger)")
    d.add_argument("--model", default="ppo",
                   help="the teacher: a shipped scheduler's alias (ppo) or a .zip model path")
    d.add_argument("--preference", type=float, default=0.5,
                   help="the lambda a teacher conditioned on the preference (mpc_imitation, "
                        "ppo_preference) acts at (default 0.5, the environment's default)")
    d.add_argument("--out", default=str(table_path("fuzzy_distilled")),
                   help="the table's YAML (default: the shipped fuzzy_distilled)")
    d.add_argument("--rounds", type=int, default=3, help="DAgger rounds (default 3)")
    d.add_argument("--iterations", type=int, default=60,
                   help="CMA-ES generations per round (default 60)")
    d.add_argument("--draws", type=int, default=64,
                   help="train draws (the first N tuning seeds) the teacher is asked on (default 64)")
    d.add_argument("--seed", type=int, default=0, help="seed of the fit (default 0)")
    d.add_argument("--no-progress", action="store_true", help="no progress bar")
    s = sub.add_parser("show", help="print the rule tables and draw heat maps")
    s.add_argument("--tables", default="fuzzy,fuzzy_tuned,fuzzy_distilled",
                   help="comma list: fuzzy, fuzzy_tuned, fuzzy_distilled or YAML paths")
    s.add_argument("--figure", default="results/fuzzy_tables.png",
                   help="the heat maps' PNG (default results/fuzzy_tables.png)")
    s.add_argument("--markdown", help="also write the tables to this file")
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``hydro-fuzzy``: one line and exit 2 on a bad argument, 130 after
    Ctrl-C and 143 after SIGTERM."""
    from hydro_env.benchmark.outdir import os_error_line, report_interrupt

    argv = list(sys.argv[1:] if argv is None else argv)
    a = _parser().parse_args(argv)
    command = "hydro-fuzzy " + " ".join(argv)
    try:
        if a.cmd == "tune":
            return _tune(a, command)
        if a.cmd == "distill":
            return _distill(a, command)
        return _show(a)
    except (CliError, ValueError) as exc:
        print(f"hydro-fuzzy: error: {' '.join(str(exc).split())}", file=sys.stderr)
        return 2
    except OSError as exc:  # a path too long, a folder that cannot be made ...
        print(f"hydro-fuzzy: error: {os_error_line(exc)}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:
        return report_interrupt("hydro-fuzzy", exc, "the checkpoint holds the last full "
                                "generation")


def cli() -> None:
    """Console entry point: :func:`main`, exiting at once after Ctrl-C or SIGTERM."""
    from hydro_env.benchmark.command import run_command

    run_command(main, "hydro-fuzzy")


if __name__ == "__main__":
    cli()
