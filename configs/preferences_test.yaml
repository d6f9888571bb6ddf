# oracle_const and best_fixed per preference on the test suite; open: oracle_const <= 0.85 x best_fixed.
# One run of the 11 x 25 constant grid serves every preference (the weights do not change an episode).
# Produced by: python -m hydro_env.tools.preferences --suite test --out configs/preferences_test.yaml (1787 s wall).
command: python -m hydro_env.tools.preferences --suite test --out configs/preferences_test.yaml
suite: test
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: bounded
  sensor_noise: true
preferences: [0.1, 0.25, 0.5, 0.75, 0.9]
per_preference:
- preference: 0.1
  oracle_const: 1.2339966388570054
  best_fixed: 1.244167689555944
  ratio: 0.9918250162061605
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.04495400553807488
    best_fixed_cost: 0.045215676542902254
  - scenario: paper_fig7
    seed: 101
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.044270011556016335
    best_fixed_cost: 0.04440052921809623
  - scenario: paper_fig7
    seed: 102
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.05354309085435342
    best_fixed_cost: 0.05592729565974966
  - scenario: paper_fig7
    seed: 103
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.041197023614788296
    best_fixed_cost: 0.04196358798573082
  - scenario: paper_fig11
    seed: 100
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 1.2288940952003935
    best_fixed_cost: 1.2523048114271038
  - scenario: paper_fig11
    seed: 101
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.230674326576376
    best_fixed_cost: 1.2535241877896655
  - scenario: paper_fig11
    seed: 102
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.2406246020958778
    best_fixed_cost: 1.2653326371222982
  - scenario: paper_fig11
    seed: 103
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.2143483140492735
    best_fixed_cost: 1.240416052962599
  - scenario: paper_fig12
    seed: 100
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.1682543898191853
    best_fixed_cost: 1.1682620033061135
  - scenario: paper_fig12
    seed: 101
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.1706689304299867
    best_fixed_cost: 1.1706689304299867
  - scenario: paper_fig12
    seed: 102
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.1806686919451304
    best_fixed_cost: 1.1807336406439226
  - scenario: paper_fig12
    seed: 103
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.1509834692816934
    best_fixed_cost: 1.1510216717054265
  - scenario: paper_fig13
    seed: 100
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.5783442314639868
    best_fixed_cost: 0.5944347683205763
  - scenario: paper_fig13
    seed: 101
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.5814653433616419
    best_fixed_cost: 0.5985228659295905
  - scenario: paper_fig13
    seed: 102
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.5822549726700048
    best_fixed_cost: 0.5973157118095783
  - scenario: paper_fig13
    seed: 103
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.5715225792222439
    best_fixed_cost: 0.5855436699706538
  - scenario: paper_fig14
    seed: 100
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.3794300646727968
    best_fixed_cost: 1.3920620840604896
  - scenario: paper_fig14
    seed: 101
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.3815380345470574
    best_fixed_cost: 1.3938521803485142
  - scenario: paper_fig14
    seed: 102
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 1.3832320802327183
    best_fixed_cost: 1.3962016238650399
  - scenario: paper_fig14
    seed: 103
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.3751059239008017
    best_fixed_cost: 1.3893167194978782
  - scenario: train
    seed: 10000
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.8832359035390362
    best_fixed_cost: 1.8840265573672266
  - scenario: train
    seed: 10001
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.338983733229872
    best_fixed_cost: 2.343618239776294
  - scenario: train
    seed: 10002
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.6679294446757111
    best_fixed_cost: 1.6800250073454992
  - scenario: train
    seed: 10003
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.9266478380413619
    best_fixed_cost: 0.9478877616183704
  - scenario: train
    seed: 10004
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.15831949682605467
    best_fixed_cost: 0.1583236688188523
  - scenario: train
    seed: 10005
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.028240559719953862
    best_fixed_cost: 0.028357080330755128
  - scenario: train
    seed: 10006
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.311001205154719
    best_fixed_cost: 4.311009235303429
  - scenario: train
    seed: 10007
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 1.3051223189394403
    best_fixed_cost: 1.3057578724494778
  - scenario: train
    seed: 10008
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.3414625797549293
    best_fixed_cost: 2.3484997270925434
  - scenario: train
    seed: 10009
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.7914862243797933
    best_fixed_cost: 0.8595514136090346
  - scenario: train
    seed: 10010
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.1125492562673753
    best_fixed_cost: 2.1125671634368293
  - scenario: train
    seed: 10011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.4633511435253892
    best_fixed_cost: 1.4633511435253892
  - scenario: train
    seed: 10012
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.581744253127832
    best_fixed_cost: 1.6095294983932509
  - scenario: train
    seed: 10013
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.04102207095066701
    best_fixed_cost: 0.041045924667943046
  - scenario: train
    seed: 10014
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015037337331801712
    best_fixed_cost: 0.015053737331992447
  - scenario: train
    seed: 10015
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.195034886164877
    best_fixed_cost: 3.195232155126725
  - scenario: train
    seed: 10016
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.13856192702295744
    best_fixed_cost: 0.1500574067163582
  - scenario: train
    seed: 10017
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.383359980693788
    best_fixed_cost: 2.383359980693788
  - scenario: train
    seed: 10018
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.23959594335134848
    best_fixed_cost: 0.2593654611519175
  - scenario: train
    seed: 10019
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.051511791591154585
    best_fixed_cost: 0.052582703295864425
  - scenario: train
    seed: 10020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.028042912720462353
    best_fixed_cost: 0.02805931272065309
  - scenario: train
    seed: 10021
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.07160394823874473
    best_fixed_cost: 0.07162034823893547
  - scenario: train
    seed: 10022
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.5640001878106109
    best_fixed_cost: 0.5640212813119247
  - scenario: train
    seed: 10023
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.727743042118486
    best_fixed_cost: 2.7277635817781127
  - scenario: train
    seed: 10024
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.4832487358982769
    best_fixed_cost: 1.4864331359061331
  - scenario: train
    seed: 10025
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.03463344883864078
    best_fixed_cost: 0.03647683917503691
  - scenario: train
    seed: 10026
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.6154514840637128
    best_fixed_cost: 0.6347396716584719
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.2503105116853646
    best_fixed_cost: 0.25189065083774553
  - scenario: train
    seed: 10028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.027595885670541206
    best_fixed_cost: 0.027612285670731943
  - scenario: train
    seed: 10029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.014769718892638157
    best_fixed_cost: 0.014786118892828892
  - scenario: train
    seed: 10030
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.7683340990518426
    best_fixed_cost: 0.7693274165439474
  - scenario: train
    seed: 10031
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.045996553256483844
    best_fixed_cost: 0.04601295325667458
  - scenario: train
    seed: 10032
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.45993839871911985
    best_fixed_cost: 0.4618478125528678
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.01914210657549703
    best_fixed_cost: 0.021915644280186705
  - scenario: train
    seed: 10034
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.5803829118276604
    best_fixed_cost: 1.6098254343056162
  - scenario: train
    seed: 10035
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.9397951754724616
    best_fixed_cost: 2.9397951754724616
  - scenario: train
    seed: 10036
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 1.5636721992174245
    best_fixed_cost: 1.5887530010840998
  - scenario: train
    seed: 10037
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.1262303723253613
    best_fixed_cost: 2.127793165847225
  - scenario: train
    seed: 10038
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.9165605927182376
    best_fixed_cost: 1.0994752711007711
  - scenario: train
    seed: 10039
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.14472294007278513
    best_fixed_cost: 0.1456458805433856
  - scenario: train
    seed: 10040
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.325312164474978
    best_fixed_cost: 4.325324972734906
  - scenario: train
    seed: 10041
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 2.8367544462518035
    best_fixed_cost: 2.8558254877330356
  - scenario: train
    seed: 10042
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.6100509605017478
    best_fixed_cost: 0.6100784245667576
  - scenario: train
    seed: 10043
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.5326122051735007
    best_fixed_cost: 3.5327934022993848
  - scenario: train
    seed: 10044
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.386128841325133
    best_fixed_cost: 3.427719206806492
  - scenario: train
    seed: 10045
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.2054671407145574
    best_fixed_cost: 2.205480705642387
  - scenario: train
    seed: 10046
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.5048986219212775
    best_fixed_cost: 0.5586331140237081
  - scenario: train
    seed: 10047
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.8110891628596467
    best_fixed_cost: 0.8207600382807391
  - scenario: train
    seed: 10048
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 1.2981967405891395
    best_fixed_cost: 1.3039742258455929
  - scenario: train
    seed: 10049
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.4014984730656896
    best_fixed_cost: 0.41772540558342347
  - scenario: train
    seed: 10050
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.5917063258065602
    best_fixed_cost: 2.5917431201449617
  - scenario: train
    seed: 10051
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.04532390089083151
    best_fixed_cost: 0.046150082742619655
  - scenario: train
    seed: 10052
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.3168304082836754
    best_fixed_cost: 0.3407461242937954
  - scenario: train
    seed: 10053
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 4.146116760374615
    best_fixed_cost: 4.148024027130461
  - scenario: train
    seed: 10054
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.6912917531160974
    best_fixed_cost: 1.7810708395741222
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.10368294170571545
    best_fixed_cost: 0.10392199036841185
  - scenario: train
    seed: 10056
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.1956315221990774
    best_fixed_cost: 0.19683954615001942
  - scenario: train
    seed: 10057
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.4800340826588249
    best_fixed_cost: 0.49067264998940857
  - scenario: train
    seed: 10058
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.9282476747299947
    best_fixed_cost: 0.9282555528367193
  - scenario: train
    seed: 10059
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 1.8655085604188368
    best_fixed_cost: 1.911355286609672
  - scenario: train
    seed: 10060
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.09547428549485573
    best_fixed_cost: 0.10610894904350913
  - scenario: train
    seed: 10061
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.37063684579816036
    best_fixed_cost: 0.38473013269918765
  - scenario: train
    seed: 10062
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.9590224643036058
    best_fixed_cost: 1.9604796965111115
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.16092432606472076
    best_fixed_cost: 0.16159258965097506
  - scenario: train
    seed: 10064
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.3845359711104727
    best_fixed_cost: 0.4506857566775814
  - scenario: train
    seed: 10065
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.12178873921688108
    best_fixed_cost: 0.12180513921707181
  - scenario: train
    seed: 10066
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.073091857325264
    best_fixed_cost: 1.0731612561131794
  - scenario: train
    seed: 10067
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.669407884175168
    best_fixed_cost: 2.669463799340626
  - scenario: train
    seed: 10068
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.2491127953063528
    best_fixed_cost: 0.25882614942934984
  - scenario: train
    seed: 10069
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.378432168540803
    best_fixed_cost: 3.378432168540803
  - scenario: train
    seed: 10070
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02041756221428476
    best_fixed_cost: 0.020433962214475496
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.19664512276426216
    best_fixed_cost: 0.21072399968416225
  - scenario: train
    seed: 10072
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.5340389893328553
    best_fixed_cost: 0.5340421409240689
  - scenario: train
    seed: 10073
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.576173175156859
    best_fixed_cost: 3.5763411119623125
  - scenario: train
    seed: 10074
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.455781835693297
    best_fixed_cost: 1.486813091826039
  - scenario: train
    seed: 10075
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.04324607657558249
    best_fixed_cost: 0.04414228657827415
  - scenario: train
    seed: 10076
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.7731004958152012
    best_fixed_cost: 0.7832809009020976
  - scenario: train
    seed: 10077
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.5480607909189765
    best_fixed_cost: 2.5480607909189765
  - scenario: train
    seed: 10078
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.1730166031182123
    best_fixed_cost: 3.1730338443517985
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.020499574086868963
    best_fixed_cost: 0.020620854252267833
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.07046392157167598
    best_fixed_cost: 0.08766635612139582
  - scenario: train
    seed: 10081
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.7948240066643831
    best_fixed_cost: 0.7957354802896215
  - scenario: train
    seed: 10082
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.2848917074330513
    best_fixed_cost: 2.28652154755155
  - scenario: train
    seed: 10083
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.1071606956767697
    best_fixed_cost: 1.1079054114609916
  - scenario: train
    seed: 10084
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015408240677981576
    best_fixed_cost: 0.01542464067817231
  - scenario: train
    seed: 10085
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.04742065316073296
    best_fixed_cost: 0.04742704994209003
  - scenario: train
    seed: 10086
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.1706907588345596
    best_fixed_cost: 1.170692963097337
  - scenario: train
    seed: 10087
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.08123817158787582
    best_fixed_cost: 0.08125457158806655
  - scenario: train
    seed: 10088
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.934542504828004
    best_fixed_cost: 1.948023115482173
  - scenario: train
    seed: 10089
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.02213789546684001
    best_fixed_cost: 0.022212273225007836
  - scenario: train
    seed: 10090
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 1.1085869154227246
    best_fixed_cost: 1.1307580819455412
  - scenario: train
    seed: 10091
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.2054390435979911
    best_fixed_cost: 0.20575837756230128
  - scenario: train
    seed: 10092
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.3385147832009963
    best_fixed_cost: 0.34190510229226184
  - scenario: train
    seed: 10093
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.2952227937494554
    best_fixed_cost: 2.295233762428427
  - scenario: train
    seed: 10094
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.14727279047013955
    best_fixed_cost: 0.1472968741405512
  - scenario: train
    seed: 10095
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.5467001957114546
    best_fixed_cost: 1.5467241222319017
  - scenario: train
    seed: 10096
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.9500138263938678
    best_fixed_cost: 1.9504478832858956
  - scenario: train
    seed: 10097
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.22337019080608117
    best_fixed_cost: 0.22337019080608117
  - scenario: train
    seed: 10098
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.9270905425425222
    best_fixed_cost: 1.953685525230621
  - scenario: train
    seed: 10099
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.5313695174885915
    best_fixed_cost: 1.5316165032870748
  - scenario: train
    seed: 10100
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.3039819253456426
    best_fixed_cost: 3.3039819253456426
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.0793040699942203
    best_fixed_cost: 0.07969147449889917
  - scenario: train
    seed: 10102
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.8567346103983162
    best_fixed_cost: 1.862639652464857
  - scenario: train
    seed: 10103
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.4860279720204476
    best_fixed_cost: 0.4940302908591408
  - scenario: train
    seed: 10104
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.4847229428852202
    best_fixed_cost: 1.4847520077021956
  - scenario: train
    seed: 10105
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.20997968373874834
    best_fixed_cost: 0.20999608373893908
  - scenario: train
    seed: 10106
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.620895087875392
    best_fixed_cost: 2.6283550909877387
  - scenario: train
    seed: 10107
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.3173238546983277
    best_fixed_cost: 2.3173701253075825
  - scenario: train
    seed: 10108
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 1.0127446055201506
    best_fixed_cost: 1.0254411868191795
  - scenario: train
    seed: 10109
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.7963280260092449
    best_fixed_cost: 0.7963280260092449
  - scenario: train
    seed: 10110
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05428673713245274
    best_fixed_cost: 0.054303137132643474
  - scenario: train
    seed: 10111
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.08400291387808119
    best_fixed_cost: 0.08401294196321828
  - scenario: train
    seed: 10112
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.050648875169688
    best_fixed_cost: 3.0506535926603107
  - scenario: train
    seed: 10113
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.2840063168464733
    best_fixed_cost: 1.2846588236306953
  - scenario: train
    seed: 10114
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03781184237155161
    best_fixed_cost: 0.03782824237174234
  - scenario: train
    seed: 10115
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.2380574791997403
    best_fixed_cost: 1.2380762366962264
  - scenario: train
    seed: 10116
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 2.9947714704362633
    best_fixed_cost: 3.0258388622046413
  - scenario: train
    seed: 10117
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.2407863582385503
    best_fixed_cost: 0.2408696096569097
  - scenario: train
    seed: 10118
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.2517299115452707
    best_fixed_cost: 1.251741871959725
  - scenario: train
    seed: 10119
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.3917424373017884
    best_fixed_cost: 2.3917424373017884
  - scenario: train
    seed: 10120
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.30877522991131157
    best_fixed_cost: 0.3117368982321098
  - scenario: train
    seed: 10121
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.15596287380557183
    best_fixed_cost: 0.15806642786174024
  - scenario: train
    seed: 10122
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 3.030690710585854
    best_fixed_cost: 3.034627680752802
  - scenario: train
    seed: 10123
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.259086724903508
    best_fixed_cost: 0.30526207963277446
  - scenario: train
    seed: 10124
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.6811117759306744
    best_fixed_cost: 2.6811117759306744
  - scenario: train
    seed: 10125
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.17844166833313732
    best_fixed_cost: 0.23002934251596413
  - scenario: train
    seed: 10126
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.12027596066138009
    best_fixed_cost: 0.12032576206602123
  - scenario: train
    seed: 10127
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.12101846883217933
    best_fixed_cost: 0.13953920019638408
  - scenario: train
    seed: 10128
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.247614811945562
    best_fixed_cost: 2.247614811945562
  - scenario: train
    seed: 10129
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 1.3552792138943062
    best_fixed_cost: 1.3635834834836755
  - scenario: train
    seed: 10130
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.6474249483389818
    best_fixed_cost: 1.6631706323677433
  - scenario: train
    seed: 10131
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.15593454067910614
    best_fixed_cost: 0.1588364622688301
  - scenario: train
    seed: 10132
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.09315945130201253
    best_fixed_cost: 0.09324249060701487
  - scenario: train
    seed: 10133
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.09620068534598
    best_fixed_cost: 2.096211812422437
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.03420737974224377
    best_fixed_cost: 0.03432801177651213
  - scenario: train
    seed: 10135
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.592759198530186
    best_fixed_cost: 2.5927683946496343
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.09152091580690258
    best_fixed_cost: 0.09178460351087589
  - scenario: train
    seed: 10137
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.26275256677540715
    best_fixed_cost: 0.34163226857719836
  - scenario: train
    seed: 10138
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.05046507975521253
    best_fixed_cost: 0.05185373525003415
  - scenario: train
    seed: 10139
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.7134330180414608
    best_fixed_cost: 0.8045334145198846
  - scenario: train
    seed: 10140
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.7029389259175481
    best_fixed_cost: 0.7042448950399459
  - scenario: train
    seed: 10141
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.4718102414965277
    best_fixed_cost: 2.4718102414965277
  - scenario: train
    seed: 10142
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.824065579652156
    best_fixed_cost: 1.8248054791505426
  - scenario: train
    seed: 10143
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.17993779560288015
    best_fixed_cost: 0.18078199044074103
  - scenario: train
    seed: 10144
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.029100788972102217
    best_fixed_cost: 0.029117188972292953
  - scenario: train
    seed: 10145
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.717108402875313
    best_fixed_cost: 2.7317728218064787
  - scenario: train
    seed: 10146
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.6326547404259812
    best_fixed_cost: 1.6339774970105432
  - scenario: train
    seed: 10147
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.6850636803194612
    best_fixed_cost: 1.685108204835669
  - scenario: train
    seed: 10148
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.0568483192442173
    best_fixed_cost: 2.0568483192442173
  - scenario: train
    seed: 10149
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.0432207583944584
    best_fixed_cost: 1.0439411562001935
  - scenario: train
    seed: 10150
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.3125689177413752
    best_fixed_cost: 0.3157850203035813
  - scenario: train
    seed: 10151
    m_c: 31622.776601683792
    b_c: 1000.0
    total_cost: 0.04742539605546006
    best_fixed_cost: 0.04886437497385718
  - scenario: train
    seed: 10152
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.04792983851838125
    best_fixed_cost: 0.047946238518571986
  - scenario: train
    seed: 10153
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 1.424475749573328
    best_fixed_cost: 1.4428908409432388
  - scenario: train
    seed: 10154
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.0167923704854576
    best_fixed_cost: 3.0167923704854576
  - scenario: train
    seed: 10155
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.403299942592452
    best_fixed_cost: 4.403453871212915
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.022537160026737762
    best_fixed_cost: 0.02277208549740574
  - scenario: train
    seed: 10157
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.123302674800993
    best_fixed_cost: 2.1235377604258012
  - scenario: train
    seed: 10158
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.5268886299956146
    best_fixed_cost: 1.5392218294026891
  - scenario: train
    seed: 10159
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.031508879119456025
    best_fixed_cost: 0.03152527911964676
  - scenario: train
    seed: 10160
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.0206491999910394
    best_fixed_cost: 1.0299021314304413
  - scenario: train
    seed: 10161
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.2691388965064334
    best_fixed_cost: 3.2704559249222758
  - scenario: train
    seed: 10162
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.3830485625426048
    best_fixed_cost: 1.3990762562943753
  - scenario: train
    seed: 10163
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.002580571436057
    best_fixed_cost: 3.0026356981694557
  - scenario: train
    seed: 10164
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.08120714348390805
    best_fixed_cost: 0.08128976929307069
  - scenario: train
    seed: 10165
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.144777292403258
    best_fixed_cost: 0.14526374371820117
  - scenario: train
    seed: 10166
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.211629385311117
    best_fixed_cost: 2.2116579193265045
  - scenario: train
    seed: 10167
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.0254440661640005
    best_fixed_cost: 1.0488029232176388
  - scenario: train
    seed: 10168
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.9108009374800576
    best_fixed_cost: 0.9487166556310562
  - scenario: train
    seed: 10169
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 1.8152507869160666
    best_fixed_cost: 1.8177917848578917
  - scenario: train
    seed: 10170
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 3.044139998645324
    best_fixed_cost: 3.045454910727961
  - scenario: train
    seed: 10171
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.06281398127284438
    best_fixed_cost: 0.06281398127284438
  - scenario: train
    seed: 10172
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.714615951076877
    best_fixed_cost: 2.714615951076877
  - scenario: train
    seed: 10173
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.813238448511169
    best_fixed_cost: 0.8132599195532934
  - scenario: train
    seed: 10174
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 1.8847099866239758
    best_fixed_cost: 1.8881003860430603
  - scenario: train
    seed: 10175
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.861834753474689
    best_fixed_cost: 2.861843947161063
  - scenario: train
    seed: 10176
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.12003741690164726
    best_fixed_cost: 0.13224976729054855
  - scenario: train
    seed: 10177
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.026655816648561533
    best_fixed_cost: 0.02667221664875227
  - scenario: train
    seed: 10178
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.433602504553748
    best_fixed_cost: 2.433631238843105
  - scenario: train
    seed: 10179
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.9881528089604013
    best_fixed_cost: 2.9881699275924984
  - scenario: train
    seed: 10180
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.248260280765176
    best_fixed_cost: 2.273298272421465
  - scenario: train
    seed: 10181
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03227453274568703
    best_fixed_cost: 0.032290932745877764
  - scenario: train
    seed: 10182
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.7708495478684108
    best_fixed_cost: 2.7708495478684108
  - scenario: train
    seed: 10183
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.3169759275865638
    best_fixed_cost: 0.3169759275865638
  - scenario: train
    seed: 10184
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.10423104932190394
    best_fixed_cost: 0.11514612681114915
  - scenario: train
    seed: 10185
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.05718047523624732
    best_fixed_cost: 0.0579304430962035
  - scenario: train
    seed: 10186
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.22102621442542697
    best_fixed_cost: 0.2210426144256177
  - scenario: train
    seed: 10187
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.655738602123451
    best_fixed_cost: 2.6579077782694807
  - scenario: train
    seed: 10188
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.28612623752704547
    best_fixed_cost: 0.28788070454604237
  - scenario: train
    seed: 10189
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.8893351097786697
    best_fixed_cost: 2.889357401353756
  - scenario: train
    seed: 10190
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.371796900800111
    best_fixed_cost: 2.371814817406325
  - scenario: train
    seed: 10191
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.8647355970603636
    best_fixed_cost: 1.864749668616557
  - scenario: train
    seed: 10192
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 1.9817844630471868
    best_fixed_cost: 2.031974935700868
  - scenario: train
    seed: 10193
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 1.0680298966888406
    best_fixed_cost: 1.1265687151025794
  - scenario: train
    seed: 10194
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.4004854289959036
    best_fixed_cost: 0.40169179322186316
  - scenario: train
    seed: 10195
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.0843361331467882
    best_fixed_cost: 0.08435596746720025
  - scenario: train
    seed: 10196
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.07380530612144816
    best_fixed_cost: 0.07452407754741788
  - scenario: train
    seed: 10197
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.48911768428224045
    best_fixed_cost: 0.4931519225523409
  - scenario: train
    seed: 10198
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.04776000290605606
    best_fixed_cost: 0.047776402906246795
  - scenario: train
    seed: 10199
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.8207792729450607
    best_fixed_cost: 0.8275568986808588
  - scenario: train
    seed: 10200
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.13289429396302188
    best_fixed_cost: 0.13571907297470637
  - scenario: train
    seed: 10201
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.2898986622429308
    best_fixed_cost: 0.3006651247820514
  - scenario: train
    seed: 10202
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.8602498221744241
    best_fixed_cost: 1.8602871994873356
  - scenario: train
    seed: 10203
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1850350612458205
    best_fixed_cost: 0.18505146124601124
  - scenario: train
    seed: 10204
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.062323826010201
    best_fixed_cost: 1.1046132186235869
  - scenario: train
    seed: 10205
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.7056634504512687
    best_fixed_cost: 2.7073773737715814
  - scenario: train
    seed: 10206
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.2895487640650765
    best_fixed_cost: 2.3014204196916803
  - scenario: train
    seed: 10207
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.787329199568389
    best_fixed_cost: 2.787336400250936
  - scenario: train
    seed: 10208
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.6189077963726084
    best_fixed_cost: 3.618922683534345
  - scenario: train
    seed: 10209
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.667325640998554
    best_fixed_cost: 2.667325640998554
  - scenario: train
    seed: 10210
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.2255551937046056
    best_fixed_cost: 3.2255551937046056
  - scenario: train
    seed: 10211
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.6202581618131995
    best_fixed_cost: 1.623356114815481
  - scenario: train
    seed: 10212
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.3701491899793194
    best_fixed_cost: 2.3702303006587764
  - scenario: train
    seed: 10213
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.2894132118843612
    best_fixed_cost: 0.3212382602037636
  - scenario: train
    seed: 10214
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.30553383346286744
    best_fixed_cost: 0.36260766885454465
  - scenario: train
    seed: 10215
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.13973011189527937
    best_fixed_cost: 0.16751929503241975
  - scenario: train
    seed: 10216
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.13733507884506
    best_fixed_cost: 4.13736816296714
  - scenario: train
    seed: 10217
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.24324756927009938
    best_fixed_cost: 0.2534986482370381
  - scenario: train
    seed: 10218
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.2018336434168641
    best_fixed_cost: 0.21732001703670514
  - scenario: train
    seed: 10219
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.4849597606101694
    best_fixed_cost: 1.720751874246865
  - scenario: train
    seed: 10220
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.867910199258599
    best_fixed_cost: 2.867928505684967
  - scenario: train
    seed: 10221
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.0537459216780094
    best_fixed_cost: 1.0537459216780094
  - scenario: train
    seed: 10222
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.4368695573177064
    best_fixed_cost: 2.445365258043952
  - scenario: train
    seed: 10223
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01787387220020141
    best_fixed_cost: 0.017890272200392146
  - scenario: train
    seed: 10224
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.6164224011907722
    best_fixed_cost: 1.6303103534141072
  - scenario: train
    seed: 10225
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.82743869613727
    best_fixed_cost: 2.8277325357788343
  - scenario: train
    seed: 10226
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.034768372370744205
    best_fixed_cost: 0.03478477237093494
  - scenario: train
    seed: 10227
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.260737198045506
    best_fixed_cost: 2.2607531703312618
  - scenario: train
    seed: 10228
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.8078518828996293
    best_fixed_cost: 2.8078677487204726
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.20014627359389156
    best_fixed_cost: 0.20136766484986623
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.03882823401718395
    best_fixed_cost: 0.03886159035761912
  - scenario: train
    seed: 10231
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.634122276999548
    best_fixed_cost: 0.6661668884983467
  - scenario: train
    seed: 10232
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.3695160347088273
    best_fixed_cost: 2.369517383953959
  - scenario: train
    seed: 10233
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.5321446523432617
    best_fixed_cost: 0.5363175893890968
  - scenario: train
    seed: 10234
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.8118421676943468
    best_fixed_cost: 0.8131964115287014
  - scenario: train
    seed: 10235
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 1.1620305567137907
    best_fixed_cost: 1.1665951772716854
  - scenario: train
    seed: 10236
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.4835365688395337
    best_fixed_cost: 1.483602728261038
  - scenario: train
    seed: 10237
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 2.246528609481246
    best_fixed_cost: 2.2469674449665766
  - scenario: train
    seed: 10238
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.04346405551943381
    best_fixed_cost: 0.04460850254345293
  - scenario: train
    seed: 10239
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.20445984685179086
    best_fixed_cost: 0.20504906146977767
  - scenario: train
    seed: 10240
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.1369650257579977
    best_fixed_cost: 0.13836473527922297
  - scenario: train
    seed: 10241
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.8233767656451123
    best_fixed_cost: 0.876779709768307
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.02668441184337273
    best_fixed_cost: 0.02671958706607631
  - scenario: train
    seed: 10243
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.1855825976946228
    best_fixed_cost: 0.1868325479484617
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.028629469692208
    best_fixed_cost: 0.028682657113651373
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.04534355802292302
    best_fixed_cost: 0.04544487903156956
  - scenario: train
    seed: 10246
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.6039064605840109
    best_fixed_cost: 0.6256971509187025
  - scenario: train
    seed: 10247
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.5027257769325023
    best_fixed_cost: 0.5252776941246164
  - scenario: train
    seed: 10248
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.23864568283103926
    best_fixed_cost: 0.288599681158728
  - scenario: train
    seed: 10249
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.034686490442246115
    best_fixed_cost: 0.03470289044243685
  - scenario: train
    seed: 10250
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.4586387613931724
    best_fixed_cost: 0.46781988072426345
  - scenario: train
    seed: 10251
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.8590186207571708
    best_fixed_cost: 1.866754031936697
  - scenario: train
    seed: 10252
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.14014566576673307
    best_fixed_cost: 0.16547665437380663
  - scenario: train
    seed: 10253
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.484549105976173
    best_fixed_cost: 0.5099153330914089
  - scenario: train
    seed: 10254
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.5487607067377038
    best_fixed_cost: 1.5701508741571557
  - scenario: train
    seed: 10255
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1211388592087916
    best_fixed_cost: 0.12115525920898233
  - scenario: train
    seed: 10256
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.3814749340536276
    best_fixed_cost: 1.3814813662600904
  - scenario: train
    seed: 10257
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.0938758054032625
    best_fixed_cost: 3.0939121680921606
  - scenario: train
    seed: 10258
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.6562515810758413
    best_fixed_cost: 0.6658400383359951
  - scenario: train
    seed: 10259
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.924291670354272
    best_fixed_cost: 3.924324721655596
  - scenario: train
    seed: 10260
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.137054718579967
    best_fixed_cost: 3.137064936163811
  - scenario: train
    seed: 10261
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.2499297291492442
    best_fixed_cost: 1.2500874394402781
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.5058296176884123
    best_fixed_cost: 0.620189045691567
  - scenario: train
    seed: 10263
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015661542888207838
    best_fixed_cost: 0.015677942888398574
  - scenario: train
    seed: 10264
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 2.374974725586137
    best_fixed_cost: 2.385160198477522
  - scenario: train
    seed: 10265
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.022728841984408502
    best_fixed_cost: 0.022855611437004316
  - scenario: train
    seed: 10266
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.1780601368353676
    best_fixed_cost: 1.178073248509026
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.17045419999243525
    best_fixed_cost: 0.17140459122993082
  - scenario: train
    seed: 10268
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.7925769932156497
    best_fixed_cost: 2.7925818712784913
  - scenario: train
    seed: 10269
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.957490817724479
    best_fixed_cost: 3.957588305636554
  - scenario: train
    seed: 10270
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.1846037049319668
    best_fixed_cost: 0.1858680676370478
  - scenario: train
    seed: 10271
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.143988239876047
    best_fixed_cost: 3.1440349351261845
  - scenario: train
    seed: 10272
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.6554728004174816
    best_fixed_cost: 0.6554830902719685
  - scenario: train
    seed: 10273
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.1618229106196765
    best_fixed_cost: 2.1618229106196765
  - scenario: train
    seed: 10274
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.014722187221290204
    best_fixed_cost: 0.014732178959615202
  - scenario: train
    seed: 10275
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.028879871653408166
    best_fixed_cost: 0.02998143287209268
  - scenario: train
    seed: 10276
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.7278829693263535
    best_fixed_cost: 1.7279173200239488
  - scenario: train
    seed: 10277
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.5234376221429112
    best_fixed_cost: 0.5247244047595381
  - scenario: train
    seed: 10278
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06242222122167316
    best_fixed_cost: 0.062438621221863895
  - scenario: train
    seed: 10279
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.4618913836597748
    best_fixed_cost: 0.48851944552223575
  - scenario: train
    seed: 10280
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 4.143560233820807
    best_fixed_cost: 4.143560233820807
  - scenario: train
    seed: 10281
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.5794179180065145
    best_fixed_cost: 0.5794179180065145
  - scenario: train
    seed: 10282
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.16925670719827582
    best_fixed_cost: 0.17856230277017193
  - scenario: train
    seed: 10283
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06668217914961735
    best_fixed_cost: 0.06669857914980809
  - scenario: train
    seed: 10284
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.1701695923414922
    best_fixed_cost: 0.17020127316052872
  - scenario: train
    seed: 10285
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.33049360778698955
    best_fixed_cost: 0.3784782067189055
  - scenario: train
    seed: 10286
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.6102383495728547
    best_fixed_cost: 0.6134050175591753
  - scenario: train
    seed: 10287
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.9097828224933802
    best_fixed_cost: 0.935990900512973
  - scenario: train
    seed: 10288
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.05063185447352788
    best_fixed_cost: 0.05069546387135312
  - scenario: train
    seed: 10289
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.024628146639554212
    best_fixed_cost: 0.024644546639744948
  - scenario: train
    seed: 10290
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1758343758235245
    best_fixed_cost: 0.17585077582371525
  - scenario: train
    seed: 10291
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.9985582208392403
    best_fixed_cost: 2.9985804567546896
  - scenario: train
    seed: 10292
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.4048494833784339
    best_fixed_cost: 0.42433841214651496
  - scenario: train
    seed: 10293
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 2.172907357804328
    best_fixed_cost: 2.1755394390565757
  - scenario: train
    seed: 10294
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.533217616292379
    best_fixed_cost: 3.5333389485456697
  - scenario: train
    seed: 10295
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.3555629474225444
    best_fixed_cost: 3.355730065997568
  - scenario: train
    seed: 10296
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.05041474046472228
    best_fixed_cost: 0.05752242073311328
  - scenario: train
    seed: 10297
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.894312730938073
    best_fixed_cost: 0.9064359620517775
  - scenario: train
    seed: 10298
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.58651175814294
    best_fixed_cost: 2.5865234642123043
  - scenario: train
    seed: 10299
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.49699197202342243
    best_fixed_cost: 0.4975597068805831
  - scenario: train
    seed: 10300
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.8916019152677443
    best_fixed_cost: 2.891644680130186
  - scenario: train
    seed: 10301
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.9824711913907236
    best_fixed_cost: 1.98249566211894
  - scenario: train
    seed: 10302
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.36679747358123
    best_fixed_cost: 2.36679747358123
  - scenario: train
    seed: 10303
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.9390117616599918
    best_fixed_cost: 1.9392951642814136
  - scenario: train
    seed: 10304
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 1.8297049415598325
    best_fixed_cost: 1.9374635814849492
  - scenario: train
    seed: 10305
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.4005173506196577
    best_fixed_cost: 0.40874666107307367
  - scenario: train
    seed: 10306
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.939519431946736
    best_fixed_cost: 0.9395341957812938
  - scenario: train
    seed: 10307
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.08053348430416375
    best_fixed_cost: 0.08246880103947798
  - scenario: train
    seed: 10308
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.06280196211197138
    best_fixed_cost: 0.0628606559820236
  - scenario: train
    seed: 10309
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 2.5158092688596025
    best_fixed_cost: 2.524341827054692
  - scenario: train
    seed: 10310
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.2017401704096735
    best_fixed_cost: 3.2017764002487867
  - scenario: train
    seed: 10311
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.016894783201158347
    best_fixed_cost: 0.016911183201349083
  - scenario: train
    seed: 10312
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.05723228069295586
    best_fixed_cost: 0.05840233695668011
  - scenario: train
    seed: 10313
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.14218844098674505
    best_fixed_cost: 0.14220484098693578
  - scenario: train
    seed: 10314
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 1.6883381936567339
    best_fixed_cost: 1.7956357551715916
  - scenario: train
    seed: 10315
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.587521623622343
    best_fixed_cost: 2.587521623622343
  - scenario: train
    seed: 10316
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.603207230351302
    best_fixed_cost: 3.6032502568379385
  - scenario: train
    seed: 10317
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.09598689176259297
    best_fixed_cost: 0.10016458522289612
  - scenario: train
    seed: 10318
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 2.35436955514698
    best_fixed_cost: 2.3822633894608694
  - scenario: train
    seed: 10319
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.4146544411312245
    best_fixed_cost: 3.4146595315612136
  - scenario: train
    seed: 10320
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.8669496931575194
    best_fixed_cost: 0.8669496931575194
  - scenario: train
    seed: 10321
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.07701094200866
    best_fixed_cost: 3.07701094200866
  - scenario: train
    seed: 10322
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.1705484072948873
    best_fixed_cost: 3.1705484072948873
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.09236340230896166
    best_fixed_cost: 0.09270473594327726
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.10351782493123445
    best_fixed_cost: 0.10385159459428851
  - scenario: train
    seed: 10325
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06583979778859181
    best_fixed_cost: 0.06585619778878254
  - scenario: train
    seed: 10326
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.9782845052211901
    best_fixed_cost: 1.9783116479955474
  - scenario: train
    seed: 10327
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.3682300905223284
    best_fixed_cost: 2.3682300905223284
  - scenario: train
    seed: 10328
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.6043902304309117
    best_fixed_cost: 2.6174336068893798
  - scenario: train
    seed: 10329
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.5647392191704105
    best_fixed_cost: 0.5700943424645475
  - scenario: train
    seed: 10330
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.0270184685143513
    best_fixed_cost: 2.0270184685143513
  - scenario: train
    seed: 10331
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.09920596144384199
    best_fixed_cost: 0.10024946023931988
  - scenario: train
    seed: 10332
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.09386767284392776
    best_fixed_cost: 0.09387407915342036
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.1460457486665122
    best_fixed_cost: 0.1467825985958104
  - scenario: train
    seed: 10334
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.9376696684873815
    best_fixed_cost: 0.965198073717102
  - scenario: train
    seed: 10335
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.1770021483680746
    best_fixed_cost: 3.1773421676881233
  - scenario: train
    seed: 10336
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.338795994284175
    best_fixed_cost: 3.338795994284175
  - scenario: train
    seed: 10337
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 1.5645185561721322
    best_fixed_cost: 1.57992700730549
  - scenario: train
    seed: 10338
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.25610341235899
    best_fixed_cost: 0.28215175204029674
  - scenario: train
    seed: 10339
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.3435117434549075
    best_fixed_cost: 0.34694523797776033
  - scenario: train
    seed: 10340
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 3.2378409044072027
    best_fixed_cost: 3.237950870870526
  - scenario: train
    seed: 10341
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.2767106567501202
    best_fixed_cost: 0.27786322742981084
  - scenario: train
    seed: 10342
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.02690557316995146
    best_fixed_cost: 0.027159866537410083
  - scenario: train
    seed: 10343
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.6591016872612256
    best_fixed_cost: 1.659137963376522
  - scenario: train
    seed: 10344
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 2.435483494084003
    best_fixed_cost: 2.4685871804721007
  - scenario: train
    seed: 10345
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.367563952616819
    best_fixed_cost: 1.3796822618781042
  - scenario: train
    seed: 10346
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.1839398593140578
    best_fixed_cost: 3.1840037176853393
  - scenario: train
    seed: 10347
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.634858297005299
    best_fixed_cost: 2.6349966260110063
  - scenario: train
    seed: 10348
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.355382309409921
    best_fixed_cost: 2.357870053777339
  - scenario: train
    seed: 10349
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.4580880933455149
    best_fixed_cost: 0.4589386848283929
  - scenario: train
    seed: 10350
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.046442057479302
    best_fixed_cost: 4.046470672481543
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.030920443260265103
    best_fixed_cost: 0.034388129431603486
  - scenario: train
    seed: 10352
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.10486549462864603
    best_fixed_cost: 0.10488189462883676
  - scenario: train
    seed: 10353
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.09178800947532557
    best_fixed_cost: 0.09688088860233737
  - scenario: train
    seed: 10354
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.051343461889962
    best_fixed_cost: 2.051343461889962
  - scenario: train
    seed: 10355
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.3983185965789602
    best_fixed_cost: 1.404419668262377
  - scenario: train
    seed: 10356
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 1.4160059921982397
    best_fixed_cost: 1.4953935633069646
  - scenario: train
    seed: 10357
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 3.2234875668181178
    best_fixed_cost: 3.23269291910236
  - scenario: train
    seed: 10358
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.021807466493389
    best_fixed_cost: 2.0222785006522583
  - scenario: train
    seed: 10359
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.6156006339472174
    best_fixed_cost: 0.617206209604241
  - scenario: train
    seed: 10360
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.3352525379917357
    best_fixed_cost: 0.33791028068909096
  - scenario: train
    seed: 10361
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.224032633386372
    best_fixed_cost: 3.224032633386372
  - scenario: train
    seed: 10362
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 1.4162814702379292
    best_fixed_cost: 1.4297929100353743
  - scenario: train
    seed: 10363
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.7877411854824943
    best_fixed_cost: 0.7928614849060629
  - scenario: train
    seed: 10364
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.43894681159995946
    best_fixed_cost: 0.43933286076676303
  - scenario: train
    seed: 10365
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.3549157788357362
    best_fixed_cost: 0.3574620709837025
  - scenario: train
    seed: 10366
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01491928023886489
    best_fixed_cost: 0.014935680239055624
  - scenario: train
    seed: 10367
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.19065892143955612
    best_fixed_cost: 0.19093061770505598
  - scenario: train
    seed: 10368
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 2.439946848173332
    best_fixed_cost: 2.451956869208868
  - scenario: train
    seed: 10369
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 2.131640693342005
    best_fixed_cost: 2.1421108758738505
  - scenario: train
    seed: 10370
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.7818617709450344
    best_fixed_cost: 1.795656191462461
  - scenario: train
    seed: 10371
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.4865728553912213
    best_fixed_cost: 0.48810753704670057
  - scenario: train
    seed: 10372
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.7903108875605562
    best_fixed_cost: 1.8940612998914963
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.12866092857435282
    best_fixed_cost: 0.1302097287141722
  - scenario: train
    seed: 10374
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.5457922947176814
    best_fixed_cost: 3.546193811678561
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.06484953526999208
    best_fixed_cost: 0.0652209080424499
  - scenario: train
    seed: 10376
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.05615698212602827
    best_fixed_cost: 0.056253354845755534
  - scenario: train
    seed: 10377
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 2.0479164239413445
    best_fixed_cost: 2.060704811491667
  - scenario: train
    seed: 10378
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.20253100489431677
    best_fixed_cost: 0.2025474048945075
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.06890967505814176
    best_fixed_cost: 0.06986588578335268
  - scenario: train
    seed: 10380
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 1.2921833885031464
    best_fixed_cost: 1.3147436473444423
  - scenario: train
    seed: 10381
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.3059061742969664
    best_fixed_cost: 1.3256829876190035
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.1634492533832385
    best_fixed_cost: 0.16395181201497885
  - scenario: train
    seed: 10383
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.607320964947379
    best_fixed_cost: 2.6073265219524755
  - scenario: train
    seed: 10384
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.6902118161476333
    best_fixed_cost: 0.6906698434890921
  - scenario: train
    seed: 10385
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.1739957257676174
    best_fixed_cost: 0.18431775128514244
  - scenario: train
    seed: 10386
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.24597956391812492
    best_fixed_cost: 0.24662619540000247
  - scenario: train
    seed: 10387
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.8097226999522292
    best_fixed_cost: 0.8146721291370815
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.13448025195394528
    best_fixed_cost: 0.13485744058578167
  - scenario: train
    seed: 10389
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.926398730866233
    best_fixed_cost: 2.926401971463207
  - scenario: train
    seed: 10390
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.8920668994150074
    best_fixed_cost: 0.9865249835082558
  - scenario: train
    seed: 10391
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 1.3566488509682446
    best_fixed_cost: 1.3576947745696422
  - scenario: train
    seed: 10392
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.018939189136259
    best_fixed_cost: 4.018956596835379
  - scenario: train
    seed: 10393
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.1151103968994756
    best_fixed_cost: 3.115127266441723
  - scenario: train
    seed: 10394
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.4145919917232472
    best_fixed_cost: 1.414596421442195
  - scenario: train
    seed: 10395
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.08699016486149959
    best_fixed_cost: 0.08700656486169032
  - scenario: train
    seed: 10396
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.09056830599528952
    best_fixed_cost: 0.10629359946009538
  - scenario: train
    seed: 10397
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.013239107057464288
    best_fixed_cost: 0.013255507057655023
  - scenario: train
    seed: 10398
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.6532120572727975
    best_fixed_cost: 1.7280993593905942
  - scenario: train
    seed: 10399
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 1.0692928153181198
    best_fixed_cost: 1.0807031263352656
  - scenario: train
    seed: 10400
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.0991354574426677
    best_fixed_cost: 1.0991377779078026
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.1317368853822267
    best_fixed_cost: 0.13260549437193683
  - scenario: train
    seed: 10402
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.2843077711032885
    best_fixed_cost: 0.3196852743071246
  - scenario: train
    seed: 10403
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.8637128353596066
    best_fixed_cost: 1.8672999812943196
  - scenario: train
    seed: 10404
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.7518344829829895
    best_fixed_cost: 1.751857118460795
  - scenario: train
    seed: 10405
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.08013971162198129
    best_fixed_cost: 0.08210848842248128
  - scenario: train
    seed: 10406
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.4192206811137826
    best_fixed_cost: 1.4421854758624042
  - scenario: train
    seed: 10407
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.1346839625955516
    best_fixed_cost: 1.1346839625955516
  - scenario: train
    seed: 10408
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.6245946957235962
    best_fixed_cost: 1.624859897151665
  - scenario: train
    seed: 10409
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 2.145491868591167
    best_fixed_cost: 2.203767832293325
  - scenario: train
    seed: 10410
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.624632441154245
    best_fixed_cost: 3.624632441154245
  - scenario: train
    seed: 10411
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.15341922317641427
    best_fixed_cost: 0.1626868459777873
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.027963834660190562
    best_fixed_cost: 0.028146115323892405
  - scenario: train
    seed: 10413
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.057513839318806236
    best_fixed_cost: 0.05753023931899697
  - scenario: train
    seed: 10414
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.6239433508349094
    best_fixed_cost: 0.6454417032947634
  - scenario: train
    seed: 10415
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.09974016406034536
    best_fixed_cost: 0.0997565640605361
  - scenario: train
    seed: 10416
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.235094805451027
    best_fixed_cost: 4.23519006658611
  - scenario: train
    seed: 10417
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.8692884637714657
    best_fixed_cost: 2.8754215252578774
  - scenario: train
    seed: 10418
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.97113623923592
    best_fixed_cost: 2.97113623923592
  - scenario: train
    seed: 10419
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.7312289476049632
    best_fixed_cost: 1.7315710879532742
  - scenario: train
    seed: 10420
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03882617082267893
    best_fixed_cost: 0.03884257082286967
  - scenario: train
    seed: 10421
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.05814132689083433
    best_fixed_cost: 0.058232621667258455
  - scenario: train
    seed: 10422
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.9423263117163188
    best_fixed_cost: 0.9634987178033256
  - scenario: train
    seed: 10423
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.10380745421795684
    best_fixed_cost: 0.10765335066998376
  - scenario: train
    seed: 10424
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.6131471024703745
    best_fixed_cost: 2.613182294895134
  - scenario: train
    seed: 10425
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.8798489302534725
    best_fixed_cost: 0.8890623509549538
  - scenario: train
    seed: 10426
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.6264524723709282
    best_fixed_cost: 1.6307480440557254
  - scenario: train
    seed: 10427
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.0864849874665978
    best_fixed_cost: 1.0864849874665978
  - scenario: train
    seed: 10428
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.14120231138659134
    best_fixed_cost: 0.14121871138678208
  - scenario: train
    seed: 10429
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.6231596710500587
    best_fixed_cost: 1.6232220804991837
  - scenario: train
    seed: 10430
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.9546674199269299
    best_fixed_cost: 0.9546794397687989
  - scenario: train
    seed: 10431
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.8525147207333021
    best_fixed_cost: 1.8525147207333021
  - scenario: train
    seed: 10432
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.0311996166654245
    best_fixed_cost: 3.0312156043079588
  - scenario: train
    seed: 10433
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.0647344122583644
    best_fixed_cost: 1.0656066114970806
  - scenario: train
    seed: 10434
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.09869262674979795
    best_fixed_cost: 0.09918151769703039
  - scenario: train
    seed: 10435
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.035419874985875566
    best_fixed_cost: 0.0354362749860663
  - scenario: train
    seed: 10436
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.0228538074573637
    best_fixed_cost: 2.022895047237381
  - scenario: train
    seed: 10437
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.7996217612301
    best_fixed_cost: 2.7997151003704315
  - scenario: train
    seed: 10438
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.68045270771872
    best_fixed_cost: 2.68045270771872
  - scenario: train
    seed: 10439
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.2194191452985073
    best_fixed_cost: 1.4077745529668602
  - scenario: train
    seed: 10440
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.1657099209176436
    best_fixed_cost: 3.1658494107565076
  - scenario: train
    seed: 10441
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.5609764742383887
    best_fixed_cost: 2.5658635271886747
  - scenario: train
    seed: 10442
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.0708047230670013
    best_fixed_cost: 3.0708346221734986
  - scenario: train
    seed: 10443
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.456681537055444
    best_fixed_cost: 2.460729429658091
  - scenario: train
    seed: 10444
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.1105117595146416
    best_fixed_cost: 2.119483804265364
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.13889610466022992
    best_fixed_cost: 0.1389921932458504
  - scenario: train
    seed: 10446
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.9374463212780735
    best_fixed_cost: 2.9379060772631487
  - scenario: train
    seed: 10447
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 3.851131928613781
    best_fixed_cost: 3.85118067837029
  - scenario: train
    seed: 10448
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 2.2592739066151455
    best_fixed_cost: 2.2618659578987033
  - scenario: train
    seed: 10449
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.8452085813688918
    best_fixed_cost: 0.8452094212334667
  - scenario: train
    seed: 10450
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.3177007076433058
    best_fixed_cost: 0.3311360950252496
  - scenario: train
    seed: 10451
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.978473376066194
    best_fixed_cost: 1.031170344965374
  - scenario: train
    seed: 10452
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.34319924679887
    best_fixed_cost: 3.34319924679887
  - scenario: train
    seed: 10453
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.2980439232233491
    best_fixed_cost: 0.304767559394612
  - scenario: train
    seed: 10454
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.069804346486043
    best_fixed_cost: 2.082222907015756
  - scenario: train
    seed: 10455
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.0536663139697744
    best_fixed_cost: 1.055937055336014
  - scenario: train
    seed: 10456
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.46355822980527295
    best_fixed_cost: 0.5039396106738623
  - scenario: train
    seed: 10457
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.2881882047779691
    best_fixed_cost: 0.28819287479863404
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.03557204451196557
    best_fixed_cost: 0.035621651095969396
  - scenario: train
    seed: 10459
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.6502800106344989
    best_fixed_cost: 0.7096781267422921
  - scenario: train
    seed: 10460
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.4987242412814198
    best_fixed_cost: 0.5123309376222278
  - scenario: train
    seed: 10461
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 1.4844018251556002
    best_fixed_cost: 1.6096500462597905
  - scenario: train
    seed: 10462
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.3138741957236566
    best_fixed_cost: 2.3185562330414826
  - scenario: train
    seed: 10463
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.037504013857637165
    best_fixed_cost: 0.0375204138578279
  - scenario: train
    seed: 10464
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.621203750789842
    best_fixed_cost: 2.6212418443740964
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.1842680250202475
    best_fixed_cost: 0.19306436382343267
  - scenario: train
    seed: 10466
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.8769770827051953
    best_fixed_cost: 0.8874035914452896
  - scenario: train
    seed: 10467
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.21247008765416953
    best_fixed_cost: 0.21273624706889688
  - scenario: train
    seed: 10468
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.8076745677682661
    best_fixed_cost: 0.8416371877015904
  - scenario: train
    seed: 10469
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.0362252440006567
    best_fixed_cost: 1.0446185485340636
  - scenario: train
    seed: 10470
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.9574901447283697
    best_fixed_cost: 2.9575037044409753
  - scenario: train
    seed: 10471
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.259120551026492
    best_fixed_cost: 2.259173233662059
  - scenario: train
    seed: 10472
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015717438143121085
    best_fixed_cost: 0.01573383814331182
  - scenario: train
    seed: 10473
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02651033335528702
    best_fixed_cost: 0.026526733355477755
  - scenario: train
    seed: 10474
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.5412591422995701
    best_fixed_cost: 0.5557543629804618
  - scenario: train
    seed: 10475
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 1.0524332043014808
    best_fixed_cost: 1.0534104821169674
  - scenario: train
    seed: 10476
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.4306310412083407
    best_fixed_cost: 3.4306310412083407
  - scenario: train
    seed: 10477
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02119505714615328
    best_fixed_cost: 0.021211457146344016
  - scenario: train
    seed: 10478
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.04748650402589513
    best_fixed_cost: 0.04750290402608587
  - scenario: train
    seed: 10479
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.8705254850046619
    best_fixed_cost: 0.8975347622486428
  - scenario: train
    seed: 10480
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.08736259013191983
    best_fixed_cost: 0.08897683619152232
  - scenario: train
    seed: 10481
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.216870606072403
    best_fixed_cost: 1.2263306769739357
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.12749671374908655
    best_fixed_cost: 0.12777574674892075
  - scenario: train
    seed: 10483
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.15182293927854698
    best_fixed_cost: 0.1530660949812959
  - scenario: train
    seed: 10484
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.028731390193051636
    best_fixed_cost: 0.028747790193242372
  - scenario: train
    seed: 10485
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 1.514821289176878
    best_fixed_cost: 1.6815177462859174
  - scenario: train
    seed: 10486
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.3211583413621161
    best_fixed_cost: 0.3211583413621161
  - scenario: train
    seed: 10487
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.0164993106701847
    best_fixed_cost: 1.0960008902244098
  - scenario: train
    seed: 10488
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.08554344352565454
    best_fixed_cost: 0.08555984352584528
  - scenario: train
    seed: 10489
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.06769075222348608
    best_fixed_cost: 0.07275201356959263
  - scenario: train
    seed: 10490
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.045187584109913775
    best_fixed_cost: 0.04698710974787125
  - scenario: train
    seed: 10491
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.8197350001353843
    best_fixed_cost: 2.8197356304612886
  - scenario: train
    seed: 10492
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.4325127172911303
    best_fixed_cost: 1.432570200375842
  - scenario: train
    seed: 10493
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.10556679436090408
    best_fixed_cost: 0.11223919062642082
  - scenario: train
    seed: 10494
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.5376970718142073
    best_fixed_cost: 0.6007028980587623
  - scenario: train
    seed: 10495
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.2967889510369506
    best_fixed_cost: 1.3724306845507424
  - scenario: train
    seed: 10496
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.11002458437773271
    best_fixed_cost: 0.11004098437792345
  - scenario: train
    seed: 10497
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.2798394478383917
    best_fixed_cost: 2.279883228878219
  - scenario: train
    seed: 10498
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.6159190422969337
    best_fixed_cost: 0.6915288566011459
  - scenario: train
    seed: 10499
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.186229786280119
    best_fixed_cost: 2.1862599930986595
  open: false
- preference: 0.25
  oracle_const: 2.7660886639593
  best_fixed: 2.868810356030209
  ratio: 0.9641936275588976
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.04719222912221217
    best_fixed_cost: 0.050634307666210146
  - scenario: paper_fig7
    seed: 101
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.044681644838991015
    best_fixed_cost: 0.047817826625496336
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.056394802610268566
    best_fixed_cost: 0.06584522749370213
  - scenario: paper_fig7
    seed: 103
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.04631406618040731
    best_fixed_cost: 0.05070183977105649
  - scenario: paper_fig11
    seed: 100
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.0841621436560747
    best_fixed_cost: 2.9318790377505346
  - scenario: paper_fig11
    seed: 101
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.240250316989923
    best_fixed_cost: 2.9282878207534893
  - scenario: paper_fig11
    seed: 102
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 2.253414874012981
    best_fixed_cost: 2.942196931720334
  - scenario: paper_fig11
    seed: 103
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.0801226743711903
    best_fixed_cost: 2.9269377765993174
  - scenario: paper_fig12
    seed: 100
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.717162041834912
    best_fixed_cost: 2.72203553216818
  - scenario: paper_fig12
    seed: 101
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.7198018145484752
    best_fixed_cost: 2.7248509958910927
  - scenario: paper_fig12
    seed: 102
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 2.727752050035901
    best_fixed_cost: 2.7321704819249586
  - scenario: paper_fig12
    seed: 103
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.7023164820694987
    best_fixed_cost: 2.7065410188337276
  - scenario: paper_fig13
    seed: 100
    m_c: 100.0
    b_c: 3162277.660168379
    total_cost: 1.2779981427427407
    best_fixed_cost: 1.4228124195137608
  - scenario: paper_fig13
    seed: 101
    m_c: 100.0
    b_c: 3162277.660168379
    total_cost: 1.2808042190324127
    best_fixed_cost: 1.427758016666401
  - scenario: paper_fig13
    seed: 102
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 1.280502764553722
    best_fixed_cost: 1.4226665223416013
  - scenario: paper_fig13
    seed: 103
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 1.2725717446421856
    best_fixed_cost: 1.4111760874690795
  - scenario: paper_fig14
    seed: 100
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 3.261338636408585
    best_fixed_cost: 3.407613952873571
  - scenario: paper_fig14
    seed: 101
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 3.261275143019387
    best_fixed_cost: 3.4082891028395044
  - scenario: paper_fig14
    seed: 102
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 3.263970817553004
    best_fixed_cost: 3.411562750819335
  - scenario: paper_fig14
    seed: 103
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 3.258601275019286
    best_fixed_cost: 3.4082635449082077
  - scenario: train
    seed: 10000
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 4.505343870331816
    best_fixed_cost: 4.515131197004178
  - scenario: train
    seed: 10001
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 5.4865145953640555
    best_fixed_cost: 5.486525437186495
  - scenario: train
    seed: 10002
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 3.933090672113419
    best_fixed_cost: 4.061376998283366
  - scenario: train
    seed: 10003
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 2.003909731715313
    best_fixed_cost: 2.2143485867434407
  - scenario: train
    seed: 10004
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.18647102298216967
    best_fixed_cost: 0.18820672164173682
  - scenario: train
    seed: 10005
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.030413976673802273
    best_fixed_cost: 0.03308643996983943
  - scenario: train
    seed: 10006
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 10.43371056389505
    best_fixed_cost: 10.502287039316219
  - scenario: train
    seed: 10007
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.855905926550825
    best_fixed_cost: 2.860082241623021
  - scenario: train
    seed: 10008
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.7499560163945596
    best_fixed_cost: 5.802224947297762
  - scenario: train
    seed: 10009
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.4963173690794127
    best_fixed_cost: 1.9871865193580984
  - scenario: train
    seed: 10010
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 5.118922423152735
    best_fixed_cost: 5.118922423152735
  - scenario: train
    seed: 10011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.089016730119153
    best_fixed_cost: 3.1079538108742213
  - scenario: train
    seed: 10012
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 3.6014231392665907
    best_fixed_cost: 3.7613549370256045
  - scenario: train
    seed: 10013
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.035091605973261
    best_fixed_cost: 0.03509304169103003
  - scenario: train
    seed: 10014
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012531114443168094
    best_fixed_cost: 0.012539517221310121
  - scenario: train
    seed: 10015
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 7.852420860546211
    best_fixed_cost: 7.852498692852584
  - scenario: train
    seed: 10016
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.13187599701121974
    best_fixed_cost: 0.16888509268232813
  - scenario: train
    seed: 10017
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 5.5497703658290805
    best_fixed_cost: 5.5537102585421065
  - scenario: train
    seed: 10018
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.4439393107700825
    best_fixed_cost: 0.503826545815605
  - scenario: train
    seed: 10019
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.07208823149687067
    best_fixed_cost: 0.08142087688960235
  - scenario: train
    seed: 10020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.023369093933718627
    best_fixed_cost: 0.023377496711860655
  - scenario: train
    seed: 10021
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05966995686562061
    best_fixed_cost: 0.05967835964376264
  - scenario: train
    seed: 10022
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.2830141966254716
    best_fixed_cost: 1.2833981114008997
  - scenario: train
    seed: 10023
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.729624662532313
    best_fixed_cost: 6.751088500328732
  - scenario: train
    seed: 10024
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 3.5631225462876537
    best_fixed_cost: 3.579556155767243
  - scenario: train
    seed: 10025
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.03633971642576768
    best_fixed_cost: 0.04006822346962258
  - scenario: train
    seed: 10026
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 1.3690373710152417
    best_fixed_cost: 1.5125661742009846
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.2688713376712544
    best_fixed_cost: 0.2691337216211697
  - scenario: train
    seed: 10028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.022996571392117672
    best_fixed_cost: 0.0230049741702597
  - scenario: train
    seed: 10029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012308099077198464
    best_fixed_cost: 0.012316501855340492
  - scenario: train
    seed: 10030
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.6417073362313968
    best_fixed_cost: 1.6417073362313968
  - scenario: train
    seed: 10031
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.038330461047069865
    best_fixed_cost: 0.03833886382521189
  - scenario: train
    seed: 10032
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.6397521682127918
    best_fixed_cost: 0.6416336136734399
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.015952033720330237
    best_fixed_cost: 0.01819167835184012
  - scenario: train
    seed: 10034
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 3.6056928695054586
    best_fixed_cost: 3.94249240922588
  - scenario: train
    seed: 10035
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.523546466622816
    best_fixed_cost: 6.583489274531795
  - scenario: train
    seed: 10036
    m_c: 31622.776601683792
    b_c: 3162277.660168379
    total_cost: 3.625839120136338
    best_fixed_cost: 3.773776344474448
  - scenario: train
    seed: 10037
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 4.797978636723228
    best_fixed_cost: 4.798993310698408
  - scenario: train
    seed: 10038
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.4796047519858897
    best_fixed_cost: 2.6819267620970884
  - scenario: train
    seed: 10039
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.12060560005184401
    best_fixed_cost: 0.12148336387082057
  - scenario: train
    seed: 10040
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 10.631885565097653
    best_fixed_cost: 10.67067008951756
  - scenario: train
    seed: 10041
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 6.853823562211711
    best_fixed_cost: 7.0429532786122495
  - scenario: train
    seed: 10042
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.1675086376359056
    best_fixed_cost: 1.185597636072354
  - scenario: train
    seed: 10043
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 8.37669254500243
    best_fixed_cost: 8.486387993348899
  - scenario: train
    seed: 10044
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 6.779154208932959
    best_fixed_cost: 8.486794503156904
  - scenario: train
    seed: 10045
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.261481070851217
    best_fixed_cost: 5.273092323751466
  - scenario: train
    seed: 10046
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.5392402741879252
    best_fixed_cost: 0.5922331662911512
  - scenario: train
    seed: 10047
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.5504874664860935
    best_fixed_cost: 1.6326228877722733
  - scenario: train
    seed: 10048
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.7224922438130514
    best_fixed_cost: 2.7954288716278177
  - scenario: train
    seed: 10049
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.8623229497105065
    best_fixed_cost: 0.972934001655229
  - scenario: train
    seed: 10050
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 6.168827113972917
    best_fixed_cost: 6.16894769369178
  - scenario: train
    seed: 10051
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.05336428390114653
    best_fixed_cost: 0.05518824808457822
  - scenario: train
    seed: 10052
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.6097894913491944
    best_fixed_cost: 0.7581741899352475
  - scenario: train
    seed: 10053
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 10.292828680226004
    best_fixed_cost: 10.316274036487714
  - scenario: train
    seed: 10054
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 3.2764062327301984
    best_fixed_cost: 3.863589917317585
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.08640365558810414
    best_fixed_cost: 0.08674696706918406
  - scenario: train
    seed: 10056
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.24200251316514748
    best_fixed_cost: 0.2468966132538267
  - scenario: train
    seed: 10057
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.0551772626619622
    best_fixed_cost: 1.1290403304172998
  - scenario: train
    seed: 10058
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.2232045262789764
    best_fixed_cost: 2.2232228832554157
  - scenario: train
    seed: 10059
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 3.350737612961069
    best_fixed_cost: 4.715209867100609
  - scenario: train
    seed: 10060
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.12199855664897576
    best_fixed_cost: 0.18080849930913576
  - scenario: train
    seed: 10061
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.7438604084622958
    best_fixed_cost: 0.8295493023335749
  - scenario: train
    seed: 10062
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 4.648025151085322
    best_fixed_cost: 4.677410367658117
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.13411940144172502
    best_fixed_cost: 0.13437136045711723
  - scenario: train
    seed: 10064
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.6241600227625806
    best_fixed_cost: 1.0469214079804896
  - scenario: train
    seed: 10065
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.10149061601406756
    best_fixed_cost: 0.10149901879220959
  - scenario: train
    seed: 10066
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.425646363785978
    best_fixed_cost: 2.4266913697751904
  - scenario: train
    seed: 10067
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.549943227922292
    best_fixed_cost: 6.559694364566381
  - scenario: train
    seed: 10068
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.5077051313418294
    best_fixed_cost: 0.5729599315300623
  - scenario: train
    seed: 10069
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.535306306350361
    best_fixed_cost: 7.572932549670538
  - scenario: train
    seed: 10070
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01701463517857063
    best_fixed_cost: 0.01702303795671266
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.3615140014435236
    best_fixed_cost: 0.4634253250212317
  - scenario: train
    seed: 10072
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.242245636171473
    best_fixed_cost: 1.2425112551476967
  - scenario: train
    seed: 10073
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.885126113317224
    best_fixed_cost: 7.952404882689982
  - scenario: train
    seed: 10074
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.8050004731872
    best_fixed_cost: 3.663498823323966
  - scenario: train
    seed: 10075
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.04360881645908143
    best_fixed_cost: 0.04586696200227382
  - scenario: train
    seed: 10076
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.7762993650986634
    best_fixed_cost: 1.887983941840056
  - scenario: train
    seed: 10077
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 5.890922699135996
    best_fixed_cost: 5.8911368336192975
  - scenario: train
    seed: 10078
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.303218687098361
    best_fixed_cost: 7.338299147961912
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.017083349239065414
    best_fixed_cost: 0.017192360237122117
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.05872058093941006
    best_fixed_cost: 0.07310855440591094
  - scenario: train
    seed: 10081
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.5520039223034832
    best_fixed_cost: 1.554944227921084
  - scenario: train
    seed: 10082
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 5.600088095634979
    best_fixed_cost: 5.614656132142965
  - scenario: train
    seed: 10083
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 2.7063862182060086
    best_fixed_cost: 2.7110117380496517
  - scenario: train
    seed: 10084
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012840200564984645
    best_fixed_cost: 0.012848603343126673
  - scenario: train
    seed: 10085
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.03993948345409445
    best_fixed_cost: 0.04004396726145198
  - scenario: train
    seed: 10086
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 2.8322434003423993
    best_fixed_cost: 2.8322734204393716
  - scenario: train
    seed: 10087
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06769847632322984
    best_fixed_cost: 0.06770687910137187
  - scenario: train
    seed: 10088
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 4.637364454037047
    best_fixed_cost: 4.765589818244062
  - scenario: train
    seed: 10089
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.021266977327661758
    best_fixed_cost: 0.021291057530774832
  - scenario: train
    seed: 10090
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 2.065514236369418
    best_fixed_cost: 2.2649148239766475
  - scenario: train
    seed: 10091
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.17193149006312228
    best_fixed_cost: 0.17240546712902702
  - scenario: train
    seed: 10092
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.32848711839869726
    best_fixed_cost: 0.3310598405163304
  - scenario: train
    seed: 10093
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.521828560927868
    best_fixed_cost: 5.537481643045833
  - scenario: train
    seed: 10094
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.12298569907223504
    best_fixed_cost: 0.12325962613230457
  - scenario: train
    seed: 10095
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.438023563732626
    best_fixed_cost: 3.450633779038118
  - scenario: train
    seed: 10096
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 3.9904221339685035
    best_fixed_cost: 3.9904221339685035
  - scenario: train
    seed: 10097
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.2170190641182198
    best_fixed_cost: 0.2178905565217915
  - scenario: train
    seed: 10098
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 4.104770391782725
    best_fixed_cost: 4.351165704109367
  - scenario: train
    seed: 10099
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.331248871743527
    best_fixed_cost: 3.3344550432061646
  - scenario: train
    seed: 10100
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.611318271835838
    best_fixed_cost: 7.6317643389952945
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.06608932916185024
    best_fixed_cost: 0.06627414233243292
  - scenario: train
    seed: 10102
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 4.4930077148686545
    best_fixed_cost: 4.563368495267195
  - scenario: train
    seed: 10103
    m_c: 10.0
    b_c: 5623.413251903491
    total_cost: 0.9225414030118466
    best_fixed_cost: 1.0691459884963717
  - scenario: train
    seed: 10104
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.499888345631956
    best_fixed_cost: 3.5037181145650127
  - scenario: train
    seed: 10105
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.17498306978229028
    best_fixed_cost: 0.17499147256043232
  - scenario: train
    seed: 10106
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 6.316531603478486
    best_fixed_cost: 6.346078365747821
  - scenario: train
    seed: 10107
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 5.384184389488229
    best_fixed_cost: 5.385583256702342
  - scenario: train
    seed: 10108
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 2.0679789532270494
    best_fixed_cost: 2.337356147264269
  - scenario: train
    seed: 10109
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.7064625215602622
    best_fixed_cost: 1.720764346348487
  - scenario: train
    seed: 10110
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.04523894761037728
    best_fixed_cost: 0.045247350388519306
  - scenario: train
    seed: 10111
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.09421795219512112
    best_fixed_cost: 0.09763074858804587
  - scenario: train
    seed: 10112
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.80491137857265
    best_fixed_cost: 6.905701043626192
  - scenario: train
    seed: 10113
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 2.8100557893340024
    best_fixed_cost: 2.813348229002887
  - scenario: train
    seed: 10114
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03150986864295967
    best_fixed_cost: 0.031518271421101696
  - scenario: train
    seed: 10115
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 2.730687368340196
    best_fixed_cost: 2.7306873924148594
  - scenario: train
    seed: 10116
    m_c: 3162.2776601683795
    b_c: 100000.0
    total_cost: 6.411932352204306
    best_fixed_cost: 7.485855231707986
  - scenario: train
    seed: 10117
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.3585840739060984
    best_fixed_cost: 0.3628366174097476
  - scenario: train
    seed: 10118
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.696413984989763
    best_fixed_cost: 2.6987198798365513
  - scenario: train
    seed: 10119
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.74732913557686
    best_fixed_cost: 5.888213672812649
  - scenario: train
    seed: 10120
    m_c: 1000.0
    b_c: 56234.13251903491
    total_cost: 0.5878541843766161
    best_fixed_cost: 0.6815306292717456
  - scenario: train
    seed: 10121
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.24075409191808025
    best_fixed_cost: 0.2658500734517561
  - scenario: train
    seed: 10122
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 7.023587977027907
    best_fixed_cost: 7.025838316004032
  - scenario: train
    seed: 10123
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.2607997653668227
    best_fixed_cost: 0.3094325751912211
  - scenario: train
    seed: 10124
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.973331158319298
    best_fixed_cost: 6.089116026817611
  - scenario: train
    seed: 10125
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.22946006789428178
    best_fixed_cost: 0.4746565012109165
  - scenario: train
    seed: 10126
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.20818850444946793
    best_fixed_cost: 0.20835301898307895
  - scenario: train
    seed: 10127
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.13481248826518538
    best_fixed_cost: 0.22650333082971655
  - scenario: train
    seed: 10128
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.39633106279441
    best_fixed_cost: 5.398934286148646
  - scenario: train
    seed: 10129
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 3.028877048665289
    best_fixed_cost: 3.038466172390121
  - scenario: train
    seed: 10130
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 3.8358182516109824
    best_fixed_cost: 3.974823568714216
  - scenario: train
    seed: 10131
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.25313349394136003
    best_fixed_cost: 0.2716396022844451
  - scenario: train
    seed: 10132
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.08231907765893179
    best_fixed_cost: 0.08264318442564772
  - scenario: train
    seed: 10133
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 4.627695085497566
    best_fixed_cost: 4.627702853373774
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.02850622802594656
    best_fixed_cost: 0.028596490349363648
  - scenario: train
    seed: 10135
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 6.329493336144156
    best_fixed_cost: 6.329508066342535
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.07626877057991806
    best_fixed_cost: 0.0765504841467004
  - scenario: train
    seed: 10137
    m_c: 100000.0
    b_c: 100.0
    total_cost: 0.41545092592150845
    best_fixed_cost: 0.793087420453018
  - scenario: train
    seed: 10138
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.04727073905218745
    best_fixed_cost: 0.04824054029142171
  - scenario: train
    seed: 10139
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 1.1434275730808632
    best_fixed_cost: 1.860916913650154
  - scenario: train
    seed: 10140
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.4684429226908695
    best_fixed_cost: 1.4740853892858146
  - scenario: train
    seed: 10141
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 6.048588273950496
    best_fixed_cost: 6.049994325760414
  - scenario: train
    seed: 10142
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.884758594378252
    best_fixed_cost: 3.8895795416901815
  - scenario: train
    seed: 10143
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.17624349918586465
    best_fixed_cost: 0.1775527626248158
  - scenario: train
    seed: 10144
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.024250657476751848
    best_fixed_cost: 0.024259060254893876
  - scenario: train
    seed: 10145
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 6.486981279136889
    best_fixed_cost: 6.5598436811185685
  - scenario: train
    seed: 10146
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 3.8579327876308547
    best_fixed_cost: 3.875436639830571
  - scenario: train
    seed: 10147
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 3.9660695488996742
    best_fixed_cost: 3.9660695488996742
  - scenario: train
    seed: 10148
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 4.6765884217636176
    best_fixed_cost: 4.676600424647489
  - scenario: train
    seed: 10149
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.13985870323634
    best_fixed_cost: 2.1441993701741815
  - scenario: train
    seed: 10150
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.6199511206752645
    best_fixed_cost: 0.6233173764349114
  - scenario: train
    seed: 10151
    m_c: 1000.0
    b_c: 100.0
    total_cost: 0.05578993028401596
    best_fixed_cost: 0.0664037259424008
  - scenario: train
    seed: 10152
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03994153209865104
    best_fixed_cost: 0.03994993487679307
  - scenario: train
    seed: 10153
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 3.2496675830991664
    best_fixed_cost: 3.3928508794858128
  - scenario: train
    seed: 10154
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.137810727957955
    best_fixed_cost: 7.190506776561103
  - scenario: train
    seed: 10155
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 10.281066548818032
    best_fixed_cost: 10.394700485135099
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.01878121854081301
    best_fixed_cost: 0.01899396069497441
  - scenario: train
    seed: 10157
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 5.050929359850499
    best_fixed_cost: 5.061311023471624
  - scenario: train
    seed: 10158
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 3.6352698715809715
    best_fixed_cost: 3.757454015305918
  - scenario: train
    seed: 10159
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.026257399266213354
    best_fixed_cost: 0.026265802044355382
  - scenario: train
    seed: 10160
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 2.3368906876413504
    best_fixed_cost: 2.46147939458141
  - scenario: train
    seed: 10161
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.2198258571788285
    best_fixed_cost: 7.254122942285434
  - scenario: train
    seed: 10162
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 3.268163354713785
    best_fixed_cost: 3.4032237576815945
  - scenario: train
    seed: 10163
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.301788380958873
    best_fixed_cost: 7.303345451314891
  - scenario: train
    seed: 10164
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.06779468342880257
    best_fixed_cost: 0.06789555930841171
  - scenario: train
    seed: 10165
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.123022385939696
    best_fixed_cost: 0.12329513902032195
  - scenario: train
    seed: 10166
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 5.374711336739041
    best_fixed_cost: 5.383028420280557
  - scenario: train
    seed: 10167
    m_c: 100.0
    b_c: 3162277.660168379
    total_cost: 2.2127910945115175
    best_fixed_cost: 2.41627524755394
  - scenario: train
    seed: 10168
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.0091567662009298
    best_fixed_cost: 2.3344393515160062
  - scenario: train
    seed: 10169
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 4.350284008823484
    best_fixed_cost: 4.37511396976868
  - scenario: train
    seed: 10170
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 7.536873105334248
    best_fixed_cost: 7.5573863220342306
  - scenario: train
    seed: 10171
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.05234926299220571
    best_fixed_cost: 0.05249102169161748
  - scenario: train
    seed: 10172
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.4563148559734564
    best_fixed_cost: 6.462300479058831
  - scenario: train
    seed: 10173
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 1.914154279425658
    best_fixed_cost: 1.9141588591437095
  - scenario: train
    seed: 10174
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 4.552324125674774
    best_fixed_cost: 4.613249541047663
  - scenario: train
    seed: 10175
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.856781080978484
    best_fixed_cost: 6.864440052598726
  - scenario: train
    seed: 10176
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.14862262309274174
    best_fixed_cost: 0.17273765855479753
  - scenario: train
    seed: 10177
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.022213180540467944
    best_fixed_cost: 0.02222158331860997
  - scenario: train
    seed: 10178
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.230131089321494
    best_fixed_cost: 5.243582207530505
  - scenario: train
    seed: 10179
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.87750374179569
    best_fixed_cost: 6.915365964920591
  - scenario: train
    seed: 10180
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 4.904834307619194
    best_fixed_cost: 4.92483403808012
  - scenario: train
    seed: 10181
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02689544395473919
    best_fixed_cost: 0.026903846732881216
  - scenario: train
    seed: 10182
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.2479308694553
    best_fixed_cost: 6.417110447688014
  - scenario: train
    seed: 10183
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2770885131102995
    best_fixed_cost: 0.27969976416064074
  - scenario: train
    seed: 10184
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.18340743003239746
    best_fixed_cost: 0.2523325743742211
  - scenario: train
    seed: 10185
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.048491082024231545
    best_fixed_cost: 0.04934631555101315
  - scenario: train
    seed: 10186
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.18418851202118913
    best_fixed_cost: 0.18419691479933117
  - scenario: train
    seed: 10187
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 6.223163966108212
    best_fixed_cost: 6.270226315486366
  - scenario: train
    seed: 10188
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.3103319245957364
    best_fixed_cost: 0.31225910140597585
  - scenario: train
    seed: 10189
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 6.934118063327229
    best_fixed_cost: 6.935434085930999
  - scenario: train
    seed: 10190
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 5.581394447011484
    best_fixed_cost: 5.581394447011484
  - scenario: train
    seed: 10191
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.522727381269774
    best_fixed_cost: 4.5325063401930725
  - scenario: train
    seed: 10192
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 3.3404173266190926
    best_fixed_cost: 4.8937155200671345
  - scenario: train
    seed: 10193
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.366778683071475
    best_fixed_cost: 2.7004211624609322
  - scenario: train
    seed: 10194
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.9154422127050081
    best_fixed_cost: 0.9194152579726687
  - scenario: train
    seed: 10195
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.0827641812458967
    best_fixed_cost: 0.0828649911907493
  - scenario: train
    seed: 10196
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.11555391830468148
    best_fixed_cost: 0.13099588788843397
  - scenario: train
    seed: 10197
    m_c: 100.0
    b_c: 3162277.660168379
    total_cost: 1.0491524659543732
    best_fixed_cost: 1.0892004658585277
  - scenario: train
    seed: 10198
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03980000242171338
    best_fixed_cost: 0.03980840519985541
  - scenario: train
    seed: 10199
    m_c: 316.2277660168379
    b_c: 17782.794100389227
    total_cost: 1.4389560075452235
    best_fixed_cost: 1.9200039547904992
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.12332012822737137
    best_fixed_cost: 0.13857713901906998
  - scenario: train
    seed: 10201
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.5009566194782039
    best_fixed_cost: 0.525652812706879
  - scenario: train
    seed: 10202
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.464989457307333
    best_fixed_cost: 4.465743324589746
  - scenario: train
    seed: 10203
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1541958843715171
    best_fixed_cost: 0.15420428714965914
  - scenario: train
    seed: 10204
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 2.3646338494805037
    best_fixed_cost: 2.6999514851849904
  - scenario: train
    seed: 10205
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 6.460907132507848
    best_fixed_cost: 6.460926636026913
  - scenario: train
    seed: 10206
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 5.516902130529629
    best_fixed_cost: 5.546024282127712
  - scenario: train
    seed: 10207
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.785119067516237
    best_fixed_cost: 6.792410823900565
  - scenario: train
    seed: 10208
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 8.94929697858005
    best_fixed_cost: 8.958648302985381
  - scenario: train
    seed: 10209
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.471260008779937
    best_fixed_cost: 6.494966952039257
  - scenario: train
    seed: 10210
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.225345372216473
    best_fixed_cost: 7.316688039106091
  - scenario: train
    seed: 10211
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 3.8400813925480826
    best_fixed_cost: 3.8575277048452326
  - scenario: train
    seed: 10212
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 5.5515539931678335
    best_fixed_cost: 5.5515539931678335
  - scenario: train
    seed: 10213
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.5765996916164551
    best_fixed_cost: 0.7405224049843019
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.4016854836465093
    best_fixed_cost: 0.6811694396572577
  - scenario: train
    seed: 10215
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.22659932246001813
    best_fixed_cost: 0.35485117426368346
  - scenario: train
    seed: 10216
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 10.301072224267777
    best_fixed_cost: 10.301688339332191
  - scenario: train
    seed: 10217
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.38916526552149716
    best_fixed_cost: 0.4604143019945194
  - scenario: train
    seed: 10218
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.35603569610302344
    best_fixed_cost: 0.42105379829387235
  - scenario: train
    seed: 10219
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.6366232966775702
    best_fixed_cost: 4.1896136973441545
  - scenario: train
    seed: 10220
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.093492982162231
    best_fixed_cost: 7.097757928195207
  - scenario: train
    seed: 10221
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.495028548540198
    best_fixed_cost: 2.500349565438913
  - scenario: train
    seed: 10222
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 5.90689935553093
    best_fixed_cost: 6.0282264040244735
  - scenario: train
    seed: 10223
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01489489350016784
    best_fixed_cost: 0.014903296278309868
  - scenario: train
    seed: 10224
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 3.5433357812130013
    best_fixed_cost: 3.9332332097043006
  - scenario: train
    seed: 10225
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 6.529952264448029
    best_fixed_cost: 6.5302840541541345
  - scenario: train
    seed: 10226
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02897364364228684
    best_fixed_cost: 0.028982046420428866
  - scenario: train
    seed: 10227
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 5.334031965100631
    best_fixed_cost: 5.334033620242845
  - scenario: train
    seed: 10228
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.713137158146449
    best_fixed_cost: 6.733056122685498
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.16679056549494142
    best_fixed_cost: 0.1676498016224166
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.032359482147716716
    best_fixed_cost: 0.03252905604668077
  - scenario: train
    seed: 10231
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.2982917886625134
    best_fixed_cost: 1.5306269497812122
  - scenario: train
    seed: 10232
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.2400312887317675
    best_fixed_cost: 5.2412092572833915
  - scenario: train
    seed: 10233
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.7563773455041706
    best_fixed_cost: 0.7563773455041706
  - scenario: train
    seed: 10234
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.8271444922328144
    best_fixed_cost: 1.8357338827711862
  - scenario: train
    seed: 10235
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.6176129357828177
    best_fixed_cost: 2.65231512824424
  - scenario: train
    seed: 10236
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.820012118156035
    best_fixed_cost: 2.837371826979472
  - scenario: train
    seed: 10237
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 5.459441184037888
    best_fixed_cost: 5.463532495978632
  - scenario: train
    seed: 10238
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.037911136320206734
    best_fixed_cost: 0.03950782601239746
  - scenario: train
    seed: 10239
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.23065732512395548
    best_fixed_cost: 0.23179759847254608
  - scenario: train
    seed: 10240
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.2372541881342357
    best_fixed_cost: 0.2509634243811784
  - scenario: train
    seed: 10241
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.8282426836481664
    best_fixed_cost: 2.0619099292163257
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.022239417276928835
    best_fixed_cost: 0.022279433247352654
  - scenario: train
    seed: 10243
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.1546536921962599
    best_fixed_cost: 0.15522869087828153
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.02385800437314104
    best_fixed_cost: 0.0239112188722468
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.0377883025191343
    best_fixed_cost: 0.037856907083112304
  - scenario: train
    seed: 10246
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.155199385811121
    best_fixed_cost: 1.3106830065313344
  - scenario: train
    seed: 10247
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.0112685309278835
    best_fixed_cost: 1.1713657174697631
  - scenario: train
    seed: 10248
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.36552389189382994
    best_fixed_cost: 0.6411928284559775
  - scenario: train
    seed: 10249
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.028905408701871763
    best_fixed_cost: 0.02891381148001379
  - scenario: train
    seed: 10250
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.7923054458561883
    best_fixed_cost: 0.8083678169222902
  - scenario: train
    seed: 10251
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 4.40281483931188
    best_fixed_cost: 4.497818180817744
  - scenario: train
    seed: 10252
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.24277966163384684
    best_fixed_cost: 0.38069850571031083
  - scenario: train
    seed: 10253
    m_c: 316.2277660168379
    b_c: 17782.794100389227
    total_cost: 0.4671398394490979
    best_fixed_cost: 1.185632483779574
  - scenario: train
    seed: 10254
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 3.353500017250587
    best_fixed_cost: 3.5124491653310597
  - scenario: train
    seed: 10255
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.10094904934065967
    best_fixed_cost: 0.1009574521188017
  - scenario: train
    seed: 10256
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 3.2491153506039065
    best_fixed_cost: 3.249812308022071
  - scenario: train
    seed: 10257
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.172800647299005
    best_fixed_cost: 7.179184708644436
  - scenario: train
    seed: 10258
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.3123512593690947
    best_fixed_cost: 1.4083394345580051
  - scenario: train
    seed: 10259
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 9.752792236529862
    best_fixed_cost: 9.756742139343595
  - scenario: train
    seed: 10260
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.625642468688469
    best_fixed_cost: 7.631246055682586
  - scenario: train
    seed: 10261
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.827107832772959
    best_fixed_cost: 2.827211452537664
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.4662454411405717
    best_fixed_cost: 0.5907520012731997
  - scenario: train
    seed: 10263
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.013051285740173198
    best_fixed_cost: 0.013059688518315226
  - scenario: train
    seed: 10264
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 5.762066049678287
    best_fixed_cost: 5.853874690649648
  - scenario: train
    seed: 10265
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.01894185906102597
    best_fixed_cost: 0.01901790159403028
  - scenario: train
    seed: 10266
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.7309020455508537
    best_fixed_cost: 2.752500066665852
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.14204523332703137
    best_fixed_cost: 0.14268698964729146
  - scenario: train
    seed: 10268
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 6.534018271471364
    best_fixed_cost: 6.5340862186955615
  - scenario: train
    seed: 10269
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 9.081679430537607
    best_fixed_cost: 9.146652506062514
  - scenario: train
    seed: 10270
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.2601239774372193
    best_fixed_cost: 0.2671045087291425
  - scenario: train
    seed: 10271
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.966345692434544
    best_fixed_cost: 6.998642148866073
  - scenario: train
    seed: 10272
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.8911504315473647
    best_fixed_cost: 0.8934828632817573
  - scenario: train
    seed: 10273
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 4.925576469393694
    best_fixed_cost: 4.93351188899305
  - scenario: train
    seed: 10274
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.012269646758427387
    best_fixed_cost: 0.012269927424817785
  - scenario: train
    seed: 10275
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.024070844961489427
    best_fixed_cost: 0.024934390536770785
  - scenario: train
    seed: 10276
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.5742226203628373
    best_fixed_cost: 3.585303459317755
  - scenario: train
    seed: 10277
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.6796400801201012
    best_fixed_cost: 0.6878301978569018
  - scenario: train
    seed: 10278
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.052018517684727636
    best_fixed_cost: 0.052026920462869664
  - scenario: train
    seed: 10279
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.4900125183753251
    best_fixed_cost: 0.5165616938289849
  - scenario: train
    seed: 10280
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 10.241012208535938
    best_fixed_cost: 10.264332100480768
  - scenario: train
    seed: 10281
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.279093270163356
    best_fixed_cost: 1.2865883482560938
  - scenario: train
    seed: 10282
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.15674421268410876
    best_fixed_cost: 0.19794812909155898
  - scenario: train
    seed: 10283
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05556848262468113
    best_fixed_cost: 0.055576885402823156
  - scenario: train
    seed: 10284
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.1482862765508155
    best_fixed_cost: 0.14854898225712945
  - scenario: train
    seed: 10285
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.5789289900586849
    best_fixed_cost: 0.8769265893270648
  - scenario: train
    seed: 10286
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 1.3495867634839451
    best_fixed_cost: 1.3958400063679077
  - scenario: train
    seed: 10287
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 1.940796751475412
    best_fixed_cost: 2.145461892362307
  - scenario: train
    seed: 10288
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.04222295996876771
    best_fixed_cost: 0.04225311303177383
  - scenario: train
    seed: 10289
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.020523455532961844
    best_fixed_cost: 0.020531858311103872
  - scenario: train
    seed: 10290
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.14652864651960376
    best_fixed_cost: 0.1465370492977458
  - scenario: train
    seed: 10291
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.373427490098973
    best_fixed_cost: 6.376538561771745
  - scenario: train
    seed: 10292
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.8169197195966118
    best_fixed_cost: 0.9500609742539048
  - scenario: train
    seed: 10293
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 4.857568232290893
    best_fixed_cost: 4.883817552078498
  - scenario: train
    seed: 10294
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 8.579415977203585
    best_fixed_cost: 8.596232963088303
  - scenario: train
    seed: 10295
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.054939538085704
    best_fixed_cost: 7.300644210118895
  - scenario: train
    seed: 10296
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.049082663581066305
    best_fixed_cost: 0.060534931533655176
  - scenario: train
    seed: 10297
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 2.0526649598265094
    best_fixed_cost: 2.127381081670461
  - scenario: train
    seed: 10298
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 6.3817280256291875
    best_fixed_cost: 6.381767629154523
  - scenario: train
    seed: 10299
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.8943416061669024
    best_fixed_cost: 0.8978400797047031
  - scenario: train
    seed: 10300
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.115708930310097
    best_fixed_cost: 7.128385751008767
  - scenario: train
    seed: 10301
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.84354945522777
    best_fixed_cost: 4.871849745375561
  - scenario: train
    seed: 10302
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.21237729538331
    best_fixed_cost: 5.263049457433849
  - scenario: train
    seed: 10303
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.538801470911703
    best_fixed_cost: 4.570577117020347
  - scenario: train
    seed: 10304
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 3.488743363474112
    best_fixed_cost: 4.770625313684708
  - scenario: train
    seed: 10305
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.34870658898400353
    best_fixed_cost: 0.356750649505344
  - scenario: train
    seed: 10306
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.277035692073432
    best_fixed_cost: 2.2804612411403067
  - scenario: train
    seed: 10307
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.10365621520248083
    best_fixed_cost: 0.1133788217953715
  - scenario: train
    seed: 10308
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.052336972593341274
    best_fixed_cost: 0.05238394287477673
  - scenario: train
    seed: 10309
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 5.524943488545462
    best_fixed_cost: 6.046467665067807
  - scenario: train
    seed: 10310
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.862311204852225
    best_fixed_cost: 7.885279623629669
  - scenario: train
    seed: 10311
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.014078986000965289
    best_fixed_cost: 0.014087388779107316
  - scenario: train
    seed: 10312
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.05816464962059101
    best_fixed_cost: 0.062337162401627344
  - scenario: train
    seed: 10313
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1184903674889542
    best_fixed_cost: 0.11849877026709622
  - scenario: train
    seed: 10314
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.9913953612818056
    best_fixed_cost: 4.389139937434572
  - scenario: train
    seed: 10315
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.294122099514511
    best_fixed_cost: 6.319068706460234
  - scenario: train
    seed: 10316
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 8.835374908942955
    best_fixed_cost: 8.851923470438452
  - scenario: train
    seed: 10317
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.18980244897194007
    best_fixed_cost: 0.2065963366746131
  - scenario: train
    seed: 10318
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 5.500932836195696
    best_fixed_cost: 5.85700446374095
  - scenario: train
    seed: 10319
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 8.358585846851206
    best_fixed_cost: 8.380248784171838
  - scenario: train
    seed: 10320
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.3290269501393441
    best_fixed_cost: 1.3364071058167755
  - scenario: train
    seed: 10321
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.304080694537611
    best_fixed_cost: 6.500180526580527
  - scenario: train
    seed: 10322
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.5734084158450194
    best_fixed_cost: 7.573630853374955
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.08168222120147269
    best_fixed_cost: 0.0818982321606338
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.08627222440659557
    best_fixed_cost: 0.08669884008189624
  - scenario: train
    seed: 10325
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05486649815715984
    best_fixed_cost: 0.05487490093530187
  - scenario: train
    seed: 10326
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 4.811170201726117
    best_fixed_cost: 4.8395559241317425
  - scenario: train
    seed: 10327
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.546025123251715
    best_fixed_cost: 5.56227122685075
  - scenario: train
    seed: 10328
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 6.291910219789551
    best_fixed_cost: 6.356668103375251
  - scenario: train
    seed: 10329
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 1.1979734397849127
    best_fixed_cost: 1.2364231680224915
  - scenario: train
    seed: 10330
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 4.470733258735467
    best_fixed_cost: 4.478403579926941
  - scenario: train
    seed: 10331
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.08762655263369235
    best_fixed_cost: 0.08943979525660044
  - scenario: train
    seed: 10332
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.07891250343811053
    best_fixed_cost: 0.0789127207348953
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.12170557574067073
    best_fixed_cost: 0.12238002249215578
  - scenario: train
    seed: 10334
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.9834474683080183
    best_fixed_cost: 2.1687192515766776
  - scenario: train
    seed: 10335
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 7.521980476673981
    best_fixed_cost: 7.522027504689957
  - scenario: train
    seed: 10336
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 8.17392958316777
    best_fixed_cost: 8.196515539455675
  - scenario: train
    seed: 10337
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 3.443513169085145
    best_fixed_cost: 3.5139139089190587
  - scenario: train
    seed: 10338
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.41384946657197025
    best_fixed_cost: 0.5843896585940258
  - scenario: train
    seed: 10339
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.700312693527888
    best_fixed_cost: 0.7483785519207428
  - scenario: train
    seed: 10340
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 7.811800261574721
    best_fixed_cost: 7.840337716129486
  - scenario: train
    seed: 10341
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.42772697379448116
    best_fixed_cost: 0.4293938325089579
  - scenario: train
    seed: 10342
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.02253146989460399
    best_fixed_cost: 0.02276276843772431
  - scenario: train
    seed: 10343
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 4.064321563667428
    best_fixed_cost: 4.065825959894561
  - scenario: train
    seed: 10344
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.770772291436855
    best_fixed_cost: 6.088138924796195
  - scenario: train
    seed: 10345
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 3.2534989356207236
    best_fixed_cost: 3.3399701950759244
  - scenario: train
    seed: 10346
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.408841908631111
    best_fixed_cost: 7.445293922047228
  - scenario: train
    seed: 10347
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 6.381232913296437
    best_fixed_cost: 6.388466540299221
  - scenario: train
    seed: 10348
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 5.2438122116799475
    best_fixed_cost: 5.270480335963664
  - scenario: train
    seed: 10349
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.38242185761221126
    best_fixed_cost: 0.38242185761221126
  - scenario: train
    seed: 10350
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 9.704497685521789
    best_fixed_cost: 9.742229866802248
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.025767102716889572
    best_fixed_cost: 0.028601923612306374
  - scenario: train
    seed: 10352
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.08738791219053835
    best_fixed_cost: 0.08739631496868037
  - scenario: train
    seed: 10353
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.10792825263277508
    best_fixed_cost: 0.140087775757548
  - scenario: train
    seed: 10354
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 4.928608300246231
    best_fixed_cost: 4.945123982997274
  - scenario: train
    seed: 10355
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 3.1125620381895676
    best_fixed_cost: 3.216338252774371
  - scenario: train
    seed: 10356
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 2.745316762214968
    best_fixed_cost: 3.621844393972266
  - scenario: train
    seed: 10357
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 7.317825890789865
    best_fixed_cost: 7.328497309723789
  - scenario: train
    seed: 10358
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.718272947066081
    best_fixed_cost: 4.718443290087885
  - scenario: train
    seed: 10359
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 1.0171309488851692
    best_fixed_cost: 1.0558706405046523
  - scenario: train
    seed: 10360
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.7343219866604919
    best_fixed_cost: 0.7515276862070241
  - scenario: train
    seed: 10361
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.626628115386716
    best_fixed_cost: 7.630556305365948
  - scenario: train
    seed: 10362
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 3.33104289457079
    best_fixed_cost: 3.4200837911094033
  - scenario: train
    seed: 10363
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.7257208539757742
    best_fixed_cost: 1.8092925555768118
  - scenario: train
    seed: 10364
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.3715519048515182
    best_fixed_cost: 0.3715687398519602
  - scenario: train
    seed: 10365
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.36417544310020267
    best_fixed_cost: 0.36691936008157805
  - scenario: train
    seed: 10366
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012432733532387406
    best_fixed_cost: 0.012441136310529434
  - scenario: train
    seed: 10367
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.22667721166711444
    best_fixed_cost: 0.22670764974863675
  - scenario: train
    seed: 10368
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 5.591181746098099
    best_fixed_cost: 5.837128754678764
  - scenario: train
    seed: 10369
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 4.801717306706668
    best_fixed_cost: 4.8468745265761095
  - scenario: train
    seed: 10370
    m_c: 100.0
    b_c: 3162277.660168379
    total_cost: 4.247413971576573
    best_fixed_cost: 4.392975689252603
  - scenario: train
    seed: 10371
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.8549702811554952
    best_fixed_cost: 0.8680576169147637
  - scenario: train
    seed: 10372
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 3.715512988740484
    best_fixed_cost: 4.6527315394796815
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.10722486891573281
    best_fixed_cost: 0.10866417926579919
  - scenario: train
    seed: 10374
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 8.558406922739852
    best_fixed_cost: 8.57165243088212
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.054050883464256634
    best_fixed_cost: 0.054233830678038275
  - scenario: train
    seed: 10376
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.04679871303425858
    best_fixed_cost: 0.04693581651600239
  - scenario: train
    seed: 10377
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 4.977381952202785
    best_fixed_cost: 5.056479185183583
  - scenario: train
    seed: 10378
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.16877583741193064
    best_fixed_cost: 0.16878424019007268
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.05742500745586751
    best_fixed_cost: 0.058002809947371545
  - scenario: train
    seed: 10380
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 2.675913488268526
    best_fixed_cost: 2.870255899694397
  - scenario: train
    seed: 10381
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 3.0338885638177584
    best_fixed_cost: 3.2456984890769927
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.13630030885621003
    best_fixed_cost: 0.13664499217915352
  - scenario: train
    seed: 10383
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.02603569250722
    best_fixed_cost: 6.063118447562057
  - scenario: train
    seed: 10384
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.422025658339772
    best_fixed_cost: 1.429375314320279
  - scenario: train
    seed: 10385
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.3683504530799102
    best_fixed_cost: 0.4059280538010456
  - scenario: train
    seed: 10386
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.22687146874636147
    best_fixed_cost: 0.22698076876785153
  - scenario: train
    seed: 10387
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.513199557578861
    best_fixed_cost: 1.5649630126523688
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.11207586379244129
    best_fixed_cost: 0.11248075331957992
  - scenario: train
    seed: 10389
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.176279490793276
    best_fixed_cost: 7.185908701680647
  - scenario: train
    seed: 10390
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.7021808495696171
    best_fixed_cost: 2.3626831809893702
  - scenario: train
    seed: 10391
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 3.179659498177726
    best_fixed_cost: 3.196524059793667
  - scenario: train
    seed: 10392
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 9.240039456192715
    best_fixed_cost: 9.701691825932778
  - scenario: train
    seed: 10393
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.370094097756933
    best_fixed_cost: 7.412235431383147
  - scenario: train
    seed: 10394
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 3.353643231694741
    best_fixed_cost: 3.353643231694741
  - scenario: train
    seed: 10395
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.07249180405124965
    best_fixed_cost: 0.07250020682939168
  - scenario: train
    seed: 10396
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.1420664311155568
    best_fixed_cost: 0.22600822782074825
  - scenario: train
    seed: 10397
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.011032589214553573
    best_fixed_cost: 0.011040991992695601
  - scenario: train
    seed: 10398
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 3.364036115950007
    best_fixed_cost: 4.201723078638596
  - scenario: train
    seed: 10399
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.371495745112754
    best_fixed_cost: 2.4539360157782255
  - scenario: train
    seed: 10400
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.5569489338957148
    best_fixed_cost: 2.5684683383709657
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.10978254522600557
    best_fixed_cost: 0.11044603239520608
  - scenario: train
    seed: 10402
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.3271553075476835
    best_fixed_cost: 0.3656101296078455
  - scenario: train
    seed: 10403
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 4.348408306872107
    best_fixed_cost: 4.393889815855037
  - scenario: train
    seed: 10404
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 4.286856507656429
    best_fixed_cost: 4.290991002111016
  - scenario: train
    seed: 10405
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.07402925771118041
    best_fixed_cost: 0.08350006143803482
  - scenario: train
    seed: 10406
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.2947424675170063
    best_fixed_cost: 3.504474509164281
  - scenario: train
    seed: 10407
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.3399991771371926
    best_fixed_cost: 2.3556349849342806
  - scenario: train
    seed: 10408
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.9049752785175134
    best_fixed_cost: 3.946598448923371
  - scenario: train
    seed: 10409
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.337461083971769
    best_fixed_cost: 5.400300102121874
  - scenario: train
    seed: 10410
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 8.749588747432743
    best_fixed_cost: 8.783695372936105
  - scenario: train
    seed: 10411
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.15659951080651163
    best_fixed_cost: 0.17345663610876416
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.02330364740202964
    best_fixed_cost: 0.023354469109607798
  - scenario: train
    seed: 10413
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.04792819943233853
    best_fixed_cost: 0.04793660221048056
  - scenario: train
    seed: 10414
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.3247394662176528
    best_fixed_cost: 1.495008625261599
  - scenario: train
    seed: 10415
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.08311680338362114
    best_fixed_cost: 0.08312520616176317
  - scenario: train
    seed: 10416
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 10.35875549717779
    best_fixed_cost: 10.408428798031819
  - scenario: train
    seed: 10417
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 6.959890843863571
    best_fixed_cost: 7.022155522920249
  - scenario: train
    seed: 10418
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.289536808329404
    best_fixed_cost: 7.291989984911138
  - scenario: train
    seed: 10419
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.797038201690059
    best_fixed_cost: 3.81388041685427
  - scenario: train
    seed: 10420
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03235514235223244
    best_fixed_cost: 0.03236354513037447
  - scenario: train
    seed: 10421
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.048454455016021365
    best_fixed_cost: 0.04846606992892461
  - scenario: train
    seed: 10422
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.89316179803632
    best_fixed_cost: 1.9376294427247274
  - scenario: train
    seed: 10423
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.11109284162153232
    best_fixed_cost: 0.11664579688926864
  - scenario: train
    seed: 10424
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 6.413840813382591
    best_fixed_cost: 6.413933257256462
  - scenario: train
    seed: 10425
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.955452430849067
    best_fixed_cost: 2.022498441982994
  - scenario: train
    seed: 10426
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.2097332562013987
    best_fixed_cost: 3.2410788218276942
  - scenario: train
    seed: 10427
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.6556350044811783
    best_fixed_cost: 2.6613861641068843
  - scenario: train
    seed: 10428
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.11766859282215945
    best_fixed_cost: 0.11767699560030148
  - scenario: train
    seed: 10429
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.8889487107893155
    best_fixed_cost: 3.8944462453894086
  - scenario: train
    seed: 10430
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.159994038840773
    best_fixed_cost: 2.1664819552613395
  - scenario: train
    seed: 10431
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.6941405077975356
    best_fixed_cost: 3.6965030719325083
  - scenario: train
    seed: 10432
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.351690073785676
    best_fixed_cost: 7.366239626872887
  - scenario: train
    seed: 10433
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.3907421207999895
    best_fixed_cost: 2.400987558375788
  - scenario: train
    seed: 10434
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.0822452560878553
    best_fixed_cost: 0.0822452560878553
  - scenario: train
    seed: 10435
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.029516562488229637
    best_fixed_cost: 0.029524965266371665
  - scenario: train
    seed: 10436
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.208222194252542
    best_fixed_cost: 4.228401272060306
  - scenario: train
    seed: 10437
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.645570662187643
    best_fixed_cost: 6.6513184514915205
  - scenario: train
    seed: 10438
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.679650275915195
    best_fixed_cost: 5.686768817532993
  - scenario: train
    seed: 10439
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 2.037226590647376
    best_fixed_cost: 3.400540363285375
  - scenario: train
    seed: 10440
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 7.3624830996396735
    best_fixed_cost: 7.634048223203771
  - scenario: train
    seed: 10441
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 6.287184205599887
    best_fixed_cost: 6.32881831088826
  - scenario: train
    seed: 10442
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.900251272207956
    best_fixed_cost: 6.964539719157568
  - scenario: train
    seed: 10443
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 5.9734830653772395
    best_fixed_cost: 6.043550780319109
  - scenario: train
    seed: 10444
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 4.3819733337359965
    best_fixed_cost: 4.403380879329043
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.11587503333083939
    best_fixed_cost: 0.11594045978748753
  - scenario: train
    seed: 10446
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 6.900402161151749
    best_fixed_cost: 6.910733502440226
  - scenario: train
    seed: 10447
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 8.709685112663408
    best_fixed_cost: 8.847401297017917
  - scenario: train
    seed: 10448
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 5.465548296759367
    best_fixed_cost: 5.474487874391316
  - scenario: train
    seed: 10449
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.003242457448519
    best_fixed_cost: 2.006200867760323
  - scenario: train
    seed: 10450
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.6506156916683423
    best_fixed_cost: 0.7492679874093178
  - scenario: train
    seed: 10451
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 2.2087229042186256
    best_fixed_cost: 2.394095039288989
  - scenario: train
    seed: 10452
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.877950023933346
    best_fixed_cost: 7.927346242779485
  - scenario: train
    seed: 10453
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.5885768858094163
    best_fixed_cost: 0.6392782121904361
  - scenario: train
    seed: 10454
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 4.638563052588107
    best_fixed_cost: 4.657458003300581
  - scenario: train
    seed: 10455
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 2.275883080157352
    best_fixed_cost: 2.295336203862522
  - scenario: train
    seed: 10456
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.9052630552696459
    best_fixed_cost: 1.2163522415034498
  - scenario: train
    seed: 10457
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.47309719829494423
    best_fixed_cost: 0.47571519600112583
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.02966399510621629
    best_fixed_cost: 0.029697154564261065
  - scenario: train
    seed: 10459
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.2711365869478712
    best_fixed_cost: 1.7127417097916557
  - scenario: train
    seed: 10460
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 1.0132022000659406
    best_fixed_cost: 1.1347863327079841
  - scenario: train
    seed: 10461
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 2.1373100015750897
    best_fixed_cost: 3.916790629577091
  - scenario: train
    seed: 10462
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 5.346388784434274
    best_fixed_cost: 5.353781969052243
  - scenario: train
    seed: 10463
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0312533448813643
    best_fixed_cost: 0.03126174765950633
  - scenario: train
    seed: 10464
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.459527657800037
    best_fixed_cost: 6.468447673263978
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.15360894862685553
    best_fixed_cost: 0.16133310591710429
  - scenario: train
    seed: 10466
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.033905574984659
    best_fixed_cost: 2.0860068266782306
  - scenario: train
    seed: 10467
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.19658247109937974
    best_fixed_cost: 0.19658247109937974
  - scenario: train
    seed: 10468
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.810033266711811
    best_fixed_cost: 2.0671698549071214
  - scenario: train
    seed: 10469
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 2.4133018372259722
    best_fixed_cost: 2.4648643848050327
  - scenario: train
    seed: 10470
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.161097175560513
    best_fixed_cost: 7.161574478700266
  - scenario: train
    seed: 10471
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.022890255420738
    best_fixed_cost: 5.052340517094042
  - scenario: train
    seed: 10472
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.013097865119267572
    best_fixed_cost: 0.0131062678974096
  - scenario: train
    seed: 10473
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.022091944462739183
    best_fixed_cost: 0.02210034724088121
  - scenario: train
    seed: 10474
    m_c: 100000.0
    b_c: 5623413.251903491
    total_cost: 1.2009252655066647
    best_fixed_cost: 1.2876072197673316
  - scenario: train
    seed: 10475
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 2.2190211224282335
    best_fixed_cost: 2.257360257259748
  - scenario: train
    seed: 10476
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.466471227519854
    best_fixed_cost: 7.471232415391875
  - scenario: train
    seed: 10477
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0176625476217944
    best_fixed_cost: 0.01767095039993643
  - scenario: train
    seed: 10478
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03957208668824594
    best_fixed_cost: 0.039580489466387966
  - scenario: train
    seed: 10479
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 1.999987164558416
    best_fixed_cost: 2.186548637187819
  - scenario: train
    seed: 10480
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.1132058611818706
    best_fixed_cost: 0.11752166520089814
  - scenario: train
    seed: 10481
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 2.7884303977806812
    best_fixed_cost: 2.8678962703097906
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.1062478614576198
    best_fixed_cost: 0.10640689071434307
  - scenario: train
    seed: 10483
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.1713924445521258
    best_fixed_cost: 0.1806838336015502
  - scenario: train
    seed: 10484
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.023942825160876362
    best_fixed_cost: 0.02395122793901839
  - scenario: train
    seed: 10485
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 2.544734122988496
    best_fixed_cost: 4.138732747760863
  - scenario: train
    seed: 10486
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.4109641441246695
    best_fixed_cost: 0.4135638061351123
  - scenario: train
    seed: 10487
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.8788522399830394
    best_fixed_cost: 2.667023113928705
  - scenario: train
    seed: 10488
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.07128620293804545
    best_fixed_cost: 0.07129460571618748
  - scenario: train
    seed: 10489
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.07729948205003002
    best_fixed_cost: 0.08720391507132792
  - scenario: train
    seed: 10490
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.0724094219908615
    best_fixed_cost: 0.07805350960602421
  - scenario: train
    seed: 10491
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.840956500800114
    best_fixed_cost: 6.8500835719236175
  - scenario: train
    seed: 10492
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 3.4903956472176016
    best_fixed_cost: 3.4959276851267256
  - scenario: train
    seed: 10493
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.16881227175493554
    best_fixed_cost: 0.20902780669796742
  - scenario: train
    seed: 10494
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 1.071896613373588
    best_fixed_cost: 1.4156586827569644
  - scenario: train
    seed: 10495
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 2.645199083952947
    best_fixed_cost: 3.2156372487335343
  - scenario: train
    seed: 10496
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.09168715364811059
    best_fixed_cost: 0.09169555642625261
  - scenario: train
    seed: 10497
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 5.5614590416767875
    best_fixed_cost: 5.563701384428984
  - scenario: train
    seed: 10498
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 1.1511459579860799
    best_fixed_cost: 1.5813737155571757
  - scenario: train
    seed: 10499
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 5.047286521041474
    best_fixed_cost: 5.047286521041474
  open: false
- preference: 0.5
  oracle_const: 3.7563008246794602
  best_fixed: 5.153735838181769
  ratio: 0.7288500890656201
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.04340216543809486
    best_fixed_cost: 0.07139424620487951
  - scenario: paper_fig7
    seed: 101
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.04082071968606965
    best_fixed_cost: 0.08900168498254935
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.05523324550022848
    best_fixed_cost: 0.12748750616232657
  - scenario: paper_fig7
    seed: 103
    m_c: 100000.0
    b_c: 1000000.0
    total_cost: 0.049037447379922015
    best_fixed_cost: 0.11773647414875431
  - scenario: paper_fig11
    seed: 100
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.3914877898914353
    best_fixed_cost: 1.7429587864816323
  - scenario: paper_fig11
    seed: 101
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.4966292740399068
    best_fixed_cost: 1.867727427226528
  - scenario: paper_fig11
    seed: 102
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.5071274716640775
    best_fixed_cost: 1.8890437281474362
  - scenario: paper_fig11
    seed: 103
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.3922003573616268
    best_fixed_cost: 1.7250663600542653
  - scenario: paper_fig12
    seed: 100
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.5325072494078515
    best_fixed_cost: 6.26751922723025
  - scenario: paper_fig12
    seed: 101
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.390366932897148
    best_fixed_cost: 6.2241839932638685
  - scenario: paper_fig12
    seed: 102
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.522239240385674
    best_fixed_cost: 6.230128867294216
  - scenario: paper_fig12
    seed: 103
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.699790262234195
    best_fixed_cost: 6.278564489567902
  - scenario: paper_fig13
    seed: 100
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.701958374222017
    best_fixed_cost: 2.1428501887346902
  - scenario: paper_fig13
    seed: 101
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.715792456733432
    best_fixed_cost: 1.9785680998780986
  - scenario: paper_fig13
    seed: 102
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.716682396114443
    best_fixed_cost: 1.9672021723982078
  - scenario: paper_fig13
    seed: 103
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.6969074127801809
    best_fixed_cost: 2.180173662861607
  - scenario: paper_fig14
    seed: 100
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.376809316653029
    best_fixed_cost: 2.622585587941907
  - scenario: paper_fig14
    seed: 101
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 2.5330251567681508
    best_fixed_cost: 2.533423316267903
  - scenario: paper_fig14
    seed: 102
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.541046529371047
    best_fixed_cost: 2.551924667706613
  - scenario: paper_fig14
    seed: 103
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.379152777588359
    best_fixed_cost: 2.695350892863618
  - scenario: train
    seed: 10000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.526045972426653
    best_fixed_cost: 5.4672251474144
  - scenario: train
    seed: 10001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.727332548148765
    best_fixed_cost: 7.684739822819468
  - scenario: train
    seed: 10002
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.327753299723926
    best_fixed_cost: 4.747836752428897
  - scenario: train
    seed: 10003
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.6784832739661817
    best_fixed_cost: 2.8629767046310723
  - scenario: train
    seed: 10004
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.21986981448057624
    best_fixed_cost: 0.508070952000572
  - scenario: train
    seed: 10005
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.026620713083342504
    best_fixed_cost: 0.02935749976799466
  - scenario: train
    seed: 10006
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 10.310655656413077
    best_fixed_cost: 14.648988440325812
  - scenario: train
    seed: 10007
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 5.401852464979577
    best_fixed_cost: 14.521965829485325
  - scenario: train
    seed: 10008
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.837606010301708
    best_fixed_cost: 4.575680695211821
  - scenario: train
    seed: 10009
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.7281170915723785
    best_fixed_cost: 1.7669904020472023
  - scenario: train
    seed: 10010
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 10.09982495633208
    best_fixed_cost: 13.983052944803665
  - scenario: train
    seed: 10011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.798459374442094
    best_fixed_cost: 7.69173819046264
  - scenario: train
    seed: 10012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.975812833739077
    best_fixed_cost: 5.216132986512237
  - scenario: train
    seed: 10013
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.025196495305490018
    best_fixed_cost: 0.1529176752453378
  - scenario: train
    seed: 10014
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008354076295445396
    best_fixed_cost: 0.0083545457399059
  - scenario: train
    seed: 10015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.674146850232382
    best_fixed_cost: 9.253063269199272
  - scenario: train
    seed: 10016
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.10065489028286509
    best_fixed_cost: 0.1218103492146101
  - scenario: train
    seed: 10017
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.409143679929138
    best_fixed_cost: 7.5103431815535
  - scenario: train
    seed: 10018
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.6080566395801732
    best_fixed_cost: 0.7099289591330381
  - scenario: train
    seed: 10019
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.0794412953134412
    best_fixed_cost: 0.09991144689548018
  - scenario: train
    seed: 10020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015579395955812418
    best_fixed_cost: 0.015579865400272922
  - scenario: train
    seed: 10021
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.039779971243747075
    best_fixed_cost: 0.03978044068820758
  - scenario: train
    seed: 10022
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.3131759888389996
    best_fixed_cost: 1.3681035980829372
  - scenario: train
    seed: 10023
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 4.812772238520924
    best_fixed_cost: 7.937931814817282
  - scenario: train
    seed: 10024
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.12090763430132
    best_fixed_cost: 6.9125571267529695
  - scenario: train
    seed: 10025
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.03672810891050272
    best_fixed_cost: 0.06464726584609198
  - scenario: train
    seed: 10026
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.9824745706206661
    best_fixed_cost: 2.3284641893938187
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.2998060476477373
    best_fixed_cost: 2.4045246809705336
  - scenario: train
    seed: 10028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015331047594745115
    best_fixed_cost: 0.015331517039205619
  - scenario: train
    seed: 10029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008205399384798976
    best_fixed_cost: 0.00820586882925948
  - scenario: train
    seed: 10030
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 3.0922101013336594
    best_fixed_cost: 4.302956445016171
  - scenario: train
    seed: 10031
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.025553640698046578
    best_fixed_cost: 0.025554110142507084
  - scenario: train
    seed: 10032
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.9329366379242249
    best_fixed_cost: 9.406165037941074
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.01063524562838558
    best_fixed_cost: 0.010655966387528793
  - scenario: train
    seed: 10034
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.792503254629392
    best_fixed_cost: 3.794801576347202
  - scenario: train
    seed: 10035
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.339818061342767
    best_fixed_cost: 9.84957402359781
  - scenario: train
    seed: 10036
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 5.484883662216834
    best_fixed_cost: 6.386489818164566
  - scenario: train
    seed: 10037
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 9.245675996002099
    best_fixed_cost: 14.754852352163056
  - scenario: train
    seed: 10038
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.3147275679212227
    best_fixed_cost: 1.864279665540421
  - scenario: train
    seed: 10039
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.08041003335027548
    best_fixed_cost: 0.29648321777753833
  - scenario: train
    seed: 10040
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 10.70651608956726
    best_fixed_cost: 17.776843936710886
  - scenario: train
    seed: 10041
    m_c: 10.0
    b_c: 100000.0
    total_cost: 5.232265276143048
    best_fixed_cost: 5.508134931959851
  - scenario: train
    seed: 10042
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.0966047661928355
    best_fixed_cost: 3.0578214952609954
  - scenario: train
    seed: 10043
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 16.450159778050644
    best_fixed_cost: 22.307117775191962
  - scenario: train
    seed: 10044
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 5.052960240055156
    best_fixed_cost: 5.406331761919777
  - scenario: train
    seed: 10045
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.7983086143696845
    best_fixed_cost: 9.085797619542102
  - scenario: train
    seed: 10046
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.582511530895963
    best_fixed_cost: 1.067723943855903
  - scenario: train
    seed: 10047
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.4909404057983284
    best_fixed_cost: 9.171489804283194
  - scenario: train
    seed: 10048
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 4.5156635463250785
    best_fixed_cost: 7.052908131361049
  - scenario: train
    seed: 10049
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.15281116379318
    best_fixed_cost: 1.3457975127644324
  - scenario: train
    seed: 10050
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 12.086241584899701
    best_fixed_cost: 15.276157514657838
  - scenario: train
    seed: 10051
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.06488269061269702
    best_fixed_cost: 0.11451024518684383
  - scenario: train
    seed: 10052
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.8004044775407286
    best_fixed_cost: 0.8251797162064821
  - scenario: train
    seed: 10053
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.771789655361785
    best_fixed_cost: 11.379893750531986
  - scenario: train
    seed: 10054
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.249454007831983
    best_fixed_cost: 4.998368494916801
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.057604845392085324
    best_fixed_cost: 1.4911957256940758
  - scenario: train
    seed: 10056
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.30247611294754534
    best_fixed_cost: 0.6337082989018783
  - scenario: train
    seed: 10057
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.6738601314696218
    best_fixed_cost: 2.6937672860139736
  - scenario: train
    seed: 10058
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 2.9194149377210894
    best_fixed_cost: 3.435894179274691
  - scenario: train
    seed: 10059
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.5678824289411257
    best_fixed_cost: 2.613701639719646
  - scenario: train
    seed: 10060
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.11290446515188468
    best_fixed_cost: 0.1141758038241038
  - scenario: train
    seed: 10061
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.192070713659537
    best_fixed_cost: 1.6658692908029462
  - scenario: train
    seed: 10062
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.51111777038526
    best_fixed_cost: 10.06012127672909
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.08944452707006542
    best_fixed_cost: 0.2825472030468242
  - scenario: train
    seed: 10064
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.6054652009837663
    best_fixed_cost: 0.6059144115250099
  - scenario: train
    seed: 10065
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06766041067604504
    best_fixed_cost: 0.06766088012050554
  - scenario: train
    seed: 10066
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 4.674771984902572
    best_fixed_cost: 6.2163905949303935
  - scenario: train
    seed: 10067
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.921930536128471
    best_fixed_cost: 8.12868021067028
  - scenario: train
    seed: 10068
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.7538765845013112
    best_fixed_cost: 1.4284494682464297
  - scenario: train
    seed: 10069
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 14.453494733143483
    best_fixed_cost: 18.028682818025775
  - scenario: train
    seed: 10070
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.011343090119047088
    best_fixed_cost: 0.011343559563507593
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.39975380311157843
    best_fixed_cost: 0.39975380311157843
  - scenario: train
    seed: 10072
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1249884367393017
    best_fixed_cost: 1.290986388084932
  - scenario: train
    seed: 10073
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 15.066714343584499
    best_fixed_cost: 18.921726629555145
  - scenario: train
    seed: 10074
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.1010427650930605
    best_fixed_cost: 2.1517629296808645
  - scenario: train
    seed: 10075
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.041501612176080976
    best_fixed_cost: 0.08498652914283669
  - scenario: train
    seed: 10076
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.702256908598768
    best_fixed_cost: 3.7869226968627414
  - scenario: train
    seed: 10077
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 11.460268549073595
    best_fixed_cost: 17.980957978543636
  - scenario: train
    seed: 10078
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 12.7159941151215
    best_fixed_cost: 13.730713357512307
  - scenario: train
    seed: 10079
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.01138964115939284
    best_fixed_cost: 0.011445412381144904
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.039148346552300185
    best_fixed_cost: 0.044114377621521525
  - scenario: train
    seed: 10081
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 2.790389976172334
    best_fixed_cost: 4.498788167291041
  - scenario: train
    seed: 10082
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 10.596159872063229
    best_fixed_cost: 13.57863646660185
  - scenario: train
    seed: 10083
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.8182489120428906
    best_fixed_cost: 3.2054881061828198
  - scenario: train
    seed: 10084
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008560133709989764
    best_fixed_cost: 0.008560603154450269
  - scenario: train
    seed: 10085
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.027470867276363577
    best_fixed_cost: 0.08127945768774127
  - scenario: train
    seed: 10086
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.6818463432149384
    best_fixed_cost: 3.2336417687611383
  - scenario: train
    seed: 10087
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0451323175488199
    best_fixed_cost: 0.045132786993280403
  - scenario: train
    seed: 10088
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 8.237736802496208
    best_fixed_cost: 10.06105365476795
  - scenario: train
    seed: 10089
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.01981544709569801
    best_fixed_cost: 0.16209495171188845
  - scenario: train
    seed: 10090
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 2.941657806263605
    best_fixed_cost: 7.912625638606102
  - scenario: train
    seed: 10091
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.11548928936054295
    best_fixed_cost: 0.1968727865253439
  - scenario: train
    seed: 10092
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.3108583284585877
    best_fixed_cost: 5.070175710552723
  - scenario: train
    seed: 10093
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 10.897782970657088
    best_fixed_cost: 13.672554137886156
  - scenario: train
    seed: 10094
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.08250721340906088
    best_fixed_cost: 0.3222610342613627
  - scenario: train
    seed: 10095
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.590225226559873
    best_fixed_cost: 8.901663255006458
  - scenario: train
    seed: 10096
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 7.103811732614615
    best_fixed_cost: 14.543672531985615
  - scenario: train
    seed: 10097
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.2045573516358357
    best_fixed_cost: 6.706517870875193
  - scenario: train
    seed: 10098
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 6.355890939019788
    best_fixed_cost: 9.869601824804722
  - scenario: train
    seed: 10099
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 6.325522747834732
    best_fixed_cost: 9.785204327996981
  - scenario: train
    seed: 10100
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 14.79021218265283
    best_fixed_cost: 20.891843719357773
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.044064761107900155
    best_fixed_cost: 0.146884384763941
  - scenario: train
    seed: 10102
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.734819332640135
    best_fixed_cost: 4.754747641123347
  - scenario: train
    seed: 10103
    m_c: 10.0
    b_c: 5623.413251903491
    total_cost: 0.615078442489336
    best_fixed_cost: 0.7113229570715655
  - scenario: train
    seed: 10104
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 6.823254405317261
    best_fixed_cost: 8.784568295448432
  - scenario: train
    seed: 10105
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.11665537985486019
    best_fixed_cost: 0.11665584929932069
  - scenario: train
    seed: 10106
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.09668247154197
    best_fixed_cost: 6.177568770207436
  - scenario: train
    seed: 10107
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 10.48472719998859
    best_fixed_cost: 13.88035128429908
  - scenario: train
    seed: 10108
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.7995810136011186
    best_fixed_cost: 2.0800213343097673
  - scenario: train
    seed: 10109
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.2873413474675837
    best_fixed_cost: 3.0440274728261505
  - scenario: train
    seed: 10110
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.030159298406918188
    best_fixed_cost: 0.030159767851378694
  - scenario: train
    seed: 10111
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.08926041510885653
    best_fixed_cost: 0.12650121998190006
  - scenario: train
    seed: 10112
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 13.062015550910921
    best_fixed_cost: 17.813481583189215
  - scenario: train
    seed: 10113
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 5.321131677929337
    best_fixed_cost: 13.234608415645699
  - scenario: train
    seed: 10114
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.021006579095306448
    best_fixed_cost: 0.021007048539766954
  - scenario: train
    seed: 10115
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 5.211060948743831
    best_fixed_cost: 6.938760257200884
  - scenario: train
    seed: 10116
    m_c: 316.2277660168379
    b_c: 17782.794100389227
    total_cost: 4.794498148281611
    best_fixed_cost: 5.01533248391857
  - scenario: train
    seed: 10117
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 0.5081862034607675
    best_fixed_cost: 0.6345112056101111
  - scenario: train
    seed: 10118
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 4.655828547969624
    best_fixed_cost: 5.781932381366739
  - scenario: train
    seed: 10119
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.853725659501119
    best_fixed_cost: 5.184080665981631
  - scenario: train
    seed: 10120
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.40290099026693277
    best_fixed_cost: 0.4662488648611911
  - scenario: train
    seed: 10121
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.31895564992012854
    best_fixed_cost: 0.4921395584613799
  - scenario: train
    seed: 10122
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.983210106836331
    best_fixed_cost: 11.506973434918484
  - scenario: train
    seed: 10123
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.2634782598411433
    best_fixed_cost: 0.6932410731478632
  - scenario: train
    seed: 10124
    m_c: 1.0
    b_c: 1000.0
    total_cost: 9.216134045870403
    best_fixed_cost: 11.683036133794399
  - scenario: train
    seed: 10125
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.20106421723762538
    best_fixed_cost: 0.3790378666645852
  - scenario: train
    seed: 10126
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.33795873827435774
    best_fixed_cost: 0.5248671055094639
  - scenario: train
    seed: 10127
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.10702232657348362
    best_fixed_cost: 0.18116541747549325
  - scenario: train
    seed: 10128
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 10.62696089894
    best_fixed_cost: 13.953062587598632
  - scenario: train
    seed: 10129
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 4.1159165363048
    best_fixed_cost: 4.291116315059215
  - scenario: train
    seed: 10130
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 5.7935179198841436
    best_fixed_cost: 7.153909880680999
  - scenario: train
    seed: 10131
    m_c: 100000.0
    b_c: 316227.7660168379
    total_cost: 0.36998357900106593
    best_fixed_cost: 0.4747601795881977
  - scenario: train
    seed: 10132
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.06317289136682722
    best_fixed_cost: 0.07264522628761814
  - scenario: train
    seed: 10133
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.145742982275337
    best_fixed_cost: 4.656325979699221
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.019004308498784542
    best_fixed_cost: 0.019004308498784542
  - scenario: train
    seed: 10135
    m_c: 10.0
    b_c: 1000.0
    total_cost: 9.121453299082116
    best_fixed_cost: 11.849526985827286
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.05084852853494386
    best_fixed_cost: 0.5069428489164441
  - scenario: train
    seed: 10137
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 0.4117578840971843
    best_fixed_cost: 0.7298934995275923
  - scenario: train
    seed: 10138
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.04194683788047899
    best_fixed_cost: 0.40130994715957896
  - scenario: train
    seed: 10139
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 1.0223157013430058
    best_fixed_cost: 1.1816344528341778
  - scenario: train
    seed: 10140
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.7180997480416274
    best_fixed_cost: 5.348889916132372
  - scenario: train
    seed: 10141
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.787178945882384
    best_fixed_cost: 5.846566713883082
  - scenario: train
    seed: 10142
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 7.311205648787988
    best_fixed_cost: 16.245024291381164
  - scenario: train
    seed: 10143
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.16793496504335415
    best_fixed_cost: 5.0574472242078965
  - scenario: train
    seed: 10144
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.016167104984501232
    best_fixed_cost: 0.016167574428961738
  - scenario: train
    seed: 10145
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 7.916265113093285
    best_fixed_cost: 10.43674280276525
  - scenario: train
    seed: 10146
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 7.4454617323907355
    best_fixed_cost: 9.850222853738519
  - scenario: train
    seed: 10147
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 7.7487533628962755
    best_fixed_cost: 10.271191771339623
  - scenario: train
    seed: 10148
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 5.182670917426057
    best_fixed_cost: 5.636891580209167
  - scenario: train
    seed: 10149
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 3.9292273778124507
    best_fixed_cost: 11.207968051793086
  - scenario: train
    seed: 10150
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 1.1288543293129585
    best_fixed_cost: 1.5799183647155308
  - scenario: train
    seed: 10151
    m_c: 1000.0
    b_c: 100.0
    total_cost: 0.06627275613277915
    best_fixed_cost: 0.09269501310482531
  - scenario: train
    seed: 10152
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02662768806576736
    best_fixed_cost: 0.026628157510227866
  - scenario: train
    seed: 10153
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 5.7486579131776505
    best_fixed_cost: 8.807649248059578
  - scenario: train
    seed: 10154
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.220386145686131
    best_fixed_cost: 11.226180967397918
  - scenario: train
    seed: 10155
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 11.109987167044993
    best_fixed_cost: 13.873011583898606
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.012521316064271763
    best_fixed_cost: 0.013461349670883572
  - scenario: train
    seed: 10157
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 7.9581189625839475
    best_fixed_cost: 9.161535052766636
  - scenario: train
    seed: 10158
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.927657432282513
    best_fixed_cost: 6.683032419287749
  - scenario: train
    seed: 10159
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.017504932844142236
    best_fixed_cost: 0.017505402288602742
  - scenario: train
    seed: 10160
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.459855172276559
    best_fixed_cost: 4.3569562247375275
  - scenario: train
    seed: 10161
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 13.804304124966153
    best_fixed_cost: 19.029206858339514
  - scenario: train
    seed: 10162
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.657424462067115
    best_fixed_cost: 5.303972012367643
  - scenario: train
    seed: 10163
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.988212127554099
    best_fixed_cost: 11.653757223984433
  - scenario: train
    seed: 10164
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.04544058333696011
    best_fixed_cost: 0.45514063489832673
  - scenario: train
    seed: 10165
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.08676420850042599
    best_fixed_cost: 0.5350170777429707
  - scenario: train
    seed: 10166
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 10.500113463626374
    best_fixed_cost: 12.428523424717103
  - scenario: train
    seed: 10167
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.071617776467571
    best_fixed_cost: 3.701501750088021
  - scenario: train
    seed: 10168
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.4777986387565987
    best_fixed_cost: 2.5396176051690786
  - scenario: train
    seed: 10169
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.229080472645844
    best_fixed_cost: 10.522211793392826
  - scenario: train
    seed: 10170
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.200258838254577
    best_fixed_cost: 6.0342738075598215
  - scenario: train
    seed: 10171
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.03490699294343688
    best_fixed_cost: 0.058044337394059946
  - scenario: train
    seed: 10172
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.761452099596756
    best_fixed_cost: 11.754285328453355
  - scenario: train
    seed: 10173
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.549635903875115
    best_fixed_cost: 4.286658052572159
  - scenario: train
    seed: 10174
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.394390356262903
    best_fixed_cost: 9.175281403672592
  - scenario: train
    seed: 10175
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 10.624908829890304
    best_fixed_cost: 12.451922835590057
  - scenario: train
    seed: 10176
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.1779426494539222
    best_fixed_cost: 0.27213461231557246
  - scenario: train
    seed: 10177
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01480878702697863
    best_fixed_cost: 0.014809256471439134
  - scenario: train
    seed: 10178
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.194535015346476
    best_fixed_cost: 7.839705127405393
  - scenario: train
    seed: 10179
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 13.35975529652117
    best_fixed_cost: 16.98433067965852
  - scenario: train
    seed: 10180
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 5.657447922698895
    best_fixed_cost: 7.461751631201195
  - scenario: train
    seed: 10181
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.017930295969826125
    best_fixed_cost: 0.01793076541428663
  - scenario: train
    seed: 10182
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 12.043066405433448
    best_fixed_cost: 17.20583652202374
  - scenario: train
    seed: 10183
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2106094889831925
    best_fixed_cost: 12.701032095232918
  - scenario: train
    seed: 10184
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.20517420345896784
    best_fixed_cost: 0.22190099884820533
  - scenario: train
    seed: 10185
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.033536031585536134
    best_fixed_cost: 0.033614644061177465
  - scenario: train
    seed: 10186
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.12279234134745942
    best_fixed_cost: 0.12279281079191992
  - scenario: train
    seed: 10187
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 9.742227549524165
    best_fixed_cost: 12.044884530858338
  - scenario: train
    seed: 10188
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.34872475885594695
    best_fixed_cost: 1.461054047925568
  - scenario: train
    seed: 10189
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.517953092479886
    best_fixed_cost: 9.099801661129137
  - scenario: train
    seed: 10190
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 9.115548011159989
    best_fixed_cost: 10.594946348892469
  - scenario: train
    seed: 10191
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.6001688395522975
    best_fixed_cost: 5.481135461868359
  - scenario: train
    seed: 10192
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 2.4364076173453366
    best_fixed_cost: 2.507373871696139
  - scenario: train
    seed: 10193
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 3.32824352721034
    best_fixed_cost: 3.6316799517514533
  - scenario: train
    seed: 10194
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.4678551471292007
    best_fixed_cost: 2.2044568492649628
  - scenario: train
    seed: 10195
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.07996407524003689
    best_fixed_cost: 0.13778364758649822
  - scenario: train
    seed: 10196
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 0.1302964236332385
    best_fixed_cost: 0.14809373693877675
  - scenario: train
    seed: 10197
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.0650558296705286
    best_fixed_cost: 1.150723599249483
  - scenario: train
    seed: 10198
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02653333494780892
    best_fixed_cost: 0.026533804392269426
  - scenario: train
    seed: 10199
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 0.967011452910026
    best_fixed_cost: 1.0064614256101767
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.09305736364961563
    best_fixed_cost: 0.11792538840806105
  - scenario: train
    seed: 10201
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.8070352126968355
    best_fixed_cost: 0.8361289929042023
  - scenario: train
    seed: 10202
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 5.919566890960286
    best_fixed_cost: 6.194379528206312
  - scenario: train
    seed: 10203
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.10279725624767806
    best_fixed_cost: 0.10279772569213856
  - scenario: train
    seed: 10204
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 2.8228829638328725
    best_fixed_cost: 3.405461974406636
  - scenario: train
    seed: 10205
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.8451793251715465
    best_fixed_cost: 8.415074328281744
  - scenario: train
    seed: 10206
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 9.013841744601075
    best_fixed_cost: 9.267796425310909
  - scenario: train
    seed: 10207
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 13.398685719406576
    best_fixed_cost: 17.265292857194847
  - scenario: train
    seed: 10208
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 6.041728469122996
    best_fixed_cost: 8.157738209305965
  - scenario: train
    seed: 10209
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 6.466324730187532
    best_fixed_cost: 11.676964134416048
  - scenario: train
    seed: 10210
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 13.891662336402918
    best_fixed_cost: 17.75510958172898
  - scenario: train
    seed: 10211
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.985295271936791
    best_fixed_cost: 5.226646375955133
  - scenario: train
    seed: 10212
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 10.721570622350624
    best_fixed_cost: 12.60919640290836
  - scenario: train
    seed: 10213
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.38590331157754126
    best_fixed_cost: 0.4759422376417869
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.35061289642677584
    best_fixed_cost: 0.400529690790565
  - scenario: train
    seed: 10215
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.26525453888056244
    best_fixed_cost: 0.7168562232686296
  - scenario: train
    seed: 10216
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.716989934881827
    best_fixed_cost: 13.858136200307522
  - scenario: train
    seed: 10217
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.4606557316055736
    best_fixed_cost: 0.6635569740792571
  - scenario: train
    seed: 10218
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.5229445830640654
    best_fixed_cost: 0.9021076067084273
  - scenario: train
    seed: 10219
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.544662167643199
    best_fixed_cost: 2.7275137035070873
  - scenario: train
    seed: 10220
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 5.334890085707848
    best_fixed_cost: 6.8588718527019505
  - scenario: train
    seed: 10221
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 3.018683617866674
    best_fixed_cost: 3.658315057818297
  - scenario: train
    seed: 10222
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.387913525935623
    best_fixed_cost: 5.990985515693951
  - scenario: train
    seed: 10223
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009929929000111894
    best_fixed_cost: 0.009930398444572398
  - scenario: train
    seed: 10224
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.5702817635493873
    best_fixed_cost: 2.7223462806287704
  - scenario: train
    seed: 10225
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 12.601594568590533
    best_fixed_cost: 16.215708603194507
  - scenario: train
    seed: 10226
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.019315762428191226
    best_fixed_cost: 0.019316231872651732
  - scenario: train
    seed: 10227
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.922351546763191
    best_fixed_cost: 5.872090504568876
  - scenario: train
    seed: 10228
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 13.215472369902946
    best_fixed_cost: 17.470523659232676
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.11119771866335786
    best_fixed_cost: 1.8871555774956605
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.021578229031937984
    best_fixed_cost: 1.0115133981778985
  - scenario: train
    seed: 10231
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.7995329456256006
    best_fixed_cost: 3.1054238483599415
  - scenario: train
    seed: 10232
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 9.95126203322259
    best_fixed_cost: 12.189647004238386
  - scenario: train
    seed: 10233
    m_c: 1000.0
    b_c: 31622.776601683792
    total_cost: 1.1262859359212116
    best_fixed_cost: 1.136640753665182
  - scenario: train
    seed: 10234
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 1.9741126634944175
    best_fixed_cost: 2.297548133960804
  - scenario: train
    seed: 10235
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 4.895393802133682
    best_fixed_cost: 9.335575048710796
  - scenario: train
    seed: 10236
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.047471367016869
    best_fixed_cost: 7.076247014436849
  - scenario: train
    seed: 10237
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 10.76588680604316
    best_fixed_cost: 13.525051909667111
  - scenario: train
    seed: 10238
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.028349066421787437
    best_fixed_cost: 0.030295452937625394
  - scenario: train
    seed: 10239
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.2732631020417563
    best_fixed_cost: 6.663406918746428
  - scenario: train
    seed: 10240
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.3409899247645781
    best_fixed_cost: 0.39701839876563355
  - scenario: train
    seed: 10241
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 3.1127376463417504
    best_fixed_cost: 3.6068323508176015
  - scenario: train
    seed: 10242
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.01483109299952234
    best_fixed_cost: 0.017605956354492962
  - scenario: train
    seed: 10243
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.10310551636565506
    best_fixed_cost: 8.05893845063399
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.015905562174696113
    best_fixed_cost: 0.01595328275778922
  - scenario: train
    seed: 10245
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.02519621001281978
    best_fixed_cost: 0.028686948176844806
  - scenario: train
    seed: 10246
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.298254981027142
    best_fixed_cost: 1.298254981027142
  - scenario: train
    seed: 10247
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.4393995081076372
    best_fixed_cost: 1.4482141315935297
  - scenario: train
    seed: 10248
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.37455711730085217
    best_fixed_cost: 0.5363969820284838
  - scenario: train
    seed: 10249
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.019270272467914507
    best_fixed_cost: 0.019270741912375013
  - scenario: train
    seed: 10250
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.3318768431657102
    best_fixed_cost: 2.1508747675885314
  - scenario: train
    seed: 10251
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 3.587802619640613
    best_fixed_cost: 4.517042915394652
  - scenario: train
    seed: 10252
    m_c: 31622.776601683792
    b_c: 3162.2776601683795
    total_cost: 0.3152246020471349
    best_fixed_cost: 0.36716661145361185
  - scenario: train
    seed: 10253
    m_c: 316.2277660168379
    b_c: 17782.794100389227
    total_cost: 0.3176289566851266
    best_fixed_cost: 0.39269567354977664
  - scenario: train
    seed: 10254
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 5.31062468673344
    best_fixed_cost: 5.652142201899558
  - scenario: train
    seed: 10255
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06729936622710644
    best_fixed_cost: 0.06729983567156694
  - scenario: train
    seed: 10256
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 6.344191833110998
    best_fixed_cost: 10.314878789792761
  - scenario: train
    seed: 10257
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 9.63677063501428
    best_fixed_cost: 11.798142646310966
  - scenario: train
    seed: 10258
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.8632184315251439
    best_fixed_cost: 2.2339706161031843
  - scenario: train
    seed: 10259
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 7.63333528461664
    best_fixed_cost: 10.587943488853002
  - scenario: train
    seed: 10260
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 15.075453603782469
    best_fixed_cost: 19.46785373972224
  - scenario: train
    seed: 10261
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 3.340350159869314
    best_fixed_cost: 3.7659620508734606
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.39704193886426165
    best_fixed_cost: 0.5584030139932077
  - scenario: train
    seed: 10263
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008700857160115465
    best_fixed_cost: 0.00870132660457597
  - scenario: train
    seed: 10264
    m_c: 10.0
    b_c: 1000.0
    total_cost: 10.060055512593593
    best_fixed_cost: 11.558815207970877
  - scenario: train
    seed: 10265
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.012630220855388416
    best_fixed_cost: 0.01285210682049935
  - scenario: train
    seed: 10266
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 2.551172128699829
    best_fixed_cost: 3.611048672088854
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.09469695555135821
    best_fixed_cost: 0.095262819682614
  - scenario: train
    seed: 10268
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 12.731746449908739
    best_fixed_cost: 17.368557534282736
  - scenario: train
    seed: 10269
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 11.840910927365927
    best_fixed_cost: 15.697989174672175
  - scenario: train
    seed: 10270
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.3591856962469614
    best_fixed_cost: 5.963586065472714
  - scenario: train
    seed: 10271
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 13.336941446698706
    best_fixed_cost: 16.490178656609295
  - scenario: train
    seed: 10272
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.2780380964919213
    best_fixed_cost: 1.4231736752197572
  - scenario: train
    seed: 10273
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.2689275643564155
    best_fixed_cost: 6.155838970675732
  - scenario: train
    seed: 10274
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.008182079320322694
    best_fixed_cost: 0.008870630288867849
  - scenario: train
    seed: 10275
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.01605580047495819
    best_fixed_cost: 0.03137221847182471
  - scenario: train
    seed: 10276
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 6.64998877165527
    best_fixed_cost: 8.623105956441037
  - scenario: train
    seed: 10277
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.9105072571519176
    best_fixed_cost: 8.95138245077848
  - scenario: train
    seed: 10278
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03467901178981842
    best_fixed_cost: 0.03467948123427893
  - scenario: train
    seed: 10279
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.5285667907536384
    best_fixed_cost: 0.789139728401262
  - scenario: train
    seed: 10280
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 7.830184248986072
    best_fixed_cost: 11.438981656057036
  - scenario: train
    seed: 10281
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.8907029083365796
    best_fixed_cost: 1.0253724731540312
  - scenario: train
    seed: 10282
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.11557316028149917
    best_fixed_cost: 0.2418130874566537
  - scenario: train
    seed: 10283
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03704565508312075
    best_fixed_cost: 0.037046124527581256
  - scenario: train
    seed: 10284
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.11118881443142485
    best_fixed_cost: 0.3167732506276728
  - scenario: train
    seed: 10285
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.6135347520161417
    best_fixed_cost: 0.8669327298143095
  - scenario: train
    seed: 10286
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.9810583964573714
    best_fixed_cost: 2.135650682540071
  - scenario: train
    seed: 10287
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.963551355641445
    best_fixed_cost: 6.028394688803594
  - scenario: train
    seed: 10288
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.02820583833500809
    best_fixed_cost: 0.030533589523754182
  - scenario: train
    seed: 10289
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.013682303688641229
    best_fixed_cost: 0.013682773133101733
  - scenario: train
    seed: 10290
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.09768576434640251
    best_fixed_cost: 0.09768623379086301
  - scenario: train
    seed: 10291
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.317906982072581
    best_fixed_cost: 8.708575060612525
  - scenario: train
    seed: 10292
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.1325969372300702
    best_fixed_cost: 1.227307116049198
  - scenario: train
    seed: 10293
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 7.403408607750064
    best_fixed_cost: 8.584065681093856
  - scenario: train
    seed: 10294
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 8.817468446300692
    best_fixed_cost: 11.353477771941524
  - scenario: train
    seed: 10295
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 12.677135040258728
    best_fixed_cost: 15.913999212715643
  - scenario: train
    seed: 10296
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.04302178463332318
    best_fixed_cost: 0.07196909891803033
  - scenario: train
    seed: 10297
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.6789866174307075
    best_fixed_cost: 4.828932141590133
  - scenario: train
    seed: 10298
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.725695871997399
    best_fixed_cost: 6.694951635252263
  - scenario: train
    seed: 10299
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.525564573045811
    best_fixed_cost: 6.039991043919041
  - scenario: train
    seed: 10300
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 6.178792680167579
    best_fixed_cost: 10.043168697353504
  - scenario: train
    seed: 10301
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.252641761232511
    best_fixed_cost: 7.602407985498353
  - scenario: train
    seed: 10302
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 9.95501033172011
    best_fixed_cost: 13.39165125747708
  - scenario: train
    seed: 10303
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.537924334909103
    best_fixed_cost: 8.150492637058512
  - scenario: train
    seed: 10304
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 3.10323665703522
    best_fixed_cost: 3.6274270942264426
  - scenario: train
    seed: 10305
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.26235531959124664
    best_fixed_cost: 2.8802846482664055
  - scenario: train
    seed: 10306
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.9501371648919232
    best_fixed_cost: 2.2077485670404795
  - scenario: train
    seed: 10307
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.11791248506641952
    best_fixed_cost: 0.1658089967777167
  - scenario: train
    seed: 10308
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.0348949737776556
    best_fixed_cost: 0.03829989968380691
  - scenario: train
    seed: 10309
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.460892921794145
    best_fixed_cost: 6.31307979886729
  - scenario: train
    seed: 10310
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.515294079775328
    best_fixed_cost: 8.67928208968126
  - scenario: train
    seed: 10311
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009385990667310192
    best_fixed_cost: 0.009386460111770696
  - scenario: train
    seed: 10312
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.05411990882345968
    best_fixed_cost: 0.5817302679724672
  - scenario: train
    seed: 10313
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.07899357832596947
    best_fixed_cost: 0.07899404777042997
  - scenario: train
    seed: 10314
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 2.5317055964395485
    best_fixed_cost: 2.5330253988094817
  - scenario: train
    seed: 10315
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.378361786290264
    best_fixed_cost: 9.117718518896192
  - scenario: train
    seed: 10316
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.454311367058872
    best_fixed_cost: 10.1747798159587
  - scenario: train
    seed: 10317
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.3051035724570793
    best_fixed_cost: 0.5055244968311589
  - scenario: train
    seed: 10318
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 5.136802090562756
    best_fixed_cost: 5.573769618074556
  - scenario: train
    seed: 10319
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 9.397270014480709
    best_fixed_cost: 10.809399294563908
  - scenario: train
    seed: 10320
    m_c: 1000.0
    b_c: 31622.776601683792
    total_cost: 1.8971276562092159
    best_fixed_cost: 1.962194715523639
  - scenario: train
    seed: 10321
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 11.682530282085864
    best_fixed_cost: 15.377405260538826
  - scenario: train
    seed: 10322
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 14.897783684879364
    best_fixed_cost: 20.95446388851134
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.06388025268899108
    best_fixed_cost: 0.15052805460379987
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.057529556865530816
    best_fixed_cost: 1.1198645585752685
  - scenario: train
    seed: 10325
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03657766543810656
    best_fixed_cost: 0.036578134882567066
  - scenario: train
    seed: 10326
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.970358166262545
    best_fixed_cost: 10.781391660628854
  - scenario: train
    seed: 10327
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 10.822696816764704
    best_fixed_cost: 13.973362469382762
  - scenario: train
    seed: 10328
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.468282539271515
    best_fixed_cost: 10.647023809300283
  - scenario: train
    seed: 10329
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 2.0505024058264385
    best_fixed_cost: 3.229301452025093
  - scenario: train
    seed: 10330
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 8.536038179151902
    best_fixed_cost: 11.567477035077538
  - scenario: train
    seed: 10331
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.06645927322167502
    best_fixed_cost: 0.08064025833357179
  - scenario: train
    seed: 10332
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.05398645650100603
    best_fixed_cost: 0.059043762197606285
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.0811386208642683
    best_fixed_cost: 0.08122259988217159
  - scenario: train
    seed: 10334
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 3.307694956482314
    best_fixed_cost: 5.966868382362019
  - scenario: train
    seed: 10335
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 14.741819850381574
    best_fixed_cost: 21.52296382934874
  - scenario: train
    seed: 10336
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.948298262492958
    best_fixed_cost: 12.114008932930322
  - scenario: train
    seed: 10337
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.433007673273997
    best_fixed_cost: 4.470955032638548
  - scenario: train
    seed: 10338
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.47247580397355066
    best_fixed_cost: 0.7046270052930491
  - scenario: train
    seed: 10339
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.0601659928576104
    best_fixed_cost: 1.418913564937374
  - scenario: train
    seed: 10340
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 15.434329153681606
    best_fixed_cost: 20.754188037543823
  - scenario: train
    seed: 10341
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.6781947374564223
    best_fixed_cost: 1.0781894728232808
  - scenario: train
    seed: 10342
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.015157073810780793
    best_fixed_cost: 0.01824372021650992
  - scenario: train
    seed: 10343
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.107878301694146
    best_fixed_cost: 5.868452015105904
  - scenario: train
    seed: 10344
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.5692513217804565
    best_fixed_cost: 3.8895358758051186
  - scenario: train
    seed: 10345
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 6.000719441088187
    best_fixed_cost: 6.5731106171178055
  - scenario: train
    seed: 10346
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 14.448895013790102
    best_fixed_cost: 18.7618356150251
  - scenario: train
    seed: 10347
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 12.496054641942159
    best_fixed_cost: 15.816891296395797
  - scenario: train
    seed: 10348
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 7.626431121867607
    best_fixed_cost: 9.808278797395417
  - scenario: train
    seed: 10349
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.25631146472337174
    best_fixed_cost: 0.8774912303911756
  - scenario: train
    seed: 10350
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 11.665304428969277
    best_fixed_cost: 16.092475955241877
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.01717820181126369
    best_fixed_cost: 0.017381958496596524
  - scenario: train
    seed: 10352
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05825860812702557
    best_fixed_cost: 0.05825907757148607
  - scenario: train
    seed: 10353
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.09751938930408573
    best_fixed_cost: 0.1643045181455334
  - scenario: train
    seed: 10354
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.980693215879856
    best_fixed_cost: 9.373903326996764
  - scenario: train
    seed: 10355
    m_c: 10000.0
    b_c: 316227.7660168379
    total_cost: 4.29748630719631
    best_fixed_cost: 4.693435961546916
  - scenario: train
    seed: 10356
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 2.4668241022683275
    best_fixed_cost: 2.906980618051363
  - scenario: train
    seed: 10357
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.436074534481252
    best_fixed_cost: 8.195964315547842
  - scenario: train
    seed: 10358
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 5.647457305948291
    best_fixed_cost: 7.136460183710816
  - scenario: train
    seed: 10359
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.491066945246382
    best_fixed_cost: 3.4620666392931727
  - scenario: train
    seed: 10360
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 1.1659030913762083
    best_fixed_cost: 1.6608479196266992
  - scenario: train
    seed: 10361
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.908239241876272
    best_fixed_cost: 10.202158923558533
  - scenario: train
    seed: 10362
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.431299308151207
    best_fixed_cost: 6.7819810521224735
  - scenario: train
    seed: 10363
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 2.551929280007693
    best_fixed_cost: 3.1434895901907938
  - scenario: train
    seed: 10364
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.2591389057167032
    best_fixed_cost: 0.40522749062448515
  - scenario: train
    seed: 10365
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.37795411797450557
    best_fixed_cost: 2.7569622802282128
  - scenario: train
    seed: 10366
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008288489021591605
    best_fixed_cost: 0.00828895846605211
  - scenario: train
    seed: 10367
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.2863662314364774
    best_fixed_cost: 0.6743613555464887
  - scenario: train
    seed: 10368
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 6.3036151499820665
    best_fixed_cost: 7.65741244167657
  - scenario: train
    seed: 10369
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 7.593348147392108
    best_fixed_cost: 8.39592262749525
  - scenario: train
    seed: 10370
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 5.432415093068036
    best_fixed_cost: 5.432415093068036
  - scenario: train
    seed: 10371
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 1.410624244427824
    best_fixed_cost: 3.0702279008236855
  - scenario: train
    seed: 10372
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.8217810042061497
    best_fixed_cost: 4.068217352055717
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.07149810281803283
    best_fixed_cost: 0.10349272432153057
  - scenario: train
    seed: 10374
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 16.911377013031466
    best_fixed_cost: 23.392955919051435
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.03605313045469756
    best_fixed_cost: 0.07674212657524794
  - scenario: train
    seed: 10376
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.03120159788130909
    best_fixed_cost: 0.03280548172332409
  - scenario: train
    seed: 10377
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.917482744908751
    best_fixed_cost: 4.7692353278875546
  - scenario: train
    seed: 10378
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.11251722494128709
    best_fixed_cost: 0.11251769438574759
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.03828389478541043
    best_fixed_cost: 0.03862863626247829
  - scenario: train
    seed: 10380
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 4.008782758180131
    best_fixed_cost: 4.476873266235442
  - scenario: train
    seed: 10381
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.9246062064085625
    best_fixed_cost: 3.0692471810603554
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.09105206797782918
    best_fixed_cost: 6.554934072843947
  - scenario: train
    seed: 10383
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 11.72389357177362
    best_fixed_cost: 15.533943100062881
  - scenario: train
    seed: 10384
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.5659601794085174
    best_fixed_cost: 3.857563925884843
  - scenario: train
    seed: 10385
    m_c: 1000.0
    b_c: 56234.13251903491
    total_cost: 0.32729801338877723
    best_fixed_cost: 0.3460246042917406
  - scenario: train
    seed: 10386
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.19502464346008902
    best_fixed_cost: 1.6356456638258208
  - scenario: train
    seed: 10387
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 2.3991912211670026
    best_fixed_cost: 5.193604236723436
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.07473521685660131
    best_fixed_cost: 1.5661996688402724
  - scenario: train
    seed: 10389
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.43623848014057
    best_fixed_cost: 9.929332843411734
  - scenario: train
    seed: 10390
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.9745426607285503
    best_fixed_cost: 2.182520100559071
  - scenario: train
    seed: 10391
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 5.62728641173227
    best_fixed_cost: 6.868541267429611
  - scenario: train
    seed: 10392
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 6.178462920989591
    best_fixed_cost: 8.439107515102885
  - scenario: train
    seed: 10393
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 14.461733599186031
    best_fixed_cost: 18.531350572518058
  - scenario: train
    seed: 10394
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 6.541057925092507
    best_fixed_cost: 8.350332160366335
  - scenario: train
    seed: 10395
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.04832786936749977
    best_fixed_cost: 0.048328338811960275
  - scenario: train
    seed: 10396
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.14647455861560008
    best_fixed_cost: 0.24924890965710936
  - scenario: train
    seed: 10397
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007355059476369049
    best_fixed_cost: 0.007355528920829553
  - scenario: train
    seed: 10398
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.1463606531665333
    best_fixed_cost: 3.1623063550262835
  - scenario: train
    seed: 10399
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.8440066472397763
    best_fixed_cost: 4.332514743414528
  - scenario: train
    seed: 10400
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.761233218715333
    best_fixed_cost: 3.641838328468241
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.07319197829897041
    best_fixed_cost: 0.3470728818144647
  - scenario: train
    seed: 10402
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.3855844477548403
    best_fixed_cost: 0.5714742925353854
  - scenario: train
    seed: 10403
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 8.212758935226258
    best_fixed_cost: 12.920839408993487
  - scenario: train
    seed: 10404
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.100362258973919
    best_fixed_cost: 4.5702775840586485
  - scenario: train
    seed: 10405
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.05489382264040265
    best_fixed_cost: 0.05700921205788671
  - scenario: train
    seed: 10406
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 4.8772632816440025
    best_fixed_cost: 6.492401222827156
  - scenario: train
    seed: 10407
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 3.5287471719389085
    best_fixed_cost: 4.391819833241264
  - scenario: train
    seed: 10408
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.007937751625272
    best_fixed_cost: 7.286500156689646
  - scenario: train
    seed: 10409
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 3.5566997956005664
    best_fixed_cost: 3.6006165703659856
  - scenario: train
    seed: 10410
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.119341110671597
    best_fixed_cost: 12.242498270246204
  - scenario: train
    seed: 10411
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.15125322378133163
    best_fixed_cost: 0.24217810084783423
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.0155366686384281
    best_fixed_cost: 0.015636801224219465
  - scenario: train
    seed: 10413
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.031952132954892354
    best_fixed_cost: 0.03195260239935286
  - scenario: train
    seed: 10414
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.930529522502062
    best_fixed_cost: 3.0955513006937165
  - scenario: train
    seed: 10415
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05541120225574742
    best_fixed_cost: 0.05541167170020793
  - scenario: train
    seed: 10416
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 11.928694915278196
    best_fixed_cost: 14.306488979573448
  - scenario: train
    seed: 10417
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.748802915922503
    best_fixed_cost: 8.160969659262726
  - scenario: train
    seed: 10418
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.0363534669946155
    best_fixed_cost: 8.810394690865712
  - scenario: train
    seed: 10419
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.692120282041087
    best_fixed_cost: 6.5331061848633825
  - scenario: train
    seed: 10420
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.021570094901488295
    best_fixed_cost: 0.0215705643459488
  - scenario: train
    seed: 10421
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.03230928015163207
    best_fixed_cost: 0.03614536458748653
  - scenario: train
    seed: 10422
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.7422347805080216
    best_fixed_cost: 3.10479599369974
  - scenario: train
    seed: 10423
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.12029869592154291
    best_fixed_cost: 0.9119219277216074
  - scenario: train
    seed: 10424
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.817388901892325
    best_fixed_cost: 8.062581513775688
  - scenario: train
    seed: 10425
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 3.47275979605351
    best_fixed_cost: 6.758387632537528
  - scenario: train
    seed: 10426
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 5.656341829566126
    best_fixed_cost: 12.336207250935406
  - scenario: train
    seed: 10427
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.211393045681945
    best_fixed_cost: 3.2008071272151906
  - scenario: train
    seed: 10428
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0784457285481063
    best_fixed_cost: 0.0784461979925668
  - scenario: train
    seed: 10429
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.8309104537109064
    best_fixed_cost: 4.749655253857362
  - scenario: train
    seed: 10430
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 1.8806805394021808
    best_fixed_cost: 2.7965288434417066
  - scenario: train
    seed: 10431
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.641014085225992
    best_fixed_cost: 6.154619758198762
  - scenario: train
    seed: 10432
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 14.497136397694915
    best_fixed_cost: 18.83317080852736
  - scenario: train
    seed: 10433
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 4.475768268423899
    best_fixed_cost: 5.8445912105339
  - scenario: train
    seed: 10434
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.05483297165128421
    best_fixed_cost: 0.0925135589237955
  - scenario: train
    seed: 10435
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.019677708325486425
    best_fixed_cost: 0.01967817776994693
  - scenario: train
    seed: 10436
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.845606241540842
    best_fixed_cost: 6.714921577001123
  - scenario: train
    seed: 10437
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 13.048449491852189
    best_fixed_cost: 17.612429700943302
  - scenario: train
    seed: 10438
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 10.673136056229069
    best_fixed_cost: 13.184852477281881
  - scenario: train
    seed: 10439
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.979822647604717
    best_fixed_cost: 2.088016042676385
  - scenario: train
    seed: 10440
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 4.908565655247906
    best_fixed_cost: 6.727578021826271
  - scenario: train
    seed: 10441
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.041212558969352
    best_fixed_cost: 7.30946772262946
  - scenario: train
    seed: 10442
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 10.95960024196133
    best_fixed_cost: 14.442211721483375
  - scenario: train
    seed: 10443
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.71635750945085
    best_fixed_cost: 9.740470169219963
  - scenario: train
    seed: 10444
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 8.101280742821265
    best_fixed_cost: 12.219710381180699
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.07750658111518852
    best_fixed_cost: 0.09571441494193211
  - scenario: train
    seed: 10446
    m_c: 10.0
    b_c: 1000.0
    total_cost: 9.983642381358102
    best_fixed_cost: 12.951279427532347
  - scenario: train
    seed: 10447
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 16.807273752746116
    best_fixed_cost: 21.979309057867336
  - scenario: train
    seed: 10448
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 10.733902447128042
    best_fixed_cost: 13.41790599467359
  - scenario: train
    seed: 10449
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0813005125758077
    best_fixed_cost: 2.8381710213515636
  - scenario: train
    seed: 10450
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.9185565536354837
    best_fixed_cost: 1.0293077887305495
  - scenario: train
    seed: 10451
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 2.431679502857061
    best_fixed_cost: 2.4358626575264166
  - scenario: train
    seed: 10452
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 15.43586798582414
    best_fixed_cost: 19.833903597658157
  - scenario: train
    seed: 10453
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.9288922038216895
    best_fixed_cost: 1.277451752594398
  - scenario: train
    seed: 10454
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.680720844616152
    best_fixed_cost: 6.327496319156155
  - scenario: train
    seed: 10455
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 4.206839253537901
    best_fixed_cost: 11.855769054595559
  - scenario: train
    seed: 10456
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.0037204139035527
    best_fixed_cost: 1.0226702292861611
  - scenario: train
    seed: 10457
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.7242941909960549
    best_fixed_cost: 0.814465404097428
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.01981724609663416
    best_fixed_cost: 0.04862840835606599
  - scenario: train
    seed: 10459
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.4229952967386874
    best_fixed_cost: 1.6401300179094405
  - scenario: train
    seed: 10460
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.3788031094649529
    best_fixed_cost: 2.966069246873215
  - scenario: train
    seed: 10461
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.5738096427541224
    best_fixed_cost: 1.5743275110364419
  - scenario: train
    seed: 10462
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.337874972639494
    best_fixed_cost: 8.144352734454204
  - scenario: train
    seed: 10463
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.020835563254242868
    best_fixed_cost: 0.020836032698703374
  - scenario: train
    seed: 10464
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 4.7201706984372045
    best_fixed_cost: 5.86076466202987
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.10251048797120223
    best_fixed_cost: 0.10377942967254808
  - scenario: train
    seed: 10466
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.512939750028346
    best_fixed_cost: 1.571564039328363
  - scenario: train
    seed: 10467
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.16663625199285928
    best_fixed_cost: 0.29931683433382544
  - scenario: train
    seed: 10468
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 2.345656537984258
    best_fixed_cost: 2.558763282942967
  - scenario: train
    seed: 10469
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.1757936502170803
    best_fixed_cost: 2.191628911631803
  - scenario: train
    seed: 10470
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.436607538918374
    best_fixed_cost: 8.486845309934674
  - scenario: train
    seed: 10471
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 9.629173096077816
    best_fixed_cost: 12.734867184969678
  - scenario: train
    seed: 10472
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008731910079511714
    best_fixed_cost: 0.008732379523972218
  - scenario: train
    seed: 10473
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.014727962975159454
    best_fixed_cost: 0.014728432419619958
  - scenario: train
    seed: 10474
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.0898929280307716
    best_fixed_cost: 2.4943833759934915
  - scenario: train
    seed: 10475
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.730436110638388
    best_fixed_cost: 2.9109183825099145
  - scenario: train
    seed: 10476
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 14.179708335838754
    best_fixed_cost: 18.171702772314237
  - scenario: train
    seed: 10477
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.011775031747862933
    best_fixed_cost: 0.011775501192323437
  - scenario: train
    seed: 10478
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.026381391125497294
    best_fixed_cost: 0.0263818605699578
  - scenario: train
    seed: 10479
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.8870390198066804
    best_fixed_cost: 2.957985053495079
  - scenario: train
    seed: 10480
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.14699200325409398
    best_fixed_cost: 0.22173837497773793
  - scenario: train
    seed: 10481
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.0580396947642687
    best_fixed_cost: 3.0580396947642687
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.07083310763850857
    best_fixed_cost: 0.07119782658131975
  - scenario: train
    seed: 10483
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.17599334065330818
    best_fixed_cost: 0.7567661029921628
  - scenario: train
    seed: 10484
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015961883440584242
    best_fixed_cost: 0.01596235288504475
  - scenario: train
    seed: 10485
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.2321400001167793
    best_fixed_cost: 2.394283377605517
  - scenario: train
    seed: 10486
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.5606404820622586
    best_fixed_cost: 0.7098464187461314
  - scenario: train
    seed: 10487
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.7507981473938525
    best_fixed_cost: 1.8856773176362416
  - scenario: train
    seed: 10488
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.047524135292030305
    best_fixed_cost: 0.04752460473649081
  - scenario: train
    seed: 10489
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.08584812841326503
    best_fixed_cost: 0.18404461535245867
  - scenario: train
    seed: 10490
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.10830086492190807
    best_fixed_cost: 0.3746401693744803
  - scenario: train
    seed: 10491
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 13.53660335232944
    best_fixed_cost: 17.07283752238349
  - scenario: train
    seed: 10492
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.449757178489442
    best_fixed_cost: 8.484860047885274
  - scenario: train
    seed: 10493
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.2050527082792022
    best_fixed_cost: 1.4971855658764317
  - scenario: train
    seed: 10494
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.4082379106537544
    best_fixed_cost: 1.8563078948858178
  - scenario: train
    seed: 10495
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 3.8159621890318656
    best_fixed_cost: 5.991236605832479
  - scenario: train
    seed: 10496
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06112476909874039
    best_fixed_cost: 0.0611252385432009
  - scenario: train
    seed: 10497
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 10.990497047867914
    best_fixed_cost: 14.160570724335335
  - scenario: train
    seed: 10498
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.3320763715637556
    best_fixed_cost: 1.8315551588915373
  - scenario: train
    seed: 10499
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.4488543144686
    best_fixed_cost: 7.767648780770581
  open: true
- preference: 0.75
  oracle_const: 2.139772527331705
  best_fixed: 2.6683784298439006
  ratio: 0.8018999491975661
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 100000.0
    b_c: 316227.7660168379
    total_cost: 0.032791423634992996
    best_fixed_cost: 0.06492374646612696
  - scenario: paper_fig7
    seed: 101
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.03307022018240098
    best_fixed_cost: 0.10096705303984871
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.050093341908622094
    best_fixed_cost: 0.13991919533533625
  - scenario: paper_fig7
    seed: 103
    m_c: 100000.0
    b_c: 562341.3251903491
    total_cost: 0.04467647519537395
    best_fixed_cost: 0.12793901993876527
  - scenario: paper_fig11
    seed: 100
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.6988134361267959
    best_fixed_cost: 0.9195898749836744
  - scenario: paper_fig11
    seed: 101
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.7483186453533504
    best_fixed_cost: 0.975077971762036
  - scenario: paper_fig11
    seed: 102
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.7535677441654357
    best_fixed_cost: 0.9846150947353023
  - scenario: paper_fig11
    seed: 103
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.704278040352064
    best_fixed_cost: 0.9214914161996511
  - scenario: paper_fig12
    seed: 100
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.266612410018134
    best_fixed_cost: 3.0794136788863735
  - scenario: paper_fig12
    seed: 101
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2059135750113295
    best_fixed_cost: 3.017365923963109
  - scenario: paper_fig12
    seed: 102
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2738429396455793
    best_fixed_cost: 3.0599537349474497
  - scenario: paper_fig12
    seed: 103
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.350119605681339
    best_fixed_cost: 3.0850057461981826
  - scenario: paper_fig13
    seed: 100
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.021988001195309
    best_fixed_cost: 1.15820859569377
  - scenario: paper_fig13
    seed: 101
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9574318254164785
    best_fixed_cost: 1.080366734623965
  - scenario: paper_fig13
    seed: 102
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9566436664829457
    best_fixed_cost: 1.0749133648755602
  - scenario: paper_fig13
    seed: 103
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.0357539247798644
    best_fixed_cost: 1.173909884002667
  - scenario: paper_fig14
    seed: 100
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.248416089288241
    best_fixed_cost: 1.3419904379421377
  - scenario: paper_fig14
    seed: 101
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.2706905668811384
    best_fixed_cost: 1.3922530685928467
  - scenario: paper_fig14
    seed: 102
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.295172476700619
    best_fixed_cost: 1.415954943802287
  - scenario: paper_fig14
    seed: 103
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3073131883429316
    best_fixed_cost: 1.4287599349843154
  - scenario: train
    seed: 10000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.3758816268604313
    best_fixed_cost: 2.8040578302381225
  - scenario: train
    seed: 10001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.4703751885386613
    best_fixed_cost: 4.128868779703861
  - scenario: train
    seed: 10002
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.2850929582823998
    best_fixed_cost: 2.6114941488629677
  - scenario: train
    seed: 10003
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.475469845895907
    best_fixed_cost: 1.6458231540316144
  - scenario: train
    seed: 10004
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.21010274728603404
    best_fixed_cost: 0.26884010389232055
  - scenario: train
    seed: 10005
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.014722771886172128
    best_fixed_cost: 0.019747752621491844
  - scenario: train
    seed: 10006
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 5.161910189941528
    best_fixed_cost: 6.897936092408449
  - scenario: train
    seed: 10007
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 6.0273703882447585
    best_fixed_cost: 7.519444565594379
  - scenario: train
    seed: 10008
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.925256004208856
    best_fixed_cost: 2.283054595597699
  - scenario: train
    seed: 10009
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.1316417739141118
    best_fixed_cost: 1.2017801424889036
  - scenario: train
    seed: 10010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.087818409367833
    best_fixed_cost: 6.089466575930784
  - scenario: train
    seed: 10011
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.346093706706868
    best_fixed_cost: 3.346093706706868
  - scenario: train
    seed: 10012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.5173457058196647
    best_fixed_cost: 2.8091064190369606
  - scenario: train
    seed: 10013
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.015275921527662929
    best_fixed_cost: 0.1783371199152021
  - scenario: train
    seed: 10014
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004177038147722698
    best_fixed_cost: 0.004180374258798709
  - scenario: train
    seed: 10015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.9208161401356727
    best_fixed_cost: 4.791409073655745
  - scenario: train
    seed: 10016
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.056696264213298056
    best_fixed_cost: 0.0786496900461383
  - scenario: train
    seed: 10017
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.282428130612298
    best_fixed_cost: 3.8952139695366266
  - scenario: train
    seed: 10018
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.4202674687554642
    best_fixed_cost: 0.46625543559842164
  - scenario: train
    seed: 10019
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.0516332370922477
    best_fixed_cost: 0.07113537947713926
  - scenario: train
    seed: 10020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007789697977906209
    best_fixed_cost: 0.00779303408898222
  - scenario: train
    seed: 10021
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.019889985621873538
    best_fixed_cost: 0.019893321732949547
  - scenario: train
    seed: 10022
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.6773303963773151
    best_fixed_cost: 0.6842949742405153
  - scenario: train
    seed: 10023
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.4157739761567596
    best_fixed_cost: 3.601563390940179
  - scenario: train
    seed: 10024
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.0632199404115066
    best_fixed_cost: 3.600402858761102
  - scenario: train
    seed: 10025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.03027220814289904
    best_fixed_cost: 0.0684838045771824
  - scenario: train
    seed: 10026
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.2628310398643714
    best_fixed_cost: 1.425904731833925
  - scenario: train
    seed: 10027
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.3295664796828263
    best_fixed_cost: 2.0986397567064796
  - scenario: train
    seed: 10028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007665523797372557
    best_fixed_cost: 0.007668859908448568
  - scenario: train
    seed: 10029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004102699692399488
    best_fixed_cost: 0.004106035803475499
  - scenario: train
    seed: 10030
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.8149182289542736
    best_fixed_cost: 2.1543437690475358
  - scenario: train
    seed: 10031
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012776820349023289
    best_fixed_cost: 0.0127801564600993
  - scenario: train
    seed: 10032
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.2003950663180087
    best_fixed_cost: 5.551234202885349
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.005318457536440923
    best_fixed_cost: 0.006465560617665063
  - scenario: train
    seed: 10034
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0094083371077303
    best_fixed_cost: 2.0897398949658976
  - scenario: train
    seed: 10035
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.2837226571612588
    best_fixed_cost: 3.9238223489714357
  - scenario: train
    seed: 10036
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 3.2094081561795496
    best_fixed_cost: 3.786745060470905
  - scenario: train
    seed: 10037
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.550304738254084
    best_fixed_cost: 6.759798906002796
  - scenario: train
    seed: 10038
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.794248376763577
    best_fixed_cost: 1.5305209348884945
  - scenario: train
    seed: 10039
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.040214466648706954
    best_fixed_cost: 0.37225906850426627
  - scenario: train
    seed: 10040
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.639593237416572
    best_fixed_cost: 7.258723272449867
  - scenario: train
    seed: 10041
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 2.7583493980532663
    best_fixed_cost: 3.154150339868903
  - scenario: train
    seed: 10042
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 1.275708537579035
    best_fixed_cost: 1.4065130171968971
  - scenario: train
    seed: 10043
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 10.703248463550702
    best_fixed_cost: 10.703248463550702
  - scenario: train
    seed: 10044
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.669158038357143
    best_fixed_cost: 3.0367352741612437
  - scenario: train
    seed: 10045
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.969719818470581
    best_fixed_cost: 3.5408961365033473
  - scenario: train
    seed: 10046
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.5729667191788375
    best_fixed_cost: 0.6158322557135896
  - scenario: train
    seed: 10047
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.5734970275695828
    best_fixed_cost: 5.7440304558849755
  - scenario: train
    seed: 10048
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 3.931424283954392
    best_fixed_cost: 4.525252636826767
  - scenario: train
    seed: 10049
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.642528933168257
    best_fixed_cost: 0.741173571882751
  - scenario: train
    seed: 10050
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.508035176165095
    best_fixed_cost: 6.98890806827859
  - scenario: train
    seed: 10051
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.06508055841476809
    best_fixed_cost: 0.14067972571860127
  - scenario: train
    seed: 10052
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.6239753543799541
    best_fixed_cost: 0.6552764717536395
  - scenario: train
    seed: 10053
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.535855840071226
    best_fixed_cost: 5.794450612519714
  - scenario: train
    seed: 10054
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.779134889397775
    best_fixed_cost: 3.0084612381790916
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.028806035196066504
    best_fixed_cost: 1.557390108406108
  - scenario: train
    seed: 10056
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.30330045396643196
    best_fixed_cost: 0.5266290378751117
  - scenario: train
    seed: 10057
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.2498271395921232
    best_fixed_cost: 1.612520467942935
  - scenario: train
    seed: 10058
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 1.4597141463036911
    best_fixed_cost: 1.7721930384701026
  - scenario: train
    seed: 10059
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3097286069002398
    best_fixed_cost: 1.4252088636872564
  - scenario: train
    seed: 10060
    m_c: 31622.776601683792
    b_c: 5623.413251903491
    total_cost: 0.08265257326521369
    best_fixed_cost: 0.09946685047865055
  - scenario: train
    seed: 10061
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.3027275932557825
    best_fixed_cost: 1.5540442795754326
  - scenario: train
    seed: 10062
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.3030909323373505
    best_fixed_cost: 4.852652189736667
  - scenario: train
    seed: 10063
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.04476965269840584
    best_fixed_cost: 0.3155811701881299
  - scenario: train
    seed: 10064
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.39810190495930303
    best_fixed_cost: 0.4256537296563101
  - scenario: train
    seed: 10065
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03383020533802252
    best_fixed_cost: 0.03383354144909853
  - scenario: train
    seed: 10066
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 2.6017345125976554
    best_fixed_cost: 2.9430839969865557
  - scenario: train
    seed: 10067
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.4732975648317694
    best_fixed_cost: 4.121784272327582
  - scenario: train
    seed: 10068
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.6133642548050097
    best_fixed_cost: 1.0123169767927356
  - scenario: train
    seed: 10069
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.321076672173664
    best_fixed_cost: 8.321076672173664
  - scenario: train
    seed: 10070
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.005671545059523544
    best_fixed_cost: 0.005674881170599555
  - scenario: train
    seed: 10071
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.2624144193129099
    best_fixed_cost: 0.2899928969139732
  - scenario: train
    seed: 10072
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.5636134446684882
    best_fixed_cost: 0.5926669816448465
  - scenario: train
    seed: 10073
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.578633942710411
    best_fixed_cost: 8.578633942710411
  - scenario: train
    seed: 10074
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.0590771073361545
    best_fixed_cost: 1.199673837931266
  - scenario: train
    seed: 10075
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.03201796440121656
    best_fixed_cost: 0.05430741916354295
  - scenario: train
    seed: 10076
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.5864904119649392
    best_fixed_cost: 1.9775334773687319
  - scenario: train
    seed: 10077
    m_c: 1.0
    b_c: 1000.0
    total_cost: 6.616385460559708
    best_fixed_cost: 8.284302933510514
  - scenario: train
    seed: 10078
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 6.435273928199875
    best_fixed_cost: 6.6382157246899
  - scenario: train
    seed: 10079
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.0056953640549491594
    best_fixed_cost: 0.006536552820105945
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.01957611216519031
    best_fixed_cost: 0.029995217229583523
  - scenario: train
    seed: 10081
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.9307591029808098
    best_fixed_cost: 2.264848649592666
  - scenario: train
    seed: 10082
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.375223374183468
    best_fixed_cost: 6.108660840778773
  - scenario: train
    seed: 10083
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4135335922880126
    best_fixed_cost: 1.616861831716967
  - scenario: train
    seed: 10084
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004280066854994882
    best_fixed_cost: 0.004283402966070893
  - scenario: train
    seed: 10085
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.014968558651531962
    best_fixed_cost: 0.0419601021272002
  - scenario: train
    seed: 10086
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4803498983438634
    best_fixed_cost: 1.5707328306472348
  - scenario: train
    seed: 10087
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02256615877440995
    best_fixed_cost: 0.022569494885485958
  - scenario: train
    seed: 10088
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.611201569919443
    best_fixed_cost: 5.425525266006756
  - scenario: train
    seed: 10089
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.01835355533553978
    best_fixed_cost: 0.22819566871675995
  - scenario: train
    seed: 10090
    m_c: 3162.2776601683795
    b_c: 562341.3251903491
    total_cost: 2.263549275842306
    best_fixed_cost: 4.828167250073676
  - scenario: train
    seed: 10091
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.058383555705993226
    best_fixed_cost: 0.16521384033702327
  - scenario: train
    seed: 10092
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.2906304725343795
    best_fixed_cost: 5.612632309427251
  - scenario: train
    seed: 10093
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.7966094480080725
    best_fixed_cost: 6.301788534192298
  - scenario: train
    seed: 10094
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.042028727745886715
    best_fixed_cost: 0.29217295281732225
  - scenario: train
    seed: 10095
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.964582291007861
    best_fixed_cost: 3.996777198162577
  - scenario: train
    seed: 10096
    m_c: 3162.2776601683795
    b_c: 177827.94100389228
    total_cost: 4.52721179620163
    best_fixed_cost: 11.693034921911377
  - scenario: train
    seed: 10097
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.18852479852572093
    best_fixed_cost: 4.72688556568495
  - scenario: train
    seed: 10098
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 4.533310687298322
    best_fixed_cost: 5.361459482191928
  - scenario: train
    seed: 10099
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.739143738573343
    best_fixed_cost: 5.949968297043625
  - scenario: train
    seed: 10100
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 8.827219200675918
    best_fixed_cost: 9.506405315174721
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.022040193053950077
    best_fixed_cost: 0.16638620898811374
  - scenario: train
    seed: 10102
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.3707478588983246
    best_fixed_cost: 2.6433336928026
  - scenario: train
    seed: 10103
    m_c: 10.0
    b_c: 5623.413251903491
    total_cost: 0.3076154819668252
    best_fixed_cost: 0.33330481520936495
  - scenario: train
    seed: 10104
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.7429288990069023
    best_fixed_cost: 3.769720752499668
  - scenario: train
    seed: 10105
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05832768992743009
    best_fixed_cost: 0.0583310260385061
  - scenario: train
    seed: 10106
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.5936043212860107
    best_fixed_cost: 3.2727830823555792
  - scenario: train
    seed: 10107
    m_c: 100.0
    b_c: 1778.2794100389228
    total_cost: 6.06294530115205
    best_fixed_cost: 6.128694916310175
  - scenario: train
    seed: 10108
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.4756004972163264
    best_fixed_cost: 1.5376684849309394
  - scenario: train
    seed: 10109
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.158559490950794
    best_fixed_cost: 1.2077345216937598
  - scenario: train
    seed: 10110
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015079649203459094
    best_fixed_cost: 0.015082985314535105
  - scenario: train
    seed: 10111
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.05574284000683279
    best_fixed_cost: 0.08097186463320968
  - scenario: train
    seed: 10112
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.136098021521503
    best_fixed_cost: 8.136098021521503
  - scenario: train
    seed: 10113
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.347237815805624
    best_fixed_cost: 6.864806530661471
  - scenario: train
    seed: 10114
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.010503289547653224
    best_fixed_cost: 0.010506625658729235
  - scenario: train
    seed: 10115
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.12036554212523
    best_fixed_cost: 3.12036554212523
  - scenario: train
    seed: 10116
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.519311047772941
    best_fixed_cost: 2.5336103383777
  - scenario: train
    seed: 10117
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 0.25616205447959883
    best_fixed_cost: 0.31873410527381113
  - scenario: train
    seed: 10118
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 2.334363237747908
    best_fixed_cost: 2.8099890373505985
  - scenario: train
    seed: 10119
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.960122183425378
    best_fixed_cost: 2.398722835081679
  - scenario: train
    seed: 10120
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.21789940798748705
    best_fixed_cost: 0.23786113382037652
  - scenario: train
    seed: 10121
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.19641121288773017
    best_fixed_cost: 0.22948969832125832
  - scenario: train
    seed: 10122
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.5082864043607715
    best_fixed_cost: 5.744150035291084
  - scenario: train
    seed: 10123
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.25509362978594485
    best_fixed_cost: 0.6038212294351816
  - scenario: train
    seed: 10124
    m_c: 1.0
    b_c: 1000.0
    total_cost: 4.743353714453078
    best_fixed_cost: 5.104111644137863
  - scenario: train
    seed: 10125
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.12094756999362566
    best_fixed_cost: 0.3021620054479665
  - scenario: train
    seed: 10126
    m_c: 1000.0
    b_c: 10000.0
    total_cost: 0.2502497549233977
    best_fixed_cost: 0.27955053340697356
  - scenario: train
    seed: 10127
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.061350182295137425
    best_fixed_cost: 0.14863566895452054
  - scenario: train
    seed: 10128
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.022562069608934
    best_fixed_cost: 7.075007892493043
  - scenario: train
    seed: 10129
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 2.1859632870615986
    best_fixed_cost: 2.4926381380602645
  - scenario: train
    seed: 10130
    m_c: 100.0
    b_c: 100000.0
    total_cost: 3.4532662980405266
    best_fixed_cost: 4.391934391731491
  - scenario: train
    seed: 10131
    m_c: 100000.0
    b_c: 31622.776601683792
    total_cost: 0.3822590173880236
    best_fixed_cost: 0.4874818386992387
  - scenario: train
    seed: 10132
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.03933915900714224
    best_fixed_cost: 0.05302045769808673
  - scenario: train
    seed: 10133
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.1257814752749615
    best_fixed_cost: 2.2667285438985583
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.009502388971622523
    best_fixed_cost: 0.00972013173660868
  - scenario: train
    seed: 10135
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.563306100585844
    best_fixed_cost: 5.27041210224499
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.025428286489969656
    best_fixed_cost: 0.6979379817793092
  - scenario: train
    seed: 10137
    m_c: 10000.0
    b_c: 562.341325190349
    total_cost: 0.31682649464443235
    best_fixed_cost: 0.8992378540848767
  - scenario: train
    seed: 10138
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.036431186204101164
    best_fixed_cost: 0.5116265957295303
  - scenario: train
    seed: 10139
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.5721293846429826
    best_fixed_cost: 0.6754691120469715
  - scenario: train
    seed: 10140
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.4694721863004125
    best_fixed_cost: 2.8636978472493198
  - scenario: train
    seed: 10141
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.419436304137773
    best_fixed_cost: 3.015363159198875
  - scenario: train
    seed: 10142
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.955739911896799
    best_fixed_cost: 8.749835904940632
  - scenario: train
    seed: 10143
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.14736694449899515
    best_fixed_cost: 3.623739841143997
  - scenario: train
    seed: 10144
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008083552492250616
    best_fixed_cost: 0.008086888603326627
  - scenario: train
    seed: 10145
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 4.050548829091364
    best_fixed_cost: 5.225132935940376
  - scenario: train
    seed: 10146
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.272636319417375
    best_fixed_cost: 5.002072832656425
  - scenario: train
    seed: 10147
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 4.269508473036674
    best_fixed_cost: 4.374581657239286
  - scenario: train
    seed: 10148
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 3.019136410519605
    best_fixed_cost: 3.155839040760395
  - scenario: train
    seed: 10149
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 4.5215176638249
    best_fixed_cost: 5.759970202305853
  - scenario: train
    seed: 10150
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.6434169963064176
    best_fixed_cost: 0.6434169963064176
  - scenario: train
    seed: 10151
    m_c: 316.2277660168379
    b_c: 100.0
    total_cost: 0.07667089966422998
    best_fixed_cost: 0.11424639951678527
  - scenario: train
    seed: 10152
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01331384403288368
    best_fixed_cost: 0.013317180143959691
  - scenario: train
    seed: 10153
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.073476781575299
    best_fixed_cost: 4.900200934417037
  - scenario: train
    seed: 10154
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.224360747542136
    best_fixed_cost: 5.23028590979601
  - scenario: train
    seed: 10155
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 5.56970156961322
    best_fixed_cost: 6.6519278519153815
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.0062614135877305105
    best_fixed_cost: 0.011737468939302954
  - scenario: train
    seed: 10157
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 4.543248303238313
    best_fixed_cost: 5.47474519719208
  - scenario: train
    seed: 10158
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.9800493552997023
    best_fixed_cost: 3.236456775165129
  - scenario: train
    seed: 10159
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008752466422071118
    best_fixed_cost: 0.008755802533147129
  - scenario: train
    seed: 10160
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.9304292265465441
    best_fixed_cost: 2.252879835188812
  - scenario: train
    seed: 10161
    m_c: 1.0
    b_c: 1000.0
    total_cost: 7.466229229509499
    best_fixed_cost: 8.884004483878046
  - scenario: train
    seed: 10162
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.3297540745946743
    best_fixed_cost: 2.7911232677956663
  - scenario: train
    seed: 10163
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.075446251997569
    best_fixed_cost: 5.436386574006487
  - scenario: train
    seed: 10164
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.02308648324511764
    best_fixed_cost: 0.5018217927997889
  - scenario: train
    seed: 10165
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.05030097245438636
    best_fixed_cost: 0.5533386957193156
  - scenario: train
    seed: 10166
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.528850492133656
    best_fixed_cost: 5.819200756732475
  - scenario: train
    seed: 10167
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.8092578945243656
    best_fixed_cost: 1.9613931904045718
  - scenario: train
    seed: 10168
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.4854836039796215
    best_fixed_cost: 1.5530128888986323
  - scenario: train
    seed: 10169
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.220049615400481
    best_fixed_cost: 5.494882756692935
  - scenario: train
    seed: 10170
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.6001416017139154
    best_fixed_cost: 3.0877802373022156
  - scenario: train
    seed: 10171
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.01746472289466806
    best_fixed_cost: 0.059298830916424544
  - scenario: train
    seed: 10172
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.382338665625906
    best_fixed_cost: 5.90630836636313
  - scenario: train
    seed: 10173
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7872268381052978
    best_fixed_cost: 2.079720369660277
  - scenario: train
    seed: 10174
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.7060310936647936
    best_fixed_cost: 4.279078769168128
  - scenario: train
    seed: 10175
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.319796075533711
    best_fixed_cost: 5.691016389112849
  - scenario: train
    seed: 10176
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.13561866438288558
    best_fixed_cost: 0.18831021332187114
  - scenario: train
    seed: 10177
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007404393513489315
    best_fixed_cost: 0.007407729624565326
  - scenario: train
    seed: 10178
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.1063509854201654
    best_fixed_cost: 3.3742095317047194
  - scenario: train
    seed: 10179
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.563985602769385
    best_fixed_cost: 8.016863571379657
  - scenario: train
    seed: 10180
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.8325875431158005
    best_fixed_cost: 3.73110448900089
  - scenario: train
    seed: 10181
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008965147984913062
    best_fixed_cost: 0.008968484095989073
  - scenario: train
    seed: 10182
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.7605466223391515
    best_fixed_cost: 7.7605466223391515
  - scenario: train
    seed: 10183
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.1421488727413569
    best_fixed_cost: 11.175954036309028
  - scenario: train
    seed: 10184
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.12786749759170393
    best_fixed_cost: 0.16559087865657846
  - scenario: train
    seed: 10185
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.01764477538154625
    best_fixed_cost: 0.01809917880312289
  - scenario: train
    seed: 10186
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06139617067372971
    best_fixed_cost: 0.06139950678480572
  - scenario: train
    seed: 10187
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.947286007357259
    best_fixed_cost: 6.0759432590955855
  - scenario: train
    seed: 10188
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.378058583173863
    best_fixed_cost: 1.0346469661960815
  - scenario: train
    seed: 10189
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.8772875746743107
    best_fixed_cost: 4.574082217258708
  - scenario: train
    seed: 10190
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 4.585982205886369
    best_fixed_cost: 4.585982205886369
  - scenario: train
    seed: 10191
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.80960376025263
    best_fixed_cost: 2.484826451897259
  - scenario: train
    seed: 10192
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.2543788868643007
    best_fixed_cost: 1.3327351835701111
  - scenario: train
    seed: 10193
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.7905507039466044
    best_fixed_cost: 2.062508147175183
  - scenario: train
    seed: 10194
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.0084558630686613
    best_fixed_cost: 8.918848331014711
  - scenario: train
    seed: 10195
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.07646109795082183
    best_fixed_cost: 0.15770614714926615
  - scenario: train
    seed: 10196
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.0744338946050709
    best_fixed_cost: 0.08570361560646415
  - scenario: train
    seed: 10197
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.5727986058651017
    best_fixed_cost: 0.6574066055721995
  - scenario: train
    seed: 10198
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01326666747390446
    best_fixed_cost: 0.013270003584980471
  - scenario: train
    seed: 10199
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.4906309919233669
    best_fixed_cost: 0.6407056116846138
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.05301602783630967
    best_fixed_cost: 0.08911068730343667
  - scenario: train
    seed: 10201
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.9629109419072873
    best_fixed_cost: 1.0254184020163597
  - scenario: train
    seed: 10202
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.9896620543978787
    best_fixed_cost: 3.03880814356955
  - scenario: train
    seed: 10203
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.05139862812383903
    best_fixed_cost: 0.05140196423491504
  - scenario: train
    seed: 10204
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.634216320666866
    best_fixed_cost: 1.9728703723447891
  - scenario: train
    seed: 10205
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.9259370551053734
    best_fixed_cost: 3.6305932703579638
  - scenario: train
    seed: 10206
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.521970924915341
    best_fixed_cost: 4.9397988565813655
  - scenario: train
    seed: 10207
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.517666057122668
    best_fixed_cost: 7.794687863891531
  - scenario: train
    seed: 10208
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 3.028893057425434
    best_fixed_cost: 3.9921681871499213
  - scenario: train
    seed: 10209
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 3.239200361060222
    best_fixed_cost: 5.783256834250632
  - scenario: train
    seed: 10210
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.340343290824345
    best_fixed_cost: 8.340343290824345
  - scenario: train
    seed: 10211
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 2.638180498344814
    best_fixed_cost: 2.909608631773897
  - scenario: train
    seed: 10212
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.44782319707345
    best_fixed_cost: 6.2030833767432005
  - scenario: train
    seed: 10213
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.19475378542439664
    best_fixed_cost: 0.21188402081697089
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.19769587415419596
    best_fixed_cost: 0.26896093639985075
  - scenario: train
    seed: 10215
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.22501400045800526
    best_fixed_cost: 0.6430500111997405
  - scenario: train
    seed: 10216
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.801126268777115
    best_fixed_cost: 6.420556552726271
  - scenario: train
    seed: 10217
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.3132739478074131
    best_fixed_cost: 0.4513467487842937
  - scenario: train
    seed: 10218
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.5671196683481988
    best_fixed_cost: 0.7846654226072783
  - scenario: train
    seed: 10219
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.4575665314647899
    best_fixed_cost: 1.5903369387137847
  - scenario: train
    seed: 10220
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.710873230470838
    best_fixed_cost: 3.2391727240575423
  - scenario: train
    seed: 10221
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.607952551744457
    best_fixed_cost: 1.6874740995564206
  - scenario: train
    seed: 10222
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.7199690218960004
    best_fixed_cost: 3.2118352697530517
  - scenario: train
    seed: 10223
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004964964500055947
    best_fixed_cost: 0.004968300611131958
  - scenario: train
    seed: 10224
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3197650721543444
    best_fixed_cost: 1.485120419491392
  - scenario: train
    seed: 10225
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.304607353000007
    best_fixed_cost: 7.820767675247308
  - scenario: train
    seed: 10226
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009657881214095613
    best_fixed_cost: 0.009661217325171624
  - scenario: train
    seed: 10227
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.482386565349842
    best_fixed_cost: 2.976217777476999
  - scenario: train
    seed: 10228
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.6916603667011865
    best_fixed_cost: 7.6916603667011865
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.055604871831774295
    best_fixed_cost: 1.8594350074624857
  - scenario: train
    seed: 10230
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.010796975916159256
    best_fixed_cost: 1.232858017958559
  - scenario: train
    seed: 10231
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.3483103907438228
    best_fixed_cost: 2.2888873023325633
  - scenario: train
    seed: 10232
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 5.229926909748656
    best_fixed_cost: 5.229926909748656
  - scenario: train
    seed: 10233
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.57662892348887
    best_fixed_cost: 0.7490455131604591
  - scenario: train
    seed: 10234
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 1.0236709334301117
    best_fixed_cost: 1.193744960981379
  - scenario: train
    seed: 10235
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.656203845981316
    best_fixed_cost: 5.550552261365319
  - scenario: train
    seed: 10236
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.094858647669253
    best_fixed_cost: 3.094858647669253
  - scenario: train
    seed: 10237
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.032283999679448
    best_fixed_cost: 6.623089708549115
  - scenario: train
    seed: 10238
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.017367411829810598
    best_fixed_cost: 0.024891789594133167
  - scenario: train
    seed: 10239
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.3076777697432544
    best_fixed_cost: 4.621124383964575
  - scenario: train
    seed: 10240
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.21696160549289517
    best_fixed_cost: 0.27412474911352064
  - scenario: train
    seed: 10241
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.749959297078421
    best_fixed_cost: 2.1380480644247815
  - scenario: train
    seed: 10242
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.007421639361509957
    best_fixed_cost: 0.011040887974499793
  - scenario: train
    seed: 10243
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.05155734053505021
    best_fixed_cost: 6.299422466558652
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.007953119976251186
    best_fixed_cost: 0.008108938066827954
  - scenario: train
    seed: 10245
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.012601270290088225
    best_fixed_cost: 0.021264414020417056
  - scenario: train
    seed: 10246
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.8463591330913058
    best_fixed_cost: 0.8536696084172023
  - scenario: train
    seed: 10247
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.290620447810359
    best_fixed_cost: 1.3593989846141203
  - scenario: train
    seed: 10248
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.2548524551634549
    best_fixed_cost: 0.37708100543982936
  - scenario: train
    seed: 10249
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009635136233957254
    best_fixed_cost: 0.009638472345033264
  - scenario: train
    seed: 10250
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.9305887098313836
    best_fixed_cost: 1.1095713794169362
  - scenario: train
    seed: 10251
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.811743179528637
    best_fixed_cost: 2.291402495415899
  - scenario: train
    seed: 10252
    m_c: 10000.0
    b_c: 1778.2794100389228
    total_cost: 0.255588076281925
    best_fixed_cost: 0.43031674469571696
  - scenario: train
    seed: 10253
    m_c: 316.2277660168379
    b_c: 17782.794100389227
    total_cost: 0.1681180739211552
    best_fixed_cost: 0.1950429672654146
  - scenario: train
    seed: 10254
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.3678543256213587
    best_fixed_cost: 3.6205260427532573
  - scenario: train
    seed: 10255
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03364968311355322
    best_fixed_cost: 0.03365301922462923
  - scenario: train
    seed: 10256
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.732140204758566
    best_fixed_cost: 5.629322098491083
  - scenario: train
    seed: 10257
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 4.84492543055043
    best_fixed_cost: 5.951159232468885
  - scenario: train
    seed: 10258
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.039306831550961
    best_fixed_cost: 1.1729437980506954
  - scenario: train
    seed: 10259
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 3.927805171613664
    best_fixed_cost: 5.135291935050693
  - scenario: train
    seed: 10260
    m_c: 100.0
    b_c: 1778.2794100389228
    total_cost: 8.811459359872497
    best_fixed_cost: 8.891004195970305
  - scenario: train
    seed: 10261
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.6706737922653754
    best_fixed_cost: 1.8999039957869046
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.2735027996319933
    best_fixed_cost: 0.36636056699021585
  - scenario: train
    seed: 10263
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004350428580057733
    best_fixed_cost: 0.0043537646911337435
  - scenario: train
    seed: 10264
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.079662055813384
    best_fixed_cost: 5.605112942604281
  - scenario: train
    seed: 10265
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.006318582649750862
    best_fixed_cost: 0.007688438016836351
  - scenario: train
    seed: 10266
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 1.2830660797896503
    best_fixed_cost: 1.5279004485888315
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.047348677775685064
    best_fixed_cost: 0.05154614372590575
  - scenario: train
    seed: 10268
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.310865987306574
    best_fixed_cost: 8.25189457043424
  - scenario: train
    seed: 10269
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.271359644656704
    best_fixed_cost: 7.617518383227879
  - scenario: train
    seed: 10270
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.37348932749188574
    best_fixed_cost: 6.127867475797716
  - scenario: train
    seed: 10271
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.336910959903221
    best_fixed_cost: 7.897645066284756
  - scenario: train
    seed: 10272
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.7525277938708441
    best_fixed_cost: 0.804989331799072
  - scenario: train
    seed: 10273
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.6863071716879934
    best_fixed_cost: 3.115140399234292
  - scenario: train
    seed: 10274
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.004094511882218001
    best_fixed_cost: 0.006617006611973737
  - scenario: train
    seed: 10275
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.008040755988426955
    best_fixed_cost: 0.029876585239738976
  - scenario: train
    seed: 10276
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.6338810219434463
    best_fixed_cost: 3.6338810219434463
  - scenario: train
    seed: 10277
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.0306956990125837
    best_fixed_cost: 7.678892929919522
  - scenario: train
    seed: 10278
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01733950589490921
    best_fixed_cost: 0.01734284200598522
  - scenario: train
    seed: 10279
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.40684377009125955
    best_fixed_cost: 0.4479328937552929
  - scenario: train
    seed: 10280
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 3.9211991587331125
    best_fixed_cost: 5.488855884414152
  - scenario: train
    seed: 10281
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.44538784561342903
    best_fixed_cost: 0.5087803028660954
  - scenario: train
    seed: 10282
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.06574278216880518
    best_fixed_cost: 0.1789515663738754
  - scenario: train
    seed: 10283
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.018522827541560375
    best_fixed_cost: 0.018526163652636384
  - scenario: train
    seed: 10284
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.07218766189654008
    best_fixed_cost: 0.2659712275165705
  - scenario: train
    seed: 10285
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.37982125191110633
    best_fixed_cost: 0.5589931766325085
  - scenario: train
    seed: 10286
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.038110753020164
    best_fixed_cost: 1.1060391890366994
  - scenario: train
    seed: 10287
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.3883817498082536
    best_fixed_cost: 3.773388564856391
  - scenario: train
    seed: 10288
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.01418536778469961
    best_fixed_cost: 0.02644667955564047
  - scenario: train
    seed: 10289
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0068411518443206145
    best_fixed_cost: 0.006844487955396625
  - scenario: train
    seed: 10290
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.048842882173201256
    best_fixed_cost: 0.048846218284277265
  - scenario: train
    seed: 10291
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.713808811826216
    best_fixed_cost: 4.5060827075193615
  - scenario: train
    seed: 10292
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.6977422388303863
    best_fixed_cost: 0.717935714610187
  - scenario: train
    seed: 10293
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 4.127880594365373
    best_fixed_cost: 5.223421628397041
  - scenario: train
    seed: 10294
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 4.586338395538161
    best_fixed_cost: 5.2494346421640765
  - scenario: train
    seed: 10295
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 6.526119121102818
    best_fixed_cost: 7.517824668897644
  - scenario: train
    seed: 10296
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.028135151916414566
    best_fixed_cost: 0.054275048445476266
  - scenario: train
    seed: 10297
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.3620931552905207
    best_fixed_cost: 2.792837651930299
  - scenario: train
    seed: 10298
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.8714495837231
    best_fixed_cost: 3.0572536965734356
  - scenario: train
    seed: 10299
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 2.011530692027129
    best_fixed_cost: 3.6394119428615244
  - scenario: train
    seed: 10300
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 3.0934991197139676
    best_fixed_cost: 4.903650502622018
  - scenario: train
    seed: 10301
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.690282856157189
    best_fixed_cost: 2.9473211156856
  - scenario: train
    seed: 10302
    m_c: 10.0
    b_c: 562.341325190349
    total_cost: 5.123305416604204
    best_fixed_cost: 6.265634802689323
  - scenario: train
    seed: 10303
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.306242398123323
    best_fixed_cost: 3.9740162155075636
  - scenario: train
    seed: 10304
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.7097726026242812
    best_fixed_cost: 2.1569857276364046
  - scenario: train
    seed: 10305
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.17414709883121096
    best_fixed_cost: 3.6413450880573923
  - scenario: train
    seed: 10306
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.9892803281768082
    best_fixed_cost: 1.0843755316702992
  - scenario: train
    seed: 10307
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.08101364045657264
    best_fixed_cost: 0.16290721540253816
  - scenario: train
    seed: 10308
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.017450959110884453
    best_fixed_cost: 0.02692327032207601
  - scenario: train
    seed: 10309
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.9397189238367787
    best_fixed_cost: 3.536082567613466
  - scenario: train
    seed: 10310
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.2660942665944144
    best_fixed_cost: 3.8805113884371836
  - scenario: train
    seed: 10311
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004692995333655096
    best_fixed_cost: 0.004696331444731107
  - scenario: train
    seed: 10312
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.03905958545432693
    best_fixed_cost: 0.5730588709455214
  - scenario: train
    seed: 10313
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.039496789162984734
    best_fixed_cost: 0.03950012527406074
  - scenario: train
    seed: 10314
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 1.367543136617081
    best_fixed_cost: 1.4788952505074382
  - scenario: train
    seed: 10315
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.812760692700375
    best_fixed_cost: 4.764079351438169
  - scenario: train
    seed: 10316
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.728968447271804
    best_fixed_cost: 4.6199372041277735
  - scenario: train
    seed: 10317
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.2720991482131606
    best_fixed_cost: 0.662820013454591
  - scenario: train
    seed: 10318
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 2.751528335582948
    best_fixed_cost: 3.1143460647512606
  - scenario: train
    seed: 10319
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.858606851627843
    best_fixed_cost: 5.561316104071032
  - scenario: train
    seed: 10320
    m_c: 1000.0
    b_c: 31622.776601683792
    total_cost: 0.9985021165329027
    best_fixed_cost: 1.2416654193486059
  - scenario: train
    seed: 10321
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.143737709405307
    best_fixed_cost: 7.143737709405307
  - scenario: train
    seed: 10322
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 8.1383512650295
    best_fixed_cost: 9.643954648837141
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.04607828417650948
    best_fixed_cost: 0.16566303291524437
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.02878688932446606
    best_fixed_cost: 1.146458002492735
  - scenario: train
    seed: 10325
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01828883271905328
    best_fixed_cost: 0.01829216883012929
  - scenario: train
    seed: 10326
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.9856995268923856
    best_fixed_cost: 4.940792589199099
  - scenario: train
    seed: 10327
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 5.9186520929340904
    best_fixed_cost: 5.9186520929340904
  - scenario: train
    seed: 10328
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.7481365439855994
    best_fixed_cost: 4.789156432107303
  - scenario: train
    seed: 10329
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.440714099392152
    best_fixed_cost: 1.7426505892688817
  - scenario: train
    seed: 10330
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 5.088361271239816
    best_fixed_cost: 5.088361271239816
  - scenario: train
    seed: 10331
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.04031927187981202
    best_fixed_cost: 0.07226972116553004
  - scenario: train
    seed: 10332
    m_c: 1.0
    b_c: 10000.0
    total_cost: 0.028020038795893595
    best_fixed_cost: 0.035921884382366195
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.04057166598786587
    best_fixed_cost: 0.04419664415655076
  - scenario: train
    seed: 10334
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.9044337181443662
    best_fixed_cost: 3.4074970037664065
  - scenario: train
    seed: 10335
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 8.294281971259043
    best_fixed_cost: 10.269954362058963
  - scenario: train
    seed: 10336
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.991191205240341
    best_fixed_cost: 4.8892750515528824
  - scenario: train
    seed: 10337
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2203711627398888
    best_fixed_cost: 2.332742363426115
  - scenario: train
    seed: 10338
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.40514193383162256
    best_fixed_cost: 0.5325190824001468
  - scenario: train
    seed: 10339
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.7752479135538394
    best_fixed_cost: 0.8696715723346262
  - scenario: train
    seed: 10340
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.741365278301805
    best_fixed_cost: 9.529136603228695
  - scenario: train
    seed: 10341
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.9198845285573204
    best_fixed_cost: 1.3042796465961315
  - scenario: train
    seed: 10342
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.007648190964309856
    best_fixed_cost: 0.01079322888066766
  - scenario: train
    seed: 10343
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.6136192162587726
    best_fixed_cost: 3.167691912191724
  - scenario: train
    seed: 10344
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.784629683112726
    best_fixed_cost: 2.1073300606886844
  - scenario: train
    seed: 10345
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.034795193041373
    best_fixed_cost: 3.3539491807823234
  - scenario: train
    seed: 10346
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.387037748504591
    best_fixed_cost: 8.387037748504591
  - scenario: train
    seed: 10347
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.605907025576657
    best_fixed_cost: 7.634810474119704
  - scenario: train
    seed: 10348
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 3.855976358348153
    best_fixed_cost: 5.06286502365326
  - scenario: train
    seed: 10349
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.13020107183453228
    best_fixed_cost: 0.7886150421397046
  - scenario: train
    seed: 10350
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.843577540901715
    best_fixed_cost: 7.638403928207284
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.008589300905637804
    best_fixed_cost: 0.017168675607908124
  - scenario: train
    seed: 10352
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.029129304063512784
    best_fixed_cost: 0.029132640174588793
  - scenario: train
    seed: 10353
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.05838265022206319
    best_fixed_cost: 0.11984236940761604
  - scenario: train
    seed: 10354
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.4922387079910076
    best_fixed_cost: 4.2713576771014665
  - scenario: train
    seed: 10355
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.2792930907568705
    best_fixed_cost: 2.3883833010539726
  - scenario: train
    seed: 10356
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.4113606100900211
    best_fixed_cost: 1.8596761949272365
  - scenario: train
    seed: 10357
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.4636255516533994
    best_fixed_cost: 4.213698917690809
  - scenario: train
    seed: 10358
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 2.8337115494000504
    best_fixed_cost: 3.4719656107216794
  - scenario: train
    seed: 10359
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 1.363960080101356
    best_fixed_cost: 2.1535332949250505
  - scenario: train
    seed: 10360
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 0.58314261272025
    best_fixed_cost: 0.8120171913715521
  - scenario: train
    seed: 10361
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.787895455720001
    best_fixed_cost: 4.591779830885762
  - scenario: train
    seed: 10362
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.7407157422828794
    best_fixed_cost: 3.340602177746258
  - scenario: train
    seed: 10363
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.4322599963341656
    best_fixed_cost: 1.6328308415897181
  - scenario: train
    seed: 10364
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.14565617181377105
    best_fixed_cost: 0.23134980617793985
  - scenario: train
    seed: 10365
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.38179689416187534
    best_fixed_cost: 2.8107046662359942
  - scenario: train
    seed: 10366
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004144244510795802
    best_fixed_cost: 0.004147580621871813
  - scenario: train
    seed: 10367
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.34190794370817146
    best_fixed_cost: 0.7035507734924622
  - scenario: train
    seed: 10368
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 3.1548505668222355
    best_fixed_cost: 3.929918971465854
  - scenario: train
    seed: 10369
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 4.207905636054479
    best_fixed_cost: 4.710744647493969
  - scenario: train
    seed: 10370
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 3.3850197117492997
    best_fixed_cost: 3.4723929861084515
  - scenario: train
    seed: 10371
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.7087613378603368
    best_fixed_cost: 2.20162350553723
  - scenario: train
    seed: 10372
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 2.15241385553662
    best_fixed_cost: 2.4315279223053707
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.035771336720332836
    best_fixed_cost: 0.15989797220061763
  - scenario: train
    seed: 10374
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 9.261032119516239
    best_fixed_cost: 10.556604408937956
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.018055377445138486
    best_fixed_cost: 0.06805224817157508
  - scenario: train
    seed: 10376
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.015604482728359601
    best_fixed_cost: 0.01952141942375225
  - scenario: train
    seed: 10377
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.169624547382174
    best_fixed_cost: 2.4963766694410983
  - scenario: train
    seed: 10378
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.056258612470643544
    best_fixed_cost: 0.056261948581719554
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.01914278211495335
    best_fixed_cost: 0.02454591350548542
  - scenario: train
    seed: 10380
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.8555170809040806
    best_fixed_cost: 2.9394152197554124
  - scenario: train
    seed: 10381
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.498490099572025
    best_fixed_cost: 1.6308046518617354
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.04580382709944835
    best_fixed_cost: 7.461010292084439
  - scenario: train
    seed: 10383
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.167961646489576
    best_fixed_cost: 7.167961646489576
  - scenario: train
    seed: 10384
    m_c: 3162.2776601683795
    b_c: 31622.776601683792
    total_cost: 1.8345879979440225
    best_fixed_cost: 2.0157397648977136
  - scenario: train
    seed: 10385
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.17926076498107701
    best_fixed_cost: 0.17926076498107701
  - scenario: train
    seed: 10386
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.1631778181738166
    best_fixed_cost: 1.7894975110057527
  - scenario: train
    seed: 10387
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 2.0848562492459584
    best_fixed_cost: 3.147617829981071
  - scenario: train
    seed: 10388
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.037394569920761345
    best_fixed_cost: 1.6038165635411472
  - scenario: train
    seed: 10389
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.3913773071546567
    best_fixed_cost: 3.9500027388154106
  - scenario: train
    seed: 10390
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.2659697334013733
    best_fixed_cost: 1.3919826938373054
  - scenario: train
    seed: 10391
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 4.087215889557564
    best_fixed_cost: 4.116712214262378
  - scenario: train
    seed: 10392
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 3.116886385786466
    best_fixed_cost: 4.332646682051546
  - scenario: train
    seed: 10393
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.392601631954793
    best_fixed_cost: 8.392601631954793
  - scenario: train
    seed: 10394
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.5238952171858786
    best_fixed_cost: 3.5238952171858786
  - scenario: train
    seed: 10395
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.024163934683749885
    best_fixed_cost: 0.024167270794825894
  - scenario: train
    seed: 10396
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.09187622426803443
    best_fixed_cost: 0.2227668627016461
  - scenario: train
    seed: 10397
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0036775297381845245
    best_fixed_cost: 0.003680865849260535
  - scenario: train
    seed: 10398
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 1.7686820186469336
    best_fixed_cost: 1.7899649162607127
  - scenario: train
    seed: 10399
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.024182890236696
    best_fixed_cost: 2.4856592777086806
  - scenario: train
    seed: 10400
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.3837591563760816
    best_fixed_cost: 1.3837591563760816
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.036601411371935254
    best_fixed_cost: 0.4685748734936147
  - scenario: train
    seed: 10402
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.30738101232831416
    best_fixed_cost: 0.334980336325811
  - scenario: train
    seed: 10403
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.456111732586802
    best_fixed_cost: 6.202287318139242
  - scenario: train
    seed: 10404
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0826517699742104
    best_fixed_cost: 2.287745879913625
  - scenario: train
    seed: 10405
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.02933207016836115
    best_fixed_cost: 0.03629963564700813
  - scenario: train
    seed: 10406
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 2.540133975641245
    best_fixed_cost: 3.2875490922640798
  - scenario: train
    seed: 10407
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.764686910856697
    best_fixed_cost: 2.222383343116216
  - scenario: train
    seed: 10408
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.6414487942067315
    best_fixed_cost: 2.8358145237508565
  - scenario: train
    seed: 10409
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 1.9073256867860315
    best_fixed_cost: 2.0402444326384432
  - scenario: train
    seed: 10410
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.067935321843158
    best_fixed_cost: 5.310637612710941
  - scenario: train
    seed: 10411
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.11393734658968586
    best_fixed_cost: 0.17159556098233275
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.007769689874826561
    best_fixed_cost: 0.008099381101439117
  - scenario: train
    seed: 10413
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015976066477446177
    best_fixed_cost: 0.015979402588522186
  - scenario: train
    seed: 10414
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 1.3753616085545697
    best_fixed_cost: 1.8022629254971687
  - scenario: train
    seed: 10415
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02770560112787371
    best_fixed_cost: 0.02770893723894972
  - scenario: train
    seed: 10416
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 6.027362867954861
    best_fixed_cost: 7.317175847557044
  - scenario: train
    seed: 10417
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.5841988686477975
    best_fixed_cost: 4.2833091398839915
  - scenario: train
    seed: 10418
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.0825708525062723
    best_fixed_cost: 4.140519414713157
  - scenario: train
    seed: 10419
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.3299021910985536
    best_fixed_cost: 3.387826285005798
  - scenario: train
    seed: 10420
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.010785047450744148
    best_fixed_cost: 0.010788383561820158
  - scenario: train
    seed: 10421
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.016163201489261623
    best_fixed_cost: 0.026971574821439342
  - scenario: train
    seed: 10422
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.3725776264955531
    best_fixed_cost: 1.3725776264955531
  - scenario: train
    seed: 10423
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.11706904791421976
    best_fixed_cost: 0.8918120758234498
  - scenario: train
    seed: 10424
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.3591336511871352
    best_fixed_cost: 4.186323004820039
  - scenario: train
    seed: 10425
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 3.374106237820075
    best_fixed_cost: 4.031697690006614
  - scenario: train
    seed: 10426
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 5.881344028974833
    best_fixed_cost: 7.086561399191255
  - scenario: train
    seed: 10427
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.124307010943253
    best_fixed_cost: 1.3343679465816798
  - scenario: train
    seed: 10428
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03922286427405315
    best_fixed_cost: 0.03922620038512916
  - scenario: train
    seed: 10429
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.9382603549537656
    best_fixed_cost: 2.2559274090164796
  - scenario: train
    seed: 10430
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 0.9446691386674564
    best_fixed_cost: 1.178917245358027
  - scenario: train
    seed: 10431
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.615609634591727
    best_fixed_cost: 3.771186863373671
  - scenario: train
    seed: 10432
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 7.944395239773979
    best_fixed_cost: 8.530690192071477
  - scenario: train
    seed: 10433
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2674834904824
    best_fixed_cost: 2.510449776491341
  - scenario: train
    seed: 10434
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.027420687214713118
    best_fixed_cost: 0.10002114541916923
  - scenario: train
    seed: 10435
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009838854162743212
    best_fixed_cost: 0.009842190273819223
  - scenario: train
    seed: 10436
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.047081037139138
    best_fixed_cost: 2.6116436564349574
  - scenario: train
    seed: 10437
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 7.311371293813708
    best_fixed_cost: 8.3043559918186
  - scenario: train
    seed: 10438
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 6.968798032357935
    best_fixed_cost: 7.969878924621875
  - scenario: train
    seed: 10439
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 1.4245043197000498
    best_fixed_cost: 1.6860691749799506
  - scenario: train
    seed: 10440
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.4546482108561376
    best_fixed_cost: 3.3572284448757657
  - scenario: train
    seed: 10441
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.045273529524783
    best_fixed_cost: 3.6716671737456097
  - scenario: train
    seed: 10442
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.747684035730276
    best_fixed_cost: 6.966233408528681
  - scenario: train
    seed: 10443
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.461160168459217
    best_fixed_cost: 4.62349420531645
  - scenario: train
    seed: 10444
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 6.596172998704104
    best_fixed_cost: 7.414162105346514
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.03913812889953765
    best_fixed_cost: 0.05845428636273956
  - scenario: train
    seed: 10446
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.0241848474487805
    best_fixed_cost: 6.1669580007556375
  - scenario: train
    seed: 10447
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 10.209710785428774
    best_fixed_cost: 10.209710785428774
  - scenario: train
    seed: 10448
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 5.474519784194378
    best_fixed_cost: 5.856241836787202
  - scenario: train
    seed: 10449
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.0644570053036193
    best_fixed_cost: 1.1720084433969336
  - scenario: train
    seed: 10450
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.7163388058582364
    best_fixed_cost: 0.7767527342373124
  - scenario: train
    seed: 10451
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 1.3661467793702209
    best_fixed_cost: 1.3958466917818344
  - scenario: train
    seed: 10452
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.74300997443243
    best_fixed_cost: 9.374523345457535
  - scenario: train
    seed: 10453
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.8848925835594853
    best_fixed_cost: 1.0045463285327891
  - scenario: train
    seed: 10454
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.9485057122088945
    best_fixed_cost: 3.440939682589857
  - scenario: train
    seed: 10455
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 5.487873603659436
    best_fixed_cost: 6.654785297095269
  - scenario: train
    seed: 10456
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.6176039116873427
    best_fixed_cost: 0.6862541129926885
  - scenario: train
    seed: 10457
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.36715090214679846
    best_fixed_cost: 0.42197768838195976
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.009970497087052027
    best_fixed_cost: 0.049685324567764706
  - scenario: train
    seed: 10459
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.8498101566363809
    best_fixed_cost: 0.9687535451358114
  - scenario: train
    seed: 10460
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 1.0048002115955315
    best_fixed_cost: 2.524514975014815
  - scenario: train
    seed: 10461
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.8400246679866721
    best_fixed_cost: 0.8842546318837784
  - scenario: train
    seed: 10462
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.205506680647526
    best_fixed_cost: 4.111976179270881
  - scenario: train
    seed: 10463
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.010417781627121434
    best_fixed_cost: 0.010421117738197445
  - scenario: train
    seed: 10464
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.5506569826161476
    best_fixed_cost: 2.705264146347772
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.051412027315548954
    best_fixed_cost: 0.06699908757636323
  - scenario: train
    seed: 10466
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.7705325388777472
    best_fixed_cost: 0.8689553590252326
  - scenario: train
    seed: 10467
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.12262770304941305
    best_fixed_cost: 0.18105816059754282
  - scenario: train
    seed: 10468
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.413960099541814
    best_fixed_cost: 1.5197382758344464
  - scenario: train
    seed: 10469
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.1040279823276395
    best_fixed_cost: 1.2185442310082
  - scenario: train
    seed: 10470
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.2276473498550047
    best_fixed_cost: 4.290011104079344
  - scenario: train
    seed: 10471
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 5.768195664244829
    best_fixed_cost: 5.768195664244829
  - scenario: train
    seed: 10472
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004365955039755857
    best_fixed_cost: 0.004369291150831868
  - scenario: train
    seed: 10473
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007363981487579727
    best_fixed_cost: 0.007367317598655738
  - scenario: train
    seed: 10474
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.280908559855907
    best_fixed_cost: 1.353425861872105
  - scenario: train
    seed: 10475
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.5743902375370191
    best_fixed_cost: 1.6724152504343417
  - scenario: train
    seed: 10476
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.119968036082158
    best_fixed_cost: 8.119968036082158
  - scenario: train
    seed: 10477
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0058875158739314665
    best_fixed_cost: 0.005890851985007477
  - scenario: train
    seed: 10478
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.013190695562748647
    best_fixed_cost: 0.013194031673824658
  - scenario: train
    seed: 10479
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.6091168419499113
    best_fixed_cost: 1.7628434427075514
  - scenario: train
    seed: 10480
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.1226675560357215
    best_fixed_cost: 0.13163072100473888
  - scenario: train
    seed: 10481
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.9227053754894243
    best_fixed_cost: 1.9678406872385283
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.03541835381939734
    best_fixed_cost: 0.036794993043605964
  - scenario: train
    seed: 10483
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.1318858642097041
    best_fixed_cost: 0.5348304078554922
  - scenario: train
    seed: 10484
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007980941720292121
    best_fixed_cost: 0.007984277831368132
  - scenario: train
    seed: 10485
    m_c: 10000.0
    b_c: 100.0
    total_cost: 1.3093029262151736
    best_fixed_cost: 1.6014348602195183
  - scenario: train
    seed: 10486
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.35705692227886837
    best_fixed_cost: 0.3837155453627269
  - scenario: train
    seed: 10487
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.9856050259001692
    best_fixed_cost: 1.1222255162023922
  - scenario: train
    seed: 10488
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.023762067646015152
    best_fixed_cost: 0.02376540375709116
  - scenario: train
    seed: 10489
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.06832055417155275
    best_fixed_cost: 0.12639421158299124
  - scenario: train
    seed: 10490
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.12289898003904186
    best_fixed_cost: 0.5457172031074922
  - scenario: train
    seed: 10491
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.491798792243599
    best_fixed_cost: 7.491798792243599
  - scenario: train
    seed: 10492
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.23444309924121
    best_fixed_cost: 3.5500564683350353
  - scenario: train
    seed: 10493
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.15630436331243036
    best_fixed_cost: 1.7054653981122638
  - scenario: train
    seed: 10494
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.015682212159858
    best_fixed_cost: 1.3193412887656564
  - scenario: train
    seed: 10495
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.98969293543518
    best_fixed_cost: 3.4508845474378163
  - scenario: train
    seed: 10496
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.030562384549370197
    best_fixed_cost: 0.030565720660446206
  - scenario: train
    seed: 10497
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.870833146613229
    best_fixed_cost: 6.665015334508267
  - scenario: train
    seed: 10498
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.8541413446337969
    best_fixed_cost: 1.229981595352421
  - scenario: train
    seed: 10499
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.7318874206106174
    best_fixed_cost: 3.7318874206106174
  open: true
- preference: 0.9
  oracle_const: 0.9260983921341086
  best_fixed: 1.152612200510113
  ratio: 0.803477866817863
  episodes:
  - scenario: paper_fig7
    seed: 100
    m_c: 100000.0
    b_c: 56234.13251903491
    total_cost: 0.020000934259079412
    best_fixed_cost: 0.03451259501284685
  - scenario: paper_fig7
    seed: 101
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.027124629194680602
    best_fixed_cost: 0.06293559878151966
  - scenario: paper_fig7
    seed: 102
    m_c: 3162.2776601683795
    b_c: 562341.3251903491
    total_cost: 0.043761400502117485
    best_fixed_cost: 0.09565700500019039
  - scenario: paper_fig7
    seed: 103
    m_c: 100000.0
    b_c: 177827.94100389228
    total_cost: 0.03610514738257868
    best_fixed_cost: 0.08554105845365154
  - scenario: paper_fig11
    seed: 100
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.2832088238680122
    best_fixed_cost: 0.3829256745552595
  - scenario: paper_fig11
    seed: 101
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.2993322681414164
    best_fixed_cost: 0.3900325231492447
  - scenario: paper_fig11
    seed: 102
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.3014319076662505
    best_fixed_cost: 0.3938473723385512
  - scenario: paper_fig11
    seed: 103
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.2915246501463261
    best_fixed_cost: 0.40095998923353365
  - scenario: paper_fig12
    seed: 100
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9070755063843036
    best_fixed_cost: 1.2317793771751868
  - scenario: paper_fig12
    seed: 101
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.8952415602798384
    best_fixed_cost: 1.2436684698067304
  - scenario: paper_fig12
    seed: 102
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9248051592015223
    best_fixed_cost: 1.268716131077896
  - scenario: paper_fig12
    seed: 103
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9403172117496255
    best_fixed_cost: 1.2340047383958834
  - scenario: paper_fig13
    seed: 100
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.40886196050588236
    best_fixed_cost: 0.463287730121046
  - scenario: paper_fig13
    seed: 101
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.387182615788075
    best_fixed_cost: 0.44553676235995654
  - scenario: paper_fig13
    seed: 102
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.3876389731260059
    best_fixed_cost: 0.44648242445196845
  - scenario: paper_fig13
    seed: 103
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.4156710292562727
    best_fixed_cost: 0.46956532703092285
  - scenario: paper_fig14
    seed: 100
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.5713801528693684
    best_fixed_cost: 0.6460429058807212
  - scenario: paper_fig14
    seed: 101
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.5084315528253417
    best_fixed_cost: 0.556902561881569
  - scenario: paper_fig14
    seed: 102
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.5183635635842786
    best_fixed_cost: 0.5664590173943003
  - scenario: paper_fig14
    seed: 103
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.6642094347956755
    best_fixed_cost: 0.7825578509902136
  - scenario: train
    seed: 10000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.085783019520698
    best_fixed_cost: 1.3193106166785806
  - scenario: train
    seed: 10001
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.5068379389758746
    best_fixed_cost: 1.722661070445483
  - scenario: train
    seed: 10002
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.0594967534174833
    best_fixed_cost: 1.2591963506253745
  - scenario: train
    seed: 10003
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.6272150343150377
    best_fixed_cost: 0.7527561097649216
  - scenario: train
    seed: 10004
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.08612700580915361
    best_fixed_cost: 0.10755374306907894
  - scenario: train
    seed: 10005
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.006073627912620701
    best_fixed_cost: 0.007901579147348363
  - scenario: train
    seed: 10006
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 2.072662910058597
    best_fixed_cost: 2.7687568910311544
  - scenario: train
    seed: 10007
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.4118093060922177
    best_fixed_cost: 3.0077798279043964
  - scenario: train
    seed: 10008
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7778460005531447
    best_fixed_cost: 0.9164486897472953
  - scenario: train
    seed: 10009
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 0.6019940773356791
    best_fixed_cost: 0.6349995790038223
  - scenario: train
    seed: 10010
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.4776631293402374
    best_fixed_cost: 2.4949174960515674
  - scenario: train
    seed: 10011
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.3488452231560495
    best_fixed_cost: 1.3488452231560495
  - scenario: train
    seed: 10012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.042265429068017
    best_fixed_cost: 1.1461410030542805
  - scenario: train
    seed: 10013
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.009259207150192506
    best_fixed_cost: 0.08297421298977813
  - scenario: train
    seed: 10014
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0016708152590890787
    best_fixed_cost: 0.0016741513701650894
  - scenario: train
    seed: 10015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.6688177140776468
    best_fixed_cost: 1.92402357561676
  - scenario: train
    seed: 10016
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.026972330345569534
    best_fixed_cost: 0.033459392749458
  - scenario: train
    seed: 10017
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.406398801022194
    best_fixed_cost: 1.7111936017796774
  - scenario: train
    seed: 10018
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.20396592994186152
    best_fixed_cost: 0.20533357270663843
  - scenario: train
    seed: 10019
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 0.024651082289884076
    best_fixed_cost: 0.028793082911294184
  - scenario: train
    seed: 10020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0031158791911624828
    best_fixed_cost: 0.003119215302238493
  - scenario: train
    seed: 10021
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007955994248749413
    best_fixed_cost: 0.007959330359825424
  - scenario: train
    seed: 10022
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.29582304090030437
    best_fixed_cost: 0.3058171147158708
  - scenario: train
    seed: 10023
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.9775750187382615
    best_fixed_cost: 1.4854819297619075
  - scenario: train
    seed: 10024
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.228607324077618
    best_fixed_cost: 1.4418756918429683
  - scenario: train
    seed: 10025
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.019519071895213708
    best_fixed_cost: 0.029879554332050553
  - scenario: train
    seed: 10026
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.5438165660966742
    best_fixed_cost: 0.5719906031770109
  - scenario: train
    seed: 10027
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.34289560109224
    best_fixed_cost: 1.2640315042219195
  - scenario: train
    seed: 10028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.003066209518949022
    best_fixed_cost: 0.0030695456300250325
  - scenario: train
    seed: 10029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0016410798769597949
    best_fixed_cost: 0.0016444159880358055
  - scenario: train
    seed: 10030
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7259743671583198
    best_fixed_cost: 0.8617453493581829
  - scenario: train
    seed: 10031
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.005110728139609315
    best_fixed_cost: 0.0051140642506853256
  - scenario: train
    seed: 10032
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.2492859395347657
    best_fixed_cost: 2.2263765083411053
  - scenario: train
    seed: 10033
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.002128384681274129
    best_fixed_cost: 0.0025882259137116306
  - scenario: train
    seed: 10034
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.841731747134016
    best_fixed_cost: 0.8884850143202332
  - scenario: train
    seed: 10035
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4500654146523535
    best_fixed_cost: 1.7905503152273508
  - scenario: train
    seed: 10036
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.3465266452379916
    best_fixed_cost: 1.51785767263299
  - scenario: train
    seed: 10037
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.4595945962861903
    best_fixed_cost: 3.0106528219761652
  - scenario: train
    seed: 10038
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.3475277755417491
    best_fixed_cost: 0.7601070690172493
  - scenario: train
    seed: 10039
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.016093707337348124
    best_fixed_cost: 0.15534078911215313
  - scenario: train
    seed: 10040
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 2.5834515233024287
    best_fixed_cost: 3.4880971874647844
  - scenario: train
    seed: 10041
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.1084958025575775
    best_fixed_cost: 1.3077289828653675
  - scenario: train
    seed: 10042
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 0.511748246328232
    best_fixed_cost: 0.5643042477627935
  - scenario: train
    seed: 10043
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 4.369883398294888
    best_fixed_cost: 4.369883398294888
  - scenario: train
    seed: 10044
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.0812924880017352
    best_fixed_cost: 1.214696111331143
  - scenario: train
    seed: 10045
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.272566540931119
    best_fixed_cost: 1.5447288957837644
  - scenario: train
    seed: 10046
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.25464297579935635
    best_fixed_cost: 0.259520704634251
  - scenario: train
    seed: 10047
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.5173230126742583
    best_fixed_cost: 2.3329281467018053
  - scenario: train
    seed: 10048
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.292392011368478
    best_fixed_cost: 2.4010331485783416
  - scenario: train
    seed: 10049
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.2581642583542035
    best_fixed_cost: 0.2989163790234711
  - scenario: train
    seed: 10050
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.6057659330373624
    best_fixed_cost: 2.801908549528232
  - scenario: train
    seed: 10051
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.047476458247402674
    best_fixed_cost: 0.08584045838941083
  - scenario: train
    seed: 10052
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.408068673957919
    best_fixed_cost: 0.44809255906842693
  - scenario: train
    seed: 10053
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.5942955508968906
    best_fixed_cost: 3.5354021777045834
  - scenario: train
    seed: 10054
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3789844137576235
    best_fixed_cost: 1.5345690929052758
  - scenario: train
    seed: 10055
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.011526749078455209
    best_fixed_cost: 0.8232877835976442
  - scenario: train
    seed: 10056
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.19587785724587178
    best_fixed_cost: 0.22713439992084997
  - scenario: train
    seed: 10057
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.5493142457896826
    best_fixed_cost: 0.6450101888438196
  - scenario: train
    seed: 10058
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 0.583893671453252
    best_fixed_cost: 0.7088808822141274
  - scenario: train
    seed: 10059
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.5252367104741835
    best_fixed_cost: 0.5704999270955685
  - scenario: train
    seed: 10060
    m_c: 31622.776601683792
    b_c: 3162.2776601683795
    total_cost: 0.0471900914769833
    best_fixed_cost: 0.0693707132314164
  - scenario: train
    seed: 10061
    m_c: 31622.776601683792
    b_c: 1000.0
    total_cost: 0.9016230614900331
    best_fixed_cost: 1.1227689228833295
  - scenario: train
    seed: 10062
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.7782748295086042
    best_fixed_cost: 1.9536347893780865
  - scenario: train
    seed: 10063
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.017963971156006082
    best_fixed_cost: 0.13166223774999017
  - scenario: train
    seed: 10064
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.2408436189715167
    best_fixed_cost: 0.2595118921460596
  - scenario: train
    seed: 10065
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.013532082135209006
    best_fixed_cost: 0.013535418246285017
  - scenario: train
    seed: 10066
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.0698736622261174
    best_fixed_cost: 1.178353938161503
  - scenario: train
    seed: 10067
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.404117782053748
    best_fixed_cost: 1.6491422662226067
  - scenario: train
    seed: 10068
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.325911661100968
    best_fixed_cost: 0.42888901435780813
  - scenario: train
    seed: 10069
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.338310323525853
    best_fixed_cost: 3.338310323525853
  - scenario: train
    seed: 10070
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.002268618023809417
    best_fixed_cost: 0.0022719541348854276
  - scenario: train
    seed: 10071
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 0.14177439057857108
    best_fixed_cost: 0.1739966365959535
  - scenario: train
    seed: 10072
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.22678844942599996
    best_fixed_cost: 0.23706879432458414
  - scenario: train
    seed: 10073
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4361849662747685
    best_fixed_cost: 3.4361849662747685
  - scenario: train
    seed: 10074
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.42898460585683357
    best_fixed_cost: 0.47987153683915185
  - scenario: train
    seed: 10075
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.015942754529041675
    best_fixed_cost: 0.02172496933206278
  - scenario: train
    seed: 10076
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.6567039984012288
    best_fixed_cost: 0.8131183995623942
  - scenario: train
    seed: 10077
    m_c: 1.0
    b_c: 1000.0
    total_cost: 3.1173441060766334
    best_fixed_cost: 3.9907841504166925
  - scenario: train
    seed: 10078
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.6668418160468987
    best_fixed_cost: 2.721943851969448
  - scenario: train
    seed: 10079
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.0022787326834945365
    best_fixed_cost: 0.0026166227946879837
  - scenario: train
    seed: 10080
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.007832771532924384
    best_fixed_cost: 0.012032276408018934
  - scenario: train
    seed: 10081
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7878602995428144
    best_fixed_cost: 0.9264933103568902
  - scenario: train
    seed: 10082
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.2426614754556113
    best_fixed_cost: 2.5914218304031587
  - scenario: train
    seed: 10083
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.5707044004350856
    best_fixed_cost: 0.649192552541246
  - scenario: train
    seed: 10084
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0017120267419979524
    best_fixed_cost: 0.001715362853073963
  - scenario: train
    seed: 10085
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.007229399380618862
    best_fixed_cost: 0.016786042517525683
  - scenario: train
    seed: 10086
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.720718101586802
    best_fixed_cost: 0.720718101586802
  - scenario: train
    seed: 10087
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009026463509763978
    best_fixed_cost: 0.009029799620839989
  - scenario: train
    seed: 10088
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.8449885130506305
    best_fixed_cost: 2.170212108069347
  - scenario: train
    seed: 10089
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.017464533748917353
    best_fixed_cost: 0.15939648613178017
  - scenario: train
    seed: 10090
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 1.097455108201396
    best_fixed_cost: 2.251254836274286
  - scenario: train
    seed: 10091
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.023667686845083098
    best_fixed_cost: 0.0660875378014549
  - scenario: train
    seed: 10092
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.27145257003610257
    best_fixed_cost: 2.5807971167263117
  - scenario: train
    seed: 10093
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.318929306428777
    best_fixed_cost: 2.5240104622425013
  - scenario: train
    seed: 10094
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.017741636347982214
    best_fixed_cost: 0.17023270804701976
  - scenario: train
    seed: 10095
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.587230085656513
    best_fixed_cost: 1.6002837050083778
  - scenario: train
    seed: 10096
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 2.1191182775124324
    best_fixed_cost: 5.147763442366342
  - scenario: train
    seed: 10097
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.16416297627163937
    best_fixed_cost: 1.9746362075695951
  - scenario: train
    seed: 10098
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.8853247136656726
    best_fixed_cost: 2.149422816296577
  - scenario: train
    seed: 10099
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.173074061649404
    best_fixed_cost: 2.4276541861525054
  - scenario: train
    seed: 10100
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.5815453200447154
    best_fixed_cost: 3.8339828317693128
  - scenario: train
    seed: 10101
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.00882545222158003
    best_fixed_cost: 0.08010936679928303
  - scenario: train
    seed: 10102
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.9523049746532378
    best_fixed_cost: 1.0579963231044098
  - scenario: train
    seed: 10103
    m_c: 10.0
    b_c: 5623.413251903491
    total_cost: 0.12313770565331879
    best_fixed_cost: 0.13345532363322482
  - scenario: train
    seed: 10104
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.4973604921999117
    best_fixed_cost: 1.5094859629245416
  - scenario: train
    seed: 10105
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02333107597097203
    best_fixed_cost: 0.02333441208204804
  - scenario: train
    seed: 10106
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.091757431132435
    best_fixed_cost: 1.4516171162204243
  - scenario: train
    seed: 10107
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.4634645309321805
    best_fixed_cost: 2.4634645309321805
  - scenario: train
    seed: 10108
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.281212187385451
    best_fixed_cost: 1.3613209252300849
  - scenario: train
    seed: 10109
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.4812903770407201
    best_fixed_cost: 0.49334937117755795
  - scenario: train
    seed: 10110
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.006031859681383636
    best_fixed_cost: 0.006035195792459647
  - scenario: train
    seed: 10111
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.02436849328154885
    best_fixed_cost: 0.03239136266763835
  - scenario: train
    seed: 10112
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.260426715058171
    best_fixed_cost: 3.260426715058171
  - scenario: train
    seed: 10113
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.1392139154531074
    best_fixed_cost: 2.745924613931233
  - scenario: train
    seed: 10114
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004201315819061289
    best_fixed_cost: 0.0042046519301373
  - scenario: train
    seed: 10115
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.2552635328247363
    best_fixed_cost: 1.2552635328247363
  - scenario: train
    seed: 10116
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.078029275378015
    best_fixed_cost: 1.1006944009351918
  - scenario: train
    seed: 10117
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 0.10494756509089752
    best_fixed_cost: 0.12804281587205915
  - scenario: train
    seed: 10118
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 0.941484051614878
    best_fixed_cost: 1.1321919184445004
  - scenario: train
    seed: 10119
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.8239600977799334
    best_fixed_cost: 1.0255637359538523
  - scenario: train
    seed: 10120
    m_c: 10.0
    b_c: 5623.413251903491
    total_cost: 0.0972813810231892
    best_fixed_cost: 0.1011216667642645
  - scenario: train
    seed: 10121
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.07857630358716926
    best_fixed_cost: 0.09181657244242526
  - scenario: train
    seed: 10122
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.8233321828754343
    best_fixed_cost: 2.354233476659259
  - scenario: train
    seed: 10123
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.16972588849291173
    best_fixed_cost: 0.2503254347196297
  - scenario: train
    seed: 10124
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0109639273730244
    best_fixed_cost: 2.1461223863540777
  - scenario: train
    seed: 10125
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.05087079081678091
    best_fixed_cost: 0.12139560654633116
  - scenario: train
    seed: 10126
    m_c: 1000.0
    b_c: 17782.794100389227
    total_cost: 0.10241833416145121
    best_fixed_cost: 0.11182221502943501
  - scenario: train
    seed: 10127
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.02522186501562119
    best_fixed_cost: 0.05945626924845381
  - scenario: train
    seed: 10128
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.4153623898171643
    best_fixed_cost: 2.8300257860008253
  - scenario: train
    seed: 10129
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.9603373913386464
    best_fixed_cost: 1.1558045321145822
  - scenario: train
    seed: 10130
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.4830533525669816
    best_fixed_cost: 1.804953217905262
  - scenario: train
    seed: 10131
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 0.2494645577765293
    best_fixed_cost: 0.31402861053208125
  - scenario: train
    seed: 10132
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.018692471128634824
    best_fixed_cost: 0.025469483555389014
  - scenario: train
    seed: 10133
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.9066936038964705
    best_fixed_cost: 0.9066936038964705
  - scenario: train
    seed: 10134
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.003801237255325311
    best_fixed_cost: 0.003890054361289077
  - scenario: train
    seed: 10135
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.8284177814880807
    best_fixed_cost: 2.1091266708963192
  - scenario: train
    seed: 10136
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.010176141262985133
    best_fixed_cost: 0.3291813743828925
  - scenario: train
    seed: 10137
    m_c: 10000.0
    b_c: 562.341325190349
    total_cost: 0.17315384620214344
    best_fixed_cost: 1.0137636085546942
  - scenario: train
    seed: 10138
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.03290414504830925
    best_fixed_cost: 0.3192058265353815
  - scenario: train
    seed: 10139
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.2383628126458625
    best_fixed_cost: 0.2704965983211356
  - scenario: train
    seed: 10140
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.0157483028941654
    best_fixed_cost: 1.1498443180394127
  - scenario: train
    seed: 10141
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9987907190910063
    best_fixed_cost: 1.2234546531924246
  - scenario: train
    seed: 10142
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.7132073222417294
    best_fixed_cost: 4.14234877218198
  - scenario: train
    seed: 10143
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.11066040432738708
    best_fixed_cost: 1.6579254131241332
  - scenario: train
    seed: 10144
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.003233420996900246
    best_fixed_cost: 0.0032367571079762562
  - scenario: train
    seed: 10145
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.724872272434379
    best_fixed_cost: 2.225419078071566
  - scenario: train
    seed: 10146
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7385934163165153
    best_fixed_cost: 2.004416199733178
  - scenario: train
    seed: 10147
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.7723357055570688
    best_fixed_cost: 1.8705575776513033
  - scenario: train
    seed: 10148
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.7210157063757345
    best_fixed_cost: 1.8453798839448723
  - scenario: train
    seed: 10149
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.826394191186095
    best_fixed_cost: 2.3039926667730497
  - scenario: train
    seed: 10150
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.25946594210984153
    best_fixed_cost: 0.25946594210984153
  - scenario: train
    seed: 10151
    m_c: 316.2277660168379
    b_c: 100.0
    total_cost: 0.08239881443440424
    best_fixed_cost: 0.12890115509799444
  - scenario: train
    seed: 10152
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.005325537613153471
    best_fixed_cost: 0.0053288737242294815
  - scenario: train
    seed: 10153
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7208811795995935
    best_fixed_cost: 2.0803332978412246
  - scenario: train
    seed: 10154
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.8267455086557371
    best_fixed_cost: 2.3145390435769397
  - scenario: train
    seed: 10155
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 2.2455302111541537
    best_fixed_cost: 2.6618831396638765
  - scenario: train
    seed: 10156
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.002505472101805759
    best_fixed_cost: 0.004696989242366787
  - scenario: train
    seed: 10157
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.9180547706949904
    best_fixed_cost: 2.3238947471008684
  - scenario: train
    seed: 10158
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.2114845091100162
    best_fixed_cost: 1.3478027656949598
  - scenario: train
    seed: 10159
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0035009865688284464
    best_fixed_cost: 0.0035043226799044568
  - scenario: train
    seed: 10160
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7721765172856148
    best_fixed_cost: 0.9011539393686911
  - scenario: train
    seed: 10161
    m_c: 1.0
    b_c: 1000.0
    total_cost: 3.0845785617125845
    best_fixed_cost: 3.7033045036034205
  - scenario: train
    seed: 10162
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9331518421112099
    best_fixed_cost: 1.1181909870493236
  - scenario: train
    seed: 10163
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7277867266636504
    best_fixed_cost: 2.330936740915111
  - scenario: train
    seed: 10164
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.009674023190012157
    best_fixed_cost: 0.29038696576350137
  - scenario: train
    seed: 10165
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.02741296035409238
    best_fixed_cost: 0.25544376169752575
  - scenario: train
    seed: 10166
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.212708421704168
    best_fixed_cost: 2.331943071982234
  - scenario: train
    seed: 10167
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.7543020049669735
    best_fixed_cost: 0.7845592778284742
  - scenario: train
    seed: 10168
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.6510529616629839
    best_fixed_cost: 0.7228659941808184
  - scenario: train
    seed: 10169
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.8146311010532625
    best_fixed_cost: 2.502737902503524
  - scenario: train
    seed: 10170
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.040071259789518
    best_fixed_cost: 1.2351140965875318
  - scenario: train
    seed: 10171
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.0069993608654067676
    best_fixed_cost: 0.027043250318723573
  - scenario: train
    seed: 10172
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.7548706052433947
    best_fixed_cost: 2.3636041800871084
  - scenario: train
    seed: 10173
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.7297813986434074
    best_fixed_cost: 0.8466477576717529
  - scenario: train
    seed: 10174
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.4930155361059279
    best_fixed_cost: 1.7407567838326627
  - scenario: train
    seed: 10175
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.136728422919754
    best_fixed_cost: 2.288060941759144
  - scenario: train
    seed: 10176
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.06469310270930152
    best_fixed_cost: 0.07645031467961916
  - scenario: train
    seed: 10177
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0029617574053957254
    best_fixed_cost: 0.002965093516471736
  - scenario: train
    seed: 10178
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.2534405674643785
    best_fixed_cost: 1.3660715993591224
  - scenario: train
    seed: 10179
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.2794410837037935
    best_fixed_cost: 3.3038151794933457
  - scenario: train
    seed: 10180
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.1376713153659435
    best_fixed_cost: 1.5002612405797278
  - scenario: train
    seed: 10181
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.003586059193965224
    best_fixed_cost: 0.0035893953050412345
  - scenario: train
    seed: 10182
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.105857696854446
    best_fixed_cost: 3.105857696854446
  - scenario: train
    seed: 10183
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.09557106323229995
    best_fixed_cost: 4.810867060446487
  - scenario: train
    seed: 10184
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.05580846503557396
    best_fixed_cost: 0.06730330348511925
  - scenario: train
    seed: 10185
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.007712183303884782
    best_fixed_cost: 0.007908372840000587
  - scenario: train
    seed: 10186
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02455846826949188
    best_fixed_cost: 0.02456180438056789
  - scenario: train
    seed: 10187
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.070321082057114
    best_fixed_cost: 2.5497853646359654
  - scenario: train
    seed: 10188
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.3517091083546468
    best_fixed_cost: 0.5105264421663261
  - scenario: train
    seed: 10189
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.692888263990965
    best_fixed_cost: 2.04363394529603
  - scenario: train
    seed: 10190
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.8682427227221967
    best_fixed_cost: 1.8682427227221967
  - scenario: train
    seed: 10191
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7352647126728294
    best_fixed_cost: 1.005023007681925
  - scenario: train
    seed: 10192
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.5161043043089155
    best_fixed_cost: 0.5416203432213605
  - scenario: train
    seed: 10193
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7337529694253264
    best_fixed_cost: 0.864856995686097
  - scenario: train
    seed: 10194
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.5740572522827675
    best_fixed_cost: 3.8958208412231383
  - scenario: train
    seed: 10195
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.07008860003752852
    best_fixed_cost: 0.09098644141864619
  - scenario: train
    seed: 10196
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.03075704538777858
    best_fixed_cost: 0.034304619748654244
  - scenario: train
    seed: 10197
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.23065840795054918
    best_fixed_cost: 0.2631946228437731
  - scenario: train
    seed: 10198
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.005306666989561783
    best_fixed_cost: 0.005310003100637794
  - scenario: train
    seed: 10199
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.19943404012920754
    best_fixed_cost: 0.2579308076776795
  - scenario: train
    seed: 10200
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.026314098013686345
    best_fixed_cost: 0.03767957076338451
  - scenario: train
    seed: 10201
    m_c: 3162.2776601683795
    b_c: 1778.2794100389228
    total_cost: 0.9004725915663363
    best_fixed_cost: 0.9995557855625553
  - scenario: train
    seed: 10202
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.2317191524604347
    best_fixed_cost: 1.2598227976980898
  - scenario: train
    seed: 10203
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.020559451249535607
    best_fixed_cost: 0.020562787360611616
  - scenario: train
    seed: 10204
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7047823515380786
    best_fixed_cost: 0.7928841896792505
  - scenario: train
    seed: 10205
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1743916930656688
    best_fixed_cost: 1.4523894248558813
  - scenario: train
    seed: 10206
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.8268484331038997
    best_fixed_cost: 1.986088995952983
  - scenario: train
    seed: 10207
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.0811652089211568
    best_fixed_cost: 3.202789650508784
  - scenario: train
    seed: 10208
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.2211918104068962
    best_fixed_cost: 1.6078509831635897
  - scenario: train
    seed: 10209
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 1.3029257395838352
    best_fixed_cost: 2.3543587738755876
  - scenario: train
    seed: 10210
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4489678581913408
    best_fixed_cost: 3.4489678581913408
  - scenario: train
    seed: 10211
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.0851009717786215
    best_fixed_cost: 1.1994804015252942
  - scenario: train
    seed: 10212
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.204220043280948
    best_fixed_cost: 2.5367375905551444
  - scenario: train
    seed: 10213
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.07812889156262981
    best_fixed_cost: 0.08543231239190682
  - scenario: train
    seed: 10214
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.08252672605324081
    best_fixed_cost: 0.10758642156174264
  - scenario: train
    seed: 10215
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.16622698721050766
    best_fixed_cost: 0.3477064317079752
  - scenario: train
    seed: 10216
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.451608069114287
    best_fixed_cost: 3.389631928489318
  - scenario: train
    seed: 10217
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.13914142741615482
    best_fixed_cost: 0.18054269896722028
  - scenario: train
    seed: 10218
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.4490659537170019
    best_fixed_cost: 0.47727614057307244
  - scenario: train
    seed: 10219
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.638254448118787
    best_fixed_cost: 0.6642313430881625
  - scenario: train
    seed: 10220
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1302130165646742
    best_fixed_cost: 1.312803999128979
  - scenario: train
    seed: 10221
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.761513912071127
    best_fixed_cost: 0.8505643531337271
  - scenario: train
    seed: 10222
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.1192023194722263
    best_fixed_cost: 1.3238739988461217
  - scenario: train
    seed: 10223
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.001985985800022378
    best_fixed_cost: 0.0019893219110983886
  - scenario: train
    seed: 10224
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.5694550573173184
    best_fixed_cost: 0.7143545628915607
  - scenario: train
    seed: 10225
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.52641502364569
    best_fixed_cost: 3.128577559538432
  - scenario: train
    seed: 10226
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0038631524856382444
    best_fixed_cost: 0.003866488596714255
  - scenario: train
    seed: 10227
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.0184075765018326
    best_fixed_cost: 1.2151140023351636
  - scenario: train
    seed: 10228
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.082563998739709
    best_fixed_cost: 3.082563998739709
  - scenario: train
    seed: 10229
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.022249163732824154
    best_fixed_cost: 0.8296669466418529
  - scenario: train
    seed: 10230
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.004324353493665362
    best_fixed_cost: 0.7554118058832899
  - scenario: train
    seed: 10231
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.6540545266329938
    best_fixed_cost: 0.9257290065931585
  - scenario: train
    seed: 10232
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.107016956466997
    best_fixed_cost: 2.107016956466997
  - scenario: train
    seed: 10233
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.23364196782910343
    best_fixed_cost: 0.2996436113199388
  - scenario: train
    seed: 10234
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 0.4534058953915283
    best_fixed_cost: 0.5515721302477277
  - scenario: train
    seed: 10235
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2491983979544425
    best_fixed_cost: 2.847915111996098
  - scenario: train
    seed: 10236
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.255131582925954
    best_fixed_cost: 1.255131582925954
  - scenario: train
    seed: 10237
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.618106923711501
    best_fixed_cost: 2.943109443145978
  - scenario: train
    seed: 10238
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.009054782670390617
    best_fixed_cost: 0.01116773416092872
  - scenario: train
    seed: 10239
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.3002282332476729
    best_fixed_cost: 1.9633204582830432
  - scenario: train
    seed: 10240
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.10824169488986853
    best_fixed_cost: 0.12965312159708292
  - scenario: train
    seed: 10241
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.827915871804936
    best_fixed_cost: 1.1597303778845405
  - scenario: train
    seed: 10242
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.002971322411429595
    best_fixed_cost: 0.004418356856445522
  - scenario: train
    seed: 10243
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.0206284350366873
    best_fixed_cost: 3.060132546130917
  - scenario: train
    seed: 10244
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.0031816546571842266
    best_fixed_cost: 0.003245576893376787
  - scenario: train
    seed: 10245
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.00504388311603529
    best_fixed_cost: 0.009362346962564229
  - scenario: train
    seed: 10246
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.5320753024160487
    best_fixed_cost: 0.5544705619423645
  - scenario: train
    seed: 10247
    m_c: 10000.0
    b_c: 316.2277660168379
    total_cost: 0.674955011875741
    best_fixed_cost: 1.1337179265788773
  - scenario: train
    seed: 10248
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.14693262541664295
    best_fixed_cost: 0.17627919796516786
  - scenario: train
    seed: 10249
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0038540544935829007
    best_fixed_cost: 0.003857390604658911
  - scenario: train
    seed: 10250
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.3741572798165078
    best_fixed_cost: 0.446007368390935
  - scenario: train
    seed: 10251
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.746107515461451
    best_fixed_cost: 0.9752594726761736
  - scenario: train
    seed: 10252
    m_c: 10000.0
    b_c: 1000.0
    total_cost: 0.15343881273825594
    best_fixed_cost: 0.4651453005105325
  - scenario: train
    seed: 10253
    m_c: 316.2277660168379
    b_c: 31622.776601683792
    total_cost: 0.07347373112982372
    best_fixed_cost: 0.078894257550772
  - scenario: train
    seed: 10254
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0280187690155964
    best_fixed_cost: 2.2419696376109743
  - scenario: train
    seed: 10255
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.013459873245421286
    best_fixed_cost: 0.013463209356497297
  - scenario: train
    seed: 10256
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.9860877915200126
    best_fixed_cost: 2.4302456639158754
  - scenario: train
    seed: 10257
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 1.9698183078721183
    best_fixed_cost: 2.3848489666383044
  - scenario: train
    seed: 10258
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.41807204007402554
    best_fixed_cost: 0.4750913881520305
  - scenario: train
    seed: 10259
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.5825560834675518
    best_fixed_cost: 2.054118775686922
  - scenario: train
    seed: 10260
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.633476321352535
    best_fixed_cost: 3.633476321352535
  - scenario: train
    seed: 10261
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.6688679717030117
    best_fixed_cost: 0.761973617804786
  - scenario: train
    seed: 10262
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.12997453408244883
    best_fixed_cost: 0.1504312143771357
  - scenario: train
    seed: 10263
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0017401714320230926
    best_fixed_cost: 0.0017435075430991033
  - scenario: train
    seed: 10264
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.091425981745258
    best_fixed_cost: 2.2881155263053414
  - scenario: train
    seed: 10265
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.0025298859724908183
    best_fixed_cost: 0.0030773768733801457
  - scenario: train
    seed: 10266
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 0.522202450443543
    best_fixed_cost: 0.6198534907769974
  - scenario: train
    seed: 10267
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.018939711110281175
    best_fixed_cost: 0.0206204591570079
  - scenario: train
    seed: 10268
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.0973422354495708
    best_fixed_cost: 3.3973554456887447
  - scenario: train
    seed: 10269
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.929628875031169
    best_fixed_cost: 3.551907749041583
  - scenario: train
    seed: 10270
    m_c: 100000.0
    b_c: 562341.3251903491
    total_cost: 0.2718337050525768
    best_fixed_cost: 2.6530555582248603
  - scenario: train
    seed: 10271
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.0746679121437905
    best_fixed_cost: 3.2480238505245307
  - scenario: train
    seed: 10272
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.327931100827207
    best_fixed_cost: 0.33781249432976657
  - scenario: train
    seed: 10273
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1367349360869397
    best_fixed_cost: 1.3276560655643144
  - scenario: train
    seed: 10274
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.0016419714193551846
    best_fixed_cost: 0.0026488043114351
  - scenario: train
    seed: 10275
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.0032317292965082112
    best_fixed_cost: 0.011967078827981774
  - scenario: train
    seed: 10276
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.4586647890528153
    best_fixed_cost: 1.4586647890528153
  - scenario: train
    seed: 10277
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.8550627192663612
    best_fixed_cost: 3.106885047126659
  - scenario: train
    seed: 10278
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.006935802357963683
    best_fixed_cost: 0.0069391384690396934
  - scenario: train
    seed: 10279
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.16549632281166266
    best_fixed_cost: 0.1808816600532261
  - scenario: train
    seed: 10280
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.5758081045813368
    best_fixed_cost: 2.197303343318864
  - scenario: train
    seed: 10281
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.1781988079795386
    best_fixed_cost: 0.20362521233264427
  - scenario: train
    seed: 10282
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.027300445338277347
    best_fixed_cost: 0.07579023290205492
  - scenario: train
    seed: 10283
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0074091310166241485
    best_fixed_cost: 0.007412467127700159
  - scenario: train
    seed: 10284
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.043972728654201404
    best_fixed_cost: 0.12030288166217878
  - scenario: train
    seed: 10285
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.16399287462728274
    best_fixed_cost: 0.2235992723196489
  - scenario: train
    seed: 10286
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.41767327865249215
    best_fixed_cost: 0.4426779115981213
  - scenario: train
    seed: 10287
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.1604480190576634
    best_fixed_cost: 1.5123834991979337
  - scenario: train
    seed: 10288
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.005757000230761523
    best_fixed_cost: 0.010588881869102429
  - scenario: train
    seed: 10289
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0027364607377282453
    best_fixed_cost: 0.0027397968488042557
  - scenario: train
    seed: 10290
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.019537152869280497
    best_fixed_cost: 0.019540488980356506
  - scenario: train
    seed: 10291
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.5513499096783958
    best_fixed_cost: 1.8885332799884518
  - scenario: train
    seed: 10292
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.3217582533666615
    best_fixed_cost: 0.3302911475333221
  - scenario: train
    seed: 10293
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.8635757605663916
    best_fixed_cost: 2.4327096947822375
  - scenario: train
    seed: 10294
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.047660365080642
    best_fixed_cost: 2.345794376191988
  - scenario: train
    seed: 10295
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.8355095696092723
    best_fixed_cost: 3.2499820586591066
  - scenario: train
    seed: 10296
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.012738110502295974
    best_fixed_cost: 0.02171202104483611
  - scenario: train
    seed: 10297
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9956435478560035
    best_fixed_cost: 1.2386321351639407
  - scenario: train
    seed: 10298
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1589018107585203
    best_fixed_cost: 1.2296360739369552
  - scenario: train
    seed: 10299
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.19766428866518
    best_fixed_cost: 1.4565941346137226
  - scenario: train
    seed: 10300
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 1.2423229834418004
    best_fixed_cost: 1.9782761862097809
  - scenario: train
    seed: 10301
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.1427234103750432
    best_fixed_cost: 1.1864894504748256
  - scenario: train
    seed: 10302
    m_c: 10.0
    b_c: 562.341325190349
    total_cost: 2.049545317338909
    best_fixed_cost: 2.5062897569727545
  - scenario: train
    seed: 10303
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3672332360518535
    best_fixed_cost: 1.6485990963489752
  - scenario: train
    seed: 10304
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.7303915450222953
    best_fixed_cost: 0.8628456275363757
  - scenario: train
    seed: 10305
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.1186158092809305
    best_fixed_cost: 1.4867059979199464
  - scenario: train
    seed: 10306
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.41276622614773917
    best_fixed_cost: 0.4579360568251686
  - scenario: train
    seed: 10307
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.04101442545195538
    best_fixed_cost: 0.07769979354334995
  - scenario: train
    seed: 10308
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.006984328414028895
    best_fixed_cost: 0.01077130979547601
  - scenario: train
    seed: 10309
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4270145250623585
    best_fixed_cost: 1.7517887625946393
  - scenario: train
    seed: 10310
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.316574378685866
    best_fixed_cost: 1.5672234238968363
  - scenario: train
    seed: 10311
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.001877198133462038
    best_fixed_cost: 0.0018805342445380486
  - scenario: train
    seed: 10312
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.020127824765073115
    best_fixed_cost: 0.23415968251207434
  - scenario: train
    seed: 10313
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01579871566519389
    best_fixed_cost: 0.0158020517762699
  - scenario: train
    seed: 10314
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.5736927684580476
    best_fixed_cost: 0.6004664722587659
  - scenario: train
    seed: 10315
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.6734000365464414
    best_fixed_cost: 2.0570062889670018
  - scenario: train
    seed: 10316
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4937626953995629
    best_fixed_cost: 1.8494740241328227
  - scenario: train
    seed: 10317
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.20637336427911532
    best_fixed_cost: 0.507900840764639
  - scenario: train
    seed: 10318
    m_c: 316.2277660168379
    b_c: 56234.13251903491
    total_cost: 1.1164780825558882
    best_fixed_cost: 1.2520077380250714
  - scenario: train
    seed: 10319
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.135408953916123
    best_fixed_cost: 2.2649717273149323
  - scenario: train
    seed: 10320
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.43192634348342396
    best_fixed_cost: 0.49813711189064636
  - scenario: train
    seed: 10321
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.878693352774712
    best_fixed_cost: 2.878693352774712
  - scenario: train
    seed: 10322
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.4470631317570994
    best_fixed_cost: 4.065729589458604
  - scenario: train
    seed: 10323
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.035397103069020504
    best_fixed_cost: 0.08628413264013494
  - scenario: train
    seed: 10324
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.011541288799827205
    best_fixed_cost: 0.5494892165246742
  - scenario: train
    seed: 10325
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.00731553308762131
    best_fixed_cost: 0.007318869198697321
  - scenario: train
    seed: 10326
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.5949043432702896
    best_fixed_cost: 1.9771049078903906
  - scenario: train
    seed: 10327
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 2.3775077865411967
    best_fixed_cost: 2.3862340283922463
  - scenario: train
    seed: 10328
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.5160489468140501
    best_fixed_cost: 1.951232414491117
  - scenario: train
    seed: 10329
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.5783787389114425
    best_fixed_cost: 0.6970783659596279
  - scenario: train
    seed: 10330
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.048032637488217
    best_fixed_cost: 2.048032637488217
  - scenario: train
    seed: 10331
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.019431284848789986
    best_fixed_cost: 0.029512848496406924
  - scenario: train
    seed: 10332
    m_c: 1.0
    b_c: 10000.0
    total_cost: 0.011481840902043627
    best_fixed_cost: 0.014759493698015665
  - scenario: train
    seed: 10333
    m_c: 10000.0
    b_c: 1000000.0
    total_cost: 0.01623149306202441
    best_fixed_cost: 0.017680659329265904
  - scenario: train
    seed: 10334
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3056040684188879
    best_fixed_cost: 1.5643022729446372
  - scenario: train
    seed: 10335
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.448018025789233
    best_fixed_cost: 4.2086924776650445
  - scenario: train
    seed: 10336
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.6169269708887701
    best_fixed_cost: 1.9737819710330313
  - scenario: train
    seed: 10337
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.8927892564194235
    best_fixed_cost: 0.9496655051605098
  - scenario: train
    seed: 10338
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.2899421149889903
    best_fixed_cost: 0.3104689612445053
  - scenario: train
    seed: 10339
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.33985392650689417
    best_fixed_cost: 0.3510556350391925
  - scenario: train
    seed: 10340
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.524950476786817
    best_fixed_cost: 3.849884715461056
  - scenario: train
    seed: 10341
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.0226445471977879
    best_fixed_cost: 1.0847049278954208
  - scenario: train
    seed: 10342
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.0031038297695373134
    best_fixed_cost: 0.004319293218912669
  - scenario: train
    seed: 10343
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1170637649975483
    best_fixed_cost: 1.3904748420706508
  - scenario: train
    seed: 10344
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7138566999120876
    best_fixed_cost: 0.8429340259421193
  - scenario: train
    seed: 10345
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.2313988425404185
    best_fixed_cost: 1.3596067638939258
  - scenario: train
    seed: 10346
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4429617491729676
    best_fixed_cost: 3.4429617491729676
  - scenario: train
    seed: 10347
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.677999687597345
    best_fixed_cost: 3.1234683226561564
  - scenario: train
    seed: 10348
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.5937035002364808
    best_fixed_cost: 2.146538206010869
  - scenario: train
    seed: 10349
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.05453483610122854
    best_fixed_cost: 0.3546541497758917
  - scenario: train
    seed: 10350
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.350541408061177
    best_fixed_cost: 3.062281547824409
  - scenario: train
    seed: 10351
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.003435960362262273
    best_fixed_cost: 0.006869471909808855
  - scenario: train
    seed: 10352
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.011651721625405112
    best_fixed_cost: 0.011655057736481123
  - scenario: train
    seed: 10353
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.0239908849877343
    best_fixed_cost: 0.047938949429692006
  - scenario: train
    seed: 10354
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3991660032576982
    best_fixed_cost: 1.7124448947255682
  - scenario: train
    seed: 10355
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.912168403492356
    best_fixed_cost: 0.9557444979020628
  - scenario: train
    seed: 10356
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 0.6820468059899025
    best_fixed_cost: 0.84139211516258
  - scenario: train
    seed: 10357
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.6801561619566876
    best_fixed_cost: 2.0948747523045657
  - scenario: train
    seed: 10358
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 1.1454640954711062
    best_fixed_cost: 1.4126035693922774
  - scenario: train
    seed: 10359
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.7318613334926448
    best_fixed_cost: 0.8621302099018885
  - scenario: train
    seed: 10360
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 0.23348632552667503
    best_fixed_cost: 0.32528067365447944
  - scenario: train
    seed: 10361
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.9156891840262378
    best_fixed_cost: 2.465987947992788
  - scenario: train
    seed: 10362
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.1263656027618825
    best_fixed_cost: 1.3603160189061045
  - scenario: train
    seed: 10363
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.5730983553700895
    best_fixed_cost: 0.6533978366890192
  - scenario: train
    seed: 10364
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.07180054515202372
    best_fixed_cost: 0.09276353989624733
  - scenario: train
    seed: 10365
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.35236807866666087
    best_fixed_cost: 1.2539275612931693
  - scenario: train
    seed: 10366
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0016576978043183206
    best_fixed_cost: 0.0016610339153943312
  - scenario: train
    seed: 10367
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.3648100814437044
    best_fixed_cost: 0.49805678989795305
  - scenario: train
    seed: 10368
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 1.2655918169263363
    best_fixed_cost: 1.5960244797531093
  - scenario: train
    seed: 10369
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7253685074649774
    best_fixed_cost: 1.9004896986555784
  - scenario: train
    seed: 10370
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.087895341847118
    best_fixed_cost: 2.1836143460253097
  - scenario: train
    seed: 10371
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9709410321531207
    best_fixed_cost: 1.096593883894832
  - scenario: train
    seed: 10372
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.8969325605498675
    best_fixed_cost: 0.9726131705887938
  - scenario: train
    seed: 10373
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.014335277061712837
    best_fixed_cost: 0.06508549044404437
  - scenario: train
    seed: 10374
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.8096062195219083
    best_fixed_cost: 4.31814267103074
  - scenario: train
    seed: 10375
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.0072567256394030395
    best_fixed_cost: 0.030068933685416667
  - scenario: train
    seed: 10376
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.006246213636589907
    best_fixed_cost: 0.007856350488845889
  - scenario: train
    seed: 10377
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1209096288662275
    best_fixed_cost: 1.3635546389692856
  - scenario: train
    seed: 10378
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.022503444988257414
    best_fixed_cost: 0.022506781099333423
  - scenario: train
    seed: 10379
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.007658114512679098
    best_fixed_cost: 0.009820367068839772
  - scenario: train
    seed: 10380
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 1.560756934840636
    best_fixed_cost: 1.7776059439442462
  - scenario: train
    seed: 10381
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.6428204354701023
    best_fixed_cost: 0.7142344921103192
  - scenario: train
    seed: 10382
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.018654882572419852
    best_fixed_cost: 3.2888348877921185
  - scenario: train
    seed: 10383
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.9428340511309026
    best_fixed_cost: 2.9428340511309026
  - scenario: train
    seed: 10384
    m_c: 3162.2776601683795
    b_c: 31622.776601683792
    total_cost: 0.8393807353573012
    best_fixed_cost: 0.9000067815267918
  - scenario: train
    seed: 10385
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 0.08237169658425386
    best_fixed_cost: 0.08308963684581185
  - scenario: train
    seed: 10386
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.14399829623740987
    best_fixed_cost: 1.0050114428947479
  - scenario: train
    seed: 10387
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.0552081045381614
    best_fixed_cost: 1.25974814717266
  - scenario: train
    seed: 10388
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.014986898173372547
    best_fixed_cost: 0.8835184883799696
  - scenario: train
    seed: 10389
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.5644606033631077
    best_fixed_cost: 1.8943577123429598
  - scenario: train
    seed: 10390
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.5726043758996939
    best_fixed_cost: 0.6048363875999845
  - scenario: train
    seed: 10391
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.0744687528800205
    best_fixed_cost: 2.1249580111629767
  - scenario: train
    seed: 10392
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.2799404646645909
    best_fixed_cost: 1.7646401073798588
  - scenario: train
    seed: 10393
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4457218201684325
    best_fixed_cost: 3.4457218201684325
  - scenario: train
    seed: 10394
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.4131763344618111
    best_fixed_cost: 1.4131763344618111
  - scenario: train
    seed: 10395
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009665573873499951
    best_fixed_cost: 0.009668909984575962
  - scenario: train
    seed: 10396
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.04084750231855674
    best_fixed_cost: 0.08910874674730404
  - scenario: train
    seed: 10397
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0014710118952738094
    best_fixed_cost: 0.00147434800634982
  - scenario: train
    seed: 10398
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.7844794101235896
    best_fixed_cost: 0.8085447140699195
  - scenario: train
    seed: 10399
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.921377362393966
    best_fixed_cost: 1.281548901730864
  - scenario: train
    seed: 10400
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.5572747189725306
    best_fixed_cost: 0.5572747189725306
  - scenario: train
    seed: 10401
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.01464707121571415
    best_fixed_cost: 0.19529580747079478
  - scenario: train
    seed: 10402
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.13325143602483386
    best_fixed_cost: 0.13672888186009932
  - scenario: train
    seed: 10403
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2480338058619735
    best_fixed_cost: 2.5522423881048057
  - scenario: train
    seed: 10404
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.8720254765743848
    best_fixed_cost: 0.9657812736777027
  - scenario: train
    seed: 10405
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.01269185599148016
    best_fixed_cost: 0.015224187105909224
  - scenario: train
    seed: 10406
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 1.0160615969230802
    best_fixed_cost: 1.3150216385722773
  - scenario: train
    seed: 10407
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.70625075420737
    best_fixed_cost: 0.889846475468681
  - scenario: train
    seed: 10408
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.2215554197556062
    best_fixed_cost: 1.3256795525119205
  - scenario: train
    seed: 10409
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.8002527275167742
    best_fixed_cost: 0.8289442723307152
  - scenario: train
    seed: 10410
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.6370918485460937
    best_fixed_cost: 2.1248852993997636
  - scenario: train
    seed: 10411
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.05754486029511117
    best_fixed_cost: 0.07013578971383042
  - scenario: train
    seed: 10412
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.003109502616665637
    best_fixed_cost: 0.003241754107221252
  - scenario: train
    seed: 10413
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0063904265909784696
    best_fixed_cost: 0.00639376270205448
  - scenario: train
    seed: 10414
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.6179183669460909
    best_fixed_cost: 0.720907171865513
  - scenario: train
    seed: 10415
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.011082240451149483
    best_fixed_cost: 0.011085576562225493
  - scenario: train
    seed: 10416
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 2.486563639560857
    best_fixed_cost: 2.9598786191781556
  - scenario: train
    seed: 10417
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 1.6814032524090246
    best_fixed_cost: 2.072541587117509
  - scenario: train
    seed: 10418
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3103012838132655
    best_fixed_cost: 1.7853219435125776
  - scenario: train
    seed: 10419
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.875297747313523
    best_fixed_cost: 1.9362302014203603
  - scenario: train
    seed: 10420
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004314018980297658
    best_fixed_cost: 0.004317355091373669
  - scenario: train
    seed: 10421
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.006475554291839349
    best_fixed_cost: 0.010790631595221341
  - scenario: train
    seed: 10422
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.5507833340880719
    best_fixed_cost: 0.5507833340880719
  - scenario: train
    seed: 10423
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.08792924496392862
    best_fixed_cost: 0.4664379672115687
  - scenario: train
    seed: 10424
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.8841805007640218
    best_fixed_cost: 2.4304801207536237
  - scenario: train
    seed: 10425
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3875703737937795
    best_fixed_cost: 1.613076659491869
  - scenario: train
    seed: 10426
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.3949775794814085
    best_fixed_cost: 2.838524470370403
  - scenario: train
    seed: 10427
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.47205539010003766
    best_fixed_cost: 0.5684744643036544
  - scenario: train
    seed: 10428
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015689145709621256
    best_fixed_cost: 0.015692481820697265
  - scenario: train
    seed: 10429
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.8026702956994811
    best_fixed_cost: 0.9462974813450746
  - scenario: train
    seed: 10430
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 0.3830622982266216
    best_fixed_cost: 0.47217163427768877
  - scenario: train
    seed: 10431
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.400366964211168
    best_fixed_cost: 2.503325531522376
  - scenario: train
    seed: 10432
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.1784539246671595
    best_fixed_cost: 3.4131396203802855
  - scenario: train
    seed: 10433
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9072486854582609
    best_fixed_cost: 1.0044323564299589
  - scenario: train
    seed: 10434
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.010971996802693642
    best_fixed_cost: 0.04039712770478721
  - scenario: train
    seed: 10435
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.003935541665097284
    best_fixed_cost: 0.003938877776173295
  - scenario: train
    seed: 10436
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.9679659144981153
    best_fixed_cost: 1.2563573005460382
  - scenario: train
    seed: 10437
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.9768747350931215
    best_fixed_cost: 3.362884975957934
  - scenario: train
    seed: 10438
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.806171570844394
    best_fixed_cost: 3.2018091310585257
  - scenario: train
    seed: 10439
    m_c: 31622.776601683792
    b_c: 100.0
    total_cost: 0.8671498397697767
    best_fixed_cost: 1.4318511076430054
  - scenario: train
    seed: 10440
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.9822977442210767
    best_fixed_cost: 1.3429032911111407
  - scenario: train
    seed: 10441
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.247710111858041
    best_fixed_cost: 1.5005656083146028
  - scenario: train
    seed: 10442
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.6205343119916438
    best_fixed_cost: 3.1344706642662805
  - scenario: train
    seed: 10443
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.9080417638642362
    best_fixed_cost: 2.0316018401931006
  - scenario: train
    seed: 10444
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.534410901894887
    best_fixed_cost: 3.8805489320764055
  - scenario: train
    seed: 10445
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.01611705757014713
    best_fixed_cost: 0.024945888563173865
  - scenario: train
    seed: 10446
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.048510327103186
    best_fixed_cost: 2.5071725356584884
  - scenario: train
    seed: 10447
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 4.2171114916832355
    best_fixed_cost: 4.2171114916832355
  - scenario: train
    seed: 10448
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.2164050967747406
    best_fixed_cost: 2.3848490377475966
  - scenario: train
    seed: 10449
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.4480069023901637
    best_fixed_cost: 0.47725136897564946
  - scenario: train
    seed: 10450
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.414127934763472
    best_fixed_cost: 0.42596089339829796
  - scenario: train
    seed: 10451
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.6216559403777743
    best_fixed_cost: 0.6470768879447208
  - scenario: train
    seed: 10452
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.810765631839218
    best_fixed_cost: 3.883223413421094
  - scenario: train
    seed: 10453
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.5457676716376327
    best_fixed_cost: 0.5622919459450628
  - scenario: train
    seed: 10454
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3091766327645398
    best_fixed_cost: 1.4810910929082637
  - scenario: train
    seed: 10455
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.216442050344419
    best_fixed_cost: 2.6806195879181303
  - scenario: train
    seed: 10456
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.32026841139097806
    best_fixed_cost: 0.34630169986940784
  - scenario: train
    seed: 10457
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.1496541674898957
    best_fixed_cost: 0.17611725469707626
  - scenario: train
    seed: 10458
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.004059819707370014
    best_fixed_cost: 0.023036427717466265
  - scenario: train
    seed: 10459
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.36478135533892997
    best_fixed_cost: 0.3986739655058151
  - scenario: train
    seed: 10460
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.5086447620802371
    best_fixed_cost: 1.124312823381995
  - scenario: train
    seed: 10461
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 0.37551320992534565
    best_fixed_cost: 0.3838922132666131
  - scenario: train
    seed: 10462
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3260857054523454
    best_fixed_cost: 1.762010199396386
  - scenario: train
    seed: 10463
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004167112650848573
    best_fixed_cost: 0.0041704487619245835
  - scenario: train
    seed: 10464
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.2489487531235133
    best_fixed_cost: 1.3502217511593202
  - scenario: train
    seed: 10465
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.02075295092215698
    best_fixed_cost: 0.026878231070564557
  - scenario: train
    seed: 10466
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.3250882121873879
    best_fixed_cost: 0.36014749921180533
  - scenario: train
    seed: 10467
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.060806829407804436
    best_fixed_cost: 0.07256271852879179
  - scenario: train
    seed: 10468
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.5797832481707299
    best_fixed_cost: 0.6489737790387478
  - scenario: train
    seed: 10469
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.4598697675353503
    best_fixed_cost: 0.5377636944191801
  - scenario: train
    seed: 10470
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3022712364169826
    best_fixed_cost: 1.7297286479386258
  - scenario: train
    seed: 10471
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.3209826222136765
    best_fixed_cost: 2.3209826222136765
  - scenario: train
    seed: 10472
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0017463820159023425
    best_fixed_cost: 0.0017497181269783531
  - scenario: train
    seed: 10473
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.00294559259503189
    best_fixed_cost: 0.0029489287061079004
  - scenario: train
    seed: 10474
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.5161391873207286
    best_fixed_cost: 0.5413723464154875
  - scenario: train
    seed: 10475
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.7008285816821136
    best_fixed_cost: 0.7398337527517156
  - scenario: train
    seed: 10476
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 3.3828257495470826
    best_fixed_cost: 3.4538456322516953
  - scenario: train
    seed: 10477
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.002355006349572586
    best_fixed_cost: 0.0023583424606485963
  - scenario: train
    seed: 10478
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.005276278225099458
    best_fixed_cost: 0.005279614336175469
  - scenario: train
    seed: 10479
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7036523157490784
    best_fixed_cost: 0.8322638576027861
  - scenario: train
    seed: 10480
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.05390287844383179
    best_fixed_cost: 0.05402462882357583
  - scenario: train
    seed: 10481
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 1.0879726659743396
    best_fixed_cost: 1.2461749627626488
  - scenario: train
    seed: 10482
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.014169501527930594
    best_fixed_cost: 0.01471999888408799
  - scenario: train
    seed: 10483
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.06614188031951908
    best_fixed_cost: 0.2139341648088424
  - scenario: train
    seed: 10484
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0031923766881168476
    best_fixed_cost: 0.003195712799192858
  - scenario: train
    seed: 10485
    m_c: 10000.0
    b_c: 100.0
    total_cost: 0.6189210929814721
    best_fixed_cost: 1.1240093909242543
  - scenario: train
    seed: 10486
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.14404471497069607
    best_fixed_cost: 0.1536577203927906
  - scenario: train
    seed: 10487
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.41160623411927966
    best_fixed_cost: 0.4516201095489434
  - scenario: train
    seed: 10488
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009504827058406058
    best_fixed_cost: 0.009508163169482069
  - scenario: train
    seed: 10489
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.031743992126679416
    best_fixed_cost: 0.050559686299842095
  - scenario: train
    seed: 10490
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.11599909657884586
    best_fixed_cost: 0.396991055037387
  - scenario: train
    seed: 10491
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.12221923602536
    best_fixed_cost: 3.12221923602536
  - scenario: train
    seed: 10492
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.305254651692271
    best_fixed_cost: 1.445314514415507
  - scenario: train
    seed: 10493
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.08113650806984647
    best_fixed_cost: 0.820314539864643
  - scenario: train
    seed: 10494
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.4694507407411658
    best_fixed_cost: 0.5347677334761013
  - scenario: train
    seed: 10495
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.311000043736746
    best_fixed_cost: 1.5921408557972803
  - scenario: train
    seed: 10496
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012224953819748075
    best_fixed_cost: 0.012228289930824086
  - scenario: train
    seed: 10497
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.352115953870565
    best_fixed_cost: 2.668919603811045
  - scenario: train
    seed: 10498
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.38236407202740846
    best_fixed_cost: 0.4933121109771791
  - scenario: train
    seed: 10499
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.5017072842958281
    best_fixed_cost: 1.5017072842958281
  open: true
