#include "develop/angle_defect.h"

#include <cmath>

namespace sf {

bool isPanelInterior(const ModelMesh& model, TriMesh::VertexHandle v) {
  if (model.mesh.is_boundary(v)) return false;
  for (auto e : model.mesh.ve_range(v)) {
    const FeatureTag& t = model.feature(e);
    if (t.valid() && (t.type == StrokeType::Seam || t.type == StrokeType::Border)) return false;
  }
  return true;
}

DevelopabilityFigures measureDevelopability(const ModelMesh& model, double threshold_deg_per_m2) {
  const TriMesh& m = model.mesh;
  DevelopabilityFigures d;
  d.defect_deg.assign(m.n_vertices(), 0.0);
  d.defect_deg_per_m2.assign(m.n_vertices(), 0.0);
  int below = 0;
  double sum = 0;
  for (auto v : m.vertices()) {
    if (m.is_boundary(v) || m.is_isolated(v)) continue;
    double angles = 0, ring_area = 0;
    for (auto h : m.voh_range(v)) {
      if (!m.face_handle(h).is_valid()) continue;
      const auto p = m.point(v), a = m.point(m.to_vertex_handle(h)), b = m.point(m.to_vertex_handle(m.next_halfedge_handle(h)));
      const auto e1 = a - p, e2 = b - p;
      angles += std::atan2((e1 % e2).norm(), e1 | e2);
      ring_area += 0.5 * (e1 % e2).norm();
    }
    const double defect = std::abs(2 * M_PI - angles) * 180.0 / M_PI;
    d.defect_deg[v.idx()] = defect;
    d.defect_deg_per_m2[v.idx()] = ring_area > 0 ? defect / (ring_area * 1e-6) : 0.0;
    if (!isPanelInterior(model, v)) continue;
    ++d.interior_vertices;
    sum += defect;
    d.max_defect_deg = std::max(d.max_defect_deg, defect);
    if (d.defect_deg_per_m2[v.idx()] < threshold_deg_per_m2) ++below;
  }
  if (d.interior_vertices > 0) {
    d.percent_developable = 100.0 * below / d.interior_vertices;
    d.mean_defect_deg = sum / d.interior_vertices;
  }
  return d;
}

}  // namespace sf
