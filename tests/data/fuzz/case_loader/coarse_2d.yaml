# CLI tests: a coarse NACA 0012 section started impulsively at 5 deg (2-D mode), pitching gently.
name: coarse_2d
mode: 2d
geometry:
  airfoil: naca0012
  panels: 40
  chord: 1.0
motion:
  speed: 1.0
  alpha_deg: 5
  pitch: {mean_deg: 0, amplitude_deg: 1, reduced_frequency: 0.2, pivot_x: 0.25}
simulation:
  steps: 20
  time_step: 0.05
reference:
  point_x: 0.25
