// Test support for the suites that run flows: constant profiles, a walled
// channel and the exact start-up Couette series.
#pragma once

#include <cmath>
#include <numbers>

#include "case/case_config.hpp"

namespace eisph::testing {

inline ScalarFunction constant(double c) {
  return [c](double) { return c; };
}

// The paper's predictor: explicit momentum with eq. 22's fixed step (what
// read_case makes of solver.momentum = "explicit").
inline void use_explicit_predictor(CaseConfig& c) {
  c.solver.momentum = MomentumScheme::explicit_predictor;
  c.time.step = TimeStepRule::eq22;
}

// The channel 0 < y < D with walls at rest, x from 0 to length, particle spacing dx (reference length D).
inline CaseConfig channel(double D, double length, double dx) {
  CaseConfig c;
  auto& g = c.geometry;
  g.dx = dx;
  g.x_min = 0;
  g.x_max = length;
  g.lower.shape.y_of_x = constant(0.0);
  g.upper.shape.y_of_x = constant(D);
  c.reference.length = D;
  return c;
}

// u(y, t) of start-up Couette flow (cases.md, section 2), the series to 400 terms.
inline double couette_exact(double y, double t, double U0, double d, double nu) {
  double u = U0 * y / d;
  for (int n = 1; n <= 400; ++n) {
    const double npi = n * std::numbers::pi;
    u += 2 * U0 / npi * (n % 2 == 0 ? 1.0 : -1.0) * std::sin(npi * y / d) * std::exp(-nu * npi * npi * t / (d * d));
  }
  return u;
}

}  // namespace eisph::testing
