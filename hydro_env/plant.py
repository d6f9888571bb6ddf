"""Reference plant model: pure functions, readable, slow (docs/model.md).

This is the plain-Python reference that the compiled kernel in
:mod:`hydro_env._kernel` is tested against. The model is written as
``rhs(x, u, u_load, d, p) -> dx`` in the style of python-control's ``nlsys``;
integration (:func:`rk4_step`) and the projection onto the physical set
(:func:`project`) are separate pieces.

State vector ``x`` (length 7)::

    0 x1   piston displacement from the start position, m (x1 in [-s0, L - s0])
    1 x2   piston velocity, m/s
    2 P1   cap-side pressure, Pa (in [Pt, Ps])
    3 P2   rod-side pressure, Pa (in [Pt, Ps])
    4 PL   load-chamber pressure, Pa (in [Pt, PL_max])
    5 xv   spool position in volt-equivalents (only with valve_dynamics)
    6 vv   spool velocity, V/s (only with valve_dynamics)
"""

from __future__ import annotations

import math
from typing import TypeVar

import numpy as np

from . import formulas as _formulas
from .params import ActuatorParams

FloatOrArray = TypeVar("FloatOrArray", float, np.ndarray)

N_STATE = 7


def sroot(dp: float, dp_lin: float) -> float:
    """Signed, regularized square root of a pressure drop, sqrt(Pa).

    ``sign(dp)*sqrt(|dp|)`` outside the laminar band ``|dp| < dp_lin`` and the
    linear ``dp/sqrt(dp_lin)`` inside it: continuous, finite slope at 0, and
    negative (reverse flow) for ``dp < 0`` (docs/model.md).
    """
    if dp >= dp_lin:
        return math.sqrt(dp)
    if dp <= -dp_lin:
        return -math.sqrt(-dp)
    return dp / math.sqrt(dp_lin)


def valve_flows(xv: float, P1: float, P2: float, p: ActuatorParams) -> tuple[float, float]:
    """Drive-valve flows (Q1 into the cap side, Q2 out of the rod side), m^3/s.

    Eq. 14 is the correct form (the text of Eq. 5 is garbled, docs/model.md).
    """
    if xv >= 0.0:
        q1 = p.kqx * xv * sroot(p.Ps - P1, p.dp_lin)  # supply -> cap side
        q2 = p.kqx * xv * sroot(P2 - p.Pt, p.dp_lin)  # rod side -> tank
    else:
        q1 = p.kqx * xv * sroot(P1 - p.Pt, p.dp_lin)  # cap side -> tank (negative)
        q2 = p.kqx * xv * sroot(p.Ps - P2, p.dp_lin)  # supply -> rod side (negative)
    return q1, q2


def load_flow(u_load: float, PL: float, p: ActuatorParams) -> float:
    """Flow out of the load chamber through the load valve of opening |u_l|, m^3/s."""
    return p.kqxL * abs(u_load) * sroot(PL - p.Pt, p.dp_lin)


def load_force(PL: FloatOrArray, p: ActuatorParams) -> FloatOrArray:
    """Load force on the drive, N: F_L = A_L*(PL - Pt), the load piston's other side vented
    to tank. At PL = Pt (a drained chamber, the static start) there is no load force.
    ``PL`` may be an array (a trace)."""
    return _formulas.load_force(p.A_L, PL, p.Pt)


def relief_force(p: ActuatorParams) -> float:
    """The largest load force the chamber can give, N: A_L*(PL_max - Pt) at the relief valve."""
    return p.A_L * (p.PL_max - p.Pt)


def rhs(x: np.ndarray, u: float, u_load: float, d: float, p: ActuatorParams) -> np.ndarray:
    """Time derivative of the plant state.

    Args:
        x: state (length 7, see module docstring).
        u: drive-valve command, V (saturated to ±u_max here).
        u_load: load-valve command, V (negative as in the paper; only |u_load| matters).
        d: lumped disturbance force d(t) of Eq. 1, N.
        p: plant parameters.
    """
    x1, x2, P1, P2, PL, xv, vv = x
    u_sat = min(max(u, -p.u_max), p.u_max)
    if not p.valve_dynamics:
        xv = u_sat
    q1, q2 = valve_flows(xv, P1, P2, p)
    qL = load_flow(u_load, PL, p)
    F_L = load_force(PL, p)

    dx = np.zeros(N_STATE)
    dx[0] = x2  # Eq. 7: position
    dx[1] = (p.A1 * P1 - p.A2 * P2 - p.b1 * x2 - F_L + p.m * p.g
             - p.b3 * math.tanh(p.eta * x2) - d) / p.m  # Eq. 1: Newton
    # Eqs. 2, 3 and the load chamber's continuity (one home: hydro_env.formulas)
    dx[2], dx[3], dx[4] = _formulas.chamber_rates(
        x1, x2, P1, P2, (q1, q2, qL), (p.A1, p.A2, p.A_L, p.V01, p.V02, p.VL0, p.Ct, p.beta_e))
    if p.valve_dynamics:
        wv = 2.0 * math.pi * p.valve_freq
        dx[5] = vv  # spool position
        dx[6] = wv * wv * (u_sat - xv) - 2.0 * p.valve_damping * wv * vv  # 2nd-order spool
    # Ideal relief / anti-cavitation valves: a pressure at its limit cannot move beyond it.
    dx[2] = _hold_limit(P1, dx[2], p.Pt, p.Ps)
    dx[3] = _hold_limit(P2, dx[3], p.Pt, p.Ps)
    dx[4] = _hold_limit(PL, dx[4], p.Pt, p.PL_max)
    return dx


def _hold_limit(value: float, rate: float, lo: float, hi: float) -> float:
    if value >= hi and rate > 0.0:
        return 0.0
    if value <= lo and rate < 0.0:
        return 0.0
    return rate


def project(x: np.ndarray, p: ActuatorParams) -> bool:
    """Project ``x`` in place onto the physical set; return True when at an end stop.

    End stops are plastic (the velocity into the stop is removed), pressures are
    clamped by the relief and anti-cavitation valves, and the spool by its
    mechanical travel.
    """
    at_stop = False
    if x[0] <= p.x_min:
        x[0] = p.x_min
        x[1] = max(x[1], 0.0)
        at_stop = True
    elif x[0] >= p.x_max:
        x[0] = p.x_max
        x[1] = min(x[1], 0.0)
        at_stop = True
    x[2] = min(max(x[2], p.Pt), p.Ps)
    x[3] = min(max(x[3], p.Pt), p.Ps)
    x[4] = min(max(x[4], p.Pt), p.PL_max)
    if p.valve_dynamics and abs(x[5]) >= p.u_max:
        x[5] = math.copysign(p.u_max, x[5])
        x[6] = 0.0
    return at_stop


def rk4_step(x: np.ndarray, u: float, u_load: float, d: float, h: float,
             p: ActuatorParams) -> tuple[np.ndarray, bool]:
    """One classical RK4 step of length ``h`` with inputs held, then :func:`project`."""
    k1 = rhs(x, u, u_load, d, p)
    k2 = rhs(x + 0.5 * h * k1, u, u_load, d, p)
    k3 = rhs(x + 0.5 * h * k2, u, u_load, d, p)
    k4 = rhs(x + h * k3, u, u_load, d, p)
    x_new = x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
    at_stop = project(x_new, p)
    return x_new, at_stop


def stiffest_rate(p: ActuatorParams) -> float:
    """Upper estimate of the plant's largest eigenvalue modulus, 1/s.

    The stiffest mode is a chamber's pressure self-decay through the laminar band
    of an orifice at full opening in the smallest volume (the dead volume, at a
    stroke end): beta_e/V_d * (k*u_max/sqrt(dp_lin) + 2*Ct). The oil columns'
    oscillation (natural frequency sqrt(beta_e*(A1^2 + A2^2 + A_L^2)/(V_d*m)) at its
    stiffest), the spool (when on), the Coulomb-friction slope and viscous damping are
    far slower for the defaults but included: a light mass or a stiff spool can lead.
    ``tests/test_plant.py`` checks the bound against sampled Jacobian spectra.
    """
    orifice = max(p.kqx, p.kqxL) * p.u_max / math.sqrt(p.dp_lin)
    chamber = p.beta_e / p.V_d * (orifice + 2.0 * p.Ct)
    friction = (p.b1 + p.b3 * p.eta) / p.m
    column = math.sqrt(p.beta_e * (p.A1**2 + p.A2**2 + p.A_L**2) / (p.V_d * p.m))
    spool = 2.0 * math.pi * p.valve_freq if p.valve_dynamics else 0.0
    return max(chamber, friction, column, spool)


def equilibrium(p: ActuatorParams) -> np.ndarray:
    """Static equilibrium at x1 = 0, x2 = 0, PL = Pt (docs/model.md).

    Net force zero gives one equation for two pressures. We take the pair that
    a slowly extending drive holds, i.e. the limit u -> 0+ of the steady state:
    A1*x2 = kqx*u*sqrt(Ps - P1) and A2*x2 = kqx*u*sqrt(P2 - Pt) give
    (Ps - P1) = (A1/A2)^2 (P2 - Pt), which with A1*P1 - A2*P2 + m*g = 0 fixes both.
    A positive velocity command then starts without a pressure transient.
    """
    r2 = (p.A1 / p.A2) ** 2
    # A1*(Ps - r2*(P2 - Pt)) - A2*P2 + m*g = 0
    P2 = (p.A1 * p.Ps + p.A1 * r2 * p.Pt + p.m * p.g) / (p.A1 * r2 + p.A2)
    P1 = p.Ps - r2 * (P2 - p.Pt)
    if not (p.Pt <= P2 <= p.Ps and p.Pt <= P1 <= p.Ps):
        raise ValueError("no static equilibrium within [Pt, Ps] for these parameters "
                         f"(P1 = {P1:.4g} Pa, P2 = {P2:.4g} Pa)")
    x = np.zeros(N_STATE)
    x[2] = P1
    x[3] = P2
    x[4] = p.Pt
    return x


def sroot_inverse(q: float, dp_lin: float) -> float:
    """The pressure drop whose :func:`sroot` is ``q``, Pa (the exact inverse)."""
    if abs(q) * math.sqrt(dp_lin) >= dp_lin:
        return math.copysign(q * q, q)
    return q * math.sqrt(dp_lin)


def steady_state(p: ActuatorParams, v: float, u_load: float, d: float = 0.0
                 ) -> tuple[np.ndarray, float]:
    """The plant in steady motion at velocity ``v`` under load command ``u_load``.

    Returns ``(x, u)``: the state at x1 = 0 and the constant valve command that
    holds it. Every derivative of :func:`rhs` is zero there (with d(t) = ``d``):

    - load chamber: A_L*v = kqxL*|u_l|*sroot(PL - Pt), capped by the relief valve
      at PL_max; at v <= 0 the chamber refills at tank pressure (PL = Pt);
    - drive valve: A1*v = Q1 and A2*v = Q2 (Eq. 14) fix P1 and P2 for each u;
    - Eq. 1: A1*P1 - A2*P2 - b1*v - F_L + m*g - b3*tanh(eta*v) - d = 0 fixes u,
      found by bisection (the net force rises monotonically with u for v > 0 and
      falls for v < 0).

    ``v = 0`` gives :func:`equilibrium`. Raises ``ValueError`` where no steady
    state exists with pressures in [Pt, Ps] and |u| <= u_max.
    """
    if v == 0.0:
        return equilibrium(p), 0.0
    PL = p.Pt
    if v > 0.0:
        PL = min(p.Pt + sroot_inverse(p.A_L * v / (p.kqxL * abs(u_load)), p.dp_lin), p.PL_max)
    lin = p.dp_lin

    def pressures(u: float) -> tuple[float, float]:
        if u > 0.0:  # supply -> cap side, rod side -> tank
            return (p.Ps - sroot_inverse(p.A1 * v / (p.kqx * u), lin),
                    p.Pt + sroot_inverse(p.A2 * v / (p.kqx * u), lin))
        return (p.Pt + sroot_inverse(p.A1 * v / (p.kqx * u), lin),  # cap side -> tank
                p.Ps - sroot_inverse(p.A2 * v / (p.kqx * u), lin))  # supply -> rod side

    def net_force(u: float) -> float:
        P1, P2 = pressures(u)
        return (p.A1 * P1 - p.A2 * P2 - p.b1 * v - load_force(PL, p) + p.m * p.g
                - p.b3 * math.tanh(p.eta * v) - d)

    sign = 1.0 if v > 0.0 else -1.0
    lo, hi = 0.0, sign * p.u_max  # net_force(lo+) has the opposite sign of net_force(hi)
    if sign * net_force(hi) < 0.0:
        raise ValueError(f"no steady state at v = {v} m/s under u_l = {u_load} V: the valve "
                         f"cannot pass the flow against this load (|u| <= {p.u_max} V)")
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if mid == lo or mid == hi:  # lo and hi are adjacent floats: converged
            break
        if sign * net_force(mid) < 0.0:
            lo = mid
        else:
            hi = mid
    u = hi
    P1, P2 = pressures(u)
    if not (p.Pt <= P1 <= p.Ps and p.Pt <= P2 <= p.Ps):
        raise ValueError(f"no steady state at v = {v} m/s under u_l = {u_load} V with pressures "
                         f"in [Pt, Ps] (P1 = {P1:.4g} Pa, P2 = {P2:.4g} Pa)")
    x = np.zeros(N_STATE)
    x[1], x[2], x[3], x[4], x[5] = v, P1, P2, PL, u  # spool at rest at u (valve dynamics)
    return x, u


def steady_velocity(u: float, u_load: float, p: ActuatorParams) -> float:
    """Analytic steady-state velocity for constant u > 0 and u_l (docs/model.md sanity check).

    Solves A1*Ps - A1^3 v^2/(kqx u)^2 - A2*Pt - A2^3 v^2/(kqx u)^2 - b1 v - b2 v^2
    + m g - b3 tanh(eta v) = 0 by bisection (the left side falls monotonically in v).
    """
    if u <= 0.0:
        raise ValueError("steady_velocity needs u > 0")
    b2 = p.b2(u_load)
    kq2 = (p.kqx * u) ** 2

    def balance(v: float) -> float:
        return (p.A1 * p.Ps - p.A1**3 * v * v / kq2 - p.A2 * p.Pt - p.A2**3 * v * v / kq2
                - p.b1 * v - b2 * v * v + p.m * p.g - p.b3 * math.tanh(p.eta * v))

    lo, hi = 0.0, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if balance(mid) > 0.0:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)
