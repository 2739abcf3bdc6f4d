#pragma once
// Bracketing a connection: the signed gap of the unstable manifold of a source saddle with
// respect to a target saddle, from the manifold's fate (threshold_bracket.hpp).
//
// At a parameter value q the source saddle is located (Newton from the last one found), one
// branch of its unstable manifold is grown (invariant_manifold.hpp) with the fates the caller
// builds for that saddle, and the sample is
//
//   side = the side of the branch's fate (e.g. -1 captured by an equilibrium, +1 overtaken),
//   gap  = side exp(-mu (t_out - t_in)),
//
// t_in, t_out the entry into and exit from the neighbourhood of the target saddle (the passage
// of the target event), mu the target's unstable eigenvalue; gap = side if the branch does not
// pass through the neighbourhood. Near a connection at distance zeta from the target's stable
// manifold the passage takes (1/mu) ln(r/zeta) + O(1), so the gap is proportional to zeta: it
// varies linearly through the threshold, where it vanishes, and the regula falsi steps are
// effective. The sides are exact (up to the integration error), which certifies the bracket.

#include <functional>
#include <optional>
#include <vector>

#include "cont/connection/threshold_bracket.hpp"
#include "cont/manifold/invariant_manifold.hpp"

namespace cont {

/// The fates for one parameter value, built by the caller for the located source saddle and
/// target equilibrium; target_event indexes the non-terminal reached_saddle() event of the
/// target in `events`.
struct ManifoldFates {
  std::vector<FateEvent> events;
  std::optional<ReturnSection> section;
  int target_event = -1;
};

struct ConnectionSearch {
  int parameter = 0;  // the connection parameter (index into p)
  Vec source_guess;   // near the source saddle at the first value
  /// If set, the guess of the source saddle at each parameter vector (e.g. a closed form);
  /// otherwise Newton starts from the saddle found at the previous value.
  std::function<Vec(const Vec& p)> source_guess_at;
  /// target = source + shift (shifted or homoclinic connection); if empty, target_guess is
  /// Newton-corrected to a separate target saddle.
  Vec shift;
  Vec target_guess;
  int branch = +1;            // which branch of W^u: seeded along +v or -v
  ManifoldSettings manifold;  // scale, seed, integrator, limits, orientation (fates: below)
  std::function<ManifoldFates(const Saddle& source, const Saddle& target, const Vec& p)> fates;
  NewtonSettings newton;  // for locating the saddles
};

/// The manifold grown at one parameter value and its gap sample.
struct ManifoldGap {
  GapSample sample;
  Vec parameters;
  Saddle source, target;
  Manifold manifold;  // the one branch
  int target_event = -1;
  std::optional<FatePassage> passage;  // the first passage through the target's neighbourhood
};

/// Grows and classifies the manifold at p (the connection parameter as set in p).
/// source_guess / target_guess (updated to the located saddles) may be null.
ManifoldGap manifold_gap(const VectorField& field, const Vec& p, const ConnectionSearch& search,
                         Vec* source_guess = nullptr, Vec* target_guess = nullptr);

struct ConnectionBracket {
  ThresholdBracket bracket;
  ManifoldGap lo, hi;  // the manifolds at the two ends of the final bracket
};

/// Brackets the connection in the connection parameter between lo and hi (other parameters
/// as in p). Throws like bracket_threshold().
ConnectionBracket bracket_connection(const VectorField& field, const Vec& p,
                                     const ConnectionSearch& search, double lo, double hi,
                                     const BracketSettings& settings = {});

}  // namespace cont
