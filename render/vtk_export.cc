#include "render/vtk_export.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include "render/atomic_path.h"
#include "render/snapshot_polydata.h"
#include "solver/geometry/panel.h"

namespace upanel::render {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStepsFolder = "steps";

std::string StepTag(int step) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%06d", step);
  return buffer;
}

std::string FullPrecision(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string XmlEscaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// A component name made safe for a file name: letters, digits, '-', '_' and '.'; others -> '_'.
std::string FileSafe(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '_' || c == '.';
    out += ok ? c : '_';
  }
  return out.empty() ? "component" : out;
}

bool WritePolyData(vtkPolyData* data, const std::string& path, bool ascii, std::string* error) {
  AtomicPath target(path);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(target.temporary().c_str());
  if (ascii) {
    writer->SetDataModeToAscii();
  } else {
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
  }
  if (writer->Write() != 1 || writer->GetErrorCode() != 0) {
    if (error) *error = "cannot write " + target.temporary();
    return false;
  }
  return target.Commit(error);
}

int ComponentCount(const SimulationSnapshot& s) {
  int count = 1;
  for (int c : s.panel_component) count = std::max(count, c + 1);
  return count;
}

}  // namespace

bool VtkExportOptions::IsValid(std::string* error) const {
  const auto fail = [&](const std::string& m) {
    if (error) *error = "VtkExportOptions: " + m;
    return false;
  };
  if (directory.empty()) return fail("directory is empty");
  if (name.empty() || name.find('/') != std::string::npos)
    return fail("name must be a plain file name, got '" + name + "'");
  if (every < 1) return fail("every must be >= 1, got " + std::to_string(every));
  return true;
}

bool WriteVtkStep(const SimulationSnapshot& s, const VtkExportOptions& options,
                  VtkStepFiles* files, std::string* error) {
  if (!options.IsValid(error)) return false;
  std::error_code ec;
  const fs::path dir = fs::path(options.directory) / kStepsFolder;
  fs::create_directories(dir, ec);
  if (ec) {
    if (error) *error = "cannot create " + dir.string() + ": " + ec.message();
    return false;
  }
  const std::string tag = StepTag(s.step);
  VtkStepFiles f;
  f.step = s.step;
  f.time = s.time;
  const std::string surface_name = "surface_" + tag + ".vtp";
  const std::string wake_name = "wake_" + tag + ".vtp";
  const std::string vtm_name = "step_" + tag + ".vtm";
  f.surface = (fs::path(kStepsFolder) / surface_name).string();
  f.multiblock = (fs::path(kStepsFolder) / vtm_name).string();

  if (!WritePolyData(BodySurfacePolyData(s), (dir / surface_name).string(), options.ascii, error))
    return false;
  if (options.wake) {
    f.wake = (fs::path(kStepsFolder) / wake_name).string();
    if (!WritePolyData(WakePanelPolyData(s), (dir / wake_name).string(), options.ascii, error))
      return false;
  }

  // Component blocks: the whole-surface file itself when there is one component.
  const int components = ComponentCount(s);
  std::vector<std::string> block_names, block_files;
  for (int c = 0; c < components; ++c) {
    const std::string name = c < static_cast<int>(options.component_names.size()) &&
                                     !options.component_names[c].empty()
                                 ? options.component_names[c]
                                 : "component_" + std::to_string(c);
    block_names.push_back(name);
    if (components == 1) {
      block_files.push_back(surface_name);
      continue;
    }
    const std::string piece = "surface_" + tag + "_" + std::to_string(c) + "_" + FileSafe(name) + ".vtp";
    if (!WritePolyData(BodySurfacePolyData(s, c), (dir / piece).string(), options.ascii, error))
      return false;
    block_files.push_back(piece);
    f.components.push_back((fs::path(kStepsFolder) / piece).string());
  }

  std::ostringstream vtm;
  vtm << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"vtkMultiBlockDataSet\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <vtkMultiBlockDataSet>\n"
      << "    <Block index=\"0\" name=\"body\">\n";
  for (int c = 0; c < components; ++c) {
    vtm << "      <DataSet index=\"" << c << "\" name=\"" << XmlEscaped(block_names[c])
        << "\" file=\"" << XmlEscaped(block_files[c]) << "\"/>\n";
  }
  vtm << "    </Block>\n";
  if (options.wake)
    vtm << "    <DataSet index=\"1\" name=\"wake\" file=\"" << XmlEscaped(wake_name) << "\"/>\n";
  vtm << "  </vtkMultiBlockDataSet>\n"
      << "</VTKFile>\n";
  if (!WriteTextFileAtomically((dir / vtm_name).string(), vtm.str(), error)) return false;
  *files = std::move(f);
  return true;
}

bool WritePvdCollection(const std::string& path, const std::vector<PvdEntry>& entries,
                        std::string* error) {
  std::ostringstream pvd;
  pvd << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  for (const PvdEntry& e : entries) {
    pvd << "    <DataSet timestep=\"" << FullPrecision(e.time) << "\" group=\"\" part=\"0\" file=\""
        << XmlEscaped(e.file) << "\"/>\n";
  }
  pvd << "  </Collection>\n"
      << "</VTKFile>\n";
  return WriteTextFileAtomically(path, pvd.str(), error);
}

bool ReadPvdCollection(const std::string& path, std::vector<PvdEntry>* entries,
                       std::string* error) {
  std::ifstream in(path);
  if (!in) {
    if (error) *error = "cannot open " + path;
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  entries->clear();
  // Attributes in any order within each <DataSet .../> element.
  const std::regex element(R"re(<DataSet\b([^>]*)>)re");
  const std::regex timestep(R"re(\btimestep\s*=\s*"([^"]*)")re");
  const std::regex file(R"re(\bfile\s*=\s*"([^"]*)")re");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), element); it != std::sregex_iterator();
       ++it) {
    const std::string attributes = (*it)[1].str();
    std::smatch t, f;
    if (!std::regex_search(attributes, t, timestep) || !std::regex_search(attributes, f, file))
      continue;
    PvdEntry e;
    try {
      e.time = std::stod(t[1].str());
    } catch (const std::exception&) {
      if (error) *error = path + ": timestep '" + t[1].str() + "' is not a number";
      return false;
    }
    e.file = f[1].str();
    entries->push_back(e);
  }
  if (entries->empty()) {
    if (error) *error = path + ": no DataSet entries";
    return false;
  }
  return true;
}

bool WriteMeshVtp(const Mesh& mesh, const std::string& surface_path,
                  const std::string& lines_path, std::string* error) {
  SimulationSnapshot s;
  s.body_nodes_inertial = mesh.nodes_body;
  s.body_panels = mesh.panels;
  const std::vector<bool> sheet = mesh.SheetPanels();
  const std::vector<Panel> panels = BuildPanels(mesh, mesh.nodes_body);
  for (int p = 0; p < mesh.PanelCount(); ++p) {
    s.panel_component.push_back(mesh.ComponentOf(p));
    s.panel_sheet.push_back(sheet[p] ? 1 : 0);
    s.normal_inertial.push_back(panels[p].normal);
  }
  // The mesh file always carries v_N (zeros without patches), so a user can colour by it.
  s.transpiration = mesh.transpiration;
  s.transpiration.resize(mesh.panels.size(), 0.0);
  vtkSmartPointer<vtkPolyData> surface = BodySurfacePolyData(s);
  if (!WritePolyData(surface, surface_path, true, error)) return false;

  vtkNew<vtkPoints> points;
  for (const Vec3& x : mesh.nodes_body) points->InsertNextPoint(x.x(), x.y(), x.z());
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIntArray> line_index, on_path;
  line_index->SetName("line");
  on_path->SetName("path");
  for (size_t l = 0; l < mesh.shedding_lines.size(); ++l) {
    const SheddingLine& line = mesh.shedding_lines[l];
    const std::vector<int>* chains[] = {&line.nodes, &line.start_path, &line.end_path};
    for (int k = 0; k < 3; ++k) {
      const std::vector<int>& chain = *chains[k];
      if (chain.size() < 2) continue;
      cells->InsertNextCell(static_cast<vtkIdType>(chain.size()));
      for (int n : chain) cells->InsertCellPoint(n);
      line_index->InsertNextValue(static_cast<int>(l));
      on_path->InsertNextValue(k == 0 ? 0 : 1);
    }
  }
  vtkNew<vtkPolyData> lines;
  lines->SetPoints(points);
  lines->SetLines(cells);
  lines->GetCellData()->AddArray(line_index);
  lines->GetCellData()->AddArray(on_path);
  return WritePolyData(lines, lines_path, true, error);
}

bool ReadVtkStep(const std::string& surface_path, const std::string& wake_path,
                 SimulationSnapshot* snapshot, std::string* error) {
  const auto read = [&](const std::string& path, vtkSmartPointer<vtkPolyData>* out) {
    std::error_code ec;
    vtkNew<vtkXMLPolyDataReader> reader;
    if (!fs::is_regular_file(path, ec) || !reader->CanReadFile(path.c_str())) {
      if (error) *error = "not a readable .vtp file: " + path;
      return false;
    }
    reader->SetFileName(path.c_str());
    reader->Update();
    *out = reader->GetOutput();
    return true;
  };
  vtkSmartPointer<vtkPolyData> surface, wake;
  if (!read(surface_path, &surface)) return false;
  if (!wake_path.empty() && !read(wake_path, &wake)) return false;
  std::string why;
  if (!SnapshotFromPolyData(surface, wake, snapshot, &why)) {
    if (error) *error = surface_path + ": " + why;
    return false;
  }
  return true;
}

VtkSeriesWriter::VtkSeriesWriter(VtkExportOptions options) : options_(std::move(options)) {
  std::string error;
  if (!options_.IsValid(&error)) throw std::invalid_argument(error);
}

std::string VtkSeriesWriter::CollectionPath() const {
  return (fs::path(options_.directory) / (options_.name + ".pvd")).string();
}
std::string VtkSeriesWriter::SurfaceCollectionPath() const {
  return (fs::path(options_.directory) / (options_.name + "_surface.pvd")).string();
}
std::string VtkSeriesWriter::WakeCollectionPath() const {
  return (fs::path(options_.directory) / (options_.name + "_wake.pvd")).string();
}

void VtkSeriesWriter::OnStep(const SimulationSnapshot& snapshot) {
  if (!ok() || !options_.Selects(snapshot.step)) return;
  VtkStepFiles files;
  if (!WriteVtkStep(snapshot, options_, &files, &error_)) return;
  if (written_.empty() && options_.paraview_script) {
    ParaViewScriptOptions script = options_.script;
    script.series_name = options_.name;
    script.wake = options_.wake;
    if (!WriteTextFileAtomically((fs::path(options_.directory) / kParaViewScriptName).string(),
                                 ParaViewScript(script), &error_)) {
      return;
    }
  }
  written_.push_back(std::move(files));
  std::vector<PvdEntry> blocks, surfaces, wakes;
  for (const VtkStepFiles& f : written_) {
    blocks.push_back({f.time, f.multiblock});
    surfaces.push_back({f.time, f.surface});
    if (!f.wake.empty()) wakes.push_back({f.time, f.wake});
  }
  if (!WritePvdCollection(CollectionPath(), blocks, &error_)) return;
  if (!WritePvdCollection(SurfaceCollectionPath(), surfaces, &error_)) return;
  if (options_.wake) WritePvdCollection(WakeCollectionPath(), wakes, &error_);
}

}  // namespace upanel::render
