algo: ppo
command: hydro-train sweep --algo ppo --config configs/agents/ppo_preference_residual.yaml
  --residual best_fixed_per_preference --seeds 0,1,2 --jobs 2 --out runs/pref_residual_v2
  --overwrite
config_file: configs/agents/ppo_preference_residual.yaml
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
    log_std_init: -1.5
  env_kwargs:
    observation: instant+preference
    preference: random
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
residual: best_fixed_per_preference
env_kwargs:
  observation: instant+preference
  preference: random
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
  velocity_rmse_mm_s: 3.6383950656134583
  force_violation_rms_kN: 7.009604194918781
best_fixed_validation:
  total_cost: 22.441394214077427
  velocity_rmse_mm_s: 7.30903740702496
  force_violation_rms_kN: 3.6685254730577244
residual_table:
- preference: 0.1
  m_c: 316.22776601683796
  b_c: 1778279.410038923
- preference: 0.25
  m_c: 1.0
  b_c: 1000000.0
- preference: 0.5
  m_c: 1.0
  b_c: 562341.3251903491
- preference: 0.75
  m_c: 1.0
  b_c: 177827.94100389228
- preference: 0.9
  m_c: 1.0
  b_c: 100000.0
steps: 500000
wall_time_s: 77.5
validation_result:
  total_cost: 10.880817894784629
  velocity_rmse_mm_s: 4.980660737585353
  force_violation_rms_kN: 4.83061734399542
  figures_dominated: []
selected_on: 'hydro-train select over runs/pref_residual_v2/seed0-2 (this command''s
  three seeds): the lowest mean validation cost over the preference set of their 24
  checkpoints, then the fewest paper figures a constant dominates (seed 2 at 500k
  steps, 10.881, 0.485 x the mean of best_fixed of each preference; the best of seeds
  0 and 1: 12.289 and 11.400)'
normalization:
  obs_mean:
  - 0.5981739785140817
  - -0.0371399357456471
  - 0.06411951385107155
  - 0.2491776449539834
  - 0.033136357873802945
  - -0.5810197416433849
  - 0.17134453948765704
  - 0.22666469347751195
  - 0.1162704673668238
  - -0.7024536043118461
  - 0.19749148845403092
  - 0.49194463182993303
  - 0.00028413450061416277
  - 0.4782713825593314
  obs_var:
  - 0.05810764598620202
  - 0.018948344731493875
  - 0.020568417988185223
  - 8.582738026558678
  - 4.378536169148797
  - 7.0715826796689925
  - 6.486637981829521
  - 0.08389112578030573
  - 0.008912128918530637
  - 0.17786517228568982
  - 0.10493379124401911
  - 0.0826068901863563
  - 0.012001355447227425
  - 0.0691311651668779
  clip_obs: 10.0
  epsilon: 1.0e-08
