# best_fixed per preference, on the train tuning draws (seeds 1000..1199).
# One run of the 11 x 25 constant grid serves every preference (the weights do not change an episode).
# Produced by: python -m hydro_env.tools.preferences --suite tuning --out configs/preferences_tuning.yaml (771 s wall).
command: python -m hydro_env.tools.preferences --suite tuning --out configs/preferences_tuning.yaml
suite: tuning
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: bounded
  sensor_noise: true
preferences: [0.1, 0.25, 0.5, 0.75, 0.9]
best_fixed:
- preference: 0.1
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 1.2722808175712315
  velocity_rmse_mm_s: 0.7515227927506711
  force_violation_rms_kN: 9.195974592309316
- preference: 0.25
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 2.9287405592371702
  velocity_rmse_mm_s: 0.7721010779422732
  force_violation_rms_kN: 9.124729075143007
- preference: 0.5
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 5.4336640078919185
  velocity_rmse_mm_s: 10.417944118264764
  force_violation_rms_kN: 0.5856106220038718
- preference: 0.75
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 2.8373793783645804
  velocity_rmse_mm_s: 12.593073165665315
  force_violation_rms_kN: 0.2046090456904382
- preference: 0.9
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 1.2158366244928542
  velocity_rmse_mm_s: 12.593073165665315
  force_violation_rms_kN: 0.2046090456904382
