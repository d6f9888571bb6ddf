# Schedulers on the shift suite, every episode, at each preference; each run records its command and wall time.
suite: shift
settings:
  horizon: 100
  interval: 10
  grid: [5, 5]
  low: [-1.0, -0.25]
  refine: 1
  tie: 0.01
runs:
- policy: best_fixed
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 32.33043310482725
  velocity_nrms: 4.79966469352142
  force_nrms: 3.0483948719862597
  best_fixed: 32.330433104827264
  ratio: 0.9999999999999996
  wall_s: 3.3
  episodes: 320
- policy: best_fixed_paper
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 30.151950701960885
  velocity_nrms: 4.002704168808684
  force_nrms: 3.758940561812296
  best_fixed: 32.330433104827264
  ratio: 0.9326182115840227
  wall_s: 2.4
  episodes: 320
- policy: edobc
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 123.371749089115
  velocity_nrms: 0.7154021324152499
  force_nrms: 11.084220715866802
  best_fixed: 32.330433104827264
  ratio: 3.8159633893272633
  wall_s: 3.1
  episodes: 320
- policy: fuzzy
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 43.520724025432145
  velocity_nrms: 2.1539531887920353
  force_nrms: 6.235479908228778
  best_fixed: 32.330433104827264
  ratio: 1.3461225181958374
  wall_s: 3.3
  episodes: 320
- policy: fuzzy_distilled
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 18.47146995764485
  velocity_nrms: 3.089376673583569
  force_nrms: 2.9878456664229778
  best_fixed: 32.330433104827264
  ratio: 0.5713338233902864
  wall_s: 3.3
  episodes: 320
- policy: fuzzy_tuned
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 13.589147783926952
  velocity_nrms: 2.6054951856236275
  force_nrms: 2.607785002951557
  best_fixed: 32.330433104827264
  ratio: 0.42032062298286854
  wall_s: 3.5
  episodes: 320
- policy: mpc
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5
  date: '2026-12-23'
  total_cost: 11.90646038859324
  velocity_nrms: 2.1999725842320337
  force_nrms: 2.6583041619086156
  best_fixed: 32.330433104827264
  ratio: 0.36827407631651815
  wall_s: 452.5
  episodes: 320
- policy: mpc_imitation
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --variants mpc_imitation
  date: '2026-12-24'
  total_cost: 15.595783154355251
  velocity_nrms: 2.935520188058437
  force_nrms: 2.641685897274052
  best_fixed: 32.330433104827264
  ratio: 0.482387077951846
  wall_s: 9.5
  episodes: 320
- policy: mpc_privileged
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5
  date: '2026-12-23'
  total_cost: 11.369637938950447
  velocity_nrms: 2.068375628758976
  force_nrms: 2.6629795713272673
  best_fixed: 32.330433104827264
  ratio: 0.35166983077788844
  wall_s: 434.6
  episodes: 320
- policy: switching
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 14.324780207945329
  velocity_nrms: 2.7547479566119586
  force_nrms: 2.5954082344570697
  best_fixed: 32.330433104827264
  ratio: 0.4430741821954279
  wall_s: 3.9
  episodes: 320
- policy: switching_preference_0.75
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 20.771061734222542
  velocity_nrms: 4.026483317578639
  force_nrms: 2.134958105321162
  best_fixed: 32.330433104827264
  ratio: 0.6424615985463309
  wall_s: 2.3
  episodes: 320
- policy: switching_preference_0.9
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 43.660860492645426
  velocity_nrms: 6.48152347034341
  force_nrms: 1.2843137720583593
  best_fixed: 32.330433104827264
  ratio: 1.3504570245341505
  wall_s: 2.6
  episodes: 320
- policy: mpc
  preference: 0.75
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.75,0.9 --variants mpc
  date: '2026-12-23'
  total_cost: 10.827058788016767
  velocity_nrms: 3.0276193638191127
  force_nrms: 2.0402318956318903
  best_fixed: 26.249314099867824
  ratio: 0.41247016005158343
  wall_s: 433.8
  episodes: 320
- policy: mpc_imitation
  preference: 0.75
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --variants mpc_imitation
  date: '2026-12-24'
  total_cost: 13.886024348235116
  velocity_nrms: 3.920416940284218
  force_nrms: 2.033255166049649
  best_fixed: 26.249314099867824
  ratio: 0.5290052263996124
  wall_s: 8.8
  episodes: 320
- policy: mpc
  preference: 0.9
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --preferences 0.75,0.9 --variants mpc
  date: '2026-12-24'
  total_cost: 7.47911688211456
  velocity_nrms: 4.287458242310979
  force_nrms: 1.4533893648625587
  best_fixed: 12.706503752312159
  ratio: 0.5886054124647475
  wall_s: 398.0
  episodes: 320
- policy: mpc_imitation
  preference: 0.9
  command: python -m hydro_env.tools.mpc_runs evaluate --suite shift --variants mpc_imitation
  date: '2026-12-24'
  total_cost: 10.294856096232813
  velocity_nrms: 5.2121376059402245
  force_nrms: 1.6433984170462672
  best_fixed: 12.706503752312159
  ratio: 0.8102036796990276
  wall_s: 8.8
  episodes: 320
