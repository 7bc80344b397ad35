// BuildRotor: one lifting component and one trailing edge per blade, closed and consistently
// oriented blades (CheckMesh) for either direction, thick or thin, with precone and twist; the
// blades' placement about the axis, the pitch law, the direction rule (the leading edge leads
// the rotation and the upper side faces +axis), a tilted axis and an offset hub, and IsValid's
// messages.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

#include "solver/geometry/mesh_check.h"
#include "solver/geometry/rotor_builder.h"

namespace upanel {
namespace {

constexpr double kDeg = kPi / 180.0;

RotorOptions ThreeBladedRotor(RotorDirection direction, bool thin) {
  RotorOptions o;
  o.name = "main";
  o.blades = 3;
  o.radius = 2.0;
  o.root_cutout = 0.2;
  o.root_chord = 0.2;
  o.tip_chord = 0.1;
  o.airfoil = thin ? Airfoil::FlatPlate(8) : Airfoil::Naca4("0012", 8);
  o.collective = 8.0 * kDeg;
  o.twist = -10.0 * kDeg;
  o.precone = 3.0 * kDeg;
  o.omega = 30.0;
  o.direction = direction;
  o.chordwise_intervals = 6;
  o.spanwise_intervals = 8;
  o.thin = thin;
  return o;
}

// The same rotor on a tilted axis through an offset hub.
RotorOptions TiltedRotor(RotorDirection direction, bool thin) {
  RotorOptions o = ThreeBladedRotor(direction, thin);
  o.axis_body = Vec3(1.0, 2.0, -2.0) / 3.0;
  o.hub_body = Vec3(1.5, -2.0, 0.5);
  return o;
}

Vec3 QuarterChord(const Strip& s) {
  return s.leading_edge_body + 0.25 * (s.trailing_edge_body - s.leading_edge_body);
}

double DistanceFromAxis(const RotorOptions& o, const Vec3& x_body) {
  const Vec3 d = x_body - o.hub_body;
  return (d - d.dot(o.axis_body) * o.axis_body).norm();
}

// The angle of the chord line (TE -> LE) above the cone's tangent plane at the strip: the plane
// of the blade's pitch axis and its direction of motion, "above" being the +axis side.
double MeasuredPitch(const RotorOptions& o, const Strip& s) {
  const Vec3 q = QuarterChord(s);
  const Vec3 pitch_axis = (q - o.hub_body).normalized();
  const Vec3 motion = o.axis_body.cross(pitch_axis);
  Vec3 up = pitch_axis.cross(motion).normalized();
  if (up.dot(o.axis_body) < 0.0) up = -up;
  const Vec3 chord = s.leading_edge_body - s.trailing_edge_body;
  return std::asin(chord.dot(up) / chord.norm());
}

std::vector<RotorOptions> EveryKind() {
  std::vector<RotorOptions> all;
  for (RotorDirection d : {RotorDirection::kCcw, RotorDirection::kCw}) {
    for (bool thin : {false, true}) {
      all.push_back(ThreeBladedRotor(d, thin));
      all.push_back(TiltedRotor(d, thin));
    }
  }
  return all;
}

std::string Label(const RotorOptions& o) {
  return std::string(o.direction == RotorDirection::kCcw ? "ccw" : "cw") +
         (o.thin ? " thin" : " thick") + (o.axis_body == Vec3::UnitZ() ? "" : " tilted");
}

TEST(RotorBuilder, MakesOneLiftingComponentAndOneTrailingEdgePerBlade) {
  for (const RotorOptions& o : EveryKind()) {
    const Mesh m = BuildRotor(o);
    ASSERT_EQ(m.components.size(), 3u) << Label(o);
    ASSERT_EQ(m.shedding_lines.size(), 3u) << Label(o);
    const int per_blade = m.components[0].panel_count;
    // A thick blade: two surfaces and two tip caps; a thin one: the sheet alone.
    EXPECT_EQ(per_blade, o.thin ? 8 * 6 : 8 * 12 + 2 * 6) << Label(o);
    for (int k = 0; k < 3; ++k) {
      const Component& c = m.components[k];
      const std::string name = "main.blade" + std::to_string(k + 1);
      EXPECT_EQ(c.name, name);
      EXPECT_TRUE(c.lifting);
      EXPECT_EQ(c.thin, o.thin);
      EXPECT_EQ(c.first_panel, k * per_blade);
      EXPECT_EQ(c.panel_count, per_blade);
      EXPECT_EQ(c.strips.size(), 8u);
      EXPECT_EQ(m.shedding_lines[k].name, name + ".te");
      EXPECT_EQ(m.shedding_lines[k].upper_panels.size(), 8u);
      // Every panel of the line belongs to its own blade.
      for (int p : m.shedding_lines[k].upper_panels) EXPECT_EQ(m.ComponentOf(p), k);
      EXPECT_EQ(c.frame.hub_body, o.hub_body);
      EXPECT_EQ(c.frame.axis_body, o.axis_body);
      EXPECT_EQ(c.frame.omega, o.direction == RotorDirection::kCcw ? 30.0 : -30.0);
    }
  }
}

TEST(RotorBuilder, PassesCheckMeshForEitherDirectionThickOrThinWithPreconeAndTwist) {
  for (const RotorOptions& o : EveryKind()) {
    const Mesh m = BuildRotor(o);
    EXPECT_NO_THROW(CheckMesh(m)) << Label(o);
    for (int k = 0; k < 3 && !o.thin; ++k) EXPECT_GT(ComponentVolume(m, k), 0.0) << Label(o);
  }
}

TEST(RotorBuilder, BladeKIsBladeZeroTurnedByTwoPiKOverBAboutTheAxis) {
  for (const RotorOptions& o : EveryKind()) {
    const Mesh m = BuildRotor(o);
    const int nodes_per_blade = m.NodeCount() / 3;
    // Positive right-handed about the axis for ccw, negative for cw: the direction of rotation.
    const double sense = o.direction == RotorDirection::kCcw ? 1.0 : -1.0;
    for (int k = 1; k < 3; ++k) {
      const Mat3 turn =
          Eigen::AngleAxisd(sense * 2.0 * kPi * k / 3.0, o.axis_body).toRotationMatrix();
      double worst = 0.0;
      for (int i = 0; i < nodes_per_blade; ++i) {
        const Vec3 expected = o.hub_body + turn * (m.nodes_body[i] - o.hub_body);
        worst = std::max(worst, (m.nodes_body[k * nodes_per_blade + i] - expected).norm());
      }
      EXPECT_LT(worst, 1e-12) << Label(o) << " blade " << k;
      for (size_t s = 0; s < m.components[0].strips.size(); ++s) {
        const Strip& a = m.components[0].strips[s];
        const Strip& b = m.components[k].strips[s];
        const Vec3 expected = o.hub_body + turn * (a.leading_edge_body - o.hub_body);
        EXPECT_LT((b.leading_edge_body - expected).norm(), 1e-12);
        EXPECT_EQ(b.span_station, a.span_station);
      }
    }
  }
}

TEST(RotorBuilder, ThePitchAtThreeQuarterRadiusIsTheCollective) {
  for (const RotorOptions& kind : EveryKind()) {
    for (const double precone : {0.0, 3.0 * kDeg}) {
      RotorOptions o = kind;
      o.precone = precone;
      // A constant chord, so that a strip's chord line (the mean of its two stations') has the
      // mean of their pitches; 8 uniform strips from r/R 0.2 put strip 5's centre at 0.75.
      o.tip_chord = o.root_chord;
      o.spanwise_spacing = Spacing::kUniform;
      const Mesh m = BuildRotor(o);
      for (const Component& c : m.components) {
        const Strip& s = c.strips[5];
        EXPECT_NEAR(s.span_station, 0.75 * o.radius * std::cos(precone), 1e-12) << Label(o);
        EXPECT_NEAR(MeasuredPitch(o, s), o.collective, 1e-12) << Label(o) << " " << c.name;
        if (precone == 0.0) {
          // Without precone the cone is the rotation plane, normal to the axis.
          const Vec3 chord = s.leading_edge_body - s.trailing_edge_body;
          EXPECT_NEAR(std::asin(chord.dot(o.axis_body) / chord.norm()), o.collective, 1e-12);
        }
        // Elsewhere the linear twist, collective + twist (r/R - 0.75).
        for (const Strip& t : c.strips) {
          const double r_over_radius = t.span_station / std::cos(precone) / o.radius;
          EXPECT_NEAR(MeasuredPitch(o, t), o.Pitch(r_over_radius), 1e-12) << Label(o);
        }
      }
    }
  }
}

TEST(RotorBuilder, TheLeadingEdgeLeadsTheRotationAndTheUpperSideFacesUpTheAxis) {
  for (const RotorOptions& o : EveryKind()) {
    const Mesh m = BuildRotor(o);
    const Vec3 omega = o.SignedOmega() * o.axis_body;
    for (const Component& c : m.components) {
      for (const Strip& s : c.strips) {
        const Vec3 velocity = omega.cross(QuarterChord(s) - o.hub_body);
        const Vec3 te_to_le = (s.leading_edge_body - s.trailing_edge_body).normalized();
        // cos of the pitch: far from zero.
        EXPECT_GT(te_to_le.dot(velocity.normalized()), 0.9) << Label(o) << " " << c.name;
      }
    }
    // The wake normal points to the upper panels' side, which faces +axis (the suction side of a
    // blade at positive pitch); the blades are pitched by less than a quarter turn.
    for (const SheddingLine& line : m.shedding_lines) {
      for (int p : line.upper_panels) {
        const auto& q = m.panels[p];
        const Vec3& x0 = m.nodes_body[q[0]];
        const Vec3 normal = (m.nodes_body[q[2]] - x0).cross(m.nodes_body[q[3]] - m.nodes_body[q[1]]);
        EXPECT_GT(normal.normalized().dot(o.axis_body), 0.5) << Label(o) << " " << line.name;
      }
    }
  }
}

TEST(RotorBuilder, StripsRunRootToTipAndSpanStationIsTheDistanceFromTheAxis) {
  for (const RotorOptions& o : EveryKind()) {
    const Mesh m = BuildRotor(o);
    for (const Component& c : m.components) {
      double previous = 0.0;
      for (const Strip& s : c.strips) {
        EXPECT_GT(s.span_station, previous) << Label(o);
        previous = s.span_station;
        EXPECT_NEAR(s.span_station, DistanceFromAxis(o, QuarterChord(s)), 1e-12) << Label(o);
        // Precone lifts the pitch axis towards +axis: r sin(precone) above the hub plane.
        const double r = s.span_station / std::cos(o.precone);
        EXPECT_NEAR((QuarterChord(s) - o.hub_body).dot(o.axis_body), r * std::sin(o.precone), 1e-12);
      }
      // The root and tip stations at r/R 0.2 and 1 along the pitch axis.
      EXPECT_GT(c.strips.front().span_station, 0.2 * o.radius * std::cos(o.precone));
      EXPECT_LT(c.strips.back().span_station, o.radius * std::cos(o.precone));
    }
  }
}

TEST(RotorBuilder, TheClockwiseRotorIsTheMirrorImageOfTheAnticlockwiseOne) {
  for (bool thin : {false, true}) {
    const Mesh ccw = BuildRotor(ThreeBladedRotor(RotorDirection::kCcw, thin));
    const Mesh cw = BuildRotor(ThreeBladedRotor(RotorDirection::kCw, thin));
    ASSERT_EQ(ccw.NodeCount(), cw.NodeCount());
    // Node for node within a blade the two differ in order (WingBuilder orders stations by
    // increasing y), so compare the sets: every cw node has a ccw node at its mirror image.
    for (const Vec3& x : cw.nodes_body) {
      const Vec3 mirrored(x.x(), -x.y(), x.z());
      double nearest = 1e300;
      for (const Vec3& y : ccw.nodes_body) nearest = std::min(nearest, (y - mirrored).norm());
      EXPECT_LT(nearest, 1e-12);
    }
  }
}

TEST(RotorBuilder, LocalAxesGoToBodyAxesByTheSmallestRotationThatCarriesZOntoTheAxis) {
  RotorOptions o;
  EXPECT_EQ(o.LocalToBody(), Mat3::Identity());
  o.axis_body = -Vec3::UnitZ();
  EXPECT_LT((o.LocalToBody() - Vec3(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix()).norm(), 1e-15);
  // A propeller pointing forward (-x): local x turns to body z, y stays.
  o.axis_body = -Vec3::UnitX();
  EXPECT_LT((o.LocalToBody() * Vec3::UnitX() - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((o.LocalToBody() * Vec3::UnitY() - Vec3::UnitY()).norm(), 1e-15);
  o.axis_body = Vec3(1.0, 2.0, -2.0) / 3.0;
  const Mat3 l = o.LocalToBody();
  EXPECT_LT((l * Vec3::UnitZ() - o.axis_body).norm(), 1e-15);
  EXPECT_LT((l.transpose() * l - Mat3::Identity()).norm(), 1e-15);
  EXPECT_NEAR(l.determinant(), 1.0, 1e-15);
  // Blade 0's pitch axis: along L y_l (ccw), L (-y_l) (cw), tilted by the precone towards +axis.
  for (RotorDirection d : {RotorDirection::kCcw, RotorDirection::kCw}) {
    const RotorOptions t = TiltedRotor(d, false);
    const Mesh m = BuildRotor(t);
    const Vec3 along = (QuarterChord(m.components[0].strips.back()) - t.hub_body).normalized();
    const double side = d == RotorDirection::kCcw ? 1.0 : -1.0;
    const Vec3 expected = std::cos(t.precone) * side * (t.LocalToBody() * Vec3::UnitY()) +
                          std::sin(t.precone) * t.axis_body;
    EXPECT_LT((along - expected).norm(), 1e-12) << Label(t);
  }
}

TEST(RotorBuilder, ImpliesDiskAreaTipSpeedAndMeanChord) {
  const RotorOptions o = ThreeBladedRotor(RotorDirection::kCw, false);
  EXPECT_DOUBLE_EQ(o.DiskArea(), kPi * 4.0);
  EXPECT_DOUBLE_EQ(o.TipSpeed(), 60.0);
  EXPECT_DOUBLE_EQ(o.MeanChord(), 0.15);
  EXPECT_DOUBLE_EQ(o.Pitch(0.75), o.collective);
  EXPECT_DOUBLE_EQ(o.Pitch(1.0) - o.Pitch(0.0), o.twist);
  EXPECT_EQ(o.SignedOmega(), -30.0);
  EXPECT_EQ(o.Frame().omega, -30.0);
}

TEST(RotorBuilder, OneBladeWithNoCutoutIsBuilt) {
  RotorOptions o = ThreeBladedRotor(RotorDirection::kCcw, false);
  o.blades = 1;
  o.root_cutout = 0.0;
  const Mesh m = BuildRotor(o);
  ASSERT_EQ(m.components.size(), 1u);
  EXPECT_NO_THROW(CheckMesh(m));
}

TEST(RotorBuilder, IsValidNamesTheField) {
  struct Bad {
    void (*edit)(RotorOptions*);
    std::string message;
  };
  const Bad bad[] = {
      {[](RotorOptions* o) { o->blades = 0; }, "blades must be at least 1, got 0"},
      {[](RotorOptions* o) { o->radius = -1.0; }, "radius must be positive and finite, got -1"},
      {[](RotorOptions* o) { o->root_cutout = 1.0; },
       "root_cutout must be in [0, 1) (r / R of the blade root), got 1"},
      {[](RotorOptions* o) { o->tip_chord = 0.0; }, "tip_chord must be positive and finite, got 0"},
      {[](RotorOptions* o) { o->twist = -3.0; },
       "collective and twist: the pitch at r/R = 0.2 is 1.78963 rad; it must be within "
       "(-pi/2, pi/2) rad"},
      {[](RotorOptions* o) { o->axis_body = Vec3(0.0, 0.0, 2.0); },
       "axis_body must be a unit vector, got one of length 2"},
      {[](RotorOptions* o) { o->omega = -1.0; },
       "omega must be >= 0 and finite (its sign is the direction), got -1"},
      {[](RotorOptions* o) { o->spanwise_intervals = 0; },
       "spanwise_intervals must be at least 1, got 0"},
      {[](RotorOptions* o) { o->airfoil = Airfoil::FlatPlate(8); },
       "airfoil ('flat') encloses no area (a zero-thickness section); only a thin wing "
       "(thin = true) can be built on it"},
  };
  for (const Bad& b : bad) {
    RotorOptions o = ThreeBladedRotor(RotorDirection::kCcw, false);
    std::string error;
    ASSERT_TRUE(o.IsValid(&error)) << error;
    b.edit(&o);
    EXPECT_FALSE(o.IsValid(&error));
    EXPECT_EQ(error, b.message);
    EXPECT_THROW(BuildRotor(o), std::invalid_argument);
  }
}

}  // namespace
}  // namespace upanel
