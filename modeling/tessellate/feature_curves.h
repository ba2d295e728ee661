// Feature strokes (seams, folds) laid onto the trimmed hull as 3D polylines (paper §3.3).
//
// A stroke drawn in one view is projected along that view's depth onto the surface the viewer
// sees: the first hull face hit by the ray coming from the viewer (nearer sheets hide farther
// ones). The polyline bends where the stroke crosses a hull crease or sheet boundary, so each of
// its segments is straight on one planar piece of the hull and projects exactly onto the stroke.
// Parts of a stroke outside the hull's projection are clipped.
//
// A feature paired across two views is first reconstructed as a 3D curve (curve_reconstruction.h);
// it is laid onto the hull along its first stroke's view, with the reconstructed curve's points
// among the breakpoints, and every laid point remembers its position on the 3D curve (target).
// A pair drawn level in both views (every point at one height on their shared axis) is the
// hull's section at that height instead, all the way round within both strokes' extents. The
// far side's copy of a symmetric design's feature (Stroke::far_side) is laid where its points
// meet the hull farthest from its view's viewer.
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "sketch/sketch.h"
#include "tessellate/hull_sheets.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

struct FeaturePoint {
  Eigen::Vector3d position;  // on the hull, world mm
  Eigen::Vector3d target;    // where the draft model keeps it: `position`, or on the paired 3D curve
  int hull_vertex = -1;      // set when the point is a hull vertex
  int hull_edge = -1;        // set when the point lies inside a hull edge...
  double edge_t = 0;         // ...at this parameter from the edge's halfedge-0 source
};

// One visible run of a feature stroke.
struct FeatureCurve {
  StrokeRef stroke;   // the stroke laid (its view is the projection direction)
  StrokeRef partner;  // the paired stroke, or invalid
  StrokeType type = StrokeType::Seam;
  std::vector<FeaturePoint> points;
  std::vector<int> segment_face;  // per segment k (points k, k+1): the hull face holding it
};

// Lays every seam and fold (one curve per visible run). `sheets`: findSheets of this sketch and
// hull. Never an error: a pair whose 3D reconstruction fails is laid from its first stroke alone
// (Code::PairNoOverlap warning), and a stroke that misses the hull entirely is left out
// (Code::FeatureMissesModel warning).
std::vector<FeatureCurve> layFeatureCurves(const Sketch& sketch, const ModelMesh& hull, const HullSheets& sheets,
                                           Diagnostics& diag);

}  // namespace sf
