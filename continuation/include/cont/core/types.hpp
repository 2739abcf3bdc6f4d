#pragma once
// Linear-algebra vocabulary of the engine. Everything is double precision, column-major Eigen.

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <complex>
#include <limits>
#include <numbers>

namespace cont {

using Vec = Eigen::VectorXd;
using Mat = Eigen::MatrixXd;
using SpMat = Eigen::SparseMatrix<double>;  // column-major, int indices (what UMFPACK/KLU take)
using CVec = Eigen::VectorXcd;
using CMat = Eigen::MatrixXcd;
using Complex = std::complex<double>;

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace cont
