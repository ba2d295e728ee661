// Private to conditioning (conditioning*.cpp; nothing else includes it): the steps
// conditionSketch runs, split over five files by concern, and the helpers they share. Canvas
// millimetres; each step's comment, where it is defined, says what it does.
#pragma once

#include "sketch/conditioning.h"

#include <Eigen/Core>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sf::conditioning {

// A distance for a message: "0.25 mm".
std::string mm(double x);

// The farthest an original point lies from the new polyline.
double moved(const std::vector<Eigen::Vector2d>& before, const std::vector<Eigen::Vector2d>& after, bool closed);

// The stroke's entry in the log (by id), made with its drawn point count at its first change.
StrokeConditioning& entry(std::map<std::string, StrokeConditioning>& log, const Stroke& s);

// Whether the stroke is a trace conditioning smoothed: a designed outline (a polygon, a sampled
// circle) is where it was meant to be, and is not snapped or levelled.
bool smoothedTrace(const std::map<std::string, StrokeConditioning>& log, const Stroke& s);

// How near a traced silhouette point must lie to a coordinate to be put on it: half a pixel at
// the app's usual zoom.
inline constexpr double kHalfPixel_mm = 0.25;

// The shortest a level run of a traced outline along its extent is: the smoothing resolves a
// trace over two kTracedSpacing_mm either side of each point, so an apex it rounds off (one
// turning less than a corner) comes out with a top up to about 4 mm across that is nearly level.
// Twice that: a straight run drawn at the extent is longer.
inline constexpr double kMinLevelRun_mm = 4 * kTracedSpacing_mm;

// How far a stroke's end may run on past the outline, or its band, and be trimmed to it: a top
// opening traced on past the corners, a seam drawn over the edge.
inline constexpr double kMaxOvershoot_mm = 10.0;

// The span of canvas coordinate c over some points: {lowest, highest}.
std::pair<double, double> span(const std::vector<Eigen::Vector2d>& points, int c);

// The steps, in conditionSketch's order (symmetrizeOutlines, sketch/symmetry.h, runs after the
// first, mirrorForSymmetry after the last), each with the file that defines it.
void cutHandLoops(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                           // conditioning_loops.cpp
void smoothTraces(Sketch& sketch, std::map<std::string, StrokeConditioning>& log, Diagnostics& diag);         // conditioning_strokes.cpp
void snapExtents(Sketch& sketch, std::map<std::string, StrokeConditioning>& log, Diagnostics& diag);          // conditioning_extents.cpp
void snapVertexCoordinates(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                   // conditioning_extents.cpp
void levelExtentRuns(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                         // conditioning_levels.cpp
void levelPairs(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                              // conditioning_levels.cpp
void closeSlivers(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                            // conditioning_levels.cpp
void bordersOntoOutlines(Sketch& sketch, std::map<std::string, StrokeConditioning>& log, Diagnostics& diag);  // conditioning_strokes.cpp
void seamsOntoOutlines(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                       // conditioning_strokes.cpp
void trimOvershoots(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                          // conditioning_ends.cpp
void apexesToSeamEnds(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                        // conditioning_ends.cpp
void snapStrokeEnds(Sketch& sketch, std::map<std::string, StrokeConditioning>& log);                          // conditioning_ends.cpp

}  // namespace sf::conditioning
