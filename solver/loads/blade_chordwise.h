// BladeChordwise: the chordwise Cp of one rotor blade at a radial station r/R, referred to the
// blade section's own speed. Called by the case runner for rotor_chordwise.csv
// (outputs.rotor_stations) and by the rotor validation tests; it reads the last solution
// (Simulation's cp, panels_body and SectionLoads) and owns nothing.
//
// Why the local speed: a hovering blade section at radius r meets the air at Omega r, and
// rotor experiments (Caradonna & Tung 1981) tabulate Cp on that speed; on the tip speed
// V_ref = Omega R that upanel's Cp is computed on, the inboard pressures would shrink by
// (r / R)^2. Each strip's Cp is rescaled by (V_ref / V_s)^2, V_s the strip's local speed as
// SurfaceLoads::Sections measures it for the section cl (the onset at its quarter chord less its
// spanwise part: Omega r in hover, with any climb or flight speed added).
//
// Interpolation: linear in r between the two strips whose centres (Strip::span_station, the
// distance from the axis) bracket r = r/R R, panel by panel in chordwise order (a blade's strips
// all have the same chordwise panels), x/c and the local speed interpolated alike; a station
// inboard of the first strip centre or outboard of the last takes that strip (no extrapolation).
#pragma once

#include <vector>

#include "solver/geometry/mesh.h"
#include "solver/geometry/panel.h"
#include "solver/loads/surface_loads.h"

namespace upanel {

struct BladeStationCut {
  int component = 0;           // the blade's component index
  double r_over_radius = 0.0;  // the station asked for
  double radius = 0.0;         // r = r_over_radius R [m], from the axis
  // The strips used, by their span stations [m]: inner <= r <= outer, and the weight of the outer
  // one, r = (1 - w) inner + w outer; inner == outer (w = 0) outside the strip centres.
  double inner_station = 0.0, outer_station = 0.0, outer_weight = 0.0;
  double local_speed = 0.0;    // interpolated V_s [m/s]
  std::vector<ChordwisePoint> points;  // chordwise order (Strip::panels); cp on local_speed
};

// `cp` per panel on v_ref [m/s]; `sections`: SurfaceLoads::Sections of the same solution (each
// strip's local speed; strips without one are left out); `radius` R of the blade's rotor [m].
// Throws std::invalid_argument for a component without strips, or whose strips differ in their
// panel count (not a blade of BuildRotor's).
BladeStationCut BladeChordwise(const Mesh& mesh, const std::vector<Panel>& panels,
                               const std::vector<double>& cp,
                               const std::vector<SectionLoad>& sections, double v_ref,
                               int component, double radius, double r_over_radius);

}  // namespace upanel
