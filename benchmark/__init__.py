"""The shared benchmark library: what the baselines, the agents and the commands all use.

It sits above the runtime (``hydro_env``) and below the baselines, and imports the runtime
only:

- :mod:`hydro_env.benchmark.protocol`: the suites (``train``, ``validation``, ``test``,
  ``shift``), the normalized score, the ladder's reference names;
- :mod:`hydro_env.benchmark.outdir`: output folders that are written whole or not at all,
  one-line command-line errors;
- :mod:`hydro_env.benchmark.stats`: bootstrap intervals;
- :mod:`hydro_env.benchmark.plotting`: the figures' shared drawing code;
- :mod:`hydro_env.benchmark.executor`: local worker processes or a Ray cluster.
"""
