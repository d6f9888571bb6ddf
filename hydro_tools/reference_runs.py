"""The reference results: train every algorithm of ``configs/reference.yaml`` over its seeds,
then turn the stored results into the reference table and figures.

    python -m hydro_env.tools.reference_runs run --out results/reference --jobs 2
    python -m hydro_env.tools.reference_runs report results/reference

``run`` trains each (algorithm, seed) with ``hydro-train``'s code (its recipe, the family's
budget, a validation every ``eval_freq`` steps) into ``OUT/<label>/seed_<n>/``, and the
final model is run on ``test`` and ``shift``; runs already complete are kept, so that a run
stopped half-way continues. It also evaluates the baselines (``best_fixed``, ``fuzzy``) on
the same suites into ``OUT/baselines/``. The jobs run on this machine's processes or on a
Ray cluster (``--backend ray``), one training per worker. ``run --sbx`` trains the SB3-JAX
twins of the off-policy algorithms instead, into ``OUT/<label>_sbx/`` (the ``[sbx]`` extra;
:mod:`hydro_env.agents.sbx_runs`).

``report`` reads only the results files (docs/benchmark.md "Reference results" documents
them) and writes ``table.md``, ``curves_validation.png`` and one ``profile_<suite>.png``
per suite; it trains nothing. An outside group adds its algorithm by adding its folder
of the same files.
"""

from __future__ import annotations

import csv
import datetime as _dt
import shutil
import sys
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import (
    OneLineParser,
    held_signals,
    os_error_line,
    report_interrupt,
)
from hydro_env.benchmark.results_files import read_rows
from hydro_env.yaml_files import config_dir, dump_yaml, read_yaml

#: The suites the final models are run on
REFERENCE_SUITES = ("test", "shift")
#: The baselines the reference runs are compared with (one deterministic run each)
REFERENCE_BASELINES = ("best_fixed", "fuzzy")
_FAMILY_KEYS = {"timesteps", "eval_freq"}
_ALGO_KEYS = {"algo", "config", "family", "seeds"}
#: an algorithm's optional keys: ``residual``, the base its policy acts on top of
#: (hydro-train's --residual; hydro_env.agents.wrappers.RESIDUAL_BASES)
_ALGO_OPTIONAL = {"residual"}


@dataclass(frozen=True)
class RefAlgorithm:
    """One algorithm of ``configs/reference.yaml``: its label and what it trains with."""

    label: str  # the results folder's name and the table's row
    algo: str  # hydro-train's --algo, or "capql"
    config: Path  # its recipe
    family: str  # the budget's family
    seeds: int  # seeds 0 .. seeds - 1
    timesteps: int  # environment steps per seed
    eval_freq: int  # steps between validations
    residual: str | bool = False  # the base scheduler its policy acts on top of, or False
    sbx: bool = False  # trained with SB3-JAX's twin (label <label>_sbx; --sbx)


def _whole(where: str, key: str, value: Any, hi: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 1 <= value <= hi:
        raise ValueError(f"{where}: {key} must be a whole number in 1..{hi}, got {str(value)[:40]!r}")
    return value


def load_reference_config(path: str | Path | None = None) -> list[RefAlgorithm]:
    """The algorithms of a reference config (default ``configs/reference.yaml``), every key
    checked (``ValueError`` naming the bad one)."""
    from hydro_env.agents.model_files import ALGOS

    p = Path(path) if path is not None else config_dir() / "reference.yaml"
    raw = read_yaml(p)
    if not isinstance(raw, dict) or set(raw) != {"families", "algorithms"}:
        raise ValueError(f"{p}: expected the keys families and algorithms")
    families: dict[str, dict[str, int]] = {}
    for name, fam in dict(raw["families"]).items():
        where = f"{p}: families.{name}"
        if not isinstance(fam, dict) or set(fam) != _FAMILY_KEYS:
            raise ValueError(f"{where}: expected the keys {sorted(_FAMILY_KEYS)}")
        families[name] = {k: _whole(where, k, fam[k], 10**10) for k in _FAMILY_KEYS}
    out = []
    for label, spec in dict(raw["algorithms"]).items():
        where = f"{p}: algorithms.{label}"
        if not isinstance(spec, dict) or not _ALGO_KEYS <= set(spec) <= _ALGO_KEYS | _ALGO_OPTIONAL:
            raise ValueError(f"{where}: expected the keys {sorted(_ALGO_KEYS)} "
                             f"(and optionally {sorted(_ALGO_OPTIONAL)})")
        if spec["algo"] not in (*ALGOS, "capql"):
            raise ValueError(f"{where}: algo must be one of {[*ALGOS, 'capql']}, got {spec['algo']!r}")
        if spec["family"] not in families:
            raise ValueError(f"{where}: family must be one of {sorted(families)}")
        cfg = config_dir() / "agents" / str(spec["config"])
        if not cfg.is_file():
            raise ValueError(f"{where}: no recipe {cfg}")
        residual = spec.get("residual", False)
        if residual is not False:
            from hydro_env.agents.wrappers import RESIDUAL_BASES

            if residual not in RESIDUAL_BASES or spec["algo"] == "capql":
                raise ValueError(f"{where}: residual must be one of {list(RESIDUAL_BASES)} "
                                 f"(a hydro-train algorithm's), got {str(residual)[:40]!r}")
        fam = families[spec["family"]]
        out.append(RefAlgorithm(str(label), str(spec["algo"]), cfg, str(spec["family"]),
                                _whole(where, "seeds", spec["seeds"], 1000), fam["timesteps"],
                                fam["eval_freq"], residual))
    return out


def expected_episodes() -> int:
    """Episodes of ``evaluation.csv`` in a complete run: every episode of each suite."""
    from hydro_env.benchmark.protocol import suite

    return sum(len(seeds) for name in REFERENCE_SUITES for _, seeds in suite(name))


def is_complete(run: Path) -> bool:
    """Whether a run's folder holds a final curve row and its whole evaluation."""
    ev, curve = run / "evaluation.csv", run / "curve.csv"
    if not ev.is_file() or not curve.is_file():
        return False
    try:  # a file cut short by a killed run is not complete: the run is redone
        rows = read_rows(curve)
        if not rows or rows[-1].get("final") != 1:
            return False
        return len(read_rows(ev)) == expected_episodes()
    except ValueError:
        return False


@dataclass(frozen=True)
class RefJob:
    """One training of the reference runs (picklable, for a worker)."""

    algorithm: RefAlgorithm
    seed: int
    out: Path
    command: str


def _train_job(job: RefJob) -> str:
    """Train one (algorithm, seed) into its folder; returns the folder."""
    from hydro_env.benchmark.executor import single_threaded_worker

    single_threaded_worker()
    a, run = job.algorithm, job.out / job.algorithm.label / f"seed_{job.seed}"
    if a.algo == "capql":
        from hydro_env.agents.morl import train_capql

        train_capql(a.config, a.timesteps, a.eval_freq, job.seed, run, REFERENCE_SUITES)
        return str(run)
    if a.sbx:
        from hydro_env.agents.sbx_runs import train_sbx

        train_sbx(a.algo, a.config, a.timesteps, a.eval_freq, job.seed, run, REFERENCE_SUITES)
        return str(run)
    from hydro_env.agents.train import RunOptions, train

    train(a.algo, a.config, timesteps=a.timesteps, seed=job.seed, out=run, residual=a.residual,
          options=RunOptions(eval_freq=a.eval_freq, overwrite=True, progress_bar=False,
                             verbose=False, command=job.command, evaluate=REFERENCE_SUITES))
    return str(run)


def _baselines_job(out: Path) -> str:
    """Evaluate the baselines on the reference suites into ``OUT/<name>/seed_0/`` (the
    validation suite too, for the curves' horizontal lines)."""
    from hydro_env.agents.train import EVALUATION_COLUMNS, _csv_row, evaluation_rows
    from hydro_env.baselines import FuzzyScheduler, load_best_fixed
    from hydro_env.benchmark.executor import single_threaded_worker

    single_threaded_worker()
    for name, policy in (("best_fixed", load_best_fixed()), ("fuzzy", FuzzyScheduler())):
        folder = out / "baselines" / name
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / "evaluation.csv"
        if path.is_file():  # written whole (renamed into place), and deterministic
            continue
        tmp = path.with_suffix(".csv.part")
        tmp.unlink(missing_ok=True)
        for suite_name in ("validation", *REFERENCE_SUITES):
            for row in evaluation_rows(policy, suite_name):
                _csv_row(tmp, EVALUATION_COLUMNS, row)
        tmp.replace(path)
    return str(out / "baselines")


#: The columns the stored results keep of an evaluation file (the report reads these),
#: at :data:`STORED_DIGITS` significant digits
STORED_COLUMNS = ("suite", "scenario", "seed", "total_cost", "velocity_term", "force_term",
                  "action_term", "penalty_term", "velocity_rmse_mm_s", "force_violation_rms_kN",
                  "constraint_rate")
STORED_DIGITS = 6


def compact(path: Path) -> None:
    """Rewrite an evaluation file with :data:`STORED_COLUMNS` (and ``preference`` where it
    has one) at :data:`STORED_DIGITS` significant digits: what the repository stores."""
    rows = read_rows(path)
    fields = list(rows[0]) if rows else []
    keep = [k for k in ("preference", *STORED_COLUMNS) if k in fields]
    text = {"suite", "scenario", "seed", "preference"}
    tmp = path.with_suffix(".csv.part")
    with tmp.open("w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=keep)
        w.writeheader()
        for r in rows:
            w.writerow({k: str(r[k]) if k in text else f"{float(r[k]):.{STORED_DIGITS}g}"
                        for k in keep})
    tmp.replace(path)


def plan(algorithms: Sequence[RefAlgorithm], out: Path, command: str) -> list[RefJob]:
    """The runs not yet complete, seed by seed across the algorithms (every algorithm's
    seed 0 first), so that a session cut short leaves every algorithm with as many seeds."""
    most = max((a.seeds for a in algorithms), default=0)
    return [RefJob(a, k, out, command) for k in range(most) for a in algorithms
            if k < a.seeds and not is_complete(out / a.label / f"seed_{k}")]


def _about(a: RefAlgorithm, out: Path, command: str) -> None:
    """``OUT/<label>/about.yaml``: what the runs were and where and when they ran."""
    from importlib.metadata import PackageNotFoundError, version

    from hydro_env.tools.speed import machine

    host = {k: (str(v) if isinstance(v, str) else v) for k, v in machine().items()}
    for dist in ("torch", "stable_baselines3", "sb3_contrib", "morl_baselines",
                 *(("sbx-rl", "jax") if a.sbx else ())):
        try:
            host[dist] = version(dist)
        except PackageNotFoundError:
            host[dist] = "not installed"
    folder = out / a.label
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "about.yaml").write_text(dump_yaml({
        "label": a.label, "algo": a.algo, "recipe": f"configs/agents/{a.config.name}",
        "family": a.family, "timesteps": a.timesteps, "eval_freq": a.eval_freq,
        **({"residual": a.residual} if a.residual is not False else {}),
        **({"framework": "sbx-rl (SB3-JAX)"} if a.sbx else {}),
        "seeds": list(range(a.seeds)), "command": command,
        "date": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d"), "machine": host}))


def sbx_twins(algorithms: Sequence[RefAlgorithm]) -> list[RefAlgorithm]:
    """The algorithms with an SB3-JAX twin, as that twin: label ``<label>_sbx``, the same
    recipe, budget and seeds (``run --sbx``; hydro_env.agents.sbx_runs)."""
    import dataclasses

    from hydro_env.agents.sbx_runs import SBX_ALGOS, sbx_class

    twins = [dataclasses.replace(a, label=f"{a.label}_sbx", sbx=True) for a in algorithms
             if a.algo in SBX_ALGOS and a.residual is False]
    if not twins:
        raise ValueError(f"--sbx: none of these algorithms has an SB3-JAX twin ({list(SBX_ALGOS)})")
    sbx_class(twins[0].algo)  # an ImportError naming the extra, before anything runs
    return twins


def run(out: Path, labels: Sequence[str] | None, jobs: int, backend: str, address: str | None,
        command: str, sbx: bool = False) -> int:
    """``run``: every incomplete run of the config (with ``sbx``, the SB3-JAX twins of its
    off-policy algorithms instead), then the baselines; returns the exit code."""
    from tqdm import tqdm

    from hydro_env.benchmark.executor import executor_for

    algorithms = load_reference_config()
    if labels:
        unknown = sorted(set(labels) - {a.label for a in algorithms})
        if unknown:
            raise ValueError(f"--algos: unknown {unknown[0]!r}; configs/reference.yaml has "
                             f"{[a.label for a in algorithms]}")
        algorithms = [a for a in algorithms if a.label in labels]
    if sbx:
        algorithms = sbx_twins(algorithms)
    for a in algorithms:
        _about(a, out, command)
    todo = plan(algorithms, out, command)
    print(f"reference: {len(todo)} runs to train into {out} ({jobs} at a time)", file=sys.stderr)
    try:
        with executor_for(backend, jobs, address) as ex, \
                tqdm(total=len(todo) + 1, desc="reference runs", unit="run") as bar:
            ex.map(_train_job, todo, names=[f"{j.algorithm.label} seed {j.seed}" for j in todo],
                   on_result=lambda _: bar.update(1))
            _baselines_job(out)
            bar.update(1)
    except KeyboardInterrupt as exc:
        with held_signals():  # a second Ctrl-C waits for the moves
            moved = set_aside_unfinished(todo)
        state = (f"the complete runs are in {out}; " + (
            f"the unfinished runs' partial models are in {moved} (run again to redo them)"
            if moved else "no unfinished run had a model to keep"))
        return report_interrupt("reference_runs", exc, state)
    for path in sorted(out.glob("*/*/evaluation*.csv")):
        compact(path)
    return 0


def set_aside_unfinished(todo: Sequence[RefJob]) -> Path | None:
    """Move the seed folders of ``todo`` that an interrupt left unfinished (an
    ``interrupted.zip`` of hydro-train, no evaluation) out of the results, to
    ``<out>.interrupted/<label>/seed_<k>`` beside them, so that the results folder holds only
    complete runs (which the report reads) and the partial models are kept; returns that
    folder, or None when no run had started."""
    moved = None
    for job in todo:
        run = job.out / job.algorithm.label / f"seed_{job.seed}"
        if not run.is_dir() or is_complete(run):
            continue
        aside = job.out.parent / f"{job.out.name}.interrupted"
        target = aside / job.algorithm.label / f"seed_{job.seed}"
        if target.exists():
            shutil.rmtree(target)
        target.parent.mkdir(parents=True, exist_ok=True)
        run.rename(target)
        moved = aside
    return moved


def stored_oracles() -> dict[str, Any]:
    """oracle_const's stored episodes of each reference suite, as the report reads them
    (a :class:`hydro_env.benchmark.reference_results.Run` of their ``total_cost``)."""
    from hydro_env.baselines.oracle import load_oracle
    from hydro_env.benchmark.reference_results import SUITES, Run

    out = {}
    for name in SUITES:
        table = load_oracle(name)
        if table is None:
            raise FileNotFoundError(f"no stored oracle_const table of {name} "
                                    f"(configs/oracle_const_{name}.yaml)")
        out[name] = Run("oracle_const", [], {name: {
            k: {"total_cost": float(r["total_cost"])} for k, r in table.items()}})
    return out


def main(argv: list[str] | None = None) -> int:
    """Command line: ``run`` or ``report``."""
    import shlex

    from hydro_env.benchmark.executor import add_backend_arguments

    argv = list(sys.argv[1:] if argv is None else argv)
    p = OneLineParser(prog="python -m hydro_env.tools.reference_runs",
                      description="Train the reference runs, or report them from their files.")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="train every algorithm of configs/reference.yaml over its seeds")
    r.add_argument("--out", type=Path, default=Path("results/reference"),
                   help="the results folder (default results/reference)")
    r.add_argument("--algos", default="", help="comma list of labels (default: all)")
    r.add_argument("--sbx", action="store_true",
                   help="train the SB3-JAX twins of the off-policy algorithms (sac, td3, tqc) "
                        "into <label>_sbx/ (pip install 'hydro-impedance[sbx]')")
    add_backend_arguments(r, jobs_default=2, jobs_help="trainings at a time")
    rep = sub.add_parser("report", help="the reference table and figures from the results files")
    rep.add_argument("dir", type=Path, help="a results folder (run's --out)")
    rep.add_argument("--out", type=Path, default=None,
                     help="where the table and figures go (default: DIR)")
    rep.add_argument("--no-figures", action="store_true", help="only table.md")
    a = p.parse_args(argv)
    line = "python -m hydro_env.tools.reference_runs " + " ".join(shlex.quote(x) for x in argv)
    try:
        if a.command == "run":
            return run(a.out, [x for x in a.algos.split(",") if x], a.jobs, a.backend,
                       a.address, line, sbx=a.sbx)
        from hydro_env.benchmark.reference_results import write_report

        try:
            write_report(a.dir, a.out or a.dir, stored_oracles(), figures=not a.no_figures,
                         progress=True)
        except OSError as exc:
            if isinstance(exc, FileNotFoundError) and not exc.strerror:
                raise
            print(f"reference: cannot write the report: {os_error_line(exc)}; "
                  f"{a.out or a.dir} is as it was", file=sys.stderr)
            return 2
        return 0
    except (ValueError, FileNotFoundError, ImportError) as exc:
        print(f"reference: {str(exc).splitlines()[0]}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    run_command(main, "reference_runs")
