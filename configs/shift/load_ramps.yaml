# shift family "load_ramps": the load changes as slow ramps, not steps.
# train's load steps have 50 ms ramps; here each of 1-3 load changes ramps over 1-3 s
# (one ramp length per episode). Velocity commands 0.01-0.04 m/s (0.6 m of travel at
# most in the 15 s episodes, inside the 0.9 m free stroke with room for the impedance
# to speed up), plant as train.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: load_ramps
duration: 15.0
randomize:
  velocity: {kinds: [constant, steps], range: [0.01, 0.04], steps: [1, 2], ramp: 0.2}
  load: {range: [-4.0, -0.5], steps: [1, 3], ramp: [1.0, 3.0]}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
