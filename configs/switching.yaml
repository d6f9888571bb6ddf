# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --out configs/switching.yaml
# Tuned on train draws only, HydroImpedance-v2 defaults (333 s wall).
command: python -m hydro_env.tools.tune_switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --out configs/switching.yaml
m_c: 30.0
b_over: 100000.0
b_under: 3162277.6601683795
total_cost: 12.330659537084916
seeds: 1000..1199
path:
- m_c: 1.0
  b_over: 562341.3251903491
  b_under: 562341.3251903491
  total_cost: 23.33240578694611
- m_c: 1.0
  b_over: 100000.0
  b_under: 562341.3251903491
  total_cost: 18.079366355250844
- m_c: 1.0
  b_over: 100000.0
  b_under: 3162277.6601683795
  total_cost: 12.330778236016835
- m_c: 30.0
  b_over: 100000.0
  b_under: 3162277.6601683795
  total_cost: 12.330659537084916
