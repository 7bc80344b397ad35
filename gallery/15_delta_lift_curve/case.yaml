# Katz & Maskew (1988) Fig. 15: the AR 1 delta's lift curve with and without leading-edge
# separation. The case of gallery/14 (6 root chords of travel); CMake runs it at alpha 0-40 deg
# every 5 deg with --set motion.alpha_deg, once as given and once with shedding: [trailing_edge].
name: delta_lift_curve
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
outputs: {}
