#include "kernel/quartic_kernel.hpp"

#include <numbers>
#include <stdexcept>
#include <string>

namespace eisph {

namespace {

double normalisation(double h, int dimension) {
  switch (dimension) {
    case 1: return 1.0 / (24.0 * h);
    case 2: return 96.0 / (1199.0 * std::numbers::pi * h * h);
    case 3: return 1.0 / (20.0 * std::numbers::pi * h * h * h);
    default: throw std::invalid_argument("QuarticKernel: the dimension must be 1, 2 or 3, not " + std::to_string(dimension));
  }
}

}  // namespace

QuarticKernel::QuarticKernel(double h, int dimension) : h_(h), dimension_(dimension) {
  if (!(h > 0)) throw std::invalid_argument("QuarticKernel: h must be > 0");
  alpha_ = normalisation(h, dimension);
}

}  // namespace eisph
