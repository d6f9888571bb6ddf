# TQC hyperparameters for HydroImpedance-v2 (rl-zoo3 style; sb3-contrib's TQC, truncated
# quantile critics). The SAC recipe (configs/agents/sac.yaml) with TQC's default critics
# (2 networks of 25 quantiles, 2 dropped per network); not tuned further.
policy: MlpPolicy
n_envs: 8
n_timesteps: 200_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [128, 128]}
learning_rate: 3.0e-4
buffer_size: 200_000
batch_size: 256
learning_starts: 5_000
gamma: 0.99
tau: 0.01
train_freq: 8
gradient_steps: 8
eval_freq: 50_000
