#include "solver/case_io/case_file.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/case_io/body_reader.h"
#include "solver/case_io/case_limits.h"
#include "solver/case_io/case_loader.h"
#include "solver/case_io/case_node.h"
#include "solver/case_io/csv_row.h"
#include "solver/case_io/fuselage_reader.h"
#include "solver/case_io/mesh_file_reader.h"
#include "solver/case_io/resource_estimate.h"
#include "solver/case_io/rotor_reader.h"
#include "solver/case_io/sweep_reader.h"
#include "solver/case_io/transpiration_reader.h"
#include "solver/case_io/wing_reader.h"
#include "solver/geometry/mesh_check.h"
#include "solver/two_d/body_2d.h"

// The case-file schema. Lengths in m, times in s, angles in degrees (keys say so: *_deg),
// rates in deg/s, omega in rad/s. "derived" means 0 or absent lets the solver choose and the
// resolved case.yaml records its choice.
//
// name: [A-Za-z0-9_-]+ (required)            mode: 3d (default) | 2d
// 3-D
//   geometry: a list; each entry one of
//     - wing: name (wing), airfoil (nacaXXXX | {file: PATH} | flat), thin (false), and either
//             the planform keys span, root_chord (required), taper (1), sweep_deg,
//             dihedral_deg, twist_deg (0)
//             or sections: [{le: [x, y, z], chord, twist_deg (0), airfoil (the wing's)}, ...];
//             incidence_deg (0), position [0, 0, 0], mirror (true), chordwise_panels (12),
//             spanwise_panels (10), chordwise_spacing (cosine), spanwise_spacing (uniform).
//             thin: true builds the mean surface as a zero-thickness sheet (the NACA mean line,
//             the mean of a file's two surfaces, or the flat plate `flat`, which only a thin wing
//             accepts); airfoil {bevelled_plate: {thickness, bevel}} is a flat plate with
//             sharp bevelled edges (Airfoil::BevelledPlate). A wing may come to a point at a tip:
//             taper 0, or a chord of 0 for the first or last section (the last when mirror).
//             planform: tapered (default) | delta: a delta from root_chord and one of
//             aspect_ratio or le_sweep_deg (tan = 4 / AR; apex at position), written resolved as
//             span, taper 0 and sweep_deg. shedding ([trailing_edge]): add leading_edge for a
//             leading-edge sheet (separation at a sharp LE: a thin wing's, or a bevelled plate's).
//             separation_lines ([]): polylines [[x, y, z], ...] [m, body axes] of points on the
//             wing's nodes, each shedding a sheet from the panel edges between them (a thin
//             wing's free edges, or edges between two panels of a thick one), <name>.sep<N>.
//             joined_to (none): the fuselage the wing meets (see fuselage).
//     - body: name (body), exactly one of profile: [[x, r], ...] | ellipsoid: {a, b} |
//             sphere: {radius}; position [0, 0, 0], axial_panels (24), circumferential_panels (24)
//     - rotor: name (rotor), blades, radius (required), root_cutout (0.2, r/R in [0, 1)), chord
//             or root_chord and tip_chord (required; linear in r from the cutout to the tip),
//             airfoil (as a wing's, required), thin (false), collective_deg (0: the pitch at
//             r/R = 0.75), twist_deg (0: tip minus root, linear), precone_deg (0: towards
//             +axis), hub ([0, 0, 0]), axis ([0, 0, 1], normalised), exactly one of rpm or
//             omega [rad/s] (> 0), direction (ccw: right-handed about the axis | cw),
//             chordwise_panels (12), spanwise_panels (10, per blade), chordwise_spacing and
//             spanwise_spacing (cosine). Components <name>.blade1 .. <name>.bladeB; the frames
//             and conventions are solver/geometry/rotor_builder.h's.
//     - fuselage: name (fuselage), sections: [{x, width, height, z (0), exponent (2: an
//             ellipse; a superellipse |y/a|^e + |z/b|^e = 1)}, ...] (at least 2, x increasing;
//             monotone cubic between), nose ({shape: pointed, length} required unless flat:
//             pointed | rounded | flat), base ({shape: flat}; a flat base may add shed: true
//             (false): a wake from its rim into the region behind it, open through the base;
//             lines <name>.base_starboard and .base_port, solver/geometry/fuselage.h),
//             position ([0, 0, 0], y = 0), axial_panels (24), circumferential_panels (24, even),
//             disc_rings (3: of a flat end). A flat nose or base is the face "nose" or "base"
//             (transpiration). Wings with
//             joined_to: <fuselage name>, listed right after it, are cut at its side and share
//             its nodes (solver/geometry/junction_builder.h): mirrored, thick, no LE shedding.
//     - mesh: {file: PATH}: a Gmsh .msh file (4.1 or 2.2, ASCII or binary) whose physical
//             groups name its components (surfaces), their faces ("<component>.<face>") and
//             shedding lines (curves; solver/case_io/msh_reader.h); `upanel mesh` writes one.
//   transpiration: [{name (patchN), component, face (a named face) | box: {min, max} (the
//             component's panels with centroids inside, body axes), velocity_ratio (of
//             motion.speed) | normal_velocity [m/s]; outward positive: an inlet < 0}, ...]
//   motion: speed (0), alpha_deg, beta_deg (0), pivot, freestream ([0, 0, 0]),
//           heave: {amplitude [m], reduced_frequency | omega, phase_deg},
//           pitch: {mean_deg, amplitude_deg, reduced_frequency | omega, phase_deg},
//           rotation: {rates_deg_s: [p, q, r]} | {rpm, axis (z)}, coning: {rate_deg_s, about
//           (body_x: a roll about the body x axis | wind: about the flight path through the
//           pivot, alpha and beta kept)},
//           table: PATH (replaces speed, angles and every law)
//   reference: area, chord, span, speed (derived), point ([0, 0, 0]); with a rotor, what is not
//              given comes from the first rotor: area pi R^2, chord the blade's mean chord,
//              span R, speed omega R, point the hub
//   simulation: steps (required), time_step (derived), wake: {rollup (true), max_rows (0),
//               core_radius (derived), core_growth_viscosity (0 [m^2/s]: the cores grow as
//               rc^2 = rc0^2 + 4 x 1.25643 x nu_t x age), newest_row_fraction (0.5, in (0, 1]: where a step's
//               shed vorticity is lumped once solved, as a fraction of the step's travel),
//               solver (tree: Barnes-Hut, solver/influence, the default | direct: pairwise sums),
//               accuracy (0.2, in (0, 1): the tree's opening angle), far_wake (auto: a
//               momentum-theory vortex cylinder under a hovering rotor's wake | off),
//               max_revolutions (0: no limit; a rotor's rows kept), surface_standoff (0.5:
//               the free wake's near-surface treatment, 0 off), separation_standoff (0.5,
//               > 0: the same on a thin wing that sheds from a separation line), potential_rows (1: a thick
//               body feels another's wake by potential in its newest row, older rows by
//               velocity; 0: all by potential), own_potential_chords (10: its own wake by
//               potential to this many reference chords of travel, by velocity beyond),
//               junction_potential_points (3: a fuselage under joined wings feels the frozen
//               wake's potential as the mean over n x n points of each panel; 1: its centroid)},
//               far_field_factor (5),
//               max_node_step_chords (1), compressibility (none | prandtl_glauert: each
//               panel's Cp over sqrt(1 - M^2) on its onset Mach number), speed_of_sound (340.29
//               [m/s]), checkpoint_every (0: none; steps between the
//               run's OUT/checkpoint, which `upanel run --resume OUT` continues from)
//   outputs: sections (false), chordwise_stations ([], span stations [m]: the nearest strip of
//            any component, Cp on the reference speed), spanwise_stations ([], body x [m]:
//            each wing's Cp on both sides across the span there, spanwise.csv), rotor_stations ([], r/R of each rotor's
//            own radius, each in [root_cutout, 1] of every rotor: every blade's Cp on the local
//            section speed, linear between strips; rotor_chordwise.csv), sections_every (0),
//            view (iso: iso|top|front|side), camera ([] or 6/9/10 numbers: position, focal point,
//            up, angle_deg), image_size ([1024, 768]) -- the last three for the frames of
//            `upanel run --images`; probes ([]: a list of points [x, y, z] fixed in the body, or
//            {frame: body | inertial, points: [[x, y, z], ...]}; 3-D: probes.csv, the velocity,
//            potential and Cp at each every step); fields ([]: each {name, frame: body |
//            inertial, and one of plane: {origin, normal, size: [w, h], resolution: [nx, ny]},
//            box: {min, max, resolution: [nx, ny, nz]}, line: {from, to, points}}; VTK image data
//            in vtk/run_fields.pvd), fields_every (0: the last step only)
// 2-D
//   geometry: {airfoil (required), panels (100, even), chord (1)}
//   motion: speed (1), alpha_deg (0), pivot_x (0.25; also accepted inside pitch), heave, pitch
//   reference: point_x (0.25)
//   simulation: steps (required), time_step (derived), wake: {rollup (true), core_radius},
//               checkpoint_every (0)
// Paths are relative to the case file's folder. A reduced frequency k gives omega = 2 k V / c
// with V the flight speed and c reference.chord, else the first wing's root chord (3-D) or the
// chord (2-D).

namespace upanel {

namespace fs = std::filesystem;

namespace {

using namespace case_reading;

// --- overrides ------------------------------------------------------------------------------

// Puts `value` at `path` in the tree, creating maps on the way; list entries must exist.
void SetAt(YAML::Node node, const std::vector<std::string>& path, size_t i,
           const YAML::Node& value, const CaseSource& source) {
  const std::string& part = path[i];
  const bool last = i + 1 == path.size();
  std::vector<std::string> here(path.begin(), path.begin() + i + 1);
  auto fail = [&](const std::string& expected, const std::string& got) {
    const CaseNode at(YAML::Node(), here, here, YAML::Mark::null_mark(), &source);
    at.Fail(expected, got);
  };
  if (node.IsSequence()) {
    long long index = -1;
    if (!ParseInteger(part, &index) || index < 0 || index >= static_cast<long long>(node.size())) {
      const std::string n = std::to_string(node.size());
      fail("a list index from 0 to " + std::to_string(node.size() - 1) + " (the list has " + n +
               (node.size() == 1 ? " entry)" : " entries)"),
           "'" + part + "'");
    }
    if (last) {
      node[static_cast<size_t>(index)] = value;
    } else {
      SetAt(node[static_cast<size_t>(index)], path, i + 1, value, source);
    }
    return;
  }
  if (node.IsScalar()) {
    std::vector<std::string> parent(path.begin(), path.begin() + i);
    const CaseNode at(node, parent, parent, YAML::Mark::null_mark(), &source);
    at.Fail("a map or a list to set '" + part + "' in", at.Describe());
  }
  if (!node.IsMap()) node = YAML::Node(YAML::NodeType::Map);
  if (last) {
    node[part] = value;
    return;
  }
  if (!node[part].IsDefined() || node[part].IsNull()) node[part] = YAML::Node(YAML::NodeType::Map);
  SetAt(node[part], path, i + 1, value, source);
}

void ApplyOverride(YAML::Node root, const std::string& text, CaseSource* source) {
  const std::string label = "--set " + text;
  const size_t eq = text.find('=');
  std::vector<std::string> path;
  if (eq != std::string::npos) {
    std::stringstream ss(text.substr(0, eq));
    std::string part;
    while (std::getline(ss, part, '.')) path.push_back(part);
  }
  bool ok = eq != std::string::npos && !path.empty() && text[eq - 1] != '.';
  for (const std::string& p : path) ok = ok && !p.empty();
  if (!ok) throw CaseError(label + ": expected key.path=value, got '" + text + "'");
  source->overrides.push_back({path, label});
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw CaseError(label + ": expected a YAML value after '=', got a syntax error: " + e.msg);
  }
  if (!root.IsMap()) return;  // the root check reports it
  SetAt(root, path, 0, value, *source);
}

// --- motion ---------------------------------------------------------------------------------

// A heave or pitch law; the frequency stays unresolved (omega = 0 when k is given) until the
// reference chord is known.
CaseOscillation ReadOscillation(const CaseNode& n, bool pitch, bool allow_pivot_x) {
  n.RequireMap(pitch ? "a map {mean_deg, amplitude_deg, reduced_frequency or omega, phase_deg}"
                     : "a map {amplitude, reduced_frequency or omega, phase_deg}");
  std::vector<std::string> keys = {"reduced_frequency", "omega", "phase_deg"};
  if (pitch) {
    keys.insert(keys.begin(), {"mean_deg", "amplitude_deg"});
  } else {
    keys.insert(keys.begin(), "amplitude");
  }
  if (allow_pivot_x) keys.push_back("pivot_x");
  n.CheckKeys(keys);
  CaseOscillation o;
  o.present = true;
  if (pitch) {
    o.mean = n.NumberOr("mean_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
    o.amplitude = n.NumberOr("amplitude_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  } else {
    o.amplitude = n.NumberOr("amplitude", 0.0, "a number [m]");
  }
  const bool has_k = n.Has("reduced_frequency"), has_omega = n.Has("omega");
  if (has_k && has_omega) n["omega"].Fail("reduced_frequency or omega, not both", "both");
  if (has_k) {
    o.from_reduced_frequency = true;
    o.reduced_frequency = n["reduced_frequency"].Number(kPositive, Positive);
  } else if (has_omega) {
    o.omega = n["omega"].Number("a number > 0 [rad/s]", Positive);
  } else if (o.amplitude != 0.0) {
    n.Fail("reduced_frequency or omega with a nonzero amplitude", "neither");
  }
  o.phase_deg = n.NumberOr("phase_deg", 0.0, kNumber);
  return o;
}

// omega = 2 k V / c for a law given by its reduced frequency.
void ResolveFrequency(CaseOscillation* o, double speed, double chord, const CaseNode& at) {
  if (!o->present || !o->from_reduced_frequency) return;
  const CaseNode k = at["reduced_frequency"];
  if (!(speed > 0.0)) {
    k.Fail("omega [rad/s] instead when motion.speed is 0 (k = omega c / (2 V) needs a speed)",
           k.Describe());
  }
  if (!(chord > 0.0)) {
    k.Fail("omega [rad/s] or reference.chord (no wing gives the chord of k = omega c / (2 V))",
           k.Describe());
  }
  o->omega = 2.0 * o->reduced_frequency * speed / chord;
}

CaseRotation ReadRotation(const CaseNode& n) {
  n.RequireMap("a map {rates_deg_s: [p, q, r]} or {rpm, axis}");
  n.CheckKeys({"rates_deg_s", "rpm", "axis"});
  CaseRotation r;
  r.present = true;
  const bool has_rates = n.Has("rates_deg_s"), has_rpm = n.Has("rpm");
  if (has_rates && has_rpm) n["rpm"].Fail("rates_deg_s or rpm, not both", "both");
  if (!has_rates && !has_rpm) n.Fail("rates_deg_s or rpm", "neither");
  if (has_rates) {
    if (n.Has("axis")) n["axis"].Fail("axis only with rpm", n["axis"].Describe());
    r.rates_deg_s = n["rates_deg_s"].Vector3("a list of 3 Euler-angle rates [deg/s]");
    return r;
  }
  r.from_rpm = true;
  r.rpm = n["rpm"].Number(kNumber);
  if (n.Has("axis")) {
    const CaseNode a = n["axis"];
    const std::string s = a.IsScalar() ? a.yaml().Scalar() : "";
    if (s != "x" && s != "y" && s != "z") a.Fail("x, y or z");
    r.axis = s[0];
  }
  r.rates_deg_s = Vec3::Zero();
  r.rates_deg_s(r.axis - 'x') = r.rpm * 6.0;  // rev/min -> deg/s
  return r;
}

void ReadMotion3D(const Loader& L, const CaseNode& n, CaseMotion* m) {
  if (n.missing()) return;
  n.RequireMap("a map of motion settings");
  n.CheckKeys({"speed", "alpha_deg", "beta_deg", "pivot", "freestream", "heave", "pitch",
               "rotation", "coning", "table"});
  if (n.Has("table")) {
    for (const char* key : {"speed", "alpha_deg", "beta_deg", "heave", "pitch", "rotation", "coning"}) {
      if (n.Has(key)) {
        n[key].Fail("no motion law together with motion.table (the table replaces them)",
                    n[key].Describe());
      }
    }
    m->table = L.ExistingFile(n["table"], "motion table (CSV)");
  }
  m->speed = n.NumberOr("speed", 0.0, "a number >= 0 [m/s]", NonNegative);
  m->alpha_deg = n.NumberOr("alpha_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  m->beta_deg = n.NumberOr("beta_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  m->pivot = n.Vector3Or("pivot", Vec3::Zero(), kVector3);
  m->freestream = n.Vector3Or("freestream", Vec3::Zero(), "a list of 3 numbers [m/s]");
  if (n.Has("heave")) m->heave = ReadOscillation(n["heave"], false, false);
  if (n.Has("pitch")) m->pitch = ReadOscillation(n["pitch"], true, false);
  if (n.Has("rotation")) m->rotation = ReadRotation(n["rotation"]);
  if (n.Has("coning")) {
    const CaseNode c = n["coning"];
    c.RequireMap("a map {rate_deg_s, about}");
    c.CheckKeys({"rate_deg_s", "about"});
    m->coning = true;
    m->coning_rate_deg_s = c["rate_deg_s"].Number("a number [deg/s]");
    if (c.Has("about")) {
      const std::string about = c["about"].String("body_x or wind");
      if (about != "body_x" && about != "wind") c["about"].Fail("body_x or wind");
      m->coning_about_wind = about == "wind";
    }
  }
}

void ReadMotion2D(const CaseNode& n, CaseMotion* m) {
  m->speed = 1.0;
  if (n.missing()) return;
  n.RequireMap("a map of motion settings");
  n.CheckKeys({"speed", "alpha_deg", "pivot_x", "heave", "pitch"});
  m->speed = n.NumberOr("speed", 1.0, "a number > 0 [m/s]", Positive);
  m->alpha_deg = n.NumberOr("alpha_deg", 0.0, "a number of degrees in (-90, 90)", Angle);
  m->pivot_x = n.NumberOr("pivot_x", 0.25, "a number [chords from the leading edge]");
  if (n.Has("heave")) m->heave = ReadOscillation(n["heave"], false, false);
  if (n.Has("pitch")) {
    const CaseNode p = n["pitch"];
    m->pitch = ReadOscillation(p, true, true);
    if (p.Has("pivot_x")) {
      if (n.Has("pivot_x")) p["pivot_x"].Fail("pivot_x once, in motion or in motion.pitch", "both");
      m->pivot_x = p["pivot_x"].Number("a number [chords from the leading edge]");
    }
  }
}

// --- the method's limits (case_limits.h) -----------------------------------------------------

std::string Short(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", v);
  return text;
}

std::string Count(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f", v);
  return text;
}

// A time step given in the file (0 derives one as long as a chordwise panel) whose shed row is
// shorter than kMinShedRowChords of the chord.
void CheckShedRow(double time_step, double speed, double chord, const CaseNode& at) {
  if (time_step == 0.0 || !(speed > 0.0) || !(chord > 0.0)) return;
  const double shortest = kMinShedRowChords * chord / speed;
  if (time_step >= shortest) return;
  at.Fail("a time step whose shed wake row is at least " + Short(kMinShedRowChords) +
              " of the chord (" + Short(chord) + " m at " + Short(speed) + " m/s: >= " +
              Short(shortest) + " s; 0 derives a row as long as a chordwise panel)",
          Short(time_step) + " (a row of " + Short(time_step * speed / chord) + " chords)");
}

// The case file's key for a component's kind.
const char* KindKey(const CaseComponent& comp) {
  if (std::holds_alternative<CaseWing>(comp)) return "wing";
  if (std::holds_alternative<CaseRotor>(comp)) return "rotor";
  if (std::holds_alternative<CaseFuselage>(comp)) return "fuselage";
  if (std::holds_alternative<CaseMeshFile>(comp)) return "mesh";
  return "body";
}

// Bodies (of revolution, fuselages) are sized by their sections and axial and circumferential
// counts; lifting surfaces by their chord, span or radius and chordwise and spanwise counts.
bool IsBody(const CaseComponent& comp) {
  return std::holds_alternative<CaseBody>(comp) || std::holds_alternative<CaseFuselage>(comp) ||
         std::holds_alternative<CaseMeshFile>(comp);
}

void CheckPanelShapes(const Case& c, const CaseNode& geometry, const std::vector<int>& first) {
  const std::vector<Panel> panels = BuildPanels(c.mesh, c.mesh.nodes_body);
  for (size_t i = 0; i + 1 < first.size(); ++i) {
    for (int k = first[i]; k < first[i + 1]; ++k) {
      const Component& comp = c.mesh.components[k];
      const PanelShape worst = MostElongatedPanel(panels, comp.first_panel, comp.panel_count);
      if (worst.panel < 0 || worst.aspect_ratio <= kMaxPanelAspectRatio) continue;
      const CaseNode item = geometry[static_cast<int>(i)];
      const char* kind = KindKey(c.components[i]);
      const std::string change = IsBody(c.components[i])
                                     ? "its size or its panel counts"
                                     : "its chord, span or radius, or its panel counts";
      item[kind].Fail("panels of aspect ratio at most " + Short(kMaxPanelAspectRatio) +
                          " (diameter^2 / area; change " + change + ")",
                      Short(worst.aspect_ratio) + " at panel " +
                          std::to_string(worst.panel - comp.first_panel) + " of '" + comp.name +
                          "' (" + Short(worst.length) + " m by " + Short(worst.width) + " m)");
    }
  }
}

// Panels a component's counts ask for (the builders' counts), before any is built.
double PanelsAsked(const CaseComponent& comp) {
  if (const CaseWing* w = std::get_if<CaseWing>(&comp)) {
    const double segments = w->use_sections ? std::max<double>(w->sections.size() - 1.0, 1.0) : 1.0;
    return (w->thin ? 1.0 : 2.0) * w->chordwise_panels * w->spanwise_panels * segments *
           (w->mirror ? 2.0 : 1.0);
  }
  if (const CaseRotor* r = std::get_if<CaseRotor>(&comp)) {
    return (r->thin ? 1.0 : 2.0) * r->chordwise_panels * r->spanwise_panels * r->blades;
  }
  if (const CaseFuselage* f = std::get_if<CaseFuselage>(&comp)) {
    const int discs = (f->nose == FuselageEnd::kFlat) + (f->base == FuselageEnd::kFlat);
    return static_cast<double>(f->axial_panels + discs * f->disc_rings) * f->circumferential_panels;
  }
  if (std::holds_alternative<CaseMeshFile>(comp)) return 0.0;  // known once read (RunCase checks)
  const CaseBody& b = std::get<CaseBody>(comp);
  return static_cast<double>(b.axial_panels) * b.circumferential_panels;
}

// The body matrix and its LU factors alone must fit in this machine's memory
// (resource_estimate.h); RunCase checks the whole estimate once the mesh is built.
void CheckMeshFitsInMemory(const Case& c, const CaseNode& geometry) {
  double panels = 0.0, largest = 0.0;
  size_t which = 0;
  for (size_t i = 0; i < c.components.size(); ++i) {
    const double n = PanelsAsked(c.components[i]);
    panels += n;
    if (n > largest) largest = n, which = i;
  }
  const double memory = PhysicalMemoryBytes();
  if (!(memory > 0.0) || BodySystemBytes(panels) <= memory) return;
  const CaseComponent& comp = c.components[which];
  const char* kind = KindKey(comp);
  const char* counts = IsBody(comp)
                           ? "axial_panels or circumferential_panels"
                           : "chordwise_panels or spanwise_panels";
  geometry[static_cast<int>(which)][kind].Fail(
      "a mesh whose body matrix and LU factors (16 N^2 bytes for N panels) fit in this "
      "machine's " + ByteText(memory) + " of memory; reduce " + counts,
      Count(panels) + " panels, " + Count(largest) + " of them here: " +
          ByteText(BodySystemBytes(panels)));
}

// Reference lengths the file gives, against the body's size.
void CheckReferenceLengths(const Case& c, const CaseNode& reference) {
  const double extent = MeshExtent(c.mesh);
  if (!(extent > 0.0)) return;
  const std::pair<const char*, double> lengths[] = {{"chord", c.reference.chord},
                                                    {"span", c.reference.span}};
  for (const auto& [key, value] : lengths) {
    if (value == 0.0 || (value <= kMaxReferenceRatio * extent && extent <= kMaxReferenceRatio * value))
      continue;
    reference[key].Fail("a length within a factor " + Short(kMaxReferenceRatio) +
                            " of the geometry's size (" + Short(extent) +
                            " m corner to corner), or 0 to derive it",
                        Short(value));
  }
}

// --- simulation, reference, outputs ---------------------------------------------------------

void ReadSimulation(const CaseNode& n, bool three_d, CaseSimulation* s) {
  if (n.missing()) n.Fail("a map with at least steps", "nothing");
  n.RequireMap("a map of simulation settings");
  if (three_d) {
    n.CheckKeys({"steps", "time_step", "wake", "far_field_factor", "max_node_step_chords",
                 "compressibility", "speed_of_sound", "checkpoint_every"});
  } else {
    n.CheckKeys({"steps", "time_step", "wake", "checkpoint_every"});
  }
  s->steps = n["steps"].Integer("an integer >= 1", [](int v) { return v >= 1; });
  s->time_step = n.NumberOr("time_step", 0.0, "a number >= 0 [s] (0 derives it)", NonNegative);
  s->checkpoint_every = n.IntegerOr("checkpoint_every", 0,
                                    "an integer >= 0 (steps between checkpoints; 0: none)",
                                    [](int v) { return v >= 0; });
  if (n.Has("wake")) {
    const CaseNode w = n["wake"];
    w.RequireMap("a map of wake settings");
    if (three_d) {
      w.CheckKeys({"rollup", "max_rows", "core_radius", "core_growth_viscosity",
                   "newest_row_fraction", "solver", "accuracy", "far_wake", "max_revolutions",
                   "surface_standoff", "separation_standoff", "potential_rows",
                   "own_potential_chords", "junction_potential_points"});
    } else {
      w.CheckKeys({"rollup", "core_radius"});
    }
    s->rollup = w.BoolOr("rollup", true);
    if (three_d) {
      s->max_rows = w.IntegerOr("max_rows", 0, "an integer >= 0 (0: no limit)",
                                [](int v) { return v >= 0; });
    }
    s->core_radius = w.NumberOr("core_radius", 0.0, "a number >= 0 [m] (0 derives it)",
                                NonNegative);
    if (three_d) {
      s->core_growth_viscosity = w.NumberOr(
          "core_growth_viscosity", s->core_growth_viscosity,
          "a number >= 0 [m^2/s] (the apparent viscosity the filaments' cores grow with; 0: none)",
          NonNegative);
      // The fallback is the solver's own default (CaseSimulation takes it from WakeOptions).
      s->newest_row_fraction = w.NumberOr(
          "newest_row_fraction", s->newest_row_fraction,
          "a number in (0, 1] (where a step's shed vorticity is lumped, in steps of travel)",
          [](double v) { return v > 0.0 && v <= 1.0; });
      if (w.Has("solver")) {
        const CaseNode m = w["solver"];
        s->wake_solver = m.String("one of direct, tree");
        if (s->wake_solver != "direct" && s->wake_solver != "tree") m.Fail("one of direct, tree");
      }
      s->wake_accuracy = w.NumberOr(
          "accuracy", s->wake_accuracy,
          "a number in (0, 1) (the tree's opening angle: smaller is more accurate)",
          [](double v) { return v > 0.0 && v < 1.0; });
      if (w.Has("far_wake")) {
        const CaseNode m = w["far_wake"];
        s->far_wake = m.String("one of auto, off");
        if (s->far_wake != "auto" && s->far_wake != "off") m.Fail("one of auto, off");
      }
      s->max_revolutions = w.NumberOr("max_revolutions", s->max_revolutions,
                                      "a number >= 0 (a rotor's wake revolutions kept; 0: all)",
                                      NonNegative);
      s->surface_standoff = w.NumberOr(
          "surface_standoff", s->surface_standoff,
          "a number >= 0 (standoff of the free wake from the body, in sqrt(panel area); 0: off)",
          NonNegative);
      s->separation_standoff = w.NumberOr(
          "separation_standoff", s->separation_standoff,
          "a number > 0 (the standoff on a thin wing with a separation line, in sqrt(panel area))",
          Positive);
      s->junction_potential_points = w.IntegerOr(
          "junction_potential_points", s->junction_potential_points,
          "an integer >= 1 (n: a fuselage under joined wings feels the frozen wake's potential as "
          "the mean over n x n points of each panel; 1: at its centroid)",
          [](int v) { return v >= 1; });
      s->potential_rows = w.IntegerOr(
          "potential_rows", s->potential_rows,
          "an integer >= 0 (the newest wake rows a thick body feels by potential, older ones by "
          "velocity; 0: every row by potential)",
          [](int v) { return v >= 0; });
      s->own_potential_chords = w.NumberOr(
          "own_potential_chords", s->own_potential_chords,
          "a number >= 0 (a body's own wake by potential while younger than this many reference "
          "chords of travel, by velocity when older; 0: all by potential)",
          NonNegative);
    }
  }
  if (three_d) {
    s->far_field_factor = n.NumberOr("far_field_factor", 5.0, "a number >= 1",
                                     [](double v) { return v >= 1.0; });
    s->max_node_step_chords = n.NumberOr("max_node_step_chords", 1.0, kPositive, Positive);
    if (n.Has("compressibility")) {
      const CaseNode m = n["compressibility"];
      s->compressibility = m.String("one of none, prandtl_glauert");
      if (s->compressibility != "none" && s->compressibility != "prandtl_glauert")
        m.Fail("one of none, prandtl_glauert");
    }
    s->speed_of_sound = n.NumberOr("speed_of_sound", s->speed_of_sound,
                                   "a number > 0 [m/s] (the Prandtl-Glauert Mach numbers')",
                                   Positive);
  }
}

void ReadReference(const CaseNode& n, bool three_d, CaseReference* r) {
  if (n.missing()) return;
  n.RequireMap("a map of reference values");
  if (!three_d) {
    n.CheckKeys({"point_x"});
    r->point_x = n.NumberOr("point_x", 0.25, "a number [chords from the leading edge]");
    return;
  }
  n.CheckKeys({"area", "chord", "span", "speed", "point"});
  const std::string derived = " (0 derives it)";
  r->area = n.NumberOr("area", 0.0, "a number >= 0 [m^2]" + derived, NonNegative);
  r->chord = n.NumberOr("chord", 0.0, "a number >= 0 [m]" + derived, NonNegative);
  r->span = n.NumberOr("span", 0.0, "a number >= 0 [m]" + derived, NonNegative);
  r->speed = n.NumberOr("speed", 0.0, "a number >= 0 [m/s]" + derived, NonNegative);
  r->point = n.Vector3Or("point", Vec3::Zero(), kVector3);
}

// What a rotor implies for the reference values the file leaves out (absent or 0; the point
// only when absent), from the case's first rotor: the disk area pi R^2, the blade's mean chord,
// the radius as span, the tip speed omega R and the hub. Written into the resolved case.
void DefaultRotorReference(const RotorOptions& rotor, const CaseNode& n, CaseReference* r) {
  if (r->area == 0.0) r->area = rotor.DiskArea();
  if (r->chord == 0.0) r->chord = rotor.MeanChord();
  if (r->span == 0.0) r->span = rotor.radius;
  if (r->speed == 0.0) r->speed = rotor.TipSpeed();
  if (!n.Has("point")) r->point = rotor.hub_body;
}

// The grid's point counts: integers in 1..4096 (2.. along a line), at most 4e6 points in all.
int GridCount(const CaseNode& n, int min) {
  const std::string expected = "an integer from " + std::to_string(min) + " to 4096";
  return n.Integer(expected, [min](int v) { return v >= min && v <= 4096; });
}

void ReadFields(const CaseNode& outputs, CaseOutputs* o) {
  o->fields_every = outputs.IntegerOr("fields_every", 0, "an integer >= 0 (0: the last step only)",
                                      [](int v) { return v >= 0; });
  if (!outputs.Has("fields")) return;
  const CaseNode list = outputs["fields"];
  const std::string kinds = "a field {name, frame, and one of plane, box or line}";
  if (!list.IsList()) list.Fail("a list of fields, each " + kinds);
  for (int i = 0; i < list.size(); ++i) {
    const CaseNode f = list[i];
    f.RequireMap(kinds);
    f.CheckKeys({"name", "frame", "plane", "box", "line"});
    FieldSpec spec;
    spec.name = f.Has("name") ? ReadName(f["name"]) : "field" + std::to_string(i);
    for (const FieldSpec& other : o->fields) {
      if (other.name == spec.name) f["name"].Fail("a field name used once", "'" + spec.name + "' again");
    }
    if (f.Has("frame")) {
      const std::string frame = f["frame"].String("body or inertial");
      if (frame != "body" && frame != "inertial") f["frame"].Fail("body or inertial");
      spec.body_frame = frame == "body";
    }
    const int given = (f.Has("plane") ? 1 : 0) + (f.Has("box") ? 1 : 0) + (f.Has("line") ? 1 : 0);
    if (given != 1) f.Fail("exactly one of plane, box or line", std::to_string(given));
    if (f.Has("plane")) {
      const CaseNode p = f["plane"];
      p.RequireMap("a plane {origin, normal, size: [w, h], resolution: [nx, ny]}");
      p.CheckKeys({"origin", "normal", "size", "resolution"});
      spec.kind = FieldSpec::Kind::kPlane;
      spec.origin = p["origin"].Vector3(kVector3);
      spec.normal = p["normal"].Vector3(kVector3);
      if (!(spec.normal.norm() > 0.0)) p["normal"].Fail("a normal other than [0, 0, 0]");
      const CaseNode size = p["size"];
      if (!size.IsList() || size.size() != 2) size.Fail("a list of 2 numbers > 0 [w, h] [m]");
      spec.width = size[0].Number(kPositive, Positive);
      spec.height = size[1].Number(kPositive, Positive);
      const CaseNode res = p["resolution"];
      if (!res.IsList() || res.size() != 2) res.Fail("a list of 2 point counts [nx, ny]");
      spec.nx = GridCount(res[0], 1);
      spec.ny = GridCount(res[1], 1);
    } else if (f.Has("box")) {
      const CaseNode b = f["box"];
      b.RequireMap("a box {min, max, resolution: [nx, ny, nz]}");
      b.CheckKeys({"min", "max", "resolution"});
      spec.kind = FieldSpec::Kind::kBox;
      spec.min = b["min"].Vector3(kVector3);
      spec.max = b["max"].Vector3(kVector3);
      for (int k = 0; k < 3; ++k) {
        if (!(spec.max[k] > spec.min[k])) b["max"].Fail("a max above min in every coordinate");
      }
      const CaseNode res = b["resolution"];
      if (!res.IsList() || res.size() != 3) res.Fail("a list of 3 point counts [nx, ny, nz]");
      spec.nx = GridCount(res[0], 1);
      spec.ny = GridCount(res[1], 1);
      spec.nz = GridCount(res[2], 1);
    } else {
      const CaseNode l = f["line"];
      l.RequireMap("a line {from, to, points}");
      l.CheckKeys({"from", "to", "points"});
      spec.kind = FieldSpec::Kind::kLine;
      spec.from = l["from"].Vector3(kVector3);
      spec.to = l["to"].Vector3(kVector3);
      if (!((spec.to - spec.from).norm() > 0.0)) l["to"].Fail("a point other than from");
      spec.nx = GridCount(l["points"], 2);
    }
    if (static_cast<double>(spec.nx) * spec.ny * spec.nz > 4e6) {
      f.Fail("at most 4000000 points in a field",
             std::to_string(static_cast<long long>(spec.nx) * spec.ny * spec.nz));
    }
    o->fields.push_back(spec);
  }
}

// `has_strips`: a wing or a rotor, whose blades have strips too.
void ReadOutputs(const CaseNode& n, bool has_strips, const std::vector<CaseComponent>& components,
                 CaseOutputs* o) {
  if (n.missing()) return;
  n.RequireMap("a map of output settings");
  n.CheckKeys({"sections", "chordwise_stations", "spanwise_stations", "rotor_stations",
               "sections_every", "view",
               "camera", "image_size", "probes", "fields", "fields_every"});
  ReadFields(n, o);
  if (n.Has("probes")) {
    CaseNode list = n["probes"];
    if (list.IsMap()) {
      list.CheckKeys({"frame", "points"});
      if (list.Has("frame")) {
        const CaseNode f = list["frame"];
        const std::string frame = f.String("body or inertial");
        if (frame != "body" && frame != "inertial") f.Fail("body or inertial");
        o->probes_body_frame = frame == "body";
      }
      list = list["points"];
    }
    const std::string expected =
        "a list of points [x, y, z] [m] (fixed in the body), or {frame: body | inertial, points: [...]}";
    if (!list.IsList()) list.Fail(expected);
    for (int i = 0; i < list.size(); ++i) o->probes.push_back(list[i].Vector3(kVector3));
  }
  o->sections = n.BoolOr("sections", false);
  if (n.Has("chordwise_stations")) {
    const CaseNode list = n["chordwise_stations"];
    if (!list.IsList()) list.Fail("a list of span stations [m]");
    for (int i = 0; i < list.size(); ++i) o->chordwise_stations.push_back(list[i].Number(kNumber));
  }
  if (n.Has("spanwise_stations")) {
    const CaseNode list = n["spanwise_stations"];
    if (!list.IsList()) list.Fail("a list of body x stations [m]");
    for (int i = 0; i < list.size(); ++i) o->spanwise_stations.push_back(list[i].Number(kNumber));
  }
  if (n.Has("rotor_stations")) {
    // r/R of each rotor's own radius, so one list serves every rotor: each station must lie on
    // the blades of all of them (root cutout to tip), where there are strips to cut.
    const CaseNode list = n["rotor_stations"];
    std::vector<const CaseRotor*> rotors;
    for (const CaseComponent& comp : components)
      if (const CaseRotor* r = std::get_if<CaseRotor>(&comp)) rotors.push_back(r);
    if (!list.IsList()) list.Fail("a list of radial stations r/R of the rotors' blades");
    if (rotors.empty() && list.size() > 0) list.Fail("no stations (the case has no rotor)");
    double lo = 0.0;
    std::string lo_rotor;
    for (const CaseRotor* r : rotors) {
      if (r->root_cutout >= lo) {
        lo = r->root_cutout;
        lo_rotor = r->name;
      }
    }
    const std::string expected = "r/R in [" + FormatCsvNumber(lo) + ", 1] (root cutout of rotor '" +
                                 lo_rotor + "' to the tip)";
    for (int i = 0; i < list.size(); ++i) {
      o->rotor_stations.push_back(
          list[i].Number(expected, [lo](double v) { return v >= lo && v <= 1.0; }));
    }
  }
  o->sections_every = n.IntegerOr("sections_every", 0, "an integer >= 0 (0: never)",
                                  [](int v) { return v >= 0; });
  if (n.Has("view")) {
    const CaseNode v = n["view"];
    o->view = v.String("one of iso, top, front, side");
    if (o->view != "iso" && o->view != "top" && o->view != "front" && o->view != "side") {
      v.Fail("one of iso, top, front, side");
    }
  }
  if (n.Has("camera")) {
    const CaseNode list = n["camera"];
    const std::string expected =
        "a list of 6, 9 or 10 numbers: position, focal point [m, inertial], view up, view angle [deg]";
    if (!list.IsList() || (list.size() != 0 && list.size() != 6 && list.size() != 9 && list.size() != 10)) {
      list.Fail(expected + " (or [] for the view preset)");
    }
    for (int i = 0; i < list.size(); ++i) o->camera.push_back(list[i].Number(kNumber));
  }
  if (n.Has("image_size")) {
    const CaseNode list = n["image_size"];
    const std::string expected = "a list of two integers [width, height] in 16..16384 pixels";
    if (!list.IsList() || list.size() != 2) list.Fail(expected);
    auto in_range = [](int v) { return v >= 16 && v <= 16384; };
    o->image_width = list[0].Integer(expected, in_range);
    o->image_height = list[1].Integer(expected, in_range);
  }
  if (!has_strips) {
    const std::string why = " (only wings and rotors have section strips)";
    if (o->sections) n["sections"].Fail("false" + why);
    if (!o->chordwise_stations.empty()) n["chordwise_stations"].Fail("no stations" + why);
    if (!o->spanwise_stations.empty()) n["spanwise_stations"].Fail("no stations" + why);
    if (o->sections_every > 0) n["sections_every"].Fail("0" + why);
  }
}

// --- the two modes --------------------------------------------------------------------------

// The heave and pitch laws in the solver's units (m, rad, rad/s); MotionOptions and
// two_d::Motion2DOptions name these fields alike.
template <typename MotionOptionsT>
void SetHarmonicLaws(const CaseMotion& m, MotionOptionsT* mo) {
  mo->heave_amplitude = m.heave.amplitude;
  mo->heave_omega = m.heave.omega;
  mo->heave_phase = m.heave.phase_deg * kDeg;
  mo->pitch_mean = m.pitch.mean * kDeg;
  mo->pitch_amplitude = m.pitch.amplitude * kDeg;
  mo->pitch_omega = m.pitch.omega;
  mo->pitch_phase = m.pitch.phase_deg * kDeg;
}

// A wing's joined_to names a fuselage listed before it, with nothing but that fuselage's other
// joined wings between them, so the mesh keeps the list's component order.
void CheckJoinedWings(const Case& c, const CaseNode& geometry) {
  for (size_t j = 0; j < c.components.size(); ++j) {
    const CaseWing* w = std::get_if<CaseWing>(&c.components[j]);
    if (w == nullptr || w->joined_to.empty()) continue;
    long k = static_cast<long>(j) - 1;
    for (; k >= 0; --k) {
      const CaseWing* before = std::get_if<CaseWing>(&c.components[k]);
      if (before == nullptr || before->joined_to != w->joined_to) break;
    }
    const CaseFuselage* f = k >= 0 ? std::get_if<CaseFuselage>(&c.components[k]) : nullptr;
    if (f != nullptr && f->name == w->joined_to) {
      // JunctionBuilder cuts both halves of a thick wing at the fuselage's sides.
      const CaseNode wing = geometry[static_cast<int>(j)]["wing"];
      if (!w->mirror) wing["mirror"].Fail("mirror: true for a wing joined to a fuselage", "false");
      if (w->thin) {
        wing["thin"].Fail("a thick wing (thin: false) when joined to a fuselage (a sheet has no "
                          "root contour to cut)",
                          "true");
      }
      if (w->shed_leading_edge) {
        wing["shedding"].Fail("[trailing_edge] for a wing joined to a fuselage",
                              "leading_edge too");
      }
      if (!w->separation_lines.empty()) {
        wing["separation_lines"].Fail("no separation lines on a wing joined to a fuselage");
      }
      continue;
    }
    std::string fuselages;
    for (const CaseComponent& comp : c.components) {
      if (const CaseFuselage* x = std::get_if<CaseFuselage>(&comp)) {
        fuselages += (fuselages.empty() ? "" : ", ") + x->name;
      }
    }
    geometry[static_cast<int>(j)]["wing"]["joined_to"].Fail(
        "the name of the fuselage listed just before this wing (or before its other joined "
        "wings)" + (fuselages.empty() ? std::string("; the case has no fuselage")
                                      : "; fuselages: " + fuselages),
        "'" + w->joined_to + "'");
  }
}

void Load3D(const Loader& L, const CaseNode& root, Case* c) {
  const CaseNode geometry = root["geometry"];
  const std::string expected =
      "a list of components (- wing: ..., - body: ..., - fuselage: ... or - rotor: ...)";
  if (!geometry.IsList() || geometry.size() == 0) geometry.Fail(expected);
  std::vector<std::string> names;
  for (int i = 0; i < geometry.size(); ++i) {
    const CaseNode item = geometry[i];
    if (!item.IsMap() || item.Keys().empty()) item.Fail("a map with one key, wing, body, fuselage or rotor");
    const std::vector<std::string> kinds = item.Keys();
    if (kinds.size() > 1) {
      item[kinds[1]].Fail("one component per list entry (- wing: ..., - body: ..., - fuselage: ... "
                          "or - rotor: ...)",
                          "'" + kinds[1] + "' besides '" + kinds[0] + "'");
    }
    const std::string kind = kinds.front();
    const CaseNode spec = item[kind];
    if (kind == "wing") {
      c->components.push_back(ReadWing(L, spec));
    } else if (kind == "body") {
      c->components.push_back(ReadBody(spec));
    } else if (kind == "rotor") {
      c->components.push_back(ReadRotor(L, spec));
    } else if (kind == "fuselage") {
      c->components.push_back(ReadFuselage(spec));
    } else if (kind == "mesh") {
      c->components.push_back(ReadMeshFile(L, spec));
    } else {
      const CaseNode key(item.yaml(), spec.path_parts(), spec.path_parts(),
                         item.yaml().begin()->first.Mark(), &L.source);
      std::string got = "'" + kind + "'";
      const std::vector<std::string> kinds_known = {"wing", "body", "rotor", "fuselage", "mesh"};
      if (kind == "blade") {
        got += " (blades are a rotor's: - rotor: {blades: ...})";
      } else if (!ClosestName(kind, kinds_known).empty()) {
        got += " (did you mean '" + ClosestName(kind, kinds_known) + "'?)";
      }
      key.Fail("wing, body, fuselage, rotor or mesh", got);
    }
    const std::string name = std::visit([](const auto& x) { return x.name; }, c->components.back());
    for (const std::string& other : names) {
      if (other == name) {
        const CaseNode at = spec.Has("name") ? spec["name"] : spec;
        at.Fail("a component name used once", "'" + name + "' a second time");
      }
    }
    names.push_back(name);
  }

  CheckJoinedWings(*c, geometry);

  ReadMotion3D(L, root["motion"], &c->motion);
  ReadReference(root["reference"], true, &c->reference);
  // Before the frequencies resolve: a rotor case's reduced frequencies refer to its chord.
  if (const CaseRotor* rotor = c->FirstRotor()) {
    DefaultRotorReference(ToRotorOptions(*rotor), root["reference"], &c->reference);
  }
  ReadSimulation(root["simulation"], true, &c->simulation);
  bool has_strips = false;
  for (const CaseComponent& comp : c->components) {
    has_strips |= !IsBody(comp);
  }
  ReadOutputs(root["outputs"], has_strips, c->components, &c->outputs);
  const double chord = c->FrequencyChord();
  ResolveFrequency(&c->motion.heave, c->motion.speed, chord, root["motion"]["heave"]);
  ResolveFrequency(&c->motion.pitch, c->motion.speed, chord, root["motion"]["pitch"]);

  CheckMeshFitsInMemory(*c, geometry);

  // Mesh.
  std::vector<int> first_mesh_component;  // per case component (a rotor makes one per blade)
  for (size_t i = 0; i < c->components.size(); ++i) {
    const CaseNode item = geometry[static_cast<int>(i)];
    first_mesh_component.push_back(static_cast<int>(c->mesh.components.size()));
    if (const CaseWing* w = std::get_if<CaseWing>(&c->components[i])) {
      if (w->joined_to.empty()) c->mesh.Append(WingMesh(L, *w, item["wing"]));
      // A joined wing came with its fuselage (they stand together in the list).
    } else if (const CaseFuselage* f = std::get_if<CaseFuselage>(&c->components[i])) {
      std::vector<JoinedWing> joined;
      for (size_t j = i + 1; j < c->components.size(); ++j) {
        const CaseWing* w = std::get_if<CaseWing>(&c->components[j]);
        if (w == nullptr || w->joined_to != f->name) break;
        const CaseNode at = geometry[static_cast<int>(j)]["wing"];
        joined.push_back({CaseWingOptions(L, *w, at), at});
      }
      c->mesh.Append(FuselageMesh(*f, joined, item["fuselage"]));
    } else if (const CaseRotor* r = std::get_if<CaseRotor>(&c->components[i])) {
      c->mesh.Append(RotorMesh(L, *r, item["rotor"]));
    } else if (const CaseMeshFile* m = std::get_if<CaseMeshFile>(&c->components[i])) {
      c->mesh.Append(MeshFileMesh(*m, item["mesh"]));
    } else {
      c->mesh.Append(BodyMesh(std::get<CaseBody>(c->components[i]), item["body"]));
    }
  }
  first_mesh_component.push_back(static_cast<int>(c->mesh.components.size()));
  try {
    CheckMesh(c->mesh);
  } catch (const MeshError& e) {
    geometry.Fail("a consistently oriented panel mesh, closed but for thin sheets", e.what());
  }
  c->transpiration = ReadTranspiration(root["transpiration"]);
  ApplyTranspiration(root["transpiration"], c);
  CheckPanelShapes(*c, geometry, first_mesh_component);
  CheckReferenceLengths(*c, root["reference"]);

  // Motion.
  const CaseMotion& m = c->motion;
  MotionOptions& mo = c->motion_options;
  mo.pivot_body = m.pivot;
  mo.freestream_inertial = m.freestream;
  mo.speed = m.speed;
  mo.alpha = m.alpha_deg * kDeg;
  mo.beta = m.beta_deg * kDeg;
  SetHarmonicLaws(m, &mo);
  mo.rotation_rates = m.rotation.rates_deg_s * kDeg;
  mo.coning_rate = m.coning_rate_deg_s * kDeg;
  mo.coning_axis = m.coning_about_wind ? MotionOptions::ConingAxis::kWind : MotionOptions::ConingAxis::kBodyX;
  if (!m.table.empty()) {
    const CaseNode at = root["motion"]["table"];
    try {
      mo.table = MotionTable::FromCsv(m.table);
    } catch (const std::exception& e) {
      at.Fail("a motion table (time_s,x_m,y_m,z_m,phi_deg,theta_deg,psi_deg)", e.what());
    }
  }
  double speed = 0.0;
  try {
    Motion check(mo);
    speed = check.CharacteristicSpeed();
  } catch (const std::exception& e) {
    root["motion"].Fail("a motion the solver accepts", e.what());
  }
  if (!c->mesh.shedding_lines.empty()) {
    for (const CaseComponent& comp : c->components) {
      if (const CaseRotor* r = std::get_if<CaseRotor>(&comp)) speed = std::max(speed, r->omega * r->radius);
    }
    CheckShedRow(c->simulation.time_step, std::max(speed, c->reference.speed), c->FrequencyChord(),
                 root["simulation"]["time_step"]);
  }

  // Simulation.
  SimulationOptions& so = c->simulation_options;
  so.time_step = c->simulation.time_step;
  so.steps = c->simulation.steps;
  so.reference.area = c->reference.area;
  so.reference.chord = c->reference.chord;
  so.reference.span = c->reference.span;
  so.reference.speed = c->reference.speed;
  so.reference.point_body = c->reference.point;
  so.wake.rollup = c->simulation.rollup;
  so.wake.max_rows = c->simulation.max_rows;
  so.wake.core_radius = c->simulation.core_radius;
  so.wake.core_growth_viscosity = c->simulation.core_growth_viscosity;
  so.wake.newest_row_fraction = c->simulation.newest_row_fraction;
  so.wake.far_wake = c->simulation.far_wake == "off" ? WakeOptions::FarWake::kOff
                                                     : WakeOptions::FarWake::kAuto;
  so.wake.max_revolutions = c->simulation.max_revolutions;
  so.wake.surface_standoff = c->simulation.surface_standoff;
  so.wake.separation_standoff = c->simulation.separation_standoff;
  so.wake.junction_potential_points = c->simulation.junction_potential_points;
  so.wake.potential_rows = c->simulation.potential_rows;
  so.wake.own_potential_chords = c->simulation.own_potential_chords;
  so.influence.method = c->simulation.wake_solver == "tree" ? InfluenceOptions::Method::kTree
                                                            : InfluenceOptions::Method::kDirect;
  so.influence.tree_theta = c->simulation.wake_accuracy;
  so.far_field_factor = c->simulation.far_field_factor;
  so.max_node_step_chords = c->simulation.max_node_step_chords;
  so.compressibility = c->simulation.compressibility == "prandtl_glauert"
                           ? SimulationOptions::Compressibility::kPrandtlGlauert
                           : SimulationOptions::Compressibility::kNone;
  so.speed_of_sound = c->simulation.speed_of_sound;
  std::string error;
  if (!so.IsValid(&error)) root["simulation"].Fail("settings the solver accepts", error);
}

void Load2D(const Loader& L, const CaseNode& root, Case* c) {
  const CaseNode g = root["geometry"];
  g.RequireMap("a map {airfoil, panels, chord}");
  g.CheckKeys({"airfoil", "panels", "chord"});
  CaseGeometry2D& geo = c->geometry_2d;
  if (!g.Has("airfoil")) g["airfoil"].Fail(kAirfoilClosed);
  geo.airfoil = L.ReadAirfoil(g["airfoil"], false);
  geo.panels = g.IntegerOr("panels", 100, "an even integer >= 4",
                           [](int v) { return v >= 4 && v % 2 == 0; });
  geo.chord = g.NumberOr("chord", 1.0, "a number > 0 [m]", Positive);

  ReadMotion2D(root["motion"], &c->motion);
  ReadReference(root["reference"], false, &c->reference);
  ReadSimulation(root["simulation"], false, &c->simulation);
  const CaseNode outputs = root["outputs"];
  if (!outputs.missing() && !(outputs.IsMap() && outputs.Keys().empty())) {
    outputs.Fail("no outputs settings in 2-D (history.csv is always written)");
  }
  ResolveFrequency(&c->motion.heave, c->motion.speed, c->FrequencyChord(), root["motion"]["heave"]);
  ResolveFrequency(&c->motion.pitch, c->motion.speed, c->FrequencyChord(), root["motion"]["pitch"]);

  const int per_side = geo.panels / 2;
  if (!geo.airfoil.naca.empty()) {
    c->airfoil_2d = Airfoil::Naca4(geo.airfoil.naca, per_side, Spacing::kCosine);
  } else {
    c->airfoil_2d = L.MakeAirfoil(geo.airfoil, per_side, Spacing::kCosine, g["airfoil"]);
    try {
      c->airfoil_2d = c->airfoil_2d.Resampled(per_side, Spacing::kCosine);
    } catch (const std::exception& e) {
      g["airfoil"].Fail("an airfoil contour that can be resampled", e.what());
    }
  }
  try {
    two_d::Body2D check(c->airfoil_2d, geo.chord);
  } catch (const std::exception& e) {
    g.Fail("an airfoil the 2-D solver can panel", e.what());
  }

  CheckShedRow(c->simulation.time_step, c->motion.speed, geo.chord, root["simulation"]["time_step"]);

  const CaseMotion& m = c->motion;
  two_d::Motion2DOptions& mo = c->motion_2d;
  mo.speed = m.speed;
  mo.alpha0 = m.alpha_deg * kDeg;
  SetHarmonicLaws(m, &mo);
  mo.pivot_x = m.pivot_x;
  mo.impulsive_start = true;
  std::string error;
  if (!mo.IsValid(&error)) root["motion"].Fail("a motion the 2-D solver accepts", error);

  two_d::Simulation2DOptions& so = c->simulation_2d;
  so.chord = geo.chord;
  so.time_step = c->simulation.time_step;
  so.steps = c->simulation.steps;
  so.rollup = c->simulation.rollup;
  so.core_radius = c->simulation.core_radius;
  so.moment_reference_x = c->reference.point_x;
  if (!so.IsValid(&error)) root["simulation"].Fail("settings the 2-D solver accepts", error);
}

Case Load(const std::string& text, const std::string& path,
          const std::vector<std::string>& overrides) {
  Loader L;
  L.source.file = path;
  L.folder = fs::absolute(fs::path(path)).parent_path();
  YAML::Node tree;
  try {
    tree = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw CaseError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) +
                    ": expected valid YAML, got a syntax error: " + e.msg);
  }
  for (const std::string& o : overrides) ApplyOverride(tree, o, &L.source);

  const CaseNode root = CaseNode::Root(tree, &L.source);
  root.RequireMap("a map of case settings (name, geometry, motion, simulation, ...)");
  root.CheckKeys({"name", "mode", "geometry", "motion", "reference", "simulation", "outputs",
                  "transpiration", "sweep"});
  Case c;
  c.path = path;
  c.name = ReadName(root["name"]);
  c.sweep = ReadSweep(root["sweep"]);
  if (root.Has("mode")) {
    const CaseNode mode = root["mode"];
    const std::string s = mode.IsScalar() ? mode.yaml().Scalar() : "";
    if (s == "3d") {
      c.mode = CaseMode::k3D;
    } else if (s == "2d") {
      c.mode = CaseMode::k2D;
    } else {
      mode.Fail("3d or 2d");
    }
  }
  if (c.mode == CaseMode::k3D) {
    Load3D(L, root, &c);
  } else {
    if (root.Has("transpiration")) {
      root["transpiration"].Fail("no transpiration in mode 2d (a 3-D case's patches)", "a list");
    }
    Load2D(L, root, &c);
  }
  return c;
}

}  // namespace

std::vector<std::string> Case::ComponentNames() const {
  std::vector<std::string> names;
  for (const Component& comp : mesh.components) names.push_back(comp.name);
  return names;
}

double Case::NetTranspirationFlow() const {
  double net = 0.0;
  for (const TranspirationPatch& p : transpiration_patches) net += p.flow;
  return net;
}

bool Case::TranspirationCloses() const {
  double in = 0.0, out = 0.0;
  for (const TranspirationPatch& p : transpiration_patches) (p.flow < 0.0 ? in : out) += std::abs(p.flow);
  return std::abs(NetTranspirationFlow()) <= 0.01 * std::max(in, out);
}

const CaseRotor* Case::FirstRotor() const {
  if (mode != CaseMode::k3D) return nullptr;
  for (const CaseComponent& comp : components) {
    if (const CaseRotor* r = std::get_if<CaseRotor>(&comp)) return r;
  }
  return nullptr;
}

bool Case::RotationDominated() const {
  return mode == CaseMode::k3D && (motion.rotation.present || motion.coning || FirstRotor());
}

double Case::FrequencyChord() const {
  if (mode == CaseMode::k2D) return geometry_2d.chord;
  if (reference.chord > 0.0) return reference.chord;
  for (const CaseComponent& comp : components) {
    if (const CaseWing* w = std::get_if<CaseWing>(&comp)) return w->RootChord();
  }
  return 0.0;
}

double Case::RevolutionRate() const {
  if (const CaseRotor* r = FirstRotor()) return r->omega;
  if (motion.rotation.present) return motion.rotation.rates_deg_s.norm() * kDeg;
  if (motion.coning) return std::abs(motion.coning_rate_deg_s) * kDeg;
  return 0.0;
}

double Case::MotionPeriod() const {
  double omega = 0.0;  // the slowest oscillation
  for (const CaseOscillation* o : {&motion.heave, &motion.pitch}) {
    const double w = std::abs(o->omega);
    if (o->present && o->amplitude != 0.0 && w > 0.0 && (omega == 0.0 || w < omega)) omega = w;
  }
  if (omega == 0.0) omega = RevolutionRate();
  return omega > 0.0 ? 2.0 * kPi / omega : 0.0;
}

Case LoadCase(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec)) {
    throw CaseError(path + ": expected a readable case file, got " +
                    (fs::exists(path, ec) ? "one that cannot be read" : "no such file"));
  }
  std::stringstream text;
  text << in.rdbuf();
  return Load(text.str(), path, overrides);
}

Case LoadCaseFromString(const std::string& text, const std::string& path,
                        const std::vector<std::string>& overrides) {
  return Load(text, path, overrides);
}

}  // namespace upanel
