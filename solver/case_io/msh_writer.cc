#include "solver/case_io/msh_writer.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace upanel {

namespace {

// Coordinates in the shortest form that reads back to the same double.
std::string Exact(double v) {
  char text[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(text, sizeof text, "%.*g", precision, v);
    if (std::strtod(text, nullptr) == v) break;
  }
  return text;
}

struct Entity {
  int dim = 2;
  std::vector<int> physical;  // physical tags
  std::vector<int> items;     // panels (dim 2) or the line's index (dim 1)
};

}  // namespace

void WriteMsh(const Mesh& mesh, std::ostream& out) {
  // Physical groups and entities: per component its plain panels, then each face.
  std::vector<std::pair<int, std::string>> physical;  // (dim, name); tag = index + 1
  std::vector<Entity> surfaces, curves;
  for (const Component& c : mesh.components) {
    physical.push_back({2, c.name});
    const int component_tag = static_cast<int>(physical.size());
    std::vector<char> in_face(mesh.PanelCount(), 0);
    for (const PanelGroup& g : c.faces) {
      for (int p : g.panels) in_face[p] = 1;
    }
    Entity plain{2, {component_tag}, {}};
    for (int p = c.first_panel; p < c.first_panel + c.panel_count; ++p) {
      if (!in_face[p]) plain.items.push_back(p);
    }
    if (!plain.items.empty()) surfaces.push_back(plain);
    for (const PanelGroup& g : c.faces) {
      physical.push_back({2, c.name + "." + g.name});
      surfaces.push_back({2, {component_tag, static_cast<int>(physical.size())}, g.panels});
    }
  }
  // Curves: items[0] is the chain's index in `chains` (a line's nodes or a wake path).
  std::vector<const std::vector<int>*> chains;
  for (const SheddingLine& line : mesh.shedding_lines) {
    const std::pair<const char*, const std::vector<int>*> parts[] = {
        {"", &line.nodes}, {".start_path", &line.start_path}, {".end_path", &line.end_path}};
    for (const auto& [suffix, chain] : parts) {
      if (chain->size() < 2) continue;
      physical.push_back({1, line.name + suffix});
      curves.push_back({1, {static_cast<int>(physical.size())}, {static_cast<int>(chains.size())}});
      chains.push_back(chain);
    }
  }

  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << physical.size() << "\n";
  for (size_t k = 0; k < physical.size(); ++k) {
    out << physical[k].first << " " << k + 1 << " \"" << physical[k].second << "\"\n";
  }
  out << "$EndPhysicalNames\n";

  // Entities with their bounding boxes (of their nodes) and physical tags; no boundary lists.
  auto box = [&](const std::vector<int>& node_ids) {
    Vec3 lo = mesh.nodes_body[node_ids.front()], hi = lo;
    for (int i : node_ids) {
      lo = lo.cwiseMin(mesh.nodes_body[i]);
      hi = hi.cwiseMax(mesh.nodes_body[i]);
    }
    return Exact(lo.x()) + " " + Exact(lo.y()) + " " + Exact(lo.z()) + " " + Exact(hi.x()) + " " +
           Exact(hi.y()) + " " + Exact(hi.z());
  };
  auto physical_list = [](const Entity& e) {
    std::string s = std::to_string(e.physical.size());
    for (int t : e.physical) s += " " + std::to_string(t);
    return s;
  };
  out << "$Entities\n0 " << curves.size() << " " << surfaces.size() << " 0\n";
  for (size_t k = 0; k < curves.size(); ++k) {
    out << k + 1 << " " << box(*chains[curves[k].items[0]]) << " "
        << physical_list(curves[k]) << " 0\n";
  }
  for (size_t k = 0; k < surfaces.size(); ++k) {
    std::vector<int> ids;
    for (int p : surfaces[k].items) ids.insert(ids.end(), mesh.panels[p].begin(), mesh.panels[p].end());
    out << k + 1 << " " << box(ids) << " " << physical_list(surfaces[k]) << " 0\n";
  }
  out << "$EndEntities\n";

  const int n_nodes = mesh.NodeCount();
  out << "$Nodes\n1 " << n_nodes << " 1 " << n_nodes << "\n2 1 0 " << n_nodes << "\n";
  for (int i = 1; i <= n_nodes; ++i) out << i << "\n";
  for (const Vec3& x : mesh.nodes_body) {
    out << Exact(x.x()) << " " << Exact(x.y()) << " " << Exact(x.z()) << "\n";
  }
  out << "$EndNodes\n";

  // Elements: per surface entity its quadrilaterals and its triangles (one block each type);
  // per curve its edges.
  struct Block {
    int dim, entity, type;
    std::vector<std::pair<int, std::vector<int>>> elements;  // tag, node tags
  };
  std::vector<Block> blocks;
  int n_elements = 0;
  for (size_t k = 0; k < surfaces.size(); ++k) {
    Block quads{2, static_cast<int>(k) + 1, 3, {}}, triangles{2, static_cast<int>(k) + 1, 2, {}};
    for (int p : surfaces[k].items) {
      const auto& q = mesh.panels[p];
      const bool triangle = q[3] == q[2] || q[3] == q[0];
      std::vector<int> nodes = {q[0] + 1, q[1] + 1, q[2] + 1};
      if (!triangle) nodes.push_back(q[3] + 1);
      (triangle ? triangles : quads).elements.push_back({p + 1, nodes});
    }
    for (Block* b : {&quads, &triangles}) {
      if (b->elements.empty()) continue;
      n_elements += static_cast<int>(b->elements.size());
      blocks.push_back(std::move(*b));
    }
  }
  int tag = mesh.PanelCount();
  for (size_t k = 0; k < curves.size(); ++k) {
    const std::vector<int>& chain = *chains[curves[k].items[0]];
    Block edges{1, static_cast<int>(k) + 1, 1, {}};
    for (size_t e = 0; e + 1 < chain.size(); ++e) {
      edges.elements.push_back({++tag, {chain[e] + 1, chain[e + 1] + 1}});
    }
    n_elements += static_cast<int>(edges.elements.size());
    blocks.push_back(std::move(edges));
  }
  out << "$Elements\n" << blocks.size() << " " << n_elements << " 1 " << std::max(tag, 1) << "\n";
  for (const Block& b : blocks) {
    out << b.dim << " " << b.entity << " " << b.type << " " << b.elements.size() << "\n";
    for (const auto& [element, nodes] : b.elements) {
      out << element;
      for (int n : nodes) out << " " << n;
      out << "\n";
    }
  }
  out << "$EndElements\n";
}

}  // namespace upanel
