// Ceres backend: the penalty form. Residuals r with 1/2 |r|^2 = F_s + F_o: sqrt(w_v) times the
// velocity differences, sqrt(w_a) times the acceleration differences, and sqrt(2 F_o) for the
// obstacle and self-collision terms; the end point fixed (discrete mode only).
// Levenberg-Marquardt with a dense QR solver; bounds from the joint-limit profile.
#include <ceres/ceres.h>
#include <algorithm>

#include <cmath>

#include "multigoal/core/errors.h"
#include "multigoal/core/stopwatch.h"
#include "multigoal/kinematics/forward_kinematics.h"
#include "multigoal/optimisation/backends.h"

namespace multigoal::optimisation {
namespace {

// weight * (sum_i coefficient_i * q_i) over 2 or 3 consecutive waypoints.
class DifferenceCost : public ceres::CostFunction {
 public:
  DifferenceCost(std::vector<double> coefficients, double weight)
      : coefficients_(std::move(coefficients)), scale_(std::sqrt(weight)) {
    set_num_residuals(6);
    for (std::size_t i = 0; i < coefficients_.size(); ++i)
      mutable_parameter_block_sizes()->push_back(6);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    for (int j = 0; j < 6; ++j) {
      residuals[j] = 0.0;
      for (std::size_t i = 0; i < coefficients_.size(); ++i) {
        residuals[j] += scale_ * coefficients_[i] * parameters[i][j];
      }
    }
    if (jacobians == nullptr) return true;
    for (std::size_t i = 0; i < coefficients_.size(); ++i) {
      if (jacobians[i] == nullptr) continue;
      Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>> J(jacobians[i]);
      J = Eigen::Matrix<double, 6, 6>::Identity() * (scale_ * coefficients_[i]);
    }
    return true;
  }

 private:
  std::vector<double> coefficients_;
  double scale_;
};

// The obstacle and self-collision cost as one residual, r = sqrt(2 F_o), over every interior
// waypoint (the problem's own F_o, with its segment check points): dr = grad F_o / r.
class ObstacleCost : public ceres::CostFunction {
 public:
  explicit ObstacleCost(const TrajectoryProblem& problem) : problem_(problem) {
    set_num_residuals(1);
    for (int t = 1; t < problem.segments(); ++t) mutable_parameter_block_sizes()->push_back(6);
  }
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const int blocks = problem_.segments() - 1;
    Eigen::VectorXd x(6 * blocks);
    for (int t = 0; t < blocks; ++t) {
      x.segment<6>(6 * t) = Eigen::Map<const Configuration>(parameters[t]);
    }
    Eigen::VectorXd gradient = Eigen::VectorXd::Zero(x.size());
    const double f = problem_.obstacles(x, jacobians != nullptr ? &gradient : nullptr);
    const double r = std::sqrt(2.0 * std::max(f, 0.0));
    residuals[0] = r;
    if (jacobians == nullptr) return true;
    for (int t = 0; t < blocks; ++t) {
      if (jacobians[t] == nullptr) continue;
      for (int j = 0; j < 6; ++j) jacobians[t][j] = r > 0.0 ? gradient[6 * t + j] / r : 0.0;
    }
    return true;
  }

 private:
  const TrajectoryProblem& problem_;
};

// on_iterate from Ceres' iteration callback, at each accepted step (and the initial point).
class IterateCallback : public ceres::IterationCallback {
 public:
  IterateCallback(const std::function<bool(const Eigen::VectorXd&, double)>& on_iterate,
                  const TrajectoryProblem& problem, std::function<Eigen::VectorXd()> state)
      : on_iterate_(on_iterate), problem_(problem), state_(std::move(state)) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& summary) override {
    if (!summary.step_is_successful) return ceres::SOLVER_CONTINUE;
    const Eigen::VectorXd x = state_();
    if (on_iterate_(x, problem_.cost(x, nullptr))) return ceres::SOLVER_CONTINUE;
    stopped = true;
    return ceres::SOLVER_ABORT;
  }
  bool stopped = false;

 private:
  const std::function<bool(const Eigen::VectorXd&, double)>& on_iterate_;
  const TrajectoryProblem& problem_;
  std::function<Eigen::VectorXd()> state_;
};

}  // namespace

SolveResult solveCeres(const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                       const SolverOptions& options) {
  if (problem.continuous()) {
    throw InvalidArgument("the Ceres backend solves the discrete mode only (end point fixed)");
  }
  const Stopwatch clock;
  const int n = problem.segments();
  Path q = problem.path(x0);  // q[0] start, q[n] end: held constant
  ceres::Problem cp;
  const ProblemOptions& po = problem.options();
  for (int t = 0; t < n; ++t) {
    cp.AddResidualBlock(new DifferenceCost({-1.0, 1.0}, po.velocity_weight), nullptr,
                        q[static_cast<std::size_t>(t)].data(),
                        q[static_cast<std::size_t>(t + 1)].data());
  }
  for (int t = 1; t < n; ++t) {
    double* a = q[static_cast<std::size_t>(t - 1)].data();
    double* b = q[static_cast<std::size_t>(t)].data();
    double* c = q[static_cast<std::size_t>(t + 1)].data();
    cp.AddResidualBlock(new DifferenceCost({1.0, -2.0, 1.0}, po.acceleration_weight), nullptr, a, b,
                        c);
  }
  std::vector<double*> interior;
  for (int t = 1; t < n; ++t) interior.push_back(q[static_cast<std::size_t>(t)].data());
  cp.AddResidualBlock(new ObstacleCost(problem), nullptr, interior);
  cp.SetParameterBlockConstant(q.front().data());
  cp.SetParameterBlockConstant(q.back().data());
  const Eigen::VectorXd lo = problem.lowerBounds(), hi = problem.upperBounds();
  for (int t = 1; t < n; ++t) {
    for (int j = 0; j < 6; ++j) {
      cp.SetParameterLowerBound(q[static_cast<std::size_t>(t)].data(), j, lo[6 * (t - 1) + j]);
      cp.SetParameterUpperBound(q[static_cast<std::size_t>(t)].data(), j, hi[6 * (t - 1) + j]);
    }
  }
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = options.tolerance;
  if (std::isfinite(options.max_seconds)) so.max_solver_time_in_seconds = options.max_seconds;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  // Iterates for on_iterate: the accepted steps, read from the parameter blocks Ceres updates
  // before each callback.
  auto interiorState = [&] {
    Eigen::VectorXd x(problem.variables());
    for (int t = 1; t < n; ++t) x.segment<6>(6 * (t - 1)) = q[static_cast<std::size_t>(t)];
    return x;
  };
  IterateCallback callback(options.on_iterate, problem, interiorState);
  if (options.on_iterate) {
    so.update_state_every_iteration = true;
    so.callbacks.push_back(&callback);
  }
  ceres::Solver::Summary summary;
  ceres::Solve(so, &cp, &summary);
  SolveResult result;
  result.x.resize(problem.variables());
  for (int t = 1; t < n; ++t) result.x.segment<6>(6 * (t - 1)) = q[static_cast<std::size_t>(t)];
  result.cost = problem.cost(result.x, nullptr);
  result.iterations = static_cast<int>(summary.iterations.size());
  result.evaluations =
      std::max(0, summary.num_residual_evaluations) + std::max(0, summary.num_jacobian_evaluations);
  result.reason = summary.termination_type == ceres::CONVERGENCE      ? StopReason::kConverged
                  : summary.termination_type == ceres::NO_CONVERGENCE ? StopReason::kIterationLimit
                  : callback.stopped                                  ? StopReason::kStoppedByCaller
                                                                      : StopReason::kSolverFailure;
  // NO_CONVERGENCE is either limit: the iterations (iteration 0 included) tell which.
  if (summary.termination_type == ceres::NO_CONVERGENCE &&
      static_cast<int>(summary.iterations.size()) <= so.max_num_iterations) {
    result.reason = StopReason::kTimeLimit;
  }
  result.converged = result.reason == StopReason::kConverged;
  result.message = summary.message;
  result.seconds = clock.seconds();
  return result;
}

std::optional<Backend> parseBackend(const std::string& text) {
  if (text == "ipopt") return Backend::kIpopt;
  if (text == "nlopt") return Backend::kNloptSlsqp;
  if (text == "nlopt-auglag") return Backend::kNloptAuglag;
  if (text == "ceres") return Backend::kCeres;
  return std::nullopt;
}

const char* toString(Backend backend) {
  switch (backend) {
    case Backend::kIpopt:
      return "ipopt";
    case Backend::kNloptSlsqp:
      return "nlopt";
    case Backend::kNloptAuglag:
      return "nlopt-auglag";
    case Backend::kCeres:
      return "ceres";
  }
  return "?";
}

const char* toString(StopReason reason) {
  switch (reason) {
    case StopReason::kConverged:
      return "converged";
    case StopReason::kIterationLimit:
      return "iteration limit";
    case StopReason::kTimeLimit:
      return "time limit";
    case StopReason::kInfeasible:
      return "infeasible";
    case StopReason::kStoppedByCaller:
      return "stopped by the caller";
    case StopReason::kSolverFailure:
      return "solver failure";
  }
  return "?";
}

std::string SolveResult::describe() const {
  if (reason == StopReason::kConverged || message.empty()) return toString(reason);
  return std::string(toString(reason)) + " (" + message + ")";
}

SolveResult solve(Backend backend, const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                  const SolverOptions& options) {
  switch (backend) {
    case Backend::kIpopt:
      return solveIpopt(problem, x0, options);
    case Backend::kNloptSlsqp:
      return solveNlopt(problem, x0, options, false);
    case Backend::kNloptAuglag:
      return solveNlopt(problem, x0, options, true);
    case Backend::kCeres:
      return solveCeres(problem, x0, options);
  }
  return {};
}

}  // namespace multigoal::optimisation
