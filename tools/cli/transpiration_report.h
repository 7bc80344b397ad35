// The mass-flow balance of a case's transpiration patches on the command line (`upanel run` and
// `upanel mesh`): each patch's flow on stdout, and a warning on stderr when the inlets and
// exhausts do not balance (Case::TranspirationCloses). Nothing for a case without patches.
#pragma once

#include <vector>

#include "solver/case_io/case_file.h"

namespace upanel {

void PrintTranspirationBalance(const std::vector<TranspirationPatch>& patches, double net_flow,
                               bool closes);

}  // namespace upanel
