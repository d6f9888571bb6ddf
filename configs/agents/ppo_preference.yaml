# PPO conditioned on the preference: one network for every trade-off lambda between the
# velocity and the force term (docs/env.md "The trade-off as an input"). Each training
# episode draws its lambda from [0.05, 0.95]; the observation shows it (instant+preference);
# validation averages the validation suite over the benchmark's preference set
# (hydro_env.benchmark.protocol.PREFERENCES), against best_fixed of each preference.
# Otherwise configs/agents/ppo.yaml's recipe.
#     hydro-train --algo ppo --config configs/agents/ppo_preference.yaml --seed 0
policy: MlpPolicy
n_envs: 32
n_timesteps: 4_000_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [128, 128]}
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
