"""The paper's Mamdani fuzzy impedance scheduler (paper §3, Tables 1, 2 and 5), exact and fast.

``FuzzyScheduler`` reads its rule tables and sets from ``configs/fuzzy.yaml`` (or
another file). Its fast path (:mod:`hydro_env._fuzzy`, compiled, exact
continuous centroid) serves ``infer``, ``predict`` and the in-loop 1 kHz mode;
:meth:`FuzzyScheduler.reference_system` builds the same system with
scikit-fuzzy's control API, the reference the fast path is tested against.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env import _fuzzy
from hydro_env.action import ActionMap
from hydro_env.params import ImpedanceParams, config_dir, read_yaml

_INPUTS = ("V_c", "dF_c", "abs_dF_c_dt")
_OUTPUTS = ("M", "B")


@dataclass(frozen=True)
class FuzzyConfig:
    """Sets, universes and rule tables of the scheduler (validated)."""

    sets: Mapping[str, tuple[str, ...]]  # variable -> set labels, in order
    universes: Mapping[str, tuple[float, float]]
    table_M: np.ndarray  # (n |dF_c/dt| sets, n V_c sets) -> index of an M set
    table_B: np.ndarray  # (n dF_c sets, n V_c sets) -> index of a B set
    reference_points: int
    source: str


def load_fuzzy_config(path: str | Path | None = None) -> FuzzyConfig:
    """Read and validate a fuzzy scheduler file (default ``configs/fuzzy.yaml``)."""
    path = Path(path) if path is not None else config_dir() / "fuzzy.yaml"
    data = read_yaml(path)
    src = str(path)

    def need(mapping: Any, key: str, where: str) -> Any:
        if not isinstance(mapping, Mapping) or key not in mapping:
            raise ValueError(f"{src}: missing {where}{key!r}")
        return mapping[key]

    unknown = sorted(set(data) - {"inputs", "outputs", "rules", "reference_points"})
    if unknown:
        raise ValueError(f"{src}: unknown key(s) {unknown}")
    sets: dict[str, tuple[str, ...]] = {}
    universes: dict[str, tuple[float, float]] = {}
    for group, names in (("inputs", _INPUTS), ("outputs", _OUTPUTS)):
        block = need(data, group, "")
        extra = sorted(set(block) - set(names))
        if extra:
            raise ValueError(f"{src}: unknown {group} {extra}; expected {list(names)}")
        for name in names:
            var = need(block, name, f"{group}.")
            bad = sorted(set(var) - {"universe", "sets"})
            if bad:
                raise ValueError(f"{src}: {group}.{name}: unknown key(s) {bad}")
            lo, hi = (float(v) for v in need(var, "universe", f"{group}.{name}."))
            if not lo < hi:
                raise ValueError(f"{src}: {group}.{name}.universe must be [low, high], low < high")
            labels = tuple(str(s) for s in need(var, "sets", f"{group}.{name}."))
            if len(labels) < 2 or len(set(labels)) != len(labels) or len(labels) > 16:
                raise ValueError(f"{src}: {group}.{name}.sets must be 2-16 distinct labels")
            sets[name], universes[name] = labels, (lo, hi)
    if universes["M"] != (0.0, 1.0) or universes["B"] != (0.0, 1.0):
        raise ValueError(f"{src}: the outputs M and B must have the universe [0, 1] (Eqs. 25-26)")
    rules = need(data, "rules", "")
    tables = {}
    for out, rows_var in (("M", "abs_dF_c_dt"), ("B", "dF_c")):
        rule = need(rules, out, "rules.")
        if rule.get("rows") != rows_var or rule.get("columns") != "V_c":
            raise ValueError(f"{src}: rules.{out} must have rows: {rows_var} and columns: V_c")
        table = need(rule, "table", f"rules.{out}.")
        if not isinstance(table, Mapping) or set(table) != set(sets[rows_var]):
            raise ValueError(f"{src}: rules.{out}.table needs one row per {rows_var} set "
                             f"{list(sets[rows_var])}, got {list(table)}")
        grid = np.zeros((len(sets[rows_var]), len(sets["V_c"])), dtype=np.int64)
        for r, row_label in enumerate(sets[rows_var]):
            row = table[row_label]
            if len(row) != len(sets["V_c"]):
                raise ValueError(f"{src}: rules.{out}.table.{row_label} needs {len(sets['V_c'])} "
                                 f"entries, got {len(row)}")
            for c, lab in enumerate(row):
                if lab not in sets[out]:
                    raise ValueError(f"{src}: rules.{out}.table.{row_label}[{c}] = {lab!r} is not "
                                     f"a set of {out} {list(sets[out])}")
                grid[r, c] = sets[out].index(lab)
        tables[out] = grid
    points = int(data.get("reference_points", 421))
    if points < 101:
        raise ValueError(f"{src}: reference_points must be >= 101")
    return FuzzyConfig(sets=sets, universes=universes, table_M=tables["M"], table_B=tables["B"],
                       reference_points=points, source=src)


class FuzzyScheduler:
    """The paper's fuzzy scheduler as a policy with SB3's ``predict`` shape.

    Args:
        config: a fuzzy file path, a :class:`FuzzyConfig`, or None for ``configs/fuzzy.yaml``.
        impedance: the Table 5 ranges and input scaling (``configs/impedance.yaml``).

        action_range: the environment's action range (``"wide"``, the default of
            ``HydroImpedance-v1``, ``"paper"`` or an ``ActionMap``).

    ``predict`` reads the three fuzzy inputs from observation entries 0-2 of
    ``HydroImpedance-v1`` (already scaled as Eqs. 22-24 define them) and returns the
    action that gives the table's (m_c, b_c) in ``action_range``: ``2*(M, B) - 1`` in
    the paper's range, its log-scaled image in the wide one. The (m_c, b_c) are
    the same in every range.
    """

    def __init__(self, config: str | Path | FuzzyConfig | None = None,
                 impedance: ImpedanceParams | None = None,
                 action_range: str | ActionMap = "wide") -> None:
        self.config = config if isinstance(config, FuzzyConfig) else load_fuzzy_config(config)
        self.impedance = impedance or ImpedanceParams.default()
        self.action_map = ActionMap.named(action_range, self.impedance)
        self._packed = self.pack()
        self._scratch = np.zeros(16)

    def pack(self) -> np.ndarray:
        """Flat float64 array for the compiled path (layout in :mod:`hydro_env._fuzzy`)."""
        c, imp = self.config, self.impedance
        head = [len(c.sets["V_c"]), len(c.sets["dF_c"]), len(c.sets["abs_dF_c_dt"]),
                len(c.sets["M"]), len(c.sets["B"]),
                *c.universes["V_c"], *c.universes["dF_c"], *c.universes["abs_dF_c_dt"],
                imp.v_min, imp.v_max, imp.dFdt_min, imp.dFdt_max, imp.dF_Lmax,
                imp.m_c_min, imp.m_c_max, imp.b_c_min, imp.b_c_max]
        assert len(head) == _fuzzy.FZ_TABLES
        return np.concatenate([np.array(head, dtype=float), c.table_M.ravel().astype(float),
                               c.table_B.ravel().astype(float)])

    # ------------------------------------------------------------------ inference

    def infer(self, vc: Any, dfc: Any, dfdtc: Any) -> tuple[np.ndarray, np.ndarray]:
        """Raw inference on scaled inputs (arrays broadcast): returns (M, B) in [0, 1].

        Inputs outside their universes are clipped to them (paper §3, Tables 1, 2 and 5). NaN raises.
        """
        a, b, c = np.broadcast_arrays(np.asarray(vc, float), np.asarray(dfc, float),
                                      np.asarray(dfdtc, float))
        if not (np.all(np.isfinite(a)) and np.all(np.isfinite(b)) and np.all(np.isfinite(c))):
            raise ValueError("fuzzy inputs must be finite")
        M = np.empty(a.shape)
        B = np.empty(a.shape)
        _infer_many(self._packed, a.ravel(), b.ravel(), c.ravel(), M.reshape(-1), B.reshape(-1))
        return M, B

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """SB3-style ``predict`` on one observation (13,) or a batch (n, 13)."""
        obs = np.asarray(observation)
        if obs.ndim == 1:
            if obs.shape[0] < 3:
                raise ValueError(f"expected a HydroImpedance observation, got shape {obs.shape}")
            M, B = _fuzzy.infer(self._packed, float(obs[0]), float(obs[1]), float(obs[2]),
                                self._scratch)
            return self._actions(np.array([M]), np.array([B]))[0], state
        if obs.ndim != 2 or obs.shape[1] < 3:
            raise ValueError(f"expected observations of shape (n, 13), got {obs.shape}")
        M, B = self.infer(obs[:, 0], obs[:, 1], obs[:, 2])
        return self._actions(M, B), state

    def impedance_of(self, M: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(m_c, b_c) of the defuzzified (M, B) in [0, 1] (Eqs. 25-26, Table 5)."""
        imp = self.impedance
        return (imp.m_c_min + M * (imp.m_c_max - imp.m_c_min),
                imp.b_c_min + B * (imp.b_c_max - imp.b_c_min))

    def _actions(self, M: np.ndarray, B: np.ndarray) -> np.ndarray:
        """The actions that give the table's (m_c, b_c) in this scheduler's action range."""
        return self.action_map.actions_of(*self.impedance_of(M, B))

    # ------------------------------------------------------------------ reference

    def reference_system(self) -> Any:
        """The same scheduler in scikit-fuzzy's control API (slow; the test reference).

        Returns a ``ControlSystemSimulation`` with inputs ``V_c``, ``dF_c``,
        ``abs_dF_c_dt`` and outputs ``M``, ``B``.
        """
        import skfuzzy as fuzz
        from skfuzzy import control as ctrl

        c = self.config
        n = c.reference_points
        variables = {}
        for name in (*_INPUTS, *_OUTPUTS):
            lo, hi = c.universes[name]
            universe = np.linspace(lo, hi, n)
            var = (ctrl.Consequent(universe, name, defuzzify_method="centroid") if name in _OUTPUTS
                   else ctrl.Antecedent(universe, name))
            labels = c.sets[name]
            peaks = np.linspace(lo, hi, len(labels))
            w = peaks[1] - peaks[0]
            for k, lab in enumerate(labels):
                if k == 0:  # left shoulder
                    mf = fuzz.trapmf(universe, [lo - w, lo - w, lo, lo + w])
                elif k == len(labels) - 1:  # right shoulder
                    mf = fuzz.trapmf(universe, [hi - w, hi, hi + w, hi + w])
                else:
                    mf = fuzz.trimf(universe, [peaks[k] - w, peaks[k], peaks[k] + w])
                var[lab] = mf
            variables[name] = var
        rules = []
        for out, rows_var, table in (("M", "abs_dF_c_dt", c.table_M), ("B", "dF_c", c.table_B)):
            for r, row_label in enumerate(c.sets[rows_var]):
                for col, v_label in enumerate(c.sets["V_c"]):
                    rules.append(ctrl.Rule(
                        variables[rows_var][row_label] & variables["V_c"][v_label],
                        variables[out][c.sets[out][table[r, col]]]))
        return ctrl.ControlSystemSimulation(ctrl.ControlSystem(rules), cache=False)

    @staticmethod
    def reference_infer(sim: Any, vc: float, dfc: float, dfdtc: float) -> tuple[float, float]:
        """Evaluate a :meth:`reference_system` at one point (inputs clipped to the universes)."""
        sim.input["V_c"] = float(np.clip(vc, 0.0, 1.0))
        sim.input["dF_c"] = float(np.clip(dfc, -1.0, 1.0))
        sim.input["abs_dF_c_dt"] = float(np.clip(dfdtc, 0.0, 1.0))
        sim.compute()
        return float(sim.output["M"]), float(sim.output["B"])


import numba as _nb  # noqa: E402


@_nb.njit(cache=True)
def _infer_many(fz, vc, dfc, dfdtc, M, B):  # noqa: ANN001, ANN202
    s = np.zeros(16)
    for i in range(vc.shape[0]):
        M[i], B[i] = _fuzzy.infer(fz, vc[i], dfc[i], dfdtc[i], s)
