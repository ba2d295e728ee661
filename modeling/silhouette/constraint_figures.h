// The constraint figures of docs/report.md, measured on the final mesh (world mm, each in
// the canvas of the view a stroke was drawn in).
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "silhouette/zippering.h"
#include "sketch/sketch.h"

#include <string>
#include <vector>

namespace sf {

// Where on the sketch a figure is worst: a point (canvas mm) in one view.
struct SketchSpot {
  View view = View::Front;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

struct ConstraintFigures {
  double silhouette_max_dev_mm = 0;        // s-edge vertices to their stroke
  std::string worst_matched_stroke;        // the stroke of that maximum
  SketchSpot worst_matched_spot;           // the vertex, projected
  double silhouette_coverage = 0;          // min over strokes of the share within 0.05 mm of the projection
  std::string least_covered_stroke;        // the stroke of that minimum
  SketchSpot least_covered_spot;           // the middle of its longest run the model misses
  double silhouette_max_protrusion_mm = 0; // the projection beyond a view's silhouettes
  std::string most_protruded_stroke;       // the silhouette nearest to that farthest point
  SketchSpot most_protruded_spot;          // the point of the outline nearest to it
  double feature_max_dev_mm = 0;           // border/seam/fold vertices to their strokes
  std::string worst_feature_stroke;        // the stroke of that maximum
  SketchSpot worst_feature_spot;           // the vertex, projected into the stroke's view
};

// The report's tolerances (docs/report.md, issue 4): strokes matched exactly, every point of
// an outline within kCoverageTolerance_mm of the projection, which reaches at most
// kProtrusionTolerance_mm beyond the outlines.
constexpr double kExactMatch_mm = 1e-6;
constexpr double kCoverageTolerance_mm = 0.05;
constexpr double kProtrusionTolerance_mm = 0.05;

// True when `a` is worse than `b` somewhere: a deviation larger than both b's and
// kExactMatch_mm, less coverage, or a protrusion past both b's and kProtrusionTolerance_mm.
bool worseConstraints(const ConstraintFigures& a, const ConstraintFigures& b);

// A `constraint-not-met` warning for each figure outside its tolerance, naming the stroke at
// fault, where on it (view, mm) and what to change in the sketch.
void warnUnmetConstraints(const ConstraintFigures& figures, Diagnostics& diag);

// The figures of `model` (world mm) against `sketch` (the one its feature tags and `selection`
// index), outlines sampled every 0.5 mm; `selection`: the s-edges matched (empty: no silhouette
// deviation is measured). Without silhouettes, coverage is 1 and protrusion 0. Cannot fail.
ConstraintFigures measureConstraints(const Sketch& sketch, const ModelMesh& model, const std::vector<StrokeSelection>& selection);

}  // namespace sf
