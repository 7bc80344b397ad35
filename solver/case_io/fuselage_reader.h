// The case file's `fuselage:` component (internal to solver/case_io): ReadFuselage checks the entry
// and fills a CaseFuselage; FuselageMesh builds it, with the wings joined to it, through
// JunctionBuilder (solver/geometry/junction_builder.h), failing at the entry that is wrong.
#pragma once

#include <vector>

#include "solver/case_io/case_loader.h"
#include "solver/geometry/mesh.h"
#include "solver/geometry/wing_builder.h"

namespace upanel::case_reading {

CaseFuselage ReadFuselage(const CaseNode& n);

// The builder's options: the sections moved by `position`.
FuselageOptions CaseFuselageOptions(const CaseFuselage& f);

// One wing joined to the fuselage: its builder options and its entry (where a wing that cannot join
// is reported).
struct JoinedWing {
  WingOptions options;
  CaseNode at;
};

// The fuselage (component 0 of the result) and its joined wings after it, one assembly; `at` is the
// fuselage's entry.
Mesh FuselageMesh(const CaseFuselage& f, const std::vector<JoinedWing>& wings, const CaseNode& at);

}  // namespace upanel::case_reading
