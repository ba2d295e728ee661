// Suggested seams and darts against analytic oracles: an open tray (four corners of 90 deg)
// gets a dart into each corner and then unfolds exactly; an open cylinder gets none; a dome gets
// gores that bring its pieces within tolerance; every cut is a seam stroke in its view that
// projects onto the cut.
#include "develop/angle_defect.h"
#include "sketch/view_frame.h"
#include "suggest/cut_suggestion.h"
#include "support/grid_meshes.h"
#include "tessellate/panels.h"

#include "pipeline/pipeline.h"
#include "sketch/outline.h"
#include "sketch/outline_seams.h"
#include "support/examples.h"

#include <QtTest/QtTest>

#include <map>

using namespace sf;

namespace {

// Faces welded into one model: vertices at the same point (to 1e-9 mm) are one.
class MeshBuilder {
 public:
  int vertex(const Eigen::Vector3d& p) {
    const std::array<long long, 3> key{std::llround(p.x() * 1e6), std::llround(p.y() * 1e6), std::llround(p.z() * 1e6)};
    auto it = index_.find(key);
    if (it != index_.end()) return it->second;
    const int v = model.mesh.add_vertex({p.x(), p.y(), p.z()}).idx();
    index_[key] = v;
    return v;
  }
  // An n x m grid over the parallelogram origin + s a + t b, its triangles turned by `flip`.
  void quad(const Eigen::Vector3d& origin, const Eigen::Vector3d& a, const Eigen::Vector3d& b, int n, int m, bool flip) {
    auto at = [&](int i, int j) { return vertex(origin + a * (double(i) / n) + b * (double(j) / m)); };
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < n; ++i) {
        const int v00 = at(i, j), v10 = at(i + 1, j), v01 = at(i, j + 1), v11 = at(i + 1, j + 1);
        face(v00, v10, v11, flip);
        face(v00, v11, v01, flip);
      }
  }
  ModelMesh model;

 private:
  void face(int a, int b, int c, bool flip) {
    using H = TriMesh::VertexHandle;
    if (flip) model.mesh.add_face(H(a), H(c), H(b));
    else model.mesh.add_face(H(a), H(b), H(c));
  }
  std::map<std::array<long long, 3>, int> index_;
};

// An open tray [-60, 60] x [-40, 40] x [0, 60] mm, one panel, facing out.
ModelMesh tray() {
  MeshBuilder b;
  const double w = 120, d = 80, h = 60;
  const Eigen::Vector3d o(-60, -40, 0);
  b.quad(o, {w, 0, 0}, {0, d, 0}, 20, 14, true);                          // bottom, facing -z
  b.quad(o, {w, 0, 0}, {0, 0, h}, 20, 10, false);                         // front, -y
  b.quad(o + Eigen::Vector3d(0, d, 0), {w, 0, 0}, {0, 0, h}, 20, 10, true);  // back, +y
  b.quad(o, {0, d, 0}, {0, 0, h}, 14, 10, true);                          // left, -x
  b.quad(o + Eigen::Vector3d(w, 0, 0), {0, d, 0}, {0, 0, h}, 14, 10, false);  // right, +x
  b.model.mesh.update_normals();
  labelPanels(b.model);
  return b.model;
}

ModelMesh fromGrid(const test::GridMesh& g) {
  MeshBuilder b;
  for (Eigen::Index f = 0; f < g.F.rows(); ++f) {
    using H = TriMesh::VertexHandle;
    b.model.mesh.add_face(H(b.vertex(g.V.row(g.F(f, 0)))), H(b.vertex(g.V.row(g.F(f, 1)))), H(b.vertex(g.V.row(g.F(f, 2)))));
  }
  b.model.mesh.update_normals();
  labelPanels(b.model);
  return b.model;
}

struct Suggested {
  UnfoldResult before;
  CutSuggestions after;
};

Suggested suggest(const ModelMesh& model) {
  const std::vector<double> defect = measureDevelopability(model, 5).defect_deg_per_m2;
  Suggested s;
  s.before = unfoldModel(model, defect, nullptr);
  s.after = suggestCuts(model, s.before, Sketch{}, defect);
  return s;
}

}  // namespace

class TestCutSuggestion : public QObject {
  Q_OBJECT
 private slots:
  void trayGetsADartIntoEachCorner() {
    const ModelMesh m = tray();
    const Suggested s = suggest(m);
    QCOMPARE(s.before.patterns.size(), size_t(1));
    QVERIFY2(patternDistorted(s.before.patterns[0].figures), qPrintable(QString::number(s.before.patterns[0].figures.area_error)));
    qInfo("tray: %zu cut(s); area error %.3f %% -> %.4f %%, edge p95 %.2f %% -> %.4f %%", s.after.cuts.size(),
          100 * s.before.worst_area_error, 100 * s.after.pieces.worst_area_error, 100 * s.before.worst_edge_error_p95,
          100 * s.after.pieces.worst_edge_error_p95);
    QCOMPARE(s.after.cuts.size(), size_t(4));
    std::set<std::pair<int, int>> corners;
    for (const SuggestedCut& c : s.after.cuts) {
      QCOMPARE(c.kind, SuggestedCut::Kind::Dart);
      // From the rim (z = 60) to a bottom corner, straight up its crease: 60 mm.
      const Eigen::Vector3d end = toEigen(m.mesh.point(TriMesh::VertexHandle(c.path.back())));
      const Eigen::Vector3d start = toEigen(m.mesh.point(TriMesh::VertexHandle(c.path.front())));
      QVERIFY2(std::abs(std::abs(end.x()) - 60) < 1e-9 && std::abs(std::abs(end.y()) - 40) < 1e-9 && std::abs(end.z()) < 1e-9,
               qPrintable(QString("%1 %2 %3").arg(end.x()).arg(end.y()).arg(end.z())));
      QVERIFY2(std::abs(start.z() - 60) < 1e-9, qPrintable(QString::number(start.z())));
      corners.insert({end.x() > 0 ? 1 : -1, end.y() > 0 ? 1 : -1});
      // The stroke is the path seen from its view, begun 3 mm past the rim.
      const ViewFrame f = ViewFrame::of(c.view);
      QVERIFY((c.points.back() - f.toCanvas(end)).norm() < 1e-9);
      QVERIFY(std::abs((c.points.front() - f.toCanvas(start)).norm() - 3) < 1e-9);
    }
    QCOMPARE(corners.size(), size_t(4));
    // Cut so, the tray is flat: its one piece (a cross) unfolds exactly.
    QCOMPARE(s.after.pieces.patterns.size(), size_t(1));
    const PatternFigures& f = s.after.pieces.patterns[0].figures;
    QVERIFY2(std::abs(f.area_error) < 1e-3, qPrintable(QString::number(f.area_error)));
    QVERIFY2(f.edge_error_max < 1e-3, qPrintable(QString::number(f.edge_error_max)));
    QCOMPARE(f.flipped_triangles, 0);
    QVERIFY(!patternDistorted(f));
    // The cuts are seams of the returned sketch, and the model's edges along them are tagged.
    int strokes = 0;
    for (View v : kAllViews)
      for (const Stroke& st : s.after.sketch.view(v).strokes) strokes += st.type == StrokeType::Seam ? 1 : 0;
    QCOMPARE(strokes, 4);
  }

  void aBagIsToldToSeamAlongItsOutline() {
    // The tote without its gusset seam: one piece round the front, the bottom and the back, whose
    // curvature sits on the hull's creases where the front outline's walls meet the side
    // outline's. The first cut suggested is a seam along an outline (every point of it on one),
    // and drawn, the suggestions give pieces within tolerance.
    Sketch tote = test::loadExample("tote");
    auto& front = tote.view(View::Front).strokes;
    front.erase(std::remove_if(front.begin(), front.end(), [](const Stroke& st) { return st.id == "f-gusset"; }), front.end());
    PipelineOptions options;
    options.suggest_seams = true;
    const PipelineResult r = runPipeline(tote, options);
    QVERIFY(r.ok);
    QVERIFY(patternDistorted(r.unfolding.patterns.at(0).figures));
    QVERIFY(!r.suggestions.cuts.empty());
    const SuggestedCut& first = r.suggestions.cuts.front();
    const auto outlines = silhouetteOutlines(r.sketch, first.view);
    for (const Eigen::Vector2d& p : first.points) QVERIFY(nearestOnOutlines(outlines, p).at.distance <= 1e-9);
    QVERIFY(isOutlineSeam(r.sketch, first.view, seamStrokes(first).front().second));
    const PipelineResult with = runPipeline(withSuggestedSeams(r.sketch, r.suggestions.cuts), {});
    QVERIFY(with.ok);
    qInfo("tote without its gusset: %zu cut(s), worst area error %.2f %% -> %.3f %%, edge p95 %.2f %% -> %.3f %% drawn",
          r.suggestions.cuts.size(), 100 * r.unfolding.worst_area_error, 100 * with.unfolding.worst_area_error,
          100 * r.unfolding.worst_edge_error_p95, 100 * with.unfolding.worst_edge_error_p95);
    for (const Pattern& p : with.unfolding.patterns)
      QVERIFY2(!patternDistorted(p.figures), qPrintable(QString("%1: area %2, p95 %3").arg(p.name.c_str()).arg(p.figures.area_error).arg(p.figures.edge_error_p95)));
    // The gusset back: one seam, front, back and the U strip.
    QCOMPARE(r.suggestions.cuts.size(), size_t(1));
    QCOMPARE(with.unfolding.patterns.size(), size_t(3));
  }

  void cylinderGetsNone() {
    const Suggested s = suggest(fromGrid(test::openCylinder(40, 100, 48, 20)));
    QVERIFY(!patternDistorted(s.before.patterns.at(0).figures));
    QVERIFY(s.after.ran);
    QVERIFY(s.after.cuts.empty());
  }

  void domeGetsGores() {
    // A spherical cap cannot lie flat as one piece: cuts from its rim toward its crown (gores)
    // bring it within tolerance (1 % area, 2 % edge p95), and no cut leaves a piece turned over.
    const Suggested s = suggest(fromGrid(test::sphereCap(100, 60, 24)));
    QVERIFY(patternDistorted(s.before.patterns.at(0).figures));
    qInfo("dome: %zu cut(s); area error %.3f %% -> %.3f %%, edge p95 %.2f %% -> %.2f %%", s.after.cuts.size(),
          100 * s.before.worst_area_error, 100 * s.after.pieces.worst_area_error, 100 * s.before.worst_edge_error_p95,
          100 * s.after.pieces.worst_edge_error_p95);
    QVERIFY(s.after.cuts.size() >= 2);
    for (const Pattern& p : s.after.pieces.patterns) {
      QCOMPARE(p.figures.flipped_triangles, 0);
      QVERIFY2(!patternDistorted(p.figures), qPrintable(QString("%1: area %2, p95 %3").arg(p.name.c_str()).arg(p.figures.area_error).arg(p.figures.edge_error_p95)));
    }
  }
};

QTEST_GUILESS_MAIN(TestCutSuggestion)
#include "test_cut_suggestion.moc"
