"""The observation kinds of the environment, and the reference of the history features.

Three observation kinds exist (each also with ``+preference``); all are selections from one
superset that the compiled kernel fills at every step (``hydro_env._layout.OBS``):

- ``instant`` (the default of ``HydroImpedance-v2``): 13 entries, all read at the step's
  last 1 ms tick: the fuzzy inputs of Eqs. 22-24, the errors, the band ratio, the
  adjustment, F_Ld, the valve, the previous action, the elapsed fraction of the
  episode, the acceleration command.
- ``history`` (``observation="history"``): the instant entries without the elapsed
  fraction (a cue tied to one episode length), plus six entries that carry the
  episode's recent past, so that a scheduler can tell a lasting overload from a passing
  one and a heavy load from a disturbance:

  | entry | meaning | bounds |
  |---|---|---|
  | ``band_ratio_lp`` | the measured band ratio (F_L - F_Ld)/max(delta, 770 N), tau = 0.5 s | [-10, 10] |
  | ``band_excess_lp`` | its excess beyond the band, max(\\|band\\| - 1, 0), tau = 2 s | [0, 9] |
  | ``velocity_error_lp`` | the measured velocity error (xd_dot - x2_meas)/v_ref, tau = 0.5 s | [-10, 10] |
  | ``adjustment_lp`` | the adjustment ebar/v_ref, tau = 0.5 s | [-10, 10] |
  | ``force_rate`` | the signed rate of the measured load force / 1e5 N/s (Eq. 23's, signed) | [-1, 1] |
  | ``disturbance_estimate`` | EDOBC's lumped-disturbance estimate (Eq. 32) / dF_Lmax | [-1, 1] |

  With the shipped PPO recipe this observation trained *worse* than the instant one
  (docs/benchmark.md "Reporting learned schedulers"), so it is an option, not the
  default: a starting point for schedulers that identify the episode online.

- ``controller`` (``observation="controller"``): the instant entries without the elapsed
  fraction, the signed ``force_rate`` and ``disturbance_estimate`` of the history kind, and
  fifteen entries of what the rig's controller holds at the step's last tick: every input
  the ``mpc`` scheduler rebuilds its rollouts from (the measured position and velocity,
  the filtered pressures, the load force, the last spool command, which is ``valve``, the
  controller's own states, EDOBC's ``d_hat`` and the impedance rule's adjustment, which is
  ``adjustment``). Never the true plant state, its parameters or the sensor offsets.
  Scales: v_s = Table 5's v_max (0.05 m/s), Ps = 21 MPa and the stroke of the controller's
  nominal model, the EDOBC projection sets of ``configs/edobc.yaml``:

  | entry | meaning | scaling | bounds |
  |---|---|---|---|
  | ``position`` | measured position x1 | the nominal stroke [x_min, x_max] onto [-1, 1] | [-1, 1] |
  | ``velocity_measured`` | the filtered velocity estimate x2_measured | / v_s | [-10, 10] |
  | ``pressure_1``, ``pressure_2`` | the low-passed measured chamber pressures | / Ps | [-0.5, 1.5] |
  | ``load_force`` | the low-passed measured load force F_L | / dF_Lmax | [-2, 2] |
  | ``load_command`` | the load valve's command u_l | / 10 V | [-1, 1] |
  | ``observer_velocity`` | EDOBC's observer state x2p_hat (Eq. 27) | / v_s | [-10, 10] |
  | ``b1_estimate``, ``b2_``, ``b3_`` | the estimates (Eqs. 29-31) | projection set onto [-1, 1] | [-1, 1] |
  | ``integral_state`` | the integral of the velocity error (Eq. 35) | / its anti-windup bound | [-1, 1] |
  | ``alpha3`` | the virtual control alpha3 (Eq. 37), a pressure | / Ps (0 before the first tick) | [-2, 2] |
  | ``alpha3_rate`` | its filtered rate | / (10 Ps per s) | [-1, 1] |
  | ``velocity_filter_1``, ``_2`` | the velocity Butterworth filter's two states | / v_s | [-10, 10] |

  Before the first tick the controller has measured nothing: the first observation reads
  the start (its position and velocity, the pressures with their offsets).
  :func:`controller_entries` is the plain reference of the compiled
  ``hydro_env._kernel.fill_controller_obs``.

Every low-pass is first order, updated at every 1 ms control tick from what the
controller measures (never the true plant state), y += (1 - a)*(x - y) with
a = exp(-dt/tau), and starts settled on the first observation's inputs. A rig computes
the same four filters beside its controller. :func:`history_features` is the plain
reference the compiled kernel (``hydro_env._kernel.update_features``) is held to; the
kernel runs the filters only for the ``history`` kind.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from ._layout import OBS

#: Time constant of the fast history filters (band ratio, velocity error, adjustment), s.
TAU_FAST = 0.5
#: Time constant of the slow history filter (the excess beyond the band), s.
TAU_SLOW = 2.0
#: Entries the history kind adds to the instant ones.
HISTORY_ENTRIES = ("band_ratio_lp", "band_excess_lp", "velocity_error_lp", "adjustment_lp",
                   "force_rate", "disturbance_estimate")

#: Bounds of each superset entry.
_BOUNDS = {"V_c": (0, 1), "dF_c": (-1, 1), "abs_dF_c_dt": (0, 1), "velocity_error": (-10, 10),
           "adjusted_error": (-10, 10), "band_ratio": (-10, 10), "adjustment": (-10, 10),
           "nominal_force": (0, 1), "valve": (-1, 1), "prev_action_M": (-1, 1),
           "prev_action_B": (-1, 1), "time": (0, 1), "acceleration_command": (-1, 1),
           "band_ratio_lp": (-10, 10), "band_excess_lp": (0, 9),
           "velocity_error_lp": (-10, 10), "adjustment_lp": (-10, 10), "force_rate": (-1, 1),
           "disturbance_estimate": (-1, 1), "preference": (0, 1),
           "position": (-1, 1), "velocity_measured": (-10, 10), "pressure_1": (-0.5, 1.5),
           "pressure_2": (-0.5, 1.5), "load_force": (-2, 2), "load_command": (-1, 1),
           "observer_velocity": (-10, 10), "b1_estimate": (-1, 1), "b2_estimate": (-1, 1),
           "b3_estimate": (-1, 1), "integral_state": (-1, 1), "alpha3": (-2, 2),
           "alpha3_rate": (-1, 1), "velocity_filter_1": (-10, 10),
           "velocity_filter_2": (-10, 10)}
assert set(_BOUNDS) == set(OBS.names)

#: Entries the controller kind adds to the instant ones (without the elapsed fraction): the
#: signed force rate and EDOBC's disturbance estimate of the history kind, then what the rig's
#: controller holds (:func:`controller_entries`)
CONTROLLER_ENTRIES = ("position", "velocity_measured", "pressure_1", "pressure_2", "load_force",
                      "load_command", "observer_velocity", "b1_estimate", "b2_estimate",
                      "b3_estimate", "integral_state", "alpha3", "alpha3_rate",
                      "velocity_filter_1", "velocity_filter_2")

_INSTANT = OBS.names[:OBS.names.index("acceleration_command") + 1]
#: The slots of each observation kind, in order.
_HISTORY = tuple(n for n in _INSTANT if n != "time") + HISTORY_ENTRIES
_CONTROLLER = (tuple(n for n in _INSTANT if n != "time") + ("force_rate", "disturbance_estimate")
               + CONTROLLER_ENTRIES)
OBSERVATIONS: dict[str, tuple[str, ...]] = {
    "instant": _INSTANT,
    "history": _HISTORY,
    # the conditioned kinds: the same, then the episode's preference lambda in [0, 1]
    # (EnvConfig.preference; "random" draws it per episode)
    "instant+preference": _INSTANT + ("preference",),
    "history+preference": _HISTORY + ("preference",),
    "controller": _CONTROLLER,
    "controller+preference": _CONTROLLER + ("preference",),
}


def is_conditioned(env_kwargs: Mapping[str, Any]) -> bool:
    """Whether a policy's environment arguments show it the preference (a ``"+preference"``
    observation kind; the default kind, ``instant``, does not)."""
    return str(env_kwargs.get("observation", "instant")).endswith("+preference")


def check_observation(kind: object) -> str:
    """``kind`` if it names an observation kind, else ``ValueError`` listing them."""
    if not isinstance(kind, str) or kind not in OBSERVATIONS:
        raise ValueError(f"observation must be one of {list(OBSERVATIONS)}, got {kind!r}")
    return kind


def obs_index(kind: str) -> np.ndarray:
    """Indices of an observation kind's entries in the kernel's superset."""
    return np.array([OBS.names.index(n) for n in OBSERVATIONS[check_observation(kind)]],
                    dtype=np.intp)


def obs_names(kind: str) -> tuple[str, ...]:
    """The entry names of an observation kind, in index order."""
    return OBSERVATIONS[check_observation(kind)]


def obs_bounds(kind: str) -> tuple[np.ndarray, np.ndarray]:
    """Lower and upper bounds of an observation kind's entries (float32)."""
    lo, hi = zip(*(_BOUNDS[n] for n in OBSERVATIONS[check_observation(kind)]), strict=True)
    return np.array(lo, dtype=np.float32), np.array(hi, dtype=np.float32)


def pole(tau: float, dt: float) -> float:
    """a = exp(-dt/tau) of a first-order low-pass sampled every ``dt``."""
    return math.exp(-dt / tau)


def _clip(x: np.ndarray | float, lo: float, hi: float) -> np.ndarray:
    return np.minimum(np.maximum(x, lo), hi)


def feature_inputs(traces: Mapping[str, np.ndarray], v_ref: float, delta_frac: float,
                   delta_floor: float) -> dict[str, np.ndarray]:
    """The four filters' inputs at every tick of ``traces`` (the ``*_measured`` channels)."""
    f_ld = np.asarray(traces["load_force_nominal"])
    delta = np.maximum(delta_frac * np.abs(f_ld), delta_floor)
    band = _clip((np.asarray(traces["load_force_measured"]) - f_ld) / delta, -10.0, 10.0)
    return {"band_ratio_lp": band, "band_excess_lp": np.maximum(np.abs(band) - 1.0, 0.0),
            "velocity_error_lp": _clip((np.asarray(traces["velocity_command"])
                               - np.asarray(traces["velocity_measured"])) / v_ref, -10.0, 10.0),
            "adjustment_lp": _clip(np.asarray(traces["velocity_adjustment"]) / v_ref, -10.0, 10.0)}


def history_features(start: Mapping[str, float], traces: Mapping[str, np.ndarray],
                     v_ref: float, delta_frac: float, delta_floor: float, dt: float
                     ) -> dict[str, np.ndarray]:
    """The four filtered features after every tick of ``traces`` (the reference).

    Args:
        start: the filters' values at the first observation (``band_ratio_lp``, ``band_excess_lp``,
            ``velocity_error_lp``, ``adjustment_lp``): :func:`feature_inputs` of the reset's row, where
            they start settled.
        traces: 1 kHz traces of the episode (``hydro_env.run_scenario`` channels).
        v_ref, delta_frac, delta_floor: the episode's scales (docs/env.md).
        dt: the control period, s.

    Returns:
        ``band_ratio_lp``, ``band_excess_lp``, ``velocity_error_lp``, ``adjustment_lp``: one value per tick.
    """
    xs = feature_inputs(traces, v_ref, delta_frac, delta_floor)
    out = {}
    for name, x in xs.items():
        a = pole(TAU_SLOW if name == "band_excess_lp" else TAU_FAST, dt)
        y = float(start[name])
        ys = np.empty(x.size)
        for k, v in enumerate(x):
            y += (1.0 - a) * (float(v) - y)
            ys[k] = y
        out[name] = ys
    return out


def _unit(v: float, lo: float, hi: float) -> float:
    """``v`` of [lo, hi] mapped onto [-1, 1], clipped (0 for an empty interval)."""
    return float(_clip(2.0 * (v - lo) / (hi - lo) - 1.0, -1.0, 1.0)) if hi > lo else 0.0


def controller_entries(measured: Mapping[str, float], state: Mapping[str, float],
                       model: Any, gains: Any, v_max: float, dF_Lmax: float, u_max: float
                       ) -> dict[str, float]:
    """The controller kinds' entries of one step (the reference of the compiled
    ``hydro_env._kernel.fill_controller_obs``).

    Args:
        measured: ``x1`` (m) and ``x2`` (m/s), the measured position and velocity; ``P1``,
            ``P2`` (Pa), the filtered chamber pressures; ``F_L`` (N), the filtered load force;
            ``u_l`` (V), the load valve's command.
        state: the controller's state by name (``hydro_env._layout.CONTROLLER``).
        model: the controller's nominal plant (``ActuatorParams``, with ``x_min``, ``x_max``).
        gains: the EDOBC gains (``EdobcParams``: the projection sets and the integral's bound).
        v_max: the velocity scale, m/s (Table 5's 0.05); dF_Lmax: the force scale, N
            (Table 5's 76970); u_max: the valve command's bound, V.

    Returns:
        Every name of :data:`CONTROLLER_ENTRIES`, scaled and clipped to its bounds.
    """
    def clip(name: str, v: float) -> float:
        lo, hi = _BOUNDS[name]
        return float(_clip(v, lo, hi))

    a3 = float(state["alpha3_prev"])
    return {
        "position": _unit(measured["x1"], model.x_min, model.x_max),
        "velocity_measured": clip("velocity_measured", measured["x2"] / v_max),
        "pressure_1": clip("pressure_1", measured["P1"] / model.Ps),
        "pressure_2": clip("pressure_2", measured["P2"] / model.Ps),
        "load_force": clip("load_force", measured["F_L"] / dF_Lmax),
        "load_command": clip("load_command", measured["u_l"] / u_max),
        "observer_velocity": clip("observer_velocity", state["x2p_hat"] / v_max),
        "b1_estimate": _unit(state["b1_hat"], *gains.b1_bounds),
        "b2_estimate": _unit(state["b2_hat"], *gains.b2_bounds),
        "b3_estimate": _unit(state["b3_hat"], *gains.b3_bounds),
        "integral_state": clip("integral_state", state["integral"] / gains.integral_limit),
        "alpha3": 0.0 if math.isnan(a3) else clip("alpha3", a3 / model.Ps),
        "alpha3_rate": clip("alpha3_rate", state["alpha3_dot"] / (10.0 * model.Ps)),
        "velocity_filter_1": clip("velocity_filter_1", state["z1"] / v_max),
        "velocity_filter_2": clip("velocity_filter_2", state["z2"] / v_max),
    }
