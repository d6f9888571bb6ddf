# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.25 --out configs/switching_preference_0.25.yaml
# Tuned on train draws only, HydroImpedance-v1 defaults at preference 0.25 (83 s wall).
command: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --preference 0.25 --out configs/switching_preference_0.25.yaml
preference: 0.25
m_c: 316.2277660168379
b_over: 56234132.51903491
b_under: 100000000.0
total_cost: 2.9282636688261943
seeds: 1000..1199
path:
- m_c: 316.2277660168379
  b_over: 56234132.51903491
  b_under: 56234132.51903491
  total_cost: 2.92874055923717
- m_c: 316.2277660168379
  b_over: 56234132.51903491
  b_under: 100000000.0
  total_cost: 2.9282636688261943
