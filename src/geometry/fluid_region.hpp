// Where the fluid is: inside the channel (between its walls, x_min <= x <= x_max)
// and outside every body. Used to mark profile samples that fall in a solid.
#pragma once

#include "geometry/domain_spec.hpp"

namespace eisph {

// y of a wall curve at x. On a vertical polyline segment the curve has many
// y: the lower wall takes the highest, the upper wall the lowest (the solid's edge).
double wall_y(const WallCurve& curve, double x, bool lower);

// True if (x, y) is in the fluid or on its boundary (within `tolerance`).
bool in_fluid(const ChannelGeometry& g, double x, double y, double tolerance = 1e-9);

}  // namespace eisph
