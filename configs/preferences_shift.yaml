# oracle_const and best_fixed per preference on the shift suite; open: oracle_const <= 0.85 x best_fixed.
# One run of the 11 x 25 constant grid serves every preference (the weights do not change an episode).
# Produced by: python -m hydro_env.tools.preferences --suite shift --out configs/preferences_shift.yaml (3674 s wall).
command: python -m hydro_env.tools.preferences --suite shift --out configs/preferences_shift.yaml
suite: shift
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: bounded
  sensor_noise: true
preferences: [0.1, 0.25, 0.5, 0.75, 0.9]
per_preference:
- preference: 0.1
  oracle_const: 1.6129417639152486
  best_fixed: 1.6635687152943917
  ratio: 0.9695672616864618
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.3714022921588709
    best_fixed_cost: 0.3749650728244599
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.17420148909278677
    best_fixed_cost: 0.174739115295055
  - scenario: load_ramps
    seed: 71002
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 1.2410919200601107
    best_fixed_cost: 1.2414000039095898
  - scenario: load_ramps
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.133928114510325
    best_fixed_cost: 0.1432384794736313
  - scenario: load_ramps
    seed: 71004
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.3054858999068437
    best_fixed_cost: 2.3259129262721463
  - scenario: load_ramps
    seed: 71005
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.9395022340884178
    best_fixed_cost: 0.9404990653809391
  - scenario: load_ramps
    seed: 71006
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.02839583776874239
    best_fixed_cost: 0.028485509821569326
  - scenario: load_ramps
    seed: 71007
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.5154958139964156
    best_fixed_cost: 2.5154958139964156
  - scenario: load_ramps
    seed: 71008
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.27395442086243893
    best_fixed_cost: 0.3144407464717899
  - scenario: load_ramps
    seed: 71009
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.4189498489423675
    best_fixed_cost: 3.4190971098976672
  - scenario: load_ramps
    seed: 71010
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.442409499457141
    best_fixed_cost: 2.443751332005663
  - scenario: load_ramps
    seed: 71011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.1394889089335685
    best_fixed_cost: 2.1394889089335685
  - scenario: load_ramps
    seed: 71012
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.9232542915616944
    best_fixed_cost: 1.923308297370379
  - scenario: load_ramps
    seed: 71013
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.7028525050845458
    best_fixed_cost: 2.702860714658499
  - scenario: load_ramps
    seed: 71014
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.2225821445054645
    best_fixed_cost: 2.2225821445054645
  - scenario: load_ramps
    seed: 71015
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.0636604168281014
    best_fixed_cost: 2.0637516510897553
  - scenario: load_ramps
    seed: 71016
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.6793446718212185
    best_fixed_cost: 0.6936435453166351
  - scenario: load_ramps
    seed: 71017
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 1.062746660693033
    best_fixed_cost: 1.0748824069615892
  - scenario: load_ramps
    seed: 71018
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.5015306321596262
    best_fixed_cost: 1.5107856172210619
  - scenario: load_ramps
    seed: 71019
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.1467794829496474
    best_fixed_cost: 2.146811879921672
  - scenario: load_ramps
    seed: 71020
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.3333604446954714
    best_fixed_cost: 0.36130626738688953
  - scenario: load_ramps
    seed: 71021
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 1.3289637536200198
    best_fixed_cost: 1.3787139095109475
  - scenario: load_ramps
    seed: 71022
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.12682634267578752
    best_fixed_cost: 0.12724925842664564
  - scenario: load_ramps
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.901958116162868
    best_fixed_cost: 2.901958116162868
  - scenario: load_ramps
    seed: 71024
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.2902787682259265
    best_fixed_cost: 1.4089784656345459
  - scenario: load_ramps
    seed: 71025
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.4814412983247902
    best_fixed_cost: 1.4834202211727887
  - scenario: load_ramps
    seed: 71026
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.2418801846236796
    best_fixed_cost: 2.2419480276133945
  - scenario: load_ramps
    seed: 71027
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.4733763195389917
    best_fixed_cost: 1.473581031709044
  - scenario: load_ramps
    seed: 71028
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 3.151883242257383
    best_fixed_cost: 3.1536533904160295
  - scenario: load_ramps
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.36615152999884676
    best_fixed_cost: 0.37684685448334987
  - scenario: load_ramps
    seed: 71030
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.5604941668768677
    best_fixed_cost: 3.5605852650956287
  - scenario: load_ramps
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.069101933607139
    best_fixed_cost: 3.069101933607139
  - scenario: chirps
    seed: 71000
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.6321812973810258
    best_fixed_cost: 0.6407280590145653
  - scenario: chirps
    seed: 71001
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.2054565595416876
    best_fixed_cost: 0.2060457018222247
  - scenario: chirps
    seed: 71002
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.4007942076108488
    best_fixed_cost: 1.4148462970153877
  - scenario: chirps
    seed: 71003
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.464613750932469
    best_fixed_cost: 2.4805108583205677
  - scenario: chirps
    seed: 71004
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.3929683425495853
    best_fixed_cost: 1.3930894936757963
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2533933462952267
    best_fixed_cost: 0.2533933462952267
  - scenario: chirps
    seed: 71006
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.2547523261201867
    best_fixed_cost: 0.28205105677404985
  - scenario: chirps
    seed: 71007
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.0322422467599606
    best_fixed_cost: 1.0577701422340915
  - scenario: chirps
    seed: 71008
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 2.980645996282815
    best_fixed_cost: 2.9942837055672378
  - scenario: chirps
    seed: 71009
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.8886755349550378
    best_fixed_cost: 0.8909280559886934
  - scenario: chirps
    seed: 71010
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.6748888544534514
    best_fixed_cost: 0.7292325327187209
  - scenario: chirps
    seed: 71011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.5007416049590847
    best_fixed_cost: 2.5007416049590847
  - scenario: chirps
    seed: 71012
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.8434558751126896
    best_fixed_cost: 0.843490750233042
  - scenario: chirps
    seed: 71013
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.20497344526458877
    best_fixed_cost: 0.2422281328225834
  - scenario: chirps
    seed: 71014
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.279793231140687
    best_fixed_cost: 4.279937923341087
  - scenario: chirps
    seed: 71015
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.9846533857233815
    best_fixed_cost: 2.98471300346194
  - scenario: chirps
    seed: 71016
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.2497530443564782
    best_fixed_cost: 1.2886502417406422
  - scenario: chirps
    seed: 71017
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.6400851301505652
    best_fixed_cost: 1.64898731973651
  - scenario: chirps
    seed: 71018
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.1315937081256129
    best_fixed_cost: 1.1316288174446447
  - scenario: chirps
    seed: 71019
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 2.4534571018347973
    best_fixed_cost: 2.525014008441879
  - scenario: chirps
    seed: 71020
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.6715822260693141
    best_fixed_cost: 0.6848888967054433
  - scenario: chirps
    seed: 71021
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 2.00639170597877
    best_fixed_cost: 2.0374124386700956
  - scenario: chirps
    seed: 71022
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.020140621324166698
    best_fixed_cost: 0.020654236052199727
  - scenario: chirps
    seed: 71023
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.5895648934887489
    best_fixed_cost: 0.5921257853849523
  - scenario: chirps
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.7297285250207615
    best_fixed_cost: 0.7523066446292124
  - scenario: chirps
    seed: 71025
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.8310510454909767
    best_fixed_cost: 1.8310690413254274
  - scenario: chirps
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.0026961553223237
    best_fixed_cost: 3.0027364947708737
  - scenario: chirps
    seed: 71027
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 2.237550982526422
    best_fixed_cost: 2.246128729685392
  - scenario: chirps
    seed: 71028
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.12572813379339043
    best_fixed_cost: 0.12593823802533383
  - scenario: chirps
    seed: 71029
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.3907160371855447
    best_fixed_cost: 0.3958060565534044
  - scenario: chirps
    seed: 71030
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.6808669847449877
    best_fixed_cost: 2.681169668565116
  - scenario: chirps
    seed: 71031
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.9780089011876707
    best_fixed_cost: 1.9918500696269406
  - scenario: step_sequences
    seed: 71000
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.498213560316683
    best_fixed_cost: 2.4982480441896207
  - scenario: step_sequences
    seed: 71001
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.1496834367771123
    best_fixed_cost: 2.1498490607519205
  - scenario: step_sequences
    seed: 71002
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.3095041755806087
    best_fixed_cost: 3.3097080190813872
  - scenario: step_sequences
    seed: 71003
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.169498606815942
    best_fixed_cost: 3.1697625885607223
  - scenario: step_sequences
    seed: 71004
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 1.7246452502001648
    best_fixed_cost: 1.7269541743932166
  - scenario: step_sequences
    seed: 71005
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.164387146352824
    best_fixed_cost: 2.164559653662301
  - scenario: step_sequences
    seed: 71006
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 2.0534055306802026
    best_fixed_cost: 2.055623936862422
  - scenario: step_sequences
    seed: 71007
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.6537013105765408
    best_fixed_cost: 1.65371034951117
  - scenario: step_sequences
    seed: 71008
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.8553977654050025
    best_fixed_cost: 2.8554460275453994
  - scenario: step_sequences
    seed: 71009
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.647227412095434
    best_fixed_cost: 3.6474812722914525
  - scenario: step_sequences
    seed: 71010
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 1.593502456264124
    best_fixed_cost: 1.596965629431839
  - scenario: step_sequences
    seed: 71011
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.3819659610514345
    best_fixed_cost: 3.381983459314505
  - scenario: step_sequences
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.691279202707172
    best_fixed_cost: 3.6915149897650585
  - scenario: step_sequences
    seed: 71013
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.5462842050312604
    best_fixed_cost: 1.5526467423053771
  - scenario: step_sequences
    seed: 71014
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 2.6183390879283612
    best_fixed_cost: 2.635140756036214
  - scenario: step_sequences
    seed: 71015
    m_c: 1000.0
    b_c: 10000000.0
    total_cost: 1.4283798900868947
    best_fixed_cost: 1.462302247091195
  - scenario: step_sequences
    seed: 71016
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.5062596270256392
    best_fixed_cost: 1.517230573547318
  - scenario: step_sequences
    seed: 71017
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.4423412576477168
    best_fixed_cost: 1.4550234117224696
  - scenario: step_sequences
    seed: 71018
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 3.365232869288524
    best_fixed_cost: 3.3848281772950477
  - scenario: step_sequences
    seed: 71019
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 1.2586678294314195
    best_fixed_cost: 1.2667847391782323
  - scenario: step_sequences
    seed: 71020
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.128550337121723
    best_fixed_cost: 1.1311760369180257
  - scenario: step_sequences
    seed: 71021
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.8052486937128709
    best_fixed_cost: 0.8086542673404151
  - scenario: step_sequences
    seed: 71022
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.809253969710705
    best_fixed_cost: 2.809253969710705
  - scenario: step_sequences
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.714751974766186
    best_fixed_cost: 2.714751974766186
  - scenario: step_sequences
    seed: 71024
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 2.7444623589767154
    best_fixed_cost: 2.749366930715861
  - scenario: step_sequences
    seed: 71025
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.5451644489339715
    best_fixed_cost: 1.5782744157074764
  - scenario: step_sequences
    seed: 71026
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.947898367148167
    best_fixed_cost: 2.970683482060274
  - scenario: step_sequences
    seed: 71027
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 1.6006070730310074
    best_fixed_cost: 1.6041387096955484
  - scenario: step_sequences
    seed: 71028
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 1.8952039995198138
    best_fixed_cost: 1.8972760022152453
  - scenario: step_sequences
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 4.0747416993587215
    best_fixed_cost: 4.074902878507035
  - scenario: step_sequences
    seed: 71030
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.4244826036058478
    best_fixed_cost: 3.4247668859327303
  - scenario: step_sequences
    seed: 71031
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.7042621526179147
    best_fixed_cost: 2.70428765983289
  - scenario: velocity_shapes
    seed: 71000
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.608745327107237
    best_fixed_cost: 1.6099509430887133
  - scenario: velocity_shapes
    seed: 71001
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 2.609010160239671
    best_fixed_cost: 2.618436849370384
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.041908170314071375
    best_fixed_cost: 0.04198536944054666
  - scenario: velocity_shapes
    seed: 71003
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.4316968734552775
    best_fixed_cost: 1.4316968734552775
  - scenario: velocity_shapes
    seed: 71004
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.4840410686457947
    best_fixed_cost: 0.4856979306089865
  - scenario: velocity_shapes
    seed: 71005
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.42051488099627
    best_fixed_cost: 0.42147646166268915
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 3162277.660168379
    total_cost: 0.4091649309993655
    best_fixed_cost: 0.4266573982019835
  - scenario: velocity_shapes
    seed: 71007
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.868563771060624
    best_fixed_cost: 2.868574273135011
  - scenario: velocity_shapes
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.04557714741918375
    best_fixed_cost: 0.04558808075264424
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.114877460348869
    best_fixed_cost: 0.11512039144962018
  - scenario: velocity_shapes
    seed: 71010
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.8146723428990277
    best_fixed_cost: 0.8250278573638418
  - scenario: velocity_shapes
    seed: 71011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.6181083521958401
    best_fixed_cost: 1.6181083521958401
  - scenario: velocity_shapes
    seed: 71012
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.271129637838075
    best_fixed_cost: 3.271254228813656
  - scenario: velocity_shapes
    seed: 71013
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.011573811493372
    best_fixed_cost: 3.0116685524286333
  - scenario: velocity_shapes
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.2603094613070446
    best_fixed_cost: 0.26061717901311965
  - scenario: velocity_shapes
    seed: 71015
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 2.5681330004549565
    best_fixed_cost: 2.6298520811195703
  - scenario: velocity_shapes
    seed: 71016
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.5801637360976853
    best_fixed_cost: 0.7808490869434496
  - scenario: velocity_shapes
    seed: 71017
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03196446294220488
    best_fixed_cost: 0.031975396275665376
  - scenario: velocity_shapes
    seed: 71018
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.736977634459715
    best_fixed_cost: 1.7622197376924327
  - scenario: velocity_shapes
    seed: 71019
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.026746613644453285
    best_fixed_cost: 0.026774578840084603
  - scenario: velocity_shapes
    seed: 71020
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 2.4268508105684186
    best_fixed_cost: 2.4268786523069923
  - scenario: velocity_shapes
    seed: 71021
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.214728811907817
    best_fixed_cost: 1.2168779321258387
  - scenario: velocity_shapes
    seed: 71022
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.2656517461955719
    best_fixed_cost: 0.27183953052860654
  - scenario: velocity_shapes
    seed: 71023
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03567263672916164
    best_fixed_cost: 0.035683570062622134
  - scenario: velocity_shapes
    seed: 71024
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.922618569409959
    best_fixed_cost: 2.9230735027357713
  - scenario: velocity_shapes
    seed: 71025
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.5831307369428687
    best_fixed_cost: 1.5960327922208901
  - scenario: velocity_shapes
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.7669777399433912
    best_fixed_cost: 2.7670155821914184
  - scenario: velocity_shapes
    seed: 71027
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.8773608014960175
    best_fixed_cost: 2.877370328724768
  - scenario: velocity_shapes
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.1282546526186132
    best_fixed_cost: 0.12828923164200826
  - scenario: velocity_shapes
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.10021034660493862
    best_fixed_cost: 0.10034432820588386
  - scenario: velocity_shapes
    seed: 71030
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.19356123906227837
    best_fixed_cost: 0.19415707016851627
  - scenario: velocity_shapes
    seed: 71031
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.14212994939789475
    best_fixed_cost: 0.1440330864187941
  - scenario: fast
    seed: 71000
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.571727492172639
    best_fixed_cost: 1.5733156884294137
  - scenario: fast
    seed: 71001
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.3801938061089443
    best_fixed_cost: 2.380195446244741
  - scenario: fast
    seed: 71002
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.9923024359874861
    best_fixed_cost: 2.02323472500324
  - scenario: fast
    seed: 71003
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.7618167027007955
    best_fixed_cost: 0.8853661138390597
  - scenario: fast
    seed: 71004
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 2.348399602412278
    best_fixed_cost: 2.3486242533534343
  - scenario: fast
    seed: 71005
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 1.4315980960084835
    best_fixed_cost: 1.4343375129866485
  - scenario: fast
    seed: 71006
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.01971887410085112
    best_fixed_cost: 0.019852045221864248
  - scenario: fast
    seed: 71007
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.09287831960113306
    best_fixed_cost: 0.13221315655353466
  - scenario: fast
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.00958225522644613
    best_fixed_cost: 0.009602755226684549
  - scenario: fast
    seed: 71009
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.0139230376808584
    best_fixed_cost: 0.013994451918623543
  - scenario: fast
    seed: 71010
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 2.476850213295597
    best_fixed_cost: 2.476966680853699
  - scenario: fast
    seed: 71011
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.223045986038354
    best_fixed_cost: 2.2270939995873413
  - scenario: fast
    seed: 71012
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 2.1829446912660475
    best_fixed_cost: 2.1905368460146084
  - scenario: fast
    seed: 71013
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.77625091708249
    best_fixed_cost: 1.0349431525062074
  - scenario: fast
    seed: 71014
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.11853249306824097
    best_fixed_cost: 0.1382466262995868
  - scenario: fast
    seed: 71015
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.0284272835793065
    best_fixed_cost: 3.0284436224842097
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.19948864774586145
    best_fixed_cost: 0.222948387418795
  - scenario: fast
    seed: 71017
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.5555672249973669
    best_fixed_cost: 0.6043533742665668
  - scenario: fast
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.012459537288373367
    best_fixed_cost: 0.012511617642763975
  - scenario: fast
    seed: 71019
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.008627323175596753
    best_fixed_cost: 0.008647823175835172
  - scenario: fast
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.041173413265566526
    best_fixed_cost: 0.041193913265804946
  - scenario: fast
    seed: 71021
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.01595174867666659
    best_fixed_cost: 0.016027777488917597
  - scenario: fast
    seed: 71022
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.33864054795284493
    best_fixed_cost: 0.34742023627967117
  - scenario: fast
    seed: 71023
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.390261969832288
    best_fixed_cost: 1.3940638969745551
  - scenario: fast
    seed: 71024
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 1.010822607210082
    best_fixed_cost: 1.1880850442091058
  - scenario: fast
    seed: 71025
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.8648470365127493
    best_fixed_cost: 0.8735301012679856
  - scenario: fast
    seed: 71026
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.5008963742275279
    best_fixed_cost: 1.5481769289579843
  - scenario: fast
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 1.4616462407700008
    best_fixed_cost: 1.480029748824136
  - scenario: fast
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012689223319401245
    best_fixed_cost: 0.012709723319639663
  - scenario: fast
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0179347852966414
    best_fixed_cost: 0.01795528529687982
  - scenario: fast
    seed: 71030
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.7695329362887378
    best_fixed_cost: 1.771229106568383
  - scenario: fast
    seed: 71031
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.2965462144594681
    best_fixed_cost: 0.3657818633748435
  - scenario: slow_heavy
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.837790851090452
    best_fixed_cost: 0.9242859527678404
  - scenario: slow_heavy
    seed: 71001
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.4769196251355436
    best_fixed_cost: 1.5051358724219281
  - scenario: slow_heavy
    seed: 71002
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.5695859853284271
    best_fixed_cost: 0.5973466771657727
  - scenario: slow_heavy
    seed: 71003
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.3436855410634766
    best_fixed_cost: 0.34410068388214726
  - scenario: slow_heavy
    seed: 71004
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 1.4037243778712998
    best_fixed_cost: 1.4492443625764313
  - scenario: slow_heavy
    seed: 71005
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.8022389099434812
    best_fixed_cost: 0.8364889787152263
  - scenario: slow_heavy
    seed: 71006
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.7951279850761122
    best_fixed_cost: 0.8274418629988363
  - scenario: slow_heavy
    seed: 71007
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.2197337091628136
    best_fixed_cost: 0.21975010916300433
  - scenario: slow_heavy
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.2689910297823872
    best_fixed_cost: 0.2690074297825779
  - scenario: slow_heavy
    seed: 71009
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.3659333805177123
    best_fixed_cost: 0.3676977529657477
  - scenario: slow_heavy
    seed: 71010
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 1.5801118635679932
    best_fixed_cost: 1.5932457422496515
  - scenario: slow_heavy
    seed: 71011
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.2169617090350457
    best_fixed_cost: 1.2206931901364193
  - scenario: slow_heavy
    seed: 71012
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.8692665015903992
    best_fixed_cost: 0.880241257706973
  - scenario: slow_heavy
    seed: 71013
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.25795315049143885
    best_fixed_cost: 0.2617390313018492
  - scenario: slow_heavy
    seed: 71014
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.8350910640169502
    best_fixed_cost: 0.8350910640169502
  - scenario: slow_heavy
    seed: 71015
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 2.131950165500158
    best_fixed_cost: 2.180827722162016
  - scenario: slow_heavy
    seed: 71016
    m_c: 10000.0
    b_c: 1778279.410038923
    total_cost: 0.3913928840683923
    best_fixed_cost: 0.3946063205724808
  - scenario: slow_heavy
    seed: 71017
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.32174011727484375
    best_fixed_cost: 0.33039727535738067
  - scenario: slow_heavy
    seed: 71018
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.9834612924996119
    best_fixed_cost: 0.992308030375312
  - scenario: slow_heavy
    seed: 71019
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.25825208722222026
    best_fixed_cost: 0.25825831709455255
  - scenario: slow_heavy
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.34413575350511594
    best_fixed_cost: 0.34415215350530665
  - scenario: slow_heavy
    seed: 71021
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.6690835460531184
    best_fixed_cost: 0.6840506981176078
  - scenario: slow_heavy
    seed: 71022
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.263357435435854
    best_fixed_cost: 0.26552723794802435
  - scenario: slow_heavy
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.5356426683570773
    best_fixed_cost: 0.5737578198944802
  - scenario: slow_heavy
    seed: 71024
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.25749237779716244
    best_fixed_cost: 0.2630587696627341
  - scenario: slow_heavy
    seed: 71025
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.35280044295143964
    best_fixed_cost: 0.3572174736229551
  - scenario: slow_heavy
    seed: 71026
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.8332326264728461
    best_fixed_cost: 0.8352955291268207
  - scenario: slow_heavy
    seed: 71027
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.9763005265118336
    best_fixed_cost: 1.0250795471324967
  - scenario: slow_heavy
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.23935870170937096
    best_fixed_cost: 0.2393751017095617
  - scenario: slow_heavy
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.3101518132203548
    best_fixed_cost: 0.3101682132205455
  - scenario: slow_heavy
    seed: 71030
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.7036366186665883
    best_fixed_cost: 0.7064872029006117
  - scenario: slow_heavy
    seed: 71031
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.2521986310531027
    best_fixed_cost: 0.2525524243694944
  - scenario: slow_light
    seed: 71000
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.5089738794084065
    best_fixed_cost: 0.5089738794084065
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.2549028038683919
    best_fixed_cost: 0.25575468776300214
  - scenario: slow_light
    seed: 71002
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.35350107183920226
    best_fixed_cost: 0.35669523868666847
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.3391344344711393
    best_fixed_cost: 0.34154727430861137
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.37616623847384495
    best_fixed_cost: 0.37616623847384495
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.3536023023488999
    best_fixed_cost: 0.35482450099982266
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.3114789528650325
    best_fixed_cost: 0.3124759128020965
  - scenario: slow_light
    seed: 71007
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.25000787939519825
    best_fixed_cost: 0.2512071098952738
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.30867995011370675
    best_fixed_cost: 0.30867995011370675
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.4353670088484173
    best_fixed_cost: 0.4362555264254739
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.5321354349036035
    best_fixed_cost: 0.5455845988899369
  - scenario: slow_light
    seed: 71011
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.6127783332404414
    best_fixed_cost: 0.61333340219793
  - scenario: slow_light
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.29877793650149975
    best_fixed_cost: 0.29888535173961234
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.25582721957376414
    best_fixed_cost: 0.25605888248885667
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.5007500334135976
    best_fixed_cost: 0.5015258741742172
  - scenario: slow_light
    seed: 71015
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.3294097223264738
    best_fixed_cost: 0.33266034014872004
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.48914260903946266
    best_fixed_cost: 0.489533765301109
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.37335053461466156
    best_fixed_cost: 0.373545718857655
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.3620646123355891
    best_fixed_cost: 0.3623158677668886
  - scenario: slow_light
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.29484199908593894
    best_fixed_cost: 0.29654637514783183
  - scenario: slow_light
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.38815991550428725
    best_fixed_cost: 0.3887566367115227
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.32845129588953964
    best_fixed_cost: 0.3297603922963087
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.24357956833426275
    best_fixed_cost: 0.24514127689783768
  - scenario: slow_light
    seed: 71023
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.3335947583742655
    best_fixed_cost: 0.3335970800760138
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.22027175086944478
    best_fixed_cost: 0.22098075952483023
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.3110925967658486
    best_fixed_cost: 0.3262313643236589
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.40941009804253203
    best_fixed_cost: 0.41069763777655915
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.3742547125625119
    best_fixed_cost: 0.37449181381430036
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.26792154084985004
    best_fixed_cost: 0.2682830263561686
  - scenario: slow_light
    seed: 71029
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.36922966730551715
    best_fixed_cost: 0.36922966730551715
  - scenario: slow_light
    seed: 71030
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.5718651017069877
    best_fixed_cost: 0.5718651017069877
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.3326009217505576
    best_fixed_cost: 0.3326009217505576
  - scenario: plant_spread
    seed: 71000
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.615294991740667
    best_fixed_cost: 4.61535779165493
  - scenario: plant_spread
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.874383737469437
    best_fixed_cost: 5.874383737469437
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.20373328702424495
    best_fixed_cost: 1.1622725312137183
  - scenario: plant_spread
    seed: 71003
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.7385707151974201
    best_fixed_cost: 1.7385813886921004
  - scenario: plant_spread
    seed: 71004
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 6.9697409883571595
    best_fixed_cost: 6.980322130425974
  - scenario: plant_spread
    seed: 71005
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 2.2012952794821246
    best_fixed_cost: 2.340314375698706
  - scenario: plant_spread
    seed: 71006
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.6052756094857736
    best_fixed_cost: 0.7339950238638784
  - scenario: plant_spread
    seed: 71007
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 3.5610621284695725
    best_fixed_cost: 3.6033769684313084
  - scenario: plant_spread
    seed: 71008
    m_c: 1000.0
    b_c: 56234.13251903491
    total_cost: 1.6869426075666107
    best_fixed_cost: 1.9819115740902529
  - scenario: plant_spread
    seed: 71009
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.2080323561033273
    best_fixed_cost: 0.21036749755296139
  - scenario: plant_spread
    seed: 71010
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.281481542298001
    best_fixed_cost: 7.281481542298001
  - scenario: plant_spread
    seed: 71011
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 2.678678001637796
    best_fixed_cost: 2.6883651901696135
  - scenario: plant_spread
    seed: 71012
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 3.7847339798013717
    best_fixed_cost: 3.808986089433958
  - scenario: plant_spread
    seed: 71013
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.499553017236749
    best_fixed_cost: 4.4995543325159035
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.35219839412458953
    best_fixed_cost: 1.2235813719669
  - scenario: plant_spread
    seed: 71015
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 4.383527332692586
    best_fixed_cost: 4.383527332692586
  - scenario: plant_spread
    seed: 71016
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.4568657660008821
    best_fixed_cost: 1.5383519736472266
  - scenario: plant_spread
    seed: 71017
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 3.4013487858102227
    best_fixed_cost: 3.435209285662437
  - scenario: plant_spread
    seed: 71018
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.7253098429016847
    best_fixed_cost: 2.725820164633338
  - scenario: plant_spread
    seed: 71019
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.3153171894728608
    best_fixed_cost: 0.4567772762889436
  - scenario: plant_spread
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.5801255118574214
    best_fixed_cost: 0.5801419118576122
  - scenario: plant_spread
    seed: 71021
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 1.2141413783593873
    best_fixed_cost: 1.2213350574955828
  - scenario: plant_spread
    seed: 71022
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 5.6654742726900045
    best_fixed_cost: 5.700042890530592
  - scenario: plant_spread
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.332195419111049
    best_fixed_cost: 5.332195419111049
  - scenario: plant_spread
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.6919843420869456
    best_fixed_cost: 3.6919971102816707
  - scenario: plant_spread
    seed: 71025
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.87116653976527
    best_fixed_cost: 2.87116653976527
  - scenario: plant_spread
    seed: 71026
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 3.0528500168804733
    best_fixed_cost: 3.0638035442724547
  - scenario: plant_spread
    seed: 71027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 3.6210774575544162
    best_fixed_cost: 3.6303889619715095
  - scenario: plant_spread
    seed: 71028
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 3.3112262072958876
    best_fixed_cost: 4.565573174326571
  - scenario: plant_spread
    seed: 71029
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.3113859136621953
    best_fixed_cost: 2.3835615568310597
  - scenario: plant_spread
    seed: 71030
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.6390227890736
    best_fixed_cost: 2.6381175319521875
  - scenario: plant_spread
    seed: 71031
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 3.6669610348696975
    best_fixed_cost: 3.9720781507464182
  - scenario: noise_x2
    seed: 71000
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.946141714838062
    best_fixed_cost: 2.94638206553005
  - scenario: noise_x2
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.6456343318661117
    best_fixed_cost: 3.6456343318661117
  - scenario: noise_x2
    seed: 71002
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.11437565629244181
    best_fixed_cost: 0.11452653566680748
  - scenario: noise_x2
    seed: 71003
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 1.381464739718662
    best_fixed_cost: 1.3815075729685375
  - scenario: noise_x2
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 3.4022185718942537
    best_fixed_cost: 3.4022185718942537
  - scenario: noise_x2
    seed: 71005
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.3747528473551034
    best_fixed_cost: 0.3756397578164815
  - scenario: noise_x2
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.5910856163854185
    best_fixed_cost: 0.6106802177134671
  - scenario: noise_x2
    seed: 71007
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.7242747078067544
    best_fixed_cost: 0.7684246920383822
  - scenario: noise_x2
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.11532796391211174
    best_fixed_cost: 0.11534436391230247
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.29755689287459475
    best_fixed_cost: 0.29820562817613866
  - scenario: noise_x2
    seed: 71010
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.585114263381375
    best_fixed_cost: 2.5851545279495536
  - scenario: noise_x2
    seed: 71011
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 2.6684106962486536
    best_fixed_cost: 2.6730647019878773
  - scenario: noise_x2
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.9063313343456136
    best_fixed_cost: 2.9063889101894755
  - scenario: noise_x2
    seed: 71013
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.561638680176967
    best_fixed_cost: 2.5616756089555652
  - scenario: noise_x2
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.6721908447116332
    best_fixed_cost: 0.6733039090721125
  - scenario: noise_x2
    seed: 71015
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.360035726481927
    best_fixed_cost: 3.3600952037516607
  - scenario: noise_x2
    seed: 71016
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.39223621784259777
    best_fixed_cost: 0.39362645494011916
  - scenario: noise_x2
    seed: 71017
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 1.8795760939055335
    best_fixed_cost: 1.9078095800474606
  - scenario: noise_x2
    seed: 71018
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.63080853149377
    best_fixed_cost: 2.63080853149377
  - scenario: noise_x2
    seed: 71019
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.0939155670522747
    best_fixed_cost: 0.09394959534090276
  - scenario: noise_x2
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.13971734746175674
    best_fixed_cost: 0.13973374746194747
  - scenario: noise_x2
    seed: 71021
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.1163522663292473
    best_fixed_cost: 1.1163522663292473
  - scenario: noise_x2
    seed: 71022
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.63111889335224
    best_fixed_cost: 3.6316335441457923
  - scenario: noise_x2
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.4854735120596776
    best_fixed_cost: 2.4854735120596776
  - scenario: noise_x2
    seed: 71024
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.366812753171572
    best_fixed_cost: 2.3668321827787726
  - scenario: noise_x2
    seed: 71025
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.4291689983084903
    best_fixed_cost: 1.4291689983084903
  - scenario: noise_x2
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.9427776075043144
    best_fixed_cost: 2.9428901091260133
  - scenario: noise_x2
    seed: 71027
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.8615364763297033
    best_fixed_cost: 2.8615846807580922
  - scenario: noise_x2
    seed: 71028
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 1.7591371928110884
    best_fixed_cost: 1.9448554448577982
  - scenario: noise_x2
    seed: 71029
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.2632478625175386
    best_fixed_cost: 0.26442752691767324
  - scenario: noise_x2
    seed: 71030
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.7038226119739835
    best_fixed_cost: 0.7240660078530518
  - scenario: noise_x2
    seed: 71031
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 0.4203807008174652
    best_fixed_cost: 0.42632578290914624
  - scenario: disturbances
    seed: 71000
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 7.131845522029611
    best_fixed_cost: 7.299718596905962
  - scenario: disturbances
    seed: 71001
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 3.6929959116013533
    best_fixed_cost: 3.6930524301300514
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.2419894757417466
    best_fixed_cost: 0.3108958985018805
  - scenario: disturbances
    seed: 71003
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 1.96545318726156
    best_fixed_cost: 1.965541674140419
  - scenario: disturbances
    seed: 71004
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.889613877875676
    best_fixed_cost: 5.889701660738255
  - scenario: disturbances
    seed: 71005
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 2.6192558093845832
    best_fixed_cost: 3.7849658469504197
  - scenario: disturbances
    seed: 71006
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 2.1021702043213675
    best_fixed_cost: 2.6799553525579434
  - scenario: disturbances
    seed: 71007
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 5.3365510209440625
    best_fixed_cost: 5.801810525250208
  - scenario: disturbances
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.2493428416413992
    best_fixed_cost: 1.24935924164159
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.8908947983593354
    best_fixed_cost: 4.94468118824547
  - scenario: disturbances
    seed: 71010
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.8631047040375575
    best_fixed_cost: 2.8631116348081185
  - scenario: disturbances
    seed: 71011
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.150750824941232
    best_fixed_cost: 4.1507769831606245
  - scenario: disturbances
    seed: 71012
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.2886169419138644
    best_fixed_cost: 4.288680011407744
  - scenario: disturbances
    seed: 71013
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.4674725788832914
    best_fixed_cost: 2.4675124893268037
  - scenario: disturbances
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.8181393981108178
    best_fixed_cost: 1.965841311197215
  - scenario: disturbances
    seed: 71015
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.3520077732394977
    best_fixed_cost: 3.3521627828609066
  - scenario: disturbances
    seed: 71016
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.1469084574627872
    best_fixed_cost: 1.9237926628604538
  - scenario: disturbances
    seed: 71017
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 1.7566302291978726
    best_fixed_cost: 1.7958530137406183
  - scenario: disturbances
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 11.297462846577345
    best_fixed_cost: 11.543870533368144
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.44612285417514913
    best_fixed_cost: 0.48242214374371906
  - scenario: disturbances
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.9687496149206054
    best_fixed_cost: 0.9687660149207962
  - scenario: disturbances
    seed: 71021
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 1.297985157319171
    best_fixed_cost: 1.297985157319171
  - scenario: disturbances
    seed: 71022
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 5.100734562976737
    best_fixed_cost: 5.100880418637982
  - scenario: disturbances
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 2.4167516580090593
    best_fixed_cost: 2.4167516580090593
  - scenario: disturbances
    seed: 71024
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.745193721841858
    best_fixed_cost: 2.745198525069521
  - scenario: disturbances
    seed: 71025
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 1.7717175631603481
    best_fixed_cost: 1.7717223875053572
  - scenario: disturbances
    seed: 71026
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 2.928318498491051
    best_fixed_cost: 2.9283337768541937
  - scenario: disturbances
    seed: 71027
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.9597695694873343
    best_fixed_cost: 2.959821435239346
  - scenario: disturbances
    seed: 71028
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 1.8233218723021904
    best_fixed_cost: 2.001870210420905
  - scenario: disturbances
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.2751613561020316
    best_fixed_cost: 1.3584869445048646
  - scenario: disturbances
    seed: 71030
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.8479260836022923
    best_fixed_cost: 0.8773247283343899
  - scenario: disturbances
    seed: 71031
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 1.641416053487073
    best_fixed_cost: 2.343685050611124
  open: false
- preference: 0.25
  oracle_const: 3.1483545293634223
  best_fixed: 3.3140643660470084
  ratio: 0.9499980029412514
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.5961568832879448
    best_fixed_cost: 0.6250167658946196
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.1452451361813565
    best_fixed_cost: 0.14559341878659796
  - scenario: load_ramps
    seed: 71002
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 2.8839325448021778
    best_fixed_cost: 2.906439684732235
  - scenario: load_ramps
    seed: 71003
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.19779573800602104
    best_fixed_cost: 0.2532392543999824
  - scenario: load_ramps
    seed: 71004
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 5.506288837062698
    best_fixed_cost: 5.731416670445957
  - scenario: load_ramps
    seed: 71005
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 2.2052419414650264
    best_fixed_cost: 2.2213500471685563
  - scenario: load_ramps
    seed: 71006
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.027675798329456536
    best_fixed_cost: 0.027726414834526057
  - scenario: load_ramps
    seed: 71007
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.175689551000388
    best_fixed_cost: 6.180734937794245
  - scenario: load_ramps
    seed: 71008
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.46239287041833405
    best_fixed_cost: 0.7137274355182877
  - scenario: load_ramps
    seed: 71009
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 8.12779362511092
    best_fixed_cost: 8.377755514243146
  - scenario: load_ramps
    seed: 71010
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 6.009844724079762
    best_fixed_cost: 6.03187058347358
  - scenario: load_ramps
    seed: 71011
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.256530198818876
    best_fixed_cost: 5.2795261193298195
  - scenario: load_ramps
    seed: 71012
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 4.736692803527006
    best_fixed_cost: 4.736764908114747
  - scenario: load_ramps
    seed: 71013
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 6.705260200583412
    best_fixed_cost: 6.705263532409305
  - scenario: load_ramps
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 5.085714036294811
    best_fixed_cost: 5.086263701588235
  - scenario: load_ramps
    seed: 71015
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 4.977986270470384
    best_fixed_cost: 4.978011195082619
  - scenario: load_ramps
    seed: 71016
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 1.4529220801903135
    best_fixed_cost: 1.5788401183298553
  - scenario: load_ramps
    seed: 71017
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 2.3304560921284603
    best_fixed_cost: 2.4396954993045323
  - scenario: load_ramps
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 3.5963209372708884
    best_fixed_cost: 3.703415143006577
  - scenario: load_ramps
    seed: 71019
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 5.276190570179586
    best_fixed_cost: 5.279383835700399
  - scenario: load_ramps
    seed: 71020
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.6412342572513592
    best_fixed_cost: 0.8510252793569599
  - scenario: load_ramps
    seed: 71021
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.416240833613177
    best_fixed_cost: 3.3743031434438526
  - scenario: load_ramps
    seed: 71022
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.13078854679387814
    best_fixed_cost: 0.13492057485826153
  - scenario: load_ramps
    seed: 71023
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 6.919581587845507
    best_fixed_cost: 6.926625073382836
  - scenario: load_ramps
    seed: 71024
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 1.9470444236183364
    best_fixed_cost: 3.4679134172593837
  - scenario: load_ramps
    seed: 71025
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 3.5948114150001738
    best_fixed_cost: 3.6104022785060614
  - scenario: load_ramps
    seed: 71026
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 5.444940144581776
    best_fixed_cost: 5.444940144581776
  - scenario: load_ramps
    seed: 71027
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 3.366087899336667
    best_fixed_cost: 3.369212299224659
  - scenario: load_ramps
    seed: 71028
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 7.678654306417834
    best_fixed_cost: 7.7075758759689466
  - scenario: load_ramps
    seed: 71029
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.6861558156132739
    best_fixed_cost: 0.7603572602996669
  - scenario: load_ramps
    seed: 71030
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 8.681413946989291
    best_fixed_cost: 8.740709792641582
  - scenario: load_ramps
    seed: 71031
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 7.529162657453259
    best_fixed_cost: 7.529184052685856
  - scenario: chirps
    seed: 71000
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 1.1790592553564587
    best_fixed_cost: 1.233639843099989
  - scenario: chirps
    seed: 71001
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.17163554903984624
    best_fixed_cost: 0.17163554903984624
  - scenario: chirps
    seed: 71002
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 3.2876285672421894
    best_fixed_cost: 3.444518964680851
  - scenario: chirps
    seed: 71003
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 6.036536129633764
    best_fixed_cost: 6.07344234651622
  - scenario: chirps
    seed: 71004
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 3.2179909445035135
    best_fixed_cost: 3.2184509060372313
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2317702872720468
    best_fixed_cost: 0.23297899318118437
  - scenario: chirps
    seed: 71006
    m_c: 31.622776601683793
    b_c: 1000000.0
    total_cost: 0.4489109116098769
    best_fixed_cost: 0.6267518545481296
  - scenario: chirps
    seed: 71007
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 2.3442740212924695
    best_fixed_cost: 2.5205745848418264
  - scenario: chirps
    seed: 71008
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 7.324255278885052
    best_fixed_cost: 7.392083387662521
  - scenario: chirps
    seed: 71009
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 1.9580958159334656
    best_fixed_cost: 1.9865332843582104
  - scenario: chirps
    seed: 71010
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.3574152983258567
    best_fixed_cost: 1.741588616486923
  - scenario: chirps
    seed: 71011
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 6.062442911060499
    best_fixed_cost: 6.0625872613743725
  - scenario: chirps
    seed: 71012
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 2.024163001328503
    best_fixed_cost: 2.0272301659753658
  - scenario: chirps
    seed: 71013
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.3583358600644206
    best_fixed_cost: 0.5740084464843668
  - scenario: chirps
    seed: 71014
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 10.378284680488266
    best_fixed_cost: 10.378386198645964
  - scenario: chirps
    seed: 71015
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.690435647627308
    best_fixed_cost: 6.728222023106377
  - scenario: chirps
    seed: 71016
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 2.7341931846463177
    best_fixed_cost: 3.0526964137204975
  - scenario: chirps
    seed: 71017
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 3.7466091621364526
    best_fixed_cost: 3.8510781985949447
  - scenario: chirps
    seed: 71018
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 2.5340570469033064
    best_fixed_cost: 2.5340810675140015
  - scenario: chirps
    seed: 71019
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 5.938536523001178
    best_fixed_cost: 6.098767080630817
  - scenario: chirps
    seed: 71020
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 1.521202383351144
    best_fixed_cost: 1.6243552292494097
  - scenario: chirps
    seed: 71021
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 4.047151802326166
    best_fixed_cost: 4.981549454775005
  - scenario: chirps
    seed: 71022
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.01678388196767162
    best_fixed_cost: 0.017174673085491542
  - scenario: chirps
    seed: 71023
    m_c: 10000.0
    b_c: 5623413.251903491
    total_cost: 1.094444116751964
    best_fixed_cost: 1.1131449179195672
  - scenario: chirps
    seed: 71024
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.619954898648252
    best_fixed_cost: 1.8139415333998825
  - scenario: chirps
    seed: 71025
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 4.330397343217252
    best_fixed_cost: 4.360118188142648
  - scenario: chirps
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.395449602341162
    best_fixed_cost: 7.440268475201182
  - scenario: chirps
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 5.453939679688952
    best_fixed_cost: 5.546656144272462
  - scenario: chirps
    seed: 71028
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.11615075469658749
    best_fixed_cost: 0.11703180710644885
  - scenario: chirps
    seed: 71029
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.80658861427589
    best_fixed_cost: 0.8398469437148189
  - scenario: chirps
    seed: 71030
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 6.374227739420445
    best_fixed_cost: 6.374275696652586
  - scenario: chirps
    seed: 71031
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 4.585679437762961
    best_fixed_cost: 4.585679437762961
  - scenario: step_sequences
    seed: 71000
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 5.848062471911354
    best_fixed_cost: 5.851563112187726
  - scenario: step_sequences
    seed: 71001
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 4.537409591975137
    best_fixed_cost: 4.544645287149184
  - scenario: step_sequences
    seed: 71002
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.197312093615535
    best_fixed_cost: 6.454997018545581
  - scenario: step_sequences
    seed: 71003
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.113030384831746
    best_fixed_cost: 7.12683251116639
  - scenario: step_sequences
    seed: 71004
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 3.887591564835478
    best_fixed_cost: 3.8961579369771546
  - scenario: step_sequences
    seed: 71005
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 4.3202818530373115
    best_fixed_cost: 4.321286938242651
  - scenario: step_sequences
    seed: 71006
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 4.473427629354242
    best_fixed_cost: 4.492787498468244
  - scenario: step_sequences
    seed: 71007
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 3.9964814720883393
    best_fixed_cost: 3.999875624467867
  - scenario: step_sequences
    seed: 71008
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 6.798457866897209
    best_fixed_cost: 6.798570772183915
  - scenario: step_sequences
    seed: 71009
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 8.6446548445203
    best_fixed_cost: 8.665476254330391
  - scenario: step_sequences
    seed: 71010
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 3.1493924757095018
    best_fixed_cost: 3.154965996303063
  - scenario: step_sequences
    seed: 71011
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 7.567530732813716
    best_fixed_cost: 7.567576084892506
  - scenario: step_sequences
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.603502908322498
    best_fixed_cost: 7.604782229893675
  - scenario: step_sequences
    seed: 71013
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.649525615702275
    best_fixed_cost: 3.682456742835496
  - scenario: step_sequences
    seed: 71014
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 6.3183484422373315
    best_fixed_cost: 6.391488047547798
  - scenario: step_sequences
    seed: 71015
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 3.2558250721935478
    best_fixed_cost: 3.50762956341296
  - scenario: step_sequences
    seed: 71016
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 3.4072073713863307
    best_fixed_cost: 3.509866103100597
  - scenario: step_sequences
    seed: 71017
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.04468898665724
    best_fixed_cost: 3.10073916745615
  - scenario: step_sequences
    seed: 71018
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 7.949159923912306
    best_fixed_cost: 7.993020373951117
  - scenario: step_sequences
    seed: 71019
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 2.909817166232339
    best_fixed_cost: 2.9482809036245277
  - scenario: step_sequences
    seed: 71020
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 2.4595624135781535
    best_fixed_cost: 2.492346145873018
  - scenario: step_sequences
    seed: 71021
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.8056295984107968
    best_fixed_cost: 1.8371571489102698
  - scenario: step_sequences
    seed: 71022
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 6.6971117371545965
    best_fixed_cost: 6.697508835491021
  - scenario: step_sequences
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 6.342580917596659
    best_fixed_cost: 6.349244643075461
  - scenario: step_sequences
    seed: 71024
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 6.267951342427485
    best_fixed_cost: 6.280299550226263
  - scenario: step_sequences
    seed: 71025
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 3.5162897030697406
    best_fixed_cost: 3.785791174662992
  - scenario: step_sequences
    seed: 71026
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 7.03321377289489
    best_fixed_cost: 7.076707847928592
  - scenario: step_sequences
    seed: 71027
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 3.805979444972536
    best_fixed_cost: 3.844474634786515
  - scenario: step_sequences
    seed: 71028
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 4.618719561153399
    best_fixed_cost: 4.639497032023354
  - scenario: step_sequences
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 8.718598440340816
    best_fixed_cost: 9.183600581994382
  - scenario: step_sequences
    seed: 71030
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.284864162701425
    best_fixed_cost: 7.453644454209003
  - scenario: step_sequences
    seed: 71031
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 6.629964488248654
    best_fixed_cost: 6.634022057887674
  - scenario: velocity_shapes
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 3.8278510699891313
    best_fixed_cost: 3.8425479686320227
  - scenario: velocity_shapes
    seed: 71001
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 6.3845695625585455
    best_fixed_cost: 6.412395089271284
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.034978792471376495
    best_fixed_cost: 0.03500774193978694
  - scenario: velocity_shapes
    seed: 71003
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 3.272130613639338
    best_fixed_cost: 3.272130613639338
  - scenario: velocity_shapes
    seed: 71004
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 0.8381844966222596
    best_fixed_cost: 0.8474892009148867
  - scenario: velocity_shapes
    seed: 71005
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.6925765107950991
    best_fixed_cost: 0.6940693049149024
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.8395363083535433
    best_fixed_cost: 0.9768560696445654
  - scenario: velocity_shapes
    seed: 71007
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.723384846052411
    best_fixed_cost: 6.778021659075282
  - scenario: velocity_shapes
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.037980956182653125
    best_fixed_cost: 0.03798655803474781
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.09582803095268777
    best_fixed_cost: 0.09590281413801764
  - scenario: velocity_shapes
    seed: 71010
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 1.4727098345489003
    best_fixed_cost: 1.4981393039932194
  - scenario: velocity_shapes
    seed: 71011
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 3.913427372139185
    best_fixed_cost: 3.914477816708109
  - scenario: velocity_shapes
    seed: 71012
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.145005665476675
    best_fixed_cost: 7.270553733291503
  - scenario: velocity_shapes
    seed: 71013
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 7.339824140879797
    best_fixed_cost: 7.339838240630318
  - scenario: velocity_shapes
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.21794573916318907
    best_fixed_cost: 0.21794573916318907
  - scenario: velocity_shapes
    seed: 71015
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 5.150669896369461
    best_fixed_cost: 6.457676497511261
  - scenario: velocity_shapes
    seed: 71016
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.9164472127792127
    best_fixed_cost: 1.8781760390469244
  - scenario: velocity_shapes
    seed: 71017
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0266370524518374
    best_fixed_cost: 0.026642654303932083
  - scenario: velocity_shapes
    seed: 71018
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 4.09093132608988
    best_fixed_cost: 4.249305353029139
  - scenario: velocity_shapes
    seed: 71019
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.022292426693721116
    best_fixed_cost: 0.022324501842489346
  - scenario: velocity_shapes
    seed: 71020
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 5.895961941686854
    best_fixed_cost: 5.900218998100689
  - scenario: velocity_shapes
    seed: 71021
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 2.822578161873834
    best_fixed_cost: 2.8321488541495197
  - scenario: velocity_shapes
    seed: 71022
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.5312935033177772
    best_fixed_cost: 0.5937304587562655
  - scenario: velocity_shapes
    seed: 71023
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.029727197274301367
    best_fixed_cost: 0.02973279912639605
  - scenario: velocity_shapes
    seed: 71024
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 7.177465129498758
    best_fixed_cost: 7.200331476613071
  - scenario: velocity_shapes
    seed: 71025
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 3.7722921132423717
    best_fixed_cost: 3.9298322094383904
  - scenario: velocity_shapes
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.7279083399631
    best_fixed_cost: 6.747078765217236
  - scenario: velocity_shapes
    seed: 71027
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 7.09834405596348
    best_fixed_cost: 7.098363434191615
  - scenario: velocity_shapes
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.1068815396732052
    best_fixed_cost: 0.1073453250829877
  - scenario: velocity_shapes
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.11620344178370433
    best_fixed_cost: 0.11743376992008679
  - scenario: velocity_shapes
    seed: 71030
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.1875255739713057
    best_fixed_cost: 0.18774581505744398
  - scenario: velocity_shapes
    seed: 71031
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 0.17705434587479854
    best_fixed_cost: 0.19047212209130865
  - scenario: fast
    seed: 71000
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 3.768701834363856
    best_fixed_cost: 3.7956618443018586
  - scenario: fast
    seed: 71001
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.748937723749466
    best_fixed_cost: 5.751645038358084
  - scenario: fast
    seed: 71002
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 4.041368442321312
    best_fixed_cost: 5.01354813744046
  - scenario: fast
    seed: 71003
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.2058878679965208
    best_fixed_cost: 2.1696590794131856
  - scenario: fast
    seed: 71004
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.385515017639164
    best_fixed_cost: 5.82644658755205
  - scenario: fast
    seed: 71005
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 3.3402068410189165
    best_fixed_cost: 3.346611611400805
  - scenario: fast
    seed: 71006
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.016635350282677524
    best_fixed_cost: 0.0168906151560931
  - scenario: fast
    seed: 71007
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.1305966635127436
    best_fixed_cost: 0.3040384283221734
  - scenario: fast
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007985212688705109
    best_fixed_cost: 0.007995716161382645
  - scenario: fast
    seed: 71009
    m_c: 100000.0
    b_c: 10000000.0
    total_cost: 0.011605540660029782
    best_fixed_cost: 0.011659852804122316
  - scenario: fast
    seed: 71010
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 6.1246950414069055
    best_fixed_cost: 6.129432631180868
  - scenario: fast
    seed: 71011
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 5.121487647867309
    best_fixed_cost: 5.1345654537285395
  - scenario: fast
    seed: 71012
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 5.262708932174488
    best_fixed_cost: 5.319599767086345
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.1148868077139782
    best_fixed_cost: 2.5466799758124474
  - scenario: fast
    seed: 71014
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.1744427021959751
    best_fixed_cost: 0.2759533515040843
  - scenario: fast
    seed: 71015
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.434922140355677
    best_fixed_cost: 7.4383783226833815
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.343720691774279
    best_fixed_cost: 0.5041348873838476
  - scenario: fast
    seed: 71017
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 1.0823684683417227
    best_fixed_cost: 1.456757573915203
  - scenario: fast
    seed: 71018
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.012767651005770217
    best_fixed_cost: 0.013336830885226832
  - scenario: fast
    seed: 71019
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007189435979663962
    best_fixed_cost: 0.007199939452341497
  - scenario: fast
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03431117772130544
    best_fixed_cost: 0.034321681193982975
  - scenario: fast
    seed: 71021
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.013849341653736509
    best_fixed_cost: 0.014026445625344741
  - scenario: fast
    seed: 71022
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.7442049535993219
    best_fixed_cost: 0.8213041421194383
  - scenario: fast
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 3.344519577242496
    best_fixed_cost: 3.402409071038544
  - scenario: fast
    seed: 71024
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.4968930058624716
    best_fixed_cost: 2.933229947228612
  - scenario: fast
    seed: 71025
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 2.0314913557847927
    best_fixed_cost: 2.121113627150911
  - scenario: fast
    seed: 71026
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 3.417232609325527
    best_fixed_cost: 3.772427696947114
  - scenario: fast
    seed: 71027
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 3.399724543638656
    best_fixed_cost: 3.6306708811513215
  - scenario: fast
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.010574352766167704
    best_fixed_cost: 0.01058485623884524
  - scenario: fast
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.014945654413867835
    best_fixed_cost: 0.014956157886545371
  - scenario: fast
    seed: 71030
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 4.171793144578423
    best_fixed_cost: 4.198457742274851
  - scenario: fast
    seed: 71031
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.4251983368985655
    best_fixed_cost: 0.8856493737846913
  - scenario: slow_heavy
    seed: 71000
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.017360932128845
    best_fixed_cost: 1.6042648891661468
  - scenario: slow_heavy
    seed: 71001
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 2.8753124010164037
    best_fixed_cost: 3.3359565969624243
  - scenario: slow_heavy
    seed: 71002
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.751293187153956
    best_fixed_cost: 1.0042425008788207
  - scenario: slow_heavy
    seed: 71003
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.39828560983847955
    best_fixed_cost: 0.4003438954510948
  - scenario: slow_heavy
    seed: 71004
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 2.339413200653837
    best_fixed_cost: 3.085233901782242
  - scenario: slow_heavy
    seed: 71005
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.159634725322409
    best_fixed_cost: 1.592212574886258
  - scenario: slow_heavy
    seed: 71006
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.2694569930170223
    best_fixed_cost: 1.5806460127598212
  - scenario: slow_heavy
    seed: 71007
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.18311142430234467
    best_fixed_cost: 0.1831198270804867
  - scenario: slow_heavy
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.22415919148532265
    best_fixed_cost: 0.2241675942634647
  - scenario: slow_heavy
    seed: 71009
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.35990430506021837
    best_fixed_cost: 0.3678439677726086
  - scenario: slow_heavy
    seed: 71010
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 2.692673069911395
    best_fixed_cost: 3.2147960284457526
  - scenario: slow_heavy
    seed: 71011
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 2.0403770676736834
    best_fixed_cost: 2.156396944053092
  - scenario: slow_heavy
    seed: 71012
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 1.5846809971292504
    best_fixed_cost: 1.7164839710484237
  - scenario: slow_heavy
    seed: 71013
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.2567435204381811
    best_fixed_cost: 0.2832715868047963
  - scenario: slow_heavy
    seed: 71014
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 1.3549891628792727
    best_fixed_cost: 1.3558201192134944
  - scenario: slow_heavy
    seed: 71015
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 2.6472144160330995
    best_fixed_cost: 4.929792247715648
  - scenario: slow_heavy
    seed: 71016
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.33542826340569293
    best_fixed_cost: 0.351770356503141
  - scenario: slow_heavy
    seed: 71017
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.2796901734701962
    best_fixed_cost: 0.32479298934651185
  - scenario: slow_heavy
    seed: 71018
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 1.5764881556237271
    best_fixed_cost: 1.9589076902292384
  - scenario: slow_heavy
    seed: 71019
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.23699955150116597
    best_fixed_cost: 0.23725157371730696
  - scenario: slow_heavy
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.2867797945875966
    best_fixed_cost: 0.28678819736573863
  - scenario: slow_heavy
    seed: 71021
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.8547433136768382
    best_fixed_cost: 1.226025990215884
  - scenario: slow_heavy
    seed: 71022
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.3025967579205008
    best_fixed_cost: 0.3143845917414666
  - scenario: slow_heavy
    seed: 71023
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.6755793199726623
    best_fixed_cost: 0.9469913829180099
  - scenario: slow_heavy
    seed: 71024
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.289243757536418
    best_fixed_cost: 0.3287232488276087
  - scenario: slow_heavy
    seed: 71025
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.41298372569374914
    best_fixed_cost: 0.4445647747303992
  - scenario: slow_heavy
    seed: 71026
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 1.4440211868654798
    best_fixed_cost: 1.4794900527094492
  - scenario: slow_heavy
    seed: 71027
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 1.539989111108041
    best_fixed_cost: 2.0028357734774587
  - scenario: slow_heavy
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.19946558475780912
    best_fixed_cost: 0.19947398753595116
  - scenario: slow_heavy
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.25850111775154655
    best_fixed_cost: 0.25850952052968856
  - scenario: slow_heavy
    seed: 71030
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.9243025702136174
    best_fixed_cost: 0.9492235150967793
  - scenario: slow_heavy
    seed: 71031
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.2187634907372891
    best_fixed_cost: 0.21976911541233474
  - scenario: slow_light
    seed: 71000
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.426925133280819
    best_fixed_cost: 0.42720367391915015
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.2139607529984529
    best_fixed_cost: 0.21452220132531252
  - scenario: slow_light
    seed: 71002
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.3009391373115795
    best_fixed_cost: 0.3037332108136411
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.2865331733380617
    best_fixed_cost: 0.2879406728017235
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.3217673817608695
    best_fixed_cost: 0.32315641440183246
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.30071808942730155
    best_fixed_cost: 0.3016848742811147
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.26178162717252756
    best_fixed_cost: 0.26241143686501833
  - scenario: slow_light
    seed: 71007
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.2087394197644216
    best_fixed_cost: 0.2113672103980461
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2573059658504025
    best_fixed_cost: 0.2579621498374732
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.3663526043328801
    best_fixed_cost: 0.3669043959522592
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.4519917062418724
    best_fixed_cost: 0.46374008431529334
  - scenario: slow_light
    seed: 71011
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.5151437566403464
    best_fixed_cost: 0.5159439640815369
  - scenario: slow_light
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.24908297293146292
    best_fixed_cost: 0.24981975290446273
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.21437751402128363
    best_fixed_cost: 0.21515647837471927
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.4191221705168675
    best_fixed_cost: 0.42011547754457107
  - scenario: slow_light
    seed: 71015
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.28454518172484183
    best_fixed_cost: 0.28712674267457017
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.4113429290269218
    best_fixed_cost: 0.4121473490587215
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.3142287817951966
    best_fixed_cost: 0.3152432593402814
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.305176293716687
    best_fixed_cost: 0.30630396297005885
  - scenario: slow_light
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.24660663684387493
    best_fixed_cost: 0.24911672560743472
  - scenario: slow_light
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.323513823812304
    best_fixed_cost: 0.3251281055973886
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.27458553135319425
    best_fixed_cost: 0.2756039889407267
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.2053736819395574
    best_fixed_cost: 0.20593497639221803
  - scenario: slow_light
    seed: 71023
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.280109613355062
    best_fixed_cost: 0.2808425477823514
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.18546646070333125
    best_fixed_cost: 0.18719202716136935
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.25989086862113187
    best_fixed_cost: 0.272092587188132
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.34246723752516534
    best_fixed_cost: 0.34399806576637376
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.3179627254253086
    best_fixed_cost: 0.3180590676433871
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.22705378511268223
    best_fixed_cost: 0.22809963229980493
  - scenario: slow_light
    seed: 71029
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.3116126437608607
    best_fixed_cost: 0.31198649623688673
  - scenario: slow_light
    seed: 71030
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.47970909065645917
    best_fixed_cost: 0.4798464668752913
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.28158310576551515
    best_fixed_cost: 0.28208832404145373
  - scenario: plant_spread
    seed: 71000
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 7.985741939681107
    best_fixed_cost: 7.986831343304775
  - scenario: plant_spread
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 9.496333783683513
    best_fixed_cost: 9.565990611447534
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.17289056890934135
    best_fixed_cost: 1.1784663573628003
  - scenario: plant_spread
    seed: 71003
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.6022682026778963
    best_fixed_cost: 3.6131262372539568
  - scenario: plant_spread
    seed: 71004
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 10.836805476957707
    best_fixed_cost: 10.851295297939688
  - scenario: plant_spread
    seed: 71005
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 1.8994061478323194
    best_fixed_cost: 2.082658339229254
  - scenario: plant_spread
    seed: 71006
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.9140725190724437
    best_fixed_cost: 1.4579429032002416
  - scenario: plant_spread
    seed: 71007
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 5.305780994311368
    best_fixed_cost: 5.413831918053681
  - scenario: plant_spread
    seed: 71008
    m_c: 1000.0
    b_c: 56234.13251903491
    total_cost: 1.4058261349254435
    best_fixed_cost: 1.652065785935603
  - scenario: plant_spread
    seed: 71009
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.3434141972695548
    best_fixed_cost: 0.36540799174557587
  - scenario: plant_spread
    seed: 71010
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 11.060685426861221
    best_fixed_cost: 11.060938664665859
  - scenario: plant_spread
    seed: 71011
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 6.049677804406577
    best_fixed_cost: 6.062726023625274
  - scenario: plant_spread
    seed: 71012
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 7.61380712831897
    best_fixed_cost: 7.635613129131259
  - scenario: plant_spread
    seed: 71013
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.4866983927908635
    best_fixed_cost: 7.510886330382612
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.33087292323659684
    best_fixed_cost: 1.1537892362975775
  - scenario: plant_spread
    seed: 71015
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 8.623397697867095
    best_fixed_cost: 8.640304040031532
  - scenario: plant_spread
    seed: 71016
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 1.4876539746995994
    best_fixed_cost: 1.61901820534469
  - scenario: plant_spread
    seed: 71017
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 5.389425135501078
    best_fixed_cost: 5.689530991685621
  - scenario: plant_spread
    seed: 71018
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 5.232514993726625
    best_fixed_cost: 5.232561027369973
  - scenario: plant_spread
    seed: 71019
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.399491371230578
    best_fixed_cost: 0.9559995217546896
  - scenario: plant_spread
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.48343792654785117
    best_fixed_cost: 0.4834463293259932
  - scenario: plant_spread
    seed: 71021
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 2.747732609904695
    best_fixed_cost: 2.758379127220363
  - scenario: plant_spread
    seed: 71022
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 8.725643324097405
    best_fixed_cost: 8.741384681040582
  - scenario: plant_spread
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 9.27759968609865
    best_fixed_cost: 9.286250367243674
  - scenario: plant_spread
    seed: 71024
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 7.11738214482313
    best_fixed_cost: 7.118093265551683
  - scenario: plant_spread
    seed: 71025
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 5.175857089124825
    best_fixed_cost: 5.178864767532392
  - scenario: plant_spread
    seed: 71026
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 7.148915925524922
    best_fixed_cost: 7.148926685814001
  - scenario: plant_spread
    seed: 71027
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 7.319051645782334
    best_fixed_cost: 7.338706010734226
  - scenario: plant_spread
    seed: 71028
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.2343246650651145
    best_fixed_cost: 7.292148585970543
  - scenario: plant_spread
    seed: 71029
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.376141834654169
    best_fixed_cost: 2.4999333065315477
  - scenario: plant_spread
    seed: 71030
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.8332536809938065
    best_fixed_cost: 3.6440545157626016
  - scenario: plant_spread
    seed: 71031
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 3.9682695991324715
    best_fixed_cost: 4.786114368668662
  - scenario: noise_x2
    seed: 71000
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.7784147871714096
    best_fixed_cost: 5.780548191081993
  - scenario: noise_x2
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.251511963230694
    best_fixed_cost: 7.286765104684963
  - scenario: noise_x2
    seed: 71002
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.09531304691036818
    best_fixed_cost: 0.0954335949313514
  - scenario: noise_x2
    seed: 71003
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.0405422771671478
    best_fixed_cost: 3.0485915453226515
  - scenario: noise_x2
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 7.95635824037932
    best_fixed_cost: 7.971860787434002
  - scenario: noise_x2
    seed: 71005
    m_c: 31622.776601683792
    b_c: 10000000.0
    total_cost: 0.3377076404201889
    best_fixed_cost: 0.33860515106594447
  - scenario: noise_x2
    seed: 71006
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 1.191778148633019
    best_fixed_cost: 1.3493591872211474
  - scenario: noise_x2
    seed: 71007
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.1262636585339116
    best_fixed_cost: 1.6656423155718845
  - scenario: noise_x2
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.09610663659342644
    best_fixed_cost: 0.09611503937156847
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.24805892259058457
    best_fixed_cost: 0.2483341009447271
  - scenario: noise_x2
    seed: 71010
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 6.277806612013586
    best_fixed_cost: 6.278315629011995
  - scenario: noise_x2
    seed: 71011
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 6.257955181120277
    best_fixed_cost: 6.274585043649202
  - scenario: noise_x2
    seed: 71012
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 6.834728896139881
    best_fixed_cost: 6.834771733006735
  - scenario: noise_x2
    seed: 71013
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 5.978934510860064
    best_fixed_cost: 5.980403983846689
  - scenario: noise_x2
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.5615773286320633
    best_fixed_cost: 0.5615773286320633
  - scenario: noise_x2
    seed: 71015
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.675050240625391
    best_fixed_cost: 7.704224423158791
  - scenario: noise_x2
    seed: 71016
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.4291196105918371
    best_fixed_cost: 0.437507224158684
  - scenario: noise_x2
    seed: 71017
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 3.694235458863107
    best_fixed_cost: 3.932951808754104
  - scenario: noise_x2
    seed: 71018
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.640120654636232
    best_fixed_cost: 5.645584859118646
  - scenario: noise_x2
    seed: 71019
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.08400639712630349
    best_fixed_cost: 0.08400639712630349
  - scenario: noise_x2
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.11643112288479729
    best_fixed_cost: 0.11643952566293932
  - scenario: noise_x2
    seed: 71021
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 2.5176091287037563
    best_fixed_cost: 2.5176091287037563
  - scenario: noise_x2
    seed: 71022
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.967455792286238
    best_fixed_cost: 6.990576000428848
  - scenario: noise_x2
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.458753037251564
    best_fixed_cost: 5.460820578147363
  - scenario: noise_x2
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 5.7590942287287605
    best_fixed_cost: 5.761720905946634
  - scenario: noise_x2
    seed: 71025
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 3.2302082245155006
    best_fixed_cost: 3.230771747355679
  - scenario: noise_x2
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.080785963610458
    best_fixed_cost: 7.09295124282885
  - scenario: noise_x2
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 6.950779581651225
    best_fixed_cost: 6.950799791423646
  - scenario: noise_x2
    seed: 71028
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 2.7480977571253016
    best_fixed_cost: 4.713517257415737
  - scenario: noise_x2
    seed: 71029
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.3025941974290479
    best_fixed_cost: 0.3112622212501514
  - scenario: noise_x2
    seed: 71030
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.4863069231325134
    best_fixed_cost: 1.6800147586048317
  - scenario: noise_x2
    seed: 71031
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.6022773227273501
    best_fixed_cost: 0.6496359333218285
  - scenario: disturbances
    seed: 71000
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 9.23933138117291
    best_fixed_cost: 9.395847266434226
  - scenario: disturbances
    seed: 71001
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 7.289409743516826
    best_fixed_cost: 7.33827604419796
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.202953621515359
    best_fixed_cost: 0.26603574500574195
  - scenario: disturbances
    seed: 71003
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 3.5293427966823305
    best_fixed_cost: 3.529345344408754
  - scenario: disturbances
    seed: 71004
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 10.021956716794191
    best_fixed_cost: 10.031548750134412
  - scenario: disturbances
    seed: 71005
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 2.2535338090423216
    best_fixed_cost: 3.2550075808091194
  - scenario: disturbances
    seed: 71006
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 2.222747199262997
    best_fixed_cost: 3.2661922668861028
  - scenario: disturbances
    seed: 71007
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 4.449666444170128
    best_fixed_cost: 5.871200423107927
  - scenario: disturbances
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.041119034701166
    best_fixed_cost: 1.041127437479308
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.4419747059095944
    best_fixed_cost: 4.226883779655141
  - scenario: disturbances
    seed: 71010
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 6.522717998747971
    best_fixed_cost: 6.523378363352497
  - scenario: disturbances
    seed: 71011
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 7.502118851900789
    best_fixed_cost: 7.502118851900789
  - scenario: disturbances
    seed: 71012
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 8.010724868387241
    best_fixed_cost: 8.010738900517612
  - scenario: disturbances
    seed: 71013
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 5.901652808638965
    best_fixed_cost: 5.9030533186244645
  - scenario: disturbances
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.6851255198857242
    best_fixed_cost: 1.6585040074477253
  - scenario: disturbances
    seed: 71015
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 7.669919330143132
    best_fixed_cost: 7.699273720872842
  - scenario: disturbances
    seed: 71016
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.0283962981104882
    best_fixed_cost: 1.7695120339209158
  - scenario: disturbances
    seed: 71017
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 3.5762031044342693
    best_fixed_cost: 3.8371096026203455
  - scenario: disturbances
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 12.897492026465589
    best_fixed_cost: 13.150455340084335
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.3721790285275345
    best_fixed_cost: 0.41506447538973634
  - scenario: disturbances
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.8072913457671711
    best_fixed_cost: 0.8072997485453132
  - scenario: disturbances
    seed: 71021
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 2.666376133243785
    best_fixed_cost: 2.666376133243785
  - scenario: disturbances
    seed: 71022
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 8.210579613094692
    best_fixed_cost: 8.237762759790577
  - scenario: disturbances
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 5.405761606470989
    best_fixed_cost: 5.409091770395773
  - scenario: disturbances
    seed: 71024
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 6.031453534317298
    best_fixed_cost: 6.033918291328605
  - scenario: disturbances
    seed: 71025
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 3.5121347740982265
    best_fixed_cost: 3.5121410229826178
  - scenario: disturbances
    seed: 71026
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 7.0827085606770845
    best_fixed_cost: 7.08800555056856
  - scenario: disturbances
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 7.027500021343119
    best_fixed_cost: 7.027505653075542
  - scenario: disturbances
    seed: 71028
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 2.7593709212175064
    best_fixed_cost: 4.7183266539235476
  - scenario: disturbances
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.1699772702841091
    best_fixed_cost: 1.2431767012901216
  - scenario: disturbances
    seed: 71030
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 1.6251653403320097
    best_fixed_cost: 1.8340313683778173
  - scenario: disturbances
    seed: 71031
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 1.5015143536803859
    best_fixed_cost: 2.3880698516861902
  open: false
- preference: 0.5
  oracle_const: 4.334657173841832
  best_fixed: 6.492529433794419
  ratio: 0.6676376623384107
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.8790858249635649
    best_fixed_cost: 4.521628539083495
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.09698454799563938
    best_fixed_cost: 0.2808108916102538
  - scenario: load_ramps
    seed: 71002
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.17886057974312
    best_fixed_cost: 6.498973780437062
  - scenario: load_ramps
    seed: 71003
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 0.22143993016469898
    best_fixed_cost: 0.2578845094342662
  - scenario: load_ramps
    seed: 71004
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.906851980060067
    best_fixed_cost: 8.881769629982886
  - scenario: load_ramps
    seed: 71005
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 3.099610917744172
    best_fixed_cost: 3.5769803571977827
  - scenario: load_ramps
    seed: 71006
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.02644888432465407
    best_fixed_cost: 0.032706816792175276
  - scenario: load_ramps
    seed: 71007
    m_c: 10.0
    b_c: 1000.0
    total_cost: 9.909709094869275
    best_fixed_cost: 12.16107383220927
  - scenario: load_ramps
    seed: 71008
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.49048199536405224
    best_fixed_cost: 0.49048199536405224
  - scenario: load_ramps
    seed: 71009
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 15.97586658539184
    best_fixed_cost: 20.398441097401307
  - scenario: load_ramps
    seed: 71010
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 11.768912127468655
    best_fixed_cost: 13.853966856138308
  - scenario: load_ramps
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.656610306028563
    best_fixed_cost: 7.132041722076103
  - scenario: load_ramps
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.739131864896343
    best_fixed_cost: 5.683194969436606
  - scenario: load_ramps
    seed: 71013
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.68423489415734
    best_fixed_cost: 10.00945955972289
  - scenario: load_ramps
    seed: 71014
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.738614663822688
    best_fixed_cost: 10.206861551518196
  - scenario: load_ramps
    seed: 71015
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 8.104550739799059
    best_fixed_cost: 8.437702373935004
  - scenario: load_ramps
    seed: 71016
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.2584609026076983
    best_fixed_cost: 5.397477433620061
  - scenario: load_ramps
    seed: 71017
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 3.816786135885091
    best_fixed_cost: 5.326180751185436
  - scenario: load_ramps
    seed: 71018
    m_c: 1000.0
    b_c: 100000.0
    total_cost: 4.612275112735714
    best_fixed_cost: 4.667765000613959
  - scenario: load_ramps
    seed: 71019
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 10.477730193092608
    best_fixed_cost: 13.806520212104882
  - scenario: load_ramps
    seed: 71020
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.7145185064461655
    best_fixed_cost: 0.8153562619955769
  - scenario: load_ramps
    seed: 71021
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.8995448879462036
    best_fixed_cost: 2.0980485642235296
  - scenario: load_ramps
    seed: 71022
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 0.12269452703200993
    best_fixed_cost: 0.1480310307902925
  - scenario: load_ramps
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 13.518809094550026
    best_fixed_cost: 17.04171538335944
  - scenario: load_ramps
    seed: 71024
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.5446449979510455
    best_fixed_cost: 1.605732679515694
  - scenario: load_ramps
    seed: 71025
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.565059247602362
    best_fixed_cost: 3.849932151858278
  - scenario: load_ramps
    seed: 71026
    m_c: 10.0
    b_c: 1000.0
    total_cost: 10.50009650021255
    best_fixed_cost: 12.892772532729289
  - scenario: load_ramps
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 10000000.0
    total_cost: 6.469393127759385
    best_fixed_cost: 14.157209033073968
  - scenario: load_ramps
    seed: 71028
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 10.505779987087973
    best_fixed_cost: 11.855349609484659
  - scenario: load_ramps
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.028218459270107
    best_fixed_cost: 3.0553635098777354
  - scenario: load_ramps
    seed: 71030
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 9.820915309899375
    best_fixed_cost: 14.928827368953577
  - scenario: load_ramps
    seed: 71031
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 11.056724286012194
    best_fixed_cost: 13.204607990830324
  - scenario: chirps
    seed: 71000
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 1.8620451682568915
    best_fixed_cost: 9.202870048805233
  - scenario: chirps
    seed: 71001
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.11525643268441971
    best_fixed_cost: 0.7861786964975911
  - scenario: chirps
    seed: 71002
    m_c: 10.0
    b_c: 177827.94100389228
    total_cost: 5.385204018683609
    best_fixed_cost: 5.74726722679076
  - scenario: chirps
    seed: 71003
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.269962807890358
    best_fixed_cost: 8.033705441062
  - scenario: chirps
    seed: 71004
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 4.709367198204405
    best_fixed_cost: 4.983806295213201
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.19573185556674697
    best_fixed_cost: 6.076727559566524
  - scenario: chirps
    seed: 71006
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.49152163570771223
    best_fixed_cost: 0.6511687526333204
  - scenario: chirps
    seed: 71007
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 3.724093787810365
    best_fixed_cost: 4.242586897974927
  - scenario: chirps
    seed: 71008
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.3496163050911845
    best_fixed_cost: 6.397586198969711
  - scenario: chirps
    seed: 71009
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 3.5694791512439963
    best_fixed_cost: 8.558619282572504
  - scenario: chirps
    seed: 71010
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.7236839097074825
    best_fixed_cost: 1.8922934283706272
  - scenario: chirps
    seed: 71011
    m_c: 10.0
    b_c: 1000.0
    total_cost: 11.328377391339002
    best_fixed_cost: 13.882230200354565
  - scenario: chirps
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.357314324953912
    best_fixed_cost: 2.6717441247868656
  - scenario: chirps
    seed: 71013
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.39344051819347475
    best_fixed_cost: 0.40782010923122836
  - scenario: chirps
    seed: 71014
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 8.937508608301721
    best_fixed_cost: 12.010801751103914
  - scenario: chirps
    seed: 71015
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 12.854588555756399
    best_fixed_cost: 16.16134092008944
  - scenario: chirps
    seed: 71016
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 3.8791851247260714
    best_fixed_cost: 6.433816683307192
  - scenario: chirps
    seed: 71017
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 6.721221183056645
    best_fixed_cost: 10.469669673814279
  - scenario: chirps
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.26292193087753
    best_fixed_cost: 2.9972192512768374
  - scenario: chirps
    seed: 71019
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.68187059085322
    best_fixed_cost: 8.429337234009756
  - scenario: chirps
    seed: 71020
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 2.434873045750761
    best_fixed_cost: 3.0065562586470045
  - scenario: chirps
    seed: 71021
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.9659293771995463
    best_fixed_cost: 3.1679899310419164
  - scenario: chirps
    seed: 71022
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.011189316373513154
    best_fixed_cost: 0.011287526665917896
  - scenario: chirps
    seed: 71023
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.8627274446482964
    best_fixed_cost: 3.6634902825260216
  - scenario: chirps
    seed: 71024
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 2.11807150278729
    best_fixed_cost: 2.6514652996638937
  - scenario: chirps
    seed: 71025
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.413974619774298
    best_fixed_cost: 6.682826647256528
  - scenario: chirps
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.062454052298956
    best_fixed_cost: 11.264736837571784
  - scenario: chirps
    seed: 71027
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 9.93397169786713
    best_fixed_cost: 10.63708583996718
  - scenario: chirps
    seed: 71028
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.09796449558830805
    best_fixed_cost: 2.1569386751380306
  - scenario: chirps
    seed: 71029
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 1.3788444484742022
    best_fixed_cost: 1.5627632380026308
  - scenario: chirps
    seed: 71030
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 12.480321499025706
    best_fixed_cost: 16.283152104788133
  - scenario: chirps
    seed: 71031
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 8.929508310136153
    best_fixed_cost: 11.299828775156852
  - scenario: step_sequences
    seed: 71000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 11.059653350928462
    best_fixed_cost: 13.822523419584918
  - scenario: step_sequences
    seed: 71001
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 8.514588888530074
    best_fixed_cost: 16.199843916213528
  - scenario: step_sequences
    seed: 71002
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 11.010325290340411
    best_fixed_cost: 14.920060090704256
  - scenario: step_sequences
    seed: 71003
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 13.679384662675478
    best_fixed_cost: 18.51925424515551
  - scenario: step_sequences
    seed: 71004
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 7.406796772970141
    best_fixed_cost: 7.686727687074267
  - scenario: step_sequences
    seed: 71005
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 7.88375468534902
    best_fixed_cost: 9.157571608864854
  - scenario: step_sequences
    seed: 71006
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 7.190090087172901
    best_fixed_cost: 7.3756740544023085
  - scenario: step_sequences
    seed: 71007
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.224747398934676
    best_fixed_cost: 4.958518418098424
  - scenario: step_sequences
    seed: 71008
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 10.004809520436288
    best_fixed_cost: 12.276680841610009
  - scenario: step_sequences
    seed: 71009
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 10.43764681148587
    best_fixed_cost: 12.15237677215612
  - scenario: step_sequences
    seed: 71010
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 5.714328845764703
    best_fixed_cost: 7.967049043340028
  - scenario: step_sequences
    seed: 71011
    m_c: 10.0
    b_c: 5623.413251903491
    total_cost: 11.518696955733159
    best_fixed_cost: 12.74227763988385
  - scenario: step_sequences
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 11.940026958595773
    best_fixed_cost: 14.24785878714961
  - scenario: step_sequences
    seed: 71013
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 5.934966498140681
    best_fixed_cost: 6.238267560871147
  - scenario: step_sequences
    seed: 71014
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 9.967185666105953
    best_fixed_cost: 11.508423528291297
  - scenario: step_sequences
    seed: 71015
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 5.160911731369153
    best_fixed_cost: 5.709021473066781
  - scenario: step_sequences
    seed: 71016
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 5.401598798231929
    best_fixed_cost: 5.83849400259956
  - scenario: step_sequences
    seed: 71017
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 5.471195646098981
    best_fixed_cost: 10.993851469155128
  - scenario: step_sequences
    seed: 71018
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.591224815106537
    best_fixed_cost: 10.478225895647107
  - scenario: step_sequences
    seed: 71019
    m_c: 100.0
    b_c: 100000.0
    total_cost: 4.2935043488846825
    best_fixed_cost: 4.415343562792801
  - scenario: step_sequences
    seed: 71020
    m_c: 1000.0
    b_c: 1778279.410038923
    total_cost: 4.472423653561142
    best_fixed_cost: 6.398842905218245
  - scenario: step_sequences
    seed: 71021
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 3.1194083121309135
    best_fixed_cost: 4.89508466521519
  - scenario: step_sequences
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.897514744744348
    best_fixed_cost: 5.830223062689772
  - scenario: step_sequences
    seed: 71023
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.67442511886649
    best_fixed_cost: 7.789269530154644
  - scenario: step_sequences
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 11.642721576099067
    best_fixed_cost: 14.296914803737065
  - scenario: step_sequences
    seed: 71025
    m_c: 10.0
    b_c: 316227.7660168379
    total_cost: 4.797498760209103
    best_fixed_cost: 5.640820736416342
  - scenario: step_sequences
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.342406394981559
    best_fixed_cost: 8.710345992497171
  - scenario: step_sequences
    seed: 71027
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 3.6603618320062923
    best_fixed_cost: 3.660505907268553
  - scenario: step_sequences
    seed: 71028
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 4.752298157826477
    best_fixed_cost: 5.124273167642626
  - scenario: step_sequences
    seed: 71029
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 16.45835967531097
    best_fixed_cost: 19.111180801770406
  - scenario: step_sequences
    seed: 71030
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 13.71883342786072
    best_fixed_cost: 17.225219841021488
  - scenario: step_sequences
    seed: 71031
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.235273566244543
    best_fixed_cost: 5.50344795856981
  - scenario: velocity_shapes
    seed: 71000
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 3.2624466132074823
    best_fixed_cost: 3.2626446027678395
  - scenario: velocity_shapes
    seed: 71001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 10.332651666873206
    best_fixed_cost: 12.732161537526636
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.02342860294054277
    best_fixed_cost: 0.04791059492591216
  - scenario: velocity_shapes
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 6.312125821621065
    best_fixed_cost: 7.924554884279596
  - scenario: velocity_shapes
    seed: 71004
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 1.38017392605413
    best_fixed_cost: 5.957146757402161
  - scenario: velocity_shapes
    seed: 71005
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 1.138839420872038
    best_fixed_cost: 5.7314016969901544
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.1116092646271032
    best_fixed_cost: 1.535019765987013
  - scenario: velocity_shapes
    seed: 71007
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 13.148086637705388
    best_fixed_cost: 14.988896293341236
  - scenario: velocity_shapes
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02532063745510208
    best_fixed_cost: 0.02532095041807575
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.06407898195905241
    best_fixed_cost: 2.805741481899022
  - scenario: velocity_shapes
    seed: 71010
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 2.4928707687723386
    best_fixed_cost: 4.9490897429537615
  - scenario: velocity_shapes
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.548599115675322
    best_fixed_cost: 4.725019282399587
  - scenario: velocity_shapes
    seed: 71012
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 13.601465711541008
    best_fixed_cost: 15.779028027590948
  - scenario: velocity_shapes
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 14.518661478774499
    best_fixed_cost: 19.212515092896773
  - scenario: velocity_shapes
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.14733953559009655
    best_fixed_cost: 3.91256204167789
  - scenario: velocity_shapes
    seed: 71015
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 4.228283208849757
    best_fixed_cost: 4.228521127027086
  - scenario: velocity_shapes
    seed: 71016
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.9453428005062209
    best_fixed_cost: 1.020352817985865
  - scenario: velocity_shapes
    seed: 71017
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0177580349678916
    best_fixed_cost: 0.017758347930865268
  - scenario: velocity_shapes
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.102774874870774
    best_fixed_cost: 5.277553179104319
  - scenario: velocity_shapes
    seed: 71019
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.014868520900773449
    best_fixed_cost: 0.015090754675395314
  - scenario: velocity_shapes
    seed: 71020
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 11.665766305426557
    best_fixed_cost: 13.812328826986462
  - scenario: velocity_shapes
    seed: 71021
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 5.412863648906675
    best_fixed_cost: 6.6580006475471825
  - scenario: velocity_shapes
    seed: 71022
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.6661655925446349
    best_fixed_cost: 0.9515416443256031
  - scenario: velocity_shapes
    seed: 71023
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01981813151620091
    best_fixed_cost: 0.01981844447917458
  - scenario: velocity_shapes
    seed: 71024
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 5.4370128578424035
    best_fixed_cost: 5.437187584194263
  - scenario: velocity_shapes
    seed: 71025
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 3.282068078639853
    best_fixed_cost: 3.456232790181168
  - scenario: velocity_shapes
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.850543755213449
    best_fixed_cost: 8.953526946604567
  - scenario: velocity_shapes
    seed: 71027
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 13.883160268696269
    best_fixed_cost: 17.2423304557643
  - scenario: velocity_shapes
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.07125968476419182
    best_fixed_cost: 1.2523237505189193
  - scenario: velocity_shapes
    seed: 71029
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.13817324034851078
    best_fixed_cost: 3.479066838641094
  - scenario: velocity_shapes
    seed: 71030
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.17709766053017606
    best_fixed_cost: 1.1151672384659537
  - scenario: velocity_shapes
    seed: 71031
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.20134400174899358
    best_fixed_cost: 0.308404027166532
  - scenario: fast
    seed: 71000
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.832149274962206
    best_fixed_cost: 8.058294750559444
  - scenario: fast
    seed: 71001
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 11.346143952317387
    best_fixed_cost: 14.881157079961142
  - scenario: fast
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 3.07963450608179
    best_fixed_cost: 3.0861985121804363
  - scenario: fast
    seed: 71003
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.0208783682429121
    best_fixed_cost: 1.0208783682429121
  - scenario: fast
    seed: 71004
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.747674364875969
    best_fixed_cost: 5.91457290022847
  - scenario: fast
    seed: 71005
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.7198817046694495
    best_fixed_cost: 3.6376476860981994
  - scenario: fast
    seed: 71006
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.011373449340533413
    best_fixed_cost: 0.012906412491141973
  - scenario: fast
    seed: 71007
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.11501763900854006
    best_fixed_cost: 0.1168838867845577
  - scenario: fast
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.005323475125803405
    best_fixed_cost: 0.005324061931379036
  - scenario: fast
    seed: 71009
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.007739217760333259
    best_fixed_cost: 0.012485055782638851
  - scenario: fast
    seed: 71010
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.49941490042823
    best_fixed_cost: 6.091797313633681
  - scenario: fast
    seed: 71011
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.905412269136069
    best_fixed_cost: 4.87393531278191
  - scenario: fast
    seed: 71012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 9.418493926928665
    best_fixed_cost: 11.359938460903722
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.9228373160790975
    best_fixed_cost: 0.9228373160790975
  - scenario: fast
    seed: 71014
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.1919159052315475
    best_fixed_cost: 0.19218811615148115
  - scenario: fast
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.535209829816551
    best_fixed_cost: 8.872870671388853
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.36655669177190986
    best_fixed_cost: 0.36655669177190986
  - scenario: fast
    seed: 71017
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.2091007660903492
    best_fixed_cost: 1.4108579329375015
  - scenario: fast
    seed: 71018
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.011422537215150142
    best_fixed_cost: 0.01196368179851398
  - scenario: fast
    seed: 71019
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004792957319775974
    best_fixed_cost: 0.004793544125351605
  - scenario: fast
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02287411848087029
    best_fixed_cost: 0.02287470528644592
  - scenario: fast
    seed: 71021
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.010148436929349355
    best_fixed_cost: 0.012330826170999348
  - scenario: fast
    seed: 71022
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 1.0200529012141084
    best_fixed_cost: 1.3738152882844168
  - scenario: fast
    seed: 71023
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 6.058789791601721
    best_fixed_cost: 6.93496354480825
  - scenario: fast
    seed: 71024
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.2271122957274518
    best_fixed_cost: 1.3710765987343567
  - scenario: fast
    seed: 71025
    m_c: 31.622776601683793
    b_c: 562341.3251903491
    total_cost: 3.1909160490993767
    best_fixed_cost: 3.745135188239074
  - scenario: fast
    seed: 71026
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.128927834589819
    best_fixed_cost: 5.822847028168538
  - scenario: fast
    seed: 71027
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 2.6369482201557894
    best_fixed_cost: 2.6371693253777932
  - scenario: fast
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.007049568510778469
    best_fixed_cost: 0.0070501553163541
  - scenario: fast
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009963769609245223
    best_fixed_cost: 0.009964356414820854
  - scenario: fast
    seed: 71030
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 3.535665203728568
    best_fixed_cost: 3.6148559828229487
  - scenario: fast
    seed: 71031
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.3522885498333546
    best_fixed_cost: 0.3608084179782362
  - scenario: slow_heavy
    seed: 71000
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.8122038396933958
    best_fixed_cost: 0.8137905773039263
  - scenario: slow_heavy
    seed: 71001
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 2.758461363954073
    best_fixed_cost: 3.3845959410055264
  - scenario: slow_heavy
    seed: 71002
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.6792835011172228
    best_fixed_cost: 1.024292213216112
  - scenario: slow_heavy
    seed: 71003
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.4735008681171896
    best_fixed_cost: 0.7626731237459182
  - scenario: slow_heavy
    seed: 71004
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.7430237586322828
    best_fixed_cost: 1.76089318441921
  - scenario: slow_heavy
    seed: 71005
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 1.031254602517878
    best_fixed_cost: 1.1236899884490636
  - scenario: slow_heavy
    seed: 71006
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.8463068878662694
    best_fixed_cost: 0.9990473611366328
  - scenario: slow_heavy
    seed: 71007
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.12207428286822977
    best_fixed_cost: 0.12207475231269027
  - scenario: slow_heavy
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1494394609902151
    best_fixed_cost: 0.1494399304346756
  - scenario: slow_heavy
    seed: 71009
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.33010137495014535
    best_fixed_cost: 0.47394032491818083
  - scenario: slow_heavy
    seed: 71010
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.9371311301648644
    best_fixed_cost: 2.291348250855694
  - scenario: slow_heavy
    seed: 71011
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.5285438153818718
    best_fixed_cost: 1.7168391620545016
  - scenario: slow_heavy
    seed: 71012
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 2.0828198250391683
    best_fixed_cost: 3.111071089794519
  - scenario: slow_heavy
    seed: 71013
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.2025694899372837
    best_fixed_cost: 0.20930466750409177
  - scenario: slow_heavy
    seed: 71014
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 1.2087795713681484
    best_fixed_cost: 1.342581744796515
  - scenario: slow_heavy
    seed: 71015
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.904218448900274
    best_fixed_cost: 1.948494618029139
  - scenario: slow_heavy
    seed: 71016
    m_c: 316.2277660168379
    b_c: 316.2277660168379
    total_cost: 0.23637495655139862
    best_fixed_cost: 0.2393536540424693
  - scenario: slow_heavy
    seed: 71017
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.19610607761795712
    best_fixed_cost: 0.19773506278793476
  - scenario: slow_heavy
    seed: 71018
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 1.0510095387736376
    best_fixed_cost: 1.1519965885838863
  - scenario: slow_heavy
    seed: 71019
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.19755662849015543
    best_fixed_cost: 0.4469987972600625
  - scenario: slow_heavy
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.19118652972506442
    best_fixed_cost: 0.19118699916952492
  - scenario: slow_heavy
    seed: 71021
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.5698472697239735
    best_fixed_cost: 0.6379709957966431
  - scenario: slow_heavy
    seed: 71022
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.33706815914943633
    best_fixed_cost: 0.43059914131163646
  - scenario: slow_heavy
    seed: 71023
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.5708330005717029
    best_fixed_cost: 0.7836841749203668
  - scenario: slow_heavy
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.24965195955488703
    best_fixed_cost: 0.3745720974526718
  - scenario: slow_heavy
    seed: 71025
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.3964766816043824
    best_fixed_cost: 0.539088802903166
  - scenario: slow_heavy
    seed: 71026
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.4037989950337517
    best_fixed_cost: 1.405165193468712
  - scenario: slow_heavy
    seed: 71027
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.4982499643928004
    best_fixed_cost: 1.5358665663008093
  - scenario: slow_heavy
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.13297705650520608
    best_fixed_cost: 0.13297752594966658
  - scenario: slow_heavy
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1724166253035328
    best_fixed_cost: 0.1724170947479933
  - scenario: slow_heavy
    seed: 71030
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 1.1046484974936208
    best_fixed_cost: 1.5167334247028215
  - scenario: slow_heavy
    seed: 71031
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.15462491931386244
    best_fixed_cost: 0.15462491931386244
  - scenario: slow_light
    seed: 71000
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.2901772230681732
    best_fixed_cost: 14.63505776922982
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.14572400154855458
    best_fixed_cost: 12.778301740836541
  - scenario: slow_light
    seed: 71002
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.2132345404557731
    best_fixed_cost: 5.305516977998049
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.19886440478293232
    best_fixed_cost: 0.6582476568418287
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.23110262057257708
    best_fixed_cost: 13.990952042042123
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.2125777345579711
    best_fixed_cost: 0.9520189277032336
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.17895275101835273
    best_fixed_cost: 7.1457610605773345
  - scenario: slow_light
    seed: 71007
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.13995865371312713
    best_fixed_cost: 6.674140920182938
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.17168265874489555
    best_fixed_cost: 12.081641058150298
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.2513285968069848
    best_fixed_cost: 19.49883267573064
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.3184188251389873
    best_fixed_cost: 0.4080301048631273
  - scenario: slow_light
    seed: 71011
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.35241946230685467
    best_fixed_cost: 14.208642994923876
  - scenario: slow_light
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.1662580336480682
    best_fixed_cost: 9.836742626431896
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.14529467143381608
    best_fixed_cost: 3.034598277057592
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.28307573235565076
    best_fixed_cost: 12.595956982086545
  - scenario: slow_light
    seed: 71015
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.20972916868953584
    best_fixed_cost: 3.1318716024830318
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.281676795672687
    best_fixed_cost: 13.474902380719355
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.21569252709608847
    best_fixed_cost: 7.27229314590942
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.2103624293518502
    best_fixed_cost: 5.712972273816947
  - scenario: slow_light
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.16621436644043486
    best_fixed_cost: 1.6239943335995919
  - scenario: slow_light
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.21577033765899853
    best_fixed_cost: 2.6706637778174955
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.1848092571259518
    best_fixed_cost: 4.8953648723117515
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.14169720461504848
    best_fixed_cost: 9.628483474630963
  - scenario: slow_light
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.1909670942941774
    best_fixed_cost: 13.539748082048408
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.12745764375980867
    best_fixed_cost: 17.890642930384516
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.17455465504660392
    best_fixed_cost: 0.1872252292534144
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.23089580332955414
    best_fixed_cost: 14.666604026947464
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.22414274686330316
    best_fixed_cost: 19.424909171007624
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.1589408588840693
    best_fixed_cost: 18.585683997825456
  - scenario: slow_light
    seed: 71029
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.21558427118643325
    best_fixed_cost: 13.104595334776448
  - scenario: slow_light
    seed: 71030
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.3261157389055785
    best_fixed_cost: 17.80615886563104
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.19655341245711108
    best_fixed_cost: 10.109552311927139
  - scenario: plant_spread
    seed: 71000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 12.08629328388529
    best_fixed_cost: 14.12862172370346
  - scenario: plant_spread
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 15.532917194040305
    best_fixed_cost: 18.57678656674089
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.12148603871783531
    best_fixed_cost: 0.15925620009125283
  - scenario: plant_spread
    seed: 71003
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 6.67261137398327
    best_fixed_cost: 7.9328854331137935
  - scenario: plant_spread
    seed: 71004
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 16.96898941329012
    best_fixed_cost: 18.65151087371374
  - scenario: plant_spread
    seed: 71005
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 1.355607946261769
    best_fixed_cost: 1.9841485044845664
  - scenario: plant_spread
    seed: 71006
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.9185703484490387
    best_fixed_cost: 1.0117361540813372
  - scenario: plant_spread
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 177.82794100389228
    total_cost: 3.5474678694237727
    best_fixed_cost: 3.8639893082357673
  - scenario: plant_spread
    seed: 71008
    m_c: 1000.0
    b_c: 56234.13251903491
    total_cost: 0.9372986805234985
    best_fixed_cost: 0.9437009690242104
  - scenario: plant_spread
    seed: 71009
    m_c: 31622.776601683792
    b_c: 5623.413251903491
    total_cost: 0.5011935596619806
    best_fixed_cost: 0.5215075849665599
  - scenario: plant_spread
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.080757389082136
    best_fixed_cost: 8.65313678965858
  - scenario: plant_spread
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.7517863632052855
    best_fixed_cost: 6.792133689779762
  - scenario: plant_spread
    seed: 71012
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 13.95287966551777
    best_fixed_cost: 17.487241527555142
  - scenario: plant_spread
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 10.122871352452256
    best_fixed_cost: 11.698478746000783
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.295330471756609
    best_fixed_cost: 0.32299681011993353
  - scenario: plant_spread
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 9.110353201939118
    best_fixed_cost: 11.926770468247648
  - scenario: plant_spread
    seed: 71016
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 1.4694667497882363
    best_fixed_cost: 2.562849098906995
  - scenario: plant_spread
    seed: 71017
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 6.267819840407165
    best_fixed_cost: 6.625996779989869
  - scenario: plant_spread
    seed: 71018
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 9.37109105638534
    best_fixed_cost: 14.386183809095767
  - scenario: plant_spread
    seed: 71019
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.3514627116338595
    best_fixed_cost: 0.3680431444846301
  - scenario: plant_spread
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.3222919510319008
    best_fixed_cost: 0.3222924204763613
  - scenario: plant_spread
    seed: 71021
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 5.273520057182907
    best_fixed_cost: 7.230292615974751
  - scenario: plant_spread
    seed: 71022
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 11.589034942078777
    best_fixed_cost: 13.655155998135923
  - scenario: plant_spread
    seed: 71023
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 13.713593089419106
    best_fixed_cost: 15.975627684124358
  - scenario: plant_spread
    seed: 71024
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 9.809321239741983
    best_fixed_cost: 12.920347095038403
  - scenario: plant_spread
    seed: 71025
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.832752984141859
    best_fixed_cost: 9.983202799545868
  - scenario: plant_spread
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.614348591681088
    best_fixed_cost: 9.883058561534876
  - scenario: plant_spread
    seed: 71027
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 12.608647365169297
    best_fixed_cost: 15.922304674062502
  - scenario: plant_spread
    seed: 71028
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 2.44618052033979
    best_fixed_cost: 2.477814257304759
  - scenario: plant_spread
    seed: 71029
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 2.3887618953667284
    best_fixed_cost: 3.044548380089562
  - scenario: plant_spread
    seed: 71030
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.3874467146624048
    best_fixed_cost: 1.5129770278313426
  - scenario: plant_spread
    seed: 71031
    m_c: 10.0
    b_c: 100000.0
    total_cost: 3.4675199425872507
    best_fixed_cost: 3.4760349263198873
  - scenario: noise_x2
    seed: 71000
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 10.487565043539986
    best_fixed_cost: 13.887828334574644
  - scenario: noise_x2
    seed: 71001
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 13.261308015504998
    best_fixed_cost: 18.34596482740661
  - scenario: noise_x2
    seed: 71002
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06354203127357878
    best_fixed_cost: 0.06361793477731154
  - scenario: noise_x2
    seed: 71003
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 5.80519122910614
    best_fixed_cost: 7.9484162086753845
  - scenario: noise_x2
    seed: 71004
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 15.537579708412425
    best_fixed_cost: 19.388177978927956
  - scenario: noise_x2
    seed: 71005
    m_c: 3162.2776601683795
    b_c: 3162277.660168379
    total_cost: 0.27531817610354986
    best_fixed_cost: 1.1520712696939304
  - scenario: noise_x2
    seed: 71006
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.5419582804703371
    best_fixed_cost: 1.7461158186201182
  - scenario: noise_x2
    seed: 71007
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.9609934891594548
    best_fixed_cost: 1.0891963283372375
  - scenario: noise_x2
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0640710910622843
    best_fixed_cost: 0.0640715605067448
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.1655623054505675
    best_fixed_cost: 1.5203734165494986
  - scenario: noise_x2
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.3111897632547755
    best_fixed_cost: 7.476172022766467
  - scenario: noise_x2
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.931512255030632
    best_fixed_cost: 7.1191395639899975
  - scenario: noise_x2
    seed: 71012
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 13.350270339588096
    best_fixed_cost: 17.415769024850107
  - scenario: noise_x2
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.811888587736902
    best_fixed_cost: 12.336971170176211
  - scenario: noise_x2
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.377221468499447
    best_fixed_cost: 3.254837203413709
  - scenario: noise_x2
    seed: 71015
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 8.420226500383547
    best_fixed_cost: 10.614246251459308
  - scenario: noise_x2
    seed: 71016
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.4590046618464126
    best_fixed_cost: 1.156865961388481
  - scenario: noise_x2
    seed: 71017
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 5.052357009544656
    best_fixed_cost: 5.803182269871217
  - scenario: noise_x2
    seed: 71018
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 10.639702042383467
    best_fixed_cost: 15.750455372906238
  - scenario: noise_x2
    seed: 71019
    m_c: 1000.0
    b_c: 3162277.660168379
    total_cost: 0.06649631907668585
    best_fixed_cost: 0.09984878888410012
  - scenario: noise_x2
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.07762074858986485
    best_fixed_cost: 0.07762121803432535
  - scenario: noise_x2
    seed: 71021
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 4.806824102431667
    best_fixed_cost: 6.065028972208747
  - scenario: noise_x2
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 10.427036519714953
    best_fixed_cost: 12.131239638015446
  - scenario: noise_x2
    seed: 71023
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 10.381617144590592
    best_fixed_cost: 13.320715221367559
  - scenario: noise_x2
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.599348940221413
    best_fixed_cost: 11.443912786721475
  - scenario: noise_x2
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 6.00134421364806
    best_fixed_cost: 7.841425955033277
  - scenario: noise_x2
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.454571043956491
    best_fixed_cost: 10.545615916428902
  - scenario: noise_x2
    seed: 71027
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 13.715023948625856
    best_fixed_cost: 17.737146401667097
  - scenario: noise_x2
    seed: 71028
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 2.3588596410882547
    best_fixed_cost: 2.4647432446629556
  - scenario: noise_x2
    seed: 71029
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.3442073508376239
    best_fixed_cost: 2.830749608052873
  - scenario: noise_x2
    seed: 71030
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 1.8641876682466945
    best_fixed_cost: 1.9454019222896926
  - scenario: noise_x2
    seed: 71031
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.7426371105901035
    best_fixed_cost: 0.8079181818583921
  - scenario: disturbances
    seed: 71000
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 11.540040995559796
    best_fixed_cost: 14.376366695952289
  - scenario: disturbances
    seed: 71001
    m_c: 10000.0
    b_c: 100000000.0
    total_cost: 13.283432796709281
    best_fixed_cost: 18.308440882144513
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.13789386447137972
    best_fixed_cost: 0.15441962978899226
  - scenario: disturbances
    seed: 71003
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 6.135010055803427
    best_fixed_cost: 8.079634329739118
  - scenario: disturbances
    seed: 71004
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 16.889835599745147
    best_fixed_cost: 19.636680664539107
  - scenario: disturbances
    seed: 71005
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 1.6439971418052188
    best_fixed_cost: 1.9514209509195306
  - scenario: disturbances
    seed: 71006
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.9512865018161587
    best_fixed_cost: 1.9801726288282882
  - scenario: disturbances
    seed: 71007
    m_c: 1.0
    b_c: 31622.776601683792
    total_cost: 2.9715254828802378
    best_fixed_cost: 2.985565967856935
  - scenario: disturbances
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.694079356467444
    best_fixed_cost: 0.6940798259119045
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.6937745518266925
    best_fixed_cost: 1.8131643677619333
  - scenario: disturbances
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.062809187923366
    best_fixed_cost: 8.58036928666363
  - scenario: disturbances
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.70290398491753
    best_fixed_cost: 6.629459774750654
  - scenario: disturbances
    seed: 71012
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 14.173479629450224
    best_fixed_cost: 17.492209334800272
  - scenario: disturbances
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.897156465095316
    best_fixed_cost: 12.351687038943455
  - scenario: disturbances
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.4634357228439018
    best_fixed_cost: 0.6895467643125605
  - scenario: disturbances
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 8.440403255213718
    best_fixed_cost: 11.697420858945755
  - scenario: disturbances
    seed: 71016
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.7910648098241329
    best_fixed_cost: 0.8090616044852095
  - scenario: disturbances
    seed: 71017
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 5.000320757151013
    best_fixed_cost: 5.758461080791988
  - scenario: disturbances
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 13.952266974242788
    best_fixed_cost: 16.165066246840652
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.24893931911484346
    best_fixed_cost: 0.28397279151900967
  - scenario: disturbances
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.5381942305114474
    best_fixed_cost: 0.538194699955908
  - scenario: disturbances
    seed: 71021
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 4.90222537836624
    best_fixed_cost: 6.118930048712271
  - scenario: disturbances
    seed: 71022
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 11.239667245489944
    best_fixed_cost: 11.897694752080964
  - scenario: disturbances
    seed: 71023
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 10.289902666547148
    best_fixed_cost: 13.31085549363005
  - scenario: disturbances
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 8.751153474633332
    best_fixed_cost: 11.578190455226146
  - scenario: disturbances
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 6.090280916245301
    best_fixed_cost: 7.96577804525825
  - scenario: disturbances
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.731449045514901
    best_fixed_cost: 9.107283516962765
  - scenario: disturbances
    seed: 71027
    m_c: 3162.2776601683795
    b_c: 31622776.60168379
    total_cost: 13.754861996764074
    best_fixed_cost: 17.760705056282124
  - scenario: disturbances
    seed: 71028
    m_c: 10.0
    b_c: 100000.0
    total_cost: 2.3307446041187796
    best_fixed_cost: 2.5583423908037255
  - scenario: disturbances
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.9946704605875711
    best_fixed_cost: 1.420289783719774
  - scenario: disturbances
    seed: 71030
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.901322962362076
    best_fixed_cost: 1.903425294550824
  - scenario: disturbances
    seed: 71031
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.181544222537879
    best_fixed_cost: 1.195752034186327
  open: true
- preference: 0.75
  oracle_const: 2.389530898988216
  best_fixed: 3.6331257061265476
  ratio: 0.6577066394809145
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.927439591977359
    best_fixed_cost: 3.1913845891126886
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.04872395980992226
    best_fixed_cost: 0.4460858375230991
  - scenario: load_ramps
    seed: 71002
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.608297917813305
    best_fixed_cost: 2.9926769161119395
  - scenario: load_ramps
    seed: 71003
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.15251485574956233
    best_fixed_cost: 0.19048082449317014
  - scenario: load_ramps
    seed: 71004
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.9584249420713595
    best_fixed_cost: 4.358222653516891
  - scenario: load_ramps
    seed: 71005
    m_c: 100.0
    b_c: 100000.0
    total_cost: 1.8269121436630684
    best_fixed_cost: 2.1952426378359244
  - scenario: load_ramps
    seed: 71006
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.025205642891193838
    best_fixed_cost: 0.040652465219927277
  - scenario: load_ramps
    seed: 71007
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.976743204671683
    best_fixed_cost: 5.6073329951496484
  - scenario: load_ramps
    seed: 71008
    m_c: 3162.2776601683795
    b_c: 1000.0
    total_cost: 0.32296678911357246
    best_fixed_cost: 0.3951296956292442
  - scenario: load_ramps
    seed: 71009
    m_c: 10.0
    b_c: 1000.0
    total_cost: 9.47418736741757
    best_fixed_cost: 9.613288095692882
  - scenario: load_ramps
    seed: 71010
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.078547082724232
    best_fixed_cost: 6.306505140903562
  - scenario: load_ramps
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.863468660847503
    best_fixed_cost: 3.3879014373939467
  - scenario: load_ramps
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.4118633573993953
    best_fixed_cost: 2.7597085808891055
  - scenario: load_ramps
    seed: 71013
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.354310704895927
    best_fixed_cost: 4.646096267186769
  - scenario: load_ramps
    seed: 71014
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.433528259139273
    best_fixed_cost: 5.292640467360336
  - scenario: load_ramps
    seed: 71015
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 4.195404407140188
    best_fixed_cost: 4.808073907001678
  - scenario: load_ramps
    seed: 71016
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 1.8758869108553735
    best_fixed_cost: 3.6382124853760605
  - scenario: load_ramps
    seed: 71017
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 3.482076703564518
    best_fixed_cost: 3.842342775832027
  - scenario: load_ramps
    seed: 71018
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.3187094620912365
    best_fixed_cost: 2.39939390875575
  - scenario: load_ramps
    seed: 71019
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 6.030335427606746
    best_fixed_cost: 6.030335427606746
  - scenario: load_ramps
    seed: 71020
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.43610005090625165
    best_fixed_cost: 0.5658646674802471
  - scenario: load_ramps
    seed: 71021
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.9964370318099602
    best_fixed_cost: 1.2070653265560924
  - scenario: load_ramps
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.06586659263497949
    best_fixed_cost: 0.07645136731213682
  - scenario: load_ramps
    seed: 71023
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.815296664470054
    best_fixed_cost: 7.988992702511989
  - scenario: load_ramps
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 1778.2794100389228
    total_cost: 0.8796660015853649
    best_fixed_cost: 0.9772441637903265
  - scenario: load_ramps
    seed: 71025
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.8102096217382249
    best_fixed_cost: 2.0758122159699335
  - scenario: load_ramps
    seed: 71026
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.267150332188519
    best_fixed_cost: 6.164370475918768
  - scenario: load_ramps
    seed: 71027
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.165205327008255
    best_fixed_cost: 7.046768972206509
  - scenario: load_ramps
    seed: 71028
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.747150806729577
    best_fixed_cost: 6.468828989698912
  - scenario: load_ramps
    seed: 71029
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.9211324868402532
    best_fixed_cost: 2.262124171680037
  - scenario: load_ramps
    seed: 71030
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.187451088572477
    best_fixed_cost: 6.251584100810165
  - scenario: load_ramps
    seed: 71031
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 5.556955802933472
    best_fixed_cost: 6.271412714743068
  - scenario: chirps
    seed: 71000
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 1.792251744443372
    best_fixed_cost: 8.196081637778482
  - scenario: chirps
    seed: 71001
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.05887623914387468
    best_fixed_cost: 0.7098419347755175
  - scenario: chirps
    seed: 71002
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.9501089127734175
    best_fixed_cost: 3.1232198123380983
  - scenario: chirps
    seed: 71003
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.449459559361542
    best_fixed_cost: 4.137016460690946
  - scenario: chirps
    seed: 71004
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.5809346138178593
    best_fixed_cost: 2.8003008378474474
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.1596934238614471
    best_fixed_cost: 5.019463274913445
  - scenario: chirps
    seed: 71006
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.30413822092930853
    best_fixed_cost: 0.4777000329415826
  - scenario: chirps
    seed: 71007
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2977057296947896
    best_fixed_cost: 2.439823928770513
  - scenario: chirps
    seed: 71008
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.73955342526083
    best_fixed_cost: 3.2879563537623544
  - scenario: chirps
    seed: 71009
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 3.977550077866911
    best_fixed_cost: 4.784676325047553
  - scenario: chirps
    seed: 71010
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 1.2040093645900378
    best_fixed_cost: 1.335604085083668
  - scenario: chirps
    seed: 71011
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.673422919709147
    best_fixed_cost: 6.289489593069836
  - scenario: chirps
    seed: 71012
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.2012812798082348
    best_fixed_cost: 1.2012812798082348
  - scenario: chirps
    seed: 71013
    m_c: 1000.0
    b_c: 1778.2794100389228
    total_cost: 0.28300108040457267
    best_fixed_cost: 0.3581856769522945
  - scenario: chirps
    seed: 71014
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 4.546543990421653
    best_fixed_cost: 5.924714355114783
  - scenario: chirps
    seed: 71015
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.122284437120514
    best_fixed_cost: 7.4026651826754835
  - scenario: chirps
    seed: 71016
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 2.7122913229956174
    best_fixed_cost: 3.7766272406645025
  - scenario: chirps
    seed: 71017
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.824623190678024
    best_fixed_cost: 5.653887501825006
  - scenario: chirps
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.165375750051211
    best_fixed_cost: 1.3932299054498318
  - scenario: chirps
    seed: 71019
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.3575491114399174
    best_fixed_cost: 4.165567229916086
  - scenario: chirps
    seed: 71020
    m_c: 10.0
    b_c: 100000.0
    total_cost: 1.4942915487182336
    best_fixed_cost: 1.6414615097633622
  - scenario: chirps
    seed: 71021
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.4829751162288272
    best_fixed_cost: 1.6874811876407907
  - scenario: chirps
    seed: 71022
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.005594750779354688
    best_fixed_cost: 0.007148654418243279
  - scenario: chirps
    seed: 71023
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 2.228547252143689
    best_fixed_cost: 2.570210062107482
  - scenario: chirps
    seed: 71024
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 1.2784610280165063
    best_fixed_cost: 1.5169593153208967
  - scenario: chirps
    seed: 71025
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.722103108835327
    best_fixed_cost: 3.191755642885391
  - scenario: chirps
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.5892926407891173
    best_fixed_cost: 4.361143486171004
  - scenario: chirps
    seed: 71027
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.06559537288613
    best_fixed_cost: 5.17293577772935
  - scenario: chirps
    seed: 71028
    m_c: 100.0
    b_c: 1778279.410038923
    total_cost: 0.07233858033770806
    best_fixed_cost: 2.346482970062623
  - scenario: chirps
    seed: 71029
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 1.5080769243544478
    best_fixed_cost: 1.5822559653011932
  - scenario: chirps
    seed: 71030
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 6.901915230954162
    best_fixed_cost: 7.597692538107894
  - scenario: chirps
    seed: 71031
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 4.788831270371202
    best_fixed_cost: 5.493592552795257
  - scenario: step_sequences
    seed: 71000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.705446540809531
    best_fixed_cost: 6.180433715072505
  - scenario: step_sequences
    seed: 71001
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 7.199593324160198
    best_fixed_cost: 7.37025985800192
  - scenario: step_sequences
    seed: 71002
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 6.499780527860825
    best_fixed_cost: 6.7755178130901905
  - scenario: step_sequences
    seed: 71003
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.45117716172024
    best_fixed_cost: 8.45117716172024
  - scenario: step_sequences
    seed: 71004
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.983134915138643
    best_fixed_cost: 4.119931123761088
  - scenario: step_sequences
    seed: 71005
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.105625191619454
    best_fixed_cost: 4.846301625047513
  - scenario: step_sequences
    seed: 71006
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.702067435113743
    best_fixed_cost: 3.8385003908398985
  - scenario: step_sequences
    seed: 71007
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.1261154339725503
    best_fixed_cost: 2.527849101289387
  - scenario: step_sequences
    seed: 71008
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.01374911546705
    best_fixed_cost: 6.308536041765872
  - scenario: step_sequences
    seed: 71009
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.271885021751095
    best_fixed_cost: 5.967977357051033
  - scenario: step_sequences
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.179103691467042
    best_fixed_cost: 4.6317887294055815
  - scenario: step_sequences
    seed: 71011
    m_c: 10.0
    b_c: 5623.413251903491
    total_cost: 5.991951789868609
    best_fixed_cost: 6.031317293484494
  - scenario: step_sequences
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.200151450109061
    best_fixed_cost: 7.204411353612092
  - scenario: step_sequences
    seed: 71013
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.6884663995187825
    best_fixed_cost: 4.033454419809815
  - scenario: step_sequences
    seed: 71014
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.992389799996209
    best_fixed_cost: 5.6538148020312615
  - scenario: step_sequences
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.9891279517448037
    best_fixed_cost: 3.0939219875565986
  - scenario: step_sequences
    seed: 71016
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.6621280355523855
    best_fixed_cost: 3.6621280355523855
  - scenario: step_sequences
    seed: 71017
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.019450594222407
    best_fixed_cost: 5.9298316206840935
  - scenario: step_sequences
    seed: 71018
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.314487697996615
    best_fixed_cost: 5.117881286359123
  - scenario: step_sequences
    seed: 71019
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.4453229349460437
    best_fixed_cost: 2.500816237873311
  - scenario: step_sequences
    seed: 71020
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.5565344754145998
    best_fixed_cost: 3.885814232079614
  - scenario: step_sequences
    seed: 71021
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 2.18425531088573
    best_fixed_cost: 4.048386878574047
  - scenario: step_sequences
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.4876760628262704
    best_fixed_cost: 2.8206002133027304
  - scenario: step_sequences
    seed: 71023
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.889095161344129
    best_fixed_cost: 3.889095161344129
  - scenario: step_sequences
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.829159457328693
    best_fixed_cost: 6.6817092326852725
  - scenario: step_sequences
    seed: 71025
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 2.9266473032172984
    best_fixed_cost: 3.303407215870232
  - scenario: step_sequences
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.688197404161579
    best_fixed_cost: 4.280013382149577
  - scenario: step_sequences
    seed: 71027
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.849307809496659
    best_fixed_cost: 1.9375931949441987
  - scenario: step_sequences
    seed: 71028
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.5017318675577678
    best_fixed_cost: 2.5728233053007696
  - scenario: step_sequences
    seed: 71029
    m_c: 10.0
    b_c: 1000.0
    total_cost: 9.28769467872615
    best_fixed_cost: 9.351180712526045
  - scenario: step_sequences
    seed: 71030
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 7.985902269177886
    best_fixed_cost: 7.985902269177886
  - scenario: step_sequences
    seed: 71031
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.6215030538105557
    best_fixed_cost: 2.7412504321241418
  - scenario: velocity_shapes
    seed: 71000
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.812810049787485
    best_fixed_cost: 1.8779994085604699
  - scenario: velocity_shapes
    seed: 71001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.223841076406688
    best_fixed_cost: 5.6875494528977
  - scenario: velocity_shapes
    seed: 71002
    m_c: 31622.776601683792
    b_c: 5623413.251903491
    total_cost: 0.011822323951359699
    best_fixed_cost: 0.0426267223729935
  - scenario: velocity_shapes
    seed: 71003
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4497231993256747
    best_fixed_cost: 3.4497231993256747
  - scenario: velocity_shapes
    seed: 71004
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.704767379861854
    best_fixed_cost: 3.819849311603771
  - scenario: velocity_shapes
    seed: 71005
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 1.5553127961756077
    best_fixed_cost: 4.114303735952647
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.7504123869316099
    best_fixed_cost: 1.0249782470367177
  - scenario: velocity_shapes
    seed: 71007
    m_c: 1000.0
    b_c: 100.0
    total_cost: 6.806885968011237
    best_fixed_cost: 6.834225069188019
  - scenario: velocity_shapes
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.01266031872755104
    best_fixed_cost: 0.012662542801601714
  - scenario: velocity_shapes
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.03232993296541706
    best_fixed_cost: 2.8727636923302944
  - scenario: velocity_shapes
    seed: 71010
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 2.5072925302087907
    best_fixed_cost: 3.122744750937808
  - scenario: velocity_shapes
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.280495399734171
    best_fixed_cost: 2.373547676877703
  - scenario: velocity_shapes
    seed: 71012
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 7.329155166877192
    best_fixed_cost: 8.547781403271344
  - scenario: velocity_shapes
    seed: 71013
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 8.364216804810177
    best_fixed_cost: 8.870291517197542
  - scenario: velocity_shapes
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.076733332017004
    best_fixed_cost: 3.2179500405592867
  - scenario: velocity_shapes
    seed: 71015
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 2.2719019061515477
    best_fixed_cost: 2.3254239454920618
  - scenario: velocity_shapes
    seed: 71016
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.6078306510683112
    best_fixed_cost: 0.7206664944195201
  - scenario: velocity_shapes
    seed: 71017
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0088790174839458
    best_fixed_cost: 0.008881241557996473
  - scenario: velocity_shapes
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.602099656539062
    best_fixed_cost: 2.849781769917546
  - scenario: velocity_shapes
    seed: 71019
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.007438705583767928
    best_fixed_cost: 0.007861741304741288
  - scenario: velocity_shapes
    seed: 71020
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.884789067007102
    best_fixed_cost: 6.018132881439838
  - scenario: velocity_shapes
    seed: 71021
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.844683874399131
    best_fixed_cost: 2.87498857171826
  - scenario: velocity_shapes
    seed: 71022
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.42805266043547985
    best_fixed_cost: 0.5476598805420483
  - scenario: velocity_shapes
    seed: 71023
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.009909065758100456
    best_fixed_cost: 0.00991128983215113
  - scenario: velocity_shapes
    seed: 71024
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.794072336241314
    best_fixed_cost: 2.837269796899854
  - scenario: velocity_shapes
    seed: 71025
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.7667500440035213
    best_fixed_cost: 1.8832507989147826
  - scenario: velocity_shapes
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.5020820240374846
    best_fixed_cost: 4.016397879977297
  - scenario: velocity_shapes
    seed: 71027
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 7.033060088648549
    best_fixed_cost: 7.538047294320317
  - scenario: velocity_shapes
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.03563782985517845
    best_fixed_cost: 1.658844818254151
  - scenario: velocity_shapes
    seed: 71029
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.1434865521128604
    best_fixed_cost: 2.8219924477584346
  - scenario: velocity_shapes
    seed: 71030
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.1643922288022288
    best_fixed_cost: 1.1270158194482698
  - scenario: velocity_shapes
    seed: 71031
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.15300961290839504
    best_fixed_cost: 0.2056376125010774
  - scenario: fast
    seed: 71000
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.424073109418024
    best_fixed_cost: 4.094181682731936
  - scenario: fast
    seed: 71001
    m_c: 10.0
    b_c: 1000.0
    total_cost: 6.392634567373337
    best_fixed_cost: 6.5667607232926395
  - scenario: fast
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 1.5912615230400842
    best_fixed_cost: 1.6743765795431236
  - scenario: fast
    seed: 71003
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.5544988151686748
    best_fixed_cost: 0.6479070950684661
  - scenario: fast
    seed: 71004
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.109833712112774
    best_fixed_cost: 2.836997154648562
  - scenario: fast
    seed: 71005
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.400834156464806
    best_fixed_cost: 1.6462304393642264
  - scenario: fast
    seed: 71006
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.005851075134469282
    best_fixed_cost: 0.007683659860559281
  - scenario: fast
    seed: 71007
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.06599824648810289
    best_fixed_cost: 0.08543298191963869
  - scenario: fast
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0026617375629017026
    best_fixed_cost: 0.0026659077017467158
  - scenario: fast
    seed: 71009
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.0038723866581099756
    best_fixed_cost: 0.013041869807506138
  - scenario: fast
    seed: 71010
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.339331282246666
    best_fixed_cost: 2.7010243161250544
  - scenario: fast
    seed: 71011
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.992279085396208
    best_fixed_cost: 2.409501480620484
  - scenario: fast
    seed: 71012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.725972571134632
    best_fixed_cost: 5.313934899780979
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.5131781436957467
    best_fixed_cost: 0.5810077930188022
  - scenario: fast
    seed: 71014
    m_c: 316.2277660168379
    b_c: 10000.0
    total_cost: 0.17046067681290827
    best_fixed_cost: 0.18020842831332537
  - scenario: fast
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.3110544414528587
    best_fixed_cost: 3.89625266039402
  - scenario: fast
    seed: 71016
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.2487054664265121
    best_fixed_cost: 0.2622155784515663
  - scenario: fast
    seed: 71017
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.7458213048124014
    best_fixed_cost: 0.868667372126347
  - scenario: fast
    seed: 71018
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.006431061285013901
    best_fixed_cost: 0.0076699330195867405
  - scenario: fast
    seed: 71019
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.002396478659887987
    best_fixed_cost: 0.0024006487987330003
  - scenario: fast
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.011437059240435145
    best_fixed_cost: 0.011441229379280158
  - scenario: fast
    seed: 71021
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.005959874762081075
    best_fixed_cost: 0.00839528714408129
  - scenario: fast
    seed: 71022
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.6448286838357625
    best_fixed_cost: 0.7531749684215907
  - scenario: fast
    seed: 71023
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.0548385681910126
    best_fixed_cost: 3.499288547471802
  - scenario: fast
    seed: 71024
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.652400212813522
    best_fixed_cost: 0.8658765370112432
  - scenario: fast
    seed: 71025
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.727436815882756
    best_fixed_cost: 1.8802671499325672
  - scenario: fast
    seed: 71026
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.5748330759104587
    best_fixed_cost: 3.1426563992978553
  - scenario: fast
    seed: 71027
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.376855243588601
    best_fixed_cost: 1.515553207145359
  - scenario: fast
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0035247842553892345
    best_fixed_cost: 0.0035289543942342476
  - scenario: fast
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004981884804622611
    best_fixed_cost: 0.0049860549434676245
  - scenario: fast
    seed: 71030
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7945835135596715
    best_fixed_cost: 1.8754671280520818
  - scenario: fast
    seed: 71031
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.2112073107705881
    best_fixed_cost: 0.248488702549834
  - scenario: slow_heavy
    seed: 71000
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.47959147952525016
    best_fixed_cost: 0.5376627064987076
  - scenario: slow_heavy
    seed: 71001
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 1.4078139558778417
    best_fixed_cost: 1.758361277739337
  - scenario: slow_heavy
    seed: 71002
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.4097790306243446
    best_fixed_cost: 0.5955198182189456
  - scenario: slow_heavy
    seed: 71003
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.383913465602477
    best_fixed_cost: 0.4233444578446335
  - scenario: slow_heavy
    seed: 71004
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.9365366429847205
    best_fixed_cost: 1.0829701276470656
  - scenario: slow_heavy
    seed: 71005
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.5625418310284405
    best_fixed_cost: 0.6191999935339467
  - scenario: slow_heavy
    seed: 71006
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.4231567827155166
    best_fixed_cost: 0.4903466383073873
  - scenario: slow_heavy
    seed: 71007
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.061037141434114886
    best_fixed_cost: 0.061040477545190895
  - scenario: slow_heavy
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.07471973049510755
    best_fixed_cost: 0.07472306660618357
  - scenario: slow_heavy
    seed: 71009
    m_c: 1.0
    b_c: 177.82794100389228
    total_cost: 0.17456890356646088
    best_fixed_cost: 0.2407404499602813
  - scenario: slow_heavy
    seed: 71010
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.9694945010536453
    best_fixed_cost: 1.2107868197537923
  - scenario: slow_heavy
    seed: 71011
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.7783768234647991
    best_fixed_cost: 0.9268101183450659
  - scenario: slow_heavy
    seed: 71012
    m_c: 1.0
    b_c: 177.82794100389228
    total_cost: 1.3223603737251495
    best_fixed_cost: 1.630277251642163
  - scenario: slow_heavy
    seed: 71013
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.10893830643441327
    best_fixed_cost: 0.14559837901809514
  - scenario: slow_heavy
    seed: 71014
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 0.6068920144290049
    best_fixed_cost: 0.71104211850893
  - scenario: slow_heavy
    seed: 71015
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.9523372912945662
    best_fixed_cost: 1.0732049337518264
  - scenario: slow_heavy
    seed: 71016
    m_c: 10000.0
    b_c: 5623.413251903491
    total_cost: 0.12630127261113858
    best_fixed_cost: 0.14574158480982694
  - scenario: slow_heavy
    seed: 71017
    m_c: 100000.0
    b_c: 17782.794100389227
    total_cost: 0.10385825632265404
    best_fixed_cost: 0.13459079279800842
  - scenario: slow_heavy
    seed: 71018
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 0.5255309219235481
    best_fixed_cost: 0.6086006715151582
  - scenario: slow_heavy
    seed: 71019
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.14519637745913103
    best_fixed_cost: 0.21725415333928172
  - scenario: slow_heavy
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.09559326486253221
    best_fixed_cost: 0.09559660097360823
  - scenario: slow_heavy
    seed: 71021
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.2849512257711087
    best_fixed_cost: 0.3165126390823614
  - scenario: slow_heavy
    seed: 71022
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.16915422223452153
    best_fixed_cost: 0.21771497639674456
  - scenario: slow_heavy
    seed: 71023
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.314137213076568
    best_fixed_cost: 0.4784304795677543
  - scenario: slow_heavy
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.14283152552786704
    best_fixed_cost: 0.2493237229970613
  - scenario: slow_heavy
    seed: 71025
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.24101427600239322
    best_fixed_cost: 0.34949724953501865
  - scenario: slow_heavy
    seed: 71026
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.7248836443097084
    best_fixed_cost: 0.7653215402362158
  - scenario: slow_heavy
    seed: 71027
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.7771999405193437
    best_fixed_cost: 0.8532661566724822
  - scenario: slow_heavy
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06648852825260304
    best_fixed_cost: 0.06649186436367906
  - scenario: slow_heavy
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.08633213285551906
    best_fixed_cost: 0.08633546896659508
  - scenario: slow_heavy
    seed: 71030
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.7003893054114598
    best_fixed_cost: 0.8050516961807013
  - scenario: slow_heavy
    seed: 71031
    m_c: 1000.0
    b_c: 3162.2776601683795
    total_cost: 0.08348143777320675
    best_fixed_cost: 0.09214747566433819
  - scenario: slow_light
    seed: 71000
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.15333642238251885
    best_fixed_cost: 12.927004439390425
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.07748725009865629
    best_fixed_cost: 10.23875486156547
  - scenario: slow_light
    seed: 71002
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.12552994359996664
    best_fixed_cost: 7.80757406543662
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.11119563622780301
    best_fixed_cost: 1.7239779073029602
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.14043785938428466
    best_fixed_cost: 10.32519267461858
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.12443737968864065
    best_fixed_cost: 2.4468914788887446
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.09612387486417788
    best_fixed_cost: 9.65920999389912
  - scenario: slow_light
    seed: 71007
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.0711778876618327
    best_fixed_cost: 5.905676303886025
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.08605935163938856
    best_fixed_cost: 11.729139900620966
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 56234132.51903491
    total_cost: 0.13630458928108954
    best_fixed_cost: 13.361549211399687
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.1848459440361021
    best_fixed_cost: 0.8305073004836993
  - scenario: slow_light
    seed: 71011
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.18969516797336297
    best_fixed_cost: 10.05775999492067
  - scenario: slow_light
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.08343309436467351
    best_fixed_cost: 10.560300602108216
  - scenario: slow_light
    seed: 71013
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.07621182884634851
    best_fixed_cost: 3.655432445890467
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.147029294194434
    best_fixed_cost: 9.56648296886339
  - scenario: slow_light
    seed: 71015
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.1346535161994718
    best_fixed_cost: 5.251229254183902
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.15201066231845223
    best_fixed_cost: 12.737911412125476
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.11715627239698029
    best_fixed_cost: 11.229819368069855
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.11554856498701346
    best_fixed_cost: 7.30609681525177
  - scenario: slow_light
    seed: 71019
    m_c: 10000.0
    b_c: 3162277.660168379
    total_cost: 0.08582209603699478
    best_fixed_cost: 3.4595448286821227
  - scenario: slow_light
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.10802685150569308
    best_fixed_cost: 2.862679992361137
  - scenario: slow_light
    seed: 71021
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.09503298289870944
    best_fixed_cost: 5.15003036616056
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.07802072729053955
    best_fixed_cost: 7.752740013578091
  - scenario: slow_light
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.10182335318052967
    best_fixed_cost: 9.91328260980593
  - scenario: slow_light
    seed: 71024
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.06944882681628613
    best_fixed_cost: 13.16534945661039
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.08921844147207601
    best_fixed_cost: 0.3124189823141147
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.11932436913394302
    best_fixed_cost: 12.87789637473505
  - scenario: slow_light
    seed: 71027
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.13032276830129771
    best_fixed_cost: 13.286032891635246
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 31622776.60168379
    total_cost: 0.0908279326554564
    best_fixed_cost: 13.180807442426138
  - scenario: slow_light
    seed: 71029
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.11955589861200583
    best_fixed_cost: 10.04600798525091
  - scenario: slow_light
    seed: 71030
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.17237048968903543
    best_fixed_cost: 13.186127361903619
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.111523719148707
    best_fixed_cost: 9.190905298878004
  - scenario: plant_spread
    seed: 71000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.043748982388881
    best_fixed_cost: 6.999850295818972
  - scenario: plant_spread
    seed: 71001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.95761126674689
    best_fixed_cost: 8.716903777421834
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.07008150852632929
    best_fixed_cost: 0.08353281651239455
  - scenario: plant_spread
    seed: 71003
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4558022494661227
    best_fixed_cost: 3.4558022494661227
  - scenario: plant_spread
    seed: 71004
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.53258557827732
    best_fixed_cost: 8.53258557827732
  - scenario: plant_spread
    seed: 71005
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.7760431227187753
    best_fixed_cost: 1.972639098869981
  - scenario: plant_spread
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.5589893308503213
    best_fixed_cost: 0.6737607634798143
  - scenario: plant_spread
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 177.82794100389228
    total_cost: 1.780977431862238
    best_fixed_cost: 2.0036081140537116
  - scenario: plant_spread
    seed: 71008
    m_c: 1000.0
    b_c: 56234.13251903491
    total_cost: 0.46877122612155336
    best_fixed_cost: 0.4847106415242078
  - scenario: plant_spread
    seed: 71009
    m_c: 3162.2776601683795
    b_c: 316.2277660168379
    total_cost: 0.5297398380044828
    best_fixed_cost: 0.6656549187743113
  - scenario: plant_spread
    seed: 71010
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 4.211336664624876
    best_fixed_cost: 4.211336664624876
  - scenario: plant_spread
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.390439997670524
    best_fixed_cost: 3.5821021579930634
  - scenario: plant_spread
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.231559596050873
    best_fixed_cost: 7.4275853706929444
  - scenario: plant_spread
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 5.116772142063288
    best_fixed_cost: 5.890069701190179
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.2570646224785334
    best_fixed_cost: 0.35514569830160875
  - scenario: plant_spread
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.911484392491221
    best_fixed_cost: 5.84877064026193
  - scenario: plant_spread
    seed: 71016
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 1.171567924367373
    best_fixed_cost: 1.8355906228185765
  - scenario: plant_spread
    seed: 71017
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 3.293628625628374
    best_fixed_cost: 3.5158919403859525
  - scenario: plant_spread
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.292409433247358
    best_fixed_cost: 7.322113820001992
  - scenario: plant_spread
    seed: 71019
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.21920990469179596
    best_fixed_cost: 0.29330701091177436
  - scenario: plant_spread
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.1611459755159504
    best_fixed_cost: 0.1611493116270264
  - scenario: plant_spread
    seed: 71021
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.0515295560036786
    best_fixed_cost: 3.0515295560036786
  - scenario: plant_spread
    seed: 71022
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 5.968007646203052
    best_fixed_cost: 6.921554989636571
  - scenario: plant_spread
    seed: 71023
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.94871391110835
    best_fixed_cost: 7.901855858447199
  - scenario: plant_spread
    seed: 71024
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 4.914625173215797
    best_fixed_cost: 5.4073155273195574
  - scenario: plant_spread
    seed: 71025
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 4.426765261704327
    best_fixed_cost: 4.426765261704327
  - scenario: plant_spread
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.416441255599147
    best_fixed_cost: 3.9824996827026173
  - scenario: plant_spread
    seed: 71027
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 6.3148221611665205
    best_fixed_cost: 6.3148221611665205
  - scenario: plant_spread
    seed: 71028
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 1.3075150793233556
    best_fixed_cost: 1.3393483126949275
  - scenario: plant_spread
    seed: 71029
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.9154291300253798
    best_fixed_cost: 2.1039776716804
  - scenario: plant_spread
    seed: 71030
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.7174122142544009
    best_fixed_cost: 0.7351162932040365
  - scenario: plant_spread
    seed: 71031
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 2.232407131921458
    best_fixed_cost: 2.2348959569616187
  - scenario: noise_x2
    seed: 71000
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 5.336659037716926
    best_fixed_cost: 6.602070177191706
  - scenario: noise_x2
    seed: 71001
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 7.9757970360972745
    best_fixed_cost: 8.534510250443484
  - scenario: noise_x2
    seed: 71002
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03177101563678939
    best_fixed_cost: 0.0330189756994626
  - scenario: noise_x2
    seed: 71003
    m_c: 316.2277660168379
    b_c: 5623.413251903491
    total_cost: 3.3311095117975267
    best_fixed_cost: 3.5427371583570157
  - scenario: noise_x2
    seed: 71004
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.728690012778241
    best_fixed_cost: 8.728690012778241
  - scenario: noise_x2
    seed: 71005
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.21113219839262437
    best_fixed_cost: 1.4395385517041497
  - scenario: noise_x2
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.9648904458250022
    best_fixed_cost: 1.0514690664425856
  - scenario: noise_x2
    seed: 71007
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.5234312758341315
    best_fixed_cost: 0.6311100910206623
  - scenario: noise_x2
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03203554553114215
    best_fixed_cost: 0.03203888164221816
  - scenario: noise_x2
    seed: 71009
    m_c: 10000.0
    b_c: 56234132.51903491
    total_cost: 0.08306568831055042
    best_fixed_cost: 1.6165717086695395
  - scenario: noise_x2
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.23595917290086
    best_fixed_cost: 3.633107883630431
  - scenario: noise_x2
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.4773836737811057
    best_fixed_cost: 3.739798249239897
  - scenario: noise_x2
    seed: 71012
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 7.240288609679642
    best_fixed_cost: 7.64702537922994
  - scenario: noise_x2
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.4320904280279105
    best_fixed_cost: 5.83378316009939
  - scenario: noise_x2
    seed: 71014
    m_c: 316.2277660168379
    b_c: 56234132.51903491
    total_cost: 0.1928656083668307
    best_fixed_cost: 2.7669539183312115
  - scenario: noise_x2
    seed: 71015
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 4.225419876318717
    best_fixed_cost: 4.826807417724298
  - scenario: noise_x2
    seed: 71016
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.39090231594751856
    best_fixed_cost: 0.9078182360067417
  - scenario: noise_x2
    seed: 71017
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.626601610470505
    best_fixed_cost: 3.032055153576543
  - scenario: noise_x2
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 6.818311336372329
    best_fixed_cost: 7.501359824059689
  - scenario: noise_x2
    seed: 71019
    m_c: 100.0
    b_c: 562341.3251903491
    total_cost: 0.04319351357716841
    best_fixed_cost: 0.05647843371007125
  - scenario: noise_x2
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03881037429493243
    best_fixed_cost: 0.038813710406008436
  - scenario: noise_x2
    seed: 71021
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.4537155692366945
    best_fixed_cost: 2.52418571273358
  - scenario: noise_x2
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 5.275413337292606
    best_fixed_cost: 5.972381359250523
  - scenario: noise_x2
    seed: 71023
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 5.2829155011380395
    best_fixed_cost: 6.529971530662789
  - scenario: noise_x2
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.30496283281471
    best_fixed_cost: 4.970177902933506
  - scenario: noise_x2
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 3.005177415153798
    best_fixed_cost: 3.6033342682474476
  - scenario: noise_x2
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.353605519685223
    best_fixed_cost: 4.077131101196145
  - scenario: noise_x2
    seed: 71027
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.563680770705339
    best_fixed_cost: 7.793956113003253
  - scenario: noise_x2
    seed: 71028
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.5597225007406896
    best_fixed_cost: 1.580333944459437
  - scenario: noise_x2
    seed: 71029
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.3187140952668541
    best_fixed_cost: 2.2485664685043987
  - scenario: noise_x2
    seed: 71030
    m_c: 3.1622776601683795
    b_c: 56234.13251903491
    total_cost: 1.029912193371545
    best_fixed_cost: 1.1380121332082331
  - scenario: noise_x2
    seed: 71031
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.5698481415232324
    best_fixed_cost: 0.6739379557377083
  - scenario: disturbances
    seed: 71000
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 5.867729567721599
    best_fixed_cost: 7.000224048816534
  - scenario: disturbances
    seed: 71001
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 7.939975455820191
    best_fixed_cost: 8.468060066395303
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.07283410742740043
    best_fixed_cost: 0.08397097128752005
  - scenario: disturbances
    seed: 71003
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.482670547076947
    best_fixed_cost: 3.5392469558519952
  - scenario: disturbances
    seed: 71004
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 8.725480357881477
    best_fixed_cost: 8.725480357881477
  - scenario: disturbances
    seed: 71005
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 1.0342438433950176
    best_fixed_cost: 1.8637683773439626
  - scenario: disturbances
    seed: 71006
    m_c: 100.0
    b_c: 10000.0
    total_cost: 1.1729455222954897
    best_fixed_cost: 1.2341454684561395
  - scenario: disturbances
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 1.4933832460231407
    best_fixed_cost: 1.5923610689005188
  - scenario: disturbances
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.347039678233722
    best_fixed_cost: 0.347043014344798
  - scenario: disturbances
    seed: 71009
    m_c: 10.0
    b_c: 100000.0
    total_cost: 0.9455743977437909
    best_fixed_cost: 1.5451055111553438
  - scenario: disturbances
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.2870603219038665
    best_fixed_cost: 3.9864435430298415
  - scenario: disturbances
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.89200927737509
    best_fixed_cost: 3.0685508957783663
  - scenario: disturbances
    seed: 71012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 7.450566413295022
    best_fixed_cost: 7.740445700026845
  - scenario: disturbances
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.475411319405524
    best_fixed_cost: 5.979206214605313
  - scenario: disturbances
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.24174592580207918
    best_fixed_cost: 0.31111177912564214
  - scenario: disturbances
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 4.5313323265859955
    best_fixed_cost: 5.600549019088561
  - scenario: disturbances
    seed: 71016
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.5136789435570891
    best_fixed_cost: 0.631273189669448
  - scenario: disturbances
    seed: 71017
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.5653160979198963
    best_fixed_cost: 3.0703773250176676
  - scenario: disturbances
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 7.123803700241175
    best_fixed_cost: 7.760442731078611
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.12569960970215244
    best_fixed_cost: 0.1524177820967417
  - scenario: disturbances
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.2690971152557237
    best_fixed_cost: 0.2691004513667997
  - scenario: disturbances
    seed: 71021
    m_c: 10.0
    b_c: 562.341325190349
    total_cost: 2.4697499028225343
    best_fixed_cost: 2.5519473531296075
  - scenario: disturbances
    seed: 71022
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 5.782054983987303
    best_fixed_cost: 6.382410770274332
  - scenario: disturbances
    seed: 71023
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 5.165058339989646
    best_fixed_cost: 6.6471093236818595
  - scenario: disturbances
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 4.3773326104031405
    best_fixed_cost: 5.12563703096916
  - scenario: disturbances
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 3.0485911660553207
    best_fixed_cost: 3.7897672927184973
  - scenario: disturbances
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.4243776825812406
    best_fixed_cost: 4.01616383207287
  - scenario: disturbances
    seed: 71027
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 7.727419013911704
    best_fixed_cost: 7.832148053478036
  - scenario: disturbances
    seed: 71028
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 1.2877173178966637
    best_fixed_cost: 1.6518467209782564
  - scenario: disturbances
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.8193636508910335
    best_fixed_cost: 1.3710727760239296
  - scenario: disturbances
    seed: 71030
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 1.0454784025547756
    best_fixed_cost: 1.074354384936981
  - scenario: disturbances
    seed: 71031
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.7607603750960578
    best_fixed_cost: 0.8447145465875465
  open: true
- preference: 0.9
  oracle_const: 1.029988172196751
  best_fixed: 1.5631022192136839
  ratio: 0.6589384619483715
  episodes:
  - scenario: load_ramps
    seed: 71000
    m_c: 1000.0
    b_c: 316227.7660168379
    total_cost: 0.6406290773128376
    best_fixed_cost: 1.4957680051328222
  - scenario: load_ramps
    seed: 71001
    m_c: 3162.2776601683795
    b_c: 5623413.251903491
    total_cost: 0.019767606898491986
    best_fixed_cost: 0.1832403217922698
  - scenario: load_ramps
    seed: 71002
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.0659603206554151
    best_fixed_cost: 1.2479834546524855
  - scenario: load_ramps
    seed: 71003
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.07777803795287504
    best_fixed_cost: 0.0855027313726286
  - scenario: load_ramps
    seed: 71004
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.5893687192781338
    best_fixed_cost: 1.7485080395782864
  - scenario: load_ramps
    seed: 71005
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.7922596587997276
    best_fixed_cost: 0.8822772371238112
  - scenario: load_ramps
    seed: 71006
    m_c: 100.0
    b_c: 1000000.0
    total_cost: 0.02445800296689823
    best_fixed_cost: 0.03430383183481676
  - scenario: load_ramps
    seed: 71007
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.0169636705531278
    best_fixed_cost: 2.306827970895131
  - scenario: load_ramps
    seed: 71008
    m_c: 3162.2776601683795
    b_c: 100.0
    total_cost: 0.1587742874345073
    best_fixed_cost: 0.24051039096941257
  - scenario: load_ramps
    seed: 71009
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.9264041066308177
    best_fixed_cost: 3.9264041066308177
  - scenario: load_ramps
    seed: 71010
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.462628661119201
    best_fixed_cost: 2.5538117967315763
  - scenario: load_ramps
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1875836737388665
    best_fixed_cost: 1.4106433623972852
  - scenario: load_ramps
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.015502252901226
    best_fixed_cost: 1.1040609097832146
  - scenario: load_ramps
    seed: 71013
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7563561913390788
    best_fixed_cost: 1.8857124952087911
  - scenario: load_ramps
    seed: 71014
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.8504764163292233
    best_fixed_cost: 2.211319391806542
  - scenario: load_ramps
    seed: 71015
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 1.7145833259539225
    best_fixed_cost: 1.9320106992763315
  - scenario: load_ramps
    seed: 71016
    m_c: 31622.776601683792
    b_c: 100000.0
    total_cost: 0.9395368520981142
    best_fixed_cost: 1.5095441877000726
  - scenario: load_ramps
    seed: 71017
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 2.289712181290787
    best_fixed_cost: 2.3265635168277794
  - scenario: load_ramps
    seed: 71018
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.9285930976484612
    best_fixed_cost: 0.9608969346796997
  - scenario: load_ramps
    seed: 71019
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.4234624996992338
    best_fixed_cost: 2.4234624996992338
  - scenario: load_ramps
    seed: 71020
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.18778304386132347
    best_fixed_cost: 0.226862246492423
  - scenario: load_ramps
    seed: 71021
    m_c: 31.622776601683793
    b_c: 56234.13251903491
    total_cost: 0.4207607026447959
    best_fixed_cost: 0.48305343585159494
  - scenario: load_ramps
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.02634943816512462
    best_fixed_cost: 0.030660387564688845
  - scenario: load_ramps
    seed: 71023
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.7523464771308728
    best_fixed_cost: 3.2260272069733458
  - scenario: load_ramps
    seed: 71024
    m_c: 1000.0
    b_c: 100.0
    total_cost: 0.40154636304660996
    best_fixed_cost: 0.5758891224715921
  - scenario: load_ramps
    seed: 71025
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.7572998462197424
    best_fixed_cost: 0.8686572814351983
  - scenario: load_ramps
    seed: 71026
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.1273826313741013
    best_fixed_cost: 2.521469613327046
  - scenario: load_ramps
    seed: 71027
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.472025061035208
    best_fixed_cost: 2.8193245381094254
  - scenario: load_ramps
    seed: 71028
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.8919732985145394
    best_fixed_cost: 3.2312568687427494
  - scenario: load_ramps
    seed: 71029
    m_c: 100000.0
    b_c: 100000.0
    total_cost: 0.5092266987681154
    best_fixed_cost: 0.9054050383177785
  - scenario: load_ramps
    seed: 71030
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.4073725557763375
    best_fixed_cost: 3.0362690667973813
  - scenario: load_ramps
    seed: 71031
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 2.257094713086238
    best_fixed_cost: 2.584459370385056
  - scenario: chirps
    seed: 71000
    m_c: 1000.0
    b_c: 177827.94100389228
    total_cost: 1.0613519996457452
    best_fixed_cost: 3.4833007410275463
  - scenario: chirps
    seed: 71001
    m_c: 316.2277660168379
    b_c: 17782794.100389227
    total_cost: 0.025016108648940803
    best_fixed_cost: 0.3715656642056098
  - scenario: chirps
    seed: 71002
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.2158420745764662
    best_fixed_cost: 1.2816192667463904
  - scenario: chirps
    seed: 71003
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.757157610244252
    best_fixed_cost: 2.15876221529825
  - scenario: chirps
    seed: 71004
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1016091059414985
    best_fixed_cost: 1.1844101022725604
  - scenario: chirps
    seed: 71005
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.1380703648382672
    best_fixed_cost: 2.8356201207604808
  - scenario: chirps
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.1331773139371526
    best_fixed_cost: 0.1910813476210634
  - scenario: chirps
    seed: 71007
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.9288678903870489
    best_fixed_cost: 0.993448385883407
  - scenario: chirps
    seed: 71008
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1362513339710552
    best_fixed_cost: 1.315183875949372
  - scenario: chirps
    seed: 71009
    m_c: 316.2277660168379
    b_c: 56234.13251903491
    total_cost: 1.7455807896914581
    best_fixed_cost: 1.9171141689944093
  - scenario: chirps
    seed: 71010
    m_c: 3162.2776601683795
    b_c: 1778.2794100389228
    total_cost: 0.5875491792496638
    best_fixed_cost: 0.6358561789836914
  - scenario: chirps
    seed: 71011
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.2804502367312334
    best_fixed_cost: 2.5284159660201566
  - scenario: chirps
    seed: 71012
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.48122145640592434
    best_fixed_cost: 0.48122145640592434
  - scenario: chirps
    seed: 71013
    m_c: 316.2277660168379
    b_c: 562.341325190349
    total_cost: 0.1714431994293378
    best_fixed_cost: 0.3029189417133081
  - scenario: chirps
    seed: 71014
    m_c: 3.1622776601683795
    b_c: 1000.0
    total_cost: 1.9119652196936106
    best_fixed_cost: 2.3756103181611223
  - scenario: chirps
    seed: 71015
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.8555310743900773
    best_fixed_cost: 2.9667575056316786
  - scenario: chirps
    seed: 71016
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 1.211676731984465
    best_fixed_cost: 1.5374570042277582
  - scenario: chirps
    seed: 71017
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.1204143332689958
    best_fixed_cost: 2.4764535486847614
  - scenario: chirps
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.5068480415554195
    best_fixed_cost: 0.6260944133608256
  - scenario: chirps
    seed: 71019
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3629562237919355
    best_fixed_cost: 1.731209460600155
  - scenario: chirps
    seed: 71020
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.6189454536439758
    best_fixed_cost: 0.657330531068737
  - scenario: chirps
    seed: 71021
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.5932025596463956
    best_fixed_cost: 0.6749938095007465
  - scenario: chirps
    seed: 71022
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.0022380114228596087
    best_fixed_cost: 0.0028607962117277153
  - scenario: chirps
    seed: 71023
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.3472982426982834
    best_fixed_cost: 1.3795797555385418
  - scenario: chirps
    seed: 71024
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.5385967830843722
    best_fixed_cost: 0.6067851005025661
  - scenario: chirps
    seed: 71025
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1069802022719444
    best_fixed_cost: 1.3114539217337826
  - scenario: chirps
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.5053957938832134
    best_fixed_cost: 1.868758375270675
  - scenario: chirps
    seed: 71027
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.144569577897529
    best_fixed_cost: 2.2409546554872835
  - scenario: chirps
    seed: 71028
    m_c: 316.2277660168379
    b_c: 1000000.0
    total_cost: 0.04505031188842855
    best_fixed_cost: 1.0402560809947246
  - scenario: chirps
    seed: 71029
    m_c: 3162.2776601683795
    b_c: 1000.0
    total_cost: 1.2326293452450399
    best_fixed_cost: 1.3651864937023297
  - scenario: chirps
    seed: 71030
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.7820076434209984
    best_fixed_cost: 3.0500085282879477
  - scenario: chirps
    seed: 71031
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.917612337805606
    best_fixed_cost: 2.1996271723339156
  - scenario: step_sequences
    seed: 71000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.492922454738171
    best_fixed_cost: 2.7587183882566073
  - scenario: step_sequences
    seed: 71001
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.907064383872421
    best_fixed_cost: 2.955033985476577
  - scenario: step_sequences
    seed: 71002
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 2.6072090949330584
    best_fixed_cost: 2.7112429064537205
  - scenario: step_sequences
    seed: 71003
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4560749045524344
    best_fixed_cost: 3.4560749045524344
  - scenario: step_sequences
    seed: 71004
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.7012109784771974
    best_fixed_cost: 1.768533231712297
  - scenario: step_sequences
    seed: 71005
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.7933306869648036
    best_fixed_cost: 2.0815730062681905
  - scenario: step_sequences
    seed: 71006
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.5401565921044893
    best_fixed_cost: 1.6006450625110822
  - scenario: step_sequences
    seed: 71007
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.866936254995275
    best_fixed_cost: 1.0274641651491672
  - scenario: step_sequences
    seed: 71008
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0191128724855067
    best_fixed_cost: 2.524004961789488
  - scenario: step_sequences
    seed: 71009
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.1724279479102293
    best_fixed_cost: 2.441513959309913
  - scenario: step_sequences
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.9257008032282084
    best_fixed_cost: 2.1418980881739924
  - scenario: step_sequences
    seed: 71011
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.673744587918266
    best_fixed_cost: 2.673744587918266
  - scenario: step_sequences
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.7562261450170333
    best_fixed_cost: 3.224340827328318
  - scenario: step_sequences
    seed: 71013
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.1939951754224225
    best_fixed_cost: 2.4781932736026446
  - scenario: step_sequences
    seed: 71014
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0075122803303613
    best_fixed_cost: 2.273226371152646
  - scenario: step_sequences
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.2044908675240134
    best_fixed_cost: 1.2518083375285438
  - scenario: step_sequences
    seed: 71016
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.0542703321352693
    best_fixed_cost: 2.0764413219399667
  - scenario: step_sequences
    seed: 71017
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.032061155450475
    best_fixed_cost: 2.4070705827483705
  - scenario: step_sequences
    seed: 71018
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.748445427730662
    best_fixed_cost: 2.072861527750351
  - scenario: step_sequences
    seed: 71019
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.0680033695014237
    best_fixed_cost: 1.12175491422245
  - scenario: step_sequences
    seed: 71020
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.9353548356389045
    best_fixed_cost: 2.159428364431227
  - scenario: step_sequences
    seed: 71021
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 1.0382574266244817
    best_fixed_cost: 1.675860560441096
  - scenario: step_sequences
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.0417728536754234
    best_fixed_cost: 1.2107740116643193
  - scenario: step_sequences
    seed: 71023
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.6178971868307122
    best_fixed_cost: 1.6178971868307122
  - scenario: step_sequences
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.3410221860664695
    best_fixed_cost: 2.687545341786942
  - scenario: step_sequences
    seed: 71025
    m_c: 3.1622776601683795
    b_c: 31622.776601683792
    total_cost: 1.2432413498231898
    best_fixed_cost: 1.321778628054492
  - scenario: step_sequences
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.495672009669591
    best_fixed_cost: 1.7383886127510613
  - scenario: step_sequences
    seed: 71027
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.7483823862298707
    best_fixed_cost: 0.7839241615268192
  - scenario: step_sequences
    seed: 71028
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.1513920933965418
    best_fixed_cost: 1.2172865534805113
  - scenario: step_sequences
    seed: 71029
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 3.7996359406248774
    best_fixed_cost: 3.814808367193195
  - scenario: step_sequences
    seed: 71030
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.260070225439371
    best_fixed_cost: 3.260070225439371
  - scenario: step_sequences
    seed: 71031
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.0532407463501636
    best_fixed_cost: 1.0995030934542547
  - scenario: velocity_shapes
    seed: 71000
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.9410789833460571
    best_fixed_cost: 0.9582805893855009
  - scenario: velocity_shapes
    seed: 71001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.1585547221267785
    best_fixed_cost: 2.2853342546109863
  - scenario: velocity_shapes
    seed: 71002
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.004774464928950223
    best_fixed_cost: 0.017052023393627803
  - scenario: velocity_shapes
    seed: 71003
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.3947577280863113
    best_fixed_cost: 1.3947577280863113
  - scenario: velocity_shapes
    seed: 71004
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 1.2782507385164192
    best_fixed_cost: 1.7617918760699154
  - scenario: velocity_shapes
    seed: 71005
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 1.6730507176554827
    best_fixed_cost: 1.940387798448646
  - scenario: velocity_shapes
    seed: 71006
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.3476297861620927
    best_fixed_cost: 0.42449073716151237
  - scenario: velocity_shapes
    seed: 71007
    m_c: 1000.0
    b_c: 100.0
    total_cost: 2.793583560221258
    best_fixed_cost: 2.823293193465658
  - scenario: velocity_shapes
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.005064127491020415
    best_fixed_cost: 0.005066351565071089
  - scenario: velocity_shapes
    seed: 71009
    m_c: 10000.0
    b_c: 17782794.100389227
    total_cost: 0.013244859899916424
    best_fixed_cost: 1.4575216053536981
  - scenario: velocity_shapes
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3840837565497135
    best_fixed_cost: 1.4712389341814354
  - scenario: velocity_shapes
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.9196331701694797
    best_fixed_cost: 0.9593604869649943
  - scenario: velocity_shapes
    seed: 71012
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 3.099342962647878
    best_fixed_cost: 3.559017089714147
  - scenario: velocity_shapes
    seed: 71013
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.353080790472324
    best_fixed_cost: 3.5547709095058404
  - scenario: velocity_shapes
    seed: 71014
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.03415396139551229
    best_fixed_cost: 1.5510899584721385
  - scenario: velocity_shapes
    seed: 71015
    m_c: 3.1622776601683795
    b_c: 10000.0
    total_cost: 0.9386884286257302
    best_fixed_cost: 0.9432387715524596
  - scenario: velocity_shapes
    seed: 71016
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.29269059769869876
    best_fixed_cost: 0.3134876646452617
  - scenario: velocity_shapes
    seed: 71017
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.003551606993578319
    best_fixed_cost: 0.003553831067628993
  - scenario: velocity_shapes
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.1016945255400348
    best_fixed_cost: 1.226702690598651
  - scenario: velocity_shapes
    seed: 71019
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.0029796948592750064
    best_fixed_cost: 0.003146030966326919
  - scenario: velocity_shapes
    seed: 71020
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.416202723955427
    best_fixed_cost: 2.4758001095114697
  - scenario: velocity_shapes
    seed: 71021
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.1500354563060913
    best_fixed_cost: 1.1841926238528369
  - scenario: velocity_shapes
    seed: 71022
    m_c: 31.622776601683793
    b_c: 177827.94100389228
    total_cost: 0.18383854671987584
    best_fixed_cost: 0.21906532633721604
  - scenario: velocity_shapes
    seed: 71023
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.003963626303240182
    best_fixed_cost: 0.003965850377290856
  - scenario: velocity_shapes
    seed: 71024
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.1356766268771432
    best_fixed_cost: 1.1356766268771432
  - scenario: velocity_shapes
    seed: 71025
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.8575592232217218
    best_fixed_cost: 0.9661523290779074
  - scenario: velocity_shapes
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4930049853319054
    best_fixed_cost: 1.6072901891652156
  - scenario: velocity_shapes
    seed: 71027
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.8863898379976343
    best_fixed_cost: 3.10649064927364
  - scenario: velocity_shapes
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.014264716909770424
    best_fixed_cost: 0.7513736222128006
  - scenario: velocity_shapes
    seed: 71029
    m_c: 316.2277660168379
    b_c: 562341.3251903491
    total_cost: 0.11551459913782763
    best_fixed_cost: 1.3301593567836023
  - scenario: velocity_shapes
    seed: 71030
    m_c: 1000.0
    b_c: 1000000.0
    total_cost: 0.1495237117677877
    best_fixed_cost: 0.5705385534651448
  - scenario: velocity_shapes
    seed: 71031
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.07332880409009519
    best_fixed_cost: 0.0829415792408973
  - scenario: fast
    seed: 71000
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.3792274100915143
    best_fixed_cost: 1.6568605097076445
  - scenario: fast
    seed: 71001
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.5593366526138457
    best_fixed_cost: 2.639787772713032
  - scenario: fast
    seed: 71002
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 0.6463995901126312
    best_fixed_cost: 0.6785215185293725
  - scenario: fast
    seed: 71003
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.23177256942324168
    best_fixed_cost: 0.26591923613801494
  - scenario: fast
    seed: 71004
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.1271293204548571
    best_fixed_cost: 1.7767174039278277
  - scenario: fast
    seed: 71005
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.6094056275420195
    best_fixed_cost: 0.7070892746381829
  - scenario: fast
    seed: 71006
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.00237153319295869
    best_fixed_cost: 0.0030759660275307193
  - scenario: fast
    seed: 71007
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.03288908419330939
    best_fixed_cost: 0.0396018418293786
  - scenario: fast
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0010646950251606809
    best_fixed_cost: 0.0010688651640056942
  - scenario: fast
    seed: 71009
    m_c: 316.2277660168379
    b_c: 5623413.251903491
    total_cost: 0.0015521333653100151
    best_fixed_cost: 0.0052192500063094616
  - scenario: fast
    seed: 71010
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.0432811113377283
    best_fixed_cost: 1.1652400456980465
  - scenario: fast
    seed: 71011
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.8443991751522911
    best_fixed_cost: 1.0981892728329978
  - scenario: fast
    seed: 71012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.91045975765821
    best_fixed_cost: 2.1691090505269175
  - scenario: fast
    seed: 71013
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.24570134206837457
    best_fixed_cost: 0.2701993899209137
  - scenario: fast
    seed: 71014
    m_c: 100.0
    b_c: 3162.2776601683795
    total_cost: 0.10980269560089073
    best_fixed_cost: 0.15279114693984075
  - scenario: fast
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3765612084346435
    best_fixed_cost: 1.5803116031003033
  - scenario: fast
    seed: 71016
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 0.14619489665058147
    best_fixed_cost: 0.1664380168172917
  - scenario: fast
    seed: 71017
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.3221691063000207
    best_fixed_cost: 0.3555238596774829
  - scenario: fast
    seed: 71018
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.0030216171507938226
    best_fixed_cost: 0.003352909085382097
  - scenario: fast
    seed: 71019
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0009585914639551946
    best_fixed_cost: 0.0009627616028002079
  - scenario: fast
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.004574823696174057
    best_fixed_cost: 0.00457899383501907
  - scenario: fast
    seed: 71021
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.0027021739666029084
    best_fixed_cost: 0.003404088633176488
  - scenario: fast
    seed: 71022
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.26710025404647453
    best_fixed_cost: 0.3012768839090493
  - scenario: fast
    seed: 71023
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.221971240565066
    best_fixed_cost: 1.3997184945516898
  - scenario: fast
    seed: 71024
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.27421594232660473
    best_fixed_cost: 0.34635311688780424
  - scenario: fast
    seed: 71025
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.6927286979615206
    best_fixed_cost: 0.753967029106841
  - scenario: fast
    seed: 71026
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.042376220702843
    best_fixed_cost: 1.2843476242430276
  - scenario: fast
    seed: 71027
    m_c: 100.0
    b_c: 31622.776601683792
    total_cost: 0.5521099953216607
    best_fixed_cost: 0.6062237849414506
  - scenario: fast
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.0014099137021556934
    best_fixed_cost: 0.0014140838410007068
  - scenario: fast
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.001992753921849044
    best_fixed_cost: 0.001996924060694057
  - scenario: fast
    seed: 71030
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.748720230155698
    best_fixed_cost: 0.7941655626532004
  - scenario: fast
    seed: 71031
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.11791135141327175
    best_fixed_cost: 0.13521955654862583
  - scenario: slow_heavy
    seed: 71000
    m_c: 31622.776601683792
    b_c: 17782.794100389227
    total_cost: 0.2411243314262442
    best_fixed_cost: 0.2833925229460603
  - scenario: slow_heavy
    seed: 71001
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.563132797351251
    best_fixed_cost: 0.7033465127623802
  - scenario: slow_heavy
    seed: 71002
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.18792049587029167
    best_fixed_cost: 0.23822217277818603
  - scenario: slow_heavy
    seed: 71003
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 0.1544448275397081
    best_fixed_cost: 0.1693819737264325
  - scenario: slow_heavy
    seed: 71004
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.4526443735961831
    best_fixed_cost: 0.5951189942541864
  - scenario: slow_heavy
    seed: 71005
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.22859580817137942
    best_fixed_cost: 0.2578867661310953
  - scenario: slow_heavy
    seed: 71006
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.16926671962506487
    best_fixed_cost: 0.1971451761438592
  - scenario: slow_heavy
    seed: 71007
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02441485657364595
    best_fixed_cost: 0.024418192684721958
  - scenario: slow_heavy
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.029887892198043012
    best_fixed_cost: 0.02989122830911902
  - scenario: slow_heavy
    seed: 71009
    m_c: 1.0
    b_c: 177.82794100389228
    total_cost: 0.07017047872985475
    best_fixed_cost: 0.09804994907156403
  - scenario: slow_heavy
    seed: 71010
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.38891252358691375
    best_fixed_cost: 0.4887216893066917
  - scenario: slow_heavy
    seed: 71011
    m_c: 1.0
    b_c: 177.82794100389228
    total_cost: 0.31903726628138535
    best_fixed_cost: 0.4028466659182939
  - scenario: slow_heavy
    seed: 71012
    m_c: 1.0
    b_c: 177.82794100389228
    total_cost: 0.530193723567107
    best_fixed_cost: 0.6606262733078869
  - scenario: slow_heavy
    seed: 71013
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.04871848979260617
    best_fixed_cost: 0.06190304296812278
  - scenario: slow_heavy
    seed: 71014
    m_c: 1.0
    b_c: 1778.2794100389228
    total_cost: 0.24575948026551855
    best_fixed_cost: 0.30093490885961766
  - scenario: slow_heavy
    seed: 71015
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.38097325155141276
    best_fixed_cost: 0.4293104917054227
  - scenario: slow_heavy
    seed: 71016
    m_c: 1000.0
    b_c: 1000.0
    total_cost: 0.05625482772563917
    best_fixed_cost: 0.07687421112557093
  - scenario: slow_heavy
    seed: 71017
    m_c: 31622.776601683792
    b_c: 5623.413251903491
    total_cost: 0.0443639735252281
    best_fixed_cost: 0.06161702085772259
  - scenario: slow_heavy
    seed: 71018
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 0.2102437518134944
    best_fixed_cost: 0.24420364124812968
  - scenario: slow_heavy
    seed: 71019
    m_c: 1.0
    b_c: 177.82794100389228
    total_cost: 0.06688739520378825
    best_fixed_cost: 0.08690845297766939
  - scenario: slow_heavy
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.03823730594501287
    best_fixed_cost: 0.03824064205608888
  - scenario: slow_heavy
    seed: 71021
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 0.1140135993993898
    best_fixed_cost: 0.126669725002755
  - scenario: slow_heavy
    seed: 71022
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.06774692890589643
    best_fixed_cost: 0.08750671971798042
  - scenario: slow_heavy
    seed: 71023
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.1307330268115283
    best_fixed_cost: 0.1913741934937473
  - scenario: slow_heavy
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.059514659758448746
    best_fixed_cost: 0.0997314908654701
  - scenario: slow_heavy
    seed: 71025
    m_c: 316.2277660168379
    b_c: 316227.7660168379
    total_cost: 0.10343036305012074
    best_fixed_cost: 0.13980090154819624
  - scenario: slow_heavy
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 0.3113424181907054
    best_fixed_cost: 0.32393294475670903
  - scenario: slow_heavy
    seed: 71027
    m_c: 31.622776601683793
    b_c: 31622.776601683792
    total_cost: 0.3227601120102675
    best_fixed_cost: 0.34377235497859426
  - scenario: slow_heavy
    seed: 71028
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.02659541130104121
    best_fixed_cost: 0.026598747412117218
  - scenario: slow_heavy
    seed: 71029
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.034681437386710805
    best_fixed_cost: 0.034684773497786814
  - scenario: slow_heavy
    seed: 71030
    m_c: 3.1622776601683795
    b_c: 562.341325190349
    total_cost: 0.2803066517472837
    best_fixed_cost: 0.322598802632038
  - scenario: slow_heavy
    seed: 71031
    m_c: 1000.0
    b_c: 1778.2794100389228
    total_cost: 0.03743832653004751
    best_fixed_cost: 0.04590579979576517
  - scenario: slow_light
    seed: 71000
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.0711380209470184
    best_fixed_cost: 5.521366185215224
  - scenario: slow_light
    seed: 71001
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.03654519922871729
    best_fixed_cost: 4.451427355619005
  - scenario: slow_light
    seed: 71002
    m_c: 316.2277660168379
    b_c: 3162277.660168379
    total_cost: 0.07258954585340004
    best_fixed_cost: 3.129177489207029
  - scenario: slow_light
    seed: 71003
    m_c: 3162.2776601683795
    b_c: 1000000.0
    total_cost: 0.058309008127432595
    best_fixed_cost: 0.6920057653654192
  - scenario: slow_light
    seed: 71004
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.08603900267130918
    best_fixed_cost: 4.846198862365531
  - scenario: slow_light
    seed: 71005
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.07155316676704236
    best_fixed_cost: 1.028496774279412
  - scenario: slow_light
    seed: 71006
    m_c: 1000.0
    b_c: 5623413.251903491
    total_cost: 0.04642654917167296
    best_fixed_cost: 3.8965849945361515
  - scenario: slow_light
    seed: 71007
    m_c: 316.2277660168379
    b_c: 31622776.60168379
    total_cost: 0.029909428031056014
    best_fixed_cost: 2.58370179580406
  - scenario: slow_light
    seed: 71008
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.03468536737608436
    best_fixed_cost: 4.850829059039433
  - scenario: slow_light
    seed: 71009
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.0671586294115533
    best_fixed_cost: 5.922762431038399
  - scenario: slow_light
    seed: 71010
    m_c: 100.0
    b_c: 316227.7660168379
    total_cost: 0.10470221537437101
    best_fixed_cost: 0.36555426069368274
  - scenario: slow_light
    seed: 71011
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.09205919826579655
    best_fixed_cost: 4.901460636843732
  - scenario: slow_light
    seed: 71012
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.0337381307946367
    best_fixed_cost: 4.367920593399745
  - scenario: slow_light
    seed: 71013
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.034744317238777946
    best_fixed_cost: 1.5681067983977985
  - scenario: slow_light
    seed: 71014
    m_c: 100000.0
    b_c: 56234132.51903491
    total_cost: 0.06540143129770394
    best_fixed_cost: 4.27813316481215
  - scenario: slow_light
    seed: 71015
    m_c: 3162.2776601683795
    b_c: 1778279.410038923
    total_cost: 0.0891559232141561
    best_fixed_cost: 2.1011081549610573
  - scenario: slow_light
    seed: 71016
    m_c: 100000.0
    b_c: 17782794.100389227
    total_cost: 0.07418706721381106
    best_fixed_cost: 5.349826030830506
  - scenario: slow_light
    seed: 71017
    m_c: 100000.0
    b_c: 31622776.60168379
    total_cost: 0.058034519577515375
    best_fixed_cost: 4.511915914282186
  - scenario: slow_light
    seed: 71018
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.058660246368111395
    best_fixed_cost: 3.0783799663353615
  - scenario: slow_light
    seed: 71019
    m_c: 316.2277660168379
    b_c: 1778279.410038923
    total_cost: 0.03748370116860851
    best_fixed_cost: 1.3847070919025322
  - scenario: slow_light
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000000.0
    total_cost: 0.043380759813709806
    best_fixed_cost: 1.2155904060482747
  - scenario: slow_light
    seed: 71021
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.04107761790812473
    best_fixed_cost: 2.2006177857063736
  - scenario: slow_light
    seed: 71022
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.03981484089583419
    best_fixed_cost: 3.4355402658045286
  - scenario: slow_light
    seed: 71023
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.04833710851234101
    best_fixed_cost: 4.456619445967454
  - scenario: slow_light
    seed: 71024
    m_c: 3162.2776601683795
    b_c: 17782794.100389227
    total_cost: 0.034511885264945495
    best_fixed_cost: 5.7575097538330935
  - scenario: slow_light
    seed: 71025
    m_c: 100.0
    b_c: 177827.94100389228
    total_cost: 0.03801671332735926
    best_fixed_cost: 0.12823618715664473
  - scenario: slow_light
    seed: 71026
    m_c: 100000.0
    b_c: 100000000.0
    total_cost: 0.05238150861657633
    best_fixed_cost: 5.476115116968334
  - scenario: slow_light
    seed: 71027
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.07400921375469291
    best_fixed_cost: 5.850644468509964
  - scenario: slow_light
    seed: 71028
    m_c: 31622.776601683792
    b_c: 17782794.100389227
    total_cost: 0.049947968544505686
    best_fixed_cost: 5.751542047746979
  - scenario: slow_light
    seed: 71029
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.06193887506734937
    best_fixed_cost: 4.465751160228949
  - scenario: slow_light
    seed: 71030
    m_c: 10000.0
    b_c: 31622776.60168379
    total_cost: 0.08009385279010839
    best_fixed_cost: 5.759642335179749
  - scenario: slow_light
    seed: 71031
    m_c: 31622.776601683792
    b_c: 100000000.0
    total_cost: 0.06050590316366453
    best_fixed_cost: 3.9800168246099186
  - scenario: plant_spread
    seed: 71000
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.4182224014910347
    best_fixed_cost: 2.800525686567539
  - scenario: plant_spread
    seed: 71001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.277346720664381
    best_fixed_cost: 3.586186898755307
  - scenario: plant_spread
    seed: 71002
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.03923879041142567
    best_fixed_cost: 0.044594809445225536
  - scenario: plant_spread
    seed: 71003
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.4000817168942088
    best_fixed_cost: 1.4000817168942088
  - scenario: plant_spread
    seed: 71004
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.4707432772696385
    best_fixed_cost: 3.4707432772696385
  - scenario: plant_spread
    seed: 71005
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.4020835772327754
    best_fixed_cost: 0.8997177799293963
  - scenario: plant_spread
    seed: 71006
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.24821926932738328
    best_fixed_cost: 0.2779159584093092
  - scenario: plant_spread
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 177.82794100389228
    total_cost: 0.7210831693253174
    best_fixed_cost: 0.8115353358633329
  - scenario: plant_spread
    seed: 71008
    m_c: 1000.0
    b_c: 56234.13251903491
    total_cost: 0.18765475348038618
    best_fixed_cost: 0.1938897686307546
  - scenario: plant_spread
    seed: 71009
    m_c: 3162.2776601683795
    b_c: 100.0
    total_cost: 0.45761840486131605
    best_fixed_cost: 0.7353428908938897
  - scenario: plant_spread
    seed: 71010
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.6852829633211333
    best_fixed_cost: 1.6852829633211333
  - scenario: plant_spread
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.973632178349667
    best_fixed_cost: 2.2188993913826844
  - scenario: plant_spread
    seed: 71012
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.9033253318736296
    best_fixed_cost: 2.9886994359009043
  - scenario: plant_spread
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.113112615829907
    best_fixed_cost: 2.4625129068517517
  - scenario: plant_spread
    seed: 71014
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.2310229555777543
    best_fixed_cost: 0.2625317268767632
  - scenario: plant_spread
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.3921631068224816
    best_fixed_cost: 2.86663417692361
  - scenario: plant_spread
    seed: 71016
    m_c: 100.0
    b_c: 56234.13251903491
    total_cost: 0.6033714911804628
    best_fixed_cost: 0.7343645272935658
  - scenario: plant_spread
    seed: 71017
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 1.3177045022552565
    best_fixed_cost: 1.4069660592982745
  - scenario: plant_spread
    seed: 71018
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.699513460892925
    best_fixed_cost: 3.134328612431824
  - scenario: plant_spread
    seed: 71019
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.11905459776275631
    best_fixed_cost: 0.13688101386005333
  - scenario: plant_spread
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.06445839020638014
    best_fixed_cost: 0.06446172631745616
  - scenario: plant_spread
    seed: 71021
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.2237204119184903
    best_fixed_cost: 1.2237204119184903
  - scenario: plant_spread
    seed: 71022
    m_c: 3.1622776601683795
    b_c: 1778.2794100389228
    total_cost: 2.5953912686776155
    best_fixed_cost: 2.9571609326162256
  - scenario: plant_spread
    seed: 71023
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.889786404121896
    best_fixed_cost: 3.3311179960172597
  - scenario: plant_spread
    seed: 71024
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.9778075333000844
    best_fixed_cost: 2.168223448538991
  - scenario: plant_spread
    seed: 71025
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 1.7831726282418079
    best_fixed_cost: 1.7831726282418079
  - scenario: plant_spread
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4976968539499815
    best_fixed_cost: 1.80128833135071
  - scenario: plant_spread
    seed: 71027
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 2.5385270387648533
    best_fixed_cost: 2.5385270387648533
  - scenario: plant_spread
    seed: 71028
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.5507596516637008
    best_fixed_cost: 0.5511404492610416
  - scenario: plant_spread
    seed: 71029
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.9688633712319272
    best_fixed_cost: 0.9691021003038702
  - scenario: plant_spread
    seed: 71030
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 0.314877409864344
    best_fixed_cost: 0.314877409864344
  - scenario: plant_spread
    seed: 71031
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.3252330545037057
    best_fixed_cost: 1.3597805260210734
  - scenario: noise_x2
    seed: 71000
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 2.230166708376621
    best_fixed_cost: 2.8216028229120274
  - scenario: noise_x2
    seed: 71001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.314639445974906
    best_fixed_cost: 3.5210521824981864
  - scenario: noise_x2
    seed: 71002
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012708406254715754
    best_fixed_cost: 0.013209591946430644
  - scenario: noise_x2
    seed: 71003
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3616722945091615
    best_fixed_cost: 1.4197423374351523
  - scenario: noise_x2
    seed: 71004
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.501213627772158
    best_fixed_cost: 3.501213627772158
  - scenario: noise_x2
    seed: 71005
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.168231473172687
    best_fixed_cost: 0.6987032230012847
  - scenario: noise_x2
    seed: 71006
    m_c: 100.0
    b_c: 10000.0
    total_cost: 0.4152238876396159
    best_fixed_cost: 0.43243614681171694
  - scenario: noise_x2
    seed: 71007
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.21534775823318997
    best_fixed_cost: 0.25244603807491045
  - scenario: noise_x2
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.012814218212456856
    best_fixed_cost: 0.012817554323532867
  - scenario: noise_x2
    seed: 71009
    m_c: 316.2277660168379
    b_c: 10000000.0
    total_cost: 0.033543192959703094
    best_fixed_cost: 0.8277564457789819
  - scenario: noise_x2
    seed: 71010
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 1.3894509693747268
    best_fixed_cost: 1.4532594821636897
  - scenario: noise_x2
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.0049065250313896
    best_fixed_cost: 2.2677054416359943
  - scenario: noise_x2
    seed: 71012
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 2.9239336519018884
    best_fixed_cost: 3.073644885791151
  - scenario: noise_x2
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.8042115322025145
    best_fixed_cost: 2.4167716625936926
  - scenario: noise_x2
    seed: 71014
    m_c: 10000.0
    b_c: 10000000.0
    total_cost: 0.08180670235198463
    best_fixed_cost: 1.3568928836503187
  - scenario: noise_x2
    seed: 71015
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 1.7085359018798172
    best_fixed_cost: 1.9484572187328055
  - scenario: noise_x2
    seed: 71016
    m_c: 100.0
    b_c: 100000.0
    total_cost: 0.22208475376317383
    best_fixed_cost: 0.36327688126485297
  - scenario: noise_x2
    seed: 71017
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.0519117558566535
    best_fixed_cost: 1.2139905692610964
  - scenario: noise_x2
    seed: 71018
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.8370615887491093
    best_fixed_cost: 3.1880646349887427
  - scenario: noise_x2
    seed: 71019
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.020081825701935507
    best_fixed_cost: 0.022596266658067896
  - scenario: noise_x2
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.015524149717972967
    best_fixed_cost: 0.015527485829048978
  - scenario: noise_x2
    seed: 71021
    m_c: 10.0
    b_c: 1000.0
    total_cost: 0.982139849153088
    best_fixed_cost: 1.0108086441908035
  - scenario: noise_x2
    seed: 71022
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.1844394278391963
    best_fixed_cost: 2.4896013787727473
  - scenario: noise_x2
    seed: 71023
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 2.1376181493982593
    best_fixed_cost: 2.7289598559039776
  - scenario: noise_x2
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.728331168370688
    best_fixed_cost: 1.9981254324217337
  - scenario: noise_x2
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 1.2074773360572417
    best_fixed_cost: 1.4453262631796795
  - scenario: noise_x2
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4930262051224614
    best_fixed_cost: 1.8678760472242906
  - scenario: noise_x2
    seed: 71027
    m_c: 10.0
    b_c: 1000.0
    total_cost: 3.0946986758227877
    best_fixed_cost: 3.1968973626788832
  - scenario: noise_x2
    seed: 71028
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.9474631796391175
    best_fixed_cost: 1.0157922578828056
  - scenario: noise_x2
    seed: 71029
    m_c: 31.622776601683793
    b_c: 316227.7660168379
    total_cost: 0.19466908820043466
    best_fixed_cost: 1.0204271689473041
  - scenario: noise_x2
    seed: 71030
    m_c: 10.0
    b_c: 31622.776601683792
    total_cost: 0.42451888833255896
    best_fixed_cost: 0.45550611285169745
  - scenario: noise_x2
    seed: 71031
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.3830909053788789
    best_fixed_cost: 0.4110536633300686
  - scenario: disturbances
    seed: 71000
    m_c: 1.0
    b_c: 562.341325190349
    total_cost: 2.4643427110186815
    best_fixed_cost: 3.017061761378697
  - scenario: disturbances
    seed: 71001
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 3.313695843674968
    best_fixed_cost: 3.4959574655575665
  - scenario: disturbances
    seed: 71002
    m_c: 31.622776601683793
    b_c: 17782.794100389227
    total_cost: 0.03379825320101285
    best_fixed_cost: 0.03692803752721275
  - scenario: disturbances
    seed: 71003
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.3939292923580675
    best_fixed_cost: 1.417953931026436
  - scenario: disturbances
    seed: 71004
    m_c: 31.622776601683793
    b_c: 5623.413251903491
    total_cost: 3.5792180205441393
    best_fixed_cost: 3.5792180205441393
  - scenario: disturbances
    seed: 71005
    m_c: 316.2277660168379
    b_c: 177827.94100389228
    total_cost: 0.6682452096276308
    best_fixed_cost: 1.008281144386562
  - scenario: disturbances
    seed: 71006
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 0.5665256093209153
    best_fixed_cost: 0.6234336274921518
  - scenario: disturbances
    seed: 71007
    m_c: 3.1622776601683795
    b_c: 17782.794100389227
    total_cost: 0.6032843867495751
    best_fixed_cost: 0.640661939688859
  - scenario: disturbances
    seed: 71008
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.13881587129348877
    best_fixed_cost: 0.13881920740456477
  - scenario: disturbances
    seed: 71009
    m_c: 31.622776601683793
    b_c: 100000.0
    total_cost: 0.49665297775982853
    best_fixed_cost: 0.7811941745888451
  - scenario: disturbances
    seed: 71010
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.6216110022921666
    best_fixed_cost: 2.0319217634634605
  - scenario: disturbances
    seed: 71011
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.2054724528496252
    best_fixed_cost: 1.3034943494954165
  - scenario: disturbances
    seed: 71012
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.99201742896742
    best_fixed_cost: 3.1234824853692458
  - scenario: disturbances
    seed: 71013
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.8223642319916473
    best_fixed_cost: 2.4735632520625432
  - scenario: disturbances
    seed: 71014
    m_c: 31.622776601683793
    b_c: 10000.0
    total_cost: 0.10866148580257252
    best_fixed_cost: 0.13453236454292014
  - scenario: disturbances
    seed: 71015
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 2.185889769409361
    best_fixed_cost: 2.7434538217426203
  - scenario: disturbances
    seed: 71016
    m_c: 100.0
    b_c: 17782.794100389227
    total_cost: 0.29352476245639453
    best_fixed_cost: 0.31455907297395547
  - scenario: disturbances
    seed: 71017
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.0271961486644106
    best_fixed_cost: 1.2288064179818916
  - scenario: disturbances
    seed: 71018
    m_c: 10.0
    b_c: 1000.0
    total_cost: 2.9885410522737286
    best_fixed_cost: 3.332965965924106
  - scenario: disturbances
    seed: 71019
    m_c: 1.0
    b_c: 17782.794100389227
    total_cost: 0.05175578405453784
    best_fixed_cost: 0.06189836002890854
  - scenario: disturbances
    seed: 71020
    m_c: 316.2277660168379
    b_c: 100000.0
    total_cost: 0.10763884610228946
    best_fixed_cost: 0.10764218221336548
  - scenario: disturbances
    seed: 71021
    m_c: 10.0
    b_c: 562.341325190349
    total_cost: 0.9893274477885885
    best_fixed_cost: 1.024587119357637
  - scenario: disturbances
    seed: 71022
    m_c: 10.0
    b_c: 3162.2776601683795
    total_cost: 2.5074876270857183
    best_fixed_cost: 2.7340714318452113
  - scenario: disturbances
    seed: 71023
    m_c: 3.1622776601683795
    b_c: 316.2277660168379
    total_cost: 2.0901517440551447
    best_fixed_cost: 2.77495107036875
  - scenario: disturbances
    seed: 71024
    m_c: 10.0
    b_c: 1000.0
    total_cost: 1.7530400918650244
    best_fixed_cost: 2.0513592242880847
  - scenario: disturbances
    seed: 71025
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 1.2235773159413332
    best_fixed_cost: 1.5173172307377703
  - scenario: disturbances
    seed: 71026
    m_c: 10.0
    b_c: 1778.2794100389228
    total_cost: 1.4401348648210437
    best_fixed_cost: 1.6064675692996484
  - scenario: disturbances
    seed: 71027
    m_c: 31.622776601683793
    b_c: 1778.2794100389228
    total_cost: 3.1583088138695046
    best_fixed_cost: 3.206432470163674
  - scenario: disturbances
    seed: 71028
    m_c: 10.0
    b_c: 56234.13251903491
    total_cost: 0.5263387657449976
    best_fixed_cost: 0.6852074442098938
  - scenario: disturbances
    seed: 71029
    m_c: 1000.0
    b_c: 562341.3251903491
    total_cost: 0.7141795650731108
    best_fixed_cost: 1.0301891241696872
  - scenario: disturbances
    seed: 71030
    m_c: 31.622776601683793
    b_c: 3162.2776601683795
    total_cost: 0.45355884040852656
    best_fixed_cost: 0.4687645258150422
  - scenario: disturbances
    seed: 71031
    m_c: 100.0
    b_c: 5623.413251903491
    total_cost: 0.45032658569211986
    best_fixed_cost: 0.49681132655656907
  open: true
