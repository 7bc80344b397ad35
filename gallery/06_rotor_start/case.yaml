# Katz & Maskew (1988) Fig. 6: the Caradonna-Tung two-bladed model rotor started impulsively in
# hover, its trailing-edge vortices after a quarter revolution. Rotor from NASA TM-81232: 2 blades,
# NACA 0012, untwisted, untapered, R = 1.143 m, c = 0.1905 m, 0.5 deg precone; collective 8 deg,
# 1250 rpm. 5 deg of azimuth a step (time_step = 5 / 360 / (1250 / 60) s), 18 steps.
name: rotor_start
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
      chordwise_panels: 12
      spanwise_panels: 12
      spanwise_spacing: cosine
motion:
  speed: 0
simulation:
  steps: 18
  time_step: 0.00066666666666666664
outputs:
  sections: true
  sections_every: 9
  view: top
