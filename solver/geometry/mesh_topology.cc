#include "solver/geometry/mesh_topology.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace upanel {

MeshTopology::MeshTopology(const Mesh& mesh) {
  std::set<std::pair<int, int>> shedding;
  // The doublet jumps across a shedding edge and across an attached wake edge's body path.
  for (const SheddingLine& line : mesh.shedding_lines) {
    for (const std::vector<int>* chain : {&line.nodes, &line.start_path, &line.end_path}) {
      for (size_t k = 0; k + 1 < chain->size(); ++k) {
        shedding.insert(std::minmax((*chain)[k], (*chain)[k + 1]));
      }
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
  // (neighbour, edge) pairs per panel, sorted by neighbour then edge, one per neighbour.
  std::vector<std::vector<std::pair<int, int>>> adjacent(mesh.PanelCount());
  for (int k = 0; k < static_cast<int>(edges_.size()); ++k) {
    const MeshEdge& e = edges_[k];
    if (e.panel_right < 0 || e.shedding) continue;
    adjacent[e.panel_left].emplace_back(e.panel_right, k);
    adjacent[e.panel_right].emplace_back(e.panel_left, k);
  }
  neighbours_.assign(mesh.PanelCount(), {});
  neighbour_edges_.assign(mesh.PanelCount(), {});
  for (int p = 0; p < mesh.PanelCount(); ++p) {
    auto& a = adjacent[p];
    std::sort(a.begin(), a.end());
    for (const auto& [panel, edge] : a) {
      if (!neighbours_[p].empty() && neighbours_[p].back() == panel) continue;
      neighbours_[p].push_back(panel);
      neighbour_edges_[p].push_back(edge);
    }
  }
}

}  // namespace upanel
