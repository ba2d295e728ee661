// Developability measures of docs/report.md: the angle defect |2 pi - sum of corner angles|
// of a vertex (degrees), and D(V), that defect divided by the area of the vertex's 1-ring in m^2.
#pragma once

#include "mesh/model_mesh.h"

#include <vector>

namespace sf {

struct DevelopabilityFigures {
  std::vector<double> defect_deg;          // per vertex (0 on the mesh boundary, where it is undefined)
  std::vector<double> defect_deg_per_m2;   // per vertex, D(V)
  double percent_developable = 0;          // of panel-interior vertices with D(V) below the threshold
  double mean_defect_deg = 0, max_defect_deg = 0;  // over panel-interior vertices
  int interior_vertices = 0;
};

// A panel-interior vertex: not on the mesh boundary and not on a seam or border edge.
bool isPanelInterior(const ModelMesh& model, TriMesh::VertexHandle v);

// The figures of every vertex of `model` (world mm; D(V) in deg/m^2); the summary figures over
// its panel-interior vertices, those below `threshold_deg_per_m2` counted developable. Cannot
// fail; a mesh without interior vertices gives zeros.
DevelopabilityFigures measureDevelopability(const ModelMesh& model, double threshold_deg_per_m2);

}  // namespace sf
