#include "solver/wall_guard.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/moving_particles.hpp"

namespace eisph {

namespace {

double largest_wall_spacing(const ParticleSet& particles) {
  double largest = 0;
  for (std::size_t a = 0; a < particles.size(); ++a)
    if (particles.kind[a] == ParticleKind::boundary) largest = std::max(largest, particles.spacing_of(a));
  return largest > 0 ? largest : 1.0;
}

}  // namespace

WallGuard::WallGuard(const ParticleSet& particles)
    : grid_(3 * largest_wall_spacing(particles), particles.period_x, particles.x_origin), period_x_(particles.period_x) {
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (particles.kind[a] != ParticleKind::boundary) continue;
    grid_.insert(walls_.size(), particles.x[a], particles.y[a]);
    walls_.push_back({particles.x[a], particles.y[a], particles.normal_x[a], particles.normal_y[a],
                      particles.spacing_of(a)});
  }
}

std::size_t WallGuard::apply(ParticleSet& particles, const std::vector<bool>& inactive, Eigen::VectorXd& u,
                             Eigen::VectorXd& v) const {
  if (walls_.empty()) return 0;
  std::size_t corrected = 0;
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (particles.kind[a] != ParticleKind::fluid || inactive[a]) continue;
    const double px = particles.x[a], py = particles.y[a];
    const auto e = static_cast<Eigen::Index>(a);
    // Back to d = c s_w along n_w, without the velocity into the wall.
    const auto push = [&](const Wall& w, double d) {
      particles.x[a] = wrap_periodic(particles, particles.x[a] + (clearance * w.spacing - d) * w.nx);
      particles.y[a] += (clearance * w.spacing - d) * w.ny;
      const double un = u[e] * w.nx + v[e] * w.ny;
      if (un < 0) u[e] -= un * w.nx, v[e] -= un * w.ny;
    };
    // Every wall particle w near the particle (periodic x: the nearest image)
    // whose strip the particle is in, |tangential offset| <= s_w / 2, and
    // within two spacings of it. Near a corner a particle can be clear of
    // the nearest wall particle's wall yet through the other wall: checking
    // the nearest wall particle only let a particle go up the cavity's left
    // wall and out through the lid next to the corner (lost at t ~ 5 s in
    // lisph, 20 x 20, C_t = 0.2). Outside every strip (off a convex
    // corner): the nearest wall particle, as before.
    bool moved = false;
    const Wall* nearest = nullptr;
    double best = std::numeric_limits<double>::infinity(), best_dx = 0, best_dy = 0;
    for (int pass = 0; pass < 2; ++pass) {
      grid_.for_each_near(px, py, [&](std::size_t k) {
        const Wall& w = walls_[k];
        const double qx = particles.x[a], qy = particles.y[a];
        const double dx = period_x_ > 0 ? particles.separation_x(qx, w.x) : qx - w.x, dy = qy - w.y;
        const double r2 = dx * dx + dy * dy;
        if (pass == 0 && r2 < best) best = r2, nearest = &w, best_dx = dx, best_dy = dy;
        if (r2 > 4 * w.spacing * w.spacing) return;
        const double d = dx * w.nx + dy * w.ny, t = dx * w.ny - dy * w.nx;
        if (std::abs(t) > 0.5 * w.spacing || d >= clearance * w.spacing) return;
        push(w, d);
        moved = true;
      });
      if (pass == 0 && !moved && nearest != nullptr) {  // off every strip: the nearest wall particle
        const double d = best_dx * nearest->nx + best_dy * nearest->ny;
        if (d < clearance * nearest->spacing && best <= 4 * nearest->spacing * nearest->spacing) {
          push(*nearest, d);
          moved = true;
        }
      }
      if (!moved) break;  // a second pass only after a push (a corner: the other wall)
    }
    if (moved) ++corrected;
  }
  return corrected;
}

}  // namespace eisph
