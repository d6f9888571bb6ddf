# oracle_const and best_fixed per preference on the test suite; open: oracle_const <= 0.85 x best_fixed.
# One run of the 11 x 25 constant grid serves every preference (the weights do not change an episode).
# Produced by: python -m hydro_env.tools.oracle_tables --suite test --out configs/oracle_const_test.yaml (the same grid run) (1456 s wall).
command: python -m hydro_env.tools.oracle_tables --suite test --out configs/oracle_const_test.yaml (the same grid run)
suite: test
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: quadratic
  w_a: 0.0
  sensor_noise: true
preferences: [0.1, 0.25, 0.5, 0.75, 0.9]
per_preference:
- preference: 0.1
  oracle_const: 7.143758943780879
  best_fixed: 16.45212829333298
  ratio: 0.43421488189317115
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.04548919467278484
    best_fixed_cost: 0.048840466650462815
  - scenario: paper_fig7
    seed: 101
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.04456920618153236
    best_fixed_cost: 0.048467295773921046
  - scenario: paper_fig7
    seed: 102
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.05523960539458628
    best_fixed_cost: 0.058086076069205544
  - scenario: paper_fig7
    seed: 103
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.041377135822461934
    best_fixed_cost: 0.04579826792276851
  - scenario: paper_fig11
    seed: 100
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 2.1292850044953338
    best_fixed_cost: 2.163810383908338
  - scenario: paper_fig11
    seed: 101
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 2.1086527781009625
    best_fixed_cost: 2.216414449558255
  - scenario: paper_fig11
    seed: 102
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 2.1278066341060864
    best_fixed_cost: 2.238542369071189
  - scenario: paper_fig11
    seed: 103
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 2.121643198581808
    best_fixed_cost: 2.13812037114269
  - scenario: paper_fig12
    seed: 100
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 2.7860699046087927
    best_fixed_cost: 5.720895030656184
  - scenario: paper_fig12
    seed: 101
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 2.7896146059184734
    best_fixed_cost: 5.299416204563327
  - scenario: paper_fig12
    seed: 102
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.8046085960175535
    best_fixed_cost: 5.29650550283359
  - scenario: paper_fig12
    seed: 103
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.765377252717134
    best_fixed_cost: 5.814066069667578
  - scenario: paper_fig13
    seed: 100
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.7999019039972193
    best_fixed_cost: 1.063873662961944
  - scenario: paper_fig13
    seed: 101
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.8038237852299347
    best_fixed_cost: 1.0101942266724029
  - scenario: paper_fig13
    seed: 102
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.8043677697040419
    best_fixed_cost: 1.0104759188857626
  - scenario: paper_fig13
    seed: 103
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.7932139993277828
    best_fixed_cost: 1.076757919550036
  - scenario: paper_fig14
    seed: 100
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.295950865247212
    best_fixed_cost: 4.4234412413358335
  - scenario: paper_fig14
    seed: 101
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.2955914190307825
    best_fixed_cost: 4.228762641649133
  - scenario: paper_fig14
    seed: 102
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.3033642786594912
    best_fixed_cost: 4.2294546223377925
  - scenario: paper_fig14
    seed: 103
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.302315001255441
    best_fixed_cost: 4.478790159072303
  - scenario: train
    seed: 10000
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 9.769548031836353
    best_fixed_cost: 11.675048632186655
  - scenario: train
    seed: 10001
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 17.35445163119816
    best_fixed_cost: 19.72004767598922
  - scenario: train
    seed: 10002
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 4.353011691495341
    best_fixed_cost: 4.353023535730377
  - scenario: train
    seed: 10003
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 1.301558050168773
    best_fixed_cost: 1.3655859774296384
  - scenario: train
    seed: 10004
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.17449987075299025
    best_fixed_cost: 0.26621627069598935
  - scenario: train
    seed: 10005
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.029150010631189244
    best_fixed_cost: 0.029439950726290954
  - scenario: train
    seed: 10006
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 57.72562765363924
    best_fixed_cost: 93.91316253970048
  - scenario: train
    seed: 10007
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.7987831620703618
    best_fixed_cost: 3.6551448091903724
  - scenario: train
    seed: 10008
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.894405220395575
    best_fixed_cost: 12.044807836871941
  - scenario: train
    seed: 10009
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.9701813525818825
    best_fixed_cost: 0.9780695071285682
  - scenario: train
    seed: 10010
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 5.816943752974076
    best_fixed_cost: 12.702499781844114
  - scenario: train
    seed: 10011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 4.46186028069899
    best_fixed_cost: 25.684793018524083
  - scenario: train
    seed: 10012
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 3.1116090938452645
    best_fixed_cost: 3.1116090938452645
  - scenario: train
    seed: 10013
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.04132863516867033
    best_fixed_cost: 0.044845073217442376
  - scenario: train
    seed: 10014
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015052601128216702
    best_fixed_cost: 0.015052601128216702
  - scenario: train
    seed: 10015
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 16.432703134782138
    best_fixed_cost: 17.871562380515968
  - scenario: train
    seed: 10016
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.15553056856207875
    best_fixed_cost: 0.16883233259712294
  - scenario: train
    seed: 10017
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 11.654195307272307
    best_fixed_cost: 13.454380274718064
  - scenario: train
    seed: 10018
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.3392023706598369
    best_fixed_cost: 0.33930747718407384
  - scenario: train
    seed: 10019
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 0.05434463893104602
    best_fixed_cost: 0.054381116930557395
  - scenario: train
    seed: 10020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.028488337672467536
    best_fixed_cost: 0.028488337672467536
  - scenario: train
    seed: 10021
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0733200737081277
    best_fixed_cost: 0.0733200737081277
  - scenario: train
    seed: 10022
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.6084839833186457
    best_fixed_cost: 3.7299798778062767
  - scenario: train
    seed: 10023
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 21.06055517647028
    best_fixed_cost: 21.6730572984269
  - scenario: train
    seed: 10024
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 3.440491748688147
    best_fixed_cost: 4.2954665627423685
  - scenario: train
    seed: 10025
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.03486659291662042
    best_fixed_cost: 0.03487077733494011
  - scenario: train
    seed: 10026
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.8230752678022228
    best_fixed_cost: 0.8472734568676236
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.26011241005073876
    best_fixed_cost: 0.3522250334714667
  - scenario: train
    seed: 10028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02776647042132383
    best_fixed_cost: 0.02776647042132383
  - scenario: train
    seed: 10029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.014791849563938428
    best_fixed_cost: 0.014791849563938428
  - scenario: train
    seed: 10030
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.0436713201910544
    best_fixed_cost: 6.866252072780264
  - scenario: train
    seed: 10031
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.04622680227000476
    best_fixed_cost: 0.04622680227000476
  - scenario: train
    seed: 10032
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.5241922983190698
    best_fixed_cost: 0.8424193207054229
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.019166192314283452
    best_fixed_cost: 0.021159961678728002
  - scenario: train
    seed: 10034
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 3.1380052709739044
    best_fixed_cost: 3.275999936816997
  - scenario: train
    seed: 10035
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 54.17791478229512
    best_fixed_cost: 133.70347459283124
  - scenario: train
    seed: 10036
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 4.078136442670001
    best_fixed_cost: 4.078587441345968
  - scenario: train
    seed: 10037
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 5.881218176349002
    best_fixed_cost: 8.617828974226484
  - scenario: train
    seed: 10038
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 1.2079519936312224
    best_fixed_cost: 1.3890168317677165
  - scenario: train
    seed: 10039
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.14831721639469536
    best_fixed_cost: 0.15033309234812334
  - scenario: train
    seed: 10040
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 78.59029885840091
    best_fixed_cost: 216.3473232151109
  - scenario: train
    seed: 10041
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.7332514071494485
    best_fixed_cost: 9.846412673784576
  - scenario: train
    seed: 10042
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 1.1351646187595634
    best_fixed_cost: 12.860824291067043
  - scenario: train
    seed: 10043
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 11.515101328301437
    best_fixed_cost: 139.59094995143548
  - scenario: train
    seed: 10044
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 6.842345958325336
    best_fixed_cost: 8.796088291267964
  - scenario: train
    seed: 10045
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 45.76670217629078
    best_fixed_cost: 169.4217220847325
  - scenario: train
    seed: 10046
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 0.5767255582828952
    best_fixed_cost: 0.5860042982485749
  - scenario: train
    seed: 10047
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.9165342748871914
    best_fixed_cost: 1.4130246682060832
  - scenario: train
    seed: 10048
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.3401623177081143
    best_fixed_cost: 2.7838078544806004
  - scenario: train
    seed: 10049
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 0.5468946009401946
    best_fixed_cost: 0.5939587366413509
  - scenario: train
    seed: 10050
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 7.770165429493717
    best_fixed_cost: 24.987421424845802
  - scenario: train
    seed: 10051
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.04843167632920811
    best_fixed_cost: 0.04859464269620975
  - scenario: train
    seed: 10052
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.3600713652170996
    best_fixed_cost: 0.3602627544692928
  - scenario: train
    seed: 10053
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 17.175398217141055
    best_fixed_cost: 28.507740129572003
  - scenario: train
    seed: 10054
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 2.4022708709471248
    best_fixed_cost: 2.5283712768156437
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.10481811634474335
    best_fixed_cost: 0.1319182465262096
  - scenario: train
    seed: 10056
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.2372130882249509
    best_fixed_cost: 0.24411271229957693
  - scenario: train
    seed: 10057
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.6143342832254566
    best_fixed_cost: 0.6615500300043616
  - scenario: train
    seed: 10058
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 1.225255595810692
    best_fixed_cost: 4.761617477264476
  - scenario: train
    seed: 10059
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 3.1749384694733656
    best_fixed_cost: 3.2083220590945527
  - scenario: train
    seed: 10060
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.0989190142607515
    best_fixed_cost: 0.09990924734421158
  - scenario: train
    seed: 10061
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.4152922362699981
    best_fixed_cost: 0.42174523654304175
  - scenario: train
    seed: 10062
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 4.439152054641286
    best_fixed_cost: 5.412201985108968
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.16767659999974985
    best_fixed_cost: 0.17557069460969488
  - scenario: train
    seed: 10064
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.42830531113397163
    best_fixed_cost: 0.45358083591087156
  - scenario: train
    seed: 10065
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.12316084806102637
    best_fixed_cost: 0.12316084806102637
  - scenario: train
    seed: 10066
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 3.1362149902131486
    best_fixed_cost: 7.68649581085412
  - scenario: train
    seed: 10067
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 34.048006447010664
    best_fixed_cost: 82.29865931884308
  - scenario: train
    seed: 10068
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.28675973649807057
    best_fixed_cost: 0.3040708282247943
  - scenario: train
    seed: 10069
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 10.537181654083064
    best_fixed_cost: 116.3380592883745
  - scenario: train
    seed: 10070
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.020487302102939982
    best_fixed_cost: 0.020487302102939982
  - scenario: train
    seed: 10071
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.22548691961441997
    best_fixed_cost: 0.2287161116167447
  - scenario: train
    seed: 10072
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.1098657901467415
    best_fixed_cost: 4.959317580386312
  - scenario: train
    seed: 10073
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 10.988805683200951
    best_fixed_cost: 90.0172070490612
  - scenario: train
    seed: 10074
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.848335904891779
    best_fixed_cost: 3.4367949412144485
  - scenario: train
    seed: 10075
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.04372225190480665
    best_fixed_cost: 0.04579175591336207
  - scenario: train
    seed: 10076
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 1.089131330086434
    best_fixed_cost: 1.9212875827428162
  - scenario: train
    seed: 10077
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 8.804287630143733
    best_fixed_cost: 14.960644268808199
  - scenario: train
    seed: 10078
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 40.727961922395124
    best_fixed_cost: 40.728165931869455
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.020526629885443726
    best_fixed_cost: 0.020588807194814346
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.07215455034601537
    best_fixed_cost: 0.10112915653497033
  - scenario: train
    seed: 10081
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.277893500127976
    best_fixed_cost: 4.6330124861337305
  - scenario: train
    seed: 10082
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 5.869033496648949
    best_fixed_cost: 7.536919345484753
  - scenario: train
    seed: 10083
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 5.626613910197421
    best_fixed_cost: 7.015721785522333
  - scenario: train
    seed: 10084
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015426807795634007
    best_fixed_cost: 0.015426807795634007
  - scenario: train
    seed: 10085
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.047775641203901965
    best_fixed_cost: 0.052997756242030174
  - scenario: train
    seed: 10086
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 6.730864765168446
    best_fixed_cost: 9.555383805224505
  - scenario: train
    seed: 10087
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.08387228381270384
    best_fixed_cost: 0.08387228381270384
  - scenario: train
    seed: 10088
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 3.3677311763507527
    best_fixed_cost: 3.639637153899348
  - scenario: train
    seed: 10089
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.022265083108840462
    best_fixed_cost: 0.025130248449442477
  - scenario: train
    seed: 10090
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.4840866783562072
    best_fixed_cost: 2.439830857853927
  - scenario: train
    seed: 10091
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.22226970029491294
    best_fixed_cost: 0.23395743245649211
  - scenario: train
    seed: 10092
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.3997162667164332
    best_fixed_cost: 0.4678763434164511
  - scenario: train
    seed: 10093
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 8.181769185765933
    best_fixed_cost: 33.06797253813171
  - scenario: train
    seed: 10094
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.190815230056921
    best_fixed_cost: 0.21653855696763938
  - scenario: train
    seed: 10095
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 4.595543348423429
    best_fixed_cost: 25.841225851304287
  - scenario: train
    seed: 10096
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 7.721091194834882
    best_fixed_cost: 8.63567782051913
  - scenario: train
    seed: 10097
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2263499730015639
    best_fixed_cost: 0.3661915991404994
  - scenario: train
    seed: 10098
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 3.0955667119939934
    best_fixed_cost: 3.9969705346740194
  - scenario: train
    seed: 10099
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 9.778351986994892
    best_fixed_cost: 9.778440544426758
  - scenario: train
    seed: 10100
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 10.68671014834803
    best_fixed_cost: 57.19521472539448
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.08117431713076163
    best_fixed_cost: 0.08981888341119763
  - scenario: train
    seed: 10102
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 6.917338566728359
    best_fixed_cost: 8.576877798484892
  - scenario: train
    seed: 10103
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 1.8209598563824043
    best_fixed_cost: 1.9040476177161052
  - scenario: train
    seed: 10104
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 3.7491051099260546
    best_fixed_cost: 14.456738802286395
  - scenario: train
    seed: 10105
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.21189527839182704
    best_fixed_cost: 0.21189527839182704
  - scenario: train
    seed: 10106
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 8.712856479604316
    best_fixed_cost: 10.189307934496771
  - scenario: train
    seed: 10107
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 7.271484642683803
    best_fixed_cost: 30.64475643280018
  - scenario: train
    seed: 10108
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 4.601863340822799
    best_fixed_cost: 8.765966819053933
  - scenario: train
    seed: 10109
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 19.543814238148013
    best_fixed_cost: 30.20568838927073
  - scenario: train
    seed: 10110
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05621824320088411
    best_fixed_cost: 0.05621824320088411
  - scenario: train
    seed: 10111
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.08736569691114492
    best_fixed_cost: 0.12490056797548287
  - scenario: train
    seed: 10112
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 9.625907344773733
    best_fixed_cost: 130.75289796353564
  - scenario: train
    seed: 10113
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.8198906576065226
    best_fixed_cost: 3.604500097274633
  - scenario: train
    seed: 10114
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03798379185657629
    best_fixed_cost: 0.03798379185657629
  - scenario: train
    seed: 10115
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 3.858257013199311
    best_fixed_cost: 21.710946185005703
  - scenario: train
    seed: 10116
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 8.518974803178327
    best_fixed_cost: 16.209204948361297
  - scenario: train
    seed: 10117
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.30900141291635663
    best_fixed_cost: 1.6426894220320762
  - scenario: train
    seed: 10118
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 2.8972431401928045
    best_fixed_cost: 11.614388742108527
  - scenario: train
    seed: 10119
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 11.802872152611261
    best_fixed_cost: 23.072023632052
  - scenario: train
    seed: 10120
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 1.9756393043382139
    best_fixed_cost: 2.0209284386949493
  - scenario: train
    seed: 10121
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.19089091859629626
    best_fixed_cost: 0.3644742050636864
  - scenario: train
    seed: 10122
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 15.533776825328935
    best_fixed_cost: 16.215007279069802
  - scenario: train
    seed: 10123
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.28300095001973585
    best_fixed_cost: 0.28623450216764573
  - scenario: train
    seed: 10124
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 168.75410524249057
    best_fixed_cost: 222.10253036720934
  - scenario: train
    seed: 10125
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.18630640451690111
    best_fixed_cost: 0.18882748234307442
  - scenario: train
    seed: 10126
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 0.1470728084893398
    best_fixed_cost: 0.6244180758712585
  - scenario: train
    seed: 10127
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.1231378702231743
    best_fixed_cost: 0.12663822768604496
  - scenario: train
    seed: 10128
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 5.7581369196388374
    best_fixed_cost: 18.812748583629435
  - scenario: train
    seed: 10129
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 7.947821359639561
    best_fixed_cost: 8.070754833344386
  - scenario: train
    seed: 10130
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 4.163077753272928
    best_fixed_cost: 4.16371363880817
  - scenario: train
    seed: 10131
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.15828577945303385
    best_fixed_cost: 0.16044260756458004
  - scenario: train
    seed: 10132
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 0.10315579229080822
    best_fixed_cost: 0.10345880297317589
  - scenario: train
    seed: 10133
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 18.766288235815622
    best_fixed_cost: 64.08926370159335
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.03430222831276359
    best_fixed_cost: 0.0344039039511691
  - scenario: train
    seed: 10135
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 7.2918891194031685
    best_fixed_cost: 20.922480582278087
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.09319733992150576
    best_fixed_cost: 0.09787101421907748
  - scenario: train
    seed: 10137
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.27029132742810874
    best_fixed_cost: 0.32105522610338694
  - scenario: train
    seed: 10138
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.05108006927924806
    best_fixed_cost: 0.05273601864829091
  - scenario: train
    seed: 10139
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.8456739960640727
    best_fixed_cost: 1.1509892855576802
  - scenario: train
    seed: 10140
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 1.0811017289747886
    best_fixed_cost: 1.5509059719894895
  - scenario: train
    seed: 10141
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 13.76067245929712
    best_fixed_cost: 28.02031997667565
  - scenario: train
    seed: 10142
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.0180077797056244
    best_fixed_cost: 10.918068441656631
  - scenario: train
    seed: 10143
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.18253500307837642
    best_fixed_cost: 0.3430057217317596
  - scenario: train
    seed: 10144
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.029186975677845884
    best_fixed_cost: 0.029186975677845884
  - scenario: train
    seed: 10145
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 7.911224789742837
    best_fixed_cost: 7.911224789742837
  - scenario: train
    seed: 10146
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.7395673564355842
    best_fixed_cost: 5.358578541550269
  - scenario: train
    seed: 10147
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 4.897925855462449
    best_fixed_cost: 7.46150357205342
  - scenario: train
    seed: 10148
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 21.95721396781163
    best_fixed_cost: 26.372366062422746
  - scenario: train
    seed: 10149
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 1.3421769304531566
    best_fixed_cost: 3.147832482950202
  - scenario: train
    seed: 10150
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.7134349553664019
    best_fixed_cost: 1.3985235864204275
  - scenario: train
    seed: 10151
    m_c: 31622.776601683792
    b_c: 1000.0
    total_cost: 0.047694100530082315
    best_fixed_cost: 0.0490583560379315
  - scenario: train
    seed: 10152
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.048809674123867296
    best_fixed_cost: 0.048809674123867296
  - scenario: train
    seed: 10153
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.2155287130881556
    best_fixed_cost: 2.5126923454777064
  - scenario: train
    seed: 10154
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 48.513880524846144
    best_fixed_cost: 103.47279368798124
  - scenario: train
    seed: 10155
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 60.71450384978468
    best_fixed_cost: 105.10085548363836
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.022657915607368975
    best_fixed_cost: 0.02282222897276289
  - scenario: train
    seed: 10157
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 12.846611325691343
    best_fixed_cost: 15.54818971250497
  - scenario: train
    seed: 10158
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 2.731596346368334
    best_fixed_cost: 3.9123314737923796
  - scenario: train
    seed: 10159
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.032140775589037676
    best_fixed_cost: 0.032140775589037676
  - scenario: train
    seed: 10160
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.562089284440471
    best_fixed_cost: 2.4494950203105113
  - scenario: train
    seed: 10161
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 11.201333849662827
    best_fixed_cost: 77.07295295509729
  - scenario: train
    seed: 10162
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.4214236787982957
    best_fixed_cost: 2.7547215532652416
  - scenario: train
    seed: 10163
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 24.1690147316691
    best_fixed_cost: 24.87339815373199
  - scenario: train
    seed: 10164
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.09110406222768114
    best_fixed_cost: 0.10683832542707379
  - scenario: train
    seed: 10165
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.15723460002222453
    best_fixed_cost: 0.17276922245181456
  - scenario: train
    seed: 10166
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 5.857597819421735
    best_fixed_cost: 13.28665773643062
  - scenario: train
    seed: 10167
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.5378623747130555
    best_fixed_cost: 1.9358716659852446
  - scenario: train
    seed: 10168
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 1.2292581568113827
    best_fixed_cost: 1.2292581568113827
  - scenario: train
    seed: 10169
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 3.8721029465243526
    best_fixed_cost: 4.3873193701145485
  - scenario: train
    seed: 10170
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 11.38999289319829
    best_fixed_cost: 17.84908636999919
  - scenario: train
    seed: 10171
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.06642715849499706
    best_fixed_cost: 0.06787833142515012
  - scenario: train
    seed: 10172
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.5311667040808015
    best_fixed_cost: 21.551396314926045
  - scenario: train
    seed: 10173
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 2.490976783827543
    best_fixed_cost: 4.864056755087645
  - scenario: train
    seed: 10174
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.524772666125759
    best_fixed_cost: 6.862752973676586
  - scenario: train
    seed: 10175
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 8.493593990075912
    best_fixed_cost: 17.24074528351425
  - scenario: train
    seed: 10176
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.12843258946344316
    best_fixed_cost: 0.12872742735929088
  - scenario: train
    seed: 10177
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.026712688982807715
    best_fixed_cost: 0.026712688982807715
  - scenario: train
    seed: 10178
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 27.55506813421007
    best_fixed_cost: 34.24493028837575
  - scenario: train
    seed: 10179
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 10.525123333099776
    best_fixed_cost: 92.46797148907942
  - scenario: train
    seed: 10180
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 13.795988860030878
    best_fixed_cost: 14.767740481321226
  - scenario: train
    seed: 10181
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.032355305483019355
    best_fixed_cost: 0.032355305483019355
  - scenario: train
    seed: 10182
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 8.24592811208738
    best_fixed_cost: 208.25327225107404
  - scenario: train
    seed: 10183
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.33145006463288823
    best_fixed_cost: 0.5217652230388974
  - scenario: train
    seed: 10184
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.11262289993702915
    best_fixed_cost: 0.11277011144627438
  - scenario: train
    seed: 10185
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.06177221299568709
    best_fixed_cost: 0.062298944791533514
  - scenario: train
    seed: 10186
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.2463770992752529
    best_fixed_cost: 0.2463770992752529
  - scenario: train
    seed: 10187
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 6.505270667907615
    best_fixed_cost: 8.790908787572857
  - scenario: train
    seed: 10188
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.30269220726122686
    best_fixed_cost: 0.4073189059749396
  - scenario: train
    seed: 10189
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 16.663765757317915
    best_fixed_cost: 21.231057035407908
  - scenario: train
    seed: 10190
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 36.253749925528076
    best_fixed_cost: 44.78994477455487
  - scenario: train
    seed: 10191
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 16.41009228332884
    best_fixed_cost: 26.26204612957524
  - scenario: train
    seed: 10192
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 3.7054833136711274
    best_fixed_cost: 3.7054833136711274
  - scenario: train
    seed: 10193
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 1.597907336217478
    best_fixed_cost: 1.630814286286096
  - scenario: train
    seed: 10194
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.6338701303079697
    best_fixed_cost: 2.3031812944224193
  - scenario: train
    seed: 10195
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.08566496110275974
    best_fixed_cost: 0.08763605761801682
  - scenario: train
    seed: 10196
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.08938759918919861
    best_fixed_cost: 0.09168422076905108
  - scenario: train
    seed: 10197
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 1.095120684904249
    best_fixed_cost: 1.135156649199553
  - scenario: train
    seed: 10198
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05063626217602506
    best_fixed_cost: 0.05063626217602506
  - scenario: train
    seed: 10199
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 7.625458917291207
    best_fixed_cost: 8.210267503269268
  - scenario: train
    seed: 10200
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 0.15070055577512517
    best_fixed_cost: 0.15584104489251752
  - scenario: train
    seed: 10201
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.324155289751415
    best_fixed_cost: 0.324155289751415
  - scenario: train
    seed: 10202
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 10.7801475130101
    best_fixed_cost: 11.958512879502353
  - scenario: train
    seed: 10203
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.19263533331350322
    best_fixed_cost: 0.19263533331350322
  - scenario: train
    seed: 10204
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.5477044659565986
    best_fixed_cost: 1.547746507670662
  - scenario: train
    seed: 10205
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 32.19724356630371
    best_fixed_cost: 95.31058794475747
  - scenario: train
    seed: 10206
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 4.462904336879521
    best_fixed_cost: 6.229391842612621
  - scenario: train
    seed: 10207
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 7.633810666151784
    best_fixed_cost: 28.924557346151914
  - scenario: train
    seed: 10208
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 18.64626628917464
    best_fixed_cost: 21.297887083145724
  - scenario: train
    seed: 10209
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 16.434353491856534
    best_fixed_cost: 41.55113149087866
  - scenario: train
    seed: 10210
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 10.976836572005015
    best_fixed_cost: 112.83657537394367
  - scenario: train
    seed: 10211
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 7.589472427033342
    best_fixed_cost: 8.084569774721057
  - scenario: train
    seed: 10212
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 6.537064187923161
    best_fixed_cost: 21.70621785911087
  - scenario: train
    seed: 10213
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 1.9959039091048965
    best_fixed_cost: 2.3659862455291045
  - scenario: train
    seed: 10214
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.33070073460137955
    best_fixed_cost: 0.33495135767660145
  - scenario: train
    seed: 10215
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.1482430243689146
    best_fixed_cost: 0.15016584814966402
  - scenario: train
    seed: 10216
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 29.444292087612553
    best_fixed_cost: 60.161712734423936
  - scenario: train
    seed: 10217
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.26185804225970505
    best_fixed_cost: 0.2721503051238736
  - scenario: train
    seed: 10218
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.2128672758213449
    best_fixed_cost: 0.22117967971774638
  - scenario: train
    seed: 10219
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.832119148380573
    best_fixed_cost: 1.8321313344214467
  - scenario: train
    seed: 10220
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 15.394872091188791
    best_fixed_cost: 20.44333988394945
  - scenario: train
    seed: 10221
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 9.633990722073486
    best_fixed_cost: 41.92370361921861
  - scenario: train
    seed: 10222
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 6.511623528987407
    best_fixed_cost: 7.272862385455015
  - scenario: train
    seed: 10223
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.018018319649847146
    best_fixed_cost: 0.018018319649847146
  - scenario: train
    seed: 10224
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.72234849943323
    best_fixed_cost: 4.485796694564779
  - scenario: train
    seed: 10225
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 7.64148055555486
    best_fixed_cost: 18.964342315806995
  - scenario: train
    seed: 10226
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0351246539194256
    best_fixed_cost: 0.0351246539194256
  - scenario: train
    seed: 10227
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 17.452655155353867
    best_fixed_cost: 25.121202336383107
  - scenario: train
    seed: 10228
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 8.923372325155393
    best_fixed_cost: 47.82071624547569
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.20290808143796008
    best_fixed_cost: 0.23246330166497145
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.03892085368885926
    best_fixed_cost: 0.05138706283125897
  - scenario: train
    seed: 10231
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.8152789249968901
    best_fixed_cost: 0.832487972288878
  - scenario: train
    seed: 10232
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 6.511933364785171
    best_fixed_cost: 27.195795549374314
  - scenario: train
    seed: 10233
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 0.7934741830146768
    best_fixed_cost: 13.635030895982142
  - scenario: train
    seed: 10234
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 2.71499305568536
    best_fixed_cost: 2.7150822239772148
  - scenario: train
    seed: 10235
    m_c: 316.22776601683796
    b_c: 10000000.0
    total_cost: 1.5090023925516305
    best_fixed_cost: 1.8614274769363666
  - scenario: train
    seed: 10236
    m_c: 3162.2776601683795
    b_c: 100000000.0
    total_cost: 3.656461733815234
    best_fixed_cost: 20.741165498147478
  - scenario: train
    seed: 10237
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 5.6518935748132595
    best_fixed_cost: 7.193334873048414
  - scenario: train
    seed: 10238
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.04370283413794752
    best_fixed_cost: 0.04439215075619924
  - scenario: train
    seed: 10239
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.20752560889310767
    best_fixed_cost: 0.3488063796253446
  - scenario: train
    seed: 10240
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.18809329054601498
    best_fixed_cost: 0.19176841296478186
  - scenario: train
    seed: 10241
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.3757434428313446
    best_fixed_cost: 1.375763436425252
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.026849197723562496
    best_fixed_cost: 0.027239967413578627
  - scenario: train
    seed: 10243
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.18792885452905408
    best_fixed_cost: 0.332092624647523
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.02960705479520203
    best_fixed_cost: 0.029654156993602188
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.04774135959402078
    best_fixed_cost: 0.04806135164586851
  - scenario: train
    seed: 10246
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.088346349053669
    best_fixed_cost: 1.1286151718366737
  - scenario: train
    seed: 10247
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.5519118446445004
    best_fixed_cost: 0.553148100550666
  - scenario: train
    seed: 10248
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.25943297187260606
    best_fixed_cost: 0.2595145627384394
  - scenario: train
    seed: 10249
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.035291168692145165
    best_fixed_cost: 0.035291168692145165
  - scenario: train
    seed: 10250
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.7029230151273368
    best_fixed_cost: 1.0697150016454469
  - scenario: train
    seed: 10251
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 5.224363996114767
    best_fixed_cost: 5.224400754245391
  - scenario: train
    seed: 10252
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.14504759874205056
    best_fixed_cost: 0.16037909450103385
  - scenario: train
    seed: 10253
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 1.5741837426512837
    best_fixed_cost: 1.8149111428460802
  - scenario: train
    seed: 10254
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 2.679676772228818
    best_fixed_cost: 2.79564502888139
  - scenario: train
    seed: 10255
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.12247668258902979
    best_fixed_cost: 0.12247668258902979
  - scenario: train
    seed: 10256
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.9983705814073107
    best_fixed_cost: 4.529910833012439
  - scenario: train
    seed: 10257
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 26.5355102465632
    best_fixed_cost: 26.53557741969179
  - scenario: train
    seed: 10258
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.9230438986026783
    best_fixed_cost: 1.3495571235812533
  - scenario: train
    seed: 10259
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 28.369492208615533
    best_fixed_cost: 56.33423170350155
  - scenario: train
    seed: 10260
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 9.63050472428054
    best_fixed_cost: 35.41958799581381
  - scenario: train
    seed: 10261
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 4.3706242396472135
    best_fixed_cost: 5.476471394575247
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.5234902895969947
    best_fixed_cost: 0.5616449982421607
  - scenario: train
    seed: 10263
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015695299679449305
    best_fixed_cost: 0.015695299679449305
  - scenario: train
    seed: 10264
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 4.798375760562719
    best_fixed_cost: 5.215916291991978
  - scenario: train
    seed: 10265
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.02291875910303246
    best_fixed_cost: 0.023048794843038373
  - scenario: train
    seed: 10266
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 13.436701823627907
    best_fixed_cost: 16.89413912134584
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.1737162997251702
    best_fixed_cost: 0.17576228373001965
  - scenario: train
    seed: 10268
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 8.250951612832269
    best_fixed_cost: 37.43260185887111
  - scenario: train
    seed: 10269
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 123.51770541416717
    best_fixed_cost: 123.85692699468561
  - scenario: train
    seed: 10270
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.19503579864730866
    best_fixed_cost: 0.30839586465564756
  - scenario: train
    seed: 10271
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 9.863282744589412
    best_fixed_cost: 55.64257754489567
  - scenario: train
    seed: 10272
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.062005003543278
    best_fixed_cost: 2.5096694722158452
  - scenario: train
    seed: 10273
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 6.474161123631861
    best_fixed_cost: 6.4742255476763315
  - scenario: train
    seed: 10274
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.014725590724399764
    best_fixed_cost: 0.014862701249107347
  - scenario: train
    seed: 10275
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.028945177331437224
    best_fixed_cost: 0.028945177331437224
  - scenario: train
    seed: 10276
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 4.758584283021974
    best_fixed_cost: 20.819849291768335
  - scenario: train
    seed: 10277
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.6156599551735381
    best_fixed_cost: 0.9187695453432294
  - scenario: train
    seed: 10278
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0627113568617914
    best_fixed_cost: 0.0627113568617914
  - scenario: train
    seed: 10279
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.5389536949593552
    best_fixed_cost: 0.6168192160202304
  - scenario: train
    seed: 10280
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 32.24800264981793
    best_fixed_cost: 50.018086718936836
  - scenario: train
    seed: 10281
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 1.5487658123618928
    best_fixed_cost: 4.230827977099041
  - scenario: train
    seed: 10282
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.2452495952792631
    best_fixed_cost: 0.27073832095522304
  - scenario: train
    seed: 10283
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.07175048041177971
    best_fixed_cost: 0.07175048041177971
  - scenario: train
    seed: 10284
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.18166506997973297
    best_fixed_cost: 0.1885691784833694
  - scenario: train
    seed: 10285
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.34649430635850476
    best_fixed_cost: 0.4513445191437053
  - scenario: train
    seed: 10286
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 1.0419634702035019
    best_fixed_cost: 1.0829472172239207
  - scenario: train
    seed: 10287
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.196710273660796
    best_fixed_cost: 1.3902065015033733
  - scenario: train
    seed: 10288
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 0.05135345338665183
    best_fixed_cost: 0.051398932263106274
  - scenario: train
    seed: 10289
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02473476207246189
    best_fixed_cost: 0.02473476207246189
  - scenario: train
    seed: 10290
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.1993433124904357
    best_fixed_cost: 0.1993433124904357
  - scenario: train
    seed: 10291
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 22.23278807385391
    best_fixed_cost: 34.128025407543184
  - scenario: train
    seed: 10292
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.5863627763847512
    best_fixed_cost: 0.6077155988410887
  - scenario: train
    seed: 10293
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 7.239718835777525
    best_fixed_cost: 7.540367247661245
  - scenario: train
    seed: 10294
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 28.717709047067025
    best_fixed_cost: 46.755176987405896
  - scenario: train
    seed: 10295
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 227.61803452218186
    best_fixed_cost: 379.25946053947933
  - scenario: train
    seed: 10296
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.05156816722574527
    best_fixed_cost: 0.05320424485026286
  - scenario: train
    seed: 10297
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 1.2834873808416383
    best_fixed_cost: 1.333587022576261
  - scenario: train
    seed: 10298
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 21.466519914747288
    best_fixed_cost: 48.99620480841808
  - scenario: train
    seed: 10299
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.5789295792063284
    best_fixed_cost: 0.7533573971405886
  - scenario: train
    seed: 10300
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 26.606121957510975
    best_fixed_cost: 38.990943780937044
  - scenario: train
    seed: 10301
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 33.48427266854594
    best_fixed_cost: 111.84729049683106
  - scenario: train
    seed: 10302
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.145032826675652
    best_fixed_cost: 79.91324389895516
  - scenario: train
    seed: 10303
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 33.122002693993764
    best_fixed_cost: 35.662628165442555
  - scenario: train
    seed: 10304
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.8281841301784203
    best_fixed_cost: 2.967840408177193
  - scenario: train
    seed: 10305
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.41938104792891095
    best_fixed_cost: 0.4226843098487294
  - scenario: train
    seed: 10306
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 3.6549302354145907
    best_fixed_cost: 3.920069186965997
  - scenario: train
    seed: 10307
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.09246605049802883
    best_fixed_cost: 0.09246626014684255
  - scenario: train
    seed: 10308
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.07047535858941109
    best_fixed_cost: 0.07072340195322391
  - scenario: train
    seed: 10309
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 5.078062598280278
    best_fixed_cost: 5.255257267692624
  - scenario: train
    seed: 10310
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 28.795904225199436
    best_fixed_cost: 53.196525550079414
  - scenario: train
    seed: 10311
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.016925512901118368
    best_fixed_cost: 0.016925512901118368
  - scenario: train
    seed: 10312
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.058094809904414395
    best_fixed_cost: 0.06660835605133604
  - scenario: train
    seed: 10313
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.21368691345532828
    best_fixed_cost: 0.21368691345532828
  - scenario: train
    seed: 10314
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.713499233598344
    best_fixed_cost: 3.293461283014108
  - scenario: train
    seed: 10315
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 31.663388344264984
    best_fixed_cost: 33.70792480722795
  - scenario: train
    seed: 10316
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 40.88437507228585
    best_fixed_cost: 97.40038589438335
  - scenario: train
    seed: 10317
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 0.21851077991194434
    best_fixed_cost: 0.22469981135670206
  - scenario: train
    seed: 10318
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 5.3694877404971155
    best_fixed_cost: 5.863986349392835
  - scenario: train
    seed: 10319
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 41.66495716699289
    best_fixed_cost: 93.58052585282732
  - scenario: train
    seed: 10320
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.241034854924211
    best_fixed_cost: 19.516603530214972
  - scenario: train
    seed: 10321
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 10.260702709501372
    best_fixed_cost: 253.3816599266922
  - scenario: train
    seed: 10322
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 10.606310422837016
    best_fixed_cost: 19.439531029717653
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.09326972620979355
    best_fixed_cost: 0.09748395206266694
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.10437142050161761
    best_fixed_cost: 0.1288497104685902
  - scenario: train
    seed: 10325
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06612540518653222
    best_fixed_cost: 0.06612540518653222
  - scenario: train
    seed: 10326
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 3.8671820230249145
    best_fixed_cost: 12.244517356895983
  - scenario: train
    seed: 10327
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 6.458173356000714
    best_fixed_cost: 31.531059800597824
  - scenario: train
    seed: 10328
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 6.792886842374947
    best_fixed_cost: 8.56297279101043
  - scenario: train
    seed: 10329
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.7562091611788626
    best_fixed_cost: 0.9051032227212661
  - scenario: train
    seed: 10330
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 5.903458328597529
    best_fixed_cost: 37.361760188747134
  - scenario: train
    seed: 10331
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.09986825190511697
    best_fixed_cost: 0.10042722223599646
  - scenario: train
    seed: 10332
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 0.11475925334055785
    best_fixed_cost: 0.11524315364268453
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.15968177907072692
    best_fixed_cost: 0.15992057293166584
  - scenario: train
    seed: 10334
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 1.243682472999669
    best_fixed_cost: 1.3792653982116785
  - scenario: train
    seed: 10335
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 8.880240724274099
    best_fixed_cost: 16.06511381209612
  - scenario: train
    seed: 10336
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 60.75004957016576
    best_fixed_cost: 220.97065433394937
  - scenario: train
    seed: 10337
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 3.6592102645636437
    best_fixed_cost: 14.96446371091884
  - scenario: train
    seed: 10338
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.2706480155463983
    best_fixed_cost: 0.29434241646210535
  - scenario: train
    seed: 10339
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.41713089653845636
    best_fixed_cost: 0.43473528231440417
  - scenario: train
    seed: 10340
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 10.546020273667347
    best_fixed_cost: 62.45833399587219
  - scenario: train
    seed: 10341
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.28536674010788965
    best_fixed_cost: 0.29608907998564393
  - scenario: train
    seed: 10342
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.027471825949744958
    best_fixed_cost: 0.027492179752341923
  - scenario: train
    seed: 10343
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.8192550300642125
    best_fixed_cost: 13.96387664389459
  - scenario: train
    seed: 10344
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 4.697102951986158
    best_fixed_cost: 5.132197092372462
  - scenario: train
    seed: 10345
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.601972865524379
    best_fixed_cost: 3.159690965510796
  - scenario: train
    seed: 10346
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 9.572781861231991
    best_fixed_cost: 51.99699619767091
  - scenario: train
    seed: 10347
    m_c: 316.22776601683796
    b_c: 10000000.0
    total_cost: 6.4514489117754055
    best_fixed_cost: 10.432188211106908
  - scenario: train
    seed: 10348
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 6.438128328914209
    best_fixed_cost: 6.438128328914209
  - scenario: train
    seed: 10349
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.7009740199367088
    best_fixed_cost: 0.7409355217541334
  - scenario: train
    seed: 10350
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 62.042218512761465
    best_fixed_cost: 62.04226510648503
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.031042244564660655
    best_fixed_cost: 0.03377510732059191
  - scenario: train
    seed: 10352
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11126222493974655
    best_fixed_cost: 0.11126222493974655
  - scenario: train
    seed: 10353
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.09584797446484071
    best_fixed_cost: 0.09618909975144638
  - scenario: train
    seed: 10354
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 4.421744307403603
    best_fixed_cost: 12.015695258355315
  - scenario: train
    seed: 10355
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 2.3479457449323857
    best_fixed_cost: 3.4406780329789814
  - scenario: train
    seed: 10356
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.3355300371616052
    best_fixed_cost: 2.601782802693912
  - scenario: train
    seed: 10357
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 17.190143413061175
    best_fixed_cost: 23.067305748059226
  - scenario: train
    seed: 10358
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 12.762544836046509
    best_fixed_cost: 12.762544836046509
  - scenario: train
    seed: 10359
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.7498368106923763
    best_fixed_cost: 0.96771564711457
  - scenario: train
    seed: 10360
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.5367958331650718
    best_fixed_cost: 0.9914055520381484
  - scenario: train
    seed: 10361
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 37.79606902443506
    best_fixed_cost: 116.04782006592883
  - scenario: train
    seed: 10362
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 2.98382495406484
    best_fixed_cost: 3.3484582474598312
  - scenario: train
    seed: 10363
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.1353455291454824
    best_fixed_cost: 2.712262499076025
  - scenario: train
    seed: 10364
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.6711476502927599
    best_fixed_cost: 0.6790329833871896
  - scenario: train
    seed: 10365
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.39476905912507904
    best_fixed_cost: 0.45974580075444615
  - scenario: train
    seed: 10366
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.014934487257973562
    best_fixed_cost: 0.014934487257973562
  - scenario: train
    seed: 10367
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.22375861782983275
    best_fixed_cost: 0.2438556754397883
  - scenario: train
    seed: 10368
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 4.819894563093353
    best_fixed_cost: 6.0761682833174575
  - scenario: train
    seed: 10369
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 7.345357997349673
    best_fixed_cost: 7.486608113178308
  - scenario: train
    seed: 10370
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 4.499536182924938
    best_fixed_cost: 4.758937095570251
  - scenario: train
    seed: 10371
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.6091782466342495
    best_fixed_cost: 0.654526840255895
  - scenario: train
    seed: 10372
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.770993872955127
    best_fixed_cost: 2.8794965058813657
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.13243279403456582
    best_fixed_cost: 0.13265433730180906
  - scenario: train
    seed: 10374
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 12.048155593694899
    best_fixed_cost: 37.830996871065075
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.06679433976506421
    best_fixed_cost: 0.06995983032216226
  - scenario: train
    seed: 10376
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.0585626185269449
    best_fixed_cost: 0.05880487056226489
  - scenario: train
    seed: 10377
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.703978251544967
    best_fixed_cost: 11.411166282449846
  - scenario: train
    seed: 10378
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.3763501350134358
    best_fixed_cost: 0.3763501350134358
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.06922967856894671
    best_fixed_cost: 0.07013097932303747
  - scenario: train
    seed: 10380
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.7208019030671249
    best_fixed_cost: 1.8515494401682622
  - scenario: train
    seed: 10381
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.82871204516405
    best_fixed_cost: 3.0512444652081427
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.18202511699933813
    best_fixed_cost: 0.26003771470894743
  - scenario: train
    seed: 10383
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 9.095008289617875
    best_fixed_cost: 82.61918198976133
  - scenario: train
    seed: 10384
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 1.140392890445376
    best_fixed_cost: 2.6175122756011255
  - scenario: train
    seed: 10385
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 0.9325743810268428
    best_fixed_cost: 1.0560830786314968
  - scenario: train
    seed: 10386
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.29976248416581286
    best_fixed_cost: 0.32465068714535195
  - scenario: train
    seed: 10387
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 1.173857135908718
    best_fixed_cost: 1.6524897757321422
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.1377212332627814
    best_fixed_cost: 0.1740597812968458
  - scenario: train
    seed: 10389
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 26.862247142303488
    best_fixed_cost: 75.13083320386754
  - scenario: train
    seed: 10390
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 1.1321904720714457
    best_fixed_cost: 1.1570948429509338
  - scenario: train
    seed: 10391
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 4.635665158280675
    best_fixed_cost: 4.635665158280675
  - scenario: train
    seed: 10392
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 17.60287365320604
    best_fixed_cost: 20.078719291612636
  - scenario: train
    seed: 10393
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 10.3757504752051
    best_fixed_cost: 66.55636393158619
  - scenario: train
    seed: 10394
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 3.6903836579132987
    best_fixed_cost: 9.610808292039824
  - scenario: train
    seed: 10395
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.10478692670444416
    best_fixed_cost: 0.10478692670444416
  - scenario: train
    seed: 10396
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.09134583428117232
    best_fixed_cost: 0.09145560776946962
  - scenario: train
    seed: 10397
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01325058989419167
    best_fixed_cost: 0.01325058989419167
  - scenario: train
    seed: 10398
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.727297651477474
    best_fixed_cost: 2.8495124984428997
  - scenario: train
    seed: 10399
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.6998778594710513
    best_fixed_cost: 1.8968288129232023
  - scenario: train
    seed: 10400
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 14.849829851836468
    best_fixed_cost: 49.365810437938215
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.13288538444682205
    best_fixed_cost: 0.13584370780583593
  - scenario: train
    seed: 10402
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.3617793226640723
    best_fixed_cost: 0.3699244692112007
  - scenario: train
    seed: 10403
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 3.0996046076537604
    best_fixed_cost: 4.874387656431857
  - scenario: train
    seed: 10404
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 12.100896880053096
    best_fixed_cost: 20.535706165253604
  - scenario: train
    seed: 10405
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.08277217420206127
    best_fixed_cost: 0.08818641243634391
  - scenario: train
    seed: 10406
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 2.0542965162634803
    best_fixed_cost: 4.432738518399068
  - scenario: train
    seed: 10407
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 1.7690008336868668
    best_fixed_cost: 5.298247837999862
  - scenario: train
    seed: 10408
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 38.55693537532287
    best_fixed_cost: 78.29853695883233
  - scenario: train
    seed: 10409
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 3.9962925354999066
    best_fixed_cost: 4.580144200951548
  - scenario: train
    seed: 10410
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 55.258567742858204
    best_fixed_cost: 221.67429513595457
  - scenario: train
    seed: 10411
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.1841056646401681
    best_fixed_cost: 0.18411292123135126
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.028174721411063027
    best_fixed_cost: 0.028353999447677945
  - scenario: train
    seed: 10413
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05975981851801615
    best_fixed_cost: 0.05975981851801615
  - scenario: train
    seed: 10414
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.7444028360758029
    best_fixed_cost: 0.9632552520705333
  - scenario: train
    seed: 10415
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.10164001945733694
    best_fixed_cost: 0.10164001945733694
  - scenario: train
    seed: 10416
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 64.68001629906439
    best_fixed_cost: 81.89221221902933
  - scenario: train
    seed: 10417
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 10.522851744907012
    best_fixed_cost: 11.39443742926585
  - scenario: train
    seed: 10418
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 18.916215792883534
    best_fixed_cost: 21.880943594334695
  - scenario: train
    seed: 10419
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 15.115462876289747
    best_fixed_cost: 15.213685337969066
  - scenario: train
    seed: 10420
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.04014452811595477
    best_fixed_cost: 0.04014452811595477
  - scenario: train
    seed: 10421
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 0.07194304674646491
    best_fixed_cost: 0.07222443135446505
  - scenario: train
    seed: 10422
    m_c: 316.22776601683796
    b_c: 10000000.0
    total_cost: 4.030148589149912
    best_fixed_cost: 7.394918908386837
  - scenario: train
    seed: 10423
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.10841245849848861
    best_fixed_cost: 0.11948552240838214
  - scenario: train
    seed: 10424
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 15.783325724303701
    best_fixed_cost: 22.024310550330572
  - scenario: train
    seed: 10425
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.094006473162819
    best_fixed_cost: 1.2479173455912005
  - scenario: train
    seed: 10426
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 2.4767048378740295
    best_fixed_cost: 4.370730192608197
  - scenario: train
    seed: 10427
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 9.013153815179262
    best_fixed_cost: 27.918744299928232
  - scenario: train
    seed: 10428
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.14241660536457817
    best_fixed_cost: 0.14241660536457817
  - scenario: train
    seed: 10429
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 13.450705983364601
    best_fixed_cost: 22.36018337436454
  - scenario: train
    seed: 10430
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 9.40581258096566
    best_fixed_cost: 10.020993767167665
  - scenario: train
    seed: 10431
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 16.372785325500757
    best_fixed_cost: 18.370248935495443
  - scenario: train
    seed: 10432
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 8.225312706282194
    best_fixed_cost: 42.18662390059565
  - scenario: train
    seed: 10433
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 2.1440496834625624
    best_fixed_cost: 6.8191807400342626
  - scenario: train
    seed: 10434
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.10023634916142067
    best_fixed_cost: 0.10252894644810158
  - scenario: train
    seed: 10435
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0355075737304074
    best_fixed_cost: 0.0355075737304074
  - scenario: train
    seed: 10436
    m_c: 10.0
    b_c: 100000.0
    total_cost: 28.16951113114331
    best_fixed_cost: 125.89666105453762
  - scenario: train
    seed: 10437
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 9.138842878330568
    best_fixed_cost: 33.92838686750063
  - scenario: train
    seed: 10438
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 28.120063630852833
    best_fixed_cost: 36.80443984895604
  - scenario: train
    seed: 10439
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.4870613351047202
    best_fixed_cost: 1.6713783558120772
  - scenario: train
    seed: 10440
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 15.432231146420353
    best_fixed_cost: 16.485916910474064
  - scenario: train
    seed: 10441
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 11.964112149768354
    best_fixed_cost: 14.188778154977268
  - scenario: train
    seed: 10442
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 116.32462210668874
    best_fixed_cost: 117.76948975366199
  - scenario: train
    seed: 10443
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 5.479097509231638
    best_fixed_cost: 6.726557918613787
  - scenario: train
    seed: 10444
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 6.7019072053801825
    best_fixed_cost: 8.116341386399913
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.17146574314973442
    best_fixed_cost: 0.17343015740788514
  - scenario: train
    seed: 10446
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 9.208534328937032
    best_fixed_cost: 10.195650879926367
  - scenario: train
    seed: 10447
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 13.535861883449993
    best_fixed_cost: 178.92680098126394
  - scenario: train
    seed: 10448
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 5.730549408669728
    best_fixed_cost: 9.109358211551825
  - scenario: train
    seed: 10449
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 9.367033427141164
    best_fixed_cost: 20.172931698000607
  - scenario: train
    seed: 10450
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.3505091647941771
    best_fixed_cost: 0.3507557469574325
  - scenario: train
    seed: 10451
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 2.424986574899952
    best_fixed_cost: 2.5281857500759046
  - scenario: train
    seed: 10452
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 11.303094562961675
    best_fixed_cost: 69.09146355023991
  - scenario: train
    seed: 10453
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.3212356499331002
    best_fixed_cost: 0.3316377672624593
  - scenario: train
    seed: 10454
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 16.887921914695177
    best_fixed_cost: 18.574637830547445
  - scenario: train
    seed: 10455
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.2924893065901728
    best_fixed_cost: 1.7992735205592245
  - scenario: train
    seed: 10456
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.5386030582209307
    best_fixed_cost: 0.5386056011259719
  - scenario: train
    seed: 10457
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 0.5152424963331477
    best_fixed_cost: 0.6945534870326886
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.03723421554631738
    best_fixed_cost: 0.03876033418807623
  - scenario: train
    seed: 10459
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.764827063923524
    best_fixed_cost: 0.9403418932063853
  - scenario: train
    seed: 10460
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.6805975696034411
    best_fixed_cost: 0.7391088906616394
  - scenario: train
    seed: 10461
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.205297424362172
    best_fixed_cost: 2.550806125230101
  - scenario: train
    seed: 10462
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 13.291258950500612
    best_fixed_cost: 15.429236313152614
  - scenario: train
    seed: 10463
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03869848003730332
    best_fixed_cost: 0.03869848003730332
  - scenario: train
    seed: 10464
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 15.963906691728823
    best_fixed_cost: 31.81105588298479
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.20151266345887578
    best_fixed_cost: 0.2182324180510387
  - scenario: train
    seed: 10466
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.313895871269143
    best_fixed_cost: 3.243507705296036
  - scenario: train
    seed: 10467
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 0.24514699067832132
    best_fixed_cost: 0.2554481390743046
  - scenario: train
    seed: 10468
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 1.101783259421165
    best_fixed_cost: 1.121243748160672
  - scenario: train
    seed: 10469
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 3.3109559981899253
    best_fixed_cost: 3.3861490656734627
  - scenario: train
    seed: 10470
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 29.873895459776204
    best_fixed_cost: 45.530196957627446
  - scenario: train
    seed: 10471
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 7.375496306473896
    best_fixed_cost: 65.01792179456517
  - scenario: train
    seed: 10472
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015740165123898087
    best_fixed_cost: 0.015740165123898087
  - scenario: train
    seed: 10473
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0266033508078127
    best_fixed_cost: 0.0266033508078127
  - scenario: train
    seed: 10474
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 1.0721403678199957
    best_fixed_cost: 1.3094807157288244
  - scenario: train
    seed: 10475
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 2.392966945890879
    best_fixed_cost: 2.392966945890879
  - scenario: train
    seed: 10476
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 10.405869143268424
    best_fixed_cost: 57.24454023531723
  - scenario: train
    seed: 10477
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.021309485140457864
    best_fixed_cost: 0.021309485140457864
  - scenario: train
    seed: 10478
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.04773534263397864
    best_fixed_cost: 0.04773534263397864
  - scenario: train
    seed: 10479
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.3062724829597931
    best_fixed_cost: 1.3062828597319673
  - scenario: train
    seed: 10480
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.09590216327732151
    best_fixed_cost: 0.09881998346713956
  - scenario: train
    seed: 10481
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 3.190061802738472
    best_fixed_cost: 3.33401719428267
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.12855619332139928
    best_fixed_cost: 0.12886039522636236
  - scenario: train
    seed: 10483
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.15326756402761327
    best_fixed_cost: 0.19576152558909463
  - scenario: train
    seed: 10484
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.029042697652274057
    best_fixed_cost: 0.029042697652274057
  - scenario: train
    seed: 10485
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 1.9964703909084256
    best_fixed_cost: 2.4567085819505543
  - scenario: train
    seed: 10486
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.4005085709338492
    best_fixed_cost: 1.4585712916233442
  - scenario: train
    seed: 10487
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.421856241104905
    best_fixed_cost: 1.4218660458121346
  - scenario: train
    seed: 10488
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.09060329754604335
    best_fixed_cost: 0.09060329754604335
  - scenario: train
    seed: 10489
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.07007058016696513
    best_fixed_cost: 0.07007058016696513
  - scenario: train
    seed: 10490
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.05107745591653281
    best_fixed_cost: 0.05130298837391957
  - scenario: train
    seed: 10491
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 9.300958443034023
    best_fixed_cost: 26.20317404951856
  - scenario: train
    seed: 10492
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 3.4901754272876233
    best_fixed_cost: 6.533734011688859
  - scenario: train
    seed: 10493
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.1078756244232244
    best_fixed_cost: 0.12985838208083592
  - scenario: train
    seed: 10494
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.6165609532461837
    best_fixed_cost: 0.6166324339802791
  - scenario: train
    seed: 10495
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 1.805308547006554
    best_fixed_cost: 1.8307493415552147
  - scenario: train
    seed: 10496
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.12282783578145479
    best_fixed_cost: 0.12282783578145479
  - scenario: train
    seed: 10497
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 6.540524580849616
    best_fixed_cost: 8.649432435345346
  - scenario: train
    seed: 10498
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.7614766160021282
    best_fixed_cost: 0.7614766160021282
  - scenario: train
    seed: 10499
    m_c: 1000.0
    b_c: 31622776.60168379
    total_cost: 5.0804733659718595
    best_fixed_cost: 11.511769531403445
  open: true
- preference: 0.25
  oracle_const: 9.85237868454205
  best_fixed: 24.238011174020645
  ratio: 0.40648461681964476
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.047680273143803825
    best_fixed_cost: 0.05033698485303354
  - scenario: paper_fig7
    seed: 101
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.044951081127320526
    best_fixed_cost: 0.04989818675783307
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.05787209899011461
    best_fixed_cost: 0.06277201571429544
  - scenario: paper_fig7
    seed: 103
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.04656522756908316
    best_fixed_cost: 0.05275185244337413
  - scenario: paper_fig11
    seed: 100
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.610973280680504
    best_fixed_cost: 2.6109782015507617
  - scenario: paper_fig11
    seed: 101
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.59312494606793
    best_fixed_cost: 2.5931386732016763
  - scenario: paper_fig11
    seed: 102
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.6122811318636616
    best_fixed_cost: 2.6123401797415164
  - scenario: paper_fig11
    seed: 103
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 2.609626440637387
    best_fixed_cost: 2.6096264406373906
  - scenario: paper_fig12
    seed: 100
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 6.3674374390174435
    best_fixed_cost: 10.280002368391775
  - scenario: paper_fig12
    seed: 101
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 6.381102207080844
    best_fixed_cost: 9.625557028062245
  - scenario: paper_fig12
    seed: 102
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 6.392246036867278
    best_fixed_cost: 9.597561163146237
  - scenario: paper_fig12
    seed: 103
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 6.3470939724779365
    best_fixed_cost: 10.428625418906751
  - scenario: paper_fig13
    seed: 100
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 1.5758463792030821
    best_fixed_cost: 1.7380514757665977
  - scenario: paper_fig13
    seed: 101
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 1.5784025440250868
    best_fixed_cost: 1.6798994321891327
  - scenario: paper_fig13
    seed: 102
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.5782598303085655
    best_fixed_cost: 1.6775854628664122
  - scenario: paper_fig13
    seed: 103
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 1.57140679792392
    best_fixed_cost: 1.751616043384701
  - scenario: paper_fig14
    seed: 100
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 4.105646181109181
    best_fixed_cost: 7.736468708002954
  - scenario: paper_fig14
    seed: 101
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 4.178081181615019
    best_fixed_cost: 7.068337568557043
  - scenario: paper_fig14
    seed: 102
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.173292263124112
    best_fixed_cost: 7.047749416118037
  - scenario: paper_fig14
    seed: 103
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 4.1157184568115435
    best_fixed_cost: 7.914058060261436
  - scenario: train
    seed: 10000
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 11.973541634183661
    best_fixed_cost: 18.043267954647703
  - scenario: train
    seed: 10001
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 26.70142393800359
    best_fixed_cost: 26.70142393800359
  - scenario: train
    seed: 10002
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 6.661967902902154
    best_fixed_cost: 7.312658586642762
  - scenario: train
    seed: 10003
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.503343247371631
    best_fixed_cost: 2.503359447398034
  - scenario: train
    seed: 10004
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.20537637395069616
    best_fixed_cost: 0.35395764573781097
  - scenario: train
    seed: 10005
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.03131676199282668
    best_fixed_cost: 0.03131676199282668
  - scenario: train
    seed: 10006
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 56.7270762799901
    best_fixed_cost: 112.59148370068392
  - scenario: train
    seed: 10007
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 4.033685612744547
    best_fixed_cost: 8.126106700492958
  - scenario: train
    seed: 10008
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 8.813219450750069
    best_fixed_cost: 19.101708533257188
  - scenario: train
    seed: 10009
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.6731547927677648
    best_fixed_cost: 1.8674851015945961
  - scenario: train
    seed: 10010
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 14.034674902671638
    best_fixed_cost: 25.698245337226
  - scenario: train
    seed: 10011
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 10.325499140514939
    best_fixed_cost: 47.591879057319254
  - scenario: train
    seed: 10012
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 6.292082590209272
    best_fixed_cost: 6.5162064208430355
  - scenario: train
    seed: 10013
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.03534999781879972
    best_fixed_cost: 0.04353477713682637
  - scenario: train
    seed: 10014
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012543834273513917
    best_fixed_cost: 0.012543834273513917
  - scenario: train
    seed: 10015
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 20.538894288462323
    best_fixed_cost: 25.219500841931534
  - scenario: train
    seed: 10016
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.14608387783940605
    best_fixed_cost: 0.15699579272629474
  - scenario: train
    seed: 10017
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 14.08540676129971
    best_fixed_cost: 19.003066133130428
  - scenario: train
    seed: 10018
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.583633649616836
    best_fixed_cost: 0.5976361759256998
  - scenario: train
    seed: 10019
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.07611946587608791
    best_fixed_cost: 0.07646183822121708
  - scenario: train
    seed: 10020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.023740281393722945
    best_fixed_cost: 0.023740281393722945
  - scenario: train
    seed: 10021
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.061100061423439746
    best_fixed_cost: 0.061100061423439746
  - scenario: train
    seed: 10022
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 2.9894067300411624
    best_fixed_cost: 5.911676767571535
  - scenario: train
    seed: 10023
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 21.720840938173602
    best_fixed_cost: 24.651170702398677
  - scenario: train
    seed: 10024
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 8.12993083473716
    best_fixed_cost: 9.060718522809148
  - scenario: train
    seed: 10025
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.036754899273061394
    best_fixed_cost: 0.0367638205739341
  - scenario: train
    seed: 10026
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 1.7016460210829498
    best_fixed_cost: 1.7016535383589941
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.27972677357932735
    best_fixed_cost: 0.470708844261848
  - scenario: train
    seed: 10028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.023138725351103194
    best_fixed_cost: 0.023138725351103194
  - scenario: train
    seed: 10029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012326541303282024
    best_fixed_cost: 0.012326541303282024
  - scenario: train
    seed: 10030
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 4.691701041230061
    best_fixed_cost: 12.907748132186574
  - scenario: train
    seed: 10031
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.038522335225003965
    best_fixed_cost: 0.038522335225003965
  - scenario: train
    seed: 10032
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.70780834708393
    best_fixed_cost: 1.4744455244429275
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.015971826928569542
    best_fixed_cost: 0.017309511216936288
  - scenario: train
    seed: 10034
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 4.920147893935805
    best_fixed_cost: 5.98098850998475
  - scenario: train
    seed: 10035
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 49.43866735714206
    best_fixed_cost: 149.20244659431438
  - scenario: train
    seed: 10036
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 7.048717688989543
    best_fixed_cost: 7.192705949349292
  - scenario: train
    seed: 10037
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 13.956185284578133
    best_fixed_cost: 19.81012298046372
  - scenario: train
    seed: 10038
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 1.6169880414384687
    best_fixed_cost: 2.3245641737905514
  - scenario: train
    seed: 10039
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.12359902301946808
    best_fixed_cost: 0.13160439360116838
  - scenario: train
    seed: 10040
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 69.51722725870552
    best_fixed_cost: 235.7556330754042
  - scenario: train
    seed: 10041
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 8.954875050936444
    best_fixed_cost: 14.64545476331789
  - scenario: train
    seed: 10042
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.45623850573098
    best_fixed_cost: 19.846140350199974
  - scenario: train
    seed: 10043
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 28.27905945877517
    best_fixed_cost: 254.78712249756484
  - scenario: train
    seed: 10044
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 8.084415111353536
    best_fixed_cost: 13.767813905613213
  - scenario: train
    seed: 10045
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 39.88015441512364
    best_fixed_cost: 177.1930976260202
  - scenario: train
    seed: 10046
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.6559865358520475
    best_fixed_cost: 0.7441181244429915
  - scenario: train
    seed: 10047
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 1.7443137731189597
    best_fixed_cost: 2.5325983083613717
  - scenario: train
    seed: 10048
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 4.414465972057728
    best_fixed_cost: 4.7066937113463485
  - scenario: train
    seed: 10049
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.0687468654951886
    best_fixed_cost: 1.0687593085165528
  - scenario: train
    seed: 10050
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 18.725319759540405
    best_fixed_cost: 50.66312785642716
  - scenario: train
    seed: 10051
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.05772972037437281
    best_fixed_cost: 0.058147314709768465
  - scenario: train
    seed: 10052
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.65979527174248
    best_fixed_cost: 0.696204518044075
  - scenario: train
    seed: 10053
    m_c: 100.0
    b_c: 100000.0
    total_cost: 19.724856120837593
    best_fixed_cost: 48.72719036755513
  - scenario: train
    seed: 10054
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 4.084885167206532
    best_fixed_cost: 4.085246266282287
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.08734843028728612
    best_fixed_cost: 0.15744889594529052
  - scenario: train
    seed: 10056
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.28104177580811496
    best_fixed_cost: 0.28936751352369455
  - scenario: train
    seed: 10057
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.2954796934497816
    best_fixed_cost: 1.31104723042995
  - scenario: train
    seed: 10058
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.9636780629474297
    best_fixed_cost: 5.112503916870969
  - scenario: train
    seed: 10059
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.8488434104411056
    best_fixed_cost: 4.442962865864926
  - scenario: train
    seed: 10060
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.1249764754145346
    best_fixed_cost: 0.14039412241882018
  - scenario: train
    seed: 10061
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.8203125700913476
    best_fixed_cost: 0.8215574287452034
  - scenario: train
    seed: 10062
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 10.112127682810128
    best_fixed_cost: 11.047750166558565
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.13974383665523854
    best_fixed_cost: 0.15521848074995062
  - scenario: train
    seed: 10064
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.6557824982203639
    best_fixed_cost: 0.8450700996532055
  - scenario: train
    seed: 10065
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.1026340400508553
    best_fixed_cost: 0.1026340400508553
  - scenario: train
    seed: 10066
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 7.4183140575057855
    best_fixed_cost: 15.419098297992269
  - scenario: train
    seed: 10067
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 32.70520197856401
    best_fixed_cost: 100.26903443502653
  - scenario: train
    seed: 10068
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.5752610142148317
    best_fixed_cost: 0.5752655444026924
  - scenario: train
    seed: 10069
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 24.79626216870352
    best_fixed_cost: 208.9762152272637
  - scenario: train
    seed: 10070
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01707275175244998
    best_fixed_cost: 0.01707275175244998
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.38631500712766054
    best_fixed_cost: 0.4430141351375872
  - scenario: train
    seed: 10072
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 3.211919926927993
    best_fixed_cost: 7.180436768721338
  - scenario: train
    seed: 10073
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 25.960997654665878
    best_fixed_cost: 164.63435566624915
  - scenario: train
    seed: 10074
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 3.330069694941597
    best_fixed_cost: 5.274351024527843
  - scenario: train
    seed: 10075
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.04434340770525674
    best_fixed_cost: 0.04828210414022302
  - scenario: train
    seed: 10076
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 2.2880374348374133
    best_fixed_cost: 3.0763235152721067
  - scenario: train
    seed: 10077
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 21.366509965577134
    best_fixed_cost: 34.83660256975292
  - scenario: train
    seed: 10078
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 59.961959106408806
    best_fixed_cost: 59.96202226643088
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.017105524904536436
    best_fixed_cost: 0.017172091439592155
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.060128791955012806
    best_fixed_cost: 0.08332505957135465
  - scenario: train
    seed: 10081
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.7088825438871975
    best_fixed_cost: 8.657114972907959
  - scenario: train
    seed: 10082
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 13.771981884031758
    best_fixed_cost: 15.686211349965792
  - scenario: train
    seed: 10083
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 7.105150983999418
    best_fixed_cost: 11.552182528698633
  - scenario: train
    seed: 10084
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012855673163028339
    best_fixed_cost: 0.012855673163028339
  - scenario: train
    seed: 10085
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.04023510629388398
    best_fixed_cost: 0.049200229132752814
  - scenario: train
    seed: 10086
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 7.867904712524367
    best_fixed_cost: 14.246357279285391
  - scenario: train
    seed: 10087
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06989356984391987
    best_fixed_cost: 0.06989356984391987
  - scenario: train
    seed: 10088
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 7.420587723727581
    best_fixed_cost: 7.447091227720827
  - scenario: train
    seed: 10089
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.021430227674743386
    best_fixed_cost: 0.02890318097963647
  - scenario: train
    seed: 10090
    m_c: 31622.776601683792
    b_c: 3162277.6601683795
    total_cost: 2.5523839210787758
    best_fixed_cost: 3.802754487887856
  - scenario: train
    seed: 10091
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.1859902219475297
    best_fixed_cost: 0.20727980478456925
  - scenario: train
    seed: 10092
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.39639717774725003
    best_fixed_cost: 0.5784444528378853
  - scenario: train
    seed: 10093
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 19.927137061350574
    best_fixed_cost: 56.83192189488446
  - scenario: train
    seed: 10094
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.15927090781513484
    best_fixed_cost: 0.20493605092483766
  - scenario: train
    seed: 10095
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 10.848011510095617
    best_fixed_cost: 46.47313615734971
  - scenario: train
    seed: 10096
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 11.94854492532522
    best_fixed_cost: 12.124569965554102
  - scenario: train
    seed: 10097
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.2196850829902165
    best_fixed_cost: 0.5654257752131491
  - scenario: train
    seed: 10098
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 5.89531847201625
    best_fixed_cost: 6.699825110689411
  - scenario: train
    seed: 10099
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 13.602365932871916
    best_fixed_cost: 13.602365932871916
  - scenario: train
    seed: 10100
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 25.72396841523001
    best_fixed_cost: 123.53943900851777
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.06764526427563469
    best_fixed_cost: 0.08393832786466363
  - scenario: train
    seed: 10102
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 8.686287716793476
    best_fixed_cost: 13.757216121918841
  - scenario: train
    seed: 10103
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.961473356782541
    best_fixed_cost: 2.9614741260394126
  - scenario: train
    seed: 10104
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 8.751643109012198
    best_fixed_cost: 22.799674449905893
  - scenario: train
    seed: 10105
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.17657939865985584
    best_fixed_cost: 0.17657939865985584
  - scenario: train
    seed: 10106
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 10.667265500122793
    best_fixed_cost: 14.086536801256994
  - scenario: train
    seed: 10107
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 17.37494638981273
    best_fixed_cost: 59.270437670339334
  - scenario: train
    seed: 10108
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 4.693127319015559
    best_fixed_cost: 13.557364140288058
  - scenario: train
    seed: 10109
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 19.537133736352946
    best_fixed_cost: 39.51592720667429
  - scenario: train
    seed: 10110
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.046848536000736754
    best_fixed_cost: 0.046848536000736754
  - scenario: train
    seed: 10111
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.09742006147567119
    best_fixed_cost: 0.13041244279748285
  - scenario: train
    seed: 10112
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 22.801549468252748
    best_fixed_cost: 220.77550525071854
  - scenario: train
    seed: 10113
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 4.102198430440771
    best_fixed_cost: 7.957903765090709
  - scenario: train
    seed: 10114
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.031653159880480244
    best_fixed_cost: 0.031653159880480244
  - scenario: train
    seed: 10115
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 9.023088488334048
    best_fixed_cost: 41.16029201486319
  - scenario: train
    seed: 10116
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 9.558086643383717
    best_fixed_cost: 25.903170601966522
  - scenario: train
    seed: 10117
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.5187583845478556
    best_fixed_cost: 2.681791378908892
  - scenario: train
    seed: 10118
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 6.504411963042172
    best_fixed_cost: 17.88742432736273
  - scenario: train
    seed: 10119
    m_c: 10.0
    b_c: 100000.0
    total_cost: 11.402693162570193
    best_fixed_cost: 29.918288224062547
  - scenario: train
    seed: 10120
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.7993941940066387
    best_fixed_cost: 3.236144534280773
  - scenario: train
    seed: 10121
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.2874127154235876
    best_fixed_cost: 0.5367170640073825
  - scenario: train
    seed: 10122
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 22.001866654556373
    best_fixed_cost: 23.874897932886846
  - scenario: train
    seed: 10123
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.29770700953906953
    best_fixed_cost: 0.29840542127942715
  - scenario: train
    seed: 10124
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 161.21689360435388
    best_fixed_cost: 241.5310647798884
  - scenario: train
    seed: 10125
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.2361983681982076
    best_fixed_cost: 0.2680613900792655
  - scenario: train
    seed: 10126
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.27302642289736856
    best_fixed_cost: 1.0058013728095032
  - scenario: train
    seed: 10127
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.13609722959906329
    best_fixed_cost: 0.13612780778766406
  - scenario: train
    seed: 10128
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 14.048379211592552
    best_fixed_cost: 39.40345746313354
  - scenario: train
    seed: 10129
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 9.962361217294962
    best_fixed_cost: 11.33095003999918
  - scenario: train
    seed: 10130
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 7.16224600828777
    best_fixed_cost: 7.162360403710931
  - scenario: train
    seed: 10131
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.2572452410120228
    best_fixed_cost: 0.2573666446153
  - scenario: train
    seed: 10132
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.0907862316116295
    best_fixed_cost: 0.09118710519716429
  - scenario: train
    seed: 10133
    m_c: 1.0
    b_c: 100000.0
    total_cost: 17.13461931909254
    best_fixed_cost: 76.87362533189932
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.02858519026063632
    best_fixed_cost: 0.02866737281717784
  - scenario: train
    seed: 10135
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 16.594916869715526
    best_fixed_cost: 30.346859050086756
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.07766444993458813
    best_fixed_cost: 0.09110842675831199
  - scenario: train
    seed: 10137
    m_c: 100000.0
    b_c: 100.0
    total_cost: 0.4234631667941424
    best_fixed_cost: 0.672130194297062
  - scenario: train
    seed: 10138
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.047815115709306265
    best_fixed_cost: 0.0559293178993067
  - scenario: train
    seed: 10139
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 1.2082477663353874
    best_fixed_cost: 1.3389305215229155
  - scenario: train
    seed: 10140
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.3543516816709054
    best_fixed_cost: 3.2851023847406458
  - scenario: train
    seed: 10141
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 14.191866654152046
    best_fixed_cost: 41.18845554262985
  - scenario: train
    seed: 10142
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 6.79599673467951
    best_fixed_cost: 22.378352765341283
  - scenario: train
    seed: 10143
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.17852661897773286
    best_fixed_cost: 0.5470943187855747
  - scenario: train
    seed: 10144
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.024322479731538237
    best_fixed_cost: 0.024322479731538237
  - scenario: train
    seed: 10145
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 13.733577465337259
    best_fixed_cost: 13.733587663514395
  - scenario: train
    seed: 10146
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 8.716305463201419
    best_fixed_cost: 11.11290499442949
  - scenario: train
    seed: 10147
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 11.639394588485708
    best_fixed_cost: 15.66930065748635
  - scenario: train
    seed: 10148
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 22.835444179687094
    best_fixed_cost: 33.784802285913486
  - scenario: train
    seed: 10149
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 2.8488281956559893
    best_fixed_cost: 6.668060658486093
  - scenario: train
    seed: 10150
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 1.5494812347987303
    best_fixed_cost: 2.7263819752653853
  - scenario: train
    seed: 10151
    m_c: 1000.0
    b_c: 100.0
    total_cost: 0.056047873546224154
    best_fixed_cost: 0.06657405503170892
  - scenario: train
    seed: 10152
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.040674728436556076
    best_fixed_cost: 0.040674728436556076
  - scenario: train
    seed: 10153
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 4.708722406446441
    best_fixed_cost: 5.098467131292608
  - scenario: train
    seed: 10154
    m_c: 10.0
    b_c: 100000.0
    total_cost: 46.202608326145516
    best_fixed_cost: 119.1959857743482
  - scenario: train
    seed: 10155
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 58.231043894864584
    best_fixed_cost: 118.6539802096642
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.018881596339474147
    best_fixed_cost: 0.01903208426950733
  - scenario: train
    seed: 10157
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 15.989484236546062
    best_fixed_cost: 21.740589537989443
  - scenario: train
    seed: 10158
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 5.906220334858138
    best_fixed_cost: 6.87384889435872
  - scenario: train
    seed: 10159
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.026783979657531397
    best_fixed_cost: 0.026783979657531397
  - scenario: train
    seed: 10160
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 3.1936002616880677
    best_fixed_cost: 3.898414014412362
  - scenario: train
    seed: 10161
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 26.505334273544417
    best_fixed_cost: 161.1140191180549
  - scenario: train
    seed: 10162
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 4.997601491398812
    best_fixed_cost: 5.045528912582396
  - scenario: train
    seed: 10163
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 33.30099451895296
    best_fixed_cost: 38.786963839763075
  - scenario: train
    seed: 10164
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.07604090335490758
    best_fixed_cost: 0.10733535182642769
  - scenario: train
    seed: 10165
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.13342563565867221
    best_fixed_cost: 0.1650045044157737
  - scenario: train
    seed: 10166
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 13.906791826414496
    best_fixed_cost: 25.254957638957563
  - scenario: train
    seed: 10167
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 2.9647688356224977
    best_fixed_cost: 3.2089153999930815
  - scenario: train
    seed: 10168
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.377955307497854
    best_fixed_cost: 2.54053107196989
  - scenario: train
    seed: 10169
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 8.934161635376242
    best_fixed_cost: 9.368497393688353
  - scenario: train
    seed: 10170
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 12.268979961248965
    best_fixed_cost: 26.66835740466034
  - scenario: train
    seed: 10171
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.05535804110733344
    best_fixed_cost: 0.05797207859089578
  - scenario: train
    seed: 10172
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 15.89842192181933
    best_fixed_cost: 25.053680573580547
  - scenario: train
    seed: 10173
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 5.921033657668328
    best_fixed_cost: 10.03532883621184
  - scenario: train
    seed: 10174
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 7.66033633532126
    best_fixed_cost: 10.812218676668687
  - scenario: train
    seed: 10175
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 20.84104065900346
    best_fixed_cost: 26.93536095980697
  - scenario: train
    seed: 10176
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.16303333339183218
    best_fixed_cost: 0.16314202075983725
  - scenario: train
    seed: 10177
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02226057415233976
    best_fixed_cost: 0.02226057415233976
  - scenario: train
    seed: 10178
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 27.71536613971308
    best_fixed_cost: 38.65751057319821
  - scenario: train
    seed: 10179
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 25.27012715349747
    best_fixed_cost: 178.1910420999503
  - scenario: train
    seed: 10180
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 17.562847622188983
    best_fixed_cost: 20.73582177746449
  - scenario: train
    seed: 10181
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.026962754569182793
    best_fixed_cost: 0.026962754569182793
  - scenario: train
    seed: 10182
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 19.562945375112466
    best_fixed_cost: 348.46497632596123
  - scenario: train
    seed: 10183
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2894122877316887
    best_fixed_cost: 0.7311264175485455
  - scenario: train
    seed: 10184
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.19243334298890777
    best_fixed_cost: 0.21074201257375905
  - scenario: train
    seed: 10185
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.05232363031445011
    best_fixed_cost: 0.052858461311771715
  - scenario: train
    seed: 10186
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.20531424939604406
    best_fixed_cost: 0.20531424939604406
  - scenario: train
    seed: 10187
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 14.089494250864856
    best_fixed_cost: 17.17155404918823
  - scenario: train
    seed: 10188
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.34258551156135475
    best_fixed_cost: 0.5652440115823786
  - scenario: train
    seed: 10189
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 20.033265256185445
    best_fixed_cost: 31.154697850912676
  - scenario: train
    seed: 10190
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 70.89109891588488
    best_fixed_cost: 76.69929721481938
  - scenario: train
    seed: 10191
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 16.04582933092487
    best_fixed_cost: 33.26370949163284
  - scenario: train
    seed: 10192
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 4.2165389559486695
    best_fixed_cost: 4.517645415158968
  - scenario: train
    seed: 10193
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 3.176588337604871
    best_fixed_cost: 3.1766179868388784
  - scenario: train
    seed: 10194
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.109703773269012
    best_fixed_cost: 3.8837752029085886
  - scenario: train
    seed: 10195
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.0841575471894271
    best_fixed_cost: 0.08877539304477884
  - scenario: train
    seed: 10196
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.1350623943269787
    best_fixed_cost: 0.13508680981011834
  - scenario: train
    seed: 10197
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.5584755680348317
    best_fixed_cost: 1.837923807127631
  - scenario: train
    seed: 10198
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.04219688514668755
    best_fixed_cost: 0.04219688514668755
  - scenario: train
    seed: 10199
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 13.39571927661559
    best_fixed_cost: 13.39572598616758
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.13823508803628282
    best_fixed_cost: 0.1421260129926921
  - scenario: train
    seed: 10201
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.5417244883523318
    best_fixed_cost: 0.5424366209653144
  - scenario: train
    seed: 10202
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 13.248669335407612
    best_fixed_cost: 16.699375569236174
  - scenario: train
    seed: 10203
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.16052944442791936
    best_fixed_cost: 0.16052944442791936
  - scenario: train
    seed: 10204
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.94618289745525
    best_fixed_cost: 2.946347791601768
  - scenario: train
    seed: 10205
    m_c: 10.0
    b_c: 100000.0
    total_cost: 29.636126675910965
    best_fixed_cost: 121.63661668833204
  - scenario: train
    seed: 10206
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 10.693549978949047
    best_fixed_cost: 13.094272528300401
  - scenario: train
    seed: 10207
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 18.154949077068416
    best_fixed_cost: 46.78900515904828
  - scenario: train
    seed: 10208
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 19.06331030146048
    best_fixed_cost: 25.527129140255404
  - scenario: train
    seed: 10209
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 40.880909136026325
    best_fixed_cost: 45.41065174533028
  - scenario: train
    seed: 10210
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 26.353348812441315
    best_fixed_cost: 213.79778986391045
  - scenario: train
    seed: 10211
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 9.814321364549365
    best_fixed_cost: 11.689759485599856
  - scenario: train
    seed: 10212
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 15.551694101406355
    best_fixed_cost: 41.850162126985275
  - scenario: train
    seed: 10213
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 2.974946301014158
    best_fixed_cost: 4.433937908384756
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.4184157246293361
    best_fixed_cost: 0.4689164745528302
  - scenario: train
    seed: 10215
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.24140916085331843
    best_fixed_cost: 0.2414114121659332
  - scenario: train
    seed: 10216
    m_c: 1.0
    b_c: 100000.0
    total_cost: 30.89053301352478
    best_fixed_cost: 93.01725510549348
  - scenario: train
    seed: 10217
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.40905465938755126
    best_fixed_cost: 0.40905466653068323
  - scenario: train
    seed: 10218
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.3771012244730817
    best_fixed_cost: 0.37930954293192237
  - scenario: train
    seed: 10219
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.865189071505901
    best_fixed_cost: 3.029209443996798
  - scenario: train
    seed: 10220
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 16.119673676865794
    best_fixed_cost: 26.89673097141852
  - scenario: train
    seed: 10221
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 8.846608991617039
    best_fixed_cost: 51.36733337932691
  - scenario: train
    seed: 10222
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 8.698930232380084
    best_fixed_cost: 10.734672071772522
  - scenario: train
    seed: 10223
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01501526637487262
    best_fixed_cost: 0.01501526637487262
  - scenario: train
    seed: 10224
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 4.356781620555704
    best_fixed_cost: 6.708475624427837
  - scenario: train
    seed: 10225
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 17.988125189410958
    best_fixed_cost: 37.43373214647539
  - scenario: train
    seed: 10226
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.029270544932854664
    best_fixed_cost: 0.029270544932854664
  - scenario: train
    seed: 10227
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 18.137673430519563
    best_fixed_cost: 32.70808688169373
  - scenario: train
    seed: 10228
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 21.571134242207194
    best_fixed_cost: 84.17205504102022
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.16909006786496672
    best_fixed_cost: 0.24102924461343586
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.0324340610408241
    best_fixed_cost: 0.06489349691047752
  - scenario: train
    seed: 10231
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 1.5173164025322883
    best_fixed_cost: 1.5173182659077398
  - scenario: train
    seed: 10232
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 15.189853745785063
    best_fixed_cost: 47.94538957801666
  - scenario: train
    seed: 10233
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 1.232292653202268
    best_fixed_cost: 24.309002963475745
  - scenario: train
    seed: 10234
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.9099590114036604
    best_fixed_cost: 4.280457743160371
  - scenario: train
    seed: 10235
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 3.430299443476314
    best_fixed_cost: 4.000857861649624
  - scenario: train
    seed: 10236
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 7.723458044166598
    best_fixed_cost: 40.08525286896571
  - scenario: train
    seed: 10237
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 13.46249699758838
    best_fixed_cost: 15.491628064450811
  - scenario: train
    seed: 10238
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.038132256959767165
    best_fixed_cost: 0.03883213117661856
  - scenario: train
    seed: 10239
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.23417947119832855
    best_fixed_cost: 0.5750228012554134
  - scenario: train
    seed: 10240
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 0.32495686894503795
    best_fixed_cost: 0.3249568689450384
  - scenario: train
    seed: 10241
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.935218035331209
    best_fixed_cost: 2.9352249108415673
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.022374331436302082
    best_fixed_cost: 0.022859972201576102
  - scenario: train
    seed: 10243
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.15660774882224798
    best_fixed_cost: 0.5145550314130205
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.02467254566266836
    best_fixed_cost: 0.02469783481543679
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.03978446632835065
    best_fixed_cost: 0.04029922021010739
  - scenario: train
    seed: 10246
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.6378492129033946
    best_fixed_cost: 1.9427293490379745
  - scenario: train
    seed: 10247
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.0838788680621643
    best_fixed_cost: 1.122544203342003
  - scenario: train
    seed: 10248
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.37692208344774647
    best_fixed_cost: 0.3769913310151167
  - scenario: train
    seed: 10249
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0294093072434543
    best_fixed_cost: 0.0294093072434543
  - scenario: train
    seed: 10250
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.3464483464908832
    best_fixed_cost: 2.0841506081552126
  - scenario: train
    seed: 10251
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.377863354228472
    best_fixed_cost: 8.255572614695366
  - scenario: train
    seed: 10252
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.2484925033127607
    best_fixed_cost: 0.339577798072583
  - scenario: train
    seed: 10253
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 2.594627356610842
    best_fixed_cost: 2.7870876375430678
  - scenario: train
    seed: 10254
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 5.079065347225942
    best_fixed_cost: 5.089913789662028
  - scenario: train
    seed: 10255
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.10206390215752481
    best_fixed_cost: 0.10206390215752481
  - scenario: train
    seed: 10256
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 7.159759144681477
    best_fixed_cost: 9.871733444715119
  - scenario: train
    seed: 10257
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 32.99248086173684
    best_fixed_cost: 35.069189345433756
  - scenario: train
    seed: 10258
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 1.735517709231847
    best_fixed_cost: 2.0839911597927028
  - scenario: train
    seed: 10259
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 28.44656204563219
    best_fixed_cost: 77.91246737571453
  - scenario: train
    seed: 10260
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 23.391992450636337
    best_fixed_cost: 68.25456064965597
  - scenario: train
    seed: 10261
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 6.066834728207142
    best_fixed_cost: 6.41343817615717
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.4888355202673098
    best_fixed_cost: 0.5094029521757417
  - scenario: train
    seed: 10263
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.013079416399541088
    best_fixed_cost: 0.013079416399541088
  - scenario: train
    seed: 10264
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 10.644044366095022
    best_fixed_cost: 10.70032801631705
  - scenario: train
    seed: 10265
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.019098965919193717
    best_fixed_cost: 0.01916622934077535
  - scenario: train
    seed: 10266
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 12.933544755847763
    best_fixed_cost: 19.30903625593217
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.14476358310430848
    best_fixed_cost: 0.14553293503298037
  - scenario: train
    seed: 10268
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 19.762356043902013
    best_fixed_cost: 67.61410655555056
  - scenario: train
    seed: 10269
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 135.39535130747893
    best_fixed_cost: 151.52429713302143
  - scenario: train
    seed: 10270
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.2710421073147811
    best_fixed_cost: 0.4981116198619915
  - scenario: train
    seed: 10271
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 23.332833807121197
    best_fixed_cost: 104.0761047510213
  - scenario: train
    seed: 10272
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.8408784467666184
    best_fixed_cost: 4.183004342376956
  - scenario: train
    seed: 10273
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 10.003040140246654
    best_fixed_cost: 10.00304014024666
  - scenario: train
    seed: 10274
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.01227132560366647
    best_fixed_cost: 0.012407714288483874
  - scenario: train
    seed: 10275
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.02412497715316899
    best_fixed_cost: 0.024486351795127908
  - scenario: train
    seed: 10276
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 10.729674515107536
    best_fixed_cost: 36.351589288380396
  - scenario: train
    seed: 10277
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.7656231845854133
    best_fixed_cost: 1.3954511337060285
  - scenario: train
    seed: 10278
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05225946405149283
    best_fixed_cost: 0.05225946405149283
  - scenario: train
    seed: 10279
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 0.6271917601911365
    best_fixed_cost: 0.9103690240266834
  - scenario: train
    seed: 10280
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 31.885166285763113
    best_fixed_cost: 63.07504230679406
  - scenario: train
    seed: 10281
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 3.1230788135766874
    best_fixed_cost: 6.858892993386744
  - scenario: train
    seed: 10282
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.22012712580094235
    best_fixed_cost: 0.2578641335339362
  - scenario: train
    seed: 10283
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05979206700981642
    best_fixed_cost: 0.05979206700981642
  - scenario: train
    seed: 10284
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.1580123713371683
    best_fixed_cost: 0.1709006825130118
  - scenario: train
    seed: 10285
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.5916749304719415
    best_fixed_cost: 0.6443082356136056
  - scenario: train
    seed: 10286
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.0375958787455195
    best_fixed_cost: 2.037620032762335
  - scenario: train
    seed: 10287
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.3769319545476515
    best_fixed_cost: 2.529187186584352
  - scenario: train
    seed: 10288
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 0.04282358680734781
    best_fixed_cost: 0.04288054829788533
  - scenario: train
    seed: 10289
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.020612301727051575
    best_fixed_cost: 0.020612301727051575
  - scenario: train
    seed: 10290
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.16611942707536306
    best_fixed_cost: 0.16611942707536306
  - scenario: train
    seed: 10291
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 23.97585626652937
    best_fixed_cost: 44.62617403302582
  - scenario: train
    seed: 10292
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 1.0885534829449621
    best_fixed_cost: 1.0885534829449626
  - scenario: train
    seed: 10293
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 11.437057391519858
    best_fixed_cost: 11.43726311174631
  - scenario: train
    seed: 10294
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 30.915338903064924
    best_fixed_cost: 59.477173281067635
  - scenario: train
    seed: 10295
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 404.6120759349504
    best_fixed_cost: 404.61208595997266
  - scenario: train
    seed: 10296
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.05027700467728263
    best_fixed_cost: 0.052157645502375824
  - scenario: train
    seed: 10297
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.876225377695847
    best_fixed_cost: 2.8763363958952737
  - scenario: train
    seed: 10298
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 21.057895743487332
    best_fixed_cost: 65.19676288118887
  - scenario: train
    seed: 10299
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 1.0268003756550577
    best_fixed_cost: 1.3658896613156521
  - scenario: train
    seed: 10300
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 34.53680854795792
    best_fixed_cost: 41.86218890725628
  - scenario: train
    seed: 10301
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 30.548312939139393
    best_fixed_cost: 134.80516744446408
  - scenario: train
    seed: 10302
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 16.719464547398662
    best_fixed_cost: 123.52480452976073
  - scenario: train
    seed: 10303
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 38.9705924360642
    best_fixed_cost: 47.37200621000544
  - scenario: train
    seed: 10304
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 4.123135621729521
    best_fixed_cost: 4.974973419874565
  - scenario: train
    seed: 10305
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.3663315917035017
    best_fixed_cost: 0.3899692571315721
  - scenario: train
    seed: 10306
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.403305298275505
    best_fixed_cost: 5.578652812395794
  - scenario: train
    seed: 10307
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.12064897434373908
    best_fixed_cost: 0.12328788650632576
  - scenario: train
    seed: 10308
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.058729465491175914
    best_fixed_cost: 0.05908150225256397
  - scenario: train
    seed: 10309
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.130952195757721
    best_fixed_cost: 7.877540805701894
  - scenario: train
    seed: 10310
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 27.28714559831306
    best_fixed_cost: 63.36352157950502
  - scenario: train
    seed: 10311
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.014104594084265305
    best_fixed_cost: 0.014104594084265305
  - scenario: train
    seed: 10312
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.05887280333790468
    best_fixed_cost: 0.07766747351509455
  - scenario: train
    seed: 10313
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.17807242787944022
    best_fixed_cost: 0.17807242787944022
  - scenario: train
    seed: 10314
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 3.5984137368537032
    best_fixed_cost: 5.6182135350962445
  - scenario: train
    seed: 10315
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 38.14143331554892
    best_fixed_cost: 39.54536578848678
  - scenario: train
    seed: 10316
    m_c: 1.0
    b_c: 100000.0
    total_cost: 37.467274123559065
    best_fixed_cost: 114.33621274485284
  - scenario: train
    seed: 10317
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.3764884861823573
    best_fixed_cost: 0.4268781247141306
  - scenario: train
    seed: 10318
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 7.6331605531790245
    best_fixed_cost: 9.832063923185347
  - scenario: train
    seed: 10319
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 40.88688546174475
    best_fixed_cost: 117.79633634984474
  - scenario: train
    seed: 10320
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 2.187778953552032
    best_fixed_cost: 34.54344300005137
  - scenario: train
    seed: 10321
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 23.389283336087903
    best_fixed_cost: 488.95281965862756
  - scenario: train
    seed: 10322
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 25.89200480598907
    best_fixed_cost: 43.96186660810011
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.0824442577281337
    best_fixed_cost: 0.09109158606780962
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.08698022080393979
    best_fixed_cost: 0.14345789300230122
  - scenario: train
    seed: 10325
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.055104504322110184
    best_fixed_cost: 0.055104504322110184
  - scenario: train
    seed: 10326
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 8.609298030710022
    best_fixed_cost: 17.268675908298196
  - scenario: train
    seed: 10327
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 15.314006025954582
    best_fixed_cost: 51.11637782696217
  - scenario: train
    seed: 10328
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 14.508973577757086
    best_fixed_cost: 15.664383824978719
  - scenario: train
    seed: 10329
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.589790047530092
    best_fixed_cost: 1.7454273273723637
  - scenario: train
    seed: 10330
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 13.93018264421843
    best_fixed_cost: 64.3110203974885
  - scenario: train
    seed: 10331
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.08822703892757054
    best_fixed_cost: 0.0883064578341078
  - scenario: train
    seed: 10332
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 0.09633245955724773
    best_fixed_cost: 0.0972135133539212
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.13306814922560578
    best_fixed_cost: 0.13327967213929312
  - scenario: train
    seed: 10334
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 2.6112717453880547
    best_fixed_cost: 2.7680877084462514
  - scenario: train
    seed: 10335
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 21.471608295130395
    best_fixed_cost: 34.92910025545257
  - scenario: train
    seed: 10336
    m_c: 10.0
    b_c: 100000.0
    total_cost: 54.47216792943954
    best_fixed_cost: 247.81466840632214
  - scenario: train
    seed: 10337
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 7.58008709123358
    best_fixed_cost: 28.262244634697648
  - scenario: train
    seed: 10338
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.4313852347421836
    best_fixed_cost: 0.43262070352274706
  - scenario: train
    seed: 10339
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.8269825782367646
    best_fixed_cost: 0.8270098868272091
  - scenario: train
    seed: 10340
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 25.77397618116907
    best_fixed_cost: 110.7487318673395
  - scenario: train
    seed: 10341
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.4417928894626816
    best_fixed_cost: 0.4649522177056178
  - scenario: train
    seed: 10342
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.023002620326728444
    best_fixed_cost: 0.023044178674373993
  - scenario: train
    seed: 10343
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 9.65722046800753
    best_fixed_cost: 19.581200422116595
  - scenario: train
    seed: 10344
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 5.703369254660629
    best_fixed_cost: 7.195724217403386
  - scenario: train
    seed: 10345
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 5.854756983958156
    best_fixed_cost: 6.355188262803267
  - scenario: train
    seed: 10346
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 22.944494896572806
    best_fixed_cost: 89.55071897962804
  - scenario: train
    seed: 10347
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 14.734921471076607
    best_fixed_cost: 20.276989090041607
  - scenario: train
    seed: 10348
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 10.111713113573437
    best_fixed_cost: 10.111728803393968
  - scenario: train
    seed: 10349
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.5848314281464503
    best_fixed_cost: 0.6634043823249847
  - scenario: train
    seed: 10350
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 76.53992677715156
    best_fixed_cost: 85.55887414670269
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.025868537137217214
    best_fixed_cost: 0.02770773747667212
  - scenario: train
    seed: 10352
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.09271852078312212
    best_fixed_cost: 0.09271852078312212
  - scenario: train
    seed: 10353
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.11134707992792067
    best_fixed_cost: 0.11134755940804822
  - scenario: train
    seed: 10354
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 9.588983892670642
    best_fixed_cost: 16.528608257937087
  - scenario: train
    seed: 10355
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 4.762000321890952
    best_fixed_cost: 5.674106501857494
  - scenario: train
    seed: 10356
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 3.2481868144132977
    best_fixed_cost: 4.329917013937384
  - scenario: train
    seed: 10357
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 20.62302957835312
    best_fixed_cost: 30.256930803254136
  - scenario: train
    seed: 10358
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 17.47571494787259
    best_fixed_cost: 17.475797709335023
  - scenario: train
    seed: 10359
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 1.2126731043880683
    best_fixed_cost: 1.4815037779832805
  - scenario: train
    seed: 10360
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 1.1248052447750225
    best_fixed_cost: 1.612991479583616
  - scenario: train
    seed: 10361
    m_c: 10.0
    b_c: 100000.0
    total_cost: 35.277479257438
    best_fixed_cost: 138.2990540121865
  - scenario: train
    seed: 10362
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 6.667755213015837
    best_fixed_cost: 6.932372912846664
  - scenario: train
    seed: 10363
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 2.313547181048934
    best_fixed_cost: 3.73121498825682
  - scenario: train
    seed: 10364
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.5651516657876646
    best_fixed_cost: 0.5795348912348908
  - scenario: train
    seed: 10365
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.4319237592773908
    best_fixed_cost: 0.5881162656116017
  - scenario: train
    seed: 10366
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012445406048311302
    best_fixed_cost: 0.012445406048311302
  - scenario: train
    seed: 10367
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.25663119974321513
    best_fixed_cost: 0.29242056389277216
  - scenario: train
    seed: 10368
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 8.308078362188748
    best_fixed_cost: 9.234746520347644
  - scenario: train
    seed: 10369
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 11.62242094438555
    best_fixed_cost: 11.631605823722818
  - scenario: train
    seed: 10370
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 7.129402301449901
    best_fixed_cost: 8.900247709471515
  - scenario: train
    seed: 10371
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 1.0024647819588344
    best_fixed_cost: 1.0684932210919968
  - scenario: train
    seed: 10372
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 4.4985322454382715
    best_fixed_cost: 5.318772918800154
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.11036784035582627
    best_fixed_cost: 0.11045791394049116
  - scenario: train
    seed: 10374
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 29.584649469117203
    best_fixed_cost: 78.7550373522945
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.055668732260082524
    best_fixed_cost: 0.060938948099570185
  - scenario: train
    seed: 10376
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.048802472544296115
    best_fixed_cost: 0.049092518457490616
  - scenario: train
    seed: 10377
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 8.988672948332333
    best_fixed_cost: 18.829600665171487
  - scenario: train
    seed: 10378
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.31362511251119646
    best_fixed_cost: 0.31362511251119646
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.05769139880745559
    best_fixed_cost: 0.05841741836284633
  - scenario: train
    seed: 10380
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 3.338918458579813
    best_fixed_cost: 3.3466398540501636
  - scenario: train
    seed: 10381
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 4.2279445052558815
    best_fixed_cost: 5.523931395218521
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.15177862126559383
    best_fixed_cost: 0.3412672296055276
  - scenario: train
    seed: 10383
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 21.854589901311954
    best_fixed_cost: 154.2116166280245
  - scenario: train
    seed: 10384
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.388852841621426
    best_fixed_cost: 4.523882919612859
  - scenario: train
    seed: 10385
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 1.3156849301148836
    best_fixed_cost: 1.9312562891617053
  - scenario: train
    seed: 10386
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.27235575291915526
    best_fixed_cost: 0.33181263834961794
  - scenario: train
    seed: 10387
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 2.149397181100303
    best_fixed_cost: 2.718878198913551
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.11477385891522567
    best_fixed_cost: 0.20325816559584
  - scenario: train
    seed: 10389
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 25.72675937208149
    best_fixed_cost: 104.6537208778717
  - scenario: train
    seed: 10390
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.9197153738898505
    best_fixed_cost: 2.159704251009878
  - scenario: train
    seed: 10391
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 7.445587033694894
    best_fixed_cost: 7.667699325936591
  - scenario: train
    seed: 10392
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 19.052772656469536
    best_fixed_cost: 25.727214770695618
  - scenario: train
    seed: 10393
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 25.2775991002842
    best_fixed_cost: 120.30069096073326
  - scenario: train
    seed: 10394
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 8.70164356220459
    best_fixed_cost: 17.402611409761636
  - scenario: train
    seed: 10395
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.08732243892037013
    best_fixed_cost: 0.08732243892037013
  - scenario: train
    seed: 10396
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.14273492542197908
    best_fixed_cost: 0.1482454878045279
  - scenario: train
    seed: 10397
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.011042158245159726
    best_fixed_cost: 0.011042158245159726
  - scenario: train
    seed: 10398
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.010853717226401
    best_fixed_cost: 4.867517078423713
  - scenario: train
    seed: 10399
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 3.549039829497596
    best_fixed_cost: 3.619070638328825
  - scenario: train
    seed: 10400
    m_c: 1.0
    b_c: 100000.0
    total_cost: 13.520504066643115
    best_fixed_cost: 61.465587628482325
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.11073782037235172
    best_fixed_cost: 0.11968207002625952
  - scenario: train
    seed: 10402
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.4369096874981664
    best_fixed_cost: 0.4808131281311852
  - scenario: train
    seed: 10403
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 7.159375203440532
    best_fixed_cost: 9.860658483732895
  - scenario: train
    seed: 10404
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 12.37607092435736
    best_fixed_cost: 27.70286749824156
  - scenario: train
    seed: 10405
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.07623748005347675
    best_fixed_cost: 0.07901200809124845
  - scenario: train
    seed: 10406
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 4.301037033037503
    best_fixed_cost: 6.457574655654813
  - scenario: train
    seed: 10407
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 3.4661769703960834
    best_fixed_cost: 6.831395639397873
  - scenario: train
    seed: 10408
    m_c: 1.0
    b_c: 100000.0
    total_cost: 36.744257501194966
    best_fixed_cost: 92.84011081070918
  - scenario: train
    seed: 10409
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 5.112700784188422
    best_fixed_cost: 7.513318680049213
  - scenario: train
    seed: 10410
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 48.95733087071762
    best_fixed_cost: 247.77330188456116
  - scenario: train
    seed: 10411
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.18492692516444956
    best_fixed_cost: 0.1849379934382454
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.023478934509219188
    best_fixed_cost: 0.02349791406967109
  - scenario: train
    seed: 10413
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.049799848765013456
    best_fixed_cost: 0.049799848765013456
  - scenario: train
    seed: 10414
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 1.5182488051768157
    best_fixed_cost: 1.7031739810571005
  - scenario: train
    seed: 10415
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.08470001621444745
    best_fixed_cost: 0.08470001621444745
  - scenario: train
    seed: 10416
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 67.25172623862564
    best_fixed_cost: 101.17230601793699
  - scenario: train
    seed: 10417
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 14.614298819095456
    best_fixed_cost: 18.665490988227937
  - scenario: train
    seed: 10418
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 21.71236350297765
    best_fixed_cost: 30.66757418580649
  - scenario: train
    seed: 10419
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 17.931467448783838
    best_fixed_cost: 20.11651491122594
  - scenario: train
    seed: 10420
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03345377342996231
    best_fixed_cost: 0.03345377342996231
  - scenario: train
    seed: 10421
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 0.05995473122628919
    best_fixed_cost: 0.06032431567946304
  - scenario: train
    seed: 10422
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 8.297312224873544
    best_fixed_cost: 13.646661021182842
  - scenario: train
    seed: 10423
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.11899770747746899
    best_fixed_cost: 0.1503883866338518
  - scenario: train
    seed: 10424
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 17.880986359196203
    best_fixed_cost: 32.96826586100773
  - scenario: train
    seed: 10425
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.4069527032429927
    best_fixed_cost: 2.586641983964782
  - scenario: train
    seed: 10426
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 5.057378540116162
    best_fixed_cost: 8.138633966854503
  - scenario: train
    seed: 10427
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 8.250459173013837
    best_fixed_cost: 34.72727007168621
  - scenario: train
    seed: 10428
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11868050447048181
    best_fixed_cost: 0.11868050447048181
  - scenario: train
    seed: 10429
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 13.251345044590837
    best_fixed_cost: 28.734931643491862
  - scenario: train
    seed: 10430
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 9.437683937499076
    best_fixed_cost: 11.28753718942632
  - scenario: train
    seed: 10431
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 18.890781980852893
    best_fixed_cost: 24.601101025178373
  - scenario: train
    seed: 10432
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 19.575605781889013
    best_fixed_cost: 62.76499562659823
  - scenario: train
    seed: 10433
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 4.720622770146778
    best_fixed_cost: 10.031311447418092
  - scenario: train
    seed: 10434
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.08353029096785056
    best_fixed_cost: 0.08820215093837505
  - scenario: train
    seed: 10435
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0295896447753395
    best_fixed_cost: 0.0295896447753395
  - scenario: train
    seed: 10436
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 24.74044940028255
    best_fixed_cost: 145.52553245456986
  - scenario: train
    seed: 10437
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 22.17638688278612
    best_fixed_cost: 66.77052367544172
  - scenario: train
    seed: 10438
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 54.11178787807068
    best_fixed_cost: 60.28085055912561
  - scenario: train
    seed: 10439
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 2.199387198641033
    best_fixed_cost: 3.215938193036199
  - scenario: train
    seed: 10440
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 16.239342907469947
    best_fixed_cost: 19.397953145674954
  - scenario: train
    seed: 10441
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 15.352423822585601
    best_fixed_cost: 23.433310050640724
  - scenario: train
    seed: 10442
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 139.45362091457986
    best_fixed_cost: 157.20489991264503
  - scenario: train
    seed: 10443
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 11.862019989135238
    best_fixed_cost: 12.511128888667896
  - scenario: train
    seed: 10444
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 13.334760089402266
    best_fixed_cost: 14.507848050916229
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.1430144732943369
    best_fixed_cost: 0.14573124930166106
  - scenario: train
    seed: 10446
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 17.446830922651458
    best_fixed_cost: 18.214960223854206
  - scenario: train
    seed: 10447
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 32.60194298458231
    best_fixed_cost: 337.601591339761
  - scenario: train
    seed: 10448
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 13.489461095739337
    best_fixed_cost: 18.106995347991578
  - scenario: train
    seed: 10449
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 9.278781392925358
    best_fixed_cost: 27.098547210393324
  - scenario: train
    seed: 10450
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.6961522859242799
    best_fixed_cost: 0.7068415208272394
  - scenario: train
    seed: 10451
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.71099677007241
    best_fixed_cost: 4.214250333432959
  - scenario: train
    seed: 10452
    m_c: 1000.0
    b_c: 31622776.60168379
    total_cost: 27.57144081217577
    best_fixed_cost: 129.8431524291317
  - scenario: train
    seed: 10453
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.6324513550148614
    best_fixed_cost: 0.6324513710088007
  - scenario: train
    seed: 10454
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 21.09077326137812
    best_fixed_cost: 26.007503804207126
  - scenario: train
    seed: 10455
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.7973294740184307
    best_fixed_cost: 3.73330122141258
  - scenario: train
    seed: 10456
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.9755220190336282
    best_fixed_cost: 1.0503243959953148
  - scenario: train
    seed: 10457
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 0.895318602872061
    best_fixed_cost: 1.0905138389194313
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.03104668783880636
    best_fixed_cost: 0.03398407691932635
  - scenario: train
    seed: 10459
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 1.3826273311305863
    best_fixed_cost: 1.4387338588435963
  - scenario: train
    seed: 10460
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.267472305196567
    best_fixed_cost: 1.2692619333720372
  - scenario: train
    seed: 10461
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.7712875028246335
    best_fixed_cost: 4.12456543776517
  - scenario: train
    seed: 10462
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 16.382495560922102
    best_fixed_cost: 21.33755757355415
  - scenario: train
    seed: 10463
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03224873336441943
    best_fixed_cost: 0.03224873336441943
  - scenario: train
    seed: 10464
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 15.350925031943977
    best_fixed_cost: 39.928518626730174
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.16797888808607453
    best_fixed_cost: 0.18179725753231143
  - scenario: train
    seed: 10466
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 2.7242721193883193
    best_fixed_cost: 4.88143203823582
  - scenario: train
    seed: 10467
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 0.22688653489530133
    best_fixed_cost: 0.24260477626417912
  - scenario: train
    seed: 10468
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.1810228128257227
    best_fixed_cost: 2.1810456701000893
  - scenario: train
    seed: 10469
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 4.016724990833041
    best_fixed_cost: 4.6793110908845374
  - scenario: train
    seed: 10470
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 28.520266855445165
    best_fixed_cost: 51.3136769374425
  - scenario: train
    seed: 10471
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 17.455439345174593
    best_fixed_cost: 118.9788011966175
  - scenario: train
    seed: 10472
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01311680426991507
    best_fixed_cost: 0.01311680426991507
  - scenario: train
    seed: 10473
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.022169459006510583
    best_fixed_cost: 0.022169459006510583
  - scenario: train
    seed: 10474
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.3123877665527455
    best_fixed_cost: 2.495315080643678
  - scenario: train
    seed: 10475
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.691986141766048
    best_fixed_cost: 3.81060683675871
  - scenario: train
    seed: 10476
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 23.880096153896986
    best_fixed_cost: 109.55307987113832
  - scenario: train
    seed: 10477
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.017757904283714883
    best_fixed_cost: 0.017757904283714883
  - scenario: train
    seed: 10478
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0397794521949822
    best_fixed_cost: 0.0397794521949822
  - scenario: train
    seed: 10479
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.6669916923866483
    best_fixed_cost: 2.8038252995886683
  - scenario: train
    seed: 10480
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.1297501957833146
    best_fixed_cost: 0.13403637857459322
  - scenario: train
    seed: 10481
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 4.484802548686202
    best_fixed_cost: 5.444422260576829
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.10713016110116608
    best_fixed_cost: 0.10724731200167206
  - scenario: train
    seed: 10483
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.1731563603126462
    best_fixed_cost: 0.24027264751404048
  - scenario: train
    seed: 10484
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.024202248043561712
    best_fixed_cost: 0.024202248043561712
  - scenario: train
    seed: 10485
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.7980218508960233
    best_fixed_cost: 4.7757108940339625
  - scenario: train
    seed: 10486
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.5943523660523551
    best_fixed_cost: 2.440404051630824
  - scenario: train
    seed: 10487
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.067331099807666
    best_fixed_cost: 2.2542054822040076
  - scenario: train
    seed: 10488
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.07550274795503613
    best_fixed_cost: 0.07550274795503613
  - scenario: train
    seed: 10489
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.0821665613660005
    best_fixed_cost: 0.08288397766197113
  - scenario: train
    seed: 10490
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.08442705127145805
    best_fixed_cost: 0.08443046951603553
  - scenario: train
    seed: 10491
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 22.627495337490814
    best_fixed_cost: 49.859617577912196
  - scenario: train
    seed: 10492
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 8.142895391029567
    best_fixed_cost: 12.086669610322662
  - scenario: train
    seed: 10493
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.1714324572055146
    best_fixed_cost: 0.1994150619430273
  - scenario: train
    seed: 10494
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.14764619813229
    best_fixed_cost: 1.2002493352135393
  - scenario: train
    seed: 10495
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 3.3305841030748806
    best_fixed_cost: 3.33103394944762
  - scenario: train
    seed: 10496
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.10235652981787899
    best_fixed_cost: 0.10235652981787899
  - scenario: train
    seed: 10497
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 15.646773982410721
    best_fixed_cost: 18.704453493354514
  - scenario: train
    seed: 10498
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.3089569531463185
    best_fixed_cost: 1.3498997935558044
  - scenario: train
    seed: 10499
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 11.8292761427461
    best_fixed_cost: 19.60226235877391
  open: true
- preference: 0.5
  oracle_const: 10.94030303261898
  best_fixed: 25.953285641640132
  ratio: 0.421538266240405
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.04378013899188605
    best_fixed_cost: 0.045526668458068596
  - scenario: paper_fig7
    seed: 101
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.04104502882669471
    best_fixed_cost: 0.04669311910548696
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.05633082976768293
    best_fixed_cost: 0.06342220261581111
  - scenario: paper_fig7
    seed: 103
    m_c: 100000.0
    b_c: 1000000.0
    total_cost: 0.04932455991549985
    best_fixed_cost: 0.05588418261452825
  - scenario: paper_fig11
    seed: 100
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 2.1053148755247433
    best_fixed_cost: 2.265203257269576
  - scenario: paper_fig11
    seed: 101
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.112341518160933
    best_fixed_cost: 2.13074973799558
  - scenario: paper_fig11
    seed: 102
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 2.1293594996645413
    best_fixed_cost: 2.1388332851404477
  - scenario: paper_fig11
    seed: 103
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.091471961488806
    best_fixed_cost: 2.3006949665139427
  - scenario: paper_fig12
    seed: 100
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 10.42262023278572
    best_fixed_cost: 12.409405052837084
  - scenario: paper_fig12
    seed: 101
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 10.47639932994683
    best_fixed_cost: 11.858856461856883
  - scenario: paper_fig12
    seed: 102
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 10.477055939264389
    best_fixed_cost: 11.829808447909485
  - scenario: paper_fig12
    seed: 103
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 10.395099703441051
    best_fixed_cost: 12.536522241759364
  - scenario: paper_fig13
    seed: 100
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 1.9152489767725398
    best_fixed_cost: 1.9152489767725398
  - scenario: paper_fig13
    seed: 101
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 1.918655000331282
    best_fixed_cost: 1.918655000331282
  - scenario: paper_fig13
    seed: 102
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 1.9192988532129522
    best_fixed_cost: 1.9192988532129522
  - scenario: paper_fig13
    seed: 103
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.9150756996707305
    best_fixed_cost: 1.915077068724925
  - scenario: paper_fig14
    seed: 100
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 3.3783623746454756
    best_fixed_cost: 9.534290669928966
  - scenario: paper_fig14
    seed: 101
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 3.373683459647711
    best_fixed_cost: 8.053935868841927
  - scenario: paper_fig14
    seed: 102
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.3859187668793127
    best_fixed_cost: 7.98460783771967
  - scenario: paper_fig14
    seed: 103
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.366839840900445
    best_fixed_cost: 9.912829299505814
  - scenario: train
    seed: 10000
    m_c: 10.0
    b_c: 100000.0
    total_cost: 10.134954751997606
    best_fixed_cost: 19.789010037274675
  - scenario: train
    seed: 10001
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 24.987962891487413
    best_fixed_cost: 24.987983133262972
  - scenario: train
    seed: 10002
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 6.6397266365694305
    best_fixed_cost: 8.758553607491132
  - scenario: train
    seed: 10003
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 3.035892963548533
    best_fixed_cost: 3.3120968657813874
  - scenario: train
    seed: 10004
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 0.23986945794173853
    best_fixed_cost: 0.39493844784533955
  - scenario: train
    seed: 10005
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.02722448304418148
    best_fixed_cost: 0.029367646187596276
  - scenario: train
    seed: 10006
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 41.12512259939709
    best_fixed_cost: 96.8343112397861
  - scenario: train
    seed: 10007
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 7.631038228666901
    best_fixed_cost: 13.804672807812288
  - scenario: train
    seed: 10008
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 6.8177927475518185
    best_fixed_cost: 20.94307333121003
  - scenario: train
    seed: 10009
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.8625731190962387
    best_fixed_cost: 2.708980712432208
  - scenario: train
    seed: 10010
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 25.765607433253024
    best_fixed_cost: 35.803147832965244
  - scenario: train
    seed: 10011
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 19.66599384530408
    best_fixed_cost: 58.42912572938451
  - scenario: train
    seed: 10012
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 8.368839925382407
    best_fixed_cost: 10.083187858264848
  - scenario: train
    seed: 10013
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.02538343295846932
    best_fixed_cost: 0.03907886967960944
  - scenario: train
    seed: 10014
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008362556182342612
    best_fixed_cost: 0.008362556182342612
  - scenario: train
    seed: 10015
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 16.8346624119971
    best_fixed_cost: 24.1559000391918
  - scenario: train
    seed: 10016
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.11026807497431329
    best_fixed_cost: 0.11571719049356381
  - scenario: train
    seed: 10017
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 12.10525237905002
    best_fixed_cost: 19.232191945112845
  - scenario: train
    seed: 10018
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.7110705112795923
    best_fixed_cost: 0.8114284210067821
  - scenario: train
    seed: 10019
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.08305834117559142
    best_fixed_cost: 0.09475114430005184
  - scenario: train
    seed: 10020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015826854262481965
    best_fixed_cost: 0.015826854262481965
  - scenario: train
    seed: 10021
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.040733374282293164
    best_fixed_cost: 0.040733374282293164
  - scenario: train
    seed: 10022
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 2.3735039564682
    best_fixed_cost: 6.512343065430014
  - scenario: train
    seed: 10023
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 15.833604764609074
    best_fixed_cost: 20.32287756784055
  - scenario: train
    seed: 10024
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 13.726305287103065
    best_fixed_cost: 13.780452392745286
  - scenario: train
    seed: 10025
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.037311129691871
    best_fixed_cost: 0.03731112969333664
  - scenario: train
    seed: 10026
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.268337641880539
    best_fixed_cost: 2.4761513992913944
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.3124173794603084
    best_fixed_cost: 0.6037352251178173
  - scenario: train
    seed: 10028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015425816900735462
    best_fixed_cost: 0.015425816900735462
  - scenario: train
    seed: 10029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008217694202188016
    best_fixed_cost: 0.008217694202188016
  - scenario: train
    seed: 10030
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 8.587571153444252
    best_fixed_cost: 16.18808450682848
  - scenario: train
    seed: 10031
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02568155681666931
    best_fixed_cost: 0.02568155681666931
  - scenario: train
    seed: 10032
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 1.0054547688640725
    best_fixed_cost: 2.333444286263585
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.010647884619046363
    best_fixed_cost: 0.011241452875914163
  - scenario: train
    seed: 10034
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.832886972371901
    best_fixed_cost: 7.716362586350414
  - scenario: train
    seed: 10035
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 34.50193742537281
    best_fixed_cost: 122.46446452325691
  - scenario: train
    seed: 10036
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 7.593287654534612
    best_fixed_cost: 8.776438788003627
  - scenario: train
    seed: 10037
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 26.91325575026691
    best_fixed_cost: 34.39565302719555
  - scenario: train
    seed: 10038
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.4304954302712136
    best_fixed_cost: 2.5598663434081415
  - scenario: train
    seed: 10039
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.08240203406075594
    best_fixed_cost: 0.09924384250528508
  - scenario: train
    seed: 10040
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 47.55116843697094
    best_fixed_cost: 190.556191339872
  - scenario: train
    seed: 10041
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 7.210477021944668
    best_fixed_cost: 14.593851720665214
  - scenario: train
    seed: 10042
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 4.49711959089682
    best_fixed_cost: 21.278169832182193
  - scenario: train
    seed: 10043
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 55.784149264961954
    best_fixed_cost: 310.774496021604
  - scenario: train
    seed: 10044
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 6.473584545283179
    best_fixed_cost: 14.283991929781006
  - scenario: train
    seed: 10045
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 27.122937393504706
    best_fixed_cost: 137.10467582006012
  - scenario: train
    seed: 10046
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.7729772537970205
    best_fixed_cost: 0.9615702811546725
  - scenario: train
    seed: 10047
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.7268470949375283
    best_fixed_cost: 3.4482566279489593
  - scenario: train
    seed: 10048
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 5.925183727561281
    best_fixed_cost: 5.9351558330439715
  - scenario: train
    seed: 10049
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.3090379310872522
    best_fixed_cost: 1.3437470517434071
  - scenario: train
    seed: 10050
    m_c: 100000.0
    b_c: 3162277.6601683795
    total_cost: 35.3637264673754
    best_fixed_cost: 70.19093553377176
  - scenario: train
    seed: 10051
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.06991655519711303
    best_fixed_cost: 0.0699235524769443
  - scenario: train
    seed: 10052
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.8445517370332449
    best_fixed_cost: 1.0548149450021793
  - scenario: train
    seed: 10053
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 15.466482526908475
    best_fixed_cost: 59.05349224873477
  - scenario: train
    seed: 10054
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.873663128385847
    best_fixed_cost: 4.976793060328448
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.05823228685819075
    best_fixed_cost: 0.18446701441718805
  - scenario: train
    seed: 10056
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.334080902845092
    best_fixed_cost: 0.3356686160090385
  - scenario: train
    seed: 10057
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.8844557779150026
    best_fixed_cost: 1.884455777915118
  - scenario: train
    seed: 10058
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 4.100111204780348
    best_fixed_cost: 4.100111204780348
  - scenario: train
    seed: 10059
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 3.0612748957284417
    best_fixed_cost: 4.238692804848959
  - scenario: train
    seed: 10060
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.11503527637901227
    best_fixed_cost: 0.17482760349985746
  - scenario: train
    seed: 10061
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 1.2854851074765035
    best_fixed_cost: 1.3058510469311586
  - scenario: train
    seed: 10062
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 16.044295734675885
    best_fixed_cost: 16.044310514666748
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.09318923108105306
    best_fixed_cost: 0.11773117081029966
  - scenario: train
    seed: 10064
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.6343874785862947
    best_fixed_cost: 1.1807825031366979
  - scenario: train
    seed: 10065
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06842269336723687
    best_fixed_cost: 0.06842269336723687
  - scenario: train
    seed: 10066
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 13.767927951423584
    best_fixed_cost: 21.17993634299733
  - scenario: train
    seed: 10067
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 23.324169476412177
    best_fixed_cost: 85.76029196453449
  - scenario: train
    seed: 10068
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.808819826501906
    best_fixed_cost: 0.8088198265065389
  - scenario: train
    seed: 10069
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 47.60368946629887
    best_fixed_cost: 246.27224817050939
  - scenario: train
    seed: 10070
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.011381834501633322
    best_fixed_cost: 0.011381834501633322
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.4220092229467249
    best_fixed_cost: 0.673875308582107
  - scenario: train
    seed: 10072
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 2.3819308117185103
    best_fixed_cost: 7.071634208942408
  - scenario: train
    seed: 10073
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 50.10549605569189
    best_fixed_cost: 199.40862300805557
  - scenario: train
    seed: 10074
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.6446931792612682
    best_fixed_cost: 5.449653260693986
  - scenario: train
    seed: 10075
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.04227527210434433
    best_fixed_cost: 0.04577763621728956
  - scenario: train
    seed: 10076
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 3.0741698935173085
    best_fixed_cost: 3.3062358848649898
  - scenario: train
    seed: 10077
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 41.78798599040238
    best_fixed_cost: 60.509095341987575
  - scenario: train
    seed: 10078
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 66.79517242389298
    best_fixed_cost: 66.79517242389298
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.011403683269690958
    best_fixed_cost: 0.011403683270284862
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.04008586130334187
    best_fixed_cost: 0.05454782769469992
  - scenario: train
    seed: 10081
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 4.875211873182046
    best_fixed_cost: 11.357836244904192
  - scenario: train
    seed: 10082
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 22.98314314112647
    best_fixed_cost: 22.98314749950533
  - scenario: train
    seed: 10083
    m_c: 10.0
    b_c: 100000.0
    total_cost: 5.876474433158303
    best_fixed_cost: 13.02382334212774
  - scenario: train
    seed: 10084
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008570448775352226
    best_fixed_cost: 0.008570448775352226
  - scenario: train
    seed: 10085
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.02766754811052068
    best_fixed_cost: 0.03926617809213483
  - scenario: train
    seed: 10086
    m_c: 100.0
    b_c: 100000.0
    total_cost: 6.149288295581156
    best_fixed_cost: 14.595056088027382
  - scenario: train
    seed: 10087
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.04659571322927991
    best_fixed_cost: 0.04659571322927991
  - scenario: train
    seed: 10088
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 10.70358498940386
    best_fixed_cost: 10.703666040565297
  - scenario: train
    seed: 10089
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.02003880195124826
    best_fixed_cost: 0.03352041340975319
  - scenario: train
    seed: 10090
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 3.382313069357057
    best_fixed_cost: 4.3175980477085805
  - scenario: train
    seed: 10091
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.1248311947596421
    best_fixed_cost: 0.1508981712662538
  - scenario: train
    seed: 10092
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.38896624886082853
    best_fixed_cost: 0.7188730227026943
  - scenario: train
    seed: 10093
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 37.15154086592484
    best_fixed_cost: 64.16115555264534
  - scenario: train
    seed: 10094
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.10669703741215787
    best_fixed_cost: 0.1663232713654713
  - scenario: train
    seed: 10095
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 20.536493398567817
    best_fixed_cost: 55.20351229303175
  - scenario: train
    seed: 10096
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 12.17763968980165
    best_fixed_cost: 12.17763968980165
  - scenario: train
    seed: 10097
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.20672073290017853
    best_fixed_cost: 0.8242653808368494
  - scenario: train
    seed: 10098
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 7.895742976865241
    best_fixed_cost: 8.043256678641718
  - scenario: train
    seed: 10099
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 12.727199842206623
    best_fixed_cost: 13.622252665237102
  - scenario: train
    seed: 10100
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 50.263854414067204
    best_fixed_cost: 186.44320470700896
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.045096842850423126
    best_fixed_cost: 0.06771379015067276
  - scenario: train
    seed: 10102
    m_c: 100.0
    b_c: 100000.0
    total_cost: 7.458166461118166
    best_fixed_cost: 15.225847514062714
  - scenario: train
    seed: 10103
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.303303386586843
    best_fixed_cost: 3.303303386586843
  - scenario: train
    seed: 10104
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 14.894671734111984
    best_fixed_cost: 23.949342096902097
  - scenario: train
    seed: 10105
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11771959910657057
    best_fixed_cost: 0.11771959910657057
  - scenario: train
    seed: 10106
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 9.219116691458863
    best_fixed_cost: 14.362045577828319
  - scenario: train
    seed: 10107
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 32.89925601954263
    best_fixed_cost: 76.94771715664496
  - scenario: train
    seed: 10108
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 3.7156340103381624
    best_fixed_cost: 14.46708804808826
  - scenario: train
    seed: 10109
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 14.291667120974441
    best_fixed_cost: 35.94989075061075
  - scenario: train
    seed: 10110
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.031232357333824505
    best_fixed_cost: 0.031232357333824505
  - scenario: train
    seed: 10111
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.0914428549513572
    best_fixed_cost: 0.10423750904082106
  - scenario: train
    seed: 10112
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 44.086494982386526
    best_fixed_cost: 243.9900297579461
  - scenario: train
    seed: 10113
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 7.747412957350956
    best_fixed_cost: 13.223688902229549
  - scenario: train
    seed: 10114
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02110210658698683
    best_fixed_cost: 0.02110210658698683
  - scenario: train
    seed: 10115
    m_c: 316.22776601683796
    b_c: 10000000.0
    total_cost: 17.24446054620234
    best_fixed_cost: 51.46471081728658
  - scenario: train
    seed: 10116
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 7.436788049630141
    best_fixed_cost: 29.01902897637583
  - scenario: train
    seed: 10117
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.8612032067507738
    best_fixed_cost: 3.280303350673882
  - scenario: train
    seed: 10118
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 10.973007328383238
    best_fixed_cost: 18.54462426639122
  - scenario: train
    seed: 10119
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 8.084885685816008
    best_fixed_cost: 27.465448072401063
  - scenario: train
    seed: 10120
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.6354860539334064
    best_fixed_cost: 3.4614352540106355
  - scenario: train
    seed: 10121
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.3740377697629912
    best_fixed_cost: 0.6219664578571314
  - scenario: train
    seed: 10122
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 23.117533063377692
    best_fixed_cost: 26.479155517568405
  - scenario: train
    seed: 10123
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.32221710873795906
    best_fixed_cost: 0.3299472516488131
  - scenario: train
    seed: 10124
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 114.78736086588434
    best_fixed_cost: 191.86499699899284
  - scenario: train
    seed: 10125
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.205987165758028
    best_fixed_cost: 0.2659133365826408
  - scenario: train
    seed: 10126
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.44466084051937516
    best_fixed_cost: 1.180254108387548
  - scenario: train
    seed: 10127
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.10830522148804608
    best_fixed_cost: 0.10851182649844028
  - scenario: train
    seed: 10128
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 27.14509942704366
    best_fixed_cost: 57.414492789027044
  - scenario: train
    seed: 10129
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 8.704909824526696
    best_fixed_cost: 10.85213674207953
  - scenario: train
    seed: 10130
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 8.029118174686314
    best_fixed_cost: 8.54741098200247
  - scenario: train
    seed: 10131
    m_c: 100000.0
    b_c: 316227.7660168379
    total_cost: 0.37526839045035054
    best_fixed_cost: 0.3815734060898115
  - scenario: train
    seed: 10132
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.06905291490854835
    best_fixed_cost: 0.06905709336456356
  - scenario: train
    seed: 10133
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 12.018195657115381
    best_fixed_cost: 64.47874247578241
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.019056793507090882
    best_fixed_cost: 0.019101097478604136
  - scenario: train
    seed: 10135
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 24.817756518014697
    best_fixed_cost: 30.937995744001647
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.05177629995639209
    best_fixed_cost: 0.07778715613400941
  - scenario: train
    seed: 10137
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 0.4194750638462098
    best_fixed_cost: 1.1414353120426821
  - scenario: train
    seed: 10138
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.04237352642606996
    best_fixed_cost: 0.06317508589093739
  - scenario: train
    seed: 10139
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 1.1053503288629083
    best_fixed_cost: 1.1061918492540161
  - scenario: train
    seed: 10140
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 4.2790055956035795
    best_fixed_cost: 5.318546760518026
  - scenario: train
    seed: 10141
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 10.326169273426547
    best_fixed_cost: 41.33143260057305
  - scenario: train
    seed: 10142
    m_c: 316.22776601683796
    b_c: 10000000.0
    total_cost: 12.886585037612372
    best_fixed_cost: 33.17613148420485
  - scenario: train
    seed: 10143
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.16969722045502403
    best_fixed_cost: 0.7778294238294402
  - scenario: train
    seed: 10144
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.016214986487692158
    best_fixed_cost: 0.016214986487692158
  - scenario: train
    seed: 10145
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 16.786382344759108
    best_fixed_cost: 17.155521711709426
  - scenario: train
    seed: 10146
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 15.03227197864321
    best_fixed_cost: 16.403444727430127
  - scenario: train
    seed: 10147
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 21.03031449642751
    best_fixed_cost: 23.322787915428357
  - scenario: train
    seed: 10148
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 17.08568271173452
    best_fixed_cost: 31.09310317867969
  - scenario: train
    seed: 10149
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 5.237472481875827
    best_fixed_cost: 10.520065117685691
  - scenario: train
    seed: 10150
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 2.7035474348023123
    best_fixed_cost: 3.6686267932829995
  - scenario: train
    seed: 10151
    m_c: 1000.0
    b_c: 100.0
    total_cost: 0.06650998321635519
    best_fixed_cost: 0.09552415374468867
  - scenario: train
    seed: 10152
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.027116485624370718
    best_fixed_cost: 0.027116485624370718
  - scenario: train
    seed: 10153
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 7.635709694387042
    best_fixed_cost: 7.761428832322878
  - scenario: train
    seed: 10154
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 32.94022410319925
    best_fixed_cost: 100.63990036490863
  - scenario: train
    seed: 10155
    m_c: 1.0
    b_c: 100000.0
    total_cost: 42.29884634161838
    best_fixed_cost: 97.72862842051123
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.012587730892982764
    best_fixed_cost: 0.012714227549238025
  - scenario: train
    seed: 10157
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 13.935646407517222
    best_fixed_cost: 21.283272038897636
  - scenario: train
    seed: 10158
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 8.278837820939128
    best_fixed_cost: 8.278843787061128
  - scenario: train
    seed: 10159
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.017855986438354263
    best_fixed_cost: 0.017855986438354263
  - scenario: train
    seed: 10160
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 4.079370389043528
    best_fixed_cost: 4.165304302370563
  - scenario: train
    seed: 10161
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 51.61993451227327
    best_fixed_cost: 231.2645489488176
  - scenario: train
    seed: 10162
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 6.207349785145822
    best_fixed_cost: 6.294912288104159
  - scenario: train
    seed: 10163
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 29.961142117366073
    best_fixed_cost: 42.49375776251097
  - scenario: train
    seed: 10164
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.05093563856695165
    best_fixed_cost: 0.09942165627667957
  - scenario: train
    seed: 10165
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.09374402838608505
    best_fixed_cost: 0.14252623159433925
  - scenario: train
    seed: 10166
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 24.3065113219876
    best_fixed_cost: 32.45273228655656
  - scenario: train
    seed: 10167
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.6453407176612465
    best_fixed_cost: 3.645354330242313
  - scenario: train
    seed: 10168
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.7775355530735917
    best_fixed_cost: 3.803143534048209
  - scenario: train
    seed: 10169
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 14.577703504781988
    best_fixed_cost: 14.577785001696736
  - scenario: train
    seed: 10170
    m_c: 10.0
    b_c: 100000.0
    total_cost: 9.226718732250662
    best_fixed_cost: 26.996408066832142
  - scenario: train
    seed: 10171
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.036909512127894076
    best_fixed_cost: 0.040565179996387875
  - scenario: train
    seed: 10172
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 21.543322974859315
    best_fixed_cost: 21.543322974859315
  - scenario: train
    seed: 10173
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 10.774631714514982
    best_fixed_cost: 14.561621192399066
  - scenario: train
    seed: 10174
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 10.622102502287976
    best_fixed_cost: 11.480369323072283
  - scenario: train
    seed: 10175
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 29.12228314311944
    best_fixed_cost: 29.570137273731625
  - scenario: train
    seed: 10176
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.19326748755325465
    best_fixed_cost: 0.19640740627148395
  - scenario: train
    seed: 10177
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.014840382768226508
    best_fixed_cost: 0.014840382768226508
  - scenario: train
    seed: 10178
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 21.267057851828667
    best_fixed_cost: 32.2795645920722
  - scenario: train
    seed: 10179
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 49.3628067579931
    best_fixed_cost: 225.02334041042744
  - scenario: train
    seed: 10180
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 15.873950768571921
    best_fixed_cost: 20.7411875451199
  - scenario: train
    seed: 10181
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01797516971278853
    best_fixed_cost: 0.01797516971278853
  - scenario: train
    seed: 10182
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 38.076070087898714
    best_fixed_cost: 383.63603405804474
  - scenario: train
    seed: 10183
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2193493262296894
    best_fixed_cost: 1.0145196136699044
  - scenario: train
    seed: 10184
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.2109972023287682
    best_fixed_cost: 0.30348092504869517
  - scenario: train
    seed: 10185
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.03609573453020173
    best_fixed_cost: 0.036984848027400076
  - scenario: train
    seed: 10186
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.13687616626402938
    best_fixed_cost: 0.13687616626402938
  - scenario: train
    seed: 10187
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 21.933315461229235
    best_fixed_cost: 24.407085336271443
  - scenario: train
    seed: 10188
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.4047172238656534
    best_fixed_cost: 0.724491149778099
  - scenario: train
    seed: 10189
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 17.07407161413906
    best_fixed_cost: 32.876851879954614
  - scenario: train
    seed: 10190
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 87.78352699742697
    best_fixed_cost: 87.78352699742697
  - scenario: train
    seed: 10191
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 11.516006228046985
    best_fixed_cost: 29.71403416749272
  - scenario: train
    seed: 10192
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 3.3118716027510535
    best_fixed_cost: 3.8369617118841095
  - scenario: train
    seed: 10193
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 4.02901266060447
    best_fixed_cost: 4.360241125509529
  - scenario: train
    seed: 10194
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.9462277179678114
    best_fixed_cost: 4.42369877020993
  - scenario: train
    seed: 10195
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.0814796674459095
    best_fixed_cost: 0.08763646757959942
  - scenario: train
    seed: 10196
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 0.14609892198892582
    best_fixed_cost: 0.15777213675156976
  - scenario: train
    seed: 10197
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.419241028435623
    best_fixed_cost: 2.0525145057325878
  - scenario: train
    seed: 10198
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.028131256764458365
    best_fixed_cost: 0.028131256764458365
  - scenario: train
    seed: 10199
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 15.376117670055134
    best_fixed_cost: 15.376117670055134
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.10307686007486173
    best_fixed_cost: 0.10518736025593763
  - scenario: train
    seed: 10201
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.8463143092188904
    best_fixed_cost: 0.8793105435473962
  - scenario: train
    seed: 10202
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 11.005070815829317
    best_fixed_cost: 16.516728679853706
  - scenario: train
    seed: 10203
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.1070196296186129
    best_fixed_cost: 0.1070196296186129
  - scenario: train
    seed: 10204
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 3.256116713872662
    best_fixed_cost: 3.831490411392459
  - scenario: train
    seed: 10205
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 20.76822968407934
    best_fixed_cost: 108.41765800925249
  - scenario: train
    seed: 10206
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 19.430794700486466
    best_fixed_cost: 19.9285995873389
  - scenario: train
    seed: 10207
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 31.53054968527948
    best_fixed_cost: 50.19447820345847
  - scenario: train
    seed: 10208
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 13.956256783965419
    best_fixed_cost: 21.77305614946672
  - scenario: train
    seed: 10209
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 35.877997617519505
    best_fixed_cost: 36.42618366459716
  - scenario: train
    seed: 10210
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 51.59228563137811
    best_fixed_cost: 266.1315731117438
  - scenario: train
    seed: 10211
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 8.729258787274311
    best_fixed_cost: 11.678279812846569
  - scenario: train
    seed: 10212
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 28.912782864089277
    best_fixed_cost: 54.841904486583076
  - scenario: train
    seed: 10213
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.878505219677372
    best_fixed_cost: 5.789931586427336
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.364985640982561
    best_fixed_cost: 0.49936921868673034
  - scenario: train
    seed: 10215
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.28805411453218976
    best_fixed_cost: 0.28806306160868034
  - scenario: train
    seed: 10216
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 23.041030879150775
    best_fixed_cost: 101.49449576689831
  - scenario: train
    seed: 10217
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.47918694743261714
    best_fixed_cost: 0.4900591605377646
  - scenario: train
    seed: 10218
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.5464450009579025
    best_fixed_cost: 0.5464450009654098
  - scenario: train
    seed: 10219
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.8568573807033237
    best_fixed_cost: 3.5222099019271815
  - scenario: train
    seed: 10220
    m_c: 1.0
    b_c: 100000.0
    total_cost: 11.852632847064093
    best_fixed_cost: 24.827628654669184
  - scenario: train
    seed: 10221
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 6.2541525346340165
    best_fixed_cost: 45.27632610953405
  - scenario: train
    seed: 10222
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 7.6115319043786185
    best_fixed_cost: 11.102038416665245
  - scenario: train
    seed: 10223
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.010010177583248413
    best_fixed_cost: 0.010010177583248413
  - scenario: train
    seed: 10224
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 3.423701157020236
    best_fixed_cost: 7.095210120702034
  - scenario: train
    seed: 10225
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 32.4544588253555
    best_fixed_cost: 52.46606701392955
  - scenario: train
    seed: 10226
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01951369662190311
    best_fixed_cost: 0.01951369662190311
  - scenario: train
    seed: 10227
    m_c: 10.0
    b_c: 100000.0
    total_cost: 13.306576179253678
    best_fixed_cost: 29.764222325016632
  - scenario: train
    seed: 10228
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 40.71628446046392
    best_fixed_cost: 98.54342427519876
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.11272671190997782
    best_fixed_cost: 0.24620603450533377
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.0216227399607655
    best_fixed_cost: 0.08303662978227067
  - scenario: train
    seed: 10231
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.9735869111184425
    best_fixed_cost: 2.0058622185039345
  - scenario: train
    seed: 10232
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 27.92894874622192
    best_fixed_cost: 57.05892104793122
  - scenario: train
    seed: 10233
    m_c: 1000.0
    b_c: 31622776.60168379
    total_cost: 1.9441186298329873
    best_fixed_cost: 31.230423798547683
  - scenario: train
    seed: 10234
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 3.627122733663529
    best_fixed_cost: 4.77569247483153
  - scenario: train
    seed: 10235
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 6.233765793938183
    best_fixed_cost: 6.613422530232356
  - scenario: train
    seed: 10236
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 14.232519681618909
    best_fixed_cost: 53.17378903520937
  - scenario: train
    seed: 10237
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 23.638458576604883
    best_fixed_cost: 24.00493617199104
  - scenario: train
    seed: 10238
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.028512812368977593
    best_fixed_cost: 0.029537502625862883
  - scenario: train
    seed: 10239
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.27750316484262877
    best_fixed_cost: 0.8807125738620105
  - scenario: train
    seed: 10240
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.4138993031655988
    best_fixed_cost: 0.4421339559779912
  - scenario: train
    seed: 10241
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 4.329059708875437
    best_fixed_cost: 4.736090032050075
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.01491622095753472
    best_fixed_cost: 0.015513014620051953
  - scenario: train
    seed: 10243
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.1044059059775712
    best_fixed_cost: 0.775021759453995
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.01644836377511224
    best_fixed_cost: 0.01649292563246981
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.026522977552233765
    best_fixed_cost: 0.027119583072478734
  - scenario: train
    seed: 10246
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.6894562538976343
    best_fixed_cost: 2.5629850591295065
  - scenario: train
    seed: 10247
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 1.497335803284289
    best_fixed_cost: 1.8550133597289804
  - scenario: train
    seed: 10248
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.3851997961051609
    best_fixed_cost: 0.38524196426713425
  - scenario: train
    seed: 10249
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.019606204828969534
    best_fixed_cost: 0.019606204828969534
  - scenario: train
    seed: 10250
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 2.2756249812480505
    best_fixed_cost: 3.0946258047649517
  - scenario: train
    seed: 10251
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 6.668212620705118
    best_fixed_cost: 9.138356295421907
  - scenario: train
    seed: 10252
    m_c: 31622.776601683792
    b_c: 3162.2776601683795
    total_cost: 0.32181147636038887
    best_fixed_cost: 0.5830919417598546
  - scenario: train
    seed: 10253
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 3.108801791649916
    best_fixed_cost: 3.1280253363246264
  - scenario: train
    seed: 10254
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 6.628770077646138
    best_fixed_cost: 6.974737596538856
  - scenario: train
    seed: 10255
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06804260143834988
    best_fixed_cost: 0.06804260143834988
  - scenario: train
    seed: 10256
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 13.39860408546769
    best_fixed_cost: 15.717289641739065
  - scenario: train
    seed: 10257
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 28.72595367136298
    best_fixed_cost: 32.94088632178442
  - scenario: train
    seed: 10258
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 2.220302055761414
    best_fixed_cost: 2.2600786902490055
  - scenario: train
    seed: 10259
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 20.50981899981852
    best_fixed_cost: 74.21187759986499
  - scenario: train
    seed: 10260
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 43.8752510645449
    best_fixed_cost: 88.59983516269219
  - scenario: train
    seed: 10261
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 5.308385726936328
    best_fixed_cost: 5.3085506133353855
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.42266971263619757
    best_fixed_cost: 0.4311365485082878
  - scenario: train
    seed: 10263
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008719610933027392
    best_fixed_cost: 0.008719610933027392
  - scenario: train
    seed: 10264
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 15.293912324738775
    best_fixed_cost: 15.537296439046958
  - scenario: train
    seed: 10265
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.012732643946129146
    best_fixed_cost: 0.012762783547864072
  - scenario: train
    seed: 10266
    m_c: 1.0
    b_c: 100000.0
    total_cost: 9.111817596106196
    best_fixed_cost: 15.829113395297687
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.09650905540287233
    best_fixed_cost: 0.09722964817844724
  - scenario: train
    seed: 10268
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 36.776312824625506
    best_fixed_cost: 81.14870348274717
  - scenario: train
    seed: 10269
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 105.00982980639573
    best_fixed_cost: 132.87967565675424
  - scenario: train
    seed: 10270
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.37007736381822576
    best_fixed_cost: 0.6883598769132195
  - scenario: train
    seed: 10271
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 44.65857147030924
    best_fixed_cost: 129.74248781004812
  - scenario: train
    seed: 10272
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 2.9779496892198978
    best_fixed_cost: 5.394450716074579
  - scenario: train
    seed: 10273
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 11.729308348898675
    best_fixed_cost: 11.729308348898675
  - scenario: train
    seed: 10274
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.008180883735777647
    best_fixed_cost: 0.0083979721773363
  - scenario: train
    seed: 10275
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.0160913101893886
    best_fixed_cost: 0.017333519130259253
  - scenario: train
    seed: 10276
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 19.63006537493107
    best_fixed_cost: 42.04902001274727
  - scenario: train
    seed: 10277
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.9831799940012859
    best_fixed_cost: 1.8720276724891205
  - scenario: train
    seed: 10278
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03483964270099522
    best_fixed_cost: 0.03483964270099522
  - scenario: train
    seed: 10279
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 0.773962116708196
    best_fixed_cost: 1.282066530005076
  - scenario: train
    seed: 10280
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 23.006612424597094
    best_fixed_cost: 55.9893487687438
  - scenario: train
    seed: 10281
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 4.538108972905994
    best_fixed_cost: 8.101572031278103
  - scenario: train
    seed: 10282
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.15791594721354707
    best_fixed_cost: 0.20076607182658218
  - scenario: train
    seed: 10283
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03986137800654428
    best_fixed_cost: 0.03986137800654428
  - scenario: train
    seed: 10284
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.11793158062048484
    best_fixed_cost: 0.13625151195661248
  - scenario: train
    seed: 10285
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.6261570036520192
    best_fixed_cost: 0.6261658618934284
  - scenario: train
    seed: 10286
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.48192360462862
    best_fixed_cost: 2.7397138385150686
  - scenario: train
    seed: 10287
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.3091338635072303
    best_fixed_cost: 3.3091477744154165
  - scenario: train
    seed: 10288
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 0.028607142508507776
    best_fixed_cost: 0.028640185250691393
  - scenario: train
    seed: 10289
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01374153448470105
    best_fixed_cost: 0.01374153448470105
  - scenario: train
    seed: 10290
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11074628471690871
    best_fixed_cost: 0.11074628471690871
  - scenario: train
    seed: 10291
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 18.45204246833195
    best_fixed_cost: 41.240956300711446
  - scenario: train
    seed: 10292
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 1.3621329349654734
    best_fixed_cost: 1.4272609186346517
  - scenario: train
    seed: 10293
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 12.067521586327281
    best_fixed_cost: 12.06763743594485
  - scenario: train
    seed: 10294
    m_c: 1.0
    b_c: 100000.0
    total_cost: 24.236059694241803
    best_fixed_cost: 55.748490168011344
  - scenario: train
    seed: 10295
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 319.3435228582612
    best_fixed_cost: 321.6385967841382
  - scenario: train
    seed: 10296
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.04399102723035072
    best_fixed_cost: 0.047064722514979195
  - scenario: train
    seed: 10297
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 4.623881627540859
    best_fixed_cost: 4.687987684657363
  - scenario: train
    seed: 10298
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 15.054644479856552
    best_fixed_cost: 60.8951288563656
  - scenario: train
    seed: 10299
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.7238057642739508
    best_fixed_cost: 2.141579768087947
  - scenario: train
    seed: 10300
    m_c: 1.0
    b_c: 100000.0
    total_cost: 24.595596123179092
    best_fixed_cost: 32.96981140629974
  - scenario: train
    seed: 10301
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 21.28332441641166
    best_fixed_cost: 115.54604425293766
  - scenario: train
    seed: 10302
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 31.642687445391665
    best_fixed_cost: 126.38142951914573
  - scenario: train
    seed: 10303
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 31.009758961888558
    best_fixed_cost: 44.6002138714636
  - scenario: train
    seed: 10304
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 3.6399716318393875
    best_fixed_cost: 5.594459516908241
  - scenario: train
    seed: 10305
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.2776720882800985
    best_fixed_cost: 0.34120892554153437
  - scenario: train
    seed: 10306
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.575885853005624
    best_fixed_cost: 5.677428753148572
  - scenario: train
    seed: 10307
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.132228441194224
    best_fixed_cost: 0.14927310002689145
  - scenario: train
    seed: 10308
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.039152976994117274
    best_fixed_cost: 0.0396162324832052
  - scenario: train
    seed: 10309
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 7.624664715904279
    best_fixed_cost: 8.89917635682854
  - scenario: train
    seed: 10310
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 19.356590360730074
    best_fixed_cost: 53.88833003631757
  - scenario: train
    seed: 10311
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.009403062722843537
    best_fixed_cost: 0.009403062722843537
  - scenario: train
    seed: 10312
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.05462874021753704
    best_fixed_cost: 0.08411500212879995
  - scenario: train
    seed: 10313
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11871495191962682
    best_fixed_cost: 0.11871495191962682
  - scenario: train
    seed: 10314
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 3.0678895209138926
    best_fixed_cost: 6.7290581400635805
  - scenario: train
    seed: 10315
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 29.484441608491117
    best_fixed_cost: 33.254708596161045
  - scenario: train
    seed: 10316
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 25.983469782795698
    best_fixed_cost: 94.85391270075954
  - scenario: train
    seed: 10317
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.4320719007028414
    best_fixed_cost: 0.587716557787876
  - scenario: train
    seed: 10318
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 6.7410639695715995
    best_fixed_cost: 11.122707015783142
  - scenario: train
    seed: 10319
    m_c: 100.0
    b_c: 100000.0
    total_cost: 29.973251014945156
    best_fixed_cost: 103.65069503527192
  - scenario: train
    seed: 10320
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 3.6932349941885994
    best_fixed_cost: 44.396410300023035
  - scenario: train
    seed: 10321
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 45.265241009257416
    best_fixed_cost: 616.9153225190175
  - scenario: train
    seed: 10322
    m_c: 100000.0
    b_c: 3162277.6601683795
    total_cost: 50.06976723854014
    best_fixed_cost: 72.40376138023703
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.06440181025870062
    best_fixed_cost: 0.077465979142397
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.05799488797447671
    best_fixed_cost: 0.15609989850811157
  - scenario: train
    seed: 10325
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03673633621474012
    best_fixed_cost: 0.03673633621474012
  - scenario: train
    seed: 10326
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 12.550715808612217
    best_fixed_cost: 16.450594697611827
  - scenario: train
    seed: 10327
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 27.578769498474855
    best_fixed_cost: 55.29469585080296
  - scenario: train
    seed: 10328
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 19.424893765834717
    best_fixed_cost: 19.424893765834717
  - scenario: train
    seed: 10329
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.484050541084396
    best_fixed_cost: 2.48407876679126
  - scenario: train
    seed: 10330
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 26.41830609052456
    best_fixed_cost: 72.60408561054051
  - scenario: train
    seed: 10331
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.06692102461260167
    best_fixed_cost: 0.06702042530925485
  - scenario: train
    seed: 10332
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 0.06562113658506417
    best_fixed_cost: 0.06648267140400314
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.08871209948373718
    best_fixed_cost: 0.0891070209236594
  - scenario: train
    seed: 10334
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 4.351514561513905
    best_fixed_cost: 4.364301676448772
  - scenario: train
    seed: 10335
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 40.72619987866273
    best_fixed_cost: 54.237251471909175
  - scenario: train
    seed: 10336
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 37.42633567771147
    best_fixed_cost: 201.27772501197754
  - scenario: train
    seed: 10337
    m_c: 100000.0
    b_c: 3162277.6601683795
    total_cost: 12.085875354327364
    best_fixed_cost: 36.21987646847104
  - scenario: train
    seed: 10338
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.4862951710134098
    best_fixed_cost: 0.48700654493944495
  - scenario: train
    seed: 10339
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.1604044795768633
    best_fixed_cost: 1.213890209292975
  - scenario: train
    seed: 10340
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 49.279983783483544
    best_fixed_cost: 129.04869667260675
  - scenario: train
    seed: 10341
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.7011185560332133
    best_fixed_cost: 0.7310645276046093
  - scenario: train
    seed: 10342
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.015472186630386695
    best_fixed_cost: 0.015492232961598093
  - scenario: train
    seed: 10343
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 8.488708015561564
    best_fixed_cost: 19.996287173435018
  - scenario: train
    seed: 10344
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 4.436490815024891
    best_fixed_cost: 6.6927968622992395
  - scenario: train
    seed: 10345
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 8.954282357183413
    best_fixed_cost: 8.954282357185313
  - scenario: train
    seed: 10346
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 42.83134735109114
    best_fixed_cost: 102.13661428872304
  - scenario: train
    seed: 10347
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 24.3642237734126
    best_fixed_cost: 27.529284801554464
  - scenario: train
    seed: 10348
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 12.09677971835191
    best_fixed_cost: 12.09677971836748
  - scenario: train
    seed: 10349
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.39126044182935277
    best_fixed_cost: 0.5087656605933804
  - scenario: train
    seed: 10350
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 64.76845329057855
    best_fixed_cost: 82.68068933334973
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.017245691424811475
    best_fixed_cost: 0.018081735615544606
  - scenario: train
    seed: 10352
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06181234718874808
    best_fixed_cost: 0.06181234718874808
  - scenario: train
    seed: 10353
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.10031620081140952
    best_fixed_cost: 0.10307356546333923
  - scenario: train
    seed: 10354
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 13.199553442566542
    best_fixed_cost: 15.538618334522479
  - scenario: train
    seed: 10355
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 6.290955884280374
    best_fixed_cost: 6.399458905499703
  - scenario: train
    seed: 10356
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 2.879102826685561
    best_fixed_cost: 4.853461231092321
  - scenario: train
    seed: 10357
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 18.641268803463603
    best_fixed_cost: 29.60502089071475
  - scenario: train
    seed: 10358
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 15.431220858794005
    best_fixed_cost: 16.93466563520163
  - scenario: train
    seed: 10359
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.673400705698856
    best_fixed_cost: 1.8294087929472664
  - scenario: train
    seed: 10360
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 1.6085166541014098
    best_fixed_cost: 1.7792702928722974
  - scenario: train
    seed: 10361
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 24.905775085778973
    best_fixed_cost: 120.87911473007753
  - scenario: train
    seed: 10362
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 10.254194160967893
    best_fixed_cost: 10.254200342857967
  - scenario: train
    seed: 10363
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 3.0708055313717395
    best_fixed_cost: 3.5054416730034403
  - scenario: train
    seed: 10364
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.3884916916125059
    best_fixed_cost: 0.40538061616904836
  - scenario: train
    seed: 10365
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.4862980661068653
    best_fixed_cost: 0.7375723370039939
  - scenario: train
    seed: 10366
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008296937365540867
    best_fixed_cost: 0.008296937365540867
  - scenario: train
    seed: 10367
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.3107121049003558
    best_fixed_cost: 0.35640057919838863
  - scenario: train
    seed: 10368
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 9.719060874307726
    best_fixed_cost: 9.719060874313115
  - scenario: train
    seed: 10369
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 12.526845589554608
    best_fixed_cost: 12.677496350911557
  - scenario: train
    seed: 10370
    m_c: 100.0
    b_c: 100000.0
    total_cost: 7.331888248375297
    best_fixed_cost: 12.033802879392129
  - scenario: train
    seed: 10371
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 1.576050518313789
    best_fixed_cost: 1.6061938758028154
  - scenario: train
    seed: 10372
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 4.406136117041262
    best_fixed_cost: 6.845538947320543
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.07359291755792703
    best_fixed_cost: 0.07405389547776124
  - scenario: train
    seed: 10374
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 57.497105210579385
    best_fixed_cost: 113.4220925999239
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.03712605308511305
    best_fixed_cost: 0.04429153338976961
  - scenario: train
    seed: 10376
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.03253556257321482
    best_fixed_cost: 0.03279796198023081
  - scenario: train
    seed: 10377
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 7.185245875111436
    best_fixed_cost: 21.96100927680452
  - scenario: train
    seed: 10378
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.20908340834079764
    best_fixed_cost: 0.20908340834079764
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.03846093253830373
    best_fixed_cost: 0.03893389147581934
  - scenario: train
    seed: 10380
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 4.512022350729502
    best_fixed_cost: 4.679434746647968
  - scenario: train
    seed: 10381
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.026054391157794
    best_fixed_cost: 7.072070990774462
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.10136779504268667
    best_fixed_cost: 0.4531570760520007
  - scenario: train
    seed: 10383
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 42.62552157233472
    best_fixed_cost: 188.08530807560777
  - scenario: train
    seed: 10384
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 3.8743787674032086
    best_fixed_cost: 5.400088500823175
  - scenario: train
    seed: 10385
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.1876278994320764
    best_fixed_cost: 2.4116939749103485
  - scenario: train
    seed: 10386
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.22667786750805935
    best_fixed_cost: 0.3325693712048363
  - scenario: train
    seed: 10387
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.985289498249308
    best_fixed_cost: 3.3361179249521937
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.07652823500263277
    best_fixed_cost: 0.22792867663758085
  - scenario: train
    seed: 10389
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 18.19042458091728
    best_fixed_cost: 103.0457653560337
  - scenario: train
    seed: 10390
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.1634358067984314
    best_fixed_cost: 2.938303082361294
  - scenario: train
    seed: 10391
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 8.062172549309677
    best_fixed_cost: 9.16917748892989
  - scenario: train
    seed: 10392
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 14.44451701701686
    best_fixed_cost: 22.798374604444163
  - scenario: train
    seed: 10393
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 48.825255502941964
    best_fixed_cost: 142.53100191454664
  - scenario: train
    seed: 10394
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 15.199534598777802
    best_fixed_cost: 20.75268830857266
  - scenario: train
    seed: 10395
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05821495928024675
    best_fixed_cost: 0.05821495928024675
  - scenario: train
    seed: 10396
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.14715043336092493
    best_fixed_cost: 0.1762799533994211
  - scenario: train
    seed: 10397
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.007361438830106483
    best_fixed_cost: 0.007361438830106483
  - scenario: train
    seed: 10398
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.738622750628493
    best_fixed_cost: 5.877300894794782
  - scenario: train
    seed: 10399
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.982080637994841
    best_fixed_cost: 5.039075398226926
  - scenario: train
    seed: 10400
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 9.389600983087568
    best_fixed_cost: 53.673116026588
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.07382521358156781
    best_fixed_cost: 0.09167475483025603
  - scenario: train
    seed: 10402
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.5423586839729406
    best_fixed_cost: 0.6083267543428308
  - scenario: train
    seed: 10403
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 12.476123871471492
    best_fixed_cost: 14.288739485150634
  - scenario: train
    seed: 10404
    m_c: 1.0
    b_c: 100000.0
    total_cost: 9.30098702020503
    best_fixed_cost: 25.968349797128624
  - scenario: train
    seed: 10405
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.05639313225781173
    best_fixed_cost: 0.05650150018240131
  - scenario: train
    seed: 10406
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 5.6386915146455205
    best_fixed_cost: 6.3399919681607155
  - scenario: train
    seed: 10407
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 4.657192622828481
    best_fixed_cost: 6.077779830169021
  - scenario: train
    seed: 10408
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 26.129992112279325
    best_fixed_cost: 79.8556548032767
  - scenario: train
    seed: 10409
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 4.3431086658914
    best_fixed_cost: 8.485416177458642
  - scenario: train
    seed: 10410
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 33.39596383732162
    best_fixed_cost: 200.44300111905596
  - scenario: train
    seed: 10411
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.17359428924143133
    best_fixed_cost: 0.17359428924143133
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.015652623006146126
    best_fixed_cost: 0.015728585212537456
  - scenario: train
    seed: 10413
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03319989917667564
    best_fixed_cost: 0.03319989917667564
  - scenario: train
    seed: 10414
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 2.097812912010019
    best_fixed_cost: 2.097812912013881
  - scenario: train
    seed: 10415
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0564666774762983
    best_fixed_cost: 0.0564666774762983
  - scenario: train
    seed: 10416
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 51.90980806145588
    best_fixed_cost: 88.45848070749983
  - scenario: train
    seed: 10417
    m_c: 10.0
    b_c: 100000.0
    total_cost: 13.31075960991829
    best_fixed_cost: 21.69982906895402
  - scenario: train
    seed: 10418
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 17.268321413812775
    best_fixed_cost: 30.400583835523975
  - scenario: train
    seed: 10419
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 15.063348761730126
    best_fixed_cost: 19.430223207416386
  - scenario: train
    seed: 10420
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.022302515619974872
    best_fixed_cost: 0.022302515619974872
  - scenario: train
    seed: 10421
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 0.039974205359329676
    best_fixed_cost: 0.04045164290632728
  - scenario: train
    seed: 10422
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 12.737743353638646
    best_fixed_cost: 17.341714387256236
  - scenario: train
    seed: 10423
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.13180289953377325
    best_fixed_cost: 0.18037094181414215
  - scenario: train
    seed: 10424
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 14.028038667628422
    best_fixed_cost: 35.38322300010516
  - scenario: train
    seed: 10425
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 4.069543449244332
    best_fixed_cost: 4.069626808088771
  - scenario: train
    seed: 10426
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 8.286915358794774
    best_fixed_cost: 11.148734013772206
  - scenario: train
    seed: 10427
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 5.717566755843297
    best_fixed_cost: 30.67240600383858
  - scenario: train
    seed: 10428
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.07912033631365455
    best_fixed_cost: 0.07912033631365455
  - scenario: train
    seed: 10429
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 9.67801076820969
    best_fixed_cost: 26.19106595595047
  - scenario: train
    seed: 10430
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 6.79536794640665
    best_fixed_cost: 9.083331457772045
  - scenario: train
    seed: 10431
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 15.983503654737037
    best_fixed_cost: 24.095283696798575
  - scenario: train
    seed: 10432
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 34.002430361644926
    best_fixed_cost: 62.11869313673826
  - scenario: train
    seed: 10433
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 7.203114838509858
    best_fixed_cost: 9.89543231596417
  - scenario: train
    seed: 10434
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.055686860645233704
    best_fixed_cost: 0.06291293604665155
  - scenario: train
    seed: 10435
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.019726429850226334
    best_fixed_cost: 0.019726429850226334
  - scenario: train
    seed: 10436
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 16.89013622926162
    best_fixed_cost: 122.23670844414781
  - scenario: train
    seed: 10437
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 42.43091694311905
    best_fixed_cost: 87.87424524921443
  - scenario: train
    seed: 10438
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 68.42765071620636
    best_fixed_cost: 68.42765071620899
  - scenario: train
    seed: 10439
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.1307203929810963
    best_fixed_cost: 4.61807937600963
  - scenario: train
    seed: 10440
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 11.901463883087775
    best_fixed_cost: 16.128273441775477
  - scenario: train
    seed: 10441
    m_c: 10.0
    b_c: 100000.0
    total_cost: 13.135415086126349
    best_fixed_cost: 26.97967381809719
  - scenario: train
    seed: 10442
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 117.4771169949781
    best_fixed_cost: 149.47547056248442
  - scenario: train
    seed: 10443
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 16.047427444148102
    best_fixed_cost: 16.047427444148102
  - scenario: train
    seed: 10444
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 18.876078010977658
    best_fixed_cost: 18.907889286117857
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.09559569020200771
    best_fixed_cost: 0.09901164219851519
  - scenario: train
    seed: 10446
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 23.68500721461107
    best_fixed_cost: 23.68500721461944
  - scenario: train
    seed: 10447
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 64.09907566765033
    best_fixed_cost: 415.5809350636815
  - scenario: train
    seed: 10448
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 22.608829373777564
    best_fixed_cost: 24.644606107686762
  - scenario: train
    seed: 10449
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 6.65458911431733
    best_fixed_cost: 25.3856486873846
  - scenario: train
    seed: 10450
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.9545463086395793
    best_fixed_cost: 1.1171337895684126
  - scenario: train
    seed: 10451
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 4.052807051941279
    best_fixed_cost: 4.994111682512127
  - scenario: train
    seed: 10452
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 53.55926030021935
    best_fixed_cost: 161.5895343169597
  - scenario: train
    seed: 10453
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.972648478796641
    best_fixed_cost: 0.9873021915851308
  - scenario: train
    seed: 10454
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 17.292912321706762
    best_fixed_cost: 25.169008732801522
  - scenario: train
    seed: 10455
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 5.056093972454075
    best_fixed_cost: 6.018718635508779
  - scenario: train
    seed: 10456
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.0617463058158942
    best_fixed_cost: 1.4875877969417046
  - scenario: train
    seed: 10457
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 1.1969391400575764
    best_fixed_cost: 1.3079023351444636
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.020734141659621327
    best_fixed_cost: 0.024927104863480348
  - scenario: train
    seed: 10459
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 1.5170316217134192
    best_fixed_cost: 1.5170316217134192
  - scenario: train
    seed: 10460
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.5487220916686701
    best_fixed_cost: 1.5509908276684485
  - scenario: train
    seed: 10461
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.2877356193480574
    best_fixed_cost: 4.736197463279024
  - scenario: train
    seed: 10462
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 14.130252713523408
    best_fixed_cost: 21.141213558322445
  - scenario: train
    seed: 10463
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02149915557627962
    best_fixed_cost: 0.02149915557627962
  - scenario: train
    seed: 10464
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 10.92916164496893
    best_fixed_cost: 36.31975385615541
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.1120892624647391
    best_fixed_cost: 0.12099904019829205
  - scenario: train
    seed: 10466
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.1437323850632777
    best_fixed_cost: 5.04269141548531
  - scenario: train
    seed: 10467
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.1907026540113758
    best_fixed_cost: 0.20437464063021604
  - scenario: train
    seed: 10468
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.6352395199900758
    best_fixed_cost: 2.9863013197307846
  - scenario: train
    seed: 10469
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 3.2332011485180954
    best_fixed_cost: 4.477977426428387
  - scenario: train
    seed: 10470
    m_c: 1.0
    b_c: 100000.0
    total_cost: 20.310742061345962
    best_fixed_cost: 41.808243154568274
  - scenario: train
    seed: 10471
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 33.69789804067725
    best_fixed_cost: 143.08914309285265
  - scenario: train
    seed: 10472
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00874453617994338
    best_fixed_cost: 0.00874453617994338
  - scenario: train
    seed: 10473
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.014779639337673721
    best_fixed_cost: 0.014779639337673721
  - scenario: train
    seed: 10474
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.360620600478991
    best_fixed_cost: 3.3606375458277467
  - scenario: train
    seed: 10475
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 3.7613703530696765
    best_fixed_cost: 4.3501824127773965
  - scenario: train
    seed: 10476
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 45.520252298944435
    best_fixed_cost: 141.82571980666026
  - scenario: train
    seed: 10477
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.011838602855809923
    best_fixed_cost: 0.011838602855809923
  - scenario: train
    seed: 10478
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.026519634796654798
    best_fixed_cost: 0.026519634796654798
  - scenario: train
    seed: 10479
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 3.4043145621301205
    best_fixed_cost: 4.433725109362532
  - scenario: train
    seed: 10480
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.17095865541074706
    best_fixed_cost: 0.17095865541074706
  - scenario: train
    seed: 10481
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.151323159535961
    best_fixed_cost: 6.430181701303722
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.07142010740077738
    best_fixed_cost: 0.07149970839069103
  - scenario: train
    seed: 10483
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.17770071225338202
    best_fixed_cost: 0.24719566560192263
  - scenario: train
    seed: 10484
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.016134832029041143
    best_fixed_cost: 0.016134832029041143
  - scenario: train
    seed: 10485
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.4621800006718786
    best_fixed_cost: 6.750426600438836
  - scenario: train
    seed: 10486
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.9116327522478607
    best_fixed_cost: 3.139110102571514
  - scenario: train
    seed: 10487
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.9595785204674174
    best_fixed_cost: 2.4875506626627706
  - scenario: train
    seed: 10488
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05033516530335742
    best_fixed_cost: 0.05033516530335742
  - scenario: train
    seed: 10489
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.09042594625837996
    best_fixed_cost: 0.09057131952780832
  - scenario: train
    seed: 10490
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.12445058700425693
    best_fixed_cost: 0.12445058700425693
  - scenario: train
    seed: 10491
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 42.278321566297755
    best_fixed_cost: 64.08941548227835
  - scenario: train
    seed: 10492
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 13.389080928169331
    best_fixed_cost: 15.091023679741841
  - scenario: train
    seed: 10493
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.2074728921481077
    best_fixed_cost: 0.23506901741078093
  - scenario: train
    seed: 10494
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.4832618775473336
    best_fixed_cost: 1.7318856855420406
  - scenario: train
    seed: 10495
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 4.706940007815739
    best_fixed_cost: 4.7074519191807305
  - scenario: train
    seed: 10496
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06823768654525265
    best_fixed_cost: 0.06823768654525265
  - scenario: train
    seed: 10497
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 27.631245678757455
    best_fixed_cost: 28.878293411700522
  - scenario: train
    seed: 10498
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.446554439154624
    best_fixed_cost: 1.6974047801183867
  - scenario: train
    seed: 10499
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 20.615357807048447
    best_fixed_cost: 23.449643766917475
  open: true
- preference: 0.75
  oracle_const: 9.514704830911977
  best_fixed: 18.510339944941496
  ratio: 0.5140210746649283
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 100000.0
    b_c: 316227.7660168379
    total_cost: 0.03303272945782977
    best_fixed_cost: 0.037374212890805315
  - scenario: paper_fig7
    seed: 101
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.033249008460372396
    best_fixed_cost: 0.04367934996871728
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.050818086998926475
    best_fixed_cost: 0.0674326223821376
  - scenario: paper_fig7
    seed: 103
    m_c: 100000.0
    b_c: 562341.3251903491
    total_cost: 0.044968072737663345
    best_fixed_cost: 0.06023966297677085
  - scenario: paper_fig11
    seed: 100
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.1323514299826163
    best_fixed_cost: 1.1964827191971046
  - scenario: paper_fig11
    seed: 101
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.1316417375030565
    best_fixed_cost: 1.1316560410872134
  - scenario: paper_fig11
    seed: 102
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.1393903530024176
    best_fixed_cost: 1.139402555010899
  - scenario: paper_fig11
    seed: 103
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.1311039337338449
    best_fixed_cost: 1.2284329380273793
  - scenario: paper_fig12
    seed: 100
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 9.315342665181392
    best_fixed_cost: 10.198059756995667
  - scenario: paper_fig12
    seed: 101
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 9.210886861801214
    best_fixed_cost: 9.721798172701295
  - scenario: paper_fig12
    seed: 102
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 9.21222811352871
    best_fixed_cost: 9.695790169773353
  - scenario: paper_fig12
    seed: 103
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 9.349385473783778
    best_fixed_cost: 10.317886001210336
  - scenario: paper_fig13
    seed: 100
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.2926161595466101
    best_fixed_cost: 1.2926161595466101
  - scenario: paper_fig13
    seed: 101
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.2967043038570725
    best_fixed_cost: 1.2968746578915866
  - scenario: paper_fig13
    seed: 102
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 1.2943048174317688
    best_fixed_cost: 1.2994389437647962
  - scenario: paper_fig13
    seed: 103
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.2979105270628866
    best_fixed_cost: 1.2979105270628866
  - scenario: paper_fig14
    seed: 100
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.8647399677310061
    best_fixed_cost: 4.494795777976531
  - scenario: paper_fig14
    seed: 101
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.840967461645944
    best_fixed_cost: 3.0122839340481313
  - scenario: paper_fig14
    seed: 102
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.8493405565812082
    best_fixed_cost: 2.935266518752396
  - scenario: paper_fig14
    seed: 103
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.9229509716298618
    best_fixed_cost: 4.904419782615135
  - scenario: train
    seed: 10000
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 5.78273290954095
    best_fixed_cost: 9.12305191175492
  - scenario: train
    seed: 10001
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 14.71858930190907
    best_fixed_cost: 14.71858930190907
  - scenario: train
    seed: 10002
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 4.179011338014021
    best_fixed_cost: 5.192321309182493
  - scenario: train
    seed: 10003
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 2.0345667767032545
    best_fixed_cost: 2.314466443731965
  - scenario: train
    seed: 10004
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.23174043138324882
    best_fixed_cost: 0.39999786812990423
  - scenario: train
    seed: 10005
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.01525218738955096
    best_fixed_cost: 0.016562147115376732
  - scenario: train
    seed: 10006
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 21.202490233939386
    best_fixed_cost: 32.37693969092618
  - scenario: train
    seed: 10007
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 10.658569938841886
    best_fixed_cost: 23.746700130030547
  - scenario: train
    seed: 10008
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 3.6277292011725715
    best_fixed_cost: 7.770108616812969
  - scenario: train
    seed: 10009
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.2623391411675118
    best_fixed_cost: 1.9572351840303268
  - scenario: train
    seed: 10010
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 29.09418013698133
    best_fixed_cost: 36.192059868988885
  - scenario: train
    seed: 10011
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 26.430110148753638
    best_fixed_cost: 53.86062953478339
  - scenario: train
    seed: 10012
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 5.992180995920018
    best_fixed_cost: 7.5932357279844975
  - scenario: train
    seed: 10013
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.015383256843842057
    best_fixed_cost: 0.04501583977180347
  - scenario: train
    seed: 10014
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004181278091171306
    best_fixed_cost: 0.004181278091171306
  - scenario: train
    seed: 10015
    m_c: 100.0
    b_c: 100000.0
    total_cost: 9.32387106141514
    best_fixed_cost: 9.950999106947886
  - scenario: train
    seed: 10016
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.06159349854467401
    best_fixed_cost: 0.06605761046733859
  - scenario: train
    seed: 10017
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 7.084342649654503
    best_fixed_cost: 8.925873770909622
  - scenario: train
    seed: 10018
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.5336293313431459
    best_fixed_cost: 0.5888261787934408
  - scenario: train
    seed: 10019
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.05485569126522279
    best_fixed_cost: 0.0626170028637123
  - scenario: train
    seed: 10020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.007913427131240982
    best_fixed_cost: 0.007913427131240982
  - scenario: train
    seed: 10021
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.020366687141146582
    best_fixed_cost: 0.020366687141146582
  - scenario: train
    seed: 10022
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.2964884345509524
    best_fixed_cost: 2.5296988921836125
  - scenario: train
    seed: 10023
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 8.193673270227086
    best_fixed_cost: 9.238368546117218
  - scenario: train
    seed: 10024
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 9.613601538949492
    best_fixed_cost: 10.558719972285143
  - scenario: train
    seed: 10025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.03072009305636051
    best_fixed_cost: 0.030734651139004514
  - scenario: train
    seed: 10026
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.6355293576789018
    best_fixed_cost: 1.8192990064381571
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.34347553869614567
    best_fixed_cost: 0.9432937079493706
  - scenario: train
    seed: 10028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.007712908450367731
    best_fixed_cost: 0.007712908450367731
  - scenario: train
    seed: 10029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004108847101094008
    best_fixed_cost: 0.004108847101094008
  - scenario: train
    seed: 10030
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 10.013773393183987
    best_fixed_cost: 15.030524546249023
  - scenario: train
    seed: 10031
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012840778408334655
    best_fixed_cost: 0.012840778408334655
  - scenario: train
    seed: 10032
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 1.2755144403577579
    best_fixed_cost: 4.920109857154761
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.005323942309523181
    best_fixed_cost: 0.005402988398579469
  - scenario: train
    seed: 10034
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.9160101809454155
    best_fixed_cost: 4.283896959863836
  - scenario: train
    seed: 10035
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 17.726913099889646
    best_fixed_cost: 36.20682227409795
  - scenario: train
    seed: 10036
    m_c: 100.0
    b_c: 100000.0
    total_cost: 5.202250773188311
    best_fixed_cost: 5.213407154734833
  - scenario: train
    seed: 10037
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 36.88891596345359
    best_fixed_cost: 48.57977175685976
  - scenario: train
    seed: 10038
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.8847002972077707
    best_fixed_cost: 0.9054382475580105
  - scenario: train
    seed: 10039
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.04120490668465065
    best_fixed_cost: 0.08514810269533979
  - scenario: train
    seed: 10040
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 24.422222976472863
    best_fixed_cost: 55.3330498503083
  - scenario: train
    seed: 10041
    m_c: 1.0
    b_c: 100000.0
    total_cost: 3.889077056065421
    best_fixed_cost: 4.873439748171874
  - scenario: train
    seed: 10042
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 5.78208608321867
    best_fixed_cost: 19.096715870054616
  - scenario: train
    seed: 10043
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 80.88993242945477
    best_fixed_cost: 297.46395468720124
  - scenario: train
    seed: 10044
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.4073663346038128
    best_fixed_cost: 4.490907428485936
  - scenario: train
    seed: 10045
    m_c: 100.0
    b_c: 10000.0
    total_cost: 13.754307148550325
    best_fixed_cost: 34.68362913451355
  - scenario: train
    seed: 10046
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.8369596412042264
    best_fixed_cost: 1.3589945329488644
  - scenario: train
    seed: 10047
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.783697496016777
    best_fixed_cost: 4.230746306500539
  - scenario: train
    seed: 10048
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 5.254802669633664
    best_fixed_cost: 5.280157599893923
  - scenario: train
    seed: 10049
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.8879067028739397
    best_fixed_cost: 0.9109537155093232
  - scenario: train
    seed: 10050
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 44.79371161524258
    best_fixed_cost: 75.30788484451158
  - scenario: train
    seed: 10051
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.0682290885939241
    best_fixed_cost: 0.06831251966810976
  - scenario: train
    seed: 10052
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.6773424224343215
    best_fixed_cost: 0.9067481988035635
  - scenario: train
    seed: 10053
    m_c: 100.0
    b_c: 10000.0
    total_cost: 9.016953123342816
    best_fixed_cost: 27.3609619529171
  - scenario: train
    seed: 10054
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.6628401468290277
    best_fixed_cost: 3.747254167377821
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.029116143429095374
    best_fixed_cost: 0.3434863484576195
  - scenario: train
    seed: 10056
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.3239908453237946
    best_fixed_cost: 0.32403190183518604
  - scenario: train
    seed: 10057
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.5072089208264945
    best_fixed_cost: 1.5072089208296782
  - scenario: train
    seed: 10058
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.37828902481869
    best_fixed_cost: 2.5825998243540633
  - scenario: train
    seed: 10059
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.647914613485231
    best_fixed_cost: 1.898962111395572
  - scenario: train
    seed: 10060
    m_c: 31622.776601683792
    b_c: 5623.413251903491
    total_cost: 0.08461138183501624
    best_fixed_cost: 0.13246551609235743
  - scenario: train
    seed: 10061
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 1.3863507250628655
    best_fixed_cost: 1.4162954067869382
  - scenario: train
    seed: 10062
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 13.909157602471002
    best_fixed_cost: 13.909157602471002
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.046634625506867575
    best_fixed_cost: 0.09471055793865943
  - scenario: train
    seed: 10064
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.4211892283414152
    best_fixed_cost: 0.7882521012812723
  - scenario: train
    seed: 10065
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.034211346683618436
    best_fixed_cost: 0.034211346683618436
  - scenario: train
    seed: 10066
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 16.19718673981443
    best_fixed_cost: 21.29289732774135
  - scenario: train
    seed: 10067
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 12.024581511296187
    best_fixed_cost: 22.541575636854304
  - scenario: train
    seed: 10068
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.665671907297438
    best_fixed_cost: 0.6657090932141758
  - scenario: train
    seed: 10069
    m_c: 100000.0
    b_c: 3162277.6601683795
    total_cost: 66.06355850047865
    best_fixed_cost: 220.39139856744353
  - scenario: train
    seed: 10070
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005690917250816661
    best_fixed_cost: 0.005690917250816661
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.28253520908793395
    best_fixed_cost: 0.5244232330804082
  - scenario: train
    seed: 10072
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.238370686956139
    best_fixed_cost: 2.184440991924757
  - scenario: train
    seed: 10073
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 69.79490271973627
    best_fixed_cost: 184.0550548900929
  - scenario: train
    seed: 10074
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.4146223733271726
    best_fixed_cost: 1.9338811645296081
  - scenario: train
    seed: 10075
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.03296150262847966
    best_fixed_cost: 0.037667333109010326
  - scenario: train
    seed: 10076
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 2.247371269277439
    best_fixed_cost: 2.398107243060264
  - scenario: train
    seed: 10077
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 59.072056599113154
    best_fixed_cost: 87.79573911727257
  - scenario: train
    seed: 10078
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 50.637474415734616
    best_fixed_cost: 58.07981690172937
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.005701841634845479
    best_fixed_cost: 0.005723366198667321
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.020042930651670936
    best_fixed_cost: 0.025154351803018362
  - scenario: train
    seed: 10081
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 6.210455152458399
    best_fixed_cost: 12.428374978484229
  - scenario: train
    seed: 10082
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 20.383078311273632
    best_fixed_cost: 20.383078311273632
  - scenario: train
    seed: 10083
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.2397389182382126
    best_fixed_cost: 5.112080028756209
  - scenario: train
    seed: 10084
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004285224387676113
    best_fixed_cost: 0.004285224387676113
  - scenario: train
    seed: 10085
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.015072543056679549
    best_fixed_cost: 0.0325065211954032
  - scenario: train
    seed: 10086
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.3931854748674595
    best_fixed_cost: 5.16088855084482
  - scenario: train
    seed: 10087
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.023297856614639956
    best_fixed_cost: 0.023297856614639956
  - scenario: train
    seed: 10088
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 8.07516026685886
    best_fixed_cost: 8.075177509806593
  - scenario: train
    seed: 10089
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.018636243800870263
    best_fixed_cost: 0.04992404780336946
  - scenario: train
    seed: 10090
    m_c: 3162.2776601683795
    b_c: 562341.3251903491
    total_cost: 2.6673572772967518
    best_fixed_cost: 4.514214938593141
  - scenario: train
    seed: 10091
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.06308649135825688
    best_fixed_cost: 0.09165408368899916
  - scenario: train
    seed: 10092
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.37642171149177167
    best_fixed_cost: 1.3506535356560156
  - scenario: train
    seed: 10093
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 40.335012212386054
    best_fixed_cost: 51.2072709133639
  - scenario: train
    seed: 10094
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.05412316700918092
    best_fixed_cost: 0.14346627368106812
  - scenario: train
    seed: 10095
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 26.222448906052147
    best_fixed_cost: 48.911073192735024
  - scenario: train
    seed: 10096
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 8.300766784113446
    best_fixed_cost: 9.923361296709585
  - scenario: train
    seed: 10097
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.19028031090399822
    best_fixed_cost: 1.8732157177946391
  - scenario: train
    seed: 10098
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 6.3207945197232505
    best_fixed_cost: 7.015457478188619
  - scenario: train
    seed: 10099
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 8.446182429007315
    best_fixed_cost: 8.446353486028293
  - scenario: train
    seed: 10100
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 72.19334581606036
    best_fixed_cost: 248.3544459229268
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.022548421425211563
    best_fixed_cost: 0.05687447194302543
  - scenario: train
    seed: 10102
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 4.172042422017765
    best_fixed_cost: 6.082719173904641
  - scenario: train
    seed: 10103
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.4429312134982455
    best_fixed_cost: 2.606945018720864
  - scenario: train
    seed: 10104
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 14.410498816289712
    best_fixed_cost: 17.984660377964563
  - scenario: train
    seed: 10105
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05885979955328528
    best_fixed_cost: 0.05885979955328528
  - scenario: train
    seed: 10106
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 5.238550402987012
    best_fixed_cost: 7.065001678012828
  - scenario: train
    seed: 10107
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 42.32743049924647
    best_fixed_cost: 76.46739822952976
  - scenario: train
    seed: 10108
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 2.5580169469520317
    best_fixed_cost: 5.860871841776651
  - scenario: train
    seed: 10109
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 7.389820606417215
    best_fixed_cost: 11.948160230781717
  - scenario: train
    seed: 10110
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015616178666912253
    best_fixed_cost: 0.015616178666912253
  - scenario: train
    seed: 10111
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.05738719680784007
    best_fixed_cost: 0.061655559018016816
  - scenario: train
    seed: 10112
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 61.83292530403574
    best_fixed_cost: 202.05831957470525
  - scenario: train
    seed: 10113
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 10.60518818904274
    best_fixed_cost: 20.68597855578837
  - scenario: train
    seed: 10114
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.010551053293493415
    best_fixed_cost: 0.010551053293493415
  - scenario: train
    seed: 10115
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 23.154747987813842
    best_fixed_cost: 48.51647047435064
  - scenario: train
    seed: 10116
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 4.022883883802122
    best_fixed_cost: 11.226209675870718
  - scenario: train
    seed: 10117
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 1.0875758658771493
    best_fixed_cost: 3.5685122038247283
  - scenario: train
    seed: 10118
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 10.80209513076817
    best_fixed_cost: 13.81917784600568
  - scenario: train
    seed: 10119
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.182229471053899
    best_fixed_cost: 8.914346468023476
  - scenario: train
    seed: 10120
    m_c: 1.0
    b_c: 100000.0
    total_cost: 1.5331873411876167
    best_fixed_cost: 1.5484845404396186
  - scenario: train
    seed: 10121
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 0.34569410695373026
    best_fixed_cost: 0.70159382253681
  - scenario: train
    seed: 10122
    m_c: 10.0
    b_c: 100000.0
    total_cost: 15.872418873478594
    best_fixed_cost: 16.33270589238612
  - scenario: train
    seed: 10123
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.3200430655680673
    best_fixed_cost: 0.4017599292887243
  - scenario: train
    seed: 10124
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 59.352319586063416
    best_fixed_cost: 71.84758725196102
  - scenario: train
    seed: 10125
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.12433191573069609
    best_fixed_cost: 0.12433832453650945
  - scenario: train
    seed: 10126
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.5117190151620727
    best_fixed_cost: 1.1121003005320294
  - scenario: train
    seed: 10127
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.06200723754025017
    best_fixed_cost: 0.07672896473034747
  - scenario: train
    seed: 10128
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 36.93272979755292
    best_fixed_cost: 67.31953710426616
  - scenario: train
    seed: 10129
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 5.054019707615978
    best_fixed_cost: 5.0628893113727
  - scenario: train
    seed: 10130
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 5.513639438169463
    best_fixed_cost: 5.5137455646208595
  - scenario: train
    seed: 10131
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.3880074057263185
    best_fixed_cost: 0.40710652314709206
  - scenario: train
    seed: 10132
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.042564966072546624
    best_fixed_cost: 0.042810823295811574
  - scenario: train
    seed: 10133
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 6.144218793365289
    best_fixed_cost: 15.12476973894794
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.009528396753545441
    best_fixed_cost: 0.009543201235113744
  - scenario: train
    seed: 10135
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 20.29463900526715
    best_fixed_cost: 25.54067057330806
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.025888149978196044
    best_fixed_cost: 0.10258513932153444
  - scenario: train
    seed: 10137
    m_c: 10000.0
    b_c: 562.341325190349
    total_cost: 0.3264721812500347
    best_fixed_cost: 1.2707103027763018
  - scenario: train
    seed: 10138
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.036731417924401995
    best_fixed_cost: 0.11074407951664124
  - scenario: train
    seed: 10139
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.6280789184753914
    best_fixed_cost: 0.634924376861832
  - scenario: train
    seed: 10140
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 5.323105160501723
    best_fixed_cost: 7.054311636009773
  - scenario: train
    seed: 10141
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 5.384598873565176
    best_fixed_cost: 12.080132919995679
  - scenario: train
    seed: 10142
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 18.011657891772803
    best_fixed_cost: 44.04470436909143
  - scenario: train
    seed: 10143
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.14863505366894056
    best_fixed_cost: 1.5295396917200061
  - scenario: train
    seed: 10144
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008107493243846079
    best_fixed_cost: 0.008107493243846079
  - scenario: train
    seed: 10145
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 12.059524400457885
    best_fixed_cost: 12.059524400457885
  - scenario: train
    seed: 10146
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 15.325808185101515
    best_fixed_cost: 16.628128804626886
  - scenario: train
    seed: 10147
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 21.965386420111205
    best_fixed_cost: 23.082581150977433
  - scenario: train
    seed: 10148
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 9.319883376458778
    best_fixed_cost: 13.2453936019133
  - scenario: train
    seed: 10149
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 7.034234724709242
    best_fixed_cost: 15.733688298861637
  - scenario: train
    seed: 10150
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.900987095805501
    best_fixed_cost: 3.5377097640253883
  - scenario: train
    seed: 10151
    m_c: 316.22776601683796
    b_c: 100.0
    total_cost: 0.0768894018003154
    best_fixed_cost: 0.1233364702327767
  - scenario: train
    seed: 10152
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.013558242812185359
    best_fixed_cost: 0.013558242812185359
  - scenario: train
    seed: 10153
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 7.922001736542219
    best_fixed_cost: 8.735389234122053
  - scenario: train
    seed: 10154
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 17.123605554835187
    best_fixed_cost: 32.0249189421563
  - scenario: train
    seed: 10155
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 22.18930328444796
    best_fixed_cost: 31.87371216498081
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.006293865446491382
    best_fixed_cost: 0.006485855314262446
  - scenario: train
    seed: 10157
    m_c: 10.0
    b_c: 100000.0
    total_cost: 8.366980765071244
    best_fixed_cost: 8.924389315116706
  - scenario: train
    seed: 10158
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 6.2031302777669
    best_fixed_cost: 6.203130277767267
  - scenario: train
    seed: 10159
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008927993219177132
    best_fixed_cost: 0.008927993219177132
  - scenario: train
    seed: 10160
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 2.8075011486549735
    best_fixed_cost: 2.8967789025931916
  - scenario: train
    seed: 10161
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 74.77796985752187
    best_fixed_cost: 283.6958084045411
  - scenario: train
    seed: 10162
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 4.125112515420721
    best_fixed_cost: 4.157574558748362
  - scenario: train
    seed: 10163
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 17.695132738214827
    best_fixed_cost: 21.60977127866246
  - scenario: train
    seed: 10164
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.02583037377899572
    best_fixed_cost: 0.12899672846023733
  - scenario: train
    seed: 10165
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.053749313002953575
    best_fixed_cost: 0.15915271970323278
  - scenario: train
    seed: 10166
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 24.77865496748515
    best_fixed_cost: 29.306659810822463
  - scenario: train
    seed: 10167
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 2.4953942583935795
    best_fixed_cost: 2.4954029636073005
  - scenario: train
    seed: 10168
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.782687088898683
    best_fixed_cost: 2.6808657454522793
  - scenario: train
    seed: 10169
    m_c: 100.0
    b_c: 100000.0
    total_cost: 13.104167327999937
    best_fixed_cost: 13.245726574509568
  - scenario: train
    seed: 10170
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 4.838611610883928
    best_fixed_cost: 8.391096407995322
  - scenario: train
    seed: 10171
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.018460983148454714
    best_fixed_cost: 0.02498245528126401
  - scenario: train
    seed: 10172
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 12.767380610003471
    best_fixed_cost: 12.767380610003471
  - scenario: train
    seed: 10173
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 12.570953840036655
    best_fixed_cost: 15.538099081195956
  - scenario: train
    seed: 10174
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 7.8796976835968735
    best_fixed_cost: 8.087650218724471
  - scenario: train
    seed: 10175
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 21.811129475244975
    best_fixed_cost: 23.127822600536287
  - scenario: train
    seed: 10176
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.15797174817110682
    best_fixed_cost: 0.15797174817110682
  - scenario: train
    seed: 10177
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.007420191384113254
    best_fixed_cost: 0.007420191384113254
  - scenario: train
    seed: 10178
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 11.473760446856984
    best_fixed_cost: 13.349558848636166
  - scenario: train
    seed: 10179
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 70.97508030682381
    best_fixed_cost: 212.94867863926157
  - scenario: train
    seed: 10180
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 9.453730567665007
    best_fixed_cost: 10.38691514243067
  - scenario: train
    seed: 10181
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008987584856394264
    best_fixed_cost: 0.008987584856394264
  - scenario: train
    seed: 10182
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 54.6519701091847
    best_fixed_cost: 321.75326182538885
  - scenario: train
    seed: 10183
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.1472279378157963
    best_fixed_cost: 2.866896115838361
  - scenario: train
    seed: 10184
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.1341636874303311
    best_fixed_cost: 0.19912210653517157
  - scenario: train
    seed: 10185
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.01894520529322296
    best_fixed_cost: 0.020333544529150954
  - scenario: train
    seed: 10186
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06843808313201469
    best_fixed_cost: 0.06843808313201469
  - scenario: train
    seed: 10187
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 22.74356398631538
    best_fixed_cost: 26.77029471021506
  - scenario: train
    seed: 10188
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.4502194716394068
    best_fixed_cost: 0.9901937701060834
  - scenario: train
    seed: 10189
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 9.839275226090756
    best_fixed_cost: 14.769406244141383
  - scenario: train
    seed: 10190
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 59.55346183206569
    best_fixed_cost: 59.55346183206569
  - scenario: train
    seed: 10191
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 5.927271299296158
    best_fixed_cost: 9.86923628801754
  - scenario: train
    seed: 10192
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 1.7627613178952473
    best_fixed_cost: 1.7919465771996244
  - scenario: train
    seed: 10193
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.852050324156765
    best_fixed_cost: 3.000879135646175
  - scenario: train
    seed: 10194
    m_c: 1.0
    b_c: 100000.0
    total_cost: 1.2788900437143331
    best_fixed_cost: 1.663520003877831
  - scenario: train
    seed: 10195
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.07802089268982668
    best_fixed_cost: 0.08586410832616581
  - scenario: train
    seed: 10196
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.0942204337220465
    best_fixed_cost: 0.09770923098712139
  - scenario: train
    seed: 10197
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.8269985209659878
    best_fixed_cost: 0.9228137601703953
  - scenario: train
    seed: 10198
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.014065628382229182
    best_fixed_cost: 0.014065628382229182
  - scenario: train
    seed: 10199
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 11.612316730479275
    best_fixed_cost: 12.773151673852734
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.05809161053818947
    best_fixed_cost: 0.0629838211241864
  - scenario: train
    seed: 10201
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 1.0000184051548224
    best_fixed_cost: 1.099778856809613
  - scenario: train
    seed: 10202
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 6.209711088661656
    best_fixed_cost: 7.489082168828505
  - scenario: train
    seed: 10203
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05350981480930645
    best_fixed_cost: 0.05350981480930645
  - scenario: train
    seed: 10204
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 2.067694394141566
    best_fixed_cost: 2.173329546196567
  - scenario: train
    seed: 10205
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 10.557429380997707
    best_fixed_cost: 27.805856854395937
  - scenario: train
    seed: 10206
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 14.768819296086004
    best_fixed_cost: 16.69257451535354
  - scenario: train
    seed: 10207
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 31.23064991789215
    best_fixed_cost: 38.2129300936094
  - scenario: train
    seed: 10208
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 7.233146374662546
    best_fixed_cost: 8.814764288510094
  - scenario: train
    seed: 10209
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 19.45158843989644
    best_fixed_cost: 19.50376502864831
  - scenario: train
    seed: 10210
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 74.48163435755937
    best_fixed_cost: 249.12660844115837
  - scenario: train
    seed: 10211
    m_c: 100.0
    b_c: 100000.0
    total_cost: 5.090581269837304
    best_fixed_cost: 5.371563360585215
  - scenario: train
    seed: 10212
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 35.387683639843644
    best_fixed_cost: 53.76565238157502
  - scenario: train
    seed: 10213
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 1.6457821202745575
    best_fixed_cost: 2.630324154889747
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.20812256503533955
    best_fixed_cost: 0.23661420253130183
  - scenario: train
    seed: 10215
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.24807993839888315
    best_fixed_cost: 0.2848270009108925
  - scenario: train
    seed: 10216
    m_c: 100.0
    b_c: 10000.0
    total_cost: 12.49497269814309
    best_fixed_cost: 39.01383602954161
  - scenario: train
    seed: 10217
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.3328597458120438
    best_fixed_cost: 0.3328641025072566
  - scenario: train
    seed: 10218
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.5887677345919681
    best_fixed_cost: 0.5887927478210934
  - scenario: train
    seed: 10219
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.7437810787622126
    best_fixed_cost: 1.964018760685308
  - scenario: train
    seed: 10220
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 6.151668177671316
    best_fixed_cost: 9.14437625027849
  - scenario: train
    seed: 10221
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.3209798233674506
    best_fixed_cost: 12.430337213034171
  - scenario: train
    seed: 10222
    m_c: 10.0
    b_c: 100000.0
    total_cost: 4.496003977399144
    best_fixed_cost: 5.155351047918747
  - scenario: train
    seed: 10223
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005005088791624207
    best_fixed_cost: 0.005005088791624207
  - scenario: train
    seed: 10224
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.888470298473647
    best_fixed_cost: 3.1775623345513844
  - scenario: train
    seed: 10225
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 37.67433470791125
    best_fixed_cost: 64.19589617629715
  - scenario: train
    seed: 10226
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.009756848310951555
    best_fixed_cost: 0.009756848310951555
  - scenario: train
    seed: 10227
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 6.985589271976889
    best_fixed_cost: 10.16858156159512
  - scenario: train
    seed: 10228
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 50.5719833630861
    best_fixed_cost: 86.21447211233664
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.05636335595498891
    best_fixed_cost: 0.4196173982533918
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.0108114188807069
    best_fixed_cost: 0.20605324335429911
  - scenario: train
    seed: 10231
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.5159770912324328
    best_fixed_cost: 1.5159913440561539
  - scenario: train
    seed: 10232
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 33.4798120393675
    best_fixed_cost: 49.761959141261684
  - scenario: train
    seed: 10233
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 2.530501974485615
    best_fixed_cost: 40.068581939708736
  - scenario: train
    seed: 10234
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 2.145148741111564
    best_fixed_cost: 2.632531283963354
  - scenario: train
    seed: 10235
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 7.512331565145221
    best_fixed_cost: 7.838125089231229
  - scenario: train
    seed: 10236
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 19.481785248354523
    best_fixed_cost: 57.47453415949663
  - scenario: train
    seed: 10237
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 22.93641605760506
    best_fixed_cost: 22.93641605760506
  - scenario: train
    seed: 10238
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.017462711006290255
    best_fixed_cost: 0.018497321150506854
  - scenario: train
    seed: 10239
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.31230757240259666
    best_fixed_cost: 2.0267170804302044
  - scenario: train
    seed: 10240
    m_c: 1.0
    b_c: 100000.0
    total_cost: 0.30791184102305874
    best_fixed_cost: 0.3246826263212509
  - scenario: train
    seed: 10241
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.4767526279875716
    best_fixed_cost: 4.266138702042257
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.00745811047876736
    best_fixed_cost: 0.008193235001418019
  - scenario: train
    seed: 10243
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.0522040631328944
    best_fixed_cost: 2.037966590523715
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.00822418188755612
    best_fixed_cost: 0.008249752865900007
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.013261488776116883
    best_fixed_cost: 0.013995278674650459
  - scenario: train
    seed: 10246
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 1.1669967570609343
    best_fixed_cost: 1.6836820291467904
  - scenario: train
    seed: 10247
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.344905485836029
    best_fixed_cost: 1.8915172393716193
  - scenario: train
    seed: 10248
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.264619205059635
    best_fixed_cost: 0.26464209165238134
  - scenario: train
    seed: 10249
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.009803102414484767
    best_fixed_cost: 0.009803102414484767
  - scenario: train
    seed: 10250
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.704047195744053
    best_fixed_cost: 3.7331469109497752
  - scenario: train
    seed: 10251
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.8485156966996583
    best_fixed_cost: 4.76408577098915
  - scenario: train
    seed: 10252
    m_c: 10000.0
    b_c: 1778.2794100389228
    total_cost: 0.26137041654370585
    best_fixed_cost: 0.6405270331582598
  - scenario: train
    seed: 10253
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 2.3657933336032984
    best_fixed_cost: 2.740068475451616
  - scenario: train
    seed: 10254
    m_c: 316.22776601683796
    b_c: 56234.13251903491
    total_cost: 5.3438168177164
    best_fixed_cost: 5.728775460501865
  - scenario: train
    seed: 10255
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03402130071917494
    best_fixed_cost: 0.03402130071917494
  - scenario: train
    seed: 10256
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 16.38210823220715
    best_fixed_cost: 17.888279848107395
  - scenario: train
    seed: 10257
    m_c: 100.0
    b_c: 100000.0
    total_cost: 17.214000643899656
    best_fixed_cost: 17.27841111272217
  - scenario: train
    seed: 10258
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.600822296049295
    best_fixed_cost: 1.6008336744387714
  - scenario: train
    seed: 10259
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 10.580090661447949
    best_fixed_cost: 21.69197231354771
  - scenario: train
    seed: 10260
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 53.457028615146825
    best_fixed_cost: 87.012660294911
  - scenario: train
    seed: 10261
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.9773173521092597
    best_fixed_cost: 2.977333070607018
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.30185960447750687
    best_fixed_cost: 0.30201212757049567
  - scenario: train
    seed: 10263
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004359805466513696
    best_fixed_cost: 0.004359805466513696
  - scenario: train
    seed: 10264
    m_c: 10.0
    b_c: 100000.0
    total_cost: 11.569565700307589
    best_fixed_cost: 11.994438671414652
  - scenario: train
    seed: 10265
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.006366321973064573
    best_fixed_cost: 0.006408322685796291
  - scenario: train
    seed: 10266
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 4.653938123487352
    best_fixed_cost: 5.9503887963499835
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.048254527701436165
    best_fixed_cost: 0.04848658906492717
  - scenario: train
    seed: 10268
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 44.414679151689924
    best_fixed_cost: 77.12931178915315
  - scenario: train
    seed: 10269
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 56.60259233794401
    best_fixed_cost: 63.28293194956706
  - scenario: train
    seed: 10270
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.3810308950625264
    best_fixed_cost: 1.3035457211392527
  - scenario: train
    seed: 10271
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 59.18082859115394
    best_fixed_cost: 124.19453670843275
  - scenario: train
    seed: 10272
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 3.443919747312494
    best_fixed_cost: 6.164980660467834
  - scenario: train
    seed: 10273
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 8.743068517319214
    best_fixed_cost: 8.743068517319214
  - scenario: train
    seed: 10274
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.0040904418678888235
    best_fixed_cost: 0.004323984332514839
  - scenario: train
    seed: 10275
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.008057643225608209
    best_fixed_cost: 0.01163120808145475
  - scenario: train
    seed: 10276
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 23.168795152644698
    best_fixed_cost: 35.51137115998721
  - scenario: train
    seed: 10277
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.085266041634217
    best_fixed_cost: 3.048594588186236
  - scenario: train
    seed: 10278
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01741982135049761
    best_fixed_cost: 0.01741982135049761
  - scenario: train
    seed: 10279
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.8688537780169868
    best_fixed_cost: 2.0534367156417312
  - scenario: train
    seed: 10280
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 11.8272822228638
    best_fixed_cost: 18.588667923004266
  - scenario: train
    seed: 10281
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 4.2254423104754375
    best_fixed_cost: 8.620008613872665
  - scenario: train
    seed: 10282
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.08705060792701409
    best_fixed_cost: 0.1285468097077629
  - scenario: train
    seed: 10283
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01993068900327214
    best_fixed_cost: 0.01993068900327214
  - scenario: train
    seed: 10284
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.07593536495529891
    best_fixed_cost: 0.11613602132375409
  - scenario: train
    seed: 10285
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.38988683430178633
    best_fixed_cost: 0.3957927589270365
  - scenario: train
    seed: 10286
    m_c: 1.0
    b_c: 100000.0
    total_cost: 1.6493773440045956
    best_fixed_cost: 1.7821096512077943
  - scenario: train
    seed: 10287
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 2.796876032843183
    best_fixed_cost: 2.9648464230635083
  - scenario: train
    seed: 10288
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.014387104106823704
    best_fixed_cost: 0.014544124246272641
  - scenario: train
    seed: 10289
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.006870767242350525
    best_fixed_cost: 0.006870767242350525
  - scenario: train
    seed: 10290
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05537314235845436
    best_fixed_cost: 0.05537314235845436
  - scenario: train
    seed: 10291
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 10.182018671199325
    best_fixed_cost: 14.693570581638816
  - scenario: train
    seed: 10292
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.9814836824503446
    best_fixed_cost: 1.0350851842009612
  - scenario: train
    seed: 10293
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 8.239984300281833
    best_fixed_cost: 8.243005904720382
  - scenario: train
    seed: 10294
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 13.343023788201998
    best_fixed_cost: 21.49691747407429
  - scenario: train
    seed: 10295
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 174.8705849654724
    best_fixed_cost: 174.8705849654724
  - scenario: train
    seed: 10296
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.02886740056903725
    best_fixed_cost: 0.02886740056903725
  - scenario: train
    seed: 10297
    m_c: 10.0
    b_c: 100000.0
    total_cost: 4.17789234975454
    best_fixed_cost: 4.402551401483521
  - scenario: train
    seed: 10298
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 7.781207443055162
    best_fixed_cost: 17.97917139618024
  - scenario: train
    seed: 10299
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 2.207154746610674
    best_fixed_cost: 3.1030520913818567
  - scenario: train
    seed: 10300
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 12.603433676243846
    best_fixed_cost: 14.191106091278137
  - scenario: train
    seed: 10301
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 10.813753412082743
    best_fixed_cost: 29.24374946184554
  - scenario: train
    seed: 10302
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 40.93023631662083
    best_fixed_cost: 95.99221236453747
  - scenario: train
    seed: 10303
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 16.959897319428478
    best_fixed_cost: 20.124366952687616
  - scenario: train
    seed: 10304
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 2.0973732952051316
    best_fixed_cost: 2.3498882673475325
  - scenario: train
    seed: 10305
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.1870394497997041
    best_fixed_cost: 0.5054506376761607
  - scenario: train
    seed: 10306
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 1.9571238756887812
    best_fixed_cost: 2.598215027774663
  - scenario: train
    seed: 10307
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.09206535414382666
    best_fixed_cost: 0.10036926487376971
  - scenario: train
    seed: 10308
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.019576488497058637
    best_fixed_cost: 0.020231117460849418
  - scenario: train
    seed: 10309
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 5.5716000833165555
    best_fixed_cost: 5.8945624464164865
  - scenario: train
    seed: 10310
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 9.932122559286446
    best_fixed_cost: 16.594465142068834
  - scenario: train
    seed: 10311
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0047015313614217685
    best_fixed_cost: 0.0047015313614217685
  - scenario: train
    seed: 10312
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.039339333278609834
    best_fixed_cost: 0.1341534451321141
  - scenario: train
    seed: 10313
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.05935747595981341
    best_fixed_cost: 0.05935747595981341
  - scenario: train
    seed: 10314
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 1.7319871281077377
    best_fixed_cost: 3.039797013379636
  - scenario: train
    seed: 10315
    m_c: 10.0
    b_c: 100000.0
    total_cost: 15.711139511857295
    best_fixed_cost: 16.317970418543844
  - scenario: train
    seed: 10316
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 13.214148295975946
    best_fixed_cost: 25.743404172463613
  - scenario: train
    seed: 10317
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.3498924421585871
    best_fixed_cost: 0.35130364172254935
  - scenario: train
    seed: 10318
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 3.885566715382848
    best_fixed_cost: 4.559124305522598
  - scenario: train
    seed: 10319
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 15.648484854085547
    best_fixed_cost: 28.345402626778647
  - scenario: train
    seed: 10320
    m_c: 316.22776601683796
    b_c: 10000000.0
    total_cost: 4.916025972760736
    best_fixed_cost: 58.40750869674074
  - scenario: train
    seed: 10321
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 66.79621023929919
    best_fixed_cost: 608.9475398802105
  - scenario: train
    seed: 10322
    m_c: 31622.776601683792
    b_c: 1000000.0
    total_cost: 67.79696486299112
    best_fixed_cost: 96.21530669962182
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.04635936278926753
    best_fixed_cost: 0.07053981032750511
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.029009555145013643
    best_fixed_cost: 0.26779049428764684
  - scenario: train
    seed: 10325
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01836816810737006
    best_fixed_cost: 0.01836816810737006
  - scenario: train
    seed: 10326
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 9.790693134165213
    best_fixed_cost: 11.085576406409489
  - scenario: train
    seed: 10327
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 29.772330040856154
    best_fixed_cost: 43.72163438013668
  - scenario: train
    seed: 10328
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 14.187547598388582
    best_fixed_cost: 14.187547598388582
  - scenario: train
    seed: 10329
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.2181536093837697
    best_fixed_cost: 2.218160186816713
  - scenario: train
    seed: 10330
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 33.49348478352157
    best_fixed_cost: 60.141154029718386
  - scenario: train
    seed: 10331
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.04065793428757942
    best_fixed_cost: 0.040792873867281025
  - scenario: train
    seed: 10332
    m_c: 1.0
    b_c: 10000.0
    total_cost: 0.03368972750377786
    best_fixed_cost: 0.03546238155107684
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.04435604974186859
    best_fixed_cost: 0.04449175086717108
  - scenario: train
    seed: 10334
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 4.869262928376263
    best_fixed_cost: 5.035101796153189
  - scenario: train
    seed: 10335
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 50.55289278480073
    best_fixed_cost: 63.066497919157705
  - scenario: train
    seed: 10336
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 18.95019206767686
    best_fixed_cost: 49.44580917048491
  - scenario: train
    seed: 10337
    m_c: 100000.0
    b_c: 1778279.410038923
    total_cost: 13.60656625430776
    best_fixed_cost: 37.37859479564551
  - scenario: train
    seed: 10338
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.4184169168488901
    best_fixed_cost: 0.43506783003657024
  - scenario: train
    seed: 10339
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.9161843604756972
    best_fixed_cost: 0.9742195914044847
  - scenario: train
    seed: 10340
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 62.57260140838649
    best_fixed_cost: 110.77728509718112
  - scenario: train
    seed: 10341
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.9498929611357335
    best_fixed_cost: 0.9924275399653157
  - scenario: train
    seed: 10342
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.007806678151716361
    best_fixed_cost: 0.008301303509034878
  - scenario: train
    seed: 10343
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 5.144145463088162
    best_fixed_cost: 8.150903509852522
  - scenario: train
    seed: 10344
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.3918651673975173
    best_fixed_cost: 2.5256306491960547
  - scenario: train
    seed: 10345
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 7.342955966506907
    best_fixed_cost: 7.342955966506907
  - scenario: train
    seed: 10346
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 52.0326999624396
    best_fixed_cost: 86.66325972973719
  - scenario: train
    seed: 10347
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 23.736235702920695
    best_fixed_cost: 25.81109141936565
  - scenario: train
    seed: 10348
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 10.11371349822911
    best_fixed_cost: 10.113713498255196
  - scenario: train
    seed: 10349
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.19768945551225522
    best_fixed_cost: 0.4183448201782183
  - scenario: train
    seed: 10350
    m_c: 1.0
    b_c: 100000.0
    total_cost: 36.41258409544407
    best_fixed_cost: 39.88875172969517
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.008622845712405737
    best_fixed_cost: 0.008736320422560784
  - scenario: train
    seed: 10352
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03090617359437404
    best_fixed_cost: 0.03090617359437404
  - scenario: train
    seed: 10353
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.06053132519038181
    best_fixed_cost: 0.060531325191637286
  - scenario: train
    seed: 10354
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 9.60732228921732
    best_fixed_cost: 10.496757896556277
  - scenario: train
    seed: 10355
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 4.570935137209699
    best_fixed_cost: 4.685987708839088
  - scenario: train
    seed: 10356
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.721145773756816
    best_fixed_cost: 1.9621860758621412
  - scenario: train
    seed: 10357
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 11.649516582482214
    best_fixed_cost: 14.085866183727006
  - scenario: train
    seed: 10358
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 9.148411218904956
    best_fixed_cost: 9.390755836246548
  - scenario: train
    seed: 10359
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.5700146073032308
    best_fixed_cost: 1.8004649610962513
  - scenario: train
    seed: 10360
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 1.2522708847015491
    best_fixed_cost: 1.3190686917412584
  - scenario: train
    seed: 10361
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 13.168895891599705
    best_fixed_cost: 36.73110546723039
  - scenario: train
    seed: 10362
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 8.532919371859313
    best_fixed_cost: 8.532919371859313
  - scenario: train
    seed: 10363
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.1726225024538377
    best_fixed_cost: 2.281636091902173
  - scenario: train
    seed: 10364
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.21048327317508753
    best_fixed_cost: 0.23850189174369857
  - scenario: train
    seed: 10365
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.5204983684073302
    best_fixed_cost: 1.1364895442648473
  - scenario: train
    seed: 10366
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004148468682770434
    best_fixed_cost: 0.004148468682770434
  - scenario: train
    seed: 10367
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.3604762880082832
    best_fixed_cost: 0.4391938508212788
  - scenario: train
    seed: 10368
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 6.649079051981191
    best_fixed_cost: 6.674974677345767
  - scenario: train
    seed: 10369
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 8.157636969782526
    best_fixed_cost: 8.179279740066825
  - scenario: train
    seed: 10370
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 4.939363366629427
    best_fixed_cost: 7.717598033323182
  - scenario: train
    seed: 10371
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.8481318310672445
    best_fixed_cost: 1.855915595807601
  - scenario: train
    seed: 10372
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 2.720761848270009
    best_fixed_cost: 3.549571924214497
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.0368179947600278
    best_fixed_cost: 0.03967712433990134
  - scenario: train
    seed: 10374
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 78.29101060749738
    best_fixed_cost: 126.5787871626511
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.01858337391014357
    best_fixed_cost: 0.030650414852369707
  - scenario: train
    seed: 10376
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.016268652602133518
    best_fixed_cost: 0.016568730393157458
  - scenario: train
    seed: 10377
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.039898036020064
    best_fixed_cost: 9.832882646102714
  - scenario: train
    seed: 10378
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.10454170417039882
    best_fixed_cost: 0.10454170417039882
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.019230466269151866
    best_fixed_cost: 0.019233830112437435
  - scenario: train
    seed: 10380
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.5111837125301903
    best_fixed_cost: 3.953497391752796
  - scenario: train
    seed: 10381
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.405555162679767
    best_fixed_cost: 3.8289439635349436
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.05095696881977952
    best_fixed_cost: 1.1722642779842747
  - scenario: train
    seed: 10383
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 60.462062860726654
    best_fixed_cost: 173.8082200652097
  - scenario: train
    seed: 10384
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.7618556169414057
    best_fixed_cost: 4.752056839150801
  - scenario: train
    seed: 10385
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.6639597671013038
    best_fixed_cost: 0.9329565644197431
  - scenario: train
    seed: 10386
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.18099998209696339
    best_fixed_cost: 0.4807927261094948
  - scenario: train
    seed: 10387
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 2.738098408384131
    best_fixed_cost: 3.3023179286819255
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.03828261109003986
    best_fixed_cost: 0.39609459362948485
  - scenario: train
    seed: 10389
    m_c: 100.0
    b_c: 10000.0
    total_cost: 9.465869541199599
    best_fixed_cost: 32.653247780265204
  - scenario: train
    seed: 10390
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.5126851184418522
    best_fixed_cost: 1.8851263477615197
  - scenario: train
    seed: 10391
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 5.994759471082466
    best_fixed_cost: 6.18345954383392
  - scenario: train
    seed: 10392
    m_c: 10.0
    b_c: 100000.0
    total_cost: 7.698816674885387
    best_fixed_cost: 8.77618787211088
  - scenario: train
    seed: 10393
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 64.454936765782
    best_fixed_cost: 121.84053030477914
  - scenario: train
    seed: 10394
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 14.720984305158526
    best_fixed_cost: 17.25670001495758
  - scenario: train
    seed: 10395
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.029107479640123377
    best_fixed_cost: 0.029107479640123377
  - scenario: train
    seed: 10396
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.09248279098541856
    best_fixed_cost: 0.09258269259146353
  - scenario: train
    seed: 10397
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0036807194150532416
    best_fixed_cost: 0.0036807194150532416
  - scenario: train
    seed: 10398
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 2.216711110873457
    best_fixed_cost: 3.1740635983749987
  - scenario: train
    seed: 10399
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.7620648230741245
    best_fixed_cost: 4.022491078742919
  - scenario: train
    seed: 10400
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 4.760657231089669
    best_fixed_cost: 13.307200820437334
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.036912606790783904
    best_fixed_cost: 0.08645674747525854
  - scenario: train
    seed: 10402
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.5683196816916734
    best_fixed_cost: 0.7204234650135983
  - scenario: train
    seed: 10403
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 13.349273138825646
    best_fixed_cost: 14.931054049361265
  - scenario: train
    seed: 10404
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 4.9467462083128915
    best_fixed_cost: 8.333011550515636
  - scenario: train
    seed: 10405
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.030128397899348347
    best_fixed_cost: 0.03020114663688482
  - scenario: train
    seed: 10406
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 4.037711409197641
    best_fixed_cost: 4.337155863298528
  - scenario: train
    seed: 10407
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.437745333436892
    best_fixed_cost: 3.814511214962035
  - scenario: train
    seed: 10408
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 13.520143497401971
    best_fixed_cost: 25.65433938605095
  - scenario: train
    seed: 10409
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 2.4207745924187027
    best_fixed_cost: 3.5873793312839157
  - scenario: train
    seed: 10410
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 16.864146084106647
    best_fixed_cost: 48.04079944341936
  - scenario: train
    seed: 10411
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.12795453286725358
    best_fixed_cost: 0.12795453286725358
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.007826311503073063
    best_fixed_cost: 0.007860537608211149
  - scenario: train
    seed: 10413
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01659994958833782
    best_fixed_cost: 0.01659994958833782
  - scenario: train
    seed: 10414
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.6213035349860094
    best_fixed_cost: 1.6442229138857405
  - scenario: train
    seed: 10415
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02823333873814915
    best_fixed_cost: 0.02823333873814915
  - scenario: train
    seed: 10416
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 27.86710060586102
    best_fixed_cost: 33.46753408422363
  - scenario: train
    seed: 10417
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 7.867419013495298
    best_fixed_cost: 11.325484623042318
  - scenario: train
    seed: 10418
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 9.367377063790409
    best_fixed_cost: 13.135552413245286
  - scenario: train
    seed: 10419
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 8.816383445464815
    best_fixed_cost: 10.245887209276736
  - scenario: train
    seed: 10420
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.011151257809987436
    best_fixed_cost: 0.011151257809987436
  - scenario: train
    seed: 10421
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 0.01999367949237016
    best_fixed_cost: 0.020670167990294887
  - scenario: train
    seed: 10422
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 12.136084733659196
    best_fixed_cost: 17.040861957177786
  - scenario: train
    seed: 10423
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.12852177683083932
    best_fixed_cost: 0.25907095918621403
  - scenario: train
    seed: 10424
    m_c: 100.0
    b_c: 10000.0
    total_cost: 7.883931190422777
    best_fixed_cost: 15.748356112947716
  - scenario: train
    seed: 10425
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 4.120742953879526
    best_fixed_cost: 4.12077156839935
  - scenario: train
    seed: 10426
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 8.885056529978687
    best_fixed_cost: 12.918791212167575
  - scenario: train
    seed: 10427
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.9241534321370852
    best_fixed_cost: 8.517739858537901
  - scenario: train
    seed: 10428
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03956016815682727
    best_fixed_cost: 0.03956016815682727
  - scenario: train
    seed: 10429
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 5.046283883561105
    best_fixed_cost: 8.935859355510832
  - scenario: train
    seed: 10430
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 3.484589703177349
    best_fixed_cost: 3.8551510063935766
  - scenario: train
    seed: 10431
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 9.756584118411737
    best_fixed_cost: 12.084228215550755
  - scenario: train
    seed: 10432
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 33.089467507313046
    best_fixed_cost: 44.239018797705945
  - scenario: train
    seed: 10433
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 5.929944996520886
    best_fixed_cost: 6.917668547905316
  - scenario: train
    seed: 10434
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.027843430322616852
    best_fixed_cost: 0.039984562395878866
  - scenario: train
    seed: 10435
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.009863214925113167
    best_fixed_cost: 0.009863214925113167
  - scenario: train
    seed: 10436
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 8.701688535295384
    best_fixed_cost: 31.77045617652501
  - scenario: train
    seed: 10437
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 54.23236382986765
    best_fixed_cost: 85.99495407932298
  - scenario: train
    seed: 10438
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 50.725001550239426
    best_fixed_cost: 53.099995656589144
  - scenario: train
    seed: 10439
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 1.6215711520663922
    best_fixed_cost: 3.3819456319605985
  - scenario: train
    seed: 10440
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 6.195704510267983
    best_fixed_cost: 6.797988465064295
  - scenario: train
    seed: 10441
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 7.438309173210267
    best_fixed_cost: 12.052117565578953
  - scenario: train
    seed: 10442
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 66.91798839728418
    best_fixed_cost: 73.66415218104916
  - scenario: train
    seed: 10443
    m_c: 1.0
    b_c: 100000.0
    total_cost: 11.066628652062125
    best_fixed_cost: 11.427931556965682
  - scenario: train
    seed: 10444
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 16.531363305252874
    best_fixed_cost: 16.58876904702228
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.048176907109678535
    best_fixed_cost: 0.05251471736676532
  - scenario: train
    seed: 10446
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 19.598507987064608
    best_fixed_cost: 19.598507987064608
  - scenario: train
    seed: 10447
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 93.83925102352019
    best_fixed_cost: 380.8265675367218
  - scenario: train
    seed: 10448
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 20.964631232531783
    best_fixed_cost: 21.95168782981233
  - scenario: train
    seed: 10449
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 3.4495263429866982
    best_fixed_cost: 7.6572206195062975
  - scenario: train
    seed: 10450
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.7623498388508934
    best_fixed_cost: 0.98825011407607
  - scenario: train
    seed: 10451
    m_c: 1.0
    b_c: 100000.0
    total_cost: 2.760497042591248
    best_fixed_cost: 3.0066452395013923
  - scenario: train
    seed: 10452
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 73.05168653330124
    best_fixed_cost: 154.9931507370108
  - scenario: train
    seed: 10453
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.9418010746044724
    best_fixed_cost: 0.9883337460533582
  - scenario: train
    seed: 10454
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 9.779787431647467
    best_fixed_cost: 10.921525318663823
  - scenario: train
    seed: 10455
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 6.316396069186749
    best_fixed_cost: 7.777018694930185
  - scenario: train
    seed: 10456
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.670012075923713
    best_fixed_cost: 1.0148577365904816
  - scenario: train
    seed: 10457
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.0480704572182495
    best_fixed_cost: 1.2034188960820589
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.010421595480436288
    best_fixed_cost: 0.01795237400422995
  - scenario: train
    seed: 10459
    m_c: 1.0
    b_c: 100000.0
    total_cost: 0.9681609326452589
    best_fixed_cost: 0.9715818341608898
  - scenario: train
    seed: 10460
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 1.19449057858919
    best_fixed_cost: 1.2460598417615474
  - scenario: train
    seed: 10461
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 1.2710222502325408
    best_fixed_cost: 2.110058498030322
  - scenario: train
    seed: 10462
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 8.31290752984566
    best_fixed_cost: 9.997457541679587
  - scenario: train
    seed: 10463
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01074957778813981
    best_fixed_cost: 0.01074957778813981
  - scenario: train
    seed: 10464
    m_c: 1.0
    b_c: 10000.0
    total_cost: 5.810038031109375
    best_fixed_cost: 12.38051892784663
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.0561996368434037
    best_fixed_cost: 0.05964606333943273
  - scenario: train
    seed: 10466
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 1.1733748051071693
    best_fixed_cost: 1.798101688382089
  - scenario: train
    seed: 10467
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.1381676143865012
    best_fixed_cost: 0.15824557166737346
  - scenario: train
    seed: 10468
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.7286431707466363
    best_fixed_cost: 2.019212805050397
  - scenario: train
    seed: 10469
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.797888262801235
    best_fixed_cost: 2.0670124815707314
  - scenario: train
    seed: 10470
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 10.420995913297523
    best_fixed_cost: 14.302768744588912
  - scenario: train
    seed: 10471
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 46.73121366959493
    best_fixed_cost: 130.52800216756083
  - scenario: train
    seed: 10472
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00437226808997169
    best_fixed_cost: 0.00437226808997169
  - scenario: train
    seed: 10473
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.007389819668836861
    best_fixed_cost: 0.007389819668836861
  - scenario: train
    seed: 10474
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 2.621256714637747
    best_fixed_cost: 2.621256714637747
  - scenario: train
    seed: 10475
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 2.4849874562635
    best_fixed_cost: 2.5777944424699406
  - scenario: train
    seed: 10476
    m_c: 100000.0
    b_c: 3162277.6601683795
    total_cost: 63.3538476083897
    best_fixed_cost: 141.69296244540084
  - scenario: train
    seed: 10477
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0059193014279049615
    best_fixed_cost: 0.0059193014279049615
  - scenario: train
    seed: 10478
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.013259817398327399
    best_fixed_cost: 0.013259817398327399
  - scenario: train
    seed: 10479
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 2.371497271911835
    best_fixed_cost: 3.416078446178537
  - scenario: train
    seed: 10480
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.161352518934211
    best_fixed_cost: 0.161352518934211
  - scenario: train
    seed: 10481
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.6649026134324014
    best_fixed_cost: 3.7448664078516547
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.03571005370038869
    best_fixed_cost: 0.03582007396252874
  - scenario: train
    seed: 10483
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.13471652664030648
    best_fixed_cost: 0.2687502026507213
  - scenario: train
    seed: 10484
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008067416014520571
    best_fixed_cost: 0.008067416014520571
  - scenario: train
    seed: 10485
    m_c: 10000.0
    b_c: 177.82794100389228
    total_cost: 1.5006549282404325
    best_fixed_cost: 4.2776337447046195
  - scenario: train
    seed: 10486
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 1.146387360878819
    best_fixed_cost: 3.790014880962599
  - scenario: train
    seed: 10487
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.15838862691827
    best_fixed_cost: 1.3043308029719096
  - scenario: train
    seed: 10488
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02516758265167871
    best_fixed_cost: 0.02516758265167871
  - scenario: train
    seed: 10489
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.07354490400082424
    best_fixed_cost: 0.07700521253175138
  - scenario: train
    seed: 10490
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.13806111586379335
    best_fixed_cost: 0.1431722957875015
  - scenario: train
    seed: 10491
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 48.03249772677103
    best_fixed_cost: 57.86005990499884
  - scenario: train
    seed: 10492
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 11.801245155469111
    best_fixed_cost: 12.491501663560976
  - scenario: train
    seed: 10493
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.15806313062354396
    best_fixed_cost: 0.3471245631690524
  - scenario: train
    seed: 10494
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 1.0964460290815436
    best_fixed_cost: 1.2445521956540453
  - scenario: train
    seed: 10495
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 4.846035056807596
    best_fixed_cost: 4.873325419533049
  - scenario: train
    seed: 10496
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03411884327262633
    best_fixed_cost: 0.03411884327262633
  - scenario: train
    seed: 10497
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 28.165017875787875
    best_fixed_cost: 28.448239293853533
  - scenario: train
    seed: 10498
    m_c: 1.0
    b_c: 100000.0
    total_cost: 0.9957196286526799
    best_fixed_cost: 1.0074474452803766
  - scenario: train
    seed: 10499
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 17.921103625599454
    best_fixed_cost: 17.921103625599454
  open: true
- preference: 0.9
  oracle_const: 6.241782111632658
  best_fixed: 8.887710678407602
  ratio: 0.7022935756444976
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 100000.0
    b_c: 56234.13251903491
    total_cost: 0.020141647958192947
    best_fixed_cost: 0.025385604005886346
  - scenario: paper_fig7
    seed: 101
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.02726897163958586
    best_fixed_cost: 0.0345083574327814
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 562341.3251903491
    total_cost: 0.04423058051475384
    best_fixed_cost: 0.059202840620754336
  - scenario: paper_fig7
    seed: 103
    m_c: 100000.0
    b_c: 177827.94100389228
    total_cost: 0.036317242305834566
    best_fixed_cost: 0.0516837372697761
  - scenario: paper_fig11
    seed: 100
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.47723437933396406
    best_fixed_cost: 0.5399466781431677
  - scenario: paper_fig11
    seed: 101
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.4669568937333987
    best_fixed_cost: 0.46695758428913076
  - scenario: paper_fig11
    seed: 102
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.4720442817069841
    best_fixed_cost: 0.47205521361710895
  - scenario: paper_fig11
    seed: 103
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.4948263738228789
    best_fixed_cost: 0.5809415646903221
  - scenario: paper_fig12
    seed: 100
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 4.74605830827455
    best_fixed_cost: 4.746058308274557
  - scenario: paper_fig12
    seed: 101
    m_c: 1.0
    b_c: 100000.0
    total_cost: 4.707002697715459
    best_fixed_cost: 4.707002697715459
  - scenario: paper_fig12
    seed: 102
    m_c: 10.0
    b_c: 100000.0
    total_cost: 4.713912311025837
    best_fixed_cost: 4.713914134301749
  - scenario: paper_fig12
    seed: 103
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 4.7304980736194135
    best_fixed_cost: 4.776633663843443
  - scenario: paper_fig13
    seed: 100
    m_c: 1.0
    b_c: 100000.0
    total_cost: 0.5787273922004001
    best_fixed_cost: 0.5787273922004001
  - scenario: paper_fig13
    seed: 101
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.5788592779218604
    best_fixed_cost: 0.6318301297272965
  - scenario: paper_fig13
    seed: 102
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.578588147433523
    best_fixed_cost: 0.6388438839757553
  - scenario: paper_fig13
    seed: 103
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.5762041314149344
    best_fixed_cost: 0.5762042646029027
  - scenario: paper_fig14
    seed: 100
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.8696660295457017
    best_fixed_cost: 2.4967128159235124
  - scenario: paper_fig14
    seed: 101
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.7763314249567889
    best_fixed_cost: 1.2011458254330307
  - scenario: paper_fig14
    seed: 102
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.7786304086940411
    best_fixed_cost: 1.1419804078660714
  - scenario: paper_fig14
    seed: 103
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.9843530697218416
    best_fixed_cost: 2.8949424614669885
  - scenario: train
    seed: 10000
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.585677059620871
    best_fixed_cost: 4.808976772082141
  - scenario: train
    seed: 10001
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 6.429691128518073
    best_fixed_cost: 6.42969112851808
  - scenario: train
    seed: 10002
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.9790235814637915
    best_fixed_cost: 2.9564094359814703
  - scenario: train
    seed: 10003
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.9486039063837658
    best_fixed_cost: 1.3333541430402396
  - scenario: train
    seed: 10004
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.16392389383923767
    best_fixed_cost: 0.19510142087507454
  - scenario: train
    seed: 10005
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.006314017882455741
    best_fixed_cost: 0.007040465775826718
  - scenario: train
    seed: 10006
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 8.614899526451607
    best_fixed_cost: 13.709948325844614
  - scenario: train
    seed: 10007
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 10.459746737537863
    best_fixed_cost: 15.173020872202576
  - scenario: train
    seed: 10008
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.48983952059844
    best_fixed_cost: 3.5287222842671504
  - scenario: train
    seed: 10009
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.6904950969704182
    best_fixed_cost: 1.336324274300786
  - scenario: train
    seed: 10010
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 18.10023045927658
    best_fixed_cost: 18.392761109921935
  - scenario: train
    seed: 10011
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 20.687721605502617
    best_fixed_cost: 25.137580284871806
  - scenario: train
    seed: 10012
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 2.647969938583998
    best_fixed_cost: 4.505834540094778
  - scenario: train
    seed: 10013
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.009322642145806085
    best_fixed_cost: 0.029166938211060346
  - scenario: train
    seed: 10014
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0016725112364685219
    best_fixed_cost: 0.0016725112364685219
  - scenario: train
    seed: 10015
    m_c: 100.0
    b_c: 100000.0
    total_cost: 3.9775522924661475
    best_fixed_cost: 3.9780834116863493
  - scenario: train
    seed: 10016
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 0.028964403026461256
    best_fixed_cost: 0.02963847376410844
  - scenario: train
    seed: 10017
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 3.1610226290993877
    best_fixed_cost: 4.491041502235138
  - scenario: train
    seed: 10018
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.27698968819293457
    best_fixed_cost: 0.3614861415495817
  - scenario: train
    seed: 10019
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.02714963348519866
    best_fixed_cost: 0.03199577753964451
  - scenario: train
    seed: 10020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0031653708524963923
    best_fixed_cost: 0.0031653708524963923
  - scenario: train
    seed: 10021
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.008146674856458631
    best_fixed_cost: 0.008146674856458631
  - scenario: train
    seed: 10022
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.5694501620855802
    best_fixed_cost: 1.1940218376575467
  - scenario: train
    seed: 10023
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.3552386602432245
    best_fixed_cost: 4.009821682728865
  - scenario: train
    seed: 10024
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 4.241910822404629
    best_fixed_cost: 5.331821057675404
  - scenario: train
    seed: 10025
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.019883250182874738
    best_fixed_cost: 0.020634255899156066
  - scenario: train
    seed: 10026
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 0.7541515415009578
    best_fixed_cost: 0.9872440401041018
  - scenario: train
    seed: 10027
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.3569357148313732
    best_fixed_cost: 0.8028614455822826
  - scenario: train
    seed: 10028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003085163380147092
    best_fixed_cost: 0.003085163380147092
  - scenario: train
    seed: 10029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0016435388404376027
    best_fixed_cost: 0.0016435388404376027
  - scenario: train
    seed: 10030
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 6.400589994305967
    best_fixed_cost: 7.086242049743861
  - scenario: train
    seed: 10031
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005136311363333861
    best_fixed_cost: 0.005136311363333861
  - scenario: train
    seed: 10032
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.3235555334937044
    best_fixed_cost: 3.5251839058727086
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.002129576923809272
    best_fixed_cost: 0.002146691384504043
  - scenario: train
    seed: 10034
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.2856196135652167
    best_fixed_cost: 2.3378336803605553
  - scenario: train
    seed: 10035
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 7.352930334808805
    best_fixed_cost: 15.960458198713244
  - scenario: train
    seed: 10036
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 2.398183479413564
    best_fixed_cost: 2.446649748609594
  - scenario: train
    seed: 10037
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 31.13175596898835
    best_fixed_cost: 31.513065535890313
  - scenario: train
    seed: 10038
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.3841395017172675
    best_fixed_cost: 0.3841395680229496
  - scenario: train
    seed: 10039
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.016486071772901345
    best_fixed_cost: 0.04647556346943876
  - scenario: train
    seed: 10040
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 10.519692262814
    best_fixed_cost: 25.04339192399052
  - scenario: train
    seed: 10041
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.6270486612899018
    best_fixed_cost: 1.7961722512384393
  - scenario: train
    seed: 10042
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 4.824824482049392
    best_fixed_cost: 8.956015601970783
  - scenario: train
    seed: 10043
    m_c: 100000.0
    b_c: 1778279.410038923
    total_cost: 85.69709115233631
    best_fixed_cost: 139.9390868363887
  - scenario: train
    seed: 10044
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.4485240360233984
    best_fixed_cost: 1.5353900505297213
  - scenario: train
    seed: 10045
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 5.66020480924819
    best_fixed_cost: 14.602898213522394
  - scenario: train
    seed: 10046
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.7029542585728304
    best_fixed_cost: 0.8653160891843583
  - scenario: train
    seed: 10047
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.9126079770989672
    best_fixed_cost: 2.441142673830281
  - scenario: train
    seed: 10048
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 3.3881704298897204
    best_fixed_cost: 3.407662939009502
  - scenario: train
    seed: 10049
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.4006677157603178
    best_fixed_cost: 0.45293236006129606
  - scenario: train
    seed: 10050
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 32.839819608169016
    best_fixed_cost: 37.423460208120424
  - scenario: train
    seed: 10051
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.04869207424171254
    best_fixed_cost: 0.05133169142398164
  - scenario: train
    seed: 10052
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.453196810855708
    best_fixed_cost: 0.7261882888365786
  - scenario: train
    seed: 10053
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 4.938813667350291
    best_fixed_cost: 16.149779861220587
  - scenario: train
    seed: 10054
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 2.0010153576320193
    best_fixed_cost: 2.3210372679887574
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.011646457371638148
    best_fixed_cost: 0.27977952844389375
  - scenario: train
    seed: 10056
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.21473458722378708
    best_fixed_cost: 0.22333159162996646
  - scenario: train
    seed: 10057
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.7542443077178431
    best_fixed_cost: 0.7542443131106189
  - scenario: train
    seed: 10058
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.0811018705220252
    best_fixed_cost: 1.158161055697236
  - scenario: train
    seed: 10059
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.677909750122688
    best_fixed_cost: 0.8158180230902999
  - scenario: train
    seed: 10060
    m_c: 31622.776601683792
    b_c: 3162.2776601683795
    total_cost: 0.04834040541268187
    best_fixed_cost: 0.10350680966624984
  - scenario: train
    seed: 10061
    m_c: 31622.776601683792
    b_c: 1778.2794100389228
    total_cost: 0.9961664005625933
    best_fixed_cost: 1.2734674815790674
  - scenario: train
    seed: 10062
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 7.0459753532488865
    best_fixed_cost: 7.374169617599177
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.018701862162356274
    best_fixed_cost: 0.04983886004219098
  - scenario: train
    seed: 10064
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.2556426145406696
    best_fixed_cost: 0.5494018170936728
  - scenario: train
    seed: 10065
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.013684538673447372
    best_fixed_cost: 0.013684538673447372
  - scenario: train
    seed: 10066
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 10.088066913245624
    best_fixed_cost: 10.537572519197196
  - scenario: train
    seed: 10067
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 4.848887867162803
    best_fixed_cost: 8.417483641757096
  - scenario: train
    seed: 10068
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.36513192395580374
    best_fixed_cost: 0.3651668842149084
  - scenario: train
    seed: 10069
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 61.23050545816898
    best_fixed_cost: 100.9771494595733
  - scenario: train
    seed: 10070
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.002276366900326664
    best_fixed_cost: 0.002276366900326664
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 0.17072057362464518
    best_fixed_cost: 0.38328378215601966
  - scenario: train
    seed: 10072
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.501650468835459
    best_fixed_cost: 0.8308709007089905
  - scenario: train
    seed: 10073
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 62.98041060401795
    best_fixed_cost: 85.62697722906613
  - scenario: train
    seed: 10074
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.5816039335331669
    best_fixed_cost: 0.7432172281106731
  - scenario: train
    seed: 10075
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.01752788929962852
    best_fixed_cost: 0.017905256958347236
  - scenario: train
    seed: 10076
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.0671759804408676
    best_fixed_cost: 1.0859178496579893
  - scenario: train
    seed: 10077
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 52.88153666497582
    best_fixed_cost: 55.28028183357934
  - scenario: train
    seed: 10078
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 27.49690417406299
    best_fixed_cost: 28.751657534115665
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.002280736653938191
    best_fixed_cost: 0.0022913241262335435
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.008017172260668374
    best_fixed_cost: 0.009219608778468644
  - scenario: train
    seed: 10081
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 5.139617424315595
    best_fixed_cost: 6.399423084214515
  - scenario: train
    seed: 10082
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 10.457562395775053
    best_fixed_cost: 11.110018896051205
  - scenario: train
    seed: 10083
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.3496951872479688
    best_fixed_cost: 2.1653020888576746
  - scenario: train
    seed: 10084
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.001714089755070445
    best_fixed_cost: 0.001714089755070445
  - scenario: train
    seed: 10085
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.00727593480852918
    best_fixed_cost: 0.016574773569509135
  - scenario: train
    seed: 10086
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 1.503248576477249
    best_fixed_cost: 2.158373185455898
  - scenario: train
    seed: 10087
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00931914264585598
    best_fixed_cost: 0.00931914264585598
  - scenario: train
    seed: 10088
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.9039152355450644
    best_fixed_cost: 3.903915248488666
  - scenario: train
    seed: 10089
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.01778596081467229
    best_fixed_cost: 0.049036742441199176
  - scenario: train
    seed: 10090
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 1.4326087660942393
    best_fixed_cost: 2.4371756095354855
  - scenario: train
    seed: 10091
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.02554659638603173
    best_fixed_cost: 0.03906254796511216
  - scenario: train
    seed: 10092
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.348344479672424
    best_fixed_cost: 1.0892991600582178
  - scenario: train
    seed: 10093
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 22.213422757512195
    best_fixed_cost: 23.147269884201883
  - scenario: train
    seed: 10094
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.022578793168624857
    best_fixed_cost: 0.09133631890302739
  - scenario: train
    seed: 10095
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 19.045284447884104
    best_fixed_cost: 22.56289722464239
  - scenario: train
    seed: 10096
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 4.284927572608424
    best_fixed_cost: 5.569677614460039
  - scenario: train
    seed: 10097
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.1655184809378165
    best_fixed_cost: 1.3497120928649182
  - scenario: train
    seed: 10098
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 3.4489778820846952
    best_fixed_cost: 3.561271446244933
  - scenario: train
    seed: 10099
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.344874119083022
    best_fixed_cost: 4.3457606974318885
  - scenario: train
    seed: 10100
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 74.59319003613331
    best_fixed_cost: 130.56206889432667
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.009019368570084623
    best_fixed_cost: 0.030023455889817637
  - scenario: train
    seed: 10102
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.7719185500125965
    best_fixed_cost: 2.6020279316679007
  - scenario: train
    seed: 10103
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.2678370204011304
    best_fixed_cost: 1.2796096133823982
  - scenario: train
    seed: 10104
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 7.661698127799841
    best_fixed_cost: 7.990296858464965
  - scenario: train
    seed: 10105
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.023543919821314107
    best_fixed_cost: 0.023543919821314107
  - scenario: train
    seed: 10106
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 2.3121169516938003
    best_fixed_cost: 3.6549326870087473
  - scenario: train
    seed: 10107
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 31.142286654670038
    best_fixed_cost: 36.8031784511107
  - scenario: train
    seed: 10108
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 1.8158382542860938
    best_fixed_cost: 3.62576527116138
  - scenario: train
    seed: 10109
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 3.002802202821238
    best_fixed_cost: 5.023903476457242
  - scenario: train
    seed: 10110
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.006246471466764899
    best_fixed_cost: 0.006246471466764899
  - scenario: train
    seed: 10111
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.025302641552035928
    best_fixed_cost: 0.025788218709796088
  - scenario: train
    seed: 10112
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 56.899851032924715
    best_fixed_cost: 90.75556916367746
  - scenario: train
    seed: 10113
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 9.572503942858143
    best_fixed_cost: 12.46592798689989
  - scenario: train
    seed: 10114
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004220421317397365
    best_fixed_cost: 0.004220421317397365
  - scenario: train
    seed: 10115
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 18.386971179275164
    best_fixed_cost: 22.77066039996224
  - scenario: train
    seed: 10116
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 1.7432759806240596
    best_fixed_cost: 5.667455408126395
  - scenario: train
    seed: 10117
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.9894913157920813
    best_fixed_cost: 1.726494563216652
  - scenario: train
    seed: 10118
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 5.932487011762843
    best_fixed_cost: 6.153888465098494
  - scenario: train
    seed: 10119
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.761758629960082
    best_fixed_cost: 4.078801233986731
  - scenario: train
    seed: 10120
    m_c: 1.0
    b_c: 100000.0
    total_cost: 0.6546518874526238
    best_fixed_cost: 0.6546518874526238
  - scenario: train
    seed: 10121
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.24225233721173087
    best_fixed_cost: 0.3729348128035611
  - scenario: train
    seed: 10122
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 7.397714625249114
    best_fixed_cost: 8.212298239159743
  - scenario: train
    seed: 10123
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.25286088187473876
    best_fixed_cost: 0.27883273503678313
  - scenario: train
    seed: 10124
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 24.120110393865414
    best_fixed_cost: 29.656048361240458
  - scenario: train
    seed: 10125
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.052230421393349664
    best_fixed_cost: 0.06464529081570293
  - scenario: train
    seed: 10126
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.3995596117342915
    best_fixed_cost: 0.5052001723342345
  - scenario: train
    seed: 10127
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.025653349331505638
    best_fixed_cost: 0.03462691373117046
  - scenario: train
    seed: 10128
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 30.19686210482953
    best_fixed_cost: 34.74325391304633
  - scenario: train
    seed: 10129
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 2.176725442601674
    best_fixed_cost: 2.1827397969410693
  - scenario: train
    seed: 10130
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.639572110734457
    best_fixed_cost: 2.6399560210425217
  - scenario: train
    seed: 10131
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 0.25628058972865564
    best_fixed_cost: 0.3636307890348777
  - scenario: train
    seed: 10132
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.020225404815690972
    best_fixed_cost: 0.02322680905352556
  - scenario: train
    seed: 10133
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 2.5023902980566137
    best_fixed_cost: 5.539205343716155
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.0038113587014181756
    best_fixed_cost: 0.0038127346752940415
  - scenario: train
    seed: 10135
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 11.427321158779234
    best_fixed_cost: 12.850960609198454
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.010355259991278416
    best_fixed_cost: 0.07655601132035406
  - scenario: train
    seed: 10137
    m_c: 10000.0
    b_c: 562.341325190349
    total_cost: 0.17888437631396664
    best_fixed_cost: 1.3379759092407009
  - scenario: train
    seed: 10138
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 0.03313217521501699
    best_fixed_cost: 0.11450578568017068
  - scenario: train
    seed: 10139
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.26576459917860723
    best_fixed_cost: 0.26584537762752947
  - scenario: train
    seed: 10140
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 3.870413166765826
    best_fixed_cost: 4.147732404612832
  - scenario: train
    seed: 10141
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 2.1840274119729837
    best_fixed_cost: 4.594002972590012
  - scenario: train
    seed: 10142
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 17.84395214121114
    best_fixed_cost: 25.26030740332353
  - scenario: train
    seed: 10143
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.1126225643289313
    best_fixed_cost: 1.002443278854588
  - scenario: train
    seed: 10144
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003242997297538431
    best_fixed_cost: 0.003242997297538431
  - scenario: train
    seed: 10145
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 5.814777958232479
    best_fixed_cost: 6.0596887080018185
  - scenario: train
    seed: 10146
    m_c: 100.0
    b_c: 100000.0
    total_cost: 8.841008062808417
    best_fixed_cost: 8.841433572316266
  - scenario: train
    seed: 10147
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 12.465314178624853
    best_fixed_cost: 12.496799782050445
  - scenario: train
    seed: 10148
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 4.405093622638211
    best_fixed_cost: 6.719196975008519
  - scenario: train
    seed: 10149
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 6.178225646840998
    best_fixed_cost: 8.9934996939714
  - scenario: train
    seed: 10150
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.7201601743211348
    best_fixed_cost: 1.7511251370138974
  - scenario: train
    seed: 10151
    m_c: 316.22776601683796
    b_c: 100.0
    total_cost: 0.08260272872871219
    best_fixed_cost: 0.13934034845020962
  - scenario: train
    seed: 10152
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005423297124874142
    best_fixed_cost: 0.005423297124874142
  - scenario: train
    seed: 10153
    m_c: 10.0
    b_c: 100000.0
    total_cost: 5.2761448109124505
    best_fixed_cost: 5.276145318034201
  - scenario: train
    seed: 10154
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 7.170036486468394
    best_fixed_cost: 14.561314935123164
  - scenario: train
    seed: 10155
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 9.052082872206382
    best_fixed_cost: 13.275482741094809
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.0025175461785965523
    best_fixed_cost: 0.002693852812357488
  - scenario: train
    seed: 10157
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 3.8256563026128054
    best_fixed_cost: 3.8508983614901036
  - scenario: train
    seed: 10158
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.943424398478511
    best_fixed_cost: 3.0590471577599905
  - scenario: train
    seed: 10159
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003571197287670852
    best_fixed_cost: 0.003571197287670852
  - scenario: train
    seed: 10160
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.2802172000668264
    best_fixed_cost: 1.2802184108488839
  - scenario: train
    seed: 10161
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 77.67229467418508
    best_fixed_cost: 144.52860470111702
  - scenario: train
    seed: 10162
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.8155609426895372
    best_fixed_cost: 1.9418018471191532
  - scenario: train
    seed: 10163
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 7.677839711131451
    best_fixed_cost: 10.749149195279783
  - scenario: train
    seed: 10164
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.01076721490622216
    best_fixed_cost: 0.10042908988409383
  - scenario: train
    seed: 10165
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.028889026725373204
    best_fixed_cost: 0.10400601824500214
  - scenario: train
    seed: 10166
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 13.86803752077805
    best_fixed_cost: 14.07121194759747
  - scenario: train
    seed: 10167
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.1276096960298887
    best_fixed_cost: 1.1276455444399947
  - scenario: train
    seed: 10168
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.8396126102865815
    best_fixed_cost: 1.6769876519788192
  - scenario: train
    seed: 10169
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 6.689647889270074
    best_fixed_cost: 8.102843612281593
  - scenario: train
    seed: 10170
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.000724118646076
    best_fixed_cost: 3.119459354506437
  - scenario: train
    seed: 10171
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.007391865760791093
    best_fixed_cost: 0.011657763206372749
  - scenario: train
    seed: 10172
    m_c: 1.0
    b_c: 100000.0
    total_cost: 5.492907804142651
    best_fixed_cost: 5.492907804142651
  - scenario: train
    seed: 10173
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 8.216854716042475
    best_fixed_cost: 8.216854716042478
  - scenario: train
    seed: 10174
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 3.689842363659416
    best_fixed_cost: 3.6970665801522995
  - scenario: train
    seed: 10175
    m_c: 1.0
    b_c: 100000.0
    total_cost: 10.988772765994828
    best_fixed_cost: 10.988772765994828
  - scenario: train
    seed: 10176
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.08269259232715685
    best_fixed_cost: 0.08799603481910054
  - scenario: train
    seed: 10177
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0029680765536453007
    best_fixed_cost: 0.0029680765536453007
  - scenario: train
    seed: 10178
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 4.7612463943388965
    best_fixed_cost: 5.827809590303353
  - scenario: train
    seed: 10179
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 68.2438660947578
    best_fixed_cost: 99.39266848070632
  - scenario: train
    seed: 10180
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 4.09892281846273
    best_fixed_cost: 4.888816620127791
  - scenario: train
    seed: 10181
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003595033942557705
    best_fixed_cost: 0.003595033942557705
  - scenario: train
    seed: 10182
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 57.2929967221831
    best_fixed_cost: 145.07859474982644
  - scenario: train
    seed: 10183
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.09826952816820522
    best_fixed_cost: 2.6435761598299514
  - scenario: train
    seed: 10184
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.059387849263838687
    best_fixed_cost: 0.1123141361555031
  - scenario: train
    seed: 10185
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.008232384308979393
    best_fixed_cost: 0.009934812175961582
  - scenario: train
    seed: 10186
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02737523325280587
    best_fixed_cost: 0.02737523325280587
  - scenario: train
    seed: 10187
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 14.325810002814803
    best_fixed_cost: 14.764197544600822
  - scenario: train
    seed: 10188
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.4248887097335656
    best_fixed_cost: 0.6310835264215024
  - scenario: train
    seed: 10189
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.298461912406109
    best_fixed_cost: 7.627082870714707
  - scenario: train
    seed: 10190
    m_c: 10.0
    b_c: 100000.0
    total_cost: 27.031019194305863
    best_fixed_cost: 27.03102248240015
  - scenario: train
    seed: 10191
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.403093473242966
    best_fixed_cost: 4.224226898380206
  - scenario: train
    seed: 10192
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.7355922183663908
    best_fixed_cost: 0.7392143306326951
  - scenario: train
    seed: 10193
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.3528335214672291
    best_fixed_cost: 1.5349354632335441
  - scenario: train
    seed: 10194
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.7240553541863856
    best_fixed_cost: 0.7708301807576949
  - scenario: train
    seed: 10195
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 0.07136205641791171
    best_fixed_cost: 0.07210603126031087
  - scenario: train
    seed: 10196
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.04033116573552138
    best_fixed_cost: 0.043384827363187786
  - scenario: train
    seed: 10197
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.3616370803826498
    best_fixed_cost: 0.3773769269604392
  - scenario: train
    seed: 10198
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005626251352891672
    best_fixed_cost: 0.005626251352891672
  - scenario: train
    seed: 10199
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 6.143073748715429
    best_fixed_cost: 6.265283642753719
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.028379825780264267
    best_fixed_cost: 0.02918904809714685
  - scenario: train
    seed: 10201
    m_c: 3162.2776601683795
    b_c: 1778.2794100389228
    total_cost: 0.9362187599687626
    best_fixed_cost: 1.1704063282905142
  - scenario: train
    seed: 10202
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.659382471763293
    best_fixed_cost: 3.45456798200786
  - scenario: train
    seed: 10203
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.021403925923722575
    best_fixed_cost: 0.021403925923722575
  - scenario: train
    seed: 10204
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.9464712649873931
    best_fixed_cost: 0.955426362976761
  - scenario: train
    seed: 10205
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 4.255146410859724
    best_fixed_cost: 10.66174375049384
  - scenario: train
    seed: 10206
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 6.453747744930296
    best_fixed_cost: 8.991677022632562
  - scenario: train
    seed: 10207
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 16.618151268609672
    best_fixed_cost: 17.24648386832483
  - scenario: train
    seed: 10208
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 2.944561724552631
    best_fixed_cost: 3.756791210781376
  - scenario: train
    seed: 10209
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 8.047235359503034
    best_fixed_cost: 8.296831671854173
  - scenario: train
    seed: 10210
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 74.12149185980384
    best_fixed_cost: 115.50704244045451
  - scenario: train
    seed: 10211
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 2.2314648134586412
    best_fixed_cost: 2.3156959823583447
  - scenario: train
    seed: 10212
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 24.55717769719761
    best_fixed_cost: 26.218550846345057
  - scenario: train
    seed: 10213
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 0.7028292120140754
    best_fixed_cost: 1.1301087303718387
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.08790841724757287
    best_fixed_cost: 0.0992187910326085
  - scenario: train
    seed: 10215
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.18118700974511115
    best_fixed_cost: 0.18935359540713737
  - scenario: train
    seed: 10216
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 5.903559476697422
    best_fixed_cost: 20.62568829533239
  - scenario: train
    seed: 10217
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.15191968500510794
    best_fixed_cost: 0.15894907538900535
  - scenario: train
    seed: 10218
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.4668702447963759
    best_fixed_cost: 0.4919126912962183
  - scenario: train
    seed: 10219
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.7788676008095584
    best_fixed_cost: 0.9638819278482186
  - scenario: train
    seed: 10220
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.5027270056138704
    best_fixed_cost: 3.995336428221534
  - scenario: train
    seed: 10221
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.5346035331972188
    best_fixed_cost: 5.809149621186547
  - scenario: train
    seed: 10222
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 1.9698170371071868
    best_fixed_cost: 2.3821358576713445
  - scenario: train
    seed: 10223
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0020020355166496823
    best_fixed_cost: 0.0020020355166496823
  - scenario: train
    seed: 10224
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.8947319568895763
    best_fixed_cost: 1.706315592284236
  - scenario: train
    seed: 10225
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 27.795439378437216
    best_fixed_cost: 34.76012893884512
  - scenario: train
    seed: 10226
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003902739324380621
    best_fixed_cost: 0.003902739324380621
  - scenario: train
    seed: 10227
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 2.8712437461554203
    best_fixed_cost: 4.18337653058863
  - scenario: train
    seed: 10228
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 34.42968845770043
    best_fixed_cost: 39.81671433176308
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.02254534238199556
    best_fixed_cost: 0.3077014764226645
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.0043246262326717385
    best_fixed_cost: 0.21359645462861576
  - scenario: train
    seed: 10231
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.7988965239099545
    best_fixed_cost: 0.7989068861317314
  - scenario: train
    seed: 10232
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 21.594626474397064
    best_fixed_cost: 23.087858639477776
  - scenario: train
    seed: 10233
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 2.6343475827979814
    best_fixed_cost: 20.794706769727032
  - scenario: train
    seed: 10234
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 0.9719068270004529
    best_fixed_cost: 1.3955181552863842
  - scenario: train
    seed: 10235
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 5.41360063795373
    best_fixed_cost: 5.577992466283469
  - scenario: train
    seed: 10236
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 18.33298549209812
    best_fixed_cost: 28.138434538626335
  - scenario: train
    seed: 10237
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 12.08649680619144
    best_fixed_cost: 13.430461332989712
  - scenario: train
    seed: 10238
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.009116232051802925
    best_fixed_cost: 0.01092165660744331
  - scenario: train
    seed: 10239
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.30499220009486544
    best_fixed_cost: 1.504300462078542
  - scenario: train
    seed: 10240
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.15559919666422115
    best_fixed_cost: 0.17357396657270224
  - scenario: train
    seed: 10241
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 1.809364803224184
    best_fixed_cost: 3.0655894620830653
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.0029832441915069435
    best_fixed_cost: 0.003376754494107665
  - scenario: train
    seed: 10243
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.02088295742608832
    best_fixed_cost: 1.6633828069098002
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.003289672755022447
    best_fixed_cost: 0.003305351763198925
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.005304595510446752
    best_fixed_cost: 0.005775648143950731
  - scenario: train
    seed: 10246
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 0.7005779137552334
    best_fixed_cost: 1.1460519144400172
  - scenario: train
    seed: 10247
    m_c: 10000.0
    b_c: 316.22776601683796
    total_cost: 0.7463265801201971
    best_fixed_cost: 1.7199397362574362
  - scenario: train
    seed: 10248
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.1523552403847964
    best_fixed_cost: 0.15239190319562573
  - scenario: train
    seed: 10249
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003921240965793906
    best_fixed_cost: 0.003921240965793906
  - scenario: train
    seed: 10250
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.9541498895873595
    best_fixed_cost: 2.0737125417705844
  - scenario: train
    seed: 10251
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.6663904057985075
    best_fixed_cost: 2.385183724427016
  - scenario: train
    seed: 10252
    m_c: 10000.0
    b_c: 1000.0
    total_cost: 0.15956232195562717
    best_fixed_cost: 0.654031844611858
  - scenario: train
    seed: 10253
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.2536080126539753
    best_fixed_cost: 1.3282583185834904
  - scenario: train
    seed: 10254
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 3.152631627912365
    best_fixed_cost: 3.9841864138264524
  - scenario: train
    seed: 10255
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.013608520287669972
    best_fixed_cost: 0.013608520287669972
  - scenario: train
    seed: 10256
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 10.793581312844251
    best_fixed_cost: 10.794939058440809
  - scenario: train
    seed: 10257
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 7.524687592336743
    best_fixed_cost: 7.744208185277999
  - scenario: train
    seed: 10258
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.7387562534114028
    best_fixed_cost: 0.7483443108611623
  - scenario: train
    seed: 10259
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 4.2953909734003615
    best_fixed_cost: 8.438991225726197
  - scenario: train
    seed: 10260
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 36.91692976954128
    best_fixed_cost: 42.08889578465405
  - scenario: train
    seed: 10261
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.2434524001904426
    best_fixed_cost: 1.2482156002169646
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.16704657300062115
    best_fixed_cost: 0.1671756906262761
  - scenario: train
    seed: 10263
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.001743922186605478
    best_fixed_cost: 0.001743922186605478
  - scenario: train
    seed: 10264
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 5.45669907162978
    best_fixed_cost: 6.462101895172866
  - scenario: train
    seed: 10265
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.0025465287892258285
    best_fixed_cost: 0.0025673171208465003
  - scenario: train
    seed: 10266
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 1.885768807564174
    best_fixed_cost: 2.491988487061703
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.019301811080574462
    best_fixed_cost: 0.01936744971947385
  - scenario: train
    seed: 10268
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 29.7123075924342
    best_fixed_cost: 34.83772138600225
  - scenario: train
    seed: 10269
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 23.604256048781348
    best_fixed_cost: 28.541714998590056
  - scenario: train
    seed: 10270
    m_c: 100000.0
    b_c: 562341.3251903491
    total_cost: 0.2775916474117328
    best_fixed_cost: 0.9673048267584922
  - scenario: train
    seed: 10271
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 46.52498557904312
    best_fixed_cost: 56.98535580912717
  - scenario: train
    seed: 10272
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 2.582241356705099
    best_fixed_cost: 3.1727358555566783
  - scenario: train
    seed: 10273
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 4.425880670695885
    best_fixed_cost: 4.667382723020627
  - scenario: train
    seed: 10274
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.001636176747155529
    best_fixed_cost: 0.0017550885438089275
  - scenario: train
    seed: 10275
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.0032374430473399744
    best_fixed_cost: 0.005529134436821888
  - scenario: train
    seed: 10276
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 14.583588943123875
    best_fixed_cost: 16.222786707795404
  - scenario: train
    seed: 10277
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.8967849311014489
    best_fixed_cost: 2.0152393807462228
  - scenario: train
    seed: 10278
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.006967928540199042
    best_fixed_cost: 0.006967928540199042
  - scenario: train
    seed: 10279
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.7977450065757288
    best_fixed_cost: 1.293190016761249
  - scenario: train
    seed: 10280
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 4.790914819422853
    best_fixed_cost: 7.7590130151935615
  - scenario: train
    seed: 10281
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.8224873183894488
    best_fixed_cost: 4.185987966626282
  - scenario: train
    seed: 10282
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.03582273184251269
    best_fixed_cost: 0.05644554253480042
  - scenario: train
    seed: 10283
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.007972275601308854
    best_fixed_cost: 0.007972275601308854
  - scenario: train
    seed: 10284
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.0457501764541856
    best_fixed_cost: 0.06983409144816587
  - scenario: train
    seed: 10285
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.17037692648827465
    best_fixed_cost: 0.17089897684583435
  - scenario: train
    seed: 10286
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.7404213937774321
    best_fixed_cost: 0.8608904911764835
  - scenario: train
    seed: 10287
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.5706850637296907
    best_fixed_cost: 1.570687998074625
  - scenario: train
    seed: 10288
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.005837107535400395
    best_fixed_cost: 0.005973134269846264
  - scenario: train
    seed: 10289
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0027483068969402094
    best_fixed_cost: 0.0027483068969402094
  - scenario: train
    seed: 10290
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.022149256943381736
    best_fixed_cost: 0.022149256943381736
  - scenario: train
    seed: 10291
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 4.374703221930356
    best_fixed_cost: 6.523590408630622
  - scenario: train
    seed: 10292
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.49079750749711193
    best_fixed_cost: 0.5855709825903247
  - scenario: train
    seed: 10293
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 4.009115427129659
    best_fixed_cost: 4.031829277095383
  - scenario: train
    seed: 10294
    m_c: 100.0
    b_c: 10000.0
    total_cost: 5.7099808362144024
    best_fixed_cost: 10.542179434526783
  - scenario: train
    seed: 10295
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 73.86136753251195
    best_fixed_cost: 74.51122981930332
  - scenario: train
    seed: 10296
    m_c: 1.0
    b_c: 100000.0
    total_cost: 0.013361117267190817
    best_fixed_cost: 0.013361117267190817
  - scenario: train
    seed: 10297
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.225790920071593
    best_fixed_cost: 2.9253378422959146
  - scenario: train
    seed: 10298
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.152831485703224
    best_fixed_cost: 7.47145221842271
  - scenario: train
    seed: 10299
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 1.9065793173490562
    best_fixed_cost: 2.096316841459877
  - scenario: train
    seed: 10300
    m_c: 100.0
    b_c: 10000.0
    total_cost: 5.1054087672551445
    best_fixed_cost: 5.957719204820243
  - scenario: train
    seed: 10301
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 4.350524335356404
    best_fixed_cost: 11.53461144082286
  - scenario: train
    seed: 10302
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 31.213656245008742
    best_fixed_cost: 42.26225970276546
  - scenario: train
    seed: 10303
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 7.074049891086634
    best_fixed_cost: 9.130314675217438
  - scenario: train
    seed: 10304
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.9297350950228263
    best_fixed_cost: 0.933066187404008
  - scenario: train
    seed: 10305
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.12900427016462307
    best_fixed_cost: 0.42473093448588956
  - scenario: train
    seed: 10306
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.8352920236861027
    best_fixed_cost: 1.205926744425722
  - scenario: train
    seed: 10307
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.04801420516985852
    best_fixed_cost: 0.05204609591957527
  - scenario: train
    seed: 10308
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.007830595398823453
    best_fixed_cost: 0.008262538056064743
  - scenario: train
    seed: 10309
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 2.800077440768935
    best_fixed_cost: 3.667001071022586
  - scenario: train
    seed: 10310
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 4.026140975562547
    best_fixed_cost: 6.832421289665057
  - scenario: train
    seed: 10311
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.001880612544568707
    best_fixed_cost: 0.001880612544568707
  - scenario: train
    seed: 10312
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.020281393101440448
    best_fixed_cost: 0.0853515768344489
  - scenario: train
    seed: 10313
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02374299038392536
    best_fixed_cost: 0.02374299038392536
  - scenario: train
    seed: 10314
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.7388317189799981
    best_fixed_cost: 1.4683166658752729
  - scenario: train
    seed: 10315
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 6.610835719342357
    best_fixed_cost: 6.964401243967908
  - scenario: train
    seed: 10316
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 5.31292341583014
    best_fixed_cost: 10.152383092140337
  - scenario: train
    seed: 10317
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.23897835411788915
    best_fixed_cost: 0.23897835411788976
  - scenario: train
    seed: 10318
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.7154299386929641
    best_fixed_cost: 1.7788500073709628
  - scenario: train
    seed: 10319
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 6.359328210632454
    best_fixed_cost: 10.741934309670057
  - scenario: train
    seed: 10320
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 4.959361466834246
    best_fixed_cost: 30.08442552651912
  - scenario: train
    seed: 10321
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 77.8580374851209
    best_fixed_cost: 284.70544794167097
  - scenario: train
    seed: 10322
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 53.94901274201662
    best_fixed_cost: 56.40929178526428
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.03553389430760767
    best_fixed_cost: 0.051604416744763494
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.0116183554473358
    best_fixed_cost: 0.19394242555798583
  - scenario: train
    seed: 10325
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.007347267242948023
    best_fixed_cost: 0.007347267242948023
  - scenario: train
    seed: 10326
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 4.698341942526857
    best_fixed_cost: 4.7969233932559066
  - scenario: train
    seed: 10327
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 17.913835461751482
    best_fixed_cost: 19.68563043170786
  - scenario: train
    seed: 10328
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 6.692274729287991
    best_fixed_cost: 6.923690579493254
  - scenario: train
    seed: 10329
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.1671977628700005
    best_fixed_cost: 1.1672005268563272
  - scenario: train
    seed: 10330
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 23.719928294671163
    best_fixed_cost: 27.27407854970891
  - scenario: train
    seed: 10331
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.019653317436792626
    best_fixed_cost: 0.02051212069343785
  - scenario: train
    seed: 10332
    m_c: 1.0
    b_c: 10000.0
    total_cost: 0.013744199300591509
    best_fixed_cost: 0.01566794149582959
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.017742419896747432
    best_fixed_cost: 0.01779433410361747
  - scenario: train
    seed: 10334
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.4826990527300756
    best_fixed_cost: 3.579674728931055
  - scenario: train
    seed: 10335
    m_c: 10.0
    b_c: 100000.0
    total_cost: 35.12454523861226
    best_fixed_cost: 35.124545311024654
  - scenario: train
    seed: 10336
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 7.6357449398860755
    best_fixed_cost: 19.531828844805403
  - scenario: train
    seed: 10337
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 11.1909369388774
    best_fixed_cost: 17.963959520630873
  - scenario: train
    seed: 10338
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.3021639563790476
    best_fixed_cost: 0.30997719190402423
  - scenario: train
    seed: 10339
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.44862010466788704
    best_fixed_cost: 0.5598108877561498
  - scenario: train
    seed: 10340
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 44.15543977139119
    best_fixed_cost: 50.811159573412105
  - scenario: train
    seed: 10341
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 1.0545209864462333
    best_fixed_cost: 1.0625136067141017
  - scenario: train
    seed: 10342
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.0031673298472616757
    best_fixed_cost: 0.003534589702470509
  - scenario: train
    seed: 10343
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 2.3834437324784403
    best_fixed_cost: 4.100804555927219
  - scenario: train
    seed: 10344
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.9779359832672179
    best_fixed_cost: 0.9779695248425815
  - scenario: train
    seed: 10345
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 3.6385079924643686
    best_fixed_cost: 3.686763914539882
  - scenario: train
    seed: 10346
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 34.26070792946449
    best_fixed_cost: 40.62512973303541
  - scenario: train
    seed: 10347
    m_c: 10.0
    b_c: 100000.0
    total_cost: 13.285710949059986
    best_fixed_cost: 13.285711083745785
  - scenario: train
    seed: 10348
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 5.761621154862937
    best_fixed_cost: 5.777614453362107
  - scenario: train
    seed: 10349
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.08154686372199667
    best_fixed_cost: 0.232289120564331
  - scenario: train
    seed: 10350
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 15.186669264257528
    best_fixed_cost: 17.68938579482747
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.0034491382849622942
    best_fixed_cost: 0.003504409501729503
  - scenario: train
    seed: 10352
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012362469437749614
    best_fixed_cost: 0.012362469437749614
  - scenario: train
    seed: 10353
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.024848640036550556
    best_fixed_cost: 0.029767308459720383
  - scenario: train
    seed: 10354
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 4.559365547984188
    best_fixed_cost: 4.697125244928708
  - scenario: train
    seed: 10355
    m_c: 1.0
    b_c: 100000.0
    total_cost: 2.1384752395664868
    best_fixed_cost: 2.1384752395664868
  - scenario: train
    seed: 10356
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.8355403607331479
    best_fixed_cost: 0.8355403607331482
  - scenario: train
    seed: 10357
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 5.458427147053947
    best_fixed_cost: 7.481030472348422
  - scenario: train
    seed: 10358
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.9753891521213336
    best_fixed_cost: 4.317391699002304
  - scenario: train
    seed: 10359
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.9598127699944647
    best_fixed_cost: 0.9889425493589094
  - scenario: train
    seed: 10360
    m_c: 1.0
    b_c: 100000.0
    total_cost: 0.6022429235318776
    best_fixed_cost: 0.6022429235318776
  - scenario: train
    seed: 10361
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 6.057460684201228
    best_fixed_cost: 17.77138976881588
  - scenario: train
    seed: 10362
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 4.201490710903782
    best_fixed_cost: 4.55587825987736
  - scenario: train
    seed: 10363
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.9827542705560118
    best_fixed_cost: 0.9827930243688785
  - scenario: train
    seed: 10364
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.09811695821244615
    best_fixed_cost: 0.10797850312616522
  - scenario: train
    seed: 10365
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.4748532942576298
    best_fixed_cost: 0.8105524857323918
  - scenario: train
    seed: 10366
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.001659387473108173
    best_fixed_cost: 0.001659387473108173
  - scenario: train
    seed: 10367
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.3790486472898737
    best_fixed_cost: 0.41939032660261577
  - scenario: train
    seed: 10368
    m_c: 1.0
    b_c: 100000.0
    total_cost: 3.0372143811590977
    best_fixed_cost: 3.0372143811590977
  - scenario: train
    seed: 10369
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 3.820625919559661
    best_fixed_cost: 3.840831532706246
  - scenario: train
    seed: 10370
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.8882255009517777
    best_fixed_cost: 5.167392011388344
  - scenario: train
    seed: 10371
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 1.364202921042772
    best_fixed_cost: 1.448652094425334
  - scenario: train
    seed: 10372
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.1802600331778523
    best_fixed_cost: 1.6779431115046806
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.014753041081288247
    best_fixed_cost: 0.017870247003235473
  - scenario: train
    seed: 10374
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 61.324142594708675
    best_fixed_cost: 65.39534482743262
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.00745776640516188
    best_fixed_cost: 0.016357379420192407
  - scenario: train
    seed: 10376
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 0.006508506619484736
    best_fixed_cost: 0.006698907910041439
  - scenario: train
    seed: 10377
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 2.0242635583635766
    best_fixed_cost: 5.535028360547438
  - scenario: train
    seed: 10378
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.041816681668159515
    best_fixed_cost: 0.041816681668159515
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.007692186507660744
    best_fixed_cost: 0.007766128390675811
  - scenario: train
    seed: 10380
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 1.9886563922669382
    best_fixed_cost: 2.804852872624256
  - scenario: train
    seed: 10381
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.0668197229123655
    best_fixed_cost: 2.1211941302653177
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.020710473086035224
    best_fixed_cost: 1.0544525722667335
  - scenario: train
    seed: 10383
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 55.69934217945129
    best_fixed_cost: 79.88364458837155
  - scenario: train
    seed: 10384
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.168738731544812
    best_fixed_cost: 2.303482528241032
  - scenario: train
    seed: 10385
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.28424828350382847
    best_fixed_cost: 0.3486632133149075
  - scenario: train
    seed: 10386
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.15355585307369135
    best_fixed_cost: 0.4299281593022263
  - scenario: train
    seed: 10387
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 1.626776750872308
    best_fixed_cost: 1.7920551044440602
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.01533523674248411
    best_fixed_cost: 0.326355532290815
  - scenario: train
    seed: 10389
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 4.1446044474718615
    best_fixed_cost: 15.513094304087156
  - scenario: train
    seed: 10390
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.7439177841609851
    best_fixed_cost: 1.089134417736631
  - scenario: train
    seed: 10391
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.3722957732208405
    best_fixed_cost: 3.761817246503102
  - scenario: train
    seed: 10392
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 3.1961610887974228
    best_fixed_cost: 3.537162669209805
  - scenario: train
    seed: 10393
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 48.09806404447889
    best_fixed_cost: 55.57348226940175
  - scenario: train
    seed: 10394
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 7.840412601536169
    best_fixed_cost: 7.999707220609377
  - scenario: train
    seed: 10395
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.011642991856049348
    best_fixed_cost: 0.011642991856049348
  - scenario: train
    seed: 10396
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.04127761106222041
    best_fixed_cost: 0.041338411581068886
  - scenario: train
    seed: 10397
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0014722877660212964
    best_fixed_cost: 0.0014722877660212964
  - scenario: train
    seed: 10398
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 1.0317572874365866
    best_fixed_cost: 1.758118026831456
  - scenario: train
    seed: 10399
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.9155284502528231
    best_fixed_cost: 2.496428062932044
  - scenario: train
    seed: 10400
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 1.9106454181759274
    best_fixed_cost: 5.07049538414974
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.014765042716313558
    best_fixed_cost: 0.051314221589608015
  - scenario: train
    seed: 10402
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.4276000043588115
    best_fixed_cost: 0.4376284155818031
  - scenario: train
    seed: 10403
    m_c: 10.0
    b_c: 100000.0
    total_cost: 8.212702662770845
    best_fixed_cost: 8.212703062357384
  - scenario: train
    seed: 10404
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.085549140012002
    best_fixed_cost: 3.480402528079689
  - scenario: train
    seed: 10405
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.013015234462568614
    best_fixed_cost: 0.013253007632555169
  - scenario: train
    seed: 10406
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 1.843923279237478
    best_fixed_cost: 1.8867760728642826
  - scenario: train
    seed: 10407
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.579527235826651
    best_fixed_cost: 1.6076843695660383
  - scenario: train
    seed: 10408
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 5.653213379534593
    best_fixed_cost: 11.640426289467342
  - scenario: train
    seed: 10409
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 1.0309946084238992
    best_fixed_cost: 1.6119711206063674
  - scenario: train
    seed: 10410
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 6.777828564587139
    best_fixed_cost: 18.989316993870368
  - scenario: train
    seed: 10411
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.06813870645607206
    best_fixed_cost: 0.07028587513056703
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.0031305246012292244
    best_fixed_cost: 0.0031434078790574917
  - scenario: train
    seed: 10413
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0066399798353351264
    best_fixed_cost: 0.0066399798353351264
  - scenario: train
    seed: 10414
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.7773965485960189
    best_fixed_cost: 0.7773965587240363
  - scenario: train
    seed: 10415
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.011293335495259658
    best_fixed_cost: 0.011293335495259658
  - scenario: train
    seed: 10416
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 11.5793287896603
    best_fixed_cost: 13.932576149828137
  - scenario: train
    seed: 10417
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.612935593879688
    best_fixed_cost: 6.258306375229736
  - scenario: train
    seed: 10418
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.9547055323930973
    best_fixed_cost: 6.299825009521603
  - scenario: train
    seed: 10419
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 4.246702677124173
    best_fixed_cost: 5.455696896222817
  - scenario: train
    seed: 10420
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004460503123994973
    best_fixed_cost: 0.004460503123994973
  - scenario: train
    seed: 10421
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 0.008005115240191804
    best_fixed_cost: 0.008438179740766296
  - scenario: train
    seed: 10422
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 7.380801165556342
    best_fixed_cost: 8.24837194369311
  - scenario: train
    seed: 10423
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.0932722249421213
    best_fixed_cost: 0.18354275574325132
  - scenario: train
    seed: 10424
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 4.0385295045775615
    best_fixed_cost: 8.889078448492317
  - scenario: train
    seed: 10425
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 2.3968137327419305
    best_fixed_cost: 2.3968176848163294
  - scenario: train
    seed: 10426
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 6.1718212788351
    best_fixed_cost: 7.114769502026899
  - scenario: train
    seed: 10427
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 1.2126636998065237
    best_fixed_cost: 3.7238132091315466
  - scenario: train
    seed: 10428
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015824067262730907
    best_fixed_cost: 0.015824067262730907
  - scenario: train
    seed: 10429
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.0911740390785583
    best_fixed_cost: 4.0346089367318925
  - scenario: train
    seed: 10430
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 1.4090204771633494
    best_fixed_cost: 1.575781591533987
  - scenario: train
    seed: 10431
    m_c: 100.0
    b_c: 10000.0
    total_cost: 5.104574097726818
    best_fixed_cost: 6.8976696387834195
  - scenario: train
    seed: 10432
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 17.887497294247957
    best_fixed_cost: 19.26755974643262
  - scenario: train
    seed: 10433
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 2.927247326491643
    best_fixed_cost: 3.0160192605901117
  - scenario: train
    seed: 10434
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.011137372129046738
    best_fixed_cost: 0.019052349579644162
  - scenario: train
    seed: 10435
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003945285970045266
    best_fixed_cost: 0.003945285970045266
  - scenario: train
    seed: 10436
    m_c: 1.0
    b_c: 5623.413251903491
    total_cost: 3.7528722148157145
    best_fixed_cost: 14.18872119359894
  - scenario: train
    seed: 10437
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 37.96546668558949
    best_fixed_cost: 41.54342631239501
  - scenario: train
    seed: 10438
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 25.770623267155997
    best_fixed_cost: 25.770867774485097
  - scenario: train
    seed: 10439
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 0.9838017030980913
    best_fixed_cost: 2.7097656218540447
  - scenario: train
    seed: 10440
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 2.51392726027863
    best_fixed_cost: 2.7585301985173425
  - scenario: train
    seed: 10441
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.144750473804484
    best_fixed_cost: 5.923727331950715
  - scenario: train
    seed: 10442
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 28.510321864141922
    best_fixed_cost: 34.11969955738757
  - scenario: train
    seed: 10443
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 4.988809289837131
    best_fixed_cost: 5.916308957783743
  - scenario: train
    seed: 10444
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 9.785036630191847
    best_fixed_cost: 9.843215712397832
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.01972563725428102
    best_fixed_cost: 0.022235247699578624
  - scenario: train
    seed: 10446
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 9.835441442280832
    best_fixed_cost: 10.077741057167637
  - scenario: train
    seed: 10447
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 99.59438914693392
    best_fixed_cost: 175.3119238181546
  - scenario: train
    seed: 10448
    m_c: 10.0
    b_c: 100000.0
    total_cost: 11.078635965704757
    best_fixed_cost: 11.078636854744595
  - scenario: train
    seed: 10449
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 1.4018395013806193
    best_fixed_cost: 3.2333563512593
  - scenario: train
    seed: 10450
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.44762789441891315
    best_fixed_cost: 0.7434182902584933
  - scenario: train
    seed: 10451
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 1.333985676982608
    best_fixed_cost: 1.659825528995316
  - scenario: train
    seed: 10452
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 58.61000878649522
    best_fixed_cost: 73.59140327614854
  - scenario: train
    seed: 10453
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.5956623847258458
    best_fixed_cost: 0.780922435229325
  - scenario: train
    seed: 10454
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 4.233052354901015
    best_fixed_cost: 4.710232033234682
  - scenario: train
    seed: 10455
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 4.862020872780797
    best_fixed_cost: 4.892410965331635
  - scenario: train
    seed: 10456
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.34853378600512996
    best_fixed_cost: 0.6523092616089998
  - scenario: train
    seed: 10457
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.5836828144188004
    best_fixed_cost: 0.5970392942172057
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.0042330663598308576
    best_fixed_cost: 0.009253931173230652
  - scenario: train
    seed: 10459
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.42686423927496797
    best_fixed_cost: 0.46192350881142097
  - scenario: train
    seed: 10460
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.6135473825047936
    best_fixed_cost: 0.6743897955160614
  - scenario: train
    seed: 10461
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.5652138796246047
    best_fixed_cost: 1.0101609560130786
  - scenario: train
    seed: 10462
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 3.6461666003945856
    best_fixed_cost: 4.898561509971989
  - scenario: train
    seed: 10463
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004299831115255923
    best_fixed_cost: 0.004299831115255923
  - scenario: train
    seed: 10464
    m_c: 1.0
    b_c: 10000.0
    total_cost: 2.6475064148122125
    best_fixed_cost: 6.027673213246979
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.02266586147060245
    best_fixed_cost: 0.023663559365088408
  - scenario: train
    seed: 10466
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 0.4996183529277003
    best_fixed_cost: 0.7447771206898186
  - scenario: train
    seed: 10467
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.07818314475054554
    best_fixed_cost: 0.08123605212704138
  - scenario: train
    seed: 10468
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.7793423638918081
    best_fixed_cost: 1.1248579720111438
  - scenario: train
    seed: 10469
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.7987168333252056
    best_fixed_cost: 0.9567799451829861
  - scenario: train
    seed: 10470
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 4.230348564629465
    best_fixed_cost: 5.9327891978315614
  - scenario: train
    seed: 10471
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 41.99312991386742
    best_fixed_cost: 60.31675100979598
  - scenario: train
    seed: 10472
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0017489072359886757
    best_fixed_cost: 0.0017489072359886757
  - scenario: train
    seed: 10473
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0029559278675347434
    best_fixed_cost: 0.0029559278675347434
  - scenario: train
    seed: 10474
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.2575929871954725
    best_fixed_cost: 1.284477147924219
  - scenario: train
    seed: 10475
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.2003988790350257
    best_fixed_cost: 1.3023835176541143
  - scenario: train
    seed: 10476
    m_c: 100000.0
    b_c: 562341.3251903491
    total_cost: 57.43003148314446
    best_fixed_cost: 69.15229547111632
  - scenario: train
    seed: 10477
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0023677205711619843
    best_fixed_cost: 0.0023677205711619843
  - scenario: train
    seed: 10478
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005303926959330958
    best_fixed_cost: 0.005303926959330958
  - scenario: train
    seed: 10479
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 1.1586076578947013
    best_fixed_cost: 2.2096566544910434
  - scenario: train
    seed: 10480
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.08660965972042164
    best_fixed_cost: 0.09814926445290081
  - scenario: train
    seed: 10481
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.5715851924329323
    best_fixed_cost: 2.395544806971037
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.014284021480155474
    best_fixed_cost: 0.014284022520482319
  - scenario: train
    seed: 10483
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.06729275902667323
    best_fixed_cost: 0.13885510044100732
  - scenario: train
    seed: 10484
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0032269664058082277
    best_fixed_cost: 0.0032269664058082277
  - scenario: train
    seed: 10485
    m_c: 10000.0
    b_c: 100.0
    total_cost: 0.7064154504719241
    best_fixed_cost: 3.0135488451019876
  - scenario: train
    seed: 10486
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 1.082703672822646
    best_fixed_cost: 1.9345383595642773
  - scenario: train
    seed: 10487
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 0.4942219144139506
    best_fixed_cost: 0.6118167062488067
  - scenario: train
    seed: 10488
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.010067033060671481
    best_fixed_cost: 0.010067033060671481
  - scenario: train
    seed: 10489
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.039179488716162475
    best_fixed_cost: 0.0394483710228944
  - scenario: train
    seed: 10490
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.12530223401214027
    best_fixed_cost: 0.14225777093764627
  - scenario: train
    seed: 10491
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 27.71823353967688
    best_fixed_cost: 27.806778908309653
  - scenario: train
    seed: 10492
    m_c: 10.0
    b_c: 100000.0
    total_cost: 6.0208644776644284
    best_fixed_cost: 6.020864737370678
  - scenario: train
    seed: 10493
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.08298816971008686
    best_fixed_cost: 0.24464714393998113
  - scenario: train
    seed: 10494
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.5380113549356731
    best_fixed_cost: 0.7115229285349898
  - scenario: train
    seed: 10495
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.3007803320840905
    best_fixed_cost: 3.416969236943304
  - scenario: train
    seed: 10496
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.013647537309050528
    best_fixed_cost: 0.013647537309050528
  - scenario: train
    seed: 10497
    m_c: 10.0
    b_c: 100000.0
    total_cost: 15.376369078916001
    best_fixed_cost: 15.376369640965098
  - scenario: train
    seed: 10498
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.4663130828634481
    best_fixed_cost: 0.47362976359620346
  - scenario: train
    seed: 10499
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 8.045507758677914
    best_fixed_cost: 8.340449703393006
  open: true
