# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.9 --out configs/switching_preference_0.9.yaml
# Tuned on train draws only, HydroImpedance-v2 defaults at preference 0.9 (79 s wall).
command: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.9 --out configs/switching_preference_0.9.yaml
preference: 0.9
m_c: 30.0
b_over: 31622.776601683792
b_under: 316227.7660168379
total_cost: 6.960437009538968
seeds: 1000..1199
path:
- m_c: 1.0
  b_over: 100000.0
  b_under: 100000.0
  total_cost: 7.812767386857383
- m_c: 1.0
  b_over: 31622.776601683792
  b_under: 100000.0
  total_cost: 7.370871295070075
- m_c: 1.0
  b_over: 31622.776601683792
  b_under: 316227.7660168379
  total_cost: 6.963637368581799
- m_c: 30.0
  b_over: 31622.776601683792
  b_under: 316227.7660168379
  total_cost: 6.960437009538968
