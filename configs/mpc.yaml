# the receding-horizon search of mpc and mpc_privileged, chosen on validation.
# Produced by: python -m hydro_env.tools.mpc_runs tune (575 s wall, 2026-12-23).
command: python -m hydro_env.tools.mpc_runs tune
settings:
  horizon: 100
  interval: 10
  grid: [5, 5]
  low: [-1.0, -0.25]
  refine: 1
  tie: 0.01
validation:
  figures:
  - paper_fig11
  - paper_fig12
  - paper_fig13
  - paper_fig14
  train_seeds: 5000..5127
sweep:
- horizon: 100
  interval: 10
  grid: [5, 5]
  low: [-1.0, -1.0]
  refine: 1
  tie: 0.001
  total_cost: 17.413061626221307
  velocity_nrms: 3.2691388261293515
  force_nrms: 2.593413380414876
  wall_s: 189.6
- horizon: 100
  interval: 10
  grid: [5, 5]
  low: [-1.0, -0.5]
  refine: 1
  tie: 0.01
  total_cost: 11.564986301919733
  velocity_nrms: 2.2640344371998284
  force_nrms: 2.5375449491768594
  wall_s: 157.3
- horizon: 100
  interval: 10
  grid: [5, 5]
  low: [-1.0, -0.25]
  refine: 1
  tie: 0.01
  total_cost: 11.522732372179208
  velocity_nrms: 2.251078826736262
  force_nrms: 2.540743294392195
  wall_s: 154.2
- horizon: 50
  interval: 10
  grid: [5, 5]
  low: [-1.0, -0.5]
  refine: 1
  tie: 0.01
  total_cost: 11.853848663636786
  velocity_nrms: 2.1656224502979575
  force_nrms: 2.6765515250789127
  wall_s: 74.3
