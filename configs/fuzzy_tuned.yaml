# Tuned Mamdani table (hydro_env.baselines.fuzzy_learn), same format as fuzzy.yaml
# plus peaks and a scaling block.
# Produced by: hydro-fuzzy tune --checkpoint runs/fuzzy_tune/state.pkl --overwrite (886 s wall)
# seed 0, 100 generations x 16, 64 train draws per evaluation;
# validation cost of the selected table: 4.3011; last generation's best train cost: 3.6578
inputs:
  V_c:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.28294312704714464, 0.3526168895274773, 0.7578084958426448, 0.8995222006196821, 0.9434398686154646,
      1.0]
  dF_c:
    universe: [-1.0, 1.0]
    sets: [NB, NM, NS, ZO, PS, PM, PB]
    peaks: [-1.0, -0.4245434134538604, -0.037887315959440726, 0.4563584189815657, 0.5249948616149791,
      0.9598148370555797, 1.0]
  abs_dF_c_dt:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.26637137065340877, 0.5451851300632377, 0.7964934712106232, 0.905767903508033, 0.9320076627845605,
      1.0]
outputs:
  M:
    universe: [0.0, 1.0]
    sets: [M00, M01, M02, M03, M04, M05, M06, M07, M08, M09, M10, M11, M12, M13, M14, M15, M16, M17, M18,
      M19, M20, M21, M22, M23, M24, M25, M26, M27, M28, M29, M30, M31, M32, M33, M34, M35, M36, M37, M38,
      M39, M40, M41, M42, M43, M44, M45, M46, M47, M48, M49, M50, M51, M52, M53, M54, M55, M56, M57, M58,
      M59, M60]
  B:
    universe: [0.0, 1.0]
    sets: [B00, B01, B02, B03, B04, B05, B06, B07, B08, B09, B10, B11, B12, B13, B14, B15, B16, B17, B18,
      B19, B20, B21, B22, B23, B24, B25, B26, B27, B28, B29, B30, B31, B32, B33, B34, B35, B36, B37, B38,
      B39, B40, B41, B42, B43, B44, B45, B46, B47, B48, B49, B50, B51, B52, B53, B54, B55, B56, B57, B58,
      B59, B60]
scaling:
  v_cmd: [0.0, 0.05]
  force_rate: [0.0, 12222.606668855396]
  dF_Lmax: 2752.408526758821
  m_c: [5.520852464064183, 2885.8530177281045]
  b_c: [842.4040800931522, 21283612.367572233]
  output_map: log
rules:
  M:
    rows: abs_dF_c_dt
    columns: V_c
    table:
      LS: [M23, M44, M52, M56, M59, M58, M21]
      CS: [M22, M51, M36, M46, M21, M04, M59]
      S: [M43, M40, M60, M56, M42, M29, M24]
      M: [M27, M46, M20, M40, M16, M52, M27]
      B: [M50, M00, M58, M01, M53, M60, M24]
      CB: [M34, M07, M27, M58, M43, M36, M33]
      LB: [M18, M47, M58, M38, M59, M58, M58]
  B:
    rows: dF_c
    columns: V_c
    table:
      NB: [B43, B60, B59, B58, B57, B42, B59]
      NM: [B54, B33, B39, B37, B48, B59, B58]
      NS: [B26, B50, B24, B55, B31, B37, B58]
      ZO: [B45, B60, B42, B36, B57, B26, B59]
      PS: [B44, B10, B12, B18, B28, B51, B02]
      PM: [B45, B10, B09, B12, B02, B31, B32]
      PB: [B28, B01, B26, B05, B23, B05, B21]
reference_points: 1201
