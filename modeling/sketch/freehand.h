// Turning a freehand pen trace into a stroke: light smoothing (the hand's jitter) and even
// resampling along its length, with the corners the designer drew kept sharp. Canvas millimetres.
#pragma once

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace sf {

// Turning angle above which a trace has a corner (radians): a drawn corner turns by 90° or so;
// a smooth curve drawn at this scale turns by a few degrees over the window.
inline constexpr double kCornerTurn = 40.0 * M_PI / 180.0;

// Turn at vertex b between the segments a-b and b-c (radians, 0 to pi).
double turnAt(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

// Corners are the trace's sharpest points where it turns by more than 40° between the chords
// to the points two spacings before and after. The runs between corners (and ends) each get
// three passes of neighbour averaging (their ends kept), points every `spacing_mm` along them
// (their last point kept), then only those needed to stay within 2 % of the spacing
// (Douglas-Peucker). A closed trace without corners is averaged all round. Non-finite and
// repeated points are dropped first; with fewer than three distinct points left, or a spacing
// not above 0, those points come back as they are. Cannot fail.
std::vector<Eigen::Vector2d> smoothFreehand(const std::vector<Eigen::Vector2d>& trace, bool closed, double spacing_mm);

// A traced stroke made fair: smoothing leaves a tablet's jitter at about a third of its size
// (0.1-0.2 mm over a few mm), enough for two views' outlines that should meet in one 3D curve to
// cross each other all along it. `smooth` (smoothFreehand of `trace`) is simplified to within
// three times the trace's noise (the RMS distance of its points from `smooth`; at most
// `max_tolerance_mm`), so a straight run becomes straight, and a smooth curve through what is left
// (cubic Hermite spans, tangents along the neighbours' chords) is sampled about every
// `spacing_mm`, corners (turns over 40°) kept sharp, and only the samples needed to stay within
// a quarter of that noise (at least 2 % of the spacing) are kept.
// Canvas millimetres; the ends of an open stroke stay. Where it cannot fair (an empty trace,
// fewer than three smoothed points, a spacing not above 0), `smooth` comes back as it is.
inline constexpr double kMaxFairing_mm = 0.6;
std::vector<Eigen::Vector2d> fairTrace(const std::vector<Eigen::Vector2d>& trace, const std::vector<Eigen::Vector2d>& smooth, bool closed,
                                       double spacing_mm, double max_tolerance_mm = kMaxFairing_mm);

// Douglas-Peucker: the fewest of an open polyline's points (its ends kept) that stay within
// `tolerance_mm` of the line through each run they replace.
std::vector<Eigen::Vector2d> simplifyPolyline(const std::vector<Eigen::Vector2d>& points, double tolerance_mm);

}  // namespace sf
