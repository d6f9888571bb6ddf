# best_fixed: the best constant (m_c, b_c) on the train scenario (issue #4).
# Produced by: python -m baselines.best_fixed --grid 8 --seeds 50 --seed0 1000 --out configs/best_fixed.yaml
# Grid 8 x 8 over the Table 5 ranges, mean episode cost over seeds 1000..1049, sensor noise on (21 s wall).
command: python -m baselines.best_fixed --grid 8 --seeds 50 --seed0 1000 --out configs/best_fixed.yaml
m_c: 1000.0
b_c: 800000.0
cost: 18.307564877559038
scenario: train
grid: 8
seeds:
- 1000
- 1001
- 1002
- 1003
- 1004
- 1005
- 1006
- 1007
- 1008
- 1009
- 1010
- 1011
- 1012
- 1013
- 1014
- 1015
- 1016
- 1017
- 1018
- 1019
- 1020
- 1021
- 1022
- 1023
- 1024
- 1025
- 1026
- 1027
- 1028
- 1029
- 1030
- 1031
- 1032
- 1033
- 1034
- 1035
- 1036
- 1037
- 1038
- 1039
- 1040
- 1041
- 1042
- 1043
- 1044
- 1045
- 1046
- 1047
- 1048
- 1049
points:
- m_c: 100.0
  b_c: 800000.0
  velocity_rmse_mm_s: 6.134294617364422
  velocity_rmse_adjusted_mm_s: 3.120538279466873
  force_violation_rms_kN: 4.412231875356893
  force_violation_peak_kN: 16.367635514664197
  time_out_of_band_frac: 0.45255599999999996
  valve_rms_V: 1.2167709945768235
  cost: 18.643434097480554
- m_c: 100.0
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.843298085643116
  velocity_rmse_adjusted_mm_s: 2.485609601796047
  force_violation_rms_kN: 5.2333598738871885
  force_violation_peak_kN: 17.381415869694738
  time_out_of_band_frac: 0.462278
  valve_rms_V: 1.1840450146804151
  cost: 20.182579963977517
- m_c: 100.0
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.09052285248182
  velocity_rmse_adjusted_mm_s: 2.1960493075153322
  force_violation_rms_kN: 5.773608649489083
  force_violation_peak_kN: 18.101470973260977
  time_out_of_band_frac: 0.473946
  valve_rms_V: 1.1666263304364417
  cost: 23.058780045751863
- m_c: 100.0
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.595272643163975
  velocity_rmse_adjusted_mm_s: 2.0324593932639736
  force_violation_rms_kN: 6.1618693936799325
  force_violation_peak_kN: 18.677203325992924
  time_out_of_band_frac: 0.48340200000000005
  valve_rms_V: 1.1560125096194245
  cost: 26.14054073956102
- m_c: 100.0
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.2447090967075187
  velocity_rmse_adjusted_mm_s: 1.9282517767504428
  force_violation_rms_kN: 6.456915095937661
  force_violation_peak_kN: 19.146782768480577
  time_out_of_band_frac: 0.49074999999999996
  valve_rms_V: 1.1489881091957035
  cost: 29.09714008739772
- m_c: 100.0
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.983678761470149
  velocity_rmse_adjusted_mm_s: 1.8561810422663165
  force_violation_rms_kN: 6.689918911209325
  force_violation_peak_kN: 19.530749817089834
  time_out_of_band_frac: 0.495428
  valve_rms_V: 1.1440681156715784
  cost: 31.83051241107361
- m_c: 100.0
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.7821378037892894
  velocity_rmse_adjusted_mm_s: 1.8036167815644746
  force_violation_rms_kN: 6.879200399104531
  force_violation_peak_kN: 19.85190156073791
  time_out_of_band_frac: 0.49869600000000003
  valve_rms_V: 1.1404788736616196
  cost: 34.32229179732128
- m_c: 100.0
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.6221900229930486
  velocity_rmse_adjusted_mm_s: 1.7636749076782758
  force_violation_rms_kN: 7.03633632015697
  force_violation_peak_kN: 20.12474985554932
  time_out_of_band_frac: 0.5014540000000001
  valve_rms_V: 1.137776390906145
  cost: 36.58276836723858
- m_c: 228.57142857142858
  b_c: 800000.0
  velocity_rmse_mm_s: 6.116126078451947
  velocity_rmse_adjusted_mm_s: 3.08021031251533
  force_violation_rms_kN: 4.41130539685248
  force_violation_peak_kN: 16.36775509798635
  time_out_of_band_frac: 0.45245799999999997
  valve_rms_V: 1.2165150043280801
  cost: 18.617262245921655
- m_c: 228.57142857142858
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.841514352705
  velocity_rmse_adjusted_mm_s: 2.481910155672919
  force_violation_rms_kN: 5.233279634967394
  force_violation_peak_kN: 17.381427178911032
  time_out_of_band_frac: 0.462288
  valve_rms_V: 1.1840236399075244
  cost: 20.180519334020325
- m_c: 228.57142857142858
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.090385086224415
  velocity_rmse_adjusted_mm_s: 2.195757906366424
  force_violation_rms_kN: 5.773598094788598
  force_violation_peak_kN: 18.101486279044085
  time_out_of_band_frac: 0.47395000000000004
  valve_rms_V: 1.166624642392724
  cost: 23.058643568980994
- m_c: 228.57142857142858
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.5952698708675253
  velocity_rmse_adjusted_mm_s: 2.032434755456286
  force_violation_rms_kN: 6.161867945648694
  force_violation_peak_kN: 18.6772231959527
  time_out_of_band_frac: 0.48339600000000005
  valve_rms_V: 1.156012336595131
  cost: 26.140527842956217
- m_c: 228.57142857142858
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.2447021114894916
  velocity_rmse_adjusted_mm_s: 1.928242564294646
  force_violation_rms_kN: 6.456915421775133
  force_violation_peak_kN: 19.14676998421447
  time_out_of_band_frac: 0.49074799999999996
  valve_rms_V: 1.148988033551831
  cost: 29.097129722168873
- m_c: 228.57142857142858
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.983678823783399
  velocity_rmse_adjusted_mm_s: 1.856179292833058
  force_violation_rms_kN: 6.689918592676961
  force_violation_peak_kN: 19.53075220506819
  time_out_of_band_frac: 0.495428
  valve_rms_V: 1.1440680957710097
  cost: 31.830504001003877
- m_c: 228.57142857142858
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.7821382669641626
  velocity_rmse_adjusted_mm_s: 1.803617544974127
  force_violation_rms_kN: 6.879200391302062
  force_violation_peak_kN: 19.851901530893986
  time_out_of_band_frac: 0.49869399999999997
  valve_rms_V: 1.1404788951867801
  cost: 34.32228770923695
- m_c: 228.57142857142858
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.6221899567789104
  velocity_rmse_adjusted_mm_s: 1.7636748423596122
  force_violation_rms_kN: 7.036336320168449
  force_violation_peak_kN: 20.124749855590586
  time_out_of_band_frac: 0.5014540000000001
  valve_rms_V: 1.137776391126004
  cost: 36.58276345310778
- m_c: 357.14285714285717
  b_c: 800000.0
  velocity_rmse_mm_s: 6.068542064376428
  velocity_rmse_adjusted_mm_s: 2.9699115808273358
  force_violation_rms_kN: 4.408613125721547
  force_violation_peak_kN: 16.36796141397937
  time_out_of_band_frac: 0.45228999999999997
  valve_rms_V: 1.2157704173030208
  cost: 18.54869375307664
- m_c: 357.14285714285717
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.830772769656417
  velocity_rmse_adjusted_mm_s: 2.4592229237011867
  force_violation_rms_kN: 5.232733034032392
  force_violation_peak_kN: 17.381442694708554
  time_out_of_band_frac: 0.46235200000000004
  valve_rms_V: 1.1838948696534386
  cost: 20.16821301504757
- m_c: 357.14285714285717
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.08791826988828
  velocity_rmse_adjusted_mm_s: 2.1909012889215655
  force_violation_rms_kN: 5.7734800649066464
  force_violation_peak_kN: 18.101451043904923
  time_out_of_band_frac: 0.47398399999999996
  valve_rms_V: 1.1666001531523578
  cost: 23.05624823746937
- m_c: 357.14285714285717
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.594767478801892
  velocity_rmse_adjusted_mm_s: 2.031487492051161
  force_violation_rms_kN: 6.161838898377647
  force_violation_peak_kN: 18.67720828094247
  time_out_of_band_frac: 0.483426
  valve_rms_V: 1.1560080627492804
  cost: 26.140082553630172
- m_c: 357.14285714285717
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.2445898060985496
  velocity_rmse_adjusted_mm_s: 1.9280481427852607
  force_violation_rms_kN: 6.456913025733229
  force_violation_peak_kN: 19.14677827570814
  time_out_of_band_frac: 0.49074199999999996
  valve_rms_V: 1.1489871605423283
  cost: 29.0970360289685
- m_c: 357.14285714285717
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.9836464041102073
  velocity_rmse_adjusted_mm_s: 1.8561243773592428
  force_violation_rms_kN: 6.689916436027877
  force_violation_peak_kN: 19.53074568534703
  time_out_of_band_frac: 0.49541799999999997
  valve_rms_V: 1.1440679930190876
  cost: 31.830459537104012
- m_c: 357.14285714285717
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.7821254554060038
  velocity_rmse_adjusted_mm_s: 1.803594959514323
  force_violation_rms_kN: 6.879199816655885
  force_violation_peak_kN: 19.851896093361823
  time_out_of_band_frac: 0.4986880000000001
  valve_rms_V: 1.140478983535399
  cost: 34.322270387650775
- m_c: 357.14285714285717
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.622177461612663
  velocity_rmse_adjusted_mm_s: 1.7636581123042914
  force_violation_rms_kN: 7.036336735431603
  force_violation_peak_kN: 20.12474790169378
  time_out_of_band_frac: 0.5014559999999999
  valve_rms_V: 1.137776356181491
  cost: 36.58275421029643
- m_c: 485.7142857142858
  b_c: 800000.0
  velocity_rmse_mm_s: 6.018027534403279
  velocity_rmse_adjusted_mm_s: 2.8464492809613504
  force_violation_rms_kN: 4.4053554486865
  force_violation_peak_kN: 16.368293372381885
  time_out_of_band_frac: 0.452288
  valve_rms_V: 1.2150158009238488
  cost: 18.47759249651
- m_c: 485.7142857142858
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.811989813698282
  velocity_rmse_adjusted_mm_s: 2.418836063674224
  force_violation_rms_kN: 5.231730946815691
  force_violation_peak_kN: 17.381545104909407
  time_out_of_band_frac: 0.46243999999999985
  valve_rms_V: 1.1836728331148039
  cost: 20.14673621907475
- m_c: 485.7142857142858
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.0812357440157765
  velocity_rmse_adjusted_mm_s: 2.1775569641605195
  force_violation_rms_kN: 5.773152357748216
  force_violation_peak_kN: 18.101516095558644
  time_out_of_band_frac: 0.47405200000000003
  valve_rms_V: 1.1665331088953195
  cost: 23.049712553276482
- m_c: 485.7142857142858
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.592383122464243
  velocity_rmse_adjusted_mm_s: 2.027015249986267
  force_violation_rms_kN: 6.161728088740878
  force_violation_peak_kN: 18.67717836598253
  time_out_of_band_frac: 0.48345000000000005
  valve_rms_V: 1.1559870158601273
  cost: 26.138036819554276
- m_c: 485.7142857142858
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.2437166703811475
  velocity_rmse_adjusted_mm_s: 1.9264477277153156
  force_violation_rms_kN: 6.456874159676078
  force_violation_peak_kN: 19.146807045625945
  time_out_of_band_frac: 0.490758
  valve_rms_V: 1.1489799442112585
  cost: 29.09633295966769
- m_c: 485.7142857142858
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.98332290852848
  velocity_rmse_adjusted_mm_s: 1.8555601798556345
  force_violation_rms_kN: 6.68990474781367
  force_violation_peak_kN: 19.530791865294955
  time_out_of_band_frac: 0.49541599999999986
  valve_rms_V: 1.1440655430978892
  cost: 31.83022116043993
- m_c: 485.7142857142858
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.782017975156977
  velocity_rmse_adjusted_mm_s: 1.8034124096096626
  force_violation_rms_kN: 6.8791963228709365
  force_violation_peak_kN: 19.85189776497806
  time_out_of_band_frac: 0.49870000000000003
  valve_rms_V: 1.1404780161456296
  cost: 34.32222196895094
- m_c: 485.7142857142858
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.6221373859978137
  velocity_rmse_adjusted_mm_s: 1.7636035499391625
  force_violation_rms_kN: 7.03633554683606
  force_violation_peak_kN: 20.124754245882713
  time_out_of_band_frac: 0.501448
  valve_rms_V: 1.1377761135923812
  cost: 36.582748025054336
- m_c: 614.2857142857143
  b_c: 800000.0
  velocity_rmse_mm_s: 5.974768481573269
  velocity_rmse_adjusted_mm_s: 2.734398199230471
  force_violation_rms_kN: 4.40211700849754
  force_violation_peak_kN: 16.36861641634506
  time_out_of_band_frac: 0.452318
  valve_rms_V: 1.214399812424116
  cost: 18.418341812468373
- m_c: 614.2857142857143
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.790321374582849
  velocity_rmse_adjusted_mm_s: 2.371274819661971
  force_violation_rms_kN: 5.230455346158775
  force_violation_peak_kN: 17.381708923982327
  time_out_of_band_frac: 0.46258399999999994
  valve_rms_V: 1.183424936600807
  cost: 20.122348249095698
- m_c: 614.2857142857143
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.071035937342443
  velocity_rmse_adjusted_mm_s: 2.1572165033332147
  force_violation_rms_kN: 5.7726402242659836
  force_violation_peak_kN: 18.10160801673723
  time_out_of_band_frac: 0.47416200000000003
  valve_rms_V: 1.1664343601179101
  cost: 23.039836406809155
- m_c: 614.2857142857143
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.5877186853497345
  velocity_rmse_adjusted_mm_s: 2.018244705067708
  force_violation_rms_kN: 6.16152148267145
  force_violation_peak_kN: 18.677193701426972
  time_out_of_band_frac: 0.4834800000000001
  valve_rms_V: 1.1559468386096132
  cost: 26.13401524292648
- m_c: 614.2857142857143
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.241679632603162
  velocity_rmse_adjusted_mm_s: 1.9227859341297056
  force_violation_rms_kN: 6.456783746476224
  force_violation_peak_kN: 19.146785867473863
  time_out_of_band_frac: 0.49078200000000005
  valve_rms_V: 1.1489639856409917
  cost: 29.094733532746428
- m_c: 614.2857142857143
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.982388244983505
  velocity_rmse_adjusted_mm_s: 1.8539401309446086
  force_violation_rms_kN: 6.689863510522335
  force_violation_peak_kN: 19.530796188727553
  time_out_of_band_frac: 0.495402
  valve_rms_V: 1.1440588599854018
  cost: 31.829553183858494
- m_c: 614.2857142857143
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.7815750861952795
  velocity_rmse_adjusted_mm_s: 1.8026797561758283
  force_violation_rms_kN: 6.879178841169452
  force_violation_peak_kN: 19.851914269822846
  time_out_of_band_frac: 0.498678
  valve_rms_V: 1.1404751688258767
  cost: 34.32188168084345
- m_c: 614.2857142857143
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.6219024059609897
  velocity_rmse_adjusted_mm_s: 1.763256282842199
  force_violation_rms_kN: 7.036329315501248
  force_violation_peak_kN: 20.12474460247263
  time_out_of_band_frac: 0.501444
  valve_rms_V: 1.137774789721839
  cost: 36.582586876031534
- m_c: 742.8571428571429
  b_c: 800000.0
  velocity_rmse_mm_s: 5.939999789304951
  velocity_rmse_adjusted_mm_s: 2.6385105329967034
  force_violation_rms_kN: 4.399078331549249
  force_violation_peak_kN: 16.369011479499285
  time_out_of_band_frac: 0.45204199999999994
  valve_rms_V: 1.2139227381604996
  cost: 18.37172943507811
- m_c: 742.8571428571429
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.768948654822079
  velocity_rmse_adjusted_mm_s: 2.323176709037831
  force_violation_rms_kN: 5.229114984215153
  force_violation_peak_kN: 17.381935637214394
  time_out_of_band_frac: 0.46269600000000005
  valve_rms_V: 1.1831883314605733
  cost: 20.098682999389144
- m_c: 742.8571428571429
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.059259592089303
  velocity_rmse_adjusted_mm_s: 2.133231464840869
  force_violation_rms_kN: 5.772011786772823
  force_violation_peak_kN: 18.101691777550496
  time_out_of_band_frac: 0.474294
  valve_rms_V: 1.1663209426079988
  cost: 23.02849975319905
- m_c: 742.8571428571429
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.58142027482332
  velocity_rmse_adjusted_mm_s: 2.0063517205609984
  force_violation_rms_kN: 6.161210707252805
  force_violation_peak_kN: 18.677254828487307
  time_out_of_band_frac: 0.483524
  valve_rms_V: 1.1558933026283298
  cost: 26.128668539143142
- m_c: 742.8571428571429
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.238224393973133
  velocity_rmse_adjusted_mm_s: 1.9166610598432579
  force_violation_rms_kN: 6.45663488702036
  force_violation_peak_kN: 19.146734613086213
  time_out_of_band_frac: 0.490834
  valve_rms_V: 1.1489377098055062
  cost: 29.09209762259393
- m_c: 742.8571428571429
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.980682606397445
  velocity_rmse_adjusted_mm_s: 1.8510101223982591
  force_violation_rms_kN: 6.689784719719564
  force_violation_peak_kN: 19.530795040908437
  time_out_of_band_frac: 0.4954419999999999
  valve_rms_V: 1.1440463320259382
  cost: 31.828326993669663
- m_c: 742.8571428571429
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.7806318912592007
  velocity_rmse_adjusted_mm_s: 1.8011585709119453
  force_violation_rms_kN: 6.879137749433311
  force_violation_peak_kN: 19.851866539311185
  time_out_of_band_frac: 0.49870000000000003
  valve_rms_V: 1.1404690523995162
  cost: 34.32128416902344
- m_c: 742.8571428571429
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.6214357802082104
  velocity_rmse_adjusted_mm_s: 1.7624953117949063
  force_violation_rms_kN: 7.036308568284129
  force_violation_peak_kN: 20.124752779580547
  time_out_of_band_frac: 0.501448
  valve_rms_V: 1.1377718563940524
  cost: 36.58230133285267
- m_c: 871.4285714285716
  b_c: 800000.0
  velocity_rmse_mm_s: 5.912414430665198
  velocity_rmse_adjusted_mm_s: 2.557750269498203
  force_violation_rms_kN: 4.3963611815424
  force_violation_peak_kN: 16.36946105950304
  time_out_of_band_frac: 0.451858
  valve_rms_V: 1.2135578519360724
  cost: 18.33564390645358
- m_c: 871.4285714285716
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.749442794076291
  velocity_rmse_adjusted_mm_s: 2.2779438368776663
  force_violation_rms_kN: 5.227791631607122
  force_violation_peak_kN: 17.382230047939892
  time_out_of_band_frac: 0.46284
  valve_rms_V: 1.1829783937713467
  cost: 20.07731919128215
- m_c: 871.4285714285716
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.046968607516245
  velocity_rmse_adjusted_mm_s: 2.107957560449383
  force_violation_rms_kN: 5.771344127393194
  force_violation_peak_kN: 18.10180271895559
  time_out_of_band_frac: 0.47450599999999993
  valve_rms_V: 1.166205932227805
  cost: 23.0168794175778
- m_c: 871.4285714285716
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.5740145233229526
  velocity_rmse_adjusted_mm_s: 1.9922244893855188
  force_violation_rms_kN: 6.1608481140574645
  force_violation_peak_kN: 18.677310262265657
  time_out_of_band_frac: 0.4835640000000001
  valve_rms_V: 1.1558307464692004
  cost: 26.12235644175845
- m_c: 871.4285714285716
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.233876392187389
  velocity_rmse_adjusted_mm_s: 1.9088237422422585
  force_violation_rms_kN: 6.4564299098532
  force_violation_peak_kN: 19.146826029855948
  time_out_of_band_frac: 0.490812
  valve_rms_V: 1.1489042298721945
  cost: 29.088725339853696
- m_c: 871.4285714285716
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.978030641411499
  velocity_rmse_adjusted_mm_s: 1.8464850932146928
  force_violation_rms_kN: 6.6896808860817485
  force_violation_peak_kN: 19.53079573569198
  time_out_of_band_frac: 0.495432
  valve_rms_V: 1.1440274999817206
  cost: 31.826438421134544
- m_c: 871.4285714285716
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.779227767389654
  velocity_rmse_adjusted_mm_s: 1.7987912040683494
  force_violation_rms_kN: 6.879076114537195
  force_violation_peak_kN: 19.851912591511077
  time_out_of_band_frac: 0.498698
  valve_rms_V: 1.1404592677292784
  cost: 34.32033919610601
- m_c: 871.4285714285716
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.620550646419947
  velocity_rmse_adjusted_mm_s: 1.7611033328172994
  force_violation_rms_kN: 7.036279755095951
  force_violation_peak_kN: 20.124711752968516
  time_out_of_band_frac: 0.501448
  valve_rms_V: 1.1377660002204129
  cost: 36.58175836699645
- m_c: 1000.0
  b_c: 800000.0
  velocity_rmse_mm_s: 5.890592821631726
  velocity_rmse_adjusted_mm_s: 2.489822729102725
  force_violation_rms_kN: 4.393950360175947
  force_violation_peak_kN: 16.370006612342692
  time_out_of_band_frac: 0.4519119999999999
  valve_rms_V: 1.2132765064520508
  cost: 18.307564877559038
- m_c: 1000.0
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 4.7320802617164315
  velocity_rmse_adjusted_mm_s: 2.2365696451934456
  force_violation_rms_kN: 5.226521464733212
  force_violation_peak_kN: 17.38237638772608
  time_out_of_band_frac: 0.46287599999999995
  valve_rms_V: 1.1827970745258838
  cost: 20.05863607412939
- m_c: 1000.0
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 4.034975830647258
  velocity_rmse_adjusted_mm_s: 2.0829193702141606
  force_violation_rms_kN: 5.77063711455323
  force_violation_peak_kN: 18.10189408110956
  time_out_of_band_frac: 0.47458999999999996
  valve_rms_V: 1.1660961354741455
  cost: 23.005632936740014
- m_c: 1000.0
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 3.5661135875876346
  velocity_rmse_adjusted_mm_s: 1.9770686097663244
  force_violation_rms_kN: 6.160455648329924
  force_violation_peak_kN: 18.677386007915473
  time_out_of_band_frac: 0.4836380000000001
  valve_rms_V: 1.1557655254340535
  cost: 26.115732282467693
- m_c: 1000.0
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 3.2288355716454347
  velocity_rmse_adjusted_mm_s: 1.8996921712261599
  force_violation_rms_kN: 6.456197255698673
  force_violation_peak_kN: 19.146889628809745
  time_out_of_band_frac: 0.49092399999999997
  valve_rms_V: 1.1488655391786013
  cost: 29.084869664052206
- m_c: 1000.0
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 2.97478166115519
  velocity_rmse_adjusted_mm_s: 1.840960290028483
  force_violation_rms_kN: 6.689541612063165
  force_violation_peak_kN: 19.530845256685005
  time_out_of_band_frac: 0.4954379999999999
  valve_rms_V: 1.1440050045415615
  cost: 31.82415736450896
- m_c: 1000.0
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 2.7771497277382378
  velocity_rmse_adjusted_mm_s: 1.7953710527064817
  force_violation_rms_kN: 6.8789835470669445
  force_violation_peak_kN: 19.8519442525899
  time_out_of_band_frac: 0.498696
  valve_rms_V: 1.140445512162301
  cost: 34.31894345100047
- m_c: 1000.0
  b_c: 4000000.0
  velocity_rmse_mm_s: 2.619296194922525
  velocity_rmse_adjusted_mm_s: 1.759057221485975
  force_violation_rms_kN: 7.036221122025325
  force_violation_peak_kN: 20.12474506313727
  time_out_of_band_frac: 0.501464
  valve_rms_V: 1.1377582340809456
  cost: 36.58098588416406
