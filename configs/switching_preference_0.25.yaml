# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.25 --out configs/switching_preference_0.25.yaml
# Tuned on train draws only, HydroImpedance-v2 defaults at preference 0.25 (433 s wall).
command: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.25 --out configs/switching_preference_0.25.yaml
preference: 0.25
m_c: 1.0
b_over: 316227.7660168379
b_under: 10000000.0
total_cost: 10.727583618563447
seeds: 1000..1199
path:
- m_c: 1.0
  b_over: 1000000.0
  b_under: 1000000.0
  total_cost: 21.766351910957564
- m_c: 1.0
  b_over: 316227.7660168379
  b_under: 1000000.0
  total_cost: 16.800256308980472
- m_c: 1.0
  b_over: 316227.7660168379
  b_under: 10000000.0
  total_cost: 10.727583618563447
