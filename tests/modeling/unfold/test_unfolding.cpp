// Unfolding: ABF++ and its layout against analytic oracles, CGAL's LSCM as the reference,
// and the figures of every example's patterns.
//
// Over 450 lines: analytic oracles (cylinder, planar panel, sphere cap), outline truing, the
// warnings a pattern can get, and every example's pattern figures, sharing the grid meshes and
// the examples' cached results.
#include "pipeline/pipeline.h"
#include "support/examples.h"
#include "support/grid_meshes.h"
#include "unfold/abf_plus_plus.h"
#include "unfold/angles_to_positions.h"
#include "unfold/distortion_hint.h"
#include "unfold/lscm.h"
#include "unfold/outline_truing.h"
#include "unfold/panel_cut.h"
#include "unfold/pattern_figures.h"

#include <Eigen/Geometry>
#include <QtTest/QtTest>

#include <set>

using namespace sf;

namespace {

Eigen::MatrixX2d unfold(const test::GridMesh& g, AbfResult* abf_out = nullptr) {
  const AbfResult abf = abfPlusPlus(g.V, g.F);
  if (abf_out) *abf_out = abf;
  if (!abf.converged) return {};
  return positionsFromAngles(g.V, g.F, abf.angles).value_or(Eigen::MatrixX2d());
}

PatternFigures figures(const test::GridMesh& g, const Eigen::MatrixX2d& uv) {
  return measurePattern(g.V, g.F, uv, boundaryLoops(g.F, static_cast<int>(g.V.rows())));
}

// The example cylinder's rim: the top view's 96-gon of radius 40 mm.
const double kExamplePerimeter_mm = 96 * 2 * 40 * std::sin(M_PI / 96);

// The length (mm) of a pattern's unsewn outline, its rims.
double rimLength(const Pattern& p) {
  double rims = 0;
  for (const PatternLine& l : p.lines)
    if (l.kind == PatternLine::Kind::Cut) rims += (p.uv.row(l.a) - p.uv.row(l.b)).norm();
  return rims;
}

// Every outline edge of the mesh, as trueOutline takes them.
std::vector<std::array<int, 2>> outlineEdges(const test::GridMesh& g) {
  std::vector<std::array<int, 2>> edges;
  for (const auto& loop : boundaryLoops(g.F, static_cast<int>(g.V.rows())))
    for (size_t k = 0; k < loop.size(); ++k) edges.push_back({loop[k], loop[(k + 1) % loop.size()]});
  return edges;
}

double worstLengthError(const test::GridMesh& g, const std::vector<std::array<int, 2>>& edges, const Eigen::MatrixX2d& uv) {
  double worst = 0;
  for (const auto& [a, b] : edges) worst = std::max(worst, std::abs((uv.row(a) - uv.row(b)).norm() / (g.V.row(a) - g.V.row(b)).norm() - 1));
  return worst;
}

// Mean |3D angle - pattern angle| in degrees.
double meanAngleError(const test::GridMesh& g, const Eigen::MatrixX2d& uv) { return figures(g, uv).angle_error_mean_deg; }

}  // namespace

class TestUnfolding : public QObject {
  Q_OBJECT
 private slots:
  void cylinderUnfoldsToItsRectangle() {
    const double r = 40, h = 100;
    const int sides = 48;
    const test::GridMesh g = test::openCylinder(r, h, sides, 20);
    AbfResult abf;
    const Eigen::MatrixX2d uv = unfold(g, &abf);
    QVERIFY(abf.converged);
    QVERIFY2(abf.iterations <= 10, qPrintable(QString::number(abf.iterations)));
    QCOMPARE(uv.rows(), g.V.rows());
    // The rectangle's sides: the bottom row's length is the polygon's perimeter, the first column h.
    const double perimeter = sides * 2 * r * std::sin(M_PI / sides);
    const int row = sides + 1;
    double bottom = 0;
    for (int i = 0; i < sides; ++i) bottom += (uv.row(i + 1) - uv.row(i)).norm();
    const double width = (uv.row(sides) - uv.row(0)).norm();  // straight: the corners of the rectangle
    const double height = (uv.row(20 * row) - uv.row(0)).norm();
    QVERIFY2(std::abs(width / perimeter - 1) < 1e-3, qPrintable(QString("width %1 vs %2").arg(width).arg(perimeter)));
    QVERIFY2(std::abs(bottom / perimeter - 1) < 1e-3, qPrintable(QString("bottom %1").arg(bottom)));
    QVERIFY2(std::abs(height / h - 1) < 1e-3, qPrintable(QString("height %1").arg(height)));
    const PatternFigures f = figures(g, uv);
    QCOMPARE(f.flipped_triangles, 0);
    QVERIFY2(f.l2_stretch <= 1.001, qPrintable(QString::number(f.l2_stretch, 'g', 10)));
    QVERIFY(!f.self_overlap);
    QVERIFY2(std::abs(f.area_2d_mm2 / f.area_3d_mm2 - 1) < 1e-6, "1:1, not normalised");
    // Exactly developable: the fidelity figures are zero.
    QVERIFY2(std::abs(f.area_error) < 1e-6, qPrintable(QString::number(f.area_error)));
    QVERIFY2(f.edge_error_max < 1e-6, qPrintable(QString::number(f.edge_error_max)));
    QVERIFY(f.edge_error_mean <= f.edge_error_p95 && f.edge_error_p95 <= f.edge_error_max);
    QVERIFY2(f.curvature_deg < 1e-9, qPrintable(QString::number(f.curvature_deg)));
    QVERIFY(!patternDistorted(f));
  }

  void sphereCapsCurvatureIsGaussBonnets() {
    // A disk's interior angle defects sum to 2 pi minus the boundary's turning (sum of pi minus
    // each boundary vertex's angle sum): the discrete Gauss-Bonnet theorem, exact. On a sphere
    // every defect of a regular grid on it is positive, so curvature_deg is that sum; and it is
    // about the cap's area over r^2. ABF++ keeps the angles and scales the pattern to the 3D
    // lengths, so its area is about right but its edges stretch and shrink: distorted.
    const double r = 100, e = 60;
    const test::GridMesh g = test::gridMesh(24, 24, [&](double s, double t) {
      const double x = (2 * s - 1) * e, y = (2 * t - 1) * e;
      return Eigen::Vector3d(x, y, std::sqrt(r * r - x * x - y * y));
    }, 0.0);
    const Eigen::MatrixX2d uv = unfold(g);
    const PatternFigures f = figures(g, uv);
    const Eigen::MatrixX3d angles = cornerAngles(Eigen::MatrixXd(g.V), g.F);
    std::vector<double> sum(static_cast<size_t>(g.V.rows()), 0.0);
    for (Eigen::Index t = 0; t < g.F.rows(); ++t)
      for (int k = 0; k < 3; ++k) sum[static_cast<size_t>(g.F(t, k))] += angles(t, k);
    double turning = 0;
    const auto loops = boundaryLoops(g.F, static_cast<int>(g.V.rows()));
    for (int v : loops.at(0)) turning += M_PI - sum[static_cast<size_t>(v)];
    const double gauss_bonnet_deg = (2 * M_PI - turning) * 180 / M_PI;
    QVERIFY2(std::abs(f.curvature_deg - gauss_bonnet_deg) < 1e-9, qPrintable(QString("%1 vs %2").arg(f.curvature_deg).arg(gauss_bonnet_deg)));
    const double cap_area_over_r2 = f.area_3d_mm2 / (r * r) * 180 / M_PI;
    QVERIFY2(std::abs(f.curvature_deg / cap_area_over_r2 - 1) < 0.15, qPrintable(QString("%1 vs %2").arg(f.curvature_deg).arg(cap_area_over_r2)));
    qInfo("sphere cap: area error %.3f %%, edge p95 %.2f %%, curvature %.2f deg", 100 * f.area_error, 100 * f.edge_error_p95, f.curvature_deg);
    QVERIFY2(f.edge_error_p95 > kEdgeErrorP95Tolerance && patternDistorted(f), qPrintable(QString::number(f.edge_error_p95)));
  }

  void planarPanelUnfoldsIsometrically() {
    // A tilted plane, irregularly triangulated: every pattern length equals its 3D length.
    const test::GridMesh g = test::gridMesh(15, 10, [](double s, double t) {
      return Eigen::Vector3d(120 * s, 80 * t * std::cos(0.6), 80 * t * std::sin(0.6));
    });
    const Eigen::MatrixX2d uv = unfold(g);
    QCOMPARE(uv.rows(), g.V.rows());
    double worst = 0;
    for (Eigen::Index f = 0; f < g.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = g.F(f, k), b = g.F(f, (k + 1) % 3);
        worst = std::max(worst, std::abs((uv.row(a) - uv.row(b)).norm() - (g.V.row(a) - g.V.row(b)).norm()));
      }
    QVERIFY2(worst < 1e-6, qPrintable(QString("worst length error %1 mm").arg(worst)));
    QVERIFY(figures(g, uv).linf_stretch < 1 + 1e-9);
  }

  void sphereCapBeatsLscm() {
    const test::GridMesh g = test::sphereCap(100, 60, 24);
    AbfResult abf;
    const Eigen::MatrixX2d uv = unfold(g, &abf);
    QVERIFY(abf.converged);
    QVERIFY(abf.residual < 1e-9);
    const PatternFigures f = figures(g, uv);
    QCOMPARE(f.flipped_triangles, 0);
    QVERIFY(std::isfinite(f.l2_stretch) && f.l2_stretch > 1.0);
    const auto lscm = cgalLscm(g.V, g.F);
    QVERIFY(lscm.has_value());
    const double abf_error = meanAngleError(g, uv), lscm_error = meanAngleError(g, *lscm);
    qInfo("sphere cap angle error: ABF++ %.4f deg, LSCM %.4f deg; L2 %.4f", abf_error, lscm_error, f.l2_stretch);
    QVERIFY2(abf_error <= lscm_error, qPrintable(QString("%1 > %2").arg(abf_error).arg(lscm_error)));
  }

  void abfMeetsItsConstraints() {
    // Many interior vertices (the trap of algorithms.md): every constraint holds at the end.
    const test::GridMesh g = test::sphereCap(80, 50, 30);
    const AbfResult abf = abfPlusPlus(g.V, g.F);
    QVERIFY(abf.converged);
    for (Eigen::Index f = 0; f < g.F.rows(); ++f) QVERIFY(std::abs(abf.angles.row(f).sum() - M_PI) < 1e-9);
    std::vector<double> sum(static_cast<size_t>(g.V.rows()), 0.0);
    for (Eigen::Index f = 0; f < g.F.rows(); ++f)
      for (int k = 0; k < 3; ++k) sum[static_cast<size_t>(g.F(f, k))] += abf.angles(f, k);
    const int n = 31;
    for (int j = 1; j < n - 1; ++j)
      for (int i = 1; i < n - 1; ++i) QVERIFY(std::abs(sum[static_cast<size_t>(j * n + i)] - 2 * M_PI) < 1e-9);
  }

  void truingBringsASphereCapsOutlineToLength() {
    // A sphere cap is not developable: ABF++ keeps its angles and its outline comes out short.
    // Trued, every outline edge has its 3D length, no triangle turns over, one vertex stays.
    const test::GridMesh g = test::sphereCap(100, 60, 24);
    Eigen::MatrixX2d uv = unfold(g);
    QCOMPARE(uv.rows(), g.V.rows());
    const auto edges = outlineEdges(g);
    const double before = worstLengthError(g, edges, uv);
    const Eigen::RowVector2d anchor = uv.row(0);
    const OutlineTruing t = trueOutline(g.V, g.F, boundaryLoops(g.F, static_cast<int>(g.V.rows())), edges, uv);
    const double after = worstLengthError(g, edges, uv);
    qInfo("sphere cap outline: edges off their 3D length by up to %.3f %% before truing, %.5f %% after (%d iterations)", 100 * before,
          100 * after, t.iterations);
    QVERIFY(t.kept);
    QCOMPARE(t.edges, static_cast<int>(edges.size()));
    QVERIFY2(before > 0.01, qPrintable(QString::number(before)));
    QVERIFY2(after < 1e-3, qPrintable(QString::number(after)));
    QCOMPARE(t.length_error_after, after);
    QCOMPARE(figures(g, uv).flipped_triangles, 0);
    QVERIFY2((uv.row(0) - anchor).norm() < 1e-6, qPrintable(QString("vertex 0 moved %1 mm").arg((uv.row(0) - anchor).norm())));
  }

  void truingLeavesAnIsometricPatternAlone() {
    // The cut cylinder's pattern is already isometric, so the truing has nothing to change.
    const test::GridMesh g = test::openCylinder(40, 100, 48, 20);
    Eigen::MatrixX2d uv = unfold(g);
    const Eigen::MatrixX2d before = uv;
    const auto loops = boundaryLoops(g.F, static_cast<int>(g.V.rows()));
    const OutlineTruing t = trueOutline(g.V, g.F, loops, outlineEdges(g), uv);
    QVERIFY(t.kept);
    const double moved = (uv - before).rowwise().norm().maxCoeff();
    QVERIFY2(moved < 1e-4, qPrintable(QString("moved %1 mm").arg(moved)));
    // Without sewn edges nothing runs.
    const OutlineTruing none = trueOutline(g.V, g.F, loops, {}, uv);
    QVERIFY(!none.kept && none.edges == 0 && none.iterations == 0);
  }

  void distortedPieceIsTruedAsFarAsItGoes() {
    // A traced knee-high boot (tests/data/regression): ABF++ leaves its shaft's seam edges up to
    // 8 % off their 3D lengths, and the first full truing step already turns a triangle over, so
    // no full-step iterate could stand (outline-not-trued, the seam's sides left apart). Steps
    // shortened until valid true it as far as it goes: no flips, no overlap, the seam's two sides
    // within 1 mm of each other.
    const PipelineResult r = runPipeline(test::loadRegression("knee-high-traced-level-sole.sfold"), {});
    QVERIFY2(r.ok, r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
    for (const Diagnostic& d : r.unfolding.diag.warnings) QVERIFY2(d.code != Code::OutlineNotTrued, d.message.c_str());
    for (const Pattern& p : r.unfolding.patterns) {
      qInfo("%s: sewn edges off by up to %.2f %% before truing, %.2f %% after %d steps", p.name.c_str(), 100 * p.truing.length_error_before,
            100 * p.truing.length_error_after, p.truing.iterations);
      QVERIFY(p.truing.kept);
      QVERIFY(p.truing.length_error_after < 0.5 * p.truing.length_error_before);
      QCOMPARE(p.figures.flipped_triangles, 0);
      QVERIFY(!p.figures.self_overlap);
    }
    for (const SeamFigures& s : r.unfolding.seams)
      QVERIFY2(std::abs(s.length_a_mm - s.length_b_mm) <= 1, qPrintable(QString("%1: %2 against %3 mm").arg(s.id.c_str()).arg(s.length_a_mm).arg(s.length_b_mm)));
  }

  void truingLeavesNoTriangleSqueezedFlat() {
    // The boot at about 2k vertices: its front panel has an interior triangle of 156 degrees,
    // which ABF++ lays at a twelfth of its area and the stiff outline then squeezed to 2e-5 of
    // it (the piece's L2 stretch read 78). The inner vertices of such triangles are relaxed
    // with the outline held, so the seams keep their trued lengths.
    PipelineOptions options;
    options.target_vertices = 2000;
    const PipelineResult r = runPipeline(test::loadExample("boot"), options);
    QVERIFY(r.ok);
    for (const Pattern& p : r.unfolding.patterns) {
      QVERIFY(p.truing.kept);
      double worst = 1e300;
      for (Eigen::Index t = 0; t < p.panel.F.rows(); ++t) {
        const Eigen::Vector3d a = p.panel.V.row(p.panel.F(t, 0)), b = p.panel.V.row(p.panel.F(t, 1)), c = p.panel.V.row(p.panel.F(t, 2));
        const Eigen::Vector2d u = p.uv.row(p.panel.F(t, 1)) - p.uv.row(p.panel.F(t, 0)), w = p.uv.row(p.panel.F(t, 2)) - p.uv.row(p.panel.F(t, 0));
        worst = std::min(worst, (u.x() * w.y() - u.y() * w.x()) / (b - a).cross(c - a).norm());
      }
      qInfo("%s: smallest pattern triangle %.4f of its 3D area, L2 stretch %.4f, sewn edges off by up to %.3f %%", p.name.c_str(), worst,
            p.figures.l2_stretch, 100 * p.truing.length_error_after);
      QVERIFY(worst >= 0.01);
      QVERIFY(p.figures.l2_stretch < 1.1);
      QVERIFY(p.truing.length_error_after < 0.01);
    }
  }

  void corpusPanelsThatFellBackAreFlattenedByAbf_data() {
    // Generated designs (from the corpus) whose one panel ABF++ once left to CGAL's LSCM, which
    // turned triangles over.
    QTest::addColumn<QString>("file");
    // ABF++ stopped after 14 Newton steps at a residual of 2e-6 rad, its system singular where a
    // sliver's angle heads for zero (LSCM: 48 triangles over). Angles that close are laid out;
    // with stalled steps taken whole (below) it now converges.
    QTest::newRow("backpack, nearly converged") << "backpack-abf-stops-short.sfold";
    // The Newton direction drove an angle through 0 and the damped steps shrank to nothing
    // (residual 0.97 for 300 steps; LSCM: 52 over). The stalled step is taken whole, clamped.
    QTest::newRow("clutch, stalled") << "clutch-abf-stall.sfold";
  }
  void corpusPanelsThatFellBackAreFlattenedByAbf() {
    QFETCH(QString, file);
    const PipelineResult r = runPipeline(test::loadRegression(file.toStdString()), {});
    QVERIFY(r.ok);
    for (const Diagnostic& d : r.unfolding.diag.warnings) QVERIFY2(d.code != Code::UnfoldFallback, d.message.c_str());
    QCOMPARE(r.unfolding.patterns.size(), size_t(1));
    const Pattern& p = r.unfolding.patterns[0];
    qInfo("%s: %d Newton steps, %d triangles turned over", p.name.c_str(), p.newton_iterations, p.figures.flipped_triangles);
    QCOMPARE(p.method, std::string("abf++"));
    QCOMPARE(p.figures.flipped_triangles, 0);
    QVERIFY(!p.figures.self_overlap);
  }

  void examplesGiveCleanPatterns() {
    // Every example with its seams: disks only, no flips, no overlap, the sides of each seam agree.
    for (const std::string& example : test::exampleNames()) {
      const char* name = example.c_str();
      const PipelineResult& r = test::exampleResult(name);
      QVERIFY2(r.ok, name);
      const UnfoldResult& u = r.unfolding;
      QVERIFY2(u.diag.errors.empty(), name);
      QVERIFY2(!u.patterns.empty(), name);
      for (const Pattern& p : u.patterns) {
        QVERIFY2(p.figures.flipped_triangles == 0, qPrintable(QString("%1 %2: %3 flips").arg(name).arg(p.name.c_str()).arg(p.figures.flipped_triangles)));
        QVERIFY2(!p.figures.self_overlap, name);
        QVERIFY2(p.method == "abf++", qPrintable(QString("%1 %2: %3").arg(name).arg(p.name.c_str()).arg(p.method.c_str())));
      }
      double worst = 0;
      for (const SeamFigures& s : u.seams) worst = std::max(worst, std::abs(s.length_a_mm / s.length_b_mm - 1));
      qInfo("%s: %zu pattern(s), L2 %.4f, Linf %.3f, worst seam mismatch %.3f %%", name, u.patterns.size(), u.l2_stretch,
            u.linf_stretch, 100 * worst);
      // The outlines are trued, so the two sides of a seam agree although no example is fully
      // developable (without the truing the sides of the boot's front seam differ by 5 %).
      for (const Diagnostic& d : u.diag.warnings) QVERIFY2(d.code != Code::OutlineNotTrued, qPrintable(QString("%1: %2").arg(name).arg(d.message.c_str())));
      QVERIFY2(worst <= 0.005, qPrintable(QString("%1: seam sides differ by %2 %").arg(name).arg(100 * worst)));
    }
  }

  void examplesAreWithinTolerance() {
    // Every example's pieces sew into the drawn shape: |area error| <= 1 %, edge p95 <= 2 %, the
    // sides of every seam within 0.2 mm, no flip or overlap. The bags are built of panels
    // seamed along their outlines, each on one extrusion of the hull. The boot's lasted pieces
    // are judged by the lasting rule, which this leaves out.
    for (const std::string& name : test::exampleNames()) {
      if (name == "boot") continue;
      const UnfoldResult& u = test::exampleResult(name).unfolding;
      for (const Pattern& p : u.patterns) {
        const QString where = QString("%1 %2").arg(name.c_str()).arg(p.name.c_str());
        QVERIFY2(std::abs(p.figures.area_error) <= 0.01, qPrintable(where + QString(": area %1").arg(p.figures.area_error)));
        QVERIFY2(p.figures.edge_error_p95 <= 0.02, qPrintable(where + QString(": edge p95 %1").arg(p.figures.edge_error_p95)));
        QVERIFY2(p.figures.flipped_triangles == 0 && !p.figures.self_overlap, qPrintable(where));
      }
      for (const SeamFigures& s : u.seams)
        QVERIFY2(std::abs(s.length_a_mm - s.length_b_mm) <= kSeamSidesTolerance_mm,
                 qPrintable(QString("%1 %2: %3 vs %4 mm").arg(name.c_str()).arg(s.id.c_str()).arg(s.length_a_mm).arg(s.length_b_mm)));
    }
  }

  void seamSidesThatDifferAreWarnedAbout() {
    // seam-sides-differ names exactly the seams whose two pattern edges differ by more than
    // 0.2 mm. A traced pouch (from the corpus) whose body, one piece round a rounded bottom,
    // keeps 650 degrees of curvature: its side of the flap seam comes out 85 mm longer than the
    // flap's, whose pattern is true. No example has such a seam.
    const PipelineResult pouch = runPipeline(test::loadRegression("pouch-traced-body-seam-long.sfold"), {});
    QVERIFY(pouch.ok);
    int warned = 0;
    for (const UnfoldResult* u : std::vector<const UnfoldResult*>{&pouch.unfolding, &test::exampleResult("boot").unfolding, &test::exampleResult("purse").unfolding}) {
      for (const SeamFigures& s : u->seams) {
        const Diagnostic* warning = nullptr;
        for (const Diagnostic& d : u->diag.warnings)
          if (d.code == Code::SeamSidesDiffer && d.message.find("'" + s.id + "'") != std::string::npos) warning = &d;
        QCOMPARE(warning != nullptr, std::abs(s.length_a_mm - s.length_b_mm) > kSeamSidesTolerance_mm);
        if (!warning) continue;
        ++warned;
        QCOMPARE(warning->stroke, s.id);
        QVERIFY2(warning->message.find("cannot be sewn edge to edge") != std::string::npos, warning->message.c_str());
      }
    }
    QCOMPARE(warned, 1);
  }

  void patternsThatCannotBeCutAreWarnedAbout() {
    // pattern-overlaps names exactly the patterns whose outline crosses itself or whose
    // triangles turn over. A drawn chelsea boot (from the corpus) whose front seam is a slit in
    // its one main piece: unfolded, the slit's two sides cross. No example overlaps.
    const PipelineResult boot = runPipeline(test::loadRegression("chelsea-boot-slit-sides-cross.sfold"), {});
    QVERIFY(boot.ok);
    int warned = 0;
    for (const UnfoldResult* u : std::vector<const UnfoldResult*>{&boot.unfolding, &test::exampleResult("boot").unfolding}) {
      for (const Pattern& p : u->patterns) {
        const Diagnostic* warning = nullptr;
        for (const Diagnostic& d : u->diag.warnings)
          if (d.code == Code::PatternOverlaps && d.panel == p.panel.panel) warning = &d;
        QCOMPARE(warning != nullptr, p.figures.self_overlap || p.figures.flipped_triangles > 0);
        if (!warning) continue;
        ++warned;
        QVERIFY2(warning->message.find(p.name + " cannot be cut as one piece") == 0, warning->message.c_str());
      }
    }
    QCOMPARE(warned, 1);
  }

  void distortedPatternsAreWarnedAbout() {
    // pattern-distorted names exactly the panels whose area or edge lengths are out of
    // tolerance, and says where their curvature sits in the sketch's terms.
    int distorted = 0;
    for (const std::string& name : test::exampleNames()) {
      const UnfoldResult& u = test::exampleResult(name).unfolding;
      for (const Pattern& p : u.patterns) {
        const Diagnostic* warning = nullptr;
        for (const Diagnostic& d : u.diag.warnings)
          if (d.code == Code::PatternDistorted && d.panel == p.panel.panel) warning = &d;
        const PatternFigures& f = p.figures;
        qInfo("%s %s: area %+.2f %%, edge p95 %.2f %%, curvature %.1f deg%s", name.c_str(), p.name.c_str(), 100 * f.area_error,
              100 * f.edge_error_p95, f.curvature_deg, warning ? ", warned" : "");
        QCOMPARE(warning != nullptr, patternDistorted(f));
        if (!warning) continue;
        ++distorted;
        QVERIFY2(warning->message.find(p.name) == 0, warning->message.c_str());
        QVERIFY2(warning->message.find(" view (") != std::string::npos, warning->message.c_str());
      }
      double worst = 0;
      for (const Pattern& p : u.patterns) worst = std::max(worst, std::abs(p.figures.area_error));
      QCOMPARE(u.worst_area_error, worst);
    }
    QVERIFY(distorted > 0);
    // The box example without its corner seams, an open tray, cannot lie flat as one piece: its
    // rim does not turn, so by Gauss-Bonnet its defects sum to 360 deg, 90 at each bottom
    // corner, where the outlines' corner creases meet (curvature_deg, a sum of magnitudes, counts
    // what the loop's mesh adds of both signs too). It is warned about, at the corners.
    const PipelineResult tray_run = runPipeline(test::loadTestProject("open-tray.sfold"), {});
    QVERIFY(tray_run.ok);
    const Pattern& tray = tray_run.unfolding.patterns.at(0);
    QVERIFY(patternDistorted(tray.figures));
    QVERIFY2(tray.figures.curvature_deg >= 360 - 1e-6, qPrintable(QString::number(tray.figures.curvature_deg)));
    const auto spots = curvatureSpots(tray.panel, nullptr);
    QVERIFY2(spots.size() >= 4, qPrintable(QString::number(spots.size())));
    for (size_t k = 0; k < 4; ++k) QVERIFY2(spots[k].world.z() < 5, qPrintable(QString::number(spots[k].world.z())));
  }

  void cylinderExampleIsItsRectangle() {
    // The calibration cylinder of the examples (radius 40 as the top view's 96-gon, height 100),
    // cut along its seam: the rims' pattern lengths are the polygon's perimeter, the seam's sides
    // the height. The exact-prism oracle (0.1 %) is cylinderUnfoldsToItsRectangle; this model comes
    // out of the loop about 1 % developable (issue 4), so it gets the seam tolerance, 0.5 %.
    const UnfoldResult& u = test::exampleResult("cylinder").unfolding;
    QCOMPARE(u.patterns.size(), size_t(1));
    const Pattern& p = u.patterns[0];
    const double rims = rimLength(p);
    QVERIFY2(std::abs(rims / (2 * kExamplePerimeter_mm) - 1) < 5e-3,
             qPrintable(QString("rims %1 vs 2 x %2").arg(rims).arg(kExamplePerimeter_mm)));
    QCOMPARE(u.seams.size(), size_t(1));
    for (double side : {u.seams[0].length_a_mm, u.seams[0].length_b_mm})
      QVERIFY2(std::abs(side / 100 - 1) < 5e-3, qPrintable(QString("seam side %1").arg(side)));
    QVERIFY(u.l2_stretch <= 1.001);
  }

  void tubeIsCutOnAlongItsShortestLine() {
    // The cylinder without its seam is a tube, two rims and no cut: it is cut on along the
    // shortest way from rim to rim, a line of the cylinder as long as its height, and unfolds to
    // the same rectangle as with the seam, the cut's two sides each the height (tolerances as in
    // cylinderExampleIsItsRectangle). A warning names the rims and the cut.
    Sketch tube = test::loadExample("cylinder");
    auto& strokes = tube.view(View::Front).strokes;
    strokes.erase(std::remove_if(strokes.begin(), strokes.end(), [](const Stroke& s) { return s.id == "f-seam"; }), strokes.end());
    const PipelineResult r = runPipeline(tube, {});
    QVERIFY(r.ok);
    QVERIFY(r.diag.errors.empty());
    QCOMPARE(r.unfolding.patterns.size(), size_t(1));
    const Pattern& p = r.unfolding.patterns[0];
    QVERIFY(p.panel.isDisk());
    const double rims = rimLength(p);
    QVERIFY2(std::abs(rims / (2 * kExamplePerimeter_mm) - 1) < 5e-3,
             qPrintable(QString("rims %1 vs 2 x %2").arg(rims).arg(kExamplePerimeter_mm)));
    QCOMPARE(r.unfolding.seams.size(), size_t(1));
    const SeamFigures& cut = r.unfolding.seams[0];
    QCOMPARE(cut.id, std::string("panel-0-cut"));
    for (double length : {cut.length_3d_mm, cut.length_a_mm, cut.length_b_mm})
      QVERIFY2(std::abs(length / 100 - 1) < 5e-3, qPrintable(QString("cut %1").arg(length)));
    QVERIFY(r.unfolding.l2_stretch <= 1.001);
    const auto w = std::find_if(r.diag.warnings.begin(), r.diag.warnings.end(), [](const Diagnostic& d) { return d.code == Code::PanelCut; });
    QVERIFY(w != r.diag.warnings.end());
    QCOMPARE(w->panel, 0);
    for (const char* part : {"2 separate loops", "'f-top'", "'f-bottom'", "(100.0 mm)"})
      QVERIFY2(w->message.find(part) != std::string::npos, w->message.c_str());
  }

  void openingInPiecesIsRefusedNamingItsBorder() {
    // A traced tote whose top opening leaves the outline's top every 80 mm by up to 2.2 mm (more
    // than conditioning puts onto the outline), so that it trims the hull in patches (6 holes
    // along the top): a disk cut would join them with bridges across the opening, so the panel is
    // refused, no pattern made for it, and the error names the opening.
    const PipelineResult r = runPipeline(test::loadRegression("tote-top-leaving-the-outline.sfold"), {});
    QVERIFY(r.ok);
    std::set<int> panels;
    for (auto f : r.model.mesh.faces()) panels.insert(r.model.panel(f));
    QCOMPARE(r.unfolding.patterns.size() + 1, panels.size());
    QCOMPARE(r.diag.errors.size(), size_t(1));
    const Diagnostic& d = r.diag.errors[0];
    QCOMPARE(d.code, Code::PanelNotDisk);
    QCOMPARE(d.stroke, std::string("f-top"));
    QVERIFY2(d.message.find(" separate holes") != std::string::npos && d.message.find("as 1 separate") == std::string::npos, d.message.c_str());
    for (const Diagnostic& w : r.diag.warnings) QVERIFY(w.code != Code::PanelCut);
  }

  void aTraceThinnedToEveryOtherPointIsStillATrace() {
    // A traced clutch whose side outline was thinned to every other point (samples 3-4 mm apart):
    // its bends still alternate as a hand's do, so it is smoothed as a trace, and its zip opening
    // comes out whole (modelled as drawn, tremble and all, it came out as 21 holes).
    const PipelineResult r = runPipeline(test::loadRegression("clutch-traced-zip-in-patches.sfold"), {});
    QVERIFY(r.ok);
    QVERIFY2(r.diag.errors.empty(), r.diag.errors.empty() ? "" : r.diag.errors[0].message.c_str());
    QCOMPARE(r.unfolding.patterns.size(), size_t(1));
    QVERIFY(std::any_of(r.conditioning.strokes.begin(), r.conditioning.strokes.end(),
                        [](const StrokeConditioning& c) { return c.stroke == "s-sil" && c.smoothed; }));
  }

  void anOutlineTracedOnPastItsStartModelsAsDrawnClean() {
    // A clutch traced with a person's habits (make_corpus.py --habits, seed 41): its side outline
    // closed by running on over its first millimetres, and so refused as crossing itself. Joined
    // where it began, the traced clutch has the drawn one's panels, and every constraint is met.
    const PipelineResult traced = runPipeline(test::loadRegression("clutch-outline-run-on-past-its-start.sfold"), {});
    const PipelineResult drawn = runPipeline(test::loadRegression("clutch-drawn.sfold"), {});
    QVERIFY(traced.ok && drawn.ok);
    QVERIFY2(traced.diag.errors.empty(), traced.diag.errors.empty() ? "" : traced.diag.errors[0].message.c_str());
    QCOMPARE(traced.unfolding.patterns.size(), drawn.unfolding.patterns.size());
    for (const Diagnostic& w : traced.diag.warnings) QVERIFY2(w.code != Code::ConstraintNotMet, w.message.c_str());
    QVERIFY(std::any_of(traced.conditioning.strokes.begin(), traced.conditioning.strokes.end(),
                        [](const StrokeConditioning& c) { return c.stroke == "s-sil" && c.loops_cut; }));
  }

  void closedPanelIsNamedWithTheSeamToAdd() {
    // Without its rims too, the cylinder is closed: no cut from an edge can open it, so it is
    // reported with the seam to add, and no pattern.
    Sketch closed = test::loadExample("cylinder");
    auto& strokes = closed.view(View::Front).strokes;
    strokes.erase(std::remove_if(strokes.begin(), strokes.end(), [](const Stroke& s) { return s.type != StrokeType::Silhouette; }), strokes.end());
    const PipelineResult r = runPipeline(closed, {});
    QVERIFY(r.ok);  // the model is still a result
    QVERIFY(r.unfolding.patterns.empty());
    QCOMPARE(r.diag.errors.size(), size_t(1));
    const Diagnostic& d = r.diag.errors[0];
    QCOMPARE(d.code, Code::PanelNotDisk);
    QVERIFY2(d.message.find("0 boundary loop(s)") != std::string::npos, d.message.c_str());
    QVERIFY2(d.message.find("no border opens it") != std::string::npos, d.message.c_str());
    QVERIFY2(d.message.find("add a seam from") != std::string::npos, d.message.c_str());
    QVERIFY(d.stroke.empty());  // the sketch has no stroke to name

    // A border drawn inside the outline, reaching neither edge, opens nothing: the error names it.
    strokes.push_back(test::makeStroke("f-inner", StrokeType::Border, {{-20, 50}, {20, 50}}, false));
    const PipelineResult named = runPipeline(closed, {});
    QVERIFY(named.ok);
    QCOMPARE(named.diag.errors.size(), size_t(1));
    const Diagnostic& e = named.diag.errors[0];
    QCOMPARE(e.code, Code::PanelNotDisk);
    QCOMPARE(e.stroke, std::string("f-inner"));
    QVERIFY2(e.message.find("none of the sketch's borders ('f-inner') opens it") != std::string::npos, e.message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestUnfolding)
#include "test_unfolding.moc"
