// SurfaceLoads: pressures and loads on the body from a solved doublet distribution (Eq. 19).
// Owned by Simulation; the geometry-only parts (least-squares gradient stencils) are built once.
//
// Surface velocity relative to the body, at each panel centroid:
//   v = (v_onset)_tangential + grad_s mu + n v_N,
// since with the internal Dirichlet choice the outer perturbation potential on the surface is mu.
// grad_s mu comes from SurfaceGradient: a least-squares fit over the surrounding panels with
// offsets measured along the surface (never across a shedding edge, where mu jumps).
// Unsteady Bernoulli in the body frame, referred to the undisturbed pressure far away:
//   Cp = (|v_onset|^2 - |v|^2) / V_ref^2 - (2 / V_ref^2) dmu/dt,
// dmu/dt at the fixed panel by the third-order backward difference once three earlier steps
// exist (second order with two, first order before, mu = 0 at rest before t = 0). Forces and
// moments integrate -Cp n dS.
//
// On a thin sheet (Component::thin) the two sides have the velocities v_mean +- grad_s mu / 2
// (the doublet is the jump of the potential, upper minus lower), v_mean the mean of the sides,
// which the caller evaluates from the whole field (Simulation::SheetVelocities). Bernoulli on
// each side and the difference give the pressure jump, carried in the panel's cp slot:
//   dCp = Cp_lower - Cp_upper = (2 / V_ref^2) (v_mean . grad_s mu + dmu/dt),
// the force dCp q n dS (toward the upper side). grad_s mu on a sheet takes mu = 0 on its free
// edges (a leading edge or tip, round which the potential is continuous) and mu continuing into
// the wake across its shedding edges (SurfaceGradient), so the chordwise sum of a strip's
// gradients is the trailing-edge doublet: the steady lift of a strip is rho V Gamma exactly.
// Third order because the added-mass part of the lift is dmu/dt itself: with the
// second-order form an AR 20 wing heaving at k 1 on 40 steps per cycle had a midspan lift
// amplitude 1.2 % above its dt -> 0 value, with this one 0.5 %.
#pragma once

#include <vector>

#include "solver/geometry/mesh_topology.h"
#include "solver/geometry/panel.h"
#include "solver/kinematics/motion.h"
#include "solver/loads/coefficients.h"
#include "solver/geometry/sheet_lattice.h"
#include "solver/loads/surface_gradient.h"

namespace upanel {

struct SectionLoad {
  int component = 0;
  int strip = 0;               // its index in the component's strips
  double span_station = 0.0;   // [m]
  double chord = 0.0;          // [m]
  double local_speed = 0.0;    // |onset| at the quarter chord [m/s]
  double cl = 0.0, cd = 0.0, cm = 0.0;  // on local speed and chord; cm about c/4, nose up +
  double cl_ref = 0.0;         // section lift on the reference speed: L' / (q_ref c)
};

struct ChordwisePoint {
  double x_over_c = 0.0;
  bool upper = false;
  bool sheet = false;  // a thin sheet's panel: cp is the jump Cp_lower - Cp_upper
  double cp = 0.0;
};

struct ChordwiseCut {
  int component = 0;
  double span_station = 0.0;   // of the strip used (nearest to the station asked for)
  std::vector<ChordwisePoint> points;
};

// The Cp of one strip's panels in its chordwise order (Strip::panels), x/c measured along its
// chord line from the leading edge, with `panels` placed as the strips' edges are (the mesh's
// frame); cp per panel, on whatever speed it was computed on. SurfaceLoads::Chordwise's cut and
// BladeChordwise's strips (blade_chordwise.h).
ChordwiseCut StripChordwise(const Mesh& mesh, const std::vector<Panel>& panels,
                            const std::vector<double>& cp, int component, int strip);

class SurfaceLoads {
 public:
  SurfaceLoads(const Mesh& mesh, const MeshTopology& topology, const std::vector<Panel>& panels_body,
               const SheetLattice& lattice);

  // Surface velocities and Cp for the given solution, each panel in the axes of its component's
  // frame (the body frame unless the component moves on its own: ComponentFrame) [m/s].
  // onset: per panel, the onset velocity at its centroid in those axes (Eq. 17 with the
  // component's rotation). mu_history holds the previous one to three steps' doublets (newest
  // last), for dmu/dt, taken at the panel fixed in its frame. sheet_velocity: per panel, the mean
  // velocity of a sheet's two sides [same axes, m/s], read on thin panels only (may be empty
  // without sheets). On a sheet, velocity is that mean and cp the jump dCp.
  // external: per panel (may be empty), a velocity of a flow outside the panels' doublets (a
  // rotor's far-wake cylinder, wake rows felt by velocity) in the same axes: it adds to the
  // surface velocity but not to the |v_onset|^2 of Bernoulli, which is the kinematic part. Its
  // potential's rate at a thick panel is that of a field frozen in the air, -v_onset . external,
  // added to dmu/dt (the body moves through it far faster than it drifts); a sheet's pressure
  // jump has none of it (that potential is continuous through the sheet).
  void Compute(const std::vector<Vec3>& onset, const Eigen::VectorXd& mu,
               const std::vector<Eigen::VectorXd>& mu_history, double dt, double v_ref,
               const std::vector<double>& transpiration,
               const std::vector<Vec3>& sheet_velocity, std::vector<Vec3>* velocity,
               std::vector<double>* cp, std::vector<double>* dmu_dt = nullptr,
               const std::vector<Vec3>& external = {}) const;
  // Each side's Cp on a sheet, from Compute's velocity (the mean of the sides) and dmu_dt: with
  // phi_mean the mean of the two sides' perturbation potentials at the centroid (the principal
  // value, Simulation::SheetPotentials) and its rate dphi_mean_dt at the panel fixed in its
  // frame, the upper (normal) side has v_mean + grad_s mu / 2 and phi_mean + mu / 2, so
  //   Cp_upper,lower = (|v_onset|^2 - |v_mean +- grad_s mu / 2|^2
  //                     - 2 (dphi_mean/dt +- (dmu/dt) / 2)) / V_ref^2,
  // whose difference lower - upper is Compute's dCp. On a thick panel both are `cp`.
  // dphi_mean_dt: per panel (read on sheets) [m^2/s^2].
  void SheetSides(const std::vector<Vec3>& onset, const Eigen::VectorXd& mu,
                  const std::vector<Vec3>& velocity, const std::vector<double>& cp,
                  const std::vector<double>& dmu_dt, const std::vector<double>& dphi_mean_dt,
                  double v_ref, std::vector<double>* cp_upper, std::vector<double>* cp_lower) const;
  // The force of panel i per unit dynamic pressure [m^2]: -Cp n A, or dCp n A on a sheet.
  Vec3 PanelForce(int panel, const std::vector<double>& cp) const;
  bool Sheet(int panel) const { return sheet_[panel]; }

  // Coefficients of the panels in [first, first + count) (all when count < 0), in body axes, wind
  // axes from the body state. panels_in_body: the panels placed in the body frame now, when some
  // component moves relative to the body (null: the mesh's panels are in the body frame).
  Coefficients Integrate(const MotionState& body_state, const std::vector<double>& cp,
                         const ReferenceValues& ref, int first = 0, int count = -1,
                         const std::vector<Panel>* panels_in_body = nullptr) const;

  // Per strip, in the frame of its component: component_states[c] is component c's frame state
  // (ComponentFrame::Compose of the body's), whose onset gives the local speed.
  std::vector<SectionLoad> Sections(const std::vector<MotionState>& component_states,
                                    const std::vector<double>& cp,
                                    const ReferenceValues& ref) const;
  std::vector<ChordwiseCut> Chordwise(const std::vector<double>& cp,
                                      const std::vector<double>& stations) const;

 private:
  const Mesh& mesh_;
  const std::vector<Panel>& panels_;
  SurfaceGradient gradient_;
  std::vector<bool> sheet_;  // per panel: on a thin component
  const SheetLattice& lattice_;  // where a sheet panel's doublet sits
};

}  // namespace upanel
