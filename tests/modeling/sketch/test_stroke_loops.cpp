// A hand's loops: a closed outline's end run on over its start is joined to it (along it or
// across it), the pen crossing its own line for a moment is cut out, and a real self-crossing is
// left, named by where it is. Oracles: the result is a simple polygon on the drawn line.
#include "sketch/outline.h"
#include "sketch/stroke_loops.h"

#include <QtTest/QtTest>

#include <cmath>

using namespace sf;

namespace {

// A circle of radius r about the origin from angle 0, a point every `step_deg`.
std::vector<Eigen::Vector2d> circle(double r, double step_deg, double until_deg = 360) {
  std::vector<Eigen::Vector2d> out;
  for (double a = 0; a < until_deg - 1e-9; a += step_deg) out.emplace_back(r * std::cos(a * M_PI / 180), r * std::sin(a * M_PI / 180));
  return out;
}

// The farthest a point of `points` lies from the circle of radius r.
double offCircle(const std::vector<Eigen::Vector2d>& points, double r) {
  double worst = 0;
  for (const auto& p : points) worst = std::max(worst, std::abs(p.norm() - r));
  return worst;
}

}  // namespace

class TestStrokeLoops : public QObject {
  Q_OBJECT
 private slots:
  void aLoopRunOnAlongItsStartIsJoinedThere() {
    // A 50 mm circle every 2 degrees (1.7 mm), drawn on 7 degrees (6 mm) past its start, over
    // its own first points: as drawn it is not simple; joined, it is the circle once round.
    std::vector<Eigen::Vector2d> loop = circle(50, 2);
    const std::vector<Eigen::Vector2d> once = loop;
    for (double a : {1, 3, 5, 7}) loop.emplace_back(50 * std::cos(a * M_PI / 180), 50 * std::sin(a * M_PI / 180));
    QVERIFY(!isSimplePolygon(loop));
    QVERIFY(whereNotSimple(loop));
    QCOMPARE(joinLoopEnds(loop, 1.5, 10), 4);
    QVERIFY(loop == once);
    QVERIFY(!whereNotSimple(loop));
    QVERIFY(offCircle(loop, 50) < 1e-9);
  }

  void aLoopWhoseEndCrossesItsStartIsCutAtTheCrossing() {
    // A 100 mm square drawn from (0, 0) round to the start and 4 mm on across its first edge,
    // 2 mm inside it: the loop runs from the crossing at (2, 0) round to it.
    std::vector<Eigen::Vector2d> square{{0, 0}, {100, 0}, {100, 100}, {0, 100}, {0, 10}, {2, -2}};
    QVERIFY(!isSimplePolygon(square));
    QVERIFY(joinLoopEnds(square, 1.5, 10) > 0);
    QVERIFY(isSimplePolygon(square));
    QVERIFY((square.front() - Eigen::Vector2d(1.6666666667, 0)).norm() < 1e-6);
    QCOMPARE(square.back(), Eigen::Vector2d(0, 10));
  }

  void aLoopClosedByHandWithoutOverrunStaysAsDrawn() {
    // Closed with a 6 degree (5 mm) gap, or starting at a sharp tip (a lens, its two arcs meeting at
    // 40 degrees at point 0): nothing runs on over the start.
    std::vector<Eigen::Vector2d> gap = circle(50, 2, 355);
    const std::vector<Eigen::Vector2d> drawn = gap;
    QCOMPARE(joinLoopEnds(gap, 1.5, 10), 0);
    QVERIFY(gap == drawn);
    std::vector<Eigen::Vector2d> lens;
    for (double a = -20; a <= 20; a += 1) lens.emplace_back(100 * std::cos(a * M_PI / 180) - 100 * std::cos(20 * M_PI / 180), 100 * std::sin(a * M_PI / 180));
    for (double a = 19; a >= -19; a -= 1) lens.emplace_back(-100 * std::cos(a * M_PI / 180) + 100 * std::cos(20 * M_PI / 180), 100 * std::sin(a * M_PI / 180));
    std::rotate(lens.begin(), lens.begin() + 40, lens.end());  // start at the tip (0, 34.2)
    const std::vector<Eigen::Vector2d> tip = lens;
    QVERIFY(isSimplePolygon(lens));
    QCOMPARE(joinLoopEnds(lens, 1.5, 10), 0);
    QVERIFY(lens == tip);
  }

  void aSmallLoopOfThePenIsCutOut() {
    // A straight stroke along y = 0 every 0.5 mm whose pen loops once, 1 mm across, at x = 50:
    // the loop is cut at its crossing, and the stroke lies on the line again.
    std::vector<Eigen::Vector2d> line;
    for (double x = 0; x < 50; x += 0.5) line.emplace_back(x, 0);
    for (double a = -90; a <= 250; a += 30) line.emplace_back(50.5 + 0.5 * std::cos(a * M_PI / 180), 0.5 + 0.5 * std::sin(a * M_PI / 180));
    for (double x = 50.5; x <= 100; x += 0.5) line.emplace_back(x, -0.05);
    QCOMPARE(cutSmallLoops(line, false, 3), 1);
    for (const auto& p : line) QVERIFY2(std::abs(p.y()) <= 0.05 + 1e-9, qPrintable(QString("(%1, %2)").arg(p.x()).arg(p.y())));
  }

  void aWideSelfCrossingIsLeftAndNamed() {
    // A figure eight 40 mm across: not a loop of the pen but a drawing that crosses itself, left
    // for validation to refuse, which names the crossing at the origin.
    std::vector<Eigen::Vector2d> eight;
    for (double a = 5; a < 360; a += 10) eight.emplace_back(20 * std::sin(a * M_PI / 180), 10 * std::sin(2 * a * M_PI / 180));
    const std::vector<Eigen::Vector2d> drawn = eight;
    QCOMPARE(cutSmallLoops(eight, true, 3), 0);
    QVERIFY(eight == drawn);
    const auto at = whereNotSimple(eight);
    QVERIFY(at && at->norm() < 1e-9);
    QVERIFY(!whereNotSimple(circle(50, 2)));
  }
};

QTEST_APPLESS_MAIN(TestStrokeLoops)
#include "test_stroke_loops.moc"
