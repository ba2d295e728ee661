// The refinement toward the patterns: it leaves an exactly developable model's pattern exact, and
// on a doubly curved one it lowers the patterns' edge-length error while every constraint the
// loop met still holds and the seams keep their lengths.
#include "refine/pattern_refinement.h"
#include "support/examples.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

namespace {

// A run with the refinement, beside the same run without it.
struct Runs {
  PipelineResult plain, refined;
};

Runs runBoth(const std::string& example, int target_vertices) {
  PipelineOptions options;
  options.target_vertices = target_vertices;
  Runs runs;
  const Sketch sketch = loadExample(example);
  runs.plain = runPipeline(sketch, options);
  options.refine_iterations = kRefineIterations;
  runs.refined = runPipeline(sketch, options);
  return runs;
}

void checkConstraintsHold(const ConstraintFigures& c) {
  QVERIFY2(c.silhouette_max_dev_mm <= kExactMatch_mm, qPrintable(QString::number(c.silhouette_max_dev_mm)));
  QCOMPARE(c.silhouette_coverage, 1.0);
  QVERIFY2(c.feature_max_dev_mm <= kExactMatch_mm, qPrintable(QString::number(c.feature_max_dev_mm)));
  QVERIFY2(c.silhouette_max_protrusion_mm <= kProtrusionTolerance_mm, qPrintable(QString::number(c.silhouette_max_protrusion_mm)));
}

}  // namespace

class TestPatternRefinement : public QObject {
  Q_OBJECT
 private slots:
  void aDevelopableModelStaysExact() {
    // The cylinder example unfolds to its rectangle already; refined, it still does.
    const Runs runs = runBoth("cylinder", 0);
    QVERIFY(runs.plain.ok && runs.refined.ok);
    QVERIFY(runs.refined.refinement.iterations <= 1);  // nothing to gain: it stops at once
    checkConstraintsHold(runs.refined.constraints);
    QCOMPARE(runs.refined.unfolding.patterns.size(), runs.plain.unfolding.patterns.size());
    for (const Pattern& p : runs.refined.unfolding.patterns) {
      QVERIFY2(std::abs(p.figures.area_error) < 1e-3, qPrintable(QString::number(p.figures.area_error)));
      QVERIFY2(p.figures.edge_error_p95 < 1e-3, qPrintable(QString::number(p.figures.edge_error_p95)));
    }
  }

  void aCurvedModelsPatternsComeTruer() {
    const Runs runs = runBoth("boot", 1500);
    QVERIFY(runs.plain.ok && runs.refined.ok);
    const RefinementResult& r = runs.refined.refinement;
    qInfo("boot at 1500 vertices: %d iterations, kept %d, mean edge error %.4f -> %.4f, %.2f s", r.iterations, r.kept_iteration,
          r.mean_edge_error.front(), r.mean_edge_error[static_cast<size_t>(r.kept_iteration)], r.seconds);
    QVERIFY(r.kept_iteration >= 1);
    // The kept iteration is the best measured one, and it is what the report's patterns show.
    for (double e : r.mean_edge_error) QVERIFY(r.mean_edge_error[static_cast<size_t>(r.kept_iteration)] <= e);
    checkConstraintsHold(runs.refined.constraints);
    QCOMPARE(runs.refined.unfolding.patterns.size(), runs.plain.unfolding.patterns.size());
    double worst_before = 0, worst_after = 0;
    for (size_t k = 0; k < runs.plain.unfolding.patterns.size(); ++k) {
      worst_before = std::max(worst_before, runs.plain.unfolding.patterns[k].figures.edge_error_p95);
      worst_after = std::max(worst_after, runs.refined.unfolding.patterns[k].figures.edge_error_p95);
      QCOMPARE(runs.refined.unfolding.patterns[k].figures.flipped_triangles, 0);
    }
    qInfo("worst edge p95 %.2f %% -> %.2f %%", 100 * worst_before, 100 * worst_after);
    QVERIFY(worst_after < 0.9 * worst_before);
    // Seams are held through the solves (the pull-back slides them along their strokes only):
    // what sewed edge to edge before still does.
    QCOMPARE(runs.refined.unfolding.seams.size(), runs.plain.unfolding.seams.size());
    for (size_t k = 0; k < runs.plain.unfolding.seams.size(); ++k) {
      const SeamFigures &a = runs.plain.unfolding.seams[k], &b = runs.refined.unfolding.seams[k];
      if (std::abs(a.length_a_mm - a.length_b_mm) > kSeamSidesTolerance_mm) continue;
      QVERIFY2(std::abs(b.length_a_mm - b.length_b_mm) <= kSeamSidesTolerance_mm, b.id.c_str());
      QVERIFY2(std::abs(b.length_3d_mm - a.length_3d_mm) <= 1e-3 * a.length_3d_mm, b.id.c_str());
    }
  }
};

QTEST_APPLESS_MAIN(TestPatternRefinement)
#include "test_pattern_refinement.moc"
