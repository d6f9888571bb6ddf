# shift family "disturbances": disturbance shapes that train never draws.
# In every episode, either 1-4 ramped steps of d(t) with values in ±3 kN (0.1 s ramps),
# or a fast sine: period 0.5-2 s (train: 2-20 s), amplitude 1-3 kN, bias within ±2 kN
# (train: a slow sine in half of the episodes, amplitude up to 2 kN, bias within ±1 kN).
# Commands and plant as train; 10 s episodes.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: disturbances
duration: 10.0
randomize:
  velocity: {kinds: [constant, steps, sine], range: [0.01, 0.05], steps: [1, 3], ramp: 0.2,
             period: [4.0, 20.0]}
  load: {range: [-4.0, -0.5], steps: [0, 3], ramp: 0.05}
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
  disturbance: {probability: 1.0, kinds: [steps, sine], steps: [1, 4], ramp: 0.1,
                bias: [-3000.0, 3000.0], amplitude: [1000.0, 3000.0], period: [0.5, 2.0]}
