#pragma once
/// \file
/// \brief The solver backends of TrajectoryProblem. Each takes the same problem and start point
/// and says how it stopped.

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "multigoal/optimisation/trajectory_problem.h"

namespace multigoal::optimisation {

enum class Backend {
  kIpopt,        ///< Interior point, sparse constraint Jacobians and banded Hessian, MUMPS.
  kNloptSlsqp,   ///< NLopt SLSQP with the same constraints.
  kNloptAuglag,  ///< NLopt augmented Lagrangian around L-BFGS.
  kCeres,        ///< Ceres Levenberg-Marquardt on the penalty form (discrete mode only).
};
std::optional<Backend> parseBackend(
    const std::string& text);  ///< ipopt, nlopt, nlopt-auglag, ceres
const char* toString(Backend backend);
/// \brief Whether `backend` solves the constrained form (SolverOptions::use_constraints): Ipopt
/// and NLopt do; Ceres solves the penalty form only and ignores the flag.
inline bool takesConstraints(Backend backend) { return backend != Backend::kCeres; }

/// \brief Ipopt's second derivatives.
enum class HessianApproximation {
  kBanded,         ///< The problem's banded Hessian (TrajectoryProblem::cost, BandedHessian).
  kLimitedMemory,  ///< Ipopt's L-BFGS, from gradients alone.
};

struct SolverOptions {
  int max_iterations = 100;
  /// \brief Relative change of the cost at which a solve stops: NLopt's ftol_rel, Ipopt's
  /// acceptable objective change (relative to max(1, |cost|), over 3 iterations; also its
  /// tol), Ceres' function tolerance.
  double tolerance = 1e-4;
  /// \brief A wall-clock limit only when asked for: an iteration budget means iterations only,
  /// so that runs are the same on a slow machine (Ipopt's default CPU cap of 10 s stopped
  /// starts early under sanitizers and broke an iteration sweep's bit-identity).
  double max_seconds = std::numeric_limits<double>::infinity();
  /// \brief Clearance and segment-length inequalities (Ipopt, NLopt); the goal equalities are
  /// always kept. Off by default: the penalty form (CHOMP's) is as successful on the tasks and
  /// faster with Ipopt (docs/benchmarks.md).
  bool use_constraints = false;
  /// \brief Sees each iterate with its cost, on every backend: Ipopt's accepted iterates (its
  /// intermediate callback), Ceres' (an iteration callback), and for NLopt, which reports no
  /// iterates, each evaluated point that lowers the cost below every earlier one. A caller
  /// keeps the best one that passes its own test; returning false stops the solver
  /// (StopReason::kStoppedByCaller).
  std::function<bool(const Eigen::VectorXd& x, double cost)> on_iterate;
  /// \brief Ipopt only; the others use gradients (L-BFGS, SLSQP) or the penalty form's
  /// residual Jacobians (Ceres).
  HessianApproximation hessian = HessianApproximation::kBanded;
};

/// \brief How a solve ended, in the same words for every backend; the solver's own are in
/// SolveResult::message.
enum class StopReason {
  kConverged,        ///< The tolerance met (Ipopt: also its acceptable level).
  kIterationLimit,   ///< max_iterations reached (NLopt: its evaluation limit).
  kTimeLimit,        ///< max_seconds reached.
  kInfeasible,       ///< The solver found the constraints locally infeasible.
  kStoppedByCaller,  ///< on_iterate returned false.
  kSolverFailure,    ///< Anything else: a numerical failure or an error in the solver.
};
const char* toString(StopReason reason);  ///< "converged", "iteration limit", ...

struct SolveResult {
  bool converged = false;  ///< reason == kConverged
  StopReason reason = StopReason::kSolverFailure;
  std::string message;  ///< The solver's own words for how it ended.
  Eigen::VectorXd x;
  double cost = 0.0;
  /// \brief Ipopt's and Ceres' iterations; NLopt, which has none, its objective evaluations.
  int iterations = 0;
  /// \brief Cost evaluations: Ipopt's and NLopt's each with its gradient (and Ipopt's with
  /// its banded Hessian), Ceres' residual evaluations with or without their Jacobians.
  int evaluations = 0;
  double seconds = 0.0;
  /// \brief "converged", or the reason and the solver's message: "solver failure (...)".
  std::string describe() const;
};

SolveResult solve(Backend backend, const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                  const SolverOptions& options);

SolveResult solveIpopt(const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                       const SolverOptions& options);
SolveResult solveNlopt(const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                       const SolverOptions& options, bool auglag);
SolveResult solveCeres(const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                       const SolverOptions& options);

}  // namespace multigoal::optimisation
