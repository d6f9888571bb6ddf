# Numerical settings. Fields of hydro_env.SimParams.
dt_control: 1.0e-3     # s   control period (1 kHz, paper §6)
n_substeps: auto       # -   RK4 plant substeps per control tick: an integer, or "auto" = the fewest
                       #     that keep h*|lambda_max| <= 2.785/stability_margin, with lambda_max the
                       #     analytic stiffest rate of the plant (hydro_env.plant.stiffest_rate).
                       #     Defaults: lambda_max = 5.26e3 1/s -> 4 substeps, h = 2.5e-4 s.
                       #     Justified in tests/test_integration.py (Radau rtol 1e-9, bang-bang)
stability_margin: 2.0  # -   factor between the RK4 real-axis stability limit and h*|lambda_max|
max_substeps: 1000      # -   the most substeps per tick a plant may need; a stiffer plant is refused
