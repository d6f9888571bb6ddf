algo: ppo_lagrangian
command: python -m hydro_env.tools.reference_runs run --out results/reference --jobs
  2 --algos ppo_lagrangian_residual,ppo
date: '2026-12-24'
eval_freq: 100000
family: on_policy
label: ppo_lagrangian_residual
machine:
  cores: 2
  cpu: AMD EPYC
  gymnasium: 1.4.0
  load_1min: 0.99
  morl_baselines: 1.3.0
  numba: 0.68.1
  numpy: 2.4.6
  os: Linux 6.18.44-fc-v5701
  python: 3.11.7
  sb3_contrib: 2.9.2
  stable_baselines3: 2.9.2
  torch: 2.13.0+cpu
recipe: configs/agents/ppo_lagrangian_residual.yaml
residual: best_fixed
seeds:
- 0
- 1
- 2
- 3
- 4
timesteps: 500000
