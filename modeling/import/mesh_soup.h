// A 3D model as a file gives it, before any repair: positions and polygons. World millimetres
// (x right, y away from the front viewer, z up, as the model files sketchfold writes).
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sf {

struct MeshSoup {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::vector<int>> faces;   // polygons, 0-based indices into `vertices`
  std::vector<int> face_panel;           // per face: index into panel_names
  std::vector<std::string> panel_names;  // OBJ groups or PLY `panel` values; one entry when the file has none
  bool indexed = true;                   // false for STL, whose triangles each carry their own corners
};

}  // namespace sf
