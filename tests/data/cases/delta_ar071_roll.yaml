# Pure rolling of a slender delta in attached flow (the delta-wing issue, item 4): a thin flat
# AR 0.71 delta (root chord 1 m, LE sweep 79.9 deg) at alpha 0, rolling about its x axis (the
# wind's, at alpha 0) at a constant rate from t = 0 (coning.rate_deg_s: 32.28 deg/s is
# p b / (2V) = 0.1 with b = 0.355 m), trailing-edge sheet only, rolled up; 16 x 10 panels,
# V dt / c = 0.05, 80 steps (4 root chords).
name: delta_ar071_roll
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
motion:
  speed: 1
  alpha_deg: 0
  coning: {rate_deg_s: 32.28}
simulation:
  steps: 80
  time_step: 0.05
  wake: {solver: direct}
