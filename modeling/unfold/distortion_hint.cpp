#include "unfold/distortion_hint.h"

#include "sketch/view_frame.h"
#include "unfold/abf_plus_plus.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace sf {
std::vector<View> drawnViews(const Sketch* sketch) {
  std::vector<View> views;
  if (sketch)
    for (View v : kAllViews)
      if (sketch->view(v).present) views.push_back(v);
  if (views.empty()) views.assign(kAllViews.begin(), kAllViews.end());
  return views;
}

namespace {

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100 * fraction);
  return text;
}

}  // namespace

std::vector<CurvatureSpot> curvatureSpots(const PanelMesh& panel, const Sketch* sketch, int max_spots, double min_share) {
  const std::vector<double> defect = interiorAngleDefects(panel.F, cornerAngles(Eigen::MatrixXd(panel.V), panel.F), panel.V.rows(),
                                                         panel.boundary_loops);
  const std::vector<Eigen::Vector3d> normal = areaWeightedNormals(panel);
  const double total = std::accumulate(defect.begin(), defect.end(), 0.0);
  std::vector<CurvatureSpot> spots;
  if (total <= 0) return spots;
  // A spot gathers the curvature within a tenth of the panel's size (at least 10 mm): a corner
  // of a tray, the crown of a dome; what is left goes to the next spot.
  double area = 0;
  for (Eigen::Index f = 0; f < panel.F.rows(); ++f) {
    const Eigen::Vector3d a = panel.V.row(panel.F(f, 0)), b = panel.V.row(panel.F(f, 1)), c = panel.V.row(panel.F(f, 2));
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  const double radius = std::max(10.0, 0.1 * std::sqrt(area));
  std::vector<char> taken(defect.size(), 0);
  const std::vector<View> views = drawnViews(sketch);
  while (static_cast<int>(spots.size()) < max_spots) {
    int peak = -1;
    for (size_t v = 0; v < defect.size(); ++v)
      if (!taken[v] && (peak < 0 || defect[v] > defect[static_cast<size_t>(peak)])) peak = static_cast<int>(v);
    if (peak < 0 || defect[static_cast<size_t>(peak)] <= 0) break;
    CurvatureSpot spot;
    spot.vertex = peak;
    spot.world = panel.V.row(peak);
    Eigen::Vector3d facing = Eigen::Vector3d::Zero();
    for (size_t v = 0; v < defect.size(); ++v) {
      if (taken[v] || (Eigen::Vector3d(panel.V.row(static_cast<Eigen::Index>(v))) - spot.world).norm() > radius) continue;
      taken[v] = 1;
      spot.curvature_deg += defect[v] * 180.0 / M_PI;
      facing += normal[v];
    }
    if (!spots.empty() && spot.curvature_deg * M_PI / 180.0 < min_share * total) break;
    double best = -2;
    for (View view : views) {
      const double c = ViewFrame::of(view).towardViewer().dot(facing.normalized());
      if (c > best) best = c, spot.view = view;
    }
    spot.canvas = ViewFrame::of(spot.view).toCanvas(spot.world);
    spots.push_back(spot);
  }
  return spots;
}

std::string describeDistortedPattern(const std::string& name, const PatternFigures& f, const std::vector<CurvatureSpot>& spots) {
  std::string text = name + ": the pattern is " + percent(std::abs(f.area_error)) + (f.area_error < 0 ? " smaller" : " larger") +
                     " than its surface, and its edges are off their 3D lengths by " + percent(f.edge_error_p95) +
                     " (95th percentile); the pieces would not sew into the drawn shape. " +
                     std::to_string(static_cast<int>(std::lround(f.curvature_deg))) + " deg of curvature cannot lie flat";
  if (spots.empty()) return text + ".";
  text += "; most of it sits at";
  for (size_t k = 0; k < spots.size(); ++k) {
    char place[160];
    std::snprintf(place, sizeof place, "%s (%.0f, %.0f) mm in the %s view (%.0f deg)", k == 0 ? "" : ",", spots[k].canvas.x(),
                  spots[k].canvas.y(), viewName(spots[k].view), spots[k].curvature_deg);
    text += place;
  }
  return text + ". A dart or seam from the panel's edge to each would let it lie flat.";
}

}  // namespace sf
