# oracle_const on the test suite: the best constant of a 11 x 25 log grid over the wide range, per episode, in hindsight.
# Produced by: python -m hydro_env.tools.oracle_tables --suite test --out configs/oracle_const_test.yaml (1456 s wall). Not a policy: the 100 of the score.
# front: every grid point's mean metrics per scenario (the constant front).
command: python -m hydro_env.tools.oracle_tables --suite test --out configs/oracle_const_test.yaml
suite: test
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: quadratic
  w_a: 0.0
  sensor_noise: true
mean_total_cost: 10.940303032618981
episodes:
- scenario: paper_fig7
  seed: 100
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.04378013899188607
- scenario: paper_fig7
  seed: 101
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 0.04104502882669475
- scenario: paper_fig7
  seed: 102
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.0563308297676829
- scenario: paper_fig7
  seed: 103
  m_c: 100000.0
  b_c: 1000000.0
  total_cost: 0.0493245599154999
- scenario: paper_fig11
  seed: 100
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 2.105314875524744
- scenario: paper_fig11
  seed: 101
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 2.1123415181609317
- scenario: paper_fig11
  seed: 102
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 2.1293594996645395
- scenario: paper_fig11
  seed: 103
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 2.0914719614888044
- scenario: paper_fig12
  seed: 100
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 10.422620232785714
- scenario: paper_fig12
  seed: 101
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 10.476399329946823
- scenario: paper_fig12
  seed: 102
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 10.477055939264377
- scenario: paper_fig12
  seed: 103
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 10.395099703441053
- scenario: paper_fig13
  seed: 100
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 1.9152489767725431
- scenario: paper_fig13
  seed: 101
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 1.9186550003312781
- scenario: paper_fig13
  seed: 102
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 1.919298853212953
- scenario: paper_fig13
  seed: 103
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 1.915075699670735
- scenario: paper_fig14
  seed: 100
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 3.378362374645481
- scenario: paper_fig14
  seed: 101
  m_c: 1.0
  b_c: 100000.0
  total_cost: 3.3736834596477068
- scenario: paper_fig14
  seed: 102
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.385918766879312
- scenario: paper_fig14
  seed: 103
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 3.366839840900447
- scenario: train
  seed: 10000
  m_c: 10.0
  b_c: 100000.0
  total_cost: 10.134954751997633
- scenario: train
  seed: 10001
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 24.987962891487424
- scenario: train
  seed: 10002
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 6.63972663656942
- scenario: train
  seed: 10003
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 3.035892963548531
- scenario: train
  seed: 10004
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 0.23986945794173856
- scenario: train
  seed: 10005
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.027224483044181444
- scenario: train
  seed: 10006
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 41.12512259939712
- scenario: train
  seed: 10007
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 7.631038228666896
- scenario: train
  seed: 10008
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 6.817792747551818
- scenario: train
  seed: 10009
  m_c: 100.0
  b_c: 100000.0
  total_cost: 1.8625731190962382
- scenario: train
  seed: 10010
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 25.765607433253038
- scenario: train
  seed: 10011
  m_c: 1000.0
  b_c: 10000000.0
  total_cost: 19.665993845304058
- scenario: train
  seed: 10012
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 8.368839925382384
- scenario: train
  seed: 10013
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 0.025383432958469294
- scenario: train
  seed: 10014
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.008362556182342612
- scenario: train
  seed: 10015
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 16.834662411997083
- scenario: train
  seed: 10016
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 0.11026807497431354
- scenario: train
  seed: 10017
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 12.105252379050013
- scenario: train
  seed: 10018
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.711070511279592
- scenario: train
  seed: 10019
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.08305834117559133
- scenario: train
  seed: 10020
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.015826854262481965
- scenario: train
  seed: 10021
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.040733374282293164
- scenario: train
  seed: 10022
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 2.3735039564682014
- scenario: train
  seed: 10023
  m_c: 3.1622776601683795
  b_c: 100000.0
  total_cost: 15.833604764609063
- scenario: train
  seed: 10024
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 13.72630528710306
- scenario: train
  seed: 10025
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.037311129691871
- scenario: train
  seed: 10026
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 2.268337641880538
- scenario: train
  seed: 10027
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.31241737946030856
- scenario: train
  seed: 10028
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.015425816900735462
- scenario: train
  seed: 10029
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.008217694202188016
- scenario: train
  seed: 10030
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 8.587571153444244
- scenario: train
  seed: 10031
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.02568155681666931
- scenario: train
  seed: 10032
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  total_cost: 1.005454768864075
- scenario: train
  seed: 10033
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 0.010647884619046363
- scenario: train
  seed: 10034
  m_c: 100.0
  b_c: 100000.0
  total_cost: 4.832886972371897
- scenario: train
  seed: 10035
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 34.50193742537279
- scenario: train
  seed: 10036
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 7.5932876545346035
- scenario: train
  seed: 10037
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 26.913255750266927
- scenario: train
  seed: 10038
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 1.4304954302712132
- scenario: train
  seed: 10039
  m_c: 31622.776601683792
  b_c: 10000000.0
  total_cost: 0.08240203406075593
- scenario: train
  seed: 10040
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 47.55116843697093
- scenario: train
  seed: 10041
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 7.21047702194468
- scenario: train
  seed: 10042
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 4.49711959089682
- scenario: train
  seed: 10043
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 55.78414926496189
- scenario: train
  seed: 10044
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 6.4735845452831855
- scenario: train
  seed: 10045
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 27.12293739350473
- scenario: train
  seed: 10046
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 0.772977253797019
- scenario: train
  seed: 10047
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 2.726847094937532
- scenario: train
  seed: 10048
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 5.925183727561281
- scenario: train
  seed: 10049
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.3090379310872517
- scenario: train
  seed: 10050
  m_c: 100000.0
  b_c: 3162277.6601683795
  total_cost: 35.36372646737538
- scenario: train
  seed: 10051
  m_c: 316.22776601683796
  b_c: 562341.3251903491
  total_cost: 0.06991655519711301
- scenario: train
  seed: 10052
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 0.8445517370332445
- scenario: train
  seed: 10053
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 15.466482526908482
- scenario: train
  seed: 10054
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 4.873663128385844
- scenario: train
  seed: 10055
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 0.05823228685819075
- scenario: train
  seed: 10056
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 0.3340809028450922
- scenario: train
  seed: 10057
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 1.884455777915003
- scenario: train
  seed: 10058
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 4.100111204780349
- scenario: train
  seed: 10059
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 3.0612748957284435
- scenario: train
  seed: 10060
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 0.11503527637901231
- scenario: train
  seed: 10061
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 1.285485107476503
- scenario: train
  seed: 10062
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 16.044295734675888
- scenario: train
  seed: 10063
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.09318923108105306
- scenario: train
  seed: 10064
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.6343874785862953
- scenario: train
  seed: 10065
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.06842269336723687
- scenario: train
  seed: 10066
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 13.767927951423589
- scenario: train
  seed: 10067
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 23.324169476412184
- scenario: train
  seed: 10068
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.8088198265019066
- scenario: train
  seed: 10069
  m_c: 100000.0
  b_c: 10000000.0
  total_cost: 47.60368946629879
- scenario: train
  seed: 10070
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.011381834501633322
- scenario: train
  seed: 10071
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.42200922294672477
- scenario: train
  seed: 10072
  m_c: 3.1622776601683795
  b_c: 100000.0
  total_cost: 2.38193081171851
- scenario: train
  seed: 10073
  m_c: 1000.0
  b_c: 10000000.0
  total_cost: 50.105496055691866
- scenario: train
  seed: 10074
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.6446931792612656
- scenario: train
  seed: 10075
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 0.04227527210434437
- scenario: train
  seed: 10076
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 3.0741698935173125
- scenario: train
  seed: 10077
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 41.78798599040231
- scenario: train
  seed: 10078
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 66.79517242389306
- scenario: train
  seed: 10079
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.011403683269690958
- scenario: train
  seed: 10080
  m_c: 10.0
  b_c: 31622.776601683792
  total_cost: 0.04008586130334187
- scenario: train
  seed: 10081
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 4.875211873182042
- scenario: train
  seed: 10082
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 22.983143141126455
- scenario: train
  seed: 10083
  m_c: 10.0
  b_c: 100000.0
  total_cost: 5.876474433158309
- scenario: train
  seed: 10084
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.008570448775352226
- scenario: train
  seed: 10085
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.02766754811052067
- scenario: train
  seed: 10086
  m_c: 100.0
  b_c: 100000.0
  total_cost: 6.149288295581159
- scenario: train
  seed: 10087
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.04659571322927991
- scenario: train
  seed: 10088
  m_c: 316.22776601683796
  b_c: 562341.3251903491
  total_cost: 10.703584989403838
- scenario: train
  seed: 10089
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 0.020038801951248235
- scenario: train
  seed: 10090
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 3.3823130693570564
- scenario: train
  seed: 10091
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.12483119475964212
- scenario: train
  seed: 10092
  m_c: 10000.0
  b_c: 5623413.251903491
  total_cost: 0.3889662488608282
- scenario: train
  seed: 10093
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 37.15154086592485
- scenario: train
  seed: 10094
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 0.1066970374121579
- scenario: train
  seed: 10095
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 20.536493398567796
- scenario: train
  seed: 10096
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 12.17763968980166
- scenario: train
  seed: 10097
  m_c: 1000.0
  b_c: 10000000.0
  total_cost: 0.20672073290017862
- scenario: train
  seed: 10098
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 7.895742976865241
- scenario: train
  seed: 10099
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 12.727199842206634
- scenario: train
  seed: 10100
  m_c: 1.0
  b_c: 10000000.0
  total_cost: 50.2638544140672
- scenario: train
  seed: 10101
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 0.045096842850423126
- scenario: train
  seed: 10102
  m_c: 100.0
  b_c: 100000.0
  total_cost: 7.458166461118172
- scenario: train
  seed: 10103
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 3.303303386586845
- scenario: train
  seed: 10104
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 14.894671734111983
- scenario: train
  seed: 10105
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.11771959910657057
- scenario: train
  seed: 10106
  m_c: 3.1622776601683795
  b_c: 100000.0
  total_cost: 9.21911669145885
- scenario: train
  seed: 10107
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 32.899256019542584
- scenario: train
  seed: 10108
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 3.715634010338165
- scenario: train
  seed: 10109
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 14.291667120974443
- scenario: train
  seed: 10110
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.031232357333824505
- scenario: train
  seed: 10111
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 0.09144285495135722
- scenario: train
  seed: 10112
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 44.08649498238655
- scenario: train
  seed: 10113
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 7.747412957350942
- scenario: train
  seed: 10114
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.02110210658698683
- scenario: train
  seed: 10115
  m_c: 1.0
  b_c: 10000000.0
  total_cost: 17.244460546202358
- scenario: train
  seed: 10116
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 7.436788049630147
- scenario: train
  seed: 10117
  m_c: 1.0
  b_c: 17782794.100389227
  total_cost: 0.861203206750773
- scenario: train
  seed: 10118
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 10.973007328383225
- scenario: train
  seed: 10119
  m_c: 31.622776601683793
  b_c: 31622.776601683792
  total_cost: 8.084885685816
- scenario: train
  seed: 10120
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 2.6354860539334055
- scenario: train
  seed: 10121
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 0.3740377697629912
- scenario: train
  seed: 10122
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 23.117533063377696
- scenario: train
  seed: 10123
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 0.3222171087379586
- scenario: train
  seed: 10124
  m_c: 1.0
  b_c: 100000.0
  total_cost: 114.78736086588445
- scenario: train
  seed: 10125
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 0.2059871657580279
- scenario: train
  seed: 10126
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.44466084051937516
- scenario: train
  seed: 10127
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 0.10830522148804603
- scenario: train
  seed: 10128
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 27.145099427043696
- scenario: train
  seed: 10129
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 8.704909824526725
- scenario: train
  seed: 10130
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 8.029118174686314
- scenario: train
  seed: 10131
  m_c: 100000.0
  b_c: 316227.7660168379
  total_cost: 0.375268390450351
- scenario: train
  seed: 10132
  m_c: 316.22776601683796
  b_c: 562341.3251903491
  total_cost: 0.06905291490854834
- scenario: train
  seed: 10133
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 12.018195657115383
- scenario: train
  seed: 10134
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.019056793507090882
- scenario: train
  seed: 10135
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 24.81775651801469
- scenario: train
  seed: 10136
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.05177629995639209
- scenario: train
  seed: 10137
  m_c: 31622.776601683792
  b_c: 100.0
  total_cost: 0.4194750638462107
- scenario: train
  seed: 10138
  m_c: 316.22776601683796
  b_c: 5623413.251903491
  total_cost: 0.04237352642606995
- scenario: train
  seed: 10139
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 1.1053503288629096
- scenario: train
  seed: 10140
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 4.279005595603578
- scenario: train
  seed: 10141
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 10.326169273426544
- scenario: train
  seed: 10142
  m_c: 316.22776601683796
  b_c: 10000000.0
  total_cost: 12.886585037612381
- scenario: train
  seed: 10143
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.16969722045502397
- scenario: train
  seed: 10144
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.016214986487692158
- scenario: train
  seed: 10145
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 16.78638234475912
- scenario: train
  seed: 10146
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 15.03227197864321
- scenario: train
  seed: 10147
  m_c: 31.622776601683793
  b_c: 1000000.0
  total_cost: 21.030314496427515
- scenario: train
  seed: 10148
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 17.08568271173452
- scenario: train
  seed: 10149
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 5.237472481875816
- scenario: train
  seed: 10150
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 2.7035474348023114
- scenario: train
  seed: 10151
  m_c: 1000.0
  b_c: 100.0
  total_cost: 0.06650998321635515
- scenario: train
  seed: 10152
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.027116485624370718
- scenario: train
  seed: 10153
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 7.635709694387032
- scenario: train
  seed: 10154
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 32.94022410319923
- scenario: train
  seed: 10155
  m_c: 3.1622776601683795
  b_c: 100000.0
  total_cost: 42.2988463416184
- scenario: train
  seed: 10156
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 0.012587730892982764
- scenario: train
  seed: 10157
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 13.935646407517215
- scenario: train
  seed: 10158
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 8.278837820939122
- scenario: train
  seed: 10159
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.017855986438354263
- scenario: train
  seed: 10160
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 4.079370389043528
- scenario: train
  seed: 10161
  m_c: 1.0
  b_c: 17782794.100389227
  total_cost: 51.619934512273254
- scenario: train
  seed: 10162
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 6.20734978514582
- scenario: train
  seed: 10163
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 29.961142117366098
- scenario: train
  seed: 10164
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 0.05093563856695164
- scenario: train
  seed: 10165
  m_c: 3162.2776601683795
  b_c: 31622776.60168379
  total_cost: 0.093744028386085
- scenario: train
  seed: 10166
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 24.30651132198761
- scenario: train
  seed: 10167
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 3.6453407176612536
- scenario: train
  seed: 10168
  m_c: 100.0
  b_c: 100000.0
  total_cost: 2.7775355530735975
- scenario: train
  seed: 10169
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 14.57770350478202
- scenario: train
  seed: 10170
  m_c: 10.0
  b_c: 100000.0
  total_cost: 9.226718732250662
- scenario: train
  seed: 10171
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.036909512127894076
- scenario: train
  seed: 10172
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 21.543322974859322
- scenario: train
  seed: 10173
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 10.774631714515005
- scenario: train
  seed: 10174
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 10.622102502287968
- scenario: train
  seed: 10175
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 29.122283143119446
- scenario: train
  seed: 10176
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 0.1932674875532545
- scenario: train
  seed: 10177
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.014840382768226508
- scenario: train
  seed: 10178
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 21.267057851828646
- scenario: train
  seed: 10179
  m_c: 10000.0
  b_c: 17782794.100389227
  total_cost: 49.36280675799309
- scenario: train
  seed: 10180
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 15.873950768571921
- scenario: train
  seed: 10181
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.01797516971278853
- scenario: train
  seed: 10182
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 38.076070087898735
- scenario: train
  seed: 10183
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.21934932622968936
- scenario: train
  seed: 10184
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.21099720232876829
- scenario: train
  seed: 10185
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 0.03609573453020172
- scenario: train
  seed: 10186
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.13687616626402938
- scenario: train
  seed: 10187
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 21.933315461229242
- scenario: train
  seed: 10188
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.40471722386565384
- scenario: train
  seed: 10189
  m_c: 316.22776601683796
  b_c: 100000.0
  total_cost: 17.07407161413906
- scenario: train
  seed: 10190
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 87.78352699742686
- scenario: train
  seed: 10191
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 11.516006228047
- scenario: train
  seed: 10192
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 3.311871602751054
- scenario: train
  seed: 10193
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 4.029012660604471
- scenario: train
  seed: 10194
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 1.9462277179678105
- scenario: train
  seed: 10195
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 0.08147966744590952
- scenario: train
  seed: 10196
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 0.14609892198892552
- scenario: train
  seed: 10197
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 1.4192410284356243
- scenario: train
  seed: 10198
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.028131256764458365
- scenario: train
  seed: 10199
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 15.376117670055141
- scenario: train
  seed: 10200
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 0.10307686007486178
- scenario: train
  seed: 10201
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.8463143092188906
- scenario: train
  seed: 10202
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 11.005070815829319
- scenario: train
  seed: 10203
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.1070196296186129
- scenario: train
  seed: 10204
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 3.256116713872665
- scenario: train
  seed: 10205
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 20.76822968407932
- scenario: train
  seed: 10206
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 19.430794700486477
- scenario: train
  seed: 10207
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 31.53054968527949
- scenario: train
  seed: 10208
  m_c: 1.0
  b_c: 100000.0
  total_cost: 13.956256783965436
- scenario: train
  seed: 10209
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 35.87799761751947
- scenario: train
  seed: 10210
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 51.59228563137808
- scenario: train
  seed: 10211
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 8.7292587872743
- scenario: train
  seed: 10212
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 28.912782864089323
- scenario: train
  seed: 10213
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.8785052196773715
- scenario: train
  seed: 10214
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.36498564098256137
- scenario: train
  seed: 10215
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.2880541145321901
- scenario: train
  seed: 10216
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 23.041030879150732
- scenario: train
  seed: 10217
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 0.47918694743261764
- scenario: train
  seed: 10218
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.546445000957903
- scenario: train
  seed: 10219
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 2.85685738070332
- scenario: train
  seed: 10220
  m_c: 3.1622776601683795
  b_c: 100000.0
  total_cost: 11.852632847064104
- scenario: train
  seed: 10221
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 6.254152534634014
- scenario: train
  seed: 10222
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 7.611531904378617
- scenario: train
  seed: 10223
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.010010177583248413
- scenario: train
  seed: 10224
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 3.4237011570202416
- scenario: train
  seed: 10225
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 32.45445882535551
- scenario: train
  seed: 10226
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.01951369662190311
- scenario: train
  seed: 10227
  m_c: 10.0
  b_c: 100000.0
  total_cost: 13.30657617925366
- scenario: train
  seed: 10228
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 40.71628446046393
- scenario: train
  seed: 10229
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 0.11272671190997782
- scenario: train
  seed: 10230
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 0.021622739960765497
- scenario: train
  seed: 10231
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.973586911118443
- scenario: train
  seed: 10232
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 27.928948746221927
- scenario: train
  seed: 10233
  m_c: 1000.0
  b_c: 31622776.60168379
  total_cost: 1.944118629832988
- scenario: train
  seed: 10234
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 3.6271227336635286
- scenario: train
  seed: 10235
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 6.233765793938177
- scenario: train
  seed: 10236
  m_c: 1.0
  b_c: 10000000.0
  total_cost: 14.232519681618914
- scenario: train
  seed: 10237
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 23.638458576604886
- scenario: train
  seed: 10238
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.028512812368977597
- scenario: train
  seed: 10239
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 0.27750316484262877
- scenario: train
  seed: 10240
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 0.41389930316559786
- scenario: train
  seed: 10241
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 4.329059708875436
- scenario: train
  seed: 10242
  m_c: 100000.0
  b_c: 10000000.0
  total_cost: 0.01491622095753472
- scenario: train
  seed: 10243
  m_c: 3162.2776601683795
  b_c: 31622776.60168379
  total_cost: 0.1044059059775712
- scenario: train
  seed: 10244
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 0.01644836377511224
- scenario: train
  seed: 10245
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 0.026522977552233765
- scenario: train
  seed: 10246
  m_c: 100.0
  b_c: 100000.0
  total_cost: 1.6894562538976337
- scenario: train
  seed: 10247
  m_c: 316.22776601683796
  b_c: 100000.0
  total_cost: 1.4973358032842878
- scenario: train
  seed: 10248
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.38519979610516075
- scenario: train
  seed: 10249
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.019606204828969534
- scenario: train
  seed: 10250
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 2.275624981248049
- scenario: train
  seed: 10251
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 6.66821262070512
- scenario: train
  seed: 10252
  m_c: 31622.776601683792
  b_c: 3162.2776601683795
  total_cost: 0.3218114763603886
- scenario: train
  seed: 10253
  m_c: 31.622776601683793
  b_c: 1000000.0
  total_cost: 3.10880179164992
- scenario: train
  seed: 10254
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 6.62877007764613
- scenario: train
  seed: 10255
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.06804260143834988
- scenario: train
  seed: 10256
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 13.39860408546768
- scenario: train
  seed: 10257
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 28.725953671363033
- scenario: train
  seed: 10258
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 2.220302055761415
- scenario: train
  seed: 10259
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 20.509818999818506
- scenario: train
  seed: 10260
  m_c: 10000.0
  b_c: 3162277.6601683795
  total_cost: 43.87525106454486
- scenario: train
  seed: 10261
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 5.3083857269363355
- scenario: train
  seed: 10262
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 0.42266971263619796
- scenario: train
  seed: 10263
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.008719610933027392
- scenario: train
  seed: 10264
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 15.293912324738779
- scenario: train
  seed: 10265
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 0.012732643946129146
- scenario: train
  seed: 10266
  m_c: 1.0
  b_c: 100000.0
  total_cost: 9.111817596106194
- scenario: train
  seed: 10267
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.09650905540287233
- scenario: train
  seed: 10268
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 36.77631282462551
- scenario: train
  seed: 10269
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 105.00982980639596
- scenario: train
  seed: 10270
  m_c: 10000.0
  b_c: 3162277.6601683795
  total_cost: 0.37007736381822587
- scenario: train
  seed: 10271
  m_c: 1.0
  b_c: 10000000.0
  total_cost: 44.65857147030931
- scenario: train
  seed: 10272
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 2.9779496892199058
- scenario: train
  seed: 10273
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 11.729308348898678
- scenario: train
  seed: 10274
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 0.008180883735777647
- scenario: train
  seed: 10275
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 0.016091310189388607
- scenario: train
  seed: 10276
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 19.630065374931057
- scenario: train
  seed: 10277
  m_c: 10000.0
  b_c: 3162277.6601683795
  total_cost: 0.9831799940012868
- scenario: train
  seed: 10278
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.03483964270099522
- scenario: train
  seed: 10279
  m_c: 100.0
  b_c: 3162277.6601683795
  total_cost: 0.7739621167081945
- scenario: train
  seed: 10280
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 23.006612424597108
- scenario: train
  seed: 10281
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 4.538108972905989
- scenario: train
  seed: 10282
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.15791594721354715
- scenario: train
  seed: 10283
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.03986137800654428
- scenario: train
  seed: 10284
  m_c: 10000.0
  b_c: 3162277.6601683795
  total_cost: 0.11793158062048488
- scenario: train
  seed: 10285
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 0.6261570036520202
- scenario: train
  seed: 10286
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 2.4819236046286206
- scenario: train
  seed: 10287
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 3.309133863507232
- scenario: train
  seed: 10288
  m_c: 100000.0
  b_c: 5623413.251903491
  total_cost: 0.028607142508507776
- scenario: train
  seed: 10289
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.01374153448470105
- scenario: train
  seed: 10290
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.11074628471690871
- scenario: train
  seed: 10291
  m_c: 1.0
  b_c: 100000.0
  total_cost: 18.45204246833196
- scenario: train
  seed: 10292
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 1.3621329349654745
- scenario: train
  seed: 10293
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 12.067521586327286
- scenario: train
  seed: 10294
  m_c: 3.1622776601683795
  b_c: 100000.0
  total_cost: 24.236059694241792
- scenario: train
  seed: 10295
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 319.34352285826117
- scenario: train
  seed: 10296
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 0.04399102723035071
- scenario: train
  seed: 10297
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 4.623881627540861
- scenario: train
  seed: 10298
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 15.05464447985653
- scenario: train
  seed: 10299
  m_c: 1000.0
  b_c: 1778279.410038923
  total_cost: 1.7238057642739497
- scenario: train
  seed: 10300
  m_c: 1.0
  b_c: 100000.0
  total_cost: 24.595596123179096
- scenario: train
  seed: 10301
  m_c: 3.1622776601683795
  b_c: 31622.776601683792
  total_cost: 21.283324416411656
- scenario: train
  seed: 10302
  m_c: 100000.0
  b_c: 10000000.0
  total_cost: 31.64268744539171
- scenario: train
  seed: 10303
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 31.009758961888554
- scenario: train
  seed: 10304
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 3.639971631839388
- scenario: train
  seed: 10305
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 0.27767208828009865
- scenario: train
  seed: 10306
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.575885853005624
- scenario: train
  seed: 10307
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 0.13222844119422436
- scenario: train
  seed: 10308
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 0.039152976994117274
- scenario: train
  seed: 10309
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 7.6246647159042675
- scenario: train
  seed: 10310
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 19.356590360730067
- scenario: train
  seed: 10311
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.009403062722843537
- scenario: train
  seed: 10312
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 0.05462874021753707
- scenario: train
  seed: 10313
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.11871495191962682
- scenario: train
  seed: 10314
  m_c: 1.0
  b_c: 100000.0
  total_cost: 3.067889520913889
- scenario: train
  seed: 10315
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 29.484441608491124
- scenario: train
  seed: 10316
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 25.983469782795687
- scenario: train
  seed: 10317
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 0.4320719007028407
- scenario: train
  seed: 10318
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 6.741063969571597
- scenario: train
  seed: 10319
  m_c: 100.0
  b_c: 100000.0
  total_cost: 29.97325101494517
- scenario: train
  seed: 10320
  m_c: 1.0
  b_c: 17782794.100389227
  total_cost: 3.693234994188597
- scenario: train
  seed: 10321
  m_c: 3162.2776601683795
  b_c: 56234132.51903491
  total_cost: 45.26524100925741
- scenario: train
  seed: 10322
  m_c: 100000.0
  b_c: 3162277.6601683795
  total_cost: 50.06976723854015
- scenario: train
  seed: 10323
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.06440181025870062
- scenario: train
  seed: 10324
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.0579948879744767
- scenario: train
  seed: 10325
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.03673633621474012
- scenario: train
  seed: 10326
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 12.550715808612216
- scenario: train
  seed: 10327
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 27.578769498474863
- scenario: train
  seed: 10328
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 19.42489376583473
- scenario: train
  seed: 10329
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 2.4840505410843936
- scenario: train
  seed: 10330
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 26.418306090524588
- scenario: train
  seed: 10331
  m_c: 316.22776601683796
  b_c: 562341.3251903491
  total_cost: 0.06692102461260167
- scenario: train
  seed: 10332
  m_c: 1.0
  b_c: 100000000.0
  total_cost: 0.06562113658506419
- scenario: train
  seed: 10333
  m_c: 10000.0
  b_c: 1000000.0
  total_cost: 0.08871209948373718
- scenario: train
  seed: 10334
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 4.351514561513898
- scenario: train
  seed: 10335
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 40.72619987866278
- scenario: train
  seed: 10336
  m_c: 10.0
  b_c: 31622.776601683792
  total_cost: 37.42633567771148
- scenario: train
  seed: 10337
  m_c: 100000.0
  b_c: 3162277.6601683795
  total_cost: 12.085875354327369
- scenario: train
  seed: 10338
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 0.48629517101341
- scenario: train
  seed: 10339
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.1604044795768629
- scenario: train
  seed: 10340
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 49.27998378348354
- scenario: train
  seed: 10341
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 0.7011185560332139
- scenario: train
  seed: 10342
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.01547218663038669
- scenario: train
  seed: 10343
  m_c: 1.0
  b_c: 100000.0
  total_cost: 8.488708015561564
- scenario: train
  seed: 10344
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 4.436490815024896
- scenario: train
  seed: 10345
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 8.954282357183406
- scenario: train
  seed: 10346
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 42.831347351091274
- scenario: train
  seed: 10347
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 24.364223773412583
- scenario: train
  seed: 10348
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 12.096779718351897
- scenario: train
  seed: 10349
  m_c: 3162.2776601683795
  b_c: 56234132.51903491
  total_cost: 0.39126044182935266
- scenario: train
  seed: 10350
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 64.76845329057859
- scenario: train
  seed: 10351
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.017245691424811475
- scenario: train
  seed: 10352
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.06181234718874808
- scenario: train
  seed: 10353
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 0.10031620081140945
- scenario: train
  seed: 10354
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 13.199553442566524
- scenario: train
  seed: 10355
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 6.290955884280375
- scenario: train
  seed: 10356
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 2.8791028266855645
- scenario: train
  seed: 10357
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 18.641268803463607
- scenario: train
  seed: 10358
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 15.43122085879403
- scenario: train
  seed: 10359
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 1.6734007056988556
- scenario: train
  seed: 10360
  m_c: 31.622776601683793
  b_c: 1000000.0
  total_cost: 1.6085166541014093
- scenario: train
  seed: 10361
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 24.905775085778966
- scenario: train
  seed: 10362
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 10.254194160967886
- scenario: train
  seed: 10363
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 3.0708055313717404
- scenario: train
  seed: 10364
  m_c: 10000.0
  b_c: 17782794.100389227
  total_cost: 0.388491691612506
- scenario: train
  seed: 10365
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 0.4862980661068656
- scenario: train
  seed: 10366
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.008296937365540867
- scenario: train
  seed: 10367
  m_c: 31622.776601683792
  b_c: 5623413.251903491
  total_cost: 0.31071210490035606
- scenario: train
  seed: 10368
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 9.719060874307717
- scenario: train
  seed: 10369
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 12.526845589554577
- scenario: train
  seed: 10370
  m_c: 100.0
  b_c: 100000.0
  total_cost: 7.3318882483752885
- scenario: train
  seed: 10371
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 1.5760505183137885
- scenario: train
  seed: 10372
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 4.406136117041258
- scenario: train
  seed: 10373
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 0.07359291755792705
- scenario: train
  seed: 10374
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 57.497105210579385
- scenario: train
  seed: 10375
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.03712605308511305
- scenario: train
  seed: 10376
  m_c: 1.0
  b_c: 17782794.100389227
  total_cost: 0.03253556257321481
- scenario: train
  seed: 10377
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 7.1852458751114305
- scenario: train
  seed: 10378
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.20908340834079764
- scenario: train
  seed: 10379
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.03846093253830373
- scenario: train
  seed: 10380
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 4.512022350729506
- scenario: train
  seed: 10381
  m_c: 100.0
  b_c: 100000.0
  total_cost: 4.026054391157787
- scenario: train
  seed: 10382
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 0.10136779504268678
- scenario: train
  seed: 10383
  m_c: 1.0
  b_c: 17782794.100389227
  total_cost: 42.625521572334726
- scenario: train
  seed: 10384
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 3.874378767403209
- scenario: train
  seed: 10385
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 1.1876278994320737
- scenario: train
  seed: 10386
  m_c: 31622.776601683792
  b_c: 10000000.0
  total_cost: 0.22667786750805954
- scenario: train
  seed: 10387
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 2.985289498249308
- scenario: train
  seed: 10388
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.07652823500263276
- scenario: train
  seed: 10389
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 18.19042458091731
- scenario: train
  seed: 10390
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 2.1634358067984314
- scenario: train
  seed: 10391
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 8.062172549309672
- scenario: train
  seed: 10392
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 14.444517017016874
- scenario: train
  seed: 10393
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 48.82525550294194
- scenario: train
  seed: 10394
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 15.199534598777792
- scenario: train
  seed: 10395
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.05821495928024675
- scenario: train
  seed: 10396
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 0.14715043336092518
- scenario: train
  seed: 10397
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.007361438830106483
- scenario: train
  seed: 10398
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.738622750628491
- scenario: train
  seed: 10399
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 4.982080637994841
- scenario: train
  seed: 10400
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 9.389600983087574
- scenario: train
  seed: 10401
  m_c: 31622.776601683792
  b_c: 10000000.0
  total_cost: 0.07382521358156781
- scenario: train
  seed: 10402
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 0.5423586839729404
- scenario: train
  seed: 10403
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 12.476123871471474
- scenario: train
  seed: 10404
  m_c: 1.0
  b_c: 100000.0
  total_cost: 9.30098702020503
- scenario: train
  seed: 10405
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 0.05639313225781169
- scenario: train
  seed: 10406
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 5.63869151464551
- scenario: train
  seed: 10407
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 4.657192622828472
- scenario: train
  seed: 10408
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 26.129992112279332
- scenario: train
  seed: 10409
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 4.343108665891396
- scenario: train
  seed: 10410
  m_c: 3.1622776601683795
  b_c: 31622.776601683792
  total_cost: 33.395963837321624
- scenario: train
  seed: 10411
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 0.17359428924143125
- scenario: train
  seed: 10412
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 0.015652623006146126
- scenario: train
  seed: 10413
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.03319989917667564
- scenario: train
  seed: 10414
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 2.097812912010019
- scenario: train
  seed: 10415
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.0564666774762983
- scenario: train
  seed: 10416
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 51.90980806145585
- scenario: train
  seed: 10417
  m_c: 10.0
  b_c: 100000.0
  total_cost: 13.31075960991828
- scenario: train
  seed: 10418
  m_c: 3.1622776601683795
  b_c: 100000.0
  total_cost: 17.26832141381279
- scenario: train
  seed: 10419
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 15.063348761730126
- scenario: train
  seed: 10420
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.022302515619974872
- scenario: train
  seed: 10421
  m_c: 1.0
  b_c: 31622776.60168379
  total_cost: 0.039974205359329676
- scenario: train
  seed: 10422
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 12.737743353638658
- scenario: train
  seed: 10423
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 0.1318028995337733
- scenario: train
  seed: 10424
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 14.028038667628422
- scenario: train
  seed: 10425
  m_c: 316.22776601683796
  b_c: 562341.3251903491
  total_cost: 4.069543449244339
- scenario: train
  seed: 10426
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 8.286915358794769
- scenario: train
  seed: 10427
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 5.717566755843294
- scenario: train
  seed: 10428
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.07912033631365455
- scenario: train
  seed: 10429
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 9.678010768209695
- scenario: train
  seed: 10430
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 6.795367946406649
- scenario: train
  seed: 10431
  m_c: 316.22776601683796
  b_c: 100000.0
  total_cost: 15.983503654737037
- scenario: train
  seed: 10432
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 34.00243036164489
- scenario: train
  seed: 10433
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 7.203114838509861
- scenario: train
  seed: 10434
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 0.055686860645233704
- scenario: train
  seed: 10435
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.019726429850226334
- scenario: train
  seed: 10436
  m_c: 31.622776601683793
  b_c: 10000.0
  total_cost: 16.890136229261618
- scenario: train
  seed: 10437
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 42.430916943119065
- scenario: train
  seed: 10438
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 68.42765071620636
- scenario: train
  seed: 10439
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 2.1307203929810963
- scenario: train
  seed: 10440
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 11.901463883087791
- scenario: train
  seed: 10441
  m_c: 10.0
  b_c: 100000.0
  total_cost: 13.135415086126375
- scenario: train
  seed: 10442
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 117.47711699497812
- scenario: train
  seed: 10443
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 16.047427444148106
- scenario: train
  seed: 10444
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 18.87607801097768
- scenario: train
  seed: 10445
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.09559569020200771
- scenario: train
  seed: 10446
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 23.685007214611062
- scenario: train
  seed: 10447
  m_c: 1.0
  b_c: 31622776.60168379
  total_cost: 64.09907566765035
- scenario: train
  seed: 10448
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 22.608829373777585
- scenario: train
  seed: 10449
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 6.65458911431733
- scenario: train
  seed: 10450
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 0.9545463086395795
- scenario: train
  seed: 10451
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 4.052807051941277
- scenario: train
  seed: 10452
  m_c: 1.0
  b_c: 10000000.0
  total_cost: 53.5592603002194
- scenario: train
  seed: 10453
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 0.9726484787966411
- scenario: train
  seed: 10454
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 17.292912321706826
- scenario: train
  seed: 10455
  m_c: 1000.0
  b_c: 1778279.410038923
  total_cost: 5.056093972454074
- scenario: train
  seed: 10456
  m_c: 100.0
  b_c: 100000.0
  total_cost: 1.0617463058158936
- scenario: train
  seed: 10457
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 1.1969391400575757
- scenario: train
  seed: 10458
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.020734141659621334
- scenario: train
  seed: 10459
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 1.5170316217134185
- scenario: train
  seed: 10460
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 1.5487220916686704
- scenario: train
  seed: 10461
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.2877356193480516
- scenario: train
  seed: 10462
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 14.130252713523403
- scenario: train
  seed: 10463
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.02149915557627962
- scenario: train
  seed: 10464
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 10.92916164496891
- scenario: train
  seed: 10465
  m_c: 10.0
  b_c: 31622.776601683792
  total_cost: 0.1120892624647391
- scenario: train
  seed: 10466
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.143732385063278
- scenario: train
  seed: 10467
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 0.1907026540113761
- scenario: train
  seed: 10468
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 2.6352395199900758
- scenario: train
  seed: 10469
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 3.233201148518089
- scenario: train
  seed: 10470
  m_c: 1.0
  b_c: 100000.0
  total_cost: 20.310742061346012
- scenario: train
  seed: 10471
  m_c: 1000.0
  b_c: 10000000.0
  total_cost: 33.69789804067724
- scenario: train
  seed: 10472
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.00874453617994338
- scenario: train
  seed: 10473
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.014779639337673721
- scenario: train
  seed: 10474
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 3.3606206004789896
- scenario: train
  seed: 10475
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 3.7613703530696685
- scenario: train
  seed: 10476
  m_c: 100000.0
  b_c: 10000000.0
  total_cost: 45.52025229894446
- scenario: train
  seed: 10477
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.011838602855809923
- scenario: train
  seed: 10478
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.026519634796654798
- scenario: train
  seed: 10479
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 3.4043145621301205
- scenario: train
  seed: 10480
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 0.17095865541074667
- scenario: train
  seed: 10481
  m_c: 100.0
  b_c: 100000.0
  total_cost: 4.151323159535959
- scenario: train
  seed: 10482
  m_c: 10.0
  b_c: 100000.0
  total_cost: 0.07142010740077738
- scenario: train
  seed: 10483
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.17770071225338213
- scenario: train
  seed: 10484
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.016134832029041143
- scenario: train
  seed: 10485
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 2.4621800006718764
- scenario: train
  seed: 10486
  m_c: 1.0
  b_c: 17782794.100389227
  total_cost: 0.9116327522478601
- scenario: train
  seed: 10487
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 1.9595785204674194
- scenario: train
  seed: 10488
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.05033516530335742
- scenario: train
  seed: 10489
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.0904259462583798
- scenario: train
  seed: 10490
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 0.12445058700425696
- scenario: train
  seed: 10491
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 42.27832156629781
- scenario: train
  seed: 10492
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 13.389080928169319
- scenario: train
  seed: 10493
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 0.2074728921481075
- scenario: train
  seed: 10494
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.4832618775473327
- scenario: train
  seed: 10495
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 4.706940007815743
- scenario: train
  seed: 10496
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.06823768654525265
- scenario: train
  seed: 10497
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 27.631245678757455
- scenario: train
  seed: 10498
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.4465544391546274
- scenario: train
  seed: 10499
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 20.615357807048422
front:
  points:
  - [1.0, 100.0]
  - [1.0, 177.82794100389228]
  - [1.0, 316.22776601683796]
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
  - [1.0, 3162277.6601683795]
  - [1.0, 5623413.251903491]
  - [1.0, 10000000.0]
  - [1.0, 17782794.100389227]
  - [1.0, 31622776.60168379]
  - [1.0, 56234132.51903491]
  - [1.0, 100000000.0]
  - [3.1622776601683795, 100.0]
  - [3.1622776601683795, 177.82794100389228]
  - [3.1622776601683795, 316.22776601683796]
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
  - [3.1622776601683795, 3162277.6601683795]
  - [3.1622776601683795, 5623413.251903491]
  - [3.1622776601683795, 10000000.0]
  - [3.1622776601683795, 17782794.100389227]
  - [3.1622776601683795, 31622776.60168379]
  - [3.1622776601683795, 56234132.51903491]
  - [3.1622776601683795, 100000000.0]
  - [10.0, 100.0]
  - [10.0, 177.82794100389228]
  - [10.0, 316.22776601683796]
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
  - [10.0, 3162277.6601683795]
  - [10.0, 5623413.251903491]
  - [10.0, 10000000.0]
  - [10.0, 17782794.100389227]
  - [10.0, 31622776.60168379]
  - [10.0, 56234132.51903491]
  - [10.0, 100000000.0]
  - [31.622776601683793, 100.0]
  - [31.622776601683793, 177.82794100389228]
  - [31.622776601683793, 316.22776601683796]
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
  - [31.622776601683793, 3162277.6601683795]
  - [31.622776601683793, 5623413.251903491]
  - [31.622776601683793, 10000000.0]
  - [31.622776601683793, 17782794.100389227]
  - [31.622776601683793, 31622776.60168379]
  - [31.622776601683793, 56234132.51903491]
  - [31.622776601683793, 100000000.0]
  - [100.0, 100.0]
  - [100.0, 177.82794100389228]
  - [100.0, 316.22776601683796]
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
  - [100.0, 3162277.6601683795]
  - [100.0, 5623413.251903491]
  - [100.0, 10000000.0]
  - [100.0, 17782794.100389227]
  - [100.0, 31622776.60168379]
  - [100.0, 56234132.51903491]
  - [100.0, 100000000.0]
  - [316.22776601683796, 100.0]
  - [316.22776601683796, 177.82794100389228]
  - [316.22776601683796, 316.22776601683796]
  - [316.22776601683796, 562.341325190349]
  - [316.22776601683796, 1000.0]
  - [316.22776601683796, 1778.2794100389228]
  - [316.22776601683796, 3162.2776601683795]
  - [316.22776601683796, 5623.413251903491]
  - [316.22776601683796, 10000.0]
  - [316.22776601683796, 17782.794100389227]
  - [316.22776601683796, 31622.776601683792]
  - [316.22776601683796, 56234.13251903491]
  - [316.22776601683796, 100000.0]
  - [316.22776601683796, 177827.94100389228]
  - [316.22776601683796, 316227.7660168379]
  - [316.22776601683796, 562341.3251903491]
  - [316.22776601683796, 1000000.0]
  - [316.22776601683796, 1778279.410038923]
  - [316.22776601683796, 3162277.6601683795]
  - [316.22776601683796, 5623413.251903491]
  - [316.22776601683796, 10000000.0]
  - [316.22776601683796, 17782794.100389227]
  - [316.22776601683796, 31622776.60168379]
  - [316.22776601683796, 56234132.51903491]
  - [316.22776601683796, 100000000.0]
  - [1000.0, 100.0]
  - [1000.0, 177.82794100389228]
  - [1000.0, 316.22776601683796]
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
  - [1000.0, 3162277.6601683795]
  - [1000.0, 5623413.251903491]
  - [1000.0, 10000000.0]
  - [1000.0, 17782794.100389227]
  - [1000.0, 31622776.60168379]
  - [1000.0, 56234132.51903491]
  - [1000.0, 100000000.0]
  - [3162.2776601683795, 100.0]
  - [3162.2776601683795, 177.82794100389228]
  - [3162.2776601683795, 316.22776601683796]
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
  - [3162.2776601683795, 3162277.6601683795]
  - [3162.2776601683795, 5623413.251903491]
  - [3162.2776601683795, 10000000.0]
  - [3162.2776601683795, 17782794.100389227]
  - [3162.2776601683795, 31622776.60168379]
  - [3162.2776601683795, 56234132.51903491]
  - [3162.2776601683795, 100000000.0]
  - [10000.0, 100.0]
  - [10000.0, 177.82794100389228]
  - [10000.0, 316.22776601683796]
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
  - [10000.0, 3162277.6601683795]
  - [10000.0, 5623413.251903491]
  - [10000.0, 10000000.0]
  - [10000.0, 17782794.100389227]
  - [10000.0, 31622776.60168379]
  - [10000.0, 56234132.51903491]
  - [10000.0, 100000000.0]
  - [31622.776601683792, 100.0]
  - [31622.776601683792, 177.82794100389228]
  - [31622.776601683792, 316.22776601683796]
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
  - [31622.776601683792, 3162277.6601683795]
  - [31622.776601683792, 5623413.251903491]
  - [31622.776601683792, 10000000.0]
  - [31622.776601683792, 17782794.100389227]
  - [31622.776601683792, 31622776.60168379]
  - [31622.776601683792, 56234132.51903491]
  - [31622.776601683792, 100000000.0]
  - [100000.0, 100.0]
  - [100000.0, 177.82794100389228]
  - [100000.0, 316.22776601683796]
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
  - [100000.0, 3162277.6601683795]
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
      total_cost: [53680.546114942845, 79158.69240503633, 103785.34664908578, 78661.07404440845, 2983.513028306154, 33.984629552740564, 2.124767333073278, 0.7666789232685001, 0.3684463218808586, 0.20518298764640674,
        0.1404709735459787, 0.1121629161461491, 0.09266135380998443, 0.07644459995126034, 0.06285485745600464, 0.052881543198473754, 0.048029362737314486, 0.048853850551596294, 0.053017734086550056, 0.057575092266808764,
        0.061250802857241785, 0.06376647869619381, 0.06535812694233538, 0.06627928570641922, 0.06685343770365425, 20399.278525287587, 20953.164606576767, 44623.34184821658, 59983.385960668, 44484.180890641495,
        112.91012328500817, 1.2666338097375045, 0.6233172832178362, 0.35296056167348155, 0.2047434272991672, 0.14046073690542626, 0.11216291601592585, 0.09266135380998455, 0.07644459995126034, 0.06285485745600464,
        0.052881543198473754, 0.048029362737314486, 0.048853850551596294, 0.053017734086550056, 0.057575092266808764, 0.061250802857241785, 0.06376647869619381, 0.06535812694233538, 0.06627928570641922,
        0.06685343770365425, 7564.299026999704, 7053.295332730959, 8628.698661014969, 9032.869638672208, 11081.183256743578, 0.45825711345489417, 0.3394895660768074, 0.316947144012256, 0.2487013311381858,
        0.18082571427811378, 0.1381141123412588, 0.11207895866220194, 0.09266321902658811, 0.07644459992854404, 0.06285485745600491, 0.052881543198473754, 0.048029362737314486, 0.048853850551596294, 0.053017734086550056,
        0.057575092266808764, 0.061250802857241785, 0.06376647869619381, 0.06535812694233538, 0.06627928570641922, 0.06685343770365425, 3804.3335461016063, 3724.262769416645, 3613.6724432770216, 4718.163631125377,
        5406.547015607866, 4841.205805200011, 0.2692984678121649, 0.18349343492954262, 0.15876237768956125, 0.13896532853723384, 0.12348832201053983, 0.10874805256774545, 0.09233029372864271, 0.07643877971077946,
        0.06285767929702323, 0.052881543193308955, 0.04802936273731436, 0.048853850551596294, 0.053017734086550056, 0.057575092266808764, 0.061250802857241785, 0.06376647869619381, 0.06535812694233538,
        0.06627928570641922, 0.06685343770365425, 2742.7629225517076, 2724.929708495065, 2703.430801767049, 2690.6794415751356, 2735.935608520318, 4118.207465120919, 3064.3331784911684, 0.2501241842806722,
        0.15025081180885305, 0.12651371529989996, 0.1139592017284583, 0.10305468177125468, 0.09002759954845195, 0.0759042228868178, 0.06280902639159264, 0.052866056833344124, 0.04802814838834279, 0.04885385055030851,
        0.053017734086549945, 0.057575092266808764, 0.061250802857241785, 0.06376647869619381, 0.06535812694233538, 0.06627928570641922, 0.06685343770365425, 2143.681570226206, 2185.4771877108487, 2229.9521098898135,
        2471.1732706187036, 2661.0094888819467, 3205.4688243879937, 3064.4279015060083, 2435.545859373667, 125.83739826874225, 0.15205681725774237, 0.12084799684313483, 0.10394630827505039, 0.08913332339942084,
        0.07497666428024041, 0.0623717223587281, 0.05278001993686792, 0.047995184217431125, 0.04886078216415382, 0.053018317912640694, 0.05757509226650108, 0.06125080285724158, 0.06376647869619381, 0.06535812694233538,
        0.06627928570641922, 0.06685343770365425, 2582.149543232013, 2531.965623120257, 2602.193001983266, 2512.203281987229, 2617.5394606083732, 2463.3957405964347, 2338.0267701201874, 2154.3870362763614,
        1176.949848763368, 0.2545343735275293, 0.1439461157199844, 0.11163201117294047, 0.09198831249225073, 0.0756475832988888, 0.062259675284638716, 0.05262958721554724, 0.047935140511827304, 0.048840532944066914,
        0.053015198646403465, 0.05756269625807015, 0.06125080247581502, 0.06376647869611016, 0.06535812694233548, 0.06627928570641922, 0.06685343770365425, 854.8682461359202, 853.4060897671143, 850.6587441708971,
        845.7921295640385, 837.2514784042007, 824.5436105732551, 801.487418795797, 761.505043420429, 341.48654943065407, 0.177919378195869, 0.14296358841730436, 0.11839807244694173, 0.09578641863802856,
        0.07751535506410832, 0.06305026972276018, 0.05281788753552327, 0.04788074888720195, 0.04881809709939263, 0.05297475068335968, 0.05755499761076806, 0.06124347262890595, 0.0637645420178138, 0.06535812683502934,
        0.06627928570639405, 0.06685343770365434, 0.2747435128297455, 0.2699613586905125, 0.2637746349173526, 0.2580344722526743, 0.2460672984425941, 0.22523801498936585, 0.20451553089953967, 0.1837444967903929,
        0.15918158672402744, 0.13955765388198318, 0.12510084119926856, 0.10950812127693864, 0.09351940775697165, 0.07763429941335641, 0.06363869127134955, 0.05329963196594355, 0.0481102430470646, 0.048904237805409465,
        0.0529855506667736, 0.05755476840921993, 0.06125858017358879, 0.06375178485244516, 0.06535889804703039, 0.06628164934685915, 0.0668554859437614, 0.25417639310379386, 0.25270721964962495, 0.24988060049283517,
        0.2452537270311651, 0.238778798929412, 0.22930463490577302, 0.21444693110297022, 0.19394130643807775, 0.17192703316775962, 0.14840316481310864, 0.12357592686947835, 0.10466961393536875, 0.09001940590657338,
        0.07600811285051678, 0.06312557595724658, 0.053264808529967886, 0.04827594284866011, 0.04905972410488249, 0.05307202349360371, 0.05757396153763623, 0.061257506565926226, 0.06375130191123332, 0.06535590068354653,
        0.06629205629631402, 0.06685074696802026, 0.21865464666775167, 0.2183143158770136, 0.21768283679755332, 0.21654466972593106, 0.2146015257886259, 0.2112978456188007, 0.20563925560285018, 0.1964964306868469,
        0.18275633588141166, 0.16139961174747175, 0.13888940482382106, 0.11435259625885669, 0.09244682141863386, 0.07545578596784706, 0.062386231808150255, 0.052857607977946065, 0.0481822491772288, 0.04907505814379089,
        0.05310568651269681, 0.05765881016226845, 0.061286452515106185, 0.06375291319823309, 0.06537574880926765, 0.0662852878832805, 0.06685351885159828]
      velocity_term: [53641.93562654437, 79076.02104811306, 103646.89213304267, 78515.65447653903, 2976.9620329713916, 33.92487549388201, 2.087281899279796, 0.7342737105657456, 0.340834683203508, 0.18245512110995238,
        0.12116194880779144, 0.0950352693853215, 0.07755956376604523, 0.06248543787228268, 0.04880754406940251, 0.03764975799433747, 0.029925078573476815, 0.02532201239559192, 0.023106924223564057, 0.022080503078170825,
        0.021667298373930183, 0.021496509076399665, 0.021437034611764487, 0.02137863280337121, 0.021387134368399903, 20385.581014604777, 20935.902332806014, 44594.10573163435, 59928.648945176035, 44433.77324715607,
        112.78140279281197, 1.2331929805529303, 0.5925246160632596, 0.32574231397192754, 0.1820413991894726, 0.12115039315252624, 0.09503526926212028, 0.07755956376604523, 0.06248543787228268, 0.04880754406940251,
        0.03764975799433747, 0.029925078573476815, 0.02532201239559192, 0.023106924223564057, 0.022080503078170825, 0.021667298373930183, 0.021496509076399665, 0.021437034611764487, 0.02137863280337121,
        0.021387134368399903, 7555.018566226539, 7043.85529947274, 8617.751929718524, 9021.4566789123, 11062.937136366647, 0.4272298761912023, 0.312227010921091, 0.2912675192525809, 0.2247594544548947,
        0.15941047164730826, 0.11889691878362224, 0.09495862802915703, 0.07756087226517962, 0.06248543785107599, 0.048807544069402686, 0.03764975799433747, 0.029925078573476815, 0.02532201239559192, 0.023106924223564057,
        0.022080503078170825, 0.021667298373930183, 0.021496509076399665, 0.021437034611764487, 0.02137863280337121, 0.021387134368399903, 3794.2517293128412, 3713.6496515105055, 3601.986240882743, 4706.829108223868,
        5395.159608030087, 4831.348374206259, 0.24354465328775404, 0.16148105729905693, 0.13790213523241696, 0.1190817767292919, 0.1048284725756191, 0.09180571007706863, 0.07724940382573806, 0.06248068357068278,
        0.048810193561034554, 0.0376497579894407, 0.02992507857347684, 0.02532201239559192, 0.023106924223564057, 0.022080503078170825, 0.021667298373930183, 0.021496509076399665, 0.021437034611764487,
        0.02137863280337121, 0.021387134368399903, 2730.0310591811867, 2712.79246326428, 2690.188541694208, 2675.663926548035, 2716.319672247534, 4099.642782873917, 3051.034435104787, 0.2231025549295908,
        0.12893051248582463, 0.10679001989401049, 0.09571011999470957, 0.08641902925727286, 0.07508565268844802, 0.06197884875087685, 0.04876674215142602, 0.03763500102585341, 0.029923867503567354, 0.02532201239418854,
        0.023106924223564095, 0.022080503078170825, 0.021667298373930183, 0.021496509076399665, 0.021437034611764487, 0.02137863280337121, 0.021387134368399903, 2114.3428115159086, 2155.491513939071, 2198.4730510145523,
        2439.340661078795, 2628.2085961654825, 3175.534304908301, 3038.0731568517913, 2413.6840498981574, 124.31450454269297, 0.13052833248104884, 0.10228230670850305, 0.08733080554861981, 0.07426445060431484,
        0.061109569359934224, 0.048352347296018255, 0.03755489441797081, 0.02989253777146656, 0.025328668857036697, 0.023107482276159184, 0.02208050307775479, 0.02166729837393007, 0.021496509076399665,
        0.021437034611764487, 0.02137863280337121, 0.021387134368399903, 2541.0862026045065, 2491.717168486138, 2561.417792642895, 2472.203105009338, 2577.1788113112652, 2426.3652275390436, 2303.0947614865213,
        2121.777669008875, 1157.8728662757303, 0.22186324431158633, 0.12371244149269595, 0.09459708796019661, 0.0769959722381628, 0.06177753386751153, 0.048257259175054086, 0.03741654547353561, 0.02983739134252367,
        0.025310296808185334, 0.02310418687795075, 0.022068023648944262, 0.02166729781470937, 0.02149650907626922, 0.02143703461176444, 0.02137863280337121, 0.021387134368399903, 832.4077910794656, 830.99520129552,
        828.3365406531659, 823.6235273693075, 815.3478049773541, 803.0291578483602, 780.6493529340697, 741.6800168108492, 332.5036037023268, 0.15127270886882513, 0.12119632375627833, 0.10046592784747821,
        0.0804194022835158, 0.06355662959778258, 0.04903500742964558, 0.03761020961944057, 0.02978890032913945, 0.025289475098766622, 0.023066228808965812, 0.02206187469516116, 0.021660212362114302, 0.021494763721011795,
        0.02143703443781132, 0.02137863280333079, 0.021387134368399976, 0.2209264826393377, 0.21642585445227877, 0.21181542220838126, 0.2057981117156751, 0.19540315576160214, 0.1773065071575534, 0.15924144859766765,
        0.14399476104693215, 0.12874596460199517, 0.11623025496983813, 0.10534798626154819, 0.09224273038248954, 0.07832415111752815, 0.06365038907127324, 0.04960367846038838, 0.038088638201228264, 0.03001723290979176,
        0.025376119075769456, 0.023075742925142546, 0.022060790910854944, 0.02167499189214313, 0.021481165612217988, 0.021437653406838418, 0.021380801685172042, 0.021389218731480395, 0.2000417202012358,
        0.19874200405396072, 0.1963229549920933, 0.19234838550579159, 0.1865536561288044, 0.1784320515587582, 0.1656591740890078, 0.14930995250381904, 0.1321746373961432, 0.11546185388119534, 0.10063476273087074,
        0.08776077035621524, 0.07538087333712713, 0.06224656607666031, 0.049156210184489964, 0.038071503077095135, 0.030180700062930877, 0.025524130654158657, 0.023157625638162725, 0.022078524074861234,
        0.0216733412783901, 0.021480695087133274, 0.021434039141604497, 0.021391339559748646, 0.021384605855261366, 0.16600329006372377, 0.16573377844288467, 0.1652235150636837, 0.1643103048908451, 0.16274727347861312,
        0.16009326213284109, 0.1555773844101786, 0.14833982244790386, 0.13757291272991928, 0.12220224451740722, 0.10585270066859362, 0.089747732097988, 0.07491947814088248, 0.061222004986131076, 0.048495989015924036,
        0.03772749116992444, 0.03007071690854784, 0.025511683488449146, 0.023174942521430226, 0.02215527248250374, 0.02169805670528735, 0.021481364581254863, 0.02145318119168268, 0.021384629998455223, 0.021387903920933787]
      force_term: [38.61048839852869, 82.6713569231822, 138.4545160431824, 145.41956786942978, 6.550995334760563, 0.05975405885852457, 0.03748543379348217, 0.0324052127027549, 0.02761163867735114, 0.022727866536454255,
        0.019309024738187217, 0.01712764676082753, 0.015101790043939169, 0.013959162078977613, 0.014047313386602103, 0.015231785204136258, 0.018104284163837657, 0.02353183815600439, 0.029910809862986, 0.03549458918863793,
        0.039583504483311625, 0.04226996961979415, 0.04392109233057087, 0.04490065290304798, 0.0454663033352543, 13.64891940486362, 17.262273770743207, 29.23611658223048, 54.737015491900465, 50.40764348547314,
        0.128720492196493, 0.03344082918457553, 0.030792667154576823, 0.027218247701553545, 0.02270202810969453, 0.01931034375290016, 0.017127646753805556, 0.015101790043939257, 0.013959162078977613, 0.014047313386602103,
        0.015231785204136258, 0.018104284163837657, 0.02353183815600439, 0.029910809862986, 0.03549458918863793, 0.039583504483311625, 0.04226996961979415, 0.04392109233057087, 0.04490065290304798, 0.0454663033352543,
        8.817338989282284, 9.05263347361658, 10.902268267552111, 11.412959759903124, 18.246120376921617, 0.03102723726369156, 0.02726255515571603, 0.025679624759674984, 0.023941876683290748, 0.02141524263080543,
        0.019217193557636538, 0.017120330633044974, 0.015102346761408453, 0.013959162077468081, 0.01404731338660211, 0.015231785204136258, 0.018104284163837657, 0.02353183815600439, 0.029910809862986, 0.03549458918863793,
        0.039583504483311625, 0.04226996961979415, 0.04392109233057087, 0.04490065290304798, 0.0454663033352543, 9.187138494367227, 9.777400489257387, 10.946942207261781, 10.975984811649864, 11.387407577786107,
        9.857430993748935, 0.02575381452441064, 0.022012377630485677, 0.020860242457144202, 0.01988355180794207, 0.018659849434920633, 0.01694234249067688, 0.015080889902904696, 0.013958096140096686, 0.01404748573598871,
        0.015231785203868222, 0.018104284163837518, 0.02353183815600439, 0.029910809862986, 0.03549458918863793, 0.039583504483311625, 0.04226996961979415, 0.04392109233057087, 0.04490065290304798, 0.0454663033352543,
        11.99972897491335, 11.40112868466651, 12.543554751383226, 14.372067911799919, 19.07554016322114, 18.54335118898352, 13.298743386380139, 0.027021629351081246, 0.021320299323028445, 0.01972369540588926,
        0.01824908173374874, 0.016635652513981837, 0.014941946860003923, 0.01392537413594096, 0.014042284240166633, 0.015231055807490686, 0.018104280884775416, 0.023531838156119998, 0.029910809862985884,
        0.03549458918863793, 0.039583504483311625, 0.04226996961979415, 0.04392109233057087, 0.04490065290304798, 0.0454663033352543, 28.868581969356192, 29.525085622784257, 31.03552367481717, 31.477847563619427,
        32.539130789610375, 29.891465220953478, 26.35474465421927, 21.86180947551237, 1.5228937260491384, 0.021528484776693394, 0.018565690134631822, 0.01661550272643043, 0.014868872795105962, 0.013867094920306258,
        0.014019375062709932, 0.01522512551889714, 0.01810264644596456, 0.02353211330711711, 0.02991083563648157, 0.03549458918874623, 0.03958350448331158, 0.04226996961979415, 0.04392109233057087, 0.04490065290304798,
        0.0454663033352543, 40.9851504260517, 40.184685135864775, 40.718381612885004, 39.95962863165567, 40.34749140236633, 37.03051305738875, 34.932008633665035, 32.60936726748917, 19.07698248763875, 0.032671129215943215,
        0.020233674227288424, 0.017034923212743885, 0.014992340254087909, 0.013870049431377388, 0.014002416109584574, 0.015213041742011615, 0.018097749169303602, 0.023530236135881552, 0.029911011768452647,
        0.035494672609125866, 0.039583504661105634, 0.04226996961984095, 0.04392109233057103, 0.04490065290304798, 0.0454663033352543, 22.460455056455167, 22.4108884715955, 22.322203517730184, 22.168602194730965,
        21.903673426846613, 21.514452724894653, 20.838065861726896, 19.825026609578764, 8.982945728326241, 0.026646669327043893, 0.021767264661026166, 0.017932144599463413, 0.015367016354512767, 0.013958725466325757,
        0.01401526229311461, 0.015207677916082742, 0.018091848558062514, 0.023528622000625984, 0.0299085218743938, 0.0354931229156069, 0.03958326026679166, 0.04226977829680207, 0.043921092397217955, 0.044900652903063276,
        0.045466303335254386, 0.05381703019040767, 0.05353550423823358, 0.05195921270897151, 0.0522363605369993, 0.0506641426809917, 0.047931507831812444, 0.04527408230187191, 0.03974973574346102, 0.03043562212203211,
        0.023327398912145105, 0.019752854937720516, 0.017265390894449128, 0.01519525663944351, 0.013983910342083109, 0.014035012810961124, 0.015210993764715285, 0.01809301013727284, 0.023528118729640033,
        0.029909807741631052, 0.035493977498364956, 0.03958358828144559, 0.04227061924022718, 0.043921244640191946, 0.04490084766168703, 0.045466267212281045, 0.054134672902558384, 0.05396521559566398,
        0.05355764550074188, 0.05290534152537343, 0.052225142800607485, 0.05087258334701482, 0.048787757013962214, 0.04463135393425868, 0.03975239577161662, 0.03294131093191334, 0.022941164138607483, 0.016908843579153385,
        0.014638532569446208, 0.013761546773856544, 0.013969365772756653, 0.015193305452872842, 0.01809524278572922, 0.0235355934507238, 0.02991439785544098, 0.035495437462774934, 0.03958416528753625, 0.04227060682410005,
        0.04392186154194195, 0.0449007167365654, 0.04546614111275887, 0.05265135660402788, 0.052580537434129, 0.052459321733869684, 0.05223436483508611, 0.05185425231001267, 0.05120458348595971, 0.050061871192671595,
        0.04815660823894315, 0.045183423151492534, 0.039197367230064624, 0.03303670415522745, 0.02460486416086882, 0.01752734327775131, 0.014233780981715976, 0.013890242792226271, 0.015130116808021649,
        0.018111532268680897, 0.02356337465534179, 0.029930743991266565, 0.0355035376797647, 0.03958839580981893, 0.04227154861697824, 0.04392256761758505, 0.04490065788482521, 0.04546561493066448]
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
      total_cost: [31491.232079098754, 30.96081925723572, 26.70958749269836, 16.61039398512726, 11.151652686847072, 8.328543346841316, 6.291167820915365, 3.881029457079662, 2.630783212310357, 2.3998396890455926,
        2.3394266013399703, 2.2973163048042564, 2.239521000659625, 2.1654884605455336, 2.1142713506254123, 2.2088703117298873, 2.717508110835511, 4.02541588031621, 6.384070589089167, 9.570138090401622,
        12.91353272711294, 15.766844614815142, 17.85552683019639, 19.233455130655187, 20.084742493395815, 70150.08238274851, 86075.9100608672, 15.012485780126696, 12.586897343718135, 8.421980463655512,
        7.130026123585238, 6.035342684577791, 3.88783525264779, 2.630068365382823, 2.3998127739276063, 2.339424304008701, 2.2973163047626737, 2.2395210006596273, 2.1654884605455336, 2.1142713506254123,
        2.2088703117298873, 2.717508110835511, 4.02541588031621, 6.384070589089167, 9.570138090401622, 12.91353272711294, 15.766844614815142, 17.85552683019639, 19.233455130655187, 20.084742493395815, 10422.129601483513,
        10394.330595983694, 9821.510674149624, 9.346802899973273, 6.961225903294077, 4.890282507822403, 4.472943827721933, 3.621595051666195, 2.6084088690192235, 2.3971093282908034, 2.339226909293575, 2.297287175422073,
        2.239522693082764, 2.1654884605355083, 2.1142713506254145, 2.2088703117298873, 2.717508110835511, 4.02541588031621, 6.384070589089167, 9.570138090401622, 12.91353272711294, 15.766844614815142, 17.85552683019639,
        19.233455130655187, 20.084742493395815, 16283.692920171537, 16787.641134905778, 17535.0015881698, 8455.586512245158, 6.702347574960232, 4.960909859690102, 3.206374060942225, 2.837899268214385, 2.502375945540054,
        2.381225070872709, 2.337115693185067, 2.297091393828977, 2.2395545777657158, 2.165470920590227, 2.114276074491138, 2.2088703117305166, 2.717508110835512, 4.02541588031621, 6.384070589089167, 9.570138090401622,
        12.91353272711294, 15.766844614815142, 17.85552683019639, 19.233455130655187, 20.084742493395815, 9840.970545948543, 9880.594134214532, 9605.90288508788, 8575.573361639763, 8603.655607949424, 5.826710545341697,
        4.427406549465724, 2.7561863959694506, 2.4269182683048944, 2.365483188232699, 2.334312221653702, 2.296792956884321, 2.239581516738103, 2.165581463436761, 2.114294820535052, 2.2088567448305376, 2.717505959887181,
        4.025415880337336, 6.384070589089163, 9.570138090401622, 12.91353272711294, 15.766844614815142, 17.85552683019639, 19.233455130655187, 20.084742493395815, 6871.480832640216, 6837.687195790411, 6836.104778828152,
        6861.583549703964, 6903.202855148615, 6918.257974301032, 1432.3142846975697, 4.374671062151068, 3.3490334749074693, 2.459822591729571, 2.3510120577015368, 2.3018825143748773, 2.241182490517857,
        2.1660550468268243, 2.1145392264486214, 2.2089262687809956, 2.717537384110523, 4.025424315879057, 6.384077861128733, 9.570138090462422, 12.913532727112957, 15.766844614815142, 17.85552683019639,
        19.233455130655187, 20.084742493395815, 5808.926622058086, 5801.283679763554, 5791.153042730506, 5771.215958856268, 5749.157418577408, 5707.261657341951, 5621.726153873532, 1891.547331377877, 4.131402698071805,
        3.390419180361543, 2.653649576601873, 2.323563630868889, 2.2488582515736995, 2.169118485354618, 2.1157929645241906, 2.209515982839519, 2.7177907536155512, 4.025515959414056, 6.38413392106566, 9.570155172719138,
        12.913526891122714, 15.766844614868115, 17.855526830196386, 19.233455130655187, 20.084742493395815, 3959.7087350933516, 3949.263927426562, 3925.274399368698, 3979.4076352078046, 3995.9263994192734,
        4052.387198892661, 4091.3037576219103, 3779.170032546711, 692.4262735597556, 3.632669435565411, 3.0732372288403536, 2.4680356240265198, 2.26947428893154, 2.1777964559681164, 2.1200140818878044,
        2.21165257185854, 2.7189795215518515, 4.026257320515744, 6.3846472807472034, 9.570377904672128, 12.913564848454946, 15.766851766717526, 17.855526783736316, 19.233455130679474, 20.084742493395826,
        1522.513072387765, 1517.4807074351227, 1508.6089234283268, 1493.4541459302459, 1468.6345219043535, 1429.7982548683278, 1352.504970610303, 1184.3919508725635, 621.8293163859961, 3.314424567405452,
        2.9674590676775168, 2.6171903380280668, 2.329025489653665, 2.2003478346194667, 2.131657788320687, 2.2182216431533366, 2.7231212140919427, 4.029100266828649, 6.386554394139523, 9.571526417800596,
        12.91408778687647, 15.766979221014351, 17.855561882422833, 19.23346995351401, 20.084754767008203, 4.4570746099003, 4.419438296069749, 4.377941509451163, 4.320499618559579, 4.241000830428908, 4.122994716897103,
        4.112545144910246, 3.7633853048710995, 3.548178071992219, 3.182770696709062, 2.943713923849576, 2.67451235588209, 2.442699765878684, 2.265850583005715, 2.1657218893725876, 2.2378933445046894, 2.7358036808389787,
        4.037961397764414, 6.392806571813224, 9.57546441838947, 12.91614657004407, 15.76789029039088, 17.855854995193788, 19.233525139336017, 20.08477877746363, 3.736285525754713, 3.730494140167259, 3.721609533786923,
        3.705601964959245, 3.6780614273413343, 3.6312336468847453, 3.552641206966379, 3.4310253450930883, 3.2838672819031336, 3.21250928906244, 3.092882056114526, 2.9488078133285702, 2.618458505593098,
        2.407265856365063, 2.26402639568169, 2.299058328007659, 2.7776778959588335, 4.067918487341258, 6.413571424735895, 9.588265711564564, 12.922887321619825, 15.770871658770414, 17.857003953763176, 19.23397347255032,
        20.08484826379971]
      velocity_term: [31487.0735418858, 30.95946342928211, 26.706838334606598, 16.60495897823403, 11.144288663957155, 8.319984998464443, 6.281823706778283, 3.8709627904956774, 2.619735708850947, 2.3868942491947185,
        2.322709714464339, 2.272782175519292, 2.1976015881264943, 2.074239127487653, 1.880930709384646, 1.6025014883681445, 1.2477668183650823, 0.8650796861228208, 0.528148550838343, 0.2911516943048775,
        0.15712723090307465, 0.09437038956080529, 0.06897183244197995, 0.0596824361199128, 0.05660806982504755, 70137.9979246496, 86063.66620694535, 15.011052283577383, 12.58407966262433, 8.415731039190534,
        7.121842600463387, 6.026090683447424, 3.877771433653204, 2.6190208137215514, 2.3868673633661093, 2.322707417063735, 2.2727821754776514, 2.197601588126499, 2.074239127487653, 1.880930709384646, 1.6025014883681445,
        1.2477668183650823, 0.8650796861228208, 0.528148550838343, 0.2911516943048775, 0.15712723090307465, 0.09437038956080529, 0.06897183244197995, 0.0596824361199128, 0.05660806982504755, 10419.216887636658,
        10391.54864752211, 9819.079462193611, 9.345315111764386, 6.95848640300924, 4.88315363208622, 4.463942064645924, 3.6115601334219187, 2.5973607421336693, 2.3841637256092065, 2.3225099489520318, 2.2727530431699376,
        2.197603280145594, 2.0742391274771115, 1.8809307093846457, 1.6025014883681445, 1.2477668183650823, 0.8650796861228208, 0.528148550838343, 0.2911516943048775, 0.15712723090307465, 0.09437038956080529,
        0.06897183244197995, 0.0596824361199128, 0.05660806982504755, 16274.418126780161, 16778.450607075283, 17526.028145291642, 8452.410404405799, 6.70074342353012, 4.9580041102125305, 3.1982156528350023,
        2.827985678678437, 2.4913310168213316, 2.368278782361287, 2.3203978506399006, 2.272556675975006, 2.1976347373723266, 2.074221465793584, 1.8809354296296947, 1.6025014883646176, 1.2477668183650814,
        0.8650796861228208, 0.528148550838343, 0.2911516943048775, 0.15712723090307465, 0.09437038956080529, 0.06897183244197995, 0.0596824361199128, 0.05660806982504755, 9821.96617889297, 9861.880815076287,
        9588.771433386019, 8564.468620212472, 8593.336654437002, 5.824845634063148, 4.424153022716149, 2.747558946035828, 2.415890916713702, 2.3525307030066203, 2.3175892898192005, 2.272254497856582, 2.1976568750616847,
        2.074327177278375, 1.880951997430003, 1.6024873525689356, 1.2477646680752355, 0.8650796861195759, 0.528148550838344, 0.2911516943048775, 0.15712723090307465, 0.09437038956080529, 0.06897183244197995,
        0.0596824361199128, 0.05660806982504755, 6846.064289344013, 6812.616128842802, 6811.385403317303, 6837.2592572248595, 6879.427027024251, 6895.268171553596, 1427.435999210224, 4.370760950993961,
        3.3419947058426107, 2.446834680335127, 2.33424720445138, 2.2773258151803426, 2.1992364645336924, 2.074774900687258, 1.881166262292269, 1.6025293659078153, 1.2477799266350167, 0.8650856439026913,
        0.5281561352258926, 0.2911516943018981, 0.15712723090307518, 0.09437038956080529, 0.06897183244197995, 0.0596824361199128, 0.05660806982504755, 5771.600594507711, 5764.1731074730305, 5754.237920406242,
        5734.895111435308, 5713.578295913116, 5672.698051468473, 5588.592099104891, 1880.404118690353, 4.125622233673999, 3.3807816200537166, 2.6363827595357385, 2.298889050194971, 2.2068204437563774, 2.077744499879533,
        1.8822974537453006, 1.6029638980891256, 1.247876052430202, 0.8650646195278672, 0.5281740865077417, 0.2911592014336642, 0.15712470069662282, 0.09437038955988739, 0.0689718324419799, 0.0596824361199128,
        0.05660806982504755, 3912.9703027464484, 3902.830282710371, 3879.3260744834174, 3932.556852171343, 3949.0423158649887, 4004.963788221503, 4043.9277358130166, 3736.4801510684533, 684.4408188671459,
        3.6221343133291315, 3.057297815351277, 2.441790064693808, 2.2269471668147443, 2.086046465996832, 1.8860891760982548, 1.604558277963541, 1.2484441740292753, 0.8651996685688664, 0.5282468592911578,
        0.2911915898022862, 0.15711206252556342, 0.09437284308881613, 0.06897169456102603, 0.05968243611974853, 0.05660806982504731, 1484.7805386408634, 1479.7959654453443, 1471.0143128200161, 1456.0261591213991,
        1431.5225344582677, 1393.3018185505782, 1317.4418447025446, 1152.178232154732, 603.4337551514549, 3.299299234415746, 2.9491808299628826, 2.5879973743239884, 2.283804849172796, 2.1069133361587524,
        1.8960807134049489, 1.6092453906029554, 1.25047704774745, 0.8659463909862428, 0.5284269865717679, 0.29122721884334746, 0.15711765785544976, 0.0943523817272714, 0.06898307991794525, 0.05968863281771399,
        0.05662027187163407, 4.382669311226331, 4.346183803889139, 4.306280951150482, 4.250868057524619, 4.174983148680752, 4.062989843234673, 4.059689555454168, 3.721710620264885, 3.510834657741706, 3.1521167290543257,
        2.9147482580979522, 2.636067653027594, 2.3869335168110277, 2.163615364703993, 1.9230462373370292, 1.621745618686309, 1.2558069870735458, 0.8678248297164243, 0.5289846592013216, 0.291377840077101,
        0.15715880352009887, 0.09437811596360181, 0.06899714436454692, 0.059678708768923894, 0.05662657657443195, 3.617691676467243, 3.612240549648027, 3.6039012653634277, 3.5888681195873873, 3.563021108175366,
        3.519101353787171, 3.4454271215844754, 3.331443896678848, 3.1916210095144355, 3.11968954131702, 3.0096379230154175, 2.8599229599180145, 2.5160101086191125, 2.2621119707494466, 1.9881557470631561,
        1.6533417155503158, 1.2696143187905697, 0.8731404800793487, 0.5307177590563458, 0.2917966497912691, 0.15727085893363021, 0.09440520705008236, 0.06899241968467942, 0.0597198432376928, 0.056591690955116666]
      force_term: [4.158537212955881, 0.0013558279536102392, 0.002749158091764476, 0.0054350068932229574, 0.007364022889916151, 0.008558348376873923, 0.009344114137081519, 0.0100666665839853, 0.011047503459410463,
        0.01294543985087393, 0.016716886875631855, 0.024534129284964096, 0.041919412533129766, 0.09124933305788191, 0.2333406412407671, 0.6063688233617421, 1.4697412924704263, 3.160336194193389, 5.855922038250824,
        9.278986396096741, 12.756405496209887, 15.672474225254348, 17.786554997754415, 19.173772694535273, 20.028134423570773, 12.084458098968048, 12.2438539218794, 0.0014334965493147385, 0.002817681093800586,
        0.006249424464978108, 0.008183523121851477, 0.009252001130366009, 0.010063818994585683, 0.011047551661272484, 0.012945410561496375, 0.01671688694496523, 0.02453412928502316, 0.041919412533129724,
        0.09124933305788191, 0.2333406412407671, 0.6063688233617421, 1.4697412924704263, 3.160336194193389, 5.855922038250824, 9.278986396096741, 12.756405496209887, 15.672474225254348, 17.786554997754415,
        19.173772694535273, 20.028134423570773, 2.912713846864245, 2.781948461583007, 2.431211956007199, 0.0014877882088860806, 0.0027395002848370183, 0.007128875736182455, 0.009001763076007368, 0.010034918244277326,
        0.01104812688555442, 0.012945602681595681, 0.016716960341543026, 0.02453413225213498, 0.0419194129371718, 0.09124933305839524, 0.23334064124076712, 0.6063688233617421, 1.4697412924704263, 3.160336194193389,
        5.855922038250824, 9.278986396096741, 12.756405496209887, 15.672474225254348, 17.786554997754415, 19.173772694535273, 20.028134423570773, 9.274793391366899, 9.190527830483548, 8.973442878146525,
        3.17610783934975, 0.0016041514301111453, 0.0029057494775702897, 0.008158408107221501, 0.009913589535947676, 0.011044928718721977, 0.012946288511421097, 0.01671784254516611, 0.024534717853972543,
        0.04191984039338718, 0.09124945479664404, 0.23334064486144457, 0.6063688233658978, 1.4697412924704272, 3.160336194193389, 5.855922038250824, 9.278986396096741, 12.756405496209887, 15.672474225254348,
        17.786554997754415, 19.173772694535273, 20.028134423570773, 19.004367055577852, 18.713319138244138, 17.13145170185707, 11.104741427295414, 10.318953512424017, 0.0018649112785501464, 0.0032535267495741793,
        0.008627449933621918, 0.01102735159119257, 0.01295248522607859, 0.016722931834501506, 0.02453845902773921, 0.04192464167641717, 0.09125428615838585, 0.2333428231050495, 0.6063693922616032, 1.4697412918119461,
        3.1603361942177592, 5.855922038250819, 9.278986396096741, 12.756405496209887, 15.672474225254348, 17.786554997754415, 19.173772694535273, 20.028134423570773, 25.416543296205894, 25.07106694761258,
        24.719375510853503, 24.3242924791047, 23.775828124362036, 22.989802747437082, 4.878285487345037, 0.003910111157108706, 0.007038769064859734, 0.01298791139444279, 0.01676485325015674, 0.02455669919453434,
        0.041946025984163984, 0.0912801461395668, 0.23337296415635192, 0.6063969028731804, 1.4697574574755088, 3.1603386719763686, 5.8559217259028475, 9.27898639616053, 12.756405496209899, 15.672474225254348,
        17.786554997754415, 19.173772694535273, 20.028134423570773, 37.32602755037413, 37.09387222372274, 36.91512232426773, 36.32084742096311, 35.57912266429591, 34.56360587347935, 33.13405476864, 11.143212687522784,
        0.005780464397806544, 0.009637560307826202, 0.017266817066135233, 0.024674580673917354, 0.04203780781732126, 0.09137398547508549, 0.23349551077889114, 0.606552084750394, 1.4699147011853486, 3.16045133988619,
        5.855959834557916, 9.278995971285465, 12.75640219042608, 15.672474225308232, 17.786554997754415, 19.173772694535273, 20.028134423570773, 46.65931381142245, 46.35444861997469, 45.86904941381865,
        46.77327596093855, 46.80812218956049, 47.35075161028632, 47.34140765190543, 42.68988147825523, 7.985454692609352, 0.010535122236281131, 0.015939413489077976, 0.026245559332711776, 0.042527122116796726,
        0.0917499899712848, 0.2339249057895508, 0.6070942938950011, 1.4705353475225753, 3.1610576519468747, 5.856400421456046, 9.279186314869838, 12.756452785929378, 15.672478923628724, 17.78655508917528,
        19.17377269455973, 20.02813442357079, 37.73253374690142, 37.68474198977894, 37.59461060831143, 37.427986808847464, 37.11198744608469, 36.49643631774917, 35.063125907758625, 32.21371871783137, 18.39556123454138,
        0.015125332989707554, 0.018278237714633164, 0.029192963704079755, 0.04522064048086936, 0.09343449846071575, 0.23557707491573965, 0.6089762525503818, 1.4726441663444882, 3.1631538758424065, 5.858127407567756,
        9.28029919895725, 12.756970129021028, 15.67262683928708, 17.78657880250488, 19.173781320696307, 20.028134495136566, 0.07440529867397197, 0.07325449218061025, 0.07166055830068166, 0.06963156103495982,
        0.06601768174814993, 0.06000487366243041, 0.05285558945607819, 0.04167468460621453, 0.037343414250514254, 0.030653967654734875, 0.028965665751625715, 0.03844470285449439, 0.055766249067655746, 0.1022352183017243,
        0.24267565203555738, 0.6161477258183806, 1.479996693765434, 3.1701365680479934, 5.863821912611909, 9.284086578312369, 12.758987766523974, 15.673512174427284, 17.786857850829243, 19.173846430567107,
        20.02815220088921, 0.11859384928746786, 0.11825359051923148, 0.11770826842349774, 0.1167338453718585, 0.11504031916596805, 0.11213229309757622, 0.10721408538190241, 0.09958144841424137, 0.09224627238869795,
        0.09281974774541897, 0.08324413309910784, 0.08888485341055535, 0.10244839697398736, 0.14515388561561743, 0.2758706486185328, 0.6457166124573419, 1.5080635771682647, 3.1947780072619087, 5.882853665679544,
        9.2964690617733, 12.765616462686195, 15.676466451720321, 17.788011534078507, 19.174253629312645, 20.028256572844604]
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
      total_cost: [109251.193031224, 184.82295597508772, 242.63262686041645, 242.70287289468217, 164.06455110845465, 145.6476330242012, 123.43700690211887, 61.85665339619483, 26.47523847543125, 25.594110128165433,
        24.739572432515306, 23.416592879492438, 21.372530062089854, 18.51055353974757, 15.141032655423611, 12.158648051090694, 10.549606551875158, 10.455329591057826, 11.18094760466494, 12.033128077095258,
        12.705620775792232, 13.156490339502279, 13.435283386837797, 13.600437334020588, 13.696009246838953, 126258.01119266183, 150799.5797687163, 42175.40924084528, 159.39133602118156, 114.70584466974182,
        108.58723000868022, 109.2175749821544, 63.435851267869694, 26.473888794577366, 25.5939837407946, 24.739569272425456, 23.41659287945387, 21.37253006208985, 18.51055353974757, 15.141032655423611,
        12.158648051090694, 10.549606551875158, 10.455329591057826, 11.18094760466494, 12.033128077095258, 12.705620775792232, 13.156490339502279, 13.435283386837797, 13.600437334020588, 13.696009246838953,
        17227.191322913528, 14843.396452041206, 15473.03172715163, 24957.679249723387, 87.0795259216807, 60.13976834718258, 59.66720400903155, 51.05630513451716, 26.421788524302247, 25.590748938377466,
        24.739497782596892, 23.41659536648205, 21.37253330236137, 18.51055353974041, 15.14103265542362, 12.158648051090694, 10.549606551875158, 10.455329591057826, 11.18094760466494, 12.033128077095258,
        12.705620775792232, 13.156490339502279, 13.435283386837797, 13.600437334020588, 13.696009246838953, 18427.86077721743, 13319.825159878103, 10978.906750914754, 10079.350241722957, 9821.020601159284,
        1050.9041659408058, 33.720329962400676, 28.30298368348871, 26.197827727502073, 25.569697840498886, 24.73846961494179, 23.41707706526441, 21.372632879755084, 18.51056235050286, 15.141028614865194,
        12.158648051074328, 10.549606551875165, 10.455329591057826, 11.18094760466494, 12.033128077095258, 12.705620775792232, 13.156490339502279, 13.435283386837797, 13.600437334020588, 13.696009246838953,
        9365.203037983183, 9398.707322745606, 9455.389295319841, 9498.591836407168, 9459.154406046957, 9158.61972327157, 1442.4880774521343, 27.337580218154347, 26.125479695634198, 25.563336725480777, 24.743448053360282,
        23.421320594766506, 21.37461971994552, 18.511186306651805, 15.141132896533447, 12.158630732213158, 10.549604626806346, 10.455329591066587, 11.180947604664944, 12.033128077095258, 12.705620775792232,
        13.156490339502279, 13.435283386837797, 13.600437334020588, 13.696009246838953, 7313.556287945742, 7307.445209150468, 7292.695704933448, 7263.623755012775, 6693.4764380061215, 6444.983923977312,
        6185.4465643095355, 5006.966286770284, 35.05892069988904, 25.80079694943744, 24.804882370532297, 23.445601018706583, 21.384492028604747, 18.51498349891418, 15.14238433172491, 12.158976817518807,
        10.54965626910407, 10.455346456353704, 11.180940892376896, 12.033128077110879, 12.70562077579223, 13.156490339502279, 13.435283386837797, 13.600437334020588, 13.696009246838953, 5732.813102326129,
        5736.043908671478, 5739.22834661435, 5728.785894959979, 5715.3713200279835, 5691.100380661677, 5575.218452772075, 5234.670762267144, 4498.255352563967, 488.7124661061102, 25.583288448341175, 23.551397193510375,
        21.42228517446338, 18.52999232106932, 15.147891364974555, 12.160732024203586, 10.550154730048249, 10.455424698639144, 11.180959142545625, 12.0331419158, 12.705623188677862, 13.156490339509698, 13.435283386837796,
        13.600437334020588, 13.696009246838953, 4052.0974164911195, 4042.7041076954943, 4021.471045991328, 3998.761855811794, 3941.348611733755, 3858.103205863298, 3761.7444389402017, 3611.9146837695225,
        3349.464786069867, 1484.5338139600294, 527.937251841531, 24.057785530320224, 21.5503214372375, 18.57931455515726, 15.166869010291107, 12.167320120941488, 10.552279269836117, 10.456113874690109,
        11.181164146991506, 12.03320522279458, 12.70559338701879, 13.156491506104182, 13.435290311435587, 13.600437334023228, 13.696009246838955, 1115.4238937390114, 1112.146142268874, 1106.2166926413852,
        1095.7060063630427, 1076.8856904409085, 1044.8259093502447, 987.7716914764176, 881.9882168931961, 597.6398693926336, 415.3230251502247, 215.85006278596927, 24.989178199754292, 21.92411791089485,
        18.725809717096553, 15.225572740462045, 12.188899630752022, 10.559764383347108, 10.458571372700225, 11.181977518299618, 12.033405483938544, 12.705673436344718, 13.156497146257074, 13.435270140193895,
        13.600433750415998, 13.696010417166335, 108.66065253908269, 107.74049460943856, 106.00254141069018, 103.08520176874384, 95.42929802663235, 81.24473799573286, 72.70645171338737, 59.642409024912425,
        42.70895249598169, 32.89853947236964, 29.18000174839819, 25.773643692153005, 22.493238291381697, 19.040735221606532, 15.371081503493528, 12.251493293791915, 10.583559248973076, 10.46683045084512,
        11.184604670662207, 12.034264836897169, 12.70591072314259, 13.156572431958502, 13.43532186720624, 13.600412840871268, 13.696003812468355, 39.80105178253398, 39.710525655665194, 39.55129610701098,
        39.26962673713703, 38.77535311004728, 37.90978353354738, 36.445955944839135, 34.36120889091214, 32.74607735964668, 30.5363177978374, 28.065182772314095, 25.607127518954442, 22.8182437171193, 19.417422705909498,
        15.622324428519054, 12.385658383535008, 10.651078568190053, 10.494049497582463, 11.193807234148142, 12.037112489979489, 12.706806790577577, 13.156803180441859, 13.43534996019593, 13.60043974036278,
        13.69602386565807]
      velocity_term: [109235.12278260576, 184.81894882336627, 242.6262589556996, 242.6940461073475, 164.05142731359354, 145.63166275080079, 123.41897094629613, 61.83779525440713, 26.453835852103357, 25.563205163578765,
        24.686371387677536, 23.30096893881239, 21.084157444204944, 17.782446784451192, 13.43958523768165, 8.71000940266778, 4.708133218689171, 2.1510155486072606, 0.8804263382227275, 0.3554141918686366,
        0.16272490423213978, 0.09697273939292356, 0.07555068663125616, 0.06881045258224837, 0.06672933047726542, 126236.06424568387, 150776.63879275086, 42167.31042872955, 159.3860186294372, 114.69512558284794,
        108.57250014128302, 109.19993680827439, 63.416923176752604, 26.452485863558238, 25.563078749683037, 24.68636822700776, 23.300968938773153, 21.08415744420494, 17.782446784451192, 13.43958523768165,
        8.71000940266778, 4.708133218689171, 2.1510155486072606, 0.8804263382227275, 0.3554141918686366, 0.16272490423213978, 0.09697273939292356, 0.07555068663125616, 0.06881045258224837, 0.06672933047726542,
        17221.346620348366, 14838.779460715346, 15468.561671152902, 24950.838684985636, 87.07346622053736, 60.1281380205392, 59.651484355937995, 51.03768251008918, 26.40038260393338, 25.559842774326782,
        24.686296030477166, 23.30097126514475, 21.084160676752383, 17.7824467844393, 13.439585237681639, 8.71000940266778, 4.708133218689171, 2.1510155486072606, 0.8804263382227275, 0.3554141918686366,
        0.16272490423213978, 0.09697273939292356, 0.07555068663125616, 0.06881045258224837, 0.06672933047726542, 18417.177156511774, 13312.636768392826, 10973.486754757618, 10074.6095360843, 9816.607894265686,
        1050.4115172685556, 33.706485215277915, 28.28593494238654, 26.176425683610336, 25.538785041566303, 24.685258280179482, 23.301444665771413, 21.084256446234242, 17.78245474173906, 13.439580908423759,
        8.71000940262817, 4.708133218689174, 2.1510155486072606, 0.8804263382227275, 0.3554141918686366, 0.16272490423213978, 0.09697273939292356, 0.07555068663125616, 0.06881045258224837, 0.06672933047726542,
        9349.051561576594, 9382.843807423445, 9440.020064637803, 9483.990107275644, 9445.875044574812, 9147.074666939912, 1440.9443314985483, 27.320875399847743, 26.10406016690931, 25.532385463644417, 24.690188115556424,
        23.305639731623707, 21.086196046169317, 17.78304516873298, 13.439671659461915, 8.709989931518454, 4.7081318452222485, 2.1510155485771736, 0.8804263382227276, 0.3554141918686366, 0.16272490423213978,
        0.09697273939292356, 0.07555068663125616, 0.06881045258224837, 0.06672933047726542, 7287.51782900001, 7281.470377265444, 7267.010179393897, 7238.335474156713, 6669.758869217241, 6422.573053235099,
        6164.85951854931, 4990.863662759171, 35.03498372901069, 25.76934945263807, 24.751325281002885, 23.329708668927633, 21.095870766130062, 17.78664033647402, 13.440751507157316, 8.710247319163416, 4.708160641894853,
        2.151032131662143, 0.8804197567522124, 0.3554141918621304, 0.16272490423213998, 0.09697273939292356, 0.07555068663125616, 0.06881045258224837, 0.06672933047726542, 5698.358569131238, 5701.684670206092,
        5704.973218838326, 5694.728923569009, 5681.544643644362, 5657.705643690178, 5542.717994980227, 5203.655517022172, 4470.308836127102, 485.1186118650758, 25.524464220876954, 23.43430856392036, 21.132864876308428,
        17.80090252337996, 13.445558535106553, 8.711474946847236, 4.708393088795017, 2.1510291195899574, 0.8804203759657379, 0.35542556218426424, 0.16272696010621732, 0.09697273939203484, 0.07555068663125616,
        0.06881045258224837, 0.06672933047726542, 4005.195679089042, 3995.8882461746152, 3974.869967123371, 3952.6722840629436, 3895.885147634036, 3813.8051202125976, 3719.3109122444766, 3572.013101642235,
        3312.797443184539, 1466.0617348349401, 518.8472201498544, 23.931456060820345, 21.257145321384485, 17.847312014510816, 13.462024839448471, 8.716187163083372, 4.7094449058524415, 2.1512614897744133,
        0.8804784711646654, 0.35546168234357745, 0.162690969441639, 0.09697362468835105, 0.0755576477077726, 0.06881045258212957, 0.06672933047726534, 1082.1594111621791, 1078.9353991346563, 1073.1018186786198,
        1062.7619129154382, 1044.2598071281536, 1012.809270759655, 957.0672360262737, 853.7696057288225, 577.7705072341207, 400.7197671022634, 207.42638460520698, 24.82497687508057, 21.609888313145035,
        17.981324169267626, 13.510937487082487, 8.73094190451292, 4.713199506680914, 2.1521124980824675, 0.8807193946584788, 0.35548468481409307, 0.16272235006655827, 0.09696863376818009, 0.0755415754121154,
        0.06880650852112255, 0.06673049703024984, 99.76364375956854, 98.92880390354095, 97.35311041265865, 94.71884488208809, 87.82435241495452, 75.02425306040965, 67.26770531275204, 55.78081683611436,
        41.07665399687041, 32.28257625094934, 28.80679007773554, 25.457594079887386, 22.07465529630573, 18.233065575668554, 13.617296025482515, 8.766604827108443, 4.722963558753823, 2.1546785947039613,
        0.8813849194522316, 0.3557223934369949, 0.1627717258643102, 0.09699035100664768, 0.07558214559776093, 0.06878011116627704, 0.06672414177234173, 38.486469722617386, 38.402334245006315, 38.254260861308424,
        37.99246094511028, 37.533173609101986, 36.73022261808395, 35.36852769446517, 33.391565416797135, 31.798114152611035, 29.628385888108134, 27.21022130587064, 24.796654225390213, 21.97822518206328,
        18.303526363502833, 13.679139303941806, 8.797629877988403, 4.733853027754101, 2.159370493626807, 0.8832921152289391, 0.35637039487579847, 0.16301502400920082, 0.09703182759849355, 0.07555041049222792,
        0.06879267436389201, 0.06673590575219074]
      force_term: [16.070248618332137, 0.004007151721481875, 0.006367904716885719, 0.008826787334769699, 0.013123794861169645, 0.015970273400356713, 0.018035955822735678, 0.018858141787704955, 0.0214026233278895,
        0.030904964586663263, 0.053201044837784005, 0.11562394068004994, 0.28837261788489654, 0.7281067552963776, 1.7014474177419783, 3.448638648422926, 5.841473333185992, 8.304314042450578, 10.300521266442201,
        11.677713885226636, 12.542895871560102, 13.05951760010937, 13.359732700206536, 13.531626881438337, 13.62927991636168, 21.946946977974, 22.94097596549649, 8.098812115728872, 0.005317391744405256,
        0.010719086893897074, 0.014729867397184945, 0.017638173880043483, 0.01892809111706892, 0.021402931019138538, 0.030904991111565683, 0.053201045417706996, 0.11562394068071977, 0.2883726178848965,
        0.7281067552963776, 1.7014474177419783, 3.448638648422926, 5.841473333185992, 8.304314042450578, 10.300521266442201, 11.677713885226636, 12.542895871560102, 13.05951760010937, 13.359732700206536,
        13.531626881438337, 13.62927991636168, 5.844702565165219, 4.616991325866579, 4.470055998728806, 6.840564737742628, 0.006059701143374911, 0.011630326643386311, 0.015719653093571092, 0.018622624427981644,
        0.021405920368868982, 0.030906164050679863, 0.05320175211970513, 0.11562410133727716, 0.2883726256089843, 0.7281067553011169, 1.7014474177419772, 3.448638648422926, 5.841473333185992, 8.304314042450578,
        10.300521266442201, 11.677713885226636, 12.542895871560102, 13.05951760010937, 13.359732700206536, 13.531626881438337, 13.62927991636168, 10.683620705631233, 7.188391485275659, 5.4199961571488675,
        4.740705638672776, 4.412706893595091, 0.49264867224984454, 0.01384474712276024, 0.017048741102140566, 0.021402043891746343, 0.030912798932581604, 0.053211334762294546, 0.1156323994929703, 0.28837643352082354,
        0.7281076087638003, 1.7014477064414477, 3.4486386484461446, 5.841473333185991, 8.304314042450578, 10.300521266442201, 11.677713885226636, 12.542895871560102, 13.05951760010937, 13.359732700206536,
        13.531626881438337, 13.62927991636168, 16.151476406589463, 15.86351532216278, 15.369230682037392, 14.601729131526366, 13.279361472151828, 11.54505633166279, 1.5437459535854696, 0.01670481830660145,
        0.021419528724889128, 0.03095126183637737, 0.053259937803849196, 0.11568086314279492, 0.2884236737762136, 0.7281411379188245, 1.7014612370715385, 3.4486408006947187, 5.8414727815841125, 8.30431404248942,
        10.300521266442201, 11.677713885226636, 12.542895871560102, 13.05951760010937, 13.359732700206536, 13.531626881438337, 13.62927991636168, 26.03845894572531, 25.974831885021626, 25.685525539547694,
        25.288280856057654, 23.717568788877923, 22.41087074221871, 20.58704576022075, 16.10262401111511, 0.023936970878336315, 0.031447496799361235, 0.053557089529396376, 0.11589234977897694, 0.28862126247468645,
        0.7283431624401423, 1.7016328245675945, 3.448729498355396, 5.841495627209206, 8.30431432469156, 10.300521135624678, 11.677713885248743, 12.5428958715601, 13.05951760010937, 13.359732700206536, 13.531626881438337,
        13.62927991636168, 34.45453319489019, 34.35923846538658, 34.255127776023805, 34.056971390970006, 33.826676383622285, 33.39473697149977, 32.5004577918472, 31.0152452449726, 27.946516436865213, 3.593854241033823,
        0.058824227464222986, 0.11708862959001105, 0.2894202981549481, 0.7290897976893461, 1.702332829868001, 3.4492570773563473, 5.841761641253223, 8.304395579049181, 10.300538766579878, 11.677716353615748,
        12.542896228571639, 13.059517600117678, 13.359732700206536, 13.531626881438337, 13.62927991636168, 46.90173740208024, 46.81586152088015, 46.601078867955074, 46.08957174884707, 45.46346409972204,
        44.29808565069935, 42.43352669572697, 39.90158212728835, 36.667342885328075, 18.472079125089586, 9.090031691676597, 0.1263294694998808, 0.2931761158530135, 0.7320025406464318, 1.7048441708426223,
        3.451132957858115, 5.84283436398367, 8.304852384915694, 10.300685675826832, 11.677743540450997, 12.54290241757714, 13.059517881415832, 13.359732663727826, 13.531626881441117, 13.62927991636168,
        33.26448257683255, 33.21074313421744, 33.114873962765614, 32.94409344760475, 32.62588331275472, 32.016638590589714, 30.704455450143975, 28.218611164373122, 19.86936215851338, 14.6032580479616, 8.423678180762192,
        0.16420132467371104, 0.31422959774982095, 0.7444855478289263, 1.714635253379564, 3.4579577262390884, 5.846564876666193, 8.306458874617757, 10.301258123641144, 11.677920799124443, 12.54295108627815,
        13.05952851248889, 13.359728564781783, 13.531627241894881, 13.629279920136076, 8.897008779514106, 8.811690705897599, 8.649430998031617, 8.366356886655769, 7.604945611677831, 6.22048493532318, 5.438746400635296,
        3.86159218879808, 1.63229849911131, 0.6159632214203062, 0.3732116706626488, 0.3160496122656028, 0.4185829950759663, 0.8076696459379893, 1.7537854780110202, 3.484888466683465, 5.860595690219251,
        8.312151856141156, 10.303219751209962, 11.67854244346017, 12.54313899727829, 13.059582080951856, 13.35973972160848, 13.531632729704997, 13.629279670696013, 1.3145820599165965, 1.3081914106589014,
        1.297035245702589, 1.2771657920267434, 1.2421795009452983, 1.1795609154634386, 1.0774282503739563, 0.969643474115029, 0.9479632070356467, 0.9079319097292573, 0.85496146644346, 0.8104732935642045,
        0.8400185350560238, 1.1138963424066632, 1.9431851245772482, 3.588028505546622, 5.917225540435953, 8.334679003955658, 10.3105151189192, 11.680742095103682, 12.543791766568358, 13.059771352843368,
        13.359799549703698, 13.5316470659989, 13.629287959905886]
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
      total_cost: [17672.743563401888, 49234.26879721084, 60013.53858104141, 31.590333508359645, 27.324826644498692, 23.187979857594286, 21.780837601803952, 16.459794831339543, 3.4137302841733304, 2.972758975605543,
        2.873538838774989, 2.7429498963676933, 2.5500203460343327, 2.296692380861172, 2.0414398753701484, 1.9170699747604252, 2.0601213225409083, 2.468749970794501, 2.9870805729772547, 3.4531308949100294,
        3.7970780675009967, 4.023089400888187, 4.161952321484258, 4.244061853112806, 4.291552453279162, 36722.86183313123, 38411.27471233219, 23.589118250113554, 22.134878059516694, 16.566134546131742,
        16.975684104995047, 18.347884893387, 15.871781710931025, 3.4720750110359733, 2.972710478477025, 2.873539121166053, 2.742949896350594, 2.5500203460343314, 2.296692380861172, 2.0414398753701484, 1.9170699747604252,
        2.0601213225409083, 2.468749970794501, 2.9870805729772547, 3.4531308949100294, 3.7970780675009967, 4.023089400888187, 4.161952321484258, 4.244061853112806, 4.291552453279162, 6925.247083677621,
        5375.704982061497, 4890.666826658357, 3352.6264993354066, 11.6481273138964, 7.939784508511327, 8.332310644406197, 10.332038474300642, 3.545411777727735, 2.9712592116223924, 2.8734650486417324, 2.74295483863798,
        2.550021414294271, 2.29669238086012, 2.041439875370152, 1.9170699747604252, 2.0601213225409083, 2.468749970794501, 2.9870805729772547, 3.4531308949100294, 3.7970780675009967, 4.023089400888187,
        4.161952321484258, 4.244061853112806, 4.291552453279162, 2813.924928819439, 2801.4764629318706, 2877.5320932715313, 3074.7325913313816, 2702.8691791390847, 6.80098103149103, 4.062021648341356, 3.8136982414618776,
        3.0738735553696266, 2.9622398500300444, 2.872592001155353, 2.7429394435865135, 2.5500400158024177, 2.296695216735114, 2.0414410661813456, 1.917069974761945, 2.060121322540906, 2.468749970794501,
        2.9870805729772547, 3.4531308949100294, 3.7970780675009967, 4.023089400888187, 4.161952321484258, 4.244061853112806, 4.291552453279162, 2316.5164408021838, 2334.943829529795, 2328.287188707761,
        2284.3633437505305, 1737.067503569826, 1224.6101675506065, 5.775677827858433, 3.1417810284022063, 3.0155020384094904, 2.9537948074958376, 2.871774728132282, 2.7431609932122547, 2.550235593426436,
        2.2967652060656123, 2.0414622440175756, 1.9170704828975418, 2.060123377287986, 2.468749970803609, 2.9870805729772534, 3.4531308949100294, 3.7970780675009967, 4.023089400888187, 4.161952321484258,
        4.244061853112806, 4.291552453279162, 1534.185331551172, 1533.6911895624644, 1530.7848135009708, 1525.3949529040901, 1515.7783467889785, 1497.2557393190516, 1344.6653024498771, 236.18967878064788,
        4.1294805971832504, 2.9894028472069367, 2.880576925112493, 2.746571084914841, 2.5515404492087836, 2.2972548580176473, 2.0416643167132364, 1.917149019840468, 2.0601412191384654, 2.4687465207567882,
        2.987080576811617, 3.453130894920051, 3.7970780675009967, 4.023089400888187, 4.161952321484258, 4.244061853112806, 4.291552453279162, 1256.9852879787743, 1254.6405145390993, 1249.9664009782862,
        1238.966092442583, 1218.9424732973544, 1189.7995226778398, 1147.3936050708376, 1077.33800600114, 133.45923372455488, 100.08558856900069, 3.174657220641758, 2.7629182591879675, 2.556984057488748,
        2.299435003697591, 2.0425172060511225, 1.917476600900828, 2.0602640797662612, 2.4687775837427712, 2.9870928835594017, 3.4531290972561135, 3.797079432831896, 4.023089400893069, 4.161952321484258,
        4.244061853112806, 4.291552453279162, 1071.3353127887694, 1070.8648888092773, 1069.5665243767048, 1066.310375891444, 1060.3895274905858, 1052.0869676922555, 1038.7822908561716, 994.972851704126,
        543.8389699185103, 449.4867904601186, 4.016209208267367, 2.920955450106648, 2.5753343105894246, 2.3064509290077475, 2.0455467294865475, 1.9188086829209097, 2.060860722005064, 2.469037824858833,
        2.987170790854051, 3.4531640235592427, 3.7970803466753047, 4.023090481525606, 4.1619539644715, 4.244061853114583, 4.291552453279161, 431.12724913446266, 428.2957768480804, 421.3218817393911, 411.2356165224418,
        392.43541617814816, 263.72483533715666, 258.43923756156533, 251.00995152260435, 228.06994272466994, 46.97328395933071, 3.403912087339015, 3.0848979749335506, 2.63036464395346, 2.328167921551307,
        2.0549933986569053, 1.9230874027460652, 2.062847814218498, 2.4699243251408567, 2.9875216677186565, 3.453283935586715, 3.797116257800741, 4.023096816050602, 4.161948774693527, 4.244063750683969,
        4.291552455743121, 4.478308055460447, 4.441555783219716, 4.394776669984368, 4.309768618269821, 4.206851522686885, 4.136552827444319, 4.070650315796774, 4.015205543378926, 3.9357079962049273, 3.794154575810276,
        3.3771287299510924, 3.023089111877839, 2.7002440597071784, 2.3749388017280593, 2.0810467436006523, 1.9363927470211377, 2.06939285467909, 2.4728879713887966, 2.988759716065061, 3.4537337043363987,
        3.797269125727577, 4.023152854912265, 4.161966491776393, 4.244062607964354, 4.2915503219147215, 6.225507987742057, 6.202363542681672, 6.161570581521334, 6.089845335120882, 5.964623673069257, 5.750034894559533,
        5.3935291982486335, 4.835634369360748, 4.135740546611611, 3.6725104751090516, 3.347359835334479, 3.066437518515343, 2.765405203039682, 2.4433782091549285, 2.1345288095794337, 1.9719338522737444,
        2.0898378931689003, 2.48302997372229, 2.992929744684808, 3.4552805301107963, 3.797805034729808, 4.023327753560137, 4.162026031163672, 4.244089522621833, 4.291554179455682]
      velocity_term: [17662.73242123999, 49216.77908381242, 59994.01391822178, 31.586350299162934, 27.320168054017174, 23.1821182147904, 21.77403410088641, 16.4522597349783, 3.4064102640972473, 2.9631818608758365,
        2.8590797821215883, 2.716373814802831, 2.4897720032720057, 2.148328499225289, 1.6878616208690242, 1.1621968153925977, 0.6817274422812573, 0.34161389695847527, 0.15354184509354168, 0.06856727738009823,
        0.03537793450106772, 0.023612923105185826, 0.01971026865573765, 0.01849694835015428, 0.01813648093304482, 36703.437867588975, 38393.05207291145, 23.587956623229836, 22.13312886499116, 16.5621481571102,
        16.970198228217825, 18.341322764004612, 15.864286893718644, 3.4647421890663113, 2.9631333540439324, 2.8590800644022014, 2.7163738147855865, 2.489772003272005, 2.148328499225289, 1.6878616208690242,
        1.1621968153925977, 0.6817274422812573, 0.34161389695847527, 0.15354184509354168, 0.06856727738009823, 0.03537793450106772, 0.023612923105185826, 0.01971026865573765, 0.01849694835015428, 0.01813648093304482,
        6917.676289311704, 5370.348930464521, 4886.263721779792, 3349.7268191457542, 11.646194042007469, 7.9355543248684555, 8.326620703910773, 10.32503889929501, 3.5380505703628558, 2.961682075363961,
        2.8590058693162836, 2.7163787064350284, 2.489773070645067, 2.1483284992232883, 1.6878616208690245, 1.1621968153925977, 0.6817274422812573, 0.34161389695847527, 0.15354184509354168, 0.06856727738009823,
        0.03537793450106772, 0.023612923105185826, 0.01971026865573765, 0.01849694835015428, 0.01813648093304482, 2809.949324542404, 2797.530870229231, 2873.4880983515977, 3070.514003607811, 2699.058488888467,
        6.7987162783026305, 4.056987125890532, 3.807456470241222, 3.066610471086877, 2.952662561340216, 2.8581308238207166, 2.716361338050076, 2.489790760486817, 2.1483312180847607, 1.6878628162575313,
        1.1621968153889446, 0.6817274422812569, 0.34161389695847527, 0.15354184509354168, 0.06856727738009823, 0.03537793450106772, 0.023612923105185826, 0.01971026865573765, 0.01849694835015428, 0.01813648093304482,
        2307.2630310582645, 2325.810214754825, 2319.6291472349944, 2276.5359743829304, 1732.2586947721886, 1221.0080892534443, 5.772833959748308, 3.135804135225924, 3.0082495591437786, 2.944210784522727,
        2.85730307088956, 2.7165707913420443, 2.4899755353635364, 2.1483935945888697, 1.6878805907724397, 1.1621970399479535, 0.6817292700614779, 0.3416138969543915, 0.15354184509354188, 0.06856727738009823,
        0.03537793450106772, 0.023612923105185826, 0.01971026865573765, 0.01849694835015428, 0.01813648093304482, 1517.1812055841222, 1516.8505914722396, 1514.1799060012934, 1509.203061605984, 1500.2555306046586,
        1482.6690208993816, 1332.5282834114557, 233.39989138705948, 4.123112381855094, 2.9797203941507466, 2.8660344585147675, 2.7199257659310097, 2.491233368181338, 2.1488369072296787, 1.6880414618169988,
        1.1622498240836374, 0.6817376565074211, 0.3416100799163617, 0.15354172423274154, 0.06856727737883808, 0.03537793450106768, 0.023612923105185826, 0.01971026865573765, 0.01849694835015428, 0.01813648093304482,
        1232.948592469307, 1230.662894811572, 1226.060394534042, 1215.169856710752, 1195.3405280553889, 1166.545989814569, 1124.7386301347065, 1055.7610380064643, 130.23589910823648, 97.40005479627085,
        3.1569735492956017, 2.735933612989415, 2.496483305504249, 2.1508456649239496, 1.6887245441336078, 1.1624325088244234, 0.681772293082366, 0.3416079726792254, 0.15354975604633783, 0.06856537325396253,
        0.035379280822492594, 0.02361292310499117, 0.019710268655737627, 0.01849694835015428, 0.01813648093304482, 1041.4260164614486, 1040.9871069452581, 1039.7463827849863, 1036.5819572928683, 1030.7887083067426,
        1022.7572666097815, 1009.8986694718035, 967.0818048078692, 527.3769870600482, 434.519706594933, 3.98891949660862, 2.888544068505569, 2.5138827908366435, 2.1571919188852493, 1.691150525170048, 1.1632458632316767,
        0.6820021201452577, 0.3416689617670511, 0.15354880663072767, 0.06857686798355739, 0.035376537529688584, 0.023614382072326044, 0.01971189354523816, 0.0184969483501295, 0.01813648093304488, 404.72179233967677,
        402.04115588038746, 395.3534819524232, 385.7412497258955, 367.9895619467202, 246.2750111662672, 241.39266452897039, 234.4139457977701, 212.6256241512516, 43.70901143357993, 3.377873698739937, 3.040764024124298,
        2.5640051085351825, 2.1759777421115305, 1.6982776968088757, 1.1656715496793408, 0.6827287760914689, 0.34186479209273624, 0.15359041043014693, 0.06858077603861348, 0.035378609287077645, 0.023612312582115474,
        0.019705945891514497, 0.01849887687216138, 0.018136480911232992, 4.389420986109721, 4.355394191943242, 4.312155683844412, 4.23200859544012, 4.133616344388312, 4.064719354432108, 4.001729546276875,
        3.9498941983906244, 3.8761005791199215, 3.738386502342259, 3.323938463871119, 2.965558935334505, 2.61584461866307, 2.210231606884041, 1.715097048398294, 1.1719768465882578, 0.6847115225663996, 0.3424272941069271,
        0.15378018387663311, 0.06863010504381105, 0.03539399993300116, 0.023624249403079473, 0.019710411442499697, 0.018495721921541215, 0.018133878397153604, 5.980365392699564, 5.958731105449597, 5.920547388666978,
        5.853232842058361, 5.73565322085188, 5.534241932807793, 5.1996659590539345, 4.675115042594215, 3.998268568989091, 3.536041706745032, 3.212765925369967, 2.930097685009301, 2.6106017013106677, 2.2223927956759044,
        1.7305409806389287, 1.1812826839756745, 0.6881295797283866, 0.3437059806503782, 0.1542075916997514, 0.06879385081815152, 0.03544917549775687, 0.023639913885031005, 0.01972061689790086, 0.01850449226919358,
        0.018134142841887853]
      force_term: [10.01114216190947, 17.48971339840709, 19.52466281961103, 0.003983209196710938, 0.004658590481517192, 0.005861642803883122, 0.006803500917533271, 0.007535096361233307, 0.007320020076084666,
        0.009577114729705101, 0.014459056653400186, 0.026576081564862613, 0.06024834276232646, 0.14836388163588365, 0.3535782545011254, 0.7548731593678271, 1.37839388025965, 2.127136073836027, 2.8335387278837154,
        3.3845636175299325, 3.761700132999934, 3.9994764777829976, 4.142242052828522, 4.2255649047626545, 4.273415972346119, 19.42396554226925, 18.222639420758224, 0.0011616268837109402, 0.0017491945255324287,
        0.003986389021553202, 0.005485876777213203, 0.0065621293823953175, 0.007494817212384395, 0.007332821969662458, 0.009577124433092353, 0.014459056763850483, 0.02657608156500734, 0.0602483427623265,
        0.14836388163588365, 0.3535782545011254, 0.7548731593678271, 1.37839388025965, 2.127136073836027, 2.8335387278837154, 3.3845636175299325, 3.761700132999934, 3.9994764777829976, 4.142242052828522,
        4.2255649047626545, 4.273415972346119, 7.570794365913323, 5.356051596971819, 4.403104878566546, 2.899680189649158, 0.0019332718889297283, 0.004230183642874132, 0.005689940495423132, 0.006999575005638616,
        0.007361207364878188, 0.009577136258430312, 0.01445917932544873, 0.02657613220295282, 0.060248343649204235, 0.1483638816368329, 0.35357825450112557, 0.7548731593678271, 1.37839388025965, 2.127136073836027,
        2.8335387278837154, 3.3845636175299325, 3.761700132999934, 3.9994764777829976, 4.142242052828522, 4.2255649047626545, 4.273415972346119, 3.975604277034833, 3.9455927026430984, 4.0439949199334535,
        4.2185877235702085, 3.810690250619807, 0.00226475318839938, 0.005034522450824346, 0.0062417712206543075, 0.0072630842827506046, 0.009577288689826552, 0.01446117733463858, 0.02657810553644211, 0.060249255315599284,
        0.14836399865035355, 0.353578249923814, 0.7548731593730007, 1.3783938802596492, 2.127136073836027, 2.8335387278837154, 3.3845636175299325, 3.761700132999934, 3.9994764777829976, 4.142242052828522,
        4.2255649047626545, 4.273415972346119, 9.253409743919159, 9.133614774971853, 8.65804147276493, 7.827369367597486, 4.808808797638531, 3.602078297162742, 0.002843868110124622, 0.0059768931762819895,
        0.007252479265712572, 0.009584022973109226, 0.01447165724272172, 0.0265902018702107, 0.06026005806290061, 0.14837161147674152, 0.353581653245136, 0.7548734429495856, 1.378394107226509, 2.127136073849218,
        2.833538727883715, 3.3845636175299325, 3.761700132999934, 3.9994764777829976, 4.142242052828522, 4.2255649047626545, 4.273415972346119, 17.004125967048672, 16.840598090223704, 16.604907499677985,
        16.191891298106412, 15.522816184321371, 14.586718419670035, 12.137019038421979, 2.7897873935883246, 0.006368215328158191, 0.009682453056189677, 0.014542466597722868, 0.026645318983829124, 0.0603070810274433,
        0.14841795078796882, 0.3536228548962383, 0.7548991957568298, 1.3784035626310458, 2.1271364408404265, 2.8335388525788736, 3.3845636175412133, 3.761700132999934, 3.9994764777829976, 4.142242052828522,
        4.2255649047626545, 4.273415972346119, 24.036695509466448, 23.977619727527717, 23.906006444244372, 23.79623573183148, 23.601945241965467, 23.253532863270493, 22.654974936131186, 21.576967994675762,
        3.2233346163184855, 2.685533772729692, 0.017683671346156657, 0.026984646198552013, 0.06050075198449923, 0.14858933877364272, 0.35379266191751546, 0.7550440920764062, 1.378491786683894, 2.127169611063545,
        2.8335431275130616, 3.3845637240021453, 3.7617001520094004, 3.9994764777880754, 4.142242052828522, 4.2255649047626545, 4.273415972346119, 29.909296327322245, 29.8777818640203, 29.820141591718592,
        29.72841859857528, 29.60081918384306, 29.329701082474386, 28.88362138436688, 27.891046896257862, 16.461982858462118, 14.96708386518539, 0.027289711658745545, 0.03241138160107866, 0.061451519752782256,
        0.14925901012249987, 0.3543962043164992, 0.7555628196892346, 1.3788586018598061, 2.1273688630917835, 2.833621984223325, 3.3845871555756877, 3.7617038091456205, 3.999476099453278, 4.1422420709262635,
        4.2255649047644495, 4.273415972346118, 26.405456794785763, 26.2546209676928, 25.968399786967872, 25.49436679654622, 24.44585423142791, 17.449824170889496, 17.046573032595006, 16.596005724834313,
        15.444318573418478, 3.2642725257507808, 0.026038388599080895, 0.04413395080925409, 0.06635953541827756, 0.15219017943977545, 0.3567157018480289, 0.7574158530667251, 1.3801190381270294, 2.1280595330481193,
        2.8339312572885085, 3.384703159548104, 3.7617376485136607, 3.999484503468489, 4.14224282880201, 4.22556487381181, 4.273415974831886, 0.08888706935072432, 0.08616159127647305, 0.08262098613995666,
        0.0777600228297026, 0.07323517829857218, 0.0718334730122135, 0.06892076951989694, 0.065311344988301, 0.059607417085006456, 0.05576807346801807, 0.05319026607997227, 0.057530176543335615, 0.08439944104410824,
        0.1647071948440176, 0.3659496952023585, 0.7644159004328799, 1.3846813321126905, 2.130460677281872, 2.8349795321884304, 3.385103599292589, 3.7618751257945746, 3.9995286055091865, 4.142256080333897,
        4.225566886042813, 4.273416443517565, 0.24514259504249658, 0.2436324372320728, 0.24102319285436224, 0.23661249306252452, 0.22897045221737972, 0.2157929617517364, 0.193863239194698, 0.16051932676653263,
        0.13747197762252145, 0.13646876836401833, 0.13459390996451304, 0.13633983350604173, 0.15480350172901375, 0.22098541347902387, 0.4039878289405039, 0.790651168298068, 1.401708313440512, 2.139323993071913,
        2.838722152985057, 3.386486679292646, 3.7623558592320543, 3.999687839675104, 4.142305414265773, 4.225585030352637, 4.273420036613787]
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
      total_cost: [27637.95291038474, 33343.95843109151, 37536.50469307906, 36094.18109266194, 23765.721226320966, 19.667592515177816, 16.291123654440835, 11.124487493737956, 4.013339395279394, 3.7912365074751593,
        3.6478235543681685, 3.5036209935311833, 3.5035810523287916, 4.002451449179062, 5.596934585710537, 8.871415918999096, 13.854792921136234, 19.7277833816572, 25.286900881092674, 29.703671715044266,
        32.79143361536939, 34.77213858882925, 35.97560194706418, 36.68330600445376, 37.09153477045093, 11719.515514958268, 15020.738968777992, 22556.654617052558, 28697.16667198903, 16.118252221070637,
        15.023878474185066, 14.636118108125366, 11.223246403919966, 4.013555850331772, 3.7912216123813534, 3.6478213186538757, 3.5036209935148315, 3.5035810523287916, 4.002451449179062, 5.596934585710537,
        8.871415918999096, 13.854792921136234, 19.7277833816572, 25.286900881092674, 29.703671715044266, 32.79143361536939, 34.77213858882925, 35.97560194706418, 36.68330600445376, 37.09153477045093, 6868.676648680498,
        6618.352774932982, 6676.0887692516335, 7001.84477235656, 8902.16136330128, 8.586893114893135, 8.89325164314694, 9.303021178286851, 3.996217867290655, 3.789998148195989, 3.647748559324254, 3.503616022126955,
        3.503581273211138, 4.002451449186153, 5.596934585710533, 8.871415918999096, 13.854792921136234, 19.7277833816572, 25.286900881092674, 29.703671715044266, 32.79143361536939, 34.77213858882925, 35.97560194706418,
        36.68330600445376, 37.09153477045093, 3798.482531239311, 3843.2503290064874, 3622.6829710133557, 3421.5854338125637, 3443.6190729265036, 2621.6146713384423, 5.042958391582461, 4.455938492231401,
        3.911769478625015, 3.7827331418422907, 3.6469666684550637, 3.503598302464614, 3.5036022485592837, 4.00244645289246, 5.59693345012646, 8.871415919049063, 13.854792921136234, 19.7277833816572, 25.286900881092674,
        29.703671715044266, 32.79143361536939, 34.77213858882925, 35.97560194706418, 36.68330600445376, 37.09153477045093, 2302.234582979384, 2068.4771987979184, 2059.417991753314, 2031.6429883097867, 1804.6835970681332,
        1727.4920111433858, 1323.2801726463556, 4.008945057267163, 3.8723894665185457, 3.7759397518761246, 3.6462389496214977, 3.5038205854325293, 3.5038353073908954, 4.002598168019682, 5.596975493728902,
        8.871420635087658, 13.854788317234359, 19.72778338176829, 25.286900881092663, 29.703671715044266, 32.79143361536939, 34.77213858882925, 35.97560194706418, 36.68330600445376, 37.09153477045093, 1714.7985149710453,
        1711.4565177263325, 1711.8885127755748, 1704.4320952711037, 1560.7886563688285, 1532.0988219049286, 1443.2967801729744, 808.0830245008422, 4.9526139436654795, 3.80008047154819, 3.6536410788377682,
        3.5070257598486854, 3.505338944694152, 4.00341169837752, 5.597487796070566, 8.871674488957417, 13.854855769592142, 19.72777662465548, 25.286899798765347, 29.703671715137148, 32.7914336153694, 34.77213858882925,
        35.97560194706418, 36.68330600445376, 37.09153477045093, 883.1575288899161, 875.0112645716226, 868.3978791322395, 851.7903115957016, 822.7893927336027, 763.4432600670658, 526.6887837788438, 390.87736636879566,
        251.5238513498328, 18.144499253772853, 3.7328531370911753, 3.5216564524057437, 3.511782791682912, 4.006948149895974, 5.599736306240529, 8.873172713129179, 13.855706032999514, 19.72806285994597,
        25.28696790597371, 29.70367490139515, 32.79143090902855, 34.77213858887206, 35.97560194706418, 36.68330600445376, 37.09153477045093, 133.29480213768272, 132.86134607916514, 132.05889880497847, 130.71810990478673,
        128.24777240597552, 124.33375377968076, 118.1641451776184, 110.01725698710024, 95.01785198760196, 65.05136031071473, 4.295489791072692, 3.5974358854159934, 3.537018080793312, 4.019706602468139,
        5.607813743433846, 8.87860786555084, 13.859067492826252, 19.72980455171971, 25.28764704833308, 29.703875876697058, 32.79145091002711, 34.77213700284343, 35.975601882646075, 36.683306004469145, 37.09153477045093,
        5.032043241892044, 4.99164964021217, 4.949955284750166, 4.9147955262888035, 4.892134756957148, 4.859896595292342, 4.726577574293411, 4.613878197482507, 4.434795026910717, 4.227888482458882, 3.959397871805755,
        3.705945749974936, 3.6200990106030644, 4.067374601724316, 5.637206193500276, 8.897782415123205, 13.87070003614659, 19.735973744842298, 25.29041751961208, 29.70494707017015, 32.79178643777618, 34.772204385214465,
        35.97560393102856, 36.683308836664075, 37.0915347917463, 4.880177750675186, 4.848845260822639, 4.798372600350189, 4.74622260787567, 4.701826591432019, 4.655274646911522, 4.599899036059641, 4.529268468573209,
        4.432408562945652, 4.294990232131958, 4.102291820950401, 3.866573513533883, 3.790450212872871, 4.213442792820401, 5.742952684896182, 8.967258574670275, 13.911983460515623, 19.757151938925496, 25.2998491052731,
        29.70862410621836, 32.7931588775828, 34.772629355184826, 35.975718725991406, 36.683330058535745, 37.09154149543381, 6.239784197855383, 6.21786959754261, 6.179113519083151, 6.111564013508831, 5.994818990067279,
        5.797854167281503, 5.484713613352172, 5.222401124522504, 5.019315176554494, 4.819877585794676, 4.595737648050077, 4.365142264679281, 4.263948534580338, 4.640062263105591, 6.091566232614457, 9.213877160537223,
        14.060033461516923, 19.83262163817836, 25.332621005316874, 29.721257464969185, 32.797618302755026, 34.77413248272721, 35.976271953668025, 36.68346742922604, 37.09157489138294]
      velocity_term: [27567.234885971313, 33231.243046378026, 37392.75818106925, 35942.43515731273, 23627.376508579782, 19.60635275575771, 16.222357720899634, 11.047839061361568, 3.9314585496473264, 3.679032312601218,
        3.471770228597119, 3.1693752635693233, 2.7329690728246456, 2.16698567042055, 1.5364885038312326, 0.953141250338184, 0.5142569776667426, 0.24659685126064274, 0.11212199922758244, 0.05463555901132369,
        0.033015177535998724, 0.02564213091120977, 0.023361123992134948, 0.02271062578081089, 0.022575280154254355, 11694.252061842657, 14988.435210709802, 22497.73654444858, 28607.484179683626, 16.072501899853133,
        14.966504269855747, 14.568661340043548, 11.146411239377272, 3.931670729536327, 3.6790174504025304, 3.4717679707806544, 3.1693752635512715, 2.7329690728246443, 2.16698567042055, 1.5364885038312326,
        0.953141250338184, 0.5142569776667426, 0.24659685126064274, 0.11212199922758244, 0.05463555901132369, 0.033015177535998724, 0.02564213091120977, 0.023361123992134948, 0.02271062578081089, 0.022575280154254355,
        6840.700946635619, 6592.535732508363, 6650.800758711426, 6976.848183528189, 8866.349384458927, 8.541403083798048, 8.831343472656393, 9.227872226600184, 3.9143304062617963, 3.6777925520192687, 3.4716937825262075,
        3.169370089757552, 2.732969301313012, 2.1669856704154666, 1.5364885038312317, 0.953141250338184, 0.5142569776667426, 0.24659685126064274, 0.11212199922758244, 0.05463555901132369, 0.033015177535998724,
        0.02564213091120977, 0.023361123992134948, 0.02271062578081089, 0.022575280154254355, 3767.647848288486, 3812.4921880240063, 3594.1833704911064, 3394.985970950915, 3417.422774832443, 2601.5239595113735,
        4.9875763395184425, 4.387840134250693, 3.82999392847222, 3.6705222541556406, 3.4708956204762322, 3.1693340041958318, 2.732982732702469, 2.166978566625367, 1.5364873306167073, 0.9531412503326462,
        0.5142569776667422, 0.24659685126064274, 0.11212199922758244, 0.05463555901132369, 0.033015177535998724, 0.02564213091120977, 0.023361123992134948, 0.02271062578081089, 0.022575280154254355, 2260.63513139407,
        2031.137964396893, 2022.3693031827167, 1995.1912232470147, 1772.0995811937269, 1696.2991545708978, 1299.0971725475408, 3.9420620570838345, 3.7906018995210715, 3.6636683844366296, 3.4700821219007434,
        3.1694459429634727, 2.7331004975412316, 2.167040216958697, 1.536495398606233, 0.9531397127665264, 0.5142548883200881, 0.2465968512570602, 0.11212199922758243, 0.05463555901132369, 0.033015177535998724,
        0.02564213091120977, 0.023361123992134948, 0.02271062578081089, 0.022575280154254355, 1668.318550210925, 1664.9639372563822, 1665.7148811566465, 1658.0743138663008, 1518.711442521723, 1490.9559915886482,
        1404.8044390668983, 781.5594509291435, 4.872876527784265, 3.686607994939933, 3.4768981968089077, 3.172158084593672, 2.7341148478645816, 2.167355831929414, 1.5365853831655112, 0.9531500647586231,
        0.5142547093925609, 0.2465980257297937, 0.11212124170713694, 0.05463555901037418, 0.03301517753599868, 0.02564213091120977, 0.023361123992134948, 0.02271062578081089, 0.022575280154254355, 847.0530243155317,
        839.2941734917761, 832.6229938910466, 816.3439909042538, 788.0658672105841, 729.6558925744147, 498.80236335498614, 365.5589455137266, 229.71004558169835, 16.12802726822867, 3.5464603487296014, 3.1839398648382335,
        2.738553472667551, 2.1690118895404575, 1.537096257888174, 0.9532856519346818, 0.5142786643498786, 0.24659850988921972, 0.11211740952759702, 0.054636969213182986, 0.033013239773948065, 0.025642130911054238,
        0.023361123992134924, 0.02271062578081089, 0.022575280154254355, 112.45357118371297, 112.04533624215912, 111.29835191251661, 110.05432784171612, 107.68451304069045, 103.99270120000799, 98.20380845132826,
        90.53643739823062, 76.70133285892553, 50.949224832257116, 4.029632675914041, 3.237100886911807, 2.753685297768054, 2.174399851641204, 1.5389760465919828, 0.9538474512159876, 0.5144319459111382,
        0.24663503582156093, 0.11211662429548698, 0.05464023574932666, 0.03301818329833798, 0.025641387262198286, 0.023360996823654678, 0.022710625780786364, 0.022575280154254355, 4.779409833547344, 4.73526549788291,
        4.690734917643709, 4.653332801793788, 4.63473498306163, 4.608027835238563, 4.47909129017487, 4.374109445348393, 4.204332494620338, 3.9924166511268937, 3.679860162504017, 3.2871630992520218, 2.786768436787703,
        2.189826688699273, 1.5448326684702454, 0.9558095949640069, 0.5150225469051222, 0.2468084803796814, 0.11216800782335161, 0.054659744907001435, 0.033026206668471336, 0.025641916114695268, 0.02335962666889695,
        0.02271570719557686, 0.02257528012883446, 4.512311877883851, 4.480826751845507, 4.431035349442013, 4.3792820808612, 4.336235690391287, 4.291838405069814, 4.2380237352567205, 4.165813747624362, 4.062405910714845,
        3.907652079437958, 3.668457550948913, 3.2886614551465616, 2.8013298667761872, 2.207184660183059, 1.5560569120697005, 0.9609390155794315, 0.5169294045162318, 0.24743393651362328, 0.11235971568659954,
        0.054700402647315835, 0.0330366824675922, 0.025652487474026812, 0.02335787159226685, 0.02271233060405627, 0.022574273391837287, 5.263630739996263, 5.24489921705478, 5.211611795810313, 5.152998614283398,
        5.050508846534081, 4.875082204371175, 4.587655836971989, 4.312807200360833, 4.10071604526522, 3.8873041084175344, 3.6229704678220447, 3.2706674446926027, 2.7994094779007326, 2.2064023573433453,
        1.5580147324151135, 0.9645302884724816, 0.5199221301877716, 0.24913462324018149, 0.11305615363790686, 0.05493315190904417, 0.03310864644030852, 0.025667724464005493, 0.023368214124229632, 0.02272165429165486,
        0.02257830016445594]
      force_term: [70.71802441343785, 112.71538471348313, 143.74651200983146, 151.7459353492367, 138.34471774120368, 0.06123975942010463, 0.0687659335412077, 0.07664843237638455, 0.08188084563206889, 0.1122041948739437,
        0.17605332577105015, 0.3342457299618585, 0.770611979504151, 1.8354657787585154, 4.060446081879306, 7.91827466866091, 13.340535943469508, 19.481186530396556, 25.174778881865084, 29.64903615603293,
        32.75841843783338, 34.746496457918035, 35.95224082307205, 36.66059537867298, 37.06895949029669, 25.263453115616908, 32.303758068182454, 58.91807260398757, 89.68249230539294, 0.045750321217507085,
        0.057374204329316794, 0.06745676808181784, 0.07683516454269483, 0.08188512079544613, 0.11220416197882233, 0.17605334787322102, 0.33424572996355967, 0.7706119795041507, 1.8354657787585154, 4.060446081879306,
        7.91827466866091, 13.340535943469508, 19.481186530396556, 25.174778881865084, 29.64903615603293, 32.75841843783338, 34.746496457918035, 35.95224082307205, 36.66059537867298, 37.06895949029669, 27.975702044884347,
        25.817042424619107, 25.28801054020495, 24.9965888283709, 35.81197884235387, 0.045490031095087397, 0.06190817049054581, 0.07514895168666746, 0.08188746102885924, 0.11220559617671905, 0.1760547767980452,
        0.3342459323694005, 0.7706119718981297, 1.8354657787706845, 4.060446081879305, 7.91827466866091, 13.340535943469508, 19.481186530396556, 25.174778881865084, 29.64903615603293, 32.75841843783338,
        34.746496457918035, 35.95224082307205, 36.66059537867298, 37.06895949029669, 30.834682950825048, 30.75814098248518, 28.49960052224842, 26.599462861646188, 26.196298094059248, 20.09071182706796,
        0.055382052064021234, 0.06809835798070951, 0.08177555015279572, 0.11221088768665036, 0.17607104797883277, 0.33426429826878146, 0.7706195158568143, 1.8354678862670877, 4.060446119509751, 7.918274668716407,
        13.340535943469508, 19.481186530396556, 25.174778881865084, 29.64903615603293, 32.75841843783338, 34.746496457918035, 35.95224082307205, 36.66059537867298, 37.06895949029669, 41.430232399659474,
        37.21396016887519, 36.933772998363665, 36.355787050463086, 32.54276174899317, 31.192856572488072, 24.183000098813775, 0.06688300018332917, 0.08178756699747548, 0.11227136743949494, 0.17615682772075308,
        0.33437464246905657, 0.7707348098496642, 1.8355579510609863, 4.06048009512267, 7.918280922321118, 13.340533428914261, 19.481186530511245, 25.174778881865073, 29.64903615603293, 32.75841843783338,
        34.746496457918035, 35.95224082307205, 36.66059537867298, 37.06895949029669, 46.28321268403181, 46.29991795008435, 45.98309445969056, 46.17968898825309, 41.98421873465228, 41.06395388682978, 38.44801486493993,
        26.523573571698826, 0.07973741588121455, 0.11347247660825727, 0.17674288202886307, 0.3348676752550124, 0.77122409682957, 1.836055866448103, 4.060902412905056, 7.918524424198795, 13.34060106019958,
        19.48117859892568, 25.17477855705826, 29.649036156126797, 32.75841843783337, 34.746496457918035, 35.95224082307205, 36.66059537867298, 37.06895949029669, 36.058293853497325, 35.67096561859078, 35.730082373808955,
        35.4028424305786, 34.68260899274078, 33.75340010134603, 27.886420423858212, 25.318420855068904, 21.813805768134443, 2.0164719855441695, 0.1863927883615711, 0.33771658756751016, 0.7732293190153594,
        1.8379362603555187, 4.062640048352358, 7.919887061194499, 13.34142736864965, 19.48146435005677, 25.174850496446098, 29.64903793218194, 32.758417669254605, 34.746496457961, 35.95224082307206, 36.66059537867298,
        37.06895949029669, 20.841230953969685, 20.816009837006, 20.760546892461804, 20.663782063070542, 20.56325936528511, 20.341052579672755, 19.960336726290077, 19.48081958886945, 18.316519128676422,
        14.102135478457637, 0.2658571151586503, 0.3603349985041864, 0.7833327830252583, 1.845306750826933, 4.068837696841865, 7.924760414334852, 13.344635546915129, 19.483169515898147, 25.17553042403763,
        29.649235640947722, 32.758432726728785, 34.74649561558122, 35.95224088582245, 36.660595378688406, 37.06895949029669, 0.2526334083446987, 0.25638414232925866, 0.2592203671064578, 0.2614627244950162,
        0.25739977389551855, 0.25186876005377834, 0.24748628411853935, 0.23976875213411264, 0.23046253229037883, 0.23547183133198735, 0.27953770930173943, 0.4187826507229156, 0.8333305738153629, 1.8775479130250412,
        4.0923735250300295, 7.941972820159196, 13.355677489241472, 19.48916526446263, 25.17824951178872, 29.650287325263157, 32.75876023110766, 34.74656246909977, 35.95224430435968, 36.660593129468474,
        37.068959511617464, 0.3678658727913334, 0.36801850897713273, 0.3673372509081755, 0.36694052701446783, 0.36559090104073, 0.36343624184170364, 0.3618753008029214, 0.3634547209488463, 0.37000265223081036,
        0.3873381526940016, 0.43383427000148767, 0.5779120583873241, 0.9891203460966878, 2.006258132637342, 4.186895772826478, 8.006319559090846, 13.39505405599939, 19.509718002411887, 25.187489389586517,
        29.653923703571042, 32.76012219511523, 34.746976867710785, 35.95236085439917, 36.660617727931665, 37.06896722204198, 0.9761534578591264, 0.9729703804878312, 0.9675017232728352, 0.958565399225433,
        0.9443101435331964, 0.9227719629103199, 0.8970577763801786, 0.9095939241616672, 0.9185991312892736, 0.9325734773771399, 0.9727671802280337, 1.0944748199866803, 1.4645390566796035, 2.433659905762247,
        4.5335515001993425, 8.249346872064741, 13.540111331329166, 19.583487014938175, 25.21956485167899, 29.66632431306013, 32.764509656314715, 34.74846475826321, 35.95290373954379, 36.66074577493445,
        37.06899659121849]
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
      total_cost: [51398.32481089991, 63383.7078287918, 70760.48044265884, 58913.42971297895, 23542.34521389358, 8191.56173747448, 4674.143737216746, 1662.4931235579165, 282.1011996494819, 50.8417713302059,
        46.900607437545624, 43.85247785512704, 39.63191755373971, 34.3415625526478, 29.158917282188515, 26.78974598090753, 31.29127792439844, 46.8882762725181, 74.10342524487376, 99.94684575597837, 120.02144223547126,
        135.16263227589045, 144.1274374305969, 149.46036395471322, 152.532158144044, 23291.755021053712, 25714.592413888913, 35440.07068922357, 32077.65425197435, 16111.823098480894, 7626.951061817708,
        4805.157245410366, 1775.6666229584732, 291.00186592327606, 50.84693107421891, 46.9006007672532, 43.85247799092669, 39.63191755373972, 34.3415625526478, 29.158917282188515, 26.78974598090753, 31.29127792439844,
        46.8882762725181, 74.10342524487376, 99.94684575597837, 120.02144223547126, 135.16263227589045, 144.1274374305969, 149.46036395471322, 152.532158144044, 10554.474433524369, 10343.599075172391, 10114.982829560826,
        9930.10539599837, 5656.636893610925, 1759.353062159179, 1852.6782775772438, 1411.2185465941782, 317.05995528952405, 50.78524538174548, 46.89783286400582, 43.85244779395459, 39.63192798889715, 34.34156256290357,
        29.158917282188515, 26.78974598090753, 31.29127792439844, 46.8882762725181, 74.10342524487376, 99.94684575597837, 120.02144223547126, 135.16263227589045, 144.1274374305969, 149.46036395471322, 152.532158144044,
        6887.166133611907, 6814.678929138227, 6511.352814685577, 5960.219070476622, 5166.522972272825, 2878.58500028306, 86.33594637232532, 60.51404349998927, 54.98947146164265, 48.955128271730764, 46.884930056184835,
        43.85118589283243, 39.63213128775927, 34.34158785477332, 29.15892247380799, 26.789745980937035, 31.291277924398436, 46.8882762725181, 74.10342524487376, 99.94684575597837, 120.02144223547126, 135.16263227589045,
        144.1274374305969, 149.46036395471322, 152.532158144044, 4838.639837405716, 4836.175289779165, 4714.628495453609, 4495.236661752374, 4136.462939876143, 3469.754184817389, 2092.098105386828, 56.36895508033491,
        50.59426567652515, 48.99521894669639, 46.91235723353671, 43.863610278627256, 39.637525069309014, 34.343256266465744, 29.159176572679165, 26.789764507945268, 31.291275549590708, 46.88827627286039,
        74.10342524487378, 99.94684575597837, 120.02144223547126, 135.16263227589045, 144.1274374305969, 149.46036395471322, 152.532158144044, 3180.860361539705, 3121.8908006983916, 3073.0470559591017,
        2992.825832022482, 2856.9961970207087, 2661.4917880979656, 2302.6764833384545, 1525.8673919690514, 193.71988167274165, 49.67107289998794, 47.11418476589613, 43.94778454437761, 39.67330502850883,
        34.356653938222216, 29.162797628075943, 26.791070996423784, 31.291582533924576, 46.88832328797317, 74.10342672059815, 99.94684575653245, 120.02144223547124, 135.16263227589045, 144.1274374305969,
        149.46036395471322, 152.532158144044, 1885.7229045418405, 1869.6282320361456, 1846.0173389855606, 1796.8573154547503, 1746.493007482071, 1649.563649939234, 1485.4552906959989, 1194.7363619396544,
        719.2218763537676, 169.31203297998883, 52.564590894060956, 44.33953601848123, 39.812996277385665, 34.411136957733405, 29.18038774938841, 26.7999963197118, 31.295632568335158, 46.89066491964204,
        74.10415506258663, 99.94688221443657, 120.0214424997847, 135.162632276189, 144.1274374305969, 149.46036395471322, 152.532158144044, 803.8212437013922, 798.2650027735134, 789.2537261251867, 779.9536554718394,
        776.6132027495319, 742.2567584786291, 695.6644392448788, 618.6409753032962, 489.677793514652, 268.4876639561849, 97.25499741231968, 50.70670183133249, 40.42628507289105, 34.62444610237369, 29.245954633987182,
        26.826314253079627, 31.31237762309985, 46.90407458543704, 74.11303844774538, 99.94991548699804, 120.02201977708974, 135.16268218388433, 144.1274356482508, 149.46036395481775, 152.532158144044, 256.01277753656626,
        255.39409930421542, 254.18296138721706, 251.98148412665893, 247.36027448841293, 237.0746440309566, 222.36472135789148, 193.19154325358002, 161.85480284398744, 128.66765727952512, 92.99711327420542,
        58.25972424343329, 43.26312937368102, 35.22822304350478, 29.46586797241877, 26.91535343040079, 31.36879407518245, 46.950701544559074, 74.14829909806868, 99.9669867838794, 120.02822693010617, 135.16427564105538,
        144.1276397424535, 149.46037694675476, 152.5321588097604, 108.69231901352777, 108.39162570161803, 107.87206876836674, 107.04004643770891, 105.57321345486379, 103.3120604019844, 100.23882614517913,
        93.8566054435105, 82.58545635905395, 72.24245582284765, 62.01904817927968, 51.33504706793539, 43.4366930437571, 35.97758364403477, 29.92986123222001, 27.20900924363092, 31.55805568651768, 47.104191999957514,
        74.26423777679973, 100.0257264424596, 120.05306407897194, 135.173270914684, 144.13017912056927, 149.4609352129154, 152.53226567227566, 84.55491496175614, 84.45690876888104, 84.28198174865875, 83.97877424715318,
        83.4605570521789, 82.43569928183584, 80.38932274741828, 76.06793498543375, 69.22372736077867, 62.32750676504648, 55.67862355981842, 49.30648691888858, 42.98066781442845, 36.49956368751941, 30.678528513558952,
        27.930911234356525, 32.184418898992, 47.620534340853986, 74.64559027722687, 100.21757708399579, 120.13408463998633, 135.20398335245906, 144.14023601431833, 149.46408395678807, 152.53308426718283]
      velocity_term: [51373.68714004538, 63349.46382629948, 70718.56431074676, 58876.426316572564, 23528.03316939382, 8188.982956061754, 4672.812559034761, 1661.731443607508, 281.83358652110996, 50.73500905836956,
        46.7362322426983, 43.522551772162636, 38.84681939761206, 32.39143072563019, 24.482496952332156, 16.286756002963262, 9.387517949421156, 4.767076832350892, 2.131774802147, 0.8614285281079446, 0.36320026245682746,
        0.18478616714876103, 0.12462441236713237, 0.10547682118619586, 0.099743700006984, 23279.72684593926, 25701.372089218195, 35421.506487685954, 32058.906430560317, 16101.80845362721, 7624.046899198634,
        4803.832525142203, 1774.9373484450787, 290.7317678305563, 50.74016109343854, 46.73622559638008, 43.52255190822202, 38.84681939761205, 32.39143072563019, 24.482496952332156, 16.286756002963262, 9.387517949421156,
        4.767076832350892, 2.131774802147, 0.8614285281079446, 0.36320026245682746, 0.18478616714876103, 0.12462441236713237, 0.10547682118619586, 0.099743700006984, 10544.470526130208, 10334.036390109013,
        10105.690557813807, 9921.554902832744, 5652.0528965508265, 1758.3033674806834, 1851.9848511849807, 1410.6140243848092, 316.83132873319704, 50.678873382320184, 46.733487801701465, 43.522522071636125,
        38.84683000935371, 32.39143073608411, 24.482496952332166, 16.286756002963262, 9.387517949421156, 4.767076832350892, 2.131774802147, 0.8614285281079446, 0.36320026245682746, 0.18478616714876103,
        0.12462441236713237, 0.10547682118619586, 0.099743700006984, 6875.891318612082, 6803.7575659064905, 6501.085688459156, 5950.753196763132, 5158.27273230402, 2874.300672391169, 86.23623409210487,
        60.437691853402065, 54.9059290417436, 48.85026471593628, 46.72073705511077, 43.52127080503143, 38.84701989572228, 32.39145194916302, 24.48250197056101, 16.286756002894187, 9.38751794942115, 4.767076832350892,
        2.131774802147, 0.8614285281079446, 0.36320026245682746, 0.18478616714876103, 0.12462441236713237, 0.10547682118619586, 0.099743700006984, 4822.105926990097, 4819.783780098878, 4698.618160952798,
        4480.022285505167, 4122.55073759915, 3458.249701910717, 2084.9969960394023, 56.27243640988134, 50.5112390033002, 48.89012748773423, 46.74802093702576, 43.53353771673504, 38.852214814679634, 32.39293674185796,
        24.482667719666054, 16.28676013253309, 9.387516167722806, 4.767076832299386, 2.131774802147, 0.8614285281079446, 0.36320026245682746, 0.18478616714876103, 0.12462441236713237, 0.10547682118619586,
        0.099743700006984, 3160.217905659654, 3101.3572124337416, 3052.7718409079384, 2972.9275706415074, 2837.7998090016554, 2643.338053095354, 2286.7922918410377, 1515.1640329555119, 192.20163887137048,
        49.56154881017605, 46.948415772736844, 43.616681864314224, 38.88699381910969, 32.405223628658895, 24.485187092031925, 16.287283071805597, 9.387518856306576, 4.767079588569439, 2.1317735397321402,
        0.8614285280909434, 0.36320026245682746, 0.18478616714876103, 0.12462441236713237, 0.10547682118619586, 0.099743700006984, 1864.0941792248182, 1848.1089713204942, 1824.5828657494246, 1775.7653614448463,
        1725.934068359987, 1629.9240783692808, 1467.669764766237, 1179.6282173506443, 709.312270691658, 166.3525410986196, 52.266855458165885, 44.00153598436659, 39.02221832994647, 32.455435226248255, 24.49828994009491,
        16.291659230804484, 9.387825494591102, 4.767092157409362, 2.1317703934644947, 0.8614269648239596, 0.3632010190215781, 0.18478616714621007, 0.12462441236713236, 0.10547682118619586, 0.099743700006984,
        788.0833547740509, 782.5917710890739, 773.7348476221871, 764.5532686548388, 761.2984085783855, 727.4758392873608, 681.685579850243, 606.2175940122713, 479.79349112054507, 262.7994997851672, 95.03302532901557,
        50.03682493324598, 39.60129929063825, 32.64929958691072, 24.547409279929365, 16.301976599573504, 9.389739701156135, 4.767379562144643, 2.131764127449617, 0.8614306977714964, 0.3632017189978223,
        0.18478456838139348, 0.1246242809241362, 0.10547682118587602, 0.09974370000698408, 249.41663948303238, 248.80031121163466, 247.60942241577436, 245.4512022722727, 240.90495442192642, 230.84310213323135,
        216.42870335667783, 187.77424045801584, 157.24478673016532, 124.93541679027588, 90.50871941588375, 56.945750577534454, 42.13924481689095, 33.151747081231505, 24.698228238748623, 16.334756926333714,
        9.396307312897262, 4.768803896718469, 2.131962324472419, 0.8614444539402634, 0.3632007316274739, 0.18479098304589886, 0.12462132277762589, 0.10547638230087135, 0.09974365622379017, 106.39484893658737,
        106.09821956166473, 105.58525056116187, 104.76741056918078, 103.32041486691487, 101.08890896603965, 98.0631365477971, 91.76288649738878, 80.64867457379678, 70.46785306723295, 60.46426997175056,
        49.978817247641544, 41.84950546392919, 33.51110912545021, 24.875951912791592, 16.412319320068665, 9.411936766596513, 4.772860738969683, 2.132746532133074, 0.8616750485744201, 0.3632767526607906,
        0.1848039585646041, 0.12463065927336531, 0.1054798300297539, 0.09974467978029126, 82.02494675841005, 81.92855789568942, 81.75641795271454, 81.45791578299915, 80.94749688154602, 79.93630365304607,
        77.91017080202556, 73.61673426275281, 66.80364121320176, 59.949815510913766, 53.329252817196746, 46.89994754132398, 40.289299609276334, 32.88809414153552, 24.648082450384166, 16.347827948001733,
        9.407014293872406, 4.776474840249101, 2.134194356105628, 0.8623905118413954, 0.36360249308221554, 0.18492938138202417, 0.12467411636223497, 0.10548503501133827, 0.09974772275915442]
      force_term: [24.583336088850007, 34.21215998472145, 41.900259469536834, 36.99498688536701, 14.304852588087963, 2.5756332249621763, 1.3297062011610845, 0.7601068834770665, 0.26572850788314917, 0.10372931444415509,
        0.16137721455186835, 0.32737581491052276, 0.7826096434537684, 1.9483253437973855, 4.675129857742103, 10.502781861398962, 21.90375997497729, 42.12119944016722, 71.97165044272671, 99.0854172278704,
        119.65824197301431, 134.97784610874172, 144.0028130182295, 149.3548871335269, 152.43241444403668, 11.941478215239506, 13.164767044943902, 18.514115880981198, 18.716589677177218, 10.007915650669517,
        2.901144044083866, 1.3232713731504384, 0.72791529409365, 0.2682140271384897, 0.10373675762740621, 0.16137719057770208, 0.32737581465078647, 0.7826096434537683, 1.9483253437973855, 4.675129857742103,
        10.502781861398962, 21.90375997497729, 42.12119944016722, 71.97165044272671, 99.0854172278704, 119.65824197301431, 134.97784610874172, 144.0028130182295, 149.3548871335269, 152.43241444403668, 9.864077953068684,
        9.44443060336356, 9.215783067632831, 8.4976175686949, 4.5575863861407075, 1.0448414393858332, 0.6903995183836805, 0.6024156836237816, 0.22608630524772796, 0.10333930370414483, 0.1613470820088747,
        0.32737545426449427, 0.7826094668694841, 1.9483253435992056, 4.675129857742102, 10.502781861398962, 21.90375997497729, 42.12119944016722, 71.97165044272671, 99.0854172278704, 119.65824197301431,
        134.97784610874172, 144.0028130182295, 149.3548871335269, 152.43241444403668, 11.077385092750314, 10.736028736984618, 10.100575374098048, 9.332326856252134, 8.170698695009765, 4.256395200085996,
        0.09523903516495776, 0.07278655557374926, 0.08049938358249208, 0.10183651277723381, 0.16119502077868564, 0.32736481974718, 0.7826228793631094, 1.9483294223900491, 4.675130031132721, 10.50278186149757,
        21.903759974977298, 42.12119944016722, 71.97165044272671, 99.0854172278704, 119.65824197301431, 134.97784610874172, 144.0028130182295, 149.3548871335269, 152.43241444403668, 16.310406204876543,
        16.174065854167452, 15.80475752136971, 15.029118850939394, 13.757662468281927, 11.401012029630111, 7.064841981053335, 0.09295536194264892, 0.07998386349621361, 0.10206470108642386, 0.1613383162154716,
        0.3275222938382803, 0.7828217419554808, 1.948513041387557, 4.675218380898865, 10.502796258866889, 21.903759381867925, 42.12119944056094, 71.97165044272671, 99.0854172278704, 119.65824197301431,
        134.97784610874172, 144.0028130182295, 149.3548871335269, 152.43241444403668, 20.474175174670293, 20.370030783547254, 20.118761925412542, 19.75236884813674, 19.066311887578102, 18.051559409343856,
        15.81940267478837, 10.68455683005093, 1.5151766031961271, 0.10649710094388022, 0.1627707951701843, 0.32855241200950935, 0.7838226967252375, 1.9496238263430274, 4.676320063929768, 10.50357980807294,
        21.904063677617998, 42.121243699403735, 71.97165318086603, 99.08541722844146, 119.65824197301428, 134.97784610874172, 144.0028130182295, 149.3548871335269, 152.43241444403668, 21.55604205910515,
        21.448166198531098, 21.3652321529338, 21.028601757415483, 20.502124099392894, 19.593943516254416, 17.75472964084594, 15.093922746011309, 9.904401683287269, 2.9564265343566443, 0.2947273797570761,
        0.3354452418649307, 0.7882897042409355, 1.9538952482649476, 4.680807337179246, 10.508128972362037, 21.90780707374401, 42.12357276223266, 71.97238466912208, 99.08545524961248, 119.65824148076283,
        134.97784610904264, 144.0028130182295, 149.3548871335269, 152.43241444403668, 15.722057907224984, 15.65789737911955, 15.504384023900853, 15.386623345946552, 15.302610322128036, 14.770517689320416,
        13.970571019325309, 12.41728666420721, 9.87972650168101, 5.684664730741352, 2.218939977152556, 0.6671151804895167, 0.8224929035587912, 1.9733369494897965, 4.6972548819435485, 10.52412953696086,
        21.922637921943707, 42.1366950232924, 71.98127432029584, 99.08848478922648, 119.65881805809171, 134.9778976155028, 144.0028113673263, 149.35488713363173, 152.43241444403668, 6.58855681702368, 6.586226999689274,
        6.5662213922363, 6.523033403656621, 6.448204264523508, 6.225073293198107, 5.930704492308438, 5.413048100269509, 4.606458279614392, 3.7289353747948866, 2.4851420502931636, 1.3112019097500645, 1.1213924950528609,
        2.0746668685229346, 4.766349755226391, 10.580388387521802, 21.972486762285154, 42.18189764784063, 72.01633677359618, 99.10554232993883, 119.66502619847856, 134.97948465800954, 144.00301841967564,
        149.3549005644538, 152.43241515353634, 2.2916121197123616, 2.287553261553242, 2.2809746671972193, 2.266807216814407, 2.2470035157629065, 2.217752071524835, 2.170768490796528, 2.089554438119873,
        1.932977885273494, 1.7712827705663035, 1.551534387093805, 1.3534617263294866, 1.5846956287828449, 2.4646691073693425, 5.052420665076546, 10.79648202335438, 22.146118919921136, 42.3313312609878,
        72.13149124466666, 99.16405139388509, 119.689787326311, 134.98846695611934, 144.00554846129572, 149.35545538288528, 152.43252099249537, 2.5248300027632795, 2.523214859198997, 2.520431630331527,
        2.5157312388155026, 2.507942804259199, 2.494695410503234, 2.474486541612854, 2.4468183167060955, 2.416245198541865, 2.3741667776757116, 2.3461264423563204, 2.4037870604250684, 2.68909163382799,
        3.6096724140478194, 6.028960453319312, 11.582876247017333, 22.777404605119624, 42.84405950060488, 72.51139592112125, 99.35518657215431, 119.770482146904, 135.01905397107663, 144.01556189795573,
        149.35859892177655, 152.43333654442344]
