#include "solver/wake/wake.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace upanel {

void Wake::Start(int line, const std::vector<Vec3>& edge_nodes) {
  WakeSheet& s = sheets_.at(line);
  s.node_rows.assign(1, edge_nodes);
  s.mu.clear();
  s.age.clear();
}

void Wake::Shed(int line, const std::vector<Vec3>& edge_nodes) {
  WakeSheet& s = sheets_.at(line);
  if (s.node_rows.empty()) throw std::logic_error("Wake::Shed before Start");
  s.node_rows.insert(s.node_rows.begin(), edge_nodes);
  s.mu.insert(s.mu.begin(), std::vector<double>(edge_nodes.size() - 1, 0.0));
  s.age.insert(s.age.begin(), 0.0);
}

void Wake::SetNewestStrengths(int line, const std::vector<double>& mu) {
  WakeSheet& s = sheets_.at(line);
  s.mu.at(0) = mu;
}

void Wake::Truncate(int max_rows) {
  Truncate(std::vector<int>(sheets_.size(), max_rows));
}

void Wake::Truncate(const std::vector<int>& max_rows) {
  for (size_t l = 0; l < sheets_.size(); ++l) {
    if (max_rows.at(l) <= 0) continue;
    WakeSheet& s = sheets_[l];
    while (s.PanelRows() > max_rows[l]) {
      s.mu.pop_back();
      s.age.pop_back();
      s.node_rows.pop_back();
    }
  }
}

void Wake::Age(double dt) {
  for (WakeSheet& s : sheets_)
    for (double& a : s.age) a += dt;
}

void Wake::SetSheets(std::vector<WakeSheet> sheets, const std::vector<int>& edges_per_line) {
  auto fail = [](const std::string& m) { throw std::invalid_argument("wake: " + m); };
  if (sheets.size() != sheets_.size() || edges_per_line.size() != sheets_.size()) {
    fail(std::to_string(sheets.size()) + " sheets for " + std::to_string(sheets_.size()) +
         " shedding lines");
  }
  for (size_t l = 0; l < sheets.size(); ++l) {
    const WakeSheet& s = sheets[l];
    const std::string which = "sheet " + std::to_string(l) + ": ";
    const size_t width = static_cast<size_t>(edges_per_line[l]) + 1;
    if (s.node_rows.size() != s.mu.size() + 1) fail(which + "needs one node row more than panel rows");
    if (s.age.size() != s.mu.size()) fail(which + "needs one age per panel row");
    for (const auto& row : s.node_rows)
      if (row.size() != width) fail(which + "a node row is not " + std::to_string(width) + " wide");
    for (const auto& row : s.mu)
      if (row.size() + 1 != width) fail(which + "a doublet row is not one per edge");
  }
  sheets_ = std::move(sheets);
}

namespace {
Panel SheetPanel(const WakeSheet& s, int r, int k) {
  return Panel::FromCorners(
      {s.node_rows[r][k], s.node_rows[r + 1][k], s.node_rows[r + 1][k + 1], s.node_rows[r][k + 1]});
}
}  // namespace

std::vector<Panel> Wake::NewestPanels() const {
  std::vector<Panel> out;
  for (const WakeSheet& s : sheets_) {
    if (s.PanelRows() == 0) continue;
    for (int k = 0; k < s.Edges(); ++k) out.push_back(SheetPanel(s, 0, k));
  }
  return out;
}

namespace {
// f(a0, b0, a1, b1) for the newest row of every sheet, edge by edge, line by line: the edge's
// nodes (row 0) and the row's far-end nodes (row 1).
template <typename F>
void ForEachNewestEdge(const std::vector<WakeSheet>& sheets, F&& f) {
  for (const WakeSheet& s : sheets) {
    if (s.PanelRows() == 0) continue;
    for (int k = 0; k < s.Edges(); ++k)
      f(s.node_rows[0][k], s.node_rows[0][k + 1], s.node_rows[1][k], s.node_rows[1][k + 1]);
  }
}
}  // namespace

std::vector<Panel> Wake::NewestSubPanels(const std::vector<double>& breaks) const {
  std::vector<Panel> out;
  ForEachNewestEdge(sheets_, [&](const Vec3& a0, const Vec3& b0, const Vec3& a1, const Vec3& b1) {
    for (size_t q = 0; q + 1 < breaks.size(); ++q) {
      const double f0 = breaks[q], f1 = breaks[q + 1];
      out.push_back(Panel::FromCorners(
          {a0 + f0 * (a1 - a0), a0 + f1 * (a1 - a0), b0 + f1 * (b1 - b0), b0 + f0 * (b1 - b0)}));
    }
  });
  return out;
}

std::vector<Panel> Wake::NewestParts(const std::vector<double>& ends) const {
  std::vector<Panel> out;
  ForEachNewestEdge(sheets_, [&](const Vec3& a0, const Vec3& b0, const Vec3& a1, const Vec3& b1) {
    for (double f : ends)
      out.push_back(Panel::FromCorners({a0, a0 + f * (a1 - a0), b0 + f * (b1 - b0), b0}));
  });
  return out;
}

std::vector<double> Wake::PreviousRowStrengths(std::vector<bool>* has_previous) const {
  std::vector<double> out;
  has_previous->clear();
  for (const WakeSheet& s : sheets_) {
    if (s.PanelRows() == 0) continue;
    for (int k = 0; k < s.Edges(); ++k) {
      const bool has = s.PanelRows() >= 2;
      out.push_back(has ? s.mu[1][k] : 0.0);
      has_previous->push_back(has);
    }
  }
  return out;
}

void Wake::PlaceNewestRowEnd(double fraction) {
  for (WakeSheet& s : sheets_) {
    if (s.node_rows.size() < 2) continue;
    for (size_t k = 0; k < s.node_rows[1].size(); ++k) {
      s.node_rows[1][k] = s.node_rows[0][k] + fraction * (s.node_rows[1][k] - s.node_rows[0][k]);
    }
  }
}

void Wake::PanelsFrom(int first_row, std::vector<Panel>* panels, std::vector<double>* mu,
                      const std::vector<int>& end_rows) const {
  panels->clear();
  mu->clear();
  for (size_t l = 0; l < sheets_.size(); ++l) {
    const WakeSheet& s = sheets_[l];
    const int end = end_rows.empty() ? s.PanelRows() : std::min(s.PanelRows(), end_rows.at(l));
    for (int r = first_row; r < end; ++r) {
      for (int k = 0; k < s.Edges(); ++k) {
        panels->push_back(SheetPanel(s, r, k));
        mu->push_back(s.mu[r][k]);
      }
    }
  }
}

std::vector<VortexSegment> Wake::Segments(int first_row, const VortexCore& core) const {
  return SegmentsFrom(std::vector<int>(sheets_.size(), first_row), core);
}

std::vector<VortexSegment> Wake::SegmentsFrom(const std::vector<int>& first_rows,
                                              const VortexCore& core) const {
  // A panel's ring carries -mu along its corner order (kernels' convention). Streamwise segment
  // N[r][k] -> N[r+1][k]: -mu(r,k) + mu(r,k-1). Spanwise segment N[r][k] -> N[r][k+1]:
  // +mu(r,k) - mu(r-1,k).
  std::vector<VortexSegment> out;
  for (size_t l = 0; l < sheets_.size(); ++l) {
    const WakeSheet& s = sheets_[l];
    const int first_row = first_rows.at(l);
    const int rows = s.PanelRows(), m = s.Edges();
    if (rows <= first_row) continue;
    for (int r = first_row; r < rows; ++r) {
      for (int k = 0; k <= m; ++k) {
        double g = 0.0;
        if (k < m) g -= s.mu[r][k];
        if (k > 0) g += s.mu[r][k - 1];
        out.push_back({s.node_rows[r][k], s.node_rows[r + 1][k], g, core.At(s.age[r])});
      }
    }
    for (int r = first_row; r <= rows; ++r) {
      for (int k = 0; k < m; ++k) {
        double g = 0.0;
        if (r < rows) g += s.mu[r][k];
        if (r > first_row) g -= s.mu[r - 1][k];
        const double age = r == rows        ? s.age[r - 1]
                           : r == first_row ? s.age[r]
                                            : 0.5 * (s.age[r] + s.age[r - 1]);
        out.push_back({s.node_rows[r][k], s.node_rows[r][k + 1], g, core.At(age)});
      }
    }
  }
  return out;
}

std::vector<Vec3> Wake::Nodes() const {
  std::vector<Vec3> out;
  for (const WakeSheet& s : sheets_)
    for (const auto& row : s.node_rows) out.insert(out.end(), row.begin(), row.end());
  return out;
}

void Wake::SetNodes(const std::vector<Vec3>& nodes) {
  size_t i = 0;
  for (WakeSheet& s : sheets_)
    for (auto& row : s.node_rows)
      for (Vec3& x : row) x = nodes.at(i++);
}

int Wake::PanelCount() const {
  int n = 0;
  for (const WakeSheet& s : sheets_) n += s.PanelRows() * s.Edges();
  return n;
}

int Wake::NodeCount() const {
  int n = 0;
  for (const WakeSheet& s : sheets_)
    n += static_cast<int>(s.node_rows.size()) * (s.Edges() + 1);
  return n;
}

}  // namespace upanel
