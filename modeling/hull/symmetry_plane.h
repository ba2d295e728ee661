// The hull of a symmetric design (`symmetry: x`) split along its plane x = 0: every edge
// crossing the plane is split where it crosses, so every face lies on one side (or touches the
// plane), and the plane's section of the hull is a chain of edges. The tessellation meshes each
// side as its own sheets and mirrors the x >= 0 half (mirror_halves.h). World mm.
#pragma once

#include "mesh/model_mesh.h"

namespace sf::hull {

// A vertex this close to the plane (mm) is on it (its x set to 0): the exact hull's points on the
// plane are rounded to doubles.
inline constexpr double kOnSymmetryPlane_mm = 1e-9;

// Which side of x = 0 a point lies on: -1, 0 (within kOnSymmetryPlane_mm), +1.
int sideOfSymmetryPlane(const Eigen::Vector3d& p);

// The side a face of a split hull lies on: +1 or -1, 0 for a face in the plane.
int sideOfSymmetryPlane(const TriMesh& mesh, TriMesh::FaceHandle f);

// Splits the hull along x = 0; returns the number of edges split. Vertices within
// kOnSymmetryPlane_mm of the plane are put on it first. Faces keep their provenance and panel;
// normals are updated. Cannot fail.
int splitAtSymmetryPlane(ModelMesh& hull);

}  // namespace sf::hull
