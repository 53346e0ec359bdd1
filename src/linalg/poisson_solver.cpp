#include "linalg/poisson_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseLU>

#include "linalg/petsc_krylov.hpp"
#include "linalg/petsc_matrix.hpp"
#include "linalg/petsc_session.hpp"

namespace eisph {

using Matrix = PoissonSolver::Matrix;

class PoissonSolverBackend {
 public:
  virtual ~PoissonSolverBackend() = default;
  virtual int solve(const Eigen::VectorXd& b, Eigen::VectorXd& q) = 0;  // returns iterations
  // The rank's rows of -M q (M the solved matrix) into y's same rows, with
  // the backend's own copy of M; false if it keeps none to multiply with.
  virtual bool multiply_rows(const Eigen::VectorXd&, Eigen::VectorXd&) { return false; }
};

namespace {

// Row k of A replaced by e_k: nonsingular when A has a one-dimensional null
// space. (With A's rows by ranks, on the rank that owns row k.)
Matrix pin_row(const Matrix& A, int k, const RowSplit& rows = {}) {
  Eigen::SparseMatrix<double, Eigen::RowMajor> pinned = A;
  if (rows.rows() != 0 && !rows.owns(k)) return Matrix(pinned);
  pinned.row(k) *= 0.0;
  pinned.coeffRef(k, k) = 1.0;
  pinned.prune(0.0);
  return Matrix(pinned);
}

using SparseLu = Eigen::SparseLU<Matrix, Eigen::COLAMDOrdering<int>>;

class DirectBackend final : public PoissonSolverBackend {
 public:
  explicit DirectBackend(const Matrix& A) {
    lu_.compute(A);
    if (lu_.info() != Eigen::Success)
      throw std::runtime_error("pressure solver: sparse LU factorisation failed: " + lu_.lastErrorMessage());
  }
  int solve(const Eigen::VectorXd& b, Eigen::VectorXd& q) override {
    q = lu_.solve(b);
    return 0;
  }
  // x with M^T x = b, M the factorised matrix.
  Eigen::VectorXd solve_transpose(const Eigen::VectorXd& b) { return lu_.transpose().solve(b); }

 private:
  SparseLu lu_;
};

template <class Krylov>
class KrylovBackend final : public PoissonSolverBackend {
 public:
  KrylovBackend(const Matrix& A, const PoissonSolverOptions& s, double sign) : sign_(sign) {
    krylov_.setTolerance(s.tolerance);
    krylov_.setMaxIterations(s.max_iterations);
    krylov_.compute(sign * A);
    if (krylov_.info() != Eigen::Success) throw std::runtime_error("pressure solver: preconditioner setup failed");
  }
  int solve(const Eigen::VectorXd& b, Eigen::VectorXd& q) override {
    q = krylov_.solveWithGuess(sign_ * b, q);
    return static_cast<int>(krylov_.iterations());
  }

 private:
  double sign_;  // CG wants the positive form -A
  Krylov krylov_;
};

// PETSc (amg, gamg, mumps) on -M, M the system matrix: AMG wants a positive
// diagonal, and the Laplacian's is negative. M is negated in place for
// PETSc's copy (negation is exact, so no Eigen copy of -M is made) and freed
// before the preconditioner is set up: the caller needs it no more, and M,
// PETSc's copy, hypre's copy and the hierarchy are then never held together.
class PetscBackend final : public PoissonSolverBackend {
 public:
  PetscBackend(Matrix& M, const RowSplit& layout, const PoissonSolverOptions& options,
               const PetscNullSpace& null_space = {})
      : matrix_(negated(M), layout), released_(release(M)), krylov_(matrix_, options, null_space) {}
  int solve(const Eigen::VectorXd& b, Eigen::VectorXd& q) override { return krylov_.solve(-b, q); }
  // PETSc's copy is of -M, so that no second copy is kept.
  bool multiply_rows(const Eigen::VectorXd& q, Eigen::VectorXd& y) override {
    product_.rows(q, y);
    return true;
  }
  // x with M^T x = b.
  Eigen::VectorXd solve_transpose(const Eigen::VectorXd& b) {
    Eigen::VectorXd x;
    krylov_.solve_transpose(-b, x);
    return x;
  }

 private:
  static const Matrix& negated(Matrix& M) {
    M *= -1.0;
    return M;
  }
  static bool release(Matrix& M) {
    Matrix().swap(M);
    return true;
  }
  PetscMatrix matrix_;
  bool released_;  // M freed: between matrix_ and krylov_, in the order of construction
  PetscKrylov krylov_;
  PetscProduct product_{matrix_};  // multiply_rows'
};

using Bicgstab = Eigen::BiCGSTAB<Matrix, Eigen::IncompleteLUT<double>>;
using Cg = Eigen::ConjugateGradient<Matrix, Eigen::Lower | Eigen::Upper>;

// y with A^T y = 0 and y_k = 1: (A^T with row k pinned) y = e_k. The pinned
// row's equation holds by itself because the columns of A sum to zero.
Eigen::VectorXd left_null_vector(const Matrix& A, int k) {
  SparseLu lu;
  lu.compute(pin_row(A.transpose(), k));
  if (lu.info() != Eigen::Success)
    throw std::runtime_error("pressure solver: cannot factorise A^T for its null vector: " + lu.lastErrorMessage());
  Eigen::VectorXd e = Eigen::VectorXd::Zero(A.rows());
  e[k] = 1.0;
  return lu.solve(e);
}

// The same y by a PETSc solve of (-A^T with row k pinned) y = e_k (the
// pinned row's sign kept positive for AMG), to 1e-2 of the tolerance; A^T
// is PETSc's transpose of the distributed -A, so no rank needs A's columns.
// A is negated in place for PETSc's copy of -A and restored (exactly), so
// that no Eigen copy of -A is made.
Eigen::VectorXd petsc_left_null_vector(Matrix& A, int k, const RowSplit& layout, PoissonSolverOptions options) {
  options.tolerance = std::max(1e-14, 1e-2 * options.tolerance);
  std::optional<PetscMatrix> negated;
  A *= -1.0;
  try {
    negated.emplace(A, layout);
  } catch (...) {
    A *= -1.0;
    throw;
  }
  A *= -1.0;
  const PetscMatrix pinned(*negated, PetscMatrix::PinnedTranspose{k});
  negated.reset();
  PetscKrylov krylov(pinned, options);
  Eigen::VectorXd e = Eigen::VectorXd::Zero(A.rows());
  e[k] = 1.0;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(A.rows());
  try {
    krylov.solve(e, y);
  } catch (const std::runtime_error& error) {
    throw std::runtime_error(std::string("set-up, the left null vector of A: ") + error.what());
  }
  return y;
}

}  // namespace

PoissonSolver::PoissonSolver(Matrix A, Matrix A_s, const PoissonSolverOptions& settings, Eigen::VectorXd mean_weights,
                             const RowSplit& rows)
    : A_(std::move(A)), mean_weights_(std::move(mean_weights)) {
  const auto start = std::chrono::steady_clock::now();
  if (A_.rows() != A_.cols() || A_.rows() == 0) throw std::invalid_argument("pressure solver: A must be square");
  if (rows.rows() != 0 && rows.rows() != A_.rows()) throw std::invalid_argument("pressure solver: the row split's size");
  const bool petsc_kind = settings.kind == PressureSolver::amg || settings.kind == PressureSolver::gamg ||
                          settings.kind == PressureSolver::mumps;
  if (petsc_kind) petsc_require();  // before PETSc's split is asked for
  if (!petsc_kind && rows.distributed())
    throw std::invalid_argument("pressure solver: Eigen's solvers run on one rank; use amg, gamg or mumps on several");
  n_ = A_.rows();
  split_ = !petsc_kind ? RowSplit::whole(A_.rows()) : rows.rows() != 0 ? rows : RowSplit(A_.rows());
  // On several ranks each keeps its own rows of A alone (a replicated A loses the others).
  if (split_.distributed())
    A_.prune([&](Eigen::Index row, Eigen::Index, double) { return split_.owns(row); });
  const bool is_cg = settings.kind == PressureSolver::cg;
  // amg and gamg take the singular matrix with PETSc's null spaces; the rest pin a row.
  const bool null_spaces = settings.kind == PressureSolver::amg || settings.kind == PressureSolver::gamg;
  Matrix modified;  // the solver's matrix when it is not A itself (cg's A_s, or A with a row pinned)
  bool is_modified = false;
  if (is_cg) {
    if (A_s.rows() != A_.rows() || A_s.cols() != A_.cols()) throw std::invalid_argument("pressure solver: A_s shape");
    const Matrix skew = A_s - Matrix(A_s.transpose());
    if (skew.norm() > 1e-12 * A_s.norm())
      throw std::invalid_argument("pressure solver: cg needs a symmetric A_s (asymmetry " +
                                  std::to_string(skew.norm() / A_s.norm()) + "); use direct or bicgstab");
    lagged_ = (A_ - A_s).pruned();
    modified = std::move(A_s);  // nonsingular: the dummies' couplings are on the right-hand side
    is_modified = true;
  }
  if (singular()) {
    if (mean_weights_.size() != A_.rows()) throw std::invalid_argument("pressure solver: mean weights size");
    mean_weights_.maxCoeff(&pinned_);  // pin a particle that counts in the mean
    row_pinned_ = !is_cg && !null_spaces;
    if (row_pinned_) {
      modified = pin_row(A_, pinned_, split_);
      is_modified = true;
    }
    if (null_spaces) left_null_ = petsc_left_null_vector(A_, pinned_, split_, settings);  // before the solver that takes it
  }
  // A PETSc backend frees the matrix it is given (A_ is then needed no more:
  // where it is, for a pinned row's left null vector, the system is `modified`).
  Matrix& system = is_modified ? modified : A_;
  DirectBackend* direct = nullptr;
  PetscBackend* petsc = nullptr;
  switch (settings.kind) {
    case PressureSolver::direct: {
      auto backend = std::make_unique<DirectBackend>(system);
      direct = backend.get();
      impl_ = std::move(backend);
      break;
    }
    case PressureSolver::bicgstab: impl_ = std::make_unique<KrylovBackend<Bicgstab>>(system, settings, 1.0); break;
    case PressureSolver::cg: impl_ = std::make_unique<KrylovBackend<Cg>>(system, settings, -1.0); break;
    case PressureSolver::amg:
    case PressureSolver::gamg:
    case PressureSolver::mumps: {
      PetscNullSpace null_space;
      null_space.constant = null_spaces && singular();
      null_space.left = left_null_;
      auto backend = std::make_unique<PetscBackend>(system, split_, settings, null_space);
      petsc = backend.get();
      impl_ = std::move(backend);
      break;
    }
  }
  if (singular()) {
    // The left null vector. With the direct solver, from the factorisation of
    // the pinned M = A - e_k (a_k - e_k)^T (a_k^T: row k of A) already made:
    // y with A^T y = 0, y_k = 1 solves M^T y = e_k - a_k exactly (M^T y =
    // A^T y - (a_k - e_k) y_k), so no second factorisation (of A^T) is needed.
    // Checked: if |A^T y| is not small (a failed transpose solve), the
    // factorisation of A^T is used as before.
    // mumps: the same from its factors; amg, gamg: a PETSc solve with A^T.
    // On several ranks row k and the products with A^T are summed over the
    // ranks' rows.
    bool found = false;
    if (direct != nullptr || (petsc != nullptr && row_pinned_)) {
      Eigen::VectorXd rhs = -Eigen::VectorXd(A_.row(pinned_).transpose());  // zero where another rank owns row k
      split_.sum(rhs);
      rhs[pinned_] += 1.0;
      left_null_ = direct != nullptr ? direct->solve_transpose(rhs) : petsc->solve_transpose(rhs);
      Eigen::VectorXd transposed = A_.transpose() * left_null_;
      split_.sum(transposed);
      const double a_norm = std::sqrt(split_.sum(A_.squaredNorm()));
      found = left_null_.allFinite() && transposed.norm() <= 1e-8 * a_norm * left_null_.norm();
    } else if (null_spaces) {
      found = true;  // computed above
    }
    if (!found && split_.distributed())
      throw std::runtime_error("pressure solver: the left null vector of A did not come from the LU factors");
    if (!found) left_null_ = left_null_vector(A_, pinned_);
    shift_ = Eigen::VectorXd::Ones(n_);
    left_null_ /= left_null_.dot(shift_);  // y.z = 1
  }
  if (petsc != nullptr) {
    // The residual through PETSc's copy of the solved matrix; with a pinned
    // row, that row of A is kept apart (on the rank that owns it).
    petsc_residual_ = true;
    if (row_pinned_ && split_.owns(pinned_)) pinned_row_ = A_.row(pinned_);
  } else {
    residual_rows_ = A_;  // the Eigen solvers: one rank, every row
    residual_rows_.makeCompressed();
  }
  Matrix().swap(A_);  // frees A's storage (assigning an empty matrix would keep its allocation)
  setup_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void PoissonSolver::set_compatibility_shift(Eigen::VectorXd z) {
  if (!singular()) return;
  if (z.size() != n_) throw std::invalid_argument("pressure solver: compatibility shift size");
  const double yz = left_null_.dot(z);
  if (!(std::abs(yz) > 0)) throw std::invalid_argument("pressure solver: compatibility shift orthogonal to the null vector");
  left_null_ /= yz;
  shift_ = std::move(z);
}

PoissonSolver::~PoissonSolver() = default;
PoissonSolver::PoissonSolver(PoissonSolver&&) noexcept = default;
PoissonSolver& PoissonSolver::operator=(PoissonSolver&&) noexcept = default;

PoissonSolveStats PoissonSolver::solve(Eigen::VectorXd b, Eigen::VectorXd& q) {
  PoissonSolveStats stats;
  const double b_norm = b.norm();
  if (q.size() != b.size()) q = Eigen::VectorXd::Zero(b.size());
  if (b_norm == 0.0) {
    q.setZero();
    return stats;
  }
  if (singular()) {
    const double incompatible = left_null_.dot(b);  // y.b with y.z = 1
    b -= incompatible * shift_;
    stats.incompatible = std::abs(incompatible) * shift_.norm() / b_norm;
  }
  Eigen::VectorXd system_b = lagged_.size() > 0 ? Eigen::VectorXd(b - lagged_ * q) : b;
  if (row_pinned_) system_b[pinned_] = 0.0;
  stats.iterations = impl_->solve(system_b, q);
  if (singular()) q.array() -= mean_weights_.dot(q);
  Eigen::VectorXd r;  // this rank's rows of A q - b
  if (petsc_residual_) {
    work_.setZero(q.size());
    impl_->multiply_rows(q, work_);  // -M q: M = A but for a pinned row
    r = -work_.segment(split_.first(), split_.size()) - b.segment(split_.first(), split_.size());
    if (row_pinned_ && split_.owns(pinned_)) r[pinned_ - split_.first()] = pinned_row_.dot(q) - b[pinned_];
  } else {
    r = residual_rows_ * q - b;
  }
  stats.residual = std::sqrt(split_.sum(r.squaredNorm())) / b.norm();
  if (!q.allFinite()) throw std::runtime_error("pressure solver: non-finite solution");
  return stats;
}

}  // namespace eisph
