#include "solver/loads/blade_chordwise.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace upanel {

BladeStationCut BladeChordwise(const Mesh& mesh, const std::vector<Panel>& panels,
                               const std::vector<double>& cp,
                               const std::vector<SectionLoad>& sections, double v_ref,
                               int component, double radius, double r_over_radius) {
  const Component& comp = mesh.components.at(component);
  // The strips with a local speed, root to tip.
  std::vector<const SectionLoad*> strips;
  for (const SectionLoad& s : sections)
    if (s.component == component && s.local_speed > 0.0) strips.push_back(&s);
  if (strips.empty()) {
    throw std::invalid_argument("BladeChordwise: component '" + comp.name + "' has no strips");
  }
  std::sort(strips.begin(), strips.end(), [](const SectionLoad* a, const SectionLoad* b) {
    return a->span_station < b->span_station;
  });
  const size_t n = comp.strips.at(strips.front()->strip).panels.size();
  for (const SectionLoad* s : strips) {
    if (comp.strips.at(s->strip).panels.size() != n) {
      throw std::invalid_argument("BladeChordwise: the strips of component '" + comp.name +
                                  "' differ in their panel count");
    }
  }

  BladeStationCut cut;
  cut.component = component;
  cut.r_over_radius = r_over_radius;
  cut.radius = r_over_radius * radius;
  const SectionLoad* inner = strips.front();
  const SectionLoad* outer = strips.front();
  double w = 0.0;
  if (cut.radius >= strips.back()->span_station) {
    inner = outer = strips.back();
  } else if (cut.radius > strips.front()->span_station) {
    const auto above = std::upper_bound(
        strips.begin(), strips.end(), cut.radius,
        [](double r, const SectionLoad* s) { return r < s->span_station; });
    outer = *above;
    inner = *(above - 1);
    w = (cut.radius - inner->span_station) / (outer->span_station - inner->span_station);
  }
  cut.inner_station = inner->span_station;
  cut.outer_station = outer->span_station;
  cut.outer_weight = w;
  cut.local_speed = (1.0 - w) * inner->local_speed + w * outer->local_speed;

  const ChordwiseCut a = StripChordwise(mesh, panels, cp, component, inner->strip);
  const ChordwiseCut b = StripChordwise(mesh, panels, cp, component, outer->strip);
  const double to_local_a = (v_ref / inner->local_speed) * (v_ref / inner->local_speed);
  const double to_local_b = (v_ref / outer->local_speed) * (v_ref / outer->local_speed);
  for (size_t k = 0; k < n; ++k) {
    ChordwisePoint p = a.points[k];
    p.x_over_c = (1.0 - w) * a.points[k].x_over_c + w * b.points[k].x_over_c;
    p.cp = (1.0 - w) * a.points[k].cp * to_local_a + w * b.points[k].cp * to_local_b;
    cut.points.push_back(p);
  }
  return cut;
}

}  // namespace upanel
