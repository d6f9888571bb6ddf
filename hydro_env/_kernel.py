"""Compiled hot path (numba): plant substeps, sensors, EDOBC and impedance rule.

One call advances one or many actuators by N control ticks. The closed loop
(:func:`closed_loop`) is the sequence of steps of :mod:`hydro_env.reference`, and
every function here is the compiled twin of a reference function (named in its
docstring), operation for operation, so that the two agree to rounding;
``tests/test_kernel.py`` checks it.

Array layouts are named in :mod:`hydro_env._layout`: ``p[P.A1]`` is the plant's A1,
``c[C.b1_hat]`` the b1 estimate, ``s[B0.x:B1.x]`` the plant-state part of an
environment's block ``s``. The index namedtuples are compiled in as constants, so the
on-disk cache is keyed on the layouts' digest and on the sources compiled in as well as
on this file (:func:`cache_key`, end of module).
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path
from typing import Any

import numba as nb
import numpy as np
from numba.core.registry import CPUDispatcher as Dispatcher

from . import _fuzzy
from . import formulas as _formulas
from ._layout import (
    B0,
    B1,
    FLAG_NONPHYSICAL,
    FLAG_OK,
    FLAG_STOP,
    LANE_ROWS,
    N_X,
    NZ,
    OF,
    SIGNATURE,
    TR,
    A,
    C,
    E,
    F,
    G,
    M,
    O,
    P,
    R,
    S,
    X,
)
from .formulas import (
    band_half_width,
    band_violation,
    chamber_rates,
    floored_half_width,
    load_force,
)
from .scenario import PH, STEPS_START

_jit = nb.njit(cache=True, fastmath=False, error_model="numpy")
# The closed loop's entry points take a trailing ``fuzzy`` argument: True for blocks with an
# in-loop table, left out otherwise. Left out, its type is numba's "omitted None", on
# which numba prunes ``if fuzzy is None`` branches before type inference, so the table's code
# (a quarter of the closed loop's compile time) is compiled only by the envs that use it.
# Each function passes it on by branching, never as a variable, so that every call without a
# table, from Python or from another kernel function, shares one compiled variant.
_inline = nb.njit(cache=True, fastmath=False, error_model="numpy", inline="always")

# =============================================================================== plant


@_jit
def sroot(dp: float, dp_lin: float) -> float:
    """Mirror of :func:`hydro_env.plant.sroot`."""
    if dp >= dp_lin:
        return math.sqrt(dp)
    if dp <= -dp_lin:
        return -math.sqrt(-dp)
    return dp / math.sqrt(dp_lin)


@_inline
def fast_tanh(y: float) -> float:
    """tanh(y) as 1 - 2/(exp(2y) + 1): one exp and one division.

    About 3x faster than libm's tanh inside the RK4 chain (it was 2/3 of a
    substep's cost), and within 2 ulp of 1.0 (4.4e-16) of ``math.tanh``
    (``tests/test_kernel.py``), which is all the friction term b3*tanh(eta*x2)
    needs. Saturates correctly: exp overflow gives 1, underflow gives -1.

    libm's exp is a call on every lane of :func:`rhs_lanes` (numba has no vector exp
    here); a call-free polynomial exp vectorized, but being 1 ulp off libm's on a tenth of
    arguments it moved stored baselines beyond 1e-9, so the kernel keeps libm's.
    """
    return 1.0 - 2.0 / (math.exp(2.0 * y) + 1.0)


@_jit
def _hold(value: float, rate: float, lo: float, hi: float) -> float:
    """Mirror of :func:`hydro_env.plant._hold_limit`."""
    if value >= hi and rate > 0.0:
        return 0.0
    if value <= lo and rate < 0.0:
        return 0.0
    return rate


@_jit
def valve_flows(xv, P1, P2, p):  # noqa: ANN001, ANN201
    """Mirror of :func:`hydro_env.plant.valve_flows`: (Q1, Q2), m^3/s (Eq. 14)."""
    if xv >= 0.0:
        return (p[P.kqx] * xv * sroot(p[P.Ps] - P1, p[P.dp_lin]),
                p[P.kqx] * xv * sroot(P2 - p[P.Pt], p[P.dp_lin]))
    return (p[P.kqx] * xv * sroot(P1 - p[P.Pt], p[P.dp_lin]),
            p[P.kqx] * xv * sroot(p[P.Ps] - P2, p[P.dp_lin]))


@_jit
def rhs(z, u, u_load, d, p):  # noqa: ANN001, ANN201
    """Mirror of :func:`hydro_env.plant.rhs` on a state tuple ``z``; returns a 7-tuple.

    The one difference: tanh is :func:`fast_tanh` (equal to rounding).
    """
    x1, x2, P1, P2, PL, xv, vv = z
    u_sat = min(max(u, -p[P.u_max]), p[P.u_max])
    valve = p[P.valve_dynamics] > 0.5
    if not valve:
        xv = u_sat
    q1, q2 = valve_flows(xv, P1, P2, p)
    qL = p[P.kqxL] * abs(u_load) * sroot(PL - p[P.Pt], p[P.dp_lin])  # plant.load_flow
    F_L = load_force(p[P.A_L], PL, p[P.Pt])
    m = p[P.m]
    d0 = x2  # Eq. 7: position
    d1 = (p[P.A1] * P1 - p[P.A2] * P2 - p[P.b1] * x2 - F_L + m * p[P.g]
          - p[P.b3] * fast_tanh(p[P.eta] * x2) - d) / m  # Eq. 1: Newton
    d2, d3, d4 = chamber_rates(x1, x2, P1, P2, (q1, q2, qL), (  # Eqs. 2, 3, load chamber
        p[P.A1], p[P.A2], p[P.A_L], p[P.V01], p[P.V02], p[P.VL0], p[P.Ct], p[P.beta_e]))
    d5 = 0.0
    d6 = 0.0
    if valve:
        wv = p[P.wv]
        d5 = vv  # spool position
        d6 = wv * wv * (u_sat - xv) - 2.0 * p[P.valve_damping] * wv * vv  # 2nd-order spool
    d2 = _hold(P1, d2, p[P.Pt], p[P.Ps])
    d3 = _hold(P2, d3, p[P.Pt], p[P.Ps])
    d4 = _hold(PL, d4, p[P.Pt], p[P.PL_max])
    return d0, d1, d2, d3, d4, d5, d6


@_jit
def _axpy(z, a, k):  # noqa: ANN001, ANN201
    """z + a*k on 7-tuples."""
    return (z[0] + a * k[0], z[1] + a * k[1], z[2] + a * k[2], z[3] + a * k[3],
            z[4] + a * k[4], z[5] + a * k[5], z[6] + a * k[6])


@_jit
def project(x, p):  # noqa: ANN001, ANN201
    """Mirror of :func:`hydro_env.plant.project` on ``x`` in place; True at an end stop."""
    at_stop = False
    if x[X.x1] <= p[P.x_min]:
        x[X.x1] = p[P.x_min]
        x[X.x2] = max(x[X.x2], 0.0)
        at_stop = True
    elif x[X.x1] >= p[P.x_max]:
        x[X.x1] = p[P.x_max]
        x[X.x2] = min(x[X.x2], 0.0)
        at_stop = True
    x[X.P1] = min(max(x[X.P1], p[P.Pt]), p[P.Ps])
    x[X.P2] = min(max(x[X.P2], p[P.Pt]), p[P.Ps])
    x[X.PL] = min(max(x[X.PL], p[P.Pt]), p[P.PL_max])
    if p[P.valve_dynamics] > 0.5 and abs(x[X.xv]) >= p[P.u_max]:
        x[X.xv] = math.copysign(p[P.u_max], x[X.xv])
        x[X.vv] = 0.0
    return at_stop


@_jit
def rk4_substeps(x, u, u_load, d, h, n, p):  # noqa: ANN001, ANN201
    """``n`` steps of :func:`hydro_env.plant.rk4_step` on ``x`` in place; True if at a stop."""
    at_stop = False
    hh = 0.5 * h
    h6 = h / 6.0
    for _ in range(n):
        z = (x[0], x[1], x[2], x[3], x[4], x[5], x[6])
        k1 = rhs(z, u, u_load, d, p)
        k2 = rhs(_axpy(z, hh, k1), u, u_load, d, p)
        k3 = rhs(_axpy(z, hh, k2), u, u_load, d, p)
        k4 = rhs(_axpy(z, h, k3), u, u_load, d, p)
        for j in nb.literal_unroll((0, 1, 2, 3, 4, 5, 6)):
            x[j] = z[j] + h6 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j])
        at_stop |= project(x, p)
    return at_stop


@_jit
def open_loop(x, u_valve, u_load, h, n_sub, p, out):  # noqa: ANN001, ANN201
    """Open-loop run: sample i of the inputs is held for ``n_sub`` RK4 steps of ``h``.

    ``out[i]`` receives the state at the start of sample i, ``out[-1]`` the final one.
    """
    for i in range(u_valve.shape[0]):
        out[i, :] = x
        rk4_substeps(x, u_valve[i], u_load[i], 0.0, h, n_sub, p)
    out[u_valve.shape[0], :] = x


# =============================================================================== commands


@_inline
def profile_eval(prof, t):  # noqa: ANN001, ANN201
    """Mirror of :meth:`hydro_env.scenario.Profile.evaluate` on a packed profile (head PH)."""
    amp, omega = prof[PH.amplitude], prof[PH.omega]
    if prof[PH.kind] < 0.5:  # sine (constant: zero amplitude)
        arg = omega * t + prof[PH.phase]
        return (prof[PH.offset] + amp * math.sin(arg), amp * omega * math.cos(arg),
                -amp * omega ** 2 * math.sin(arg))
    if prof[PH.kind] > 1.5:  # chirp: the angular frequency rises by `sweep` rad/s per s
        sweep = prof[PH.sweep]
        arg = prof[PH.phase] + omega * t + 0.5 * sweep * t * t
        w = omega + sweep * t
        return (prof[PH.offset] + amp * math.sin(arg), amp * w * math.cos(arg),
                amp * (sweep * math.cos(arg) - w * w * math.sin(arg)))
    ramp = prof[PH.ramp]
    n = int(prof[PH.n])
    value = prof[STEPS_START + 1]
    rate = 0.0
    for i in range(1, n):  # breakpoint i: time at STEPS_START + 2i, value at STEPS_START + 2i + 1
        t_i = prof[STEPS_START + 2 * i]
        jump = prof[STEPS_START + 1 + 2 * i] - prof[STEPS_START + 1 + 2 * (i - 1)]
        if t >= t_i + ramp:
            value += jump
        elif t >= t_i:
            value += jump * (t - t_i) / ramp
            rate += jump / ramp
    return value, rate, 0.0


@_inline
def nominal_load_force(v_cmd, b2_nominal, f_max):  # noqa: ANN001, ANN201
    """Mirror of :func:`hydro_env.impedance.nominal_load_force` (F_Ld, Eq. 21)."""
    if v_cmd <= 0.0:
        return 0.0
    return min(b2_nominal * v_cmd * v_cmd, f_max)


# =============================================================================== one tick


@_inline
def measure(x, c, sp, off, nz, mp, dt):  # noqa: ANN001, ANN201
    """Mirror of :meth:`hydro_env.sensors.Sensors.measure`.

    ``sp``: sensor settings; ``off``: pressure offsets; ``nz``: this tick's 4 standard
    normals; ``mp``: the controller's model (A_L, Pt of the force). Updates the filter
    states in ``c``; returns (x1, x2, P1, P2, F_L, F_L_rate) as measured.
    """
    if sp[S.noise] > 0.5:
        y = x[X.x1] + sp[S.pos_noise_std] * nz[NZ.x1]
        if sp[S.pos_resolution] > 0.0:
            y = sp[S.pos_resolution] * np.rint(y / sp[S.pos_resolution])
        P1m = x[X.P1] + off[OF.P1] + sp[S.pressure_noise_std] * nz[NZ.P1]
        P2m = x[X.P2] + off[OF.P2] + sp[S.pressure_noise_std] * nz[NZ.P2]
        PLm = x[X.PL] + off[OF.PL] + sp[S.pressure_noise_std] * nz[NZ.PL]
    else:
        y, P1m, P2m, PLm = x[X.x1], x[X.P1], x[X.P2], x[X.PL]
    Fm = load_force(mp[P.A_L], PLm, mp[P.Pt])
    if c[C.started] < 0.5:  # start every filter on its first sample
        c[C.started] = 1.0
        c[C.y_prev] = y - c[C.v0] * dt
        c[C.P1f], c[C.P2f], c[C.F_f], c[C.F_prev] = P1m, P2m, Fm, Fm
    # velocity: backward difference, then Butterworth (direct form II transposed)
    raw = (y - c[C.y_prev]) / dt
    c[C.y_prev] = y
    v_m = sp[S.vb0] * raw + c[C.z1]
    c[C.z1] = sp[S.vb1] * raw - sp[S.va1] * v_m + c[C.z2]
    c[C.z2] = sp[S.vb2] * raw - sp[S.va2] * v_m
    # pressures and force: 1st-order low-pass
    c[C.P1f] += (1.0 - sp[S.a_p]) * (P1m - c[C.P1f])
    c[C.P2f] += (1.0 - sp[S.a_p]) * (P2m - c[C.P2f])
    c[C.F_f] += (1.0 - sp[S.a_f]) * (Fm - c[C.F_f])
    rate = (c[C.F_f] - c[C.F_prev]) / dt
    c[C.F_prev] = c[C.F_f]
    c[C.F_rate] += (1.0 - sp[S.a_r]) * (rate - c[C.F_rate])
    return y, v_m, c[C.P1f], c[C.P2f], c[C.F_f], c[C.F_rate]


@_inline
def impedance_rule(c, err, delta, m_c, b_c, dt):  # noqa: ANN001, ANN201
    """The impedance rule over one tick (Eq. 21): updates ebar in ``c``; returns (ebar, ebar').

    Mirror of :func:`hydro_env.impedance.soft_deadband` and :func:`~hydro_env.impedance.zoh_step`.
    """
    ebar = c[C.ebar]
    e_F = err - min(max(err, -delta), delta)
    target = e_F / b_c
    ebar_new = target + (ebar - target) * math.exp(-dt * b_c / m_c)
    c[C.ebar] = ebar_new
    return ebar_new, (ebar_new - ebar) / dt


@_inline
def _load_term(c, g, y):  # noqa: ANN001, ANN201
    """EDOBC's load term: the measured force, or b2_hat*s_g(x2)*x2^2 (``load_model: b2``)."""
    if g[G.load_model] < 0.5:
        return y[M.F_L]
    x2 = y[M.x2]
    return c[C.b2_hat] * x2 * x2 if x2 >= 0.0 else 0.0


@_inline
def virtual_control(c, g, mp, y, e, xs_ddot):  # noqa: ANN001, ANN201
    """Step 1 of :meth:`hydro_env.reference.edobc.Edobc.step`: alpha3 (Eq. 37), its filtered rate in ``c``.

    ``e`` = (x2_tilde, s, load, tanh(eta*x2), x3bar) of :func:`edobc`. Returns z3 = x3bar - alpha3.
    """
    x2_tilde, s, load, tanh_x2, x3bar = e
    m = mp[P.m]
    alpha3 = (c[C.b1_hat] * y[M.x2] + load - m * mp[P.g] + c[C.b3_hat] * tanh_x2 + c[C.d_hat]
              + m * (xs_ddot - g[G.lam] * x2_tilde - g[G.c1] * s)) / mp[P.A1]
    if math.isnan(c[C.alpha3_prev]):
        c[C.alpha3_prev] = alpha3
    raw_rate = (alpha3 - c[C.alpha3_prev]) / g[G.dt]
    c[C.alpha3_dot] += (1.0 - g[G.a_alpha_dot]) * (raw_rate - c[C.alpha3_dot])
    c[C.alpha3_prev] = alpha3
    return x3bar - alpha3


@_inline
def valve_command(c, g, mp, y, z3, s):  # noqa: ANN001, ANN201
    """Step 2 of :meth:`hydro_env.reference.edobc.Edobc.step` (Eqs. 48-49): the unsaturated command.

    f3 is evaluated with the sign of u_b (Remark 2).
    """
    A1, A2 = mp[P.A1], mp[P.A2]
    alpha = A2 / A1
    P1, P2 = y[M.P1], y[M.P2]
    x1 = min(max(y[M.x1], mp[P.x_min]), mp[P.x_max])
    h1 = mp[P.beta_e] / (mp[P.V01] + A1 * x1)  # Eq. 11
    h2 = mp[P.beta_e] / (mp[P.V02] - A2 * x1)  # Eq. 12
    f1 = h1 * A1 + alpha * h2 * A2  # Eq. 18
    f2 = h1 + alpha * h2  # Eq. 19
    u_b = (f1 * y[M.x2] + f2 * mp[P.Ct] * (P1 - P2) + c[C.alpha3_dot] - g[G.c2] * z3
           - g[G.k3] / g[G.k2] * A1 / mp[P.m] * s)
    dp_min = g[G.dp_min]
    if u_b >= 0.0:
        g1 = math.sqrt(max(mp[P.Ps] - P1, dp_min))
        g2 = math.sqrt(max(P2 - mp[P.Pt], dp_min))
    else:
        g1 = math.sqrt(max(P1 - mp[P.Pt], dp_min))
        g2 = math.sqrt(max(mp[P.Ps] - P2, dp_min))
    f3 = h1 * g1 + alpha * h2 * g2  # Eq. 20
    return u_b / (mp[P.kqx] * f3)


@_inline
def adapt(c, g, mp, y, e, u_free):  # noqa: ANN001, ANN201
    """Observer (Eq. 27), adaptation (Eqs. 29-32, 41-44) and the anti-windup integral.

    The last part of :meth:`hydro_env.reference.edobc.Edobc.step`, forward Euler over one tick;
    ``e`` as in :func:`virtual_control`.
    """
    x2_tilde, s, load, tanh_x2, x3bar = e
    m, dt, x2 = mp[P.m], g[G.dt], y[M.x2]
    x2p_tilde = x2 - c[C.x2p_hat]
    c[C.x2p_hat] += dt * (mp[P.A1] * x3bar - c[C.b1_hat] * x2 - load + m * mp[P.g]
                          - c[C.b3_hat] * tanh_x2 - c[C.d_hat] + g[G.w1] * x2p_tilde) / m
    e_a = x2p_tilde + s / g[G.k2]
    c[C.b1_hat] = min(max(c[C.b1_hat] - dt * g[G.k11] / m * x2 * e_a, g[G.b1_bounds_lo]),
                      g[G.b1_bounds_hi])
    if g[G.load_model] > 0.5:
        sg_x2sq = x2 * x2 if x2 >= 0.0 else 0.0
        c[C.b2_hat] = min(max(c[C.b2_hat] - dt * g[G.k12] / m * sg_x2sq * e_a,
                              g[G.b2_bounds_lo]), g[G.b2_bounds_hi])
    c[C.b3_hat] = min(max(c[C.b3_hat] - dt * g[G.k13] / m * tanh_x2 * e_a, g[G.b3_bounds_lo]),
                      g[G.b3_bounds_hi])
    c[C.d_hat] = min(max(c[C.d_hat] - dt * g[G.k14] / m * e_a, g[G.d_bounds_lo]),
                     g[G.d_bounds_hi])
    u_max = mp[P.u_max]
    saturated = (u_free > u_max and x2_tilde < 0.0) or (u_free < -u_max and x2_tilde > 0.0)
    if not saturated:
        c[C.integral] = min(max(c[C.integral] + dt * x2_tilde, -g[G.integral_limit]),
                            g[G.integral_limit])


@_inline
def edobc(c, g, mp, y, xs_dot, xs_ddot):  # noqa: ANN001, ANN201
    """Mirror of :meth:`hydro_env.reference.edobc.Edobc.step`: the saturated valve command, V.

    ``y`` is the measurement tuple of :func:`measure`.
    """
    x2_tilde = y[M.x2] - xs_dot
    s = x2_tilde + g[G.lam] * c[C.integral]  # Eq. 35
    x3bar = y[M.P1] - mp[P.A2] / mp[P.A1] * y[M.P2]
    e = (x2_tilde, s, _load_term(c, g, y), math.tanh(mp[P.eta] * y[M.x2]), x3bar)
    z3 = virtual_control(c, g, mp, y, e, xs_ddot)
    u_free = valve_command(c, g, mp, y, z3, s)
    adapt(c, g, mp, y, e, u_free)
    return min(max(u_free, -mp[P.u_max]), mp[P.u_max])


@_inline
def record(row, t, x, p, y, cmd):  # noqa: ANN001, ANN201
    """Step 4 of :func:`hydro_env.reference.run_reference`: one trace row (true plant at t).

    ``cmd`` = (v_cmd, v_adj, F_Ld, u, ebar, u_load, a_cmd).
    """
    v_cmd, v_adj, F_Ld, u, ebar, u_load, a_cmd = cmd
    row[TR.t] = t
    row[TR.velocity_command] = v_cmd
    row[TR.velocity_adjusted] = v_adj
    row[TR.velocity] = x[X.x2]
    row[TR.load_force] = load_force(p[P.A_L], x[X.PL], p[P.Pt])
    row[TR.load_force_nominal] = F_Ld
    row[TR.valve] = u
    row[TR.position] = x[X.x1]
    row[TR.p1] = x[X.P1]
    row[TR.p2] = x[X.P2]
    row[TR.p_load] = x[X.PL]
    row[TR.load_force_measured] = y[M.F_L]
    row[TR.load_force_rate_measured] = y[M.F_rate]
    row[TR.velocity_measured] = y[M.x2]
    row[TR.velocity_adjustment] = ebar
    row[TR.load_command] = u_load
    row[TR.acceleration_command] = a_cmd


@_jit
def closed_loop(s, noise, n_ticks, m_c, b_c, trace, fuzzy=None):  # noqa: ANN001, ANN201
    """Advance one actuator's block ``s`` by ``n_ticks`` control ticks.

    Mirror of :func:`hydro_env.reference.run_reference`, tick by tick: sensors, the
    impedance rule, EDOBC, the trace row, the plant's RK4 substeps.

    Args:
        s: the environment's block (layout ``_layout.BLOCK``); its states are updated.
        noise: standard normals, one row of 4 per tick (rows 0 .. n_ticks-1 are used).
        n_ticks: control ticks to run.
        m_c, b_c: impedance parameters held over the call; ignored when the block's
            ``in_loop_table`` is set (its packed fuzzy scheduler decides at every tick).
        trace: output, one row of ``_layout.TRACE`` channels per tick.
        fuzzy: True for a block with an in-loop table (``in_loop_table``); left out
            otherwise. Left out, numba prunes the table's code before it compiles
            (the note at the top of this module), and a block with ``in_loop_table`` set is an error.

    Returns:
        FLAG_OK, FLAG_STOP (an end stop was touched) or FLAG_NONPHYSICAL.
    """
    x, c, p, mp = s[B0.x:B1.x], s[B0.c:B1.c], s[B0.p:B1.p], s[B0.mp:B1.mp]
    g, sp, off = s[B0.g:B1.g], s[B0.s:B1.s], s[B0.off:B1.off]
    vel, load, dist = s[B0.vel:B1.vel], s[B0.load:B1.load], s[B0.dist:B1.dist]
    impedance, in_loop, fz = s[B0.impedance] > 0.5, s[B0.in_loop_table] > 0.5, s[B0.fz:B1.fz]
    dt = g[G.dt]
    n_sub = int(s[B0.n_sub])
    h = dt / n_sub
    scratch = s[B0.scratch:B1.scratch]  # the fuzzy scheduler's work space
    flag = FLAG_OK
    for i in range(n_ticks):
        t = c[C.tick] * dt
        y = measure(x, c, sp, off, noise[i], mp, dt)  # 1. sensors
        v_cmd, a_cmd, _ = profile_eval(vel, t)
        u_load = profile_eval(load, t)[0]
        d = profile_eval(dist, t)[0]
        F_Ld = nominal_load_force(v_cmd, g[G.b2_nominal], g[G.f_ld_max])
        if in_loop:
            if fuzzy is None:
                raise ValueError("a block with an in-loop table needs fuzzy=True")
            m_c, b_c = _fuzzy.decide(fz, v_cmd, y[M.F_L] - F_Ld, y[M.F_rate], scratch)
        ebar, ebar_dot = c[C.ebar], 0.0
        if impedance:  # 2. the impedance rule
            ebar, ebar_dot = impedance_rule(c, y[M.F_L] - F_Ld, g[G.delta_frac] * F_Ld, m_c, b_c, dt)
        v_adj = v_cmd - ebar
        u = edobc(c, g, mp, y, v_adj, a_cmd - ebar_dot)  # 3. EDOBC
        record(trace[i], t, x, p, y, (v_cmd, v_adj, F_Ld, u, ebar, u_load, a_cmd))  # 4.
        if rk4_substeps(x, u, u_load, d, h, n_sub, p):  # 5. the plant
            flag = FLAG_STOP
        c[C.tick] += 1.0
        for j in range(N_X):
            if not math.isfinite(x[j]):
                return FLAG_NONPHYSICAL
    return flag


# =============================================================================== environment


@_jit
def _clip(v: float, lo: float, hi: float) -> float:
    return min(max(v, lo), hi)


@_jit
def scale_action(a, lo, hi, log):  # noqa: ANN001, ANN201
    """Mirror of :func:`hydro_env.action._scale`: a in [-1, 1] to [lo, hi] (log or linear)."""
    frac = 0.5 * (a + 1.0)
    if log:
        return lo * math.exp(frac * math.log(hi / lo))
    return lo + frac * (hi - lo)


@_jit
def band_ratio(F_Lm, F_Ld, e):  # noqa: ANN001, ANN201
    """The measured band ratio (F_L - F_Ld)/max(delta, delta_floor), clipped to [-10, 10]."""
    delta = floored_half_width(e[E.delta_frac], F_Ld, e[E.delta_floor])
    return _clip((F_Lm - F_Ld) / delta, -10.0, 10.0)


@_jit
def feature_inputs(row, e):  # noqa: ANN001, ANN201
    """The four inputs of the history features at one trace row (measured signals only):
    the band ratio, its excess beyond the band, the velocity error and the adjustment.

    Mirror of :func:`hydro_env.features.feature_inputs`.
    """
    band = band_ratio(row[TR.load_force_measured], row[TR.load_force_nominal], e)
    v_ref = e[E.v_ref]
    return (band, max(abs(band) - 1.0, 0.0),
            _clip((row[TR.velocity_command] - row[TR.velocity_measured]) / v_ref, -10.0, 10.0),
            _clip(row[TR.velocity_adjustment] / v_ref, -10.0, 10.0))


@_jit
def reset_features(row, e, feat):  # noqa: ANN001, ANN201
    """The history features' filters settled on one row (the first observation's).

    Mirror of :func:`hydro_env.features.history_features`' start.
    """
    (feat[F.band_ratio_lp], feat[F.band_excess_lp], feat[F.velocity_error_lp],
     feat[F.adjustment_lp]) = feature_inputs(row, e)


@_jit
def update_features(trace, n, e, feat):  # noqa: ANN001, ANN201
    """Advance the history features' 1 kHz low-passes over ``n`` trace rows.

    Each is y += (1 - a)*(x - y) at every tick, with the pole ``a_fast`` (band ratio,
    velocity error, adjustment) or ``a_slow`` (the excess beyond the band). Mirror of
    :func:`hydro_env.features.history_features`.
    """
    a_f, a_s = e[E.a_fast], e[E.a_slow]
    for i in range(n):
        band, excess, err, adj = feature_inputs(trace[i], e)
        feat[F.band_ratio_lp] += (1.0 - a_f) * (band - feat[F.band_ratio_lp])
        feat[F.band_excess_lp] += (1.0 - a_s) * (excess - feat[F.band_excess_lp])
        feat[F.velocity_error_lp] += (1.0 - a_f) * (err - feat[F.velocity_error_lp])
        feat[F.adjustment_lp] += (1.0 - a_f) * (adj - feat[F.adjustment_lp])


@_jit
def fill_obs(row, a_prev, t_frac, e, feat, d_hat, obs):  # noqa: ANN001, ANN201
    """Every observation entry from one trace row (the last tick of a step), the history
    features ``feat`` and the observer's disturbance estimate ``d_hat`` (N); see
    HydroImpedanceEnv and ``hydro_env.features``."""
    v_cmd = row[TR.velocity_command]
    F_Lm = row[TR.load_force_measured]
    F_Ld = row[TR.load_force_nominal]
    v_m = row[TR.velocity_measured]
    d_f = F_Lm - F_Ld
    v_ref = e[E.v_ref]
    # the fuzzy scheduler's inputs (Eqs. 22-24) with Table 5's constants
    obs[O.V_c], obs[O.dF_c], obs[O.abs_dF_c_dt] = _fuzzy.fuzzy_inputs(
        v_cmd, d_f, row[TR.load_force_rate_measured], e[E.v_min], e[E.v_max], e[E.dFdt_min],
        e[E.dFdt_max], e[E.dF_Lmax])
    obs[O.velocity_error] = _clip((v_cmd - v_m) / v_ref, -10.0, 10.0)
    obs[O.adjusted_error] = _clip((row[TR.velocity_adjusted] - v_m) / v_ref, -10.0, 10.0)
    obs[O.band_ratio] = band_ratio(F_Lm, F_Ld, e)
    obs[O.adjustment] = _clip(row[TR.velocity_adjustment] / v_ref, -10.0, 10.0)
    obs[O.nominal_force] = _clip(F_Ld / e[E.dF_Lmax], 0.0, 1.0)
    obs[O.valve] = _clip(row[TR.valve] / e[E.u_max], -1.0, 1.0)
    obs[O.prev_action_M] = a_prev[0]
    obs[O.prev_action_B] = a_prev[1]
    obs[O.time] = _clip(t_frac, 0.0, 1.0)
    obs[O.acceleration_command] = _clip(row[TR.acceleration_command] / e[E.a_max], -1.0, 1.0)
    obs[O.band_ratio_lp] = feat[F.band_ratio_lp]
    obs[O.band_excess_lp] = feat[F.band_excess_lp]
    obs[O.velocity_error_lp] = feat[F.velocity_error_lp]
    obs[O.adjustment_lp] = feat[F.adjustment_lp]
    # the signed rate of the measured load force, scaled as |dF_c/dt| (Eq. 23's 1e5 N/s)
    obs[O.force_rate] = _clip(row[TR.load_force_rate_measured] / e[E.dFdt_max], -1.0, 1.0)
    obs[O.disturbance_estimate] = _clip(d_hat / e[E.dF_Lmax], -1.0, 1.0)
    obs[O.preference] = e[E.preference]  # the episode's trade-off, in [0, 1]


@_jit
def _unit(v, lo, hi):  # noqa: ANN001, ANN201
    """``v`` of the interval [lo, hi] mapped onto [-1, 1] (0 for an empty interval)."""
    if hi > lo:
        return _clip(2.0 * (v - lo) / (hi - lo) - 1.0, -1.0, 1.0)
    return 0.0


@_jit
def fill_controller_obs(meas, c, mp, g, e, obs):  # noqa: ANN001, ANN201
    """The controller kinds' entries (``hydro_env.features.CONTROLLER_ENTRIES``): what the
    rig's controller holds at the step's last tick, never the true plant.

    ``meas`` = (x1, x2, P1, P2, F_L, u_l): the measured position, m, and velocity, m/s, the
    filtered chamber pressures, Pa, the filtered load force, N, and the load valve's command,
    V; ``c``: the controller's state, ``mp`` its nominal plant, ``g`` the EDOBC gains, ``e``
    the environment settings. Mirror of :func:`hydro_env.features.controller_entries`.
    """
    x1, x2, P1, P2, F_L, u_l = meas
    v_s = e[E.v_max]  # the velocity scale, 0.05 m/s (Table 5's V_c range)
    obs[O.position] = _unit(x1, mp[P.x_min], mp[P.x_max])
    obs[O.velocity_measured] = _clip(x2 / v_s, -10.0, 10.0)
    obs[O.pressure_1] = _clip(P1 / mp[P.Ps], -0.5, 1.5)
    obs[O.pressure_2] = _clip(P2 / mp[P.Ps], -0.5, 1.5)
    obs[O.load_force] = _clip(F_L / e[E.dF_Lmax], -2.0, 2.0)
    obs[O.load_command] = _clip(u_l / e[E.u_max], -1.0, 1.0)
    obs[O.observer_velocity] = _clip(c[C.x2p_hat] / v_s, -10.0, 10.0)
    obs[O.b1_estimate] = _unit(c[C.b1_hat], g[G.b1_bounds_lo], g[G.b1_bounds_hi])
    obs[O.b2_estimate] = _unit(c[C.b2_hat], g[G.b2_bounds_lo], g[G.b2_bounds_hi])
    obs[O.b3_estimate] = _unit(c[C.b3_hat], g[G.b3_bounds_lo], g[G.b3_bounds_hi])
    obs[O.integral_state] = _clip(c[C.integral] / g[G.integral_limit], -1.0, 1.0)
    a3 = c[C.alpha3_prev]
    obs[O.alpha3] = 0.0 if math.isnan(a3) else _clip(a3 / mp[P.Ps], -2.0, 2.0)
    obs[O.alpha3_rate] = _clip(c[C.alpha3_dot] / (10.0 * mp[P.Ps]), -1.0, 1.0)
    obs[O.velocity_filter_1] = _clip(c[C.z1] / v_s, -10.0, 10.0)
    obs[O.velocity_filter_2] = _clip(c[C.z2] / v_s, -10.0, 10.0)


@_jit
def saturate(z2, bound):  # noqa: ANN001, ANN201
    """Mirror of :func:`hydro_env.metrics.saturate`: z^2/(1 + z^2/K), or z^2 when K = 0."""
    if bound > 0.0:
        return z2 / (1.0 + z2 / bound)
    return z2


@_jit
def score_ticks(trace, n, e, acc):  # noqa: ANN001, ANN201
    """Score ``n`` trace rows: return the sums of the velocity and force cost terms.

    Each term is rho((e_v/v_ref)^2) and rho((viol/delta)^2) with rho = :func:`saturate`.
    Mirror of :func:`hydro_env.metrics.cost_terms`; also adds the rows to the metric
    accumulators ``acc`` (whose read-out is :func:`hydro_env.metrics.metrics_from_sums`).
    """
    bound = e[E.saturation]
    v_ref = e[E.v_ref]
    s_v = 0.0
    s_f = 0.0
    for i in range(n):
        row = trace[i]
        e_v = row[TR.velocity_command] - row[TR.velocity]
        F_Ld = row[TR.load_force_nominal]
        delta = band_half_width(e[E.delta_frac], F_Ld)
        viol = band_violation(row[TR.load_force], F_Ld, delta)
        delta_n = floored_half_width(e[E.delta_frac], F_Ld, e[E.delta_floor])
        s_v += saturate((e_v / v_ref) ** 2, bound)
        s_f += saturate((viol / delta_n) ** 2, bound)
        acc[A.ev2] += e_v * e_v
        acc[A.eadj2] += (row[TR.velocity_adjusted] - row[TR.velocity]) ** 2
        acc[A.viol2] += viol * viol
        acc[A.viol_max] = max(acc[A.viol_max], viol)
        if viol > 0.0:  # |F_L - F_Ld| > delta
            acc[A.n_out] += 1.0
        acc[A.u2] += row[TR.valve] * row[TR.valve]
    acc[A.n] += n
    return s_v, s_f


@_jit
def _report(res, e, acc, last, terms, flag, done):  # noqa: ANN001, ANN201
    """A step's reward and results into ``res``; ``terms`` = (s_v, s_f, da2)."""
    s_v, s_f, da2 = terms
    r_v = -e[E.w_v] * s_v / done
    r_f = -e[E.w_F] * s_f / done
    r_a = -e[E.w_a] * da2
    reward = r_v + r_f + r_a
    if flag != FLAG_OK:
        reward -= e[E.termination_penalty]
        acc[A.penalty] += e[E.termination_penalty]
    acc[A.reward] += reward
    acc[A.steps] += 1.0
    acc[A.constraint] += s_f / done  # the step's info["cost"]
    acc[A.velocity_term] += s_v / done  # and its velocity term, both without their weights
    acc[A.action_term] += da2
    res[R.reward], res[R.reward_velocity], res[R.reward_force] = reward, r_v, r_f
    res[R.reward_action], res[R.cost], res[R.flag], res[R.ticks] = r_a, s_f / done, flag, done
    res[R.velocity_command] = last[TR.velocity_command]
    res[R.velocity_adjusted] = last[TR.velocity_adjusted]
    res[R.velocity] = last[TR.velocity]
    res[R.load_force] = last[TR.load_force]
    res[R.load_force_nominal] = last[TR.load_force_nominal]
    res[R.valve] = last[TR.valve]


@_inline
def begin_step(s, a0, a1):  # noqa: ANN001, ANN201
    """The first part of an environment step: the action (already checked finite) clipped
    to [-1, 1]^2 and mapped to (m_c, b_c) by :func:`scale_action`
    (``hydro_env.action.ActionMap.to_impedance``). Returns (m_c, b_c, da2), da2 the squared
    change of the action, which becomes the previous action."""
    e, a_prev = s[B0.e:B1.e], s[B0.a_prev:B1.a_prev]
    a0 = _clip(a0, -1.0, 1.0)
    a1 = _clip(a1, -1.0, 1.0)
    log = e[E.log_action] > 0.5
    m_c = scale_action(a0, e[E.m_c_min], e[E.m_c_max], log)
    b_c = scale_action(a1, e[E.b_c_min], e[E.b_c_max], log)
    da2 = (a0 - a_prev[0]) ** 2 + (a1 - a_prev[1]) ** 2
    a_prev[0] = a0
    a_prev[1] = a1
    return m_c, b_c, da2


@_inline
def finish_step(s, trace, done, flag, da2):  # noqa: ANN001, ANN201
    """The last part of an environment step, after ``done`` ticks that ended with ``flag``:
    score the trace rows, write the step's results (layout ``R``) and the episode
    accumulators (layout ``A``), advance the history features, and observe."""
    e, a_prev, c = s[B0.e:B1.e], s[B0.a_prev:B1.a_prev], s[B0.c:B1.c]
    if flag == FLAG_NONPHYSICAL:
        done = max(done, 1)
    acc = s[B0.acc:B1.acc]
    s_v, s_f = score_ticks(trace, done, e, acc)
    last = trace[done - 1]
    res = s[B0.res:B1.res]
    _report(res, e, acc, last, (s_v, s_f, da2), flag, done)
    # the one definition of truncation: the episode's time is up and it did not terminate
    res[R.truncated] = 1.0 if flag == FLAG_OK and c[C.tick] >= e[E.max_ticks] else 0.0
    feat = s[B0.feat:B1.feat]
    if e[E.history] > 0.5:  # only the history observation shows them
        update_features(trace, done, e, feat)
    obs = s[B0.obs:B1.obs]
    fill_obs(last, a_prev, c[C.tick] * s[B0.g + G.dt] / e[E.duration], e, feat, c[C.d_hat], obs)
    if e[E.controller] > 0.5:  # only the controller kinds show them
        fill_controller_obs((c[C.y_prev], last[TR.velocity_measured], c[C.P1f], c[C.P2f],
                             c[C.F_f], last[TR.load_command]), c, s[B0.mp:B1.mp],
                            s[B0.g:B1.g], e, obs)


@_jit
def env_step(s, noise, j, n_ticks, a0, a1, trace, fuzzy=None):  # noqa: ANN001, ANN201
    """One environment step on block ``s``: map the action, run ``n_ticks`` ticks, score, observe.

    Rows ``j .. j + n_ticks - 1`` of ``noise`` are used. Writes the observation, the
    step's results (layout ``R``) and the episode accumulators (layout ``A``) into the
    block. The single environment's step; a batch steps in lanes (:func:`env_step_lanes`),
    with the same result bit for bit.
    """
    m_c, b_c, da2 = begin_step(s, a0, a1)
    tick0 = s[B0.c + C.tick]
    if fuzzy is None:
        flag = closed_loop(s, noise[j:j + n_ticks], n_ticks, m_c, b_c, trace)
    else:
        flag = closed_loop(s, noise[j:j + n_ticks], n_ticks, m_c, b_c, trace, True)
    finish_step(s, trace, int(s[B0.c + C.tick] - tick0), flag, da2)


@nb.njit(cache=True, parallel=True)
def env_step_blocks(S, NOISE, NIDX, n_ticks, ACT, TRACE, ACTIVE, fuzzy=None):  # noqa: ANN001, ANN201
    """:func:`env_step` for every active environment of a batch, in parallel."""
    if fuzzy is None:
        for k in nb.prange(S.shape[0]):
            if ACTIVE[k]:
                env_step(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k])
    else:
        for k in nb.prange(S.shape[0]):
            if ACTIVE[k]:
                env_step(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k], True)


@_jit
def env_step_blocks_serial(S, NOISE, NIDX, n_ticks, ACT, TRACE, ACTIVE, fuzzy=None):  # noqa: ANN001, ANN201
    """:func:`env_step_blocks` in one thread (small batches)."""
    for k in range(S.shape[0]):
        if ACTIVE[k]:
            if fuzzy is None:
                env_step(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k])
            else:
                env_step(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k], True)


# =============================================================================== lanes

#: Environments stepped together by one thread: each RK4 stage runs as a loop over the
#: lanes, which LLVM vectorizes (4 float64 per AVX2 register, two registers per stage
#: operation) and whose independent chains fill the pipeline. ``tests/test_kernel.py``
#: fails if :func:`rhs_lanes` loses its vector instructions.
LANES = 8
#: sensor-setting slots (the kernel's functions take the blocks as ``S``, shadowing the layout)
N_S = len(S)

# The lane work buffer ``W``: one flat float64 array of rows of LANES values, lane l of
# row r at W[r*LANES + l]. Flat, with constant offsets, so that LLVM sees that the rows
# do not overlap (row views of a 2-D array would hide it, and the loops stay scalar).
# The rows are the parts of the layout LANE_ROWS (hydro_env._layout), where each is
# described; a part of several rows is read through its own layout (P, X, C, G, S, OF, NZ, M).
_R = LANE_ROWS.start
W_P, W_X, W_Z, W_K, W_KSUM = _R.p, _R.x, _R.z, _R.k, _R.ksum
W_U, W_UL, W_D, W_H, W_N_SUB, W_STOP, W_TH = _R.u, _R.ul, _R.d, _R.h, _R.n_sub, _R.stop, _R.th
W_SQRT_DP_LIN = _R.sqrt_dp_lin
W_C, W_G, W_S, W_MP, W_OFF, W_IMP, W_NZ, W_Y = _R.c, _R.g, _R.s, _R.mp, _R.off, _R.imp, _R.nz, _R.y
W_VCMD, W_ACMD, W_FLD, W_MC, W_BC = _R.vcmd, _R.acmd, _R.fld, _R.mc, _R.bc
W_DECAY, W_EBAR, W_EBAR_DOT, W_TANH, W_UOUT = _R.decay, _R.ebar, _R.ebar_dot, _R.tanh, _R.uout
W_ROWS = LANE_ROWS.size
W_LEN = W_ROWS * LANES


@_inline
def sroot_select(dp: float, dp_lin: float, sqrt_dp_lin: float) -> float:
    """:func:`sroot` with its branches as selects and sqrt(dp_lin) given (the same value,
    bit for bit)."""
    r = math.sqrt(abs(dp))
    out = r if dp >= dp_lin else dp / sqrt_dp_lin
    return -r if dp <= -dp_lin else out


@_inline
def _held(value: float, rate: float, lo: float, hi: float) -> float:
    """:func:`_hold` as a select."""
    return 0.0 if (value >= hi and rate > 0.0) or (value <= lo and rate < 0.0) else rate


@_jit
def rhs_lanes(W):  # noqa: ANN001, ANN201
    """:func:`rhs` on every lane: the stage's state at rows W_Z.., the derivative into rows
    W_K...

    The same operations in the same order as :func:`rhs`, branches as selects, so every
    lane equals :func:`rhs` bit for bit. Its rows are constants: with them LLVM sees that
    the loads and stores do not overlap, and vectorizes the loops over the lanes (one
    compiled function, called at each stage, also compiles fast).
    """
    for l in range(LANES):  # the friction's tanh first: a loop of its own vectorizes
        W[W_TH * LANES + l] = fast_tanh(W[P.eta * LANES + l] * W[(W_Z + X.x2) * LANES + l])
    for l in range(LANES):
        x1, x2 = W[(W_Z + X.x1) * LANES + l], W[(W_Z + X.x2) * LANES + l]
        P1, P2 = W[(W_Z + X.P1) * LANES + l], W[(W_Z + X.P2) * LANES + l]
        PL, xv, vv = W[(W_Z + X.PL) * LANES + l], W[(W_Z + X.xv) * LANES + l], W[(W_Z + X.vv) * LANES + l]
        u_max = W[P.u_max * LANES + l]
        u_sat = min(max(W[W_U * LANES + l], -u_max), u_max)
        valve = W[P.valve_dynamics * LANES + l] > 0.5
        xv = xv if valve else u_sat
        Ps, Pt = W[P.Ps * LANES + l], W[P.Pt * LANES + l]
        dp_lin, kqx = W[P.dp_lin * LANES + l], W[P.kqx * LANES + l]
        sq = W[W_SQRT_DP_LIN * LANES + l]
        pos = xv >= 0.0  # valve_flows
        q1 = kqx * xv * sroot_select(Ps - P1 if pos else P1 - Pt, dp_lin, sq)
        q2 = kqx * xv * sroot_select(P2 - Pt if pos else Ps - P2, dp_lin, sq)
        qL = W[P.kqxL * LANES + l] * abs(W[W_UL * LANES + l]) * sroot_select(PL - Pt, dp_lin, sq)
        A1, A2, A_L = W[P.A1 * LANES + l], W[P.A2 * LANES + l], W[P.A_L * LANES + l]
        F_L = load_force(A_L, PL, Pt)
        m = W[P.m * LANES + l]
        d1 = (A1 * P1 - A2 * P2 - W[P.b1 * LANES + l] * x2 - F_L + m * W[P.g * LANES + l]
              - W[P.b3 * LANES + l] * W[W_TH * LANES + l]
              - W[W_D * LANES + l]) / m
        d2, d3, d4 = chamber_rates(x1, x2, P1, P2, (q1, q2, qL), (
            A1, A2, A_L, W[P.V01 * LANES + l], W[P.V02 * LANES + l], W[P.VL0 * LANES + l],
            W[P.Ct * LANES + l], W[P.beta_e * LANES + l]))
        wv = W[P.wv * LANES + l]
        d5 = vv if valve else 0.0
        d6 = (wv * wv * (u_sat - xv) - 2.0 * W[P.valve_damping * LANES + l] * wv * vv
              if valve else 0.0)
        W[(W_K + X.x1) * LANES + l] = x2
        W[(W_K + X.x2) * LANES + l] = d1
        W[(W_K + X.P1) * LANES + l] = _held(P1, d2, Pt, Ps)
        W[(W_K + X.P2) * LANES + l] = _held(P2, d3, Pt, Ps)
        W[(W_K + X.PL) * LANES + l] = _held(PL, d4, Pt, W[P.PL_max * LANES + l])
        W[(W_K + X.xv) * LANES + l] = d5
        W[(W_K + X.vv) * LANES + l] = d6


@_jit
def _stage(W, first, half):  # noqa: ANN001, ANN201
    """After k1, k2 or k3: the sum k1 + 2 k2 + 2 k3 so far (``first``: k1 starts it), and
    the next stage's state x + h/2 k (``half``) or x + h k."""
    for j in range(N_X):
        for l in range(LANES):
            k = W[(W_K + j) * LANES + l]
            W[(W_KSUM + j) * LANES + l] = k if first else W[(W_KSUM + j) * LANES + l] + 2.0 * k
            a = 0.5 * W[W_H * LANES + l] if half else W[W_H * LANES + l]
            W[(W_Z + j) * LANES + l] = W[(W_X + j) * LANES + l] + a * k


@_jit
def _stage_last(W, i):  # noqa: ANN001, ANN201
    """After k4: x + h/6 (k1 + 2 k2 + 2 k3 + k4) on the lanes whose substep ``i`` this is
    (summed in the order :func:`rk4_substeps` sums, so the same value bit for bit)."""
    for j in range(N_X):
        for l in range(LANES):
            h6 = W[W_H * LANES + l] / 6.0
            x = W[(W_X + j) * LANES + l]
            new = x + h6 * (W[(W_KSUM + j) * LANES + l] + W[(W_K + j) * LANES + l])
            W[(W_X + j) * LANES + l] = new if i < W[W_N_SUB * LANES + l] else x


@_jit
def project_lanes(W, i):  # noqa: ANN001, ANN201
    """:func:`project` on the lanes whose substep ``i`` this is (i < their W_N_SUB); where
    it is at an end stop, W_STOP becomes 1."""
    for l in range(LANES):
        live = i < W[W_N_SUB * LANES + l]
        x1, x2 = W[(W_X + X.x1) * LANES + l], W[(W_X + X.x2) * LANES + l]
        x_min, x_max = W[P.x_min * LANES + l], W[P.x_max * LANES + l]
        lo = x1 <= x_min
        hi = (not lo) and x1 >= x_max
        W[(W_X + X.x2) * LANES + l] = max(x2, 0.0) if lo else (min(x2, 0.0) if hi else x2)
        W[(W_X + X.x1) * LANES + l] = x_min if lo else (x_max if hi else x1)
        W[W_STOP * LANES + l] = 1.0 if live and (lo or hi) else W[W_STOP * LANES + l]
        Pt = W[P.Pt * LANES + l]
        for j, top in ((X.P1, P.Ps), (X.P2, P.Ps), (X.PL, P.PL_max)):
            W[(W_X + j) * LANES + l] = min(max(W[(W_X + j) * LANES + l], Pt),
                                           W[top * LANES + l])
        xv, u_max = W[(W_X + X.xv) * LANES + l], W[P.u_max * LANES + l]
        at = W[P.valve_dynamics * LANES + l] > 0.5 and abs(xv) >= u_max
        W[(W_X + X.xv) * LANES + l] = math.copysign(u_max, xv) if at else xv
        W[(W_X + X.vv) * LANES + l] = 0.0 if at else W[(W_X + X.vv) * LANES + l]


@_jit
def rk4_lanes(W, n_max):  # noqa: ANN001, ANN201
    """:func:`rk4_substeps` on every lane: lane l takes W_N_SUB[l] steps of W_H[l] (the
    lanes with fewer keep their state over the rest of the ``n_max``)."""
    for i in range(n_max):
        for j in range(N_X * LANES):  # the first stage's state is the state
            W[W_Z * LANES + j] = W[W_X * LANES + j]
        rhs_lanes(W)
        _stage(W, True, True)
        rhs_lanes(W)
        _stage(W, False, True)
        rhs_lanes(W)
        _stage(W, False, False)
        rhs_lanes(W)
        _stage_last(W, i)
        project_lanes(W, i)


@_jit
def measure_lanes(W):  # noqa: ANN001, ANN201
    """:func:`measure` on every lane: from the plant state (W_X) and the tick's normals
    (W_NZ) into the measurements (W_Y), updating the filter states in W_C."""
    for l in range(LANES):
        sp, c = W_S * LANES + l, W_C * LANES + l  # + slot*LANES: a slot of lane l
        x1 = W[(W_X + X.x1) * LANES + l]
        noise = W[sp + S.noise * LANES] > 0.5
        res = W[sp + S.pos_resolution * LANES]
        yn = x1 + W[sp + S.pos_noise_std * LANES] * W[(W_NZ + NZ.x1) * LANES + l]
        yn = res * np.rint(yn / res) if res > 0.0 else yn
        p_std = W[sp + S.pressure_noise_std * LANES]
        P1m = W[(W_X + X.P1) * LANES + l]
        P2m = W[(W_X + X.P2) * LANES + l]
        PLm = W[(W_X + X.PL) * LANES + l]
        P1n = P1m + W[(W_OFF + OF.P1) * LANES + l] + p_std * W[(W_NZ + NZ.P1) * LANES + l]
        P2n = P2m + W[(W_OFF + OF.P2) * LANES + l] + p_std * W[(W_NZ + NZ.P2) * LANES + l]
        PLn = PLm + W[(W_OFF + OF.PL) * LANES + l] + p_std * W[(W_NZ + NZ.PL) * LANES + l]
        y = yn if noise else x1
        P1m = P1n if noise else P1m
        P2m = P2n if noise else P2m
        PLm = PLn if noise else PLm
        Fm = load_force(W[(W_MP + P.A_L) * LANES + l], PLm, W[(W_MP + P.Pt) * LANES + l])
        dt = W[(W_G + G.dt) * LANES + l]
        first = W[c + C.started * LANES] < 0.5  # start every filter on its first sample
        W[c + C.started * LANES] = 1.0
        y_prev = y - W[c + C.v0 * LANES] * dt if first else W[c + C.y_prev * LANES]
        P1f = P1m if first else W[c + C.P1f * LANES]
        P2f = P2m if first else W[c + C.P2f * LANES]
        F_f = Fm if first else W[c + C.F_f * LANES]
        F_prev = Fm if first else W[c + C.F_prev * LANES]
        raw = (y - y_prev) / dt  # velocity: backward difference, then Butterworth (DF2T)
        W[c + C.y_prev * LANES] = y
        v_m = W[sp + S.vb0 * LANES] * raw + W[c + C.z1 * LANES]
        W[c + C.z1 * LANES] = (W[sp + S.vb1 * LANES] * raw - W[sp + S.va1 * LANES] * v_m
                               + W[c + C.z2 * LANES])
        W[c + C.z2 * LANES] = W[sp + S.vb2 * LANES] * raw - W[sp + S.va2 * LANES] * v_m
        P1f = P1f + (1.0 - W[sp + S.a_p * LANES]) * (P1m - P1f)  # 1st-order low-passes
        P2f = P2f + (1.0 - W[sp + S.a_p * LANES]) * (P2m - P2f)
        F_f = F_f + (1.0 - W[sp + S.a_f * LANES]) * (Fm - F_f)
        rate = (F_f - F_prev) / dt
        F_rate = W[c + C.F_rate * LANES]
        F_rate = F_rate + (1.0 - W[sp + S.a_r * LANES]) * (rate - F_rate)
        W[c + C.P1f * LANES], W[c + C.P2f * LANES] = P1f, P2f
        W[c + C.F_f * LANES], W[c + C.F_prev * LANES], W[c + C.F_rate * LANES] = F_f, F_f, F_rate
        W[(W_Y + M.x1) * LANES + l], W[(W_Y + M.x2) * LANES + l] = y, v_m
        W[(W_Y + M.P1) * LANES + l], W[(W_Y + M.P2) * LANES + l] = P1f, P2f
        W[(W_Y + M.F_L) * LANES + l], W[(W_Y + M.F_rate) * LANES + l] = F_f, F_rate


@_jit
def impedance_lanes(W):  # noqa: ANN001, ANN201
    """:func:`impedance_rule` on the lanes whose impedance runs (W_IMP): ebar and its rate
    into W_EBAR, W_EBAR_DOT (unchanged ebar and 0 elsewhere). W_DECAY holds the tick's
    exp(-dt b_c/m_c), computed before (libm's exp, a call per lane)."""
    for l in range(LANES):
        c = W_C * LANES + l
        ebar = W[c + C.ebar * LANES]
        F_Ld = W[W_FLD * LANES + l]
        err = W[(W_Y + M.F_L) * LANES + l] - F_Ld
        delta = W[(W_G + G.delta_frac) * LANES + l] * F_Ld
        e_F = err - min(max(err, -delta), delta)
        target = e_F / W[W_BC * LANES + l]
        ebar_new = target + (ebar - target) * W[W_DECAY * LANES + l]
        on = W[W_IMP * LANES + l] > 0.5
        rate = (ebar_new - ebar) / W[(W_G + G.dt) * LANES + l]
        out = ebar_new if on else ebar
        W[c + C.ebar * LANES] = out
        W[W_EBAR * LANES + l] = out
        W[W_EBAR_DOT * LANES + l] = rate if on else 0.0


@_jit
def edobc_lanes(W):  # noqa: ANN001, ANN201
    """:func:`edobc` on every lane: tracking v_adj = v_cmd - ebar with the acceleration
    a_cmd - ebar'; the saturated command into W_UOUT, the states in W_C. W_TANH holds
    tanh(eta*x2) of the measured velocity, computed before (libm's, a call per lane)."""
    for l in range(LANES):
        c, g, mp = W_C * LANES + l, W_G * LANES + l, W_MP * LANES + l
        y0, y1 = W[(W_Y + M.x1) * LANES + l], W[(W_Y + M.x2) * LANES + l]
        y2, y3 = W[(W_Y + M.P1) * LANES + l], W[(W_Y + M.P2) * LANES + l]
        ebar = W[W_EBAR * LANES + l]
        xs_dot = W[W_VCMD * LANES + l] - ebar
        xs_ddot = W[W_ACMD * LANES + l] - W[W_EBAR_DOT * LANES + l]
        x2_tilde = y1 - xs_dot
        s_ = x2_tilde + W[g + G.lam * LANES] * W[c + C.integral * LANES]  # Eq. 35
        A1, A2, m = W[mp + P.A1 * LANES], W[mp + P.A2 * LANES], W[mp + P.m * LANES]
        x3bar = y2 - A2 / A1 * y3
        b2_model = W[g + G.load_model * LANES] > 0.5  # _load_term
        load = (W[c + C.b2_hat * LANES] * y1 * y1 if y1 >= 0.0 else 0.0) if b2_model else \
            W[(W_Y + M.F_L) * LANES + l]
        tanh_x2 = W[W_TANH * LANES + l]
        # virtual_control (Eq. 37)
        alpha3 = (W[c + C.b1_hat * LANES] * y1 + load - m * W[mp + P.g * LANES]
                  + W[c + C.b3_hat * LANES] * tanh_x2 + W[c + C.d_hat * LANES]
                  + m * (xs_ddot - W[g + G.lam * LANES] * x2_tilde - W[g + G.c1 * LANES] * s_)
                  ) / A1
        prev = W[c + C.alpha3_prev * LANES]
        prev = alpha3 if math.isnan(prev) else prev
        raw_rate = (alpha3 - prev) / W[g + G.dt * LANES]
        a3d = W[c + C.alpha3_dot * LANES]
        a3d = a3d + (1.0 - W[g + G.a_alpha_dot * LANES]) * (raw_rate - a3d)
        W[c + C.alpha3_dot * LANES] = a3d
        W[c + C.alpha3_prev * LANES] = alpha3
        z3 = x3bar - alpha3
        # valve_command (Eqs. 48-49)
        alpha = A2 / A1
        x1 = min(max(y0, W[mp + P.x_min * LANES]), W[mp + P.x_max * LANES])
        beta = W[mp + P.beta_e * LANES]
        h1 = beta / (W[mp + P.V01 * LANES] + A1 * x1)  # Eq. 11
        h2 = beta / (W[mp + P.V02 * LANES] - A2 * x1)  # Eq. 12
        f1 = h1 * A1 + alpha * h2 * A2  # Eq. 18
        f2 = h1 + alpha * h2  # Eq. 19
        u_b = (f1 * y1 + f2 * W[mp + P.Ct * LANES] * (y2 - y3) + a3d - W[g + G.c2 * LANES] * z3
               - W[g + G.k3 * LANES] / W[g + G.k2 * LANES] * A1 / m * s_)
        dp_min = W[g + G.dp_min * LANES]
        Ps, Pt = W[mp + P.Ps * LANES], W[mp + P.Pt * LANES]
        pos = u_b >= 0.0
        g1 = math.sqrt(max(Ps - y2 if pos else y2 - Pt, dp_min))
        g2 = math.sqrt(max(y3 - Pt if pos else Ps - y3, dp_min))
        f3 = h1 * g1 + alpha * h2 * g2  # Eq. 20
        u_free = u_b / (W[mp + P.kqx * LANES] * f3)
        # adapt: observer (Eq. 27), adaptation (Eqs. 29-32, 41-44), anti-windup integral
        dt = W[g + G.dt * LANES]
        x2p_tilde = y1 - W[c + C.x2p_hat * LANES]
        W[c + C.x2p_hat * LANES] = W[c + C.x2p_hat * LANES] + dt * (
            A1 * x3bar - W[c + C.b1_hat * LANES] * y1 - load + m * W[mp + P.g * LANES]
            - W[c + C.b3_hat * LANES] * tanh_x2 - W[c + C.d_hat * LANES]
            + W[g + G.w1 * LANES] * x2p_tilde) / m
        e_a = x2p_tilde + s_ / W[g + G.k2 * LANES]
        W[c + C.b1_hat * LANES] = min(max(
            W[c + C.b1_hat * LANES] - dt * W[g + G.k11 * LANES] / m * y1 * e_a,
            W[g + G.b1_bounds_lo * LANES]), W[g + G.b1_bounds_hi * LANES])
        sg_x2sq = y1 * y1 if y1 >= 0.0 else 0.0
        b2_new = min(max(W[c + C.b2_hat * LANES] - dt * W[g + G.k12 * LANES] / m * sg_x2sq * e_a,
                         W[g + G.b2_bounds_lo * LANES]), W[g + G.b2_bounds_hi * LANES])
        W[c + C.b2_hat * LANES] = b2_new if b2_model else W[c + C.b2_hat * LANES]
        W[c + C.b3_hat * LANES] = min(max(
            W[c + C.b3_hat * LANES] - dt * W[g + G.k13 * LANES] / m * tanh_x2 * e_a,
            W[g + G.b3_bounds_lo * LANES]), W[g + G.b3_bounds_hi * LANES])
        W[c + C.d_hat * LANES] = min(max(
            W[c + C.d_hat * LANES] - dt * W[g + G.k14 * LANES] / m * e_a,
            W[g + G.d_bounds_lo * LANES]), W[g + G.d_bounds_hi * LANES])
        u_max = W[mp + P.u_max * LANES]
        saturated = (u_free > u_max and x2_tilde < 0.0) or (u_free < -u_max and x2_tilde > 0.0)
        lim = W[g + G.integral_limit * LANES]
        integral = W[c + C.integral * LANES]
        W[c + C.integral * LANES] = integral if saturated else min(max(integral + dt * x2_tilde,
                                                                       -lim), lim)
        W[W_UOUT * LANES + l] = min(max(u_free, -u_max), u_max)


@_inline
def _lane_slots(W, block, first_row, part, n, l):  # noqa: ANN001, ANN201
    """Copy ``n`` slots of a block (from ``part``) into lane l of W from row ``first_row``."""
    for r in range(n):
        W[(first_row + r) * LANES + l] = block[part + r]


@_inline
def _block_slots(W, block, first_row, part, n, l):  # noqa: ANN001, ANN201
    """The inverse of :func:`_lane_slots`: lane l of W back into the block."""
    for r in range(n):
        block[part + r] = W[(first_row + r) * LANES + l]


@_jit
def closed_loop_lanes(S, rows, NOISE, NIDX, n_ticks, MB, TRACE, W, lane_out, fuzzy=None):  # noqa: ANN001, ANN201
    """:func:`closed_loop` on up to LANES blocks in lock-step: ``S[rows[l]]`` is lane l
    (``rows[l]`` < 0: an empty lane, which computes a copy of lane 0 and is never written).

    The sensors, the impedance rule, EDOBC (:func:`measure_lanes`, :func:`impedance_lanes`,
    :func:`edobc_lanes`) and the plants (:func:`rk4_lanes`) run as loops over the lanes;
    the commands' profiles, libm's exp and tanh, an in-loop table and the trace rows
    lane by lane. ``MB[l]`` holds lane l's (m_c, b_c); lane l reads noise rows
    ``NIDX[rows[l]]``... of ``NOISE[rows[l]]`` and writes ``TRACE[rows[l]]``. ``W`` is the
    work buffer (:data:`W_LEN`), ``lane_out`` the pair of int64 arrays ``(flags, done)``: on
    return ``flags[l]`` is the lane's flag and ``done[l]`` its ticks run: a lane that turns
    non-physical stops there (its block as :func:`closed_loop` leaves it), the others go on.
    """
    flags, done = lane_out
    first = rows[0]
    n_max = 0
    for l in range(LANES):
        k = rows[l] if rows[l] >= 0 else first
        b = S[k]
        _lane_slots(W, b, W_P, B0.p, len(P), l)
        _lane_slots(W, b, W_X, B0.x, N_X, l)
        _lane_slots(W, b, W_C, B0.c, len(C), l)
        _lane_slots(W, b, W_G, B0.g, len(G), l)
        _lane_slots(W, b, W_S, B0.s, N_S, l)
        _lane_slots(W, b, W_MP, B0.mp, len(P), l)
        _lane_slots(W, b, W_OFF, B0.off, len(OF), l)
        W[W_IMP * LANES + l] = b[B0.impedance]
        W[W_MC * LANES + l], W[W_BC * LANES + l] = MB[l, 0], MB[l, 1]
        W[W_SQRT_DP_LIN * LANES + l] = math.sqrt(b[B0.p + P.dp_lin])
        n_sub = int(b[B0.n_sub])
        W[W_N_SUB * LANES + l] = n_sub
        W[W_H * LANES + l] = b[B0.g + G.dt] / n_sub
        n_max = max(n_max, n_sub)
        flags[l] = FLAG_OK
        done[l] = 0
    for i in range(n_ticks):
        for l in range(LANES):  # the tick's inputs, lane by lane
            k = rows[l] if rows[l] >= 0 else first
            b = S[k]
            j = NIDX[k] + i
            for q in range(len(NZ)):
                W[(W_NZ + q) * LANES + l] = NOISE[k, j, q]
            t = W[(W_C + C.tick) * LANES + l] * W[(W_G + G.dt) * LANES + l]
            v_cmd, a_cmd, _ = profile_eval(b[B0.vel:B1.vel], t)
            W[W_VCMD * LANES + l], W[W_ACMD * LANES + l] = v_cmd, a_cmd
            W[W_UL * LANES + l] = profile_eval(b[B0.load:B1.load], t)[0]
            W[W_D * LANES + l] = profile_eval(b[B0.dist:B1.dist], t)[0]
            W[W_FLD * LANES + l] = nominal_load_force(v_cmd, b[B0.g + G.b2_nominal],
                                                      b[B0.g + G.f_ld_max])
        measure_lanes(W)  # 1. sensors
        for l in range(LANES):  # an in-loop table, libm's exp and tanh: lane by lane
            k = rows[l] if rows[l] >= 0 else first
            b = S[k]
            if b[B0.in_loop_table] > 0.5:
                if fuzzy is None:
                    raise ValueError("a block with an in-loop table needs fuzzy=True")
                W[W_MC * LANES + l], W[W_BC * LANES + l] = _fuzzy.decide(
                    b[B0.fz:B1.fz], W[W_VCMD * LANES + l],
                    W[(W_Y + M.F_L) * LANES + l] - W[W_FLD * LANES + l], W[(W_Y + M.F_rate) * LANES + l],
                    b[B0.scratch:B1.scratch])
            W[W_DECAY * LANES + l] = math.exp(-W[(W_G + G.dt) * LANES + l] * W[W_BC * LANES + l]
                                              / W[W_MC * LANES + l])
            W[W_TANH * LANES + l] = math.tanh(W[(W_MP + P.eta) * LANES + l]
                                              * W[(W_Y + M.x2) * LANES + l])
        impedance_lanes(W)  # 2. the impedance rule
        edobc_lanes(W)  # 3. EDOBC
        for l in range(LANES):  # 4. the trace rows
            k = rows[l]
            if k >= 0 and flags[l] != FLAG_NONPHYSICAL:
                _record_lane(TRACE[k, i], W, l)
            W[W_U * LANES + l] = W[W_UOUT * LANES + l]
            W[W_STOP * LANES + l] = 0.0
        rk4_lanes(W, n_max)  # 5. the plants
        for l in range(LANES):
            k = rows[l]
            if k < 0 or flags[l] == FLAG_NONPHYSICAL:
                continue
            if W[W_STOP * LANES + l] > 0.5:
                flags[l] = FLAG_STOP
            W[(W_C + C.tick) * LANES + l] += 1.0
            done[l] += 1
            finite = True
            for j in range(N_X):
                finite = finite and math.isfinite(W[(W_X + j) * LANES + l])
            if not finite:  # this lane stops here: its block as the scalar kernel leaves it
                flags[l] = FLAG_NONPHYSICAL
                _block_slots(W, S[k], W_X, B0.x, N_X, l)
                _block_slots(W, S[k], W_C, B0.c, len(C), l)
    for l in range(LANES):
        k = rows[l]
        if k >= 0 and flags[l] != FLAG_NONPHYSICAL:
            _block_slots(W, S[k], W_X, B0.x, N_X, l)
            _block_slots(W, S[k], W_C, B0.c, len(C), l)


@_inline
def _record_lane(row, W, l):  # noqa: ANN001, ANN201
    """:func:`record` of lane l: the trace row of the tick (the true plant at its start)."""
    t = W[(W_C + C.tick) * LANES + l] * W[(W_G + G.dt) * LANES + l]
    row[TR.t] = t
    row[TR.velocity_command] = W[W_VCMD * LANES + l]
    row[TR.velocity_adjusted] = W[W_VCMD * LANES + l] - W[W_EBAR * LANES + l]
    row[TR.velocity] = W[(W_X + X.x2) * LANES + l]
    row[TR.load_force] = load_force(W[(W_P + P.A_L) * LANES + l], W[(W_X + X.PL) * LANES + l],
                                    W[(W_P + P.Pt) * LANES + l])
    row[TR.load_force_nominal] = W[W_FLD * LANES + l]
    row[TR.valve] = W[W_UOUT * LANES + l]
    row[TR.position] = W[(W_X + X.x1) * LANES + l]
    row[TR.p1] = W[(W_X + X.P1) * LANES + l]
    row[TR.p2] = W[(W_X + X.P2) * LANES + l]
    row[TR.p_load] = W[(W_X + X.PL) * LANES + l]
    row[TR.load_force_measured] = W[(W_Y + M.F_L) * LANES + l]
    row[TR.load_force_rate_measured] = W[(W_Y + M.F_rate) * LANES + l]
    row[TR.velocity_measured] = W[(W_Y + M.x2) * LANES + l]
    row[TR.velocity_adjustment] = W[W_EBAR * LANES + l]
    row[TR.load_command] = W[W_UL * LANES + l]
    row[TR.acceleration_command] = W[W_ACMD * LANES + l]


@_jit
def env_step_lanes(S, rows, NOISE, NIDX, n_ticks, ACT, TRACE, fuzzy=None):  # noqa: ANN001, ANN201
    """:func:`env_step` on up to LANES blocks in lock-step (``rows`` as in
    :func:`closed_loop_lanes`); each block ends as :func:`env_step` leaves it, bit for bit."""
    W = np.zeros(W_LEN)
    MB = np.empty((LANES, 2))
    da2 = np.zeros(LANES)
    flags = np.zeros(LANES, dtype=np.int64)
    done = np.zeros(LANES, dtype=np.int64)
    for l in range(LANES):
        k = rows[l]
        if k >= 0:
            MB[l, 0], MB[l, 1], da2[l] = begin_step(S[k], ACT[k, 0], ACT[k, 1])
    if fuzzy is None:
        closed_loop_lanes(S, rows, NOISE, NIDX, n_ticks, MB, TRACE, W, (flags, done))
    else:
        closed_loop_lanes(S, rows, NOISE, NIDX, n_ticks, MB, TRACE, W, (flags, done), True)
    for l in range(LANES):
        k = rows[l]
        if k >= 0:
            finish_step(S[k], TRACE[k], done[l], flags[l], da2[l])


@_jit
def lane_rows(S, ACTIVE):  # noqa: ANN001, ANN201
    """The active environments in groups of LANES: shape (groups, LANES), -1 where empty.

    Ordered by their RK4 substeps per tick (stable), so that a group's lanes take the
    same number (a randomized plant may need more); the grouping changes no result.
    """
    n_active = 0
    n_max = 0
    for k in range(ACTIVE.shape[0]):
        if ACTIVE[k]:
            n_active += 1
            n_max = max(n_max, int(S[k, B0.n_sub]))
    n_groups = (n_active + LANES - 1) // LANES
    rows = np.full((n_groups, LANES), -1, dtype=np.int64)
    i = 0
    for n_sub in range(1, n_max + 1):  # a stable counting sort on the substeps
        for k in range(ACTIVE.shape[0]):
            if ACTIVE[k] and int(S[k, B0.n_sub]) == n_sub:
                rows[i // LANES, i % LANES] = k
                i += 1
    # the groups interleaved from both ends (first, last, second, ...), so that the threads'
    # equal shares of a parallel loop mix the groups with few substeps and with many
    order = np.empty(n_groups, dtype=np.int64)
    for i in range(n_groups):
        order[i] = i // 2 if i % 2 == 0 else n_groups - 1 - i // 2
    return rows[order]


#: A group with at most this many running lanes steps them one by one (:func:`env_step`):
#: the vectorized parts cost all LANES lanes whether they run or not, so a nearly empty
#: group (a batch smaller than LANES, or its last group) is faster in the scalar kernel.
SCALAR_GROUP_MAX = 3


@_jit
def step_group(S, rows, NOISE, NIDX, n_ticks, ACT, TRACE, fuzzy=None):  # noqa: ANN001, ANN201
    """One group of :func:`lane_rows`: in lanes, or one by one if it is nearly empty (the
    same results either way)."""
    running = 0
    for l in range(LANES):
        running += rows[l] >= 0
    if running > SCALAR_GROUP_MAX:
        if fuzzy is None:
            env_step_lanes(S, rows, NOISE, NIDX, n_ticks, ACT, TRACE)
        else:
            env_step_lanes(S, rows, NOISE, NIDX, n_ticks, ACT, TRACE, True)
        return
    for l in range(LANES):
        k = rows[l]
        if k >= 0:
            if fuzzy is None:
                env_step(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k])
            else:
                env_step(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k], True)


@nb.njit(cache=True, parallel=True)
def env_step_blocks_lanes(S, NOISE, NIDX, n_ticks, ACT, TRACE, ACTIVE, fuzzy=None):  # noqa: ANN001, ANN201
    """:func:`env_step_blocks` in lanes: the active environments in groups of LANES, the
    groups in parallel threads."""
    rows = lane_rows(S, ACTIVE)
    if fuzzy is None:
        for g in nb.prange(rows.shape[0]):
            step_group(S, rows[g], NOISE, NIDX, n_ticks, ACT, TRACE)
    else:
        for g in nb.prange(rows.shape[0]):
            step_group(S, rows[g], NOISE, NIDX, n_ticks, ACT, TRACE, True)


@_jit
def env_step_blocks_lanes_serial(S, NOISE, NIDX, n_ticks, ACT, TRACE, ACTIVE, fuzzy=None):  # noqa: ANN001, ANN201
    """:func:`env_step_blocks_lanes` in one thread."""
    rows = lane_rows(S, ACTIVE)
    for g in range(rows.shape[0]):
        if fuzzy is None:
            step_group(S, rows[g], NOISE, NIDX, n_ticks, ACT, TRACE)
        else:
            step_group(S, rows[g], NOISE, NIDX, n_ticks, ACT, TRACE, True)


# =============================================================================== cache key


#: the sources compiled into the kernel besides this file, whose edits numba's cache
#: does not see (it stamps a cached function with its own file only)
COMPILED_IN = (_fuzzy.__file__, _formulas.__file__)
#: what every compiled function's on-disk cache is keyed on, beyond numba's own key
CACHE_KEY = (SIGNATURE, hashlib.sha256(b"".join(
    Path(f).read_bytes() for f in COMPILED_IN)).hexdigest()[:16])


def cache_key() -> int:
    """Key every cached function of this module on :data:`CACHE_KEY` too; returns how many.

    numba keys a cached function on its own bytecode and its own file's time stamp, not on
    the global constants it reads (the layouts' indices) nor on the functions of other
    files it calls (:mod:`hydro_env._fuzzy`, :mod:`hydro_env.formulas`), so a changed
    layout or formula would otherwise load stale machine code. numba has no public hook
    for this: the one private access is here, to ``Dispatcher._cache._index_key``, and
    ``tests/test_kernel.py`` fails if a numba release moves it.
    """
    keyed_count = 0
    for obj in list(globals().values()):
        if not isinstance(obj, Dispatcher) or obj.py_func.__module__ != __name__:
            continue
        cache: Any = getattr(obj, "_cache", None)
        index_key = getattr(cache, "_index_key", None)
        if index_key is None:  # not cached, or a numba that keys otherwise (the test says)
            continue

        def keyed(sig, codegen, _orig=index_key):  # noqa: ANN001, ANN202
            return (_orig(sig, codegen), CACHE_KEY)

        cache._index_key = keyed
        keyed_count += 1
    return keyed_count


KEYED = cache_key()
