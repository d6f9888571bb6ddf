# PPO-Lagrangian at the constraint budget 250 with the clipped cost (hydro_env.agents.lagrangian):
# configs/agents/ppo_lagrangian.yaml with each step's info["cost"] counted at most 1 in the
# penalty and in the dual ascent's rate, so that the episodes whose load leaves the band
# whatever the impedance do not drive the multiplier. Not tuned further.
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
cost_budget: 250
cost_clip: 1.0        # a step's cost counts at most 1 (1 delta RMS of band violation)
lagrangian_lr: 0.1
lagrangian_init: 0.0
lagrangian_max: 100.0
