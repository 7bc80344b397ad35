#include "solver/geometry/rotor_builder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>

#include "solver/geometry/option_messages.h"
#include "solver/geometry/wing_builder.h"

namespace upanel {

namespace {

using option_messages::Fail;
using option_messages::Num;

// The axis may carry the round-off of a normalisation, not more (ComponentFrame's own limit).
constexpr double kUnitTolerance = 1e-12;

bool PositiveFinite(double v) { return v > 0.0 && std::isfinite(v); }

// +1 for ccw, -1 for cw: the side of y_l blade 0 lies on, and the sense, about z_l, of the
// azimuth and of the precone rotation about x_l (the cw rotor is the ccw one mirrored in y_l).
double Side(const RotorOptions& o) { return o.direction == RotorDirection::kCcw ? 1.0 : -1.0; }

// Blade 0 in the local frame before precone: along side * y_l, its pitch axis on the y_l axis
// (each section's quarter chord at x_l = 0), chord along +x_l.
WingOptions BladeOptions(const RotorOptions& o) {
  WingOptions w;
  w.name = o.name + ".blade1";
  w.mirror = false;
  w.thin = o.thin;
  w.chordwise_intervals = o.chordwise_intervals;
  w.chordwise_spacing = o.chordwise_spacing;
  w.spanwise_intervals = {o.spanwise_intervals};
  w.spanwise_spacing = o.spanwise_spacing;
  const double side = Side(o);
  const std::pair<double, double> root_and_tip[] = {{o.root_cutout, o.root_chord},
                                                     {1.0, o.tip_chord}};
  for (const auto& [r_over_radius, chord] : root_and_tip) {
    WingSection s;
    s.chord = chord;
    s.leading_edge_body = Vec3(-0.25 * s.chord, side * r_over_radius * o.radius, 0.0);
    s.twist = o.Pitch(r_over_radius);
    s.airfoil = o.airfoil;
    w.sections.push_back(s);
  }
  return w;
}

}  // namespace

bool RotorOptions::IsValid(std::string* error) const {
  if (name.empty()) return Fail(error, "name must not be empty");
  if (blades < 1) return Fail(error, "blades must be at least 1, got " + std::to_string(blades));
  if (!PositiveFinite(radius)) {
    return Fail(error, "radius must be positive and finite, got " + Num(radius));
  }
  if (!(root_cutout >= 0.0 && root_cutout < 1.0)) {
    return Fail(error, "root_cutout must be in [0, 1) (r / R of the blade root), got " +
                           Num(root_cutout));
  }
  if (!PositiveFinite(root_chord)) {
    return Fail(error, "root_chord must be positive and finite, got " + Num(root_chord));
  }
  if (!PositiveFinite(tip_chord)) {
    return Fail(error, "tip_chord must be positive and finite, got " + Num(tip_chord));
  }
  if (!std::isfinite(collective)) return Fail(error, "collective must be finite");
  if (!std::isfinite(twist)) return Fail(error, "twist must be finite");
  // The pitch is linear in r, so it is largest at the root or the tip; WingBuilder's section
  // twist is limited to a quarter turn either way.
  for (const double r_over_radius : {root_cutout, 1.0}) {
    const double pitch = Pitch(r_over_radius);
    if (!(std::abs(pitch) < 0.5 * kPi)) {
      return Fail(error, "collective and twist: the pitch at r/R = " + Num(r_over_radius) +
                             " is " + Num(pitch) + " rad; it must be within (-pi/2, pi/2) rad");
    }
  }
  if (!(std::abs(precone) < 0.5 * kPi)) {
    return Fail(error, "precone must be within (-pi/2, pi/2) rad, got " + Num(precone));
  }
  if (!hub_body.allFinite()) return Fail(error, "hub_body must be finite");
  if (!axis_body.allFinite() || std::abs(axis_body.norm() - 1.0) > kUnitTolerance) {
    return Fail(error, "axis_body must be a unit vector, got one of length " +
                           Num(axis_body.norm()));
  }
  if (!(omega >= 0.0) || !std::isfinite(omega)) {
    return Fail(error, "omega must be >= 0 and finite (its sign is the direction), got " +
                           Num(omega));
  }
  if (chordwise_intervals < 2) {
    return Fail(error, "chordwise_intervals must be at least 2, got " +
                           std::to_string(chordwise_intervals));
  }
  if (spanwise_intervals < 1) {
    return Fail(error, "spanwise_intervals must be at least 1, got " +
                           std::to_string(spanwise_intervals));
  }
  if (!WingAirfoilIsValid(airfoil, "airfoil", thin, error)) return false;
  // What is left for the wing builder to refuse is a bug here, not a user's setting.
  std::string wing_error;
  if (!BladeOptions(*this).IsValid(&wing_error)) return Fail(error, "blade: " + wing_error);
  return true;
}

ComponentFrame RotorOptions::Frame() const {
  ComponentFrame f;
  f.hub_body = hub_body;
  f.axis_body = axis_body;
  f.omega = SignedOmega();
  return f;
}

Mat3 RotorOptions::LocalToBody() const {
  const Vec3 z = Vec3::UnitZ();
  const Vec3 about = z.cross(axis_body);
  const double sin_angle = about.norm();
  if (sin_angle == 0.0) {
    if (axis_body.z() > 0.0) return Mat3::Identity();
    return Eigen::AngleAxisd(kPi, Vec3::UnitX()).toRotationMatrix();
  }
  // atan2 keeps the angle accurate near 0 and pi, where acos of the dot product would not.
  const double angle = std::atan2(sin_angle, z.dot(axis_body));
  return Eigen::AngleAxisd(angle, about / sin_angle).toRotationMatrix();
}

Mesh BuildRotor(const RotorOptions& o) {
  std::string error;
  if (!o.IsValid(&error)) throw std::invalid_argument("RotorOptions: " + error);
  const double side = Side(o);

  Mesh blade = WingBuilder(BladeOptions(o)).Build();
  Component& comp = blade.components.front();
  // WingBuilder orders strips by increasing y_l, which on a cw blade is tip first.
  if (side < 0.0) std::reverse(comp.strips.begin(), comp.strips.end());
  // Each strip's quarter-chord midpoint lies on the pitch axis at |y_l| = r, which precone
  // brings to r cos(precone) from the axis.
  for (Strip& s : comp.strips) s.span_station = std::abs(s.span_station) * std::cos(o.precone);
  comp.frame = o.Frame();

  const Mat3 local_to_body = o.LocalToBody();
  const Mat3 precone = Eigen::AngleAxisd(side * o.precone, Vec3::UnitX()).toRotationMatrix();
  Mesh rotor;
  for (int k = 0; k < o.blades; ++k) {
    Mesh b = blade;
    const std::string name = o.name + ".blade" + std::to_string(k + 1);
    b.components.front().name = name;
    b.shedding_lines.front().name = name + ".te";
    const double azimuth = 2.0 * kPi * k / o.blades;
    const Mat3 turn = Eigen::AngleAxisd(side * azimuth, Vec3::UnitZ()).toRotationMatrix();
    b.Transform(local_to_body * turn * precone, Vec3::Zero(), o.hub_body);
    rotor.Append(b);
  }
  return rotor;
}

}  // namespace upanel
