// cont::InvariantSubspace: the restriction of a field with an invariant plane. A pendulum-like
// pair (q, w) on a cylinder, coupled to a mode y that it excites only through y itself
// (y' = -y + q y, so y = 0 is invariant): the restricted field is the pair, its Jacobian the
// pair's block of the whole one, and off the plane the defect is what the fixed rows give.
#include <gtest/gtest.h>

#include <cmath>

#include "cont/core/autodiff_vector_field.hpp"
#include "cont/core/errors.hpp"
#include "cont/core/finite_difference.hpp"
#include "cont/core/invariant_subspace.hpp"

namespace {

class PairWithMode : public cont::AutoDiffVectorField<PairWithMode> {
 public:
  std::string name() const override { return "pair with mode"; }
  int dim() const override { return 3; }
  const cont::Parameters& parameters() const override { return params_; }
  std::vector<std::string> state_names() const override { return {"q", "y", "w"}; }
  std::vector<cont::PeriodicCoordinate> periodic_coordinates() const override {
    return {{0, 2.0 * M_PI}};
  }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::sin;
    f[0] = x[2];
    f[1] = -x[1] + x[0] * x[1] + p[1] * x[1] * x[2];
    f[2] = -sin(x[0]) - p[0] * x[2] + x[1] * x[1];
  }

 private:
  cont::Parameters params_{{"damping", 0.2, "-", ""}, {"coupling", 0.7, "-", ""}};
};

TEST(InvariantSubspace, RestrictsTheFieldAndItsJacobian) {
  const PairWithMode whole;
  const cont::InvariantSubspace plane(whole, {0, 2}, cont::Vec::Zero(3));
  EXPECT_EQ(plane.dim(), 2);
  EXPECT_EQ(plane.state_names(), (std::vector<std::string>{"q", "w"}));
  ASSERT_EQ(plane.periodic_coordinates().size(), 1u);
  EXPECT_EQ(plane.periodic_coordinates()[0].index, 0);
  const cont::Vec p = whole.parameters().defaults();
  cont::Vec x(2);
  x << 0.8, -0.3;
  cont::Vec f;
  plane.rhs(0.0, x, p, f);
  EXPECT_DOUBLE_EQ(f[0], -0.3);
  EXPECT_DOUBLE_EQ(f[1], -std::sin(0.8) + 0.2 * 0.3);
  EXPECT_EQ(plane.invariance_defect(x, p), 0.0);
  cont::Mat fx, fp, fx_fd, fp_fd;
  plane.jacobian(0.0, x, p, fx, &fp);
  cont::finite_difference_jacobian(plane, 0.0, x, p, fx_fd, &fp_fd);
  EXPECT_LT((fx - fx_fd).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((fp - fp_fd).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(plane.lift(x), (cont::Vec(3) << 0.8, 0.0, -0.3).finished());
  EXPECT_EQ(plane.restrict(plane.lift(x)), x);
  // Off the invariant plane (y fixed at 0.1) the mode's row is the defect.
  const cont::InvariantSubspace shifted(whole, {0, 2}, (cont::Vec(3) << 0, 0.1, 0).finished());
  EXPECT_NEAR(shifted.invariance_defect(x, p), std::abs(-0.1 + 0.8 * 0.1 - 0.7 * 0.1 * 0.3), 1e-15);
}

TEST(InvariantSubspace, RejectsBadIndices) {
  const PairWithMode whole;
  EXPECT_THROW(cont::InvariantSubspace(whole, {2, 0}, cont::Vec::Zero(3)), cont::InputError);
  EXPECT_THROW(cont::InvariantSubspace(whole, {0, 3}, cont::Vec::Zero(3)), cont::InputError);
  EXPECT_THROW(cont::InvariantSubspace(whole, {}, cont::Vec::Zero(3)), cont::InputError);
  EXPECT_THROW(cont::InvariantSubspace(whole, {0}, cont::Vec::Zero(2)), cont::InputError);
}

}  // namespace
