#include "solver/simulation/circulation_check.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace upanel {

namespace {

// The trapezoid rule on an ellipse centre + a cos(t) u + b sin(t) w, t in [0, 2 pi): nodes and
// their dl vectors. Right-handed about u x w.
void Ellipse(const Vec3& centre, const Vec3& u, const Vec3& w, double a, double b, int n,
             std::vector<Vec3>* x, std::vector<Vec3>* dl) {
  x->resize(n);
  dl->resize(n);
  const double dt = 2.0 * kPi / n;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    (*x)[i] = centre + a * std::cos(t) * u + b * std::sin(t) * w;
    (*dl)[i] = (-a * std::sin(t) * u + b * std::cos(t) * w) * dt;
  }
}

// Perimeter of an ellipse (Ramanujan), for the number of points.
double Perimeter(double a, double b) {
  return kPi * (3.0 * (a + b) - std::sqrt((3.0 * a + b) * (a + 3.0 * b)));
}

// Circulation around body-frame loop points, with the field of the latest solution.
double LoopCirculation(const Simulation& sim, const std::vector<Vec3>& x_body,
                       const std::vector<Vec3>& dl_body) {
  const MotionState& s = sim.motion_state();
  std::vector<Vec3> x_inertial(x_body.size());
  for (size_t i = 0; i < x_body.size(); ++i) x_inertial[i] = s.ToInertial(x_body[i]);
  const std::vector<Vec3> v_inertial = sim.InducedVelocity(x_inertial);
  double sum = 0.0;
  for (size_t i = 0; i < x_body.size(); ++i)
    sum += v_inertial[i].dot(s.body_to_inertial * dl_body[i]);
  return sum;
}

// A plane loop as a region: centre, in-plane unit axes e1, e2 (e1 x e2 = the loop's normal) and
// semi-axes.
struct LoopRegion {
  Vec3 centre, e1, e2;
  double a = 0.0, b = 0.0;
  bool Inside(const Vec3& q) const {
    const double s = (q - centre).dot(e1) / a, t = (q - centre).dot(e2) / b;
    return s * s + t * t < 1.0;
  }
};

// Linking number of each wake panel's ring (corner order) with the loop: the signed count of ring
// sides that pass through the loop's flat interior. A ring carrying -mu along its corner order and
// linked +1 adds -mu to the loop's circulation. Calls `linked(sheet, row, edge, number)` for
// every linked panel.
template <typename F>
void ForEachLinkedPanel(const Wake& wake, const Mat3& to_body, const Vec3& origin,
                        const LoopRegion& loop, F linked) {
  const Vec3 n = loop.e1.cross(loop.e2);
  const auto& sheets = wake.sheets();
  for (int l = 0; l < static_cast<int>(sheets.size()); ++l) {
    const WakeSheet& s = sheets[l];
    for (int r = 0; r < s.PanelRows(); ++r) {
      for (int k = 0; k < s.Edges(); ++k) {
        const Vec3 c[4] = {s.node_rows[r][k], s.node_rows[r + 1][k], s.node_rows[r + 1][k + 1],
                           s.node_rows[r][k + 1]};
        int number = 0;
        for (int i = 0; i < 4; ++i) {
          const Vec3 p0 = to_body * (c[i] - origin), p1 = to_body * (c[(i + 1) % 4] - origin);
          const double d0 = (p0 - loop.centre).dot(n), d1 = (p1 - loop.centre).dot(n);
          if ((d0 < 0.0) == (d1 < 0.0)) continue;
          const Vec3 q = p0 + d0 / (d0 - d1) * (p1 - p0);
          if (loop.Inside(q)) number += d1 > d0 ? 1 : -1;
        }
        if (number != 0) linked(l, r, k, number);
      }
    }
  }
}

const Strip* StripOf(const Mesh& mesh, int panel) {
  for (const Component& c : mesh.components)
    for (const Strip& st : c.strips)
      if (std::find(st.panels.begin(), st.panels.end(), panel) != st.panels.end()) return &st;
  return nullptr;
}

void CheckOptions(const CirculationCheckOptions& o) {
  if (!(o.clearance_chords >= 0.0) || o.points < 16) {
    throw std::invalid_argument(
        "circulation check: clearance_chords must be >= 0 and points >= 16");
  }
}

}  // namespace

double CirculationCheck::MaxError() const {
  return std::max({kutta_error, kelvin_error, closed_error});
}

CirculationCheck CheckCirculation(const Simulation& sim, const CirculationCheckOptions& options) {
  CheckOptions(options);
  CirculationCheck out;
  const Mesh& mesh = sim.mesh();
  const MotionState& state = sim.motion_state();
  const Mat3 to_body = state.body_to_inertial.transpose();
  const Eigen::VectorXd& mu = sim.mu();
  const Vec3 x_axis = Vec3::UnitX();
  const std::vector<std::vector<double>> bound = sim.KuttaDoublets(mu);
  for (int l = 0; l < static_cast<int>(mesh.shedding_lines.size()); ++l) {
    const SheddingLine& line = mesh.shedding_lines[l];
    const WakeSheet& sheet = sim.field_wake().sheets()[l];
    for (int k = 0; k + 1 < static_cast<int>(line.nodes.size()); ++k) {
      EdgeCirculation e;
      e.line = l;
      e.edge = k;
      e.bound = bound[l][k];
      const Strip* strip = StripOf(mesh, line.upper_panels[k]);
      const Vec3 a = mesh.nodes_body[line.nodes[k]], b = mesh.nodes_body[line.nodes[k + 1]];
      const Vec3 along = (b - a).normalized();
      const Vec3 normal_part = along - along.dot(x_axis) * x_axis;
      if (strip == nullptr || normal_part.norm() < 1e-6 || sheet.PanelRows() == 0) {
        out.edges.push_back(e);
        continue;
      }
      // The loops' plane: through the edge midpoint, normal to the edge direction's part normal to
      // x; u1 = x, u2 = n x x, so that loops right-handed about n run u1 -> u2.
      const Vec3 n = normal_part.normalized();
      const Vec3 u2 = n.cross(x_axis);
      const Vec3 edge_mid = 0.5 * (a + b);
      auto in_plane = [&](const Vec3& x) { return x - (x - edge_mid).dot(n) * n; };
      auto body = [&](const Vec3& x_inertial) { return to_body * (x_inertial - state.origin_inertial); };
      const Vec3 le = in_plane(strip->leading_edge_body);
      const double chord = strip->chord;
      const Vec3 centre = 0.5 * (le + edge_mid);
      // The first wake panel of this column whose middle lies the clearance behind the edge.
      const int rows = sheet.PanelRows();
      Vec3 crossing = Vec3::Zero();
      for (int r = 0; r < rows; ++r) {
        const Vec3 mid = in_plane(body(0.25 * (sheet.node_rows[r][k] + sheet.node_rows[r][k + 1] +
                                               sheet.node_rows[r + 1][k] +
                                               sheet.node_rows[r + 1][k + 1])));
        if ((mid - edge_mid).norm() >= options.clearance_chords * chord) {
          e.crossing_row = r;
          crossing = mid;
          break;
        }
      }
      if (e.crossing_row < 0) {
        out.edges.push_back(e);
        continue;
      }
      // Shed (spanwise) circulation of node row q >= 1: mu(q) - mu(q - 1), along +k.
      for (int q = 1; q <= rows; ++q) {
        const double g = (q < rows ? sheet.mu[q][k] : 0.0) - sheet.mu[q - 1][k];
        (q <= e.crossing_row ? e.shed_enclosed : e.shed_behind) += g;
      }
      const double radius = (crossing - centre).norm();
      // Start the circle at the crossing, so that a node sits exactly on it.
      const Vec3 c1 = (crossing - centre) / radius;
      const LoopRegion section{centre, c1, n.cross(c1), radius, radius};
      // The closed loop: an ellipse about the box holding the section and the wake column.
      double lo1 = std::min(le.dot(x_axis), edge_mid.dot(x_axis)), hi1 = std::max(le.dot(x_axis), edge_mid.dot(x_axis));
      double lo2 = std::min(le.dot(u2), edge_mid.dot(u2)), hi2 = std::max(le.dot(u2), edge_mid.dot(u2));
      for (const auto& row : sheet.node_rows) {
        for (int j : {k, k + 1}) {
          const Vec3 p = in_plane(body(row[j]));
          lo1 = std::min(lo1, p.dot(x_axis));
          hi1 = std::max(hi1, p.dot(x_axis));
          lo2 = std::min(lo2, p.dot(u2));
          hi2 = std::max(hi2, p.dot(u2));
        }
      }
      const double margin = std::max(options.clearance_chords, 0.25) * chord;
      const double semi1 = 0.5 * std::sqrt(2.0) * (hi1 - lo1) + margin;
      const double semi2 = 0.5 * std::sqrt(2.0) * (hi2 - lo2) + margin;
      const Vec3 box_centre = edge_mid + (0.5 * (lo1 + hi1) - edge_mid.dot(x_axis)) * x_axis +
                              (0.5 * (lo2 + hi2) - edge_mid.dot(u2)) * u2;
      // Spacing a sixteenth of the margin: the trapezoid error falls as exp(-2 pi margin / h).
      const int closed_points = std::clamp(static_cast<int>(16.0 * Perimeter(semi1, semi2) / margin),
                                           options.points, 16 * options.points);
      const LoopRegion closed{box_centre, x_axis, u2, semi1, semi2};
      // The loops mean what is said above only if the wake threads them so: the section loop
      // linked with the crossing panel's ring alone, the closed loop with none (a rotor's wake,
      // coming round, or a folded sheet can thread them elsewhere). Otherwise the edge is skipped.
      int linked = 0;
      bool crossing_linked = false;
      ForEachLinkedPanel(sim.field_wake(), to_body, state.origin_inertial, section,
                         [&](int sl, int r, int j, int number) {
                           ++linked;
                           crossing_linked = sl == l && r == e.crossing_row && j == k && number == -1;
                         });
      ForEachLinkedPanel(sim.field_wake(), to_body, state.origin_inertial, closed,
                         [&](int, int, int, int) { ++linked; });
      if (linked != 1 || !crossing_linked) {
        e.crossing_row = -1;
        out.edges.push_back(e);
        continue;
      }
      std::vector<Vec3> x, dl;
      Ellipse(section.centre, section.e1, section.e2, radius, radius, options.points, &x, &dl);
      e.field = LoopCirculation(sim, x, dl);
      Ellipse(box_centre, x_axis, u2, semi1, semi2, closed_points, &x, &dl);
      e.closed = LoopCirculation(sim, x, dl);
      out.edges.push_back(e);
    }
  }
  for (const EdgeCirculation& e : out.edges) {
    if (e.crossing_row < 0) continue;
    ++out.checked;
    out.scale = std::max(out.scale, std::abs(e.bound));
  }
  if (out.scale > 0.0) {
    for (const EdgeCirculation& e : out.edges) {
      if (e.crossing_row < 0) continue;
      out.kutta_error =
          std::max(out.kutta_error, std::abs(e.field - (e.bound + e.shed_enclosed)) / out.scale);
      out.kelvin_error = std::max(out.kelvin_error, std::abs(e.field + e.shed_behind) / out.scale);
      out.closed_error = std::max(out.closed_error, std::abs(e.closed) / out.scale);
    }
  }
  return out;
}

double CirculationCheck2D::MaxError() const {
  return std::max({kutta_error, kelvin_error, closed_error});
}

CirculationCheck2D CheckCirculation2D(const two_d::Simulation2D& sim,
                                      const CirculationCheckOptions& options) {
  CheckOptions(options);
  CirculationCheck2D out;
  const two_d::Body2D& body = sim.body();
  const Eigen::VectorXd& mu = sim.mu();
  out.bound = mu[0] - mu[mu.size() - 1];
  const Vec2 te = body.trailing_edge();
  Vec2 le = te;
  for (const Vec2& x : body.nodes())
    if (x.x() < le.x()) le = x;
  const double chord = (te - le).norm();
  const Vec2 centre = 0.5 * (le + te);
  // Body-frame wake, newest first; position 0 is the trailing edge.
  std::vector<Vec2> p = {te};
  std::vector<double> g = {0.0};
  for (int k = static_cast<int>(sim.WakeVortices().size()) - 1; k >= 0; --k) {
    p.push_back(sim.State().InertialToBody(sim.WakeVortices()[k]));
    g.push_back(sim.WakeCirculations()[k]);
  }
  const int nv = static_cast<int>(p.size()) - 1;
  if (nv == 0 || out.bound == 0.0) return out;
  // Loops right-handed about +y: x = c + R (cos t e1 + sin t e2), e2 = e1 turned clockwise on the
  // (x right, z up) page.
  auto circulation = [&](const Vec2& c, const Vec2& e1, double a, double b, int n) {
    const Vec2 e2(e1.y(), -e1.x());
    const double dt = 2.0 * kPi / n;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      const double t = i * dt;
      const Vec2 x = c + a * std::cos(t) * e1 + b * std::sin(t) * e2;
      const Vec2 dl = (-a * std::sin(t) * e1 + b * std::cos(t) * e2) * dt;
      sum += sim.PerturbationVelocity(x).dot(dl);
    }
    return sum;
  };
  // The section loop: through the middle between the first two wake points the clearance behind
  // the trailing edge; it must hold exactly the points before that middle.
  for (int j = 0; j < nv; ++j) {
    const Vec2 mid = 0.5 * (p[j] + p[j + 1]);
    if ((mid - te).norm() < options.clearance_chords * chord) continue;
    const double radius = (mid - centre).norm();
    bool clean = true;
    for (int q = 1; q <= nv; ++q) clean &= ((p[q] - centre).norm() < radius) == (q <= j);
    if (!clean) break;
    out.crossing = j;
    for (int q = 1; q <= nv; ++q) (q <= j ? out.wake_enclosed : out.wake_outside) += g[q];
    out.field = circulation(centre, (mid - centre) / radius, radius, radius, options.points);
    break;
  }
  if (out.crossing < 0) return out;
  // The closed loop: a circle about the box of the airfoil and the wake.
  Vec2 lo = le.cwiseMin(te), hi = le.cwiseMax(te);
  for (const Vec2& x : p) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double margin = std::max(options.clearance_chords, 0.25) * chord;
  const double radius = 0.5 * (hi - lo).norm() + margin;
  const int n = std::clamp(static_cast<int>(16.0 * 2.0 * kPi * radius / margin), options.points,
                           16 * options.points);
  out.closed = circulation(0.5 * (lo + hi), Vec2(1.0, 0.0), radius, radius, n);
  const double scale = std::abs(out.bound);
  out.kutta_error = std::abs(out.field - (out.bound + out.wake_enclosed)) / scale;
  out.kelvin_error = std::abs(out.field + out.wake_outside) / scale;
  out.closed_error = std::abs(out.closed) / scale;
  return out;
}

}  // namespace upanel
