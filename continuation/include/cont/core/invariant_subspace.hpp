#pragma once
// The restriction of a vector field to an invariant coordinate subspace
//   S = {x : x_j = c_j for j not in `free`},
// e.g. the symmetric subspace of a mirror-symmetric model (a ship in following seas: sway, yaw,
// roll and rudder at zero). Where S is invariant (f_j = 0 on S for every fixed j) its orbits are
// orbits of the whole field, and a computation on S costs what a computation of dimension
// |free| costs: a connecting orbit inside S is found there and lifted. The Jacobian of the
// restriction is the free rows and columns of the whole Jacobian. The invariance is the
// caller's claim; invariance_defect() measures it at a point.

#include <vector>

#include "cont/core/vector_field.hpp"

namespace cont {

class InvariantSubspace : public VectorField {
 public:
  /// `free`: indices of the whole field's state kept (in increasing order); `fixed`: a whole
  /// state whose other components are the fixed values c_j. `field` must outlive this object.
  InvariantSubspace(const VectorField& field, std::vector<int> free, Vec fixed);

  std::string name() const override { return field_.name() + " (invariant subspace)"; }
  int dim() const override { return static_cast<int>(free_.size()); }
  const Parameters& parameters() const override { return field_.parameters(); }
  std::vector<std::string> state_names() const override;
  std::vector<PeriodicCoordinate> periodic_coordinates() const override;
  std::optional<double> forcing_period(const Vec& p) const override {
    return field_.forcing_period(p);
  }

  void rhs(double t, const Vec& x, const Vec& p, Vec& f) const override;
  void jacobian(double t, const Vec& x, const Vec& p, Mat& fx, Mat* fp) const override;

  /// The whole state of a point of the subspace, and back (the free components).
  Vec lift(const Vec& x) const;
  Vec restrict(const Vec& x_whole) const;
  /// A direction (difference of two points): the fixed components are zero.
  Vec lift_direction(const Vec& d) const;
  /// Columns of states lifted (e.g. the values of a collocated orbit).
  Mat lift_columns(const Mat& x) const;

  /// max over the fixed components of |f_j(lift(x); p)|: zero where the subspace is invariant.
  double invariance_defect(const Vec& x, const Vec& p) const;

  const std::vector<int>& free() const { return free_; }
  const VectorField& whole() const { return field_; }

 private:
  const VectorField& field_;
  std::vector<int> free_;
  Vec fixed_;
};

}  // namespace cont
