# FIXTURE for tests/fit (see history.csv): the case a 2-D heave run would resolve to.
name: theodorsen_heave_k0.5
mode: 2d
geometry:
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
