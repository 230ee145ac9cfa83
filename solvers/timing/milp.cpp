#include "solvers/timing/milp.hpp"

#include <CbcModel.hpp>
// CbcModel.hpp first: the other COIN headers rely on its declarations.
#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/errors.hpp"
#include "solvers/core/coin_stop.hpp"

namespace duet {

std::optional<std::string> milp_precision_problem(const TimedEventProblem& p) {
  const double H = p.horizon();
  if (!(H <= kMilpMaxHorizon)) {
    std::ostringstream why;
    why << "the sum of durations, " << H << " s, exceeds " << kMilpMaxHorizon
        << " s: CBC's absolute tolerances on big-M rows of that size would lose precision";
    return why.str();
  }
  return std::nullopt;
}

TimedEventSchedule solve_timed_event_milp(const TimedEventProblem& p,
                                          const TimingMilpOptions& options) {
  if (const auto problem = milp_precision_problem(p))
    throw UsageError("--method", "milp cannot time this problem: " + *problem + " (use exact)");
  // The limit counts from here, the model's construction included.
  const Termination stop = Termination::after_seconds(options.time_limit) || options.stop;
  const int n = p.n(), m = p.m();
  const double H = p.horizon();
  std::vector<double> X(static_cast<std::size_t>(n + 1), 0.0),
      Y(static_cast<std::size_t>(m + 1), 0.0);
  for (int i = 1; i <= n; ++i)
    X[static_cast<std::size_t>(i)] = X[static_cast<std::size_t>(i - 1)] + p.a(i);
  for (int j = 1; j <= m; ++j)
    Y[static_cast<std::size_t>(j)] = Y[static_cast<std::size_t>(j - 1)] + p.b(j);
  // Columns: s_1..s_n, u_1..u_m, C, then one binary per disjunction kept.
  const int col_c = n + m;
  std::vector<double> lb, ub, obj;
  for (int i = 1; i <= n; ++i) {
    lb.push_back(X[static_cast<std::size_t>(i - 1)]);
    ub.push_back(H - X[static_cast<std::size_t>(n)] + X[static_cast<std::size_t>(i - 1)]);
  }
  for (int j = 1; j <= m; ++j) {
    lb.push_back(Y[static_cast<std::size_t>(j - 1)]);
    ub.push_back(H - Y[static_cast<std::size_t>(m)] + Y[static_cast<std::size_t>(j - 1)]);
  }
  lb.push_back(std::max(X[static_cast<std::size_t>(n)], Y[static_cast<std::size_t>(m)]));
  ub.push_back(H);
  obj.assign(lb.size(), 0.0);
  obj[static_cast<std::size_t>(col_c)] = 1.0;

  // Rows in compressed form, made into one matrix at the end: appending to a CoinPackedMatrix
  // row by row copies it every time (quadratic: 45 000 rows took over a minute).
  std::vector<CoinBigIndex> row_start{0};
  std::vector<int> row_index;
  std::vector<double> row_value;
  std::vector<double> row_lb, row_ub;
  const double inf = COIN_DBL_MAX;
  auto add_row = [&](const std::vector<int>& idx, const std::vector<double>& val, double hi) {
    row_index.insert(row_index.end(), idx.begin(), idx.end());
    row_value.insert(row_value.end(), val.begin(), val.end());
    row_start.push_back(static_cast<CoinBigIndex>(row_index.size()));
    row_lb.push_back(-inf);
    row_ub.push_back(hi);
  };
  auto col_of = [&](const TimedEvent& e) {
    return e.kind == TimedEvent::Kind::StartA
               ? e.op - 1
               : (e.kind == TimedEvent::Kind::StartB ? n + e.op - 1 : -1);
  };
  auto lo_of = [&](const TimedEvent& e) {
    const int c = col_of(e);
    return (c < 0 ? 0.0 : lb[static_cast<std::size_t>(c)]) + e.offset;
  };
  auto hi_of = [&](const TimedEvent& e) {
    const int c = col_of(e);
    return (c < 0 ? 0.0 : ub[static_cast<std::size_t>(c)]) + e.offset;
  };
  // (lhs) - (rhs) <= big * (sign ? z : 1 - z), written with the variables on the left.
  auto add_side = [&](const TimedDisjunct& d, int zcol, double big, bool z_relaxes) {
    std::vector<int> idx;
    std::vector<double> val;
    const int cl = col_of(d.lhs), cr = col_of(d.rhs);
    if (cl >= 0 && cl == cr) {
      // Same variable on both sides: a constant comparison.
    } else {
      if (cl >= 0) idx.push_back(cl), val.push_back(1.0);
      if (cr >= 0) idx.push_back(cr), val.push_back(-1.0);
    }
    double hi = d.rhs.offset - d.lhs.offset;
    if (zcol >= 0) {
      idx.push_back(zcol);
      val.push_back(z_relaxes ? -big : big);
      if (!z_relaxes) hi += big;
    }
    add_row(idx, val, hi);
  };
  // Chains and makespan.
  for (int i = 1; i < n; ++i) add_row({i, i - 1}, {-1.0, 1.0}, -p.a(i));  // s_i - s_{i+1} <= -a_i
  for (int j = 1; j < m; ++j) add_row({n + j, n + j - 1}, {-1.0, 1.0}, -p.b(j));
  if (n > 0) add_row({n - 1, col_c}, {1.0, -1.0}, -p.a(n));
  if (m > 0) add_row({n + m - 1, col_c}, {1.0, -1.0}, -p.b(m));
  std::vector<int> binaries;
  bool infeasible = false;
  for (const auto& d : timed_disjunctions(p)) {
    const bool imp1 = d.first.lhs.kind == TimedEvent::Kind::Infinite;
    const bool imp2 = d.second.lhs.kind == TimedEvent::Kind::Infinite;
    const bool triv1 = !imp1 && d.first.rhs.kind == TimedEvent::Kind::Infinite;
    const bool triv2 = !imp2 && d.second.rhs.kind == TimedEvent::Kind::Infinite;
    if (triv1 || triv2) continue;
    if (imp1 && imp2) {
      infeasible = true;
      break;
    }
    if (imp1) {
      add_side(d.second, -1, 0.0, true);
      continue;
    }
    if (imp2) {
      add_side(d.first, -1, 0.0, true);
      continue;
    }
    // Tight big-M: the largest violation the bounds allow.
    const double m1 = hi_of(d.first.lhs) - lo_of(d.first.rhs);
    const double m2 = hi_of(d.second.lhs) - lo_of(d.second.rhs);
    if (m1 <= 0 || m2 <= 0) continue;  // one alternative holds for every schedule in the bounds
    const int z = static_cast<int>(lb.size());
    lb.push_back(0.0);
    ub.push_back(1.0);
    obj.push_back(0.0);
    binaries.push_back(z);
    add_side(d.first, z, m1, true);    // z = 1 relaxes the first alternative
    add_side(d.second, z, m2, false);  // z = 0 relaxes the second
  }
  TimedEventSchedule out;
  if (infeasible) {
    out.status = SolveStatus::Infeasible;
    return out;
  }
  std::vector<int> row_length;
  for (std::size_t r = 0; r + 1 < row_start.size(); ++r)
    row_length.push_back(static_cast<int>(row_start[r + 1] - row_start[r]));
  const CoinPackedMatrix rows(false, static_cast<int>(lb.size()), static_cast<int>(row_lb.size()),
                              static_cast<CoinBigIndex>(row_index.size()), row_value.data(),
                              row_index.data(), row_start.data(), row_length.data());

  OsiClpSolverInterface si;
  si.messageHandler()->setLogLevel(0);
  si.getModelPtr()->messageHandler()->setLogLevel(0);
  si.loadProblem(rows, lb.data(), ub.data(), obj.data(), row_lb.data(), row_ub.data());
  for (int z : binaries) si.setInteger(z);
  // CLP polls the limit at every simplex iteration (the root LP of a large problem runs for
  // minutes), CBC at every event; without both, CBC overran a 0.3 s limit by minutes.
  limit_clp(si, stop);
  CbcModel model(si);
  model.setLogLevel(options.log_level);
  model.messageHandler()->setLogLevel(options.log_level);
  model.solver()->messageHandler()->setLogLevel(0);
  limit_cbc(model, stop);
  model.setAllowableGap(1e-9);
  model.setAllowableFractionGap(1e-12);
  model.setIntegerTolerance(1e-9);
  model.branchAndBound();

  const double* sol = model.bestSolution();
  // A stopped LP can look infeasible to CBC: once the condition has stopped, CBC's flags prove
  // nothing, and the status comes from the condition.
  if (stop.should_stop())
    out.status = stop.status_if_stopped(SolveStatus::TimeLimit);
  else if (model.isProvenOptimal() && sol)
    out.status = SolveStatus::Optimal;
  else if (model.isProvenInfeasible() || model.isProvenOptimal())
    out.status = SolveStatus::Infeasible;
  else
    out.status = SolveStatus::TimeLimit;
  if (!sol) return out;
  // CBC's own start times (feasible within its tolerances; not necessarily earliest).
  for (int i = 0; i < n; ++i) out.start_a.push_back(sol[i]);
  for (int j = 0; j < m; ++j) out.start_b.push_back(sol[n + j]);
  const double ea = n > 0 ? out.start_a.back() + p.a(n) : 0.0;
  const double fb = m > 0 ? out.start_b.back() + p.b(m) : 0.0;
  out.makespan = std::max(ea, fb);
  // Never report a schedule the definition rejects: CBC works within tolerances.
  if (const auto violation = check_schedule(p, out, 1e-6))
    throw std::logic_error("MILP schedule fails the timed-event check: " + *violation);
  return out;
}

}  // namespace duet
