# shift family "noise_x2": twice the sensor noise.
# The white noise of the position and pressure sensors doubled (configs/sensors.yaml:
# 0.5e-6 m and 2e4 Pa), the pressure offsets and the filters unchanged. Commands, plant
# and disturbance as train; 10 s episodes.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: noise_x2
duration: 10.0
sensors: {pos_noise_std: 1.0e-6, pressure_noise_std: 4.0e4}
randomize:
  velocity: {kinds: [constant, steps, sine], range: [0.01, 0.05], steps: [1, 3], ramp: 0.2,
             period: [4.0, 20.0]}
  load: {range: [-4.0, -0.5], steps: [0, 3], ramp: 0.05}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
  disturbance: {probability: 0.5, bias: [-1000.0, 1000.0], amplitude: [0.0, 2000.0],
                period: [2.0, 20.0]}
