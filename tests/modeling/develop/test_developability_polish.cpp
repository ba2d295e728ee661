// The Ceres polish (PipelineOptions::polish, off by default): on a bumped plane whose rim is
// held it finds the plane again (defects to zero) while held coordinates do not move; on the
// open tray it raises the share of developable vertices and every constraint still holds.
// Folds survive the default pipeline (within 10 degrees of their fold normals on average).
#include "develop/angle_defect.h"
#include "develop/developability_polish.h"
#include "sketch/view_frame.h"
#include "support/examples.h"
#include "support/grid_meshes.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

namespace {

ModelMesh toModel(const GridMesh& g) {
  ModelMesh m;
  for (Eigen::Index i = 0; i < g.V.rows(); ++i) m.mesh.add_vertex({g.V(i, 0), g.V(i, 1), g.V(i, 2)});
  for (Eigen::Index f = 0; f < g.F.rows(); ++f)
    m.mesh.add_face(TriMesh::VertexHandle(g.F(f, 0)), TriMesh::VertexHandle(g.F(f, 1)), TriMesh::VertexHandle(g.F(f, 2)));
  m.mesh.update_normals();
  return m;
}

struct FoldDrift {
  double mean_deg = 0, max_deg = 0;
};

// How far the fold triangles' normals are from the normals their folds gave them.
FoldDrift foldDrift(const PipelineResult& r) {
  const TriMesh& m = r.model.mesh;
  FoldDrift d;
  int n = 0;
  for (auto f : m.faces()) {
    if (!r.folds.in_fold[static_cast<size_t>(f.idx())]) continue;
    const Eigen::Vector3d normal = toEigen(m.calc_face_normal(f)).normalized();
    const double off = std::acos(std::clamp(normal.dot(r.folds.normal[static_cast<size_t>(f.idx())]), -1.0, 1.0)) * 180 / M_PI;
    d.max_deg = std::max(d.max_deg, off);
    d.mean_deg += off;
    ++n;
  }
  if (n > 0) d.mean_deg /= n;
  return d;
}

}  // namespace

class TestDevelopabilityPolish : public QObject {
  Q_OBJECT
 private slots:
  void bumpedPlaneGoesFlat() {
    // A 100 x 100 mm plane (z = 0) with a 5 mm bump: the rim is held, so the only developable
    // surface through it is the plane. One interior vertex is a front-view feature: x and z held.
    const GridMesh g = gridMesh(14, 14, [](double s, double t) {
      const double r2 = (s - 0.5) * (s - 0.5) + (t - 0.5) * (t - 0.5);
      return Eigen::Vector3d(100 * s, 100 * t, 5 * std::exp(-r2 / 0.05));
    });
    ModelMesh model = toModel(g);
    std::vector<VertexConstraint> constraints(model.mesh.n_vertices());
    for (auto v : model.mesh.vertices())
      if (model.mesh.is_boundary(v)) constraints[static_cast<size_t>(v.idx())].kind = VertexConstraint::Kind::Fixed;
    const int feature = 7 * 15 + 4;
    constraints[feature].kind = VertexConstraint::Kind::SlideAlongDepth;
    constraints[feature].view = View::Front;
    const TriMesh before = model.mesh;
    QVERIFY(measureDevelopability(model, 5).percent_developable < 50);

    const PolishResult r = polishDevelopability(Sketch{}, model, constraints, {}, {}, PolishOptions{});
    QVERIFY(r.ran && !r.folded);
    const DevelopabilityFigures d = measureDevelopability(model, 5);
    qInfo("bumped plane: %d iterations, %.1f %% developable, max defect %.2e deg", r.iterations, d.percent_developable, d.max_defect_deg);
    // The Cauchy loss lets a vertex the solve cannot fix in its iterations keep its defect; all
    // but a few reach the threshold (about 1e-4 degree here).
    QVERIFY2(d.percent_developable >= 95, qPrintable(QString::number(d.percent_developable)));
    for (auto v : model.mesh.vertices()) {
      const auto p = model.mesh.point(v), q = before.point(v);
      if (constraints[static_cast<size_t>(v.idx())].kind == VertexConstraint::Kind::Fixed) QCOMPARE(p, q);
    }
    const auto p = model.mesh.point(TriMesh::VertexHandle(feature)), q = before.point(TriMesh::VertexHandle(feature));
    QVERIFY(std::abs(p[0] - q[0]) <= 1e-12 && std::abs(p[2] - q[2]) <= 1e-12);
    QVERIFY(std::abs(p[1] - q[1]) > 1e-6);  // its depth was free, and the bump made it move
  }

  void trayImprovesWithinItsConstraints() {
    // The open tray (the box example without its corner seams) spans the walls of three views
    // and holds 360 degrees at its bottom corners, so nothing holds it on the hull; the polish
    // takes the loop's result to (nearly) every vertex developable but those corners. (The
    // examples' pieces lie on the hull, which holds them exactly: the polish has nothing to do on
    // them.) The boot's polish takes half a minute: `sketchfold-cli run --polish` measures it
    // (report.json timing_s.polish).
    PipelineOptions options;
    options.polish = true;
    const PipelineResult r = runPipeline(test::loadTestProject("open-tray.sfold"), options);
    QVERIFY(r.ok && r.polish.ran && r.polish.kept);
    qInfo("tray: %.2f %% developable after the loop, %.2f %% after the polish (%d rounds, %d iterations)",
          r.loop_percent_developable, r.developability.percent_developable, r.polish.rounds, r.polish.iterations);
    QVERIFY(r.developability.percent_developable > r.loop_percent_developable);
    QVERIFY2(r.developability.percent_developable >= 95, qPrintable(QString::number(r.developability.percent_developable)));
    const ConstraintFigures& c = r.constraints;
    QVERIFY2(c.silhouette_max_dev_mm <= 1e-6, qPrintable(QString::number(c.silhouette_max_dev_mm)));
    QCOMPARE(c.silhouette_coverage, 1.0);
    QVERIFY2(c.feature_max_dev_mm <= 1e-6, qPrintable(QString::number(c.feature_max_dev_mm)));
    QVERIFY2(c.silhouette_max_protrusion_mm <= 0.05, qPrintable(QString::number(c.silhouette_max_protrusion_mm)));
    // Without the option the polish does not run.
    QVERIFY(!exampleResult("box").polish.ran);
  }

  void foldsSurvive() {
    // The boot's fold triangles keep their fold normals (their angle to the view direction at
    // fold_angle_deg, weighted down toward the region's border) within 10 degrees on average,
    // on the final model (the paper's fold-preserving developability).
    const PipelineResult& draft = exampleResult("boot", true);
    const PipelineResult& r = exampleResult("boot");
    QVERIFY(r.ok && draft.ok && r.folds.fold_faces > 0);
    const FoldDrift before = foldDrift(draft), after = foldDrift(r);
    qInfo("boot fold, %d triangles: off their fold normals by %.2f deg on average (%.2f at most) on the draft, %.2f (%.2f) at the end",
          r.folds.fold_faces, before.mean_deg, before.max_deg, after.mean_deg, after.max_deg);
    // Issue 4's bound.
    QVERIFY2(after.mean_deg <= 10, qPrintable(QString::number(after.mean_deg)));
  }
};

QTEST_GUILESS_MAIN(TestDevelopabilityPolish)
#include "test_developability_polish.moc"
