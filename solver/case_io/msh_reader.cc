#include "solver/case_io/msh_reader.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <numeric>
#include <set>
#include <vector>

#ifdef UPANEL_HAVE_GMSH
#include <gmsh.h>

#endif

namespace upanel {

#ifndef UPANEL_HAVE_GMSH

bool MshReadingAvailable() { return false; }

Mesh ReadMsh(const std::string& path) {
  throw MshError(path + ": this build reads no .msh files (it was built without the Gmsh "
                        "library, Debian's libgmsh-dev)");
}

#else

bool MshReadingAvailable() { return true; }

namespace {

// The Gmsh library holds one model per process: one reader at a time, and the session (its
// initialisation, the silenced terminal, the log of its messages) ends with the read.
std::mutex& GmshLock() {
  static std::mutex lock;
  return lock;
}

class GmshSession {
 public:
  GmshSession() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::logger::start();
  }
  ~GmshSession() {
    gmsh::logger::stop();
    gmsh::finalize();
  }
  // Gmsh's last error message, or "" when it logged none.
  static std::string LastError() {
    std::vector<std::string> log;
    gmsh::logger::get(log);
    std::string error;
    for (const std::string& line : log) {
      if (line.rfind("Error", 0) == 0) error = line;
    }
    return error;
  }
};

struct Group {
  int dim = 0, tag = 0;
  std::string name;
  std::vector<int> entities;
};

// The elements of a group: (element tag, node tags), with the Gmsh type of each.
struct Element {
  std::size_t tag = 0;
  int type = 0;
  std::vector<std::size_t> nodes;
};

std::vector<Element> GroupElements(const Group& g) {
  std::vector<Element> out;
  for (int entity : g.entities) {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, g.dim, entity);
    for (size_t t = 0; t < types.size(); ++t) {
      const size_t per = tags[t].empty() ? 0 : nodes[t].size() / tags[t].size();
      for (size_t e = 0; e < tags[t].size(); ++e) {
        out.push_back({tags[t][e], types[t],
                       std::vector<std::size_t>(nodes[t].begin() + e * per,
                                                nodes[t].begin() + (e + 1) * per)});
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const Element& a, const Element& b) { return a.tag < b.tag; });
  return out;
}

// An open chain of the edges (a, b): its nodes in order, starting at the end that the first
// edge leaves from when it is an end. Empty when the edges are not one open chain.
std::vector<int> Chain(const std::vector<std::pair<int, int>>& edges) {
  std::map<int, std::vector<int>> next;
  for (const auto& [a, b] : edges) {
    next[a].push_back(b);
    next[b].push_back(a);
  }
  std::vector<int> ends;
  for (const auto& [n, adjacent] : next) {
    if (adjacent.size() > 2) return {};
    if (adjacent.size() == 1) ends.push_back(n);
  }
  if (ends.size() != 2) return {};
  const int first = edges.front().first;
  const int start = first == ends[0] || first == ends[1] ? first : ends[0];
  std::vector<int> chain = {start};
  int previous = -1, at = start;
  while (chain.size() <= edges.size()) {
    const std::vector<int>& adjacent = next[at];
    const int to = adjacent[0] != previous ? adjacent[0] : (adjacent.size() > 1 ? adjacent[1] : -1);
    if (to < 0) break;
    previous = at;
    at = to;
    chain.push_back(at);
  }
  if (chain.size() != edges.size() + 1) return {};
  return chain;
}

}  // namespace

namespace {

// A line "<component>.base_<side>" of a component with a face "base" whose edges each have one
// panel of that face: an open base's rim (msh_reader.h). Its upper panels become the side panels
// (the line turned if it ran the other way), its lower ones -1.
void MarkOpenBase(const Mesh& mesh, const std::string& where, SheddingLine* line) {
  const std::size_t dot = line->name.rfind(".base_");
  if (dot == std::string::npos) return;
  const std::string owner = line->name.substr(0, dot);
  const PanelGroup* face = nullptr;
  for (const Component& c : mesh.components) {
    if (c.name != owner) continue;
    for (const PanelGroup& g : c.faces)
      if (g.name == "base") face = &g;
  }
  if (face == nullptr) return;
  const std::set<int> on_face(face->panels.begin(), face->panels.end());
  bool side_is_upper = true;
  for (std::size_t k = 0; k < line->upper_panels.size(); ++k) {
    const int up = line->upper_panels[k], down = line->lower_panels[k];
    const bool up_face = on_face.count(up) > 0, down_face = down >= 0 && on_face.count(down) > 0;
    if (up_face == down_face) {
      throw MshError(where + "physical group '" + line->name + "': edge " + std::to_string(k) +
                     " is not between the face '" + owner +
                     ".base' and a side panel; expected a base rim line (its name ends in "
                     "'.base_<side>')");
    }
    if (k == 0) side_is_upper = !up_face;
    if (side_is_upper == up_face) {
      throw MshError(where + "physical group '" + line->name + "': edge " + std::to_string(k) +
                     " has the base face on the other side than edge 0");
    }
  }
  std::vector<int> side;
  for (std::size_t k = 0; k < line->upper_panels.size(); ++k)
    side.push_back(side_is_upper ? line->upper_panels[k] : line->lower_panels[k]);
  if (!side_is_upper) {
    std::reverse(line->nodes.begin(), line->nodes.end());
    std::reverse(side.begin(), side.end());
  }
  line->upper_panels = side;
  line->lower_panels.assign(side.size(), -1);
  line->open_base = true;
  line->open_face = face->panels;
}

}  // namespace

Mesh ReadMsh(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw MshError(path + ": no such file");
  std::lock_guard<std::mutex> hold(GmshLock());
  GmshSession session;
  const std::string where = path + ": ";
  try {
    gmsh::open(path);
  } catch (...) {
    const std::string error = GmshSession::LastError();
    throw MshError(where + "Gmsh cannot read it" + (error.empty() ? "" : " (" + error + ")"));
  }
  if (const std::string error = GmshSession::LastError(); !error.empty()) {
    throw MshError(where + "Gmsh cannot read it (" + error + ")");
  }

  // Nodes, in tag order.
  std::vector<std::size_t> node_tags;
  std::vector<double> xyz, parametric;
  gmsh::model::mesh::getNodes(node_tags, xyz, parametric, -1, -1, false, false);
  std::vector<size_t> order(node_tags.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return node_tags[a] < node_tags[b]; });
  Mesh mesh;
  std::map<std::size_t, int> node_index;
  for (size_t k : order) {
    node_index[node_tags[k]] = mesh.NodeCount();
    mesh.file_node_tags.push_back(static_cast<long long>(node_tags[k]));
    mesh.nodes_body.emplace_back(xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2]);
  }

  // Physical groups.
  gmsh::vectorpair dim_tags;
  gmsh::model::getPhysicalGroups(dim_tags);
  std::vector<Group> components, faces, lines, paths;
  for (const auto& [dim, tag] : dim_tags) {
    Group g;
    g.dim = dim;
    g.tag = tag;
    gmsh::model::getPhysicalName(dim, tag, g.name);
    if (g.name.empty()) g.name = "physical " + std::to_string(dim) + " " + std::to_string(tag);
    gmsh::model::getEntitiesForPhysicalGroup(dim, tag, g.entities);
    const bool dotted = g.name.find('.') != std::string::npos;
    auto ends_with = [&](const std::string& suffix) {
      return g.name.size() > suffix.size() &&
             g.name.compare(g.name.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    if (dim == 2) {
      (dotted ? faces : components).push_back(g);
    } else if (dim == 1) {
      (ends_with(".start_path") || ends_with(".end_path") ? paths : lines).push_back(g);
    } else {
      throw MshError(where + "physical group '" + g.name + "' has dimension " + std::to_string(dim) +
                     "; expected surfaces (2: components and faces) and curves (1: shedding lines)");
    }
  }
  if (components.empty()) {
    throw MshError(where + "no surface physical group; expected one per component, named after it");
  }

  // Components: their elements, ordered by their smallest element tag.
  std::map<std::size_t, int> owner;  // element tag -> component
  std::vector<std::vector<Element>> component_elements;
  for (size_t c = 0; c < components.size(); ++c) {
    std::vector<Element> elements = GroupElements(components[c]);
    for (const Element& e : elements) {
      if (e.type != 2 && e.type != 3) {
        throw MshError(where + "physical group '" + components[c].name + "': element " +
                       std::to_string(e.tag) + " is of Gmsh type " + std::to_string(e.type) +
                       "; expected 3-node triangles (2) and 4-node quadrilaterals (3)");
      }
      const auto [it, fresh] = owner.emplace(e.tag, static_cast<int>(c));
      if (!fresh) {
        throw MshError(where + "element " + std::to_string(e.tag) + " is in both '" +
                       components[it->second].name + "' and '" + components[c].name +
                       "'; expected each panel in one component");
      }
    }
    component_elements.push_back(std::move(elements));
  }
  {
    std::vector<int> types;
    std::vector<std::vector<std::size_t>> tags, nodes;
    gmsh::model::mesh::getElements(types, tags, nodes, 2, -1);
    for (const auto& t : tags) {
      for (std::size_t e : t) {
        if (owner.count(e) == 0) {
          throw MshError(where + "element " + std::to_string(e) +
                         " (a surface element) is in no component; expected every surface element "
                         "in one surface physical group named after its component");
        }
      }
    }
  }
  std::vector<size_t> component_order(components.size());
  std::iota(component_order.begin(), component_order.end(), 0);
  std::sort(component_order.begin(), component_order.end(), [&](size_t a, size_t b) {
    const std::size_t ta = component_elements[a].empty() ? 0 : component_elements[a].front().tag;
    const std::size_t tb = component_elements[b].empty() ? 0 : component_elements[b].front().tag;
    return ta < tb;
  });
  std::map<std::size_t, int> panel_of;  // element tag -> panel
  for (size_t c : component_order) {
    Component comp;
    comp.name = components[c].name;
    comp.first_panel = mesh.PanelCount();
    for (const Element& e : component_elements[c]) {
      std::array<int, 4> q;
      for (size_t k = 0; k < 4; ++k) q[k] = node_index.at(e.nodes[std::min(k, e.nodes.size() - 1)]);
      panel_of[e.tag] = mesh.PanelCount();
      mesh.panels.push_back(q);
      mesh.file_element_tags.push_back(static_cast<long long>(e.tag));
    }
    comp.panel_count = mesh.PanelCount() - comp.first_panel;
    mesh.components.push_back(std::move(comp));
  }
  auto component_named = [&](const std::string& name) -> Component* {
    for (Component& c : mesh.components) {
      if (c.name == name) return &c;
    }
    return nullptr;
  };

  // Faces.
  for (const Group& g : faces) {
    const std::string owner_name = g.name.substr(0, g.name.find('.'));
    Component* comp = component_named(owner_name);
    if (comp == nullptr) {
      throw MshError(where + "physical group '" + g.name + "' names no component '" + owner_name +
                     "'; expected a face as <component>.<face>");
    }
    PanelGroup face{g.name.substr(owner_name.size() + 1), {}};
    for (const Element& e : GroupElements(g)) {
      const auto it = panel_of.find(e.tag);
      if (it == panel_of.end() || mesh.ComponentOf(it->second) !=
                                      static_cast<int>(comp - mesh.components.data())) {
        throw MshError(where + "physical group '" + g.name + "': element " + std::to_string(e.tag) +
                       " is not a panel of '" + owner_name + "'");
      }
      face.panels.push_back(it->second);
    }
    comp->faces.push_back(std::move(face));
  }

  // Edges of the panels: (from, to) per panel, and which panels use each undirected edge.
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> edge_use;  // -> (panel, from)
  for (int p = 0; p < mesh.PanelCount(); ++p) {
    const auto& q = mesh.panels[p];
    for (int k = 0; k < 4; ++k) {
      const int a = q[k], b = q[(k + 1) % 4];
      if (a != b) edge_use[std::minmax(a, b)].push_back({p, a});
    }
  }
  // Thin components (an edge of one panel) and assemblies (an edge of two components).
  std::vector<int> assembly(mesh.components.size(), -1);
  for (const auto& [edge, uses] : edge_use) {
    if (uses.size() == 1) mesh.components[mesh.ComponentOf(uses[0].first)].thin = true;
    if (uses.size() == 2) {
      const int a = mesh.ComponentOf(uses[0].first), b = mesh.ComponentOf(uses[1].first);
      if (a == b) continue;
      const int id = assembly[a] >= 0 ? assembly[a] : assembly[b] >= 0 ? assembly[b] : a;
      for (int c : {a, b}) {
        if (assembly[c] >= 0 && assembly[c] != id) {
          const int old = assembly[c];
          for (int& x : assembly) x = x == old ? id : x;
        }
        assembly[c] = id;
      }
    }
  }
  std::map<int, int> renumber;
  for (size_t c = 0; c < assembly.size(); ++c) {
    if (assembly[c] < 0) continue;
    const auto [it, fresh] = renumber.emplace(assembly[c], static_cast<int>(renumber.size()));
    mesh.components[c].assembly = it->second;
  }

  // Shedding lines.
  auto line_edges = [&](const Group& g) {
    std::vector<std::pair<int, int>> edges;
    for (const Element& e : GroupElements(g)) {
      if (e.type != 1) {
        throw MshError(where + "physical group '" + g.name + "': element " + std::to_string(e.tag) +
                       " is of Gmsh type " + std::to_string(e.type) +
                       "; expected 2-node lines (1) along panel edges");
      }
      edges.push_back({node_index.at(e.nodes[0]), node_index.at(e.nodes[1])});
      if (edge_use.count(std::minmax(edges.back().first, edges.back().second)) == 0) {
        throw MshError(where + "physical group '" + g.name + "': element " + std::to_string(e.tag) +
                       " (nodes " + std::to_string(e.nodes[0]) + ", " + std::to_string(e.nodes[1]) +
                       ") is not an edge of any panel; a shedding line must run along panel edges");
      }
    }
    if (edges.empty()) throw MshError(where + "physical group '" + g.name + "' has no elements");
    std::vector<int> chain = Chain(edges);
    if (chain.empty()) {
      throw MshError(where + "physical group '" + g.name +
                     "': its edges are not one open chain (a branch, a closed loop or pieces)");
    }
    return chain;
  };
  for (const Group& g : lines) {
    SheddingLine line;
    line.name = g.name;
    line.separation = g.name.find(".le") != std::string::npos;
    line.nodes = line_edges(g);
    for (int pass = 0; pass < 2; ++pass) {
      line.upper_panels.clear();
      line.lower_panels.clear();
      bool reversed = false;
      for (size_t k = 0; k + 1 < line.nodes.size(); ++k) {
        const int a = line.nodes[k], b = line.nodes[k + 1];
        int upper = -1, lower = -1;
        for (const auto& [p, from] : edge_use.at(std::minmax(a, b))) (from == a ? upper : lower) = p;
        if (upper < 0) {
          // A sheet's edge has its one panel as the upper: the chain runs the other way.
          if (pass == 0 && k == 0) {
            std::reverse(line.nodes.begin(), line.nodes.end());
            reversed = true;
            break;
          }
          throw MshError(where + "physical group '" + g.name + "': no panel traverses its edge " +
                         std::to_string(k) + " from node " + std::to_string(node_tags[order[a]]) +
                         " to node " + std::to_string(node_tags[order[b]]) +
                         " while the edges before it are traversed the other way (inconsistent "
                         "panel normals along the line)");
        }
        line.upper_panels.push_back(upper);
        line.lower_panels.push_back(lower);
      }
      if (!reversed) break;
    }
    MarkOpenBase(mesh, where, &line);
    mesh.shedding_lines.push_back(std::move(line));
  }
  for (const Group& g : paths) {
    const bool start = g.name.size() > 11 && g.name.compare(g.name.size() - 11, 11, ".start_path") == 0;
    const std::string line_name = g.name.substr(0, g.name.rfind('.'));
    SheddingLine* line = nullptr;
    for (SheddingLine& l : mesh.shedding_lines) {
      if (l.name == line_name) line = &l;
    }
    if (line == nullptr) {
      throw MshError(where + "physical group '" + g.name + "' names no shedding line '" +
                     line_name + "'");
    }
    std::vector<int> chain = line_edges(g);
    const int from = start ? line->nodes.front() : line->nodes.back();
    if (chain.back() == from) std::reverse(chain.begin(), chain.end());
    if (chain.front() != from) {
      throw MshError(where + "physical group '" + g.name + "' does not start at the line's " +
                     (start ? "first" : "last") + " node");
    }
    (start ? line->start_path : line->end_path) = std::move(chain);
  }
  return mesh;
}

#endif

}  // namespace upanel
