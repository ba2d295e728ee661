// Loops a hand makes that the designer did not mean: a closed outline whose end runs on over its
// start, and the pen crossing its own line for a moment. Canvas millimetres.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace sf {

// A closed stroke whose end runs on over its start (the pen lifted a few millimetres past where
// the loop began) closes where it began: an end that crosses the stroke's first `reach_mm` is cut
// at the crossing, with the start before it; trailing points that run on along the start, the
// same way (within `tolerance_mm` of it, past its first point), are dropped. Returns how many
// points were dropped (0: unchanged). A loop closed with a gap needs nothing: the closing
// segment joins it.
int joinLoopEnds(std::vector<Eigen::Vector2d>& points, double tolerance_mm, double reach_mm);

// Each loop of a stroke no wider than `max_width_mm` (the diagonal of its bounding box), where
// two of its segments cross, is cut out at the crossing: the pen crossed its own line for a
// moment. For a closed stroke the closing segment counts. Returns how many loops were cut.
int cutSmallLoops(std::vector<Eigen::Vector2d>& points, bool closed, double max_width_mm);

}  // namespace sf
