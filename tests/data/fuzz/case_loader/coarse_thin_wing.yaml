# CLI tests: coarse_wing.yaml with the wing a zero-thickness flat sheet (thin: true, airfoil: flat),
# 5 deg, ten steps; the pod below keeps the mixed (Dirichlet and Neumann) system.
name: coarse_thin_wing
geometry:
  - wing:
      name: wing
      airfoil: flat
      thin: true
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
