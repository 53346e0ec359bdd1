#include "kernel/quartic_kernel.hpp"

#include <numbers>
#include <stdexcept>

namespace eisph {

QuarticKernel::QuarticKernel(double h) : h_(h), alpha_(96.0 / (1199.0 * std::numbers::pi * h * h)) {
  if (!(h > 0)) throw std::invalid_argument("QuarticKernel: h must be > 0");
}

}  // namespace eisph
