# Plant parameters of the electro-hydraulic actuator (docs/model.md).
# Units are SI. Provenance: "Table 3" = the paper's Table 3; "assumed" = not in the
# paper, documented default. Every field here is a field of hydro_env.ActuatorParams.
m: 175.0            # kg            lumped moving mass, Table 3
A1: 5.0265e-3       # m^2           drive cap-side area (80 mm bore), Table 3
A2: 3.0631e-3       # m^2           drive annulus area (80/50 mm), Table 3
eta: 100.0          # s/m           Coulomb-friction tanh sharpness, Table 3
g: 9.8              # m/s^2         gravitational acceleration, Table 3
Ps: 21.0e6          # Pa            supply pressure, Table 3
Pt: 0.0             # Pa            tank pressure, Table 3
Ct: 0.0             # m^3/(s*Pa)    internal leakage coefficient, Table 3
kqx: 3.5635e-8      # m^3/(s*V*sqrt(Pa)) drive valve flow gain. Paper prints 3.5635e-3 (typo, off by 1e5);
                    #               4WRREH6 B40: 40 L/min at 35 bar/land, 10 V -> 3.5635e-8 (docs/model.md)
kqxL: 3.5635e-8     # same unit     load valve flow gain, same valve type (paper §6)
A_L: 3.8485e-3      # m^2           load-cylinder working area, 70 mm bore (paper §6)
PL_max: 20.0e6      # Pa            load-chamber relief pressure, from dF_Lmax = 76970 N = A_L*20 MPa (Table 5)
beta_e: 7.0e8       # Pa            effective bulk modulus, assumed (mineral oil with hoses)
stroke: 1.0         # m             cylinder stroke L, assumed
s0: 0.1             # m             start position from the retracted end, assumed (x1 = 0 there)
V_d: 1.5e-4         # m^3           dead volume per chamber (lines, ports), assumed
b1: 3000.0          # N*s/m         viscous damping, assumed
b3: 400.0           # N             Coulomb friction amplitude, assumed
dp_lin: 1.0e5       # Pa            half-width of the laminar (linear) band of the regularized orifice root, docs/model.md
u_max: 10.0         # V             servo-valve command saturation, docs/model.md
valve_dynamics: false  # -          second-order spool model on/off (paper neglects it; docs/model.md: default off)
valve_freq: 80.0    # Hz            spool natural frequency when valve_dynamics is on, docs/model.md (> 80 Hz bandwidth)
valve_damping: 0.7  # -             spool damping ratio when valve_dynamics is on, docs/model.md
