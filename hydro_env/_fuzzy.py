"""Exact, compiled Mamdani inference for the paper's fuzzy impedance scheduler (paper §3, Tables 1, 2 and 5).

Inputs and outputs use evenly spaced triangular sets over their universes (the
end sets are shoulders, which inside the universe coincide with triangles).
Rules: min for AND, max aggregation, centroid defuzzification.

With two triangles overlapping at any point, an input activates at most two
sets, so at most four rules fire. On each interval between two output peaks
the aggregated output ``max(min(s_j, 1 - t), min(s_j+1, t))`` is piecewise
linear with its kinks among seven known points, so the centroid integral is
computed *exactly* (no sampling of the output universe). scikit-fuzzy's
sampled computation is the reference it is tested against
(``tests/test_fuzzy.py``); this module is what runs inside the compiled loop.

Packed layout of a scheduler (``fz``, built by ``baselines.fuzzy.FuzzyScheduler.pack``)::

    0..4    number of sets of V_c, dF_c, |dF_c/dt|, M, B
    5..10   universes (low, high) of V_c, dF_c, |dF_c/dt|
    11..15  scaling: v_min, v_max (m/s), |dF/dt|_min, |dF/dt|_max (N/s), dF_Lmax (N)
    16..19  m_c_min, m_c_max (N*s^2/m), b_c_min, b_c_max (N*s/m)
    20..    table M (rows |dF_c/dt|, columns V_c), then table B (rows dF_c, columns V_c),
            row-major, entries = output-set indices
"""

from __future__ import annotations

import numba as nb

_jit = nb.njit(cache=True, fastmath=False, error_model="numpy")

FZ_TABLES = 20


@_jit
def _locate(x: float, lo: float, hi: float, n: int) -> tuple[int, float]:
    """Index i and weight t of the two active sets: mu_i = 1 - t, mu_(i+1) = t."""
    x = min(max(x, lo), hi)
    pos = (x - lo) / (hi - lo) * (n - 1)
    i = min(int(pos), n - 2)
    return i, pos - i


@_jit
def _f(t: float, sa: float, sb: float) -> float:
    return max(min(sa, 1.0 - t), min(sb, t))


@_jit
def centroid(s, n):  # noqa: ANN001, ANN201
    """Exact centroid over [0, 1] of max_l min(s_l, tri_l(y)) for n evenly spaced sets."""
    w = 1.0 / (n - 1)
    area = 0.0
    moment = 0.0
    cand = [0.0] * 7
    for j in range(n - 1):
        sa = s[j]
        sb = s[j + 1]
        if sa == 0.0 and sb == 0.0:
            continue
        cand[0] = 0.0
        cand[1] = 1.0
        cand[2] = 1.0 - sa
        cand[3] = sb
        cand[4] = 0.5
        cand[5] = sa
        cand[6] = 1.0 - sb
        # insertion sort of the 7 candidate kinks
        for a in range(1, 7):
            v = cand[a]
            b = a - 1
            while b >= 0 and cand[b] > v:
                cand[b + 1] = cand[b]
                b -= 1
            cand[b + 1] = v
        c0 = j * w
        ta = 0.0
        fa = _f(0.0, sa, sb)
        for k in range(1, 7):
            tb = cand[k]
            if tb <= ta:
                continue
            fb = _f(tb, sa, sb)
            ya = c0 + ta * w
            yb = c0 + tb * w
            area += 0.5 * (fa + fb) * (yb - ya)
            moment += (yb - ya) * (ya * (2.0 * fa + fb) + yb * (fa + 2.0 * fb)) / 6.0
            ta = tb
            fa = fb
    if area <= 0.0:
        return 0.5
    return moment / area


@_jit
def infer(fz, vc, dfc, dfdtc, s):  # noqa: ANN001, ANN201
    """(M, B) in [0, 1] from the scaled inputs; ``s`` is a scratch array of >= 16 floats."""
    n_vc = int(fz[0])
    n_dfc = int(fz[1])
    n_dt = int(fz[2])
    n_m = int(fz[3])
    n_b = int(fz[4])
    iv, tv = _locate(vc, fz[5], fz[6], n_vc)
    idf, tdf = _locate(dfc, fz[7], fz[8], n_dfc)
    idt, tdt = _locate(dfdtc, fz[9], fz[10], n_dt)
    _fire(fz, FZ_TABLES, n_vc, idt, tdt, iv, tv, n_m, s)  # M from (|dF_c/dt|, V_c)
    m_out = centroid(s, n_m)
    _fire(fz, FZ_TABLES + n_dt * n_vc, n_vc, idf, tdf, iv, tv, n_b, s)  # B from (dF_c, V_c)
    return m_out, centroid(s, n_b)


@_jit
def _fire(fz, base, n_cols, ir, tr, ic, tc, n_out, s):  # noqa: ANN001, ANN202
    """Output-set strengths s[label] = max over fired rules of min(mu_row, mu_col)."""
    for k in range(n_out):
        s[k] = 0.0
    for a in range(2):
        mr = 1.0 - tr if a == 0 else tr
        if mr <= 0.0:
            continue
        for b in range(2):
            mc = 1.0 - tc if b == 0 else tc
            if mc <= 0.0:
                continue
            lab = int(fz[base + (ir + a) * n_cols + ic + b])
            s[lab] = max(s[lab], min(mr, mc))


@_jit
def scaled_inputs(fz, v_cmd, d_force, force_rate):  # noqa: ANN001, ANN201
    """the scaled inputs (Eqs. 22-24), clipped to their universes."""
    vc = min(max((v_cmd - fz[11]) / (fz[12] - fz[11]), 0.0), 1.0)
    dfc = min(max(d_force / fz[15], -1.0), 1.0)
    dfdtc = min(max((abs(force_rate) - fz[13]) / (fz[14] - fz[13]), 0.0), 1.0)
    return vc, dfc, dfdtc


@_jit
def decide(fz, v_cmd, d_force, force_rate, s):  # noqa: ANN001, ANN201
    """(m_c, b_c) of the fuzzy scheduler from physical signals (Eqs. 22-26)."""
    vc, dfc, dfdtc = scaled_inputs(fz, v_cmd, d_force, force_rate)
    M, B = infer(fz, vc, dfc, dfdtc, s)
    return fz[16] + M * (fz[17] - fz[16]), fz[18] + B * (fz[19] - fz[18])
