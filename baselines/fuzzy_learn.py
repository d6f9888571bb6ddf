"""Learned Mamdani tables: ``fuzzy_tuned`` (CMA-ES on closed-loop cost) and ``fuzzy_distilled``.

Both keep the paper's scheduler as it is (paper §3): the same three inputs
(Eqs. 22-24), 7 x 7 rule tables M(|dF_c/dt|, V_c) and B(dF_c, V_c), min/max
Mamdani inference and centroid defuzzification, so the result is a fuzzy YAML
that :class:`~hydro_env.baselines.FuzzyScheduler` runs in Python and in the compiled
1 kHz loop. What is learned:

- the rule consequents, as positions on a fine scale: M and B each have
  ``N_OUT_LEVELS`` = 61 evenly spaced sets (1/60 of the output range apart, a
  tenth of a decade of b_c in the wide range), and every rule picks the set
  nearest to its continuous position. Evenly spaced sets keep each interior set
  symmetric, so a rule firing alone gives exactly its set's value;
- the input set breakpoints (peaks), free but ordered;
- the input scalings dF_Lmax and |dF/dt|_max (Eqs. 23-24), and the output ranges
  of m_c and b_c inside the wide action range, with a logarithmic output map.

A table is a point ``x`` of the unit cube (:class:`TableCoder`); CMA-ES (the
``cma`` package) searches that cube. ``tune`` minimizes the mean closed-loop
cost on ``train`` draws of the baselines' tuning seeds and selects, among the
search's mean points seen every few generations, the best one on the
``validation`` suite; ``test`` is never touched. ``distill`` fits a table to a
learned scheduler's actions on the states it visits (plus, DAgger-style, the
states the table itself visits), without any closed-loop cost in the fit.
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env.action import ActionMap
from hydro_env.benchmark.protocol import PAPER_LOAD_FIGS, TUNING_SEEDS, VALIDATION_SEEDS, validation_suite
from hydro_env.params import ImpedanceParams, is_finite_number
from hydro_env.policy import Policy

from .fuzzy import FuzzyConfig, FuzzyScaling, FuzzyScheduler, load_fuzzy_config

#: Input sets per variable and rules per table, as in the paper's Tables 1 and 2.
N_SETS = 7
N_RULES = N_SETS * N_SETS
#: log10 bounds of the learned input scalings (N and N/s); |dF/dt|_max stays within the
#: observation's own clip (Table 5's 1e5 N/s), so that a table reads it unclipped.
LOG_DF_LMAX = (2.5, 5.0)
LOG_DFDT_MAX = (3.0, 5.0)
#: Evenly spaced output sets of M and B (the rules' consequents are chosen among them).
N_OUT_LEVELS = 61
#: The smallest output range a table may shrink to, decades.
MIN_DECADES = 0.1
#: Gaps between neighbouring input peaks, as a share of the universe before normalization.
MIN_GAP = 0.05
#: TableCoder coordinates of the input partition (peak gaps and the two scalings) and of
#: the output-range trims.
PARTITION = slice(2 * N_RULES, 2 * N_RULES + 3 * (N_SETS - 1) + 2)
TRIMS = slice(PARTITION.stop, PARTITION.stop + 4)


@functools.lru_cache(maxsize=1)
def _paper_config() -> FuzzyConfig:
    """The paper's table: the set labels and universes every learned table keeps."""
    return load_fuzzy_config()


@dataclass(frozen=True)
class TableCoder:
    """A learnable 7 x 7 Mamdani table as a point of the unit cube, and back.

    Coordinates (all in [0, 1]):

    | slice | meaning |
    |---|---|
    | 0:49 | M consequents (rows abs_dF_c_dt, columns V_c): the nearest of N_OUT_LEVELS sets |
    | 49:98 | B consequents (rows dF_c, columns V_c): the same for B |
    | 98:116 | six peak gaps per input (V_c, dF_c, abs_dF_c_dt), MIN_GAP + x each |
    | 116 | log10 dF_Lmax in LOG_DF_LMAX |
    | 117 | log10 abs(dF/dt)_max in LOG_DFDT_MAX |
    | 118:122 | trims of the m_c and b_c ranges (low, high): up to half the decades off each end |

    The V_c scaling stays the paper's (Table 5).
    """

    impedance: ImpedanceParams

    @property
    def size(self) -> int:
        """Number of coordinates."""
        return 2 * N_RULES + 3 * (N_SETS - 1) + 2 + 4

    def wide(self) -> tuple[tuple[float, float], tuple[float, float]]:
        """The wide action range (m_c, b_c) that output ranges must stay in."""
        amap = ActionMap.named("wide", self.impedance)
        return amap.m_c, amap.b_c

    def decode(self, point: Sequence[float] | np.ndarray, source: str = "fuzzy_learn"
               ) -> FuzzyConfig:
        """The table of ``point`` (clipped to the unit cube)."""
        x = np.clip(np.asarray(point, dtype=float), 0.0, 1.0)
        if x.shape != (self.size,):
            raise ValueError(f"expected {self.size} coordinates, got shape {x.shape}")
        paper = _paper_config()
        imp = self.impedance
        i = 2 * N_RULES
        peaks: dict[str, tuple[float, ...]] = {}
        for name in ("V_c", "dF_c", "abs_dF_c_dt"):
            gaps = MIN_GAP + x[i:i + N_SETS - 1]
            p = np.concatenate([[0.0], np.cumsum(gaps) / gaps.sum()])
            p[-1] = 1.0
            peaks[name] = tuple(float(v) for v in p)
            i += N_SETS - 1
        df_lmax = 10 ** (LOG_DF_LMAX[0] + x[i] * (LOG_DF_LMAX[1] - LOG_DF_LMAX[0]))
        dfdt_max = 10 ** (LOG_DFDT_MAX[0] + x[i + 1] * (LOG_DFDT_MAX[1] - LOG_DFDT_MAX[0]))
        ranges = []
        for (lo, hi), (t_lo, t_hi) in zip(self.wide(), (x[i + 2:i + 4], x[i + 4:i + 6]), strict=True):
            d_lo, d_hi = np.log10(lo), np.log10(hi)
            half = 0.5 * (d_hi - d_lo - MIN_DECADES)
            ranges.append((float(10 ** (d_lo + t_lo * half)), float(10 ** (d_hi - t_hi * half))))
        scaling = FuzzyScaling((imp.v_min, imp.v_max), (imp.dFdt_min, float(dfdt_max)),
                               float(df_lmax), ranges[0], ranges[1], "log")
        sets = {k: tuple(v) for k, v in paper.sets.items()}
        tables = {}
        for k, out in enumerate(("M", "B")):
            sets[out] = tuple(f"{out}{j:02d}" for j in range(N_OUT_LEVELS))
            pos = x[k * N_RULES:(k + 1) * N_RULES]
            idx = np.rint(pos * (N_OUT_LEVELS - 1)).astype(np.int64)
            tables[out] = idx.reshape(N_SETS, N_SETS)
        return FuzzyConfig(sets=sets, universes=dict(paper.universes), table_M=tables["M"],
                           table_B=tables["B"], reference_points=1201, source=source,
                           peaks=peaks, scaling=scaling)

    def encode_impedances(self, m_c: np.ndarray, b_c: np.ndarray, df_lmax: float,
                          dfdt_max: float | None = None) -> np.ndarray:
        """A point whose tables give these (7 x 7) m_c and b_c consequents, evenly spaced
        input peaks and the full wide output ranges; the start of a search."""
        (m_lo, m_hi), (b_lo, b_hi) = self.wide()
        x = np.zeros(self.size)
        x[:N_RULES] = (np.log10(np.ravel(m_c)) - np.log10(m_lo)) / np.log10(m_hi / m_lo)
        x[N_RULES:2 * N_RULES] = (np.log10(np.ravel(b_c)) - np.log10(b_lo)) / np.log10(b_hi / b_lo)
        i = 2 * N_RULES
        x[i:i + 3 * (N_SETS - 1)] = 0.5  # equal gaps
        i += 3 * (N_SETS - 1)
        x[i] = (np.log10(df_lmax) - LOG_DF_LMAX[0]) / (LOG_DF_LMAX[1] - LOG_DF_LMAX[0])
        rate = dfdt_max if dfdt_max is not None else self.impedance.dFdt_max
        x[i + 1] = (np.log10(rate) - LOG_DFDT_MAX[0]) / (LOG_DFDT_MAX[1] - LOG_DFDT_MAX[0])
        x[i + 2:i + 6] = 0.0
        return np.clip(x, 0.0, 1.0)


def switching_start(coder: TableCoder, m_c: float, b_over: float, b_under: float,
                    df_lmax: float = 5e3) -> np.ndarray:
    """The two-constant overload/underload rule as a table: the default start of ``tune``.

    B rows NB-NS (F_L < F_Ld) take ``b_under``, PS-PB take ``b_over``, ZO their
    geometric mean; M is ``m_c`` everywhere.
    """
    rows = np.array([b_under] * 3 + [np.sqrt(b_over * b_under)] + [b_over] * 3)
    b = np.repeat(rows[:, None], N_SETS, axis=1)
    return coder.encode_impedances(np.full((N_SETS, N_SETS), m_c), b, df_lmax)


# --------------------------------------------------------------------------- evaluation


def table_cost(x: np.ndarray, seeds: Sequence[int], impedance: ImpedanceParams | None = None,
               paper: Sequence[str] = (), preference: float | None = None) -> float:
    """Mean closed-loop cost of the table at ``x`` over ``train`` draws and paper scenarios:
    the environment's own cost, or with ``preference`` the cost at that lambda
    (:func:`hydro_env.metrics.cost_at`, from the same episodes)."""
    from hydro_env.evaluation import suite_metrics
    from hydro_env.metrics import cost_at

    coder = TableCoder(impedance or ImpedanceParams.default())
    policy = FuzzyScheduler(coder.decode(x), impedance=coder.impedance)
    rows = suite_metrics(policy, validation_suite(seeds, paper))
    return float(np.mean([m["total_cost"] if preference is None else cost_at(m, preference)
                          for m in rows]))


def validation_cost(x: np.ndarray, seeds: Sequence[int] = VALIDATION_SEEDS,
                    paper: Sequence[str] = PAPER_LOAD_FIGS, preference: float | None = None) -> float:
    """Cost of the table at ``x`` on the ``validation`` suite (model selection only)."""
    return table_cost(x, seeds, paper=paper, preference=preference)


def _train_cost(args: tuple[np.ndarray, tuple[int, ...], float | None]) -> float:
    return table_cost(args[0], args[1], preference=args[2])


class Evaluator:
    """Train costs of many points in parallel, on an executor (local processes or Ray,
    :mod:`hydro_env.benchmark.executor`) that keeps its workers across generations."""

    def __init__(self, jobs: int = 2, backend: str = "local", address: str | None = None) -> None:
        from hydro_env.benchmark.executor import executor_for

        self.executor = executor_for(backend, jobs, address)

    def __enter__(self) -> Evaluator:
        self.executor.__enter__()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.executor.__exit__(*exc)

    def map(self, points: Sequence[np.ndarray], seeds: Sequence[int],
            preference: float | None = None) -> list[float]:
        """Train cost of every point, in order (at ``preference``, see :func:`table_cost`)."""
        jobs = [(np.asarray(p), tuple(int(s) for s in seeds), preference) for p in points]
        return [float(v) for v in self.executor.map(
            _train_cost, jobs, names=[f"CMA-ES candidate {i}" for i in range(len(jobs))])]


# --------------------------------------------------------------------------- tune


@dataclass
class TuneState:
    """Everything a resumed search needs, as plain data: how the CMA-ES started, each
    generation's costs in the order of its candidates, the history and the best point.

    The checkpoint (:func:`save_state`) is this, as JSON. On resume the CMA-ES is rebuilt
    by replaying the recorded generations (the same seed asks the same candidates, which
    are told the recorded costs), so nothing in the file is ever executed.
    """

    start: dict[str, Any]  # x0 (coded table), sigma0, seed, popsize, train_draws: the search's start
    costs: list[list[float]]  # per generation, the candidates' costs in ask order
    history: list[dict[str, float]]
    best_x: np.ndarray
    best_validation: float
    preference: float | None = None
    es: Any = field(default=None, repr=False, compare=False)  # the live CMA-ES, not saved

    @property
    def generation(self) -> int:
        """Generations done."""
        return len(self.costs)


#: The checkpoint's format tag (its ``format`` field)
CHECKPOINT_FORMAT = "hydro-fuzzy tune checkpoint 3"
#: What a checkpoint's ``start`` records of the search, which a resume must keep
#: (:data:`RESUMED_SETTINGS`: a resume with another value would change the objective)
START_FIELDS = ("x0", "sigma0", "seed", "popsize", "train_draws")
RESUMED_SETTINGS = ("sigma0", "seed", "popsize", "train_draws")
#: A checkpoint larger than this is refused unread (a real one is a few hundred KB)
CHECKPOINT_MAX_BYTES = 16 * 2**20


def _new_es(start: dict[str, Any]) -> Any:
    """The CMA-ES of ``start``, before its first generation (cma samples from numpy's global
    RNG, seeded here)."""
    import cma

    opts = {"seed": int(start["seed"]) + 1, "popsize": int(start["popsize"]),
            "bounds": [0.0, 1.0], "verbose": -9, "CMA_diagonal": False}
    np.random.seed(int(start["seed"]) + 1)  # noqa: NPY002 - cma samples from numpy's global RNG
    return cma.CMAEvolutionStrategy(np.asarray(start["x0"], dtype=float), float(start["sigma0"]),
                                    opts)


def save_state(state: TuneState, path: Path) -> None:
    """Write a checkpoint: :class:`TuneState` as JSON (atomically)."""
    import json

    body = {"format": CHECKPOINT_FORMAT, "start": state.start,
            "costs": [[float(c) for c in g] for g in state.costs],
            "history": [{k: float(v) for k, v in row.items()} for row in state.history],
            "best_x": [float(v) for v in state.best_x],
            "best_validation": float(state.best_validation), "preference": state.preference}
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(json.dumps(body))
    tmp.replace(path)


def _number(value: object, where: str) -> float:
    if not is_finite_number(value):
        raise ValueError(f"{where} must be a finite number, got {str(value)[:40]!r}")
    return float(value)  # type: ignore[arg-type]  # a finite number, checked above


#: The most closed-loop evaluations (generations x popsize) a checkpoint may record: a resume
#: replays every recorded generation (measured: about 13 ms of CPU each at popsize 16),
#: so this bounds the replay to seconds; ``hydro-fuzzy tune`` refuses a longer search
CHECKPOINT_MAX_EVALUATIONS = 8192
#: ``popsize``'s range (``hydro-fuzzy tune --popsize``)
POPSIZE_RANGE = (4, 1024)
#: where a checkpoint's ``best_x`` may lie: the CMA-ES mean (one of the points selected on
#: validation) can leave the unit cube a little, which :meth:`TableCoder.decode` clips; a point
#: a whole unit outside it never came from a search
BEST_X_RANGE = (-1.0, 2.0)
#: ``sigma0``'s range, in unit-cube coordinates (``hydro-fuzzy tune --sigma0``)
SIGMA0_MAX = 0.5


def _numbers(value: object, where: str, length: int, low: float = -np.inf,
             high: float = np.inf) -> list[float]:
    """``length`` finite numbers in [low, high], the list's length checked before its items."""
    if not isinstance(value, list) or len(value) != length:
        got = f"{len(value)} entries" if isinstance(value, list) else type(value).__name__
        raise ValueError(f"{where} must be a list of {length} numbers, got {got}")
    out = [_number(v, where) for v in value]
    bad = [v for v in out if not low <= v <= high]
    if bad:
        raise ValueError(f"{where} must lie in [{low:g}, {high:g}], got {bad[0]!r}")
    return out


def _integer(value: object, where: str, low: int, high: int) -> int:
    number = _number(value, where)
    if number != int(number) or not low <= number <= high:
        raise ValueError(f"{where} must be a whole number in {low}..{high}, got {number!r}")
    return int(number)


def _start(start: object) -> dict[str, Any]:
    """A checkpoint's ``start``, every field checked for type and range (lengths first)."""
    if not isinstance(start, dict) or set(start) != set(START_FIELDS):
        raise ValueError(f"start must hold exactly {', '.join(START_FIELDS)}")
    sigma0 = _number(start["sigma0"], "start.sigma0")
    if not 0.0 < sigma0 <= SIGMA0_MAX:
        raise ValueError(f"start.sigma0 must be in (0, {SIGMA0_MAX}], got {sigma0!r}")
    return {"x0": _numbers(start["x0"], "start.x0", TableCoder(ImpedanceParams.default()).size,
                           0.0, 1.0),
            "sigma0": sigma0, "seed": _integer(start["seed"], "start.seed", 0, 2**31 - 2),
            "popsize": _integer(start["popsize"], "start.popsize", *POPSIZE_RANGE),
            "train_draws": _integer(start["train_draws"], "start.train_draws", 1,
                                    len(TUNING_SEEDS))}


def _state(body: dict[str, Any]) -> TuneState:
    """The fields of a checkpoint's JSON, each checked; the sizes before anything is built."""
    start = _start(body["start"])
    popsize, costs = start["popsize"], body["costs"]
    if not isinstance(costs, list):
        raise ValueError("costs must be a list of generations")
    if len(costs) * popsize > CHECKPOINT_MAX_EVALUATIONS:
        raise ValueError(f"{len(costs)} generations x popsize {popsize} = "
                         f"{len(costs) * popsize} evaluations, more than a checkpoint may "
                         f"record ({CHECKPOINT_MAX_EVALUATIONS}, its replay's bound)")
    costs = [_numbers(g, f"costs[{k}]", popsize, 0.0) for k, g in enumerate(costs)]
    history = body["history"]
    if not isinstance(history, list) or len(history) > len(costs):
        raise ValueError("history must be a list of at most one row per generation")
    if any(not isinstance(row, dict) or len(row) > 8 for row in history):
        raise ValueError("history's rows must be mappings of a few numbers")
    rows = [{str(k): _number(v, "history") for k, v in row.items()} for row in history]
    best_x = np.array(_numbers(body["best_x"], "best_x", len(start["x0"]), *BEST_X_RANGE))
    pref = body["preference"]
    if pref is not None and not 0.0 <= _number(pref, "preference") <= 1.0:
        raise ValueError(f"preference must be in [0, 1], got {pref!r}")
    best = _number(body["best_validation"], "best_validation")
    return TuneState(start, costs, rows, best_x, best,
                     None if pref is None else float(pref))


def load_state(path: Path) -> TuneState:
    """A checkpoint of :func:`tune`, read as data (JSON; nothing in it runs) and checked
    field by field, with its CMA-ES rebuilt by replaying the recorded generations.

    The work is bounded before it is done: the file's size (:data:`CHECKPOINT_MAX_BYTES`)
    before it is read, its nesting before it is expanded, every list's length before its
    items, the table's length and range, ``popsize`` and ``sigma0`` before any array is
    made, and the recorded evaluations (:data:`CHECKPOINT_MAX_EVALUATIONS`) before the
    replay.
    """
    import json

    if path.stat().st_size > CHECKPOINT_MAX_BYTES:
        raise ValueError(f"{path}: {path.stat().st_size} bytes, more than a checkpoint holds "
                         f"({CHECKPOINT_MAX_BYTES})")
    raw = path.read_bytes()
    try:
        body = json.loads(raw)
    except RecursionError:
        raise ValueError(f"{path}: nested deeper than a checkpoint is") from None
    except (ValueError, UnicodeDecodeError):
        body = None
    if not isinstance(body, dict) or body.get("format") != CHECKPOINT_FORMAT:
        raise ValueError(f"{path} is not a hydro-fuzzy tune checkpoint (format "
                         f"{CHECKPOINT_FORMAT!r}; the pickles of earlier versions are not "
                         "read: start again with --overwrite)")
    try:
        state = _state(body)
    except (KeyError, TypeError, AttributeError, ValueError, OverflowError) as exc:
        raise ValueError(f"{path}: not a valid hydro-fuzzy tune checkpoint ({exc})") from None
    es = _new_es(state.start)
    for generation in state.costs:  # the same seed asks the same candidates
        es.tell(es.ask(), generation)
    state.es = es
    return state


def _generation(state: TuneState, ev: Evaluator, seeds: list[int],
                validation: tuple[Sequence[int], Sequence[str]] | None) -> None:
    """One CMA-ES generation of a search, recorded in ``state``: its candidates' costs on
    ``seeds``, and with ``validation``, the selection among the search's mean and its best
    evaluated point (the best on validation is kept)."""
    t0 = time.time()
    es = state.es
    points = es.ask()
    costs = ev.map(points, seeds, state.preference)
    es.tell(points, costs)
    state.costs.append([float(c) for c in costs])
    row = {"generation": state.generation, "best": float(np.min(costs)),
           "median": float(np.median(costs)), "sigma": float(es.sigma), "seconds": time.time() - t0}
    if validation is not None:
        for x in (np.array(es.mean), np.array(es.result.xbest)):
            v = validation_cost(x, *validation, preference=state.preference)
            row["validation"] = min(v, row.get("validation", np.inf))
            if v < state.best_validation:
                state.best_validation, state.best_x = v, x
    state.history.append(row)


@dataclass(frozen=True)
class CmaSettings:
    """What the two CMA-ES searches over tables share (:class:`TuneSettings`,
    :class:`DistillSettings`).

    Args:
        seed: CMA-ES seed; the same seed gives the same table.
        x0: start point; default the switching rule (for ``tune``, that of ``start``) as
            a table.
        validation: the selection (``tune``) or report (``distill``) episodes, (train
            seeds, paper scenarios); the ``validation`` suite unless a test shrinks it.
    """

    seed: int = 0
    x0: np.ndarray | None = None
    validation: tuple[Sequence[int], Sequence[str]] = (VALIDATION_SEEDS, PAPER_LOAD_FIGS)


@dataclass(frozen=True)
class TuneSettings(CmaSettings):
    """What a CMA-ES search over :class:`TableCoder` points does (``hydro-fuzzy tune``'s
    arguments; :func:`tune`), beside :class:`CmaSettings`.

    Args:
        generations: CMA-ES generations (each ``popsize`` closed-loop evaluations).
        popsize: candidates per generation.
        sigma0: initial step size, in unit-cube coordinates.
        train_draws: ``train`` draws per evaluation, the first of the tuning seeds.
        select_every: generations between validation runs of the search's mean point
            and of its best evaluated point; the best of these on validation is kept.
        preference: the lambda whose cost (:func:`hydro_env.metrics.cost_at`) is minimized
            and selected on; default the environment's own cost. A resumed search keeps
            the preference it started with.
        start: a switching rule's YAML (:func:`~.switching.load_switching`); default
            ``configs/switching.yaml``.
        jobs: parallel evaluations.
        backend: ``local`` (a process pool) or ``ray`` (:mod:`hydro_env.benchmark.executor`).
        address: with ``ray``, a running cluster to use (default: Ray starts here).
    """

    generations: int = 60
    popsize: int = 16
    sigma0: float = 0.15
    train_draws: int = 96
    select_every: int = 5
    preference: float | None = None
    start: str | Path | None = None
    jobs: int = 2
    backend: str = "local"
    address: str | None = None


def tune(out: str | Path, settings: TuneSettings | None = None, *, resume: bool = False,
         progress: bool = True, log: Callable[[str], None] = print
         ) -> tuple[FuzzyConfig, TuneState]:
    """CMA-ES over :class:`TableCoder` points; returns the selected table and the final state.

    Args:
        out: checkpoint file (JSON, :func:`save_state`), written after every generation.
        settings: the search (default ``TuneSettings()``).
        resume: continue from ``out`` instead of starting afresh.
        progress: show a progress bar.
        log: where the start and resume lines go.
    """
    from .switching import load_switching

    st = TuneSettings() if settings is None else settings
    generations, train_draws, preference, x0 = st.generations, st.train_draws, st.preference, st.x0
    validation = st.validation
    if train_draws < 1 or train_draws > len(TUNING_SEEDS):
        raise ValueError(f"train_draws must be 1-{len(TUNING_SEEDS)}, got {train_draws}")
    if preference is not None and not 0.0 <= preference <= 1.0:
        raise ValueError(f"preference must be in [0, 1], got {preference}")
    if generations * st.popsize > CHECKPOINT_MAX_EVALUATIONS:  # its checkpoint could not be read
        raise ValueError(f"{generations} generations x popsize {st.popsize} = "
                         f"{generations * st.popsize} evaluations, more than a search records "
                         f"({CHECKPOINT_MAX_EVALUATIONS}: a resume replays them)")
    out = Path(out)
    seeds = list(TUNING_SEEDS)[:train_draws]
    coder = TableCoder(ImpedanceParams.default())
    if resume:
        state = load_state(out)
        started = state.preference
        if started != preference:
            raise ValueError(f"{out} was started with preference {started}, not {preference}: "
                             "resume it with the same preference")
        for name in RESUMED_SETTINGS:
            if state.start[name] != getattr(st, name):
                raise ValueError(f"{out} was started with {name} {state.start[name]}, not "
                                 f"{getattr(st, name)}: a resume keeps the search's settings")
        log(f"resumed {out} at generation {state.generation}")
    else:
        if x0 is None:
            sw = load_switching(st.start)
            x0 = switching_start(coder, sw.m_c, sw.b_over, sw.b_under)
        origin = {"x0": [float(v) for v in np.asarray(x0, dtype=float)],
                  "sigma0": float(st.sigma0), "seed": int(st.seed), "popsize": int(st.popsize),
                  "train_draws": int(train_draws)}
        es = _new_es(origin)
        v0 = validation_cost(es.mean, *validation, preference=preference)
        state = TuneState(origin, [], [], np.array(es.mean), v0, preference, es)
        log(f"start: validation cost {v0:.4f}")
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=generations, initial=state.generation, desc="CMA-ES", unit="gen")
    with Evaluator(st.jobs, st.backend, st.address) as ev:
        while state.generation < generations:
            n = state.generation + 1  # the generation about to run
            select = n % st.select_every == 0 or n == generations
            _generation(state, ev, seeds, validation if select else None)
            save_state(state, out)
            if bar is not None:
                bar.set_postfix(best=f"{state.history[-1]['best']:.3f}", val=f"{state.best_validation:.3f}")
                bar.update(1)
    if bar is not None:
        bar.close()
    return coder.decode(state.best_x, source=str(out)), state


# --------------------------------------------------------------------------- distill


def collect_states(policy: Policy, seeds: Sequence[int], stride: int = 5) -> np.ndarray:
    """Observations that ``policy`` visits on ``train`` draws (every ``stride``-th step), of
    the observation kind (and preference) of its ``env_kwargs``, if it has any: a table
    reads only the first three entries, which are the fuzzy inputs in every kind."""
    from hydro_env.env import HydroImpedanceVectorEnv

    own = getattr(policy, "env_kwargs", None) or {}
    kwargs = {k: own[k] for k in ("observation", "preference") if k in own}
    venv = HydroImpedanceVectorEnv(num_envs=len(seeds), scenario="train", **kwargs)
    obs, _ = venv.reset(seed=[int(s) for s in seeds])
    done = np.zeros(len(seeds), dtype=bool)
    out, step = [], 0
    while not done.all():
        if step % stride == 0:
            out.append(obs[~done].copy())
        actions, _ = policy.predict(obs, deterministic=True)
        obs, _, term, trunc, _ = venv.step(np.asarray(actions, dtype=np.float32))
        done |= term | trunc
        step += 1
    return np.concatenate(out)


def imitation_loss(x: np.ndarray, obs: np.ndarray, target: np.ndarray, coder: TableCoder) -> float:
    """Mean squared action difference of the table at ``x`` against ``target`` (wide range)."""
    table = FuzzyScheduler(coder.decode(x), impedance=coder.impedance)
    act, _ = table.predict(obs)
    return float(np.mean((act - target) ** 2))


def _rule_weights(rows: tuple[np.ndarray, np.ndarray], cols: tuple[np.ndarray, np.ndarray]
                  ) -> np.ndarray:
    """(n, 49) normalized weights of the rules, each the area of its clipped output set.

    A narrow symmetric output set clipped at height h has area proportional to
    h*(2 - h); with the fired sets apart, the centroid is the area-weighted mean
    of their peaks, which makes the consequents a linear least-squares problem.
    """
    (ir, tr), (ic, tc) = rows, cols
    w = np.zeros((ir.size, N_RULES))
    idx = np.arange(ir.size)
    for a, mr in ((0, 1.0 - tr), (1, tr)):
        for b, mc in ((0, 1.0 - tc), (1, tc)):
            h = np.minimum(mr, mc)
            w[idx, (ir + a) * N_SETS + ic + b] = h * (2.0 - h)  # four distinct rules per row
    return w / np.maximum(w.sum(axis=1, keepdims=True), 1e-12)


def fit_consequents(x: np.ndarray, obs: np.ndarray, target: np.ndarray, coder: TableCoder,
                    ridge: float = 1e-3) -> np.ndarray:
    """``x`` with its 2 x 49 consequents set by least squares to ``target``, clipped to [0, 1].

    With the full wide output ranges (no trims) and the log map, an action a of
    the wide range is the output fraction (a + 1)/2, so the fit is in action
    units. A small ridge toward ``x``'s own consequents fixes rules the states
    never fire. Solved by the normal equations (49 x 49).
    """
    x = np.array(x, dtype=float)
    x[TRIMS] = 0.0  # full output ranges
    table = FuzzyScheduler(coder.decode(x), impedance=coder.impedance)
    vc, dfc, dfdtc = table.table_inputs(obs)
    col = table.locate("V_c", vc)
    for k, (name, val) in enumerate((("abs_dF_c_dt", dfdtc), ("dF_c", dfc))):
        w = _rule_weights(table.locate(name, val), col)
        y = (np.asarray(target[:, k], dtype=float) + 1.0) / 2.0
        c0 = x[k * N_RULES:(k + 1) * N_RULES]
        alpha = ridge * obs.shape[0] / N_RULES
        sol = np.linalg.solve(w.T @ w + alpha * np.eye(N_RULES), w.T @ y + alpha * c0)
        x[k * N_RULES:(k + 1) * N_RULES] = np.clip(sol, 0.0, 1.0)
    return x


@dataclass(frozen=True)
class DistillSettings(CmaSettings):
    """What :func:`distill` does (``hydro-fuzzy distill``'s arguments), beside
    :class:`CmaSettings`.

    Args:
        rounds: DAgger rounds (round 0 fits the teacher's own states).
        draws: ``train`` draws whose states are collected, the first of the tuning seeds.
        iterations: CMA-ES generations per round.
        popsize: CMA-ES candidates per generation.
        sigma0: the first round's step size, in unit-cube coordinates (halved after).
        stride: every ``stride``-th step's state is collected.
    """

    rounds: int = 3
    draws: int = 64
    iterations: int = 60
    popsize: int = 12
    sigma0: float = 0.2
    stride: int = 5


def distill(teacher: Any, settings: DistillSettings | None = None, *, progress: bool = True,
            log: Callable[[str], None] = print) -> tuple[FuzzyConfig, list[dict[str, float]]]:
    """Fit a table to ``teacher``'s actions, with DAgger aggregation over ``settings.rounds``.

    The fit is nested: CMA-ES searches the input peaks and scalings, and for each
    candidate the 98 consequents follow by least squares, clipped to their range
    (:func:`fit_consequents`); the candidate's loss is then the exact Mamdani
    table's mean squared action difference (:func:`imitation_loss`). Round 0 fits
    the teacher's own visited states; every later round adds the states the
    current table visits, labelled by the teacher, and refits from the last fit.
    Each round keeps the better of its start and its best candidate, so the fit
    never gets worse on the states it has. Closed-loop cost enters only the report
    (``validation``), not the fit.
    """
    import cma

    from .switching import load_switching

    st = DistillSettings() if settings is None else settings
    rounds, iterations, sigma0, seed, stride = st.rounds, st.iterations, st.sigma0, st.seed, st.stride
    coder = TableCoder(ImpedanceParams.default())
    seeds = list(TUNING_SEEDS)[:st.draws]
    obs = collect_states(teacher, seeds, stride)
    target = teacher.predict(obs, deterministic=True)[0]
    x0 = st.x0
    if x0 is None:
        sw = load_switching()
        x0 = switching_start(coder, sw.m_c, sw.b_over, sw.b_under)
    x = np.asarray(x0, dtype=float)
    history = []
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=rounds * iterations, desc="distill", unit="gen")
    for r in range(rounds):
        if r > 0:
            table = FuzzyScheduler(coder.decode(x), impedance=coder.impedance)
            new = collect_states(table, seeds, stride)
            obs = np.concatenate([obs, new])
            target = np.concatenate([target, teacher.predict(new, deterministic=True)[0]])

        def fitted(z: np.ndarray, base: np.ndarray = x, o: np.ndarray = obs,
                   t: np.ndarray = target) -> np.ndarray:
            full = base.copy()
            full[PARTITION] = z
            return fit_consequents(full, o, t, coder)

        best_x = x
        best_loss = imitation_loss(x, obs, target, coder)
        np.random.seed(seed + 1 + r)  # noqa: NPY002 - cma samples from numpy's global RNG
        es = cma.CMAEvolutionStrategy(x[PARTITION], sigma0 if r == 0 else sigma0 / 2,
                                      {"seed": seed + 1 + r, "popsize": st.popsize,
                                       "bounds": [0.0, 1.0], "verbose": -9})
        for _ in range(iterations):
            pts = es.ask()
            full = [fitted(np.asarray(p)) for p in pts]
            losses = [imitation_loss(f, obs, target, coder) for f in full]
            es.tell(pts, losses)
            j = int(np.argmin(losses))
            if losses[j] < best_loss:
                best_loss, best_x = losses[j], full[j]
            if bar is not None:
                bar.update(1)
        x = best_x
        v = validation_cost(x, *st.validation)
        history.append({"round": r, "states": int(obs.shape[0]), "loss": best_loss,
                        "validation": v})
        log(f"round {r}: {obs.shape[0]} states, imitation loss {best_loss:.4f}, "
            f"validation cost {v:.4f}")
    if bar is not None:
        bar.close()
    return coder.decode(x, source="distill"), history
