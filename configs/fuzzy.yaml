# The paper's Mamdani fuzzy impedance scheduler (paper §3, Tables 1, 2, 5, Eqs. 22-26).
# Edit freely: hydro_env.baselines.FuzzyScheduler reads this file (or another one by path).
# Inference: Mamdani, min for AND, max aggregation, centroid defuzzification.
# Membership functions: the paper's figures are missing; evenly spaced triangles over each
# universe, the end sets as shoulders (paper §3, Tables 1, 2 and 5).
# Optional keys (used by the learned tables, configs/fuzzy_tuned.yaml): a variable's
# `peaks` (its sets' peaks, increasing, first and last at the universe's ends) and a
# top-level `scaling` block (v_cmd, force_rate, dF_Lmax, m_c, b_c, output_map) replacing
# Table 5's scalings and the linear map of Eqs. 25-26; see docs/tools.md (hydro-fuzzy).
inputs:
  V_c:          {universe: [0.0, 1.0],  sets: [LS, CS, S, M, B, CB, LB]}   # velocity command, Eq. 22
  dF_c:         {universe: [-1.0, 1.0], sets: [NB, NM, NS, ZO, PS, PM, PB]} # load-force discrepancy, Eq. 24
  abs_dF_c_dt:  {universe: [0.0, 1.0],  sets: [LS, CS, S, M, B, CB, LB]}   # |dF_c/dt|, Eq. 23
outputs:
  M: {universe: [0.0, 1.0], sets: [LS, CS, S, M, B, CB, LB]}               # desired mass, Eq. 25
  B: {universe: [0.0, 1.0], sets: [LS, CS, S, SS, SB, B, CB, LB]}          # desired damping, Eq. 26
rules:
  # Table 1 (from the paper): M from (|dF_c/dt|, V_c). Rows: |dF_c/dt|; columns: V_c.
  M:
    rows: abs_dF_c_dt
    columns: V_c
    table:
      LS: [LB, LB, CB, CB, B,  B,  M ]
      CS: [LB, CB, CB, B,  B,  M,  S ]
      S:  [CB, CB, B,  B,  M,  S,  S ]
      M:  [CB, B,  B,  M,  S,  S,  CS]
      B:  [B,  B,  M,  S,  S,  CS, CS]
      CB: [B,  M,  S,  S,  CS, CS, LS]
      LB: [M,  S,  S,  CS, CS, LS, LS]
  # Table 2 was lost in the paper's text extraction: RECONSTRUCTED (paper §3, Tables 1, 2 and 5) from the text
  # ("B was chosen smaller when the discrepancy of load force or velocity command became
  # larger"): label index = 7 - round(4*i/6) - |index(dF_c) - 3|, i = index(V_c).
  # Rows: dF_c; columns: V_c.
  B:
    rows: dF_c
    columns: V_c
    table:
      NB: [SB, SS, SS, S,  CS, CS, LS]
      NM: [B,  SB, SB, SS, S,  S,  CS]
      NS: [CB, B,  B,  SB, SS, SS, S ]
      ZO: [LB, CB, CB, B,  SB, SB, SS]
      PS: [CB, B,  B,  SB, SS, SS, S ]
      PM: [B,  SB, SB, SS, S,  S,  CS]
      PB: [SB, SS, SS, S,  CS, CS, LS]
# Universe sampling of the scikit-fuzzy reference (the fast path is exact, continuous).
reference_points: 421    # 1/420 steps: contain every peak (k/6, k/7) and the midpoints between them
