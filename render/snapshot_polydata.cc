#include "render/snapshot_polydata.h"

#include <algorithm>
#include <map>
#include <utility>

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace upanel::render {

namespace {

vtkSmartPointer<vtkDoubleArray> ScalarArray(const char* name, vtkIdType cells) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(1);
  a->SetNumberOfTuples(cells);
  return a;
}

vtkSmartPointer<vtkDoubleArray> VectorArray(const char* name, vtkIdType cells) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(cells);
  return a;
}

void AddTime(const SimulationSnapshot& s, vtkPolyData* data) {
  vtkNew<vtkDoubleArray> time;
  time->SetName(array_names::kTime);
  time->InsertNextValue(s.time);
  vtkNew<vtkIntArray> step;
  step->SetName(array_names::kStep);
  step->InsertNextValue(s.step);
  data->GetFieldData()->AddArray(time);
  data->GetFieldData()->AddArray(step);
}

// The distinct corners of a panel in order, dropping a repeated node (mesh.h's triangles).
int DistinctCorners(const std::array<int, 4>& p, vtkIdType out[4]) {
  int n = 0;
  for (int k = 0; k < 4; ++k) {
    const int id = p[k];
    if (n > 0 && out[n - 1] == id) continue;
    out[n++] = id;
  }
  if (n > 1 && out[n - 1] == out[0]) --n;
  return n;
}

}  // namespace

vtkSmartPointer<vtkPolyData> BodySurfacePolyData(const SimulationSnapshot& s, int component) {
  const int panels = static_cast<int>(s.body_panels.size());
  std::vector<int> kept;
  kept.reserve(panels);
  for (int i = 0; i < panels; ++i) {
    const int c = i < static_cast<int>(s.panel_component.size()) ? s.panel_component[i] : 0;
    if (component < 0 || c == component) kept.push_back(i);
  }
  // Nodes: all of them for the whole body; only those used for a component piece.
  std::vector<vtkIdType> node_id(s.body_nodes_inertial.size(), -1);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  if (component < 0) {
    for (std::size_t n = 0; n < s.body_nodes_inertial.size(); ++n) {
      const Vec3& x = s.body_nodes_inertial[n];
      node_id[n] = points->InsertNextPoint(x.x(), x.y(), x.z());
    }
  } else {
    for (int i : kept) {
      for (int n : s.body_panels[i]) {
        if (node_id[n] < 0) {
          const Vec3& x = s.body_nodes_inertial[n];
          node_id[n] = points->InsertNextPoint(x.x(), x.y(), x.z());
        }
      }
    }
  }
  vtkNew<vtkCellArray> polys;
  for (int i : kept) {
    vtkIdType corners[4];
    const int n = DistinctCorners(s.body_panels[i], corners);
    for (int k = 0; k < n; ++k) corners[k] = node_id[corners[k]];
    polys->InsertNextCell(n, corners);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);

  const vtkIdType cells = static_cast<vtkIdType>(kept.size());
  const auto scalar = [&](const char* name, const std::vector<double>& values) {
    if (values.size() != s.body_panels.size()) return;
    auto a = ScalarArray(name, cells);
    for (vtkIdType c = 0; c < cells; ++c) a->SetValue(c, values[kept[c]]);
    data->GetCellData()->AddArray(a);
  };
  const auto vector = [&](const char* name, const std::vector<Vec3>& values) {
    if (values.size() != s.body_panels.size()) return;
    auto a = VectorArray(name, cells);
    for (vtkIdType c = 0; c < cells; ++c) {
      const Vec3& v = values[kept[c]];
      a->SetTuple3(c, v.x(), v.y(), v.z());
    }
    data->GetCellData()->AddArray(a);
  };
  scalar(array_names::kCp, s.cp);
  scalar(array_names::kCpUpper, s.cp_upper);
  scalar(array_names::kCpLower, s.cp_lower);
  scalar(array_names::kMu, s.mu);
  scalar(array_names::kSigma, s.sigma);
  scalar(array_names::kTranspiration, s.transpiration);
  vector(array_names::kVelocity, s.velocity_inertial);
  vector(array_names::kNormal, s.normal_inertial);
  vtkNew<vtkIntArray> comp, ids, sheet;
  comp->SetName(array_names::kComponent);
  ids->SetName(array_names::kPanel);
  sheet->SetName(array_names::kSheet);
  comp->SetNumberOfTuples(cells);
  ids->SetNumberOfTuples(cells);
  sheet->SetNumberOfTuples(cells);
  for (vtkIdType c = 0; c < cells; ++c) {
    const int i = kept[c];
    comp->SetValue(c, i < static_cast<int>(s.panel_component.size()) ? s.panel_component[i] : 0);
    ids->SetValue(c, i);
    sheet->SetValue(c, i < static_cast<int>(s.panel_sheet.size()) ? s.panel_sheet[i] : 0);
  }
  data->GetCellData()->AddArray(comp);
  data->GetCellData()->AddArray(ids);
  data->GetCellData()->AddArray(sheet);
  if (data->GetCellData()->HasArray(array_names::kCp))
    data->GetCellData()->SetActiveScalars(array_names::kCp);
  AddTime(s, data);
  return data;
}

vtkSmartPointer<vtkPolyData> WakePanelPolyData(const SimulationSnapshot& s) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& x : s.wake_nodes_inertial) points->InsertNextPoint(x.x(), x.y(), x.z());
  vtkNew<vtkCellArray> polys;
  for (const auto& p : s.wake_panels) {
    vtkIdType corners[4];
    const int n = DistinctCorners(p, corners);
    polys->InsertNextCell(n, corners);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  const vtkIdType cells = static_cast<vtkIdType>(s.wake_panels.size());
  if (s.wake_mu.size() == s.wake_panels.size()) {
    auto mu = ScalarArray(array_names::kMu, cells);
    for (vtkIdType c = 0; c < cells; ++c) mu->SetValue(c, s.wake_mu[c]);
    data->GetCellData()->AddArray(mu);
    data->GetCellData()->SetActiveScalars(array_names::kMu);
  }
  if (s.wake_age.size() == s.wake_panels.size()) {
    auto age = ScalarArray(array_names::kAge, cells);
    for (vtkIdType c = 0; c < cells; ++c) age->SetValue(c, s.wake_age[c]);
    data->GetCellData()->AddArray(age);
  }
  AddTime(s, data);
  return data;
}

vtkSmartPointer<vtkPolyData> WakeLinePolyData(const SimulationSnapshot& s) {
  // A vortex ring of strength mu runs around its panel's edges in corner order; an edge shared by
  // two panels carries the difference. Key: (lower node, higher node); circulation along low->high.
  std::map<std::pair<int, int>, double> edges;
  const bool have_mu = s.wake_mu.size() == s.wake_panels.size();
  for (std::size_t i = 0; i < s.wake_panels.size(); ++i) {
    const auto& p = s.wake_panels[i];
    const double mu = have_mu ? s.wake_mu[i] : 0.0;
    for (int k = 0; k < 4; ++k) {
      const int a = p[k], b = p[(k + 1) % 4];
      if (a == b) continue;
      const auto key = std::minmax(a, b);
      edges[{key.first, key.second}] += a < b ? mu : -mu;
    }
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (const Vec3& x : s.wake_nodes_inertial) points->InsertNextPoint(x.x(), x.y(), x.z());
  vtkNew<vtkCellArray> lines;
  auto gamma = ScalarArray(array_names::kCirculation, static_cast<vtkIdType>(edges.size()));
  vtkIdType c = 0;
  for (const auto& [key, value] : edges) {
    const vtkIdType ends[2] = {key.first, key.second};
    lines->InsertNextCell(2, ends);
    gamma->SetValue(c++, value);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetLines(lines);
  data->GetCellData()->AddArray(gamma);
  data->GetCellData()->SetActiveScalars(array_names::kCirculation);
  AddTime(s, data);
  return data;
}

namespace {

bool ReadCells(vtkPolyData* data, std::vector<Vec3>* nodes, std::vector<std::array<int, 4>>* cells) {
  nodes->clear();
  cells->clear();
  vtkPoints* points = data->GetPoints();
  if (points == nullptr) return data->GetNumberOfCells() == 0;
  for (vtkIdType n = 0; n < points->GetNumberOfPoints(); ++n) {
    double x[3];
    points->GetPoint(n, x);
    nodes->emplace_back(x[0], x[1], x[2]);
  }
  vtkCellArray* polys = data->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);) {
    if (count < 3 || count > 4) return false;
    std::array<int, 4> p;
    for (int k = 0; k < 4; ++k) p[k] = static_cast<int>(ids[std::min<vtkIdType>(k, count - 1)]);
    cells->push_back(p);
  }
  return true;
}

bool ReadScalars(vtkPolyData* data, const char* name, std::vector<double>* values) {
  vtkDataArray* a = data->GetCellData()->GetArray(name);
  values->clear();
  if (a == nullptr || a->GetNumberOfComponents() != 1 ||
      a->GetNumberOfTuples() != data->GetNumberOfPolys())
    return false;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) values->push_back(a->GetTuple1(i));
  return true;
}

void ReadVectors(vtkPolyData* data, const char* name, std::vector<Vec3>* values) {
  vtkDataArray* a = data->GetCellData()->GetArray(name);
  values->clear();
  if (a == nullptr || a->GetNumberOfComponents() != 3 ||
      a->GetNumberOfTuples() != data->GetNumberOfPolys())
    return;
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); ++i) {
    double v[3];
    a->GetTuple(i, v);
    values->emplace_back(v[0], v[1], v[2]);
  }
}

}  // namespace

bool SnapshotFromPolyData(vtkPolyData* surface, vtkPolyData* wake, SimulationSnapshot* s,
                          std::string* error) {
  *s = SimulationSnapshot();
  if (surface != nullptr) {
    if (!ReadCells(surface, &s->body_nodes_inertial, &s->body_panels)) {
      if (error) *error = "surface: cells other than triangles and quads";
      return false;
    }
    if (!ReadScalars(surface, array_names::kCp, &s->cp)) {
      if (error) *error = std::string("surface: no cell array ") + array_names::kCp;
      return false;
    }
    ReadScalars(surface, array_names::kMu, &s->mu);
    ReadScalars(surface, array_names::kSigma, &s->sigma);
    ReadScalars(surface, array_names::kTranspiration, &s->transpiration);
    ReadVectors(surface, array_names::kVelocity, &s->velocity_inertial);
    ReadVectors(surface, array_names::kNormal, &s->normal_inertial);
    std::vector<double> component;
    if (ReadScalars(surface, array_names::kComponent, &component))
      for (double c : component) s->panel_component.push_back(static_cast<int>(c));
    else
      s->panel_component.assign(s->body_panels.size(), 0);
    std::vector<double> sheet;
    ReadScalars(surface, array_names::kCpUpper, &s->cp_upper);
    ReadScalars(surface, array_names::kCpLower, &s->cp_lower);
    if (ReadScalars(surface, array_names::kSheet, &sheet))
      for (double v : sheet) s->panel_sheet.push_back(static_cast<int>(v));
    vtkFieldData* field = surface->GetFieldData();
    if (vtkDataArray* t = field->GetArray(array_names::kTime); t && t->GetNumberOfTuples() > 0)
      s->time = t->GetTuple1(0);
    if (vtkDataArray* n = field->GetArray(array_names::kStep); n && n->GetNumberOfTuples() > 0)
      s->step = static_cast<int>(n->GetTuple1(0));
    s->state.time = s->time;
  }
  if (wake != nullptr) {
    if (!ReadCells(wake, &s->wake_nodes_inertial, &s->wake_panels)) {
      if (error) *error = "wake: cells other than triangles and quads";
      return false;
    }
    ReadScalars(wake, array_names::kMu, &s->wake_mu);
    ReadScalars(wake, array_names::kAge, &s->wake_age);
  }
  return true;
}

}  // namespace upanel::render
