// Writers for the 3D model (world mm). OpenMesh's own writers cannot add the per-panel OBJ groups
// or the custom PLY properties the report contract (docs/report.md) asks for, hence these.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"

#include <string>
#include <vector>

namespace sf::io {

// Wavefront OBJ: one group `panel_<id>` of faces per panel, one group `feature_<stroke id>` of
// line elements per feature stroke. False, with a Code::Io error
// naming the file, on failure (both writers).
bool writeObj(const ModelMesh& model, const Sketch& sketch, const std::string& path, Diagnostics& diag);

// ASCII PLY with per-vertex `defect` (deg/m^2; zeros when `defect_deg_per_m2` is empty) and
// `panel` (the smallest panel id among the vertex's faces), per-face `panel`, and an `edge`
// element of the feature edges with `feature` (an index; `comment feature <index> <stroke id>`
// lines in the header name them).
bool writePly(const ModelMesh& model, const Sketch& sketch, const std::vector<double>& defect_deg_per_m2,
              const std::string& path, Diagnostics& diag);

// Feature strokes present on the mesh, in a stable order, with their edges.
std::vector<std::pair<std::string, std::vector<TriMesh::EdgeHandle>>> featureEdges(const ModelMesh& model, const Sketch& sketch);

}  // namespace sf::io
