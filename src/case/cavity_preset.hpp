// The cavity as a channel (internal to the case reader).
#pragma once

#include "case/case_config.hpp"
#include "case/case_origins.hpp"

namespace eisph {

// Fills config.geometry from config.cavity: the square [0, L]^2 with dx = L/n,
// a lower wall y = 0 at rest, an upper wall y = L moving with (lid_velocity, 0),
// wall ends, the corners owned by the ends when lid_corners = "wall". Sets
// each config.reference value [reference] did not set (|lid_velocity|, L), and,
// when there is no [[output.line]], the lines "vertical_centerline"
// (L/2, 0)-(L/2, L) and "horizontal_centerline" (0, L/2)-(L, L/2) with
// output.profile_points points.
void apply_cavity_preset(CaseConfig& config, const KeyOrigins& origins);

}  // namespace eisph
