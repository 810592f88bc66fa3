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
  kIpopt,        ///< Interior point, exact sparse constraint Jacobians, L-BFGS Hessian, MUMPS.
  kNloptSlsqp,   ///< NLopt SLSQP with the same constraints.
  kNloptAuglag,  ///< NLopt augmented Lagrangian around L-BFGS.
  kCeres,        ///< Ceres Levenberg-Marquardt on the penalty form (discrete mode only).
};
std::optional<Backend> parseBackend(
    const std::string& text);  ///< ipopt, nlopt, nlopt-auglag, ceres
const char* toString(Backend backend);

struct SolverOptions {
  int max_iterations = 100;
  double tolerance = 1e-4;  ///< Relative tolerance on the cost (and Ipopt's tol).
  /// \brief A wall-clock limit only when asked for: an iteration budget means iterations only,
  /// so that runs are the same on a slow machine (Ipopt's default CPU cap of 10 s stopped
  /// starts early under sanitizers and broke an iteration sweep's bit-identity).
  double max_seconds = std::numeric_limits<double>::infinity();
  /// \brief Clearance and segment-length inequalities (Ipopt, NLopt); the goal equalities are
  /// always kept. Off by default: the penalty form (CHOMP's) is as successful on the tasks and
  /// about 3 times faster with Ipopt (bench_optimiser --constraints 0|1).
  bool use_constraints = false;
  /// \brief Sees each accepted iterate (Ipopt: from its intermediate callback) with its cost,
  /// so that a caller can keep the best one that passes its own test; returning false stops
  /// the solver.
  std::function<bool(const Eigen::VectorXd& x, double cost)> on_iterate;
};

struct SolveResult {
  bool converged = false;
  Eigen::VectorXd x;
  double cost = 0.0;
  int iterations = 0;
  double seconds = 0.0;
  std::string stop_reason;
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
