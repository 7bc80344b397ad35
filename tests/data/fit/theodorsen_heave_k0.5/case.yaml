# FIXTURE for tests/fit (see history.csv): the case a 2-D heave run would resolve to.
name: theodorsen_heave_k0_5
mode: 2d
geometry:
  airfoil: naca0012
  chord: 1
motion:
  speed: 1
  alpha_deg: 0
  heave:
    amplitude: 0.05
    reduced_frequency: 0.5
    phase_deg: 0
reference:
  point_x: 0.25
simulation:
  steps: 160
  time_step: 0.15707963267948966
