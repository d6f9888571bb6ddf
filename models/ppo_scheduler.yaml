algo: ppo
command: hydro-train --algo ppo --config configs/agents/ppo.yaml --seed 2 --n-envs
  32 --timesteps 4000000 --out runs/ppo_shipped --overwrite --no-progress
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
env_kwargs: {}
resumed_from: null
validation:
  paper:
  - paper_fig11
  - paper_fig12
  - paper_fig13
  - paper_fig14
  train_seeds: 5000..5499
fuzzy_validation:
  total_cost: 6.657511487200548
  velocity_rmse_mm_s: 3.638395065613458
  force_violation_rms_kN: 7.009604194918781
steps: 1500000
validation_result:
  total_cost: 4.405364386593679
  velocity_rmse_mm_s: 6.0794155154550165
  force_violation_rms_kN: 5.082758468725277
wall_time_s: 163.4
selected_on: the validation suite (lowest mean cost of the periodic validation runs)
normalization:
  obs_mean:
  - 0.6002821421894917
  - -0.022953650105128825
  - 0.1451777742016479
  - 0.2705705130624897
  - 0.11351287628206107
  - -0.6959018016611005
  - 0.09382082184138056
  - 0.22442807006266943
  - 0.12015895522523275
  - 0.2568842020112593
  - 0.537697737909888
  - 0.4970539346595831
  - -0.00013851745799979887
  obs_var:
  - 0.05472380532273269
  - 0.006815715997813061
  - 0.07981468988239826
  - 13.991797281911312
  - 13.198911209419233
  - 7.7365816856343175
  - 6.162449387919715
  - 0.07731943785193796
  - 0.04346732933942186
  - 0.5313230147577604
  - 0.4373372647672902
  - 0.08305697404331644
  - 0.010363847812054731
  clip_obs: 10.0
  epsilon: 1.0e-08
