#pragma once
// The worst case of broaching: within a range of autopilot courses and of wavelengths, the
// condition with the lowest broaching threshold Fn at a given steepness (issue 6 sec. 3), found
// by a derivative-free bounded optimiser of NLopt on the continuation-based threshold:
// BOBYQA (Powell 2009, quadratic models in a trust region) when both the course and the
// wavelength are free, COBYLA (Powell 1994) when one is. During the search each threshold is the
// continued connecting orbit's Fn (broaching_threshold without the certifying bracket: its BVP
// value is accurate to the continuation's truncation error, ~1e-7 in Fn); at the optimum the
// threshold is computed again and certified by the manifold's fates.
//
// The threshold is even in chi_c (the hull is symmetric), so a course range symmetric about 0
// has two mirror optima: give one side. A condition whose threshold cannot be computed counts as
// Fn = 1 (the search avoids it) and is recorded.

#include <vector>

#include "analyses/broaching/broaching_threshold.hpp"
#include "ship/models/four_dof.hpp"

namespace ship {
class Ship;
}

namespace analyses {

struct WorstCaseSettings {
  ship::FourDofOptions model;  // the forces of the models built (lambda_over_l set per case)
  double course_min = 0.0, course_max = 0.0;  // chi_c [rad] (equal: fixed)
  double lambda_min = 1.5, lambda_max = 1.5;  // lambda/L (equal: fixed)
  double relative_tolerance = 1e-4;           // on the variables, relative to their range
  int max_evaluations = 60;
  BroachingSettings broaching;
};

struct WorstCaseEvaluation {
  double course = 0.0, lambda_over_l = 0.0, fn_cr = 0.0;
  bool failed = false;
};

struct WorstCase {
  double course = 0.0, lambda_over_l = 0.0;
  BroachingThreshold threshold;  // at the optimum, certified
  std::vector<WorstCaseEvaluation> history;
  std::string optimiser;  // "BOBYQA", "COBYLA" or "none" (both fixed)
  std::string stop_reason;
};

/// Throws cont::InputError("worst case", ...) for empty or inverted ranges or a bad steepness,
/// and NumericalError if no evaluated condition has a threshold.
WorstCase worst_broaching_condition(const ship::Ship& ship, double steepness,
                                    const WorstCaseSettings& settings);

}  // namespace analyses
