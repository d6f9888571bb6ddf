"""Reference EDOBC: extended disturbance observer + backstepping (paper §4, Eqs. 27-49).

Plain, readable and slow; the compiled kernel mirrors it and is tested against
it. Notation follows the paper: x3bar = P1 - alpha*P2 with alpha = A2/A1,
s = x2_tilde + lam*int(x2_tilde) (Eq. 35), alpha3 the virtual pressure (Eq. 37),
z3 = x3bar - alpha3, and u = u_b/(kqx*f3) (Eqs. 48-49).

Departures from the paper, all documented in docs/model.md ("Departures from the paper"):

- Parameter projection: every estimate is clamped to a bounded set after each
  update (standard adaptive-robust-control practice; prevents drift under noise).
- Load term: by default the measured load force replaces b2_hat*s_g(x2)*x2^2
  (``load_model: measured``); the paper's model is ``load_model: b2``.
- alpha3_dot is a filtered difference: the backward difference of alpha3 over
  one tick, through a 1st-order low-pass of ``alpha_dot_cutoff``.
- The integral of the velocity error is bounded by ``integral_limit`` and frozen
  while the valve saturates in the direction that would grow it (anti-windup).
- The pressure drops inside f3 are floored at ``dp_min``.
"""

from __future__ import annotations

import math

from ..params import ActuatorParams, EdobcParams
from ..sensors import Measurement, lowpass_coef


class Edobc:
    """Stateful EDOBC controller (reference implementation).

    Args:
        gains: controller gains and initial estimates.
        model: the controller's nominal plant model (not the randomized plant).
        b2_nominal: b2 of the nominal load command, the initial b2_hat.
        dt: control period, s.
        v0: velocity of a steady start, m/s (0 at rest); the observer starts there.
    """

    def __init__(self, gains: EdobcParams, model: ActuatorParams, b2_nominal: float,
                 dt: float, v0: float = 0.0) -> None:
        self.g = gains
        self.p = model
        self.dt = dt
        self.alpha = model.A2 / model.A1
        self.a_ad = lowpass_coef(gains.alpha_dot_cutoff, dt)
        self.x2p_hat = float(v0)  # observer state, m/s (v0: the velocity of a steady start)
        self.b1_hat = gains.b1_hat0
        self.b2_hat = min(max(b2_nominal, gains.b2_bounds[0]), gains.b2_bounds[1])
        self.b3_hat = gains.b3_hat0
        self.d_hat = gains.d_hat0
        self.integral = 0.0  # int(x2_tilde) dt, m
        self.alpha3_prev = math.nan
        self.alpha3_dot = 0.0

    def step(self, y: Measurement, xs_dot: float, xs_ddot: float) -> float:
        """Return the valve command u (V, saturated) and advance the internal states."""
        g, p, dt = self.g, self.p, self.dt
        x2 = y.x2
        x2_tilde = x2 - xs_dot
        s = x2_tilde + g.lam * self.integral  # Eq. 35
        x3bar = y.P1 - self.alpha * y.P2
        tanh_x2 = math.tanh(p.eta * x2)
        if g.load_model == "measured":
            load = y.F_L
        else:
            load = self.b2_hat * x2 * x2 if x2 >= 0.0 else 0.0
        x2p_tilde = x2 - self.x2p_hat

        # Step 1: virtual control (Eq. 37)
        alpha3 = (self.b1_hat * x2 + load - p.m * p.g + self.b3_hat * tanh_x2 + self.d_hat
                  + p.m * (xs_ddot - g.lam * x2_tilde - g.c1 * s)) / p.A1
        if math.isnan(self.alpha3_prev):
            self.alpha3_prev = alpha3
        raw_rate = (alpha3 - self.alpha3_prev) / dt
        self.alpha3_dot += (1.0 - self.a_ad) * (raw_rate - self.alpha3_dot)
        self.alpha3_prev = alpha3
        z3 = x3bar - alpha3

        # Step 2: actual control (Eqs. 48-49), f3 evaluated with the sign of u_b (Remark 2)
        x1 = min(max(y.x1, p.x_min), p.x_max)
        h1 = p.beta_e / (p.V01 + p.A1 * x1)  # Eq. 11
        h2 = p.beta_e / (p.V02 - p.A2 * x1)  # Eq. 12
        f1 = h1 * p.A1 + self.alpha * h2 * p.A2  # Eq. 18
        f2 = h1 + self.alpha * h2  # Eq. 19
        u_b = (f1 * x2 + f2 * p.Ct * (y.P1 - y.P2) + self.alpha3_dot - g.c2 * z3
               - g.k3 / g.k2 * p.A1 / p.m * s)
        if u_b >= 0.0:
            g1 = math.sqrt(max(p.Ps - y.P1, g.dp_min))
            g2 = math.sqrt(max(y.P2 - p.Pt, g.dp_min))
        else:
            g1 = math.sqrt(max(y.P1 - p.Pt, g.dp_min))
            g2 = math.sqrt(max(p.Ps - y.P2, g.dp_min))
        f3 = h1 * g1 + self.alpha * h2 * g2  # Eq. 20
        u_free = u_b / (p.kqx * f3)
        u = min(max(u_free, -p.u_max), p.u_max)

        # Observer (Eq. 27) and adaptation with correctors (Eqs. 29-32, 41-44), forward Euler
        self.x2p_hat += dt * (p.A1 * x3bar - self.b1_hat * x2 - load + p.m * p.g
                              - self.b3_hat * tanh_x2 - self.d_hat + g.w1 * x2p_tilde) / p.m
        e_a = x2p_tilde + s / g.k2
        self.b1_hat = _clamp(self.b1_hat - dt * g.k11 / p.m * x2 * e_a, g.b1_bounds)
        if g.load_model == "b2":
            sg_x2sq = x2 * x2 if x2 >= 0.0 else 0.0
            self.b2_hat = _clamp(self.b2_hat - dt * g.k12 / p.m * sg_x2sq * e_a, g.b2_bounds)
        self.b3_hat = _clamp(self.b3_hat - dt * g.k13 / p.m * tanh_x2 * e_a, g.b3_bounds)
        self.d_hat = _clamp(self.d_hat - dt * g.k14 / p.m * e_a, g.d_bounds)
        # integral of the velocity error, with anti-windup
        saturated = (u_free > p.u_max and x2_tilde < 0.0) or (u_free < -p.u_max and x2_tilde > 0.0)
        if not saturated:
            self.integral = min(max(self.integral + dt * x2_tilde, -g.integral_limit),
                                g.integral_limit)
        return u


def _clamp(value: float, bounds: tuple[float, float]) -> float:
    return min(max(value, bounds[0]), bounds[1])
