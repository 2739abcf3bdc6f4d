#include "analyses/broaching/stability_chart.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "analyses/parallel/parallel_for.hpp"
#include "cont/connection/connection_solver.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/waves/breaking.hpp"

namespace analyses {

namespace {

using cont::kNaN;
using ship::FourDof;

// The changes of the number of unstable eigenvalues along points [first, last) of a branch, at
// the located Hopf point between two points if there is one, else at the mean Fn of the two.
std::vector<StabilityChange> stability_changes(const cont::Branch& branch, std::size_t first,
                                               std::size_t last) {
  std::vector<StabilityChange> out;
  const auto& pts = branch.points;
  std::size_t prev = first;
  while (prev < last && !pts[prev].stability_known()) ++prev;
  for (std::size_t i = prev + 1; i < last; ++i) {
    if (!pts[i].stability_known()) continue;
    if (pts[i].unstable != pts[prev].unstable) {
      StabilityChange c;
      c.type = "real";
      c.fn = 0.5 * (pts[prev].p[FourDof::kFn] + pts[i].p[FourDof::kFn]);
      for (std::size_t k = prev + 1; k < i; ++k)
        if (pts[k].type == cont::PointType::Hopf) {
          c.type = "HB";
          c.fn = pts[k].p[FourDof::kFn];
        }
      const bool rising = pts[i].p[FourDof::kFn] > pts[prev].p[FourDof::kFn];
      c.unstable_below = rising ? pts[prev].unstable : pts[i].unstable;
      c.unstable_above = rising ? pts[i].unstable : pts[prev].unstable;
      out.push_back(c);
    }
    prev = i;
  }
  return out;
}

// Unstable eigenvalues at the autopilot equilibrium x (8 states) with the rudder frozen at
// its angle x[kRudder]: the Jacobian of the frozen variant (7 states, delta a parameter).
int frozen_unstable(const FourDof& frozen, const cont::Vec& x, const cont::Vec& p) {
  cont::Vec q = frozen.parameters().defaults();
  q[FourDof::kFn] = p[FourDof::kFn];
  q[FourDof::kCourse] = p[FourDof::kCourse];
  q[FourDof::kSteepness] = p[FourDof::kSteepness];
  q[FourDof::kRudderAngle] = x[FourDof::kRudder];
  cont::Mat fx;
  frozen.jacobian(0.0, x.head(frozen.dim()), q, fx, nullptr);
  const Eigen::EigenSolver<cont::Mat> solver(fx, false);
  int n = 0;
  for (const cont::Complex& l : solver.eigenvalues()) n += l.real() > 0.0;
  return n;
}

void append_trough(ChartColumn& col, const cont::Branch& branch, std::size_t first,
                   std::size_t last, const FourDof* frozen) {
  for (std::size_t i = first; i < last; ++i) {
    if (!branch.points[i].stability_known()) continue;
    col.trough_fn.push_back(branch.points[i].p[FourDof::kFn]);
    col.trough_unstable.push_back(branch.points[i].unstable);
    col.trough_heading.push_back(branch.points[i].x[FourDof::kHeading]);
    col.trough_rudder.push_back(branch.points[i].x[FourDof::kRudder]);
    if (frozen)
      col.trough_frozen_unstable.push_back(
          frozen_unstable(*frozen, branch.points[i].x, branch.points[i].p));
  }
  const auto changes = stability_changes(branch, first, last);
  col.trough_changes.insert(col.trough_changes.end(), changes.begin(), changes.end());
}

ChartColumn chart_column(const FourDof& model, double course, double fn_max, double steepness,
                         const FourDof* frozen) {
  ChartColumn col;
  col.course = course;
  col.fn_broaching = kNaN;
  cont::Vec p = four_dof_parameters(model, 0.0, course, steepness);
  const SurfRidingRange range = surf_riding_range(model, p);
  col.fn_celerity = range.celerity;
  col.fn_fold = kNaN;
  if (std::isfinite(range.lower) && range.lower > fn_max) {
    col.fn_fold = range.lower;  // above the grid: the reduced balance's value suffices
    return col;
  }
  const double fn_start = std::min(fn_max, range.celerity);
  p[FourDof::kFn] = fn_start;
  try {
    const auto pair = surf_riding_equilibria(model, p);
    if (!pair || (!pair->trough && !pair->crest)) {
      col.failure = "no surf-riding equilibria at the start Fn " + std::to_string(fn_start);
      return col;
    }
    cont::EquilibriumSettings s;
    s.arclength.direction = -1;
    s.arclength.parameter_max = fn_max;
    s.arclength.parameter_min = std::isfinite(range.lower) ? 0.8 * range.lower : 1e-3;
    s.arclength.initial_step = 1e-3;
    s.arclength.max_step = 0.02;
    s.arclength.max_points = 2000;
    s.detect_branch_points = false;
    // Down the side that exists at the start (the trough side if the autopilot holds it),
    // through the fold and up the other side.
    const bool from_trough = pair->trough.has_value();
    const cont::Branch down = cont::continue_equilibria(
        model, from_trough ? pair->trough->x : pair->crest->x, p, FourDof::kFn, s);
    const auto folds = down.special(cont::PointType::Fold);
    const std::size_t n = down.points.size();
    const std::size_t fold_index = folds.empty() ? n : folds.front().index;
    if (!folds.empty()) {
      col.fn_fold = folds.front().point(down).p[FourDof::kFn];
    } else if (down.failed) {
      col.failure = "equilibrium branch: " + down.stop_reason;
    }
    if (from_trough) {
      append_trough(col, down, 0, fold_index, frozen);
      col.crest_changes = stability_changes(down, fold_index, n);
    } else {
      append_trough(col, down, fold_index, n, frozen);
      col.crest_changes = stability_changes(down, 0, fold_index);
    }
    if (fn_max > fn_start && from_trough) {  // the trough side above Fn_c
      s.arclength.direction = +1;
      const cont::Branch up = cont::continue_equilibria(model, pair->trough->x, p, FourDof::kFn, s);
      const auto up_folds = up.special(cont::PointType::Fold);
      append_trough(col, up, 0, up_folds.empty() ? up.points.size() : up_folds.front().index,
                    frozen);
    }
  } catch (const cont::NumericalError& e) {
    col.failure = e.what();
  }
  return col;
}

}  // namespace

std::string to_string(ChartRegion region) {
  switch (region) {
    case ChartRegion::Overtaken:
      return "overtaken";
    case ChartRegion::Coexistence:
      return "coexistence";
    case ChartRegion::SurfRiding:
      return "surf-riding";
    case ChartRegion::Broaching:
      return "broaching";
    case ChartRegion::Undetermined:
      break;
  }
  return "undetermined";
}

namespace {

// The value of the branch point nearest in Fn (`outside` outside the branch's Fn range).
template <class T>
T nearest_on_branch(const std::vector<double>& fns, const std::vector<T>& values, double fn,
                    T outside = T(-1)) {
  if (fns.empty() || values.size() != fns.size()) return outside;
  const auto [lo, hi] = std::minmax_element(fns.begin(), fns.end());
  if (fn < *lo || fn > *hi) return outside;
  std::size_t best = 0;
  for (std::size_t i = 1; i < fns.size(); ++i)
    if (std::abs(fns[i] - fn) < std::abs(fns[best] - fn)) best = i;
  return values[best];
}

}  // namespace

int ChartColumn::trough_unstable_at(double fn) const {
  return nearest_on_branch(trough_fn, trough_unstable, fn);
}

int ChartColumn::trough_frozen_unstable_at(double fn) const {
  return nearest_on_branch(trough_fn, trough_frozen_unstable, fn);
}

double ChartColumn::trough_heading_at(double fn) const {
  return nearest_on_branch(trough_fn, trough_heading, fn, kNaN);
}

double ChartColumn::trough_rudder_at(double fn) const {
  return nearest_on_branch(trough_fn, trough_rudder, fn, kNaN);
}

StabilityChart stability_chart(const FourDof& model, const std::vector<double>& courses,
                               const std::vector<double>& froude_numbers, double steepness,
                               const ChartSettings& settings) {
  constexpr const char* kSource = "stability chart";
  if (courses.empty() || froude_numbers.empty())
    throw cont::InputError(kSource, "grid", "needs at least one course and one Froude number");
  if (!std::is_sorted(courses.begin(), courses.end()) ||
      !std::is_sorted(froude_numbers.begin(), froude_numbers.end()))
    throw cont::InputError(kSource, "grid", "courses and Froude numbers must be increasing");
  for (double c : courses)
    if (!(std::abs(c) < 0.5 * ship::kPi))
      throw cont::InputError(kSource, "chi_c", "must be within (-90, 90) deg (following seas)");
  if (!(froude_numbers.front() > 0.0)) throw cont::InputError(kSource, "fn", "must be > 0");
  if (!(steepness > 0.0 && steepness < ship::kBreakingSteepness))
    throw cont::InputError(kSource, "steepness", "must be in (0, 1/7)");

  if (settings.frozen && !settings.frozen->frozen_rudder())
    throw cont::InputError(kSource, "frozen", "needs the RudderMode::Frozen variant");
  StabilityChart chart;
  chart.courses = courses;
  chart.froude_numbers = froude_numbers;
  chart.lambda_over_l = model.options().lambda_over_l;
  chart.steepness = steepness;
  chart.columns.resize(courses.size());
  const double fn_max = froude_numbers.back();
  parallel_for(courses.size(), settings.threads, [&](std::size_t i) {
    chart.columns[i] = chart_column(model, courses[i], fn_max, steepness, settings.frozen);
  });

  if (settings.thresholds) {
    // The reference at the smallest |chi_c|, continued both ways.
    std::size_t i0 = 0;
    for (std::size_t i = 1; i < courses.size(); ++i)
      if (std::abs(courses[i]) < std::abs(courses[i0])) i0 = i;
    chart.reference = broaching_threshold(model, courses[i0], steepness, settings.broaching);
    chart.columns[i0].fn_broaching = chart.reference.fn_cr;
    cont::NewtonSettings newton;
    newton.max_iterations = 30;
    for (int direction : {+1, -1}) {
      std::vector<double> values;
      for (long i = static_cast<long>(i0); i >= 0 && i < static_cast<long>(courses.size());
           i += direction)
        values.push_back(courses[static_cast<std::size_t>(i)]);
      const auto at = cont::connection_line(model, chart.reference.orbit, FourDof::kCourse, values,
                                            FourDof::kFn, newton);
      for (std::size_t j = 1; j < values.size(); ++j) {
        ChartColumn& col = chart.columns[static_cast<std::size_t>(
            static_cast<long>(i0) + direction * static_cast<long>(j))];
        if (at[j])
          col.fn_broaching = at[j]->parameters[FourDof::kFn];
        else
          ++chart.threshold_failures;
      }
    }
  }

  if (settings.frozen) {
    chart.frozen_unstable.assign(courses.size(), std::vector<bool>(froude_numbers.size(), false));
    for (std::size_t i = 0; i < courses.size(); ++i)
      for (std::size_t j = 0; j < froude_numbers.size(); ++j)
        chart.frozen_unstable[i][j] =
            chart.columns[i].trough_frozen_unstable_at(froude_numbers[j]) > 0;
  }
  chart.regions.assign(courses.size(),
                       std::vector<ChartRegion>(froude_numbers.size(), ChartRegion::Undetermined));
  for (std::size_t i = 0; i < courses.size(); ++i) {
    const ChartColumn& col = chart.columns[i];
    if (!col.failure.empty()) continue;
    for (std::size_t j = 0; j < froude_numbers.size(); ++j) {
      const double fn = froude_numbers[j];
      const bool stable_trough = col.trough_unstable_at(fn) == 0;
      if (!std::isfinite(col.fn_broaching)) continue;
      ChartRegion& region = chart.regions[i][j];
      if (fn < col.fn_broaching)
        region = stable_trough ? ChartRegion::Coexistence : ChartRegion::Overtaken;
      else
        region = stable_trough ? ChartRegion::SurfRiding : ChartRegion::Broaching;
    }
  }
  return chart;
}

}  // namespace analyses
