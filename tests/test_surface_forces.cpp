// The viscous force on a body (solver/surface_diagnostics.hpp) against an
// exact wall shear, and the Laplacian next to the body (the cylinder of
// cases/cylinder/uniform.toml, R = 0.05, on lattices of dx = 0.01, 0.005, 0.0025).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Core>

#include "boundary/boundary_conditions.hpp"
#include "geometry/channel.hpp"
#include "operators/operator_set.hpp"
#include "solver/surface_diagnostics.hpp"

namespace eisph {
namespace {

constexpr double cx = 0.15, cy = 0.25, R = 0.05;

ChannelGeometry cylinder_channel(double dx) {
  ChannelGeometry g;
  g.dx = dx;
  g.x_min = 0;
  g.x_max = 1.0;
  g.lower.shape.y_of_x = [](double) { return 0.0; };
  g.upper.shape.y_of_x = [](double) { return 0.5; };
  g.bodies.push_back({"cylinder", cx, cy, R, 0, 0, {}});
  return g;
}

// u_theta = A (r - R^2/r) (1 + cos theta): zero on the body, wall shear
// du/dn = 2 A (1 + cos theta) e_theta, so with mu = 1 the viscous force is
// (0, 2 pi A R). Its third radial derivative, 6 A/R^2 (1 + cos theta) at the
// wall, is what a one-sided difference sees (the field is not a flow; the
// force evaluation does not care). Dummies get the quadratic wall rule's values.
TEST(SurfaceForces, ViscousForceOfAnExactWallShearConvergesAtSecondOrder) {
  const double A = 1.0, exact = 2 * std::numbers::pi * A * R;
  double previous = 0;
  for (const double dx : {0.01, 0.005, 0.0025}) {
    ParticleSet p = make_channel(cylinder_channel(dx));
    const QuarticKernel kernel(1.2 * dx);
    const BoundaryConditions bc(p, DummyVelocityRule::quadratic);
    FlowState s;
    const auto n = static_cast<Eigen::Index>(p.size());
    s.u = Eigen::VectorXd::Zero(n);
    s.v = Eigen::VectorXd::Zero(n);
    s.p = Eigen::VectorXd::Zero(n);
    for (std::size_t a = 0; a < p.size(); ++a) {
      const double r = std::hypot(p.x[a] - cx, p.y[a] - cy), th = std::atan2(p.y[a] - cy, p.x[a] - cx);
      const double ut = A * (r - R * R / r) * (1 + std::cos(th));
      s.u[static_cast<Eigen::Index>(a)] = -ut * std::sin(th);
      s.v[static_cast<Eigen::Index>(a)] = ut * std::cos(th);
    }
    bc.apply_velocity(s.u, s.v);  // the channel's walls hold 0 too: they are 0.2 m away
    const SurfaceDiagnostics diagnostics(p, kernel, 1.0, 1.0);
    for (const SurfaceForce& f : diagnostics.forces(s)) {
      if (f.group != "cylinder") continue;
      const double error = f.viscous_y / exact - 1;
      std::printf("dx = %.4f: viscous Fy relative error %+.3e, Fx %.1e\n", dx, error, f.viscous_x / exact);
      EXPECT_NEAR(f.viscous_x / exact, 0.0, 1e-12);  // symmetric about y = cy
      // measured -1.81e-2, -5.02e-3, -1.22e-3 (the quadratic through 0, dx, 2 dx: -2.97e-2, -9.68e-3, -2.77e-3)
      EXPECT_LT(std::abs(error), dx == 0.01 ? 0.02 : dx == 0.005 ? 0.006 : 0.0015);
      if (previous != 0) {
        EXPECT_GT(std::log2(previous / std::abs(error)), 1.8) << "observed order at dx = " << dx;
      }
      previous = std::abs(error);
    }
  }
}

// Rows of the Laplacian at the body's wall particles and the fluid particles
// within 4.5 dx of it, applied to exact values of x - cx and of
// q = (x - cx)^2 + (y - cy)^2 (lap q = 4; dummies included). The plain Morris
// rows carry an O(1/h) first moment there: the worst of |L q / 4 - 1| and
// |dx L(x - cx)| is 0.50 at dx = 0.01 and 1.17 at 0.005, growing as dx
// shrinks (measured). The "consistent" rows
// are exact for both (linear fields, and L |x - x_a|^2 = 4 by the
// normalisation); what remains is the second moment's anisotropy, e.g.
// L (x - cx)^2 / 2 is off by up to 3 % (dx = 0.01) and 7 % (0.005) in single
// rows, 0 on average round the body.
TEST(SurfaceForces, ConsistentLaplacianIsExactForLinearFieldsNextToTheBody) {
  for (const double dx : {0.01, 0.005}) {
    double plain_worst = 0, consistent_worst = 0;
    for (const auto correction : {LaplacianCorrection::none, LaplacianCorrection::consistent}) {
      ParticleSet p = make_channel(cylinder_channel(dx));
      OperatorOptions k;
      k.laplacian_correction = correction;
      const SphOperators ops = build_sph_operators(p, k, PressureGradient::difference);
      const auto n = static_cast<Eigen::Index>(p.size());
      Eigen::VectorXd q(n), g(n);
      for (std::size_t a = 0; a < p.size(); ++a) {
        q[static_cast<Eigen::Index>(a)] = std::pow(p.x[a] - cx, 2) + std::pow(p.y[a] - cy, 2);
        g[static_cast<Eigen::Index>(a)] = p.x[a] - cx;
      }
      const Eigen::VectorXd lq = ops.laplacian * q, lg = ops.laplacian * g;
      const int body = p.group_index("cylinder");
      double worst = 0;
      for (std::size_t a = 0; a < p.size(); ++a) {
        const bool near_body = std::hypot(p.x[a] - cx, p.y[a] - cy) < R + 4.5 * dx;
        if (!near_body || !(p.kind[a] == ParticleKind::fluid || (p.kind[a] == ParticleKind::boundary && p.group[a] == body)))
          continue;
        const auto e = static_cast<Eigen::Index>(a);
        worst = std::max({worst, std::abs(lq[e] / 4 - 1), std::abs(lg[e] * dx)});
      }
      (correction == LaplacianCorrection::none ? plain_worst : consistent_worst) = worst;
    }
    std::printf("dx = %.3f: worst |L(q)/4 - 1|, |dx L(x)| next to the body: plain %.3f, consistent %.1e\n", dx, plain_worst,
                consistent_worst);
    EXPECT_GT(plain_worst, 0.2);
    EXPECT_LT(consistent_worst, 1e-9);
  }
}

}  // namespace
}  // namespace eisph
