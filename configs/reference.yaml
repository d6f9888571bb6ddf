# The reference runs of docs/benchmark.md "Reference results":
#   python -m hydro_env.tools.reference_runs run --out results/reference --jobs 2
# Each algorithm trains with its recipe (configs/agents/), on the `train` scenario, for its
# family's fixed budget of environment steps (the same for every seed), validated on the
# `validation` suite every `eval_freq` steps; its final model is then run on `test` and
# `shift`. The budgets are what the 2-core reference machine could run in one session for
# every algorithm and seed: smaller than the recipes' own n_timesteps.
families:
  on_policy: {timesteps: 500_000, eval_freq: 100_000}   # PPO, PPO-Lagrangian, RecurrentPPO
  off_policy: {timesteps: 50_000, eval_freq: 10_000}    # SAC, TD3, TQC
  morl: {timesteps: 20_000, eval_freq: 5_000}           # CAPQL on mo-hydro-impedance-v1
# label: the algorithm (hydro-train's --algo, or capql), its recipe, family and seeds, and
# optionally the base scheduler its policy acts on top of (hydro-train's --residual)
algorithms:
  ppo_lagrangian_250: {algo: ppo_lagrangian, config: ppo_lagrangian.yaml, family: on_policy, seeds: 5}
  ppo: {algo: ppo, config: ppo.yaml, family: on_policy, seeds: 10}
  sac: {algo: sac, config: sac.yaml, family: off_policy, seeds: 5}
  td3: {algo: td3, config: td3.yaml, family: off_policy, seeds: 5}
  tqc: {algo: tqc, config: tqc.yaml, family: off_policy, seeds: 5}
  recurrent_ppo: {algo: recurrent_ppo, config: recurrent_ppo.yaml, family: on_policy, seeds: 5}
  ppo_lagrangian_25: {algo: ppo_lagrangian, config: ppo_lagrangian_25.yaml, family: on_policy, seeds: 5}
  ppo_lagrangian_clipped: {algo: ppo_lagrangian, config: ppo_lagrangian_clipped.yaml, family: on_policy, seeds: 5}
  ppo_lagrangian_residual: {algo: ppo_lagrangian, config: ppo_lagrangian_residual.yaml, family: on_policy, seeds: 5, residual: best_fixed}
  capql: {algo: capql, config: capql.yaml, family: morl, seeds: 5}
