// The layout NLP through NLopt's SLSQP: the same functions as Ipopt sees, each two-sided row
// split into g - hi <= 0 and lo - g <= 0, the sparse Jacobian spread into NLopt's dense one.
// Used as the independent check of the Ipopt stage (tests) and as --local slsqp.
#include <chrono>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <string>

#include "core/errors.hpp"

#include "solvers/layout/local.hpp"

namespace duet {
namespace {

struct SlsqpData {
  const FixedSequenceNlp* nlp;
  const Termination* stop;
  nlopt::opt* opt;
  std::vector<std::pair<int, double>> rows;  // (NLP row, sign): sign * (g - bound) <= 0
  std::vector<double> bound;
  // The best point within 1e-7 of feasibility, kept by the objective (SLSQP's last iterate
  // need not be its best one when it is stopped).
  std::vector<double> best;
  double best_value = std::numeric_limits<double>::infinity();
};

double objective(unsigned n, const double* x, double* grad, void* data) {
  auto& d = *static_cast<SlsqpData*>(data);
  if (d.stop->should_stop()) d.opt->force_stop();
  if (grad) {
    std::vector<double> g;
    d.nlp->objective_gradient(g);
    for (unsigned i = 0; i < n; ++i) grad[i] = g[i];
  }
  const std::vector<double> v(x, x + n);
  const double f = d.nlp->objective(v);
  if (f < d.best_value && nlp_violation(*d.nlp, v) <= 1e-7) {
    d.best_value = f;
    d.best = v;
  }
  return f;
}

void constraints(unsigned m, double* result, unsigned n, const double* x, double* grad,
                 void* data) {
  auto& d = *static_cast<SlsqpData*>(data);
  const std::vector<double> v(x, x + n);
  std::vector<double> g;
  d.nlp->constraints(v, g);
  for (unsigned r = 0; r < m; ++r) {
    const auto [row, sign] = d.rows[r];
    result[r] = sign * (g[row] - d.bound[r]);
  }
  if (!grad) return;
  std::vector<double> jac;
  d.nlp->jacobian(v, jac);
  std::vector<double> dense(static_cast<std::size_t>(d.nlp->num_constraints()) * n, 0.0);
  for (std::size_t e = 0; e < jac.size(); ++e)
    dense[static_cast<std::size_t>(d.nlp->jacobian_rows()[e]) * n + d.nlp->jacobian_cols()[e]] +=
        jac[e];
  for (unsigned r = 0; r < m; ++r) {
    const auto [row, sign] = d.rows[r];
    for (unsigned i = 0; i < n; ++i) grad[r * n + i] = sign * dense[row * n + i];
  }
}

}  // namespace

LocalNlpResult solve_with_slsqp(const FixedSequenceNlp& nlp, const LocalNlpOptions& options,
                                const Termination& stop) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto n = static_cast<unsigned>(nlp.num_variables());
  // NLopt's constraint Jacobian is dense: refuse sizes whose Jacobian would not fit easily.
  if (static_cast<double>(n) * 2.0 * nlp.num_constraints() > 2e7)
    throw UsageError("--local", "slsqp keeps a dense Jacobian (" + std::to_string(n) + " x " +
                                    std::to_string(2 * nlp.num_constraints()) +
                                    "), too large here: use ipopt");
  nlopt::opt opt(nlopt::LD_SLSQP, n);
  SlsqpData d{&nlp, &stop, &opt, {}, {}, {}, std::numeric_limits<double>::infinity()};
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    if (std::isfinite(nlp.g_hi()[r])) {
      d.rows.emplace_back(r, 1.0);
      d.bound.push_back(nlp.g_hi()[r]);
    }
    if (std::isfinite(nlp.g_lo()[r])) {
      d.rows.emplace_back(r, -1.0);
      d.bound.push_back(nlp.g_lo()[r]);
    }
  }
  std::vector<double> lo = nlp.x_lo(), hi = nlp.x_hi();
  for (auto& v : hi)
    if (!std::isfinite(v)) v = HUGE_VAL;
  opt.set_lower_bounds(lo);
  opt.set_upper_bounds(hi);
  opt.set_min_objective(objective, &d);
  opt.add_inequality_mconstraint(constraints, &d, std::vector<double>(d.rows.size(), 1e-9));
  // SLSQP's own relative tests stop it early at Ipopt's 1e-8 (before its iterates are
  // feasible to 1e-7 on this NLP): a hundred times tighter.
  opt.set_xtol_rel(options.tolerance * 1e-2);
  opt.set_ftol_rel(options.tolerance * 1e-2);
  opt.set_maxeval(20 * options.max_iterations);
  const double left = stop.remaining_seconds();
  if (std::isfinite(left)) opt.set_maxtime(std::max(left, 1e-3));

  LocalNlpResult result;
  std::vector<double> x = nlp.start();
  result.x = x;
  result.objective = nlp.objective(x);
  double f = result.objective;
  nlopt::result code = nlopt::FAILURE;
  try {
    code = opt.optimize(x, f);
  } catch (const nlopt::forced_stop&) {
    code = nlopt::FORCED_STOP;
  } catch (const std::runtime_error&) {  // NLopt's "generic failure" or a roundoff limit
    code = nlopt::FAILURE;
  }
  result.iterations = opt.get_numevals();
  if (code == nlopt::FORCED_STOP) {
    result.status = stop.status_if_stopped(SolveStatus::Feasible);
    result.message = "stopped";
  } else if (code == nlopt::MAXTIME_REACHED) {
    result.status = SolveStatus::TimeLimit;
    result.message = "time limit";
  } else if (code == nlopt::MAXEVAL_REACHED) {
    result.status = SolveStatus::IterationLimit;
    result.message = "evaluation limit";
  } else if (code > 0) {
    result.status = SolveStatus::Optimal;
    result.message = "converged (NLopt code " + std::to_string(static_cast<int>(code)) + ")";
  } else {
    result.status = SolveStatus::Feasible;
    result.message = "NLopt code " + std::to_string(static_cast<int>(code));
  }
  // NLopt's x need not be the best point SLSQP visited (on a small cell it returned its start
  // while a feasible point 20 % better had been evaluated): the better feasible one is kept.
  if (nlp_violation(nlp, x) <= 1e-7 && nlp.objective(x) <= d.best_value) {
    result.x = x;
    result.objective = nlp.objective(x);
  } else if (!d.best.empty()) {
    result.x = d.best;
    result.objective = d.best_value;
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace duet
