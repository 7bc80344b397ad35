// Mesh import (`mesh: {file}` through the Gmsh library): the wing-body case's mesh written as
// MSH 4.1 (WriteMsh, as `upanel mesh` does) and read back is the same mesh, node for node and
// panel for panel, with its components, assembly, shedding lines and wake paths, and runs to the
// same loads to 1e-12 every step; malformed meshes (eight) are refused naming the group or
// element.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "solver/case_io/case_error.h"
#include "solver/case_io/case_file.h"
#include "solver/case_io/msh_reader.h"
#include "solver/case_io/msh_writer.h"
#include "solver/simulation/simulation.h"

namespace upanel {
namespace {

namespace fs = std::filesystem;

const std::string kCases = std::string(UPANEL_TEST_DATA_DIR) + "/cases/";

std::string WingBodyFromFile(const std::string& msh, int steps, double core_radius = 0.0) {
  char core[32];
  std::snprintf(core, sizeof core, "%.17g", core_radius);
  return "name: imported\ngeometry:\n  - mesh: {file: " + msh +
         "}\nmotion: {speed: 10.0, alpha_deg: 5}\nreference: {area: 6.0, chord: 1.0, span: 6.0, "
         "point: [1.75, 0, 0]}\nsimulation: {steps: " +
         std::to_string(steps) + ", time_step: 0.0125, wake: {solver: direct, core_radius: " +
         core + "}}\n";
}

fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("upanel_msh_" + name);
  fs::create_directories(dir);
  return dir;
}

// The wing-body as built, and with its fuselage's base flat and shedding (an open base's rim
// lines, which the reader recognises by their names and the face "base").
class MeshRoundTrip : public ::testing::TestWithParam<bool> {};

TEST_P(MeshRoundTrip, AWrittenMeshReadsBackToTheSameMeshAndTheSameLoads) {
  if (!MshReadingAvailable()) GTEST_SKIP() << "built without the Gmsh library";
  std::vector<std::string> overrides = {"simulation.steps=12"};
  if (GetParam()) overrides.push_back("geometry.0.fuselage.base={shape: flat, shed: true}");
  const Case built = LoadCase(kCases + "wing_body.yaml", overrides);
  const fs::path dir = Scratch(GetParam() ? "roundtrip_base" : "roundtrip");
  const std::string file = (dir / "mesh.msh").string();
  {
    std::ofstream out(file);
    WriteMsh(built.mesh, out);
  }
  // The derived core radius is a tenth of the mean chordwise panel at the trailing edges, which
  // a builder's strips give and a read mesh (no strips) takes from the edge panels' area over
  // their edge: the same core is given to both here.
  Simulation sa(built.mesh, Motion(built.motion_options), built.simulation_options);
  const Case read = LoadCaseFromString(
      WingBodyFromFile(file, 12, sa.options().wake.core_radius), (dir / "case.yaml").string());
  const Mesh& a = built.mesh;
  const Mesh& b = read.mesh;
  ASSERT_EQ(b.NodeCount(), a.NodeCount());
  for (int i = 0; i < a.NodeCount(); ++i) EXPECT_EQ(b.nodes_body[i], a.nodes_body[i]) << i;
  EXPECT_EQ(b.panels, a.panels);
  ASSERT_EQ(b.components.size(), a.components.size());
  for (size_t c = 0; c < a.components.size(); ++c) {
    EXPECT_EQ(b.components[c].name, a.components[c].name);
    EXPECT_EQ(b.components[c].first_panel, a.components[c].first_panel);
    EXPECT_EQ(b.components[c].panel_count, a.components[c].panel_count);
    EXPECT_EQ(b.components[c].thin, a.components[c].thin);
    EXPECT_EQ(b.components[c].assembly, a.components[c].assembly);
  }
  ASSERT_EQ(b.shedding_lines.size(), a.shedding_lines.size());
  for (size_t l = 0; l < a.shedding_lines.size(); ++l) {
    EXPECT_EQ(b.shedding_lines[l].name, a.shedding_lines[l].name);
    EXPECT_EQ(b.shedding_lines[l].nodes, a.shedding_lines[l].nodes);
    EXPECT_EQ(b.shedding_lines[l].upper_panels, a.shedding_lines[l].upper_panels);
    EXPECT_EQ(b.shedding_lines[l].lower_panels, a.shedding_lines[l].lower_panels);
    EXPECT_EQ(b.shedding_lines[l].start_path, a.shedding_lines[l].start_path);
    EXPECT_EQ(b.shedding_lines[l].end_path, a.shedding_lines[l].end_path);
    EXPECT_EQ(b.shedding_lines[l].open_base, a.shedding_lines[l].open_base);
    EXPECT_EQ(b.shedding_lines[l].open_face, a.shedding_lines[l].open_face);
  }
  EXPECT_EQ(a.shedding_lines.size(), GetParam() ? 4u : 2u);

  Simulation sb(read.mesh, Motion(read.motion_options), read.simulation_options);
  for (int i = 0; i < 12; ++i) {
    const StepResult ra = sa.Step(), rb = sb.Step();
    ASSERT_TRUE(ra.ok && rb.ok);
    EXPECT_NEAR(rb.total.CL, ra.total.CL, 1e-12) << "step " << i + 1;
    EXPECT_NEAR(rb.total.CD, ra.total.CD, 1e-12) << "step " << i + 1;
    EXPECT_NEAR(rb.total.Cm, ra.total.Cm, 1e-12) << "step " << i + 1;
  }
}

INSTANTIATE_TEST_SUITE_P(WingBody, MeshRoundTrip, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& i) {
                           return std::string(i.param ? "ShedBase" : "AsBuilt");
                         });

// A unit square of two quadrilaterals (a thin sheet) with the line `line_nodes` as a shedding
// line and the surface group named `surface`.
std::string SquareMsh(const std::string& surface, const std::string& line_nodes) {
  return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n2 1 \"" + surface +
         "\"\n1 2 \"plate.te\"\n$EndPhysicalNames\n$Entities\n0 1 1 0\n"
         "1 0 0 0 1 1 0 1 2 0\n1 0 0 0 1 1 0 1 1 0\n$EndEntities\n"
         "$Nodes\n1 6 1 6\n2 1 0 6\n1\n2\n3\n4\n5\n6\n0 0 0\n1 0 0\n0 0.5 0\n1 0.5 0\n0 1 0\n1 1 0\n"
         "$EndNodes\n$Elements\n2 3 1 3\n2 1 3 2\n1 1 2 4 3\n2 3 4 6 5\n1 1 1 1\n3 " + line_nodes +
         "\n$EndElements\n";
}

std::string LoadMessage(const std::string& name, const std::string& msh) {
  const fs::path dir = Scratch(name);
  const std::string file = (dir / "mesh.msh").string();
  std::ofstream(file) << msh;
  try {
    LoadCaseFromString(WingBodyFromFile(file, 1), (dir / "case.yaml").string());
  } catch (const CaseError& e) {
    const std::string m = e.what();
    return m.substr(m.find("got ") + 4);
  }
  return "no error";
}

TEST(MeshImport, MalformedMeshesNameTheGroupOrElement) {
  if (!MshReadingAvailable()) GTEST_SKIP() << "built without the Gmsh library";
  // The valid square loads: a thin sheet (open edges) with its trailing edge x = 1.
  EXPECT_EQ(LoadMessage("valid", SquareMsh("plate", "2 4")), "no error");
  const std::string dir = (fs::temp_directory_path() / "upanel_msh_").string();
  EXPECT_EQ(LoadMessage("off_edge", SquareMsh("plate", "2 3")),
            dir + "off_edge/mesh.msh: physical group 'plate.te': element 3 (nodes 2, 3) is not an "
                  "edge of any panel; a shedding line must run along panel edges");
  EXPECT_EQ(LoadMessage("face_owner", SquareMsh("wing.flap", "2 4")),
            dir + "face_owner/mesh.msh: no surface physical group; expected one per component, "
                  "named after it");
  // A second line group of two pieces (the edges 1-3 and 4-6, x = 0 below and x = 1 above).
  const std::string pieces =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n3\n2 1 \"plate\"\n1 2 "
      "\"plate.te\"\n1 3 \"plate.le\"\n$EndPhysicalNames\n$Entities\n0 2 1 0\n"
      "1 0 0 0 1 1 0 1 2 0\n2 0 0 0 1 1 0 1 3 0\n1 0 0 0 1 1 0 1 1 0\n$EndEntities\n"
      "$Nodes\n1 6 1 6\n2 1 0 6\n1\n2\n3\n4\n5\n6\n0 0 0\n1 0 0\n0 0.5 0\n1 0.5 0\n0 1 0\n"
      "1 1 0\n$EndNodes\n$Elements\n3 5 1 5\n2 1 3 2\n1 1 2 4 3\n2 3 4 6 5\n1 1 1 1\n3 2 4\n"
      "1 2 1 2\n4 1 3\n5 4 6\n$EndElements\n";
  EXPECT_EQ(LoadMessage("pieces", pieces),
            dir + "pieces/mesh.msh: physical group 'plate.le': its edges are not one open chain (a "
                  "branch, a closed loop or pieces)");
  std::string orphan_path = SquareMsh("plate", "2 4");
  orphan_path.replace(orphan_path.find("\"plate.te\""), 10, "\"wing.te.start_path\"");
  EXPECT_EQ(LoadMessage("orphan_path", orphan_path),
            dir + "orphan_path/mesh.msh: physical group 'wing.te.start_path' names no shedding line "
                  "'wing.te'");
  // The square with other entities and elements: its names (plate, plate.te and a face
  // wing.flap), its curve 1 on plate.te, its six nodes.
  auto square_with = [](const std::string& surfaces, const std::string& elements) {
    return "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n3\n2 1 \"plate\"\n1 2 "
           "\"plate.te\"\n2 4 \"wing.flap\"\n$EndPhysicalNames\n$Entities\n" +
           surfaces.substr(0, surfaces.find('\n') + 1) + "1 0 0 0 1 1 0 1 2 0\n" +
           surfaces.substr(surfaces.find('\n') + 1) +
           "$EndEntities\n$Nodes\n1 6 1 6\n2 1 0 6\n1\n2\n3\n4\n5\n6\n0 0 0\n1 0 0\n0 0.5 0\n"
           "1 0.5 0\n0 1 0\n1 1 0\n$EndNodes\n$Elements\n" + elements + "$EndElements\n";
  };
  // A second-order (6-node) triangle in the component.
  EXPECT_EQ(LoadMessage("quadratic",
                        square_with("0 1 1 0\n1 0 0 0 1 1 0 1 1 0\n",
                                    "3 3 1 3\n2 1 9 1\n1 1 2 4 3 5 6\n2 1 3 1\n2 3 4 6 5\n"
                                    "1 1 1 1\n3 2 4\n")),
            dir + "quadratic/mesh.msh: physical group 'plate': element 1 is of Gmsh type 9; "
                  "expected 3-node triangles (2) and 4-node quadrilaterals (3)");
  // The upper panel on a second surface that no physical group names.
  EXPECT_EQ(LoadMessage("unnamed",
                        square_with("0 1 2 0\n1 0 0 0 1 1 0 1 1 0\n2 0 0 0 1 1 0 0 0\n",
                                    "3 3 1 3\n2 1 3 1\n1 1 2 4 3\n2 2 3 1\n2 3 4 6 5\n"
                                    "1 1 1 1\n3 2 4\n")),
            dir + "unnamed/mesh.msh: element 2 (a surface element) is in no component; expected "
                  "every surface element in one surface physical group named after its component");
  // A face group whose owner is not a component ('wing.flap' on the component 'plate').
  EXPECT_EQ(LoadMessage("stray_face",
                        square_with("0 1 1 0\n1 0 0 0 1 1 0 2 1 4 0\n",
                                    "2 3 1 3\n2 1 3 2\n1 1 2 4 3\n2 3 4 6 5\n1 1 1 1\n3 2 4\n")),
            dir + "stray_face/mesh.msh: physical group 'wing.flap' names no component 'wing'; "
                  "expected a face as <component>.<face>");
  // The upper quadrilateral's nodes reversed: its normal disagrees with the lower one's. The
  // message names the file's element and node tags (Mesh::file_element_tags).
  EXPECT_EQ(LoadMessage("reversed",
                        square_with("0 1 1 0\n1 0 0 0 1 1 0 1 1 0\n",
                                    "2 3 1 3\n2 1 3 2\n1 1 2 4 3\n2 5 6 4 3\n1 1 1 1\n3 2 4\n")),
            "component 'plate' (0): panel 0 = element 1 of the mesh file (nodes 1, 2, 4, 3) is "
            "inverted: it traverses each of its 1 edges in the same direction as the neighbour "
            "across it (panels 1 (element 2)), so its normal disagrees with all of them; expected "
            "its nodes counter-clockwise seen from the fluid");
  // The upper quadrilateral twice (elements 2 and 7): an edge of three panels.
  EXPECT_EQ(LoadMessage("three_on_an_edge",
                        square_with("0 1 1 0\n1 0 0 0 1 1 0 1 1 0\n",
                                    "2 4 1 7\n2 1 3 3\n1 1 2 4 3\n2 3 4 6 5\n7 3 4 6 5\n"
                                    "1 1 1 1\n3 2 4\n")),
            "component 'plate' (0): edge 4 -> 3 (the file's node tags) is used by 3 panels (0 "
            "(element 1), 1 (element 2), 2 (element 7)); expected exactly two");
  const std::string garbled = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 2 1 2\n2 1 0 2\n1\n";
  const std::string m = LoadMessage("garbled", garbled);
  EXPECT_EQ(m.rfind(dir + "garbled/mesh.msh: Gmsh cannot read it (Error", 0), 0u) << m;
}

}  // namespace
}  // namespace upanel
