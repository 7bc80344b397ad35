#include "solver/simulation/mirror_symmetry.h"

#include <algorithm>
#include <array>
#include <map>
#include <tuple>

namespace upanel {

std::optional<MirrorSymmetry> MirrorSymmetry::Find(const Mesh& mesh) {
  // Node -> its mirror image, matched bit for bit (the builders mirror exactly).
  std::map<std::tuple<double, double, double>, int> at;
  for (int i = 0; i < mesh.NodeCount(); ++i) {
    const Vec3& x = mesh.nodes_body[i];
    at.emplace(std::make_tuple(x.x(), x.y(), x.z()), i);
  }
  std::vector<int> image(mesh.NodeCount());
  for (int i = 0; i < mesh.NodeCount(); ++i) {
    const Vec3& x = mesh.nodes_body[i];
    const auto it = at.find(std::make_tuple(x.x(), x.y() == 0.0 ? 0.0 : -x.y(), x.z()));
    if (it == at.end()) return std::nullopt;
    image[i] = it->second;
  }
  MirrorSymmetry s;
  // Panel -> its mirror image: the panel on the mirrored nodes (in reverse order).
  std::map<std::array<int, 4>, int> panel_at;
  auto sorted = [](std::array<int, 4> q) {
    std::sort(q.begin(), q.end());
    return q;
  };
  for (int p = 0; p < mesh.PanelCount(); ++p) panel_at.emplace(sorted(mesh.panels[p]), p);
  for (int p = 0; p < mesh.PanelCount(); ++p) {
    std::array<int, 4> q = mesh.panels[p];
    for (int& id : q) id = image[id];
    const auto it = panel_at.find(sorted(q));
    if (it == panel_at.end()) return std::nullopt;
    s.mirror_panel_.push_back(it->second);
  }
  const int lines = static_cast<int>(mesh.shedding_lines.size());
  for (int l = 0; l < lines; ++l) {
    // The mirror image of a line runs the other way (the mirror reverses orientation).
    std::vector<int> reversed;
    const std::vector<int>& nodes = mesh.shedding_lines[l].nodes;
    for (auto it = nodes.rbegin(); it != nodes.rend(); ++it) reversed.push_back(image[*it]);
    int found = -1;
    for (int m = 0; m < lines && found < 0; ++m)
      if (mesh.shedding_lines[m].nodes == reversed) found = m;
    if (found < 0) return std::nullopt;
    s.mirror_line_.push_back(found);
  }
  return s;
}

bool MirrorSymmetry::MotionIsSymmetric(const MotionOptions& m) {
  if (m.beta != 0.0 || m.freestream_inertial.y() != 0.0 || m.coning_rate != 0.0 ||
      m.rotation_rates.x() != 0.0 || m.rotation_rates.z() != 0.0 || m.initial_euler.x() != 0.0 ||
      m.initial_euler.z() != 0.0)
    return false;
  for (size_t i = 0; i < m.table.time.size(); ++i) {
    if (m.table.path[i].y() != 0.0 || m.table.euler[i].x() != 0.0 || m.table.euler[i].z() != 0.0)
      return false;
  }
  return true;
}

std::vector<int> MirrorSymmetry::WakeNodePartners(const Wake& wake) const {
  const std::vector<WakeSheet>& sheets = wake.sheets();
  std::vector<size_t> first(sheets.size() + 1, 0);
  for (size_t l = 0; l < sheets.size(); ++l)
    first[l + 1] = first[l] + sheets[l].node_rows.size() * (sheets[l].Edges() + 1);
  std::vector<int> partner(first.back());
  for (size_t i = 0; i < partner.size(); ++i) partner[i] = static_cast<int>(i);
  for (size_t l = 0; l < sheets.size(); ++l) {
    const size_t m = static_cast<size_t>(mirror_line_[l]);
    const size_t width = sheets[l].Edges() + 1;
    // Mirror lines shed in step and are truncated alike: the same rows.
    const size_t rows = std::min(sheets[l].node_rows.size(), sheets[m].node_rows.size());
    for (size_t r = 0; r < rows; ++r)
      for (size_t k = 0; k < width; ++k)
        partner[first[l] + r * width + k] = static_cast<int>(first[m] + r * width + (width - 1 - k));
  }
  return partner;
}

void MirrorSymmetry::Apply(const Wake& wake, std::vector<Vec3>* nodes) const {
  const std::vector<int> partner = WakeNodePartners(wake);
  auto mirror = [](const Vec3& x) { return Vec3(x.x(), -x.y(), x.z()); };
  for (size_t a = 0; a < partner.size(); ++a) {
    const size_t b = static_cast<size_t>(partner[a]);
    if (a > b) continue;  // the pair was done from its other node
    if (a == b) {
      (*nodes)[a].y() = 0.0;
      continue;
    }
    const Vec3 mean = 0.5 * ((*nodes)[a] + mirror((*nodes)[b]));
    (*nodes)[a] = mean;
    (*nodes)[b] = mirror(mean);
  }
}

void MirrorSymmetry::ApplyToPanels(Eigen::VectorXd* mu) const {
  for (size_t p = 0; p < mirror_panel_.size(); ++p) {
    const size_t q = static_cast<size_t>(mirror_panel_[p]);
    if (q <= p) continue;
    const double mean = 0.5 * ((*mu)(p) + (*mu)(q));
    (*mu)(p) = mean;
    (*mu)(q) = mean;
  }
}

void MirrorSymmetry::ApplyToEdges(std::vector<std::vector<double>>* per_line) const {
  for (size_t l = 0; l < per_line->size(); ++l) {
    const size_t m = static_cast<size_t>(mirror_line_[l]);
    if (m < l) continue;
    std::vector<double>& a = (*per_line)[l];
    std::vector<double>& b = (*per_line)[m];
    const size_t edges = a.size();
    for (size_t k = 0; k < edges; ++k) {
      const size_t j = edges - 1 - k;
      if (m == l && j <= k) break;  // a line its own image: each pair once (the middle is itself)
      const double mean = 0.5 * (a[k] + b[j]);
      a[k] = mean;
      b[j] = mean;
    }
  }
}

}  // namespace upanel
