#include "solver/moving_particles.hpp"

#include <algorithm>
#include <cmath>

namespace eisph {

ActiveSet active_particles(const ParticleSet& all, const std::vector<bool>& inactive) {
  ActiveSet a;
  ParticleSet& p = a.particles;
  p.group_names = all.group_names;
  p.dx = all.dx;
  p.period_x = all.period_x;
  p.x_origin = all.x_origin;
  std::vector<int> compact(all.size(), -1);
  for (std::size_t b = 0; b < all.size(); ++b) {
    if (!inactive.empty() && inactive[b]) continue;
    compact[b] = p.add(all.x[b], all.y[b], all.volume[b], all.kind[b]);
    p.link.back() = all.link[b];
    p.prescribed_u.back() = all.prescribed_u[b];
    p.prescribed_v.back() = all.prescribed_v[b];
    p.prescribed_p.back() = all.prescribed_p[b];
    p.normal_x.back() = all.normal_x[b];
    p.normal_y.back() = all.normal_y[b];
    p.ds.back() = all.ds[b];
    p.group.back() = all.group[b];
    a.index.push_back(static_cast<int>(b));
  }
  // Links point at wall, inlet and outlet particles, which never become inactive.
  for (int& l : p.link)
    if (l >= 0) l = compact[static_cast<std::size_t>(l)];
  return a;
}

Eigen::VectorXd gather(const Eigen::VectorXd& all, const ActiveSet& active) {
  Eigen::VectorXd f(static_cast<Eigen::Index>(active.index.size()));
  for (std::size_t k = 0; k < active.index.size(); ++k) f[static_cast<Eigen::Index>(k)] = all[active.index[k]];
  return f;
}

void scatter(const Eigen::VectorXd& active_values, const ActiveSet& active, Eigen::VectorXd& all) {
  for (std::size_t k = 0; k < active.index.size(); ++k) all[active.index[k]] = active_values[static_cast<Eigen::Index>(k)];
}

double wrap_periodic(const ParticleSet& particles, double x) {
  if (!(particles.period_x > 0)) return x;
  const double s = std::fmod(x - particles.x_origin, particles.period_x);
  return particles.x_origin + (s < 0 ? s + particles.period_x : s);
}

FlowState initial_flow_state(const ParticleSet& particles) {
  const auto n = static_cast<Eigen::Index>(particles.size());
  FlowState state;
  state.u = Eigen::VectorXd::Zero(n);
  state.v = Eigen::VectorXd::Zero(n);
  state.p = Eigen::VectorXd::Zero(n);
  for (std::size_t a = 0; a < particles.size(); ++a) {
    const auto e = static_cast<Eigen::Index>(a);
    if (particles.kind[a] == ParticleKind::boundary || particles.kind[a] == ParticleKind::inlet) {
      state.u[e] = particles.prescribed_u[a];
      state.v[e] = particles.prescribed_v[a];
    }
    if (particles.kind[a] == ParticleKind::outlet) state.p[e] = particles.prescribed_p[a];
  }
  return state;
}

void take_out_particle(std::size_t a, double x, double y, std::vector<bool>& inactive, FlowState& state,
                       ParticleLoss& loss) {
  inactive[a] = true;
  const auto e = static_cast<Eigen::Index>(a);
  state.u[e] = state.v[e] = state.p[e] = 0.0;
  loss.last_lost_x = x;
  loss.last_lost_y = y;
  loss.last_lost_time = state.time;
}

std::size_t take_out_lost_particles(const ParticleSet& all, const DomainTest& in_domain,
                                    std::vector<bool>& inactive, FlowState& state, ParticleLoss& loss) {
  std::size_t lost = 0;
  for (std::size_t a = 0; a < all.size(); ++a) {
    if (all.kind[a] != ParticleKind::fluid || inactive[a] || in_domain(all.x[a], all.y[a])) continue;
    take_out_particle(a, all.x[a], all.y[a], inactive, state, loss);
    ++lost;
  }
  loss.crossed_wall += lost;
  return lost;
}

void shift_particles(const ParticleSet& ps, const NeighbourPairs& pairs, const ActiveSet& active, Shifting law,
                     double max_speed, double dt, Eigen::VectorXd& u, Eigen::VectorXd& v, ParticleSet& all) {
  const bool fickian = law.fickian > 0;
  const double alpha = law.xu * max_speed * dt;
  if (!fickian && !(alpha > 0)) return;
  const Eigen::VectorXd u0 = u, v0 = v;  // the gradients see the unshifted field
  for (std::size_t a = 0; a < ps.size(); ++a) {
    if (ps.kind[a] != ParticleKind::fluid || pairs.offset[a + 1] == pairs.offset[a]) continue;
    const auto e = static_cast<Eigen::Index>(a);
    double rbar = 0;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) rbar += pairs.r[k];
    rbar /= static_cast<double>(pairs.offset[a + 1] - pairs.offset[a]);
    double sx = 0, sy = 0, cx = 0, cy = 0, dudx = 0, dudy = 0, dvdx = 0, dvdy = 0;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      const double r = std::max(pairs.r[k], 1e-3 * rbar);  // coincident particles (x_ab = 0): no 0/0
      const double f = rbar * rbar / (r * r * r);
      sx += f * pairs.rx[k];
      sy += f * pairs.ry[k];
      const auto b = static_cast<std::size_t>(pairs.neighbour[k]);
      const auto eb = static_cast<Eigen::Index>(b);
      cx += ps.volume[b] * pairs.gx[k], cy += ps.volume[b] * pairs.gy[k];  // grad C
      const double du = ps.volume[b] * (u0[eb] - u0[e]), dv = ps.volume[b] * (v0[eb] - v0[e]);
      dudx += du * pairs.gx[k], dudy += du * pairs.gy[k];
      dvdx += dv * pairs.gx[k], dvdy += dv * pairs.gy[k];
    }
    const double diffusion =
        fickian ? law.fickian * smoothing_length(ps, a, law.h_over_dx) * std::hypot(u0[e], v0[e]) * dt : 0.0;
    const double dx = fickian ? -diffusion * cx : alpha * sx, dy = fickian ? -diffusion * cy : alpha * sy;
    const auto b = static_cast<std::size_t>(active.index[a]);
    all.x[b] = wrap_periodic(ps, all.x[b] + dx);
    all.y[b] += dy;
    u[e] += dx * dudx + dy * dudy;
    v[e] += dx * dvdx + dy * dvdy;
  }
}

std::size_t count_near_wall(const ParticleSet& particles, const NeighbourPairs& pairs, double distance) {
  std::size_t count = 0;
  for (std::size_t a = 0; a < particles.size(); ++a) {
    if (particles.kind[a] != ParticleKind::fluid) continue;
    for (std::size_t k = pairs.offset[a]; k < pairs.offset[a + 1]; ++k) {
      if (pairs.r[k] < distance && particles.kind[static_cast<std::size_t>(pairs.neighbour[k])] == ParticleKind::boundary) {
        ++count;
        break;
      }
    }
  }
  return count;
}

}  // namespace eisph
