#include "silhouette/constraint_figures.h"

#include "sketch/outline.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

namespace sf {
namespace {

constexpr double kSampleStep_mm = 0.5;

double pointSegment(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double len2 = (b - a).squaredNorm();
  const double t = len2 > 0 ? std::clamp((q - a).dot(b - a) / len2, 0.0, 1.0) : 0.0;
  return (a + t * (b - a) - q).norm();
}

double pointTriangle(const Eigen::Vector2d& q, const std::array<Eigen::Vector2d, 3>& t) {
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double c0 = cross(t[1] - t[0], q - t[0]), c1 = cross(t[2] - t[1], q - t[1]), c2 = cross(t[0] - t[2], q - t[2]);
  if ((c0 >= 0 && c1 >= 0 && c2 >= 0) || (c0 <= 0 && c1 <= 0 && c2 <= 0)) return 0;
  return std::min({pointSegment(q, t[0], t[1]), pointSegment(q, t[1], t[2]), pointSegment(q, t[2], t[0])});
}

// The model's projected triangles in a view, bucketed on a grid for distance queries.
class Projection {
 public:
  Projection(const TriMesh& m, View view) {
    const ViewFrame f = ViewFrame::of(view);
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    double edge = 0;
    for (auto face : m.faces()) {
      std::array<Eigen::Vector2d, 3> t;
      int k = 0;
      for (auto v : m.fv_range(face)) t[static_cast<size_t>(k++)] = f.toCanvas(toEigen(m.point(v)));
      for (const auto& p : t) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
      edge += (t[1] - t[0]).norm();
      tris_.push_back(t);
    }
    const Eigen::Vector2d extent = hi - lo;
    if (tris_.empty() || !extent.allFinite()) {
      tris_.clear();  // no distance to measure against
      return;
    }
    origin_ = lo;
    // Cells of about two edges, at most about a million of them (also when the model is seen
    // edge-on, one extent near zero).
    cell_ = std::max({1e-3, 2 * edge / static_cast<double>(tris_.size()), std::sqrt(extent.x() * extent.y() / 1e6),
                      (extent.x() + extent.y()) / 1e6});
    columns_ = cellOf(extent.x()) + 1, rows_ = cellOf(extent.y()) + 1;
    std::vector<std::pair<long, int>> entries;  // (cell, triangle)
    for (size_t i = 0; i < tris_.size(); ++i) {
      const Eigen::Vector2d a = tris_[i][0].cwiseMin(tris_[i][1]).cwiseMin(tris_[i][2]) - origin_;
      const Eigen::Vector2d b = tris_[i][0].cwiseMax(tris_[i][1]).cwiseMax(tris_[i][2]) - origin_;
      for (long x = cellOf(a.x()); x <= cellOf(b.x()); ++x)
        for (long y = cellOf(a.y()); y <= cellOf(b.y()); ++y) entries.push_back({y * columns_ + x, static_cast<int>(i)});
    }
    std::sort(entries.begin(), entries.end());
    start_.assign(static_cast<size_t>(columns_ * rows_ + 1), 0);
    for (const auto& [cell, tri] : entries) ++start_[static_cast<size_t>(cell + 1)], in_cell_.push_back(tri);
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  }
  // Distance from q to the projection, exact when below `reach` (else some value above it).
  double distance(const Eigen::Vector2d& q, double reach) const {
    double best = 1e300;
    if (tris_.empty()) return best;
    const long x0 = std::max(0L, cellOf(q.x() - reach - origin_.x())), x1 = std::min(columns_ - 1, cellOf(q.x() + reach - origin_.x()));
    const long y0 = std::max(0L, cellOf(q.y() - reach - origin_.y())), y1 = std::min(rows_ - 1, cellOf(q.y() + reach - origin_.y()));
    for (long y = y0; y <= y1; ++y)
      for (long x = x0; x <= x1; ++x) {
        const size_t cell = static_cast<size_t>(y * columns_ + x);
        for (int k = start_[cell]; k < start_[cell + 1]; ++k) best = std::min(best, pointTriangle(q, tris_[static_cast<size_t>(in_cell_[static_cast<size_t>(k)])]));
      }
    return best;
  }

 private:
  long cellOf(double x) const { return static_cast<long>(std::floor(x / cell_)); }
  std::vector<std::array<Eigen::Vector2d, 3>> tris_;
  std::vector<int> start_, in_cell_;  // cell c (row-major) holds in_cell_[start_[c], start_[c + 1])
  long columns_ = 0, rows_ = 0;
  Eigen::Vector2d origin_;
  double cell_ = 1;
};

}  // namespace

ConstraintFigures measureConstraints(const Sketch& sketch, const ModelMesh& model, const std::vector<StrokeSelection>& selection) {
  const TriMesh& m = model.mesh;
  ConstraintFigures fig;
  for (const StrokeSelection& s : selection) {
    const Stroke& stroke = strokeAt(sketch, s.stroke);
    const ViewFrame f = ViewFrame::of(s.stroke.view);
    for (const SilhouetteEdge& e : s.edges)
      for (int v : {e.a, e.b}) {
        const Eigen::Vector2d q = f.toCanvas(toEigen(m.point(TriMesh::VertexHandle(v))));
        const double d = distanceToPolyline(stroke.points, true, q);
        if (d > fig.silhouette_max_dev_mm)
          fig.silhouette_max_dev_mm = d, fig.worst_matched_stroke = stroke.id, fig.worst_matched_spot = {s.stroke.view, q};
      }
  }
  fig.silhouette_coverage = 1;
  for (View v : kAllViews) {
    const ViewFrame f = ViewFrame::of(v);
    std::vector<Outline> outlines;
    std::vector<std::string> ids;
    for (const Stroke& s : sketch.view(v).strokes)
      if (s.type == StrokeType::Silhouette) outlines.push_back(Outline::fromStroke(s)), ids.push_back(s.id);
    if (outlines.empty()) continue;
    const Projection projection(m, v);
    for (size_t oi = 0; oi < outlines.size(); ++oi) {
      const Outline& o = outlines[oi];
      std::vector<Eigen::Vector2d> samples;
      std::vector<char> missed;
      for (int k = 0; k < o.size(); ++k) {
        const Eigen::Vector2d a = o.point(k), b = o.next(k);
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSampleStep_mm)));
        for (int i = 0; i < n; ++i) {
          samples.push_back(a + (b - a) * (static_cast<double>(i) / n));
          missed.push_back(projection.distance(samples.back(), kCoverageTolerance_mm) > kCoverageTolerance_mm);
        }
      }
      const size_t count = samples.size();
      const size_t misses = static_cast<size_t>(std::count(missed.begin(), missed.end(), 1));
      const double share = count ? 1.0 - static_cast<double>(misses) / static_cast<double>(count) : 1.0;
      if (fig.least_covered_stroke.empty() || share < fig.silhouette_coverage) {
        fig.silhouette_coverage = share;
        fig.least_covered_stroke = ids[oi];
        // The middle of the longest run of missed samples, round the closed outline.
        size_t best_start = 0, best_length = 0;
        for (size_t start = 0; start < count && misses < count; ++start) {
          if (!missed[start] || missed[(start + count - 1) % count]) continue;  // runs start after a covered sample
          size_t length = 0;
          while (missed[(start + length) % count]) ++length;
          if (length > best_length) best_start = start, best_length = length;
        }
        if (misses == count) best_start = 0, best_length = count;
        if (best_length > 0) fig.least_covered_spot = {v, samples[(best_start + best_length / 2) % count]};
      }
    }
    for (auto vh : m.vertices()) {
      const Eigen::Vector2d q = f.toCanvas(toEigen(m.point(vh)));
      if (insideOutlines(outlines, q)) continue;
      const OutlinePoint nearest = nearestOnOutlines(outlines, q);
      if (nearest.at.distance > fig.silhouette_max_protrusion_mm) {
        fig.silhouette_max_protrusion_mm = nearest.at.distance, fig.most_protruded_stroke = ids[static_cast<size_t>(nearest.outline)];
        fig.most_protruded_spot = {v, nearest.at.point};
      }
    }
  }
  const std::array<std::vector<Outline>, 3> view_outlines{silhouetteOutlines(sketch, View::Front), silhouetteOutlines(sketch, View::Side),
                                                          silhouetteOutlines(sketch, View::Top)};
  for (auto e : m.edges()) {
    const FeatureTag& t = model.feature(e);
    if (!t.valid()) continue;
    const auto h = m.halfedge_handle(e, 0);
    for (auto v : {m.from_vertex_handle(h), m.to_vertex_handle(h)})
      for (const StrokeRef& ref : {t.stroke, t.partner}) {
        if (!ref.valid()) continue;
        const Stroke& s = strokeAt(sketch, ref);
        const Eigen::Vector2d q = ViewFrame::of(ref.view).toCanvas(toEigen(m.point(v)));
        // A seam along an outline is that run of the outline (sketch/outline_seams.h), within the
        // snapping tolerance of what was drawn: its crease lies on the outline, and its partner
        // only chose which crease.
        if (t.crease != CreaseSide::None && ref == t.partner) continue;
        const double d = t.crease != CreaseSide::None ? nearestOnOutlines(view_outlines[static_cast<size_t>(ref.view)], q).at.distance
                                                      : distanceToPolyline(s.points, s.closed, q);
        if (d > fig.feature_max_dev_mm) fig.feature_max_dev_mm = d, fig.worst_feature_stroke = s.id, fig.worst_feature_spot = {ref.view, q};
      }
  }
  return fig;
}

bool worseConstraints(const ConstraintFigures& a, const ConstraintFigures& b) {
  auto worse = [&](double x, double y) { return x > std::max(y, kExactMatch_mm); };
  return worse(a.silhouette_max_dev_mm, b.silhouette_max_dev_mm) || worse(a.feature_max_dev_mm, b.feature_max_dev_mm) ||
         a.silhouette_coverage < b.silhouette_coverage ||
         a.silhouette_max_protrusion_mm > std::max(b.silhouette_max_protrusion_mm, kProtrusionTolerance_mm);
}

void warnUnmetConstraints(const ConstraintFigures& c, Diagnostics& diag) {
  auto num = [](double x) {
    char text[32];
    std::snprintf(text, sizeof text, x < 0.01 ? "%.2g" : "%.2f", x);
    return std::string(text);
  };
  auto near = [](const SketchSpot& s) {
    char text[96];
    std::snprintf(text, sizeof text, "near (%.0f, %.0f) mm in the %s view", s.at.x(), s.at.y(), viewName(s.view));
    return std::string(text);
  };
  const std::string agree = "make the other views' outlines agree with it there (their extents and the heights of their corners)";
  if (c.silhouette_max_dev_mm > kExactMatch_mm)
    diag.warning(Code::ConstraintNotMet, "The model's silhouette edges lie up to " + num(c.silhouette_max_dev_mm) + " mm off silhouette '" +
                     c.worst_matched_stroke + "' " + near(c.worst_matched_spot) + " (they should lie on it): " + agree +
                     ", or draw '" + c.worst_matched_stroke + "' smoother there.",
                 c.worst_matched_stroke);
  if (c.silhouette_coverage < 1)
    diag.warning(Code::ConstraintNotMet, "The model matches silhouette '" + c.least_covered_stroke + "' along only " +
                     num(100 * c.silhouette_coverage) + " % of its length (within " + num(kCoverageTolerance_mm) +
                     " mm): it stays inside the outline " + near(c.least_covered_spot) + ". Where the other views leave it no room, " +
                     agree + "; else draw '" + c.least_covered_stroke + "' smoother there.",
                 c.least_covered_stroke);
  if (c.silhouette_max_protrusion_mm > kProtrusionTolerance_mm)
    diag.warning(Code::ConstraintNotMet, "The model reaches " + num(c.silhouette_max_protrusion_mm) + " mm outside silhouette '" +
                     c.most_protruded_stroke + "' " + near(c.most_protruded_spot) + " (at most " + num(kProtrusionTolerance_mm) +
                     " mm is allowed): the model is larger than drawn there. A dent or kink in '" + c.most_protruded_stroke +
                     "' there is sharper than the surface can follow: draw it smoother there, or " + agree + ".",
                 c.most_protruded_stroke);
  if (c.feature_max_dev_mm > kExactMatch_mm)
    diag.warning(Code::ConstraintNotMet, "The model's curve for stroke '" + c.worst_feature_stroke + "' lies up to " +
                     num(c.feature_max_dev_mm) + " mm off it " + near(c.worst_feature_spot) +
                     " (it should lie on it): draw it smoother there, and where the view sees the model, not past its outline.",
                 c.worst_feature_stroke);
}

}  // namespace sf
