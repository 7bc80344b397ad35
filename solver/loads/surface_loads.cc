#include "solver/loads/surface_loads.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/loads/unsteady_bernoulli.h"

namespace upanel {

namespace {
// -Cp n A, or the jump's dCp n A (towards the upper side) on a sheet, per unit dynamic pressure.
Vec3 Force(const Panel& p, bool sheet, double cp) { return (sheet ? cp : -cp) * p.area * p.normal; }
}  // namespace

SurfaceLoads::SurfaceLoads(const Mesh& mesh, const MeshTopology& topology,
                           const std::vector<Panel>& panels, const SheetLattice& lattice)
    : mesh_(mesh), panels_(panels), gradient_(mesh, topology, panels),
      sheet_(mesh.SheetPanels()), lattice_(lattice) {}

Vec3 SurfaceLoads::PanelForce(int i, const std::vector<double>& cp) const {
  return Force(panels_[i], sheet_[i], cp[i]);
}

void SurfaceLoads::Compute(const std::vector<Vec3>& onset_at_centroids, const Eigen::VectorXd& mu,
                           const std::vector<Eigen::VectorXd>& hist, double dt, double v_ref,
                           const std::vector<double>& vn,
                           const std::vector<Vec3>& sheet_velocity, std::vector<Vec3>* velocity,
                           std::vector<double>* cp, std::vector<double>* dmu_dt,
                           const std::vector<Vec3>& external) const {
  const int n = static_cast<int>(panels_.size());
  velocity->resize(n);
  cp->resize(n);
  if (dmu_dt) dmu_dt->resize(n);
  for (int i = 0; i < n; ++i) {
    const Panel& p = panels_[i];
    const Vec3& onset = onset_at_centroids[i];
    const double v_normal = vn.empty() ? 0.0 : vn[i];
    const Vec3 grad = gradient_.At(i, mu);
    Vec3 outside = sheet_[i] ? sheet_velocity.at(i) : onset;
    if (!external.empty()) outside += external[i];
    const Vec3 v = outside - outside.dot(p.normal) * p.normal + (sheet_[i] ? Vec3::Zero() : grad) +
                   v_normal * p.normal;
    double dmu = 0.0;
    if (dt > 0.0) {
      // Newest first; mu before the first step is zero (the body starts from rest). On a sheet,
      // the doublet moved back to the centroid.
      auto at_centroid = [&](const Eigen::VectorXd& m) {
        return sheet_[i] ? m(i) - lattice_.doublet_offset_body(i).dot(gradient_.At(i, m)) : m(i);
      };
      double samples[4] = {sheet_[i] ? mu(i) - lattice_.doublet_offset_body(i).dot(grad) : mu(i),
                           0.0, 0.0, 0.0};
      const int earlier = static_cast<int>(std::min<size_t>(hist.size(), 3));
      for (int k = 0; k < earlier; ++k) samples[k + 1] = at_centroid(hist[hist.size() - 1 - k]);
      dmu = BackwardDerivative(samples, std::max(earlier, 1), 3, dt);
    }
    if (!external.empty() && !sheet_[i]) dmu -= onset.dot(external[i]);
    (*velocity)[i] = v;
    (*cp)[i] = sheet_[i] ? 2.0 * (v.dot(grad) + dmu) / (v_ref * v_ref)
                         : UnsteadyBernoulliCp(onset.squaredNorm(), v.squaredNorm(), dmu, v_ref);
    if (dmu_dt) (*dmu_dt)[i] = dmu;
  }
}

void SurfaceLoads::SheetSides(const std::vector<Vec3>& onset, const Eigen::VectorXd& mu,
                              const std::vector<Vec3>& velocity, const std::vector<double>& cp,
                              const std::vector<double>& dmu_dt,
                              const std::vector<double>& dphi_mean_dt, double v_ref,
                              std::vector<double>* cp_upper, std::vector<double>* cp_lower) const {
  *cp_upper = cp;
  *cp_lower = cp;
  for (size_t i = 0; i < panels_.size(); ++i) {
    if (!sheet_[i]) continue;
    const Vec3 half_jump = 0.5 * gradient_.At(static_cast<int>(i), mu);
    const double kinematic = onset[i].squaredNorm();
    const double dphi = dphi_mean_dt.at(i), half_dmu = dmu_dt.empty() ? 0.0 : 0.5 * dmu_dt[i];
    (*cp_upper)[i] = UnsteadyBernoulliCp(kinematic, (velocity[i] + half_jump).squaredNorm(),
                                         dphi + half_dmu, v_ref);
    (*cp_lower)[i] = UnsteadyBernoulliCp(kinematic, (velocity[i] - half_jump).squaredNorm(),
                                         dphi - half_dmu, v_ref);
  }
}

Coefficients SurfaceLoads::Integrate(const MotionState& state, const std::vector<double>& cp,
                                     const ReferenceValues& ref, int first, int count,
                                     const std::vector<Panel>* panels_in_body) const {
  if (count < 0) count = static_cast<int>(panels_.size()) - first;
  const std::vector<Panel>& placed = panels_in_body ? *panels_in_body : panels_;
  Vec3 f = Vec3::Zero(), m = Vec3::Zero();
  for (int i = first; i < first + count; ++i) {
    const Panel& p = placed[i];
    const Vec3 df = Force(p, sheet_[i], cp[i]);
    f += df;
    m += (p.centroid - ref.point_body).cross(df);
  }
  Coefficients c;
  c.force_body = f / ref.area;
  c.moment_body = m / ref.area;
  c.Cl = -m.x() / (ref.area * ref.span);
  c.Cm = m.y() / (ref.area * ref.chord);
  c.Cn = -m.z() / (ref.area * ref.span);
  Vec3 w = state.OnsetVelocity(ref.point_body);
  if (w.norm() < 1e-9 * std::max(ref.speed, 1e-300)) w = Vec3::UnitX();
  w.normalize();
  c.alpha = std::atan2(w.z(), w.x());
  c.beta = std::asin(std::clamp(w.y(), -1.0, 1.0));
  const Vec3 lift_dir = w.cross(Vec3::UnitY()).normalized();
  const Vec3 side_dir = lift_dir.cross(w);
  c.CD = c.force_body.dot(w);
  c.CL = c.force_body.dot(lift_dir);
  c.CY = c.force_body.dot(side_dir);
  return c;
}

std::vector<SectionLoad> SurfaceLoads::Sections(const std::vector<MotionState>& component_states,
                                                const std::vector<double>& cp,
                                                const ReferenceValues& ref) const {
  std::vector<SectionLoad> out;
  for (int ci = 0; ci < static_cast<int>(mesh_.components.size()); ++ci) {
    const MotionState& state = component_states[ci];
    const auto& strips = mesh_.components[ci].strips;
    const int ns = static_cast<int>(strips.size());
    for (int s = 0; s < ns; ++s) {
      const Strip& st = strips[s];
      if (st.panels.empty() || st.chord <= 0.0 || st.width <= 0.0) continue;
      Vec3 e_span = Vec3::UnitY();
      if (ns >= 2) {
        const int a = std::max(s - 1, 0), b = std::min(s + 1, ns - 1);
        e_span = (strips[b].leading_edge_body - strips[a].leading_edge_body).normalized();
      }
      const Vec3 chord_dir = (st.trailing_edge_body - st.leading_edge_body).normalized();
      const Vec3 quarter = st.leading_edge_body + 0.25 * st.chord * chord_dir;
      Vec3 u = state.OnsetVelocity(quarter);
      u -= u.dot(e_span) * e_span;
      if (u.norm() < 1e-12) u = chord_dir * 1e-12;
      const Vec3 u_dir = u.normalized();
      Vec3 n_up = Vec3::Zero();
      const size_t half = mesh_.components[ci].thin ? 0 : st.panels.size() / 2;
      for (size_t k = half; k < st.panels.size(); ++k) n_up += panels_[st.panels[k]].normal;
      Vec3 lift_dir = u_dir.cross(e_span).normalized();
      if (lift_dir.dot(n_up) < 0.0) {
        e_span = -e_span;
        lift_dir = -lift_dir;
      }
      Vec3 f = Vec3::Zero(), m = Vec3::Zero();
      for (int id : st.panels) {
        const Vec3 df = PanelForce(id, cp);
        f += df;
        m += (panels_[id].centroid - quarter).cross(df);
      }
      const double q_ratio = (ref.speed * ref.speed) / u.squaredNorm();
      const double per_span = 1.0 / (st.width * st.chord);
      SectionLoad sl;
      sl.component = ci;
      sl.strip = s;
      sl.span_station = st.span_station;
      sl.chord = st.chord;
      sl.local_speed = u.norm();
      sl.cl_ref = f.dot(lift_dir) * per_span;
      sl.cl = sl.cl_ref * q_ratio;
      sl.cd = f.dot(u_dir) * per_span * q_ratio;
      sl.cm = m.dot(e_span) * per_span / st.chord * q_ratio;
      out.push_back(sl);
    }
  }
  return out;
}

ChordwiseCut StripChordwise(const Mesh& mesh, const std::vector<Panel>& panels,
                            const std::vector<double>& cp, int component, int strip) {
  const Component& comp = mesh.components.at(component);
  const Strip& st = comp.strips.at(strip);
  ChordwiseCut cut;
  cut.component = component;
  cut.span_station = st.span_station;
  const Vec3 chord = st.trailing_edge_body - st.leading_edge_body;
  const size_t half = st.panels.size() / 2;  // a thick strip runs lower TE -> LE -> upper TE
  for (size_t k = 0; k < st.panels.size(); ++k) {
    const int id = st.panels[k];
    ChordwisePoint pt;
    pt.x_over_c = (panels[id].centroid - st.leading_edge_body).dot(chord) / chord.squaredNorm();
    pt.sheet = comp.thin;
    pt.upper = pt.sheet || k >= half;
    pt.cp = cp[id];
    cut.points.push_back(pt);
  }
  return cut;
}

std::vector<ChordwiseCut> SurfaceLoads::Chordwise(const std::vector<double>& cp,
                                                  const std::vector<double>& stations) const {
  std::vector<ChordwiseCut> out;
  for (double station : stations) {
    int best_c = -1, best_s = -1;
    double best = std::numeric_limits<double>::max();
    for (int ci = 0; ci < static_cast<int>(mesh_.components.size()); ++ci) {
      const auto& strips = mesh_.components[ci].strips;
      for (int s = 0; s < static_cast<int>(strips.size()); ++s) {
        const double d = std::abs(strips[s].span_station - station);
        if (d < best) {
          best = d;
          best_c = ci;
          best_s = s;
        }
      }
    }
    if (best_c < 0) continue;
    out.push_back(StripChordwise(mesh_, panels_, cp, best_c, best_s));
  }
  return out;
}

}  // namespace upanel
