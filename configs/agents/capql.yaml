# CAPQL (MORL-Baselines; Lu, Herman and Yu, 2023) on mo-hydro-impedance-v2: one SAC-style
# network conditioned on the weight vector (w_v, w_F), trained on the vector reward.
# Keys: the MORL-Baselines CAPQL constructor's (the library's defaults otherwise); one
# gradient update per environment step. Not tuned.
learning_rate: 3.0e-4
gamma: 0.99
tau: 0.005
buffer_size: 200_000
batch_size: 128
net_arch: [128, 128]
num_q_nets: 2
alpha: 0.2
learning_starts: 1000
gradient_updates: 1
