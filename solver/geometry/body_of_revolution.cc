#include "solver/geometry/body_of_revolution.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "solver/geometry/option_messages.h"

namespace upanel {

namespace {

using option_messages::Num;
using option_messages::Fail;

// r at x by linear interpolation of the profile polyline (x inside its range).
double RadiusAt(const std::vector<Vec2>& profile, double x) {
  auto it = std::upper_bound(profile.begin(), profile.end(), x,
                             [](double v, const Vec2& p) { return v < p.x(); });
  if (it == profile.begin()) return profile.front().y();
  if (it == profile.end()) return profile.back().y();
  const Vec2& b = *it;
  const Vec2& a = *(it - 1);
  const double w = (x - a.x()) / (b.x() - a.x());
  return (1.0 - w) * a.y() + w * b.y();
}

}  // namespace

bool BodyOfRevolutionOptions::IsValid(std::string* error) const {
  if (name.empty()) return Fail(error, "name must not be empty");
  if (profile.size() < 3) {
    return Fail(error,
                "profile: need at least 3 points (x, r), got " + std::to_string(profile.size()));
  }
  for (size_t k = 0; k < profile.size(); ++k) {
    const std::string field = "profile[" + std::to_string(k) + "]";
    if (!profile[k].allFinite()) return Fail(error, field + " must be finite");
    if (k > 0 && !(profile[k].x() > profile[k - 1].x())) {
      return Fail(error, field + ".x (" + Num(profile[k].x()) +
                             ") must be strictly greater than the previous point's (" +
                             Num(profile[k - 1].x()) + ")");
    }
    const bool end = k == 0 || k + 1 == profile.size();
    if (end && profile[k].y() != 0.0) {
      return Fail(error, field + ".r must be 0 (the body is closed at both ends), got " +
                             Num(profile[k].y()));
    }
    if (!end && !(profile[k].y() > 0.0)) {
      return Fail(error,
                  field + ".r must be positive between the ends, got " + Num(profile[k].y()));
    }
  }
  if (axial_intervals < 2) {
    return Fail(error,
                "axial_intervals must be at least 2, got " + std::to_string(axial_intervals));
  }
  const int min_circ = half ? 2 : 3;
  if (circumferential_intervals < min_circ) {
    return Fail(error, "circumferential_intervals must be at least " + std::to_string(min_circ) +
                           (half ? " for a half body" : "") + ", got " +
                           std::to_string(circumferential_intervals));
  }
  if (!origin_body.allFinite()) return Fail(error, "origin_body must be finite");
  if (half && origin_body.y() != 0.0) {
    return Fail(error, "origin_body.y must be 0 for a half body (it is open on y = 0), got " +
                           Num(origin_body.y()));
  }
  return true;
}

BodyOfRevolution::BodyOfRevolution(BodyOfRevolutionOptions options) : options_(std::move(options)) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument("BodyOfRevolutionOptions: " + error);
}

Mesh BodyOfRevolution::Build() const {
  const BodyOfRevolutionOptions& o = options_;
  const int n_ax = o.axial_intervals;
  const int n_circ = o.circumferential_intervals;
  // Nodes per ring: the full circle is periodic; the half circle has both ends on y = 0.
  const int per_ring = o.half ? n_circ + 1 : n_circ;

  // Unit directions (sin theta, -cos theta) in (y, z). The full body computes theta <= pi and
  // mirrors the rest so that port and starboard nodes are exact mirror images; the points on
  // y = 0 (theta = 0 and pi) are set exactly.
  std::vector<Vec2> dir(per_ring);
  const double dtheta = (o.half ? kPi : 2.0 * kPi) / n_circ;
  for (int j = 0; j < per_ring; ++j) {
    const bool mirrored = !o.half && 2 * j > n_circ;
    const int jj = mirrored ? n_circ - j : j;
    Vec2 d;
    if (jj == 0) {
      d = Vec2(0.0, -1.0);
    } else if ((o.half && jj == n_circ) || (!o.half && 2 * jj == n_circ)) {
      d = Vec2(0.0, 1.0);
    } else {
      d = Vec2(std::sin(jj * dtheta), -std::cos(jj * dtheta));
    }
    if (mirrored) d.x() = -d.x();
    dir[j] = d;
  }

  const double x0 = o.profile.front().x(), x1 = o.profile.back().x();
  const std::vector<double> s = SpacingParameters(n_ax, o.axial_spacing);
  Mesh mesh;
  const Vec3& origin = o.origin_body;
  mesh.nodes_body.push_back(origin + Vec3(x0, 0.0, 0.0));  // nose pole
  for (int i = 1; i < n_ax; ++i) {
    const double x = x0 + (x1 - x0) * s[i];
    const double r = RadiusAt(o.profile, x);
    for (int j = 0; j < per_ring; ++j) {
      mesh.nodes_body.push_back(origin + Vec3(x, r * dir[j].x(), r * dir[j].y()));
    }
  }
  mesh.nodes_body.push_back(origin + Vec3(x1, 0.0, 0.0));  // tail pole
  const int nose = 0, tail = mesh.NodeCount() - 1;
  auto id = [&](int i, int j) {
    if (i == 0) return nose;
    if (i == n_ax) return tail;
    return 1 + (i - 1) * per_ring + (o.half ? j : j % n_circ);
  };

  // (i,j), (i,j+1), (i+1,j+1), (i+1,j) is counter-clockwise seen from outside: i runs aft,
  // theta runs from starboard towards the top. At the poles it collapses to a triangle, rotated
  // so that the repeated node is last.
  for (int i = 0; i < n_ax; ++i) {
    for (int j = 0; j < n_circ; ++j) {
      if (i == 0) {
        mesh.panels.push_back({id(1, j + 1), id(1, j), nose, nose});
      } else {
        mesh.panels.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1), id(i + 1, j)});
      }
    }
  }

  Component comp;
  comp.name = o.name;
  comp.first_panel = 0;
  comp.panel_count = mesh.PanelCount();
  comp.lifting = false;
  mesh.components.push_back(std::move(comp));
  return mesh;
}

BodyOfRevolutionOptions BodyOfRevolution::EllipsoidOptions(double a, double b, int n_axial,
                                                           int n_circ) {
  BodyOfRevolutionOptions o;
  o.name = a == b ? "sphere" : "ellipsoid";
  o.axial_intervals = n_axial;
  o.axial_spacing = Spacing::kCosine;
  o.circumferential_intervals = n_circ;
  for (int i = 0; i <= n_axial; ++i) {
    const double phi = kPi * i / n_axial;
    o.profile.emplace_back(-a * std::cos(phi), b * std::sin(phi));
  }
  // Exact ends: r = 0 and x = -a, a (sin(pi) and cos(pi/2) are not exact in floating point).
  if (!o.profile.empty()) {
    o.profile.front() = Vec2(-a, 0.0);
    o.profile.back() = Vec2(a, 0.0);
  }
  return o;
}

Mesh BodyOfRevolution::Ellipsoid(double a, double b, int n_axial, int n_circ,
                                 const Vec3& center_body) {
  BodyOfRevolutionOptions o = EllipsoidOptions(a, b, n_axial, n_circ);
  o.origin_body = center_body;
  return BodyOfRevolution(std::move(o)).Build();
}

Mesh BodyOfRevolution::Sphere(double radius, int n_axial, int n_circ, const Vec3& center_body) {
  return Ellipsoid(radius, radius, n_axial, n_circ, center_body);
}

}  // namespace upanel
