// The freehand drawing aids: silhouette extents snapped across views, borders following outlines.
#include "sketch/outline.h"
#include "sketch/stroke_snapping.h"

#include <QtTest/QtTest>

using namespace sf;

namespace {

// A 100 x 100 mm outline whose bottom edge wobbles between 0.4 and 1.5 mm, as a hand draws it.
std::vector<Eigen::Vector2d> wobblyOutline() {
  return {{0, 0.4}, {25, 1.2}, {50, 0.6}, {75, 1.5}, {100, 0.5}, {100, 100}, {0, 100}};
}

}  // namespace

class TestStrokeSnapping : public QObject {
  Q_OBJECT
 private slots:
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

  void borderAlongTheBottomBecomesTheOutlinesRun() {
    const auto outline = wobblyOutline();
    const auto run = followOutline({{0, 0}, {100, 0}}, outline, 2.0);
    QVERIFY(run);
    // Every point on the outline, the wobble's points in drawing order, ends nearest the drawn ones.
    for (const auto& p : *run) QVERIFY(distanceToPolyline(outline, true, p) < 1e-12);
    QCOMPARE(run->size(), size_t(5));
    for (size_t k = 0; k < 5; ++k) QVERIFY(((*run)[k] - outline[k]).norm() < 1e-12);
    // Drawn the other way: the same run, reversed.
    const auto back = followOutline({{100, 0}, {0, 0}}, outline, 2.0);
    QVERIFY(back);
    QCOMPARE(back->size(), size_t(5));
    for (size_t k = 0; k < 5; ++k) QVERIFY(((*back)[k] - outline[4 - k]).norm() < 1e-12);
  }

  void borderAlongTheTopDoesNotGoRound() {
    // From (90, 100) to (10, 100): the top edge only, not round by the bottom.
    const auto run = followOutline({{90, 99}, {50, 101}, {10, 100}}, wobblyOutline(), 2.0);
    QVERIFY(run);
    QCOMPARE(run->size(), size_t(2));
    QVERIFY(((*run)[0] - Eigen::Vector2d(90, 100)).norm() < 1e-12);
    QVERIFY(((*run)[1] - Eigen::Vector2d(10, 100)).norm() < 1e-12);
  }

  void borderThatLeavesTheOutlineIsKept() {
    QVERIFY(!followOutline({{0, 50}, {100, 50}}, wobblyOutline(), 2.0));  // across the middle
    // Along the bottom, then 3 mm inside it for a stretch: not along the outline.
    QVERIFY(!followOutline({{0, 0}, {40, 4}, {100, 0}}, wobblyOutline(), 2.0));
  }
};

QTEST_APPLESS_MAIN(TestStrokeSnapping)
#include "test_stroke_snapping.moc"
