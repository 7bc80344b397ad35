// JunctionBuilder: a fuselage with wings (and canards, tailplanes) placed on it as one watertight
// surface, every junction edge shared by a fuselage panel and a wing panel. Called by the case
// reader for a `fuselage:` entry that names the wings it carries; uses Fuselage and WingBuilder.
//
// How the junction is made:
// - Each wing is first lofted whole by WingBuilder (mirror: true, closed
// sections), its root on
//   the body's centre plane. Along every contour point's spanwise line (the
//   chain of that point through the stations, root to tip) the first crossing
//   of the fuselage surface is found by bisection on Fuselage::Level (to 1e-14
//   of the chord): these 2n points are the wing's root, exactly on the
//   fuselage. Each spanwise line is then re-stationed from its root point to
//   the tip with the wing's own spanwise distribution (the same
//   spanwise_intervals), so the exposed wing keeps its panel count and spacing;
//   dihedral, sweep, incidence and twist come with the lines themselves.
// - Fuselage::Build takes the root contours as cutouts: its lines bend onto
// each root's lower
//   and upper surface and its stations take the root's chordwise points, the
//   panels inside the root are left out, and the root points become fuselage
//   nodes that the wing panels share.
// - Components: the fuselage first, then each wing in the order given, all in
// one assembly
//   (Component::assembly = 0), so CheckMesh checks the closed surface they form
//   together.
// - Each wing sheds two lines, "<name>.te_left" (port tip to root) and
// "<name>.te_right" (root to
//   tip), nodes in increasing y like WingBuilder's "<name>.te"; they end at the
//   fuselage, and their wake edges there run aft along the fuselage line the
//   root's TE sits on (SheddingLine::start_path / end_path).
// - Strips as WingBuilder's, per exposed strip (span_station the mean y of its
// two stations).
#pragma once

#include <vector>

#include "solver/geometry/fuselage.h"
#include "solver/geometry/mesh.h"
#include "solver/geometry/wing_builder.h"

namespace upanel {

// What the junction reports besides the mesh (for the case file's transpiration faces).
struct JunctionLayout {
  FuselageLayout fuselage;
  // Per wing, the largest |Level| of its root points: how far off the fuselage surface the
  // bisection left them (round-off, ~1e-15).
  std::vector<double> root_level_error;
};

class JunctionBuilder {
 public:
  // Throws std::invalid_argument naming the wing when one cannot sit on the fuselage: not mirrored,
  // thin, shedding its leading edge, or with a root that does not reach into the body.
  JunctionBuilder(FuselageOptions fuselage, std::vector<WingOptions> wings);

  Mesh Build(JunctionLayout* layout = nullptr) const;

 private:
  Fuselage fuselage_;
  std::vector<WingOptions> wings_;
};

}  // namespace upanel
