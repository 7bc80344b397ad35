// Wake: the vortex sheets shed from the body's shedding lines (Eq. 12), one structured sheet per
// line, in the inertial frame. Owned by Simulation, which each step calls, in order:
//   Shed(te_nodes)          a new node row at the shedding edges; the newest panel row (unknown
//                           strengths, set by the Kutta condition) spans from the edge to where
//                           the previous row's edge nodes were convected;
//   SetNewestStrengths(mu)  after the solve: mu_upper - mu_lower, frozen from then on (each panel
//                           a closed vortex ring, so the shed circulation is the change of the
//                           bound one: Kelvin by construction);
//   PlaceNewestRowEnd(f)    the newest row's far end moves to f of its length from the edge;
//   Nodes() / SetNodes(x)   the convection: Simulation moves every node with the local velocity
//                           (rollup), or with the freestream only when frozen, and puts it back;
//   Age(dt), Truncate(rows) the rows grow older; the oldest beyond the limit are dropped.
// SetSheets replaces the whole wake, to continue a run from a SimulationState.
// Panel (r, k) of a sheet lies between node rows r and r+1 (row 0 at the shedding edge, r grows
// with age) and nodes k, k+1; its corners (N[r][k], N[r+1][k], N[r+1][k+1], N[r][k+1]) give a
// normal toward the upper side when the line's nodes are ordered as Mesh requires.
#pragma once

#include <vector>

#include "solver/geometry/panel.h"
#include "solver/influence/vortex_segment.h"
#include "solver/wake/vortex_core.h"

namespace upanel {

struct WakeSheet {
  std::vector<std::vector<Vec3>> node_rows;   // [row][k], inertial [m]
  std::vector<std::vector<double>> mu;        // [panel row][k]
  std::vector<double> age;                    // [panel row] time since shed [s]
  int Edges() const { return node_rows.empty() ? 0 : static_cast<int>(node_rows[0].size()) - 1; }
  int PanelRows() const { return static_cast<int>(mu.size()); }
};

class Wake {
 public:
  explicit Wake(int lines) : sheets_(lines) {}

  // Starts sheet `line` at its shedding-edge nodes at t = 0.
  void Start(int line, const std::vector<Vec3>& edge_nodes);
  // Adds a node row at the current edge position (row 0) and an unknown-strength panel row
  // reaching to the previous row's edge nodes, convected one step.
  void Shed(int line, const std::vector<Vec3>& edge_nodes);
  void SetNewestStrengths(int line, const std::vector<double>& mu);
  void Truncate(int max_panel_rows);  // every sheet; 0: no limit
  void Truncate(const std::vector<int>& max_panel_rows);  // one limit per line; 0: none
  void Age(double dt);
  // Replaces every sheet (one per line, in line order). Throws std::invalid_argument when the
  // count or a sheet's shape is wrong (node rows = panel rows + 1, all rows `edges` + 1 wide, one
  // mu per edge and one age per panel row); `edges_per_line` gives each line's edge count.
  void SetSheets(std::vector<WakeSheet> sheets, const std::vector<int>& edges_per_line);

  // Newest-row panels of every sheet, line by line (the Kutta unknowns).
  std::vector<Panel> NewestPanels() const;
  // The newest row of every sheet cut into sub-rows between the fractions `breaks` (increasing,
  // from 0 at the edge, row 0, to 1 at the far end, row 1): panel [e * (breaks.size() - 1) + q]
  // is sub-row q of newest edge e, line by line.
  std::vector<Panel> NewestSubPanels(const std::vector<double>& breaks) const;
  // The parts [0, f] of the newest row of every sheet for each fraction f in `ends` (in (0, 1]):
  // panel [e * ends.size() + j] runs from newest edge e to the fraction ends[j] of the row.
  std::vector<Panel> NewestParts(const std::vector<double>& ends) const;
  // Per newest edge (line by line): the strength of the row behind the newest one, the value the
  // wake doublet had one step ago at the far end of the newest row; `has_previous` is false (and
  // the value 0) for a sheet with a single row.
  std::vector<double> PreviousRowStrengths(std::vector<bool>* has_previous) const;
  // Moves every sheet's row-1 nodes to `fraction` of the way from the edge (row 0) to where they
  // are, after the solve: the vorticity shed during the step (the jump between the newest row and
  // the one behind it) then sits there, 0.5 being the middle of the stretch it was shed over.
  void PlaceNewestRowEnd(double fraction);
  // All frozen panels (rows >= 1) with their strengths.
  void FrozenPanels(std::vector<Panel>* panels, std::vector<double>* mu) const { PanelsFrom(1, panels, mu); }
  // The panels of rows >= first_row of every sheet with their strengths (0: the whole wake, the
  // potential of the latest solution off the body).
  // end_rows: per line, the row to stop before (empty: every row to the oldest).
  void PanelsFrom(int first_row, std::vector<Panel>* panels, std::vector<double>* mu,
                  const std::vector<int>& end_rows = {}) const;
  // Vortex segments of the whole wake with net circulations (the newest row included), for
  // velocities. The segments along the shedding edges themselves (row 0) are included too; they
  // cancel the body's trailing-edge segments. With first_row = 1: the frozen rows only (the
  // velocity the known part of the wake induces before the newest row is solved).
  // Each segment's core is `core` at its age: a streamwise segment's that of its panel row, a
  // spanwise one's the mean of the rows on either side.
  std::vector<VortexSegment> Segments(int first_row = 0, const VortexCore& core = {}) const;
  // The same with a first row per line (a line whose first row is past its oldest gives none):
  // the rows from first_rows[l] on as a lattice of their own, closed by a spanwise segment of
  // strength mu along their youngest edge.
  std::vector<VortexSegment> SegmentsFrom(const std::vector<int>& first_rows,
                                          const VortexCore& core = {}) const;

  // All node positions, flattened line by line, row by row; and the inverse.
  std::vector<Vec3> Nodes() const;
  void SetNodes(const std::vector<Vec3>& nodes);

  const std::vector<WakeSheet>& sheets() const { return sheets_; }
  int PanelCount() const;
  int NodeCount() const;

 private:
  std::vector<WakeSheet> sheets_;
};

}  // namespace upanel
