"""``mpc``: receding-horizon impedance scheduling on the batched simulator.

Every ``interval`` agent steps, from the present state of each environment, the
scheduler simulates every candidate constant (m_c, b_c) of a grid over the next
``horizon`` agent steps and applies the one whose rollout costs least, the
environment's own cost at the episode's preference lambda (the negative sum of
the rollout's rewards, termination penalty included). Between decisions it holds
its choice. One ``mpc`` therefore serves every preference.

The rollouts know nothing of the future: the operator's velocity command, the
load valve's command and the disturbance are held at their present values (a
constant command has no acceleration). Their sensors are noisy as the rig's are
(its sensor settings, one fresh noise path per decision shared by every candidate):
a compliant impedance turns force-sensor noise into velocity error, and noise-free
rollouts would not see that cost.
They run on the compiled batch kernel: an environment's block is copied into K
rows, one per candidate, and all rows of all environments due for a decision are
stepped together.

Two variants:

- ``mpc`` (deployable) uses only what a rig has: the controller's nominal plant
  model (``configs/actuator.yaml``) in place of the true one, a plant state rebuilt
  from the sensors (measured position and velocity, the filtered pressures, the
  load pressure from the filtered load force, the spool at its last command), the
  controller's own state, zero sensor offsets, and EDOBC's disturbance estimate
  ``d_hat`` as the held disturbance.
- ``mpc_privileged`` copies the true plant state, parameters and sensor offsets,
  and the true present disturbance. It is an upper reference, not deployable, as
  ``oracle_const`` is.

The scheduler reads the environment's internal state, so it is not an
observation-to-action map: the evaluation loop hands it the batch core with
:meth:`MpcScheduler.bind` (``hydro_env.evaluation.episode_metrics_batch`` does so for
any policy with a ``bind`` method). Its ``predict`` has SB3's shape otherwise.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np

from hydro_env import _kernel
from hydro_env._layout import ACCUM, BLOCK, CONTROLLER, ENV, PLANT, STATE, TRACE
from hydro_env.scenario import KIND_SINE, PH, PROFILE_LEN
from hydro_env.yaml_files import config_dir, read_yaml

from .best_fixed import load_best_fixed

_A, _C, _E, _P, _X, _TR = ACCUM.ix, CONTROLLER.ix, ENV.ix, PLANT.ix, STATE.ix, TRACE.ix
_B0, _B1 = BLOCK.start, BLOCK.stop
#: the stored search, chosen on validation (``python -m hydro_env.tools.mpc_runs tune``)
DEFAULT_PATH = "mpc.yaml"
#: the 8 neighbours of a point on a unit grid
_NEIGHBOURS = np.array([(i, j) for i in (-1, 0, 1) for j in (-1, 0, 1) if (i, j) != (0, 0)],
                       dtype=float)
#: a tick count no rollout reaches: rollouts never truncate
_NO_END = 1e18


@dataclass(frozen=True)
class MpcSettings:
    """The receding-horizon search (chosen on ``validation``: ``python -m hydro_env.tools.mpc_runs``).

    Args:
        horizon: agent steps each candidate is simulated for (>= 1).
        interval: agent steps between decisions (>= 1); the choice is held in between.
        grid: candidates per action axis, evenly spaced from ``low`` to 1 (the action
            range's log scale), so ``grid[0] * grid[1]`` candidates (each >= 2).
        low: the candidates' lower corner in action units, each in [-1, 1): the search
            leaves out the most compliant impedances, whose loop turns a force error of a
            few hundred newtons into metres per second of command.
        refine: rounds of local search after the grid: each round tries the 8 neighbours
            of the choice so far at half the previous spacing (clipped to [-1, 1]).
        tie: candidates whose rollouts cost within this fraction of the cheapest tie, and
            a tie goes to the one nearest the stored best constant; a refinement round
            moves only for a gain larger than this fraction (in [0, 1)).
        privileged: copy the true plant and disturbance (``mpc_privileged``) instead of
            rebuilding them from the sensors and the nominal model (``mpc``).
    """

    horizon: int = 20
    interval: int = 5
    grid: tuple[int, int] = (5, 5)
    low: tuple[float, float] = (-1.0, -1.0)
    refine: int = 1
    tie: float = 1e-3
    privileged: bool = False

    def __post_init__(self) -> None:
        for name in ("horizon", "interval"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v < 1:
                raise ValueError(f"MpcSettings.{name} must be a positive integer, got {v!r}")
        if isinstance(self.refine, bool) or not isinstance(self.refine, (int, np.integer)) \
                or self.refine < 0:
            raise ValueError(f"MpcSettings.refine must be a non-negative integer, got "
                             f"{self.refine!r}")
        if isinstance(self.tie, bool) or not isinstance(self.tie, (int, float)) \
                or not 0.0 <= self.tie < 1.0:
            raise ValueError(f"MpcSettings.tie must be a number in [0, 1), got {self.tie!r}")
        lo = self.low
        if (not isinstance(lo, tuple) or len(lo) != 2
                or any(isinstance(v, bool) or not isinstance(v, (int, float)) or not -1 <= v < 1
                       for v in lo)):
            raise ValueError(f"MpcSettings.low must be two numbers in [-1, 1), got {lo!r}")
        g = self.grid
        if (not isinstance(g, tuple) or len(g) != 2
                or any(isinstance(k, bool) or not isinstance(k, (int, np.integer)) or k < 2
                       for k in g)):
            raise ValueError(f"MpcSettings.grid must be two integers >= 2, got {g!r}")

    @property
    def name(self) -> str:
        """``mpc`` or ``mpc_privileged``."""
        return "mpc_privileged" if self.privileged else "mpc"

    def spacing(self) -> np.ndarray:
        """The grid's spacing per action axis."""
        return (1.0 - np.asarray(self.low, dtype=float)) / (np.asarray(self.grid, dtype=float) - 1.0)

    def candidates(self) -> np.ndarray:
        """The candidate actions, shape (grid[0] * grid[1], 2), in [low, 1]."""
        a0, a1 = (np.linspace(lo, 1.0, k) for lo, k in zip(self.low, self.grid, strict=True))
        return np.stack(np.meshgrid(a0, a1, indexing="ij"), axis=-1).reshape(-1, 2)


def _held(value: np.ndarray) -> np.ndarray:
    """Packed constant profiles (sines of zero amplitude) at ``value``, shape (n, PROFILE_LEN)."""
    out = np.zeros((value.shape[0], PROFILE_LEN))
    out[:, PH.kind] = KIND_SINE
    out[:, PH.offset] = value
    return out


def rollout_blocks(S: np.ndarray, trace_last: np.ndarray, *, privileged: bool,
                   nominal_substeps: int) -> np.ndarray:
    """The rollout start of each environment's block ``S`` (n, N_BLOCK): a copy whose
    commands and disturbance are held, whose accumulators are zero and whose episode
    never ends; without ``privileged``, the plant rebuilt from what a rig measures.

    ``trace_last``: each environment's last trace row (its step's last control tick).
    """
    R = S.copy()
    dt = S[:, _B0.g + _kernel.G.dt]
    t = S[:, _B0.c + _C.tick] * dt
    v = np.array([_kernel.profile_eval(S[i, _B0.vel:_B1.vel], t[i])[0] for i in range(len(S))])
    u_l = np.array([_kernel.profile_eval(S[i, _B0.load:_B1.load], t[i])[0] for i in range(len(S))])
    if privileged:
        d = np.array([_kernel.profile_eval(S[i, _B0.dist:_B1.dist], t[i])[0]
                      for i in range(len(S))])
    else:
        d = S[:, _B0.c + _C.d_hat].copy()  # EDOBC's lumped disturbance estimate, N
    R[:, _B0.vel:_B1.vel] = _held(v)
    R[:, _B0.load:_B1.load] = _held(u_l)
    R[:, _B0.dist:_B1.dist] = _held(d)
    R[:, _B0.acc:_B1.acc] = 0.0
    R[:, _B0.e + _E.max_ticks] = _NO_END
    if not privileged:
        mp = S[:, _B0.mp:_B1.mp]
        c = S[:, _B0.c:_B1.c]
        x = R[:, _B0.x:_B1.x]
        R[:, _B0.p:_B1.p] = mp  # the controller's nominal model stands in for the plant
        x[:, _X.x1] = c[:, _C.y_prev]  # the last measured position
        x[:, _X.x2] = trace_last[:, _TR.velocity_measured]
        x[:, _X.P1] = c[:, _C.P1f]
        x[:, _X.P2] = c[:, _C.P2f]
        x[:, _X.PL] = c[:, _C.F_f] / mp[:, _P.A_L] + mp[:, _P.Pt]  # F_L = A_L (PL - Pt)
        x[:, _X.xv] = trace_last[:, _TR.valve]  # the spool at its last command
        x[:, _X.vv] = 0.0
        R[:, _B0.off:_B1.off] = 0.0  # the filtered pressures already carry the offsets
        R[:, _B0.n_sub] = nominal_substeps
    return R


def rollout_costs(start: np.ndarray, candidates: np.ndarray, horizon: int, n_ticks: int,
                  noise: np.ndarray | None = None) -> np.ndarray:
    """The cost of each candidate held over ``horizon`` steps from each start block.

    ``start``: (n, N_BLOCK) rollout starts (:func:`rollout_blocks`); ``candidates``:
    (K, 2) actions for every start, or (n, K, 2) for each its own; ``noise``: standard
    normals of shape (n, horizon * n_ticks, 4), one sensor-noise path per start shared by
    its K candidates (common random numbers: the candidates differ only by what they
    do), or None for ideal sensors. Returns (n, K): the negative sum of the rollouts'
    rewards.
    """
    n = start.shape[0]
    cand = np.broadcast_to(candidates, (n, *candidates.shape[-2:]))
    k = cand.shape[1]
    S = np.repeat(start, k, axis=0)
    rows = n * k
    # the float32 actions the scheduler hands the environment, so a rollout is its future
    act = np.ascontiguousarray(cand.reshape(rows, 2).astype(np.float32), dtype=np.float64)
    if noise is None:
        paths = np.zeros((rows, horizon * n_ticks, 4))
    else:
        if noise.shape != (n, horizon * n_ticks, 4):
            raise ValueError(f"noise must have shape {(n, horizon * n_ticks, 4)}, got {noise.shape}")
        paths = np.repeat(noise, k, axis=0)
    nidx = np.zeros(rows, dtype=np.int64)
    trace = np.zeros((rows, n_ticks, len(TRACE.names)))
    active = np.ones(rows, dtype=bool)
    flag = _B0.res + _kernel.R.flag
    step = (_kernel.env_step_blocks_lanes if rows > _kernel.LANES
            else _kernel.env_step_blocks_lanes_serial)
    for _ in range(horizon):
        step(S, paths, nidx, n_ticks, act, trace, active)
        nidx += n_ticks
        active &= S[:, flag] == 0.0  # a terminated rollout keeps its penalty and stops
        if not active.any():
            break
    return (-S[:, _B0.acc + _A.reward]).reshape(n, k)


class MpcScheduler:
    """Receding-horizon impedance scheduling as a policy (see the module docstring).

    Args:
        settings: the search (:class:`MpcSettings`; default the stored one).
        seed: the seed of the rollouts' sensor noise (drawn again at each :meth:`bind`).

    ``decision_times`` collects the wall time of every decision batch divided by the
    environments it decided for (seconds per decision, one process).
    """

    def __init__(self, settings: MpcSettings | None = None, seed: int = 0) -> None:
        self.settings = settings or MpcSettings()
        self.seed = seed
        self.rng = np.random.default_rng(seed)
        self.candidates = self.settings.candidates()
        self.core: Any = None
        self._action: np.ndarray | None = None
        self.decision_times: list[float] = []

    def __repr__(self) -> str:
        s = self.settings
        return (f"MpcScheduler({s.name}, horizon={s.horizon}, interval={s.interval}, "
                f"grid={s.grid[0]}x{s.grid[1]})")

    def bind(self, core: Any) -> None:
        """Read the environments of ``core`` (a ``hydro_env.batch.BatchCore``) from now on;
        the rollouts' sensor noise starts again from ``seed``."""
        if core.in_loop_table is not None or not core.impedance:
            raise ValueError("mpc schedules the impedance: the environment needs impedance=True "
                             "and no in_loop_table")
        self.core = core
        self.rng = np.random.default_rng(self.seed)
        self._action = np.zeros((core.num_envs, 2), dtype=np.float32)
        self.substeps = int(core.sim.substeps_for(core.model))
        # the first step's action, before any measurement: the stored best constant
        self._first = load_best_fixed(action_range=core.action_map).action
        self._distance = np.linalg.norm(self.candidates - self._first, axis=1)

    @property
    def first_action(self) -> np.ndarray:
        """The action of each episode's step 0, before any measurement (the stored best
        constant); set by :meth:`bind`."""
        return self._first

    def choose(self, costs: np.ndarray) -> np.ndarray:
        """The index of each row's chosen candidate: the cheapest, where several are within
        ``settings.tie`` of the cheapest (inside the band every candidate costs the same) the
        one nearest the stored best constant, the choice a scheduler without foresight keeps."""
        best = costs.min(axis=1, keepdims=True)
        near = costs <= best + self.settings.tie * np.abs(best) + 1e-12
        dist = np.where(near, self._distance[None, :], np.inf)
        return np.argmin(dist, axis=1)

    def search(self, start: np.ndarray, n_ticks: int, grid_costs: bool = False) -> Any:
        """The chosen action of each rollout start: the grid, then ``refine`` local rounds,
        every round on the same sensor-noise path of each start. With ``grid_costs``, the
        pair (actions, the (n, K) rollout costs of the grid's candidates), the teacher data
        of ``hydro_env.agents.teacher``."""
        st = self.settings
        noise = self.rng.standard_normal((start.shape[0], st.horizon * n_ticks, 4))
        costs = rollout_costs(start, self.candidates, st.horizon, n_ticks, noise)
        pick = self.choose(costs)
        best = self.candidates[pick]
        best_cost = costs[np.arange(len(pick)), pick]
        h = st.spacing()
        for _ in range(st.refine):
            h = h / 2.0
            local = np.clip(best[:, None, :] + _NEIGHBOURS[None] * h, self.settings.low, 1.0)
            c = rollout_costs(start, local, st.horizon, n_ticks, noise)
            j = np.argmin(c, axis=1)
            c_j = c[np.arange(len(j)), j]
            better = c_j < best_cost * (1.0 - st.tie)  # move only for a real improvement
            best = np.where(better[:, None], local[np.arange(len(j)), j], best)
            best_cost = np.where(better, c_j, best_cost)
        if grid_costs:
            return best.astype(np.float32), costs
        return best.astype(np.float32)

    def predict(self, observation: np.ndarray, state: Any = None, episode_start: Any = None,
                deterministic: bool = True) -> tuple[np.ndarray, Any]:
        """Actions for the bound core's environments (``observation`` is only checked for
        its batch size: the decision reads the core)."""
        core = self.core
        if core is None or self._action is None:
            raise RuntimeError("MpcScheduler reads the simulator's state: bind(core) first "
                               "(hydro_env.evaluation.episode_metrics_batch does)")
        obs = np.asarray(observation)
        single = obs.ndim == 1 and core.num_envs == 1  # a single environment's observation
        if not single and (obs.ndim != 2 or obs.shape[0] != core.num_envs):
            raise ValueError(f"expected a batch of {core.num_envs} observations, got shape "
                             f"{obs.shape}")
        ticks = core.S[:, _B0.c + _C.tick]
        step_index = np.rint(ticks / core.n_ticks).astype(np.int64)
        ended = (core.RES[:, _kernel.R.flag] != 0) | (core.RES[:, _kernel.R.truncated] != 0)
        # step 0 has no measurement yet: the first decision is at step 1, then every interval
        self._action[step_index == 0] = self._first
        due = ((step_index >= 1) & ((step_index - 1) % self.settings.interval == 0)) & ~ended
        rows = np.flatnonzero(due)
        if rows.size:
            t0 = time.perf_counter()
            start = rollout_blocks(core.S[rows], core.TRACE[rows, -1],
                                   privileged=self.settings.privileged,
                                   nominal_substeps=self.substeps)
            self._action[rows] = self.search(start, core.n_ticks)
            self.decision_times.append((time.perf_counter() - t0) / rows.size)
        return (self._action[0].copy() if single else self._action.copy()), state


def read_settings(path: str | Path | None = None, privileged: bool = False) -> MpcSettings:
    """The stored search of ``configs/mpc.yaml`` (or ``path``), as ``mpc`` or
    ``mpc_privileged``. Its ``settings`` map holds exactly the fields of
    :class:`MpcSettings` but ``privileged``; another key is a ``ValueError`` naming it."""
    path = Path(path) if path is not None else config_dir() / DEFAULT_PATH
    if not path.is_file():
        raise FileNotFoundError(f"{path} not found; run `python -m hydro_env.tools.mpc_runs tune`")
    data = read_yaml(path)
    raw = data.get("settings") if isinstance(data, dict) else None
    if not isinstance(raw, dict):
        raise ValueError(f"{path}: expected a 'settings' map")
    known = {f.name for f in fields(MpcSettings)} - {"privileged"}
    unknown = sorted(set(map(str, raw)) - known)
    if unknown:
        raise ValueError(f"{path}: unknown settings {unknown}; known: {sorted(known)}")
    kw = dict(raw)
    for key in ("grid", "low"):
        if key in kw:
            if not isinstance(kw[key], list):
                raise ValueError(f"{path}: settings.{key} must be a list of two numbers")
            kw[key] = tuple(kw[key])
    try:
        return MpcSettings(**kw, privileged=privileged)
    except ValueError as exc:
        raise ValueError(f"{path}: {exc}") from None


def load_mpc(privileged: bool = False, path: str | Path | None = None) -> MpcScheduler:
    """``mpc`` (or ``mpc_privileged``) with the stored search."""
    return MpcScheduler(read_settings(path, privileged))
