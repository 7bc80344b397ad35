#include "solver/geometry/mesh_check.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "solver/geometry/option_messages.h"

namespace upanel {

namespace {

using option_messages::Num;

std::string ComponentLabel(const Mesh& mesh, int c) {
  return "component '" + mesh.components[c].name + "' (" + std::to_string(c) + ")";
}

// A mesh read from a file (Mesh::file_element_tags, file_node_tags) is named by the file's tags,
// which the user can look up in it; a built mesh by its indices.
bool FromFile(const Mesh& mesh, int p) {
  return p >= 0 && p < static_cast<int>(mesh.file_element_tags.size()) &&
         mesh.file_element_tags[p] >= 0;
}

std::string NodeNo(const Mesh& mesh, int n) {
  const bool tagged = n >= 0 && n < static_cast<int>(mesh.file_node_tags.size()) &&
                      mesh.file_node_tags[n] >= 0;
  return std::to_string(tagged ? mesh.file_node_tags[n] : n);
}

// "12", or "12 (element 345)" for a panel read from a file.
std::string PanelNo(const Mesh& mesh, int p) {
  if (!FromFile(mesh, p)) return std::to_string(p);
  return std::to_string(p) + " (element " + std::to_string(mesh.file_element_tags[p]) + ")";
}

std::string PanelLabel(const Mesh& mesh, int p) {
  const auto& q = mesh.panels[p];
  std::string nodes;
  for (int k = 0; k < 4; ++k) nodes += (k ? ", " : "") + NodeNo(mesh, q[k]);
  if (FromFile(mesh, p)) {
    return "panel " + std::to_string(p) + " = element " +
           std::to_string(mesh.file_element_tags[p]) + " of the mesh file (nodes " + nodes + ")";
  }
  return "panel " + std::to_string(p) + " (nodes " + nodes + ")";
}

std::string LineLabel(const Mesh& mesh, int l) {
  return "shedding line '" + mesh.shedding_lines[l].name + "' (" + std::to_string(l) + ")";
}

Vec3 VectorArea(const Mesh& mesh, int p) {
  const auto& q = mesh.panels[p];
  const auto& x = mesh.nodes_body;
  return 0.5 * (x[q[2]] - x[q[0]]).cross(x[q[3]] - x[q[1]]);
}

// Bounding-box diagonal of the nodes the component's panels use: the length scale the zero-area
// and symmetry-plane tolerances are relative to.
double ComponentSize(const Mesh& mesh, const Component& comp) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) {
    for (int i : mesh.panels[p]) {
      lo = lo.cwiseMin(mesh.nodes_body[i]);
      hi = hi.cwiseMax(mesh.nodes_body[i]);
    }
  }
  return comp.panel_count > 0 ? (hi - lo).norm() : 0.0;
}

// The directed edges of a panel, skipping the zero-length edge of a triangle's repeated node.
struct Edge {
  int from, to;
};
std::vector<Edge> PanelEdges(const std::array<int, 4>& q) {
  std::vector<Edge> e;
  for (int k = 0; k < 4; ++k) {
    const int a = q[k], b = q[(k + 1) % 4];
    if (a != b) e.push_back({a, b});
  }
  return e;
}

std::uint64_t EdgeKey(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

void CheckStructure(const Mesh& mesh) {
  const int n_nodes = mesh.NodeCount();
  const int n_panels = mesh.PanelCount();
  for (int p = 0; p < n_panels; ++p) {
    for (int i : mesh.panels[p]) {
      if (i < 0 || i >= n_nodes) {
        throw MeshError("mesh: " + PanelLabel(mesh, p) + " refers to node " + std::to_string(i) +
                        ", but the mesh has " + std::to_string(n_nodes) + " nodes");
      }
    }
  }
  std::vector<int> owner(n_panels, -1);
  for (int c = 0; c < static_cast<int>(mesh.components.size()); ++c) {
    const Component& comp = mesh.components[c];
    if (comp.first_panel < 0 || comp.panel_count < 0 ||
        comp.first_panel + comp.panel_count > n_panels) {
      throw MeshError(ComponentLabel(mesh, c) + ": panel range [" +
                      std::to_string(comp.first_panel) + ", " +
                      std::to_string(comp.first_panel + comp.panel_count) +
                      ") does not fit the mesh's " + std::to_string(n_panels) + " panels");
    }
    for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) {
      if (owner[p] >= 0) {
        throw MeshError("mesh: panel " + PanelNo(mesh, p) + " belongs to " +
                        ComponentLabel(mesh, owner[p]) + " and to " + ComponentLabel(mesh, c) +
                        "; expected exactly one component");
      }
      owner[p] = c;
    }
  }
  for (int p = 0; p < n_panels; ++p) {
    if (owner[p] < 0) {
      throw MeshError("mesh: panel " + PanelNo(mesh, p) +
                      " belongs to no component; expected exactly one component");
    }
    const auto& q = mesh.panels[p];
    for (int a = 0; a < 4; ++a) {
      for (int b = a + 1; b < 4; ++b) {
        if (q[a] != q[b]) continue;
        const bool last_repeats = (a == 2 && b == 3) || (a == 0 && b == 3);
        if (!last_repeats) {
          throw MeshError(
              ComponentLabel(mesh, owner[p]) + ": " + PanelLabel(mesh, p) + " repeats node " +
              NodeNo(mesh, q[a]) + " in slots " + std::to_string(a) + " and " +
              std::to_string(b) +
              "; a triangle must repeat its last node (i3 == i2 or i3 == i0) and no other");
        }
      }
    }
  }
  if (!mesh.transpiration.empty() && static_cast<int>(mesh.transpiration.size()) != n_panels) {
    throw MeshError("mesh: transpiration has " + std::to_string(mesh.transpiration.size()) +
                    " values for " + std::to_string(n_panels) +
                    " panels; expected one per panel or none");
  }
}

void CheckAreas(const Mesh& mesh, int c) {
  const Component& comp = mesh.components[c];
  const double size = ComponentSize(mesh, comp);
  const double min_area = 1e-12 * size * size;
  for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) {
    const double area = VectorArea(mesh, p).norm();
    if (!(area >= min_area)) {  // also catches NaN coordinates
      throw MeshError(ComponentLabel(mesh, c) + ": " + PanelLabel(mesh, p) + " has area " +
                      Num(area) + " m^2; expected at least 1e-12 * (component size " + Num(size) +
                      " m)^2 = " + Num(min_area) + " m^2 (collapsed or degenerate panel)");
    }
  }
}

// Items 3-5 of the list in the header: the surface (one component, or the components of one
// assembly) must be a closed (a thin component: an open), consistently oriented two-manifold.
void CheckTopology(const Mesh& mesh, const std::vector<int>& group,
                   const MeshCheckOptions& options) {
  std::vector<int> panels;
  for (int c : group) {
    const Component& comp = mesh.components[c];
    for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) {
      panels.push_back(p);
    }
  }
  struct Use {
    int panel;
    int from, to;
  };
  std::unordered_map<std::uint64_t, std::vector<Use>> uses;
  for (int p : panels) {
    for (const Edge& e : PanelEdges(mesh.panels[p])) {
      uses[EdgeKey(e.from, e.to)].push_back({p, e.from, e.to});
    }
  }
  double size = 0.0;
  for (int c : group) size = std::max(size, ComponentSize(mesh, mesh.components[c]));
  const double plane_tol = 1e-9 * size;
  auto on_symmetry_plane = [&](const Edge& e) {
    return options.symmetry_plane_y0 && std::abs(mesh.nodes_body[e.from].y()) <= plane_tol &&
           std::abs(mesh.nodes_body[e.to].y()) <= plane_tol;
  };
  auto edge_label = [&](const Edge& e) {
    return "edge " + NodeNo(mesh, e.from) + " -> " + NodeNo(mesh, e.to) +
           (mesh.file_node_tags.empty() ? "" : " (the file's node tags)");
  };

  // Open and non-manifold edges. A sheet's boundary (leading edge, tips, trailing edge) is open by
  // design; an edge shared by three panels is wrong on a sheet too.
  for (int p : panels) {
    for (const Edge& e : PanelEdges(mesh.panels[p])) {
      const std::vector<Use>& u = uses[EdgeKey(e.from, e.to)];
      const int c = mesh.ComponentOf(p);
      if (u.size() == 1 && !mesh.components[c].thin && !on_symmetry_plane(e)) {
        throw MeshError(ComponentLabel(mesh, c) + ": " + edge_label(e) + " of " +
                        PanelLabel(mesh, p) +
                        " is used by no other panel; expected a closed surface, every edge shared "
                        "by exactly two panels (a missing panel, or nodes not shared)");
      }
      if (u.size() > 2) {
        std::string list;
        for (const Use& x : u) list += (list.empty() ? "" : ", ") + PanelNo(mesh, x.panel);
        throw MeshError(ComponentLabel(mesh, c) + ": " + edge_label(e) + " is used by " +
                        std::to_string(u.size()) + " panels (" + list + "); expected exactly two");
      }
    }
  }

  // Orientation: across a shared edge the two panels must run in opposite directions. The panel
  // across edge e of p is the other entry of uses[e]; it "conflicts" when it runs the same way.
  auto neighbour = [&](int p, const Edge& e) -> const Use* {
    const std::vector<Use>& u = uses[EdgeKey(e.from, e.to)];
    if (u.size() != 2) return nullptr;
    return u[0].panel == p ? &u[1] : &u[0];
  };
  for (int p : panels) {
    int shared = 0, conflicts = 0;
    std::string list;
    for (const Edge& e : PanelEdges(mesh.panels[p])) {
      const Use* n = neighbour(p, e);
      if (n == nullptr) continue;
      ++shared;
      if (n->from == e.from) ++conflicts;
      list += (list.empty() ? "" : ", ") + PanelNo(mesh, n->panel);
    }
    if (shared > 0 && conflicts == shared) {
      throw MeshError(ComponentLabel(mesh, mesh.ComponentOf(p)) + ": " + PanelLabel(mesh, p) +
                      " is inverted: it traverses each of its " + std::to_string(shared) +
                      " edges in the same direction as the neighbour across it (panels " + list +
                      "), so its normal disagrees with all of them; expected its nodes "
                      "counter-clockwise seen from the fluid");
    }
  }
  for (int p : panels) {
    for (const Edge& e : PanelEdges(mesh.panels[p])) {
      const Use* n = neighbour(p, e);
      if (n != nullptr && n->from == e.from) {
        throw MeshError(ComponentLabel(mesh, mesh.ComponentOf(p)) + ": panels " +
                        PanelNo(mesh, p) + " and " + PanelNo(mesh, n->panel) + " both traverse " +
                        edge_label(e) +
                        " in the same direction, so their normals are inconsistent; expected "
                        "opposite directions (nodes counter-clockwise seen from the fluid)");
      }
    }
  }
}

void CheckVolume(const Mesh& mesh, const std::vector<int>& group, const MeshCheckOptions& options) {
  // An open sheet encloses nothing; its orientation is checked against its shedding line.
  if (mesh.components[group.front()].thin) return;
  const double v = SurfaceVolume(mesh, group, options.symmetry_plane_y0);
  // A zero-thickness closed sheet encloses no volume; allow its round-off, not a real inversion.
  double size = 0.0;
  for (int c : group) size = std::max(size, ComponentSize(mesh, mesh.components[c]));
  if (v < -1e-10 * size * size * size) {
    std::string who = ComponentLabel(mesh, group.front());
    for (size_t k = 1; k < group.size(); ++k) who += " + " + ComponentLabel(mesh, group[k]);
    throw MeshError(who + " encloses a negative volume (" + Num(v) +
                    " m^3): its normals point into the body; expected nodes counter-clockwise seen "
                    "from the fluid (reverse every panel's node order)");
  }
}

// Whether panel q runs from a to b along one of its edges.
bool Traverses(const std::array<int, 4>& q, int a, int b) {
  for (const Edge& e : PanelEdges(q)) {
    if (e.from == a && e.to == b) return true;
  }
  return false;
}

void CheckSheddingLine(const Mesh& mesh, int l) {
  const SheddingLine& line = mesh.shedding_lines[l];
  const std::string where = LineLabel(mesh, l) + ": ";
  if (line.nodes.size() < 2 || line.upper_panels.size() + 1 != line.nodes.size() ||
      line.lower_panels.size() + 1 != line.nodes.size()) {
    throw MeshError(where + "has " + std::to_string(line.nodes.size()) + " nodes, " +
                    std::to_string(line.upper_panels.size()) + " upper and " +
                    std::to_string(line.lower_panels.size()) +
                    " lower panels; expected at least 2 nodes and nodes.size() == "
                    "upper_panels.size() + 1 == lower_panels.size() + 1");
  }
  for (size_t k = 0; k < line.nodes.size(); ++k) {
    if (line.nodes[k] < 0 || line.nodes[k] >= mesh.NodeCount()) {
      throw MeshError(where + "nodes[" + std::to_string(k) +
                      "] = " + std::to_string(line.nodes[k]) + " is out of range; the mesh has " +
                      std::to_string(mesh.NodeCount()) + " nodes");
    }
  }
  for (int side = 0; side < 2; ++side) {
    const std::vector<int>& panels = side == 0 ? line.upper_panels : line.lower_panels;
    const std::string field = side == 0 ? "upper_panels" : "lower_panels";
    for (size_t k = 0; k < panels.size(); ++k) {
      if (side == 1 && panels[k] == -1) continue;  // a sheet edge; checked below
      if (panels[k] < 0 || panels[k] >= mesh.PanelCount()) {
        throw MeshError(where + field + "[" + std::to_string(k) +
                        "] = " + std::to_string(panels[k]) + " is out of range; the mesh has " +
                        std::to_string(mesh.PanelCount()) + " panels");
      }
    }
  }
  // A thin component is a sheet with one side: its edges have no lower panel, and only its
  // edges may lack one (a closed body's Kutta condition needs both sides).
  for (size_t k = 0; k < line.upper_panels.size(); ++k) {
    const std::string at = std::string("[") + std::to_string(k) + "]";
    const int upper = line.upper_panels[k], lower = line.lower_panels[k];
    const int c = mesh.ComponentOf(upper);
    const bool sheet = mesh.components[c].thin;
    if (sheet && lower != -1) {
      throw MeshError(where + "upper_panels" + at + " = " + PanelNo(mesh, upper) +
                      " belongs to the thin " + ComponentLabel(mesh, c) + ", but lower_panels" +
                      at + " = " + PanelNo(mesh, lower) +
                      "; expected -1 (a sheet edge has no lower panel)");
    }
    if (!sheet && lower == -1 && !line.open_base) {
      throw MeshError(where + "lower_panels" + at + " = -1 (a sheet edge), but upper_panels" + at +
                      " = " + PanelNo(mesh, upper) + " belongs to " + ComponentLabel(mesh, c) +
                      ", which is not thin; expected the panel below the edge");
    }
    if (lower != -1 && mesh.components[mesh.ComponentOf(lower)].thin) {
      throw MeshError(
          where + "lower_panels" + at + " = " + PanelNo(mesh, lower) + " belongs to the thin " +
          ComponentLabel(mesh, mesh.ComponentOf(lower)) +
          "; a sheet panel can only be an upper panel (its normal points to the upper side)");
    }
  }
  for (size_t k = 0; k + 1 < line.nodes.size(); ++k) {
    const int a = line.nodes[k], b = line.nodes[k + 1];
    const std::string edge = "edge " + std::to_string(k) + " (nodes " + NodeNo(mesh, a) + " -> " +
                             NodeNo(mesh, b) + "): ";
    for (int side = 0; side < 2; ++side) {
      const int p = side == 0 ? line.upper_panels[k] : line.lower_panels[k];
      if (p == -1) continue;  // the missing lower side of a sheet edge
      const std::string name = side == 0 ? "upper" : "lower";
      const auto& q = mesh.panels[p];
      // The upper panel runs a -> b (it and the wake form one sheet whose normal points up);
      // the lower panel runs b -> a.
      const int from = side == 0 ? a : b, to = side == 0 ? b : a;
      if (Traverses(q, from, to)) continue;
      if (Traverses(q, to, from)) {
        throw MeshError(where + edge + name + " " + PanelLabel(mesh, p) +
                        " traverses the edge as " + NodeNo(mesh, to) + " -> " +
                        NodeNo(mesh, from) + "; expected " + NodeNo(mesh, from) + " -> " +
                        NodeNo(mesh, to) +
                        " so that the wake normal points to the upper side (upper and lower panels "
                        "swapped, or the nodes reversed)");
      }
      throw MeshError(where + edge + name + " " + PanelLabel(mesh, p) +
                      " does not contain the edge");
    }
  }
}

}  // namespace

double ComponentVolume(const Mesh& mesh, int component, bool about_plane_y0) {
  return SurfaceVolume(mesh, {component}, about_plane_y0);
}

double SurfaceVolume(const Mesh& mesh, const std::vector<int>& components, bool about_plane_y0) {
  // The reference point only matters for an open surface; for a closed one it cancels, and taking
  // it inside the body keeps the terms small. For a half body open on y = 0 it must lie on that
  // plane, where the missing face contributes (x - ref) . n = 0.
  Vec3 ref = Vec3::Zero();
  int count = 0;
  for (int c : components) {
    const Component& comp = mesh.components.at(c);
    for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) {
      for (int i : mesh.panels[p]) {
        ref += mesh.nodes_body[i];
        ++count;
      }
    }
  }
  if (count == 0) return 0.0;
  ref /= count;
  if (about_plane_y0) ref.y() = 0.0;
  // For a bilinear patch x(u, v) = a + b u + c v + d u v, integral of x . (x_u x x_v) over the
  // unit square equals (mean of the corners) . (d1 x d2) / 2 exactly: both are
  // [a,b,c] + [a,b,d]/2 + [a,d,c]/2 - [b,c,d]/4. So the sum is the exact flux of x / 3.
  double v = 0.0;
  for (int c : components) {
    const Component& comp = mesh.components.at(c);
    for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) {
      const auto& q = mesh.panels[p];
      const auto& x = mesh.nodes_body;
      const Vec3 mean = 0.25 * (x[q[0]] + x[q[1]] + x[q[2]] + x[q[3]]) - ref;
      v += mean.dot(VectorArea(mesh, p));
    }
  }
  return v / 3.0;
}

std::vector<std::vector<int>> ClosedSurfaces(const Mesh& mesh) {
  std::vector<std::vector<int>> groups;
  std::vector<int> assembly_group;
  for (int c = 0; c < static_cast<int>(mesh.components.size()); ++c) {
    const int a = mesh.components[c].assembly;
    if (a < 0) {
      groups.push_back({c});
      continue;
    }
    if (a >= static_cast<int>(assembly_group.size())) assembly_group.resize(a + 1, -1);
    if (assembly_group[a] < 0) {
      assembly_group[a] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[assembly_group[a]].push_back(c);
  }
  return groups;
}

double ComponentArea(const Mesh& mesh, int component) {
  const Component& comp = mesh.components.at(component);
  double a = 0.0;
  for (int p = comp.first_panel; p < comp.first_panel + comp.panel_count; ++p) {
    a += VectorArea(mesh, p).norm();
  }
  return a;
}

void CheckMesh(const Mesh& mesh) { CheckMesh(mesh, MeshCheckOptions()); }

void CheckMesh(const Mesh& mesh, const MeshCheckOptions& options) {
  CheckStructure(mesh);
  const int n_components = static_cast<int>(mesh.components.size());
  for (int c = 0; c < n_components; ++c) CheckAreas(mesh, c);
  const std::vector<std::vector<int>> surfaces = ClosedSurfaces(mesh);
  for (const std::vector<int>& g : surfaces) CheckTopology(mesh, g, options);
  for (const std::vector<int>& g : surfaces) CheckVolume(mesh, g, options);
  for (int l = 0; l < static_cast<int>(mesh.shedding_lines.size()); ++l) {
    CheckSheddingLine(mesh, l);
  }
}

}  // namespace upanel
