// How the draft model and the optimization may move a vertex: the tessellation sets one per
// vertex from the features and rims through it; smoothing, fold initialization, the loop, the
// polish and the refinement all hold vertices by it. World mm; canvas frames as in view_frame.h.
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Core>

namespace sf {

struct VertexConstraint {
  enum class Kind { Free, SlideAlongDepth, Fixed };
  Kind kind = Kind::Free;
  View view = View::Front;  // SlideAlongDepth: the view whose canvas coordinates are fixed
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // Fixed: the position; SlideAlongDepth: canvas coordinates taken from it
};

}  // namespace sf
