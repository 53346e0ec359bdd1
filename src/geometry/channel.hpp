// The particle generator of the 2-D channel (geometry/domain_spec.hpp): a fluid
// lattice between a lower and an upper wall curve, outside circular bodies,
// closed by wall, inlet, outlet or periodic ends; boundary-type particles at
// equal arc spacing along every boundary piece; dummy layers outside them.
//
//   lattice    nodes (x_min + i dx, y0 + j dx), y0 = lower wall's y at x_min;
//              a node is fluid when it is strictly inside the fluid region
//              and at least wall_clearance * dx from every wall, body and
//              non-periodic end.
//   boundary   each piece (a wall between breaks / polyline vertices, an end,
//              a circle) carries round(length/dx) equal arc intervals
//              (at least one), endpoints included, a shared endpoint once.
//   dummies    dummy_layers layers along -normal, linked to the boundary-type
//              particle they come from; corners where the fluid angle is below
//              180 degrees are filled with c - i dx n1 - j dx n2; a dummy
//              within 0.5 dx of an earlier particle is dropped.
//
// Order: fluid, boundary-type (boundary, inlet, outlet), dummies.
#pragma once

#include <stdexcept>
#include <string>

#include "geometry/domain_spec.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

// Impossible input: a body overlapping a wall, a periodic length that is not a
// multiple of dx, a dummy that would fall in the fluid, ... One-line message
// starting "geometry: ".
class GeometryError : public std::runtime_error {
 public:
  explicit GeometryError(const std::string& what) : std::runtime_error(what) {}
};

ParticleSet make_channel(const ChannelGeometry& geometry);

}  // namespace eisph
