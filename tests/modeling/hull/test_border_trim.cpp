// Trimming the hull by borders: caps along the outline, crossing borders, the examples.
#include "hull/visual_hull.h"
#include "sketch/outline.h"
#include "support/examples.h"

#include <QtTest/QtTest>

using namespace sf;
using namespace sf::test;

namespace {

HullResult trimmedHull(const Sketch& sketch, Diagnostics& diag) { return buildVisualHull(sketch, HullOptions{true}, diag); }

HullResult trimmedHull(const Sketch& sketch) {
  Diagnostics diag;
  HullResult h = trimmedHull(sketch, diag);
  if (!h.ok) qWarning("%s", diag.errors.empty() ? "?" : diag.errors[0].message.c_str());
  return h;
}

// The area of the hull before trimming (mm^2).
double untrimmedArea(const Sketch& sketch) {
  Diagnostics diag;
  const HullResult closed = buildVisualHull(sketch, HullOptions{false}, diag);
  return closed.ok ? surfaceArea(closed.mesh.mesh) : -1;
}

void addBorder(Sketch& s, View v, const std::string& id, std::vector<Eigen::Vector2d> pts) {
  s.view(v).strokes.push_back(makeStroke(id, StrokeType::Border, std::move(pts), false));
}

// Lengths (mm) of the boundary loops and the z range of each.
struct Loop {
  double length = 0, zmin = 1e300, zmax = -1e300;
};
std::vector<Loop> boundaryLoops(const TriMesh& m) {
  std::vector<Loop> loops;
  std::vector<char> seen(m.n_halfedges(), 0);
  for (auto h : m.halfedges()) {
    if (!m.is_boundary(h) || seen[h.idx()]) continue;
    Loop loop;
    for (auto g = h; !seen[g.idx()]; g = m.next_halfedge_handle(g)) {
      seen[g.idx()] = 1;
      const auto p = m.point(m.from_vertex_handle(g)), q = m.point(m.to_vertex_handle(g));
      loop.length += (q - p).norm();
      loop.zmin = std::min(loop.zmin, p[2]);
      loop.zmax = std::max(loop.zmax, p[2]);
    }
    loops.push_back(loop);
  }
  std::sort(loops.begin(), loops.end(), [](const Loop& a, const Loop& b) { return a.zmin < b.zmin; });
  return loops;
}

bool hasFaceInPlaneZ(const TriMesh& m, double z) {
  for (auto f : m.faces()) {
    bool all = true;
    for (auto v : m.fv_range(f)) all = all && m.point(v)[2] == z;
    if (all) return true;
  }
  return false;
}

}  // namespace

class TestBorderTrim : public QObject {
  Q_OBJECT
 private slots:
  void cylinderLosesExactlyItsCaps() {
    const Sketch s = loadExample("cylinder");
    const HullResult hull = trimmedHull(s);
    QVERIFY(hull.ok);
    const Stroke& circle = s.view(View::Top).strokes[0];
    double perimeter = 0;
    for (int i = 0; i < circle.segmentCount(); ++i) perimeter += (circle.segmentEnd(i) - circle.segmentStart(i)).norm();
    const TriMesh& m = hull.mesh.mesh;
    QVERIFY(relativelyEqual(surfaceArea(m), perimeter * 100, 1e-9));
    QVERIFY(!hasFaceInPlaneZ(m, 0) && !hasFaceInPlaneZ(m, 100));
    QVERIFY(isEdgeManifold(m));
    const auto loops = boundaryLoops(m);
    QCOMPARE(loops.size(), size_t(2));
    for (const Loop& l : loops) QVERIFY(relativelyEqual(l.length, perimeter, 1e-9));
    QCOMPARE(loops[0].zmax, 0.0);
    QCOMPARE(loops[1].zmin, 100.0);
  }

  void bootLosesTopAndSole() {
    const Sketch s = loadExample("boot");
    const double closed = untrimmedArea(s);
    const HullResult hull = trimmedHull(s);
    QVERIFY(hull.ok && closed > 0);
    const TriMesh& m = hull.mesh.mesh;
    QVERIFY(isEdgeManifold(m));
    QVERIFY(!hasFaceInPlaneZ(m, 0) && !hasFaceInPlaneZ(m, 200));
    // The caps are the hull's sections at the sole and the top: front width x side depth there.
    const double sole = 96.0 * 260.0, top = 88.0 * 100.0;
    QVERIFY2(relativelyEqual(surfaceArea(m), closed - sole - top, 1e-9), qPrintable(QString::number(closed - surfaceArea(m), 'g', 12)));
    const auto loops = boundaryLoops(m);
    QCOMPARE(loops.size(), size_t(2));
    QCOMPARE(loops[0].zmin, 0.0);
    QCOMPARE(loops[0].zmax, 0.0);
    QCOMPARE(loops[1].zmin, 200.0);
    QCOMPARE(loops[1].zmax, 200.0);
    QVERIFY(relativelyEqual(loops[0].length, 2 * (96.0 + 260.0), 1e-9));
    QVERIFY(relativelyEqual(loops[1].length, 2 * (88.0 + 100.0), 1e-9));
  }

  void crossingBorderCutsOffTheSmallerSide() {
    // A 120 x 80 x 60 box; a front border across it at z = 40 overshooting both sides cuts off the top.
    Sketch s = boxSketch(60, 40, 60);
    addBorder(s, View::Front, "f-cut", {{-70, 40}, {0, 40}, {70, 40}});
    const HullResult hull = trimmedHull(s);
    QVERIFY(hull.ok);
    QVERIFY(relativelyEqual(surfaceArea(hull.mesh.mesh), 120.0 * 80 + 2 * (120.0 + 80.0) * 40, 1e-9));
    const auto loops = boundaryLoops(hull.mesh.mesh);
    QCOMPARE(loops.size(), size_t(1));
    QCOMPARE(loops[0].zmin, 40.0);
    QCOMPARE(loops[0].zmax, 40.0);

    // Low across the box, the smaller side is the bottom.
    Sketch low = boxSketch(60, 40, 60);
    addBorder(low, View::Front, "f-cut", {{70, 10}, {-70, 10}});
    const HullResult h2 = trimmedHull(low);
    QVERIFY(h2.ok);
    QVERIFY(relativelyEqual(surfaceArea(h2.mesh.mesh), 120.0 * 80 + 2 * (120.0 + 80.0) * 50, 1e-9));
  }

  void slantedBorderFollowsItsLine() {
    // Side view border from (y=-40, z=50) to (y=40, z=30), drawn from outside to outside:
    // the remaining walls are trapezoids, so the cut area is known exactly.
    Sketch s = boxSketch(60, 40, 60);
    addBorder(s, View::Side, "s-cut", {{-50, 52.5}, {50, 27.5}});
    const HullResult hull = trimmedHull(s);
    QVERIFY(hull.ok);
    const double sides = 2 * (80.0 * (50 + 30) / 2);        // the two side walls (x = +-60), trapezoids
    const double front_back = 120.0 * 50 + 120.0 * 30;      // front wall (y=-40) up to 50, back (y=40) up to 30
    QVERIFY2(relativelyEqual(surfaceArea(hull.mesh.mesh), 120.0 * 80 + sides + front_back, 1e-9),
             qPrintable(QString::number(surfaceArea(hull.mesh.mesh), 'g', 12)));
    QVERIFY(isEdgeManifold(hull.mesh.mesh));
  }

  void borderInsideTrimsNothingAndSaysSo() {
    Sketch s = boxSketch(60, 40, 60);
    addBorder(s, View::Front, "f-slit", {{-20, 30}, {20, 30}});
    Diagnostics diag;
    const HullResult hull = trimmedHull(s, diag);
    QVERIFY(hull.ok);
    QCOMPARE(hull.stats.removed_faces, 0);
    QCOMPARE(diag.warnings.size(), size_t(1));
    QCOMPARE(std::string(codeName(diag.warnings[0].code)), std::string("border-encloses-nothing"));
    QCOMPARE(diag.warnings[0].stroke, std::string("f-slit"));
  }

  void borderNearTheOutlineCountsAsOnIt() {
    // Drawn 0.3 mm below the top edge (within kBorderOnOutline_mm): the top cap goes.
    Sketch s = boxSketch(60, 40, 60);
    addBorder(s, View::Front, "f-top", {{-60, 59.7}, {60, 59.8}});
    const HullResult hull = trimmedHull(s);
    QVERIFY(hull.ok);
    QVERIFY(!hasFaceInPlaneZ(hull.mesh.mesh, 60));
  }

  void openingAlongPartOfASegmentStopsWhereTheBorderDoes() {
    // A zip along the box's top edge from x = -50 to 45 of the edge's -60 to 60: the opening is
    // that part of the lid, 95 x 80 mm, its rim 2 x (95 + 80) long, and the rest of the lid stays.
    Sketch s = boxSketch(60, 40, 60);
    addBorder(s, View::Front, "f-zip", {{-50, 60}, {45, 60}});
    const double closed = untrimmedArea(s);
    const HullResult hull = trimmedHull(s);
    QVERIFY(hull.ok && closed > 0);
    const TriMesh& m = hull.mesh.mesh;
    QVERIFY(isEdgeManifold(m));
    QVERIFY2(relativelyEqual(surfaceArea(m), closed - 95.0 * 80, 1e-9), qPrintable(QString::number(closed - surfaceArea(m), 'g', 12)));
    const auto loops = boundaryLoops(m);
    QCOMPARE(loops.size(), size_t(1));
    QVERIFY2(relativelyEqual(loops[0].length, 2 * (95.0 + 80), 1e-9), qPrintable(QString::number(loops[0].length, 'g', 12)));
    double xmin = 1e300, xmax = -1e300;
    for (auto v : m.vertices())
      if (m.is_boundary(v)) xmin = std::min(xmin, m.point(v)[0]), xmax = std::max(xmax, m.point(v)[0]);
    QCOMPARE(xmin, -50.0);
    QCOMPARE(xmax, 45.0);
  }

  void openingGoesOnWhereTheHullOnlyTouchesItsWall() {
    // A bag: the front's top is flat for |x| <= 10 at z = 100, the side's top a ridge reaching
    // z = 100 only at y = 0. An opening along the front's top leaves wedges of the front's walls
    // to trim either side of the flat; over the flat the hull only touches the front's wall along
    // the ridge, and the opening must go on along it as a cut, not stop at a bridge.
    Sketch s;
    s.view(View::Front).strokes.push_back(
        makeStroke("f-sil", StrokeType::Silhouette, {{-50, 0}, {50, 0}, {50, 80}, {10, 100}, {-10, 100}, {-50, 80}}, true));
    s.view(View::Side).strokes.push_back(makeStroke("s-sil", StrokeType::Silhouette, {{-30, 0}, {30, 0}, {30, 80}, {0, 100}, {-30, 80}}, true));
    addBorder(s, View::Front, "f-opening", {{50, 80}, {10, 100}, {-10, 100}, {-50, 80}});
    const HullResult hull = trimmedHull(s);
    QVERIFY(hull.ok);
    QVERIFY(isEdgeManifold(hull.mesh.mesh));
    QCOMPARE(hull.stats.cut_edges > 0, true);
    const auto loops = boundaryLoops(hull.mesh.mesh);
    QCOMPARE(loops.size(), size_t(1));
    QCOMPARE(loops[0].zmax, 100.0);
    // Both sides of the 20 mm ridge are on the loop (and the wedges' sides on to the shoulders).
    double on_ridge = 0;
    const TriMesh& m = hull.mesh.mesh;
    for (auto h : m.halfedges())
      if (m.is_boundary(h) && m.point(m.from_vertex_handle(h))[2] == 100 && m.point(m.to_vertex_handle(h))[2] == 100)
        on_ridge += (m.point(m.to_vertex_handle(h)) - m.point(m.from_vertex_handle(h))).norm();
    QVERIFY2(std::abs(on_ridge - 40) < 1e-9, qPrintable(QString::number(on_ridge, 'g', 12)));
  }

  void everyExampleIsAManifoldSurface_data() {
    QTest::addColumn<QString>("name");
    for (const auto& n : exampleNames()) QTest::newRow(n.c_str()) << QString::fromStdString(n);
  }
  void everyExampleIsAManifoldSurface() {
    QFETCH(QString, name);
    const HullResult hull = trimmedHull(loadExample(name.toStdString()));
    QVERIFY(hull.ok);
    QVERIFY(isEdgeManifold(hull.mesh.mesh));
    // The duffel, closed by its zip, has no border to open it: its hull stays closed.
    const bool bordered = name != "duffel";
    QCOMPARE(boundaryLoopCount(hull.mesh.mesh) >= 1, bordered);
    QCOMPARE(hull.stats.removed_faces > 0, bordered);
  }
};

QTEST_APPLESS_MAIN(TestBorderTrim)
#include "test_border_trim.moc"
