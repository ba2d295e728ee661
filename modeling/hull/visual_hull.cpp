#include "hull/visual_hull.h"

#include "hull/border_trim.h"
#include "hull/exact_mesh.h"
#include "hull/exact_to_model.h"
#include "hull/hull_provenance.h"
#include "hull/pass_through_vertices.h"
#include "sketch/validate_sketch.h"

#include <CGAL/Polygon_mesh_processing/corefinement.h>

#include <Eigen/Geometry>

#include <optional>
#include <stdexcept>

namespace sf {
namespace {

namespace PMP = CGAL::Polygon_mesh_processing;
using hull::ExactMesh;

// How far off its line a vertex removed as a pass-through may lie: well above the rounding of
// exact coordinates to double, well below the 1e-6 mm the constraints are held to.
constexpr double kPassThroughTolerance_mm = 1e-8;
// Hull vertices closer than this share of the hull's size (its bounding box diagonal) are one:
// where three views' creases cross almost at one point (a bucket bag's rounded bottom corner
// under its elliptic top: two vertices 1.5e-4 mm apart on a 400 mm bag, merged within 2e-3 mm),
// the sliver between them cannot be meshed. The loop puts the model back on the outlines.
constexpr double kMergeShare = 5e-6;

double diagonal(const TriMesh& m) {
  Eigen::AlignedBox3d box;
  for (auto v : m.vertices()) box.extend(toEigen(m.point(v)));
  return box.isEmpty() ? 0 : box.diagonal().norm();
}

// Extent of the model along each world axis, from the silhouettes of the views showing it,
// widened so that prism caps lie strictly outside the other views' prisms.
std::array<std::array<double, 2>, 3> depthRanges(const Sketch& sketch) {
  std::array<std::array<double, 2>, 3> range;
  double size = 0;
  for (int axis = 0; axis < 3; ++axis) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (View v : kAllViews) {
      double a, b;
      if (silhouetteExtent(sketch, v, axis, a, b)) lo = std::min(lo, a), hi = std::max(hi, b);
    }
    range[axis] = {lo, hi};
    size = std::max(size, hi - lo);
  }
  const double margin = 0.1 * size + 1.0;
  for (auto& r : range) r = {r[0] - margin, r[1] + margin};
  return range;
}

// One view's silhouette region extruded along its depth axis: solids united, holes subtracted.
std::optional<ExactMesh> extrudeRegion(const hull::ViewRegion& region, const std::array<double, 2>& depth) {
  const ViewFrame frame = ViewFrame::of(region.view);
  std::optional<ExactMesh> solid;
  for (const auto& r : region.outlines) {
    if (r.hole) continue;
    ExactMesh prism = hull::extrudeOutline(r.polygon, frame, depth[0], depth[1]);
    if (!solid) {
      solid = std::move(prism);
    } else {
      ExactMesh out;
      if (!PMP::corefine_and_compute_union(*solid, prism, out)) return std::nullopt;
      solid = std::move(out);
    }
  }
  for (const auto& r : region.outlines) {
    if (!r.hole || !solid) continue;
    ExactMesh prism = hull::extrudeOutline(r.polygon, frame, depth[0], depth[1]);
    ExactMesh out;
    if (!PMP::corefine_and_compute_difference(*solid, prism, out)) return std::nullopt;
    solid = std::move(out);
  }
  return solid;
}

// Area and volume of the closed hull from its rounded coordinates. (Exact sums on the lazy
// kernel would force the exact evaluation of every intersection point: far too slow.)
void closedHullFigures(const ExactMesh& mesh, HullStats& stats) {
  double area = 0, volume = 0;
  for (auto f : mesh.faces()) {
    const auto p = hull::roundedCorners(mesh, f);
    area += 0.5 * (p[1] - p[0]).cross(p[2] - p[0]).norm();
    volume += p[0].dot(p[1].cross(p[2])) / 6.0;
  }
  stats.hull_area_mm2 = area;
  stats.hull_volume_mm3 = volume;
}

}  // namespace

HullResult buildVisualHull(const Sketch& sketch, const HullOptions& options, Diagnostics& diag) {
  HullResult result;
  std::array<hull::ViewRegion, 3> regions;
  for (View v : kAllViews) regions[static_cast<size_t>(v)] = hull::buildViewRegion(sketch, v);
  const auto range = depthRanges(sketch);

  std::optional<ExactMesh> hull;
  for (const auto& region : regions) {
    if (region.empty()) continue;
    auto solid = extrudeRegion(region, range[static_cast<size_t>(ViewFrame::of(region.view).depth_axis)]);
    if (!solid) {
      diag.error(Code::HullFailed, std::string("The ") + viewName(region.view) +
                                       " silhouettes could not be combined into one region (they overlap in a way "
                                       "that leaves no proper solid); redraw them so they do not touch.");
      return result;
    }
    if (!hull) {
      hull = std::move(solid);
      continue;
    }
    ExactMesh out;
    if (!PMP::corefine_and_compute_intersection(*hull, *solid, out)) {
      diag.error(Code::HullFailed, std::string("The visual hull of the views up to the ") + viewName(region.view) +
                                       " view is not a proper solid (parts touch along an edge or a point); move the "
                                       "outlines so that the views overlap with some thickness.");
      return result;
    }
    hull = std::move(out);
  }
  if (!hull || hull->number_of_faces() == 0) {
    diag.error(Code::HullEmpty, "The silhouettes of the views do not overlap: their visual hull is empty.");
    return result;
  }
  result.stats.hull_faces = static_cast<int>(hull->number_of_faces());
  result.stats.hull_vertices = static_cast<int>(hull->number_of_vertices());

  hull::BorderCuts cuts;
  if (options.trim_borders) cuts = hull::cutAlongBorders(*hull, sketch, regions, range, diag);
  const auto sources = hull::tagHullSources(*hull, regions);
  std::vector<char> keep(hull->number_of_faces() + hull->number_of_removed_faces(), 1);
  for (auto f : hull->faces()) {
    if (options.trim_borders && hull::isTrimmed(*hull, f, sources[f.idx()], cuts)) {
      keep[f.idx()] = 0;
      ++result.stats.removed_faces;
    }
  }
  if (result.stats.removed_faces == static_cast<int>(hull->number_of_faces())) {
    diag.error(Code::TrimRemovedEverything,
               "The borders remove every face of the visual hull; a border should cut off only an opening.");
    return result;
  }
  std::vector<char> cut(hull->number_of_edges() + hull->number_of_removed_edges(), 0);
  if (options.trim_borders)
    for (auto e : hull->edges()) {
      const auto f = hull->face(hull->halfedge(e, 0)), g = hull->face(hull->halfedge(e, 1));
      if (keep[f.idx()] && keep[g.idx()] && hull::isCutAlong(*hull, e, cuts)) cut[e.idx()] = 1, ++result.stats.cut_edges;
    }
  closedHullFigures(*hull, result.stats);
  try {
    result.mesh = hull::toModelMesh(*hull, sources, keep, cut);
  } catch (const std::runtime_error& e) {  // the trimmed hull is not a manifold surface
    diag.error(Code::HullFailed, std::string("The visual hull is not a proper surface (") + e.what() +
                                     "); move the outlines so that the views overlap with some thickness.");
    return result;
  }
  result.stats.removed_vertices = hull::removePassThroughVertices(result.mesh, kPassThroughTolerance_mm,
                                                                   std::max(kPassThroughTolerance_mm, kMergeShare * diagonal(result.mesh.mesh)));
  result.ok = true;
  return result;
}

}  // namespace sf
