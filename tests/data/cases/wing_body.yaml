# A mid wing on a circular fuselage (tests/validation/wing_body_test.cc): the AR 6 NACA 0012
# wing of tests/data/cases/wing_body_wing_alone.yaml (span 6 m, chord 1 m, 8 x 8 panels a half)
# joined to a fuselage of diameter 1 m (d/b = 1/6) with a pointed nose and tail, impulsively
# started at 5 deg; 60 steps of a chord/8 (V t / c = 7.5), direct wake sums.
name: wing_body
geometry:
  - fuselage:
      name: fuselage
      sections:
        - {x: 0.0, width: 1.0, height: 1.0}
        - {x: 4.0, width: 1.0, height: 1.0}
      nose: {shape: pointed, length: 1.5}
      base: {shape: pointed, length: 2.0}
      axial_panels: 20
      circumferential_panels: 16
  - wing:
      name: wing
      airfoil: naca0012
      span: 6.0
      root_chord: 1.0
      position: [1.5, 0, 0]
      chordwise_panels: 8
      spanwise_panels: 8
      joined_to: fuselage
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
