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

// The weakly compressible limit (wcsph): the acoustic CFL condition with the
// fastest signal c + U_ref (Morris, Fox & Zhu 1997: dt <= 0.25 h/c for their
// kernel; 0.4 h is the paper's factor, kept so that C_t means the same), and
// the same viscous bound:
//   dt = C_t min(0.4 h / (c + U_ref), 0.125 h^2 / nu)
inline double wcsph_time_step(double courant, double h, double sound_speed, double u_ref, double nu) {
  if (!(sound_speed > 0)) throw std::invalid_argument("time step: the speed of sound must be > 0");
  return eisph_time_step(courant, h, sound_speed + u_ref, nu);
}

// The step that lands on an output time max_dt ahead: dt itself while at
// least two steps are left; the half of what is left when it is between one
// and two steps (no sliver step, whose ratio to its neighbours would upset
// BDF2); what is left when that is less than a step; dt again when what is
// left equals dt to rounding (so a fixed step stays bit for bit the same).
inline double landing_step(double dt, double max_dt) {
  if (max_dt >= 2 * dt * (1 - 1e-9)) return dt;
  if (max_dt > dt * (1 + 1e-9)) return 0.5 * max_dt;
  if (max_dt >= dt * (1 - 1e-9)) return dt;
  return max_dt;
}

}  // namespace eisph
