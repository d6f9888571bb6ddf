"""The commands around hydro-impedance: the top layer, which may import every other.

What they share with the baselines and the agents (suites and score, output folders,
statistics, plots, the executor) is the layer below the baselines, :mod:`hydro_env.benchmark`.

- ``hydro-bench`` (:mod:`hydro_env.tools.hydro_bench`): the policy benchmark on the fixed
  suites of :mod:`hydro_env.benchmark.protocol`, for baselines and learned schedulers alike;
  :mod:`hydro_env.tools.seed_report` summarizes training seeds from its output.
- ``hydro-fuzzy`` (:mod:`hydro_env.tools.fuzzy_cli`): the Mamdani tables, shown, tuned
  by CMA-ES or distilled from a learned scheduler (:mod:`hydro_env.baselines.fuzzy_learn`).
- :mod:`hydro_env.tools.headroom`: how far above ``oracle_const`` two richer hindsight
  schedules get (per-episode switching, piecewise-constant in time).
- Speed: :mod:`hydro_env.tools.bench_sim` (the compiled closed loop),
  :mod:`hydro_env.tools.bench_env` (Gymnasium steps/s against Pendulum-v1),
  :mod:`hydro_env.tools.bench_fuzzy` (the fuzzy scheduler),
  :mod:`hydro_env.tools.bench_train` (SB3 training throughput).
- Calibration: :mod:`hydro_env.tools.tune_edobc` (how the EDOBC gains were chosen) and
  :mod:`hydro_env.tools.identify` (the initial friction estimates).
- The baselines' stored files: :mod:`hydro_env.tools.search_best_fixed`,
  :mod:`hydro_env.tools.tune_switching`, :mod:`hydro_env.tools.oracle_tables` (the grid searches) and
  :mod:`hydro_env.tools.action_range` (the evidence for the wide action range);
  :mod:`hydro_env.tools.reproduce` (the paper's figures and Table 6);
  :mod:`hydro_env.tools.zoo_files` (rl-zoo3's files from the agent configs).

Each is a command, ``python -m hydro_env.tools.<name> --help`` (installed name); ``docs/tools.md``
describes them.
"""
