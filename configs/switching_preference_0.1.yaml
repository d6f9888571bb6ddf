# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.1 --out configs/switching_preference_0.1.yaml
# Tuned on train draws only, HydroImpedance-v2 defaults at preference 0.1 (449 s wall).
command: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.1 --out configs/switching_preference_0.1.yaml
preference: 0.1
m_c: 100.0
b_over: 1000000.0
b_under: 31622776.60168379
total_cost: 8.557243956527088
seeds: 1000..1199
path:
- m_c: 316.22776601683796
  b_over: 1778279.410038923
  b_under: 1778279.410038923
  total_cost: 14.808642173189641
- m_c: 316.22776601683796
  b_over: 1000000.0
  b_under: 1778279.410038923
  total_cost: 12.274440179489405
- m_c: 316.22776601683796
  b_over: 1000000.0
  b_under: 31622776.60168379
  total_cost: 8.557296214855892
- m_c: 100.0
  b_over: 1000000.0
  b_under: 31622776.60168379
  total_cost: 8.557243956527088
