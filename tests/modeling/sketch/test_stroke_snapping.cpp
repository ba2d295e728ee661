// The freehand drawing aids: smoothing that keeps corners, fairing, silhouette extents snapped across
// views, feature ends onto their candidate partners', borders following outlines.
#include "sketch/freehand.h"
#include "sketch/outline.h"
#include "sketch/stroke_snapping.h"
#include "sketch/view_frame.h"

#include <QtTest/QtTest>

using namespace sf;

namespace {

// A 100 x 100 mm outline whose bottom edge wobbles between 0.4 and 1.5 mm, as a hand draws it.
std::vector<Eigen::Vector2d> wobblyOutline() {
  return {{0, 0.4}, {25, 1.2}, {50, 0.6}, {75, 1.5}, {100, 0.5}, {100, 100}, {0, 100}};
}

// A pen trace along the polyline: a sample every `step` mm, each rounded to a 0.5 mm pixel grid.
std::vector<Eigen::Vector2d> trace(const std::vector<Eigen::Vector2d>& poly, bool closed, double step) {
  std::vector<Eigen::Vector2d> out;
  const size_t n = poly.size(), segments = closed ? n : n - 1;
  for (size_t k = 0; k < segments; ++k) {
    const Eigen::Vector2d a = poly[k], b = poly[(k + 1) % n];
    const int m = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int i = 0; i < m; ++i) out.push_back(a + (b - a) * (static_cast<double>(i) / m));
  }
  if (!closed) out.push_back(poly.back());
  for (auto& p : out) p = (p * 2).array().round() / 2;
  return out;
}

}  // namespace

class TestStrokeSnapping : public QObject {
  Q_OBJECT
 private slots:
  void freehandKeepsTheCornersItWasDrawnWith() {
    // A 100 x 60 mm rectangle traced from the middle of its bottom edge, resampled every 2 mm.
    const std::vector<Eigen::Vector2d> box{{0, 0}, {50, 0}, {50, 60}, {-50, 60}, {-50, 0}};
    const auto s = smoothFreehand(trace(box, true, 1.0), true, 2.0);
    // Each corner is a point of the stroke (to the pixel), and the sides stay straight: a boot's
    // rim drawn level in two views must meet its sides at the same height in both.
    for (const Eigen::Vector2d& corner : {box[1], box[2], box[3], box[4]}) {
      double nearest = 1e9;
      for (const auto& p : s) nearest = std::min(nearest, (p - corner).norm());
      QVERIFY2(nearest < 0.5, qPrintable(QString("(%1, %2): %3 mm").arg(corner.x()).arg(corner.y()).arg(nearest)));
    }
    for (const auto& p : s) QVERIFY(distanceToPolyline(box, true, p) < 0.3);
    // Straight sides need only their corners (and the trace's start).
    QVERIFY2(s.size() <= 6, qPrintable(QString::number(s.size())));
  }

  void freehandClosedOnReleaseKeepsBothCornersOfItsClosingChord() {
    // A rectangle drawn from a corner round three sides and closed by the lift of the pen: the
    // fourth side is one long chord with a corner at each end, and both stay (they were one
    // corner, and the start was rounded off by 5 mm).
    const std::vector<Eigen::Vector2d> box{{-55, 0}, {55, 0}, {55, 250}, {-55, 250}};
    std::vector<Eigen::Vector2d> drawn = trace(box, false, 1.0);
    const auto s = smoothFreehand(drawn, true, 2.0);
    for (const Eigen::Vector2d& corner : box) {
      double nearest = 1e9;
      for (const auto& p : s) nearest = std::min(nearest, (p - corner).norm());
      QVERIFY2(nearest < 0.5, qPrintable(QString("(%1, %2): %3 mm").arg(corner.x()).arg(corner.y()).arg(nearest)));
    }
    for (const auto& p : s) QVERIFY(distanceToPolyline(box, true, p) < 0.3);
  }

  void freehandCurvesStaySmooth() {
    // A circle of 40 mm radius has no corner: it is smoothed all round, every turn small.
    std::vector<Eigen::Vector2d> circle;
    for (int k = 0; k < 64; ++k) circle.push_back(40 * Eigen::Vector2d(std::cos(k * M_PI / 32), std::sin(k * M_PI / 32)));
    const auto s = smoothFreehand(trace(circle, true, 1.0), true, 2.0);
    QVERIFY(s.size() > 30);
    for (size_t i = 0; i < s.size(); ++i) {
      QVERIFY(std::abs(s[i].norm() - 40) < 0.3);
      const Eigen::Vector2d in = s[i] - s[(i + s.size() - 1) % s.size()], out = s[(i + 1) % s.size()] - s[i];
      QVERIFY(std::atan2(std::abs(in.x() * out.y() - in.y() * out.x()), in.dot(out)) < 20 * M_PI / 180);
    }
  }

  void fairedRoundOutlineGoesRoundThroughItsStart() {
    // A traced circle without corners is faired as one closed curve: on it within 0.3 mm, with
    // no turn over 20 degrees, and through the smoothed outline's first point (the simplified
    // line's first control point, where the closed curve starts and ends).
    std::vector<Eigen::Vector2d> circle;
    for (int k = 0; k < 64; ++k) circle.push_back(40 * Eigen::Vector2d(std::cos(k * M_PI / 32), std::sin(k * M_PI / 32)));
    const auto traced = trace(circle, true, 1.0);
    const auto smooth = smoothFreehand(traced, true, 2.0);
    const auto f = fairTrace(traced, smooth, true, 2.0);
    QVERIFY(f.size() >= 60);  // a curve as fine as the 64-gon traced, not a few control points
    QVERIFY(std::find(f.begin(), f.end(), smooth.front()) != f.end());
    for (size_t i = 0; i < f.size(); ++i) {
      QVERIFY(std::abs(f[i].norm() - 40) < 0.3);
      const Eigen::Vector2d in = f[i] - f[(i + f.size() - 1) % f.size()], out = f[(i + 1) % f.size()] - f[i];
      QVERIFY(std::atan2(std::abs(in.x() * out.y() - in.y() * out.x()), in.dot(out)) < 20 * M_PI / 180);
    }
  }

  void freehandOpenTraceKeepsItsEndsAndCorner() {
    const auto s = smoothFreehand(trace({{0, 0}, {50, 0}, {50, 30}}, false, 1.0), false, 2.0);
    QCOMPARE(s.front(), Eigen::Vector2d(0, 0));
    QCOMPARE(s.back(), Eigen::Vector2d(50, 30));
    QCOMPARE(s.size(), size_t(3));
    QVERIFY((s[1] - Eigen::Vector2d(50, 0)).norm() < 0.5);
  }

  void arclengthPointsWrapOnClosedAndClampOnOpenPolylines() {
    const std::vector<Eigen::Vector2d> square{{0, 0}, {10, 0}, {10, 10}, {0, 10}};
    const PolylineArclength closed(square, true), open(square, false);
    QCOMPARE(closed.total(), 40.0);
    QCOMPARE(open.total(), 30.0);
    QCOMPARE(closed.at(2), 20.0);
    QCOMPARE(closed.pointAt(35), Eigen::Vector2d(0, 5));   // on the closing segment
    QCOMPARE(closed.pointAt(-5), Eigen::Vector2d(0, 5));   // wrapped
    QCOMPARE(closed.pointAt(45), Eigen::Vector2d(5, 0));
    QCOMPARE(open.pointAt(35), Eigen::Vector2d(0, 10));    // clamped to the ends
    QCOMPARE(open.pointAt(-1), Eigen::Vector2d(0, 0));
    QCOMPARE(open.pointAt(15), Eigen::Vector2d(10, 5));
  }

  void extentSnapsWhenBothEndsAreNear() {
    std::vector<Eigen::Vector2d> s{{0, 0.5}, {40, 30}, {80, 99.2}, {10, 60}};
    QVERIFY(snapExtent(s, 1, 0, 100, 1.0));
    QCOMPARE(s[0].y(), 0.0);
    QCOMPARE(s[2].y(), 100.0);
    // Linear in between: 30 of 0.5..99.2 maps to (30 - 0.5) / 98.7 * 100.
    QVERIFY(std::abs(s[1].y() - 29.5 / 98.7 * 100) < 1e-12);
    QCOMPARE(s[1].x(), 40.0);  // the other axis is left alone
  }

  void extentIsLeftWhenAnEndIsFar() {
    const std::vector<Eigen::Vector2d> drawn{{0, 0.5}, {40, 30}, {80, 99.2}};
    auto s = drawn;
    QVERIFY(!snapExtent(s, 1, 0, 100, 0.3));  // 0.8 mm off at the top
    QCOMPARE(s, drawn);
    QVERIFY(!snapExtent(s, 1, 0, 120, 5.0));  // a different height altogether
    QCOMPARE(s, drawn);
  }

  void pointsGoToTheOtherViewsVertexCoordinates() {
    std::vector<Eigen::Vector2d> s{{0, 10.2}, {5, 20.05}, {9, 29.7}, {3, 40}};
    QCOMPARE(snapToCoordinates(s, 1, {40, 20, 10, 30.3}, 0.25), 2);
    QCOMPARE(s[0].y(), 10.0);   // 0.2 off
    QCOMPARE(s[1].y(), 20.0);   // 0.05 off
    QCOMPARE(s[2].y(), 29.7);   // 0.6 off 30.3: left
    QCOMPARE(s[3].y(), 40.0);   // already there: not counted
    QCOMPARE(s[1].x(), 5.0);    // the other axis is left alone
    QCOMPARE(snapToCoordinates(s, 1, {}, 1.0), 0);
  }

  void partnersAreTheOtherViewsOutlinesAndUnpairedFeatures() {
    // The front view: an 80 x 80 mm outline and two seams, one of them already paired.
    Sketch sketch;
    auto& front = sketch.view(View::Front).strokes;
    front.push_back({"outline", StrokeType::Silhouette, true, {{-40, 0}, {40, 0}, {40, 80}, {-40, 80}}});
    front.push_back({"seam-a", StrokeType::Seam, false, {{-30, 50}, {0, 52}, {30, 50}}});
    front.push_back({"seam-b", StrokeType::Seam, false, {{-30, 20}, {30, 20}}});
    front.back().pair = "seam-b-top";
    // Drawn in the top view: the axis it shares with the front is world x.
    const int axis = ViewFrame::of(View::Top).canvasCoordinate(sharedAxis(View::Top, View::Front));
    const auto outlines = partnerExtents(sketch, View::Top, StrokeType::Silhouette);
    QCOMPARE(outlines.size(), size_t(1));  // the side view has no outline
    QCOMPARE(outlines[0].id, std::string("front"));
    QCOMPARE(outlines[0].canvas_axis, axis);
    QCOMPARE(outlines[0].lo, -40.0);
    QCOMPARE(outlines[0].hi, 40.0);
    QCOMPARE(outlines[0].vertices.size(), size_t(4));
    const auto seams = partnerExtents(sketch, View::Top, StrokeType::Seam);
    QCOMPARE(seams.size(), size_t(1));  // seam-b is paired already
    QCOMPARE(seams[0].id, std::string("seam-a"));
    QCOMPARE(seams[0].lo, -30.0);
    QCOMPARE(seams[0].hi, 30.0);
    QVERIFY(partnerExtents(sketch, View::Top, StrokeType::Fold).empty());
    QVERIFY(partnerExtents(sketch, View::Front, StrokeType::Silhouette).empty());  // its own view does not count

    // A seam drawn in the top view whose ends miss seam-a's by under the tolerance: they go onto
    // it exactly, the middle stays; one drawn 3 mm short keeps its end.
    std::vector<Eigen::Vector2d> top(3, Eigen::Vector2d::Zero());
    top[0][axis] = -29.4, top[1][axis] = 1, top[2][axis] = 30.8;
    QCOMPARE(snapToPartners(top, StrokeType::Seam, seams, 1.0, 0.25), 2);
    QCOMPARE(top[0][axis], -30.0);
    QCOMPARE(top[1][axis], 1.0);
    QCOMPARE(top[2][axis], 30.0);
    std::vector<Eigen::Vector2d> short_one(2, Eigen::Vector2d::Zero());
    short_one[0][axis] = -27, short_one[1][axis] = 30.5;
    QCOMPARE(snapToPartners(short_one, StrokeType::Seam, seams, 1.0, 0.25), 1);
    QCOMPARE(short_one[0][axis], -27.0);
    QCOMPARE(short_one[1][axis], 30.0);
    // A silhouette drawn in the top view spans the front's outline: mapped onto [-40, 40].
    std::vector<Eigen::Vector2d> outline(4, Eigen::Vector2d::Zero());
    outline[0][axis] = -40.6, outline[1][axis] = 39.5, outline[2][axis] = 39.5, outline[3][axis] = -40.6;
    QCOMPARE(snapToPartners(outline, StrokeType::Silhouette, outlines, 1.0, 0.25), 4);
    for (const auto& p : outline) QCOMPARE(std::abs(p[axis]), 40.0);
  }

  void borderAlongTheBottomBecomesTheOutlinesRun() {
    const auto outline = wobblyOutline();
    const auto run = followOutline({{0, 0}, {100, 0}}, outline, 2.0, 2.0, std::nullopt);
    QVERIFY(run);
    // Every point on the outline, the wobble's points in drawing order, ends nearest the drawn ones.
    for (const auto& p : *run) QVERIFY(distanceToPolyline(outline, true, p) < 1e-12);
    QCOMPARE(run->size(), size_t(5));
    for (size_t k = 0; k < 5; ++k) QVERIFY(((*run)[k] - outline[k]).norm() < 1e-12);
    // Drawn the other way: the same run, reversed.
    const auto back = followOutline({{100, 0}, {0, 0}}, outline, 2.0, 2.0, std::nullopt);
    QVERIFY(back);
    QCOMPARE(back->size(), size_t(5));
    for (size_t k = 0; k < 5; ++k) QVERIFY(((*back)[k] - outline[4 - k]).norm() < 1e-12);
  }

  void borderAlongTheTopDoesNotGoRound() {
    // From (90, 100) to (10, 100): the top edge only, not round by the bottom.
    const auto run = followOutline({{90, 99}, {50, 101}, {10, 100}}, wobblyOutline(), 2.0, 2.0, std::nullopt);
    QVERIFY(run);
    QCOMPARE(run->size(), size_t(2));
    QVERIFY(((*run)[0] - Eigen::Vector2d(90, 100)).norm() < 1e-12);
    QVERIFY(((*run)[1] - Eigen::Vector2d(10, 100)).norm() < 1e-12);
  }

  void borderThatLeavesTheOutlineIsKept() {
    QVERIFY(!followOutline({{0, 50}, {100, 50}}, wobblyOutline(), 2.0, 2.0, std::nullopt));  // across the middle
    // Along the bottom, then 3 mm inside it for a stretch: not along the outline.
    QVERIFY(!followOutline({{0, 0}, {40, 4}, {100, 0}}, wobblyOutline(), 2.0, 2.0, std::nullopt));
  }
};

QTEST_APPLESS_MAIN(TestStrokeSnapping)
#include "test_stroke_snapping.moc"
