# Schedulers on the test suite, every episode, at each preference; each run records its command and wall time.
suite: test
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
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 25.953285641640132
  velocity_nrms: 3.9694118912243934
  force_nrms: 3.193251441303011
  best_fixed: 25.953285641640132
  ratio: 1.0
  wall_s: 4.4
  episodes: 520
- policy: best_fixed_paper
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 27.558997826337784
  velocity_nrms: 3.381461236873163
  force_nrms: 4.015559454156047
  best_fixed: 25.953285641640132
  ratio: 1.0618693219374662
  wall_s: 3.6
  episodes: 520
- policy: edobc
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 150.96918172045244
  velocity_nrms: 0.30937330537365176
  force_nrms: 12.283056210828574
  best_fixed: 25.953285641640132
  ratio: 5.816958353752079
  wall_s: 15.7
  episodes: 520
- policy: fuzzy
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 51.28696490553786
  velocity_nrms: 2.0504941465935858
  force_nrms: 6.861664423470685
  best_fixed: 25.953285641640132
  ratio: 1.976126091073868
  wall_s: 5.8
  episodes: 520
- policy: fuzzy_distilled
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 15.99127981569698
  velocity_nrms: 2.8980130499340304
  force_nrms: 2.7555036160580597
  best_fixed: 25.953285641640132
  ratio: 0.6161562754135512
  wall_s: 5.0
  episodes: 520
- policy: fuzzy_tuned
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 12.050173900759717
  velocity_nrms: 2.546567582547894
  force_nrms: 2.359060713139001
  best_fixed: 25.953285641640132
  ratio: 0.4643024419777549
  wall_s: 4.7
  episodes: 520
- policy: mpc
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5
  date: '2026-12-23'
  total_cost: 11.266925541639967
  velocity_nrms: 2.2001880065908344
  force_nrms: 2.534975005260174
  best_fixed: 25.953285641640132
  ratio: 0.43412328200800193
  wall_s: 646.9
  episodes: 520
- policy: mpc_imitation
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --variants mpc_imitation
  date: '2026-12-24'
  total_cost: 12.994947116390922
  velocity_nrms: 2.670076966412239
  force_nrms: 2.421907535358387
  best_fixed: 25.953285641640132
  ratio: 0.5007052785463698
  wall_s: 201.2
  episodes: 520
- policy: mpc_privileged
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5
  date: '2026-12-23'
  total_cost: 11.120323264057138
  velocity_nrms: 2.1678801709287985
  force_nrms: 2.5338940049952487
  best_fixed: 25.953285641640132
  ratio: 0.4284745838197611
  wall_s: 729.4
  episodes: 520
- policy: switching
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 12.241392299008455
  velocity_nrms: 2.595275109612279
  force_nrms: 2.346473823513791
  best_fixed: 25.953285641640132
  ratio: 0.47167023351247844
  wall_s: 3.9
  episodes: 520
- policy: switching_preference_0.75
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 16.017490728412987
  velocity_nrms: 3.509354190883438
  force_nrms: 1.924038432917034
  best_fixed: 25.953285641640132
  ratio: 0.6171662019823072
  wall_s: 3.7
  episodes: 520
- policy: switching_preference_0.9
  preference: 0.5
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.5 --variants edobc,fuzzy,best_fixed_paper,best_fixed,switching,fuzzy_tuned,fuzzy_distilled,switching_preference_0.75,switching_preference_0.9
  date: '2026-12-23'
  total_cost: 27.568171450219634
  velocity_nrms: 5.122238403050022
  force_nrms: 1.1530847123987849
  best_fixed: 25.953285641640132
  ratio: 1.0622227887011169
  wall_s: 3.7
  episodes: 520
- policy: mpc
  preference: 0.75
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.75,0.9 --variants mpc
  date: '2026-12-23'
  total_cost: 9.627035568023729
  velocity_nrms: 2.934329281685838
  force_nrms: 1.8835943302357274
  best_fixed: 18.510339944941496
  ratio: 0.5200896145969812
  wall_s: 643.1
  episodes: 520
- policy: mpc_imitation
  preference: 0.75
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --variants mpc_imitation
  date: '2026-12-24'
  total_cost: 11.175799585550948
  velocity_nrms: 3.3173116983632807
  force_nrms: 1.9448258077099536
  best_fixed: 18.510339944941496
  ratio: 0.603759823903454
  wall_s: 12.4
  episodes: 520
- policy: mpc
  preference: 0.9
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --preferences 0.75,0.9 --variants mpc
  date: '2026-12-23'
  total_cost: 6.301981826326762
  velocity_nrms: 4.227297093163672
  force_nrms: 1.2309356777362435
  best_fixed: 8.887710678407602
  ratio: 0.7090669413482616
  wall_s: 1244.3
  episodes: 520
- policy: mpc_imitation
  preference: 0.9
  command: python -m hydro_env.tools.mpc_runs evaluate --suite test --variants mpc_imitation
  date: '2026-12-24'
  total_cost: 8.502713565827099
  velocity_nrms: 4.120024794068818
  force_nrms: 1.684536320158349
  best_fixed: 8.887710678407602
  ratio: 0.9566820831020253
  wall_s: 11.2
  episodes: 520
