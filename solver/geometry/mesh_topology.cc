#include "solver/geometry/mesh_topology.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace upanel {

MeshTopology::MeshTopology(const Mesh& mesh) {
  std::set<std::pair<int, int>> shedding;
  for (const SheddingLine& line : mesh.shedding_lines) {
    for (size_t k = 0; k + 1 < line.nodes.size(); ++k) {
      shedding.insert(std::minmax(line.nodes[k], line.nodes[k + 1]));
    }
  }
  std::map<std::pair<int, int>, int> index;  // undirected edge -> position in edges_
  for (int p = 0; p < mesh.PanelCount(); ++p) {
    const auto& ids = mesh.panels[p];
    for (int k = 0; k < 4; ++k) {
      const int a = ids[k], b = ids[(k + 1) % 4];
      if (a == b) continue;  // degenerate edge of a triangle
      const auto key = std::minmax(a, b);
      auto it = index.find(key);
      if (it == index.end()) {
        MeshEdge e;
        e.a = a;
        e.b = b;
        e.panel_left = p;
        e.shedding = shedding.count(key) > 0;
        index.emplace(key, static_cast<int>(edges_.size()));
        edges_.push_back(e);
      } else {
        // Second use. A consistent mesh traverses it the other way; a mesh that does not is
        // rejected by CheckMesh, so here it is simply recorded.
        edges_[it->second].panel_right = p;
      }
    }
  }
  neighbours_.assign(mesh.PanelCount(), {});
  for (const MeshEdge& e : edges_) {
    if (e.panel_right < 0 || e.shedding) continue;
    neighbours_[e.panel_left].push_back(e.panel_right);
    neighbours_[e.panel_right].push_back(e.panel_left);
  }
  for (auto& n : neighbours_) {
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
  }
}

}  // namespace upanel
