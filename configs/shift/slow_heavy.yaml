# shift family "slow_heavy": at and beyond train's slowest commands and most throttled
# load valve. Velocity commands 0.005-0.012 m/s (train: from 0.01), load commands
# -0.5 .. -0.3 V (train: up to -0.5 V): F_Ld of about 4-60 kN at a crawl.
# Plant as train; 10 s episodes.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: slow_heavy
duration: 10.0
randomize:
  velocity: {kinds: [constant, steps], range: [0.005, 0.012], steps: [1, 2], ramp: 0.2}
  load: {range: [-0.5, -0.3], steps: [0, 3], ramp: 0.05}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
