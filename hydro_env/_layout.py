"""Index layout of the flat float64 arrays shared by the packers and the compiled kernel.

The compiled kernel (:mod:`hydro_env._kernel`) cannot take dataclasses, so every
parameter set is packed into a flat array by :mod:`hydro_env.core`; these are the
indices. The reference implementation does not use them.
"""

from __future__ import annotations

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
 G_B1H0, G_B3H0, G_DH0) = range(40)
N_GAINS = 40

# --- controller + sensor state -------------------------------------------------------
(C_TICK, C_STARTED, C_YPREV, C_Z1, C_Z2, C_P1F, C_P2F, C_FF, C_FPREV, C_FRATE,
 C_X2P, C_B1H, C_B2H, C_B3H, C_DH, C_INT, C_APREV, C_ADOT, C_EBAR, C_VM, C_U) = range(21)
N_C = 21

# --- trace channels, one row per control tick -----------------------------------------
(TR_T, TR_VCMD, TR_VADJ, TR_V, TR_FL, TR_FLD, TR_U, TR_X, TR_P1, TR_P2, TR_PL,
 TR_FLM, TR_FRATE, TR_VM, TR_EBAR, TR_UL) = range(16)
N_TR = 16
TRACE_NAMES = ("t", "velocity_command", "velocity_adjusted", "velocity", "load_force",
               "load_force_nominal", "valve", "position", "p1", "p2", "p_load",
               "load_force_measured", "load_force_rate_measured", "velocity_measured",
               "velocity_adjustment", "load_command")

# --- kernel status flags ---------------------------------------------------------------
FLAG_OK = 0
FLAG_STOP = 1  # an end stop was reached
FLAG_NONPHYSICAL = 2  # a state became non-finite (never expected; guarded anyway)
