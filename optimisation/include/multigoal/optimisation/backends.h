#pragma once
/// \file
/// \brief The solver backends of TrajectoryProblem. Each takes the same problem and start point
/// and says how it stopped.

#include <Eigen/Core>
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
  double max_seconds = 10.0;
  bool use_constraints = true;  ///< Clearance inequalities (Ipopt, NLopt); goal equalities always.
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
