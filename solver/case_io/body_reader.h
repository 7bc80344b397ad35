// The case file's `body:` component (internal to solver/case_io): ReadBody checks the entry and
// fills a CaseBody, BodyMesh builds it with BodyOfRevolution
// (solver/geometry/body_of_revolution.h), either failing with the entry's position.
#pragma once

#include "solver/case_io/case_loader.h"
#include "solver/geometry/mesh.h"

namespace upanel::case_reading {

CaseBody ReadBody(const CaseNode& n);
// `at`: the body's entry, where a body the builder refuses is reported.
Mesh BodyMesh(const CaseBody& b, const CaseNode& at);

}  // namespace upanel::case_reading
