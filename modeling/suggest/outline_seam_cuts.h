// Seams along an outline as suggested cuts (sketch/outline_seams.h). A piece that spans the walls
// of several extrusions of the visual hull holds its curvature where those walls meet, on the
// hull's creases; a pattern maker seams there (a gusset, a bottom, an end panel). For a piece,
// every run of one outline whose wall lies in it is a candidate: the seam stroke along that run
// and the model edges it cuts, those between the run's wall and the other views' walls.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

struct OutlineSeamCut {
  View view = View::Front;
  int outline = -1;                     // the silhouette's index in the view's strokes
  std::vector<int> segments;            // its segments the run covers, in order along it
  std::vector<Eigen::Vector2d> points;  // the seam stroke: the run's outline points (canvas mm)
  bool closed = false;                  // the whole outline
  std::vector<int> edges;               // model edges it cuts, inside the piece
};

// The candidates for panel `panel` of `model` (faces carry their hull sources: the tessellation's
// provenance; `sketch` the one those index). Runs shorter than kMinOutlineRun_mm and runs whose
// wall meets no other wall in the piece are left out.
std::vector<OutlineSeamCut> outlineSeamCuts(const ModelMesh& model, const Sketch& sketch, int panel);

}  // namespace sf
