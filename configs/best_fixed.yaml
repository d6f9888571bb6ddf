# best_fixed: the best constant (m_c, b_c) on the train scenario (issue #4).
# Produced by: python -m baselines.best_fixed --grid 8 --seeds 20 --seed0 1000 --out configs/best_fixed.yaml
# Grid 8 x 8 over the Table 5 ranges, mean episode cost over seeds 1000..1019, sensor noise on (9 s wall).
command: python -m baselines.best_fixed --grid 8 --seeds 20 --seed0 1000 --out configs/best_fixed.yaml
m_c: 1000.0
b_c: 800000.0
cost: 13.941459349231831
scenario: train
grid: 8
seeds:
- 1000
- 1001
- 1002
- 1003
- 1004
- 1005
- 1006
- 1007
- 1008
- 1009
- 1010
- 1011
- 1012
- 1013
- 1014
- 1015
- 1016
- 1017
- 1018
- 1019
points:
- m_c: 100.0
  b_c: 800000.0
  velocity_rmse_mm_s: 3.6379123396978224
  velocity_rmse_adjusted_mm_s: 2.1869653410019803
  force_violation_rms_kN: 2.4940238114311803
  force_violation_peak_kN: 10.11621038094803
  time_out_of_band_frac: 0.32822499999999993
  valve_rms_V: 1.083173503742477
  cost: 14.09539897343031
- m_c: 100.0
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.9101820130909966
  velocity_rmse_adjusted_mm_s: 1.8233604789258038
  force_violation_rms_kN: 2.8852688017511254
  force_violation_peak_kN: 10.615644256487299
  time_out_of_band_frac: 0.336
  valve_rms_V: 1.0657454904728545
  cost: 18.62516641433579
- m_c: 100.0
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.5080007034451217
  velocity_rmse_adjusted_mm_s: 1.661602950225334
  force_violation_rms_kN: 3.1400524034019477
  force_violation_peak_kN: 10.97273387188177
  time_out_of_band_frac: 0.35113
  valve_rms_V: 1.0564283711898712
  cost: 23.076005486864684
- m_c: 100.0
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.2525405913058636
  velocity_rmse_adjusted_mm_s: 1.5707246335618394
  force_violation_rms_kN: 3.323720672399696
  force_violation_peak_kN: 11.237092496594684
  time_out_of_band_frac: 0.361555
  valve_rms_V: 1.0507454714725255
  cost: 27.13149182149515
- m_c: 100.0
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.076593712998276
  velocity_rmse_adjusted_mm_s: 1.5132909959133203
  force_violation_rms_kN: 3.464307189484959
  force_violation_peak_kN: 11.447285449135041
  time_out_of_band_frac: 0.36976
  valve_rms_V: 1.0469865781998622
  cost: 30.759782264614188
- m_c: 100.0
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.9477610486177184
  velocity_rmse_adjusted_mm_s: 1.4732379447020763
  force_violation_rms_kN: 3.576244735580622
  force_violation_peak_kN: 11.618369542702307
  time_out_of_band_frac: 0.37397500000000006
  valve_rms_V: 1.0443541760350596
  cost: 33.992685278086775
- m_c: 100.0
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.8497336670784037
  velocity_rmse_adjusted_mm_s: 1.4439656675215597
  force_violation_rms_kN: 3.667900800030607
  force_violation_peak_kN: 11.761522980590332
  time_out_of_band_frac: 0.376565
  valve_rms_V: 1.0424339106301947
  cost: 36.87548586163779
- m_c: 100.0
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7728918004827634
  velocity_rmse_adjusted_mm_s: 1.421733259187222
  force_violation_rms_kN: 3.744545243045244
  force_violation_peak_kN: 11.8835866929443
  time_out_of_band_frac: 0.37899
  valve_rms_V: 1.040987782309336
  cost: 39.45427394762494
- m_c: 228.57142857142858
  b_c: 800000.0
  velocity_rmse_mm_s: 3.6250937678702195
  velocity_rmse_adjusted_mm_s: 2.16254559055718
  force_violation_rms_kN: 2.493199032412642
  force_violation_peak_kN: 10.116318638516429
  time_out_of_band_frac: 0.32792
  valve_rms_V: 1.0830583052759664
  cost: 14.08336426355819
- m_c: 228.57142857142858
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.909051258006954
  velocity_rmse_adjusted_mm_s: 1.8214608975008049
  force_violation_rms_kN: 2.885182298366927
  force_violation_peak_kN: 10.615640789635046
  time_out_of_band_frac: 0.33599
  valve_rms_V: 1.0657379959786828
  cost: 18.624252032222607
- m_c: 228.57142857142858
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.5079155662980765
  velocity_rmse_adjusted_mm_s: 1.661447862482921
  force_violation_rms_kN: 3.14004172755475
  force_violation_peak_kN: 10.972743245062015
  time_out_of_band_frac: 0.35111499999999995
  valve_rms_V: 1.0564272685964666
  cost: 23.07593306994383
- m_c: 228.57142857142858
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.2525752883631585
  velocity_rmse_adjusted_mm_s: 1.5707484628214978
  force_violation_rms_kN: 3.323717699663322
  force_violation_peak_kN: 11.237092818297914
  time_out_of_band_frac: 0.36154500000000006
  valve_rms_V: 1.0507454218322492
  cost: 27.131500713836704
- m_c: 228.57142857142858
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.076583577673899
  velocity_rmse_adjusted_mm_s: 1.5132820125939945
  force_violation_rms_kN: 3.464307479197795
  force_violation_peak_kN: 11.44728404956511
  time_out_of_band_frac: 0.36976
  valve_rms_V: 1.0469863986808392
  cost: 30.759766355838092
- m_c: 228.57142857142858
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.947760563450362
  velocity_rmse_adjusted_mm_s: 1.4732365962044267
  force_violation_rms_kN: 3.5762447436980067
  force_violation_peak_kN: 11.618369532795173
  time_out_of_band_frac: 0.37397500000000006
  valve_rms_V: 1.0443541847051137
  cost: 33.99267965047307
- m_c: 228.57142857142858
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.84973411017965
  velocity_rmse_adjusted_mm_s: 1.4439660800380434
  force_violation_rms_kN: 3.6679008025552626
  force_violation_peak_kN: 11.761522980753297
  time_out_of_band_frac: 0.376565
  valve_rms_V: 1.042433924431593
  cost: 36.87548113724601
- m_c: 228.57142857142858
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7728917999074543
  velocity_rmse_adjusted_mm_s: 1.4217332583407218
  force_violation_rms_kN: 3.7445452430398722
  force_violation_peak_kN: 11.883586692966313
  time_out_of_band_frac: 0.37899
  valve_rms_V: 1.040987782308203
  cost: 39.45426904984307
- m_c: 357.14285714285717
  b_c: 800000.0
  velocity_rmse_mm_s: 3.593148741653981
  velocity_rmse_adjusted_mm_s: 2.100627218908411
  force_violation_rms_kN: 2.4910708761766487
  force_violation_peak_kN: 10.116497950005398
  time_out_of_band_frac: 0.32730500000000007
  valve_rms_V: 1.0827830887746726
  cost: 14.053512271227493
- m_c: 357.14285714285717
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.9017892031061954
  velocity_rmse_adjusted_mm_s: 1.8089095837550648
  force_violation_rms_kN: 2.8846938062553615
  force_violation_peak_kN: 10.615702972374766
  time_out_of_band_frac: 0.33605500000000005
  valve_rms_V: 1.0656887268406492
  cost: 18.61853395024801
- m_c: 357.14285714285717
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.506286571666806
  velocity_rmse_adjusted_mm_s: 1.6587823615562816
  force_violation_rms_kN: 3.1399234212102156
  force_violation_peak_kN: 10.972745421355379
  time_out_of_band_frac: 0.35117999999999994
  valve_rms_V: 1.0564177505419534
  cost: 23.07474324210413
- m_c: 357.14285714285717
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.25220515466533
  velocity_rmse_adjusted_mm_s: 1.570179959710241
  force_violation_rms_kN: 3.3236920627244615
  force_violation_peak_kN: 11.237064565505777
  time_out_of_band_frac: 0.36158
  valve_rms_V: 1.0507433986288761
  cost: 27.13122265074149
- m_c: 357.14285714285717
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.0765173240619093
  velocity_rmse_adjusted_mm_s: 1.513203278451366
  force_violation_rms_kN: 3.464303906700601
  force_violation_peak_kN: 11.447259154883897
  time_out_of_band_frac: 0.3697599999999999
  valve_rms_V: 1.046986424107719
  cost: 30.759729178108074
- m_c: 357.14285714285717
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.9477436316524108
  velocity_rmse_adjusted_mm_s: 1.473212371296593
  force_violation_rms_kN: 3.576244104429027
  force_violation_peak_kN: 11.618357190823254
  time_out_of_band_frac: 0.37397
  valve_rms_V: 1.0443541296682306
  cost: 33.992665210588726
- m_c: 357.14285714285717
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.8496981164948274
  velocity_rmse_adjusted_mm_s: 1.4439294372163252
  force_violation_rms_kN: 3.667900590100924
  force_violation_peak_kN: 11.761523523728588
  time_out_of_band_frac: 0.376555
  valve_rms_V: 1.0424339295093619
  cost: 36.87544991971459
- m_c: 357.14285714285717
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7728791388940999
  velocity_rmse_adjusted_mm_s: 1.4217169686868587
  force_violation_rms_kN: 3.7445452826811505
  force_violation_peak_kN: 11.883590297611553
  time_out_of_band_frac: 0.37899
  valve_rms_V: 1.0409877684934425
  cost: 39.45426257309526
- m_c: 485.7142857142858
  b_c: 800000.0
  velocity_rmse_mm_s: 3.55893110629154
  velocity_rmse_adjusted_mm_s: 2.0313920171708495
  force_violation_rms_kN: 2.4885386088386916
  force_violation_peak_kN: 10.11691820011294
  time_out_of_band_frac: 0.32708499999999996
  valve_rms_V: 1.082500219779829
  cost: 14.022016048428293
- m_c: 485.7142857142858
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.8892900157909027
  velocity_rmse_adjusted_mm_s: 1.7868497715364946
  force_violation_rms_kN: 2.88378040904472
  force_violation_peak_kN: 10.615917454827123
  time_out_of_band_frac: 0.33604500000000004
  valve_rms_V: 1.0656043065001966
  cost: 18.60861700691769
- m_c: 485.7142857142858
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.501844837741388
  velocity_rmse_adjusted_mm_s: 1.6515545314908195
  force_violation_rms_kN: 3.139581392334385
  force_violation_peak_kN: 10.972817917522743
  time_out_of_band_frac: 0.35131999999999997
  valve_rms_V: 1.0563922502502818
  cost: 23.07155623129578
- m_c: 485.7142857142858
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.2507052097809455
  velocity_rmse_adjusted_mm_s: 1.5678741170014496
  force_violation_rms_kN: 3.323571338871833
  force_violation_peak_kN: 11.237030814287195
  time_out_of_band_frac: 0.36156
  valve_rms_V: 1.050735360672928
  cost: 27.130282900663865
- m_c: 485.7142857142858
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.075904851295718
  velocity_rmse_adjusted_mm_s: 1.5122763987008958
  force_violation_rms_kN: 3.4642524705697815
  force_violation_peak_kN: 11.447267081162494
  time_out_of_band_frac: 0.36977
  valve_rms_V: 1.0469832510991575
  cost: 30.75932975141463
- m_c: 485.7142857142858
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.9475005316466372
  velocity_rmse_adjusted_mm_s: 1.4728751633532073
  force_violation_rms_kN: 3.5762224480865434
  force_violation_peak_kN: 11.618394478254944
  time_out_of_band_frac: 0.373935
  valve_rms_V: 1.0443529024508802
  cost: 33.99251241598411
- m_c: 485.7142857142858
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.849642154110039
  velocity_rmse_adjusted_mm_s: 1.4438580133328052
  force_violation_rms_kN: 3.667896797394922
  force_violation_peak_kN: 11.761502840792012
  time_out_of_band_frac: 0.376555
  valve_rms_V: 1.0424335764127879
  cost: 36.875468739935776
- m_c: 485.7142857142858
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7728516924275142
  velocity_rmse_adjusted_mm_s: 1.42167825155187
  force_violation_rms_kN: 3.7445431009691696
  force_violation_peak_kN: 11.883599819252456
  time_out_of_band_frac: 0.37897499999999995
  valve_rms_V: 1.0409876425777365
  cost: 39.45428424437465
- m_c: 614.2857142857143
  b_c: 800000.0
  velocity_rmse_mm_s: 3.5294181302157925
  velocity_rmse_adjusted_mm_s: 1.9687703235541718
  force_violation_rms_kN: 2.4860453694841693
  force_violation_peak_kN: 10.117199940266762
  time_out_of_band_frac: 0.3269
  valve_rms_V: 1.0822653347280886
  cost: 13.994947666672076
- m_c: 614.2857142857143
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.874722950811827
  velocity_rmse_adjusted_mm_s: 1.760828541549874
  force_violation_rms_kN: 2.882584297043885
  force_violation_peak_kN: 10.616034683141287
  time_out_of_band_frac: 0.33621
  valve_rms_V: 1.0655090976119745
  cost: 18.597108312121158
- m_c: 614.2857142857143
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.494993734455397
  velocity_rmse_adjusted_mm_s: 1.6405109111080556
  force_violation_rms_kN: 3.139058481252952
  force_violation_peak_kN: 10.972893961919036
  time_out_of_band_frac: 0.35140499999999997
  valve_rms_V: 1.056353732788422
  cost: 23.0667561079125
- m_c: 614.2857142857143
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.2476418771493014
  velocity_rmse_adjusted_mm_s: 1.563223962420778
  force_violation_rms_kN: 3.3233400941566535
  force_violation_peak_kN: 11.237029325584505
  time_out_of_band_frac: 0.361545
  valve_rms_V: 1.050720114828541
  cost: 27.128302530903532
- m_c: 614.2857142857143
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.074523411656488
  velocity_rmse_adjusted_mm_s: 1.5102415778142029
  force_violation_rms_kN: 3.4641599850656233
  force_violation_peak_kN: 11.447318964366428
  time_out_of_band_frac: 0.36977
  valve_rms_V: 1.046976603822247
  cost: 30.75849365885201
- m_c: 614.2857142857143
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.946837186594299
  velocity_rmse_adjusted_mm_s: 1.4719622344123904
  force_violation_rms_kN: 3.5761810520054427
  force_violation_peak_kN: 11.618355479051129
  time_out_of_band_frac: 0.37392000000000003
  valve_rms_V: 1.0443501883158768
  cost: 33.99203565246924
- m_c: 614.2857142857143
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.8493952963185252
  velocity_rmse_adjusted_mm_s: 1.4435095251289671
  force_violation_rms_kN: 3.6678717120423316
  force_violation_peak_kN: 11.761513273603772
  time_out_of_band_frac: 0.37652499999999994
  valve_rms_V: 1.0424325814183764
  cost: 36.875335157976465
- m_c: 614.2857142857143
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7727136217354147
  velocity_rmse_adjusted_mm_s: 1.4215010634105403
  force_violation_rms_kN: 3.744531486616361
  force_violation_peak_kN: 11.883568800136455
  time_out_of_band_frac: 0.37898
  valve_rms_V: 1.040987183172073
  cost: 39.454200200847175
- m_c: 742.8571428571429
  b_c: 800000.0
  velocity_rmse_mm_s: 3.5055503482569415
  velocity_rmse_adjusted_mm_s: 1.91553006472112
  force_violation_rms_kN: 2.4836189827462056
  force_violation_peak_kN: 10.117598710672155
  time_out_of_band_frac: 0.32622999999999996
  valve_rms_V: 1.0820782279871517
  cost: 13.973070801777476
- m_c: 742.8571428571429
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.8602696197203143
  velocity_rmse_adjusted_mm_s: 1.7345452765487934
  force_violation_rms_kN: 2.881362024519566
  force_violation_peak_kN: 10.616296382964174
  time_out_of_band_frac: 0.336325
  valve_rms_V: 1.0654167150754925
  cost: 18.585681180305237
- m_c: 742.8571428571429
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.487137602737506
  velocity_rmse_adjusted_mm_s: 1.6275756940776778
  force_violation_rms_kN: 3.138428918196948
  force_violation_peak_kN: 10.97295962090821
  time_out_of_band_frac: 0.351595
  valve_rms_V: 1.056309619121622
  cost: 23.0610362185108
- m_c: 742.8571428571429
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.2434560024929797
  velocity_rmse_adjusted_mm_s: 1.5567416165235504
  force_violation_rms_kN: 3.3230169014582542
  force_violation_peak_kN: 11.237158823890613
  time_out_of_band_frac: 0.36164999999999997
  valve_rms_V: 1.0506986664134828
  cost: 27.1256614935889
- m_c: 742.8571428571429
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.0722346179715343
  velocity_rmse_adjusted_mm_s: 1.5069229273475073
  force_violation_rms_kN: 3.4639881039064626
  force_violation_peak_kN: 11.44723674353413
  time_out_of_band_frac: 0.369895
  valve_rms_V: 1.0469661773405128
  cost: 30.757184341055687
- m_c: 742.8571428571429
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.9457673989978197
  velocity_rmse_adjusted_mm_s: 1.4704102720344743
  force_violation_rms_kN: 3.576094664353872
  force_violation_peak_kN: 11.618378515523487
  time_out_of_band_frac: 0.37397
  valve_rms_V: 1.0443452488999978
  cost: 33.9914870657693
- m_c: 742.8571428571429
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.848741063688004
  velocity_rmse_adjusted_mm_s: 1.442618586584817
  force_violation_rms_kN: 3.667828450624716
  force_violation_peak_kN: 11.761521668121771
  time_out_of_band_frac: 0.376505
  valve_rms_V: 1.042429860770175
  cost: 36.87501098390243
- m_c: 742.8571428571429
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7724804876144546
  velocity_rmse_adjusted_mm_s: 1.4211862355422993
  force_violation_rms_kN: 3.744509396299199
  force_violation_peak_kN: 11.883564679618638
  time_out_of_band_frac: 0.37898
  valve_rms_V: 1.0409863260746162
  cost: 39.4541103664947
- m_c: 871.4285714285716
  b_c: 800000.0
  velocity_rmse_mm_s: 3.486364086218481
  velocity_rmse_adjusted_mm_s: 1.8706466304251634
  force_violation_rms_kN: 2.4814844076636327
  force_violation_peak_kN: 10.118052507270692
  time_out_of_band_frac: 0.32579499999999995
  valve_rms_V: 1.0819323297194487
  cost: 13.955477802717244
- m_c: 871.4285714285716
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.8470186622840896
  velocity_rmse_adjusted_mm_s: 1.709870467267924
  force_violation_rms_kN: 2.880170742284762
  force_violation_peak_kN: 10.616576042926571
  time_out_of_band_frac: 0.33646
  valve_rms_V: 1.0653335093923726
  cost: 18.57535621133366
- m_c: 871.4285714285716
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.4789321961044997
  velocity_rmse_adjusted_mm_s: 1.6139134911468247
  force_violation_rms_kN: 3.1377663140762215
  force_violation_peak_kN: 10.973106768341614
  time_out_of_band_frac: 0.3518899999999999
  valve_rms_V: 1.0562633859009813
  cost: 23.055324213296164
- m_c: 871.4285714285716
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.238582385127365
  velocity_rmse_adjusted_mm_s: 1.5491052604786746
  force_violation_rms_kN: 3.322631611338333
  force_violation_peak_kN: 11.237197767480136
  time_out_of_band_frac: 0.36167
  valve_rms_V: 1.0506738084857816
  cost: 27.122419041857086
- m_c: 871.4285714285716
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.0692544721707993
  velocity_rmse_adjusted_mm_s: 1.502562159328589
  force_violation_rms_kN: 3.4637789641876315
  force_violation_peak_kN: 11.447312775608873
  time_out_of_band_frac: 0.369805
  valve_rms_V: 1.0469525714701209
  cost: 30.755403667586016
- m_c: 871.4285714285716
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.9439749971132194
  velocity_rmse_adjusted_mm_s: 1.4679033148932192
  force_violation_rms_kN: 3.575977045977737
  force_violation_peak_kN: 11.618374267357074
  time_out_of_band_frac: 0.37397500000000006
  valve_rms_V: 1.0443373813382508
  cost: 33.99049305182141
- m_c: 871.4285714285716
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.8478433327968329
  velocity_rmse_adjusted_mm_s: 1.4413520797610224
  force_violation_rms_kN: 3.6677570536965645
  force_violation_peak_kN: 11.761508502447482
  time_out_of_band_frac: 0.3765299999999999
  valve_rms_V: 1.042426059721301
  cost: 36.87451144793639
- m_c: 871.4285714285716
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7718730774979796
  velocity_rmse_adjusted_mm_s: 1.4204115382288687
  force_violation_rms_kN: 3.7444754272875507
  force_violation_peak_kN: 11.883596568108993
  time_out_of_band_frac: 0.37897
  valve_rms_V: 1.040983780713076
  cost: 39.45386914059522
- m_c: 1000.0
  b_c: 800000.0
  velocity_rmse_mm_s: 3.471097647582949
  velocity_rmse_adjusted_mm_s: 1.832821895477344
  force_violation_rms_kN: 2.479619665578358
  force_violation_peak_kN: 10.118472159341517
  time_out_of_band_frac: 0.32589000000000007
  valve_rms_V: 1.0818166946649646
  cost: 13.941459349231831
- m_c: 1000.0
  b_c: 1257142.8571428573
  velocity_rmse_mm_s: 2.835159961082249
  velocity_rmse_adjusted_mm_s: 1.6873388412805963
  force_violation_rms_kN: 2.8790463174404173
  force_violation_peak_kN: 10.616819656515109
  time_out_of_band_frac: 0.3365
  valve_rms_V: 1.0652606741540127
  cost: 18.56611247197596
- m_c: 1000.0
  b_c: 1714285.7142857143
  velocity_rmse_mm_s: 2.4708261925820456
  velocity_rmse_adjusted_mm_s: 1.600346138320106
  force_violation_rms_kN: 3.1370894853940223
  force_violation_peak_kN: 10.97320757111811
  time_out_of_band_frac: 0.351965
  valve_rms_V: 1.0562194716482842
  cost: 23.04976059908018
- m_c: 1000.0
  b_c: 2171428.5714285714
  velocity_rmse_mm_s: 2.2332258770315816
  velocity_rmse_adjusted_mm_s: 1.5408685380043226
  force_violation_rms_kN: 3.32222414782557
  force_violation_peak_kN: 11.237255806298387
  time_out_of_band_frac: 0.361745
  valve_rms_V: 1.050647356394237
  cost: 27.11913431793934
- m_c: 1000.0
  b_c: 2628571.4285714286
  velocity_rmse_mm_s: 2.065975193612827
  velocity_rmse_adjusted_mm_s: 1.4977178404174107
  force_violation_rms_kN: 3.4635246030606153
  force_violation_peak_kN: 11.447410896659846
  time_out_of_band_frac: 0.370005
  valve_rms_V: 1.0469369045282841
  cost: 30.753440366273615
- m_c: 1000.0
  b_c: 3085714.285714286
  velocity_rmse_mm_s: 1.9418107645935774
  velocity_rmse_adjusted_mm_s: 1.4648585898272906
  force_violation_rms_kN: 3.5758179739735523
  force_violation_peak_kN: 11.618437210358845
  time_out_of_band_frac: 0.37397
  valve_rms_V: 1.0443282706992107
  cost: 33.98929732832802
- m_c: 1000.0
  b_c: 3542857.1428571427
  velocity_rmse_mm_s: 1.8463858865658356
  velocity_rmse_adjusted_mm_s: 1.4394162866927767
  force_violation_rms_kN: 3.66765808884882
  force_violation_peak_kN: 11.761652553393073
  time_out_of_band_frac: 0.37653
  valve_rms_V: 1.0424203276913628
  cost: 36.87374853572489
- m_c: 1000.0
  b_c: 4000000.0
  velocity_rmse_mm_s: 1.7710558952778144
  velocity_rmse_adjusted_mm_s: 1.4192715511689167
  force_violation_rms_kN: 3.744404923011981
  force_violation_peak_kN: 11.883540294046156
  time_out_of_band_frac: 0.37898499999999996
  valve_rms_V: 1.0409807929622314
  cost: 39.45340935393956
