// MeshTopology: which panels share which edges. Built once per Mesh by Simulation; used by the
// surface-velocity gradient (neighbours across ordinary edges, never across a shedding edge or an
// attached wake edge's body path, SheddingLine::start_path / end_path, where the doublet jumps) and by the body's vortex-ring velocity (each edge carries the difference of
// its two panels' doublets).
#pragma once

#include <vector>

#include "solver/geometry/mesh.h"

namespace upanel {

struct MeshEdge {
  int a = 0, b = 0;        // node indices, in panel_left's traversal order
  int panel_left = -1;     // panel that traverses a -> b
  int panel_right = -1;    // panel that traverses b -> a (-1 on an open edge)
  bool shedding = false;   // lies on a shedding line, or on its wake edge's body path
};

class MeshTopology {
 public:
  explicit MeshTopology(const Mesh& mesh);
  const std::vector<MeshEdge>& edges() const { return edges_; }
  // Panels sharing an ordinary (non-shedding, non-degenerate) edge with `panel`, in increasing
  // order; NeighbourEdges(panel)[k] is the index in edges() of the edge shared with
  // Neighbours(panel)[k] (the first one, should two panels share more than one).
  const std::vector<int>& Neighbours(int panel) const { return neighbours_[panel]; }
  const std::vector<int>& NeighbourEdges(int panel) const { return neighbour_edges_[panel]; }

 private:
  std::vector<MeshEdge> edges_;
  std::vector<std::vector<int>> neighbours_;
  std::vector<std::vector<int>> neighbour_edges_;
};

}  // namespace upanel
