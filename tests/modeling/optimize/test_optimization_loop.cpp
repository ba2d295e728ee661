// The optimization loop: zippering covers every silhouette, every iteration ends with the
// silhouettes and features matched exactly, and the loop improves on the draft.
#include "pipeline/pipeline.h"
#include "silhouette/zippering.h"
#include "support/examples.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

class TestOptimizationLoop : public QObject {
  Q_OBJECT
 private slots:
  void zipperingCoversEverySilhouette_data() {
    QTest::addColumn<QString>("name");
    for (const char* n : {"cylinder", "boot"}) QTest::newRow(n) << n;
  }
  void zipperingCoversEverySilhouette() {
    QFETCH(QString, name);
    const Sketch sketch = loadExample(name.toStdString());
    const PipelineResult r = runPipeline(sketch, {});
    QVERIFY(r.ok);
    // On the draft (M = H here): every stroke is spanned by selected edges, with no gap.
    std::vector<Eigen::Vector3d> draft = r.tessellation.hull_position;
    const auto selection = selectSilhouetteEdges(sketch, r.tessellation.mesh.mesh, draft);
    int strokes = 0;
    for (const StrokeSelection& s : selection) {
      QVERIFY2(!s.edges.empty(), strokeAt(sketch, s.stroke).id.c_str());
      QVERIFY2(s.uncovered_mm <= 1e-9, qPrintable(QString("%1: %2 mm not spanned").arg(strokeAt(sketch, s.stroke).id.c_str()).arg(s.uncovered_mm)));
      ++strokes;
    }
    QVERIFY(strokes >= 2);
    // After the loop, measured on the final mesh.
    const ConstraintFigures& c = r.constraints;
    QVERIFY2(c.silhouette_max_dev_mm <= 1e-6, qPrintable(QString::number(c.silhouette_max_dev_mm)));
    QCOMPARE(c.silhouette_coverage, 1.0);
    QVERIFY2(c.feature_max_dev_mm <= 1e-6, qPrintable(QString::number(c.feature_max_dev_mm)));
    qInfo("%s: %d iterations, %.2f %% developable (draft %.2f %%), protrusion %.3f mm", qPrintable(name), r.loop.iterations,
          r.developability.percent_developable, r.draft_percent_developable, c.silhouette_max_protrusion_mm);
    QVERIFY(r.loop.iterations >= 1);
    QCOMPARE(r.loop.history.size(), static_cast<size_t>(r.loop.iterations));
    QVERIFY(r.developability.percent_developable > r.draft_percent_developable);
  }

  void iterationsFollowTheSetting() {
    PipelineOptions o;
    o.max_iterations = 2;
    const PipelineResult r = runPipeline(loadExample("boot"), o);
    QVERIFY(r.ok);
    QVERIFY(r.loop.iterations <= 2 && r.loop.iterations >= 1);
    o.max_iterations = 0;
    const PipelineResult none = runPipeline(loadExample("boot"), o);
    QVERIFY(none.ok);
    QCOMPARE(none.loop.iterations, 0);
  }
};

QTEST_APPLESS_MAIN(TestOptimizationLoop)
#include "test_optimization_loop.moc"
