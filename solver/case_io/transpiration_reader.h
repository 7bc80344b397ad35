// The case file's `transpiration:` list (internal to solver/case_io): ReadTranspiration checks each
// patch, ApplyTranspiration finds its panels on the built mesh, sets Mesh::transpiration and fills
// Case::transpiration_patches, failing at the patch that is wrong.
#pragma once

#include <vector>

#include "solver/case_io/case_loader.h"

namespace upanel::case_reading {

std::vector<CaseTranspiration> ReadTranspiration(const CaseNode& n);

// After the mesh is built and motion.speed is read; `n` is the `transpiration:` node.
void ApplyTranspiration(const CaseNode& n, Case* c);

}  // namespace upanel::case_reading
