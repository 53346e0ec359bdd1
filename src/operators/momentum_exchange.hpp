// How far a discrete force conserves momentum among a set of particles (the
// fluid): for an operator O acting on a field f, the force density
// (O f)_a summed with the volumes,
//   net      = sum_{a in F} V_a (O f)_a,
//   internal = sum_{a in F} V_a sum_{b in F} O_ab (f_b + s f_a),
// the part of net made by the pairs with both particles in F. O's
// diagonal is s times the sum of its row's off-diagonal entries: s = -1 for
// the difference forms (D, the difference gradient, every Laplacian: rows
// that vanish on constants), s = +1 for the symmetric gradient, so each pair
// term is O_ab (f_b + s f_a). Where the pair terms are antisymmetric,
// V_a O_ab (f_b + s f_a) = -V_b O_ba (f_a + s f_b) (the symmetric gradient
// and the plain Morris Laplacian, whose V_a c_ab is symmetric), internal is 0
// to round-off and net is what the boundary pairs exchange with F: Newton's
// third law among the fluid particles. The gradient correction (L_a grad W)
// and the corrected Laplacians give it up, and internal is the momentum the
// scheme makes inside the fluid. (The difference gradient, uncorrected, keeps
// it only where sum_b V_b grad_a W_ab = 0.)
#pragma once

#include <vector>

#include <Eigen/Core>

#include "operators/sph_operators.hpp"

namespace eisph {

struct ForceSum {
  double net = 0, internal = 0;
};

// in_set[a]: particle a belongs to F; volume[a]: V_a. diagonal_sign: s above.
ForceSum force_sum(const SparseView& op, const Eigen::VectorXd& f, const std::vector<char>& in_set,
                   const std::vector<double>& volume, double diagonal_sign);

}  // namespace eisph
