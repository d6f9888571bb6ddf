# shift family "step_sequences": long random step sequences.
# 5-8 load steps and 3-6 velocity steps in 16 s episodes (train: 0-3 load steps and
# 1-3 velocity steps in 10 s); loads from train's range, velocities 0.01-0.035 m/s
# (0.56 m of travel at most, inside the 0.9 m free stroke with room for the impedance
# to speed up).
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: step_sequences
duration: 16.0
randomize:
  velocity: {kinds: [steps], range: [0.01, 0.035], steps: [3, 6], ramp: 0.2}
  load: {range: [-4.0, -0.5], steps: [5, 8], ramp: 0.05}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
