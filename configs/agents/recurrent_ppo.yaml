# RecurrentPPO hyperparameters for HydroImpedance-v2 (sb3-contrib; an LSTM policy, which
# may infer the hidden load and plant spread from the observation's history).
# The PPO recipe (configs/agents/ppo.yaml) with a 64-unit LSTM shared by actor and critic
# before 64x64 heads; rollouts of 128 steps per env carry the LSTM state. Not tuned further.
policy: MlpLstmPolicy
n_envs: 32
n_timesteps: 4_000_000
normalize: {norm_obs: true, norm_reward: true, clip_reward: 10.0}
policy_kwargs: {net_arch: [64, 64], lstm_hidden_size: 64}
n_steps: 128          # per env: 4096 samples per update
batch_size: 1024
n_epochs: 10
gamma: 0.99
gae_lambda: 0.95
learning_rate: 3.0e-4
clip_range: 0.2
ent_coef: 0.0
eval_freq: 500_000
