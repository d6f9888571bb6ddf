# Tuned Mamdani table (hydro_env.baselines.fuzzy_learn), same format as fuzzy.yaml
# plus peaks and a scaling block.
# Produced by: hydro-fuzzy tune --generations 50 --checkpoint runs/fuzzy_tune/state.pkl --overwrite --no-progress (417 s wall)
# seed 0, 50 generations x 16, 64 train draws per evaluation, the environment's cost;
# validation cost of the selected table: 12.8784; last generation's best train cost: 10.4914
inputs:
  V_c:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.16666666666666669, 0.33333333333333337, 0.5000000000000001, 0.6666666666666667, 0.8333333333333334,
      1.0]
  dF_c:
    universe: [-1.0, 1.0]
    sets: [NB, NM, NS, ZO, PS, PM, PB]
    peaks: [-1.0, -0.6666666666666666, -0.33333333333333326, 2.220446049250313e-16, 0.3333333333333335,
      0.6666666666666667, 1.0]
  abs_dF_c_dt:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.16666666666666669, 0.33333333333333337, 0.5000000000000001, 0.6666666666666667, 0.8333333333333334,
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
  force_rate: [0.0, 100000.0]
  dF_Lmax: 4999.999999999999
  m_c: [1.0, 100000.0]
  b_c: [100.0, 100000000.0]
  output_map: log
rules:
  M:
    rows: abs_dF_c_dt
    columns: V_c
    table:
      LS: [M18, M18, M18, M18, M18, M18, M18]
      CS: [M18, M18, M18, M18, M18, M18, M18]
      S: [M18, M18, M18, M18, M18, M18, M18]
      M: [M18, M18, M18, M18, M18, M18, M18]
      B: [M18, M18, M18, M18, M18, M18, M18]
      CB: [M18, M18, M18, M18, M18, M18, M18]
      LB: [M18, M18, M18, M18, M18, M18, M18]
  B:
    rows: dF_c
    columns: V_c
    table:
      NB: [B45, B45, B45, B45, B45, B45, B45]
      NM: [B45, B45, B45, B45, B45, B45, B45]
      NS: [B45, B45, B45, B45, B45, B45, B45]
      ZO: [B38, B38, B38, B38, B38, B38, B38]
      PS: [B30, B30, B30, B30, B30, B30, B30]
      PM: [B30, B30, B30, B30, B30, B30, B30]
      PB: [B30, B30, B30, B30, B30, B30, B30]
reference_points: 1201
