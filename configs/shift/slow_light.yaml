# shift family "slow_light": at and beyond train's slowest commands and widest-open load
# valve. Velocity commands 0.005-0.012 m/s (train: from 0.01), load commands -5.5 .. -3.5 V
# (train: down to -4 V): F_Ld of tens to hundreds of newtons, a band narrower than the
# force sensor's static error (770 N), where holding the impedance back pays.
# Plant as train; 10 s episodes.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: slow_light
duration: 10.0
randomize:
  velocity: {kinds: [constant, steps], range: [0.005, 0.012], steps: [1, 2], ramp: 0.2}
  load: {range: [-5.5, -3.5], steps: [0, 3], ramp: 0.05}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
