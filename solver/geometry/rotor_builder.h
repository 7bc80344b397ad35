// RotorOptions and BuildRotor: a rotor (or propeller) of B identical straight-tapered, linearly
// twisted blades, each a WingBuilder blade placed by rigid transforms, each its own lifting
// Component with its own trailing-edge SheddingLine, and every blade's ComponentFrame the hub
// rotation (so Simulation spins the blades about the hub; the mesh is the rotor at t = 0).
//
// The rotor's local frame (l): origin at the hub, z_l along the rotation axis. Local to body:
// x_body = hub_body + L x_l, with L the rotation of least angle that carries z onto axis_body
// (about z x axis_body; identity for axis_body = +z, the half turn about body x for -z), so a
// main rotor on axis +z keeps x_l aft and y_l to starboard. LocalToBody() returns L.
//
// Direction: ccw is right-handed about the axis (anticlockwise seen from the axis's + side,
// looking back down it), omega > 0 in ComponentFrame; cw is omega < 0. Air meets each blade's
// leading edge first, and a positive pitch gives thrust along +axis, for either direction:
// - ccw: blade 0 lies along +y_l with its chord along +x_l from the leading edge (WingBuilder's
//   convention); it moves along omega z_l x y_l = -x_l, leading edge first.
// - cw: the mirror image of the ccw rotor in the plane y_l = 0 (no proper rotation turns one
//   into the other): blade 0 lies along -y_l, chord along +x_l, and moves along -x_l.
// In both, the air comes at the blade along +x_l, as at a wing in body axes, so WingBuilder's
// nose-up twist is a positive angle of attack and the lift points along +z_l = +axis.
//
// Azimuth: psi is measured from blade 0 in the direction of rotation; blade k (component
// "<name>.blade<k+1>") sits at psi = 2 pi k / B, i.e. it is blade 0 turned by 2 pi k / B about
// the axis, positive right-handed for ccw and negative for cw.
//
// One blade, in radial coordinate r along its pitch axis (the quarter-chord line, through the
// hub, perpendicular to the axis before precone):
// - root at r = root_cutout R, tip at r = R; chord linear in r from root_chord to tip_chord;
// - pitch(r) = collective + twist (r / R - 0.75) about the pitch axis, nose (leading edge) up
//   towards +axis positive: collective is the pitch at r / R = 0.75, twist is tip minus root
//   (negative on a hovering rotor's washout);
// - precone tilts the blade about the chordwise line through the hub so that its tip moves
//   towards +axis: the pitch axis runs along cos(precone) e_r + sin(precone) z_l. The pitch is
//   the angle between the chord line and the cone's tangent plane (spanned by the blade's
//   direction of motion and its pitch axis), the rotation plane when precone = 0;
// - spanwise_spacing cosine clusters the stations at the root and the tip.
// Strips run root to tip on both directions; a strip's span_station is the distance of its
// quarter-chord midpoint from the axis, r cos(precone); chord, width and its LE/TE are as
// WingBuilder gives them (width along the pitch axis).
// With root_cutout 0 the blades' roots meet on the axis; with two or more thick blades they then
// overlap, which no panel method can solve, so keep a cutout.
#pragma once

#include <string>

#include "solver/geometry/airfoil.h"
#include "solver/geometry/mesh.h"
#include "solver/geometry/vec.h"
#include "solver/kinematics/component_frame.h"

namespace upanel {

enum class RotorDirection {
  kCcw,  // right-handed about axis_body (omega > 0)
  kCw,   // left-handed about axis_body (omega < 0)
};

struct RotorOptions {
  std::string name = "rotor";
  int blades = 2;                 // B, >= 1
  double radius = 1.0;            // R [m]: hub axis to tip along the pitch axis
  double root_cutout = 0.2;       // the blade root, r / R, in [0, 1)
  double root_chord = 0.1;        // at the root cutout [m], > 0
  double tip_chord = 0.1;         // at r = R [m], > 0; the chord is linear between
  Airfoil airfoil;                // the same section all along the blade
  double collective = 0.0;        // pitch at r / R = 0.75 [rad]; positive gives thrust along +axis
  double twist = 0.0;             // pitch at the tip minus pitch at the root [rad], linear in r
  double precone = 0.0;           // [rad], positive tilts the blade towards +axis
  Vec3 hub_body = Vec3::Zero();   // [m]
  Vec3 axis_body = Vec3::UnitZ(); // unit
  double omega = 0.0;             // rotation rate magnitude [rad/s], >= 0
  RotorDirection direction = RotorDirection::kCcw;
  int chordwise_intervals = 12;   // WingOptions::chordwise_intervals, >= 2
  int spanwise_intervals = 10;    // per blade, >= 1
  Spacing chordwise_spacing = Spacing::kCosine;
  Spacing spanwise_spacing = Spacing::kCosine;  // cosine: clustered at root and tip
  bool thin = false;              // zero-thickness blades (WingOptions::thin)

  // False with a message naming the field when the rotor cannot be built.
  bool IsValid(std::string* error) const;

  // The reference values a rotor implies: disk area pi R^2 [m^2], tip speed omega R [m/s] and
  // the blade's mean chord (root_chord + tip_chord) / 2 [m], its area over its span.
  double DiskArea() const { return kPi * radius * radius; }
  double TipSpeed() const { return omega * radius; }
  double MeanChord() const { return 0.5 * (root_chord + tip_chord); }
  // pitch(r) = collective + twist (r / R - 0.75) [rad].
  double Pitch(double r_over_radius) const { return collective + twist * (r_over_radius - 0.75); }
  // omega right-handed about axis_body: +omega for ccw, -omega for cw [rad/s].
  double SignedOmega() const { return direction == RotorDirection::kCcw ? omega : -omega; }
  // Every blade's frame: {hub_body, axis_body, SignedOmega()}.
  ComponentFrame Frame() const;
  // L, rotor local axes to body axes (see above).
  Mat3 LocalToBody() const;
};

// The rotor at t = 0: components "<name>.blade1" .. "<name>.bladeB" in blade order, each lifting
// (thin when options.thin) with shedding line "<name>.blade<k>.te". Throws std::invalid_argument
// with IsValid's message for invalid options.
Mesh BuildRotor(const RotorOptions& options);

}  // namespace upanel
