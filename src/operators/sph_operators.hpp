// The linear SPH operators of the paper as constant sparse matrices over all
// particles. Rows exist for the particles that carry equations (fluid and
// boundary); dummy rows are empty. Density is constant, so m_b / rho_b = V_b.
// All of them share one sparsity, the pairs' (operators/operator_pattern.hpp):
// the overloads taking an OperatorPattern reuse it, the others compute it.
//
// Three dimensions (pairs of a set with z coordinates: rz, gz): D, G and L,
// the kernel-sum volumes and the gradient correction take the third
// component (a 3 x 3 moment matrix); the Laplacian's corrections are those
// below with L |x - x_a|^2 = 2 d = 6, the 3 x 3 M, and for "quadratic" the
// six parts of a symmetric B_a (a 6 x 6 system a row).
#pragma once

#include <utility>
#include <vector>

#include <Eigen/SparseCore>

#include "neighbours/neighbour_pairs.hpp"
#include "operators/operator_options.hpp"
#include "particles/particle_set.hpp"

namespace eisph {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;
// A compressed row-major matrix read in place: a SparseMatrix, or a Map of
// arrays held elsewhere (SphOperators: D and G keep their values in L's
// pattern, operators/operator_set.hpp). Products, rows and the raw arrays
// as SparseMatrix has them, with no copy.
using SparseView = Eigen::Ref<const SparseMatrix>;

// True if a and b are compressed with the same rows, columns and entries'
// positions (the pair operators built on one OperatorPattern are), so that
// their value arrays can be walked together.
bool same_pattern(const SparseView& a, const SparseView& b);

// The compressed row-major matrix of the given arrays (outer: rows + 1
// offsets; inner: each row's columns, increasing; one value per entry).
SparseMatrix compressed_matrix(Eigen::Index rows, Eigen::Index cols, const std::vector<int>& outer,
                               const std::vector<int>& inner, const std::vector<double>& values);

class OperatorPattern;  // operators/operator_pattern.hpp: the sparsity every pair operator shares

struct VectorOperator {
  SparseMatrix x, y;  // the x and y parts
  SparseMatrix z;     // the z part of a 3-D set's operator (pairs with rz, gz); empty in 2-D
};
// A 0 x 0 matrix: the z part of a 2-D operator's view.
const SparseMatrix& no_operator();
// The same, read in place.
struct VectorOperatorView {
  SparseView x, y, z;  // z: a 0 x 0 matrix in 2-D
  VectorOperatorView(SparseView x_part, SparseView y_part, SparseView z_part = no_operator())
      : x(std::move(x_part)), y(std::move(y_part)), z(std::move(z_part)) {}
  VectorOperatorView(const VectorOperator& op) : x(op.x), y(op.y), z(op.z) {}  // NOLINT: a view of it
};

// Divergence, eq. 17:  (div u)_a = -1/rho_a sum_b m_b u_ab . grad_a W_ab
//                                =  sum_b V_b (u_b - u_a) . grad_a W_ab
// D.x acts on the x component, D.y on the y component. Also used for the
// conservative convection div(u phi) (eq. 18): D.x (u o phi) + D.y (v o phi).
VectorOperator build_divergence(const ParticleSet& particles, const NeighbourPairs& pairs);
VectorOperator build_divergence(const ParticleSet& particles, const NeighbourPairs& pairs, const OperatorPattern& pattern);

// Symmetric pressure gradient, eq. 16:
//   (grad p)_a = rho_a sum_b m_b (p_a/rho_a^2 + p_b/rho_b^2) grad_a W_ab
//              = sum_b V_b (p_a + p_b) grad_a W_ab
VectorOperator build_symmetric_gradient(const ParticleSet& particles, const NeighbourPairs& pairs);
VectorOperator build_symmetric_gradient(const ParticleSet& particles, const NeighbourPairs& pairs,
                                        const OperatorPattern& pattern);

// Difference pressure gradient:
//   (grad p)_a = sum_b V_b (p_b - p_a) grad_a W_ab
// exact for a constant p on any distribution, equal to the symmetric form
// wherever sum_b V_b grad_a W_ab = 0 (a full, symmetric support: the interior
// of a lattice and its walls with their dummies). Near curved walls and bodies
// the symmetric form turns a constant p into a force, which feeds back through
// an incremental projection (the cylinder blew up in two steps with it). The
// matrices are those of the divergence.
VectorOperator build_difference_gradient(const ParticleSet& particles, const NeighbourPairs& pairs);

// The Laplacian of Morris et al. (1997, eq. 19) and Cummins & Rudman (1999,
// eq. 20), which coincide for constant density and viscosity:
//   (lap phi)_a = sum_b 2 V_b (phi_a - phi_b) x_ab . grad_a W_ab / (r_ab^2 + eta_ab^2)
// with eta_ab = eta_over_h h_ab. Viscous term: nu * L. Pressure Laplacian: L
// (lap p = rho/dt div u*). Built from the kernel's own gradients: call it
// before correct_kernel_gradients().
// correction (operators/operator_options.hpp):
// normalised: each row a scaled by 4 / sum_b c_ab r_ab^2, so that
// L |x - x_a|^2 = 4 = lap |x - x_a|^2 exactly (on a full symmetric support,
// a lattice's, L is then exact for every quadratic).
// consistent: each row first made exact for linear fields, c_ab -> c_ab +
// V_b mu_a . grad_a W_ab with mu_a = M_a^-T (sum_b c_ab x_ab), M_a the moment
// matrix of the Bonet-Lok gradient, i.e. L - (L x)_a . G~_a: the plain row's
// first moment, sum_b c_ab x_ab, is O(1/h) wherever the support is not
// symmetric (next to a curved wall or body on a lattice: h L(n . x) = 0.03-0.04
// at 1-2 dx from the cylinder), so L u there carries a spurious
// O(du/dn / h); rows with a near-singular M are left plain. Then normalised.
// quadratic (Fatehi & Manzari 2011, "a new scheme for second derivatives"):
// the scalar normalisation becomes a symmetric tensor B_a,
//   (lap phi)_a = sum_b c_ab (e_ab^T B_a e_ab) [(phi_a - phi_b) - x_ab . G~phi_a],
// e_ab = x_ab / r_ab, G~ the Bonet-Lok gradient (the linear correction
// above, now applied to the tensor-weighted c_ab). The row vanishes on linear
// fields, and its response to a quadratic, which includes the error of G~ on
// that quadratic, is linear in B_a: the three components of B_a solve
// L(x - x_a)^2 = L(y - y_a)^2 = 2, L(x - x_a)(y - y_a) = 0, a 3 x 3 system per
// row. So L is exact for every quadratic on any distribution (a truncation
// error O(h), O(h^2) where the support is symmetric), where "normalised" is
// exact for |x - x_a|^2 alone and leaves O(1) errors on the others wherever
// the support is irregular (a mesh). Same pattern as the plain rows; with a
// near-singular M or tensor system the row falls back to "consistent".
SparseMatrix build_laplacian(const ParticleSet& particles, const NeighbourPairs& pairs, double eta_over_h,
                             LaplacianCorrection correction = LaplacianCorrection::none);
SparseMatrix build_laplacian(const ParticleSet& particles, const NeighbourPairs& pairs, const OperatorPattern& pattern,
                             double eta_over_h, LaplacianCorrection correction = LaplacianCorrection::none);

// Particle volumes of a non-uniform distribution, eq. 23:
//   V_a = 1 / sum_b W_ab    (b over the neighbours and a itself, W_aa = W(0, h_a))
// i.e. the inverse of the SPH particle number density, for every particle
// that carries equations (fluid, boundary, inlet, outlet). Dummies keep their
// geometric volumes: the outer dummy layers' supports are cut off by the end
// of the particle set, so the sum would overestimate them.
void assign_kernel_sum_volumes(ParticleSet& particles, const NeighbourPairs& pairs, double h_over_dx);

// Kernel gradient correction (Bonet & Lok 1999; the first-order consistent
// gradient the paper suggests for distorted distributions):
//   grad~_a W_ab = L_a grad_a W_ab,   L_a = [ sum_b V_b grad_a W_ab (x) (x_b - x_a) ]^{-1}
// so that sum_b V_b (phi_b - phi_a) grad~_a W_ab = grad phi exactly for every
// linear phi, on any distribution. Replaces pairs.gx, pairs.gy on the rows
// that carry equations. L_a is the identity where the moment matrix is
// near-singular (|det| < 1e-3 of its trace squared: a particle with too few
// neighbours on one side); the count of such rows is returned. The pairwise
// antisymmetry of grad W is lost, so momentum is no longer exchanged in equal
// and opposite amounts: this is an option, off by default.
std::size_t correct_kernel_gradients(const ParticleSet& particles, NeighbourPairs& pairs);

// True where a particle carries equations (a row of the operators).
inline bool carries_equations(ParticleKind kind) { return kind != ParticleKind::dummy; }
// Particle a has a row in the operators built from `pairs`: it carries
// equations, and its row was searched (a search by rows leaves the others').
inline bool has_row(const ParticleSet& particles, const NeighbourPairs& pairs, std::size_t a) {
  return carries_equations(particles.kind[a]) && pairs.searched(a);
}

}  // namespace eisph
