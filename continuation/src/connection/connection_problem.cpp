#include "cont/connection/connection_problem.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "cont/core/finite_difference.hpp"
#include "cont/manifold/saddle.hpp"
#include "cont/periodic/collocation_segment.hpp"

namespace cont {

namespace {

// An orthonormal basis of v^perp: the last n - 1 columns of the Householder Q of v.
Mat complement_basis(const Vec& v) {
  const int n = static_cast<int>(v.size());
  Eigen::HouseholderQR<Mat> qr(v);
  const Mat Q = qr.householderQ();
  return Q.rightCols(n - 1);
}

}  // namespace

ConnectionProblem::ConnectionProblem(const VectorField& field, const ConnectingOrbit& reference,
                                     std::vector<int> free_parameters)
    : field_(field),
      reference_(reference),
      free_(std::move(free_parameters)),
      n_(field.dim()),
      shifted_(reference.shifted()) {
  if (reference_.dim() != n_) throw std::invalid_argument("ConnectionProblem: orbit dimension");
  if (field.forcing_period(reference.parameters))
    throw std::invalid_argument("ConnectionProblem: the field must be autonomous");
  if (reference_.source.size() != n_ || reference_.target.size() != n_)
    throw std::invalid_argument("ConnectionProblem: equilibria dimension");
  if (shifted_) reference_.target = reference_.source + reference_.shift;
  // Eigenvalues to track: the unstable eigenvalue of each end at the reference.
  const Saddle s0 = analyse_saddle(field_, reference_.source, reference_.parameters);
  const Saddle s1 = analyse_saddle(field_, reference_.target, reference_.parameters);
  if (!s0.unstable || !s1.unstable)
    throw std::invalid_argument(
        "ConnectionProblem: source and target need exactly one (real) unstable eigenvalue");
  lambda_source_ = s0.unstable->eigenvalue;
  lambda_target_ = s1.unstable->eigenvalue;
  v_ref_ = s0.unstable->right;
  w_ref_ = s1.unstable->left.normalized();
  basis_ = complement_basis(v_ref_);
  accept(pack(reference_));

  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  metric_ = Vec::Zero(num_unknowns());
  for (int j = 0; j < N; ++j)
    for (int i = 0; i <= m; ++i) {
      const double w = mesh.width(j) / m * ((i == 0 || i == m) ? 0.5 : 1.0);
      metric_.segment((j * m + i) * n_, n_).array() += w;
    }
  metric_.tail(num_unknowns() - state_unknowns()).setOnes();
}

int ConnectionProblem::num_unknowns() const {
  return state_unknowns() + n_ * (shifted_ ? 1 : 2) + static_cast<int>(free_.size());
}

int ConnectionProblem::num_equations() const {
  const auto& mesh = reference_.mesh;
  return n_ * mesh.intervals() * mesh.degree() + n_ * (shifted_ ? 1 : 2) + (n_ - 1) + 1 + 1;
}

Vec ConnectionProblem::parameters(const Vec& u) const {
  Vec p = reference_.parameters;
  const int offset = parameter_offset();
  for (std::size_t k = 0; k < free_.size(); ++k) p[free_[k]] = u[offset + static_cast<int>(k)];
  return p;
}

Vec ConnectionProblem::source_of(const Vec& u) const {
  return u.segment(state_unknowns(), n_);
}

Vec ConnectionProblem::target_of(const Vec& u) const {
  return shifted_ ? Vec(source_of(u) + reference_.shift)
                  : Vec(u.segment(state_unknowns() + n_, n_));
}

Vec ConnectionProblem::pack(const ConnectingOrbit& orbit) const {
  Vec u(num_unknowns());
  u.head(state_unknowns()) = Eigen::Map<const Vec>(orbit.values.data(), state_unknowns());
  int next = state_unknowns();
  u.segment(next, n_) = orbit.source;
  next += n_;
  if (!shifted_) {
    u.segment(next, n_) = orbit.target;
    next += n_;
  }
  for (int k : free_) u[next++] = orbit.parameters[k];
  return u;
}

ConnectingOrbit ConnectionProblem::unpack(const Vec& u) const {
  ConnectingOrbit o;
  o.mesh = reference_.mesh;
  o.values = Eigen::Map<const Mat>(u.data(), n_, reference_.mesh.points());
  o.T = reference_.T;
  o.parameters = parameters(u);
  o.source = source_of(u);
  o.target = target_of(u);
  o.shift = reference_.shift;
  return o;
}

void ConnectionProblem::accept(const Vec& u) {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, mesh.points());
  reference_.values = U;
  reference_slope_.resize(n_, N * m);
  for (int j = 0; j < N; ++j)
    reference_slope_.middleCols(j * m, m) =
        U.middleCols(j * m, m + 1) * mesh.slope_at_gauss().transpose() / mesh.width(j);
  // Follow the eigen-directions to the new point (they move with x* and p).
  const Vec p = parameters(u);
  Mat A;
  field_.jacobian(0.0, source_of(u), p, A, nullptr);
  if (auto d = eigen_direction(A, lambda_source_, &v_ref_); d && d->eigenvalue > 0) {
    lambda_source_ = d->eigenvalue;
    v_ref_ = d->right;
    basis_ = complement_basis(v_ref_);
  }
  field_.jacobian(0.0, target_of(u), p, A, nullptr);
  if (auto d = eigen_direction(A, lambda_target_); d && d->eigenvalue > 0) {
    lambda_target_ = d->eigenvalue;
    Vec w = d->left.normalized();
    w_ref_ = w.dot(w_ref_) < 0 ? Vec(-w) : w;
  }
}

ConnectionProblem::Ends ConnectionProblem::boundary(const Vec& x_start, const Vec& x_end,
                                                    const Vec& source, const Vec& target,
                                                    const Vec& p) const {
  Ends e;
  Mat A;
  field_.jacobian(0.0, source, p, A, nullptr);
  const auto v = eigen_direction(A, lambda_source_, &v_ref_);
  if (v && v->eigenvalue > 0) {
    const Vec d = x_start - source;
    e.start = basis_.transpose() * (d - v->right * v->right.dot(d));
  } else {
    e.start = Vec::Constant(n_ - 1, kNaN);
  }
  field_.jacobian(0.0, target, p, A, nullptr);
  const auto w = eigen_direction(A, lambda_target_);
  if (w && w->eigenvalue > 0) {
    Vec left = w->left.normalized();
    if (left.dot(w_ref_) < 0) left = -left;
    e.end = left.dot(x_end - target);
  } else {
    e.end = kNaN;
  }
  return e;
}

double ConnectionProblem::source_unstable_eigenvalue(const Vec& u) const {
  Mat A;
  field_.jacobian(0.0, source_of(u), parameters(u), A, nullptr);
  const auto d = eigen_direction(A, lambda_source_, &v_ref_);
  return d ? d->eigenvalue : kNaN;
}

double ConnectionProblem::target_unstable_eigenvalue(const Vec& u) const {
  Mat A;
  field_.jacobian(0.0, target_of(u), parameters(u), A, nullptr);
  const auto d = eigen_direction(A, lambda_target_);
  return d ? d->eigenvalue : kNaN;
}

void ConnectionProblem::residual(const Vec& u, Vec& r) const {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, mesh.points());
  const Vec p = parameters(u);
  const double T = reference_.T;
  r.resize(num_equations());
  for (int j = 0; j < N; ++j)
    r.segment(j * m * n_, m * n_) = Eigen::Map<const Vec>(
        collocation_interval(field_, mesh, U, T, p, free_, j, false, false, false).residual.data(),
        m * n_);
  int row = N * m * n_;
  const Vec x0 = source_of(u), x1 = target_of(u);
  Vec f(n_);
  field_.rhs(0.0, x0, p, f);
  r.segment(row, n_) = f;
  row += n_;
  if (!shifted_) {
    field_.rhs(0.0, x1, p, f);
    r.segment(row, n_) = f;
    row += n_;
  }
  const Ends e = boundary(U.col(0), U.col(mesh.points() - 1), x0, x1, p);
  r.segment(row, n_ - 1) = e.start;
  row += n_ - 1;
  r[row++] = e.end;
  double phase = 0.0;
  for (int j = 0; j < N; ++j) {
    const Mat X =
        (U - reference_.values).middleCols(j * m, m + 1) * mesh.basis_at_gauss().transpose();
    for (int k = 0; k < m; ++k)
      phase +=
          mesh.width(j) * mesh.gauss().weights[k] * X.col(k).dot(reference_slope_.col(j * m + k));
  }
  r[row] = phase;
}

void ConnectionProblem::sparse_jacobian(const Vec& u, SpMat& J) const {
  const auto& mesh = reference_.mesh;
  const int m = mesh.degree(), N = mesh.intervals(), P = mesh.points();
  const Mat U = Eigen::Map<const Mat>(u.data(), n_, P);
  const Vec p = parameters(u);
  const double T = reference_.T;
  const int nfree = static_cast<int>(free_.size());
  const int source_col = state_unknowns();
  const int target_col = shifted_ ? source_col : source_col + n_;
  const int p_col = parameter_offset();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(N) * m * n_ * (n_ * (m + 1) + nfree) +
                  static_cast<std::size_t>(n_ * P + 8 * n_ * n_ + 4 * n_ * nfree));
  for (int j = 0; j < N; ++j) {
    const auto terms = collocation_interval(field_, mesh, U, T, p, free_, j, true, false, false);
    const int row0 = j * m * n_, col0 = j * m * n_;
    for (int c = 0; c < terms.du.cols(); ++c)
      for (int r = 0; r < terms.du.rows(); ++r)
        if (terms.du(r, c) != 0.0) entries.emplace_back(row0 + r, col0 + c, terms.du(r, c));
    for (int q = 0; q < nfree; ++q)
      for (int r = 0; r < m * n_; ++r) entries.emplace_back(row0 + r, p_col + q, terms.dp(r, q));
  }
  int row = N * m * n_;
  const Vec x0 = source_of(u), x1 = target_of(u);
  auto equilibrium_rows = [&](const Vec& x, int col) {
    Mat fx, fp;
    field_.jacobian(0.0, x, p, fx, nfree ? &fp : nullptr);
    for (int c = 0; c < n_; ++c)
      for (int r = 0; r < n_; ++r)
        if (fx(r, c) != 0.0) entries.emplace_back(row + r, col + c, fx(r, c));
    for (int q = 0; q < nfree; ++q)
      for (int r = 0; r < n_; ++r)
        entries.emplace_back(row + r, p_col + q, fp(r, free_[static_cast<std::size_t>(q)]));
    row += n_;
  };
  equilibrium_rows(x0, source_col);
  if (!shifted_) equilibrium_rows(x1, target_col);

  // Boundary conditions. d/dx(0) and d/dx(1) in closed form; d/dx* and d/dp by central
  // differences of the exact boundary function (the eigenvectors move with them).
  const Vec xs = U.col(0), xe = U.col(P - 1);
  const int start_row = row, end_row = row + n_ - 1;
  {
    Mat A;
    field_.jacobian(0.0, x0, p, A, nullptr);
    const auto v = eigen_direction(A, lambda_source_, &v_ref_);
    const Vec vr = v ? v->right : v_ref_;
    const Mat D = basis_.transpose() * (Mat::Identity(n_, n_) - vr * vr.transpose());
    for (int c = 0; c < n_; ++c)
      for (int r = 0; r < n_ - 1; ++r) entries.emplace_back(start_row + r, c, D(r, c));
    field_.jacobian(0.0, x1, p, A, nullptr);
    const auto w = eigen_direction(A, lambda_target_);
    Vec left = w ? Vec(w->left.normalized()) : w_ref_;
    if (left.dot(w_ref_) < 0) left = -left;
    for (int c = 0; c < n_; ++c) entries.emplace_back(end_row, (P - 1) * n_ + c, left[c]);
  }
  auto difference_column = [&](auto perturb, int col, double value) {
    const double h = central_difference_step(value);
    const Ends plus = perturb(+h), minus = perturb(-h);
    for (int r = 0; r < n_ - 1; ++r)
      entries.emplace_back(start_row + r, col, (plus.start[r] - minus.start[r]) / (2 * h));
    entries.emplace_back(end_row, col, (plus.end - minus.end) / (2 * h));
  };
  for (int c = 0; c < n_; ++c) {
    // Source coordinates (also move the target when it is the shifted source).
    difference_column(
        [&](double h) {
          Vec a = x0, b = x1;
          a[c] += h;
          if (shifted_) b[c] += h;
          return boundary(xs, xe, a, b, p);
        },
        source_col + c, x0[c]);
    if (!shifted_)
      difference_column(
          [&](double h) {
            Vec b = x1;
            b[c] += h;
            return boundary(xs, xe, x0, b, p);
          },
          target_col + c, x1[c]);
  }
  for (int q = 0; q < nfree; ++q) {
    const int k = free_[static_cast<std::size_t>(q)];
    difference_column(
        [&](double h) {
          Vec pp = p;
          pp[k] += h;
          return boundary(xs, xe, x0, x1, pp);
        },
        p_col + q, p[k]);
  }
  row = end_row + 1;
  // Phase: d/du_{j,i} = h_j sum_k w_k l_i(z_k) x_ref'(z_k).
  for (int j = 0; j < N; ++j)
    for (int i = 0; i <= m; ++i) {
      Vec g = Vec::Zero(n_);
      for (int k = 0; k < m; ++k)
        g += mesh.width(j) * mesh.gauss().weights[k] * mesh.basis_at_gauss()(k, i) *
             reference_slope_.col(j * m + k);
      for (int c = 0; c < n_; ++c) entries.emplace_back(row, (j * m + i) * n_ + c, g[c]);
    }
  J.resize(num_equations(), num_unknowns());
  J.setFromTriplets(entries.begin(), entries.end());  // sums duplicates at shared mesh points
}

void ConnectionProblem::jacobian(const Vec& u, Mat& J) const {
  SpMat S;
  sparse_jacobian(u, S);
  J = Mat(S);
}

double ConnectionProblem::residual_scale(const Vec& u) const {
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

}  // namespace cont
