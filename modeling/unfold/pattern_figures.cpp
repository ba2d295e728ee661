#include "unfold/pattern_figures.h"

#include "unfold/abf_plus_plus.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sf {
namespace {

double cross2(const Eigen::RowVector2d& a, const Eigen::RowVector2d& b) { return a.x() * b.y() - a.y() * b.x(); }


// |pattern length / 3D length - 1| over the mesh's edges (each once): mean, 95th percentile, max.
void measureEdgeLengths(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv, PatternFigures& fig) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<size_t>(3 * F.rows()));
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges.push_back(std::minmax(F(f, k), F(f, (k + 1) % 3)));
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> error;
  error.reserve(edges.size());
  for (const auto& [a, b] : edges) {
    const double l3 = (V.row(a) - V.row(b)).norm();
    if (l3 > 0) error.push_back(std::abs((uv.row(a) - uv.row(b)).norm() / l3 - 1));
  }
  if (error.empty()) return;
  double sum = 0;
  for (double e : error) sum += e;
  fig.edge_error_mean = sum / static_cast<double>(error.size());
  fig.edge_error_max = *std::max_element(error.begin(), error.end());
  const size_t at = std::min(error.size() - 1, static_cast<size_t>(std::ceil(0.95 * static_cast<double>(error.size()))) - 1);
  std::nth_element(error.begin(), error.begin() + static_cast<std::ptrdiff_t>(at), error.end());
  fig.edge_error_p95 = error[at];
}

}  // namespace

double signedArea(const Eigen::MatrixX2d& uv, int a, int b, int c) {
  return 0.5 * cross2(uv.row(b) - uv.row(a), uv.row(c) - uv.row(a));
}

std::vector<double> interiorAngleDefects(const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& corner_angles, Eigen::Index vertex_count,
                                         const std::vector<std::vector<int>>& loops) {
  std::vector<double> angle_sum(static_cast<size_t>(vertex_count), 0.0);
  for (Eigen::Index f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) angle_sum[static_cast<size_t>(F(f, k))] += corner_angles(f, k);
  for (const auto& loop : loops)
    for (int v : loop) angle_sum[static_cast<size_t>(v)] = 2 * M_PI;
  std::vector<double> defect(angle_sum.size());
  for (size_t v = 0; v < defect.size(); ++v) defect[v] = std::abs(2 * M_PI - angle_sum[v]);
  return defect;
}

int flippedTriangles(const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv) {
  int n = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) n += signedArea(uv, F(t, 0), F(t, 1), F(t, 2)) <= 0 ? 1 : 0;
  return n;
}

bool outlinesCross(const Eigen::MatrixX2d& uv, const std::vector<std::vector<int>>& loops) {
  std::vector<std::pair<int, int>> edges;
  for (const auto& loop : loops)
    for (size_t i = 0; i < loop.size(); ++i) edges.push_back({loop[i], loop[(i + 1) % loop.size()]});
  auto orient = [&](int a, int b, int c) { return cross2(uv.row(b) - uv.row(a), uv.row(c) - uv.row(a)); };
  for (size_t i = 0; i < edges.size(); ++i)
    for (size_t j = i + 1; j < edges.size(); ++j) {
      const auto [a, b] = edges[i];
      const auto [c, d] = edges[j];
      if (a == c || a == d || b == c || b == d) continue;
      const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a), o4 = orient(c, d, b);
      if (((o1 > 0) != (o2 > 0)) && ((o3 > 0) != (o4 > 0)) && o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return true;
    }
  return false;
}

PatternFigures measurePattern(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv,
                              const std::vector<std::vector<int>>& loops) {
  PatternFigures fig;
  std::vector<double> a3(static_cast<size_t>(F.rows())), a2(a3.size());
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::RowVector3d e1 = V.row(F(f, 1)) - V.row(F(f, 0)), e2 = V.row(F(f, 2)) - V.row(F(f, 0));
    a3[static_cast<size_t>(f)] = 0.5 * e1.cross(e2).norm();
    a2[static_cast<size_t>(f)] = signedArea(uv, F(f, 0), F(f, 1), F(f, 2));
    fig.area_3d_mm2 += a3[static_cast<size_t>(f)];
    fig.area_2d_mm2 += a2[static_cast<size_t>(f)];
  }
  fig.area_error = fig.area_3d_mm2 > 0 ? fig.area_2d_mm2 / fig.area_3d_mm2 - 1 : 0.0;
  measureEdgeLengths(V, F, uv, fig);
  fig.flipped_triangles = flippedTriangles(F, uv);
  // Stretch of the map pattern -> 3D, the pattern scaled to the 3D area first.
  const double scale = fig.area_2d_mm2 > 0 ? std::sqrt(fig.area_3d_mm2 / fig.area_2d_mm2) : 1.0;
  fig.linf_stretch = 0;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::RowVector2d p1 = scale * uv.row(F(f, 0)), p2 = scale * uv.row(F(f, 1)), p3 = scale * uv.row(F(f, 2));
    const double area = 0.5 * cross2(p2 - p1, p3 - p1);
    if (area <= 0) continue;  // counted as flipped; stretch is not defined for it
    const Eigen::RowVector3d q1 = V.row(F(f, 0)), q2 = V.row(F(f, 1)), q3 = V.row(F(f, 2));
    const Eigen::RowVector3d ss = (q1 * (p2.y() - p3.y()) + q2 * (p3.y() - p1.y()) + q3 * (p1.y() - p2.y())) / (2 * area);
    const Eigen::RowVector3d st = (q1 * (p3.x() - p2.x()) + q2 * (p1.x() - p3.x()) + q3 * (p2.x() - p1.x())) / (2 * area);
    const double a = ss.dot(ss), b = ss.dot(st), c = st.dot(st);
    const double root = std::sqrt((a - c) * (a - c) + 4 * b * b);
    fig.linf_stretch = std::max(fig.linf_stretch, std::sqrt(0.5 * (a + c + root)));
    fig.l2_weight += a3[static_cast<size_t>(f)] * 0.5 * (a + c);
    fig.area_weight += a3[static_cast<size_t>(f)];
  }
  fig.l2_stretch = fig.area_weight > 0 ? std::sqrt(fig.l2_weight / fig.area_weight) : 1.0;

  Eigen::MatrixXd uv3 = uv;
  const Eigen::MatrixX3d angles3 = cornerAngles(V, F), angles2 = cornerAngles(uv3, F);
  const Eigen::ArrayXXd error = (angles3 - angles2).array().abs() * (180.0 / M_PI);
  const std::vector<double> defect = interiorAngleDefects(F, angles3, V.rows(), loops);
  fig.curvature_deg = std::accumulate(defect.begin(), defect.end(), 0.0) * 180.0 / M_PI;
  fig.corner_count = static_cast<int>(error.size());
  fig.angle_error_mean_deg = fig.corner_count > 0 ? error.mean() : 0.0;
  fig.angle_error_max_deg = fig.corner_count > 0 ? error.maxCoeff() : 0.0;
  fig.self_overlap = outlinesCross(uv, loops);
  return fig;
}

}  // namespace sf

