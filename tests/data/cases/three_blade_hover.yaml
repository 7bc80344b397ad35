# A rotor nothing was tuned on (the rotor issue's check on unseen cases): three blades, R = 1 m,
# c = 0.08 m, NACA 0012, collective 10 deg at r/R 0.75, linear twist -10 deg, 800 rpm, hover,
# 8 chordwise panels per surface, 10 spanwise per blade, 10 deg of azimuth a step
# (time_step = 10 / 360 / (800 / 60) s), ten revolutions, 1.5 of wake kept, wake cores growing
# with an apparent viscosity of 0.003 m^2/s (delta about 200).
name: three_blade_hover
geometry:
  - rotor:
      name: rotor
      blades: 3
      radius: 1.0
      root_cutout: 0.2
      chord: 0.08
      airfoil: naca0012
      collective_deg: 10
      twist_deg: -10
      rpm: 800
      chordwise_panels: 8
      spanwise_panels: 10
motion:
  speed: 0
simulation:
  steps: 360
  time_step: 0.0020833333333333333
  wake:
    max_revolutions: 1.5
    core_growth_viscosity: 0.003
