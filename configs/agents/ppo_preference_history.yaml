# PPO conditioned on the preference, residual on best_fixed of the preference its
# observation shows, as configs/agents/ppo_preference_residual.yaml, with two changes:
# - the history observation (history+preference: the force rate, EDOBC's disturbance
#   estimate and the low-passed band ratio, band excess, velocity error and adjustment,
#   hydro_env.features), so that it can tell a lasting overload from a passing one;
# - reward_scale best_fixed_per_preference: each episode's training rewards divided by
#   best_fixed's tuning cost at its preference, so that every preference weighs the same
#   in the gradient (docs/tools.md "Training").
#     hydro-train sweep --algo ppo --config configs/agents/ppo_preference_history.yaml \
#         --residual best_fixed_per_preference --seeds 0,1,2
policy: MlpPolicy
n_envs: 32
n_timesteps: 4_000_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [128, 128], log_std_init: -1.5}
env_kwargs: {observation: history+preference, preference: random}
reward_scale: best_fixed_per_preference
n_steps: 128          # per env: 4096 samples per update
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
learning_rate: 3.0e-4
clip_range: 0.2
ent_coef: 0.0
eval_freq: 500_000    # env steps between validation runs
