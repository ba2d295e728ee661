// The cutting patterns: allowances against analytic outlines (a rectangle grows by twice its
// allowance each way, a zero allowance cuts on the sew line, an acute corner is cut square, a
// dart keeps its shape), notches that pair up across every seam, and pieces named from the
// sketch, with the errors a bad `pieces` entry gets.
#include "cutting/allowance.h"
#include "cutting/cutting_pattern.h"
#include "cutting/piece_names.h"
#include "mesh/mirror_symmetry.h"
#include "sketch/outline.h"
#include "support/examples.h"
#include "unfold/pattern_figures.h"

#include <QtTest/QtTest>

#include <map>

using namespace sf;
using namespace sf::test;

namespace {

using Polygon = std::vector<Eigen::Vector2d>;

Polygon rectangleOutline(double w, double h) { return {{0, 0}, {w, 0}, {w, h}, {0, h}}; }

std::pair<Eigen::Vector2d, Eigen::Vector2d> extent(const Polygon& p) {
  Eigen::Vector2d lo = p.front(), hi = p.front();
  for (const auto& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  return {lo, hi};
}

bool inside(const Polygon& p, const Eigen::Vector2d& q) {
  bool in = false;
  for (size_t i = 0, j = p.size() - 1; i < p.size(); j = i++)
    if ((p[i].y() > q.y()) != (p[j].y() > q.y()) && q.x() < (p[j].x() - p[i].x()) * (q.y() - p[i].y()) / (p[j].y() - p[i].y()) + p[i].x())
      in = !in;
  return in;
}

bool selfCrossing(const Polygon& p) {
  Eigen::MatrixX2d uv(static_cast<Eigen::Index>(p.size()), 2);
  std::vector<int> loop;
  for (size_t i = 0; i < p.size(); ++i) uv.row(static_cast<Eigen::Index>(i)) = p[i].transpose(), loop.push_back(static_cast<int>(i));
  return outlinesCross(uv, {loop});
}

PipelineResult runBoot(const std::function<void(Sketch&)>& change) {
  Sketch sketch = loadExample("boot");
  change(sketch);
  return runPipeline(sketch, {});
}

Stroke& strokeNamed(Sketch& sketch, const std::string& id) {
  const auto ref = findStroke(sketch, id);
  return sketch.view(ref->view).strokes[static_cast<size_t>(ref->stroke)];
}

}  // namespace

class TestCutting : public QObject {
  Q_OBJECT
 private slots:
  void aRectangleGrowsByTwiceItsAllowance() {
    const Polygon cut = cutOutline(rectangleOutline(120, 80), std::vector<double>(4, 6.0));
    const auto [lo, hi] = extent(cut);
    QVERIFY((lo - Eigen::Vector2d(-6, -6)).norm() < 1e-4);
    QVERIFY((hi - Eigen::Vector2d(126, 86)).norm() < 1e-4);
    QVERIFY(std::abs(twiceSignedArea(cut) / 2 - 132.0 * 92.0) < 1e-2);  // square corners: the mitres are 8.5 mm, under 12
    QVERIFY(twiceSignedArea(cut) > 0);
  }

  void aZeroAllowanceCutsOnTheSewLine() {
    const Polygon cut = cutOutline(rectangleOutline(120, 80), {0.0, 6.0, 6.0, 6.0});
    const auto [lo, hi] = extent(cut);
    QVERIFY(std::abs(lo.y()) < 1e-4);  // the bottom edge is its own cut line
    QVERIFY((hi - Eigen::Vector2d(126, 86)).norm() < 1e-4 && std::abs(lo.x() + 6) < 1e-4);
    QVERIFY(std::abs(twiceSignedArea(cut) / 2 - 132.0 * 86.0) < 1e-2);
    for (double x : {0.0, 30.0, 120.0}) QVERIFY(distanceToPolyline(cut, true, {x, 0}) < 1e-4);
    // Every allowance 0: the cut line is the sew line.
    const Polygon none = cutOutline(rectangleOutline(120, 80), std::vector<double>(4, 0.0));
    QCOMPARE(none.size(), size_t{4});
  }

  void anAcuteCornerIsCutSquare() {
    // A 20 degree corner at the origin: its mitre would reach 6 / sin(10 deg) = 34.6 mm out.
    const double a = 20 * M_PI / 180;
    const Polygon sew{{0, 0}, {100, 0}, {100 * std::cos(a), 100 * std::sin(a)}};
    const Polygon cut = cutOutline(sew, std::vector<double>(3, 6.0));
    const Eigen::Vector2d axis(-std::cos(a / 2), -std::sin(a / 2));  // out of the corner, along its bisector
    double reach = 0;  // how far the cut line gets beyond the corner
    for (const auto& q : cut) reach = std::max(reach, q.dot(axis));
    QVERIFY2(reach <= kMitreLimit * 6 + 1e-3, qPrintable(QString::number(reach)));
    QVERIFY(reach > 6);  // but it does reach past the allowance: the corner is not rounded away
    QVERIFY(!selfCrossing(cut));
  }

  void aDartKeepsItsShape() {
    // A 100 x 60 piece with a dart from its top edge down to (50, 30); the dart's sides are sewn
    // to each other and take no allowance.
    const Polygon sew{{0, 0}, {100, 0}, {100, 60}, {55, 60}, {50, 30}, {45, 60}, {0, 60}};
    const Polygon cut = cutOutline(sew, {6, 6, 6, 0, 0, 6, 6});
    QVERIFY(!selfCrossing(cut));
    QVERIFY(distanceToPolyline(cut, true, {50, 30}) < 1e-4);   // its tip is on the cut line
    QVERIFY(distanceToPolyline(cut, true, {52.5, 45}) < 1e-4);  // and so are its sides
    QVERIFY(!inside(cut, {50, 50}));                     // it stays open
    QVERIFY(inside(cut, {-3, 30}) && inside(cut, {50, -3}));
  }

  void notchesPairUpAcrossEverySeam() {
    const PipelineResult& r = exampleResult("boot");
    QVERIFY(r.ok);
    QCOMPARE(r.cutting.pieces.size(), r.unfolding.patterns.size());
    // Per seam, per piece: the notches' 3D and pattern arclengths.
    std::map<std::string, std::map<int, std::vector<const Notch*>>> sides;
    for (const CuttingPiece& piece : r.cutting.pieces)
      for (const Notch& n : piece.notches)
        if (n.seam != "fold") sides[n.seam][piece.pattern].push_back(&n);
    int pairs = 0;
    for (const SeamFigures& seam : r.unfolding.seams) {
      QVERIFY2(sides.count(seam.id), seam.id.c_str());
      const auto& by_piece = sides.at(seam.id);
      QCOMPARE(by_piece.size(), size_t{2});  // the boot's seams join its two pieces
      const auto& a = by_piece.begin()->second;
      const auto& b = by_piece.rbegin()->second;
      QCOMPARE(a.size(), b.size());
      // Both ends and every 50 mm: the count follows from the seam's 3D length.
      QCOMPARE(static_cast<double>(a.size()), 2 + std::ceil((seam.length_3d_mm - 10) / 50) - 1);
      for (size_t k = 0; k < a.size(); ++k) {
        QVERIFY(std::abs(a[k]->seam_mm - b[k]->seam_mm) < 1e-9);
        QVERIFY2(std::abs(a[k]->along_mm - b[k]->along_mm) <= 0.2,
                 qPrintable(QString("%1 notch %2: %3 vs %4 mm").arg(seam.id.c_str()).arg(k).arg(a[k]->along_mm).arg(b[k]->along_mm)));
        if (k > 0) QVERIFY(a[k]->seam_mm - a[k - 1]->seam_mm <= 50 + 1e-9);
        ++pairs;
      }
    }
    QVERIFY(pairs >= 10);
    std::map<std::string, double> seam_length;
    for (const SeamFigures& seam : r.unfolding.seams) seam_length[seam.id] = seam.length_3d_mm;
    // A notch is on its piece's cut line and points into it.
    for (const CuttingPiece& piece : r.cutting.pieces)
      for (const Notch& n : piece.notches) {
        QVERIFY(distanceToPolyline(piece.cut_line, true, n.at) < 0.05);
        // Between a seam's ends it points into the piece (at an end, where the cut line turns a
        // corner, it may run along it).
        if (n.seam != "fold" && n.seam_mm > 0 && n.seam_mm < seam_length.at(n.seam) - 1e-9)
          QVERIFY2(inside(piece.cut_line, n.at + 0.5 * n.inward), qPrintable(QString("%1 at %2 mm").arg(n.seam.c_str()).arg(n.seam_mm)));
      }
  }

  void seamsTakeTheirAllowances() {
    // s-seam with no allowance, f-seam-front with 10 mm: the cut line is on the sew line along
    // the first and 10 mm out along the second; the sole, lasted, 18 mm; the raw top none.
    const PipelineResult r = runBoot([](Sketch& s) {
      strokeNamed(s, "s-seam").allowance_mm = 0.0;
      strokeNamed(s, "f-seam-front").allowance_mm = 10.0;
      strokeNamed(s, "s-sole").edge = EdgeFinish::Lasting;
    });
    QVERIFY(r.ok);
    // Every edge's strip is inside the cut line; each allowance asked for is met exactly
    // somewhere (elsewhere a neighbour's wider allowance may cover the strip's edge).
    std::map<double, int> met;
    for (const CuttingPiece& piece : r.cutting.pieces) {
      const size_t n = piece.sew_line.size();
      for (size_t k = 0; k < n; ++k) {
        const double w = piece.allowance_mm[k];
        const Eigen::Vector2d a = piece.sew_line[k], b = piece.sew_line[(k + 1) % n], d = (b - a).normalized();
        const Eigen::Vector2d out(d.y(), -d.x()), mid = 0.5 * (a + b);
        if (w > 0) QVERIFY2(inside(piece.cut_line, mid + out * (w - 1e-3)), qPrintable(QString("%1 edge %2").arg(piece.name.c_str()).arg(k)));
        if (distanceToPolyline(piece.cut_line, true, mid + out * w) < 1e-3) ++met[w];
      }
    }
    for (double w : {0.0, 10.0, 18.0}) QVERIFY2(met.count(w), qPrintable(QString::number(w)));
    QVERIFY(!met.count(6.0));  // no seam left at the default
    for (const CuttingPiece& piece : r.cutting.pieces) QVERIFY(!selfCrossing(piece.cut_line));
  }

  void piecesAreNamedFromTheSketch() {
    const PipelineResult r = runBoot([](Sketch& s) {
      s.size = "EU 39";
      s.material.name = "calf 1.4 mm";
      s.pieces = {{"vamp", View::Side, {-100, 30}, 2}, {"quarter", View::Side, {70, 40}, 1}};
    });
    QVERIFY(r.ok);
    QVERIFY2(r.diag.ok(), r.diag.ok() ? "" : r.diag.errors.front().message.c_str());
    std::map<std::string, const CuttingPiece*> by_name;
    for (const CuttingPiece& p : r.cutting.pieces) by_name[p.name] = &p;
    QVERIFY(by_name.count("vamp") && by_name.count("quarter"));
    QCOMPARE(by_name["vamp"]->quantity, 2);
    QVERIFY(by_name["vamp"]->pattern != by_name["quarter"]->pattern);
    QCOMPARE(r.unfolding.patterns[static_cast<size_t>(by_name["vamp"]->pattern)].name, std::string("vamp"));
    const auto& label = by_name["vamp"]->label;
    QVERIFY(std::find(label.begin(), label.end(), "Size: EU 39") != label.end());
    QVERIFY(std::find(label.begin(), label.end(), "Material: calf 1.4 mm") != label.end());
    QVERIFY(std::find(label.begin(), label.end(), "Cut 2") != label.end());
  }

  void badPiecesAreErrorsNamingThem() {
    const PipelineResult off = runBoot([](Sketch& s) { s.pieces = {{"tongue", View::Side, {400, 400}, 1}}; });
    QVERIFY(!off.diag.ok());
    QCOMPARE(off.diag.errors.front().code, Code::PieceOffModel);
    QVERIFY(QString::fromStdString(off.diag.errors.front().message).contains("tongue"));
    QCOMPARE(off.diag.errors.front().path, std::string("/pieces/0"));
    const PipelineResult twice = runBoot([](Sketch& s) { s.pieces = {{"quarter", View::Side, {70, 40}, 1}, {"heel", View::Side, {80, 30}, 1}}; });
    QVERIFY(!twice.diag.ok());
    QCOMPARE(twice.diag.errors.front().code, Code::PiecesShareAPanel);
    QVERIFY(QString::fromStdString(twice.diag.errors.front().message).contains("heel"));
    QVERIFY(QString::fromStdString(twice.diag.errors.front().message).contains("quarter"));
  }

  void aSymmetricBootCutsItsVampsAsAPair() {
    // `symmetry: x`: the side seam lies on both sides, so the vamp comes out twice, as mirror
    // images, cut from one pattern as a pair; the quarter round the heel is its own mirror image.
    const PipelineResult r = runBoot([](Sketch& s) { s.symmetry = Symmetry::X; });
    QVERIFY(r.ok && r.diag.ok());
    QCOMPARE(r.unfolding.patterns.size(), size_t(3));
    QVERIFY(findStroke(r.sketch, "s-seam (mirror)") && strokeAt(r.sketch, *findStroke(r.sketch, "s-seam (mirror)")).far_side);
    // The outlines as modelled are exactly symmetric.
    for (View v : {View::Front, View::Top})
      for (const Stroke& st : r.sketch.view(v).strokes)
        if (st.type == StrokeType::Silhouette)
          for (const auto& p : st.points) QVERIFY(distanceToPolyline(st.points, true, {-p.x(), p.y()}) < 1e-9);
    // Both side seams are sewn, at lengths within 0.5 % of each other.
    std::map<std::string, const SeamFigures*> seams;
    for (const SeamFigures& seam : r.unfolding.seams) seams[seam.id] = &seam;
    QVERIFY(seams.count("s-seam") && seams.count("s-seam (mirror)"));
    QVERIFY(std::abs(seams["s-seam"]->length_3d_mm - seams["s-seam (mirror)"]->length_3d_mm) < 5e-3 * seams["s-seam"]->length_3d_mm);
    QCOMPARE(r.cutting.pieces.size(), size_t(2));
    const CuttingPiece* vamp = nullptr;
    for (const CuttingPiece& p : r.cutting.pieces)
      if (p.name == "vamp") vamp = &p;
    QVERIFY(vamp);
    QCOMPARE(vamp->quantity, 2);
    QVERIFY(vamp->mirrored);
    QVERIFY(std::find(vamp->label.begin(), vamp->label.end(), "Cut 2 (1 pair)") != vamp->label.end());
    // The model is mirror-symmetric, so the other vamp is the same surface reflected.
    QCOMPARE(r.tessellation.mirror.size(), r.model.mesh.n_vertices());
    QVERIFY(asymmetry_mm(r.model.mesh, r.tessellation.mirror) <= 1e-6);
    std::vector<double> vamp_areas;
    for (const Pattern& p : r.unfolding.patterns)
      if (p.name == "vamp") vamp_areas.push_back(p.figures.area_3d_mm2);
    QCOMPARE(vamp_areas.size(), size_t(2));
    QVERIFY(std::abs(vamp_areas[0] - vamp_areas[1]) < 1e-9 * vamp_areas[0]);
  }

  void aSymmetricBootWithACentreBackSeamCutsItsQuartersAsAPair() {
    // The oracle: side seams and a centre-back seam (drawn in the top view on the axis,
    // down the heel, whose back is made a straight slope the top view sees whole) give four
    // pieces, two mirror-image pairs, on a model symmetric to 1e-6 mm with every silhouette met.
    const PipelineResult r = runBoot([](Sketch& s) {
      s.symmetry = Symmetry::X;
      auto& sil = strokeNamed(s, "s-sil").points;
      sil.erase(std::find(sil.begin(), sil.end(), Eigen::Vector2d(75, 200)) + 1, sil.end());
      s.view(View::Top).present = true;
      Stroke back;
      back.id = "t-seam-back";
      back.type = StrokeType::Seam;
      back.points = {{0, 74}, {0, 111}};
      s.view(View::Top).strokes.push_back(back);
    });
    QVERIFY(r.ok && r.diag.ok());
    QVERIFY(asymmetry_mm(r.model.mesh, r.tessellation.mirror) <= 1e-6);
    QVERIFY(r.constraints.silhouette_max_dev_mm <= 1e-6);
    QVERIFY(r.constraints.silhouette_max_protrusion_mm <= kProtrusionTolerance_mm);
    QCOMPARE(r.unfolding.patterns.size(), size_t(4));
    QCOMPARE(r.cutting.pieces.size(), size_t(2));
    for (const CuttingPiece& p : r.cutting.pieces) {
      QVERIFY2(p.name == "vamp" || p.name == "quarter", p.name.c_str());
      QCOMPARE(p.quantity, 2);
      QVERIFY(p.mirrored);
    }
  }

  void anAsymmetricOutlineIsMadeSymmetricWithAWarning() {
    const PipelineResult r = runBoot([](Sketch& s) {
      s.symmetry = Symmetry::X;
      for (auto& p : strokeNamed(s, "f-sil").points)
        if (p.x() > 0) p.x() += 3;  // the right half 3 mm wider
    });
    QVERIFY(r.ok);
    bool warned = false;
    for (const Diagnostic& d : r.diag.warnings) warned = warned || (d.code == Code::NotSymmetric && d.stroke == "f-sil");
    QVERIFY(warned);
  }
};

QTEST_APPLESS_MAIN(TestCutting)
#include "test_cutting.moc"
