#include "solver/case_io/transpiration_reader.h"

#include <cmath>

#include "solver/geometry/panel.h"

namespace upanel::case_reading {

std::vector<CaseTranspiration> ReadTranspiration(const CaseNode& n) {
  std::vector<CaseTranspiration> out;
  if (n.missing()) return out;
  const std::string expected =
      "a list of patches {name, component, face | box, velocity_ratio | normal_velocity}";
  if (!n.IsList()) n.Fail(expected);
  for (int i = 0; i < n.size(); ++i) {
    const CaseNode p = n[i];
    p.RequireMap("a patch {name, component, face | box, velocity_ratio | normal_velocity}");
    p.CheckKeys({"name", "component", "face", "box", "velocity_ratio", "normal_velocity"});
    CaseTranspiration t;
    t.name = p.Has("name") ? ReadName(p["name"]) : "patch" + std::to_string(i);
    for (const CaseTranspiration& other : out) {
      if (other.name == t.name) p["name"].Fail("a patch name used once", "'" + t.name + "' again");
    }
    t.component = ReadName(p["component"]);
    if (p.Has("face") == p.Has("box")) {
      p.Fail("exactly one of face (a component's named face) or box {min, max}",
             p.Has("face") ? "both" : "neither");
    }
    if (p.Has("face")) {
      t.face = ReadName(p["face"]);
    } else {
      const CaseNode b = p["box"];
      b.RequireMap("a box {min: [x, y, z], max: [x, y, z]} in body axes [m]");
      b.CheckKeys({"min", "max"});
      t.box_min = b["min"].Vector3(kVector3);
      t.box_max = b["max"].Vector3(kVector3);
      for (int k = 0; k < 3; ++k) {
        if (!(t.box_max[k] > t.box_min[k])) {
          b["max"].Fail("a max above min in every coordinate",
                        "not in " + std::string(1, "xyz"[k]));
        }
      }
    }
    if (p.Has("velocity_ratio") == p.Has("normal_velocity")) {
      p.Fail(
          "exactly one of velocity_ratio (of motion.speed) or normal_velocity [m/s], outward "
          "positive",
          p.Has("velocity_ratio") ? "both" : "neither");
    }
    t.relative = p.Has("velocity_ratio");
    t.value =
        t.relative ? p["velocity_ratio"].Number(kNumber) : p["normal_velocity"].Number(kNumber);
    out.push_back(t);
  }
  return out;
}

void ApplyTranspiration(const CaseNode& n, Case* c) {
  if (c->transpiration.empty()) return;
  const std::vector<Panel> panels = BuildPanels(c->mesh, c->mesh.nodes_body);
  c->mesh.transpiration.assign(c->mesh.PanelCount(), 0.0);
  std::vector<int> owner(c->mesh.PanelCount(), -1);
  for (size_t i = 0; i < c->transpiration.size(); ++i) {
    const CaseTranspiration& t = c->transpiration[i];
    const CaseNode at = n[static_cast<int>(i)];
    const Component* comp = nullptr;
    std::string names;
    for (const Component& x : c->mesh.components) {
      if (x.name == t.component) comp = &x;
      names += (names.empty() ? "" : ", ") + x.name;
    }
    if (comp == nullptr)
      at["component"].Fail("a component of the mesh (" + names + ")", "'" + t.component + "'");
    TranspirationPatch patch;
    patch.name = t.name;
    if (!t.face.empty()) {
      const PanelGroup* face = nullptr;
      std::string faces;
      for (const PanelGroup& g : comp->faces) {
        if (g.name == t.face) face = &g;
        faces += (faces.empty() ? "" : ", ") + g.name;
      }
      if (face == nullptr) {
        at["face"].Fail(faces.empty()
                            ? "a named face, but '" + t.component +
                                  "' has none (a fuselage's flat nose or base is one; or use a box)"
                            : "a face of '" + t.component + "' (" + faces + ")",
                        "'" + t.face + "'");
      }
      patch.panels = face->panels;
    } else {
      for (int p = comp->first_panel; p < comp->first_panel + comp->panel_count; ++p) {
        const Vec3& x = panels[p].centroid;
        if ((x.array() >= t.box_min.array()).all() && (x.array() <= t.box_max.array()).all()) {
          patch.panels.push_back(p);
        }
      }
      if (patch.panels.empty()) {
        at["box"].Fail("a box holding the centroid of at least one panel of '" + t.component + "'",
                       "none inside");
      }
    }
    if (t.relative && !(c->motion.speed > 0.0)) {
      at["velocity_ratio"].Fail(
          "normal_velocity [m/s] when motion.speed is 0 (a ratio of it would be 0)");
    }
    patch.normal_velocity = t.relative ? t.value * c->motion.speed : t.value;
    for (int p : patch.panels) {
      if (owner[p] >= 0) {
        at.Fail("a patch that shares no panel with another",
                "panel " + std::to_string(p - comp->first_panel) + " of '" + t.component +
                    "' also in patch '" + c->transpiration[owner[p]].name + "'");
      }
      owner[p] = static_cast<int>(i);
      c->mesh.transpiration[p] = patch.normal_velocity;
      patch.area += panels[p].area;
    }
    patch.flow = patch.normal_velocity * patch.area;
    c->transpiration_patches.push_back(std::move(patch));
  }
}

}  // namespace upanel::case_reading
