#include "cont/periodic/shooting_problem.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "cont/core/errors.hpp"
#include "cont/core/finite_difference.hpp"
#include "cont/integrate/integrator.hpp"

namespace cont {

namespace {

constexpr const char* kShootingSource = "multiple shooting";

}  // namespace

IntegratorSettings default_shooting_integrator() {
  IntegratorSettings s;
  s.rtol = 1e-11;
  s.atol = 1e-12;
  return s;
}

MultipleShootingProblem::MultipleShootingProblem(const VectorField& field,
                                                 const PeriodicOrbit& reference,
                                                 std::vector<int> free_parameters, int subharmonic,
                                                 ShootingSettings settings)
    : field_(field),
      reference_(reference),
      free_(std::move(free_parameters)),
      subharmonic_(subharmonic),
      settings_(std::move(settings)),
      n_(field.dim()) {
  if (reference_.dim() != n_)
    throw InputError(kShootingSource, "reference",
                     "orbit has " + std::to_string(reference_.dim()) + " components, the model '" +
                         field.name() + "' has " + std::to_string(n_));
  if (reference_.parameters.size() != field.parameters().size())
    throw InputError(kShootingSource, "reference.parameters",
                     "has " + std::to_string(reference_.parameters.size()) + " entries, expected " +
                         std::to_string(field.parameters().size()));
  if (reference_.shift.size() == 0) reference_.shift = Vec::Zero(n_);
  if (reference_.shift.size() != n_)
    throw InputError(kShootingSource, "reference.shift", "wrong size");
  for (int q : free_)
    if (q < 0 || q >= field.parameters().size())
      throw InputError(
          kShootingSource, "free_parameters",
          "index " + std::to_string(q) + " is not a parameter of '" + field.name() + "'");
  if (subharmonic_ < 1) throw InputError(kShootingSource, "subharmonic", "must be >= 1");
  autonomous_ = !field.forcing_period(reference_.parameters).has_value();
  if (settings_.nodes.size() == 0) {
    if (settings_.segments < 1) throw InputError(kShootingSource, "segments", "must be >= 1");
    nodes_ = Vec::LinSpaced(settings_.segments + 1, 0.0, 1.0);
  } else {
    nodes_ = settings_.nodes;
    bool ok = nodes_.size() >= 2 && nodes_[0] == 0.0 && nodes_[nodes_.size() - 1] == 1.0;
    for (Eigen::Index k = 1; ok && k < nodes_.size(); ++k) ok = nodes_[k] > nodes_[k - 1];
    if (!ok)
      throw InputError(kShootingSource, "nodes",
                       "must increase strictly from 0 to 1 (K + 1 entries)");
  }
  settings_.integrator.validate(n_);

  const int K = segments();
  metric_ = Vec::Zero(num_unknowns());
  for (int k = 0; k < K; ++k) metric_.segment(k * n_, n_).array() = nodes_[k + 1] - nodes_[k];
  int next = state_unknowns();
  if (autonomous_) metric_[next++] = kPeriodArclengthWeight;
  for (std::size_t q = 0; q < free_.size(); ++q) metric_[next++] = 1.0;
  accept(pack(reference_));
}

int MultipleShootingProblem::num_unknowns() const {
  return state_unknowns() + (autonomous_ ? 1 : 0) + static_cast<int>(free_.size());
}

int MultipleShootingProblem::num_equations() const {
  return state_unknowns() + (autonomous_ ? 1 : 0);
}

double MultipleShootingProblem::forcing_period(const Vec& p) const {
  return subharmonic_ * field_.forcing_period(p).value();
}

double MultipleShootingProblem::period(const Vec& u) const {
  return autonomous_ ? u[state_unknowns()] : forcing_period(parameters(u));
}

Vec MultipleShootingProblem::parameters(const Vec& u) const {
  Vec p = reference_.parameters;
  const int offset = state_unknowns() + (autonomous_ ? 1 : 0);
  for (std::size_t q = 0; q < free_.size(); ++q) p[free_[q]] = u[offset + static_cast<int>(q)];
  return p;
}

Mat MultipleShootingProblem::segment_starts(const Vec& u) const {
  return Eigen::Map<const Mat>(u.data(), n_, segments());
}

Vec MultipleShootingProblem::pack(const PeriodicOrbit& orbit) const {
  Vec u(num_unknowns());
  for (int k = 0; k < segments(); ++k) u.segment(k * n_, n_) = orbit(nodes_[k]);
  int next = state_unknowns();
  if (autonomous_) u[next++] = orbit.period;
  for (int q : free_) u[next++] = orbit.parameters[q];
  return u;
}

void MultipleShootingProblem::accept(const Vec& u) {
  x_ref_ = u.head(n_);
  if (!autonomous_) return;
  // The phase row is the unit normal of the section: scaled like the matching rows whatever the
  // speed |f| (small orbits near a Hopf point have |f| ~ amplitude).
  f_ref_ = field_(0.0, x_ref_, parameters(u));
  const double speed = f_ref_.norm();
  if (speed > 0.0) f_ref_ /= speed;
}

Vec MultipleShootingProblem::dT_dp(const Vec& p) const {
  // Forced systems only: T = m * forcing_period(p), by central differences of the formula.
  Vec d = Vec::Zero(static_cast<Eigen::Index>(free_.size()));
  if (autonomous_) return d;
  for (std::size_t q = 0; q < free_.size(); ++q) {
    Vec pp = p, pm = p;
    const double h = central_difference_step(p[free_[q]]);
    pp[free_[q]] += h;
    pm[free_[q]] -= h;
    d[static_cast<Eigen::Index>(q)] = (forcing_period(pp) - forcing_period(pm)) / (2 * h);
  }
  return d;
}

bool MultipleShootingProblem::segment_ends(const Vec& u, Mat& ends) const {
  if (!u.allFinite()) return false;
  const double T = period(u);
  const Vec p = parameters(u);
  if (!(T > 0.0) || !p.allFinite()) return false;
  const Integrator integrator(field_, p, settings_.integrator);
  ends.resize(n_, segments());
  try {
    for (int k = 0; k < segments(); ++k) {
      const double t0 = T * nodes_[k];
      ends.col(k) = integrator.run(t0, u.segment(k * n_, n_), T * nodes_[k + 1]).final_point.x;
    }
  } catch (const NumericalError&) {
    return false;  // the flow blew up or CVODES gave up: not a point of the problem's domain
  }
  return ends.allFinite();
}

std::vector<SegmentFlow> MultipleShootingProblem::compute_flows(const Vec& u) const {
  const double T = period(u);
  const Vec p = parameters(u);
  if (!u.allFinite() || !(T > 0.0))
    throw NumericalError(kShootingSource,
                         "sensitivities requested at a point with non-finite unknowns "
                         "or a non-positive period T = " +
                             std::to_string(T));
  const Integrator integrator(field_, p, settings_.integrator);
  const Vec dTdp = dT_dp(p);
  std::vector<SegmentFlow> flows(static_cast<std::size_t>(segments()));
  for (int k = 0; k < segments(); ++k) {
    const double t0 = T * nodes_[k], t1 = T * nodes_[k + 1];
    const Vec xk = u.segment(k * n_, n_);
    FlowDerivatives d = integrator.flow(t0, xk, t1 - t0, free_);
    SegmentFlow& s = flows[static_cast<std::size_t>(k)];
    s.end = std::move(d.x);
    s.monodromy = std::move(d.dx_dx0);
    if (autonomous_) {
      s.dT = (nodes_[k + 1] - nodes_[k]) * d.f;
      s.dp = std::move(d.dx_dp);
    } else {
      s.dT = nodes_[k + 1] * d.f - nodes_[k] * (s.monodromy * field_(t0, xk, p));
      s.dp = d.dx_dp + s.dT * dTdp.transpose();
    }
  }
  return flows;
}

std::vector<SegmentFlow> MultipleShootingProblem::segment_flows(const Vec& u) const {
  {
    std::lock_guard<std::mutex> lock(cache_->mutex);
    if (cache_->u.size() == u.size() && cache_->u == u) return cache_->flows;
  }
  std::vector<SegmentFlow> flows = compute_flows(u);
  std::lock_guard<std::mutex> lock(cache_->mutex);
  cache_->u = u;
  cache_->flows = flows;
  return flows;
}

void MultipleShootingProblem::residual(const Vec& u, Vec& r) const {
  const int K = segments();
  r.resize(num_equations());
  Mat ends;
  if (!segment_ends(u, ends)) {
    r.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  for (int k = 0; k < K; ++k) {
    const int next = (k + 1) % K;
    r.segment(k * n_, n_) = ends.col(k) - u.segment(next * n_, n_);
  }
  r.segment((K - 1) * n_, n_) -= reference_.shift;
  if (autonomous_) r[K * n_] = (u.head(n_) - x_ref_).dot(f_ref_);
}

void MultipleShootingProblem::sparse_jacobian(const Vec& u, SpMat& J) const {
  const int K = segments();
  const int nfree = static_cast<int>(free_.size());
  const int t_col = state_unknowns();
  const int p_col = t_col + (autonomous_ ? 1 : 0);
  const std::vector<SegmentFlow> flows = segment_flows(u);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(K * n_ * (2 * n_ + 1 + nfree) + n_));
  for (int k = 0; k < K; ++k) {
    const SegmentFlow& s = flows[static_cast<std::size_t>(k)];
    const int row = k * n_, next = ((k + 1) % K) * n_;
    for (int c = 0; c < n_; ++c)
      for (int i = 0; i < n_; ++i) entries.emplace_back(row + i, k * n_ + c, s.monodromy(i, c));
    for (int i = 0; i < n_; ++i) entries.emplace_back(row + i, next + i, -1.0);
    for (int i = 0; i < n_; ++i) {
      if (autonomous_) entries.emplace_back(row + i, t_col, s.dT[i]);
      for (int q = 0; q < nfree; ++q) entries.emplace_back(row + i, p_col + q, s.dp(i, q));
    }
  }
  if (autonomous_)
    for (int c = 0; c < n_; ++c) entries.emplace_back(K * n_, c, f_ref_[c]);
  J.resize(num_equations(), num_unknowns());
  J.setFromTriplets(entries.begin(), entries.end());  // K = 1: M_0 - I summed on one block
}

void MultipleShootingProblem::jacobian(const Vec& u, Mat& J) const {
  SpMat S;
  sparse_jacobian(u, S);
  J = Mat(S);
}

double MultipleShootingProblem::residual_scale(const Vec& u) const {
  return u.head(state_unknowns()).lpNorm<Eigen::Infinity>();
}

PeriodicOrbit MultipleShootingProblem::unpack(const Vec& u) const {
  const double T = period(u);
  const Vec p = parameters(u);
  PeriodicOrbit o;
  o.mesh = reference_.mesh;
  o.period = T;
  o.parameters = p;
  o.shift = reference_.shift;
  o.values.resize(n_, o.mesh.points());
  const Integrator integrator(field_, p, settings_.integrator);
  const int K = segments(), points = o.mesh.points();
  int point = 0;
  for (int k = 0; k < K && point < points; ++k) {
    // Representation points with tau in [tau_k, tau_{k+1}) come from segment k.
    IntegrationRequest request;
    const double t0 = T * nodes_[k];
    std::vector<int> index;
    while (point < points - 1 && (k == K - 1 || o.mesh.time(point) < nodes_[k + 1])) {
      request.output_times.push_back(std::max(t0, T * o.mesh.time(point)));
      index.push_back(point++);
    }
    if (index.empty()) continue;
    const Trajectory run =
        integrator.run(t0, u.segment(k * n_, n_), request.output_times.back(), request);
    for (std::size_t i = 0; i < index.size(); ++i) o.values.col(index[i]) = run.outputs[i].x;
  }
  o.values.col(points - 1) = o.values.col(0) + o.shift;
  return o;
}

}  // namespace cont
