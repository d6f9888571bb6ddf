# oracle_const and best_fixed per preference on the shift suite; open: oracle_const <= 0.85 x best_fixed.
# One run of the 11 x 25 constant grid serves every preference (the weights do not change an episode).
# Produced by: python -m hydro_env.tools.oracle_tables --suite shift --out configs/oracle_const_shift.yaml (the same grid run) (551 s wall).
command: python -m hydro_env.tools.oracle_tables --suite shift --out configs/oracle_const_shift.yaml (the same grid run)
suite: shift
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
  oracle_const: 6.590373695122354
  best_fixed: 17.161306149733385
  ratio: 0.3840251806955114
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.39393472827171594
    best_fixed_cost: 0.645415396429384
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.17616458963931375
    best_fixed_cost: 0.17750870336394803
  - scenario: load_ramps
    seed: 71002
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.082944951927468
    best_fixed_cost: 7.10062742771267
  - scenario: load_ramps
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.13802016347929183
    best_fixed_cost: 0.1380446823841226
  - scenario: load_ramps
    seed: 71004
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 5.499523969504654
    best_fixed_cost: 7.640310033307647
  - scenario: load_ramps
    seed: 71005
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 3.601672934336454
    best_fixed_cost: 3.642187657841106
  - scenario: load_ramps
    seed: 71006
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.02844569558664154
    best_fixed_cost: 0.028491276524270324
  - scenario: load_ramps
    seed: 71007
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 17.437147243515046
    best_fixed_cost: 18.274607324083647
  - scenario: load_ramps
    seed: 71008
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.290633059233676
    best_fixed_cost: 0.295455106131039
  - scenario: load_ramps
    seed: 71009
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 12.44946054180012
    best_fixed_cost: 316.64935860359503
  - scenario: load_ramps
    seed: 71010
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 6.507286337641575
    best_fixed_cost: 10.480824770602853
  - scenario: load_ramps
    seed: 71011
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 25.34306039715986
    best_fixed_cost: 61.60497132136675
  - scenario: load_ramps
    seed: 71012
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 17.284275172498248
    best_fixed_cost: 29.426742030045403
  - scenario: load_ramps
    seed: 71013
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 12.97113467120846
    best_fixed_cost: 13.657121561131323
  - scenario: load_ramps
    seed: 71014
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 9.685921571406565
    best_fixed_cost: 14.038290856189988
  - scenario: load_ramps
    seed: 71015
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 13.999927585711944
    best_fixed_cost: 14.339561457452604
  - scenario: load_ramps
    seed: 71016
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.9830386256849727
    best_fixed_cost: 1.118325926785527
  - scenario: load_ramps
    seed: 71017
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 1.7717632281279523
    best_fixed_cost: 1.8642335512232844
  - scenario: load_ramps
    seed: 71018
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 3.625348713313952
    best_fixed_cost: 3.6632056120535226
  - scenario: load_ramps
    seed: 71019
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 6.6391414722486575
    best_fixed_cost: 18.258667514171265
  - scenario: load_ramps
    seed: 71020
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.38192708610214016
    best_fixed_cost: 0.38195880121948783
  - scenario: load_ramps
    seed: 71021
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 2.426078834274701
    best_fixed_cost: 2.872936179577652
  - scenario: load_ramps
    seed: 71022
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.1350349864581031
    best_fixed_cost: 0.13958273395105555
  - scenario: load_ramps
    seed: 71023
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 8.026210992654654
    best_fixed_cost: 13.077683591301756
  - scenario: load_ramps
    seed: 71024
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.7225632965868003
    best_fixed_cost: 2.1597299634156624
  - scenario: load_ramps
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 6.8163627613513
    best_fixed_cost: 8.012569875055473
  - scenario: load_ramps
    seed: 71026
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 6.247622811782769
    best_fixed_cost: 20.100047386209575
  - scenario: load_ramps
    seed: 71027
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.656234620802471
    best_fixed_cost: 5.51499268425324
  - scenario: load_ramps
    seed: 71028
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 12.655090400379608
    best_fixed_cost: 12.655090400379608
  - scenario: load_ramps
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.39322700094298524
    best_fixed_cost: 0.44915177739662043
  - scenario: load_ramps
    seed: 71030
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 85.22396298303039
    best_fixed_cost: 189.62199262635397
  - scenario: load_ramps
    seed: 71031
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 14.489350565379809
    best_fixed_cost: 18.606693280495627
  - scenario: chirps
    seed: 71000
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.8405965555194462
    best_fixed_cost: 1.3010614521313877
  - scenario: chirps
    seed: 71001
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.22623544263948567
    best_fixed_cost: 0.27497799650123306
  - scenario: chirps
    seed: 71002
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 2.399274122801481
    best_fixed_cost: 2.5058905640872213
  - scenario: chirps
    seed: 71003
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 16.266478575170446
    best_fixed_cost: 19.970608073210762
  - scenario: chirps
    seed: 71004
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 6.3243060218756675
    best_fixed_cost: 6.324553559769244
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2573081046146144
    best_fixed_cost: 0.3870424924555426
  - scenario: chirps
    seed: 71006
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.2915120541120557
    best_fixed_cost: 0.2915120541120557
  - scenario: chirps
    seed: 71007
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 1.541735730260406
    best_fixed_cost: 1.5687159913467004
  - scenario: chirps
    seed: 71008
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 15.429444863492545
    best_fixed_cost: 21.44137362294626
  - scenario: chirps
    seed: 71009
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.1511025191247457
    best_fixed_cost: 1.6782477436464582
  - scenario: chirps
    seed: 71010
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.7833979995944982
    best_fixed_cost: 0.7834484396033744
  - scenario: chirps
    seed: 71011
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 8.049481967683885
    best_fixed_cost: 19.071547693221966
  - scenario: chirps
    seed: 71012
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 8.931810637454484
    best_fixed_cost: 15.417772871810325
  - scenario: chirps
    seed: 71013
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.21820013439439634
    best_fixed_cost: 0.23191492028033445
  - scenario: chirps
    seed: 71014
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 18.156046827760537
    best_fixed_cost: 18.15641469012357
  - scenario: chirps
    seed: 71015
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 13.651328413245114
    best_fixed_cost: 92.50275256768552
  - scenario: chirps
    seed: 71016
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 1.7719395816121724
    best_fixed_cost: 1.9564654305733211
  - scenario: chirps
    seed: 71017
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 2.784604551436741
    best_fixed_cost: 3.50989614650224
  - scenario: chirps
    seed: 71018
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.198981770892839
    best_fixed_cost: 9.244258601217503
  - scenario: chirps
    seed: 71019
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 8.9982568580084
    best_fixed_cost: 8.998281709016858
  - scenario: chirps
    seed: 71020
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 0.8875912732200979
    best_fixed_cost: 1.3097497609466044
  - scenario: chirps
    seed: 71021
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 4.006201885603887
    best_fixed_cost: 4.006201885603887
  - scenario: chirps
    seed: 71022
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.02017023219597733
    best_fixed_cost: 0.02048068110351411
  - scenario: chirps
    seed: 71023
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.6807881024118025
    best_fixed_cost: 0.7612347733912768
  - scenario: chirps
    seed: 71024
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 1.0119423992114551
    best_fixed_cost: 1.1046120720037285
  - scenario: chirps
    seed: 71025
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 8.165703629622394
    best_fixed_cost: 8.165814209313442
  - scenario: chirps
    seed: 71026
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 42.89218332140699
    best_fixed_cost: 123.26632799293148
  - scenario: chirps
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 4.417657810802063
    best_fixed_cost: 4.866410359559444
  - scenario: chirps
    seed: 71028
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.12736895319867383
    best_fixed_cost: 0.16679123136766458
  - scenario: chirps
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.42670536575291057
    best_fixed_cost: 0.43141070059837516
  - scenario: chirps
    seed: 71030
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 8.196808196532377
    best_fixed_cost: 20.926360373106956
  - scenario: chirps
    seed: 71031
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 14.461820161232033
    best_fixed_cost: 42.03407630791459
  - scenario: step_sequences
    seed: 71000
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 7.687907006457726
    best_fixed_cost: 10.479104318601483
  - scenario: step_sequences
    seed: 71001
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 4.475930904490561
    best_fixed_cost: 14.687290466824097
  - scenario: step_sequences
    seed: 71002
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.964144217461974
    best_fixed_cost: 205.80227385448356
  - scenario: step_sequences
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 10.281838385559544
    best_fixed_cost: 66.42157676791776
  - scenario: step_sequences
    seed: 71004
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 8.766577664998804
    best_fixed_cost: 8.766665807055823
  - scenario: step_sequences
    seed: 71005
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 22.86611309688164
    best_fixed_cost: 22.86611309688164
  - scenario: step_sequences
    seed: 71006
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 7.789288306649324
    best_fixed_cost: 7.789325717975416
  - scenario: step_sequences
    seed: 71007
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 15.28075087138461
    best_fixed_cost: 28.94732781264486
  - scenario: step_sequences
    seed: 71008
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 21.897800723326917
    best_fixed_cost: 21.897800723326917
  - scenario: step_sequences
    seed: 71009
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 33.311596699375215
    best_fixed_cost: 33.311628073899996
  - scenario: step_sequences
    seed: 71010
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 7.65438991355226
    best_fixed_cost: 8.407986736651676
  - scenario: step_sequences
    seed: 71011
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 26.62632915500368
    best_fixed_cost: 26.626353368001247
  - scenario: step_sequences
    seed: 71012
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 18.343091542953
    best_fixed_cost: 26.691263367226988
  - scenario: step_sequences
    seed: 71013
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 4.531005903946475
    best_fixed_cost: 4.661946235347033
  - scenario: step_sequences
    seed: 71014
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 6.833558685586406
    best_fixed_cost: 7.28995415830908
  - scenario: step_sequences
    seed: 71015
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 2.466935046366651
    best_fixed_cost: 2.5309108863130767
  - scenario: step_sequences
    seed: 71016
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 3.2799909560607956
    best_fixed_cost: 3.280393867429063
  - scenario: step_sequences
    seed: 71017
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.6515770231288314
    best_fixed_cost: 3.3133185387001824
  - scenario: step_sequences
    seed: 71018
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 11.97374100806578
    best_fixed_cost: 12.402080075853458
  - scenario: step_sequences
    seed: 71019
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 4.819905116332256
    best_fixed_cost: 4.963616575643023
  - scenario: step_sequences
    seed: 71020
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.6863705035257794
    best_fixed_cost: 2.233103309090394
  - scenario: step_sequences
    seed: 71021
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.182841492205749
    best_fixed_cost: 2.182910528263316
  - scenario: step_sequences
    seed: 71022
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 12.630586089038495
    best_fixed_cost: 24.76536331346831
  - scenario: step_sequences
    seed: 71023
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 14.42108195286818
    best_fixed_cost: 17.59520325313627
  - scenario: step_sequences
    seed: 71024
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 6.844667562516257
    best_fixed_cost: 21.524229443339877
  - scenario: step_sequences
    seed: 71025
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 2.9369007580328135
    best_fixed_cost: 2.9369626045813817
  - scenario: step_sequences
    seed: 71026
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 19.6326350928654
    best_fixed_cost: 19.632725969493286
  - scenario: step_sequences
    seed: 71027
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 5.628950705705627
    best_fixed_cost: 8.178288102211223
  - scenario: step_sequences
    seed: 71028
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 9.065488818206623
    best_fixed_cost: 12.61541762288638
  - scenario: step_sequences
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 14.089837481148109
    best_fixed_cost: 723.1135569429783
  - scenario: step_sequences
    seed: 71030
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 10.799939145790576
    best_fixed_cost: 196.95585140425487
  - scenario: step_sequences
    seed: 71031
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 15.883159527342627
    best_fixed_cost: 24.505375694842268
  - scenario: velocity_shapes
    seed: 71000
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 5.900766876487223
    best_fixed_cost: 9.461824686238884
  - scenario: velocity_shapes
    seed: 71001
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 8.829761557555255
    best_fixed_cost: 9.044018050180663
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.04201516611050853
    best_fixed_cost: 0.04477603678962233
  - scenario: velocity_shapes
    seed: 71003
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 4.163742302175502
    best_fixed_cost: 10.755944926199327
  - scenario: velocity_shapes
    seed: 71004
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.7376867508021464
    best_fixed_cost: 0.9770908024340784
  - scenario: velocity_shapes
    seed: 71005
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.43642271302818847
    best_fixed_cost: 0.5253741813033728
  - scenario: velocity_shapes
    seed: 71006
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 0.4880584050644855
    best_fixed_cost: 0.4951107466169157
  - scenario: velocity_shapes
    seed: 71007
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 9.929682828781647
    best_fixed_cost: 91.76748086074612
  - scenario: velocity_shapes
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.045957098084130836
    best_fixed_cost: 0.045957098084130836
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.11914428740690025
    best_fixed_cost: 0.1784961038408443
  - scenario: velocity_shapes
    seed: 71010
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 1.2782297286855089
    best_fixed_cost: 1.6172401684979523
  - scenario: velocity_shapes
    seed: 71011
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 13.556623534648292
    best_fixed_cost: 19.892262922866948
  - scenario: velocity_shapes
    seed: 71012
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 95.62716901715874
    best_fixed_cost: 95.628068616013
  - scenario: velocity_shapes
    seed: 71013
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 9.008848729409369
    best_fixed_cost: 25.351032553776527
  - scenario: velocity_shapes
    seed: 71014
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.3503887403758163
    best_fixed_cost: 0.45473371760329157
  - scenario: velocity_shapes
    seed: 71015
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 5.20194954835585
    best_fixed_cost: 6.730516037069616
  - scenario: velocity_shapes
    seed: 71016
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.6307400144711502
    best_fixed_cost: 0.6898967164544323
  - scenario: velocity_shapes
    seed: 71017
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03221585957587356
    best_fixed_cost: 0.03221585957587356
  - scenario: velocity_shapes
    seed: 71018
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 5.599025098057201
    best_fixed_cost: 5.599046954506581
  - scenario: velocity_shapes
    seed: 71019
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.026784515824859276
    best_fixed_cost: 0.02685607418181854
  - scenario: velocity_shapes
    seed: 71020
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 7.897319110865788
    best_fixed_cost: 22.200822260268122
  - scenario: velocity_shapes
    seed: 71021
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 2.749906744292833
    best_fixed_cost: 6.218101675053399
  - scenario: velocity_shapes
    seed: 71022
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.32102388619374284
    best_fixed_cost: 0.8101261490801929
  - scenario: velocity_shapes
    seed: 71023
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.035823163441652595
    best_fixed_cost: 0.035823163441652595
  - scenario: velocity_shapes
    seed: 71024
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 9.797423067453495
    best_fixed_cost: 19.06438941739055
  - scenario: velocity_shapes
    seed: 71025
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 3.890927114559629
    best_fixed_cost: 4.90167184735807
  - scenario: velocity_shapes
    seed: 71026
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 32.310083988544235
    best_fixed_cost: 74.98157009245769
  - scenario: velocity_shapes
    seed: 71027
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 8.244807873606765
    best_fixed_cost: 21.863610428732173
  - scenario: velocity_shapes
    seed: 71028
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.13012582209859674
    best_fixed_cost: 0.1457313343595949
  - scenario: velocity_shapes
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.10117636753067617
    best_fixed_cost: 0.17543446359329232
  - scenario: velocity_shapes
    seed: 71030
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.20598581743306194
    best_fixed_cost: 0.22979136706650719
  - scenario: velocity_shapes
    seed: 71031
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.15508980700383418
    best_fixed_cost: 0.15831814269791059
  - scenario: fast
    seed: 71000
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 3.3583011216915337
    best_fixed_cost: 5.387522421057907
  - scenario: fast
    seed: 71001
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 7.173494356569392
    best_fixed_cost: 17.530760693544668
  - scenario: fast
    seed: 71002
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.9764725832458447
    best_fixed_cost: 5.584493159118969
  - scenario: fast
    seed: 71003
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.9560175976415316
    best_fixed_cost: 1.0910039485895158
  - scenario: fast
    seed: 71004
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 9.894611573183074
    best_fixed_cost: 27.541919823182447
  - scenario: fast
    seed: 71005
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 7.871743400038511
    best_fixed_cost: 18.140985455431945
  - scenario: fast
    seed: 71006
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.019811665597016533
    best_fixed_cost: 0.0198143911735356
  - scenario: fast
    seed: 71007
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.09428382149936737
    best_fixed_cost: 0.09428969878476347
  - scenario: fast
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.009608087369859
    best_fixed_cost: 0.009608087369859
  - scenario: fast
    seed: 71009
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.013990222895287329
    best_fixed_cost: 0.014193947829261293
  - scenario: fast
    seed: 71010
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 11.407590162727473
    best_fixed_cost: 24.249346745523656
  - scenario: fast
    seed: 71011
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 8.978356523438789
    best_fixed_cost: 12.64469581304952
  - scenario: fast
    seed: 71012
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 4.565839889288276
    best_fixed_cost: 5.9999734292108515
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.8738264120940041
    best_fixed_cost: 0.9927620596906135
  - scenario: fast
    seed: 71014
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.12234759461744213
    best_fixed_cost: 0.126257231512216
  - scenario: fast
    seed: 71015
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 22.80519986006097
    best_fixed_cost: 57.362247617817864
  - scenario: fast
    seed: 71016
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.21153856326827086
    best_fixed_cost: 0.21654473759226073
  - scenario: fast
    seed: 71017
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.6243682628336272
    best_fixed_cost: 0.6681033352110396
  - scenario: fast
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.012513343365470978
    best_fixed_cost: 0.01252649187153912
  - scenario: fast
    seed: 71019
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00863213233146378
    best_fixed_cost: 0.00863213233146378
  - scenario: fast
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.04183816488180517
    best_fixed_cost: 0.04183816488180517
  - scenario: fast
    seed: 71021
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.01600465468083819
    best_fixed_cost: 0.016008833593747322
  - scenario: fast
    seed: 71022
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 0.4524640897551729
    best_fixed_cost: 0.7360497862213355
  - scenario: fast
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 2.6046442320900174
    best_fixed_cost: 4.249848691489058
  - scenario: fast
    seed: 71024
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 1.2393766804245399
    best_fixed_cost: 1.3935855787045244
  - scenario: fast
    seed: 71025
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 1.4022935972482988
    best_fixed_cost: 1.909786329636756
  - scenario: fast
    seed: 71026
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 2.5831530447359414
    best_fixed_cost: 2.9483219248178285
  - scenario: fast
    seed: 71027
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 3.7036287593045185
    best_fixed_cost: 5.102130314922259
  - scenario: fast
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012700493901623018
    best_fixed_cost: 0.012700493901623018
  - scenario: fast
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.018118262313990482
    best_fixed_cost: 0.018118262313990482
  - scenario: fast
    seed: 71030
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 5.524439001842463
    best_fixed_cost: 6.24329650837947
  - scenario: fast
    seed: 71031
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.3418861756776533
    best_fixed_cost: 0.4072759004422243
  - scenario: slow_heavy
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.0701591446348049
    best_fixed_cost: 1.1490146132304573
  - scenario: slow_heavy
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 2.0785349231843044
    best_fixed_cost: 3.500014190906125
  - scenario: slow_heavy
    seed: 71002
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.6235611390473674
    best_fixed_cost: 0.9090439269704342
  - scenario: slow_heavy
    seed: 71003
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.3865588227461183
    best_fixed_cost: 1.1460244444624972
  - scenario: slow_heavy
    seed: 71004
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 2.048636673873382
    best_fixed_cost: 2.3223748220992126
  - scenario: slow_heavy
    seed: 71005
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 1.0341941966065558
    best_fixed_cost: 1.1026307195803575
  - scenario: slow_heavy
    seed: 71006
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 1.5705988134611324
    best_fixed_cost: 2.511340884063477
  - scenario: slow_heavy
    seed: 71007
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.22278617748658608
    best_fixed_cost: 0.22278617748658608
  - scenario: slow_heavy
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.2884213358149429
    best_fixed_cost: 0.2884213358149429
  - scenario: slow_heavy
    seed: 71009
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.40916303329435955
    best_fixed_cost: 0.5041495845005549
  - scenario: slow_heavy
    seed: 71010
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 2.5032179845464784
    best_fixed_cost: 3.2599393720666057
  - scenario: slow_heavy
    seed: 71011
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.3640177023887503
    best_fixed_cost: 3.7288645848350073
  - scenario: slow_heavy
    seed: 71012
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.9981070300365733
    best_fixed_cost: 3.622956210447789
  - scenario: slow_heavy
    seed: 71013
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.2776711575610055
    best_fixed_cost: 0.33066726186147305
  - scenario: slow_heavy
    seed: 71014
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.2789215402676464
    best_fixed_cost: 7.190421020520758
  - scenario: slow_heavy
    seed: 71015
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 2.8298674502779524
    best_fixed_cost: 2.830537996060867
  - scenario: slow_heavy
    seed: 71016
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.5713828429644023
    best_fixed_cost: 0.5735130281583501
  - scenario: slow_heavy
    seed: 71017
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.3550540238909517
    best_fixed_cost: 0.35747557232151234
  - scenario: slow_heavy
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 2.6512296675392415
    best_fixed_cost: 4.477306987216325
  - scenario: slow_heavy
    seed: 71019
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.26279426203276735
    best_fixed_cost: 0.5046588571143473
  - scenario: slow_heavy
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.39581363957676663
    best_fixed_cost: 0.39581363957676663
  - scenario: slow_heavy
    seed: 71021
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.9920504866219565
    best_fixed_cost: 2.740192741248582
  - scenario: slow_heavy
    seed: 71022
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.278953728859403
    best_fixed_cost: 0.4012149621773682
  - scenario: slow_heavy
    seed: 71023
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.5689170722408226
    best_fixed_cost: 0.8946396653016776
  - scenario: slow_heavy
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.2629551639735558
    best_fixed_cost: 0.4647364966351128
  - scenario: slow_heavy
    seed: 71025
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.3633178175331313
    best_fixed_cost: 0.6567518507329516
  - scenario: slow_heavy
    seed: 71026
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 1.1471860223180557
    best_fixed_cost: 6.689605302555148
  - scenario: slow_heavy
    seed: 71027
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.7443453696344502
    best_fixed_cost: 2.269435995581565
  - scenario: slow_heavy
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.2430410281944086
    best_fixed_cost: 0.2430410281944086
  - scenario: slow_heavy
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.39694244956484986
    best_fixed_cost: 0.39694244956484986
  - scenario: slow_heavy
    seed: 71030
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 1.2057763986403083
    best_fixed_cost: 2.9118099342774735
  - scenario: slow_heavy
    seed: 71031
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.2569012951489339
    best_fixed_cost: 0.25954442048590765
  - scenario: slow_light
    seed: 71000
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.7735902847573617
    best_fixed_cost: 0.9484803361932338
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.25914584484392733
    best_fixed_cost: 0.35794356013165013
  - scenario: slow_light
    seed: 71002
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.36902696968583587
    best_fixed_cost: 0.38257893258571457
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.389999174742659
    best_fixed_cost: 0.39419871320671296
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.4737633549974767
    best_fixed_cost: 0.6431119407896787
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.41797728547195157
    best_fixed_cost: 0.42392448018147316
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.35974762520146963
    best_fixed_cost: 0.3798808588725111
  - scenario: slow_light
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.25395738300023235
    best_fixed_cost: 0.3062692470680515
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.3339140469327517
    best_fixed_cost: 0.4520715598240223
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.5041920678511993
    best_fixed_cost: 0.8469420497134756
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.7705557801793309
    best_fixed_cost: 0.7944077539742245
  - scenario: slow_light
    seed: 71011
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 1.4946824732329798
    best_fixed_cost: 1.7883638893937457
  - scenario: slow_light
    seed: 71012
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.31591073498838823
    best_fixed_cost: 0.3846427899263476
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.28573639569986553
    best_fixed_cost: 0.31043929715236274
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.8430895771013062
    best_fixed_cost: 1.0085815060854812
  - scenario: slow_light
    seed: 71015
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 0.3361023621188922
    best_fixed_cost: 0.34889801537487375
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.7835663955634963
    best_fixed_cost: 0.9220017428030853
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.4273806665043107
    best_fixed_cost: 0.4821490761861233
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.38862973306731247
    best_fixed_cost: 0.4201914528918943
  - scenario: slow_light
    seed: 71019
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.3006129355677275
    best_fixed_cost: 0.30138460663873
  - scenario: slow_light
    seed: 71020
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.4648035269344709
    best_fixed_cost: 0.49426380629180533
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.3472302982460621
    best_fixed_cost: 0.36852861932187103
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.24900222411884462
    best_fixed_cost: 0.31829323378750235
  - scenario: slow_light
    seed: 71023
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.35312440234785647
    best_fixed_cost: 0.4610342980064625
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.22386025823665762
    best_fixed_cost: 0.47442382769363967
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.31749455642859714
    best_fixed_cost: 0.33016289422961703
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.6179597095585497
    best_fixed_cost: 0.8059586625941544
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.3982873550771443
    best_fixed_cost: 0.6905328474502886
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.27235982660969094
    best_fixed_cost: 0.535655517010628
  - scenario: slow_light
    seed: 71029
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.49495496463785726
    best_fixed_cost: 0.628302504371113
  - scenario: slow_light
    seed: 71030
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.2829908173586249
    best_fixed_cost: 1.6105858641862725
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.34079899633660204
    best_fixed_cost: 0.4093938811257748
  - scenario: plant_spread
    seed: 71000
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 11.16230096433151
    best_fixed_cost: 23.9111099861556
  - scenario: plant_spread
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 15.785646493844725
    best_fixed_cost: 73.80660571332541
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.26018140192637057
    best_fixed_cost: 2.4938015986124196
  - scenario: plant_spread
    seed: 71003
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 4.014481237889369
    best_fixed_cost: 18.470650929277696
  - scenario: plant_spread
    seed: 71004
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 15.594220004246822
    best_fixed_cost: 34.3244258795769
  - scenario: plant_spread
    seed: 71005
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 3.56411343830129
    best_fixed_cost: 5.367713532251938
  - scenario: plant_spread
    seed: 71006
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.6730074076971191
    best_fixed_cost: 0.6808987669518811
  - scenario: plant_spread
    seed: 71007
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 6.614455873338944
    best_fixed_cost: 7.419538341096187
  - scenario: plant_spread
    seed: 71008
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 14.41675185488008
    best_fixed_cost: 14.80551684726485
  - scenario: plant_spread
    seed: 71009
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.21548935374060352
    best_fixed_cost: 0.2155900343657568
  - scenario: plant_spread
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 27.825237082384863
    best_fixed_cost: 66.77845388014264
  - scenario: plant_spread
    seed: 71011
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 22.883848208996042
    best_fixed_cost: 40.33118320294103
  - scenario: plant_spread
    seed: 71012
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 9.645549613822737
    best_fixed_cost: 22.938011009231055
  - scenario: plant_spread
    seed: 71013
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 19.301818751873633
    best_fixed_cost: 19.843902483262863
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.37777111938681507
    best_fixed_cost: 3.11955951208009
  - scenario: plant_spread
    seed: 71015
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 40.47143238076967
    best_fixed_cost: 57.58101259837744
  - scenario: plant_spread
    seed: 71016
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.0135990716850616
    best_fixed_cost: 2.083804117770703
  - scenario: plant_spread
    seed: 71017
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 5.208065429350183
    best_fixed_cost: 5.338636681633445
  - scenario: plant_spread
    seed: 71018
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 5.132170555657962
    best_fixed_cost: 19.961488742918814
  - scenario: plant_spread
    seed: 71019
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.3246561967105228
    best_fixed_cost: 0.3246561967105228
  - scenario: plant_spread
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.9938679247049177
    best_fixed_cost: 0.9938679247049177
  - scenario: plant_spread
    seed: 71021
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 3.105756827733852
    best_fixed_cost: 9.86169316230363
  - scenario: plant_spread
    seed: 71022
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 35.513596282847324
    best_fixed_cost: 45.91905717440616
  - scenario: plant_spread
    seed: 71023
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 12.551836968317094
    best_fixed_cost: 33.7564457622986
  - scenario: plant_spread
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 10.972120204230613
    best_fixed_cost: 20.095822990717306
  - scenario: plant_spread
    seed: 71025
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 6.645867919629218
    best_fixed_cost: 18.08920319021761
  - scenario: plant_spread
    seed: 71026
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 30.36716609606937
    best_fixed_cost: 98.17936864252283
  - scenario: plant_spread
    seed: 71027
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 8.925344610138938
    best_fixed_cost: 21.638852317949333
  - scenario: plant_spread
    seed: 71028
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 3.9540312714892067
    best_fixed_cost: 6.362812503838108
  - scenario: plant_spread
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 3.6846516134742493
    best_fixed_cost: 3.9469999490160226
  - scenario: plant_spread
    seed: 71030
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.5576644357419633
    best_fixed_cost: 3.6428003450713833
  - scenario: plant_spread
    seed: 71031
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 7.056421222256408
    best_fixed_cost: 15.050106691023002
  - scenario: noise_x2
    seed: 71000
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 7.791950904848253
    best_fixed_cost: 17.210624843620785
  - scenario: noise_x2
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 11.548178911556013
    best_fixed_cost: 70.86194165559235
  - scenario: noise_x2
    seed: 71002
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 0.11521220057805068
    best_fixed_cost: 0.11533078568832696
  - scenario: noise_x2
    seed: 71003
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 4.089345100812607
    best_fixed_cost: 21.70563249039535
  - scenario: noise_x2
    seed: 71004
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 10.49473479204724
    best_fixed_cost: 37.96957854990954
  - scenario: noise_x2
    seed: 71005
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.3973867488254706
    best_fixed_cost: 0.40895533865387657
  - scenario: noise_x2
    seed: 71006
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.7414857085626895
    best_fixed_cost: 0.7560757497566919
  - scenario: noise_x2
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.9055766901026228
    best_fixed_cost: 1.1197642440620783
  - scenario: noise_x2
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11636465308650779
    best_fixed_cost: 0.11636465308650779
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.3064128428151581
    best_fixed_cost: 0.34420084163656
  - scenario: noise_x2
    seed: 71010
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 19.095437818295196
    best_fixed_cost: 31.189798611411092
  - scenario: noise_x2
    seed: 71011
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 23.815831198230327
    best_fixed_cost: 44.3009192621139
  - scenario: noise_x2
    seed: 71012
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 8.235695572578875
    best_fixed_cost: 22.632661276496407
  - scenario: noise_x2
    seed: 71013
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 11.844635355123648
    best_fixed_cost: 13.841202799349244
  - scenario: noise_x2
    seed: 71014
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.8084583556052726
    best_fixed_cost: 0.8989863769484001
  - scenario: noise_x2
    seed: 71015
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 34.39266299899599
    best_fixed_cost: 42.84114131097306
  - scenario: noise_x2
    seed: 71016
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.4186372260539258
    best_fixed_cost: 0.4376309646627817
  - scenario: noise_x2
    seed: 71017
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 2.7474218984118814
    best_fixed_cost: 3.01285961706973
  - scenario: noise_x2
    seed: 71018
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 5.7293337536260225
    best_fixed_cost: 25.175333679815374
  - scenario: noise_x2
    seed: 71019
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 0.0945697710039733
    best_fixed_cost: 0.10147776018853535
  - scenario: noise_x2
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.14135517381932602
    best_fixed_cost: 0.14135517381932602
  - scenario: noise_x2
    seed: 71021
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.6507923061306493
    best_fixed_cost: 8.007740673212643
  - scenario: noise_x2
    seed: 71022
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 49.42522965714098
    best_fixed_cost: 59.505493869987504
  - scenario: noise_x2
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 6.637089666241837
    best_fixed_cost: 22.171743279879493
  - scenario: noise_x2
    seed: 71024
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 6.372649130606286
    best_fixed_cost: 13.667670350665748
  - scenario: noise_x2
    seed: 71025
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 3.461329267825587
    best_fixed_cost: 10.553385821890508
  - scenario: noise_x2
    seed: 71026
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 36.84145479546652
    best_fixed_cost: 132.24656176980056
  - scenario: noise_x2
    seed: 71027
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 8.052269532648015
    best_fixed_cost: 28.078158219453282
  - scenario: noise_x2
    seed: 71028
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 2.392646810478209
    best_fixed_cost: 3.280139529212914
  - scenario: noise_x2
    seed: 71029
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.2677008193335394
    best_fixed_cost: 0.33023458200633804
  - scenario: noise_x2
    seed: 71030
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 1.1569081457846524
    best_fixed_cost: 1.1578688504363297
  - scenario: noise_x2
    seed: 71031
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.45866144433740896
    best_fixed_cost: 0.4797456985777734
  - scenario: disturbances
    seed: 71000
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 13.364343956586499
    best_fixed_cost: 20.38404181304286
  - scenario: disturbances
    seed: 71001
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 12.301935183073429
    best_fixed_cost: 71.46012212158277
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.3125646379842276
    best_fixed_cost: 0.4123579285846369
  - scenario: disturbances
    seed: 71003
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 5.090172765665066
    best_fixed_cost: 22.691475251833634
  - scenario: disturbances
    seed: 71004
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 13.393491678998798
    best_fixed_cost: 39.3682324939455
  - scenario: disturbances
    seed: 71005
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 2.9860766902175646
    best_fixed_cost: 3.9171671807135064
  - scenario: disturbances
    seed: 71006
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.330180509483545
    best_fixed_cost: 2.6071901192220213
  - scenario: disturbances
    seed: 71007
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 6.385962373316864
    best_fixed_cost: 7.099189010527917
  - scenario: disturbances
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 1.3084326240240733
    best_fixed_cost: 1.3084326240240733
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.457203603596525
    best_fixed_cost: 5.442276234064112
  - scenario: disturbances
    seed: 71010
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 19.286434026218988
    best_fixed_cost: 33.03247788358082
  - scenario: disturbances
    seed: 71011
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 24.639930965015438
    best_fixed_cost: 43.56488585367305
  - scenario: disturbances
    seed: 71012
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 9.691072572002202
    best_fixed_cost: 23.71558588643505
  - scenario: disturbances
    seed: 71013
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 11.784689611315613
    best_fixed_cost: 13.772990289315103
  - scenario: disturbances
    seed: 71014
    m_c: 10.0
    b_c: 17782.794100389227
    total_cost: 1.0304627908924264
    best_fixed_cost: 4.341013657053748
  - scenario: disturbances
    seed: 71015
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 34.14754328072318
    best_fixed_cost: 43.85221631455285
  - scenario: disturbances
    seed: 71016
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.3301356982238364
    best_fixed_cost: 1.9253264929275105
  - scenario: disturbances
    seed: 71017
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 2.7448824993536403
    best_fixed_cost: 2.999368438762523
  - scenario: disturbances
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 18.853108733875523
    best_fixed_cost: 34.01568565714011
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.5816605023739667
    best_fixed_cost: 0.653465961311731
  - scenario: disturbances
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 1.0096628661476972
    best_fixed_cost: 1.0096628661476972
  - scenario: disturbances
    seed: 71021
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 2.9822250477469723
    best_fixed_cost: 8.139155016118496
  - scenario: disturbances
    seed: 71022
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 53.43768081022063
    best_fixed_cost: 65.57459161963935
  - scenario: disturbances
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 6.703439246676481
    best_fixed_cost: 22.22363088975119
  - scenario: disturbances
    seed: 71024
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 6.713195413040952
    best_fixed_cost: 14.171381482642719
  - scenario: disturbances
    seed: 71025
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 3.9734620814682504
    best_fixed_cost: 11.13508903426545
  - scenario: disturbances
    seed: 71026
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 37.12780947799759
    best_fixed_cost: 128.390625880115
  - scenario: disturbances
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 8.181172546859024
    best_fixed_cost: 28.479012778880456
  - scenario: disturbances
    seed: 71028
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.445075205670457
    best_fixed_cost: 3.024971326301049
  - scenario: disturbances
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.9987449956852428
    best_fixed_cost: 2.0190202297208923
  - scenario: disturbances
    seed: 71030
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 1.3485390826354746
    best_fixed_cost: 1.348540847440551
  - scenario: disturbances
    seed: 71031
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.7737961948086987
    best_fixed_cost: 2.0986663704674946
  open: true
- preference: 0.25
  oracle_const: 9.54793484225713
  best_fixed: 27.668963790014875
  ratio: 0.3450774273557281
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.6379060915540247
    best_fixed_cost: 1.0709856993886757
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.1468805042052156
    best_fixed_cost: 0.15022756966966952
  - scenario: load_ramps
    seed: 71002
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 4.636760918858077
    best_fixed_cost: 10.50252768144544
  - scenario: load_ramps
    seed: 71003
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.2029942808651594
    best_fixed_cost: 0.2040568571125444
  - scenario: load_ramps
    seed: 71004
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 11.9907096191289
    best_fixed_cost: 14.507359461739625
  - scenario: load_ramps
    seed: 71005
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 4.841767860183428
    best_fixed_cost: 5.443504914985248
  - scenario: load_ramps
    seed: 71006
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.027723348560142632
    best_fixed_cost: 0.027865470784121806
  - scenario: load_ramps
    seed: 71007
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 25.858673878362822
    best_fixed_cost: 26.499053853461703
  - scenario: load_ramps
    seed: 71008
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.47560627228335506
    best_fixed_cost: 0.551701806123522
  - scenario: load_ramps
    seed: 71009
    m_c: 1.0
    b_c: 100000000.0
    total_cost: 30.69886723073526
    best_fixed_cost: 578.929384511209
  - scenario: load_ramps
    seed: 71010
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 15.500343498949174
    best_fixed_cost: 21.580378031546086
  - scenario: load_ramps
    seed: 71011
    m_c: 100.0
    b_c: 100000.0
    total_cost: 23.902286823815178
    best_fixed_cost: 72.68832247421977
  - scenario: load_ramps
    seed: 71012
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 17.6395158370023
    best_fixed_cost: 39.1609411245101
  - scenario: load_ramps
    seed: 71013
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 17.245279695133082
    best_fixed_cost: 19.361190697653193
  - scenario: load_ramps
    seed: 71014
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 18.588668217155973
    best_fixed_cost: 21.808197666569356
  - scenario: load_ramps
    seed: 71015
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 17.798669905830955
    best_fixed_cost: 20.059575184484597
  - scenario: load_ramps
    seed: 71016
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.915070442628008
    best_fixed_cost: 2.015414793286379
  - scenario: load_ramps
    seed: 71017
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 3.4423105700130554
    best_fixed_cost: 3.4461880906452578
  - scenario: load_ramps
    seed: 71018
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 6.887439473340967
    best_fixed_cost: 6.887439473340967
  - scenario: load_ramps
    seed: 71019
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 16.214411674087557
    best_fixed_cost: 36.614368629901605
  - scenario: load_ramps
    seed: 71020
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.6841940495587422
    best_fixed_cost: 0.7270295589591822
  - scenario: load_ramps
    seed: 71021
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.8807329892056317
    best_fixed_cost: 4.307876071675409
  - scenario: load_ramps
    seed: 71022
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.14213180920335883
    best_fixed_cost: 0.14557364700419023
  - scenario: load_ramps
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 19.095709838394324
    best_fixed_cost: 27.923032242102565
  - scenario: load_ramps
    seed: 71024
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 2.136521036138076
    best_fixed_cost: 3.6991134091848914
  - scenario: load_ramps
    seed: 71025
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 8.103613901183271
    best_fixed_cost: 11.763157245877363
  - scenario: load_ramps
    seed: 71026
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 15.032331619019999
    best_fixed_cost: 35.29028216648893
  - scenario: load_ramps
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 6.207280329829152
    best_fixed_cost: 11.520138824570878
  - scenario: load_ramps
    seed: 71028
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 19.760285183077162
    best_fixed_cost: 20.663981592243506
  - scenario: load_ramps
    seed: 71029
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.7240586556521911
    best_fixed_cost: 0.7828633744130231
  - scenario: load_ramps
    seed: 71030
    m_c: 100.0
    b_c: 100000.0
    total_cost: 79.87039018059862
    best_fixed_cost: 214.10557519462705
  - scenario: load_ramps
    seed: 71031
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 26.517133268005146
    best_fixed_cost: 34.19118681644809
  - scenario: chirps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 1.5613723505182766
    best_fixed_cost: 2.2366273348591603
  - scenario: chirps
    seed: 71001
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.18894421068584136
    best_fixed_cost: 0.28901214565707106
  - scenario: chirps
    seed: 71002
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 5.085380710365048
    best_fixed_cost: 5.085380710365048
  - scenario: chirps
    seed: 71003
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 19.763820477136623
    best_fixed_cost: 31.73948926900956
  - scenario: chirps
    seed: 71004
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 9.05129985767465
    best_fixed_cost: 9.051721187075332
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2351123596701864
    best_fixed_cost: 0.5651444867062334
  - scenario: chirps
    seed: 71006
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.4767667970067032
    best_fixed_cost: 0.49827674408730577
  - scenario: chirps
    seed: 71007
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 3.2441473110496144
    best_fixed_cost: 3.2441473110496144
  - scenario: chirps
    seed: 71008
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 16.20376652622983
    best_fixed_cost: 29.723670810797707
  - scenario: chirps
    seed: 71009
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 2.546023574480264
    best_fixed_cost: 3.4360700080113467
  - scenario: chirps
    seed: 71010
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.4755834133215693
    best_fixed_cost: 1.5731773568313516
  - scenario: chirps
    seed: 71011
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 18.174575275468047
    best_fixed_cost: 34.76368993187584
  - scenario: chirps
    seed: 71012
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 9.00442186155108
    best_fixed_cost: 20.426114745228837
  - scenario: chirps
    seed: 71013
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.3674826551595143
    best_fixed_cost: 0.478541681646107
  - scenario: chirps
    seed: 71014
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 23.14725497935898
    best_fixed_cost: 23.147307542203045
  - scenario: chirps
    seed: 71015
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 30.58159830293338
    best_fixed_cost: 168.41396724920057
  - scenario: chirps
    seed: 71016
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 3.4808683344821545
    best_fixed_cost: 3.51295644930431
  - scenario: chirps
    seed: 71017
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 5.914050064773639
    best_fixed_cost: 6.867178785390593
  - scenario: chirps
    seed: 71018
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 7.892736571463654
    best_fixed_cost: 12.689437809012379
  - scenario: chirps
    seed: 71019
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 13.371082470670913
    best_fixed_cost: 13.371082470670913
  - scenario: chirps
    seed: 71020
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 1.9312452710118302
    best_fixed_cost: 2.3621111379495594
  - scenario: chirps
    seed: 71021
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 4.909283017781029
    best_fixed_cost: 4.985954923993782
  - scenario: chirps
    seed: 71022
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.01680852682998111
    best_fixed_cost: 0.017037302129869952
  - scenario: chirps
    seed: 71023
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 1.2730449668204482
    best_fixed_cost: 1.3937725696645265
  - scenario: chirps
    seed: 71024
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 1.9970313464991656
    best_fixed_cost: 1.9970319974998898
  - scenario: chirps
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 13.304695051116397
    best_fixed_cost: 13.304695051116411
  - scenario: chirps
    seed: 71026
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 39.20932779535604
    best_fixed_cost: 149.40629746135724
  - scenario: chirps
    seed: 71027
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 9.74063574365167
    best_fixed_cost: 9.81994729656378
  - scenario: chirps
    seed: 71028
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.11758238455015924
    best_fixed_cost: 0.20906766852340086
  - scenario: chirps
    seed: 71029
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.8822335169551058
    best_fixed_cost: 0.8822454266561705
  - scenario: chirps
    seed: 71030
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 19.855277709704286
    best_fixed_cost: 44.86640973092388
  - scenario: chirps
    seed: 71031
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 33.7032959634993
    best_fixed_cost: 79.4093805228981
  - scenario: step_sequences
    seed: 71000
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 18.193582159126876
    best_fixed_cost: 22.490553862880823
  - scenario: step_sequences
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 9.953588873752995
    best_fixed_cost: 31.12581207949374
  - scenario: step_sequences
    seed: 71002
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 14.742949684502179
    best_fixed_cost: 304.4690730238369
  - scenario: step_sequences
    seed: 71003
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 24.085383976414622
    best_fixed_cost: 141.0661472569513
  - scenario: step_sequences
    seed: 71004
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 14.04935427758242
    best_fixed_cost: 14.0493893054508
  - scenario: step_sequences
    seed: 71005
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 30.780630862077004
    best_fixed_cost: 30.781535273020577
  - scenario: step_sequences
    seed: 71006
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 12.103143996373348
    best_fixed_cost: 12.269865103711481
  - scenario: step_sequences
    seed: 71007
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 15.227250226172616
    best_fixed_cost: 37.24041566424652
  - scenario: step_sequences
    seed: 71008
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 30.607436767987732
    best_fixed_cost: 32.06638380417581
  - scenario: step_sequences
    seed: 71009
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 43.85622294450986
    best_fixed_cost: 44.15028080618153
  - scenario: step_sequences
    seed: 71010
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 12.915487073116806
    best_fixed_cost: 12.919147105406282
  - scenario: step_sequences
    seed: 71011
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 36.11644577166247
    best_fixed_cost: 40.145957191438484
  - scenario: step_sequences
    seed: 71012
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 34.5147590250082
    best_fixed_cost: 46.68007583884055
  - scenario: step_sequences
    seed: 71013
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.0365364351128346
    best_fixed_cost: 7.862595931098501
  - scenario: step_sequences
    seed: 71014
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 15.233099641405989
    best_fixed_cost: 15.233101313652107
  - scenario: step_sequences
    seed: 71015
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 4.980066951182326
    best_fixed_cost: 4.980066951182327
  - scenario: step_sequences
    seed: 71016
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 5.981419392024021
    best_fixed_cost: 5.982160942119524
  - scenario: step_sequences
    seed: 71017
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 5.308054554133519
    best_fixed_cost: 6.125559641619227
  - scenario: step_sequences
    seed: 71018
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 18.478679129791253
    best_fixed_cost: 19.92490444077743
  - scenario: step_sequences
    seed: 71019
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 6.966416621106324
    best_fixed_cost: 8.064082178119758
  - scenario: step_sequences
    seed: 71020
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 3.711807154799673
    best_fixed_cost: 4.473754623863369
  - scenario: step_sequences
    seed: 71021
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 3.79677430903749
    best_fixed_cost: 3.7967912759539963
  - scenario: step_sequences
    seed: 71022
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 12.57651846077434
    best_fixed_cost: 31.58214030346973
  - scenario: step_sequences
    seed: 71023
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 16.459037840243855
    best_fixed_cost: 22.019811864290638
  - scenario: step_sequences
    seed: 71024
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 15.441120685074297
    best_fixed_cost: 41.48988765080945
  - scenario: step_sequences
    seed: 71025
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 5.271957256045663
    best_fixed_cost: 5.280277810330928
  - scenario: step_sequences
    seed: 71026
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 27.74454324533683
    best_fixed_cost: 27.74454324533683
  - scenario: step_sequences
    seed: 71027
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 6.5969728010711
    best_fixed_cost: 11.511636707767645
  - scenario: step_sequences
    seed: 71028
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 10.781314671851414
    best_fixed_cost: 19.20376152950944
  - scenario: step_sequences
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 32.26045997518949
    best_fixed_cost: 1396.8129930604912
  - scenario: step_sequences
    seed: 71030
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 25.118476264647928
    best_fixed_cost: 364.71523692626994
  - scenario: step_sequences
    seed: 71031
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 16.251089400960804
    best_fixed_cost: 30.552447894691817
  - scenario: velocity_shapes
    seed: 71000
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 6.4864184773014335
    best_fixed_cost: 13.93349086094212
  - scenario: velocity_shapes
    seed: 71001
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 19.8961888615559
    best_fixed_cost: 19.896191854970482
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.035066325819405116
    best_fixed_cost: 0.03982470738813292
  - scenario: velocity_shapes
    seed: 71003
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 9.875716462967931
    best_fixed_cost: 21.751480247849557
  - scenario: velocity_shapes
    seed: 71004
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 1.3216218016165735
    best_fixed_cost: 1.7229413639452278
  - scenario: velocity_shapes
    seed: 71005
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.726573560861615
    best_fixed_cost: 0.9274509492061601
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.9436011856670432
    best_fixed_cost: 0.94360280679622
  - scenario: velocity_shapes
    seed: 71007
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 24.10621898832667
    best_fixed_cost: 161.28727480645773
  - scenario: velocity_shapes
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0382975817367757
    best_fixed_cost: 0.0382975817367757
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.0993820996151377
    best_fixed_cost: 0.23645781875699023
  - scenario: velocity_shapes
    seed: 71010
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 2.3757264121946533
    best_fixed_cost: 2.8156555993873322
  - scenario: velocity_shapes
    seed: 71011
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 14.50724291468155
    best_fixed_cost: 25.866156969254867
  - scenario: velocity_shapes
    seed: 71012
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 116.38129375891293
    best_fixed_cost: 121.59053310431801
  - scenario: velocity_shapes
    seed: 71013
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 21.948977768314915
    best_fixed_cost: 51.38865463719262
  - scenario: velocity_shapes
    seed: 71014
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.29301333955522785
    best_fixed_cost: 0.5268461232251924
  - scenario: velocity_shapes
    seed: 71015
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 6.524081214838626
    best_fixed_cost: 10.588811184720134
  - scenario: velocity_shapes
    seed: 71016
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.9449911858703095
    best_fixed_cost: 1.22819701460086
  - scenario: velocity_shapes
    seed: 71017
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0268465496465613
    best_fixed_cost: 0.0268465496465613
  - scenario: velocity_shapes
    seed: 71018
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 7.79901320948525
    best_fixed_cost: 8.503206368809224
  - scenario: velocity_shapes
    seed: 71019
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.02232240696221348
    best_fixed_cost: 0.02238474529658226
  - scenario: velocity_shapes
    seed: 71020
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 19.166795716845463
    best_fixed_cost: 42.363639871273136
  - scenario: velocity_shapes
    seed: 71021
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 6.292408762822078
    best_fixed_cost: 10.96090532814094
  - scenario: velocity_shapes
    seed: 71022
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.595023156043156
    best_fixed_cost: 0.9972476198059708
  - scenario: velocity_shapes
    seed: 71023
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.029852636201377163
    best_fixed_cost: 0.029852636201377163
  - scenario: velocity_shapes
    seed: 71024
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 10.253035082785829
    best_fixed_cost: 25.951412930701878
  - scenario: velocity_shapes
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 5.16652431856504
    best_fixed_cost: 8.528350594268657
  - scenario: velocity_shapes
    seed: 71026
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 31.854828077854876
    best_fixed_cost: 95.50098835765989
  - scenario: velocity_shapes
    seed: 71027
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 19.828646923504333
    best_fixed_cost: 40.21758132790103
  - scenario: velocity_shapes
    seed: 71028
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.1084397366253683
    best_fixed_cost: 0.14881212472415903
  - scenario: velocity_shapes
    seed: 71029
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 0.11732526495248626
    best_fixed_cost: 0.28768834987692404
  - scenario: velocity_shapes
    seed: 71030
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.1988152117392792
    best_fixed_cost: 0.25081201585726004
  - scenario: velocity_shapes
    seed: 71031
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.19375471135235955
    best_fixed_cost: 0.19375471234000674
  - scenario: fast
    seed: 71000
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 7.548335698091501
    best_fixed_cost: 9.799032116886199
  - scenario: fast
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 17.313066076324322
    best_fixed_cost: 34.397140694250474
  - scenario: fast
    seed: 71002
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 4.79420350639408
    best_fixed_cost: 9.866422959334813
  - scenario: fast
    seed: 71003
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 1.3113084209775083
    best_fixed_cost: 1.96538565338898
  - scenario: fast
    seed: 71004
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 9.978319094358326
    best_fixed_cost: 44.382507955524915
  - scenario: fast
    seed: 71005
    m_c: 1.0
    b_c: 100000.0
    total_cost: 7.931793588930594
    best_fixed_cost: 27.805475180926326
  - scenario: fast
    seed: 71006
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.01671362022520112
    best_fixed_cost: 0.01671362022520112
  - scenario: fast
    seed: 71007
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.13155281341500902
    best_fixed_cost: 0.13529494202008302
  - scenario: fast
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0080067394748825
    best_fixed_cost: 0.0080067394748825
  - scenario: fast
    seed: 71009
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.011658519079406108
    best_fixed_cost: 0.012191346997390978
  - scenario: fast
    seed: 71010
    m_c: 10.0
    b_c: 100000.0
    total_cost: 11.9188250809907
    best_fixed_cost: 39.63712616909447
  - scenario: fast
    seed: 71011
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 9.810997584145314
    best_fixed_cost: 18.029626176786948
  - scenario: fast
    seed: 71012
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 10.257039205399137
    best_fixed_cost: 11.523679113029404
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.1568482992501399
    best_fixed_cost: 1.7424963249271457
  - scenario: fast
    seed: 71014
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.17819627401243832
    best_fixed_cost: 0.2100650925027469
  - scenario: fast
    seed: 71015
    m_c: 10.0
    b_c: 100000.0
    total_cost: 22.18210653366585
    best_fixed_cost: 83.43003178813014
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.35468187761886494
    best_fixed_cost: 0.41976006048450726
  - scenario: fast
    seed: 71017
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 1.139019172340059
    best_fixed_cost: 1.13904242417644
  - scenario: fast
    seed: 71018
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.012836579120899852
    best_fixed_cost: 0.012900646920238151
  - scenario: fast
    seed: 71019
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00719344360955315
    best_fixed_cost: 0.00719344360955315
  - scenario: fast
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.034865137401504306
    best_fixed_cost: 0.034865137401504306
  - scenario: fast
    seed: 71021
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 0.013896449699650574
    best_fixed_cost: 0.013896449699650629
  - scenario: fast
    seed: 71022
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 0.8992058207901231
    best_fixed_cost: 1.1291439429285939
  - scenario: fast
    seed: 71023
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 5.665396228832354
    best_fixed_cost: 7.247903885904498
  - scenario: fast
    seed: 71024
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.5959555837374513
    best_fixed_cost: 2.258473210594744
  - scenario: fast
    seed: 71025
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 2.931847848212348
    best_fixed_cost: 3.2864201213176
  - scenario: fast
    seed: 71026
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 5.303480200311943
    best_fixed_cost: 5.4812541224667015
  - scenario: fast
    seed: 71027
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 4.504512778199841
    best_fixed_cost: 8.50871632055381
  - scenario: fast
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.01058374491801918
    best_fixed_cost: 0.01058374491801918
  - scenario: fast
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015098551928325401
    best_fixed_cost: 0.015098551928325401
  - scenario: fast
    seed: 71030
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 6.559168889606472
    best_fixed_cost: 8.991116524443592
  - scenario: fast
    seed: 71031
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.4473419108359265
    best_fixed_cost: 0.729974201708759
  - scenario: slow_heavy
    seed: 71000
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.205047736291391
    best_fixed_cost: 1.205212804382664
  - scenario: slow_heavy
    seed: 71001
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 3.317155706343804
    best_fixed_cost: 4.080064218172325
  - scenario: slow_heavy
    seed: 71002
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.790656891755789
    best_fixed_cost: 0.9727474151636349
  - scenario: slow_heavy
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.4533657920309503
    best_fixed_cost: 1.7556318049640922
  - scenario: slow_heavy
    seed: 71004
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.830266230131339
    best_fixed_cost: 2.9615240853951654
  - scenario: slow_heavy
    seed: 71005
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 1.2903374902032017
    best_fixed_cost: 1.2912818622974318
  - scenario: slow_heavy
    seed: 71006
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 2.604873752880534
    best_fixed_cost: 3.763519406799458
  - scenario: slow_heavy
    seed: 71007
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.18565514790548837
    best_fixed_cost: 0.18565514790548837
  - scenario: slow_heavy
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.24035111317911906
    best_fixed_cost: 0.24035111317911906
  - scenario: slow_heavy
    seed: 71009
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 0.4011067654784492
    best_fixed_cost: 0.5537587468008944
  - scenario: slow_heavy
    seed: 71010
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 3.1889379622106677
    best_fixed_cost: 3.4072889898552137
  - scenario: slow_heavy
    seed: 71011
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 3.122288171895965
    best_fixed_cost: 3.966434853911213
  - scenario: slow_heavy
    seed: 71012
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 1.7617744531752808
    best_fixed_cost: 3.9905037928737674
  - scenario: slow_heavy
    seed: 71013
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.27370557331807294
    best_fixed_cost: 0.3010874752184357
  - scenario: slow_heavy
    seed: 71014
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 2.075807546045769
    best_fixed_cost: 11.087425145347693
  - scenario: slow_heavy
    seed: 71015
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 2.9941036866229176
    best_fixed_cost: 2.9971797234478452
  - scenario: slow_heavy
    seed: 71016
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.48560160645003836
    best_fixed_cost: 0.48810536519842457
  - scenario: slow_heavy
    seed: 71017
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.3079150899454516
    best_fixed_cost: 0.30999060091803726
  - scenario: slow_heavy
    seed: 71018
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 4.609857190762186
    best_fixed_cost: 6.887965070649196
  - scenario: slow_heavy
    seed: 71019
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.24154665305487283
    best_fixed_cost: 0.636978894733678
  - scenario: slow_heavy
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.3298446996473055
    best_fixed_cost: 0.3298446996473055
  - scenario: slow_heavy
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.6982015402063242
    best_fixed_cost: 4.199576403087276
  - scenario: slow_heavy
    seed: 71022
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.33002625000867875
    best_fixed_cost: 0.5342115935421093
  - scenario: slow_heavy
    seed: 71023
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.704504523601192
    best_fixed_cost: 0.913457745420764
  - scenario: slow_heavy
    seed: 71024
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.2947760498845258
    best_fixed_cost: 0.45650988786988206
  - scenario: slow_heavy
    seed: 71025
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.42534069376254746
    best_fixed_cost: 0.6575708991056655
  - scenario: slow_heavy
    seed: 71026
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 1.9187931259520916
    best_fixed_cost: 10.134985741763485
  - scenario: slow_heavy
    seed: 71027
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 2.4643303790830062
    best_fixed_cost: 3.004706112388954
  - scenario: slow_heavy
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.20253419016200716
    best_fixed_cost: 0.20253419016200716
  - scenario: slow_heavy
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.3308266648869078
    best_fixed_cost: 0.3308266648869078
  - scenario: slow_heavy
    seed: 71030
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 1.3778819614230968
    best_fixed_cost: 3.5374142769455523
  - scenario: slow_heavy
    seed: 71031
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.22280952042228083
    best_fixed_cost: 0.2236211144197582
  - scenario: slow_light
    seed: 71000
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.6474384470379556
    best_fixed_cost: 1.0540803661982507
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.21749423529742537
    best_fixed_cost: 0.48203834402356455
  - scenario: slow_light
    seed: 71002
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.3138559165840988
    best_fixed_cost: 0.35978429438498316
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.32892173501359545
    best_fixed_cost: 0.33547441716000503
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.40310688583880605
    best_fixed_cost: 0.8122015088207386
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.35438199012670685
    best_fixed_cost: 0.36493016948802576
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.3020057394076696
    best_fixed_cost: 0.3743054845689298
  - scenario: slow_light
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.21202954599099708
    best_fixed_cost: 0.3538662256155415
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.278331672625996
    best_fixed_cost: 0.5699546605168521
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.42370605913297543
    best_fixed_cost: 1.2852264149120012
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.6507065412491795
    best_fixed_cost: 0.6673379753043726
  - scenario: slow_light
    seed: 71011
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 1.2500655325025987
    best_fixed_cost: 1.9298310853944947
  - scenario: slow_light
    seed: 71012
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.26335865731623526
    best_fixed_cost: 0.4362946630382487
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.23929923621033708
    best_fixed_cost: 0.29415582430557086
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.7044028951941005
    best_fixed_cost: 1.0841891922852849
  - scenario: slow_light
    seed: 71015
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 0.29013665029134633
    best_fixed_cost: 0.32298247807116065
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.6566950955871381
    best_fixed_cost: 0.9816095795843213
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.35925244147403856
    best_fixed_cost: 0.49092942696036085
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.3273122661012444
    best_fixed_cost: 0.40179418188407684
  - scenario: slow_light
    seed: 71019
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.2514355587394932
    best_fixed_cost: 0.2604698243982805
  - scenario: slow_light
    seed: 71020
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.38738186154069065
    best_fixed_cost: 0.4578197298893751
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.290234382082893
    best_fixed_cost: 0.3558336757201023
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.20989157954675156
    best_fixed_cost: 0.39839086170031324
  - scenario: slow_light
    seed: 71023
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.29640404561169587
    best_fixed_cost: 0.5995734349819272
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.1884541351589687
    best_fixed_cost: 0.8325843928381107
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.26522585423070877
    best_fixed_cost: 0.2719141611796867
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.5162565293062441
    best_fixed_cost: 0.9556073746356274
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.3379931824535396
    best_fixed_cost: 1.0799641971653193
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.23075191927121894
    best_fixed_cost: 0.9079392461122981
  - scenario: slow_light
    seed: 71029
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.4164374698120899
    best_fixed_cost: 0.7334729879549972
  - scenario: slow_light
    seed: 71030
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.0722598510623333
    best_fixed_cost: 1.8402580852725754
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2884146389891342
    best_fixed_cost: 0.46366521623760826
  - scenario: plant_spread
    seed: 71000
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 21.912790878173702
    best_fixed_cost: 47.24092191335688
  - scenario: plant_spread
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 30.287664365761234
    best_fixed_cost: 154.79199112679638
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.21993558358835827
    best_fixed_cost: 1.9422564836505036
  - scenario: plant_spread
    seed: 71003
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 9.027837925767503
    best_fixed_cost: 31.812106246300544
  - scenario: plant_spread
    seed: 71004
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 27.9254696388846
    best_fixed_cost: 61.5856191174752
  - scenario: plant_spread
    seed: 71005
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 2.9967866655579796
    best_fixed_cost: 4.11083465859269
  - scenario: plant_spread
    seed: 71006
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.9693696476167595
    best_fixed_cost: 1.0675369366626046
  - scenario: plant_spread
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 7.598145072733837
    best_fixed_cost: 7.622965197388811
  - scenario: plant_spread
    seed: 71008
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 12.013966281601025
    best_fixed_cost: 12.27544972042257
  - scenario: plant_spread
    seed: 71009
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.3528554909205598
    best_fixed_cost: 0.3621579430579447
  - scenario: plant_spread
    seed: 71010
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 26.510788886894815
    best_fixed_cost: 75.96903493430062
  - scenario: plant_spread
    seed: 71011
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 22.545892610347536
    best_fixed_cost: 52.1417544174889
  - scenario: plant_spread
    seed: 71012
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 20.747129510179096
    best_fixed_cost: 42.66246446583349
  - scenario: plant_spread
    seed: 71013
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 25.994557768394525
    best_fixed_cost: 25.994557768394525
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.35251906970905234
    best_fixed_cost: 2.274783129478856
  - scenario: plant_spread
    seed: 71015
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 42.071561166986655
    best_fixed_cost: 72.14337059342412
  - scenario: plant_spread
    seed: 71016
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.9300417521564195
    best_fixed_cost: 1.9664453520360827
  - scenario: plant_spread
    seed: 71017
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 7.417661588692167
    best_fixed_cost: 7.4176616147373275
  - scenario: plant_spread
    seed: 71018
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 10.903263303816654
    best_fixed_cost: 38.87379311207009
  - scenario: plant_spread
    seed: 71019
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.40506782280288534
    best_fixed_cost: 0.4461242736781442
  - scenario: plant_spread
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.8282232705874314
    best_fixed_cost: 0.8282232705874314
  - scenario: plant_spread
    seed: 71021
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 7.23848226680818
    best_fixed_cost: 17.62918621733012
  - scenario: plant_spread
    seed: 71022
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 56.41141339306509
    best_fixed_cost: 62.9091587202608
  - scenario: plant_spread
    seed: 71023
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 24.04973432639739
    best_fixed_cost: 60.41826045633019
  - scenario: plant_spread
    seed: 71024
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 19.392863779167122
    best_fixed_cost: 28.846401285363953
  - scenario: plant_spread
    seed: 71025
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 12.659990440677344
    best_fixed_cost: 29.826720170899353
  - scenario: plant_spread
    seed: 71026
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 28.74150299999558
    best_fixed_cost: 129.75614542364588
  - scenario: plant_spread
    seed: 71027
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 17.357807514295292
    best_fixed_cost: 34.665885037197754
  - scenario: plant_spread
    seed: 71028
    m_c: 1.0
    b_c: 100000.0
    total_cost: 3.7747699435137134
    best_fixed_cost: 8.261468331194088
  - scenario: plant_spread
    seed: 71029
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 3.4524798806423997
    best_fixed_cost: 3.6752369864623637
  - scenario: plant_spread
    seed: 71030
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.811303244669149
    best_fixed_cost: 4.885971650564518
  - scenario: plant_spread
    seed: 71031
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 6.333124671253499
    best_fixed_cost: 11.703172616301007
  - scenario: noise_x2
    seed: 71000
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 17.396351809822534
    best_fixed_cost: 35.04664696706877
  - scenario: noise_x2
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 26.428057006434244
    best_fixed_cost: 158.16663399926605
  - scenario: noise_x2
    seed: 71002
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 0.09601016714837557
    best_fixed_cost: 0.09609720367373797
  - scenario: noise_x2
    seed: 71003
    m_c: 1000.0
    b_c: 17782794.100389227
    total_cost: 9.63366898666586
    best_fixed_cost: 41.02426013608709
  - scenario: noise_x2
    seed: 71004
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 25.38694276997475
    best_fixed_cost: 74.32121099505336
  - scenario: noise_x2
    seed: 71005
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.3597662539567777
    best_fixed_cost: 0.3888472418961695
  - scenario: noise_x2
    seed: 71006
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.3874600750782276
    best_fixed_cost: 1.3874901153672972
  - scenario: noise_x2
    seed: 71007
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 1.217026889264231
    best_fixed_cost: 1.280587767908045
  - scenario: noise_x2
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.09697054423875648
    best_fixed_cost: 0.09697054423875648
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.2554369248739238
    best_fixed_cost: 0.3427631039246204
  - scenario: noise_x2
    seed: 71010
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 20.64713680664359
    best_fixed_cost: 45.62204628361141
  - scenario: noise_x2
    seed: 71011
    m_c: 100.0
    b_c: 100000.0
    total_cost: 23.435741381849986
    best_fixed_cost: 56.99859748360531
  - scenario: noise_x2
    seed: 71012
    m_c: 316.22776601683796
    b_c: 10000000.0
    total_cost: 19.55581722005553
    best_fixed_cost: 42.636986274164364
  - scenario: noise_x2
    seed: 71013
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 19.980899022161957
    best_fixed_cost: 21.562333638898856
  - scenario: noise_x2
    seed: 71014
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.6751363603627419
    best_fixed_cost: 0.8717015800655711
  - scenario: noise_x2
    seed: 71015
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 36.87108376227772
    best_fixed_cost: 54.715504247567
  - scenario: noise_x2
    seed: 71016
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.45427110114336
    best_fixed_cost: 0.48126074063928637
  - scenario: noise_x2
    seed: 71017
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 5.041950610495677
    best_fixed_cost: 5.064674029699632
  - scenario: noise_x2
    seed: 71018
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 13.241812802099549
    best_fixed_cost: 50.44112583684941
  - scenario: noise_x2
    seed: 71019
    m_c: 1.0
    b_c: 56234132.51903491
    total_cost: 0.08478655871798257
    best_fixed_cost: 0.09429143374997959
  - scenario: noise_x2
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11779597818277168
    best_fixed_cost: 0.11779597818277168
  - scenario: noise_x2
    seed: 71021
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 6.06377524664206
    best_fixed_cost: 13.302789172532556
  - scenario: noise_x2
    seed: 71022
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 76.72619293607946
    best_fixed_cost: 79.71463564943511
  - scenario: noise_x2
    seed: 71023
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 15.454151669041128
    best_fixed_cost: 40.07950876912084
  - scenario: noise_x2
    seed: 71024
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 14.370026322644183
    best_fixed_cost: 21.294052342705232
  - scenario: noise_x2
    seed: 71025
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 7.928094323142299
    best_fixed_cost: 17.3289277877803
  - scenario: noise_x2
    seed: 71026
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 33.82789606005123
    best_fixed_cost: 167.23057359833714
  - scenario: noise_x2
    seed: 71027
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 19.248078723143895
    best_fixed_cost: 48.857951190654916
  - scenario: noise_x2
    seed: 71028
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 3.0660242448885735
    best_fixed_cost: 5.837179812792101
  - scenario: noise_x2
    seed: 71029
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.30793891738690626
    best_fixed_cost: 0.43590426897583867
  - scenario: noise_x2
    seed: 71030
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.1532155760469767
    best_fixed_cost: 2.1822656462209657
  - scenario: noise_x2
    seed: 71031
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.65563210115222
    best_fixed_cost: 0.6613290284666475
  - scenario: disturbances
    seed: 71000
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 21.797523018362437
    best_fixed_cost: 36.48324321337758
  - scenario: disturbances
    seed: 71001
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 27.042415255502164
    best_fixed_cost: 158.5805291844802
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.26180036274493923
    best_fixed_cost: 0.3467409808846746
  - scenario: disturbances
    seed: 71003
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 10.466933808342716
    best_fixed_cost: 41.917002321304054
  - scenario: disturbances
    seed: 71004
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 27.87306544442263
    best_fixed_cost: 73.87330974718077
  - scenario: disturbances
    seed: 71005
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 2.5615185831198333
    best_fixed_cost: 3.1489622485316566
  - scenario: disturbances
    seed: 71006
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 2.467065202197706
    best_fixed_cost: 2.941600003030347
  - scenario: disturbances
    seed: 71007
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 5.324178313198733
    best_fixed_cost: 6.1927240870903315
  - scenario: disturbances
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 1.090360520020061
    best_fixed_cost: 1.090360520020061
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.9143266457115997
    best_fixed_cost: 4.274025274039624
  - scenario: disturbances
    seed: 71010
    m_c: 10.0
    b_c: 100000.0
    total_cost: 20.929179189142083
    best_fixed_cost: 49.97682062218982
  - scenario: disturbances
    seed: 71011
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 23.781072952814537
    best_fixed_cost: 54.561041264008935
  - scenario: disturbances
    seed: 71012
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 20.795559812596807
    best_fixed_cost: 43.11398751611499
  - scenario: disturbances
    seed: 71013
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 19.937052228136853
    best_fixed_cost: 21.505538781242585
  - scenario: disturbances
    seed: 71014
    m_c: 10.0
    b_c: 17782.794100389227
    total_cost: 0.8620526973980629
    best_fixed_cost: 3.512033740610305
  - scenario: disturbances
    seed: 71015
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 37.17888982168502
    best_fixed_cost: 57.19872916524927
  - scenario: disturbances
    seed: 71016
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.1811429331621162
    best_fixed_cost: 1.6248749375984533
  - scenario: disturbances
    seed: 71017
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 5.042642192970383
    best_fixed_cost: 5.054191501437437
  - scenario: disturbances
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 24.18784949490755
    best_fixed_cost: 55.78002483240811
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.4851292212826201
    best_fixed_cost: 0.5486722648310318
  - scenario: disturbances
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.8413857217897476
    best_fixed_cost: 0.8413857217897476
  - scenario: disturbances
    seed: 71021
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 6.3441311036908425
    best_fixed_cost: 13.315473412695853
  - scenario: disturbances
    seed: 71022
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 80.66857656031519
    best_fixed_cost: 84.76377599159198
  - scenario: disturbances
    seed: 71023
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 15.51598709200518
    best_fixed_cost: 40.12615419100379
  - scenario: disturbances
    seed: 71024
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 14.5213996491638
    best_fixed_cost: 21.657919003406345
  - scenario: disturbances
    seed: 71025
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 8.351196111956659
    best_fixed_cost: 17.866894722108018
  - scenario: disturbances
    seed: 71026
    m_c: 1.0
    b_c: 100000.0
    total_cost: 33.91962195434122
    best_fixed_cost: 158.17857381809338
  - scenario: disturbances
    seed: 71027
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 19.33908187272942
    best_fixed_cost: 49.2990811107171
  - scenario: disturbances
    seed: 71028
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 3.0554443667326616
    best_fixed_cost: 4.853723798911801
  - scenario: disturbances
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.778046683971725
    best_fixed_cost: 1.7869284789391315
  - scenario: disturbances
    seed: 71030
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.2934424610004482
    best_fixed_cost: 2.3846979637136423
  - scenario: disturbances
    seed: 71031
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.6213638185010741
    best_fixed_cost: 1.8936253325508603
  open: true
- preference: 0.5
  oracle_const: 11.613231963801525
  best_fixed: 32.330433104827264
  ratio: 0.35920434242705984
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.9258766529598625
    best_fixed_cost: 1.4065120694909625
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.09807369514838532
    best_fixed_cost: 0.10540662257156128
  - scenario: load_ramps
    seed: 71002
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 7.323980311228114
    best_fixed_cost: 10.584418475475594
  - scenario: load_ramps
    seed: 71003
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.22701722295433185
    best_fixed_cost: 0.2546352562072104
  - scenario: load_ramps
    seed: 71004
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 18.21196123995084
    best_fixed_cost: 19.161834084015055
  - scenario: load_ramps
    seed: 71005
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 4.6482979872000145
    best_fixed_cost: 5.719467839037871
  - scenario: load_ramps
    seed: 71006
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.026495598026282676
    best_fixed_cost: 0.026924347266822378
  - scenario: load_ramps
    seed: 71007
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 29.17735359467286
    best_fixed_cost: 29.17735359467286
  - scenario: load_ramps
    seed: 71008
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.5036795094100129
    best_fixed_cost: 0.7935627547333709
  - scenario: load_ramps
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 61.04323566872734
    best_fixed_cost: 646.6448260992003
  - scenario: load_ramps
    seed: 71010
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 27.215363749168787
    best_fixed_cost: 31.066742354915284
  - scenario: load_ramps
    seed: 71011
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 16.984920971657306
    best_fixed_cost: 62.08754767399575
  - scenario: load_ramps
    seed: 71012
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 13.049426010938246
    best_fixed_cost: 35.865707703864665
  - scenario: load_ramps
    seed: 71013
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 16.83183624655785
    best_fixed_cost: 20.276057697876897
  - scenario: load_ramps
    seed: 71014
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 22.75656438213229
    best_fixed_cost: 23.462710914134952
  - scenario: load_ramps
    seed: 71015
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 16.312785348454046
    best_fixed_cost: 19.873810387448934
  - scenario: load_ramps
    seed: 71016
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 2.602926090215387
    best_fixed_cost: 2.603980998112935
  - scenario: load_ramps
    seed: 71017
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 4.756850402696512
    best_fixed_cost: 4.80405976764666
  - scenario: load_ramps
    seed: 71018
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 7.763319619421674
    best_fixed_cost: 8.97488662617346
  - scenario: load_ramps
    seed: 71019
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 30.43350839344107
    best_fixed_cost: 49.839210693305674
  - scenario: load_ramps
    seed: 71020
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.7521631128934843
    best_fixed_cost: 0.9975274784854427
  - scenario: load_ramps
    seed: 71021
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 2.319934999845551
    best_fixed_cost: 4.280947810144075
  - scenario: load_ramps
    seed: 71022
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.13320454820658523
    best_fixed_cost: 0.13320454820658523
  - scenario: load_ramps
    seed: 71023
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 34.68861232909072
    best_fixed_cost: 43.16881918023233
  - scenario: load_ramps
    seed: 71024
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.7384819954679536
    best_fixed_cost: 4.50974690523071
  - scenario: load_ramps
    seed: 71025
    m_c: 100.0
    b_c: 100000.0
    total_cost: 6.748212704998218
    best_fixed_cost: 11.952052831608698
  - scenario: load_ramps
    seed: 71026
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 27.260784646639276
    best_fixed_cost: 41.89694671057242
  - scenario: load_ramps
    seed: 71027
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 11.499560843246327
    best_fixed_cost: 17.272803121334903
  - scenario: load_ramps
    seed: 71028
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 20.519720991582698
    best_fixed_cost: 24.150622303058952
  - scenario: load_ramps
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.0642775478563788
    best_fixed_cost: 1.064402333210176
  - scenario: load_ramps
    seed: 71030
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 56.343180994721884
    best_fixed_cost: 179.27203468142682
  - scenario: load_ramps
    seed: 71031
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 38.25083019324061
    best_fixed_cost: 47.51907159322
  - scenario: chirps
    seed: 71000
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.3017363190760554
    best_fixed_cost: 2.8740825915640054
  - scenario: chirps
    seed: 71001
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.12679215742976754
    best_fixed_cost: 0.2731676597813673
  - scenario: chirps
    seed: 71002
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 6.9075457582691255
    best_fixed_cost: 7.3611392345106115
  - scenario: chirps
    seed: 71003
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 16.20965231845125
    best_fixed_cost: 35.08827605326754
  - scenario: chirps
    seed: 71004
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 8.58518480550032
    best_fixed_cost: 9.078477230009181
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.19811945142947318
    best_fixed_cost: 0.833817536054295
  - scenario: chirps
    seed: 71006
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.5151071166178558
    best_fixed_cost: 0.6162802568279143
  - scenario: chirps
    seed: 71007
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 4.52316701432016
    best_fixed_cost: 4.907857545222424
  - scenario: chirps
    seed: 71008
    m_c: 10.0
    b_c: 100000.0
    total_cost: 11.759764087447717
    best_fixed_cost: 27.364260453773937
  - scenario: chirps
    seed: 71009
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 4.4850410341732365
    best_fixed_cost: 5.246285453998331
  - scenario: chirps
    seed: 71010
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 1.8148674846713873
    best_fixed_cost: 2.351204035675892
  - scenario: chirps
    seed: 71011
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 29.993044410091983
    best_fixed_cost: 43.28558511585832
  - scenario: chirps
    seed: 71012
    m_c: 100.0
    b_c: 100000.0
    total_cost: 6.636286447097886
    best_fixed_cost: 18.693995417317623
  - scenario: chirps
    seed: 71013
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.40255718770422144
    best_fixed_cost: 0.7601666751139745
  - scenario: chirps
    seed: 71014
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 19.357874821071963
    best_fixed_cost: 20.242444455149865
  - scenario: chirps
    seed: 71015
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 52.81681482672589
    best_fixed_cost: 208.49514493141896
  - scenario: chirps
    seed: 71016
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 4.419938534905785
    best_fixed_cost: 4.420501635435034
  - scenario: chirps
    seed: 71017
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 9.191015426529841
    best_fixed_cost: 9.986892087308203
  - scenario: chirps
    seed: 71018
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 5.9977695117827725
    best_fixed_cost: 12.378495933634472
  - scenario: chirps
    seed: 71019
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 12.92200660660735
    best_fixed_cost: 13.749087780898174
  - scenario: chirps
    seed: 71020
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.8613660831017196
    best_fixed_cost: 2.9095309067827024
  - scenario: chirps
    seed: 71021
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 3.8563601498398694
    best_fixed_cost: 4.273959755203611
  - scenario: chirps
    seed: 71022
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.011205684553320739
    best_fixed_cost: 0.011295213206984685
  - scenario: chirps
    seed: 71023
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.1228422719471016
    best_fixed_cost: 2.183920499794467
  - scenario: chirps
    seed: 71024
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 2.41648845768934
    best_fixed_cost: 2.4618742970336243
  - scenario: chirps
    seed: 71025
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 13.499326346178051
    best_fixed_cost: 14.448026631938506
  - scenario: chirps
    seed: 71026
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 27.2461179167366
    best_fixed_cost: 129.96967010922293
  - scenario: chirps
    seed: 71027
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 13.709848632762455
    best_fixed_cost: 13.972822928670874
  - scenario: chirps
    seed: 71028
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.0990254447986933
    best_fixed_cost: 0.2521987495252505
  - scenario: chirps
    seed: 71029
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.480331448482537
    best_fixed_cost: 1.5222942591314048
  - scenario: chirps
    seed: 71030
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 37.78876458719144
    best_fixed_cost: 67.57843310473109
  - scenario: chirps
    seed: 71031
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 57.69764115566592
    best_fixed_cost: 95.46838269203552
  - scenario: step_sequences
    seed: 71000
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 32.67185354306011
    best_fixed_cost: 34.79606181084039
  - scenario: step_sequences
    seed: 71001
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 18.79058748976573
    best_fixed_cost: 47.65296783870038
  - scenario: step_sequences
    seed: 71002
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 27.34257715036256
    best_fixed_cost: 302.6806543454952
  - scenario: step_sequences
    seed: 71003
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 46.70656750379294
    best_fixed_cost: 205.80612421198555
  - scenario: step_sequences
    seed: 71004
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 14.879913913534992
    best_fixed_cost: 15.971340061993835
  - scenario: step_sequences
    seed: 71005
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 28.119109976895857
    best_fixed_cost: 29.256538474743195
  - scenario: step_sequences
    seed: 71006
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 12.262445138161066
    best_fixed_cost: 13.86607097585179
  - scenario: step_sequences
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 11.333296962041745
    best_fixed_cost: 33.83488787233482
  - scenario: step_sequences
    seed: 71008
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 29.176969572953553
    best_fixed_cost: 33.39667668958124
  - scenario: step_sequences
    seed: 71009
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 37.400189452269025
    best_fixed_cost: 41.08949128713814
  - scenario: step_sequences
    seed: 71010
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 14.260917750377736
    best_fixed_cost: 14.263508854273425
  - scenario: step_sequences
    seed: 71011
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 34.32225190168404
    best_fixed_cost: 43.28818040446714
  - scenario: step_sequences
    seed: 71012
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 46.86622807776916
    best_fixed_cost: 60.073904681010696
  - scenario: step_sequences
    seed: 71013
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 8.065223157776401
    best_fixed_cost: 9.915162218378017
  - scenario: step_sequences
    seed: 71014
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 21.569709939761445
    best_fixed_cost: 22.613390607403176
  - scenario: step_sequences
    seed: 71015
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 7.052673021212392
    best_fixed_cost: 7.105609730496547
  - scenario: step_sequences
    seed: 71016
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 7.22962385280584
    best_fixed_cost: 8.035176417485163
  - scenario: step_sequences
    seed: 71017
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 7.921007093563413
    best_fixed_cost: 8.451336796681742
  - scenario: step_sequences
    seed: 71018
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 20.615136743517276
    best_fixed_cost: 23.956843040495684
  - scenario: step_sequences
    seed: 71019
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 6.675863641756594
    best_fixed_cost: 9.28097340364041
  - scenario: step_sequences
    seed: 71020
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 6.424968285744724
    best_fixed_cost: 6.832553003561129
  - scenario: step_sequences
    seed: 71021
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 4.472523305865065
    best_fixed_cost: 4.667285271991376
  - scenario: step_sequences
    seed: 71022
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 9.145941251062144
    best_fixed_cost: 28.916501852292654
  - scenario: step_sequences
    seed: 71023
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 13.979637480653455
    best_fixed_cost: 21.037231077399873
  - scenario: step_sequences
    seed: 71024
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 27.50123135663384
    best_fixed_cost: 55.19184597152445
  - scenario: step_sequences
    seed: 71025
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 5.898044415239816
    best_fixed_cost: 6.686495013212117
  - scenario: step_sequences
    seed: 71026
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 29.322847953489266
    best_fixed_cost: 29.322847953489266
  - scenario: step_sequences
    seed: 71027
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 5.494988029749287
    best_fixed_cost: 11.576930368463234
  - scenario: step_sequences
    seed: 71028
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 8.841326153356729
    best_fixed_cost: 20.72575819652457
  - scenario: step_sequences
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 62.54483079859179
    best_fixed_cost: 1910.984509933282
  - scenario: step_sequences
    seed: 71030
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 48.754167726181564
    best_fixed_cost: 450.0786962815391
  - scenario: step_sequences
    seed: 71031
    m_c: 10.0
    b_c: 100000.0
    total_cost: 11.91599857486898
    best_fixed_cost: 27.059905318856906
  - scenario: velocity_shapes
    seed: 71000
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 5.1266796312345155
    best_fixed_cost: 14.175433902205114
  - scenario: velocity_shapes
    seed: 71001
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 29.085720804497463
    best_fixed_cost: 31.865417796384442
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.02348492533423276
    best_fixed_cost: 0.029697800802922652
  - scenario: velocity_shapes
    seed: 71003
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 18.496373017407116
    best_fixed_cost: 30.19246784551568
  - scenario: velocity_shapes
    seed: 71004
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.0050832919144925
    best_fixed_cost: 2.4598184843774735
  - scenario: velocity_shapes
    seed: 71005
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 1.2009230590695736
    best_fixed_cost: 1.5129802456921877
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.187436813917031
    best_fixed_cost: 1.3100975080631954
  - scenario: velocity_shapes
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 47.081659386633746
    best_fixed_cost: 181.6275360440485
  - scenario: velocity_shapes
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.025531721157850466
    best_fixed_cost: 0.025531721157850466
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.06644511996220015
    best_fixed_cost: 0.3022402305054462
  - scenario: velocity_shapes
    seed: 71010
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 3.475187328645216
    best_fixed_cost: 3.728169405649383
  - scenario: velocity_shapes
    seed: 71011
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 10.939866508122
    best_fixed_cost: 23.67029084887911
  - scenario: velocity_shapes
    seed: 71012
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 97.35091562390241
    best_fixed_cost: 109.3969834333634
  - scenario: velocity_shapes
    seed: 71013
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 41.377150304908184
    best_fixed_cost: 71.2074144905232
  - scenario: velocity_shapes
    seed: 71014
    m_c: 3162.2776601683795
    b_c: 56234132.51903491
    total_cost: 0.19738767152091374
    best_fixed_cost: 0.5955551639438429
  - scenario: velocity_shapes
    seed: 71015
    m_c: 10.0
    b_c: 100000.0
    total_cost: 5.560672150508735
    best_fixed_cost: 11.742184796793872
  - scenario: velocity_shapes
    seed: 71016
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.9761521633972969
    best_fixed_cost: 1.5801906922075957
  - scenario: velocity_shapes
    seed: 71017
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0178976997643742
    best_fixed_cost: 0.0178976997643742
  - scenario: velocity_shapes
    seed: 71018
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 7.537160056471832
    best_fixed_cost: 9.077596338512041
  - scenario: velocity_shapes
    seed: 71019
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.014885558857803818
    best_fixed_cost: 0.015023115387676202
  - scenario: velocity_shapes
    seed: 71020
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 35.67720201358449
    best_fixed_cost: 53.895298892583575
  - scenario: velocity_shapes
    seed: 71021
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 10.426640288338689
    best_fixed_cost: 12.946879057186392
  - scenario: velocity_shapes
    seed: 71022
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 0.7119736288017844
    best_fixed_cost: 0.8590220890466214
  - scenario: velocity_shapes
    seed: 71023
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.019901757467584776
    best_fixed_cost: 0.019901757467584776
  - scenario: velocity_shapes
    seed: 71024
    m_c: 10.0
    b_c: 100000.0
    total_cost: 7.926893351172124
    best_fixed_cost: 24.998478494849525
  - scenario: velocity_shapes
    seed: 71025
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 4.516581973546833
    best_fixed_cost: 10.55565451184725
  - scenario: velocity_shapes
    seed: 71026
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 22.87622091921275
    best_fixed_cost: 85.80647392158166
  - scenario: velocity_shapes
    seed: 71027
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 35.149507984926515
    best_fixed_cost: 49.616286770472456
  - scenario: velocity_shapes
    seed: 71028
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.0722962608366542
    best_fixed_cost: 0.14795866103830954
  - scenario: velocity_shapes
    seed: 71029
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.13946309801795834
    best_fixed_cost: 0.4180116717850297
  - scenario: velocity_shapes
    seed: 71030
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.18657622036570434
    best_fixed_cost: 0.26712306668368097
  - scenario: velocity_shapes
    seed: 71031
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.21499188522347285
    best_fixed_cost: 0.21499529020745844
  - scenario: fast
    seed: 71000
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 11.505901764077182
    best_fixed_cost: 12.13275046256573
  - scenario: fast
    seed: 71001
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 31.880300441286188
    best_fixed_cost: 45.70423846806773
  - scenario: fast
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 3.8475947629777565
    best_fixed_cost: 12.074360652324705
  - scenario: fast
    seed: 71003
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.1209179404686869
    best_fixed_cost: 2.4782853264790434
  - scenario: fast
    seed: 71004
    m_c: 100.0
    b_c: 10000.0
    total_cost: 7.320966618225538
    best_fixed_cost: 50.632142525869156
  - scenario: fast
    seed: 71005
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 5.793598853618164
    best_fixed_cost: 29.693841001315246
  - scenario: fast
    seed: 71006
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 0.011426195071739219
    best_fixed_cost: 0.011426758451180088
  - scenario: fast
    seed: 71007
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.11600049843032212
    best_fixed_cost: 0.14068429265741167
  - scenario: fast
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005337826316588333
    best_fixed_cost: 0.005337826316588333
  - scenario: fast
    seed: 71009
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.007772346052937405
    best_fixed_cost: 0.008638837998305837
  - scenario: fast
    seed: 71010
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 8.839221456605102
    best_fixed_cost: 45.11101739957907
  - scenario: fast
    seed: 71011
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 7.483345579071205
    best_fixed_cost: 18.190533874695745
  - scenario: fast
    seed: 71012
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 15.217167024581766
    best_fixed_cost: 15.217167024581766
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.9664702247380469
    best_fixed_cost: 2.15163443313074
  - scenario: fast
    seed: 71014
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.19591410589317126
    best_fixed_cost: 0.2966191262878628
  - scenario: fast
    seed: 71015
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 15.930517275296486
    best_fixed_cost: 84.62450678893848
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.3757442633177052
    best_fixed_cost: 0.6333639266213038
  - scenario: fast
    seed: 71017
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.2586323550557688
    best_fixed_cost: 1.3500115277386302
  - scenario: fast
    seed: 71018
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.01148043685918966
    best_fixed_cost: 0.012449540919440213
  - scenario: fast
    seed: 71019
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.004795629073035434
    best_fixed_cost: 0.004795629073035434
  - scenario: fast
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.023243424934336204
    best_fixed_cost: 0.023243424934336204
  - scenario: fast
    seed: 71021
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.010183593723132581
    best_fixed_cost: 0.010184985411811284
  - scenario: fast
    seed: 71022
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 1.1247351200444369
    best_fixed_cost: 1.1706516923912011
  - scenario: fast
    seed: 71023
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 7.95670240507762
    best_fixed_cost: 8.293032101185513
  - scenario: fast
    seed: 71024
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.322898517662347
    best_fixed_cost: 2.431540464909908
  - scenario: fast
    seed: 71025
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 3.8298017452054136
    best_fixed_cost: 3.8298017452054136
  - scenario: fast
    seed: 71026
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 7.164769389638181
    best_fixed_cost: 7.164769389638181
  - scenario: fast
    seed: 71027
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.5852264826196985
    best_fixed_cost: 9.637177207730614
  - scenario: fast
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00705582994534612
    best_fixed_cost: 0.00705582994534612
  - scenario: fast
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.010065701285550267
    best_fixed_cost: 0.010065701285550267
  - scenario: fast
    seed: 71030
    m_c: 1.0
    b_c: 100000.0
    total_cost: 5.30887689073848
    best_fixed_cost: 8.930687783861027
  - scenario: fast
    seed: 71031
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.37495709658038356
    best_fixed_cost: 0.9397144018274413
  - scenario: slow_heavy
    seed: 71000
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.9549935184913148
    best_fixed_cost: 1.0041735415742394
  - scenario: slow_heavy
    seed: 71001
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 3.138426894024331
    best_fixed_cost: 3.3275726958205745
  - scenario: slow_heavy
    seed: 71002
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.7203225165918645
    best_fixed_cost: 0.8027047534728863
  - scenario: slow_heavy
    seed: 71003
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.5432818755816593
    best_fixed_cost: 2.087782251738985
  - scenario: slow_heavy
    seed: 71004
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 2.9559086468813147
    best_fixed_cost: 2.955908646882685
  - scenario: slow_heavy
    seed: 71005
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.159066062052688
    best_fixed_cost: 1.1590796615754053
  - scenario: slow_heavy
    seed: 71006
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 3.334781894436757
    best_fixed_cost: 4.242999464339254
  - scenario: slow_heavy
    seed: 71007
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.12377009860365892
    best_fixed_cost: 0.12377009860365892
  - scenario: slow_heavy
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.16023407545274604
    best_fixed_cost: 0.16023407545274604
  - scenario: slow_heavy
    seed: 71009
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.36496189632832077
    best_fixed_cost: 0.53410804219182
  - scenario: slow_heavy
    seed: 71010
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 2.6392776897451005
    best_fixed_cost: 2.639277689763654
  - scenario: slow_heavy
    seed: 71011
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 2.9037694455720113
    best_fixed_cost: 3.28682014301125
  - scenario: slow_heavy
    seed: 71012
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 2.2478552197765285
    best_fixed_cost: 3.1812564929194145
  - scenario: slow_heavy
    seed: 71013
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.21487017199696715
    best_fixed_cost: 0.2172208025690577
  - scenario: slow_heavy
    seed: 71014
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.0617588590050713
    best_fixed_cost: 12.76689199033058
  - scenario: slow_heavy
    seed: 71015
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 2.190246162453465
    best_fixed_cost: 2.317986630920101
  - scenario: slow_heavy
    seed: 71016
    m_c: 316.22776601683796
    b_c: 316.22776601683796
    total_cost: 0.33688992780610294
    best_fixed_cost: 0.3442846389672585
  - scenario: slow_heavy
    seed: 71017
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.21501739167872516
    best_fixed_cost: 0.22107251017881535
  - scenario: slow_heavy
    seed: 71018
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 5.992418204099892
    best_fixed_cost: 7.803367153332699
  - scenario: slow_heavy
    seed: 71019
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.2019426631092139
    best_fixed_cost: 0.6680008968674345
  - scenario: slow_heavy
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.219896466431537
    best_fixed_cost: 0.219896466431537
  - scenario: slow_heavy
    seed: 71021
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 2.2953306077091273
    best_fixed_cost: 4.855918724152941
  - scenario: slow_heavy
    seed: 71022
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 0.37976356935333755
    best_fixed_cost: 0.6137838854773641
  - scenario: slow_heavy
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.5968053595975569
    best_fixed_cost: 0.6973847758842253
  - scenario: slow_heavy
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.2546486855994271
    best_fixed_cost: 0.33971213983978216
  - scenario: slow_heavy
    seed: 71025
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.40775376584268885
    best_fixed_cost: 0.4954438008576603
  - scenario: slow_heavy
    seed: 71026
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 2.7921466033588036
    best_fixed_cost: 11.500843888589415
  - scenario: slow_heavy
    seed: 71027
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 2.56264301792446
    best_fixed_cost: 3.078104129999829
  - scenario: slow_heavy
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.1350227934413381
    best_fixed_cost: 0.1350227934413381
  - scenario: slow_heavy
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.22063369042367112
    best_fixed_cost: 0.22063369042367112
  - scenario: slow_heavy
    seed: 71030
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.4450854382980083
    best_fixed_cost: 3.444373331182175
  - scenario: slow_heavy
    seed: 71031
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.15753679745522012
    best_fixed_cost: 0.15955675551273546
  - scenario: slow_light
    seed: 71000
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.43718538417227876
    best_fixed_cost: 1.2129355790381082
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.14807488605325542
    best_fixed_cost: 0.6905673297460798
  - scenario: slow_light
    seed: 71002
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 0.2218553973237782
    best_fixed_cost: 0.3301477273202421
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.22712600213182296
    best_fixed_cost: 0.23907674173879995
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2853461039076884
    best_fixed_cost: 1.0840909305453381
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.24838983121796576
    best_fixed_cost: 0.2671402084965836
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.20576926308466953
    best_fixed_cost: 0.3766787607101402
  - scenario: slow_light
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.14214981764227158
    best_fixed_cost: 0.43893315190000837
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.1856943821147365
    best_fixed_cost: 0.7591605571102166
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.2895627112692689
    best_fixed_cost: 2.0003927816592975
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.45095780969892724
    best_fixed_cost: 0.45625421943287114
  - scenario: slow_light
    seed: 71011
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.8423706312852964
    best_fixed_cost: 2.1222118620479296
  - scenario: slow_light
    seed: 71012
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.17577186119598032
    best_fixed_cost: 0.5188968407940877
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.16190397039445645
    best_fixed_cost: 0.2628894407789222
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.47325842534875745
    best_fixed_cost: 1.1935194612428062
  - scenario: slow_light
    seed: 71015
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.21349071640867462
    best_fixed_cost: 0.28109615403143223
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.4452429289598746
    best_fixed_cost: 1.0639025869046974
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.24570539975691832
    best_fixed_cost: 0.49033391285817246
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.2251164878244643
    best_fixed_cost: 0.3811652168807077
  - scenario: slow_light
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.16943703016993314
    best_fixed_cost: 0.19361488459068443
  - scenario: slow_light
    seed: 71020
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.25834575255105685
    best_fixed_cost: 0.3884199059265145
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.19524118847761127
    best_fixed_cost: 0.3455238200249328
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.1447071719265964
    best_fixed_cost: 0.5344901642993657
  - scenario: slow_light
    seed: 71023
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.20187011771809493
    best_fixed_cost: 0.8458890710411379
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.1294439300294872
    best_fixed_cost: 1.4315752957989325
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.1781113505675615
    best_fixed_cost: 0.18243835124689511
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.34675122888573495
    best_fixed_cost: 1.1808356198245906
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.23750289474753172
    best_fixed_cost: 1.7213698923014908
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.16140540704043227
    best_fixed_cost: 1.527599935796477
  - scenario: slow_light
    seed: 71029
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.2855749784358109
    best_fixed_cost: 0.9012063826580278
  - scenario: slow_light
    seed: 71030
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.7210415739018476
    best_fixed_cost: 2.1700809887536217
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.20110737674335452
    best_fixed_cost: 0.5574864065780889
  - scenario: plant_spread
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 38.16337977274202
    best_fixed_cost: 68.57540858786868
  - scenario: plant_spread
    seed: 71001
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 54.27804864948924
    best_fixed_cost: 233.4623725019173
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.15285921969167118
    best_fixed_cost: 1.2511833653121809
  - scenario: plant_spread
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 16.32473600932032
    best_fixed_cost: 36.93678391568352
  - scenario: plant_spread
    seed: 71004
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 46.206503971581895
    best_fixed_cost: 79.28853461791218
  - scenario: plant_spread
    seed: 71005
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 2.051242044319129
    best_fixed_cost: 2.522239704002135
  - scenario: plant_spread
    seed: 71006
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.9648595079869192
    best_fixed_cost: 1.308334906816914
  - scenario: plant_spread
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 562341.3251903491
    total_cost: 5.961160130137722
    best_fixed_cost: 6.0126610545603505
  - scenario: plant_spread
    seed: 71008
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 8.009323659469272
    best_fixed_cost: 8.135133408337762
  - scenario: plant_spread
    seed: 71009
    m_c: 31622.776601683792
    b_c: 5623.413251903491
    total_cost: 0.5110383504198427
    best_fixed_cost: 0.5889065570625006
  - scenario: plant_spread
    seed: 71010
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 19.579674851734296
    best_fixed_cost: 66.50871539286995
  - scenario: plant_spread
    seed: 71011
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 16.442705202116105
    best_fixed_cost: 48.172316820266026
  - scenario: plant_spread
    seed: 71012
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 36.25350932861864
    best_fixed_cost: 53.67642840083994
  - scenario: plant_spread
    seed: 71013
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 24.925864215694826
    best_fixed_cost: 25.260597499698036
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.30952490343411215
    best_fixed_cost: 1.3595511839043544
  - scenario: plant_spread
    seed: 71015
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 31.835996146070677
    best_fixed_cost: 66.46304970036519
  - scenario: plant_spread
    seed: 71016
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.743969833264176
    best_fixed_cost: 1.7624139019992608
  - scenario: plant_spread
    seed: 71017
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 7.989577188313421
    best_fixed_cost: 8.361468130774798
  - scenario: plant_spread
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 19.928925393049166
    best_fixed_cost: 52.87166568281496
  - scenario: plant_spread
    seed: 71019
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.3569783830422646
    best_fixed_cost: 0.4710944260468118
  - scenario: plant_spread
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.5521488470582876
    best_fixed_cost: 0.5521488470582876
  - scenario: plant_spread
    seed: 71021
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 12.87306825688879
    best_fixed_cost: 20.81122486104991
  - scenario: plant_spread
    seed: 71022
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 60.50217419167349
    best_fixed_cost: 60.50217419167349
  - scenario: plant_spread
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 40.7595986261224
    best_fixed_cost: 76.04804874450952
  - scenario: plant_spread
    seed: 71024
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 26.335742196235053
    best_fixed_cost: 28.94745009917255
  - scenario: plant_spread
    seed: 71025
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 20.6306799717251
    best_fixed_cost: 33.992956020416166
  - scenario: plant_spread
    seed: 71026
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 20.27245257485736
    best_fixed_cost: 122.30365166806939
  - scenario: plant_spread
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 27.074845282059922
    best_fixed_cost: 37.91860921371592
  - scenario: plant_spread
    seed: 71028
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 2.8669032279431725
    best_fixed_cost: 9.1325228192518
  - scenario: plant_spread
    seed: 71029
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 3.0150002512470735
    best_fixed_cost: 3.24361790604637
  - scenario: plant_spread
    seed: 71030
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 2.330816112086502
    best_fixed_cost: 6.034867137785685
  - scenario: plant_spread
    seed: 71031
    m_c: 10.0
    b_c: 100000.0
    total_cost: 4.92771414438711
    best_fixed_cost: 8.254426749679222
  - scenario: noise_x2
    seed: 71000
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 32.097421393406876
    best_fixed_cost: 50.927058841451604
  - scenario: noise_x2
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 51.11382822980203
    best_fixed_cost: 247.36026294350123
  - scenario: noise_x2
    seed: 71002
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 0.06400677809891704
    best_fixed_cost: 0.06404735629341932
  - scenario: noise_x2
    seed: 71003
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 18.36872173860025
    best_fixed_cost: 51.60060307703518
  - scenario: noise_x2
    seed: 71004
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 48.63970581659138
    best_fixed_cost: 100.7844552190061
  - scenario: noise_x2
    seed: 71005
    m_c: 3162.2776601683795
    b_c: 3162277.6601683795
    total_cost: 0.2959237313782781
    best_fixed_cost: 0.34686423901168845
  - scenario: noise_x2
    seed: 71006
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.690396648742057
    best_fixed_cost: 1.886897260590426
  - scenario: noise_x2
    seed: 71007
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.0488603183577971
    best_fixed_cost: 1.0488685188218516
  - scenario: noise_x2
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06464702949250432
    best_fixed_cost: 0.06464702949250432
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.17047706163853318
    best_fixed_cost: 0.3156333192087653
  - scenario: noise_x2
    seed: 71010
    m_c: 100.0
    b_c: 100000.0
    total_cost: 15.853811426675069
    best_fixed_cost: 45.951925494297726
  - scenario: noise_x2
    seed: 71011
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 17.10093923548356
    best_fixed_cost: 52.377639730171325
  - scenario: noise_x2
    seed: 71012
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 35.50644101405427
    best_fixed_cost: 53.76550527963247
  - scenario: noise_x2
    seed: 71013
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 24.818872787278668
    best_fixed_cost: 24.818872787278668
  - scenario: noise_x2
    seed: 71014
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.45293303495852427
    best_fixed_cost: 0.7812696977965059
  - scenario: noise_x2
    seed: 71015
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 29.193705316868073
    best_fixed_cost: 50.13261821396156
  - scenario: noise_x2
    seed: 71016
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.4800927166760962
    best_fixed_cost: 0.49411800923822313
  - scenario: noise_x2
    seed: 71017
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 6.150610726591225
    best_fixed_cost: 6.189279912391715
  - scenario: noise_x2
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 25.159015340029736
    best_fixed_cost: 70.39550470500967
  - scenario: noise_x2
    seed: 71019
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 0.06733278999215936
    best_fixed_cost: 0.07458316272639487
  - scenario: noise_x2
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.07853065212184779
    best_fixed_cost: 0.07853065212184779
  - scenario: noise_x2
    seed: 71021
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 10.306373162264618
    best_fixed_cost: 14.719606126666843
  - scenario: noise_x2
    seed: 71022
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 74.44488595225975
    best_fixed_cost: 74.44488595225975
  - scenario: noise_x2
    seed: 71023
    m_c: 1000.0
    b_c: 3162277.6601683795
    total_cost: 28.0890186081136
    best_fixed_cost: 48.561015264086976
  - scenario: noise_x2
    seed: 71024
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 20.444456105726097
    best_fixed_cost: 22.12702302243391
  - scenario: noise_x2
    seed: 71025
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 13.392363891154272
    best_fixed_cost: 19.016739933258975
  - scenario: noise_x2
    seed: 71026
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 23.520148337817535
    best_fixed_cost: 151.33466184655865
  - scenario: noise_x2
    seed: 71027
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 34.21706389156191
    best_fixed_cost: 56.377111539935456
  - scenario: noise_x2
    seed: 71028
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 2.662943113143047
    best_fixed_cost: 7.543770023148215
  - scenario: noise_x2
    seed: 71029
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.3501305126563704
    best_fixed_cost: 0.5190560326003517
  - scenario: noise_x2
    seed: 71030
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.40183719179466
    best_fixed_cost: 2.9558291433120436
  - scenario: noise_x2
    seed: 71031
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.7998940522397961
    best_fixed_cost: 0.8183023295690919
  - scenario: disturbances
    seed: 71000
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 34.692445124778345
    best_fixed_cost: 51.201624663455384
  - scenario: disturbances
    seed: 71001
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 51.49371352812027
    best_fixed_cost: 247.5716097615233
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.1771932373461252
    best_fixed_cost: 0.23964815874517967
  - scenario: disturbances
    seed: 71003
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 18.924861551871853
    best_fixed_cost: 52.263499894259255
  - scenario: disturbances
    seed: 71004
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 50.50777727517001
    best_fixed_cost: 98.96376301677911
  - scenario: disturbances
    seed: 71005
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 1.8539217379569466
    best_fixed_cost: 2.095932861832919
  - scenario: disturbances
    seed: 71006
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.1782219839919588
    best_fixed_cost: 3.086853456225188
  - scenario: disturbances
    seed: 71007
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 3.5545382130018477
    best_fixed_cost: 4.214615761233041
  - scenario: disturbances
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.7269070133467074
    best_fixed_cost: 0.7269070133467074
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.009531715903392
    best_fixed_cost: 2.6626198320532732
  - scenario: disturbances
    seed: 71010
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 15.874687891078729
    best_fixed_cost: 53.706848125553954
  - scenario: disturbances
    seed: 71011
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 17.06454880010783
    best_fixed_cost: 48.60863628239263
  - scenario: disturbances
    seed: 71012
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 36.37363154706567
    best_fixed_cost: 53.71567432310377
  - scenario: disturbances
    seed: 71013
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 24.781703432302997
    best_fixed_cost: 24.781703432302997
  - scenario: disturbances
    seed: 71014
    m_c: 10.0
    b_c: 17782.794100389227
    total_cost: 0.5813692082407904
    best_fixed_cost: 2.24393200801752
  - scenario: disturbances
    seed: 71015
    m_c: 100.0
    b_c: 100000.0
    total_cost: 29.288150539242427
    best_fixed_cost: 54.39053574062604
  - scenario: disturbances
    seed: 71016
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.8946084453348107
    best_fixed_cost: 1.2166249286912594
  - scenario: disturbances
    seed: 71017
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 6.127466001642609
    best_fixed_cost: 6.190375386676209
  - scenario: disturbances
    seed: 71018
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 32.4970720933101
    best_fixed_cost: 72.55603875476984
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.3242437527970425
    best_fixed_cost: 0.3788323487872446
  - scenario: disturbances
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.5609238145264984
    best_fixed_cost: 0.5609238145264984
  - scenario: disturbances
    seed: 71021
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 10.467861458302416
    best_fixed_cost: 14.684216937627722
  - scenario: disturbances
    seed: 71022
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 76.40507684381555
    best_fixed_cost: 76.40565089182569
  - scenario: disturbances
    seed: 71023
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 28.141237284996027
    best_fixed_cost: 48.591409041022466
  - scenario: disturbances
    seed: 71024
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 20.38698440313766
    best_fixed_cost: 22.220121822691905
  - scenario: disturbances
    seed: 71025
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 13.676404920098783
    best_fixed_cost: 19.397329480029228
  - scenario: disturbances
    seed: 71026
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 23.617140186690175
    best_fixed_cost: 136.80730046450196
  - scenario: disturbances
    seed: 71027
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 34.242330497294176
    best_fixed_cost: 56.70209045998015
  - scenario: disturbances
    seed: 71028
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 2.6473009922083226
    best_fixed_cost: 5.372280873160854
  - scenario: disturbances
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.410216164449196
    best_fixed_cost: 1.427785748805749
  - scenario: disturbances
    seed: 71030
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 2.493085571560761
    best_fixed_cost: 3.210897833767322
  - scenario: disturbances
    seed: 71031
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 1.2989157890459513
    best_fixed_cost: 1.556246449103309
  open: true
- preference: 0.75
  oracle_const: 10.715182962391449
  best_fixed: 26.249314099867824
  ratio: 0.4082081124719904
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.9725630247787891
    best_fixed_cost: 1.8944362440450482
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.04926688609155506
    best_fixed_cost: 0.07628814905912519
  - scenario: load_ramps
    seed: 71002
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 6.49319869149422
    best_fixed_cost: 7.706363517626902
  - scenario: load_ramps
    seed: 71003
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.15929356531599043
    best_fixed_cost: 0.18184764714665108
  - scenario: load_ramps
    seed: 71004
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 15.920524664616504
    best_fixed_cost: 16.388173683133648
  - scenario: load_ramps
    seed: 71005
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.935148482634866
    best_fixed_cost: 3.013298932755979
  - scenario: load_ramps
    seed: 71006
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.025248298965040397
    best_fixed_cost: 0.026822381863320647
  - scenario: load_ramps
    seed: 71007
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 21.862293364331723
    best_fixed_cost: 22.756304211176243
  - scenario: load_ramps
    seed: 71008
    m_c: 10000.0
    b_c: 1778.2794100389228
    total_cost: 0.33647878401281095
    best_fixed_cost: 0.5871873420531228
  - scenario: load_ramps
    seed: 71009
    m_c: 1.0
    b_c: 17782794.100389227
    total_cost: 90.4615678108756
    best_fixed_cost: 516.2484266405141
  - scenario: load_ramps
    seed: 71010
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 28.017198640721627
    best_fixed_cost: 30.917165237991924
  - scenario: load_ramps
    seed: 71011
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 8.737908706655892
    best_fixed_cost: 18.405269751451286
  - scenario: load_ramps
    seed: 71012
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 6.842844200513259
    best_fixed_cost: 10.725265132437109
  - scenario: load_ramps
    seed: 71013
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 10.374702550340709
    best_fixed_cost: 11.143982464860688
  - scenario: load_ramps
    seed: 71014
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 16.458228177958382
    best_fixed_cost: 17.514155212188292
  - scenario: load_ramps
    seed: 71015
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 10.0327069945185
    best_fixed_cost: 10.205245365738389
  - scenario: load_ramps
    seed: 71016
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 2.1642821581670866
    best_fixed_cost: 2.411497398696726
  - scenario: load_ramps
    seed: 71017
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 4.285299400809317
    best_fixed_cost: 4.296092997479376
  - scenario: load_ramps
    seed: 71018
    m_c: 1.0
    b_c: 100000.0
    total_cost: 4.7689139972607215
    best_fixed_cost: 5.387779567704433
  - scenario: load_ramps
    seed: 71019
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 36.70368496287225
    best_fixed_cost: 50.03059329201373
  - scenario: load_ramps
    seed: 71020
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.4776110073838436
    best_fixed_cost: 0.6020947215830379
  - scenario: load_ramps
    seed: 71021
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.2745072432720397
    best_fixed_cost: 1.4474841108198948
  - scenario: load_ramps
    seed: 71022
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.09037017086110982
    best_fixed_cost: 0.09037050800599174
  - scenario: load_ramps
    seed: 71023
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 40.94304708805598
    best_fixed_cost: 52.26739620955362
  - scenario: load_ramps
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 1778.2794100389228
    total_cost: 1.0072369711253792
    best_fixed_cost: 2.313516210902794
  - scenario: load_ramps
    seed: 71025
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.7158102710682965
    best_fixed_cost: 4.851019669095553
  - scenario: load_ramps
    seed: 71026
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 29.2859190445945
    best_fixed_cost: 35.418972537748814
  - scenario: load_ramps
    seed: 71027
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 14.296941894264384
    best_fixed_cost: 21.398549461143077
  - scenario: load_ramps
    seed: 71028
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 13.527610764958888
    best_fixed_cost: 15.031529632033536
  - scenario: load_ramps
    seed: 71029
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.9570046976818618
    best_fixed_cost: 1.0501164720938656
  - scenario: load_ramps
    seed: 71030
    m_c: 100.0
    b_c: 10000.0
    total_cost: 29.0602969307492
    best_fixed_cost: 56.594293837701
  - scenario: load_ramps
    seed: 71031
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 39.06761553893226
    best_fixed_cost: 53.67221251215728
  - scenario: chirps
    seed: 71000
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 2.123743868120846
    best_fixed_cost: 3.6605707058798815
  - scenario: chirps
    seed: 71001
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.0646401041736937
    best_fixed_cost: 0.2943332873352979
  - scenario: chirps
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 5.10096356796238
    best_fixed_cost: 5.369374453555952
  - scenario: chirps
    seed: 71003
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 9.128095828467073
    best_fixed_cost: 15.801392916953738
  - scenario: chirps
    seed: 71004
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 5.35392056737264
    best_fixed_cost: 5.355517384164896
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.16112654318875994
    best_fixed_cost: 1.9622050505635058
  - scenario: chirps
    seed: 71006
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.3311891508561208
    best_fixed_cost: 0.35120896864924533
  - scenario: chirps
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 3.474545758327791
    best_fixed_cost: 3.8269405489728783
  - scenario: chirps
    seed: 71008
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 6.120919871744023
    best_fixed_cost: 8.398472168042924
  - scenario: chirps
    seed: 71009
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 5.088188641816495
    best_fixed_cost: 6.305255795626655
  - scenario: chirps
    seed: 71010
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.3171148248497482
    best_fixed_cost: 1.7778160438004862
  - scenario: chirps
    seed: 71011
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 30.787454411232275
    best_fixed_cost: 39.20273997436788
  - scenario: chirps
    seed: 71012
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 3.461902664150957
    best_fixed_cost: 5.579145776857038
  - scenario: chirps
    seed: 71013
    m_c: 1000.0
    b_c: 1778.2794100389228
    total_cost: 0.2922048126003989
    best_fixed_cost: 0.6531235929550326
  - scenario: chirps
    seed: 71014
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 10.787555983603571
    best_fixed_cost: 10.78962725186388
  - scenario: chirps
    seed: 71015
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 65.38982557337391
    best_fixed_cost: 209.91230733997205
  - scenario: chirps
    seed: 71016
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 3.513136946045245
    best_fixed_cost: 3.5228881856259977
  - scenario: chirps
    seed: 71017
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 9.679159764343755
    best_fixed_cost: 11.565342532829877
  - scenario: chirps
    seed: 71018
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 3.191664921796816
    best_fixed_cost: 5.025925956003455
  - scenario: chirps
    seed: 71019
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 8.02214569627329
    best_fixed_cost: 8.046091748062805
  - scenario: chirps
    seed: 71020
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 2.146768543837573
    best_fixed_cost: 2.146768543837573
  - scenario: chirps
    seed: 71021
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.0647190671282973
    best_fixed_cost: 2.087958101774199
  - scenario: chirps
    seed: 71022
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.005602842276660369
    best_fixed_cost: 0.00562879435908945
  - scenario: chirps
    seed: 71023
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 2.4983072420040036
    best_fixed_cost: 2.5269219486686803
  - scenario: chirps
    seed: 71024
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.5974993720664012
    best_fixed_cost: 1.597512243581521
  - scenario: chirps
    seed: 71025
    m_c: 10.0
    b_c: 100000.0
    total_cost: 8.144279660024203
    best_fixed_cost: 8.251930307001963
  - scenario: chirps
    seed: 71026
    m_c: 100.0
    b_c: 10000.0
    total_cost: 13.883909588341103
    best_fixed_cost: 36.36261764011352
  - scenario: chirps
    seed: 71027
    m_c: 10.0
    b_c: 100000.0
    total_cost: 10.160607270736993
    best_fixed_cost: 10.67863762920178
  - scenario: chirps
    seed: 71028
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.0730365715929133
    best_fixed_cost: 0.4690199374528586
  - scenario: chirps
    seed: 71029
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.611735986165709
    best_fixed_cost: 1.804297058557992
  - scenario: chirps
    seed: 71030
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 49.23886831830426
    best_fixed_cost: 82.03400956322378
  - scenario: chirps
    seed: 71031
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 56.96194749343953
    best_fixed_cost: 76.00629464759203
  - scenario: step_sequences
    seed: 71000
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 34.2132440786696
    best_fixed_cost: 34.2132440786696
  - scenario: step_sequences
    seed: 71001
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 26.186220410720093
    best_fixed_cost: 65.43567602613624
  - scenario: step_sequences
    seed: 71002
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 37.5853069143878
    best_fixed_cost: 228.2595976507488
  - scenario: step_sequences
    seed: 71003
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 67.52276091553367
    best_fixed_cost: 255.5348208422672
  - scenario: step_sequences
    seed: 71004
    m_c: 100.0
    b_c: 100000.0
    total_cost: 10.18907524239812
    best_fixed_cost: 10.30106774085041
  - scenario: step_sequences
    seed: 71005
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 17.137617524229164
    best_fixed_cost: 17.138468575205767
  - scenario: step_sequences
    seed: 71006
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 8.061928331427142
    best_fixed_cost: 8.460011482298036
  - scenario: step_sequences
    seed: 71007
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 5.928112074558071
    best_fixed_cost: 10.54519401094283
  - scenario: step_sequences
    seed: 71008
    m_c: 100.0
    b_c: 100000.0
    total_cost: 18.672866621237905
    best_fixed_cost: 18.87053677368732
  - scenario: step_sequences
    seed: 71009
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 21.829115112349996
    best_fixed_cost: 21.829115112349996
  - scenario: step_sequences
    seed: 71010
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 10.269180026946064
    best_fixed_cost: 10.278976646616758
  - scenario: step_sequences
    seed: 71011
    m_c: 100.0
    b_c: 100000.0
    total_cost: 21.31091652554865
    best_fixed_cost: 23.658323017351456
  - scenario: step_sequences
    seed: 71012
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 43.43090546646445
    best_fixed_cost: 65.64632340293869
  - scenario: step_sequences
    seed: 71013
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 6.1690647088103585
    best_fixed_cost: 7.07185739840903
  - scenario: step_sequences
    seed: 71014
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 15.661137780070845
    best_fixed_cost: 16.957360517333775
  - scenario: step_sequences
    seed: 71015
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 5.689638919163918
    best_fixed_cost: 5.689638919163918
  - scenario: step_sequences
    seed: 71016
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 5.571702590999999
    best_fixed_cost: 6.079216710970773
  - scenario: step_sequences
    seed: 71017
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 7.783046817293641
    best_fixed_cost: 9.001899742453757
  - scenario: step_sequences
    seed: 71018
    m_c: 10.0
    b_c: 100000.0
    total_cost: 13.922026401254968
    best_fixed_cost: 15.076185320949742
  - scenario: step_sequences
    seed: 71019
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 4.226925084491602
    best_fixed_cost: 5.042907264033264
  - scenario: step_sequences
    seed: 71020
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 7.165372269166472
    best_fixed_cost: 7.360371646729826
  - scenario: step_sequences
    seed: 71021
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 3.249348336218114
    best_fixed_cost: 3.249916212015655
  - scenario: step_sequences
    seed: 71022
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 4.795781266373147
    best_fixed_cost: 9.565502287912292
  - scenario: step_sequences
    seed: 71023
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 8.036665696975756
    best_fixed_cost: 9.955907804041473
  - scenario: step_sequences
    seed: 71024
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 32.20659381616393
    best_fixed_cost: 59.96046436878877
  - scenario: step_sequences
    seed: 71025
    m_c: 10.0
    b_c: 100000.0
    total_cost: 4.149068832629186
    best_fixed_cost: 4.265418248650063
  - scenario: step_sequences
    seed: 71026
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 20.418871621546714
    best_fixed_cost: 20.418871621546714
  - scenario: step_sequences
    seed: 71027
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 3.1360794537102583
    best_fixed_cost: 4.6333515432642365
  - scenario: step_sequences
    seed: 71028
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 4.929275071153434
    best_fixed_cost: 8.911998356557133
  - scenario: step_sequences
    seed: 71029
    m_c: 1.0
    b_c: 31622776.60168379
    total_cost: 92.68490006332847
    best_fixed_cost: 1726.2482925790318
  - scenario: step_sequences
    seed: 71030
    m_c: 1.0
    b_c: 10000000.0
    total_cost: 70.86393160013805
    best_fixed_cost: 381.8457181778954
  - scenario: step_sequences
    seed: 71031
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 6.234536463594553
    best_fixed_cost: 9.137213492862568
  - scenario: velocity_shapes
    seed: 71000
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 2.952657591593776
    best_fixed_cost: 4.887457401693482
  - scenario: velocity_shapes
    seed: 71001
    m_c: 10.0
    b_c: 100000.0
    total_cost: 20.6524342002678
    best_fixed_cost: 24.3174757992439
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.011848976969803377
    best_fixed_cost: 0.019793033115684453
  - scenario: velocity_shapes
    seed: 71003
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 22.818143369538827
    best_fixed_cost: 30.930603818296756
  - scenario: velocity_shapes
    seed: 71004
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 2.1301792669743245
    best_fixed_cost: 3.6286199638295615
  - scenario: velocity_shapes
    seed: 71005
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.6382435840136274
    best_fixed_cost: 2.4399854476060137
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.8555170805344029
    best_fixed_cost: 0.8904653108900804
  - scenario: velocity_shapes
    seed: 71007
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 66.05711028819854
    best_fixed_cost: 151.13168587104332
  - scenario: velocity_shapes
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012765860578925233
    best_fixed_cost: 0.012765860578925233
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.0335081403092626
    best_fixed_cost: 0.6221529425871872
  - scenario: velocity_shapes
    seed: 71010
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 3.392118528790526
    best_fixed_cost: 3.7445871466867717
  - scenario: velocity_shapes
    seed: 71011
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 5.882400329574512
    best_fixed_cost: 8.501022848357742
  - scenario: velocity_shapes
    seed: 71012
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 56.117333770354115
    best_fixed_cost: 56.13479846435117
  - scenario: velocity_shapes
    seed: 71013
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 51.05320084694014
    best_fixed_cost: 74.4608529195263
  - scenario: velocity_shapes
    seed: 71014
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.10172598130533067
    best_fixed_cost: 1.0529561477901608
  - scenario: velocity_shapes
    seed: 71015
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 3.2129344085105127
    best_fixed_cost: 5.074603145247671
  - scenario: velocity_shapes
    seed: 71016
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.6372753511231409
    best_fixed_cost: 0.898425370392375
  - scenario: velocity_shapes
    seed: 71017
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0089488498821871
    best_fixed_cost: 0.0089488498821871
  - scenario: velocity_shapes
    seed: 71018
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.5845496715668075
    best_fixed_cost: 4.954169645662701
  - scenario: velocity_shapes
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.00744869580622289
    best_fixed_cost: 0.007519664606674292
  - scenario: velocity_shapes
    seed: 71020
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 39.643576638290696
    best_fixed_cost: 47.73151134184367
  - scenario: velocity_shapes
    seed: 71021
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 9.62689568401036
    best_fixed_cost: 10.378343716195815
  - scenario: velocity_shapes
    seed: 71022
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.48102384082677013
    best_fixed_cost: 0.532192305007331
  - scenario: velocity_shapes
    seed: 71023
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.009950878733792388
    best_fixed_cost: 0.009950878733792388
  - scenario: velocity_shapes
    seed: 71024
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 4.247201306202165
    best_fixed_cost: 8.0216625573721
  - scenario: velocity_shapes
    seed: 71025
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.634961304967579
    best_fixed_cost: 5.371121679187244
  - scenario: velocity_shapes
    seed: 71026
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 11.819950524081154
    best_fixed_cost: 24.087834042074697
  - scenario: velocity_shapes
    seed: 71027
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 35.7766207447449
    best_fixed_cost: 38.30215962107255
  - scenario: velocity_shapes
    seed: 71028
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.03615278504794012
    best_fixed_cost: 0.24665210454073724
  - scenario: velocity_shapes
    seed: 71029
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.1446561186137171
    best_fixed_cost: 0.8857648139355703
  - scenario: velocity_shapes
    seed: 71030
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.17142412886720607
    best_fixed_cost: 0.3526048270268759
  - scenario: velocity_shapes
    seed: 71031
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.16500607625019886
    best_fixed_cost: 0.16500607625019886
  - scenario: fast
    seed: 71000
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 9.474689780662862
    best_fixed_cost: 9.61719334568606
  - scenario: fast
    seed: 71001
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 34.87611058053796
    best_fixed_cost: 43.29633660734797
  - scenario: fast
    seed: 71002
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 2.0779334008345898
    best_fixed_cost: 5.00126951047043
  - scenario: fast
    seed: 71003
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.6230744624930143
    best_fixed_cost: 1.1812992293970297
  - scenario: fast
    seed: 71004
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 4.215083187599699
    best_fixed_cost: 20.05099847044486
  - scenario: fast
    seed: 71005
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.034151509192013
    best_fixed_cost: 10.17114451723388
  - scenario: fast
    seed: 71006
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 0.005875100069094176
    best_fixed_cost: 0.00591838365623058
  - scenario: fast
    seed: 71007
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.06670278846148392
    best_fixed_cost: 0.08071634328181923
  - scenario: fast
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0026689131582941666
    best_fixed_cost: 0.0026689131582941666
  - scenario: fast
    seed: 71009
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.0038861730264687024
    best_fixed_cost: 0.00527305902873228
  - scenario: fast
    seed: 71010
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.622647393483833
    best_fixed_cost: 16.740262576301845
  - scenario: fast
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.014676079922961
    best_fixed_cost: 7.219442081431266
  - scenario: fast
    seed: 71012
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 11.985837912735587
    best_fixed_cost: 11.985837912735587
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.5432670436423075
    best_fixed_cost: 1.0779380797649376
  - scenario: fast
    seed: 71014
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.17666486666227027
    best_fixed_cost: 0.2531959286516822
  - scenario: fast
    seed: 71015
    m_c: 100.0
    b_c: 10000.0
    total_cost: 8.228947203522429
    best_fixed_cost: 26.536158948518796
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.2566225437694783
    best_fixed_cost: 0.48511192783518664
  - scenario: fast
    seed: 71017
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.7996495375688171
    best_fixed_cost: 0.8493132528816696
  - scenario: fast
    seed: 71018
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.006490289094809645
    best_fixed_cost: 0.008727419653162953
  - scenario: fast
    seed: 71019
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.002397814536517717
    best_fixed_cost: 0.002397814536517717
  - scenario: fast
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.011621712467168102
    best_fixed_cost: 0.011621712467168102
  - scenario: fast
    seed: 71021
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.005978855321866307
    best_fixed_cost: 0.005978855321866307
  - scenario: fast
    seed: 71022
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 0.7777004591900072
    best_fixed_cost: 0.8048135793543408
  - scenario: fast
    seed: 71023
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 5.9534402682983405
    best_fixed_cost: 6.1154548965646445
  - scenario: fast
    seed: 71024
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.7203901942787313
    best_fixed_cost: 0.8798106610692391
  - scenario: fast
    seed: 71025
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 2.7073795924054798
    best_fixed_cost: 2.7073795924054798
  - scenario: fast
    seed: 71026
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 5.358811094824692
    best_fixed_cost: 5.358811094824692
  - scenario: fast
    seed: 71027
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.9467950813400203
    best_fixed_cost: 3.3955090092952975
  - scenario: fast
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00352791497267306
    best_fixed_cost: 0.00352791497267306
  - scenario: fast
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005032850642775134
    best_fixed_cost: 0.005032850642775134
  - scenario: fast
    seed: 71030
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 2.883386384969899
    best_fixed_cost: 3.6541594593821536
  - scenario: fast
    seed: 71031
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.22526934387550374
    best_fixed_cost: 0.5111223991677514
  - scenario: slow_heavy
    seed: 71000
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.5535469410106648
    best_fixed_cost: 0.5957438781643394
  - scenario: slow_heavy
    seed: 71001
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.823634630377137
    best_fixed_cost: 1.9850512129748201
  - scenario: slow_heavy
    seed: 71002
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.4413986248766728
    best_fixed_cost: 0.5723526744095931
  - scenario: slow_heavy
    seed: 71003
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 0.5641481986725234
    best_fixed_cost: 2.5205626937061023
  - scenario: slow_heavy
    seed: 71004
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 2.2015337703038886
    best_fixed_cost: 2.344379069295385
  - scenario: slow_heavy
    seed: 71005
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.7637764991974187
    best_fixed_cost: 0.7854301989546886
  - scenario: slow_heavy
    seed: 71006
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 2.804513562107916
    best_fixed_cost: 4.281831355932994
  - scenario: slow_heavy
    seed: 71007
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06188504930182946
    best_fixed_cost: 0.06188504930182946
  - scenario: slow_heavy
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.08011703772637302
    best_fixed_cost: 0.08011703772637302
  - scenario: slow_heavy
    seed: 71009
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.28742807691863137
    best_fixed_cost: 0.5362049176481742
  - scenario: slow_heavy
    seed: 71010
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 1.4366139845579982
    best_fixed_cost: 1.4370296601104628
  - scenario: slow_heavy
    seed: 71011
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 1.872544461217445
    best_fixed_cost: 2.193555536979534
  - scenario: slow_heavy
    seed: 71012
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 1.6493687416171516
    best_fixed_cost: 1.8529073969055856
  - scenario: slow_heavy
    seed: 71013
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.11533624237393406
    best_fixed_cost: 0.11645717163636962
  - scenario: slow_heavy
    seed: 71014
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 3.2764960820555014
    best_fixed_cost: 13.454347953632306
  - scenario: slow_heavy
    seed: 71015
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.1344298582334795
    best_fixed_cost: 1.1512566852524773
  - scenario: slow_heavy
    seed: 71016
    m_c: 316.22776601683796
    b_c: 100.0
    total_cost: 0.17675704009394977
    best_fixed_cost: 0.19392440404878022
  - scenario: slow_heavy
    seed: 71017
    m_c: 100000.0
    b_c: 17782.794100389227
    total_cost: 0.11352275521675437
    best_fixed_cost: 0.12250756753268892
  - scenario: slow_heavy
    seed: 71018
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 5.017144341101213
    best_fixed_cost: 7.466821504675481
  - scenario: slow_heavy
    seed: 71019
    m_c: 1.0
    b_c: 5623413.251903491
    total_cost: 0.14919896724925005
    best_fixed_cost: 0.7294361525429731
  - scenario: slow_heavy
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.1099482332157685
    best_fixed_cost: 0.1099482332157685
  - scenario: slow_heavy
    seed: 71021
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 2.178388554132907
    best_fixed_cost: 5.31690212528592
  - scenario: slow_heavy
    seed: 71022
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.35022787302648295
    best_fixed_cost: 0.7871891135867519
  - scenario: slow_heavy
    seed: 71023
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.33164603572005674
    best_fixed_cost: 0.40265022888512647
  - scenario: slow_heavy
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.14639450554525368
    best_fixed_cost: 0.18869891359547125
  - scenario: slow_heavy
    seed: 71025
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.25147043287484483
    best_fixed_cost: 0.2760575967400622
  - scenario: slow_heavy
    seed: 71026
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 2.891531386312402
    best_fixed_cost: 12.440329816679991
  - scenario: slow_heavy
    seed: 71027
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.9213218820088978
    best_fixed_cost: 2.749441166536675
  - scenario: slow_heavy
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.06751139672066905
    best_fixed_cost: 0.06751139672066905
  - scenario: slow_heavy
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11044071596043437
    best_fixed_cost: 0.11044071596043437
  - scenario: slow_heavy
    seed: 71030
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 1.1589811206841594
    best_fixed_cost: 3.267693485663565
  - scenario: slow_heavy
    seed: 71031
    m_c: 1000.0
    b_c: 3162.2776601683795
    total_cost: 0.0851592554749319
    best_fixed_cost: 0.09004674548158992
  - scenario: slow_light
    seed: 71000
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.22680158498745864
    best_fixed_cost: 3.2078979942994583
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.07865553680908546
    best_fixed_cost: 2.3459043808574442
  - scenario: slow_light
    seed: 71002
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.129789544326224
    best_fixed_cost: 0.6483868483817916
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.12533026925005045
    best_fixed_cost: 0.16771518277700645
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.1675853219765707
    best_fixed_cost: 3.347220099421077
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.14239767230922465
    best_fixed_cost: 0.21504236170288035
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.10953278676166946
    best_fixed_cost: 0.9112044811329406
  - scenario: slow_light
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.07227008929354613
    best_fixed_cost: 1.2633008696677495
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.09305709160347701
    best_fixed_cost: 2.3075684782619095
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.15541936340556242
    best_fixed_cost: 7.189963442181034
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.2512008048910121
    best_fixed_cost: 0.25168590073980257
  - scenario: slow_light
    seed: 71011
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.43467573006799426
    best_fixed_cost: 5.0290183501648205
  - scenario: slow_light
    seed: 71012
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.08818506507572538
    best_fixed_cost: 1.4813938083654896
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.08450870457857579
    best_fixed_cost: 0.4629546965670885
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.24211395550341452
    best_fixed_cost: 3.0361903982226424
  - scenario: slow_light
    seed: 71015
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.13662320888457105
    best_fixed_cost: 0.4275686085440433
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.23379076233261112
    best_fixed_cost: 2.6843725161690055
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.13215835803979806
    best_fixed_cost: 1.0617503837868378
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.12292070954768418
    best_fixed_cost: 0.7602406844692491
  - scenario: slow_light
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.08743080366857213
    best_fixed_cost: 0.21448433747783618
  - scenario: slow_light
    seed: 71020
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.12930964356142308
    best_fixed_cost: 0.5408580349145519
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.1002479948723295
    best_fixed_cost: 0.7641917013326047
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.07952276430644126
    best_fixed_cost: 1.6595746898263188
  - scenario: slow_light
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.10728251472449153
    best_fixed_cost: 2.8146327432897933
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.07043372490000568
    best_fixed_cost: 5.424144344340333
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.09099684690441424
    best_fixed_cost: 0.09119077631729063
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.17724592846522572
    best_fixed_cost: 3.379296636176494
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.13701260704152385
    best_fixed_cost: 6.23487810550968
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.0920588948096456
    best_fixed_cost: 5.590406016710666
  - scenario: slow_light
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.1546788986832239
    best_fixed_cost: 2.568717535807665
  - scenario: slow_light
    seed: 71030
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.3698232967413618
    best_fixed_cost: 5.909626602510142
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.11380011449757482
    best_fixed_cost: 1.58021872346465
  - scenario: plant_spread
    seed: 71000
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 47.836922805139
    best_fixed_cost: 81.83928066890888
  - scenario: plant_spread
    seed: 71001
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 77.0011993525147
    best_fixed_cost: 308.1600073366051
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.08578285579498407
    best_fixed_cost: 0.31743647405224096
  - scenario: plant_spread
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 19.534975371227972
    best_fixed_cost: 32.23004942376671
  - scenario: plant_spread
    seed: 71004
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 54.308642672672484
    best_fixed_cost: 76.86098449006046
  - scenario: plant_spread
    seed: 71005
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 1.1056974230802785
    best_fixed_cost: 1.14562279894947
  - scenario: plant_spread
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.6034311376252167
    best_fixed_cost: 0.7530887773188107
  - scenario: plant_spread
    seed: 71007
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 3.3907950767042876
    best_fixed_cost: 3.676343248957685
  - scenario: plant_spread
    seed: 71008
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 4.004681037337518
    best_fixed_cost: 4.025547178217855
  - scenario: plant_spread
    seed: 71009
    m_c: 10000.0
    b_c: 100.0
    total_cost: 0.5401246601814133
    best_fixed_cost: 0.7550564301382043
  - scenario: plant_spread
    seed: 71010
    m_c: 316.22776601683796
    b_c: 56234.13251903491
    total_cost: 10.287340971792993
    best_fixed_cost: 19.202151524188086
  - scenario: plant_spread
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 9.062890728590046
    best_fixed_cost: 17.78383939636648
  - scenario: plant_spread
    seed: 71012
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 38.37754629474192
    best_fixed_cost: 48.206288054285416
  - scenario: plant_spread
    seed: 71013
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 15.585380232769346
    best_fixed_cost: 15.640084833965188
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.26236479050954925
    best_fixed_cost: 0.5144164807782192
  - scenario: plant_spread
    seed: 71015
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 17.115013005439817
    best_fixed_cost: 26.631130728615137
  - scenario: plant_spread
    seed: 71016
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.3036525568212352
    best_fixed_cost: 1.303656131059069
  - scenario: plant_spread
    seed: 71017
    m_c: 100.0
    b_c: 100000.0
    total_cost: 5.140934812000836
    best_fixed_cost: 5.350127439616045
  - scenario: plant_spread
    seed: 71018
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 26.493458123261505
    best_fixed_cost: 59.63638416366326
  - scenario: plant_spread
    seed: 71019
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.2370984797336987
    best_fixed_cost: 0.28538787709097346
  - scenario: plant_spread
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.2760744235291438
    best_fixed_cost: 0.2760744235291438
  - scenario: plant_spread
    seed: 71021
    m_c: 3162.2776601683795
    b_c: 562341.3251903491
    total_cost: 13.724687708271903
    best_fixed_cost: 17.6691576589479
  - scenario: plant_spread
    seed: 71022
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 38.8559418984262
    best_fixed_cost: 40.516352837341884
  - scenario: plant_spread
    seed: 71023
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 47.89883113965139
    best_fixed_cost: 72.05239841759658
  - scenario: plant_spread
    seed: 71024
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 18.966487250901313
    best_fixed_cost: 19.878917879482522
  - scenario: plant_spread
    seed: 71025
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 21.505017863662324
    best_fixed_cost: 28.675176560699338
  - scenario: plant_spread
    seed: 71026
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 10.460170021532145
    best_fixed_cost: 36.20523299958313
  - scenario: plant_spread
    seed: 71027
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 24.588509295927143
    best_fixed_cost: 29.92539573296447
  - scenario: plant_spread
    seed: 71028
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 1.555109066826574
    best_fixed_cost: 4.406159599324186
  - scenario: plant_spread
    seed: 71029
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 2.2362328023973603
    best_fixed_cost: 2.387671444171783
  - scenario: plant_spread
    seed: 71030
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.3606455354250857
    best_fixed_cost: 3.4935689169292607
  - scenario: plant_spread
    seed: 71031
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 3.1355495503097943
    best_fixed_cost: 3.9223687234195728
  - scenario: noise_x2
    seed: 71000
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 40.59650263136367
    best_fixed_cost: 56.520156285717604
  - scenario: noise_x2
    seed: 71001
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 75.13059365538437
    best_fixed_cost: 341.52470632810076
  - scenario: noise_x2
    seed: 71002
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 0.03200338904945852
    best_fixed_cost: 0.032021276095927316
  - scenario: noise_x2
    seed: 71003
    m_c: 1.0
    b_c: 1778279.410038923
    total_cost: 24.225614292265732
    best_fixed_cost: 49.42459964481971
  - scenario: noise_x2
    seed: 71004
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 64.09402117281559
    best_fixed_cost: 105.37529254460998
  - scenario: noise_x2
    seed: 71005
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.22968901139654213
    best_fixed_cost: 0.37394719820578953
  - scenario: noise_x2
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.1471329850393888
    best_fixed_cost: 1.297709669059829
  - scenario: noise_x2
    seed: 71007
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.5869693620090756
    best_fixed_cost: 0.5869801919337925
  - scenario: noise_x2
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.03232351474625216
    best_fixed_cost: 0.03232351474625216
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.08551719840314258
    best_fixed_cost: 0.4082736727076094
  - scenario: noise_x2
    seed: 71010
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 8.465594388216267
    best_fixed_cost: 14.911939714435523
  - scenario: noise_x2
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 9.448704859012206
    best_fixed_cost: 18.94354845487579
  - scenario: noise_x2
    seed: 71012
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 38.347720416603515
    best_fixed_cost: 48.34387267387928
  - scenario: noise_x2
    seed: 71013
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 19.371893653785655
    best_fixed_cost: 19.780331588207144
  - scenario: noise_x2
    seed: 71014
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.2307297095543066
    best_fixed_cost: 0.9920680161641001
  - scenario: noise_x2
    seed: 71015
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 15.828171267844295
    best_fixed_cost: 20.109381897226303
  - scenario: noise_x2
    seed: 71016
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.4073869847117988
    best_fixed_cost: 0.43850137884919294
  - scenario: noise_x2
    seed: 71017
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.172969731830603
    best_fixed_cost: 4.186779145622934
  - scenario: noise_x2
    seed: 71018
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 34.32813339729868
    best_fixed_cost: 81.99041931627738
  - scenario: noise_x2
    seed: 71019
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.0440374948167909
    best_fixed_cost: 0.04959307856301374
  - scenario: noise_x2
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.039265326060923894
    best_fixed_cost: 0.039265326060923894
  - scenario: noise_x2
    seed: 71021
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 9.606568874837661
    best_fixed_cost: 11.45476926613603
  - scenario: noise_x2
    seed: 71022
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 45.23961584398925
    best_fixed_cost: 45.239615843995196
  - scenario: noise_x2
    seed: 71023
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 31.92100726350497
    best_fixed_cost: 42.35578259012685
  - scenario: noise_x2
    seed: 71024
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 14.82861657703921
    best_fixed_cost: 15.374571330452435
  - scenario: noise_x2
    seed: 71025
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 12.383255477445648
    best_fixed_cost: 14.702127715713628
  - scenario: noise_x2
    seed: 71026
    m_c: 100.0
    b_c: 10000.0
    total_cost: 12.097425726476235
    best_fixed_cost: 42.42523042427607
  - scenario: noise_x2
    seed: 71027
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 36.078544683761564
    best_fixed_cost: 46.68382124553376
  - scenario: noise_x2
    seed: 71028
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.7811025514520404
    best_fixed_cost: 4.216069590511346
  - scenario: noise_x2
    seed: 71029
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.3239912995030102
    best_fixed_cost: 0.7947909453799777
  - scenario: noise_x2
    seed: 71030
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 1.4938979434648145
    best_fixed_cost: 1.8179591518109854
  - scenario: noise_x2
    seed: 71031
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.644737653835654
    best_fixed_cost: 0.7069951161647103
  - scenario: disturbances
    seed: 71000
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 41.638315105257696
    best_fixed_cost: 56.33726907016475
  - scenario: disturbances
    seed: 71001
    m_c: 316.22776601683796
    b_c: 5623413.251903491
    total_cost: 75.28378675397207
    best_fixed_cost: 341.5685807035397
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.09258611194731119
    best_fixed_cost: 0.12490493477881637
  - scenario: disturbances
    seed: 71003
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 24.506826027296956
    best_fixed_cost: 49.80173369816035
  - scenario: disturbances
    seed: 71004
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 65.44715324069156
    best_fixed_cost: 102.21734619210251
  - scenario: disturbances
    seed: 71005
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 1.1463248927940604
    best_fixed_cost: 1.1600306648296947
  - scenario: disturbances
    seed: 71006
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.3630006312389875
    best_fixed_cost: 1.8700820723693945
  - scenario: disturbances
    seed: 71007
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 1.7848981128049632
    best_fixed_cost: 1.941042273253204
  - scenario: disturbances
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.3634535066733537
    best_fixed_cost: 0.3634535066733537
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.1047367860951842
    best_fixed_cost: 1.1399939319264782
  - scenario: disturbances
    seed: 71010
    m_c: 100.0
    b_c: 10000.0
    total_cost: 8.562204246560146
    best_fixed_cost: 21.268298185245385
  - scenario: disturbances
    seed: 71011
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 8.833147804699825
    best_fixed_cost: 16.118081781699832
  - scenario: disturbances
    seed: 71012
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 38.53384781396793
    best_fixed_cost: 47.93974693743148
  - scenario: disturbances
    seed: 71013
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 19.354116448432656
    best_fixed_cost: 19.761840503537258
  - scenario: disturbances
    seed: 71014
    m_c: 10.0
    b_c: 17782.794100389227
    total_cost: 0.300685719083518
    best_fixed_cost: 0.9180916980674554
  - scenario: disturbances
    seed: 71015
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 16.167406455459652
    best_fixed_cost: 23.245486385085158
  - scenario: disturbances
    seed: 71016
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.5717610802555955
    best_fixed_cost: 0.6936362644282326
  - scenario: disturbances
    seed: 71017
    m_c: 10.0
    b_c: 100000.0
    total_cost: 4.144310877789173
    best_fixed_cost: 4.175053656902894
  - scenario: disturbances
    seed: 71018
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 37.9245508337378
    best_fixed_cost: 82.10518052359599
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.16335828431146482
    best_fixed_cost: 0.20147577570420686
  - scenario: disturbances
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.2804619072632492
    best_fixed_cost: 0.2804619072632492
  - scenario: disturbances
    seed: 71021
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 9.690971522846601
    best_fixed_cost: 11.370212576338357
  - scenario: disturbances
    seed: 71022
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 45.6581524020679
    best_fixed_cost: 45.6581524020679
  - scenario: disturbances
    seed: 71023
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 31.95240377382639
    best_fixed_cost: 42.35851403947566
  - scenario: disturbances
    seed: 71024
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 14.703266281003325
    best_fixed_cost: 15.425369645147901
  - scenario: disturbances
    seed: 71025
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 12.519902631894016
    best_fixed_cost: 14.909111967655688
  - scenario: disturbances
    seed: 71026
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 11.994405667626523
    best_fixed_cost: 32.5349529745004
  - scenario: disturbances
    seed: 71027
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 36.033319988985525
    best_fixed_cost: 46.892868985234905
  - scenario: disturbances
    seed: 71028
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 1.4965449781162055
    best_fixed_cost: 2.0079399629421246
  - scenario: disturbances
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 1.0423856449266666
    best_fixed_cost: 1.1572368792914864
  - scenario: disturbances
    seed: 71030
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 1.5590977937092805
    best_fixed_cost: 2.0626131795560596
  - scenario: disturbances
    seed: 71031
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.8451628722183958
    best_fixed_cost: 0.9554398136979934
  open: true
- preference: 0.9
  oracle_const: 7.299151158544032
  best_fixed: 12.706503752312159
  ratio: 0.5744421361553395
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.7112053918124415
    best_fixed_cost: 1.2159734056502183
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.0199828006574569
    best_fixed_cost: 0.042584113146471626
  - scenario: load_ramps
    seed: 71002
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 3.4204566141546193
    best_fixed_cost: 3.4824146022944875
  - scenario: load_ramps
    seed: 71003
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.08215075686934863
    best_fixed_cost: 0.11185352539251414
  - scenario: load_ramps
    seed: 71004
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 8.103091987960262
    best_fixed_cost: 8.10309198796027
  - scenario: load_ramps
    seed: 71005
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.3459203003702542
    best_fixed_cost: 1.4165797777684097
  - scenario: load_ramps
    seed: 71006
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.02449841891724152
    best_fixed_cost: 0.026264197323320904
  - scenario: load_ramps
    seed: 71007
    m_c: 100.0
    b_c: 100000.0
    total_cost: 11.034428297937332
    best_fixed_cost: 11.034459596090617
  - scenario: load_ramps
    seed: 71008
    m_c: 3162.2776601683795
    b_c: 100.0
    total_cost: 0.1655189248983837
    best_fixed_cost: 0.4313870012808373
  - scenario: load_ramps
    seed: 71009
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 103.51054301782142
    best_fixed_cost: 226.93111723861412
  - scenario: load_ramps
    seed: 71010
    m_c: 100.0
    b_c: 100000.0
    total_cost: 15.976764055003894
    best_fixed_cost: 15.976805407338503
  - scenario: load_ramps
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.591173579574486
    best_fixed_cost: 8.06304535650639
  - scenario: load_ramps
    seed: 71012
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.8158786038542343
    best_fixed_cost: 4.043434341038891
  - scenario: load_ramps
    seed: 71013
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 4.585250183997338
    best_fixed_cost: 5.351384195260689
  - scenario: load_ramps
    seed: 71014
    m_c: 100.0
    b_c: 100000.0
    total_cost: 8.176334866344927
    best_fixed_cost: 8.178925175209368
  - scenario: load_ramps
    seed: 71015
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 4.505208555045189
    best_fixed_cost: 4.676532824189684
  - scenario: load_ramps
    seed: 71016
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 1.2119278419107717
    best_fixed_cost: 1.3153056274708526
  - scenario: load_ramps
    seed: 71017
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.9378457653118284
    best_fixed_cost: 3.151051321716384
  - scenario: load_ramps
    seed: 71018
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 2.0399682378199753
    best_fixed_cost: 2.5582086285101306
  - scenario: load_ramps
    seed: 71019
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 23.134844138261418
    best_fixed_cost: 24.524771140572696
  - scenario: load_ramps
    seed: 71020
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.208544224555687
    best_fixed_cost: 0.30309063112218876
  - scenario: load_ramps
    seed: 71021
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.5451957139009056
    best_fixed_cost: 0.5451957139009062
  - scenario: load_ramps
    seed: 71022
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.040408817893480296
    best_fixed_cost: 0.04072015325751664
  - scenario: load_ramps
    seed: 71023
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 28.839888825130547
    best_fixed_cost: 29.659276075769746
  - scenario: load_ramps
    seed: 71024
    m_c: 1000.0
    b_c: 177.82794100389228
    total_cost: 0.4602596326206412
    best_fixed_cost: 1.4376048298344042
  - scenario: load_ramps
    seed: 71025
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.5946514017149376
    best_fixed_cost: 2.132217601257801
  - scenario: load_ramps
    seed: 71026
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 16.546963483187653
    best_fixed_cost: 16.705575800166034
  - scenario: load_ramps
    seed: 71027
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 10.49296149963017
    best_fixed_cost: 11.759864618033667
  - scenario: load_ramps
    seed: 71028
    m_c: 100.0
    b_c: 10000.0
    total_cost: 6.567405515138403
    best_fixed_cost: 8.550734586085444
  - scenario: load_ramps
    seed: 71029
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.5672629927330112
    best_fixed_cost: 0.5820627582722747
  - scenario: load_ramps
    seed: 71030
    m_c: 100.0
    b_c: 10000.0
    total_cost: 12.30019127778284
    best_fixed_cost: 25.79083504983552
  - scenario: load_ramps
    seed: 71031
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 26.460434943552077
    best_fixed_cost: 28.3377876288784
  - scenario: chirps
    seed: 71000
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 1.3622330554395519
    best_fixed_cost: 2.3226277063505445
  - scenario: chirps
    seed: 71001
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.027324464881215208
    best_fixed_cost: 0.18233252500212738
  - scenario: chirps
    seed: 71002
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 2.420114419598312
    best_fixed_cost: 2.779070368455119
  - scenario: chirps
    seed: 71003
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.2595045550828585
    best_fixed_cost: 8.549576036276505
  - scenario: chirps
    seed: 71004
    m_c: 100.0
    b_c: 100000.0
    total_cost: 2.5028870247974737
    best_fixed_cost: 2.504142736884649
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.138930798244332
    best_fixed_cost: 1.7405532966411623
  - scenario: chirps
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.14881265128111024
    best_fixed_cost: 0.15889181580717832
  - scenario: chirps
    seed: 71007
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.671658853097565
    best_fixed_cost: 2.2044123475272053
  - scenario: chirps
    seed: 71008
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 2.4932121658518542
    best_fixed_cost: 3.084243565038155
  - scenario: chirps
    seed: 71009
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 3.3164921208447478
    best_fixed_cost: 3.5544997608667206
  - scenario: chirps
    seed: 71010
    m_c: 3162.2776601683795
    b_c: 3162.2776601683795
    total_cost: 0.6711978835353742
    best_fixed_cost: 1.193844182161064
  - scenario: chirps
    seed: 71011
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 18.04300642867402
    best_fixed_cost: 18.74569977740439
  - scenario: chirps
    seed: 71012
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.4159317004240743
    best_fixed_cost: 2.110168373341964
  - scenario: chirps
    seed: 71013
    m_c: 316.22776601683796
    b_c: 562.341325190349
    total_cost: 0.1765383647871537
    best_fixed_cost: 0.5544270968519508
  - scenario: chirps
    seed: 71014
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 4.580322464563455
    best_fixed_cost: 4.672546650107599
  - scenario: chirps
    seed: 71015
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 57.91255550197752
    best_fixed_cost: 100.94784667954195
  - scenario: chirps
    seed: 71016
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 1.765166734815406
    best_fixed_cost: 1.7663599115853033
  - scenario: chirps
    seed: 71017
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 6.41590041567037
    best_fixed_cost: 6.770930664758834
  - scenario: chirps
    seed: 71018
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.3779023457678168
    best_fixed_cost: 2.436295521042127
  - scenario: chirps
    seed: 71019
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 3.5661348315982115
    best_fixed_cost: 3.7255668113108236
  - scenario: chirps
    seed: 71020
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.9684124376458143
    best_fixed_cost: 0.9693666277251487
  - scenario: chirps
    seed: 71021
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.84792749677355
    best_fixed_cost: 0.854163088601859
  - scenario: chirps
    seed: 71022
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.0022411369106641473
    best_fixed_cost: 0.0022473474906180265
  - scenario: chirps
    seed: 71023
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.829414144886381
    best_fixed_cost: 1.9423532018614076
  - scenario: chirps
    seed: 71024
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.720549868638545
    best_fixed_cost: 0.7237195809637677
  - scenario: chirps
    seed: 71025
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 3.4728829634357967
    best_fixed_cost: 3.6824597769669385
  - scenario: chirps
    seed: 71026
    m_c: 100.0
    b_c: 10000.0
    total_cost: 5.692678496972524
    best_fixed_cost: 15.71748841870933
  - scenario: chirps
    seed: 71027
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 4.759268001344832
    best_fixed_cost: 5.9157855348546935
  - scenario: chirps
    seed: 71028
    m_c: 316.22776601683796
    b_c: 1000000.0
    total_cost: 0.04549744062069819
    best_fixed_cost: 0.33301611167831496
  - scenario: chirps
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 1000.0
    total_cost: 1.3249017583308262
    best_fixed_cost: 1.7719983142512412
  - scenario: chirps
    seed: 71030
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 38.58419201945755
    best_fixed_cost: 43.26245275125358
  - scenario: chirps
    seed: 71031
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 30.49823583938577
    best_fixed_cost: 33.57917078371145
  - scenario: step_sequences
    seed: 71000
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 18.2078960580363
    best_fixed_cost: 19.188665151602365
  - scenario: step_sequences
    seed: 71001
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 25.142305276727996
    best_fixed_cost: 35.90710390730876
  - scenario: step_sequences
    seed: 71002
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 37.12173682257203
    best_fixed_cost: 100.25724044557283
  - scenario: step_sequences
    seed: 71003
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 71.63515854191633
    best_fixed_cost: 130.6115923624085
  - scenario: step_sequences
    seed: 71004
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 4.873291982287942
    best_fixed_cost: 5.322793298880978
  - scenario: step_sequences
    seed: 71005
    m_c: 100.0
    b_c: 100000.0
    total_cost: 7.9099943054443
    best_fixed_cost: 7.91145921972374
  - scenario: step_sequences
    seed: 71006
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.7538089209022854
    best_fixed_cost: 4.3394196062084305
  - scenario: step_sequences
    seed: 71007
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 2.439990835097598
    best_fixed_cost: 4.399613635464726
  - scenario: step_sequences
    seed: 71008
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 8.417057589875087
    best_fixed_cost: 8.905986922793204
  - scenario: step_sequences
    seed: 71009
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 9.336307059470547
    best_fixed_cost: 9.486361673795866
  - scenario: step_sequences
    seed: 71010
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 5.388409610976443
    best_fixed_cost: 5.4540876689108035
  - scenario: step_sequences
    seed: 71011
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 9.554460954142595
    best_fixed_cost: 12.031298430794294
  - scenario: step_sequences
    seed: 71012
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 28.70719253667866
    best_fixed_cost: 34.00337109872382
  - scenario: step_sequences
    seed: 71013
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.5515368659739197
    best_fixed_cost: 4.898765722728646
  - scenario: step_sequences
    seed: 71014
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 7.135665574152167
    best_fixed_cost: 8.944696293142208
  - scenario: step_sequences
    seed: 71015
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 2.8316123984444244
    best_fixed_cost: 3.1295629666958393
  - scenario: step_sequences
    seed: 71016
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.121688021850926
    best_fixed_cost: 4.034648382239396
  - scenario: step_sequences
    seed: 71017
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 4.948697344302745
    best_fixed_cost: 5.075543123561179
  - scenario: step_sequences
    seed: 71018
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 6.297464046962854
    best_fixed_cost: 7.712888228387358
  - scenario: step_sequences
    seed: 71019
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.9705164633980565
    best_fixed_cost: 2.691758841176895
  - scenario: step_sequences
    seed: 71020
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 4.7288931073494975
    best_fixed_cost: 4.931923828766067
  - scenario: step_sequences
    seed: 71021
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.6677113038120996
    best_fixed_cost: 1.668754462005487
  - scenario: step_sequences
    seed: 71022
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 2.047679126638631
    best_fixed_cost: 4.405258492156781
  - scenario: step_sequences
    seed: 71023
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 3.451376857832586
    best_fixed_cost: 4.832161183336435
  - scenario: step_sequences
    seed: 71024
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 23.560115755544828
    best_fixed_cost: 29.888429251454678
  - scenario: step_sequences
    seed: 71025
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.9501586092947647
    best_fixed_cost: 2.1354345399239367
  - scenario: step_sequences
    seed: 71026
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 9.556134125025947
    best_fixed_cost: 9.685715516050005
  - scenario: step_sequences
    seed: 71027
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.335633293614753
    best_fixed_cost: 2.1913044573364773
  - scenario: step_sequences
    seed: 71028
    m_c: 100.0
    b_c: 10000.0
    total_cost: 2.2124898086131246
    best_fixed_cost: 4.674597459073631
  - scenario: step_sequences
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 109.64179117321078
    best_fixed_cost: 783.4706417128621
  - scenario: step_sequences
    seed: 71030
    m_c: 1.0
    b_c: 3162277.6601683795
    total_cost: 78.06169378273144
    best_fixed_cost: 170.25142123455734
  - scenario: step_sequences
    seed: 71031
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 2.5458109377033846
    best_fixed_cost: 3.7653577180586044
  - scenario: velocity_shapes
    seed: 71000
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 1.4622450546418466
    best_fixed_cost: 2.207026879405364
  - scenario: velocity_shapes
    seed: 71001
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 9.19087628030057
    best_fixed_cost: 12.816887974746596
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.0047819692775282925
    best_fixed_cost: 0.008920923677765591
  - scenario: velocity_shapes
    seed: 71003
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 14.644815848498972
    best_fixed_cost: 15.359893877625177
  - scenario: velocity_shapes
    seed: 71004
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.6766820451985183
    best_fixed_cost: 2.4303453577986796
  - scenario: velocity_shapes
    seed: 71005
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 1.7612434060830007
    best_fixed_cost: 2.052065177112995
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.41018255367775713
    best_fixed_cost: 0.4438224752555382
  - scenario: velocity_shapes
    seed: 71007
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 54.364912420619206
    best_fixed_cost: 68.36798368092134
  - scenario: velocity_shapes
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.005106344231570092
    best_fixed_cost: 0.005106344231570092
  - scenario: velocity_shapes
    seed: 71009
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.013712687171392145
    best_fixed_cost: 0.5032878212453589
  - scenario: velocity_shapes
    seed: 71010
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 2.265765544613847
    best_fixed_cost: 2.2718766572713807
  - scenario: velocity_shapes
    seed: 71011
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.4207789542816003
    best_fixed_cost: 3.698025706155371
  - scenario: velocity_shapes
    seed: 71012
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 24.1420113971425
    best_fixed_cost: 24.16412671890243
  - scenario: velocity_shapes
    seed: 71013
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 34.582785989958985
    best_fixed_cost: 37.07491624814405
  - scenario: velocity_shapes
    seed: 71014
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.04412457413258616
    best_fixed_cost: 0.7582552262429294
  - scenario: velocity_shapes
    seed: 71015
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 1.3742904829623002
    best_fixed_cost: 2.489913485094875
  - scenario: velocity_shapes
    seed: 71016
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.3133401256978412
    best_fixed_cost: 0.5172150209197888
  - scenario: velocity_shapes
    seed: 71017
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003579539952874839
    best_fixed_cost: 0.003579539952874839
  - scenario: velocity_shapes
    seed: 71018
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.1028086480704724
    best_fixed_cost: 2.4496330991347395
  - scenario: velocity_shapes
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.6601683795
    total_cost: 0.0029827700180085925
    best_fixed_cost: 0.0030153136255695575
  - scenario: velocity_shapes
    seed: 71020
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 22.420265595283286
    best_fixed_cost: 22.943151710218697
  - scenario: velocity_shapes
    seed: 71021
    m_c: 1.0
    b_c: 100000.0
    total_cost: 4.888040111670172
    best_fixed_cost: 4.888040111670172
  - scenario: velocity_shapes
    seed: 71022
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 0.21786177462441703
    best_fixed_cost: 0.22407149316903838
  - scenario: velocity_shapes
    seed: 71023
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.003980351493516954
    best_fixed_cost: 0.003980351493516954
  - scenario: velocity_shapes
    seed: 71024
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.7587508742194047
    best_fixed_cost: 3.3725180503522876
  - scenario: velocity_shapes
    seed: 71025
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.3089675888428318
    best_fixed_cost: 3.153094713499992
  - scenario: velocity_shapes
    seed: 71026
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 4.825446142907042
    best_fixed_cost: 9.43403956480291
  - scenario: velocity_shapes
    seed: 71027
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 17.355015186231313
    best_fixed_cost: 17.355015186231316
  - scenario: velocity_shapes
    seed: 71028
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.014466699574711665
    best_fixed_cost: 0.18827878838787243
  - scenario: velocity_shapes
    seed: 71029
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 0.11729917896290087
    best_fixed_cost: 0.6302360140904928
  - scenario: velocity_shapes
    seed: 71030
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.15474428410897867
    best_fixed_cost: 0.27179370344886145
  - scenario: velocity_shapes
    seed: 71031
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.08563942002178514
    best_fixed_cost: 0.09118605678957216
  - scenario: fast
    seed: 71000
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 4.632318859071993
    best_fixed_cost: 4.656299977469327
  - scenario: fast
    seed: 71001
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 20.51390222502618
    best_fixed_cost: 21.056017647569163
  - scenario: fast
    seed: 71002
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.8586722296570937
    best_fixed_cost: 2.355084068969762
  - scenario: fast
    seed: 71003
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.2622227052730529
    best_fixed_cost: 0.5977752953334939
  - scenario: fast
    seed: 71004
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 2.348143069783897
    best_fixed_cost: 11.194054396159466
  - scenario: fast
    seed: 71005
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.297195769825551
    best_fixed_cost: 4.839810534920951
  - scenario: fast
    seed: 71006
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.002382229815901689
    best_fixed_cost: 0.0024889105617044065
  - scenario: fast
    seed: 71007
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.03326766300466807
    best_fixed_cost: 0.04473322561511195
  - scenario: fast
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0010675652633176664
    best_fixed_cost: 0.0010675652633176664
  - scenario: fast
    seed: 71009
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.0015544692105874806
    best_fixed_cost: 0.0023263809369580162
  - scenario: fast
    seed: 71010
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 1.9296428571440334
    best_fixed_cost: 8.210431974770628
  - scenario: fast
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.7710830730304437
    best_fixed_cost: 3.5948645328101176
  - scenario: fast
    seed: 71012
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 5.768522956007079
    best_fixed_cost: 6.026757289756555
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.2612572053670878
    best_fixed_cost: 0.6090390468214956
  - scenario: fast
    seed: 71014
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 0.11829388578627202
    best_fixed_cost: 0.22195906650028896
  - scenario: fast
    seed: 71015
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.356621377734833
    best_fixed_cost: 11.845836134097516
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.16112116516481612
    best_fixed_cost: 0.35830818751109395
  - scenario: fast
    seed: 71017
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.35089436434734517
    best_fixed_cost: 0.4237873973782792
  - scenario: fast
    seed: 71018
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.0030441559354401153
    best_fixed_cost: 0.005153500191893775
  - scenario: fast
    seed: 71019
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0009591258146070866
    best_fixed_cost: 0.0009591258146070866
  - scenario: fast
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.00464868498686724
    best_fixed_cost: 0.00464868498686724
  - scenario: fast
    seed: 71021
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.002720830307574147
    best_fixed_cost: 0.0029214260696048197
  - scenario: fast
    seed: 71022
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.35502678397164555
    best_fixed_cost: 0.355026783971646
  - scenario: fast
    seed: 71023
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.7880145275817974
    best_fixed_cost: 2.7880149439647197
  - scenario: fast
    seed: 71024
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.30874574573383984
    best_fixed_cost: 0.32124083664550085
  - scenario: fast
    seed: 71025
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.2399575304808803
    best_fixed_cost: 1.2609946683889501
  - scenario: fast
    seed: 71026
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 2.510837217407641
    best_fixed_cost: 2.7602739952583413
  - scenario: fast
    seed: 71027
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.8155799587028872
    best_fixed_cost: 1.3365191212782903
  - scenario: fast
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0014111659890692237
    best_fixed_cost: 0.0014111659890692237
  - scenario: fast
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.002013140257110053
    best_fixed_cost: 0.002013140257110053
  - scenario: fast
    seed: 71030
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 1.2452998037231182
    best_fixed_cost: 1.5975056943476567
  - scenario: fast
    seed: 71031
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.1269771841962505
    best_fixed_cost: 0.3196116754643323
  - scenario: slow_heavy
    seed: 71000
    m_c: 31622.776601683792
    b_c: 17782.794100389227
    total_cost: 0.28472010955162513
    best_fixed_cost: 0.33818162379005234
  - scenario: slow_heavy
    seed: 71001
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.7608741963620991
    best_fixed_cost: 0.8334063346989943
  - scenario: slow_heavy
    seed: 71002
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.21089071822287983
    best_fixed_cost: 0.2711591197783114
  - scenario: slow_heavy
    seed: 71003
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.466017351171074
    best_fixed_cost: 1.3178845203235412
  - scenario: slow_heavy
    seed: 71004
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 1.271546676104354
    best_fixed_cost: 1.304968670762665
  - scenario: slow_heavy
    seed: 71005
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.3859257818418609
    best_fixed_cost: 0.38608572186550383
  - scenario: slow_heavy
    seed: 71006
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.6946669527121672
    best_fixed_cost: 2.1592875788617754
  - scenario: slow_heavy
    seed: 71007
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.02475401972073178
    best_fixed_cost: 0.02475401972073178
  - scenario: slow_heavy
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0320468150905492
    best_fixed_cost: 0.0320468150905492
  - scenario: slow_heavy
    seed: 71009
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.19037138518846186
    best_fixed_cost: 0.2879233096724453
  - scenario: slow_heavy
    seed: 71010
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.5923883375047808
    best_fixed_cost: 0.6022208211799941
  - scenario: slow_heavy
    seed: 71011
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.9480348781626977
    best_fixed_cost: 0.9903189817775138
  - scenario: slow_heavy
    seed: 71012
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.7756655950216547
    best_fixed_cost: 0.7810492976561773
  - scenario: slow_heavy
    seed: 71013
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.05127931940376326
    best_fixed_cost: 0.05222915081891234
  - scenario: slow_heavy
    seed: 71014
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 2.6776747826882215
    best_fixed_cost: 6.409809624227254
  - scenario: slow_heavy
    seed: 71015
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.4600719799009648
    best_fixed_cost: 0.4702455772741185
  - scenario: slow_heavy
    seed: 71016
    m_c: 1000.0
    b_c: 1000.0
    total_cost: 0.07660444673208815
    best_fixed_cost: 0.1031938470607616
  - scenario: slow_heavy
    seed: 71017
    m_c: 31622.776601683792
    b_c: 5623.413251903491
    total_cost: 0.04834188854671522
    best_fixed_cost: 0.06345646231264422
  - scenario: slow_heavy
    seed: 71018
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.9455352808398207
    best_fixed_cost: 3.483801270157691
  - scenario: slow_heavy
    seed: 71019
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.09895925328143422
    best_fixed_cost: 0.37027977280644025
  - scenario: slow_heavy
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.04397929328630739
    best_fixed_cost: 0.04397929328630739
  - scenario: slow_heavy
    seed: 71021
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 1.4568250211620706
    best_fixed_cost: 2.6255113810874455
  - scenario: slow_heavy
    seed: 71022
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 0.25878597621716676
    best_fixed_cost: 0.4589842438705008
  - scenario: slow_heavy
    seed: 71023
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.1395524198788623
    best_fixed_cost: 0.1661075502229727
  - scenario: slow_heavy
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.06143486621501894
    best_fixed_cost: 0.07714326205235761
  - scenario: slow_heavy
    seed: 71025
    m_c: 316.22776601683796
    b_c: 316227.7660168379
    total_cost: 0.10947158042123374
    best_fixed_cost: 0.11320219913186068
  - scenario: slow_heavy
    seed: 71026
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 2.255387191935857
    best_fixed_cost: 6.124457973996664
  - scenario: slow_heavy
    seed: 71027
    m_c: 1.0
    b_c: 316227.7660168379
    total_cost: 1.0877717851909814
    best_fixed_cost: 1.2856924611030613
  - scenario: slow_heavy
    seed: 71028
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.027004558688267614
    best_fixed_cost: 0.027004558688267614
  - scenario: slow_heavy
    seed: 71029
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.0443249312824923
    best_fixed_cost: 0.0443249312824923
  - scenario: slow_heavy
    seed: 71030
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 0.7022133144778995
    best_fixed_cost: 1.5902287466176046
  - scenario: slow_heavy
    seed: 71031
    m_c: 1000.0
    b_c: 1778.2794100389228
    total_cost: 0.03820978803045931
    best_fixed_cost: 0.047839691217388736
  - scenario: slow_light
    seed: 71000
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.10052306835401228
    best_fixed_cost: 3.0970274773214044
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.03700392726258348
    best_fixed_cost: 2.419479336342973
  - scenario: slow_light
    seed: 71002
    m_c: 316.22776601683796
    b_c: 3162277.6601683795
    total_cost: 0.07427518290370191
    best_fixed_cost: 0.6188952605338288
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.06399648994188596
    best_fixed_cost: 0.10574399462652506
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.09692885281790006
    best_fixed_cost: 3.3858806013396356
  - scenario: slow_light
    seed: 71005
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.07873560834476104
    best_fixed_cost: 0.15887274828401005
  - scenario: slow_light
    seed: 71006
    m_c: 100.0
    b_c: 3162277.6601683795
    total_cost: 0.051736900046602405
    best_fixed_cost: 0.898366733506174
  - scenario: slow_light
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 0.03034225228431084
    best_fixed_cost: 1.0975715505909198
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.037474717296721305
    best_fixed_cost: 2.22995456544422
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.07484449547815963
    best_fixed_cost: 7.424870524691833
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.13128575244274862
    best_fixed_cost: 0.13402011718235513
  - scenario: slow_light
    seed: 71011
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.19005878933761294
    best_fixed_cost: 4.370126832650873
  - scenario: slow_light
    seed: 71012
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.0356329874035724
    best_fixed_cost: 1.4801619771347891
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.0380715450890474
    best_fixed_cost: 0.41350283744842553
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.10342727359620872
    best_fixed_cost: 2.810440531745739
  - scenario: slow_light
    seed: 71015
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.09003113205794586
    best_fixed_cost: 0.37475715327999054
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.10691946235625299
    best_fixed_cost: 2.6371392027997955
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.06403013300952591
    best_fixed_cost: 0.9911995624349668
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.06160324258161609
    best_fixed_cost: 0.7353594770817683
  - scenario: slow_light
    seed: 71019
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 0.03811842165724656
    best_fixed_cost: 0.17286611057640716
  - scenario: slow_light
    seed: 71020
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.051887978167642776
    best_fixed_cost: 0.40058321305371064
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.043252078709160424
    best_fixed_cost: 0.6823290435643392
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.040412119734348176
    best_fixed_cost: 1.6504360338129127
  - scenario: slow_light
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.05051378337680176
    best_fixed_cost: 2.859143642016254
  - scenario: slow_light
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.03491916255866677
    best_fixed_cost: 5.564910910080911
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.03872814470652588
    best_fixed_cost: 0.039441846904421624
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.07553841074554185
    best_fixed_cost: 3.305888327154135
  - scenario: slow_light
    seed: 71027
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.0766768842621644
    best_fixed_cost: 6.419004710065729
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.050447173817710425
    best_fixed_cost: 5.603355300137091
  - scenario: slow_light
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 0.07598514572802512
    best_fixed_cost: 2.5832556316469524
  - scenario: slow_light
    seed: 71030
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.1590270491780326
    best_fixed_cost: 5.764033861696013
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.061415757150106984
    best_fixed_cost: 1.610296204919996
  - scenario: plant_spread
    seed: 71000
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 36.721723635698886
    best_fixed_cost: 42.56485311052987
  - scenario: plant_spread
    seed: 71001
    m_c: 1.0
    b_c: 1000000.0
    total_cost: 84.80762567912801
    best_fixed_cost: 160.33288939651584
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.04553703745697181
    best_fixed_cost: 0.106074962011683
  - scenario: plant_spread
    seed: 71003
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 12.833169114123846
    best_fixed_cost: 15.08570145717422
  - scenario: plant_spread
    seed: 71004
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 36.042423271066696
    best_fixed_cost: 37.678918440326875
  - scenario: plant_spread
    seed: 71005
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.5383706503369681
    best_fixed_cost: 0.5881404721120609
  - scenario: plant_spread
    seed: 71006
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.2724881571988137
    best_fixed_cost: 0.3967125360084179
  - scenario: plant_spread
    seed: 71007
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 1.5381062896878768
    best_fixed_cost: 1.7632744832865628
  - scenario: plant_spread
    seed: 71008
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 1.601895464058465
    best_fixed_cost: 1.6054340890858636
  - scenario: plant_spread
    seed: 71009
    m_c: 3162.2776601683795
    b_c: 100.0
    total_cost: 0.46651534416174895
    best_fixed_cost: 0.8398102299012362
  - scenario: plant_spread
    seed: 71010
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 4.181485560668864
    best_fixed_cost: 7.494339766498389
  - scenario: plant_spread
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.517768067455707
    best_fixed_cost: 9.303168134960751
  - scenario: plant_spread
    seed: 71012
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 22.09254873119372
    best_fixed_cost: 22.872175266309046
  - scenario: plant_spread
    seed: 71013
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 7.0112397299276425
    best_fixed_cost: 7.519446648047931
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.23406872275481153
    best_fixed_cost: 0.3235934010199691
  - scenario: plant_spread
    seed: 71015
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 7.44666728770616
    best_fixed_cost: 13.16483783519483
  - scenario: plant_spread
    seed: 71016
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.7311201621426262
    best_fixed_cost: 0.7477291034457856
  - scenario: plant_spread
    seed: 71017
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 2.267927410744162
    best_fixed_cost: 2.5581112325053463
  - scenario: plant_spread
    seed: 71018
    m_c: 316.22776601683796
    b_c: 562341.3251903491
    total_cost: 23.47073005236631
    best_fixed_cost: 30.920864019649944
  - scenario: plant_spread
    seed: 71019
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.13580717886324054
    best_fixed_cost: 0.18662856620038548
  - scenario: plant_spread
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.1104297694116575
    best_fixed_cost: 0.1104297694116575
  - scenario: plant_spread
    seed: 71021
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 7.7186219137023455
    best_fixed_cost: 8.3450147685357
  - scenario: plant_spread
    seed: 71022
    m_c: 1.0
    b_c: 100000.0
    total_cost: 18.221910577465003
    best_fixed_cost: 18.221910577465003
  - scenario: plant_spread
    seed: 71023
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 32.76729855785111
    best_fixed_cost: 35.01061501689341
  - scenario: plant_spread
    seed: 71024
    m_c: 1.0
    b_c: 100000.0
    total_cost: 8.858835904930617
    best_fixed_cost: 8.858835904930617
  - scenario: plant_spread
    seed: 71025
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 12.368191733833708
    best_fixed_cost: 13.62029993610748
  - scenario: plant_spread
    seed: 71026
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 4.4568748928361455
    best_fixed_cost: 16.567904648279693
  - scenario: plant_spread
    seed: 71027
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 13.007577004896808
    best_fixed_cost: 13.676704558560761
  - scenario: plant_spread
    seed: 71028
    m_c: 1.0
    b_c: 10000.0
    total_cost: 0.6692283748553616
    best_fixed_cost: 2.355049878668131
  - scenario: plant_spread
    seed: 71029
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.2423014673550878
    best_fixed_cost: 1.6411260585442653
  - scenario: plant_spread
    seed: 71030
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.6148682585948538
    best_fixed_cost: 1.959279354478405
  - scenario: plant_spread
    seed: 71031
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.8157887541094486
    best_fixed_cost: 2.4033073395869935
  - scenario: noise_x2
    seed: 71000
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 28.613975362874775
    best_fixed_cost: 29.761988695673406
  - scenario: noise_x2
    seed: 71001
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 85.51392603231832
    best_fixed_cost: 179.39550997669917
  - scenario: noise_x2
    seed: 71002
    m_c: 316.22776601683796
    b_c: 100000.0
    total_cost: 0.012801355619783406
    best_fixed_cost: 0.01281234843415116
  - scenario: noise_x2
    seed: 71003
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 18.94632998469634
    best_fixed_cost: 23.33429832957718
  - scenario: noise_x2
    seed: 71004
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 47.275906072338046
    best_fixed_cost: 52.0403101583689
  - scenario: noise_x2
    seed: 71005
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.18259867397557628
    best_fixed_cost: 0.28600669474378587
  - scenario: noise_x2
    seed: 71006
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.5196841622723932
    best_fixed_cost: 0.7086333151248592
  - scenario: noise_x2
    seed: 71007
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.2430270708089445
    best_fixed_cost: 0.24308239625341013
  - scenario: noise_x2
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.012929405898500862
    best_fixed_cost: 0.012929405898500862
  - scenario: noise_x2
    seed: 71009
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.034525488020347134
    best_fixed_cost: 0.28011891268409805
  - scenario: noise_x2
    seed: 71010
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 3.4683793134674574
    best_fixed_cost: 5.918432526714479
  - scenario: noise_x2
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 4.67998451853636
    best_fixed_cost: 9.84237101407364
  - scenario: noise_x2
    seed: 71012
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 22.142473846359188
    best_fixed_cost: 22.940281861751224
  - scenario: noise_x2
    seed: 71013
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 9.868055312845957
    best_fixed_cost: 9.897027658885076
  - scenario: noise_x2
    seed: 71014
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.09698708327064325
    best_fixed_cost: 0.6654337024088285
  - scenario: noise_x2
    seed: 71015
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 6.618697448467516
    best_fixed_cost: 8.914967374732603
  - scenario: noise_x2
    seed: 71016
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.24166996281478323
    best_fixed_cost: 0.24187944527272426
  - scenario: noise_x2
    seed: 71017
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.8670766977279531
    best_fixed_cost: 2.006651797639852
  - scenario: noise_x2
    seed: 71018
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 31.258150880803086
    best_fixed_cost: 42.392973779522876
  - scenario: noise_x2
    seed: 71019
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 0.021745071530066485
    best_fixed_cost: 0.021745071530066527
  - scenario: noise_x2
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.015706130424369556
    best_fixed_cost: 0.015706130424369556
  - scenario: noise_x2
    seed: 71021
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 5.029036581880801
    best_fixed_cost: 5.171474156365717
  - scenario: noise_x2
    seed: 71022
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 19.87074614090351
    best_fixed_cost: 20.158441587110396
  - scenario: noise_x2
    seed: 71023
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 19.38084130191503
    best_fixed_cost: 20.0537776834847
  - scenario: noise_x2
    seed: 71024
    m_c: 10.0
    b_c: 100000.0
    total_cost: 6.981088199720611
    best_fixed_cost: 6.981089469835738
  - scenario: noise_x2
    seed: 71025
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 6.500374065343793
    best_fixed_cost: 6.653092551494863
  - scenario: noise_x2
    seed: 71026
    m_c: 100.0
    b_c: 10000.0
    total_cost: 5.151100772532324
    best_fixed_cost: 19.045357924393315
  - scenario: noise_x2
    seed: 71027
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 20.431485910999303
    best_fixed_cost: 21.40558439333148
  - scenario: noise_x2
    seed: 71028
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 1.1465536102493914
    best_fixed_cost: 2.806408142052393
  - scenario: noise_x2
    seed: 71029
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.20523626590637117
    best_fixed_cost: 0.5286863820345852
  - scenario: noise_x2
    seed: 71030
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 0.6437696257490525
    best_fixed_cost: 0.8735202387167215
  - scenario: noise_x2
    seed: 71031
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.4345116615087577
    best_fixed_cost: 0.5319339303571384
  - scenario: disturbances
    seed: 71000
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 28.813469546370726
    best_fixed_cost: 29.80211628889952
  - scenario: disturbances
    seed: 71001
    m_c: 316.22776601683796
    b_c: 1778279.410038923
    total_cost: 85.54852755709054
    best_fixed_cost: 179.39396901963792
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.04182183670802277
    best_fixed_cost: 0.058775951779627994
  - scenario: disturbances
    seed: 71003
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 19.049278188721217
    best_fixed_cost: 23.47282625045001
  - scenario: disturbances
    seed: 71004
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 48.080987045620176
    best_fixed_cost: 51.06676195316649
  - scenario: disturbances
    seed: 71005
    m_c: 316.22776601683796
    b_c: 177827.94100389228
    total_cost: 0.7215228487511602
    best_fixed_cost: 0.7384283385937824
  - scenario: disturbances
    seed: 71006
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.6797132948163336
    best_fixed_cost: 1.1398657618966397
  - scenario: disturbances
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.7209439985805894
    best_fixed_cost: 0.7715835558329526
  - scenario: disturbances
    seed: 71008
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.14538140266934144
    best_fixed_cost: 0.14538140266934144
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.5618598282102594
    best_fixed_cost: 0.5618930147557064
  - scenario: disturbances
    seed: 71010
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 3.883829964767891
    best_fixed_cost: 11.151505209221742
  - scenario: disturbances
    seed: 71011
    m_c: 100.0
    b_c: 10000.0
    total_cost: 3.6395872860618277
    best_fixed_cost: 7.189076191806251
  - scenario: disturbances
    seed: 71012
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 22.17073797631994
    best_fixed_cost: 22.81423348287339
  - scenario: disturbances
    seed: 71013
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 9.859816166462611
    best_fixed_cost: 9.890011756252564
  - scenario: disturbances
    seed: 71014
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 0.1317098319131591
    best_fixed_cost: 0.32427812623927565
  - scenario: disturbances
    seed: 71015
    m_c: 100.0
    b_c: 10000.0
    total_cost: 7.132381905074155
    best_fixed_cost: 11.691714617992867
  - scenario: disturbances
    seed: 71016
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.32019409515802355
    best_fixed_cost: 0.4361624840081916
  - scenario: disturbances
    seed: 71017
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 1.854226637762301
    best_fixed_cost: 2.0031608876372604
  - scenario: disturbances
    seed: 71018
    m_c: 1.0
    b_c: 562341.3251903491
    total_cost: 32.66027049120953
    best_fixed_cost: 42.55356377373298
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.06682700322011823
    best_fixed_cost: 0.08583195514749506
  - scenario: disturbances
    seed: 71020
    m_c: 1.0
    b_c: 100.0
    total_cost: 0.11218476290529966
    best_fixed_cost: 0.11218476290529966
  - scenario: disturbances
    seed: 71021
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 5.064543622905596
    best_fixed_cost: 5.152247121424475
  - scenario: disturbances
    seed: 71022
    m_c: 10.0
    b_c: 100000.0
    total_cost: 19.778896910824244
    best_fixed_cost: 19.778975810782693
  - scenario: disturbances
    seed: 71023
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 19.383366374074072
    best_fixed_cost: 20.05167054533359
  - scenario: disturbances
    seed: 71024
    m_c: 3.1622776601683795
    b_c: 100000.0
    total_cost: 6.9332646317230795
    best_fixed_cost: 6.933264631723084
  - scenario: disturbances
    seed: 71025
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 6.5468281729437505
    best_fixed_cost: 6.719486576367912
  - scenario: disturbances
    seed: 71026
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 4.8621246175399175
    best_fixed_cost: 11.795923195603393
  - scenario: disturbances
    seed: 71027
    m_c: 1.0
    b_c: 177827.94100389228
    total_cost: 20.44446022884379
    best_fixed_cost: 21.47211127842671
  - scenario: disturbances
    seed: 71028
    m_c: 1.0
    b_c: 56234.13251903491
    total_cost: 0.6305391325441182
    best_fixed_cost: 0.7722351298767869
  - scenario: disturbances
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.8191003416490759
    best_fixed_cost: 0.9373740265780848
  - scenario: disturbances
    seed: 71030
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.711203430753225
    best_fixed_cost: 1.1224037921802363
  - scenario: disturbances
    seed: 71031
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.5107069039430714
    best_fixed_cost: 0.62627291862784
  open: true
