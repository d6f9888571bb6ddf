# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.1 --out configs/switching_preference_0.1.yaml
# Tuned on train draws only, HydroImpedance-v1 defaults at preference 0.1 (37 s wall).
command: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.1 --out configs/switching_preference_0.1.yaml
preference: 0.1
m_c: 31622.776601683792
b_over: 100000000.0
b_under: 100000000.0
total_cost: 1.2722808175712312
seeds: 1000..1199
path:
- m_c: 31622.776601683792
  b_over: 100000000.0
  b_under: 100000000.0
  total_cost: 1.2722808175712312
