// `upanel mesh CASE --out DIR [--set key.path=value]...`: builds a case's panel mesh without
// running it, so that a user can look at the geometry and check it first. Writes DIR/mesh.msh
// (Gmsh MSH 4.1: components, faces and shedding lines as physical groups, solver/case_io/
// msh_writer.h), DIR/case.yaml (the resolved case) and, with the render library, DIR/mesh.vtp
// and DIR/mesh_lines.vtp (render/vtk_export.h's WriteMeshVtp), each under a temporary name
// renamed when complete. Reports the components, the closed surfaces, the shedding lines and the
// transpiration balance on stdout.
// Exit status: 0 written; 1 a case that cannot be built (the CaseError message alone on stderr,
// nothing written) or an I/O failure; 2 usage errors; a 2-D case has no panel mesh (1).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace upanel {

struct MeshCommandOptions {
  std::string case_path;
  std::string out_dir;
  std::vector<std::string> overrides;
};

CLI::App* AddMeshCommand(CLI::App& app, std::function<int()>* run);
int MeshCommand(const MeshCommandOptions& options);

}  // namespace upanel
