#include "geometry/mesh_dummies.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "neighbours/point_grid.hpp"

namespace eisph {
namespace {

using P = std::array<double, 2>;

struct Candidate {
  P x{};
  double volume = 0;
  int source = 0;
  int layer = 0;
};

}  // namespace

void add_dummies(ParticleSet& particles, const MeshDomain& domain, const std::vector<DummySource>& sources, int layers) {
  // Normals of the two edges closer than this: extrude along the node's normal.
  const double smooth_angle = std::numbers::pi / 6;
  std::vector<Candidate> candidates;
  for (std::size_t k = 0; k < sources.size(); ++k) {
    const DummySource& s = sources[k];
    const int id = static_cast<int>(k);
    const double h = s.spacing;
    const double angle = std::acos(std::clamp(s.n1[0] * s.n2[0] + s.n1[1] * s.n2[1], -1.0, 1.0));
    if (angle < smooth_angle) {
      // x_a - l s_a n_a, volume s_a ds_a.
      for (int l = 1; l <= layers; ++l) candidates.push_back({{s.x[0] - l * h * s.n[0], s.x[1] - l * h * s.n[1]}, h * s.ds, id, l});
    } else if (s.convex) {
      // Corner fill x_a - p s n1 - q s n2, volume s^2 |n1 x n2| (the lattice's cells, sheared).
      const double volume = h * h * std::abs(s.n1[0] * s.n2[1] - s.n1[1] * s.n2[0]);
      for (int p = 0; p <= layers; ++p)
        for (int q = 0; q <= layers; ++q) {
          if (p == 0 && q == 0) continue;
          candidates.push_back({{s.x[0] - h * (p * s.n1[0] + q * s.n2[0]), s.x[1] - h * (p * s.n1[1] + q * s.n2[1])},
                                volume, id, std::max(p, q)});
        }
    } else {
      // Above 180 degrees the two extrusions overlap: one column along each edge's normal.
      for (int l = 1; l <= layers; ++l) {
        candidates.push_back({{s.x[0] - l * h * s.n1[0], s.x[1] - l * h * s.n1[1]}, h * h, id, l});
        candidates.push_back({{s.x[0] - l * h * s.n2[0], s.x[1] - l * h * s.n2[1]}, h * h, id, l});
      }
    }
  }

  double largest = 0;
  for (const double s : particles.spacing) largest = std::max(largest, s);
  PointGrid grid(largest);  // the particles placed so far
  for (std::size_t a = 0; a < particles.size(); ++a) grid.insert(a, particles.x[a], particles.y[a]);
  // Layer by layer, so that of two coincident dummies the shallower is kept.
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.layer < b.layer; });
  for (const Candidate& c : candidates) {
    const DummySource& s = sources[static_cast<std::size_t>(c.source)];
    // In the fluid, or on its boundary (within a quarter spacing): not a dummy.
    if (domain.in_fluid(c.x[0], c.x[1], 0.25 * s.spacing)) continue;
    const double too_close = 0.5 * s.spacing * (1 - 1e-9);
    if (grid.any_near(c.x[0], c.x[1], [&](std::size_t a) {
          return std::hypot(particles.x[a] - c.x[0], particles.y[a] - c.x[1]) < too_close;
        }))
      continue;
    const auto d = static_cast<std::size_t>(particles.add(c.x[0], c.x[1], c.volume, ParticleKind::dummy));
    particles.spacing.push_back(s.spacing);
    particles.link[d] = s.particle;
    particles.group[d] = particles.group[static_cast<std::size_t>(s.particle)];
    grid.insert(d, c.x[0], c.x[1]);
  }
}

}  // namespace eisph
