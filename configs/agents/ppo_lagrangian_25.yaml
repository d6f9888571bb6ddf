# PPO-Lagrangian for HydroImpedance-v2 at the constraint budget 25 (constraint cost per 1000
# steps; hydro_env.CONSTRAINT_BUDGETS): the PPO recipe (configs/agents/ppo.yaml) trained on
# the reward minus mu * info["cost"], mu updated by dual ascent after every rollout
# (hydro_env.agents.lagrangian): mu <- clip(mu + lagrangian_lr * ln(R / cost_budget), 0,
# lagrangian_max) on the rollout's constraint rate R. Not tuned further.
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
eval_freq: 500_000
cost_budget: 25
lagrangian_lr: 0.1
lagrangian_init: 0.0
lagrangian_max: 100.0
