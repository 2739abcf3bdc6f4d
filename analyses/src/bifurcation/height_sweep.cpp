#include "analyses/bifurcation/height_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "analyses/io/csv.hpp"
#include "analyses/parallel/parallel_for.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/models/six_dof.hpp"
#include "ship/waves/breaking.hpp"

namespace analyses {

namespace {

using cont::kNaN;

void check_height(const ship::Ship& ship, double height, const HeightWaveLaw& law) {
  if (!(height > 0.0) || !std::isfinite(height))
    throw cont::InputError("--heights", format_number(height), "wave heights must be > 0");
  if (law.period_law && !(law.period(height) > 0.0))
    throw cont::InputError("--period-law", format_number(height),
                           "gives a period <= 0 at H = " + format_number(height) + " m");
  const double steepness = height / law.wavelength(height, ship.length());
  if (!(steepness < ship::kBreakingSteepness))
    throw cont::InputError(
        "--heights", format_number(height),
        "gives H/lambda = " + format_number(steepness) + ", beyond the breaking limit 1/7");
}

// The wave passages in [t_from, end]: xi_G/lambda crossing an integer, state linear between
// output times.
std::vector<PassageSample> passages(const TimeSeries& s, double t_from, bool six_dof) {
  using ship::FourDof;
  std::vector<PassageSample> out;
  for (std::size_t i = 1; i < s.size(); ++i) {
    if (s.t[i] < t_from) continue;
    const double a = s.x[i - 1][FourDof::kPosition], b = s.x[i][FourDof::kPosition];
    const double k = a < b ? std::floor(b) : std::ceil(b);  // the integer crossed, if any
    if (!((a < k && k <= b) || (b <= k && k < a))) continue;
    const double w = (k - a) / (b - a);
    const auto lerp = [&](int j) { return s.x[i - 1][j] + w * (s.x[i][j] - s.x[i - 1][j]); };
    PassageSample p;
    p.t = s.t[i - 1] + w * (s.t[i] - s.t[i - 1]);
    p.roll = lerp(FourDof::kRoll);
    p.pitch = six_dof ? lerp(ship::SixDof::kPitch) : kNaN;
    p.heave = six_dof ? lerp(ship::SixDof::kHeave) : kNaN;
    if (p.t >= t_from) out.push_back(p);
  }
  return out;
}

}  // namespace

double HeightWaveLaw::period(double height) const {
  return period_law ? period_offset + period_slope * (height - reference_height) : kNaN;
}

double HeightWaveLaw::wavelength(double height, double length) const {
  return period_law ? deep_water_wavelength(period(height)) : lambda_over_l * length;
}

double deep_water_wavelength(double period) {
  return ship::kGravity * period * period / (2.0 * ship::kPi);
}

int poincare_period(const std::vector<double>& rolls, double tol, int max_period) {
  const int n = static_cast<int>(rolls.size());
  for (int k = 1; k <= max_period && 2 * k <= n; ++k) {
    bool periodic = true;
    for (int i = 0; i + k < n && periodic; ++i) periodic = std::abs(rolls[i + k] - rolls[i]) <= tol;
    if (periodic) return k;
  }
  return 0;
}

int distinct_values(std::vector<double> values, double tol) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  // A cluster spans at most tol from its smallest value (no chaining of a slow drift).
  int clusters = 1;
  double start = values.front();
  for (double v : values)
    if (v - start > tol) {
      ++clusters;
      start = v;
    }
  return clusters;
}

HeightCase run_height(const ship::Ship& ship, double height, const HeightWaveLaw& law,
                      const HeightSweepSettings& settings) {
  using ship::FourDof;
  check_height(ship, height, law);
  HeightCase c;
  c.height = height;
  c.period = law.period(height);
  const double lambda = law.wavelength(height, ship.length());
  c.lambda_over_l = lambda / ship.length();
  c.steepness = height / lambda;

  ship::FourDofOptions options = settings.options;
  options.lambda_over_l = c.lambda_over_l;
  options.rudder_limit = ship::RudderLimit::Clamp;  // simulate_four_dof's exact clamp
  if (options.restoring == ship::Restoring::OnTheWave) options.restoring_steepness = c.steepness;
  const bool six_dof = settings.model == HeightSweepModel::SixDof;
  std::unique_ptr<FourDof> four;
  std::unique_ptr<ship::SixDof> six;
  try {
    if (six_dof) {
      ship::SixDofOptions six_options;
      six_options.manoeuvring = options;
      six = std::make_unique<ship::SixDof>(ship, six_options);
    } else {
      four = std::make_unique<FourDof>(ship, options);
    }
  } catch (const cont::NumericalError& e) {
    // E.g. GZ on a steep wave at a heel where the hull cannot float: this height only fails.
    c.outcome = "failed";
    c.failure = e.what();
    return c;
  }
  const FourDof& model = six ? six->manoeuvring() : *four;
  const cont::VectorField& field = six ? static_cast<const cont::VectorField&>(*six) : *four;

  cont::Vec p = model.parameters().defaults();
  p[FourDof::kFn] = settings.fn;
  p[FourDof::kCourse] = settings.course;
  p[FourDof::kSteepness] = c.steepness;
  // Near upright on course at the nominal speed, G on a crest, heeled by the perturbation.
  cont::Vec x0 = cont::Vec::Zero(model.dim());
  x0[FourDof::kPosition] = 0.5;
  x0[FourDof::kSurge] = settings.fn * std::sqrt(ship::kGravity * ship.length());
  x0[FourDof::kHeading] = settings.course;
  x0[FourDof::kRoll] = settings.roll_perturbation;
  if (six) x0 = six->state_from(x0);  // heave and trim at their calm-water values

  FourDofRunSettings run = settings.run;
  run.t_end = settings.transient + settings.window;
  const FourDofRun r = simulate_four_dof(field, model, p, x0, run);
  c.failure = r.series.failure;
  c.capsize_time = r.capsize_time;
  c.broaching_time = r.broaching_time;
  for (const cont::Vec& x : r.series.x)
    c.max_roll = std::max(c.max_roll, std::abs(x[FourDof::kRoll]));

  c.samples = passages(r.series, settings.transient, six_dof);
  std::vector<double> rolls;
  double largest = 0.0;
  for (const PassageSample& s : c.samples) {
    rolls.push_back(s.roll);
    largest = std::max(largest, std::abs(s.roll));
  }
  c.tolerance = std::max(settings.tolerance, settings.relative_tolerance * largest);
  c.distinct_rolls = distinct_values(rolls, c.tolerance);
  if (r.outcome == FourDofOutcome::Capsize) {
    c.outcome = "capsize";
  } else if (!c.failure.empty()) {
    c.outcome = "failed";
  } else if (static_cast<int>(c.samples.size()) < settings.min_passages) {
    c.outcome = "slow-encounter";
  } else {
    c.periodicity = poincare_period(rolls, c.tolerance, settings.max_period);
    c.outcome = c.periodicity > 0 ? std::to_string(c.periodicity) + "-periodic" : "irregular";
  }
  return c;
}

HeightSweep height_sweep(const ship::Ship& ship, const std::vector<double>& heights,
                         const HeightWaveLaw& law, const HeightSweepSettings& settings,
                         const std::map<std::size_t, HeightCase>& completed,
                         const std::function<void(std::size_t, const HeightCase&)>& finished) {
  for (double h : heights) check_height(ship, h, law);  // fail before any run
  HeightSweep sweep;
  sweep.cases.resize(heights.size());
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < heights.size(); ++i) {
    const auto done = completed.find(i);
    if (done != completed.end())
      sweep.cases[i] = done->second;
    else
      todo.push_back(i);
  }
  parallel_for(todo.size(), settings.threads, [&](std::size_t k) {
    const std::size_t i = todo[k];
    sweep.cases[i] = run_height(ship, heights[i], law, settings);
    if (finished) finished(i, sweep.cases[i]);
  });
  std::vector<std::size_t> order(heights.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](auto a, auto b) { return heights[a] < heights[b]; });
  for (std::size_t i : order)
    if (sweep.cases[i].outcome == "capsize") {
      sweep.capsize_height = heights[i];
      break;
    } else {
      sweep.survived_height = heights[i];
    }
  if (!sweep.capsize_height) sweep.survived_height.reset();
  return sweep;
}

}  // namespace analyses
