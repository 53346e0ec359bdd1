// The choices of the boundary conditions (boundary_conditions.hpp): what the
// dummy particles outside walls, inlets and outlets hold. The boundary layer
// owns them; the case reader fills them from [solver].
#pragma once

namespace eisph {

// How the dummy particles get their velocity from the boundary particle they
// are linked to.
enum class DummyVelocityRule {
  copy,    // u_dummy = u_wall (the paper's rule; first order at walls)
  mirror,  // u_dummy = 2 u_wall - u(mirror point), the mirror point being
           // 2 x_link - x_dummy: the odd reflection, off by d^2 u_nn
  quadratic,  // u_dummy = 3 u_wall - 3 u(x_m) + u(x_2m), x_2m = 3 x_link - 2 x_dummy:
              // the quadratic through the wall and two points along the normal,
              // so that the Laplacian next to the wall is consistent (default)
};

// What the dummies outside walls and inlets hold for the pressure.
enum class WallPressure {
  copy,     // p_dummy = p_wall (the paper's): dp/dn = 0, first order
  neumann,  // p_dummy = p(x_m) - (x_m - x_dummy) . grad p_wall, grad p_wall from the
            // momentum equation at the wall, rho (nu lap u + F)
};

// What the dummies outside a pressure outlet hold.
enum class OutletPressure {
  extrapolate,  // p_dummy = 2 p_outlet - p(mirror point): grad p continues through
                // the outlet (default)
  copy,         // p_dummy = p_outlet (the paper's): an artificial zero pressure
                // gradient next to the outlet
};

// The case-file words of the choices above.
constexpr const char* to_string(DummyVelocityRule r) {
  return r == DummyVelocityRule::mirror ? "mirror" : r == DummyVelocityRule::quadratic ? "quadratic" : "copy";
}
constexpr const char* to_string(WallPressure w) { return w == WallPressure::neumann ? "neumann" : "copy"; }
constexpr const char* to_string(OutletPressure o) { return o == OutletPressure::copy ? "copy" : "extrapolate"; }

}  // namespace eisph
