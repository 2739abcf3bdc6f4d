#pragma once
// Built-in textbook models (listed by `capsize models`): for users to try the engine, and for
// the validation tests that check it against closed forms.
//   cusp         x' = mu + lambda x - x^3                      folds mu = +-2 (lambda/3)^(3/2)
//   ab           AUTO demo `ab`, exothermic reaction (Doedel) folds and Hopf points in D for B
//   lorenz       Lorenz (sigma, rho, beta)                    pitchfork rho = 1, Hopf rho = 470/19
//   brusselator  x' = A - (B+1) x + x^2 y, y' = B x - x^2 y    Hopf at B = 1 + A^2
//   bratu        -u'' = lambda exp(u) on (0,1), u(0)=u(1)=0, N interior points  fold -> 3.5138307191
//   duffing      x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t)  period doubling
//   pendulum     x'' + a x' + sin x = g, x an angle        rotations for g > g_c(a) ~ 4a/pi

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "cont/core/vector_field.hpp"

namespace cont {

struct TestbedModel {
  std::string name;
  std::string description;         // one line
  std::string default_parameter;   // continued when the user names none
  bool sized = false;              // true if the model takes a size N (discretised models)
  int default_size = 0;
  std::function<std::unique_ptr<VectorField>(int size)> make;
  /// An equilibrium at the model's default parameters (the start of the demo branch).
  std::function<Vec(const VectorField& field, const Vec& p)> start_state;
};

const std::vector<TestbedModel>& testbed_models();
/// The model called `name`; throws InputError("model", name, "unknown model; known: ...").
const TestbedModel& find_testbed_model(std::string_view name);

}  // namespace cont
