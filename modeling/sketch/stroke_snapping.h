// Drawing aids for freehand strokes: what a designer means when a stroke lands within a few
// pixels of what is already drawn. Canvas millimetres; the callers turn their pixel tolerances
// into millimetres at the canvas's zoom.
#pragma once

#include "sketch/outline.h"
#include "sketch/sketch.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sf {

// A silhouette drawn in a second view spans the shared axis as the first view's silhouettes do:
// when its lowest and highest coordinates along canvas axis `axis` (0: u, 1: v) both lie within
// `tolerance_mm` of lo and hi, that coordinate is mapped linearly onto [lo, hi], so the views
// agree exactly (a hand misses by a little, and the model would then follow the narrower
// view). Returns whether it snapped; otherwise the points are unchanged.
bool snapExtent(std::vector<Eigen::Vector2d>& points, int axis, double lo, double hi, double tolerance_mm);

// What a stroke of `type` drawn in `view` must agree with in the other two views, along the axis
// it shares with each (view_frame.h's sharedAxis), in `view`'s canvas mm: for a silhouette, each
// other view's whole outline (all its silhouettes; `id` is that view's name); for a feature,
// each unpaired stroke of that type there (a candidate partner; `id` is the stroke's).
struct PartnerExtent {
  std::string id;
  int canvas_axis;               // the shared axis as a coordinate of the drawing view's canvas: 0 u, 1 v
  double lo, hi;                 // its extent along it
  std::vector<double> vertices;  // its points' coordinates along it
};
std::vector<PartnerExtent> partnerExtents(const Sketch& sketch, View view, StrokeType type);

// A stroke of `type` just drawn meets the extents partnerExtents gives: a silhouette is mapped
// onto each outline's extent (snapExtent, within `tolerance_mm`) and its points go onto that
// outline's vertex coordinates (snapToCoordinates, within `vertex_tolerance_mm`); each end of a
// feature within `tolerance_mm` of a partner's lo or hi goes exactly there, so that pairing them
// matches. Returns how many points moved.
int snapToPartners(std::vector<Eigen::Vector2d>& points, StrokeType type, const std::vector<PartnerExtent>& partners,
                   double tolerance_mm, double vertex_tolerance_mm);

// A silhouette drawn in a second view puts each of its points whose coordinate along canvas axis
// `axis` lies within `tolerance_mm` of one of `coordinates` (the other view's outline vertices on
// the axis the views share) exactly there. Two views' outline corners at almost the same height
// make the hull's faces between their creases a fraction of a millimetre wide (the freehand
// doctor bag had 13 under 0.05 mm), and the mesh there slivers; at the same height they meet in
// a point. Returns how many points moved.
int snapToCoordinates(std::vector<Eigen::Vector2d>& points, int axis, const std::vector<double>& coordinates,
                      double tolerance_mm);

// An open border drawn along a closed outline (every point of it within `tolerance_mm` of the
// outline) becomes the outline's own run, from the outline point nearest its first point to
// the one nearest its last, the way round the stroke goes: an open sole drawn along the bottom
// of a wobbly freehand outline then lies exactly on it, as the hull's trimming needs. Each end
// goes onto the nearer outline vertex of its segment when that is within the tolerance, or on to
// the outline's corner (outline.h's cornerAt) beyond it when that is within `end_reach_mm` of it
// or of where that end was `aimed` (a top opening that stops a hand's millimetre or two short of
// the corner it was aimed at ends on the corner, and the hull opens the whole top; for a stroke
// that is part of a longer one, a border clipped to its silhouette, the longer one's ends; none:
// the stroke's own). nullopt
// when the stroke leaves the outline's band somewhere, the run comes out a single point, or the
// input is too small (under two stroke points, under three outline points, tolerance <= 0).
using AimedEnds = std::pair<Eigen::Vector2d, Eigen::Vector2d>;
std::optional<std::vector<Eigen::Vector2d>> followOutline(const std::vector<Eigen::Vector2d>& stroke,
                                                          const std::vector<Eigen::Vector2d>& outline, double tolerance_mm,
                                                          double end_reach_mm, const std::optional<AimedEnds>& aimed);

// A seam drawn along a closed outline (every point within `tolerance_mm`) becomes the outline's
// run, as followOutline makes it (its ends reaching `end_reach_mm`); one drawn all the way round (its ends within `end_reach_mm` of
// each other, its length over half the outline's) becomes the whole outline, closed: the duffel's
// round end, a doctor bag's end gussets. nullopt when it does not follow the outline.
struct FollowedOutline {
  std::vector<Eigen::Vector2d> points;
  bool closed = false;
};
std::optional<FollowedOutline> followOutlineAround(const std::vector<Eigen::Vector2d>& stroke,
                                                   const std::vector<Eigen::Vector2d>& outline, double tolerance_mm,
                                                   double end_reach_mm);

// An open seam's or border's ends that stop within `tolerance_mm` of one of its view's
// silhouettes or borders (`view_strokes`; the stroke itself, when among them, does not count)
// go onto the nearest point of the nearest: a seam that stops just short of the outline or the
// border it was aimed at leaves a slit, or leaves a tube uncut, instead of cutting the panel.
// Only ends inside `region` (the view's silhouette outlines; empty: anywhere) move: one drawn
// past the outline already reaches it. `points` must be the stroke's own vector when the stroke
// is among `view_strokes` (it is recognised by address). Returns how far an end moved (the
// farther of the two; 0 when neither did).
double snapEnds(std::vector<Eigen::Vector2d>& points, const std::vector<Stroke>& view_strokes, const std::vector<Outline>& region,
                double tolerance_mm);

}  // namespace sf
