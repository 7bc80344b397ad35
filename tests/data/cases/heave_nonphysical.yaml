# CLI tests: a wing heaving violently (h = c/2, k = 2) with a tight limit on how far a wake node
# may move in one step, so that the run stops on a non-physical state after a few steps.
name: heave_nonphysical
geometry:
  - wing:
      airfoil: naca0012
      span: 4
      root_chord: 1
      chordwise_panels: 4
      spanwise_panels: 3
motion:
  speed: 10
  alpha_deg: 5
  heave: {amplitude: 0.5, reduced_frequency: 2}
simulation:
  steps: 12
  time_step: 0.025
  max_node_step_chords: 0.3
