#include "solver/loads/trefftz_drag.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace upanel {

namespace {

struct TraceSegment {
  Vec2 a, b;          // ends in the Trefftz plane [m]
  Vec2 normal;        // unit, towards the upper side
  double mu = 0.0;    // potential jump, lower to upper [m^2/s]
  double length = 0.0;
};

double Cross(const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); }

// Velocity at x of a unit-strength counter-clockwise 2-D point vortex at p.
Vec2 VortexAt(const Vec2& p, const Vec2& x) {
  const Vec2 d = x - p;
  const double r2 = d.squaredNorm();
  if (r2 <= 0.0) return Vec2::Zero();
  return Vec2(-d.y(), d.x()) / (2.0 * kPi * r2);
}

}  // namespace

TrefftzLoads TrefftzPlaneLoads(const Mesh& mesh, const std::vector<Panel>& panels_body,
                               const std::vector<std::vector<double>>& edge_mu,
                               const Vec3& wind_body, const ReferenceValues& reference) {
  if (edge_mu.size() != mesh.shedding_lines.size())
    throw std::invalid_argument("TrefftzPlaneLoads: one strength list per shedding line");
  if (!(wind_body.norm() > 0.0)) return {};
  const Vec3 w = wind_body.normalized();
  // An orthonormal basis of the plane normal to the wind: the side and lift directions of the
  // wind axes (coefficients.h), or any pair when the wind is along y.
  Vec3 e_lift = w.cross(Vec3::UnitY());
  if (e_lift.norm() < 1e-9) e_lift = w.cross(Vec3::UnitZ());
  e_lift.normalize();
  const Vec3 e_side = e_lift.cross(w);
  auto project = [&](const Vec3& x) { return Vec2(x.dot(e_side), x.dot(e_lift)); };

  std::vector<TraceSegment> trace;
  double longest = 0.0;
  for (size_t l = 0; l < mesh.shedding_lines.size(); ++l) {
    const SheddingLine& line = mesh.shedding_lines[l];
    if (edge_mu[l].size() != line.upper_panels.size())
      throw std::invalid_argument("TrefftzPlaneLoads: strengths do not match line '" + line.name + "'");
    for (size_t k = 0; k + 1 < line.nodes.size(); ++k) {
      TraceSegment s;
      s.a = project(mesh.nodes_body[line.nodes[k]]);
      s.b = project(mesh.nodes_body[line.nodes[k + 1]]);
      s.length = (s.b - s.a).norm();
      s.mu = edge_mu[l][k];
      // The upper side: the upper panel's normal, less the lower panel's (a sheet has none).
      Vec3 up_body = panels_body[line.upper_panels[k]].normal;
      if (line.lower_panels[k] >= 0) up_body -= panels_body[line.lower_panels[k]].normal;
      const Vec2 up = project(up_body);
      const Vec2 d = s.b - s.a;
      s.normal = s.length > 0.0 ? Vec2(Vec2(-d.y(), d.x()) / s.length) : Vec2(Vec2::Zero());
      if (s.normal.dot(up) < 0.0) s.normal = -s.normal;
      longest = std::max(longest, s.length);
      trace.push_back(s);
    }
  }
  trace.erase(std::remove_if(trace.begin(), trace.end(),
                             [&](const TraceSegment& s) { return s.length <= 1e-12 * longest; }),
              trace.end());

  // Segment j's potential is mu_j / (2 pi) times the angle it subtends, signed so that the jump
  // towards its normal is +mu_j: a vortex +c at b and -c at a, c = mu_j sign(d x n).
  double sum = 0.0, lift = 0.0;
  for (const TraceSegment& target : trace) {
    // Kutta-Joukowski per unit length: rho V Gamma along the wind x (segment direction); its
    // component on the lift direction is rho V mu_j times the segment's side-direction extent,
    // signed by the upper-side normal.
    lift += target.mu * target.length * target.normal.y();
    const Vec2 mid = 0.5 * (target.a + target.b);
    Vec2 v = Vec2::Zero();
    for (const TraceSegment& s : trace) {
      const double c = Cross(s.b - s.a, s.normal) > 0.0 ? s.mu : -s.mu;
      v += c * (VortexAt(s.b, mid) - VortexAt(s.a, mid));
    }
    sum += target.mu * v.dot(target.normal) * target.length;
  }
  const double v2 = reference.speed * reference.speed;
  TrefftzLoads loads;
  loads.CDi = -sum / (v2 * reference.area);
  // L = rho |V_wind| sum mu_j L_j n_lift, over q S with |V_wind| the wind speed at the point.
  loads.CL = 2.0 * wind_body.norm() * lift / (v2 * reference.area);
  return loads;
}

}  // namespace upanel
