"""How the EDOBC gains were chosen: ``python -m hydro_env.tools.tune_edobc``.

The paper's Table 4 (the gains) is missing, so the gains in ``configs/edobc.yaml``
and the filter cut-offs in ``configs/sensors.yaml`` are ours. They come from a
random search in log space that minimizes the worst normalized tracking
requirement below (with impedance off, 2 s start-up transient excluded):

    J = max(RMSE_fig7,ideal / 0.2, RMSE_fig7,noisy / 1.5, RMSE_fig11..14,noisy / 1.0,
            RMSE_fig7,ideal with the 80 Hz spool model on / 1.0,
            RMSE_fig7,noisy at the 16 plant corners / 3.0)   [mm/s]

where "noisy" is the worst of ``--seeds`` sensor-noise seeds. J < 1 meets every
requirement; the shipped gains have J = 0.574. Stage 1 (``--stage wide --samples
300 --seeds 2``) samples the whole box below; stage 2 (``--stage local --samples
200 --seeds 3 --seed 7``, started from the stage-1 winner with ``--base``)
perturbs it by a log-normal factor (sigma 0.3). The shipped values are the
stage-2 runner-up, rounded (the winner scored 0.557 but tracked 6x worse with the
spool model on).
"""

from __future__ import annotations

import itertools
import json
from typing import Any

import numpy as np
from tqdm import tqdm

from hydro_env.benchmark.command import run_command
from hydro_env.benchmark.executor import add_backend_arguments, executor_from_args
from hydro_env.benchmark.outdir import OneLineParser
from hydro_env.episode import make_episode, run_fast
from hydro_env.params import ActuatorParams, EdobcParams, SensorParams

#: Search box (log-uniform) of stage 1.
SPACE = {"c1": (10, 150), "c2": (30, 400), "lam": (2, 60), "pressure_cutoff": (20, 400),
         "force_cutoff": (5, 100), "velocity_cutoff": (30, 300), "k14": (1e6, 1e8),
         "k13": (1e5, 1e7), "k11": (1e7, 1e9), "w1": (5e3, 1e5), "alpha_dot_cutoff": (10, 300)}
SENSOR_KEYS = {"pressure_cutoff", "force_cutoff", "velocity_cutoff"}
TRANSIENT = 2.0


def _rmse(gains: EdobcParams, sensors: SensorParams, scenario: str, noise: bool, seed: int,
          plant: dict[str, float] | None = None) -> float:
    ep = make_episode(scenario, sensor_noise=noise, seed=seed, gains=gains, sensors=sensors,
                      plant_overrides=plant)
    trace, flag = run_fast(ep, (550.0, 2.4e6), impedance=False)
    if flag:
        return 1e3
    keep = trace[:, 0] >= TRANSIENT
    return 1e3 * float(np.sqrt(np.mean((trace[keep, 1] - trace[keep, 3]) ** 2)))


def objective(cfg: dict[str, float], seeds: int = 3) -> tuple[float, dict[str, float]]:
    """The worst normalized requirement J for one candidate, and its parts (mm/s)."""
    g = EdobcParams.default().replace(**{k: v for k, v in cfg.items() if k not in SENSOR_KEYS})
    s = SensorParams.default().replace(**{k: v for k, v in cfg.items() if k in SENSOR_KEYS})
    parts = {"fig7_ideal": _rmse(g, s, "paper_fig7", False, 0)}
    parts["fig7_noisy"] = max(_rmse(g, s, "paper_fig7", True, k) for k in range(seeds))
    parts["fig11_14_noisy"] = max(_rmse(g, s, f"paper_fig{n}", True, k)
                                  for n in (11, 12, 13, 14) for k in range(seeds))
    parts["fig7_valve80"] = _rmse(g, s, "paper_fig7", False, 0, {"valve_dynamics": True})
    J = max(parts["fig7_ideal"] / 0.2, parts["fig7_noisy"] / 1.5, parts["fig11_14_noisy"],
            parts["fig7_valve80"] / 1.0)
    if J < 1.2:  # the corners are expensive; only for candidates that might win
        base = ActuatorParams.default()
        parts["corners"] = max(
            _rmse(g, s, "paper_fig7", True, 0,
                  {n: f * getattr(base, n) for n, f in zip(("m", "beta_e", "b1", "b3"), c,
                                                           strict=True)})
            for c in itertools.product([0.7, 1.3], repeat=4))
        J = max(J, parts["corners"] / 3.0)
    return J, parts


def _evaluate(args: tuple[dict[str, float], int]) -> tuple[dict[str, float], float, Any]:
    cfg, seeds = args
    try:
        J, parts = objective(cfg, seeds)
    except ValueError as exc:  # a candidate outside a parameter's valid range
        return cfg, float("inf"), str(exc)
    return cfg, J, parts


def current() -> dict[str, float]:
    """The shipped values of the searched parameters."""
    g, s = EdobcParams.default(), SensorParams.default()
    return {k: float(getattr(s if k in SENSOR_KEYS else g, k)) for k in SPACE}


def main() -> None:
    """Run the search and print the best candidates."""
    parser = OneLineParser(prog="python -m hydro_env.tools.tune_edobc",
                           description="Random search of the EDOBC gains.")
    parser.add_argument("--stage", choices=("wide", "local"), default="local",
                        help="wide: sample the whole box; local: perturb --base (default local)")
    parser.add_argument("--samples", type=int, default=160, help="gain sets tried (default 160)")
    parser.add_argument("--seeds", type=int, default=3, help="noise seeds per scenario")
    parser.add_argument("--seed", type=int, default=1, help="seed of the search itself")
    add_backend_arguments(parser, jobs_default=2, jobs_help="worker processes")
    parser.add_argument("--base", type=json.loads, default=None,
                        help="JSON dict to start the local stage from (default: shipped values)")
    args = parser.parse_args()
    executor = executor_from_args(args, parser)
    rng = np.random.default_rng(args.seed)
    base = args.base or current()
    if args.stage == "wide":
        cands = [{k: float(np.exp(rng.uniform(np.log(a), np.log(b)))) for k, (a, b) in SPACE.items()}
                 for _ in range(args.samples)]
    else:
        cands = [{k: float(v * np.exp(rng.normal(0.0, 0.3))) for k, v in base.items()}
                 for _ in range(args.samples)]
    cands.insert(0, base)
    with executor, tqdm(total=len(cands), desc="EDOBC gains", unit="candidate") as bar:
        out = executor.map(_evaluate, [(c, args.seeds) for c in cands],
                           names=[f"candidate {i}" for i in range(len(cands))],
                           on_result=lambda _: bar.update())
    start_J = out[0][1]
    out.sort(key=lambda o: o[1])
    print("J (< 1 meets all requirements) | candidate | parts (mm/s)")
    for cfg, J, parts in out[:8]:
        print(f"{J:.3f} | {json.dumps({k: float(f'{v:.3g}') for k, v in cfg.items()})} | {parts}")
    print(f"starting point: J = {start_J:.3f}")


if __name__ == "__main__":
    run_command(main, "tune_edobc")
