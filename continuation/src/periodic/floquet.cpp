#include "cont/periodic/floquet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace cont {

CVec condensed_pencil_eigenvalues(const std::vector<Mat>& A, const std::vector<Mat>& B) {
  const Eigen::Index n = A.front().rows();
  Mat L = A.front(), R = B.front();  // L du_0 + R du_j = 0
  for (std::size_t j = 1; j < A.size(); ++j) {
    // [L R 0; 0 A_j B_j] (du_0, du_j, du_{j+1}) = 0: eliminate du_j with Q^T [R; A_j] = [*; 0].
    Mat stacked(2 * n, n);
    stacked << R, A[j];
    Eigen::HouseholderQR<Mat> qr(stacked);
    const Mat Qt = qr.householderQ().transpose();
    const Mat bottom = Qt.bottomRows(n);
    const Mat new_L = bottom.leftCols(n) * L;
    const Mat new_R = bottom.rightCols(n) * B[j];
    L = new_L;
    R = new_R;
  }
  // (L + mu R) v = 0  <=>  L v = mu (-R) v.
  Eigen::GeneralizedEigenSolver<Mat> qz(L, -R, false);
  const CVec alphas = qz.alphas();
  const Vec betas = qz.betas();
  CVec mu(n);
  for (Eigen::Index i = 0; i < n; ++i)
    mu[i] = betas[i] != 0.0 ? alphas[i] / betas[i]
                            : Complex(std::numeric_limits<double>::infinity(), 0.0);
  return mu;
}

FloquetMultipliers classify_multipliers(CVec values, bool autonomous, Vec log_modulus) {
  const Eigen::Index n = values.size();
  if (log_modulus.size() != n) {
    log_modulus.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) log_modulus[i] = std::log(std::abs(values[i]));
  }
  std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  std::sort(order.begin(), order.end(),
            [&](Eigen::Index a, Eigen::Index b) { return log_modulus[a] > log_modulus[b]; });
  FloquetMultipliers f;
  f.values.resize(n);
  f.log_modulus.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    f.values[i] = values[order[static_cast<std::size_t>(i)]];
    f.log_modulus[i] = log_modulus[order[static_cast<std::size_t>(i)]];
  }
  f.autonomous = autonomous;
  Eigen::Index trivial = -1;
  if (autonomous) {
    double best = std::numeric_limits<double>::infinity();
    for (Eigen::Index i = 0; i < n; ++i)
      if (std::abs(f.values[i] - 1.0) < best) {
        best = std::abs(f.values[i] - 1.0);
        trivial = i;
      }
    f.trivial_error = best;
  }
  f.unstable = 0;
  for (Eigen::Index i = 0; i < n; ++i)
    if (i != trivial && f.log_modulus[i] > 0.0) ++f.unstable;
  return f;
}

void periodic_schur_multipliers(const std::vector<Mat>& factors, CVec& values, Vec& log_modulus) {
  const Eigen::Index n = factors.front().rows();
  const std::size_t N = factors.size();
  std::vector<Mat> R(N);
  Mat Q = Mat::Identity(n, n), C;
  // Coupling threshold between Schur vectors, and the level at which the remaining coupling
  // between blocks is negligible (converged).
  constexpr double kCoupled = 1e-6, kConverged = 1e-14;
  constexpr int kMaxSweeps = 200;
  std::vector<int> block_of(static_cast<std::size_t>(n));
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    const Mat Q0 = Q;
    for (std::size_t j = 0; j < N; ++j) {
      Eigen::HouseholderQR<Mat> qr(factors[j] * Q);
      Mat r = qr.matrixQR().triangularView<Eigen::Upper>();
      Q = qr.householderQ() * Mat::Identity(n, n);
      for (Eigen::Index i = 0; i < n; ++i)
        if (r(i, i) < 0) {  // diag R > 0 makes the factorisation unique
          r.row(i) *= -1.0;
          Q.col(i) *= -1.0;
        }
      R[j] = r;
    }
    C = Q0.transpose() * Q;
    // Blocks: contiguous index ranges closed under coupling |C_ik| > kCoupled.
    int block = 0;
    Eigen::Index start = 0;
    while (start < n) {
      Eigen::Index end = start;
      for (Eigen::Index i = start; i <= end; ++i)
        for (Eigen::Index k = 0; k < n; ++k)
          if (k != i && std::abs(C(i, k)) > kCoupled) end = std::max(end, k);
      for (Eigen::Index i = start; i <= end; ++i) block_of[static_cast<std::size_t>(i)] = block;
      ++block;
      start = end + 1;
    }
    double residual = 0.0;
    for (Eigen::Index i = 0; i < n; ++i)
      for (Eigen::Index k = 0; k < n; ++k)
        if (block_of[static_cast<std::size_t>(i)] != block_of[static_cast<std::size_t>(k)])
          residual = std::max(residual, std::abs(C(i, k)));
    if (residual < kConverged && sweep > 0) break;
  }
  values.resize(n);
  log_modulus.resize(n);
  Eigen::Index start = 0;
  while (start < n) {
    Eigen::Index end = start;
    while (end + 1 < n &&
           block_of[static_cast<std::size_t>(end + 1)] == block_of[static_cast<std::size_t>(start)])
      ++end;
    const Eigen::Index k = end - start + 1;
    // Diagonal block of C R_{N-1} ... R_0, multiplied with running normalisation.
    Mat P = Mat::Identity(k, k);
    double log_scale = 0.0;
    for (std::size_t j = 0; j < N; ++j) {
      P = R[j].block(start, start, k, k) * P;
      const double s = P.norm();
      P /= s;
      log_scale += std::log(s);
    }
    const Mat T = C.block(start, start, k, k) * P;
    CVec mu;
    if (k == 1) {
      mu = CVec::Constant(1, Complex(T(0, 0), 0.0));
    } else {
      Eigen::EigenSolver<Mat> eig(T, false);
      mu = eig.eigenvalues();
    }
    for (Eigen::Index i = 0; i < k; ++i) {
      const double lm = log_scale + std::log(std::abs(mu[i]));
      log_modulus[start + i] = lm;
      // Real multipliers stay exactly real (PD / LPC detection tests Im == 0).
      values[start + i] = mu[i].imag() == 0.0
                              ? Complex(std::copysign(std::exp(lm), mu[i].real()), 0.0)
                              : std::polar(std::exp(lm), std::arg(mu[i]));
    }
    start = end + 1;
  }
}

FloquetMultipliers CollocationPencilFloquet::multipliers(const PeriodicOrbitProblem& problem,
                                                         const Vec& u) const {
  std::vector<Mat> A, B;
  problem.condensed_blocks(u, A, B);
  return classify_multipliers(condensed_pencil_eigenvalues(A, B), problem.autonomous());
}

}  // namespace cont

namespace cont {

FloquetMultipliers PeriodicSchurFloquet::multipliers(const PeriodicOrbitProblem& problem,
                                                     const Vec& u) const {
  std::vector<Mat> A, B;
  problem.condensed_blocks(u, A, B);
  std::vector<Mat> factors(A.size());
  for (std::size_t j = 0; j < A.size(); ++j) factors[j] = -B[j].partialPivLu().solve(A[j]);
  CVec values;
  Vec log_modulus;
  periodic_schur_multipliers(factors, values, log_modulus);
  return classify_multipliers(values, problem.autonomous(), log_modulus);
}

}  // namespace cont
