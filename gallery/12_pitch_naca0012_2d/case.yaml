# Paper Fig. 12: NACA 0012 airfoil pitching about the quarter chord, 5 deg +- 5 deg, k = 0.099.
name: pitch_naca0012_2d
mode: 2d
geometry:
  airfoil: naca0012
  panels: 100
  chord: 1.0
motion:
  speed: 1.0
  alpha_deg: 0
  pitch:
    mean_deg: 5
    amplitude_deg: 5
    reduced_frequency: 0.099
    phase_deg: 0
    pivot_x: 0.25
simulation:
  steps: 1441
  time_step: 0.0661109565
  wake:
    rollup: true
reference:
  point_x: 0.25
