# best_fixed: the best constant (m_c, b_c) on the train scenario.
# Produced by: python -m hydro_env.tools.best_fixed --range wide --grid-m 11 --grid-b 25 --seeds 200 --out configs/best_fixed.yaml
# Grid 11 x 25 over the wide range, mean episode cost over train seeds 1000..1199, sensor noise on, HydroImpedance-v1 defaults (270 s wall).
command: python -m hydro_env.tools.best_fixed --range wide --grid-m 11 --grid-b 25 --seeds
  200 --out configs/best_fixed.yaml
m_c: 100.0
b_c: 56234.13251903491
total_cost: 5.4336640078919185
action_range: wide
scenario: train
grid:
- 11
- 25
seeds: 1000..1199
points:
- m_c: 1.0
  b_c: 100.0
  velocity_rmse_mm_s: 481.7119319116128
  velocity_rmse_adjusted_mm_s: 20839.36459565082
  force_violation_rms_kN: 5.1026748251025635
  force_violation_peak_kN: 14.898317275356208
  time_out_of_band_frac: 0.665413244980767
  valve_rms_V: 7.65263582451273
  total_cost: 23.703116081149282
- m_c: 1.0
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 503.5974287777054
  velocity_rmse_adjusted_mm_s: 18472.028315522923
  force_violation_rms_kN: 5.9666936620089315
  force_violation_peak_kN: 17.057300751573848
  time_out_of_band_frac: 0.6203550266975052
  valve_rms_V: 7.1780913012285215
  total_cost: 22.407178631909364
- m_c: 1.0
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 504.89333219940426
  velocity_rmse_adjusted_mm_s: 13227.504721966487
  force_violation_rms_kN: 6.622786864178749
  force_violation_peak_kN: 18.428516919959936
  time_out_of_band_frac: 0.57536037007026
  valve_rms_V: 6.607728988090766
  total_cost: 20.89796928476411
- m_c: 1.0
  b_c: 562.341325190349
  velocity_rmse_mm_s: 415.2373745647778
  velocity_rmse_adjusted_mm_s: 7192.092756261293
  force_violation_rms_kN: 5.894464473213421
  force_violation_peak_kN: 16.913717430923807
  time_out_of_band_frac: 0.5162403694058311
  valve_rms_V: 5.623972330948468
  total_cost: 17.680429557999936
- m_c: 1.0
  b_c: 1000.0
  velocity_rmse_mm_s: 234.8380359139483
  velocity_rmse_adjusted_mm_s: 2864.8228778178377
  force_violation_rms_kN: 3.8974559839111906
  force_violation_peak_kN: 12.244809783942603
  time_out_of_band_frac: 0.4296681481866482
  valve_rms_V: 3.839172934414082
  total_cost: 11.768509422273636
- m_c: 1.0
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 129.48493735338545
  velocity_rmse_adjusted_mm_s: 1133.5680034904603
  force_violation_rms_kN: 2.698572723439489
  force_violation_peak_kN: 8.77818775413638
  time_out_of_band_frac: 0.38574147419804744
  valve_rms_V: 2.570253140319678
  total_cost: 8.214153939575322
- m_c: 1.0
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 96.37981932943104
  velocity_rmse_adjusted_mm_s: 489.75135847426225
  force_violation_rms_kN: 2.1721270478796786
  force_violation_peak_kN: 7.595021898861234
  time_out_of_band_frac: 0.37570930956394366
  valve_rms_V: 2.112201493043039
  total_cost: 7.081820354665072
- m_c: 1.0
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 52.89165702124767
  velocity_rmse_adjusted_mm_s: 156.30133785412684
  force_violation_rms_kN: 1.3371254425954155
  force_violation_peak_kN: 5.466769154933755
  time_out_of_band_frac: 0.3710841708860759
  valve_rms_V: 1.7493861290768136
  total_cost: 6.391529937536263
- m_c: 1.0
  b_c: 10000.0
  velocity_rmse_mm_s: 17.635746936662056
  velocity_rmse_adjusted_mm_s: 23.46900496925213
  force_violation_rms_kN: 0.479901745817817
  force_violation_peak_kN: 2.5764231707040692
  time_out_of_band_frac: 0.37274459064318366
  valve_rms_V: 1.4420682048698097
  total_cost: 5.83175631823247
- m_c: 1.0
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 11.206943040862198
  velocity_rmse_adjusted_mm_s: 2.425618216519496
  force_violation_rms_kN: 0.267624516031879
  force_violation_peak_kN: 1.1448732618192075
  time_out_of_band_frac: 0.40081654978354975
  valve_rms_V: 1.3613494541476525
  total_cost: 5.635255168849199
- m_c: 1.0
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 10.836869098677063
  velocity_rmse_adjusted_mm_s: 1.5813371139083252
  force_violation_rms_kN: 0.3722489483774997
  force_violation_peak_kN: 1.2482210006623344
  time_out_of_band_frac: 0.4260996434735707
  valve_rms_V: 1.3512489486056838
  total_cost: 5.51903711607762
- m_c: 1.0
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.417505017410509
  velocity_rmse_adjusted_mm_s: 1.2368879847423357
  force_violation_rms_kN: 0.5847550584365095
  force_violation_peak_kN: 1.627701202474138
  time_out_of_band_frac: 0.45854014171123
  valve_rms_V: 1.3398966893001898
  total_cost: 5.438768272627451
- m_c: 1.0
  b_c: 100000.0
  velocity_rmse_mm_s: 9.797687248074142
  velocity_rmse_adjusted_mm_s: 1.0408336346704974
  force_violation_rms_kN: 0.9517779063046629
  force_violation_peak_kN: 2.6068871072784594
  time_out_of_band_frac: 0.4772538157894736
  valve_rms_V: 1.3225234818703604
  total_cost: 5.474724027134839
- m_c: 1.0
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.899207197450353
  velocity_rmse_adjusted_mm_s: 0.9270475243657522
  force_violation_rms_kN: 1.5291574367864842
  force_violation_peak_kN: 3.970860960346405
  time_out_of_band_frac: 0.48886155327868847
  valve_rms_V: 1.296970394584334
  total_cost: 5.711806057316823
- m_c: 1.0
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.704179762147044
  velocity_rmse_adjusted_mm_s: 0.8295944374116574
  force_violation_rms_kN: 2.352833185037058
  force_violation_peak_kN: 5.469766939782711
  time_out_of_band_frac: 0.488245
  valve_rms_V: 1.2641223068149074
  total_cost: 6.094698535832375
- m_c: 1.0
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.290700488493195
  velocity_rmse_adjusted_mm_s: 0.7766871869269277
  force_violation_rms_kN: 3.405500575941964
  force_violation_peak_kN: 7.5069563565931094
  time_out_of_band_frac: 0.476491
  valve_rms_V: 1.2289075749113794
  total_cost: 6.421087684054004
- m_c: 1.0
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.8281114618491054
  velocity_rmse_adjusted_mm_s: 0.7475234453052393
  force_violation_rms_kN: 4.601603991708366
  force_violation_peak_kN: 9.704326241845672
  time_out_of_band_frac: 0.469978
  valve_rms_V: 1.198486964802827
  total_cost: 6.507518769632084
- m_c: 1.0
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.5065813334340934
  velocity_rmse_adjusted_mm_s: 0.7348092038808812
  force_violation_rms_kN: 5.811199361546512
  force_violation_peak_kN: 11.881775394266047
  time_out_of_band_frac: 0.47491
  valve_rms_V: 1.1781201814407736
  total_cost: 6.33845085131901
- m_c: 1.0
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4552991713489707
  velocity_rmse_adjusted_mm_s: 0.7313910878377693
  force_violation_rms_kN: 6.910916956813724
  force_violation_peak_kN: 13.910523697136925
  time_out_of_band_frac: 0.48127849999999994
  valve_rms_V: 1.1685597579725862
  total_cost: 6.054195969961878
- m_c: 1.0
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7110875858372687
  velocity_rmse_adjusted_mm_s: 0.7326260069874286
  force_violation_rms_kN: 7.8243983189043975
  force_violation_peak_kN: 15.650447568510176
  time_out_of_band_frac: 0.486719
  valve_rms_V: 1.1679106645025783
  total_cost: 5.819686445955109
- m_c: 1.0
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2289642096907423
  velocity_rmse_adjusted_mm_s: 0.735618770732488
  force_violation_rms_kN: 8.423313175267454
  force_violation_peak_kN: 16.8043196887546
  time_out_of_band_frac: 0.4893995
  valve_rms_V: 1.1707904316534128
  total_cost: 5.694942890704579
- m_c: 1.0
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584984469421246
  velocity_rmse_adjusted_mm_s: 0.7378943776222058
  force_violation_rms_kN: 8.781018602209393
  force_violation_peak_kN: 17.471876053413556
  time_out_of_band_frac: 0.49082899999999996
  valve_rms_V: 1.1736823295426664
  total_cost: 5.660243269176398
- m_c: 1.0
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.827603244021453
  velocity_rmse_adjusted_mm_s: 0.7395963352837852
  force_violation_rms_kN: 8.998483890735539
  force_violation_peak_kN: 17.88722992052625
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759753046451193
  total_cost: 5.665799608878447
- m_c: 1.0
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779422732
  velocity_rmse_adjusted_mm_s: 0.740769078389983
  force_violation_rms_kN: 9.124729075143007
  force_violation_peak_kN: 18.128145205186744
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717507
  total_cost: 5.679895098074139
- m_c: 1.0
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052601
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.691892217349725
- m_c: 3.1622776601683795
  b_c: 100.0
  velocity_rmse_mm_s: 326.3508585017411
  velocity_rmse_adjusted_mm_s: 2842.7044143430157
  force_violation_rms_kN: 3.356381434521282
  force_violation_peak_kN: 11.151956869498235
  time_out_of_band_frac: 0.6572092717413064
  valve_rms_V: 7.259130972512828
  total_cost: 22.623553202235925
- m_c: 3.1622776601683795
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 339.06388672462947
  velocity_rmse_adjusted_mm_s: 3335.679210241597
  force_violation_rms_kN: 3.4785005474248667
  force_violation_peak_kN: 10.887692341665165
  time_out_of_band_frac: 0.6446364039491103
  valve_rms_V: 6.889632293119103
  total_cost: 22.12748116533519
- m_c: 3.1622776601683795
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 368.6214792498486
  velocity_rmse_adjusted_mm_s: 4626.572857685653
  force_violation_rms_kN: 3.940967043009084
  force_violation_peak_kN: 11.984543204909796
  time_out_of_band_frac: 0.5996950869134974
  valve_rms_V: 6.6684265654029025
  total_cost: 20.885274838184515
- m_c: 3.1622776601683795
  b_c: 562.341325190349
  velocity_rmse_mm_s: 333.3213763399103
  velocity_rmse_adjusted_mm_s: 4039.3644206856925
  force_violation_rms_kN: 4.242740816774225
  force_violation_peak_kN: 14.091722131134256
  time_out_of_band_frac: 0.5090805021557275
  valve_rms_V: 5.520540062399407
  total_cost: 16.86841387332865
- m_c: 3.1622776601683795
  b_c: 1000.0
  velocity_rmse_mm_s: 203.06036684308287
  velocity_rmse_adjusted_mm_s: 2114.3226781583903
  force_violation_rms_kN: 3.3220607711749723
  force_violation_peak_kN: 11.185950017755124
  time_out_of_band_frac: 0.41070387003664327
  valve_rms_V: 3.285811590587689
  total_cost: 10.225533181997914
- m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 125.85900184616843
  velocity_rmse_adjusted_mm_s: 1000.8184173868726
  force_violation_rms_kN: 2.59961768755924
  force_violation_peak_kN: 8.2761300374626
  time_out_of_band_frac: 0.38362165363624257
  valve_rms_V: 2.3059571218438073
  total_cost: 7.88766548719266
- m_c: 3.1622776601683795
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 84.90025479097382
  velocity_rmse_adjusted_mm_s: 433.98193575412273
  force_violation_rms_kN: 1.9637376031617584
  force_violation_peak_kN: 6.905531230985723
  time_out_of_band_frac: 0.36768088784231634
  valve_rms_V: 1.9297994767566737
  total_cost: 6.767947147225913
- m_c: 3.1622776601683795
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 54.146672517756684
  velocity_rmse_adjusted_mm_s: 156.31262366793783
  force_violation_rms_kN: 1.3587560661876033
  force_violation_peak_kN: 5.650852221366767
  time_out_of_band_frac: 0.36831316666666664
  valve_rms_V: 1.716605103076143
  total_cost: 6.34867188610837
- m_c: 3.1622776601683795
  b_c: 10000.0
  velocity_rmse_mm_s: 17.442913936316558
  velocity_rmse_adjusted_mm_s: 23.115224760534083
  force_violation_rms_kN: 0.4753506993223148
  force_violation_peak_kN: 2.5807422147954786
  time_out_of_band_frac: 0.3723356402604053
  valve_rms_V: 1.4375371219137678
  total_cost: 5.826145918602549
- m_c: 3.1622776601683795
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 11.206719019746679
  velocity_rmse_adjusted_mm_s: 2.422859491643791
  force_violation_rms_kN: 0.2676088483287358
  force_violation_peak_kN: 1.1449113829808102
  time_out_of_band_frac: 0.4008020086580087
  valve_rms_V: 1.3613179211490745
  total_cost: 5.635146687686563
- m_c: 3.1622776601683795
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 10.836875530893286
  velocity_rmse_adjusted_mm_s: 1.5813525853391377
  force_violation_rms_kN: 0.37224909230413367
  force_violation_peak_kN: 1.248208250474893
  time_out_of_band_frac: 0.4261026434735707
  valve_rms_V: 1.3512489114159576
  total_cost: 5.519027045700429
- m_c: 3.1622776601683795
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.417505017350337
  velocity_rmse_adjusted_mm_s: 1.2368879838255307
  force_violation_rms_kN: 0.5847550584442298
  force_violation_peak_kN: 1.6277012026705706
  time_out_of_band_frac: 0.45854014171123
  valve_rms_V: 1.3398966892856168
  total_cost: 5.438764671315473
- m_c: 3.1622776601683795
  b_c: 100000.0
  velocity_rmse_mm_s: 9.79768724807414
  velocity_rmse_adjusted_mm_s: 1.0408336346704978
  force_violation_rms_kN: 0.9517779063046632
  force_violation_peak_kN: 2.6068871072784607
  time_out_of_band_frac: 0.4772538157894736
  valve_rms_V: 1.3225234818703604
  total_cost: 5.474720426187662
- m_c: 3.1622776601683795
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.899207197450353
  velocity_rmse_adjusted_mm_s: 0.9270475243657522
  force_violation_rms_kN: 1.5291574367864842
  force_violation_peak_kN: 3.970860960346405
  time_out_of_band_frac: 0.48886155327868847
  valve_rms_V: 1.296970394584334
  total_cost: 5.7118024568743895
- m_c: 3.1622776601683795
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.704179762147044
  velocity_rmse_adjusted_mm_s: 0.8295944374116574
  force_violation_rms_kN: 2.352833185037058
  force_violation_peak_kN: 5.469766939782711
  time_out_of_band_frac: 0.488245
  valve_rms_V: 1.2641223068149074
  total_cost: 6.0946949358325675
- m_c: 3.1622776601683795
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.290700488493195
  velocity_rmse_adjusted_mm_s: 0.7766871869269277
  force_violation_rms_kN: 3.405500575941964
  force_violation_peak_kN: 7.5069563565931094
  time_out_of_band_frac: 0.476491
  valve_rms_V: 1.2289075749113794
  total_cost: 6.421084084054193
- m_c: 3.1622776601683795
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.8281114618491054
  velocity_rmse_adjusted_mm_s: 0.7475234453052393
  force_violation_rms_kN: 4.601603991708366
  force_violation_peak_kN: 9.704326241845672
  time_out_of_band_frac: 0.469978
  valve_rms_V: 1.198486964802827
  total_cost: 6.507515169632274
- m_c: 3.1622776601683795
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.5065813334340934
  velocity_rmse_adjusted_mm_s: 0.7348092038808812
  force_violation_rms_kN: 5.811199361546512
  force_violation_peak_kN: 11.881775394266047
  time_out_of_band_frac: 0.47491
  valve_rms_V: 1.1781201814407736
  total_cost: 6.3384472513192005
- m_c: 3.1622776601683795
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4552991713489707
  velocity_rmse_adjusted_mm_s: 0.7313910878377693
  force_violation_rms_kN: 6.910916956813724
  force_violation_peak_kN: 13.910523697136925
  time_out_of_band_frac: 0.48127849999999994
  valve_rms_V: 1.1685597579725862
  total_cost: 6.054192369962068
- m_c: 3.1622776601683795
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7110875858372687
  velocity_rmse_adjusted_mm_s: 0.7326260069874286
  force_violation_rms_kN: 7.8243983189043975
  force_violation_peak_kN: 15.650447568510176
  time_out_of_band_frac: 0.486719
  valve_rms_V: 1.1679106645025783
  total_cost: 5.8196828459553
- m_c: 3.1622776601683795
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2289642096907423
  velocity_rmse_adjusted_mm_s: 0.735618770732488
  force_violation_rms_kN: 8.423313175267454
  force_violation_peak_kN: 16.8043196887546
  time_out_of_band_frac: 0.4893995
  valve_rms_V: 1.1707904316534128
  total_cost: 5.694939290704769
- m_c: 3.1622776601683795
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584984469421246
  velocity_rmse_adjusted_mm_s: 0.7378943776222058
  force_violation_rms_kN: 8.781018602209393
  force_violation_peak_kN: 17.471876053413556
  time_out_of_band_frac: 0.49082899999999996
  valve_rms_V: 1.1736823295426664
  total_cost: 5.660239669176589
- m_c: 3.1622776601683795
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.827603244021453
  velocity_rmse_adjusted_mm_s: 0.7395963352837852
  force_violation_rms_kN: 8.998483890735539
  force_violation_peak_kN: 17.88722992052625
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759753046451193
  total_cost: 5.665796008878638
- m_c: 3.1622776601683795
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779422732
  velocity_rmse_adjusted_mm_s: 0.740769078389983
  force_violation_rms_kN: 9.124729075143007
  force_violation_peak_kN: 18.128145205186744
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717507
  total_cost: 5.679891498074332
- m_c: 3.1622776601683795
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052601
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.691888617349917
- m_c: 10.0
  b_c: 100.0
  velocity_rmse_mm_s: 219.48702323450095
  velocity_rmse_adjusted_mm_s: 1032.4583408117164
  force_violation_rms_kN: 2.832432074609062
  force_violation_peak_kN: 9.466560195724448
  time_out_of_band_frac: 0.6603283907835398
  valve_rms_V: 7.253417110635476
  total_cost: 22.362764483886814
- m_c: 10.0
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 213.80612789470564
  velocity_rmse_adjusted_mm_s: 843.0089532059003
  force_violation_rms_kN: 2.7306992001281585
  force_violation_peak_kN: 8.90114957716352
  time_out_of_band_frac: 0.6476735778090702
  valve_rms_V: 7.020532147349185
  total_cost: 21.709362702193165
- m_c: 10.0
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 210.1619495835634
  velocity_rmse_adjusted_mm_s: 664.9739184219859
  force_violation_rms_kN: 2.6180540058332067
  force_violation_peak_kN: 8.204748046999724
  time_out_of_band_frac: 0.639854338158892
  valve_rms_V: 6.764214403809749
  total_cost: 21.165969928445666
- m_c: 10.0
  b_c: 562.341325190349
  velocity_rmse_mm_s: 196.7012186145863
  velocity_rmse_adjusted_mm_s: 446.6360561895574
  force_violation_rms_kN: 2.3245331115384498
  force_violation_peak_kN: 7.2950741448536975
  time_out_of_band_frac: 0.583599464393966
  valve_rms_V: 6.081903020595965
  total_cost: 19.39175603686017
- m_c: 10.0
  b_c: 1000.0
  velocity_rmse_mm_s: 118.64575885558342
  velocity_rmse_adjusted_mm_s: 329.4703497520075
  force_violation_rms_kN: 1.383341198967018
  force_violation_peak_kN: 4.742507662629906
  time_out_of_band_frac: 0.42123369586562553
  valve_rms_V: 3.797479964483658
  total_cost: 11.988271561994209
- m_c: 10.0
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 42.09040674611415
  velocity_rmse_adjusted_mm_s: 237.12190601851887
  force_violation_rms_kN: 0.8340662829549594
  force_violation_peak_kN: 3.3449646861081193
  time_out_of_band_frac: 0.34593060495716704
  valve_rms_V: 1.7986753099896606
  total_cost: 6.0412132488164465
- m_c: 10.0
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 42.63303432878278
  velocity_rmse_adjusted_mm_s: 203.2316417450342
  force_violation_rms_kN: 1.048297889774112
  force_violation_peak_kN: 4.0714625801086894
  time_out_of_band_frac: 0.3526482750537794
  valve_rms_V: 1.5999442024863293
  total_cost: 5.679466185525975
- m_c: 10.0
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 37.13144283952257
  velocity_rmse_adjusted_mm_s: 93.20744750952669
  force_violation_rms_kN: 0.9125718052779962
  force_violation_peak_kN: 3.786242908533504
  time_out_of_band_frac: 0.35811827235772353
  valve_rms_V: 1.5252033152206275
  total_cost: 5.915900632665625
- m_c: 10.0
  b_c: 10000.0
  velocity_rmse_mm_s: 15.85380798869355
  velocity_rmse_adjusted_mm_s: 16.926056869546393
  force_violation_rms_kN: 0.40512918485305166
  force_violation_peak_kN: 1.9995254037764238
  time_out_of_band_frac: 0.36945704565923715
  valve_rms_V: 1.4036267060576733
  total_cost: 5.781365003994012
- m_c: 10.0
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 11.198358248045656
  velocity_rmse_adjusted_mm_s: 2.27650692641131
  force_violation_rms_kN: 0.26555865044233756
  force_violation_peak_kN: 0.9290955325909845
  time_out_of_band_frac: 0.40029887703141925
  valve_rms_V: 1.360015581454049
  total_cost: 5.631366083088357
- m_c: 10.0
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 10.835872390408545
  velocity_rmse_adjusted_mm_s: 1.572544741777532
  force_violation_rms_kN: 0.3722269536176293
  force_violation_peak_kN: 1.2481273456471436
  time_out_of_band_frac: 0.4260521434735707
  valve_rms_V: 1.3511307069135272
  total_cost: 5.518388478846589
- m_c: 10.0
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.417481512693241
  velocity_rmse_adjusted_mm_s: 1.236604794774541
  force_violation_rms_kN: 0.5847562956844021
  force_violation_peak_kN: 1.6277350698260022
  time_out_of_band_frac: 0.45853164171122995
  valve_rms_V: 1.339894054042445
  total_cost: 5.4387318823770485
- m_c: 10.0
  b_c: 100000.0
  velocity_rmse_mm_s: 9.797689284198603
  velocity_rmse_adjusted_mm_s: 1.0408411083496532
  force_violation_rms_kN: 0.9517784500160258
  force_violation_peak_kN: 2.6068845023018876
  time_out_of_band_frac: 0.47725531578947367
  valve_rms_V: 1.322523598041549
  total_cost: 5.474723462451368
- m_c: 10.0
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.899207197433709
  velocity_rmse_adjusted_mm_s: 0.9270475240345294
  force_violation_rms_kN: 1.529157436799278
  force_violation_peak_kN: 3.9708609605342917
  time_out_of_band_frac: 0.48886155327868847
  valve_rms_V: 1.296970394583492
  total_cost: 5.711799656513964
- m_c: 10.0
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.704179762147044
  velocity_rmse_adjusted_mm_s: 0.8295944374116573
  force_violation_rms_kN: 2.352833185037058
  force_violation_peak_kN: 5.46976693978271
  time_out_of_band_frac: 0.488245
  valve_rms_V: 1.2641223068149072
  total_cost: 6.094692135832662
- m_c: 10.0
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.290700488493195
  velocity_rmse_adjusted_mm_s: 0.7766871869269277
  force_violation_rms_kN: 3.405500575941964
  force_violation_peak_kN: 7.5069563565931094
  time_out_of_band_frac: 0.476491
  valve_rms_V: 1.2289075749113794
  total_cost: 6.4210812840542895
- m_c: 10.0
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.8281114618491054
  velocity_rmse_adjusted_mm_s: 0.7475234453052393
  force_violation_rms_kN: 4.601603991708366
  force_violation_peak_kN: 9.704326241845672
  time_out_of_band_frac: 0.469978
  valve_rms_V: 1.198486964802827
  total_cost: 6.50751236963237
- m_c: 10.0
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.5065813334340934
  velocity_rmse_adjusted_mm_s: 0.7348092038808812
  force_violation_rms_kN: 5.811199361546512
  force_violation_peak_kN: 11.881775394266047
  time_out_of_band_frac: 0.47491
  valve_rms_V: 1.1781201814407736
  total_cost: 6.338444451319297
- m_c: 10.0
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4552991713489707
  velocity_rmse_adjusted_mm_s: 0.7313910878377693
  force_violation_rms_kN: 6.910916956813724
  force_violation_peak_kN: 13.910523697136925
  time_out_of_band_frac: 0.48127849999999994
  valve_rms_V: 1.1685597579725862
  total_cost: 6.054189569962164
- m_c: 10.0
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7110875858372687
  velocity_rmse_adjusted_mm_s: 0.7326260069874286
  force_violation_rms_kN: 7.8243983189043975
  force_violation_peak_kN: 15.650447568510176
  time_out_of_band_frac: 0.486719
  valve_rms_V: 1.1679106645025783
  total_cost: 5.819680045955395
- m_c: 10.0
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2289642096907423
  velocity_rmse_adjusted_mm_s: 0.735618770732488
  force_violation_rms_kN: 8.423313175267454
  force_violation_peak_kN: 16.8043196887546
  time_out_of_band_frac: 0.4893995
  valve_rms_V: 1.1707904316534128
  total_cost: 5.694936490704865
- m_c: 10.0
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584984469421246
  velocity_rmse_adjusted_mm_s: 0.7378943776222058
  force_violation_rms_kN: 8.781018602209393
  force_violation_peak_kN: 17.471876053413556
  time_out_of_band_frac: 0.49082899999999996
  valve_rms_V: 1.1736823295426664
  total_cost: 5.660236869176683
- m_c: 10.0
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.827603244021453
  velocity_rmse_adjusted_mm_s: 0.7395963352837852
  force_violation_rms_kN: 8.998483890735539
  force_violation_peak_kN: 17.88722992052625
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759753046451193
  total_cost: 5.665793208878734
- m_c: 10.0
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779422732
  velocity_rmse_adjusted_mm_s: 0.740769078389983
  force_violation_rms_kN: 9.124729075143007
  force_violation_peak_kN: 18.128145205186744
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717507
  total_cost: 5.679888698074426
- m_c: 10.0
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052601
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.691885817350012
- m_c: 31.622776601683793
  b_c: 100.0
  velocity_rmse_mm_s: 173.80143492520858
  velocity_rmse_adjusted_mm_s: 586.8890371943272
  force_violation_rms_kN: 2.9993997426780665
  force_violation_peak_kN: 9.320739604751088
  time_out_of_band_frac: 0.6550473970364555
  valve_rms_V: 6.899111176587098
  total_cost: 22.215244222858118
- m_c: 31.622776601683793
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 172.9701534886529
  velocity_rmse_adjusted_mm_s: 534.2213126554807
  force_violation_rms_kN: 2.9529937239212245
  force_violation_peak_kN: 8.707109999350614
  time_out_of_band_frac: 0.6536830140084744
  valve_rms_V: 6.831059379794369
  total_cost: 22.063765738764843
- m_c: 31.622776601683793
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 169.03755490778454
  velocity_rmse_adjusted_mm_s: 452.0112186792604
  force_violation_rms_kN: 2.8499145429763986
  force_violation_peak_kN: 8.438288315469414
  time_out_of_band_frac: 0.6470170542637556
  valve_rms_V: 6.674222270349431
  total_cost: 21.70242888508126
- m_c: 31.622776601683793
  b_c: 562.341325190349
  velocity_rmse_mm_s: 161.1353154469141
  velocity_rmse_adjusted_mm_s: 328.5560348400184
  force_violation_rms_kN: 2.6584661288126585
  force_violation_peak_kN: 7.636972541315868
  time_out_of_band_frac: 0.6357152600309401
  valve_rms_V: 6.4194790103711945
  total_cost: 21.022306054817133
- m_c: 31.622776601683793
  b_c: 1000.0
  velocity_rmse_mm_s: 146.31326895316968
  velocity_rmse_adjusted_mm_s: 217.95530610218466
  force_violation_rms_kN: 2.380408758263471
  force_violation_peak_kN: 6.78498438073234
  time_out_of_band_frac: 0.6059073169580188
  valve_rms_V: 5.86197322551543
  total_cost: 19.569689615400524
- m_c: 31.622776601683793
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 85.71007815139886
  velocity_rmse_adjusted_mm_s: 79.4377940195076
  force_violation_rms_kN: 1.328481515202474
  force_violation_peak_kN: 4.1835156271360985
  time_out_of_band_frac: 0.4556763612780022
  valve_rms_V: 3.8502273793622805
  total_cost: 13.188752775336333
- m_c: 31.622776601683793
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 14.24514645883422
  velocity_rmse_adjusted_mm_s: 8.111394589733912
  force_violation_rms_kN: 0.20224033310678052
  force_violation_peak_kN: 1.134751249525169
  time_out_of_band_frac: 0.34359357911002036
  valve_rms_V: 1.4452560838707023
  total_cost: 5.605591160844594
- m_c: 31.622776601683793
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 12.593073165665315
  velocity_rmse_adjusted_mm_s: 4.516221042090364
  force_violation_rms_kN: 0.2046090456904382
  force_violation_peak_kN: 1.050472164394146
  time_out_of_band_frac: 0.35771673148804367
  valve_rms_V: 1.3844004103567236
  total_cost: 5.539950634817459
- m_c: 31.622776601683793
  b_c: 10000.0
  velocity_rmse_mm_s: 11.658552034308043
  velocity_rmse_adjusted_mm_s: 2.96217063767712
  force_violation_rms_kN: 0.21845835266150004
  force_violation_peak_kN: 1.065530362242557
  time_out_of_band_frac: 0.36942859229595726
  valve_rms_V: 1.3666968609426986
  total_cost: 5.689442061522869
- m_c: 31.622776601683793
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 11.13841968426482
  velocity_rmse_adjusted_mm_s: 1.902900935088147
  force_violation_rms_kN: 0.2595093788646897
  force_violation_peak_kN: 0.9058426641406686
  time_out_of_band_frac: 0.39993028524945773
  valve_rms_V: 1.3581502014995632
  total_cost: 5.621946351581142
- m_c: 31.622776601683793
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 10.829914960961814
  velocity_rmse_adjusted_mm_s: 1.51070020575765
  force_violation_rms_kN: 0.3722955986404554
  force_violation_peak_kN: 1.2539495752572702
  time_out_of_band_frac: 0.42567364347357073
  valve_rms_V: 1.3505353738892671
  total_cost: 5.513185329496847
- m_c: 31.622776601683793
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.416337569908436
  velocity_rmse_adjusted_mm_s: 1.222572681306475
  force_violation_rms_kN: 0.5848363203630642
  force_violation_peak_kN: 1.6315638037364664
  time_out_of_band_frac: 0.4583801417112299
  valve_rms_V: 1.3397961570659942
  total_cost: 5.437120541902202
- m_c: 31.622776601683793
  b_c: 100000.0
  velocity_rmse_mm_s: 9.797631128981166
  velocity_rmse_adjusted_mm_s: 1.0392132411716986
  force_violation_rms_kN: 0.9518086495812261
  force_violation_peak_kN: 2.6077507855847886
  time_out_of_band_frac: 0.4772688157894737
  valve_rms_V: 1.3225177938349193
  total_cost: 5.474473780387985
- m_c: 31.622776601683793
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.899206294131014
  velocity_rmse_adjusted_mm_s: 0.9269673312970217
  force_violation_rms_kN: 1.5291643639868375
  force_violation_peak_kN: 3.970911727219907
  time_out_of_band_frac: 0.48886855327868856
  valve_rms_V: 1.296969974311981
  total_cost: 5.711785184368946
- m_c: 31.622776601683793
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.704178069255283
  velocity_rmse_adjusted_mm_s: 0.8295920258704279
  force_violation_rms_kN: 2.352833222196959
  force_violation_peak_kN: 5.469769949618163
  time_out_of_band_frac: 0.48824100000000004
  valve_rms_V: 1.264122373045516
  total_cost: 6.094692141064672
- m_c: 31.622776601683793
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.290700488470789
  velocity_rmse_adjusted_mm_s: 0.7766871868276185
  force_violation_rms_kN: 3.405500575960501
  force_violation_peak_kN: 7.506956356693306
  time_out_of_band_frac: 0.476491
  valve_rms_V: 1.2289075749110727
  total_cost: 6.4210792840517135
- m_c: 31.622776601683793
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.828111461849104
  velocity_rmse_adjusted_mm_s: 0.7475234453052394
  force_violation_rms_kN: 4.601603991708365
  force_violation_peak_kN: 9.704326241845672
  time_out_of_band_frac: 0.469978
  valve_rms_V: 1.198486964802827
  total_cost: 6.507510369632132
- m_c: 31.622776601683793
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.5065813334340934
  velocity_rmse_adjusted_mm_s: 0.7348092038808812
  force_violation_rms_kN: 5.811199361546512
  force_violation_peak_kN: 11.881775394266047
  time_out_of_band_frac: 0.47491
  valve_rms_V: 1.1781201814407736
  total_cost: 6.338442451319057
- m_c: 31.622776601683793
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4552991713489707
  velocity_rmse_adjusted_mm_s: 0.7313910878377693
  force_violation_rms_kN: 6.910916956813724
  force_violation_peak_kN: 13.910523697136925
  time_out_of_band_frac: 0.48127849999999994
  valve_rms_V: 1.1685597579725862
  total_cost: 6.054187569961925
- m_c: 31.622776601683793
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7110875858372687
  velocity_rmse_adjusted_mm_s: 0.7326260069874286
  force_violation_rms_kN: 7.8243983189043975
  force_violation_peak_kN: 15.650447568510176
  time_out_of_band_frac: 0.486719
  valve_rms_V: 1.1679106645025783
  total_cost: 5.819678045955157
- m_c: 31.622776601683793
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2289642096907423
  velocity_rmse_adjusted_mm_s: 0.735618770732488
  force_violation_rms_kN: 8.423313175267454
  force_violation_peak_kN: 16.8043196887546
  time_out_of_band_frac: 0.4893995
  valve_rms_V: 1.1707904316534128
  total_cost: 5.694934490704627
- m_c: 31.622776601683793
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584984469421246
  velocity_rmse_adjusted_mm_s: 0.7378943776222058
  force_violation_rms_kN: 8.781018602209393
  force_violation_peak_kN: 17.471876053413556
  time_out_of_band_frac: 0.49082899999999996
  valve_rms_V: 1.1736823295426664
  total_cost: 5.6602348691764455
- m_c: 31.622776601683793
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.827603244021453
  velocity_rmse_adjusted_mm_s: 0.7395963352837852
  force_violation_rms_kN: 8.998483890735539
  force_violation_peak_kN: 17.88722992052625
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759753046451193
  total_cost: 5.665791208878495
- m_c: 31.622776601683793
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779422732
  velocity_rmse_adjusted_mm_s: 0.740769078389983
  force_violation_rms_kN: 9.124729075143007
  force_violation_peak_kN: 18.128145205186744
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717507
  total_cost: 5.679886698074188
- m_c: 31.622776601683793
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052601
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.6918838173497734
- m_c: 100.0
  b_c: 100.0
  velocity_rmse_mm_s: 144.46060182950063
  velocity_rmse_adjusted_mm_s: 452.94319593887485
  force_violation_rms_kN: 3.7047024231545698
  force_violation_peak_kN: 10.552525614107775
  time_out_of_band_frac: 0.6484456525104596
  valve_rms_V: 6.4665694807086345
  total_cost: 22.362517054940486
- m_c: 100.0
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 143.90111938122038
  velocity_rmse_adjusted_mm_s: 435.8435527650892
  force_violation_rms_kN: 3.667223458499239
  force_violation_peak_kN: 10.376752067587166
  time_out_of_band_frac: 0.6477136533677986
  valve_rms_V: 6.429022272583783
  total_cost: 22.301755330063315
- m_c: 100.0
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 142.73195555338123
  velocity_rmse_adjusted_mm_s: 390.1017917937674
  force_violation_rms_kN: 3.6259839465738084
  force_violation_peak_kN: 10.08796477858526
  time_out_of_band_frac: 0.6471115313225403
  valve_rms_V: 6.366250806897694
  total_cost: 22.180548366554248
- m_c: 100.0
  b_c: 562.341325190349
  velocity_rmse_mm_s: 139.30201311268033
  velocity_rmse_adjusted_mm_s: 343.1742271355908
  force_violation_rms_kN: 3.4979685880129194
  force_violation_peak_kN: 9.86256819042153
  time_out_of_band_frac: 0.6415625273927514
  valve_rms_V: 6.217903809249894
  total_cost: 21.86428654902038
- m_c: 100.0
  b_c: 1000.0
  velocity_rmse_mm_s: 133.04995947660117
  velocity_rmse_adjusted_mm_s: 272.62191663123264
  force_violation_rms_kN: 3.2985131127656344
  force_violation_peak_kN: 9.250488171663676
  time_out_of_band_frac: 0.6332136952493219
  valve_rms_V: 5.959790219791587
  total_cost: 21.250361794528935
- m_c: 100.0
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 116.32378068093094
  velocity_rmse_adjusted_mm_s: 174.35265413886168
  force_violation_rms_kN: 2.8150773777392453
  force_violation_peak_kN: 7.9000098216707695
  time_out_of_band_frac: 0.6001581484957706
  valve_rms_V: 5.321240980091467
  total_cost: 19.533063610873523
- m_c: 100.0
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 81.78905968944821
  velocity_rmse_adjusted_mm_s: 74.09779576130957
  force_violation_rms_kN: 1.9342809057535277
  force_violation_peak_kN: 5.339309784092916
  time_out_of_band_frac: 0.5309642261551253
  valve_rms_V: 4.0375150092095
  total_cost: 15.902732827445211
- m_c: 100.0
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 14.037748861840898
  velocity_rmse_adjusted_mm_s: 6.01576192957263
  force_violation_rms_kN: 0.24660573338642863
  force_violation_peak_kN: 1.2182661343464758
  time_out_of_band_frac: 0.3658082973856209
  valve_rms_V: 1.4586346667846897
  total_cost: 6.079803254219801
- m_c: 100.0
  b_c: 10000.0
  velocity_rmse_mm_s: 11.47305861831292
  velocity_rmse_adjusted_mm_s: 2.8536223018963476
  force_violation_rms_kN: 0.2113732873909077
  force_violation_peak_kN: 1.1939310502310372
  time_out_of_band_frac: 0.37160049437519005
  valve_rms_V: 1.3670328506655784
  total_cost: 5.716959913139784
- m_c: 100.0
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 11.145026437422253
  velocity_rmse_adjusted_mm_s: 1.9479095587243922
  force_violation_rms_kN: 0.2625594621540063
  force_violation_peak_kN: 1.0161229446664064
  time_out_of_band_frac: 0.39973978524945764
  valve_rms_V: 1.3584589345314968
  total_cost: 5.618271610579286
- m_c: 100.0
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 10.834326227311914
  velocity_rmse_adjusted_mm_s: 1.487170207361206
  force_violation_rms_kN: 0.3738627699659135
  force_violation_peak_kN: 1.3101035699164223
  time_out_of_band_frac: 0.4255481434735707
  valve_rms_V: 1.3505735260306535
  total_cost: 5.508801999164767
- m_c: 100.0
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.417944118264764
  velocity_rmse_adjusted_mm_s: 1.201939940531276
  force_violation_rms_kN: 0.5856106220038718
  force_violation_peak_kN: 1.6574958877447579
  time_out_of_band_frac: 0.4579226417112299
  valve_rms_V: 1.3398064918230614
  total_cost: 5.4336640078919185
- m_c: 100.0
  b_c: 100000.0
  velocity_rmse_mm_s: 9.798312370620033
  velocity_rmse_adjusted_mm_s: 1.0291055820938104
  force_violation_rms_kN: 0.9522164878166219
  force_violation_peak_kN: 2.619052416475725
  time_out_of_band_frac: 0.4770353157894736
  valve_rms_V: 1.322532303476849
  total_cost: 5.472756648925435
- m_c: 100.0
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.899390085953224
  velocity_rmse_adjusted_mm_s: 0.9242483728171461
  force_violation_rms_kN: 1.5293394897561183
  force_violation_peak_kN: 3.974757378552447
  time_out_of_band_frac: 0.4888240532786885
  valve_rms_V: 1.296978517948227
  total_cost: 5.711297999298063
- m_c: 100.0
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.704196859435062
  velocity_rmse_adjusted_mm_s: 0.8293695315457854
  force_violation_rms_kN: 2.3528740943279742
  force_violation_peak_kN: 5.470578039066282
  time_out_of_band_frac: 0.488249
  valve_rms_V: 1.2641239819159884
  total_cost: 6.0946379424021675
- m_c: 100.0
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.290692726930611
  velocity_rmse_adjusted_mm_s: 0.7766614088393929
  force_violation_rms_kN: 3.405503841782097
  force_violation_peak_kN: 7.506985309478881
  time_out_of_band_frac: 0.4765005
  valve_rms_V: 1.2289076383187143
  total_cost: 6.421069192797949
- m_c: 100.0
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.828109568697019
  velocity_rmse_adjusted_mm_s: 0.7475211152746156
  force_violation_rms_kN: 4.601604218397062
  force_violation_peak_kN: 9.704327617586555
  time_out_of_band_frac: 0.46997749999999994
  valve_rms_V: 1.198486950841743
  total_cost: 6.5075094058403815
- m_c: 100.0
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.506581333410744
  velocity_rmse_adjusted_mm_s: 0.734809203851888
  force_violation_rms_kN: 5.811199361568393
  force_violation_peak_kN: 11.881775394320098
  time_out_of_band_frac: 0.47491
  valve_rms_V: 1.178120181440493
  total_cost: 6.338441251313655
- m_c: 100.0
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4552991713489707
  velocity_rmse_adjusted_mm_s: 0.7313910878377693
  force_violation_rms_kN: 6.9109169568137245
  force_violation_peak_kN: 13.910523697136927
  time_out_of_band_frac: 0.48127849999999994
  valve_rms_V: 1.1685597579725862
  total_cost: 6.05418636996189
- m_c: 100.0
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7110875858372687
  velocity_rmse_adjusted_mm_s: 0.7326260069874286
  force_violation_rms_kN: 7.8243983189043975
  force_violation_peak_kN: 15.650447568510176
  time_out_of_band_frac: 0.486719
  valve_rms_V: 1.1679106645025783
  total_cost: 5.8196768459551205
- m_c: 100.0
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2289642096907423
  velocity_rmse_adjusted_mm_s: 0.735618770732488
  force_violation_rms_kN: 8.423313175267454
  force_violation_peak_kN: 16.8043196887546
  time_out_of_band_frac: 0.4893995
  valve_rms_V: 1.1707904316534128
  total_cost: 5.694933290704592
- m_c: 100.0
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584984469421246
  velocity_rmse_adjusted_mm_s: 0.7378943776222058
  force_violation_rms_kN: 8.781018602209393
  force_violation_peak_kN: 17.471876053413556
  time_out_of_band_frac: 0.49082899999999996
  valve_rms_V: 1.1736823295426664
  total_cost: 5.660233669176409
- m_c: 100.0
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.827603244021453
  velocity_rmse_adjusted_mm_s: 0.7395963352837852
  force_violation_rms_kN: 8.998483890735539
  force_violation_peak_kN: 17.88722992052625
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759753046451193
  total_cost: 5.665790008878458
- m_c: 100.0
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779422732
  velocity_rmse_adjusted_mm_s: 0.740769078389983
  force_violation_rms_kN: 9.124729075143007
  force_violation_peak_kN: 18.128145205186744
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717507
  total_cost: 5.679885498074152
- m_c: 100.0
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052601
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.691882617349738
- m_c: 316.2277660168379
  b_c: 100.0
  velocity_rmse_mm_s: 120.0293011971304
  velocity_rmse_adjusted_mm_s: 266.9390429870916
  force_violation_rms_kN: 4.489011995835501
  force_violation_peak_kN: 12.931591801057666
  time_out_of_band_frac: 0.6584729698310849
  valve_rms_V: 5.686527198621035
  total_cost: 22.30761678619463
- m_c: 316.2277660168379
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 118.13376598732603
  velocity_rmse_adjusted_mm_s: 251.31343397360135
  force_violation_rms_kN: 4.4199515661431175
  force_violation_peak_kN: 12.764972797667742
  time_out_of_band_frac: 0.6520824868627518
  valve_rms_V: 5.611632892090127
  total_cost: 22.055898035145255
- m_c: 316.2277660168379
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 117.40689551819324
  velocity_rmse_adjusted_mm_s: 228.3808675207053
  force_violation_rms_kN: 4.387647833562414
  force_violation_peak_kN: 12.795835822650506
  time_out_of_band_frac: 0.6507949722493417
  valve_rms_V: 5.57091383493507
  total_cost: 22.000003913982283
- m_c: 316.2277660168379
  b_c: 562.341325190349
  velocity_rmse_mm_s: 115.69992608742335
  velocity_rmse_adjusted_mm_s: 216.1375414873307
  force_violation_rms_kN: 4.3447015581504695
  force_violation_peak_kN: 12.64278710959164
  time_out_of_band_frac: 0.6466585007748565
  valve_rms_V: 5.490603702039811
  total_cost: 21.78605965763841
- m_c: 316.2277660168379
  b_c: 1000.0
  velocity_rmse_mm_s: 113.79702158048923
  velocity_rmse_adjusted_mm_s: 192.20746913064443
  force_violation_rms_kN: 4.260761937502569
  force_violation_peak_kN: 12.280380872402969
  time_out_of_band_frac: 0.6456879339586677
  valve_rms_V: 5.400396455990301
  total_cost: 21.68852117596764
- m_c: 316.2277660168379
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 106.67307506393655
  velocity_rmse_adjusted_mm_s: 158.96099603041463
  force_violation_rms_kN: 4.001624068331979
  force_violation_peak_kN: 11.439215964429737
  time_out_of_band_frac: 0.6259173576731275
  valve_rms_V: 5.111365216891139
  total_cost: 20.753823302406445
- m_c: 316.2277660168379
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 95.94354490266396
  velocity_rmse_adjusted_mm_s: 122.37711907862995
  force_violation_rms_kN: 3.6640253071470195
  force_violation_peak_kN: 10.291743780272016
  time_out_of_band_frac: 0.6046782088090218
  valve_rms_V: 4.687397319458628
  total_cost: 19.44538279844828
- m_c: 316.2277660168379
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 71.14400225365299
  velocity_rmse_adjusted_mm_s: 66.21182466787185
  force_violation_rms_kN: 2.8282766014814404
  force_violation_peak_kN: 8.06336230515422
  time_out_of_band_frac: 0.5358369423054243
  valve_rms_V: 3.732867082098817
  total_cost: 15.880254579027218
- m_c: 316.2277660168379
  b_c: 10000.0
  velocity_rmse_mm_s: 23.610868730687425
  velocity_rmse_adjusted_mm_s: 13.207863233915884
  force_violation_rms_kN: 0.858845639349022
  force_violation_peak_kN: 3.28648060693019
  time_out_of_band_frac: 0.3900700723768432
  valve_rms_V: 1.8460998362115943
  total_cost: 7.74546745236438
- m_c: 316.2277660168379
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 11.329747042286677
  velocity_rmse_adjusted_mm_s: 2.5012387775168867
  force_violation_rms_kN: 0.2811670240068438
  force_violation_peak_kN: 1.2951494237385206
  time_out_of_band_frac: 0.4002769240780911
  valve_rms_V: 1.3632178020097248
  total_cost: 5.636867212182506
- m_c: 316.2277660168379
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 10.88898350528014
  velocity_rmse_adjusted_mm_s: 1.6421767914961976
  force_violation_rms_kN: 0.38165738680404077
  force_violation_peak_kN: 1.5160496733548279
  time_out_of_band_frac: 0.4255721434735706
  valve_rms_V: 1.3521037383291725
  total_cost: 5.515635148223787
- m_c: 316.2277660168379
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.439487836731143
  velocity_rmse_adjusted_mm_s: 1.2368865714559496
  force_violation_rms_kN: 0.5891802519697658
  force_violation_peak_kN: 1.7677052979044232
  time_out_of_band_frac: 0.4578191417112299
  valve_rms_V: 1.3404239357215704
  total_cost: 5.435029317698545
- m_c: 316.2277660168379
  b_c: 100000.0
  velocity_rmse_mm_s: 9.80799750147371
  velocity_rmse_adjusted_mm_s: 1.0329641623748236
  force_violation_rms_kN: 0.954087086119656
  force_violation_peak_kN: 2.6623697945426703
  time_out_of_band_frac: 0.47694631578947366
  valve_rms_V: 1.3228195401116554
  total_cost: 5.472396357721539
- m_c: 316.2277660168379
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.90255654838621
  velocity_rmse_adjusted_mm_s: 0.9205359929444643
  force_violation_rms_kN: 1.5303850482360246
  force_violation_peak_kN: 3.996099855680545
  time_out_of_band_frac: 0.4886480532786885
  valve_rms_V: 1.2970823037314454
  total_cost: 5.710658407538842
- m_c: 316.2277660168379
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.7048648340643
  velocity_rmse_adjusted_mm_s: 0.8281879007265771
  force_violation_rms_kN: 2.3533862210931455
  force_violation_peak_kN: 5.479489346835892
  time_out_of_band_frac: 0.488193
  valve_rms_V: 1.2641525453745077
  total_cost: 6.094289648238186
- m_c: 316.2277660168379
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.290739842242833
  velocity_rmse_adjusted_mm_s: 0.7763322212951808
  force_violation_rms_kN: 3.4056814156444415
  force_violation_peak_kN: 7.509104406135322
  time_out_of_band_frac: 0.4764045
  valve_rms_V: 1.2289129309027311
  total_cost: 6.421003663742019
- m_c: 316.2277660168379
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.828091564822459
  velocity_rmse_adjusted_mm_s: 0.7474634783202907
  force_violation_rms_kN: 4.601639998189001
  force_violation_peak_kN: 9.70464334075989
  time_out_of_band_frac: 0.4699695
  valve_rms_V: 1.198487589760529
  total_cost: 6.507497694976236
- m_c: 316.2277660168379
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.506578869388502
  velocity_rmse_adjusted_mm_s: 0.7348010488358641
  force_violation_rms_kN: 5.811201973492586
  force_violation_peak_kN: 11.881775734815845
  time_out_of_band_frac: 0.4749105
  valve_rms_V: 1.1781201992200117
  total_cost: 6.338432585866451
- m_c: 316.2277660168379
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.455294738220673
  velocity_rmse_adjusted_mm_s: 0.731386980633867
  force_violation_rms_kN: 6.9109170472000025
  force_violation_peak_kN: 13.910532821935044
  time_out_of_band_frac: 0.481278
  valve_rms_V: 1.1685597587192784
  total_cost: 6.054184601703621
- m_c: 316.2277660168379
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7110875858232646
  velocity_rmse_adjusted_mm_s: 0.7326260069790982
  force_violation_rms_kN: 7.82439831892123
  force_violation_peak_kN: 15.650447568544392
  time_out_of_band_frac: 0.486719
  valve_rms_V: 1.167910664502594
  total_cost: 5.819676445951143
- m_c: 316.2277660168379
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2289642096907425
  velocity_rmse_adjusted_mm_s: 0.735618770732488
  force_violation_rms_kN: 8.423313175267456
  force_violation_peak_kN: 16.804319688754603
  time_out_of_band_frac: 0.4893995
  valve_rms_V: 1.1707904316534128
  total_cost: 5.694932890704579
- m_c: 316.2277660168379
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584984469421246
  velocity_rmse_adjusted_mm_s: 0.7378943776222058
  force_violation_rms_kN: 8.781018602209393
  force_violation_peak_kN: 17.471876053413556
  time_out_of_band_frac: 0.49082899999999996
  valve_rms_V: 1.1736823295426664
  total_cost: 5.660233269176397
- m_c: 316.2277660168379
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.827603244021453
  velocity_rmse_adjusted_mm_s: 0.7395963352837852
  force_violation_rms_kN: 8.998483890735539
  force_violation_peak_kN: 17.88722992052625
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759753046451193
  total_cost: 5.6657896088784465
- m_c: 316.2277660168379
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779422732
  velocity_rmse_adjusted_mm_s: 0.740769078389983
  force_violation_rms_kN: 9.124729075143007
  force_violation_peak_kN: 18.128145205186744
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717507
  total_cost: 5.6798850980741395
- m_c: 316.2277660168379
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052601
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.691882217349725
- m_c: 1000.0
  b_c: 100.0
  velocity_rmse_mm_s: 89.78434319931388
  velocity_rmse_adjusted_mm_s: 112.30846882236361
  force_violation_rms_kN: 4.950482830761696
  force_violation_peak_kN: 14.190043916597443
  time_out_of_band_frac: 0.6473934007473876
  valve_rms_V: 4.470891295443351
  total_cost: 20.69639923695079
- m_c: 1000.0
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 89.35839785847082
  velocity_rmse_adjusted_mm_s: 110.85680814049283
  force_violation_rms_kN: 4.945441188526354
  force_violation_peak_kN: 14.399859451829048
  time_out_of_band_frac: 0.644090204117919
  valve_rms_V: 4.448861133616383
  total_cost: 20.65783612468316
- m_c: 1000.0
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 88.47417340209367
  velocity_rmse_adjusted_mm_s: 109.66887823916684
  force_violation_rms_kN: 4.929478236675243
  force_violation_peak_kN: 14.523108780707739
  time_out_of_band_frac: 0.6431895461916287
  valve_rms_V: 4.409065682434269
  total_cost: 20.513713629599465
- m_c: 1000.0
  b_c: 562.341325190349
  velocity_rmse_mm_s: 87.49938925749761
  velocity_rmse_adjusted_mm_s: 106.97022460595099
  force_violation_rms_kN: 4.89942564685901
  force_violation_peak_kN: 14.210017157651746
  time_out_of_band_frac: 0.6362881857369286
  valve_rms_V: 4.364897940404443
  total_cost: 20.312546755379238
- m_c: 1000.0
  b_c: 1000.0
  velocity_rmse_mm_s: 85.33148203007676
  velocity_rmse_adjusted_mm_s: 93.43473283704509
  force_violation_rms_kN: 4.79969028920093
  force_violation_peak_kN: 14.035977625194356
  time_out_of_band_frac: 0.6327033051174191
  valve_rms_V: 4.26026171657831
  total_cost: 19.95870516121386
- m_c: 1000.0
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 82.20910485461093
  velocity_rmse_adjusted_mm_s: 82.91876481983705
  force_violation_rms_kN: 4.6441653425363585
  force_violation_peak_kN: 13.293706336211894
  time_out_of_band_frac: 0.623605794542605
  valve_rms_V: 4.139125880182252
  total_cost: 19.462233548586727
- m_c: 1000.0
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 75.43694371258549
  velocity_rmse_adjusted_mm_s: 68.54673153054345
  force_violation_rms_kN: 4.3035899686933625
  force_violation_peak_kN: 12.244244741285552
  time_out_of_band_frac: 0.5971065179526622
  valve_rms_V: 3.8690920998509197
  total_cost: 18.239977238339524
- m_c: 1000.0
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 65.71071023900386
  velocity_rmse_adjusted_mm_s: 54.28071533715359
  force_violation_rms_kN: 3.872853196581369
  force_violation_peak_kN: 11.193905204575467
  time_out_of_band_frac: 0.5608418501951156
  valve_rms_V: 3.502995371230475
  total_cost: 16.343273185955617
- m_c: 1000.0
  b_c: 10000.0
  velocity_rmse_mm_s: 50.777956517694626
  velocity_rmse_adjusted_mm_s: 35.51970365232657
  force_violation_rms_kN: 3.1716905928159544
  force_violation_peak_kN: 9.033085263648973
  time_out_of_band_frac: 0.5093632702761123
  valve_rms_V: 2.926322904930489
  total_cost: 13.635611096386347
- m_c: 1000.0
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 26.262252783132954
  velocity_rmse_adjusted_mm_s: 14.448548646757015
  force_violation_rms_kN: 1.640058248354307
  force_violation_peak_kN: 5.591274187070372
  time_out_of_band_frac: 0.4107464096844396
  valve_rms_V: 1.9686957676366046
  total_cost: 8.435871559786577
- m_c: 1000.0
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 11.65127249527055
  velocity_rmse_adjusted_mm_s: 3.7753900181930895
  force_violation_rms_kN: 0.5376592078361334
  force_violation_peak_kN: 2.4490481583700063
  time_out_of_band_frac: 0.4007018651564185
  valve_rms_V: 1.387518874327576
  total_cost: 5.525345662229036
- m_c: 1000.0
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.521788051013932
  velocity_rmse_adjusted_mm_s: 1.4283411822250225
  force_violation_rms_kN: 0.6068923805937958
  force_violation_peak_kN: 2.387575288091422
  time_out_of_band_frac: 0.4568920555555556
  valve_rms_V: 1.342762497932804
  total_cost: 5.442914953416059
- m_c: 1000.0
  b_c: 100000.0
  velocity_rmse_mm_s: 9.847335627547585
  velocity_rmse_adjusted_mm_s: 1.0767562318283974
  force_violation_rms_kN: 0.9615138970103613
  force_violation_peak_kN: 2.8334522980355543
  time_out_of_band_frac: 0.4771463157894737
  valve_rms_V: 1.3239567684408373
  total_cost: 5.477474685816264
- m_c: 1000.0
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.918140100117713
  velocity_rmse_adjusted_mm_s: 0.92932112945049
  force_violation_rms_kN: 1.53431682323809
  force_violation_peak_kN: 4.078959824008818
  time_out_of_band_frac: 0.4887055532786886
  valve_rms_V: 1.2975066166284859
  total_cost: 5.712960847223417
- m_c: 1000.0
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.709690571265182
  velocity_rmse_adjusted_mm_s: 0.8312190578673665
  force_violation_rms_kN: 2.3554759069838855
  force_violation_peak_kN: 5.5161711074183355
  time_out_of_band_frac: 0.488019
  valve_rms_V: 1.2642854148875968
  total_cost: 6.094905438918672
- m_c: 1000.0
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.291798169211263
  velocity_rmse_adjusted_mm_s: 0.7766137780966939
  force_violation_rms_kN: 3.4067053119424044
  force_violation_peak_kN: 7.521466537222377
  time_out_of_band_frac: 0.47623850000000006
  valve_rms_V: 1.2289474165690286
  total_cost: 6.421118809029454
- m_c: 1000.0
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.828207552737907
  velocity_rmse_adjusted_mm_s: 0.7473193963283308
  force_violation_rms_kN: 4.602075461228852
  force_violation_peak_kN: 9.708231763975018
  time_out_of_band_frac: 0.46991999999999995
  valve_rms_V: 1.1984958219004034
  total_cost: 6.507542922235641
- m_c: 1000.0
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.5065620381807525
  velocity_rmse_adjusted_mm_s: 0.7347378238669887
  force_violation_rms_kN: 5.811341760161189
  force_violation_peak_kN: 11.882669918726947
  time_out_of_band_frac: 0.4749075
  valve_rms_V: 1.1781221059837856
  total_cost: 6.338435715264313
- m_c: 1000.0
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4553155933660107
  velocity_rmse_adjusted_mm_s: 0.731414971543855
  force_violation_rms_kN: 6.910942795600847
  force_violation_peak_kN: 13.910593109472165
  time_out_of_band_frac: 0.4812759999999999
  valve_rms_V: 1.1685601210926109
  total_cost: 6.054197406704798
- m_c: 1000.0
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.711095151407954
  velocity_rmse_adjusted_mm_s: 0.7326394651737435
  force_violation_rms_kN: 7.824400042038901
  force_violation_peak_kN: 15.650443339835697
  time_out_of_band_frac: 0.4867275
  valve_rms_V: 1.1679107191372156
  total_cost: 5.819678635128792
- m_c: 1000.0
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.228966181153174
  velocity_rmse_adjusted_mm_s: 0.735619506272614
  force_violation_rms_kN: 8.423313107077806
  force_violation_peak_kN: 16.80431676209004
  time_out_of_band_frac: 0.4893965
  valve_rms_V: 1.1707904228635768
  total_cost: 5.694934013762247
- m_c: 1000.0
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584984469370739
  velocity_rmse_adjusted_mm_s: 0.7378943776196231
  force_violation_rms_kN: 8.78101860221633
  force_violation_peak_kN: 17.471876053428133
  time_out_of_band_frac: 0.49082899999999996
  valve_rms_V: 1.1736823295427392
  total_cost: 5.660233669176026
- m_c: 1000.0
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.827603244021453
  velocity_rmse_adjusted_mm_s: 0.739596335283785
  force_violation_rms_kN: 8.998483890735539
  force_violation_peak_kN: 17.88722992052625
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759753046451196
  total_cost: 5.665790008878458
- m_c: 1000.0
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779422732
  velocity_rmse_adjusted_mm_s: 0.740769078389983
  force_violation_rms_kN: 9.124729075143007
  force_violation_peak_kN: 18.128145205186744
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717507
  total_cost: 5.679885498074152
- m_c: 1000.0
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052601
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.691882617349738
- m_c: 3162.2776601683795
  b_c: 100.0
  velocity_rmse_mm_s: 53.7950586729327
  velocity_rmse_adjusted_mm_s: 41.46537609952344
  force_violation_rms_kN: 4.639299871685129
  force_violation_peak_kN: 12.954693307035063
  time_out_of_band_frac: 0.593834077651902
  valve_rms_V: 3.0580262875388593
  total_cost: 15.157182421951138
- m_c: 3162.2776601683795
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 53.69600639112017
  velocity_rmse_adjusted_mm_s: 39.94846848156995
  force_violation_rms_kN: 4.631422935153898
  force_violation_peak_kN: 12.756693905819793
  time_out_of_band_frac: 0.5903773619287884
  valve_rms_V: 3.054354656338534
  total_cost: 15.12447148259297
- m_c: 3162.2776601683795
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 53.459977226110055
  velocity_rmse_adjusted_mm_s: 37.51121607934159
  force_violation_rms_kN: 4.613967743615941
  force_violation_peak_kN: 12.730499809204671
  time_out_of_band_frac: 0.5840616573719912
  valve_rms_V: 3.043425753311677
  total_cost: 15.072075983467306
- m_c: 3162.2776601683795
  b_c: 562.341325190349
  velocity_rmse_mm_s: 52.958415808544736
  velocity_rmse_adjusted_mm_s: 35.73111988252498
  force_violation_rms_kN: 4.598511313450005
  force_violation_peak_kN: 12.777610537619132
  time_out_of_band_frac: 0.5731025518983321
  valve_rms_V: 3.0200974907941416
  total_cost: 14.97764646462982
- m_c: 3162.2776601683795
  b_c: 1000.0
  velocity_rmse_mm_s: 52.07174556828289
  velocity_rmse_adjusted_mm_s: 33.42106208260458
  force_violation_rms_kN: 4.552239773386248
  force_violation_peak_kN: 12.728535854070646
  time_out_of_band_frac: 0.5644146697503057
  valve_rms_V: 2.9767792272674867
  total_cost: 14.729118399071908
- m_c: 3162.2776601683795
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 50.636151968981395
  velocity_rmse_adjusted_mm_s: 29.5764143181897
  force_violation_rms_kN: 4.449629528302017
  force_violation_peak_kN: 12.328622582811292
  time_out_of_band_frac: 0.5509613971085892
  valve_rms_V: 2.90292029225639
  total_cost: 14.415186844413965
- m_c: 3162.2776601683795
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 48.78067676672738
  velocity_rmse_adjusted_mm_s: 27.38570109772885
  force_violation_rms_kN: 4.337809530641273
  force_violation_peak_kN: 12.169454016844293
  time_out_of_band_frac: 0.5415314623188259
  valve_rms_V: 2.8309660995378776
  total_cost: 14.089490797412276
- m_c: 3162.2776601683795
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 45.02187552726173
  velocity_rmse_adjusted_mm_s: 25.119069590425635
  force_violation_rms_kN: 4.055230579775249
  force_violation_peak_kN: 11.769939766305045
  time_out_of_band_frac: 0.523226660063333
  valve_rms_V: 2.681814700263502
  total_cost: 13.14656078544192
- m_c: 3162.2776601683795
  b_c: 10000.0
  velocity_rmse_mm_s: 38.902218163638096
  velocity_rmse_adjusted_mm_s: 18.913459802604557
  force_violation_rms_kN: 3.518045916481134
  force_violation_peak_kN: 9.943891209116332
  time_out_of_band_frac: 0.4951731248454643
  valve_rms_V: 2.4510046626592223
  total_cost: 11.689853878583742
- m_c: 3162.2776601683795
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 30.78289566782717
  velocity_rmse_adjusted_mm_s: 13.586991372769905
  force_violation_rms_kN: 2.767154641271029
  force_violation_peak_kN: 8.656564833793825
  time_out_of_band_frac: 0.457722386214442
  valve_rms_V: 2.1352505332271003
  total_cost: 9.85691339885594
- m_c: 3162.2776601683795
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 18.317493192304
  velocity_rmse_adjusted_mm_s: 6.8866612148895
  force_violation_rms_kN: 1.5369646441661706
  force_violation_peak_kN: 5.882334602824748
  time_out_of_band_frac: 0.4107592121212121
  valve_rms_V: 1.6538545024381555
  total_cost: 6.997849955002785
- m_c: 3162.2776601683795
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 11.457992751647446
  velocity_rmse_adjusted_mm_s: 2.806164860001428
  force_violation_rms_kN: 0.8424030608305677
  force_violation_peak_kN: 3.7085083034830713
  time_out_of_band_frac: 0.4336817222222223
  valve_rms_V: 1.3856493416463667
  total_cost: 5.5476893625037205
- m_c: 3162.2776601683795
  b_c: 100000.0
  velocity_rmse_mm_s: 9.982858796340997
  velocity_rmse_adjusted_mm_s: 1.274842040034679
  force_violation_rms_kN: 0.9992436522368476
  force_violation_peak_kN: 3.56602441339037
  time_out_of_band_frac: 0.4774869737118823
  valve_rms_V: 1.328978186883383
  total_cost: 5.499579259903165
- m_c: 3162.2776601683795
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.968011766654568
  velocity_rmse_adjusted_mm_s: 0.9665385900365813
  force_violation_rms_kN: 1.5494945698385763
  force_violation_peak_kN: 4.381857148413413
  time_out_of_band_frac: 0.4891530532786885
  valve_rms_V: 1.2990740854084126
  total_cost: 5.723091759828403
- m_c: 3162.2776601683795
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.726816229013021
  velocity_rmse_adjusted_mm_s: 0.8439400227909869
  force_violation_rms_kN: 2.3628540390575985
  force_violation_peak_kN: 5.649603700071179
  time_out_of_band_frac: 0.48766750000000003
  valve_rms_V: 1.264731433962527
  total_cost: 6.098943443752209
- m_c: 3162.2776601683795
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.296989946647175
  velocity_rmse_adjusted_mm_s: 0.7805786444858449
  force_violation_rms_kN: 3.410321228386076
  force_violation_peak_kN: 7.565334138523294
  time_out_of_band_frac: 0.476015
  valve_rms_V: 1.2290661313878026
  total_cost: 6.422718802436703
- m_c: 3162.2776601683795
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.82954266728189
  velocity_rmse_adjusted_mm_s: 0.7483704448799007
  force_violation_rms_kN: 4.603813869419612
  force_violation_peak_kN: 9.72266228694069
  time_out_of_band_frac: 0.4698245
  valve_rms_V: 1.198528950479168
  total_cost: 6.508173808224382
- m_c: 3162.2776601683795
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.506790886653176
  velocity_rmse_adjusted_mm_s: 0.7349042890335801
  force_violation_rms_kN: 5.812139286825731
  force_violation_peak_kN: 11.88744227462942
  time_out_of_band_frac: 0.47487450000000003
  valve_rms_V: 1.1781331722892823
  total_cost: 6.338660284938221
- m_c: 3162.2776601683795
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.455310745899657
  velocity_rmse_adjusted_mm_s: 0.7313916773471576
  force_violation_rms_kN: 6.911265410065305
  force_violation_peak_kN: 13.912067796006331
  time_out_of_band_frac: 0.48125799999999996
  valve_rms_V: 1.168564241475474
  total_cost: 6.054257348798025
- m_c: 3162.2776601683795
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.711071145975753
  velocity_rmse_adjusted_mm_s: 0.7325989769008833
  force_violation_rms_kN: 7.824493151240864
  force_violation_peak_kN: 15.650770407768128
  time_out_of_band_frac: 0.486716
  valve_rms_V: 1.1679119848278825
  total_cost: 5.8196862593208145
- m_c: 3162.2776601683795
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2289839646200644
  velocity_rmse_adjusted_mm_s: 0.7356411263165028
  force_violation_rms_kN: 8.423327623238604
  force_violation_peak_kN: 16.80436593504852
  time_out_of_band_frac: 0.489396
  valve_rms_V: 1.1707906651919364
  total_cost: 5.694946935603501
- m_c: 3162.2776601683795
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584905520787322
  velocity_rmse_adjusted_mm_s: 0.737881597964991
  force_violation_rms_kN: 8.781019368966964
  force_violation_peak_kN: 17.47186857695687
  time_out_of_band_frac: 0.490828
  valve_rms_V: 1.1736823118512794
  total_cost: 5.660231091517814
- m_c: 3162.2776601683795
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.8276053640525324
  velocity_rmse_adjusted_mm_s: 0.7395990667409876
  force_violation_rms_kN: 8.998483931557232
  force_violation_peak_kN: 17.887228351782024
  time_out_of_band_frac: 0.4915735
  valve_rms_V: 1.1759752995905952
  total_cost: 5.665791337784061
- m_c: 3162.2776601683795
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721010779412165
  velocity_rmse_adjusted_mm_s: 0.7407690783891764
  force_violation_rms_kN: 9.12472907514541
  force_violation_peak_kN: 18.12814520519198
  time_out_of_band_frac: 0.4920165
  valve_rms_V: 1.1774548061717838
  total_cost: 5.679886698074432
- m_c: 3162.2776601683795
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515380362732796
  velocity_rmse_adjusted_mm_s: 0.7416133351052602
  force_violation_rms_kN: 9.195973108084804
  force_violation_peak_kN: 18.263247080987448
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.1783037207547828
  total_cost: 5.691883817349773
- m_c: 10000.0
  b_c: 100.0
  velocity_rmse_mm_s: 28.88747451209864
  velocity_rmse_adjusted_mm_s: 11.905382742218364
  force_violation_rms_kN: 3.4365167173950737
  force_violation_peak_kN: 10.340258957347688
  time_out_of_band_frac: 0.5057168878967466
  valve_rms_V: 2.1286506793744833
  total_cost: 10.45780697170052
- m_c: 10000.0
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 28.80551300524173
  velocity_rmse_adjusted_mm_s: 11.78760392057905
  force_violation_rms_kN: 3.42940564577081
  force_violation_peak_kN: 10.36692240304726
  time_out_of_band_frac: 0.5027341643863624
  valve_rms_V: 2.1252816337417024
  total_cost: 10.431507827360205
- m_c: 10000.0
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 28.67917046405008
  velocity_rmse_adjusted_mm_s: 11.631136246235315
  force_violation_rms_kN: 3.418071234022359
  force_violation_peak_kN: 10.299293424555515
  time_out_of_band_frac: 0.500828386949677
  valve_rms_V: 2.119676582564667
  total_cost: 10.394726027678512
- m_c: 10000.0
  b_c: 562.341325190349
  velocity_rmse_mm_s: 28.46345808305214
  velocity_rmse_adjusted_mm_s: 11.3472399285015
  force_violation_rms_kN: 3.4031402251722467
  force_violation_peak_kN: 10.41453290963107
  time_out_of_band_frac: 0.49676542974935195
  valve_rms_V: 2.110094374689081
  total_cost: 10.33623139782952
- m_c: 10000.0
  b_c: 1000.0
  velocity_rmse_mm_s: 28.36387520237333
  velocity_rmse_adjusted_mm_s: 10.99108190984641
  force_violation_rms_kN: 3.4435937682357665
  force_violation_peak_kN: 10.427391587220495
  time_out_of_band_frac: 0.4930074628716353
  valve_rms_V: 2.103119250033828
  total_cost: 10.317160783838379
- m_c: 10000.0
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 27.764677524988873
  velocity_rmse_adjusted_mm_s: 10.331032881510284
  force_violation_rms_kN: 3.39869303747818
  force_violation_peak_kN: 10.284736956575916
  time_out_of_band_frac: 0.4858323858344735
  valve_rms_V: 2.0743317867801894
  total_cost: 10.17235288761554
- m_c: 10000.0
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 26.615962556383284
  velocity_rmse_adjusted_mm_s: 9.282148186616842
  force_violation_rms_kN: 3.25396041809601
  force_violation_peak_kN: 10.038660288279331
  time_out_of_band_frac: 0.47501643192777054
  valve_rms_V: 2.0232233376355744
  total_cost: 9.922681305439127
- m_c: 10000.0
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 24.715910390281582
  velocity_rmse_adjusted_mm_s: 7.62122488424613
  force_violation_rms_kN: 2.94730555744694
  force_violation_peak_kN: 9.457847489833975
  time_out_of_band_frac: 0.4580643392449511
  valve_rms_V: 1.9407878060324166
  total_cost: 9.409903952396665
- m_c: 10000.0
  b_c: 10000.0
  velocity_rmse_mm_s: 22.96927798280315
  velocity_rmse_adjusted_mm_s: 6.393011891661896
  force_violation_rms_kN: 2.737945819727314
  force_violation_peak_kN: 8.83926764643252
  time_out_of_band_frac: 0.44734212388758193
  valve_rms_V: 1.8523546073968113
  total_cost: 9.033529333346523
- m_c: 10000.0
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 20.036006295522697
  velocity_rmse_adjusted_mm_s: 5.154623009781549
  force_violation_rms_kN: 2.3172057253640035
  force_violation_peak_kN: 8.115911452550362
  time_out_of_band_frac: 0.4331518501646542
  valve_rms_V: 1.7239165509946162
  total_cost: 8.178071410668721
- m_c: 10000.0
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 16.37010746560118
  velocity_rmse_adjusted_mm_s: 3.6171451865572704
  force_violation_rms_kN: 1.7193945048150276
  force_violation_peak_kN: 6.577758188884948
  time_out_of_band_frac: 0.428619152173913
  valve_rms_V: 1.577132578517829
  total_cost: 7.220416445515311
- m_c: 10000.0
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 12.161056327736778
  velocity_rmse_adjusted_mm_s: 2.302603390764406
  force_violation_rms_kN: 1.1483968708374883
  force_violation_peak_kN: 5.327484065401942
  time_out_of_band_frac: 0.4335287572347267
  valve_rms_V: 1.41363361149452
  total_cost: 5.9009235171788
- m_c: 10000.0
  b_c: 100000.0
  velocity_rmse_mm_s: 10.356509180761536
  velocity_rmse_adjusted_mm_s: 1.4874505344301452
  force_violation_rms_kN: 1.1709429095447996
  force_violation_peak_kN: 4.791455943834761
  time_out_of_band_frac: 0.47307800788643534
  valve_rms_V: 1.346838177241154
  total_cost: 5.609293877520411
- m_c: 10000.0
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 9.086205991524706
  velocity_rmse_adjusted_mm_s: 1.0304464470435404
  force_violation_rms_kN: 1.6097662068869902
  force_violation_peak_kN: 5.185883236745286
  time_out_of_band_frac: 0.49005555327868855
  valve_rms_V: 1.3038427827178558
  total_cost: 5.761520974906558
- m_c: 10000.0
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.769914918475922
  velocity_rmse_adjusted_mm_s: 0.8705499303227997
  force_violation_rms_kN: 2.3897770451160207
  force_violation_peak_kN: 6.138138057916262
  time_out_of_band_frac: 0.48753050000000003
  valve_rms_V: 1.266200353732614
  total_cost: 6.113282760163354
- m_c: 10000.0
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.3116064140966595
  velocity_rmse_adjusted_mm_s: 0.7903262214382885
  force_violation_rms_kN: 3.422759478044171
  force_violation_peak_kN: 7.723305079363943
  time_out_of_band_frac: 0.4756235
  valve_rms_V: 1.229439322989562
  total_cost: 6.428285923046356
- m_c: 10000.0
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.834358043524612
  velocity_rmse_adjusted_mm_s: 0.7519788580837552
  force_violation_rms_kN: 4.60964100817426
  force_violation_peak_kN: 9.770094418280827
  time_out_of_band_frac: 0.4697115
  valve_rms_V: 1.1986292210157568
  total_cost: 6.510696089009083
- m_c: 10000.0
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.5083156772732877
  velocity_rmse_adjusted_mm_s: 0.7361285965354721
  force_violation_rms_kN: 5.81489220017329
  force_violation_peak_kN: 11.903809312357856
  time_out_of_band_frac: 0.474846
  valve_rms_V: 1.1781688582700596
  total_cost: 6.339728992687501
- m_c: 10000.0
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4557405944455546
  velocity_rmse_adjusted_mm_s: 0.7317265648220769
  force_violation_rms_kN: 6.912530912789249
  force_violation_peak_kN: 13.917724513314338
  time_out_of_band_frac: 0.4812595
  valve_rms_V: 1.1685794762493078
  total_cost: 6.054640142971027
- m_c: 10000.0
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7111328897113323
  velocity_rmse_adjusted_mm_s: 0.7326292307837496
  force_violation_rms_kN: 7.825019726897825
  force_violation_peak_kN: 15.652744163543757
  time_out_of_band_frac: 0.486706
  valve_rms_V: 1.1679190405482744
  total_cost: 5.819798280023105
- m_c: 10000.0
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.229007206970995
  velocity_rmse_adjusted_mm_s: 0.7356462344731569
  force_violation_rms_kN: 8.423497511695167
  force_violation_peak_kN: 16.804920861020715
  time_out_of_band_frac: 0.48938499999999996
  valve_rms_V: 1.1707934027105276
  total_cost: 5.694982484616036
- m_c: 10000.0
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9584795361848246
  velocity_rmse_adjusted_mm_s: 0.7378650725534925
  force_violation_rms_kN: 8.781057679590862
  force_violation_peak_kN: 17.472029077567022
  time_out_of_band_frac: 0.490826
  valve_rms_V: 1.1736829496884857
  total_cost: 5.660241717672976
- m_c: 10000.0
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.8275954030034083
  velocity_rmse_adjusted_mm_s: 0.7395867957540523
  force_violation_rms_kN: 8.998488572115155
  force_violation_peak_kN: 17.88722480076551
  time_out_of_band_frac: 0.49157799999999996
  valve_rms_V: 1.1759753807807756
  total_cost: 5.665791198981636
- m_c: 10000.0
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7720989453042715
  velocity_rmse_adjusted_mm_s: 0.7407660913471551
  force_violation_rms_kN: 9.124729127597787
  force_violation_peak_kN: 18.128137832405898
  time_out_of_band_frac: 0.49201999999999996
  valve_rms_V: 1.1774547944912654
  total_cost: 5.679888535795649
- m_c: 10000.0
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515379167626425
  velocity_rmse_adjusted_mm_s: 0.7416132098992602
  force_violation_rms_kN: 9.195973142024393
  force_violation_peak_kN: 18.26324697359088
  time_out_of_band_frac: 0.492264
  valve_rms_V: 1.178303722597352
  total_cost: 5.691885742265871
- m_c: 31622.776601683792
  b_c: 100.0
  velocity_rmse_mm_s: 16.02669549066309
  velocity_rmse_adjusted_mm_s: 2.7537289371157754
  force_violation_rms_kN: 1.6058661887376278
  force_violation_peak_kN: 7.50396610540825
  time_out_of_band_frac: 0.4055587691982156
  valve_rms_V: 1.6187906783061823
  total_cost: 7.664552184858365
- m_c: 31622.776601683792
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 16.00219882101465
  velocity_rmse_adjusted_mm_s: 2.7425143923740696
  force_violation_rms_kN: 1.607109241508355
  force_violation_peak_kN: 7.578121887735617
  time_out_of_band_frac: 0.40473290957231206
  valve_rms_V: 1.6178089577527714
  total_cost: 7.654989927951123
- m_c: 31622.776601683792
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 15.96309410526047
  velocity_rmse_adjusted_mm_s: 2.717612551187055
  force_violation_rms_kN: 1.6051605158322286
  force_violation_peak_kN: 7.511825193999143
  time_out_of_band_frac: 0.4022724294322332
  valve_rms_V: 1.6162686438639082
  total_cost: 7.638473252823108
- m_c: 31622.776601683792
  b_c: 562.341325190349
  velocity_rmse_mm_s: 15.890096373989547
  velocity_rmse_adjusted_mm_s: 2.673110820598854
  force_violation_rms_kN: 1.601062891547805
  force_violation_peak_kN: 7.490887259951482
  time_out_of_band_frac: 0.3978090371574985
  valve_rms_V: 1.6130912643421778
  total_cost: 7.60663096621279
- m_c: 31622.776601683792
  b_c: 1000.0
  velocity_rmse_mm_s: 15.775147756984392
  velocity_rmse_adjusted_mm_s: 2.5952976847817495
  force_violation_rms_kN: 1.5953412869833223
  force_violation_peak_kN: 7.426869426416966
  time_out_of_band_frac: 0.39899247831623236
  valve_rms_V: 1.6075763937773342
  total_cost: 7.55351906019386
- m_c: 31622.776601683792
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 15.569958377557148
  velocity_rmse_adjusted_mm_s: 2.4879530541864985
  force_violation_rms_kN: 1.5762462754333837
  force_violation_peak_kN: 7.375729781124091
  time_out_of_band_frac: 0.4016809192510934
  valve_rms_V: 1.5968694330971271
  total_cost: 7.475289384643747
- m_c: 31622.776601683792
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 15.233593672400751
  velocity_rmse_adjusted_mm_s: 2.2740710072907833
  force_violation_rms_kN: 1.5546309320385883
  force_violation_peak_kN: 7.35491433180947
  time_out_of_band_frac: 0.4023474720236165
  valve_rms_V: 1.57817673325797
  total_cost: 7.3565381578253515
- m_c: 31622.776601683792
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 14.690257450973977
  velocity_rmse_adjusted_mm_s: 2.03468156874128
  force_violation_rms_kN: 1.4904026603732994
  force_violation_peak_kN: 7.224406020291737
  time_out_of_band_frac: 0.4028780727799701
  valve_rms_V: 1.5480463824829327
  total_cost: 7.178582031807159
- m_c: 31622.776601683792
  b_c: 10000.0
  velocity_rmse_mm_s: 14.132808342899512
  velocity_rmse_adjusted_mm_s: 1.830548959402048
  force_violation_rms_kN: 1.440146554362737
  force_violation_peak_kN: 7.176808932656968
  time_out_of_band_frac: 0.404028688120807
  valve_rms_V: 1.51807197441337
  total_cost: 6.984679831352428
- m_c: 31622.776601683792
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 13.32280340022715
  velocity_rmse_adjusted_mm_s: 1.576316713489278
  force_violation_rms_kN: 1.3437405372987883
  force_violation_peak_kN: 6.853874936647447
  time_out_of_band_frac: 0.4077405820568928
  valve_rms_V: 1.4750239407355628
  total_cost: 6.67784774609715
- m_c: 31622.776601683792
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 12.386471051170851
  velocity_rmse_adjusted_mm_s: 1.4092759124241179
  force_violation_rms_kN: 1.2624778692228424
  force_violation_peak_kN: 6.737064953305151
  time_out_of_band_frac: 0.4170281341991342
  valve_rms_V: 1.4288706155970494
  total_cost: 6.325072583656151
- m_c: 31622.776601683792
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 11.313355212014079
  velocity_rmse_adjusted_mm_s: 1.2113849215172712
  force_violation_rms_kN: 1.21882698584002
  force_violation_peak_kN: 6.388739553268109
  time_out_of_band_frac: 0.4406056524064171
  valve_rms_V: 1.3847257843255358
  total_cost: 5.933207490595699
- m_c: 31622.776601683792
  b_c: 100000.0
  velocity_rmse_mm_s: 10.272506016365906
  velocity_rmse_adjusted_mm_s: 1.0740577335916208
  force_violation_rms_kN: 1.3553096506877915
  force_violation_peak_kN: 6.456439622315164
  time_out_of_band_frac: 0.47174512184873946
  valve_rms_V: 1.3447454650126556
  total_cost: 5.740970670446338
- m_c: 31622.776601683792
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 9.144122254019639
  velocity_rmse_adjusted_mm_s: 0.96618614040898
  force_violation_rms_kN: 1.7624898725176248
  force_violation_peak_kN: 6.769238128740519
  time_out_of_band_frac: 0.4904344795501022
  valve_rms_V: 1.3077413773077025
  total_cost: 5.84894047241586
- m_c: 31622.776601683792
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.813563495833389
  velocity_rmse_adjusted_mm_s: 0.8672934205880045
  force_violation_rms_kN: 2.4738068839766965
  force_violation_peak_kN: 7.2578785340756875
  time_out_of_band_frac: 0.48912300000000003
  valve_rms_V: 1.268925556092433
  total_cost: 6.158843655893353
- m_c: 31622.776601683792
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.334618351949655
  velocity_rmse_adjusted_mm_s: 0.7979872354262387
  force_violation_rms_kN: 3.4645013975161443
  force_violation_peak_kN: 8.276188930248688
  time_out_of_band_frac: 0.4751645
  valve_rms_V: 1.2304055134266605
  total_cost: 6.445362574918027
- m_c: 31622.776601683792
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.844524189933428
  velocity_rmse_adjusted_mm_s: 0.757811237203052
  force_violation_rms_kN: 4.6292349261916454
  force_violation_peak_kN: 9.923285896697887
  time_out_of_band_frac: 0.469335
  valve_rms_V: 1.1989014922647612
  total_cost: 6.518054022511149
- m_c: 31622.776601683792
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.5124896955145535
  velocity_rmse_adjusted_mm_s: 0.7389774020091451
  force_violation_rms_kN: 5.8239595603591106
  force_violation_peak_kN: 11.953835582925135
  time_out_of_band_frac: 0.474765
  valve_rms_V: 1.1782705393392012
  total_cost: 6.343006469336549
- m_c: 31622.776601683792
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.4573884739845493
  velocity_rmse_adjusted_mm_s: 0.7328252458919888
  force_violation_rms_kN: 6.91669361447824
  force_violation_peak_kN: 13.935518279141242
  time_out_of_band_frac: 0.48121400000000003
  valve_rms_V: 1.168626400044096
  total_cost: 6.055976232392969
- m_c: 31622.776601683792
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.7118285611846082
  velocity_rmse_adjusted_mm_s: 0.7330864864346378
  force_violation_rms_kN: 7.826828110580884
  force_violation_peak_kN: 15.659230789245598
  time_out_of_band_frac: 0.4867115
  valve_rms_V: 1.1679423059900123
  total_cost: 5.820321075438066
- m_c: 31622.776601683792
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2292306445127377
  velocity_rmse_adjusted_mm_s: 0.7357439925369043
  force_violation_rms_kN: 8.424168130673314
  force_violation_peak_kN: 16.807183875180325
  time_out_of_band_frac: 0.489389
  valve_rms_V: 1.1708032227682263
  total_cost: 5.695166023375043
- m_c: 31622.776601683792
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9585853175064988
  velocity_rmse_adjusted_mm_s: 0.7379247446002697
  force_violation_rms_kN: 8.781277711680621
  force_violation_peak_kN: 17.47268394815999
  time_out_of_band_frac: 0.49082099999999995
  valve_rms_V: 1.1736864813389243
  total_cost: 5.660309053133967
- m_c: 31622.776601683792
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.8276198538594564
  velocity_rmse_adjusted_mm_s: 0.7395897187303815
  force_violation_rms_kN: 8.99855220873063
  force_violation_peak_kN: 17.88743420074508
  time_out_of_band_frac: 0.491576
  valve_rms_V: 1.1759766022456613
  total_cost: 5.665809132821145
- m_c: 31622.776601683792
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7720916453296599
  velocity_rmse_adjusted_mm_s: 0.7407548682777296
  force_violation_rms_kN: 9.12474285702592
  force_violation_peak_kN: 18.128176890224523
  time_out_of_band_frac: 0.49201350000000005
  valve_rms_V: 1.1774550388206477
  total_cost: 5.679890988821401
- m_c: 31622.776601683792
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515227927506711
  velocity_rmse_adjusted_mm_s: 0.7415970528575175
  force_violation_rms_kN: 9.195974592309316
  force_violation_peak_kN: 18.263237974794645
  time_out_of_band_frac: 0.4922685
  valve_rms_V: 1.1783037352368229
  total_cost: 5.6918825832746265
- m_c: 100000.0
  b_c: 100.0
  velocity_rmse_mm_s: 13.464903007523116
  velocity_rmse_adjusted_mm_s: 1.0650999014775695
  force_violation_rms_kN: 1.6068624298116072
  force_violation_peak_kN: 8.537580574205604
  time_out_of_band_frac: 0.3799110422992485
  valve_rms_V: 1.5056665678753347
  total_cost: 6.97598599584332
- m_c: 100000.0
  b_c: 177.82794100389228
  velocity_rmse_mm_s: 13.454209933762654
  velocity_rmse_adjusted_mm_s: 1.080436127548165
  force_violation_rms_kN: 1.6071410757006663
  force_violation_peak_kN: 8.587579087854692
  time_out_of_band_frac: 0.3796736606934793
  valve_rms_V: 1.505213450615786
  total_cost: 6.972712885881577
- m_c: 100000.0
  b_c: 316.2277660168379
  velocity_rmse_mm_s: 13.435752634739902
  velocity_rmse_adjusted_mm_s: 1.0809393025820084
  force_violation_rms_kN: 1.6060840657406743
  force_violation_peak_kN: 8.55889030486466
  time_out_of_band_frac: 0.37898312605852896
  valve_rms_V: 1.5044460368634724
  total_cost: 6.966732479498623
- m_c: 100000.0
  b_c: 562.341325190349
  velocity_rmse_mm_s: 13.403361699503616
  velocity_rmse_adjusted_mm_s: 1.0569750398642672
  force_violation_rms_kN: 1.604503661024013
  force_violation_peak_kN: 8.534485375668824
  time_out_of_band_frac: 0.3781207470749301
  valve_rms_V: 1.5030906417128884
  total_cost: 6.955739895522251
- m_c: 100000.0
  b_c: 1000.0
  velocity_rmse_mm_s: 13.346157175089186
  velocity_rmse_adjusted_mm_s: 1.0579480500147895
  force_violation_rms_kN: 1.6027707840886996
  force_violation_peak_kN: 8.584992624086281
  time_out_of_band_frac: 0.37754515021882457
  valve_rms_V: 1.500571619837424
  total_cost: 6.938158011078194
- m_c: 100000.0
  b_c: 1778.2794100389228
  velocity_rmse_mm_s: 13.250325345479036
  velocity_rmse_adjusted_mm_s: 1.039945181310943
  force_violation_rms_kN: 1.5990799347461155
  force_violation_peak_kN: 8.52644858653948
  time_out_of_band_frac: 0.37899419975884596
  valve_rms_V: 1.4962639326508305
  total_cost: 6.90807125041888
- m_c: 100000.0
  b_c: 3162.2776601683795
  velocity_rmse_mm_s: 13.087976925002637
  velocity_rmse_adjusted_mm_s: 1.031903293923302
  force_violation_rms_kN: 1.595095956416726
  force_violation_peak_kN: 8.542049842101093
  time_out_of_band_frac: 0.3824044842239153
  valve_rms_V: 1.4884566382159163
  total_cost: 6.859383083413818
- m_c: 100000.0
  b_c: 5623.413251903491
  velocity_rmse_mm_s: 12.825879090059411
  velocity_rmse_adjusted_mm_s: 1.0066783830047032
  force_violation_rms_kN: 1.5867304504644406
  force_violation_peak_kN: 8.449269310140954
  time_out_of_band_frac: 0.3878220718747981
  valve_rms_V: 1.4750038864964472
  total_cost: 6.787787683346619
- m_c: 100000.0
  b_c: 10000.0
  velocity_rmse_mm_s: 12.461481935442349
  velocity_rmse_adjusted_mm_s: 0.9843535614766736
  force_violation_rms_kN: 1.576683647716622
  force_violation_peak_kN: 8.521049707222794
  time_out_of_band_frac: 0.3962809025191676
  valve_rms_V: 1.455658148290906
  total_cost: 6.672644919712538
- m_c: 100000.0
  b_c: 17782.794100389227
  velocity_rmse_mm_s: 11.989941281717224
  velocity_rmse_adjusted_mm_s: 0.962578910339967
  force_violation_rms_kN: 1.5593498850314853
  force_violation_peak_kN: 8.364371039554863
  time_out_of_band_frac: 0.40742887378114845
  valve_rms_V: 1.4304653291249414
  total_cost: 6.5005007962320915
- m_c: 100000.0
  b_c: 31622.776601683792
  velocity_rmse_mm_s: 11.431739847607826
  velocity_rmse_adjusted_mm_s: 0.9093978703183595
  force_violation_rms_kN: 1.5413330945317778
  force_violation_peak_kN: 8.296249322218717
  time_out_of_band_frac: 0.42524308154506435
  valve_rms_V: 1.4026721965130233
  total_cost: 6.282572531616426
- m_c: 100000.0
  b_c: 56234.13251903491
  velocity_rmse_mm_s: 10.780490345326507
  velocity_rmse_adjusted_mm_s: 0.8936628404808054
  force_violation_rms_kN: 1.5839773299644875
  force_violation_peak_kN: 8.383744108573342
  time_out_of_band_frac: 0.4471627942735949
  valve_rms_V: 1.3733547225027445
  total_cost: 6.060214069031258
- m_c: 100000.0
  b_c: 100000.0
  velocity_rmse_mm_s: 9.971556725063376
  velocity_rmse_adjusted_mm_s: 0.8715381610215962
  force_violation_rms_kN: 1.7280480005781944
  force_violation_peak_kN: 8.37971463134985
  time_out_of_band_frac: 0.46960302192066805
  valve_rms_V: 1.341216693051829
  total_cost: 5.923366334782421
- m_c: 100000.0
  b_c: 177827.94100389228
  velocity_rmse_mm_s: 8.970342290362705
  velocity_rmse_adjusted_mm_s: 0.8514152306179156
  force_violation_rms_kN: 2.0658534027124245
  force_violation_peak_kN: 8.574793747122483
  time_out_of_band_frac: 0.48808546642929806
  valve_rms_V: 1.306592397074532
  total_cost: 5.983454525382237
- m_c: 100000.0
  b_c: 316227.7660168379
  velocity_rmse_mm_s: 7.733777703775592
  velocity_rmse_adjusted_mm_s: 0.8084993185240589
  force_violation_rms_kN: 2.679335042900173
  force_violation_peak_kN: 8.794372194600541
  time_out_of_band_frac: 0.4901965
  valve_rms_V: 1.2690860152033043
  total_cost: 6.244118643735435
- m_c: 100000.0
  b_c: 562341.3251903491
  velocity_rmse_mm_s: 6.30979030626453
  velocity_rmse_adjusted_mm_s: 0.7767732223510714
  force_violation_rms_kN: 3.5831175248651483
  force_violation_peak_kN: 9.400800038455227
  time_out_of_band_frac: 0.4766025
  valve_rms_V: 1.231389072402765
  total_cost: 6.4894741139554455
- m_c: 100000.0
  b_c: 1000000.0
  velocity_rmse_mm_s: 4.843754829536614
  velocity_rmse_adjusted_mm_s: 0.7548546818636171
  force_violation_rms_kN: 4.6913956702912945
  force_violation_peak_kN: 10.421734314294
  time_out_of_band_frac: 0.46850200000000003
  valve_rms_V: 1.1993831828096924
  total_cost: 6.535161734875824
- m_c: 100000.0
  b_c: 1778279.410038923
  velocity_rmse_mm_s: 3.517196076242882
  velocity_rmse_adjusted_mm_s: 0.7412332225486086
  force_violation_rms_kN: 5.85375334194919
  force_violation_peak_kN: 12.090623315961492
  time_out_of_band_frac: 0.47426650000000004
  valve_rms_V: 1.1784978419053578
  total_cost: 6.350827978727641
- m_c: 100000.0
  b_c: 3162277.660168379
  velocity_rmse_mm_s: 2.461030441150026
  velocity_rmse_adjusted_mm_s: 0.7348035574877307
  force_violation_rms_kN: 6.930304042502359
  force_violation_peak_kN: 13.986182712324648
  time_out_of_band_frac: 0.4810735
  valve_rms_V: 1.1687553416299088
  total_cost: 6.059620842412624
- m_c: 100000.0
  b_c: 5623413.251903491
  velocity_rmse_mm_s: 1.713760053701862
  velocity_rmse_adjusted_mm_s: 0.7340214973103678
  force_violation_rms_kN: 7.832684580145601
  force_violation_peak_kN: 15.67877882854487
  time_out_of_band_frac: 0.48667550000000004
  valve_rms_V: 1.1680128209278386
  total_cost: 5.821849633908232
- m_c: 100000.0
  b_c: 10000000.0
  velocity_rmse_mm_s: 1.2301292049103676
  velocity_rmse_adjusted_mm_s: 0.7361393785087165
  force_violation_rms_kN: 8.426358936708771
  force_violation_peak_kN: 16.814164620697696
  time_out_of_band_frac: 0.4893675
  valve_rms_V: 1.17083434526821
  total_cost: 5.695777521808607
- m_c: 100000.0
  b_c: 17782794.100389227
  velocity_rmse_mm_s: 0.9589441510740226
  velocity_rmse_adjusted_mm_s: 0.7380423054704869
  force_violation_rms_kN: 8.782023935530114
  force_violation_peak_kN: 17.475049622273115
  time_out_of_band_frac: 0.4908125
  valve_rms_V: 1.1736981833364901
  total_cost: 5.660527068549349
- m_c: 100000.0
  b_c: 31622776.60168379
  velocity_rmse_mm_s: 0.8277753043430031
  velocity_rmse_adjusted_mm_s: 0.7396560470699097
  force_violation_rms_kN: 8.998799310770167
  force_violation_peak_kN: 17.888142103421295
  time_out_of_band_frac: 0.49158450000000004
  valve_rms_V: 1.1759806404205495
  total_cost: 5.665890238342944
- m_c: 100000.0
  b_c: 56234132.51903491
  velocity_rmse_mm_s: 0.7721556176316693
  velocity_rmse_adjusted_mm_s: 0.7407869759687745
  force_violation_rms_kN: 9.12481955357164
  force_violation_peak_kN: 18.128444109606427
  time_out_of_band_frac: 0.4920045
  valve_rms_V: 1.1774564538861456
  total_cost: 5.679929097027582
- m_c: 100000.0
  b_c: 100000000.0
  velocity_rmse_mm_s: 0.7515243979551802
  velocity_rmse_adjusted_mm_s: 0.7415883396760472
  force_violation_rms_kN: 9.195995747022653
  force_violation_peak_kN: 18.26333268618091
  time_out_of_band_frac: 0.4922685
  valve_rms_V: 1.1783040386991224
  total_cost: 5.691895643575477
