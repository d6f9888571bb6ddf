# switching: b_c = b_over while F_L > F_Ld, b_under otherwise, m_c constant.
# Produced by: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000 --grid-b 13 --seeds 200 --sweeps 3 --out configs/switching.yaml
# Tuned on train draws only, HydroImpedance-v1 defaults (126 s wall).
command: python -m hydro_env.tools.switching --masses 1,3,10,30,100,300,1000,3000,10000
  --grid-b 13 --seeds 200 --sweeps 3 --out configs/switching.yaml
m_c: 3000.0
b_over: 31622.776601683792
b_under: 31622776.60168379
total_cost: 4.735820915310579
seeds: 1000..1199
path:
- m_c: 100.0
  b_over: 56234.13251903491
  b_under: 56234.13251903491
  total_cost: 5.4336640078919185
- m_c: 100.0
  b_over: 56234.13251903491
  b_under: 31622776.60168379
  total_cost: 4.749099790794136
- m_c: 3000.0
  b_over: 56234.13251903491
  b_under: 31622776.60168379
  total_cost: 4.736699621507264
- m_c: 3000.0
  b_over: 31622.776601683792
  b_under: 31622776.60168379
  total_cost: 4.735820915310579
