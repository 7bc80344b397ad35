// Circulation checks: Kelvin's theorem and the Kutta condition verified on the computed velocity
// field, by line integrals around closed contours, independently of the wake's bookkeeping (which
// satisfies Kelvin by construction: the shed circulation telescopes to the newest row's doublet).
// Called by tests and by whoever reports a run's health (the case runner may); it never prints.
//
// 3-D (CheckCirculation): at each shedding edge k, in the body's chordwise plane through the
// edge's midpoint (spanned by body x and the edge direction's part normal to x), two loops, both
// right-handed about the edge direction:
//   - the section loop, a circle about the section's mid-chord that threads the section and
//     crosses the wake sheet once, at the middle of the first wake panel of the edge's column
//     that lies `clearance_chords` behind the edge (so it stays that far from the section and half
//     a wake row from the nearest shed filament). Its circulation is the bound circulation plus the
//     shed (spanwise) circulation of the node rows it encloses, and minus the shed circulation
//     behind it;
//   - the closed loop, an ellipse around the section and the whole wake column: zero (Kelvin).
// The velocity is Simulation::InducedVelocity (inertial, with the freestream, whose circulation is
// zero); the loops are laid out in the body frame and carried to the inertial frame of the latest
// solution. The sums are the trapezoid rule on each loop, spectrally accurate while the loop stays
// many point spacings away from every filament and panel.
//
// 2-D (CheckCirculation2D): a circle about mid-chord that encloses the airfoil and crosses the wake
// once, `clearance_chords` behind the trailing edge, midway between two vortices (or between the
// trailing edge and the newest vortex): its circulation is the bound circulation plus the
// vortices it encloses and must be minus the sum of the vortices outside it; and a circle around
// the airfoil and the whole wake, zero.
//
// What they catch: the Kutta error compares the field's bound circulation with mu_upper - mu_lower
// of the body solution (a wrong Kutta sign or pairing gives 2 or so). In 3-D the wake and body are
// closed doublet rings, so any wake strengths satisfy Kelvin topologically: there the Kelvin and
// closed errors test the field itself (the segment network of Wake::Segments and the body edges,
// the kernels). In 2-D the free vortices' circulations are booked apart from the trailing-edge
// doublet, so a wrong shedding sign breaks the Kelvin and closed errors too.
//
// Accuracy: the loops see the kernels' near-field approximations, which are not exact gradients
// or exact filaments: a Vatistas core changes the circulation of a filament passing at distance h
// by about (rc/h)^4 / 2; the core-regularised source-panel logarithms and the point-source far
// field (beyond far_field_factor diameters) have a small curl. Measured (tests/validation/
// circulation_check_test.cc), relative to the largest bound circulation:
//   3-D, pitching AR 6 wing, default core and far field: 1e-6 (section loops), 5e-6 (closed);
//        core 1 mm and far_field_factor 1000: 5e-9 and 2.5e-8;
//        a loop crossing the newest row just behind the trailing edge: 2.5e-2 (default kernels);
//   2-D, pitching NACA 0012, default core (V dt, the vortex spacing), crossing half a chord
//        behind: 5e-6; core 1e-5 chords, loop around the airfoil only: 3e-14.
// A wing's wake threads the loops as described; a rotor's helical wake, coming round, threads
// some stations' loops elsewhere: those edges are detected (linking numbers) and skipped.
#pragma once

#include <vector>

#include "solver/simulation/simulation.h"
#include "solver/two_d/simulation_2d.h"

namespace upanel {

struct CirculationCheckOptions {
  // The loops keep this far from the section [chords]; the section loop crosses the wake this far
  // behind the shedding edge.
  double clearance_chords = 0.5;
  int points = 1024;  // trapezoid points on the section loop; the closed loop scales with length
  // Tolerance of Passed(), relative to the largest bound circulation.
  double tolerance = 1e-6;
};

// One shedding edge. Circulations [m^2/s], right-handed about the edge direction (node k -> k+1).
struct EdgeCirculation {
  int line = 0, edge = 0;
  int crossing_row = -1;       // wake panel row the section loop crosses; -1: not checked
  double field = 0.0;          // circulation of the velocity around the section loop
  double bound = 0.0;          // mu_upper - mu_lower (the Kutta condition's newest-row doublet)
  double shed_enclosed = 0.0;  // shed circulation inside the loop (node rows 1 .. crossing_row)
  double shed_behind = 0.0;    // shed circulation behind the crossing
  double closed = 0.0;         // circulation around the section and the whole wake column
};

struct CirculationCheck {
  std::vector<EdgeCirculation> edges;
  double scale = 0.0;         // max |bound| over the checked edges [m^2/s]
  // Relative to scale, the max over edges of
  double kutta_error = 0.0;   //   |field - (bound + shed_enclosed)|: the field's bound circulation
  double kelvin_error = 0.0;  //   |field + shed_behind|: bound + shed = 0 in the field
  double closed_error = 0.0;  //   |closed|
  int checked = 0;            // edges with a section loop (the wake reaches far enough)
  double MaxError() const;
  bool Passed(double tolerance) const { return checked > 0 && MaxError() <= tolerance; }
};

// Edges whose section has no Strip (hand-made meshes) or whose wake does not yet reach
// clearance_chords behind the edge are not checked. Throws std::invalid_argument for options out
// of range.
CirculationCheck CheckCirculation(const Simulation& simulation,
                                  const CirculationCheckOptions& options = {});

// Circulations about +y [m^2/s].
struct CirculationCheck2D {
  int crossing = -1;          // wake vortices (newest first) inside the loop; -1: not checked
  double field = 0.0;         // circulation of the velocity around the section loop
  double bound = 0.0;         // mu_upper - mu_lower
  double wake_enclosed = 0.0;  // the vortices inside the section loop
  double wake_outside = 0.0;   // the others
  double closed = 0.0;        // circulation around the airfoil and the whole wake
  double kutta_error = 0.0;   // |field - (bound + wake_enclosed)| / |bound|
  double kelvin_error = 0.0;  // |field + wake_outside| / |bound|
  double closed_error = 0.0;  // |closed| / |bound|
  double MaxError() const;
  bool Passed(double tolerance) const { return crossing >= 0 && MaxError() <= tolerance; }
};

CirculationCheck2D CheckCirculation2D(const two_d::Simulation2D& simulation,
                                      const CirculationCheckOptions& options = {});

}  // namespace upanel
