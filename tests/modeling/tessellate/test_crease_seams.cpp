// Seams along an outline (sketch/outline_seams.h, tessellate/crease_seams.h): the split of a
// stroke into its runs along the outline and the rest, and the bags built from panels seamed
// along their outlines against their analytic patterns. Each panel of these lies on one
// extrusion of the visual hull, a general cylinder, so it unrolls exactly: its pattern is its
// wall's development (arclength along the outline by depth), which the tests compute from the
// 3D panel and compare, point for point, with the pattern after the best rigid fit.
#include "pipeline/pipeline.h"
#include "sketch/outline.h"
#include "sketch/outline_seams.h"
#include "support/examples.h"

#include <Eigen/Dense>
#include <QtTest/QtTest>

#include <functional>

using namespace sf;

namespace {

// The largest distance (mm) between the pattern's points and `expected` (the same points'
// analytic development) after the best rigid motion of the pattern onto it, mirror allowed.
double fitResidual(const Eigen::MatrixX2d& uv, const Eigen::MatrixX2d& expected) {
  double best = 1e300;
  for (double flip : {1.0, -1.0}) {
    Eigen::MatrixX2d p = uv;
    p.col(0) *= flip;
    const Eigen::RowVector2d cp = p.colwise().mean(), cq = expected.colwise().mean();
    const Eigen::MatrixX2d a = p.rowwise() - cp, b = expected.rowwise() - cq;
    const Eigen::JacobiSVD<Eigen::Matrix2d> svd(a.transpose() * b, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::Matrix2d r = svd.matrixV() * svd.matrixU().transpose();
    if (r.determinant() < 0) continue;  // the other flip has it as a rotation
    const Eigen::MatrixX2d moved = (a * r.transpose()).rowwise() + cq;
    best = std::min(best, std::sqrt((moved - expected).rowwise().squaredNorm().maxCoeff()));
  }
  return best;
}

// Per pattern vertex, the development of its 3D point by `develop`.
Eigen::MatrixX2d developed(const Pattern& p, const std::function<Eigen::Vector2d(int)>& develop) {
  Eigen::MatrixX2d out(p.uv.rows(), 2);
  for (int i = 0; i < p.uv.rows(); ++i) out.row(i) = develop(i).transpose();
  return out;
}

// The pattern whose 3D points all satisfy `on`, or null.
const Pattern* patternWhere(const UnfoldResult& u, const std::function<bool(const Eigen::Vector3d&)>& on) {
  for (const Pattern& p : u.patterns) {
    bool all = true;
    for (int i = 0; i < p.panel.V.rows() && all; ++i) all = on(p.panel.V.row(i).transpose());
    if (all) return &p;
  }
  return nullptr;
}

const SeamFigures* seamNamed(const UnfoldResult& u, const std::string& id) {
  for (const SeamFigures& s : u.seams)
    if (s.id == id) return &s;
  return nullptr;
}

// No pattern turns over or overlaps itself, and every seam's sides agree within 0.2 mm.
void verifyCuttable(const UnfoldResult& u) {
  for (const Pattern& p : u.patterns) {
    QVERIFY2(p.figures.flipped_triangles == 0 && !p.figures.self_overlap, p.name.c_str());
  }
  for (const SeamFigures& s : u.seams)
    QVERIFY2(std::abs(s.length_a_mm - s.length_b_mm) <= 0.2,
             qPrintable(QString("%1: %2 vs %3 mm").arg(s.id.c_str()).arg(s.length_a_mm).arg(s.length_b_mm)));
}

// The run made a model with no error, of `pieces` patterns, each cuttable (verifyCuttable).
void verifyPieces(const PipelineResult& r, size_t pieces) {
  QVERIFY(r.ok);
  QVERIFY2(r.diag.errors.empty(), r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
  QCOMPARE(r.unfolding.patterns.size(), pieces);
  verifyCuttable(r.unfolding);
}

// Arclength (mm) along a closed outline of the point of it nearest q.
double arclengthOn(const std::vector<Eigen::Vector2d>& outline, const Eigen::Vector2d& q) {
  const PolylinePoint at = nearestOnPolyline(outline, true, q);
  const PolylineArclength arc(outline, true);
  return arc.at(static_cast<size_t>(at.segment)) + (at.point - outline[static_cast<size_t>(at.segment)]).norm();
}

// A tote: trapezoid front (bottom half-width 150, top 180, height 300), rectangle side (half
// depth 55), open at the top, with a U seam along the front outline's sides and bottom.
constexpr double kToteBottom = 150, kToteTop = 180, kToteDepth = 55, kToteHeight = 300;
Sketch tote() {
  Sketch s;
  s.view(View::Front).present = s.view(View::Side).present = true;
  const std::vector<Eigen::Vector2d> front{{-kToteBottom, 0}, {kToteBottom, 0}, {kToteTop, kToteHeight}, {-kToteTop, kToteHeight}};
  s.view(View::Front).strokes = {test::makeStroke("f-sil", StrokeType::Silhouette, front, true),
                                 test::makeStroke("f-opening", StrokeType::Border, {front[3], front[2]}, false),
                                 test::makeStroke("f-gusset", StrokeType::Seam, {front[3], front[0], front[1], front[2]}, false)};
  s.view(View::Side).strokes = {
      test::makeStroke("s-sil", StrokeType::Silhouette, test::rectangle(-kToteDepth, 0, kToteDepth, kToteHeight), true)};
  return s;
}

// A duffel: a tube along x (half length 230) whose side view is a 96-gon of radius 110 standing
// on z = 0, a closed seam along it (the round ends) and a zip along the front outline's top.
constexpr double kDuffelRadius = 110, kDuffelHalf = 230;
std::vector<Eigen::Vector2d> duffelCircle() {
  std::vector<Eigen::Vector2d> c;
  for (int k = 0; k < 96; ++k) {
    const double a = 2 * M_PI * k / 96 - M_PI / 2;
    c.push_back({kDuffelRadius * std::cos(a), kDuffelRadius + kDuffelRadius * std::sin(a)});
  }
  return c;
}
Sketch duffel() {
  Sketch s;
  s.view(View::Front).present = s.view(View::Side).present = true;
  const double top = 2 * kDuffelRadius;
  s.view(View::Front).strokes = {
      test::makeStroke("f-sil", StrokeType::Silhouette, test::rectangle(-kDuffelHalf, 0, kDuffelHalf, top), true),
      test::makeStroke("f-zip", StrokeType::Seam, {{-kDuffelHalf, top}, {kDuffelHalf, top}}, false)};
  s.view(View::Side).strokes = {test::makeStroke("s-sil", StrokeType::Silhouette, duffelCircle(), true),
                                test::makeStroke("s-ends", StrokeType::Seam, duffelCircle(), true)};
  return s;
}

// A bag with end gussets: the side outline an arch on a flat bottom with a flat top (the
// opening), the front a trapezoid (half-width 170 at the bottom, 150 at the top, height 200),
// and a seam along the side outline's sides and bottom.
constexpr double kBagBottom = 170, kBagTop = 150, kBagHeight = 200;
std::vector<Eigen::Vector2d> bagArch() {
  std::vector<Eigen::Vector2d> arch{{-80, 0}, {80, 0}};
  for (int k = 1; k <= 8; ++k) {  // the right side bulging out, then in toward the top
    const double z = kBagHeight * k / 8;
    arch.push_back({80 + 10 * std::sin(M_PI * z / kBagHeight) - 20 * z / kBagHeight, z});
  }
  for (int k = 8; k >= 1; --k) arch.push_back({-arch[static_cast<size_t>(k + 1)].x(), arch[static_cast<size_t>(k + 1)].y()});
  return arch;
}
Sketch endGussetBag() {
  Sketch s;
  s.view(View::Front).present = s.view(View::Side).present = true;
  const std::vector<Eigen::Vector2d> arch = bagArch();  // bottom (0, 1), up the right (to 9), down the left (10 to 17)
  std::vector<Eigen::Vector2d> seam;
  for (size_t k = 10; k < arch.size(); ++k) seam.push_back(arch[k]);  // down the left side from its top
  seam.push_back(arch[0]);
  for (size_t k = 1; k <= 9; ++k) seam.push_back(arch[k]);  // across the bottom and up the right
  s.view(View::Front).strokes = {test::makeStroke(
      "f-sil", StrokeType::Silhouette, {{-kBagBottom, 0}, {kBagBottom, 0}, {kBagTop, kBagHeight}, {-kBagTop, kBagHeight}}, true)};
  s.view(View::Side).strokes = {test::makeStroke("s-sil", StrokeType::Silhouette, arch, true),
                                test::makeStroke("s-opening", StrokeType::Border, {arch[9], arch[10]}, false),
                                test::makeStroke("s-body", StrokeType::Seam, seam, false)};
  return s;
}

}  // namespace

class TestCreaseSeams : public QObject {
  Q_OBJECT
 private slots:
  void aSeamAlongTheOutlineIsItsRun() {
    // A U along a rectangle's left side, bottom and right side covers those three segments and
    // leaves nothing off the outline, drawn a few tenths off it or on it.
    Sketch s = test::boxSketch(100, 50, 80);
    for (const auto& pts : {std::vector<Eigen::Vector2d>{{-100.4, 80}, {-99.7, 0.3}, {100, -0.5}, {100.2, 80}},
                            std::vector<Eigen::Vector2d>{{-100, 80}, {-100, 0}, {100, 0}, {100, 80}}}) {
      const Stroke u = test::makeStroke("f-u", StrokeType::Seam, pts, false);
      const SeamAlongOutlines along = seamAlongOutlines(s, View::Front, u);
      QCOMPARE(along.runs.size(), size_t(1));
      QCOMPARE(along.runs[0].outline, 0);
      QCOMPARE(along.runs[0].segments, (std::vector<int>{0, 1, 3}));
      QVERIFY(along.off.empty());
      QVERIFY(isOutlineSeam(s, View::Front, u));
    }
    // Closed round the whole outline, with a wobble 1.6 mm out of the band under the bottom's
    // middle: still all of it (the wobble, where the loop's stretches begin, bridged round it).
    const Stroke round =
        test::makeStroke("f-round", StrokeType::Seam, {{-100, 0}, {-2, 0}, {0, -1.6}, {2, 0}, {100, 0}, {100, 80}, {-100, 80}}, true);
    const SeamAlongOutlines all = seamAlongOutlines(s, View::Front, round);
    QCOMPARE(all.runs.size(), size_t(1));
    QCOMPARE(all.runs[0].segments, (std::vector<int>{0, 1, 2, 3}));
    QVERIFY(all.off.empty());
  }

  void aSeamThatLeavesTheOutlineIsOrdinaryFromThere() {
    // Along the bottom for 60 mm, then up into the front: a run on the bottom segment and an
    // ordinary seam from where it leaves (starting on the outline) to its end.
    Sketch s = test::boxSketch(100, 50, 80);
    const Stroke seam = test::makeStroke("f-s", StrokeType::Seam, {{-100, 0}, {20, 0}, {20, 60}}, false);
    const SeamAlongOutlines along = seamAlongOutlines(s, View::Front, seam);
    QCOMPARE(along.runs.size(), size_t(1));
    QCOMPARE(along.runs[0].segments, (std::vector<int>{0}));
    QCOMPARE(along.off.size(), size_t(1));
    const auto& off = along.off[0];
    QVERIFY(off.back().isApprox(Eigen::Vector2d(20, 60)));
    QVERIFY2(off.front().y() <= 1.0 && std::abs(off.front().x() - 20) <= 1.0, qPrintable(QString("%1 %2").arg(off.front().x()).arg(off.front().y())));
    // A seam across the middle, one ending on the outline, and one that only passes along it in
    // its middle (down to the bottom, 30 mm along it, and up again) run along no outline.
    for (const auto& pts : {std::vector<Eigen::Vector2d>{{-50, 0}, {-50, 80}}, std::vector<Eigen::Vector2d>{{-100, 40}, {100, 40}},
                            std::vector<Eigen::Vector2d>{{-40, 80}, {-30, 0.5}, {0, 0.5}, {10, 80}}}) {
      const Stroke across = test::makeStroke("f-x", StrokeType::Seam, pts, false);
      QVERIFY(!isOutlineSeam(s, View::Front, across));
      QCOMPARE(seamAlongOutlines(s, View::Front, across).off.size(), size_t(1));
    }
  }

  void uGussetToteIsFrontBackAndGusset() {
    const PipelineResult r = runPipeline(tote(), {});
    verifyPieces(r, 3);
    if (QTest::currentTestFailed()) return;
    const UnfoldResult& u = r.unfolding;
    // Front and back: the side prism's walls y = -+55, each the front outline itself.
    for (double y : {-kToteDepth, kToteDepth}) {
      const Pattern* p = patternWhere(u, [&](const Eigen::Vector3d& q) { return std::abs(q.y() - y) <= 1e-6; });
      QVERIFY2(p, qPrintable(QString("no panel on y = %1").arg(y)));
      const double residual = fitResidual(p->uv, developed(*p, [&](int i) { return Eigen::Vector2d(p->panel.V(i, 0), p->panel.V(i, 2)); }));
      QVERIFY2(residual <= 0.1, qPrintable(QString("panel on y = %1 is %2 mm off the front outline").arg(y).arg(residual)));
      const double area = (kToteBottom + kToteTop) * kToteHeight;
      QVERIFY2(std::abs(p->figures.area_error) <= 1e-4, qPrintable(QString("area error %1 of %2 mm2").arg(p->figures.area_error).arg(area)));
    }
    // The gusset: the front prism's walls along the U, a strip as wide as the side view (110 mm)
    // and as long as the U (its arclength 2 x sqrt(30^2 + 300^2) + 300 mm).
    const std::vector<Eigen::Vector2d> outline{{-kToteBottom, 0}, {kToteBottom, 0}, {kToteTop, kToteHeight}, {-kToteTop, kToteHeight}};
    const Pattern* front = patternWhere(u, [](const Eigen::Vector3d& q) { return std::abs(q.y() + kToteDepth) <= 1e-6; });
    const Pattern* back = patternWhere(u, [](const Eigen::Vector3d& q) { return std::abs(q.y() - kToteDepth) <= 1e-6; });
    const Pattern* gusset = nullptr;
    for (const Pattern& p : u.patterns)
      if (&p != front && &p != back) gusset = &p;
    QVERIFY(gusset);
    // Its development: arclength along the front outline from the top left corner, by y.
    const Eigen::Vector2d top_left(-kToteTop, kToteHeight);
    auto develop = [&](int i) {
      const Eigen::Vector3d q = gusset->panel.V.row(i).transpose();
      const double s = arclengthOn(outline, {q.x(), q.z()});
      const double from_top_left = std::fmod(s - arclengthOn(outline, top_left) + 1e4 * PolylineArclength(outline, true).total(), PolylineArclength(outline, true).total());
      return Eigen::Vector2d(from_top_left, q.y());
    };
    const double residual = fitResidual(gusset->uv, developed(*gusset, develop));
    QVERIFY2(residual <= 0.1, qPrintable(QString("gusset %1 mm off its development").arg(residual)));
    const double length = 2 * std::hypot(kToteTop - kToteBottom, kToteHeight) + 2 * kToteBottom;
    const Eigen::MatrixX2d dev = developed(*gusset, develop);
    const double s0 = dev.col(0).minCoeff(), s1 = dev.col(0).maxCoeff();
    QVERIFY2(std::abs((s1 - s0) / length - 1) <= 1e-3, qPrintable(QString("gusset %1 mm long, U %2").arg(s1 - s0).arg(length)));
    QVERIFY2(std::abs(dev.col(1).maxCoeff() - dev.col(1).minCoeff() - 2 * kToteDepth) <= 0.1, "gusset width");
    // Both creases are listed, the near one under the stroke's id.
    QVERIFY(seamNamed(u, "f-gusset"));
    QVERIFY(seamNamed(u, "f-gusset (far)"));
    for (const char* id : {"f-gusset", "f-gusset (far)"})
      QVERIFY2(std::abs(seamNamed(u, id)->length_3d_mm - length) <= 0.1, qPrintable(QString("%1: %2 mm").arg(id).arg(seamNamed(u, id)->length_3d_mm)));
  }

  void duffelIsATubeAndTwoRoundEnds() {
    const PipelineResult r = runPipeline(duffel(), {});
    verifyPieces(r, 3);
    if (QTest::currentTestFailed()) return;
    const UnfoldResult& u = r.unfolding;
    const std::vector<Eigen::Vector2d> circle = duffelCircle();
    const double perimeter = PolylineArclength(circle, true).total();
    // The ends: discs in x = -+230 (the 96-gon), unrolled as they lie.
    for (double x : {-kDuffelHalf, kDuffelHalf}) {
      const Pattern* p = patternWhere(u, [&](const Eigen::Vector3d& q) { return std::abs(q.x() - x) <= 1e-6; });
      QVERIFY2(p, qPrintable(QString("no end at x = %1").arg(x)));
      const double residual = fitResidual(p->uv, developed(*p, [&](int i) { return Eigen::Vector2d(p->panel.V(i, 1), p->panel.V(i, 2)); }));
      QVERIFY2(residual <= 0.1, qPrintable(QString("end at x = %1 is %2 mm off the disc").arg(x).arg(residual)));
      for (int i : p->panel.boundary_loops.at(0))
        QVERIFY(distanceToPolyline(circle, true, {p->panel.V(i, 1), p->panel.V(i, 2)}) <= 1e-6);
    }
    // The tube: cut along the zip at the top, a rectangle of the 96-gon's perimeter by 460 mm.
    const Pattern* tube = nullptr;
    for (const Pattern& p : u.patterns)
      if (p.panel.V.col(0).maxCoeff() - p.panel.V.col(0).minCoeff() > 1) tube = &p;
    QVERIFY(tube);
    // Arclength from the top (the zip); a point on the zip goes to the side its neighbours are on.
    const double s_top = arclengthOn(circle, {0, 2 * kDuffelRadius});
    std::vector<double> s(static_cast<size_t>(tube->uv.rows()));
    for (int i = 0; i < tube->uv.rows(); ++i)
      s[static_cast<size_t>(i)] = std::fmod(arclengthOn(circle, {tube->panel.V(i, 1), tube->panel.V(i, 2)}) - s_top + 2 * perimeter, perimeter);
    std::vector<double> lean(s.size(), 0);
    for (int f = 0; f < tube->panel.F.rows(); ++f)
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j) {
          const double sj = s[static_cast<size_t>(tube->panel.F(f, j))];
          if (sj > 1e-6 && sj < perimeter - 1e-6) lean[static_cast<size_t>(tube->panel.F(f, k))] += sj - perimeter / 2;
        }
    for (size_t i = 0; i < s.size(); ++i)
      if ((s[i] < 1e-6 || s[i] > perimeter - 1e-6) && lean[i] > 0) s[i] = perimeter;
      else if (s[i] > perimeter - 1e-6) s[i] = 0;
    const double residual = fitResidual(tube->uv, developed(*tube, [&](int i) { return Eigen::Vector2d(s[static_cast<size_t>(i)], tube->panel.V(i, 0)); }));
    QVERIFY2(residual <= 0.1, qPrintable(QString("tube %1 mm off its rectangle (perimeter %2)").arg(residual).arg(perimeter)));
    QVERIFY(seamNamed(u, "s-ends"));
    QVERIFY(seamNamed(u, "s-ends (far)"));
    QVERIFY(seamNamed(u, "f-zip"));
    QVERIFY2(std::abs(seamNamed(u, "s-ends")->length_3d_mm - perimeter) <= 0.1, "round end's seam");
  }

  void endGussetsAreTheArchScaledByTheirSlant() {
    const PipelineResult r = runPipeline(endGussetBag(), {});
    verifyPieces(r, 3);
    if (QTest::currentTestFailed()) return;
    const UnfoldResult& u = r.unfolding;
    // An end lies in the plane through the front's slanted side; in that plane a point at height
    // z is z / cos(slant) up the wall: the arch scaled so along z.
    const double slant = std::atan2(kBagBottom - kBagTop, kBagHeight);
    for (double sign : {-1.0, 1.0}) {
      auto onEnd = [&](const Eigen::Vector3d& q) { return std::abs(sign * q.x() - (kBagBottom - (kBagBottom - kBagTop) * q.z() / kBagHeight)) <= 1e-6; };
      const Pattern* p = patternWhere(u, onEnd);
      QVERIFY2(p, qPrintable(QString("no end on the %1 side").arg(sign < 0 ? "left" : "right")));
      const double residual = fitResidual(p->uv, developed(*p, [&](int i) { return Eigen::Vector2d(p->panel.V(i, 1), p->panel.V(i, 2) / std::cos(slant)); }));
      QVERIFY2(residual <= 0.1, qPrintable(QString("end %1 mm off the scaled arch").arg(residual)));
      for (int i : p->panel.boundary_loops.at(0))
        QVERIFY(distanceToPolyline(bagArch(), true, {p->panel.V(i, 1), p->panel.V(i, 2)}) <= 1e-6);
    }
    QVERIFY(seamNamed(u, "s-body"));
    QVERIFY(seamNamed(u, "s-body (far)"));
  }

  void aSeamAlongAnOutlineThatNothingMeetsIsWarnedAbout() {
    // The cylinder's front outline's top side: its wall, the cap, is trimmed away by the top
    // border, and the rim left there is the surface's edge, so a seam along it separates nothing.
    Sketch s = test::loadExample("cylinder");
    s.view(View::Front).strokes.push_back(test::makeStroke("f-rim", StrokeType::Seam, {{-40, 100}, {40, 100}}, false));
    const PipelineResult r = runPipeline(s, {});
    QVERIFY(r.ok);
    const auto w = std::find_if(r.diag.warnings.begin(), r.diag.warnings.end(), [](const Diagnostic& d) { return d.code == Code::SeamSeparatesNothing; });
    QVERIFY(w != r.diag.warnings.end());
    QCOMPARE(w->stroke, std::string("f-rim"));
  }
};

QTEST_APPLESS_MAIN(TestCreaseSeams)
#include "test_crease_seams.moc"
