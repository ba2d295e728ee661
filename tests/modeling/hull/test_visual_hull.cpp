// Visual hull oracles: analytic boxes and cylinders, projections equal to the silhouettes,
// and face provenance that covers every silhouette segment.
#include "hull/symmetry_plane.h"
#include "hull/visual_hull.h"
#include "silhouette/projection.h"
#include "sketch/outline.h"
#include "sketch/view_frame.h"
#include "support/examples.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

namespace {

HullResult closedHull(const Sketch& sketch) {
  Diagnostics diag;
  HullResult h = buildVisualHull(sketch, HullOptions{false}, diag);
  if (!h.ok) qWarning("%s", diag.errors.empty() ? "?" : diag.errors[0].message.c_str());
  return h;
}

double silhouetteArea(const Sketch& sketch, View v) {
  double a = 0;
  for (const Stroke& s : sketch.view(v).strokes)
    if (s.type == StrokeType::Silhouette) a += std::abs(signedArea(Outline::fromStroke(s).points));
  return a;
}

// Portions [t0, t1] of segment a-b (t in [0, 1]) covered by the projections of the hull faces
// whose source is this segment, and of hull edges lying on its extrusion.
double uncoveredLength(const ModelMesh& model, View view, const Stroke& stroke, int strokeIndex, int segment) {
  const ViewFrame frame = ViewFrame::of(view);
  const Eigen::Vector2d a = stroke.segmentStart(segment), b = stroke.segmentEnd(segment);
  const double len = (b - a).norm();
  if (len == 0) return 0;
  const Eigen::Vector2d dir = (b - a) / len;
  const Eigen::Vector2d normal(-dir.y(), dir.x());
  const double tol = 1e-9 * std::max(1.0, a.norm() + b.norm());
  std::vector<std::pair<double, double>> spans;
  auto param = [&](const OpenMesh::Vec3d& p) {
    return (frame.toCanvas(Eigen::Vector3d(p[0], p[1], p[2])) - a).dot(dir);
  };
  auto onLine = [&](const OpenMesh::Vec3d& p) {
    return std::abs((frame.toCanvas(Eigen::Vector3d(p[0], p[1], p[2])) - a).dot(normal)) <= tol;
  };
  const TriMesh& m = model.mesh;
  const SegmentRef ref{view, strokeIndex, segment};
  for (auto f : m.faces()) {
    if (!model.hullSource(f).contains(ref)) continue;
    double lo = 1e300, hi = -1e300;
    for (auto v : m.fv_range(f)) lo = std::min(lo, param(m.point(v))), hi = std::max(hi, param(m.point(v)));
    spans.push_back({lo, hi});
  }
  for (auto e : m.edges()) {
    const auto h = m.halfedge_handle(e, 0);
    const auto p = m.point(m.from_vertex_handle(h)), q = m.point(m.to_vertex_handle(h));
    if (!onLine(p) || !onLine(q)) continue;
    spans.push_back({std::min(param(p), param(q)), std::max(param(p), param(q))});
  }
  std::sort(spans.begin(), spans.end());
  double covered_to = 0, gaps = 0;
  for (const auto& [lo, hi] : spans) {
    if (lo > covered_to + tol) gaps += std::min(lo, len) - covered_to;
    covered_to = std::max(covered_to, std::min(hi, len));
  }
  return gaps + std::max(0.0, len - covered_to);
}

}  // namespace

class TestVisualHull : public QObject {
  Q_OBJECT
 private slots:
  void boxIsExactlyTheBox() {
    const double w = 60, d = 40, h = 60;
    const HullResult hull = closedHull(boxSketch(w, d, h));
    QVERIFY(hull.ok);
    const TriMesh& m = hull.mesh.mesh;
    QVERIFY(isClosed(m));
    QVERIFY(isEdgeManifold(m));
    const double volume = 2 * w * 2 * d * h, area = 2 * (4 * w * d + 2 * w * h + 2 * d * h);
    QVERIFY2(relativelyEqual(enclosedVolume(m), volume, 1e-9), qPrintable(QString::number(enclosedVolume(m))));
    QVERIFY(relativelyEqual(surfaceArea(m), area, 1e-9));
    QVERIFY(relativelyEqual(hull.stats.hull_volume_mm3, volume, 1e-12));  // exact figure
    for (auto v : m.vertices()) {  // every vertex inside the box and on one of its faces
      const auto p = m.point(v);
      QVERIFY(std::abs(p[0]) <= w && std::abs(p[1]) <= d && p[2] >= 0 && p[2] <= h);
      QVERIFY(std::abs(p[0]) == w || std::abs(p[1]) == d || p[2] == 0 || p[2] == h);
    }
  }

  void boxIsScaleInvariant() {
    for (double scale : {1e-3, 1.0, 1e3}) {
      const HullResult hull = closedHull(boxSketch(60 * scale, 40 * scale, 60 * scale));
      QVERIFY(hull.ok);
      QVERIFY(relativelyEqual(enclosedVolume(hull.mesh.mesh), 120.0 * 80 * 60 * scale * scale * scale, 1e-9));
    }
  }

  void cylinderIsTheExtrudedPolygon() {
    const Sketch s = loadExample("cylinder");
    const HullResult hull = closedHull(s);
    QVERIFY(hull.ok);
    const Stroke& circle = s.view(View::Top).strokes[0];
    const double A = std::abs(signedArea(circle.points));
    double perimeter = 0;
    for (int i = 0; i < circle.segmentCount(); ++i) perimeter += (circle.segmentEnd(i) - circle.segmentStart(i)).norm();
    const double h = 100;
    const TriMesh& m = hull.mesh.mesh;
    QVERIFY(isClosed(m) && isEdgeManifold(m));
    QVERIFY(relativelyEqual(enclosedVolume(m), A * h, 1e-9));
    QVERIFY(relativelyEqual(surfaceArea(m), 2 * A + perimeter * h, 1e-9));
  }

  void everyExampleHullIsClosedManifoldAndTagged_data() {
    QTest::addColumn<QString>("name");
    for (const auto& n : exampleNames()) QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void everyExampleHullIsClosedManifoldAndTagged() {
    QFETCH(QString, name);
    const HullResult hull = closedHull(loadExample(name.toStdString()));
    QVERIFY(hull.ok);
    const ModelMesh& model = hull.mesh;
    QVERIFY(isClosed(model.mesh));
    QVERIFY(isEdgeManifold(model.mesh));
    QVERIFY(enclosedVolume(model.mesh) > 0);  // outward orientation
    for (auto f : model.mesh.faces()) QVERIFY2(model.hullSource(f).count >= 1, "a hull face without a source segment");
  }

  void aSymmetricHullIsSplitAlongItsPlane_data() { everyExampleHullIsClosedManifoldAndTagged_data(); }
  void aSymmetricHullIsSplitAlongItsPlane() {
    // `symmetry: x`: the same closed solid, with every face on one side of x = 0 and the edges
    // where it crosses the plane split there (their new vertices exactly on it).
    QFETCH(QString, name);
    const HullResult whole = closedHull(loadExample(name.toStdString()));
    QVERIFY(whole.ok);
    ModelMesh split = whole.mesh;
    QVERIFY(hull::splitAtSymmetryPlane(split) > 0);
    const TriMesh& m = split.mesh;
    QVERIFY(isClosed(m) && isEdgeManifold(m));
    QVERIFY(relativelyEqual(enclosedVolume(m), enclosedVolume(whole.mesh.mesh), 1e-9));
    QVERIFY(relativelyEqual(surfaceArea(m), surfaceArea(whole.mesh.mesh), 1e-9));
    int on_plane = 0;
    for (auto v : m.vertices()) on_plane += hull::sideOfSymmetryPlane(toEigen(m.point(v))) == 0 && m.point(v)[0] == 0;
    QVERIFY(on_plane > 0);
    for (auto f : m.faces()) {
      int lo = 1, hi = -1;
      for (auto v : m.fv_range(f)) {
        const int s = hull::sideOfSymmetryPlane(toEigen(m.point(v)));
        lo = std::min(lo, s), hi = std::max(hi, s);
      }
      QVERIFY(!(lo < 0 && hi > 0));
      QVERIFY(split.hullSource(f).count >= 1);
    }
  }

  void projectionEqualsSilhouette_data() { everyExampleHullIsClosedManifoldAndTagged_data(); }
  void projectionEqualsSilhouette() {
    QFETCH(QString, name);
    const Sketch s = loadExample(name.toStdString());
    const HullResult hull = closedHull(s);
    QVERIFY(hull.ok);
    for (View v : kAllViews) {
      const double expected = silhouetteArea(s, v);
      if (expected == 0) continue;
      const double got = projectedArea(hull.mesh.mesh, v);
      QVERIFY2(relativelyEqual(got, expected, 1e-6),
               qPrintable(QString("%1 view: projection %2 mm2, silhouette %3 mm2").arg(viewName(v)).arg(got, 0, 'g', 12).arg(expected, 0, 'g', 12)));
    }
  }

  void provenanceCoversEverySegment_data() { everyExampleHullIsClosedManifoldAndTagged_data(); }
  void provenanceCoversEverySegment() {
    QFETCH(QString, name);
    const Sketch s = loadExample(name.toStdString());
    const HullResult hull = closedHull(s);
    QVERIFY(hull.ok);
    for (View v : kAllViews) {
      const auto& strokes = s.view(v).strokes;
      for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
        if (strokes[i].type != StrokeType::Silhouette) continue;
        for (int k = 0; k < strokes[i].segmentCount(); ++k) {
          const double gap = uncoveredLength(hull.mesh, v, strokes[i], i, k);
          QVERIFY2(gap <= 1e-6, qPrintable(QString("%1 segment %2: %3 mm uncovered").arg(strokes[i].id.c_str()).arg(k).arg(gap)));
        }
      }
    }
  }

  void cylinderSideWallsTouchOnlyAlongLines() {
    // The front rectangle's vertical edges meet the hull only along lines (x = +-r): no face
    // comes from them, yet the hull has edges there, which the zippering stage uses.
    const Sketch s = loadExample("cylinder");
    const HullResult hull = closedHull(s);
    QVERIFY(hull.ok);
    int from_right_edge = 0;
    for (auto f : hull.mesh.mesh.faces())
      from_right_edge += hull.mesh.hullSource(f).contains({View::Front, 0, 1}) ? 1 : 0;
    QCOMPARE(from_right_edge, 0);
    QCOMPARE(uncoveredLength(hull.mesh, View::Front, s.view(View::Front).strokes[0], 0, 1), 0.0);
  }

  void disjointViewsGiveAnError() {
    Sketch s = boxSketch(10, 10, 10);
    s.view(View::Top).strokes[0].points = rectangle(100, 100, 120, 120);
    Diagnostics diag;
    const HullResult hull = buildVisualHull(s, {}, diag);
    QVERIFY(!hull.ok);
    QCOMPARE(diag.errors.size(), size_t(1));
    QCOMPARE(std::string(codeName(diag.errors[0].code)), std::string("hull-empty"));
  }

  void holesAreSubtracted() {
    // A front outline with a handle opening: the hole's prism is removed from the solid.
    Sketch s = boxSketch(50, 20, 100);
    s.view(View::Top).strokes.clear();
    s.view(View::Front).strokes.push_back(makeStroke("f-handle", StrokeType::Silhouette, rectangle(-20, 60, 20, 80), true));
    const HullResult hull = closedHull(s);
    QVERIFY(hull.ok);
    QVERIFY(relativelyEqual(enclosedVolume(hull.mesh.mesh), (100.0 * 100 - 40 * 20) * 40, 1e-9));
    QVERIFY(isClosed(hull.mesh.mesh));
  }
};

QTEST_APPLESS_MAIN(TestVisualHull)
#include "test_visual_hull.moc"
