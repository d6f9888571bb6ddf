# TD3 hyperparameters for HydroImpedance-v2 (rl-zoo3 style).
policy: MlpPolicy
n_envs: 8
n_timesteps: 200_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [64, 64]}
learning_rate: 1.0e-3
buffer_size: 200_000
batch_size: 256
learning_starts: 5_000
gamma: 0.98
train_freq: 8
gradient_steps: 8
action_noise: {sigma: 0.1}   # Gaussian exploration noise, std in action units
eval_freq: 50_000
