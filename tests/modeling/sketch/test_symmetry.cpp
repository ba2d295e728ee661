// `symmetry: x` in the sketch: outlines made exactly symmetric (points beside the axis left out),
// features drawn on both sides or drawn symmetric made exact mirror images rather than copied a
// hair's breadth beside themselves, every feature knowing its mirror stroke; and the model of
// such a sketch symmetric to 1e-6 mm.
#include "mesh/mirror_symmetry.h"
#include "pipeline/pipeline.h"
#include "sketch/conditioning.h"
#include "sketch/outline.h"
#include "sketch/symmetry.h"
#include "support/examples.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

namespace {

Sketch modelled(Sketch drawn) {
  drawn.symmetry = Symmetry::X;
  ConditioningReport report;
  Diagnostics diag;
  return conditionSketch(withoutRepeatedPoints(drawn), report, diag);
}

const Stroke& stroke(const Sketch& s, const std::string& id) {
  const auto ref = findStroke(s, id);
  if (!ref) QTest::qFail(("no stroke " + id).c_str(), __FILE__, __LINE__);
  return strokeAt(s, *ref);
}

bool hasStroke(const Sketch& s, const std::string& id) { return findStroke(s, id).has_value(); }

// Every point's mirror image lies on `other` (within 1e-9 mm).
bool mirrorsExactly(const Stroke& a, const Stroke& other) {
  return std::all_of(a.points.begin(), a.points.end(), [&](const Eigen::Vector2d& p) {
    return distanceToPolyline(other.points, other.closed, Eigen::Vector2d(-p.x(), p.y())) <= 1e-9;
  });
}

}  // namespace

class TestSymmetry : public QObject {
  Q_OBJECT
 private slots:
  void outlinePointsBesideTheAxisAreLeftOut() {
    Sketch s = boxSketch(60, 40, 60);
    auto& outline = s.view(View::Front).strokes[0].points;
    outline = {{-60, 0}, {60, 0}, {60, 60}, {0.2, 61}, {-60, 60}};  // a peak 0.2 mm right of the axis
    const Sketch out = modelled(s);
    const Stroke& f = stroke(out, "f-sil");
    QVERIFY(mirrorsExactly(f, f));
    for (const auto& p : f.points)
      QVERIFY2(p.x() == 0 || std::abs(p.x()) >= 0.1 * s.settings.target_edge_mm, qPrintable(QString::number(p.x())));
  }

  void bothSidesDrawnAreMadeExactMirrorImages() {
    // Left and right gussets drawn by hand, 0.3 mm off each other's mirror image: the right one
    // becomes the left one's exact mirror image, and neither gets a copy.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-left", StrokeType::Seam, {{-30, 60}, {-30, 0}}, false));
    s.view(View::Front).strokes.push_back(makeStroke("f-right", StrokeType::Seam, {{30.3, 60}, {30, 0}}, false));
    const Sketch out = modelled(s);
    QVERIFY(!hasStroke(out, std::string("f-left") + kMirrorSuffix) && !hasStroke(out, std::string("f-right") + kMirrorSuffix));
    QVERIFY(mirrorsExactly(stroke(out, "f-left"), stroke(out, "f-right")));
    QVERIFY(mirrorStroke(out, *findStroke(out, "f-left")) == *findStroke(out, "f-right"));
    QVERIFY(mirrorStroke(out, *findStroke(out, "f-right")) == *findStroke(out, "f-left"));
  }

  void aStrokeDrawnNearlySymmetricIsMadeExactlySo() {
    // A seam round the front, 0.4 mm off symmetric: made exactly symmetric, not copied.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-u", StrokeType::Seam, {{-30, 60}, {-20, 20}, {0.3, 10}, {20.4, 20}, {30, 60}}, false));
    const Sketch out = modelled(s);
    QVERIFY(!hasStroke(out, std::string("f-u") + kMirrorSuffix));
    const Stroke& u = stroke(out, "f-u");
    QVERIFY(mirrorsExactly(u, u));
    QCOMPARE(u.points.front().x(), -30.0);  // drawn from left to right, still
    QVERIFY(mirrorStroke(out, *findStroke(out, "f-u")) == *findStroke(out, "f-u"));
  }

  void oneSidedFeaturesGetMirrorImagesThatKnowEachOther() {
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-left", StrokeType::Seam, {{-30, 60}, {-30, 0}}, false));
    s.view(View::Side).strokes.push_back(makeStroke("s-mid", StrokeType::Fold, {{0, 60}, {0, 0}}, false));
    const Sketch out = modelled(s);
    const std::string copy = std::string("f-left") + kMirrorSuffix, far = std::string("s-mid") + kMirrorSuffix;
    QVERIFY(mirrorsExactly(stroke(out, "f-left"), stroke(out, copy)));
    QVERIFY(stroke(out, far).far_side && !stroke(out, "s-mid").far_side);
    QVERIFY(mirrorStroke(out, *findStroke(out, "f-left")) == *findStroke(out, copy));
    QVERIFY(mirrorStroke(out, *findStroke(out, far)) == *findStroke(out, "s-mid"));
  }

  void aBoxWithBothGussetsDrawnIsModelledSymmetric() {
    Sketch s = boxSketch(60, 40, 60);
    s.symmetry = Symmetry::X;
    s.view(View::Front).strokes.push_back(makeStroke("f-left", StrokeType::Seam, {{-30, 60}, {-30, 0}}, false));
    s.view(View::Front).strokes.push_back(makeStroke("f-right", StrokeType::Seam, {{30.3, 60}, {30, 0}}, false));
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok && r.diag.ok());
    QCOMPARE(r.tessellation.mirror.size(), r.model.mesh.n_vertices());
    QVERIFY(asymmetry_mm(r.model.mesh, r.tessellation.mirror) <= 1e-6);
    QVERIFY(r.constraints.silhouette_max_dev_mm <= 1e-6);
  }
};

QTEST_GUILESS_MAIN(TestSymmetry)
#include "test_symmetry.moc"
