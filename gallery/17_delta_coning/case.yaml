# Katz & Maskew (1988) Fig. 17: a slender delta in coning motion. A thin flat AR 0.71 delta (root
# chord 1 m, LE sweep 79.9 deg) with its leading-edge and trailing-edge sheets, set at alpha by
# pitching about x/c = 0.6 (the pivot) and turning about the flight path through it at a constant
# rate (coning about: wind) from the impulsive start; 16 x 10 panels, V dt / c = 0.05, 6 root
# chords of travel, cores 0.02 c. CMake runs it at alpha 10, 20, 30 deg and seven rates.
name: delta_coning
geometry:
  - wing:
      name: delta
      planform: delta
      aspect_ratio: 0.71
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
  pivot: [0.6, 0, 0]
  coning: {rate_deg_s: 16.14, about: wind}
simulation:
  steps: 120
  time_step: 0.05
  wake:
    core_radius: 0.02
    solver: direct
