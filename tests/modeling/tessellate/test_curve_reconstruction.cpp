// The minimal-length reconstruction of two-view features (paper §3.3, Fig. 5).
#include "sketch/view_frame.h"
#include "tessellate/curve_reconstruction.h"

#include <QtTest/QtTest>

#include <functional>
#include <random>

using namespace sf;

namespace {

// Every monotone feasible mapping, by enumeration.
double bruteForceMinimum(const PairedCurveInput& in) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> mapping(in.a.size());
  std::function<void(size_t, int)> rec = [&](size_t i, int lowest) {
    if (i == in.a.size()) {
      if (auto c = curveForMapping(in, mapping)) best = std::min(best, c->length_mm);
      return;
    }
    for (int j : feasibleEdges(in, static_cast<int>(i)))
      if (j >= lowest) {
        mapping[i] = j;
        rec(i + 1, j);
      }
  };
  rec(0, 0);
  return best;
}

double distanceToPolyline2(const std::vector<Eigen::Vector2d>& pl, const Eigen::Vector2d& q) {
  double best = 1e300;
  for (size_t k = 0; k + 1 < pl.size(); ++k) {
    const Eigen::Vector2d a = pl[k], b = pl[k + 1];
    const double t = std::clamp((q - a).dot(b - a) / std::max((b - a).squaredNorm(), 1e-300), 0.0, 1.0);
    best = std::min(best, (a + t * (b - a) - q).norm());
  }
  return best;
}

}  // namespace

class TestCurveReconstruction : public QObject {
  Q_OBJECT
 private slots:
  void dynamicProgramEqualsBruteForce() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coord(-50, 50);
    int compared = 0;
    for (int trial = 0; trial < 300; ++trial) {
      // A front stroke (x, z) and a side stroke (y, z) spanning the same z range, wandering in z.
      const int n = 2 + trial % 4, m = 2 + (trial / 4) % 4;
      PairedCurveInput in{View::Front, View::Side, {}, {}};
      for (int i = 0; i < n; ++i) in.a.push_back({coord(rng), i == 0 ? 0.0 : i == n - 1 ? 100.0 : 100 * std::uniform_real_distribution<double>(0, 1)(rng)});
      for (int j = 0; j < m; ++j) in.b.push_back({coord(rng), j == 0 ? 0.0 : j == m - 1 ? 100.0 : 100 * std::uniform_real_distribution<double>(0, 1)(rng)});
      const auto dp = minimalLengthCurve(in);
      const double brute = bruteForceMinimum(in);
      if (!dp) {
        QVERIFY(std::isinf(brute));
        continue;
      }
      QVERIFY2(std::abs(dp->length_mm - brute) <= 1e-9 * std::max(1.0, brute),
               qPrintable(QString("trial %1: dp %2, brute force %3").arg(trial).arg(dp->length_mm).arg(brute)));
      ++compared;
    }
    QVERIFY(compared > 200);
  }

  void curveProjectsOntoBothStrokes() {
    const PairedCurveInput in{View::Front, View::Side,
                              {{-40, 0}, {-20, 30}, {0, 45}, {25, 70}, {40, 100}},
                              {{10, 0}, {30, 40}, {20, 60}, {35, 100}}};
    const auto c = reconstructPairedCurve(in);
    QVERIFY(c.has_value());
    const ViewFrame front = ViewFrame::of(View::Front), side = ViewFrame::of(View::Side);
    for (const auto& p : c->points) {
      QVERIFY(distanceToPolyline2(in.a, front.toCanvas(p)) <= 1e-9);
      QVERIFY(distanceToPolyline2(in.b, side.toCanvas(p)) <= 1e-9);
    }
    // It spans the whole stroke: from the first front point to the last.
    QVERIFY((front.toCanvas(c->points.front()) - in.a.front()).norm() <= 1e-9);
    QVERIFY((front.toCanvas(c->points.back()) - in.a.back()).norm() <= 1e-9);
  }

  void shorterThanNaiveConcatenation() {
    // The situation of the paper's Fig. 5: the side stroke goes up, back down and up again, so
    // several of its edges hold the same height. Joining each front vertex to the first edge that
    // holds it makes a long zigzag; the minimal-length mapping does not.
    const PairedCurveInput in{View::Front, View::Side,
                              {{0, 0}, {10, 20}, {20, 40}, {30, 60}, {40, 80}, {50, 100}},
                              {{0, 0}, {5, 70}, {10, 30}, {15, 100}}};
    const auto dp = minimalLengthCurve(in), naive = greedyCurve(in);
    QVERIFY(dp && naive);
    QVERIFY2(dp->length_mm < naive->length_mm - 1.0,
             qPrintable(QString("minimal %1 mm, naive %2 mm").arg(dp->length_mm).arg(naive->length_mm)));
    QVERIFY(dp->length_mm <= bruteForceMinimum(in) + 1e-9);
  }

  void oppositeDrawingDirectionsAreMatched() {
    PairedCurveInput in{View::Front, View::Top, {{-30, 10}, {0, 20}, {30, 10}}, {{30, -5}, {0, -15}, {-30, -5}}};
    const auto c = reconstructPairedCurve(in);
    QVERIFY(c.has_value());
    QCOMPARE(c->dropped_vertices, 0);
    // Front (x, z) and top (x, y) share x; the curve runs from x = -30 to x = 30 like the front stroke.
    QVERIFY(std::abs(c->points.front().x() + 30) < 1e-9 && std::abs(c->points.back().x() - 30) < 1e-9);
    QVERIFY(std::abs(c->points.front().y() + 5) < 1e-9);
  }

  void disjointStrokesHaveNoCurve() {
    const PairedCurveInput in{View::Front, View::Side, {{0, 0}, {10, 10}}, {{0, 50}, {10, 60}}};
    QVERIFY(!reconstructPairedCurve(in).has_value());
  }
};

QTEST_APPLESS_MAIN(TestCurveReconstruction)
#include "test_curve_reconstruction.moc"
