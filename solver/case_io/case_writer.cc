// WriteResolvedCase (declared in case_file.h): the case's specification as YAML, every key
// present. Numbers are written in the shortest form that reads back to the same double
// (std::to_chars), so a case written here loads to bit-identical solver inputs. Frequencies are
// written as omega, since a reduced frequency refers to a chord that the resolved reference
// values may have changed.
#include <charconv>

#include "solver/case_io/case_file.h"

namespace upanel {

namespace {

std::string Num(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("0");
}

std::string Vec(const Vec3& v) {
  std::string s(1, '[');
  s += Num(v.x());
  s += ", ";
  s += Num(v.y());
  s += ", ";
  s += Num(v.z());
  return s += ']';
}

std::string Quoted(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') q += '\\';
    q += ch;
  }
  return q + "\"";
}

std::string Bool(bool b) { return b ? "true" : "false"; }

std::string SpacingName(Spacing s) { return s == Spacing::kCosine ? "cosine" : "uniform"; }

std::string AirfoilText(const CaseAirfoil& a) {
  return a.naca.empty() ? "{file: " + Quoted(a.file) + "}" : "naca" + a.naca;
}

void WriteOscillation(std::ostream& out, const char* key, const CaseOscillation& o, bool pitch) {
  if (!o.present) return;
  out << "  " << key << ":\n";
  if (pitch) {
    out << "    mean_deg: " << Num(o.mean) << "\n";
    out << "    amplitude_deg: " << Num(o.amplitude) << "\n";
  } else {
    out << "    amplitude: " << Num(o.amplitude) << "\n";
  }
  if (o.omega > 0.0) {
    out << "    omega: " << Num(o.omega);
    if (o.from_reduced_frequency) out << "  # from reduced_frequency " << Num(o.reduced_frequency);
    out << "\n";
  }
  out << "    phase_deg: " << Num(o.phase_deg) << "\n";
}

void WriteWing(std::ostream& out, const CaseWing& w) {
  out << "  - wing:\n";
  const std::string in = "      ";
  out << in << "name: " << Quoted(w.name) << "\n";
  if (w.use_sections) {
    out << in << "sections:\n";
    for (const CaseWingSection& s : w.sections) {
      out << in << "  - {le: " << Vec(s.leading_edge) << ", chord: " << Num(s.chord)
          << ", twist_deg: " << Num(s.twist_deg) << ", airfoil: " << AirfoilText(s.airfoil)
          << "}\n";
    }
  } else {
    out << in << "airfoil: " << AirfoilText(w.airfoil) << "\n";
    out << in << "span: " << Num(w.span) << "\n";
    out << in << "root_chord: " << Num(w.root_chord) << "\n";
    out << in << "taper: " << Num(w.taper) << "\n";
    out << in << "sweep_deg: " << Num(w.sweep_deg) << "\n";
    out << in << "dihedral_deg: " << Num(w.dihedral_deg) << "\n";
    out << in << "twist_deg: " << Num(w.twist_deg) << "\n";
  }
  out << in << "incidence_deg: " << Num(w.incidence_deg) << "\n";
  out << in << "position: " << Vec(w.position) << "\n";
  out << in << "mirror: " << Bool(w.mirror) << "\n";
  out << in << "chordwise_panels: " << w.chordwise_panels << "\n";
  out << in << "spanwise_panels: " << w.spanwise_panels << "\n";
  out << in << "chordwise_spacing: " << SpacingName(w.chordwise_spacing) << "\n";
  out << in << "spanwise_spacing: " << SpacingName(w.spanwise_spacing) << "\n";
}

void WriteBody(std::ostream& out, const CaseBody& b) {
  out << "  - body:\n";
  const std::string in = "      ";
  out << in << "name: " << Quoted(b.name) << "\n";
  switch (b.shape) {
    case CaseBody::Shape::kProfile:
      out << in << "profile: [";
      for (size_t i = 0; i < b.profile.size(); ++i) {
        out << (i ? ", " : "") << "[" << Num(b.profile[i].x()) << ", " << Num(b.profile[i].y())
            << "]";
      }
      out << "]\n";
      break;
    case CaseBody::Shape::kEllipsoid:
      out << in << "ellipsoid: {a: " << Num(b.semi_axis_x) << ", b: " << Num(b.semi_axis_r)
          << "}\n";
      break;
    case CaseBody::Shape::kSphere:
      out << in << "sphere: {radius: " << Num(b.radius) << "}\n";
      break;
  }
  out << in << "position: " << Vec(b.position) << "\n";
  out << in << "axial_panels: " << b.axial_panels << "\n";
  out << in << "circumferential_panels: " << b.circumferential_panels << "\n";
}

}  // namespace

void WriteResolvedCase(const Case& c, std::ostream& out) {
  out << "# Resolved by upanel " << UPANEL_VERSION
      << ": every setting written out, derived values included.\n";
  out << "name: " << Quoted(c.name) << "\n";
  const CaseMotion& m = c.motion;
  const CaseSimulation& s = c.simulation;
  if (c.mode == CaseMode::k2D) {
    const CaseGeometry2D& g = c.geometry_2d;
    out << "mode: 2d\n";
    out << "geometry:\n";
    out << "  airfoil: " << AirfoilText(g.airfoil) << "\n";
    out << "  panels: " << g.panels << "\n";
    out << "  chord: " << Num(g.chord) << "\n";
    out << "motion:\n";
    out << "  speed: " << Num(m.speed) << "\n";
    out << "  alpha_deg: " << Num(m.alpha_deg) << "\n";
    out << "  pivot_x: " << Num(m.pivot_x) << "\n";
    WriteOscillation(out, "heave", m.heave, false);
    WriteOscillation(out, "pitch", m.pitch, true);
    out << "reference:\n";
    out << "  point_x: " << Num(c.reference.point_x) << "\n";
    out << "simulation:\n";
    out << "  steps: " << s.steps << "\n";
    out << "  time_step: " << Num(s.time_step) << "\n";
    out << "  wake:\n";
    out << "    rollup: " << Bool(s.rollup) << "\n";
    out << "    core_radius: " << Num(s.core_radius) << "\n";
    return;
  }
  out << "mode: 3d\n";
  out << "geometry:\n";
  for (const CaseComponent& comp : c.components) {
    if (const CaseWing* w = std::get_if<CaseWing>(&comp)) {
      WriteWing(out, *w);
    } else {
      WriteBody(out, std::get<CaseBody>(comp));
    }
  }
  out << "motion:\n";
  if (!m.table.empty()) {
    out << "  table: " << Quoted(m.table) << "\n";
  } else {
    out << "  speed: " << Num(m.speed) << "\n";
    out << "  alpha_deg: " << Num(m.alpha_deg) << "\n";
    out << "  beta_deg: " << Num(m.beta_deg) << "\n";
  }
  out << "  pivot: " << Vec(m.pivot) << "\n";
  out << "  freestream: " << Vec(m.freestream) << "\n";
  WriteOscillation(out, "heave", m.heave, false);
  WriteOscillation(out, "pitch", m.pitch, true);
  if (m.rotation.present) {
    if (m.rotation.from_rpm) {
      out << "  rotation: {rpm: " << Num(m.rotation.rpm) << ", axis: " << m.rotation.axis << "}\n";
    } else {
      out << "  rotation: {rates_deg_s: " << Vec(m.rotation.rates_deg_s) << "}\n";
    }
  }
  if (m.coning) out << "  coning: {rate_deg_s: " << Num(m.coning_rate_deg_s) << "}\n";
  const CaseReference& r = c.reference;
  out << "reference:\n";
  out << "  area: " << Num(r.area) << "\n";
  out << "  chord: " << Num(r.chord) << "\n";
  out << "  span: " << Num(r.span) << "\n";
  out << "  speed: " << Num(r.speed) << "\n";
  out << "  point: " << Vec(r.point) << "\n";
  out << "simulation:\n";
  out << "  steps: " << s.steps << "\n";
  out << "  time_step: " << Num(s.time_step) << "\n";
  out << "  wake:\n";
  out << "    rollup: " << Bool(s.rollup) << "\n";
  out << "    max_rows: " << s.max_rows << "\n";
  out << "    core_radius: " << Num(s.core_radius) << "\n";
  out << "  far_field_factor: " << Num(s.far_field_factor) << "\n";
  out << "  max_node_step_chords: " << Num(s.max_node_step_chords) << "\n";
  const CaseOutputs& o = c.outputs;
  out << "outputs:\n";
  out << "  sections: " << Bool(o.sections) << "\n";
  out << "  chordwise_stations: [";
  for (size_t i = 0; i < o.chordwise_stations.size(); ++i) {
    out << (i ? ", " : "") << Num(o.chordwise_stations[i]);
  }
  out << "]\n";
  out << "  sections_every: " << o.sections_every << "\n";
  out << "  view: " << o.view << "\n";
  out << "  camera: [";
  for (size_t i = 0; i < o.camera.size(); ++i) out << (i ? ", " : "") << Num(o.camera[i]);
  out << "]\n";
  out << "  image_size: [" << o.image_width << ", " << o.image_height << "]\n";
}

}  // namespace upanel
