# Katz & Maskew (1988) Fig. 16: the pressure on both sides across the span of a slender delta
# with leading-edge separation. A thin flat AR 1 delta (root chord 1 m, LE sweep 75.96 deg)
# impulsively started at alpha 20 deg, sheets shed from the trailing edge and both leading edges
# and rolled up over 8 root chords of travel. This file is the paper's finer grid: 16 equal
# spanwise panels of 10 chordwise at V dt / c = 0.05; the gallery also runs the coarser one
# (12 spanwise at 0.1, 80 steps) with --set. Default cores (0.4 of a shed row) on both.
name: delta_16_spanwise_dt_0-05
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
    solver: direct
outputs:
  # x/c 0.5 of the root chord, the paper's cut; and 0.8, further aft, for the vortex's growth.
  spanwise_stations: [0.5, 0.8]
  view: front
