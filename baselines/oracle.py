"""``oracle_const``: the best constant impedance of each episode, in hindsight.

For every episode of a suite, every constant (m_c, b_c) of a log grid over the
wide action range is run on that very episode (same draw, same noise), and the
cheapest is kept. No deployable constant policy can do better on average: it is
the ceiling of the constant schedulers and the 100 of the normalized score
(``hydro_env.protocol``). It is a reference row, not a policy.

The named suites' tables are expensive (episodes x grid points), so they are
stored in ``configs/oracle_const_<suite>.yaml``:

    python -m hydro_env.baselines.oracle --suite test
    python -m hydro_env.baselines.oracle --suite validation

Each table records the grid and the environment settings it holds for; other
suites (or settings) are computed on demand by ``hydro-bench``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.params import config_dir, read_yaml
from hydro_env.protocol import SUITES, Suite, scenario_label, suite

from .grid import constant_actions, grid_metrics, wide_pairs, write_yaml

#: The oracle's grid: half-decades of m_c by quarter-decades of b_c over the wide range.
GRID_M, GRID_B = 11, 25
#: The environment settings the stored tables hold for (the HydroImpedance-v1 defaults).
ENV = {"agent_dt": 0.01, "action_range": "wide", "reward": "bounded", "sensor_noise": True}


def oracle_costs(entries: Suite, n_m: int = GRID_M, n_b: int = GRID_B, progress: bool = True,
                 agent_dt: float = 0.01) -> list[dict[str, Any]]:
    """One row per episode: ``scenario``, ``seed``, the best ``m_c``, ``b_c`` and its ``cost``."""
    amap = ActionMap.named("wide")
    pairs = wide_pairs(amap, n_m, n_b)
    actions = constant_actions(pairs, amap)
    rows = []
    for scenario, seeds in entries:
        cost = grid_metrics(scenario, seeds, actions, progress=progress,
                            desc=f"oracle_const {scenario_label(scenario)}", agent_dt=agent_dt)["cost"]
        for i, s in enumerate(seeds):
            j = int(np.argmin(cost[i]))
            rows.append({"scenario": scenario_label(scenario), "seed": int(s), "m_c": pairs[j][0],
                         "b_c": pairs[j][1], "cost": float(cost[i, j])})
    return rows


def oracle_path(suite_name: str) -> Path:
    """Where the stored table of a named suite lives."""
    return config_dir() / f"oracle_const_{suite_name}.yaml"


def load_oracle(suite_name: str) -> dict[tuple[str, int], dict[str, Any]] | None:
    """The stored table of a named suite, keyed by (scenario, seed); None if absent."""
    path = oracle_path(suite_name)
    if not path.is_file():
        return None
    data = read_yaml(path)
    if data.get("env") != ENV or data.get("grid") != [GRID_M, GRID_B]:
        return None
    return {(r["scenario"], int(r["seed"])): r for r in data["episodes"]}


def main(argv: list[str] | None = None) -> int:
    """Command line: compute and store the table of a named suite."""
    p = argparse.ArgumentParser(description="Best constant impedance per episode, in hindsight.")
    p.add_argument("--suite", choices=SUITES, default="test")
    p.add_argument("--out", type=Path, default=None,
                   help="output YAML (default configs/oracle_const_<suite>.yaml)")
    a = p.parse_args(argv)
    out = a.out or Path("configs") / f"oracle_const_{a.suite}.yaml"
    t0 = time.perf_counter()
    rows = oracle_costs(suite(a.suite))
    wall = time.perf_counter() - t0
    command = f"python -m hydro_env.baselines.oracle --suite {a.suite} --out {out}"
    header = (f"# oracle_const on the {a.suite} suite: the best constant of a {GRID_M} x {GRID_B} "
              "log grid over the wide range, per episode, in hindsight.\n"
              f"# Produced by: {command} ({wall:.0f} s wall). Not a policy: the 100 of the score.\n")
    body = {"command": command, "suite": a.suite, "grid": [GRID_M, GRID_B], "env": ENV,
            "mean_cost": float(np.mean([r["cost"] for r in rows])), "episodes": rows}
    write_yaml(out, header, body)
    print(f"oracle_const on {a.suite}: mean cost {body['mean_cost']:.4g} over {len(rows)} episodes "
          f"({wall:.0f} s); wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
