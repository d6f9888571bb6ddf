"""``switching``: a two-constant impedance, one damping under overload and one otherwise.

The rule reads the sign of the measured load-force error (observation entry
``dF_c``, Eq. 24)::

    b_c = b_over   while F_L > F_Ld   (overload: yield quickly)
    b_c = b_under  otherwise          (underload: hold the command)
    m_c = m_c      throughout

Its three constants are grid-tuned on ``train`` draws of the tuning seeds
(``hydro_env.benchmark.protocol.TUNING_SEEDS``) and stored in ``configs/switching.yaml``:

    python -m hydro_env.tools.tune_switching --seeds 200

The search is a coordinate search from the stored ``best_fixed`` constant (so it
never does worse than it on the tuning draws): each of b_over, b_under and m_c in
turn takes its best value on a log grid, the others held, for up to ``--sweeps``
rounds. ``load_switching()`` returns the winner as a policy.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.benchmark.executor import Executor
from hydro_env.benchmark.protocol import TUNING_SEEDS
from hydro_env.env import OBS_NAMES
from hydro_env.params import ImpedanceParams, is_finite_number, quoted
from hydro_env.yaml_files import config_dir, read_yaml

from .grid import grid_metrics, log_grid

DEFAULT_PATH = "switching.yaml"
_DFC = OBS_NAMES.index("dF_c")


class SwitchingImpedance:
    """The two-constant rule as a policy with SB3's ``predict`` shape.

    Args:
        m_c: impedance mass, N*s^2/m.
        b_over: damping while the measured load force is above F_Ld, N*s/m.
        b_under: damping otherwise, N*s/m.
        impedance: the ranges of ``configs/impedance.yaml``.
        action_range: the environment's action range (``"wide"`` by default).

    Raises:
        ValueError: for a value outside the action range.
    """

    def __init__(self, m_c: float, b_over: float, b_under: float,
                 impedance: ImpedanceParams | None = None,
                 action_range: str | ActionMap = "wide") -> None:
        amap = ActionMap.named(action_range, impedance)
        self.m_c, self.b_over, self.b_under = float(m_c), float(b_over), float(b_under)
        self.table = np.stack([amap.to_action(self.m_c, self.b_over),
                               amap.to_action(self.m_c, self.b_under)]).astype(np.float32)

    def __repr__(self) -> str:
        return (f"SwitchingImpedance(m_c={self.m_c:g}, b_over={self.b_over:g}, "
                f"b_under={self.b_under:g})")

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """The over- or underload action, for one observation (13,) or a batch (n, 13)."""
        obs = np.asarray(observation)
        if obs.ndim == 1:
            return self.table[0 if obs[_DFC] > 0.0 else 1].copy(), state
        return self.table[np.where(obs[:, _DFC] > 0.0, 0, 1)], state


class SwitchingTable:
    """A batch of switching rules: environment i plays row i of ``rows``, [a_over (2),
    a_under (2)] (the grid searches of the tuning and the headroom study)."""

    def __init__(self, rows: np.ndarray) -> None:
        self.over = np.asarray(rows[:, :2], dtype=np.float32)
        self.under = np.asarray(rows[:, 2:], dtype=np.float32)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        over = (np.asarray(observation)[:, _DFC] > 0.0)[:, None]
        return np.where(over, self.over, self.under), state


def _evaluate(triples: list[tuple[float, float, float]], seeds: list[int], amap: ActionMap,
              progress: bool, desc: str, preference: float | None = None,
              executor: Executor | None = None) -> np.ndarray:
    """Mean cost of each (m_c, b_over, b_under) triple over ``seeds`` (at ``preference``,
    hydro_env.config.weights_of; None: the default weighting)."""
    rows = np.array([np.concatenate([amap.to_action(m, bo), amap.to_action(m, bu)])
                     for m, bo, bu in triples])
    kwargs = {} if preference is None else {"preference": float(preference)}
    res = grid_metrics("train", seeds, rows, policy_of=SwitchingTable, progress=progress,
                       desc=desc, executor=executor, **kwargs)
    return res["total_cost"].mean(axis=0)


def tune(masses: list[float], n_b: int = 13, seeds: int = 200, sweeps: int = 3,
         start: tuple[float, float, float] | None = None, progress: bool = True,
         preference: float | None = None, executor: Executor | None = None) -> dict[str, Any]:
    """Coordinate search over (m_c, b_over, b_under) on the first ``seeds`` tuning draws.

    Starts from ``start`` (default: the stored ``best_fixed`` constant, so the result is
    never worse than it on these draws) and, ``sweeps`` times, replaces each coordinate
    in turn by its best value on the grid (``masses``; ``n_b`` log points over the wide
    b_c range), the other two held. Stops early when a sweep changes nothing.
    ``preference``: minimize the cost at that trade-off (hydro_env.config.weights_of)
    instead of the default weighting's. ``executor``: where the grid runs (default: this
    process).
    """
    amap = ActionMap.named("wide")
    bs = [float(b) for b in log_grid(*amap.b_c, n_b)]
    if start is None:
        from .best_fixed import load_best_fixed

        bf = load_best_fixed()
        start = (bf.m_c, bf.b_c, bf.b_c)
    seed_list = list(TUNING_SEEDS[:seeds])
    best = tuple(float(v) for v in start)
    history = []
    best_cost = float(_evaluate([best], seed_list, amap, False, "start",  # type: ignore[list-item]
                                preference, executor)[0])
    history.append({"m_c": best[0], "b_over": best[1], "b_under": best[2], "total_cost": best_cost})
    for sweep in range(sweeps):
        changed = False
        for axis, values in ((1, bs), (2, bs), (0, masses)):
            cands = [tuple(v if k == axis else best[k] for k in range(3)) for v in values]
            costs = _evaluate(cands, seed_list, amap, progress,  # type: ignore[arg-type]
                              f"switching sweep {sweep + 1}, {('m_c', 'b_over', 'b_under')[axis]}",
                              preference, executor)
            k = int(np.argmin(costs))
            if costs[k] < best_cost:
                best, best_cost, changed = cands[k], float(costs[k]), True
                history.append({"m_c": best[0], "b_over": best[1], "b_under": best[2],
                                "total_cost": best_cost})
        if not changed:
            break
    return {"m_c": best[0], "b_over": best[1], "b_under": best[2], "total_cost": best_cost,
            "seeds": f"{seed_list[0]}..{seed_list[-1]}", "path": history}


#: the fields a switching rule's file must hold (the rest is its provenance)
SWITCHING_FIELDS = ("m_c", "b_over", "b_under")


def load_switching(path: str | Path | None = None,
                   action_range: str | ActionMap = "wide") -> SwitchingImpedance:
    """The tuned rule stored in ``configs/switching.yaml`` as a policy."""
    path = Path(path) if path is not None else config_dir() / DEFAULT_PATH
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found; run `python -m hydro_env.tools.tune_switching`")
    d = read_yaml(path)
    if not isinstance(d, dict):
        raise ValueError(f"{path}: expected a mapping with {', '.join(SWITCHING_FIELDS)} (a "
                         f"switching rule, python -m hydro_env.tools.tune_switching), got "
                         f"{type(d).__name__}")
    missing = [k for k in SWITCHING_FIELDS if k not in d]
    if missing:
        raise ValueError(f"{path}: missing {', '.join(missing)} (a switching rule holds "
                         f"{', '.join(SWITCHING_FIELDS)})")
    for key in SWITCHING_FIELDS:
        if not is_finite_number(d[key]) or d[key] <= 0:
            raise ValueError(f"{path}: {key} must be a positive number, got {quoted(d[key])}")
    try:
        return SwitchingImpedance(float(d["m_c"]), float(d["b_over"]), float(d["b_under"]),
                                  action_range=action_range)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


if __name__ == "__main__":  # the command moved (docs/changes.md)
    from hydro_env._startup import moved_command

    moved_command("hydro_env.baselines.switching", "hydro_env.tools.tune_switching")
