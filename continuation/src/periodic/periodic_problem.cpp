#include "cont/periodic/periodic_problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "cont/core/finite_difference.hpp"

namespace cont {

PeriodicOrbitProblem::PeriodicOrbitProblem(const VectorField& field, const PeriodicOrbit& reference,
                                           std::vector<int> free_parameters, int subharmonic)
    : field_(field),
      reference_(reference),
      free_(std::move(free_parameters)),
      subharmonic_(subharmonic),
      n_(field.dim()),
      autonomous_(!field.forcing_period(reference.parameters).has_value()) {
  if (reference_.dim() != n_) throw std::invalid_argument("PeriodicOrbitProblem: orbit dimension");
  if (reference_.shift.size() == 0) reference_.shift = Vec::Zero(n_);
  accept(pack(reference_));
  // Quadrature weights of the representation points (trapezoid-like lumping of each interval's
  // width over its NCOL + 1 points), then the period and the parameters.
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  metric_ = Vec::Zero(num_unknowns());
  for (int j = 0; j < N; ++j)
    for (int i = 0; i <= m; ++i) {
      const double w = mesh.width(j) / m * ((i == 0 || i == m) ? 0.5 : 1.0);
      metric_.segment((j * m + i) * n_, n_).array() += w;
    }
  int next = state_unknowns();
  if (autonomous_) metric_[next++] = kPeriodArclengthWeight;
  for (std::size_t k = 0; k < free_.size(); ++k) metric_[next++] = 1.0;
}

int PeriodicOrbitProblem::num_unknowns() const {
  return state_unknowns() + (autonomous_ ? 1 : 0) + static_cast<int>(free_.size());
}

int PeriodicOrbitProblem::num_equations() const {
  const auto& mesh = reference_.mesh;
  return n_ * mesh.intervals() * mesh.degree() + n_ + (autonomous_ ? 1 : 0);
}

double PeriodicOrbitProblem::forcing_period(const Vec& p) const {
  return subharmonic_ * field_.forcing_period(p).value();
}

double PeriodicOrbitProblem::period(const Vec& u) const {
  return autonomous_ ? u[state_unknowns()] : forcing_period(parameters(u));
}

Vec PeriodicOrbitProblem::parameters(const Vec& u) const {
  Vec p = reference_.parameters;
  const int offset = state_unknowns() + (autonomous_ ? 1 : 0);
  for (std::size_t k = 0; k < free_.size(); ++k) p[free_[k]] = u[offset + static_cast<int>(k)];
  return p;
}

Vec PeriodicOrbitProblem::pack(const PeriodicOrbit& orbit) const {
  Vec u(num_unknowns());
  u.head(state_unknowns()) = Eigen::Map<const Vec>(orbit.values.data(), state_unknowns());
  int next = state_unknowns();
  if (autonomous_) u[next++] = orbit.period;
  for (int k : free_) u[next++] = orbit.parameters[k];
  return u;
}

PeriodicOrbit PeriodicOrbitProblem::unpack(const Vec& u) const {
  PeriodicOrbit o;
  o.mesh = reference_.mesh;
  o.values = Eigen::Map<const Mat>(u.data(), n_, reference_.mesh.points());
  o.parameters = parameters(u);
  o.period = period(u);
  o.shift = reference_.shift;
  return o;
}

void PeriodicOrbitProblem::accept(const Vec& u) {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, mesh.points());
  reference_.values = U;
  reference_slope_.resize(n_, N * m);
  for (int j = 0; j < N; ++j)
    reference_slope_.middleCols(j * m, m) =
        U.middleCols(j * m, m + 1) * mesh.slope_at_gauss().transpose() / mesh.width(j);
}

PeriodicOrbitProblem::IntervalTerms PeriodicOrbitProblem::interval(const Mat& U, double T,
                                                                   const Vec& p, int j,
                                                                   bool derivatives) const {
  const int nfree = static_cast<int>(free_.size());
  // For forced systems the period follows the parameters: d r / d p_q gains dT/dp_q d r / d T,
  // dT/dp by central differences of VectorField::forcing_period (an explicit formula in every
  // model).
  const bool chain_rule = !autonomous_ && nfree > 0;
  IntervalTerms terms =
      collocation_interval(field_, reference_.mesh, U, T, p, free_, j, derivatives,
                           derivatives && (autonomous_ || chain_rule), !autonomous_);
  if (!derivatives) return terms;
  if (!autonomous_) {
    for (int q = 0; q < nfree; ++q) {
      Vec pp = p, pm = p;
      const double hp = central_difference_step(p[free_[static_cast<std::size_t>(q)]]);
      pp[free_[static_cast<std::size_t>(q)]] += hp;
      pm[free_[static_cast<std::size_t>(q)]] -= hp;
      const double dT_dp = (forcing_period(pp) - forcing_period(pm)) / (2 * hp);
      terms.dp.col(q) += dT_dp * terms.dT.col(0);
    }
    terms.dT = Mat::Zero(terms.du.rows(), 1);  // no period unknown
  }
  return terms;
}

void PeriodicOrbitProblem::residual(const Vec& u, Vec& r) const {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, mesh.points());
  const double T = period(u);
  const Vec p = parameters(u);
  r.resize(num_equations());
  for (int j = 0; j < N; ++j)
    r.segment(j * m * n_, m * n_) =
        Eigen::Map<const Vec>(interval(U, T, p, j, false).residual.data(), m * n_);
  const int row = N * m * n_;
  r.segment(row, n_) = U.col(mesh.points() - 1) - U.col(0) - reference_.shift;
  if (autonomous_) {
    double phase = 0.0;
    for (int j = 0; j < N; ++j) {
      const Mat X =
          (U - reference_.values).middleCols(j * m, m + 1) * mesh.basis_at_gauss().transpose();
      for (int k = 0; k < m; ++k)
        phase +=
            mesh.width(j) * mesh.gauss().weights[k] * X.col(k).dot(reference_slope_.col(j * m + k));
    }
    r[row + n_] = phase;
  }
}

void PeriodicOrbitProblem::sparse_jacobian(const Vec& u, SpMat& J) const {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, mesh.points());
  const double T = period(u);
  const Vec p = parameters(u);
  const int nfree = static_cast<int>(free_.size());
  const int t_col = state_unknowns();
  const int p_col = t_col + (autonomous_ ? 1 : 0);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(N) * m * n_ * (n_ * (m + 1) + 1 + nfree) +
                  static_cast<std::size_t>(4 * n_ * mesh.points()));
  for (int j = 0; j < N; ++j) {
    const IntervalTerms terms = interval(U, T, p, j, true);
    const int row0 = j * m * n_, col0 = j * m * n_;
    for (int c = 0; c < terms.du.cols(); ++c)
      for (int r = 0; r < terms.du.rows(); ++r)
        if (terms.du(r, c) != 0.0) entries.emplace_back(row0 + r, col0 + c, terms.du(r, c));
    if (autonomous_)
      for (int r = 0; r < m * n_; ++r) entries.emplace_back(row0 + r, t_col, terms.dT(r, 0));
    for (int q = 0; q < nfree; ++q)
      for (int r = 0; r < m * n_; ++r) entries.emplace_back(row0 + r, p_col + q, terms.dp(r, q));
  }
  const int row = N * m * n_;
  for (int c = 0; c < n_; ++c) {
    entries.emplace_back(row + c, (mesh.points() - 1) * n_ + c, 1.0);
    entries.emplace_back(row + c, c, -1.0);
  }
  if (autonomous_) {
    // d phase / d u_{j,i} = h_j sum_k w_k l_i(z_k) u_ref'(z_k).
    for (int j = 0; j < N; ++j)
      for (int i = 0; i <= m; ++i) {
        Vec g = Vec::Zero(n_);
        for (int k = 0; k < m; ++k)
          g += mesh.width(j) * mesh.gauss().weights[k] * mesh.basis_at_gauss()(k, i) *
               reference_slope_.col(j * m + k);
        for (int c = 0; c < n_; ++c) entries.emplace_back(row + n_, (j * m + i) * n_ + c, g[c]);
      }
  }
  J.resize(num_equations(), num_unknowns());
  J.setFromTriplets(entries.begin(), entries.end());  // sums the duplicates at shared mesh points
}

double PeriodicOrbitProblem::residual_scale(const Vec& u) const {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, mesh.points());
  double scale = 0.0;
  for (int j = 0; j < N; ++j)
    scale = std::max(
        scale, (U.middleCols(j * m, m + 1) * mesh.slope_at_gauss().transpose() / mesh.width(j))
                   .lpNorm<Eigen::Infinity>());
  return scale;
}

void PeriodicOrbitProblem::jacobian(const Vec& u, Mat& J) const {
  SpMat S;
  sparse_jacobian(u, S);
  J = Mat(S);
}

void PeriodicOrbitProblem::condensed_blocks(const Vec& u, std::vector<Mat>& A,
                                            std::vector<Mat>& B) const {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, mesh.points());
  const double T = period(u);
  const Vec p = parameters(u);
  A.resize(static_cast<std::size_t>(N));
  B.resize(static_cast<std::size_t>(N));
  for (int j = 0; j < N; ++j) {
    const Mat C = interval(U, T, p, j, true).du;  // (n m) x (n (m + 1))
    Mat first = C.leftCols(n_), last = C.rightCols(n_);
    if (m > 1) {
      // Orthogonal elimination of the interior points: Q^T [C_int] = [R; 0].
      const Mat interior = C.middleCols(n_, n_ * (m - 1));
      Eigen::HouseholderQR<Mat> qr(interior);
      const Mat Qt = qr.householderQ().transpose();
      first = (Qt * first).bottomRows(n_);
      last = (Qt * last).bottomRows(n_);
    }
    A[static_cast<std::size_t>(j)] = first;
    B[static_cast<std::size_t>(j)] = last;
  }
}

}  // namespace cont
