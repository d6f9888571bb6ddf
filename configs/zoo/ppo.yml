# rl-zoo3 hyperparameters of HydroImpedance-v2 for PPO, generated from
# configs/agents/ppo.yaml (the source; edit that file, then run
# `python -m hydro_env.tools.zoo_files --write`). eval_freq is rl-zoo3's --eval-freq flag.
HydroImpedance-v2:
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
