#include "tessellate/curve_reconstruction.h"

#include "diagnostics/expects.h"
#include "sketch/view_frame.h"

#include <algorithm>
#include <limits>

namespace sf {
namespace {

// Coordinates of the two strokes split into the shared one and each view's own one.
struct Frames {
  int shared, own_a, own_b;  // world axes
  int ca, cb;                // canvas component holding the shared axis in A and in B
  explicit Frames(const PairedCurveInput& in) {
    const ViewFrame fa = ViewFrame::of(in.view_a), fb = ViewFrame::of(in.view_b);
    shared = sharedAxis(in.view_a, in.view_b);
    ca = fa.u_axis == shared ? 0 : 1;
    cb = fb.u_axis == shared ? 0 : 1;
    own_a = ca == 0 ? fa.v_axis : fa.u_axis;
    own_b = cb == 0 ? fb.v_axis : fb.u_axis;
  }
};

double tolerance(const PairedCurveInput& in, const Frames& f) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : in.b) lo = std::min(lo, p[f.cb]), hi = std::max(hi, p[f.cb]);
  return 1e-9 * std::max(1.0, hi - lo);
}

// Parameter of value s between s0 and s1, 0.5 when the interval is a point.
double param(double s, double s0, double s1) {
  return s1 == s0 ? 0.5 : std::clamp((s - s0) / (s1 - s0), 0.0, 1.0);
}

// V_i mapped onto edge j of b.
Eigen::Vector3d onEdge(const PairedCurveInput& in, const Frames& f, int i, int j) {
  const auto &v = in.a[i], &w0 = in.b[j], &w1 = in.b[j + 1];
  const double mu = param(v[f.ca], w0[f.cb], w1[f.cb]);
  Eigen::Vector3d p;
  p[f.shared] = v[f.ca];
  p[f.own_a] = v[1 - f.ca];
  p[f.own_b] = w0[1 - f.cb] + mu * (w1[1 - f.cb] - w0[1 - f.cb]);
  return p;
}

// Vertex k of b placed between V_{i-1} and V_i.
Eigen::Vector3d between(const PairedCurveInput& in, const Frames& f, int i, int k) {
  const auto &v0 = in.a[i - 1], &v1 = in.a[i], &w = in.b[k];
  const double lambda = param(w[f.cb], v0[f.ca], v1[f.ca]);
  Eigen::Vector3d p;
  p[f.shared] = w[f.cb];
  p[f.own_b] = w[1 - f.cb];
  p[f.own_a] = v0[1 - f.ca] + lambda * (v1[1 - f.ca] - v0[1 - f.ca]);
  return p;
}

// Vertices of a that some edge of b can hold; the ones outside b's extent are dropped.
std::vector<int> usableVertices(const PairedCurveInput& in) {
  std::vector<int> keep;
  for (int i = 0; i < static_cast<int>(in.a.size()); ++i)
    if (!feasibleEdges(in, i).empty()) keep.push_back(i);
  return keep;
}

PairedCurveInput restrictTo(const PairedCurveInput& in, const std::vector<int>& vertices) {
  PairedCurveInput out{in.view_a, in.view_b, {}, in.b};
  for (int i : vertices) out.a.push_back(in.a[i]);
  return out;
}

double polylineLength(const std::vector<Eigen::Vector3d>& pts) {
  double l = 0;
  for (size_t k = 1; k < pts.size(); ++k) l += (pts[k] - pts[k - 1]).norm();
  return l;
}

}  // namespace

std::vector<int> feasibleEdges(const PairedCurveInput& in, int i) {
  const Frames f(in);
  const double tol = tolerance(in, f), s = in.a[i][f.ca];
  std::vector<int> edges;
  for (int j = 0; j + 1 < static_cast<int>(in.b.size()); ++j) {
    const double t0 = in.b[j][f.cb], t1 = in.b[j + 1][f.cb];
    if (s >= std::min(t0, t1) - tol && s <= std::max(t0, t1) + tol) edges.push_back(j);
  }
  return edges;
}

std::optional<ReconstructedCurve> curveForMapping(const PairedCurveInput& in, const std::vector<int>& mapping) {
  const Frames f(in);
  if (mapping.size() != in.a.size() || in.a.size() < 2) return std::nullopt;
  ReconstructedCurve c;
  for (int i = 0; i < static_cast<int>(in.a.size()); ++i) {
    const auto fe = feasibleEdges(in, i);
    if (std::find(fe.begin(), fe.end(), mapping[i]) == fe.end()) return std::nullopt;
    if (i > 0) {
      if (mapping[i] < mapping[i - 1]) return std::nullopt;
      for (int k = mapping[i - 1] + 1; k <= mapping[i]; ++k) c.points.push_back(between(in, f, i, k));
    }
    c.points.push_back(onEdge(in, f, i, mapping[i]));
  }
  c.length_mm = polylineLength(c.points);
  return c;
}

std::optional<ReconstructedCurve> minimalLengthCurve(const PairedCurveInput& in_all) {
  const auto usable = usableVertices(in_all);
  if (usable.size() < 2) return std::nullopt;
  const PairedCurveInput in = restrictTo(in_all, usable);
  const Frames f(in);
  const int n = static_cast<int>(in.a.size()), m = static_cast<int>(in.b.size()) - 1;
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> cost(n, std::vector<double>(m, inf));
  std::vector<std::vector<int>> from(n, std::vector<int>(m, -1));
  std::vector<std::vector<int>> feasible(n);
  for (int i = 0; i < n; ++i) feasible[i] = feasibleEdges(in, i);
  for (int j : feasible[0]) cost[0][j] = 0;
  std::vector<Eigen::Vector3d> w(m + 1);
  std::vector<double> prefix(m + 1);
  for (int i = 1; i < n; ++i) {
    // The b vertices as they would sit between V_{i-1} and V_i, and the length along them.
    for (int k = 0; k <= m; ++k) w[k] = between(in, f, i, k);
    prefix[0] = 0;
    for (int k = 1; k <= m; ++k) prefix[k] = prefix[k - 1] + (w[k] - w[k - 1]).norm();
    for (int j : feasible[i]) {
      const Eigen::Vector3d pj = onEdge(in, f, i, j);
      for (int jp : feasible[i - 1]) {
        if (jp > j || cost[i - 1][jp] == inf) continue;
        const Eigen::Vector3d pp = onEdge(in, f, i - 1, jp);
        const double step = jp == j ? (pj - pp).norm()
                                    : (w[jp + 1] - pp).norm() + (prefix[j] - prefix[jp + 1]) + (pj - w[j]).norm();
        if (cost[i - 1][jp] + step < cost[i][j]) cost[i][j] = cost[i - 1][jp] + step, from[i][j] = jp;
      }
    }
  }
  int best = -1;
  for (int j = 0; j < m; ++j)
    if (cost[n - 1][j] < inf && (best < 0 || cost[n - 1][j] < cost[n - 1][best])) best = j;
  if (best < 0) return std::nullopt;
  std::vector<int> mapping(n);
  for (int i = n - 1, j = best; i >= 0; j = from[i][j], --i) mapping[i] = j;
  auto c = curveForMapping(in, mapping);
  if (c) c->dropped_vertices = static_cast<int>(in_all.a.size()) - n;
  return c;
}

std::optional<ReconstructedCurve> greedyCurve(const PairedCurveInput& in_all) {
  const auto usable = usableVertices(in_all);
  if (usable.size() < 2) return std::nullopt;
  const PairedCurveInput in = restrictTo(in_all, usable);
  std::vector<int> mapping;
  int previous = 0;
  for (int i = 0; i < static_cast<int>(in.a.size()); ++i) {
    const auto fe = feasibleEdges(in, i);
    auto it = std::find_if(fe.begin(), fe.end(), [&](int j) { return j >= previous; });
    if (it == fe.end()) return std::nullopt;
    mapping.push_back(previous = *it);
  }
  return curveForMapping(in, mapping);
}

std::optional<ReconstructedCurve> reconstructPairedCurve(const PairedCurveInput& input) {
  SF_EXPECTS(input.view_a != input.view_b);
  // Run b in a's direction along the shared axis (designers may draw the two the other way round).
  auto oriented = [](PairedCurveInput in) {
    const Frames f(in);
    const double same = std::abs(in.a.front()[f.ca] - in.b.front()[f.cb]) + std::abs(in.a.back()[f.ca] - in.b.back()[f.cb]);
    const double flipped = std::abs(in.a.front()[f.ca] - in.b.back()[f.cb]) + std::abs(in.a.back()[f.ca] - in.b.front()[f.cb]);
    if (flipped < same) std::reverse(in.b.begin(), in.b.end());
    return in;
  };
  auto ab = minimalLengthCurve(oriented(input));
  auto ba = minimalLengthCurve(oriented(PairedCurveInput{input.view_b, input.view_a, input.b, input.a}));
  if (ba && (!ab || ba->length_mm < ab->length_mm)) {
    // Report the curve in a's drawing direction.
    const Frames f(input);
    const Eigen::Vector3d& first = ba->points.front();
    const Eigen::Vector3d& last = ba->points.back();
    if (std::abs(last[f.shared] - input.a.front()[f.ca]) < std::abs(first[f.shared] - input.a.front()[f.ca]))
      std::reverse(ba->points.begin(), ba->points.end());
    return ba;
  }
  return ab;
}

}  // namespace sf
