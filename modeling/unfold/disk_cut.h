// A panel that is not a disk only because it has several boundary loops (a seam that stops short
// of the panel's edge leaves a slit, a seam drawn round an end leaves a tube) is made one by
// cutting it on from each further loop to the rest along the shortest path over its edges, as a
// pattern maker extends a seam to the edge. A panel with handles, or closed, is left alone.
#pragma once

#include "mesh/model_mesh.h"
#include "unfold/panel_cut.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

struct DiskCut {
  std::vector<int> model_edges;  // the model edges to cut along (none: the panel cannot be made a disk so)
  struct Path {
    Eigen::Vector3d from, to;    // world mm: on the loops joined so far, on the loop it reaches
    double length_mm = 0;
    int loop = 0;                // the loop reached (index into the panel's boundary_loops)
  };
  std::vector<Path> paths;       // one per further loop, shortest first
};

// The cut joining every boundary loop of `panel` (cut from `model`) to its longest one, each
// further loop by the shortest path from the loops and paths joined before it (a tree, so the
// panel cut along it is a disk). Empty when the panel has handles or fewer than two loops, or a
// loop cannot be reached over the panel's edges. Cannot fail otherwise.
DiskCut diskCut(const ModelMesh& model, const PanelMesh& panel);

}  // namespace sf
