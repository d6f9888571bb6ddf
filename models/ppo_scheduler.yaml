algo: ppo
command: hydro-train --algo ppo --config configs/agents/ppo.yaml --seed 0 --n-envs
  32 --timesteps 4000000 --out runs/ppo_shipped --overwrite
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
    - 64
    - 64
  n_steps: 128
  batch_size: 1024
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  eval_freq: 500000
scenario: train
seed: 0
n_envs: 32
residual: false
env_kwargs: {}
resumed_from: null
validation:
  paper:
  - paper_fig11
  - paper_fig12
  - paper_fig13
  - paper_fig14
  train_seeds: 5000..5999
fuzzy_validation:
  cost: 62.644076730744324
  velocity_rmse_mm_s: 4.41921618221741
  force_violation_rms_kN: 7.622584800792709
steps: 4001792
steps_this_run: 4001792
wall_time_s: 344.7
steps_per_s: 11610.7
validation_result:
  cost: 26.314425150099176
  velocity_rmse_mm_s: 4.27898113170304
  force_violation_rms_kN: 6.862840451017835
interrupted: false
best_fixed_validation:
  cost: 32.62732748741807
  velocity_rmse_mm_s: 6.873478601467949
  force_violation_rms_kN: 5.212348559043387
torch: 2.13.0+cpu
normalization:
  obs_mean:
  - 0.6019961187650009
  - -0.03888543968112609
  - 0.047117720789849805
  - 0.19612447044470968
  - -0.001399696727641018
  - 0.012760038464918294
  - 0.19489526885375347
  - 0.229429294627257
  - 0.11275592302679732
  - 0.1855728274468106
  - -0.16536215571374174
  - 0.4992850936898598
  - -0.00030738278187830156
  obs_var:
  - 0.055190647221527354
  - 0.03195354277969614
  - 0.01666409622954287
  - 3.7797815724341652
  - 0.5102165600105217
  - 18.284959410855645
  - 3.387311550072676
  - 0.08325711127264854
  - 0.003526363208924391
  - 0.7707023507801933
  - 0.7120563209578998
  - 0.08339667208097545
  - 0.010573406379284025
  clip_obs: 10.0
  epsilon: 1.0e-08
