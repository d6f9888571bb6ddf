# The recipe of the cost-to-go network (hydro_env.agents.amortized.CostToGoSpec, every field
# but the seed): it predicts each of mpc's 25 grid candidates' rollout cost from the
# controller observation, fitted to the teacher data of python -m hydro_env.tools.teacher_data.
observation: controller+preference
net_arch: [256, 256]
epochs: 60
batch_size: 512
learning_rate: 0.001
tie: 0.01
# the data: mpc drives bc_episodes train draws (seeds 0..479); then dagger_rounds rounds in
# which the network drives dagger_episodes draws (480..679, 680..879), mpc labels the states
# it visits, and the network is fitted again on every label so far
bc_episodes: 480
dagger_rounds: 2
dagger_episodes: 200
