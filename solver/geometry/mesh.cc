#include "solver/geometry/mesh.h"

#include <algorithm>
#include <stdexcept>

namespace upanel {

std::array<int, 4> TriangleLast(const std::array<int, 4>& q) {
  for (int j = 0; j < 4; ++j) {
    if (q[j] == q[(j + 1) % 4]) {
      std::array<int, 4> r;
      for (int k = 0; k < 4; ++k) r[k] = q[(k + j + 2) % 4];
      return r;
    }
  }
  return q;
}

void Mesh::Append(const Mesh& other) {
  const int node_offset = NodeCount();
  const int panel_offset = PanelCount();
  nodes_body.insert(nodes_body.end(), other.nodes_body.begin(), other.nodes_body.end());
  for (auto p : other.panels) {
    for (int& i : p) i += node_offset;
    panels.push_back(p);
  }
  if (!other.transpiration.empty() || !transpiration.empty()) {
    transpiration.resize(panel_offset, 0.0);
    if (other.transpiration.empty()) {
      transpiration.resize(PanelCount(), 0.0);
    } else {
      transpiration.insert(transpiration.end(), other.transpiration.begin(),
                           other.transpiration.end());
    }
  }
  auto append_tags = [](std::vector<long long>* mine, int my_count,
                        const std::vector<long long>& theirs, int their_count) {
    if (mine->empty() && theirs.empty()) return;
    mine->resize(my_count, -1);
    if (theirs.empty()) {
      mine->resize(my_count + their_count, -1);
    } else {
      mine->insert(mine->end(), theirs.begin(), theirs.end());
    }
  };
  append_tags(&file_element_tags, panel_offset, other.file_element_tags, other.PanelCount());
  append_tags(&file_node_tags, node_offset, other.file_node_tags, other.NodeCount());
  // The other mesh's assemblies stay apart from this one's.
  int assembly_offset = 0;
  for (const Component& c : components) assembly_offset = std::max(assembly_offset, c.assembly + 1);
  for (Component c : other.components) {
    c.first_panel += panel_offset;
    if (c.assembly >= 0) c.assembly += assembly_offset;
    for (Strip& s : c.strips) {
      for (int& p : s.panels) p += panel_offset;
    }
    for (PanelGroup& g : c.faces) {
      for (int& p : g.panels) p += panel_offset;
    }
    components.push_back(std::move(c));
  }
  for (SheddingLine line : other.shedding_lines) {
    for (int& n : line.nodes) n += node_offset;
    for (int& n : line.start_path) n += node_offset;
    for (int& n : line.end_path) n += node_offset;
    for (int& p : line.upper_panels) p += panel_offset;
    for (int& p : line.open_face) p += panel_offset;
    for (int& p : line.lower_panels) {
      if (p >= 0) p += panel_offset;  // -1: a sheet edge has no lower panel
    }
    shedding_lines.push_back(std::move(line));
  }
}

std::vector<bool> Mesh::SheetPanels() const {
  std::vector<bool> out(panels.size(), false);
  for (const Component& c : components) {
    if (!c.thin) continue;
    for (int p = c.first_panel; p < c.first_panel + c.panel_count; ++p) out[p] = true;
  }
  return out;
}

int Mesh::ComponentOf(int panel) const {
  for (int c = 0; c < static_cast<int>(components.size()); ++c) {
    const Component& comp = components[c];
    if (panel >= comp.first_panel && panel < comp.first_panel + comp.panel_count) return c;
  }
  throw std::out_of_range("Mesh::ComponentOf: panel " + std::to_string(panel) +
                          " belongs to no component");
}

void Mesh::Transform(const Mat3& rotation, const Vec3& pivot, const Vec3& translation) {
  for (Vec3& x : nodes_body) x = rotation * (x - pivot) + pivot + translation;
  for (Component& c : components) {
    for (Strip& s : c.strips) {
      s.leading_edge_body = rotation * (s.leading_edge_body - pivot) + pivot + translation;
      s.trailing_edge_body = rotation * (s.trailing_edge_body - pivot) + pivot + translation;
    }
  }
}

}  // namespace upanel
