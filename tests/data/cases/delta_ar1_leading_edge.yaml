# Leading-edge separation on a slender delta (the delta-wing issue; Katz & Maskew 1988, Figs.
# 14-16): a thin flat AR 1 delta (root chord 1 m, LE sweep 75.96 deg), 16 equal spanwise panels
# (8 a side) of 10 equal chordwise ones (the paper's finer grid: 16 spanwise, V dt / c = 0.05),
# impulsively started at alpha 20 deg, sheets shed from the trailing edge and both leading edges
# and rolled up; 120 steps (6 root chords of travel). Vortex cores 0.02 root chord, 0.4 of a
# shed row (what core_radius: 0 derives with a leading-edge sheet, written out here): the LE
# sheets roll up tightly over the wing, and a tenth of a panel lets the inner turns fling nodes
# off (the run stopped at step 11). Direct sums: below some
# thousands of wake panels they are faster than the tree, and, unlike its sums, symmetric.
name: delta_ar1_leading_edge
geometry:
  - wing:
      name: delta
      planform: delta
      aspect_ratio: 1
      root_chord: 1
      thin: true
      airfoil: flat
      chordwise_panels: 10
      spanwise_panels: 8
      chordwise_spacing: uniform
      shedding: [trailing_edge, leading_edge]
motion:
  speed: 1
  alpha_deg: 20
simulation:
  steps: 120
  time_step: 0.05
  wake:
    core_radius: 0.02
    solver: direct
