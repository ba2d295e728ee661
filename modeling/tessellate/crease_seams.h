// The hull creases that seams along an outline cut (sketch/outline_seams.h; docs/format.md,
// "Seams along an outline").
//
// A run of a seam along its view's outline covers some segments of one silhouette; their wall is
// the set of hull faces lying on those segments' extrusions. The wall is cut from the walls of
// the other views along its two edges: the near crease (the wall's edge toward the view's viewer)
// and the far one. Where the run ends, the wall stays joined to the same outline's next wall.
// Where the wall has no area (the hull only touches the run's extrusion, as a cylinder touches a
// rectangle's top side), the seam is the line it touches along. With `pair`, only the crease
// nearer the partner stroke (seen in the partner's view) is seamed.
//
// Each crease is a set of edges of the trimmed hull; the tessellation keeps them as chains of
// mesh edges and tags those as the seam (tessellation_steps.h).
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

#include <vector>

namespace sf {

struct CreaseSeam {
  StrokeRef stroke;   // the seam stroke
  StrokeRef partner;  // its pair, or invalid
  CreaseSide side = CreaseSide::Near;
  std::vector<int> hull_edges;  // edges of the hull (its edge indices)
};

// `hull`: the trimmed visual hull with face provenance (hull/visual_hull.h). A seam along an
// outline whose run cuts nothing (no other view's wall meets its wall, and the hull does not
// touch it along a line) gets a Code::SeamSeparatesNothing warning naming it. Never an error.
std::vector<CreaseSeam> findCreaseSeams(const Sketch& sketch, const ModelMesh& hull, Diagnostics& diag);

}  // namespace sf
