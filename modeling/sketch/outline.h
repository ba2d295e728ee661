// Silhouette strokes as polygons in their view's canvas (mm): cleaning, area, simplicity and
// point location. Exact predicates (CGAL Epick) so validation never depends on rounding.
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <vector>

namespace sf {

// A closed stroke with consecutive duplicate points removed (including a last point repeating
// the first). Segment k of the outline is segment `source_segment[k]` of the stroke.
struct Outline {
  std::vector<Eigen::Vector2d> points;
  std::vector<int> source_segment;

  static Outline fromStroke(const Stroke& stroke);
  int size() const { return static_cast<int>(points.size()); }
  const Eigen::Vector2d& point(int k) const { return points[static_cast<size_t>(k)]; }
  const Eigen::Vector2d& next(int k) const { return points[static_cast<size_t>((k + 1) % size())]; }
};

// Signed area in mm^2, positive for counter-clockwise outlines.
double signedArea(const std::vector<Eigen::Vector2d>& polygon);
// True when all points lie on one line (exact predicate).
bool allCollinear(const std::vector<Eigen::Vector2d>& points);
// True when no two non-adjacent edges meet and adjacent edges meet only at their shared point.
bool isSimplePolygon(const std::vector<Eigen::Vector2d>& polygon);
// A point where a polygon that is not simple meets itself: two non-adjacent edges meet there, or
// two adjacent ones run back along each other from it. nullopt for a simple polygon.
std::optional<Eigen::Vector2d> whereNotSimple(const std::vector<Eigen::Vector2d>& polygon);
// Where a point lies relative to a simple polygon.
enum class Side { Inside, Boundary, Outside };
Side locate(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& q);
// True when the polyline (open, or closed when `closed`; at least one point) meets the closed
// region of the polygon.
bool polylineMeetsRegion(const std::vector<Eigen::Vector2d>& polyline, bool closed,
                         const std::vector<Eigen::Vector2d>& polygon);
// The point of a stroke closest to q (canvas mm): its arclength from the stroke's start and its
// distance to q.
struct StrokePosition {
  double arclength_mm;
  double distance_mm;
};
StrokePosition locateOnStroke(const Stroke& stroke, const Eigen::Vector2d& q);

// The part of an open polyline from where it first meets the closed region of a simple polygon
// to where it last leaves it, with a point at every crossing: a border drawn on past the outline
// (across a rounded corner) ends where it leaves the silhouette. nullopt when the polyline never
// meets the region.
std::optional<std::vector<Eigen::Vector2d>> clipToRegion(const std::vector<Eigen::Vector2d>& polyline,
                                                         const std::vector<Eigen::Vector2d>& polygon);

// The closest point of a polyline to q (canvas mm), the segment holding it (segment i runs from
// point i to point i + 1, the last one back to point 0 when closed) and its distance to q.
struct PolylinePoint {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  int segment = 0;
  double distance = std::numeric_limits<double>::infinity();  // also for an empty polyline
};
PolylinePoint nearestOnPolyline(const std::vector<Eigen::Vector2d>& polyline, bool closed, const Eigen::Vector2d& q);

// The closest point of a polyline to q (canvas mm).
Eigen::Vector2d closestPointOnPolyline(const std::vector<Eigen::Vector2d>& polyline, bool closed, const Eigen::Vector2d& q);

// Distance in mm from q to the closest point of a polyline.
double distanceToPolyline(const std::vector<Eigen::Vector2d>& polyline, bool closed, const Eigen::Vector2d& q);

// Arclength (mm) along a polyline, open or closed (then with the segment back to point 0). It
// refers to the points, which must outlive it.
class PolylineArclength {
 public:
  PolylineArclength(const std::vector<Eigen::Vector2d>& points, bool closed);
  double at(size_t i) const { return at_[i]; }  // to point i
  double total() const { return total_; }
  // The point at arclength s: wrapped round a closed polyline, clamped to an open one's ends.
  Eigen::Vector2d pointAt(double s) const;

 private:
  const std::vector<Eigen::Vector2d>& points_;
  bool closed_;
  std::vector<double> at_;
  double total_ = 0;
};

// The outlines of a view's silhouette strokes, in stroke order.
std::vector<Outline> silhouetteOutlines(const Sketch& sketch, View view);
// Whether a closed polyline (canvas mm, no repeated points) has a corner at point i: it turns
// there by more than kCornerTurn, as the pen keeps a corner (sketch/freehand.h).
bool cornerAt(const std::vector<Eigen::Vector2d>& closed, size_t i);
// Inside the region a view's outlines bound: an odd number of them contains q, an outline
// counting q on it as inside (so a point on a solid's outline is in, on a hole's it is out).
bool insideOutlines(const std::vector<Outline>& outlines, const Eigen::Vector2d& q);
// The point of a set of outlines closest to q: which outline, and there as nearestOnPolyline
// (outline -1 and an infinite distance for no outlines).
struct OutlinePoint {
  int outline = -1;
  PolylinePoint at;
};
OutlinePoint nearestOnOutlines(const std::vector<Outline>& outlines, const Eigen::Vector2d& q);

}  // namespace sf
