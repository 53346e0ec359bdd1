// Time-step control (paper, eq. 22):
//   dt = C_t min(0.4 h / U_ref, 0.125 h^2 / nu)
// the first bound the convective (CFL) limit, the second the viscous one.
#pragma once

#include <algorithm>
#include <stdexcept>

namespace eisph {

inline double eisph_time_step(double courant, double h, double u_ref, double nu) {
  if (!(courant > 0 && h > 0 && u_ref > 0 && nu > 0))
    throw std::invalid_argument("time step: C_t, h, U_ref and nu must be > 0");
  return courant * std::min(0.4 * h / u_ref, 0.125 * h * h / nu);
}

}  // namespace eisph
