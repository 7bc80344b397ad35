#include "solver/simulation/cyclic_symmetry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

namespace upanel {
namespace {

// The lowest node index a component's panels use, and how many distinct nodes they use.
void NodeRange(const Mesh& mesh, const Component& c, int* first, int* count) {
  int lo = std::numeric_limits<int>::max(), hi = -1;
  for (int p = c.first_panel; p < c.first_panel + c.panel_count; ++p) {
    for (int id : mesh.panels[p]) {
      lo = std::min(lo, id);
      hi = std::max(hi, id);
    }
  }
  *first = lo;
  *count = hi - lo + 1;
}

}  // namespace

std::optional<CyclicSymmetry> CyclicSymmetry::Find(const Mesh& mesh) {
  const int b = static_cast<int>(mesh.components.size());
  if (b < 2) return std::nullopt;
  const ComponentFrame& frame = mesh.components[0].frame;
  if (!frame.Moves()) return std::nullopt;
  for (const Component& c : mesh.components) {
    if (!c.frame.SameMotion(frame) || c.panel_count != mesh.components[0].panel_count ||
        c.thin != mesh.components[0].thin)
      return std::nullopt;
  }
  CyclicSymmetry s;
  s.hub_ = frame.hub_body;
  s.axis_ = frame.axis_body.normalized();
  s.panels_per_blade_ = mesh.components[0].panel_count;
  int first0 = 0, count0 = 0;
  NodeRange(mesh, mesh.components[0], &first0, &count0);
  // Blade 0's node farthest from the axis fixes each blade's turn.
  const auto radial = [&](const Vec3& x) {
    const Vec3 r = x - s.hub_;
    return Vec3(r - r.dot(s.axis_) * s.axis_);
  };
  int far = first0;
  double radius = 0.0;
  for (int i = first0; i < first0 + count0; ++i) {
    const double r = radial(mesh.nodes_body[i]).norm();
    if (r > radius) {
      radius = r;
      far = i;
    }
  }
  if (!(radius > 0.0)) return std::nullopt;
  const double tolerance = 1e-9 * radius, sector = 2.0 * kPi / b;
  std::vector<bool> used(b, false);
  std::vector<int> node_offset(b, 0);
  for (int k = 0; k < b; ++k) {
    const Component& c = mesh.components[k];
    int first = 0, count = 0;
    NodeRange(mesh, c, &first, &count);
    if (count != count0) return std::nullopt;
    node_offset[k] = first - first0;
    s.first_panel_.push_back(c.first_panel);
    const Vec3 a = radial(mesh.nodes_body[far]), e = radial(mesh.nodes_body[far + node_offset[k]]);
    const double angle = std::atan2(a.cross(e).dot(s.axis_), a.dot(e));
    int m = static_cast<int>(std::lround(angle / sector));
    m = ((m % b) + b) % b;
    if (used[m]) return std::nullopt;
    used[m] = true;
    const Mat3 turn = Eigen::AngleAxisd(m * sector, s.axis_).toRotationMatrix();
    for (int i = first0; i < first0 + count0; ++i) {
      const Vec3 expected = s.hub_ + turn * (mesh.nodes_body[i] - s.hub_);
      if ((expected - mesh.nodes_body[i + node_offset[k]]).norm() > tolerance) return std::nullopt;
    }
    for (int p = 0; p < s.panels_per_blade_; ++p) {
      const auto& q0 = mesh.panels[mesh.components[0].first_panel + p];
      const auto& qk = mesh.panels[c.first_panel + p];
      for (int j = 0; j < 4; ++j)
        if (qk[j] != q0[j] + node_offset[k]) return std::nullopt;
    }
    s.turns_.push_back(turn);
  }
  // Each blade's lines, in mesh order, by the component of their first upper panel.
  s.lines_.assign(b, {});
  for (int l = 0; l < static_cast<int>(mesh.shedding_lines.size()); ++l) {
    const int panel = mesh.shedding_lines[l].upper_panels.at(0);
    for (int k = 0; k < b; ++k) {
      const Component& c = mesh.components[k];
      if (panel >= c.first_panel && panel < c.first_panel + c.panel_count) s.lines_[k].push_back(l);
    }
  }
  for (int k = 1; k < b; ++k) {
    if (s.lines_[k].size() != s.lines_[0].size()) return std::nullopt;
    for (size_t j = 0; j < s.lines_[0].size(); ++j) {
      const SheddingLine& l0 = mesh.shedding_lines[s.lines_[0][j]];
      const SheddingLine& lk = mesh.shedding_lines[s.lines_[k][j]];
      if (lk.nodes.size() != l0.nodes.size()) return std::nullopt;
      for (size_t i = 0; i < l0.nodes.size(); ++i)
        if (lk.nodes[i] != l0.nodes[i] + node_offset[k]) return std::nullopt;
    }
  }
  return s;
}

bool CyclicSymmetry::MotionIsAxial(const MotionOptions& m, const Vec3& axis_body) {
  if (m.speed != 0.0 || m.heave_amplitude != 0.0 || m.pitch_amplitude != 0.0 ||
      m.rotation_rates != Vec3::Zero() || m.coning_rate != 0.0 || !m.table.time.empty())
    return false;
  // The wind in body axes (the attitude is constant) must lie along the axis.
  const Vec3 wind_body = EulerToMatrix(m.initial_euler + Vec3(0.0, m.pitch_mean, 0.0)).transpose() *
                         m.freestream_inertial;
  return wind_body.cross(axis_body.normalized()).norm() <= 1e-12 * (1.0 + wind_body.norm());
}

void CyclicSymmetry::ApplyToPanels(Eigen::VectorXd* mu) const {
  const int b = blades();
  for (int p = 0; p < panels_per_blade_; ++p) {
    double sum = 0.0;
    for (int k = 0; k < b; ++k) sum += (*mu)(first_panel_[k] + p);
    const double mean = sum / b;
    for (int k = 0; k < b; ++k) (*mu)(first_panel_[k] + p) = mean;
  }
}

void CyclicSymmetry::ApplyToEdges(std::vector<std::vector<double>>* per_line) const {
  const int b = blades();
  for (size_t j = 0; j < lines_[0].size(); ++j) {
    const size_t edges = (*per_line)[lines_[0][j]].size();
    for (size_t e = 0; e < edges; ++e) {
      double sum = 0.0;
      for (int k = 0; k < b; ++k) sum += (*per_line)[lines_[k][j]][e];
      const double mean = sum / b;
      for (int k = 0; k < b; ++k) (*per_line)[lines_[k][j]][e] = mean;
    }
  }
}

void CyclicSymmetry::Apply(const Wake& wake, std::vector<Vec3>* nodes) const {
  const std::vector<WakeSheet>& sheets = wake.sheets();
  std::vector<size_t> first(sheets.size() + 1, 0);
  for (size_t l = 0; l < sheets.size(); ++l)
    first[l + 1] = first[l] + sheets[l].node_rows.size() * (sheets[l].Edges() + 1);
  const int b = blades();
  for (size_t j = 0; j < lines_[0].size(); ++j) {
    // Corresponding lines shed in step and are truncated alike: the same rows.
    size_t rows = sheets[lines_[0][j]].node_rows.size();
    for (int k = 1; k < b; ++k) rows = std::min(rows, sheets[lines_[k][j]].node_rows.size());
    const size_t width = sheets[lines_[0][j]].Edges() + 1;
    for (size_t i = 0; i < rows * width; ++i) {
      Vec3 sum = Vec3::Zero();
      for (int k = 0; k < b; ++k)
        sum += turns_[k].transpose() * ((*nodes)[first[lines_[k][j]] + i] - hub_);
      const Vec3 mean = sum / b;
      for (int k = 0; k < b; ++k) (*nodes)[first[lines_[k][j]] + i] = hub_ + turns_[k] * mean;
    }
  }
}

}  // namespace upanel
