// NLopt backends on the same problem: SLSQP with the clearance inequalities and goal
// equalities, or the augmented Lagrangian (AUGLAG) around L-BFGS. NLopt writes inequalities
// as c(x) <= 0, so they are negated.
#include <chrono>
#include <cmath>
#include <nlopt.hpp>

#include "multigoal/optimisation/backends.h"

namespace multigoal::optimisation {
namespace {

struct Context {
  const TrajectoryProblem* problem;
  bool use_constraints;
  int evaluations = 0;
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  const Eigen::Map<const Eigen::VectorXd> v(x, n);
  if (grad == nullptr) return c->problem->cost(v, nullptr);
  Eigen::VectorXd g;
  const double f = c->problem->cost(v, &g);
  Eigen::Map<Eigen::VectorXd>(grad, n) = g;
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
  const auto begin = std::chrono::steady_clock::now();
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
  Context context{&problem, options.use_constraints};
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
    result.converged = r == nlopt::SUCCESS || r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED;
    result.stop_reason = r == nlopt::MAXEVAL_REACHED   ? "evaluation limit"
                         : r == nlopt::MAXTIME_REACHED ? "time limit"
                                                       : "converged";
  } catch (const std::exception& e) {
    result.stop_reason = std::string("NLopt: ") + e.what();
  }
  result.x = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  result.cost = problem.cost(result.x, nullptr);
  result.iterations = context.evaluations;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return result;
}

}  // namespace multigoal::optimisation
