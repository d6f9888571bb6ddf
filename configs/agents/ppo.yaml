# PPO hyperparameters for HydroImpedance-v2, in the style of rl-zoo3 (hyperparams/ppo.yml).
# Keys: the train command's own (n_envs, n_timesteps, normalize, policy, policy_kwargs,
# env_kwargs, eval_freq) and any keyword of stable_baselines3.PPO; a rate may also be
# lin_<x>, decaying linearly from x to 0, as in rl-zoo3.
# Chosen on the validation suite (seed 0): gamma 0.99 and 128x128 at 4M steps ended at a
# validation cost of 4.64, against 4.71 for gamma 0.98 and 64x64 at 3M steps and 4.95
# for this config with learning_rate lin_3e-4.
policy: MlpPolicy
n_envs: 32
n_timesteps: 4_000_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [128, 128]}
n_steps: 128          # per env: 4096 samples per update
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
learning_rate: 3.0e-4
clip_range: 0.2
ent_coef: 0.0
eval_freq: 500_000    # env steps between validation runs
