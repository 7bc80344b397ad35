#include "solver/geometry/separation_line.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <set>
#include <sstream>
#include <utility>

namespace upanel {
namespace {

std::string Point(const Vec3& x) {
  std::ostringstream s;
  s << "[" << x.x() << ", " << x.y() << ", " << x.z() << "]";
  return s.str();
}

double DistanceToSegment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((x - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (x - (a + t * ab)).norm();
}

// The component's panel edges: per directed edge (a, b), the panels that traverse it a -> b.
struct EdgeGraph {
  std::map<std::pair<int, int>, std::vector<int>> directed;
  std::map<int, std::vector<int>> neighbours;

  EdgeGraph(const Mesh& mesh, const Component& c) {
    for (int p = c.first_panel; p < c.first_panel + c.panel_count; ++p) {
      const auto& q = mesh.panels[p];
      for (int i = 0; i < 4; ++i) {
        const int a = q[i], b = q[(i + 1) % 4];
        if (a == b) continue;  // a triangle's repeated node
        directed[{a, b}].push_back(p);
        neighbours[a].push_back(b);
        neighbours[b].push_back(a);
      }
    }
    for (auto& [node, list] : neighbours) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
  }
  const std::vector<int>& Traversing(int a, int b) const {
    static const std::vector<int> none;
    const auto it = directed.find({a, b});
    return it == directed.end() ? none : it->second;
  }
};

}  // namespace

SheddingLine TraceSeparationLine(const Mesh& mesh, int component,
                                 const std::vector<Vec3>& points_body, const std::string& name) {
  const Component& comp = mesh.components.at(component);
  if (points_body.size() < 2) {
    throw SeparationLineError(-1, "at least two points", std::to_string(points_body.size()));
  }
  const EdgeGraph graph(mesh, comp);
  const std::vector<Vec3>& x = mesh.nodes_body;

  // 1. Each point to its nearest node.
  std::vector<int> snapped;
  for (size_t i = 0; i < points_body.size(); ++i) {
    int best = -1;
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [node, list] : graph.neighbours) {
      const double di = (x[node] - points_body[i]).norm();
      if (di < d) {
        d = di;
        best = node;
      }
    }
    if (best < 0) throw SeparationLineError(-1, "a component with panels", "'" + comp.name + "' without");
    double mean = 0.0;
    const std::vector<int>& around = graph.neighbours.at(best);
    for (int m : around) mean += (x[m] - x[best]).norm();
    mean /= static_cast<double>(around.size());
    const double tolerance = 0.1 * mean;
    if (d > tolerance) {
      std::ostringstream want, got;
      want << "a point within " << tolerance << " m of a node of '" << comp.name
           << "' (a tenth of the node's mean edge length)";
      got << Point(points_body[i]) << ", " << d << " m from the nearest node " << Point(x[best]);
      throw SeparationLineError(static_cast<int>(i), want.str(), got.str());
    }
    if (!snapped.empty() && snapped.back() == best) {
      throw SeparationLineError(static_cast<int>(i), "a point on another node than the one before",
                                Point(points_body[i]) + " on the same node " + Point(x[best]));
    }
    snapped.push_back(best);
  }

  // 2. Between consecutive points, the cheapest path along the edges.
  std::vector<int> nodes = {snapped.front()};
  for (size_t s = 0; s + 1 < snapped.size(); ++s) {
    const int from = snapped[s], to = snapped[s + 1];
    const Vec3 &a = x[from], &b = x[to];
    std::map<int, double> cost;
    std::map<int, int> previous;
    using Entry = std::pair<double, int>;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
    cost[from] = 0.0;
    open.push({0.0, from});
    while (!open.empty()) {
      const auto [c, u] = open.top();
      open.pop();
      if (c > cost[u]) continue;
      if (u == to) break;
      for (int v : graph.neighbours.at(u)) {
        const double step =
            (x[v] - x[u]).norm() + 10.0 * DistanceToSegment(0.5 * (x[u] + x[v]), a, b);
        const auto it = cost.find(v);
        if (it == cost.end() || c + step < it->second) {
          cost[v] = c + step;
          previous[v] = u;
          open.push({c + step, v});
        }
      }
    }
    if (!cost.count(to)) {
      throw SeparationLineError(static_cast<int>(s + 1),
                                "a point reached along the edges of '" + comp.name + "' from " +
                                    Point(points_body[s]),
                                Point(points_body[s + 1]) + ", on another part of the surface");
    }
    std::vector<int> piece;
    for (int v = to; v != from; v = previous.at(v)) piece.push_back(v);
    std::reverse(piece.begin(), piece.end());
    nodes.insert(nodes.end(), piece.begin(), piece.end());
  }

  // 3. The edges' panels, checked against the rules above.
  std::set<std::pair<int, int>> shed;
  for (const SheddingLine& l : mesh.shedding_lines) {
    for (size_t k = 0; k + 1 < l.nodes.size(); ++k)
      shed.insert(std::minmax(l.nodes[k], l.nodes[k + 1]));
  }
  const auto fail_edge = [&](size_t k, const std::string& expected, const std::string& why) {
    std::ostringstream s;
    s << "edge " << k << " of the line, " << Point(x[nodes[k]]) << " -> " << Point(x[nodes[k + 1]])
      << ", " << why;
    throw SeparationLineError(-1, expected, s.str());
  };
  SheddingLine line;
  line.name = name;
  line.separation = true;
  bool reverse = false;
  for (size_t k = 0; k + 1 < nodes.size(); ++k) {
    const int a = nodes[k], b = nodes[k + 1];
    if (shed.count(std::minmax(a, b))) {
      fail_edge(k, "edges that no other shedding line has", "on another shedding line already");
    }
    const std::vector<int>& forward = graph.Traversing(a, b);
    const std::vector<int>& backward = graph.Traversing(b, a);
    if (comp.thin) {
      if (forward.size() + backward.size() != 1) {
        fail_edge(k, "free edges of the sheet (a leading edge, a tip): a thin wing separates "
                     "only from those", "inside the sheet");
      }
      const bool this_reversed = forward.empty();
      if (k > 0 && this_reversed != reverse) {
        fail_edge(k, "one run along the sheet's edge", "turning back along it");
      }
      reverse = this_reversed;
      line.upper_panels.push_back(forward.empty() ? backward[0] : forward[0]);
      line.lower_panels.push_back(-1);
    } else {
      if (forward.size() != 1 || backward.size() != 1) {
        fail_edge(k, "edges between two panels of the closed surface",
                  "with " + std::to_string(forward.size() + backward.size()) + " panels on it");
      }
      line.upper_panels.push_back(forward[0]);
      line.lower_panels.push_back(backward[0]);
    }
  }
  line.nodes = nodes;
  if (reverse) {
    std::reverse(line.nodes.begin(), line.nodes.end());
    std::reverse(line.upper_panels.begin(), line.upper_panels.end());
  }
  return line;
}

}  // namespace upanel
