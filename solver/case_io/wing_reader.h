// The case file's `wing:` component (internal to solver/case_io): ReadWing checks the entry and
// fills a CaseWing, WingMesh builds it with WingBuilder (solver/geometry/wing_builder.h), either
// failing with the entry's position.
#pragma once

#include "solver/case_io/case_loader.h"
#include "solver/geometry/mesh.h"
#include "solver/geometry/wing_builder.h"

namespace upanel::case_reading {

CaseWing ReadWing(const Loader& L, const CaseNode& n);
// The builder's options for the wing (its airfoils read), failing at `at` for a planform the
// builder refuses; for WingMesh and for a fuselage's JunctionBuilder.
WingOptions CaseWingOptions(const Loader& L, const CaseWing& w, const CaseNode& at);
// `at`: the wing's entry, where a wing the builder refuses is reported.
Mesh WingMesh(const Loader& L, const CaseWing& w, const CaseNode& at);

}  // namespace upanel::case_reading
