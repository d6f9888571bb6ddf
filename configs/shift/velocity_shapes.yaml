# shift family "velocity_shapes": velocity ramps and fast sines.
# Velocity changes ramp over 1-4 s (train: 0.2 s), or a sine has a 1.5-4 s period
# (train: 4-20 s), within 0.01-0.04 m/s (0.6 m of travel at most in the 15 s episodes).
# Load and plant as train.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: velocity_shapes
duration: 15.0
randomize:
  velocity: {kinds: [steps, sine], range: [0.01, 0.04], steps: [1, 2], ramp: [1.0, 4.0],
             period: [1.5, 4.0]}
  load: {range: [-4.0, -0.5], steps: [0, 3], ramp: 0.05}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
