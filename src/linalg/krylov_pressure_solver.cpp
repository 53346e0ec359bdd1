#include "linalg/krylov_pressure_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/IterativeLinearSolvers>

#include "linalg/petsc_krylov.hpp"
#include "linalg/petsc_matrix.hpp"
#include "linalg/petsc_session.hpp"

namespace eisph {

using Matrix = KrylovPressureSolver::Matrix;

class KrylovPressureSolver::Precond {
 public:
  virtual ~Precond() = default;
  virtual Eigen::VectorXd apply(const Eigen::VectorXd& r) const = 0;
};

namespace {

// What Eigen's bicgstab() calls: precond.solve(r).
struct PrecondRef {
  const KrylovPressureSolver::Precond* p;
  template <class R>
  Eigen::VectorXd solve(const R& r) const { return p->apply(Eigen::VectorXd(r)); }
};

// -(IC of -A_s)^-1: -A_s is positive definite (see the header).
class IcPrecond final : public KrylovPressureSolver::Precond {
 public:
  explicit IcPrecond(const Matrix& A_s) {
    ic_.compute(Eigen::SparseMatrix<double>(-A_s));
    if (ic_.info() != Eigen::Success) throw std::runtime_error("pressure solver: incomplete Cholesky failed");
  }
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const override { return -Eigen::VectorXd(ic_.solve(r)); }

 private:
  Eigen::IncompleteCholesky<double, Eigen::Lower, Eigen::AMDOrdering<int>> ic_;
};

class IlutPrecond final : public KrylovPressureSolver::Precond {
 public:
  explicit IlutPrecond(const Matrix& M) {
    ilu_.setDroptol(1e-4);
    ilu_.setFillfactor(2);
    ilu_.compute(M);
    if (ilu_.info() != Eigen::Success) throw std::runtime_error("pressure solver: incomplete LU failed");
  }
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const override { return ilu_.solve(r); }

 private:
  Eigen::IncompleteLUT<double> ilu_;
};

class DiagonalPrecond final : public KrylovPressureSolver::Precond {
 public:
  explicit DiagonalPrecond(const Matrix& M) : inverse_(M.diagonal().cwiseInverse()) {}
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const override { return inverse_.cwiseProduct(r); }

 private:
  Eigen::VectorXd inverse_;
};

// Row k of A replaced by e_k.
Matrix pin_row(Matrix A, int k) {
  bool diagonal = false;
  for (Matrix::InnerIterator it(A, k); it; ++it) {
    it.valueRef() = it.col() == k ? 1.0 : 0.0;
    diagonal = diagonal || it.col() == k;
  }
  if (!diagonal) A.coeffRef(k, k) = 1.0;  // a row without its diagonal (not from a Laplacian)
  A.prune(0.0);
  return A;
}

// What the PETSc solve takes: -M (AMG wants a positive diagonal), M = A with
// row k pinned, that row +e_k (its right-hand side is 0, so the sign is
// free); k < 0: -A. Written row by row from A.
Matrix petsc_form(const Matrix& A, int pinned) {
  Matrix negated(A.rows(), A.cols());
  const Eigen::Index row_length = pinned >= 0 ? A.outerIndexPtr()[pinned + 1] - A.outerIndexPtr()[pinned] : 0;
  negated.resizeNonZeros(A.nonZeros() - row_length + (pinned >= 0 ? 1 : 0));
  int* outer = negated.outerIndexPtr();
  int* inner = negated.innerIndexPtr();
  double* values = negated.valuePtr();
  outer[0] = 0;
  int next = 0;
  for (int r = 0; r < A.outerSize(); ++r) {
    if (r == pinned) {
      inner[next] = r;
      values[next++] = 1.0;
    } else {
      for (Matrix::InnerIterator it(A, r); it; ++it) {
        inner[next] = static_cast<int>(it.col());
        values[next++] = -it.value();
      }
    }
    outer[r + 1] = next;
  }
  return negated;
}

}  // namespace

KrylovPressureSolver::KrylovPressureSolver(const KrylovPressureOptions& settings) : settings_(settings) {
  if (settings_.kind != PressureSolver::bicgstab && settings_.kind != PressureSolver::amg)
    throw std::invalid_argument(std::string("pressure solver: \"") + to_string(settings_.kind) +
                                "\" is not a Krylov solver of a changing matrix (bicgstab, amg)");
  // amg: PETSc (and MPI, ~0.45 s) started with the solver, so that it is
  // set-up time rather than the first step's.
  if (amg()) petsc_require();
}
KrylovPressureSolver::~KrylovPressureSolver() = default;
KrylovPressureSolver::KrylovPressureSolver(KrylovPressureSolver&&) noexcept = default;
KrylovPressureSolver& KrylovPressureSolver::operator=(KrylovPressureSolver&&) noexcept = default;

void KrylovPressureSolver::set_matrix(Matrix A, const Matrix& A_s, Eigen::VectorXd mean_weights, bool force_rebuild) {
  const auto start = std::chrono::steady_clock::now();
  if (A.rows() != A.cols() || A.rows() == 0) throw std::invalid_argument("pressure solver: A must be square");
  const bool needs_A_s = !amg() && settings_.preconditioner == Preconditioner::ic;
  if (needs_A_s && (A_s.rows() != A.rows() || A_s.cols() != A.cols()))
    throw std::invalid_argument("pressure solver: A_s shape (the ic preconditioner needs it)");
  const bool resized = A.rows() != A_.rows() || mean_weights.size() != mean_weights_.size();
  A_ = std::move(A);
  mean_weights_ = std::move(mean_weights);
  pinned_row_.clear();
  if (singular()) {
    if (mean_weights_.size() != A_.rows()) throw std::invalid_argument("pressure solver: mean weights size");
    mean_weights_.maxCoeff(&pinned_);
    for (Matrix::InnerIterator it(A_, pinned_); it; ++it) pinned_row_.emplace_back(it.col(), it.value());
  } else {
    pinned_ = -1;
  }
  if (!amg()) M_ = pinned_ >= 0 ? pin_row(A_, pinned_) : A_;  // amg: petsc_form() makes its matrix from A
  if (resized) {  // new unknowns: nothing of the last step fits
    unit_.resize(0);
    lambda_ = 0;
  }
  // Rebuilt when the iterations beyond the first solve's since the last build
  // add up to twice the first solve's (at least 20): about the cost of an
  // ILUT build (measured: ~70 ms against ~1 ms an iteration, 33 iterations
  // after a build, 60 x 60 cavity). Counted in iterations, not seconds, so a
  // run is reproducible to the last bit.
  // The same rule for BoomerAMG's hierarchy, whose set-up costs about as
  // much as the first step's iterations after it (10-11 on the 60 x 60
  // cavity; README): rebuilt when the excess passes them once. Between
  // builds GMRES gets each step's matrix, preconditioned with the hierarchy
  // of the last build.
  const int budget = amg() ? iterations_after_build_ : std::max(20, 2 * iterations_after_build_);
  if (!(pre_ || petsc_) || resized || force_rebuild || (iterations_after_build_ >= 0 && excess_iterations_ > budget))
    build_preconditioner(A_s);
  else if (amg())
    set_petsc_operator();
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void KrylovPressureSolver::build_preconditioner(const Matrix& A_s) {
  if (amg()) {
    petsc_.reset();  // it refers to the matrices
    petsc_matrix_.reset();
    petsc_built_ = std::make_unique<PetscMatrix>(petsc_form(A_, pinned_), PetscMatrix::CompressedRows{});
    PoissonSolverOptions options;
    options.kind = PressureSolver::amg;
    options.tolerance = settings_.tolerance;
    options.max_iterations = settings_.max_iterations;
    options.petsc_options = settings_.petsc_options;  // flexible GMRES by default (linalg/petsc_krylov.hpp)
    options.petsc_prefix = settings_.petsc_prefix;
    petsc_ = std::make_unique<PetscKrylov>(*petsc_built_, options);
    ++builds_;
    iterations_after_build_ = -1;
    excess_iterations_ = 0;
    return;
  }
  switch (settings_.preconditioner) {
    case Preconditioner::ic: pre_ = std::make_unique<IcPrecond>(A_s); break;
    case Preconditioner::ilut: pre_ = std::make_unique<IlutPrecond>(M_); break;
    case Preconditioner::diagonal: pre_ = std::make_unique<DiagonalPrecond>(M_); break;
  }
  ++builds_;
  iterations_after_build_ = -1;  // set by the next solve
  excess_iterations_ = 0;
}

void KrylovPressureSolver::set_petsc_operator() {
  auto matrix = std::make_unique<PetscMatrix>(petsc_form(A_, pinned_), PetscMatrix::CompressedRows{});
  petsc_->set_operator(*matrix);
  petsc_matrix_ = std::move(matrix);  // after: the solver no longer refers to the last one
}

bool KrylovPressureSolver::solve_pinned(const Eigen::VectorXd& b, Eigen::VectorXd& x, int& iterations,
                                        double tolerance) const {
  if (amg()) {  // -M x = -b (the pinned entry of b is 0)
    petsc_->set_tolerance(tolerance);
    iterations += petsc_->solve(-b, x);
    return x.allFinite();
  }
  Eigen::Index iters = settings_.max_iterations;
  double error = tolerance;
  const bool ok = Eigen::internal::bicgstab(M_, b, x, PrecondRef{pre_.get()}, iters, error);
  iterations += static_cast<int>(iters);
  return ok && error <= tolerance && x.allFinite();
}

PoissonSolveStats KrylovPressureSolver::solve(Eigen::VectorXd b, Eigen::VectorXd& q) {
  if (!pre_ && !petsc_) throw std::logic_error("pressure solver: solve before set_matrix");
  PoissonSolveStats stats;
  const auto n = A_.rows();
  if (b.size() != n) throw std::invalid_argument("pressure solver: right-hand side size");
  if (q.size() != n) q = Eigen::VectorXd::Zero(n);
  const double b_norm = b.norm();
  if (b_norm == 0.0) {
    q.setZero();
    return stats;
  }
  const auto fail = [&](const char* what) {
    throw std::runtime_error(std::string("pressure solver: the Krylov solve did not reach the tolerance ") +
                             std::to_string(settings_.tolerance) + " (" + what + ") in " +
                             std::to_string(stats.iterations) +
                             " iterations (raise solver.max_iterations, or use solver.lisph_pressure_solver = \"direct\")");
  };
  const auto done = [&] {
    if (iterations_after_build_ < 0) iterations_after_build_ = stats.iterations;
    excess_iterations_ += std::max(0, stats.iterations - iterations_after_build_);
    return stats;
  };
  if (!singular()) {
    if (!solve_pinned(b, q, stats.iterations, settings_.tolerance)) fail("pressure");
    stats.residual = (A_ * q - b).norm() / b_norm;
    return done();
  }
  // Closed domain: q_1 = M^-1 1~ and q_b = M^-1 b~, then lambda (see the header).
  const auto k = static_cast<Eigen::Index>(pinned_);
  Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  ones[k] = 0.0;
  if (unit_.size() != n) unit_ = Eigen::VectorXd::Zero(n), lambda_ = 0.0;
  // q_1 enters q as lambda q_1, lambda ~ the incompatible fraction of |b| / sqrt(n): its residual
  // needs only tolerance / that fraction (the last step's, halved; at most 1e-3, and a strict
  // re-solve below if the answer's residual is off).
  const double unit_tolerance = std::clamp(0.5 * settings_.tolerance / std::max(last_incompatible_, 1e-12),
                                           settings_.tolerance, 1e-3);
  if (!solve_pinned(ones, unit_, stats.iterations, unit_tolerance)) fail("unit source");
  Eigen::VectorXd q_b = q.array() - q[k];
  q_b += lambda_ * unit_;  // the previous answer, as q_b would have been for it
  Eigen::VectorXd b_pinned = b;
  b_pinned[k] = 0.0;
  if (!solve_pinned(b_pinned, q_b, stats.iterations, settings_.tolerance)) fail("pressure");
  double a_qb = 0, a_q1 = 0;
  for (const auto& [c, value] : pinned_row_) a_qb += value * q_b[c], a_q1 += value * unit_[c];
  const double denominator = a_q1 - 1.0;
  if (!(std::abs(denominator) > 0)) throw std::runtime_error("pressure solver: the pinned row cannot take the incompatible part");
  lambda_ = (a_qb - b[k]) / denominator;
  q = q_b - lambda_ * unit_;
  q.array() -= mean_weights_.dot(q);
  Eigen::VectorXd compatible = b.array() - lambda_;
  stats.incompatible = std::abs(lambda_) * std::sqrt(static_cast<double>(n)) / b_norm;
  last_incompatible_ = stats.incompatible;
  stats.residual = (A_ * q - compatible).norm() / compatible.norm();
  if (stats.residual > 2 * settings_.tolerance && unit_tolerance > settings_.tolerance) {
    last_incompatible_ = 1.0;  // the fraction grew: solve again, q_1 to the full tolerance
    return solve(std::move(b), q);
  }
  return done();
}

}  // namespace eisph
