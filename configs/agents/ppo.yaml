# PPO hyperparameters for HydroImpedance-v0, in the style of rl-zoo3 (hyperparams/ppo.yml).
# Keys: the train command's own (n_envs, n_timesteps, normalize, policy, policy_kwargs,
# env_kwargs, eval_freq) and any keyword of stable_baselines3.PPO.
policy: MlpPolicy
n_envs: 32
n_timesteps: 4_000_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [64, 64]}
n_steps: 128          # per env: 4096 samples per update
batch_size: 1024
n_epochs: 10
gamma: 0.98
gae_lambda: 0.95
learning_rate: 3.0e-4
clip_range: 0.2
ent_coef: 0.0
eval_freq: 500_000    # env steps between validation runs
