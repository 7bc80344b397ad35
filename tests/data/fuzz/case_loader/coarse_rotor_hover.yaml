# CLI tests and the quick look at a hover case: the Caradonna-Tung model rotor (NASA TM-81232:
# 2 blades, NACA 0012, R = 1.143 m, c = 0.1905 m, untwisted, 0.5 deg precone), collective 8 deg,
# 1250 rpm, impulsively started, coarse: 6 chordwise panels per surface, 6 spanwise per blade,
# 10 deg of azimuth a step (time_step = 10 / 360 / (1250 / 60) s), one revolution.
name: coarse_rotor_hover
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
      chordwise_panels: 6
      spanwise_panels: 6
motion:
  speed: 0
simulation:
  steps: 36
  time_step: 0.0013333333333333333
