// The case file's `rotor:` component (internal to solver/case_io): ReadRotor checks the entry and
// fills a CaseRotor, RotorMesh builds its blades with BuildRotor
// (solver/geometry/rotor_builder.h), either failing with the entry's position.
#pragma once

#include "solver/case_io/case_loader.h"
#include "solver/geometry/mesh.h"
#include "solver/geometry/rotor_builder.h"

namespace upanel::case_reading {

CaseRotor ReadRotor(const Loader& L, const CaseNode& n);
// The builder's options in SI units and radians, all but the airfoil (which RotorMesh reads):
// what the reference defaults of a rotor case (DiskArea, TipSpeed, MeanChord) are taken from.
RotorOptions ToRotorOptions(const CaseRotor& r);
// `at`: the rotor's entry, where a rotor the builder refuses is reported.
Mesh RotorMesh(const Loader& L, const CaseRotor& r, const CaseNode& at);

}  // namespace upanel::case_reading
