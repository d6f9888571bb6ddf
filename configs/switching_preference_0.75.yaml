# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.75 --out configs/switching_preference_0.75.yaml
# Tuned on train draws only, HydroImpedance-v1 defaults at preference 0.75 (82 s wall).
command: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.75 --out configs/switching_preference_0.75.yaml
preference: 0.75
m_c: 30.0
b_over: 3162.2776601683795
b_under: 5623.413251903491
total_cost: 2.7821938553542807
seeds: 1000..1199
path:
- m_c: 31.622776601683793
  b_over: 5623.413251903491
  b_under: 5623.413251903491
  total_cost: 2.8373793783645818
- m_c: 31.622776601683793
  b_over: 3162.2776601683795
  b_under: 5623.413251903491
  total_cost: 2.7974069175380407
- m_c: 30.0
  b_over: 3162.2776601683795
  b_under: 5623.413251903491
  total_cost: 2.7821938553542807
