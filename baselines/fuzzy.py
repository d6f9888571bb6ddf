"""The paper's Mamdani fuzzy impedance scheduler (paper §3, Tables 1, 2 and 5), exact and fast.

``FuzzyScheduler`` reads its rule tables and sets from ``configs/fuzzy.yaml`` (or
another file). Its fast path (:mod:`hydro_env._fuzzy`, compiled, exact
continuous centroid) serves ``infer``, ``predict`` and the in-loop 1 kHz mode;
:meth:`FuzzyScheduler.reference_system` builds the same system with
scikit-fuzzy's control API, the reference the fast path is tested against.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env import _fuzzy
from hydro_env.action import ActionMap
from hydro_env.config import EnvConfig
from hydro_env.params import ImpedanceParams
from hydro_env.yaml_files import config_dir, dump_yaml, read_yaml

_INPUTS = ("V_c", "dF_c", "abs_dF_c_dt")
_OUTPUTS = ("M", "B")


@dataclass(frozen=True)
class FuzzyScaling:
    """How the table meets physical signals: input scalings (Eqs. 22-24), output ranges (25-26).

    The paper's scheduler takes them from Table 5 (``configs/impedance.yaml``) with the
    linear output map of Eqs. 25-26. A tuned table may carry its own (the optional
    ``scaling`` block of a fuzzy YAML), and a logarithmic output map
    ``m_c = m_lo*(m_hi/m_lo)**M`` that spans the wide action range evenly (ours).
    """

    v_cmd: tuple[float, float]  # m/s, V_c = (xd_dot - lo)/(hi - lo), Eq. 22
    force_rate: tuple[float, float]  # N/s, |dF_c/dt| = (|dF_L/dt| - lo)/(hi - lo), Eq. 23
    dF_Lmax: float  # N, dF_c = (F_L - F_Ld)/dF_Lmax, Eq. 24
    m_c: tuple[float, float]  # N*s^2/m, range of m_c, Eq. 25
    b_c: tuple[float, float]  # N*s/m, range of b_c, Eq. 26
    output_map: str = "linear"  # linear (Eqs. 25-26) | log (ours)

    @classmethod
    def from_impedance(cls, imp: ImpedanceParams) -> FuzzyScaling:
        """Table 5's scalings and ranges with the linear map: the paper's scheduler."""
        return cls((imp.v_min, imp.v_max), (imp.dFdt_min, imp.dFdt_max), imp.dF_Lmax,
                   (imp.m_c_min, imp.m_c_max), (imp.b_c_min, imp.b_c_max), "linear")

    def table_slots(self) -> list[float]:
        """Slots 11-20 of the packed layout (:mod:`hydro_env._fuzzy`)."""
        return [*self.v_cmd, *self.force_rate, self.dF_Lmax, *self.m_c, *self.b_c,
                1.0 if self.output_map == "log" else 0.0]

    def to_dict(self) -> dict[str, Any]:
        """The YAML ``scaling`` block."""
        return {"v_cmd": [float(v) for v in self.v_cmd],
                "force_rate": [float(v) for v in self.force_rate],
                "dF_Lmax": float(self.dF_Lmax), "m_c": [float(v) for v in self.m_c],
                "b_c": [float(v) for v in self.b_c], "output_map": self.output_map}


@dataclass(frozen=True)
class FuzzyConfig:
    """Sets, universes, peaks, rule tables and scaling of a scheduler (validated)."""

    sets: Mapping[str, tuple[str, ...]]  # variable -> set labels, in order
    universes: Mapping[str, tuple[float, float]]
    table_M: np.ndarray  # (n |dF_c/dt| sets, n V_c sets) -> index of an M set
    table_B: np.ndarray  # (n dF_c sets, n V_c sets) -> index of a B set
    reference_points: int
    source: str
    #: variable -> set peaks as fractions of the universe (0 first, 1 last); evenly
    #: spaced unless the file gives ``peaks``
    peaks: Mapping[str, tuple[float, ...]] = field(default_factory=dict)
    #: the file's own ``scaling`` block; None: Table 5 (``configs/impedance.yaml``)
    scaling: FuzzyScaling | None = None

    def peaks_of(self, name: str) -> np.ndarray:
        """Peaks of a variable's sets as fractions of its universe."""
        if name in self.peaks:
            return np.asarray(self.peaks[name], dtype=float)
        return np.linspace(0.0, 1.0, len(self.sets[name]))


def _pair(value: Any, where: str, positive: bool) -> tuple[float, float]:
    if (not isinstance(value, (list, tuple)) or len(value) != 2
            or not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)):
        raise ValueError(f"{where} must be [low, high], got {value!r}")
    lo, hi = float(value[0]), float(value[1])
    if not (np.isfinite(lo) and np.isfinite(hi) and lo < hi) or lo < 0 or (positive and lo <= 0):
        raise ValueError(f"{where} must be [low, high] with {'0 <' if positive else '0 <='} "
                         f"low < high, got {value!r}")
    return lo, hi


def _scaling(block: Any, src: str) -> FuzzyScaling:
    keys = {"v_cmd", "force_rate", "dF_Lmax", "m_c", "b_c", "output_map"}
    if not isinstance(block, Mapping):
        raise ValueError(f"{src}: scaling must be a mapping with keys {sorted(keys)}")
    bad, missing = sorted(set(block) - keys), sorted(keys - set(block))
    if bad or missing:
        raise ValueError(f"{src}: scaling: unknown key(s) {bad}, missing {missing}")
    out_map = block["output_map"]
    if out_map not in ("linear", "log"):
        raise ValueError(f"{src}: scaling.output_map must be linear or log, got {out_map!r}")
    f_max = block["dF_Lmax"]
    if isinstance(f_max, bool) or not isinstance(f_max, (int, float)) or not 0 < f_max < np.inf:
        raise ValueError(f"{src}: scaling.dF_Lmax must be a positive number (N), got {f_max!r}")
    return FuzzyScaling(_pair(block["v_cmd"], f"{src}: scaling.v_cmd", False),
                        _pair(block["force_rate"], f"{src}: scaling.force_rate", False),
                        float(f_max), _pair(block["m_c"], f"{src}: scaling.m_c", out_map == "log"),
                        _pair(block["b_c"], f"{src}: scaling.b_c", out_map == "log"), out_map)


def _peaks(value: Any, lo: float, hi: float, n: int, where: str) -> tuple[float, ...]:
    """Validated peaks (universe units in the file) as fractions of the universe."""
    if not isinstance(value, (list, tuple)) or len(value) != n:
        raise ValueError(f"{where}.peaks needs one peak per set ({n}), got {value!r}")
    try:
        p = np.array([float(v) for v in value])
    except (TypeError, ValueError):
        raise ValueError(f"{where}.peaks must be numbers, got {value!r}") from None
    frac = (p - lo) / (hi - lo)
    if not (np.all(np.isfinite(frac)) and abs(frac[0]) < 1e-12 and abs(frac[-1] - 1) < 1e-12):
        raise ValueError(f"{where}.peaks must start at the universe's low end {lo:g} and end at "
                         f"its high end {hi:g}, got {value!r}")
    if np.any(np.diff(frac) < 1e-6):
        raise ValueError(f"{where}.peaks must increase, by at least 1e-6 of the universe")
    frac[0], frac[-1] = 0.0, 1.0
    return tuple(float(v) for v in frac)


def load_fuzzy_config(path: str | Path | None = None) -> FuzzyConfig:
    """Read and validate a fuzzy scheduler file (default ``configs/fuzzy.yaml``)."""
    path = Path(path) if path is not None else config_dir() / "fuzzy.yaml"
    data = read_yaml(path)
    src = str(path)

    def need(mapping: Any, key: str, where: str) -> Any:
        if not isinstance(mapping, Mapping) or key not in mapping:
            raise ValueError(f"{src}: missing {where}{key!r}")
        return mapping[key]

    unknown = sorted(set(data) - {"inputs", "outputs", "rules", "reference_points", "scaling"})
    if unknown:
        raise ValueError(f"{src}: unknown key(s) {unknown}")
    sets: dict[str, tuple[str, ...]] = {}
    universes: dict[str, tuple[float, float]] = {}
    peaks: dict[str, tuple[float, ...]] = {}
    for group, names in (("inputs", _INPUTS), ("outputs", _OUTPUTS)):
        block = need(data, group, "")
        extra = sorted(set(block) - set(names))
        if extra:
            raise ValueError(f"{src}: unknown {group} {extra}; expected {list(names)}")
        most = _fuzzy.MAX_IN_SETS if group == "inputs" else _fuzzy.MAX_OUT_SETS
        for name in names:
            var = need(block, name, f"{group}.")
            bad = sorted(set(var) - {"universe", "sets", "peaks"})
            if bad:
                raise ValueError(f"{src}: {group}.{name}: unknown key(s) {bad}")
            lo, hi = (float(v) for v in need(var, "universe", f"{group}.{name}."))
            if not lo < hi:
                raise ValueError(f"{src}: {group}.{name}.universe must be [low, high], low < high")
            labels = tuple(str(s) for s in need(var, "sets", f"{group}.{name}."))
            if len(labels) < 2 or len(set(labels)) != len(labels) or len(labels) > most:
                raise ValueError(f"{src}: {group}.{name}.sets must be 2-{most} distinct labels")
            sets[name], universes[name] = labels, (lo, hi)
            if "peaks" in var:
                peaks[name] = _peaks(var["peaks"], lo, hi, len(labels), f"{src}: {group}.{name}")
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
                if str(lab) not in sets[out]:
                    raise ValueError(f"{src}: rules.{out}.table.{row_label}[{c}] = {lab!r} is not "
                                     f"a set of {out} {list(sets[out])}")
                grid[r, c] = sets[out].index(str(lab))
        tables[out] = grid
    points = data.get("reference_points", 421)
    if isinstance(points, bool) or not isinstance(points, int) or points < 101:
        raise ValueError(f"{src}: reference_points must be an integer >= 101, got {points!r}")
    scaling = _scaling(data["scaling"], src) if "scaling" in data else None
    return FuzzyConfig(sets=sets, universes=universes, table_M=tables["M"], table_B=tables["B"],
                       reference_points=points, source=src, peaks=peaks, scaling=scaling)


def fuzzy_config_dict(cfg: FuzzyConfig) -> dict[str, Any]:
    """The YAML form of a :class:`FuzzyConfig` (what :func:`load_fuzzy_config` reads back)."""
    def var(name: str) -> dict[str, Any]:
        lo, hi = cfg.universes[name]
        d: dict[str, Any] = {"universe": [lo, hi], "sets": list(cfg.sets[name])}
        if name in cfg.peaks:
            d["peaks"] = [float(lo + f * (hi - lo)) for f in cfg.peaks[name]]
        return d

    data: dict[str, Any] = {"inputs": {n: var(n) for n in _INPUTS},
                            "outputs": {n: var(n) for n in _OUTPUTS}}
    if cfg.scaling is not None:
        data["scaling"] = cfg.scaling.to_dict()
    data["rules"] = {
        out: {"rows": rows, "columns": "V_c",
              "table": {lab: [cfg.sets[out][int(k)] for k in table[r]]
                        for r, lab in enumerate(cfg.sets[rows])}}
        for out, rows, table in (("M", "abs_dF_c_dt", cfg.table_M), ("B", "dF_c", cfg.table_B))}
    data["reference_points"] = int(cfg.reference_points)
    return data


def write_fuzzy_config(cfg: FuzzyConfig, path: str | Path, header: str = "") -> Path:
    """Write ``cfg`` as a fuzzy YAML (atomically), with ``header`` as leading comments."""

    path = Path(path)
    text = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines())
    text += dump_yaml(fuzzy_config_dict(cfg), sort_keys=False, default_flow_style=None,
                           width=100)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text)
    tmp.replace(path)
    return path


class FuzzyScheduler:
    """A Mamdani fuzzy scheduler as a policy with SB3's ``predict`` shape.

    By default the paper's (``configs/fuzzy.yaml``); any table in the same format
    runs the same way, tuned ones included (``configs/fuzzy_tuned.yaml``).

    Args:
        config: a fuzzy file path, a :class:`FuzzyConfig`, or None for ``configs/fuzzy.yaml``.
        impedance: the Table 5 ranges and input scaling (``configs/impedance.yaml``): the
            table's own unless its file has a ``scaling`` block, and always the
            scaling of the observation entries 0-2 that ``predict`` reads.
        action_range: the environment's action range (``"wide"``, the default of
            ``HydroImpedance-v2``, ``"paper"`` or an ``ActionMap``).

    ``predict`` reads the three fuzzy inputs from observation entries 0-2 of
    ``HydroImpedance-v2`` (scaled as Eqs. 22-24 define them with Table 5's
    constants; rescaled to the table's own when it has a ``scaling`` block) and
    returns the action that gives the table's (m_c, b_c) in ``action_range``:
    ``2*(M, B) - 1`` for the paper's table in the paper's range, its log-scaled
    image in the wide one. The (m_c, b_c) are the same in every range; a table
    whose output ranges leave the action range is refused.
    """

    def __init__(self, config: str | Path | FuzzyConfig | None = None,
                 impedance: ImpedanceParams | None = None,
                 action_range: str | ActionMap = EnvConfig.action_range) -> None:
        self.config = config if isinstance(config, FuzzyConfig) else load_fuzzy_config(config)
        self.impedance = impedance or ImpedanceParams.default()
        self.action_map = ActionMap.named(action_range, self.impedance)
        self.scaling = self.config.scaling or FuzzyScaling.from_impedance(self.impedance)
        for name, (lo, hi), (a_lo, a_hi) in (("m_c", self.scaling.m_c, self.action_map.m_c),
                                             ("b_c", self.scaling.b_c, self.action_map.b_c)):
            if lo < a_lo * (1 - 1e-9) or hi > a_hi * (1 + 1e-9):
                raise ValueError(f"{self.config.source}: the table's {name} range [{lo:g}, {hi:g}] "
                                 f"leaves the action range [{a_lo:g}, {a_hi:g}]")
        self._obs_scaling = FuzzyScaling.from_impedance(self.impedance)
        self._rescale = self.config.scaling is not None and (
            self.scaling.table_slots()[:5] != self._obs_scaling.table_slots()[:5])
        self._packed = self.in_loop_table()
        self._obs_packed = np.array(self._obs_scaling.table_slots())
        self._scratch = np.zeros(_fuzzy.SCRATCH_LEN)
        am = self.action_map
        #: the single-observation path's settings (:func:`_act_one`)
        self._one = np.array([float(self._rescale), float(am.log), *am.m_c, *am.b_c])

    def in_loop_table(self) -> np.ndarray:
        """Flat float64 array for the compiled path (layout in :mod:`hydro_env._fuzzy`)."""
        c = self.config
        head = [len(c.sets["V_c"]), len(c.sets["dF_c"]), len(c.sets["abs_dF_c_dt"]),
                len(c.sets["M"]), len(c.sets["B"]),
                *c.universes["V_c"], *c.universes["dF_c"], *c.universes["abs_dF_c_dt"],
                *self.scaling.table_slots()]
        assert len(head) == _fuzzy.FZ_PEAKS
        peaks = np.zeros(_fuzzy.FZ_TABLES - _fuzzy.FZ_PEAKS)
        for name, off in zip((*_INPUTS, *_OUTPUTS), _fuzzy.FZ_PEAK_OFFSETS, strict=True):
            p = c.peaks_of(name)
            peaks[off - _fuzzy.FZ_PEAKS:off - _fuzzy.FZ_PEAKS + p.size] = p
        return np.concatenate([np.array(head, dtype=float), peaks,
                               c.table_M.ravel().astype(float), c.table_B.ravel().astype(float)])

    # ------------------------------------------------------------------ inference

    def infer(self, vc: Any, dfc: Any, dfdtc: Any) -> tuple[np.ndarray, np.ndarray]:
        """Raw inference on the table's scaled inputs (arrays broadcast): (M, B) in [0, 1].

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

    def table_inputs(self, obs: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The table's scaled inputs from observation entries 0-2 (shape (n, >= 3))."""
        if not self._rescale:
            return obs[:, 0], obs[:, 1], obs[:, 2]
        out = np.empty((3, obs.shape[0]))
        _rescaled_many(self._obs_packed, self._packed, obs[:, 0].astype(float),
                       obs[:, 1].astype(float), obs[:, 2].astype(float), out)
        return out[0], out[1], out[2]

    def locate(self, name: str, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Active sets of input ``name`` at the table's scaled inputs ``x``: the lower set's
        index i and the weight t (mu_i = 1 - t, mu_i+1 = t), as the compiled inference has them."""
        x = np.asarray(x, dtype=float).ravel()
        i = np.empty(x.size, dtype=np.int64)
        t = np.empty(x.size)
        _locate_many(self._packed, _INPUTS.index(name), x, i, t)
        return i, t

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """SB3-style ``predict`` on one observation (13,) or a batch (n, 13)."""
        obs = np.asarray(observation)
        if obs.ndim == 1:
            if obs.shape[0] < 3:
                raise ValueError(f"expected a HydroImpedance observation, got shape {obs.shape}")
            # one compiled call: the same formulas as the batch path's, without its numpy
            # overhead (tests/test_fuzzy.py holds the two equal)
            return _act_one(self._packed, self._obs_packed, self._one, obs, self._scratch), state
        if obs.ndim != 2 or obs.shape[1] < 3:
            raise ValueError(f"expected observations of shape (n, 13), got {obs.shape}")
        M, B = self.infer(*self.table_inputs(obs))
        return self._actions(M, B), state

    def impedance_of(self, M: np.ndarray, B: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(m_c, b_c) of the defuzzified (M, B) in [0, 1] (Eqs. 25-26, or the log map)."""
        sc = self.scaling
        M, B = np.asarray(M, dtype=float), np.asarray(B, dtype=float)
        if sc.output_map == "log":
            return (sc.m_c[0] * (sc.m_c[1] / sc.m_c[0]) ** M,
                    sc.b_c[0] * (sc.b_c[1] / sc.b_c[0]) ** B)
        return (sc.m_c[0] + M * (sc.m_c[1] - sc.m_c[0]),
                sc.b_c[0] + B * (sc.b_c[1] - sc.b_c[0]))

    def _actions(self, M: np.ndarray, B: np.ndarray) -> np.ndarray:
        """The actions that give the table's (m_c, b_c) in this scheduler's action range."""
        return self.action_map.actions_of(*self.impedance_of(M, B))  # clipped to [-1, 1]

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
            peaks = lo + c.peaks_of(name) * (hi - lo)
            universe = np.linspace(lo, hi, n)
            # moved peaks join the samples, so that every kink of a set is a sample
            far = np.min(np.abs(peaks[:, None] - universe[None, :]), axis=1) > 1e-12 * (hi - lo)
            universe = np.sort(np.concatenate([universe, peaks[far]]))
            var = (ctrl.Consequent(universe, name, defuzzify_method="centroid") if name in _OUTPUTS
                   else ctrl.Antecedent(universe, name))
            labels = c.sets[name]
            w = hi - lo
            for k, lab in enumerate(labels):
                if k == 0:  # left shoulder
                    mf = fuzz.trapmf(universe, [lo - w, lo - w, lo, peaks[1]])
                elif k == len(labels) - 1:  # right shoulder
                    mf = fuzz.trapmf(universe, [peaks[-2], hi, hi + w, hi + w])
                else:
                    mf = fuzz.trimf(universe, [peaks[k - 1], peaks[k], peaks[k + 1]])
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


#: The shipped tables by policy name: the paper's and the two learned ones (``hydro-fuzzy``).
TABLES = {"fuzzy": "fuzzy.yaml", "fuzzy_tuned": "fuzzy_tuned.yaml",
          "fuzzy_distilled": "fuzzy_distilled.yaml"}


def table_path(name: str) -> Path:
    """Where a shipped table lives (``configs/``)."""
    if name not in TABLES:
        raise ValueError(f"unknown table {name!r}; choose one of {sorted(TABLES)}")
    return config_dir() / TABLES[name]


def load_fuzzy(name: str = "fuzzy", action_range: str | ActionMap = EnvConfig.action_range
               ) -> FuzzyScheduler:
    """A shipped table as a policy: ``fuzzy`` (the paper's), ``fuzzy_tuned`` or ``fuzzy_distilled``."""
    path = table_path(name)
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found: make it with hydro-fuzzy "
                                f"{'tune' if name == 'fuzzy_tuned' else 'distill'}")
    return FuzzyScheduler(path, action_range=action_range)


import numba as _nb  # noqa: E402


@_nb.njit(cache=True)
def _rescaled(o, fz, vc, dfc, dfdtc):  # noqa: ANN001, ANN202
    """The table's scaled inputs from the observation's (``o``: Table 5's packed scaling)."""
    v = o[0] + vc * (o[1] - o[0])
    rate = o[2] + dfdtc * (o[3] - o[2])
    return _fuzzy.scaled_inputs(fz, v, dfc * o[4], rate)


@_nb.njit(cache=True)
def _fraction(value, lo, hi, log):  # noqa: ANN001, ANN202
    """Mirror of ``ActionMap._fractions`` for one value: the action in [-1, 1]."""
    frac = math.log(value / lo) / math.log(hi / lo) if log else (value - lo) / (hi - lo)
    return min(max(2.0 * frac - 1.0, -1.0), 1.0)


@_nb.njit(cache=True)
def _act_one(fz, o, one, obs, s):  # noqa: ANN001, ANN202
    """``FuzzyScheduler.predict`` on one observation: rescale, infer, map to the action.

    ``one`` = (rescale, log, m_lo, m_hi, b_lo, b_hi) of the scheduler's action range.
    Returns the action, float32 (2,); a non-finite input raises ``ValueError``.
    """
    vc, dfc, dfdtc = float(obs[0]), float(obs[1]), float(obs[2])
    if not (math.isfinite(vc) and math.isfinite(dfc) and math.isfinite(dfdtc)):
        raise ValueError("fuzzy inputs must be finite")
    if one[0] > 0.5:
        vc, dfc, dfdtc = _rescaled(o, fz, vc, dfc, dfdtc)
    M, B = _fuzzy.infer(fz, vc, dfc, dfdtc, s)
    m_c, b_c = _fuzzy.to_impedance(fz, M, B)
    log = one[1] > 0.5
    out = np.empty(2, dtype=np.float32)
    out[0] = _fraction(m_c, one[2], one[3], log)
    out[1] = _fraction(b_c, one[4], one[5], log)
    return out


@_nb.njit(cache=True)
def _rescaled_many(o, fz, vc, dfc, dfdtc, out):  # noqa: ANN001, ANN202
    for i in range(vc.shape[0]):
        out[0, i], out[1, i], out[2, i] = _rescaled(o, fz, vc[i], dfc[i], dfdtc[i])


@_nb.njit(cache=True)
def _locate_many(fz, var, x, i_out, t_out):  # noqa: ANN001, ANN202
    base = _fuzzy.FZ_PEAK_OFFSETS[var]
    for k in range(x.shape[0]):
        i_out[k], t_out[k] = _fuzzy._locate(fz, base, x[k], fz[5 + 2 * var], fz[6 + 2 * var],
                                            int(fz[var]))


@_nb.njit(cache=True)
def _infer_many(fz, vc, dfc, dfdtc, M, B):  # noqa: ANN001, ANN202
    s = np.zeros(_fuzzy.SCRATCH_LEN)
    for i in range(vc.shape[0]):
        M[i], B[i] = _fuzzy.infer(fz, vc[i], dfc[i], dfdtc[i], s)
