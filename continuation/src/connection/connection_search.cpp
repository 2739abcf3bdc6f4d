#include "cont/connection/connection_search.hpp"

#include <cmath>

#include "cont/core/errors.hpp"

namespace cont {

ManifoldGap manifold_gap(const VectorField& field, const Vec& p, const ConnectionSearch& search,
                         Vec* source_guess, Vec* target_guess) {
  if (!search.fates) throw InputError("connection search", "fates", "no fate builder given");
  ManifoldGap out;
  out.parameters = p;
  const Vec guess0 = search.source_guess_at                 ? search.source_guess_at(p)
                     : source_guess && source_guess->size() ? *source_guess
                                                            : search.source_guess;
  out.source = locate_saddle(field, guess0, p, search.newton);
  if (source_guess) *source_guess = out.source.x;
  if (search.shift.size()) {
    out.target = out.source;
    out.target.x = out.source.x + search.shift;
  } else {
    const Vec& guess1 = target_guess && target_guess->size() ? *target_guess : search.target_guess;
    out.target = locate_saddle(field, guess1, p, search.newton);
    if (target_guess) *target_guess = out.target.x;
  }
  if (!out.target.unstable)
    throw NumericalError("connection search",
                         "the target equilibrium has no one-dimensional unstable manifold");
  const ManifoldFates fates = search.fates(out.source, out.target, p);
  out.target_event = fates.target_event;
  ManifoldSettings settings = search.manifold;
  settings.events = fates.events;
  settings.section = fates.section;
  settings.branches = search.branch;
  out.manifold = grow_manifold(field, out.source, settings);
  const ManifoldBranch& b = out.manifold.branches.front();

  GapSample& s = out.sample;
  s.parameter = p[search.parameter];
  s.side = b.side;
  s.outcome = b.fate_name;
  const double mu = out.target.unstable->eigenvalue;
  s.gap = s.side;
  for (const auto& passage : b.passages)
    if (passage.event == fates.target_event) {
      out.passage = passage;
      const double duration =
          passage.complete() ? passage.duration() : std::abs(b.end.t - passage.t_in);
      s.gap = s.side * std::exp(-mu * duration);
      break;
    }
  return out;
}

ConnectionBracket bracket_connection(const VectorField& field, const Vec& p,
                                     const ConnectionSearch& search, double lo, double hi,
                                     const BracketSettings& settings) {
  Vec source_guess = search.source_guess, target_guess = search.target_guess;
  std::optional<ManifoldGap> last_plus, last_minus;
  auto gap = [&](double q) {
    Vec pq = p;
    pq[search.parameter] = q;
    ManifoldGap g = manifold_gap(field, pq, search, &source_guess, &target_guess);
    GapSample s = g.sample;
    if (s.side > 0)
      last_plus = std::move(g);
    else if (s.side < 0)
      last_minus = std::move(g);
    return s;
  };
  ConnectionBracket out;
  out.bracket = bracket_threshold(gap, lo, hi, settings);
  // The last sample of each side is at the final bracket's ends (every new sample replaces the
  // end of its side).
  const bool plus_at_lo = out.bracket.at_lo.side > 0;
  if (!last_plus) last_plus = last_minus;  // an exact hit: both ends are that sample
  if (!last_minus) last_minus = last_plus;
  out.lo = plus_at_lo ? *last_plus : *last_minus;
  out.hi = plus_at_lo ? *last_minus : *last_plus;
  return out;
}

}  // namespace cont
