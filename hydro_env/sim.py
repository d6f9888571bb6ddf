"""Public simulation API: :func:`simulate_open_loop` and :func:`run_scenario`."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from . import _kernel
from ._layout import FLAG_NONPHYSICAL, FLAG_STOP, TRACE_NAMES
from .action import ActionMap
from .config import EnvConfig
from .episode import CHUNK_SUBSTEPS, Episode, Schedule, make_episode, pack_plant, run_fast
from .metrics import RewardWeights, episode_metrics, reference_velocity
from .params import ActuatorParams, ImpedanceParams, SimParams, is_finite_number
from .plant import N_STATE, equilibrium, load_force
from .scenario import Scenario

#: Keys of ``run_scenario(...).traces`` that are true plant values (the inputs of the episode metrics).
TRACE_KEYS = ("t", "velocity_command", "velocity_adjusted", "velocity", "load_force",
              "load_force_nominal", "valve")


def simulate_open_loop(u_valve: Any, u_load: Any, dt: float = 1e-3,
                       params: ActuatorParams | Mapping[str, Any] | None = None,
                       max_substep: float | None = None) -> dict[str, np.ndarray]:
    """Integrate the plant open loop from static equilibrium, with ideal sensors.

    Args:
        u_valve: drive-valve commands, V; sample i is held for ``dt``.
        u_load: load-valve commands, V (negative; a scalar is broadcast).
        dt: hold time of each input sample, s.
        params: plant parameters, or a dict of overrides of the defaults.
        max_substep: largest RK4 step, s (default: the step the closed loop uses for
            this plant, ``SimParams.substeps_for``; 2.5e-4 s for the defaults).

    Returns:
        numpy arrays ``t`` (s), ``x`` (m), ``v`` (m/s), ``p1``, ``p2`` (Pa) and
        ``force`` (N, the load force), with one entry per input sample plus the
        final state (length ``len(u_valve) + 1``).
    """
    if params is None:
        p = ActuatorParams.default()
    elif isinstance(params, ActuatorParams):
        p = params
    else:
        p = ActuatorParams.default().replace(**dict(params))
    u = np.asarray(u_valve, dtype=float).ravel()
    ul = np.broadcast_to(np.asarray(u_load, dtype=float), u.shape).astype(float)
    if u.size == 0:
        raise ValueError("u_valve is empty")
    if not (np.all(np.isfinite(u)) and np.all(np.isfinite(ul))):
        raise ValueError("u_valve and u_load must be finite")
    if not (is_finite_number(dt) and dt > 0.0):
        raise ValueError(f"dt must be a positive number of seconds, got {dt}")
    if max_substep is None:
        sim = SimParams.default()
        max_substep = sim.dt_control / sim.substeps_for(p)
    h_max = max_substep
    if not (is_finite_number(h_max) and h_max > 0.0):
        raise ValueError(f"max_substep must be a positive number of seconds, got {h_max!r}")
    if dt / h_max > 1e6:
        raise ValueError(f"dt/max_substep = {dt / h_max:.3g} substeps per sample; the limit is 1e6")
    n_sub = max(1, int(math.ceil(dt / h_max - 1e-9)))
    out = np.zeros((u.size + 1, N_STATE))
    x, pp = equilibrium(p), pack_plant(p)
    step = max(1, CHUNK_SUBSTEPS // n_sub)  # compiled calls of about 10 ms: Ctrl-C works
    for i0 in range(0, u.size, step):
        i1 = min(u.size, i0 + step)
        _kernel.open_loop(x, u[i0:i1], ul[i0:i1], dt / n_sub, n_sub, pp, out[i0:i1 + 1])
    return {"t": dt * np.arange(u.size + 1), "x": out[:, 0], "v": out[:, 1], "p1": out[:, 2],
            "p2": out[:, 3], "force": load_force(out[:, 4], p), "p_load": out[:, 4]}


@dataclass
class ScenarioResult:
    """Result of :func:`run_scenario`.

    Attributes:
        traces: 1 kHz arrays; the keys of :data:`TRACE_KEYS` are true plant values,
            measured signals are under ``*_measured`` keys, plus ``position``,
            ``p1``, ``p2``, ``p_load``, ``velocity_adjustment`` and ``load_command``.
        metrics: the metrics of the whole episode.
        hit_end_stop: True if the piston touched an end stop.
        episode: the :class:`~hydro_env.episode.Episode` that was run.
    """

    traces: dict[str, np.ndarray]
    metrics: dict[str, float]
    hit_end_stop: bool
    episode: Episode

    def metrics_after(self, t_start: float) -> dict[str, float]:
        """Episode metrics over ``t >= t_start`` (e.g. after the start-up transient)."""
        ep = self.episode
        return episode_metrics(self.traces, ep.impedance.delta_frac, self.v_ref, t_start=t_start)

    @property
    def v_ref(self) -> float:
        """Reference velocity of the cost, m/s."""
        return reference_velocity(self.episode.scenario.velocity_nominal, RewardWeights())


def _schedule_or_default(schedule: Schedule | None, imp: ImpedanceParams) -> Schedule:
    if schedule is None:
        return (imp.m_c_default, imp.b_c_default)
    if callable(schedule) or hasattr(schedule, "in_loop_table"):
        return schedule
    try:
        m_c, b_c = schedule
    except (TypeError, ValueError):
        raise ValueError("schedule must be None, a pair (m_c, b_c), a callable "
                         "(t, signals) -> (m_c, b_c), or an in-loop table (in_loop_table())") from None
    return (float(m_c), float(b_c))


def run_scenario(scenario: str | Path | Scenario, schedule: Schedule | None = None,
                 impedance: bool = True, sensor_noise: bool | None = True, seed: int | None = 0,
                 plant_overrides: Mapping[str, Any] | None = None,
                 action_range: str | ActionMap = EnvConfig.action_range) -> ScenarioResult:
    """Run one scenario closed loop (EDOBC + impedance rule) on the compiled kernel.

    Args:
        scenario: built-in name (see :func:`hydro_env.builtin_scenarios`) or YAML path.
        schedule: constant ``(m_c, b_c)``; or a callable ``(t, signals) -> (m_c, b_c)``
            asked before every 1 ms tick with the previous tick's signals (the keys
            of ``traces``); or an in-loop table (an object with ``in_loop_table()``, e.g.
            ``hydro_env.baselines.FuzzyScheduler()``) that decides at every tick, from that
            tick's measurements, inside the compiled loop; ``None`` uses the constant default of
            ``configs/impedance.yaml`` (m_c = 550 N*s^2/m, b_c = 2.4e6 N*s/m, i.e. M = B = 0.5).
        impedance: False runs plain EDOBC (the command is never bent).
        sensor_noise: False gives ideal sensors; None uses the scenario's
            ``sensors.noise`` (itself defaulting to noise on).
        seed: seed of the sensor offsets and noise.
        plant_overrides: ``ActuatorParams`` overrides of the true plant (the controller keeps
            its nominal model).
        action_range: the action range in which a callable schedule's decisions are
            scored for the cost's action-change term, as the env would (``"wide"``).

    Raises:
        ValueError: on an unknown scenario, a bad override, or a non-positive
            or non-finite (m_c, b_c).
    """
    if not isinstance(impedance, (bool, np.bool_)):
        raise TypeError(f"impedance must be True or False, got {impedance!r}")
    ep = make_episode(scenario, sensor_noise=sensor_noise, seed=seed,
                      plant_overrides=plant_overrides)
    sched = _schedule_or_default(schedule, ep.impedance)
    imp = ep.impedance
    decisions: list[tuple[float, float]] = []
    if callable(sched):
        user = sched

        def sched(t: float, signals: Mapping[str, float]) -> tuple[float, float]:
            decisions.append(user(t, signals))
            return decisions[-1]

    trace, flag = run_fast(ep, sched, impedance=impedance)
    if flag == FLAG_NONPHYSICAL:
        raise FloatingPointError(f"scenario {ep.scenario.name}: the simulation became "
                                 "non-finite (please report this as a bug)")
    traces = {name: trace[:, i].copy() for i, name in enumerate(TRACE_NAMES)}
    v_ref = reference_velocity(ep.scenario.velocity_nominal, RewardWeights())
    da2: np.ndarray | float = 0.0
    if decisions:
        amap = ActionMap.named(action_range, imp)
        m_c, b_c = np.array(decisions[: trace.shape[0]], dtype=float).T
        a = amap.actions_of(m_c, b_c).astype(float)  # clipped to [-1, 1]^2, as the env clips
        da2 = np.concatenate([[0.0], np.sum(np.diff(a, axis=0) ** 2, axis=1)])
    metrics = episode_metrics(traces, imp.delta_frac, v_ref, action_change_sq=da2)
    return ScenarioResult(traces=traces, metrics=metrics, hit_end_stop=flag == FLAG_STOP,
                          episode=ep)
