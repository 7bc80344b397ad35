// WriteResolvedCase (declared in case_file.h): the case's specification as YAML, every key
// present, written with yaml-cpp's emitter so that any string (a file name with ':', '#', quotes,
// leading spaces or non-ASCII letters) is quoted and escaped as YAML needs. Numbers are written in
// the shortest form that reads back to the same double (std::to_chars; the emitter's own double
// output rounds to a fixed precision), so a case written here loads to bit-identical solver
// inputs. Frequencies are written as omega, since a reduced frequency refers to a chord that the
// resolved reference values may have changed.
#include <charconv>
#include <initializer_list>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "solver/case_io/case_file.h"

namespace upanel {

namespace {

// A number as a plain scalar; to_chars never writes a form YAML would read as anything else.
std::string Num(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("0");
}

// Writes `key: value` pairs into the map being emitted.
class CaseEmitter {
 public:
  YAML::Emitter& out() { return out_; }

  CaseEmitter& Key(const char* key) {
    out_ << YAML::Key << key << YAML::Value;
    return *this;
  }
  void Number(const char* key, double v) { Key(key).out_ << Num(v); }
  void Integer(const char* key, int v) { Key(key).out_ << v; }
  void Bool(const char* key, bool v) { Key(key).out_ << v; }
  void Text(const char* key, const std::string& v) { Key(key).out_ << v; }
  void Numbers(const char* key, const double* v, size_t n) {
    Key(key).out_ << YAML::Flow << YAML::BeginSeq;
    for (size_t i = 0; i < n; ++i) out_ << Num(v[i]);
    out_ << YAML::EndSeq;
  }
  void Vector(const char* key, const Vec3& v) { Numbers(key, v.data(), 3); }
  void BeginMap(const char* key) { Key(key).out_ << YAML::BeginMap; }
  void BeginFlowMap(const char* key) { Key(key).out_ << YAML::Flow << YAML::BeginMap; }
  void EndMap() { out_ << YAML::EndMap; }

  void Airfoil(const char* key, const CaseAirfoil& a) {
    if (a.flat) {
      Text(key, "flat");
    } else if (a.plate_thickness > 0.0) {
      BeginFlowMap(key);
      BeginFlowMap("bevelled_plate");
      Number("thickness", a.plate_thickness);
      Number("bevel", a.plate_bevel);
      EndMap();
      EndMap();
    } else if (a.naca.empty()) {
      BeginFlowMap(key);
      Text("file", a.file);
      EndMap();
    } else {
      Text(key, "naca" + a.naca);
    }
  }

 private:
  YAML::Emitter out_;
};

const char* SpacingName(Spacing s) { return s == Spacing::kCosine ? "cosine" : "uniform"; }

void WriteOscillation(CaseEmitter& e, const char* key, const CaseOscillation& o, bool pitch) {
  if (!o.present) return;
  e.BeginMap(key);
  if (pitch) {
    e.Number("mean_deg", o.mean);
    e.Number("amplitude_deg", o.amplitude);
  } else {
    e.Number("amplitude", o.amplitude);
  }
  if (o.omega > 0.0) {
    e.Number("omega", o.omega);
    if (o.from_reduced_frequency) {
      e.out() << YAML::Comment("from reduced_frequency " + Num(o.reduced_frequency));
    }
  }
  e.Number("phase_deg", o.phase_deg);
  e.EndMap();
}

void WriteWing(CaseEmitter& e, const CaseWing& w) {
  e.BeginMap("wing");
  e.Text("name", w.name);
  // planform: delta is written resolved, as the tapered keys it sets (taper 0).
  if (w.use_sections) {
    e.Key("sections").out() << YAML::BeginSeq;
    for (const CaseWingSection& s : w.sections) {
      e.out() << YAML::Flow << YAML::BeginMap;
      e.Vector("le", s.leading_edge);
      e.Number("chord", s.chord);
      e.Number("twist_deg", s.twist_deg);
      e.Airfoil("airfoil", s.airfoil);
      e.EndMap();
    }
    e.out() << YAML::EndSeq;
  } else {
    e.Airfoil("airfoil", w.airfoil);
    e.Number("span", w.span);
    e.Number("root_chord", w.root_chord);
    e.Number("taper", w.taper);
    e.Number("sweep_deg", w.sweep_deg);
    e.Number("dihedral_deg", w.dihedral_deg);
    e.Number("twist_deg", w.twist_deg);
  }
  e.Number("incidence_deg", w.incidence_deg);
  e.Vector("position", w.position);
  e.Bool("mirror", w.mirror);
  e.Bool("thin", w.thin);
  e.Integer("chordwise_panels", w.chordwise_panels);
  e.Integer("spanwise_panels", w.spanwise_panels);
  e.Text("chordwise_spacing", SpacingName(w.chordwise_spacing));
  e.Text("spanwise_spacing", SpacingName(w.spanwise_spacing));
  e.Key("shedding").out() << YAML::Flow << YAML::BeginSeq << "trailing_edge";
  if (w.shed_leading_edge) e.out() << "leading_edge";
  e.out() << YAML::EndSeq;
  if (!w.separation_lines.empty()) {
    e.Key("separation_lines").out() << YAML::BeginSeq;
    for (const std::vector<Vec3>& line : w.separation_lines) {
      e.out() << YAML::Flow << YAML::BeginSeq;
      for (const Vec3& x : line) e.out() << YAML::Flow << YAML::BeginSeq << Num(x.x()) << Num(x.y()) << Num(x.z()) << YAML::EndSeq;
      e.out() << YAML::EndSeq;
    }
    e.out() << YAML::EndSeq;
  }
  if (!w.joined_to.empty()) e.Text("joined_to", w.joined_to);
  e.EndMap();
}

const char* FuselageEndName(FuselageEnd end) {
  switch (end) {
    case FuselageEnd::kPointed: return "pointed";
    case FuselageEnd::kRounded: return "rounded";
    case FuselageEnd::kFlat: return "flat";
  }
  return "flat";
}

void WriteFuselage(CaseEmitter& e, const CaseFuselage& f) {
  e.BeginMap("fuselage");
  e.Text("name", f.name);
  e.Key("sections").out() << YAML::BeginSeq;
  for (const FuselageSection& s : f.sections) {
    e.out() << YAML::Flow << YAML::BeginMap;
    e.Number("x", s.x);
    e.Number("width", s.width);
    e.Number("height", s.height);
    e.Number("z", s.z);
    e.Number("exponent", s.exponent);
    e.EndMap();
  }
  e.out() << YAML::EndSeq;
  const std::pair<const char*, std::pair<FuselageEnd, double>> ends[] = {
      {"nose", {f.nose, f.nose_length}}, {"base", {f.base, f.base_length}}};
  for (const auto& [key, end] : ends) {
    e.BeginFlowMap(key);
    e.Text("shape", FuselageEndName(end.first));
    if (end.first != FuselageEnd::kFlat) e.Number("length", end.second);
    if (std::string(key) == "base" && f.shed_base) e.Bool("shed", true);
    e.EndMap();
  }
  e.Vector("position", f.position);
  e.Integer("axial_panels", f.axial_panels);
  e.Integer("circumferential_panels", f.circumferential_panels);
  e.Integer("disc_rings", f.disc_rings);
  e.EndMap();
}

void WriteBody(CaseEmitter& e, const CaseBody& b) {
  e.BeginMap("body");
  e.Text("name", b.name);
  switch (b.shape) {
    case CaseBody::Shape::kProfile:
      e.Key("profile").out() << YAML::Flow << YAML::BeginSeq;
      for (const Vec2& p : b.profile) {
        e.out() << YAML::Flow << YAML::BeginSeq << Num(p.x()) << Num(p.y()) << YAML::EndSeq;
      }
      e.out() << YAML::EndSeq;
      break;
    case CaseBody::Shape::kEllipsoid:
      e.BeginFlowMap("ellipsoid");
      e.Number("a", b.semi_axis_x);
      e.Number("b", b.semi_axis_r);
      e.EndMap();
      break;
    case CaseBody::Shape::kSphere:
      e.BeginFlowMap("sphere");
      e.Number("radius", b.radius);
      e.EndMap();
      break;
  }
  e.Vector("position", b.position);
  e.Integer("axial_panels", b.axial_panels);
  e.Integer("circumferential_panels", b.circumferential_panels);
  e.EndMap();
}

// A constant chord as `chord`, a taper as root_chord and tip_chord (either reads back to the
// same two values); the rate as it was given, rpm or omega.
void WriteRotor(CaseEmitter& e, const CaseRotor& r) {
  e.BeginMap("rotor");
  e.Text("name", r.name);
  e.Integer("blades", r.blades);
  e.Number("radius", r.radius);
  e.Number("root_cutout", r.root_cutout);
  if (r.root_chord == r.tip_chord) {
    e.Number("chord", r.root_chord);
  } else {
    e.Number("root_chord", r.root_chord);
    e.Number("tip_chord", r.tip_chord);
  }
  e.Airfoil("airfoil", r.airfoil);
  e.Bool("thin", r.thin);
  e.Number("collective_deg", r.collective_deg);
  e.Number("twist_deg", r.twist_deg);
  e.Number("precone_deg", r.precone_deg);
  e.Vector("hub", r.hub);
  e.Vector("axis", r.axis);
  if (r.from_rpm) {
    e.Number("rpm", r.rpm);
    e.out() << YAML::Comment("omega " + Num(r.omega) + " rad/s");
  } else {
    e.Number("omega", r.omega);
  }
  e.Text("direction", r.direction == RotorDirection::kCcw ? "ccw" : "cw");
  e.Integer("chordwise_panels", r.chordwise_panels);
  e.Integer("spanwise_panels", r.spanwise_panels);
  e.Text("chordwise_spacing", SpacingName(r.chordwise_spacing));
  e.Text("spanwise_spacing", SpacingName(r.spanwise_spacing));
  e.EndMap();
}

// 2-D runs have no wake rows to limit or shape and no far field.
void WriteSimulation(CaseEmitter& e, const CaseSimulation& s, bool three_d) {
  e.BeginMap("simulation");
  e.Integer("steps", s.steps);
  e.Number("time_step", s.time_step);
  e.BeginMap("wake");
  e.Bool("rollup", s.rollup);
  if (three_d) e.Integer("max_rows", s.max_rows);
  e.Number("core_radius", s.core_radius);
  if (three_d) {
    e.Number("core_growth_viscosity", s.core_growth_viscosity);
    e.Number("newest_row_fraction", s.newest_row_fraction);
    e.Text("solver", s.wake_solver);
    e.Number("accuracy", s.wake_accuracy);
    e.Text("far_wake", s.far_wake);
    e.Number("max_revolutions", s.max_revolutions);
    e.Number("surface_standoff", s.surface_standoff);
    e.Number("separation_standoff", s.separation_standoff);
    e.Integer("potential_rows", s.potential_rows);
    e.Number("own_potential_chords", s.own_potential_chords);
    e.Integer("junction_potential_points", s.junction_potential_points);
  }
  e.EndMap();
  if (three_d) {
    e.Number("far_field_factor", s.far_field_factor);
    e.Number("max_node_step_chords", s.max_node_step_chords);
    e.Text("compressibility", s.compressibility);
    e.Number("speed_of_sound", s.speed_of_sound);
  }
  e.Integer("checkpoint_every", s.checkpoint_every);
  e.EndMap();
}

void Write2D(CaseEmitter& e, const Case& c) {
  const CaseGeometry2D& g = c.geometry_2d;
  const CaseMotion& m = c.motion;
  e.Text("mode", "2d");
  e.BeginMap("geometry");
  e.Airfoil("airfoil", g.airfoil);
  e.Integer("panels", g.panels);
  e.Number("chord", g.chord);
  e.EndMap();
  e.BeginMap("motion");
  e.Number("speed", m.speed);
  e.Number("alpha_deg", m.alpha_deg);
  e.Number("pivot_x", m.pivot_x);
  WriteOscillation(e, "heave", m.heave, false);
  WriteOscillation(e, "pitch", m.pitch, true);
  e.EndMap();
  e.BeginMap("reference");
  e.Number("point_x", c.reference.point_x);
  e.EndMap();
  WriteSimulation(e, c.simulation, false);
}

void Write3D(CaseEmitter& e, const Case& c) {
  const CaseMotion& m = c.motion;
  e.Text("mode", "3d");
  e.Key("geometry").out() << YAML::BeginSeq;
  for (const CaseComponent& comp : c.components) {
    e.out() << YAML::BeginMap;
    if (const CaseWing* w = std::get_if<CaseWing>(&comp)) {
      WriteWing(e, *w);
    } else if (const CaseRotor* r = std::get_if<CaseRotor>(&comp)) {
      WriteRotor(e, *r);
    } else if (const CaseFuselage* f = std::get_if<CaseFuselage>(&comp)) {
      WriteFuselage(e, *f);
    } else if (const CaseMeshFile* m = std::get_if<CaseMeshFile>(&comp)) {
      e.BeginMap("mesh");
      e.Text("file", m->file);
      e.EndMap();
    } else {
      WriteBody(e, std::get<CaseBody>(comp));
    }
    e.EndMap();
  }
  e.out() << YAML::EndSeq;
  if (!c.transpiration.empty()) {
    e.Key("transpiration").out() << YAML::BeginSeq;
    for (const CaseTranspiration& t : c.transpiration) {
      e.out() << YAML::Flow << YAML::BeginMap;
      e.Text("name", t.name);
      e.Text("component", t.component);
      if (!t.face.empty()) {
        e.Text("face", t.face);
      } else {
        e.BeginFlowMap("box");
        e.Vector("min", t.box_min);
        e.Vector("max", t.box_max);
        e.EndMap();
      }
      e.Number(t.relative ? "velocity_ratio" : "normal_velocity", t.value);
      e.EndMap();
    }
    e.out() << YAML::EndSeq;
  }
  e.BeginMap("motion");
  if (!m.table.empty()) {
    e.Text("table", m.table);
  } else {
    e.Number("speed", m.speed);
    e.Number("alpha_deg", m.alpha_deg);
    e.Number("beta_deg", m.beta_deg);
  }
  e.Vector("pivot", m.pivot);
  e.Vector("freestream", m.freestream);
  WriteOscillation(e, "heave", m.heave, false);
  WriteOscillation(e, "pitch", m.pitch, true);
  if (m.rotation.present) {
    e.BeginFlowMap("rotation");
    if (m.rotation.from_rpm) {
      e.Number("rpm", m.rotation.rpm);
      e.Text("axis", std::string(1, m.rotation.axis));
    } else {
      e.Vector("rates_deg_s", m.rotation.rates_deg_s);
    }
    e.EndMap();
  }
  if (m.coning) {
    e.BeginFlowMap("coning");
    e.Number("rate_deg_s", m.coning_rate_deg_s);
    e.Text("about", m.coning_about_wind ? "wind" : "body_x");
    e.EndMap();
  }
  e.EndMap();
  const CaseReference& r = c.reference;
  e.BeginMap("reference");
  e.Number("area", r.area);
  e.Number("chord", r.chord);
  e.Number("span", r.span);
  e.Number("speed", r.speed);
  e.Vector("point", r.point);
  e.EndMap();
  WriteSimulation(e, c.simulation, true);
  const CaseOutputs& o = c.outputs;
  e.BeginMap("outputs");
  e.Bool("sections", o.sections);
  e.Numbers("chordwise_stations", o.chordwise_stations.data(), o.chordwise_stations.size());
  e.Numbers("spanwise_stations", o.spanwise_stations.data(), o.spanwise_stations.size());
  e.Numbers("rotor_stations", o.rotor_stations.data(), o.rotor_stations.size());
  e.Integer("sections_every", o.sections_every);
  e.Text("view", o.view);
  e.Numbers("camera", o.camera.data(), o.camera.size());
  e.Key("image_size").out() << YAML::Flow << YAML::BeginSeq << o.image_width << o.image_height
                            << YAML::EndSeq;
  e.BeginMap("probes");
  e.Text("frame", o.probes_body_frame ? "body" : "inertial");
  e.Key("points").out() << YAML::BeginSeq;
  for (const Vec3& p : o.probes) {
    e.out() << YAML::Flow << YAML::BeginSeq << Num(p.x()) << Num(p.y()) << Num(p.z()) << YAML::EndSeq;
  }
  e.out() << YAML::EndSeq;
  e.EndMap();
  e.Key("fields").out() << YAML::BeginSeq;
  for (const FieldSpec& f : o.fields) {
    e.out() << YAML::BeginMap;
    e.Text("name", f.name);
    e.Text("frame", f.body_frame ? "body" : "inertial");
    auto counts = [&](const char* key, std::initializer_list<int> n) {
      e.Key(key).out() << YAML::Flow << YAML::BeginSeq;
      for (int v : n) e.out() << v;
      e.out() << YAML::EndSeq;
    };
    switch (f.kind) {
      case FieldSpec::Kind::kPlane: {
        e.BeginMap("plane");
        e.Vector("origin", f.origin);
        e.Vector("normal", f.normal);
        const double size[2] = {f.width, f.height};
        e.Numbers("size", size, 2);
        counts("resolution", {f.nx, f.ny});
        e.EndMap();
        break;
      }
      case FieldSpec::Kind::kBox:
        e.BeginMap("box");
        e.Vector("min", f.min);
        e.Vector("max", f.max);
        counts("resolution", {f.nx, f.ny, f.nz});
        e.EndMap();
        break;
      case FieldSpec::Kind::kLine:
        e.BeginMap("line");
        e.Vector("from", f.from);
        e.Vector("to", f.to);
        e.Integer("points", f.nx);
        e.EndMap();
        break;
    }
    e.out() << YAML::EndMap;
  }
  e.out() << YAML::EndSeq;
  e.Integer("fields_every", o.fields_every);
  e.EndMap();
}

}  // namespace

void WriteResolvedCase(const Case& c, std::ostream& out) {
  CaseEmitter e;
  e.out() << YAML::Comment(std::string("Resolved by upanel ") + UPANEL_VERSION +
                           ": every setting written out, derived values included.");
  e.out() << YAML::BeginMap;
  e.Text("name", c.name);
  if (c.mode == CaseMode::k2D) {
    Write2D(e, c);
  } else {
    Write3D(e, c);
  }
  e.EndMap();
  if (!e.out().good()) {
    throw std::logic_error("WriteResolvedCase: unbalanced YAML: " + e.out().GetLastError());
  }
  out << e.out().c_str() << '\n';
}

}  // namespace upanel
