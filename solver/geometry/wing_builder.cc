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
// Smallest section area (chord-normalised) a closed wing accepts: far below any real section
// (NACA 0001 encloses 7e-4) and far above the round-off of a flat line's shoelace sum.
constexpr double kMinSectionArea = 1e-10;

using option_messages::Num;
using option_messages::Fail;

// Shoelace area of a contour, closed from its last point back to its first [chord^2].
double EnclosedArea(const std::vector<Vec2>& c) {
  double a = 0.0;
  for (size_t i = 0; i < c.size(); ++i) {
    const Vec2& p = c[i];
    const Vec2& q = c[(i + 1) % c.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * std::abs(a);
}

}  // namespace

// A thin wing uses only the mean line, so the trailing-edge gap and the thickness, which only
// the closed surface needs, are not checked for it.
bool WingAirfoilIsValid(const Airfoil& a, const std::string& field, bool thin, std::string* error) {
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
  if (thin) return true;
  const double gap = (a.points.front() - a.points.back()).norm();
  if (gap > kMaxTrailingEdgeGap) {
    return Fail(error, label + " has a trailing-edge gap of " + Num(gap) +
                           " chord; the builder closes gaps up to " + Num(kMaxTrailingEdgeGap) +
                           " chord");
  }
  // A zero-thickness contour (Airfoil::FlatPlate) would loft a closed surface of zero volume,
  // whose upper and lower panels coincide: a singular body, not a wing.
  if (!(EnclosedArea(a.points) > kMinSectionArea)) {
    return Fail(error, label +
                           " encloses no area (a zero-thickness section); only a thin wing "
                           "(thin = true) can be built on it");
  }
  return true;
}

namespace {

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
  // A thick wing's 2n contour points, upper TE -> LE -> lower surface (the TE not repeated), or
  // a thin wing's n + 1 mean-line points, LE -> TE.
  std::vector<Vec2> contour;
};

// One spanwise station in the body frame.
struct Station {
  std::vector<Vec3> nodes;  // one per contour point, in contour order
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

// The stations of the whole wing in increasing y, each section profile (contour or mean line)
// blended linearly between its two sections and placed.
std::vector<Station> PlaceStations(const WingOptions& o,
                                   const std::vector<std::vector<Vec2>>& profiles) {
  const size_t points = profiles.front().size();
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
      // At w = 0 and w = 1 these are the section's own values exactly, so a pointed tip's
      // chord is exactly 0.
      spec.chord = (1.0 - w) * a.chord + w * b.chord;
      spec.twist = (1.0 - w) * a.twist + w * b.twist;
      spec.contour.resize(points);
      for (size_t i = 0; i < points; ++i) {
        spec.contour[i] = (1.0 - w) * profiles[s][i] + w * profiles[s + 1][i];
      }
      if (o.mirror && s == 0 && m == 0) spec.leading_edge.y() = 0.0;  // exactly on the plane
      half.push_back(Place(spec));
    }
  }

  // All stations in increasing y: the orientation of the panels (normals out, or up on a sheet)
  // and of the TE line (an upward wake normal) is written for that order.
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
  return stations;
}

// The strip between two neighbouring stations, its panels left to the caller.
Strip StripBetween(const Station& a, const Station& b) {
  Strip strip;
  strip.span_station = 0.5 * (a.leading_edge.y() + b.leading_edge.y());
  strip.chord = 0.5 * (a.chord + b.chord);
  const Vec3 dq = b.quarter_chord - a.quarter_chord;
  strip.width = std::hypot(dq.y(), dq.z());
  strip.leading_edge_body = 0.5 * (a.leading_edge + b.leading_edge);
  strip.trailing_edge_body = 0.5 * (a.trailing_edge + b.trailing_edge);
  return strip;
}

// Each station's nodes appended to the mesh: its first node's index, and whether it is pointed. A
// station of zero chord (a pointed tip) is a single node, its LE (Place puts every point of a
// zero chord there, bit for bit), so its strip's panels are triangles.
void AddStationNodes(const std::vector<Station>& stations, Mesh* mesh, std::vector<int>* first_node,
                     std::vector<bool>* pointed) {
  first_node->clear();
  pointed->clear();
  for (const Station& st : stations) {
    first_node->push_back(mesh->NodeCount());
    pointed->push_back(st.chord == 0.0);
    if (pointed->back()) {
      mesh->nodes_body.push_back(st.leading_edge);
    } else {
      mesh->nodes_body.insert(mesh->nodes_body.end(), st.nodes.begin(), st.nodes.end());
    }
  }
}

// The closed wing: a ring of 2n contour points per station, surface panels and tip caps.
Mesh ClosedMesh(const WingOptions& o, const std::vector<Station>& stations) {
  const int n = o.chordwise_intervals;
  const int ring = 2 * n;  // nodes per station: the TE once, then both surfaces
  const int n_stations = static_cast<int>(stations.size());
  const int n_strips = n_stations - 1;

  Mesh mesh;
  mesh.nodes_body.reserve(static_cast<size_t>(n_stations) * ring);
  // A pointed tip (a delta's) has no tip cap.
  std::vector<int> first_node;
  std::vector<bool> pointed;
  AddStationNodes(stations, &mesh, &first_node, &pointed);
  auto id = [&](int k, int i) { return first_node[k] + (pointed[k] ? 0 : i % ring); };

  Component comp;
  comp.name = o.name;
  comp.first_panel = 0;
  comp.lifting = true;

  // Surface panels. Contour interval i runs from point i to i + 1 (upper TE -> LE -> lower TE);
  // the order (k,i), (k+1,i), (k+1,i+1), (k,i+1) is counter-clockwise seen from outside when y
  // increases with k. Stored lower TE first so each strip is contiguous in chordwise order.
  for (int k = 0; k < n_strips; ++k) {
    Strip strip = StripBetween(stations[k], stations[k + 1]);
    for (int i = ring - 1; i >= 0; --i) {
      strip.panels.push_back(mesh.PanelCount());
      mesh.panels.push_back(TriangleLast({id(k, i), id(k + 1, i), id(k + 1, i + 1), id(k, i + 1)}));
    }
    comp.strips.push_back(std::move(strip));
  }

  // Tip caps: upper point i joined to lower point 2n - i. At the low-y tip the order
  // (i, i+1, 2n-i-1, 2n-i) faces -y; the high-y tip takes the reverse. i = 0 and i = n - 1 are
  // the TE and LE triangles.
  for (int tip = 0; tip < 2; ++tip) {
    const int k = tip == 0 ? 0 : n_stations - 1;
    if (pointed[k]) continue;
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

  // Leading edge: contour point n of every station, in decreasing y, the direction the upper LE
  // panel (contour interval n - 1, strip slot n) traverses it; the lower LE panel is interval n
  // (slot n - 1). Only a sharp leading edge (a bevelled plate) makes physical sense here.
  // Mirrored, it sheds as two lines from each tip to the first LE node off the symmetry plane,
  // as a thin wing's does (SheetMesh says why): shed through the root, the sheets of a delta
  // meet at its apex, and there a node was flung off within 42 steps (AR 1 bevelled plate at 20
  // deg).
  if (o.shed_leading_edge) {
    auto add_line = [&](const std::string& name, int first_strip, int last_strip) {
      if (first_strip < last_strip) return;  // strips first_strip down to last_strip
      SheddingLine le;
      le.name = name;
      le.separation = true;
      le.nodes.push_back(id(first_strip + 1, n));
      for (int k = first_strip; k >= last_strip; --k) {
        const std::vector<int>& panels = mesh.components[0].strips[k].panels;
        le.nodes.push_back(id(k, n));
        le.upper_panels.push_back(panels[n]);
        le.lower_panels.push_back(panels[n - 1]);
      }
      mesh.shedding_lines.push_back(std::move(le));
    };
    const int root = o.mirror ? (n_stations - 1) / 2 : -1;  // the station on y = 0
    if (root < 0) {
      add_line(o.name + ".le", n_strips - 1, 0);
    } else {
      add_line(o.name + ".le_right", n_strips - 1, root + 1);
      add_line(o.name + ".le_left", root - 2, 0);
    }
  }
  return mesh;
}

// The thin wing: the n + 1 mean-line points of each station, one sheet of panels LE -> TE. A
// station of zero chord (a pointed tip) is a single node, and its strip's panels are triangles.
Mesh SheetMesh(const WingOptions& o, const std::vector<Station>& stations) {
  const int n = o.chordwise_intervals;
  const int n_stations = static_cast<int>(stations.size());
  const int n_strips = n_stations - 1;

  Mesh mesh;
  std::vector<int> first_node;
  std::vector<bool> pointed;
  AddStationNodes(stations, &mesh, &first_node, &pointed);
  auto id = [&](int k, int i) { return first_node[k] + (pointed[k] ? 0 : i); };

  Component comp;
  comp.name = o.name;
  comp.first_panel = 0;
  comp.lifting = true;
  comp.thin = true;

  // Interval i of the mean line runs from point i to i + 1 (LE -> TE, along +x untwisted); the
  // order (k,i), (k,i+1), (k+1,i+1), (k+1,i) has n = (p3 - p1) x (p4 - p2) along +z when y
  // increases with k, and traverses the TE edge as (k,n) -> (k+1,n), the direction the
  // shedding-line convention asks of a sheet. Next to a pointed station two corners are one
  // node: TriangleLast moves the pair into slots 2 and 3.
  for (int k = 0; k < n_strips; ++k) {
    Strip strip = StripBetween(stations[k], stations[k + 1]);
    for (int i = 0; i < n; ++i) {
      strip.panels.push_back(mesh.PanelCount());
      mesh.panels.push_back(TriangleLast({id(k, i), id(k, i + 1), id(k + 1, i + 1), id(k + 1, i)}));
    }
    comp.strips.push_back(std::move(strip));
  }
  comp.panel_count = mesh.PanelCount();
  mesh.components.push_back(std::move(comp));

  // Trailing edge: the last mean-line point of every station; the sheet has no lower side.
  SheddingLine te;
  te.name = o.name + ".te";
  for (int k = 0; k < n_stations; ++k) te.nodes.push_back(id(k, n));
  for (int k = 0; k < n_strips; ++k) {
    te.upper_panels.push_back(mesh.components[0].strips[k].panels.back());
    te.lower_panels.push_back(-1);
  }
  mesh.shedding_lines.push_back(std::move(te));

  // Leading edge: the first mean-line point of every station, in decreasing y, the direction the
  // LE panel (k,0), (k,1), (k+1,1), (k+1,0) traverses its LE edge (k+1,0) -> (k,0); at a pointed
  // tip that node is the TE line's end too, so the two sheets share the tip corner.
  if (o.shed_leading_edge) {
    // Mirrored, the leading edge sheds as two lines, starboard and port, each from its tip to
    // the first LE node off the symmetry plane: the LE panels at the root keep a free edge.
    // Shed from the root itself, the two sheets and the wing would join into one surface with
    // no free edge left when the tips are pointed (a delta), and nothing would hold its doublet
    // level: on the AR 1 delta at 20 deg it rose by 0.5 V c_root per unit time without bound
    // (dmu/dt then spoils every Cp; CL 0.55 against 0.73 measured), while with the root edges
    // free it settles (CL 0.786) -- the flow goes round the apex between the two vortices.
    const int root = o.mirror ? (n_stations - 1) / 2 : -1;  // the station on y = 0
    auto add_line = [&](const std::string& name, int first_strip, int last_strip) {
      if (first_strip < last_strip) return;  // strips first_strip down to last_strip
      SheddingLine le;
      le.name = name;
      le.separation = true;
      le.nodes.push_back(id(first_strip + 1, 0));
      for (int k = first_strip; k >= last_strip; --k) {
        le.nodes.push_back(id(k, 0));
        le.upper_panels.push_back(mesh.components[0].strips[k].panels.front());
        le.lower_panels.push_back(-1);
      }
      mesh.shedding_lines.push_back(std::move(le));
    };
    if (root < 0) {
      add_line(o.name + ".le", n_strips - 1, 0);
    } else {
      add_line(o.name + ".le_right", n_strips - 1, root + 1);
      add_line(o.name + ".le_left", root - 2, 0);
    }
  }
  return mesh;
}

}  // namespace

bool WingOptions::IsValid(std::string* error) const {
  if (name.empty()) return Fail(error, "name must not be empty");
  if (sections.size() < 2) {
    return Fail(error, "sections: need at least 2, got " + std::to_string(sections.size()));
  }
  double max_chord = 0.0;
  const size_t last = sections.size() - 1;
  for (size_t s = 0; s < sections.size(); ++s) {
    const WingSection& sec = sections[s];
    const std::string field = "sections[" + std::to_string(s) + "]";
    if (!sec.leading_edge_body.allFinite()) {
      return Fail(error, field + ".leading_edge_body must be finite");
    }
    {
      if (!(sec.chord >= 0.0) || !std::isfinite(sec.chord)) {
        return Fail(error, field + ".chord must be >= 0 and finite, got " + Num(sec.chord));
      }
      // A chord of 0 elsewhere than at a tip would pinch the wing to a point across the span
      // (and on a mirrored root, join the two halves at one node).
      const bool tip = s == last || (s == 0 && !mirror);
      if (sec.chord == 0.0 && !tip) {
        return Fail(error, field + ".chord is 0, but a wing may come to a point only at a tip "
                                   "(the first or the last section; the last when mirror is set)");
      }
      if (s > 0 && sec.chord == 0.0 && sections[s - 1].chord == 0.0) {
        return Fail(error, field + ".chord and sections[" + std::to_string(s - 1) +
                               "].chord are both 0: the segment between them has no area");
      }
    }
    if (!(std::abs(sec.twist) < 0.5 * kPi)) {
      return Fail(error, field + ".twist must be within (-pi/2, pi/2) rad, got " + Num(sec.twist));
    }
    if (!WingAirfoilIsValid(sec.airfoil, field + ".airfoil", thin, error)) return false;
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
  if (!(taper_ratio >= 0.0) || !std::isfinite(taper_ratio)) {
    return Fail(error, "taper_ratio must be >= 0 and finite (0: a pointed tip), got " +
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
  return WingAirfoilIsValid(airfoil, "airfoil", thin, error);
}

WingOptions WingPlanform::ToWingOptions() const {
  const double semi_span = mirror ? 0.5 * span : span;
  WingOptions o;
  o.name = name;
  o.mirror = mirror;
  o.thin = thin;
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
  // Every section sampled with the same parametrisation, so that the stations blend profiles by
  // index: the closed contour of a thick wing, the mean line of a thin one.
  std::vector<std::vector<Vec2>> profiles;
  for (const WingSection& sec : o.sections) {
    if (o.thin) {
      profiles.push_back(sec.airfoil.MeanLine(n, o.chordwise_spacing));
    } else {
      std::vector<Vec2> c = sec.airfoil.Resampled(n, o.chordwise_spacing).points;
      CloseTrailingEdge(n, &c);
      c.pop_back();  // the lower TE is the upper TE
      profiles.push_back(std::move(c));
    }
  }
  const std::vector<Station> stations = PlaceStations(o, profiles);
  Mesh mesh = o.thin ? SheetMesh(o, stations) : ClosedMesh(o, stations);
  if (o.incidence != 0.0) {
    const WingSection& root = o.sections.front();
    const Vec3 pivot = root.leading_edge_body + Vec3(0.25 * root.chord, 0.0, 0.0);
    mesh.Transform(Eigen::AngleAxisd(o.incidence, Vec3::UnitY()).toRotationMatrix(), pivot,
                   Vec3::Zero());
  }
  return mesh;
}

}  // namespace upanel
