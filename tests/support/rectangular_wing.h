// Test utility: an untwisted rectangular NACA 0012 wing (WingBuilder's mirrored planform), the
// mesh most solver tests fly.
#pragma once

#include "solver/geometry/wing_builder.h"

namespace upanel::testing {

inline Mesh RectangularWing(double span, int chordwise, int spanwise_half,
                            int airfoil_points = 40, double chord = 1.0) {
  WingPlanform p;
  p.span = span;
  p.root_chord = chord;
  p.airfoil = Airfoil::Naca4("0012", airfoil_points);
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = chordwise;
  o.spanwise_intervals = {spanwise_half};
  return WingBuilder(o).Build();
}

}  // namespace upanel::testing
