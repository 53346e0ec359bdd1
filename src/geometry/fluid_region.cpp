#include "geometry/fluid_region.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace eisph {

double wall_y(const WallCurve& curve, double x, bool lower) {
  if (!curve.is_polyline()) return curve.y_of_x(x);
  const auto& pts = curve.points;
  double y = lower ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  bool found = false;
  for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
    const auto [x0, y0] = pts[k];
    const auto [x1, y1] = pts[k + 1];
    if (x < x0 || x > x1) continue;
    found = true;
    if (x1 == x0) {
      y = lower ? std::max({y, y0, y1}) : std::min({y, y0, y1});
    } else {
      const double yk = y0 + (y1 - y0) * (x - x0) / (x1 - x0);
      y = lower ? std::max(y, yk) : std::min(y, yk);
    }
  }
  if (!found) return x < pts.front()[0] ? pts.front()[1] : pts.back()[1];
  return y;
}

bool in_fluid(const ChannelGeometry& g, double x, double y, double tolerance) {
  if (x < g.x_min - tolerance || x > g.x_max + tolerance) return false;
  const double xc = std::clamp(x, g.x_min, g.x_max);
  if (y < wall_y(g.lower.shape, xc, true) - tolerance || y > wall_y(g.upper.shape, xc, false) + tolerance) return false;
  return std::none_of(g.bodies.begin(), g.bodies.end(), [&](const CircleBody& b) {
    return std::hypot(x - b.x, y - b.y) < b.radius - tolerance;
  });
}

}  // namespace eisph
