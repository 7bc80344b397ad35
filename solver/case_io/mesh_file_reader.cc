#include "solver/case_io/mesh_file_reader.h"

#include <filesystem>

#include "solver/case_io/msh_reader.h"

namespace upanel::case_reading {

CaseMeshFile ReadMeshFile(const Loader& L, const CaseNode& n) {
  n.RequireMap("a map {file: PATH} (a Gmsh .msh mesh)");
  n.CheckKeys({"file"});
  CaseMeshFile m;
  m.file = L.ExistingFile(n["file"], "a Gmsh mesh file (.msh)");
  m.name = std::filesystem::path(m.file).stem().string();
  return m;
}

Mesh MeshFileMesh(const CaseMeshFile& m, const CaseNode& at) {
  if (!MshReadingAvailable()) {
    at["file"].Fail("a case without mesh files: this build has no Gmsh library (libgmsh-dev)",
                    "'" + m.file + "'");
  }
  try {
    return ReadMsh(m.file);
  } catch (const MshError& e) {
    at["file"].Fail("a mesh with its components, faces and shedding lines as physical groups",
                    e.what());
  }
}

}  // namespace upanel::case_reading
