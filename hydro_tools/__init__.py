"""Tools around hydro-impedance that the environment itself does not need at run time.

- Shared by every command (and by the baselines' and agents' commands):
  :mod:`hydro_env.tools.protocol` (suites, score), :mod:`hydro_env.tools.outdir` (output
  folders, one-line errors), :mod:`hydro_env.tools.stats`, :mod:`hydro_env.tools.plotting`,
  :mod:`hydro_env.tools.executor` (local worker processes or a Ray cluster).
- ``hydro-bench`` (:mod:`hydro_env.tools.hydro_bench`): the policy benchmark on the fixed
  suites of :mod:`hydro_env.tools.protocol`, for baselines and learned schedulers alike;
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
- The baselines' stored files: :mod:`hydro_env.tools.best_fixed`,
  :mod:`hydro_env.tools.switching`, :mod:`hydro_env.tools.oracle` (the grid searches) and
  :mod:`hydro_env.tools.action_range` (the evidence for the wide action range);
  :mod:`hydro_env.tools.reproduce` (the paper's figures and Table 6);
  :mod:`hydro_env.tools.zoo` (rl-zoo3's files from the agent configs).

Each is a command, ``python -m hydro_env.tools.<name> --help`` (installed name); ``docs/tools.md``
describes them.
"""
