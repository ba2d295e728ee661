#include "hull/pass_through_vertices.h"

#include <Eigen/Geometry>

#include <vector>

namespace sf::hull {
namespace {

bool sameSource(const HullSource& a, const HullSource& b) {
  if (a.count != b.count) return false;
  for (int i = 0; i < a.count; ++i)
    if (!b.contains(a.segments[static_cast<size_t>(i)])) return false;
  return true;
}

Eigen::Vector3d faceNormal(const TriMesh& m, TriMesh::FaceHandle f) {
  const auto c = faceCorners(m, f);
  return (c[1] - c[0]).cross(c[2] - c[0]);
}

// Distance of p from the line through a and b, and whether it lies strictly between them.
bool onSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  const Eigen::Vector3d d = b - a;
  const double len2 = d.squaredNorm();
  if (len2 <= 0) return false;
  const double t = (p - a).dot(d) / len2;
  return t > 0 && t < 1 && (a + t * d - p).norm() <= tol;
}

class Simplifier {
 public:
  Simplifier(ModelMesh& hull, double tol, double merge) : model_(hull), m_(hull.mesh), tol_(tol), merge_(merge) {}

  bool tryRemove(TriMesh::VertexHandle v) {
    if (m_.is_isolated(v)) return false;
    // A neighbour at (almost) the same point: the faces on the edge between them are slivers,
    // which no tessellation can mesh.
    for (auto h : m_.voh_range(v)) {
      const auto w = m_.to_vertex_handle(h);
      if ((m_.point(w) - m_.point(v)).norm() <= merge_ && m_.is_collapse_ok(h) && fanStaysValid(v, w)) {
        m_.collapse(h);
        return true;
      }
    }
    // The planes of the fan: faces grouped by normal, each group of one silhouette source.
    std::vector<TriMesh::FaceHandle> faces;
    std::vector<int> group;
    std::vector<Eigen::Vector3d> plane_normal;
    std::vector<TriMesh::FaceHandle> plane_face;
    for (auto f : m_.vf_range(v)) {
      Eigen::Vector3d n = faceNormal(m_, f);
      if (n.norm() <= 0) return false;
      n.normalize();
      int g = -1;
      for (size_t k = 0; k < plane_normal.size() && g < 0; ++k)
        if (n.dot(plane_normal[k]) > 1 - 1e-9) g = static_cast<int>(k);
      if (g < 0) {
        g = static_cast<int>(plane_normal.size());
        plane_normal.push_back(n);
        plane_face.push_back(f);
      } else if (!sameSource(model_.hullSource(f), model_.hullSource(plane_face[static_cast<size_t>(g)]))) {
        return false;
      }
      faces.push_back(f);
      group.push_back(g);
    }
    if (plane_normal.size() > 2) return false;
    const Eigen::Vector3d p = toEigen(m_.point(v));
    // Every fan vertex on its face's plane, within the tolerance.
    for (size_t i = 0; i < faces.size(); ++i)
      for (auto u : m_.fv_range(faces[i]))
        if (std::abs((toEigen(m_.point(u)) - p).dot(plane_normal[static_cast<size_t>(group[i])])) > tol_) return false;

    // Where v may go: along its boundary or crease line, or anywhere in its one plane.
    std::vector<TriMesh::VertexHandle> line;
    if (m_.is_boundary(v)) {
      if (plane_normal.size() != 1) return false;
      const auto out = m_.halfedge_handle(v);  // the outgoing boundary halfedge
      line = {m_.to_vertex_handle(out), m_.from_vertex_handle(m_.prev_halfedge_handle(out))};
    } else if (plane_normal.size() == 2) {
      for (auto h : m_.voh_range(v)) {
        const auto f0 = m_.face_handle(h), f1 = m_.face_handle(m_.opposite_halfedge_handle(h));
        if (faceNormal(m_, f0).normalized().dot(faceNormal(m_, f1).normalized()) <= 1 - 1e-9) line.push_back(m_.to_vertex_handle(h));
      }
    }
    std::vector<TriMesh::VertexHandle> candidates = line;
    if (!line.empty()) {
      if (line.size() != 2 || !onSegment(p, toEigen(m_.point(line[0])), toEigen(m_.point(line[1])), tol_)) return false;
    } else {
      for (auto w : m_.vv_range(v)) candidates.push_back(w);
    }
    for (auto w : candidates) {
      const auto h = m_.find_halfedge(v, w);
      if (h.is_valid() && m_.is_collapse_ok(h) && fanStaysValid(v, w)) {
        m_.collapse(h);
        return true;
      }
    }
    return false;
  }

 private:
  // Moving v onto w keeps every remaining face non-degenerate and turned the same way.
  bool fanStaysValid(TriMesh::VertexHandle v, TriMesh::VertexHandle w) const {
    const Eigen::Vector3d q = toEigen(m_.point(w));
    for (auto f : m_.vf_range(v)) {
      std::array<Eigen::Vector3d, 3> c;
      bool has_w = false;
      int k = 0;
      for (auto u : m_.fv_range(f)) {
        has_w = has_w || u == w;
        c[static_cast<size_t>(k++)] = u == v ? q : toEigen(m_.point(u));
      }
      if (has_w) continue;  // the two faces on v-w disappear
      const Eigen::Vector3d before = faceNormal(m_, f), after = (c[1] - c[0]).cross(c[2] - c[0]);
      if (triangleAspect(c[0], c[1], c[2]) <= 1e-6 || after.dot(before) <= 0) return false;
    }
    return true;
  }

  ModelMesh& model_;
  TriMesh& m_;
  double tol_, merge_;
};

}  // namespace

int removePassThroughVertices(ModelMesh& hull, double tolerance_mm, double merge_mm) {
  Simplifier simplifier(hull, tolerance_mm, merge_mm);
  int removed = 0;
  for (bool changed = true; changed;) {
    changed = false;
    for (auto v : hull.mesh.vertices()) {
      if (hull.mesh.status(v).deleted() || !simplifier.tryRemove(v)) continue;
      ++removed;
      changed = true;
    }
  }
  hull.mesh.garbage_collection();
  hull.mesh.update_normals();
  return removed;
}

}  // namespace sf::hull
