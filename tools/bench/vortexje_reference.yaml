# The reference case of issue 8 (fast wake): Vortexje's gmsh-lifting-surface example
# (jbaayen/vortexje, examples/gmsh-lifting-surface): a NACA 0012 wing of chord 0.75 m and span
# 4.5 m (AR 6), 16 panels per surface chordwise (cosine), 20 spanwise (10 per half, uniform),
# started impulsively at 5 deg and 30 m/s; 200 steps of 0.01 s with a free wake, about 4,000 wake
# panels at the end. Run by `upanel-bench --case tools/bench/vortexje_reference.yaml`, which times
# it with the direct and the tree wake in one run.
name: vortexje_reference
geometry:
  - wing:
      name: wing
      airfoil: naca0012
      span: 4.5
      root_chord: 0.75
      mirror: true
      chordwise_panels: 16
      chordwise_spacing: cosine
      spanwise_panels: 10
motion:
  speed: 30.0
  alpha_deg: 5
simulation:
  steps: 200
  time_step: 0.01
  wake:
    rollup: true
