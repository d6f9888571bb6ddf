# shift family "plant_spread": the true plant spread to the documented limits.
# m, beta_e, b1, b3 and V_d within ±50 %, both valve gains kqx and kqxL within ±20 %, the
# supply pressure within ±10 % (train: m, beta_e, b1, b3 within ±20 %, nothing else);
# hydro_env.randomize.SPREAD_LIMITS are these limits. The controller keeps its nominal
# model, so a load-valve gain off its nominal moves the load force off F_Ld.
# Commands as train; 10 s episodes.
# Reporting only (the shift suite, hydro_env.benchmark.protocol): nothing is tuned or selected on it.
name: plant_spread
duration: 10.0
randomize:
  velocity: {kinds: [constant, steps, sine], range: [0.01, 0.05], steps: [1, 3], ramp: 0.2,
             period: [4.0, 20.0]}
  load: {range: [-4.0, -0.5], steps: [0, 3], ramp: 0.05}
  plant: {m: 0.5, beta_e: 0.5, b1: 0.5, b3: 0.5, V_d: 0.5, kqx: 0.2, kqxL: 0.2, Ps: 0.1}
