#include "kernel/quartic_kernel.hpp"

#include <numbers>
#include <stdexcept>

namespace eisph {

namespace {
double pow3(double s) { return s * s * s; }
double pow4(double s) { return s * s * s * s; }
}  // namespace

QuarticKernel::QuarticKernel(double h) : h_(h), alpha_(96.0 / (1199.0 * std::numbers::pi * h * h)) {
  if (!(h > 0)) throw std::invalid_argument("QuarticKernel: h must be > 0");
}

double QuarticKernel::value(double r) const {
  const double q = r / h_;
  if (q >= 2.5) return 0.0;
  double w = pow4(2.5 - q);
  if (q < 1.5) w -= 5.0 * pow4(1.5 - q);
  if (q < 0.5) w += 10.0 * pow4(0.5 - q);
  return alpha_ * w;
}

double QuarticKernel::derivative(double r) const {
  const double q = r / h_;
  if (q >= 2.5) return 0.0;
  double dw = -4.0 * pow3(2.5 - q);
  if (q < 1.5) dw += 20.0 * pow3(1.5 - q);
  if (q < 0.5) dw -= 40.0 * pow3(0.5 - q);
  return alpha_ * dw / h_;
}

}  // namespace eisph
