# The wing of tests/data/cases/wing_body.yaml alone, its root on the symmetry plane: the gross
# wing the wing-body's lift is compared with (tests/validation/wing_body_test.cc).
name: wing_alone
geometry:
  - wing:
      name: wing
      airfoil: naca0012
      span: 6.0
      root_chord: 1.0
      position: [1.5, 0, 0]
      chordwise_panels: 8
      spanwise_panels: 8
motion:
  speed: 10.0
  alpha_deg: 5
reference:
  area: 6.0
  chord: 1.0
  span: 6.0
  point: [1.75, 0, 0]
simulation:
  steps: 60
  time_step: 0.0125
  wake: {solver: direct}
