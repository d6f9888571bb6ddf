# oracle_const on the shift suite: the best constant of a 11 x 25 log grid over the wide range, per episode, in hindsight.
# Produced by: python -m hydro_env.tools.oracle_tables --suite shift --out configs/oracle_const_shift.yaml (551 s wall). Not a policy: the 100 of the score.
# front: every grid point's mean metrics per scenario (the constant front).
command: python -m hydro_env.tools.oracle_tables --suite shift --out configs/oracle_const_shift.yaml
suite: shift
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: quadratic
  w_a: 0.0
  sensor_noise: true
mean_total_cost: 11.613231963801525
episodes:
- scenario: load_ramps
  seed: 71000
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.9258766529598621
- scenario: load_ramps
  seed: 71001
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 0.09807369514838529
- scenario: load_ramps
  seed: 71002
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 7.3239803112281185
- scenario: load_ramps
  seed: 71003
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 0.22701722295433233
- scenario: load_ramps
  seed: 71004
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 18.211961239950806
- scenario: load_ramps
  seed: 71005
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 4.648297987200002
- scenario: load_ramps
  seed: 71006
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 0.02649559802628265
- scenario: load_ramps
  seed: 71007
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 29.177353594672834
- scenario: load_ramps
  seed: 71008
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.5036795094100122
- scenario: load_ramps
  seed: 71009
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 61.043235668727334
- scenario: load_ramps
  seed: 71010
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 27.215363749168766
- scenario: load_ramps
  seed: 71011
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 16.98492097165732
- scenario: load_ramps
  seed: 71012
  m_c: 316.22776601683796
  b_c: 100000.0
  total_cost: 13.049426010938216
- scenario: load_ramps
  seed: 71013
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 16.831836246557877
- scenario: load_ramps
  seed: 71014
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 22.75656438213215
- scenario: load_ramps
  seed: 71015
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 16.312785348454074
- scenario: load_ramps
  seed: 71016
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 2.602926090215385
- scenario: load_ramps
  seed: 71017
  m_c: 1000.0
  b_c: 316227.7660168379
  total_cost: 4.756850402696518
- scenario: load_ramps
  seed: 71018
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 7.763319619421687
- scenario: load_ramps
  seed: 71019
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 30.433508393441095
- scenario: load_ramps
  seed: 71020
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 0.7521631128934847
- scenario: load_ramps
  seed: 71021
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 2.3199349998455516
- scenario: load_ramps
  seed: 71022
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 0.13320454820658514
- scenario: load_ramps
  seed: 71023
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 34.688612329090695
- scenario: load_ramps
  seed: 71024
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 1.7384819954679527
- scenario: load_ramps
  seed: 71025
  m_c: 100.0
  b_c: 100000.0
  total_cost: 6.748212704998235
- scenario: load_ramps
  seed: 71026
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 27.26078464663924
- scenario: load_ramps
  seed: 71027
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 11.499560843246345
- scenario: load_ramps
  seed: 71028
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 20.519720991582684
- scenario: load_ramps
  seed: 71029
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 1.064277547856382
- scenario: load_ramps
  seed: 71030
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 56.34318099472193
- scenario: load_ramps
  seed: 71031
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 38.25083019324059
- scenario: chirps
  seed: 71000
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 2.301736319076057
- scenario: chirps
  seed: 71001
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.12679215742976763
- scenario: chirps
  seed: 71002
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 6.907545758269138
- scenario: chirps
  seed: 71003
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 16.20965231845127
- scenario: chirps
  seed: 71004
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 8.58518480550032
- scenario: chirps
  seed: 71005
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.19811945142947304
- scenario: chirps
  seed: 71006
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 0.5151071166178556
- scenario: chirps
  seed: 71007
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 4.52316701432017
- scenario: chirps
  seed: 71008
  m_c: 10.0
  b_c: 100000.0
  total_cost: 11.759764087447731
- scenario: chirps
  seed: 71009
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 4.4850410341732365
- scenario: chirps
  seed: 71010
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 1.8148674846713868
- scenario: chirps
  seed: 71011
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 29.993044410092004
- scenario: chirps
  seed: 71012
  m_c: 100.0
  b_c: 100000.0
  total_cost: 6.63628644709788
- scenario: chirps
  seed: 71013
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 0.40255718770422116
- scenario: chirps
  seed: 71014
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 19.357874821071963
- scenario: chirps
  seed: 71015
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 52.816814826725796
- scenario: chirps
  seed: 71016
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 4.419938534905782
- scenario: chirps
  seed: 71017
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 9.191015426529834
- scenario: chirps
  seed: 71018
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 5.997769511782768
- scenario: chirps
  seed: 71019
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 12.922006606607349
- scenario: chirps
  seed: 71020
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 2.86136608310171
- scenario: chirps
  seed: 71021
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 3.8563601498398747
- scenario: chirps
  seed: 71022
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 0.011205684553320739
- scenario: chirps
  seed: 71023
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 2.1228422719471
- scenario: chirps
  seed: 71024
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 2.4164884576893395
- scenario: chirps
  seed: 71025
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 13.499326346178053
- scenario: chirps
  seed: 71026
  m_c: 10.0
  b_c: 31622.776601683792
  total_cost: 27.246117916736576
- scenario: chirps
  seed: 71027
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 13.709848632762453
- scenario: chirps
  seed: 71028
  m_c: 316.22776601683796
  b_c: 5623413.251903491
  total_cost: 0.09902544479869331
- scenario: chirps
  seed: 71029
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 1.4803314484825374
- scenario: chirps
  seed: 71030
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 37.78876458719154
- scenario: chirps
  seed: 71031
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 57.69764115566586
- scenario: step_sequences
  seed: 71000
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 32.671853543060145
- scenario: step_sequences
  seed: 71001
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 18.790587489765716
- scenario: step_sequences
  seed: 71002
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 27.342577150362555
- scenario: step_sequences
  seed: 71003
  m_c: 1000.0
  b_c: 10000000.0
  total_cost: 46.70656750379292
- scenario: step_sequences
  seed: 71004
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 14.879913913535022
- scenario: step_sequences
  seed: 71005
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 28.11910997689592
- scenario: step_sequences
  seed: 71006
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 12.26244513816106
- scenario: step_sequences
  seed: 71007
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 11.33329696204176
- scenario: step_sequences
  seed: 71008
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 29.176969572953602
- scenario: step_sequences
  seed: 71009
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 37.40018945226907
- scenario: step_sequences
  seed: 71010
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 14.260917750377757
- scenario: step_sequences
  seed: 71011
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 34.32225190168402
- scenario: step_sequences
  seed: 71012
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 46.86622807776914
- scenario: step_sequences
  seed: 71013
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 8.065223157776396
- scenario: step_sequences
  seed: 71014
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 21.569709939761445
- scenario: step_sequences
  seed: 71015
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 7.052673021212387
- scenario: step_sequences
  seed: 71016
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 7.229623852805843
- scenario: step_sequences
  seed: 71017
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 7.921007093563436
- scenario: step_sequences
  seed: 71018
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 20.615136743517247
- scenario: step_sequences
  seed: 71019
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 6.675863641756589
- scenario: step_sequences
  seed: 71020
  m_c: 31.622776601683793
  b_c: 1000000.0
  total_cost: 6.424968285744732
- scenario: step_sequences
  seed: 71021
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 4.472523305865067
- scenario: step_sequences
  seed: 71022
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 9.145941251062142
- scenario: step_sequences
  seed: 71023
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 13.979637480653446
- scenario: step_sequences
  seed: 71024
  m_c: 100.0
  b_c: 3162277.6601683795
  total_cost: 27.50123135663385
- scenario: step_sequences
  seed: 71025
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 5.898044415239817
- scenario: step_sequences
  seed: 71026
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 29.322847953489287
- scenario: step_sequences
  seed: 71027
  m_c: 1.0
  b_c: 100000.0
  total_cost: 5.494988029749289
- scenario: step_sequences
  seed: 71028
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 8.841326153356727
- scenario: step_sequences
  seed: 71029
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 62.54483079859177
- scenario: step_sequences
  seed: 71030
  m_c: 3162.2776601683795
  b_c: 31622776.60168379
  total_cost: 48.75416772618171
- scenario: step_sequences
  seed: 71031
  m_c: 10.0
  b_c: 100000.0
  total_cost: 11.915998574868969
- scenario: velocity_shapes
  seed: 71000
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 5.126679631234508
- scenario: velocity_shapes
  seed: 71001
  m_c: 1.0
  b_c: 316227.7660168379
  total_cost: 29.08572080449743
- scenario: velocity_shapes
  seed: 71002
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.02348492533423276
- scenario: velocity_shapes
  seed: 71003
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 18.496373017407116
- scenario: velocity_shapes
  seed: 71004
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 2.005083291914492
- scenario: velocity_shapes
  seed: 71005
  m_c: 10000.0
  b_c: 3162277.6601683795
  total_cost: 1.2009230590695739
- scenario: velocity_shapes
  seed: 71006
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.1874368139170317
- scenario: velocity_shapes
  seed: 71007
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 47.08165938663365
- scenario: velocity_shapes
  seed: 71008
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.025531721157850466
- scenario: velocity_shapes
  seed: 71009
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.06644511996220011
- scenario: velocity_shapes
  seed: 71010
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 3.475187328645214
- scenario: velocity_shapes
  seed: 71011
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 10.939866508122007
- scenario: velocity_shapes
  seed: 71012
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 97.35091562390225
- scenario: velocity_shapes
  seed: 71013
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 41.37715030490816
- scenario: velocity_shapes
  seed: 71014
  m_c: 3162.2776601683795
  b_c: 56234132.51903491
  total_cost: 0.19738767152091305
- scenario: velocity_shapes
  seed: 71015
  m_c: 10.0
  b_c: 100000.0
  total_cost: 5.560672150508749
- scenario: velocity_shapes
  seed: 71016
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.9761521633972965
- scenario: velocity_shapes
  seed: 71017
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.0178976997643742
- scenario: velocity_shapes
  seed: 71018
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 7.5371600564718255
- scenario: velocity_shapes
  seed: 71019
  m_c: 100000.0
  b_c: 10000000.0
  total_cost: 0.014885558857803818
- scenario: velocity_shapes
  seed: 71020
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 35.67720201358449
- scenario: velocity_shapes
  seed: 71021
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 10.426640288338694
- scenario: velocity_shapes
  seed: 71022
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 0.7119736288017845
- scenario: velocity_shapes
  seed: 71023
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.019901757467584776
- scenario: velocity_shapes
  seed: 71024
  m_c: 10.0
  b_c: 100000.0
  total_cost: 7.926893351172141
- scenario: velocity_shapes
  seed: 71025
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 4.5165819735468276
- scenario: velocity_shapes
  seed: 71026
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 22.876220919212788
- scenario: velocity_shapes
  seed: 71027
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 35.149507984926515
- scenario: velocity_shapes
  seed: 71028
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 0.0722962608366542
- scenario: velocity_shapes
  seed: 71029
  m_c: 316.22776601683796
  b_c: 5623413.251903491
  total_cost: 0.1394630980179584
- scenario: velocity_shapes
  seed: 71030
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.1865762203657043
- scenario: velocity_shapes
  seed: 71031
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.21499188522347293
- scenario: fast
  seed: 71000
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 11.505901764077198
- scenario: fast
  seed: 71001
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 31.88030044128624
- scenario: fast
  seed: 71002
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 3.8475947629777547
- scenario: fast
  seed: 71003
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 1.1209179404686864
- scenario: fast
  seed: 71004
  m_c: 100.0
  b_c: 10000.0
  total_cost: 7.320966618225529
- scenario: fast
  seed: 71005
  m_c: 3.1622776601683795
  b_c: 31622.776601683792
  total_cost: 5.793598853618159
- scenario: fast
  seed: 71006
  m_c: 316.22776601683796
  b_c: 562341.3251903491
  total_cost: 0.011426195071739219
- scenario: fast
  seed: 71007
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.11600049843032215
- scenario: fast
  seed: 71008
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.005337826316588333
- scenario: fast
  seed: 71009
  m_c: 100000.0
  b_c: 10000000.0
  total_cost: 0.007772346052937405
- scenario: fast
  seed: 71010
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 8.839221456605108
- scenario: fast
  seed: 71011
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 7.483345579071209
- scenario: fast
  seed: 71012
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 15.217167024581768
- scenario: fast
  seed: 71013
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.9664702247380468
- scenario: fast
  seed: 71014
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 0.19591410589317107
- scenario: fast
  seed: 71015
  m_c: 31.622776601683793
  b_c: 31622.776601683792
  total_cost: 15.93051727529646
- scenario: fast
  seed: 71016
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.3757442633177056
- scenario: fast
  seed: 71017
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.2586323550557699
- scenario: fast
  seed: 71018
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 0.011480436859189655
- scenario: fast
  seed: 71019
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.004795629073035434
- scenario: fast
  seed: 71020
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.023243424934336204
- scenario: fast
  seed: 71021
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.01018359372313258
- scenario: fast
  seed: 71022
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 1.124735120044437
- scenario: fast
  seed: 71023
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 7.956702405077607
- scenario: fast
  seed: 71024
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 1.3228985176623482
- scenario: fast
  seed: 71025
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 3.8298017452054167
- scenario: fast
  seed: 71026
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 7.164769389638191
- scenario: fast
  seed: 71027
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.585226482619701
- scenario: fast
  seed: 71028
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.00705582994534612
- scenario: fast
  seed: 71029
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.010065701285550267
- scenario: fast
  seed: 71030
  m_c: 1.0
  b_c: 100000.0
  total_cost: 5.308876890738488
- scenario: fast
  seed: 71031
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 0.3749570965803837
- scenario: slow_heavy
  seed: 71000
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 0.9549935184913152
- scenario: slow_heavy
  seed: 71001
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 3.138426894024329
- scenario: slow_heavy
  seed: 71002
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 0.7203225165918645
- scenario: slow_heavy
  seed: 71003
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.5432818755816592
- scenario: slow_heavy
  seed: 71004
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 2.9559086468813147
- scenario: slow_heavy
  seed: 71005
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 1.159066062052688
- scenario: slow_heavy
  seed: 71006
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 3.3347818944367624
- scenario: slow_heavy
  seed: 71007
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.12377009860365892
- scenario: slow_heavy
  seed: 71008
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.16023407545274604
- scenario: slow_heavy
  seed: 71009
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 0.3649618963283209
- scenario: slow_heavy
  seed: 71010
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 2.6392776897451014
- scenario: slow_heavy
  seed: 71011
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 2.9037694455720127
- scenario: slow_heavy
  seed: 71012
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 2.2478552197765276
- scenario: slow_heavy
  seed: 71013
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 0.21487017199696742
- scenario: slow_heavy
  seed: 71014
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 3.0617588590050713
- scenario: slow_heavy
  seed: 71015
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 2.190246162453464
- scenario: slow_heavy
  seed: 71016
  m_c: 316.22776601683796
  b_c: 316.22776601683796
  total_cost: 0.33688992780610316
- scenario: slow_heavy
  seed: 71017
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.21501739167872497
- scenario: slow_heavy
  seed: 71018
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 5.992418204099886
- scenario: slow_heavy
  seed: 71019
  m_c: 10000.0
  b_c: 17782794.100389227
  total_cost: 0.20194266310921408
- scenario: slow_heavy
  seed: 71020
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.219896466431537
- scenario: slow_heavy
  seed: 71021
  m_c: 100.0
  b_c: 3162277.6601683795
  total_cost: 2.2953306077091282
- scenario: slow_heavy
  seed: 71022
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 0.37976356935333716
- scenario: slow_heavy
  seed: 71023
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.5968053595975569
- scenario: slow_heavy
  seed: 71024
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 0.25464868559942716
- scenario: slow_heavy
  seed: 71025
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 0.4077537658426887
- scenario: slow_heavy
  seed: 71026
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 2.7921466033588027
- scenario: slow_heavy
  seed: 71027
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 2.5626430179244646
- scenario: slow_heavy
  seed: 71028
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.1350227934413381
- scenario: slow_heavy
  seed: 71029
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.22063369042367106
- scenario: slow_heavy
  seed: 71030
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 1.4450854382980058
- scenario: slow_heavy
  seed: 71031
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.15753679745522026
- scenario: slow_light
  seed: 71000
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.4371853841722776
- scenario: slow_light
  seed: 71001
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 0.14807488605325514
- scenario: slow_light
  seed: 71002
  m_c: 316.22776601683796
  b_c: 5623413.251903491
  total_cost: 0.22185539732377874
- scenario: slow_light
  seed: 71003
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 0.2271260021318228
- scenario: slow_light
  seed: 71004
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.28534610390768794
- scenario: slow_light
  seed: 71005
  m_c: 10000.0
  b_c: 5623413.251903491
  total_cost: 0.24838983121796576
- scenario: slow_light
  seed: 71006
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.2057692630846696
- scenario: slow_light
  seed: 71007
  m_c: 3162.2776601683795
  b_c: 31622776.60168379
  total_cost: 0.14214981764227158
- scenario: slow_light
  seed: 71008
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.18569438211473666
- scenario: slow_light
  seed: 71009
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.28956271126926925
- scenario: slow_light
  seed: 71010
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.45095780969892646
- scenario: slow_light
  seed: 71011
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 0.842370631285295
- scenario: slow_light
  seed: 71012
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 0.17577186119598034
- scenario: slow_light
  seed: 71013
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.16190397039445642
- scenario: slow_light
  seed: 71014
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 0.47325842534875806
- scenario: slow_light
  seed: 71015
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.2134907164086745
- scenario: slow_light
  seed: 71016
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.44524292895987533
- scenario: slow_light
  seed: 71017
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.2457053997569187
- scenario: slow_light
  seed: 71018
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.22511648782446442
- scenario: slow_light
  seed: 71019
  m_c: 10000.0
  b_c: 3162277.6601683795
  total_cost: 0.16943703016993328
- scenario: slow_light
  seed: 71020
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 0.25834575255105696
- scenario: slow_light
  seed: 71021
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.19524118847761185
- scenario: slow_light
  seed: 71022
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 0.14470717192659605
- scenario: slow_light
  seed: 71023
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 0.2018701177180949
- scenario: slow_light
  seed: 71024
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.12944393002948731
- scenario: slow_light
  seed: 71025
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.17811135056756186
- scenario: slow_light
  seed: 71026
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.34675122888573556
- scenario: slow_light
  seed: 71027
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 0.23750289474753117
- scenario: slow_light
  seed: 71028
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 0.1614054070404323
- scenario: slow_light
  seed: 71029
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 0.2855749784358114
- scenario: slow_light
  seed: 71030
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 0.721041573901847
- scenario: slow_light
  seed: 71031
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.20110737674335447
- scenario: plant_spread
  seed: 71000
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 38.16337977274202
- scenario: plant_spread
  seed: 71001
  m_c: 1.0
  b_c: 17782794.100389227
  total_cost: 54.27804864948931
- scenario: plant_spread
  seed: 71002
  m_c: 3.1622776601683795
  b_c: 17782.794100389227
  total_cost: 0.1528592196916713
- scenario: plant_spread
  seed: 71003
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 16.324736009320304
- scenario: plant_spread
  seed: 71004
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 46.20650397158198
- scenario: plant_spread
  seed: 71005
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 2.05124204431913
- scenario: plant_spread
  seed: 71006
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 0.9648595079869191
- scenario: plant_spread
  seed: 71007
  m_c: 3162.2776601683795
  b_c: 562341.3251903491
  total_cost: 5.961160130137733
- scenario: plant_spread
  seed: 71008
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 8.009323659469272
- scenario: plant_spread
  seed: 71009
  m_c: 31622.776601683792
  b_c: 5623.413251903491
  total_cost: 0.5110383504198427
- scenario: plant_spread
  seed: 71010
  m_c: 316.22776601683796
  b_c: 100000.0
  total_cost: 19.5796748517343
- scenario: plant_spread
  seed: 71011
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 16.44270520211611
- scenario: plant_spread
  seed: 71012
  m_c: 100.0
  b_c: 3162277.6601683795
  total_cost: 36.253509328618634
- scenario: plant_spread
  seed: 71013
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 24.925864215694833
- scenario: plant_spread
  seed: 71014
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 0.30952490343411243
- scenario: plant_spread
  seed: 71015
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 31.835996146070652
- scenario: plant_spread
  seed: 71016
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.7439698332641755
- scenario: plant_spread
  seed: 71017
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 7.989577188313423
- scenario: plant_spread
  seed: 71018
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 19.928925393049134
- scenario: plant_spread
  seed: 71019
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 0.356978383042265
- scenario: plant_spread
  seed: 71020
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.5521488470582876
- scenario: plant_spread
  seed: 71021
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 12.873068256888788
- scenario: plant_spread
  seed: 71022
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 60.502174191673504
- scenario: plant_spread
  seed: 71023
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 40.759598626122354
- scenario: plant_spread
  seed: 71024
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 26.335742196235053
- scenario: plant_spread
  seed: 71025
  m_c: 100.0
  b_c: 3162277.6601683795
  total_cost: 20.630679971725105
- scenario: plant_spread
  seed: 71026
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 20.272452574857358
- scenario: plant_spread
  seed: 71027
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 27.07484528205992
- scenario: plant_spread
  seed: 71028
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 2.8669032279431685
- scenario: plant_spread
  seed: 71029
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 3.0150002512470713
- scenario: plant_spread
  seed: 71030
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 2.330816112086498
- scenario: plant_spread
  seed: 71031
  m_c: 10.0
  b_c: 100000.0
  total_cost: 4.927714144387112
- scenario: noise_x2
  seed: 71000
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 32.09742139340688
- scenario: noise_x2
  seed: 71001
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 51.11382822980201
- scenario: noise_x2
  seed: 71002
  m_c: 316.22776601683796
  b_c: 100000.0
  total_cost: 0.06400677809891704
- scenario: noise_x2
  seed: 71003
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 18.36872173860027
- scenario: noise_x2
  seed: 71004
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 48.639705816591366
- scenario: noise_x2
  seed: 71005
  m_c: 3162.2776601683795
  b_c: 3162277.6601683795
  total_cost: 0.2959237313782778
- scenario: noise_x2
  seed: 71006
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 1.6903966487420579
- scenario: noise_x2
  seed: 71007
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 1.0488603183577976
- scenario: noise_x2
  seed: 71008
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.06464702949250432
- scenario: noise_x2
  seed: 71009
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 0.17047706163853313
- scenario: noise_x2
  seed: 71010
  m_c: 100.0
  b_c: 100000.0
  total_cost: 15.853811426675055
- scenario: noise_x2
  seed: 71011
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 17.100939235483562
- scenario: noise_x2
  seed: 71012
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 35.50644101405424
- scenario: noise_x2
  seed: 71013
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 24.818872787278696
- scenario: noise_x2
  seed: 71014
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 0.4529330349585238
- scenario: noise_x2
  seed: 71015
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 29.19370531686807
- scenario: noise_x2
  seed: 71016
  m_c: 316.22776601683796
  b_c: 1000000.0
  total_cost: 0.48009271667609543
- scenario: noise_x2
  seed: 71017
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 6.150610726591226
- scenario: noise_x2
  seed: 71018
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 25.159015340029754
- scenario: noise_x2
  seed: 71019
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 0.06733278999215933
- scenario: noise_x2
  seed: 71020
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.07853065212184779
- scenario: noise_x2
  seed: 71021
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 10.30637316226463
- scenario: noise_x2
  seed: 71022
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 74.44488595225972
- scenario: noise_x2
  seed: 71023
  m_c: 1000.0
  b_c: 3162277.6601683795
  total_cost: 28.08901860811362
- scenario: noise_x2
  seed: 71024
  m_c: 1.0
  b_c: 1000000.0
  total_cost: 20.444456105726086
- scenario: noise_x2
  seed: 71025
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 13.392363891154265
- scenario: noise_x2
  seed: 71026
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 23.52014833781754
- scenario: noise_x2
  seed: 71027
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 34.21706389156195
- scenario: noise_x2
  seed: 71028
  m_c: 31.622776601683793
  b_c: 31622.776601683792
  total_cost: 2.662943113143042
- scenario: noise_x2
  seed: 71029
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 0.3501305126563698
- scenario: noise_x2
  seed: 71030
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 2.4018371917946584
- scenario: noise_x2
  seed: 71031
  m_c: 316.22776601683796
  b_c: 316227.7660168379
  total_cost: 0.7998940522397965
- scenario: disturbances
  seed: 71000
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 34.69244512477835
- scenario: disturbances
  seed: 71001
  m_c: 10000.0
  b_c: 17782794.100389227
  total_cost: 51.49371352812027
- scenario: disturbances
  seed: 71002
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 0.17719323734612522
- scenario: disturbances
  seed: 71003
  m_c: 316.22776601683796
  b_c: 5623413.251903491
  total_cost: 18.924861551871853
- scenario: disturbances
  seed: 71004
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 50.507777275170014
- scenario: disturbances
  seed: 71005
  m_c: 1000.0
  b_c: 177827.94100389228
  total_cost: 1.8539217379569453
- scenario: disturbances
  seed: 71006
  m_c: 100.0
  b_c: 100000.0
  total_cost: 2.1782219839919557
- scenario: disturbances
  seed: 71007
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 3.5545382130018472
- scenario: disturbances
  seed: 71008
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.7269070133467074
- scenario: disturbances
  seed: 71009
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.00953171590339
- scenario: disturbances
  seed: 71010
  m_c: 100.0
  b_c: 31622.776601683792
  total_cost: 15.874687891078711
- scenario: disturbances
  seed: 71011
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 17.064548800107836
- scenario: disturbances
  seed: 71012
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 36.37363154706566
- scenario: disturbances
  seed: 71013
  m_c: 1.0
  b_c: 562341.3251903491
  total_cost: 24.78170343230296
- scenario: disturbances
  seed: 71014
  m_c: 10.0
  b_c: 17782.794100389227
  total_cost: 0.5813692082407904
- scenario: disturbances
  seed: 71015
  m_c: 100.0
  b_c: 100000.0
  total_cost: 29.288150539242437
- scenario: disturbances
  seed: 71016
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 0.8946084453348107
- scenario: disturbances
  seed: 71017
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 6.127466001642619
- scenario: disturbances
  seed: 71018
  m_c: 1.0
  b_c: 5623413.251903491
  total_cost: 32.49707209331012
- scenario: disturbances
  seed: 71019
  m_c: 1.0
  b_c: 17782.794100389227
  total_cost: 0.3242437527970425
- scenario: disturbances
  seed: 71020
  m_c: 1.0
  b_c: 100.0
  total_cost: 0.5609238145264984
- scenario: disturbances
  seed: 71021
  m_c: 1.0
  b_c: 1778279.410038923
  total_cost: 10.467861458302414
- scenario: disturbances
  seed: 71022
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 76.40507684381565
- scenario: disturbances
  seed: 71023
  m_c: 316.22776601683796
  b_c: 3162277.6601683795
  total_cost: 28.14123728499603
- scenario: disturbances
  seed: 71024
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 20.386984403137664
- scenario: disturbances
  seed: 71025
  m_c: 316.22776601683796
  b_c: 1778279.410038923
  total_cost: 13.676404920098792
- scenario: disturbances
  seed: 71026
  m_c: 1.0
  b_c: 56234.13251903491
  total_cost: 23.617140186690175
- scenario: disturbances
  seed: 71027
  m_c: 1.0
  b_c: 3162277.6601683795
  total_cost: 34.242330497294176
- scenario: disturbances
  seed: 71028
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 2.6473009922083253
- scenario: disturbances
  seed: 71029
  m_c: 3162.2776601683795
  b_c: 1000000.0
  total_cost: 1.4102161644491935
- scenario: disturbances
  seed: 71030
  m_c: 1.0
  b_c: 177827.94100389228
  total_cost: 2.4930855715607634
- scenario: disturbances
  seed: 71031
  m_c: 316.22776601683796
  b_c: 177827.94100389228
  total_cost: 1.2989157890459526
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
    load_ramps:
      episodes: 32
      velocity_rmse_mm_s: [585.1919018364605, 594.5294219640282, 617.9923781545973, 451.68849270793595, 155.86931175201573, 92.54560890086834, 91.1183886319023, 70.2674288051129, 27.563438731781456, 16.46380032658482,
        13.20313655297585, 12.709221581042407, 11.948834800346047, 10.833242239987822, 9.341825025643683, 7.5730411351266165, 5.74291437351851, 4.083920392710185, 2.7858447407706826, 1.8464218030317188,
        1.2032149810033228, 0.8268157675324482, 0.6248976057175453, 0.5279000459658505, 0.4879829098573468, 421.13318747018764, 451.13920422623926, 432.7698524493834, 337.7802155162589, 236.73363501200083,
        94.33997995759597, 74.45113287394803, 65.33201622933973, 27.65265432983568, 16.456377521128374, 13.203138741505255, 12.70922158098375, 11.948834800346047, 10.833242239987822, 9.341825025643683,
        7.5730411351266165, 5.74291437351851, 4.083920392710185, 2.7858447407706826, 1.8464218030317188, 1.2032149810033228, 0.8268157675324482, 0.6248976057175453, 0.5279000459658505, 0.4879829098573468,
        266.2688909480572, 262.77274352102967, 264.26162341028663, 265.95620912899875, 146.81092820155834, 56.10785611327552, 52.81731281464683, 40.04071286987572, 26.39629163316425, 14.192250705809741,
        13.202546601152761, 12.709199526011208, 11.948833217677468, 10.833242239968374, 9.341825025643681, 7.5730411351266165, 5.74291437351851, 4.083920392710185, 2.7858447407706826, 1.8464218030317188,
        1.2032149810033228, 0.8268157675324482, 0.6248976057175453, 0.5279000459658505, 0.4879829098573468, 201.41147342063337, 198.152800382891, 195.7120317297343, 191.91094604516516, 174.902073691741,
        102.69791039481505, 16.65738823402839, 15.095142925328254, 14.419215023938193, 13.513510018554069, 13.198258635085311, 12.708319829076572, 11.948746545259462, 10.83324024269662, 9.341823835381959,
        7.573041126653948, 5.74291437351851, 4.083920392710185, 2.7858447407706826, 1.8464218030317188, 1.2032149810033228, 0.8268157675324482, 0.6248976057175453, 0.5279000459658505, 0.4879829098573468,
        157.99785901270627, 156.93603573733307, 155.13344441137906, 153.86045596287605, 144.81048600645673, 128.4666425837879, 82.12986486451676, 14.279261388939291, 13.714594506465303, 13.503576256423287,
        13.195755791137353, 12.707170719564802, 11.948281573432027, 10.833116514386543, 9.341811322251118, 7.573038943002004, 5.742909022031345, 4.083920392687063, 2.7858447407706826, 1.8464218030317188,
        1.2032149810033228, 0.8268157675324482, 0.6248976057175453, 0.5279000459658505, 0.4879829098573468, 120.20985041228337, 119.03452224438456, 118.07695081226906, 117.23344842304132, 115.48635130268316,
        110.07482089414502, 96.31944041442273, 73.13226297523141, 19.65790215405816, 13.550148339917184, 13.211983488116982, 12.71259075171008, 11.950059235470663, 10.833498831727372, 9.341751082015449,
        7.573003932439707, 5.742898247846312, 4.083920114976625, 2.7858422306297452, 1.8464218030136637, 1.203214981003323, 0.8268157675324482, 0.6248976057175453, 0.5279000459658505, 0.4879829098573468,
        75.1359121591403, 78.49573878208982, 74.08627278835078, 76.46034238438409, 75.33995526165091, 80.84129575130441, 80.0625912390715, 72.16893385607635, 55.70457663043047, 28.935643154287536, 13.91538317493219,
        12.733604754751617, 11.959739230224981, 10.83739589355131, 9.342762246900664, 7.573062657401066, 5.742804588668116, 4.083876533730568, 2.785806856619583, 1.8464198551504214, 1.2032125989429503,
        0.8268157675246508, 0.6248976057175453, 0.5279000459658505, 0.4879829098573468, 47.579101516575186, 46.76944462147081, 46.865574654121346, 47.46974708428847, 42.590682343532414, 45.27256402449012,
        44.24805570264966, 42.61784650250844, 38.42619864385522, 31.939473612233215, 19.32401966325759, 13.498154365177381, 12.046987523695341, 10.84961116031072, 9.347094278892355, 7.574394569879639, 5.743120290027948,
        4.08383309449909, 2.78575636045341, 1.846350036172832, 1.203207568813715, 0.8268233509575438, 0.6248943035612957, 0.5279000459637659, 0.4879829098573465, 23.797966291898074, 23.798805995420732,
        23.851798339754442, 23.5706523268552, 23.46634903170309, 23.397444190712555, 23.342378276777424, 22.96201760301032, 21.944949035696126, 20.18688848337422, 16.863029875104086, 13.685758157799501,
        12.28879533348529, 10.883148814346107, 9.356436501697416, 7.577526843151979, 5.744222359363291, 4.084171479373138, 2.785800056736988, 1.8463207067739968, 1.203198857894812, 0.8268309822555555, 0.6249342008676594,
        0.5278825874188323, 0.4879903556883895, 16.672625671159693, 16.640923785244496, 16.60179193233758, 16.5490723638644, 16.467037333304436, 16.318399745807927, 16.056784124104265, 15.671746650477168,
        15.147225497123939, 14.392806051412714, 13.783618524545085, 13.047288320828978, 12.122307992918559, 10.906348917609996, 9.362460988074169, 7.579350274963111, 5.74525238467497, 4.084642261326649,
        2.7860949981285574, 1.846446889273626, 1.2031879488673263, 0.8268003673028259, 0.6249809136664991, 0.5279224151476272, 0.4879806052632211, 15.2261027266107, 15.214203334655405, 15.192969617316681,
        15.160291405806749, 15.111392528186634, 15.034047548277304, 14.904180513367969, 14.71999465380022, 14.468753016171464, 14.11837146440638, 13.615615118286593, 12.937561643280358, 12.042616696344643,
        10.856571137592837, 9.337443880088715, 7.563873662447915, 5.739486748612355, 4.082961964130666, 2.7857389562325334, 1.846422784688476, 1.2033278638376868, 0.8269079992673111, 0.6249516046040043,
        0.5279004319521169, 0.4880013810331025]
      force_violation_rms_kN: [6.376124836351587, 6.947050265622498, 8.011677625564843, 6.4681279854854346, 3.387885842917316, 2.422052119814232, 2.3212460444562475, 1.9102027838766162, 0.9861996993460754,
        0.4649344246136955, 0.4420568138114331, 0.7078743738605163, 1.1672133503218562, 1.8865492346713544, 2.9023165911593334, 4.187416833446296, 5.634933069302881, 7.071732238445443, 8.425072759709964,
        9.55385642419585, 10.191515635067127, 10.618220164327857, 10.869542199579792, 11.008115867301766, 11.087675176779785, 4.399220061453712, 4.653013384388432, 4.7690540009537825, 4.454154293961925,
        4.058131229671249, 2.3882617091530096, 2.1553531217762054, 1.8214388021148746, 0.98447294187228, 0.46454776521329827, 0.4420560436399084, 0.7078743738625477, 1.1672133503218565, 1.8865492346713544,
        2.9023165911593334, 4.187416833446296, 5.634933069302881, 7.071732238445443, 8.425072759709964, 9.55385642419585, 10.191515635067127, 10.618220164327857, 10.869542199579792, 11.008115867301766,
        11.087675176779785, 3.6662379856226455, 3.5816038840512525, 3.5402927950150898, 3.3879863504541743, 1.7382408577904793, 1.0515505178034135, 1.3273797191866974, 1.175166786416904, 0.7126941427228269,
        0.34647267024418776, 0.44204058867438595, 0.7078744004941975, 1.1672134689595155, 1.8865492346772494, 2.902316591159334, 4.187416833446296, 5.634933069302881, 7.071732238445443, 8.425072759709964,
        9.55385642419585, 10.191515635067127, 10.618220164327857, 10.869542199579792, 11.008115867301766, 11.087675176779785, 3.5178111958418006, 3.426088779113398, 3.356302123241348, 3.34099070983586,
        3.031118021640315, 1.6910627274152783, 0.23708301789260391, 0.2502174062604596, 0.28374191771376744, 0.30521731898454807, 0.4419906622395244, 0.7078790123519175, 1.1672199821194273, 1.8865503666852947,
        2.9023166041474333, 4.187416833176223, 5.634933069302881, 7.071732238445443, 8.425072759709964, 9.55385642419585, 10.191515635067127, 10.618220164327857, 10.869542199579792, 11.008115867301766,
        11.087675176779785, 4.235644912125581, 4.183013367394051, 4.106739367659617, 4.082449825856881, 3.8144300057231733, 3.3298188425473247, 2.1207985057185827, 0.2206400270793856, 0.24009409963766512,
        0.30536349759197207, 0.44224707696881155, 0.7078912878087351, 1.1673117422217807, 1.8866013777226438, 2.902331649264876, 4.18741774771968, 5.634933207505636, 7.07173223846483, 8.425072759709963,
        9.55385642419585, 10.191515635067127, 10.618220164327857, 10.869542199579792, 11.008115867301766, 11.087675176779785, 4.863537234316781, 4.777396142024063, 4.768009334034095, 4.75502427690372, 4.689319540874923,
        4.516380023654464, 4.083655786680948, 3.18461689059874, 0.6587965717804336, 0.3099971408186296, 0.44402291776040714, 0.7087353797454132, 1.1677451767036455, 1.8868337518187086, 2.9025014482299007,
        4.187486354097325, 5.634948122546558, 7.07173337327912, 8.425072720883382, 9.553856424214585, 10.191515635067127, 10.618220164327857, 10.869542199579792, 11.008115867301766, 11.087675176779785,
        4.505443705376334, 4.702036448225511, 4.4736484041694204, 4.623866860810874, 4.566614056783505, 4.872275903881736, 4.898101852711717, 4.51033370070958, 3.6661050282073475, 2.141071575586055, 0.730752213192837,
        0.712217895924883, 1.1694563735946568, 1.887859090756589, 2.90309481864234, 4.187850465615604, 5.635124386497992, 7.071808691298037, 8.425090817405861, 9.55385800973264, 10.191515718636829, 10.618220164336332,
        10.869542199579795, 11.008115867301766, 11.087675176779785, 4.208831280353115, 4.10660182889219, 4.127798613592426, 4.170948997637609, 3.6994571341159315, 3.948268409669526, 3.96641272905584, 3.8529985769673276,
        3.6157990232447386, 3.0221792419825744, 1.6938972660304321, 1.0561698435752727, 1.2444155489891646, 1.8918255976286755, 2.905310128262956, 4.189126087728541, 5.635842068333442, 7.072232030099026,
        8.425308084044632, 9.553927661783856, 10.191525346013655, 10.618220703158853, 10.869542195625764, 11.008115867304491, 11.087675176779783, 2.217767298639625, 2.2208681818801823, 2.2418620516868146,
        2.170078093592616, 2.1683287979459367, 2.1802440267675802, 2.2100110146761565, 2.4393405908966534, 2.38267229896779, 2.1738127522625583, 1.702379823145325, 1.2722818225780381, 1.4038319973331754,
        1.9136893272369757, 2.9136859794766012, 4.193568677380331, 5.638240037394958, 7.0736858012968336, 8.426165296684713, 9.554325789478455, 10.191647752465359, 10.618251264120946, 10.869544979679851,
        11.008116006215172, 11.087675216341669, 1.014553828310327, 1.0225958792309209, 1.0147103665978876, 1.0104029467095492, 1.0000956998156305, 0.9885482642180352, 0.9415217160661534, 0.8473327761158367,
        0.8049744255060429, 0.6637608699869577, 0.7475023067582032, 0.9510237178829148, 1.3224618271607091, 1.9682670203553396, 2.9458666373396474, 4.2100713218696155, 5.6464885930052535, 7.078475135554805,
        8.428984945739824, 9.555684053683962, 10.192128583440844, 10.618419445477228, 10.869591139091849, 11.008127220623134, 11.087675328830574, 0.8188005704107836, 0.8149748230304787, 0.8164926878126635,
        0.8185878133511227, 0.8217563957544831, 0.8174702455953321, 0.8236862375861729, 0.8263795780585893, 0.8388438188835884, 0.8671789757011915, 0.9395618542432992, 1.112898157736325, 1.472907564906068,
        2.093645004507541, 3.0343992184651563, 4.2653960706043685, 5.676276847074947, 7.094717068124704, 8.438269205608286, 9.560091246451165, 10.193693926448654, 10.618997551195633, 10.86977518016289,
        11.00818390341227, 11.087690930033547]
      total_cost: [73278.58909885322, 87963.80923943373, 99787.32003298694, 74025.25993308329, 17473.95092502888, 8488.379946615976, 7335.766505948844, 4226.165461999498, 663.9362929036417, 131.55268941652287,
        73.10512822275466, 69.1800043222819, 63.4641338644992, 55.97023540467256, 47.91396510515321, 42.15461985802741, 43.85907950793569, 59.63396213765311, 95.25717726015388, 136.93297824651663, 158.76797726496224,
        176.1410235502039, 186.1978328183522, 191.10344056183467, 193.84625232846287, 35817.547529430776, 44269.38187773118, 46902.79744150537, 39655.99233886785, 27473.325835047654, 9242.006060604721,
        7342.1675244410835, 4217.759270907346, 670.8184266626597, 131.3424566012946, 73.10514915956024, 69.18000432211112, 63.464133864499196, 55.97023540467256, 47.91396510515321, 42.15461985802741, 43.85907950793569,
        59.63396213765311, 95.25717726015388, 136.93297824651663, 158.76797726496224, 176.1410235502039, 186.1978328183522, 191.10344056183467, 193.84625232846287, 14939.997241020208, 14197.816342718294,
        15164.21647783355, 16007.439375175345, 12316.608982870392, 3317.764534938661, 4607.169300212785, 2056.890955298228, 572.1239263691502, 85.24795838777318, 73.10275904753439, 69.1799245178763, 63.46413490790943,
        55.97023540461989, 47.913965105153196, 42.15461985802741, 43.85907950793569, 59.63396213765311, 95.25717726015388, 136.93297824651663, 158.76797726496224, 176.1410235502039, 186.1978328183522, 191.10344056183467,
        193.84625232846287, 9057.108895889078, 8710.661252914013, 8372.561233341843, 8402.574832715794, 7368.015527735359, 4526.2021805770255, 113.79058201683709, 93.67925029916758, 89.36080434879375, 75.6209904803369,
        73.08686593013712, 69.17687792776933, 63.46382779393253, 55.97023627842848, 47.91396236802663, 42.15461981340235, 43.8590795079357, 59.63396213765311, 95.25717726015388, 136.93297824651663, 158.76797726496224,
        176.1410235502039, 186.1978328183522, 191.10344056183467, 193.84625232846287, 5711.508299356219, 5669.896042340313, 5582.129348815693, 5488.700233762602, 5128.844722651932, 4252.5534723224355, 2383.934801216567,
        81.16836812045185, 77.2116318141211, 75.58535979480357, 73.08139338581888, 69.17397262185497, 63.46260475298424, 55.96989480164164, 47.913922819843954, 42.154613187533506, 43.859062676956015, 59.633962137943044,
        95.2571772601539, 136.93297824651663, 158.76797726496224, 176.1410235502039, 186.1978328183522, 191.10344056183467, 193.84625232846287, 3518.429029689454, 3480.4767997899094, 3419.768365842789,
        3387.9735525905317, 3311.969589610201, 3122.665932176265, 2728.913579083353, 1878.3846739131288, 126.38244056007358, 75.77472706194767, 73.14683997131777, 69.19513175141454, 63.468916243399086,
        55.97120104913122, 47.914019204407325, 42.15476772978435, 43.85921449718705, 59.634001584095486, 95.25716984360955, 136.93297824707292, 158.7679772649622, 176.1410235502039, 186.1978328183522, 191.10344056183467,
        193.84625232846287, 1788.734925111638, 2003.5588420541549, 1734.872601794364, 1842.9845569068052, 1791.2229683630553, 1962.549482812828, 2018.559116756681, 1727.1728062936827, 1139.2714070820273,
        238.13966542323737, 81.08880834893813, 69.2758389817826, 63.50114807371004, 55.9823038549471, 47.916864575255566, 42.156234612669046, 43.86093613647956, 59.63548815158578, 95.25779721249438, 136.93302494818568,
        158.76798350359545, 176.14102355056417, 186.19783281835225, 191.10344056183467, 193.84625232846287, 945.5165050734385, 933.0742160425323, 933.0047628544786, 934.482256612844, 779.3749839595591,
        860.351278160414, 823.0413977809637, 708.3860167404886, 526.1648611654874, 374.70697425617993, 124.28160297601148, 77.39460561699994, 64.05452590041017, 56.02630237837627, 47.93340520267364, 42.16533175533527,
        43.86929511797136, 59.64399899372205, 95.26545693165997, 136.93580077447373, 158.7684361813792, 176.14102760096534, 186.19783279739352, 191.1034405619288, 193.84625232846287, 215.6225231542015,
        215.44504477823392, 215.2618151863773, 213.09904355261887, 211.60134203021548, 209.03518575730547, 205.74669722497018, 197.22011770023943, 182.22205268715413, 150.3261811659054, 114.40946976662505,
        77.60199385296961, 66.16231959827988, 56.27065671164593, 47.977792758061774, 42.19356263836757, 43.896089563173604, 59.67367970092199, 95.29579741780228, 136.95164372733763, 158.77395491701574,
        176.14257509472978, 186.19794164673038, 191.10345124992165, 193.8462543242028, 112.32432712217444, 111.99429590638076, 111.56362572327099, 110.94351371773543, 109.90769587143114, 107.90634921763406,
        104.60952772702402, 99.80579368865946, 92.9062613292619, 84.74338346604605, 78.75727006362719, 71.92891446121314, 64.75748054806215, 56.55047303179611, 48.071160413935466, 42.26297113258596, 43.98240511823885,
        59.769977192387785, 95.39516867214365, 137.00603050603598, 158.79585086438343, 176.15114924868422, 186.20029221688907, 191.10399106129412, 193.84617215551907, 96.74735099934038, 96.60729306537704,
        96.33363804068827, 95.89691363540872, 95.23491447548643, 94.13667612832567, 92.06192751743811, 89.40594669644219, 86.11730682476431, 82.23751194649822, 77.42860318108649, 71.52114562017006, 64.48928756005687,
        56.44576255424935, 48.24401063769101, 42.47828180358159, 44.26965450378315, 60.09244894798753, 95.71913296274148, 137.1807336092351, 158.86714906185918, 176.18053202744264, 186.20922005211509, 191.10686005703369,
        193.8469046046403]
      velocity_term: [73245.81837950055, 87923.2498992467, 99734.4589337661, 73981.73260910562, 17463.36280878289, 8486.959839925494, 7334.469688987881, 4224.97550150839, 663.4955482701647, 131.36542041947328,
        72.91379428254409, 68.77934523468953, 62.4799770724751, 53.49592386645605, 42.01495147213733, 29.11297971541158, 17.026476587052482, 8.105041012769725, 3.4025719214226857, 1.330314975847645, 0.49114340743136403,
        0.19672946821180462, 0.09756732027880098, 0.06508866290768207, 0.05482298283277286, 35801.57123658911, 44250.69239354788, 46877.693519930835, 39632.110335529345, 27461.319491690512, 9240.39463634829,
        7341.052064655818, 4216.76702289354, 670.3812784401058, 131.1555528061928, 72.91381527296434, 68.77934523451795, 62.4799770724751, 53.49592386645605, 42.01495147213733, 29.11297971541158, 17.026476587052482,
        8.105041012769725, 3.4025719214226857, 1.330314975847645, 0.49114340743136403, 0.19672946821180462, 0.09756732027880098, 0.06508866290768207, 0.05482298283277286, 14927.101516565013, 14185.129112220786,
        15151.218921978725, 15994.71498319084, 12308.14931335246, 3317.3279829652356, 4606.737494135071, 2056.365763499531, 571.8080316574843, 85.12447895330568, 72.91143827152563, 68.77926602264698, 62.47997799042221,
        53.495923866391095, 42.01495147213734, 29.11297971541158, 17.026476587052482, 8.105041012769725, 3.4025719214226857, 1.330314975847645, 0.49114340743136403, 0.19672946821180462, 0.09756732027880098,
        0.06508866290768207, 0.05482298283277286, 9044.26406204619, 8698.228623886247, 8360.476717400852, 8390.356211150058, 7357.249362308876, 4520.18178015924, 113.69623515245677, 93.59311382440944, 89.26499848834288,
        75.50204010365758, 72.89561864526597, 68.77622839306554, 62.47966708365446, 53.49592368064452, 42.01494874130396, 29.112979672928315, 17.026476587052482, 8.105041012769725, 3.4025719214226857, 1.330314975847645,
        0.49114340743136403, 0.19672946821180462, 0.09756732027880098, 0.06508866290768207, 0.05482298283277286, 5694.174608161843, 5652.7382069908535, 5565.380995140114, 5471.789730137929, 5113.503230699777,
        4239.41514482996, 2376.276511080294, 81.07920152601751, 77.11916454819156, 75.46639793490075, 72.89011898204785, 68.77329262361683, 62.47837425242032, 53.49550724382672, 42.01487025465379, 29.112968978877216,
        17.026460688580947, 8.105041012698814, 3.4025719214226857, 1.330314975847645, 0.49114340743136403, 0.19672946821180462, 0.09756732027880098, 0.06508866290768207, 0.05482298283277286, 3497.3421650315872,
        3459.92748022805, 3399.5643658717263, 3367.396516038418, 3291.646087683928, 3103.6080580321427, 2711.6808885333726, 1864.4174167320978, 125.43261734477144, 75.65484026116285, 72.95504443265105,
        68.79408400812211, 62.484320557699945, 53.49639731705899, 42.014492645113044, 29.11275344117937, 17.026442529590945, 8.105054101050666, 3.4025708559168977, 1.3303149758205406, 0.49114340743136425,
        0.19672946821180462, 0.09756732027880098, 0.06508866290768207, 0.05482298283277286, 1771.5528947808073, 1984.5345621367906, 1717.7285647780725, 1824.8833835906262, 1773.5965854225255, 1941.2152032725658,
        1997.0760625070482, 1707.7799209488007, 1124.807057843701, 233.74340615430816, 80.71921158370017, 68.87322238844634, 62.51516290842999, 53.50591521091361, 42.015502971109285, 29.112157046917286,
        17.02609480562611, 8.104975019555539, 3.4025485292283215, 1.330318153383831, 0.4911438503971316, 0.19672946820752168, 0.09756732027880098, 0.06508866290768207, 0.05482298283277286, 930.2087802541739,
        918.2147357737512, 918.1173970272812, 919.2567947812331, 766.2229423943472, 845.9916469337761, 809.0258555810908, 695.5256362048622, 515.3568851683316, 366.48856195375845, 121.61856777029597, 76.70515529832196,
        63.0238389342216, 53.5439309310512, 42.02562363114764, 29.114080000120115, 17.02629460569973, 8.104647797312172, 3.40244495549014, 1.3302790422468664, 0.49114222159044923, 0.19672811921619593, 0.09756702623412053,
        0.0650886629071298, 0.054822982832772774, 210.4651982680472, 210.21222452851595, 209.92317434869344, 207.99426328130008, 206.53434795814587, 204.0769280971914, 200.50231448776262, 191.99458178397236,
        177.54565748888288, 146.85252201813506, 112.77606877229681, 76.67952390209811, 64.99008657117066, 53.75560674211115, 42.04613760175257, 29.11796658025525, 17.026102802447262, 8.103994643866754,
        3.402230461422452, 1.3301880422251338, 0.4911184583383582, 0.19673634220833924, 0.09757876554538171, 0.06508355754690683, 0.05482481579089725, 111.61221655820863, 111.28200790002363, 110.8529779577147,
        110.23702837823156, 109.21030659222568, 107.23200282142487, 103.99110958849909, 99.27621875196432, 92.41786511424671, 84.44786413741775, 78.39506151851582, 71.36081035459584, 63.616055813025454,
        53.93638595387411, 42.04585909434827, 29.099784459448472, 17.02157328799296, 8.101327043144199, 3.401635359911993, 1.3300555685661881, 0.4910849815548106, 0.1967249236183391, 0.09759941754592083,
        0.06509149164830717, 0.054825582396031344, 96.24454673713234, 96.10452007032242, 95.82994851685046, 95.392038846342, 94.72871020658862, 93.6297143471955, 91.55301139270196, 88.89424504503441, 85.59557393524572,
        81.69069861418859, 76.80281315665395, 70.67613957930527, 63.049049391241, 53.51378415061797, 41.8945252732783, 28.993615815508033, 16.98350402537283, 8.088989900800108, 3.398798654246778, 1.329358255388669,
        0.49101805370506046, 0.19674021252414148, 0.09757727240554438, 0.06507836774621935, 0.054829963218760505]
      force_term: [32.68023917978622, 40.519436332309326, 52.843000400143886, 43.52111859615633, 10.586030131157763, 1.4179137080281674, 1.294445944266236, 1.1873121860219324, 0.43771359564907375, 0.1840834720751008,
        0.1881645690137317, 0.39751838407475737, 0.9810657930131954, 2.4713124979093837, 5.896170138930319, 13.0390446276657, 26.83035471944436, 51.52892112488341, 91.85460533873116, 135.6026632706697,
        158.27683385753176, 175.944294081993, 186.10026549807426, 191.0383518989277, 193.79142934563075, 15.809204571181844, 18.595907206685784, 25.001069554549176, 23.82317839732085, 12.003730480896696,
        1.609109441602319, 1.113124209780709, 0.989617542425184, 0.43411424197115506, 0.1837182701273282, 0.1881645153991491, 0.3975183840755249, 0.9810657930131955, 2.4713124979093837, 5.896170138930319,
        13.0390446276657, 26.83035471944436, 51.52892112488341, 91.85460533873116, 135.6026632706697, 158.27683385753176, 175.944294081993, 186.10026549807426, 191.0383518989277, 193.79142934563075, 12.638321740684814,
        12.457866630117348, 12.85689185059058, 12.616072773765838, 8.404511276995827, 0.43343942362612164, 0.4288298872352679, 0.5222739648965428, 0.31274768246173346, 0.12029390949306695, 0.1881514048120567,
        0.3975177917117254, 0.9810659184763472, 2.4713124979216827, 5.896170138930322, 13.0390446276657, 26.83035471944436, 51.52892112488341, 91.85460533873116, 135.6026632706697, 158.27683385753176, 175.944294081993,
        186.10026549807426, 191.0383518989277, 193.79142934563075, 12.562654958672102, 12.167840917175553, 11.837363647052406, 12.03288755062271, 10.649390468500354, 5.977703206577042, 0.09114173617523419,
        0.08293463049580586, 0.09261056392736794, 0.11576485170484395, 0.18807791367438065, 0.39750883118618474, 0.9810697112672838, 2.4713135574768685, 5.896170132637111, 13.039044625523868, 26.830354719444365,
        51.52892112488341, 91.85460533873116, 135.6026632706697, 158.27683385753176, 175.944294081993, 186.10026549807426, 191.0383518989277, 193.79142934563075, 17.086659641708348, 16.91946339402059, 16.523823434255238,
        16.71055738737682, 15.191019389102378, 13.036383489168314, 7.627110246846583, 0.08596475017202476, 0.08927196940609487, 0.11577633492827911, 0.18810503257428812, 0.3975392947205361, 0.9811395015530421,
        2.471388517507851, 5.896209071104634, 13.039048693706144, 26.8303537869362, 51.52892112524425, 91.85460533873123, 135.6026632706697, 158.27683385753176, 175.944294081993, 186.10026549807426, 191.0383518989277,
        193.79142934563075, 20.946336511967544, 20.407363338751207, 20.076992216437052, 20.457164057481627, 20.219268854111675, 18.981603040130103, 17.176906024979115, 13.947927393722258, 0.9445066479875438,
        0.11670127581037436, 0.18862616746991814, 0.3979070397747825, 0.9815046866882507, 2.471804691765108, 5.896683065208717, 13.039418773654777, 26.83052376615724, 51.52894748304481, 91.85459898769264,
        135.60266327125316, 158.27683385753178, 175.944294081993, 186.10026549807426, 191.0383518989277, 193.79142934563075, 17.132245075118558, 18.97145774531326, 17.097225130016632, 18.055926489364857,
        17.58327574274856, 21.295287195233474, 21.453349800909695, 19.37481804650078, 14.458649190312503, 4.393027624668571, 0.3664209522297773, 0.3994758898186823, 0.9828941662692033, 2.473389603726382,
        5.898518110060693, 13.04148205080159, 26.832593129414633, 51.53051313203027, 91.85524868326617, 135.60270679480257, 158.27683965319906, 175.9442940823576, 186.10026549807432, 191.0383518989277,
        193.79142934563075, 15.29524100483838, 14.847027240595297, 14.875107852136493, 15.21320096496663, 13.142223454895472, 14.349985894808778, 14.008500088999892, 12.857031125123138, 10.804655061980464,
        8.215136621080092, 2.659816874098633, 0.6863064554989236, 1.02759902152457, 2.479372407018017, 5.904938077440457, 13.048656240264975, 26.84075231083275, 51.53935119640985, 91.86301197616984, 135.60552173222754,
        158.2772939597896, 175.94429948175005, 186.10026577116017, 191.03835189902233, 193.79142934563075, 5.149550414280681, 5.225044498161608, 5.330871595612599, 5.097038429460387, 5.061345197920778,
        4.952619612556758, 5.238790488681439, 5.220150422107773, 4.673136595560209, 3.470407326750581, 1.6301826627113412, 0.919306995405888, 1.1691481307617795, 2.5120509292277093, 5.928811662223684, 13.073000543162143,
        26.867738559287496, 51.56968505705521, 91.89356695637989, 135.62145568511312, 158.28283645867825, 175.94583875252246, 186.1003628811858, 191.03836769237543, 193.79142950841276, 0.7043641243630612,
        0.704547807873158, 0.7029173913986807, 0.6987641869149773, 0.6917754022521901, 0.6687600145371193, 0.6128594822550942, 0.524068930485463, 0.483020371250143, 0.29232076158627185, 0.3590295013677594,
        0.564966556416565, 1.1383398386892298, 2.6110909130131015, 6.022460410496276, 13.160593312141648, 26.95858362880703, 51.668650149243646, 91.99353331223172, 135.67597493747056, 158.30476588282957,
        175.95442432506684, 186.10269279934394, 191.03889956964676, 193.79134657312383, 0.497295407841314, 0.49726414068789077, 0.49818572310338793, 0.49937953540972285, 0.5007225407104011, 0.5015015177565264,
        0.503497174728857, 0.5063385016713563, 0.5164397369040231, 0.543643961112854, 0.6226366440087201, 0.8418810408647565, 1.4371654057873857, 2.928993685388787, 6.346652182182447, 13.48207906754372,
        27.28390550714596, 52.00345904718747, 92.32033430849475, 135.8513753538471, 158.37613100815497, 175.98379181491933, 186.11164277971034, 191.04178168928837, 193.79207464142246]
    chirps:
      episodes: 32
      velocity_rmse_mm_s: [634.0180405124482, 593.4911322267096, 615.5907211002485, 475.20818764972296, 306.7999950080474, 76.9335808854629, 52.01572929517926, 23.531058572101514, 12.156746195258313, 10.511454051641941,
        10.105029287458937, 9.674442460102851, 9.046274701386352, 8.154567571740062, 6.988665882881396, 5.627315700368228, 4.224374062475188, 2.9883687857992776, 2.0333665048441527, 1.369038321391293, 0.950159279452758,
        0.7163702332401254, 0.6066305738724194, 0.564216527693765, 0.5506614812844057, 442.90782546189797, 473.36525496236703, 437.19355998731527, 335.2652179711957, 134.11052180496438, 63.322519596139436,
        40.18987371748959, 23.33011426891475, 12.138680109556976, 10.511188571530086, 10.105029736273337, 9.67444246000751, 9.046274701386352, 8.154567571740062, 6.988665882881396, 5.627315700368228, 4.224374062475188,
        2.9883687857992776, 2.0333665048441527, 1.369038321391293, 0.950159279452758, 0.7163702332401254, 0.6066305738724194, 0.564216527693765, 0.5506614812844057, 280.335611972105, 283.853917543625, 284.6515728333071,
        285.3638194593495, 159.24376482453238, 39.97040815587047, 23.38434547084258, 19.893033609392152, 11.888556347855483, 10.503159319857481, 10.103708184350866, 9.674383177299053, 9.046275391012598,
        8.154567571715496, 6.988665882881394, 5.627315700368228, 4.224374062475188, 2.9883687857992776, 2.0333665048441527, 1.369038321391293, 0.950159279452758, 0.7163702332401254, 0.6066305738724194,
        0.564216527693765, 0.5506614812844057, 207.50184298861845, 205.6049107520021, 206.87557402039866, 201.22439747063115, 183.2082945142055, 105.44494523579412, 12.223787377732243, 11.481698434529374,
        10.748846862048584, 10.385730949766852, 10.094806927869143, 9.672529867964002, 9.046140413053958, 8.154570923287789, 6.988651987523706, 5.627315700342814, 4.224374062475188, 2.9883687857992776,
        2.0333665048441527, 1.369038321391293, 0.950159279452758, 0.7163702332401254, 0.6066305738724194, 0.564216527693765, 0.5506614812844057, 174.57122213604964, 176.08725333666325, 170.97401249159736,
        167.60498447172526, 160.90318603873257, 143.062577964491, 95.6858016898601, 11.083860435583905, 10.60858168687142, 10.37762393807369, 10.09220962161419, 9.671192372017346, 9.045681659137507, 8.154541999793583,
        6.988677215889261, 5.62732164474345, 4.22437176847518, 2.9883687857771006, 2.0333665048441536, 1.369038321391293, 0.950159279452758, 0.7163702332401254, 0.6066305738724194, 0.564216527693765, 0.5506614812844057,
        134.2987001714333, 134.06987125298403, 133.08114900815238, 131.9566085354159, 129.98492034905985, 125.87726382431597, 118.84479675800753, 85.23085094462252, 16.297110037055013, 10.486188288558274,
        10.123652311651762, 9.684177692628099, 9.051139475191743, 8.156699993081002, 6.98947260655954, 5.627588751320516, 4.224398873297797, 2.9883617616336684, 2.033372952673646, 1.3690383213795116, 0.9501592794527578,
        0.7163702332401254, 0.6066305738724194, 0.564216527693765, 0.5506614812844057, 101.72503122738914, 103.12000231489431, 102.78115006856036, 102.09310386446188, 100.69271052814017, 98.07765569010425,
        93.15681258571311, 82.1402635392012, 65.44689238753833, 28.113004366709205, 10.923683856958084, 9.739251488019, 9.07562563274106, 8.168548631897789, 6.994962741013811, 5.629824109285417, 4.225047945895806,
        2.9884857329709247, 2.0334026180876505, 1.3690214380859502, 0.9501642110322976, 0.716370233235969, 0.6066305738724198, 0.564216527693765, 0.5506614812844057, 60.791166277453684, 60.810951797284844,
        61.694709235262835, 60.24544707918383, 60.583017374072035, 60.1825572427054, 58.485131134753736, 52.75782599839549, 44.9512807566769, 29.360500305015083, 16.218201649357223, 10.498686375421874,
        9.15203379663428, 8.205398711056413, 7.0140632337945785, 5.639038663585332, 4.228452835852807, 2.989401295047989, 2.033519581668701, 1.3690787198505356, 0.9501269080532563, 0.7163864794022242, 0.6066310501911888,
        0.5642165276929272, 0.5506614812844055, 26.80198381569545, 26.052367282290767, 26.640107909284122, 26.636214409477944, 25.668811103521833, 25.38814333526677, 24.87803884302463, 23.529259431567496,
        21.495502592885394, 18.136199378685355, 13.33262568678777, 10.951626328601325, 9.39151399130699, 8.312756978410803, 7.069799787716184, 5.666486744155955, 4.2398614694981465, 2.993013501187974, 2.0345386161235677,
        1.3693442194352077, 0.950214539954356, 0.7163271706863213, 0.6066108319784052, 0.5642399828212971, 0.550665362297901, 14.054542659716812, 14.026223779127532, 13.976443413766177, 13.902895770652385,
        13.802468359356277, 13.681630684985109, 13.532576430118981, 13.323681912416728, 12.983211410300296, 12.550826470128042, 11.837535520353068, 10.94172143056656, 9.866249041065274, 8.601690339712789,
        7.22809756147326, 5.742053307700102, 4.272336746888133, 3.0035096876636227, 2.0379250043773163, 1.3703678409889983, 0.9505641188988327, 0.7165188924615886, 0.6066874028043102, 0.5642047130597958,
        0.5506486436164445, 13.939015950287269, 13.929484313055069, 13.913389866319228, 13.889495357565075, 13.853353233762688, 13.799262477475708, 13.714394830044153, 13.58652090715332, 13.387902763339788,
        13.062709684697673, 12.54945206859952, 11.768277070450207, 10.644045993402187, 9.187355100364254, 7.577657014513639, 5.914106517485712, 4.351275440266754, 3.0278927656718864, 2.0459327157524876,
        1.3733980825965204, 0.9518302109110088, 0.7170880424890347, 0.6068553241808614, 0.564279880957156, 0.5505848005898281]
      force_violation_rms_kN: [6.1945377892495594, 6.0930504103504095, 6.907010163585644, 5.613768851749843, 3.884196865917281, 1.266133900217438, 0.854210901998487, 0.41693087528619427, 0.24520421882112362,
        0.26871080589047514, 0.344105610236848, 0.5136727365848863, 0.834659129935062, 1.3594044031452526, 2.1074675958651543, 3.052719245970325, 4.0904143810372595, 5.1073901708397935, 6.017916871752444,
        6.7677953115576095, 7.3356727466762655, 7.731789940569853, 7.989424672898463, 8.148379028861989, 8.242957725096435, 4.701573041917268, 4.893766942217383, 4.25600630146381, 3.4880709091014865, 1.840335285079091,
        1.0144739740529598, 0.7077902534109706, 0.414070808274275, 0.24478782047335687, 0.26867599792604835, 0.3441057140235402, 0.5136727365917744, 0.8346591299350621, 1.3594044031452526, 2.1074675958651543,
        3.052719245970325, 4.0904143810372595, 5.1073901708397935, 6.017916871752444, 6.7677953115576095, 7.3356727466762655, 7.731789940569853, 7.989424672898463, 8.148379028861989, 8.242957725096435,
        3.9953275448616354, 3.9698672442785634, 3.834182798042664, 3.6994713929037335, 1.8937456380410942, 0.6370107289307667, 0.4092445183925382, 0.34869324345046887, 0.24058630347926313, 0.2674180729934697,
        0.34394054224549037, 0.5136712718116845, 0.8346592739354379, 1.3594044031636359, 2.1074675958651543, 3.052719245970325, 4.0904143810372595, 5.1073901708397935, 6.017916871752444, 6.7677953115576095,
        7.3356727466762655, 7.731789940569853, 7.989424672898463, 8.148379028861989, 8.242957725096435, 3.9008656213459756, 3.8509112111810473, 3.822100507503178, 3.646718290549038, 3.2702869241343437,
        1.7559032589703913, 0.20751730627651854, 0.21415677876998257, 0.2249608991174596, 0.2621924989973899, 0.3428029668858299, 0.5134638769953082, 0.8346603272358861, 1.3594037323300665, 2.1074679038756257,
        3.052719245999281, 4.0904143810372595, 5.1073901708397935, 6.017916871752444, 6.7677953115576095, 7.3356727466762655, 7.731789940569853, 7.989424672898463, 8.148379028861989, 8.242957725096435,
        4.858696723453162, 4.866786175426141, 4.70477140536614, 4.526633631714754, 4.240435887850663, 3.7239993954261683, 2.3665520028350415, 0.21071661633971964, 0.22331165525015972, 0.2622302170357893,
        0.34270073991823957, 0.5134328680503479, 0.8347708864295273, 1.3594985476867412, 2.107507260991604, 3.052724334528794, 4.090414562266787, 5.107390170862929, 6.017916871752443, 6.7677953115576095,
        7.3356727466762655, 7.731789940569853, 7.989424672898463, 8.148379028861989, 8.242957725096435, 5.510274509174323, 5.490888690054824, 5.430736703085831, 5.39914099095131, 5.270748004029161, 5.07313208736676,
        4.785984189534356, 3.5162214140607677, 0.5690434489777316, 0.27067824354495984, 0.3468335987064399, 0.5151314628333937, 0.8356787352706065, 1.3601656432335685, 2.1079961953462627, 3.0530002548655837,
        4.090488567440347, 5.107396388619683, 6.017916987467945, 6.767795311572883, 7.335672746676268, 7.731789940569853, 7.989424672898463, 8.148379028861989, 8.242957725096435, 5.84250592148093, 5.951390977648961,
        5.921997849504494, 5.898502888586121, 5.853292337023968, 5.729520106925512, 5.554794870892463, 5.041570531409505, 4.253152823261305, 1.9099824332290685, 0.4925367094255577, 0.525038116495288, 0.8397605547228348,
        1.362842383733533, 2.110064884741203, 3.0545935897804273, 4.0913866397938685, 5.107704321071569, 6.017971339466395, 6.767798802935502, 7.335672418281369, 7.731789940578319, 7.989424672898463, 8.148379028861989,
        8.242957725096435, 5.4965959621587315, 5.504580662990036, 5.592357478001899, 5.463763206804693, 5.510272329930792, 5.529123135604009, 5.401137788051663, 4.938718581659984, 4.319930472399058, 2.8607802226444026,
        1.402737907619562, 0.7128484847961588, 0.8602659980721239, 1.3733699737719087, 2.117451517756119, 3.0601826456622394, 4.09499350794871, 5.10946075535124, 6.018630426469138, 6.767972774228882, 7.335697034027022,
        7.731792186849658, 7.989424636779801, 8.14837902886562, 8.242957725096435, 3.444188409060589, 3.299493982215564, 3.445522321169709, 3.456360134555193, 3.284824833439732, 3.250325709860944, 3.226644328407372,
        3.016216869915865, 2.6402642239580496, 2.145095770650629, 1.360619224728257, 1.0031336846558532, 0.9555534347158193, 1.420818590962042, 2.146126649600772, 3.079424223633244, 4.107225042714115, 5.11555780099989,
        6.021255283537916, 6.768959544444564, 7.336007805724349, 7.73186691964057, 7.989435780781132, 8.148380798248045, 8.242957965044837, 1.635456688668262, 1.6324227886683687, 1.62755059800784, 1.6202625093048784,
        1.613646560641171, 1.6044687074571649, 1.589688997975293, 1.5635072764740614, 1.516331600014579, 1.4717456228471968, 1.3944275915712518, 1.3504322883786277, 1.3873848825136808, 1.6380227955399034,
        2.270652414355881, 3.153726316225611, 4.150895056079975, 5.1360363614472275, 6.029948586981522, 6.772352131016199, 7.33723992170343, 7.732273380626851, 7.989553919733413, 8.148404733789164, 8.242959570860597,
        2.8734829812127485, 2.8725246516135567, 2.870928328548172, 2.867592622589793, 2.861591982193928, 2.853400069732217, 2.8416872743825987, 2.824791792635733, 2.796365481309304, 2.7501088892797068,
        2.678289151186203, 2.5800043061427154, 2.4802628487496685, 2.523126563708196, 2.850339175514308, 3.483896933593927, 4.325596602147249, 5.2092696856311385, 6.0591169348171645, 6.78347841648096, 7.341280511824304,
        7.733671625056008, 7.990013588778977, 8.1485469440105, 8.24300004477208]
      total_cost: [88199.12965067262, 91691.51767453509, 114392.25855045865, 102109.81402911925, 61515.300341096256, 7449.145039698329, 3573.3461258983352, 797.6871190308545, 57.328286021160594, 48.16068799370103,
        45.54923821754688, 42.2791778142724, 37.76250613148389, 32.12813783798977, 26.620388420583865, 23.845611600940522, 27.02083318142281, 38.69585623337035, 58.75304167053415, 84.32326081929781, 110.74195414657373,
        133.6419732843286, 150.85623564580575, 162.49567989218338, 169.81740180243662, 42305.726853902146, 49529.79563209581, 56761.12671020708, 48129.87362342705, 18637.7192086264, 9002.531832835066, 2674.375376048079,
        779.1085065711621, 57.23612436433146, 48.159369340347006, 45.549251432798854, 42.27917781416136, 37.762506131483875, 32.12813783798977, 26.620388420583865, 23.845611600940522, 27.02083318142281,
        38.69585623337035, 58.75304167053415, 84.32326081929781, 110.74195414657373, 133.6419732843286, 150.85623564580575, 162.49567989218338, 169.81740180243662, 17783.8092679957, 18085.457094899284,
        18233.965507255125, 19346.597837691384, 16388.589846092123, 4704.624880299435, 981.2830001495995, 481.9167924262781, 56.018276959599426, 48.122526826844386, 45.54495917655566, 42.279040821944065,
        37.762507674295485, 32.128137838012066, 26.620388420583858, 23.845611600940522, 27.02083318142281, 38.69585623337035, 58.75304167053415, 84.32326081929781, 110.74195414657373, 133.6419732843286,
        150.85623564580575, 162.49567989218338, 169.81740180243662, 10820.588195131177, 10624.457508539888, 10419.87949966533, 9815.73633888851, 8706.84866413128, 5545.9155802527575, 64.02691219176225,
        56.154241989731304, 50.01805010672125, 47.80378565570165, 45.52325945554318, 42.27659991894944, 37.762898947435296, 32.128221716405015, 26.620372690047308, 23.845611600958687, 27.0208331814228,
        38.69585623337035, 58.75304167053415, 84.32326081929781, 110.74195414657373, 133.6419732843286, 150.85623564580575, 162.49567989218338, 169.81740180243662, 7899.327306702285, 7862.452740693515,
        7684.912340967835, 7450.326102212986, 6911.297223996482, 5691.1378198690745, 3617.6830641305046, 53.409987190637366, 49.736506623732694, 47.86223207782608, 45.558751917706886, 42.29501880995231,
        37.772040696871606, 32.131639394449664, 26.621110373942102, 23.84568185338123, 27.020824129085327, 38.695856233565216, 58.75304167053418, 84.32326081929781, 110.74195414657373, 133.6419732843286,
        150.85623564580575, 162.49567989218338, 169.81740180243662, 4956.717786163207, 4919.895833481638, 4871.9354570450305, 4767.576508001288, 4600.6999002715165, 4244.166857101484, 3775.5162725112928,
        2455.8239625402175, 106.98626049051747, 48.81143403133816, 45.83736534277882, 42.418170300156106, 37.82998434832004, 32.156810142897136, 26.631066065011396, 23.849020723965157, 27.021435849340566,
        38.695908265665445, 58.753040738364334, 84.32326081968363, 110.74195414657372, 133.6419732843286, 150.85623564580575, 162.49567989218338, 169.81740180243662, 2886.5835327764435, 2919.7876855340014,
        2902.8004804560055, 2857.8762834984464, 2772.1366163160515, 2629.552816876083, 2422.5802216787934, 2045.0071062108793, 1384.5204325341228, 305.69419840632224, 49.957258978756386, 42.92701964463086,
        38.04507379067157, 32.253516445645275, 26.67424002344203, 23.868921580839963, 27.029437567496135, 38.698677310590746, 58.753664769261945, 84.32327523591276, 110.74195134221581, 133.64197328476337,
        150.85623564580578, 162.49567989218338, 169.81740180243662, 1221.6983573129903, 1226.2389852737826, 1236.7680702401008, 1204.340922686006, 1189.378734164277, 1111.0236167474081, 1049.3375868793846,
        904.4725411852922, 650.6354191868934, 344.4289203470818, 103.4379309098609, 46.88051794666674, 38.76193317618723, 32.56224652393926, 26.818459195634187, 23.93883978461322, 27.06191922682806, 38.71472650498234,
        58.7611207699417, 84.32579084636806, 110.74239331129328, 133.64201676546202, 150.85623104742598, 162.4956798924379, 169.81740180243662, 363.7574051835877, 359.62693189446986, 365.3986737821911,
        364.5913594653828, 348.68136712945807, 342.7373272372845, 326.5386468960945, 293.818244165297, 245.36901860514809, 175.38269877431446, 95.4421606788728, 56.04723188835442, 41.20562424265003, 33.53349207928584,
        27.27653974802116, 24.161054110686567, 27.170787942326804, 38.770652713512966, 58.79092899920647, 84.33993146731983, 110.74778871252438, 133.64351359853492, 150.85648229411473, 162.4957432350976,
        169.81739725272774, 98.77889899095118, 98.51841618714775, 98.05646905336907, 97.36275573551856, 96.33999696778076, 94.8346957360684, 92.83665511344799, 89.83512607387189, 84.34445234547425, 78.84134800312955,
        68.58550937332959, 57.977075406166314, 47.2153126147998, 36.66768733915737, 28.839047274512026, 24.897335625258705, 27.543677815864353, 38.95686431750163, 58.88967986529748, 84.3885652869298, 110.76914348033262,
        133.65164535585114, 150.85909192085637, 162.4962548535641, 169.81744921750635, 109.54194538338905, 109.456420218341, 109.31390034539623, 109.06786367365356, 108.64670743238901, 107.96028934955325,
        106.8349350703154, 105.04050306739383, 102.12971272606109, 97.3288095892853, 89.72977605523907, 78.38552303855079, 63.4588077334108, 47.346345218552145, 34.689105966168384, 27.699989277757744, 28.958016142010326,
        39.615587152992, 59.22048889556996, 84.5479099956894, 110.83944645052719, 133.67978330855655, 150.86924553285726, 162.49962501744503, 169.81844576993834]
      velocity_term: [88162.95523108248, 91647.77433185231, 114336.23502821583, 102061.08430888722, 61482.771148752814, 7445.822912787953, 3573.0251803752963, 797.5184147333341, 57.20983444691934, 48.03104308442022,
        45.37279279494059, 41.961648827276, 37.03832218375878, 30.33683562893936, 22.32269128520187, 14.29669521655607, 7.732300444234178, 3.613715186663059, 1.5321081529149796, 0.6243359324065316, 0.2669186647827348,
        0.13748587266517895, 0.09421942465511601, 0.08108595242206629, 0.07769814102684144, 42287.186206684564, 49509.12999091062, 56736.56408141313, 48106.49390587128, 18628.652281827046, 9001.71902731318,
        2674.1462943957586, 778.9496598343308, 57.11793027177849, 48.02974153163855, 45.37280575563325, 41.96164882716532, 37.03832218375875, 30.33683562893936, 22.32269128520187, 14.29669521655607, 7.732300444234178,
        3.613715186663059, 1.5321081529149796, 0.6243359324065316, 0.2669186647827348, 0.13748587266517895, 0.09421942465511601, 0.08108595242206629, 0.07769814102684144, 17768.34073649163, 18070.00326761339,
        18218.835951039127, 19332.210260583528, 16379.214189657256, 4703.718932058681, 981.1399273274313, 481.7902495752941, 55.90247777561662, 47.993457125207925, 45.368581832071975, 41.961513111193426,
        37.038323531439666, 30.336835628939227, 22.322691285201874, 14.29669521655607, 7.732300444234178, 3.613715186663059, 1.5321081529149796, 0.6243359324065316, 0.2669186647827348, 0.13748587266517895,
        0.09421942465511601, 0.08108595242206629, 0.07769814102684144, 10804.60519382639, 10608.617414144936, 10404.32675253644, 9801.290225140743, 8694.29264482553, 5539.069259083861, 63.92662435711749,
        56.0495631600242, 49.90833325757699, 47.6774289952562, 45.34739104464458, 41.95919615436335, 37.03872286557674, 30.336920022965145, 22.322673751739938, 14.296695216467748, 7.732300444234176, 3.613715186663059,
        1.5321081529149796, 0.6243359324065316, 0.2669186647827348, 0.13748587266517895, 0.09421942465511601, 0.08108595242206629, 0.07769814102684144, 7875.795280770405, 7838.881478320837, 7662.536341908809,
        7429.182252438507, 6892.137980459302, 5675.267809552755, 3606.680240399876, 53.307763060555594, 49.628633805153996, 47.73635343989984, 45.383221228357236, 41.977788506465075, 37.04787530037615,
        30.340276258442394, 22.323356489579812, 14.296750102453366, 7.73229461001416, 3.6137151866138986, 1.5321081529149798, 0.6243359324065316, 0.2669186647827348, 0.13748587266517895, 0.09421942465511601,
        0.08108595242206629, 0.07769814102684144, 4929.484519332953, 4892.725942494846, 4845.209211110043, 4741.097301097669, 4575.4509298950015, 4219.996713263901, 3752.8094125557145, 2440.000751970134,
        106.23770962676043, 48.68475680573939, 45.66135600267721, 42.1006125168482, 37.10544830462437, 30.36494485652301, 22.33264378559111, 14.299386727908459, 7.732560537693731, 3.6137186341371814, 1.5321120368180041,
        0.6243359323960016, 0.2669186647827349, 0.13748587266517895, 0.09421942465511601, 0.08108595242206629, 0.07769814102684144, 2857.7796381802896, 2890.4450142709297, 2873.8205402441718, 2828.892995664393,
        2743.416585429251, 2601.6169170653243, 2396.093997780367, 2022.4433567246406, 1367.3604310665498, 299.90935720180397, 49.539655017724016, 42.60673395104713, 37.31859257298686, 30.45948271597048,
        22.372924680206374, 14.315208074791636, 7.736368493140637, 3.6141712447605663, 1.5321416703117876, 0.6243295494154757, 0.26692177312933746, 0.13748587266357173, 0.09421942465511614, 0.08108595242206629,
        0.07769814102684144, 1197.5990124009147, 1202.129875048265, 1212.475227808953, 1180.7283207534301, 1165.625701379874, 1087.8414747746478, 1026.917929970807, 885.9744324538713, 636.176311076391,
        336.60769392506825, 100.7031799218263, 46.262689367593424, 38.02405076451055, 30.759292005294956, 22.506548261532895, 14.37059458137734, 7.751996610959473, 3.6170365617410427, 1.5325101220915114,
        0.6243583407237929, 0.26690743207967776, 0.13749345899240295, 0.09421997065623695, 0.08108595242186924, 0.07769814102684136, 353.9065770601996, 350.07970164772604, 355.2439586495683, 354.52118434473954,
        339.45079947383385, 333.69649538224553, 317.652024484792, 285.76600044675894, 238.6539897650083, 170.31276150744128, 93.31250096854592, 55.2169406200143, 40.39149614066636, 31.682438256578763, 22.91974021010478,
        14.54073216974508, 7.803214760630308, 3.6270696131608684, 1.5342118617874543, 0.6246693404410051, 0.26696493470112403, 0.13747668453081532, 0.09420669152552144, 0.08110065209066791, 0.07769903320131347,
        96.40952612747178, 96.15699585729561, 95.70794819620639, 95.03406475369974, 94.03438659022893, 92.5626825337788, 90.61770100304636, 87.68628035474916, 82.29104147636222, 76.93441662190985, 66.87030430933915,
        56.41225833652767, 45.62425184502091, 34.37222597434407, 24.191831336888093, 15.04331656154486, 7.962655772283516, 3.657533540713019, 1.5396262613111156, 0.6256773828471762, 0.2672012408679269,
        0.137549979359127, 0.09424108536544523, 0.08107318950789005, 0.07768690494738077, 101.98625566421028, 101.90572106008892, 101.772003482164, 101.54149875476169, 101.14697002736648, 100.50216623652312,
        99.44443592761152, 97.76036588273539, 95.03584967275793, 90.537895368567, 83.39826041237356, 72.65382444650334, 58.287839283292435, 42.10806400386541, 27.885969649837552, 16.436725323954793, 8.41277285135394,
        3.736567885082184, 1.5536266241648211, 0.6286768405253467, 0.26801687263362983, 0.13782430123609635, 0.09430853250790613, 0.08112058129513627, 0.07767249682011013]
      force_term: [36.14827655589585, 43.728932783380564, 56.013023549663906, 48.72972023200657, 32.52919234340466, 3.3221269103868587, 0.32094552304208623, 0.16870429751966934, 0.1184515742412375, 0.12964490928079744,
        0.1764454226063223, 0.3175289869963651, 0.7241839477251321, 1.7913022090503905, 4.297697135381998, 9.548916384384464, 19.288532737188653, 35.082141046707285, 57.22093351761915, 83.6989248868913,
        110.47503548179087, 133.5044874116635, 150.7620162211507, 162.41459393976123, 169.7397036614098, 18.467366707730093, 20.631202203868504, 24.53602999730205, 23.362973121990716, 9.066926799335883,
        0.8128055218873718, 0.22908165231894037, 0.15884673683285933, 0.11819409255296923, 0.12962780870845614, 0.17644567716559537, 0.317528986996058, 0.7241839477251322, 1.7913022090503905, 4.297697135381998,
        9.548916384384464, 19.288532737188653, 35.082141046707285, 57.22093351761915, 83.6989248868913, 110.47503548179087, 133.5044874116635, 150.7620162211507, 162.41459393976123, 169.7397036614098, 15.33234354386626,
        15.341779192769344, 15.065303111232849, 14.342698073378926, 9.356629767465666, 0.9059482407628946, 0.14307282216703263, 0.12654285098321238, 0.11579918398281797, 0.1290697016364453, 0.17637734448368578,
        0.3175277107506607, 0.7241841428558615, 1.791302209072813, 4.297697135381999, 9.548916384384464, 19.288532737188653, 35.082141046707285, 57.22093351761915, 83.6989248868913, 110.47503548179087,
        133.5044874116635, 150.7620162211507, 162.41459393976123, 169.7397036614098, 15.77129228734834, 15.641527329528534, 15.37611048086141, 14.295412131905197, 12.451477890067018, 6.818993251744104,
        0.10028783464470419, 0.1046788297071052, 0.10971684914426778, 0.12635666044546262, 0.17586841089862726, 0.3174037645860285, 0.7241760818585286, 1.7913016934398471, 4.297698938307352, 9.54891638449095,
        19.288532737188657, 35.082141046707285, 57.22093351761915, 83.6989248868913, 110.47503548179087, 133.5044874116635, 150.7620162211507, 162.41459393976123, 169.7397036614098, 23.228989403698076,
        23.278428628283038, 22.10433704895482, 20.90739085203618, 18.96107406008312, 15.72681946075658, 10.941730619052612, 0.10222413008177622, 0.10787281857868972, 0.1258786379262425, 0.17553068934966048,
        0.31723030348724096, 0.7241653964954762, 1.7913631360072644, 4.297753884362292, 9.548931750927855, 19.28852951907117, 35.08214104695131, 57.22093351761915, 83.6989248868913, 110.47503548179087,
        133.5044874116635, 150.7620162211507, 162.41459393976123, 169.7397036614098, 27.01880799578076, 26.95923921810374, 26.519312984684497, 26.28372935828969, 25.072167429270245, 24.02056853677054, 22.600062066980772,
        15.78368102355211, 0.7485508637570245, 0.12667722559877254, 0.1760093401016016, 0.31755778330791085, 0.724536043695648, 1.7918652863741051, 4.298422279420289, 9.549633996056707, 19.288875311646827,
        35.08218963152829, 57.220928701546285, 83.69892488728767, 110.4750354817909, 133.5044874116635, 150.7620162211507, 162.41459393976123, 169.7397036614098, 28.686777697116252, 29.227422878758112,
        28.865269164223722, 28.87339785057727, 28.618799163434826, 27.853183325554898, 26.427540524685835, 22.533790861951886, 17.15452089163459, 5.784841204518112, 0.4176039610323504, 0.3202856935837499,
        0.72648121768471, 1.794033729674816, 4.30131534323565, 9.553713506048295, 19.293069074355508, 35.08450606583021, 57.2215230989502, 83.69894568649735, 110.4750295690866, 133.50448741209988, 150.7620162211508,
        162.41459393976123, 169.7397036614098, 24.079988192071195, 24.08996960010333, 24.273848349163163, 23.595798503680307, 23.737181200337268, 23.16988409840453, 22.40677387997065, 18.49431625569302,
        14.459108110502106, 7.821226422013661, 2.734750988034606, 0.6178285790733276, 0.7378824116766534, 1.8029545186443023, 4.311910934101315, 9.568245203235877, 19.30992261586858, 35.097689943241264,
        57.22861064785022, 83.70143250564429, 110.4754858792137, 133.50452330646965, 150.76201107676974, 162.4145939400162, 169.7397036614098, 9.844876472699715, 9.54129295289576, 10.149345267110451, 10.064782342219228,
        9.22515846070258, 9.035860000750933, 8.884465751537084, 8.05010477261038, 6.712908758728805, 5.0699372668732225, 2.1296597103268526, 0.8302912683400934, 0.8141281019836752, 1.8510538227070856, 4.35679953791639,
        9.620321940941489, 19.36757318169651, 35.14358310035214, 57.25671713741898, 83.7152621268788, 110.48082377782322, 133.50603691400403, 150.76227560258926, 162.414642583007, 169.73969821952664, 2.369372863479408,
        2.3614203298521144, 2.3485208571627214, 2.328690981818816, 2.3056103775518997, 2.272013202289626, 2.218954110401644, 2.1488457191227206, 2.053410869112113, 1.9069313812196786, 1.7152050639902898,
        1.5648170696386579, 1.5910607697788515, 2.295461364813292, 4.647215937623935, 9.854019063713846, 19.58102204358082, 35.29933077678865, 57.35005360398632, 83.76288790408265, 110.50194223946478, 133.51409537649198,
        150.76485083549107, 162.41518166405623, 169.7397623125588, 7.555689719178774, 7.550699158252135, 7.541896863232183, 7.526364918891839, 7.4997374050225005, 7.45812311303013, 7.3904991427039715, 7.280137184658391,
        7.093863053303263, 6.790914220718253, 6.3315156428654795, 5.731698592047455, 5.170968450118309, 5.238281214686719, 6.803136316330825, 11.263263953802948, 20.54524329065638, 35.87901926790979, 57.66686227140509,
        83.91923315516401, 110.5714295778936, 133.54195900732051, 150.77493700034938, 162.41850443614973, 169.7407732731181]
    step_sequences:
      episodes: 32
      velocity_rmse_mm_s: [598.85069562989, 666.6670289104194, 762.3762855718023, 731.0526762808342, 385.86962709160804, 178.07295498922105, 134.8496294280138, 91.19835213169698, 41.39773680103496, 17.84949040902448,
        16.82381214702382, 16.16722012898973, 15.175702695355485, 13.745895882143513, 11.83336608804412, 9.539225717928147, 7.0549013547290205, 4.9369768465162505, 3.3101723525800324, 2.195937478015771,
        1.5138505269971845, 1.1443524809265146, 0.9730857582345422, 0.9057015255014315, 0.8837177104550626, 381.03634176259334, 414.6698843588118, 493.85562513951896, 508.15733572700816, 414.3834392960858,
        198.4276241021083, 133.07535156663718, 86.57094928310774, 41.85794439191275, 17.851178106027795, 16.82381881843907, 16.16722012897622, 15.175702695355481, 13.745895882143513, 11.83336608804412,
        9.539225717928147, 7.0549013547290205, 4.9369768465162505, 3.3101723525800324, 2.195937478015771, 1.5138505269971845, 1.1443524809265146, 0.9730857582345422, 0.9057015255014315, 0.8837177104550626,
        262.94881035552805, 258.3377771257862, 258.3283269069958, 258.990808126972, 228.95373503193233, 92.99996587606276, 65.95252621687135, 66.0647451411869, 39.4050343810382, 17.731718722299327, 16.823524735850018,
        16.167217391489228, 15.17570135403312, 13.745895882132642, 11.833366088044118, 9.539225717928147, 7.0549013547290205, 4.9369768465162505, 3.3101723525800324, 2.195937478015771, 1.5138505269971845,
        1.1443524809265146, 0.9730857582345422, 0.9057015255014315, 0.8837177104550626, 203.43781500637277, 201.66279404779567, 199.8644904694348, 197.51205139503207, 186.35979870426306, 150.4967119805306,
        25.772702395810914, 19.308636527289035, 18.19267742452624, 17.24308156415935, 16.822113885161507, 16.167139151722836, 15.175749698383362, 13.74590422446723, 11.83336697101544, 9.53922571790023,
        7.054901354729019, 4.9369768465162505, 3.3101723525800324, 2.195937478015771, 1.5138505269971845, 1.1443524809265146, 0.9730857582345422, 0.9057015255014315, 0.8837177104550626, 173.37008751894425,
        172.41969549577516, 170.78942080589638, 168.142625736367, 164.51550526788256, 154.77224562890044, 127.43129662473365, 18.33878373949957, 17.540680006552304, 17.242032942641146, 16.82696678208552,
        16.16960579772929, 15.176832733950715, 13.746230259325621, 11.833401292143401, 9.539231479668464, 7.054899707912265, 4.93697684648628, 3.3101723525800324, 2.195937478015771, 1.5138505269971845,
        1.1443524809265146, 0.9730857582345422, 0.9057015255014315, 0.8837177104550626, 142.1465663911103, 141.00630559837154, 141.02817448199406, 139.7370937904456, 137.43329711121737, 133.85887708079372,
        126.14447060405455, 110.49134850689428, 35.383839313009744, 17.380729449657327, 16.869136141672413, 16.185645142736732, 15.183944238739786, 13.74899223407482, 11.834186997030207, 9.539373262285197,
        7.054899097571945, 4.936983009762792, 3.3101746945193824, 2.195937477997095, 1.5138505269971843, 1.1443524809265146, 0.9730857582345422, 0.9057015255014315, 0.8837177104550626, 112.90280440372827,
        112.71292928427411, 112.15850448087758, 111.81429759226454, 109.83181008932746, 108.32870752012359, 103.44752333312435, 93.89442227157855, 69.31817534545006, 38.246018323431215, 17.931870990144592,
        16.256558872450665, 15.211586140616028, 13.760737414687208, 11.838192862746482, 9.540527234800582, 7.055161124740671, 4.937022944154269, 3.310165419533372, 2.1959358961141953, 1.5138424765814633,
        1.1443524809200734, 0.9730857582345421, 0.9057015255014315, 0.8837177104550626, 69.09658345894549, 68.79308578138732, 68.38992731882642, 67.88388324367722, 67.12072283221462, 66.53275827510659,
        63.81818233433867, 59.18229969342465, 52.195102054842174, 40.36264242065537, 25.825741425665093, 18.227138913303275, 15.386320292857071, 13.803040801293358, 11.852891541046615, 9.545109986149855,
        7.056690879105322, 4.937452089112306, 3.3102479657124433, 2.1959369495008243, 1.5138317327629596, 1.1443670591083241, 0.9730907516239459, 0.905701525500194, 0.8837177104550625, 34.68504907868294,
        34.68718623443375, 34.62949222097187, 34.6159696097313, 34.409661567949286, 33.86521398004025, 32.51889037242119, 30.923055387457534, 29.32519766572808, 26.078020072040655, 22.610820027641985, 18.743390657400678,
        15.825078492012713, 13.984503381909946, 11.901196663252307, 9.560665945789273, 7.062060335922071, 4.939421535807488, 3.310922708650909, 2.196179664581675, 1.5139313948588038, 1.144389939098749,
        0.9730919993286743, 0.9057180530019393, 0.8837138080509961, 23.290350833830065, 23.259952618815902, 23.20969511985568, 23.120367905036776, 22.965008170224458, 22.697068364944275, 22.297398345409583,
        21.847258343028205, 21.30145840989242, 20.530625596188802, 19.33104178763027, 17.620773657975914, 15.820200139631261, 14.082819785491758, 11.996700950175235, 9.593665809694235, 7.076331585640144,
        4.9456140048544, 3.3134998593127807, 2.197186749928613, 1.514258649872779, 1.1444901529255813, 0.9730718517993991, 0.9056884428576784, 0.8837301711824135, 19.86756929189002, 19.856829512176823,
        19.837939092628215, 19.803762112204097, 19.744542414661957, 19.648251275528636, 19.48040392344109, 19.202922219335427, 18.775585879186693, 18.27151404152553, 17.65855980558755, 16.77827704902103,
        15.507036709987736, 13.899733974847786, 11.897360586186148, 9.57647829027428, 7.086267365840323, 4.9577760631735535, 3.321060133674316, 2.2006723930950582, 1.51552952141228, 1.1449495860083017,
        0.97329128506634, 0.9057201666556729, 0.8837379209848754]
      force_violation_rms_kN: [6.0810115790587576, 7.828232774820329, 9.81536819960432, 10.004117089556939, 6.7300812394102545, 4.230128230306807, 3.5845644177589144, 2.937084918578606, 1.6175084428055666,
        0.4134978548209835, 0.5600410181511623, 0.9165491121092861, 1.5111859363697915, 2.431119889747492, 3.726630543021957, 5.342450816501428, 7.0175145028569546, 8.681702010783244, 10.154857500258306,
        11.351559633427613, 12.227090962475751, 12.76957224669602, 13.105753795035904, 13.3073360885119, 13.4252274314389, 3.7911164195327087, 4.278077977017878, 5.427254235696778, 6.6211722084477955, 6.627026347895388,
        4.512566747378371, 3.60556736700959, 2.8531584751551256, 1.6326356676111167, 0.4132101968519406, 0.5600409443507031, 0.9165491121164805, 1.5111859363697915, 2.431119889747492, 3.726630543021957,
        5.342450816501428, 7.0175145028569546, 8.681702010783244, 10.154857500258306, 11.351559633427613, 12.227090962475751, 12.76957224669602, 13.105753795035904, 13.3073360885119, 13.4252274314389, 3.400583180333768,
        3.3007719425526716, 3.2314836447808184, 3.0972403332354945, 2.5739828154631965, 2.0483089891079374, 2.30315906300129, 2.3183278036361266, 1.365036372963667, 0.4063214896260084, 0.5600259581910841,
        0.9165510096450477, 1.5111855104722485, 2.431119889763102, 3.726630543021957, 5.342450816501428, 7.0175145028569546, 8.681702010783244, 10.154857500258306, 11.351559633427613, 12.227090962475751,
        12.76957224669602, 13.105753795035904, 13.3073360885119, 13.4252274314389, 3.4629413978982275, 3.4140829813378217, 3.3733926417346027, 3.2568617252884926, 2.9993754356255704, 2.302315160424457,
        0.3409495429394946, 0.300912032928582, 0.32415148735676574, 0.36870370048011847, 0.5601569556425986, 0.9166216487235896, 1.5112101444604504, 2.4311226068527887, 3.726630485503657, 5.3424508165249165,
        7.017514502856955, 8.681702010783244, 10.154857500258306, 11.351559633427613, 12.227090962475751, 12.76957224669602, 13.105753795035904, 13.3073360885119, 13.4252274314389, 4.236218956306116, 4.186257911136255,
        4.13926285182307, 4.038641279822007, 3.9082031798433374, 3.626501427615378, 2.9753378240597703, 0.27427044445942356, 0.28968981465278565, 0.3712590641357263, 0.5614836179603006, 0.9173703803167191,
        1.5115356800343243, 2.4312837823533306, 3.726671508639217, 5.342454186656359, 7.017514513366759, 8.681702010811165, 10.154857500258304, 11.351559633427613, 12.227090962475751, 12.76957224669602,
        13.105753795035904, 13.3073360885119, 13.4252274314389, 5.068293958818714, 5.021895600811455, 5.0076492679166105, 4.956256647985336, 4.859203560451099, 4.739129508610669, 4.510005171415391, 4.130588970870924,
        1.253547446982743, 0.38353160151705845, 0.5694944185432775, 0.9205927852512871, 1.5129725972150139, 2.432190417750001, 3.7271318656083037, 5.342631000548564, 7.017549786669983, 8.68170494337284,
        10.154857926816838, 11.35155963345004, 12.227090962475753, 12.76957224669602, 13.105753795035904, 13.3073360885119, 13.4252274314389, 5.753988559684547, 5.7329985878982725, 5.69803449953703, 5.714040653044836,
        5.637278656285874, 5.636770441681575, 5.463231135075473, 5.074101152470238, 4.0753878563370485, 2.409347411679617, 0.8128213868026414, 0.9346255182934057, 1.5194753597694783, 2.4357360954264795,
        3.7290282010088514, 5.343610409285161, 7.017999239307087, 8.681864565122783, 10.15488897565745, 11.351561642027438, 12.227091023666645, 12.769572246706113, 13.105753795035904, 13.3073360885119,
        13.4252274314389, 5.710891081087436, 5.671965401168995, 5.651673688469973, 5.614107145791808, 5.6251373205014765, 5.595798819961875, 5.382867159858814, 4.979034126535466, 4.561523502569196, 3.6132452476529364,
        2.0893785216089706, 1.4024530631787653, 1.5824408710552795, 2.452738751470636, 3.736178322934741, 5.347246736780073, 7.0197859143476, 8.682762832143707, 10.155285334384123, 11.351686576655334, 12.227106877475906,
        12.769572983828231, 13.105753889365307, 13.307336088515761, 13.4252274314389, 3.902307831058498, 3.9114898526385673, 3.8946455834618066, 3.927570361163544, 3.899823876765778, 3.9141770075839557,
        3.8326228590540974, 3.59301200198276, 3.398542263185867, 2.8490278441149313, 2.388013767791208, 1.8486775243297258, 1.7885114332693723, 2.5556275135290045, 3.7723099488004928, 5.359771091060015,
        7.025861068854721, 8.685875696092596, 10.156854342801923, 11.352389910326485, 12.227317742799558, 12.769628979401752, 13.10576358729577, 13.3073369030818, 13.42522744677259, 2.638438306668812, 2.6378372064609548,
        2.635850239333958, 2.632014025109942, 2.6259894413247573, 2.611649530295227, 2.588488448944803, 2.5482659410609063, 2.487012943369658, 2.3922465329914333, 2.2892593518797284, 2.1391768871790022,
        2.1521454772388173, 2.792579483742957, 3.924078203291566, 5.410426437763712, 7.047384703679063, 8.696329120935571, 10.162048202072521, 11.354803907565678, 12.228157120437096, 12.769906022060816,
        13.105844850306694, 13.307349373770588, 13.425233230663292, 2.873299943136099, 2.8719872540683884, 2.870037595919038, 2.866780747529222, 2.8630484001139505, 2.8565437553035005, 2.847427308263085,
        2.837015235983567, 2.819795656129619, 2.8107739379500267, 2.8101772598997123, 2.8417579496163983, 2.954019253089974, 3.380208861030531, 4.242543730926255, 5.581283563985483, 7.125170075789739, 8.732972188611228,
        10.179479119225785, 11.362711609285403, 12.230922991462124, 12.770874112311072, 13.106168515244084, 13.307452769834526, 13.425257501328447]
      total_cost: [117914.32369408297, 149519.73939569195, 194112.84457576848, 197723.29203283088, 90703.30729205167, 48505.514278632356, 32077.936630966255, 13485.885528144072, 3164.6971292162475, 278.480206405065,
        246.99084558818083, 233.92942257184058, 214.44273179368196, 186.695957657918, 150.33321277669998, 110.57548312391036, 74.11585508977329, 62.665805057155566, 69.79985404835128, 87.1970046706819,
        106.26993917174963, 120.93718822730868, 131.2274102073368, 137.84648930243264, 141.87530273922582, 46159.5455107016, 55325.59812084969, 78719.77987483313, 99784.84724101904, 95221.74085544131, 54270.97125977355,
        33960.118881449285, 14165.742848479442, 3273.097490320972, 278.5561677425867, 246.99095529544653, 233.9294225719825, 214.44273179368207, 186.695957657918, 150.33321277669998, 110.57548312391036,
        74.11585508977329, 62.665805057155566, 69.79985404835128, 87.1970046706819, 106.26993917174963, 120.93718822730868, 131.2274102073368, 137.84648930243264, 141.87530273922582, 21478.17307132237,
        20855.823603824625, 20792.601004009935, 21281.272481765136, 17839.484560792942, 11096.980865247486, 12012.57067692604, 11048.057476707269, 3427.4680733316, 273.5369518948883, 246.99142465807182,
        233.92946949285326, 214.44270160471459, 186.69595765787204, 150.3332127767, 110.57548312391036, 74.11585508977329, 62.665805057155566, 69.79985404835128, 87.1970046706819, 106.26993917174963, 120.93718822730868,
        131.2274102073368, 137.84648930243264, 141.87530273922582, 12339.841070957467, 12286.70491722977, 12122.513250794605, 12184.714964404957, 10923.560681130704, 7783.440273927303, 400.8350705192804,
        319.4170316790062, 289.948194009295, 255.2534768022312, 247.00965235618582, 233.93867276274185, 214.44478791581182, 186.6961139369022, 150.33320667000135, 110.575483123713, 74.11585508977328, 62.665805057155566,
        69.79985404835128, 87.1970046706819, 106.26993917174963, 120.93718822730868, 131.2274102073368, 137.84648930243264, 141.87530273922582, 9328.012848634495, 9210.900445812804, 9039.230997011964, 8792.724331549078,
        8436.1227291609, 7473.69380274629, 5413.527558430224, 269.89298965325105, 260.72232641237287, 255.23788731223766, 247.12664926503956, 234.0077620107826, 214.4733335892062, 186.70344700154408, 150.33419709947097,
        110.57558239685079, 74.11583950226147, 62.665805057235104, 69.79985404835128, 87.1970046706819, 106.26993917174963, 120.93718822730868, 131.2274102073368, 137.84648930243264, 141.87530273922582,
        6385.555566958688, 6233.90218088382, 6260.637812696698, 6144.596211397354, 5949.384768662668, 5691.359792465833, 5158.733947128934, 4041.530353831832, 764.1133499505825, 257.7292063989974, 247.8335444186443,
        234.28388003980265, 214.60323453273938, 186.75120964878505, 150.34638968680184, 110.57787002099896, 74.11626329320572, 62.66583414993402, 69.79986624564108, 87.19700467108603, 106.26993917174966,
        120.93718822730868, 131.2274102073368, 137.84648930243264, 141.87530273922582, 4335.821363002245, 4319.965281085884, 4315.895348970966, 4259.847823127102, 4063.327535970857, 3973.2937685182314,
        3624.319818499767, 2991.5871619268055, 1841.1707351702992, 727.7655424986438, 273.9174861194178, 235.60222119803623, 215.0373855560005, 186.93093059882455, 150.39880466250037, 110.59241783569105,
        74.12180635623609, 62.66785448360128, 69.80040957929273, 87.19704659993927, 106.26992515444836, 120.93718822759865, 131.2274102073368, 137.84648930243264, 141.87530273922582, 2011.5952567776835,
        2016.4249108442234, 2023.231510924442, 2002.0329798784646, 1961.6988279031043, 1949.396163121073, 1795.574293679353, 1562.6061175321113, 1287.7320638343338, 832.0394227525442, 441.3570224437427,
        271.01994793330977, 219.09213410015275, 187.58766452900898, 150.59925335339395, 110.64719478943664, 74.14502956592916, 62.67976968202756, 69.80689556829189, 87.1996218681165, 106.2702995771503,
        120.9372129031479, 131.22741706814784, 137.84648930256162, 141.87530273922587, 820.7164741238358, 822.801256004109, 821.7670539161301, 825.867690137682, 818.6572444605562, 785.5902953395536, 692.2453674125671,
        627.1378264081653, 564.1559609863433, 456.1156923303065, 367.23002111474403, 277.12209545847827, 229.2563302981537, 191.45763355379947, 151.33638968831787, 110.8504286698135, 74.22349155720626,
        62.72157926308038, 69.83309487553191, 87.21438391265463, 106.27547302957936, 120.93882780166682, 131.2277042536136, 137.8465259966294, 141.87529925514832, 446.6736298550653, 445.17142278124174,
        442.565996857549, 437.85077525905825, 429.8887016752266, 416.4966729399521, 396.8061678203124, 378.8301463080378, 359.3368357799067, 335.14302488080597, 300.3322065861332, 261.7084899561711, 226.79137498019242,
        193.09509472979724, 153.21670239368697, 111.37021312595088, 74.47064036447722, 62.86000734194107, 69.92028767550723, 87.26532722053778, 106.29620471196795, 120.94662162286731, 131.23018494936665,
        137.84691328967926, 141.87549451248753, 340.97355042974345, 340.64948063946287, 340.08173004648404, 339.05806522192546, 337.0673371274052, 333.7302392461401, 327.77901100463765, 318.10096128294117,
        304.06964563333014, 288.8061167079821, 273.53397783112825, 251.76484342018225, 223.44669130894926, 190.9710566887212, 152.42318318006048, 111.7446104877468, 75.08191041408898, 63.30480632804746,
        70.21034410336932, 87.43246198785404, 106.36484025278773, 120.97398540732736, 131.2400378867299, 137.85016664818318, 141.87626551674194]
      velocity_term: [117885.0089948838, 149473.68926373086, 194038.9202037004, 197642.30696982893, 90666.29298458553, 48496.036219562135, 32075.525201894678, 13484.466400743557, 3164.1089890365165, 278.30538531872014,
        246.7189792272322, 233.38710834262073, 213.1945218918047, 183.77129525907972, 143.89654230384113, 97.61956628663168, 50.34239716158176, 22.97490345175036, 9.288893656173613, 3.549682305633579, 1.3918522801115134,
        0.6349189716786446, 0.3830625574068675, 0.3025207706948506, 0.2778209602686269, 46144.96735148531, 55309.52981532257, 78696.0762630033, 99752.0926908497, 95191.78016240089, 54257.69547057492, 33955.73780495801,
        14164.335105669508, 3272.5034493249677, 278.3813681268736, 246.71908917532372, 233.38710834275668, 213.19452189180464, 183.77129525907972, 143.89654230384113, 97.61956628663168, 50.34239716158176,
        22.97490345175036, 9.288893656173613, 3.549682305633579, 1.3918522801115134, 0.6349189716786446, 0.3830625574068675, 0.3025207706948506, 0.2778209602686269, 21465.472456991727, 20843.518464067383,
        20780.50730805094, 21269.225694658402, 17828.60287091381, 11093.040446961968, 12011.648691456841, 11047.094900739628, 3426.985503194449, 273.3627995902326, 246.71959307133085, 233.38715481471618,
        213.19449182016655, 183.7712952589998, 143.89654230384116, 97.61956628663168, 50.34239716158176, 22.97490345175036, 9.288893656173613, 3.549682305633579, 1.3918522801115134, 0.6349189716786446,
        0.3830625574068675, 0.3025207706948506, 0.2778209602686269, 12326.019256228567, 12273.123605031125, 12109.245265557336, 12172.31970904108, 10912.357770284907, 7774.646217557717, 400.5128318286932,
        319.2931929875558, 289.8099790866453, 255.08137942858716, 246.7379755213538, 233.39632974069715, 213.19654939210912, 183.77144699668173, 143.8965356983076, 97.61956628631465, 50.34239716158176,
        22.97490345175036, 9.288893656173613, 3.549682305633579, 1.3918522801115134, 0.6349189716786446, 0.3830625574068675, 0.3025207706948506, 0.2778209602686269, 9309.054819233417, 9192.049161313022,
        9020.559295061783, 8774.298030010363, 8418.27341665258, 7457.4260905124775, 5400.780716557618, 269.770648331402, 260.58828175646056, 255.06561300048034, 246.85470900102243, 233.4650277322742, 213.22469405193783,
        183.7784718873211, 143.8973960133516, 97.61964499105078, 50.3423804134038, 22.974903451522895, 9.288893656173602, 3.549682305633579, 1.3918522801115134, 0.6349189716786446, 0.3830625574068675, 0.3025207706948506,
        0.2778209602686269, 6360.726121184815, 6209.243922432442, 6235.967785854209, 6120.1533547181425, 5925.520603181052, 5668.567274565236, 5137.173255364307, 4022.128434906136, 761.8247395487682, 257.5523684566594,
        247.5590853298598, 233.73918865182495, 213.3527992199868, 183.8244255889224, 143.9080986157528, 97.62106953510424, 50.34254127522629, 22.9748941421495, 9.288895303178439, 3.549682305568633, 1.3918522801115136,
        0.6349189716786446, 0.3830625574068675, 0.3025207706948506, 0.2778209602686269, 4306.33790500434, 4290.70862267118, 4287.0565645430415, 4230.724860054063, 4034.3707867639223, 3944.510612423198,
        3596.7447068647575, 2967.5837973794096, 1825.5207334692125, 721.907680393427, 273.4485980673379, 235.04639285498374, 213.7795062187592, 183.99728170230176, 143.954398008912, 97.63069321153397, 50.344684303551986,
        22.975127099055598, 9.288939073696392, 3.5496851134302965, 1.3918392957977672, 0.6349189716692051, 0.3830625574068677, 0.3025207706948506, 0.2778209602686269, 1987.6813019943943, 1992.7784400918874,
        1999.9077978878092, 1978.7763993682563, 1938.9863789336825, 1927.068149063133, 1774.112649397634, 1543.103399114019, 1271.9730052865045, 821.9361852022354, 438.0113872454315, 269.8946761989042,
        217.78764226972459, 184.62489589334248, 144.1324085325622, 97.66693543674485, 50.354310124348785, 22.976919307528217, 9.289179572459783, 3.549702222523632, 1.39181977032321, 0.6349212029583977,
        0.38306776940003695, 0.30252077069372424, 0.27782096026862696, 811.043093664915, 813.1187474657067, 812.1338284583354, 816.2551002754907, 809.1598578498831, 776.3160784735466, 683.4160682629364,
        619.1840462835588, 557.1171519875543, 450.70182997799225, 363.3313457180231, 275.1128724308485, 227.6592262282791, 188.34009482859676, 144.77278924635002, 97.80709768231863, 50.386488085637694,
        22.98367108234026, 9.29060984832718, 3.55005226362272, 1.391913511914772, 0.6349674507924943, 0.3830668640613002, 0.30252850282379873, 0.27781726310081895, 442.0766026789724, 440.57931680781337,
        437.9802820950417, 433.27729452588017, 425.339213469795, 411.9940156707139, 392.3798572160404, 374.52060289137984, 355.2188617362107, 331.39649704327144, 297.08644137413376, 259.10346065343106,
        224.37844752551533, 189.34797401807248, 146.23834346356787, 98.07242826346524, 50.467967588266475, 23.003980626102067, 9.29576308951758, 3.5514645258301147, 1.392317597128039, 0.6350763922790174,
        0.3830738346381658, 0.30251531336956905, 0.27782498181090315, 335.92906274340174, 335.61015499558556, 335.051322243505, 334.0434072994432, 332.0732129177218, 328.768080078976, 322.8660716344598,
        313.25107203818214, 299.3246919918772, 284.1872127628947, 269.06343721470495, 247.40423339788347, 218.9584601649566, 185.4447343354956, 144.09884565047292, 97.52121534132951, 50.46066289441801,
        23.029431892860934, 9.308965502657736, 3.5560967613666064, 1.3937539313595397, 0.6355009471130514, 0.38324010175462647, 0.3025510563859929, 0.27783492109652136]
      force_term: [29.290650373524684, 46.03938572778111, 73.92026562924292, 80.98506300187634, 37.014307466180696, 9.475912779014164, 2.409091749221603, 1.416390973187216, 0.5828641706363399, 0.16932132546497708,
        0.2664454577234174, 0.5369724065739846, 1.2429765573470442, 2.9195954165358375, 6.431880392107856, 12.951597987356518, 23.7734579281915, 39.690901605405216, 60.51096039217768, 83.64732236504832,
        104.87808689163819, 120.30226925562995, 130.84434764992992, 137.54396853173782, 141.59748177895713, 14.468560587982903, 16.000028695864525, 23.632904368216064, 32.71540851049148, 29.956059706842904,
        13.275789198700997, 4.378869570408066, 1.4050277795338664, 0.5887663100417218, 0.16929985483314308, 0.2664452168972357, 0.5369724065797205, 1.2429765573470437, 2.9195954165358375, 6.431880392107856,
        12.951597987356518, 23.7734579281915, 39.690901605405216, 60.51096039217768, 83.64732236504832, 104.87808689163819, 120.30226925562995, 130.84434764992992, 137.54396853173782, 141.59748177895713,
        12.463251512150483, 12.097808244076225, 11.961462492366625, 11.96118059085068, 10.82442411157527, 3.9351387438286225, 0.9168898375450257, 0.9575192167734443, 0.47718403429607403, 0.16866782658383486,
        0.2664106835154168, 0.5369728554910166, 1.2429764400177286, 2.9195954165696634, 6.431880392107856, 12.951597987356518, 23.7734579281915, 39.690901605405216, 60.51096039217768, 83.64732236504832,
        104.87808689163819, 120.30226925562995, 130.84434764992992, 137.54396853173782, 141.59748177895713, 13.471379428796656, 13.26028959158793, 12.998141798723674, 12.176962229084268, 11.056543997969536,
        8.724317233610302, 0.3167187858200775, 0.11832673244294263, 0.1327241823180206, 0.16663173314069657, 0.26625593160678585, 0.5370011993985859, 1.2430051791724361, 2.9195999579179404, 6.431880890942835,
        12.951597987476177, 23.773457928191508, 39.690901605405216, 60.51096039217768, 83.64732236504832, 104.87808689163819, 120.30226925562995, 130.84434764992992, 137.54396853173782, 141.59748177895713,
        18.60378755385902, 18.503829727655148, 18.338963137257913, 18.120424598335298, 17.584200614666255, 16.065897723510673, 12.65766225158692, 0.1168331835088507, 0.12855391558043439, 0.16680867125419235,
        0.2665193607915721, 0.5373924558624762, 1.2434061927382174, 2.9199081319205, 6.432011005368584, 12.951618555877785, 23.7734590888577, 39.69090160571218, 60.51096039217771, 83.64732236504832, 104.87808689163819,
        120.30226925562995, 130.84434764992992, 137.54396853173782, 141.59748177895713, 24.573721200661794, 24.405466187772063, 24.424300335245984, 24.20830603735694, 23.647579829135505, 22.606106458759786,
        21.42377085062523, 19.34571317329336, 2.283045670625049, 0.17136745387546293, 0.2690381855589638, 0.5393495653317241, 1.2452019682224336, 2.9217170775600434, 6.433500990298248, 12.952481635972525,
        23.773722017979352, 39.69094000778453, 60.51097094246269, 83.64732236551741, 104.87808689163826, 120.30226925562995, 130.84434764992992, 137.54396853173782, 141.59748177895713, 29.347943056864658,
        29.121437946520267, 28.70502069056743, 28.99472204943035, 28.837527662925392, 28.681695573579894, 27.49976366343716, 23.95920829493171, 15.640580539608068, 5.8523103609102245, 0.46342045091449474,
        0.5504818853826904, 1.252645992711359, 2.9285819142206546, 6.4396165728373544, 12.957405774234891, 23.77712205268413, 39.69272738454573, 60.51147050559632, 83.64736148650903, 104.8780858586505,
        120.30226925592943, 130.84434764992992, 137.54396853173782, 141.59748177895713, 23.8841769582204, 23.617323043756556, 23.297568779469064, 23.231114663804295, 22.689270365262114, 22.305938974924498,
        21.446193575848678, 19.491779307459847, 15.751333239739196, 10.097582974595754, 3.340166562980123, 1.1198801277979378, 1.299240340423882, 2.9577016533641154, 6.462054740080707, 12.975941727296497,
        23.79071944158039, 39.702850374499356, 60.517715995832056, 83.64991964559282, 104.878479806827, 120.30229170018946, 130.8443492987478, 137.543968531868, 141.59748177895716, 9.663973589976045, 9.673104076154171,
        9.623796952692953, 9.603169800930983, 9.48799484616481, 9.265058725369283, 8.820700324405818, 7.945452077881625, 7.030766646075802, 5.408134716823216, 3.8931276367037193, 2.003828009354922, 1.5918474013654798,
        3.112454564677094, 6.558811840393232, 13.039013362099649, 23.837003471568572, 39.737908180740085, 60.54248502720473, 83.66433164903188, 104.88355951766475, 120.30386035087426, 130.84463738955233,
        137.54399749380553, 141.59748199204742, 4.5862138013101745, 4.581305801415226, 4.574934852571789, 4.5627430684480395, 4.538821962580034, 4.494072282270274, 4.417905097008666, 4.301276950879139,
        4.109861595926823, 3.738624556938647, 3.240095362959371, 2.599576292058271, 2.40766147339773, 3.742043077073978, 6.973567368154081, 13.293471465582252, 24.002672776210726, 39.85602671583902, 60.62452458598967,
        83.71386269470767, 104.90388711483993, 120.31154523058817, 130.8471111147286, 137.54439797630977, 141.59766953067668, 5.036291600029438, 5.031131185499752, 5.0222165934339955, 5.006473849574325,
        4.985955478390626, 4.9540151688418765, 4.9048426600046025, 4.841881707407622, 4.737101554704305, 4.613114207943379, 4.46484148133291, 4.355071172676189, 4.482935910836028, 5.521254437065089, 8.31956224008774,
        14.221038434501825, 24.621247519670987, 40.275374435186556, 60.90137860071159, 83.8763652264874, 104.97108632142825, 120.3384844602143, 130.8567977849754, 137.54761559179707, 141.59843059564534]
    velocity_shapes:
      episodes: 32
      velocity_rmse_mm_s: [444.04424981648975, 500.08455926700134, 566.5663370897156, 504.02742112715936, 306.94292671516916, 149.27663624433632, 100.01076618039339, 70.40617315909194, 27.38843706710412,
        12.229535137763962, 11.593530901620571, 11.130857493032174, 10.437102557362726, 9.447480480727974, 8.157348308587714, 6.608834297031786, 4.978663696215667, 3.512173250098395, 2.372240997648578,
        1.5926866951295275, 1.1102051342613497, 0.8410700004092507, 0.708728912783092, 0.6537672942860612, 0.6347726630009491, 290.1241839694138, 298.88539032237077, 296.5053739263697, 348.3772177529133,
        298.36360482689827, 136.10686520355327, 93.0028391704611, 61.99188226187369, 28.047163490298587, 12.229494901256862, 11.593536252277607, 11.130857492939587, 10.437102557362726, 9.447480480727974,
        8.157348308587714, 6.608834297031786, 4.978663696215667, 3.512173250098395, 2.372240997648578, 1.5926866951295275, 1.1102051342613497, 0.8410700004092507, 0.708728912783092, 0.6537672942860612,
        0.6347726630009491, 205.89331645396496, 205.15909191263518, 195.5264706937943, 187.92186660931955, 126.71230235628842, 45.56199974940375, 44.592218243133985, 39.2832309860272, 23.06503398788898,
        12.192839524422345, 11.592354197959855, 11.130814944231041, 10.437101756461317, 9.447480480695745, 8.157348308587714, 6.608834297031786, 4.978663696215667, 3.512173250098395, 2.372240997648578,
        1.5926866951295275, 1.1102051342613497, 0.8410700004092507, 0.708728912783092, 0.6537672942860612, 0.6347726630009491, 162.67468257701452, 162.08254971765797, 157.45991840580453, 142.6104654269641,
        132.55639110250553, 85.59902559868658, 13.912978641115446, 13.484657280153627, 12.62523484954442, 11.882429607786163, 11.584214484036718, 11.128835030566306, 10.436836771172896, 9.44746883708851,
        8.157348041737707, 6.6088342970065135, 4.978663696215666, 3.512173250098395, 2.372240997648578, 1.5926866951295275, 1.1102051342613497, 0.8410700004092507, 0.708728912783092, 0.6537672942860612,
        0.6347726630009491, 130.32009846980634, 132.37192599259396, 130.55034946484668, 127.5889954484183, 113.01124910741339, 104.53769846219505, 69.76107580038479, 12.39174965183585, 12.071336836658269,
        11.869668931302794, 11.57834836737283, 11.125409962343257, 10.435133528383133, 9.446924634740334, 8.157245186993036, 6.608806831626335, 4.978668298368531, 3.5121732500740963, 2.372240997648579,
        1.5926866951295275, 1.1102051342613497, 0.8410700004092507, 0.708728912783092, 0.6537672942860612, 0.6347726630009491, 100.84588525184908, 100.06008561117136, 99.30665277875988, 98.80132971063838,
        94.0446913805526, 87.79622524242957, 79.75174615462232, 55.55579579456749, 16.916368812487992, 11.91353150986999, 11.590232029226321, 11.128860436414744, 10.435300092581684, 9.446182761664842, 8.156617530969978,
        6.6085910822304434, 4.978604553989075, 3.5121674486574808, 2.372242150997508, 1.592686695113972, 1.110205134261349, 0.8410700004092507, 0.708728912783092, 0.6537672942860612, 0.6347726630009491,
        74.36652858750651, 74.08618893087437, 73.65140408991263, 72.89859347278286, 71.69786028727965, 67.2437548154339, 62.666196286515955, 51.12484465844243, 36.39295728842089, 20.980160596250375, 12.089515696163911,
        11.146942516299637, 10.442095739488769, 9.448585787965017, 8.156967908611138, 6.608213632720186, 4.978277407820757, 3.5119962192568486, 2.372205965140191, 1.5926924285187682, 1.1102127210663304,
        0.841070000403453, 0.7087289127830925, 0.6537672942860612, 0.6347726630009491, 40.025087340432385, 39.66503623109018, 38.66822391109818, 39.74604075183721, 40.05999280896297, 38.4690705397681, 37.34646339969893,
        32.83249299946245, 26.61927914540912, 19.112561118924276, 15.750173185485163, 11.811952585175044, 10.460623401733198, 9.455926859677449, 8.160116894546318, 6.609222263790636, 4.978256854399292,
        3.511827892845563, 2.372050957092149, 1.5926669753224645, 1.110187024311721, 0.8410725116337556, 0.7087298292383583, 0.6537672942847563, 0.634772663000949, 20.181640969661306, 20.129743561561742,
        20.05382722631051, 19.93515550178145, 19.763550763439373, 19.386735269862704, 18.77234895736594, 17.7827446495074, 14.37682333678966, 13.429376458520014, 12.638134366443518, 11.598973040708383,
        10.53760849397185, 9.47068370621828, 8.166687544322777, 6.612114887535214, 4.9794560305715585, 3.5120806019257738, 2.3719581256118674, 1.5925673277748378, 1.110121576960883, 0.8410293243283962,
        0.7087245260620563, 0.653773497334287, 0.6347747965520633, 14.03666068162049, 14.014963708503632, 13.966841981125922, 13.883254965519672, 13.813087471104405, 13.696803385601639, 13.484109432843255,
        13.088155545899548, 12.688602115600645, 12.295054879448806, 11.870004219867472, 11.309595345571804, 10.529792729991064, 9.489426091451264, 8.175701953089455, 6.615872098326563, 4.981024078682664,
        3.5126939766339373, 2.3722098624943344, 1.5925778227550684, 1.1101270751610952, 0.8409459626622512, 0.7087159813276808, 0.6537443704610184, 0.6347810818242153, 13.560450360457883, 13.551316733982084,
        13.537311711386463, 13.512312387803496, 13.47500463243766, 13.416919461293881, 13.317673636295543, 13.125612790450756, 12.792657852482899, 12.3614033990517, 11.880445553425949, 11.264129172561065,
        10.48452301964915, 9.46723251866045, 8.165330283396193, 6.61031092720392, 4.978943891590987, 3.5120555066602983, 2.372162507313115, 1.5926071370083867, 1.1102216641749285, 0.8410574412388613, 0.7086614571270385,
        0.6537486051582191, 0.634791074483113]
      force_violation_rms_kN: [4.90537631414866, 6.189931116899492, 7.718659486280783, 7.573350315272124, 5.374023220351752, 3.5426399224459946, 2.509266376733665, 2.0580338563590708, 0.9339977064589756,
        0.30064920919898674, 0.39333121736736365, 0.6128650365265688, 0.9991630131665364, 1.6022097990402293, 2.471587807337321, 3.570636980502049, 4.764262056035802, 5.87731603011248, 6.798668566018476,
        7.515032540736556, 8.034790789149016, 8.38679645945348, 8.61105954717824, 8.74709369245609, 8.826702346806538, 3.211015738829736, 3.437461371771734, 3.0486356543369872, 4.711841851446843, 4.84856341878188,
        3.1469009312630867, 2.444590338570118, 1.8614163314942687, 0.9478150616401745, 0.3006838769864247, 0.3933315102759703, 0.6128650365273948, 0.9991630131665363, 1.6022097990402293, 2.471587807337321,
        3.570636980502049, 4.764262056035802, 5.87731603011248, 6.798668566018476, 7.515032540736556, 8.034790789149016, 8.38679645945348, 8.61105954717824, 8.74709369245609, 8.826702346806538, 2.8004759157106998,
        2.783886175256469, 2.6568379423579644, 2.566302048742089, 1.4089114655277806, 0.8788789092861348, 1.2712619711312576, 1.1642169880494477, 0.6493200960758555, 0.2991884880781825, 0.3932861866304951,
        0.6128634859080068, 0.9991630740477562, 1.6022097990452457, 2.471587807337321, 3.570636980502049, 4.764262056035802, 5.87731603011248, 6.798668566018476, 7.515032540736556, 8.034790789149016, 8.38679645945348,
        8.61105954717824, 8.74709369245609, 8.826702346806538, 2.7474563156034315, 2.7215101572681513, 2.6372979600049504, 2.391731379146789, 2.2111385533744863, 1.16210645952152, 0.22482835933327977, 0.2452731506352964,
        0.26471222574853387, 0.27850273012211163, 0.3930496341225949, 0.6127998847749149, 0.9991541431919355, 1.6022096396050467, 2.471588125135468, 3.570636980513387, 4.764262056035802, 5.87731603011248,
        6.798668566018476, 7.515032540736556, 8.034790789149016, 8.38679645945348, 8.61105954717824, 8.74709369245609, 8.826702346806538, 3.0472935147333566, 3.0900748766528294, 3.0335376953747004, 2.9857175514271734,
        2.5471510770367742, 2.3483642736934405, 1.501512545502467, 0.22283168782953666, 0.2320612313893027, 0.27900799618761735, 0.39297510514615097, 0.612794746193624, 0.9991427021839091, 1.602215762295786,
        2.471592820819652, 3.5706370475154596, 4.764262114718134, 5.877316030128247, 6.798668566018475, 7.515032540736556, 8.034790789149016, 8.38679645945348, 8.61105954717824, 8.74709369245609, 8.826702346806538,
        3.705273479807677, 3.7056513438286407, 3.6744082590994385, 3.65369993564618, 3.543042544976429, 3.3501438594797643, 3.1780872493717096, 2.2792247909801393, 0.5329008889062848, 0.2851713059314631,
        0.39447879538822056, 0.6133937354058424, 0.9994548436837187, 1.6023653009973307, 2.471664846687536, 3.5706870823007235, 4.7642744569973114, 5.877317281600628, 6.798668561996684, 7.515032540750002,
        8.034790789149014, 8.38679645945348, 8.61105954717824, 8.74709369245609, 8.826702346806538, 4.274922104584934, 4.269012999706029, 4.253273329242485, 4.2360380811168925, 4.168790549715316, 3.9130301795371625,
        3.7418178835437867, 3.252875595531171, 2.5744417214570956, 1.6496791581758807, 0.6997713465649599, 0.6170719997274002, 1.0006377072212223, 1.6031082101265393, 2.472102160161856, 3.5709965760898434,
        4.764449541420517, 5.877386326437206, 6.798682316992285, 7.515033343701392, 8.034790976190122, 8.38679645946081, 8.611059547178241, 8.74709369245609, 8.826702346806538, 3.7647334015959784, 3.7452340391213075,
        3.6399586439999023, 3.7630952908849813, 3.8287114473496784, 3.7057677943739598, 3.626526005611607, 3.261022392542201, 2.7028075770790876, 1.8735695114647297, 1.5849408805409257, 1.0779463318017697,
        1.0078369021307516, 1.6061874567862546, 2.4738012023555105, 3.5721720987150425, 4.765220538965067, 5.877805824275557, 6.7988670012461, 7.51509026266364, 8.034800504832218, 8.38679711994001, 8.611059619281672,
        8.747093692458973, 8.826702346806538, 2.5726298168696977, 2.5685884404684667, 2.5621315088641845, 2.54972156682536, 2.5308878969678945, 2.4940433717436816, 2.4445464831325485, 2.313813959859147,
        1.4588697907828876, 1.266739087493545, 1.1910444238967623, 1.1079407795127814, 1.101888824628883, 1.6228090177890098, 2.480434877537817, 3.5763117050171815, 4.76833913312093, 5.8792783025251065,
        6.799610635702154, 7.515417878758807, 8.03491241161293, 8.386825669205713, 8.611064534001892, 8.747093895353318, 8.82670233976965, 0.8633171399967975, 0.8638569461086738, 0.8608609163502721, 0.8564619703505095,
        0.8555646038133441, 0.8402320437793955, 0.8333713878162563, 0.8348983975863433, 0.8197103916761284, 0.8043710280350025, 0.7984504369054182, 0.8832474662863887, 1.149818452906485, 1.6782699615805878,
        2.50958573295696, 3.5923423814543005, 4.776909064681165, 5.884133698523912, 6.802077616804987, 7.516533079941474, 8.03536416289969, 8.386982621359065, 8.611113341505765, 8.7471039468324, 8.826704100958095,
        1.1926289720079641, 1.1922776472909729, 1.1913953327108906, 1.1909825202391473, 1.1897898106716625, 1.1900128153065619, 1.1861862821478801, 1.1838952138004906, 1.1766503095542622, 1.1704898994990056,
        1.1826859003901342, 1.2476827869539406, 1.44727660039743, 1.8766915704065128, 2.6258517898129714, 3.6538598340952997, 4.809861233753514, 5.900642042900087, 6.810181363452876, 7.5201612884424645,
        8.03683534005805, 8.387530150036422, 8.611300848601516, 8.747162362464106, 8.826720513360197]
      total_cost: [42893.92904940182, 56965.858880137974, 88774.84533894797, 84315.01903686121, 28878.763076611693, 7327.062442694146, 4359.116634147514, 2106.6188388198493, 312.33854551108135, 41.71222727391083,
        38.154225875225684, 35.74902699596397, 32.42729077916323, 28.40026212977012, 24.634546351651245, 22.946206617141467, 26.024919168464837, 36.02860971307187, 52.91309117465256, 73.91236201433439,
        94.77940042291485, 112.11496081170152, 124.66185353010539, 132.88426133803097, 137.92649760493967, 21422.626862129833, 21392.23244976515, 25419.23919640869, 29720.14401598382, 22003.905932240104,
        7421.621940691064, 3777.5186452630733, 1837.4153030595699, 333.6404396124096, 41.71230143760778, 38.15424364249658, 35.74902699568218, 32.42729077916323, 28.40026212977012, 24.634546351651245, 22.946206617141467,
        26.024919168464837, 36.02860971307187, 52.91309117465256, 73.91236201433439, 94.77940042291485, 112.11496081170152, 124.66185353010539, 132.88426133803097, 137.92649760493967, 11230.46598056879,
        11023.312609176885, 10085.217731280924, 9566.233396051006, 7576.227124282324, 829.5939550126653, 1295.505559788298, 886.9773649180297, 229.7487882020633, 41.49722446264006, 38.14928169478291, 35.748829614325096,
        32.42728925231538, 28.40026212970915, 24.634546351651224, 22.946206617141467, 26.024919168464837, 36.02860971307187, 52.91309117465256, 73.91236201433439, 94.77940042291485, 112.11496081170152,
        124.66185353010539, 132.88426133803097, 137.92649760493967, 7579.831903000769, 7445.267129648677, 6970.17562747587, 6073.277340933857, 5098.090262808628, 3930.3477710527545, 51.32077145465442, 50.118098168174626,
        45.26190111547322, 39.7130582727495, 38.11616950160499, 35.741409043599255, 32.42643421967555, 28.40022500036599, 24.634548063789378, 22.946206617151507, 26.02491916846484, 36.02860971307187, 52.91309117465256,
        73.91236201433439, 94.77940042291485, 112.11496081170152, 124.66185353010539, 132.88426133803097, 137.92649760493967, 4842.751923297596, 4805.279268580436, 4717.816141926263, 4513.07164511131, 3916.773697138773,
        3370.385812416117, 2254.868362762855, 42.69368193549621, 40.748994338285925, 39.67612750204903, 38.09695031039955, 35.7295299477076, 32.42116424688871, 28.398939047236826, 24.634372085805026, 22.946194833929393,
        26.024923309231482, 36.02860971325475, 52.91309117465255, 73.91236201433439, 94.77940042291485, 112.11496081170152, 124.66185353010539, 132.88426133803097, 137.92649760493967, 2758.4358734483744,
        2715.5079700405745, 2672.0681335923177, 2605.560184462216, 2400.004782989833, 2119.556909466794, 1865.541645128201, 1250.6461782221982, 143.4461049712852, 39.87503611071715, 38.14639629103042, 35.743121878750095,
        32.422579286110356, 28.397714976013297, 24.63369341404207, 22.946230665756605, 26.024998525463598, 36.028614720047884, 52.91309309700767, 73.91236201474317, 94.77940042291482, 112.11496081170152,
        124.66185353010539, 132.88426133803097, 137.92649760493967, 1514.9721603443995, 1510.0376574934874, 1505.835543030499, 1489.7035482474855, 1455.7778003304431, 1314.0831689751458, 1173.6144437083256,
        855.641044569335, 588.5063780956252, 162.51569532338533, 41.30471274499633, 35.820377488940736, 32.44756765060787, 28.406848710166994, 24.636879077389917, 22.947723077406312, 26.026493958698737,
        36.0296680994017, 52.91344117227651, 73.91241059855356, 94.77942202595611, 112.11496081206549, 124.66185353010542, 132.88426133803097, 137.92649760493967, 587.3286543137989, 579.0083802865282, 555.0319259675279,
        587.1053510768331, 605.2269410082336, 559.4478349429452, 529.1173306418934, 383.1400440053107, 271.184011047926, 129.69921596263555, 83.71154354315593, 41.12763215518035, 32.53398163513906, 28.43782960027098,
        24.65087403965908, 22.956447082572808, 26.033926720410893, 36.03617441680904, 52.91775683782492, 73.91423628304298, 94.77977592524935, 112.1149910398203, 124.66185774822837, 132.8842613382035, 137.92649760493967,
        122.56798438399102, 122.16217973593294, 121.55580152750534, 120.585807645719, 118.93604183858073, 114.61557931188358, 107.04346835922367, 94.87186066562204, 63.03929451002049, 54.78601727542786,
        47.50976351148774, 39.40285893496809, 32.99502679786541, 28.525831670200667, 24.695329704969215, 22.98624886216312, 26.060890363122223, 36.05933601797606, 52.93509432541859, 73.924353116743, 94.78412835796789,
        112.11626147850244, 124.662036734805, 132.88426095429026, 137.92649832909015, 55.57700924420139, 55.46432306730563, 55.22123179247939, 54.775061180006304, 54.40594215336482, 53.78388638334425, 52.18907089577872,
        48.39450900480686, 45.21638869976159, 42.676749743559604, 40.06678042227954, 36.90859917878646, 33.0333332411799, 28.7292622984429, 24.827542057524386, 23.08497097457267, 26.147617200547433, 36.135687297921415,
        52.992440971937086, 73.95932371826028, 94.80151394451678, 112.12327667099936, 124.6644112398852, 132.88481372963219, 137.9265945990743, 53.11370964434454, 53.05213094993982, 52.96364897902934, 52.80317676395213,
        52.58824834248372, 52.2482053191726, 51.60274106012001, 50.05345512570279, 47.047643463868134, 43.612476991034185, 40.532075930487665, 37.122584038445524, 33.28478759600099, 29.092372984078008,
        25.20350996586687, 23.428391511519674, 26.457532509907036, 36.39496611905316, 53.18106415663898, 74.07266059700483, 94.8582844918805, 112.14770299093855, 124.67362360265537, 132.88786031767376,
        137.92758333419428]
      velocity_term: [42874.771874215636, 56935.79060461283, 88725.66214726155, 84266.45599194246, 28852.596971525898, 7322.446267358879, 4357.498998235905, 2105.4157571691712, 311.9936773518063, 41.62573100012815,
        38.0455839444484, 35.51600516970507, 31.785927259522424, 26.66542019188423, 20.403405717580995, 13.707793774326138, 7.885343160303945, 3.896896731258355, 1.721682604849724, 0.7280648183759619, 0.3179088921404694,
        0.16128134678769263, 0.10545416404895909, 0.0867754411689519, 0.08096106620098288, 21412.61988848969, 21381.60637179615, 25405.221185167877, 29701.03130401209, 21981.90495393825, 7418.060154558981,
        3775.955312521141, 1836.3677020974703, 333.27361014747544, 41.62581161625082, 38.04560097190905, 35.51600516942321, 31.785927259522428, 26.66542019188423, 20.403405717580995, 13.707793774326138,
        7.885343160303945, 3.896896731258355, 1.721682604849724, 0.7280648183759619, 0.3179088921404694, 0.16128134678769263, 0.10545416404895909, 0.0867754411689519, 0.08096106620098288, 11220.875067078692,
        11013.856472114663, 10076.105122742354, 9557.809556349739, 7570.559639266908, 828.206195291307, 1294.9974987403068, 886.5514657173978, 229.55440390297946, 41.41149223297103, 38.0406828707138, 35.51580920888057,
        31.785925737402575, 26.665420191811048, 20.403405717580995, 13.707793774326138, 7.885343160303945, 3.896896731258355, 1.721682604849724, 0.7280648183759619, 0.3179088921404694, 0.16128134678769263,
        0.10545416404895909, 0.0867754411689519, 0.08096106620098288, 7569.64891243121, 7435.009836295538, 6960.196525548008, 6064.664376407899, 5090.618989470427, 3926.3490800374325, 51.23891726922754,
        50.04138757867904, 45.18390823658225, 39.63313359901439, 38.00782343139175, 35.50845600554224, 31.78507617700015, 26.665382322945774, 20.403406847434606, 13.707793774270828, 7.885343160303946, 3.896896731258355,
        1.721682604849724, 0.7280648183759619, 0.3179088921404694, 0.16128134678769263, 0.10545416404895909, 0.0867754411689519, 0.08096106620098288, 4829.690765508844, 4791.873243828047, 4704.650444757166,
        4500.23078008048, 3905.8111860024874, 3360.64290955365, 2248.9717153364168, 42.61556370880403, 40.67390472505057, 39.59625063411939, 37.9887230666035, 35.496642336715134, 31.77978617982372, 26.6640310839646,
        20.403192171004566, 13.707775651317753, 7.885346302113162, 3.8968967312192846, 1.721682604849724, 0.7280648183759619, 0.3179088921404694, 0.16128134678769263, 0.10545416404895909, 0.0867754411689519,
        0.08096106620098288, 2742.60731420082, 2699.5644118144037, 2656.2734835914853, 2589.8023433907356, 2384.6145068075107, 2104.863315861546, 1851.76949440138, 1242.3774522960061, 142.76139398109996,
        39.79343390759946, 38.03763222772271, 35.50989608382421, 31.78082204061043, 26.66235154241935, 20.40205257138467, 13.707432436716205, 7.885259185232917, 3.8968788915268084, 1.721683712801385, 0.7280648183630003,
        0.3179088921404693, 0.16128134678769263, 0.10545416404895909, 0.0867754411689519, 0.08096106620098288, 1496.8772522789448, 1491.9274229851312, 1487.8715800919301, 1471.8047332753292, 1438.4947241431782,
        1298.3332900146934, 1159.1101091348385, 844.7732669091231, 581.2359562981209, 159.95224570370053, 40.85001781593784, 35.584919892436865, 31.804210133014138, 26.669782634000804, 20.40328943716351,
        13.706798126433165, 7.884819192930613, 3.8967340083828996, 1.7216619298535343, 0.7280639158781084, 0.31791315478983295, 0.1612813467852441, 0.1054541640489592, 0.0867754411689519, 0.08096106620098288,
        576.242451062246, 568.0608961306498, 544.3946217395305, 575.9738920353111, 593.8161307150509, 548.7784246369903, 518.9423776815285, 374.8447832947285, 265.02731231022693, 126.56979187359745, 81.52429441788713,
        40.246208092537195, 31.881877438449656, 26.6940677229091, 20.410480365026135, 13.708093405710502, 7.8845571484563814, 3.896456945526455, 1.7215312718772784, 0.7280393911317296, 0.31790127792615736,
        0.1612862330884237, 0.10545214269670025, 0.08677544116856792, 0.08096106620098287, 118.7171353370589, 118.32168488646784, 117.73114951642435, 116.7918830973864, 115.1924290903114, 110.95828881555394,
        103.52260643949002, 91.68107508222015, 61.12541717316409, 53.23559452579137, 46.31766458849668, 38.599028149090785, 32.24015555890885, 26.74930446041042, 20.429259646223258, 13.71246031836053, 7.88535129656143,
        3.896353075637601, 1.721405506185492, 0.7279459886076681, 0.31785576167942825, 0.16127354699063728, 0.10544272870577241, 0.08678107550501683, 0.08096157649944846, 55.038371871283054, 54.92600557652661,
        54.68616219345737, 54.245123556544904, 53.88028741864361, 53.27006750680438, 51.68586253917588, 47.90127626882448, 44.74326569080058, 42.22687932443143, 39.63693785676057, 36.41138145337032, 32.17379564594959,
        26.817541168606628, 20.45347229436315, 13.716567090479657, 7.885339227315454, 3.8961858292000278, 1.7213523089352043, 0.7279625679458066, 0.3178701452310216, 0.16122289738014822, 0.10544849307174411,
        0.08677135871272522, 0.08096307767942174, 52.19123018765215, 52.13004526136377, 52.04302256655806, 51.88417700864989, 51.67134263528642, 51.33409006571931, 50.693905983605724, 49.15061263960043,
        46.15272830110664, 42.72150412576326, 39.61432158242866, 36.096484589968526, 31.885466174696383, 26.66960496285338, 20.382002913940553, 13.682744391152518, 7.874085483064416, 3.8932404337775735,
        1.7209837242766777, 0.7279730175827979, 0.31795696120086947, 0.16129790398179986, 0.10543461280568517, 0.0867748400314351, 0.08096676353409255]
      force_term: [19.07109570450677, 30.028413797714872, 49.1712359248994, 48.563044918753064, 26.16610508581941, 4.614090612118871, 1.6153565534782504, 1.198350906894279, 0.3373059178554262, 0.07873307065150378,
        0.10092788719926986, 0.225398478616062, 0.6338959446160297, 1.72762678325828, 4.2262528995648525, 9.235920817296991, 18.13734704953036, 32.13171298181349, 51.191408569802874, 73.18429719595838,
        94.46149153077434, 111.95367946491379, 124.55639936605635, 132.797485896862, 137.84553653873874, 9.851554675161248, 10.536438288196928, 13.943973083741477, 19.07926444211067, 21.99866348702935,
        3.559677495100319, 1.5611289337526728, 1.0428953555150775, 0.35927109435425075, 0.07872661822577773, 0.10092862700951001, 0.22539847861619436, 0.6338959446160297, 1.72762678325828, 4.2262528995648525,
        9.235920817296991, 18.13734704953036, 32.13171298181349, 51.191408569802874, 73.18429719595838, 94.46149153077434, 111.95367946491379, 124.55639936605635, 132.797485896862, 137.84553653873874, 9.328297201843847,
        9.238474724706865, 8.963100545758364, 8.328482916279777, 5.615304016131104, 1.3801105335521795, 0.5008489288887585, 0.4185457535953666, 0.18669375662006707, 0.07796902653790037, 0.10088478049109684,
        0.22539705780172448, 0.6338959398880634, 1.7276267832704515, 4.226252899564853, 9.235920817296991, 18.13734704953036, 32.13171298181349, 51.191408569802874, 73.18429719595838, 94.46149153077434,
        111.95367946491379, 124.55639936605635, 132.797485896862, 137.84553653873874, 9.880082899353205, 9.96936958135914, 9.715687864823089, 8.392934374472715, 7.329409476393097, 3.927545254017923, 0.07402544192401236,
        0.06889684354542609, 0.07019946402343778, 0.07215973929433125, 0.10063202663522568, 0.22532969041416281, 0.6338904676506539, 1.7276275227925977, 4.226253481849427, 9.235920817362354, 18.13734704953036,
        32.13171298181349, 51.191408569802874, 73.18429719595838, 94.46149153077434, 111.95367946491379, 124.55639936605635, 132.797485896862, 137.84553653873874, 12.77050639002346, 13.125670609189891,
        12.894945072348058, 12.598531476380941, 10.755564602923815, 9.591121864341243, 5.8382981864140575, 0.07030813446146326, 0.06729619836788152, 0.07211193348882952, 0.10051320021801471, 0.22526426334963573,
        0.633910492040235, 1.7276928086446228, 4.226292180295082, 9.235927157093275, 18.13734804848777, 32.13171298203546, 51.19140856980287, 73.18429719595838, 94.46149153077434, 111.95367946491379, 124.55639936605635,
        132.797485896862, 137.84553653873874, 15.649655994075566, 15.770002226936114, 15.623982017346975, 15.596903661008811, 15.248502562131318, 14.574201520246008, 13.696293948685701, 8.245426925703454,
        0.6768603335116599, 0.07383726867689919, 0.10105001972972723, 0.22560244728306272, 0.6342896704751819, 1.7281482789662874, 4.226753108152029, 9.236306203522053, 18.137510381600155, 32.131735828521094,
        51.19140938420625, 73.18429719638019, 94.46149153077434, 111.95367946491379, 124.55639936605635, 132.797485896862, 137.84553653873874, 18.032518803547763, 18.048813212218796, 17.90558015432388,
        17.842869648169064, 17.23007541891397, 15.706441540721615, 14.471542677650815, 10.8511310206832, 7.260217633341143, 2.557981838479173, 0.4470482043578562, 0.22783424886109654, 0.635889942568954,
        1.7298509215385627, 4.228701905721014, 9.238432925454829, 18.1394458071376, 32.13293409101882, 51.19177924242296, 73.18434668267551, 94.46150887116613, 111.95367946528025, 124.55639936605641, 132.797485896862,
        137.84553653873874, 11.072241333112082, 10.933814000834204, 10.623772796859189, 11.118336508248499, 11.398193204071951, 10.659742565303006, 10.165575753843015, 8.289770672170437, 6.1512148851924735,
        3.1239614200558083, 2.1818346818124823, 0.8760652077539546, 0.644636621664647, 1.7365467227342655, 4.235505940127587, 9.24586165134399, 18.147140613323987, 32.139717471282566, 51.196225565947614,
        73.1861968919112, 94.46187464732324, 111.95370480673176, 124.5564056055316, 132.797485897035, 137.84553653873877, 3.842967075066123, 3.832612877599108, 3.816768271251012, 3.78603940373814, 3.735730200509888,
        3.6494824608513556, 3.5131899878967685, 3.1831650264489313, 1.9062261443807051, 1.5428025350830992, 1.1844573390548387, 0.7962552971474152, 0.7473990112755052, 1.7693176987585366, 4.261182324240591,
        9.271296518284254, 18.17331169663918, 32.162982942338445, 51.21368881923305, 73.19640712813539, 94.46627259628845, 111.95498793151168, 124.55659400609922, 132.7974798787853, 137.84553675259062,
        0.5301284857752715, 0.5298169378041961, 0.5265856787830725, 0.5214943893421717, 0.5172331371071476, 0.5054229364830604, 0.4949006373657808, 0.48513976077415155, 0.4651791375522012, 0.4420270540257153,
        0.42209529961954845, 0.4895894442379024, 0.8520785598850493, 1.9045155823528102, 4.369185888744186, 9.365913844252374, 18.260050603310393, 32.2395014687214, 51.27108866300191, 73.23136115031441,
        94.48364379928582, 111.96205377361925, 124.55896274681336, 132.79804237091938, 137.8456315213947, 0.9141087107039734, 0.9137189330361243, 0.9122636251248593, 0.910648535493818, 0.9085663356788671,
        0.9057913348085228, 0.9005396920562857, 0.8946247035990236, 0.886840977651323, 0.8830676374115989, 0.9099912780877567, 1.0184934654374846, 1.3918958920100086, 2.4155891371758367, 4.8166408609316775,
        9.743163018618343, 18.581224409488417, 32.50172568527558, 51.46008043236229, 73.34468757942207, 94.54032753067965, 111.98640508695674, 124.56818898984959, 132.80108547764226, 137.84661657066013]
    fast:
      episodes: 32
      velocity_rmse_mm_s: [520.5986179474708, 420.3215506412582, 376.3655221823155, 363.2404885017498, 273.3203842271408, 184.25754252440848, 156.84060032017973, 79.25848503339509, 19.546012746691257, 10.869064441589016,
        10.44437890645761, 10.088478650926119, 9.521671587236131, 8.665636132855484, 7.48655407234752, 6.0541310417526555, 4.560829583529615, 3.2355552298568018, 2.2219509645130957, 1.5445335877091761,
        1.1503405077146247, 0.9543548792929368, 0.8719915360188292, 0.8422821961897407, 0.8328121866643625, 420.1297826094192, 426.964537168985, 298.3164498233607, 227.28032754466724, 168.75356395801, 150.09604542460517,
        128.33323155604256, 75.86491050766416, 19.693066670558107, 10.859944462629919, 10.444376624004704, 10.08847865090036, 9.521671587236133, 8.665636132855484, 7.48655407234752, 6.0541310417526555,
        4.560829583529615, 3.2355552298568018, 2.2219509645130957, 1.5445335877091761, 1.1503405077146247, 0.9543548792929368, 0.8719915360188292, 0.8422821961897407, 0.8328121866643625, 220.37398116251566,
        205.5346737022974, 189.96196998566072, 157.57254650514955, 52.38650177836892, 23.992060063769838, 36.16231602485014, 37.524662552281384, 21.013025281222266, 10.813210469119847, 10.444305329944605,
        10.088478692138503, 9.521668036983078, 8.665636132846883, 7.48655407234752, 6.0541310417526555, 4.560829583529615, 3.2355552298568018, 2.2219509645130957, 1.5445335877091761, 1.1503405077146247,
        0.9543548792929368, 0.8719915360188292, 0.8422821961897407, 0.8328121866643625, 164.19088951671716, 162.27752222294413, 145.64248850878474, 134.84676425558806, 98.20453604307056, 36.65438179590543,
        12.255135440093905, 11.780350272420918, 11.138138549778988, 10.669299370027407, 10.443429756897826, 10.088560904001517, 9.521690446615072, 8.66564345600799, 7.4865551116868625, 6.054131041733078,
        4.560829583529616, 3.2355552298568018, 2.2219509645130957, 1.5445335877091761, 1.1503405077146247, 0.9543548792929368, 0.8719915360188292, 0.8422821961897407, 0.8328121866643625, 135.92085208288518,
        135.79551018485802, 129.01914077527005, 121.30439998288318, 113.27424275806696, 73.26011549680896, 42.709956469690525, 11.039737846523035, 10.811787857071952, 10.66160030334795, 10.443621172746578,
        10.08948690126739, 9.52219153545975, 8.665791282354736, 7.486578039911202, 6.054133600910509, 4.560829379615349, 3.2355552298325105, 2.2219509645130953, 1.5445335877091761, 1.1503405077146247, 0.9543548792929368,
        0.8719915360188292, 0.8422821961897407, 0.8328121866643625, 115.3598769985454, 114.16920805813518, 113.51024284973118, 105.18688491992457, 106.04264176987799, 104.05101578083699, 73.47546206372161,
        46.29785948705501, 14.16649114846107, 10.730856563377827, 10.462163268647414, 10.097033961089021, 9.525236676265834, 8.66685489486574, 7.486874514109389, 6.054198982187942, 4.560843490124209, 3.2355594097268483,
        2.221950377742, 1.5445335876955304, 1.1503405077146247, 0.9543548792929368, 0.8719915360188292, 0.8422821961897407, 0.8328121866643625, 96.08796709803364, 95.96460597041587, 95.7447037811764, 95.16105700219556,
        92.30259640999638, 90.64030039809967, 74.4385278095148, 63.39139530940791, 43.58714036455112, 29.16663416557831, 11.079560813263967, 10.134297902341869, 9.537632187384471, 8.671530875255701, 7.488450319909212,
        6.054639710845018, 4.5609214715394435, 3.235546335412605, 2.2219551587785498, 1.544529862718571, 1.1503408401410602, 0.9543548792892544, 0.8719915360188294, 0.8422821961897407, 0.8328121866643625,
        59.72301264634196, 59.57833614723421, 59.363621218483296, 58.96351173039692, 56.18961407431163, 51.889131573750035, 49.34766902623851, 46.48665063753036, 36.24228208290849, 29.063799957728964, 19.440961126181435,
        10.714003385789681, 9.58812155861165, 8.687193002276187, 7.493970906089397, 6.056464943735047, 4.561483373240984, 3.235745893172437, 2.222004583649618, 1.5445350711447943, 1.1503272645465155, 0.9543587758347927,
        0.8719908987998669, 0.8422821961892211, 0.8328121866643625, 22.11250230800591, 22.066066345080113, 22.003087178107222, 21.897239650962472, 21.763482554578697, 21.35690820868625, 20.221517835804665,
        19.406194248092653, 18.066724430775597, 16.033086286664588, 13.298615811551885, 10.887879197343919, 9.723187865269756, 8.733009854002642, 7.51042803081666, 6.062199548732788, 4.563442029707842,
        3.2365277141107285, 2.222332092918741, 1.5446696132917899, 1.1504264333506187, 0.9543628986070247, 0.8720051797919022, 0.8422872116621504, 0.8328121862554188, 12.8804578768881, 12.85441955372089,
        12.808205413741694, 12.722408834460731, 12.595969785314548, 12.45145531090564, 12.268613628372785, 12.0342677597739, 11.778972631365207, 11.493916094767531, 11.058954201147571, 10.45766302220531,
        9.7230739936064, 8.767926197977744, 7.533993299165829, 6.074245665677822, 4.568857645101799, 3.238933349992766, 2.2235961763260788, 1.5453532714167395, 1.1507730829229295, 0.9544921836793345, 0.8720037349182308,
        0.842314345085074, 0.8328107264725948, 12.439387386944862, 12.429184427627037, 12.410923188766153, 12.378730092990825, 12.32251043799489, 12.21830192885911, 12.023773546068496, 11.73018787606272,
        11.365500580386486, 11.03924023886766, 10.676781568316148, 10.217496956405197, 9.580960910093628, 8.68363004132133, 7.490322233097742, 6.0590734549553105, 4.568518058984905, 3.243154451277768, 2.227424403903908,
        1.5476719718282912, 1.1518873840240902, 0.9550095573320226, 0.8722073455075277, 0.8424086899313442, 0.832810710055854]
      force_violation_rms_kN: [6.921398821703209, 6.098262374818221, 5.702440113121681, 5.502928140108702, 4.2868629538047305, 3.1146170650693925, 2.802922961483281, 1.6514379659893945, 0.5118054185804654,
        0.27284534344796674, 0.3826619739240342, 0.6035433738152968, 0.9752453597013555, 1.5479833549927537, 2.347756395041677, 3.334014503690224, 4.3878492234983275, 5.365325765439438, 6.166256912848283,
        6.757575749364744, 7.158422150366766, 7.412908264811169, 7.567169598752308, 7.657889058797662, 7.710255144654181, 5.154174296791715, 5.380046990893703, 3.917711989577146, 3.4064411012778777, 2.720992785156722,
        2.3921584197605106, 2.1869178609963535, 1.5631847703898851, 0.5138666452491472, 0.2723023234092638, 0.38266195360947775, 0.60354337381941, 0.9752453597013553, 1.5479833549927537, 2.347756395041677,
        3.334014503690224, 4.3878492234983275, 5.365325765439438, 6.166256912848283, 6.757575749364744, 7.158422150366766, 7.412908264811169, 7.567169598752308, 7.657889058797662, 7.710255144654181, 3.6939661205681498,
        3.411895750921425, 3.0216465655635405, 2.2467800426923024, 0.6529275588280546, 0.44347073726947805, 0.6550962664938604, 0.6989059391236836, 0.5274658842397757, 0.26958764199692564, 0.3826709794341986,
        0.6035449033143726, 0.9752453218523572, 1.54798335500151, 2.347756395041677, 3.334014503690224, 4.3878492234983275, 5.365325765439438, 6.166256912848283, 6.757575749364744, 7.158422150366766, 7.412908264811169,
        7.567169598752308, 7.657889058797662, 7.710255144654181, 3.5163678926820054, 3.446840706898093, 3.0885410277467873, 2.8438495246393733, 2.045880371363911, 0.6214676658821874, 0.1648960991850531,
        0.1886891062526644, 0.2142790931041692, 0.26098146638945785, 0.3827930006371613, 0.6035949342784973, 0.9752590479397353, 1.5479846150288492, 2.3477564103089508, 3.334014503707179, 4.3878492234983275,
        5.365325765439438, 6.166256912848283, 6.757575749364744, 7.158422150366766, 7.412908264811169, 7.567169598752308, 7.657889058797662, 7.710255144654181, 4.61340652469773, 4.568035921535661, 4.223733272438876,
        3.9545767930748865, 3.589581407196387, 2.205453759565462, 1.1987860347330728, 0.16709150059531513, 0.19704892947795394, 0.261851187948396, 0.3833690308134583, 0.6038983446417592, 0.975428259801114,
        1.5480635953281985, 2.34777682334095, 3.3340160909307204, 4.387849381536979, 5.365325765460004, 6.166256912848282, 6.757575749364744, 7.158422150366766, 7.412908264811169, 7.567169598752308, 7.657889058797662,
        7.710255144654181, 5.983056948297893, 5.9247703574255945, 5.863706415160004, 5.350392453958518, 5.342538577177186, 5.164609468761175, 3.5725791106861586, 2.176948057296001, 0.4341866541380734, 0.2691816188750514,
        0.3864244740713885, 0.6051882343464929, 0.9761414600860345, 1.5485105389981817, 2.3480211998434797, 3.334112581390466, 4.387869610945943, 5.3653275964897125, 6.166257007977314, 6.757575749378408,
        7.158422150366767, 7.412908264811169, 7.567169598752308, 7.657889058797662, 7.710255144654181, 6.927940054003969, 6.913202025770118, 6.883738732034965, 6.8198854170232535, 6.498813709260161, 6.363905449114045,
        5.182182886099806, 4.463383931200852, 3.1073996562264248, 2.0818783632439133, 0.51487335405141, 0.6128034602949649, 0.9790333410387781, 1.550151212882604, 2.34900769523266, 3.33466763466673, 4.388128054906883,
        5.3654102531485055, 6.166270271011083, 6.757576956422786, 7.158422056248432, 7.4129082648171325, 7.567169598752306, 7.657889058797662, 7.710255144654181, 6.242148248249696, 6.2168979522263825, 6.198831784257988,
        6.165483132558545, 5.898571278698484, 5.434603748047472, 5.1755993483172515, 4.900968426560628, 3.8809752891466873, 3.035100114578497, 1.9055219738587332, 0.7851210993047696, 0.9945586102534472,
        1.5564810857073696, 2.3524429726966516, 3.336600542278607, 4.389144052921293, 5.365878692729301, 6.166446317060057, 6.757621267296428, 7.158428928567891, 7.412908466708925, 7.567169688396295, 7.6578890587997845,
        7.71025514465418, 3.1971167556718663, 3.1924564570500396, 3.1839341013601645, 3.1704173008173435, 3.145117794275737, 3.09506380314682, 2.772022892003093, 2.654078395549389, 2.2322369462636016, 1.7928831365149522,
        1.3114993101352281, 0.9247492369463725, 1.0721625136550643, 1.5844336058062847, 2.365220841755942, 3.343243383016333, 4.392552152688821, 5.367500930012482, 6.167145563517975, 6.757888060952849,
        7.158508730575888, 7.41292819607018, 7.567172423235071, 7.6578887237195685, 7.710255147588006, 0.9635196299854418, 0.9618021768236492, 0.958864693883641, 0.9538727911524023, 0.9472841754931137,
        0.9376064303433692, 0.927970877646809, 0.918618209536315, 0.9082506450572237, 0.9027716065153513, 0.9201659963635094, 1.0033553565645883, 1.2288999872552555, 1.685126475896025, 2.41474281442561,
        3.367273023966433, 4.404237767833708, 5.372898074775625, 6.169456070950926, 6.7587997661027375, 7.1588408591504935, 7.413035972415093, 7.5672029394222715, 7.657896103450995, 7.71025557809665, 1.4458297060431926,
        1.4449270063993644, 1.443395612313162, 1.4407975155682395, 1.4362303275687922, 1.4283239043714722, 1.4147605795874492, 1.3918758223535332, 1.3784601351962769, 1.3813675203278484, 1.397849313671925,
        1.455231562697848, 1.6142934715085837, 1.966285539718497, 2.5846324076620717, 3.4551144578065904, 4.445908771659197, 5.391467742271823, 6.177182409024743, 6.761793039643835, 7.159930638396281, 7.413411558726244,
        7.567324240559714, 7.657933089915662, 7.710266226480843]
      total_cost: [12001.276087621069, 10687.123689756198, 9567.39763825831, 8647.292636024793, 6447.167935118648, 4821.994673818214, 3775.3863383032276, 1166.1117376381742, 96.92073163422805, 9.536152704284369,
        8.397059160503723, 8.015307960112901, 7.602394860672535, 7.469821429424381, 8.348063997053487, 11.341304067248048, 17.332388115598505, 26.11086595542344, 36.184167653295255, 45.62211790080054, 53.12765360797413,
        58.40230468273635, 61.804167303006146, 63.87958768360893, 65.10329093663807, 7114.302551125355, 8234.095822109783, 5906.012651041635, 5255.662337368047, 4574.950354596352, 4225.116725635472, 3070.459389263713,
        1144.1118732184689, 100.11517661961068, 9.492824484984268, 8.397058400351638, 8.01530796011025, 7.602394860672539, 7.469821429424381, 8.348063997053487, 11.341304067248048, 17.332388115598505, 26.11086595542344,
        36.184167653295255, 45.62211790080054, 53.12765360797413, 58.40230468273635, 61.804167303006146, 63.87958768360893, 65.10329093663807, 1927.7528607991198, 1800.7007106761735, 1742.8642018819744,
        1587.5811392008306, 492.3178139403966, 128.22052538549485, 581.4443635363726, 581.3033981620035, 137.02897832989134, 9.279508140385188, 8.39705410188873, 8.015312401704408, 7.602394386838002, 7.469821429437444,
        8.348063997053485, 11.341304067248048, 17.332388115598505, 26.11086595542344, 36.184167653295255, 45.62211790080054, 53.12765360797413, 58.40230468273635, 61.804167303006146, 63.87958768360893,
        65.10329093663807, 1067.6506954423173, 1039.3393474872612, 897.7381413990377, 802.6767542459127, 561.1493879438996, 142.86475102852873, 11.028412758459151, 10.67998222667539, 9.94266815516481, 8.676546332817136,
        8.39701682460972, 8.01551974524978, 7.602446915254468, 7.469829153844971, 8.348063833499022, 11.341304067319399, 17.332388115598505, 26.11086595542344, 36.184167653295255, 45.62211790080054, 53.12765360797413,
        58.40230468273635, 61.804167303006146, 63.87958768360893, 65.10329093663807, 763.6114829822471, 762.4366562786095, 717.8198173494557, 635.4146169681172, 548.8612694297125, 324.7599936487137, 138.90956913733018,
        9.135297439294687, 8.869059422000362, 8.674964005988393, 8.39891726596785, 8.01699435050728, 7.6032022841690665, 7.470128098843236, 8.348149349272989, 11.341315178758334, 17.332387689491128, 26.11086595562833,
        36.18416765329524, 45.62211790080054, 53.12765360797413, 58.40230468273635, 61.804167303006146, 63.87958768360893, 65.10329093663807, 553.562477709117, 542.8877912885712, 537.0971411530928, 500.25148504075395,
        492.76944277968124, 473.1065097809266, 313.1837267979034, 151.93643492232533, 14.876153842892062, 8.747675628548045, 8.417361600753388, 8.024642645782906, 7.606739293259471, 7.4719331483030125,
        8.349180020725804, 11.34184372712791, 17.33254512747568, 26.11087856072486, 36.18416849717608, 45.62211790102726, 53.12765360797412, 58.40230468273635, 61.804167303006146, 63.87958768360893, 65.10329093663807,
        396.5031507171785, 395.6228786527008, 393.85350160275647, 389.8378214926834, 378.8626337612426, 364.21314748762995, 282.18520266112426, 229.94833377610271, 130.24780323335716, 63.57588222280373,
        9.604173869773103, 8.065630463494955, 7.6209260379488235, 7.478843707764077, 8.353440325394724, 11.344864087046167, 17.33448040788072, 26.111708137516786, 36.1843566105002, 45.62213734605628, 53.12764847044367,
        58.402304682860425, 61.804167303006146, 63.87958768360893, 65.10329093663807, 189.8926840654486, 189.29639955620013, 188.03859164485243, 185.75284457235955, 177.08162617572862, 157.41252619399322,
        148.1246476206469, 133.34042900778462, 95.13649655926585, 63.78378654294342, 31.875441552842787, 9.20370563063658, 7.688249191036018, 7.504909858170739, 8.368462540839039, 11.355564242924034, 17.342177882230327,
        26.116479483381582, 36.18660580991824, 45.62278648590874, 53.127769790391305, 58.402317468213894, 61.804169362984624, 63.87958768365692, 65.10329093663806, 39.412388060346885, 39.312029734791494,
        39.17245510116096, 38.93116098786338, 38.55190981870004, 37.48466725476527, 33.79982316574113, 31.93217710975869, 27.90329454928355, 22.400541058992694, 15.155158063424711, 9.865912792822094, 7.943311824575325,
        7.608019450800254, 8.423981063358358, 11.392652993805347, 17.368154105464015, 26.133072238276032, 36.19563912083377, 45.62689126205604, 53.12914925335246, 58.402648869124754, 61.80420862153757,
        63.87956657405738, 65.10329100412832, 12.114940367547467, 12.05311210337656, 11.94485068859709, 11.749518191321512, 11.515164833547775, 11.304019243545591, 11.090625335280974, 10.83960688998064,
        10.558014296993026, 10.204163540138014, 9.645296662611958, 8.888745702004295, 8.197157299791579, 7.874071271631633, 8.616341914844911, 11.526269152105597, 17.4582472034542, 26.18866041031993, 36.22562752363218,
        45.640869078618884, 53.13485509156813, 58.404649340195725, 61.80480273739346, 63.87971613188407, 65.10330853016022, 13.259649181889444, 13.237082811378045, 13.196114195002705, 13.124121479450634,
        12.999649250717047, 12.754358345219742, 12.25573459636981, 11.56233961884377, 10.888253497094409, 10.357783585432509, 9.843209006687946, 9.29671487357292, 8.761572268158167, 8.49108292776797, 9.18929006617781,
        11.98606090588372, 17.778245362775152, 26.38212451373067, 36.32698237002071, 45.68706036467398, 53.15353672352242, 58.4115748095827, 61.8071205021625, 63.8803717684031, 65.10354391193594]
      velocity_term: [11972.71541737572, 10659.086903499883, 9543.369637135522, 8623.986217377862, 6434.64593105159, 4819.323827861501, 3773.1230121771655, 1165.0199268802703, 96.7465408054318, 9.465603165205685,
        8.263173801172513, 7.71221214041026, 6.857441554290317, 5.641468820777698, 4.137428422734548, 2.6127614080816497, 1.4040415254056435, 0.6575198164030431, 0.2829662866706484, 0.12172821333986454,
        0.05961484649028005, 0.03760965297873517, 0.030319748957386383, 0.02805095705684029, 0.027405036426792272, 7097.205413842609, 8215.135979202876, 5885.210133147533, 5239.811763318639, 4572.738789983322,
        4223.06523165546, 3068.794231751774, 1143.1090471681812, 99.93912370075597, 9.42232324405617, 8.263173062793145, 7.712212140404445, 6.857441554290317, 5.641468820777698, 4.137428422734548, 2.6127614080816497,
        1.4040415254056435, 0.6575198164030431, 0.2829662866706484, 0.12172821333986454, 0.05961484649028005, 0.03760965297873517, 0.030319748957386383, 0.02805095705684029, 0.027405036426792272, 1917.1149289243567,
        1790.981073643348, 1734.1559806457044, 1579.8486644511233, 490.08445453195213, 128.06763654337158, 581.0833617768526, 580.9195308383411, 136.83920629383994, 9.209232561815849, 8.263165563854333,
        7.712215880069227, 6.857441136650342, 5.6414688207718635, 4.137428422734548, 2.6127614080816497, 1.4040415254056435, 0.6575198164030431, 0.2829662866706484, 0.12172821333986454, 0.05961484649028005,
        0.03760965297873517, 0.030319748957386383, 0.02805095705684029, 0.027405036426792272, 1058.3054545353739, 1030.185852987397, 889.7805300920654, 795.8186966867304, 556.1155083459242, 141.4263854872175,
        10.997617246567067, 10.644596731673332, 9.897395894051376, 8.606832261807806, 8.263086318529826, 7.712387600952519, 6.857476179460056, 5.64147352675261, 4.1374282624259475, 2.612761408065512, 1.4040415254056444,
        0.6575198164030431, 0.2829662866706484, 0.12172821333986454, 0.05961484649028005, 0.03760965297873517, 0.030319748957386383, 0.02805095705684029, 0.027405036426792272, 749.6036528115235, 748.5715944908044,
        704.5913454874806, 624.3050316631421, 539.0872093939142, 318.7937479443084, 135.37013614368212, 9.101781683014872, 8.82463023141942, 8.605080495011979, 8.264793472353876, 7.713648207154982, 6.858021955795042,
        5.641613701769492, 4.137445785386158, 2.612763560835597, 1.4040406583387197, 0.6575198163925782, 0.2829662866706483, 0.12172821333986454, 0.05961484649028005, 0.03760965297873517, 0.030319748957386383,
        0.02805095705684029, 0.027405036426792272, 533.8524303638862, 523.8824137256794, 518.3027590508151, 482.60329992432855, 475.33990031296673, 456.36255664938847, 301.40806951754803, 144.49687939267673,
        14.493599583699194, 8.675991350588058, 8.282176418656501, 7.720405366362112, 6.860673507031578, 5.642506753066664, 4.1376692897680085, 2.6127986868924586, 1.404044224172436, 0.6575199066515488,
        0.28296625636439815, 0.1217282133374244, 0.05961484649028019, 0.03760965297873517, 0.030319748957386383, 0.02805095705684029, 0.027405036426792272, 374.61985004662574, 373.78796309819444, 372.1019972130677,
        368.2675635921843, 357.7436483788271, 343.7717801120082, 265.9873511419488, 216.22149497882992, 121.18226677234676, 58.048768494673226, 9.39421769601225, 7.7560811501427995, 6.8713013714583795,
        5.6460719859643245, 4.138683409514528, 2.6130100514229246, 1.4040752730844532, 0.6575221921002924, 0.28296754266745927, 0.12172822817553769, 0.05961489434743164, 0.03760965297839759, 0.03031974895738641,
        0.02805095705684029, 0.027405036426792272, 172.7127984435375, 172.16556686022273, 170.98100659863766, 168.83404608436967, 161.05450714890944, 142.45365963197446, 133.88160941676128, 119.97972849120274,
        85.39729949317469, 56.03865548465046, 27.84074143553507, 8.709127338940313, 6.918450374850321, 5.658959591737835, 4.142308386866914, 2.613870763261088, 1.404252686980856, 0.6575704685567147, 0.2829810629673542,
        0.12172858443310929, 0.059613431581389216, 0.037610025353928093, 0.030319742870201356, 0.028050957056805246, 0.027405036426792265, 34.30794195282113, 34.21502158298776, 34.09010307829551, 33.87666521952656,
        33.54884782428837, 32.572665388147, 29.266306527347698, 27.754702620286306, 24.197661084408043, 19.35750116840418, 13.065510574969881, 8.898957407780413, 7.056721297470327, 5.699766635230487, 4.154003665195298,
        2.6167598297629215, 1.4049180939819603, 0.6577598751203194, 0.2830528143601714, 0.1217539543759629, 0.059624684922100706, 0.03761057985805713, 0.030320780267247344, 0.028051292831065073, 0.027405036402573944,
        11.475497594771111, 11.414900668984071, 11.30886641432756, 11.117128531260398, 10.887996989423783, 10.68486916593702, 10.478667551654794, 10.234850016282374, 9.961060165844145, 9.608775169396932,
        9.015569274924253, 8.134119603045383, 7.060394665252018, 5.730424045732358, 4.169708371535083, 2.6225273857830045, 1.40683103314232, 0.6584525652404637, 0.28333261710830093, 0.12186788105642084,
        0.05966825570350452, 0.03762352788084204, 0.03032177980857644, 0.028053422568513675, 0.02740480296974494, 11.850380277339546, 11.828806966766505, 11.789555220508117, 11.720594156282687, 11.60141355085291,
        11.365110878098987, 10.87934470951686, 10.20860566284598, 9.54327195426214, 9.002742293629096, 8.449690995263667, 7.776598695382649, 6.865935540330901, 5.622871864456432, 4.116651022748336, 2.60474450644934,
        1.4043689672621993, 0.6595284155770218, 0.2842406855634898, 0.12227269134031951, 0.05981492018666459, 0.03767689633294175, 0.03033959429084735, 0.028061339017260337, 0.027405876590479487]
      force_term: [28.560670245349005, 28.03678625631477, 24.028001122786677, 23.306418646929046, 12.522004067055601, 2.6708459567130842, 2.2633261260600164, 1.0918107579036662, 0.17419082879625739, 0.07054953907868217,
        0.13388535933121323, 0.30309581970263744, 0.7449533063822186, 1.8283526086466853, 4.210635574318941, 8.728542659166395, 15.928346590192861, 25.45334613902041, 35.90120136662464, 45.50038968746071,
        53.068038761483855, 58.36469502975763, 61.77384755404881, 63.85153672655208, 65.07588590021126, 17.0971372827491, 18.959842906904782, 20.80251789410172, 15.850574049408442, 2.2115646130295246, 2.0514939800124448,
        1.6651575119380742, 1.0028260502887727, 0.17605291885471272, 0.07050124092810006, 0.1338853375584882, 0.3030958197058029, 0.7449533063822186, 1.8283526086466853, 4.210635574318941, 8.728542659166395,
        15.928346590192861, 25.45334613902041, 35.90120136662464, 45.50038968746071, 53.068038761483855, 58.36469502975763, 61.77384755404881, 63.85153672655208, 65.07588590021126, 10.637931874762959, 9.719637032826002,
        8.708221236270527, 7.73247474970728, 2.233359408444276, 0.1528888421233728, 0.36100175951976404, 0.38386732366243903, 0.18977203605131104, 0.07027557856933153, 0.1338885380343951, 0.3030965216351865,
        0.7449532501876582, 1.8283526086655795, 4.21063557431894, 8.728542659166395, 15.928346590192861, 25.45334613902041, 35.90120136662464, 45.50038968746071, 53.068038761483855, 58.36469502975763, 61.77384755404881,
        63.85153672655208, 65.07588590021126, 9.34524090694348, 9.153494499864337, 7.957611306972401, 6.8580575591822965, 5.033879597975084, 1.4383655413111764, 0.03079551189208011, 0.035385495002065254,
        0.045272261113438135, 0.06971407100933345, 0.1339305060798972, 0.30313214429725494, 0.7449707357944115, 1.8283556270923653, 4.2106355710730785, 8.72854265925388, 15.928346590192861, 25.45334613902041,
        35.90120136662464, 45.50038968746071, 53.068038761483855, 58.36469502975763, 61.77384755404881, 63.85153672655208, 65.07588590021126, 14.00783017072349, 13.86506178780481, 13.228471861975404, 11.109585304975127,
        9.774060035798254, 5.9662457044052575, 3.5394329936480866, 0.03351575627982037, 0.044429190580943016, 0.0698835109764129, 0.1341237936139744, 0.3033461433522997, 0.7451803283740251, 1.8285143970737427,
        4.210703563886839, 8.728551617922738, 15.928347031152413, 25.45334613923575, 35.90120136662462, 45.50038968746071, 53.068038761483855, 58.36469502975763, 61.77384755404881, 63.85153672655208, 65.07588590021126,
        19.710047345230826, 19.00537756289187, 18.79438210227773, 17.648185116425584, 17.429542466714757, 16.743953131538373, 11.775657280355327, 7.439555529648586, 0.38255425919286873, 0.07168427795998106,
        0.13518518209688735, 0.3042372794207848, 0.7460657862278902, 1.8294263952363516, 4.211510730957792, 8.72904504023545, 15.928500903303242, 25.45335865407333, 35.901202240811685, 45.500389687689825,
        53.068038761483834, 58.36469502975763, 61.77384755404881, 63.85153672655208, 65.07588590021126, 21.883300670552938, 21.83491555450641, 21.751504389688723, 21.57025790049915, 21.11898538241542, 20.44136737562176,
        16.197851519175405, 13.72683879727285, 9.065536461010332, 5.527113728130484, 0.20995617376085546, 0.30954931335216335, 0.7496246664904361, 1.8327717217997526, 4.2147569158802, 8.731854035623241,
        15.930405134796269, 25.45418594541649, 35.90138906783272, 45.50040911788075, 53.06803357609624, 58.36469502988206, 61.77384755404879, 63.85153672655208, 65.07588590021126, 17.179885621911065, 17.130832695977343,
        17.05758504621467, 16.918798487989875, 16.027119026819097, 14.958866562018759, 14.243038203885568, 13.360700516581943, 9.739197066091178, 7.74513105829298, 4.0347001173077075, 0.4945782916962672,
        0.7697988161856976, 1.8459502664329068, 4.2261541539721215, 8.741693479662946, 15.937925195249488, 25.45890901482488, 35.9036247469509, 45.501057901475626, 53.068156358809944, 58.364707442859945,
        61.77384962011437, 63.851536726600095, 65.07588590021125, 5.104446107525737, 5.097008151803742, 5.08235202286546, 5.05449576833682, 5.003061994411684, 4.912001866618276, 4.533516638393433, 4.177474489472374,
        3.705633464875498, 3.0430398905885125, 2.0896474884548333, 0.9669553850416831, 0.8865905271049962, 1.908252815569768, 4.2699773981630615, 8.77589316404242, 15.963236011482064, 25.475312363155705,
        35.91258630647359, 45.50513730768009, 53.06952456843039, 58.365038289266685, 61.77388784127028, 63.85151528122632, 65.07588596772574, 0.6394427727763551, 0.6382114343924881, 0.6359842742695343,
        0.6323896600611087, 0.6271678441239892, 0.6191500776085722, 0.6119577836261794, 0.60475687369827, 0.5969541311488843, 0.5953883707410846, 0.6297273876877069, 0.7546260989589185, 1.1367626345395634,
        2.143647225899273, 4.446633543309823, 8.903741766322588, 16.051416170311885, 25.53020784507947, 35.94229490652387, 45.51900119756246, 53.075186835864635, 58.367025812314886, 61.7744809575849, 63.85166270931553,
        65.07590372719042, 1.4092689045499094, 1.4082758446115387, 1.4065589744945948, 1.4035273231679455, 1.3982356998641345, 1.3892474671207544, 1.3763898868529492, 1.353733955997789, 1.3449815428322707,
        1.3550412918034132, 1.3935180114242818, 1.5201161781902681, 1.8956367278272666, 2.868211063311539, 5.072639043429475, 9.38131639943438, 16.373876395512955, 25.72259609815365, 36.04274168445723,
        45.56478767333365, 53.093721803335754, 58.373897913249756, 61.77678090787164, 63.85231042938579, 65.07613803534547]
    slow_heavy:
      episodes: 32
      velocity_rmse_mm_s: [232.6597085961283, 111.03264680494577, 90.01371331694898, 53.41984874964894, 4.303262911958506, 3.608145669318749, 2.848650771090822, 2.1466982167920143, 1.967057613756768, 1.8864976042298205,
        1.8442312614267644, 1.8098911997821368, 1.7468184313114499, 1.6178946580693405, 1.4362811152776525, 1.2370226878015091, 1.0454441695717172, 0.872475183190192, 0.7239609321934236, 0.6078926878310018,
        0.5299561790615087, 0.4864025956398507, 0.4660459128206278, 0.4577529572543989, 0.45459009763868363, 175.4671976925079, 121.00148869550203, 88.597974638823, 4.38331942587106, 3.722572502906945,
        3.3226909895776817, 2.8468359890923116, 2.1481642359886295, 1.9668170664915807, 1.8864550212794269, 1.844225644962971, 1.809889231489667, 1.7468184313114492, 1.6178946580693405, 1.4362811152776525,
        1.2370226878015091, 1.0454441695717172, 0.872475183190192, 0.7239609321934236, 0.6078926878310018, 0.5299561790615087, 0.4864025956398507, 0.4660459128206278, 0.4577529572543989, 0.45459009763868363,
        169.61232362787052, 129.65590398397146, 103.7168191853463, 41.79714089405827, 14.408253515313437, 2.8274190190822965, 2.5291791241089308, 2.143255316070053, 1.9624622233315372, 1.8862327492013546,
        1.8443871960363227, 1.8099056916781096, 1.7468227775732834, 1.6178946580721059, 1.4362811152776525, 1.2370226878015091, 1.0454441695717172, 0.872475183190192, 0.7239609321934236, 0.6078926878310018,
        0.5299561790615087, 0.4864025956398507, 0.4660459128206278, 0.4577529572543989, 0.45459009763868363, 135.11199267805773, 120.77947412549702, 109.8274989352202, 102.016026624703, 54.018201602817804,
        24.415980636259814, 2.378753797150936, 2.0848851231475796, 1.9502610930330895, 1.8865421040846972, 1.846439849962102, 1.8110112091144683, 1.7470796607750196, 1.6179292184318277, 1.436280092896409,
        1.2370226877982804, 1.0454441695717167, 0.872475183190192, 0.7239609321934236, 0.6078926878310018, 0.5299561790615087, 0.4864025956398507, 0.4660459128206278, 0.4577529572543989, 0.45459009763868363,
        118.59483531460268, 114.39659895360863, 106.1430495698702, 94.18613930579458, 86.40579911464638, 74.00997703213442, 27.836092593828557, 6.382325781521289, 2.0222932206240496, 1.912890853869156,
        1.8594109681553268, 1.8179304036522355, 1.7507464463963873, 1.6189711656798174, 1.4364061720104124, 1.23705934436055, 1.0454474233746731, 0.8724751831869533, 0.7239609321934234, 0.6078926878310018,
        0.5299561790615087, 0.4864025956398507, 0.4660459128206278, 0.4577529572543989, 0.45459009763868363, 107.23529425007709, 107.42304059176222, 102.60706843698917, 90.62392997353119, 82.88521561545848,
        79.51573886721252, 69.09807688416437, 37.72838368763127, 11.607327330361109, 2.110614957236892, 1.9237508220004522, 1.8468139099719199, 1.7665545721046374, 1.625360492742703, 1.4381847347525112,
        1.2373783400911544, 1.0454413974039767, 0.8725158073039656, 0.7239609255673415, 0.6078926878288925, 0.5299561790615089, 0.4864025956398507, 0.4660459128206278, 0.4577529572543989, 0.45459009763868363,
        89.25671441849009, 87.65432658338291, 85.00668105116388, 79.06085830799915, 78.44124639993213, 70.00756759918198, 68.83240590719582, 61.11728605996042, 55.35260524393958, 17.38338284904963, 2.1551355599687834,
        1.9498744017271674, 1.8220839261395827, 1.6482882367736282, 1.4455855214177686, 1.2392594072820216, 1.045921756307647, 0.8724991089129813, 0.7239696021439583, 0.607907277084465, 0.5299560460713637,
        0.486402595639065, 0.46604591282062785, 0.4577529572543989, 0.45459009763868363, 70.20715463545315, 68.24060220716349, 67.49433520346807, 67.37689917726185, 66.9176718525325, 62.14248619204125,
        58.504997907780904, 58.759796991084656, 51.9601424336798, 45.7767919859615, 17.383385746597014, 2.5273531391411823, 2.00989946097082, 1.719714027379526, 1.46915108309434, 1.2460232318504925, 1.047637448919377,
        0.8729136031272379, 0.7240761708132823, 0.6079521625545178, 0.529932181633546, 0.4863925223899768, 0.46604591185954425, 0.4577529572542028, 0.45459009763868374, 48.69098312586482, 48.28302703874767,
        47.55800806881726, 47.69300043481366, 44.5687196847387, 45.70245429411609, 43.74485025130486, 42.21825448100417, 37.22389900041483, 32.56995573386703, 22.936263839122525, 5.550443343381048, 2.4923456485372233,
        1.8818911726468002, 1.528302573570731, 1.2646203901348887, 1.0529056100758258, 0.8743470026791191, 0.7243911809546839, 0.6079479217169328, 0.529987987010289, 0.48634313121240175, 0.4660111399324975,
        0.457785519965098, 0.45459009740533385, 17.349078289782472, 17.28074876579863, 17.158503163779105, 16.88962776367535, 16.665276159022312, 16.39603623054455, 16.10134503743831, 15.640443496454743,
        14.698592141660411, 12.704136008300038, 10.066732988184684, 4.862705145725014, 2.7446373138314346, 2.0258452204229207, 1.5972574692280217, 1.296733621252542, 1.0641605497474833, 0.877844540481947,
        0.7254433508790851, 0.608295800188406, 0.5299842184234388, 0.4864068082237745, 0.4659933082992218, 0.45773127716662815, 0.45460040838470156, 4.297594830311147, 4.293348285301436, 4.28551848479029,
        4.271836230432649, 4.24803042022666, 4.207038948249536, 4.140805240327743, 4.029807854954907, 3.876026474040554, 3.6071446584563613, 3.1094901046546193, 2.675227914355412, 2.3410067115593036, 1.9233210102988376,
        1.5705537324609067, 1.297128807885305, 1.0714302915259826, 0.8822094700900692, 0.7272542467816754, 0.6089241483886643, 0.530160820519166, 0.4864086426314184, 0.46604370528036676, 0.4577635596966148,
        0.45457063780229606]
      force_violation_rms_kN: [1.9645836858808186, 1.0024853080088507, 0.8779053988784504, 0.5500906965223256, 0.08489917160892527, 0.08962158101640919, 0.09104950100272317, 0.09469305602950456, 0.0990699947810714,
        0.10612832558739436, 0.12151064178921998, 0.15210644187168026, 0.20933961425645486, 0.3002193021726747, 0.4332574026845403, 0.6165908116339625, 0.8689136561381501, 1.192932013464542, 1.5601539451466782,
        1.921674266629352, 2.2283549388473176, 2.456356379298101, 2.609438859023033, 2.7052772805351855, 2.7626854870271114, 1.6904680966940318, 1.061077462938373, 0.7806368036718578, 0.06913744857723597,
        0.08071789120967297, 0.0871062370339524, 0.09102988045478971, 0.09469817578296036, 0.0990784598265539, 0.10612658080523532, 0.12151171986554185, 0.1521064418540977, 0.20933961425645464, 0.3002193021726747,
        0.4332574026845403, 0.6165908116339625, 0.8689136561381501, 1.192932013464542, 1.5601539451466782, 1.921674266629352, 2.2283549388473176, 2.456356379298101, 2.609438859023033, 2.7052772805351855,
        2.7626854870271114, 2.2979697515811544, 1.6869317284322016, 1.2713264329678886, 0.48140339220174755, 0.1947049118250118, 0.08683157195246195, 0.09155520446361125, 0.0946894390733956, 0.09915576547131795,
        0.10616937667359012, 0.12152123432826524, 0.1521134260830825, 0.20933966587638161, 0.30021930217858583, 0.4332574026845404, 0.6165908116339625, 0.8689136561381501, 1.192932013464542, 1.5601539451466782,
        1.921674266629352, 2.2283549388473176, 2.456356379298101, 2.609438859023033, 2.7052772805351855, 2.7626854870271114, 2.8739943439286275, 2.524111567433317, 2.219662714465905, 1.9589735992866335,
        0.8960519527100447, 0.4016788805835687, 0.08818378078097322, 0.09521240652253271, 0.09954337892289107, 0.10643614918678136, 0.12166040617587721, 0.15218310904917795, 0.20936660401085436, 0.3002214059114514,
        0.4332574520443038, 0.6165908116410049, 0.8689136561381511, 1.192932013464542, 1.5601539451466782, 1.921674266629352, 2.2283549388473176, 2.456356379298101, 2.609438859023033, 2.7052772805351855,
        2.7626854870271114, 4.711863890188955, 4.479108498097868, 4.021262069832465, 3.426477070802555, 2.919632874876864, 2.199997403958777, 0.7745444420167763, 0.20173019947548743, 0.10023785621869041,
        0.10806000764920601, 0.12241736958689359, 0.1526230502063617, 0.2097094200840601, 0.3003978408369195, 0.4333032382833866, 0.6165934973373329, 0.8689137162138677, 1.1929320134719832, 1.560153945146677,
        1.921674266629352, 2.2283549388473176, 2.456356379298101, 2.609438859023033, 2.7052772805351855, 2.7626854870271114, 6.270261094596383, 6.242051709919272, 5.876553211557387, 5.088409798010346, 4.516637060957834,
        4.132692974023544, 3.3644422093759028, 1.716295444427611, 0.49577549202526544, 0.11760738549928788, 0.12719921197221495, 0.15453467053538225, 0.2111744622321013, 0.30143580414468085, 0.4338551219330425,
        0.6167763796461628, 0.8689462374288709, 1.1929352057073903, 1.5601539629408963, 1.9216742666359197, 2.228354938847316, 2.456356379298101, 2.609438859023033, 2.7052772805351855, 2.7626854870271114,
        7.124101950260909, 7.031925798396711, 6.783393501997936, 6.261092997698035, 6.136715038851085, 5.355658645593529, 5.145950854695501, 4.377245209251529, 3.7905866341655403, 1.1059034918046005, 0.14090481420630874,
        0.16408029468523952, 0.21713771849269883, 0.3053737224289556, 0.4361097298950689, 0.6178225161414794, 0.8693535647376804, 1.1930584901679755, 1.560175870500359, 1.9216745810412466, 2.228354971172699,
        2.4563563793016057, 2.6094388590230344, 2.7052772805351855, 2.7626854870271114, 7.249457004588562, 7.087463653161542, 7.014127146886921, 7.0172406820596995, 6.94297039553947, 6.346419095382495,
        6.01345071289629, 6.052411773176825, 5.250447364587651, 4.619655286203795, 1.738119596154757, 0.23119144504965705, 0.24601655730997715, 0.3210924581553732, 0.4440687719908948, 0.621516521645226,
        0.8709524735732798, 1.193721651991971, 1.5604244299697523, 1.921747688093331, 2.228367162085558, 2.4563573214477197, 2.6094388643860236, 2.7052772805365364, 2.7626854870271123, 7.104750073349179,
        7.048790431490032, 6.943346013120406, 6.967118812760017, 6.4614641398115324, 6.7077642093647665, 6.383450247698433, 6.225267572540974, 5.572182148510941, 5.032573125407681, 3.6626748770688566, 0.8309291505840847,
        0.37940337507776173, 0.3798735041177654, 0.47292528505338033, 0.6342520413546114, 0.8763007995065031, 1.1960190754561124, 1.5614092764113316, 1.9221437721485874, 2.22850151851402, 2.4563903710306203,
        2.6094432653379362, 2.705277308178021, 2.7626854889334957, 4.52075521646574, 4.5045775703921285, 4.466066261656383, 4.380866712757987, 4.31821800051114, 4.254721434987002, 4.185435101904686, 4.113153826675663,
        3.895103682327091, 3.413274011871036, 2.7230988858876475, 1.2045845519955583, 0.6463953142996208, 0.5287627905393483, 0.5529921678241555, 0.6763762330240245, 0.8941880247891444, 1.2035200771745314,
        1.5646270389890433, 1.9235026215000892, 2.22903884986572, 2.456578879189917, 2.6095000970092586, 2.7052899908868535, 2.7626869053456975, 1.7888693276009737, 1.7867405473783655, 1.782743366505321,
        1.7758179303156822, 1.7634714771521227, 1.7411945214810853, 1.7052049700391823, 1.65097315715802, 1.5775264505761994, 1.4518513760362424, 1.2094479264259579, 1.0184713644061603, 0.8965310086158913,
        0.7602635478285743, 0.7062135137005883, 0.7727218823315004, 0.9483105143478486, 1.2276107225091408, 1.5750050357513072, 1.9278649002712103, 2.2307740881558282, 2.4572247045468547, 2.6097242008846715,
        2.7053598596917716, 2.7627065915524485]
      total_cost: [124693.99489759354, 61597.98028038634, 47431.670071049244, 24871.95700059436, 31.221839084910826, 21.798277478776967, 13.124567362373805, 7.012925626538656, 6.123988945596969, 5.782355224050139,
        5.560728982739866, 5.335508077856024, 4.949928713771653, 4.177340583800113, 3.2043967257057058, 2.3626620800720377, 1.8424227055087419, 1.702485996576029, 1.9377908968973536, 2.466195847027229,
        3.1207541700617987, 3.7283984215145036, 4.195622854322947, 4.513066641507849, 4.712603633978288, 50039.30358747896, 26853.66650236737, 37455.84315259278, 34.06317632262449, 22.669961034835676, 18.078374075746463,
        13.30912589144998, 7.045841489519897, 6.125000982145826, 5.782318746505731, 5.560714439932452, 5.335502887904085, 4.949928713771649, 4.177340583800113, 3.2043967257057058, 2.3626620800720377, 1.8424227055087419,
        1.702485996576029, 1.9377908968973536, 2.466195847027229, 3.1207541700617987, 3.7283984215145036, 4.195622854322947, 4.513066641507849, 4.712603633978288, 40002.45718237593, 29174.612898672567,
        20317.538904411653, 6609.434147270467, 1534.9809927821536, 13.239622723732557, 10.385730264237598, 7.159849817103248, 6.132856331417486, 5.788794884023146, 5.562544696930951, 5.335635392659744,
        4.949939825212771, 4.177340583869864, 3.2043967257057067, 2.3626620800720377, 1.8424227055087419, 1.702485996576029, 1.9377908968973536, 2.466195847027229, 3.1207541700617987, 3.7283984215145036,
        4.195622854322947, 4.513066641507849, 4.712603633978288, 25333.376856172563, 23555.696262692167, 20722.972997227844, 18973.17665122092, 8365.772493985623, 3289.4091677297242, 9.467771942419605,
        7.009419723464065, 6.1656685153744615, 5.8275836298486325, 5.585939012434408, 5.3440113242376395, 4.951950710218133, 4.177610134811895, 3.2043927354231934, 2.362662080073321, 1.8424227055087419,
        1.702485996576029, 1.9377908968973536, 2.466195847027229, 3.1207541700617987, 3.7283984215145036, 4.195622854322947, 4.513066641507849, 4.712603633978288, 19433.303739030707, 19340.32040456299,
        17720.499581243297, 15921.75916645176, 14056.502752652546, 11845.825569851104, 3770.4857985030444, 548.5671422897369, 6.750472519288804, 6.043482077717035, 5.6911838980106015, 5.3932864854971365,
        4.977160150204564, 4.184310283245055, 3.205092926324103, 2.3627139448611776, 1.8424270157683469, 1.7024859965786063, 1.9377908968973527, 2.466195847027229, 3.1207541700617987, 3.7283984215145036,
        4.195622854322947, 4.513066641507849, 4.712603633978288, 15780.106239318404, 15814.15392975074, 15171.277992542266, 13607.057625099424, 12394.748953815737, 11500.876901009517, 9785.68904749303,
        4959.57932087801, 1466.1662766919696, 7.610044910302015, 6.139155968872134, 5.574608645118046, 5.080292376789566, 4.224609180262204, 3.2152101329958325, 2.364242928914206, 1.842451196722983, 1.7025774819646695,
        1.9377909146816914, 2.466195847038063, 3.1207541700617987, 3.7283984215145036, 4.195622854322947, 4.513066641507849, 4.712603633978288, 11773.495171171464, 11667.389711742644, 11405.560307362137,
        10803.57901048615, 10594.438727026045, 9274.565992432828, 9104.081956407701, 7677.477990239856, 6732.007752726814, 1861.1053857663128, 7.563106593211131, 6.230193391720983, 5.447922069146174, 4.367051736747428,
        3.2557831835452316, 2.3734229635690456, 1.8443636809729032, 1.7027956138298026, 1.9378521745623518, 2.4662153064431, 3.120754128486991, 3.7283984215238446, 4.195622854322951, 4.513066641507849,
        4.712603633978288, 8250.128469460094, 8053.853775287932, 7999.982508865923, 7964.57119102553, 7859.36323632552, 7165.50175397013, 6719.55520168811, 6765.605170341244, 5658.653584663195, 4732.166834244693,
        1331.7842535355292, 11.751146838601798, 6.904528369385196, 4.842883766104206, 3.3877125695574817, 2.4052205017675536, 1.851732687858236, 1.704641805117094, 1.9384532708848852, 2.4664114305953104,
        3.1207560371745178, 3.728389666895851, 4.1956228703004035, 4.513066641512141, 4.712603633978288, 4450.719215420896, 4419.96050500229, 4320.493287373894, 4327.596824368846, 4054.0842842968664, 4077.921271468886,
        3937.8609661484184, 3686.250613327213, 3114.894607326094, 2632.8178828934383, 1711.9413739654758, 112.74093699567533, 12.128006351076767, 6.119035538547276, 3.752259066346965, 2.4982212942807376,
        1.8745838664305214, 1.7111261152795711, 1.940571694339826, 2.467171918546497, 3.121118327446617, 3.7284229045119734, 4.195602594778884, 4.513092520442708, 4.712603640276429, 782.371787870413, 779.728180066855,
        775.4392639975667, 768.2949773905847, 760.7990167738319, 749.3319990126672, 728.6009258690723, 685.6655882383689, 633.6989308689247, 520.2537966874186, 341.0548987844645, 76.15097174633071, 15.728418026411243,
        7.555113725498376, 4.260998326050434, 2.6879784322985514, 1.932615154996857, 1.7296368661245005, 1.9476546792836522, 2.4702740947310047, 3.122323123599317, 3.7289643609513754, 4.195724072252945,
        4.513080107697028, 4.712611328494873, 53.36232209947875, 53.23740692448662, 53.00163165709594, 52.59577662982125, 51.889743267310514, 50.67344476541, 48.63458320914455, 45.336437822245344, 40.7989683153999,
        34.7949510834631, 23.75088220111947, 16.04294472874433, 11.100402080832184, 6.927698969042358, 4.247372749745767, 2.784934970145704, 2.0197356598299674, 1.773334300521929, 1.9678446333900534, 2.4796319023031073,
        3.1264371328267004, 3.730599029509272, 4.1963889728125165, 4.513303713012382, 4.712645548976813]
      velocity_term: [124688.48242248833, 61594.96903367107, 47429.971059896154, 24870.60796454252, 31.213650323217948, 21.789520470812754, 13.115440237294852, 7.00330580983333, 6.113830616588021, 5.771532982042502,
        5.5486705132896255, 5.320375602018062, 4.926349904313557, 4.131988636331951, 3.109675171332964, 2.1647579551769143, 1.4415375799472991, 0.9366181705114038, 0.6034752603979213, 0.4011132099169718,
        0.2928935954710366, 0.2424585984195786, 0.22155553653392074, 0.213546006125973, 0.21058238099950763, 50037.075267574044, 26852.49927866561, 37454.031810635264, 34.05769758006065, 22.66263291402149,
        18.069873261955568, 13.300072964271118, 7.036234602359698, 6.11484217260695, 5.771496733612591, 5.548655954124345, 5.320370412067448, 4.926349904313556, 4.131988636331951, 3.109675171332964, 2.1647579551769143,
        1.4415375799472991, 0.9366181705114038, 0.6034752603979213, 0.4011132099169718, 0.2928935954710366, 0.2424585984195786, 0.22155553653392074, 0.213546006125973, 0.21058238099950763, 39999.05720815498,
        29172.364642802295, 20316.001466807607, 6608.8827766962295, 1534.7864116609144, 13.231892688674305, 10.376597473987633, 7.150297296911959, 6.1226956315902745, 5.777969891808822, 5.550485593146815,
        5.320502583161494, 4.926360994209597, 4.131988636400241, 3.1096751713329644, 2.1647579551769143, 1.4415375799472991, 0.9366181705114038, 0.6034752603979213, 0.4011132099169718, 0.2928935954710366,
        0.2424585984195786, 0.22155553653392074, 0.213546006125973, 0.21058238099950763, 25327.936250739804, 23550.61111032655, 20718.360140952223, 18969.40925810231, 8364.411875423071, 3288.864201174238,
        9.459690235791891, 6.999817490932398, 6.155434474666881, 5.816729367006264, 5.573872253299828, 5.328872770386393, 4.928367728151145, 4.132257900160831, 3.109671157117638, 2.1647579551737026, 1.441537579947299,
        0.9366181705114038, 0.6034752603979213, 0.4011132099169718, 0.2928935954710366, 0.2424585984195786, 0.22155553653392074, 0.213546006125973, 0.21058238099950763, 19420.561771675224, 19327.480526297357,
        17709.376906416655, 15911.551491009968, 14047.880730263016, 11839.587878837292, 3768.6176211281886, 548.2427733491133, 6.740686421822175, 6.032410546693153, 5.679063957978953, 5.378109482842114,
        4.953527844550236, 4.138918668777152, 3.110355370557871, 2.1648064341781073, 1.4415418488098322, 0.9366181705048632, 0.6034752603979202, 0.4011132099169718, 0.2928935954710366, 0.2424585984195786,
        0.22155553653392074, 0.213546006125973, 0.21058238099950763, 15761.766894158762, 15795.779580366232, 15153.777412209556, 13591.342330382538, 12379.938107485148, 11487.547008240384, 9774.320771481058,
        4952.556729018206, 1464.8522994686205, 7.598953762796805, 6.126567267053632, 5.559253080570663, 5.056444415107377, 4.178979202772743, 3.1202492454569493, 2.166220266652736, 1.4415358941873624, 0.936706527177258,
        0.6034752491366303, 0.40111320991402194, 0.2928935954710368, 0.2424585984195786, 0.22155553653392074, 0.213546006125973, 0.21058238099950763, 11750.95174277291, 11645.355207249673, 11384.144830826164,
        10782.872145970305, 10574.19463547895, 9256.251066898014, 9086.369754707477, 7662.878606507633, 6720.6983408915, 1856.9007722116487, 7.54969059807386, 6.213713275354836, 5.423139079728466, 4.320448895400234,
        3.1599003449338734, 2.1747436130828746, 1.4430875332037134, 0.9367730798287778, 0.6035021530552724, 0.401132719657211, 0.292893445837526, 0.2424585984187732, 0.2215555365339208, 0.213546006125973,
        0.21058238099950763, 8225.882710514647, 8030.552500214875, 7976.897173118074, 7940.971203203508, 7836.139090869792, 7143.017957470569, 6698.725478269633, 6745.24819516682, 5641.700457436943, 4718.734515882899,
        1326.8267937706214, 11.709333510946292, 6.8734317076298685, 4.791840569552748, 3.288429648065614, 2.204187605817537, 1.449009356404637, 0.9378243303209358, 0.6037144354795609, 0.40119349117881403,
        0.29286481698432343, 0.2424472144286858, 0.2215555356233511, 0.213546006125794, 0.21058238099950768, 4427.99842155114, 4397.422125043137, 4298.259319050609, 4305.5204037164885, 4032.497141382137,
        4056.367872079398, 3916.6288886670004, 3666.087336067799, 3097.859893691211, 2618.8856483312993, 1703.4928901358803, 111.48910903880464, 12.022856319991611, 6.042716292804763, 3.6386879584244802,
        2.2885729209640013, 1.4669396659453757, 0.941507566903617, 0.6043170883982248, 0.4012065190504318, 0.2929243180821388, 0.24240193379081304, 0.22152341824375343, 0.21357493097289362, 0.2105823807903058,
        771.4734928059851, 768.8638536526872, 764.6426734585832, 757.6097007342827, 750.2471303181708, 738.9842916038423, 718.536088894646, 676.0261774426363, 624.8692278129096, 513.0690874423168, 335.8570469956588,
        74.76420441460346, 15.39271192245125, 7.370572621423763, 4.093009890761098, 2.4455964893439703, 1.507467560738276, 0.950682156931548, 0.6063659098139041, 0.40172637994449983, 0.29292072687078036,
        0.24246287069514696, 0.2214885474205972, 0.21352376288138017, 0.21058420719996676, 51.48897740124906, 51.368516153628, 51.140950738894205, 50.749435822794204, 50.06856013924293, 48.896249213458844,
        46.92887860672508, 43.74289620966898, 39.35957646370798, 33.53899808185663, 22.79159128133179, 15.38146651049426, 10.529338182551623, 6.51819477412798, 3.9374536694359437, 2.4520765540455014, 1.5356509693734535,
        0.9628028459226899, 0.6099933780618914, 0.40269389501088454, 0.29313906150619995, 0.24247071832750125, 0.22154044091858463, 0.2135487894203494, 0.21055936347071885]
      force_term: [5.5124751052569945, 3.0112467152728195, 1.6990111531123502, 1.349036051850653, 0.008188761692869707, 0.008757007964215286, 0.009127125078951009, 0.009619816705323303, 0.010158329008946844,
        0.010822242007636857, 0.012058469450241617, 0.015132475837961889, 0.023578809458094454, 0.04535194746816185, 0.0947215543727414, 0.19790412489512316, 0.4008851255614422, 0.7658678260646253, 1.3343156364994326,
        2.0650826371102564, 2.8278605745907632, 3.485939823094925, 3.974067317789023, 4.299520635381878, 4.50202125297878, 2.2283199048957614, 1.1672237017763025, 1.8113419575043634, 0.005478742563837475,
        0.007328120814172831, 0.008500813790900516, 0.009052927178859837, 0.009606887160195038, 0.01015880953887429, 0.010822012893139523, 0.012058485808107481, 0.015132475836636855, 0.023578809458094426,
        0.04535194746816185, 0.0947215543727414, 0.19790412489512316, 0.4008851255614422, 0.7658678260646253, 1.3343156364994326, 2.0650826371102564, 2.8278605745907632, 3.485939823094925, 3.974067317789023,
        4.299520635381878, 4.50202125297878, 3.3999742209338106, 2.2482558702580113, 1.5374376040438316, 0.5513705742401038, 0.19458112123966353, 0.007730035058253404, 0.009132790249966202, 0.009552520191288397,
        0.010160699827212467, 0.010824992214322825, 0.01205910378413483, 0.015132809498252872, 0.02357883100317176, 0.04535194746962388, 0.0947215543727416, 0.19790412489512316, 0.4008851255614422, 0.7658678260646253,
        1.3343156364994326, 2.0650826371102564, 2.8278605745907632, 3.485939823094925, 3.974067317789023, 4.299520635381878, 4.50202125297878, 5.436466359904357, 5.081564535520937, 4.612856275623067, 3.7673931186102725,
        1.3606185625572509, 0.5449665554894811, 0.008081706627716755, 0.009602232531665053, 0.010234040707580194, 0.010854262842368009, 0.012066759134580765, 0.015138553851247266, 0.023582982066987456,
        0.045352234651064444, 0.09472157830555579, 0.19790412489961834, 0.40088512556144296, 0.7658678260646253, 1.3343156364994326, 2.0650826371102564, 2.8278605745907632, 3.485939823094925, 3.974067317789023,
        4.299520635381878, 4.50202125297878, 12.704914853511887, 12.803707500266478, 11.09118597902513, 10.17955401468004, 8.604377551179617, 6.22773878451601, 1.8681773748584989, 0.3243689406231766, 0.009786097466629043,
        0.011071531023883382, 0.01211994003164454, 0.015177002655022052, 0.02363230565432552, 0.045391614467904774, 0.09473755576623147, 0.19790751068307116, 0.40088516695851495, 0.7658678260737439, 1.3343156364994326,
        2.0650826371102564, 2.8278605745907632, 3.485939823094925, 3.974067317789023, 4.299520635381878, 4.50202125297878, 18.28590785402836, 18.321545174998576, 17.45118679888258, 15.668101583135872, 14.76516830984615,
        13.291121109219043, 11.336341679850507, 7.013520619729094, 1.3139772233499551, 0.011091147505209524, 0.012588701818504418, 0.015355564547381786, 0.023847961682190232, 0.045629977489462174, 0.09496088753888372,
        0.19802266226147103, 0.400915302535621, 0.7658709547874112, 1.3343156655450623, 2.0650826371240414, 2.8278605745907623, 3.485939823094925, 3.974067317789023, 4.299520635381878, 4.50202125297878,
        22.472655534270697, 21.963780985764885, 21.344929637734595, 20.640816237666566, 20.183403868219965, 18.26068896377013, 17.665111626368386, 14.565738909205265, 11.288932322870696, 4.20059167564273,
        0.013415995137272325, 0.01648011636614685, 0.024782989417708037, 0.046602841347194224, 0.09588283861135906, 0.19867935048617225, 0.4012761477691902, 0.7660225340010243, 1.3343500215070803, 2.0650825867858886,
        2.827860682649466, 3.4859398231050713, 3.974067317789026, 4.299520635381878, 4.50202125297878, 24.174233524184256, 23.232999810782257, 23.017120245523007, 23.53300956232082, 23.157993302223886,
        22.42292447720671, 20.77452174057547, 20.30998440612248, 16.9234009168665, 13.417634468011263, 4.957459764906572, 0.04181332765550803, 0.031096661755325133, 0.05104319655145902, 0.09928292149186815,
        0.2010328959500175, 0.4027233314535995, 0.7668174747961576, 1.3347388354053245, 2.0652179394164962, 2.827891220190192, 3.485942452467164, 3.9740673346770503, 4.299520635386348, 4.502021252978781,
        22.685741967618902, 22.503328057014386, 22.19892481509692, 22.041396694607364, 21.55592483891674, 21.522906678956005, 21.208797378799193, 20.14461142683058, 17.023571196703532, 13.928634331723666,
        8.448483829594599, 1.2518279568706787, 0.10515003108516872, 0.07631924574251354, 0.11357110792248482, 0.20964837331673694, 0.4076442004851459, 0.769618548375954, 1.3362546059416018, 2.0659653994960654,
        2.8281940093644784, 3.4860209707211594, 3.9740791765351307, 4.299517589469813, 4.502021259486119, 10.898295064427863, 10.864326414167497, 10.796590538983297, 10.685276656301447, 10.551886455661446,
        10.347707408824142, 10.064836974425795, 9.639410795732799, 8.829703056014996, 7.184709245101781, 5.197851788806063, 1.386767331727227, 0.33570610396000045, 0.1845411040746136, 0.16798843528933494,
        0.24238194295458224, 0.4251475942585815, 0.7789547091929526, 1.341288769469749, 2.0685477147865052, 2.8294023967285384, 3.4865014902562277, 3.9742355248323444, 4.299556344815645, 4.502027121294905,
        1.873344698229698, 1.8688907708586553, 1.860680918201747, 1.8463408070270377, 1.8211831280675392, 1.7771955519511518, 1.7057046024194855, 1.593541612576403, 1.4393918516918893, 1.2559530016064664,
        0.9592909197876518, 0.6614782182500752, 0.5710638982805712, 0.4095041949143818, 0.30991908030982235, 0.3328584161002015, 0.48408469045651376, 0.8105314545992387, 1.357851255328162, 2.076938007292223,
        2.833298071320499, 3.4881283111817716, 3.974848531893929, 4.299754923592032, 4.502086185506099]
    slow_light:
      episodes: 32
      velocity_rmse_mm_s: [243.9191894257923, 271.1846167971855, 317.7734544611056, 304.8318366201694, 125.93015871065953, 99.75984549175146, 51.241881411049846, 26.135165418134786, 15.497572691061672,
        9.743449589302703, 6.472061275811763, 4.415892641498427, 2.9729880247195095, 1.9371224530072626, 1.254414093903801, 0.8580470297288763, 0.6550906411173647, 0.56455876373622, 0.5291623518680182,
        0.5165751690356016, 0.5121142785007363, 0.5107190886817182, 0.5102283706278683, 0.5102420459925796, 0.509904321899772, 193.26671508848204, 186.61054948919988, 177.1807669366883, 149.23648300808784,
        112.55592635299897, 97.01689475055936, 51.96538918260762, 25.754287187620594, 15.4542174031103, 9.742370215525058, 6.4720570747008646, 4.415892785188534, 2.97298802471951, 1.9371224530072626, 1.254414093903801,
        0.8580470297288763, 0.6550906411173647, 0.56455876373622, 0.5291623518680182, 0.5165751690356016, 0.5121142785007363, 0.5107190886817182, 0.5102283706278683, 0.5102420459925796, 0.509904321899772,
        178.94840667805576, 170.17030952508117, 156.22885321043586, 140.66102371394228, 106.7809818240526, 86.70741645679539, 48.36116034896138, 24.935787733014518, 15.198383425589698, 9.694396133491729,
        6.466454659704985, 4.415620326881857, 2.97297728598074, 1.9371224528909414, 1.2544140939038009, 0.8580470297288763, 0.6550906411173647, 0.56455876373622, 0.5291623518680182, 0.5165751690356016,
        0.5121142785007363, 0.5107190886817182, 0.5102283706278683, 0.5102420459925796, 0.509904321899772, 156.4761553523513, 153.1321129884623, 147.54098833855645, 132.92833519027022, 110.64803292892542,
        80.98352528731914, 41.07195736179689, 24.42358393589784, 14.988107115189747, 9.606640452987332, 6.430028100446754, 4.404210662148599, 2.9711772756301036, 1.9370469062351725, 1.2544090447949734,
        0.8580470296800745, 0.6550906411173647, 0.56455876373622, 0.5291623518680182, 0.5165751690356016, 0.5121142785007363, 0.5107190886817182, 0.5102283706278683, 0.5102420459925796, 0.509904321899772,
        118.19631597101309, 115.51953071200535, 110.44298698031277, 101.07962847472356, 89.6278740823005, 73.04138235092044, 43.60428418776191, 24.258691474333272, 14.921465939461061, 9.571060041643312,
        6.403528060712951, 4.383106720741143, 2.958748177720577, 1.9325184736844612, 1.2536230968808386, 0.8579643227109628, 0.6550998623510063, 0.5645587637177165, 0.5291623518680181, 0.5165751690356016,
        0.5121142785007363, 0.5107190886817182, 0.5102283706278683, 0.5102420459925796, 0.509904321899772, 77.67889543072751, 76.56841245102099, 74.53927146752916, 71.38163518972814, 66.80333860498517,
        57.77511179261734, 40.696929658108516, 24.688404517550044, 14.920927465695295, 9.581029050721629, 6.40691007737542, 4.379344110425022, 2.9504987520937105, 1.9237696256316594, 1.2479318162817525,
        0.8559349232740505, 0.6548520671197207, 0.564515003851405, 0.5291640298737357, 0.5165751690296397, 0.5121142785007365, 0.5107190886817182, 0.5102283706278683, 0.5102420459925796, 0.509904321899772,
        54.33119415592665, 53.67583897757229, 52.57919359454099, 50.755290428414774, 47.58843848647966, 41.715127989975535, 32.86674470974908, 22.82907386364321, 14.713485600444965, 9.565808672677047, 6.416867082792902,
        4.390163717074527, 2.9558456836896183, 1.923424598437959, 1.244249243944045, 0.8517677342333863, 0.6520917730415104, 0.5636983077496768, 0.5291255536174435, 0.5165909151547103, 0.5121131719567622,
        0.5107190886798583, 0.5102283706278683, 0.5102420459925796, 0.509904321899772, 34.25666902924095, 33.965621544224575, 33.51038623252286, 32.731978037848585, 31.34958342172267, 29.073271475980892,
        25.261148618869164, 20.00808078623258, 14.106059460989082, 9.450625874297623, 6.388458472511063, 4.385298255133546, 2.961312273490352, 1.9304636779394098, 1.2482601042381871, 0.8521719325752407,
        0.6505715447408588, 0.562186435770481, 0.5281466959641482, 0.5163357790570937, 0.5121350947031251, 0.5107237360498127, 0.5102283681288134, 0.5102420459919967, 0.5099043218997721, 21.918606259263914,
        21.820044120942708, 21.643483669264878, 21.316608329066757, 20.769548913497648, 19.848988365231605, 18.29989209361948, 15.894260626121142, 12.708851513484285, 9.152553145481466, 6.304334679176154,
        4.34966174508717, 2.9472296858847358, 1.928537909431504, 1.252519891476811, 0.856881178182555, 0.6529567001169991, 0.5623526157043962, 0.527533343855424, 0.5157008504329825, 0.5118653792972748,
        0.5105872030836404, 0.5102131374261354, 0.5102463896137818, 0.5099043211149213, 14.61298354800579, 14.572209877808021, 14.49757029013569, 14.361908934992945, 14.116278225756137, 13.71067516269544,
        13.063798408557194, 12.062222851164902, 10.577303921694508, 8.409259404721656, 6.070810142021961, 4.255914175671109, 2.9060440337810354, 1.910828190650822, 1.2461943784207028, 0.8569523727634327,
        0.6557912088725241, 0.5645693145300179, 0.5287203496492714, 0.5158092637308337, 0.5117125732782322, 0.5103532586734286, 0.5100726631734934, 0.5101902725741241, 0.5098618440700339, 9.747287846815567,
        9.731169920090814, 9.702299856739218, 9.651820121244432, 9.563125847970769, 9.408859530850243, 9.14702757029105, 8.687331406058776, 7.937009165076075, 6.802489748049801, 5.364477850766853, 3.9699446790369715,
        2.787838290411478, 1.862979361382373, 1.2276837045189863, 0.8498292992757893, 0.6534576244772304, 0.5650440777221017, 0.5296408706387984, 0.5164528691905959, 0.5119561958977386, 0.5104033786974891,
        0.5100831321547766, 0.5100788456022718, 0.5098389426352974]
      force_violation_rms_kN: [0.9081045139908553, 1.43304241592376, 2.242170486674134, 2.3370204575964952, 0.471248562908989, 0.41635776261348173, 0.30197903573379775, 0.2535822392551653, 0.22735702048123194,
        0.2029552734573573, 0.1730736267149169, 0.13574229342398733, 0.0985974449186033, 0.0748150683244647, 0.06829115992316602, 0.0675565352422632, 0.06773076605667577, 0.06807725528630351, 0.06839408156214412,
        0.06861340979317775, 0.06874476323587105, 0.06882645108051974, 0.06887183398980404, 0.06889921991678599, 0.06891262393315337, 0.6413212897653491, 0.6286672255139529, 0.5948220253126792, 0.5091185329440847,
        0.4130854621886597, 0.3927645101357511, 0.28829475831054474, 0.2459303158623086, 0.22645850696739384, 0.2029249711975767, 0.17307352791473107, 0.13574229644000196, 0.09859744491860328, 0.0748150683244647,
        0.06829115992316602, 0.0675565352422632, 0.06773076605667577, 0.06807725528630351, 0.06839408156214412, 0.06861340979317775, 0.06874476323587105, 0.06882645108051974, 0.06887183398980404, 0.06889921991678599,
        0.06891262393315337, 0.653374371555528, 0.6341524301855896, 0.5864756414782801, 0.54806273362118, 0.45776268316491425, 0.39458881958244735, 0.27642260652507933, 0.23286548669512241, 0.22101326952836425,
        0.20171188545762436, 0.17292995505966485, 0.1357346030316351, 0.0985977043692143, 0.07481506831899308, 0.06829115992316603, 0.0675565352422632, 0.06773076605667577, 0.06807725528630351, 0.06839408156214412,
        0.06861340979317775, 0.06874476323587105, 0.06882645108051974, 0.06887183398980404, 0.06889921991678599, 0.06891262393315337, 0.6248552815691018, 0.6225844897095946, 0.6148751555901136, 0.5887216598192916,
        0.5288825945330873, 0.4238440294865323, 0.2471620344418396, 0.23183590986572855, 0.21895412083084248, 0.20003364788093164, 0.17207248412626522, 0.13536063352805308, 0.09851659181612597, 0.0748091845298046,
        0.0682910942950202, 0.06755653524137639, 0.06773076605667577, 0.06807725528630351, 0.06839408156214412, 0.06861340979317775, 0.06874476323587105, 0.06882645108051974, 0.06887183398980404, 0.06889921991678599,
        0.06891262393315337, 0.532351101688268, 0.529673594347756, 0.5201794068041519, 0.5061337550964774, 0.47833378310866814, 0.42691377492397503, 0.30483045772700246, 0.23279371103697846, 0.21911274161475044,
        0.19981685770482954, 0.17162110577252973, 0.1347405934326448, 0.09799150495598938, 0.07453094740050345, 0.06825798528350943, 0.06755412019052671, 0.06773083321806651, 0.06807725528610944, 0.06839408156214413,
        0.06861340979317775, 0.06874476323587105, 0.06882645108051974, 0.06887183398980404, 0.06889921991678599, 0.06891262393315337, 0.4067978748410126, 0.40517022761350185, 0.40234569033323425, 0.39641658288001214,
        0.3867161478157986, 0.37029856083462687, 0.33236225673902053, 0.26293276373176666, 0.22143775618098396, 0.20042768320323626, 0.17176862749814548, 0.13462511049909134, 0.09762252415719266, 0.07396676236010304,
        0.0680108618772737, 0.06749979324797337, 0.06772573609802979, 0.0680766002313423, 0.06839408476922086, 0.06861340979312716, 0.06874476323587103, 0.06882645108051974, 0.06887183398980404, 0.06889921991678599,
        0.06891262393315337, 0.28836591399327227, 0.28707104614071066, 0.28566149173773947, 0.2828905735408374, 0.2780977509489299, 0.26911939519287753, 0.2571749286591798, 0.23905343363963236, 0.22150572854567863,
        0.20098950270904262, 0.17218999591363243, 0.134888453294634, 0.09769069434741022, 0.07379747262677303, 0.0678061868500717, 0.06738809619968093, 0.06767678856219611, 0.06806721235354898, 0.06839282963849645,
        0.06861305491970822, 0.0687446607683557, 0.06882645108050485, 0.06887183398980404, 0.06889921991678599, 0.06891262393315337, 0.2590513801586203, 0.25835799092426565, 0.25716831949080193, 0.2552394113939269,
        0.25220319188228035, 0.24770112079002182, 0.24113368885990832, 0.23203138943505228, 0.21911108835776646, 0.20006495836514512, 0.17189815769121727, 0.1349276879688124, 0.09792378606404917, 0.07404518648346475,
        0.0678514528145104, 0.067355976833791, 0.06763632837122065, 0.06803895317804531, 0.06838046040662708, 0.0686087988488912, 0.06874446439441682, 0.06882596275912764, 0.06887183397008774, 0.0688992199167814,
        0.06891262393315338, 0.2563913167237263, 0.2557598613376151, 0.2546581080002298, 0.252828880181061, 0.24993979682867073, 0.24568677241514686, 0.23949510877932445, 0.23072373966165954, 0.21744364003438865,
        0.19905911632831402, 0.1709938250040065, 0.13433975563123354, 0.09776269025541995, 0.07422945459588375, 0.06802892841518769, 0.06742720187750194, 0.06764979277728325, 0.06803289869234053, 0.0683697162766492,
        0.06860098794665676, 0.06873917383171829, 0.06882347795634672, 0.06887146150591347, 0.0688992622261286, 0.06891262392699438, 0.24935297721096245, 0.2488635153018879, 0.24799349758550399, 0.24650829251992984,
        0.24403829059882656, 0.2401794609416821, 0.23444282433501787, 0.22604416000997063, 0.21516037276629538, 0.19653415790112386, 0.1685276802930663, 0.13286975225459843, 0.09715964428888853, 0.07419441040694146,
        0.06809564434362636, 0.06748918669049403, 0.06769792240216549, 0.06805588859200314, 0.06837465639197976, 0.068598181412805, 0.06873786531258418, 0.06882007744932639, 0.06887044886735325, 0.06889897273497876,
        0.06891245000866728, 0.22860034638597806, 0.22833789076034444, 0.22787592512244506, 0.2270622010512893, 0.22563818667899085, 0.2231776382963746, 0.21900877282839992, 0.2121339084327728, 0.20126535276933474,
        0.18441164892111986, 0.15969568360577924, 0.12818766190845216, 0.09549891519883079, 0.07421129366961503, 0.06819888422361774, 0.06750954250107499, 0.06771026332832654, 0.06807157167700129, 0.06838798727589813,
        0.06860447372369528, 0.06873980714446774, 0.06882069009611205, 0.06887005240972849, 0.06889763414499597, 0.06891126413109011]
      total_cost: [61388.51876265177, 80194.81284698212, 122374.0252689749, 121512.45951397934, 20090.59845940097, 14855.48023548712, 5931.812088611548, 1703.7237017801885, 510.59360233225345, 163.61039926097013,
        59.84829917696592, 25.29034835037749, 11.064030782233505, 4.569183277772642, 1.8382335131905343, 0.8171851306899123, 0.4596801308265297, 0.33881354880634323, 0.2986495959486157, 0.2853160734048171,
        0.28064482306380434, 0.2791176005464546, 0.27858513775639415, 0.2785779556408817, 0.2782275938405032, 37988.08593911734, 36241.229050039314, 34317.762117142556, 26245.30672004153, 16915.380299085216,
        13978.45919236406, 5711.625983423377, 1657.7312781525645, 507.9368566924095, 163.57915667682684, 59.848171131452, 25.29034949846865, 11.064030782233504, 4.569183277772642, 1.8382335131905343, 0.8171851306899123,
        0.4596801308265297, 0.33881354880634323, 0.2986495959486157, 0.2853160734048171, 0.28064482306380434, 0.2791176005464546, 0.27858513775639415, 0.2785779556408817, 0.2782275938405032, 33328.57297712333,
        31004.64589764265, 27496.031859378338, 23405.466549267374, 16164.299538037858, 12408.289264499419, 5111.068722610832, 1559.8649044495673, 492.6162349970099, 162.1770831979297, 59.759377758480724,
        25.287472448551107, 11.063912139670869, 4.569183277304861, 1.8382335131905336, 0.8171851306899123, 0.4596801308265297, 0.33881354880634323, 0.2986495959486157, 0.2853160734048171, 0.28064482306380434,
        0.2791176005464546, 0.27858513775639415, 0.2785779556408817, 0.2782275938405032, 27649.265299096645, 26957.52751465413, 25676.5389488898, 21819.775955037967, 17190.97268036034, 11821.856485871067,
        4687.947446969503, 1513.7626836522613, 480.29535221284374, 159.5362055383372, 59.17679509378735, 25.16809475985782, 11.051276246107697, 4.5688780735876895, 1.8382070679733415, 0.8171851306018696,
        0.45968013082652986, 0.33881354880634323, 0.2986495959486157, 0.2853160734048171, 0.28064482306380434, 0.2791176005464546, 0.27858513775639415, 0.2785779556408817, 0.2782275938405032, 19293.384188993918,
        18767.12379467908, 17723.46239590185, 15670.579340589762, 13670.263264984205, 10690.995165703336, 4604.871853641962, 1493.4009667777077, 476.177794819209, 158.3972462129602, 58.744288180106096,
        24.946853727964065, 10.965533558404832, 4.548126356598841, 1.8359052494721295, 0.8170528154931759, 0.45969685036313124, 0.3388135487842593, 0.2986495959486156, 0.2853160734048171, 0.28064482306380434,
        0.2791176005464546, 0.27858513775639415, 0.2785779556408817, 0.2782275938405032, 12220.107759841623, 12011.710354085775, 11621.88396502091, 11027.335280080166, 10091.086383220842, 8008.132569690763,
        4004.562316943272, 1447.918948085852, 472.1058633889969, 158.04789901167348, 58.68964799802624, 24.881130945525573, 10.903445671130175, 4.507368664981742, 1.818581864885859, 0.812832332240635, 0.45920791774881725,
        0.3387491499371709, 0.29865137696091815, 0.28531607339835463, 0.2806448230638045, 0.2791176005464546, 0.27858513775639415, 0.2785779556408817, 0.2782275938405032, 7114.097673302864, 6974.600037876991,
        6785.955281279777, 6389.583653759843, 5704.2138920574625, 4460.539667244477, 2768.281663118882, 1268.2855677954688, 455.3707606270722, 156.9647979490889, 58.695053853634754, 24.932126286906243,
        10.917162537590862, 4.499281615437684, 1.8059427153207168, 0.8037768113253616, 0.45492991763058865, 0.3376738505034135, 0.29860091649028164, 0.2853356143742424, 0.2806452374157732, 0.2791176005444625,
        0.27858513775639426, 0.2785779556408817, 0.2782275938405032, 2655.7616129310372, 2613.0310731137406, 2549.3963969025035, 2440.042756377664, 2245.891998681504, 1939.7297908609396, 1476.7777105362813,
        911.3412139568995, 408.01133888866303, 152.33798842413904, 58.15553511395899, 24.84934974065218, 10.932420896861151, 4.518845506281179, 1.8131308970925426, 0.8030848956104746, 0.4520761026681257,
        0.3354452595274465, 0.2973428728696313, 0.2849886678753612, 0.280652487757113, 0.27912722317238015, 0.2785851350866945, 0.2785779556402588, 0.27822759384050333, 937.3929653814586, 930.1555941013536,
        916.8285580479685, 891.4049759082698, 849.4681690963688, 779.2956731104044, 666.3118052338144, 502.53295533099333, 306.645803604079, 139.6745646418974, 56.48634859143887, 24.445086755934447, 10.829057147728939,
        4.505215598262131, 1.8219304529241416, 0.8106965855992323, 0.4548571017424033, 0.33536551426738087, 0.29651852241018317, 0.28422667336643925, 0.2803345762893716, 0.27899780804619806, 0.27856187572788793,
        0.2785888896529024, 0.2782275930025964, 357.12318488875997, 355.28899197633353, 352.0306990398576, 346.12889387536836, 335.4187307720728, 317.86002055781614, 290.1825021629295, 248.17031803992438,
        188.01253727766465, 111.45729326869491, 51.7804680741197, 23.35393899202707, 10.52839925574394, 4.422271978879418, 1.8026564788657347, 0.8102444235498213, 0.45864794481858523, 0.337932233655365,
        0.2976879524792317, 0.2842233486126792, 0.28009759041044335, 0.2787115475402243, 0.2784054683616522, 0.27847918083356404, 0.2781876552883811, 143.67256993412136, 143.19540442359596, 142.33781568401088,
        140.85231218927137, 138.26127917262707, 133.79920293139384, 126.39125152387062, 113.59339527137789, 93.8949968883929, 66.64189536517505, 38.8392690351369, 20.15805897698436, 9.672125061560594, 4.196943388560163,
        1.7469525343240868, 0.7958098789868662, 0.45509433868911753, 0.3384178243464424, 0.29868073001217976, 0.2849369604054341, 0.28034029768807706, 0.27871965385636843, 0.2784135427310125, 0.27837757192296664,
        0.2781641159639492]
      velocity_term: [61384.79719195354, 80187.41948657634, 122357.05843067735, 121492.77934128746, 20089.437888667555, 14854.52215201018, 5931.239878578972, 1703.3933148964084, 510.3780052053394, 163.4769429032774,
        59.77461886670859, 25.246030424206516, 11.040024565167593, 4.554662424990516, 1.8271763939714827, 0.8073076914625684, 0.45011241835557914, 0.32927529037985004, 0.289068642102421, 0.2756901383117646,
        0.2709876473108586, 0.2694404097706702, 0.2688960633268397, 0.2688817146495788, 0.2685276453085194, 37985.71964924079, 36238.97073860342, 34315.67113405082, 26243.69865663378, 16914.313587960845,
        13977.503439299668, 5711.0616173828885, 1657.407477145565, 507.7219039530778, 163.4457134931065, 59.77449091623589, 25.246031571251926, 11.040024565167593, 4.554662424990516, 1.8271763939714827,
        0.8073076914625684, 0.45011241835557914, 0.32927529037985004, 0.289068642102421, 0.2756901383117646, 0.2709876473108586, 0.2694404097706702, 0.2688960633268397, 0.2688817146495788, 0.2685276453085194,
        33326.04892982085, 31002.28755074946, 27493.980748132584, 23403.697334359033, 16163.071222104933, 12407.320424461934, 5110.518770130736, 1559.5515151289123, 492.4047478653307, 162.04425422095574,
        59.68576370757537, 25.24315703218152, 11.03990588224591, 4.55466242452325, 1.827176393971482, 0.8073076914625684, 0.45011241835557914, 0.32927529037985004, 0.289068642102421, 0.2756901383117646,
        0.2709876473108586, 0.2694404097706702, 0.2688960633268397, 0.2688817146495788, 0.2685276453085194, 27646.93816464194, 26955.243936757714, 25674.340292393597, 21817.80715183269, 17189.37441792258,
        11820.774532533042, 4687.457480128959, 1513.4518659689118, 480.0856270351577, 159.40434869242972, 59.10359362579067, 25.123911208589536, 11.027286577185183, 4.554357880205922, 1.8271499654714816,
        0.8073076913746261, 0.4501124183555793, 0.32927529037985004, 0.289068642102421, 0.2756901383117646, 0.2709876473108586, 0.2694404097706702, 0.2688960633268397, 0.2688817146495788, 0.2685276453085194,
        19291.627662086194, 18765.39302367731, 17721.79429104881, 15669.030197011836, 13668.89092686596, 10689.903618393042, 4604.278450403401, 1493.0902008105572, 475.9682630442654, 158.2656383774943,
        58.671345236811966, 24.902905821456727, 10.941653688462225, 4.533632414676725, 1.824851213562221, 0.8071756612589073, 0.45012911923798105, 0.3292752903577913, 0.28906864210242095, 0.2756901383117646,
        0.2709876473108586, 0.2694404097706702, 0.2688960633268397, 0.2688817146495788, 0.2685276453085194, 12219.015178109581, 12010.62831725528, 11620.823855286204, 11026.31574271008, 10090.12590782767,
        8007.283892197939, 4003.940413690406, 1447.5645368684277, 471.89460172771925, 157.9159524574535, 58.61663383835242, 24.83724433524511, 10.879643653345386, 4.492924336688558, 1.8075503615085697,
        0.8029610503734369, 0.44964087458362506, 0.329211000106731, 0.28907041985905, 0.2756901383053093, 0.2709876473108586, 0.2694404097706702, 0.2688960633268397, 0.2688817146495788, 0.2685276453085194,
        7113.446823329893, 6973.957673262608, 6785.32609871608, 6388.972723244116, 5703.634806465195, 4460.020578650198, 2767.8583654074687, 1267.9797266977605, 455.16097947823414, 156.83246834054353, 58.621755215864006,
        24.888140390956753, 10.893342318999096, 4.484846767217496, 1.7949278821016978, 0.7939179249223565, 0.44536870236596565, 0.32813721050596567, 0.28902000866646904, 0.2757096968092035, 0.27098806552792715,
        0.26944040976868044, 0.26889606332683963, 0.2688817146495788, 0.2685276453085194, 2655.3501824510645, 2612.622631054908, 2548.992271209373, 2439.6462170076707, 2245.509035574704, 1939.368892192285,
        1476.4590930296547, 911.0783172564076, 407.81110313810916, 152.20757961016685, 58.082545517002885, 24.80539115531781, 10.908559426343222, 4.504380646575937, 1.8021084746913905, 0.7932282521523661,
        0.4425193887932019, 0.3259118914797112, 0.28776369523436907, 0.2753633186183639, 0.2709953944677777, 0.26945005240067543, 0.2688960606601043, 0.2688817146489566, 0.2685276453085195, 937.0948680075211,
        929.8587922348587, 916.5341106961221, 891.1147998485458, 849.1849693556534, 779.0238036871502, 666.0602965665594, 502.3126020346903, 306.46273347911637, 139.5482612305202, 56.41428216723832, 24.401554325364067,
        10.805313785572563, 4.4907577482473755, 1.810893793740412, 0.800830191742977, 0.4452975452333297, 0.32583265586204385, 0.2869407383439543, 0.2746025012870408, 0.2706780381403464, 0.26932074223641744,
        0.26887286105597863, 0.26889262618606624, 0.26852764447154476, 356.895566013597, 355.0622093408247, 351.8084737233221, 345.9122450999164, 335.20612212360777, 317.6538354657898, 289.98613458030496,
        247.98899330841246, 187.85423992976158, 111.34327653018927, 51.71068536735366, 23.31143405515354, 10.504966999708854, 4.407893755170371, 1.7916354393203315, 0.8003746343797575, 0.44908234511150175,
        0.32839592944701923, 0.2881090043128883, 0.27459941453441544, 0.2704413925837111, 0.26903500666943536, 0.2687164992574342, 0.26878304989937035, 0.26848770021488144, 143.51604939262367, 143.03924850473032,
        142.18231032370647, 140.69794150539929, 138.10889399153876, 133.6502313547687, 126.24800805058733, 113.46555326824831, 93.78098565806471, 66.55640057919817, 38.77659627921842, 20.118464451191713,
        9.649501530986951, 4.182723639614268, 1.7359660482758374, 0.7859468798639144, 0.44552888412324543, 0.328879416093548, 0.2890998769194135, 0.2753118842486971, 0.2706836913265722, 0.2690429382585119,
        0.2687247089810518, 0.2686816428273649, 0.2684643085754715]
      force_term: [2.5332554437643604, 6.373175298149633, 16.1344003975569, 18.994831871206255, 0.5548689527577696, 0.4286318162578343, 0.222802996565297, 0.15504851686205148, 0.12985459353107356, 0.10375375420454211,
        0.07368031025735045, 0.044317926170978586, 0.024006217065911748, 0.014520852782125372, 0.011057119219051257, 0.009877439227344275, 0.009567712470950484, 0.009538258426493173, 0.00958095384619449,
        0.00962593509305245, 0.009657175752945873, 0.00967719077578433, 0.009689074429554613, 0.009696240991302793, 0.00969994853198389, 1.180421725774227, 1.1477306942331478, 1.0443183761715402, 0.7516526323116349,
        0.4657144159239898, 0.4295967464457054, 0.22273920256292723, 0.15003961653848089, 0.1293934235601212, 0.10374058023211209, 0.07368021521610343, 0.04431792721671561, 0.024006217065911748, 0.014520852782125372,
        0.011057119219051257, 0.009877439227344275, 0.009567712470950484, 0.009538258426493173, 0.00958095384619449, 0.00962593509305245, 0.009657175752945873, 0.00967719077578433, 0.009689074429554613,
        0.009696240991302793, 0.00969994853198389, 1.2341184238899643, 1.1592406006918052, 0.987188671915569, 0.85441194987853, 0.5835827969854999, 0.4435981129279157, 0.22007229380091178, 0.14348626413954746,
        0.1268418978956604, 0.10320458728062223, 0.07361405090531543, 0.04431541636957579, 0.024006257424963113, 0.014520852781611202, 0.01105711921905126, 0.009877439227344275, 0.009567712470950484, 0.009538258426493173,
        0.00958095384619449, 0.00962593509305245, 0.009657175752945873, 0.00967719077578433, 0.009689074429554613, 0.009696240991302793, 0.00969994853198389, 1.1509510724698973, 1.142502154904238, 1.1138221887503525,
        1.0225813802179085, 0.8364840710418164, 0.5484037385825796, 0.1627213382136486, 0.1428373097005426, 0.1258643502895733, 0.10240206511371866, 0.0732014679967148, 0.04418355126828364, 0.023989668922513856,
        0.01452019338176845, 0.011057102501859492, 0.009877439227243214, 0.009567712470950483, 0.009538258426493173, 0.00958095384619449, 0.00962593509305245, 0.009657175752945873, 0.00967719077578433,
        0.009689074429554613, 0.009696240991302793, 0.00969994853198389, 0.8663611059531692, 0.8633652473763765, 0.8393663910147121, 0.8002390824644183, 0.7261559834045528, 0.5722534131423671, 0.27535138896313427,
        0.14398521206059176, 0.12599053288743767, 0.10224427627968018, 0.07294294329416304, 0.04394790650734175, 0.02387986994260983, 0.014493941922115915, 0.011054035909908421, 0.009877154234269171, 0.009567731125150277,
        0.009538258426468004, 0.00958095384619449, 0.00962593509305245, 0.009657175752945873, 0.00967719077578433, 0.009689074429554613, 0.009696240991302793, 0.00969994853198389, 0.5063407306164075, 0.5021899005534657,
        0.4945063438710273, 0.47991226276588805, 0.45660271359998666, 0.4160734405713317, 0.3303452097815506, 0.19216072854337982, 0.12831822142039198, 0.10268868361014495, 0.07301415967380417, 0.04388661028045283,
        0.02380201778478832, 0.014444328293182315, 0.011031503377288457, 0.009871281867198215, 0.009567043165191982, 0.009538149830440013, 0.009580957101868261, 0.009625935093045207, 0.009657175752945876,
        0.00967719077578433, 0.009689074429554613, 0.009696240991302793, 0.00969994853198389, 0.23743336844600893, 0.23483028391598504, 0.2324650029560121, 0.22814275451346677, 0.22026986495155032, 0.20592891870082947,
        0.1867244628043707, 0.1566185524645688, 0.12905868071275844, 0.10331321075916387, 0.07329863777077346, 0.04398589594949402, 0.023820218591765342, 0.014434848220186366, 0.01101483321901737, 0.009858886403005111,
        0.009561215264623208, 0.009536639997447739, 0.009580907823812776, 0.009625917565039, 0.00965717188784604, 0.009677190775782107, 0.009689074429554615, 0.009696240991302793, 0.00969994853198389, 0.17874322926100916,
        0.17786544742126706, 0.17635595378031016, 0.1738652084676151, 0.16991923824194122, 0.1640098125425753, 0.15536804013707178, 0.14313900025338233, 0.12595716197837944, 0.10226799106926951, 0.07298959695609059,
        0.043958585334363184, 0.02386147051792733, 0.014464859705243178, 0.01102242240115225, 0.009856643458108006, 0.00955671387492389, 0.009533368047735361, 0.00957917763526224, 0.009625349256997416,
        0.009657093289335313, 0.009677170771704597, 0.009689074426590255, 0.0096962409913021, 0.009699948531983887, 0.17468238767925182, 0.17384043094993828, 0.17237493221024908, 0.16993747029913878, 0.16609688945498993,
        0.16040087942057732, 0.15221351708859854, 0.14066471568808472, 0.1236961518571288, 0.10074376466887464, 0.07206642420053476, 0.04353243057037753, 0.023743362156383858, 0.014457850014755908, 0.011036659183728655,
        0.009866393856255, 0.009559556509073582, 0.009532858405336941, 0.009577784066228757, 0.009624172079398356, 0.009656538149025125, 0.009677065809780592, 0.009689014671909175, 0.009696263466836327,
        0.009699948531051626, 0.16520189491975623, 0.16453365861555383, 0.1633557570892911, 0.1613468629483607, 0.1580304862929872, 0.15290604957004017, 0.14538123142402307, 0.1344816715899249, 0.11941882206720944,
        0.097188685689769, 0.0697827067660789, 0.04250493687352799, 0.023432256035086845, 0.014378223709047708, 0.011021039545403963, 0.009869789170064041, 0.00956559970708353, 0.00953630420834567, 0.009578948166343424,
        0.009623934078263736, 0.009656197826732315, 0.009676540870788787, 0.009688969104217857, 0.009696130934193576, 0.009699955073499768, 0.13735954983208692, 0.13701857123344252, 0.13641747657484957,
        0.13536412699696768, 0.13353009553755335, 0.13039006487432786, 0.1251499791464681, 0.11668522509531849, 0.10378444459490069, 0.08549478597688281, 0.06267275591848534, 0.039594525792654565, 0.02262353057364353,
        0.01421974894589609, 0.01098648604824855, 0.009862999122951795, 0.00956545456587201, 0.009538408252894566, 0.009580853092766333, 0.009625076156736918, 0.00965660636150479, 0.009676715597856553,
        0.009688833749960688, 0.009695929095601718, 0.00969980738847768]
    plant_spread:
      episodes: 32
      velocity_rmse_mm_s: [659.4388648344725, 731.9289129351378, 755.6302830362221, 690.3061868941176, 423.53025735123174, 272.784157294564, 223.80337260552446, 131.72011667934342, 38.970516165405115, 16.795894950343033,
        16.198122853554406, 15.509210216720403, 14.631027904172496, 13.471415010869853, 11.954291699208802, 10.143316581452211, 8.258526211904842, 6.589817409026944, 5.341497337586079, 4.559246086385185,
        4.152718338240688, 3.985938808480606, 3.937815337397182, 3.9315381400262184, 3.935849487261045, 353.0451535984084, 344.75718612784544, 459.3253598288988, 547.4984569734023, 411.3589395621825, 229.2956921524071,
        171.59746192767233, 131.91997021718845, 39.474549507565776, 16.794619271776966, 16.19810746275034, 15.509210215045025, 14.631027904172493, 13.471415010869853, 11.954291699208802, 10.143316581452211,
        8.258526211904842, 6.589817409026944, 5.341497337586079, 4.559246086385185, 4.152718338240688, 3.985938808480606, 3.937815337397182, 3.9315381400262184, 3.935849487261045, 239.67114974020097, 235.3081712243075,
        215.8295500131149, 180.06561340225267, 128.78751644443574, 54.86813899244848, 53.518016435457284, 52.78342964386534, 31.09402638290291, 16.714970981787555, 16.18314792557531, 15.508129479283093,
        14.631017329073714, 13.471415010458369, 11.954291699208806, 10.143316581452211, 8.258526211904842, 6.589817409026944, 5.341497337586079, 4.559246086385185, 4.152718338240688, 3.985938808480606,
        3.937815337397182, 3.9315381400262184, 3.935849487261045, 198.3206495277594, 196.75226958214293, 190.11134060712342, 166.90099295549675, 144.0791507465055, 108.26010938036292, 30.7197799430673,
        18.625308261001102, 17.13420750518039, 16.36613209472271, 16.02092251158594, 15.45488268377588, 14.624526912455941, 13.471091353499578, 11.954296059382314, 10.143316581390335, 8.258526211904842,
        6.589817409026944, 5.341497337586079, 4.559246086385185, 4.152718338240688, 3.985938808480606, 3.937815337397182, 3.9315381400262184, 3.935849487261045, 166.74976551615038, 166.1887023840821, 161.5306255074096,
        154.3564885719083, 134.5640826154266, 113.35259570468226, 93.64230832592355, 54.24983273377998, 17.053551289510686, 16.34981200599598, 15.888792865771594, 15.349951945660953, 14.575178601138727,
        13.457145165176417, 11.952792197991847, 10.143294853481258, 8.258531582819716, 6.589817408999351, 5.341497337586078, 4.559246086385185, 4.152718338240688, 3.985938808480606, 3.937815337397182, 3.9315381400262184,
        3.935849487261045, 143.34507764958076, 142.69248552158396, 141.78460902583035, 139.08051626397017, 132.36906762496477, 115.47950431822713, 98.0936529807204, 87.5108692051616, 66.79875317932482,
        19.905238633366476, 16.068689900016388, 15.381950344737508, 14.56459107398819, 13.441820327276377, 11.945592141203356, 10.141816745406508, 8.258500547626806, 6.589796012457584, 5.341490159909858,
        4.559246086372462, 4.152718338240687, 3.985938808480606, 3.937815337397182, 3.9315381400262184, 3.935849487261045, 115.05244920318366, 114.60033454425624, 113.88705464907613, 112.23570258092693,
        110.28267729941962, 104.40675972663763, 94.21176781118636, 86.26671542120873, 74.57049283943955, 63.36747983818796, 34.52276427599609, 15.861131842724761, 14.631119067550776, 13.462441143605506,
        11.952783459584035, 10.144539022179508, 8.259339172735517, 6.590091227026605, 5.3415907229036295, 4.559342490547168, 4.152713462945867, 3.9859388084784655, 3.937815337397182, 3.9315381400262184,
        3.935849487261045, 91.43816274900878, 91.18597531536858, 90.7956291060895, 90.36022283843253, 89.4221035492664, 88.34678074051098, 84.2645411573274, 79.39157623723345, 75.13773766590629, 64.48696846746918,
        52.119415735319755, 33.54510410003494, 17.85719446440705, 13.598786949796915, 12.001395125331516, 10.168865887821932, 8.269792624229833, 6.59414151456941, 5.3428300792402785, 4.559615860146444,
        4.152736306767846, 3.9859860735653254, 3.9378134072305615, 3.9315381400263294, 3.9358494872610446, 62.20045229682787, 62.12066726278825, 61.98567406343821, 61.69873504162234, 60.89980767390845,
        60.301819184901596, 59.19379784821762, 56.51961138010561, 54.93542392717587, 49.84871567141011, 43.24926071972772, 34.74073628596391, 27.408106242063333, 17.486144643818257, 12.45583182665874, 10.266121604885525,
        8.310118127437354, 6.6106108699099355, 5.348951498911239, 4.561646688652105, 4.153449178933177, 3.9861412341232585, 3.9378709117249793, 3.9315323665513953, 3.9358499460518983, 33.75626111310507,
        33.735829884093484, 33.70161598706482, 33.65560034635724, 33.5971930702245, 33.445056454496324, 33.16388477695292, 32.67846480745799, 32.00527583460755, 30.885553233877893, 28.848577604548883, 26.930227482093468,
        24.884996085722975, 21.767380639180153, 13.63682224028353, 10.87196435423682, 8.457988060894046, 6.6670980442584975, 5.369470391747171, 4.568890518369698, 4.155924336898384, 3.986959952198668, 3.938124179192121,
        3.931609253745276, 3.9358631395418024, 24.36494291509986, 24.35505532100174, 24.332808587185614, 24.300077979363298, 24.21426877012635, 23.786183151362174, 24.169112360944887, 23.956552830066077,
        23.58052756350255, 22.955742020852938, 22.124694965445013, 20.848551931502694, 16.412520659096643, 14.88318218472494, 13.108048824441235, 11.045434836097852, 8.738885372900524, 6.814236411755035,
        5.431435728968231, 4.5915087623807365, 4.16348248868034, 3.9895235198442984, 3.938953996125671, 3.9318746809047154, 3.935935446762958]
      force_violation_rms_kN: [7.333503725708996, 8.465590752664161, 9.090228281346283, 8.48965575647525, 6.183770191542582, 4.793118494108304, 4.3249794731340305, 3.0607603296287103, 1.099934774530278,
        0.4824608195557613, 0.6593906484387836, 0.9893611328053922, 1.5453566946697985, 2.4154932621346497, 3.6564240264889505, 5.231601827007359, 6.976986788473207, 8.669626827802627, 10.128573660427222,
        11.257726478590323, 12.01284893952791, 12.497259235197811, 12.75412363413888, 12.899677427572827, 12.982730434471518, 3.878629536918819, 4.08565439102449, 5.725203927709029, 7.0390908696690735,
        5.93818235225692, 4.261984440039529, 3.754155139372307, 3.041106609551533, 1.1168608639137312, 0.4823761020826184, 0.6593900888818877, 0.9893611326882202, 1.5453566946697985, 2.4154932621346497,
        3.6564240264889505, 5.231601827007359, 6.976986788473207, 8.669626827802627, 10.128573660427222, 11.257726478590323, 12.01284893952791, 12.497259235197811, 12.75412363413888, 12.899677427572827,
        12.982730434471518, 3.2837992815514876, 3.169910802425986, 2.795316072502023, 2.2247322787509396, 1.7149167748778114, 1.1146367665256214, 1.5608079279139078, 1.538616032104931, 0.8001094965640007,
        0.478245215982093, 0.6583922992060941, 0.9892749142864191, 1.545356650698389, 2.4154932620894782, 3.6564240264889505, 5.231601827007359, 6.976986788473207, 8.669626827802627, 10.128573660427222,
        11.257726478590323, 12.01284893952791, 12.497259235197811, 12.75412363413888, 12.899677427572827, 12.982730434471518, 3.729880367837561, 3.6175270630221394, 3.4082455257753743, 2.9383763184723812,
        2.478573626754041, 1.6954049532955857, 0.44314043802970254, 0.3387651063637129, 0.3769254962653534, 0.4542135310511107, 0.645465868818344, 0.984388176376814, 1.5446641199942193, 2.4154520962441457,
        3.6564234662234076, 5.231601827020584, 6.97698678847321, 8.669626827802627, 10.128573660427222, 11.257726478590323, 12.01284893952791, 12.497259235197811, 12.75412363413888, 12.899677427572827,
        12.982730434471518, 4.799662572925295, 4.754415404957259, 4.490626350775218, 4.188444894058875, 3.4450838214310613, 2.79042350759146, 2.2317060503363098, 1.1489111884448735, 0.36273626336088066,
        0.44211611149631425, 0.6290616826213702, 0.9722764784810762, 1.5384113555156105, 2.413554091406429, 3.6562472393578895, 5.231601280981065, 6.976986320136074, 8.669626827832003, 10.128573660427222,
        11.257726478590323, 12.01284893952791, 12.497259235197811, 12.75412363413888, 12.899677427572827, 12.982730434471518, 6.263541130303737, 6.211931171642141, 6.143217033139186, 5.969679681699779,
        5.515480233231104, 4.644294367546023, 3.6745803170749785, 3.240546379004459, 2.40821598010966, 0.6321704878978989, 0.6379357815738326, 0.9696484623825304, 1.533675446069533, 2.410209280808436, 3.6552406777744,
        5.2315956388727365, 6.977021204191058, 8.669627597768242, 10.128573589638874, 11.257726478612735, 12.012848939527913, 12.497259235197811, 12.75412363413888, 12.899677427572827, 12.982730434471518,
        7.113395950549959, 7.109407791643918, 7.028745888485332, 6.864616069744079, 6.661365188893909, 6.2199620734171175, 5.384494270096532, 4.8299134136520365, 4.109995142776411, 3.629555728944001, 1.9770663485900526,
        1.0305666596794598, 1.5412646510318873, 2.4122971189195503, 3.6560955871244287, 5.232488349556875, 6.977519262577416, 8.669823878286989, 10.12861546936401, 11.257729644452281, 12.012847042402026,
        12.497259235206645, 12.75412363413888, 12.899677427572827, 12.982730434471518, 7.316240577210573, 7.292860735662177, 7.3051826592449, 7.262084812787972, 7.321123011957635, 7.146264711473222, 6.615121891101273,
        5.900910676686118, 5.7340236812178675, 5.021428986344459, 4.221542601452499, 2.859543947146301, 1.9771330307262134, 2.4345217606576814, 3.6652099241673035, 5.2372883916115835, 6.979983285369257,
        8.671047182621495, 10.129121469303563, 11.257871618454743, 12.012862411376457, 12.49726069649753, 12.75412441738916, 12.899677427575543, 12.982730434471518, 7.396844056971246, 7.3831971858256935,
        7.361470431869308, 7.319336911003658, 7.18443193405507, 7.146780319456163, 6.906879178742539, 6.254604288720396, 5.954021942162236, 5.047934052125685, 4.426863590489773, 3.685714401656355, 3.319869969057444,
        3.100073884753446, 3.7481750632373094, 5.255534122339893, 6.988885160961208, 8.675466732984498, 10.131190859021352, 11.258710184481236, 12.013144424391792, 12.497328993852193, 12.754133188150062,
        12.899677969320667, 12.98273045815156, 4.932057129618994, 4.927659567191613, 4.921231703875814, 4.913529033272665, 4.9028942099204125, 4.881903075466503, 4.8345492255753975, 4.644253510185995, 4.4752283029664515,
        4.258892357997264, 3.747178276813929, 3.5010251642275763, 3.70264447104793, 3.82050547958698, 4.03877611889221, 5.399802856640126, 7.020533947921137, 8.69023733781975, 10.138011770334007, 11.26157729346921,
        12.014226667276201, 12.497666549827757, 12.754225774427766, 12.899702599834056, 12.982732400988418, 3.576995352430206, 3.5762004027372614, 3.574719086506735, 3.572217872971823, 3.56682936397008,
        3.5514794738013262, 3.797115289410848, 3.7537607484614517, 3.6794320417664195, 3.5146115902793373, 3.299919343924093, 3.121781661936418, 2.931236725827522, 3.3518521230484963, 4.226040694590572,
        5.577425718621607, 7.124686038251549, 8.738795187400427, 10.160257779906424, 11.270854961020268, 12.017741295764099, 12.49882312264468, 12.754574567224257, 12.899808462521, 12.982762124383697]
      total_cost: [89406.28111694678, 111293.90919613207, 128641.93616950985, 121931.67906339258, 36977.51852734904, 22378.023883660167, 25276.60807270698, 9700.530256496237, 682.1984908232571, 85.23327582537256,
        80.58696615436928, 74.31151644122022, 65.66492635660546, 54.77886178192622, 43.593516594237784, 36.58532993804627, 38.558302368364, 51.59156327937043, 74.03738417929357, 101.30723060263948, 127.92134508729666,
        149.21575414596623, 159.71484222224254, 165.88473124438454, 169.564361738287, 26614.410708854328, 20315.178203890293, 37437.88675419892, 57827.43204708649, 48364.00019154965, 16264.471463531137,
        8471.609260536687, 9741.479738523936, 691.3957771607368, 85.22585794643105, 80.58692980564314, 74.3115164337915, 65.66492635660546, 54.77886178192622, 43.593516594237784, 36.58532993804627, 38.558302368364,
        51.59156327937043, 74.03738417929357, 101.30723060263948, 127.92134508729666, 149.21575414596623, 159.71484222224254, 165.88473124438454, 169.564361738287, 10986.76292141158, 10501.30139809007,
        8753.516497884008, 7032.452684149592, 4804.175351919852, 2194.831060990369, 917.5752628566642, 899.2229783363218, 395.40670090106664, 84.90928939564121, 80.53370688774532, 74.30713601984375, 65.66488859851567,
        54.778861780779415, 43.5935165942378, 36.58532993804627, 38.558302368364, 51.59156327937043, 74.03738417929357, 101.30723060263948, 127.92134508729666, 149.21575414596623, 159.71484222224254, 165.88473124438454,
        169.564361738287, 8115.609760049505, 7851.732459927109, 7220.579141642007, 5426.908204612825, 4286.060212565031, 2749.8275408446925, 734.557664516832, 96.54346125875189, 88.34860735037722, 83.33866651616157,
        79.81966797475674, 74.07690231300633, 65.63846633622983, 54.77790742097442, 43.59352007910897, 36.58532993795173, 38.55830236836401, 51.59156327937043, 74.03738417929357, 101.30723060263948, 127.92134508729666,
        149.21575414596623, 159.71484222224254, 165.88473124438454, 169.564361738287, 5757.974467045698, 5683.887806042385, 5502.275533716667, 4985.7784409306505, 3938.8690126282854, 3119.9192583341473,
        2372.901957643743, 1354.980101729494, 87.76428893027617, 83.29685255667876, 79.32016350705123, 73.678564974373, 65.46088140038519, 54.732374082996735, 43.588969737024925, 36.58531101509583, 38.55829095275813,
        51.591563279715515, 74.03738417929354, 101.30723060263948, 127.92134508729666, 149.21575414596623, 159.71484222224254, 165.88473124438454, 169.564361738287, 4676.343037242628, 4637.146196600974,
        4585.308772588637, 4437.04214634398, 4050.308634242604, 3318.0472026028465, 2517.4394538872575, 1943.6706316484583, 1553.236883289274, 105.93876048728501, 80.04286920391766, 73.80296310952927, 65.42775899537538,
        54.68201481074677, 43.566665401052994, 36.58185070599922, 38.55876783611085, 51.59158264754718, 74.03738381811772, 101.30723060333133, 127.92134508729669, 149.21575414596623, 159.71484222224254,
        165.88473124438454, 169.564361738287, 3183.097693111624, 3172.0182147538258, 3139.8587821384804, 3082.1616064983828, 2974.2162301008025, 2729.2944586164394, 2349.04016028816, 2009.4613205051544,
        1572.3366350062695, 1262.4205535163255, 375.01069826275403, 75.65169218217942, 65.66277887527227, 54.74806019651571, 43.58737696001654, 36.59258942006806, 38.56589094597457, 51.595344568612624,
        74.03862539572437, 101.30769489869003, 127.92122572551415, 149.21575414636177, 159.7148422222425, 165.88473124438454, 169.564361738287, 1965.82221590037, 1960.3691981566558, 1952.7868675191166,
        1938.8159831297955, 1901.9004871759257, 1873.7812594614504, 1746.108355141675, 1583.2692659882985, 1534.3402189210603, 1331.0627789294313, 954.3837718277284, 367.27592766691123, 88.38192500371576,
        55.17029702922946, 43.73515072132757, 36.67376903059888, 38.61299243226531, 51.62371524157301, 74.05268137579253, 101.31240922086249, 127.9217958910193, 149.21608063140192, 159.71488910740868, 165.8847312445046,
        169.564361738287, 926.6465752472019, 925.4136599277936, 923.213343062681, 918.8978973193814, 908.4048102650042, 901.7768419041945, 881.356774242506, 845.593080353244, 832.9157723863448, 786.9769938840908,
        555.8853822595588, 393.2701201750162, 234.17163874618637, 89.51738061699791, 45.755129187789116, 37.0076297320178, 38.79144839092875, 51.72932518856713, 74.1125939361835, 101.3419862736772, 127.93381097616975,
        149.21897863307515, 159.71538552153632, 165.8847316710407, 169.56436371484136, 286.8446566269008, 286.62860253040657, 286.2345920531757, 285.7062916368392, 284.8776858218052, 283.2686859675698,
        280.3535467813027, 275.41043805051606, 268.0215441745498, 256.1537977028597, 238.44386906167455, 218.20530913558443, 202.53200482282003, 170.20308392015, 54.34832576222943, 41.30251221132936, 39.49016103969516,
        52.09454139479377, 74.31380012254701, 101.445617169445, 127.98031014505351, 149.2346855811432, 159.71947185448752, 165.88567797303068, 169.56446618782067, 171.75407441188986, 171.65195679594942,
        171.3660552144979, 171.01764819326564, 169.74935312522246, 161.42888475283155, 182.55324886818414, 178.6219351865215, 173.71487384701118, 163.30536554861018, 151.11001852715583, 137.58751080280794,
        76.5419666252071, 63.04307853062716, 50.86722652510241, 43.21915446049941, 41.582862140477324, 53.26755359494399, 74.97039071077985, 101.7813658092323, 128.132053107459, 149.28901804606565, 159.7356405199804,
        165.89048063003273, 169.56577416490126]
      velocity_term: [89384.10618465573, 111263.31482286371, 128604.69221964781, 121898.93216999836, 36960.51817861609, 22371.48704347435, 25273.38760545089, 9698.84870144528, 681.8571392242685, 85.07251979138717,
        80.33512063037209, 73.81393204973709, 64.52102689801237, 52.05187521505821, 37.348684175938686, 23.37000419829583, 13.099213164920613, 7.170882973770874, 4.3415993031200015, 3.1807868619726594,
        2.767640100795722, 2.649101878763546, 2.629383674972729, 2.6354663465110044, 2.6447349569359675, 26603.941062141275, 20304.540465049613, 37423.71742587174, 57807.77418339069, 48352.03534778062,
        16260.456588758647, 8469.034134342839, 9739.877602995712, 691.0488973176347, 85.06514053069697, 80.33508517800854, 73.81393204236787, 64.52102689801234, 52.05187521505821, 37.348684175938686, 23.37000419829583,
        13.099213164920613, 7.170882973770874, 4.3415993031200015, 3.1807868619726594, 2.767640100795722, 2.649101878763546, 2.629383674972729, 2.6354663465110044, 2.6447349569359675, 10978.364585388716,
        10493.165213989401, 8746.094285642846, 7025.740992270622, 4798.197733142632, 2194.244129764935, 917.1324289935493, 898.8028560678574, 395.1847476499685, 84.75029059614717, 80.28241442160203, 73.80959784000794,
        64.52098788419893, 52.051875213923836, 37.3486841759387, 23.37000419829583, 13.099213164920613, 7.170882973770874, 4.3415993031200015, 3.1807868619726594, 2.767640100795722, 2.649101878763546, 2.629383674972729,
        2.6354663465110044, 2.6447349569359675, 8104.745078059199, 7841.247810941503, 7210.95215432043, 5418.698555769877, 4279.3863063315885, 2745.06604610891, 734.1536991428386, 96.44217903751908, 88.23292348930727,
        83.18564402731992, 79.57332038025399, 73.5815815810241, 64.49500186980919, 52.05094714632489, 37.34868704071329, 23.370004198105775, 13.099213164920615, 7.170882973770874, 4.3415993031200015, 3.1807868619726594,
        2.767640100795722, 2.649101878763546, 2.629383674972729, 2.6354663465110044, 2.6447349569359675, 5741.432507927296, 5667.4031205079755, 5486.4276733427205, 4971.388373993744, 3927.045915170636,
        3110.081697805552, 2364.6222440844213, 1351.630055219036, 87.64959405521351, 83.14615841590059, 79.07758058942618, 73.18726215416017, 64.32028107620738, 52.006459085953296, 37.34419666660199, 23.369965839322514,
        13.099208213625506, 7.170882973702858, 4.341599303120004, 3.1807868619726594, 2.767640100795722, 2.649101878763546, 2.629383674972729, 2.6354663465110044, 2.6447349569359675, 4652.625610755842,
        4613.706158895334, 4562.163387990412, 4413.859810046528, 4029.1127289270985, 3299.387549929282, 2501.684558149846, 1929.7077194026385, 1544.6046939083094, 105.552922258689, 79.79798473543956, 73.31119142671653,
        64.28757533269444, 51.956537251073144, 37.321326269710944, 23.365372628138427, 13.099060150173136, 7.170848862572544, 4.341588606716145, 3.1807868619588295, 2.767640100795722, 2.649101878763546,
        2.629383674972729, 2.6354663465110044, 2.6447349569359675, 3154.1380351512994, 3142.849812298061, 3111.4763777058665, 3054.7976297095647, 2947.6013202408044, 2704.1216326566587, 2325.7964158217396,
        1990.1560314984952, 1554.9914211410864, 1247.627288741825, 368.88424522534694, 75.09368397297571, 64.51241891227208, 52.01392128026666, 37.33341516247381, 23.367615029337962, 13.099956851061132,
        7.171388456657888, 4.341813484139848, 3.1809892825179156, 2.7676287237054735, 2.6491018787623393, 2.62938367497273, 2.6354663465110044, 2.6447349569359675, 1938.6144855590287, 1933.3204384483856,
        1925.6438324568842, 1910.78787565555, 1871.7092376799992, 1844.3801732464744, 1715.3592942801638, 1555.3799699507929, 1503.6327095025792, 1309.1800852430456, 933.1180282766832, 355.2659011735137,
        85.8231793149972, 52.36973823605345, 37.43835447808006, 23.413375932181385, 13.119298403047367, 7.179248507921856, 4.344215133028494, 3.1814375976144436, 2.7676475339379154, 2.6491945193358974,
        2.6293815903750497, 2.63546634651116, 2.6447349569359675, 900.4622172506477, 899.3363799495171, 897.294532847165, 893.2873067857649, 883.7683115399371, 876.3348159512929, 857.5204139094942, 824.379929763398,
        812.7872480288918, 770.2684185777753, 538.8570171289439, 373.98593251185554, 220.7551106731865, 83.45841792912628, 38.62763759484896, 23.60879641905559, 13.198157516015616, 7.211940517605077, 4.356503337870938,
        3.185375321046418, 2.7689090325420374, 2.6494880183089418, 2.629506954998371, 2.6354687389180897, 2.64473565604985, 272.807953811548, 272.60834806974464, 272.2418304560243, 271.74400043861124, 270.99744101496674,
        269.5070690386858, 266.8150243087373, 262.28091032545564, 255.45840491498626, 244.38096519355608, 227.80781840049454, 208.49595657021862, 184.13020673152678, 150.70529646056679, 43.97001035240404,
        25.417379798727385, 13.518082227602244, 7.330196968996972, 4.399435037195932, 3.200416346498474, 2.773892907836751, 2.650992598592371, 2.62994312238665, 2.6355480248830854, 2.644729939078733, 162.7763736735401,
        162.67630491531014, 162.39560247240163, 162.05131946576125, 160.8166312388731, 152.72524714050627, 162.89296789559663, 160.68808234220504, 157.28304018677235, 150.56310791903948, 141.50722611003158,
        126.87813067543046, 71.19713204927561, 56.39131918831884, 40.66512442023774, 25.898997696666164, 14.255903233813555, 7.672634784018036, 4.5357290424184775, 3.2489350877822467, 2.7900126015852424,
        2.6561283868168557, 2.631495301925891, 2.6360406213000105, 2.6448393971953337]
      force_term: [22.147917733965265, 30.589850837057845, 37.243949862047074, 32.74253495627315, 16.995131704578252, 6.5368401858058585, 3.220467256095029, 1.6815550509633275, 0.34135159898855627, 0.16075603398545524,
        0.25184552399718757, 0.49758439148309724, 1.1438994585932023, 2.72698656686795, 6.244832418299114, 13.215325739750456, 25.459089203443398, 44.42068030559957, 69.69578487617349, 98.12644374066689,
        125.15370498650088, 146.5666522672027, 157.08545854726987, 163.24926489787356, 166.91962678135093, 10.417589025327121, 10.604081937644972, 14.136450961404016, 19.63078360159374, 11.951322864806345,
        4.014874772483669, 2.5751261938492065, 1.6021355282187668, 0.34687984310211656, 0.16071741573402304, 0.25184462763460475, 0.49758439142362865, 1.1438994585932023, 2.72698656686795, 6.244832418299114,
        13.215325739750456, 25.459089203443398, 44.42068030559957, 69.69578487617349, 98.12644374066689, 125.15370498650088, 146.5666522672027, 157.08545854726987, 163.24926489787356, 166.91962678135093,
        8.279256244423046, 8.057542564667804, 7.362604338518956, 6.672473183651476, 5.943110382532391, 0.5824477247167869, 0.44283386311463, 0.42012226846428496, 0.22195325109806094, 0.15899879949399662,
        0.25129246614334744, 0.4975381798358364, 1.1439007143167474, 2.726986566855578, 6.244832418299116, 13.215325739750456, 25.459089203443398, 44.42068030559957, 69.69578487617349, 98.12644374066689,
        125.15370498650088, 146.5666522672027, 157.08545854726987, 163.24926489787356, 166.91962678135093, 10.698333578589986, 10.32737472853184, 9.48427024676383, 8.108177535762943, 6.590389629228216,
        4.711191492234904, 0.4039653739942366, 0.10128222123277991, 0.11568386106996809, 0.15302248884167347, 0.24634759450274993, 0.4953207319823446, 1.1434644664206826, 2.726960274649534, 6.2448330383957025,
        13.215325739845959, 25.45908920344341, 44.42068030559957, 69.69578487617349, 98.12644374066689, 125.15370498650088, 146.5666522672027, 157.08545854726987, 163.24926489787356, 166.91962678135093,
        16.331616980132708, 16.2816187924294, 15.653160227258617, 14.213640373340958, 11.662703717130068, 9.705087402075963, 8.200616727835772, 3.3176965813710764, 0.11469487506265916, 0.15069414077817297,
        0.24258291762508827, 0.49130282021277216, 1.1406003241778333, 2.7259149970434278, 6.2447730704229665, 13.215345175773324, 25.459082739132622, 44.420680306012656, 69.69578487617345, 98.12644374066689,
        125.15370498650088, 146.5666522672027, 157.08545854726987, 163.24926489787356, 166.91962678135093, 23.481487327983082, 23.206062436397488, 22.918695442396743, 22.970287541155542, 20.991809594788613,
        18.48065695267621, 15.601163492247377, 13.858408735230359, 8.577385931656302, 0.38583822859595074, 0.24488446847817166, 0.49177168281266675, 1.140183662680895, 2.725477559673644, 6.245339131342064,
        13.216478077860787, 25.459707685937722, 44.4207337849746, 69.69579521140162, 98.12644374137247, 125.15370498650093, 146.5666522672027, 157.08545854726987, 163.24926489787356, 166.91962678135093,
        28.740800927491716, 28.951160308012756, 28.164891472113304, 27.1489510701194, 26.403170046641872, 24.978109219450484, 23.07312622560007, 19.162378797974206, 17.2370555625705, 14.736940496503482,
        6.110344968738392, 0.5580082092037475, 1.1503599630002215, 2.7341389162490315, 6.253961797542729, 13.224974390730106, 25.465934094913436, 44.42395611195471, 69.69681191158445, 98.1267056161721,
        125.1535970018087, 146.5666522675994, 157.08545854726984, 163.24926489787356, 166.91962678135093, 27.031362294451164, 26.872393309586293, 26.967343937882568, 27.85428884819306, 30.026506461413458,
        29.239951760548976, 30.599330221070126, 27.743480451561886, 30.593549032942917, 21.795644977721008, 21.209508998516313, 11.983946496341211, 2.5587456887185858, 2.8005587931760463, 6.2967962432475115,
        13.260393098417511, 25.49369402921792, 44.444466733651154, 69.708466242764, 98.13097162324809, 125.15414835708138, 146.56688611206607, 157.0855075170337, 163.24926489799347, 166.91962678135093,
        26.10586687205604, 25.998788853777672, 25.84032236823748, 25.532102686338096, 24.558075603567485, 25.365729409017653, 23.759936928144057, 21.136915386176153, 20.054150238569484, 16.639875021662554,
        16.976488126276394, 19.244091044803206, 13.396873984949618, 6.058962687871597, 7.127491592940156, 13.398833312962196, 25.593290874913123, 44.51738467096208, 69.75609059831251, 98.15661095263073,
        125.16490194362778, 146.56949061476624, 157.08587856653787, 163.24926293212258, 166.9196280587915, 14.008033090582114, 13.991584735891328, 13.964091872380603, 13.933621473457356, 13.851575082067754,
        13.732947204113366, 13.509852747794762, 13.10085800028986, 12.534469534792995, 11.744423418394678, 10.607641570270964, 9.681199412212742, 18.381238880766947, 19.48176181855761, 10.378315409825415,
        15.885132412601978, 25.972078812092924, 44.76434442579678, 69.91436508535106, 98.24520082294659, 125.20641723721673, 146.58369298255076, 157.08952873210094, 163.25012994814753, 166.91973624874197,
        8.959843595492705, 8.957794737782088, 8.952595599239187, 8.948471584647185, 8.914966204531044, 8.687015271899739, 19.646330079730344, 17.919839391401666, 16.417820207324027, 12.728181052994127,
        9.588715840547682, 10.697891156789236, 5.344834575931454, 6.651759342308334, 10.202102104864665, 17.320156763833268, 27.326958906663766, 45.594918810925954, 70.43466166836136, 98.53243072145001,
        125.34204050587373, 146.63288965924895, 157.1041452180544, 163.25444000873273, 166.920934767706]
    noise_x2:
      episodes: 32
      velocity_rmse_mm_s: [532.1746355651703, 587.6719979037772, 603.3232695559394, 530.0572368316856, 378.62451853579455, 231.75781218291166, 196.76672287820313, 104.72572733313534, 34.75618760285429,
        16.01887639059983, 15.499563893981605, 14.96731045506053, 14.145731783466692, 12.9115020534283, 11.207279535876328, 9.118042667539422, 6.916665039442202, 4.937783972016876, 3.3946095753847154, 2.32552392399986,
        1.6566260911816024, 1.2929545384549626, 1.1283353775810956, 1.0673888093446822, 1.0471293831399688, 344.4840902712867, 354.28580445411836, 379.79794580541045, 409.33329439502273, 380.8493623674936,
        211.89798652585162, 165.28456457156412, 100.72211631216209, 35.07966090638615, 16.019096919699965, 15.4995812811291, 14.967310454888874, 14.145731783466692, 12.9115020534283, 11.207279535876328,
        9.118042667539422, 6.916665039442202, 4.937783972016876, 3.3946095753847154, 2.32552392399986, 1.6566260911816024, 1.2929545384549626, 1.1283353775810956, 1.0673888093446822, 1.0471293831399688,
        214.28517919006873, 213.15136284470225, 202.1755388624626, 187.17937739956565, 125.07132064083123, 45.907308301421594, 81.32308644087722, 74.30583706037467, 25.722290971364234, 16.036515322128075,
        15.497682400640832, 14.967241336088236, 14.145729094801805, 12.911502053371306, 11.207279535876326, 9.118042667539422, 6.916665039442202, 4.937783972016876, 3.3946095753847154, 2.32552392399986,
        1.6566260911816024, 1.2929545384549626, 1.1283353775810956, 1.0673888093446822, 1.0471293831399688, 175.74182611698973, 173.0081573472067, 162.55294993219482, 156.89026107074582, 147.63141171756612,
        90.30281572530247, 18.616826023019044, 17.73026861501472, 16.65324362707906, 15.834489949430187, 15.484409935092724, 14.96424891987705, 14.145341660910962, 12.911418830807829, 11.207279501171595,
        9.118042667495434, 6.9166650394422, 4.937783972016876, 3.3946095753847154, 2.32552392399986, 1.6566260911816024, 1.2929545384549626, 1.1283353775810956, 1.0673888093446822, 1.0471293831399688, 145.37307480388162,
        144.75663319518029, 144.99480241000717, 142.86484850735647, 134.7146373730452, 122.08148516830825, 90.78873834119786, 16.901946506853346, 16.106856500703863, 15.813763731326826, 15.478606430227437,
        14.96058369126316, 14.143191194534843, 12.910713565893673, 11.207160674887128, 9.118054100709882, 6.91666475133531, 4.937783971976772, 3.394609575384714, 2.32552392399986, 1.6566260911816024, 1.2929545384549626,
        1.1283353775810956, 1.0673888093446822, 1.0471293831399688, 120.78923147288228, 121.04438346273999, 120.61653626640332, 119.74146336018828, 117.99981657086877, 111.56544122726707, 103.97321019952894,
        80.66309266323117, 23.433108253878206, 16.04874901508272, 15.540925520771037, 14.979550882396204, 14.147527518164456, 12.91070632975257, 11.2065390162191, 9.117808346981647, 6.916589242374729, 4.93780622125094,
        3.3946152475848392, 2.3255239239765713, 1.6566260911816026, 1.2929545384549626, 1.1283353775810956, 1.0673888093446822, 1.0471293831399688, 94.43876409658668, 93.94541114499268, 92.26817389049175,
        91.52150184364714, 90.8390145031482, 89.48457212075519, 85.01085046497977, 78.07452013467312, 57.63135372215568, 28.687444905121744, 16.680838826539095, 15.070867105411182, 14.17504499452313, 12.920048736867797,
        11.20870798629495, 9.117673189002684, 6.916195641902713, 4.937670037385189, 3.394597436169309, 2.325504862372241, 1.656626591346725, 1.2929545384466816, 1.1283353775810958, 1.0673888093446822, 1.0471293831399688,
        65.25697126033852, 65.20760789159395, 65.0984049886439, 64.80130669147675, 64.2202482311931, 62.84419534119785, 60.195195558108914, 56.129155042595265, 48.533349336922406, 33.465527417135085, 21.752744107851516,
        15.882877266895262, 14.264755056688955, 12.94975713623472, 11.21943476196875, 9.120868877026107, 6.916694012558364, 4.937485426467115, 3.394432811421971, 2.325456844261727, 1.6566157209665866, 1.2929144362816838,
        1.1283376884247265, 1.067388809343009, 1.0471293831399682, 32.71589834517026, 31.65306453539341, 31.523748466356817, 31.356772827216155, 31.11533634966674, 30.487781439057184, 30.826479770090078,
        29.368951179438795, 27.002759147198407, 24.22806266445891, 19.889849531436216, 16.40852393018835, 14.496663810603103, 13.020443896162355, 11.244877429660676, 9.129345598158556, 6.919433754768959,
        4.938181670941633, 3.39448342375101, 2.3253883318168467, 1.6565735024892705, 1.2928771234622214, 1.128333736273818, 1.0673676597255763, 1.0471260446574837, 20.189767558961115, 20.15878007901736,
        20.107089312233484, 20.03307407267731, 19.92882383292789, 19.78183171939839, 19.568494188405456, 19.25207050957343, 18.64448024569895, 17.82095422702961, 16.924359704840203, 15.73831842397152, 14.484138580283574,
        13.06655384123743, 11.273265463187151, 9.13960420434896, 6.922901353965678, 4.939337489546469, 3.394913995498301, 2.32541631684223, 1.6565680792936541, 1.292944275497588, 1.1284514203749707, 1.067404306261655,
        1.047123531771401, 17.876685432362947, 17.86379753445703, 17.841121834222044, 17.80087871386906, 17.73133079901938, 17.623211284815543, 17.444455781977585, 17.20170677316156, 16.904512857408772,
        16.52320275193188, 15.990279479462945, 15.253550133087597, 14.258711913929151, 12.94486259681939, 11.208219752427276, 9.11092395175621, 6.912233723031109, 4.935844549159651, 3.3940660523611537,
        2.3255336690288844, 1.6568866332100516, 1.2931222113332663, 1.128496828699528, 1.0674659046, 1.0471764439433446]
      force_violation_rms_kN: [6.384627768745201, 7.487244280120966, 8.04599868549431, 7.545347682398957, 6.014841556690475, 4.624860488902658, 4.166391130814423, 2.720949919101936, 1.1977640884459018,
        0.39443140826802414, 0.5579001259392903, 0.8852870265244234, 1.4297685345035125, 2.27923077968465, 3.4848074180714295, 4.9981314709531235, 6.6495878549900285, 8.229316404240453, 9.583064497100827,
        10.641994813944487, 11.353755518068791, 11.754895239944263, 11.995097781070836, 12.129331611748034, 12.206283044590885, 3.8980877493640307, 4.210826487035771, 4.742276363974341, 5.708200127921011,
        5.974143347945616, 4.198737716740331, 3.640553461582146, 2.619935066238921, 1.2065961043626712, 0.3944519164992908, 0.5578995956233899, 0.8852870265292794, 1.4297685345035125, 2.27923077968465,
        3.4848074180714295, 4.9981314709531235, 6.6495878549900285, 8.229316404240453, 9.583064497100827, 10.641994813944487, 11.353755518068791, 11.754895239944263, 11.995097781070836, 12.129331611748034,
        12.206283044590885, 3.0423670888570036, 2.9930095854894048, 2.763714332172634, 2.4179005294423486, 1.4281075230011153, 1.0740988820790733, 2.3074674751578597, 2.141082727586868, 0.7610479395903688,
        0.38733431263341245, 0.557869860561619, 0.8852875970484803, 1.429768471352091, 2.279230779694978, 3.48480741807143, 4.9981314709531235, 6.6495878549900285, 8.229316404240453, 9.583064497100827,
        10.641994813944487, 11.353755518068791, 11.754895239944263, 11.995097781070836, 12.129331611748034, 12.206283044590885, 3.223293086309658, 3.136184562828582, 2.9320733671046613, 2.7531266747021794,
        2.5828221910114455, 1.3719094818283928, 0.25552577620578093, 0.2836957264034987, 0.31662556282913196, 0.3676497162942576, 0.5578126840109223, 0.8850799728107277, 1.4297749639979147, 2.2792312442242353,
        3.4848072615990007, 4.998131470975256, 6.649587854990029, 8.229316404240453, 9.583064497100827, 10.641994813944487, 11.353755518068791, 11.754895239944263, 11.995097781070836, 12.129331611748034,
        12.206283044590885, 3.996670717994189, 3.9327292347695977, 3.962045871037143, 3.8625715282656543, 3.516157918226628, 2.9721109476675136, 2.084975584721143, 0.2694595816741608, 0.290224972956901,
        0.3694230053829346, 0.5588096175634517, 0.8855305925236342, 1.4299520612337835, 2.2793035842778253, 3.4848245160127114, 4.99813214944439, 6.6495878242323005, 8.22931640427012, 9.583064497100827,
        10.641994813944487, 11.353755518068791, 11.754895239944263, 11.995097781070836, 12.129331611748034, 12.206283044590885, 5.009036356728428, 5.050386959644926, 5.012009147117909, 4.94264343976698,
        4.828692467558332, 4.4837603818905, 4.201703220802077, 3.3280639323355907, 0.7604480159467099, 0.3940419577058863, 0.5651721441091795, 0.8881554815625168, 1.4311058534299794, 2.2799022085777083,
        3.4851337514568583, 4.998259578357929, 6.649619698360068, 8.229318457292909, 9.583064502321909, 10.641994813967663, 11.353755518068791, 11.754895239944263, 11.995097781070836, 12.129331611748034,
        12.206283044590885, 6.239671554562314, 6.2141941587031475, 6.090649334464366, 6.057627040340607, 6.0240086633681535, 5.933002813757263, 5.610749840397916, 5.136609726010425, 3.7752782598778976,
        1.8999130013498988, 0.8211453120575276, 0.9038328698662077, 1.436194816198505, 2.2824079306080005, 3.486588402625122, 4.999055143464584, 6.650015525683372, 8.229466917881105, 9.583098200176856,
        10.64199768241942, 11.353755577683334, 11.754895239952585, 11.995097781070836, 12.129331611748034, 12.206283044590885, 6.560212884080706, 6.5526259458469, 6.5358615509007105, 6.50056870239172, 6.448263847633128,
        6.34442039807301, 6.061800014482009, 5.59235520906978, 4.92094013385086, 3.3139955384739794, 1.8369606388408453, 1.1624094513517542, 1.465121289470728, 2.292359839874982, 3.4919150357288964, 5.002028592219716,
        6.651681940984533, 8.230340936472835, 9.583483049028334, 10.642118748294266, 11.35377352721992, 11.7548953298462, 11.995097788665992, 12.129331611750809, 12.206283044590887, 4.637135680272608, 4.386633718137482,
        4.366958449367479, 4.332162494430413, 4.277353492559334, 4.168354913831704, 4.245791988050842, 3.856693912302376, 3.402153119192677, 2.877976665142216, 2.057264873325405, 1.50811540677238, 1.6080669896311732,
        2.338542010582463, 3.5118747050827506, 5.012309967634291, 6.657342131241722, 8.233425023656501, 9.585036278224443, 10.642802789041731, 11.353981332605542, 11.754944105462178, 11.99510376955885,
        12.129331842076482, 12.206283103891188, 2.103613550001574, 2.101100645061763, 2.099505672573984, 2.0978430514139044, 2.092053449329299, 2.07129147419766, 2.0492393479984163, 1.9965971441288428,
        1.9241514653450456, 1.8316519468596952, 1.7295501656078929, 1.6556621170630996, 1.840849572389822, 2.487345454099744, 3.5849667044300255, 5.048996658031123, 6.676464747372657, 8.243582551607076,
        9.59016344299192, 10.64516354143464, 11.35481571943046, 11.755202725972445, 11.99517753618068, 12.129350787270436, 12.206285205930655, 2.104755634895014, 2.1035754708260455, 2.103024551710772, 2.1007650958002317,
        2.0962659742859078, 2.091630201119335, 2.079480467134734, 2.0685888975607942, 2.0612711420949354, 2.057114144602332, 2.0740639320868453, 2.151079641710975, 2.362461893408395, 2.8723312072277634,
        3.8167158804213877, 5.175156945431526, 6.7422277207499395, 8.277613881732242, 9.606932273228823, 10.65281796787622, 11.357537065069566, 11.756088989264423, 11.995465313586962, 12.12941976662755,
        12.206302808422354]
      total_cost: [72064.08932296428, 91230.63957618435, 92346.53228495365, 79935.63026036792, 37333.0521910372, 16276.862602765033, 13510.542240941411, 5786.644548446818, 420.91968829395887, 88.25424257998255,
        83.57130076206269, 77.5453414849309, 68.5760516534453, 56.73008878728704, 44.287449498560306, 36.18366208321467, 37.7197872326848, 51.359729520927814, 75.72521053210727, 105.9234155822675, 129.78742575367215,
        141.222401889277, 148.2911324519735, 152.44736238076635, 154.9049510669444, 35395.559799121234, 35779.83197105801, 35816.184530084145, 36108.51224513901, 34475.85215985425, 16652.413368110545, 10581.635810601454,
        4400.820002928359, 431.68205276346623, 88.2560237616915, 83.57132076227008, 77.54534148448374, 68.57605165344535, 56.73008878728704, 44.287449498560306, 36.18366208321467, 37.7197872326848, 51.359729520927814,
        75.72521053210727, 105.9234155822675, 129.78742575367215, 141.222401889277, 148.2911324519735, 152.44736238076635, 154.9049510669444, 11095.415600246808, 11183.07452711054, 10469.001479953902, 9837.545097105949,
        4875.527637921165, 737.8396607018171, 2232.673712798464, 1862.968875414427, 211.44213266646452, 88.37259011013143, 83.56703678265124, 77.54519837772672, 68.5760671477905, 56.73008878715773, 44.287449498560306,
        36.18366208321467, 37.7197872326848, 51.359729520927814, 75.72521053210727, 105.9234155822675, 129.78742575367215, 141.222401889277, 148.2911324519735, 152.44736238076635, 154.9049510669444, 8157.25860959352,
        7968.308425182985, 7288.587161178089, 6596.192563909544, 6005.053408803746, 2499.9269155646575, 113.20078860146957, 102.71672144290643, 93.41850373529479, 87.42757174171904, 83.53500351190158, 77.54052491038128,
        68.57576155239298, 56.730015330655526, 44.287449765558435, 36.1836620831736, 37.719787232684794, 51.359729520927814, 75.72521053210727, 105.9234155822675, 129.78742575367215, 141.222401889277, 148.2911324519735,
        152.44736238076635, 154.9049510669444, 5438.011338605487, 5410.695416151589, 5497.1707550772635, 5400.140272761255, 5040.248115619088, 4321.120708345703, 2457.7122206286554, 95.66323857513623, 90.04969780731933,
        87.34455556640401, 83.53015345094207, 77.54231683647815, 68.5763124077747, 56.730324402274704, 44.287501195628785, 36.18367899236512, 37.7197861825451, 51.35972952131403, 75.72521053210725, 105.9234155822675,
        129.78742575367215, 141.222401889277, 148.2911324519735, 152.44736238076635, 154.9049510669444, 3800.405132268246, 3846.3979679605263, 3822.555597424726, 3765.101781777612, 3660.443298584166, 3409.0231212644426,
        2949.0946706267955, 2271.6834849760367, 145.8255760984904, 88.4294160854172, 83.80651783918185, 77.63400675690033, 68.60498538287094, 56.73866706284303, 44.28989609840811, 36.18461417381223, 37.72016279261283,
        51.359795452629456, 75.72520662641072, 105.92341558307429, 129.78742575367215, 141.222401889277, 148.2911324519735, 152.44736238076635, 154.9049510669444, 2483.6280553746265, 2475.2871007564263,
        2440.661434821826, 2424.182547921125, 2426.5964801147657, 2425.720237270259, 2386.5591802049908, 2151.2072774177623, 1433.2285353427492, 287.8332673530364, 93.04363050294809, 78.10039152493509,
        68.73455515114442, 56.78549820097089, 44.305995165771385, 36.191521975327625, 37.72488689831787, 51.36276666971761, 75.72620794892043, 105.92353597529934, 129.78743175919826, 141.22240188952173,
        148.29113245197345, 152.44736238076635, 154.9049510669444, 1531.799860300874, 1525.8647142861287, 1516.1545168602377, 1499.8206942288919, 1473.434123201908, 1417.8296963776772, 1367.2534856546654,
        1230.7450966054464, 974.3347986411158, 467.93011369523816, 141.1048457798013, 83.7187279179102, 69.26415793450023, 56.94735127339218, 44.365645335166164, 36.21959830676412, 37.74547911383809, 51.38000240535167,
        75.73780822989407, 105.92845495448117, 129.7882035071134, 141.22237285161577, 148.2911331438205, 152.44736238085264, 154.90495106694442, 336.4091340368726, 310.38653404907546, 308.2268507801915,
        305.32153532716995, 301.0234533104359, 289.76780635111123, 307.5223933630732, 266.39214381532094, 220.15874428090174, 168.24799941597462, 119.77157587250365, 86.89122156862358, 70.830388552241,
        57.43526189892437, 44.55167385649521, 36.308956688861024, 37.81419712002825, 51.440530505052976, 75.78429918206297, 105.95649524805808, 129.79695411144021, 141.22426563895456, 148.29135255590884,
        152.44737457917208, 154.90494720634854, 128.87214296024425, 128.15484706743487, 126.9994093504983, 125.74607194748134, 124.35714386911653, 122.78317354322688, 120.72433752726383, 117.91078137020072,
        113.15534501146065, 105.91001660215555, 96.39430030473795, 83.89566494961124, 71.26038554826762, 58.04083931605174, 44.95344085259647, 36.57003088731528, 38.03495800832844, 51.63690189413458, 75.93668104857066,
        106.05243630550488, 129.8322911182626, 141.2346426977775, 148.2942495974576, 152.44807389923568, 154.90497326731335, 111.38948000212628, 111.10430474838057, 110.60435821251022, 109.72640326070788,
        108.26029193303087, 106.53121714124265, 104.23859334920347, 101.49612707692226, 98.22878400310093, 94.11565854521045, 88.63829365342765, 81.09163336930906, 70.74214539266144, 58.26845654411405,
        45.495168702244875, 37.27314733039994, 38.760731371600016, 52.29076357420875, 76.43324133754415, 106.36233841073116, 129.94693788655772, 141.26981113510473, 148.3053402598631, 152.45098320564836,
        154.90574505617164]
      velocity_term: [72042.00261239582, 91201.93613735514, 92308.67886321525, 79898.29298179134, 37312.21742216281, 16270.903084042788, 13507.858437961064, 5785.242291413658, 420.5505219957522, 88.12550238561091,
        83.36005955313658, 77.10239508488233, 67.51636812857146, 54.12221305167242, 38.18662605195983, 23.064214419902598, 12.005198348299453, 5.585097398255718, 2.4320246497015887, 1.0528299369840763,
        0.500887408197003, 0.30014629916447016, 0.2335994080080932, 0.21378449608401745, 0.20842674183397794, 35384.53075832375, 35767.4590885063, 35798.98547482565, 36089.76328292292, 34456.352120611664,
        16648.134696517518, 10578.955203466614, 4399.573737722501, 431.3067825513823, 88.12729228881213, 83.36007978049476, 77.10239508443188, 67.51636812857146, 54.12221305167242, 38.18662605195983, 23.064214419902598,
        12.005198348299453, 5.585097398255718, 2.4320246497015887, 1.0528299369840763, 0.500887408197003, 0.30014629916447016, 0.2335994080080932, 0.21378449608401745, 0.20842674183397794, 11087.235301032279,
        11174.917401436353, 10461.245308052326, 9830.056321881857, 4869.040863367521, 737.3099655710437, 2231.7823269913647, 1862.1865842896118, 211.22617721768393, 88.24478429001488, 83.35584311368515,
        77.1022524259131, 67.51638392543303, 54.12221305151955, 38.18662605195983, 23.064214419902598, 12.005198348299453, 5.585097398255718, 2.4320246497015887, 1.0528299369840763, 0.500887408197003, 0.30014629916447016,
        0.2335994080080932, 0.21378449608401745, 0.20842674183397794, 8147.846273832147, 7959.021998951446, 7279.785605566862, 6588.3430628248, 5997.614569034496, 2495.366620201814, 113.12070473428504,
        102.63162281203057, 93.32257087909888, 87.30146089315555, 83.32406010850619, 77.09762682043237, 67.5160635097027, 54.122134780583806, 38.18662667035423, 23.064214419733368, 12.005198348299446, 5.585097398255718,
        2.4320246497015887, 1.0528299369840763, 0.500887408197003, 0.30014629916447016, 0.2335994080080932, 0.21378449608401745, 0.20842674183397794, 5424.709729112602, 5397.55306235598, 5484.357949499803,
        5387.568301917278, 5028.357442534772, 4310.958115078108, 2450.940042111772, 95.57518447038122, 89.95446368316613, 87.2181529069818, 83.31900972923661, 77.0992030878574, 67.51634538013288, 54.1222135113461,
        38.18658011130336, 23.064214427970736, 12.005197584314553, 5.585097398171196, 2.432024649701588, 1.0528299369840763, 0.500887408197003, 0.30014629916447016, 0.2335994080080932, 0.21378449608401745,
        0.20842674183397794, 3784.107952322629, 3830.360916543907, 3806.557907899341, 3749.2592832456253, 3644.8104249253142, 3393.858550771444, 2934.601111682906, 2261.1445885892317, 145.14934888753857,
        88.2968977861805, 83.59302356260235, 77.18940487064793, 67.54366319490099, 54.129162161627015, 38.18768256143455, 23.064232600353776, 12.00518931814994, 5.585114994795789, 2.432032411682942, 1.0528299369635121,
        0.5008874081970031, 0.30014629916447016, 0.2335994080080932, 0.21378449608401745, 0.20842674183397794, 2464.2389282004947, 2455.5356039468625, 2421.3442051155544, 2404.9297543192897, 2407.288803986348,
        2406.3691225506964, 2367.758793185538, 2134.0894496479277, 1422.36389847273, 285.2075819187865, 92.49460952494563, 77.64734220615509, 67.66771560123154, 54.17083661150703, 38.19856325128252, 23.065930753574804,
        12.00514678848989, 5.58506514761316, 2.432034823273652, 1.052807107752583, 0.5008881510992957, 0.30014629916089847, 0.23359940800809342, 0.21378449608401745, 0.20842674183397794, 1513.0462882699294,
        1507.163331615553, 1497.5469071474552, 1481.3974579050257, 1455.2991142657472, 1400.3355798825341, 1350.8110238558525, 1215.4780006589112, 962.5678693725827, 462.1283535562268, 138.79421733598014,
        82.93076355626887, 68.16916993791298, 54.313163475376236, 38.240251884322426, 23.07588961246913, 12.007085057893283, 5.585154152365521, 2.4319479525148138, 1.0527610423762754, 0.5008995880933937,
        0.3001081714540135, 0.23360205809537896, 0.21378449608341393, 0.20842674183397802, 329.21133845942774, 303.61081312364735, 301.4858782162484, 298.6371939606311, 294.4282178345485, 283.38117870713904,
        300.9128068018663, 260.57974506912393, 215.24759090037685, 164.41974766082143, 117.33018969918454, 85.74220351202867, 69.57361623650594, 54.71574111672956, 38.36073558695272, 23.104269944398517,
        12.014094710940329, 5.5868270983264, 2.4321990718045225, 1.0527907538598, 0.5008364426685249, 0.30006428176626543, 0.23358069481403299, 0.2137825904824491, 0.20842232291353494, 126.51070949127138,
        125.7968205916163, 124.64709064873358, 123.4042440046335, 122.03465180088482, 120.49548377525693, 118.4873645686091, 115.75806154014194, 111.12131495775529, 104.04355468957952, 94.79460559806053,
        82.52386170374693, 69.58379550082284, 54.979676112045155, 38.50682318131866, 23.146868554242552, 12.027370253839498, 5.590781367462741, 2.433363692837625, 1.0530518838603087, 0.5009173172185383,
        0.3001535047129323, 0.23367762755601246, 0.2137930414895357, 0.20840063365870282, 108.84986477150291, 108.56677511613454, 108.07025433843698, 107.19853548646064, 105.74321370182685, 104.03131558295371,
        101.76904697765765, 99.05714683047984, 95.81690825341096, 91.71827334736477, 86.21990008021076, 78.56039242186326, 67.80523522207758, 54.04776881213037, 38.05757954777166, 23.014282040390334, 12.005898615136811,
        5.591418681008843, 2.4349986382146978, 1.0538425654744488, 0.5012883087036877, 0.30023455476373806, 0.23370150999688208, 0.21381152617058968, 0.20844964810744984]
      force_term: [22.08178930863074, 28.69884324092702, 37.853421738457314, 37.33727857660011, 20.83476887438162, 5.959518722236262, 2.683802980346288, 1.4022570331577937, 0.36916629820664504, 0.12556438136352116,
        0.20807825346052314, 0.4398088498477707, 1.059683524873836, 2.607875735614602, 6.100823446600488, 13.119447663312057, 25.714588884385343, 45.77463212267202, 73.29318588240562, 104.87058564528338,
        129.28653834547524, 140.9222555901126, 148.05753304396544, 152.2335778846823, 154.69652432511032, 10.982831273547921, 12.36144661761528, 17.181916217754416, 18.733337216078482, 19.50003924257132,
        4.278671593022605, 2.6806071348321745, 1.246265205856982, 0.3752702120838801, 0.12555565987124723, 0.20807802630963634, 0.4398088498510903, 1.0596835248738363, 2.607875735614602, 6.100823446600488,
        13.119447663312057, 25.714588884385343, 45.77463212267202, 73.29318588240562, 104.87058564528338, 129.28653834547524, 140.9222555901126, 148.05753304396544, 152.2335778846823, 154.69652432511032,
        8.078668439256667, 8.073663597770869, 7.7049229177169245, 7.459416247121974, 6.4617810409804335, 0.5296951307731146, 0.8913858070996418, 0.7822911248150871, 0.2159554487805493, 0.12462677637285405,
        0.20803071350051752, 0.4398084016128535, 1.0596832223575192, 2.607875735638171, 6.100823446600487, 13.119447663312057, 25.714588884385343, 45.77463212267202, 73.29318588240562, 104.87058564528338,
        129.28653834547524, 140.9222555901126, 148.05753304396544, 152.2335778846823, 154.69652432511032, 9.243649222240265, 9.125691113198458, 8.663439554652472, 7.733745618288563, 7.361987016336699, 4.526200239067688,
        0.07688530014256507, 0.08190659818942458, 0.09274733122139628, 0.12293180481981487, 0.20778044792972233, 0.43976053974807905, 1.059698042690345, 2.6078805500717204, 6.1008230952041975, 13.119447663440207,
        25.71458888438535, 45.77463212267202, 73.29318588240562, 104.87058564528338, 129.28653834547524, 140.9222555901126, 148.05753304396544, 152.2335778846823, 154.69652432511032, 13.080213772052174,
        12.9244563069765, 12.619790361080014, 12.396076190375256, 11.743750054713713, 10.044825940996208, 6.715732983887053, 0.08486207206864128, 0.09204859917864622, 0.12322361567858722, 0.20798076623987413,
        0.43997619841990443, 1.0599670276417883, 2.608110890928569, 6.100921084325444, 13.119464564394377, 25.714588598230552, 45.77463212314283, 73.29318588240562, 104.87058564528338, 129.28653834547524,
        140.9222555901126, 148.05753304396544, 152.2335778846823, 154.69652432511032, 16.123935479702844, 15.877805967142566, 15.841698909048443, 15.692268549306677, 15.496659560616715, 15.047765038853553,
        14.419173931756912, 10.535603446867448, 0.6729955666912114, 0.12933925549307151, 0.21033132111392797, 0.44146433605155816, 1.061322187969935, 2.6095049012159923, 6.102213536973538, 13.120381573458438,
        25.714973474462894, 45.77468045783368, 73.29317421472778, 104.8705856461108, 129.2865383454752, 140.9222555901126, 148.05753304396544, 152.2335778846823, 154.69652432511032, 19.340186308631825,
        19.703526552993715, 19.273178352055346, 19.212705310930467, 19.269890666140466, 19.31712229666967, 18.782296416471972, 17.106993795760985, 10.86134393008339, 2.622440366752349, 0.5458386969434127,
        0.44991176857924614, 1.0668395499129006, 2.614661589463903, 6.107431914488868, 13.125591221752822, 25.719740109827992, 45.77770152210446, 73.29417312564678, 104.87072886754677, 129.28654360809892,
        140.92225559036083, 148.05753304396544, 152.2335778846823, 154.69652432511032, 18.75017159568962, 18.697982235319454, 18.60421297365294, 18.41983958473599, 18.131615885128497, 17.490727124210377,
        16.439087068792066, 15.263735731482496, 11.763597712029549, 5.798487887702389, 2.3074067943365537, 0.7848141600285186, 1.0949879965872467, 2.6341877980159887, 6.125393450843791, 13.143708694294984,
        25.738394055944813, 45.79484825298611, 73.30586027737925, 104.87569391210486, 129.28730391902005, 140.92226468016176, 148.05753108572512, 152.2335778847692, 154.69652432511035, 7.194449753033679,
        6.772364319627817, 6.737630317953883, 6.681013358019497, 6.591921584052841, 6.383320765665209, 6.60627266937243, 5.809091867890041, 4.907853486121641, 3.824989750977855, 2.4381645238345784, 1.1458582992642643,
        1.2567723157350983, 2.719520782194783, 6.190938269542512, 13.204686744462498, 25.80010240908793, 45.853703406726595, 73.35210011025846, 104.90370449419827, 129.29611766877173, 140.92420135718828,
        148.05777186109484, 152.23359198868965, 154.6965248834349, 2.3580804646810467, 2.354673471526761, 2.348969291260935, 2.338485696858629, 2.3191605117285077, 2.284375876135422, 2.233693840081786,
        2.149474762561404, 2.030795064057392, 1.8632402630914884, 1.5964961396354311, 1.36865621665991, 1.6765900474448088, 3.0611632040066077, 6.446617671277836, 13.423162333072746, 26.00758775448895,
        46.046120526671785, 73.50331735573309, 104.99938442164462, 129.3313738010441, 140.93448919306454, 148.06057196990153, 152.23428085774603, 154.69657263365465, 2.536342979314455, 2.534257380937131,
        2.5308350456213917, 2.5246023614990802, 2.513816227028659, 2.4966531175405646, 2.4663113818978584, 2.4357619148255414, 2.4086739054276607, 2.3941964223355066, 2.4152242020201133, 2.528106544236143,
        2.9369101705837752, 4.220687731983701, 7.437589154473212, 14.258865290009581, 26.754832756463184, 46.69934489319991, 73.99824269932942, 105.30849584525676, 129.44564957785403, 140.96957658034094,
        148.07163874986614, 152.23717167947777, 154.69729540806412]
    disturbances:
      episodes: 32
      velocity_rmse_mm_s: [564.5248880250518, 582.752586684577, 560.1646283793539, 485.66821517233836, 273.9592011650593, 227.8857140013419, 194.5666809456672, 105.95082718945216, 34.14283659698558, 16.0211703887705,
        15.65198829519566, 15.1840126643156, 14.434606930521625, 13.293254681447236, 11.70428060510165, 9.744108452675832, 7.674554214682786, 5.8259114392733435, 4.416282637598084, 3.4835498680553045, 2.9415763698005626,
        2.6706110325595014, 2.5572726495876856, 2.5168547888075867, 2.5051473896583696, 368.8109764660986, 378.2029010960833, 354.9794673952239, 378.69308131523934, 284.9111188296463, 195.56053837045636,
        161.39781336613845, 103.76905825580215, 34.61487416390234, 16.020268101697923, 15.651958067798539, 15.184012664277596, 14.434606930521623, 13.293254681447236, 11.70428060510165, 9.744108452675832,
        7.674554214682786, 5.8259114392733435, 4.416282637598084, 3.4835498680553045, 2.9415763698005626, 2.6706110325595014, 2.5572726495876856, 2.5168547888075867, 2.5051473896583696, 230.52711969434083,
        229.34549409663197, 214.70618250365703, 193.84860463547957, 114.17899403728397, 61.59821158433637, 84.04661211946728, 76.24327310612928, 29.071568723709817, 15.984736035596828, 15.650990288324996,
        15.183990985420012, 14.43459083473381, 13.293254681445514, 11.704280605101651, 9.744108452675832, 7.674554214682786, 5.8259114392733435, 4.416282637598084, 3.4835498680553045, 2.9415763698005626,
        2.6706110325595014, 2.5572726495876856, 2.5168547888075867, 2.5051473896583696, 194.17499546858525, 192.4505942539075, 188.81939197837355, 173.58077062531208, 155.7382414112047, 83.20375085231358,
        18.678357924915876, 17.677549973544586, 16.618410875361757, 15.93668107113193, 15.646304269260664, 15.183124404299123, 14.434537845307512, 13.29323026613589, 11.704287642759818, 9.744108452659669,
        7.674554214682787, 5.8259114392733435, 4.416282637598084, 3.4835498680553045, 2.9415763698005626, 2.6706110325595014, 2.5572726495876856, 2.5168547888075867, 2.5051473896583696, 159.0287979153909,
        160.5093600984629, 160.13200189399794, 157.3402924921012, 150.80466265696407, 126.48136414099254, 96.45184026897618, 16.999878870917545, 16.22432179359474, 15.956208043559055, 15.656230261793594,
        15.186491251247105, 14.43537875977872, 13.293461402762519, 11.704323915682867, 9.744118089860159, 7.674549094557514, 5.825911439247417, 4.4162826375980835, 3.4835498680553045, 2.9415763698005626,
        2.6706110325595014, 2.5572726495876856, 2.5168547888075867, 2.5051473896583696, 129.44654921086487, 129.54104990423153, 130.32255601171963, 129.489186814094, 128.9835011897619, 125.2389646723643,
        114.1995348021258, 89.31471092290106, 25.432780614305027, 16.242296624953113, 15.736592463177962, 15.214515144705317, 14.445090761979397, 13.296533424897197, 11.70516497782983, 9.744277269409434,
        7.674594538164184, 5.825910507924978, 4.416279761860513, 3.4835498680401904, 2.9415763698005626, 2.6706110325595014, 2.5572726495876856, 2.5168547888075867, 2.5051473896583696, 103.34648471274402,
        102.24209446945815, 101.91342304214889, 101.53275187350779, 102.22228964373889, 102.28782966771467, 97.78621120918902, 85.65914207102283, 66.46212238158732, 35.68875069193759, 16.902426975639383,
        15.337665181190879, 14.484119731157525, 13.311060017877276, 11.710283262563141, 9.745975976412184, 7.6750230986720815, 5.826002223577029, 4.416329309925962, 3.483544239608164, 2.9415730135571048,
        2.670611032555289, 2.5572726495876847, 2.5168547888075867, 2.5051473896583696, 70.97126143193856, 71.22001044551068, 71.15803907194785, 69.52165234198948, 69.11645709947761, 70.48978343318463, 68.1052299883052,
        65.49615375858038, 57.64222450990806, 39.04188392332826, 25.21709252665506, 16.447863320465682, 14.61873905450971, 13.358495467446353, 11.728386258235677, 9.752594492470841, 7.67731828466016, 5.826712324125774,
        4.416459691710263, 3.483594637638797, 2.941585119376395, 2.670622746642132, 2.5572718878873415, 2.516854788807045, 2.5051473896583705, 35.064616021558656, 35.04509424103596, 34.94104304047112, 34.80995481086835,
        34.58871552064168, 34.151129139526425, 34.40029169531436, 33.61843977132318, 32.218125577519004, 27.640279495544853, 21.85991755147471, 17.121595985225028, 15.001290241543222, 13.49032268874145,
        11.781294123703475, 9.773227173421017, 7.685010425681931, 5.8293451794068405, 4.4173793010242255, 3.4839125817247663, 2.9416234171430653, 2.6706134918249718, 2.557288401660293, 2.516854148574278,
        2.5051469318979125, 21.531179164239564, 21.512036821503564, 21.475968650600272, 21.420222371589652, 21.34316166279315, 21.227789362998255, 20.99728390953859, 20.451119353980815, 19.75247920403024,
        19.05694786039408, 17.90335755743236, 16.374276696203193, 15.061608512214004, 13.651154574257315, 11.891956850717053, 9.825411373537959, 7.7060972201939, 5.837530856290252, 4.420405367737423, 3.484993531567073,
        2.9420691488740975, 2.6708051793728105, 2.5572619320622136, 2.5168693274089264, 2.50516258818834, 18.309133906645897, 18.29761420782947, 18.27694336717006, 18.24118150324043, 18.178276876907706,
        18.076118362296853, 17.941991614191213, 17.76084878953115, 17.522658346298037, 17.185930275919155, 16.648259501328972, 15.910623031653675, 14.932600237364639, 13.635704601637656, 11.918708179542405,
        9.872004827476086, 7.741061476596214, 5.855100315233931, 4.428145676198911, 3.4882553669622807, 2.9433973119310837, 2.6713005362687405, 2.557445367046185, 2.516937929179266, 2.505189303620176]
      force_violation_rms_kN: [6.636676537566667, 7.463488739017694, 7.547822506366303, 7.001562288931221, 4.997295509053166, 4.594054873820989, 4.1379131312135256, 2.7511683415369483, 1.2146341871059183,
        0.419960047130068, 0.5949144561099919, 0.9240915213801119, 1.4775599992548185, 2.3357828776960012, 3.5471322709708137, 5.060854614038865, 6.707823337555169, 8.283242102513558, 9.635689281801206,
        10.696213686742478, 11.412680765699989, 11.822989479814893, 12.062939994556157, 12.19783305206529, 12.275903698070955, 4.046977185187389, 4.379461572048634, 4.340480130447622, 5.2423190163463556,
        4.910295759613696, 3.9517097972592574, 3.620022923938885, 2.709708758754957, 1.2248819002036375, 0.41986917513569916, 0.5949143516245172, 0.9240915213867763, 1.4775599992548183, 2.3357828776960012,
        3.5471322709708137, 5.060854614038865, 6.707823337555169, 8.283242102513558, 9.635689281801206, 10.696213686742478, 11.412680765699989, 11.822989479814893, 12.062939994556157, 12.19783305206529,
        12.275903698070955, 3.1775940592838277, 3.1306089075686594, 2.877970643566659, 2.450915625991335, 1.4720851084105884, 1.7236860213832244, 2.3729047024738366, 2.194186277870368, 0.9797691602617967,
        0.41463325543399854, 0.594900841176091, 0.9240917874326053, 1.4775595491870464, 2.335782877709042, 3.5471322709708133, 5.060854614038865, 6.707823337555169, 8.283242102513558, 9.635689281801206,
        10.696213686742478, 11.412680765699989, 11.822989479814893, 12.062939994556157, 12.19783305206529, 12.275903698070955, 3.4875772486647594, 3.4053416981103695, 3.281958158872463, 2.9658447914856407,
        2.6548854373723514, 1.2861021893690514, 0.285352467652402, 0.3164587764371202, 0.3504042267940932, 0.40689512602172684, 0.5949495320758502, 0.9241502944230636, 1.4775793400422788, 2.33578503558621,
        3.547132270845779, 5.060854614062677, 6.707823337555168, 8.283242102513558, 9.635689281801206, 10.696213686742478, 11.412680765699989, 11.822989479814893, 12.062939994556157, 12.19783305206529,
        12.275903698070955, 4.380413185943727, 4.380163457378275, 4.356084098051432, 4.210250179534236, 3.9393849155151326, 3.095817957436566, 2.3103730501627817, 0.2955600455058937, 0.3273610191217205,
        0.4089278707297467, 0.596144894350931, 0.9248039665834829, 1.47789956297392, 2.3359276276838354, 3.5471705443812356, 5.060858584851599, 6.7078232668501, 8.283242102543628, 9.635689281801207, 10.696213686742478,
        11.412680765699989, 11.822989479814893, 12.062939994556157, 12.19783305206529, 12.275903698070955, 5.476956305221152, 5.497475309056076, 5.559250943715223, 5.520935224977681, 5.461798164015402,
        5.27804628539702, 4.774485771238279, 3.730187260021187, 0.8797977980294441, 0.4349815016563767, 0.6038767874827528, 0.9279940759085602, 1.4794838031747906, 2.336810578695159, 3.5476443682981493,
        5.061044664372494, 6.707868264226234, 8.28324465604659, 9.635689250983948, 10.696213686765786, 11.412680765699989, 11.822989479814893, 12.062939994556157, 12.19783305206529, 12.275903698070955,
        6.809247585193674, 6.7068832219510295, 6.701321945185744, 6.676025799366548, 6.734750392149482, 6.800668398061395, 6.485712545519326, 5.693186497032136, 4.445493983958991, 2.4278200336130005, 0.8509413859866627,
        0.9475503797256235, 1.4860470919220032, 2.340171811873971, 3.5496235885189593, 5.062121465969252, 6.708364052357956, 8.283416907076772, 9.635721031688767, 10.696215730123447, 11.412680711174755,
        11.822989479823518, 12.062939994556157, 12.19783305206529, 12.275903698070955, 7.068003336119562, 7.104484189580041, 7.097150291939638, 6.934202372058146, 6.890065993252644, 7.097755434143526, 6.891213143159859,
        6.654770829497105, 5.985160229442124, 3.866766447439985, 2.327322144576765, 1.282214171405449, 1.5211448884178946, 2.3531999864438005, 3.556596205555842, 5.065915747701438, 6.710353075208582, 8.284382270192722,
        9.636129920571083, 10.696341575761892, 11.412700395848184, 11.822989493556394, 12.062939990018059, 12.19783305206814, 12.275903698070952, 4.9953699105383444, 4.986897185486309, 4.97862558244642,
        4.954232844756863, 4.916498887897306, 4.852132328170611, 4.896458502385107, 4.737404984998886, 4.526568821842264, 3.5683524861141724, 2.4272086100499672, 1.668695442106237, 1.6958015672517306, 2.4110719580113558,
        3.5823360816459897, 5.078915019661482, 6.716995438327236, 8.28771194777006, 9.637747912916332, 10.697040396377794, 11.412921910216452, 11.823039449896187, 12.062948232813227, 12.197833822680327,
        12.275903633028818, 2.588607614916555, 2.586471481270886, 2.580907498702092, 2.573657488192538, 2.5615997556227894, 2.5411687355634127, 2.5026868690015083, 2.436034430592403, 2.3312787997259865,
        2.2086911546629078, 2.016598752662753, 1.8022638212663544, 1.9449693852601337, 2.5804299367188217, 3.671642708181699, 5.1241447662773, 6.739326290002146, 8.298647778260904, 9.643048424518982, 10.699439942499831,
        11.413800101719021, 11.82331498582618, 12.063010981023341, 12.197847889276662, 12.275907722427595, 2.2290309638358172, 2.2283575894296734, 2.2292933598784637, 2.2259623648033813, 2.2257595452341334,
        2.2211082876543786, 2.211989495849539, 2.202481009849261, 2.196965602030064, 2.1950872031065454, 2.2182385869546515, 2.295414382660113, 2.5006191756407214, 3.006203596337421, 3.9281163874428184,
        5.261828878989838, 6.812126097231528, 8.334738153578678, 9.660315632621923, 10.707188563921193, 11.416645985292622, 11.824262602372352, 12.063270843753248, 12.197932743244904, 12.275932630246688]
      total_cost: [74018.82526927246, 77380.83194482824, 78247.9177404351, 71696.08292538948, 20521.21872712196, 15847.540010025688, 13573.454251277979, 6162.349143010506, 407.23316365820074, 87.1324963630614,
        83.09619517251329, 77.21753228210282, 68.38039132707353, 56.69054497490955, 44.43010425903333, 36.492266548981796, 38.099934757207805, 51.72322655314871, 76.10481496745669, 106.4870938529061, 130.676386089905,
        142.63927227678067, 149.87397578916904, 154.12420772319308, 156.64783128783873, 36223.21231451272, 37548.17171052135, 32290.674124763602, 32898.80868123204, 23904.50105741916, 15062.914853343624,
        10029.935816750582, 4954.838258547868, 422.4791010064659, 87.1285645145518, 83.09609996573322, 77.21753228205647, 68.3803913270735, 56.69054497490955, 44.43010425903333, 36.492266548981796, 38.099934757207805,
        51.72322655314871, 76.10481496745669, 106.4870938529061, 130.676386089905, 142.63927227678067, 149.87397578916904, 154.12420772319308, 156.64783128783873, 12325.19070057838, 11595.447651218912,
        10248.484301573688, 9213.194909511503, 3760.2010272647594, 1237.7145684963377, 2428.9086073422022, 1952.3227333381774, 312.18002003088344, 86.98296733376982, 83.09474304608608, 77.2175420883638,
        68.38035346268393, 56.69054497490046, 44.430104259033335, 36.492266548981796, 38.099934757207805, 51.72322655314871, 76.10481496745669, 106.4870938529061, 130.676386089905, 142.63927227678067, 149.87397578916904,
        154.12420772319308, 156.64783128783873, 8914.143759309618, 8800.692147202446, 8116.59641688805, 7068.064000769007, 5931.055447006901, 1757.4840918745433, 112.6879889732824, 101.46924767002592, 92.03569897477104,
        86.7923966234, 83.09185024924972, 77.21906785069017, 68.38083110134181, 56.69052715337469, 44.43009579238752, 36.49226654898309, 38.099934757207805, 51.72322655314871, 76.10481496745669, 106.4870938529061,
        130.676386089905, 142.63927227678067, 149.87397578916904, 154.12420772319308, 156.64783128783873, 5819.187307761979, 5800.577840689467, 5863.805552928267, 5703.668535605682, 4972.605481960432, 3938.4923592663995,
        2548.7673669414157, 94.79408999545575, 89.44147161606932, 86.86976387686249, 83.13790486823075, 77.24069877657908, 68.3889357619176, 56.69295826009937, 44.43055239667885, 36.49227301119683, 38.099912455220476,
        51.723226553537025, 76.10481496745666, 106.4870938529061, 130.676386089905, 142.63927227678067, 149.87397578916904, 154.12420772319308, 156.64783128783873, 3866.153351747089, 3869.587217297172,
        3859.6917494752474, 3865.877128042713, 3947.2183937581954, 3923.40618030489, 3255.5567740329925, 2347.9201644922164, 261.7341299520478, 88.03434740228323, 83.42729745801304, 77.34621888227834, 68.42875715062844,
        56.7081146391674, 44.4359913565527, 36.49414749176211, 38.10047536726905, 51.72328128087021, 76.10481855197139, 106.48709385371518, 130.67638608990507, 142.63927227678067, 149.87397578916904, 154.12420772319308,
        156.64783128783873, 2895.1463125342266, 2876.791637105982, 2855.897403306192, 2844.2636636100733, 2817.5351730348366, 2775.5049444084807, 2632.0801126389765, 2177.2835235070384, 1515.147387235902,
        433.0287269341009, 91.03519114092822, 77.85158138652402, 68.57523469570795, 56.764618045929616, 44.45843523056944, 36.5048499846687, 38.10665541754726, 51.726450636933215, 76.1058274978015, 106.48717931704498,
        130.6763835493809, 142.63927227704153, 149.87397578916898, 154.12420772319308, 156.64783128783873, 1712.8276544521746, 1715.0024655893385, 1710.6931339463895, 1692.743503423072, 1678.5337129265524,
        1651.6305698260526, 1584.6405483434105, 1419.8612083068447, 1043.7373346606275, 550.711084672956, 159.89559503569942, 84.96306530405656, 69.19239933073119, 56.96236359561679, 44.53491279261548,
        36.54201052435575, 38.13110855457409, 51.74476350957634, 76.11757631075234, 106.49211333487669, 130.67716325843114, 142.63927488008753, 149.87397564916228, 154.12420772328363, 156.64783128783864,
        351.6444537593625, 351.0403592626393, 349.2228180514708, 346.455076019621, 340.9151492890997, 327.6609803282754, 319.36825463237113, 289.5884561920333, 257.72296950678833, 185.72251934087265, 125.92040936651819,
        88.45297180259665, 71.15915698166002, 57.59076731062288, 44.78599955272289, 36.66315290773506, 38.21149939250606, 51.807449263730135, 76.16369965527572, 106.51963135735232, 130.68638374064363, 142.64125025899463,
        149.87421129056833, 154.12422885125346, 156.6478266424222, 131.2575914492301, 131.0572557618302, 130.7064792886605, 130.16502497111128, 129.50360754565102, 128.50409034242193, 126.47725587374993,
        122.09281182111604, 116.39224663178798, 109.62006516866333, 98.36875467926454, 85.08914141305858, 71.97600387137285, 58.601520202001346, 45.42050721181513, 37.037841460519004, 38.4718508886308,
        52.01168645191958, 76.31474809711155, 106.61372777184283, 130.72264406222436, 142.65243142502686, 149.8769612216729, 154.1248557691512, 156.64795167188672, 113.30637458674708, 113.02928185788178,
        112.53695026787872, 111.67945794024367, 110.19086502942632, 107.816315062899, 105.53159492341412, 103.20386881664312, 100.42251565557079, 96.60282403008995, 90.76079665742616, 82.84463408893667,
        72.38970973474866, 59.51872618416861, 46.40968340463708, 37.99068398177635, 39.29889102356866, 52.68454737282367, 76.8061851150291, 106.91698677264905, 130.8400016156895, 142.69015034962896, 149.88777235753386,
        154.12824868479842, 156.64899501312664]
      velocity_term: [73996.24843912, 77355.28866659156, 78215.49090517919, 71668.13361872442, 20511.385290103754, 15842.288331413687, 13570.848042787187, 6160.91237602682, 406.85615809232826, 86.99343356994679,
        82.8766141021372, 76.77613735506159, 67.3426806763088, 54.143186115718414, 38.457060591312434, 23.611731036515618, 12.7841778011196, 6.506806934437161, 3.424259162275461, 2.077001190483863, 1.5406724090542792,
        1.3475122485523783, 1.28517234584161, 1.2673925874720229, 1.2638722205774426, 36211.73361973705, 37535.74996320943, 32275.685880616456, 32882.41493282601, 23896.53581567625, 15059.006770369897,
        10027.41382579024, 4953.467323580177, 422.09518665586813, 86.98951160737523, 82.87651861059132, 76.77613735501255, 67.3426806763088, 54.143186115718414, 38.457060591312434, 23.611731036515618, 12.7841778011196,
        6.506806934437161, 3.424259162275461, 2.077001190483863, 1.5406724090542792, 1.3475122485523783, 1.28517234584161, 1.2673925874720229, 1.2638722205774426, 12316.856517807284, 11587.181016332472,
        10240.822745757014, 9206.2206914124, 3755.3682739036294, 1237.0920395256373, 2427.971434604307, 1951.5000793646982, 311.92923923025955, 86.84445032126075, 82.87520602864876, 76.77614795457785, 67.34264333446487,
        54.143186115684365, 38.457060591312434, 23.611731036515618, 12.7841778011196, 6.506806934437161, 3.424259162275461, 2.077001190483863, 1.5406724090542792, 1.3475122485523783, 1.28517234584161, 1.2673925874720229,
        1.2638722205774426, 8903.754090073295, 8790.54496845829, 8107.168355947928, 7059.568503132063, 5924.053369679973, 1754.1623353818172, 112.60108401954098, 101.37511175838902, 91.9290227807153, 86.65470483138904,
        82.872582123479, 76.7777183183848, 67.34310843165812, 54.14316559462515, 38.457051731577906, 23.611731036391763, 12.7841778011196, 6.506806934437161, 3.424259162275461, 2.077001190483863, 1.5406724090542792,
        1.3475122485523783, 1.28517234584161, 1.2673925874720229, 1.2638722205774426, 5803.460502787003, 5785.159471909644, 5849.026942846812, 5689.770535059496, 4960.060582155707, 3928.7907507792183, 2541.940886732304,
        94.69841801370747, 89.3358480280478, 86.7318907262358, 82.91851611714532, 76.79915989799869, 67.35095882499421, 54.145354352634776, 38.45740491755132, 23.611712836111614, 12.784157667705927, 6.506806934368628,
        3.4242591622754626, 2.077001190483863, 1.5406724090542792, 1.3475122485523783, 1.28517234584161, 1.2673925874720229, 1.2638722205774426, 3846.5699887714372, 3849.972342044011, 3840.434868469173,
        3846.7907192409502, 3927.969704039533, 3905.7159839426718, 3239.77877218936, 2336.195814730788, 260.9712794827553, 87.891489854317, 83.20571663928895, 76.90313642777572, 67.38931770811432, 54.15902057691261,
        38.46147294841708, 23.61263000549686, 12.78431129486065, 6.506813463988564, 3.4242554458000534, 2.077001190468128, 1.5406724090542794, 1.3475122485523783, 1.28517234584161, 1.2673925874720229, 1.2638722205774426,
        2871.3781458484095, 2853.201732556948, 2832.172189189623, 2820.646100784908, 2794.205993928958, 2752.3559564701745, 2611.015103590296, 2160.031629913788, 1503.2461264065128, 429.0480036528221, 90.61567140364309,
        77.39918603337577, 67.5296927294928, 54.209871371422885, 38.478304898867584, 23.617934167229905, 12.785825896028053, 6.507074341255, 3.42438292322546, 2.076996610962658, 1.5406722831642812, 1.3475122485503206,
        1.28517234584161, 1.2673925874720229, 1.2638722205774426, 1691.8068609966278, 1693.9685949624698, 1689.7306320199875, 1672.43403927806, 1658.551183424117, 1631.569630497628, 1565.5697657085364,
        1402.3352283678253, 1030.520504123705, 543.1990011026654, 157.12631773382316, 84.08359090156485, 68.11522889547804, 54.38605535162398, 38.53533403973644, 23.636243093668558, 12.791783999130443,
        6.508882874791303, 3.4247666851786023, 2.077142215906469, 1.5406665502233885, 1.3475184785648175, 1.285172408057724, 1.2673925874719072, 1.2638722205774433, 342.9764739619915, 342.4018904982459,
        340.6299907795716, 337.9524538546044, 332.5337719283909, 319.54039347789916, 311.6564272699458, 282.51718455549894, 251.30337629538454, 181.22115902031632, 123.05970966685878, 87.20147467409329,
        69.90191703892567, 54.919508132716935, 38.714920904621586, 23.693525766773714, 12.810997728744125, 6.514956905076444, 3.4265832806524035, 2.07767592307791, 1.5407926181750287, 1.3475287594817509,
        1.2851953513723877, 1.2673961647956036, 1.2638711265311289, 128.59484856662044, 128.39829411863965, 128.0545631497928, 127.52408647686293, 126.87935530581413, 125.90910855854604, 123.93588578319721,
        119.63906019800483, 114.09402376222683, 107.52668579681355, 96.6297261830385, 83.61390927690539, 70.23709256769573, 55.546057046559994, 39.065229317416495, 23.838197184966898, 12.86564006985023,
        6.533960986782274, 3.4327389572579294, 2.079586231556143, 1.5414665376489465, 1.3477821466955604, 1.2851898604747674, 1.2674030803301977, 1.2638844193960546, 110.58164977079063, 110.3057579981235,
        109.81522722480028, 108.96196704060733, 107.48006763968462, 105.1154008850681, 102.84557781238021, 100.53904920436455, 97.7746786741209, 93.96486952624879, 88.10494203505662, 80.06955353576586,
        69.24464324193015, 55.17331249503737, 38.961717927858714, 23.928046157642925, 12.959394540091425, 6.580231483672993, 3.4500375763112867, 2.085465421224811, 1.5434318114042407, 1.348419656006287,
        1.2853757816090423, 1.267491187314248, 1.2639287472027663]
      force_term: [22.537838960095375, 25.522206515233734, 32.42683525592071, 27.949306665024636, 9.833437018214697, 5.251678611990978, 2.6062084907879326, 1.436766983690098, 0.3770055658726515, 0.13588051205549684,
        0.21641491029498128, 0.4382542235236403, 1.0377106507647198, 2.5473588591911067, 5.973043667720943, 12.880535512466192, 25.315756956088194, 45.21641961871153, 72.68055580518121, 104.41009266242226,
        129.13571368085073, 141.29176002822828, 148.58880344332727, 152.85681513572112, 155.38395906726132, 11.384012279898263, 12.36901654063349, 14.934020174360407, 16.348795636637103, 7.965241742919227,
        3.9080829737342087, 2.521990960351478, 1.3709349676910227, 0.38391435059779216, 0.13587062611745987, 0.21641519506081544, 0.43825422352630367, 1.0377106507647202, 2.5473588591911067, 5.973043667720943,
        12.880535512466192, 25.315756956088194, 45.21641961871153, 72.68055580518121, 104.41009266242226, 129.13571368085073, 141.29176002822828, 148.58880344332727, 152.85681513572112, 155.38395906726132,
        8.1852516491566, 8.140053707225373, 7.574898546722074, 6.907496115626791, 4.791682600445001, 0.6225289707009047, 0.9371727378952067, 0.8226539734803675, 0.25078080062392955, 0.13533473145001496,
        0.21637085735629225, 0.43825343026837765, 1.0377101282191403, 2.5473588592161334, 5.973043667720946, 12.880535512466192, 25.315756956088194, 45.21641961871153, 72.68055580518121, 104.41009266242226,
        129.13571368085073, 141.29176002822828, 148.58880344332727, 152.85681513572112, 155.38395906726132, 10.178299782874682, 9.946762229601543, 9.241496497517904, 8.334061277859636, 6.894106110552972,
        3.2784108780719388, 0.08370310947912336, 0.09094061511332953, 0.10348741854563645, 0.1345095109519268, 0.21610196568970227, 0.43820882878775735, 1.0377226696837094, 2.5473615587495093, 5.973044060809604,
        12.880535512591345, 25.315756956088187, 45.21641961871153, 72.68055580518121, 104.41009266242226, 129.13571368085073, 141.29176002822828, 148.58880344332727, 152.85681513572112, 155.38395906726132,
        15.49031428047531, 15.186165360446363, 14.573650108813064, 13.711610683847013, 12.393491994561208, 9.58779763660154, 6.796248992675526, 0.09247668522473293, 0.1024348125113339, 0.13469086956762208,
        0.21622259100436705, 0.4383981750627937, 1.0379769369234157, 2.5476039074645707, 5.973147479127524, 12.880560175085218, 25.31575478751456, 45.216419619168406, 72.68055580518124, 104.41009266242226,
        129.13571368085073, 141.29176002822828, 148.58880344332727, 152.85681513572112, 155.38395906726132, 19.419246489704825, 19.455595855168927, 19.102380123923595, 18.942384197259017, 19.12353307758633,
        17.598404639011434, 15.729124710328371, 11.717521216396406, 0.759635448716221, 0.13967526690717316, 0.21841465864296788, 0.4399417509850409, 1.0394394425141285, 2.5490940622547806, 5.974518408135624,
        12.881517486265231, 25.31616407240837, 45.21646781688164, 72.68056310617133, 104.41009266324704, 129.1357136808508, 141.29176002822828, 148.58880344332727, 152.85681513572112, 155.38395906726132,
        23.707223115620316, 23.529097179368613, 23.66605069433303, 23.55994307532683, 23.274323466387884, 23.111989194088217, 21.03698387311999, 17.241018626255933, 11.897978266364102, 3.977484939310054,
        0.41634069354136993, 0.4492546496305979, 1.0455419662151568, 2.5547466745067915, 5.980130331701852, 12.886915817438787, 25.320829521519215, 45.21937629567822, 72.68144457457603, 104.41018270608227,
        129.1357112662166, 141.29176002849118, 148.58880344332727, 152.85681513572112, 155.38395906726132, 21.00989587816741, 21.022976674309202, 20.951607973843007, 20.298570192453376, 19.97163916689962,
        20.050622811710838, 19.061678159913775, 17.522648382515843, 13.213523658615026, 7.508824967579169, 2.766068882985109, 0.8763273732872606, 1.077170435253138, 2.576308243992766, 5.999578752879072,
        12.905767430687193, 25.339324555443632, 45.23588063478503, 72.69280962557372, 104.41497111897023, 129.13649670820774, 141.29175640152266, 148.58880324110447, 152.85681513581176, 155.38395906726123,
        8.664672919064099, 8.635165381729557, 8.589537798214785, 8.499336150295292, 8.378105109399892, 8.117307731803114, 7.708544799399832, 7.067999385225422, 6.416341390384193, 4.4981353463561415, 2.85750440313586,
        1.2483469268904515, 1.2572399427343133, 2.671259177905978, 6.071078648101287, 12.96962714096136, 25.400501663761947, 45.29249235865369, 72.73711637462334, 104.44195543427439, 129.14559112246857,
        141.29372149951288, 148.58901593919592, 152.8568326864579, 155.38395551589105, 2.659480878434226, 2.655703040479413, 2.648664317847906, 2.6376934267509475, 2.621013897868024, 2.5917467942278267,
        2.5381384462920416, 2.4505166334631823, 2.2950111532200044, 2.0901873391633496, 1.735855907393565, 1.4720945859523809, 1.7389113036771435, 3.0554631554413807, 6.355277894398664, 13.199644275552096,
        25.60621081878056, 45.477725465137304, 72.88200913985364, 104.53414154028664, 129.1811775245753, 141.30464927833128, 148.59177136119823, 152.85745268882096, 155.3840672524907, 2.7214864739876012,
        2.7202855177893777, 2.7184880534304425, 2.714255909988278, 2.7075690839565936, 2.6976925283464275, 2.682802090457808, 2.661614484073401, 2.6446416849263703, 2.6347689788666515, 2.6526852511727657,
        2.77195242504263, 3.145066492818488, 4.34541368913121, 7.447965476778359, 14.06263782413342, 26.33949648347724, 46.104315889150726, 73.35614753871783, 104.83152135142424, 129.29656980428518, 141.34173069362265,
        148.6023965759248, 152.8607574974841, 155.3850662659239]
