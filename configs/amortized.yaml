# The recipe of the cost-to-go network (hydro_env.agents.amortized.CostToGoSpec, every field
# but the seed): it predicts each of mpc's 25 grid candidates' rollout cost from the
# controller observation, fitted to the teacher data of python -m hydro_env.tools.teacher_data.
observation: controller+preference
net_arch: [256, 256]
epochs: 60
batch_size: 512
learning_rate: 0.001
tie: 0.01
