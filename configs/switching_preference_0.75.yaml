# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.75 --out configs/switching_preference_0.75.yaml
# Tuned on train draws only, HydroImpedance-v2 defaults at preference 0.75 (3920 s wall, most of it stopped with SIGSTOP while other jobs had the machine; switching_preference_0.9 took 80 s alone).
command: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.75 --out configs/switching_preference_0.75.yaml
preference: 0.75
m_c: 30.0
b_over: 100000.0
b_under: 1000000.0
total_cost: 11.080783625469905
seeds: 1000..1199
path:
- m_c: 1.0
  b_over: 177827.94100389228
  b_under: 177827.94100389228
  total_cost: 16.001958897109997
- m_c: 1.0
  b_over: 100000.0
  b_under: 177827.94100389228
  total_cost: 15.156276006619917
- m_c: 1.0
  b_over: 100000.0
  b_under: 1000000.0
  total_cost: 11.08082774339697
- m_c: 30.0
  b_over: 100000.0
  b_under: 1000000.0
  total_cost: 11.080783625469905
