# PPO conditioned on the preference, acting on top of best_fixed of the preference its
# observation shows (hydro-train --residual best_fixed_per_preference): one network for
# every trade-off lambda that starts at the best constant of each preference and learns
# what to change. The rest is configs/agents/ppo_preference.yaml's recipe, but for the
# exploration: the Gaussian starts narrow (log_std_init -1.5, a standard deviation of
# 0.22 in the [-1, 1] action, half a decade of m_c or b_c) so that training improves on
# the base locally; with the default (1.0) the mean had drifted to 1.5-1.7x the base's
# validation cost after 500k steps (seeds 0, 1).
#     hydro-train --algo ppo --config configs/agents/ppo_preference_residual.yaml \
#         --residual best_fixed_per_preference --seed 0
policy: MlpPolicy
n_envs: 32
n_timesteps: 4_000_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [128, 128], log_std_init: -1.5}
env_kwargs: {observation: instant+preference, preference: random}
n_steps: 128          # per env: 4096 samples per update
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
learning_rate: 3.0e-4
clip_range: 0.2
ent_coef: 0.0
eval_freq: 500_000    # env steps between validation runs
