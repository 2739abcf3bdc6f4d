#include "cont/testbed/testbed.hpp"

#include <algorithm>
#include <cmath>

#include "cont/core/errors.hpp"
#include "cont/testbed/models.hpp"

namespace cont {

namespace {
Vec zeros(int n) {
  return Vec::Zero(n);
}
}  // namespace

const std::vector<TestbedModel>& testbed_models() {
  static const std::vector<TestbedModel> models = [] {
    std::vector<TestbedModel> m;
    m.push_back({"cusp", "cusp normal form x' = mu + lambda x - x^3 (folds, cusp point)", "mu",
                 false, 0, [](int) { return std::make_unique<testbed::Cusp>(); },
                 [](const VectorField&, const Vec& p) {
                   // The real root of x^3 - lambda x - mu = 0 continued from the left branch.
                   Vec x(1);
                   x[0] = -std::cbrt(std::abs(p[0]) + 1.0) - std::sqrt(std::max(p[1], 0.0));
                   return x;
                 }});
    m.push_back({"stuart-landau", "Hopf normal form: orbits r = sqrt(mu), period 2 pi / omega",
                 "mu", false, 0, [](int) { return std::make_unique<testbed::StuartLandau>(); },
                 [](const VectorField&, const Vec&) { return zeros(2); }});
    m.push_back({"bautin", "generalised Hopf normal form: subcritical Hopf, fold of cycles", "mu",
                 false, 0, [](int) { return std::make_unique<testbed::Bautin>(); },
                 [](const VectorField&, const Vec&) { return zeros(2); }});
    m.push_back({"mathieu", "damped Mathieu-Duffing oscillator (periodically forced, period pi)",
                 "a", false, 0, [](int) { return std::make_unique<testbed::Mathieu>(); },
                 [](const VectorField&, const Vec&) { return zeros(2); }});
    m.push_back({"roessler", "Roessler system: Hopf, then a period-doubling cascade in c", "c",
                 false, 0, [](int) { return std::make_unique<testbed::Roessler>(); },
                 [](const VectorField&, const Vec& p) {
                   // The equilibrium near the origin: x = a z_e, y = -z_e with
                   // a z^2 - c z + b = 0, the small root.
                   const double a = p[0], b = p[1], c = p[2];
                   const double z = (c - std::sqrt(c * c - 4 * a * b)) / (2 * a);
                   Vec x(3);
                   x << a * z, -z, z;
                   return x;
                 }});
    m.push_back({"bogdanov-takens",
                 "Bogdanov-Takens normal form: fold and Hopf curves meeting at beta1 = beta2 = 0",
                 "beta1", false, 0, [](int) { return std::make_unique<testbed::BogdanovTakens>(); },
                 [](const VectorField&, const Vec& p) {
                   Vec x(2);  // x^2 = -beta1 on y = 0: the root with x > 0 (a saddle)
                   x << std::sqrt(std::max(-p[0], 0.0)), 0.0;
                   return x;
                 }});
    m.push_back({"ab", "exothermic reaction in a stirred tank (AUTO demo ab): folds, Hopf points",
                 "D", false, 0, [](int) { return std::make_unique<testbed::ExothermicReaction>(); },
                 [](const VectorField&, const Vec&) { return zeros(2); }});
    m.push_back({"lorenz", "Lorenz 1963: pitchfork at rho = 1, Hopf at rho = 470/19", "rho", false,
                 0, [](int) { return std::make_unique<testbed::Lorenz>(); },
                 [](const VectorField&, const Vec&) { return zeros(3); }});
    m.push_back({"brusselator", "Brusselator: Hopf at B = 1 + A^2", "B", false, 0,
                 [](int) { return std::make_unique<testbed::Brusselator>(); },
                 [](const VectorField&, const Vec& p) {
                   Vec x(2);
                   x << p[0], p[1] / p[0];
                   return x;
                 }});
    m.push_back({"bratu", "Bratu problem -u'' = lambda exp(u), N interior points (sparse): fold",
                 "lambda", true, 100, [](int n) { return std::make_unique<testbed::Bratu>(n); },
                 [](const VectorField& f, const Vec&) { return zeros(f.dim()); }});
    // Periodically forced and rotating systems (periodic orbits, shooting).
    m.push_back({"duffing",
                 "forced damped Duffing x'' + delta x' + alpha x + beta x^3 = gamma cos(omega t)",
                 "alpha", false, 0, [](int) { return std::make_unique<testbed::Duffing>(); },
                 [](const VectorField&, const Vec& p) {
                   Vec x(2);  // unforced (gamma = 0): the bottom of the right well
                   x << (p[1] < 0 ? std::sqrt(-p[1] / p[2]) : 0.0), 0.0;
                   return x;
                 }});
    m.push_back({"pendulum", "damped pendulum with torque x'' + a x' + sin x = g (x an angle)", "g",
                 false, 0, [](int) { return std::make_unique<testbed::Pendulum>(); },
                 [](const VectorField&, const Vec& p) {
                   Vec x(2);  // the stable equilibrium sin x = g (|g| < 1)
                   x << std::asin(std::clamp(p[1], -1.0, 1.0)), 0.0;
                   return x;
                 }});
    return m;
  }();
  return models;
}

const TestbedModel& find_testbed_model(std::string_view name) {
  for (const auto& m : testbed_models())
    if (m.name == name) return m;
  std::string known;
  for (const auto& m : testbed_models()) known += (known.empty() ? "" : ", ") + m.name;
  throw InputError("model", std::string(name), "unknown model; known: " + known);
}

}  // namespace cont
