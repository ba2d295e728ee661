// Stage 2a (paper §3.3): the feature-aware tessellation of the trimmed hull.
//
// Each sheet (hull_sheets.h) is meshed in its unrolled chart with the feature curves on it as
// constraints (sheet_mesher.h). Sheet boundaries and feature curves are split into pieces of at
// most the target edge length before meshing, the same points for both sides of a shared
// boundary, so the sheets conform and form one manifold mesh. The stroke's own vertices on the
// hull's rims stay mesh vertices; inside a sheet the density follows the target edge length.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "mesh/vertex_constraint.h"
#include "sketch/sketch.h"
#include "tessellate/feature_curves.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace sf {

struct TessellationStats {
  int sheets = 0;
  int feature_runs = 0;
  int mesh_rounds = 0;           // meshing rounds until the sheets conformed
  double min_angle_deg = 0;      // over all triangles of the tessellated hull
  int small_angle_triangles = 0;   // triangles with an angle below 20 degrees...
  int unforced_small_angles = 0;   // ...of which none of the edges is a constraint
};

struct Tessellation {
  ModelMesh mesh;                          // the tessellated hull H (world mm), panels and feature tags set
  std::vector<Eigen::Vector3d> hull_position;  // per vertex: its position on H (the mesh M starts equal)
  std::vector<VertexConstraint> constraints;   // per vertex
  std::vector<FeatureCurve> features;          // as laid on the hull
  std::vector<int> mirror;  // `symmetry: x`: per vertex, its mirror image about x = 0 (mirror_halves.h); else empty
  TessellationStats stats;
};

// `hull` is the trimmed visual hull with face provenance. Returns nullopt with an error on failure.
std::optional<Tessellation> tessellateHull(const Sketch& sketch, const ModelMesh& hull, double target_edge_mm,
                                           Diagnostics& diag);

}  // namespace sf
