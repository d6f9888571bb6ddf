# rl-zoo3 hyperparameters of HydroImpedance-v2 for SAC, generated from
# configs/agents/sac.yaml (the source; edit that file, then run
# `python -m hydro_env.tools.zoo_files --write`). eval_freq is rl-zoo3's --eval-freq flag.
HydroImpedance-v2:
  policy: MlpPolicy
  n_envs: 8
  n_timesteps: 200000
  normalize:
    norm_obs: true
    norm_reward: true
    clip_reward: 10.0
  policy_kwargs:
    net_arch:
    - 128
    - 128
  learning_rate: 0.0003
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  gamma: 0.99
  tau: 0.01
  train_freq: 8
  gradient_steps: 8
