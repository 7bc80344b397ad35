# Katz & Maskew (1988) Fig. 14: leading-edge separation on a slender delta. A thin flat AR 1 delta
# (root chord 1 m, LE sweep 75.96 deg) impulsively started at alpha 20 deg, sheets shed from the
# trailing edge and both leading edges and rolled up; 16 equal spanwise panels of 10 chordwise,
# V dt / c = 0.05 (the paper's finer grid), 8 root chords of travel; cores 0.02 c (about 0.4 of
# a shed row: the LE sheets roll up tightly over the wing; see the README).
name: delta_le_separation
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
  steps: 160
  time_step: 0.05
  wake:
    core_radius: 0.02
    solver: direct
outputs:
  view: iso
