#include "unfold/pattern_layout.h"

#include "sketch/view_frame.h"
#include "unfold/unfolding.h"

#include <Eigen/SVD>

#include <algorithm>
#include <numeric>

namespace sf {
namespace {

// The rotation taking the pattern closest (least squares) to the panel's front-view projection.
void turnLikeFrontView(Pattern& pattern) {
  const ViewFrame front = ViewFrame::of(View::Front);
  Eigen::MatrixX2d q(pattern.uv.rows(), 2);
  for (Eigen::Index v = 0; v < q.rows(); ++v) q.row(v) << pattern.panel.V(v, front.u_axis), pattern.panel.V(v, front.v_axis);
  const Eigen::RowVector2d pc = pattern.uv.colwise().mean(), qc = q.colwise().mean();
  const Eigen::Matrix2d cov = (pattern.uv.rowwise() - pc).transpose() * (q.rowwise() - qc);
  Eigen::JacobiSVD<Eigen::Matrix2d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix2d r = svd.matrixV() * svd.matrixU().transpose();
  if (r.determinant() < 0) {  // a rotation, never a reflection: leather has a grain side
    Eigen::Matrix2d flip = Eigen::Matrix2d::Identity();
    flip(1, 1) = -1;
    r = svd.matrixV() * flip * svd.matrixU().transpose();
  }
  pattern.uv = ((pattern.uv.rowwise() - pc) * r.transpose()).rowwise() + pc;
}

}  // namespace

SheetExtent layOutPatterns(std::vector<Pattern>& patterns) {
  for (Pattern& p : patterns) turnLikeFrontView(p);
  // Rows, tallest first; a row ends when it would grow wider than the widest pattern or 1 m.
  std::vector<size_t> order(patterns.size());
  std::iota(order.begin(), order.end(), 0);
  auto size = [&](size_t i) { return Eigen::RowVector2d(patterns[i].uv.colwise().maxCoeff() - patterns[i].uv.colwise().minCoeff()); };
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return size(a).y() > size(b).y(); });
  double row_limit = 1000;
  for (size_t i : order) row_limit = std::max(row_limit, size(i).x());
  // Rows are stacked downwards from the top; y is flipped to "from the bottom" at the end.
  double x = 0, row_top = 0, row_height = 0, width = 0;
  std::vector<Eigen::RowVector2d> top_left(patterns.size());
  for (size_t i : order) {
    const Eigen::RowVector2d s = size(i);
    if (x > 0 && x + s.x() > row_limit) {
      row_top += row_height + kPatternGapMm;
      x = row_height = 0;
    }
    top_left[i] = {x, row_top};
    x += s.x() + kPatternGapMm;
    width = std::max(width, x - kPatternGapMm);
    row_height = std::max(row_height, s.y());
  }
  const double height = row_top + row_height;
  for (size_t i = 0; i < patterns.size(); ++i) {
    const Eigen::RowVector2d lo = patterns[i].uv.colwise().minCoeff();
    const Eigen::RowVector2d s = size(i);
    const Eigen::RowVector2d target(kSheetMarginMm + top_left[i].x(), kSheetMarginMm + height - top_left[i].y() - s.y());
    patterns[i].uv = patterns[i].uv.rowwise() + (target - lo);
  }
  return {width + 2 * kSheetMarginMm, height + 2 * kSheetMarginMm};
}

}  // namespace sf
