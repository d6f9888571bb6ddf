# oracle_const on the test suite: the best constant of a 11 x 25 log grid over the wide range, per episode, in hindsight.
# Produced by: python -m hydro_env.baselines.oracle --suite test --out configs/oracle_const_test.yaml (983 s wall). Not a policy: the 100 of the score.
command: python -m hydro_env.baselines.oracle --suite test --out configs/oracle_const_test.yaml
suite: test
grid:
- 11
- 25
env:
  agent_dt: 0.01
  action_range: wide
  reward: bounded
  sensor_noise: true
mean_cost: 3.7563008246794607
episodes:
- scenario: paper_fig7
  seed: 100
  m_c: 3162.2776601683795
  b_c: 1000000.0
  cost: 0.04340216543809478
- scenario: paper_fig7
  seed: 101
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  cost: 0.04082071968606969
- scenario: paper_fig7
  seed: 102
  m_c: 3162.2776601683795
  b_c: 1000000.0
  cost: 0.055233245500228526
- scenario: paper_fig7
  seed: 103
  m_c: 100000.0
  b_c: 1000000.0
  cost: 0.04903744737992201
- scenario: paper_fig11
  seed: 100
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 1.3914877898914353
- scenario: paper_fig11
  seed: 101
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 1.496629274039907
- scenario: paper_fig11
  seed: 102
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 1.5071274716640775
- scenario: paper_fig11
  seed: 103
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 1.3922003573616268
- scenario: paper_fig12
  seed: 100
  m_c: 10.0
  b_c: 1000.0
  cost: 4.532507249407852
- scenario: paper_fig12
  seed: 101
  m_c: 10.0
  b_c: 1000.0
  cost: 4.390366932897147
- scenario: paper_fig12
  seed: 102
  m_c: 10.0
  b_c: 1000.0
  cost: 4.522239240385674
- scenario: paper_fig12
  seed: 103
  m_c: 10.0
  b_c: 1000.0
  cost: 4.6997902622341945
- scenario: paper_fig13
  seed: 100
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 1.7019583742220188
- scenario: paper_fig13
  seed: 101
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 1.7157924567334297
- scenario: paper_fig13
  seed: 102
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 1.716682396114439
- scenario: paper_fig13
  seed: 103
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 1.6969074127801742
- scenario: paper_fig14
  seed: 100
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.3768093166530324
- scenario: paper_fig14
  seed: 101
  m_c: 10.0
  b_c: 56234.13251903491
  cost: 2.533025156768151
- scenario: paper_fig14
  seed: 102
  m_c: 10.0
  b_c: 100000.0
  cost: 2.5410465293710476
- scenario: paper_fig14
  seed: 103
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.3791527775883585
- scenario: train
  seed: 10000
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 4.526045972426651
- scenario: train
  seed: 10001
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.727332548148766
- scenario: train
  seed: 10002
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 4.327753299723929
- scenario: train
  seed: 10003
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 2.6784832739661812
- scenario: train
  seed: 10004
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  cost: 0.21986981448057602
- scenario: train
  seed: 10005
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 0.026620713083342545
- scenario: train
  seed: 10006
  m_c: 3.1622776601683795
  b_c: 1000.0
  cost: 10.310655656413092
- scenario: train
  seed: 10007
  m_c: 1000.0
  b_c: 5623413.251903491
  cost: 5.401852464979568
- scenario: train
  seed: 10008
  m_c: 10.0
  b_c: 1000.0
  cost: 3.8376060103017062
- scenario: train
  seed: 10009
  m_c: 100.0
  b_c: 100000.0
  cost: 1.7281170915723787
- scenario: train
  seed: 10010
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  cost: 10.099824956332066
- scenario: train
  seed: 10011
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 5.798459374442097
- scenario: train
  seed: 10012
  m_c: 10.0
  b_c: 1000.0
  cost: 4.975812833739076
- scenario: train
  seed: 10013
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  cost: 0.025196495305490015
- scenario: train
  seed: 10014
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.008354076295445396
- scenario: train
  seed: 10015
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.6741468502323835
- scenario: train
  seed: 10016
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 0.10065489028286499
- scenario: train
  seed: 10017
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.409143679929139
- scenario: train
  seed: 10018
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 0.6080566395801732
- scenario: train
  seed: 10019
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 0.07944129531344117
- scenario: train
  seed: 10020
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.015579395955812418
- scenario: train
  seed: 10021
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.039779971243747075
- scenario: train
  seed: 10022
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  cost: 1.3131759888389993
- scenario: train
  seed: 10023
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 4.812772238520923
- scenario: train
  seed: 10024
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.12090763430132
- scenario: train
  seed: 10025
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 0.03672810891050275
- scenario: train
  seed: 10026
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 1.9824745706206648
- scenario: train
  seed: 10027
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  cost: 0.29980604764773733
- scenario: train
  seed: 10028
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.015331047594745115
- scenario: train
  seed: 10029
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.008205399384798976
- scenario: train
  seed: 10030
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 3.09221010133366
- scenario: train
  seed: 10031
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.025553640698046578
- scenario: train
  seed: 10032
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  cost: 0.932936637924226
- scenario: train
  seed: 10033
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  cost: 0.01063524562838558
- scenario: train
  seed: 10034
  m_c: 10.0
  b_c: 100000.0
  cost: 3.7925032546293846
- scenario: train
  seed: 10035
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.339818061342752
- scenario: train
  seed: 10036
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  cost: 5.484883662216838
- scenario: train
  seed: 10037
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  cost: 9.24567599600208
- scenario: train
  seed: 10038
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 1.31472756792122
- scenario: train
  seed: 10039
  m_c: 31622.776601683792
  b_c: 10000000.0
  cost: 0.08041003335027548
- scenario: train
  seed: 10040
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 10.70651608956725
- scenario: train
  seed: 10041
  m_c: 10.0
  b_c: 100000.0
  cost: 5.2322652761430435
- scenario: train
  seed: 10042
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 2.0966047661928355
- scenario: train
  seed: 10043
  m_c: 100000.0
  b_c: 100000000.0
  cost: 16.45015977805065
- scenario: train
  seed: 10044
  m_c: 31.622776601683793
  b_c: 100000.0
  cost: 5.052960240055156
- scenario: train
  seed: 10045
  m_c: 10.0
  b_c: 1000.0
  cost: 5.798308614369681
- scenario: train
  seed: 10046
  m_c: 100.0
  b_c: 1778279.410038923
  cost: 0.5825115308959641
- scenario: train
  seed: 10047
  m_c: 100.0
  b_c: 1778279.410038923
  cost: 2.490940405798324
- scenario: train
  seed: 10048
  m_c: 3162.2776601683795
  b_c: 1000000.0
  cost: 4.515663546325077
- scenario: train
  seed: 10049
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 1.1528111637931797
- scenario: train
  seed: 10050
  m_c: 100000.0
  b_c: 17782794.100389227
  cost: 12.086241584899701
- scenario: train
  seed: 10051
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  cost: 0.06488269061269694
- scenario: train
  seed: 10052
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.8004044775407299
- scenario: train
  seed: 10053
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.7717896553617845
- scenario: train
  seed: 10054
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 4.249454007831979
- scenario: train
  seed: 10055
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  cost: 0.057604845392085324
- scenario: train
  seed: 10056
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 0.30247611294754545
- scenario: train
  seed: 10057
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 1.6738601314696206
- scenario: train
  seed: 10058
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  cost: 2.9194149377210894
- scenario: train
  seed: 10059
  m_c: 10.0
  b_c: 100000.0
  cost: 2.5678824289411235
- scenario: train
  seed: 10060
  m_c: 100.0
  b_c: 31622.776601683792
  cost: 0.11290446515188472
- scenario: train
  seed: 10061
  m_c: 1000.0
  b_c: 562341.3251903491
  cost: 1.1920707136595354
- scenario: train
  seed: 10062
  m_c: 10.0
  b_c: 1000.0
  cost: 8.511117770385269
- scenario: train
  seed: 10063
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  cost: 0.08944452707006542
- scenario: train
  seed: 10064
  m_c: 100.0
  b_c: 31622.776601683792
  cost: 0.6054652009837665
- scenario: train
  seed: 10065
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.06766041067604504
- scenario: train
  seed: 10066
  m_c: 10000.0
  b_c: 31622776.60168379
  cost: 4.674771984902574
- scenario: train
  seed: 10067
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.921930536128468
- scenario: train
  seed: 10068
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 0.753876584501312
- scenario: train
  seed: 10069
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  cost: 14.453494733143499
- scenario: train
  seed: 10070
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.011343090119047088
- scenario: train
  seed: 10071
  m_c: 100.0
  b_c: 56234.13251903491
  cost: 0.3997538031115785
- scenario: train
  seed: 10072
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 1.1249884367393017
- scenario: train
  seed: 10073
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 15.066714343584502
- scenario: train
  seed: 10074
  m_c: 10.0
  b_c: 100000.0
  cost: 2.1010427650930588
- scenario: train
  seed: 10075
  m_c: 100.0
  b_c: 1000000.0
  cost: 0.04150161217608097
- scenario: train
  seed: 10076
  m_c: 100.0
  b_c: 1000000.0
  cost: 2.702256908598768
- scenario: train
  seed: 10077
  m_c: 100000.0
  b_c: 56234132.51903491
  cost: 11.460268549073595
- scenario: train
  seed: 10078
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 12.715994115121498
- scenario: train
  seed: 10079
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 0.01138964115939284
- scenario: train
  seed: 10080
  m_c: 10.0
  b_c: 31622.776601683792
  cost: 0.039148346552300185
- scenario: train
  seed: 10081
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 2.790389976172335
- scenario: train
  seed: 10082
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 10.59615987206324
- scenario: train
  seed: 10083
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.81824891204289
- scenario: train
  seed: 10084
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.008560133709989764
- scenario: train
  seed: 10085
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 0.027470867276363584
- scenario: train
  seed: 10086
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.6818463432149384
- scenario: train
  seed: 10087
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.0451323175488199
- scenario: train
  seed: 10088
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  cost: 8.237736802496201
- scenario: train
  seed: 10089
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  cost: 0.019815447095698026
- scenario: train
  seed: 10090
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  cost: 2.9416578062636063
- scenario: train
  seed: 10091
  m_c: 1000.0
  b_c: 5623413.251903491
  cost: 0.11548928936054294
- scenario: train
  seed: 10092
  m_c: 10000.0
  b_c: 5623413.251903491
  cost: 0.3108583284585877
- scenario: train
  seed: 10093
  m_c: 10000.0
  b_c: 56234132.51903491
  cost: 10.897782970657099
- scenario: train
  seed: 10094
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 0.08250721340906092
- scenario: train
  seed: 10095
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 6.590225226559881
- scenario: train
  seed: 10096
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 7.103811732614617
- scenario: train
  seed: 10097
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 0.204557351635836
- scenario: train
  seed: 10098
  m_c: 1000.0
  b_c: 1000000.0
  cost: 6.355890939019796
- scenario: train
  seed: 10099
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 6.3255227478347305
- scenario: train
  seed: 10100
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 14.790212182652839
- scenario: train
  seed: 10101
  m_c: 100000.0
  b_c: 17782794.100389227
  cost: 0.044064761107900155
- scenario: train
  seed: 10102
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 4.734819332640137
- scenario: train
  seed: 10103
  m_c: 10.0
  b_c: 5623.413251903491
  cost: 0.6150784424893359
- scenario: train
  seed: 10104
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 6.823254405317265
- scenario: train
  seed: 10105
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.11665537985486019
- scenario: train
  seed: 10106
  m_c: 10.0
  b_c: 1000.0
  cost: 5.096682471541965
- scenario: train
  seed: 10107
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 10.484727199988598
- scenario: train
  seed: 10108
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  cost: 1.799581013601117
- scenario: train
  seed: 10109
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.287341347467582
- scenario: train
  seed: 10110
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.030159298406918188
- scenario: train
  seed: 10111
  m_c: 100.0
  b_c: 1778279.410038923
  cost: 0.0892604151088565
- scenario: train
  seed: 10112
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 13.062015550910925
- scenario: train
  seed: 10113
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 5.321131677929347
- scenario: train
  seed: 10114
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.021006579095306448
- scenario: train
  seed: 10115
  m_c: 100000.0
  b_c: 31622776.60168379
  cost: 5.21106094874383
- scenario: train
  seed: 10116
  m_c: 316.2277660168379
  b_c: 17782.794100389227
  cost: 4.794498148281608
- scenario: train
  seed: 10117
  m_c: 31.622776601683793
  b_c: 1778.2794100389228
  cost: 0.5081862034607676
- scenario: train
  seed: 10118
  m_c: 100.0
  b_c: 3162.2776601683795
  cost: 4.655828547969624
- scenario: train
  seed: 10119
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 3.8537256595011193
- scenario: train
  seed: 10120
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  cost: 0.4029009902669327
- scenario: train
  seed: 10121
  m_c: 100.0
  b_c: 1778279.410038923
  cost: 0.31895564992012837
- scenario: train
  seed: 10122
  m_c: 10.0
  b_c: 1000.0
  cost: 8.983210106836333
- scenario: train
  seed: 10123
  m_c: 1000.0
  b_c: 1000000.0
  cost: 0.26347825984114287
- scenario: train
  seed: 10124
  m_c: 1.0
  b_c: 1000.0
  cost: 9.216134045870403
- scenario: train
  seed: 10125
  m_c: 100.0
  b_c: 316227.7660168379
  cost: 0.20106421723762552
- scenario: train
  seed: 10126
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 0.3379587382743574
- scenario: train
  seed: 10127
  m_c: 1000.0
  b_c: 562341.3251903491
  cost: 0.1070223265734837
- scenario: train
  seed: 10128
  m_c: 100000.0
  b_c: 31622776.60168379
  cost: 10.626960898939988
- scenario: train
  seed: 10129
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 4.115916536304809
- scenario: train
  seed: 10130
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  cost: 5.793517919884141
- scenario: train
  seed: 10131
  m_c: 100000.0
  b_c: 316227.7660168379
  cost: 0.3699835790010661
- scenario: train
  seed: 10132
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  cost: 0.0631728913668272
- scenario: train
  seed: 10133
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 4.145742982275327
- scenario: train
  seed: 10134
  m_c: 100.0
  b_c: 56234.13251903491
  cost: 0.01900430849878454
- scenario: train
  seed: 10135
  m_c: 10.0
  b_c: 1000.0
  cost: 9.121453299082129
- scenario: train
  seed: 10136
  m_c: 10000.0
  b_c: 10000000.0
  cost: 0.05084852853494385
- scenario: train
  seed: 10137
  m_c: 31622.776601683792
  b_c: 100.0
  cost: 0.4117578840971848
- scenario: train
  seed: 10138
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  cost: 0.04194683788047896
- scenario: train
  seed: 10139
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  cost: 1.0223157013430058
- scenario: train
  seed: 10140
  m_c: 10000.0
  b_c: 5623413.251903491
  cost: 2.7180997480416274
- scenario: train
  seed: 10141
  m_c: 10.0
  b_c: 1000.0
  cost: 4.787178945882388
- scenario: train
  seed: 10142
  m_c: 10000.0
  b_c: 31622776.60168379
  cost: 7.311205648787983
- scenario: train
  seed: 10143
  m_c: 10000.0
  b_c: 10000000.0
  cost: 0.1679349650433539
- scenario: train
  seed: 10144
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.016167104984501232
- scenario: train
  seed: 10145
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 7.916265113093277
- scenario: train
  seed: 10146
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  cost: 7.445461732390737
- scenario: train
  seed: 10147
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  cost: 7.748753362896282
- scenario: train
  seed: 10148
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  cost: 5.18267091742606
- scenario: train
  seed: 10149
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 3.9292273778124533
- scenario: train
  seed: 10150
  m_c: 3162.2776601683795
  b_c: 10000000.0
  cost: 1.128854329312958
- scenario: train
  seed: 10151
  m_c: 1000.0
  b_c: 100.0
  cost: 0.06627275613277919
- scenario: train
  seed: 10152
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.02662768806576736
- scenario: train
  seed: 10153
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 5.74865791317765
- scenario: train
  seed: 10154
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 8.220386145686126
- scenario: train
  seed: 10155
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  cost: 11.109987167044997
- scenario: train
  seed: 10156
  m_c: 1000.0
  b_c: 1000000.0
  cost: 0.012521316064271763
- scenario: train
  seed: 10157
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 7.95811896258394
- scenario: train
  seed: 10158
  m_c: 10.0
  b_c: 1000.0
  cost: 5.927657432282513
- scenario: train
  seed: 10159
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.017504932844142236
- scenario: train
  seed: 10160
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 3.4598551722765576
- scenario: train
  seed: 10161
  m_c: 100000.0
  b_c: 100000000.0
  cost: 13.804304124966137
- scenario: train
  seed: 10162
  m_c: 10.0
  b_c: 1000.0
  cost: 4.657424462067118
- scenario: train
  seed: 10163
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.9882121275541085
- scenario: train
  seed: 10164
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 0.04544058333696009
- scenario: train
  seed: 10165
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 0.08676420850042606
- scenario: train
  seed: 10166
  m_c: 10000.0
  b_c: 10000000.0
  cost: 10.500113463626375
- scenario: train
  seed: 10167
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 3.071617776467569
- scenario: train
  seed: 10168
  m_c: 10.0
  b_c: 100000.0
  cost: 2.4777986387565996
- scenario: train
  seed: 10169
  m_c: 10.0
  b_c: 1000.0
  cost: 8.229080472645842
- scenario: train
  seed: 10170
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.200258838254577
- scenario: train
  seed: 10171
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 0.034906992943436875
- scenario: train
  seed: 10172
  m_c: 10.0
  b_c: 1000.0
  cost: 8.76145209959676
- scenario: train
  seed: 10173
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 3.5496359038751146
- scenario: train
  seed: 10174
  m_c: 10.0
  b_c: 1000.0
  cost: 7.394390356262905
- scenario: train
  seed: 10175
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 10.6249088298903
- scenario: train
  seed: 10176
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 0.177942649453922
- scenario: train
  seed: 10177
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.01480878702697863
- scenario: train
  seed: 10178
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.194535015346475
- scenario: train
  seed: 10179
  m_c: 100000.0
  b_c: 100000000.0
  cost: 13.359755296521161
- scenario: train
  seed: 10180
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 5.657447922698899
- scenario: train
  seed: 10181
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.017930295969826125
- scenario: train
  seed: 10182
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 12.043066405433455
- scenario: train
  seed: 10183
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 0.2106094889831926
- scenario: train
  seed: 10184
  m_c: 100.0
  b_c: 100000.0
  cost: 0.20517420345896778
- scenario: train
  seed: 10185
  m_c: 31.622776601683793
  b_c: 100000.0
  cost: 0.03353603158553613
- scenario: train
  seed: 10186
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.12279234134745942
- scenario: train
  seed: 10187
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 9.74222754952417
- scenario: train
  seed: 10188
  m_c: 1000.0
  b_c: 5623413.251903491
  cost: 0.34872475885594734
- scenario: train
  seed: 10189
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.517953092479877
- scenario: train
  seed: 10190
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  cost: 9.115548011159989
- scenario: train
  seed: 10191
  m_c: 10.0
  b_c: 1000.0
  cost: 3.600168839552298
- scenario: train
  seed: 10192
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 2.4364076173453366
- scenario: train
  seed: 10193
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 3.328243527210345
- scenario: train
  seed: 10194
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 1.4678551471292007
- scenario: train
  seed: 10195
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  cost: 0.07996407524003694
- scenario: train
  seed: 10196
  m_c: 10.0
  b_c: 316227.7660168379
  cost: 0.13029642363323848
- scenario: train
  seed: 10197
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 1.0650558296705288
- scenario: train
  seed: 10198
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.02653333494780892
- scenario: train
  seed: 10199
  m_c: 3.1622776601683795
  b_c: 31622.776601683792
  cost: 0.9670114529100263
- scenario: train
  seed: 10200
  m_c: 100.0
  b_c: 1000000.0
  cost: 0.09305736364961567
- scenario: train
  seed: 10201
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 0.8070352126968352
- scenario: train
  seed: 10202
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  cost: 5.9195668909602865
- scenario: train
  seed: 10203
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.10279725624767806
- scenario: train
  seed: 10204
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 2.8228829638328747
- scenario: train
  seed: 10205
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.845179325171547
- scenario: train
  seed: 10206
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 9.01384174460106
- scenario: train
  seed: 10207
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 13.398685719406568
- scenario: train
  seed: 10208
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 6.041728469123
- scenario: train
  seed: 10209
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  cost: 6.466324730187531
- scenario: train
  seed: 10210
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 13.891662336402906
- scenario: train
  seed: 10211
  m_c: 100.0
  b_c: 100000.0
  cost: 4.985295271936791
- scenario: train
  seed: 10212
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  cost: 10.721570622350644
- scenario: train
  seed: 10213
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 0.38590331157754126
- scenario: train
  seed: 10214
  m_c: 100.0
  b_c: 177827.94100389228
  cost: 0.35061289642677584
- scenario: train
  seed: 10215
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 0.2652545388805622
- scenario: train
  seed: 10216
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 8.716989934881816
- scenario: train
  seed: 10217
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  cost: 0.4606557316055736
- scenario: train
  seed: 10218
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 0.5229445830640655
- scenario: train
  seed: 10219
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 2.5446621676431986
- scenario: train
  seed: 10220
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 5.334890085707853
- scenario: train
  seed: 10221
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  cost: 3.018683617866676
- scenario: train
  seed: 10222
  m_c: 10.0
  b_c: 1000.0
  cost: 5.387913525935627
- scenario: train
  seed: 10223
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.009929929000111894
- scenario: train
  seed: 10224
  m_c: 10.0
  b_c: 1000.0
  cost: 2.570281763549389
- scenario: train
  seed: 10225
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 12.601594568590524
- scenario: train
  seed: 10226
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.019315762428191226
- scenario: train
  seed: 10227
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 4.922351546763189
- scenario: train
  seed: 10228
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 13.215472369902933
- scenario: train
  seed: 10229
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  cost: 0.11119771866335786
- scenario: train
  seed: 10230
  m_c: 100000.0
  b_c: 17782794.100389227
  cost: 0.02157822903193799
- scenario: train
  seed: 10231
  m_c: 100.0
  b_c: 316227.7660168379
  cost: 1.7995329456256013
- scenario: train
  seed: 10232
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  cost: 9.951262033222584
- scenario: train
  seed: 10233
  m_c: 1000.0
  b_c: 31622.776601683792
  cost: 1.1262859359212114
- scenario: train
  seed: 10234
  m_c: 3.1622776601683795
  b_c: 1000.0
  cost: 1.974112663494418
- scenario: train
  seed: 10235
  m_c: 100.0
  b_c: 1778279.410038923
  cost: 4.895393802133673
- scenario: train
  seed: 10236
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 5.047471367016874
- scenario: train
  seed: 10237
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 10.765886806043147
- scenario: train
  seed: 10238
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 0.028349066421787465
- scenario: train
  seed: 10239
  m_c: 3162.2776601683795
  b_c: 10000000.0
  cost: 0.2732631020417562
- scenario: train
  seed: 10240
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 0.3409899247645781
- scenario: train
  seed: 10241
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 3.1127376463417513
- scenario: train
  seed: 10242
  m_c: 100000.0
  b_c: 10000000.0
  cost: 0.01483109299952234
- scenario: train
  seed: 10243
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 0.10310551636565511
- scenario: train
  seed: 10244
  m_c: 1000.0
  b_c: 316227.7660168379
  cost: 0.015905562174696117
- scenario: train
  seed: 10245
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  cost: 0.02519621001281978
- scenario: train
  seed: 10246
  m_c: 100.0
  b_c: 56234.13251903491
  cost: 1.2982549810271402
- scenario: train
  seed: 10247
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 1.439399508107638
- scenario: train
  seed: 10248
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 0.3745571173008526
- scenario: train
  seed: 10249
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.019270272467914507
- scenario: train
  seed: 10250
  m_c: 1000.0
  b_c: 5623413.251903491
  cost: 1.3318768431657113
- scenario: train
  seed: 10251
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 3.587802619640613
- scenario: train
  seed: 10252
  m_c: 31622.776601683792
  b_c: 3162.2776601683795
  cost: 0.3152246020471354
- scenario: train
  seed: 10253
  m_c: 316.2277660168379
  b_c: 17782.794100389227
  cost: 0.31762895668512664
- scenario: train
  seed: 10254
  m_c: 1000.0
  b_c: 316227.7660168379
  cost: 5.310624686733444
- scenario: train
  seed: 10255
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.06729936622710644
- scenario: train
  seed: 10256
  m_c: 10000.0
  b_c: 10000000.0
  cost: 6.344191833110995
- scenario: train
  seed: 10257
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  cost: 9.636770635014265
- scenario: train
  seed: 10258
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 1.8632184315251428
- scenario: train
  seed: 10259
  m_c: 1.0
  b_c: 562.341325190349
  cost: 7.633335284616653
- scenario: train
  seed: 10260
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  cost: 15.075453603782481
- scenario: train
  seed: 10261
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 3.340350159869317
- scenario: train
  seed: 10262
  m_c: 100.0
  b_c: 316227.7660168379
  cost: 0.3970419388642616
- scenario: train
  seed: 10263
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.008700857160115465
- scenario: train
  seed: 10264
  m_c: 10.0
  b_c: 1000.0
  cost: 10.060055512593602
- scenario: train
  seed: 10265
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 0.012630220855388417
- scenario: train
  seed: 10266
  m_c: 1.0
  b_c: 1778.2794100389228
  cost: 2.5511721286998283
- scenario: train
  seed: 10267
  m_c: 100.0
  b_c: 100000.0
  cost: 0.09469695555135821
- scenario: train
  seed: 10268
  m_c: 100000.0
  b_c: 31622776.60168379
  cost: 12.731746449908742
- scenario: train
  seed: 10269
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 11.840910927365915
- scenario: train
  seed: 10270
  m_c: 10000.0
  b_c: 3162277.660168379
  cost: 0.3591856962469615
- scenario: train
  seed: 10271
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 13.336941446698724
- scenario: train
  seed: 10272
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  cost: 1.2780380964919205
- scenario: train
  seed: 10273
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.268927564356408
- scenario: train
  seed: 10274
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 0.008182079320322692
- scenario: train
  seed: 10275
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  cost: 0.016055800474958193
- scenario: train
  seed: 10276
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 6.649988771655277
- scenario: train
  seed: 10277
  m_c: 10000.0
  b_c: 3162277.660168379
  cost: 0.9105072571519182
- scenario: train
  seed: 10278
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.03467901178981842
- scenario: train
  seed: 10279
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  cost: 0.5285667907536381
- scenario: train
  seed: 10280
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 7.830184248986072
- scenario: train
  seed: 10281
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 0.8907029083365797
- scenario: train
  seed: 10282
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  cost: 0.11557316028149935
- scenario: train
  seed: 10283
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.03704565508312075
- scenario: train
  seed: 10284
  m_c: 1000.0
  b_c: 3162277.660168379
  cost: 0.11118881443142485
- scenario: train
  seed: 10285
  m_c: 1000.0
  b_c: 562341.3251903491
  cost: 0.613534752016141
- scenario: train
  seed: 10286
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 1.9810583964573705
- scenario: train
  seed: 10287
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 2.9635513556414486
- scenario: train
  seed: 10288
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  cost: 0.028205838335008088
- scenario: train
  seed: 10289
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.013682303688641229
- scenario: train
  seed: 10290
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.09768576434640251
- scenario: train
  seed: 10291
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.317906982072575
- scenario: train
  seed: 10292
  m_c: 100.0
  b_c: 316227.7660168379
  cost: 1.1325969372300706
- scenario: train
  seed: 10293
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  cost: 7.403408607750057
- scenario: train
  seed: 10294
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 8.817468446300687
- scenario: train
  seed: 10295
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 12.677135040258744
- scenario: train
  seed: 10296
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 0.04302178463332319
- scenario: train
  seed: 10297
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 3.678986617430708
- scenario: train
  seed: 10298
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.725695871997394
- scenario: train
  seed: 10299
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  cost: 1.5255645730458105
- scenario: train
  seed: 10300
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  cost: 6.178792680167577
- scenario: train
  seed: 10301
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.252641761232514
- scenario: train
  seed: 10302
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 9.955010331720093
- scenario: train
  seed: 10303
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.537924334909111
- scenario: train
  seed: 10304
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 3.103236657035222
- scenario: train
  seed: 10305
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  cost: 0.2623553195912467
- scenario: train
  seed: 10306
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 1.9501371648919212
- scenario: train
  seed: 10307
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 0.11791248506641953
- scenario: train
  seed: 10308
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  cost: 0.0348949737776556
- scenario: train
  seed: 10309
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.46089292179414
- scenario: train
  seed: 10310
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.515294079775325
- scenario: train
  seed: 10311
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.009385990667310192
- scenario: train
  seed: 10312
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  cost: 0.05411990882345958
- scenario: train
  seed: 10313
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.07899357832596947
- scenario: train
  seed: 10314
  m_c: 10.0
  b_c: 56234.13251903491
  cost: 2.5317055964395476
- scenario: train
  seed: 10315
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.378361786290263
- scenario: train
  seed: 10316
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.454311367058873
- scenario: train
  seed: 10317
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 0.3051035724570794
- scenario: train
  seed: 10318
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 5.1368020905627585
- scenario: train
  seed: 10319
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 9.397270014480705
- scenario: train
  seed: 10320
  m_c: 1000.0
  b_c: 31622.776601683792
  cost: 1.8971276562092154
- scenario: train
  seed: 10321
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 11.682530282085889
- scenario: train
  seed: 10322
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  cost: 14.897783684879382
- scenario: train
  seed: 10323
  m_c: 100000.0
  b_c: 100000000.0
  cost: 0.0638802526889911
- scenario: train
  seed: 10324
  m_c: 100000.0
  b_c: 100000000.0
  cost: 0.05752955686553083
- scenario: train
  seed: 10325
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.03657766543810656
- scenario: train
  seed: 10326
  m_c: 10.0
  b_c: 1000.0
  cost: 7.970358166262549
- scenario: train
  seed: 10327
  m_c: 10000.0
  b_c: 31622776.60168379
  cost: 10.822696816764685
- scenario: train
  seed: 10328
  m_c: 10.0
  b_c: 1000.0
  cost: 7.468282539271512
- scenario: train
  seed: 10329
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 2.050502405826439
- scenario: train
  seed: 10330
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 8.5360381791519
- scenario: train
  seed: 10331
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  cost: 0.06645927322167502
- scenario: train
  seed: 10332
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 0.053986456501006024
- scenario: train
  seed: 10333
  m_c: 10000.0
  b_c: 1000000.0
  cost: 0.08113862086426832
- scenario: train
  seed: 10334
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 3.307694956482315
- scenario: train
  seed: 10335
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  cost: 14.741819850381596
- scenario: train
  seed: 10336
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 7.948298262492954
- scenario: train
  seed: 10337
  m_c: 10.0
  b_c: 1000.0
  cost: 4.4330076732739965
- scenario: train
  seed: 10338
  m_c: 1000.0
  b_c: 562341.3251903491
  cost: 0.47247580397355027
- scenario: train
  seed: 10339
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 1.0601659928576106
- scenario: train
  seed: 10340
  m_c: 10000.0
  b_c: 56234132.51903491
  cost: 15.434329153681595
- scenario: train
  seed: 10341
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  cost: 0.6781947374564209
- scenario: train
  seed: 10342
  m_c: 3162.2776601683795
  b_c: 1000000.0
  cost: 0.015157073810780792
- scenario: train
  seed: 10343
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.10787830169414
- scenario: train
  seed: 10344
  m_c: 10.0
  b_c: 1000.0
  cost: 3.5692513217804565
- scenario: train
  seed: 10345
  m_c: 100.0
  b_c: 1778279.410038923
  cost: 6.000719441088182
- scenario: train
  seed: 10346
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 14.448895013790047
- scenario: train
  seed: 10347
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 12.496054641942177
- scenario: train
  seed: 10348
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 7.626431121867611
- scenario: train
  seed: 10349
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 0.25631146472337174
- scenario: train
  seed: 10350
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 11.665304428969277
- scenario: train
  seed: 10351
  m_c: 100.0
  b_c: 100000.0
  cost: 0.017178201811263685
- scenario: train
  seed: 10352
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.05825860812702557
- scenario: train
  seed: 10353
  m_c: 100.0
  b_c: 316227.7660168379
  cost: 0.09751938930408573
- scenario: train
  seed: 10354
  m_c: 10.0
  b_c: 1000.0
  cost: 6.980693215879854
- scenario: train
  seed: 10355
  m_c: 10000.0
  b_c: 316227.7660168379
  cost: 4.29748630719631
- scenario: train
  seed: 10356
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 2.466824102268327
- scenario: train
  seed: 10357
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.436074534481255
- scenario: train
  seed: 10358
  m_c: 3.1622776601683795
  b_c: 1000.0
  cost: 5.647457305948293
- scenario: train
  seed: 10359
  m_c: 1000.0
  b_c: 1000000.0
  cost: 1.491066945246381
- scenario: train
  seed: 10360
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  cost: 1.1659030913762083
- scenario: train
  seed: 10361
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.908239241876279
- scenario: train
  seed: 10362
  m_c: 10.0
  b_c: 1000.0
  cost: 5.431299308151209
- scenario: train
  seed: 10363
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 2.551929280007694
- scenario: train
  seed: 10364
  m_c: 10000.0
  b_c: 17782794.100389227
  cost: 0.2591389057167033
- scenario: train
  seed: 10365
  m_c: 1000.0
  b_c: 5623413.251903491
  cost: 0.37795411797450534
- scenario: train
  seed: 10366
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.008288489021591605
- scenario: train
  seed: 10367
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  cost: 0.2863662314364773
- scenario: train
  seed: 10368
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  cost: 6.303615149982068
- scenario: train
  seed: 10369
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  cost: 7.59334814739212
- scenario: train
  seed: 10370
  m_c: 100.0
  b_c: 56234.13251903491
  cost: 5.432415093068034
- scenario: train
  seed: 10371
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 1.4106242444278243
- scenario: train
  seed: 10372
  m_c: 10.0
  b_c: 100000.0
  cost: 3.821781004206146
- scenario: train
  seed: 10373
  m_c: 1000.0
  b_c: 1000000.0
  cost: 0.07149810281803282
- scenario: train
  seed: 10374
  m_c: 100000.0
  b_c: 56234132.51903491
  cost: 16.91137701303148
- scenario: train
  seed: 10375
  m_c: 100000.0
  b_c: 31622776.60168379
  cost: 0.03605313045469756
- scenario: train
  seed: 10376
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  cost: 0.031201597881309086
- scenario: train
  seed: 10377
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 3.9174827449087526
- scenario: train
  seed: 10378
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.11251722494128709
- scenario: train
  seed: 10379
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 0.03828389478541042
- scenario: train
  seed: 10380
  m_c: 1000.0
  b_c: 316227.7660168379
  cost: 4.0087827581801285
- scenario: train
  seed: 10381
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.92460620640856
- scenario: train
  seed: 10382
  m_c: 10000.0
  b_c: 31622776.60168379
  cost: 0.09105206797782922
- scenario: train
  seed: 10383
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 11.723893571773608
- scenario: train
  seed: 10384
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  cost: 2.5659601794085183
- scenario: train
  seed: 10385
  m_c: 1000.0
  b_c: 56234.13251903491
  cost: 0.3272980133887771
- scenario: train
  seed: 10386
  m_c: 100000.0
  b_c: 56234132.51903491
  cost: 0.19502464346008913
- scenario: train
  seed: 10387
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  cost: 2.399191221167001
- scenario: train
  seed: 10388
  m_c: 100000.0
  b_c: 31622776.60168379
  cost: 0.0747352168566013
- scenario: train
  seed: 10389
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.436238480140566
- scenario: train
  seed: 10390
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 1.97454266072855
- scenario: train
  seed: 10391
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  cost: 5.627286411732268
- scenario: train
  seed: 10392
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 6.178462920989594
- scenario: train
  seed: 10393
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 14.46173359918602
- scenario: train
  seed: 10394
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  cost: 6.541057925092503
- scenario: train
  seed: 10395
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.04832786936749977
- scenario: train
  seed: 10396
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  cost: 0.14647455861560021
- scenario: train
  seed: 10397
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.007355059476369049
- scenario: train
  seed: 10398
  m_c: 10.0
  b_c: 100000.0
  cost: 3.146360653166529
- scenario: train
  seed: 10399
  m_c: 10.0
  b_c: 1000.0
  cost: 3.844006647239778
- scenario: train
  seed: 10400
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  cost: 2.761233218715334
- scenario: train
  seed: 10401
  m_c: 31622.776601683792
  b_c: 10000000.0
  cost: 0.07319197829897041
- scenario: train
  seed: 10402
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  cost: 0.3855844477548403
- scenario: train
  seed: 10403
  m_c: 1000.0
  b_c: 3162277.660168379
  cost: 8.21275893522626
- scenario: train
  seed: 10404
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 4.1003622589739175
- scenario: train
  seed: 10405
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 0.05489382264040274
- scenario: train
  seed: 10406
  m_c: 100.0
  b_c: 1000000.0
  cost: 4.877263281644003
- scenario: train
  seed: 10407
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 3.5287471719389085
- scenario: train
  seed: 10408
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 5.00793775162527
- scenario: train
  seed: 10409
  m_c: 31.622776601683793
  b_c: 100000.0
  cost: 3.556699795600568
- scenario: train
  seed: 10410
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 8.119341110671604
- scenario: train
  seed: 10411
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 0.1512532237813319
- scenario: train
  seed: 10412
  m_c: 3162.2776601683795
  b_c: 1000000.0
  cost: 0.015536668638428099
- scenario: train
  seed: 10413
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.031952132954892354
- scenario: train
  seed: 10414
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 1.9305295225020631
- scenario: train
  seed: 10415
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.05541120225574742
- scenario: train
  seed: 10416
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  cost: 11.928694915278212
- scenario: train
  seed: 10417
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.748802915922502
- scenario: train
  seed: 10418
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.036353466994617
- scenario: train
  seed: 10419
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 5.69212028204109
- scenario: train
  seed: 10420
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.021570094901488295
- scenario: train
  seed: 10421
  m_c: 316.2277660168379
  b_c: 10000000.0
  cost: 0.03230928015163207
- scenario: train
  seed: 10422
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  cost: 2.742234780508021
- scenario: train
  seed: 10423
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  cost: 0.12029869592154288
- scenario: train
  seed: 10424
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.817388901892329
- scenario: train
  seed: 10425
  m_c: 316.2277660168379
  b_c: 1000000.0
  cost: 3.472759796053514
- scenario: train
  seed: 10426
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  cost: 5.656341829566115
- scenario: train
  seed: 10427
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.2113930456819455
- scenario: train
  seed: 10428
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.0784457285481063
- scenario: train
  seed: 10429
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 3.830910453710907
- scenario: train
  seed: 10430
  m_c: 1.0
  b_c: 1778.2794100389228
  cost: 1.8806805394021802
- scenario: train
  seed: 10431
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 5.6410140852259865
- scenario: train
  seed: 10432
  m_c: 10000.0
  b_c: 31622776.60168379
  cost: 14.497136397694915
- scenario: train
  seed: 10433
  m_c: 1000.0
  b_c: 10000000.0
  cost: 4.475768268423902
- scenario: train
  seed: 10434
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 0.05483297165128421
- scenario: train
  seed: 10435
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.019677708325486425
- scenario: train
  seed: 10436
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 3.8456062415408456
- scenario: train
  seed: 10437
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  cost: 13.048449491852201
- scenario: train
  seed: 10438
  m_c: 100000.0
  b_c: 56234132.51903491
  cost: 10.67313605622907
- scenario: train
  seed: 10439
  m_c: 100.0
  b_c: 17782.794100389227
  cost: 1.9798226476047152
- scenario: train
  seed: 10440
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  cost: 4.908565655247902
- scenario: train
  seed: 10441
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 6.041212558969366
- scenario: train
  seed: 10442
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 10.959600241961326
- scenario: train
  seed: 10443
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 8.716357509450841
- scenario: train
  seed: 10444
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  cost: 8.101280742821263
- scenario: train
  seed: 10445
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  cost: 0.07750658111518853
- scenario: train
  seed: 10446
  m_c: 10.0
  b_c: 1000.0
  cost: 9.983642381358115
- scenario: train
  seed: 10447
  m_c: 10000.0
  b_c: 100000000.0
  cost: 16.80727375274611
- scenario: train
  seed: 10448
  m_c: 1000.0
  b_c: 10000000.0
  cost: 10.733902447128058
- scenario: train
  seed: 10449
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 2.0813005125758064
- scenario: train
  seed: 10450
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  cost: 0.9185565536354858
- scenario: train
  seed: 10451
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  cost: 2.4316795028570612
- scenario: train
  seed: 10452
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 15.435867985824192
- scenario: train
  seed: 10453
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  cost: 0.9288922038216894
- scenario: train
  seed: 10454
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 5.680720844616157
- scenario: train
  seed: 10455
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  cost: 4.2068392535379
- scenario: train
  seed: 10456
  m_c: 100.0
  b_c: 100000.0
  cost: 1.0037204139035525
- scenario: train
  seed: 10457
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  cost: 0.7242941909960546
- scenario: train
  seed: 10458
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  cost: 0.019817246096634152
- scenario: train
  seed: 10459
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 1.4229952967386896
- scenario: train
  seed: 10460
  m_c: 1000.0
  b_c: 562341.3251903491
  cost: 1.3788031094649529
- scenario: train
  seed: 10461
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  cost: 1.573809642754123
- scenario: train
  seed: 10462
  m_c: 10.0
  b_c: 1000.0
  cost: 6.337874972639494
- scenario: train
  seed: 10463
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.020835563254242868
- scenario: train
  seed: 10464
  m_c: 10.0
  b_c: 3162.2776601683795
  cost: 4.720170698437209
- scenario: train
  seed: 10465
  m_c: 10.0
  b_c: 31622.776601683792
  cost: 0.10251048797120224
- scenario: train
  seed: 10466
  m_c: 10.0
  b_c: 1778.2794100389228
  cost: 1.5129397500283468
- scenario: train
  seed: 10467
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  cost: 0.16663625199285922
- scenario: train
  seed: 10468
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 2.345656537984258
- scenario: train
  seed: 10469
  m_c: 10.0
  b_c: 100000.0
  cost: 2.1757936502170825
- scenario: train
  seed: 10470
  m_c: 10.0
  b_c: 1000.0
  cost: 6.436607538918371
- scenario: train
  seed: 10471
  m_c: 316.2277660168379
  b_c: 100000000.0
  cost: 9.629173096077823
- scenario: train
  seed: 10472
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.008731910079511714
- scenario: train
  seed: 10473
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.014727962975159454
- scenario: train
  seed: 10474
  m_c: 100.0
  b_c: 1778279.410038923
  cost: 2.0898929280307725
- scenario: train
  seed: 10475
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  cost: 2.7304361106383968
- scenario: train
  seed: 10476
  m_c: 100000.0
  b_c: 56234132.51903491
  cost: 14.179708335838752
- scenario: train
  seed: 10477
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.011775031747862933
- scenario: train
  seed: 10478
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.026381391125497294
- scenario: train
  seed: 10479
  m_c: 10.0
  b_c: 100000.0
  cost: 2.8870390198066826
- scenario: train
  seed: 10480
  m_c: 100.0
  b_c: 1000000.0
  cost: 0.14699200325409428
- scenario: train
  seed: 10481
  m_c: 100.0
  b_c: 56234.13251903491
  cost: 3.058039694764272
- scenario: train
  seed: 10482
  m_c: 10.0
  b_c: 100000.0
  cost: 0.07083310763850859
- scenario: train
  seed: 10483
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  cost: 0.17599334065330835
- scenario: train
  seed: 10484
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.015961883440584242
- scenario: train
  seed: 10485
  m_c: 100.0
  b_c: 10000.0
  cost: 2.2321400001167833
- scenario: train
  seed: 10486
  m_c: 31622.776601683792
  b_c: 100000000.0
  cost: 0.5606404820622587
- scenario: train
  seed: 10487
  m_c: 10.0
  b_c: 177827.94100389228
  cost: 1.750798147393854
- scenario: train
  seed: 10488
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.047524135292030305
- scenario: train
  seed: 10489
  m_c: 100.0
  b_c: 562341.3251903491
  cost: 0.08584812841326524
- scenario: train
  seed: 10490
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  cost: 0.10830086492190831
- scenario: train
  seed: 10491
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  cost: 13.536603352329454
- scenario: train
  seed: 10492
  m_c: 10.0
  b_c: 1000.0
  cost: 6.449757178489446
- scenario: train
  seed: 10493
  m_c: 100.0
  b_c: 1000000.0
  cost: 0.2050527082792022
- scenario: train
  seed: 10494
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 1.408237910653754
- scenario: train
  seed: 10495
  m_c: 1000.0
  b_c: 562341.3251903491
  cost: 3.8159621890318625
- scenario: train
  seed: 10496
  m_c: 316.2277660168379
  b_c: 100000.0
  cost: 0.06112476909874039
- scenario: train
  seed: 10497
  m_c: 3162.2776601683795
  b_c: 10000000.0
  cost: 10.990497047867903
- scenario: train
  seed: 10498
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  cost: 1.3320763715637538
- scenario: train
  seed: 10499
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  cost: 7.448854314468599
