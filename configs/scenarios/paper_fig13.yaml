# Paper Fig. 13: 0.04 m/s, load -1.6 -> -2.2 -> -1.6 V (paper §6). Step times are not given in the paper:
# steps at 1/3 and 2/3 of the episode, 50 ms ramps (paper §6; docs/env.md "Scenarios"). Nominal = first value.
name: paper_fig13
duration: 15.0
velocity:
  kind: constant
  value: 0.04
load:
  nominal: -1.6
  steps: [[0.0, -1.6], [5.0, -2.2], [10.0, -1.6]]
  ramp: 0.05
