#include "tools/cli/mesh_command.h"

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>

#include "solver/case_io/atomic_file.h"
#include "solver/case_io/case_file.h"
#include "solver/case_io/msh_writer.h"
#include "solver/geometry/mesh_check.h"
#include "tools/cli/transpiration_report.h"
#ifdef UPANEL_HAVE_RENDER
#include "render/vtk_export.h"
#endif

namespace upanel {

CLI::App* AddMeshCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<MeshCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "mesh", "Build a case's panel mesh without running it (mesh.msh, mesh.vtp) to check it");
  cmd->add_option("CASE", options->case_path, "Case file (YAML)")->required();
  cmd->add_option("--out", options->out_dir, "Output folder, created if missing")->required();
  cmd->add_option("--set", options->overrides,
                  "Override a case value before validation, key.path=value; repeatable")
      ->allow_extra_args(false);
  cmd->callback([options, run] { *run = [options] { return MeshCommand(*options); }; });
  return cmd;
}

int MeshCommand(const MeshCommandOptions& options) {
  try {
    const Case c = LoadCase(options.case_path, options.overrides);
    if (c.mode != CaseMode::k3D) {
      std::fprintf(stderr, "%s: a 2-D case has no panel mesh (mode 2d)\n", c.path.c_str());
      return 1;
    }
    std::filesystem::create_directories(options.out_dir);
    {
      AtomicFile msh(options.out_dir, "mesh.msh");
      WriteMsh(c.mesh, msh.stream());
      msh.Commit();
      AtomicFile yaml(options.out_dir, "case.yaml");
      WriteResolvedCase(c, yaml.stream());
      yaml.Commit();
    }
    std::string written = "mesh.msh case.yaml";
#ifdef UPANEL_HAVE_RENDER
    std::string error;
    const std::filesystem::path dir(options.out_dir);
    if (!render::WriteMeshVtp(c.mesh, (dir / "mesh.vtp").string(), (dir / "mesh_lines.vtp").string(),
                              &error)) {
      std::fprintf(stderr, "upanel: %s\n", error.c_str());
      return 1;
    }
    written += " mesh.vtp mesh_lines.vtp";
#endif
    const Mesh& m = c.mesh;
    std::printf("upanel: case '%s': %d panels, %d nodes\n", c.name.c_str(), m.PanelCount(),
                m.NodeCount());
    for (const Component& comp : m.components) {
      std::printf("upanel:   component %s: %d panels%s%s\n", comp.name.c_str(), comp.panel_count,
                  comp.thin ? ", a thin sheet" : "", comp.lifting ? ", lifting" : "");
    }
    // CheckMesh passed when the case loaded: every surface below is closed (sheets aside).
    for (const std::vector<int>& surface : ClosedSurfaces(m)) {
      if (m.components[surface.front()].thin) continue;
      std::string names;
      for (int k : surface) names += (names.empty() ? "" : " + ") + m.components[k].name;
      std::printf("upanel:   closed surface %s: volume %.6g m^3\n", names.c_str(),
                  SurfaceVolume(m, surface));
    }
    for (const SheddingLine& line : m.shedding_lines) {
      std::printf("upanel:   shedding line %s: %zu edges%s\n", line.name.c_str(),
                  line.upper_panels.size(),
                  line.start_path.size() + line.end_path.size() > 0 ? ", its wake edge on the body"
                                                                    : "");
    }
    PrintTranspirationBalance(c.transpiration_patches, c.NetTranspirationFlow(),
                              c.TranspirationCloses());
    std::printf("upanel: wrote %s in %s\n", written.c_str(), options.out_dir.c_str());
    return 0;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "upanel: %s\n", e.what());
    return 1;
  }
}

}  // namespace upanel
