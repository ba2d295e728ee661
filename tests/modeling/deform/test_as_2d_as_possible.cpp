// The As-2D-as-possible solver: identity and rotation targets, fixed coordinates.
#include "deform/as_2d_as_possible.h"

#include <Eigen/Geometry>
#include <QtTest/QtTest>

using namespace sf;

namespace {

// A grid of (nu x nv) quads split in two, mapped through `shape` (world mm).
TriMesh grid(int nu, int nv, const std::function<Eigen::Vector3d(double, double)>& shape) {
  TriMesh m;
  std::vector<TriMesh::VertexHandle> vh;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const Eigen::Vector3d p = shape(static_cast<double>(i) / nu, static_cast<double>(j) / nv);
      vh.push_back(m.add_vertex({p.x(), p.y(), p.z()}));
    }
  auto at = [&](int i, int j) { return vh[static_cast<size_t>(j * (nu + 1) + i)]; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

Eigen::Vector3d pos(const TriMesh& m, int v) {
  const auto& p = m.point(TriMesh::VertexHandle(v));
  return {p[0], p[1], p[2]};
}

}  // namespace

class TestAs2DAsPossible : public QObject {
  Q_OBJECT
 private slots:
  // A solve the test expects to succeed reports nothing.
  void cleanup() {
    QVERIFY2(diag_.errors.empty(), diag_.errors.empty() ? "" : diag_.errors.front().message.c_str());
    diag_ = {};
  }

  void identityTargetsKeepTheMesh() {
    // A curved sheet (a quarter cylinder of radius 40 mm, 100 mm long).
    const TriMesh m = grid(12, 10, [](double u, double v) {
      const double a = u * M_PI / 2;
      return Eigen::Vector3d(40 * std::cos(a), 40 * std::sin(a), 100 * v);
    });
    FixedCoordinates fixed(m.n_vertices());
    for (int k = 0; k < 3; ++k) fixed.fix(0, k, pos(m, 0)[k]);  // removes the translation
    As2DAsPossibleSolver solver;
    const auto out = solver.solve(m, std::vector<Eigen::Matrix3d>(m.n_faces(), Eigen::Matrix3d::Identity()), fixed, diag_);
    QVERIFY(out.has_value());
    double worst = 0;
    for (auto v : m.vertices()) worst = std::max(worst, ((*out)[v.idx()] - pos(m, v.idx())).norm());
    QVERIFY2(worst <= 1e-9, qPrintable(QString::number(worst)));
  }

  void rotationTargetRotatesAPlaneRigidly() {
    const TriMesh m = grid(8, 6, [](double u, double v) { return Eigen::Vector3d(80 * u, 60 * v, 0); });
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    FixedCoordinates fixed(m.n_vertices());
    const Eigen::Vector3d pivot = pos(m, 20);
    for (int k = 0; k < 3; ++k) fixed.fix(20, k, pivot[k]);
    As2DAsPossibleSolver solver;
    const auto out = solver.solve(m, std::vector<Eigen::Matrix3d>(m.n_faces(), R), fixed, diag_);
    QVERIFY(out.has_value());
    double worst = 0;
    for (auto v : m.vertices()) worst = std::max(worst, ((*out)[v.idx()] - (pivot + R * (pos(m, v.idx()) - pivot))).norm());
    QVERIFY2(worst <= 1e-9, qPrintable(QString::number(worst)));
  }

  void fixedCoordinatesAreBitExactAndAnalysisIsReused() {
    const TriMesh m = grid(10, 10, [](double u, double v) { return Eigen::Vector3d(100 * u, 100 * v, 10 * std::sin(3 * u)); });
    FixedCoordinates fixed(m.n_vertices());
    // A one-view feature: x and z fixed along a row; a corner fully fixed; odd values on purpose.
    for (int i = 0; i <= 10; ++i) {
      fixed.fix(i, 0, pos(m, i).x() + 0.1234567890123);
      fixed.fix(i, 2, pos(m, i).z() - 3.3333333333333);
    }
    for (int k = 0; k < 3; ++k) fixed.fix(120, k, pos(m, 120)[k] + 1.0 / 3.0);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
    std::vector<Eigen::Matrix3d> targets(m.n_faces(), Eigen::Matrix3d::Identity());
    for (size_t t = 0; t < targets.size(); t += 3) targets[t] = R;
    As2DAsPossibleSolver solver;
    for (int round = 0; round < 2; ++round) {
      const auto out = solver.solve(m, targets, fixed, diag_);
      QVERIFY(out.has_value());
      for (auto v : m.vertices())
        for (int k = 0; k < 3; ++k)
          if (fixed.fixed[v.idx()][k]) QCOMPARE((*out)[v.idx()][k], fixed.value[v.idx()][k]);  // bit for bit
    }
    QCOMPARE(solver.symbolicAnalyses(), 3);  // once per coordinate; the second solve reused them
  }

  void holdingOthersAmongTheSameVerticesKeepsTheAnalysis() {
    // Silhouette matching holds other s-edge vertices at every call, and its pull-back holds
    // yet others. Once a vertex has been free its row stays (the identity's while it is held):
    // after the first two calls no call is analysed again, and each solution is the one a
    // fresh solver gives (to rounding), its held values bit for bit.
    const TriMesh m = grid(10, 10, [](double u, double v) { return Eigen::Vector3d(100 * u, 100 * v, 10 * std::sin(3 * u)); });
    std::vector<Eigen::Matrix3d> targets(m.n_faces(), Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()).toRotationMatrix());
    auto heldRow = [&](int row) {
      FixedCoordinates fixed(m.n_vertices());
      for (int k = 0; k < 3; ++k) fixed.fix(0, k, pos(m, 0)[k]);
      for (int i = 0; i <= 10; ++i) fixed.fix(11 * row + i, 2, pos(m, 11 * row + i).z() + 0.5);
      return fixed;
    };
    As2DAsPossibleSolver solver;
    for (int call = 0; call < 6; ++call) {
      const FixedCoordinates fixed = heldRow(call % 2 ? 3 : 7);
      const auto out = solver.solve(m, targets, fixed, diag_);
      As2DAsPossibleSolver fresh;
      const auto expected = fresh.solve(m, targets, fixed, diag_);
      QVERIFY(out && expected);
      double worst = 0;
      for (auto v : m.vertices()) {
        worst = std::max(worst, ((*out)[v.idx()] - (*expected)[v.idx()]).norm());
        for (int k = 0; k < 3; ++k)
          if (fixed.fixed[v.idx()][k]) QCOMPARE((*out)[v.idx()][k], fixed.value[v.idx()][k]);
      }
      QVERIFY2(worst <= 1e-9, qPrintable(QString("call %1: %2 mm").arg(call).arg(worst)));
    }
    // x and y: analysed once; z: at the first call, and at the second when row 7 came free.
    QCOMPARE(solver.symbolicAnalyses(), 4);
    // Holding half the rows (a traced bag's pull-back) builds the system anew without them,
    // once: identity rows cost as much to factor as free ones.
    FixedCoordinates half = heldRow(3);
    for (int v = 0; v < 60; ++v) half.fix(v, 2, pos(m, v).z());
    for (int call = 0; call < 2; ++call) {
      const auto out = solver.solve(m, targets, half, diag_);
      QVERIFY(out.has_value());
      for (int v = 0; v < 60; ++v) QCOMPARE((*out)[static_cast<size_t>(v)].z(), pos(m, v).z());
    }
    QCOMPARE(solver.symbolicAnalyses(), 5);
  }

  void anUndeterminedSystemIsReported() {
    const TriMesh m = grid(3, 3, [](double u, double v) { return Eigen::Vector3d(u, v, 0); });
    As2DAsPossibleSolver solver;
    Diagnostics diag;
    const auto out = solver.solve(m, std::vector<Eigen::Matrix3d>(m.n_faces(), Eigen::Matrix3d::Identity()), FixedCoordinates(m.n_vertices()), diag);
    QVERIFY(!out.has_value());
    // Nothing holds any coordinate: each of the three systems is singular, and says so.
    QCOMPARE(diag.errors.size(), size_t(3));
    for (int k = 0; k < 3; ++k) {
      QCOMPARE(diag.errors[static_cast<size_t>(k)].code, Code::Internal);
      const std::string& message = diag.errors[static_cast<size_t>(k)].message;
      QVERIFY2(message.find(std::string(" ") + "xyz"[k] + " coordinates cannot be factored") != std::string::npos, message.c_str());
    }
  }

 private:
  Diagnostics diag_;  // the solves expected to succeed
};

QTEST_APPLESS_MAIN(TestAs2DAsPossible)
#include "test_as_2d_as_possible.moc"
