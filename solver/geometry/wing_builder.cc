#include "solver/geometry/wing_builder.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "solver/geometry/option_messages.h"

namespace upanel {

namespace {

// Largest trailing-edge gap (chord-normalised) the builder closes by thinning the section; a
// larger gap is a blunt trailing edge that needs a base panel, which this builder does not make.
constexpr double kMaxTrailingEdgeGap = 0.02;

using option_messages::Num;
using option_messages::Fail;

bool AirfoilIsValid(const Airfoil& a, const std::string& field, std::string* error) {
  const std::string label = field + " ('" + a.name + "')";
  if (a.points.size() < 5) {
    return Fail(error,
                label + " needs at least 5 contour points, got " + std::to_string(a.points.size()));
  }
  for (const Vec2& p : a.points) {
    if (!p.allFinite()) return Fail(error, label + " has a non-finite contour point");
  }
  const int le = a.LeadingEdgeIndex();
  if (le == 0 || le == static_cast<int>(a.points.size()) - 1) {
    return Fail(error, label +
                           ": the leading edge (minimum x) must lie between the first and the "
                           "last point (Selig order, upper TE -> LE -> lower TE)");
  }
  const double gap = (a.points.front() - a.points.back()).norm();
  if (gap > kMaxTrailingEdgeGap) {
    return Fail(error, label + " has a trailing-edge gap of " + Num(gap) +
                           " chord; the builder closes gaps up to " + Num(kMaxTrailingEdgeGap) +
                           " chord");
  }
  return true;
}

// Closes an open trailing edge of a contour resampled with n intervals per surface (2n + 1
// points, LE at index n) by moving each surface linearly in x towards the TE midpoint.
void CloseTrailingEdge(int n, std::vector<Vec2>* points) {
  std::vector<Vec2>& p = *points;
  const Vec2 upper_te = p.front(), lower_te = p.back();
  if (upper_te == lower_te) return;  // already closed (Naca4): keep the points bit for bit
  const Vec2 mid = 0.5 * (upper_te + lower_te);
  const double x_le = p[n].x();
  auto thin = [&](int i, const Vec2& te) {
    const double span = te.x() - x_le;
    const double w = span > 0.0 ? std::clamp((p[i].x() - x_le) / span, 0.0, 1.0) : 0.0;
    p[i] -= w * (te - mid);
  };
  for (int i = 0; i <= n; ++i) thin(i, upper_te);
  for (int i = n; i <= 2 * n; ++i) thin(i, lower_te);
  p.front() = p.back() = mid;
}

// One spanwise station before it is placed: interpolated section parameters and contour.
struct StationSpec {
  Vec3 leading_edge = Vec3::Zero();
  double chord = 0.0;
  double twist = 0.0;
  std::vector<Vec2> contour;  // 2n points, upper TE -> LE -> lower surface (the TE not repeated)
};

// One spanwise station in the body frame.
struct Station {
  std::vector<Vec3> nodes;  // 2n, in contour order
  Vec3 leading_edge = Vec3::Zero(), trailing_edge = Vec3::Zero(), quarter_chord = Vec3::Zero();
  double chord = 0.0;

  Station Mirrored() const {
    auto mirror = [](const Vec3& x) { return Vec3(x.x(), -x.y(), x.z()); };
    Station m = *this;
    for (Vec3& x : m.nodes) x = mirror(x);
    m.leading_edge = mirror(leading_edge);
    m.trailing_edge = mirror(trailing_edge);
    m.quarter_chord = mirror(quarter_chord);
    return m;
  }
};

Station Place(const StationSpec& s) {
  const double c = s.chord;
  const double ct = std::cos(s.twist), st = std::sin(s.twist);
  const Vec3 q = s.leading_edge + Vec3(0.25 * c, 0.0, 0.0);
  // Nose-up rotation about +y through the quarter chord: x' = x cos + z sin, z' = -x sin + z cos.
  // y is set, not rotated, so every node of the station lies exactly on its plane.
  auto place = [&](double x_over_c, double z_over_c) {
    const double dx = c * x_over_c - 0.25 * c, dz = c * z_over_c;
    return Vec3(q.x() + ct * dx + st * dz, s.leading_edge.y(), q.z() - st * dx + ct * dz);
  };
  Station out;
  out.nodes.reserve(s.contour.size());
  for (const Vec2& p : s.contour) out.nodes.push_back(place(p.x(), p.y()));
  out.leading_edge = place(0.0, 0.0);
  out.trailing_edge = place(1.0, 0.0);
  out.quarter_chord = q;
  out.chord = c;
  return out;
}

// Rotates a degenerate quadrilateral (one repeated consecutive node) so that the repeated pair
// sits in slots 2 and 3, the triangle form mesh.h names (i3 == i2); the cyclic order, and so the
// normal, is unchanged.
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

}  // namespace

bool WingOptions::IsValid(std::string* error) const {
  if (name.empty()) return Fail(error, "name must not be empty");
  if (sections.size() < 2) {
    return Fail(error, "sections: need at least 2, got " + std::to_string(sections.size()));
  }
  double max_chord = 0.0;
  for (size_t s = 0; s < sections.size(); ++s) {
    const WingSection& sec = sections[s];
    const std::string field = "sections[" + std::to_string(s) + "]";
    if (!sec.leading_edge_body.allFinite()) {
      return Fail(error, field + ".leading_edge_body must be finite");
    }
    if (!(sec.chord > 0.0) || !std::isfinite(sec.chord)) {
      return Fail(error, field + ".chord must be positive and finite, got " + Num(sec.chord));
    }
    if (!(std::abs(sec.twist) < 0.5 * kPi)) {
      return Fail(error, field + ".twist must be within (-pi/2, pi/2) rad, got " + Num(sec.twist));
    }
    if (!AirfoilIsValid(sec.airfoil, field + ".airfoil", error)) return false;
    max_chord = std::max(max_chord, sec.chord);
  }
  if (chordwise_intervals < 2) {
    return Fail(error, "chordwise_intervals must be at least 2, got " +
                           std::to_string(chordwise_intervals));
  }
  const size_t segments = sections.size() - 1;
  if (spanwise_intervals.size() != 1 && spanwise_intervals.size() != segments) {
    return Fail(error, "spanwise_intervals: need one value per segment (" +
                           std::to_string(segments) + ") or a single value, got " +
                           std::to_string(spanwise_intervals.size()));
  }
  for (size_t s = 0; s < spanwise_intervals.size(); ++s) {
    if (spanwise_intervals[s] < 1) {
      return Fail(error, "spanwise_intervals[" + std::to_string(s) + "] must be at least 1, got " +
                             std::to_string(spanwise_intervals[s]));
    }
  }
  const double y0 = sections[0].leading_edge_body.y();
  if (mirror && std::abs(y0) > 1e-9 * max_chord) {
    return Fail(error,
                "sections[0].leading_edge_body.y must be 0 when mirror is set (the root "
                "lies on the symmetry plane), got " +
                    Num(y0));
  }
  const bool increasing = sections[1].leading_edge_body.y() > y0;
  if (mirror && !increasing) {
    return Fail(error,
                "sections[1].leading_edge_body.y must be greater than the root's when "
                "mirror is set (sections run outboard from y = 0)");
  }
  for (size_t s = 1; s < sections.size(); ++s) {
    const double y = sections[s].leading_edge_body.y();
    const double prev = sections[s - 1].leading_edge_body.y();
    if (increasing ? !(y > prev) : !(y < prev)) {
      return Fail(error, "sections[" + std::to_string(s) + "].leading_edge_body.y (" + Num(y) +
                             ") must be strictly " + (increasing ? "greater" : "less") +
                             " than sections[" + std::to_string(s - 1) + "]'s (" + Num(prev) +
                             "): sections lie in planes y = const, so y must be strictly "
                             "monotonic");
    }
  }
  return true;
}

bool WingPlanform::IsValid(std::string* error) const {
  if (name.empty()) return Fail(error, "name must not be empty");
  if (!(span > 0.0) || !std::isfinite(span)) {
    return Fail(error, "span must be positive and finite, got " + Num(span));
  }
  if (!(root_chord > 0.0) || !std::isfinite(root_chord)) {
    return Fail(error, "root_chord must be positive and finite, got " + Num(root_chord));
  }
  if (!(taper_ratio > 0.0) || !std::isfinite(taper_ratio)) {
    return Fail(error,
                "taper_ratio must be positive and finite (a pointed tip has no panels), "
                "got " +
                    Num(taper_ratio));
  }
  if (!(std::abs(le_sweep) < 0.5 * kPi)) {
    return Fail(error, "le_sweep must be within (-pi/2, pi/2) rad, got " + Num(le_sweep));
  }
  if (!(std::abs(dihedral) < 0.5 * kPi)) {
    return Fail(error, "dihedral must be within (-pi/2, pi/2) rad, got " + Num(dihedral));
  }
  if (!(std::abs(tip_twist) < 0.5 * kPi)) {
    return Fail(error, "tip_twist must be within (-pi/2, pi/2) rad, got " + Num(tip_twist));
  }
  if (!root_leading_edge_body.allFinite()) {
    return Fail(error, "root_leading_edge_body must be finite");
  }
  if (mirror && root_leading_edge_body.y() != 0.0) {
    return Fail(error, "root_leading_edge_body.y must be 0 when mirror is set, got " +
                           Num(root_leading_edge_body.y()));
  }
  return AirfoilIsValid(airfoil, "airfoil", error);
}

WingOptions WingPlanform::ToWingOptions() const {
  const double semi_span = mirror ? 0.5 * span : span;
  WingOptions o;
  o.name = name;
  o.mirror = mirror;
  WingSection root;
  root.leading_edge_body = root_leading_edge_body;
  root.chord = root_chord;
  root.twist = 0.0;
  root.airfoil = airfoil;
  WingSection tip = root;
  tip.leading_edge_body = root_leading_edge_body + Vec3(semi_span * std::tan(le_sweep), semi_span,
                                                        semi_span * std::tan(dihedral));
  tip.chord = root_chord * taper_ratio;
  tip.twist = tip_twist;
  o.sections = {root, tip};
  return o;
}

WingBuilder::WingBuilder(WingOptions options) : options_(std::move(options)) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument("WingOptions: " + error);
}

Mesh WingBuilder::Build() const {
  const WingOptions& o = options_;
  const int n = o.chordwise_intervals;
  const int ring = 2 * n;  // nodes per station: the TE once, then both surfaces

  // Every section resampled to the same contour parametrisation, so contours blend by index.
  std::vector<std::vector<Vec2>> contours;
  for (const WingSection& sec : o.sections) {
    std::vector<Vec2> c = sec.airfoil.Resampled(n, o.chordwise_spacing).points;
    CloseTrailingEdge(n, &c);
    c.pop_back();  // the lower TE is the upper TE
    contours.push_back(std::move(c));
  }

  // Stations of the half (or whole, without mirror) wing in section order.
  std::vector<Station> half;
  for (size_t s = 0; s + 1 < o.sections.size(); ++s) {
    const int intervals =
        o.spanwise_intervals.size() == 1 ? o.spanwise_intervals[0] : o.spanwise_intervals[s];
    const std::vector<double> t = SpacingParameters(intervals, o.spanwise_spacing);
    const WingSection& a = o.sections[s];
    const WingSection& b = o.sections[s + 1];
    for (int m = (s == 0 ? 0 : 1); m <= intervals; ++m) {
      const double w = t[m];
      StationSpec spec;
      spec.leading_edge = (1.0 - w) * a.leading_edge_body + w * b.leading_edge_body;
      spec.chord = (1.0 - w) * a.chord + w * b.chord;
      spec.twist = (1.0 - w) * a.twist + w * b.twist;
      spec.contour.resize(ring);
      for (int i = 0; i < ring; ++i) {
        spec.contour[i] = (1.0 - w) * contours[s][i] + w * contours[s + 1][i];
      }
      if (o.mirror && s == 0 && m == 0) spec.leading_edge.y() = 0.0;  // exactly on the plane
      half.push_back(Place(spec));
    }
  }

  // All stations in increasing y: the orientation below (normals out, TE line with an upward wake
  // normal) is written for that order.
  std::vector<Station> stations;
  if (o.mirror) {
    for (int k = static_cast<int>(half.size()) - 1; k >= 1; --k) {
      stations.push_back(half[k].Mirrored());
    }
    stations.insert(stations.end(), half.begin(), half.end());
  } else {
    stations = half;
    if (stations.back().leading_edge.y() < stations.front().leading_edge.y()) {
      std::reverse(stations.begin(), stations.end());
    }
  }
  const int n_stations = static_cast<int>(stations.size());
  const int n_strips = n_stations - 1;

  Mesh mesh;
  mesh.nodes_body.reserve(static_cast<size_t>(n_stations) * ring);
  for (const Station& st : stations) {
    mesh.nodes_body.insert(mesh.nodes_body.end(), st.nodes.begin(), st.nodes.end());
  }
  auto id = [ring](int k, int i) { return k * ring + (i % ring); };

  Component comp;
  comp.name = o.name;
  comp.first_panel = 0;
  comp.lifting = true;

  // Surface panels. Contour interval i runs from point i to i + 1 (upper TE -> LE -> lower TE);
  // the order (k,i), (k+1,i), (k+1,i+1), (k,i+1) is counter-clockwise seen from outside when y
  // increases with k. Stored lower TE first so each strip is contiguous in chordwise order.
  for (int k = 0; k < n_strips; ++k) {
    Strip strip;
    for (int i = ring - 1; i >= 0; --i) {
      strip.panels.push_back(mesh.PanelCount());
      mesh.panels.push_back({id(k, i), id(k + 1, i), id(k + 1, i + 1), id(k, i + 1)});
    }
    const Station& a = stations[k];
    const Station& b = stations[k + 1];
    strip.span_station = 0.5 * (a.leading_edge.y() + b.leading_edge.y());
    strip.chord = 0.5 * (a.chord + b.chord);
    const Vec3 dq = b.quarter_chord - a.quarter_chord;
    strip.width = std::hypot(dq.y(), dq.z());
    strip.leading_edge_body = 0.5 * (a.leading_edge + b.leading_edge);
    strip.trailing_edge_body = 0.5 * (a.trailing_edge + b.trailing_edge);
    comp.strips.push_back(std::move(strip));
  }

  // Tip caps: upper point i joined to lower point 2n - i. At the low-y tip the order
  // (i, i+1, 2n-i-1, 2n-i) faces -y; the high-y tip takes the reverse. i = 0 and i = n - 1 are
  // the TE and LE triangles.
  for (int tip = 0; tip < 2; ++tip) {
    const int k = tip == 0 ? 0 : n_stations - 1;
    for (int i = 0; i < n; ++i) {
      std::array<int, 4> q = {id(k, i), id(k, i + 1), id(k, ring - i - 1), id(k, ring - i)};
      if (tip == 1) q = {q[3], q[2], q[1], q[0]};
      mesh.panels.push_back(TriangleLast(q));
    }
  }
  comp.panel_count = mesh.PanelCount();
  mesh.components.push_back(std::move(comp));

  // Trailing edge: the TE node of every station; the upper TE panel of strip k is its last
  // (contour interval 0), the lower TE panel its first (interval 2n - 1).
  SheddingLine te;
  te.name = o.name + ".te";
  for (int k = 0; k < n_stations; ++k) te.nodes.push_back(id(k, 0));
  for (int k = 0; k < n_strips; ++k) {
    const std::vector<int>& panels = mesh.components[0].strips[k].panels;
    te.upper_panels.push_back(panels.back());
    te.lower_panels.push_back(panels.front());
  }
  mesh.shedding_lines.push_back(std::move(te));
  return mesh;
}

}  // namespace upanel
