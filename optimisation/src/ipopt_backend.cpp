// Ipopt backend: TrajectoryProblem as an Ipopt::TNLP. The constraint Jacobian's structure and
// values come from one callback (TrajectoryProblem::constraints, whose triplets follow
// constraintPattern's order); the Hessian is Ipopt's L-BFGS approximation; MUMPS solves the
// linear systems (the solver Debian's Ipopt has). Options used: tol, max_iter, max_cpu_time,
// hessian_approximation limited-memory, linear_solver mumps, print_level 0, sb yes.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <limits>

#include "multigoal/optimisation/backends.h"

namespace multigoal::optimisation {
namespace {

class TrajectoryNlp : public Ipopt::TNLP {
 public:
  TrajectoryNlp(const TrajectoryProblem& problem, const Eigen::VectorXd& x0, bool constraints,
                std::function<bool(const Eigen::VectorXd&, double)> on_iterate)
      : problem_(problem),
        x0_(x0),
        use_constraints_(constraints),
        on_iterate_(std::move(on_iterate)) {
    if (use_constraints_) {
      pattern_ = problem_.constraintPattern();
    } else {
      // Goal equalities only: the pattern rows after the inequalities, renumbered from 0.
      const int skip = problem_.inequalityCount();
      for (const auto& [r, c] : problem_.constraintPattern()) {
        if (r >= skip) pattern_.emplace_back(r - skip, c);
      }
    }
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = problem_.variables();
    m = rows();
    nnz_jac_g = static_cast<Ipopt::Index>(pattern_.size());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    const Eigen::VectorXd lo = problem_.lowerBounds(), hi = problem_.upperBounds();
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = lo[i];
      x_u[i] = hi[i];
    }
    const int inequalities = use_constraints_ ? problem_.inequalityCount() : 0;
    for (Ipopt::Index r = 0; r < m; ++r) {
      g_l[r] = 0.0;
      g_u[r] = r < inequalities ? 2e19 : 0.0;  // 2e19: Ipopt's "no upper bound"
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool, Ipopt::Number* x, bool, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) override {
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = x0_[i];
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override {
    update(n, x, new_x);
    f = cost_;
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad) override {
    update(n, x, new_x);
    for (Ipopt::Index i = 0; i < n; ++i) grad[i] = gradient_[i];
    return true;
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override {
    updateConstraints(n, x, new_x);
    for (Ipopt::Index r = 0; r < m; ++r) g[r] = values_[r];
    return true;
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index,
                  Ipopt::Index nele, Ipopt::Index* rows, Ipopt::Index* cols,
                  Ipopt::Number* values) override {
    if (values == nullptr) {
      for (Ipopt::Index e = 0; e < nele; ++e) {
        rows[e] = pattern_[static_cast<std::size_t>(e)].first;
        cols[e] = pattern_[static_cast<std::size_t>(e)].second;
      }
      return true;
    }
    updateConstraints(n, x, new_x);
    for (Ipopt::Index e = 0; e < nele; ++e) values[e] = jacobian_[static_cast<std::size_t>(e)];
    return true;
  }

  // Ipopt 3.11 does not hand out the iterate here; the point of the last cost evaluation is
  // the accepted iterate when its cost is the iteration's objective (it is after a line search
  // that accepted its first trial, the common case), and only then is it reported.
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number obj_value,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    if (!on_iterate_ || !have_cost_) return true;
    if (std::abs(cost_ - obj_value) > 1e-12 * std::max(1.0, std::abs(obj_value))) return true;
    return on_iterate_(last_x_, cost_);
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    solution_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    final_cost_ = obj;
  }

  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  Eigen::VectorXd solution_;
  double final_cost_ = 0.0;

 private:
  int rows() const {
    return (use_constraints_ ? problem_.inequalityCount() : 0) + problem_.equalityCount();
  }
  void update(Ipopt::Index n, const Ipopt::Number* x, bool new_x) {
    if (!new_x && have_cost_) return;
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    cost_ = problem_.cost(v, &gradient_);
    last_x_ = v;
    have_cost_ = true;
    have_constraints_ = have_constraints_ && !new_x;
  }
  void updateConstraints(Ipopt::Index n, const Ipopt::Number* x, bool new_x) {
    if (!new_x && have_constraints_) return;
    if (new_x) have_cost_ = false;
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    Eigen::VectorXd all;
    std::vector<Eigen::Triplet<double>> triplets;
    problem_.constraints(v, all, &triplets);
    const int skip = use_constraints_ ? 0 : problem_.inequalityCount();
    values_ = all.tail(all.size() - skip);
    jacobian_.clear();
    for (const auto& t : triplets) {
      if (t.row() >= skip) jacobian_.push_back(t.value());
    }
    have_constraints_ = true;
  }

  const TrajectoryProblem& problem_;
  Eigen::VectorXd x0_;
  bool use_constraints_;
  std::function<bool(const Eigen::VectorXd&, double)> on_iterate_;
  Eigen::VectorXd last_x_;
  std::vector<std::pair<int, int>> pattern_;
  bool have_cost_ = false, have_constraints_ = false;
  double cost_ = 0.0;
  Eigen::VectorXd gradient_;
  Eigen::VectorXd values_;
  std::vector<double> jacobian_;
};

// Ipopt's outcome in the backends' common terms, and in Ipopt's own words.
StopReason reasonOf(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return StopReason::kConverged;
    case Ipopt::MAXITER_EXCEEDED:
      return StopReason::kIterationLimit;
    case Ipopt::CPUTIME_EXCEEDED:
      return StopReason::kTimeLimit;
    case Ipopt::LOCAL_INFEASIBILITY:
      return StopReason::kInfeasible;
    case Ipopt::USER_REQUESTED_STOP:
      return StopReason::kStoppedByCaller;
    default:
      return StopReason::kSolverFailure;
  }
}

const char* messageOf(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return "optimal solution found";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "acceptable point";
    case Ipopt::MAXITER_EXCEEDED:
      return "maximum iterations exceeded";
    case Ipopt::CPUTIME_EXCEEDED:
      return "maximum CPU time exceeded";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "converged to a locally infeasible point";
    case Ipopt::RESTORATION_FAILURE:
      return "restoration failed";
    case Ipopt::USER_REQUESTED_STOP:
      return "stopped by the user";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "error in step computation";
    default:
      return "failed";
  }
}

}  // namespace

SolveResult solveIpopt(const TrajectoryProblem& problem, const Eigen::VectorXd& x0,
                       const SolverOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  Ipopt::SmartPtr<TrajectoryNlp> nlp =
      new TrajectoryNlp(problem, x0, options.use_constraints, options.on_iterate);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("linear_solver", "mumps");
  app->Options()->SetNumericValue("tol", options.tolerance);
  app->Options()->SetNumericValue("acceptable_tol", 10.0 * options.tolerance);
  app->Options()->SetIntegerValue("max_iter", options.max_iterations);
  if (std::isfinite(options.max_seconds)) {
    app->Options()->SetNumericValue("max_cpu_time", options.max_seconds);
  } else {
    app->Options()->SetNumericValue("max_cpu_time", 1e20);  // Ipopt's own default is 1e6 s
  }
  SolveResult result;
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.message = "Ipopt failed to initialise";
    return result;
  }
  app->OptimizeTNLP(nlp);  // its outcome: nlp->status_, from finalize_solution
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  result.x = nlp->solution_.size() == x0.size() ? nlp->solution_ : x0;
  result.cost = nlp->final_cost_;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); IsValid(stats)) {
    result.iterations = stats->IterationCount();
  }
  result.reason = reasonOf(nlp->status_);
  result.message = messageOf(nlp->status_);
  result.converged = result.reason == StopReason::kConverged;
  return result;
}

}  // namespace multigoal::optimisation
