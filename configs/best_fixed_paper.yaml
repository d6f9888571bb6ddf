# best_fixed_paper: the best constant (m_c, b_c) on the train scenario.
# Produced by: python -m hydro_env.tools.best_fixed --range paper --grid-m 8 --grid-b 8 --seeds 200 --out configs/best_fixed_paper.yaml
# Grid 8 x 8 over the paper range, mean episode cost over train seeds 1000..1199, sensor noise on, HydroImpedance-v1 defaults (113 s wall).
command: python -m hydro_env.tools.best_fixed --range paper --grid-m 8 --grid-b 8 --seeds
  200 --out configs/best_fixed_paper.yaml
m_c: 485.7142857142858
b_c: 4000000.0
total_cost: 5.946090052059139
action_range: paper
scenario: train
grid:
- 8
- 8
seeds: 1000..1199
points:
- m_c: 100.0
  b_c: 800000.0
  velocity_rmse_mm_s: 5.388025289942529
  velocity_rmse_adjusted_mm_s: 0.7564565381165324
  force_violation_rms_kN: 4.128708097750312
  force_violation_peak_kN: 8.846137748427486
  time_out_of_band_frac: 0.471417
  valve_rms_V: 1.209291916596203
  total_cost: 6.507787548208183
- m_c: 100.0
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.277164067213057
  velocity_rmse_adjusted_mm_s: 0.7409822611656679
  force_violation_rms_kN: 5.089091043366107
  force_violation_peak_kN: 10.58336337417508
  time_out_of_band_frac: 0.47139650000000005
  valve_rms_V: 1.1890322453593276
  total_cost: 6.466000122253256
- m_c: 100.0
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.5836703806086176
  velocity_rmse_adjusted_mm_s: 0.735255602860743
  force_violation_rms_kN: 5.736575277825515
  force_violation_peak_kN: 11.747396014482831
  time_out_of_band_frac: 0.4745675
  valve_rms_V: 1.1790810810516588
  total_cost: 6.354722221699586
- m_c: 100.0
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.1070321673291117
  velocity_rmse_adjusted_mm_s: 0.7327963615917027
  force_violation_rms_kN: 6.209532280115232
  force_violation_peak_kN: 12.606623806431887
  time_out_of_band_frac: 0.477126
  valve_rms_V: 1.1736514200785506
  total_cost: 6.242953718811353
- m_c: 100.0
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.759132013889042
  velocity_rmse_adjusted_mm_s: 0.7318393011959242
  force_violation_rms_kN: 6.574843693294122
  force_violation_peak_kN: 13.282634968117796
  time_out_of_band_frac: 0.47926749999999996
  valve_rms_V: 1.1705471895161126
  total_cost: 6.146443074829198
- m_c: 100.0
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.4937030668703977
  velocity_rmse_adjusted_mm_s: 0.731396109734104
  force_violation_rms_kN: 6.8674220563430985
  force_violation_peak_kN: 13.828847261359465
  time_out_of_band_frac: 0.4809865
  valve_rms_V: 1.1687685257073588
  total_cost: 6.06615781187166
- m_c: 100.0
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.284551515833823
  velocity_rmse_adjusted_mm_s: 0.7313855128062144
  force_violation_rms_kN: 7.108084186079082
  force_violation_peak_kN: 14.282039606152312
  time_out_of_band_frac: 0.482423
  valve_rms_V: 1.1678008474521957
  total_cost: 6.000206969692693
- m_c: 100.0
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.115504430566932
  velocity_rmse_adjusted_mm_s: 0.7315164748809765
  force_violation_rms_kN: 7.310147169062345
  force_violation_peak_kN: 14.665439179750246
  time_out_of_band_frac: 0.48365700000000006
  valve_rms_V: 1.1673561746929255
  total_cost: 5.946092303025975
- m_c: 228.57142857142858
  b_c: 800000.0
  velocity_rmse_mm_s: 5.388015971292468
  velocity_rmse_adjusted_mm_s: 0.7563903052050869
  force_violation_rms_kN: 4.1287337448724735
  force_violation_peak_kN: 8.846386497081411
  time_out_of_band_frac: 0.4714
  valve_rms_V: 1.2092923987324427
  total_cost: 6.507779357238508
- m_c: 228.57142857142858
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.277178264101508
  velocity_rmse_adjusted_mm_s: 0.7410007913978667
  force_violation_rms_kN: 5.089094371556467
  force_violation_peak_kN: 10.583394177960809
  time_out_of_band_frac: 0.47139300000000006
  valve_rms_V: 1.1890323659867452
  total_cost: 6.466001393072681
- m_c: 228.57142857142858
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.5836710455309015
  velocity_rmse_adjusted_mm_s: 0.7352658280261342
  force_violation_rms_kN: 5.736575521247841
  force_violation_peak_kN: 11.747402593238737
  time_out_of_band_frac: 0.4745654999999999
  valve_rms_V: 1.1790811025530263
  total_cost: 6.354722606203245
- m_c: 228.57142857142858
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.10703130993809
  velocity_rmse_adjusted_mm_s: 0.7327938816539625
  force_violation_rms_kN: 6.209532377559453
  force_violation_peak_kN: 12.606634835860813
  time_out_of_band_frac: 0.4771255
  valve_rms_V: 1.1736514293534626
  total_cost: 6.242951568906835
- m_c: 228.57142857142858
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.7591336984949133
  velocity_rmse_adjusted_mm_s: 0.7318404095898692
  force_violation_rms_kN: 6.574843636608191
  force_violation_peak_kN: 13.282634371502395
  time_out_of_band_frac: 0.47926700000000005
  valve_rms_V: 1.170547185928598
  total_cost: 6.146443416838135
- m_c: 228.57142857142858
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.4937022531294373
  velocity_rmse_adjusted_mm_s: 0.7313953982986758
  force_violation_rms_kN: 6.867422130797866
  force_violation_peak_kN: 13.828847454791472
  time_out_of_band_frac: 0.480985
  valve_rms_V: 1.1687685203734306
  total_cost: 6.06615682604016
- m_c: 228.57142857142858
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.2845515156559846
  velocity_rmse_adjusted_mm_s: 0.7313855126719935
  force_violation_rms_kN: 7.1080841862752004
  force_violation_peak_kN: 14.282039606569377
  time_out_of_band_frac: 0.482423
  valve_rms_V: 1.1678008474511719
  total_cost: 6.000206601438818
- m_c: 228.57142857142858
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.1155044305443536
  velocity_rmse_adjusted_mm_s: 0.7315164748650256
  force_violation_rms_kN: 7.310147169088094
  force_violation_peak_kN: 14.665439179804851
  time_out_of_band_frac: 0.48365700000000006
  valve_rms_V: 1.1673561746928316
  total_cost: 5.946091934818862
- m_c: 357.14285714285717
  b_c: 800000.0
  velocity_rmse_mm_s: 5.388024066451412
  velocity_rmse_adjusted_mm_s: 0.7562971206698293
  force_violation_rms_kN: 4.128807276891703
  force_violation_peak_kN: 8.847040338676885
  time_out_of_band_frac: 0.471359
  valve_rms_V: 1.2092938244390883
  total_cost: 6.507764012490839
- m_c: 357.14285714285717
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.2771625494132275
  velocity_rmse_adjusted_mm_s: 0.740957669759311
  force_violation_rms_kN: 5.0891147105154
  force_violation_peak_kN: 10.583516891104322
  time_out_of_band_frac: 0.4713940000000001
  valve_rms_V: 1.1890325987456236
  total_cost: 6.465993006976252
- m_c: 357.14285714285717
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.5836726782903408
  velocity_rmse_adjusted_mm_s: 0.7352558156612216
  force_violation_rms_kN: 5.7365814041772465
  force_violation_peak_kN: 11.74743897774375
  time_out_of_band_frac: 0.4745614999999999
  valve_rms_V: 1.1790812362330514
  total_cost: 6.354725716811076
- m_c: 357.14285714285717
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.107024327803507
  velocity_rmse_adjusted_mm_s: 0.7327946245651321
  force_violation_rms_kN: 6.20953326129069
  force_violation_peak_kN: 12.606647431405543
  time_out_of_band_frac: 0.47712299999999996
  valve_rms_V: 1.1736514309381034
  total_cost: 6.24294904661118
- m_c: 357.14285714285717
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.759128906910275
  velocity_rmse_adjusted_mm_s: 0.7318330271710132
  force_violation_rms_kN: 6.5748440843643925
  force_violation_peak_kN: 13.282640569412557
  time_out_of_band_frac: 0.47926699999999994
  valve_rms_V: 1.1705471561886518
  total_cost: 6.146440086535056
- m_c: 357.14285714285717
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.493708025804176
  velocity_rmse_adjusted_mm_s: 0.7314040836619745
  force_violation_rms_kN: 6.867422087674473
  force_violation_peak_kN: 13.828840715639103
  time_out_of_band_frac: 0.481004
  valve_rms_V: 1.168768563761256
  total_cost: 6.066158109986466
- m_c: 357.14285714285717
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.2845524609134116
  velocity_rmse_adjusted_mm_s: 0.7313870040717623
  force_violation_rms_kN: 7.108084126374031
  force_violation_peak_kN: 14.282029865935142
  time_out_of_band_frac: 0.4824235
  valve_rms_V: 1.167800828105545
  total_cost: 6.000206195008694
- m_c: 357.14285714285717
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.1155054950748218
  velocity_rmse_adjusted_mm_s: 0.7315153651810438
  force_violation_rms_kN: 7.310147158511747
  force_violation_peak_kN: 14.665437692610922
  time_out_of_band_frac: 0.48365700000000006
  valve_rms_V: 1.1673561682583646
  total_cost: 5.946092207589045
- m_c: 485.7142857142858
  b_c: 800000.0
  velocity_rmse_mm_s: 5.3880297085625966
  velocity_rmse_adjusted_mm_s: 0.7561965825254658
  force_violation_rms_kN: 4.128908295865245
  force_violation_peak_kN: 8.847976479640272
  time_out_of_band_frac: 0.47132099999999993
  valve_rms_V: 1.209296166310946
  total_cost: 6.50774310887873
- m_c: 485.7142857142858
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.277141609131057
  velocity_rmse_adjusted_mm_s: 0.740900774631539
  force_violation_rms_kN: 5.089153558244434
  force_violation_peak_kN: 10.583773616351682
  time_out_of_band_frac: 0.471391
  valve_rms_V: 1.1890331650884334
  total_cost: 6.465997648931225
- m_c: 485.7142857142858
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.5836668989363223
  velocity_rmse_adjusted_mm_s: 0.7352451968413805
  force_violation_rms_kN: 5.736596494452786
  force_violation_peak_kN: 11.747455213788282
  time_out_of_band_frac: 0.4745625
  valve_rms_V: 1.1790815243769928
  total_cost: 6.35472935040987
- m_c: 485.7142857142858
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.107038590243038
  velocity_rmse_adjusted_mm_s: 0.7328248712393389
  force_violation_rms_kN: 6.209539920913401
  force_violation_peak_kN: 12.60669513651631
  time_out_of_band_frac: 0.47712299999999996
  valve_rms_V: 1.173651533158577
  total_cost: 6.242960337685973
- m_c: 485.7142857142858
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.759131362239963
  velocity_rmse_adjusted_mm_s: 0.7318324591617036
  force_violation_rms_kN: 6.574846556378548
  force_violation_peak_kN: 13.28266108587457
  time_out_of_band_frac: 0.479271
  valve_rms_V: 1.170547235774558
  total_cost: 6.146445686029865
- m_c: 485.7142857142858
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.4937124892004445
  velocity_rmse_adjusted_mm_s: 0.731413800542964
  force_violation_rms_kN: 6.867424261979022
  force_violation_peak_kN: 13.828871297569192
  time_out_of_band_frac: 0.48100449999999995
  valve_rms_V: 1.1687685354197435
  total_cost: 6.066162190713403
- m_c: 485.7142857142858
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.284541549601622
  velocity_rmse_adjusted_mm_s: 0.7313707585625397
  force_violation_rms_kN: 7.108084186935186
  force_violation_peak_kN: 14.28203866373282
  time_out_of_band_frac: 0.482423
  valve_rms_V: 1.1678008324225388
  total_cost: 6.000197173286532
- m_c: 485.7142857142858
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.1155023136350635
  velocity_rmse_adjusted_mm_s: 0.731514144321387
  force_violation_rms_kN: 7.3101473891263735
  force_violation_peak_kN: 14.66543938510427
  time_out_of_band_frac: 0.48365499999999995
  valve_rms_V: 1.1673561879427021
  total_cost: 5.946090052059139
- m_c: 614.2857142857143
  b_c: 800000.0
  velocity_rmse_mm_s: 5.388076257100546
  velocity_rmse_adjusted_mm_s: 0.7561339878054051
  force_violation_rms_kN: 4.129021495208108
  force_violation_peak_kN: 8.849051073615643
  time_out_of_band_frac: 0.471284
  valve_rms_V: 1.2092987821072503
  total_cost: 6.507751392789987
- m_c: 614.2857142857143
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.277156491169611
  velocity_rmse_adjusted_mm_s: 0.7408614269642365
  force_violation_rms_kN: 5.089203994229041
  force_violation_peak_kN: 10.584138858271713
  time_out_of_band_frac: 0.4713805
  valve_rms_V: 1.18903394881215
  total_cost: 6.4659959426821
- m_c: 614.2857142857143
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.5836652524796055
  velocity_rmse_adjusted_mm_s: 0.735259031397857
  force_violation_rms_kN: 5.7366218657677015
  force_violation_peak_kN: 11.747659361579235
  time_out_of_band_frac: 0.4745695
  valve_rms_V: 1.1790818921366049
  total_cost: 6.354732729333232
- m_c: 614.2857142857143
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.10702820732732
  velocity_rmse_adjusted_mm_s: 0.7328041551630055
  force_violation_rms_kN: 6.209552353153063
  force_violation_peak_kN: 12.60672706297884
  time_out_of_band_frac: 0.4771145
  valve_rms_V: 1.173651716743777
  total_cost: 6.242956711535808
- m_c: 614.2857142857143
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.7591350475455654
  velocity_rmse_adjusted_mm_s: 0.731837805267137
  force_violation_rms_kN: 6.574852863250223
  force_violation_peak_kN: 13.282654991800134
  time_out_of_band_frac: 0.4792735
  valve_rms_V: 1.170547335147618
  total_cost: 6.14644277393219
- m_c: 614.2857142857143
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.4937157059630475
  velocity_rmse_adjusted_mm_s: 0.7314171377746925
  force_violation_rms_kN: 6.867426816290953
  force_violation_peak_kN: 13.828874903279441
  time_out_of_band_frac: 0.4809895
  valve_rms_V: 1.168768587141453
  total_cost: 6.066162265968195
- m_c: 614.2857142857143
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.2845457250336567
  velocity_rmse_adjusted_mm_s: 0.7313891135513636
  force_violation_rms_kN: 7.108085481783413
  force_violation_peak_kN: 14.282049426272003
  time_out_of_band_frac: 0.482419
  valve_rms_V: 1.1678008377304407
  total_cost: 6.0002025978601194
- m_c: 614.2857142857143
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.115511974202523
  velocity_rmse_adjusted_mm_s: 0.7315269847269985
  force_violation_rms_kN: 7.3101477604892855
  force_violation_peak_kN: 14.665442182116971
  time_out_of_band_frac: 0.483661
  valve_rms_V: 1.1673561985570557
  total_cost: 5.946093455030889
- m_c: 742.8571428571429
  b_c: 800000.0
  velocity_rmse_mm_s: 5.388165468076441
  velocity_rmse_adjusted_mm_s: 0.7561724150266901
  force_violation_rms_kN: 4.129143877965543
  force_violation_peak_kN: 8.850185669098789
  time_out_of_band_frac: 0.4712755
  valve_rms_V: 1.2093017510672743
  total_cost: 6.507779566674751
- m_c: 742.8571428571429
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.277155940044906
  velocity_rmse_adjusted_mm_s: 0.7408465292295843
  force_violation_rms_kN: 5.089264390455383
  force_violation_peak_kN: 10.584607054801635
  time_out_of_band_frac: 0.471383
  valve_rms_V: 1.1890349855138769
  total_cost: 6.4660068270159465
- m_c: 742.8571428571429
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.583659849675089
  velocity_rmse_adjusted_mm_s: 0.7352498716229077
  force_violation_rms_kN: 5.7366527194805625
  force_violation_peak_kN: 11.747807937752336
  time_out_of_band_frac: 0.47455749999999997
  valve_rms_V: 1.1790821313986148
  total_cost: 6.35473134944654
- m_c: 742.8571428571429
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.1070251401972415
  velocity_rmse_adjusted_mm_s: 0.7327958362113232
  force_violation_rms_kN: 6.209569534736818
  force_violation_peak_kN: 12.60681783255141
  time_out_of_band_frac: 0.47712249999999995
  valve_rms_V: 1.1736519535345211
  total_cost: 6.242959503663567
- m_c: 742.8571428571429
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.7591253785849488
  velocity_rmse_adjusted_mm_s: 0.7318178605494865
  force_violation_rms_kN: 6.574863866822551
  force_violation_peak_kN: 13.28269976145264
  time_out_of_band_frac: 0.47926949999999996
  valve_rms_V: 1.1705473048657715
  total_cost: 6.146440591482681
- m_c: 742.8571428571429
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.4937027705064585
  velocity_rmse_adjusted_mm_s: 0.7314070651058749
  force_violation_rms_kN: 6.867431861700675
  force_violation_peak_kN: 13.828915673883298
  time_out_of_band_frac: 0.4810025
  valve_rms_V: 1.1687686809548732
  total_cost: 6.066160586338936
- m_c: 742.8571428571429
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.2845518527822803
  velocity_rmse_adjusted_mm_s: 0.7313946669245294
  force_violation_rms_kN: 7.10808870681288
  force_violation_peak_kN: 14.282043598468695
  time_out_of_band_frac: 0.48242099999999993
  valve_rms_V: 1.167800860706094
  total_cost: 6.00020920160765
- m_c: 742.8571428571429
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.115512719393542
  velocity_rmse_adjusted_mm_s: 0.7315321639197466
  force_violation_rms_kN: 7.310149871555011
  force_violation_peak_kN: 14.665455144920983
  time_out_of_band_frac: 0.48365449999999993
  valve_rms_V: 1.167356191050148
  total_cost: 5.946095729701501
- m_c: 871.4285714285716
  b_c: 800000.0
  velocity_rmse_mm_s: 5.388233006870922
  velocity_rmse_adjusted_mm_s: 0.756189193703584
  force_violation_rms_kN: 4.129269949157054
  force_violation_peak_kN: 8.85140170422617
  time_out_of_band_frac: 0.47122050000000004
  valve_rms_V: 1.2093046507130603
  total_cost: 6.507800679386955
- m_c: 871.4285714285716
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.277175050633815
  velocity_rmse_adjusted_mm_s: 0.7408551071786562
  force_violation_rms_kN: 5.089328992011832
  force_violation_peak_kN: 10.585110328262054
  time_out_of_band_frac: 0.47137100000000004
  valve_rms_V: 1.1890361301109378
  total_cost: 6.466009650548217
- m_c: 871.4285714285716
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.5836567148671548
  velocity_rmse_adjusted_mm_s: 0.7352139365794081
  force_violation_rms_kN: 5.736691338014352
  force_violation_peak_kN: 11.748077536974384
  time_out_of_band_frac: 0.47455249999999993
  valve_rms_V: 1.179082689270482
  total_cost: 6.354739937743131
- m_c: 871.4285714285716
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.107017948860733
  velocity_rmse_adjusted_mm_s: 0.7327789021916012
  force_violation_rms_kN: 6.209591857712305
  force_violation_peak_kN: 12.606921454083512
  time_out_of_band_frac: 0.47712450000000006
  valve_rms_V: 1.1736522266863711
  total_cost: 6.242960020630694
- m_c: 871.4285714285716
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.759118916483833
  velocity_rmse_adjusted_mm_s: 0.7318108523561808
  force_violation_rms_kN: 6.574876468812701
  force_violation_peak_kN: 13.282722912002452
  time_out_of_band_frac: 0.479262
  valve_rms_V: 1.1705474172059882
  total_cost: 6.146448093074114
- m_c: 871.4285714285716
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.4937178790251573
  velocity_rmse_adjusted_mm_s: 0.731422936094676
  force_violation_rms_kN: 6.867440688739005
  force_violation_peak_kN: 13.828968986145679
  time_out_of_band_frac: 0.48099050000000004
  valve_rms_V: 1.1687688925213422
  total_cost: 6.066169272516727
- m_c: 871.4285714285716
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.284559519164798
  velocity_rmse_adjusted_mm_s: 0.731404952622681
  force_violation_rms_kN: 7.108093843872891
  force_violation_peak_kN: 14.282119876921616
  time_out_of_band_frac: 0.4824285
  valve_rms_V: 1.1678010044749942
  total_cost: 6.0002139496285505
- m_c: 871.4285714285716
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.115508327552306
  velocity_rmse_adjusted_mm_s: 0.7315268211971013
  force_violation_rms_kN: 7.310152123330963
  force_violation_peak_kN: 14.665466149818593
  time_out_of_band_frac: 0.4836615
  valve_rms_V: 1.1673562428173858
  total_cost: 5.946095090502501
- m_c: 1000.0
  b_c: 800000.0
  velocity_rmse_mm_s: 5.388288370191515
  velocity_rmse_adjusted_mm_s: 0.7561673364456928
  force_violation_rms_kN: 4.129399031602464
  force_violation_peak_kN: 8.852538265736653
  time_out_of_band_frac: 0.47118849999999995
  valve_rms_V: 1.209307624283266
  total_cost: 6.507817677347496
- m_c: 1000.0
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.277181124818265
  velocity_rmse_adjusted_mm_s: 0.7408501121139875
  force_violation_rms_kN: 5.089395899731174
  force_violation_peak_kN: 10.585553691820898
  time_out_of_band_frac: 0.47134600000000004
  valve_rms_V: 1.1890371649292695
  total_cost: 6.466029602284068
- m_c: 1000.0
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 3.5836482406336745
  velocity_rmse_adjusted_mm_s: 0.7351946855077691
  force_violation_rms_kN: 5.736731250565365
  force_violation_peak_kN: 11.748278020022918
  time_out_of_band_frac: 0.474549
  valve_rms_V: 1.179083190515091
  total_cost: 6.354731112792308
- m_c: 1000.0
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.107020828761707
  velocity_rmse_adjusted_mm_s: 0.7327816766587335
  force_violation_rms_kN: 6.209617911535333
  force_violation_peak_kN: 12.607071154719204
  time_out_of_band_frac: 0.477115
  valve_rms_V: 1.1736526502517073
  total_cost: 6.242970442553949
- m_c: 1000.0
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.759112690569524
  velocity_rmse_adjusted_mm_s: 0.7318058486243398
  force_violation_rms_kN: 6.574893219038395
  force_violation_peak_kN: 13.282816895477009
  time_out_of_band_frac: 0.47926749999999996
  valve_rms_V: 1.1705477465221492
  total_cost: 6.14644686318557
- m_c: 1000.0
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.4937029820655723
  velocity_rmse_adjusted_mm_s: 0.7314012904810735
  force_violation_rms_kN: 6.867451190679276
  force_violation_peak_kN: 13.828983321396558
  time_out_of_band_frac: 0.480989
  valve_rms_V: 1.1687689449393888
  total_cost: 6.066164416829284
- m_c: 1000.0
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.284541616281868
  velocity_rmse_adjusted_mm_s: 0.7313760682000077
  force_violation_rms_kN: 7.108101016523072
  force_violation_peak_kN: 14.282112264904626
  time_out_of_band_frac: 0.48242850000000004
  valve_rms_V: 1.1678010693669856
  total_cost: 6.000209523525383
- m_c: 1000.0
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.1155138197895633
  velocity_rmse_adjusted_mm_s: 0.7315358396048575
  force_violation_rms_kN: 7.310156782587353
  force_violation_peak_kN: 14.665455736413136
  time_out_of_band_frac: 0.4836575000000001
  valve_rms_V: 1.1673563036358443
  total_cost: 5.946098717120212
