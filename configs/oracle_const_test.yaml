# oracle_const on the test suite: the best constant of a 11 x 25 log grid over the wide range, per episode, in hindsight.
# Produced by: python -m hydro_env.tools.oracle --suite test --out configs/oracle_const_test.yaml (1262 s wall). Not a policy: the 100 of the score.
# front: every grid point's mean metrics per scenario (the constant front).
command: python -m hydro_env.tools.oracle --suite test --out configs/oracle_const_test.yaml
suite: test
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: bounded
  sensor_noise: true
mean_total_cost: 3.7563008246794607
episodes:
- scenario: paper_fig7
  seed: 100
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.04340216543809478
- scenario: paper_fig7
  seed: 101
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.04082071968606969
- scenario: paper_fig7
  seed: 102
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.055233245500228526
- scenario: paper_fig7
  seed: 103
  m_c: 100000.0
  b_c: 1000000.0
  total_cost: 0.04903744737992201
- scenario: paper_fig11
  seed: 100
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 1.3914877898914353
- scenario: paper_fig11
  seed: 101
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 1.496629274039907
- scenario: paper_fig11
  seed: 102
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 1.5071274716640775
- scenario: paper_fig11
  seed: 103
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 1.3922003573616268
- scenario: paper_fig12
  seed: 100
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.532507249407852
- scenario: paper_fig12
  seed: 101
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.390366932897147
- scenario: paper_fig12
  seed: 102
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.522239240385674
- scenario: paper_fig12
  seed: 103
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.6997902622341945
- scenario: paper_fig13
  seed: 100
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 1.7019583742220188
- scenario: paper_fig13
  seed: 101
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 1.7157924567334297
- scenario: paper_fig13
  seed: 102
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 1.716682396114439
- scenario: paper_fig13
  seed: 103
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 1.6969074127801742
- scenario: paper_fig14
  seed: 100
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.3768093166530324
- scenario: paper_fig14
  seed: 101
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 2.533025156768151
- scenario: paper_fig14
  seed: 102
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.5410465293710476
- scenario: paper_fig14
  seed: 103
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.3791527775883585
- scenario: train
  seed: 10000
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.526045972426651
- scenario: train
  seed: 10001
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.727332548148766
- scenario: train
  seed: 10002
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.327753299723929
- scenario: train
  seed: 10003
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 2.6784832739661812
- scenario: train
  seed: 10004
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 0.21986981448057602
- scenario: train
  seed: 10005
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.026620713083342545
- scenario: train
  seed: 10006
  m_c: 3.1622776601683795
  b_c: 1000.0
  total_cost: 10.310655656413092
- scenario: train
  seed: 10007
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 5.401852464979568
- scenario: train
  seed: 10008
  m_c: 10.0
  b_c: 1000.0
  total_cost: 3.8376060103017062
- scenario: train
  seed: 10009
  m_c: 100.0
  b_c: 100000.0
  total_cost: 1.7281170915723787
- scenario: train
  seed: 10010
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 10.099824956332066
- scenario: train
  seed: 10011
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 5.798459374442097
- scenario: train
  seed: 10012
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.975812833739076
- scenario: train
  seed: 10013
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 0.025196495305490015
- scenario: train
  seed: 10014
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.008354076295445396
- scenario: train
  seed: 10015
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.6741468502323835
- scenario: train
  seed: 10016
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 0.10065489028286499
- scenario: train
  seed: 10017
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.409143679929139
- scenario: train
  seed: 10018
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.6080566395801732
- scenario: train
  seed: 10019
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.07944129531344117
- scenario: train
  seed: 10020
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.015579395955812418
- scenario: train
  seed: 10021
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.039779971243747075
- scenario: train
  seed: 10022
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 1.3131759888389993
- scenario: train
  seed: 10023
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 4.812772238520923
- scenario: train
  seed: 10024
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.12090763430132
- scenario: train
  seed: 10025
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.03672810891050275
- scenario: train
  seed: 10026
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.9824745706206648
- scenario: train
  seed: 10027
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.29980604764773733
- scenario: train
  seed: 10028
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.015331047594745115
- scenario: train
  seed: 10029
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.008205399384798976
- scenario: train
  seed: 10030
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 3.09221010133366
- scenario: train
  seed: 10031
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.025553640698046578
- scenario: train
  seed: 10032
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  total_cost: 0.932936637924226
- scenario: train
  seed: 10033
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 0.01063524562838558
- scenario: train
  seed: 10034
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.7925032546293846
- scenario: train
  seed: 10035
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.339818061342752
- scenario: train
  seed: 10036
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 5.484883662216838
- scenario: train
  seed: 10037
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 9.24567599600208
- scenario: train
  seed: 10038
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 1.31472756792122
- scenario: train
  seed: 10039
  m_c: 31622.776601683792
  b_c: 10000000.0
  total_cost: 0.08041003335027548
- scenario: train
  seed: 10040
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 10.70651608956725
- scenario: train
  seed: 10041
  m_c: 10.0
  b_c: 100000.0
  total_cost: 5.2322652761430435
- scenario: train
  seed: 10042
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 2.0966047661928355
- scenario: train
  seed: 10043
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 16.45015977805065
- scenario: train
  seed: 10044
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 5.052960240055156
- scenario: train
  seed: 10045
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.798308614369681
- scenario: train
  seed: 10046
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 0.5825115308959641
- scenario: train
  seed: 10047
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 2.490940405798324
- scenario: train
  seed: 10048
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 4.515663546325077
- scenario: train
  seed: 10049
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.1528111637931797
- scenario: train
  seed: 10050
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 12.086241584899701
- scenario: train
  seed: 10051
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 0.06488269061269694
- scenario: train
  seed: 10052
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.8004044775407299
- scenario: train
  seed: 10053
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.7717896553617845
- scenario: train
  seed: 10054
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 4.249454007831979
- scenario: train
  seed: 10055
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 0.057604845392085324
- scenario: train
  seed: 10056
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 0.30247611294754545
- scenario: train
  seed: 10057
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 1.6738601314696206
- scenario: train
  seed: 10058
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  total_cost: 2.9194149377210894
- scenario: train
  seed: 10059
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.5678824289411235
- scenario: train
  seed: 10060
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 0.11290446515188472
- scenario: train
  seed: 10061
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 1.1920707136595354
- scenario: train
  seed: 10062
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.511117770385269
- scenario: train
  seed: 10063
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.08944452707006542
- scenario: train
  seed: 10064
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 0.6054652009837665
- scenario: train
  seed: 10065
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.06766041067604504
- scenario: train
  seed: 10066
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 4.674771984902574
- scenario: train
  seed: 10067
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.921930536128468
- scenario: train
  seed: 10068
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.753876584501312
- scenario: train
  seed: 10069
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 14.453494733143499
- scenario: train
  seed: 10070
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.011343090119047088
- scenario: train
  seed: 10071
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.3997538031115785
- scenario: train
  seed: 10072
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 1.1249884367393017
- scenario: train
  seed: 10073
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 15.066714343584502
- scenario: train
  seed: 10074
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.1010427650930588
- scenario: train
  seed: 10075
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 0.04150161217608097
- scenario: train
  seed: 10076
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 2.702256908598768
- scenario: train
  seed: 10077
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 11.460268549073595
- scenario: train
  seed: 10078
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 12.715994115121498
- scenario: train
  seed: 10079
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.01138964115939284
- scenario: train
  seed: 10080
  m_c: 10.0
  b_c: 31622.776601683792
  total_cost: 0.039148346552300185
- scenario: train
  seed: 10081
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 2.790389976172335
- scenario: train
  seed: 10082
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 10.59615987206324
- scenario: train
  seed: 10083
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.81824891204289
- scenario: train
  seed: 10084
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.008560133709989764
- scenario: train
  seed: 10085
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 0.027470867276363584
- scenario: train
  seed: 10086
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.6818463432149384
- scenario: train
  seed: 10087
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.0451323175488199
- scenario: train
  seed: 10088
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 8.237736802496201
- scenario: train
  seed: 10089
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 0.019815447095698026
- scenario: train
  seed: 10090
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 2.9416578062636063
- scenario: train
  seed: 10091
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.11548928936054294
- scenario: train
  seed: 10092
  m_c: 10000.0
  b_c: 5623413.251903491
  total_cost: 0.3108583284585877
- scenario: train
  seed: 10093
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 10.897782970657099
- scenario: train
  seed: 10094
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 0.08250721340906092
- scenario: train
  seed: 10095
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 6.590225226559881
- scenario: train
  seed: 10096
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 7.103811732614617
- scenario: train
  seed: 10097
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 0.204557351635836
- scenario: train
  seed: 10098
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 6.355890939019796
- scenario: train
  seed: 10099
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 6.3255227478347305
- scenario: train
  seed: 10100
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 14.790212182652839
- scenario: train
  seed: 10101
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 0.044064761107900155
- scenario: train
  seed: 10102
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.734819332640137
- scenario: train
  seed: 10103
  m_c: 10.0
  b_c: 5623.413251903491
  total_cost: 0.6150784424893359
- scenario: train
  seed: 10104
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 6.823254405317265
- scenario: train
  seed: 10105
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.11665537985486019
- scenario: train
  seed: 10106
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.096682471541965
- scenario: train
  seed: 10107
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 10.484727199988598
- scenario: train
  seed: 10108
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 1.799581013601117
- scenario: train
  seed: 10109
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.287341347467582
- scenario: train
  seed: 10110
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.030159298406918188
- scenario: train
  seed: 10111
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 0.0892604151088565
- scenario: train
  seed: 10112
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 13.062015550910925
- scenario: train
  seed: 10113
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 5.321131677929347
- scenario: train
  seed: 10114
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.021006579095306448
- scenario: train
  seed: 10115
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 5.21106094874383
- scenario: train
  seed: 10116
  m_c: 316.2277660168379
  b_c: 17782.794100389227
  total_cost: 4.794498148281608
- scenario: train
  seed: 10117
  m_c: 31.622776601683793
  b_c: 1778.2794100389228
  total_cost: 0.5081862034607676
- scenario: train
  seed: 10118
  m_c: 100.0
  b_c: 3162.2776601683795
  total_cost: 4.655828547969624
- scenario: train
  seed: 10119
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 3.8537256595011193
- scenario: train
  seed: 10120
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 0.4029009902669327
- scenario: train
  seed: 10121
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 0.31895564992012837
- scenario: train
  seed: 10122
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.983210106836333
- scenario: train
  seed: 10123
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 0.26347825984114287
- scenario: train
  seed: 10124
  m_c: 1.0
  b_c: 1000.0
  total_cost: 9.216134045870403
- scenario: train
  seed: 10125
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 0.20106421723762552
- scenario: train
  seed: 10126
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 0.3379587382743574
- scenario: train
  seed: 10127
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 0.1070223265734837
- scenario: train
  seed: 10128
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 10.626960898939988
- scenario: train
  seed: 10129
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 4.115916536304809
- scenario: train
  seed: 10130
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 5.793517919884141
- scenario: train
  seed: 10131
  m_c: 100000.0
  b_c: 316227.7660168379
  total_cost: 0.3699835790010661
- scenario: train
  seed: 10132
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 0.0631728913668272
- scenario: train
  seed: 10133
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.145742982275327
- scenario: train
  seed: 10134
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.01900430849878454
- scenario: train
  seed: 10135
  m_c: 10.0
  b_c: 1000.0
  total_cost: 9.121453299082129
- scenario: train
  seed: 10136
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.05084852853494385
- scenario: train
  seed: 10137
  m_c: 31622.776601683792
  b_c: 100.0
  total_cost: 0.4117578840971848
- scenario: train
  seed: 10138
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  total_cost: 0.04194683788047896
- scenario: train
  seed: 10139
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 1.0223157013430058
- scenario: train
  seed: 10140
  m_c: 10000.0
  b_c: 5623413.251903491
  total_cost: 2.7180997480416274
- scenario: train
  seed: 10141
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.787178945882388
- scenario: train
  seed: 10142
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 7.311205648787983
- scenario: train
  seed: 10143
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.1679349650433539
- scenario: train
  seed: 10144
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.016167104984501232
- scenario: train
  seed: 10145
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 7.916265113093277
- scenario: train
  seed: 10146
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  total_cost: 7.445461732390737
- scenario: train
  seed: 10147
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 7.748753362896282
- scenario: train
  seed: 10148
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 5.18267091742606
- scenario: train
  seed: 10149
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 3.9292273778124533
- scenario: train
  seed: 10150
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 1.128854329312958
- scenario: train
  seed: 10151
  m_c: 1000.0
  b_c: 100.0
  total_cost: 0.06627275613277919
- scenario: train
  seed: 10152
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.02662768806576736
- scenario: train
  seed: 10153
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 5.74865791317765
- scenario: train
  seed: 10154
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.220386145686126
- scenario: train
  seed: 10155
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  total_cost: 11.109987167044997
- scenario: train
  seed: 10156
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 0.012521316064271763
- scenario: train
  seed: 10157
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 7.95811896258394
- scenario: train
  seed: 10158
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.927657432282513
- scenario: train
  seed: 10159
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.017504932844142236
- scenario: train
  seed: 10160
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 3.4598551722765576
- scenario: train
  seed: 10161
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 13.804304124966137
- scenario: train
  seed: 10162
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.657424462067118
- scenario: train
  seed: 10163
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.9882121275541085
- scenario: train
  seed: 10164
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 0.04544058333696009
- scenario: train
  seed: 10165
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 0.08676420850042606
- scenario: train
  seed: 10166
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 10.500113463626375
- scenario: train
  seed: 10167
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 3.071617776467569
- scenario: train
  seed: 10168
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.4777986387565996
- scenario: train
  seed: 10169
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.229080472645842
- scenario: train
  seed: 10170
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.200258838254577
- scenario: train
  seed: 10171
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 0.034906992943436875
- scenario: train
  seed: 10172
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.76145209959676
- scenario: train
  seed: 10173
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 3.5496359038751146
- scenario: train
  seed: 10174
  m_c: 10.0
  b_c: 1000.0
  total_cost: 7.394390356262905
- scenario: train
  seed: 10175
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 10.6249088298903
- scenario: train
  seed: 10176
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.177942649453922
- scenario: train
  seed: 10177
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.01480878702697863
- scenario: train
  seed: 10178
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.194535015346475
- scenario: train
  seed: 10179
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 13.359755296521161
- scenario: train
  seed: 10180
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 5.657447922698899
- scenario: train
  seed: 10181
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.017930295969826125
- scenario: train
  seed: 10182
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 12.043066405433455
- scenario: train
  seed: 10183
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.2106094889831926
- scenario: train
  seed: 10184
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.20517420345896778
- scenario: train
  seed: 10185
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 0.03353603158553613
- scenario: train
  seed: 10186
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.12279234134745942
- scenario: train
  seed: 10187
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 9.74222754952417
- scenario: train
  seed: 10188
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.34872475885594734
- scenario: train
  seed: 10189
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.517953092479877
- scenario: train
  seed: 10190
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 9.115548011159989
- scenario: train
  seed: 10191
  m_c: 10.0
  b_c: 1000.0
  total_cost: 3.600168839552298
- scenario: train
  seed: 10192
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 2.4364076173453366
- scenario: train
  seed: 10193
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 3.328243527210345
- scenario: train
  seed: 10194
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 1.4678551471292007
- scenario: train
  seed: 10195
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 0.07996407524003694
- scenario: train
  seed: 10196
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 0.13029642363323848
- scenario: train
  seed: 10197
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 1.0650558296705288
- scenario: train
  seed: 10198
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.02653333494780892
- scenario: train
  seed: 10199
  m_c: 3.1622776601683795
  b_c: 31622.776601683792
  total_cost: 0.9670114529100263
- scenario: train
  seed: 10200
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 0.09305736364961567
- scenario: train
  seed: 10201
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.8070352126968352
- scenario: train
  seed: 10202
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 5.9195668909602865
- scenario: train
  seed: 10203
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.10279725624767806
- scenario: train
  seed: 10204
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 2.8228829638328747
- scenario: train
  seed: 10205
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.845179325171547
- scenario: train
  seed: 10206
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 9.01384174460106
- scenario: train
  seed: 10207
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 13.398685719406568
- scenario: train
  seed: 10208
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 6.041728469123
- scenario: train
  seed: 10209
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  total_cost: 6.466324730187531
- scenario: train
  seed: 10210
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 13.891662336402906
- scenario: train
  seed: 10211
  m_c: 100.0
  b_c: 100000.0
  total_cost: 4.985295271936791
- scenario: train
  seed: 10212
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 10.721570622350644
- scenario: train
  seed: 10213
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 0.38590331157754126
- scenario: train
  seed: 10214
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.35061289642677584
- scenario: train
  seed: 10215
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.2652545388805622
- scenario: train
  seed: 10216
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.716989934881816
- scenario: train
  seed: 10217
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 0.4606557316055736
- scenario: train
  seed: 10218
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.5229445830640655
- scenario: train
  seed: 10219
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 2.5446621676431986
- scenario: train
  seed: 10220
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 5.334890085707853
- scenario: train
  seed: 10221
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 3.018683617866676
- scenario: train
  seed: 10222
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.387913525935627
- scenario: train
  seed: 10223
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.009929929000111894
- scenario: train
  seed: 10224
  m_c: 10.0
  b_c: 1000.0
  total_cost: 2.570281763549389
- scenario: train
  seed: 10225
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 12.601594568590524
- scenario: train
  seed: 10226
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.019315762428191226
- scenario: train
  seed: 10227
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.922351546763189
- scenario: train
  seed: 10228
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 13.215472369902933
- scenario: train
  seed: 10229
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 0.11119771866335786
- scenario: train
  seed: 10230
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 0.02157822903193799
- scenario: train
  seed: 10231
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.7995329456256013
- scenario: train
  seed: 10232
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 9.951262033222584
- scenario: train
  seed: 10233
  m_c: 1000.0
  b_c: 31622.776601683792
  total_cost: 1.1262859359212114
- scenario: train
  seed: 10234
  m_c: 3.1622776601683795
  b_c: 1000.0
  total_cost: 1.974112663494418
- scenario: train
  seed: 10235
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 4.895393802133673
- scenario: train
  seed: 10236
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 5.047471367016874
- scenario: train
  seed: 10237
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 10.765886806043147
- scenario: train
  seed: 10238
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.028349066421787465
- scenario: train
  seed: 10239
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 0.2732631020417562
- scenario: train
  seed: 10240
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.3409899247645781
- scenario: train
  seed: 10241
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 3.1127376463417513
- scenario: train
  seed: 10242
  m_c: 100000.0
  b_c: 10000000.0
  total_cost: 0.01483109299952234
- scenario: train
  seed: 10243
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 0.10310551636565511
- scenario: train
  seed: 10244
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 0.015905562174696117
- scenario: train
  seed: 10245
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 0.02519621001281978
- scenario: train
  seed: 10246
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 1.2982549810271402
- scenario: train
  seed: 10247
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 1.439399508107638
- scenario: train
  seed: 10248
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.3745571173008526
- scenario: train
  seed: 10249
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.019270272467914507
- scenario: train
  seed: 10250
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 1.3318768431657113
- scenario: train
  seed: 10251
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 3.587802619640613
- scenario: train
  seed: 10252
  m_c: 31622.776601683792
  b_c: 3162.2776601683795
  total_cost: 0.3152246020471354
- scenario: train
  seed: 10253
  m_c: 316.2277660168379
  b_c: 17782.794100389227
  total_cost: 0.31762895668512664
- scenario: train
  seed: 10254
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 5.310624686733444
- scenario: train
  seed: 10255
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.06729936622710644
- scenario: train
  seed: 10256
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 6.344191833110995
- scenario: train
  seed: 10257
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  total_cost: 9.636770635014265
- scenario: train
  seed: 10258
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 1.8632184315251428
- scenario: train
  seed: 10259
  m_c: 1.0
  b_c: 562.341325190349
  total_cost: 7.633335284616653
- scenario: train
  seed: 10260
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 15.075453603782481
- scenario: train
  seed: 10261
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 3.340350159869317
- scenario: train
  seed: 10262
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 0.3970419388642616
- scenario: train
  seed: 10263
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.008700857160115465
- scenario: train
  seed: 10264
  m_c: 10.0
  b_c: 1000.0
  total_cost: 10.060055512593602
- scenario: train
  seed: 10265
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 0.012630220855388417
- scenario: train
  seed: 10266
  m_c: 1.0
  b_c: 1778.2794100389228
  total_cost: 2.5511721286998283
- scenario: train
  seed: 10267
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.09469695555135821
- scenario: train
  seed: 10268
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 12.731746449908742
- scenario: train
  seed: 10269
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 11.840910927365915
- scenario: train
  seed: 10270
  m_c: 10000.0
  b_c: 3162277.660168379
  total_cost: 0.3591856962469615
- scenario: train
  seed: 10271
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 13.336941446698724
- scenario: train
  seed: 10272
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 1.2780380964919205
- scenario: train
  seed: 10273
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.268927564356408
- scenario: train
  seed: 10274
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 0.008182079320322692
- scenario: train
  seed: 10275
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.016055800474958193
- scenario: train
  seed: 10276
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 6.649988771655277
- scenario: train
  seed: 10277
  m_c: 10000.0
  b_c: 3162277.660168379
  total_cost: 0.9105072571519182
- scenario: train
  seed: 10278
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.03467901178981842
- scenario: train
  seed: 10279
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 0.5285667907536381
- scenario: train
  seed: 10280
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 7.830184248986072
- scenario: train
  seed: 10281
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 0.8907029083365797
- scenario: train
  seed: 10282
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.11557316028149935
- scenario: train
  seed: 10283
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.03704565508312075
- scenario: train
  seed: 10284
  m_c: 1000.0
  b_c: 3162277.660168379
  total_cost: 0.11118881443142485
- scenario: train
  seed: 10285
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 0.613534752016141
- scenario: train
  seed: 10286
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 1.9810583964573705
- scenario: train
  seed: 10287
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 2.9635513556414486
- scenario: train
  seed: 10288
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 0.028205838335008088
- scenario: train
  seed: 10289
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.013682303688641229
- scenario: train
  seed: 10290
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.09768576434640251
- scenario: train
  seed: 10291
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.317906982072575
- scenario: train
  seed: 10292
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.1325969372300706
- scenario: train
  seed: 10293
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 7.403408607750057
- scenario: train
  seed: 10294
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 8.817468446300687
- scenario: train
  seed: 10295
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 12.677135040258744
- scenario: train
  seed: 10296
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.04302178463332319
- scenario: train
  seed: 10297
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 3.678986617430708
- scenario: train
  seed: 10298
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.725695871997394
- scenario: train
  seed: 10299
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 1.5255645730458105
- scenario: train
  seed: 10300
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  total_cost: 6.178792680167577
- scenario: train
  seed: 10301
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.252641761232514
- scenario: train
  seed: 10302
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 9.955010331720093
- scenario: train
  seed: 10303
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.537924334909111
- scenario: train
  seed: 10304
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 3.103236657035222
- scenario: train
  seed: 10305
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 0.2623553195912467
- scenario: train
  seed: 10306
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 1.9501371648919212
- scenario: train
  seed: 10307
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.11791248506641953
- scenario: train
  seed: 10308
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 0.0348949737776556
- scenario: train
  seed: 10309
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.46089292179414
- scenario: train
  seed: 10310
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.515294079775325
- scenario: train
  seed: 10311
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.009385990667310192
- scenario: train
  seed: 10312
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.05411990882345958
- scenario: train
  seed: 10313
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.07899357832596947
- scenario: train
  seed: 10314
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 2.5317055964395476
- scenario: train
  seed: 10315
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.378361786290263
- scenario: train
  seed: 10316
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.454311367058873
- scenario: train
  seed: 10317
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.3051035724570794
- scenario: train
  seed: 10318
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 5.1368020905627585
- scenario: train
  seed: 10319
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 9.397270014480705
- scenario: train
  seed: 10320
  m_c: 1000.0
  b_c: 31622.776601683792
  total_cost: 1.8971276562092154
- scenario: train
  seed: 10321
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 11.682530282085889
- scenario: train
  seed: 10322
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 14.897783684879382
- scenario: train
  seed: 10323
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.0638802526889911
- scenario: train
  seed: 10324
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.05752955686553083
- scenario: train
  seed: 10325
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.03657766543810656
- scenario: train
  seed: 10326
  m_c: 10.0
  b_c: 1000.0
  total_cost: 7.970358166262549
- scenario: train
  seed: 10327
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 10.822696816764685
- scenario: train
  seed: 10328
  m_c: 10.0
  b_c: 1000.0
  total_cost: 7.468282539271512
- scenario: train
  seed: 10329
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 2.050502405826439
- scenario: train
  seed: 10330
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 8.5360381791519
- scenario: train
  seed: 10331
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 0.06645927322167502
- scenario: train
  seed: 10332
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 0.053986456501006024
- scenario: train
  seed: 10333
  m_c: 10000.0
  b_c: 1000000.0
  total_cost: 0.08113862086426832
- scenario: train
  seed: 10334
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 3.307694956482315
- scenario: train
  seed: 10335
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 14.741819850381596
- scenario: train
  seed: 10336
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.948298262492954
- scenario: train
  seed: 10337
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.4330076732739965
- scenario: train
  seed: 10338
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 0.47247580397355027
- scenario: train
  seed: 10339
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.0601659928576106
- scenario: train
  seed: 10340
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 15.434329153681595
- scenario: train
  seed: 10341
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 0.6781947374564209
- scenario: train
  seed: 10342
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.015157073810780792
- scenario: train
  seed: 10343
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.10787830169414
- scenario: train
  seed: 10344
  m_c: 10.0
  b_c: 1000.0
  total_cost: 3.5692513217804565
- scenario: train
  seed: 10345
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 6.000719441088182
- scenario: train
  seed: 10346
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 14.448895013790047
- scenario: train
  seed: 10347
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 12.496054641942177
- scenario: train
  seed: 10348
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 7.626431121867611
- scenario: train
  seed: 10349
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 0.25631146472337174
- scenario: train
  seed: 10350
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 11.665304428969277
- scenario: train
  seed: 10351
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.017178201811263685
- scenario: train
  seed: 10352
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.05825860812702557
- scenario: train
  seed: 10353
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 0.09751938930408573
- scenario: train
  seed: 10354
  m_c: 10.0
  b_c: 1000.0
  total_cost: 6.980693215879854
- scenario: train
  seed: 10355
  m_c: 10000.0
  b_c: 316227.7660168379
  total_cost: 4.29748630719631
- scenario: train
  seed: 10356
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 2.466824102268327
- scenario: train
  seed: 10357
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.436074534481255
- scenario: train
  seed: 10358
  m_c: 3.1622776601683795
  b_c: 1000.0
  total_cost: 5.647457305948293
- scenario: train
  seed: 10359
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 1.491066945246381
- scenario: train
  seed: 10360
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  total_cost: 1.1659030913762083
- scenario: train
  seed: 10361
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.908239241876279
- scenario: train
  seed: 10362
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.431299308151209
- scenario: train
  seed: 10363
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 2.551929280007694
- scenario: train
  seed: 10364
  m_c: 10000.0
  b_c: 17782794.100389227
  total_cost: 0.2591389057167033
- scenario: train
  seed: 10365
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.37795411797450534
- scenario: train
  seed: 10366
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.008288489021591605
- scenario: train
  seed: 10367
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  total_cost: 0.2863662314364773
- scenario: train
  seed: 10368
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  total_cost: 6.303615149982068
- scenario: train
  seed: 10369
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 7.59334814739212
- scenario: train
  seed: 10370
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 5.432415093068034
- scenario: train
  seed: 10371
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 1.4106242444278243
- scenario: train
  seed: 10372
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.821781004206146
- scenario: train
  seed: 10373
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 0.07149810281803282
- scenario: train
  seed: 10374
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 16.91137701303148
- scenario: train
  seed: 10375
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.03605313045469756
- scenario: train
  seed: 10376
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 0.031201597881309086
- scenario: train
  seed: 10377
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 3.9174827449087526
- scenario: train
  seed: 10378
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.11251722494128709
- scenario: train
  seed: 10379
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.03828389478541042
- scenario: train
  seed: 10380
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 4.0087827581801285
- scenario: train
  seed: 10381
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.92460620640856
- scenario: train
  seed: 10382
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 0.09105206797782922
- scenario: train
  seed: 10383
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 11.723893571773608
- scenario: train
  seed: 10384
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 2.5659601794085183
- scenario: train
  seed: 10385
  m_c: 1000.0
  b_c: 56234.13251903491
  total_cost: 0.3272980133887771
- scenario: train
  seed: 10386
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 0.19502464346008913
- scenario: train
  seed: 10387
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 2.399191221167001
- scenario: train
  seed: 10388
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.0747352168566013
- scenario: train
  seed: 10389
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.436238480140566
- scenario: train
  seed: 10390
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 1.97454266072855
- scenario: train
  seed: 10391
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 5.627286411732268
- scenario: train
  seed: 10392
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 6.178462920989594
- scenario: train
  seed: 10393
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 14.46173359918602
- scenario: train
  seed: 10394
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 6.541057925092503
- scenario: train
  seed: 10395
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.04832786936749977
- scenario: train
  seed: 10396
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 0.14647455861560021
- scenario: train
  seed: 10397
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.007355059476369049
- scenario: train
  seed: 10398
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.146360653166529
- scenario: train
  seed: 10399
  m_c: 10.0
  b_c: 1000.0
  total_cost: 3.844006647239778
- scenario: train
  seed: 10400
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 2.761233218715334
- scenario: train
  seed: 10401
  m_c: 31622.776601683792
  b_c: 10000000.0
  total_cost: 0.07319197829897041
- scenario: train
  seed: 10402
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.3855844477548403
- scenario: train
  seed: 10403
  m_c: 1000.0
  b_c: 3162277.660168379
  total_cost: 8.21275893522626
- scenario: train
  seed: 10404
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.1003622589739175
- scenario: train
  seed: 10405
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 0.05489382264040274
- scenario: train
  seed: 10406
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 4.877263281644003
- scenario: train
  seed: 10407
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 3.5287471719389085
- scenario: train
  seed: 10408
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 5.00793775162527
- scenario: train
  seed: 10409
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 3.556699795600568
- scenario: train
  seed: 10410
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.119341110671604
- scenario: train
  seed: 10411
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.1512532237813319
- scenario: train
  seed: 10412
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.015536668638428099
- scenario: train
  seed: 10413
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.031952132954892354
- scenario: train
  seed: 10414
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 1.9305295225020631
- scenario: train
  seed: 10415
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.05541120225574742
- scenario: train
  seed: 10416
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  total_cost: 11.928694915278212
- scenario: train
  seed: 10417
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.748802915922502
- scenario: train
  seed: 10418
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.036353466994617
- scenario: train
  seed: 10419
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 5.69212028204109
- scenario: train
  seed: 10420
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.021570094901488295
- scenario: train
  seed: 10421
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 0.03230928015163207
- scenario: train
  seed: 10422
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 2.742234780508021
- scenario: train
  seed: 10423
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.12029869592154288
- scenario: train
  seed: 10424
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.817388901892329
- scenario: train
  seed: 10425
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 3.472759796053514
- scenario: train
  seed: 10426
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 5.656341829566115
- scenario: train
  seed: 10427
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.2113930456819455
- scenario: train
  seed: 10428
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.0784457285481063
- scenario: train
  seed: 10429
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 3.830910453710907
- scenario: train
  seed: 10430
  m_c: 1.0
  b_c: 1778.2794100389228
  total_cost: 1.8806805394021802
- scenario: train
  seed: 10431
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 5.6410140852259865
- scenario: train
  seed: 10432
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 14.497136397694915
- scenario: train
  seed: 10433
  m_c: 1000.0
  b_c: 10000000.0
  total_cost: 4.475768268423902
- scenario: train
  seed: 10434
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 0.05483297165128421
- scenario: train
  seed: 10435
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.019677708325486425
- scenario: train
  seed: 10436
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 3.8456062415408456
- scenario: train
  seed: 10437
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 13.048449491852201
- scenario: train
  seed: 10438
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 10.67313605622907
- scenario: train
  seed: 10439
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 1.9798226476047152
- scenario: train
  seed: 10440
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 4.908565655247902
- scenario: train
  seed: 10441
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.041212558969366
- scenario: train
  seed: 10442
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 10.959600241961326
- scenario: train
  seed: 10443
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.716357509450841
- scenario: train
  seed: 10444
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  total_cost: 8.101280742821263
- scenario: train
  seed: 10445
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.07750658111518853
- scenario: train
  seed: 10446
  m_c: 10.0
  b_c: 1000.0
  total_cost: 9.983642381358115
- scenario: train
  seed: 10447
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 16.80727375274611
- scenario: train
  seed: 10448
  m_c: 1000.0
  b_c: 10000000.0
  total_cost: 10.733902447128058
- scenario: train
  seed: 10449
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.0813005125758064
- scenario: train
  seed: 10450
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 0.9185565536354858
- scenario: train
  seed: 10451
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 2.4316795028570612
- scenario: train
  seed: 10452
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 15.435867985824192
- scenario: train
  seed: 10453
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 0.9288922038216894
- scenario: train
  seed: 10454
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.680720844616157
- scenario: train
  seed: 10455
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 4.2068392535379
- scenario: train
  seed: 10456
  m_c: 100.0
  b_c: 100000.0
  total_cost: 1.0037204139035525
- scenario: train
  seed: 10457
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 0.7242941909960546
- scenario: train
  seed: 10458
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.019817246096634152
- scenario: train
  seed: 10459
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.4229952967386896
- scenario: train
  seed: 10460
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 1.3788031094649529
- scenario: train
  seed: 10461
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 1.573809642754123
- scenario: train
  seed: 10462
  m_c: 10.0
  b_c: 1000.0
  total_cost: 6.337874972639494
- scenario: train
  seed: 10463
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.020835563254242868
- scenario: train
  seed: 10464
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 4.720170698437209
- scenario: train
  seed: 10465
  m_c: 10.0
  b_c: 31622.776601683792
  total_cost: 0.10251048797120224
- scenario: train
  seed: 10466
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 1.5129397500283468
- scenario: train
  seed: 10467
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.16663625199285922
- scenario: train
  seed: 10468
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 2.345656537984258
- scenario: train
  seed: 10469
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.1757936502170825
- scenario: train
  seed: 10470
  m_c: 10.0
  b_c: 1000.0
  total_cost: 6.436607538918371
- scenario: train
  seed: 10471
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 9.629173096077823
- scenario: train
  seed: 10472
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.008731910079511714
- scenario: train
  seed: 10473
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.014727962975159454
- scenario: train
  seed: 10474
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 2.0898929280307725
- scenario: train
  seed: 10475
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 2.7304361106383968
- scenario: train
  seed: 10476
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 14.179708335838752
- scenario: train
  seed: 10477
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.011775031747862933
- scenario: train
  seed: 10478
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.026381391125497294
- scenario: train
  seed: 10479
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.8870390198066826
- scenario: train
  seed: 10480
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 0.14699200325409428
- scenario: train
  seed: 10481
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 3.058039694764272
- scenario: train
  seed: 10482
  m_c: 10.0
  b_c: 100000.0
  total_cost: 0.07083310763850859
- scenario: train
  seed: 10483
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.17599334065330835
- scenario: train
  seed: 10484
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.015961883440584242
- scenario: train
  seed: 10485
  m_c: 100.0
  b_c: 10000.0
  total_cost: 2.2321400001167833
- scenario: train
  seed: 10486
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.5606404820622587
- scenario: train
  seed: 10487
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 1.750798147393854
- scenario: train
  seed: 10488
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.047524135292030305
- scenario: train
  seed: 10489
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.08584812841326524
- scenario: train
  seed: 10490
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.10830086492190831
- scenario: train
  seed: 10491
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 13.536603352329454
- scenario: train
  seed: 10492
  m_c: 10.0
  b_c: 1000.0
  total_cost: 6.449757178489446
- scenario: train
  seed: 10493
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 0.2050527082792022
- scenario: train
  seed: 10494
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.408237910653754
- scenario: train
  seed: 10495
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 3.8159621890318625
- scenario: train
  seed: 10496
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.06112476909874039
- scenario: train
  seed: 10497
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 10.990497047867903
- scenario: train
  seed: 10498
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.3320763715637538
- scenario: train
  seed: 10499
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 7.448854314468599
front:
  points:
  - [1.0, 100.0]
  - [1.0, 177.82794100389228]
  - [1.0, 316.2277660168379]
  - [1.0, 562.341325190349]
  - [1.0, 1000.0]
  - [1.0, 1778.2794100389228]
  - [1.0, 3162.2776601683795]
  - [1.0, 5623.413251903491]
  - [1.0, 10000.0]
  - [1.0, 17782.794100389227]
  - [1.0, 31622.776601683792]
  - [1.0, 56234.13251903491]
  - [1.0, 100000.0]
  - [1.0, 177827.94100389228]
  - [1.0, 316227.7660168379]
  - [1.0, 562341.3251903491]
  - [1.0, 1000000.0]
  - [1.0, 1778279.410038923]
  - [1.0, 3162277.660168379]
  - [1.0, 5623413.251903491]
  - [1.0, 10000000.0]
  - [1.0, 17782794.100389227]
  - [1.0, 31622776.60168379]
  - [1.0, 56234132.51903491]
  - [1.0, 100000000.0]
  - [3.1622776601683795, 100.0]
  - [3.1622776601683795, 177.82794100389228]
  - [3.1622776601683795, 316.2277660168379]
  - [3.1622776601683795, 562.341325190349]
  - [3.1622776601683795, 1000.0]
  - [3.1622776601683795, 1778.2794100389228]
  - [3.1622776601683795, 3162.2776601683795]
  - [3.1622776601683795, 5623.413251903491]
  - [3.1622776601683795, 10000.0]
  - [3.1622776601683795, 17782.794100389227]
  - [3.1622776601683795, 31622.776601683792]
  - [3.1622776601683795, 56234.13251903491]
  - [3.1622776601683795, 100000.0]
  - [3.1622776601683795, 177827.94100389228]
  - [3.1622776601683795, 316227.7660168379]
  - [3.1622776601683795, 562341.3251903491]
  - [3.1622776601683795, 1000000.0]
  - [3.1622776601683795, 1778279.410038923]
  - [3.1622776601683795, 3162277.660168379]
  - [3.1622776601683795, 5623413.251903491]
  - [3.1622776601683795, 10000000.0]
  - [3.1622776601683795, 17782794.100389227]
  - [3.1622776601683795, 31622776.60168379]
  - [3.1622776601683795, 56234132.51903491]
  - [3.1622776601683795, 100000000.0]
  - [10.0, 100.0]
  - [10.0, 177.82794100389228]
  - [10.0, 316.2277660168379]
  - [10.0, 562.341325190349]
  - [10.0, 1000.0]
  - [10.0, 1778.2794100389228]
  - [10.0, 3162.2776601683795]
  - [10.0, 5623.413251903491]
  - [10.0, 10000.0]
  - [10.0, 17782.794100389227]
  - [10.0, 31622.776601683792]
  - [10.0, 56234.13251903491]
  - [10.0, 100000.0]
  - [10.0, 177827.94100389228]
  - [10.0, 316227.7660168379]
  - [10.0, 562341.3251903491]
  - [10.0, 1000000.0]
  - [10.0, 1778279.410038923]
  - [10.0, 3162277.660168379]
  - [10.0, 5623413.251903491]
  - [10.0, 10000000.0]
  - [10.0, 17782794.100389227]
  - [10.0, 31622776.60168379]
  - [10.0, 56234132.51903491]
  - [10.0, 100000000.0]
  - [31.622776601683793, 100.0]
  - [31.622776601683793, 177.82794100389228]
  - [31.622776601683793, 316.2277660168379]
  - [31.622776601683793, 562.341325190349]
  - [31.622776601683793, 1000.0]
  - [31.622776601683793, 1778.2794100389228]
  - [31.622776601683793, 3162.2776601683795]
  - [31.622776601683793, 5623.413251903491]
  - [31.622776601683793, 10000.0]
  - [31.622776601683793, 17782.794100389227]
  - [31.622776601683793, 31622.776601683792]
  - [31.622776601683793, 56234.13251903491]
  - [31.622776601683793, 100000.0]
  - [31.622776601683793, 177827.94100389228]
  - [31.622776601683793, 316227.7660168379]
  - [31.622776601683793, 562341.3251903491]
  - [31.622776601683793, 1000000.0]
  - [31.622776601683793, 1778279.410038923]
  - [31.622776601683793, 3162277.660168379]
  - [31.622776601683793, 5623413.251903491]
  - [31.622776601683793, 10000000.0]
  - [31.622776601683793, 17782794.100389227]
  - [31.622776601683793, 31622776.60168379]
  - [31.622776601683793, 56234132.51903491]
  - [31.622776601683793, 100000000.0]
  - [100.0, 100.0]
  - [100.0, 177.82794100389228]
  - [100.0, 316.2277660168379]
  - [100.0, 562.341325190349]
  - [100.0, 1000.0]
  - [100.0, 1778.2794100389228]
  - [100.0, 3162.2776601683795]
  - [100.0, 5623.413251903491]
  - [100.0, 10000.0]
  - [100.0, 17782.794100389227]
  - [100.0, 31622.776601683792]
  - [100.0, 56234.13251903491]
  - [100.0, 100000.0]
  - [100.0, 177827.94100389228]
  - [100.0, 316227.7660168379]
  - [100.0, 562341.3251903491]
  - [100.0, 1000000.0]
  - [100.0, 1778279.410038923]
  - [100.0, 3162277.660168379]
  - [100.0, 5623413.251903491]
  - [100.0, 10000000.0]
  - [100.0, 17782794.100389227]
  - [100.0, 31622776.60168379]
  - [100.0, 56234132.51903491]
  - [100.0, 100000000.0]
  - [316.2277660168379, 100.0]
  - [316.2277660168379, 177.82794100389228]
  - [316.2277660168379, 316.2277660168379]
  - [316.2277660168379, 562.341325190349]
  - [316.2277660168379, 1000.0]
  - [316.2277660168379, 1778.2794100389228]
  - [316.2277660168379, 3162.2776601683795]
  - [316.2277660168379, 5623.413251903491]
  - [316.2277660168379, 10000.0]
  - [316.2277660168379, 17782.794100389227]
  - [316.2277660168379, 31622.776601683792]
  - [316.2277660168379, 56234.13251903491]
  - [316.2277660168379, 100000.0]
  - [316.2277660168379, 177827.94100389228]
  - [316.2277660168379, 316227.7660168379]
  - [316.2277660168379, 562341.3251903491]
  - [316.2277660168379, 1000000.0]
  - [316.2277660168379, 1778279.410038923]
  - [316.2277660168379, 3162277.660168379]
  - [316.2277660168379, 5623413.251903491]
  - [316.2277660168379, 10000000.0]
  - [316.2277660168379, 17782794.100389227]
  - [316.2277660168379, 31622776.60168379]
  - [316.2277660168379, 56234132.51903491]
  - [316.2277660168379, 100000000.0]
  - [1000.0, 100.0]
  - [1000.0, 177.82794100389228]
  - [1000.0, 316.2277660168379]
  - [1000.0, 562.341325190349]
  - [1000.0, 1000.0]
  - [1000.0, 1778.2794100389228]
  - [1000.0, 3162.2776601683795]
  - [1000.0, 5623.413251903491]
  - [1000.0, 10000.0]
  - [1000.0, 17782.794100389227]
  - [1000.0, 31622.776601683792]
  - [1000.0, 56234.13251903491]
  - [1000.0, 100000.0]
  - [1000.0, 177827.94100389228]
  - [1000.0, 316227.7660168379]
  - [1000.0, 562341.3251903491]
  - [1000.0, 1000000.0]
  - [1000.0, 1778279.410038923]
  - [1000.0, 3162277.660168379]
  - [1000.0, 5623413.251903491]
  - [1000.0, 10000000.0]
  - [1000.0, 17782794.100389227]
  - [1000.0, 31622776.60168379]
  - [1000.0, 56234132.51903491]
  - [1000.0, 100000000.0]
  - [3162.2776601683795, 100.0]
  - [3162.2776601683795, 177.82794100389228]
  - [3162.2776601683795, 316.2277660168379]
  - [3162.2776601683795, 562.341325190349]
  - [3162.2776601683795, 1000.0]
  - [3162.2776601683795, 1778.2794100389228]
  - [3162.2776601683795, 3162.2776601683795]
  - [3162.2776601683795, 5623.413251903491]
  - [3162.2776601683795, 10000.0]
  - [3162.2776601683795, 17782.794100389227]
  - [3162.2776601683795, 31622.776601683792]
  - [3162.2776601683795, 56234.13251903491]
  - [3162.2776601683795, 100000.0]
  - [3162.2776601683795, 177827.94100389228]
  - [3162.2776601683795, 316227.7660168379]
  - [3162.2776601683795, 562341.3251903491]
  - [3162.2776601683795, 1000000.0]
  - [3162.2776601683795, 1778279.410038923]
  - [3162.2776601683795, 3162277.660168379]
  - [3162.2776601683795, 5623413.251903491]
  - [3162.2776601683795, 10000000.0]
  - [3162.2776601683795, 17782794.100389227]
  - [3162.2776601683795, 31622776.60168379]
  - [3162.2776601683795, 56234132.51903491]
  - [3162.2776601683795, 100000000.0]
  - [10000.0, 100.0]
  - [10000.0, 177.82794100389228]
  - [10000.0, 316.2277660168379]
  - [10000.0, 562.341325190349]
  - [10000.0, 1000.0]
  - [10000.0, 1778.2794100389228]
  - [10000.0, 3162.2776601683795]
  - [10000.0, 5623.413251903491]
  - [10000.0, 10000.0]
  - [10000.0, 17782.794100389227]
  - [10000.0, 31622.776601683792]
  - [10000.0, 56234.13251903491]
  - [10000.0, 100000.0]
  - [10000.0, 177827.94100389228]
  - [10000.0, 316227.7660168379]
  - [10000.0, 562341.3251903491]
  - [10000.0, 1000000.0]
  - [10000.0, 1778279.410038923]
  - [10000.0, 3162277.660168379]
  - [10000.0, 5623413.251903491]
  - [10000.0, 10000000.0]
  - [10000.0, 17782794.100389227]
  - [10000.0, 31622776.60168379]
  - [10000.0, 56234132.51903491]
  - [10000.0, 100000000.0]
  - [31622.776601683792, 100.0]
  - [31622.776601683792, 177.82794100389228]
  - [31622.776601683792, 316.2277660168379]
  - [31622.776601683792, 562.341325190349]
  - [31622.776601683792, 1000.0]
  - [31622.776601683792, 1778.2794100389228]
  - [31622.776601683792, 3162.2776601683795]
  - [31622.776601683792, 5623.413251903491]
  - [31622.776601683792, 10000.0]
  - [31622.776601683792, 17782.794100389227]
  - [31622.776601683792, 31622.776601683792]
  - [31622.776601683792, 56234.13251903491]
  - [31622.776601683792, 100000.0]
  - [31622.776601683792, 177827.94100389228]
  - [31622.776601683792, 316227.7660168379]
  - [31622.776601683792, 562341.3251903491]
  - [31622.776601683792, 1000000.0]
  - [31622.776601683792, 1778279.410038923]
  - [31622.776601683792, 3162277.660168379]
  - [31622.776601683792, 5623413.251903491]
  - [31622.776601683792, 10000000.0]
  - [31622.776601683792, 17782794.100389227]
  - [31622.776601683792, 31622776.60168379]
  - [31622.776601683792, 56234132.51903491]
  - [31622.776601683792, 100000000.0]
  - [100000.0, 100.0]
  - [100000.0, 177.82794100389228]
  - [100000.0, 316.2277660168379]
  - [100000.0, 562.341325190349]
  - [100000.0, 1000.0]
  - [100000.0, 1778.2794100389228]
  - [100000.0, 3162.2776601683795]
  - [100000.0, 5623.413251903491]
  - [100000.0, 10000.0]
  - [100000.0, 17782.794100389227]
  - [100000.0, 31622.776601683792]
  - [100000.0, 56234.13251903491]
  - [100000.0, 100000.0]
  - [100000.0, 177827.94100389228]
  - [100000.0, 316227.7660168379]
  - [100000.0, 562341.3251903491]
  - [100000.0, 1000000.0]
  - [100000.0, 1778279.410038923]
  - [100000.0, 3162277.660168379]
  - [100000.0, 5623413.251903491]
  - [100000.0, 10000000.0]
  - [100000.0, 17782794.100389227]
  - [100000.0, 31622776.60168379]
  - [100000.0, 56234132.51903491]
  - [100000.0, 100000000.0]
  scenarios:
    paper_fig7:
      episodes: 4
      velocity_rmse_mm_s: [694.1226905949757, 843.0495527917292, 965.6920418756554, 840.5785673189355, 141.98798545595486, 14.906501975960314, 4.157162540145272, 2.5163032618602497, 1.7267789902730735,
        1.2693065302932114, 1.0367000882826454, 0.9192962549304723, 0.8316788853627446, 0.747533418654704, 0.6615027796152078, 0.5814684389237091, 0.5185141035840145, 0.47687410223043486, 0.4553886079762143,
        0.4450722250222567, 0.44083421655507476, 0.439074077938972, 0.43844786899217786, 0.43784787536228653, 0.43791605824188556, 427.61517520530526, 433.30854153581646, 632.2923672001461, 733.5994120075264,
        523.3555785688054, 18.923704023570224, 3.246746029688389, 2.2712506236388394, 1.6893609681474966, 1.2679421464297582, 1.0366653271549235, 0.9192962543393369, 0.8316788853627443, 0.747533418654704,
        0.6615027796152078, 0.5814684389237091, 0.5185141035840145, 0.47687410223043486, 0.4553886079762143, 0.4450722250222567, 0.44083421655507476, 0.439074077938972, 0.43844786899217786, 0.43784787536228653,
        0.43791605824188556, 253.8245330306338, 245.5725845556099, 277.2149076256387, 284.24868011355517, 312.97248952821434, 1.9438916021127497, 1.6663497872989141, 1.6080851966178158, 1.4106284195317322,
        1.1884499459022597, 1.0271903427274611, 0.9189513174763662, 0.8316792317412216, 0.7475334185297892, 0.6615027796152086, 0.5814684389237091, 0.5185141035840145, 0.47687410223043486, 0.4553886079762143,
        0.4450722250222567, 0.44083421655507476, 0.439074077938972, 0.43844786899217786, 0.43784787536228653, 0.43791605824188556, 184.47584017825756, 182.51506740780258, 179.69778713328827, 202.2787253486811,
        220.23606039572314, 208.41232222324274, 1.4648852460212898, 1.1994296679056102, 1.1081420282235492, 1.0295367832182754, 0.9656406444753076, 0.9039463750064352, 0.8300738615686518, 0.7474973599437262,
        0.6615200082234359, 0.5814684388864197, 0.5185141035840143, 0.47687410223043486, 0.4553886079762143, 0.4450722250222567, 0.44083421655507476, 0.439074077938972, 0.43844786899217786, 0.43784787536228653,
        0.43791605824188556, 156.27721746459335, 155.7694860403767, 155.1294801252023, 154.72469301307325, 156.05203453125657, 192.00117735943485, 165.65645131471865, 1.4044038196331008, 1.0724202939210798,
        0.9758244627232339, 0.9237306617128604, 0.8778638210523594, 0.8188276016745892, 0.7446185706137456, 0.6612276206420749, 0.5813605716980079, 0.5185034232264409, 0.476874102217295, 0.4553886079762148,
        0.4450722250222567, 0.44083421655507476, 0.439074077938972, 0.43844786899217786, 0.43784787536228653, 0.43791605824188556, 137.8786068515829, 139.24955495863534, 140.64826008966565, 147.85613840838437,
        153.54074315044247, 169.05189174494822, 165.31923847655298, 147.368367393585, 24.588969366384493, 1.0793677541004245, 0.9554248536205241, 0.8829961586190425, 0.81473239821579, 0.7396816979209836,
        0.6585483818991624, 0.5807653175046871, 0.5182446603660207, 0.4769331688623781, 0.4553939105067038, 0.4450722250180822, 0.4408342165550735, 0.439074077938972, 0.43844786899217786, 0.43784787536228653,
        0.43791605824188556, 151.1309675516893, 149.70254014753732, 151.78567233454328, 149.15870035692353, 152.21165595752203, 147.74865435083422, 143.95421894270308, 138.1749854332657, 87.71499873791103,
        1.4024808978278003, 1.0497266280905426, 0.9190709880345749, 0.8297296111878867, 0.7438735242721002, 0.6580217528778725, 0.5797809190173949, 0.5177834659251361, 0.47678471850892346, 0.4553628146142942,
        0.4449456367594979, 0.4408342108951474, 0.4390740779376482, 0.4384478689921778, 0.43784787536228653, 0.43791605824188556, 61.966532838550236, 61.880899084302456, 61.77832035072208, 61.58953544932892,
        61.269274427495006, 60.807206705841494, 59.935634816008445, 58.393482894614436, 28.360770120872974, 1.1613940342053028, 1.039404974581177, 0.946907930481937, 0.8479092186252685, 0.7544957415705198,
        0.6633392190496841, 0.5813083265252574, 0.5173954829492905, 0.4765809677265344, 0.45499398424098103, 0.4448999230632072, 0.44076123936704414, 0.4390517221310804, 0.43844786722527257, 0.4378478753618755,
        0.43791605824188584, 1.4017287789469328, 1.3878740232483655, 1.3729238135029145, 1.3524957163353115, 1.3191125435150786, 1.2573127220557454, 1.191681223954392, 1.131720218601168, 1.0705340170457331,
        1.0172084018888992, 0.9690191172319838, 0.9073192368929397, 0.8367585886131613, 0.7550212300367022, 0.6671453738168265, 0.5849831222680064, 0.5193732673868857, 0.4774055948152451, 0.4550949407470975,
        0.44489020172099397, 0.4409183710897701, 0.43891598689845396, 0.4384518775927484, 0.4378663164410819, 0.4379375696552778, 1.3319486955277462, 1.327797074706971, 1.319990606201705, 1.3070569932186675,
        1.2878628680839683, 1.2596470987208652, 1.2147499348623942, 1.1538793641806964, 1.085451564191217, 1.0140321188960812, 0.9473061106511071, 0.8852312009139908, 0.8209330851653075, 0.7466726596393883,
        0.664135152618814, 0.5848406037847111, 0.5207801583576128, 0.4787887715416618, 0.4559183174364958, 0.44507620199291226, 0.44090122368106094, 0.4389152506852611, 0.4384111598284157, 0.4379757859543373,
        0.4378920833820107, 1.213779415826626, 1.2128126474176328, 1.2109770077696158, 1.2076843276298597, 1.2020223162328252, 1.1923912650883952, 1.1757698044188112, 1.1486798754293228, 1.1069799904182167,
        1.0441953508732928, 0.9720621483494385, 0.8950911159344026, 0.8183807177963422, 0.740479299513522, 0.6596512115230718, 0.5821946370578982, 0.5198271316018879, 0.47866796726816974, 0.4560770941719642,
        0.445830196747772, 0.44115700126588264, 0.4389269192368135, 0.43861187379580735, 0.43791111957671036, 0.4379224225642493]
      force_violation_rms_kN: [6.434207285101132, 9.032340749447535, 11.495340413183225, 10.377425731378406, 1.5339314362656111, 0.19470711127287404, 0.16234930396635533, 0.1541108128998602, 0.1458387201799957,
        0.13712473680315995, 0.13127625082823072, 0.1283724682352558, 0.1263799969750963, 0.12729253279660108, 0.13225645591471574, 0.14090586305728203, 0.15643368363936228, 0.18013978029320937, 0.20396082563033507,
        0.22260945951876895, 0.23530143028623418, 0.24326797611330556, 0.2480329834664391, 0.25081566462062554, 0.25240940104372067, 4.185081326268859, 4.099611422243997, 6.144656906357362, 7.582383970751569,
        5.558938538758908, 0.24072555171768822, 0.15500079642263898, 0.1510885723733737, 0.14507172785301922, 0.1370625636381519, 0.13127891121682506, 0.12837246821574497, 0.12637999697509658, 0.12729253279660108,
        0.13225645591471574, 0.14090586305728203, 0.15643368363936228, 0.18013978029320937, 0.20396082563033507, 0.22260945951876895, 0.23530143028623418, 0.24326797611330556, 0.2480329834664391, 0.25081566462062554,
        0.25240940104372067, 2.795827632622647, 2.6999335227275623, 3.23555292278529, 3.2645288026793646, 3.7919598079586256, 0.1476754319713382, 0.1421569174868184, 0.14093126854923088, 0.138489714812022,
        0.1344118669235554, 0.13107207963310838, 0.12835512735558197, 0.12638227071500088, 0.12729253279136088, 0.13225645591471522, 0.14090586305728203, 0.15643368363936228, 0.18013978029320937, 0.20396082563033507,
        0.22260945951876895, 0.23530143028623418, 0.24326797611330556, 0.2480329834664391, 0.25081566462062554, 0.25240940104372067, 2.2549759536239224, 2.3255929983880237, 2.4575808273439836, 3.132153902680278,
        3.5987812181353656, 3.3595328840500684, 0.13764249281642826, 0.13259644414375674, 0.13185812608931213, 0.13114083027023363, 0.1298768847163409, 0.1279680817622426, 0.1263257482497395, 0.12728927067231527,
        0.13225476398856376, 0.14090586305641228, 0.15643368363936172, 0.18013978029320937, 0.20396082563033507, 0.22260945951876895, 0.23530143028623418, 0.24326797611330556, 0.2480329834664391, 0.25081566462062554,
        0.25240940104372067, 2.6246787834339633, 2.5536456454085865, 2.682887143486171, 2.8874454706086716, 3.3558082040323223, 5.222115092875811, 4.212490773105303, 0.14210664212827864, 0.13246435217156444,
        0.13050755806260195, 0.12890197395437675, 0.12727538168709346, 0.1260221943968161, 0.12721841498787112, 0.13224432939944453, 0.14090450375840968, 0.15643367421465837, 0.1801397802938045, 0.2039608256303349,
        0.22260945951876895, 0.23530143028623418, 0.24326797611330556, 0.2480329834664391, 0.25081566462062554, 0.25240940104372067, 4.241191197763353, 4.3833411609447115, 4.60626655216554, 5.592818919373081,
        6.3094743718638435, 7.846333913609755, 7.233137626454176, 6.418208308395223, 1.0174397461283, 0.13375311816259117, 0.12930300120667276, 0.12714085071181058, 0.1258496100861063, 0.12709701954038846,
        0.1321975620121034, 0.14089577128104608, 0.15643057960588044, 0.18014124410859964, 0.2039607861882285, 0.22260945951915573, 0.23530143028623401, 0.24326797611330556, 0.2480329834664391, 0.25081566462062554,
        0.25240940104372067, 10.283341374526998, 10.164668602624227, 10.397779993809376, 10.124058545943598, 10.502337841112077, 10.130691088316613, 9.85955227696269, 9.491744394709055, 6.1137900188441945,
        0.15514479681399773, 0.13191018342255417, 0.12787330428398208, 0.12609599804521054, 0.12710079995346862, 0.13216733276671078, 0.140875867155992, 0.1564265072545487, 0.18013990857571463, 0.2039619755387612,
        0.22260858050054616, 0.23530143087329386, 0.24326797611345474, 0.24803298346643982, 0.25081566462062554, 0.25240940104372067, 6.077003479478821, 6.067702409513943, 6.059050238984916, 6.04048711137314,
        6.016270471017052, 5.968257724808536, 5.889769339943383, 5.771884471011221, 2.8727390460832973, 0.14185265337670902, 0.1349893389576412, 0.1293385420025971, 0.126924965419231, 0.1273004678445845,
        0.1322028671416814, 0.1408823340196251, 0.15643046077322012, 0.1801464741402787, 0.2039619346662054, 0.22260840205548912, 0.23530117682578994, 0.24326857394707385, 0.24803298367165838, 0.25081566462067195,
        0.25240940104372084, 0.19203777917731793, 0.18949927835100083, 0.18230020205744632, 0.18493946944642997, 0.1817683886375389, 0.17206156633150807, 0.16907792082527007, 0.15770996457969277, 0.1433972880886128,
        0.13345908980210447, 0.1293964079367838, 0.1271387980912076, 0.12620991012725513, 0.12728679752068145, 0.13226074348553468, 0.14092476694487838, 0.1564768633364913, 0.18018008234403576, 0.2039850025815619,
        0.22261745736915675, 0.23530420659044468, 0.2432695006229366, 0.24803343676276438, 0.2508151077184063, 0.2524092622181844, 0.2009988719165267, 0.20042653307262578, 0.19924675600286654, 0.19732266549954125,
        0.19645770303880483, 0.1928724496332859, 0.18696140275680348, 0.17222075394605532, 0.16048962688072477, 0.15186622638169073, 0.13405666049658557, 0.12501658280454112, 0.12413925866570126, 0.12654928191756973,
        0.1321699014186127, 0.14102207840275707, 0.15662851509440168, 0.1803031346083031, 0.20404808978658212, 0.2226450215397462, 0.23531591237893457, 0.24327380931212214, 0.24803499342457155, 0.25081724686550094,
        0.25240913075018157, 0.2201021411265485, 0.21989808280643233, 0.2195558423749851, 0.2189208766593661, 0.21783846248026717, 0.2159405696290101, 0.21264555571987084, 0.20682754941990245, 0.1972102290108203,
        0.17993348994906566, 0.1654770526234109, 0.14786891431567628, 0.13310203859463374, 0.128883279711025, 0.13296424650357164, 0.14165055397594625, 0.15730666498478818, 0.18077313106812049, 0.2042787628218606,
        0.22274176535848428, 0.2353520627854848, 0.2432872776574978, 0.24803968853876768, 0.25081512947146484, 0.25240879626447815]
      total_cost: [32.12836732303205, 34.995691802170484, 36.899145572233465, 35.112203040580205, 3.963394147784075, 0.9478587175492578, 0.557726396717109, 0.36975528557476683, 0.24524556476939086, 0.16735976266499666,
        0.12915254109278287, 0.10822564323657194, 0.09083241688069159, 0.07535850765236604, 0.06210106552270973, 0.052278907063897026, 0.047488105412936785, 0.04831053461622625, 0.0524188842692204, 0.05690196505760195,
        0.06050792094624162, 0.06296771977171171, 0.06452371917909029, 0.06542242137273835, 0.06598491615766783, 28.985427435332877, 28.759357171589226, 31.302486426653147, 33.070967066637664, 20.737664164060213,
        1.075546893810597, 0.49250827924753315, 0.35468671286228737, 0.24278121621522059, 0.16726854628471224, 0.12914112983907827, 0.10822384314968092, 0.09083061688078699, 0.07535670765246141, 0.0620992655228051,
        0.052277107063992384, 0.04748630541303216, 0.04830873461632161, 0.052417084269315774, 0.056900165057697315, 0.06050612094633699, 0.06296591977180709, 0.06452191917918565, 0.0654206213728337, 0.06598311615776319,
        28.41649390928161, 28.320433322100488, 27.817189001757647, 27.814693211082474, 24.17652557166285, 0.3329050507753081, 0.300014642867659, 0.276096819045826, 0.21458391051253994, 0.1587631923541985,
        0.12809922976346844, 0.10817198659796917, 0.09083102196912679, 0.07535530763212973, 0.06209786552285293, 0.052275707064040076, 0.047484905413079835, 0.048307334616369296, 0.05241568426936346, 0.056898765057745,
        0.06050472094638467, 0.06296451977185477, 0.06452051917923333, 0.06541922137288139, 0.06598171615781089, 28.81122930441412, 28.940025852884865, 29.244801366376695, 28.700967381147517, 28.451639411618487,
        27.40720754000172, 0.21922260405351357, 0.17306340266663103, 0.15379465815316593, 0.13464792980879442, 0.11966636740571156, 0.10591051163111889, 0.09057911317073851, 0.07534971328037629, 0.0620994123150154,
        0.052274707059081646, 0.047483905412960464, 0.04830633461625009, 0.05241468426924425, 0.05689776505762579, 0.06050372094626546, 0.06296351977173556, 0.06451951917911412, 0.06541822137276218, 0.06598071615769167,
        28.3902109901846, 28.290139464438596, 28.51567521700194, 28.902055597572023, 29.8811691383298, 30.69416237097929, 28.758110254544867, 0.21675088526032232, 0.14388016590664354, 0.12356324196257892,
        0.1118797063445423, 0.10140497787462743, 0.08873251684012395, 0.074911776126615, 0.06206089240886378, 0.0522587599972006, 0.047482098792732685, 0.04830573461501471, 0.05241408426922628, 0.05689716505760792,
        0.060503120946247574, 0.06296291977171767, 0.06451891917909625, 0.06541762137274429, 0.06598011615767378, 29.815236607164188, 30.019952140542557, 30.326984847878283, 30.87044560317444, 31.37739941151613,
        32.16840604417265, 31.50927963400569, 30.19065303831418, 2.9927160856146426, 0.14543399565302179, 0.11792959142088975, 0.10227647626663007, 0.0880314629275386, 0.07414716108702243, 0.06169446192861767,
        0.05219362442224783, 0.04745451938214704, 0.048312404114553925, 0.05241445955706256, 0.05689696505731176, 0.06050292094624138, 0.06296271977171172, 0.06451871917909029, 0.06541742137273834, 0.06597991615766782,
        32.164300769598825, 31.954450858035482, 32.266112019198914, 31.932674437703756, 32.14494586698943, 31.511750431005666, 31.046861557460346, 30.39879797470392, 18.944656381112235, 0.23280734203668044,
        0.13854447664940375, 0.1092362564151399, 0.09071242893819394, 0.07482474964876468, 0.061633222130322754, 0.05208138430050514, 0.04740813186606662, 0.04829705370310749, 0.052412679561318204, 0.05688482531615617,
        0.06050312058842818, 0.06296291977163923, 0.06451891917909638, 0.06541762137274429, 0.06598011615767378, 15.414631867480145, 15.394207108790566, 15.378113123693392, 15.340099514223986, 15.291875198398552,
        15.20878052821362, 15.069590927715769, 14.805457935473935, 7.219640778267206, 0.17027373888120229, 0.13847029163731533, 0.11571233603175497, 0.09429781755591073, 0.07660202857232534, 0.06240395825629743,
        0.05228074559116205, 0.047372070133098895, 0.04828652312409145, 0.05238072899607995, 0.056881072139574974, 0.06049665144948479, 0.06296161051583482, 0.06451951907884647, 0.06541822137273855, 0.06598071615769177,
        0.2693956614104626, 0.2647567527080274, 0.2586987085351497, 0.2531188261473669, 0.24141706977452412, 0.22103285208880022, 0.20072565565216458, 0.18033288889488958, 0.15626532452964334, 0.13703472950695184,
        0.12298321294820123, 0.10786423177759874, 0.09229951369159081, 0.07673962680911445, 0.06296601870477676, 0.05274569027407645, 0.047598101464317644, 0.04837780441651059, 0.05239723212771899, 0.05688460496885169,
        0.060512895758948373, 0.06294999279115139, 0.06452131257490604, 0.06542155818444745, 0.06598375308989847, 0.2502454915372746, 0.2488191909967774, 0.24607077889810774, 0.24156941546131697, 0.23527385802120998,
        0.22602261411135452, 0.21148729623466042, 0.1913522669486918, 0.16971503185766812, 0.1465876126321771, 0.12211053657057502, 0.10346098117137972, 0.08902168119139567, 0.07520136395989933, 0.06247269533094035,
        0.05270832627012925, 0.04775960431660851, 0.048529510181989394, 0.05248430337429355, 0.056906548543457336, 0.0605141518416317, 0.06295315613319533, 0.06452078667488974, 0.06543326792251893, 0.06598047774488576,
        0.21556444449298326, 0.21523048127228916, 0.21461446707357312, 0.21350270898368148, 0.21160561082777382, 0.20837836255866166, 0.2028474796186899, 0.19389771169420053, 0.1804252068886244, 0.15941154219943798,
        0.13726683962249295, 0.11309233760657998, 0.09146181590062914, 0.07467574769995947, 0.06175137918876649, 0.0523094020015431, 0.04766624962302067, 0.04854394522258143, 0.05251709463725558, 0.0569916837887852,
        0.060544587779136474, 0.06295602803186012, 0.06454198624478986, 0.06542982493329161, 0.06598512886681537]
    paper_fig11:
      episodes: 4
      velocity_rmse_mm_s: [195.69257249434173, 11.117236386364368, 10.317196398799883, 8.141352127729501, 6.674345494947963, 5.767472287399375, 5.010486690165469, 3.9340275136298133, 3.2358234375812422,
        3.088265430692712, 3.046374418194466, 3.013441970498185, 2.9631864830685206, 2.8788283215614685, 2.7414255342292515, 2.5304284215727924, 2.232882120264706, 1.8592053771026271, 1.4526753216721406,
        1.078503560942775, 0.7921632850357427, 0.6137256009231751, 0.5244900997106454, 0.48778131365351357, 0.475010246197934, 529.6357143558347, 586.617877088345, 7.74667523166575, 7.088133591357105, 5.799206593283679,
        5.335882101575068, 4.907796215531273, 3.9373121801015163, 3.2353777537796473, 3.088247836074075, 3.0463729384603138, 3.0134419704705273, 2.9631864830685233, 2.8788283215614685, 2.7414255342292515,
        2.5304284215727924, 2.232882120264706, 1.8592053771026271, 1.4526753216721406, 1.078503560942775, 0.7921632850357427, 0.6137256009231751, 0.5244900997106454, 0.48778131365351357, 0.475010246197934,
        204.14894718795102, 203.87748135691376, 198.143368167177, 6.110453570057694, 5.273288791348106, 4.417465243447541, 4.223547520421859, 3.799433405084175, 3.2219278660425745, 3.0864971038822957, 3.046244182492127,
        3.013422460276633, 2.963187531785133, 2.878828321554137, 2.7414255342292497, 2.5304284215727924, 2.232882120264706, 1.8592053771026271, 1.4526753216721406, 1.078503560942775, 0.7921632850357427,
        0.6137256009231751, 0.5244900997106454, 0.48778131365351357, 0.475010246197934, 255.14225757471047, 259.0631295428593, 264.7712286010428, 183.81889150219615, 5.173922089794388, 4.450116332958414,
        3.5748381011677948, 3.3618454415861465, 3.1552924604706103, 3.0761652023410058, 3.044853893039299, 3.013292814224812, 2.963208190114027, 2.878816233207759, 2.741429363336241, 2.53042842157, 2.2328821202647036,
        1.8592053771026271, 1.4526753216721406, 1.078503560942775, 0.7921632850357427, 0.6137256009231751, 0.5244900997106454, 0.48778131365351357, 0.475010246197934, 198.21093440035187, 198.61396347539386,
        195.8445003957312, 185.08876391233798, 185.40003881008755, 4.824425418262934, 4.203842384557573, 3.3136988205309192, 3.106923898602033, 3.0658701473298353, 3.043005322166071, 3.0130922679657024,
        2.9632236448398612, 2.878889145531093, 2.741441574552471, 2.530417404795383, 2.2328802070137312, 1.8592053770991397, 1.4526753216721429, 1.078503560942775, 0.7921632850357427, 0.6137256009231751,
        0.5244900997106454, 0.48778131365351357, 0.475010246197934, 165.48164991882086, 165.07704875589488, 165.06200698976818, 165.3750866691827, 165.88431727635225, 166.07531478904485, 55.63213992586822,
        4.177291379766989, 3.65449436134695, 3.1270730100264026, 3.0539760667033065, 3.0164629401237066, 2.9642884611602023, 2.8791986902428994, 2.741596312336686, 2.5304522178912467, 2.2328944643039668,
        1.8592130198478962, 1.4526861913879359, 1.0785035609372535, 0.7921632850357431, 0.6137256009231751, 0.5244900997106454, 0.48778131365351357, 0.475010246197934, 151.9420857548363, 151.8442876327086,
        151.71332935669147, 151.4581193640561, 151.17622061222826, 150.63450001475934, 149.51344970920042, 62.590701383210515, 4.060305779253382, 3.6754810144609142, 3.245489984338212, 3.0307528890030713,
        2.9694041424492927, 2.8812625803811387, 2.742422374741719, 2.53079418531534, 2.2329805195629904, 1.8591880089261938, 1.452710980629173, 1.0785171876382798, 0.7921570438778984, 0.6137256009201816,
        0.524490099710645, 0.48778131365351357, 0.475010246197934, 125.0959463799111, 124.93338186099133, 124.55661945680818, 125.4082623875408, 125.67055098069696, 126.55335172040645, 127.17558714342417,
        122.2508055655526, 39.03985794218875, 3.80447119482388, 3.495015759239556, 3.1235600182003456, 2.9829081129486488, 2.887015716747843, 2.7451857687244434, 2.532054431373866, 2.2334886503677294, 1.8593348991184988,
        1.4528099417323774, 1.0785769234276799, 0.7921256411657676, 0.6137345097135519, 0.5244895277372437, 0.4877813136528385, 0.4750102461979332, 77.03572975154785, 76.90655618728096, 76.67859597104328,
        76.28828906518726, 75.64594961604263, 74.63292383087179, 72.57297249587543, 67.86283546206076, 43.490847650420946, 3.6290371746610344, 3.4325995301006382, 3.2155580056544033, 3.020820821406505,
        2.9014352639975156, 2.7524535987754133, 2.5357530980725445, 2.2353100119889464, 1.8601373594402304, 1.453060895839495, 1.0786426315313322, 0.7921378070918706, 0.6136654400024165, 0.5245311180738251,
        0.487804543270561, 0.47506128957801325, 4.186167432709272, 4.1685352174801436, 4.149129917940097, 4.121878807519399, 4.08397138302848, 4.029017653499877, 4.028021579309813, 3.853730203213762, 3.745340381611741,
        3.5491585776778467, 3.4129008104553638, 3.2456302206234615, 3.0882004713900266, 2.9402231147695455, 2.7719663323027883, 2.5455911596882688, 2.240073554753436, 1.8621564464885039, 1.4538281774822632,
        1.078924395549777, 0.7922433503101334, 0.6137463912797934, 0.5245764236721495, 0.48776413521159256, 0.47508891223612426, 3.801913488823037, 3.799063728066259, 3.7946822202314467, 3.7867809305173785,
        3.7731600060984247, 3.749899773651426, 3.7105551335598, 3.6488451884994, 3.5715822701149134, 3.5312567640404007, 3.4682975858708787, 3.380632980753047, 3.1706433948414805, 3.006390118772904, 2.8185175803539653,
        2.570280263271974, 2.2523603173425952, 1.8678550828462956, 1.456207275346605, 1.0796979795719326, 0.7925279282363105, 0.6138304175295008, 0.5245647214701128, 0.4879395004166004, 0.47493014841250997]
      force_violation_rms_kN: [1.925691707930265, 0.046045075672422525, 0.06448300600015834, 0.09131730563522006, 0.10670268978289299, 0.11516934144382256, 0.12050587370624391, 0.125201587036756, 0.13134991320026915,
        0.14252878017885526, 0.16247745451257095, 0.19750520165084512, 0.27654443435823733, 0.4879170416438281, 0.8373601284980845, 1.3824000211746559, 2.168795362063348, 3.1881012630286634, 4.343184956027734,
        5.46857593428075, 6.412475969865425, 7.107926486547578, 7.57223822836734, 7.862009355304313, 8.035270635500726, 6.240760467704267, 6.282100383508935, 0.04687585263285864, 0.06552144278971421, 0.09815978765410821,
        0.11258891237671423, 0.11989914813336801, 0.1251848249910766, 0.1313499992804697, 0.14252861184391707, 0.1624774548653816, 0.1975052016513393, 0.2765444343582375, 0.4879170416438281, 0.8373601284980845,
        1.3824000211746559, 2.168795362063348, 3.1881012630286634, 4.343184956027734, 5.46857593428075, 6.412475969865425, 7.107926486547578, 7.57223822836734, 7.862009355304313, 8.035270635500726, 3.0642852234397453,
        2.994710488594958, 2.799220743709645, 0.04921886290914157, 0.06507739303455691, 0.10497635725228668, 0.11817991128314329, 0.12500762224303336, 0.13135329185256614, 0.14252957236371583, 0.1624778250493083,
        0.1975038439012487, 0.276544438155898, 0.4879170416455977, 0.8373601284980847, 1.3824000211746559, 2.168795362063348, 3.1881012630286634, 4.343184956027734, 5.46857593428075, 6.412475969865425,
        7.107926486547578, 7.57223822836734, 7.862009355304313, 8.035270635500726, 5.468055214569242, 5.443159872266704, 5.3784821111393155, 3.199217279361648, 0.050107197805110054, 0.06715045328302663,
        0.1123757901874229, 0.12421310799589086, 0.1313340642169677, 0.1425335899515329, 0.16248238648059005, 0.19751784144981052, 0.2765507829183485, 0.4879173718382036, 0.8373601355599081, 1.382400021179531,
        2.1687953620633484, 3.1881012630286634, 4.343184956027734, 5.46857593428075, 6.412475969865425, 7.107926486547578, 7.57223822836734, 7.862009355304313, 8.035270635500726, 7.826745939659507, 7.766691675977528,
        7.431330866148483, 5.983218958699962, 5.767625968868188, 0.0577072609535672, 0.07123006907225675, 0.11585436637036303, 0.13123321982851227, 0.1425709436078735, 0.16250857996608944, 0.19760137483687962,
        0.27662864911818974, 0.4879351904790473, 0.8373644570676706, 1.3824006999662108, 2.168795362827814, 3.1881012630410033, 4.343184956027731, 5.46857593428075, 6.412475969865425, 7.107926486547578,
        7.57223822836734, 7.862009355304313, 8.035270635500726, 9.05137339467513, 8.98955072372787, 8.92615168738293, 8.854603479198135, 8.75422897486498, 8.608439612695236, 2.8401763541275136, 0.0785247307158414,
        0.1049860711896754, 0.14280259904030085, 0.16272364153512237, 0.19806133081714333, 0.27697916422610624, 0.4880287759940664, 0.8374243496407374, 1.3824329225800274, 2.1688073311882574, 3.1881025117972928,
        4.34318485512076, 5.468575934299551, 6.412475969865429, 7.107926486547578, 7.57223822836734, 7.862009355304313, 8.035270635500726, 10.969398497072007, 10.935193052620214, 10.908747177224626, 10.820440003100554,
        10.709215264863214, 10.555034313842967, 10.334224105711773, 4.239935347464446, 0.09714896748558377, 0.12560790676673075, 0.16699220703453876, 0.20130780212672394, 0.27846495896114054, 0.48836990920727996,
        0.8376656488923435, 1.3826153814012185, 2.1689246250109067, 3.188159392640665, 4.343199010058363, 5.468578750800825, 6.4124751299723854, 7.107926486559797, 7.57223822836734, 7.862009355304313, 8.035270635500726,
        12.260690184102714, 12.22049462750833, 12.156173713069522, 12.275636614547206, 12.280034556965996, 12.350077875778144, 12.350874185894936, 11.728962802401448, 3.6436455271384274, 0.15279138993243924,
        0.17746289982533742, 0.22037067422049775, 0.28530653225077196, 0.489730105848637, 0.8385098232152424, 1.3832532422243744, 2.16938755157448, 3.1884663530322963, 4.343362705108059, 5.468634906204674,
        6.412487839543693, 7.107927549895468, 7.572238247829716, 7.862009355309336, 8.035270635500726, 11.024594052482922, 11.017521053992802, 11.004191340702953, 10.979527333616414, 10.932734812047805,
        10.841624194217147, 10.627474324807933, 10.186525608092863, 6.745580083104037, 0.21359427477836818, 0.2128221659308575, 0.2575396000087108, 0.3118367882102997, 0.4959285139399635, 0.8417381350375106,
        1.3854620448348283, 2.170959365916792, 3.1895274852543007, 4.344003915967411, 5.468962997443812, 6.412617887757407, 7.107961108772819, 7.572243292742075, 7.86201112200844, 8.03527064987187, 0.4891558515569058,
        0.48527091882899476, 0.4798353482897088, 0.47299466989043026, 0.45992218038170046, 0.4386119040097216, 0.41197237598458447, 0.36572739725362935, 0.3465517650723761, 0.3119089606324395, 0.2950675257011869,
        0.32519711226064707, 0.38041534404454747, 0.5282598310975734, 0.8555954269146846, 1.3938285831893447, 2.1764294718833987, 3.193059869968284, 4.346117799254319, 5.470079576974616, 6.4131251115803956,
        7.10816185240945, 7.572302703606895, 7.862024471705582, 8.035274202123654, 0.6180161426352944, 0.6171304539200482, 0.6157056284822494, 0.6131541035650484, 0.6086946278732288, 0.6009603157148342,
        0.5876531039145899, 0.5663733120184083, 0.5452244137676874, 0.5463480995890088, 0.5166402529250794, 0.5299310378179226, 0.5612531207718742, 0.6591984956268594, 0.9182337151103666, 1.4278808966561156,
        2.197167013852086, 3.2054925708498363, 4.353175246190216, 5.473728350407303, 6.414791280949315, 7.108831831853475, 7.5725482890929365, 7.862107967127343, 8.035295140595734]
      total_cost: [7.3055059737810515, 1.539317188802645, 1.742339678179184, 2.1457225881469935, 2.4287228095388658, 2.564610882505536, 2.517498148736264, 2.1148308943089673, 1.87378002533518, 1.8403379470488421,
        1.82538682478611, 1.8059262886625422, 1.7768866675557842, 1.7471241280347114, 1.756717982291748, 1.9020117040381, 2.3206935915326143, 3.042323946839879, 3.86804830622229, 4.568196369193371, 5.071800297877474,
        5.407003863080228, 5.619443373755708, 5.74885229027071, 5.825466122142707, 20.84431071761078, 20.3173387006763, 1.5973321899045876, 1.4468612232392615, 1.8858082117496469, 2.3184320000265513, 2.4587449690917085,
        2.115749535172497, 1.8736498480126675, 1.8403360306884957, 1.8253822978287633, 1.805923888660996, 1.7768842675559129, 1.7471217280348386, 1.756715582291875, 1.902009304038227, 2.3206911915327417,
        3.0423215468400056, 3.868045906222418, 4.5681939691935, 5.071797897877602, 5.407001463080356, 5.619440973755834, 5.7488498902708365, 5.825463722142834, 17.740823253708545, 17.644053417400933, 16.89905236247275,
        1.9219114183654706, 1.6502803427723587, 1.769152222180636, 2.0602153333974513, 2.0486696084509517, 1.8703926427031203, 1.8400714680527623, 1.8253659262538882, 1.805903759524936, 1.7768841255594563,
        1.7471198613690102, 1.756713715625272, 1.902007437371624, 2.320689324866138, 3.042319680173403, 3.868044039555815, 4.568192102526896, 5.071796031210998, 5.406999596413752, 5.619439107089232, 5.748848023604235,
        5.825461855476231, 19.68770966414218, 19.650048542584543, 19.561790220742786, 17.371608828097127, 2.077882313239011, 1.936213445809492, 1.8324585100057533, 1.8806139220885307, 1.855911153677017,
        1.8386801814190872, 1.8253408633311368, 1.8059302341294667, 1.7769286102456323, 1.7471005718503612, 1.7567169992234766, 1.9020061040411427, 2.320687991532647, 3.0423183468399104, 3.868042706222323,
        4.568190769193404, 5.071794697877506, 5.4069982630802595, 5.61943777375574, 5.748846690270742, 5.825460522142739, 22.21886031615629, 22.137729702159714, 21.85994870423048, 20.554343877002857, 20.260843936763127,
        2.1667483232677283, 2.0764881365248766, 1.877445244440382, 1.847216990301605, 1.8375176645813884, 1.825444680550494, 1.8061990754774644, 1.7770440612271954, 1.7472191018161838, 1.7567469678034051,
        1.90199212381714, 2.320685479031666, 3.0423175468501586, 3.8680419062222993, 4.56818996919338, 5.071793897877482, 5.406997463080236, 5.6194369737557155, 5.748845890270719, 5.825459722142715, 23.486754811712686,
        23.41757669166455, 23.34643542820734, 23.257322804789673, 23.135674484180004, 22.940636871963353, 7.771057269979623, 2.110758817112444, 1.9758356457710522, 1.8498931649294827, 1.8281056573939318,
        1.8075390606748367, 1.7778180056278674, 1.7476221100486722, 1.7569408246442317, 1.9020623606682807, 2.3207186622306697, 3.042331952973493, 3.8680488561858373, 4.568189702537158, 5.071793631210809,
        5.406997196413561, 5.619436707089041, 5.748845623604043, 5.82545945547604, 24.64436203963338, 24.632117540291432, 24.59232564678675, 24.5328968944765, 24.439955168845827, 24.295301763973725, 24.022647068122293,
        10.332054866968813, 2.1253886830026163, 1.9896594879538314, 1.8657904959478284, 1.8120008243134644, 1.7805620515795235, 1.7491156045629643, 1.7577872248510427, 1.9025308651540327, 2.3209069243257225,
        3.0423865332864346, 3.868074234296256, 4.568197742505331, 5.071792707278104, 5.406997463085544, 5.6194369737557155, 5.748845890270719, 5.825459722142715, 22.512579014956287, 22.482204487706177,
        22.44232942370885, 22.795191815269103, 23.06383261247199, 23.66196956057732, 24.41418580784392, 24.03066191553596, 7.637995446009142, 2.1678076411841083, 1.9447681817152098, 1.8399282128139656,
        1.7885681113730434, 1.7537967056597064, 1.7604619373943846, 1.9040978312035182, 2.3218206325986865, 3.0428438751362696, 3.8682967312811387, 4.568269422262149, 5.07178644806236, 5.407000360108609,
        5.619437648336578, 5.748846690272851, 5.82546052214274, 22.595602042874663, 22.58363565849467, 22.560546512637025, 22.51306103611462, 22.435068137906335, 22.29638424081119, 21.994942485286238, 21.28874885346319,
        14.618656376505237, 2.192122092208039, 2.0215131758952434, 1.8716820032170893, 1.810880858250861, 1.7663857227208635, 1.7685488595852787, 1.9090460190857799, 2.3249220485530038, 3.044614766957543,
        3.8690787891488245, 4.568547767427836, 5.071863247594344, 5.406999831306089, 5.619453752651439, 5.748854208759778, 5.825473099135328, 2.688900105043619, 2.6685280566161227, 2.650471240096957, 2.62881038599738,
        2.601643854427407, 2.558577909655751, 2.569540277888798, 2.4165483939534735, 2.359481550183805, 2.1893446826558725, 2.087445000974793, 1.959067128495743, 1.8706837789352861, 1.8028488397310294,
        1.7914604247557653, 1.9242535403001735, 2.3345933255008404, 3.050056650806806, 3.871630755191212, 4.569540543633084, 5.072206429079138, 5.407115881161226, 5.619495103687769, 5.748852752660927, 5.825482819609251,
        2.5497173124544976, 2.546644094974236, 2.541967171671866, 2.5334113076478415, 2.5188241320286853, 2.493967039685976, 2.4521442358513355, 2.388039752198465, 2.3121131184391124, 2.28060590925311,
        2.2202408128553532, 2.160015895376012, 1.9895374215439336, 1.8959517997090884, 1.859614791377161, 1.9697628780708545, 2.3656673509953148, 3.0682223813144893, 3.8800785872183234, 4.572706699578022,
        5.073271508136727, 5.407454950444238, 5.6195859803994495, 5.748925148716684, 5.825457305091077]
    paper_fig12:
      episodes: 4
      velocity_rmse_mm_s: [576.098897856571, 27.187508243445524, 31.146562768411005, 31.150805124635884, 25.60494253334461, 24.126581062979643, 22.20827547739907, 15.719070426860144, 10.282102219976519,
        10.10747274302856, 9.932547144513597, 9.649713378066139, 9.17904991825688, 8.429514573488058, 7.32792976960725, 5.898965844212503, 4.336843913211785, 2.9313872449980423, 1.8755985167865306, 1.1919606242091116,
        0.8066902024988013, 0.6225526154261898, 0.5491874567430193, 0.5239311359804578, 0.5158700506795012, 710.5032130881343, 776.57768275474, 311.6691451131913, 25.226773638744465, 21.409160025140427,
        20.83032476409779, 20.890619000270384, 15.911542747865731, 10.281835829622057, 10.107447397745798, 9.932546525403302, 9.64971337805802, 9.179049918256878, 8.429514573488058, 7.32792976960725, 5.898965844212503,
        4.336843913211785, 2.9313872449980423, 1.8755985167865306, 1.1919606242091116, 0.8066902024988013, 0.6225526154261898, 0.5491874567430193, 0.5239311359804578, 0.5158700506795012, 259.3733534663828,
        243.5979120959002, 248.73823014702973, 315.71896529942524, 18.650445406443623, 15.500788947225061, 15.439543072045446, 14.282161150148648, 10.271706863585095, 10.10680850256546, 9.932532058078838,
        9.64971387515132, 9.179050581142487, 8.429514573485235, 7.32792976960725, 5.898965844212503, 4.336843913211785, 2.9313872449980423, 1.8755985167865306, 1.1919606242091116, 0.8066902024988013, 0.6225526154261898,
        0.5491874567430193, 0.5239311359804578, 0.5158700506795012, 269.0715524043775, 227.51667896118897, 209.09652567900469, 200.74393617774706, 198.15650100217925, 42.985126657799356, 11.605790086986111,
        10.632077527447247, 10.228048938568834, 10.102643106995862, 9.932323738651997, 9.64981233837229, 9.179071150020917, 8.429516294333586, 7.327928613381174, 5.898965844199084, 4.336843913211785, 2.9313872449980423,
        1.8755985167865306, 1.1919606242091116, 0.8066902024988013, 0.6225526154261898, 0.5491874567430193, 0.5239311359804578, 0.5158700506795012, 193.37965526488483, 193.7293648844792, 194.31887303405287,
        194.7709657915834, 194.37971377696783, 191.28025599949376, 59.988296950495084, 10.449196541058088, 10.21394555597927, 10.101390979290166, 9.933320234311516, 9.650682472033534, 9.17949419775155,
        8.429656954564065, 7.327953849000327, 5.89895898874572, 4.336843324713707, 2.9313872449775413, 1.8755985167865297, 1.1919606242091116, 0.8066902024988013, 0.6225526154261898, 0.5491874567430193,
        0.5239311359804578, 0.5158700506795012, 170.73328852060877, 170.66227569299645, 170.4928748430407, 170.1563149165002, 163.3371800869354, 160.28158934407588, 157.03279455932096, 141.2605321173303,
        11.832286491156141, 10.148313306543432, 9.945634274198461, 9.655673265550671, 9.18160322588088, 8.430510154551582, 7.328248741212644, 5.8990463176488, 4.336856652019925, 2.9313987386534537, 1.8755914857604028,
        1.1919606241982084, 0.8066902024988015, 0.6225526154261898, 0.5491874567430193, 0.5239311359804578, 0.5158700506795012, 150.97418639029712, 151.01830651417885, 151.06188807514303, 150.9262475802555,
        150.7514636220365, 150.43529352765592, 148.8985157612775, 144.27269437959677, 133.72001371066864, 30.300575405459124, 10.100034411133713, 9.67732353164278, 9.189661457038179, 8.433894550436063,
        7.329561161073845, 5.899463085573402, 4.336964258414102, 2.9313969731527427, 1.8755917192931932, 1.1919794573011169, 0.806695292513691, 0.6225526154233285, 0.5491874567430192, 0.5239311359804578,
        0.5158700506795012, 126.56942123157563, 126.42174386177672, 126.08820895936164, 125.73413322206972, 124.82718686402195, 123.50559583412266, 121.96600557546215, 119.52395347837425, 115.1027385493659,
        75.99777477256141, 41.81416274648453, 9.779581031407805, 9.216672691896122, 8.444892196750514, 7.334052965139579, 5.901061246689863, 4.3374493094631905, 2.931555825745237, 1.8756539351721981, 1.1920390160912542,
        0.8066057217570041, 0.6225556197570359, 0.5492141611413328, 0.5239311359800014, 0.5158700506795008, 65.75924326281563, 65.661348125127, 65.48375592050107, 65.16757647916864, 64.59806792023205, 63.61833288270165,
        61.83754337197489, 58.36943590763528, 47.884640401040514, 40.01968339493183, 27.235562696562607, 9.96027375491781, 9.292860751987167, 8.476551213386186, 7.347373895596043, 5.906059824543531, 4.339183453479632,
        2.932137776198384, 1.8759118767603147, 1.1920772593484452, 0.8066814088125445, 0.6225415705115187, 0.5491532579070987, 0.5239154362480585, 0.5158745674933234, 19.95167802798487, 19.866227992296878,
        19.703694370308394, 19.426479101553102, 18.692838943902515, 17.27218383049099, 16.335226783344748, 14.8734219158938, 12.788892038042427, 11.356695309400132, 10.72968127874866, 10.086487382372786,
        9.392264010069281, 8.535718021446101, 7.376241246974146, 5.9181182725684, 4.34368367915342, 2.9338912269107844, 1.876622655315787, 1.192479441432337, 0.806806797777772, 0.6226085557373479, 0.5493021959581893,
        0.5238171507477797, 0.5158513385350516, 12.405390254162008, 12.391823173243091, 12.367913855706036, 12.325528567911892, 12.250815604188166, 12.119108947137459, 11.892431753274979, 11.554880652521724,
        11.275028220370258, 10.88113734922171, 10.427826100281099, 9.954570628862301, 9.371689388394167, 8.552209065115713, 7.392983708425655, 5.928568911625958, 4.348691117117313, 2.9370887748584824, 1.878658395440772,
        1.1935663012791178, 0.807408365664836, 0.6227458151218217, 0.5491856234328124, 0.5238644452077601, 0.5158993918568148]
      force_violation_rms_kN: [6.262282270744732, 0.09621853455814325, 0.11554650422991555, 0.12691797898047297, 0.1513635769981639, 0.16605180687681606, 0.17965948819606672, 0.18300274205332973, 0.18674749824944195,
        0.22680583680478125, 0.334255610016037, 0.5620302793015189, 0.9371356560865108, 1.5179553139659234, 2.3352158159063983, 3.331360175689448, 4.3384057624549515, 5.173694837762262, 5.762372229690678,
        6.135600892270137, 6.358855873713896, 6.488498464465628, 6.562656860908723, 6.604742253279605, 6.628531738611459, 8.408992679561717, 8.597522679163307, 3.7748218745546787, 0.101592630568553, 0.13204267749558873,
        0.15743629539746798, 0.17646805004318422, 0.18385119676359019, 0.18676903550468402, 0.22680740573573765, 0.3342556152973009, 0.5620302793036246, 0.9371356560865112, 1.5179553139659234, 2.3352158159063983,
        3.331360175689448, 4.3384057624549515, 5.173694837762262, 5.762372229690678, 6.135600892270137, 6.358855873713896, 6.488498464465628, 6.562656860908723, 6.604742253279605, 6.628531738611459, 4.279047562407248,
        3.857447953271832, 3.7959472182235285, 4.692081837099771, 0.11273157513289725, 0.13787902215305994, 0.16146503835959408, 0.17999497774739395, 0.1870093525338452, 0.22690953666645267, 0.334263191487148,
        0.562030785243453, 0.9371356683477863, 1.5179553139709956, 2.3352158159063974, 3.331360175689448, 4.3384057624549515, 5.173694837762262, 5.762372229690678, 6.135600892270137, 6.358855873713896,
        6.488498464465628, 6.562656860908723, 6.604742253279605, 6.628531738611459, 5.799850413504386, 4.7136374897783355, 4.169862549113939, 3.9093200679728675, 3.7716548790299758, 0.7012835998121932,
        0.1509434104682961, 0.16744006942399864, 0.18779839646292731, 0.22748232257263318, 0.3343704749605446, 0.5620582641991237, 0.9371424121514301, 1.5179562247735037, 2.335216038786768, 3.3313601757007074,
        4.3384057624549515, 5.173694837762262, 5.762372229690678, 6.135600892270137, 6.358855873713896, 6.488498464465628, 6.562656860908723, 6.604742253279605, 6.628531738611459, 7.215521463231912, 7.150945778416455,
        7.038644206505872, 6.860691693844413, 6.54280661685482, 6.100680112682374, 1.6946514360176472, 0.1688742088997931, 0.19010172830480387, 0.22977311355279903, 0.33491376528922784, 0.5622200060573671,
        0.9372267577758946, 1.5179922500196061, 2.335225441751633, 3.3313612166453384, 4.338405548252171, 5.173694837774372, 5.762372229690678, 6.135600892270137, 6.358855873713896, 6.488498464465628, 6.562656860908723,
        6.604742253279605, 6.628531738611459, 9.160735623484715, 9.14947640261311, 9.098409514726999, 9.027761433067127, 8.743355433257788, 8.499115231654804, 8.146108449044945, 7.204328057470873, 0.24552966965366094,
        0.24047631342647233, 0.3380269819587991, 0.562921573484921, 0.9375787523788477, 1.5182094139989815, 2.335344531107788, 3.331404244900353, 4.338414054690532, 5.1736949331462245, 5.762372193908995,
        6.135600892275947, 6.358855873713896, 6.488498464465628, 6.562656860908723, 6.604742253279605, 6.628531738611459, 10.537923896490735, 10.523310033694507, 10.507226519701558, 10.47693519184316, 10.441409633244888,
        10.374298905548079, 10.234711903838386, 9.997759891956271, 9.490338260262956, 2.0039619555713624, 0.3768845452196308, 0.5668761031704602, 0.9389964929001808, 1.5190109017616975, 2.335830536217738,
        3.331660499222826, 4.3385130872937845, 5.173720260437964, 5.762377134134782, 6.135601540568782, 6.35885596443178, 6.488498464467691, 6.562656860908723, 6.604742253279605, 6.628531738611459, 12.293924288072743,
        12.282541181223806, 12.25410176220781, 12.186412170871408, 12.103747854514534, 11.94688215508985, 11.693049952416692, 11.338357397060694, 10.868291370158277, 7.65730356369102, 4.84987289403314,
        0.5967934462881729, 0.9456538224502093, 1.52212921582774, 2.3375720282657317, 3.3325710592991644, 4.338912398824736, 5.173862757962809, 5.762418254853156, 6.135608683648729, 6.358857531259757, 6.488498534492374,
        6.56265685193618, 6.6047422532802775, 6.628531738611459, 10.349146430957815, 10.340764220577043, 10.325791466822468, 10.29908474152471, 10.249231706948056, 10.15329890494498, 9.942749695926738,
        9.524508136636262, 7.973647271546455, 6.858046537558193, 4.7387700491671705, 0.7037208906416292, 0.9832208619455114, 1.5354397774779138, 2.344341753940606, 3.335880212947548, 4.340300691710448,
        5.174363731841174, 5.76257846122933, 6.135655265296535, 6.358869873118251, 6.488501175523289, 6.562655844636705, 6.604742341209553, 6.628531739529294, 5.346221868130702, 5.32002368339566, 5.269735469698667,
        5.180015464331923, 4.931874721971872, 4.4429001572588716, 4.131911772356509, 3.462286400619007, 2.2635561972172105, 1.4078805389304399, 1.0961416210273907, 1.0029207736239034, 1.1482147292100524,
        1.6020910792444516, 2.3712364516540294, 3.348895704772057, 4.345517082320804, 5.17613864417206, 5.763127441489181, 6.135818625401381, 6.358917513887499, 6.488514485837469, 6.562658583832583, 6.604743680352842,
        6.6285316788836965, 2.058331344517674, 2.0533246780069567, 2.0445543777628403, 2.0288418342021957, 2.000872926950465, 1.9498384422020854, 1.8635626419016482, 1.7674245989177495, 1.747849994051309,
        1.710717377751048, 1.6601401324596958, 1.6157852775893695, 1.6425596137111365, 1.8893021806788148, 2.497909434072159, 3.3983031075480055, 4.366496772856476, 5.183155059069889, 5.765168555312995,
        6.136396619630664, 6.359083002176906, 6.488561508942928, 6.562673280490133, 6.604747179932529, 6.628533694049093]
      total_cost: [17.764988820209425, 5.652551604666267, 5.232899700118182, 4.911101935275282, 6.052616774694206, 6.192855484323492, 6.143945309956101, 5.748438637498969, 6.2667013698475476, 6.29773640595616,
        6.277954911966735, 6.24981047837085, 6.249851684119157, 6.342558855223021, 6.554831248648484, 6.694996696478154, 6.442139958813791, 5.879940044376904, 5.431914859749087, 5.251940823144224, 5.229819840513152,
        5.257005477295691, 5.2876588350652565, 5.310237446823601, 5.324663674282959, 23.344054313577377, 23.336091476689703, 12.774419424578262, 4.6869726339610045, 5.477641527682314, 5.9918029244378, 6.027012988346954,
        5.771456478986131, 6.266906698301795, 6.297748200109366, 6.277949785246748, 6.2498080783832375, 6.249849284119286, 6.342556455223148, 6.5548288486486115, 6.694994296478281, 6.4421375588139185, 5.879937644377032,
        5.431912459749215, 5.2519384231443516, 5.22981744051328, 5.257003077295818, 5.287656435065384, 5.3102350468237285, 5.324661274283087, 19.21277908157324, 18.9071425362307, 18.904541649727857, 19.383408921351794,
        4.5362259212312175, 4.895479372702243, 5.210814141548064, 5.53661162998497, 6.273240427478948, 6.298127143521022, 6.277961980741187, 6.249807663083051, 6.249853237984454, 6.342554588565052, 6.554826981982008,
        6.694992429811678, 6.442135692147316, 5.879935777710428, 5.431910593082611, 5.251936556477748, 5.229815573846676, 5.257001210629215, 5.28765456839878, 5.310233180157125, 5.324659407616483, 20.126962610488253,
        19.326436268481377, 18.989052293427463, 18.856354913836533, 18.64963664682166, 7.226187517198789, 5.659149757864704, 6.086922424140201, 6.300173648817189, 6.300755051911647, 6.2782865842534825,
        6.249837898505854, 6.249836351531877, 6.342555940853627, 6.554827963711941, 6.69499109648356, 6.442134358813823, 5.879934444376936, 5.431909259749119, 5.251935223144256, 5.229814240513184, 5.256999877295723,
        5.287653235065289, 5.3102318468236325, 5.324658074282992, 21.595157043244285, 21.56461133638304, 21.447950417910526, 21.270507404578815, 20.908507386599112, 20.39911159814176, 10.091724710261293,
        6.237726366286976, 6.312154242276423, 6.3032982883607955, 6.27852130557113, 6.25009914433906, 6.250062113536508, 6.342653439568233, 6.554848432713321, 6.694982133625477, 6.442138674095903, 5.879933644368096,
        5.431908459749096, 5.251934423144232, 5.22981344051316, 5.256999077295698, 5.287652435065265, 5.310231046823609, 5.324657274282968, 23.747217145171362, 23.735980538296396, 23.68647191955844, 23.632955788826614,
        23.35662608161687, 23.058918048132334, 22.72483547522905, 21.28411200618975, 5.69466875478452, 6.288827993385013, 6.276621641867237, 6.250022074495261, 6.250556483200614, 6.3431307887412745, 6.5551034514741975,
        6.695102838144573, 6.442140225488625, 5.879935740672533, 5.4319030384119875, 5.251934156475419, 5.229813173846487, 5.256998810629025, 5.287652168398591, 5.310230780156934, 5.324657007616294, 24.74704665185602,
        24.7361634828051, 24.72657734730262, 24.702522338744906, 24.667413624917778, 24.61182754253704, 24.488746628470597, 24.26665477252061, 23.56155447177227, 8.692553846091922, 6.229056144472979, 6.252021600650202,
        6.252729983089312, 6.34471033091631, 6.556195639811494, 6.695679627312918, 6.442331861834161, 5.8799573192326875, 5.431896120797654, 5.251945043856056, 5.229815399659367, 5.256999077296138, 5.287652435065265,
        5.310231046823609, 5.324657274282968, 25.403387736476148, 25.39644374913341, 25.377749674774712, 25.33726358632535, 25.28963191141537, 25.198858047981744, 25.048357641386136, 24.81401375054061,
        24.372600585833066, 18.317795506160124, 14.118116037969681, 6.249070894920221, 6.265028113916645, 6.351712812267196, 6.560065240112062, 6.697605018642019, 6.443092991199944, 5.880169915830824, 5.4319374452021725,
        5.251968826739759, 5.229780347193409, 5.257001882729644, 5.287660142153616, 5.310231846823945, 5.324658074282991, 22.80356095320451, 22.791078802198896, 22.76843386776265, 22.724894996561574, 22.64814345073588,
        22.509082389103934, 22.19147942303849, 21.397557355756522, 18.454869082651996, 17.19286959078793, 14.331161697809632, 6.490287928062436, 6.330611434422604, 6.379700835402244, 6.574619673000531,
        6.704469057979114, 6.445638198134997, 5.880850754910195, 5.43210738742571, 5.251965123874832, 5.2297973646641776, 5.256994822621069, 5.287644132862651, 5.310229231172463, 5.324660554015071, 15.959560544092916,
        15.919955708513626, 15.843564854192035, 15.708213413446742, 15.339911566224101, 14.632115840365229, 14.175414829361642, 13.325919346394082, 11.460737507586902, 8.775421970928434, 7.588861275057924,
        6.95227344472482, 6.599985026397793, 6.5012212085732, 6.62397358296229, 6.726887607260885, 6.454018972987195, 5.883208825319592, 5.432596579775088, 5.252087078006536, 5.229801252612373, 5.257002342223859,
        5.287677658450052, 5.310203794796607, 5.324656424459944, 8.404801468534197, 8.397454175161396, 8.384428828102582, 8.360426981927322, 8.316918888296321, 8.23164514189493, 8.08268263818786, 7.897031826216367,
        7.793482719237737, 7.645040096393544, 7.450590542839487, 7.205688043135346, 6.981520378148478, 6.808444462323737, 6.7907635419817405, 6.791250606827229, 6.477348038212209, 5.890033326188177, 5.434217411620923,
        5.252412035225019, 5.229880931196225, 5.256981957035322, 5.287631698976034, 5.310206514085053, 5.324670790019292]
    paper_fig13:
      episodes: 4
      velocity_rmse_mm_s: [464.2562346304228, 885.6061111810556, 978.8498279137277, 22.46819064268292, 20.895762070661867, 19.2502646953509, 18.6515392258945, 16.2124570630174, 7.378689794233907, 6.880530142222587,
        6.758536382782374, 6.587663727497622, 6.3068377728458875, 5.85834423705486, 5.192584008799833, 4.3087066162989, 3.300008582130867, 2.336200955551213, 1.5665654310292574, 1.0472452506322907, 0.7522778718377001,
        0.6141209720198113, 0.5605619353870877, 0.5427649630042268, 0.5373224399588805, 766.2461471939461, 783.6741599621029, 19.421494105497903, 18.80771110624771, 16.267263342861153, 16.465707497457235,
        17.118810351289085, 15.919488931233591, 7.441388096882534, 6.88047540185834, 6.758536611593711, 6.587663727476679, 6.306837772845887, 5.85834423705486, 5.192584008799833, 4.3087066162989, 3.300008582130867,
        2.336200955551213, 1.5665654310292574, 1.0472452506322907, 0.7522778718377001, 0.6141209720198113, 0.5605619353870877, 0.5427649630042268, 0.5373224399588805, 332.404220435914, 293.01337928522344,
        278.9417550958778, 226.91854799927876, 13.637906620961324, 11.259846139501523, 11.534379669347617, 12.843012841509927, 7.519868427969028, 6.87878724330366, 6.758449426326173, 6.587669535098957,
        6.3068391131690005, 5.8583442370521075, 5.19258400879983, 4.3087066162989, 3.300008582130867, 2.336200955551213, 1.5665654310292574, 1.0472452506322907, 0.7522778718377001, 0.6141209720198113, 0.5605619353870877,
        0.5427649630042268, 0.5373224399588805, 212.03423823618652, 211.56045351031472, 214.4133481862346, 221.6441678396953, 207.75200471923475, 10.418849434247232, 8.050904048238952, 7.797961805669759,
        6.999745752937229, 6.868297792099361, 6.757412558810943, 6.587647696552437, 6.306861611334401, 5.858347681768601, 5.192585807171306, 4.308706616292119, 3.3000085821308653, 2.336200955551213, 1.5665654310292574,
        1.0472452506322907, 0.7522778718377001, 0.6141209720198113, 0.5605619353870877, 0.5427649630042268, 0.5373224399588805, 192.13279273437487, 192.9064884120427, 192.65009084889644, 190.85155447908653,
        166.4632713486135, 139.71594149146455, 9.599745213295634, 7.078678566435194, 6.932727009445197, 6.858461143913091, 6.756434998075036, 6.5879023436816855, 6.307095619871288, 5.8584337614298985, 5.192613509831813,
        4.308707109917568, 3.3000133886282756, 2.336200955537246, 1.5665654310292594, 1.0472452506322907, 0.7522778718377001, 0.6141209720198113, 0.5605619353870877, 0.5427649630042268, 0.5373224399588805,
        155.80387738342623, 155.78683343483752, 155.64972532789804, 155.39374781980848, 154.93247001632207, 154.02172884479424, 146.01212403442744, 47.80931154338966, 8.11540283228305, 6.899732633704833,
        6.766754769436229, 6.591972252479698, 6.30868995516555, 5.859037663043091, 5.192860143504891, 4.308804204557143, 3.3000335701346173, 2.33618796381098, 1.5665648489313433, 1.0472452506226764, 0.7522778718377002,
        0.6141209720198113, 0.5605619353870877, 0.5427649630042268, 0.5373224399588805, 140.452627474828, 140.32241252155455, 140.05977821429866, 139.43633172087678, 138.29390998233998, 136.61810188522844,
        134.1476980610051, 129.96920793927984, 29.435259944758407, 25.63148567031366, 7.101844645959346, 6.611348321338044, 6.315339778622892, 5.861778175732223, 5.193912222393092, 4.309143948443573, 3.3001177948343297,
        2.3361801409467597, 1.5666065402789187, 1.0472311751902397, 0.7522921433950678, 0.6141209720172616, 0.5605619353870877, 0.5427649630042268, 0.5373224399588805, 129.08438101683643, 129.05724155235646,
        128.98034500881283, 128.78392784717823, 128.42348855957368, 127.92225571005055, 127.1148122729262, 124.39117640613217, 80.64308346770828, 83.37171605694547, 7.978957306138534, 6.793063453533994,
        6.3373298009956756, 5.870421839221285, 5.197643898000754, 4.310651573560799, 3.3006732465455864, 2.3363894747011837, 1.5666027593299565, 1.0473185070430684, 0.7522629794172563, 0.6141382616970935,
        0.560586991548505, 0.5427649630038575, 0.5373224399588808, 79.94316149763665, 79.66509510157431, 78.9326982027454, 77.96177269504052, 76.2312920150832, 62.75968903513254, 62.14084737070456, 61.23264164694106,
        58.29247225206691, 18.668070983477154, 7.344835907145113, 6.968456949901889, 6.400188815785267, 5.89593452927477, 5.2085896945587695, 4.315146883126515, 3.302434069084092, 2.337058722608224, 1.5668131347304934,
        1.047349031847076, 0.7522878898846795, 0.6141134960507292, 0.5605054202441989, 0.5427916124691585, 0.5373224396293818, 8.380187993709537, 8.347692663129187, 8.30620003010186, 8.22823098135194, 8.131206460431864,
        8.062309223117737, 7.998885947183187, 7.946212445460264, 7.872013118276664, 7.728567350580917, 7.287394250796619, 6.883438434311801, 6.464666272199142, 5.942166018795142, 5.234327350580227, 4.326808227170361,
        3.3072294147090022, 2.338983140855701, 1.5677838211362771, 1.0477257688155217, 0.7524528426947178, 0.6142708004988096, 0.5605586148092231, 0.5427434844236667, 0.5372847977167785, 9.772994043553183,
        9.755307661667429, 9.724012873442318, 9.668607582455483, 9.571060030722485, 9.40162994788159, 9.113219773053107, 8.641708905441359, 7.992246419672339, 7.516381722691121, 7.16471155928808, 6.842318896119046,
        6.458180411759673, 5.958509995566962, 5.257809652304788, 4.343947393655026, 3.315477727532522, 2.3433492961209277, 1.5699633323079032, 1.048975063183829, 0.7530359940653494, 0.6144662514985626,
        0.5607122697608151, 0.5428679424566267, 0.537279454745084]
      force_violation_rms_kN: [7.689137456185662, 11.731233119275391, 12.393784140860182, 0.1360236142346738, 0.14454961700179428, 0.1573627310972249, 0.1723939851519505, 0.184068277250513, 0.1703408608721209,
        0.1954528079089633, 0.2497283648630023, 0.3898261561280801, 0.649235769233826, 1.059367894700888, 1.6575148651771991, 2.432530613041095, 3.2916573995028737, 4.090858952000941, 4.722145236178183,
        5.161117834188589, 5.441140757211578, 5.610494638928807, 5.709760079669963, 5.766903588956128, 5.799465218594151, 12.362152061717028, 11.974222156420504, 0.07294398307542158, 0.08519425033154099,
        0.1254139920630627, 0.1494179752537452, 0.16750216859292288, 0.18319739645580563, 0.17062782431709536, 0.19545452837763205, 0.24972837386273503, 0.3898261561300969, 0.649235769233826, 1.059367894700888,
        1.6575148651771991, 2.432530613041095, 3.2916573995028737, 4.090858952000941, 4.722145236178183, 5.161117834188589, 5.441140757211578, 5.610494638928807, 5.709760079669963, 5.766903588956128, 5.799465218594151,
        7.712971691859739, 6.484592426774363, 5.858917222582502, 4.64549064230797, 0.09308197198567542, 0.12940481169041315, 0.15064789638677528, 0.17202325867107573, 0.17184382992711406, 0.19553034187979354,
        0.24973946071704456, 0.38982678794751957, 0.6492357749294314, 1.0593678947044676, 1.6575148651771987, 2.432530613041095, 3.2916573995028737, 4.090858952000941, 4.722145236178183, 5.161117834188589,
        5.441140757211578, 5.610494638928807, 5.709760079669963, 5.766903588956128, 5.799465218594151, 5.593633322388702, 5.572380061630975, 5.641412882569651, 5.7620099153917765, 5.475751914736973, 0.10437434909262466,
        0.14161959792818107, 0.15772978023828663, 0.1702543558915472, 0.19596677737684168, 0.2499313048682773, 0.3898579911755689, 0.649241913701029, 1.0593683738867319, 1.657514856721684, 2.43253061304949,
        3.2916573995028733, 4.090858952000941, 4.722145236178183, 5.161117834188589, 5.441140757211578, 5.610494638928807, 5.709760079669963, 5.766903588956128, 5.799465218594151, 8.533209381295224, 8.478475512874759,
        8.25485029962072, 7.84886886115193, 6.150418533689255, 5.323407009763793, 0.12303251997061247, 0.1557517702161099, 0.17149814393509408, 0.1975635767696643, 0.2508215274920688, 0.3900507379427717,
        0.6493136214912971, 1.059397362508466, 1.6575230719889176, 2.432531079061683, 3.2916576599880565, 4.090858952013646, 4.722145236178182, 5.161117834188589, 5.441140757211578, 5.610494638928807, 5.709760079669963,
        5.766903588956128, 5.799465218594151, 11.568400162338653, 11.512651117012517, 11.43178842284825, 11.288675020453379, 11.05290100076088, 10.714427502124474, 9.773393230409237, 3.3932087944413554,
        0.18812057253577982, 0.20379742467667084, 0.25490567432676564, 0.39092945710515803, 0.6496254050887276, 1.0595734258783223, 1.6576216890408004, 2.4325729818325095, 3.291668985098057, 4.090859300934685,
        4.722145337184956, 5.161117834197196, 5.441140757211578, 5.610494638928807, 5.709760079669963, 5.766903588956128, 5.799465218594151, 13.753275959523986, 13.736350028598658, 13.715866363979414, 13.68437463017541,
        13.62839472339854, 13.527495786985869, 13.3523904553179, 13.03070882967516, 2.712518676678759, 2.543828004185851, 0.325525892575195, 0.39616430707258526, 0.6509071134009541, 1.0602243219946215,
        1.6580280484243972, 2.432808274928015, 3.2917746836219335, 4.090891295520676, 4.7221488975947485, 5.161117913109063, 5.441140770961989, 5.610494638932368, 5.709760079669964, 5.766903588956128, 5.799465218594151,
        15.341943500564996, 15.333907327100828, 15.319179477280823, 15.295646940326723, 15.262602751371592, 15.192512812840015, 15.076519015113588, 14.814927554763363, 9.881915776596724, 10.850961091384686,
        0.445777430946813, 0.464448882462723, 0.6572168090356247, 1.062761304490952, 1.6594707010260992, 2.4336501685178447, 3.292213998205709, 4.09108315300488, 4.722214658582484, 5.161135792605666, 5.441143420435347,
        5.610494373655531, 5.709760092137841, 5.766903588957356, 5.799465218594151, 14.327334133600068, 14.284112607673839, 14.202271410069756, 14.074237459684788, 13.794172159859565, 11.714916852478416,
        11.57972605672002, 11.42598099777412, 11.017849551003682, 2.801528094316509, 0.43863533927895587, 0.569574011844165, 0.6891122566632711, 1.0738580286067465, 1.6650025594768862, 2.4366544540614434,
        3.2937230633891943, 4.091748114393868, 4.722472524480582, 5.16122426246184, 5.441167893983543, 5.6105002661098675, 5.709760613866171, 5.766903568052909, 5.799465220280896, 0.8360800930098125, 0.8231805231623884,
        0.806042898625595, 0.782180909754702, 0.7587994890156864, 0.7516302223011347, 0.7362553925129371, 0.716581576647942, 0.684663876638648, 0.6615535154621706, 0.6419579787268633, 0.6601654483599709,
        0.7949072043311615, 1.1205122539267607, 1.6868718589668827, 2.447968659908547, 3.299178616440007, 4.0940590078196495, 4.723346428527231, 5.161529659012507, 5.441267338841584, 5.61053120403182, 5.7097697485458285,
        5.766904940376214, 5.799465538543972, 1.3883233271573605, 1.384056769363667, 1.3766480931397984, 1.364012706377716, 1.341816556594851, 1.3026547115725315, 1.2347454850284296, 1.1236766070263662,
        1.0401215094514975, 1.0363600597043903, 1.0289254529931091, 1.0341318555106618, 1.0981822754177342, 1.309093139972245, 1.7746876870492923, 2.4899352897676272, 3.3194584875460986, 4.102577116383207,
        4.726465136585932, 5.162584342406469, 5.441615057629779, 5.610642903244541, 5.709803752413609, 5.766917324433788, 5.799467978232328]
      total_cost: [10.901398564019088, 20.990988937463257, 21.519519959452168, 3.5080708554462836, 3.677395944117242, 4.109457900342721, 4.384985230181981, 4.065011070015195, 2.2156635989514886, 2.1730672486626963,
        2.1329012577887316, 2.0668418915559474, 1.9693179890889247, 1.8471918374558531, 1.7374514703250021, 1.7078415367394624, 1.8081493622367364, 2.0153239233543836, 2.254506015667156, 2.4615363469928595,
        2.61192075747628, 2.7100323668899993, 2.770097853698837, 2.805557611708163, 2.8260417782287135, 22.632342877891833, 21.896911332229546, 2.16342310728693, 2.227657907537669, 3.102338550611457, 3.7321951137559357,
        4.165074149484705, 4.015792793783198, 2.2249931086283614, 2.1730690877432526, 2.132899305058714, 2.0668394915595036, 1.9693155890890528, 1.84718943745598, 1.7374490703251293, 1.7078391367395893,
        1.8081469622368633, 2.0153215233545105, 2.254503615667283, 2.4615339469929864, 2.6119183574764073, 2.7100299668901267, 2.770095453698964, 2.80555521170829, 2.8260393782288404, 19.049659592111475,
        18.387761235053816, 17.976909076219677, 15.282290066148732, 1.983752268955422, 2.3586725793909924, 2.922059785969, 3.324430312979499, 2.2439430619476637, 2.173130374974541, 2.1329089454764842, 2.06684058608327,
        1.9693148042107307, 1.8471875707914664, 1.7374472036585273, 1.7078372700729862, 1.8081450955702603, 2.0153196566879075, 2.25450174900068, 2.4615320803263834, 2.6119164908098043, 2.710028100223523,
        2.770093587032361, 2.805553345041687, 2.8260375115622374, 17.424353417243047, 17.35874344462929, 17.478454989606995, 17.615128186692935, 15.11144876580911, 2.2448445701839317, 2.157223383143351,
        2.2312356178123522, 2.19548730594125, 2.1734724285477935, 2.1330508624348234, 2.066898126169262, 1.9693371946634768, 1.8471875766074253, 1.7374467397061026, 1.707835936741589, 1.8081437622367669,
        2.015318323354415, 2.2545004156671875, 2.4615307469928913, 2.611915157476312, 2.710026766890031, 2.7700922536988686, 2.805552011708195, 2.826036178228745, 19.047304216447046, 19.018887715113472,
        18.866785787878047, 18.540223837980857, 17.529548492787075, 14.957093820165273, 2.5269064156701324, 2.212304133874535, 2.19698775300373, 2.1741231528638973, 2.1335348576883195, 2.06719853096815,
        1.9694918248413749, 1.8472445526900896, 1.7374646510782654, 1.7078360642592478, 1.808144713593422, 2.0153175233589824, 2.254499615667164, 2.4615299469928673, 2.611914357476288, 2.710025966890007,
        2.7700914536988446, 2.8055512117081713, 2.826035378228721, 21.244814447401538, 21.218868845906595, 21.182396797890025, 21.11401857359042, 20.993132035417037, 20.759323140491674, 19.91394823329795,
        7.606562303605691, 2.3486732107548343, 2.1762561322906873, 2.134719860551899, 2.0682234545877045, 1.9701230543005481, 1.8475874295767185, 1.7376267299432524, 1.7078972078435972, 1.8081582947408519,
        2.01531405704534, 2.2544993089775756, 2.461529680330579, 2.6119140908096137, 2.7100257002233326, 2.77009118703217, 2.805550945041496, 2.8260351115620463, 22.933536798060338, 22.921499799386982,
        22.906751911531956, 22.87627077445945, 22.825830146654933, 22.727552513187145, 22.53641652033393, 22.022941103537068, 5.528154151244526, 5.031147517934724, 2.1650380488294125, 2.07148667487549,
        1.9721929650350623, 1.848809355089791, 1.7382523639943546, 1.7081813497438123, 1.8082570149438588, 2.0153354152936838, 2.2545093614438323, 2.4615280399640476, 2.6119157081674516, 2.7100259668921014,
        2.7700914536988446, 2.8055512117081713, 2.826035378228721, 23.186121953365667, 23.177293687550517, 23.164140659342532, 23.14521300451499, 23.108675124533672, 23.034931793673007, 22.909192738262703,
        22.569077228337438, 14.621522918676032, 13.659209166522322, 2.455191678745891, 2.095198175902826, 1.9786625884892337, 1.8527369282549238, 1.740427708145574, 1.7092573420637094, 1.8087390415292524,
        2.0155265640400373, 2.2545553640680005, 2.4615527700857984, 2.6119149422293475, 2.7100278769427457, 2.770093887993693, 2.8055520117089556, 2.8260361782287453, 17.99884656558798, 17.8941303227462,
        17.70495802121419, 17.42753209322393, 16.900517290902705, 13.181572490736453, 12.844810027840184, 12.643081341769479, 12.229456174570673, 4.76555280328669, 2.3163861642490002, 2.1840831552892173,
        2.001042834669943, 1.8649921702355652, 1.7473410329222316, 1.7127684217499435, 1.8103358571689039, 2.0161670715956133, 2.254773777411705, 2.461617966288235, 2.6119353902299385, 2.7100307585937617,
        2.7700898057170917, 2.8055550828546005, 2.826037512614027, 2.987186512868496, 2.966405483703558, 2.944935754188326, 2.893448210191761, 2.830310897532933, 2.7950033860879984, 2.7564062850597213,
        2.7252268109246423, 2.6753263841266115, 2.598396878146266, 2.4012003452151376, 2.2191299139559497, 2.0550596548989226, 1.8967805582525412, 1.7667663229492119, 1.723581660158862, 1.8155557097521844,
        2.0182917930970827, 2.2555671428144755, 2.4618758291129677, 2.6120181806630813, 2.7100645858178596, 2.7701027772592206, 2.8055548331047064, 2.826036817840765, 3.7190087815655626, 3.7100256952317046,
        3.6940976591463404, 3.666038572656203, 3.6164350287673637, 3.529733946095899, 3.3808530202276597, 3.135180789816545, 2.8101601439319213, 2.5937302178686243, 2.435642758228523, 2.291993971553331,
        2.1288860615168588, 1.9593612058883454, 1.8110574848296679, 1.7518973679452494, 1.8309993080890161, 2.0253376762462985, 2.258171246047997, 2.4627628332952263, 2.6123074498155576, 2.7101556704681355,
        2.7701371629851184, 2.8055727395271424, 2.8260416985760934]
    paper_fig14:
      episodes: 4
      velocity_rmse_mm_s: [663.5020665276744, 729.1265859614589, 773.442552894549, 758.2501488631129, 614.7611262380617, 17.68131907678536, 16.087795552878827, 13.28852505009175, 7.916022042637158, 7.655914654852456,
        7.437260798276756, 7.106478883208249, 6.599769507211898, 5.877486830347209, 4.949718799305945, 3.8988640112364434, 2.8640558823029734, 1.9833952376210215, 1.337498235909888, 0.9337822599398072,
        0.7260179724171103, 0.6399373617243866, 0.6108800552699182, 0.6023486164592782, 0.6005652819953707, 432.54702517415444, 488.8859135916643, 599.5880217299496, 676.3094684991928, 15.99977665611132,
        15.448659931474682, 15.24621504541619, 13.34505087372439, 7.916263803992265, 7.655898954515849, 7.437258497856204, 7.106478883187794, 6.5997695072119, 5.877486830347209, 4.949718799305945, 3.8988640112364434,
        2.8640558823029734, 1.9833952376210215, 1.337498235909888, 0.9337822599398072, 0.7260179724171103, 0.6399373617243866, 0.6108800552699182, 0.6023486164592782, 0.6005652819953707, 330.5065526033943,
        324.73260536430536, 325.97387519070617, 333.62640757325414, 376.0793436814132, 11.670773488052635, 11.868770511445735, 12.133335176107211, 7.898510166057207, 7.6546081692265755, 7.437178370302388,
        7.1064731269981145, 6.599769827732777, 5.877486830340275, 4.949718799305942, 3.8988640112364434, 2.8640558823029734, 1.9833952376210215, 1.337498235909888, 0.9337822599398072, 0.7260179724171103,
        0.6399373617243866, 0.6108800552699182, 0.6023486164592782, 0.6005652819953707, 245.17911749579594, 246.62105771643644, 239.4802958995902, 232.73425551119345, 233.50332112201897, 203.90463409130905,
        8.916594107141732, 8.364906306217488, 7.811676571879996, 7.646943614862595, 7.436313013000893, 7.106430266941818, 6.599786002086721, 5.87747681060733, 4.949716775637291, 3.8988640112251245, 2.8640558823029725,
        1.9833952376210215, 1.337498235909888, 0.9337822599398072, 0.7260179724171103, 0.6399373617243866, 0.6108800552699182, 0.6023486164592782, 0.6005652819953707, 189.40493932909735, 179.23212970808015,
        178.87328529104997, 177.7442895898737, 167.59826510579484, 164.18086680545943, 144.0982103666592, 7.925101055642818, 7.770835272016815, 7.639671308365385, 7.435414048601427, 7.106552521055691, 6.599928172112493,
        5.877560098980951, 4.949729064707017, 3.8988608829632256, 2.8640497542796113, 1.983395237606608, 1.3374982359098886, 0.9337822599398072, 0.7260179724171103, 0.6399373617243866, 0.6108800552699182,
        0.6023486164592782, 0.6005652819953707, 162.86672736780116, 162.72596676374093, 162.7901383109899, 162.48330200145335, 155.39831036449772, 154.0621301036404, 149.57880265926366, 111.51150021743234,
        8.814771859909714, 7.664016111142571, 7.4427763069608615, 7.109612281785791, 6.6011589315450765, 5.877990281223176, 4.9498754772846665, 3.8988831707456417, 2.864048143032322, 1.9834005416796117,
        1.3374935724974992, 0.9337822599316901, 0.72601797241711, 0.6399373617243866, 0.6108800552699182, 0.6023486164592782, 0.6005652819953707, 115.86471283037977, 115.33642883223997, 114.83800364601554,
        113.65763366697846, 111.5806634517687, 107.25260813722699, 88.98124014224675, 76.23523241962062, 60.45308630158285, 13.652320731368176, 7.517967690454314, 7.122951231615506, 6.606551603178199, 5.880246015818213,
        4.950701138579738, 3.899160842622406, 2.8641152257907536, 1.9833997153431038, 1.337470708368009, 0.9337928511160627, 0.7259971124759954, 0.6399373617224453, 0.6108800552699182, 0.6023486164592782,
        0.6005652819953707, 42.271942305505384, 42.19512746918359, 42.053291975211984, 41.817366161015435, 41.36237131824714, 40.65105471316101, 39.50814789042292, 37.94406136191663, 34.92711527726044,
        28.2333243380378, 8.015261872139549, 7.182918753610224, 6.624933805226101, 5.887587230912491, 4.953742631279333, 3.9003158883240214, 2.864544326093596, 1.9835467699936364, 1.3374675010170742, 0.9338199853307221,
        0.7260531773100458, 0.639929818651798, 0.6108783856450322, 0.602348616458952, 0.6005652819953707, 8.728276137865446, 8.68851141047305, 8.64853939205687, 8.614529478964476, 8.598219287057914, 8.57454879852004,
        8.450573930707838, 8.350850305967422, 8.186976276788483, 7.978077264774088, 7.658656578424264, 7.238364129147257, 6.6647625090175495, 5.908507357803014, 4.963202641325224, 3.904344791137245, 2.866196598601165,
        1.984249437337347, 1.337773705433456, 0.9339871069927728, 0.7261370712655417, 0.6399343521683378, 0.61085766381713, 0.6024159962368363, 0.6005652816571697, 8.464495386585424, 8.436027138641833,
        8.391269439399474, 8.344418456352159, 8.304861667128307, 8.263435613762745, 8.212568012465976, 8.14346373882275, 8.04293763692663, 7.889260338216943, 7.644878827156747, 7.239152891600349, 6.681859557421959,
        5.931850725451735, 4.9812365888310985, 3.914860551395633, 2.8715316794334047, 1.9867788395013604, 1.3389255657462966, 0.9343381269861644, 0.7262602612834518, 0.6400662506789038, 0.6108381046951644,
        0.6023707111288957, 0.6005530859690345, 9.153229347920197, 9.136908770825837, 9.107860555743894, 9.056461855032277, 8.965874243929427, 8.808680222536283, 8.544658855702256, 8.282956283866284, 8.076203954341334,
        7.863896018652713, 7.593294004329738, 7.216405558993321, 6.678063911038244, 5.930097431215206, 4.984135163538749, 3.922139287523888, 2.8798814030279525, 1.993646846700622, 1.3430961805561386, 0.9363403811124836,
        0.7270543279432198, 0.6402559229146211, 0.6109712053263614, 0.6024943152659549, 0.6006048352612854]
      force_violation_rms_kN: [6.460357022951173, 8.172510057520187, 9.226857510265386, 9.477133542267032, 9.052791815998582, 0.14339780226464727, 0.14160816042011587, 0.14947776787720835, 0.15404768766186422,
        0.18092266712379396, 0.22913905397832873, 0.3811134424449084, 0.64092467711317, 1.025189661876591, 1.542793146445911, 2.162661375871229, 2.8106282515715515, 3.397864715346302, 3.86315694472026,
        4.1926185098740305, 4.407054116436674, 4.538838388940875, 4.616926524477473, 4.66219037511973, 4.68808567588745, 3.8697264998284835, 4.357694115823135, 5.890262779375336, 7.282842078163311, 0.14464447055865876,
        0.13897960380221125, 0.1401893666176109, 0.14972223870609003, 0.1540518953617961, 0.18092263440190873, 0.2291390719246998, 0.381113442446349, 0.6409246771131698, 1.025189661876591, 1.542793146445911,
        2.162661375871229, 2.8106282515715515, 3.397864715346302, 3.86315694472026, 4.1926185098740305, 4.407054116436674, 4.538838388940875, 4.616926524477473, 4.66219037511973, 4.68808567588745, 4.065188379036357,
        3.9122141993925608, 3.867658565030931, 3.838098484523862, 4.589118572050059, 0.11956337061669114, 0.13399386794592077, 0.14777167372864342, 0.15405407300613805, 0.1809238349280428, 0.22914641078106351,
        0.38111384866595266, 0.6409246746063227, 1.0251896618801497, 1.5427931464459115, 2.162661375871229, 2.8106282515715515, 3.397864715346302, 3.86315694472026, 4.1926185098740305, 4.407054116436674,
        4.538838388940875, 4.616926524477473, 4.66219037511973, 4.68808567588745, 4.270150704416418, 4.26428662627429, 4.1096204167412544, 3.966523390219269, 3.9363151433852432, 3.445386032571074, 0.13093557557101487,
        0.14168479112996873, 0.15395174403876014, 0.18092844311231188, 0.22925808825302518, 0.3811296921085311, 0.6409283708202398, 1.025190190262105, 1.5427931510378232, 2.1626613758788644, 2.8106282515715515,
        3.397864715346302, 3.86315694472026, 4.1926185098740305, 4.407054116436674, 4.538838388940875, 4.616926524477473, 4.66219037511973, 4.68808567588745, 4.939926936012118, 4.685143611414595, 4.668658817221753,
        4.63415077852799, 4.38101531680901, 4.294344838006699, 3.7766267566185743, 0.14599719192442157, 0.1556336326028426, 0.1809803317029663, 0.229842207046216, 0.3812288848918053, 0.6409827108211742,
        1.0252163709542823, 1.542799760508731, 2.162662270121143, 2.8106279940597707, 3.3978647153563193, 3.86315694472026, 4.1926185098740305, 4.407054116436674, 4.538838388940875, 4.616926524477473, 4.66219037511973,
        4.68808567588745, 5.231425877687776, 5.232517678836805, 5.2161286090288685, 5.22727662219242, 4.972534938390165, 4.921704167153003, 4.760536285356352, 3.948116914533193, 0.1832766658446796, 0.18422094296815736,
        0.23290307961018958, 0.3816841330227053, 0.6412149867952702, 1.0253611806455867, 1.5428811349944693, 2.1626956795073218, 2.8106351273104964, 3.3978640239883418, 3.8631569196917663, 4.192618509880665,
        4.407054116436674, 4.538838388940875, 4.616926524477473, 4.66219037511973, 4.68808567588745, 4.608542018089819, 4.58440941155156, 4.587077924645078, 4.565571495913886, 4.51832089084316, 4.455667594128952,
        4.04913025817716, 3.8590881654249776, 3.5817223916114043, 0.7723258066329686, 0.2596285586714099, 0.3844434601017267, 0.6421708975781717, 1.0259094081679538, 1.5432164514012785, 2.1628827805769633,
        2.8107224456792097, 3.3978889351606405, 3.863162445585238, 4.192618637147724, 4.407054065006358, 4.53883838894369, 4.616926524477473, 4.66219037511973, 4.68808567588745, 3.4989601029630313, 3.4968881656406126,
        3.4922132127776964, 3.4840855983756756, 3.4756321981574403, 3.4565375724358423, 3.424676718330506, 3.3832964859435286, 3.280047251131906, 2.8351130035083627, 0.36849020142944516, 0.4078353142312716,
        0.6470877164940978, 1.0280576596824127, 1.5444110143555883, 2.163552025828036, 2.811061172693834, 3.3980378199326946, 3.8632146427794374, 4.19263259653006, 4.40705507567638, 4.5388383338480836,
        4.61692652850694, 4.662190375120707, 4.68808567588745, 0.3846542063217122, 0.3871212746902687, 0.389003506967882, 0.39047296869082043, 0.3876567681283703, 0.3838385265920208, 0.3797597967447745,
        0.3723910221499707, 0.36265668219026426, 0.3598270676643931, 0.3796446519558153, 0.459067402153071, 0.6720426203638665, 1.0375601578767308, 1.5489461668528792, 2.165914300840555, 2.8122267050166148,
        3.398561187832554, 3.8634233318435016, 4.192706996695856, 4.407077095736729, 4.538842700704413, 4.616926748258107, 4.662190231905253, 4.688085677235707, 0.46664093690577635, 0.46670078341733134,
        0.46619757911052706, 0.46585986764322795, 0.4648509692234749, 0.4632132565207436, 0.4618086325162086, 0.46224152426360426, 0.46531283484452374, 0.4735674793273839, 0.4951504482758363, 0.5635689438021628,
        0.7425283444877825, 1.0747950647204458, 1.5671047893807535, 2.1747289409578903, 2.816379797607767, 3.4003547349398024, 3.8641325658581303, 4.192964148928892, 4.407168734887839, 4.5388697721646665,
        4.616934227120982, 4.6621917964159145, 4.688086165954097, 0.7603195623049787, 0.7591010867757201, 0.7570024991563521, 0.7535534090444821, 0.7479966786436528, 0.739479176668303, 0.7291849254167952,
        0.734226078890238, 0.7375675692881168, 0.7423874049357486, 0.7562296768221225, 0.7977888952590833, 0.9194408486013539, 1.189453840702656, 1.6320090367761642, 2.2077399124619497, 2.831631985978329,
        3.40678507788537, 3.8665935866452594, 4.193841007019202, 4.407463881560289, 4.538966955933105, 4.616969089402814, 4.662199940200383, 4.688088022243671]
      total_cost: [29.02435274289557, 26.74706676093212, 26.95622663631049, 25.086663229917722, 18.504475225161293, 3.980402149980074, 3.9265342523223055, 3.4916955748162692, 2.6566909239058556, 2.641359539468868,
        2.609655146972155, 2.600357489481522, 2.7367665294338845, 3.188054322749738, 3.9920779277177365, 4.885633985170216, 5.584234843531947, 6.043682387228399, 6.336056742764271, 6.521959282636562, 6.637888229598419,
        6.708005820906429, 6.749345100617862, 6.7732313723949, 6.786888705320506, 29.130736676622952, 27.188937393944546, 25.750180965430886, 26.020954226590305, 3.003152076889119, 3.595338111134456, 3.8037713367989445,
        3.502475471780955, 2.656750112046118, 2.6413447464249074, 2.609650905716805, 2.60035508948588, 2.736764129434012, 3.188051922749865, 3.992075527717864, 4.8856315851703425, 5.584232443532075, 6.043679987228527,
        6.336054342764398, 6.5219568826366885, 6.637885829598545, 6.708003420906556, 6.749342700617989, 6.773228972395026, 6.786886305320634, 31.645473729238354, 28.981348829805437, 26.413138400353564,
        23.981996850177246, 17.53071905220298, 2.4717345874441774, 3.031338451633191, 3.2004644302973366, 2.6578760779618587, 2.641502241872889, 2.6096556736870067, 2.6003529784645587, 2.7367625073457327,
        3.188050056090281, 3.9920736610512595, 4.88562971850374, 5.584230576865472, 6.043678120561925, 6.336052476097796, 6.521955015970085, 6.637883962931943, 6.708001554239955, 6.749340833951385, 6.773227105728424,
        6.78688443865403, 31.358155567583104, 31.369301432005983, 28.669842268851635, 26.09614341220078, 26.059274718234235, 20.66217144440533, 2.577215146647455, 2.6559879501532238, 2.6639910029054112,
        2.6423930840703718, 2.6098783571001536, 2.6004227605022048, 2.7367752841347306, 3.1880458371838647, 3.992070927315682, 4.885628385180903, 5.584229243531981, 6.043676787228432, 6.336051142764303,
        6.521953682636593, 6.63788262959845, 6.708000220906462, 6.749339500617894, 6.773225772394932, 6.786883105320538, 32.405692316647844, 29.79991853695656, 29.759346440839156, 29.630834486654717, 26.977803380488876,
        26.690269829356083, 22.491891004352595, 2.6819925017662367, 2.669513383433435, 2.644135232739624, 2.6106492181760723, 2.6008211161950108, 2.7369806391237725, 3.188151655224366, 3.9920914545700663,
        4.885628173634597, 5.584224519430106, 6.043675987235238, 6.336050342764279, 6.521952882636569, 6.6378818295984265, 6.707999420906438, 6.74933870061787, 6.7732249723949085, 6.786882305320514, 29.062057822691408,
        29.069982611576606, 29.111683799412035, 29.228074054928086, 26.99063553002314, 27.181032178066832, 26.87426241095341, 22.808950160422736, 2.7901563987355953, 2.647860619704127, 2.612771866935047,
        2.6021792103383947, 2.737850766292154, 3.1886825115906907, 3.992363943485407, 4.885710253484373, 5.584240122085025, 6.043677496300978, 6.336049275806215, 6.521952615973382, 6.637881562931751, 6.707999154239763,
        6.749338433951196, 6.773224705728234, 6.7868820386538395, 25.587603194524426, 25.546434211542994, 25.523025710871625, 25.451858407885755, 25.326801103644087, 25.043910151846294, 22.37568687568739,
        21.79440639365549, 20.74786905582847, 5.262941332467644, 2.62411278219448, 2.6073512956735128, 2.741052236290551, 3.1907291460655665, 3.9935120817624017, 4.886226044232108, 5.584404832584634, 6.043710538963804,
        6.336050088545909, 6.5219542693507755, 6.637879877761124, 6.707999420907861, 6.749338700617869, 6.7732249723949085, 6.786882305320514, 18.38584384852817, 18.36514408542138, 18.327396481332972, 18.287382542116188,
        18.227693102173156, 18.131242300249717, 17.98994337184429, 17.77554176217752, 17.252813080706662, 14.354157694014823, 2.762901713110428, 2.6361636940298916, 2.7538806793021635, 3.1979979584719125,
        3.9975767386166923, 4.888109606167246, 5.585116364001705, 6.043938382161431, 6.336103731861574, 6.52196908799415, 6.637886933849584, 6.707999430797207, 6.749339375670603, 6.773225772395431, 6.786883105320538,
        3.153597530424106, 3.1369392266278333, 3.119081924750409, 3.103158254707768, 3.089544604396174, 3.073076356439775, 3.0150893616060883, 2.972872439705979, 2.9066794565592593, 2.833785643191325, 2.7503631425725854,
        2.700511618418932, 2.798535743421363, 3.22301363897457, 4.011318796123263, 4.894636069685434, 5.587612035509622, 6.044772959046649, 6.336368140228365, 6.522052674321038, 6.637911230521498, 6.708004481079803,
        6.749339697649566, 6.773231847603839, 6.786884439335441, 3.220315310690232, 3.206872289203864, 3.1845634967511542, 3.160360015606245, 3.1372099706659333, 3.110496382943406, 3.077655625772171, 3.037896537583658,
        2.9891792492870275, 2.929766847428988, 2.8591181609900325, 2.8021010113824145, 2.8913615253648524, 3.2896861667794832, 4.051443560428476, 4.91486503757719, 5.596081530091627, 6.047696610873964,
        6.337280136866818, 6.52231524678116, 6.637990270119285, 6.7080347960199855, 6.749343242322028, 6.773231815171448, 6.786885396017312, 3.9219332843594765, 3.9119533244029343, 3.894378692669089, 3.8638374952692685,
        3.811095442618949, 3.7214460136567324, 3.577004006803932, 3.4636924600695416, 3.3687871778254683, 3.270381632949865, 3.163639575246709, 3.0760390461888543, 3.1162611929389312, 3.4567154676926095,
        4.154410583566424, 4.967752830309772, 5.619533037610626, 6.057137168299507, 6.340512537764915, 6.523315214450238, 6.638294916033726, 6.708122984694073, 6.749380547648846, 6.773249294126104, 6.786895171685061]
    train:
      episodes: 500
      velocity_rmse_mm_s: [468.74146068419844, 504.90468699674756, 501.4373969998737, 405.72186144548965, 232.5193821877811, 124.71032839572588, 94.21839078126304, 52.575766398174856, 22.085282370191948,
        12.408798694892242, 11.929455554642324, 11.498191437012785, 10.848828755265322, 9.90174384641665, 8.625885871300165, 7.09284486519269, 5.476128462586715, 3.9932503731403646, 2.7805302813777235,
        1.8800007430206676, 1.314272026397966, 1.002004673516908, 0.8505404963249732, 0.7877912270382185, 0.7655848283819944, 322.79520202073917, 334.13580420483567, 363.5366102298718, 311.2890222355919,
        192.8569590200831, 117.66458321987677, 90.68356871928101, 51.57156231314933, 22.327923112842107, 12.40953019378153, 11.929451292335871, 11.498191486409556, 10.84882875526532, 9.90174384641665, 8.625885871300165,
        7.09284486519269, 5.476128462586715, 3.9932503731403646, 2.7805302813777235, 1.8800007430206676, 1.314272026397966, 1.002004673516908, 0.8505404963249732, 0.7877912270382185, 0.7655848283819944,
        213.20731066013582, 209.31295675135837, 205.76030053187367, 192.54327963441258, 108.48854302539473, 48.52547702156432, 46.56829682299134, 42.81778679392799, 22.39167131221441, 12.394299664913154,
        11.928331525480038, 11.498156663470539, 10.84883045095736, 9.90174385778738, 8.625885871300165, 7.09284486519269, 5.476128462586715, 3.9932503731403646, 2.7805302813777235, 1.8800007430206676, 1.314272026397966,
        1.002004673516908, 0.8505404963249732, 0.7877912270382185, 0.7655848283819944, 168.30166989165005, 167.13364840444288, 163.05811975126275, 155.40463823301187, 140.7075495341962, 83.77813856772006,
        15.11868757289268, 13.644323921435166, 12.813006231504126, 12.210413864520184, 11.92166677741493, 11.49679331029763, 10.848714559004867, 9.901737822605227, 8.625887643865763, 7.09284486517085, 5.476128462586714,
        3.9932503731403646, 2.7805302813777235, 1.8800007430206676, 1.314272026397966, 1.002004673516908, 0.8505404963249732, 0.7877912270382185, 0.7655848283819944, 141.7260906053582, 141.25332312479773,
        139.47258073397356, 136.0816747031729, 129.0890049720275, 114.03991006143045, 79.02061558454184, 13.44847668964407, 12.468794323272357, 12.216294236074685, 11.92482458538115, 11.497633206281149,
        10.848935086625659, 9.901789234295176, 8.625888656402584, 7.092842710003927, 5.47612774766734, 3.99325037311596, 2.7805302813777226, 1.8800007430206676, 1.314272026397966, 1.002004673516908, 0.8505404963249732,
        0.7877912270382185, 0.7655848283819944, 117.31120322527582, 116.38392089061033, 115.11152959328953, 113.66306112721634, 110.30865068186746, 105.15416209268162, 94.30671051228461, 68.92312302723757,
        22.219914165556997, 12.378904874624643, 11.974130800977845, 11.517375695236742, 10.85700982835066, 9.904370233889168, 8.626359871502533, 7.0929161716584375, 5.476105343525665, 3.9932507312694647,
        2.780529368559104, 1.8800007430036265, 1.3142720263979664, 1.002004673516908, 0.8505404963249732, 0.7877912270382185, 0.7655848283819944, 88.22382203690604, 87.75888065874535, 87.17238102422067,
        85.85310749048314, 84.0002199793314, 80.75519811828757, 74.94488757821715, 66.09998490980152, 47.25308478254666, 23.358980743427004, 12.819798157293102, 11.603746680280238, 10.890982272555409, 9.91784564440807,
        8.630507618589776, 7.094217526249455, 5.476214867752701, 3.9932410231206283, 2.7805278351293747, 1.8799999370204106, 1.314272358152984, 1.0020046735109625, 0.850540496324973, 0.7877912270382185,
        0.7655848283819944, 52.70857517539876, 52.51231528887383, 52.00010224263125, 51.59911599230263, 50.937283626502804, 49.564750399121884, 47.61616909889127, 43.517621437374665, 37.52360175604027,
        27.692976061937504, 17.739517932290443, 12.61732256255108, 11.024626624989468, 9.96571692308127, 8.64622206380056, 7.098925640092518, 5.477461298004989, 3.993470324525028, 2.7805331349999443, 1.8800041399075795,
        1.3142803871721205, 1.0020069220344583, 0.8505406341421106, 0.7877912270370309, 0.7655848283819945, 27.504573525571367, 27.529647942673332, 27.396451640352943, 27.280149957041644, 27.00211353838159,
        26.240406621593323, 25.322568773331117, 23.84528981344623, 22.027381302860608, 19.734236711495626, 16.556740739037032, 13.4891483989889, 11.473460548723946, 10.08246867461723, 8.689767132523558,
        7.112909944636714, 5.481950671349067, 3.9949044877063495, 2.7809341435358856, 1.8800820548936243, 1.3142876234311882, 1.002010137651705, 0.8505296899831972, 0.787792237734791, 0.765584844892754,
        17.575076922445966, 17.548690824785695, 17.502422423762376, 17.425858607429248, 17.294779836181508, 17.075986901068738, 16.776784500007118, 16.236760356791876, 15.468227413414057, 14.650034994644946,
        13.691285380571902, 12.50942649401487, 11.405989919028725, 10.158448149400849, 8.739389926346439, 7.141390342837436, 5.492150375370989, 3.99888402913224, 2.782423452689408, 1.8806334690530853, 1.3144974824728013,
        1.0020594169091617, 0.8505552176519359, 0.7877915907526568, 0.7655858515286718, 14.854158218152081, 14.843856934980447, 14.825584571178153, 14.793861112744619, 14.739272509285566, 14.642259061478176,
        14.478346229560689, 14.188078530722107, 13.752641959200023, 13.23033790294449, 12.62171286787057, 11.913262829084347, 11.069324846441042, 10.006367618858643, 8.68101591543024, 7.1265534762861265,
        5.494795663796854, 4.003688645101834, 2.785626095923882, 1.882307660162687, 1.3153137307845193, 1.0024098307366904, 0.8506939310976275, 0.7878283598808661, 0.7655884099296678]
      force_violation_rms_kN: [5.056246239413085, 6.224332802137163, 6.911421998858069, 6.127005627699383, 4.2037574963613595, 2.982852653609863, 2.4698911240525647, 1.6759625714422641, 0.803442728890733,
        0.2977816509622007, 0.4103816225680597, 0.6515461898155112, 1.06689590025641, 1.721088064413302, 2.6606807311554106, 3.8768339030983645, 5.275139370016029, 6.712821270315662, 7.996447698975914,
        8.869357692161442, 9.43999896514057, 9.805441437559576, 10.017259445238036, 10.139630188840172, 10.209516518397773, 3.264657828965895, 3.4482345604477347, 4.047864255573339, 4.157351668445482, 3.527084061698883,
        2.7685761568062905, 2.3842185008927212, 1.6266355419878655, 0.8095058846931243, 0.29783631138099737, 0.4103817697620943, 0.6515461892082202, 1.0668959002564102, 1.721088064413302, 2.6606807311554106,
        3.8768339030983645, 5.275139370016029, 6.712821270315662, 7.996447698975914, 8.869357692161442, 9.43999896514057, 9.805441437559576, 10.017259445238036, 10.139630188840172, 10.209516518397773, 2.7402388481094,
        2.663152324604104, 2.5605621566556125, 2.2598141207380733, 1.2758358294833283, 1.023368743906063, 1.389183515975727, 1.3282611321177866, 0.7124529530499328, 0.29641815100442637, 0.4103417614595446,
        0.6515460631354233, 1.0668957940789985, 1.7210880636482417, 2.6606807311554106, 3.8768339030983645, 5.275139370016029, 6.712821270315662, 7.996447698975914, 8.869357692161442, 9.43999896514057,
        9.805441437559576, 10.017259445238036, 10.139630188840172, 10.209516518397773, 2.8819270667919925, 2.8399077118052447, 2.7262358827537945, 2.567211811843926, 2.285983290536857, 1.274018516896208,
        0.2123076418816096, 0.21947687220099563, 0.24078107489925266, 0.2809897736124689, 0.41022400373879436, 0.6515708522871168, 1.066915580479477, 1.7210904603448984, 2.6606809948729397, 3.8768339031177774,
        5.275139370016029, 6.712821270315662, 7.996447698975914, 8.869357692161442, 9.43999896514057, 9.805441437559576, 10.017259445238036, 10.139630188840172, 10.209516518397773, 3.639062560141333, 3.6125194151100772,
        3.53712118962753, 3.408159048425377, 3.169976574300537, 2.7503855923700407, 1.8607322988024557, 0.2173288048021698, 0.22190512533919166, 0.2832901173641187, 0.4111898056220787, 0.6520821083474356,
        1.067226963702405, 1.7212352438710452, 2.6607174047354816, 3.876837422301204, 5.275139347206438, 6.712821270341054, 7.9964476989759135, 8.869357692161442, 9.43999896514057, 9.805441437559576, 10.017259445238036,
        10.139630188840172, 10.209516518397773, 4.334203821649261, 4.324070743292368, 4.282410648269755, 4.220080122245138, 4.098141642706208, 3.940410745805598, 3.5597042615648817, 2.658276894811508, 0.7432316432865519,
        0.29994760627499245, 0.4169906897514281, 0.6546608201622768, 1.0687120094211646, 1.7221326993608976, 2.6611806095026087, 3.8770160257202315, 5.275175861080685, 6.712824069015979, 7.996447798350958,
        8.869357692178825, 9.43999896514057, 9.805441437559576, 10.017259445238036, 10.139630188840172, 10.209516518397773, 4.767228186189411, 4.754125327978908, 4.744323312726675, 4.711961060841191, 4.646340856317505,
        4.527011344819487, 4.265012351380902, 3.8456052746233262, 2.8496322612614704, 1.3774804437090078, 0.5879869483630633, 0.6695202312963284, 1.0751025550657247, 1.7255677873268123, 2.6630909888861316,
        3.8781553930338992, 5.275629591968088, 6.712980338374997, 7.9964773353918375, 8.86935920456794, 9.439999012190116, 9.80544143756687, 10.017259445238036, 10.139630188840172, 10.209516518397773, 4.382601943368574,
        4.368715353395543, 4.3265933605866795, 4.310053697819503, 4.309550463475991, 4.246360267562174, 4.127473289581335, 3.808044398628098, 3.30839289728446, 2.3873408799690985, 1.3944877521966075, 0.9429776916545923,
        1.1162731652619202, 1.74077194714395, 2.670021409508638, 3.8820903265344513, 5.277440084120765, 6.713867891807929, 7.996840369812406, 8.869456054374275, 9.440014017038811, 9.805442068878435, 10.017259417800947,
        10.139630188842641, 10.209516518397773, 3.015454568919148, 3.033055227434995, 3.017188522099225, 3.018667828535452, 2.9987986874476507, 2.9098503269576312, 2.8296427542140483, 2.6751927270796454,
        2.43186642739503, 2.1065011593282326, 1.674700303097239, 1.321654715854941, 1.3293734509681832, 1.8034462554244397, 2.697539557056779, 3.894920246049603, 5.283512277455995, 6.716931412356076, 7.998274875846592,
        8.86999989018184, 9.440187559966514, 9.80548164023621, 10.017264584510093, 10.139630418036225, 10.209516526854538, 1.7682590232835926, 1.7665016924355703, 1.76382322238298, 1.7520158847415013, 1.7431750549070957,
        1.7296342899463755, 1.7105357615993741, 1.6747220934014042, 1.6130793231394993, 1.5373740155069313, 1.4519767932681849, 1.3799556123900627, 1.5414353167589208, 1.9684196818033477, 2.783112083591971,
        3.9390376359582624, 5.304007899455435, 6.727012029066206, 8.002990092633448, 8.871866479388911, 9.440869541987217, 9.805706964562352, 10.017327396930625, 10.139644106666582, 10.209518303133244,
        1.7963525696165448, 1.7956956189961493, 1.7946396815538461, 1.7920563840353778, 1.7890081777060258, 1.7836958652374801, 1.77541083046747, 1.7650132018540232, 1.7562654479280577, 1.7415393829440244,
        1.7377687336038514, 1.7773255525351337, 1.9308185576868442, 2.302988862635485, 3.006156347881714, 4.068188256997801, 5.371981684704066, 6.760444298565623, 8.018401689444184, 8.877931756283502, 9.443097937803014,
        9.806474114177876, 10.017575981133433, 10.139720471841429, 10.209539089050237]
      total_cost: [22.44925231332935, 21.842351830857314, 20.075432784570243, 17.239162350059548, 11.557629839416235, 7.9049855193612455, 6.967744002381754, 6.2301245883918135, 5.624413208657122, 5.4197720301887475,
        5.325179142641508, 5.262052977117324, 5.3119546296180715, 5.560561277561108, 5.967005899824678, 6.349579316776233, 6.524366406466357, 6.441293216553378, 6.174345016044705, 5.87524639127892, 5.693610621193322,
        5.626041064473397, 5.614901167158074, 5.621298390478375, 5.629635591965489, 21.906997886850753, 21.029132669002408, 19.759951060578484, 15.615974741093638, 9.904518627831386, 7.619592698188156,
        6.738155462987828, 6.173396104607999, 5.624035373645111, 5.419686680028806, 5.325177852560952, 5.262049497326829, 5.311951019231808, 5.5605576701279, 5.967002296567865, 6.3495757164842255, 6.524362806466547,
        6.441289616553563, 6.174341416044892, 5.875242791279109, 5.693607021193517, 5.626037464473583, 5.614897567158267, 5.621294790478563, 5.629631991965687, 21.308422802919317, 20.69354314450732, 20.00749490095559,
        18.650656692657705, 10.983495147724852, 6.032182825679607, 5.51225040604607, 5.768204678614289, 5.587136015692007, 5.4148548161982415, 5.324567386268233, 5.26200936390028, 5.311946753252547, 5.560554874411215,
        5.966999494034744, 6.349572916257052, 6.5243600064666385, 6.441286816553653, 6.174338616044997, 5.875239991279207, 5.69360422119361, 5.62603466447368, 5.614894767158355, 5.62129199047866, 5.629629191965777,
        21.30694152574443, 21.115998152446593, 20.705892162727757, 19.92656798592208, 18.602155148409878, 12.924113092785415, 5.362606561864405, 5.2982191113480015, 5.432548285303567, 5.402946830965408,
        5.319761691790941, 5.260539832454674, 5.311721569446706, 5.5605453386770725, 5.967000786121703, 6.349570916092911, 6.524358006466399, 6.441284816553418, 6.174336616044757, 5.87523799127897, 5.693602221193375,
        5.626032664473439, 5.6148927671581195, 5.621289990478424, 5.629627191965537, 21.702462431863754, 21.628245729196042, 21.449747319559396, 21.057888176508545, 20.35052123857912, 18.99054794891634,
        15.113511838290679, 5.593631539838635, 5.4763889895448905, 5.4003439923212255, 5.315559816498492, 5.257279488950202, 5.310185563698037, 5.56015300339328, 5.966952831151762, 6.349564203103196, 6.524355530824461,
        6.441283616549236, 6.17433541604472, 5.875236791278935, 5.693601021193339, 5.626031464473403, 5.614891567158082, 5.621288790478388, 5.6296259919655, 21.406820332654245, 21.316076246888095, 21.134037515228695,
        20.947245282886332, 20.552559731051943, 19.91594194377269, 18.561210342015038, 15.18609885016946, 7.3032247282733085, 5.41796446163725, 5.320740705814295, 5.258231077626141, 5.309828128120326, 5.559685459593924,
        5.966743128672656, 6.349506215198263, 6.524347158383328, 6.44128596129534, 6.174334293068905, 5.875236391273239, 5.69360062119333, 5.626031064473397, 5.6148911671580715, 5.621288390478374, 5.629625591965495,
        19.489267368609333, 19.412532206913948, 19.38510885847695, 19.22910081435137, 18.937100871733616, 18.43038568701458, 17.46441008496717, 16.093611746505612, 12.578512402504568, 7.359572579807315,
        5.365678311767345, 5.265438326646561, 5.31423926497336, 5.561640044826571, 5.96744567297825, 6.349654122782488, 6.52441544171017, 6.4413042149691035, 6.1743371782995755, 5.875236108500503, 5.693601780968051,
        5.626031464472551, 5.614891567158082, 5.621288790478388, 5.6296259919655, 14.586730629889843, 14.541677909028378, 14.424673512009202, 14.347608117344903, 14.258969444759256, 14.001729763639874,
        13.578642327690687, 12.59453044872772, 11.109885178177334, 8.744217218675068, 6.44110814088398, 5.3940862712405275, 5.333572694223706, 5.57090010293616, 5.971345685698318, 6.351142232264574, 6.525033388484847,
        6.441521732269116, 6.174401649621043, 5.875259361392455, 5.693607535572516, 5.626031284203456, 5.614892646691964, 5.621289990478578, 5.629627191965537, 9.582380676646167, 9.566261998811918, 9.518568055533267,
        9.465230891648366, 9.381530391810221, 9.191236039473289, 8.947062101767685, 8.5826419376671, 8.048218423571114, 7.482717464282786, 6.619896540372155, 5.78625372386534, 5.451790205818947, 5.6022967712524,
        5.9849637855861175, 6.356411242553685, 6.5273242938362666, 6.442492444483108, 6.174761408941439, 5.8753700702901615, 5.6936429874797225, 5.626046250978699, 5.614892932184153, 5.621290883593308,
        5.629629151513444, 7.273347457135986, 7.263727828577463, 7.246491602541238, 7.218595277497946, 7.176724672654543, 7.106075718109105, 7.013015193118971, 6.884241996053278, 6.699341732400742, 6.461768639992254,
        6.13774425565693, 5.76299454549343, 5.596115215327382, 5.68256502734988, 6.025261592058547, 6.3735507553053035, 6.533896028651793, 6.445459662434108, 6.175970169614456, 5.8758399393993574, 5.693819260478448,
        5.626098693434227, 5.614913256755484, 5.621299549781655, 5.629633295925111, 6.669629494014115, 6.666254251120528, 6.6603011531601135, 6.649914551759084, 6.632343076828373, 6.602473182140564, 6.554981090927807,
        6.484626717141248, 6.386000516913189, 6.247783418362432, 6.075754480227454, 5.8915894736583745, 5.765794260295758, 5.818769606381322, 6.106412127047845, 6.415174365295869, 6.550946080595704, 6.452676770378954,
        6.179248844549996, 5.877256380651657, 5.694417496075888, 5.626320139741711, 5.6149923318859125, 5.621320380501804, 5.629642313659272]
