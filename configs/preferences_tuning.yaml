# best_fixed per preference, on the train tuning draws (seeds 1000..1199).
# One run of the 11 x 25 constant grid serves every preference (the weights do not change an episode).
# Produced by: python -m hydro_env.tools.preference_tables --suite tuning --out configs/preferences_tuning.yaml (1035 s wall).
command: python -m hydro_env.tools.preference_tables --suite tuning --out configs/preferences_tuning.yaml
suite: tuning
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: quadratic
  w_a: 0.0
  sensor_noise: true
preferences: [0.1, 0.25, 0.5, 0.75, 0.9]
best_fixed:
- preference: 0.1
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 14.808642173189632
  velocity_nrms: 1.8562487951997289
  force_nrms: 6.559898974742231
  velocity_rmse_mm_s: 3.506578869388502
  force_violation_rms_kN: 5.811201973492586
- preference: 0.25
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 21.76635191095756
  velocity_nrms: 2.628861451635922
  force_nrms: 4.774931017954412
  velocity_rmse_mm_s: 4.8281114618491054
  force_violation_rms_kN: 4.601603991708366
- preference: 0.5
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 23.332405786946104
  velocity_nrms: 3.501238123748973
  force_nrms: 3.327722552700702
  velocity_rmse_mm_s: 6.290700488493195
  force_violation_rms_kN: 3.405500575941964
- preference: 0.75
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 16.001958897109997
  velocity_nrms: 5.084360109268444
  force_nrms: 1.4320353211816894
  velocity_rmse_mm_s: 8.899207197450353
  force_violation_rms_kN: 1.5291574367864842
- preference: 0.9
  m_c: 1.0
  b_c: 100000.0
  total_cost: 7.8127673868573755
  velocity_nrms: 5.637695105241997
  force_nrms: 0.8992341961463017
  velocity_rmse_mm_s: 9.797687248074142
  force_violation_rms_kN: 0.9517779063046629
