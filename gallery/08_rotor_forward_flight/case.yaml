# The rotor issue's forward-flight case (no figure of the paper to compare with; it shows the
# moving-rotor path): the Caradonna-Tung rotor (2 blades, R = 1.143 m, c = 0.1905 m,
# 0.5 deg precone, collective 8 deg, 1250 rpm) with its NACA 0012 blades, the hub flying at
# advance ratio 0.2 (29.92 m/s) with the disk tilted 4 deg nose down, impulsively started;
# 8 chordwise and 10 spanwise panels a blade, 10 deg of azimuth a step, three revolutions, all
# the wake kept, its cores growing with an apparent viscosity of 0.003 m^2/s.
name: rotor_forward_flight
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
  speed: 29.92
  alpha_deg: -4
simulation:
  steps: 108
  time_step: 0.0013333333333333333
  wake:
    core_growth_viscosity: 0.003
outputs:
  view: iso
