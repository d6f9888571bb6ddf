# shift family "fast": at and beyond train's fastest commands.
# Velocity commands 0.05-0.065 m/s (train: up to 0.05), constant or stepped, with load
# commands -4.5 .. -1.5 V (train: -4 .. -0.5 V), so that F_Ld = b2*v^2 stays below the
# relief force (76.97 kN) in most draws. Plant as train; 8 s episodes (0.52 m of travel
# at most, inside the 0.9 m free stroke with room for the impedance to speed up).
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: fast
duration: 8.0
randomize:
  velocity: {kinds: [constant, steps], range: [0.05, 0.065], steps: [1, 2], ramp: 0.2}
  load: {range: [-4.5, -1.5], steps: [0, 3], ramp: 0.05}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
