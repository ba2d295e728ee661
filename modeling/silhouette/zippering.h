// Zippering (paper §4.1): the selection of silhouette edges (s-edges) for every silhouette stroke.
//
// For a stroke S in view v, the candidates are the edges of the tessellated hull H whose two
// ends lie on S's extrusion (its prism wall): the edges of H(S), and edges where the hull only
// touches the extrusion along a line. A marching line moves along S's arclength (the unrolled
// chart the sheets were meshed in); at each position the candidate crossing it whose counterpart
// on the current mesh M protrudes most (eq. 1: the distance between the edge's midpoints on H and
// on M, positive when M's midpoint lies outside S's outline in v) is selected, and the line
// advances to that edge's far end. The selected edges overlap and cover S wherever candidates
// span it; where none does, the line skips to the next one and the gap counts in uncovered_mm.
#pragma once

#include "mesh/model_mesh.h"
#include "sketch/sketch.h"

#include <Eigen/Core>

#include <vector>

namespace sf {

struct SilhouetteEdge {
  int a = -1, b = -1;  // vertex indices (of H and M alike)
};

struct StrokeSelection {
  StrokeRef stroke;
  std::vector<SilhouetteEdge> edges;
  double uncovered_mm = 0;  // arclength of the stroke no candidate edge spans
};

// `symmetry: x`: every s-edge's mirror image (mesh/mirror_symmetry.h) added to its stroke's
// selection (a silhouette is its own mirror image), so that the selection is symmetric. The
// marching line meets the two halves of a front or top outline in opposite directions and picks
// different edges on each. `mirror`: Tessellation::mirror (empty: nothing is added).
void addMirrorImages(std::vector<StrokeSelection>& selection, const std::vector<int>& mirror);

// The candidates depend on H alone and are found once; each selection then weighs them against
// the current mesh.
class SilhouetteCandidates {
 public:
  // H: the tessellated hull (positions on the hull, world mm) of `sketch`, the sketch as modelled.
  SilhouetteCandidates(const Sketch& sketch, const TriMesh& H);

  // The s-edges against M: current positions (world mm), one per vertex of H, same
  // connectivity. One selection per silhouette stroke, in view and stroke order; cannot fail.
  std::vector<StrokeSelection> select(const std::vector<Eigen::Vector3d>& M) const;

 private:
  struct Candidate {
    double s0, s1;  // arclength interval along the stroke, s0 <= s1
    int edge, a, b;  // the edge of H and its vertices
    Eigen::Vector3d hull_mid;
  };
  struct PerStroke {
    StrokeRef stroke;
    double length = 0;                    // the stroke's arclength (mm)
    std::vector<Eigen::Vector2d> outline;  // closed polygon, canvas mm
    std::vector<Candidate> candidates;     // by s0
  };
  std::vector<PerStroke> strokes_;
  size_t edge_count_;
};

}  // namespace sf
