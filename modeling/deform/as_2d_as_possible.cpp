#include "deform/as_2d_as_possible.h"

#include "diagnostics/expects.h"

#include <Eigen/CholmodSupport>

#include <algorithm>
#include <future>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/Sparse>

namespace sf {

using SparseMatrix = Eigen::SparseMatrix<double>;

// One coordinate's system and factorization. Its rows are the vertices free in some call since
// the first analysis (or the last failed factorization): one held in this call has the
// identity's row and column there (explicit zeros keep the pattern), so a set of held vertices
// that changes among the same vertices (silhouette matching and its pull-back hold others at
// every call) keeps the symbolic analysis. The pattern (every row's diagonal and every usable
// triangle's entries between rows) and where each entry goes in it are kept too: a call fills in
// values.
struct As2DAsPossibleSolver::Coordinate {
  std::vector<char> in_system;  // per vertex: has a row
  std::vector<int> free_index;  // per vertex: row in the reduced system, or -1
  int free_count = 0;
  SparseMatrix matrix;               // the system, on its pattern
  std::vector<int> slot;             // per triangle, 9 (a, b): index into matrix's values, or -1
  std::vector<int> diagonal;         // per row: index of its diagonal entry
  std::vector<char> pattern_usable;  // per triangle: usable when the pattern was made
  Eigen::CholmodSimplicialLLT<SparseMatrix> llt;
  bool analysed = false;
};

As2DAsPossibleSolver::As2DAsPossibleSolver() {
  for (auto& c : coordinate_) {
    c = std::make_unique<Coordinate>();
    c->llt.cholmod().print = 0;  // failures are reported to the caller, not printed by CHOLMOD
  }
}
As2DAsPossibleSolver::~As2DAsPossibleSolver() = default;

namespace {

// Per triangle, the Schur-reduced normal matrix (3 x 3) over its vertices and the map from
// target rows to reduced right-hand sides (3 x 3): rhs_k = R * row_k(T)^T.
struct TriangleSystem {
  std::array<int, 3> v{};
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d rhs = Eigen::Matrix3d::Zero();
  bool valid = false;
};

}  // namespace

// The share of a system's rows that may be held (identity rows) before it is built anew
// without them.
constexpr double kMaxHeldRowShare = 0.25;

bool usableTriangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return triangleAspect(a, b, c) > 1e-9;
}

namespace {

TriangleSystem triangleSystem(const TriMesh& mesh, TriMesh::FaceHandle f) {
  TriangleSystem ts;
  std::array<Eigen::Vector3d, 3> p;
  int i = 0;
  for (auto v : mesh.fv_range(f)) {
    ts.v[static_cast<size_t>(i)] = v.idx();
    const auto& q = mesh.point(v);
    p[static_cast<size_t>(i++)] = {q[0], q[1], q[2]};
  }
  const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
  const double area2 = cross.norm();
  if (!usableTriangle(p[0], p[1], p[2])) return ts;
  const Eigen::Vector3d p4 = p[0] + cross / area2 * std::sqrt(area2);
  Eigen::Matrix3d P;
  P << p4 - p[0], p4 - p[1], p4 - p[2];
  Eigen::Matrix<double, 4, 3> E;
  E << -1, 0, 0, 0, -1, 0, 0, 0, -1, 1, 1, 1;
  const Eigen::Matrix<double, 4, 3> G = E * P.inverse();  // row_k(P~) P^-1 = x_k^T G
  const Eigen::Matrix4d M = G * G.transpose();
  // Eliminate the fourth vertex (index 3): it appears in this triangle only.
  const double c = M(3, 3);
  const Eigen::Vector3d b = M.block<3, 1>(0, 3);
  ts.normal = M.topLeftCorner<3, 3>() - b * b.transpose() / c;
  ts.rhs = G.topRows<3>() - b * G.row(3) / c;
  ts.valid = true;
  return ts;
}

}  // namespace

std::optional<std::vector<Eigen::Vector3d>> As2DAsPossibleSolver::solve(const TriMesh& rest,
                                                                        const std::vector<Eigen::Matrix3d>& targets,
                                                                        const FixedCoordinates& fixed, Diagnostics& diag) {
  SF_EXPECTS(targets.size() == rest.n_faces());
  SF_EXPECTS(fixed.fixed.size() == rest.n_vertices() && fixed.value.size() == rest.n_vertices());
  const int n = static_cast<int>(rest.n_vertices());
  std::vector<TriangleSystem> tris;
  tris.reserve(rest.n_faces());
  for (auto f : rest.faces()) tris.push_back(triangleSystem(rest, f));

  std::vector<Eigen::Vector3d> out(static_cast<size_t>(n));
  for (auto v : rest.vertices()) {
    const auto& q = rest.point(v);
    out[static_cast<size_t>(v.idx())] = {q[0], q[1], q[2]};
  }
  // Each coordinate's system: nullptr when solved, else why not.
  auto solveCoordinate = [&](int k) -> const char* {
    Coordinate& c = *coordinate_[static_cast<size_t>(k)];
    std::vector<char> mask(static_cast<size_t>(n));
    for (int v = 0; v < n; ++v) mask[static_cast<size_t>(v)] = fixed.fixed[static_cast<size_t>(v)][static_cast<size_t>(k)];
    bool same_pattern = c.analysed && c.in_system.size() == static_cast<size_t>(n);
    int held_rows = 0;
    for (int v = 0; v < n && same_pattern; ++v) {
      same_pattern = mask[static_cast<size_t>(v)] || c.in_system[static_cast<size_t>(v)];
      held_rows += mask[static_cast<size_t>(v)] && c.in_system[static_cast<size_t>(v)] ? 1 : 0;
    }
    // Identity rows cost as much to factor as free ones: where many are held (a traced bag's
    // pull-back holds thousands), the system is built anew without them.
    const bool crowded = same_pattern && held_rows > kMaxHeldRowShare * c.free_count;
    if (!same_pattern || crowded) {
      same_pattern = false;
      // A vertex free now that the system has no row for: rows for every vertex free now or in
      // an earlier call (a pattern that keeps growing would be analysed at every call).
      if (!c.analysed || crowded || c.in_system.size() != static_cast<size_t>(n)) c.in_system.assign(static_cast<size_t>(n), 0);
      c.free_index.assign(static_cast<size_t>(n), -1);
      c.free_count = 0;
      for (int v = 0; v < n; ++v) {
        c.in_system[static_cast<size_t>(v)] = c.in_system[static_cast<size_t>(v)] || !mask[static_cast<size_t>(v)];
        if (c.in_system[static_cast<size_t>(v)]) c.free_index[static_cast<size_t>(v)] = c.free_count++;
      }
    }
    for (int v = 0; v < n; ++v)
      if (mask[static_cast<size_t>(v)]) out[static_cast<size_t>(v)][k] = fixed.value[static_cast<size_t>(v)][k];
    if (c.free_count == 0) return nullptr;

    // A triangle usable now that the pattern has no entries for: the pattern is made anew (an
    // analysed system always has one).
    for (size_t t = 0; t < tris.size() && same_pattern; ++t) same_pattern = !tris[t].valid || c.pattern_usable[t];
    if (!same_pattern) {
      std::vector<Eigen::Triplet<double>> entries;
      entries.reserve(tris.size() * 9 + static_cast<size_t>(c.free_count));
      for (int i = 0; i < c.free_count; ++i) entries.emplace_back(i, i, 0.0);
      c.pattern_usable.assign(tris.size(), 0);
      for (size_t t = 0; t < tris.size(); ++t) {
        if (!tris[t].valid) continue;
        c.pattern_usable[t] = 1;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) {
            const int ia = c.free_index[static_cast<size_t>(tris[t].v[static_cast<size_t>(a)])], ib = c.free_index[static_cast<size_t>(tris[t].v[static_cast<size_t>(b)])];
            if (ia >= 0 && ib >= 0) entries.emplace_back(ia, ib, 0.0);
          }
      }
      c.matrix = SparseMatrix(c.free_count, c.free_count);
      c.matrix.setFromTriplets(entries.begin(), entries.end());
      const SparseMatrix& P = c.matrix;
      auto slotOf = [&](int row, int col) {
        const int* begin = P.innerIndexPtr() + P.outerIndexPtr()[col];
        const int* end = P.innerIndexPtr() + P.outerIndexPtr()[col + 1];
        return static_cast<int>(std::lower_bound(begin, end, row) - P.innerIndexPtr());
      };
      c.slot.assign(9 * tris.size(), -1);
      for (size_t t = 0; t < tris.size(); ++t)
        for (int a = 0; a < 3 && tris[t].valid; ++a)
          for (int b = 0; b < 3; ++b) {
            const int ia = c.free_index[static_cast<size_t>(tris[t].v[static_cast<size_t>(a)])], ib = c.free_index[static_cast<size_t>(tris[t].v[static_cast<size_t>(b)])];
            if (ia >= 0 && ib >= 0) c.slot[9 * t + static_cast<size_t>(3 * a + b)] = slotOf(ia, ib);
          }
      c.diagonal.resize(static_cast<size_t>(c.free_count));
      for (int i = 0; i < c.free_count; ++i) c.diagonal[static_cast<size_t>(i)] = slotOf(i, i);
    }

    SparseMatrix& N = c.matrix;
    std::fill(N.valuePtr(), N.valuePtr() + N.nonZeros(), 0.0);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(c.free_count);
    std::vector<char> touched(static_cast<size_t>(c.free_count), 0);
    for (size_t t = 0; t < tris.size(); ++t) {
      const TriangleSystem& ts = tris[t];
      if (!ts.valid) continue;
      const Eigen::Vector3d target_row = targets[t].row(k).transpose();
      const Eigen::Vector3d local = ts.rhs * target_row;
      for (int a = 0; a < 3; ++a) {
        const int va = ts.v[static_cast<size_t>(a)];
        const int ia = c.free_index[static_cast<size_t>(va)];
        if (ia < 0 || mask[static_cast<size_t>(va)]) continue;  // a held row is the identity's
        rhs[ia] += local[a];
        touched[static_cast<size_t>(ia)] = 1;
        for (int b = 0; b < 3; ++b) {
          const int vb = ts.v[static_cast<size_t>(b)];
          if (!mask[static_cast<size_t>(vb)]) N.valuePtr()[c.slot[9 * t + static_cast<size_t>(3 * a + b)]] += ts.normal(a, b);
          else rhs[ia] -= ts.normal(a, b) * out[static_cast<size_t>(vb)][k];  // fixed: move to the right side
        }
      }
    }
    // A row held in this call is the identity's with its value; a free coordinate of a vertex in
    // no usable triangle stays where it is (a unit row too), so the system stays definite.
    for (int v = 0; v < n; ++v) {
      const int i = c.free_index[static_cast<size_t>(v)];
      if (i >= 0 && (mask[static_cast<size_t>(v)] || !touched[static_cast<size_t>(i)]))
        N.valuePtr()[c.diagonal[static_cast<size_t>(i)]] = 1.0, rhs[i] = out[static_cast<size_t>(v)][k];
    }
    if (!same_pattern) {
      c.llt.analyzePattern(N);
      c.analysed = true;
      ++analyses_;
    }
    c.llt.factorize(N);
    if (c.llt.info() != Eigen::Success) {
      c.analysed = false;
      return "cannot be factored (not positive definite: a part of the mesh leaves the coordinate free)";
    }
    const Eigen::VectorXd x = c.llt.solve(rhs);
    if (c.llt.info() != Eigen::Success || !x.allFinite()) return "has no finite solution";
    for (int v = 0; v < n; ++v) {
      const int i = c.free_index[static_cast<size_t>(v)];
      if (i >= 0 && !mask[static_cast<size_t>(v)]) out[static_cast<size_t>(v)][k] = x[i];  // a held one keeps its value bit for bit
    }
    return nullptr;
  };
  // The three coordinates' systems are independent (each its own factorization and its own
  // component of `out`): solved side by side.
  auto y = std::async(std::launch::async, solveCoordinate, 1);
  auto z = std::async(std::launch::async, solveCoordinate, 2);
  const std::array<const char*, 3> why = {solveCoordinate(0), y.get(), z.get()};
  bool solved = true;
  for (int k = 0; k < 3; ++k)
    if (why[static_cast<size_t>(k)]) {
      diag.error(Code::Internal, std::string("The As-2D-as-possible system of the ") + "xyz"[k] + " coordinates " + why[static_cast<size_t>(k)] + ".");
      solved = false;
    }
  if (!solved) return std::nullopt;
  return out;
}

}  // namespace sf
