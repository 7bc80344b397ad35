# Katz & Maskew (1988) Figs. 4 and 5: a close-coupled canard-wing-body aircraft with a
# flow-through inlet and an exhaust, impulsively started at 10 deg. The paper's dimensions are in
# its Fig. 5 drawing, which its text does not reproduce; this model (README.md says why each value
# was chosen) has the features the paper lists: a horizontal canard close ahead of and above the
# wing, a wing with 2 deg 46' anhedral, an inlet face taking the flow in at the flight speed
# (v_N = -V) and an exhaust in the base blowing it out at 0.55 V, about 700 panels a side.
name: canard_aircraft
geometry:
  - fuselage:
      name: fuselage
      sections:
        - {x: 0.0, width: 0.5, height: 0.5}
        - {x: 1.5, width: 0.8, height: 0.85, z: 0.02}
        - {x: 5.0, width: 0.8, height: 0.8}
        - {x: 6.0, width: 0.6741998624632421, height: 0.6741998624632421}
      nose: {shape: flat}
      base: {shape: flat, shed: true}
      axial_panels: 20
      circumferential_panels: 20
  - wing:
      name: canard
      airfoil: naca0006
      span: 2.6
      root_chord: 0.9
      taper: 0.35
      sweep_deg: 50
      position: [1.6, 0, 0.2]
      chordwise_panels: 8
      spanwise_panels: 6
      joined_to: fuselage
  - wing:
      name: wing
      airfoil: naca0005
      span: 5.0
      root_chord: 3.0
      taper: 0.15
      sweep_deg: 55
      dihedral_deg: -2.7667
      position: [2.6, 0, -0.1]
      chordwise_panels: 10
      spanwise_panels: 9
      joined_to: fuselage
transpiration:
  - {name: inlet, component: fuselage, face: nose, velocity_ratio: -1.0}
  - {name: exhaust, component: fuselage, face: base, velocity_ratio: 0.55}
motion:
  speed: 1.0
  alpha_deg: 10
reference:
  area: 8.625
  chord: 2.039
  span: 5.0
  point: [4.2, 0, 0]
simulation:
  steps: 80
  time_step: 0.1
