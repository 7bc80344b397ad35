// MirrorSymmetry: the mirror image across the body's plane y = 0 of every mesh panel, shedding
// line and wake node, for a body and motion symmetric about it (a mirrored wing flying at zero
// sideslip, without roll or yaw). Built by Simulation once; applied to each solution and to the
// wake after every convection.
//
// Why: a rolled-up vortex sheet amplifies round-off. On the AR 1 delta with leading-edge sheets
// at 20 deg the rolling moment, 1e-16 at step 10, reached 1e-6 by step 60, and the two vortices
// would in time part for no physical reason. The flow of a symmetric body in symmetric motion is
// symmetric, so its discrete solution is projected onto the symmetric ones, as a half model with a
// symmetry plane would have it: each pair (panel doublets, shed doublets, wake nodes) is set to
// the mean of one and the other's mirror image, and a wake node on the plane is put on it. What
// is removed is round-off only -- and the tree's error (wake.solver tree), which is not
// symmetric: with it single steps still reach 1e-9 in the rolling moment (the direct sums: 1e-16).
// Evaluating the field at one point of each pair and mirroring it (half the work) was tried: the
// AR 1 delta at 30 and 40 deg then stopped on a node flung off near the plane, and did not with
// each point evaluated.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "solver/geometry/mesh.h"
#include "solver/kinematics/motion.h"
#include "solver/wake/wake.h"

namespace upanel {

class MirrorSymmetry {
 public:
  // The pairing, or nothing when the mesh is not its own mirror image bit for bit (every node
  // (x, y, z) with a node (x, -y, z); every shedding line the reverse of a line's mirror image).
  static std::optional<MirrorSymmetry> Find(const Mesh& mesh);
  // Whether the motion keeps the plane y = 0 of the body a plane of symmetry at every time: no
  // sideslip, no roll or yaw (angles, rates, coning) and no lateral path or wind.
  static bool MotionIsSymmetric(const MotionOptions& motion);

  // Per flattened wake node (Wake::Nodes order), the index of its mirror image (itself on the
  // plane).
  std::vector<int> WakeNodePartners(const Wake& wake) const;
  // The mirror image of panel i (itself when it lies on the plane).
  int PanelPartner(int panel) const { return mirror_panel_[panel]; }
  // Makes the panel doublets equal on mirror panels.
  void ApplyToPanels(Eigen::VectorXd* mu) const;
  // Makes `nodes` (Wake::Nodes order, in body axes) exactly symmetric.
  void Apply(const Wake& wake, std::vector<Vec3>* nodes_body) const;
  // Makes per-edge values of every line (the newest row's doublets, line by line) equal on
  // mirror edges: the mean of the pair. Without it the solve's round-off, carried by the frozen
  // rows, still grew the rolling moment to 1e-9 within 50 steps.
  void ApplyToEdges(std::vector<std::vector<double>>* per_line) const;

 private:
  std::vector<int> mirror_line_;   // per shedding line, its mirror image's index
  std::vector<int> mirror_panel_;  // per panel, its mirror image's index (itself on the plane)
};

}  // namespace upanel
