// The case file's `mesh:` component (internal to solver/case_io): a Gmsh .msh file whose
// physical groups name its components, faces and shedding lines (msh_reader.h says how).
// ReadMeshFile checks the entry; MeshFileMesh reads the file, failing at the entry with the
// reader's message (the group, element or node that is wrong).
#pragma once

#include "solver/case_io/case_loader.h"
#include "solver/geometry/mesh.h"

namespace upanel::case_reading {

CaseMeshFile ReadMeshFile(const Loader& L, const CaseNode& n);
Mesh MeshFileMesh(const CaseMeshFile& m, const CaseNode& at);

}  // namespace upanel::case_reading
