# Numerical settings. Fields of hydro_env.SimParams.
dt_control: 1.0e-3   # s   control period (1 kHz, paper §6)
n_substeps: 10       # -   RK4 plant substeps per control tick (1e-4 s). Justified in tests/test_integration.py:
                     #     convergence against scipy Radau (rtol 1e-9) and bang-bang stability
