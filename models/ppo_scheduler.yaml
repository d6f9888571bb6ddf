algo: ppo
command: hydro-train sweep --algo ppo --config configs/agents/ppo.yaml --seeds 0,1,2
  --jobs 2 --out runs/ppo_v2 --overwrite
config_file: configs/agents/ppo.yaml
config:
  policy: MlpPolicy
  n_envs: 32
  n_timesteps: 4000000
  normalize:
    norm_obs: true
    norm_reward: true
    clip_reward: 10.0
  policy_kwargs:
    net_arch:
    - 128
    - 128
  n_steps: 128
  batch_size: 1024
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  eval_freq: 500000
scenario: train
seed: 2
n_envs: 32
residual: false
env_kwargs:
  observation: instant
resumed_from: null
validation:
  paper:
  - paper_fig11
  - paper_fig12
  - paper_fig13
  - paper_fig14
  train_seeds: 5000..5499
fuzzy_validation:
  total_cost: 65.53601900782657
  velocity_rmse_mm_s: 3.638395065613458
  force_violation_rms_kN: 7.009604194918781
best_fixed_validation:
  total_cost: 31.034354749214778
  velocity_rmse_mm_s: 6.961305283901333
  force_violation_rms_kN: 3.7960479641843694
steps: 3500000
wall_time_s: 551.4
validation_result:
  total_cost: 13.301469414437996
  velocity_rmse_mm_s: 4.316373870049803
  force_violation_rms_kN: 5.314636249148932
  figures_dominated:
  - paper_fig11
selected_on: 'hydro-train select over runs/ppo_v2/seed0-2 (this command''s three seeds):
  the lowest validation cost of their 24 checkpoints, then the fewest paper figures
  a constant dominates (seed 2 at 3.5M steps, 13.301, 0.429 x best_fixed; seeds 0
  and 1: 14.059 and 13.436). v1''s rule, which the run''s own best_model.zip followed,
  picks the same checkpoint of seed 2'
normalization:
  obs_mean:
  - 0.6032487127118272
  - -0.044730268826975735
  - 0.06301426081006299
  - 0.6123921827067714
  - 0.016508011616273372
  - -0.5717843447853223
  - 0.5895130024022986
  - 0.2274180550441038
  - 0.10816997212929169
  - 0.3463383449388114
  - 0.3649953965706066
  - 0.4982976825473204
  - -0.00028720071019821874
  obs_var:
  - 0.055559913558088404
  - 0.02800824579542432
  - 0.02839107244265741
  - 5.807724763724895
  - 2.6185780322114853
  - 11.664638297306867
  - 4.1910323275858685
  - 0.08180239137773086
  - 0.00950334860772211
  - 0.8232450863603602
  - 0.6513480396763317
  - 0.0833844539229316
  - 0.010544513727219786
  clip_obs: 10.0
  epsilon: 1.0e-08
