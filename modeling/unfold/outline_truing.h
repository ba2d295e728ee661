// Pipeline stage 4d: truing a pattern's outline to its 3D lengths.
//
// ABF++ preserves angles, not lengths: on a panel that is not quite developable the pattern's
// outline comes out shorter or longer than the 3D edge it is sewn to (the boot's front seam was
// 7 % short on one side, 2 % on the other), and two pieces whose seam lengths differ cannot be
// sewn. A pattern maker trues such seams to length and lets the ease go into the piece. Here:
// a local/global as-rigid-as-possible refinement (Liu et al. 2008, "A local/global approach to
// mesh parameterization") started from the ABF++ pattern, in which every sewn outline edge is
// also held, by a stiff penalty, to its 3D length along its current direction. Edges that are
// only cut are left to the piece: truing them too put 11-14 degrees of mean angle error into
// the box's and the purse's corner panels.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace sf {

struct OutlineTruing {
  int edges = 0;                   // the outline edges trued (those sewn to another edge)
  int iterations = 0;              // steps taken
  double length_error_before = 0;  // max over those edges of |2D length / 3D length - 1|
  double length_error_after = 0;
  bool kept = false;  // the refinement stands: its last iterate that turned no more triangles over
                      // than the pattern had and did not make the outline cross itself (with steps
                      // shortened where no full step gave one); false with edges > 0: no step did,
                      // or the system could not be factored, and uv is unchanged
};

// V: the panel's 3D positions (mm); F: its triangles (a disk); loops: its boundary loops (vertex
// ids in order, to check the outline); sewn: the outline edges to true
// (pairs of vertex ids; the rest of the outline is free); uv: its pattern (mm, counter-clockwise
// like F), refined in place. Vertex 0 stays where it is; the rest may move and turn. Without
// sewn edges the pattern is left as it is. Cannot fail: see OutlineTruing::kept.
OutlineTruing trueOutline(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const std::vector<std::vector<int>>& loops,
                          const std::vector<std::array<int, 2>>& sewn,
                          Eigen::MatrixX2d& uv);

}  // namespace sf
