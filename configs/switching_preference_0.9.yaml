# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.9 --out configs/switching_preference_0.9.yaml
# Tuned on train draws only, HydroImpedance-v1 defaults at preference 0.9 (86 s wall).
command: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.9 --out configs/switching_preference_0.9.yaml
preference: 0.9
m_c: 30.0
b_over: 3162.2776601683795
b_under: 5623.413251903491
total_cost: 1.1937831582235992
seeds: 1000..1199
path:
- m_c: 31.622776601683793
  b_over: 5623.413251903491
  b_under: 5623.413251903491
  total_cost: 1.2158366244928538
- m_c: 31.622776601683793
  b_over: 3162.2776601683795
  b_under: 5623.413251903491
  total_cost: 1.1997668844339255
- m_c: 30.0
  b_over: 3162.2776601683795
  b_under: 5623.413251903491
  total_cost: 1.1937831582235992
