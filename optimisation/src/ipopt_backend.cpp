// Ipopt backend: TrajectoryProblem as an Ipopt::TNLP. The constraint Jacobian's structure and
// values come from one callback (TrajectoryProblem::constraints, whose triplets follow
// constraintPattern's order). The Hessian of the Lagrangian is the problem's banded one
// (exact smoothness, Gauss-Newton obstacle terms, the constraints' as addConstraintHessian
// gives them), computed with each cost evaluation, or, when asked for, Ipopt's L-BFGS
// approximation. MUMPS solves the linear systems (the solver Debian's Ipopt has). Options
// used: tol, the acceptable-point test (below), max_iter, max_cpu_time,
// hessian_approximation, linear_solver mumps, print_level 0, sb yes.
#include <algorithm>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <limits>

#include "multigoal/core/stopwatch.h"
#include "multigoal/optimisation/backends.h"

namespace multigoal::optimisation {
namespace {

class TrajectoryNlp : public Ipopt::TNLP {
 public:
  TrajectoryNlp(const TrajectoryProblem& problem, const Eigen::VectorXd& x0, bool constraints,
                bool hessian, std::function<bool(const Eigen::VectorXd&, double)> on_iterate)
      : problem_(problem),
        x0_(x0),
        use_constraints_(constraints),
        use_hessian_(hessian),
        on_iterate_(std::move(on_iterate)) {
    if (use_hessian_) {
      hessian_ = problem_.emptyHessian();
      hessian_pattern_ = hessian_.pattern();
    }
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
    nnz_h_lag = static_cast<Ipopt::Index>(hessian_pattern_.size());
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
    update(n, x, new_x, false);
    f = cost_;
    return true;
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad) override {
    update(n, x, new_x, true);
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

  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool, Ipopt::Index nele_hess,
              Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (!use_hessian_) return false;
    if (values == nullptr) {
      for (Ipopt::Index e = 0; e < nele_hess; ++e) {
        rows[e] = hessian_pattern_[static_cast<std::size_t>(e)].first;
        cols[e] = hessian_pattern_[static_cast<std::size_t>(e)].second;
      }
      return true;
    }
    update(n, x, new_x, true);
    std::fill(values, values + nele_hess, 0.0);
    hessian_.addValuesTo(obj_factor, values);
    if (m > 0 && lambda != nullptr) {
      // The multipliers of every constraint row, zero for the inequalities left out.
      const int skip = use_constraints_ ? 0 : problem_.inequalityCount();
      Eigen::VectorXd all =
          Eigen::VectorXd::Zero(problem_.inequalityCount() + problem_.equalityCount());
      for (Ipopt::Index r = 0; r < m; ++r) all[skip + r] = lambda[r];
      BandedHessian constraints = problem_.emptyHessian();
      problem_.addConstraintHessian(Eigen::Map<const Eigen::VectorXd>(x, n), all, constraints);
      constraints.addValuesTo(1.0, values);
    }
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
  int evaluations_ = 0;

 private:
  int rows() const {
    return (use_constraints_ ? problem_.inequalityCount() : 0) + problem_.equalityCount();
  }
  // The cost alone at a trial point (most of a line search's points are rejected), with its
  // gradient and Hessian once they are asked for there.
  void update(Ipopt::Index n, const Ipopt::Number* x, bool new_x, bool derivatives) {
    if (new_x) have_cost_ = have_derivatives_ = have_constraints_ = false;
    if (have_derivatives_ || (have_cost_ && !derivatives)) return;
    const Eigen::Map<const Eigen::VectorXd> v(x, n);
    if (derivatives) {
      cost_ = problem_.cost(v, &gradient_, use_hessian_ ? &hessian_ : nullptr);
      have_derivatives_ = true;
    } else {
      cost_ = problem_.cost(v, nullptr);
    }
    ++evaluations_;
    last_x_ = v;
    have_cost_ = true;
  }
  void updateConstraints(Ipopt::Index n, const Ipopt::Number* x, bool new_x) {
    if (new_x) have_cost_ = have_derivatives_ = have_constraints_ = false;
    if (have_constraints_) return;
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
  bool use_hessian_;
  BandedHessian hessian_;  // the cost's, at last_x_
  std::vector<std::pair<int, int>> hessian_pattern_;
  std::function<bool(const Eigen::VectorXd&, double)> on_iterate_;
  Eigen::VectorXd last_x_;
  std::vector<std::pair<int, int>> pattern_;
  bool have_cost_ = false, have_derivatives_ = false, have_constraints_ = false;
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
  const Stopwatch clock;
  Ipopt::SmartPtr<TrajectoryNlp> nlp =
      new TrajectoryNlp(problem, x0, options.use_constraints,
                        options.hessian == HessianApproximation::kBanded, options.on_iterate);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue(
      "hessian_approximation",
      options.hessian == HessianApproximation::kBanded ? "exact" : "limited-memory");
  app->Options()->SetStringValue("linear_solver", "mumps");
  app->Options()->SetNumericValue("tol", options.tolerance);
  // Stopping: Ipopt's own test is on the dual infeasibility, which with a distance field's
  // piecewise-smooth gradients stays near 0.1 at a minimum, so a start ran to max_iter with
  // its cost settled 60 iterations before. It stops instead at an "acceptable" point: the
  // cost changing by less than `tolerance` times max(1, |cost|) over kSettledIterations
  // iterations in a row (or at once when a line search fails at such a point: Ipopt's own
  // rule), the constraints met to 1e-6 and complementarity to Ipopt's default, whatever the
  // dual infeasibility (acceptable_tol out of reach). 3 iterations rather than 5 or 10: as
  // successful and faster (docs/benchmarks.md).
  constexpr int kSettledIterations = 3;
  app->Options()->SetNumericValue("acceptable_tol", 1e20);
  app->Options()->SetNumericValue("acceptable_obj_change_tol", options.tolerance);
  app->Options()->SetIntegerValue("acceptable_iter", kSettledIterations);
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", 1e-6);
  // The restoration phase takes these too (Ipopt falls back from resto.* to them). Keeping
  // its old test there (resto.acceptable_tol 10 tol, no objective-change test) was tried and
  // not kept: it solved fewer constrained queries (docs/benchmarks.md).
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
  result.seconds = clock.seconds();
  result.x = nlp->solution_.size() == x0.size() ? nlp->solution_ : x0;
  result.cost = nlp->final_cost_;
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics(); IsValid(stats)) {
    result.iterations = stats->IterationCount();
  }
  result.evaluations = nlp->evaluations_;
  result.reason = reasonOf(nlp->status_);
  result.message = messageOf(nlp->status_);
  result.converged = result.reason == StopReason::kConverged;
  return result;
}

}  // namespace multigoal::optimisation
