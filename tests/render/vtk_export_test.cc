// The VTK series read back with VTK's own XML readers: the solver's numbers, every written step
// and its exact time, one block per component, the wake, and no temporary files left behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <vtkCellData.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMultiBlockDataSet.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkXMLMultiBlockDataReader.h>
#include <vtkXMLPolyDataReader.h>

#include "render/snapshot_polydata.h"
#include "render/vtk_export.h"
#include "tests/render/render_test_support.h"

namespace upanel::render {
namespace {

namespace fs = std::filesystem;
using testing::FreshDirectory;
using testing::RunWing;
using testing::SnapshotRecorder;

vtkSmartPointer<vtkPolyData> ReadVtp(const fs::path& path) {
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

std::vector<double> CellScalars(vtkPolyData* data, const char* name) {
  std::vector<double> v;
  vtkDataArray* a = data->GetCellData()->GetArray(name);
  if (a == nullptr) return v;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) v.push_back(a->GetTuple1(i));
  return v;
}

TEST(VtkSeries, SurfaceFilesReadBackGiveTheSolversCpMuSigmaAndVelocity) {
  const fs::path dir = FreshDirectory("vtk_round_trip");
  VtkExportOptions o;
  o.directory = dir.string();
  VtkSeriesWriter writer(o);
  SnapshotRecorder recorder;
  const SimulationSummary summary = RunWing(testing::CoarseWing(), 3, {&recorder, &writer});
  ASSERT_EQ(summary.termination, Termination::kCompleted) << summary.message;
  ASSERT_TRUE(writer.ok()) << writer.error();
  ASSERT_EQ(writer.written().size(), 3u);

  for (std::size_t k = 0; k < recorder.snapshots.size(); ++k) {
    const SimulationSnapshot& s = recorder.snapshots[k];
    vtkSmartPointer<vtkPolyData> surface = ReadVtp(dir / writer.written()[k].surface);
    ASSERT_EQ(surface->GetNumberOfCells(), static_cast<vtkIdType>(s.body_panels.size()));
    ASSERT_EQ(surface->GetNumberOfPoints(), static_cast<vtkIdType>(s.body_nodes_inertial.size()));
    // Bit for bit: the arrays are written as doubles in raw binary.
    EXPECT_EQ(CellScalars(surface, "Cp"), s.cp) << "step " << s.step;
    EXPECT_EQ(CellScalars(surface, "mu_m2_s"), s.mu) << "step " << s.step;
    EXPECT_EQ(CellScalars(surface, "sigma_m_s"), s.sigma) << "step " << s.step;
    vtkDataArray* v = surface->GetCellData()->GetArray("velocity_m_s");
    vtkDataArray* n = surface->GetCellData()->GetArray("normal");
    ASSERT_NE(v, nullptr);
    ASSERT_NE(n, nullptr);
    ASSERT_EQ(v->GetNumberOfComponents(), 3);
    for (std::size_t i = 0; i < s.body_panels.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(v->GetComponent(i, c), s.velocity_inertial[i][c]);
        EXPECT_EQ(n->GetComponent(i, c), s.normal_inertial[i][c]);
      }
    }
    double x[3];
    surface->GetPoint(7, x);
    EXPECT_EQ(Vec3(x[0], x[1], x[2]), s.body_nodes_inertial[7]);
    vtkDataArray* time = surface->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(time, nullptr);
    EXPECT_EQ(time->GetTuple1(0), s.time);
  }
  // The snapshot rebuilt from the files (what `upanel render` draws) has the same values.
  SimulationSnapshot back;
  std::string error;
  ASSERT_TRUE(ReadVtkStep((dir / writer.written().back().surface).string(),
                          (dir / writer.written().back().wake).string(), &back, &error))
      << error;
  EXPECT_EQ(back.cp, recorder.snapshots.back().cp);
  EXPECT_EQ(back.wake_mu, recorder.snapshots.back().wake_mu);
  EXPECT_EQ(back.step, 3);
}

TEST(VtkSeries, CollectionsListEveryWrittenStepWithItsExactTime) {
  const fs::path dir = FreshDirectory("vtk_every");
  VtkExportOptions o;
  o.directory = dir.string();
  o.every = 2;
  VtkSeriesWriter writer(o);
  SnapshotRecorder recorder;
  RunWing(testing::CoarseWing(4, 2), 5, {&recorder, &writer});
  ASSERT_TRUE(writer.ok()) << writer.error();
  std::vector<std::pair<int, double>> expected;  // steps 2 and 4
  for (const SimulationSnapshot& s : recorder.snapshots)
    if (s.step % 2 == 0) expected.emplace_back(s.step, s.time);
  ASSERT_EQ(expected.size(), 2u);

  for (const std::string& pvd : {writer.CollectionPath(), writer.SurfaceCollectionPath(),
                                 writer.WakeCollectionPath()}) {
    std::vector<PvdEntry> entries;
    std::string error;
    ASSERT_TRUE(ReadPvdCollection(pvd, &entries, &error)) << error;
    ASSERT_EQ(entries.size(), expected.size()) << pvd;
    for (std::size_t i = 0; i < entries.size(); ++i) {
      EXPECT_EQ(entries[i].time, expected[i].second) << pvd << " entry " << i;  // %.17g: exact
      EXPECT_NE(entries[i].file.find(std::to_string(expected[i].first)), std::string::npos);
      EXPECT_TRUE(fs::is_regular_file(fs::path(pvd).parent_path() / entries[i].file))
          << entries[i].file;
    }
  }
  // The .pvd text itself carries 17 significant digits.
  std::ifstream in(writer.CollectionPath());
  std::stringstream text;
  text << in.rdbuf();
  char time[40];
  std::snprintf(time, sizeof time, "timestep=\"%.17g\"", expected[0].second);
  EXPECT_NE(text.str().find(time), std::string::npos) << text.str();
}

TEST(VtkSeries, MultiBlockHasOneBodyBlockPerComponentAndTheWake) {
  const fs::path dir = FreshDirectory("vtk_blocks");
  VtkExportOptions o;
  o.directory = dir.string();
  o.component_names = {"wing", "tail"};
  VtkSeriesWriter writer(o);
  SnapshotRecorder recorder;
  RunWing(testing::WingAndTail(), 2, {&recorder, &writer});
  ASSERT_TRUE(writer.ok()) << writer.error();
  const SimulationSnapshot& s = recorder.snapshots.back();

  vtkNew<vtkXMLMultiBlockDataReader> reader;
  reader->SetFileName((dir / writer.written().back().multiblock).c_str());
  reader->Update();
  auto* root = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(root, nullptr);
  ASSERT_EQ(root->GetNumberOfBlocks(), 2u);
  EXPECT_STREQ(root->GetMetaData(0u)->Get(vtkCompositeDataSet::NAME()), "body");
  EXPECT_STREQ(root->GetMetaData(1u)->Get(vtkCompositeDataSet::NAME()), "wake");
  auto* body = vtkMultiBlockDataSet::SafeDownCast(root->GetBlock(0));
  ASSERT_NE(body, nullptr);
  ASSERT_EQ(body->GetNumberOfBlocks(), 2u);
  const char* names[] = {"wing", "tail"};
  vtkIdType cells = 0;
  for (unsigned c = 0; c < 2; ++c) {
    EXPECT_STREQ(body->GetMetaData(c)->Get(vtkCompositeDataSet::NAME()), names[c]);
    auto* piece = vtkPolyData::SafeDownCast(body->GetBlock(c));
    ASSERT_NE(piece, nullptr);
    cells += piece->GetNumberOfCells();
    // Each piece maps back to the mesh through its "panel" array, with the solver's Cp.
    const std::vector<double> cp = CellScalars(piece, "Cp");
    const std::vector<double> panel = CellScalars(piece, "panel");
    ASSERT_EQ(cp.size(), panel.size());
    for (std::size_t i = 0; i < cp.size(); ++i) {
      const int p = static_cast<int>(panel[i]);
      EXPECT_EQ(s.panel_component[p], static_cast<int>(c));
      EXPECT_EQ(cp[i], s.cp[p]);
    }
  }
  EXPECT_EQ(cells, static_cast<vtkIdType>(s.body_panels.size()));
  auto* wake = vtkPolyData::SafeDownCast(root->GetBlock(1));
  ASSERT_NE(wake, nullptr);
  EXPECT_EQ(wake->GetNumberOfCells(), static_cast<vtkIdType>(s.wake_panels.size()));
  EXPECT_EQ(CellScalars(wake, "mu_m2_s"), s.wake_mu);
  EXPECT_EQ(CellScalars(wake, "age_s"), s.wake_age);
}

TEST(VtkSeries, MeshTrianglesStayTrianglesAndQuadsStayQuads) {
  SnapshotRecorder recorder;
  RunWing(testing::CoarseWing(4, 2), 1, {&recorder});
  const SimulationSnapshot& s = recorder.snapshots.back();
  int triangles = 0;
  for (const auto& p : s.body_panels) triangles += (p[3] == p[2] || p[3] == p[0]) ? 1 : 0;
  ASSERT_GT(triangles, 0);  // the tip caps close with triangles at the LE and TE
  vtkSmartPointer<vtkPolyData> surface = BodySurfacePolyData(s);
  int three = 0, four = 0;
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c) {
    const vtkIdType n = surface->GetCell(c)->GetNumberOfPoints();
    three += n == 3;
    four += n == 4;
  }
  EXPECT_EQ(three, triangles);
  EXPECT_EQ(three + four, static_cast<int>(s.body_panels.size()));
}

// A thin sheet beside a thick wing: the `sheet` cell array marks the panels whose Cp is the jump
// dCp (ParaView users threshold on it), and it survives the round trip through the file.
TEST(VtkSeries, SheetPanelsAreMarked) {
  WingPlanform p;
  p.name = "sheet";
  p.span = 1.6;
  p.root_leading_edge_body = Vec3(3.0, 0.0, 0.0);
  p.airfoil = Airfoil::FlatPlate();
  p.thin = true;
  WingOptions o = p.ToWingOptions();
  o.chordwise_intervals = 4;
  o.spanwise_intervals = {2};
  Mesh mesh = testing::CoarseWing(4, 2);
  const int thick_panels = mesh.PanelCount();
  mesh.Append(WingBuilder(o).Build());
  SnapshotRecorder recorder;
  RunWing(mesh, 1, {&recorder});
  const SimulationSnapshot& s = recorder.snapshots.back();
  vtkSmartPointer<vtkPolyData> surface = BodySurfacePolyData(s);
  const std::vector<double> sheet = CellScalars(surface, "sheet");
  ASSERT_EQ(sheet.size(), s.body_panels.size());
  for (size_t i = 0; i < sheet.size(); ++i)
    EXPECT_EQ(sheet[i], static_cast<int>(i) >= thick_panels ? 1.0 : 0.0) << "panel " << i;
  SimulationSnapshot back;
  std::string error;
  ASSERT_TRUE(SnapshotFromPolyData(surface, nullptr, &back, &error)) << error;
  EXPECT_EQ(back.panel_sheet, s.panel_sheet);
  // Each side's Cp: on the sheet lower - upper is the jump in Cp; on the thick wing both are Cp.
  const std::vector<double> upper = CellScalars(surface, "Cp_upper"), lower = CellScalars(surface, "Cp_lower"),
                            cp = CellScalars(surface, "Cp");
  ASSERT_EQ(upper.size(), sheet.size());
  ASSERT_EQ(lower.size(), sheet.size());
  for (size_t i = 0; i < sheet.size(); ++i) {
    if (sheet[i] == 1.0) {
      EXPECT_NEAR(lower[i] - upper[i], cp[i], 1e-12 * (1 + std::abs(cp[i]))) << "panel " << i;
      EXPECT_NE(lower[i], upper[i]) << "panel " << i;
    } else {
      EXPECT_EQ(upper[i], cp[i]) << "panel " << i;
      EXPECT_EQ(lower[i], cp[i]) << "panel " << i;
    }
  }
  EXPECT_EQ(back.cp_upper, s.cp_upper);
  EXPECT_EQ(back.cp_lower, s.cp_lower);
}

TEST(VtkSeries, LeavesNoTemporaryFilesBehind) {
  const fs::path dir = FreshDirectory("vtk_atomic");
  VtkExportOptions o;
  o.directory = dir.string();
  VtkSeriesWriter writer(o);
  RunWing(testing::WingAndTail(), 2, {&writer});
  ASSERT_TRUE(writer.ok()) << writer.error();
  int files = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    ++files;
    EXPECT_EQ(e.path().extension().string() == ".tmp", false) << e.path();
  }
  // 3 collections, open_in_paraview.py, and per step: surface, 2 component pieces, wake, vtm.
  EXPECT_EQ(files, 3 + 1 + 2 * 5);
}

TEST(VtkSeries, AFailedWriteIsReportedAndTheRunGoesOn) {
  const fs::path dir = FreshDirectory("vtk_failure");
  std::ofstream(dir / "not_a_folder") << "x";
  VtkExportOptions o;
  o.directory = (dir / "not_a_folder" / "vtk").string();
  VtkSeriesWriter writer(o);
  const SimulationSummary summary = RunWing(testing::CoarseWing(4, 2), 2, {&writer});
  EXPECT_EQ(summary.termination, Termination::kCompleted);
  EXPECT_FALSE(writer.ok());
  EXPECT_NE(writer.error().find("not_a_folder"), std::string::npos) << writer.error();
  EXPECT_TRUE(writer.written().empty());
}

TEST(VtkSeries, InvalidOptionsAreRefused) {
  VtkExportOptions o;
  o.directory = "x";
  o.every = 0;
  EXPECT_THROW(VtkSeriesWriter{o}, std::invalid_argument);
  o.every = 1;
  o.directory = "";
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_NE(error.find("directory"), std::string::npos);
}

}  // namespace
}  // namespace upanel::render
