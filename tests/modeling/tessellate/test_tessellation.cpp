// The feature-aware tessellation and the draft model, over every example.
//
// Over 450 lines: the tessellation's invariants over every example (data-driven cases) and one
// case per feature-laying rule, sharing the examples' cached results.
#include "develop/angle_defect.h"
#include "hull/visual_hull.h"
#include "mesh/mirror_symmetry.h"
#include "mesh/quiet_openmesh.h"
#include "pipeline/pipeline.h"
#include "sketch/conditioning.h"
#include "sketch/outline.h"
#include "sketch/symmetry.h"
#include "sketch/view_frame.h"
#include "support/examples.h"
#include "tessellate/crease_seams.h"
#include "tessellate/feature_curves.h"
#include "tessellate/hull_sheets.h"
#include "tessellate/panels.h"
#include "tessellate/sheet_mesher.h"
#include "unfold/panel_cut.h"

#include <QtTest/QtTest>

#include <QElapsedTimer>

#include <OpenMesh/Core/System/omstream.hh>

#include <iostream>
#include <sstream>

#include <map>

using namespace sf;
using namespace sf::test;

namespace {

// This suite checks the tessellation and the draft model.
const PipelineResult& resultFor(const std::string& name) { return exampleResult(name, true); }

// The draft model of a project in tests/data/regression.
PipelineResult draftOf(const std::string& file) {
  PipelineOptions o;
  o.initialize_only = true;
  return runPipeline(loadRegression(file), o);
}

double shortestEdge(const TriMesh& m) {
  double shortest = std::numeric_limits<double>::infinity();
  for (auto e : m.edges()) shortest = std::min(shortest, static_cast<double>(m.calc_edge_length(e)));
  return shortest;
}

double strokeLength(const Stroke& s) {
  double l = 0;
  for (int k = 0; k < s.segmentCount(); ++k) l += (s.segmentEnd(k) - s.segmentStart(k)).norm();
  return l;
}

// Length of the part of the stroke inside its view's silhouettes, sampled every 0.1 mm.
double lengthInsideSilhouette(const Sketch& sketch, View v, const Stroke& s) {
  std::vector<Outline> outlines;
  for (const Stroke& o : sketch.view(v).strokes)
    if (o.type == StrokeType::Silhouette) outlines.push_back(Outline::fromStroke(o));
  double inside = 0;
  for (int k = 0; k < s.segmentCount(); ++k) {
    const Eigen::Vector2d a = s.segmentStart(k), b = s.segmentEnd(k);
    const int n = std::max(1, static_cast<int>((b - a).norm() / 0.1));
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d q = a + (b - a) * ((i + 0.5) / n);
      for (const Outline& o : outlines)
        if (locate(o.points, q) == Side::Inside) {
          inside += (b - a).norm() / n;
          break;
        }
    }
  }
  return inside;
}

void examplesData() {
  QTest::addColumn<QString>("name");
  for (const auto& n : exampleNames()) QTest::newRow(n.c_str()) << QString::fromStdString(n);
}

}  // namespace

class TestTessellation : public QObject {
  Q_OBJECT
 private slots:
  void openMeshSaysNothingOnceSilenced() {
    // OpenMesh writes its complaints (a face it cannot add) to the terminal through std::cerr;
    // silenced, as the front ends do before a run, it writes nothing.
    std::ostringstream captured;
    std::streambuf* terminal = std::cerr.rdbuf(captured.rdbuf());
    omerr() << "PolyMeshT::add_face: complex edge" << std::endl;
    const std::string before = captured.str();
    silenceOpenMesh();
    omerr() << "PolyMeshT::add_face: complex edge" << std::endl;
    std::cerr.rdbuf(terminal);
    QVERIFY2(before.find("complex edge") != std::string::npos, before.c_str());
    QCOMPARE(captured.str(), before);
  }

  void featuresAreChainsOfMeshEdgesMatchingTheirStrokes_data() { examplesData(); }
  void featuresAreChainsOfMeshEdgesMatchingTheirStrokes() {
    QFETCH(QString, name);
    const Sketch sketch = loadExample(name.toStdString());
    const PipelineResult& r = resultFor(name.toStdString());
    QVERIFY(r.ok);
    const ModelMesh& M = r.model;
    for (View v : kAllViews) {
      const auto& strokes = sketch.view(v).strokes;
      for (int i = 0; i < static_cast<int>(strokes.size()); ++i) {
        const Stroke& s = strokes[i];
        if (s.type != StrokeType::Seam && s.type != StrokeType::Fold) continue;
        const StrokeRef ref{v, i};
        const ViewFrame frame = ViewFrame::of(v);
        std::vector<std::pair<double, double>> spans;
        for (auto e : M.mesh.edges()) {
          const FeatureTag& tag = M.feature(e);
          if (!(tag.stroke == ref) && !(tag.partner == ref)) continue;
          QCOMPARE(tag.type, s.type);  // every feature edge knows its stroke
          const auto h = M.mesh.halfedge_handle(e, 0);
          const auto [ta, da] = locateOnStroke(s, frame.toCanvas(toEigen(M.mesh.point(M.mesh.from_vertex_handle(h)))));
          const auto [tb, db] = locateOnStroke(s, frame.toCanvas(toEigen(M.mesh.point(M.mesh.to_vertex_handle(h)))));  // (arclength, distance)
          QVERIFY2(da <= 1e-6 && db <= 1e-6, qPrintable(QString("%1: a vertex lies %2 mm off its stroke").arg(s.id.c_str()).arg(std::max(da, db))));
          spans.push_back({std::min(ta, tb), std::max(ta, tb)});
        }
        QVERIFY2(!spans.empty(), s.id.c_str());
        // The edges cover the stroke without gaps wherever it lies on the model.
        std::sort(spans.begin(), spans.end());
        double reach = spans.front().second, covered = spans.front().second - spans.front().first, gaps = 0;
        for (const auto& [lo, hi] : spans) {
          if (lo > reach + 1e-6) gaps += lo - reach;
          covered += std::max(0.0, hi - std::max(lo, reach));
          reach = std::max(reach, hi);
        }
        QVERIFY2(gaps <= 1e-6, qPrintable(QString("%1: %2 mm not covered between its edges").arg(s.id.c_str()).arg(gaps)));
        const double needed = lengthInsideSilhouette(sketch, v, s);
        QVERIFY2(covered >= needed - 0.2 && covered <= strokeLength(s) + 1e-6,
                 qPrintable(QString("%1: %2 mm covered of %3 mm inside the outline").arg(s.id.c_str()).arg(covered).arg(needed)));
      }
    }
  }

  void aSymmetricDesignIsMeshedAsMirrorImages() {
    // `symmetry: x`: the tessellation is its own mirror image, vertex for vertex: every vertex's
    // image is its reflection exactly, every face's image is a face (turned to face out), every
    // feature edge's image carries the mirror stroke; the draft model keeps the symmetry.
    Sketch sketch = loadExample("boot");
    sketch.symmetry = Symmetry::X;
    PipelineOptions o;
    o.initialize_only = true;
    const PipelineResult r = runPipeline(sketch, o);
    QVERIFY(r.ok && r.diag.ok());
    const ModelMesh& T = r.tessellation.mesh;
    const std::vector<int>& mirror = r.tessellation.mirror;
    QCOMPARE(mirror.size(), T.mesh.n_vertices());
    int on_plane = 0;
    for (size_t i = 0; i < mirror.size(); ++i) {
      QCOMPARE(static_cast<size_t>(mirror[static_cast<size_t>(mirror[i])]), i);
      const Eigen::Vector3d p = toEigen(T.mesh.point(TriMesh::VertexHandle(static_cast<int>(i))));
      QVERIFY(p == reflectedInX(toEigen(T.mesh.point(TriMesh::VertexHandle(mirror[i])))));
      QVERIFY(r.tessellation.hull_position[i] == reflectedInX(r.tessellation.hull_position[static_cast<size_t>(mirror[i])]));
      on_plane += mirror[i] == static_cast<int>(i);
    }
    QVERIFY(on_plane > 0);
    auto image = [&](TriMesh::VertexHandle v) { return TriMesh::VertexHandle(mirror[static_cast<size_t>(v.idx())]); };
    for (auto f : T.mesh.faces()) {
      std::vector<TriMesh::VertexHandle> c;
      for (auto v : T.mesh.fv_range(f)) c.push_back(v);
      const auto h = T.mesh.find_halfedge(image(c[1]), image(c[0]));
      QVERIFY(h.is_valid() && T.mesh.face_handle(h).is_valid());
      QCOMPARE(T.mesh.to_vertex_handle(T.mesh.next_halfedge_handle(h)), image(c[2]));
    }
    int features = 0;
    for (auto e : T.mesh.edges()) {
      const FeatureTag& tag = T.feature(e);
      if (!tag.valid()) continue;
      ++features;
      const auto h = T.mesh.halfedge_handle(e, 0);
      const auto g = T.mesh.find_halfedge(image(T.mesh.from_vertex_handle(h)), image(T.mesh.to_vertex_handle(h)));
      QVERIFY(g.is_valid());
      QVERIFY(T.feature(T.mesh.edge_handle(g)).stroke == mirrorStroke(r.sketch, tag.stroke));
    }
    QVERIFY(features > 0);
    QVERIFY(asymmetry_mm(r.model.mesh, mirror) <= 1e-9);
  }

  void everyBoundaryEdgeIsABorder_data() { examplesData(); }
  void everyBoundaryEdgeIsABorder() {
    QFETCH(QString, name);
    const ModelMesh& M = resultFor(name.toStdString()).model;
    for (auto e : M.mesh.edges())
      if (M.mesh.is_boundary(e)) {
        QVERIFY(M.feature(e).valid());
        QCOMPARE(M.feature(e).type, StrokeType::Border);
      }
  }

  void hullPositionsLieOnTheTrimmedHull_data() { examplesData(); }
  void hullPositionsLieOnTheTrimmedHull() {
    QFETCH(QString, name);
    const Sketch sketch = loadExample(name.toStdString());
    const PipelineResult& r = resultFor(name.toStdString());
    // H's vertices lie on the walls of the silhouettes: their projection into a view holding
    // silhouettes is inside or on that view's outline, and on it for at least one view.
    std::array<std::vector<Outline>, 3> outlines;
    for (View v : kAllViews)
      for (const Stroke& s : sketch.view(v).strokes)
        if (s.type == StrokeType::Silhouette) outlines[static_cast<size_t>(v)].push_back(Outline::fromStroke(s));
    for (const auto& p : r.tessellation.hull_position) {
      bool on_some_wall = false;
      for (View v : kAllViews) {
        const auto& os = outlines[static_cast<size_t>(v)];
        if (os.empty()) continue;
        const Eigen::Vector2d q = ViewFrame::of(v).toCanvas(p);
        double d = 1e300;
        bool inside = false;
        for (const Outline& o : os) {
          d = std::min(d, distanceToPolyline(o.points, true, q));
          inside = inside || locate(o.points, q) != Side::Outside;
        }
        QVERIFY2(inside || d <= 1e-9, qPrintable(QString("a hull vertex is %1 mm outside the %2 outline").arg(d).arg(viewName(v))));
        on_some_wall = on_some_wall || d <= 1e-9;
      }
      QVERIFY(on_some_wall);
    }
  }

  void facesKnowTheirSilhouetteStroke_data() { examplesData(); }
  void facesKnowTheirSilhouetteStroke() {
    // Each face of H lies on the prism wall of the silhouette stroke it records (H(S)).
    QFETCH(QString, name);
    const Sketch sketch = loadExample(name.toStdString());
    const ModelMesh& H = resultFor(name.toStdString()).tessellation.mesh;
    for (auto f : H.mesh.faces()) {
      const HullSource& src = H.hullSource(f);
      QCOMPARE(src.count, 1);
      const SegmentRef& s = src.segments[0];
      const Stroke& stroke = strokeAt(sketch, {s.view, s.stroke});
      QCOMPARE(stroke.type, StrokeType::Silhouette);
      QVERIFY(s.segment >= 0 && s.segment < stroke.segmentCount());
      for (auto v : H.mesh.fv_range(f))
        QVERIFY(distanceToPolyline(stroke.points, true, ViewFrame::of(s.view).toCanvas(toEigen(H.mesh.point(v)))) <= 1e-9);
    }
  }

  void panelsFollowTheSeams() {
    // The cylinder: one seam from rim to rim opens the tube into one disk.
    const ModelMesh& cylinder = resultFor("cylinder").model;
    std::set<int> panels;
    for (auto f : cylinder.mesh.faces()) panels.insert(cylinder.panel(f));
    QCOMPARE(panels.size(), size_t(1));
    QVERIFY(cutPanels(cylinder).at(0).isDisk());
    // The boot: two seams from the top opening to the sole cut the tube into two disks.
    const ModelMesh& boot = resultFor("boot").model;
    panels.clear();
    for (auto f : boot.mesh.faces()) panels.insert(boot.panel(f));
    QCOMPARE(panels.size(), size_t(2));
    for (const PanelMesh& p : cutPanels(boot)) QVERIFY(p.isDisk());
    // The doctor bag: its closed seam along the side outline cuts the body from the two end
    // gussets, three disks (the body opened at the top).
    const ModelMesh& bag = resultFor("doctor-bag").model;
    panels.clear();
    for (auto f : bag.mesh.faces()) panels.insert(bag.panel(f));
    QCOMPARE(panels.size(), size_t(3));
    for (const PanelMesh& p : cutPanels(bag)) QVERIFY(p.isDisk());
  }

  void seamEndingOnALevelSoleReachesIt() {
    // A traced knee-high boot (the corpus's knee-high-boot-1-traced): conditioning levels its
    // sole in both views, so the hull's sole is one plane and the side view's ray at the seam's
    // last point, on the sole, grazes the hull. The seam must still reach the sole and open the
    // shaft into one disk (before, the grazing miss ended it at its last crease crossing, 8 mm
    // up: a slit, and a panel that is not a disk).
    const PipelineResult r = draftOf("knee-high-traced-level-sole.sfold");
    QVERIFY2(r.ok, r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
    const std::vector<PanelMesh> panels = cutPanels(r.model);
    QCOMPARE(panels.size(), size_t(1));
    QVERIFY(panels[0].isDisk());
  }

  void aSeamGoesOnOverWhatItsViewCannotSee() {
    // A boot-like solid: the side view's foot (80 mm either way, 30 mm high) has a 3 mm bump
    // 20-60 mm out, in front of the shaft (40 mm wide, 80 mm high). A front seam from the top
    // down to the sole sees the shaft's front down to the bump's height, then the bump: the
    // shaft below that and the dip behind the bump are hidden. The seam goes on over them along
    // the section x = 0 (an ankle boot's front seam was laid in two runs and split nothing):
    // one curve, 50 + 20 + 2 sqrt(20^2 + 3^2) + 30 mm long, every point on the stroke.
    Sketch s;
    s.view(View::Front).present = s.view(View::Side).present = true;
    s.view(View::Front).strokes.push_back(makeStroke("f-sil", StrokeType::Silhouette, rectangle(-30, 0, 30, 80), true));
    s.view(View::Side).strokes.push_back(makeStroke(
        "s-sil", StrokeType::Silhouette,
        {{-80, 0}, {80, 0}, {80, 30}, {60, 33}, {40, 30}, {20, 30}, {20, 80}, {-20, 80}, {-20, 30}, {-40, 30}, {-60, 33}, {-80, 30}},
        true));
    s.view(View::Front).strokes.push_back(makeStroke("f-seam", StrokeType::Seam, {{0, 80}, {0, 0}}, false));
    Diagnostics diag;
    const HullResult hull = buildVisualHull(s, HullOptions{}, diag);
    QVERIFY(hull.ok);
    const std::vector<FeatureCurve> curves = layFeatureCurves(s, hull.mesh, findSheets(s, hull.mesh, 4.0), diag);
    QCOMPARE(curves.size(), size_t(1));
    double length = 0;
    for (size_t k = 0; k + 1 < curves[0].points.size(); ++k) length += (curves[0].points[k + 1].position - curves[0].points[k].position).norm();
    const double expected = 50 + 20 + 2 * std::sqrt(20.0 * 20 + 3 * 3) + 30;
    QVERIFY2(std::abs(length - expected) < 1e-9, qPrintable(QString("%1 mm, not %2").arg(length, 0, 'f', 9).arg(expected, 0, 'f', 9)));
    QCOMPARE(curves[0].segment_face.size(), curves[0].points.size() - 1);
    const ViewFrame front = ViewFrame::of(View::Front);
    for (const FeaturePoint& p : curves[0].points)
      QVERIFY2(std::abs(front.toCanvas(p.position).x()) < 1e-9, qPrintable(QString::number(front.toCanvas(p.position).x())));
  }

  void aSeamDrawnFromAnApexStartsThere() {
    // A traced dome cap (from the corpus), conditioned: both views' apexes at 0 and one height,
    // so the hull's top is one vertex, the crown. The front view's ray onto the front gore's top
    // end runs in the planes of the faces either side of the apex, and CGAL gave back a segment
    // reaching out to the ray's origin, far in front of the model: the point was dropped and
    // the gore started at the next crease, 11 mm down. It starts at the crown.
    const Sketch s = asModelled(loadRegression("dome-cap-traced-gores-meet.sfold"));
    Diagnostics diag;
    const HullResult hull = buildVisualHull(s, HullOptions{}, diag);
    QVERIFY(hull.ok);
    int crown = 0;
    for (auto v : hull.mesh.mesh.vertices())
      if (hull.mesh.mesh.point(v)[2] > hull.mesh.mesh.point(TriMesh::VertexHandle(crown))[2]) crown = v.idx();
    const std::vector<FeatureCurve> curves = layFeatureCurves(s, hull.mesh, findSheets(s, hull.mesh, 4.0), diag);
    int gores = 0;
    for (const FeatureCurve& c : curves) {
      ++gores;
      QCOMPARE(c.points.front().hull_vertex, crown);
    }
    QCOMPARE(gores, 2);  // the front's and the side's, one curve each
  }

  void aPairedSeamAlongTheOutlineCutsItsOwnCorner() {
    // A box's four vertical corners, each drawn as a pair: a front stroke at x = ±60 and a side
    // stroke at y = ±40. The front strokes run along the front outline's sides, whose walls
    // (x = ±60) meet the side view's walls at two corners each, the near one (y = -40) and the
    // far one; the pair says which. Each stroke cuts its own corner, every edge of it.
    Sketch s = boxSketch(60, 40, 60);
    for (const double x : {60.0, -60.0})
      for (const double y : {40.0, -40.0})
        addFrontSidePair(s, StrokeType::Seam, "corner" + std::to_string(int(x)) + std::to_string(int(y)), {{x, 60}, {x, 0}},
                         {{y, 60}, {y, 0}});
    Diagnostics diag;
    const HullResult hull = buildVisualHull(s, HullOptions{}, diag);
    QVERIFY(hull.ok);
    const std::vector<CreaseSeam> creases = findCreaseSeams(s, hull.mesh, diag);
    QCOMPARE(creases.size(), size_t(4));
    std::set<std::pair<int, int>> corners;
    const TriMesh& m = hull.mesh.mesh;
    for (const CreaseSeam& c : creases) {
      const Stroke& front = strokeAt(s, c.stroke);
      const Stroke& side = strokeAt(s, c.partner);
      QCOMPARE(c.side, side.points[0].x() < 0 ? CreaseSide::Near : CreaseSide::Far);
      const Eigen::Vector2d corner(front.points[0].x(), side.points[0].x());
      corners.insert({int(corner.x()), int(corner.y())});
      QVERIFY(!c.hull_edges.empty());
      double length = 0;
      for (int e : c.hull_edges) {
        const auto h = m.halfedge_handle(TriMesh::EdgeHandle(e), 0);
        for (auto v : {m.from_vertex_handle(h), m.to_vertex_handle(h)})
          QVERIFY2((toEigen(m.point(v)).head<2>() - corner).norm() <= 1e-9, front.id.c_str());
        length += m.calc_edge_length(TriMesh::EdgeHandle(e));
      }
      QVERIFY2(std::abs(length - 60) <= 1e-9, qPrintable(QString("%1: %2 mm").arg(front.id.c_str()).arg(length)));
    }
    QCOMPARE(corners.size(), size_t(4));
  }

  void aSeamAlongALineTheSheetsShareIsLaidItsWholeLength() {
    // A box whose top view has its corners cut off by 10 mm: the front sees the corner lines
    // between the top outline's front side and its chamfers at x = -+50, inside its silhouette.
    // A seam drawn down one of them runs along that line of the hull, which the sheets are
    // meshed on: it is the line's mesh edges, all 60 mm of it, and none off it.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Top).strokes[0].points = {{-50, -40}, {50, -40}, {60, -30}, {60, 30}, {50, 40}, {-50, 40}, {-60, 30}, {-60, -30}};
    // The side outline's front edge in two segments: the line is two hull edges, end to end.
    s.view(View::Side).strokes[0].points = {{-40, 0}, {40, 0}, {40, 60}, {-40, 60}, {-40, 25}};
    s.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, {{-60, 60}, {60, 60}}, false));
    s.view(View::Front).strokes.push_back(makeStroke("f-line", StrokeType::Seam, {{50, 60}, {50, 0}}, false));
    const PipelineResult r = runPipeline(s, PipelineOptions{.initialize_only = true});
    QVERIFY2(r.ok, r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
    const ModelMesh& H = r.tessellation.mesh;
    double length = 0;
    for (auto e : H.mesh.edges()) {
      if (!H.feature(e).valid() || strokeAt(r.sketch, H.feature(e).stroke).id != "f-line") continue;
      const auto h = H.mesh.halfedge_handle(e, 0);
      for (auto v : {H.mesh.from_vertex_handle(h), H.mesh.to_vertex_handle(h)}) {
        const Eigen::Vector3d p = r.tessellation.hull_position[static_cast<size_t>(v.idx())];
        QVERIFY2(std::abs(p.x() - 50) <= 1e-9 && std::abs(p.y() + 40) <= 1e-9, qPrintable(QString("(%1, %2, %3)").arg(p.x()).arg(p.y()).arg(p.z())));
      }
      length += (r.tessellation.hull_position[static_cast<size_t>(H.mesh.from_vertex_handle(h).idx())] -
                 r.tessellation.hull_position[static_cast<size_t>(H.mesh.to_vertex_handle(h).idx())]).norm();
    }
    QVERIFY2(std::abs(length - 60) <= 1e-6, qPrintable(QString::number(length)));
  }

  void aBoxCutAtItsCornersUnfoldsExactly() {
    // Rectangles in all three views, an open top, and a seam down each vertical corner: the
    // hull is a box, flat walls meeting at creases (the outlines' corners drawn on along each
    // view's depth), and cut at its corners it unfolds into a cross. Smoothing had rounded the
    // creases into doubly curved blends, and the pattern came out 0.6 % too large with edges
    // 3 % off their lengths. The creases stay: the one piece is exact.
    Sketch s = boxSketch(60, 40, 60);
    s.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, {{-60, 60}, {60, 60}}, false));
    for (const double x : {60.0, -60.0})
      for (const double y : {40.0, -40.0})
        addFrontSidePair(s, StrokeType::Seam, "corner" + std::to_string(int(x)) + std::to_string(int(y)), {{x, 63}, {x, 0}},
                         {{y, 63}, {y, 0}});
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    // Every vertex on a crease is where the hull has it.
    int on_creases = 0;
    for (auto v : r.model.mesh.vertices()) {
      const Eigen::Vector3d p = toEigen(r.model.mesh.point(v));
      const Eigen::Vector3d& hull = r.tessellation.hull_position[v.idx()];
      const bool vertical = std::abs(std::abs(hull.x()) - 60) < 1e-9 && std::abs(std::abs(hull.y()) - 40) < 1e-9;
      const bool bottom = std::abs(hull.z()) < 1e-9 && (std::abs(std::abs(hull.x()) - 60) < 1e-9 || std::abs(std::abs(hull.y()) - 40) < 1e-9);
      if (!vertical && !bottom) continue;
      ++on_creases;
      QVERIFY2((p - hull).norm() < 1e-9, qPrintable(QString("(%1, %2, %3) moved %4 mm").arg(hull.x()).arg(hull.y()).arg(hull.z()).arg((p - hull).norm())));
    }
    QVERIFY(on_creases > 50);
    QCOMPARE(r.unfolding.patterns.size(), size_t(1));
    const PatternFigures& f = r.unfolding.patterns[0].figures;
    QVERIFY2(std::abs(f.area_error) < 1e-4 && f.edge_error_p95 < 1e-3, qPrintable(QString("area %1, edge p95 %2").arg(f.area_error).arg(f.edge_error_p95)));
    QCOMPARE(f.flipped_triangles, 0);
    QCOMPARE(r.unfolding.seams.size(), size_t(4));
    for (const auto& seam : r.unfolding.seams)
      QVERIFY2(std::abs(seam.length_a_mm - 60) < 1e-3 && std::abs(seam.length_b_mm - 60) < 1e-3,
               qPrintable(QString("%1: %2 and %3 mm").arg(QString::fromStdString(seam.id)).arg(seam.length_a_mm).arg(seam.length_b_mm)));
  }

  void levelPairedSeamGoesRoundTheModel() {
    // A seam drawn level in the front and the side views (past the outline, as a pattern maker
    // draws a line) is the box's section at that height, behind as well as in front: it cuts the
    // box into a lid and a tray, 2 (120 + 80) = 400 mm round, on both strokes and within the hull.
    Sketch s = boxSketch(60, 40, 60);
    addFrontSidePair(s, StrokeType::Seam, "seam", {{-66, 30}, {66, 30}},
                     {{-46, 30}, {46, 30}});
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    QVERIFY2(r.constraints.feature_max_dev_mm <= 1e-6, qPrintable(QString::number(r.constraints.feature_max_dev_mm)));
    QVERIFY2(r.constraints.silhouette_max_protrusion_mm <= 0.05, qPrintable(QString::number(r.constraints.silhouette_max_protrusion_mm)));
    const std::vector<PanelMesh> panels = cutPanels(r.model);
    QCOMPARE(panels.size(), size_t(2));
    for (const PanelMesh& p : panels) QVERIFY(p.isDisk());
    QCOMPARE(r.unfolding.seams.size(), size_t(1));
    QVERIFY2(std::abs(r.unfolding.seams[0].length_3d_mm - 400) <= 1e-6, qPrintable(QString::number(r.unfolding.seams[0].length_3d_mm)));
  }

  void smoothingKeepsConstraints_data() { examplesData(); }
  void smoothingKeepsConstraints() {
    QFETCH(QString, name);
    const PipelineResult& r = resultFor(name.toStdString());
    const TriMesh& m = r.model.mesh;  // the draft
    int held = 0;
    for (auto v : m.vertices()) {
      const VertexConstraint& c = r.tessellation.constraints[v.idx()];
      const Eigen::Vector3d p = toEigen(m.point(v));
      if (c.kind == VertexConstraint::Kind::Fixed) {
        QVERIFY((p - c.target).norm() <= 1e-9);
        ++held;
      } else if (c.kind == VertexConstraint::Kind::SlideAlongDepth) {
        const ViewFrame f = ViewFrame::of(c.view);
        QVERIFY((f.toCanvas(p) - f.toCanvas(c.target)).norm() <= 1e-9);
        ++held;
      }
    }
    QVERIFY(held > 0);
    QVERIFY(isEdgeManifold(m));
    // No degenerate triangles after smoothing: none loses more than 99.9 % of its area on H or
    // gets an angle below 0.2 degrees. (Any change to the stages before it moves these extremes:
    // seen 0.55 to 7.2 degrees on the doctor bag, whose hull has 0.001 mm edges where three walls
    // nearly meet.)
    const TriMesh& H = r.tessellation.mesh.mesh;
    double worst_ratio = 1e300, worst_angle = 180;
    for (auto f : m.faces()) {
      std::array<Eigen::Vector3d, 3> p, q;
      int k = 0;
      for (auto v : m.fv_range(f)) p[k] = toEigen(m.point(v)), q[k++] = toEigen(H.point(v));
      worst_ratio = std::min(worst_ratio, (p[1] - p[0]).cross(p[2] - p[0]).norm() / (q[1] - q[0]).cross(q[2] - q[0]).norm());
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d a = (p[(i + 1) % 3] - p[i]).normalized(), b = (p[(i + 2) % 3] - p[i]).normalized();
        worst_angle = std::min(worst_angle, std::acos(std::clamp(a.dot(b), -1.0, 1.0)) * 180 / M_PI);
      }
    }
    qInfo("%s: smallest area ratio draft/hull %.3g, smallest angle %.2f deg", qPrintable(name), worst_ratio, worst_angle);
    QVERIFY(worst_ratio > 1e-3);
    QVERIFY(worst_angle > 0.2);
    // The draft moved away from the hull: smoothing did something.
    double moved = 0;
    for (auto v : m.vertices()) moved = std::max(moved, (toEigen(m.point(v)) - r.tessellation.hull_position[v.idx()]).norm());
    QVERIFY(moved > 0.1);
  }

  void anglesOfTheTessellatedHull_data() { examplesData(); }
  void anglesOfTheTessellatedHull() {
    QFETCH(QString, name);
    const TessellationStats& s = resultFor(name.toStdString()).tessellation.stats;
    qInfo("%s: min angle %.2f deg, %d triangles below 20 deg, %d of them not at a constraint, %d meshing rounds",
          qPrintable(name), s.min_angle_deg, s.small_angle_triangles, s.unforced_small_angles, s.mesh_rounds);
    // Triangles below 20 degrees only where a constraint prevents refinement (CGAL's bound is 20.7).
    QVERIFY(s.unforced_small_angles <= s.small_angle_triangles / 2);
    if (s.small_angle_triangles == 0) QVERIFY(s.min_angle_deg >= 20.0);
  }

  void refinementDoesNotCascadeAtCrossings_data() { examplesData(); }
  void refinementDoesNotCascadeAtCrossings() {
    // Where a feature crosses a hull crease at a small angle the angle bound cannot hold, and
    // refinement used to cascade toward the crossing: the boot had 447 edges under a fiftieth of
    // its target (the shortest 0.004 mm), the purse 2503, 15 % of its edges.
    QFETCH(QString, name);
    const PipelineResult& r = resultFor(name.toStdString());
    const TriMesh& m = r.tessellation.mesh.mesh;
    int tiny = 0;
    for (auto e : m.edges()) tiny += m.calc_edge_length(e) < r.target_edge_mm / 50 ? 1 : 0;
    qInfo("%s: %d of %zu edges shorter than %.3f mm", qPrintable(name), tiny, m.n_edges(), r.target_edge_mm / 50);
    QVERIFY(tiny <= 50);  // docs/benchmarks.md: 4 on the boot, 34 on the purse, none on the others
  }

  void theHullOfAPolygonTessellatesDevelopable() {
    // An octagonal tube (the top view a regular octagon of radius 50, the rims trimmed by borders)
    // is exactly developable. Four of its corner lines touch the front and side walls; the other
    // four are creases only (sides of 38 mm, target 5 mm), kept as mesh edges too, so every
    // triangle lies in one wall and every interior vertex of the unsmoothed tessellation is flat
    // to rounding.
    Sketch s = boxSketch(50, 50, 60);
    std::vector<Eigen::Vector2d> octagon;
    for (int k = 0; k < 8; ++k) octagon.push_back(50 * Eigen::Vector2d(std::cos(k * M_PI / 4), std::sin(k * M_PI / 4)));
    s.view(View::Top).strokes[0].points = octagon;
    s.view(View::Front).strokes.push_back(makeStroke("f-top", StrokeType::Border, {{-50, 60}, {50, 60}}, false));
    s.view(View::Front).strokes.push_back(makeStroke("f-bottom", StrokeType::Border, {{-50, 0}, {50, 0}}, false));
    s.settings.target_edge_mm = 5;
    PipelineOptions options;
    options.initialize_only = true;
    const PipelineResult r = runPipeline(s, options);
    QVERIFY(r.ok);
    const DevelopabilityFigures d = measureDevelopability(r.tessellation.mesh, 5);
    qInfo("octagonal tube tessellation: %d interior vertices, max defect %.3g deg", d.interior_vertices, d.max_defect_deg);
    QVERIFY(d.interior_vertices > 300);
    QVERIFY2(d.max_defect_deg <= 1e-9, qPrintable(QString::number(d.max_defect_deg)));
  }

  void meshingLinesTooCloseStopsInsteadOfHanging() {
    // Two feature lines 1e-7 mm apart in a 100 mm square: well-shaped triangles between them would
    // need billions of points. The mesher gives up its angle bound past its vertex limit, tries the
    // relaxed one, gives that up too, and says so, in well under a second.
    SheetMeshInput in;
    in.points = {{0, 0}, {100, 0}, {100, 100}, {0, 100}, {10, 50}, {90, 50}, {10, 50 + 1e-7}, {90, 50 + 1e-7}};
    in.boundary = {{0, 1}, {1, 2}, {2, 3}, {3, 0}};
    in.boundary_tag = {0, 1, 2, 3};
    in.boundary_inside = {0, 0, 0, 0};
    in.features = {{4, 5}, {6, 7}};
    in.feature_tag = {0, 1};
    in.target_edge_mm = 5;
    in.split_constraints = true;
    QElapsedTimer clock;
    clock.start();
    const SheetMeshOutput out = meshSheet(in);
    qInfo("stopped after %.2f s", clock.elapsed() / 1e3);
    QVERIFY(out.shape_relaxed && out.refinement_stopped);
    QVERIFY(out.triangles.empty());
    // The same square with the lines 10 mm apart meshes with its angle bound.
    in.points[6].y() = in.points[7].y() = 60;
    const SheetMeshOutput fine = meshSheet(in);
    QVERIFY(!fine.refinement_stopped && !fine.shape_relaxed && !fine.triangles.empty());
  }

  void hullsWithSliversTessellate_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("shortest");  // no model edge shorter (mm)
    // The doctor bag drawn freehand (test_replay's saved project): extents snapped equal across
    // views make one view's outline just touch another's flat run. The exact hull then had pairs
    // of vertices 4e-13 mm apart, whose zero-width faces stopped the mesher on t-sil-1, and the
    // front's flat top only touched the side's ridge, so the top opening stopped short in two loops.
    QTest::newRow("freehand doctor bag") << "doctor-bag-freehand.sfold" << 1e-6;
    // A bucket bag (the corpus's bucket-bag-8): its front and side outlines' rounded bottom
    // corners and its elliptic top view cross almost at one point, and the exact hull had two
    // vertices 1.5e-4 mm apart there, whose sliver the mesher could not separate.
    QTest::newRow("three views crossing almost at one point") << "bucket-bag-three-view-corner.sfold" << 1e-3;
  }
  void hullsWithSliversTessellate() {
    QFETCH(QString, file);
    QFETCH(double, shortest);
    const PipelineResult r = draftOf(file.toStdString());
    QVERIFY2(r.ok, r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
    const TriMesh& m = r.model.mesh;
    QVERIFY2(shortestEdge(m) > shortest, qPrintable(QString::number(shortestEdge(m))));
    QCOMPARE(boundaryLoopCount(m), 1);
  }

  void theSameSketchGivesTheSameDraft() {
    // Corefinement reports its intersections in an order set by memory addresses, and CGAL's
    // mesher keys its clusters by handle; the hull is copied in an order set by its geometry and
    // the mesher's handles compare by insertion stamps, so a sketch gives the same model whatever
    // the heap holds (before, the doctor bag came out with 9197 to 9264 vertices from one run to
    // the next).
    const Sketch bag = loadExample("doctor-bag");
    PipelineOptions o;
    o.initialize_only = true;
    const PipelineResult first = runPipeline(bag, o);
    std::vector<std::vector<char>> clutter;  // blocks of assorted sizes, kept, so the heap differs
    for (size_t k = 1; k <= 300; ++k) clutter.emplace_back((k * 7919) % 200000 + 16);
    const PipelineResult second = runPipeline(bag, o);
    QVERIFY(first.ok && second.ok);
    const TriMesh &a = first.model.mesh, &b = second.model.mesh;
    QCOMPARE(b.n_vertices(), a.n_vertices());
    QCOMPARE(b.n_faces(), a.n_faces());
    for (auto v : a.vertices()) QVERIFY(a.point(v) == b.point(v));
    for (auto f : a.faces()) {
      auto i = a.cfv_begin(f), j = b.cfv_begin(TriMesh::FaceHandle(f.idx()));
      for (int k = 0; k < 3; ++k, ++i, ++j) QCOMPARE(j->idx(), i->idx());
    }
  }

  void targetVerticesLandsNearTheCount() {
    // The boot's rims and creases keep about 3000 vertices at any edge length (the strokes'
    // own vertices, graded away from), so the counts asked for here lie above that.
    const Sketch boot = loadExample("boot");
    for (int n : {4000, 8000, 20000}) {
      PipelineOptions o;
      o.initialize_only = true;
      o.target_vertices = n;
      const PipelineResult r = runPipeline(boot, o);
      QVERIFY(r.ok);
      const double got = r.model.mesh.n_vertices();
      QVERIFY2(std::abs(got - n) <= 0.1 * n, qPrintable(QString("asked %1, got %2").arg(n).arg(got)));
    }
  }
};

QTEST_APPLESS_MAIN(TestTessellation)
#include "test_tessellation.moc"
