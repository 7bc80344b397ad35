# The AR 1 delta of delta_ar1_leading_edge.yaml as a thick plate: 2 % thick, its edges bevelled
# to a sharp point over 10 % of the local chord (a closed surface of 10 cosine-spaced panels a
# side per strip, 8 strips a side; the pointed tips are single nodes). Leading-edge sheets from
# both edges (the builder's two lines, tip to the first node off the plane), default cores.
name: delta_ar1_bevelled_plate
geometry:
  - wing:
      name: delta
      planform: delta
      aspect_ratio: 1
      root_chord: 1
      airfoil: {bevelled_plate: {thickness: 0.02, bevel: 0.1}}
      chordwise_panels: 10
      spanwise_panels: 8
      chordwise_spacing: cosine
      shedding: [trailing_edge, leading_edge]
motion:
  speed: 1
  alpha_deg: 20
simulation:
  steps: 120
  time_step: 0.05
  wake:
    solver: direct
