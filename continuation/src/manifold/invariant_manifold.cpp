#include "cont/manifold/invariant_manifold.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "cont/core/errors.hpp"

namespace cont {

namespace {

// The growth system in the time tau = sigma t (sigma = -1 for stable manifolds):
//   x' = sigma f(x),   s' = |f(x)|_s,
// so s is the scaled arclength from the seed. Its Jacobian row ds'/dx = f^T D f_x / |f|_s,
// D = diag(scale^-2); at f = 0 (never reached: growth stops in a neighbourhood of equilibria)
// it is set to zero.
class GrowthField final : public VectorField {
 public:
  GrowthField(const VectorField& field, double sigma, Vec scale)
      : field_(field), sigma_(sigma), weight_(scale.array().square().inverse().matrix()) {}
  std::string name() const override { return field_.name() + " (manifold growth)"; }
  int dim() const override { return field_.dim() + 1; }
  const Parameters& parameters() const override { return field_.parameters(); }

  void rhs(double t, const Vec& y, const Vec& p, Vec& f) const override {
    const int n = field_.dim();
    Vec fx(n);
    field_.rhs(sigma_ * t, y.head(n), p, fx);
    f.resize(n + 1);
    f.head(n) = sigma_ * fx;
    f[n] = std::sqrt(fx.dot(weight_.cwiseProduct(fx)));
  }

  void jacobian(double t, const Vec& y, const Vec& p, Mat& J, Mat* Jp) const override {
    const int n = field_.dim();
    Vec f(n);
    Mat fx, fp;
    field_.rhs(sigma_ * t, y.head(n), p, f);
    field_.jacobian(sigma_ * t, y.head(n), p, fx, Jp ? &fp : nullptr);
    const double speed = std::sqrt(f.dot(weight_.cwiseProduct(f)));
    const Vec wf = weight_.cwiseProduct(f);
    J = Mat::Zero(n + 1, n + 1);
    J.topLeftCorner(n, n) = sigma_ * fx;
    if (speed > 0) J.block(n, 0, 1, n) = (fx.transpose() * wf).transpose() / speed;
    if (Jp) {
      Jp->setZero(n + 1, fp.cols());
      Jp->topRows(n) = sigma_ * fp;
      if (speed > 0) Jp->row(n) = (fp.transpose() * wf).transpose() / speed;
    }
  }

 private:
  const VectorField& field_;
  double sigma_;
  Vec weight_;
};

void check_settings(const ManifoldSettings& s, int n) {
  const char* src = "manifold settings";
  if (s.scale.size() != 0 && s.scale.size() != n)
    throw InputError(src, "scale", "needs one entry per state component");
  if (s.scale.size() && !(s.scale.array() > 0).all())
    throw InputError(src, "scale", "entries must be > 0");
  if (s.branches < -1 || s.branches > 1) throw InputError(src, "branches", "must be -1, 0 or +1");
  if (!(s.seed_tolerance > 0)) throw InputError(src, "seed_tolerance", "must be > 0");
  if (!(s.min_seed_distance > 0) || !(s.max_seed_distance >= s.min_seed_distance))
    throw InputError(src, "seed distance", "need 0 < min_seed_distance <= max_seed_distance");
  if (!(s.max_arclength > 0)) throw InputError(src, "max_arclength", "must be > 0");
  if (!(s.max_time > 0) || !std::isfinite(s.max_time))
    throw InputError(src, "max_time", "must be finite and > 0");
  if (!(s.output_spacing >= 0)) throw InputError(src, "output_spacing", "must be >= 0");
  for (const auto& e : s.events)
    if (!e.g) throw InputError(src, "events", "event '" + e.name + "' has no function");
  if (s.section && !s.section->g) throw InputError(src, "section", "has no function");
}

// Resamples the points of one run at arclengths s_next, s_next + ds, ... on its dense output
// (the arclength is the last state component, increasing along the run).
void resample(const DenseOutput& dense, double sigma, double t_offset, double ds, double& s_next,
              std::vector<ManifoldPoint>& out) {
  const int n = dense.dim() - 1;
  for (const auto& piece : dense.pieces()) {
    auto s_of = [&](double tau) { return dense(tau)[n]; };
    const double a = piece.t_from, b = piece.t_to;
    const double sb = s_of(b);
    while (s_next <= sb) {
      double lo = a, hi = b;
      // s is monotone on the piece: bisection to rounding (the piece is short).
      for (int it = 0; it < 60 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
        const double mid = 0.5 * (lo + hi);
        (s_of(mid) < s_next ? lo : hi) = mid;
      }
      const double tau = 0.5 * (lo + hi);
      const Vec y = dense(tau);
      out.push_back({s_next, sigma * (tau + t_offset), y.head(n)});
      s_next += ds;
    }
  }
}

ManifoldBranch grow_branch(const VectorField& field, const Manifold& w, int orientation,
                           const ManifoldSettings& settings, const Vec& scale) {
  const int n = field.dim();
  const double sigma = settings.kind == ManifoldKind::Stable ? -1.0 : 1.0;
  const GrowthField growth(field, sigma, scale);
  const Integrator integrator(growth, w.saddle.p, settings.integrator);
  const auto periodic = field.periodic_coordinates();

  ManifoldBranch branch;
  branch.orientation = orientation;
  const Vec seed = w.saddle.x + (orientation * w.seed_distance) * w.direction.right;
  branch.points.push_back({0.0, -sigma * std::numeric_limits<double>::infinity(), w.saddle.x});
  const bool resampled = settings.output_spacing > 0;
  double s_next = settings.output_spacing;
  if (resampled) {
    // The seed segment is straight: its uniform samples are exact up to the seed error.
    for (; s_next < w.seed_distance; s_next += settings.output_spacing)
      branch.points.push_back({s_next, -sigma * std::numeric_limits<double>::infinity(),
                               w.saddle.x + (orientation * s_next) * w.direction.right});
  }
  branch.points.push_back({w.seed_distance, 0.0, seed});

  // Events: the fate events, then the arclength limit, then the section.
  IntegrationRequest request;
  request.record_steps = !resampled;
  request.dense_output = resampled;
  for (const auto& e : settings.events)
    request.events.push_back({e.name, [g = e.g, n](double, const Vec& y) { return g(y.head(n)); },
                              e.direction, e.terminal});
  const int arclength_event = static_cast<int>(request.events.size());
  if (std::isfinite(settings.max_arclength))
    request.events.push_back(
        {"arclength limit",
         [s_max = settings.max_arclength, n](double, const Vec& y) { return y[n] - s_max; },
         EventDirection::Rising, true});
  const int section_event = static_cast<int>(request.events.size());
  if (settings.section) {
    const auto& sec = *settings.section;
    request.events.push_back({sec.name,
                              [g = sec.g, n](double, const Vec& y) { return g(y.head(n)); },
                              sec.direction, true});
  }

  Vec y(n + 1);
  y.head(n) = seed;
  y[n] = w.seed_distance;
  double tau = 0.0;
  std::map<int, std::size_t> open;  // event index -> open passage
  double last_return = kNaN, previous_return = kNaN;
  auto point_of = [&](double t, const Vec& state) {
    return ManifoldPoint{state[n], sigma * t, state.head(n)};
  };
  auto accumulate = [&](const IntegratorStatistics& st) {
    branch.statistics.steps += st.steps;
    branch.statistics.rhs_evaluations += st.rhs_evaluations;
    branch.statistics.jacobian_evaluations += st.jacobian_evaluations;
    branch.statistics.error_test_failures += st.error_test_failures;
    branch.statistics.event_function_evaluations += st.event_function_evaluations;
    branch.statistics.last_step = st.last_step;
    branch.statistics.last_order = st.last_order;
  };
  auto finish = [&](ManifoldFate fate, std::string name, int event, int side,
                    const ManifoldPoint& end) {
    branch.fate = fate;
    branch.fate_name = std::move(name);
    branch.fate_event = event;
    branch.side = side;
    branch.end = end;
    if (branch.points.empty() || branch.points.back().t != end.t) branch.points.push_back(end);
  };

  for (;;) {
    Trajectory run;
    bool failed = false;
    try {
      run = integrator.run(tau, y, settings.max_time, request);
    } catch (const IntegrationError& e) {
      run = e.partial();
      failed = true;
      branch.message = e.what();
    }
    accumulate(run.statistics);
    if (resampled && run.dense)
      resample(*run.dense, sigma, 0.0, settings.output_spacing, s_next, branch.points);
    else
      for (std::size_t i = 1; i < run.steps.size(); ++i)
        branch.points.push_back(point_of(run.steps[i].t, run.steps[i].x));

    for (const auto& ev : run.events) {
      if (ev.index >= static_cast<int>(settings.events.size())) continue;
      const auto& spec = settings.events[static_cast<std::size_t>(ev.index)];
      if (spec.terminal) continue;
      const bool entering =
          spec.direction != EventDirection::Both || ev.crossing == EventDirection::Falling;
      if (entering) {
        FatePassage passage;
        passage.event = ev.index;
        passage.name = spec.name;
        passage.t_in = sigma * ev.t;
        passage.x_in = ev.x.head(n);
        branch.passages.push_back(std::move(passage));
        if (spec.direction == EventDirection::Both) open[ev.index] = branch.passages.size() - 1;
      } else if (auto it = open.find(ev.index); it != open.end()) {
        FatePassage& passage = branch.passages[it->second];
        passage.t_out = sigma * ev.t;
        passage.x_out = ev.x.head(n);
        open.erase(it);
      }
    }

    const ManifoldPoint end = point_of(run.final_point.t, run.final_point.x);
    if (failed) {
      finish(ManifoldFate::IntegrationFailed, "integration failed", -1, 0, end);
      return branch;
    }
    if (!run.stopped_by_event()) {
      finish(ManifoldFate::TimeLimit, "time limit", -1, 0, end);
      return branch;
    }
    const IntegrationEvent& stop = run.events[static_cast<std::size_t>(*run.terminal_event)];
    if (stop.index < static_cast<int>(settings.events.size())) {
      const auto& spec = settings.events[static_cast<std::size_t>(stop.index)];
      finish(spec.fate, spec.name, stop.index, spec.side, end);
      return branch;
    }
    if (stop.index == arclength_event && std::isfinite(settings.max_arclength)) {
      finish(ManifoldFate::ArclengthLimit, "arclength limit", -1, 0, end);
      return branch;
    }
    // A return to the section: test the return map, then go on from the crossing.
    (void)section_event;
    const auto& sec = *settings.section;
    branch.section_crossings.push_back(end);
    const auto& crossings = branch.section_crossings;
    if (crossings.size() >= 2) {
      previous_return = last_return;
      last_return =
          scaled_distance(crossings.back().x, crossings[crossings.size() - 2].x, scale, periodic);
      if (last_return == 0.0) {
        finish(ManifoldFate::ApproachedPeriodicOrbit, sec.name, -1, sec.side, end);
        return branch;
      }
      if (previous_return == previous_return && previous_return > 0) {
        const double q = last_return / previous_return;
        if (q < 1.0 && q * last_return / (1.0 - q) < sec.tolerance) {
          finish(ManifoldFate::ApproachedPeriodicOrbit, sec.name, -1, sec.side, end);
          return branch;
        }
      }
    }
    if (static_cast<int>(crossings.size()) >= sec.max_crossings) {
      finish(ManifoldFate::TimeLimit, "section crossing budget", -1, 0, end);
      return branch;
    }
    tau = run.final_point.t;
    y = run.final_point.x;
  }
}

}  // namespace

IntegratorSettings ManifoldSettings::default_integrator() {
  IntegratorSettings s;
  s.method = IntegrationMethod::Adams;
  s.rtol = 1e-11;
  s.atol = 1e-13;
  return s;
}

Manifold grow_manifold(const VectorField& field, const Saddle& saddle,
                       const ManifoldSettings& settings) {
  const int n = field.dim();
  check_settings(settings, n);
  const Vec scale = settings.scale.size() ? settings.scale : Vec::Ones(n);
  const bool stable = settings.kind == ManifoldKind::Stable;
  const auto& direction = stable ? saddle.stable : saddle.unstable;
  if (!direction)
    throw NumericalError("manifold", std::string("the equilibrium has no one-dimensional ") +
                                         (stable ? "stable" : "unstable") + " manifold (" +
                                         std::to_string(saddle.unstable_dimension) + " unstable, " +
                                         std::to_string(saddle.stable_dimension) +
                                         " stable eigenvalues, or the eigenvalue is complex)");
  Manifold w;
  w.saddle = saddle;
  w.kind = settings.kind;
  w.direction = *direction;
  const double norm = w.direction.right.cwiseQuotient(scale).norm();
  w.direction.right /= norm;
  w.direction.left *= norm;
  if (settings.orientation.size() == n && w.direction.right.dot(settings.orientation) < 0) {
    w.direction.right = -w.direction.right;
    w.direction.left = -w.direction.left;
  }
  w.second_order_term = manifold_second_order_term(field, saddle.x, saddle.p, w.direction);
  w.seed_distance = manifold_seed_distance(w.second_order_term, scale, settings.seed_tolerance,
                                           settings.min_seed_distance, settings.max_seed_distance,
                                           &w.seed_error_estimate);
  for (int orientation : {+1, -1})
    if (settings.branches == 0 || settings.branches == orientation)
      w.branches.push_back(grow_branch(field, w, orientation, settings, scale));
  return w;
}

Vec point_at_arclength(const ManifoldBranch& branch, double s) {
  const auto& pts = branch.points;
  if (pts.empty()) throw InputError("manifold", "branch", "has no points");
  if (s <= pts.front().arclength) return pts.front().x;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (pts[i].arclength >= s) {
      const double a = pts[i - 1].arclength, b = pts[i].arclength;
      const double w = b > a ? (s - a) / (b - a) : 1.0;
      return (1 - w) * pts[i - 1].x + w * pts[i].x;
    }
  return pts.back().x;
}

}  // namespace cont
