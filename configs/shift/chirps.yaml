# shift family "chirps": linear chirps, which train never draws.
# Either the velocity command sweeps (0.05-1 Hz, within 0.01-0.04 m/s: 0.6 m of travel
# at most in the 15 s episodes) under a constant or stepped load, or the load command
# sweeps (0.05-0.5 Hz, inside train's -4 .. -0.5 V): the start and end frequencies are
# each drawn from the interval.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: chirps
duration: 15.0
randomize:
  velocity: {kinds: [chirp, constant], range: [0.01, 0.04], chirp: [0.05, 1.0]}
  load: {kinds: [chirp, steps], range: [-4.0, -0.5], steps: [1, 3], chirp: [0.05, 0.5]}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
