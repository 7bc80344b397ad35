#include "solver/case_io/wing_reader.h"

#include <cmath>

#include <Eigen/Geometry>

#include "solver/geometry/separation_line.h"
#include "solver/geometry/wing_builder.h"

namespace upanel::case_reading {

namespace {

// planform: tapered (the default: span, root_chord, taper, sweep_deg) | delta.
bool ReadPlanformIsDelta(const CaseNode& n) {
  const std::string kind = n.String("tapered or delta");
  if (kind != "tapered" && kind != "delta") n.Fail("tapered or delta");
  return kind == "delta";
}

// A delta: root_chord and exactly one of aspect_ratio (b^2 / S = 2 b / c_r) or le_sweep_deg
// (tan = 4 / AR), resolved into the tapered keys (taper 0, a pointed tip), so that the resolved
// case writes them. Thin (a sheet) or thick (a closed section, e.g. a bevelled plate, its tips
// single nodes).
void ReadDeltaPlanform(const CaseNode& n, CaseWing* w) {
  for (const char* key : {"span", "taper", "sweep_deg", "sections"}) {
    if (n.Has(key)) n[key].Fail("no " + std::string(key) + " with planform: delta (aspect_ratio or "
                                "le_sweep_deg and root_chord give it)", "one");
  }
  if (n.Has("aspect_ratio") == n.Has("le_sweep_deg")) {
    n["aspect_ratio"].Fail("exactly one of aspect_ratio or le_sweep_deg for planform: delta",
                           n.Has("aspect_ratio") ? "both" : "neither");
  }
  w->root_chord = n["root_chord"].Number(kPositive, Positive);
  double aspect_ratio = 0.0;
  if (n.Has("aspect_ratio")) {
    aspect_ratio = n["aspect_ratio"].Number("a number in (0, 100]",
                                            [](double v) { return v > 0.0 && v <= 100.0; });
  } else {
    const double sweep_deg = n["le_sweep_deg"].Number(
        "a number of degrees in (0, 89)", [](double v) { return v > 0.0 && v < 89.0; });
    aspect_ratio = 4.0 / std::tan(sweep_deg * kDeg);
  }
  // Mirrored: b tip to tip; a half wing (mirror false) is the starboard half, root to tip.
  w->span = (w->mirror ? 0.5 : 0.25) * aspect_ratio * w->root_chord;
  w->taper = 0.0;
  w->sweep_deg = std::atan(4.0 / aspect_ratio) / kDeg;
  w->dihedral_deg = n.NumberOr("dihedral_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  w->twist_deg = n.NumberOr("twist_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
}

// shedding: a list of trailing_edge (required) and leading_edge; true when leading_edge is in it.
bool ReadShedding(const CaseNode& n) {
  const std::string expected = "a list of edges from trailing_edge, leading_edge (trailing_edge first)";
  if (!n.IsList() || n.size() < 1) n.Fail(expected);
  bool te = false, le = false;
  for (int i = 0; i < n.size(); ++i) {
    const std::string edge = n[i].String("trailing_edge or leading_edge");
    bool* seen = edge == "trailing_edge" ? &te : edge == "leading_edge" ? &le : nullptr;
    if (seen == nullptr) n[i].Fail("trailing_edge or leading_edge");
    if (*seen) n[i].Fail("each edge once", "a repeat");
    *seen = true;
  }
  if (!te) n.Fail("trailing_edge in the list (a lifting wing always sheds from its trailing edge)");
  return le;
}

}  // namespace

CaseWing ReadWing(const Loader& L, const CaseNode& n) {
  n.RequireMap("a map of wing settings");
  n.CheckKeys({"name", "airfoil", "span", "root_chord", "taper", "sweep_deg", "dihedral_deg",
               "twist_deg", "incidence_deg", "position", "mirror", "thin", "chordwise_panels",
               "spanwise_panels", "chordwise_spacing", "spanwise_spacing", "sections", "planform",
               "aspect_ratio", "le_sweep_deg", "shedding", "separation_lines", "joined_to"});
  CaseWing w;
  if (n.Has("name")) w.name = ReadName(n["name"]);
  // Read first: whether a flat section and a pointed tip are allowed depends on it.
  w.thin = n.BoolOr("thin", false);
  w.mirror = n.BoolOr("mirror", true);  // a delta's span depends on it
  auto read_airfoil = [&](const CaseNode& at) { return L.ReadLiftingAirfoil(at, w.thin, "wing"); };
  const bool has_airfoil = n.Has("airfoil");
  if (has_airfoil) w.airfoil = read_airfoil(n["airfoil"]);
  // A pointed tip: a chord or taper of 0.
  const std::string chord_expected = "a number >= 0 (0: a pointed tip)";
  const auto chord_ok = NonNegative;
  w.use_sections = n.Has("sections");
  const bool delta = n.Has("planform") && ReadPlanformIsDelta(n["planform"]);
  if (delta) {
    ReadDeltaPlanform(n, &w);
  } else if (n.Has("aspect_ratio") || n.Has("le_sweep_deg")) {
    n[n.Has("aspect_ratio") ? "aspect_ratio" : "le_sweep_deg"].Fail(
        "no aspect_ratio or le_sweep_deg unless planform: delta (use span and sweep_deg)", "one");
  }
  if (delta) {
    if (!has_airfoil) n["airfoil"].Fail(kAirfoil3D);
  } else if (w.use_sections) {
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
  if (n.Has("shedding")) w.shed_leading_edge = ReadShedding(n["shedding"]);
  if (n.Has("separation_lines")) {
    const CaseNode lines = n["separation_lines"];
    const std::string expected = "a list of polylines, each a list of at least two points [x, y, z] [m]";
    if (!lines.IsList()) lines.Fail(expected);
    for (int i = 0; i < lines.size(); ++i) {
      const CaseNode line = lines[i];
      if (!line.IsList() || line.size() < 2) line.Fail(expected);
      std::vector<Vec3> points;
      for (int k = 0; k < line.size(); ++k) points.push_back(line[k].Vector3("a point [x, y, z] [m]"));
      w.separation_lines.push_back(std::move(points));
    }
  }
  if (n.Has("joined_to")) w.joined_to = ReadName(n["joined_to"]);
  return w;
}

WingOptions CaseWingOptions(const Loader& L, const CaseWing& w, const CaseNode& at) {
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
  o.shed_leading_edge = w.shed_leading_edge;
  o.incidence = w.incidence_deg * kDeg;
  return o;
}

Mesh WingMesh(const Loader& L, const CaseWing& w, const CaseNode& at) {
  const WingOptions o = CaseWingOptions(L, w, at);
  Mesh mesh;
  try {
    mesh = WingBuilder(o).Build();
  } catch (const std::exception& e) {
    at.Fail("a wing the builder accepts", e.what());
  }
  for (size_t i = 0; i < w.separation_lines.size(); ++i) {
    const CaseNode line = at["separation_lines"][static_cast<int>(i)];
    try {
      mesh.shedding_lines.push_back(TraceSeparationLine(mesh, 0, w.separation_lines[i],
                                                        w.name + ".sep" + std::to_string(i)));
    } catch (const SeparationLineError& e) {
      (e.point() >= 0 ? line[e.point()] : line).Fail(e.expected(), e.got());
    }
  }
  return mesh;
}

}  // namespace upanel::case_reading
