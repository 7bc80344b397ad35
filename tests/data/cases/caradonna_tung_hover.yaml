# The rotor validation's hover (tests/validation/rotor_loading_test.cc) and the gallery's figures
# 07-09: the Caradonna-Tung model rotor (NASA TM-81232: 2 blades, NACA 0012, R = 1.143 m,
# c = 0.1905 m, untwisted, 0.5 deg precone), collective 8 deg, 1250 rpm, impulsively started;
# 8 chordwise panels per surface, 10 cosine-spaced spanwise per blade, 10 deg of azimuth a step
# (time_step = 10 / 360 / (1250 / 60) s), ten revolutions with 1.5 revolutions of free wake kept
# (the far-wake cylinder stands for the rest; README, "How a rotor runs").
name: caradonna_tung_hover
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
      spanwise_panels: 10
motion:
  speed: 0
simulation:
  steps: 360
  time_step: 0.0013333333333333333
  wake: {max_revolutions: 1.5}
outputs:
  sections: true
  rotor_stations: [0.5, 0.68, 0.8, 0.89, 0.96]
