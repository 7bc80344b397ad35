#include "solver/case_io/rotor_reader.h"

#include <cmath>
#include <string>

namespace upanel::case_reading {

namespace {

// A direction given within this of unit length is kept as written, so that the unit axis a
// resolved case writes loads back bit for bit (normalising it again could move its last bit).
constexpr double kUnitAxisTolerance = 1e-14;

const char kChord[] = "a number > 0 [m]";

}  // namespace

CaseRotor ReadRotor(const Loader& L, const CaseNode& n) {
  n.RequireMap("a map of rotor settings");
  n.CheckKeys({"name", "blades", "radius", "root_cutout", "chord", "root_chord", "tip_chord",
               "airfoil", "collective_deg", "twist_deg", "precone_deg", "hub", "axis", "rpm",
               "omega", "direction", "thin", "chordwise_panels", "spanwise_panels",
               "chordwise_spacing", "spanwise_spacing"});
  CaseRotor r;
  if (n.Has("name")) r.name = ReadName(n["name"]);
  // Read first: whether a flat section is allowed depends on it.
  r.thin = n.BoolOr("thin", false);
  r.blades = n["blades"].Integer("an integer >= 1", [](int v) { return v >= 1; });
  r.radius = n["radius"].Number("a number > 0 [m]", Positive);
  r.root_cutout = n.NumberOr("root_cutout", r.root_cutout,
                             "a number in [0, 1) (r/R of the blade root)",
                             [](double v) { return v >= 0.0 && v < 1.0; });

  const bool has_chord = n.Has("chord");
  if (has_chord) {
    for (const char* key : {"root_chord", "tip_chord"}) {
      if (n.Has(key)) n[key].Fail("either chord or root_chord and tip_chord", "both");
    }
    r.root_chord = r.tip_chord = n["chord"].Number(kChord, Positive);
  } else if (n.Has("root_chord") || n.Has("tip_chord")) {
    r.root_chord = n["root_chord"].Number(kChord, Positive);
    r.tip_chord = n["tip_chord"].Number(kChord, Positive);
  } else {
    n["chord"].Fail(std::string(kChord) + " (or root_chord and tip_chord for a tapered blade)");
  }

  if (!n.Has("airfoil")) n["airfoil"].Fail(kAirfoil3D);
  r.airfoil = L.ReadLiftingAirfoil(n["airfoil"], r.thin, "blade");
  r.collective_deg = n.NumberOr("collective_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  r.twist_deg = n.NumberOr("twist_deg", 0.0, "a number [deg]");
  r.precone_deg = n.NumberOr("precone_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  r.hub = n.Vector3Or("hub", Vec3::Zero(), kVector3);
  if (n.Has("axis")) {
    const CaseNode a = n["axis"];
    const Vec3 axis = a.Vector3(kVector3);
    const double length = axis.stableNorm();
    if (!(length > 0.0)) {
      a.Fail("a nonzero direction [x, y, z] (the rotation axis)", "a vector of length 0");
    }
    r.axis = std::abs(length - 1.0) <= kUnitAxisTolerance ? axis : Vec3(axis / length);
  }

  const bool has_rpm = n.Has("rpm"), has_omega = n.Has("omega");
  if (has_rpm && has_omega) n["omega"].Fail("rpm or omega, not both", "both");
  if (!has_rpm && !has_omega) n.Fail("rpm or omega [rad/s] (the rotation rate)", "neither");
  if (has_rpm) {
    r.from_rpm = true;
    r.rpm = n["rpm"].Number("a number > 0 [rev/min]", Positive);
    r.omega = r.rpm * 2.0 * kPi / 60.0;
  } else {
    r.omega = n["omega"].Number("a number > 0 [rad/s]", Positive);
  }
  if (n.Has("direction")) {
    const CaseNode d = n["direction"];
    const std::string s = d.IsScalar() ? d.yaml().Scalar() : "";
    if (s == "ccw") {
      r.direction = RotorDirection::kCcw;
    } else if (s == "cw") {
      r.direction = RotorDirection::kCw;
    } else {
      d.Fail("ccw or cw (seen looking down the axis from its + side; ccw is right-handed "
             "about it)");
    }
  }
  r.chordwise_panels = n.IntegerOr("chordwise_panels", r.chordwise_panels, "an integer >= 2",
                                   [](int v) { return v >= 2; });
  r.spanwise_panels = n.IntegerOr("spanwise_panels", r.spanwise_panels, "an integer >= 1",
                                  [](int v) { return v >= 1; });
  r.chordwise_spacing = ReadSpacing(n["chordwise_spacing"], r.chordwise_spacing);
  r.spanwise_spacing = ReadSpacing(n["spanwise_spacing"], r.spanwise_spacing);
  return r;
}

RotorOptions ToRotorOptions(const CaseRotor& r) {
  RotorOptions o;
  o.name = r.name;
  o.blades = r.blades;
  o.radius = r.radius;
  o.root_cutout = r.root_cutout;
  o.root_chord = r.root_chord;
  o.tip_chord = r.tip_chord;
  o.collective = r.collective_deg * kDeg;
  o.twist = r.twist_deg * kDeg;
  o.precone = r.precone_deg * kDeg;
  o.hub_body = r.hub;
  o.axis_body = r.axis;
  o.omega = r.omega;
  o.direction = r.direction;
  o.chordwise_intervals = r.chordwise_panels;
  o.spanwise_intervals = r.spanwise_panels;
  o.chordwise_spacing = r.chordwise_spacing;
  o.spanwise_spacing = r.spanwise_spacing;
  o.thin = r.thin;
  return o;
}

Mesh RotorMesh(const Loader& L, const CaseRotor& r, const CaseNode& at) {
  RotorOptions o = ToRotorOptions(r);
  o.airfoil = L.MakeAirfoil(r.airfoil, r.chordwise_panels, r.chordwise_spacing, at["airfoil"]);
  std::string error;
  if (!o.IsValid(&error)) at.Fail("a rotor the builder accepts", error);
  return BuildRotor(o);
}

}  // namespace upanel::case_reading
