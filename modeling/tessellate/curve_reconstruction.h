// Minimal-length reconstruction of a feature drawn in two views (paper §3.3 and Fig. 5).
//
// Let (V_i) be the vertices of the stroke in view A and (E_j) the edges of its partner in view B
// (canvas mm). Each V_i is mapped to an edge j(i), non-decreasing in i, whose interval on the
// views' shared axis contains V_i's shared coordinate; V_i then takes its missing (view-B)
// coordinate from E_j. The 3D polyline merges the mapped V_i with the view-B vertices lying
// between consecutive ones (their missing view-A coordinate interpolated from those V_i). The
// mapping minimizing the total 3D length is found by dynamic programming over (i, j).
// The result projects exactly onto both strokes where they overlap on the shared axis (vertices
// of A beyond B's extent there are dropped). The two views must differ.
#pragma once

#include "sketch/sketch.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace sf {

struct PairedCurveInput {
  View view_a, view_b;
  std::vector<Eigen::Vector2d> a, b;  // canvas polylines (mm), in drawing order
};

struct ReconstructedCurve {
  std::vector<Eigen::Vector3d> points;  // world mm
  double length_mm = 0;
  int dropped_vertices = 0;             // vertices of A outside B's extent on the shared axis
};

// The 3D polyline for one mapping j(i) (edge index into b per vertex of a), or nullopt if the
// mapping is not monotone or a vertex lies outside its edge's shared-axis interval. b must
// already run in the direction of a.
std::optional<ReconstructedCurve> curveForMapping(const PairedCurveInput& in, const std::vector<int>& mapping);

// The edges of b whose shared-axis interval holds vertex i of a (tolerance relative to extent).
std::vector<int> feasibleEdges(const PairedCurveInput& in, int i);

// The minimal-length mapping by dynamic programming (A and B as given; b already oriented).
// nullopt when fewer than two vertices of a lie within b's extent or no monotone mapping exists.
std::optional<ReconstructedCurve> minimalLengthCurve(const PairedCurveInput& in);

// The naive mapping: each vertex to the first feasible edge not before the previous one.
std::optional<ReconstructedCurve> greedyCurve(const PairedCurveInput& in);

// What the pipeline calls: orients b like a, tries both strokes as A, keeps the shorter curve,
// reported in a's drawing direction. Both strokes need points; nullopt when neither way maps
// (the strokes do not overlap on their shared axis). Cannot throw.
std::optional<ReconstructedCurve> reconstructPairedCurve(const PairedCurveInput& in);

}  // namespace sf
