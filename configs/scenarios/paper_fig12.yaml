# Paper Fig. 12: 0.02 m/s, load -1 -> -2 -> -1 V (paper §6). Step times are not given in the paper:
# steps at 1/3 and 2/3 of the episode, 50 ms ramps (paper §6; docs/env.md "Scenarios"). Nominal = first value.
name: paper_fig12
duration: 15.0
velocity:
  kind: constant
  value: 0.02
load:
  nominal: -1.0
  steps: [[0.0, -1.0], [5.0, -2.0], [10.0, -1.0]]
  ramp: 0.05
