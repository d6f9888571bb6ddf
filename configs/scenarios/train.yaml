# Built-in randomized training distribution. Every episode draws one scenario
# from it with the environment's seeded generator (env.np_random), in this order:
#   velocity kind, its parameters; number of load steps, their times and values;
#   plant factors; disturbance.
# - velocity command in [0.01, 0.05] m/s, one of
#     constant: uniform value;
#     steps:    1-3 changes at uniform times (one per equal slot of the episode),
#               values uniform in the range, 0.2 s linear ramps;
#     sine:     offset uniform in the range, amplitude uniform so that the sine stays
#               inside it, period uniform in [4, 20] s, phase uniform.
# - load-valve command: a first value (the nominal, defining F_Ld) and 0-3 steps, all
#   uniform in [-4, -0.5] V, 50 ms ramps, step times as for the velocity.
# - plant: m, beta_e, b1 and b3 each times a uniform factor in [0.8, 1.2] (the
#   controller keeps its nominal model).
# - disturbance d(t) = bias + amplitude*sin(2*pi*t/period + phase), N, in half of the
#   episodes: bias uniform in [-1, 1] kN, amplitude in [0, 2] kN, period in [2, 20] s.
# 10 s episodes: at 0.05 m/s the piston travels 0.5 m of its 0.9 m stroke.
name: train
duration: 10.0
randomize:
  velocity:
    kinds: [constant, steps, sine]
    range: [0.01, 0.05]
    steps: [1, 3]
    ramp: 0.2
    period: [4.0, 20.0]
  load:
    range: [-4.0, -0.5]
    steps: [0, 3]
    ramp: 0.05
  plant: {m: 0.2, beta_e: 0.2, b1: 0.2, b3: 0.2}
  disturbance:
    probability: 0.5
    bias: [-1000.0, 1000.0]
    amplitude: [0.0, 2000.0]
    period: [2.0, 20.0]
