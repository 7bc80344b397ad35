#include "solver/loads/spanwise_cut.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace upanel {
namespace {

// (x/c, cp) of one side's panels, in increasing x/c.
using SidePoints = std::vector<std::pair<double, double>>;

double Interpolate(const SidePoints& side, double t) {
  if (side.empty()) return 0.0;
  if (t <= side.front().first) return side.front().second;
  if (t >= side.back().first) return side.back().second;
  const auto hi = std::lower_bound(side.begin(), side.end(), std::make_pair(t, -HUGE_VAL));
  const auto lo = hi - 1;
  const double w = (t - lo->first) / (hi->first - lo->first);
  return (1.0 - w) * lo->second + w * hi->second;
}

// s(x) on one side: strips given as (|y|, x_LE, outer edge |y|) in increasing |y|.
double Semispan(std::vector<std::pair<double, std::pair<double, double>>> strips, double x) {
  if (strips.empty()) return 0.0;
  std::sort(strips.begin(), strips.end());
  for (size_t k = 0; k + 1 < strips.size(); ++k) {
    const double y0 = strips[k].first, x0 = strips[k].second.first;
    const double y1 = strips[k + 1].first, x1 = strips[k + 1].second.first;
    if (x0 <= x && x < x1) return y0 + (x - x0) / (x1 - x0) * (y1 - y0);
  }
  if (x < strips.front().second.first) return 0.0;  // ahead of the whole leading edge
  return strips.back().second.second;
}

}  // namespace

SpanwiseCut CutAcrossSpan(const Mesh& mesh, const std::vector<Panel>& panels,
                          const std::vector<double>& cp_upper, const std::vector<double>& cp_lower,
                          int component, double x_station) {
  const Component& comp = mesh.components.at(component);
  SpanwiseCut cut;
  cut.component = component;
  cut.x_station = x_station;
  std::vector<std::pair<double, std::pair<double, double>>> right, left;
  for (int s = 0; s < static_cast<int>(comp.strips.size()); ++s) {
    const Strip& st = comp.strips[s];
    const double y = st.span_station, outer = std::abs(y) + 0.5 * st.width;
    (y >= 0.0 ? right : left).push_back({std::abs(y), {st.leading_edge_body.x(), outer}});
    const Vec3 chord = st.trailing_edge_body - st.leading_edge_body;
    const double run = chord.x();
    if (st.panels.empty() || std::abs(run) < 1e-12 * std::max(1.0, chord.norm())) continue;
    const double t = (x_station - st.leading_edge_body.x()) / run;
    if (t < 0.0 || t > 1.0) continue;
    SidePoints upper, lower;
    const size_t half = comp.thin ? 0 : st.panels.size() / 2;
    for (size_t k = 0; k < st.panels.size(); ++k) {
      const int id = st.panels[k];
      const double xc = (panels[id].centroid - st.leading_edge_body).dot(chord) / chord.squaredNorm();
      if (comp.thin) {
        upper.push_back({xc, cp_upper[id]});
        lower.push_back({xc, cp_lower[id]});
      } else if (k >= half) {
        upper.push_back({xc, cp_upper[id]});
      } else {
        lower.push_back({xc, cp_lower[id]});
      }
    }
    std::sort(upper.begin(), upper.end());
    std::sort(lower.begin(), lower.end());
    SpanwisePoint p;
    p.strip = s;
    p.y = y;
    p.x_over_c = t;
    p.cp_upper = Interpolate(upper, t);
    p.cp_lower = Interpolate(lower, t);
    cut.points.push_back(p);
  }
  cut.semispan_right = Semispan(right, x_station);
  cut.semispan_left = Semispan(left, x_station);
  for (SpanwisePoint& p : cut.points) {
    const double s = p.y >= 0.0 ? cut.semispan_right : cut.semispan_left;
    p.eta = s > 0.0 ? p.y / s : 0.0;
  }
  std::sort(cut.points.begin(), cut.points.end(),
            [](const SpanwisePoint& a, const SpanwisePoint& b) { return a.y < b.y; });
  return cut;
}

}  // namespace upanel
