# The rotor issue's bench case: the Caradonna-Tung model rotor (NASA TM-81232: 2 blades,
# NACA 0012, R = 1.143 m, c = 0.1905 m, untwisted, 0.5 deg precone), collective 8 deg, 1250 rpm,
# impulsively started, 8 chordwise panels per surface and 12 cosine-spaced spanwise per blade,
# 10 deg of azimuth a step, ten revolutions with 1.5 revolutions of free wake kept (the far-wake
# cylinder stands for the rest). Run: upanel-bench --case tools/bench/caradonna_tung_hover.yaml
# [--steps N] [--solver direct|tree|both].
name: caradonna_tung_hover_bench
geometry:
  - rotor:
      name: rotor
      blades: 2
      radius: 1.143
      root_cutout: 0.2
      chord: 0.1905
      airfoil: naca0012
      collective_deg: 8
      precone_deg: 0.5
      rpm: 1250
      chordwise_panels: 8
      spanwise_panels: 12
motion:
  speed: 0
simulation:
  steps: 360
  time_step: 0.0013333333333333333
  wake: {max_revolutions: 1.5}
