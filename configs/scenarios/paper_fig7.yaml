# Paper Fig. 7 (EDOBC only): xd_dot = 0.02*sin(pi/5*t + 3*pi/2) + 0.03 m/s, u_l = -2 V (paper §6).
# Duration: two periods of the sinusoid (the paper does not state it).
name: paper_fig7
duration: 20.0
velocity:
  kind: sine
  offset: 0.03
  amplitude: 0.02
  omega: 0.6283185307179586   # pi/5 rad/s
  phase: 4.71238898038469     # 3*pi/2 rad
load:
  nominal: -2.0
  value: -2.0
