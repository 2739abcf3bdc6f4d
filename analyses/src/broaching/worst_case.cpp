#include "analyses/broaching/worst_case.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <nlopt.hpp>

#include "cont/core/errors.hpp"
#include "ship/definition/ship.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/waves/breaking.hpp"

namespace analyses {

namespace {

constexpr const char* kWorstCase = "worst case";

struct Search {
  const ship::Ship* ship = nullptr;
  double steepness = 0.0;
  const WorstCaseSettings* settings = nullptr;
  bool course_free = false, lambda_free = false;
  std::map<double, std::unique_ptr<ship::FourDof>> models;  // by lambda/L
  std::map<double, BroachingThreshold> symmetric;           // at chi_c = 0, by lambda/L
  std::vector<WorstCaseEvaluation> history;

  const ship::FourDof& model(double lambda_over_l) {
    auto& m = models[lambda_over_l];
    if (!m) {
      ship::FourDofOptions o = settings->model;
      o.lambda_over_l = lambda_over_l;
      m = std::make_unique<ship::FourDof>(*ship, o);
    }
    return *m;
  }
  // The variables (x = course and/or lambda/L, in that order) to a condition.
  std::pair<double, double> condition(const std::vector<double>& x) const {
    std::size_t k = 0;
    const double course = course_free ? x[k++] : settings->course_min;
    const double lambda = lambda_free ? x[k] : settings->lambda_min;
    return {course, lambda};
  }
  double evaluate(const std::vector<double>& x) {
    const auto [course, lambda] = condition(x);
    WorstCaseEvaluation e{course, lambda, 1.0, false};
    try {
      BroachingSettings b = settings->broaching;
      b.certify = false;
      const ship::FourDof& m = model(lambda);
      auto found = symmetric.find(lambda);
      if (found == symmetric.end())
        found = symmetric.emplace(lambda, broaching_threshold(m, 0.0, steepness, b)).first;
      e.fn_cr = broaching_threshold_from(m, found->second, course, b).fn_cr;
      if (!std::isfinite(e.fn_cr)) throw cont::NumericalError(kWorstCase, "no threshold");
    } catch (const cont::NumericalError&) {
      e.fn_cr = 1.0;
      e.failed = true;
    }
    history.push_back(e);
    return e.fn_cr;
  }
};

double objective(const std::vector<double>& x, std::vector<double>& gradient, void* data) {
  if (!gradient.empty()) std::fill(gradient.begin(), gradient.end(), 0.0);  // derivative-free
  return static_cast<Search*>(data)->evaluate(x);
}

std::string result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stop value reached";
    case nlopt::FTOL_REACHED:
      return "function tolerance reached";
    case nlopt::XTOL_REACHED:
      return "variable tolerance reached";
    case nlopt::MAXEVAL_REACHED:
      return "evaluation budget reached";
    case nlopt::MAXTIME_REACHED:
      return "time budget reached";
    default:
      return "stopped (" + std::to_string(static_cast<int>(r)) + ")";
  }
}

}  // namespace

WorstCase worst_broaching_condition(const ship::Ship& ship, double steepness,
                                    const WorstCaseSettings& settings) {
  const WorstCaseSettings& s = settings;
  if (!(s.course_min <= s.course_max) || !(std::abs(s.course_min) < 0.5 * ship::kPi) ||
      !(std::abs(s.course_max) < 0.5 * ship::kPi))
    throw cont::InputError(kWorstCase, "chi_c", "range must be ordered and within (-90, 90) deg");
  if (!(s.lambda_min > 0.0 && s.lambda_min <= s.lambda_max))
    throw cont::InputError(kWorstCase, "lambda_over_l", "range must be ordered and > 0");
  if (!(steepness > 0.0 && steepness < ship::kBreakingSteepness))
    throw cont::InputError(kWorstCase, "steepness", "must be in (0, 1/7)");
  if (s.max_evaluations < 1)
    throw cont::InputError(kWorstCase, "max_evaluations", "must be at least 1");
  Search search;
  search.ship = &ship;
  search.steepness = steepness;
  search.settings = &settings;
  search.course_free = s.course_max > s.course_min;
  search.lambda_free = s.lambda_max > s.lambda_min;
  std::vector<double> x, lo, hi;
  if (search.course_free) {
    lo.push_back(s.course_min);
    hi.push_back(s.course_max);
  }
  if (search.lambda_free) {
    lo.push_back(s.lambda_min);
    hi.push_back(s.lambda_max);
  }
  WorstCase out;
  const unsigned n = static_cast<unsigned>(lo.size());
  if (n == 0) {
    out.optimiser = "none";
    out.stop_reason = "both variables fixed";
  } else {
    // Start at the middle of the box; initial steps a quarter of each range.
    for (unsigned i = 0; i < n; ++i) x.push_back(0.5 * (lo[i] + hi[i]));
    nlopt::opt opt(n == 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, n);
    out.optimiser = n == 2 ? "BOBYQA" : "COBYLA";
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    std::vector<double> step(n), xtol(n);
    for (unsigned i = 0; i < n; ++i) {
      step[i] = 0.25 * (hi[i] - lo[i]);
      xtol[i] = s.relative_tolerance * (hi[i] - lo[i]);
    }
    opt.set_initial_step(step);
    opt.set_xtol_abs(xtol);
    opt.set_maxeval(s.max_evaluations);
    opt.set_min_objective(objective, &search);
    double best = 0.0;
    try {
      out.stop_reason = result_text(opt.optimize(x, best));
    } catch (const nlopt::roundoff_limited&) {
      out.stop_reason = "roundoff limited";
    } catch (const std::runtime_error& e) {
      out.stop_reason = std::string("NLopt failure: ") + e.what();
    }
    // The best evaluated condition (NLopt's x is that one, but the history is the record).
    const auto it =
        std::min_element(search.history.begin(), search.history.end(),
                         [](const WorstCaseEvaluation& a, const WorstCaseEvaluation& b) {
                           return a.fn_cr < b.fn_cr;
                         });
    if (it == search.history.end() || it->failed)
      throw cont::NumericalError(kWorstCase,
                                 "no condition in the ranges has a broaching threshold");
    x.clear();
    if (search.course_free) x.push_back(it->course);
    if (search.lambda_free) x.push_back(it->lambda_over_l);
  }
  const auto [course, lambda] = search.condition(x);
  out.course = course;
  out.lambda_over_l = lambda;
  out.threshold = broaching_threshold(search.model(lambda), course, steepness, s.broaching);
  out.history = std::move(search.history);
  return out;
}

}  // namespace analyses
