// CyclicSymmetry: the B-fold rotational symmetry of a rotor alone in hover (or in a wind along
// its axis): blade k is blade 0 turned by 2 pi k / B about the hub axis, and so are its panels,
// its shedding lines and their wakes. Built by Simulation once; applied, as MirrorSymmetry is, to
// each solution (panel doublets, shed doublets) and to the wake after each shedding and
// convection.
//
// Why: a rolled-up rotor wake amplifies round-off and the tree's (unsymmetric) sums. On the
// two-bladed Caradonna-Tung rotor over 10 revolutions with the tree, the blades' thrusts came to
// differ by 13 % at the worst step, for no physical reason: the flow of B identical, equally
// spaced blades on a still body is cyclic, so the discrete solution is projected onto the cyclic
// ones -- each set of B corresponding values is replaced by their mean (positions turned back to
// blade 0 first). What is removed is round-off and the tree's error only.
//
// The pairing: the mesh must be the blades and nothing else, every component in one rotating
// frame, each blade's nodes, panels and lines in the same order as blade 0's (the rotor builder
// makes them so), blade k's nodes within 1e-9 of the rotor's radius of blade 0's turned by an
// integer multiple of 2 pi / B, each multiple once.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "solver/geometry/mesh.h"
#include "solver/kinematics/component_frame.h"
#include "solver/kinematics/motion.h"
#include "solver/wake/wake.h"

namespace upanel {

class CyclicSymmetry {
 public:
  // The pairing, or nothing when the mesh is not B >= 2 such blades (see above).
  static std::optional<CyclicSymmetry> Find(const Mesh& mesh);
  // Whether the body's motion keeps the hub axis an axis of symmetry: the body still (no flight
  // speed, heave, pitch, rotation, coning or table) and any wind along `axis_body`.
  static bool MotionIsAxial(const MotionOptions& motion, const Vec3& axis_body);

  int blades() const { return static_cast<int>(turns_.size()); }
  // Each set of corresponding panel doublets to its mean.
  void ApplyToPanels(Eigen::VectorXd* mu) const;
  // Each set of corresponding per-edge values of corresponding lines to its mean.
  void ApplyToEdges(std::vector<std::vector<double>>* per_line) const;
  // The wake nodes (Wake::Nodes order, body axes): each set turned back to blade 0, averaged,
  // and turned out again.
  void Apply(const Wake& wake, std::vector<Vec3>* nodes_body) const;

 private:
  Vec3 hub_ = Vec3::Zero(), axis_ = Vec3::UnitZ();
  std::vector<Mat3> turns_;             // per blade, blade 0 -> blade k (turns_[0] = I)
  std::vector<int> first_panel_;        // per blade, its first panel
  int panels_per_blade_ = 0;
  std::vector<std::vector<int>> lines_; // lines_[k][j]: blade k's j-th line
};

}  // namespace upanel
