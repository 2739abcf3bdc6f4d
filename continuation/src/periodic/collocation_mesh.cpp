#include "cont/periodic/collocation_mesh.hpp"

#include <cmath>
#include <stdexcept>

namespace cont {

namespace {}

GaussLegendre::GaussLegendre(int m) : nodes(m), weights(m) {
  // Roots of the Legendre polynomial P_m on [-1, 1] by Newton from x_k = cos(pi (k - 1/4)/(m +
  // 1/2)), then mapped to [0, 1]; w_k = 2 / ((1 - x^2) P_m'(x)^2), halved for [0, 1].
  for (int k = 0; k < m; ++k) {
    double x = std::cos(kPi * (k + 0.75) / (m + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = x;
      for (int l = 2; l <= m; ++l) {
        const double p2 = ((2.0 * l - 1.0) * x * p1 - (l - 1.0) * p0) / l;
        p0 = p1;
        p1 = p2;
      }
      const double pm = m == 0 ? 1.0 : p1, pm1 = m == 0 ? 0.0 : p0;
      dp = m * (x * pm - pm1) / (x * x - 1.0);
      const double dx = pm / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    nodes[m - 1 - k] = 0.5 * (x + 1.0);
    weights[m - 1 - k] = 1.0 / ((1.0 - x * x) * dp * dp);
  }
}

CollocationMesh::CollocationMesh(int intervals, int degree)
    : mesh_(Vec::LinSpaced(intervals + 1, 0.0, 1.0)), degree_(degree), gauss_(degree) {
  if (intervals < 1 || degree < 1) throw std::invalid_argument("CollocationMesh: NTST, NCOL >= 1");
  build();
}

CollocationMesh::CollocationMesh(Vec mesh, int degree)
    : mesh_(std::move(mesh)), degree_(degree), gauss_(degree) {
  if (mesh_.size() < 2 || mesh_[0] != 0.0 || mesh_[mesh_.size() - 1] != 1.0)
    throw std::invalid_argument("CollocationMesh: the mesh must run from 0 to 1");
  for (Eigen::Index j = 1; j < mesh_.size(); ++j)
    if (!(mesh_[j] > mesh_[j - 1]))
      throw std::invalid_argument("CollocationMesh: mesh not increasing");
  build();
}

double CollocationMesh::time(int k) const {
  const int j = std::min(k / degree_, intervals() - 1);
  const int i = k - j * degree_;
  return mesh_[j] + width(j) * static_cast<double>(i) / degree_;
}

void CollocationMesh::lagrange(double s, Vec& value, Vec* slope) const {
  const int m = degree_;
  value.resize(m + 1);
  if (slope) slope->resize(m + 1);
  for (int i = 0; i <= m; ++i) {
    const double si = static_cast<double>(i) / m;
    double l = 1.0, dl = 0.0;
    for (int r = 0; r <= m; ++r) {
      if (r == i) continue;
      const double sr = static_cast<double>(r) / m;
      // product rule: d/ds prod (s - s_r)/(s_i - s_r)
      dl = dl * (s - sr) / (si - sr) + l / (si - sr);
      l *= (s - sr) / (si - sr);
    }
    value[i] = l;
    if (slope) (*slope)[i] = dl;
  }
}

int CollocationMesh::locate(double tau, double& local) const {
  int j = 0;
  const int n = intervals();
  // Binary search: mesh_[j] <= tau < mesh_[j+1].
  int lo = 0, hi = n;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    if (mesh_[mid] <= tau)
      lo = mid;
    else
      hi = mid;
  }
  j = lo;
  local = (tau - mesh_[j]) / width(j);
  return j;
}

void CollocationMesh::build() {
  const int m = degree_;
  basis_.resize(m, m + 1);
  slope_.resize(m, m + 1);
  Vec v, d;
  for (int k = 0; k < m; ++k) {
    lagrange(gauss_.nodes[k], v, &d);
    basis_.row(k) = v.transpose();
    slope_.row(k) = d.transpose();
  }
}

}  // namespace cont
