// Input conditioning: a traced stroke is smoothed with its corners kept and never moved more
// than 1 mm (else it is left as drawn, with a warning naming it: smoothing, a border following
// its outline); views that nearly agree are
// made to agree exactly; a border traced along an outline becomes its run; traced straight edges
// come out straight; a border beside an outline (either side) is its run, and one that stops short
// of its corner reaches it; seam ends that stop short (within reach) are put on; a pair drawn level goes to one
// height, and so does a traced outline's run along its views' shared extent; the examples are
// left exactly as they are.
//
// Over 450 lines: one case per conditioning rule (README: the pen), each a small sketch built in
// code with its oracle; they share the tracing and outline helpers at the top.
#include "hull/visual_hull.h"
#include "pipeline/pipeline.h"
#include "silhouette/constraint_figures.h"
#include "sketch/conditioning.h"
#include "sketch/outline.h"
#include "sketch/validate_sketch.h"
#include "support/examples.h"

#include <QtTest/QtTest>

#include <random>

using namespace sf;
using namespace sf::test;

namespace {

// A polyline traced as a tablet does: a point every `spacing` mm, `jitter` mm of noise.
std::vector<Eigen::Vector2d> trace(const std::vector<Eigen::Vector2d>& corners, bool closed, double spacing, double jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0, jitter);
  std::vector<Eigen::Vector2d> out;
  const size_t n = corners.size();
  for (size_t i = 0; i + (closed ? 0 : 1) < n; ++i) {
    const Eigen::Vector2d a = corners[i], b = corners[(i + 1) % n];
    const int steps = std::max(1, static_cast<int>((b - a).norm() / spacing));
    for (int k = 0; k < steps; ++k) out.push_back(a + (b - a) * (double(k) / steps) + Eigen::Vector2d(noise(rng), noise(rng)));
  }
  if (!closed) out.push_back(corners.back());
  return out;
}

// An outline [-w, w] x [0, h] with its corners rounded at radius r (9 points per quarter).
std::vector<Eigen::Vector2d> roundedRectangle(double w, double h, double r) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d centres[4] = {{w - r, r}, {w - r, h - r}, {-w + r, h - r}, {-w + r, r}};
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k <= 8; ++k) {
      const double a = M_PI / 2 * (c - 1) + M_PI / 2 * k / 8;
      out.push_back(centres[c] + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
  return out;
}

const StrokeConditioning* entryFor(const ConditioningReport& r, const std::string& id) {
  for (const StrokeConditioning& s : r.strokes)
    if (s.stroke == id) return &s;
  return nullptr;
}

// The sketch as conditioning leaves it, what it changed in `report`.
Sketch conditioned(const Sketch& drawn, ConditioningReport& report) {
  Diagnostics diag;
  return conditionSketch(withoutRepeatedPoints(drawn), report, diag);
}

// The sketch models without an error, every silhouette covered.
void verifyModelled(const Sketch& drawn) {
  const PipelineResult r = runPipeline(drawn, {});
  QVERIFY2(r.ok && r.diag.errors.empty(), r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
  QCOMPARE(r.constraints.silhouette_coverage, 1.0);
}

}  // namespace

class TestConditioning : public QObject {
  Q_OBJECT
 private slots:
  void designedSketchesAreLeftAsTheyAre() {
    for (const std::string& name : exampleNames()) {
      const Sketch drawn = loadExample(name);
      ConditioningReport report;
      Diagnostics diag;
      const Sketch out = conditionSketch(drawn, report, diag);
      QVERIFY2(report.strokes.empty(), name.c_str());
      QVERIFY(diag.warnings.empty());
      // A symmetric design's front and top outlines are remade from their x >= 0 halves
      // (sketch/symmetry.h); every other stroke is left as drawn.
      for (View v : kAllViews)
        for (size_t i = 0; i < drawn.view(v).strokes.size(); ++i) {
          const Stroke& st = drawn.view(v).strokes[i];
          if (drawn.symmetry == Symmetry::X && v != View::Side && st.type == StrokeType::Silhouette) continue;
          QVERIFY2(out.view(v).strokes[i].points == st.points, (name + ": " + st.id).c_str());
        }
    }
  }

  void tracedOutlineIsSmoothedWithItsCorners() {
    Sketch s = boxSketch(60, 40, 60);
    const std::vector<Eigen::Vector2d> corners = rectangle(-60, 0, 60, 60);
    s.view(View::Front).strokes[0].points = trace(corners, true, 0.7, 0.25, 1);
    const size_t before = s.view(View::Front).strokes[0].points.size();
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const StrokeConditioning* e = entryFor(report, "f-sil");
    QVERIFY(e && e->smoothed);
    QCOMPARE(e->points_before, static_cast<int>(before));
    QVERIFY2(e->points_after < e->points_before / 2, qPrintable(QString::number(e->points_after)));
    QVERIFY2(e->moved_mm <= kMaxMove_mm, qPrintable(QString::number(e->moved_mm)));
    // The corners drawn stay corners: a point of the smoothed outline within 0.75 mm of each.
    const auto& points = out.view(View::Front).strokes[0].points;
    for (const Eigen::Vector2d& c : corners) {
      double nearest = 1e9;
      for (const Eigen::Vector2d& p : points) nearest = std::min(nearest, (p - c).norm());
      QVERIFY2(nearest < 0.75, qPrintable(QString("corner (%1, %2): %3 mm").arg(c.x()).arg(c.y()).arg(nearest)));
    }
    QVERIFY(diag.warnings.empty());
  }

  void tracedEdgesComeOutStraightAndCurvesFair() {
    // A traced outline's straight edges must come out straight (two views' bottoms that wiggle
    // independently cross each other all along the sole) and its round parts round: a 120 x 60
    // mm outline whose top is a half circle of radius 60, traced with 0.15 mm of jitter (sd).
    std::vector<Eigen::Vector2d> drawn{{-60, 0}, {60, 0}};
    for (int k = 0; k <= 60; ++k) drawn.push_back({60 * std::cos(M_PI * k / 60), 60 + 60 * std::sin(M_PI * k / 60)});
    Sketch s = boxSketch(60, 40, 120);
    s.view(View::Front).strokes[0].points = trace(drawn, true, 0.8, 0.15, 7);
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const auto& points = out.view(View::Front).strokes[0].points;
    double off_bottom = 0, off_arc = 0;
    int on_bottom = 0, on_arc = 0;
    for (const Eigen::Vector2d& p : points) {
      if (p.y() < 1) off_bottom = std::max(off_bottom, std::abs(p.y())), ++on_bottom;
      else if (p.y() > 60) off_arc = std::max(off_arc, std::abs((p - Eigen::Vector2d(0, 60)).norm() - 60)), ++on_arc;
    }
    qInfo("bottom: %d points, up to %.3f mm off; arc: %d points, up to %.3f mm off (jitter 0.15 mm)", on_bottom, off_bottom, on_arc, off_arc);
    QCOMPARE(on_bottom, 2);  // its two corners: the edge is one straight segment
    QVERIFY(off_bottom < 0.3);
    QVERIFY(off_arc < 0.3);
    // Sparse: a point about every 5 mm of the 188 mm arc. Each one becomes a crease vertex of
    // the hull; kept to 2 % of the spacing, the wobble of the curve kept 57.
    QVERIFY2(on_arc <= 45, qPrintable(QString::number(on_arc)));
    // Fair: the turn between successive segments on the arc stays near the circle's own.
    for (size_t i = 1; i + 1 < points.size(); ++i) {
      if (points[i].y() < 61) continue;
      const Eigen::Vector2d a = points[i] - points[i - 1], b = points[i + 1] - points[i];
      const double turn = std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
      QVERIFY2(turn < 12 * M_PI / 180, qPrintable(QString("turn %1 deg at (%2, %3)").arg(turn * 180 / M_PI).arg(points[i].x()).arg(points[i].y())));
    }
    QVERIFY(diag.warnings.empty());
  }

  void straightEdgeBetweenRoundedCornersComesOutStraight() {
    // A bag's front: a 330 x 200 mm outline with corners rounded at 20 mm, traced with 0.15 mm
    // of jitter. Its 290 mm bottom meets the corners without a corner to end at; it still comes
    // out straight (the curve through it once bowed by 2.4 mm there and the fairing was refused).
    const double w = 165, h = 200, r = 20;
    const std::vector<Eigen::Vector2d> drawn = roundedRectangle(w, h, r);
    Sketch s = boxSketch(w, 40, h);
    s.view(View::Front).strokes[0].points = trace(drawn, true, 0.8, 0.15, 11);
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(diag.warnings.empty());
    // The straight part of the bottom: on the line within 0.25 mm and fair (the trace's wiggle,
    // left by smoothing alone, turns it by several degrees from one segment to the next).
    std::vector<Eigen::Vector2d> bottom;
    for (const Eigen::Vector2d& p : out.view(View::Front).strokes[0].points)
      if (std::abs(p.x()) < w - r - 6 && p.y() < h / 2) bottom.push_back(p);
    std::sort(bottom.begin(), bottom.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
    double off_bottom = 0, turn_max = 0;
    for (size_t i = 0; i < bottom.size(); ++i) {
      off_bottom = std::max(off_bottom, std::abs(bottom[i].y()));
      if (i == 0 || i + 1 == bottom.size()) continue;
      const Eigen::Vector2d a = bottom[i] - bottom[i - 1], b = bottom[i + 1] - bottom[i];
      turn_max = std::max(turn_max, std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b)) * 180 / M_PI);
    }
    qInfo("bottom: %zu points inside its straight part, up to %.3f mm off the line, turning up to %.2f deg", bottom.size(), off_bottom,
          turn_max);
    QVERIFY(off_bottom < 0.25);
    QVERIFY(turn_max < 1.0);
  }

  void aNoisyTraceIsFairedCloserRatherThanOnlySmoothed() {
    // A backpack's front, 300 x 420 mm with corners rounded at 40 mm, traced densely with 0.2 mm
    // of jitter: some of its 3,000 points lie 0.7 mm off the smoothed line, and fairing to its
    // usual tolerance on top of that moves them past 1 mm. Held closer to the smoothed trace, it
    // is still faired (a few dozen points, not the smoothing's hundreds) within 1 mm.
    Sketch s = boxSketch(150, 60, 420);
    s.view(View::Front).strokes[0].points = trace(roundedRectangle(150, 420, 40), true, 0.5, 0.2, 31);
    ConditioningReport report;
    Diagnostics diag;
    conditionSketch(s, report, diag);
    QVERIFY(diag.warnings.empty());
    const StrokeConditioning* e = entryFor(report, "f-sil");
    QVERIFY(e && e->smoothed);
    qInfo("%d points -> %d, moved up to %.3f mm", e->points_before, e->points_after, e->moved_mm);
    QVERIFY(e->moved_mm <= kMaxMove_mm);
    QVERIFY2(e->points_after <= 120, qPrintable(QString::number(e->points_after)));
  }

  void seamEndsThatStopShortAreSnappedOn_data() {
    QTest::addColumn<double>("gap");
    QTest::newRow("0.4 mm short") << 0.4;
    QTest::newRow("2.5 mm short, the pen lifted early") << 2.5;
    QTest::newRow("3.5 mm short, beyond reach") << 3.5;
  }
  void seamEndsThatStopShortAreSnappedOn() {
    // A seam traced down the front that stops short of the sole would leave the shaft a tube:
    // within kEndReach_mm it goes on to the sole; farther, it is a seam that stops short, and
    // stays. Its other end, drawn 0.5 mm on past the outline's top, is trimmed to it.
    QFETCH(double, gap);
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-sole", StrokeType::Border, {{-60, 0}, {60, 0}}, false));
    s.view(View::Front).strokes.push_back(makeStroke("f-seam", StrokeType::Seam, {{0, 60.5}, {0.3, 30}, {0, gap}}, false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const StrokeConditioning* e = entryFor(report, "f-seam");
    const auto& seam = out.view(View::Front).strokes.back().points;
    QVERIFY(e && e->trimmed);
    QVERIFY((seam.front() - Eigen::Vector2d(0.0049, 60)).norm() < 1e-3);  // where it crosses the top
    QVERIFY(std::abs(e->clipped_mm - 0.5) < 1e-3);
    QVERIFY(!entryFor(report, "f-sole"));  // already on the outline, bit for bit
    if (gap > kEndReach_mm) {
      QVERIFY(!e->ends_snapped);
      QCOMPARE(seam.back(), Eigen::Vector2d(0, gap));
      return;
    }
    QVERIFY(e->ends_snapped);
    QVERIFY(std::abs(e->moved_mm - gap) < 1e-9);
    QVERIFY(seam.back().isApprox(Eigen::Vector2d(0, 0)));
  }

  void smoothingThatWouldMoveTooFarIsNotMade() {
    // A square wave (2.5 mm each side, a 4 mm period) sampled every half millimetre, as a tablet
    // would trace it: smoothing would flatten it by more than 1 mm.
    Sketch s = boxSketch(60, 40, 60);
    std::vector<Eigen::Vector2d> zigzag;
    for (int k = 0; k <= 200; ++k) zigzag.push_back({-50.0 + 0.5 * k, 30 + ((k / 4) % 2 ? 2.5 : -2.5)});
    s.view(View::Front).strokes.push_back(makeStroke("f-zigzag", StrokeType::Seam, zigzag, false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(!entryFor(report, "f-zigzag"));
    QVERIFY(out.view(View::Front).strokes.back().points == zigzag);
    QCOMPARE(diag.warnings.size(), size_t(1));
    QCOMPARE(diag.warnings[0].code, Code::ConditioningSkipped);
    QCOMPARE(diag.warnings[0].stroke, std::string("f-zigzag"));
  }

  void aSampleTheTrembleThrewOffDoesNotStopTheSmoothing() {
    // A doctor bag traced with half a millimetre of jitter (from the corpus): of its front
    // outline's 1200 samples one lies 1.13 mm off the smoothed line, its neighbours within a
    // few tenths; the top view's likewise. Counted by itself, it had both outlines modelled as
    // traced, and the traces, crossing themselves, were refused.
    const Sketch drawn = loadRegression("doctor-bag-traced-jitter-tail.sfold");
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(withoutRepeatedPoints(drawn), report, diag);
    QVERIFY(diag.warnings.empty());
    for (const char* id : {"f-sil", "s-sil", "t-sil"}) {
      const StrokeConditioning* e = entryFor(report, id);
      QVERIFY2(e && e->smoothed, id);
      QVERIFY2(e->moved_mm <= kLevelBand_mm, qPrintable(QString::number(e->moved_mm)));  // its bottom levelled
    }
    Diagnostics checked;
    QVERIFY(validateSketch(out, checked));
  }

  void roundedApexIsNotMadeAPlateau_data() {
    QTest::addColumn<QString>("file");
    QTest::newRow("levelled") << "doctor-bag-traced-rounded-apex.sfold";
    QTest::newRow("snapped") << "doctor-bag-traced-apex-snapped.sfold";
    QTest::newRow("crown") << "dome-cap-traced-crown.sfold";
  }
  void roundedApexIsNotMadeAPlateau() {
    // Traced doctor bags (from the corpus): the side view comes to an apex at the top (turning
    // 38 degrees, under the corner threshold, so the smoothing rounds it), the front's top is a
    // gentle crown. The rounded tip was levelled as a run, or its second point, within a quarter
    // millimetre of the front's extent, was snapped onto it: a plateau 2-4 mm across, on which
    // the opening along the front's top could lie anywhere, and 1-3 mm of the side outline's
    // top was not met (99.6-99.9 % coverage). A traced dome cap's crown (radius about 150 mm in
    // the side view) is nearly level for 20 mm, longer than any rounded tip, but turns down into
    // no side within 20 mm past either end: levelled, it was a plateau, and a gore seam drawn
    // from the top of the front view started 13 mm down its side. The tip keeps one point at
    // the extent.
    QFETCH(QString, file);
    const Sketch drawn = loadRegression(file.toStdString());
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(withoutRepeatedPoints(drawn), report, diag);
    const std::vector<Eigen::Vector2d>& side = out.view(View::Side).strokes[0].points;
    double hi = -1e300;
    for (const Eigen::Vector2d& p : side) hi = std::max(hi, p.y());
    int at = 0;
    for (const Eigen::Vector2d& p : side) at += hi - p.y() <= kCoverageTolerance_mm;
    QCOMPARE(at, 1);
    double front_hi = -1e300;
    for (const Eigen::Vector2d& p : out.view(View::Front).strokes[0].points) front_hi = std::max(front_hi, p.y());
    QCOMPARE(hi, front_hi);  // the views still agree on the extent
    const PipelineResult r = runPipeline(drawn, {});
    QVERIFY(r.ok);
    QVERIFY2(r.constraints.silhouette_coverage >= 1 - 1e-9, qPrintable(QString::number(r.constraints.silhouette_coverage)));
  }

  void aTipPointAlmostOnTheOtherViewsLevelTopGoesOntoIt() {
    // A traced clutch (from the corpus): the side view's tip is two points 5.8 mm apart, one at
    // the front's level top (the zip), the other 0.04 mm under it. Kept there (a tip too short
    // to be levelled), that point left the hull a face 0.04 mm thin under the zip, which the
    // mesher could not mesh (tessellation-failed). It goes onto the level.
    const Sketch drawn = loadRegression("clutch-traced-tip-under-zip.sfold");
    ConditioningReport report;
    const Sketch out = conditioned(drawn, report);
    double top = -1e300;
    for (const Eigen::Vector2d& p : out.view(View::Front).strokes[0].points) top = std::max(top, p.y());
    for (const Eigen::Vector2d& p : out.view(View::Side).strokes[0].points)
      QVERIFY2(p.y() == top || top - p.y() > 0.05, qPrintable(QString("(%1, %2) is %3 mm under the top").arg(p.x()).arg(p.y()).arg(top - p.y())));
    verifyModelled(drawn);
  }

  void aDesignedOutlineBarelyOffTheCommonExtentGoesOntoIt() {
    // A generated tote (from the second held-aside corpus), drawn, not traced: its side view's
    // bottom corners are bevelled 0.11 mm, so the side outline reached the front's bottom only
    // between them, and the hull had a strip 0.11 mm thin all along its bottom, on which the
    // mesher failed (tessellation-failed). The bevels' upper points go onto the extent; the
    // designed examples' other heights stay as drawn (designedSketchesAreLeftAsTheyAre).
    const Sketch drawn = loadRegression("tote-side-bevelled-0.1mm.sfold");
    ConditioningReport report;
    const Sketch out = conditioned(drawn, report);
    const StrokeConditioning* e = entryFor(report, "s-sil");
    QVERIFY(e && e->vertices_snapped);
    for (const Eigen::Vector2d& p : out.view(View::Side).strokes[0].points) QVERIFY(p.y() == 0 || p.y() > 1);
    verifyModelled(drawn);
  }

  void aWobbleBetweenTwoLevelRunsIsLevelledWithThem() {
    // A traced backpack (from the second held-aside corpus): the side view's bottom rises
    // 0.5 mm over 30 mm between two level runs, more steeply than a level run's segments, so it
    // was levelled as two runs with the wobble between. The front's bottom opening, along the
    // level, then trimmed the hull in two patches: two holes, a panel that is not a disk
    // (panel-not-disk). The whole bottom goes onto the level.
    const Sketch drawn = loadRegression("backpack-traced-bottom-wobble.sfold");
    ConditioningReport report;
    const Sketch out = conditioned(drawn, report);
    const std::vector<Eigen::Vector2d>& side = out.view(View::Side).strokes[0].points;
    double lo = 1e300;
    for (const Eigen::Vector2d& p : side) lo = std::min(lo, p.y());
    std::vector<double> ends;  // along the bottom: one run, its inner points dropped
    for (const Eigen::Vector2d& p : side)
      if (p.y() == lo) ends.push_back(p.x());
    QCOMPARE(ends.size(), size_t(2));
    for (const Eigen::Vector2d& p : side)
      if (p.x() > std::min(ends[0], ends[1]) && p.x() < std::max(ends[0], ends[1]))
        QVERIFY2(p.y() - lo > kMaxMove_mm, qPrintable(QString("(%1, %2) is %3 mm over the bottom").arg(p.x()).arg(p.y()).arg(p.y() - lo)));
    verifyModelled(drawn);
  }

  void anOutlinePointBarelyOffALevelPairGoesOntoIt() {
    // A traced bucket bag (from the corpus): its side outline had a point 0.005 mm under the
    // height of the bottom seam drawn level in front and side, and the mesher, refining between
    // the seam and that point, gave up (tessellation-failed). The point goes onto the seam's
    // height.
    const Sketch drawn = loadRegression("bucket-bag-traced-point-under-seam.sfold");
    ConditioningReport report;
    const Sketch out = conditioned(drawn, report);
    const StrokeRef seam = *findStroke(out, "s-bottom-seam");
    const double level = out.view(seam.view).strokes[static_cast<size_t>(seam.stroke)].points[0].y();
    for (const Eigen::Vector2d& p : out.view(View::Side).strokes[0].points)
      QVERIFY2(p.y() == level || std::abs(p.y() - level) > 0.25, qPrintable(QString("(%1, %2) is %3 mm off the seam").arg(p.x()).arg(p.y()).arg(p.y() - level)));
    verifyModelled(drawn);
  }

  void aBottomRunAboveALowCornerPointIsLevelledOntoTheExtent() {
    // A traced backpack (from the corpus): the side view's faired bottom lies 0.6 mm above its
    // lowest point, the foot of a rounded corner, which is the extent both views share. Only
    // runs through a point within a quarter millimetre of the extent were levelled, so the side's
    // bottom stayed above the front's, along which the bottom opening is drawn: the hull's
    // bottom lay above the border, nothing was trimmed, and the closed panel could not be
    // flattened. The bottom run goes onto the extent, and the border opens the model.
    const Sketch drawn = loadRegression("backpack-traced-bottom-above-corner.sfold");
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(withoutRepeatedPoints(drawn), report, diag);
    const StrokeConditioning* e = entryFor(report, "s-sil");
    QVERIFY(e && e->levelled && e->moved_mm <= kMaxMove_mm);
    double lo = 1e300, front_lo = 1e300;
    for (const Eigen::Vector2d& p : out.view(View::Side).strokes[0].points) lo = std::min(lo, p.y());
    for (const Eigen::Vector2d& p : out.view(View::Front).strokes[0].points) front_lo = std::min(front_lo, p.y());
    QCOMPARE(lo, front_lo);
    double bottom = 0;  // the length of the side's outline at the extent
    const auto& side = out.view(View::Side).strokes[0].points;
    for (size_t i = 0; i < side.size(); ++i)
      if (side[i].y() == lo && side[(i + 1) % side.size()].y() == lo) bottom += (side[(i + 1) % side.size()] - side[i]).norm();
    QVERIFY2(bottom > 100, qPrintable(QString::number(bottom)));
    Diagnostics hull_diag;
    const HullResult hull = buildVisualHull(out, HullOptions{}, hull_diag);
    QVERIFY(hull.ok);
    QVERIFY2(hull.stats.removed_faces > 0, "the bottom border trims nothing");
  }

  void goresDrawnToATracedCrownMeetThere_data() {
    QTest::addColumn<QString>("traced_file");
    QTest::addColumn<QString>("drawn_file");
    QTest::newRow("apex beside the gore") << "dome-cap-traced-gores-meet.sfold" << "dome-cap-drawn-gores-meet.sfold";
    QTest::newRow("tip snapped flat") << "dome-cap-traced-flat-tip.sfold" << "dome-cap-drawn-flat-tip.sfold";
  }
  void goresDrawnToATracedCrownMeetThere() {
    // Dome caps from the corpus, drawn and traced: gores drawn from the top of the front and
    // the side views, at x = 0 and y = 0, meet at the crown and cut the cap in two. Traced, each
    // view's apex lay a few millimetres beside its gore, the crown there, and the gores started
    // down its sides and missed each other: one panel, and the front gore 11 mm short. In the
    // second, the front's tip is two points 8 mm apart at the apex height (its second point
    // snapped there), a ridge the side gore ended at one end of. Each tip becomes one point at
    // its gore's end, and the traced cap gives the drawn one's panels and seams within 1 mm.
    QFETCH(QString, traced_file);
    QFETCH(QString, drawn_file);
    const Sketch traced = loadRegression(traced_file.toStdString());
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(withoutRepeatedPoints(traced), report, diag);
    for (View v : {View::Front, View::Side}) {
      const auto& strokes = out.view(v).strokes;
      const Stroke& outline = strokes[0];
      const Stroke* gore = nullptr;
      for (const Stroke& st : strokes)
        if (st.type == StrokeType::Seam) gore = &st;
      QVERIFY(gore);
      const Eigen::Vector2d* top = &outline.points[0];
      for (const Eigen::Vector2d& p : outline.points)
        if (p.y() > top->y()) top = &p;
      QCOMPARE(gore->points.front(), *top);  // the gore ends at the apex
      const StrokeConditioning* e = entryFor(report, outline.id);
      QVERIFY(e && e->apex_moved && e->moved_mm <= kMaxMove_mm);
    }
    const PipelineResult t = runPipeline(traced, {}), d = runPipeline(loadRegression(drawn_file.toStdString()), {});
    QVERIFY(t.ok && d.ok);
    QCOMPARE(d.unfolding.patterns.size(), size_t(2));
    QCOMPARE(t.unfolding.patterns.size(), d.unfolding.patterns.size());
    QCOMPARE(t.unfolding.seams.size(), d.unfolding.seams.size());
    for (size_t k = 0; k < d.unfolding.seams.size(); ++k) {
      const SeamFigures &ts = t.unfolding.seams[k], &ds = d.unfolding.seams[k];
      QCOMPARE(ts.id, ds.id);
      QVERIFY2(std::abs(ts.length_3d_mm - ds.length_3d_mm) <= 1,
               qPrintable(QString("%1: %2 mm traced, %3 drawn").arg(ds.id.c_str()).arg(ts.length_3d_mm).arg(ds.length_3d_mm)));
    }
  }

  void aShortFlatTopBetweenCornersIsLevelled() {
    // A traced clutch (from the corpus): the side view's top is 8 mm across between two corners,
    // and its fairing left one corner 0.6 mm lower, steeper than a level run's 3 degrees. The
    // front's top, along which the zip is drawn, is level at the extent, so the hull's top met it
    // only at the side's higher corner and the zip opened nothing: a closed panel. The stretch
    // between the corners goes onto the extent, and the zip opens the bag along its length.
    const Sketch drawn = loadRegression("clutch-traced-short-flat-top.sfold");
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(withoutRepeatedPoints(drawn), report, diag);
    const auto& side = out.view(View::Side).strokes[0].points;
    double hi = -1e300;
    for (const Eigen::Vector2d& p : side) hi = std::max(hi, p.y());
    int at = 0;
    for (const Eigen::Vector2d& p : side) {
      QVERIFY2(p.y() == hi || hi - p.y() > kMaxMove_mm, qPrintable(QString("a point %1 mm below the top").arg(hi - p.y())));
      at += p.y() == hi;
    }
    QCOMPARE(at, 2);  // the two corners
    const PipelineResult r = runPipeline(drawn, {});
    QVERIFY(r.ok);
    QVERIFY(r.diag.errors.empty());
    QCOMPARE(r.unfolding.patterns.size(), size_t(1));
    QCOMPARE(r.constraints.silhouette_coverage, 1.0);
  }

  void nearlyAgreeingViewsAgreeExactly() {
    // The side view drawn 0.6 mm taller than the front: which one is off is not known, so both
    // go to the height halfway, each moved 0.3 mm.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Side).strokes[0].points = rectangle(-40, 0, 40, 60.6);
    Diagnostics before;
    QVERIFY(validateSketch(s, before));
    QVERIFY(!before.warnings.empty());  // views-disagree
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    for (const char* id : {"f-sil", "s-sil"}) {
      const StrokeConditioning* e = entryFor(report, id);
      QVERIFY2(e && e->extent_snapped, id);
      QVERIFY(std::abs(e->moved_mm - 0.3) < 1e-9);
    }
    double his[2];
    for (View v : {View::Front, View::Side}) {
      double lo, hi;
      QVERIFY(silhouetteExtent(out, v, 2, lo, hi));
      QCOMPARE(lo, 0.0);
      QVERIFY(std::abs(hi - 60.3) < 1e-12);
      his[v == View::Side] = hi;
    }
    QVERIFY(his[0] == his[1]);  // bit for bit: later steps compare the views' levels exactly
    Diagnostics after;
    QVERIFY(validateSketch(out, after));
    QVERIFY(after.warnings.empty());
  }

  void viewsFarApartMeetHalfwayWithinTheMove() {
    // A 200 mm tall bag whose side view was traced 1.6 mm taller than its front (within the 1 %
    // the views may disagree): both go to the height halfway, each moved 0.8 mm; the model can
    // then meet both outlines.
    Sketch s = boxSketch(60, 40, 200);
    s.view(View::Side).strokes[0].points = rectangle(-40, 0, 40, 201.6);
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(diag.warnings.empty());
    for (const char* id : {"f-sil", "s-sil"}) {
      const StrokeConditioning* e = entryFor(report, id);
      QVERIFY2(e && e->extent_snapped, id);
      QVERIFY(std::abs(e->moved_mm - 0.8) < 1e-9);
    }
    for (View v : {View::Front, View::Side}) {
      double lo, hi;
      QVERIFY(silhouetteExtent(out, v, 2, lo, hi));
      QCOMPARE(lo, 0.0);
      QCOMPARE(hi, 200.8);
    }
    Diagnostics after;
    QVERIFY(validateSketch(out, after));
    QVERIFY(after.warnings.empty());
    // A 300 mm bag 2.4 mm apart: even halfway is 1.2 mm, so it is left as drawn, and the
    // warning names the stroke.
    Sketch tall = boxSketch(60, 40, 300);
    tall.view(View::Side).strokes[0].points = rectangle(-40, 0, 40, 302.4);
    ConditioningReport far_report;
    Diagnostics far;
    const Sketch left = conditionSketch(tall, far_report, far);
    for (View v : {View::Front, View::Side}) QVERIFY(left.view(v).strokes[0].points == tall.view(v).strokes[0].points);
    QCOMPARE(far.warnings.size(), size_t(1));
    QCOMPARE(far.warnings[0].code, Code::ConditioningSkipped);
    QVERIFY(!far.warnings[0].stroke.empty());
    QVERIFY(far.warnings[0].message.find("'" + far.warnings[0].stroke + "'") != std::string::npos);
  }

  void borderTracedAlongTheOutlineBecomesIt() {
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, trace({{-60, 60.3}, {60, 59.8}}, false, 0.8, 0.15, 3), false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const StrokeConditioning* e = entryFor(report, "f-top");
    QVERIFY(e && e->onto_outline);
    QVERIFY(e->moved_mm <= kMaxMove_mm);
    const Stroke& sil = out.view(View::Front).strokes[0];
    for (const Eigen::Vector2d& p : out.view(View::Front).strokes.back().points)
      QVERIFY2(distanceToPolyline(sil.points, true, p) < 1e-9, qPrintable(QString("%1 %2").arg(p.x()).arg(p.y())));
  }
  void borderTracedJustOutsideAndOnPastTheCornersBecomesTheRun() {
    // A top opening traced 0.4 mm outside the outline's top edge, drawn on 3 mm past both
    // corners: it never meets the silhouette (it was refused as lying entirely outside it), and
    // its ends leave the outline's band. Its ends are trimmed and it is the top edge.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, trace({{-63, 60.4}, {63, 60.4}}, false, 0.8, 0.1, 7), false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const StrokeConditioning* e = entryFor(report, "f-top");
    QVERIFY(e && e->onto_outline);
    QVERIFY2(e->clipped_mm > 4, qPrintable(QString::number(e->clipped_mm)));
    const auto& top = out.view(View::Front).strokes.back().points;
    for (const Eigen::Vector2d& p : top) QVERIFY2(std::abs(p.y() - 60) < 1e-9 && std::abs(p.x()) <= 60 + 1e-9, qPrintable(QString("%1 %2").arg(p.x()).arg(p.y())));
    QVERIFY2(PolylineArclength(top, false).total() > 118, qPrintable(QString::number(PolylineArclength(top, false).total())));
    QVERIFY(validateSketch(out, diag));
    // One point of it 1.8 mm out of the band, in its middle: it is not cut down to the half on
    // one side of that point (it stays as drawn).
    Sketch spiked = boxSketch(60, 40, 60);
    std::vector<Eigen::Vector2d> drawn{{-63, 60.4}, {-30, 60.4}, {0, 61.8}, {30, 60.4}, {63, 60.4}};
    spiked.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, drawn, false));
    const Sketch kept = conditionSketch(spiked, report, diag);
    QVERIFY(kept.view(View::Front).strokes.back().points == drawn);
  }

  void seamTracedAlongTheOutlineBecomesItsRun() {
    // A U traced a few tenths inside and outside the front outline's sides and bottom is that
    // run, point for point; a closed seam traced round a circular side outline is the outline.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(
        makeStroke("f-u", StrokeType::Seam, trace({{-60.3, 60}, {-59.7, 0.3}, {60.4, -0.2}, {59.8, 60}}, false, 0.8, 0.15, 5), false));
    std::vector<Eigen::Vector2d> circle, round;
    for (int k = 0; k < 72; ++k) {
      const Eigen::Vector2d d(std::cos(2 * M_PI * k / 72), std::sin(2 * M_PI * k / 72));
      circle.push_back(Eigen::Vector2d(0, 30) + 30 * d);
      round.push_back(Eigen::Vector2d(0, 30) + (30 + 0.4 * std::sin(5.0 * k)) * d);
    }
    s.view(View::Side).strokes[0].points = circle;
    s.view(View::Side).strokes.push_back(makeStroke("s-ends", StrokeType::Seam, round, true));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    for (const char* id : {"f-u", "s-ends"}) {
      const StrokeConditioning* e = entryFor(report, id);
      QVERIFY2(e && e->onto_outline && e->moved_mm <= kMaxMove_mm, id);
    }
    const Stroke& u = strokeAt(out, *findStroke(out, "f-u"));
    for (const Eigen::Vector2d& p : u.points) QVERIFY(distanceToPolyline(out.view(View::Front).strokes[0].points, true, p) < 1e-9);
    QVERIFY(u.points.front().isApprox(Eigen::Vector2d(-60, 60)) && u.points.back().isApprox(Eigen::Vector2d(60, 60)));
    QVERIFY2(std::abs(PolylineArclength(u.points, false).total() - 240) < 1e-9, "down, across the bottom and up: 240 mm");
    const Stroke& ends = strokeAt(out, *findStroke(out, "s-ends"));
    QVERIFY(ends.closed);
    QVERIFY(ends.points == out.view(View::Side).strokes[0].points);
  }

  void borderStoppingShortOfTheOutlinesCornerReachesIt_data() {
    QTest::addColumn<double>("gap");
    QTest::newRow("0.3 mm short") << 0.3;
    QTest::newRow("2.5 mm short, the pen lifted early") << 2.5;
  }
  void borderStoppingShortOfTheOutlinesCornerReachesIt() {
    // A rim drawn along the top of the outlines that stops short of their corners in both views
    // (within kEndReach_mm): the opening runs the outline's whole top segment, so the ends go on
    // to the corners (left there, the model's rim lay past each end of the stroke).
    QFETCH(double, gap);
    Sketch s = boxSketch(60, 40, 60);
    addFrontSidePair(s, StrokeType::Border, "top", {{-60 + gap, 60}, {60 - gap, 60}}, {{-40 + gap, 60}, {40 - gap, 60}});
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    for (const char* id : {"f-top", "s-top"}) {
      const StrokeConditioning* e = entryFor(report, id);
      QVERIFY2(e && e->onto_outline, id);
      QVERIFY(std::abs(e->moved_mm - gap) < 1e-9);
    }
    QCOMPARE(strokeAt(out, *findStroke(out, "f-top")).points.front().x(), -60.0);
    QCOMPARE(strokeAt(out, *findStroke(out, "s-top")).points.back().x(), 40.0);
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    QVERIFY2(r.constraints.feature_max_dev_mm <= 1e-6, qPrintable(QString::number(r.constraints.feature_max_dev_mm)));
  }

  void borderDrawnOnPastARoundedCornerEndsWhereTheOutlineDoes() {
    // The front outline's top corners are rounded (radius 15 mm, a point every 10 degrees, the
    // first 0.23 mm under the top line) and the opening is a straight line across the top drawn
    // 20 mm past the outline at both ends. The border becomes the top segment, tangent point to
    // tangent point: the rim lies on it and at the side view's top (left as drawn, the corner's
    // first facets were opened too, and the rim's ends sank 0.23 mm below both outlines).
    Sketch s = boxSketch(60, 40, 60);
    std::vector<Eigen::Vector2d> front{{-60, 0}, {60, 0}};
    for (int deg = 0; deg <= 90; deg += 10) front.emplace_back(45 + 15 * std::cos(deg * M_PI / 180), 45 + 15 * std::sin(deg * M_PI / 180));
    for (int deg = 90; deg <= 180; deg += 10) front.emplace_back(-45 + 15 * std::cos(deg * M_PI / 180), 45 + 15 * std::sin(deg * M_PI / 180));
    s.view(View::Front).strokes[0].points = front;
    s.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, {{-80, 60}, {80, 60}}, false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const StrokeConditioning* e = entryFor(report, "f-top");
    QVERIFY(e && e->onto_outline);
    QVERIFY(e->moved_mm <= 1e-9);
    QVERIFY(std::abs(e->clipped_mm - 70) < 1e-9);
    const auto& top = strokeAt(out, *findStroke(out, "f-top")).points;
    QCOMPARE(top.size(), size_t(2));
    QVERIFY((top.front() - Eigen::Vector2d(-45, 60)).norm() < 1e-9 && (top.back() - Eigen::Vector2d(45, 60)).norm() < 1e-9);
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    QVERIFY2(r.constraints.feature_max_dev_mm <= 1e-6, qPrintable(QString::number(r.constraints.feature_max_dev_mm)));
    QVERIFY2(r.constraints.silhouette_coverage >= 1 - 1e-9, qPrintable(QString::number(r.constraints.silhouette_coverage)));
  }

  void borderDrawnOnPastWhereTheCornersBeginEndsThere_data() {
    QTest::addColumn<double>("height");
    QTest::addColumn<bool>("traced");
    QTest::newRow("along the bottom") << 0.0 << false;
    QTest::newRow("traced 0.3 mm above it") << 0.3 << true;
    QTest::newRow("designed 0.3 mm above it") << 0.3 << false;
  }
  void borderDrawnOnPastWhereTheCornersBeginEndsThere() {
    // A backpack's bottom opening drawn straight along the bottom and 4.5 mm on past where the
    // 20 mm corners begin. Along the bottom, 0.5 mm under the corners there: followed all along,
    // it took the corners' first facets with it, and the open bottom's rim along the sides sat
    // 0.45 mm up, above the side view's bottom (which the model then did not cover). Traced
    // 0.3 mm above (where conditioning levelled a traced bottom lower): it left the silhouette
    // 3.5 mm past where the corners begin, and the rim across the bag's ends sat 0.3 mm up (a
    // traced backpack's side view was met along 87 % of its length). Both end where the corners
    // begin. Designed 0.3 mm above, it is where it was meant to be: it ends up the corners.
    QFETCH(double, height);
    QFETCH(bool, traced);
    const double w = 150, h = 420, r = 20;
    Sketch s = boxSketch(w, 60, h);
    s.view(View::Front).strokes[0].points = roundedRectangle(w, h, r);
    const std::vector<Eigen::Vector2d> drawn{{-(w - r) - 4.5, height}, {w - r + 4.5, height}};
    s.view(View::Front).strokes.push_back(makeStroke("f-bottom", StrokeType::Border, traced ? trace(drawn, false, 0.8, 0.02, 41) : drawn, false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(diag.warnings.empty());
    const std::vector<Eigen::Vector2d>& border = out.view(View::Front).strokes[1].points;
    const StrokeConditioning* e = entryFor(report, "f-bottom");
    QVERIFY(e && e->onto_outline);
    QVERIFY2(e->moved_mm >= height - 0.1 && e->moved_mm <= kOntoOutline_mm, qPrintable(QString::number(e->moved_mm)));
    if (height > 0 && !traced) {
      QVERIFY(border.front().x() < -(w - r) - 3 && border.back().x() > w - r + 3);
      QVERIFY(border.front().y() > height - 0.1 && border.back().y() > height - 0.1);  // up the corners
      return;
    }
    for (const Eigen::Vector2d& p : border) QVERIFY2(std::abs(p.y()) <= 1e-9, qPrintable(QString("(%1, %2)").arg(p.x()).arg(p.y())));
    QVERIFY(std::abs(border.front().x() + (w - r)) <= 1e-6 && std::abs(border.back().x() - (w - r)) <= 1e-6);
    QVERIFY2(std::abs(e->clipped_mm - 9) < 0.1, qPrintable(QString::number(e->clipped_mm)));
  }

  void borderTracedBesideTheOutlineBecomesItsWholeRun_data() {
    QTest::addColumn<double>("below");
    QTest::newRow("0.3 mm outside") << 0.3;
    QTest::newRow("1.2 mm inside") << -1.2;
  }
  void borderTracedBesideTheOutlineBecomesItsWholeRun() {
    // A straight sole beside the outline's bottom (within kOntoOutline_mm), drawn 10 mm past it
    // at both ends and dipping onto the outline only over its last 5 mm: it is the bottom run,
    // whichever side of the outline it is on, not the 5 mm where it touches; its overshooting
    // ends are trimmed.
    QFETCH(double, below);
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-sole", StrokeType::Border, {{-70, -below}, {50, -below}, {55, 0.2}, {70, 0.2}}, false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const StrokeConditioning* e = entryFor(report, "f-sole");
    QVERIFY(e && e->onto_outline);
    QVERIFY(e->moved_mm <= kOntoOutline_mm);
    const std::vector<Eigen::Vector2d> bottom{{-60, 0}, {60, 0}};
    QVERIFY(strokeAt(out, *findStroke(out, "f-sole")).points == bottom);
  }

  void borderWhoseOutlineBulgesAwayIsLeftAsDrawn() {
    // The outline's top has a 2 mm bump the straight border cuts across (every point of the
    // border within kOntoOutline_mm of the outline): following the outline would move it 2 mm
    // there, so it stays as drawn, and a warning names it.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes[0].points = {{-60, 0}, {60, 0}, {60, 60}, {1, 60}, {0, 62}, {-1, 60}, {-60, 60}};
    s.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, {{-60, 60}, {60, 60}}, false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(!entryFor(report, "f-top"));
    QVERIFY(strokeAt(out, *findStroke(out, "f-top")).points == s.view(View::Front).strokes.back().points);
    QCOMPARE(diag.warnings.size(), size_t(1));
    QCOMPARE(diag.warnings[0].code, Code::ConditioningSkipped);
    QCOMPARE(diag.warnings[0].stroke, std::string("f-top"));
  }

  void tracedRunAlongTheSharedExtentIsLevelledOntoIt() {
    // A clutch traced with 0.15 mm of jitter: the front's bottom is straight, the side view's
    // comes to a V. The faired front bottom wobbles a tenth or two about the V's apex height, so
    // the hull's bottom was the front's face along a strip a hundredth of a millimetre wide.
    Sketch s;
    s.view(View::Front).present = s.view(View::Side).present = true;
    s.view(View::Front).strokes.push_back(
        makeStroke("f-sil", StrokeType::Silhouette, trace({{-110, 0}, {110, 0}, {110, 130}, {-110, 130}}, true, 0.8, 0.15, 21), true));
    s.view(View::Side).strokes.push_back(
        makeStroke("s-sil", StrokeType::Silhouette, trace({{0, 0}, {15, 20}, {15, 130}, {-15, 130}, {-15, 20}}, true, 0.8, 0.15, 22), true));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(diag.warnings.empty());
    const std::vector<Eigen::Vector2d>& front = out.view(View::Front).strokes[0].points;
    double lo = 1e300, side_lo = 1e300;
    for (const Eigen::Vector2d& p : front) lo = std::min(lo, p.y());
    for (const Eigen::Vector2d& p : out.view(View::Side).strokes[0].points) side_lo = std::min(side_lo, p.y());
    QCOMPARE(lo, side_lo);  // the views agree on the extent (snapExtents)
    int at = 0;
    for (const Eigen::Vector2d& p : front) {
      QVERIFY2(p.y() == lo || p.y() - lo > 0.25, qPrintable(QString("a point %1 mm above the bottom").arg(p.y() - lo)));
      at += p.y() == lo;
    }
    QCOMPARE(at, 2);  // the bottom run is one segment, its inner points dropped
    const StrokeConditioning* e = entryFor(report, "f-sil");
    QVERIFY(e && e->levelled && e->moved_mm <= kMaxMove_mm);
  }

  void tracedEdgeLevelButForItsCornersIsLevelledWhole() {
    // A tote traced with its top a third of a millimetre higher in the middle than at the
    // corners, and the side view's top level: the front's extent is the middle's height, the
    // side's top goes there (snapExtents), and so must the front's whole top, corners included.
    // Levelled only where within a quarter millimetre of the extent, the front's top stayed a
    // shallow roof, and the model met the side's top only at its ridge (87 % coverage).
    Sketch s;
    s.view(View::Front).present = s.view(View::Side).present = true;
    s.view(View::Front).strokes.push_back(
        makeStroke("f-sil", StrokeType::Silhouette, trace({{-110, 0}, {110, 0}, {110, 130}, {0, 130.35}, {-110, 130}}, true, 0.8, 0.03, 23), true));
    s.view(View::Side).strokes.push_back(
        makeStroke("s-sil", StrokeType::Silhouette, trace({{-30, 0}, {30, 0}, {30, 130}, {-30, 130}}, true, 0.8, 0.03, 24), true));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(diag.warnings.empty());
    const std::vector<Eigen::Vector2d>& front = out.view(View::Front).strokes[0].points;
    double hi = -1e300;
    for (const Eigen::Vector2d& p : front) hi = std::max(hi, p.y());
    int at = 0;
    for (const Eigen::Vector2d& p : front) {
      if (hi - p.y() > kMaxMove_mm) continue;  // the sides
      QVERIFY2(p.y() == hi, qPrintable(QString("a point %1 mm below the top").arg(hi - p.y())));
      ++at;
    }
    QCOMPARE(at, 2);  // the corners, the run between them one segment
    const StrokeConditioning* e = entryFor(report, "f-sil");
    QVERIFY(e && e->levelled && e->moved_mm <= kMaxMove_mm);
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    QVERIFY2(r.constraints.silhouette_coverage >= 1 - 1e-9, qPrintable(QString::number(r.constraints.silhouette_coverage)));
  }

  void levelPairTracedApartIsLevelledAndTheModelLiesOnBoth() {
    // A band around a box traced in the front and the side views, 0.4 mm apart and trembling:
    // both go to one height, and the model's rim lies on both strokes (without levelling the two
    // extrusions cut the walls at different heights, 0.4 mm off one of them).
    Sketch s = boxSketch(60, 40, 60);
    addFrontSidePair(s, StrokeType::Border, "band", trace({{-66, 40.3}, {66, 40.3}}, false, 0.8, 0.1, 5),
                     trace({{-46, 39.9}, {46, 39.9}}, false, 0.8, 0.1, 6));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    double level = 0;
    for (const char* id : {"f-band", "s-band"}) {
      const StrokeConditioning* e = entryFor(report, id);
      QVERIFY2(e && e->levelled, id);
      QVERIFY(e->moved_mm <= kMaxMove_mm);
      for (const Eigen::Vector2d& p : strokeAt(out, *findStroke(out, id)).points) {
        if (level == 0) level = p.y();
        QCOMPARE(p.y(), level);
      }
    }
    QVERIFY(std::abs(level - 40.1) < 0.4);
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    QVERIFY2(r.constraints.feature_max_dev_mm <= 1e-6, qPrintable(QString::number(r.constraints.feature_max_dev_mm)));
  }

  void rimPairLevelsTheOutlinesItRunsAlong() {
    // An open box whose front and side outlines were traced with their tops a few tenths off
    // level and apart, and its rim drawn along them in both views: rim and the outlines' top
    // runs go to one height, and the model's rim lies on both strokes.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes[0].points = {{-60, 0}, {60, 0}, {60, 60.3}, {20, 60.1}, {-20, 60.35}, {-60, 60.2}};
    s.view(View::Side).strokes[0].points = {{-40, 0}, {40, 0}, {40, 59.8}, {0, 59.95}, {-40, 59.85}};
    addFrontSidePair(s, StrokeType::Border, "top", {{-60, 60.2}, {-20, 60.35}, {20, 60.1}, {60, 60.3}},
                     {{-40, 59.85}, {0, 59.95}, {40, 59.8}});
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    for (const char* id : {"f-top", "s-top", "f-sil", "s-sil"}) {
      const StrokeConditioning* e = entryFor(report, id);
      QVERIFY2(e && e->levelled && e->moved_mm <= kMaxMove_mm, id);
    }
    const double level = strokeAt(out, *findStroke(out, "f-top")).points.front().y();
    for (const char* id : {"f-top", "s-top", "f-sil", "s-sil"})
      for (const Eigen::Vector2d& p : strokeAt(out, *findStroke(out, id)).points)
        if (p.y() > 1) QVERIFY2(p.y() == level, qPrintable(QString("%1: %2 against %3").arg(id).arg(p.y()).arg(level)));
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    QVERIFY2(r.constraints.feature_max_dev_mm <= 1e-6, qPrintable(QString::number(r.constraints.feature_max_dev_mm)));
  }

  void levelPairOverASlopingOutlineStaysLevel() {
    // A pouch's opening drawn level in both views, over a front outline whose top slopes 1.2 mm
    // across the width (every point within kOntoOutline_mm of the opening) and a side outline
    // 0.3 mm above it: made the outlines' runs, the pair would part, so it stays at its height.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes[0].points = {{-60, 0}, {60, 0}, {60, 60}, {-60, 58.8}};
    addFrontSidePair(s, StrokeType::Border, "top", {{-60, 59.7}, {60, 59.7}}, {{-40, 59.7}, {40, 59.7}});
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    for (const char* id : {"f-top", "s-top"})
      for (const Eigen::Vector2d& p : strokeAt(out, *findStroke(out, id)).points) QVERIFY2(p.y() == 59.7, id);
  }

  void borderTracedOutsideAndPastTheCornerEndsOnIt() {
    // A top traced 0.3 mm outside the outline, dipping 0.2 mm into it only between x = -56 and
    // 56, its ends 0.9 mm past the corners: cut where it enters the silhouette, 3.6 mm short of
    // the corners, its ends still reach the corners the drawn ends aimed at (left there, a flap
    // messenger's gusset seam, ending at the corner, cut nothing).
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke(
        "f-top", StrokeType::Border, {{-60.9, 60.3}, {-57, 60.3}, {-56, 59.8}, {56, 59.8}, {57, 60.3}, {60.9, 60.3}}, false));
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    const std::vector<Eigen::Vector2d> top{{-60, 60}, {60, 60}};
    QVERIFY(strokeAt(out, *findStroke(out, "f-top")).points == top);
  }

  void pairDrawnAtTwoHeightsIsLeftAsDrawn() {
    // 3 mm apart is a disagreement for the designer to settle, not a tremble.
    Sketch s = boxSketch(60, 40, 60);
    addFrontSidePair(s, StrokeType::Border, "band", {{-66, 41.5}, {66, 41.5}},
                     {{-46, 38.5}, {46, 38.5}});
    ConditioningReport report;
    Diagnostics diag;
    const Sketch out = conditionSketch(s, report, diag);
    QVERIFY(!entryFor(report, "f-band") && !entryFor(report, "s-band"));
    QCOMPARE(strokeAt(out, *findStroke(out, "s-band")).points.front().y(), 38.5);
  }
};

QTEST_GUILESS_MAIN(TestConditioning)
#include "test_conditioning.moc"
