// NLopt backends on the same problem: SLSQP with the clearance inequalities and goal
// equalities, or the augmented Lagrangian (AUGLAG) around L-BFGS. NLopt writes inequalities
// as c(x) <= 0, so they are negated.
#include <cmath>
#include <functional>
#include <limits>
#include <nlopt.hpp>

#include "multigoal/core/stopwatch.h"
#include "multigoal/optimisation/backends.h"

namespace multigoal::optimisation {
namespace {

struct Context {
  const TrajectoryProblem* problem;
  bool use_constraints;
  const std::function<bool(const Eigen::VectorXd&, double)>* on_iterate;
  int evaluations = 0;
  double lowest = std::numeric_limits<double>::infinity();  // the lowest cost evaluated
  bool stopped = false;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  Eigen::VectorXd g;
  const double f = c->problem->cost(v, grad != nullptr ? &g : nullptr);
  if (grad != nullptr) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  // NLopt has no iterates of its own: each point that lowers the cost is one.
  if (*c->on_iterate && f < c->lowest) {
    c->lowest = f;
    if (!(*c->on_iterate)(v, f)) {
      c->stopped = true;
      throw nlopt::forced_stop();  // nlopt.hpp's wrapper turns this into a forced stop
    }
  }
  return f;
}

// Rows [first, first + m) of the problem's constraints, times `sign`.
void rows(const Context& c, int first, unsigned m, double sign, double* result, unsigned n,
          const double* x, double* grad) {
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  Eigen::VectorXd values;
  std::vector<Eigen::Triplet<double>> jac;
  c.problem->constraints(v, values, grad != nullptr ? &jac : nullptr);
  for (unsigned r = 0; r < m; ++r) result[r] = sign * values[first + static_cast<int>(r)];
  if (grad == nullptr) return;
  Eigen::Map<Eigen::MatrixXd>(grad, n, m).setZero();  // NLopt: grad[r * n + j], row-major
  for (const auto& t : jac) {
    const int r = t.row() - first;
    if (r < 0 || r >= static_cast<int>(m)) continue;
    grad[static_cast<std::size_t>(r) * n + static_cast<std::size_t>(t.col())] = sign * t.value();
  }
}

void inequalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                  void* data) {
  rows(*static_cast<Context*>(data), 0, m, -1.0, result, n, x, grad);
}

void equalities(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const auto* c = static_cast<Context*>(data);
  rows(*c, c->problem->inequalityCount(), m, 1.0, result, n, x, grad);
}

}  // namespace

SolveResult solveNlopt(const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                       const SolverOptions& options, bool auglag) {
  const Stopwatch clock;
  const auto n = static_cast<unsigned>(problem.variables());
  nlopt::opt opt(auglag ? nlopt::AUGLAG : nlopt::LD_SLSQP, n);
  if (auglag) {
    nlopt::opt local(nlopt::LD_LBFGS, n);
    local.set_ftol_rel(options.tolerance);
    local.set_maxeval(options.max_iterations);
    opt.set_local_optimizer(local);
  }
  const Eigen::VectorXd lo = problem.lowerBounds(), hi = problem.upperBounds();
  opt.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + n));
  opt.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + n));
  Context context{&problem, options.use_constraints, &options.on_iterate};
  opt.set_min_objective(objective, &context);
  if (options.use_constraints && problem.inequalityCount() > 0) {
    opt.add_inequality_mconstraint(
        inequalities, &context,
        std::vector<double>(static_cast<std::size_t>(problem.inequalityCount()), 1e-6));
  }
  if (problem.equalityCount() > 0) {
    opt.add_equality_mconstraint(
        equalities, &context,
        std::vector<double>(static_cast<std::size_t>(problem.equalityCount()), 1e-8));
  }
  opt.set_ftol_rel(options.tolerance);
  opt.set_maxeval(options.max_iterations);
  if (std::isfinite(options.max_seconds)) opt.set_maxtime(options.max_seconds);
  std::vector<double> x(x0.data(), x0.data() + n);
  double f = 0.0;
  SolveResult result;
  try {
    const nlopt::result r = opt.optimize(x, f);
    result.reason = r == nlopt::MAXEVAL_REACHED   ? StopReason::kIterationLimit
                    : r == nlopt::MAXTIME_REACHED ? StopReason::kTimeLimit
                    : r > 0                       ? StopReason::kConverged
                                                  : StopReason::kSolverFailure;
    result.message = "NLopt result " + std::to_string(static_cast<int>(r));
  } catch (const nlopt::forced_stop&) {
    result.reason = context.stopped ? StopReason::kStoppedByCaller : StopReason::kSolverFailure;
    result.message = "NLopt forced stop";
  } catch (const nlopt::roundoff_limited& e) {
    result.reason = StopReason::kSolverFailure;
    result.message = std::string("NLopt: roundoff limited: ") + e.what();
  } catch (const std::exception& e) {
    result.reason = StopReason::kSolverFailure;
    result.message = std::string("NLopt: ") + e.what();
  }
  result.converged = result.reason == StopReason::kConverged;
  result.x = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  result.cost = problem.cost(result.x, nullptr);
  result.iterations = context.evaluations;
  result.evaluations = context.evaluations;
  result.seconds = clock.seconds();
  return result;
}

}  // namespace multigoal::optimisation
