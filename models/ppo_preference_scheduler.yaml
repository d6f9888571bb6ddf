algo: ppo
command: hydro-train sweep --algo ppo --config configs/agents/ppo_preference_residual.yaml
  --residual best_fixed_per_preference --seeds 0,1,2 --jobs 2 --out runs/pref_residual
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
seed: 1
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
  total_cost: 6.657511487200549
  velocity_rmse_mm_s: 3.6383950656134583
  force_violation_rms_kN: 7.009604194918781
best_fixed_validation:
  total_cost: 2.7850616998429416
  velocity_rmse_mm_s: 7.93077237229901
  force_violation_rms_kN: 4.339407462998274
residual_table:
- preference: 0.1
  m_c: 31622.776601683792
  b_c: 100000000.0
- preference: 0.25
  m_c: 316.2277660168379
  b_c: 56234132.51903491
- preference: 0.5
  m_c: 100.0
  b_c: 56234.13251903491
- preference: 0.75
  m_c: 31.622776601683793
  b_c: 5623.413251903491
- preference: 0.9
  m_c: 31.622776601683793
  b_c: 5623.413251903491
steps: 3000000
wall_time_s: 741.7
checkpoint: true
selected_on: 'hydro-train select over runs/pref_residual/seed0-2 (this recipe) and two seeds of
  configs/agents/ppo_preference.yaml without the residual: none is at 0.85 x best_fixed''s
  validation cost, so the lowest mean validation cost over the preference set (seed 1 at 3M steps,
  0.971 x best_fixed of each preference)'
validation_result:
  total_cost: 2.704318065644461
  velocity_rmse_mm_s: 8.283703814405413
  force_violation_rms_kN: 4.731797526590058
  figures_dominated:
  - paper_fig11
  - paper_fig13
normalization:
  obs_mean:
  - 0.5985883727866474
  - -0.010160650747978821
  - 0.08039530508505326
  - -0.1532936652770646
  - -0.03477210989006484
  - -0.02623002116439437
  - -0.07680773984614954
  - 0.2332596647718702
  - 0.1293303705901911
  - 0.028441212990151402
  - 0.09784310149102922
  - 0.49832518196419834
  - -6.628788494080008e-05
  - 0.49484704755830866
  obs_var:
  - 0.05795396656230588
  - 0.021862620975120196
  - 0.035959370429185726
  - 9.96517772989315
  - 5.796789846572199
  - 9.46481359534573
  - 8.350302015982159
  - 0.0852625713208684
  - 0.01668633530441402
  - 0.4233873532786467
  - 0.5557344545714334
  - 0.08310129153500731
  - 0.010748369261947811
  - 0.0687832849646863
  clip_obs: 10.0
  epsilon: 1.0e-08
