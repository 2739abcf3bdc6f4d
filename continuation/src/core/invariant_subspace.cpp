#include "cont/core/invariant_subspace.hpp"

#include <algorithm>
#include <cmath>

#include "cont/core/errors.hpp"

namespace cont {

InvariantSubspace::InvariantSubspace(const VectorField& field, std::vector<int> free, Vec fixed)
    : field_(field), free_(std::move(free)), fixed_(std::move(fixed)) {
  const int n = field.dim();
  if (fixed_.size() != n)
    throw InputError("invariant subspace", "fixed", "must be a state of the whole field");
  if (free_.empty() || !std::is_sorted(free_.begin(), free_.end()) ||
      std::adjacent_find(free_.begin(), free_.end()) != free_.end() || free_.front() < 0 ||
      free_.back() >= n)
    throw InputError("invariant subspace", "free",
                     "must be distinct state indices in increasing order");
}

std::vector<std::string> InvariantSubspace::state_names() const {
  const std::vector<std::string> all = field_.state_names();
  std::vector<std::string> names;
  for (int i : free_) names.push_back(all[static_cast<std::size_t>(i)]);
  return names;
}

std::vector<PeriodicCoordinate> InvariantSubspace::periodic_coordinates() const {
  std::vector<PeriodicCoordinate> out;
  for (const PeriodicCoordinate& c : field_.periodic_coordinates()) {
    const auto at = std::find(free_.begin(), free_.end(), c.index);
    if (at != free_.end()) out.push_back({static_cast<int>(at - free_.begin()), c.period});
  }
  return out;
}

Vec InvariantSubspace::lift(const Vec& x) const {
  Vec w = fixed_;
  for (std::size_t i = 0; i < free_.size(); ++i) w[free_[i]] = x[static_cast<Eigen::Index>(i)];
  return w;
}

Vec InvariantSubspace::restrict(const Vec& x_whole) const {
  Vec x(dim());
  for (std::size_t i = 0; i < free_.size(); ++i)
    x[static_cast<Eigen::Index>(i)] = x_whole[free_[i]];
  return x;
}

Vec InvariantSubspace::lift_direction(const Vec& d) const {
  Vec w = Vec::Zero(fixed_.size());
  for (std::size_t i = 0; i < free_.size(); ++i) w[free_[i]] = d[static_cast<Eigen::Index>(i)];
  return w;
}

Mat InvariantSubspace::lift_columns(const Mat& x) const {
  Mat w(fixed_.size(), x.cols());
  for (Eigen::Index k = 0; k < x.cols(); ++k) w.col(k) = lift(x.col(k));
  return w;
}

void InvariantSubspace::rhs(double t, const Vec& x, const Vec& p, Vec& f) const {
  Vec fw(fixed_.size());
  field_.rhs(t, lift(x), p, fw);
  f = restrict(fw);
}

void InvariantSubspace::jacobian(double t, const Vec& x, const Vec& p, Mat& fx, Mat* fp) const {
  Mat jw, pw;
  field_.jacobian(t, lift(x), p, jw, fp ? &pw : nullptr);
  const int n = dim();
  fx.resize(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      fx(i, j) = jw(free_[static_cast<std::size_t>(i)], free_[static_cast<std::size_t>(j)]);
  if (fp) {
    fp->resize(n, pw.cols());
    for (int i = 0; i < n; ++i) fp->row(i) = pw.row(free_[static_cast<std::size_t>(i)]);
  }
}

double InvariantSubspace::invariance_defect(const Vec& x, const Vec& p) const {
  Vec fw(fixed_.size());
  field_.rhs(0.0, lift(x), p, fw);
  double defect = 0.0;
  for (Eigen::Index j = 0; j < fw.size(); ++j)
    if (std::find(free_.begin(), free_.end(), static_cast<int>(j)) == free_.end())
      defect = std::max(defect, std::abs(fw[j]));
  return defect;
}

}  // namespace cont
