# Katz & Maskew (1988) Fig. 9: the chordwise pressure of a hovering rotor blade against the experiment.
# The Caradonna-Tung model rotor in developed hover (NASA TM-81232: 2 blades, NACA 0012,
# untwisted, R = 1.143 m, c = 0.1905 m, 0.5 deg precone), collective 8 deg, 1250 rpm, started
# impulsively: 8 chordwise panels per surface, 20 spanwise (cosine) per blade, 10 deg of azimuth
# a step (time_step = 10 / 360 / (1250 / 60) s), ten revolutions with 4 revolutions of free wake
# kept and the far-wake cylinder standing for the rest (README, "How a rotor runs"; with fewer
# kept, or fewer strips, the loading has not converged: tests/validation/rotor_refinement_test.cc),
# the vortex cores growing with age at nu_t = 3e-4 m^2/s (Squire's delta = 19 for this rotor's tip
# vortex: without it a deep-wake node can run away at a higher collective or a shorter step).
# The same rotor and run as tests/validation/rotor_loading_test.cc (the case file
# tests/data/cases/caradonna_tung_hover.yaml with 20 spanwise panels, 4 revolutions kept and
# the core growth).
# rotor_stations: the five r/R of Caradonna & Tung's Table 17 (rotor_chordwise.csv, Cp on Omega r).
name: rotor_chordwise_cp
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
      spanwise_panels: 20
motion:
  speed: 0
simulation:
  steps: 360
  time_step: 0.0013333333333333333
  wake: {max_revolutions: 4, core_growth_viscosity: 3.0e-4}
outputs:
  sections: true
  rotor_stations: [0.5, 0.68, 0.8, 0.89, 0.96]
