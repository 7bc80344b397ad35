// TraceSeparationLine: a user-defined separation line (the case file's `separation_lines:` of a
// wing) turned into a SheddingLine along the edges of one component's panels. Called by the
// case reader (solver/case_io/wing_reader.cc) on a wing's mesh before it joins the case's mesh.
//
// The line is given as a polyline of points [m, body axes]. Each point snaps to the nearest node
// of the component, which must lie within a tenth of the mean length of that node's edges (a
// point off the mesh is an error naming the point and its distance). Between two consecutive
// points the line follows the panel edges of the shortest path in the cost
//   edge length + 10 x (distance of the edge's midpoint from the straight segment),
// so that a straight run of nodes (a leading edge) is followed exactly and a curved edge needs
// only points every few panels.
//
// Each edge of the path must be shed from as the paper's separation lines are:
// - on a thick (closed) component, an edge between two panels: the one that traverses it in the
//   line's direction is the line's upper panel and the other its lower one (Kutta: the newest
//   wake doublet is mu_upper - mu_lower), as on a trailing edge;
// - on a thin sheet, a free edge (one panel: a leading edge or a tip), the panel being upper and
//   the line turned, if need be, to run the way that panel traverses it.
// An edge already on another shedding line is refused (a corner node may be shared: the
// leading- and trailing-edge sheets meet at a pointed tip).
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "solver/geometry/mesh.h"

namespace upanel {

// What was expected and what was found instead, and at which of the given points (-1: the line
// as a whole); what() is "expected E, got G".
class SeparationLineError : public std::runtime_error {
 public:
  SeparationLineError(int point, const std::string& expected, const std::string& got)
      : std::runtime_error("expected " + expected + ", got " + got),
        point_(point), expected_(expected), got_(got) {}
  int point() const { return point_; }
  const std::string& expected() const { return expected_; }
  const std::string& got() const { return got_; }

 private:
  int point_;
  std::string expected_, got_;
};

// The line through `points_body` (at least two) on component `component` of `mesh`, named
// `name`, with SheddingLine::separation set. Throws SeparationLineError.
SheddingLine TraceSeparationLine(const Mesh& mesh, int component,
                                 const std::vector<Vec3>& points_body, const std::string& name);

}  // namespace upanel
