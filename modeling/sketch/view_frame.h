// The one place that maps view canvas coordinates to world coordinates and back (docs/format.md).
//
// World: millimetres, right-handed; x to the model's right in the front view, y away from the
// front viewer, z up. Each view is an orthographic canvas (u, v) with u x v pointing toward
// its viewer; "depth" is the remaining world coordinate (not necessarily increasing away from
// the viewer; use towardViewer() for direction).
//
//   view   u  v  depth  toward viewer
//   front  x  z  y      -y
//   side   y  z  x      +x
//   top    x  y  z      +z
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Geometry>

namespace sf {

struct ViewFrame {
  int u_axis;      // world axis index (0 = x, 1 = y, 2 = z) shown as canvas u
  int v_axis;      // world axis index shown as canvas v
  int depth_axis;  // world axis along the view's line of sight

  static ViewFrame of(View view);

  // World point (mm) from canvas (u, v) and depth, all in mm.
  Eigen::Vector3d toWorld(const Eigen::Vector2d& uv, double depth) const {
    Eigen::Vector3d p;
    p[u_axis] = uv.x();
    p[v_axis] = uv.y();
    p[depth_axis] = depth;
    return p;
  }
  // Canvas (u, v) of a world point: the orthographic projection.
  Eigen::Vector2d toCanvas(const Eigen::Vector3d& p) const { return {p[u_axis], p[v_axis]}; }
  double depthOf(const Eigen::Vector3d& p) const { return p[depth_axis]; }
  // The canvas coordinate (0 = u, 1 = v) showing world axis `axis`, or -1 for the depth axis.
  int canvasCoordinate(int axis) const { return axis == u_axis ? 0 : axis == v_axis ? 1 : -1; }
  // Unit world vector pointing from the model toward this view's viewer.
  Eigen::Vector3d towardViewer() const;
};

// The world axis two views both show (front/side: z, front/top: x, side/top: y), or -1 for a == b.
int sharedAxis(View a, View b);

}  // namespace sf
