# oracle_const on the shift suite: the best constant of a 11 x 25 log grid over the wide range, per episode, in hindsight.
# Produced by: python -m hydro_env.tools.oracle --suite shift --out configs/oracle_const_shift.yaml (4375 s wall). Not a policy: the 100 of the score.
# front: every grid point's mean metrics per scenario (the constant front).
command: python -m hydro_env.tools.oracle --suite shift --out configs/oracle_const_shift.yaml
suite: shift
grid: [11, 25]
env:
  agent_dt: 0.01
  action_range: wide
  reward: bounded
  sensor_noise: true
mean_total_cost: 4.334657173841831
episodes:
- scenario: load_ramps
  seed: 71000
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.8790858249635627
- scenario: load_ramps
  seed: 71001
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 0.09698454799563953
- scenario: load_ramps
  seed: 71002
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.178860579743121
- scenario: load_ramps
  seed: 71003
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 0.22143993016469934
- scenario: load_ramps
  seed: 71004
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.906851980060058
- scenario: load_ramps
  seed: 71005
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 3.0996109177441777
- scenario: load_ramps
  seed: 71006
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.02644888432465406
- scenario: load_ramps
  seed: 71007
  m_c: 10.0
  b_c: 1000.0
  total_cost: 9.909709094869271
- scenario: load_ramps
  seed: 71008
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.49048199536405257
- scenario: load_ramps
  seed: 71009
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 15.97586658539181
- scenario: load_ramps
  seed: 71010
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  total_cost: 11.768912127468655
- scenario: load_ramps
  seed: 71011
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.65661030602856
- scenario: load_ramps
  seed: 71012
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.739131864896342
- scenario: load_ramps
  seed: 71013
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.684234894157344
- scenario: load_ramps
  seed: 71014
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.738614663822695
- scenario: load_ramps
  seed: 71015
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 8.104550739799075
- scenario: load_ramps
  seed: 71016
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 2.2584609026076996
- scenario: load_ramps
  seed: 71017
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 3.8167861358850956
- scenario: load_ramps
  seed: 71018
  m_c: 1000.0
  b_c: 100000.0
  total_cost: 4.612275112735714
- scenario: load_ramps
  seed: 71019
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 10.477730193092597
- scenario: load_ramps
  seed: 71020
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 0.7145185064461648
- scenario: load_ramps
  seed: 71021
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 1.8995448879462016
- scenario: load_ramps
  seed: 71022
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 0.12269452703201002
- scenario: load_ramps
  seed: 71023
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 13.51880909455
- scenario: load_ramps
  seed: 71024
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 1.544644997951048
- scenario: load_ramps
  seed: 71025
  m_c: 10.0
  b_c: 1000.0
  total_cost: 3.5650592476023637
- scenario: load_ramps
  seed: 71026
  m_c: 10.0
  b_c: 1000.0
  total_cost: 10.500096500212551
- scenario: load_ramps
  seed: 71027
  m_c: 3162.2776601683795
  b_c: 10000000.0
  total_cost: 6.4693931277593695
- scenario: load_ramps
  seed: 71028
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 10.505779987087948
- scenario: load_ramps
  seed: 71029
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 1.0282184592701065
- scenario: load_ramps
  seed: 71030
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 9.820915309899384
- scenario: load_ramps
  seed: 71031
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 11.056724286012198
- scenario: chirps
  seed: 71000
  m_c: 1000.0
  b_c: 1778279.410038923
  total_cost: 1.8620451682568921
- scenario: chirps
  seed: 71001
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.11525643268441978
- scenario: chirps
  seed: 71002
  m_c: 10.0
  b_c: 177827.94100389228
  total_cost: 5.385204018683606
- scenario: chirps
  seed: 71003
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.269962807890343
- scenario: chirps
  seed: 71004
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 4.7093671982044025
- scenario: chirps
  seed: 71005
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.1957318555667469
- scenario: chirps
  seed: 71006
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 0.49152163570771207
- scenario: chirps
  seed: 71007
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 3.724093787810367
- scenario: chirps
  seed: 71008
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.349616305091187
- scenario: chirps
  seed: 71009
  m_c: 1000.0
  b_c: 1778279.410038923
  total_cost: 3.569479151243998
- scenario: chirps
  seed: 71010
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 1.723683909707484
- scenario: chirps
  seed: 71011
  m_c: 10.0
  b_c: 1000.0
  total_cost: 11.328377391339
- scenario: chirps
  seed: 71012
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.357314324953913
- scenario: chirps
  seed: 71013
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 0.3934405181934751
- scenario: chirps
  seed: 71014
  m_c: 3.1622776601683795
  b_c: 1000.0
  total_cost: 8.93750860830173
- scenario: chirps
  seed: 71015
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 12.854588555756408
- scenario: chirps
  seed: 71016
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 3.8791851247260682
- scenario: chirps
  seed: 71017
  m_c: 1000.0
  b_c: 1778279.410038923
  total_cost: 6.721221183056629
- scenario: chirps
  seed: 71018
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 2.2629219308775324
- scenario: chirps
  seed: 71019
  m_c: 10.0
  b_c: 1000.0
  total_cost: 6.681870590853219
- scenario: chirps
  seed: 71020
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 2.4348730457507566
- scenario: chirps
  seed: 71021
  m_c: 10.0
  b_c: 1000.0
  total_cost: 2.9659293771995454
- scenario: chirps
  seed: 71022
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 0.011189316373513156
- scenario: chirps
  seed: 71023
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 1.8627274446482973
- scenario: chirps
  seed: 71024
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 2.1180715027872896
- scenario: chirps
  seed: 71025
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.413974619774305
- scenario: chirps
  seed: 71026
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.062454052298951
- scenario: chirps
  seed: 71027
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 9.933971697867143
- scenario: chirps
  seed: 71028
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  total_cost: 0.09796449558830801
- scenario: chirps
  seed: 71029
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 1.3788444484742004
- scenario: chirps
  seed: 71030
  m_c: 100000.0
  b_c: 17782794.100389227
  total_cost: 12.48032149902568
- scenario: chirps
  seed: 71031
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 8.929508310136146
- scenario: step_sequences
  seed: 71000
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 11.059653350928464
- scenario: step_sequences
  seed: 71001
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 8.514588888530088
- scenario: step_sequences
  seed: 71002
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 11.010325290340422
- scenario: step_sequences
  seed: 71003
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 13.679384662675483
- scenario: step_sequences
  seed: 71004
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 7.406796772970134
- scenario: step_sequences
  seed: 71005
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 7.883754685349001
- scenario: step_sequences
  seed: 71006
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 7.190090087172901
- scenario: step_sequences
  seed: 71007
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.2247473989346895
- scenario: step_sequences
  seed: 71008
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 10.00480952043629
- scenario: step_sequences
  seed: 71009
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 10.437646811485862
- scenario: step_sequences
  seed: 71010
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 5.714328845764695
- scenario: step_sequences
  seed: 71011
  m_c: 10.0
  b_c: 5623.413251903491
  total_cost: 11.518696955733144
- scenario: step_sequences
  seed: 71012
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 11.940026958595768
- scenario: step_sequences
  seed: 71013
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 5.934966498140673
- scenario: step_sequences
  seed: 71014
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 9.967185666105962
- scenario: step_sequences
  seed: 71015
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 5.160911731369145
- scenario: step_sequences
  seed: 71016
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 5.401598798231926
- scenario: step_sequences
  seed: 71017
  m_c: 1000.0
  b_c: 1778279.410038923
  total_cost: 5.47119564609899
- scenario: step_sequences
  seed: 71018
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.59122481510653
- scenario: step_sequences
  seed: 71019
  m_c: 100.0
  b_c: 100000.0
  total_cost: 4.29350434888469
- scenario: step_sequences
  seed: 71020
  m_c: 1000.0
  b_c: 1778279.410038923
  total_cost: 4.472423653561136
- scenario: step_sequences
  seed: 71021
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 3.119408312130909
- scenario: step_sequences
  seed: 71022
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.8975147447443526
- scenario: step_sequences
  seed: 71023
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 7.674425118866473
- scenario: step_sequences
  seed: 71024
  m_c: 10.0
  b_c: 1000.0
  total_cost: 11.642721576099065
- scenario: step_sequences
  seed: 71025
  m_c: 10.0
  b_c: 316227.7660168379
  total_cost: 4.797498760209097
- scenario: step_sequences
  seed: 71026
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 7.342406394981567
- scenario: step_sequences
  seed: 71027
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 3.6603618320062843
- scenario: step_sequences
  seed: 71028
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 4.752298157826471
- scenario: step_sequences
  seed: 71029
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 16.458359675311005
- scenario: step_sequences
  seed: 71030
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 13.718833427860723
- scenario: step_sequences
  seed: 71031
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 5.235273566244535
- scenario: velocity_shapes
  seed: 71000
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 3.26244661320748
- scenario: velocity_shapes
  seed: 71001
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 10.332651666873206
- scenario: velocity_shapes
  seed: 71002
  m_c: 31622.776601683792
  b_c: 17782794.100389227
  total_cost: 0.02342860294054277
- scenario: velocity_shapes
  seed: 71003
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 6.312125821621069
- scenario: velocity_shapes
  seed: 71004
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 1.3801739260541284
- scenario: velocity_shapes
  seed: 71005
  m_c: 10000.0
  b_c: 3162277.660168379
  total_cost: 1.1388394208720394
- scenario: velocity_shapes
  seed: 71006
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.1116092646271036
- scenario: velocity_shapes
  seed: 71007
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 13.148086637705372
- scenario: velocity_shapes
  seed: 71008
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.02532063745510208
- scenario: velocity_shapes
  seed: 71009
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.06407898195905244
- scenario: velocity_shapes
  seed: 71010
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 2.4928707687723386
- scenario: velocity_shapes
  seed: 71011
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 4.548599115675321
- scenario: velocity_shapes
  seed: 71012
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 13.601465711541042
- scenario: velocity_shapes
  seed: 71013
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 14.518661478774508
- scenario: velocity_shapes
  seed: 71014
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 0.14733953559009624
- scenario: velocity_shapes
  seed: 71015
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 4.228283208849755
- scenario: velocity_shapes
  seed: 71016
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.9453428005062218
- scenario: velocity_shapes
  seed: 71017
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.0177580349678916
- scenario: velocity_shapes
  seed: 71018
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.102774874870773
- scenario: velocity_shapes
  seed: 71019
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  total_cost: 0.01486852090077345
- scenario: velocity_shapes
  seed: 71020
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 11.665766305426553
- scenario: velocity_shapes
  seed: 71021
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 5.412863648906677
- scenario: velocity_shapes
  seed: 71022
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 0.6661655925446355
- scenario: velocity_shapes
  seed: 71023
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.01981813151620091
- scenario: velocity_shapes
  seed: 71024
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 5.437012857842408
- scenario: velocity_shapes
  seed: 71025
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 3.2820680786398557
- scenario: velocity_shapes
  seed: 71026
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.850543755213444
- scenario: velocity_shapes
  seed: 71027
  m_c: 31.622776601683793
  b_c: 1778.2794100389228
  total_cost: 13.883160268696273
- scenario: velocity_shapes
  seed: 71028
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 0.07125968476419181
- scenario: velocity_shapes
  seed: 71029
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  total_cost: 0.13817324034851078
- scenario: velocity_shapes
  seed: 71030
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.17709766053017606
- scenario: velocity_shapes
  seed: 71031
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.20134400174899356
- scenario: fast
  seed: 71000
  m_c: 10.0
  b_c: 1000.0
  total_cost: 6.832149274962203
- scenario: fast
  seed: 71001
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 11.346143952317389
- scenario: fast
  seed: 71002
  m_c: 3.1622776601683795
  b_c: 31622.776601683792
  total_cost: 3.0796345060817867
- scenario: fast
  seed: 71003
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 1.0208783682429132
- scenario: fast
  seed: 71004
  m_c: 10.0
  b_c: 1000.0
  total_cost: 3.7476743648759725
- scenario: fast
  seed: 71005
  m_c: 10.0
  b_c: 1000.0
  total_cost: 2.7198817046694517
- scenario: fast
  seed: 71006
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 0.01137344934053341
- scenario: fast
  seed: 71007
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.11501763900854022
- scenario: fast
  seed: 71008
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.005323475125803405
- scenario: fast
  seed: 71009
  m_c: 316.2277660168379
  b_c: 10000000.0
  total_cost: 0.007739217760333258
- scenario: fast
  seed: 71010
  m_c: 10.0
  b_c: 1000.0
  total_cost: 4.49941490042823
- scenario: fast
  seed: 71011
  m_c: 10.0
  b_c: 1000.0
  total_cost: 3.9054122691360673
- scenario: fast
  seed: 71012
  m_c: 10.0
  b_c: 1000.0
  total_cost: 9.418493926928665
- scenario: fast
  seed: 71013
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.9228373160790967
- scenario: fast
  seed: 71014
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 0.19191590523154756
- scenario: fast
  seed: 71015
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.535209829816551
- scenario: fast
  seed: 71016
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.36655669177191014
- scenario: fast
  seed: 71017
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.2091007660903486
- scenario: fast
  seed: 71018
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 0.011422537215150132
- scenario: fast
  seed: 71019
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.004792957319775974
- scenario: fast
  seed: 71020
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.02287411848087029
- scenario: fast
  seed: 71021
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.010148436929349353
- scenario: fast
  seed: 71022
  m_c: 100.0
  b_c: 1000000.0
  total_cost: 1.020052901214109
- scenario: fast
  seed: 71023
  m_c: 100.0
  b_c: 1778279.410038923
  total_cost: 6.058789791601717
- scenario: fast
  seed: 71024
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 1.2271122957274512
- scenario: fast
  seed: 71025
  m_c: 31.622776601683793
  b_c: 562341.3251903491
  total_cost: 3.1909160490993758
- scenario: fast
  seed: 71026
  m_c: 10.0
  b_c: 1000.0
  total_cost: 5.128927834589818
- scenario: fast
  seed: 71027
  m_c: 31.622776601683793
  b_c: 56234.13251903491
  total_cost: 2.63694822015579
- scenario: fast
  seed: 71028
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.007049568510778469
- scenario: fast
  seed: 71029
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.009963769609245223
- scenario: fast
  seed: 71030
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 3.535665203728568
- scenario: fast
  seed: 71031
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 0.3522885498333547
- scenario: slow_heavy
  seed: 71000
  m_c: 31.622776601683793
  b_c: 100000.0
  total_cost: 0.8122038396933962
- scenario: slow_heavy
  seed: 71001
  m_c: 1000.0
  b_c: 1000000.0
  total_cost: 2.7584613639540745
- scenario: slow_heavy
  seed: 71002
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 0.6792835011172224
- scenario: slow_heavy
  seed: 71003
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.4735008681171892
- scenario: slow_heavy
  seed: 71004
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 1.743023758632281
- scenario: slow_heavy
  seed: 71005
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 1.0312546025178773
- scenario: slow_heavy
  seed: 71006
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 0.8463068878662694
- scenario: slow_heavy
  seed: 71007
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.12207428286822977
- scenario: slow_heavy
  seed: 71008
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.1494394609902151
- scenario: slow_heavy
  seed: 71009
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 0.3301013749501451
- scenario: slow_heavy
  seed: 71010
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 1.937131130164863
- scenario: slow_heavy
  seed: 71011
  m_c: 3.1622776601683795
  b_c: 562.341325190349
  total_cost: 1.5285438153818705
- scenario: slow_heavy
  seed: 71012
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 2.082819825039167
- scenario: slow_heavy
  seed: 71013
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 0.20256948993728371
- scenario: slow_heavy
  seed: 71014
  m_c: 1.0
  b_c: 1778.2794100389228
  total_cost: 1.2087795713681528
- scenario: slow_heavy
  seed: 71015
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 1.9042184489002747
- scenario: slow_heavy
  seed: 71016
  m_c: 316.2277660168379
  b_c: 316.2277660168379
  total_cost: 0.23637495655139865
- scenario: slow_heavy
  seed: 71017
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.19610607761795715
- scenario: slow_heavy
  seed: 71018
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  total_cost: 1.0510095387736376
- scenario: slow_heavy
  seed: 71019
  m_c: 10000.0
  b_c: 17782794.100389227
  total_cost: 0.19755662849015557
- scenario: slow_heavy
  seed: 71020
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.19118652972506442
- scenario: slow_heavy
  seed: 71021
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 0.5698472697239735
- scenario: slow_heavy
  seed: 71022
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 0.3370681591494361
- scenario: slow_heavy
  seed: 71023
  m_c: 3162.2776601683795
  b_c: 1778279.410038923
  total_cost: 0.5708330005717029
- scenario: slow_heavy
  seed: 71024
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 0.249651959554887
- scenario: slow_heavy
  seed: 71025
  m_c: 316.2277660168379
  b_c: 3162277.660168379
  total_cost: 0.3964766816043825
- scenario: slow_heavy
  seed: 71026
  m_c: 10.0
  b_c: 56234.13251903491
  total_cost: 1.4037989950337513
- scenario: slow_heavy
  seed: 71027
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 1.4982499643928013
- scenario: slow_heavy
  seed: 71028
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.13297705650520608
- scenario: slow_heavy
  seed: 71029
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.1724166253035328
- scenario: slow_heavy
  seed: 71030
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 1.104648497493618
- scenario: slow_heavy
  seed: 71031
  m_c: 100.0
  b_c: 56234.13251903491
  total_cost: 0.15462491931386238
- scenario: slow_light
  seed: 71000
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.2901772230681733
- scenario: slow_light
  seed: 71001
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 0.145724001548555
- scenario: slow_light
  seed: 71002
  m_c: 316.2277660168379
  b_c: 5623413.251903491
  total_cost: 0.21323454045577267
- scenario: slow_light
  seed: 71003
  m_c: 3162.2776601683795
  b_c: 5623413.251903491
  total_cost: 0.19886440478293202
- scenario: slow_light
  seed: 71004
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.23110262057257683
- scenario: slow_light
  seed: 71005
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.21257773455797116
- scenario: slow_light
  seed: 71006
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.17895275101835273
- scenario: slow_light
  seed: 71007
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 0.13995865371312718
- scenario: slow_light
  seed: 71008
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.17168265874489555
- scenario: slow_light
  seed: 71009
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 0.25132859680698444
- scenario: slow_light
  seed: 71010
  m_c: 100.0
  b_c: 316227.7660168379
  total_cost: 0.31841882513898756
- scenario: slow_light
  seed: 71011
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.3524194623068556
- scenario: slow_light
  seed: 71012
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 0.16625803364806818
- scenario: slow_light
  seed: 71013
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.1452946714338159
- scenario: slow_light
  seed: 71014
  m_c: 100000.0
  b_c: 56234132.51903491
  total_cost: 0.2830757323556502
- scenario: slow_light
  seed: 71015
  m_c: 10000.0
  b_c: 10000000.0
  total_cost: 0.20972916868953576
- scenario: slow_light
  seed: 71016
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.2816767956726872
- scenario: slow_light
  seed: 71017
  m_c: 100000.0
  b_c: 31622776.60168379
  total_cost: 0.21569252709608863
- scenario: slow_light
  seed: 71018
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.21036242935185043
- scenario: slow_light
  seed: 71019
  m_c: 10000.0
  b_c: 3162277.660168379
  total_cost: 0.16621436644043458
- scenario: slow_light
  seed: 71020
  m_c: 316.2277660168379
  b_c: 100000000.0
  total_cost: 0.21577033765899845
- scenario: slow_light
  seed: 71021
  m_c: 1000.0
  b_c: 5623413.251903491
  total_cost: 0.18480925712595156
- scenario: slow_light
  seed: 71022
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 0.14169720461504873
- scenario: slow_light
  seed: 71023
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.19096709429417694
- scenario: slow_light
  seed: 71024
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.12745764375980856
- scenario: slow_light
  seed: 71025
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 0.1745546550466041
- scenario: slow_light
  seed: 71026
  m_c: 100000.0
  b_c: 100000000.0
  total_cost: 0.23089580332955445
- scenario: slow_light
  seed: 71027
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 0.2241427468633033
- scenario: slow_light
  seed: 71028
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 0.15894085888406934
- scenario: slow_light
  seed: 71029
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.21558427118643356
- scenario: slow_light
  seed: 71030
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.3261157389055783
- scenario: slow_light
  seed: 71031
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 0.19655341245711128
- scenario: plant_spread
  seed: 71000
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 12.08629328388529
- scenario: plant_spread
  seed: 71001
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 15.532917194040303
- scenario: plant_spread
  seed: 71002
  m_c: 3.1622776601683795
  b_c: 17782.794100389227
  total_cost: 0.12148603871783527
- scenario: plant_spread
  seed: 71003
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 6.672611373983256
- scenario: plant_spread
  seed: 71004
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 16.96898941329013
- scenario: plant_spread
  seed: 71005
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 1.3556079462617698
- scenario: plant_spread
  seed: 71006
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 0.9185703484490381
- scenario: plant_spread
  seed: 71007
  m_c: 3.1622776601683795
  b_c: 177.82794100389228
  total_cost: 3.5474678694237727
- scenario: plant_spread
  seed: 71008
  m_c: 1000.0
  b_c: 56234.13251903491
  total_cost: 0.937298680523499
- scenario: plant_spread
  seed: 71009
  m_c: 31622.776601683792
  b_c: 5623.413251903491
  total_cost: 0.5011935596619816
- scenario: plant_spread
  seed: 71010
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.08075738908213
- scenario: plant_spread
  seed: 71011
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.7517863632052855
- scenario: plant_spread
  seed: 71012
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 13.952879665517766
- scenario: plant_spread
  seed: 71013
  m_c: 10.0
  b_c: 1000.0
  total_cost: 10.122871352452252
- scenario: plant_spread
  seed: 71014
  m_c: 31.622776601683793
  b_c: 31622.776601683792
  total_cost: 0.29533047175660904
- scenario: plant_spread
  seed: 71015
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 9.110353201939121
- scenario: plant_spread
  seed: 71016
  m_c: 316.2277660168379
  b_c: 562341.3251903491
  total_cost: 1.4694667497882359
- scenario: plant_spread
  seed: 71017
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 6.267819840407172
- scenario: plant_spread
  seed: 71018
  m_c: 3162.2776601683795
  b_c: 17782794.100389227
  total_cost: 9.371091056385346
- scenario: plant_spread
  seed: 71019
  m_c: 316.2277660168379
  b_c: 177827.94100389228
  total_cost: 0.3514627116338592
- scenario: plant_spread
  seed: 71020
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.3222919510319008
- scenario: plant_spread
  seed: 71021
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 5.273520057182902
- scenario: plant_spread
  seed: 71022
  m_c: 3.1622776601683795
  b_c: 1778.2794100389228
  total_cost: 11.589034942078769
- scenario: plant_spread
  seed: 71023
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 13.713593089419119
- scenario: plant_spread
  seed: 71024
  m_c: 31.622776601683793
  b_c: 3162.2776601683795
  total_cost: 9.80932123974198
- scenario: plant_spread
  seed: 71025
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 8.832752984141852
- scenario: plant_spread
  seed: 71026
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.6143485916810905
- scenario: plant_spread
  seed: 71027
  m_c: 31.622776601683793
  b_c: 5623.413251903491
  total_cost: 12.608647365169334
- scenario: plant_spread
  seed: 71028
  m_c: 3.1622776601683795
  b_c: 31622.776601683792
  total_cost: 2.446180520339788
- scenario: plant_spread
  seed: 71029
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 2.3887618953667267
- scenario: plant_spread
  seed: 71030
  m_c: 100.0
  b_c: 10000.0
  total_cost: 1.3874467146624052
- scenario: plant_spread
  seed: 71031
  m_c: 10.0
  b_c: 100000.0
  total_cost: 3.467519942587253
- scenario: noise_x2
  seed: 71000
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 10.487565043539991
- scenario: noise_x2
  seed: 71001
  m_c: 31622.776601683792
  b_c: 100000000.0
  total_cost: 13.26130801550501
- scenario: noise_x2
  seed: 71002
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.06354203127357878
- scenario: noise_x2
  seed: 71003
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 5.805191229106143
- scenario: noise_x2
  seed: 71004
  m_c: 31622.776601683792
  b_c: 56234132.51903491
  total_cost: 15.537579708412423
- scenario: noise_x2
  seed: 71005
  m_c: 3162.2776601683795
  b_c: 3162277.660168379
  total_cost: 0.2753181761035497
- scenario: noise_x2
  seed: 71006
  m_c: 100.0
  b_c: 177827.94100389228
  total_cost: 1.541958280470337
- scenario: noise_x2
  seed: 71007
  m_c: 100.0
  b_c: 562341.3251903491
  total_cost: 0.9609934891594555
- scenario: noise_x2
  seed: 71008
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.0640710910622843
- scenario: noise_x2
  seed: 71009
  m_c: 10000.0
  b_c: 56234132.51903491
  total_cost: 0.16556230545056735
- scenario: noise_x2
  seed: 71010
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.31118976325478
- scenario: noise_x2
  seed: 71011
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.931512255030634
- scenario: noise_x2
  seed: 71012
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 13.350270339588095
- scenario: noise_x2
  seed: 71013
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.8118885877369
- scenario: noise_x2
  seed: 71014
  m_c: 316.2277660168379
  b_c: 56234132.51903491
  total_cost: 0.37722146849944616
- scenario: noise_x2
  seed: 71015
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 8.420226500383547
- scenario: noise_x2
  seed: 71016
  m_c: 316.2277660168379
  b_c: 1000000.0
  total_cost: 0.45900466184641237
- scenario: noise_x2
  seed: 71017
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 5.052357009544668
- scenario: noise_x2
  seed: 71018
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 10.639702042383473
- scenario: noise_x2
  seed: 71019
  m_c: 1000.0
  b_c: 3162277.660168379
  total_cost: 0.0664963190766858
- scenario: noise_x2
  seed: 71020
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.07762074858986485
- scenario: noise_x2
  seed: 71021
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 4.806824102431665
- scenario: noise_x2
  seed: 71022
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 10.427036519714957
- scenario: noise_x2
  seed: 71023
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 10.38161714459059
- scenario: noise_x2
  seed: 71024
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.599348940221416
- scenario: noise_x2
  seed: 71025
  m_c: 31.622776601683793
  b_c: 1778.2794100389228
  total_cost: 6.001344213648058
- scenario: noise_x2
  seed: 71026
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.454571043956486
- scenario: noise_x2
  seed: 71027
  m_c: 316.2277660168379
  b_c: 31622776.60168379
  total_cost: 13.71502394862584
- scenario: noise_x2
  seed: 71028
  m_c: 100.0
  b_c: 17782.794100389227
  total_cost: 2.358859641088257
- scenario: noise_x2
  seed: 71029
  m_c: 316.2277660168379
  b_c: 1778279.410038923
  total_cost: 0.3442073508376244
- scenario: noise_x2
  seed: 71030
  m_c: 31.622776601683793
  b_c: 177827.94100389228
  total_cost: 1.864187668246694
- scenario: noise_x2
  seed: 71031
  m_c: 316.2277660168379
  b_c: 316227.7660168379
  total_cost: 0.7426371105901042
- scenario: disturbances
  seed: 71000
  m_c: 1.0
  b_c: 562.341325190349
  total_cost: 11.540040995559817
- scenario: disturbances
  seed: 71001
  m_c: 10000.0
  b_c: 100000000.0
  total_cost: 13.283432796709265
- scenario: disturbances
  seed: 71002
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 0.13789386447137963
- scenario: disturbances
  seed: 71003
  m_c: 10000.0
  b_c: 31622776.60168379
  total_cost: 6.135010055803426
- scenario: disturbances
  seed: 71004
  m_c: 31622.776601683792
  b_c: 31622776.60168379
  total_cost: 16.889835599745144
- scenario: disturbances
  seed: 71005
  m_c: 1000.0
  b_c: 177827.94100389228
  total_cost: 1.6439971418052157
- scenario: disturbances
  seed: 71006
  m_c: 100.0
  b_c: 100000.0
  total_cost: 1.9512865018161583
- scenario: disturbances
  seed: 71007
  m_c: 1.0
  b_c: 31622.776601683792
  total_cost: 2.9715254828802395
- scenario: disturbances
  seed: 71008
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.694079356467444
- scenario: disturbances
  seed: 71009
  m_c: 10.0
  b_c: 100000.0
  total_cost: 1.6937745518266918
- scenario: disturbances
  seed: 71010
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.062809187923359
- scenario: disturbances
  seed: 71011
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 5.702903984917533
- scenario: disturbances
  seed: 71012
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 14.173479629450213
- scenario: disturbances
  seed: 71013
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.897156465095316
- scenario: disturbances
  seed: 71014
  m_c: 31.622776601683793
  b_c: 17782.794100389227
  total_cost: 0.46343572284390155
- scenario: disturbances
  seed: 71015
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 8.44040325521372
- scenario: disturbances
  seed: 71016
  m_c: 100.0
  b_c: 100000.0
  total_cost: 0.7910648098241334
- scenario: disturbances
  seed: 71017
  m_c: 31.622776601683793
  b_c: 316227.7660168379
  total_cost: 5.00032075715101
- scenario: disturbances
  seed: 71018
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 13.952266974242804
- scenario: disturbances
  seed: 71019
  m_c: 1.0
  b_c: 17782.794100389227
  total_cost: 0.24893931911484352
- scenario: disturbances
  seed: 71020
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 0.5381942305114474
- scenario: disturbances
  seed: 71021
  m_c: 316.2277660168379
  b_c: 17782794.100389227
  total_cost: 4.902225378366241
- scenario: disturbances
  seed: 71022
  m_c: 10.0
  b_c: 3162.2776601683795
  total_cost: 11.23966724548995
- scenario: disturbances
  seed: 71023
  m_c: 3.1622776601683795
  b_c: 316.2277660168379
  total_cost: 10.289902666547148
- scenario: disturbances
  seed: 71024
  m_c: 10.0
  b_c: 1000.0
  total_cost: 8.751153474633332
- scenario: disturbances
  seed: 71025
  m_c: 31.622776601683793
  b_c: 1778.2794100389228
  total_cost: 6.0902809162453
- scenario: disturbances
  seed: 71026
  m_c: 10.0
  b_c: 1778.2794100389228
  total_cost: 6.7314490455149
- scenario: disturbances
  seed: 71027
  m_c: 3162.2776601683795
  b_c: 31622776.60168379
  total_cost: 13.754861996764081
- scenario: disturbances
  seed: 71028
  m_c: 10.0
  b_c: 100000.0
  total_cost: 2.330744604118777
- scenario: disturbances
  seed: 71029
  m_c: 1000.0
  b_c: 562341.3251903491
  total_cost: 0.9946704605875715
- scenario: disturbances
  seed: 71030
  m_c: 3.1622776601683795
  b_c: 56234.13251903491
  total_cost: 1.9013229623620729
- scenario: disturbances
  seed: 71031
  m_c: 316.2277660168379
  b_c: 100000.0
  total_cost: 1.1815442225378785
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
      total_cost: [26.780048830012515, 25.217893146205896, 24.285902880444617, 20.323434483878614, 10.801042822262524, 9.718955460325429, 9.16347231481619, 8.802854619118936, 7.8540638787615356, 7.619033513276963,
        7.490675373098391, 7.419427697108755, 7.485226451002173, 7.800310832153272, 8.31371311726772, 8.758751128994247, 8.876264660970682, 8.663597404831224, 8.3477767770995, 8.047620600118185, 7.806536167226156,
        7.698511620838426, 7.6752659042291524, 7.68160627393125, 7.69271812606477, 25.781109144976853, 25.457790888118158, 23.97355954539281, 18.68101637946465, 13.364757301794217, 9.856945753458122, 8.85123905696642,
        8.646415006027034, 7.852998959340935, 7.618883924911009, 7.490671518821003, 7.419425258990335, 7.485224014726336, 7.800308399187947, 8.31371068990206, 8.758748710555832, 8.876262255035554, 8.663595004831354,
        8.347774377099629, 8.047618200118315, 7.806533767226284, 7.698509220838552, 7.675263504229279, 7.681603873931377, 7.692715726064898, 25.0765353144974, 24.925985768766132, 24.5673245745626, 23.179669321332607,
        15.337025905751341, 8.877868113494527, 7.562353259997661, 7.842635849766997, 7.776954577388436, 7.5867729391574885, 7.490138459101091, 7.419395055723097, 7.485220313644517, 7.800306506866441, 8.313708801950959,
        8.758746829548146, 8.876260383752646, 8.663593138164751, 8.347772510433025, 8.04761633345171, 7.806531900559682, 7.69850735417195, 7.675261637562676, 7.681602007264772, 7.692713859398296, 24.856033978949373,
        24.62169854342449, 24.370810852873724, 24.02762501729067, 22.728843233092633, 16.272988978822266, 7.559609613849812, 7.303045682451565, 7.589841046514245, 7.581346302770444, 7.485618209646157, 7.4180499562104245,
        7.485016306853424, 7.800299529678215, 8.313706216985407, 8.758745487076599, 8.87625904712179, 8.663591804831258, 8.347771177099533, 8.047615000118219, 7.806530567226188, 7.698506020838458, 7.675260304229183,
        7.681600673931282, 7.692712526064803, 24.281792435398927, 24.123169676809482, 23.87924219782913, 23.997134487217988, 23.444659660076404, 22.624822544629513, 17.321788042750374, 7.698418579623141,
        7.653485920004028, 7.575569578742265, 7.480643315145284, 7.414839624892387, 7.483487014810375, 7.799888458258573, 8.313643192754682, 8.758730670032257, 8.87625497809339, 8.663591004825573, 8.347770377099508,
        8.047614200118195, 7.806529767226165, 7.698505220838434, 7.675259504229161, 7.681599873931257, 7.692711726064779, 23.252831344522868, 23.211135411539004, 22.89802797511622, 22.998080691961437, 22.86244879552097,
        22.14256248202817, 20.078252352013003, 17.905971964677576, 8.207039736508577, 7.584683580338801, 7.484306473615991, 7.415211626726772, 7.482768161618064, 7.799195245256082, 8.313318179678046, 8.758659611277356,
        8.876247351293834, 8.663602425206323, 8.347768395121026, 8.047613933445882, 7.806529500559489, 7.698504954171759, 7.675259237562484, 7.681599607264583, 7.6927114593981045, 17.98933391139452, 18.32423527476496,
        17.75684411330432, 17.96688318039679, 17.816313523260376, 18.828087928134693, 18.730156399993263, 17.58258792582735, 15.459100379402642, 9.978812033813355, 7.507022825116844, 7.419340094863949,
        7.48549210441878, 7.800353990907451, 8.313526379977977, 8.758645079404166, 8.876204394103677, 8.663590476205597, 8.347763382054103, 8.047616411202519, 7.8065295630549905, 7.6985052208370375, 7.675259504229161,
        7.681599873931257, 7.692711726064779, 14.683853223246686, 14.214833418358907, 14.166543517637708, 14.56436527614293, 13.512645120053472, 14.2431920916496, 13.890382057829385, 13.727846904359957,
        12.889030311063346, 11.692332298657083, 8.539757260940142, 7.513825648818606, 7.502899067854246, 7.805076161486174, 8.315662033595943, 8.759510414473946, 8.876526289308012, 8.663660216095597, 8.347766105141245,
        8.04759911017388, 7.806529717855411, 7.698505220867228, 7.675259981587305, 7.681600673931456, 7.692712526064803, 10.735097570200159, 10.759543782287867, 10.758201853698, 10.618152391137766, 10.545627494001526,
        10.499198110316811, 10.466034875611545, 10.36337357958791, 10.001973199133024, 9.259498994995488, 8.299245181049937, 7.658177376668627, 7.561082814837718, 7.820327201888616, 8.321838046087219, 8.762121384027852,
        8.877795453109252, 8.664195098449685, 8.34794609408218, 8.047633352861169, 7.8065378627956, 7.698518318146339, 7.675274612265446, 7.681597000976766, 7.692715604594492, 8.732367214919197, 8.720794037657527,
        8.704175673115603, 8.682204066361058, 8.645547779515514, 8.592226940920012, 8.502457631439073, 8.365743886480168, 8.24307305322966, 8.004219779758659, 7.775285864603362, 7.604019726467184, 7.598374588520276,
        7.859642745561526, 8.34053587928738, 8.76971560671543, 8.880880725544499, 8.665668423888759, 8.348577693278743, 8.04787293817134, 7.806614368816687, 7.698540415077813, 7.675302026192987, 7.6816083479862955,
        7.69271848046682, 8.582063420943932, 8.577791599120598, 8.5709078456328, 8.559839798301343, 8.54204554645611, 8.51290513000824, 8.466980869578585, 8.394483786999537, 8.299182054229787, 8.174246752534435,
        8.021520372614045, 7.84845937562101, 7.783077201983203, 7.9869036199752195, 8.414113849263972, 8.799702369022288, 8.890478917893157, 8.669054046436688, 8.349994809090058, 8.048419254561527, 7.80688378832524,
        7.698658331844043, 7.675315451774093, 7.681607314164038, 7.69272854926058]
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
      total_cost: [30.85861527703482, 27.457703042441455, 25.819184623620917, 22.538092550252127, 16.588510297211037, 9.460080893556487, 8.52269369353435, 7.78303286109515, 7.106031152164769, 6.748328897507203,
        6.542919611895935, 6.333596504206349, 6.199035739550455, 6.2532386489800285, 6.518790062620521, 6.85764699374928, 7.052807987014686, 7.001412758194822, 6.812767943392442, 6.660468065270333, 6.601203209999971,
        6.605458743933609, 6.631716829399989, 6.657211036235494, 6.675591571192688, 29.839731954068252, 28.725278349902762, 25.913643545621763, 19.784738910217712, 9.836345797662277, 8.77040194585175, 8.118825365620989,
        7.724157747085462, 7.102197039360686, 6.748320951536628, 6.542920951967357, 6.333594104126446, 6.199033339550581, 6.253236248980156, 6.518787662620648, 6.857644593749409, 7.052805587014809, 7.001410358194948,
        6.812765543392567, 6.660465665270462, 6.601200810000099, 6.605456343933737, 6.631714429400116, 6.65720863623562, 6.675589171192815, 27.66828171042476, 27.512860372185084, 27.21614710318585, 25.908599299894558,
        15.100840331808298, 7.149451709978207, 6.754733232987338, 7.206746515811111, 7.037797571504285, 6.742661696890872, 6.542006638326324, 6.333522795767258, 6.199043835816956, 6.253234382295375, 6.518785795954045,
        6.857642727082804, 7.052803720348209, 7.001408491528346, 6.812763676725966, 6.660463798603855, 6.601198943333495, 6.605454477267132, 6.6317125627335125, 6.657206769569018, 6.675587304526212, 27.96829524996009,
        27.84142255114119, 27.599042613743723, 26.407806794782918, 24.814049466877396, 17.01404946565236, 6.567055979526588, 6.6480431143533965, 6.826192653730786, 6.7148768338282725, 6.534149292964976,
        6.331125596905151, 6.198715463277195, 6.2532245012958665, 6.518770507076327, 6.857641393756364, 7.052802387014716, 7.001407158194854, 6.812762343392471, 6.660462465270365, 6.601197610000005, 6.605453143933642,
        6.631711229400019, 6.657205436235524, 6.675585971192719, 28.629581270620793, 28.736218040125955, 28.062756586751775, 27.42826908441525, 26.603796066532738, 24.96675356293417, 20.35045035227182,
        6.888954796200678, 6.8350001584802245, 6.706540553713, 6.5265144165078866, 6.325778474776762, 6.196094459662534, 6.252485463210866, 6.51870848267947, 6.857650854230635, 7.052796833068352, 7.0014063581941715,
        6.812761543392451, 6.660461665270343, 6.601196809999979, 6.605452343933619, 6.631710429399996, 6.6572046362355035, 6.6755851711926955, 26.545284900299794, 26.5180448812733, 26.372833340294708, 26.312856152239878,
        25.989164245650784, 25.743901453836326, 25.180010343618264, 20.85937406722189, 8.153502777777245, 6.723370089698901, 6.53317986522187, 6.327342755056741, 6.195249177550237, 6.2513833291271155, 6.5183961066328475,
        6.85777107313216, 7.052846644159507, 7.001407098651924, 6.812765675013985, 6.66046139860257, 6.601196543333304, 6.605452077266943, 6.631710162733321, 6.657204369568826, 6.675584904526021, 24.89534476746986,
        25.26177157642744, 25.204577156431263, 25.162434505349424, 25.09933634306674, 24.95651933697571, 24.53636441517888, 22.57762804610336, 18.697617662481683, 10.676957140619965, 6.664739862886746,
        6.343994974070867, 6.20170727256385, 6.253724929813804, 6.519851979838674, 6.8590805722833865, 7.053612690684166, 7.001647785780443, 6.812808634650244, 6.6604554696038045, 6.601199620409979, 6.6054523439343225,
        6.631710429399996, 6.6572046362355035, 6.6755851711926955, 19.62820162402263, 19.625149816019327, 19.821767058455443, 19.52581729251785, 19.644272859218653, 19.66110604812745, 19.353038355196066,
        17.622027132706155, 16.048391974703414, 11.612968183539722, 8.095681886435889, 6.548586227549483, 6.227510528767645, 6.2646421274628326, 6.526955554114705, 6.865262101912202, 7.057200899449496,
        7.003155348269707, 6.813233477463293, 6.660530923145209, 6.601195915008331, 6.605460418861355, 6.6317116268578085, 6.6572054362361, 6.675585971192719, 12.299314942545681, 12.152114095411475, 12.250123584907286,
        12.217628984603204, 11.89093663018963, 11.75428093249067, 11.6049736074316, 11.262944126396276, 10.685084955404559, 9.770129122475081, 7.884246020394566, 6.92291190533161, 6.351259326209423, 6.3206123059657235,
        6.5588213516817415, 6.885796800777523, 7.06955217432734, 7.008578845844719, 6.815135389081813, 6.661111029305489, 6.601353553929998, 6.605471518908821, 6.631702703679536, 6.65722192385097, 6.675588579917617,
        9.41446583956394, 9.396018722120743, 9.364318393522524, 9.315139934242463, 9.25239062938282, 9.183225901601213, 9.087655395851638, 8.950484555479667, 8.726060295435369, 8.450105358515332, 8.039752349268154,
        7.5884482957370984, 7.132557515252536, 6.807726115645447, 6.799409839678037, 6.977748689250095, 7.111662907939615, 7.025946712068689, 6.821341139114201, 6.66300840876234, 6.601927626759474, 6.605656510397707,
        6.631765710638987, 6.657203361211749, 6.6755793373907775, 10.403455724650215, 10.396370003979758, 10.38427405566072, 10.364660330491526, 10.33319061955553, 10.292191484502505, 10.233241911717748,
        10.145924042927764, 10.00909437718452, 9.796983796213176, 9.480956188403589, 9.047381978835624, 8.511668241656865, 7.995315069812534, 7.621955618250639, 7.4060211007224215, 7.2801021903583365, 7.083098826752794,
        6.840241733073391, 6.669087336214273, 6.603864215239391, 6.606282060336629, 6.631950170425348, 6.657285793588525, 6.675579096993432]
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
      total_cost: [31.214240868620397, 31.667745122261962, 33.349046255197855, 31.44882848124703, 19.543316095074925, 13.535252316283751, 12.068277179502385, 11.025072312530947, 10.357006825309336, 9.967580101459607,
        9.838068879834431, 9.734833760675887, 9.798561632918137, 10.196512741683547, 10.895708044243007, 11.595995479480964, 11.964135954013331, 11.907317408894844, 11.56762477637463, 11.112786924609603,
        10.703931636629683, 10.446178236189725, 10.34251338550588, 10.320278453447798, 10.32438546234168, 28.55532098137228, 29.022962812754958, 29.40414646660046, 26.925686363241986, 20.094518553946042,
        13.341580027290824, 11.795610336412402, 10.922883888933669, 10.358657324557887, 9.967123027380623, 9.83805621703359, 9.734831458961064, 9.79855933514286, 10.196510449897305, 10.895705762425223,
        11.595993214627489, 11.964133704013449, 11.907315158894965, 11.567622526374748, 11.112784674609719, 10.703929386629806, 10.446175986189846, 10.342511135506, 10.320276203447918, 10.324383212341798,
        27.843548179469643, 27.454672334862245, 27.793768710624764, 27.08009374099745, 23.331300336468036, 11.41282998616585, 9.784454335536362, 10.316950821469245, 10.27936328089129, 9.960835627489827,
        9.837495174528227, 9.734794962720676, 9.798556574141903, 10.196508667393333, 10.895703987678022, 11.59599145307475, 11.964131954013512, 11.907313408895025, 11.56762077637481, 11.11278292460978,
        10.703927636629864, 10.446174236189904, 10.342509385506059, 10.32027445344798, 10.324381462341861, 27.800362280004414, 27.739397406273508, 27.583190627379132, 27.47322609456505, 26.835285448254055,
        23.218187911371807, 10.27270514314551, 9.622728769981261, 9.962516226621664, 9.954559510548497, 9.833253263332011, 9.733509290219612, 9.798365614131653, 10.19648967680341, 10.895698230038404, 11.595990194821137,
        11.96413070401336, 11.907312158894875, 11.567619526374655, 11.112781674609634, 10.70392638662972, 10.446172986189755, 10.342508135505911, 10.320273203447824, 10.324380212341714, 28.080606468067575,
        28.074517701040786, 28.055523697385194, 27.976815903604223, 27.919640768939917, 27.512337911721772, 25.665243220210588, 10.127188828064314, 10.056385799066097, 9.957672509161284, 9.830365222220971,
        9.731067918401965, 9.797292724702563, 10.196179818536638, 10.895658298292087, 11.595987985584234, 11.964131048033478, 11.907311408885302, 11.567618776374637, 11.112780924609611, 10.703925636629695,
        10.446172236189732, 10.34250738550589, 10.320272453447805, 10.324379462341692, 28.306683634483104, 28.318980894985778, 28.318185932184953, 28.357421646601587, 28.253913478631194, 28.1588813673114,
        27.8087879258213, 26.658890183309598, 13.519306849966773, 9.979911163759555, 9.840050562120279, 9.734101723673291, 9.798139254865875, 10.196136105974594, 10.895609329045918, 11.5959683705135, 11.964103440274469,
        11.907312679989278, 11.567623199524757, 11.112780674599163, 10.703925386629683, 10.446171986189727, 10.342507135505882, 10.320272203447795, 10.324379212341684, 27.344887478222464, 27.320213949437285,
        27.305505388107942, 27.400481544088844, 27.474944773472433, 27.56585387605765, 27.249760787689585, 26.378371300464817, 21.94999884249089, 14.506589776364727, 9.857923733207109, 9.748955799597178,
        9.807210347435657, 10.200139730055577, 10.8969270103128, 11.596399199623688, 11.964259615947272, 11.90735176169443, 11.567636120984806, 11.11277590269644, 10.703919808144752, 10.446172236185408,
        10.342507385505888, 10.320272453447805, 10.324379462341692, 22.400023419002768, 22.344934145831722, 22.352086550938584, 22.31798488417946, 22.18534538951204, 22.065926310390047, 21.746127611250174,
        21.068196344544074, 19.407423115488935, 16.290028170585202, 11.988031194831228, 10.158755588181787, 9.840160274527804, 10.218670588695094, 10.903142181995586, 11.599373959945579, 11.965415237277295,
        11.907820485600153, 11.56779061573748, 11.112828384041508, 10.703929114940742, 10.446179538785952, 10.342510289102824, 10.3202732034476, 10.324380212341714, 15.64229554617391, 15.628727257569288,
        15.578786148118157, 15.52528436099348, 15.433716566187424, 15.30116327494336, 15.102055173513483, 14.708647566677277, 14.19467321648076, 13.401811756611767, 12.453516130356945, 10.94032377312519,
        10.148542736889103, 10.3075285476756, 10.930357025187895, 11.610017335142114, 11.9699564935614, 11.909840624220964, 11.568640018786594, 11.113168980575784, 10.704050745612593, 10.446225713468525,
        10.342522116333592, 10.320283748322524, 10.324378673767399, 13.691940631587022, 13.682994339294954, 13.66752757547562, 13.641486182781025, 13.595066783999478, 13.520762683871675, 13.407837161137525,
        13.239900386405274, 13.004000469259799, 12.634450728179933, 12.106930906123084, 11.377910869557635, 10.655308378400793, 10.647938849019079, 11.059050021275777, 11.646894901525043, 11.985366667869506,
        11.916823959205685, 11.571722077558777, 11.114431441671936, 10.70452028877332, 10.446347799724368, 10.342535791293185, 10.320294852737202, 10.324391274631703, 12.874411258785031, 12.87030495353954,
        12.863141289559591, 12.850603653800063, 12.829512286994445, 12.792754313244119, 12.729405101085925, 12.62721090629288, 12.46978831879807, 12.242413825844102, 11.93877997171855, 11.590884811886987,
        11.301898430212278, 11.194649038452424, 11.406599229180987, 11.7988413915234, 12.030171170385504, 11.938479907618385, 11.581410298374179, 11.118514833562017, 10.706007532166243, 10.44687370332989,
        10.34274480385553, 10.320344480957788, 10.324391227885243]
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
      total_cost: [23.375719162848377, 23.167280827192247, 23.036621417354088, 20.544063649249757, 14.264182395080777, 9.122604470747135, 7.700134840135232, 7.0221496943028345, 6.201112482569855, 5.859700542569216,
        5.69389932525869, 5.532826302955035, 5.494298226597663, 5.708173950812599, 6.115907913901848, 6.481844132636333, 6.576768689332611, 6.369112639055672, 6.027287407132051, 5.745074659727587, 5.5887315329286436,
        5.530192575296156, 5.519373096151932, 5.524225730880998, 5.53137325007878, 22.296719632264228, 21.33239233863239, 20.78022825334939, 18.331213066742816, 13.782032677254776, 8.686650735616324, 7.484904976741196,
        6.907046485512269, 6.208100687706632, 5.8596739203790715, 5.693904279667795, 5.532823853440223, 5.494295782765092, 5.708171516067162, 6.115905487943533, 6.4818417179235395, 6.576766284090226, 6.369110239055802,
        6.02728500713218, 5.745072259727715, 5.58872913292877, 5.530190175296282, 5.519370696152057, 5.524223330881125, 5.531370850078903, 22.31712219140098, 21.92247958800352, 21.049737639538176, 20.03077052176505,
        15.11568085863853, 6.922417849685171, 6.073461488406288, 6.2825150273262285, 6.069205874807784, 5.852145980097271, 5.693142128966306, 5.53279229997812, 5.4942954089606975, 5.708169622351356, 6.115903601087032,
        6.481839839813556, 6.576764413346115, 6.3691083723891975, 6.027283140465574, 5.745070393061113, 5.588727266262168, 5.530188308629678, 5.5193688294854555, 5.5242214642145235, 5.531368983412304, 21.85985503841771,
        21.968559535060454, 21.608909357648812, 19.752279018045805, 19.063864491970755, 15.37112285112044, 5.936811924418672, 5.688853559737193, 5.862366919709454, 5.847741536505189, 5.686861689427195,
        5.530836342978712, 5.493972035048425, 5.7081519874112905, 6.115898808233583, 6.481838498298776, 6.576763077100116, 6.369107039055707, 6.027281807132086, 5.74506905972762, 5.588725932928674, 5.530186975296187,
        5.519367496151963, 5.524220130881031, 5.531367650078809, 21.227484978026343, 21.650725996965996, 21.51930608625594, 21.23296909346076, 19.62631101433226, 19.26799863745964, 15.851328300999784, 6.068866155632232,
        5.9652399596666354, 5.839379467250274, 5.679722648303208, 5.5260693179579805, 5.4915952587608166, 5.707471771755842, 6.11578934564496, 6.4818337946946745, 6.576767920046874, 6.369106239047576, 6.02728100713206,
        5.745068259727596, 5.588725132928652, 5.530186175296164, 5.5193666961519385, 5.524219330881007, 5.531366850078788, 20.353809437918706, 20.303839953726815, 20.22147085584012, 20.47512945570561, 19.71254641079732,
        19.094383922968866, 18.659790894336968, 15.426002196500844, 6.9111320440570685, 5.857851101600982, 5.684215180173199, 5.525748312408164, 5.489986966476122, 5.706128017462507, 6.115157062862242,
        6.48170814717652, 6.576738436637604, 6.369090265165097, 6.02728212029332, 5.745067993054457, 5.588724866261978, 5.5301859086294884, 5.519366429485263, 5.524219064214333, 5.531366583412111, 19.438286753512713,
        19.388818152950147, 19.35385974402967, 19.28654209611676, 19.132393947821008, 18.246104045487254, 17.451008252194892, 15.46898280161438, 11.860628957498704, 7.386043847252773, 5.784699127396, 5.532391229534616,
        5.492929422513638, 5.707033746252893, 6.115168612899061, 6.481502534524444, 6.576590534226516, 6.369042130300555, 6.027270672718593, 5.745069638974552, 5.588728341708351, 5.530186175294929, 5.5193666961519385,
        5.524219330881007, 5.531366850078788, 12.87076257537895, 12.760155594671488, 12.52562490208278, 12.739364639797916, 12.85148641103474, 12.28802278521997, 12.016695255497133, 10.90151547406252, 9.115885908821681,
        7.377082482740476, 6.50973712875559, 5.766723001296912, 5.49998189240974, 5.71135716130408, 6.117544939422362, 6.482457001751467, 6.576788011427178, 6.369057284739793, 6.027252659700023, 5.7450642059381085,
        5.5887253944078905, 5.530188454447655, 5.519366090979506, 5.524220130881067, 5.531367650078809, 8.49329596824063, 8.467870679835766, 8.422146955833206, 8.344279558090065, 8.242734077016921, 8.081418036707962,
        7.903023526307313, 7.585803268246994, 6.714061368021355, 6.4565116609996505, 6.1367227498812245, 5.775878773411306, 5.532120913648237, 5.720448200746043, 6.123043222584456, 6.48550802303585, 6.578443496156931,
        6.36949021101334, 6.027338380393585, 5.745048477933254, 5.588712119709878, 5.530184741250195, 5.519361567998932, 5.524224510695192, 5.53136947635837, 6.923084710387531, 6.9102631603299125, 6.887197424256336,
        6.8495339525235455, 6.802379861153147, 6.7296052493150444, 6.6344011775030225, 6.512070075251566, 6.352197589344425, 6.172069568845735, 5.942622275576658, 5.714206764073184, 5.592200704535024, 5.74994015225143,
        6.137649859336539, 6.493140818966486, 6.581631513765529, 6.370797208692279, 6.0277791827521945, 5.745210185671327, 5.588781494133421, 5.530164113275486, 5.519380399201161, 5.5242175901635475, 5.53137420888579,
        6.8882364811711065, 6.883616335740948, 6.8751615733374045, 6.861100148858447, 6.837578151044022, 6.800415669889525, 6.742308170710318, 6.658308119032063, 6.540469631656161, 6.373113475307553, 6.160583954337263,
        5.933885635762277, 5.789575038942425, 5.878037615819701, 6.197888462240349, 6.515953468738324, 6.589849329092124, 6.373351170567853, 6.028799039602542, 5.745601737914036, 5.5889713241324515, 5.530279579308294,
        5.5193894673401145, 5.524237171093806, 5.531383053967502]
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
      total_cost: [15.177434957967057, 11.036584757315813, 8.837973847399894, 9.054126128069335, 7.655991162947532, 5.947521302435425, 6.095746008030595, 5.057157482838948, 3.2375291538832203, 2.9797800437187942,
        2.9793526947593323, 3.0237939220654106, 3.1779562622198427, 3.4853399134730396, 3.8800391881418226, 4.214191972624137, 4.393564406324522, 4.46000912016814, 4.510134198649902, 4.577456438905351,
        4.644782551585819, 4.697095072965213, 4.732313335320829, 4.754202592454861, 4.767229791983851, 16.950856282134136, 14.635590690237358, 9.964204375504606, 6.61255381036669, 5.134914166131997, 5.428123871977369,
        5.450226066563232, 4.847042202150507, 3.2385466065216284, 2.979500988297459, 2.9793482402859315, 3.0237894220652017, 3.1779517622200815, 3.4853354134732784, 3.8800346881420613, 4.214187472624376,
        4.39355990632476, 4.4600046201683785, 4.51012969865014, 4.57745193890559, 4.644778051586058, 4.697090572965451, 4.732308835321068, 4.7541980924551, 4.767225291984089, 15.460575061129948, 14.137549153777798,
        12.449513917526383, 9.48559068811605, 3.6570343748682657, 2.9259666632175505, 3.5053402046529194, 3.8591918104347958, 3.2156567434577856, 2.9790143691288797, 2.979338777916971, 3.0237856216754047,
        3.1779478731419317, 3.48533191347956, 3.8800311881421816, 4.214183972624493, 4.393556406324879, 4.4600011201684975, 4.510126198650259, 4.577448438905709, 4.644774551586176, 4.697087072965571, 4.732305335321189,
        4.75419459245522, 4.767221791984209, 15.227876156430101, 15.118526357835563, 13.565081686968133, 12.105805176571625, 8.966036019946307, 4.3488111652277865, 2.8276963838709164, 2.906406810126785,
        2.967033513667024, 2.9799411003037526, 2.9792379739636776, 3.023805835736883, 3.177956164581558, 3.4853309946000626, 3.880028826539053, 4.214181472631656, 4.393553906324581, 4.4599986201682, 4.510123698649961,
        4.57744593890541, 4.644772051585878, 4.697084572965274, 4.732302835320888, 4.75419209245492, 4.76721929198391, 15.230647864338556, 15.181798424748301, 14.50208913909784, 13.377204060183523, 12.74093743511378,
        8.801235240149312, 5.882079490151343, 2.995869105467556, 2.989070918935931, 2.978900104931768, 2.979194174134641, 3.0239680991698297, 3.178100791462607, 3.485408867148616, 3.8800480699901168, 4.214181750620621,
        4.393552296246052, 4.459997120171444, 4.510122198649914, 4.577444438905367, 4.6447705515858315, 4.697083072965229, 4.732301335320847, 4.7541905924548775, 4.767217791983866, 15.819178046153494, 15.50317882984347,
        15.387365216178665, 14.397517483377259, 14.384778847804647, 14.165075868309858, 10.46979377664214, 7.212571394976362, 3.2785254668182495, 2.981035953318662, 2.980344970677705, 3.024878674750451,
        3.178787243941794, 3.4858795124541713, 3.8803113084268643, 4.2142792574740335, 4.3935673448508, 4.459998311161626, 4.5101218373625915, 4.57744393890796, 4.644770051585818, 4.697082572965213, 4.732300835320831,
        4.754190092454861, 4.76721729198385, 15.32158151381132, 15.300678982677825, 15.254058192978498, 15.150589557914692, 14.798700306733528, 14.503544873906785, 11.869347316414599, 10.502203948057014,
        7.790391793688387, 5.982911399511902, 3.0013772643654706, 3.0286510276997927, 3.1812558385415968, 3.487640367543435, 3.8813966495717103, 4.214825126996442, 4.3937790204638825, 4.4600541204140205,
        4.510130729928801, 4.5774448099396325, 4.644770592789022, 4.697083072966648, 4.732301335320845, 4.7541905924548775, 4.767217791983866, 11.705358801537981, 11.677055119248232, 11.651337734141293,
        11.58255572115071, 11.130043369523897, 10.436678901183482, 10.088846026860743, 9.699468055941104, 7.702980590670403, 6.620533451208287, 4.878413880222487, 3.0900730920703174, 3.191757436618216,
        3.49363850259806, 3.8851064513283493, 4.2167764576372635, 4.394648213639628, 4.460390921696263, 4.5102420640533, 4.5774692063314175, 4.6447730369658595, 4.697085043249153, 4.732302841935963, 4.754192092455462,
        4.76721929198391, 5.695870853162961, 5.684955905210783, 5.674793453331942, 5.648473402819219, 5.615459875379741, 5.516769109475561, 5.268990693792016, 5.152157319347039, 4.90038631008313, 4.49557387150799,
        3.877826223224902, 3.2909665588080017, 3.2329266690154776, 3.5139406146513714, 3.8973403801623774, 4.223281106530621, 4.397577037019614, 4.461577665865493, 4.510685162758096, 4.57762505776656, 4.6448208261892345,
        4.697095497989553, 4.732306701140122, 4.7541950308136105, 4.767221792742758, 3.808714574087421, 3.8026105062747475, 3.7911441900883096, 3.7668383776097936, 3.7227781546075946, 3.6774412312830296,
        3.614825525821073, 3.532478883007765, 3.455673644218331, 3.387155457992509, 3.305732052059202, 3.2542702884494767, 3.319412019823748, 3.5655363889641136, 3.9310464566459586, 4.243054135229194, 4.407123060017704,
        4.465517709624028, 4.512180754399772, 4.578162758008875, 4.645008722335988, 4.697156624099976, 4.732323068888078, 4.754203243660532, 4.767224767561574, 3.818597166132446, 3.815977368942274, 3.8113525165878905,
        3.8032264395596536, 3.7889131437855967, 3.763460760522899, 3.7219270247248786, 3.656216314913721, 3.572070707510695, 3.503740555042314, 3.4393930907586685, 3.409765833013099, 3.478637453711452,
        3.6959349923657348, 4.0140688617888145, 4.291922672816874, 4.4328628613432794, 4.477607063720565, 4.517083672051959, 4.579937642294659, 4.645613295119491, 4.697362897656059, 4.7323916614412544,
        4.754229525445848, 4.767233621390634]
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
      total_cost: [9.104179328494082, 4.62681760298531, 3.5019721730786566, 2.5843842909755557, 1.2930535217879626, 1.2916434205172906, 1.2537534572278695, 1.1770129748725542, 1.074103667354432, 1.0101971789442192,
        0.9838661596764371, 0.9737481380577617, 0.9705515459038272, 0.9729353837862815, 0.9858952060713851, 1.011797025330828, 1.0605132598062017, 1.1581987900655724, 1.3203281483636458, 1.5221360304712142,
        1.7193872855992982, 1.8798142909499278, 1.9938567148163375, 2.0678033484138307, 2.113025431192791, 10.493222124335382, 9.238144719429641, 4.681570525078677, 0.9952990015623715, 1.0710889836771995,
        1.1878113807050672, 1.2119436298143922, 1.1684495466768652, 1.0731482588096755, 1.0100869326912063, 0.9838462319415675, 0.9737394577017043, 0.9705479459040169, 0.9729317837864729, 0.9858916060715758,
        1.011793425331019, 1.060509659806393, 1.1581951900657634, 1.3203245483638364, 1.5221324304714041, 1.7193836855994888, 1.8798106909501187, 1.9938531148165282, 2.067799748414021, 2.1130218311929814,
        12.461071604314043, 10.173547840911787, 9.06987156818034, 4.4800626823595024, 2.0085198956293873, 1.03410048823644, 1.0792781304040524, 1.1136819395475954, 1.0610475617135862, 1.0080755620569557,
        0.9836694045605588, 0.9736855389845201, 0.9705603173689755, 0.9729289837705061, 0.9858888060716718, 1.0117906253311142, 1.0605068598064882, 1.1581923900658588, 1.3203217483639316, 1.5221296304714997,
        1.719380885599584, 1.879807890950214, 1.9938503148166238, 2.067796948414116, 2.113019031193077, 13.101111221202249, 12.189575069981199, 10.973526057275322, 10.237932661891277, 6.39124594444478,
        3.5405071778485957, 1.0845050562072287, 1.047395424478783, 1.0282572655102693, 0.9995993925122578, 0.9819048265155659, 0.9735084317447128, 0.9705505205352968, 0.9729239925174631, 0.9858845507287496,
        1.0117886253268178, 1.0605048598062499, 1.1581903900656205, 1.3203197483636928, 1.5221276304712614, 1.7193788855993457, 1.8798058909499749, 1.9938483148163852, 2.067794948413878, 2.1130170311928373,
        14.617712038437952, 14.513188725122468, 13.276034910427711, 12.125413973767262, 11.041371374818908, 9.942098910828623, 4.499495359709112, 1.8451581645219846, 1.0327982690958135, 1.000434888653142,
        0.9818839932470947, 0.9732827490215192, 0.9706467632768984, 0.972956396877042, 0.9858551634356889, 1.0118467551681063, 1.060507504767341, 1.1581891900662231, 1.3203185483636566, 1.522126430471226,
        1.71937768559931, 1.879804690949939, 1.9938471148163495, 2.0677937484138424, 2.1130158311928025, 15.175734129955627, 15.191114124463072, 14.604300675160902, 13.193107636402841, 12.347539459054078,
        11.647691049424719, 10.440241147806473, 6.448142522708542, 2.807613364499253, 1.061900665766198, 1.0050951064787321, 0.9794395423248434, 0.9726776700343308, 0.9734625226738592, 0.9859559946980402,
        1.0118838414449423, 1.060513319784095, 1.1582669224495479, 1.3203181538223696, 1.5221260304742257, 1.719377285599297, 1.8798042909499273, 1.9938467148163372, 2.0677933484138302, 2.1130154311927902,
        14.259174337636246, 14.010344272661044, 13.769805268473492, 13.155242797824176, 13.06665360488101, 11.868419041826666, 11.814517903439633, 10.539411606254003, 9.588313941823447, 4.430062066444364,
        1.065498354686377, 0.9992847422916127, 0.9838488450803542, 0.9775017607644808, 0.9868937788298315, 1.0121099601514474, 1.0606796713973463, 1.1582256948590879, 1.3203382627575937, 1.522138102314757,
        1.719377589038448, 1.8798046909520563, 1.9938471148163508, 2.0677937484138424, 2.1130158311928025, 13.341391463778868, 13.00133393719902, 12.874207008423193, 12.911684169211032, 12.817728490964326,
        12.164158314609274, 11.527153202630736, 11.450313479634243, 10.396974960824142, 9.93807245265013, 5.570511325079773, 1.3050421191609538, 1.051607483511058, 0.9974288894532339, 0.9916220472089917,
        1.013549553966788, 1.0614478477828095, 1.1585938082077782, 1.320503519720744, 1.5222192415764626, 1.7193585842366974, 1.8797954224566724, 1.993848318243425, 2.067794948414772, 2.113017031192838,
        12.870225114550363, 12.806753055380502, 12.693450833857382, 12.703133363039875, 12.185113343565883, 12.35902279248732, 12.220285374170185, 12.13788428115053, 10.988575587425856, 10.108080862395854,
        8.015472126703532, 3.536068401830314, 1.438807186431265, 1.1133347688086672, 1.0177332119615785, 1.0189329986034334, 1.064062793718955, 1.1600192167060617, 1.3211051347161693, 1.522403932209499,
        1.7194860125244953, 1.8797727064337364, 1.9938217019809965, 2.0678255093034634, 2.113019032475255, 9.97396963016426, 9.959925489263153, 9.927308201060148, 9.838373479162701, 9.670479578507443, 9.583280107409797,
        9.490899585699502, 9.40354431255278, 8.931938830295339, 8.011531679103284, 7.091331239567749, 4.400384855504779, 2.197801936221309, 1.4662550842862108, 1.1488610050631525, 1.0521679021313615, 1.072439752639139,
        1.1641120362779271, 1.3232351120722194, 1.5233845017619587, 1.719750980361919, 1.8799415345172632, 1.993824528943852, 2.067787069802775, 2.113024382895532, 5.082701012831693, 5.07814530263197, 5.0699615783600835,
        5.055245872355638, 5.029225565688519, 4.985719124776886, 4.925079632820111, 4.797172490580251, 4.563937310207173, 4.14690126714393, 3.639667682850513, 2.9945957746256795, 2.564895374649657, 1.8903079149717308,
        1.4343004378477657, 1.1767018974281191, 1.1118832369774616, 1.176688790670298, 1.328933622629256, 1.526038122371998, 1.7208260754307299, 1.8803005888749922, 1.9940017393363934, 2.0678535953833306,
        2.1130180067904663]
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
      total_cost: [27.097392173036823, 27.861578339164577, 28.947977880477072, 28.232520272499674, 23.86471927622816, 21.39722582249348, 17.25846144878104, 16.33579869679314, 15.751985333411993, 14.47985389969626,
        12.502425715559891, 9.64753417252013, 6.321137791695401, 3.3948853648377635, 1.5514865008049834, 0.7025119913979255, 0.37947870085668484, 0.26760541011669225, 0.2306239487355493, 0.2184326533909826,
        0.2144227805141414, 0.21320904243235553, 0.21277659713719546, 0.21277271901524383, 0.21255941675265858, 26.307106466289685, 26.05923909329198, 25.798293454786354, 25.03642178594787, 24.048095780884292,
        22.548881235666087, 17.457857192747504, 16.30819864131855, 15.746971548294457, 14.479641250411692, 12.502416665775046, 9.647530392316165, 6.3211341916955925, 3.394881764837955, 1.5514829008051743,
        0.7025083913981162, 0.3794751008568756, 0.267601810116883, 0.23062034873574003, 0.2184290533911733, 0.2144191805143322, 0.21320544243254624, 0.21277299713738623, 0.21276911901543455, 0.21255581675284932,
        26.358933899701253, 26.165548633878473, 25.757213773324704, 25.217018219486867, 24.15636626381187, 22.32069908711931, 17.523765480346384, 16.28646324594404, 15.72567728430628, 14.469695743496143,
        12.499729229249635, 9.647322522639069, 6.321151001855845, 3.3948789646643047, 1.5514801008052692, 0.7025055913982117, 0.3794723008569709, 0.2675990101169784, 0.23061754873583543, 0.21842625339126864,
        0.21441638051442763, 0.21320264243264164, 0.2127701971374816, 0.21276631901552984, 0.21255301675294475, 25.723810574847498, 25.596087009306583, 25.438769250947797, 24.91518446468508, 23.70219255066996,
        21.390236256451242, 17.109016845815955, 16.53226282513057, 15.720282462080236, 14.441398402386795, 12.478026824958029, 9.636559533638176, 6.318855945614133, 3.3948013588697794, 1.5514669868186246,
        0.7025035913451648, 0.3794703008567329, 0.26759701011674, 0.230615548735597, 0.21842425339103025, 0.21441438051418918, 0.21320064243240325, 0.21276819713724315, 0.21276431901529147, 0.21255101675270627,
        23.419130234212027, 23.288518532571167, 22.99624567048307, 22.46625077878292, 21.64496206912657, 20.77722616131569, 18.74844946515973, 16.657381408843673, 15.756304615534258, 14.43659564012847,
        12.454234481186798, 9.610315863304557, 6.301208968344604, 3.388655669751303, 1.5506162649613549, 0.7024701772579949, 0.3794812375898227, 0.267595810101976, 0.23061434873556133, 0.2184230533909945,
        0.2144131805141533, 0.21319944243236744, 0.21276699713720745, 0.2127631190152558, 0.21254981675267046, 20.593245930482645, 20.548356061518913, 20.472179014893808, 20.204479172382488, 19.963570394253768,
        19.544837273436958, 18.53052197639434, 17.070519296300986, 15.743407993403803, 14.428376932117889, 12.448646154063567, 9.598262356980893, 6.284444414943345, 3.3749579036941966, 1.5443466216218809,
        0.7010054194972994, 0.3793544776281817, 0.26755855308427895, 0.23061501390932315, 0.21842265338660008, 0.2144127805141415, 0.21319904243235552, 0.2127665971371955, 0.2127627190152437, 0.2125494167526586,
        18.07892614268621, 18.042671997850743, 17.93135556305037, 17.80914363653764, 17.613783027470678, 17.37237395798532, 17.044697890078155, 16.57389684881108, 15.71641508811268, 14.411643088020027,
        12.44049099563831, 9.59624463102499, 6.282850740844891, 3.3710659632940825, 1.5398493122522372, 0.697929230475487, 0.37785755077241184, 0.2672417253696372, 0.2306139159612202, 0.2184589101291081,
        0.2144136240431318, 0.21319944243101308, 0.2127669971372074, 0.2127631190152558, 0.21254981675267046, 17.770804734413954, 17.737142998833296, 17.685582915366172, 17.604256440118615, 17.463513202811246,
        17.27620076652205, 16.986001251589666, 16.469997849079373, 15.650472405413243, 14.381026313750663, 12.422407946526251, 9.58603468834696, 6.282563267271863, 3.3762520585183475, 1.5440122721485032,
        0.6990297973269534, 0.377516979616914, 0.2668754520303556, 0.23028245193914004, 0.2184202684007059, 0.2144529050521074, 0.21321201659185188, 0.21276819531573363, 0.21276431901486503, 0.21255101675270616,
        17.240151766744884, 17.218215874049925, 17.178460842101, 17.10806145552551, 16.995399842125707, 16.828972824416947, 16.57171972351674, 16.115845854698748, 15.385577569866415, 14.220521045319703,
        12.318850162711753, 9.524958768883744, 6.255932394029367, 3.370552424220016, 1.5479157407652229, 0.7037429009102985, 0.38002045445996935, 0.26742418884015207, 0.2302228568729189, 0.21825338310431,
        0.2144022162857359, 0.21313645534896297, 0.21277478589286147, 0.21277665054016356, 0.21255301617869424, 16.202221744324344, 16.18719641171618, 16.15631111279771, 16.103561366416923, 16.01725805039318,
        15.875005163789728, 15.646905881800983, 15.272068809391467, 14.678733383807648, 13.677222457437797, 11.926313246919015, 9.281938085553591, 6.137113665272525, 3.326880207173628, 1.5362508230833247,
        0.7030278554509483, 0.3822754737021194, 0.2692535425911997, 0.23131973104899134, 0.21847078590995117, 0.21444932402712044, 0.21304310322563355, 0.2126899038182204, 0.21276016803753964, 0.2125142705990451,
        13.957420605176024, 13.948673708602017, 13.933023370715151, 13.90549212232439, 13.856450616093422, 13.769856956383464, 13.61841832663233, 13.346899389341157, 12.886388331190844, 12.07491328649269,
        10.671409143179085, 8.487812820574428, 5.7468873956567625, 3.1809734594391803, 1.4942258026641584, 0.6921796719093544, 0.3795811570162202, 0.26944769989921974, 0.23188970046421548, 0.21895600765480133,
        0.21465981088683755, 0.21315709191877077, 0.21276076019226178, 0.2127370616813571, 0.2125376122641461]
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
      total_cost: [29.300385280437574, 29.934322491457156, 29.0802562057713, 27.386749832672532, 19.30452458863181, 12.613972150247806, 10.698155272998735, 9.11017424863124, 7.894929558721883, 7.694681501695363,
        7.665625487891537, 7.704600297145742, 7.923973833041198, 8.42552877668874, 9.128706759828951, 9.743565812930555, 9.937569527318955, 9.626839588868517, 9.103084178620039, 8.722785871709084, 8.555553881726986,
        8.52773811965157, 8.548210336922399, 8.574092865937937, 8.593783264221475, 26.202599360453387, 24.06326706470571, 24.35382938982867, 24.139651012064, 17.729343462895354, 11.413510564076413, 10.040825472352806,
        8.965875948396008, 7.8946137427106295, 7.6945590378866635, 7.665619804346188, 7.704596696883997, 7.923970233041388, 8.42552517668893, 9.128703159829142, 9.743562212930746, 9.937565927319142, 9.626835988868706,
        9.10308057862023, 8.722782271709274, 8.55555028172718, 8.527734519651759, 8.54820673692259, 8.574089265938124, 8.593779664221666, 25.60762388871522, 25.345175999211957, 23.768068294099294, 20.71171211199184,
        14.710403191929005, 8.231915651931379, 7.628174595412894, 7.808022796819184, 7.731167808224586, 7.6867326913183565, 7.663540508873544, 7.704366996408798, 7.923969215902229, 8.425522376527274, 9.128700359829235,
        9.743559412930843, 9.937563127319244, 9.626833188868797, 9.103077778620325, 8.72277947170937, 8.555547481727274, 8.527731719651854, 8.548203936922684, 8.574086465938223, 8.593776864221763, 26.182367411188054,
        26.031495521723407, 25.48907188323196, 22.856057169293887, 20.43056450203011, 17.54164978067002, 8.299745598145318, 7.205346875376708, 7.566771618565246, 7.6487095580957725, 7.639415237309717, 7.694929644536172,
        7.921439129683775, 8.42539643416983, 9.128702233120174, 9.743557412882602, 9.937561127319, 9.626831188868564, 9.103075778620088, 8.722777471709133, 8.555545481727036, 8.527729719651616, 8.548201936922446,
        8.574084465937982, 8.593774864221524, 27.189517864405065, 27.09800550980061, 26.497556340753135, 25.315633655486945, 22.550970569265154, 20.22785711990812, 17.939977290960005, 12.959130656657726,
        7.69675128165376, 7.625848128516063, 7.599215058221179, 7.656300956951043, 7.90193108635599, 8.419818448248288, 9.127843698869162, 9.743538310710157, 9.937556977440122, 9.626829988854315, 9.10307457862005,
        8.722776271709098, 8.555544281726998, 8.527728519651578, 8.548200736922409, 8.574083265937949, 8.593773664221487, 27.570132534575645, 27.372449647972374, 27.147259021682753, 26.769790473650847,
        25.347626557523014, 22.624938115459262, 19.82073324449036, 18.645448905822235, 15.596301186340192, 8.534809749025836, 7.633282405723315, 7.657315343628983, 7.891754492490631, 8.409714141945123,
        9.122354277223183, 9.742025928318533, 9.937434465221102, 9.626787498682754, 9.103067893360784, 8.722775871703115, 8.555543881726987, 8.527728119651568, 8.548200336922399, 8.574082865937932, 8.593773264221475,
        25.879153494760835, 25.656016797516386, 25.328534640584657, 24.87670423786266, 24.395448363925908, 23.384851722021576, 21.07505638679989, 19.11210867682257, 17.548824290778914, 16.12955739453289,
        11.268885409598859, 7.839482320504289, 7.917458788171212, 8.418575520734038, 9.124716983453013, 9.74140572195716, 9.937208492773733, 9.626873243947095, 9.103132461508674, 8.722810927852096, 8.555538469116234,
        8.527728519651165, 8.548200736922409, 8.574083265937949, 8.593773664221487, 23.26661462457691, 23.1669746717793, 23.04375144950547, 22.820564710591494, 22.60636442093316, 22.279744959699958, 21.335401385547886,
        20.207146643706025, 19.061449514284078, 17.024362981522575, 14.1886111813395, 11.375471989341468, 8.966962973882175, 8.509790742121218, 9.154046991627263, 9.752361074689418, 9.941065897526647, 9.628313415959118,
        9.10360612416555, 8.7229095539624, 8.555584080653603, 8.527729995664727, 8.548200229566735, 8.574084465938258, 8.593774864221524, 20.353291468687203, 20.306538638137035, 20.226727205439804, 20.081572316560788,
        19.647626618794863, 19.342221789584872, 18.91832557822079, 17.781297367661022, 16.900560501689554, 14.874519256036496, 13.93250938171903, 12.293906313330957, 11.04929942764382, 9.750028735415027,
        9.288619776715493, 9.798207738332533, 9.957505261917794, 9.634553591060536, 9.105855820617343, 8.723671172203387, 8.555752156246028, 8.527804477674906, 8.54821213469417, 8.574078026072169, 8.593777515765277,
        14.75981654649467, 14.740917404483431, 14.713211319430592, 14.670092927892428, 14.614687044339194, 14.471222449754652, 14.279869511234239, 13.968994945087147, 13.572315111041743, 13.05775885177165,
        12.113028199701105, 11.36268903350023, 10.884641026147799, 10.498926062246964, 9.730980778708755, 9.958302066003572, 10.01653384953991, 9.655531911659338, 9.113331605760562, 8.726270496680725, 8.556614621141687,
        8.528056960280987, 8.548362777001145, 8.57408484563256, 8.593756405460432, 12.037408677594492, 12.033377358271748, 12.02607391521847, 12.0130018634069, 11.989706868237079, 11.948943564042278, 11.908880749003576,
        11.79417330378726, 11.615987285836798, 11.335690396786996, 10.92925405335924, 10.403555179257664, 9.496556416030028, 9.38404508236899, 9.693727783790186, 10.067157149307363, 10.122490678225535,
        9.715863245033598, 9.137662667964388, 8.734815332628711, 8.559403357049154, 8.529010265054774, 8.548635650245973, 8.574197856995879, 8.59381701687042]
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
      total_cost: [22.322593473826206, 22.327907768993203, 22.392328615244022, 20.201699868216316, 15.262440194532958, 10.792070963051435, 9.59034352219349, 8.42338494293213, 7.554339669778435, 7.32067423545459,
        7.28132663959707, 7.302368224727732, 7.49126332964915, 7.932045681391338, 8.525199036066793, 8.976119097846432, 8.980854511968179, 8.480204566980985, 7.783810604730141, 7.271469496119403, 7.024516233914371,
        6.944478521661136, 6.9345292578885775, 6.944054938815873, 6.954543805297382, 20.863225287970746, 20.494076253299568, 20.163924842106525, 18.82235395824956, 14.682614890733486, 10.12798549352445,
        9.193629464531835, 8.29399382334449, 7.5527948856214, 7.320663734396045, 7.281337851325306, 7.302364624187781, 7.49125972964934, 7.9320420813915264, 8.525195436066983, 8.976115497846628, 8.98085091196837,
        8.480200966981176, 7.783807004730329, 7.271465896119595, 7.024512633914562, 6.944474921661327, 6.934525657888769, 6.944051338816063, 6.954540205297573, 19.920627360384977, 19.882997975301283, 18.9822501043069,
        18.48127939396905, 14.201853005214245, 7.524920617995881, 7.318010279423083, 7.563064112517724, 7.366796751341242, 7.314086439623952, 7.280429091932415, 7.302318365974945, 7.491256716721893, 7.932039281359534,
        8.525192636067082, 8.976112697846723, 8.980848111968466, 8.480198166981273, 7.783804204730425, 7.271463096119688, 7.024509833914659, 6.944472121661422, 6.934522857888866, 6.944048538816159, 6.954537405297669,
        20.254679289892604, 20.0200567666865, 19.281321413730744, 18.932001769943362, 18.580627072555256, 14.923502771279574, 6.960114500840216, 6.918273437361074, 7.223584069100085, 7.306941192692077,
        7.27309643563735, 7.300154069377342, 7.490946334951554, 7.9319825541854785, 8.525191713084208, 8.976110697837187, 8.980846111968228, 8.480196166981033, 7.783802204730185, 7.271461096119451, 7.024507833914418,
        6.944470121661183, 6.934520857888628, 6.94404653881592, 6.954535405297431, 20.34450968074338, 20.29995463228262, 20.178091498315332, 20.09615301160928, 19.61666533073862, 19.064873901905784, 17.161749129230074,
        7.394005771826631, 7.352224745990305, 7.302624879688128, 7.265695199653825, 7.295151261691126, 7.4886714387777165, 7.931349414281073, 8.525110904018653, 8.976117149613373, 8.980847958620798, 8.480194966965804,
        7.783801004730147, 7.271459896119415, 7.024506633914383, 6.944468921661146, 6.9345196578885915, 6.944045338815885, 6.954534205297396, 20.597838809767772, 20.556244941288952, 20.546179897155753,
        20.52447168182706, 20.483248614783648, 20.186682348198637, 19.885126828788763, 17.393201143053957, 8.687817151927447, 7.32644735032047, 7.274068175996168, 7.296694414079543, 7.4879338368660395,
        7.930338935048737, 8.524549267212715, 8.975974924523587, 8.980813027340949, 8.48021443842144, 7.783801218091845, 7.2714594961101255, 7.024506233914369, 6.944468521661135, 6.934519257888579, 6.944044938815873,
        6.954533805297383, 20.470402537680933, 20.421800107227877, 19.856725176835194, 19.8064240367326, 19.74594201313783, 19.659652947667297, 18.916375093634972, 17.534910351682164, 14.110312627137581,
        8.88822382472691, 7.313156930737326, 7.304060697752515, 7.494082120453071, 7.93274433389071, 8.52493643549162, 8.975817853749813, 8.980692786006308, 8.480176674151483, 7.7837857763003635, 7.27145112581791,
        7.024506601487396, 6.9444689216597295, 6.934519657888592, 6.944045338815885, 6.954534205297396, 16.103246730192268, 16.054330721077342, 16.011200136363442, 15.938939991591973, 15.840152507146634,
        15.613686498717058, 15.135373270400844, 14.596472620646818, 12.949674476263512, 9.92311497569907, 8.040386255718605, 7.3752928657200325, 7.502434314215184, 7.940541613542337, 8.528090247314086,
        8.97693589159465, 8.980953640942802, 8.480248123913599, 7.783823070980444, 7.271427096359693, 7.02450650823073, 6.944435387300497, 6.934523146561467, 6.944046538815965, 6.95453540529743, 10.806060264791569,
        10.67892165584594, 10.647650821344623, 10.590879711036466, 10.487519828622656, 10.321625873371092, 10.244115771027236, 9.857337956827964, 9.42794455747775, 9.01002376036344, 8.279244359025533, 7.645242186794446,
        7.547771199577447, 7.9535516675187985, 8.534701279311811, 8.979605053094087, 8.982338771388113, 8.480978375086693, 7.7841723001945065, 7.271566486050852, 7.0245248089373415, 6.944425593657825, 6.934513767742971,
        6.944044532386615, 6.954538151597484, 8.795645170061288, 8.786170474947218, 8.770463486342742, 8.746122240853621, 8.710242385144205, 8.65622210225847, 8.581411308478344, 8.477137264810104, 8.336274915133622,
        8.170733958812875, 7.9484359103316455, 7.702520165227109, 7.654458754105888, 7.99637977883101, 8.55320780921839, 8.985446930326725, 8.985398522579354, 8.482946349412126, 7.7854336288576, 7.272127994521387,
        7.024755196256998, 6.944559435436896, 6.934611528383275, 6.944064841302691, 6.954522813463022, 8.350160177840694, 8.346757795606768, 8.341105167635273, 8.330869946675437, 8.31307995681726, 8.283615411893342,
        8.23825244355661, 8.182848235145308, 8.114171564880834, 8.026402919277709, 7.918459300475365, 7.816611672067133, 7.81669572648661, 8.083913857441912, 8.5991472758296, 9.003564043321548, 8.992129508558326,
        8.486601250466785, 7.788313778420992, 7.273782039959868, 7.025491021057044, 6.944785940458766, 6.934677959539073, 6.944091897330389, 6.954579804540598]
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
      total_cost: [24.534469867478904, 22.516744766404944, 21.658896085031923, 18.746946542282565, 11.635488214679603, 10.289399955725155, 9.58774770240572, 8.477620450371795, 7.537028144661842, 7.309653743738442,
        7.299475849072052, 7.369998712040343, 7.62960464566466, 8.1532868273153, 8.814829461582514, 9.330977850311267, 9.41203716638745, 9.002519159196492, 8.423411758859595, 8.017490424694127, 7.833747999058351,
        7.781967970037797, 7.783096789816477, 7.796930018943688, 7.809976393069168, 23.59861039566661, 22.630448230209037, 20.33475267395917, 18.9523357181864, 12.045280332288394, 9.84091561735795, 9.210132320432127,
        8.396119208624537, 7.535700255280073, 7.309709650307065, 7.299429626138314, 7.369995111438761, 7.6296010456648515, 8.15328322731549, 8.814825861582706, 9.330974250311462, 9.412033566387636, 9.002515559196683,
        8.423408158859786, 8.017486824694318, 7.833744399058542, 7.7819643700379855, 7.7830931898166655, 7.7969264189438805, 7.809972793069357, 22.782875722503363, 22.697088626828553, 21.34952142094485,
        19.57907518688907, 13.318379116149124, 7.0855736787581565, 7.372692172828667, 7.63904407383004, 7.407636260854898, 7.306129418436697, 7.298938370958087, 7.369965787768549, 7.6295891838792, 8.153280427319563,
        8.814823061582802, 9.330971450311557, 9.412030766387733, 9.002512759196774, 8.423405358859883, 8.017484024694413, 7.833741599058635, 7.781961570038085, 7.783090389816761, 7.796923618943977, 7.809969993069454,
        23.05859873133165, 22.922739733531863, 22.676677333074394, 21.559822011213107, 19.54939415744549, 14.116718472412783, 6.936188705610209, 6.959292010815843, 7.239873599874419, 7.302450822223366,
        7.295926465524766, 7.369296831304099, 7.6294884061803145, 8.153248597396155, 8.814822422973833, 9.330969450318172, 9.412028766387493, 9.002510759196536, 8.423403358859643, 8.017482024694175, 7.833739599058401,
        7.781959570037843, 7.783088389816523, 7.796921618943737, 7.809967993069215, 23.8091657147129, 23.9623198771895, 23.751323811106193, 23.377741322867713, 22.527862383951568, 20.3096585829912, 18.271530424713557,
        7.355936523212659, 7.342709926273751, 7.30422300659595, 7.295170865917946, 7.368520071777029, 7.629153466359049, 8.153228461705881, 8.814849559541932, 9.330970931363387, 9.41201827892311, 9.002509559188958,
        8.423402158859611, 8.01748082469414, 7.833738399058364, 7.781958370037809, 7.783087189816485, 7.7969204189436985, 7.809966793069179, 23.588961147853407, 23.6160750932329, 23.580085787055072, 23.50969895208567,
        23.56940114274237, 23.037618661018435, 21.759954281619056, 18.659805990391575, 8.470921373715687, 7.345981012907981, 7.309979114614369, 7.373720758783023, 7.631428348165303, 8.154147527833974, 8.815248351854759,
        9.33111908315346, 9.412055669556898, 9.002516729027958, 8.423404327189074, 8.0174804246893, 7.8337379990583536, 7.781957970037796, 7.783086789816475, 7.7969200189436885, 7.809966393069167, 22.451011179124606,
        22.287201390599197, 22.267982426404153, 22.23316663345654, 22.426873513059235, 22.429254436400498, 21.217664480039595, 18.75385618065782, 16.06964160096427, 10.361314958491867, 7.360884247515139,
        7.395501731362626, 7.643641463043563, 8.160003128879877, 8.81776452900351, 9.332133416101334, 9.412436149022204, 9.002588566072541, 8.42345002867338, 8.017478156990121, 7.833737072704442, 7.781958370037836,
        7.783087189816485, 7.7969204189436985, 7.809966793069179, 17.743143635981113, 17.756660813466596, 17.74152986996135, 17.430600288735448, 17.34592830618194, 17.676356230436724, 17.281134782313316,
        16.909121731752364, 14.941428948113094, 11.618255801808322, 8.725083197044823, 7.550762886781004, 7.679431311634333, 8.180676501597624, 8.827090188599326, 9.336171017194046, 9.414138284540753, 9.003324651269828,
        8.423666764448706, 8.017528193584578, 7.833745532377703, 7.781961557066016, 7.783088461843151, 7.796921618944174, 7.809967993069214, 12.475904384696133, 12.451493753065664, 12.40596850207424, 12.32796766038653,
        12.222286376358577, 12.069372100009764, 11.867522635564912, 11.600170606816313, 11.269275405362782, 10.28705580255347, 8.947517227411758, 7.959380060968582, 7.806408799752708, 8.24522988042628,
        8.858682328367626, 9.349491481227039, 9.420058419010067, 9.005879515220942, 8.42471618588229, 8.017982203587264, 7.833854429355752, 7.781972029136615, 7.7831005110671745, 7.796922285486649, 7.809968941075131,
        9.584387424626543, 9.579294171344348, 9.570116002410476, 9.552333029139291, 9.523552084469436, 9.478960683140086, 9.407303784215749, 9.308076360171054, 9.16383691420283, 8.964254997722444, 8.667502704484736,
        8.258007620618082, 8.137657825322549, 8.419411893528435, 8.955411436379137, 9.393396429603841, 9.439156511478197, 9.014380966372629, 8.428418522774004, 8.019400613967447, 7.834402594540368, 7.782170784377953,
        7.783099903072479, 7.796940878439968, 7.8099819461758875, 9.056484923945991, 9.054603205182728, 9.051676992339276, 9.045689703339654, 9.035471014595505, 9.017163050444324, 8.98686603089731, 8.943850739170054,
        8.884330844708838, 8.799620272041757, 8.688783806677954, 8.578479212925725, 8.532560064135271, 8.712413818528633, 9.137534411513801, 9.498761783101024, 9.494405861508854, 9.03930002494867, 8.439691329090161,
        8.024042422572514, 7.836115863360483, 7.782762907585296, 7.783294832434854, 7.79700727599538, 7.8099960363089425]
