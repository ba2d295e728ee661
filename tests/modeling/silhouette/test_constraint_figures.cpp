// The constraint figures measured on a model against its sketch, and the warnings they give:
// an exact box hull against outlines drawn a millimetre in or out, so each figure, the stroke
// at fault and where on it (view, canvas mm) are known exactly.
#include "hull/visual_hull.h"
#include "silhouette/constraint_figures.h"
#include "support/examples.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

namespace {

// The visual hull of a box [-30, 30] x [-20, 20] x [0, 30]: exactly that box.
ModelMesh boxModel() {
  Diagnostics diag;
  HullResult hull = buildVisualHull(boxSketch(30, 20, 30), HullOptions{}, diag);
  if (!hull.ok) qFatal("the box's hull failed");
  return hull.mesh;
}

const Diagnostic* warningAbout(const Diagnostics& diag, const std::string& stroke) {
  for (const Diagnostic& d : diag.warnings)
    if (d.code == Code::ConstraintNotMet && d.stroke == stroke) return &d;
  return nullptr;
}

}  // namespace

class TestConstraintFigures : public QObject {
  Q_OBJECT

 private slots:
  void theHullMeetsItsOwnOutlines() {
    const ModelMesh box = boxModel();
    const ConstraintFigures c = measureConstraints(boxSketch(30, 20, 30), box, {});
    QVERIFY(c.silhouette_max_protrusion_mm <= 1e-9);
    QCOMPARE(c.silhouette_coverage, 1.0);
    Diagnostics diag;
    warnUnmetConstraints(c, diag);
    QVERIFY(diag.warnings.empty());
  }

  void aProtrusionIsPlacedOnTheOutlineItPasses() {
    // The side outline drawn 1 mm in at its left: the box reaches 1 mm past it, at its corners
    // (-20, 0) and (-20, 30) of the side canvas, whose nearest outline points are (-19, 0|30).
    Sketch narrower = boxSketch(30, 20, 30);
    narrower.view(View::Side).strokes[0].points = rectangle(-19, 0, 20, 30);
    const ConstraintFigures c = measureConstraints(narrower, boxModel(), {});
    QVERIFY2(std::abs(c.silhouette_max_protrusion_mm - 1) < 1e-9, qPrintable(QString::number(c.silhouette_max_protrusion_mm)));
    QCOMPARE(c.most_protruded_stroke, std::string("s-sil"));
    QCOMPARE(c.most_protruded_spot.view, View::Side);
    QVERIFY(std::abs(c.most_protruded_spot.at.x() + 19) < 1e-9);
    QVERIFY(std::abs(c.most_protruded_spot.at.y()) < 1e-9 || std::abs(c.most_protruded_spot.at.y() - 30) < 1e-9);
    Diagnostics diag;
    warnUnmetConstraints(c, diag);
    const Diagnostic* w = warningAbout(diag, "s-sil");
    QVERIFY(w);
    for (const char* part : {"1.00 mm outside silhouette 's-sil'", "near (-19, ", "in the side view", "draw it smoother there"})
      QVERIFY2(w->message.find(part) != std::string::npos, w->message.c_str());
  }

  void anUnmetStretchIsPlacedInItsMiddle() {
    // The front outline drawn 1 mm out at its left: the model misses that edge, 30 mm of the
    // outline's 182 mm (and the two ends of the top and bottom edges beyond the box), and the
    // spot is the middle of that edge, (-31, 15).
    Sketch wider = boxSketch(30, 20, 30);
    wider.view(View::Front).strokes[0].points = rectangle(-31, 0, 30, 30);
    const ConstraintFigures c = measureConstraints(wider, boxModel(), {});
    QCOMPARE(c.least_covered_stroke, std::string("f-sil"));
    QVERIFY2(c.silhouette_coverage > 0.8 && c.silhouette_coverage < 0.84, qPrintable(QString::number(c.silhouette_coverage)));
    QCOMPARE(c.least_covered_spot.view, View::Front);
    QVERIFY(std::abs(c.least_covered_spot.at.x() + 31) < 1e-9);
    QVERIFY2(std::abs(c.least_covered_spot.at.y() - 15) < 1, qPrintable(QString::number(c.least_covered_spot.at.y())));
    Diagnostics diag;
    warnUnmetConstraints(c, diag);
    const Diagnostic* w = warningAbout(diag, "f-sil");
    QVERIFY(w);
    for (const char* part : {"silhouette 'f-sil' along only", "near (-31, 1", "in the front view", "make the other views' outlines agree"})
      QVERIFY2(w->message.find(part) != std::string::npos, w->message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestConstraintFigures)
#include "test_constraint_figures.moc"
