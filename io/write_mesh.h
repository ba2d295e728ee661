// Writers for the 3D model (world mm). OpenMesh's own writers cannot add the per-panel OBJ groups
// or the custom PLY properties the report contract (CLI-AND-REPORT.md) asks for, hence these.
#pragma once

#include "mesh/model_mesh.h"

#include <string>
#include <vector>

namespace sf::io {

// Wavefront OBJ, one group `panel_<id>` per panel. False and `error` on failure.
bool writeObj(const ModelMesh& model, const std::string& path, std::string& error);

// ASCII PLY with per-vertex `defect` (deg/m^2; zeros when `defect_deg_per_m2` is empty) and
// `panel` (the smallest panel id among the vertex's faces), and per-face `panel`.
bool writePly(const ModelMesh& model, const std::vector<double>& defect_deg_per_m2, const std::string& path,
              std::string& error);

}  // namespace sf::io
