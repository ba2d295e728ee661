#include "io/write_vtp.h"

#include "io/atomic_file.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkXMLPolyDataWriter.h>

#include <climits>
#include <filesystem>
#include <map>

namespace sf::io {

vtkSmartPointer<vtkPolyData> modelPolyData(const ModelMesh& model, const Sketch& sketch,
                                           const std::vector<double>& defect_deg_per_m2) {
  const TriMesh& m = model.mesh;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (auto v : m.vertices()) {
    const auto& p = m.point(v);
    points->InsertNextPoint(p[0], p[1], p[2]);
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> cell_panel;
  cell_panel->SetName("panel");
  for (auto f : m.faces()) {
    vtkIdType ids[3];
    int k = 0;
    for (auto v : m.fv_range(f)) ids[k++] = v.idx();
    polys->InsertNextCell(3, ids);
    cell_panel->InsertNextValue(model.panel(f));
  }
  vtkNew<vtkDoubleArray> defect;
  defect->SetName("defect_deg_per_m2");
  vtkNew<vtkIntArray> point_panel, feature;
  point_panel->SetName("panel");
  feature->SetName("feature");
  std::map<std::string, int> feature_index;
  vtkNew<vtkStringArray> feature_ids;
  feature_ids->SetName("feature_ids");
  for (auto v : m.vertices()) {
    defect->InsertNextValue(defect_deg_per_m2.empty() ? 0.0 : defect_deg_per_m2[v.idx()]);
    int panel = INT_MAX;
    for (auto f : m.vf_range(v)) panel = std::min(panel, model.panel(f));
    point_panel->InsertNextValue(panel == INT_MAX ? -1 : panel);
    int index = -1;
    for (auto e : m.ve_range(v)) {
      const FeatureTag& t = model.feature(e);
      if (!t.valid()) continue;
      const std::string& id = strokeAt(sketch, t.stroke).id;
      auto [it, fresh] = feature_index.emplace(id, static_cast<int>(feature_index.size()));
      if (fresh) feature_ids->InsertNextValue(id);
      index = it->second;
      break;
    }
    feature->InsertNextValue(index);
  }
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetCellData()->AddArray(cell_panel);
  poly->GetPointData()->AddArray(defect);
  poly->GetPointData()->AddArray(point_panel);
  poly->GetPointData()->AddArray(feature);
  poly->GetFieldData()->AddArray(feature_ids);
  return poly;
}

bool writeVtp(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect_deg_per_m2,
              const std::string& path, Diagnostics& diag) {
  const vtkSmartPointer<vtkPolyData> poly = modelPolyData(model, sketch, defect_deg_per_m2);

  // VTK writes in place; write beside the target and rename so a failed write leaves nothing half done.
  const std::string tmp = path + ".saving";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(tmp.c_str());
  writer->SetInputData(poly);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    return cannotWrite(diag, path, "VTK's XML writer failed");
  }
  return replaceWithTemporary(tmp, path, diag);
}

}  // namespace sf::io
