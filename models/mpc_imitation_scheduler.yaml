algo: ppo
command: python -m hydro_env.tools.imitation_runs train --seeds 0,1,2,3,4 --out runs/imitate
recipe: mpc_imitation
imitation:
  observation: instant+preference
  bc_episodes: 64
  dagger_rounds: 3
  dagger_episodes: 32
  epochs: 40
  batch_size: 512
  learning_rate: 0.001
  net_arch:
  - 128
  - 128
  seed: 3
teacher:
  policy: mpc
  horizon: 100
  interval: 10
  grid:
  - 5
  - 5
  low:
  - -1.0
  - -0.25
  refine: 1
  tie: 0.01
  privileged: false
scenario: train
seed: 3
env_kwargs:
  observation: instant+preference
  preference: random
residual: false
log:
  rounds:
  - round: 0
    episodes: 64
    labels: 6400
    loss: 0.07001071996413745
    wall_s: 68.4
  - round: 1
    episodes: 32
    labels: 3200
    loss: 0.08556411062416278
    wall_s: 37.7
  - round: 2
    episodes: 32
    labels: 3200
    loss: 0.06982364043593407
    wall_s: 36.8
  - round: 3
    episodes: 32
    labels: 3200
    loss: 0.06540532491635531
    wall_s: 37.6
  labels: 16000
  wall_s: 180.4
normalization:
  obs_mean:
  - 0.6118887066841125
  - -0.06274984031915665
  - 0.027563951909542084
  - 0.2202247977256775
  - 0.005860821809619665
  - -0.7966153621673584
  - 0.21481209993362427
  - 0.26425090432167053
  - 0.11633463948965073
  - -0.7483984231948853
  - 0.31630370020866394
  - 0.49599960446357727
  - -0.00019565575348678976
  - 0.49514874815940857
  obs_var:
  - 0.06812380999326706
  - 0.028976764529943466
  - 0.007743556518107653
  - 5.4436516761779785
  - 0.21328537166118622
  - 9.699633598327637
  - 5.2948150634765625
  - 0.09220334887504578
  - 0.004929346032440662
  - 0.3440617322921753
  - 0.10629503428936005
  - 0.083323173224926
  - 0.009754279628396034
  - 0.06659956276416779
  clip_obs: 10.0
  epsilon: 1.0e-08
selected_on: 'python -m hydro_env.tools.imitation_runs select runs/imitate --out models/mpc_imitation_scheduler.zip:
  the lowest mean validation cost at lambda = 0.5, 0.75, 0.9 of 5 seeds (seed3, 11.146)'
validation_by_seed:
  seed0:
    '0.5': 16.266984854090513
    '0.75': 13.929516854050933
    '0.9': 11.41871377650521
    mean: 13.871738494882218
  seed1:
    '0.5': 17.041215738267386
    '0.75': 12.346800064259064
    '0.9': 9.019078788669542
    mean: 12.802364863731997
  seed2:
    '0.5': 14.873595232639467
    '0.75': 12.391084502684716
    '0.9': 8.638241845856582
    mean: 11.967640527060254
  seed3:
    '0.5': 13.708177103325974
    '0.75': 11.344205985029195
    '0.9': 8.386929468079723
    mean: 11.14643751881163
  seed4:
    '0.5': 15.13370417891343
    '0.75': 13.57655020209665
    '0.9': 9.668475523836431
    mean: 12.792909968282169
