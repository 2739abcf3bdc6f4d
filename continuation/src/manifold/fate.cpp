#include "cont/manifold/fate.hpp"

#include <cmath>

namespace cont {

namespace {}

std::string to_string(ManifoldFate fate) {
  switch (fate) {
    case ManifoldFate::ReachedSaddle:
      return "reached saddle";
    case ManifoldFate::ConvergedToEquilibrium:
      return "converged to equilibrium";
    case ManifoldFate::ApproachedPeriodicOrbit:
      return "approached periodic orbit";
    case ManifoldFate::CrossedBoundary:
      return "crossed boundary";
    case ManifoldFate::ArclengthLimit:
      return "arclength limit";
    case ManifoldFate::TimeLimit:
      return "time limit";
    case ManifoldFate::IntegrationFailed:
      return "integration failed";
  }
  return "unknown";
}

double scaled_distance(const Vec& x, const Vec& y, const Vec& scale,
                       const std::vector<PeriodicCoordinate>& periodic) {
  Vec d = x - y;
  for (const auto& c : periodic) {
    const double P = c.period;
    d[c.index] -= P * std::floor(d[c.index] / P + 0.5);
  }
  return d.cwiseQuotient(scale).norm();
}

FateEvent reached_saddle(std::string name, Vec saddle, double radius, Vec scale, bool terminal,
                         int side) {
  FateEvent e;
  e.fate = ManifoldFate::ReachedSaddle;
  e.name = std::move(name);
  e.g = [saddle = std::move(saddle), scale = std::move(scale), radius](const Vec& x) {
    return scaled_distance(x, saddle, scale) - radius;
  };
  e.direction = terminal ? EventDirection::Falling : EventDirection::Both;
  e.terminal = terminal;
  e.side = side;
  return e;
}

FateEvent converged_to_equilibrium(std::string name, Vec equilibrium, double radius, Vec scale,
                                   std::vector<PeriodicCoordinate> periodic, int side) {
  FateEvent e;
  e.fate = ManifoldFate::ConvergedToEquilibrium;
  e.name = std::move(name);
  e.g = [eq = std::move(equilibrium), scale = std::move(scale), periodic = std::move(periodic),
         radius](const Vec& x) { return scaled_distance(x, eq, scale, periodic) - radius; };
  e.direction = EventDirection::Falling;
  e.terminal = true;
  e.side = side;
  return e;
}

FateEvent crossed_boundary(std::string name, std::function<double(const Vec& x)> g, int side) {
  FateEvent e;
  e.fate = ManifoldFate::CrossedBoundary;
  e.name = std::move(name);
  e.g = std::move(g);
  e.direction = EventDirection::Rising;
  e.terminal = true;
  e.side = side;
  return e;
}

ReturnSection coordinate_section(int component, double value, EventDirection direction,
                                 const std::vector<PeriodicCoordinate>& periodic, double tolerance,
                                 int side) {
  ReturnSection s;
  s.direction = direction;
  s.tolerance = tolerance;
  s.side = side;
  double period = 0.0;
  for (const auto& c : periodic)
    if (c.index == component) period = c.period;
  if (period > 0.0) {
    // sin rises through zero exactly at value + k period and falls at value + (k + 1/2) period,
    // so the direction filter keeps one crossing per revolution.
    const bool up = direction != EventDirection::Falling;
    s.g = [component, value, period, up](const Vec& x) {
      const double g = std::sin(2.0 * kPi * (x[component] - value) / period);
      return up ? g : -g;
    };
    s.direction = EventDirection::Rising;
  } else {
    s.g = [component, value](const Vec& x) { return x[component] - value; };
  }
  return s;
}

}  // namespace cont
