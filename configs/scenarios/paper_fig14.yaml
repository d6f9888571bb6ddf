# Paper Fig. 14: 0.04 m/s, load -3.5 -> -2.2 -> -3.5 V (paper §6). Step times are not given in the paper:
# steps at 1/3 and 2/3 of the episode, 50 ms ramps (paper §6; docs/env.md "Scenarios"). Nominal = first value.
name: paper_fig14
duration: 15.0
velocity:
  kind: constant
  value: 0.04
load:
  nominal: -3.5
  steps: [[0.0, -3.5], [5.0, -2.2], [10.0, -3.5]]
  ramp: 0.05
