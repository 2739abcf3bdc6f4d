#pragma once
// Exact Jacobians for models written once as a template over the scalar type.
//
// A model derives from AutoDiffVectorField<Model> and implements
//
//   template <class S>
//   void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
//                 Eigen::Matrix<S, -1, 1>& f) const;
//
// rhs() instantiates it with S = double; jacobian() with forward-mode Eigen::AutoDiffScalar,
// seeding the derivative directions in chunks of kChunk (vector mode, as ForwardDiff.jl) so
// that the derivative vectors live on the stack. Large models with a known sparsity pattern call
// set_jacobian_sparsity(); sparse_jacobian() then seeds one direction per column colour
// (Curtis-Powell-Reid compression), so the cost is (number of colours) evaluations, not n.

#include <algorithm>
#include <vector>

#include "cont/core/vector_field.hpp"
// After Eigen/Core (through vector_field.hpp): the unsupported module does not include it.
#include <unsupported/Eigen/AutoDiff>

namespace cont {

namespace autodiff {
inline constexpr int kChunk = 16;
using Derivatives = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kChunk, 1>;
using Scalar = Eigen::AutoDiffScalar<Derivatives>;
using ScalarVec = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

/// Greedy column colouring of a sparsity pattern: columns of one colour share no row.
/// Returns colour[j] for every column j; the number of colours is 1 + max.
std::vector<int> colour_columns(const SpMat& pattern);
}  // namespace autodiff

template <class Model>
class AutoDiffVectorField : public VectorField {
 public:
  void rhs(double t, const Vec& x, const Vec& p, Vec& f) const override;
  void jacobian(double t, const Vec& x, const Vec& p, Mat& fx, Mat* fp) const override;

  bool has_sparse_jacobian() const override { return !colour_.empty(); }

  void sparse_jacobian(double t, const Vec& x, const Vec& p, SpMat& fx, Mat* fp) const override;

 protected:
  /// Declare the structural nonzeros of df/dx (values ignored). Call from the model's constructor.
  void set_jacobian_sparsity(const SpMat& pattern) {
    pattern_ = pattern;
    pattern_.makeCompressed();
    colour_ = autodiff::colour_columns(pattern_);
    num_colours_ = colour_.empty() ? 0 : 1 + *std::max_element(colour_.begin(), colour_.end());
  }

 private:
  const Model& model() const { return static_cast<const Model&>(*this); }

  static autodiff::Scalar seeded(double value, int direction, int width) {
    autodiff::Derivatives d = autodiff::Derivatives::Zero(width);
    if (direction >= 0 && direction < width) d[direction] = 1.0;
    return autodiff::Scalar(value, d);
  }

  SpMat pattern_;
  std::vector<int> colour_;
  int num_colours_ = 0;
};

// The derivative code is defined out of the class (not implicitly inline), so that a model's
// header can declare `extern template class AutoDiffVectorField<Model>;` and one source file
// instantiate it: the AutoDiff code of a model is then compiled once, not in every file that
// uses the model.
template <class Model>
void AutoDiffVectorField<Model>::rhs(double t, const Vec& x, const Vec& p, Vec& f) const {
  f.resize(this->dim());
  model().evaluate(t, x, p, f);
}

template <class Model>
void AutoDiffVectorField<Model>::jacobian(double t, const Vec& x, const Vec& p, Mat& fx,
                                          Mat* fp) const {
  const int n = this->dim();
  const int m = static_cast<int>(p.size());
  const int directions = n + (fp ? m : 0);
  fx.resize(n, n);
  if (fp) fp->resize(n, m);
  autodiff::ScalarVec xs(n), ps(m), fs(n);
  for (int start = 0; start < directions; start += autodiff::kChunk) {
    const int width = std::min(autodiff::kChunk, directions - start);
    for (int i = 0; i < n; ++i) xs[i] = seeded(x[i], i - start, width);
    for (int j = 0; j < m; ++j) ps[j] = seeded(p[j], n + j - start, width);
    model().evaluate(t, xs, ps, fs);
    for (int i = 0; i < n; ++i) {
      const auto& d = fs[i].derivatives();
      for (int k = 0; k < width; ++k) {
        const int dir = start + k;
        const double v = d.size() ? d[k] : 0.0;
        if (dir < n)
          fx(i, dir) = v;
        else
          (*fp)(i, dir - n) = v;
      }
    }
  }
}

template <class Model>
void AutoDiffVectorField<Model>::sparse_jacobian(double t, const Vec& x, const Vec& p, SpMat& fx,
                                                 Mat* fp) const {
  if (colour_.empty()) {
    VectorField::sparse_jacobian(t, x, p, fx, fp);
    return;
  }
  const int n = this->dim();
  const int m = static_cast<int>(p.size());
  const int colours = num_colours_;
  const int directions = colours + (fp ? m : 0);
  if (fp) fp->resize(n, m);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(pattern_.nonZeros()));
  autodiff::ScalarVec xs(n), ps(m), fs(n);
  Mat compressed(n, std::min(autodiff::kChunk, directions));
  for (int start = 0; start < directions; start += autodiff::kChunk) {
    const int width = std::min(autodiff::kChunk, directions - start);
    for (int i = 0; i < n; ++i) xs[i] = seeded(x[i], colour_[i] - start, width);
    for (int j = 0; j < m; ++j) ps[j] = seeded(p[j], colours + j - start, width);
    model().evaluate(t, xs, ps, fs);
    for (int i = 0; i < n; ++i) {
      const auto& d = fs[i].derivatives();
      for (int k = 0; k < width; ++k) compressed(i, k) = d.size() ? d[k] : 0.0;
    }
    // Decompress: entry (i, j) of column j with colour c is compressed(i, c).
    for (int j = 0; j < pattern_.outerSize(); ++j) {
      const int k = colour_[j] - start;
      if (k < 0 || k >= width) continue;
      for (SpMat::InnerIterator it(pattern_, j); it; ++it)
        entries.emplace_back(static_cast<int>(it.row()), j, compressed(it.row(), k));
    }
    if (fp)
      for (int k = 0; k < width; ++k)
        if (start + k >= colours) fp->col(start + k - colours) = compressed.col(k);
  }
  fx.resize(n, n);
  fx.setFromTriplets(entries.begin(), entries.end());
}

}  // namespace cont
