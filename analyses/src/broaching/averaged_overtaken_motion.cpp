#include "analyses/broaching/averaged_overtaken_motion.hpp"

#include <cmath>

#include "cont/core/errors.hpp"
#include "ship/models/four_dof.hpp"

namespace analyses {

cont::AveragedRotation averaged_overtaken_motion(const ship::FourDof& model, double fn,
                                                 double course, double steepness,
                                                 const cont::AveragedRotationSettings& settings) {
  if (!(fn > 0.0)) throw cont::InputError("averaged overtaken motion", "fn", "must be > 0");
  cont::Vec p = model.parameters().defaults();
  p[ship::FourDof::kFn] = fn;
  p[ship::FourDof::kCourse] = course;
  p[ship::FourDof::kSteepness] = steepness;
  // Straight running at the calm-water speed (the nominal Fn's), G on a crest at phase 0.
  const double u0 = fn * std::sqrt(ship::kGravity * model.length());
  cont::Vec mean = cont::Vec::Zero(model.dim());
  mean[ship::FourDof::kPosition] = 0.5;
  mean[ship::FourDof::kSurge] = u0;
  mean[ship::FourDof::kHeading] = course;
  const double encounter = 2.0 * ship::kPi * (model.celerity() - u0 * std::cos(course)) /
                           model.wavelength();  // [rad/s], the waves overtake: xi_G falls
  if (!(encounter > 0.0))
    throw cont::InputError("averaged overtaken motion", "fn",
                           "the calm-water speed is not below the celerity along the course");
  return cont::averaged_rotation(model, p, mean, encounter, ship::FourDof::kPosition, -1, settings);
}

}  // namespace analyses
