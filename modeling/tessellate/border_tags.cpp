#include "tessellate/border_tags.h"

#include "hull/visual_hull.h"
#include "sketch/outline.h"
#include "sketch/view_frame.h"

namespace sf {

void tagBorderEdges(const Sketch& sketch, ModelMesh& model) {
  for (auto e : model.mesh.edges()) {
    if (!model.mesh.is_boundary(e)) continue;
    const auto h = model.mesh.halfedge_handle(e, 0);
    const Eigen::Vector3d mid = 0.5 * (toEigen(model.mesh.point(model.mesh.from_vertex_handle(h))) + toEigen(model.mesh.point(model.mesh.to_vertex_handle(h))));
    double best = kBorderOnOutline_mm;
    for (View v : kAllViews) {
      const auto& strokes = sketch.view(v).strokes;
      for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
        if (strokes[i].type != StrokeType::Border) continue;
        const double d = distanceToPolyline(strokes[i].points, strokes[i].closed, ViewFrame::of(v).toCanvas(mid));
        if (d <= best) {
          best = d;
          const auto partner = strokes[i].pair.empty() ? std::nullopt : findStroke(sketch, strokes[i].pair);
          model.feature(e) = FeatureTag{{v, i}, partner.value_or(StrokeRef{}), StrokeType::Border};
        }
      }
    }
  }
}

}  // namespace sf
