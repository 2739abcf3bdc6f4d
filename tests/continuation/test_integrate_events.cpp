// Root-finding events: exact crossing times of x' = 1, direction filtering on x = cos(w t),
// the exact pendulum period 4 K(sin(theta0/2)) / w0 from successive zero crossings, terminal vs
// non-terminal events, backward-time directions, sensitivities at events, failing event
// functions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "cont/core/errors.hpp"
#include "cont/integrate/integrator.hpp"
#include "test_integrate_models.hpp"

namespace {

using cont::EventDirection;
using cont::EventSpec;
using cont::Vec;

Vec scalar(double v) {
  return Vec::Constant(1, v);
}

EventSpec level(double value, EventDirection direction, bool terminal) {
  return {"x = " + std::to_string(value), [value](double, const Vec& x) { return x[0] - value; },
          direction, terminal};
}

TEST(IntegrateEvents, LevelCrossingOfConstantDrift) {
  integrate_test::Drift field;
  cont::IntegrationRequest request;
  request.events = {level(0.7, EventDirection::Both, false)};
  const auto run = cont::integrate(field, scalar(1.0), 0.0, scalar(0.0), 2.0, {}, request);
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_NEAR(run.events[0].t, 0.7, 1e-13);
  EXPECT_NEAR(run.events[0].x[0], 0.7, 1e-13);
  EXPECT_EQ(run.events[0].crossing, EventDirection::Rising);
  EXPECT_FALSE(run.stopped_by_event());
  EXPECT_EQ(run.final_point.t, 2.0);
}

TEST(IntegrateEvents, EventExactlyAtAStepEndKeepsThatStep) {
  // x' = 1 with steps pinned to 0.25 (exact in binary): the zero of g = t - 0.5 is a step end,
  // which CVODES returns only as a root. The step must still be recorded and densely covered.
  integrate_test::Drift field;
  cont::IntegratorSettings settings;
  settings.initial_step = 0.25;
  settings.max_step = 0.25;
  cont::IntegrationRequest request;
  request.events = {{"t = 0.5", [](double t, const Vec&) { return t - 0.5; }}};
  request.record_steps = true;
  request.dense_output = true;
  const auto run = cont::integrate(field, scalar(1.0), 0.0, scalar(0.0), 1.0, settings, request);
  ASSERT_EQ(run.events.size(), 1u);
  EXPECT_EQ(run.events[0].t, 0.5);
  std::vector<double> times;
  for (const auto& point : run.steps) times.push_back(point.t);
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(run.dense->num_pieces(), run.statistics.steps);
  for (const auto& piece : run.dense->pieces()) EXPECT_EQ(piece.t_to - piece.t_from, 0.25);
  for (double t = 0.0; t <= 1.0; t += 1.0 / 32) EXPECT_NEAR((*run.dense)(t)[0], t, 1e-14);
}

TEST(IntegrateEvents, TerminalEventStopsTheRunAfterEarlierNonTerminalOnes) {
  integrate_test::Drift field;
  cont::IntegrationRequest request;
  // Listed out of time order on purpose: events come back in the order they occur.
  request.events = {
      level(0.75, EventDirection::Both, true), level(0.25, EventDirection::Both, false),
      level(0.5, EventDirection::Both, false), level(1.5, EventDirection::Both, true)};
  request.output_times = {0.6, 1.0};
  request.dense_output = true;
  request.record_steps = true;
  const auto run = cont::integrate(field, scalar(1.0), 0.0, scalar(0.0), 2.0, {}, request);
  ASSERT_EQ(run.events.size(), 3u);
  const double expected[] = {0.25, 0.5, 0.75};
  const int index[] = {1, 2, 0};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(run.events[k].t, expected[k], 1e-13);
    EXPECT_EQ(run.events[k].index, index[k]);
  }
  ASSERT_TRUE(run.stopped_by_event());
  EXPECT_EQ(*run.terminal_event, 2);
  EXPECT_TRUE(run.events[2].terminal);
  EXPECT_NEAR(run.final_point.t, 0.75, 1e-13);
  EXPECT_NEAR(run.final_point.x[0], 0.75, 1e-13);
  // Outputs after the terminal event are not produced; the dense output ends at the event.
  ASSERT_EQ(run.outputs.size(), 1u);
  EXPECT_EQ(run.outputs[0].t, 0.6);
  EXPECT_NEAR(run.dense->t_end(), 0.75, 1e-13);
  EXPECT_NEAR(run.steps.back().t, 0.75, 1e-13);
}

TEST(IntegrateEvents, DirectionFilteringOnCosine) {
  integrate_test::Oscillator field;
  const double w = 2.0;
  Vec x0(2);
  x0 << 1.0, 0.0;
  const double T = 4 * 2 * M_PI / w;  // four periods: eight zeros of x = cos(w t)
  cont::IntegratorSettings settings;
  settings.rtol = 1e-10;
  settings.atol = 1e-12;
  for (EventDirection direction :
       {EventDirection::Both, EventDirection::Rising, EventDirection::Falling}) {
    cont::IntegrationRequest request;
    request.events = {{"x = 0", [](double, const Vec& x) { return x[0]; }, direction, false}};
    const auto run = cont::integrate(field, Vec::Constant(1, w), 0.0, x0, T, settings, request);
    // Zeros at t_k = (pi/2 + k pi)/w; x falls through zero for even k, rises for odd k.
    std::vector<double> times;
    for (int k = 0; k < 8; ++k) {
      const bool falling = k % 2 == 0;
      if (direction == EventDirection::Both || (direction == EventDirection::Falling) == falling)
        times.push_back((M_PI / 2 + k * M_PI) / w);
    }
    ASSERT_EQ(run.events.size(), times.size()) << cont::to_string(direction);
    double worst = 0.0;
    for (std::size_t k = 0; k < times.size(); ++k) {
      worst = std::max(worst, std::abs(run.events[k].t - times[k]));
      const bool falling = std::abs(std::sin(w * times[k]) - 1.0) < 1e-6;  // sin = 1: x falls
      EXPECT_EQ(run.events[k].crossing, falling ? EventDirection::Falling : EventDirection::Rising);
    }
    std::printf("[events cosine %s] %zu events, max |t - t_exact| = %.2e\n",
                cont::to_string(direction).c_str(), times.size(), worst);
    EXPECT_LT(worst, 1e-9);
  }
}

TEST(IntegrateEvents, PendulumPeriodFromZeroCrossings) {
  integrate_test::Pendulum field;
  const double w0 = 1.3;
  Vec p(2);
  p << w0, 0.0;
  cont::IntegratorSettings settings;
  settings.rtol = 1e-11;
  settings.atol = 1e-13;
  for (double theta0 : {0.01, 1.0, 2.5}) {
    // Released from rest at theta0: period 4 K(k) / w0 with k = sin(theta0 / 2).
    const double period = 4.0 * std::comp_ellint_1(std::sin(theta0 / 2.0)) / w0;
    Vec x0(2);
    x0 << theta0, 0.0;
    cont::IntegrationRequest request;
    request.events = {{"theta = 0 falling", [](double, const Vec& x) { return x[0]; },
                       EventDirection::Falling, false}};
    const auto run = cont::integrate(field, p, 0.0, x0, 3.2 * period, settings, request);
    ASSERT_EQ(run.events.size(), 3u) << theta0;
    EXPECT_NEAR(run.events[0].t, period / 4.0, 1e-9 * period);
    double worst = 0.0;
    for (int k = 1; k < 3; ++k)
      worst = std::max(worst, std::abs(run.events[k].t - run.events[k - 1].t - period) / period);
    const double steps_per_period = run.statistics.steps / 3.2;
    std::printf(
        "[pendulum theta0 %.2f] period %.12f (exact 4K/w0 %.12f), relative error %.2e, "
        "%.0f steps per period\n",
        theta0, run.events[2].t - run.events[1].t, period, worst, steps_per_period);
    // The event is the zero of the numerical solution, to CVODES' root tolerance in t,
    // 100 u (|t| + |h|), times |d theta/dt| ...
    for (const auto& event : run.events)
      EXPECT_LE(std::abs(event.x[0]), 100 * std::numeric_limits<double>::epsilon() *
                                          (event.t + 1.0) * std::abs(event.x[1]));
    // ... and the period is as accurate as the solution: per-step errors accumulate into the
    // phase at most linearly over a period.
    EXPECT_LT(worst, steps_per_period * settings.rtol);
    // At the falling crossing theta' = -theta0-dependent maximum speed: energy conservation
    // gives theta'^2 / 2 = w0^2 (1 - cos theta0).
    EXPECT_NEAR(run.events[1].x[1], -std::sqrt(2.0 * w0 * w0 * (1.0 - std::cos(theta0))), 1e-8);
  }
}

TEST(IntegrateEvents, DirectionsFollowTheIntegrationBackwardInTime) {
  integrate_test::Drift field;
  // From x(1) = 1 back to t = 0: x decreases along the integration, so x - 0.5 is falling.
  for (EventDirection direction : {EventDirection::Rising, EventDirection::Falling}) {
    cont::IntegrationRequest request;
    request.events = {level(0.5, direction, false)};
    const auto run = cont::integrate(field, scalar(1.0), 1.0, scalar(1.0), 0.0, {}, request);
    if (direction == EventDirection::Rising) {
      EXPECT_TRUE(run.events.empty());
    } else {
      ASSERT_EQ(run.events.size(), 1u);
      EXPECT_NEAR(run.events[0].t, 0.5, 1e-13);
      EXPECT_EQ(run.events[0].crossing, EventDirection::Falling);
    }
  }
}

TEST(IntegrateEvents, SensitivitiesAtEventsAreTheFundamentalMatrix) {
  integrate_test::Oscillator field;
  const double w = 2.0;
  Vec x0(2);
  x0 << 1.0, 0.0;
  cont::IntegratorSettings settings;
  settings.rtol = 1e-10;
  settings.atol = 1e-12;
  cont::IntegrationRequest request;
  request.sensitivities.initial_state = true;
  request.events = {
      {"v = 0", [](double, const Vec& x) { return x[1]; }, EventDirection::Both, true}};
  const auto run = cont::integrate(field, Vec::Constant(1, w), 0.0, x0, 10.0, settings, request);
  ASSERT_EQ(run.events.size(), 1u);
  const double t = run.events[0].t;
  EXPECT_NEAR(t, M_PI / w, 1e-9);  // v = -w sin(w t) first vanishes at half a period
  // Phi(t) = [[cos wt, sin wt / w], [-w sin wt, cos wt]].
  cont::Mat phi(2, 2);
  phi << std::cos(w * t), std::sin(w * t) / w, -w * std::sin(w * t), std::cos(w * t);
  EXPECT_LT((run.events[0].dx_dx0 - phi).norm(), 1e-8);
  EXPECT_EQ(run.final_point.dx_dx0, run.events[0].dx_dx0);
}

TEST(IntegrateEvents, FailingEventFunctionsPropagate) {
  integrate_test::Drift field;
  cont::IntegrationRequest throwing;
  throwing.events = {{"boom", [](double t, const Vec&) -> double {
                        if (t > 0.5) throw std::domain_error("event boom");
                        return 1.0;
                      }}};
  EXPECT_THROW(cont::integrate(field, scalar(1.0), 0.0, scalar(0.0), 2.0, {}, throwing),
               std::domain_error);
  cont::IntegrationRequest nan;
  nan.events = {{"nan", [](double t, const Vec&) { return t > 0.5 ? std::nan("") : 1.0; }}};
  try {
    cont::integrate(field, scalar(1.0), 0.0, scalar(0.0), 2.0, {}, nan);
    FAIL() << "expected NumericalError";
  } catch (const cont::NumericalError& e) {
    EXPECT_NE(std::string(e.what()).find("'nan'"), std::string::npos) << e.what();
  }
  cont::IntegrationRequest empty;
  empty.events = {{"no function", nullptr}};
  EXPECT_THROW(cont::integrate(field, scalar(1.0), 0.0, scalar(0.0), 2.0, {}, empty),
               cont::InputError);
}

}  // namespace
