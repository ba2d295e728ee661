#include "develop/local_flattening.h"

#include "develop/angle_defect.h"
#include "sketch/view_frame.h"

#include <cmath>

namespace sf {
namespace {

// 2 pi minus the corner angles at v, with v placed at p.
double defectAt(const TriMesh& m, TriMesh::VertexHandle v, const OpenMesh::Vec3d& p) {
  double sum = 0;
  for (auto h : m.voh_range(v)) {
    if (!m.face_handle(h).is_valid()) continue;
    const auto a = m.point(m.to_vertex_handle(h)) - p;
    const auto b = m.point(m.to_vertex_handle(m.next_halfedge_handle(h))) - p;
    sum += std::atan2((a % b).norm(), a | b);
  }
  return 2 * M_PI - sum;
}

}  // namespace

int flattenLocally(ModelMesh& model, const std::vector<VertexConstraint>& constraints, const std::vector<char>& in_fold,
                   double threshold_deg_per_m2) {
  TriMesh& m = model.mesh;
  int moved = 0;
  for (auto v : m.vertices()) {
    const VertexConstraint& c = constraints[v.idx()];
    if (c.kind == VertexConstraint::Kind::Fixed || !isPanelInterior(model, v) || touchesMarkedFace(m, v, in_fold)) continue;
    const OpenMesh::Vec3d p0 = m.point(v);
    const double f0 = defectAt(m, v, p0);
    double ring_area_m2 = 0;
    for (auto h : m.voh_range(v))
      if (m.face_handle(h).is_valid())
        ring_area_m2 += 0.5e-6 * ((m.point(m.to_vertex_handle(h)) - p0) % (m.point(m.to_vertex_handle(m.next_halfedge_handle(h))) - p0)).norm();
    if (std::abs(f0) * 180.0 / M_PI <= threshold_deg_per_m2 * ring_area_m2) continue;
    OpenMesh::Vec3d dir;
    if (c.kind == VertexConstraint::Kind::SlideAlongDepth) {
      dir = OpenMesh::Vec3d(0, 0, 0);
      dir[ViewFrame::of(c.view).depth_axis] = 1;
    } else {
      dir = OpenMesh::Vec3d(0, 0, 0);
      for (auto h : m.voh_range(v)) {
        if (!m.face_handle(h).is_valid()) continue;
        dir += (m.point(m.to_vertex_handle(h)) - p0) % (m.point(m.to_vertex_handle(m.next_halfedge_handle(h))) - p0);
      }
      if (dir.norm() == 0) continue;
      dir /= dir.norm();
    }
    double mean_edge = 0;
    int n = 0;
    for (auto w : m.vv_range(v)) mean_edge += (m.point(w) - p0).norm(), ++n;
    const double limit = 0.25 * mean_edge / std::max(n, 1);
    // Secant steps on f(delta) = defect at p0 + delta * dir.
    double d0 = 0, f_prev = f0, d1 = 0.1 * limit, f1 = defectAt(m, v, p0 + d1 * dir);
    for (int step = 0; step < 4 && std::abs(f1 - f_prev) > 1e-15; ++step) {
      const double d2 = std::clamp(d1 - f1 * (d1 - d0) / (f1 - f_prev), -limit, limit);
      d0 = d1, f_prev = f1;
      d1 = d2, f1 = defectAt(m, v, p0 + d1 * dir);
    }
    if (std::abs(f1) < std::abs(f0)) {
      m.set_point(v, p0 + d1 * dir);
      ++moved;
    }
  }
  return moved;
}

}  // namespace sf
