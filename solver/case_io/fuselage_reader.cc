#include "solver/case_io/fuselage_reader.h"

#include <cstdio>
#include <stdexcept>

#include "solver/geometry/junction_builder.h"

namespace upanel::case_reading {

namespace {

// nose: / base: {shape: pointed | rounded | flat, length}; length required unless flat. A base
// (`shed` given) may also say shed: true, for a flat one only.
void ReadEnd(const CaseNode& n, FuselageEnd fallback, FuselageEnd* end, double* length,
             bool* shed = nullptr) {
  *end = fallback;
  *length = 0.0;
  std::vector<std::string> keys = {"shape", "length"};
  if (shed != nullptr) keys.push_back("shed");
  std::string expected = "a map {shape: pointed | rounded | flat";
  for (size_t k = 1; k < keys.size(); ++k) expected += ", " + keys[k];
  expected += "}";
  if (n.missing()) {
    if (fallback != FuselageEnd::kFlat) n.Fail(expected);
    return;
  }
  n.RequireMap(expected);
  n.CheckKeys(keys);
  if (n.Has("shape")) {
    const std::string shape = n["shape"].String("pointed, rounded or flat");
    if (shape == "pointed") {
      *end = FuselageEnd::kPointed;
    } else if (shape == "rounded") {
      *end = FuselageEnd::kRounded;
    } else if (shape == "flat") {
      *end = FuselageEnd::kFlat;
    } else {
      n["shape"].Fail("pointed, rounded or flat");
    }
  }
  if (shed != nullptr && n.Has("shed")) {
    *shed = n["shed"].Bool();
    if (*shed && *end != FuselageEnd::kFlat)
      n["shed"].Fail("shed only on a flat base (its rim is where the wake leaves)",
                     "a " + n["shape"].String("") + " base");
  }
  if (*end == FuselageEnd::kFlat) {
    if (n.Has("length")) n["length"].Fail("no length for a flat end (it is a disc)", "one");
    return;
  }
  *length =
      n["length"].Number("a number > 0 [m] (the length of a pointed or rounded end)", Positive);
}

}  // namespace

CaseFuselage ReadFuselage(const CaseNode& n) {
  n.RequireMap("a map of fuselage settings");
  n.CheckKeys({"name", "sections", "nose", "base", "position", "axial_panels",
               "circumferential_panels", "disc_rings"});
  CaseFuselage f;
  if (n.Has("name")) f.name = ReadName(n["name"]);
  const CaseNode s = n["sections"];
  const std::string expected = "a list of at least 2 sections {x, width, height, z, exponent}";
  if (!s.IsList() || s.size() < 2) s.Fail(expected);
  for (int i = 0; i < s.size(); ++i) {
    const CaseNode e = s[i];
    e.RequireMap("a section {x, width, height, z (0), exponent (2)}");
    e.CheckKeys({"x", "width", "height", "z", "exponent"});
    FuselageSection sec;
    sec.x = e["x"].Number(kNumber);
    if (i > 0 && !(sec.x > f.sections.back().x)) {
      char previous[32];
      std::snprintf(previous, sizeof previous, "%.6g", f.sections.back().x);
      e["x"].Fail("an x greater than the previous section's (" + std::string(previous) + ")");
    }
    sec.width = e["width"].Number("a number > 0 [m] (the full width)", Positive);
    sec.height = e["height"].Number("a number > 0 [m] (the full height)", Positive);
    sec.z = e.NumberOr("z", 0.0, kNumber);
    sec.exponent = e.NumberOr("exponent", 2.0, "a number in [1, 10] (2: an ellipse)",
                              [](double v) { return v >= 1.0 && v <= 10.0; });
    f.sections.push_back(sec);
  }
  ReadEnd(n["nose"], FuselageEnd::kPointed, &f.nose, &f.nose_length);
  ReadEnd(n["base"], FuselageEnd::kFlat, &f.base, &f.base_length, &f.shed_base);
  f.position = n.Vector3Or("position", Vec3::Zero(), kVector3);
  if (f.position.y() != 0.0) {
    n["position"].Fail("a position with y = 0 (a fuselage lies on the symmetry plane)");
  }
  f.axial_panels = n.IntegerOr("axial_panels", 24, "an integer >= 4", [](int v) { return v >= 4; });
  f.circumferential_panels = n.IntegerOr("circumferential_panels", 24, "an even integer >= 6",
                                         [](int v) { return v >= 6 && v % 2 == 0; });
  f.disc_rings = n.IntegerOr("disc_rings", 3, "an integer >= 1", [](int v) { return v >= 1; });
  return f;
}

FuselageOptions CaseFuselageOptions(const CaseFuselage& f) {
  FuselageOptions o;
  o.name = f.name;
  o.sections = f.sections;
  for (FuselageSection& s : o.sections) {
    s.x += f.position.x();
    s.z += f.position.z();
  }
  o.nose = f.nose;
  o.nose_length = f.nose_length;
  o.base = f.base;
  o.base_length = f.base_length;
  o.axial_intervals = f.axial_panels;
  o.circumferential_intervals = f.circumferential_panels;
  o.disc_rings = f.disc_rings;
  o.shed_base = f.shed_base;
  return o;
}

Mesh FuselageMesh(const CaseFuselage& f, const std::vector<JoinedWing>& wings, const CaseNode& at) {
  std::vector<WingOptions> options;
  for (const JoinedWing& w : wings) options.push_back(w.options);
  std::string message;
  try {
    return JunctionBuilder(CaseFuselageOptions(f), options).Build();
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  // A message about one wing ("wing <name>: ...") is reported at that wing's entry.
  for (const JoinedWing& w : wings) {
    const std::string prefix = "wing " + w.options.name + ": ";
    if (message.rfind(prefix, 0) == 0) {
      w.at.Fail("a wing that can join fuselage '" + f.name + "'", message.substr(prefix.size()));
    }
  }
  at.Fail("a fuselage the builder accepts, with its joined wings", message);
}

}  // namespace upanel::case_reading
