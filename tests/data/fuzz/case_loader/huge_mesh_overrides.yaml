# CLI tests: a coarse AR 6 rectangular wing started impulsively at 5 deg, with a small sphere
# below it so that history.csv has two components. Ten steps take well under a second.
name: coarse_wing
geometry:
  - wing:
      name: wing
      airfoil: naca0012
      span: 6.0
      root_chord: 1.0
      chordwise_panels: 4
      spanwise_panels: 3
  - body:
      name: pod
      sphere: {radius: 0.2}
      position: [0.5, 0, -1.5]
      axial_panels: 6
      circumferential_panels: 8
motion:
  speed: 10.0
  alpha_deg: 5
reference:
  point: [0.25, 0, 0]
simulation:
  steps: 10
outputs:
  sections: true
  chordwise_stations: [0.0, 2.0]
  sections_every: 5
#--set
geometry.0.wing.spanwise_panels=100000
geometry.0.wing.chordwise_panels=1000
