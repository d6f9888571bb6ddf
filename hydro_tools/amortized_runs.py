"""``python -m hydro_env.tools.amortized_runs``: fit cost-to-go networks to teacher data, and
measure them on ``validation``.

    python -m hydro_env.tools.amortized_runs fit runs/teacher/bc.npz --seed 0 --out runs/ctg/r0.pt
    python -m hydro_env.tools.amortized_runs validate runs/ctg/r0.pt --preferences 0.5,0.75,0.9
    python -m hydro_env.tools.amortized_runs recipe --seed 1 --bc runs/teacher/bc.npz --out runs/ctg/seed1

``fit`` fits the recipe of ``--config`` (default ``configs/amortized.yaml``;
:mod:`hydro_env.agents.amortized`) to the joined label files of
``python -m hydro_env.tools.teacher_data generate``. A DAgger round is ``teacher_data
generate --driver r0.pt`` (the network drives, ``mpc`` labels what it visits) followed by a
``fit`` on every file so far; ``recipe`` runs the whole recipe of one seed (the first fit,
then the recipe's DAgger rounds, each on the same train draws for every seed).
``validate`` prints the network's mean and median cost on the
``validation`` suite at each preference, beside ``best_fixed``'s on the same episodes, and
the fraction of episodes where it costs less (nothing but ``validation`` is looked at).
"""

from __future__ import annotations

import shutil
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from hydro_env.agents.amortized import CostToGoSpec, fit, load, save
from hydro_env.agents.teacher import Labels, generate, read_labels, write_labels
from hydro_env.baselines.best_fixed import load_best_fixed
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import VALIDATION_SEEDS, validation_suite
from hydro_env.evaluation import suite_metrics
from hydro_env.yaml_files import config_dir


def validation_table(path: Path, preferences: list[float], draws: int) -> str:
    """The network's validation costs at each preference, beside ``best_fixed``'s."""
    sched = load(path)
    suite = validation_suite(train_seeds=VALIDATION_SEEDS[:draws])
    lines = ["| lambda | mean | median | best_fixed mean | best_fixed median | "
             "P(cost < best_fixed) |", "|---|---|---|---|---|---|"]
    for lam in preferences:
        mine = np.array([r["total_cost"] for r in suite_metrics(
            sched, suite, observation=sched.spec.observation, preference=lam)])
        base = np.array([r["total_cost"] for r in suite_metrics(
            load_best_fixed(), suite, preference=lam)])
        lines.append(f"| {lam:g} | {mine.mean():.4g} | {np.median(mine):.4g} | {base.mean():.4g} | "
                     f"{np.median(base):.4g} | {np.mean(mine < base):.3f} |")
    return "\n".join(lines)


def run_recipe(spec: CostToGoSpec, first: Labels | None, out: Path, executor: Any,
               cmd: str) -> Path:
    """The recipe of ``spec`` into ``out``: the labels of its bc draws (``first``, or made
    here with ``mpc`` driving), a fit, then each DAgger round (its network drives, ``mpc``
    labels) and a fit on every label so far; ``out/model.pt`` is the last round's network."""
    out.mkdir(parents=True, exist_ok=True)
    draws = spec.draws()
    parts: list[Labels] = []
    for k, seeds in enumerate(draws):
        t0 = time.perf_counter()
        if k == 0 and first is not None:
            labels = first
        else:
            driver = None if k == 0 else out / f"round{k - 1}.pt"
            with tqdm(total=-(-len(seeds) // 16), desc=f"seed {spec.seed} round {k}: labels",
                      unit="task") as bar:
                labels = generate(seeds, spec.observation, executor, 16, driver,
                                  on_result=lambda _: bar.update())
            write_labels(out / f"dagger{k}.npz", labels, {"round": k, "seed": spec.seed})
        parts.append(labels)
        t1 = time.perf_counter()
        with tqdm(total=spec.epochs, desc=f"seed {spec.seed} round {k}: fit", unit="epoch") as bar:
            sched, log = fit(Labels.concatenate(parts), spec, progress=lambda _: bar.update())
        log.update(label_s=round(t1 - t0, 1), round=k)
        path = save(sched, out / f"round{k}.pt", {"command": cmd, "log": log})
        print(f"amortized: seed {spec.seed} round {k}: {log['labels']} labels "
              f"({log['label_s']} s), loss {log['loss']:.4f}, held out {log['held_out_loss']:.4f} "
              f"-> {path}", flush=True)
    final = out / "model.pt"
    for suffix in (".pt", ".yaml"):
        shutil.copyfile(path.with_suffix(suffix), final.with_suffix(suffix))
    return final


def main(argv: list[str] | None = None) -> int:
    """Command line (see the module docstring)."""
    p = OneLineParser(prog="python -m hydro_env.tools.amortized_runs",
                      description="Fit cost-to-go networks to mpc's teacher data; validate them.")
    sub = p.add_subparsers(dest="cmd", required=True)
    f = sub.add_parser("fit", help="fit the recipe to label files")
    f.add_argument("labels", type=Path, nargs="+", help="files of teacher_data generate")
    f.add_argument("--config", type=Path, default=config_dir() / "amortized.yaml",
                   help="the recipe (default configs/amortized.yaml)")
    f.add_argument("--seed", type=int, default=0, help="the network's seed (default 0)")
    f.add_argument("--out", type=Path, required=True, help="the network's file (.pt)")
    r = sub.add_parser("recipe", help="the whole recipe of one seed: the first fit, then "
                                      "its DAgger rounds")
    r.add_argument("--seed", type=int, default=0, help="the network's seed (default 0)")
    r.add_argument("--config", type=Path, default=config_dir() / "amortized.yaml",
                   help="the recipe (default configs/amortized.yaml)")
    r.add_argument("--bc", type=Path, default=None,
                   help="the first fit's labels, made before by teacher_data generate on the "
                        "recipe's bc draws (default: made here)")
    r.add_argument("--out", type=Path, required=True,
                   help="the run's folder: round<k>.pt, dagger<k>.npz, model.pt")
    add_backend_arguments(r)
    v = sub.add_parser("validate", help="validation costs at each preference")
    v.add_argument("model", type=Path, help="a file of fit")
    v.add_argument("--preferences", default="0.5,0.75,0.9", help="comma list in [0, 1]")
    v.add_argument("--draws", type=int, default=len(VALIDATION_SEEDS),
                   help=f"validation's train draws used, the first N (default {len(VALIDATION_SEEDS)})")
    a = p.parse_args(argv)
    cmd = "python -m hydro_env.tools.amortized_runs " + " ".join(sys.argv[1:] if argv is None else argv)
    if a.cmd == "fit":
        if a.out.suffix != ".pt":
            p.error(f"--out must name a .pt file, got {a.out}")
        try:
            spec = CostToGoSpec.stored(a.seed, a.config)
            labels = Labels.concatenate([read_labels(x) for x in a.labels])
        except (ValueError, FileNotFoundError) as exc:
            p.error(str(exc))
        t0 = time.perf_counter()
        with tqdm(total=spec.epochs, desc=f"fit seed {spec.seed}", unit="epoch") as bar:
            sched, log = fit(labels, spec, progress=lambda loss: (bar.update(),
                                                                  bar.set_postfix(loss=f"{loss:.4f}")))
        log["wall_s"] = round(time.perf_counter() - t0, 1)
        save(sched, a.out, {"command": cmd, "labels": [str(x) for x in a.labels], "log": log})
        print(f"amortized: {log['labels']} labels, loss {log['loss']:.4f} (held out "
              f"{log['held_out_loss']:.4f}), {log['wall_s']} s -> {a.out}")
        return 0
    if a.cmd == "recipe":
        try:
            spec = CostToGoSpec.stored(a.seed, a.config)
            first = read_labels(a.bc) if a.bc is not None else None
        except (ValueError, FileNotFoundError) as exc:
            p.error(str(exc))
        draws = spec.draws()
        if first is not None and sorted(set(first.episode.tolist())) != draws[0]:
            p.error(f"--bc {a.bc}: its episodes are not the recipe's bc draws "
                    f"(seeds 0..{spec.bc_episodes - 1})")
        executor = executor_from_args(a, p)
        with executor:
            run_recipe(spec, first, a.out, executor, cmd)
        return 0
    try:
        prefs = [float(x) for x in a.preferences.split(",") if x.strip()]
    except ValueError:
        p.error(f"--preferences: expected numbers, got {a.preferences!r}")
    if not prefs or not all(0.0 <= x <= 1.0 for x in prefs):
        p.error(f"--preferences: numbers in [0, 1], got {a.preferences!r}")
    if not 1 <= a.draws <= len(VALIDATION_SEEDS):
        p.error(f"--draws must be in 1..{len(VALIDATION_SEEDS)}, got {a.draws}")
    try:
        print(validation_table(a.model, prefs, a.draws))
    except (ValueError, FileNotFoundError) as exc:
        p.error(str(exc))
    return 0


if __name__ == "__main__":
    run_command(main, "amortized_runs")
