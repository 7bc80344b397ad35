#include "tools/cli/transpiration_report.h"

#include <cstdio>

namespace upanel {

void PrintTranspirationBalance(const std::vector<TranspirationPatch>& patches, double net_flow,
                               bool closes) {
  if (patches.empty()) return;
  for (const TranspirationPatch& p : patches) {
    std::printf("upanel: transpiration %s: %zu panels, %.6g m^2 at %.6g m/s: %.6g m^3/s\n",
                p.name.c_str(), p.panels.size(), p.area, p.normal_velocity, p.flow);
  }
  std::printf("upanel: transpiration net %.6g m^3/s%s\n", net_flow, closes ? " (closes)" : "");
  if (!closes) {
    std::fprintf(stderr,
                 "upanel: warning: the transpiration does not close: the net flow out of the body "
                 "is %.6g m^3/s (inlets and exhausts unbalanced)\n",
                 net_flow);
  }
}

}  // namespace upanel
