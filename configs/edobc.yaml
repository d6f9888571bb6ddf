# EDOBC inner loop (SPEC §4, paper Eqs. 27-49). Fields of hydro_env.EdobcParams.
# The paper's Table 4 (controller gains) is missing: every gain below is ours.
# How they were chosen: see the "Gains" section of README.md (tuning on paper_fig7 and
# paper_fig11-14 with the default sensor noise, then checked on the 16 plant corners).
load_model: measured  # "measured": measured F_L in the feedforward (default, on evidence: SPEC §4
                      # and tests/test_edobc.py); "b2": the paper's b2_hat*s_g(x2)*x2^2 model
lam: 3.0              # 1/s      integral weight of s = x2_tilde + lam*int(x2_tilde) (Eq. 35)
c1: 300.0              # 1/s      velocity-loop gain (Eq. 37)
c2: 65.0              # 1/s      pressure-loop gain (Eq. 49)
k2: 1.0               # -        weight of s in V2 (Eq. 39)
k3: 1.0e12            # -        weight of z3 in V3 (Eq. 53); enters u_b as (k3/k2)*(A1/m)*s
w1: 1.2e4             # N*s/m    observer injection (Eq. 27): observer pole w1/m = 171 1/s
k11: 2.5e8            # -        b1_hat adaptation (Eq. 29 with corrector Eq. 41)
k12: 0.0              # -        b2_hat adaptation (Eq. 30/42); used only with load_model: b2
k13: 1.8e5            # -        b3_hat adaptation (Eq. 31/43)
k14: 1.5e7            # -        d_hat adaptation (Eq. 32/44)
alpha_dot_cutoff: 20.0   # Hz    low-pass of the filtered difference that gives alpha3_dot
b1_hat0: 3000.1       # N*s/m    initial estimate: identification at 0.02 m/s (see below)
b3_hat0: 400.0         # N        initial estimate: identification at 0.02 m/s (see below)
d_hat0: 0.0           # N        initial estimate
b1_bounds: [0.0, 2.0e4]     # N*s/m     projection set (ours; the paper has no projection)
b2_bounds: [0.0, 5.0e8]     # N*s^2/m^2 projection set (b2 at u_l = -0.3 V is 5.0e8)
b3_bounds: [0.0, 3.0e3]     # N         projection set
d_bounds: [-3.0e4, 3.0e4]   # N         projection set
integral_limit: 0.05  # m        anti-windup bound of int(x2_tilde)
dp_min: 1.0e5         # Pa       floor of the valve pressure drops inside f3
