# EDOBC inner loop (paper Eqs. 27-49). Fields of hydro_env.EdobcParams.
# The paper's Table 4 (controller gains) is missing: every gain below is ours.
# How they were chosen: `python -m hydro_env.tools.tune_edobc` (see its docstring and docs/model.md,
# "EDOBC gains and how they were chosen"): a two-stage random search that minimizes the worst normalized tracking
# tracking requirement on paper_fig7 and paper_fig11-14 with sensor noise, the 16 plant
# corners and the optional spool model; together with the filter cut-offs in sensors.yaml.
load_model: measured  # -        "measured": measured F_L in the observer and feedforward (default,
                      #          on evidence: paper §4 and tests/test_edobc.py); "b2": the paper's
                      #          b2_hat*s_g(x2)*x2^2 model
lam: 3.0              # 1/s      integral weight of s = x2_tilde + lam*int(x2_tilde) (Eq. 35)
c1: 210.0             # 1/s      velocity-loop gain (Eq. 37)
c2: 68.0              # 1/s      pressure-loop gain (Eq. 49)
k2: 1.0               # -        weight of s in V2 (Eq. 39)
k3: 1.0e12            # -        weight of z3 in V3 (Eq. 53); enters u_b as (k3/k2)*(A1/m)*s
w1: 1.0e4             # N*s/m    observer injection (Eq. 27): observer pole w1/m = 57 1/s
k11: 6.0e8            # -        b1_hat adaptation (Eq. 29 with corrector Eq. 41)
k12: 0.0              # -        b2_hat adaptation (Eq. 30/42); used only with load_model: b2
k13: 1.5e5            # -        b3_hat adaptation (Eq. 31/43)
k14: 9.0e7            # -        d_hat adaptation (Eq. 32/44)
alpha_dot_cutoff: 70.0  # Hz     1st-order low-pass of the backward difference giving alpha3_dot
# Initial estimates: `python -m hydro_env.tools.identify` (quasi-static sweep through 0.01-0.03 m/s
# against the nominal load, ideal sensors, least squares; the paper identified at 0.02 m/s).
# b2_hat starts from the nominal load b2(u_l,nominal) of each scenario.
b1_hat0: 3000.1       # N*s/m    identified
b3_hat0: 400.0        # N        identified
d_hat0: 0.0           # N        initial disturbance estimate
# Projection sets (ours; the paper has none): estimates are clamped after every update.
b1_bounds: [0.0, 2.0e4]     # N*s/m
b2_bounds: [0.0, 5.0e8]     # N*s^2/m^2  (b2 at u_l = -0.3 V is 5.0e8)
b3_bounds: [0.0, 3.0e3]     # N
d_bounds: [-3.0e4, 3.0e4]   # N
integral_limit: 0.05  # m        anti-windup bound of int(x2_tilde)
dp_min: 1.0e5         # Pa       floor of the valve pressure drops inside f3
