// The silhouette stages on their own, on the tessellated hull of a box [-30, 30] x [-20, 20] x
// [0, 30] (x right, y depth, z up), where every outline and every hull position is known exactly: the projection's area,
// zippering's s-edges (on their outline, the most protruding chosen), silhouette matching (a
// moved model back onto the hull to 1e-6 mm, free vertices too), the pull-back
// of a protrusion and the solver's gauge.
#include "hull/visual_hull.h"
#include "silhouette/projection.h"
#include "silhouette/silhouette_matching.h"
#include "silhouette/zippering.h"
#include "sketch/outline.h"
#include "sketch/view_frame.h"
#include "support/examples.h"
#include "tessellate/tessellation.h"

#include <QtTest/QtTest>

#include <set>

using namespace sf;
using namespace sf::test;

namespace {

constexpr double kW = 30, kD = 20, kH = 30;  // the box's half width, half depth and height (mm)

const Sketch& box() {
  static const Sketch sketch = boxSketch(kW, kD, kH);
  return sketch;
}

const Tessellation& boxTessellation() {
  static const Tessellation t = [] {
    Diagnostics diag;
    const HullResult hull = buildVisualHull(box(), HullOptions{}, diag);
    if (!hull.ok) qFatal("the box's hull failed");
    auto tess = tessellateHull(box(), hull.mesh, 6.0, diag);
    if (!tess) qFatal("the box's hull could not be tessellated");
    return *tess;
  }();
  return t;
}

// How far outside the stroke's outline a point projects in the stroke's view (canvas mm; <= 0
// inside).
double beyondOutline(const StrokeRef& stroke, const Eigen::Vector3d& p) {
  const Stroke& s = strokeAt(box(), stroke);
  const Eigen::Vector2d q = ViewFrame::of(stroke.view).toCanvas(p);
  const double d = distanceToPolyline(s.points, true, q);
  return locate(s.points, q) == Side::Outside ? d : -d;
}

}  // namespace

class TestSilhouetteMatching : public QObject {
  Q_OBJECT
 private slots:
  void projectedAreaCountsOverlapsOnce() {
    // The box's surface seen from the front: its front and back walls cover each other, its
    // side walls are seen edge-on: exactly 60 x 30 mm.
    const TriMesh& H = boxTessellation().mesh.mesh;
    QVERIFY(std::abs(projectedArea(H, View::Front) - 2 * kW * kH) <= 1e-9 * 2 * kW * kH);
    QVERIFY(std::abs(projectedArea(H, View::Side) - 2 * kD * kH) <= 1e-9 * 2 * kD * kH);
    QVERIFY(std::abs(projectedArea(H, View::Top) - 4 * kW * kD) <= 1e-9 * 4 * kW * kD);
    // Two unit squares (two triangles each) overlapping by half, in parallel planes.
    TriMesh m;
    auto square = [&](double x0, double z) {
      const auto a = m.add_vertex({x0, 0, z}), b = m.add_vertex({x0 + 1, 0, z}), c = m.add_vertex({x0 + 1, 1, z}),
                 d = m.add_vertex({x0, 1, z});
      m.add_face(a, b, c), m.add_face(a, c, d);
    };
    square(0, 0);
    square(0.5, 3);
    QVERIFY(std::abs(projectedArea(m, View::Top) - 1.5) <= 1e-12);
    QVERIFY(std::abs(projectedArea(m, View::Front)) <= 1e-12);  // edge-on
  }

  void sEdgesOnTheHullLieOnTheirOutline() {
    const Tessellation& t = boxTessellation();
    const auto selection = SilhouetteCandidates(box(), t.mesh.mesh).select(t.hull_position);
    QCOMPARE(selection.size(), size_t(3));  // one per silhouette stroke
    for (const StrokeSelection& s : selection) {
      const std::string& id = strokeAt(box(), s.stroke).id;
      QVERIFY2(!s.edges.empty(), id.c_str());
      QVERIFY2(s.uncovered_mm <= 1e-9, id.c_str());
      const Stroke& stroke = strokeAt(box(), s.stroke);
      double spanned = 0;
      for (const SilhouetteEdge& e : s.edges) {
        for (int v : {e.a, e.b}) {
          const Eigen::Vector2d q = ViewFrame::of(s.stroke.view).toCanvas(t.hull_position[static_cast<size_t>(v)]);
          QVERIFY2(distanceToPolyline(stroke.points, true, q) <= 1e-9, id.c_str());
        }
        spanned += (ViewFrame::of(s.stroke.view).toCanvas(t.hull_position[static_cast<size_t>(e.a)]) -
                    ViewFrame::of(s.stroke.view).toCanvas(t.hull_position[static_cast<size_t>(e.b)]))
                       .norm();
      }
      // The edges overlap and cover the outline: together at least its perimeter.
      const double perimeter = PolylineArclength(stroke.points, true).total();
      QVERIFY2(spanned >= perimeter - 1e-6, qPrintable(QString("%1: %2 of %3 mm").arg(id.c_str()).arg(spanned).arg(perimeter)));
    }
  }

  void theMostProtrudingCandidateIsSelected_data() {
    QTest::addColumn<double>("toward");  // the side of the wall x = 30 pushed out most: y = toward * 20 mm
    QTest::newRow("back") << 1.0;
    QTest::newRow("front") << -1.0;
  }
  void theMostProtrudingCandidateIsSelected() {
    // The wall x = 30 is all candidates of the front outline's right side. Pushed outward by
    // 1 + toward * y / 40 mm, its edges protrude most (eq. 1: 1.5 mm) along its rim y = toward *
    // 20 (the box's corner line), so there the marching line takes those, all the way up.
    QFETCH(double, toward);
    const Tessellation& t = boxTessellation();
    std::vector<Eigen::Vector3d> M = t.hull_position;
    for (auto& p : M)
      if (std::abs(p.x() - kW) <= 1e-9) p.x() += 1 + toward * p.y() / (2 * kD);
    const StrokeSelection front = SilhouetteCandidates(box(), t.mesh.mesh).select(M)[0];
    QCOMPARE(front.stroke.view, View::Front);
    double up_the_wall = 0;
    for (const SilhouetteEdge& e : front.edges) {
      const Eigen::Vector3d a = t.hull_position[static_cast<size_t>(e.a)], b = t.hull_position[static_cast<size_t>(e.b)];
      if (std::abs(a.x() - kW) > 1e-9 || std::abs(b.x() - kW) > 1e-9 || std::abs(a.z() - b.z()) <= 1e-9) continue;
      QVERIFY2(std::abs(a.y() - toward * kD) <= 1e-9 && std::abs(b.y() - toward * kD) <= 1e-9,
               qPrintable(QString("an s-edge at y = %1, %2").arg(a.y()).arg(b.y())));
      up_the_wall += std::abs(a.z() - b.z());
    }
    QVERIFY2(std::abs(up_the_wall - kH) <= 1e-9, qPrintable(QString::number(up_the_wall)));
  }

  void matchingPutsTheSEdgesBackOnTheirOutlines() {
    // The draft moved by (3, -2, 4) mm: the s-edges go back to their hull positions in their
    // views' coordinates, and as the moved mesh has the hull's shape (the identity targets' rest),
    // every other vertex follows them onto the hull too, to 1e-6 mm.
    const Tessellation& t = boxTessellation();
    const TriMesh& H = t.mesh.mesh;
    std::vector<Eigen::Vector3d> moved = t.hull_position;
    for (auto& p : moved) p += Eigen::Vector3d(3, -2, 4);
    TriMesh M = H;
    setVertexPositions(M, moved);
    const auto selection = SilhouetteCandidates(box(), H).select(moved);
    As2DAsPossibleSolver solver;
    Diagnostics diag;
    const auto matched = matchSilhouettes(solver, M, H, selection, t.constraints, diag);
    QVERIFY(matched.has_value());
    QVERIFY(diag.errors.empty());
    std::set<int> held;
    for (const StrokeSelection& s : selection)
      for (const SilhouetteEdge& e : s.edges) held.insert(e.a), held.insert(e.b);
    double worst_free = 0;
    int free = 0;
    for (size_t v = 0; v < moved.size(); ++v) {
      if (held.count(static_cast<int>(v)) || t.constraints[v].kind != VertexConstraint::Kind::Free) continue;
      worst_free = std::max(worst_free, ((*matched)[v] - t.hull_position[v]).norm());
      ++free;
    }
    QVERIFY(free > 20);
    QVERIFY2(worst_free <= 1e-6, qPrintable(QString::number(worst_free)));
    // With no s-edge and no constraint, only the gauge holds it (one vertex where it is): the
    // mesh stays where it was moved: the pull above comes from the s-edges and the corner lines.
    std::vector<VertexConstraint> none(t.constraints.size());
    const auto adrift = matchSilhouettes(solver, M, H, {}, none, diag);
    QVERIFY(adrift.has_value());
    for (size_t v = 0; v < moved.size(); ++v) QVERIFY(((*adrift)[v] - moved[v]).norm() <= 1e-6);
  }

  void aProtrusionIsPulledBackInside() {
    // A vertex in the middle of the wall x = 30 pushed 2 mm beyond the front and top outlines.
    const Tessellation& t = boxTessellation();
    const TriMesh& H = t.mesh.mesh;
    // The s-edges (of the draft) are held where they are; the vertex is none of theirs.
    const auto selection = SilhouetteCandidates(box(), H).select(t.hull_position);
    std::set<int> held;
    for (const StrokeSelection& s : selection)
      for (const SilhouetteEdge& e : s.edges) held.insert(e.a), held.insert(e.b);
    int pushed = -1;
    for (auto v : H.vertices()) {
      const Eigen::Vector3d p = t.hull_position[static_cast<size_t>(v.idx())];
      if (std::abs(p.x() - kW) <= 1e-9 && std::abs(p.y()) < kD / 2 && std::abs(p.z() - kH / 2) < kH / 4 && !held.count(v.idx()) &&
          t.constraints[static_cast<size_t>(v.idx())].kind == VertexConstraint::Kind::Free) {
        pushed = v.idx();
        break;
      }
    }
    QVERIFY(pushed >= 0);
    std::vector<Eigen::Vector3d> draft = t.hull_position;
    draft[static_cast<size_t>(pushed)].x() += 2;
    TriMesh M = H;
    setVertexPositions(M, draft);
    const StrokeRef front{View::Front, 0}, top{View::Top, 0};
    QVERIFY(beyondOutline(front, draft[static_cast<size_t>(pushed)]) > 1.9);
    As2DAsPossibleSolver solver;
    const int rounds = pullBackProtrusions(solver, M, H, box(), selection, t.constraints, 0.01, 8);
    QVERIFY(rounds >= 1);
    double worst = -1e300;
    for (const auto& p : vertexPositions(M)) worst = std::max({worst, beyondOutline(front, p), beyondOutline(top, p)});
    QVERIFY2(worst <= 0.01, qPrintable(QString::number(worst)));
  }

  void theGaugeHoldsEachFreeCoordinateOncePerPiece() {
    // Two triangles apart: each piece gets its three coordinates held at one vertex; a piece
    // whose x is held already gets only y and z.
    TriMesh m;
    std::vector<TriMesh::VertexHandle> v;
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(5, 0, 0),
                                     Eigen::Vector3d(6, 0, 0), Eigen::Vector3d(5, 1, 0)})
      v.push_back(m.add_vertex({p.x(), p.y(), p.z()}));
    m.add_face(v[0], v[1], v[2]);
    m.add_face(v[3], v[4], v[5]);
    auto held = [](const FixedCoordinates& f) {
      int n = 0;
      for (const auto& c : f.fixed) n += c[0] + c[1] + c[2];
      return n;
    };
    FixedCoordinates free(6);
    fixGauge(free, m);
    QCOMPARE(held(free), 6);
    FixedCoordinates one(6);
    one.fix(4, 0, 6.0);
    fixGauge(one, m);
    QCOMPARE(held(one), 6);  // x held by vertex 4: the second piece adds y and z only
    QCOMPARE(one.value[4].x(), 6.0);
    // With the gauge, a solve with identity targets leaves the triangles as they are.
    As2DAsPossibleSolver solver;
    Diagnostics diag;
    const auto out = solver.solve(m, std::vector<Eigen::Matrix3d>(2, Eigen::Matrix3d::Identity()), free, diag);
    QVERIFY(out.has_value() && diag.errors.empty());
    for (auto h : m.vertices()) QVERIFY(((*out)[static_cast<size_t>(h.idx())] - toEigen(m.point(h))).norm() <= 1e-9);
  }
};

QTEST_APPLESS_MAIN(TestSilhouetteMatching)
#include "test_silhouette_matching.moc"
