#include "mesh/model_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace sf {

namespace {
constexpr const char* kHullSource = "sf:hull_source";
constexpr const char* kPanel = "sf:panel";
constexpr const char* kEdgeFeature = "sf:edge_feature";
}  // namespace

std::string featureId(const Sketch& sketch, const FeatureTag& tag) {
  const std::string& id = strokeAt(sketch, tag.stroke).id;
  return tag.crease == CreaseSide::Far ? id + " (far)" : id;
}

ModelMesh::ModelMesh() { addProperties(); }

ModelMesh::ModelMesh(const ModelMesh& other) : mesh(other.mesh) { findProperties(); }

ModelMesh& ModelMesh::operator=(const ModelMesh& other) {
  mesh = other.mesh;
  findProperties();
  return *this;
}

void ModelMesh::addProperties() {
  mesh.add_property(hull_source_, kHullSource);
  mesh.add_property(panel_, kPanel);
  mesh.add_property(edge_feature_, kEdgeFeature);
}

void ModelMesh::findProperties() {
  // OpenMesh copies properties with the mesh; only the handles need looking up again.
  if (!mesh.get_property_handle(hull_source_, kHullSource) || !mesh.get_property_handle(panel_, kPanel) ||
      !mesh.get_property_handle(edge_feature_, kEdgeFeature))
    addProperties();
}

std::vector<Eigen::Vector3d> vertexPositions(const TriMesh& mesh) {
  std::vector<Eigen::Vector3d> p;
  p.reserve(mesh.n_vertices());
  for (auto v : mesh.vertices()) p.push_back(toEigen(mesh.point(v)));
  return p;
}

void setVertexPositions(TriMesh& mesh, const std::vector<Eigen::Vector3d>& positions) {
  for (auto v : mesh.vertices()) mesh.set_point(v, {positions[v.idx()].x(), positions[v.idx()].y(), positions[v.idx()].z()});
  mesh.update_normals();
}

std::array<Eigen::Vector3d, 3> faceCorners(const TriMesh& mesh, TriMesh::FaceHandle f) {
  auto it = mesh.cfv_iter(f);
  const Eigen::Vector3d a = toEigen(mesh.point(*it)), b = toEigen(mesh.point(*++it)), c = toEigen(mesh.point(*++it));
  return {a, b, c};
}

double triangleAspect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return longest2 > 0 ? (b - a).cross(c - a).norm() / longest2 : 0.0;
}

bool touchesMarkedFace(const TriMesh& mesh, TriMesh::VertexHandle v, const std::vector<char>& marked) {
  if (marked.empty()) return false;
  for (auto f : mesh.vf_range(v))
    if (marked[static_cast<size_t>(f.idx())]) return true;
  return false;
}

double surfaceArea(const TriMesh& mesh) {
  double a = 0;
  for (auto f : mesh.faces()) {
    auto it = mesh.cfv_iter(f);
    const auto p0 = mesh.point(*it++), p1 = mesh.point(*it++), p2 = mesh.point(*it);
    a += 0.5 * ((p1 - p0) % (p2 - p0)).norm();
  }
  return a;
}

double enclosedVolume(const TriMesh& mesh) {
  double v = 0;
  for (auto f : mesh.faces()) {
    auto it = mesh.cfv_iter(f);
    const auto p0 = mesh.point(*it++), p1 = mesh.point(*it++), p2 = mesh.point(*it);
    v += (p0 | (p1 % p2)) / 6.0;
  }
  return v;
}

int boundaryLoopCount(const TriMesh& mesh) {
  std::vector<char> seen(mesh.n_halfedges(), 0);
  int loops = 0;
  for (auto h : mesh.halfedges()) {
    if (!mesh.is_boundary(h) || seen[h.idx()]) continue;
    ++loops;
    for (auto g = h; !seen[g.idx()]; g = mesh.next_halfedge_handle(g)) seen[g.idx()] = 1;
  }
  return loops;
}

bool isClosed(const TriMesh& mesh) {
  for (auto e : mesh.edges())
    if (mesh.is_boundary(e)) return false;
  return true;
}

bool isEdgeManifold(const TriMesh& mesh) {
  for (auto v : mesh.vertices())
    if (!mesh.is_manifold(v)) return false;
  return true;
}

}  // namespace sf
