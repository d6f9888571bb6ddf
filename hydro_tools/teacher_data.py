"""``python -m hydro_env.tools.teacher_data``: label ``train`` draws with ``mpc``, every grid
candidate's cost included, and publish them as a Minari dataset.

    python -m hydro_env.tools.teacher_data generate --seeds 0:400 --out runs/teacher/bc.npz --jobs 2
    python -m hydro_env.tools.teacher_data generate --seeds 400:600 --driver M.zip --out runs/teacher/d1.npz
    MINARI_DATASETS_PATH=runs/minari python -m hydro_env.tools.teacher_data minari runs/teacher/*.npz

``generate`` drives one ``train`` episode per seed (``mpc`` itself, or the model of
``--driver``: DAgger) and records at each of ``mpc``'s decisions the observation, the
rollout cost of each grid candidate, ``mpc``'s decision, the preference and the reward that
followed (:mod:`hydro_env.agents.teacher`). Seeds are train draws, below 1000 as every
trainer's (``hydro_env.benchmark.protocol``). ``minari`` joins label files into one Minari
dataset (the ``[minari]`` extra) that ``minari.load_dataset`` loads.
"""

from __future__ import annotations

import time
from pathlib import Path

from tqdm import tqdm

from hydro_env.agents.teacher import (
    MINARI_ID,
    Labels,
    driver_observation,
    generate,
    load_driver,
    read_labels,
    to_minari,
    write_labels,
)
from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.benchmark.protocol import TRAIN_SEED_END
from hydro_env.features import OBSERVATIONS


def parse_seeds(text: str) -> list[int]:
    """``A:B`` (A..B-1) or a comma list, each in [0, TRAIN_SEED_END); else ``ValueError``."""
    try:
        if ":" in text:
            a, b = (int(v) for v in text.split(":", 1))
            seeds = list(range(a, b))
        else:
            seeds = [int(v) for v in text.split(",") if v.strip()]
    except ValueError:
        raise ValueError(f"--seeds: expected A:B or a comma list of integers, got {text!r}") from None
    if not seeds:
        raise ValueError(f"--seeds: no seeds in {text!r}")
    bad = [s for s in seeds if not 0 <= s < TRAIN_SEED_END]
    if bad:
        raise ValueError(f"--seeds: train draws are seeds 0..{TRAIN_SEED_END - 1} (the others "
                         f"are tuning, validation and test draws), got {bad[0]}")
    return seeds


def main(argv: list[str] | None = None) -> int:
    """Command line (see the module docstring)."""
    p = OneLineParser(prog="python -m hydro_env.tools.teacher_data",
                      description="Label train draws with mpc (every candidate's cost) and "
                                  "publish them as a Minari dataset.")
    sub = p.add_subparsers(dest="cmd", required=True)
    g = sub.add_parser("generate", help="label one train episode per seed")
    g.add_argument("--seeds", required=True, help="A:B or a comma list, in 0..999")
    g.add_argument("--observation", default="controller+preference", choices=list(OBSERVATIONS),
                   help="the observation recorded (default controller+preference)")
    g.add_argument("--driver", type=Path, default=None,
                   help="a model file that drives instead of mpc (DAgger states)")
    g.add_argument("--chunk", type=int, default=16, help="episodes per task (default 16)")
    g.add_argument("--out", type=Path, required=True, help="the labels file (.npz)")
    add_backend_arguments(g)
    m = sub.add_parser("minari", help="label files into one Minari dataset")
    m.add_argument("labels", type=Path, nargs="+", help="files of generate")
    m.add_argument("--dataset-id", default=MINARI_ID, help=f"default {MINARI_ID}")
    a = p.parse_args(argv)
    if a.cmd == "generate":
        try:
            seeds = parse_seeds(a.seeds)
        except ValueError as exc:
            p.error(str(exc))
        if a.chunk < 1:
            p.error(f"--chunk must be a positive integer, got {a.chunk}")
        if a.out.suffix != ".npz":
            p.error(f"--out must name a .npz file, got {a.out}")
        if a.driver is not None:
            try:
                kind = driver_observation(load_driver(a.driver))
            except (ValueError, FileNotFoundError) as exc:
                p.error(f"--driver: {exc}")
            if kind != a.observation:
                p.error(f"--driver acts on the {kind!r} observation; give --observation {kind}")
        executor = executor_from_args(a, p)
        t0 = time.perf_counter()
        tasks = -(-len(seeds) // a.chunk)
        with executor, tqdm(total=tasks, desc="teacher labels", unit="task") as bar:
            labels = generate(seeds, a.observation, executor, a.chunk, a.driver,
                              on_result=lambda _: bar.update())
        wall = time.perf_counter() - t0
        write_labels(a.out, labels, {"seeds": a.seeds, "driver": str(a.driver), "wall_s": wall})
        print(f"teacher_data: {len(labels)} decisions of {len(seeds)} episodes in {wall:.0f} s "
              f"({wall / len(labels) * 1e3:.1f} ms per decision, {a.jobs} job(s)) -> {a.out}")
        return 0
    try:
        labels = Labels.concatenate([read_labels(f) for f in a.labels])
    except (ValueError, FileNotFoundError) as exc:
        p.error(str(exc))
    try:
        import minari  # noqa: F401
    except ImportError:
        p.error("minari is not installed: pip install 'hydro-impedance[minari]'")
    t0 = time.perf_counter()
    ds = to_minari(labels, a.dataset_id)
    print(f"teacher_data: {a.dataset_id}: {ds.total_episodes} episodes, {ds.total_steps} "
          f"decisions, {time.perf_counter() - t0:.1f} s")
    return 0


if __name__ == "__main__":
    run_command(main, "teacher_data")
