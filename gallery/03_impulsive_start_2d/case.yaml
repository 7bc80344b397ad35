# Paper Fig. 3, "classical two-dimensional case": a thin airfoil set impulsively into motion.
name: impulsive_start_2d
mode: 2d
geometry:
  airfoil: naca0006
  panels: 120
  chord: 1.0
motion:
  speed: 1.0
  alpha_deg: 5
simulation:
  steps: 400
  time_step: 0.025
  wake:
    rollup: true
reference:
  point_x: 0.25
