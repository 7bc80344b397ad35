# Issue 12's conditioning guard: coarse_wing.yaml's wing and pod with the pod given twice at the
# same place (a copy-paste a user makes). The two pods' rows of the body matrix are identical, so
# the matrix is singular; `upanel run` refuses the case naming the pair and writes nothing.
name: coincident_pods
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
  - body:
      name: pod_copy
      sphere: {radius: 0.2}
      position: [0.5, 0, -1.5]
      axial_panels: 6
      circumferential_panels: 8
motion:
  speed: 10.0
  alpha_deg: 5
simulation:
  steps: 10
