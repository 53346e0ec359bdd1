#include "linalg/petsc_krylov.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <sstream>
#include <vector>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "linalg/petsc_error.hpp"

namespace eisph {

namespace {

const char* default_options(PressureSolver kind) {
  switch (kind) {
    // hypre's l1 Gauss-Seidel, forward down and backward up: 9 iterations a step against PETSc's
    // default symmetric hybrid SOR's 8, each cheaper (cavity N = 110: 27 against 37 ms; N = 220:
    // 124 against 173 ms a step), and hypre's choice for parallel runs.
    // Flexible GMRES keeps the preconditioned directions, so the solution
    // needs no last application of the preconditioner, which right-
    // preconditioned GMRES spends on each solve: the same iterates in exact
    // arithmetic, one V-cycle less a solve.
    case PressureSolver::amg:
      return "-ksp_type fgmres -pc_type hypre -pc_hypre_type boomeramg "
             "-pc_hypre_boomeramg_relax_type_down l1-Gauss-Seidel -pc_hypre_boomeramg_relax_type_up backward-l1-Gauss-Seidel";
    case PressureSolver::gamg: return "-ksp_type fgmres -pc_type gamg -pc_gamg_sym_graph true";
    case PressureSolver::mumps: return "-ksp_type preonly -pc_type lu -pc_factor_mat_solver_type mumps";
    default: throw std::invalid_argument(std::string("PetscKrylov: \"") + to_string(kind) + "\" is not a PETSc solver");
  }
}

// A singular A: no exact solve on the coarsest level (it is singular too, and
// an LU of it returns values huge along the constant, which the null-space
// projection then cancels with the round-off of their size: measured, the
// true residual stalled at 1e-2 of |b| while GMRES's own estimate fell to
// 1e-10), but relaxation there.
const char* singular_options(PressureSolver kind) {
  switch (kind) {
    case PressureSolver::amg: return "-pc_hypre_boomeramg_relax_type_coarse symmetric-SOR/Jacobi";
    case PressureSolver::gamg: return "-mg_coarse_ksp_type richardson -mg_coarse_pc_type jacobi -mg_coarse_ksp_max_it 5";
    default: return "";
  }
}

// The solver's options in PETSc's global database for as long as it is set
// up (KSPSetFromOptions, KSPSetUp: every sub-solver a preconditioner makes,
// such as GAMG's levels, reads its options there), then taken out again, so
// that the next solver starts from PETSc's defaults and its own options.
// Each "-name [value]" goes in as "-<prefix>name": first the solver kind's
// defaults, then the caller's (later ones win); a name already in the
// database (PETSC_OPTIONS in the environment) is left as it is. unused()
// names the caller's options that the set-up did not read: misspelt, or not
// options of this solver.
class ScopedOptions {
 public:
  ScopedOptions(const std::string& defaults, const std::string& callers, const std::string& prefix) {
    try {
      insert(defaults, prefix, false);
      insert(callers, prefix, true);
    } catch (...) {
      clear();
      throw;
    }
  }
  ~ScopedOptions() { clear(); }
  ScopedOptions(const ScopedOptions&) = delete;
  ScopedOptions& operator=(const ScopedOptions&) = delete;

  std::vector<std::string> unused() const {
    std::vector<std::string> names;
    for (const std::string& name : callers_) {
      PetscBool used = PETSC_FALSE;
      petsc_check(PetscOptionsUsed(nullptr, name.c_str() + 1, &used), "PetscOptionsUsed");  // the name without its '-'
      if (!used) names.push_back(name);
    }
    return names;
  }

 private:
  void insert(const std::string& text, const std::string& prefix, bool callers) {
    std::istringstream words(text);
    std::vector<std::string> tokens{std::istream_iterator<std::string>(words), {}};
    const auto is_name = [](const std::string& t) {
      return t.size() > 1 && t[0] == '-' && std::isalpha(static_cast<unsigned char>(t[1]));
    };
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      if (!is_name(tokens[i])) throw std::runtime_error("PETSc options: \"" + tokens[i] + "\" is not an option name (\"" + text + "\")");
      const std::string name = "-" + prefix + tokens[i].substr(1);
      const bool has_value = i + 1 < tokens.size() && !is_name(tokens[i + 1]);
      const std::string value = has_value ? tokens[++i] : std::string();
      const bool ours = std::find(set_.begin(), set_.end(), name) != set_.end();
      PetscBool present = PETSC_FALSE;
      if (!ours) petsc_check(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &present), "PetscOptionsHasName");
      if (present) continue;  // from the environment
      petsc_check(PetscOptionsSetValue(nullptr, name.c_str(), has_value ? value.c_str() : nullptr), name.c_str());
      if (!ours) set_.push_back(name);
      if (callers && std::find(callers_.begin(), callers_.end(), name) == callers_.end()) callers_.push_back(name);
    }
  }
  void clear() {
    for (const std::string& name : set_) PetscOptionsClearValue(nullptr, name.c_str());
    set_.clear();
  }

  std::vector<std::string> set_;      // the names this put in
  std::vector<std::string> callers_;  // those of them the caller gave
};

PetscSolverSettings pressure_settings(const PoissonSolverOptions& options, const PetscNullSpace& null_space) {
  // Later options win: the kind's defaults, then the singular extras, then the caller's.
  PetscSolverSettings settings;
  settings.name = std::string(to_string(options.kind)) + " pressure";
  settings.defaults = default_options(options.kind);
  if (null_space.constant) settings.defaults += std::string(" ") + singular_options(options.kind);
  settings.options = options.petsc_options;
  settings.prefix = options.petsc_prefix;
  settings.tolerance = options.tolerance;
  settings.max_iterations = options.max_iterations;
  return settings;
}

}  // namespace

PetscKrylov::PetscKrylov(const PetscMatrix& A, const PoissonSolverOptions& options, const PetscNullSpace& null_space)
    : PetscKrylov(A, pressure_settings(options, null_space), null_space) {}

PetscKrylov::PetscKrylov(const PetscMatrix& A, const PetscSolverSettings& settings, const PetscNullSpace& null_space)
    : A_(A), b_(A), x_(A), y_(A), name_(settings.name), tolerance_(settings.tolerance),
      max_iterations_(settings.max_iterations) {
  const ScopedOptions scoped(settings.defaults, settings.options, settings.prefix);
  try {
    set_up(settings, null_space);
    const std::vector<std::string> unused = scoped.unused();
    if (!unused.empty())
      throw std::invalid_argument(fmt::format(
          "PETSc options not used by the {} solver ({}): {} (misspelt, or not options of this solver; "
          "options read at each solve, such as -ksp_view, work only from PETSC_OPTIONS)",
          settings.name, describe(), fmt::join(unused, ", ")));
  } catch (...) {
    release();  // the destructor does not run after a constructor throws
    throw;
  }
}

void PetscKrylov::set_up(const PetscSolverSettings& settings, const PetscNullSpace& null_space) {
  petsc_check(KSPCreate(PETSC_COMM_WORLD, &ksp_), "KSPCreate");
  petsc_check(KSPSetOptionsPrefix(ksp_, settings.prefix.c_str()), "KSPSetOptionsPrefix");
  petsc_check(KSPSetOperators(ksp_, A_.get(), A_.get()), "KSPSetOperators");
  petsc_check(KSPSetTolerances(ksp_, settings.tolerance, 0.0, PETSC_DEFAULT, settings.max_iterations), "KSPSetTolerances");
  petsc_check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
  KSPType type = nullptr;
  petsc_check(KSPGetType(ksp_, &type), "KSPGetType");
  direct_ = std::string(type) == KSPPREONLY;
  if (!direct_) petsc_check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  if (null_space.constant) set_null_spaces(null_space.left);
  petsc_check(KSPSetUp(ksp_), "KSPSetUp (the preconditioner: AMG hierarchy or LU factors)");
}

PetscKrylov::~PetscKrylov() { release(); }

void PetscKrylov::release() {
  if (ksp_ != nullptr) KSPDestroy(&ksp_);
  if (null_space_ != nullptr) MatNullSpaceDestroy(&null_space_);
  if (transpose_null_space_ != nullptr) MatNullSpaceDestroy(&transpose_null_space_);
}

void PetscKrylov::set_null_spaces(const Eigen::VectorXd& left_null) {  // before KSPSetUp
  petsc_check(MatNullSpaceCreate(PETSC_COMM_WORLD, PETSC_TRUE, 0, nullptr, &null_space_), "MatNullSpaceCreate");
  petsc_check(MatSetNullSpace(A_.get(), null_space_), "MatSetNullSpace");
  if (left_null.size() == 0) return;
  y_.assign(left_null.normalized());
  Vec y = y_.get();
  petsc_check(MatNullSpaceCreate(PETSC_COMM_WORLD, PETSC_FALSE, 1, &y, &transpose_null_space_), "MatNullSpaceCreate");
  petsc_check(MatSetTransposeNullSpace(A_.get(), transpose_null_space_), "MatSetTransposeNullSpace");
}

int PetscKrylov::finish(const char* what) {
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  PetscInt iterations = 0;
  petsc_check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  petsc_check(KSPGetIterationNumber(ksp_, &iterations), "KSPGetIterationNumber");
  if (reason < 0) {
    PetscReal residual = 0;
    KSPGetResidualNorm(ksp_, &residual);
    throw std::runtime_error(fmt::format("{} solver: PETSc {} {} stopped ({}) after {} iterations at residual "
                                         "{:.3g}, tolerance {:.3g} of |b| (max_iterations {})",
                                         name_, describe(), what, KSPConvergedReasons[reason], iterations, residual,
                                         tolerance_, max_iterations_));
  }
  return direct_ ? 0 : static_cast<int>(iterations);
}

int PetscKrylov::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  b_.assign(b);
  // A zero guess is said so, which spares KSP the product A x0 of its first residual.
  const bool zero_guess = x.size() != b.size() || (x.array() == 0.0).all();
  if (zero_guess) petsc_check(VecSet(x_.get(), 0.0), "VecSet");
  else x_.assign(x);
  if (!direct_) petsc_check(KSPSetInitialGuessNonzero(ksp_, zero_guess ? PETSC_FALSE : PETSC_TRUE), "KSPSetInitialGuessNonzero");
  petsc_check(KSPSolve(ksp_, b_.get(), x_.get()), "KSPSolve");
  const int iterations = finish("solve");
  x_.copy_to(x);
  return iterations;
}

double PetscKrylov::residual_norm() const {
  PetscReal residual = 0;
  petsc_check(KSPGetResidualNorm(ksp_, &residual), "KSPGetResidualNorm");
  return static_cast<double>(residual);
}

void PetscKrylov::set_operator(const PetscMatrix& A) {
  if (A.rows() != A_.rows()) throw std::invalid_argument("PetscKrylov: a new operator must have the size of the first");
  petsc_check(KSPSetReusePreconditioner(ksp_, PETSC_TRUE), "KSPSetReusePreconditioner");
  petsc_check(KSPSetOperators(ksp_, A.get(), A_.get()), "KSPSetOperators");
}

void PetscKrylov::set_tolerance(double tolerance) {
  if (tolerance == tolerance_) return;
  petsc_check(KSPSetTolerances(ksp_, tolerance, 0.0, PETSC_DEFAULT, max_iterations_), "KSPSetTolerances");
  tolerance_ = tolerance;
}

int PetscKrylov::solve_transpose(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  b_.assign(b);
  petsc_check(VecSet(x_.get(), 0.0), "VecSet");
  petsc_check(KSPSolveTranspose(ksp_, b_.get(), x_.get()), "KSPSolveTranspose");
  const int iterations = finish("transpose solve");
  x_.copy_to(x);
  return iterations;
}

std::string PetscKrylov::describe() const {
  KSPType type = nullptr;
  KSPGetType(ksp_, &type);
  PC pc = nullptr;
  KSPGetPC(ksp_, &pc);
  PCType pc_type = nullptr;
  PCGetType(pc, &pc_type);
  std::string text = std::string(type != nullptr ? type : "?") + " + " + (pc_type != nullptr ? pc_type : "?");
  if (pc_type != nullptr && std::string(pc_type) == PCLU) {
    MatSolverType solver = nullptr;
    PCFactorGetMatSolverType(pc, &solver);
    if (solver != nullptr) text += std::string(" (") + solver + ")";
  }
  return text;
}

}  // namespace eisph
