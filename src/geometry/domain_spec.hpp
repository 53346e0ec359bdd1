// The domain of a 2-D internal flow (plain data, SI units): the geometry
// layer owns it; the case reader fills it from [cavity], [geometry] and
// [mesh]. One shape serves every case: a channel from x = x_min to
// x = x_max between a lower and an upper wall, each given as a curve; its two
// ends are each a wall, a velocity inlet, a pressure outlet, or periodic (both
// ends together); circular bodies sit inside it. The cavity is the channel
// [0, L] x [0, L] with wall ends and a moving upper wall; Couette flow has
// periodic ends; the duct a cosine lower wall, an inlet and an outlet.
// geometry/channel.hpp turns it into particles.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace eisph {

using Point = std::array<double, 2>;

// A function of one variable read from the case file: a wall y(x), an inlet
// velocity u(y) or v(y).
using ScalarFunction = std::function<double(double)>;

// A wall curve from x_min to x_max: either y = f(x) (an expression), or a
// polyline whose x never decreases (equal x on consecutive points makes a
// vertical segment, e.g. a backward-facing step).
struct WallCurve {
  ScalarFunction y_of_x;        // an expression; empty for a polyline
  std::vector<double> breaks;   // expression: x where the boundary particles' arc spacing restarts
                                // (ends of a bump, say), so that flat pieces stay on the lattice
  std::vector<Point> points;    // a polyline (x_min and x_max are its first and last x)
  bool is_polyline() const { return !points.empty(); }
};

// The lower or upper wall: a no-slip wall moving along itself with (u, v).
struct ChannelWall {
  std::string name;  // "lower", "upper": names the particle group (forces, output)
  WallCurve shape;
  double u = 0, v = 0;
};

enum class EndKind {
  wall,      // a vertical no-slip wall at x = const, velocity (u, v)
  inlet,     // velocity inlet: u(y), v(y) prescribed on the particles on it
  outlet,    // pressure outlet: p prescribed on the particles on it
  periodic,  // both ends: x is periodic with period x_max - x_min
};
constexpr const char* to_string(EndKind k) {
  switch (k) {
    case EndKind::wall: return "wall";
    case EndKind::inlet: return "inlet";
    case EndKind::outlet: return "outlet";
    case EndKind::periodic: return "periodic";
  }
  return "?";
}

// How an inlet's particles carry its profile u(y) (geometry.<end>.flux):
//   exact  u scaled so that their trapezoid rule, closed by the wall corners,
//          gives the profile's flux, the integral of u over the end (default)
//   nodal  u(y) at each particle as it is (before issue 11)
enum class InletFlux { exact, nodal };

// The vertical segment closing the channel at x_min ("left") or x_max ("right").
struct ChannelEnd {
  std::string name;  // "left", "right"
  EndKind kind = EndKind::wall;
  double u = 0, v = 0;              // wall: its velocity
  ScalarFunction inlet_u, inlet_v;  // inlet: velocity profile as functions of y
  InletFlux inlet_flux = InletFlux::exact;  // inlet: see InletFlux
  double pressure = 0;              // outlet: the fixed pressure (Pa)
};

// A circular no-slip body inside the channel, translating with (u, v) and
// optionally spinning about its centre: its surface then moves with
// (u, v) + omega(t) e_z x (x - x_c), omega counter-clockwise positive (rad/s).
// The body itself stays where it is (the particles never move); only the
// velocity its wall particles hold changes in time (solver/eisph_solver.cpp).
// A brief spin is the start-up perturbation that breaks the symmetry of a
// wake (cases/cylinder/shedding_re100.toml).
struct CircleBody {
  std::string name;     // names the particle group: forces.csv, surface pressure
  double x = 0, y = 0;  // centre
  double radius = 0;
  double u = 0, v = 0;
  ScalarFunction angular_velocity;  // omega(t) (rad/s); empty: no spin
  bool spins() const { return static_cast<bool>(angular_velocity); }
};

struct ChannelGeometry {
  double dx = 0;          // particle spacing of the fluid lattice (m)
  int dummy_layers = 4;   // layers of dummies outside walls, inlets and outlets
  double x_min = 0, x_max = 1;
  ChannelWall lower{"lower", {}, 0, 0}, upper{"upper", {}, 0, 0};
  ChannelEnd left{"left", EndKind::wall, 0, 0, {}, {}, InletFlux::exact, 0}, right{"right", EndKind::wall, 0, 0, {}, {}, InletFlux::exact, 0};
  std::vector<CircleBody> bodies;
  // A corner particle where an end meets the lower or upper wall belongs to
  // the end when the end is a wall and this is true (the cavity's lid corners
  // at rest with the side walls), else to the lower or upper wall. Corners
  // with an inlet or outlet always belong to the wall.
  bool ends_own_corners = true;
  // With this, such a corner particle (an end that is a wall meeting the
  // lower or upper wall) moves with the mean of the two walls' velocities,
  // whoever owns it: the cavity's lid_corners = "half", the usual
  // finite-difference value at the singular lid corner.
  bool mean_corner_velocity = false;
  // Fluid lattice nodes closer than this * dx to a wall or body are dropped.
  double wall_clearance = 0.5;
};

// ---------------------------------------------------------------------------
// [mesh]: a domain of any shape from a gmsh mesh (geometry/mesh_distribution.hpp
// turns it into a non-uniform particle distribution). The mesh's interior
// nodes are the fluid particles, the nodes of its physical curves the
// boundary particles; each physical curve group is one [[mesh.boundary]].

enum class MeshBoundaryKind {
  wall,    // no-slip wall moving with (u, v)
  inlet,   // velocity inlet: u(y), v(y) prescribed
  outlet,  // pressure outlet: p prescribed
};
constexpr const char* to_string(MeshBoundaryKind k) {
  switch (k) {
    case MeshBoundaryKind::wall: return "wall";
    case MeshBoundaryKind::inlet: return "inlet";
    case MeshBoundaryKind::outlet: return "outlet";
  }
  return "?";
}

// One physical curve group of the mesh and its boundary condition.
struct MeshBoundary {
  std::string group;  // the physical group's name in the .geo/.msh; names the particle group
  MeshBoundaryKind kind = MeshBoundaryKind::wall;
  double u = 0, v = 0;              // wall: its velocity
  ScalarFunction inlet_u, inlet_v;  // inlet: velocity profile as functions of y
  InletFlux inlet_flux = InletFlux::exact;  // inlet: see InletFlux
  double pressure = 0;              // outlet: the fixed pressure (Pa)
  bool body = false;                // wall: a body (Cd, Cl, surface pressure about its nodes' centroid)
};

struct MeshGeometry {
  std::string file;         // .geo (meshed in 2-D by gmsh) or .msh (read as is), as written in the case
  std::string resolved;     // the path to open: relative paths are taken from the case file's directory
  int dummy_layers = 4;     // layers of dummies outside walls, inlets and outlets
  std::vector<MeshBoundary> boundaries;
  bool given() const { return !file.empty(); }
};

}  // namespace eisph
