# Distilled Mamdani table (hydro_env.baselines.fuzzy_learn), same format as fuzzy.yaml
# plus peaks and a scaling block.
# Produced by: hydro-fuzzy distill --no-progress (97 s wall)
# teacher ppo_scheduler.zip, seed 0, 3 DAgger rounds x 60 CMA-ES generations on 64 train draws;
# round 0: 12800 states, imitation loss 0.5647, validation cost 18.5221
# round 1: 25600 states, imitation loss 0.4198, validation cost 17.7975
# round 2: 38400 states, imitation loss 0.3583, validation cost 17.7184
inputs:
  V_c:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.25686967393069643, 0.2707076378109374, 0.44686077053682594, 0.713894381852071, 0.8479585343070607,
      1.0]
  dF_c:
    universe: [-1.0, 1.0]
    sets: [NB, NM, NS, ZO, PS, PM, PB]
    peaks: [-1.0, -0.5673048390318993, -0.23162409678462248, 0.06706878871116073, 0.24920950759193405,
      0.5726251747650002, 1.0]
  abs_dF_c_dt:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.07965920169536858, 0.22939497193028394, 0.47538648977619136, 0.9109212202744466, 0.9322413437021563,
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
  force_rate: [0.0, 37939.64359471426]
  dF_Lmax: 2704.274355360297
  m_c: [1.0, 100000.0]
  b_c: [100.0, 100000000.0]
  output_map: log
rules:
  M:
    rows: abs_dF_c_dt
    columns: V_c
    table:
      LS: [M30, M57, M17, M45, M48, M57, M55]
      CS: [M60, M56, M27, M48, M47, M60, M56]
      S: [M00, M60, M34, M43, M40, M48, M60]
      M: [M43, M60, M43, M56, M56, M43, M59]
      B: [M02, M53, M45, M56, M34, M44, M53]
      CB: [M24, M60, M22, M47, M60, M40, M57]
      LB: [M03, M59, M43, M53, M43, M53, M48]
  B:
    rows: dF_c
    columns: V_c
    table:
      NB: [B44, B49, B60, B59, B60, B55, B52]
      NM: [B60, B60, B59, B60, B46, B40, B00]
      NS: [B00, B60, B58, B60, B58, B27, B05]
      ZO: [B08, B59, B60, B50, B55, B34, B00]
      PS: [B60, B52, B59, B54, B60, B00, B02]
      PM: [B60, B60, B60, B26, B23, B05, B10]
      PB: [B60, B00, B33, B26, B23, B00, B31]
reference_points: 1201
