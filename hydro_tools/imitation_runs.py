"""``python -m hydro_env.tools.imitation_runs``: train networks that act as ``mpc`` does, and pick one.

    python -m hydro_env.tools.imitation_runs train --seeds 0,1,2,3,4 --out runs/imitate
    python -m hydro_env.tools.imitation_runs select runs/imitate --out models/mpc_imitation_scheduler.zip

``train`` runs the recipe of ``--config`` (default ``configs/imitation.yaml``:
behaviour cloning on ``mpc``'s decisions, then DAgger; :mod:`hydro_env.agents.imitate`)
once per seed, each into ``<out>/seed<k>/model.zip`` with its sidecar. ``select``
evaluates every seed's model on ``validation`` at the preferences ``--preferences`` and
ships the one of lowest mean cost, its sidecar recording the choice and every seed's
validation cost (nothing else is looked at).
"""

from __future__ import annotations

import shutil
import sys
import time
from pathlib import Path

import numpy as np
from tqdm import tqdm

from hydro_env.agents.imitate import ImitationSpec, imitate, save, sidecar_meta
from hydro_env.agents.model_files import sidecar_path, write_sidecar
from hydro_env.agents.scheduler import load_scheduler
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import validation_suite
from hydro_env.evaluation import suite_metrics
from hydro_env.yaml_files import config_dir, read_yaml

#: the preferences a model is selected at: the targets of docs/benchmark.md, "Causal headroom"
SELECT_PREFERENCES = (0.5, 0.75, 0.9)


def validation_cost(path: Path, preferences: tuple[float, ...]) -> dict[str, float]:
    """A model's mean validation cost at each preference, and their mean."""
    sched = load_scheduler(path)
    kind = {"observation": sched.env_kwargs["observation"]} if sched.env_kwargs else {}
    out = {}
    for preference in preferences:
        rows = suite_metrics(sched, validation_suite(), **kind, preference=preference)
        out[f"{preference:g}"] = float(np.mean([r["total_cost"] for r in rows]))
    out["mean"] = float(np.mean([out[f"{preference:g}"] for preference in preferences]))
    return out


def main(argv: list[str] | None = None) -> int:
    """Command line (see the module docstring)."""
    p = OneLineParser(prog="python -m hydro_env.tools.imitation_runs",
                      description="Train networks that act as mpc does, and select one.")
    sub = p.add_subparsers(dest="cmd", required=True)
    t = sub.add_parser("train", help="the recipe once per seed")
    t.add_argument("--config", type=Path, default=config_dir() / "imitation.yaml",
                   help="the recipe (default configs/imitation.yaml)")
    t.add_argument("--seeds", default="0,1,2,3,4", help="comma list (0..4)")
    t.add_argument("--out", type=Path, required=True, help="run folder (seed<k>/ inside)")
    s = sub.add_parser("select", help="the seed of lowest mean validation cost, shipped")
    s.add_argument("runs", type=Path, help="a train --out folder")
    s.add_argument("--out", type=Path, required=True, help="the shipped model's path (.zip)")
    a = p.parse_args(argv)
    cmd = "python -m hydro_env.tools.imitation_runs " + " ".join(sys.argv[1:] if argv is None else argv)
    if a.cmd == "train":
        try:
            seeds = [int(v) for v in a.seeds.split(",") if v.strip()]
            specs = [ImitationSpec.stored(k, a.config) for k in seeds]
        except ValueError as exc:
            p.error(str(exc))
        for spec in specs:
            t0 = time.perf_counter()
            model, stats, log = imitate(spec)
            log["wall_s"] = round(time.perf_counter() - t0, 1)
            path = save(model, stats, a.out / f"seed{spec.seed}" / "model.zip",
                        sidecar_meta(spec, log, cmd))
            print(f"imitate: seed {spec.seed}: {log['labels']} labels, {log['wall_s']} s -> {path}",
                  flush=True)
        return 0
    models = sorted(a.runs.glob("seed*/model.zip"))
    if not models:
        p.error(f"{a.runs}: no seed*/model.zip")
    costs = {}
    for m in tqdm(models, desc="imitate select: validation", unit="seed"):
        costs[m.parent.name] = validation_cost(m, SELECT_PREFERENCES)
        print(f"imitate select: {m.parent.name}: {costs[m.parent.name]}", flush=True)
    best = min(costs, key=lambda k: costs[k]["mean"])
    src = a.runs / best / "model.zip"
    meta = read_yaml(sidecar_path(src))
    meta["selected_on"] = (f"{cmd}: the lowest mean validation cost at lambda = "
                           f"{', '.join(f'{v:g}' for v in SELECT_PREFERENCES)} of "
                           f"{len(models)} seeds ({best}, {costs[best]['mean']:.3f})")
    meta["validation_by_seed"] = costs
    a.out.parent.mkdir(parents=True, exist_ok=True)
    tmp = a.out.with_name(f".{a.out.name}.tmp.zip")
    shutil.copyfile(src, tmp)
    write_sidecar(a.out, meta, None)
    tmp.replace(a.out)
    print(f"imitate select: shipped {best} as {a.out}")
    return 0


if __name__ == "__main__":
    run_command(main, "imitation_runs")
