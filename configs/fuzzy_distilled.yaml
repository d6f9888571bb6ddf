# Distilled Mamdani table (hydro_env.baselines.fuzzy_learn), same format as fuzzy.yaml
# plus peaks and a scaling block.
# Produced by: hydro-fuzzy distill --no-progress (107 s wall)
# teacher ppo_scheduler.zip, seed 0, 3 DAgger rounds x 60 CMA-ES generations on 64 train draws;
# round 0: 12800 states, imitation loss 0.1285, validation cost 4.6647
# round 1: 25600 states, imitation loss 0.1079, validation cost 4.4172
# round 2: 38400 states, imitation loss 0.1005, validation cost 4.4075
inputs:
  V_c:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.23247097561019006, 0.4522308228783975, 0.6837370548577494, 0.7993025241749937, 0.8250780046449913,
      1.0]
  dF_c:
    universe: [-1.0, 1.0]
    sets: [NB, NM, NS, ZO, PS, PM, PB]
    peaks: [-1.0, -0.5388277192067267, -0.08781171986538983, 0.22054735616955679, 0.5341608748906606,
      0.6780158722816592, 1.0]
  abs_dF_c_dt:
    universe: [0.0, 1.0]
    sets: [LS, CS, S, M, B, CB, LB]
    peaks: [0.0, 0.2079760983253766, 0.24948700644511476, 0.5194589134530123, 0.535686751278866, 0.688150568731891,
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
  force_rate: [0.0, 89892.3545535775]
  dF_Lmax: 2969.0638643591483
  m_c: [1.0, 100000.0]
  b_c: [100.0, 100000000.0]
  output_map: log
rules:
  M:
    rows: abs_dF_c_dt
    columns: V_c
    table:
      LS: [M37, M56, M46, M29, M15, M07, M01]
      CS: [M37, M50, M50, M32, M28, M26, M13]
      S: [M56, M50, M48, M48, M35, M13, M07]
      M: [M51, M40, M49, M26, M30, M34, M16]
      B: [M44, M45, M52, M28, M47, M25, M15]
      CB: [M40, M36, M44, M51, M10, M25, M11]
      LB: [M40, M56, M25, M14, M41, M19, M39]
  B:
    rows: dF_c
    columns: V_c
    table:
      NB: [B60, B60, B60, B59, B60, B56, B49]
      NM: [B59, B60, B60, B60, B55, B32, B01]
      NS: [B60, B60, B59, B57, B44, B12, B02]
      ZO: [B60, B58, B59, B44, B10, B02, B26]
      PS: [B45, B30, B25, B22, B22, B04, B11]
      PM: [B12, B30, B22, B32, B08, B25, B29]
      PB: [B04, B09, B15, B25, B21, B34, B00]
reference_points: 1201
