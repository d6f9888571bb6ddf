# Impedance rule (paper Eq. 21) and the fuzzy scheduler's scaling (paper Table 5).
# Fields of hydro_env.ImpedanceParams.
delta_frac: 0.1       # -        allowed band half-width delta = 0.1*F_Ld (paper §6: impedance active beyond 10%)
m_c_min: 100.0        # N*s^2/m  Table 5
m_c_max: 1000.0       # N*s^2/m  Table 5
b_c_min: 8.0e5        # N*s/m    Table 5
b_c_max: 4.0e6        # N*s/m    Table 5
m_c_default: 550.0    # N*s^2/m  constant schedule when none is given: M = 0.5 (ours)
b_c_default: 2.4e6    # N*s/m    constant schedule when none is given: B = 0.5 (ours)
v_min: 0.0            # m/s      Table 5
v_max: 0.05           # m/s      Table 5
dFdt_min: 0.0         # N/s      Table 5
dFdt_max: 1.0e5       # N/s      Table 5
dF_Lmax: 76970.0      # N        Table 5 (= A_L * 20 MPa)
# The environment's default action range ("wide", log-scaled in m_c and b_c; ours). It holds
# the best constant of every paper figure and, within 0.3 % of cost, of every train draw, and
# reaches below the damping at which the loop oscillates (b_c ~ 1e4 N*s/m at m_c = 1000):
# docs/benchmark.md, "The action range", gives the measurement. Table 5's box above stays
# the fuzzy scheduler's output range and the env's action_range="paper".
wide_m_c_min: 1.0     # N*s^2/m
wide_m_c_max: 1.0e5   # N*s^2/m
wide_b_c_min: 1.0e2   # N*s/m
wide_b_c_max: 1.0e8   # N*s/m
