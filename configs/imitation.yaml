# The recipe of the network that acts as mpc does (hydro_env.agents.imitate.ImitationSpec,
# every field but the seed): behaviour cloning on mpc's decisions, then DAgger.
# python -m hydro_env.tools.imitation_runs train --seeds 0,1,2,3,4 --out runs/imitate
observation: instant+preference
bc_episodes: 64
dagger_rounds: 3
dagger_episodes: 32
epochs: 40
batch_size: 512
learning_rate: 0.001
net_arch: [128, 128]
