// The layout NLP through Ipopt's TNLP interface (first derivatives from nlp.hpp, the Hessian
// by Ipopt's limited-memory quasi-Newton update).
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <chrono>
#include <cmath>
#include <limits>

#include "solvers/layout/local.hpp"

namespace duet {
namespace {

using Ipopt::Index;
using Ipopt::Number;

class LayoutTnlp : public Ipopt::TNLP {
 public:
  LayoutTnlp(const FixedSequenceNlp& nlp, const Termination& stop, LocalNlpResult& result)
      : nlp_(nlp), stop_(stop), result_(result), x_(nlp.num_variables()) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = nlp_.num_variables();
    m = nlp_.num_constraints();
    nnz_jac = static_cast<Index>(nlp_.jacobian_rows().size());
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l,
                       Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = finite_or(nlp_.x_lo()[i], -kBig);
      x_u[i] = finite_or(nlp_.x_hi()[i], kBig);
    }
    for (Index i = 0; i < m; ++i) {
      g_l[i] = finite_or(nlp_.g_lo()[i], -kBig);
      g_u[i] = finite_or(nlp_.g_hi()[i], kBig);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x) {
      const std::vector<double> s = nlp_.start();
      for (Index i = 0; i < n; ++i) x[i] = s[i];
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = nlp_.objective(load(n, x));
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    std::vector<double> g;
    nlp_.objective_gradient(g);
    for (Index i = 0; i < n; ++i) grad[i] = g[i];
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    std::vector<double> out;
    nlp_.constraints(load(n, x), out);
    for (Index i = 0; i < m; ++i) g[i] = out[i];
    keep_if_best(out);
    return all_finite(out);
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (!values) {
      for (Index e = 0; e < nele; ++e) {
        rows[e] = nlp_.jacobian_rows()[e];
        cols[e] = nlp_.jacobian_cols()[e];
      }
      return true;
    }
    std::vector<double> out;
    nlp_.jacobian(load(n, x), out);
    for (Index e = 0; e < nele; ++e) values[e] = out[e];
    return all_finite(out);
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number, Number, Number, Number,
                             Number, Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    result_.iterations = iter;
    return !stop_.should_stop();
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.x.assign(x, x + n);
    result_.objective = obj;
    // A stopped or failed run ends wherever its last iterate was: an infeasible end gives way
    // to the best feasible point evaluated, a feasible one to a better feasible point.
    if (!best_.empty() && (nlp_violation(nlp_, result_.x) > kFeasible || best_value_ < obj)) {
      result_.x = best_;
      result_.objective = best_value_;
    }
    switch (status) {
      case Ipopt::SUCCESS:
      case Ipopt::STOP_AT_ACCEPTABLE_POINT:
        result_.status = SolveStatus::Optimal;
        result_.message = status == Ipopt::SUCCESS ? "converged" : "acceptable point";
        break;
      case Ipopt::USER_REQUESTED_STOP:
        result_.status = stop_.status_if_stopped(SolveStatus::Feasible);
        result_.message = "stopped";
        break;
      case Ipopt::LOCAL_INFEASIBILITY:
        result_.status = SolveStatus::Infeasible;
        result_.message = "locally infeasible";
        break;
      case Ipopt::MAXITER_EXCEEDED:
        result_.status = SolveStatus::IterationLimit;
        result_.message = "iteration limit";
        break;
      default:
        result_.status = SolveStatus::Feasible;
        result_.message = "ended with Ipopt status " + std::to_string(static_cast<int>(status));
    }
  }

 private:
  static constexpr double kBig = 1e19;  // Ipopt's "no bound"
  static double finite_or(double v, double none) { return std::isfinite(v) ? v : none; }
  static bool all_finite(const std::vector<double>& v) {
    for (double d : v)
      if (!std::isfinite(d)) return false;
    return true;
  }
  static constexpr double kFeasible = 1e-7;
  // Records x_ (just evaluated into g) if it is feasible and the best so far.
  void keep_if_best(const std::vector<double>& g) {
    const double f = nlp_.objective(x_);
    if (!(f < best_value_)) return;
    for (std::size_t i = 0; i < x_.size(); ++i)
      if (x_[i] < nlp_.x_lo()[i] - kFeasible || x_[i] > nlp_.x_hi()[i] + kFeasible) return;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (!(g[i] >= nlp_.g_lo()[i] - kFeasible && g[i] <= nlp_.g_hi()[i] + kFeasible)) return;
    best_ = x_;
    best_value_ = f;
  }
  const std::vector<double>& load(Index n, const Number* x) {
    for (Index i = 0; i < n; ++i) x_[i] = x[i];
    return x_;
  }

  const FixedSequenceNlp& nlp_;
  const Termination& stop_;
  LocalNlpResult& result_;
  std::vector<double> x_;
  std::vector<double> best_;
  double best_value_ = std::numeric_limits<double>::infinity();
};

}  // namespace

LocalNlpResult solve_with_ipopt(const FixedSequenceNlp& nlp, const LocalNlpOptions& options,
                                const Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  LocalNlpResult result;
  result.x = nlp.start();
  result.objective = nlp.objective(result.x);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // no banner on stdout
  o.SetStringValue("hessian_approximation", "limited-memory");
  // A longer quasi-Newton memory than the default 6: on paper102 (111 variables) it converges
  // in about 1 s where 6 pairs took 3000 iterations (19 s).
  o.SetIntegerValue("limited_memory_max_history", 50);
  o.SetNumericValue("tol", options.tolerance);
  o.SetIntegerValue("max_iter", options.max_iterations);
  const double left = stop.remaining_seconds();
  if (std::isfinite(left)) o.SetNumericValue("max_cpu_time", std::max(left, 1e-3));
  // The start is feasible: keep the iterates near it rather than pushed to the centre.
  o.SetNumericValue("bound_push", 1e-8);
  o.SetNumericValue("bound_frac", 1e-8);
  o.SetNumericValue("mu_init", 1e-4);
  if (app->Initialize("") != Ipopt::Solve_Succeeded) {  // "": no ipopt.opt from the cwd
    result.message = "Ipopt did not initialize";
    return result;
  }
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = new LayoutTnlp(nlp, stop, result);
  app->OptimizeTNLP(tnlp);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

double nlp_violation(const FixedSequenceNlp& nlp, const std::vector<double>& x) {
  double worst = 0.0;
  for (int i = 0; i < nlp.num_variables(); ++i)
    worst = std::max({worst, nlp.x_lo()[i] - x[i], x[i] - nlp.x_hi()[i]});
  std::vector<double> g;
  nlp.constraints(x, g);
  for (int i = 0; i < nlp.num_constraints(); ++i) {
    if (!std::isfinite(g[i])) return std::numeric_limits<double>::infinity();
    worst = std::max({worst, nlp.g_lo()[i] - g[i], g[i] - nlp.g_hi()[i]});
  }
  return worst;
}

}  // namespace duet
