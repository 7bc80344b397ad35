# FIXTURE for tests/fit (see history.csv): the case a 2-D pitch run would resolve to.
name: theodorsen_pitch_k0_1
mode: 2d
geometry:
  airfoil: naca0012
  chord: 1
motion:
  speed: 1
  alpha_deg: 0
  pitch:
    mean_deg: 5
    amplitude_deg: 5
    reduced_frequency: 0.1
    phase_deg: 0
    pivot_x: 0.25
reference:
  point_x: 0.25
simulation:
  steps: 160
  time_step: 0.7853981633974483
