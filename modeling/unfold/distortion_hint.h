// What to tell the designer about a pattern that would not sew back into the drawn shape: how
// far off it is, and where on the sketch the curvature it cannot take sits, so a dart or seam
// can go there (docs/report.md, warning `pattern-distorted`).
#pragma once

#include "sketch/sketch.h"
#include "unfold/panel_cut.h"
#include "unfold/pattern_figures.h"

#include <Eigen/Core>
#include <string>
#include <vector>

namespace sf {

// A place where a panel's Gaussian curvature concentrates: the interior vertices within
// `radius_mm` of its peak vertex, their summed angle defect, and where it shows on the sketch.
struct CurvatureSpot {
  int vertex = 0;                 // panel vertex of the peak
  Eigen::Vector3d world;          // its position (world mm)
  double curvature_deg = 0;       // summed angle defect of the vertices around it
  View view = View::Front;        // the drawn view that faces it most
  Eigen::Vector2d canvas;         // its canvas (u, v) in that view (mm)
};

// The sketch's present views (all three without a sketch, or when none is present).
std::vector<View> drawnViews(const Sketch* sketch);

// The spots of the panel's interior curvature, largest first: the first, then each further one
// that holds at least `min_share` of the whole (at most `max_spots`). The view is one of the
// sketch's present ones (any of the three without a sketch). None for a panel without interior
// curvature; cannot fail.
std::vector<CurvatureSpot> curvatureSpots(const PanelMesh& panel, const Sketch* sketch, int max_spots = 6, double min_share = 0.1);

// "panel 0: the pattern is 6.9 % smaller than its surface ...; a dart or seam toward (x, y) mm
// in the front view ... would let it lie flat." For patternDistorted(figures).
std::string describeDistortedPattern(const std::string& name, const PatternFigures& figures,
                                     const std::vector<CurvatureSpot>& spots);

}  // namespace sf
