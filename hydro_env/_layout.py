"""Index layout of the flat float64 arrays shared by the packers and the compiled kernel.

The compiled kernel (:mod:`hydro_env._kernel`) cannot take dataclasses, so every
parameter set is packed into a flat array by :mod:`hydro_env.core`; these are the
indices. The reference implementation does not use them.
"""

from __future__ import annotations

from ._fuzzy import FZ_LEN  # the packed fuzzy scheduler's layout has one owner

# --- plant parameters (ActuatorParams, plus derived volumes) -----------------------
(P_M, P_A1, P_A2, P_ETA, P_G, P_PS, P_PT, P_CT, P_KQX, P_KQXL, P_AL, P_PLMAX, P_BETA,
 P_V01, P_V02, P_VL0, P_XMIN, P_XMAX, P_B1, P_B3, P_DPLIN, P_UMAX, P_VALVE, P_WV,
 P_ZETA) = range(25)
N_PLANT = 25

# --- plant state ---------------------------------------------------------------------
X1, X2, XP1, XP2, XPL, XV, VV = range(7)
N_X = 7

# --- controller gains, sensors and impedance (one array per environment) -------------
(G_LOADMODEL, G_LAM, G_C1, G_C2, G_K2, G_K3, G_W1, G_K11, G_K12, G_K13, G_K14, G_AAD,
 G_B1LO, G_B1HI, G_B2LO, G_B2HI, G_B3LO, G_B3HI, G_DLO, G_DHI, G_ILIM, G_DPMIN,
 G_B2NOM, G_DELTA, G_DT,
 S_NOISE, S_RES, S_POSSTD, S_PSTD, S_B0, S_B1, S_B2, S_A1, S_A2, S_AP, S_AF, S_AR,
 G_FLDMAX) = range(38)
N_GAINS = 38

# --- controller + sensor state -------------------------------------------------------
# C_V0: the velocity of a steady start (the first backward difference assumes it)
(C_TICK, C_STARTED, C_YPREV, C_Z1, C_Z2, C_P1F, C_P2F, C_FF, C_FPREV, C_FRATE,
 C_X2P, C_B1H, C_B2H, C_B3H, C_DH, C_INT, C_APREV, C_ADOT, C_EBAR, C_V0) = range(20)
N_C = 20

# --- trace channels, one row per control tick -----------------------------------------
(TR_T, TR_VCMD, TR_VADJ, TR_V, TR_FL, TR_FLD, TR_U, TR_X, TR_P1, TR_P2, TR_PL,
 TR_FLM, TR_FRATE, TR_VM, TR_EBAR, TR_UL, TR_ACMD) = range(17)
N_TR = 17
TRACE_NAMES = ("t", "velocity_command", "velocity_adjusted", "velocity", "load_force",
               "load_force_nominal", "valve", "position", "p1", "p2", "p_load",
               "load_force_measured", "load_force_rate_measured", "velocity_measured",
               "velocity_adjustment", "load_command", "acceleration_command")

# --- environment settings (one array per environment) -----------------------------
# E_MCMIN ... E_BCMAX: the action range, log-scaled where E_LOGACT is 1 (hydro_env.action);
# E_SAT: the bound K of each saturated cost term (0: the unbounded quadratic)
(E_WV, E_WF, E_WA, E_VREF, E_DFLOOR, E_DELTAFRAC, E_VMIN, E_VMAX, E_DFMIN, E_DFMAX, E_DFLMAX,
 E_MCMIN, E_MCMAX, E_BCMIN, E_BCMAX, E_UMAX, E_DURATION, E_PENALTY, E_AMAX, E_LOGACT,
 E_SAT) = range(21)
N_E = 21

# --- per-episode accumulators of the episode metrics ----------------------------------
(A_N, A_EV2, A_EADJ2, A_VIOL2, A_VIOLMAX, A_NOUT, A_U2, A_REWARD, A_STEPS) = range(9)
N_A = 9

# --- per-step results ------------------------------------------------------------------
# the last six are the raw signals of the step's last tick, reported in ``info``
(R_REWARD, R_VEL, R_FORCE, R_ACTION, R_COST, R_FLAG, R_TICKS, R_VCMD, R_VADJ, R_V, R_FL, R_FLD,
 R_U) = range(13)
N_R = 13

# --- one contiguous block per environment (fewer arguments for the compiled step) --------
# offsets of the parts of the block; the BatchCore exposes each part as a numpy view
B_X = 0
B_C = B_X + N_X
B_P = B_C + N_C
B_MP = B_P + N_PLANT
B_GP = B_MP + N_PLANT
B_VEL = B_GP + N_GAINS
B_LOAD = B_VEL + 39  # PROFILE_LEN (hydro_env.scenario) = 7 + 2*16
B_DIST = B_LOAD + 39
B_OFF = B_DIST + 39
B_APREV = B_OFF + 3
B_E = B_APREV + 2
B_ACC = B_E + N_E
B_RES = B_ACC + N_A
B_OBS = B_RES + N_R
B_NSUB = B_OBS + 13  # N_OBS
B_IMP = B_NSUB + 1
B_USEFZ = B_IMP + 1  # 1.0: the packed fuzzy scheduler below runs at every tick (action ignored)
B_FZ = B_USEFZ + 1  # the packed fuzzy scheduler, FZ_LEN slots (hydro_env._fuzzy)
N_BLOCK = B_FZ + FZ_LEN

# --- observation entries (see HydroImpedanceEnv's docstring) ----------------------------
(O_VC, O_DFC, O_DFDT, O_EV, O_EADJ, O_BAND, O_EBAR, O_FLD, O_VALVE, O_APREV0, O_APREV1,
 O_TIME, O_ACC) = range(13)
N_OBS = 13

# --- kernel status flags ---------------------------------------------------------------
FLAG_OK = 0
FLAG_STOP = 1  # an end stop was reached
FLAG_NONPHYSICAL = 2  # a state became non-finite (never expected; guarded anyway)
