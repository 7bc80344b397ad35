#include "solver/geometry/junction_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "solver/geometry/option_messages.h"

namespace upanel {

namespace {

using option_messages::Num;

Vec3 MirrorY(const Vec3& x) { return Vec3(x.x(), -x.y(), x.z()); }

// The exposed starboard half of a wing: stations[m][i], m = 0 the root on the fuselage, i the
// contour point (WingBuilder's order, 2n per station).
struct ExposedHalf {
  std::vector<std::vector<Vec3>> stations;
  double level_error = 0.0;
};

ExposedHalf Expose(const WingOptions& w, const Mesh& whole, const Fuselage& f) {
  const int ring = 2 * w.chordwise_intervals;
  const int n_stations = whole.NodeCount() / ring;
  const int k0 = (n_stations - 1) / 2;  // the root station on y = 0
  const int tip = n_stations - 1;
  auto node = [&](int k, int i) { return whole.nodes_body[k * ring + i]; };
  // Spanwise parameter of the original stations (every node of a station has the same y).
  std::vector<double> eta;
  const double y0 = node(k0, 0).y(), y1 = node(tip, 0).y();
  for (int k = k0; k <= tip; ++k) eta.push_back((node(k, 0).y() - y0) / (y1 - y0));
  const int m_count = tip - k0 + 1;

  ExposedHalf out;
  out.stations.assign(m_count, std::vector<Vec3>(ring));
  for (int i = 0; i < ring; ++i) {
    const Vec3 root = node(k0, i);
    if (!(f.Level(root) < 0.0)) {
      throw std::invalid_argument(
          "wing " + w.name + ": root contour point " + std::to_string(i) + " at (" +
          Num(root.x()) + ", " + Num(root.y()) + ", " + Num(root.z()) + ") outside fuselage " +
          f.options().name +
          " (the wing's root section, on y = 0, must lie inside the body for the wing to meet "
          "its side)");
    }
    int k = 0;
    while (k + 1 < m_count && f.Level(node(k0 + k + 1, i)) < 0.0) ++k;
    if (k + 1 == m_count) {
      throw std::invalid_argument("wing " + w.name + ": contour point " + std::to_string(i) +
                                  " inside fuselage " + f.options().name +
                                  " out to the tip (the wing must reach out of the body)");
    }
    const Vec3 a = node(k0 + k, i), b = node(k0 + k + 1, i);
    double lo = 0.0, hi = 1.0;
    for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
      const double mid = 0.5 * (lo + hi);
      (f.Level((1.0 - mid) * a + mid * b) < 0.0 ? lo : hi) = mid;
    }
    const double t = 0.5 * (lo + hi);
    const Vec3 on_body = (1.0 - t) * a + t * b;
    out.level_error = std::max(out.level_error, std::abs(f.Level(on_body)));
    const double eta_root = eta[k] + t * (eta[k + 1] - eta[k]);
    out.stations[0][i] = on_body;
    out.stations[m_count - 1][i] = node(tip, i);
    for (int m = 1; m + 1 < m_count; ++m) {
      const double e = eta_root + (1.0 - eta_root) * eta[m];
      int s = 0;
      while (s + 2 < m_count && eta[s + 1] < e) ++s;
      const double u = (e - eta[s]) / (eta[s + 1] - eta[s]);
      out.stations[m][i] = (1.0 - u) * node(k0 + s, i) + u * node(k0 + s + 1, i);
    }
  }
  return out;
}

Strip StripBetween(const std::vector<Vec3>& a, const std::vector<Vec3>& b, int n) {
  auto quarter = [n](const std::vector<Vec3>& s) { return s[n] + 0.25 * (s[0] - s[n]); };
  Strip strip;
  strip.span_station = 0.5 * (a[n].y() + b[n].y());
  strip.chord = 0.5 * ((a[0] - a[n]).norm() + (b[0] - b[n]).norm());
  const Vec3 dq = quarter(b) - quarter(a);
  strip.width = std::hypot(dq.y(), dq.z());
  strip.leading_edge_body = 0.5 * (a[n] + b[n]);
  strip.trailing_edge_body = 0.5 * (a[0] + b[0]);
  return strip;
}

}  // namespace

JunctionBuilder::JunctionBuilder(FuselageOptions fuselage, std::vector<WingOptions> wings)
    : fuselage_(std::move(fuselage)), wings_(std::move(wings)) {
  for (const WingOptions& w : wings_) {
    const std::string who = "wing " + w.name + " on fuselage " + fuselage_.options().name;
    if (!w.mirror) {
      throw std::invalid_argument(who + ": a wing on a fuselage must be mirrored (both halves)");
    }
    if (w.thin) {
      throw std::invalid_argument(who +
                                  ": a thin wing cannot join a fuselage (its sheet has no root "
                                  "contour); give it a thick section");
    }
    if (w.shed_leading_edge) {
      throw std::invalid_argument(
          who + ": leading-edge shedding is not offered on a wing joined to a fuselage");
    }
    std::string error;
    if (!w.IsValid(&error)) throw std::invalid_argument(who + ": " + error);
  }
}

Mesh JunctionBuilder::Build(JunctionLayout* layout) const {
  std::vector<ExposedHalf> halves;
  std::vector<FuselageCutout> cutouts;
  for (const WingOptions& w : wings_) {
    const Mesh whole = WingBuilder(w).Build();
    halves.push_back(Expose(w, whole, fuselage_));
    cutouts.push_back({halves.back().stations.front(), "wing " + w.name});
  }
  JunctionLayout out;
  Mesh mesh;
  try {
    mesh = fuselage_.Build(cutouts, &out.fuselage);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("fuselage " + fuselage_.options().name + ": " + e.what());
  }
  mesh.components.front().assembly = 0;

  for (size_t w = 0; w < wings_.size(); ++w) {
    const WingOptions& o = wings_[w];
    const ExposedHalf& h = halves[w];
    out.root_level_error.push_back(h.level_error);
    const int n = o.chordwise_intervals, ring = 2 * n;
    const int m_count = static_cast<int>(h.stations.size());
    // Node indices of the port and starboard stations, m = 0 the fuselage's root nodes.
    std::vector<std::vector<int>> star(m_count), port(m_count);
    star[0] = out.fuselage.cutout_starboard_nodes[w];
    port[0] = out.fuselage.cutout_port_nodes[w];
    for (int m = 1; m < m_count; ++m) {
      for (int i = 0; i < ring; ++i) {
        mesh.nodes_body.push_back(h.stations[m][i]);
        star[m].push_back(mesh.NodeCount() - 1);
        mesh.nodes_body.push_back(MirrorY(h.stations[m][i]));
        port[m].push_back(mesh.NodeCount() - 1);
      }
    }
    std::vector<std::vector<Vec3>> port_stations(m_count);
    for (int m = 0; m < m_count; ++m) {
      for (const Vec3& x : h.stations[m]) port_stations[m].push_back(MirrorY(x));
    }

    Component comp;
    comp.name = o.name;
    comp.first_panel = mesh.PanelCount();
    comp.lifting = true;
    comp.assembly = 0;
    // Strips in increasing y as WingBuilder's: (A, i), (B, i), (B, i+1), (A, i+1) with B the
    // station of larger y, stored lower TE first.
    auto add_strip = [&](const std::vector<int>& a, const std::vector<int>& b,
                         const std::vector<Vec3>& xa, const std::vector<Vec3>& xb) {
      Strip strip = StripBetween(xa, xb, n);
      for (int i = ring - 1; i >= 0; --i) {
        strip.panels.push_back(mesh.PanelCount());
        mesh.panels.push_back({a[i], b[i], b[(i + 1) % ring], a[(i + 1) % ring]});
      }
      comp.strips.push_back(std::move(strip));
    };
    for (int m = m_count - 1; m >= 1; --m) {
      add_strip(port[m], port[m - 1], port_stations[m], port_stations[m - 1]);
    }
    for (int m = 0; m + 1 < m_count; ++m) {
      add_strip(star[m], star[m + 1], h.stations[m], h.stations[m + 1]);
    }
    // Tip caps as WingBuilder's: the port (low-y) tip faces -y, the starboard tip the reverse.
    for (int side = 0; side < 2; ++side) {
      const std::vector<int>& t = side == 0 ? port[m_count - 1] : star[m_count - 1];
      for (int i = 0; i < n; ++i) {
        std::array<int, 4> q = {t[i], t[i + 1], t[ring - i - 1], t[(ring - i) % ring]};
        if (side == 1) q = {q[3], q[2], q[1], q[0]};
        mesh.panels.push_back(TriangleLast(q));
      }
    }
    comp.panel_count = mesh.PanelCount() - comp.first_panel;

    // Trailing edges, nodes in increasing y; strip k's last panel is its upper TE panel.
    const int half_strips = m_count - 1;
    for (int side = 0; side < 2; ++side) {
      SheddingLine te;
      te.name = o.name + (side == 0 ? ".te_left" : ".te_right");
      // The root's end: its wake edge runs aft along the fuselage.
      if (side == 0) {
        te.end_path = out.fuselage.cutout_port_wake_paths[w];
      } else {
        te.start_path = out.fuselage.cutout_starboard_wake_paths[w];
      }
      for (int k = 0; k <= half_strips; ++k) {
        te.nodes.push_back(side == 0 ? port[m_count - 1 - k][0] : star[k][0]);
      }
      for (int k = 0; k < half_strips; ++k) {
        const Strip& s = comp.strips[side * half_strips + k];
        te.upper_panels.push_back(s.panels.back());
        te.lower_panels.push_back(s.panels.front());
      }
      mesh.shedding_lines.push_back(std::move(te));
    }
    mesh.components.push_back(std::move(comp));
  }
  if (layout != nullptr) *layout = std::move(out);
  return mesh;
}

}  // namespace upanel
