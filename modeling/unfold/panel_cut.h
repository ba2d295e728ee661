// Pipeline stage 4a: each panel cut out of the model along its seams and borders, as a
// standalone triangle mesh ready to be flattened.
#pragma once

#include "mesh/model_mesh.h"

#include <Eigen/Core>
#include <vector>

namespace sf {

struct PanelMesh {
  int panel = 0;
  Eigen::MatrixX3d V;             // world mm; a model vertex on a cut appears once per side
  Eigen::MatrixX3i F;             // same orientation as the model's faces
  std::vector<int> model_vertex;  // per panel vertex: the model vertex it copies
  std::vector<int> model_face;    // per panel face: the model face
  std::vector<std::vector<int>> boundary_loops;  // panel vertex ids, each loop in order
  int euler_characteristic = 0;   // V - E + F of the cut panel

  // Only a topological disk can be flattened without a further cut.
  bool isDisk() const { return euler_characteristic == 1 && boundary_loops.size() == 1; }
  // Its genus, from the Euler characteristic of a surface with that many boundary loops.
  int handles() const { return (2 - euler_characteristic - static_cast<int>(boundary_loops.size())) / 2; }
};

// Cuts every panel (ModelMesh::panel labels, see labelPanels) along the edges where
// separatesPanels holds, and along the panel's boundary. Panels in label order, 0 to the largest
// label (a label no face has gives an empty PanelMesh). Cannot fail.
std::vector<PanelMesh> cutPanels(const ModelMesh& model);

// One panel cut out so, and also along the model edges `also_cut` (model edge ids; see disk_cut).
PanelMesh cutPanel(const ModelMesh& model, int panel, std::vector<int> also_cut = {});

// Per panel vertex, the sum of its triangles' area normals (not normalized; zero for a vertex in
// no triangle): the direction its surface faces.
std::vector<Eigen::Vector3d> areaWeightedNormals(const PanelMesh& panel);

// Boundary loops of a triangle mesh given by its faces (vertex ids < vertex_count).
std::vector<std::vector<int>> boundaryLoops(const Eigen::MatrixX3i& F, int vertex_count);

}  // namespace sf
