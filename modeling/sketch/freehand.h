// Turning a freehand pen trace into a stroke: light smoothing (the hand's jitter) and even
// resampling along its length. Canvas millimetres.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace sf {

// Three passes of neighbour averaging (ends kept on open traces), points every `spacing_mm`
// along the trace (the last point kept), then only those needed to stay within 2 % of the
// spacing (Douglas-Peucker). Fewer than three distinct points: the distinct points as they are.
std::vector<Eigen::Vector2d> smoothFreehand(const std::vector<Eigen::Vector2d>& trace, bool closed, double spacing_mm);

}  // namespace sf
