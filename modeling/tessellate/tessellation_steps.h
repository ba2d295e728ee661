// The steps of tessellateHull (tessellation.h), for its own files only: the points the sheets
// share, the chains of them along sheet boundaries and feature curves, one sheet meshed on its
// chains, and the sheets' triangles assembled into the mesh with its tags and constraints.
//
// Every point the sheets share has one global id (a SharedPoints index): the hull's vertices
// first, then points on hull edges and on features. Two sheets along one hull edge use that
// edge's one chain, so their meshes conform. World mm throughout; charts are the sheets'
// unrolled stroke charts (sketch/view_frame.h's StrokeChart).
#pragma once

#include "diagnostics/diagnostic.h"
#include "mesh/model_mesh.h"
#include "sketch/sketch.h"
#include "tessellate/crease_seams.h"
#include "tessellate/feature_curves.h"
#include "tessellate/hull_sheets.h"
#include "tessellate/tessellation.h"

#include <Eigen/Core>

#include <array>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace sf::tessellate {

// A point this close (world mm) to a line of the hull is on it: a micron, the pipeline's own
// tolerance for a point on a line.
inline constexpr double kOnLine_mm = 1e-6;
// constraint_chains.cpp: whether p lies on the segment a-b within kOnLine_mm.
bool onSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

// What the steps read: the sketch, the hull with its sheets, the feature curves laid on it, the
// creases cut by seams along an outline (their hull edges are sheet boundaries or inside lines,
// so each has a chain).
struct HullInput {
  const Sketch& sketch;
  const ModelMesh& hull;
  const HullSheets& sheets;
  const std::vector<FeatureCurve>& features;
  const std::vector<CreaseSeam>& creases;
  double h;  // the target edge length (mm)
};

// The global points, and which feature curves run through each.
struct SharedPoints {
  struct Features {
    std::vector<int> curves;  // indices into the feature curves
    Eigen::Vector3d target = Eigen::Vector3d::Zero();
  };
  std::vector<Eigen::Vector3d> position;
  std::map<int, std::vector<std::pair<double, int>>> on_edge;  // hull edge -> (t along halfedge 0, id)
  std::map<int, Features> features;                            // id -> the curves through it

  int add(const Eigen::Vector3d& p);
  // The point at t along hull edge `edge` (at p), the one already there when there is one.
  int edgePoint(int edge, double t, const Eigen::Vector3d& p);
  void noteFeature(int id, int curve, const Eigen::Vector3d& target);
  // Where the features through `id` hold it; its position when none does.
  Eigen::Vector3d targetOf(int id) const;
};

// The constrained lines the sheets are meshed on, as chains of global points.
struct Chains {
  struct Feature {
    std::vector<int> ids;
    std::vector<int> face;    // per piece: the hull face it lies on
    // Per piece: it runs along hull edges that have chains (sheet boundaries, inside lines): a
    // seam drawn in the symmetry plane, where the halves meet, or along a crease the sheets
    // share. Such a piece goes to no sheet's mesher; the points it is split at are points of
    // those edges, in their chains, and it tags the chain edges it covers, its whole length.
    std::vector<char> along;
  };
  std::map<int, std::vector<std::pair<double, int>>> boundary;  // hull edge -> (t, id) from its halfedge 0's start
  std::vector<Feature> feature;                                  // per feature curve
  // Points the mesher put on them in the last round, to go into the chains (insertSplits).
  std::map<int, std::vector<double>> boundary_splits;  // hull edge -> t
  std::map<std::pair<int, int>, std::vector<std::pair<double, int>>> feature_splits;  // (curve, piece) -> (fraction, id or -1: new)
};

// A sheet's triangles from its last meshing, in global ids.
struct SheetTriangles {
  std::vector<std::array<int, 3>> triangles;      // oriented like the hull
  std::vector<int> segment;                       // per triangle: the stroke segment under its centroid
  std::vector<std::array<int, 3>> feature_edges;  // (a, b, feature curve)
};

// constraint_chains.cpp: the features' points registered (hull vertices and edge points shared), their
// segments split to the target length and at their crossings, and every sheet-boundary and inside
// hull edge split into a chain of points at most h apart, the feature points on it included.
Chains layChains(const HullInput& in, SharedPoints& points);
// constraint_chains.cpp: the points of the last round's splits put into their chains.
void insertSplits(Chains& chains, SharedPoints& points);
// sheet_on_chains.cpp: sheet s meshed on its chains. With `split`, the points the mesher puts on
// chains go into chains.*_splits and `out` is left empty when there were any (the sheet is meshed
// again next round). False, with a Code::TessellationFailed error naming the silhouette, when the
// sheet cannot be meshed; a crowded sheet and a dropped feature piece are warnings (the latter
// once per stroke: `warned` holds the strokes warned about).
bool meshSheetOnChains(const HullInput& in, int s, bool split, SharedPoints& points, Chains& chains, SheetTriangles& out,
                       std::set<std::string>& warned, Diagnostics& diag);

// assemble_tessellation.cpp: the sheets' triangles joined into `t` (mesh with provenance, feature and border
// tags, panels, hull positions, constraints, the mirror map, angle statistics). False, with a
// Code::TessellationFailed error, when they do not join into one manifold surface.
bool assembleTessellation(const HullInput& in, const SharedPoints& points, const Chains& chains,
                          const std::vector<SheetTriangles>& sheets, Tessellation& t, Diagnostics& diag);

}  // namespace sf::tessellate
