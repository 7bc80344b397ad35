// Case limits: the bounds outside which a case can be loaded and run but the panel method no
// longer means anything, checked by the case loader (case_file.cc) once the mesh and the motion
// are built, so the refusal names the field to change (CaseError format, case_error.h).
// Issue 12 met each one as a run that went on: `time_step: 1e-308` shed rows of zero length
// (a degenerate wake), `root_chord: 1e9` on a 6 m span gave CL 2.6e19.
//
// - A shed row at least kMinShedRowChords of the chord long: speed x time_step, with the speed
//   the largest of the flight speed (else freestream, else the body's rotation at 1 m), every
//   rotor's tip speed and reference.speed. Shorter rows are doublet sheets of zero width whose
//   influence is round-off.
// - Panels no more elongated than kMaxPanelAspectRatio, measured as diameter^2 / area (the
//   length over the width for a long rectangle, about 2 for a square, finite for the
//   triangles of a pointed tip). The constant-strength kernels and the doublet gradient
//   across such a panel are not accurate. The gallery and test cases reach 40
//   (tests/data/cases/three_blade_hover.yaml); a fine but sound mesh, 40 cosine panels on each
//   surface of an AR 12 wing with 8 per half span, about 500 at its leading edge; 1e4 leaves
//   room for such meshes and refuses the ones no refinement elsewhere can make sense of.
// - Reference lengths (reference.chord, reference.span) within kMaxReferenceRatio of the body's
//   size, either way: coefficients normalised by a length off by many orders are noise.
#pragma once

#include <vector>

#include "solver/geometry/mesh.h"
#include "solver/geometry/panel.h"

namespace upanel {

inline constexpr double kMinShedRowChords = 1e-6;
inline constexpr double kMaxPanelAspectRatio = 1e4;
inline constexpr double kMaxReferenceRatio = 1e4;

// The most elongated panel of a range of a mesh's panels.
struct PanelShape {
  int panel = -1;             // index into the mesh; -1 for an empty range
  double aspect_ratio = 0.0;  // diameter^2 / area
  double length = 0.0;        // diameter [m]
  double width = 0.0;         // area / diameter [m]
};

PanelShape MostElongatedPanel(const std::vector<Panel>& panels, int first, int count);

// The diagonal of the box around every node of the mesh [m].
double MeshExtent(const Mesh& mesh);

}  // namespace upanel
