// The modeling mesh: an OpenMesh triangle mesh in world millimetres (see view_frame.h) with the
// per-element data the pipeline stages hand to each other.
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Core>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <array>
#include <string>
#include <vector>

namespace sf {

struct MeshTraits : public OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::PrevHalfedge);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<MeshTraits>;

// A mesh point (world mm) as an Eigen vector.
inline Eigen::Vector3d toEigen(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

// The silhouette segments whose extrusion (wall) a hull face lies on. A face lies on at most
// two walls: a plane can contain the depth axes of two views (the top of a box is on the walls
// of the front and the side outlines' top edges), never of three.
struct HullSource {
  std::array<SegmentRef, 2> segments{};
  int count = 0;
  void add(const SegmentRef& s) {
    if (count < 2) segments[static_cast<size_t>(count++)] = s;
  }
  bool contains(const SegmentRef& s) const {
    for (int i = 0; i < count; ++i)
      if (segments[static_cast<size_t>(i)] == s) return true;
    return false;
  }
};

// What a feature edge or vertex belongs to (filled by the tessellation stage).
// Which crease of its wall a seam along an outline cuts (sketch/outline_seams.h): the wall's edge
// toward its view's viewer, or the one away from it; None for every other feature edge.
enum class CreaseSide { None, Near, Far };

struct FeatureTag {
  StrokeRef stroke;   // invalid when the element is on no feature
  StrokeRef partner;  // the same feature in a second view, if paired
  StrokeType type = StrokeType::Border;
  CreaseSide crease = CreaseSide::None;
  bool valid() const { return stroke.valid(); }
};

// A valid tag's feature as the report names it: its stroke's id, "<id> (far)" on the far crease
// of a seam along an outline. `sketch` is the one the tag indexes.
std::string featureId(const Sketch& sketch, const FeatureTag& tag);

// The mesh and handles to its properties. Copying keeps the properties (OpenMesh copies them).
class ModelMesh {
 public:
  ModelMesh();
  ModelMesh(const ModelMesh& other);
  ModelMesh& operator=(const ModelMesh& other);

  TriMesh mesh;

  HullSource& hullSource(TriMesh::FaceHandle f) { return mesh.property(hull_source_, f); }
  const HullSource& hullSource(TriMesh::FaceHandle f) const { return mesh.property(hull_source_, f); }
  int& panel(TriMesh::FaceHandle f) { return mesh.property(panel_, f); }
  int panel(TriMesh::FaceHandle f) const { return mesh.property(panel_, f); }
  FeatureTag& feature(TriMesh::EdgeHandle e) { return mesh.property(edge_feature_, e); }
  const FeatureTag& feature(TriMesh::EdgeHandle e) const { return mesh.property(edge_feature_, e); }

 private:
  void addProperties();
  void findProperties();
  OpenMesh::FPropHandleT<HullSource> hull_source_;
  OpenMesh::FPropHandleT<int> panel_;
  OpenMesh::EPropHandleT<FeatureTag> edge_feature_;
};

// Every vertex's position in vertex order (world mm), and back (face normals updated).
std::vector<Eigen::Vector3d> vertexPositions(const TriMesh& mesh);
void setVertexPositions(TriMesh& mesh, const std::vector<Eigen::Vector3d>& positions);

// The corners of a face, in the face's order (world mm).
std::array<Eigen::Vector3d, 3> faceCorners(const TriMesh& mesh, TriMesh::FaceHandle f);
// Twice a triangle's area over its longest edge squared: about its smallest height as a share of
// its longest edge (at most sqrt(3)/2); 0 for a triangle with no extent. Slivers score near 0.
double triangleAspect(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c);
// True when a face around v is marked in `marked` (per face; an empty mask marks none).
bool touchesMarkedFace(const TriMesh& mesh, TriMesh::VertexHandle v, const std::vector<char>& marked);

// Mesh figures for the report and the tests.
double surfaceArea(const TriMesh& mesh);                 // mm^2
double enclosedVolume(const TriMesh& mesh);              // mm^3, signed (positive for outward normals); closed meshes only
int boundaryLoopCount(const TriMesh& mesh);
bool isClosed(const TriMesh& mesh);
bool isEdgeManifold(const TriMesh& mesh);                // every edge has one or two faces, vertices are single fans

}  // namespace sf
