// The optimization loop: zippering covers every silhouette; at the end the silhouettes and
// features are matched exactly, nothing reaches beyond an outline by more than 0.05 mm, and the
// loop improves on the draft.
#include "optimize/optimization_loop.h"
#include "pipeline/pipeline.h"
#include "silhouette/zippering.h"
#include "sketch/view_frame.h"
#include "support/examples.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

namespace {

// A regression design's model meets its outlines: exactly, all along, and nowhere beyond them by
// more than the report's tolerance. The run goes to `out` when given.
void checkOutlinesMet(const char* file, PipelineResult* out = nullptr) {
  PipelineResult local;
  PipelineResult& r = out ? *out : local;
  r = runPipeline(loadRegression(file), {});
  QVERIFY(r.ok);
  const ConstraintFigures& c = r.constraints;
  qInfo("protrusion %.3f mm after %d pull-back rounds", c.silhouette_max_protrusion_mm, r.loop.protrusion_rounds);
  QVERIFY2(c.silhouette_max_protrusion_mm <= kProtrusionTolerance_mm, qPrintable(QString::number(c.silhouette_max_protrusion_mm)));
  QVERIFY2(c.silhouette_max_dev_mm <= kExactMatch_mm, qPrintable(QString::number(c.silhouette_max_dev_mm)));
  QCOMPARE(c.silhouette_coverage, 1.0);
  QVERIFY2(c.feature_max_dev_mm <= kExactMatch_mm, qPrintable(QString::number(c.feature_max_dev_mm)));
}

}  // namespace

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
    const auto selection = SilhouetteCandidates(sketch, r.tessellation.mesh.mesh).select(draft);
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
    QVERIFY2(c.silhouette_max_protrusion_mm <= 0.05, qPrintable(QString::number(c.silhouette_max_protrusion_mm)));
    qInfo("%s: %d iterations, %.2f %% developable (draft %.2f %%), protrusion %.3f mm", qPrintable(name), r.loop.iterations,
          r.developability.percent_developable, r.draft_percent_developable, c.silhouette_max_protrusion_mm);
    QVERIFY(r.loop.iterations >= 1);
    QCOMPARE(r.loop.history.size(), static_cast<size_t>(r.loop.iterations));
    // The cylinder's one panel lies on the top outline's extrusion and is held there
    // (panels.h): the loop has nothing to gain on it, and must lose nothing.
    if (name == "cylinder") QVERIFY(r.developability.percent_developable >= r.draft_percent_developable);
    else QVERIFY(r.developability.percent_developable > r.draft_percent_developable);
  }

  void foldsBulgeOutOrIn() {
    // The boot's fold drawn "out" and the same fold drawn "in" bend the shaft opposite ways.
    Sketch out = loadExample("boot");
    const auto ref = findStroke(out, "f-fold");
    QVERIFY(ref.has_value());
    out.view(ref->view).strokes[static_cast<size_t>(ref->stroke)].bulge = Bulge::Out;
    Sketch in = out;
    in.view(ref->view).strokes[static_cast<size_t>(ref->stroke)].bulge = Bulge::In;
    PipelineOptions o;
    o.initialize_only = true;
    const PipelineResult a = runPipeline(out, o), b = runPipeline(in, o);
    QVERIFY(a.ok && b.ok);
    QVERIFY(a.folds.fold_faces > 20);
    // How far the fold region stands out toward the front viewer from its contour (docs/format.md:
    // "out" turns the fold's side toward the viewer). Each run is measured on its own.
    const Eigen::Vector3d toward = ViewFrame::of(View::Front).towardViewer();
    auto standOut = [&](const PipelineResult& r) {
      const TriMesh& m = r.model.mesh;
      double region = 0, contour = 0;
      int nr = 0, nc = 0;
      for (auto f : m.faces())
        if (r.folds.in_fold[f.idx()])
          for (auto v : m.fv_range(f)) region += (m.point(v)[0] * toward.x() + m.point(v)[1] * toward.y() + m.point(v)[2] * toward.z()), ++nr;
      for (auto e : m.edges())
        if (r.model.feature(e).valid() && r.model.feature(e).type == StrokeType::Fold)
          for (auto v : {m.from_vertex_handle(m.halfedge_handle(e, 0)), m.to_vertex_handle(m.halfedge_handle(e, 0))})
            contour += (m.point(v)[0] * toward.x() + m.point(v)[1] * toward.y() + m.point(v)[2] * toward.z()), ++nc;
      return region / std::max(nr, 1) - contour / std::max(nc, 1);
    };
    const double out_mm = standOut(a), in_mm = standOut(b);
    qInfo("fold region stands out from its contour toward the viewer: out %.3f mm, in %.3f mm", out_mm, in_mm);
    QVERIFY(out_mm > 0.1);
    QVERIFY(in_mm < -0.1);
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

  void aVertexBeyondTwoOutlinesIsPulledInsideBoth() {
    // A pouch (from the corpus) whose bottom is level in the front view and rounded in the side
    // view: a vertex below both is pulled up onto the front's bottom first. Held at that height,
    // the side view could only slide it to its outline's lowest point, which a whole row of
    // vertices cannot share, so it was left 0.12 mm outside. It goes to the nearest point of both.
    checkOutlinesMet("pouch-level-bottom-rounded-side.sfold");
  }

  void sliversTurningOverDoNotHoldThePullBackUp() {
    // A traced bucket bag (from the corpus) that the loop leaves thousands of vertices outside
    // its outlines: every pull-back round turned slivers over (median 0.0006 mm²), was tried
    // again with their vertices pulled another way, and the rounds ran out with the model
    // 0.56 mm outside. A sliver's turning over is not the surface folding.
    checkOutlinesMet("bucket-bag-traced-slivers.sfold");
  }

  void onlyStuckVerticesMoveTheMeshAroundThem() {
    // A drawn tote (from the corpus): a few vertices turn a triangle over each way they are
    // pulled, and left free, the others' moving brings them in. Carried along, or sent to their
    // hull positions, from the first, they met the outlines too, but folded the surface: ABF++
    // failed and the pattern had 302 triangles turned.
    PipelineResult r;
    checkOutlinesMet("tote-left-free-comes-in.sfold", &r);
    if (QTest::currentTestFailed()) return;
    QVERIFY(!r.unfolding.patterns.empty());
    for (const Pattern& p : r.unfolding.patterns) QCOMPARE(p.figures.flipped_triangles, 0);
  }

  void aPulledVertexCarriesTheMeshAroundIt() {
    // A traced pouch (from the corpus; every other point kept, so at 4 mm it is modelled as
    // drawn, tremble and all): vertices 0.34 mm outside whose pulls, to the nearest
    // point, along an axis or to the hull position with only the disk around it blended, each
    // turned a triangle over. A single held vertex is a point handle: the solver bends the
    // triangles next to it most. Its move spread over the mesh within twice the pull, no
    // triangle turns over.
    checkOutlinesMet("pouch-traced-point-handle.sfold");
  }

  void aVertexBesideAnSEdgeGoesToItsHullPosition() {
    // A traced clutch (from the corpus; thinned as the pouch above): vertices 0.33 mm outside, each in a triangle with an
    // s-edge vertex of another view, held at its hull position. Pulled onto the outline beside
    // it, either way, the triangle turned over. The hull's triangles fit the s-edges: the vertex
    // goes to its hull position, the mesh around it blended toward the hull's.
    checkOutlinesMet("clutch-traced-s-edge-beside-pull.sfold");
  }

  void roundsAreEnoughForEveryWayOfPulling() {
    // A traced ankle boot (from the corpus; thinned as the pouch above): of 2674 vertices pulled
    // in the first round, a few turned a triangle over each way they were pulled, one way per
    // round; twelve rounds ran out before any round was kept, and the model stayed 2.9 mm
    // outside the side outline.
    checkOutlinesMet("ankle-boot-traced-many-turning-over.sfold");
  }

  void aTracedClutchIsMeshedWithoutSliversAndItsSystemsSolve() {
    // A traced clutch (from the corpus): its front's bottom wobbled a tenth about the side
    // view's V-shaped bottom, and the hull's bottom was a strip a hundredth of a millimetre wide.
    // Its triangles of 0.004 degrees made the first developability system singular: the loop
    // stopped before its first iteration and left the draft 2.2 mm outside the side outline.
    const PipelineResult r = runPipeline(loadRegression("clutch-traced-v-bottom.sfold"), {});
    QVERIFY(r.ok);
    qInfo("smallest angle %.3f deg, %d iterations, protrusion %.3f mm", r.tessellation.stats.min_angle_deg, r.loop.iterations,
          r.constraints.silhouette_max_protrusion_mm);
    QVERIFY(r.tessellation.stats.min_angle_deg >= 0.5);
    for (const Diagnostic& d : r.diag.warnings) QVERIFY2(d.code != Code::LoopStopped, d.message.c_str());
    QVERIFY(r.loop.iterations >= 1);
    QVERIFY2(r.constraints.silhouette_max_protrusion_mm <= kProtrusionTolerance_mm, qPrintable(QString::number(r.constraints.silhouette_max_protrusion_mm)));
  }

  void aSystemThatCannotBeSolvedEndsTheLoopNotTheRun() {
    // Fold targets that are not numbers make the first developability solve fail: the loop
    // stops with loop-stopped, ok, and the model exactly as it came in.
    PipelineOptions o;
    o.max_iterations = 0;
    const Sketch sketch = loadExample("cylinder");
    const PipelineResult r = runPipeline(sketch, o);
    QVERIFY(r.ok);
    ModelMesh model = r.tessellation.mesh;
    FoldTargets broken;
    broken.in_fold.assign(model.mesh.n_faces(), 1);
    broken.normal.assign(model.mesh.n_faces(), Eigen::Vector3d::Constant(std::nan("")));
    broken.fold_faces = static_cast<int>(model.mesh.n_faces());
    Diagnostics diag;
    const LoopResult loop = runOptimizationLoop(sketch, r.tessellation, broken, model, LoopOptions{}, diag);
    QVERIFY(loop.ok);
    QCOMPARE(loop.iterations, 0);
    QVERIFY(loop.history.empty());
    QCOMPARE(diag.warnings.size(), size_t(1));
    QCOMPARE(std::string(codeName(diag.warnings[0].code)), std::string("loop-stopped"));
    const std::string& message = diag.warnings[0].message;
    QVERIFY2(message.find("iteration 1") != std::string::npos, message.c_str());
    QVERIFY2(message.find("has no finite solution") != std::string::npos, message.c_str());  // the solver's reason
    for (auto v : model.mesh.vertices()) QCOMPARE(model.mesh.point(v), r.tessellation.mesh.mesh.point(v));
  }
};

QTEST_APPLESS_MAIN(TestOptimizationLoop)
#include "test_optimization_loop.moc"
