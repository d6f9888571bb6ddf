"""Compiled hot path (numba): plant substeps, sensors, EDOBC and impedance rule.

One call advances one or many actuators by N control ticks. Every function
here mirrors a reference function (named in its docstring) operation for
operation, so that the two agree to rounding; ``tests/test_kernel.py`` checks it.
Array layouts: :mod:`hydro_env._layout`.
"""

from __future__ import annotations

import math

import numba as nb
import numpy as np

from . import _fuzzy
from ._layout import (
    A_EADJ2,
    A_EV2,
    A_N,
    A_NOUT,
    A_REWARD,
    A_STEPS,
    A_U2,
    A_VIOL2,
    A_VIOLMAX,
    B_ACC,
    B_APREV,
    B_C,
    B_DIST,
    B_E,
    B_FZ,
    B_GP,
    B_IMP,
    B_LOAD,
    B_MP,
    B_NSUB,
    B_OBS,
    B_OFF,
    B_P,
    B_RES,
    B_USEFZ,
    B_VEL,
    B_X,
    C_ADOT,
    C_APREV,
    C_B1H,
    C_B2H,
    C_B3H,
    C_DH,
    C_EBAR,
    C_FF,
    C_FPREV,
    C_FRATE,
    C_INT,
    C_P1F,
    C_P2F,
    C_STARTED,
    C_TICK,
    C_V0,
    C_X2P,
    C_YPREV,
    C_Z1,
    C_Z2,
    E_AMAX,
    E_BCMAX,
    E_BCMIN,
    E_DELTAFRAC,
    E_DFLMAX,
    E_DFLOOR,
    E_DFMAX,
    E_DFMIN,
    E_DURATION,
    E_LOGACT,
    E_MCMAX,
    E_MCMIN,
    E_PENALTY,
    E_SAT,
    E_UMAX,
    E_VMAX,
    E_VMIN,
    E_VREF,
    E_WA,
    E_WF,
    E_WV,
    FLAG_NONPHYSICAL,
    FLAG_OK,
    FLAG_STOP,
    G_AAD,
    G_B1HI,
    G_B1LO,
    G_B2HI,
    G_B2LO,
    G_B2NOM,
    G_B3HI,
    G_B3LO,
    G_C1,
    G_C2,
    G_DELTA,
    G_DHI,
    G_DLO,
    G_DPMIN,
    G_DT,
    G_FLDMAX,
    G_ILIM,
    G_K2,
    G_K3,
    G_K11,
    G_K12,
    G_K13,
    G_K14,
    G_LAM,
    G_LOADMODEL,
    G_W1,
    N_BLOCK,
    N_X,
    O_ACC,
    O_APREV0,
    O_APREV1,
    O_BAND,
    O_DFC,
    O_DFDT,
    O_EADJ,
    O_EBAR,
    O_EV,
    O_FLD,
    O_TIME,
    O_VALVE,
    O_VC,
    P_A1,
    P_A2,
    P_AL,
    P_B1,
    P_B3,
    P_BETA,
    P_CT,
    P_DPLIN,
    P_ETA,
    P_G,
    P_KQX,
    P_KQXL,
    P_M,
    P_PLMAX,
    P_PS,
    P_PT,
    P_UMAX,
    P_V01,
    P_V02,
    P_VALVE,
    P_VL0,
    P_WV,
    P_XMAX,
    P_XMIN,
    P_ZETA,
    R_ACTION,
    R_COST,
    R_FL,
    R_FLAG,
    R_FLD,
    R_FORCE,
    R_REWARD,
    R_TICKS,
    R_U,
    R_V,
    R_VADJ,
    R_VCMD,
    R_VEL,
    S_A1,
    S_A2,
    S_AF,
    S_AP,
    S_AR,
    S_B0,
    S_B1,
    S_B2,
    S_NOISE,
    S_POSSTD,
    S_PSTD,
    S_RES,
    TR_ACMD,
    TR_EBAR,
    TR_FL,
    TR_FLD,
    TR_FLM,
    TR_FRATE,
    TR_P1,
    TR_P2,
    TR_PL,
    TR_T,
    TR_U,
    TR_UL,
    TR_V,
    TR_VADJ,
    TR_VCMD,
    TR_VM,
    TR_X,
)

_jit = nb.njit(cache=True, fastmath=False, error_model="numpy")


@_jit
def sroot(dp: float, dp_lin: float) -> float:
    """Mirror of :func:`hydro_env.plant.sroot`."""
    if dp >= dp_lin:
        return math.sqrt(dp)
    if dp <= -dp_lin:
        return -math.sqrt(-dp)
    return dp / math.sqrt(dp_lin)


@_jit
def fast_tanh(y: float) -> float:
    """tanh(y) as 1 - 2/(exp(2y) + 1): one exp and one division.

    About 3x faster than libm's tanh inside the RK4 chain (it was 2/3 of a
    substep's cost), and within 2 ulp of 1.0 (4.4e-16) of ``math.tanh``
    (``tests/test_kernel.py``), which is all the friction term b3*tanh(eta*x2)
    needs. Saturates correctly: exp overflow gives 1, underflow gives -1.
    """
    return 1.0 - 2.0 / (math.exp(2.0 * y) + 1.0)


@_jit
def _hold(value: float, rate: float, lo: float, hi: float) -> float:
    if value >= hi and rate > 0.0:
        return 0.0
    if value <= lo and rate < 0.0:
        return 0.0
    return rate


@_jit
def rhs(x1, x2, P1, P2, PL, xv, vv, u, u_load, d, p):  # noqa: ANN001, ANN201
    """Mirror of :func:`hydro_env.plant.rhs`; returns the 7 derivatives as a tuple.

    The one difference: tanh is :func:`fast_tanh` (equal to rounding).
    """
    u_max = p[P_UMAX]
    u_sat = min(max(u, -u_max), u_max)
    valve = p[P_VALVE] > 0.5
    if not valve:
        xv = u_sat
    kqx = p[P_KQX]
    dp_lin = p[P_DPLIN]
    Ps = p[P_PS]
    Pt = p[P_PT]
    if xv >= 0.0:
        q1 = kqx * xv * sroot(Ps - P1, dp_lin)
        q2 = kqx * xv * sroot(P2 - Pt, dp_lin)
    else:
        q1 = kqx * xv * sroot(P1 - Pt, dp_lin)
        q2 = kqx * xv * sroot(Ps - P2, dp_lin)
    qL = p[P_KQXL] * abs(u_load) * sroot(PL - Pt, dp_lin)
    A1 = p[P_A1]
    A2 = p[P_A2]
    AL = p[P_AL]
    F_L = AL * (PL - Pt)  # plant.load_force: the load piston's other side at tank
    V1 = p[P_V01] + A1 * x1
    V2 = p[P_V02] - A2 * x1
    VL = p[P_VL0] - AL * x1
    leak = p[P_CT] * (P1 - P2)
    m = p[P_M]
    beta = p[P_BETA]
    d0 = x2
    d1 = (A1 * P1 - A2 * P2 - p[P_B1] * x2 - F_L + m * p[P_G]
          - p[P_B3] * fast_tanh(p[P_ETA] * x2) - d) / m
    d2 = beta / V1 * (q1 - A1 * x2 - leak)
    d3 = beta / V2 * (-q2 + A2 * x2 + leak)
    d4 = beta / VL * (AL * x2 - qL)
    d5 = 0.0
    d6 = 0.0
    if valve:
        wv = p[P_WV]
        d5 = vv
        d6 = wv * wv * (u_sat - xv) - 2.0 * p[P_ZETA] * wv * vv
    d2 = _hold(P1, d2, Pt, Ps)
    d3 = _hold(P2, d3, Pt, Ps)
    d4 = _hold(PL, d4, Pt, p[P_PLMAX])
    return d0, d1, d2, d3, d4, d5, d6


@_jit
def rk4_substeps(x, u, u_load, d, h, n, p):  # noqa: ANN001, ANN201
    """``n`` RK4 steps of :func:`hydro_env.plant.rk4_step` on ``x`` in place; True if at a stop."""
    at_stop = False
    valve = p[P_VALVE] > 0.5
    for _ in range(n):
        a0, a1, a2, a3, a4, a5, a6 = x[0], x[1], x[2], x[3], x[4], x[5], x[6]
        k10, k11, k12, k13, k14, k15, k16 = rhs(a0, a1, a2, a3, a4, a5, a6, u, u_load, d, p)
        hh = 0.5 * h
        k20, k21, k22, k23, k24, k25, k26 = rhs(
            a0 + hh * k10, a1 + hh * k11, a2 + hh * k12, a3 + hh * k13, a4 + hh * k14,
            a5 + hh * k15, a6 + hh * k16, u, u_load, d, p)
        k30, k31, k32, k33, k34, k35, k36 = rhs(
            a0 + hh * k20, a1 + hh * k21, a2 + hh * k22, a3 + hh * k23, a4 + hh * k24,
            a5 + hh * k25, a6 + hh * k26, u, u_load, d, p)
        k40, k41, k42, k43, k44, k45, k46 = rhs(
            a0 + h * k30, a1 + h * k31, a2 + h * k32, a3 + h * k33, a4 + h * k34,
            a5 + h * k35, a6 + h * k36, u, u_load, d, p)
        h6 = h / 6.0
        x[0] = a0 + h6 * (k10 + 2.0 * k20 + 2.0 * k30 + k40)
        x[1] = a1 + h6 * (k11 + 2.0 * k21 + 2.0 * k31 + k41)
        x[2] = a2 + h6 * (k12 + 2.0 * k22 + 2.0 * k32 + k42)
        x[3] = a3 + h6 * (k13 + 2.0 * k23 + 2.0 * k33 + k43)
        x[4] = a4 + h6 * (k14 + 2.0 * k24 + 2.0 * k34 + k44)
        x[5] = a5 + h6 * (k15 + 2.0 * k25 + 2.0 * k35 + k45)
        x[6] = a6 + h6 * (k16 + 2.0 * k26 + 2.0 * k36 + k46)
        # projection (mirror of hydro_env.plant.project)
        if x[0] <= p[P_XMIN]:
            x[0] = p[P_XMIN]
            x[1] = max(x[1], 0.0)
            at_stop = True
        elif x[0] >= p[P_XMAX]:
            x[0] = p[P_XMAX]
            x[1] = min(x[1], 0.0)
            at_stop = True
        x[2] = min(max(x[2], p[P_PT]), p[P_PS])
        x[3] = min(max(x[3], p[P_PT]), p[P_PS])
        x[4] = min(max(x[4], p[P_PT]), p[P_PLMAX])
        if valve and abs(x[5]) >= p[P_UMAX]:
            x[5] = math.copysign(p[P_UMAX], x[5])
            x[6] = 0.0
    return at_stop


@_jit
def profile_eval(prof, t):  # noqa: ANN001, ANN201
    """Mirror of :meth:`hydro_env.scenario.Profile.evaluate` on a packed profile."""
    if prof[0] < 0.5:  # sine (constant: zero amplitude)
        arg = prof[4] * t + prof[5]
        return (prof[2] + prof[3] * math.sin(arg), prof[3] * prof[4] * math.cos(arg),
                -prof[3] * prof[4] ** 2 * math.sin(arg))
    ramp = prof[1]
    n = int(prof[6])
    value = prof[8]
    rate = 0.0
    for i in range(1, n):
        t_i = prof[7 + 2 * i]
        jump = prof[8 + 2 * i] - prof[8 + 2 * (i - 1)]
        if t >= t_i + ramp:
            value += jump
        elif t >= t_i:
            value += jump * (t - t_i) / ramp
            rate += jump / ramp
    return value, rate, 0.0


@_jit
def open_loop(x, u_valve, u_load, h, n_sub, p, out):  # noqa: ANN001, ANN201
    """Open-loop run: sample i of the inputs is held for ``n_sub`` RK4 steps of ``h``.

    ``out[i]`` receives the state at the start of sample i, ``out[-1]`` the final one.
    """
    for i in range(u_valve.shape[0]):
        for j in range(N_X):
            out[i, j] = x[j]
        rk4_substeps(x, u_valve[i], u_load[i], 0.0, h, n_sub, p)
    for j in range(N_X):
        out[u_valve.shape[0], j] = x[j]


@_jit
def closed_loop(x, c, p, mp, gp, vel, load, dist, offsets, noise, n_ticks, n_sub, m_c, b_c,
                impedance, trace, fz, use_fuzzy):  # noqa: ANN001, ANN201
    """Advance one actuator by ``n_ticks`` control ticks (mirror of the reference loop).

    Args:
        x: plant state (N_X), updated in place.
        c: controller + sensor state (N_C), updated in place.
        p: packed true plant parameters; mp: packed controller model (nominal).
        gp: packed gains, sensor and impedance settings.
        vel, load, dist: packed profiles of xd_dot (m/s), u_l (V) and d (N).
        offsets: per-episode pressure-sensor offsets of P1, P2, PL, Pa.
        noise: standard normals, one row of 4 per tick (rows 0 .. n_ticks-1 are used).
        n_sub: RK4 substeps per tick.
        m_c, b_c: impedance parameters held over the call.
        impedance: False gives plain EDOBC.
        trace: output, one row of N_TR channels per tick.
        fz, use_fuzzy: a packed fuzzy scheduler (:mod:`hydro_env._fuzzy`); when
            ``use_fuzzy``, it sets (m_c, b_c) at every tick from that tick's
            measurements, and the m_c, b_c arguments are ignored.

    Returns:
        FLAG_OK, FLAG_STOP (an end stop was touched) or FLAG_NONPHYSICAL.
    """
    dt = gp[G_DT]
    h = dt / n_sub
    flag = FLAG_OK
    noisy = gp[S_NOISE] > 0.5
    A1 = mp[P_A1]
    A2 = mp[P_A2]
    m = mp[P_M]
    alpha = A2 / A1
    AL = mp[P_AL]
    scratch = np.zeros(_fuzzy.SCRATCH_LEN if use_fuzzy else 1)  # the fuzzy scheduler's work space
    for i in range(n_ticks):
        t = c[C_TICK] * dt
        # ---- sensors (mirror of hydro_env.sensors.Sensors.measure)
        if noisy:
            y = x[0] + gp[S_POSSTD] * noise[i, 0]
            if gp[S_RES] > 0.0:
                y = gp[S_RES] * np.rint(y / gp[S_RES])
            P1m = x[2] + offsets[0] + gp[S_PSTD] * noise[i, 1]
            P2m = x[3] + offsets[1] + gp[S_PSTD] * noise[i, 2]
            PLm = x[4] + offsets[2] + gp[S_PSTD] * noise[i, 3]
        else:
            y = x[0]
            P1m = x[2]
            P2m = x[3]
            PLm = x[4]
        Fm = AL * (PLm - mp[P_PT])
        if c[C_STARTED] < 0.5:
            c[C_STARTED] = 1.0
            c[C_YPREV] = y - c[C_V0] * dt
            c[C_P1F] = P1m
            c[C_P2F] = P2m
            c[C_FF] = Fm
            c[C_FPREV] = Fm
        raw = (y - c[C_YPREV]) / dt
        c[C_YPREV] = y
        v_m = gp[S_B0] * raw + c[C_Z1]
        c[C_Z1] = gp[S_B1] * raw - gp[S_A1] * v_m + c[C_Z2]
        c[C_Z2] = gp[S_B2] * raw - gp[S_A2] * v_m
        c[C_P1F] += (1.0 - gp[S_AP]) * (P1m - c[C_P1F])
        c[C_P2F] += (1.0 - gp[S_AP]) * (P2m - c[C_P2F])
        c[C_FF] += (1.0 - gp[S_AF]) * (Fm - c[C_FF])
        rate = (c[C_FF] - c[C_FPREV]) / dt
        c[C_FPREV] = c[C_FF]
        c[C_FRATE] += (1.0 - gp[S_AR]) * (rate - c[C_FRATE])
        x1m = y
        x2m = v_m
        P1f = c[C_P1F]
        P2f = c[C_P2F]
        F_Lm = c[C_FF]

        # ---- commands and impedance rule (mirror of hydro_env.reference.run_reference)
        v_cmd, a_cmd, _ = profile_eval(vel, t)
        u_load, _, _ = profile_eval(load, t)
        d, _, _ = profile_eval(dist, t)
        F_Ld = min(gp[G_B2NOM] * v_cmd * v_cmd, gp[G_FLDMAX]) if v_cmd > 0.0 else 0.0
        delta = gp[G_DELTA] * F_Ld
        ebar = c[C_EBAR]
        ebar_dot = 0.0
        if use_fuzzy:
            m_c, b_c = _fuzzy.decide(fz, v_cmd, F_Lm - F_Ld, c[C_FRATE], scratch)
        if impedance:
            err = F_Lm - F_Ld
            e_F = err - min(max(err, -delta), delta)
            target = e_F / b_c
            ebar_new = target + (ebar - target) * math.exp(-dt * b_c / m_c)
            ebar_dot = (ebar_new - ebar) / dt
            ebar = ebar_new
            c[C_EBAR] = ebar
        v_adj = v_cmd - ebar
        a_adj = a_cmd - ebar_dot

        # ---- EDOBC (mirror of hydro_env.edobc.Edobc.step)
        x2_tilde = x2m - v_adj
        s = x2_tilde + gp[G_LAM] * c[C_INT]
        x3bar = P1f - alpha * P2f
        tanh_x2 = math.tanh(mp[P_ETA] * x2m)
        measured = gp[G_LOADMODEL] < 0.5
        if measured:
            load_f = F_Lm
        else:
            load_f = c[C_B2H] * x2m * x2m if x2m >= 0.0 else 0.0
        x2p_tilde = x2m - c[C_X2P]
        alpha3 = (c[C_B1H] * x2m + load_f - m * mp[P_G] + c[C_B3H] * tanh_x2 + c[C_DH]
                  + m * (a_adj - gp[G_LAM] * x2_tilde - gp[G_C1] * s)) / A1
        if math.isnan(c[C_APREV]):
            c[C_APREV] = alpha3
        raw_rate = (alpha3 - c[C_APREV]) / dt
        c[C_ADOT] += (1.0 - gp[G_AAD]) * (raw_rate - c[C_ADOT])
        c[C_APREV] = alpha3
        z3 = x3bar - alpha3
        x1c = min(max(x1m, mp[P_XMIN]), mp[P_XMAX])
        h1 = mp[P_BETA] / (mp[P_V01] + A1 * x1c)
        h2 = mp[P_BETA] / (mp[P_V02] - A2 * x1c)
        f1 = h1 * A1 + alpha * h2 * A2
        f2 = h1 + alpha * h2
        u_b = (f1 * x2m + f2 * mp[P_CT] * (P1f - P2f) + c[C_ADOT] - gp[G_C2] * z3
               - gp[G_K3] / gp[G_K2] * A1 / m * s)
        dp_min = gp[G_DPMIN]
        if u_b >= 0.0:
            g1 = math.sqrt(max(mp[P_PS] - P1f, dp_min))
            g2 = math.sqrt(max(P2f - mp[P_PT], dp_min))
        else:
            g1 = math.sqrt(max(P1f - mp[P_PT], dp_min))
            g2 = math.sqrt(max(mp[P_PS] - P2f, dp_min))
        f3 = h1 * g1 + alpha * h2 * g2
        u_free = u_b / (mp[P_KQX] * f3)
        u_max = mp[P_UMAX]
        u = min(max(u_free, -u_max), u_max)
        c[C_X2P] += dt * (A1 * x3bar - c[C_B1H] * x2m - load_f + m * mp[P_G]
                          - c[C_B3H] * tanh_x2 - c[C_DH] + gp[G_W1] * x2p_tilde) / m
        e_a = x2p_tilde + s / gp[G_K2]
        c[C_B1H] = min(max(c[C_B1H] - dt * gp[G_K11] / m * x2m * e_a, gp[G_B1LO]), gp[G_B1HI])
        if not measured:
            sg_x2sq = x2m * x2m if x2m >= 0.0 else 0.0
            c[C_B2H] = min(max(c[C_B2H] - dt * gp[G_K12] / m * sg_x2sq * e_a, gp[G_B2LO]),
                           gp[G_B2HI])
        c[C_B3H] = min(max(c[C_B3H] - dt * gp[G_K13] / m * tanh_x2 * e_a, gp[G_B3LO]),
                       gp[G_B3HI])
        c[C_DH] = min(max(c[C_DH] - dt * gp[G_K14] / m * e_a, gp[G_DLO]), gp[G_DHI])
        saturated = (u_free > u_max and x2_tilde < 0.0) or (u_free < -u_max and x2_tilde > 0.0)
        if not saturated:
            c[C_INT] = min(max(c[C_INT] + dt * x2_tilde, -gp[G_ILIM]), gp[G_ILIM])

        # ---- record the tick (true plant values at t) and advance the plant
        row = trace[i]
        row[TR_T] = t
        row[TR_VCMD] = v_cmd
        row[TR_VADJ] = v_adj
        row[TR_V] = x[1]
        row[TR_FL] = p[P_AL] * (x[4] - p[P_PT])
        row[TR_FLD] = F_Ld
        row[TR_U] = u
        row[TR_X] = x[0]
        row[TR_P1] = x[2]
        row[TR_P2] = x[3]
        row[TR_PL] = x[4]
        row[TR_FLM] = F_Lm
        row[TR_FRATE] = c[C_FRATE]
        row[TR_VM] = x2m
        row[TR_EBAR] = ebar
        row[TR_UL] = u_load
        row[TR_ACMD] = a_cmd
        if rk4_substeps(x, u, u_load, d, h, n_sub, p):
            flag = FLAG_STOP
        c[C_TICK] += 1.0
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
def fill_obs(row, a_prev, t_frac, e, obs):  # noqa: ANN001, ANN201
    """Observation from one trace row (the last tick of a step); see HydroImpedanceEnv."""
    v_cmd = row[TR_VCMD]
    F_Lm = row[TR_FLM]
    F_Ld = row[TR_FLD]
    d_f = F_Lm - F_Ld
    delta = max(e[E_DELTAFRAC] * abs(F_Ld), e[E_DFLOOR])
    v_ref = e[E_VREF]
    # the fuzzy scheduler's inputs (Eqs. 22-24) with Table 5's constants
    obs[O_VC], obs[O_DFC], obs[O_DFDT] = _fuzzy.fuzzy_inputs(
        v_cmd, d_f, row[TR_FRATE], e[E_VMIN], e[E_VMAX], e[E_DFMIN], e[E_DFMAX], e[E_DFLMAX])
    obs[O_EV] = _clip((v_cmd - row[TR_VM]) / v_ref, -10.0, 10.0)
    obs[O_EADJ] = _clip((row[TR_VADJ] - row[TR_VM]) / v_ref, -10.0, 10.0)
    obs[O_BAND] = _clip(d_f / delta, -10.0, 10.0)
    obs[O_EBAR] = _clip(row[TR_EBAR] / v_ref, -10.0, 10.0)
    obs[O_FLD] = _clip(F_Ld / e[E_DFLMAX], 0.0, 1.0)
    obs[O_VALVE] = _clip(row[TR_U] / e[E_UMAX], -1.0, 1.0)
    obs[O_APREV0] = a_prev[0]
    obs[O_APREV1] = a_prev[1]
    obs[O_TIME] = _clip(t_frac, 0.0, 1.0)
    obs[O_ACC] = _clip(row[TR_ACMD] / e[E_AMAX], -1.0, 1.0)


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
    accumulators ``acc``.
    """
    bound = e[E_SAT]
    v_ref = e[E_VREF]
    s_v = 0.0
    s_f = 0.0
    for i in range(n):
        row = trace[i]
        e_v = row[TR_VCMD] - row[TR_V]
        F_Ld = row[TR_FLD]
        dev = abs(row[TR_FL] - F_Ld)
        delta = e[E_DELTAFRAC] * abs(F_Ld)
        viol = max(0.0, dev - delta)
        delta_n = max(delta, e[E_DFLOOR])
        s_v += saturate((e_v / v_ref) ** 2, bound)
        s_f += saturate((viol / delta_n) ** 2, bound)
        acc[A_EV2] += e_v * e_v
        acc[A_EADJ2] += (row[TR_VADJ] - row[TR_V]) ** 2
        acc[A_VIOL2] += viol * viol
        acc[A_VIOLMAX] = max(acc[A_VIOLMAX], viol)
        if dev > delta:
            acc[A_NOUT] += 1.0
        acc[A_U2] += row[TR_U] * row[TR_U]
    acc[A_N] += n
    return s_v, s_f


@_jit
def env_step(x, c, p, mp, gp, vel, load, dist, offsets, noise, n_ticks, n_sub, action, a_prev,
             impedance, e, acc, trace, obs, res, fz, use_fuzzy):  # noqa: ANN001, ANN201
    """One environment step: map the action, run ``n_ticks`` ticks, score them, observe.

    The action (already checked finite) is clipped to [-1, 1]^2 and mapped to (m_c, b_c)
    by :func:`scale_action` (``hydro_env.action.ActionMap.to_impedance``).
    Writes the observation to ``obs``, the step's results to ``res`` (layout ``R_*``)
    and adds the ticks to the episode accumulators ``acc`` (layout ``A_*``).
    """
    a0 = _clip(action[0], -1.0, 1.0)
    a1 = _clip(action[1], -1.0, 1.0)
    log = e[E_LOGACT] > 0.5
    m_c = scale_action(a0, e[E_MCMIN], e[E_MCMAX], log)
    b_c = scale_action(a1, e[E_BCMIN], e[E_BCMAX], log)
    da2 = (a0 - a_prev[0]) ** 2 + (a1 - a_prev[1]) ** 2
    a_prev[0] = a0
    a_prev[1] = a1
    tick0 = c[C_TICK]
    flag = closed_loop(x, c, p, mp, gp, vel, load, dist, offsets, noise, n_ticks, n_sub, m_c, b_c,
                       impedance, trace, fz, use_fuzzy)
    done = int(c[C_TICK] - tick0)
    if flag == FLAG_NONPHYSICAL:
        done = max(done, 1)
    s_v, s_f = score_ticks(trace, done, e, acc)
    r_v = -e[E_WV] * s_v / done
    r_f = -e[E_WF] * s_f / done
    r_a = -e[E_WA] * da2
    reward = r_v + r_f + r_a
    if flag != FLAG_OK:
        reward -= e[E_PENALTY]
    acc[A_REWARD] += reward
    acc[A_STEPS] += 1.0
    res[R_REWARD] = reward
    res[R_VEL] = r_v
    res[R_FORCE] = r_f
    res[R_ACTION] = r_a
    res[R_COST] = s_f / done
    res[R_FLAG] = flag
    res[R_TICKS] = done
    last = trace[done - 1]
    res[R_VCMD] = last[TR_VCMD]
    res[R_VADJ] = last[TR_VADJ]
    res[R_V] = last[TR_V]
    res[R_FL] = last[TR_FL]
    res[R_FLD] = last[TR_FLD]
    res[R_U] = last[TR_U]
    fill_obs(last, a_prev, c[C_TICK] * gp[G_DT] / e[E_DURATION], e, obs)


@_jit
def env_step_block(s, noise, j, n_ticks, a0, a1, trace):  # noqa: ANN001, ANN201
    """:func:`env_step` on one environment's contiguous block ``s`` (layout ``B_*``).

    ``noise`` is the environment's noise chunk; rows ``j .. j + n_ticks - 1`` are used.
    """
    action = np.empty(2)
    action[0] = a0
    action[1] = a1
    env_step(s[B_X:B_C], s[B_C:B_P], s[B_P:B_MP], s[B_MP:B_GP], s[B_GP:B_VEL], s[B_VEL:B_LOAD],
             s[B_LOAD:B_DIST], s[B_DIST:B_OFF], s[B_OFF:B_APREV], noise[j:j + n_ticks], n_ticks,
             int(s[B_NSUB]), action, s[B_APREV:B_E], s[B_IMP] > 0.5, s[B_E:B_ACC], s[B_ACC:B_RES],
             trace, s[B_OBS:B_NSUB], s[B_RES:B_OBS], s[B_FZ:N_BLOCK], s[B_USEFZ] > 0.5)


@nb.njit(cache=True, parallel=True)
def env_step_blocks(S, NOISE, NIDX, n_ticks, ACT, TRACE, ACTIVE):  # noqa: ANN001, ANN201
    """:func:`env_step_block` for every active environment of a batch, in parallel."""
    for k in nb.prange(S.shape[0]):
        if ACTIVE[k]:
            env_step_block(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k])


@_jit
def env_step_blocks_serial(S, NOISE, NIDX, n_ticks, ACT, TRACE, ACTIVE):  # noqa: ANN001, ANN201
    """:func:`env_step_blocks` in one thread (small batches)."""
    for k in range(S.shape[0]):
        if ACTIVE[k]:
            env_step_block(S[k], NOISE[k], NIDX[k], n_ticks, ACT[k, 0], ACT[k, 1], TRACE[k])
