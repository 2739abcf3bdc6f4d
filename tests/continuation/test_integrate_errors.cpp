// Failures say what was tried: the step budget, blow-up, exceptions from the field, bad input;
// and the step controls (max step, initial step, per-component tolerances) do what they say.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "cont/core/errors.hpp"
#include "cont/integrate/integrator.hpp"
#include "test_integrate_models.hpp"

namespace {

using cont::Vec;

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// x' = x^2 blows up at t = 1/x0.
class BlowUp : public cont::AutoDiffVectorField<BlowUp> {
 public:
  std::string name() const override { return "blow-up"; }
  int dim() const override { return 1; }
  const cont::Parameters& parameters() const override { return params_; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>&,
                Eigen::Matrix<S, -1, 1>& f) const {
    f[0] = x[0] * x[0];
  }

 private:
  cont::Parameters params_;
};

/// A field whose evaluation fails outside its domain (x > 0).
class Fragile : public cont::AutoDiffVectorField<Fragile> {
 public:
  std::string name() const override { return "fragile"; }
  int dim() const override { return 1; }
  const cont::Parameters& parameters() const override { return params_; }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>&,
                Eigen::Matrix<S, -1, 1>& f) const {
    if (x[0] < 0.5) throw std::domain_error("fragile: x left the domain");
    f[0] = S(-1.0);
  }

 private:
  cont::Parameters params_;
};

TEST(IntegrateErrors, StepBudgetSaysWhatWasTried) {
  integrate_test::Oscillator field;
  Vec x0(2);
  x0 << 1.0, 0.0;
  cont::IntegratorSettings settings;
  settings.step_budget = 25;
  settings.rtol = 1e-9;
  cont::IntegrationRequest request;
  request.output_times = {0.001, 0.01, 50.0};
  request.record_steps = true;
  try {
    cont::integrate(field, Vec::Constant(1, 2.0), 0.0, x0, 100.0, settings, request);
    FAIL() << "expected NumericalError";
  } catch (const cont::IntegrationError& e) {
    // What was computed before the failure is kept: the outputs reached, every step, and the
    // last step as the final point.
    const cont::Trajectory& partial = e.partial();
    EXPECT_EQ(partial.outputs.size(), 2u);
    EXPECT_EQ(partial.steps.size(), 26u);  // t0 and 25 steps
    EXPECT_EQ(partial.statistics.steps, 25);
    EXPECT_GT(partial.final_point.t, 0.01);
    EXPECT_EQ(partial.final_point.t, partial.steps.back().t);
    EXPECT_NEAR(partial.final_point.x[0], std::cos(2.0 * partial.final_point.t), 1e-7);
    const std::string what = e.what();
    EXPECT_EQ(e.algorithm(), "CVODES BDF");
    EXPECT_TRUE(contains(what, "step budget of 25 internal steps exhausted")) << what;
    EXPECT_TRUE(contains(what, "reached t = ")) << what;
    EXPECT_TRUE(contains(what, "integrating from 0 to 100")) << what;
    EXPECT_TRUE(contains(what, "after 25 internal steps")) << what;
    EXPECT_TRUE(contains(what, "last step size")) << what;
    EXPECT_TRUE(contains(what, "rtol = 1e-09")) << what;
    EXPECT_TRUE(contains(what, "atol = 1e-10")) << what;
  }
  // The budget counts the whole run: exactly the steps needed pass, one fewer fails.
  settings.step_budget = 100000;
  const long needed =
      cont::integrate(field, Vec::Constant(1, 2.0), 0.0, x0, 5.0, settings).statistics.steps;
  settings.step_budget = needed;
  EXPECT_NO_THROW(cont::integrate(field, Vec::Constant(1, 2.0), 0.0, x0, 5.0, settings));
  settings.step_budget = needed - 1;
  EXPECT_THROW(cont::integrate(field, Vec::Constant(1, 2.0), 0.0, x0, 5.0, settings),
               cont::NumericalError);
}

TEST(IntegrateErrors, BlowUpIsANumericalError) {
  BlowUp field;
  cont::IntegratorSettings settings;
  settings.step_budget = 5000;
  try {
    cont::integrate(field, Vec(), 0.0, Vec::Ones(1), 2.0, settings);
    FAIL() << "expected NumericalError";
  } catch (const cont::NumericalError& e) {
    // It got close to the blow-up time 1 and no further, and says why it stopped (well before
    // the step budget: steps that no longer advance t are a failure, not a warning).
    EXPECT_TRUE(contains(e.what(), "reached t = 0.99") || contains(e.what(), "reached t = 1"))
        << e.what();
    EXPECT_TRUE(contains(e.what(), "fell below the resolution of t")) << e.what();
  }
}

TEST(IntegrateErrors, ExceptionsFromTheFieldPropagate) {
  Fragile field;
  EXPECT_THROW(cont::integrate(field, Vec(), 0.0, Vec::Ones(1), 2.0), std::domain_error);
}

TEST(IntegrateErrors, BadInputIsAnInputError) {
  integrate_test::Oscillator field;
  const Vec p = Vec::Constant(1, 2.0);
  Vec x0(2);
  x0 << 1.0, 0.0;
  EXPECT_THROW(cont::integrate(field, p, 0.0, Vec::Ones(3), 1.0), cont::InputError);
  EXPECT_THROW(cont::integrate(field, Vec::Ones(2), 0.0, x0, 1.0), cont::InputError);
  EXPECT_THROW(cont::integrate(field, p, 0.0, Vec::Constant(2, NAN), 1.0), cont::InputError);
  cont::IntegratorSettings bad;
  bad.rtol = -1e-6;
  EXPECT_THROW(cont::integrate(field, p, 0.0, x0, 1.0, bad), cont::InputError);
  bad = {};
  bad.atol_components = Vec::Ones(3);
  EXPECT_THROW(cont::integrate(field, p, 0.0, x0, 1.0, bad), cont::InputError);
  bad = {};
  bad.max_order = 6;  // BDF stops at 5
  EXPECT_THROW(cont::integrate(field, p, 0.0, x0, 1.0, bad), cont::InputError);
  bad.method = cont::IntegrationMethod::Adams;
  EXPECT_NO_THROW(cont::integrate(field, p, 0.0, x0, 1.0, bad));
  cont::IntegrationRequest request;
  request.output_times = {0.5, 0.2};
  EXPECT_THROW(cont::integrate(field, p, 0.0, x0, 1.0, {}, request), cont::InputError);
  request.output_times = {1.5};
  EXPECT_THROW(cont::integrate(field, p, 0.0, x0, 1.0, {}, request), cont::InputError);
  request.output_times = {};
  request.sensitivities.parameters = {1};
  try {
    cont::integrate(field, p, 0.0, x0, 1.0, {}, request);
    FAIL() << "expected InputError";
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.key(), "sensitivities.parameters");
  }
}

TEST(IntegrateErrors, StepControlsAreHonoured) {
  integrate_test::Oscillator field;
  const Vec p = Vec::Constant(1, 2.0);
  Vec x0(2);
  x0 << 1.0, 0.0;
  cont::IntegratorSettings settings;
  settings.max_step = 0.01;
  settings.initial_step = 1e-4;
  settings.atol_components = (Vec(2) << 1e-10, 1e-9).finished();
  cont::IntegrationRequest request;
  request.record_steps = true;
  const auto run = cont::integrate(field, p, 0.0, x0, 1.0, settings, request);
  EXPECT_DOUBLE_EQ(run.statistics.first_step, 1e-4);
  for (std::size_t k = 1; k < run.steps.size(); ++k)
    EXPECT_LE(run.steps[k].t - run.steps[k - 1].t, 0.01 * (1 + 1e-12));
  EXPECT_GE(run.statistics.steps, 100);
  EXPECT_NEAR(run.final_point.x[0], std::cos(2.0), 1e-6);
}

}  // namespace
