"""Exact, compiled Mamdani inference for the fuzzy impedance scheduler (paper §3, Tables 1, 2 and 5).

Every variable is partitioned by triangular sets over its universe: set k peaks
at p_k and falls to zero at its neighbours' peaks, and the end sets are
shoulders (inside the universe they coincide with triangles). The paper's
scheduler spaces its peaks evenly; a tuned table may move them (``peaks`` in a
fuzzy YAML). Rules: min for AND, max aggregation, centroid defuzzification.

At any point two neighbouring sets overlap, so an input activates at most two
sets and at most four rules fire. On each interval between two output peaks the
aggregated output ``max(min(s_j, 1 - t), min(s_j+1, t))`` is piecewise linear,
with its kinks among seven known points, so the centroid integral is computed
*exactly* (no sampling of the output universe). scikit-fuzzy's sampled
computation is the reference it is tested against (``tests/test_fuzzy.py``);
this module is what runs inside the compiled loop, and it owns the packed layout.

Array layout of a fuzzy table (``fz``, built by
``hydro_env.baselines.fuzzy.FuzzyScheduler.in_loop_table``)::

    0..4      number of sets of V_c, dF_c, |dF_c/dt|, M, B
    5..10     universes (low, high) of V_c, dF_c, |dF_c/dt|
    11..15    input scaling: v_min, v_max (m/s), |dF/dt|_min, |dF/dt|_max (N/s), dF_Lmax (N)
    16..19    output ranges: m_c_min, m_c_max (N*s^2/m), b_c_min, b_c_max (N*s/m)
    20        output map: 0 linear (Eqs. 25-26), 1 logarithmic (ours, for the wide range)
    FZ_PEAKS  set peaks as fractions of their universe, first 0 and last 1: V_c, dF_c,
              |dF_c/dt| (MAX_IN_SETS slots each), then M, B (MAX_OUT_SETS slots each)
    FZ_TABLES table M (rows |dF_c/dt|, columns V_c), then table B (rows dF_c, columns
              V_c), row-major, entries = output-set indices
"""

from __future__ import annotations

import numba as nb
import numpy as np

_jit = nb.njit(cache=True, fastmath=False, error_model="numpy")

#: Most sets an input may have (tables are at most MAX_IN_SETS x MAX_IN_SETS).
MAX_IN_SETS = 16
#: Most sets an output may have: one per rule of a 7 x 7 table fits.
MAX_OUT_SETS = 64
#: Scratch slots after the output strengths: fired labels, intervals, centroid kinks.
_S_LABS = MAX_OUT_SETS
_S_INTERVALS = MAX_OUT_SETS + 4
_S_KINKS = MAX_OUT_SETS + 12
#: Length of the scratch array of :func:`infer` and :func:`decide` (its first
#: MAX_OUT_SETS slots are zero on entry and are left so).
SCRATCH_LEN = MAX_OUT_SETS + 20
FZ_OUTPUT_MAP = 20
FZ_PEAKS = 21
#: Offsets of each variable's peaks (V_c, dF_c, |dF_c/dt|, M, B).
FZ_PEAK_OFFSETS = (FZ_PEAKS, FZ_PEAKS + MAX_IN_SETS, FZ_PEAKS + 2 * MAX_IN_SETS,
                   FZ_PEAKS + 3 * MAX_IN_SETS, FZ_PEAKS + 3 * MAX_IN_SETS + MAX_OUT_SETS)
FZ_TABLES = FZ_PEAKS + 3 * MAX_IN_SETS + 2 * MAX_OUT_SETS
#: Length of the largest fuzzy table array (the kernel reserves this much per environment).
FZ_LEN = FZ_TABLES + 2 * MAX_IN_SETS * MAX_IN_SETS
_P_VC, _P_DFC, _P_DT, _P_M, _P_B = FZ_PEAK_OFFSETS


def check_table(fz: np.ndarray) -> None:
    """Raise ``ValueError`` unless ``fz`` is a well-formed fuzzy table array (layout above).

    The compiled loop trusts the layout; a table of zeros or NaN would otherwise end
    every episode at its first step without a word.
    """
    import math

    if len(fz) < FZ_TABLES or not all(math.isfinite(v) for v in fz):
        raise ValueError("an in-loop table's in_loop_table() must return finite values in the "
                         "layout of hydro_env._fuzzy")
    n = [int(v) for v in fz[:5]]
    if any(v != int(v) for v in fz[:5]) or not (all(2 <= k <= MAX_IN_SETS for k in n[:3])
                                                 and all(2 <= k <= MAX_OUT_SETS for k in n[3:])):
        raise ValueError(f"fuzzy table: set counts {list(fz[:5])} out of range")
    for lo, hi, what in ((fz[5], fz[6], "V_c universe"), (fz[7], fz[8], "dF_c universe"),
                         (fz[9], fz[10], "|dF_c/dt| universe"), (fz[11], fz[12], "v_cmd scaling"),
                         (fz[13], fz[14], "force_rate scaling"), (fz[16], fz[17], "m_c range"),
                         (fz[18], fz[19], "b_c range")):
        if not lo < hi:
            raise ValueError(f"fuzzy table: {what} [{lo}, {hi}] is empty")
    if not (fz[15] > 0 and fz[16] > 0 and fz[18] > 0):
        raise ValueError("fuzzy table: dF_Lmax and the output ranges must be positive")
    for base, k in zip(FZ_PEAK_OFFSETS, n, strict=True):
        peaks = list(fz[base:base + k])
        if peaks[0] != 0.0 or peaks[-1] != 1.0 or any(np.diff(peaks) <= 0.0):
            raise ValueError(f"fuzzy table: peaks {peaks} must rise from 0 to 1")
    size_m, size_b = n[2] * n[0], n[1] * n[0]
    if len(fz) < FZ_TABLES + size_m + size_b:
        raise ValueError("fuzzy table: the rule tables are cut short")
    for start, size, k_out in ((FZ_TABLES, size_m, n[3]), (FZ_TABLES + size_m, size_b, n[4])):
        entries = fz[start:start + size]
        if any(v != int(v) or not 0 <= v < k_out for v in entries):
            raise ValueError("fuzzy table: rule consequents must be output-set indices")


@_jit
def _locate(fz, base, x, lo, hi, n):  # noqa: ANN001, ANN202
    """Index i and weight t of the two active sets: mu_i = 1 - t, mu_(i+1) = t."""
    pos = (min(max(x, lo), hi) - lo) / (hi - lo)
    i = 0
    while i < n - 2 and pos >= fz[base + i + 1]:
        i += 1
    p0 = fz[base + i]
    t = (pos - p0) / (fz[base + i + 1] - p0)
    return i, min(max(t, 0.0), 1.0)


@_jit
def _f(t: float, sa: float, sb: float) -> float:
    return max(min(sa, 1.0 - t), min(sb, t))


@_jit
def _sort_slots(s, start, m):  # noqa: ANN001, ANN202
    """Insertion sort of s[start:start + m] in place (m <= 8: no allocation)."""
    for a in range(start + 1, start + m):
        v = s[a]
        b = a - 1
        while b >= start and s[b] > v:
            s[b + 1] = s[b]
            b -= 1
        s[b + 1] = v


@_jit
def _interval(sa, sb, c0, w, s):  # noqa: ANN001, ANN202
    """Exact (area, moment) of max(min(sa, 1 - t), min(sb, t)) on [c0, c0 + w], t the local
    coordinate: piecewise linear with its kinks among seven known points (sorted in
    s[_S_KINKS:], no allocation)."""
    if sb == 0.0:  # one set fired: f = sa, then 1 - t from t = 1 - sa (closed form)
        a = 1.0 - sa
        area_t = sa * a + 0.5 * sa * sa
        mom_t = 0.5 * sa * a * a + (1.0 / 6.0 - 0.5 * a * a + a * a * a / 3.0)
        return w * area_t, w * (c0 * area_t + w * mom_t)
    if sa == 0.0:  # the mirror case: f = t up to t = sb, then sb
        area_t = 0.5 * sb * sb + sb * (1.0 - sb)
        mom_t = sb * sb * sb / 3.0 + 0.5 * sb * (1.0 - sb * sb)
        return w * area_t, w * (c0 * area_t + w * mom_t)
    k0 = _S_KINKS
    s[k0], s[k0 + 1], s[k0 + 2], s[k0 + 3] = 0.0, 1.0, 1.0 - sa, sb
    s[k0 + 4], s[k0 + 5], s[k0 + 6] = 0.5, sa, 1.0 - sb
    _sort_slots(s, k0, 7)  # the 7 candidate kinks, ascending
    area = 0.0
    moment = 0.0
    ta = 0.0
    fa = _f(0.0, sa, sb)
    for k in range(1, 7):
        tb = s[k0 + k]
        if tb <= ta:
            continue
        fb = _f(tb, sa, sb)
        ya = c0 + ta * w
        yb = c0 + tb * w
        area += 0.5 * (fa + fb) * (yb - ya)
        moment += (yb - ya) * (ya * (2.0 * fa + fb) + yb * (fa + 2.0 * fb)) / 6.0
        ta = tb
        fa = fb
    return area, moment


@_jit
def centroid(s, fz, base, n):  # noqa: ANN001, ANN201
    """Exact centroid over [0, 1] of max_l min(s_l, tri_l(y)), peaks fz[base:base+n].

    ``s``: the n strengths, then the work slots (SCRATCH_LEN in all)."""
    area = 0.0
    moment = 0.0
    for j in range(n - 1):
        if s[j] == 0.0 and s[j + 1] == 0.0:
            continue
        da, dm = _interval(s[j], s[j + 1], fz[base + j], fz[base + j + 1] - fz[base + j], s)
        area += da
        moment += dm
    if area <= 0.0:
        return 0.5
    return moment / area


@_jit
def _fired_centroid(s, fz, base, n, k):  # noqa: ANN001, ANN202
    """:func:`centroid` over only the intervals next to the k fired sets, whose labels
    are in s[_S_LABS:_S_LABS + k]; clears their strengths for the next call."""
    m = 0
    for i in range(k):
        lab = int(s[_S_LABS + i])
        for j in (lab - 1, lab):
            if 0 <= j <= n - 2:
                seen = False
                for q in range(m):
                    if s[_S_INTERVALS + q] == j:
                        seen = True
                if not seen:
                    s[_S_INTERVALS + m] = j
                    m += 1
    _sort_slots(s, _S_INTERVALS, m)  # ascending intervals: the summation order of centroid
    area = 0.0
    moment = 0.0
    for q in range(m):
        j = int(s[_S_INTERVALS + q])
        da, dm = _interval(s[j], s[j + 1], fz[base + j], fz[base + j + 1] - fz[base + j], s)
        area += da
        moment += dm
    for i in range(k):
        s[int(s[_S_LABS + i])] = 0.0
    if area <= 0.0:
        return 0.5
    return moment / area


@_jit
def infer(fz, vc, dfc, dfdtc, s):  # noqa: ANN001, ANN201
    """(M, B) in [0, 1] from the scaled inputs.

    ``s`` is a scratch array of SCRATCH_LEN floats, all zero on entry and left so.
    """
    n_vc = int(fz[0])
    n_dfc = int(fz[1])
    n_dt = int(fz[2])
    n_m = int(fz[3])
    n_b = int(fz[4])
    iv, tv = _locate(fz, _P_VC, vc, fz[5], fz[6], n_vc)
    idf, tdf = _locate(fz, _P_DFC, dfc, fz[7], fz[8], n_dfc)
    idt, tdt = _locate(fz, _P_DT, dfdtc, fz[9], fz[10], n_dt)
    k = _fire(fz, FZ_TABLES, n_vc, idt, tdt, iv, tv, s)  # M from (|dF_c/dt|, V_c)
    m_out = _fired_centroid(s, fz, _P_M, n_m, k)
    k = _fire(fz, FZ_TABLES + n_dt * n_vc, n_vc, idf, tdf, iv, tv, s)  # B from (dF_c, V_c)
    return m_out, _fired_centroid(s, fz, _P_B, n_b, k)


@_jit
def _fire(fz, base, n_cols, ir, tr, ic, tc, s):  # noqa: ANN001, ANN202
    """Output-set strengths s[label] = max over fired rules of min(mu_row, mu_col).

    At most four rules fire; their distinct labels go to s[_S_LABS:], their count
    is returned. ``s`` is zero at the labels on entry.
    """
    k = 0
    for a in range(2):
        mr = 1.0 - tr if a == 0 else tr
        if mr <= 0.0:
            continue
        for b in range(2):
            mc = 1.0 - tc if b == 0 else tc
            if mc <= 0.0:
                continue
            lab = int(fz[base + (ir + a) * n_cols + ic + b])
            if s[lab] == 0.0:
                s[_S_LABS + k] = lab
                k += 1
            s[lab] = max(s[lab], min(mr, mc))
    return k


@_jit
def fuzzy_inputs(v_cmd, d_force, force_rate, v_min, v_max, r_min, r_max, f_max):  # noqa: ANN001, ANN201
    """V_c, dF_c and |dF_c/dt| (Eqs. 22-24) from physical signals, clipped to their universes.

    The one definition: the observation's entries 0-2 (``_kernel.fill_obs``, with Table 5's
    constants) and every table's own inputs (:func:`scaled_inputs`) use it.
    """
    vc = min(max((v_cmd - v_min) / (v_max - v_min), 0.0), 1.0)
    dfc = min(max(d_force / f_max, -1.0), 1.0)
    dfdtc = min(max((abs(force_rate) - r_min) / (r_max - r_min), 0.0), 1.0)
    return vc, dfc, dfdtc


@_jit
def scaled_inputs(fz, v_cmd, d_force, force_rate):  # noqa: ANN001, ANN201
    """The table's scaled inputs (Eqs. 22-24) with its packed scaling (slots 11-15)."""
    return fuzzy_inputs(v_cmd, d_force, force_rate, fz[11], fz[12], fz[13], fz[14], fz[15])


@_jit
def to_impedance(fz, M, B):  # noqa: ANN001, ANN201
    """(m_c, b_c) of the defuzzified (M, B): linear (Eqs. 25-26) or logarithmic in the ranges."""
    if fz[FZ_OUTPUT_MAP] > 0.5:
        return fz[16] * (fz[17] / fz[16]) ** M, fz[18] * (fz[19] / fz[18]) ** B
    return fz[16] + M * (fz[17] - fz[16]), fz[18] + B * (fz[19] - fz[18])


@_jit
def decide(fz, v_cmd, d_force, force_rate, s):  # noqa: ANN001, ANN201
    """(m_c, b_c) of the fuzzy scheduler from physical signals (Eqs. 22-26)."""
    vc, dfc, dfdtc = scaled_inputs(fz, v_cmd, d_force, force_rate)
    M, B = infer(fz, vc, dfc, dfdtc, s)
    return to_impedance(fz, M, B)
