# PPO-Lagrangian residual on best_fixed (hydro-train --algo ppo_lagrangian --residual
# best_fixed): the policy's action is added to the stored best constant's, so training starts
# at best_fixed and learns what to change. The rest is configs/agents/ppo_lagrangian_clipped.yaml
# (budget 250, each step's cost counted at most 1), but for the exploration: the Gaussian
# starts narrow (log_std_init -1.5, a standard deviation of 0.22 in the [-1, 1] action, as
# configs/agents/ppo_preference_residual.yaml), so that training improves on the base
# locally. Measured, one seed of 500k steps each (validation suite, final model): with the
# default log_std_init (0) the residual drifted below best_fixed's within-250 fraction
# (0.310 against 0.341) as the cost fell; with -1.5 it kept 0.377 at a velocity RMSE of
# 4.67 mm/s (best_fixed 6.96). Not tuned further.
policy: MlpPolicy
n_envs: 32
n_timesteps: 4_000_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [128, 128], log_std_init: -1.5}
n_steps: 128          # per env: 4096 samples per update
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
learning_rate: 3.0e-4
clip_range: 0.2
ent_coef: 0.0
eval_freq: 500_000
cost_budget: 250
cost_clip: 1.0        # a step's cost counts at most 1 (1 delta RMS of band violation)
lagrangian_lr: 0.1
lagrangian_init: 0.0
lagrangian_max: 100.0
