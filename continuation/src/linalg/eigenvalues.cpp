#include "cont/linalg/eigenvalues.hpp"

#include <algorithm>

namespace cont {

CVec eigenvalues_by_real_part(const Mat& A) {
  Eigen::EigenSolver<Mat> solver(A, false);
  if (solver.info() != Eigen::Success) return {};
  CVec l = solver.eigenvalues();
  std::sort(l.data(), l.data() + l.size(), [](const Complex& a, const Complex& b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  return l;
}

}  // namespace cont
