#include "solver/case_io/wing_reader.h"

#include <Eigen/Geometry>

#include "solver/geometry/wing_builder.h"

namespace upanel::case_reading {

CaseWing ReadWing(const Loader& L, const CaseNode& n) {
  n.RequireMap("a map of wing settings");
  n.CheckKeys({"name", "airfoil", "span", "root_chord", "taper", "sweep_deg", "dihedral_deg",
               "twist_deg", "incidence_deg", "position", "mirror", "thin", "chordwise_panels",
               "spanwise_panels", "chordwise_spacing", "spanwise_spacing", "sections"});
  CaseWing w;
  if (n.Has("name")) w.name = ReadName(n["name"]);
  // Read first: whether a flat section and a pointed tip are allowed depends on it.
  w.thin = n.BoolOr("thin", false);
  auto read_airfoil = [&](const CaseNode& at) { return L.ReadLiftingAirfoil(at, w.thin, "wing"); };
  const bool has_airfoil = n.Has("airfoil");
  if (has_airfoil) w.airfoil = read_airfoil(n["airfoil"]);
  // A pointed tip: a chord or taper of 0, for thin wings only.
  const std::string chord_expected =
      w.thin ? "a number >= 0 (0: a pointed tip)" : "a number > 0 (0, a pointed tip, needs thin: true)";
  const auto chord_ok = w.thin ? NonNegative : Positive;
  w.use_sections = n.Has("sections");
  if (w.use_sections) {
    for (const char* key : {"span", "root_chord", "taper", "sweep_deg", "dihedral_deg", "twist_deg"}) {
      if (n.Has(key)) {
        n[key].Fail("either sections or the planform keys (span, root_chord, taper, sweep_deg, "
                    "dihedral_deg, twist_deg)",
                    "both");
      }
    }
    const CaseNode list = n["sections"];
    const std::string expected = "a list of at least 2 sections {le, chord, twist_deg, airfoil}";
    if (!list.IsList() || list.size() < 2) list.Fail(expected);
    for (int i = 0; i < list.size(); ++i) {
      const CaseNode s = list[i];
      s.RequireMap("a map {le, chord, twist_deg, airfoil}");
      s.CheckKeys({"le", "chord", "twist_deg", "airfoil"});
      CaseWingSection sec;
      sec.leading_edge = s["le"].Vector3(kVector3);
      sec.chord = s["chord"].Number(chord_expected, chord_ok);
      sec.twist_deg = s.NumberOr("twist_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
      if (s.Has("airfoil")) {
        sec.airfoil = read_airfoil(s["airfoil"]);
      } else if (has_airfoil) {
        sec.airfoil = w.airfoil;
      } else {
        s["airfoil"].Fail("an airfoil (" + std::string(kAirfoil3D) +
                          ") here or for the whole wing");
      }
      w.sections.push_back(sec);
    }
  } else {
    if (!has_airfoil) n["airfoil"].Fail(kAirfoil3D);
    w.span = n["span"].Number(kPositive, Positive);
    w.root_chord = n["root_chord"].Number(kPositive, Positive);
    w.taper = n.NumberOr("taper", 1.0, chord_expected, chord_ok);
    w.sweep_deg = n.NumberOr("sweep_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
    w.dihedral_deg = n.NumberOr("dihedral_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
    w.twist_deg = n.NumberOr("twist_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  }
  w.incidence_deg = n.NumberOr("incidence_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  w.position = n.Vector3Or("position", Vec3::Zero(), kVector3);
  w.mirror = n.BoolOr("mirror", true);
  if (w.mirror && w.position.y() != 0.0) {
    n["position"].Fail("y = 0 for a mirrored wing (its root lies on the symmetry plane)");
  }
  if (w.mirror && w.use_sections && w.sections.front().leading_edge.y() != 0.0) {
    n["sections"][0]["le"].Fail("y = 0 for the root section of a mirrored wing");
  }
  w.chordwise_panels = n.IntegerOr("chordwise_panels", 12, "an integer >= 2",
                                   [](int v) { return v >= 2; });
  w.spanwise_panels = n.IntegerOr("spanwise_panels", 10, "an integer >= 1",
                                  [](int v) { return v >= 1; });
  w.chordwise_spacing = ReadSpacing(n["chordwise_spacing"], Spacing::kCosine);
  w.spanwise_spacing = ReadSpacing(n["spanwise_spacing"], Spacing::kUniform);
  return w;
}

Mesh WingMesh(const Loader& L, const CaseWing& w, const CaseNode& at) {
  WingOptions o;
  if (w.use_sections) {
    o.name = w.name;
    o.mirror = w.mirror;
    o.thin = w.thin;
    for (size_t i = 0; i < w.sections.size(); ++i) {
      const CaseWingSection& s = w.sections[i];
      WingSection sec;
      sec.leading_edge_body = s.leading_edge + w.position;
      sec.chord = s.chord;
      sec.twist = s.twist_deg * kDeg;
      sec.airfoil = L.MakeAirfoil(s.airfoil, w.chordwise_panels, w.chordwise_spacing,
                                  at["sections"][static_cast<int>(i)]["airfoil"]);
      o.sections.push_back(sec);
    }
  } else {
    WingPlanform p;
    p.name = w.name;
    p.span = w.span;
    p.root_chord = w.root_chord;
    p.taper_ratio = w.taper;
    p.le_sweep = w.sweep_deg * kDeg;
    p.dihedral = w.dihedral_deg * kDeg;
    p.tip_twist = w.twist_deg * kDeg;
    p.airfoil = L.MakeAirfoil(w.airfoil, w.chordwise_panels, w.chordwise_spacing, at["airfoil"]);
    p.root_leading_edge_body = w.position;
    p.mirror = w.mirror;
    p.thin = w.thin;
    std::string error;
    if (!p.IsValid(&error)) at.Fail("a wing planform the builder accepts", error);
    o = p.ToWingOptions();
  }
  o.chordwise_intervals = w.chordwise_panels;
  o.spanwise_intervals = {w.spanwise_panels};
  o.chordwise_spacing = w.chordwise_spacing;
  o.spanwise_spacing = w.spanwise_spacing;
  Mesh mesh;
  try {
    mesh = WingBuilder(o).Build();
  } catch (const std::exception& e) {
    at.Fail("a wing the builder accepts", e.what());
  }
  if (w.incidence_deg != 0.0) {
    const Vec3 root_le = o.sections.front().leading_edge_body;
    const Vec3 pivot = root_le + Vec3(0.25 * o.sections.front().chord, 0.0, 0.0);
    const Mat3 rotation = Eigen::AngleAxisd(w.incidence_deg * kDeg, Vec3::UnitY()).toRotationMatrix();
    mesh.Transform(rotation, pivot, Vec3::Zero());
  }
  return mesh;
}

}  // namespace upanel::case_reading
