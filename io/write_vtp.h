// VTK XML poly data (.vtp) of the model for ParaView, through VTK's XML writer. Point arrays
// `defect_deg_per_m2`, `panel`, `feature` (index of the feature stroke through the vertex, -1
// for none, see the field array `feature_ids`), cell array `panel`; coordinates in world mm.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace sf::io {

// The model as VTK poly data with the arrays above (also what the error map renders).
vtkSmartPointer<vtkPolyData> modelPolyData(const ModelMesh& model, const Sketch& sketch,
                                           const std::vector<double>& defect_deg_per_m2);

// False, with a Code::Io error naming the file, on failure; written beside and renamed.
bool writeVtp(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect_deg_per_m2,
              const std::string& path, Diagnostics& diag);

}  // namespace sf::io
