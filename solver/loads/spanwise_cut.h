// SpanwiseCut: the pressure across the span of a wing at a fixed body x station (a slender
// delta's conical cut, paper Fig. 16), written by the run driver as spanwise.csv
// (outputs.spanwise_stations). Built from the strips a component's builder records: every strip
// whose chord line reaches the station gives one point per side.
//
// At a strip, the station's place along the chord is t = (x - x_LE) / (x_TE - x_LE) (body x of
// the strip's leading and trailing edges); each side's Cp there is the linear interpolation in
// x/c between the two panels of that side whose centroids bracket t (the nearest end panel's
// value outside the first and last centroids). A thick strip's sides are its lower and upper
// halves (Strip::panels runs lower TE -> LE -> upper TE) with the panels' own Cp; a sheet's are
// the sheet's two sides (Simulation::cp_upper, cp_lower; upper is the normal side).
// The local semispan s(x) is where the leading edge crosses the station on each side: the
// linear interpolation of the strip centres' (|y|, x_LE) between the last strip ahead of the
// station and the first behind it, or the outer edge of the outermost strip when every strip
// reaches it. Points are ordered by span station y (body y of the strip centre).
#pragma once

#include <vector>

#include "solver/geometry/mesh.h"
#include "solver/geometry/panel.h"

namespace upanel {

struct SpanwisePoint {
  int strip = 0;                 // its index in the component's strips
  double y = 0.0;                // span station of the strip centre [m]
  double eta = 0.0;              // y / s(x): -1 .. 1 from the left to the right leading edge
  double x_over_c = 0.0;         // the station along the strip's chord, 0 at its leading edge
  double cp_upper = 0.0, cp_lower = 0.0;
};

struct SpanwiseCut {
  int component = 0;
  double x_station = 0.0;        // [m, body x]
  double semispan_right = 0.0;   // s(x) on the y > 0 side [m] (0 when no strip is there)
  double semispan_left = 0.0;    // on the y < 0 side, as a positive distance [m]
  std::vector<SpanwisePoint> points;
};

// The cut of component `component` at body x `x_station` [m]. panels: the mesh's panels placed
// as its strips are (body frame); cp_upper, cp_lower: per panel (on thick panels both the
// panel's cp). A component without strips, or whose strips do not reach the station, gives a cut
// without points.
SpanwiseCut CutAcrossSpan(const Mesh& mesh, const std::vector<Panel>& panels,
                          const std::vector<double>& cp_upper, const std::vector<double>& cp_lower,
                          int component, double x_station);

}  // namespace upanel
