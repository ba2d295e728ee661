#include "develop/cone_fitting.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <future>

namespace sf {

std::vector<Eigen::Matrix3d> coneFittingTargets(const TriMesh& mesh) {
  std::vector<Eigen::Vector3d> normal(mesh.n_faces());
  for (auto f : mesh.faces()) {
    auto it = mesh.cfv_iter(f);
    const auto p0 = mesh.point(*it++), p1 = mesh.point(*it++), p2 = mesh.point(*it);
    const auto n = (p1 - p0) % (p2 - p0);
    const double len = n.norm();
    normal[f.idx()] = len > 0 ? Eigen::Vector3d(n[0] / len, n[1] / len, n[2] / len) : Eigen::Vector3d::Zero();
  }
  std::vector<Eigen::Matrix3d> targets(mesh.n_faces(), Eigen::Matrix3d::Identity());
  // Faces [begin, end): each fit reads the normals and writes its own target only, so the two
  // halves of the faces are fitted side by side.
  auto fit = [&](int begin, int end) {
    std::vector<int> ring;
    for (int fi = begin; fi < end; ++fi) {
      const TriMesh::FaceHandle f(fi);
      const Eigen::Vector3d nt = normal[static_cast<size_t>(fi)];
      if (nt.squaredNorm() == 0) continue;
      ring.clear();
      for (auto v : mesh.fv_range(f))
        for (auto g : mesh.vf_range(v))
          if (std::find(ring.begin(), ring.end(), g.idx()) == ring.end()) ring.push_back(g.idx());
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (int g : ring) mean += normal[static_cast<size_t>(g)];
      if (mean.norm() < 1e-12) continue;
      mean.normalize();
      Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
      for (int g : ring) {
        const Eigen::Vector3d d = normal[static_cast<size_t>(g)] - mean;
        scatter += d * d.transpose();
      }
      if (scatter.trace() < 1e-20) continue;  // a flat neighbourhood is developable already
      // The closed form for 3 x 3: where the scatter's two smallest eigenvalues nearly agree the
      // axis is ill-defined either way, and the rotation toward it small.
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(scatter);
      Eigen::Vector3d A = eig.eigenvectors().col(0);  // smallest eigenvalue first
      if (mean.dot(A) < 0) A = -A;
      const double theta = std::acos(std::clamp(mean.dot(A), -1.0, 1.0));
      const Eigen::Vector3d axis = nt.cross(A);
      if (axis.norm() < 1e-12) continue;
      const double phi = std::acos(std::clamp(nt.dot(A), -1.0, 1.0));
      targets[static_cast<size_t>(fi)] = Eigen::AngleAxisd(phi - theta, axis.normalized()).toRotationMatrix();
    }
  };
  const int faces = static_cast<int>(mesh.n_faces());
  auto other = std::async(std::launch::async, fit, faces / 2, faces);
  fit(0, faces / 2);
  other.get();
  return targets;
}

}  // namespace sf
