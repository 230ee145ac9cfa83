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

#include "core/errors.hpp"
#include "solvers/common/coin_stop.hpp"

namespace duet {

namespace {

std::optional<std::string> precision_problem(double H) {
  if (!(H <= kMilpMaxHorizon)) {
    std::ostringstream why;
    why << "the sum of durations, " << H << " s, exceeds " << kMilpMaxHorizon
        << " s: CBC's absolute tolerances on big-M rows of that size would lose precision";
    return why.str();
  }
  return std::nullopt;
}

void refuse_imprecise(const std::optional<std::string>& problem) {
  if (problem)
    throw UsageError("--method", "milp cannot time this problem: " + *problem + " (use exact)");
}

// Two chains or K: one formulation. The chains' operations are the columns, chain by chain
// (s_1..s_n, u_1..u_m for two), then C, then one binary per disjunction kept; each pair's
// disjunctions come from timed_disjunctions() with A = chain k and B = chain l.
struct PairDisjunctions {
  int k, l;
  const TimedEventProblem* problem;
};

struct ChainsMilpResult {
  SolveStatus status = SolveStatus::Infeasible;
  bool has_solution = false;
  std::vector<std::vector<double>> start;  // CBC's start times per chain
};

// The MILP of K chains in CoinUtils' compressed row form: start-time columns chain by chain,
// then the makespan, then one binary per disjunction; rows appended as they are made (one
// matrix at the end: appending to a CoinPackedMatrix row by row copies it every time, and
// 45 000 rows took over a minute).
struct ChainsModel {
  std::vector<int> col_base;  // chain k's op i is column col_base[k] + i - 1
  int col_c = 0;              // the makespan's column
  std::vector<double> lb, ub, obj;
  std::vector<CoinBigIndex> row_start{0};
  std::vector<int> row_index;
  std::vector<double> row_value, row_lb, row_ub;
  std::vector<int> binaries;
  void add_row(const std::vector<int>& idx, const std::vector<double>& val, double hi) {
    row_index.insert(row_index.end(), idx.begin(), idx.end());
    row_value.insert(row_value.end(), val.begin(), val.end());
    row_start.push_back(static_cast<CoinBigIndex>(row_index.size()));
    row_lb.push_back(-COIN_DBL_MAX);
    row_ub.push_back(hi);
  }
};

// The start-time and makespan columns with their bounds (header: s_i in [X_{i-1}, H - X_n +
// X_{i-1}]), and the chain and makespan rows.
ChainsModel chain_columns(const std::vector<const std::vector<double>*>& chains, double H) {
  ChainsModel m;
  const std::size_t K = chains.size();
  m.col_base.assign(K + 1, 0);
  for (std::size_t k = 0; k < K; ++k)
    m.col_base[k + 1] = m.col_base[k] + static_cast<int>(chains[k]->size());
  // X[k][i] = the sum of chain k's first i durations.
  std::vector<std::vector<double>> X(K);
  for (std::size_t k = 0; k < K; ++k) {
    X[k].assign(chains[k]->size() + 1, 0.0);
    for (std::size_t i = 1; i <= chains[k]->size(); ++i)
      X[k][i] = X[k][i - 1] + (*chains[k])[i - 1];
  }
  m.col_c = m.col_base[K];
  for (std::size_t k = 0; k < K; ++k) {
    const std::size_t n = chains[k]->size();
    for (std::size_t i = 1; i <= n; ++i) {
      m.lb.push_back(X[k][i - 1]);
      m.ub.push_back(H - X[k][n] + X[k][i - 1]);
    }
  }
  double longest = 0.0;
  for (std::size_t k = 0; k < K; ++k) longest = std::max(longest, X[k].back());
  m.lb.push_back(longest);
  m.ub.push_back(H);
  m.obj.assign(m.lb.size(), 0.0);
  m.obj[static_cast<std::size_t>(m.col_c)] = 1.0;
  // Chains, then makespan.
  for (std::size_t k = 0; k < K; ++k) {
    const int b = m.col_base[k], n = static_cast<int>(chains[k]->size());
    for (int i = 1; i < n; ++i)  // s_i - s_{i+1} <= -a_i
      m.add_row({b + i, b + i - 1}, {-1.0, 1.0}, -(*chains[k])[static_cast<std::size_t>(i - 1)]);
  }
  for (std::size_t k = 0; k < K; ++k) {
    const int b = m.col_base[k], n = static_cast<int>(chains[k]->size());
    if (n > 0)
      m.add_row({b + n - 1, m.col_c}, {1.0, -1.0}, -(*chains[k])[static_cast<std::size_t>(n - 1)]);
  }
  return m;
}

// One binary and two big-M rows per disjunction of every pair (none where the bounds decide
// it); false when some disjunction has no possible alternative (the problem is infeasible).
bool add_disjunctions(ChainsModel& m, const std::vector<PairDisjunctions>& pairs) {
  const PairDisjunctions* pair = nullptr;  // the pair whose disjunctions are being added
  auto col_of = [&](const TimedEvent& e) {
    return e.kind == TimedEvent::Kind::StartA
               ? m.col_base[static_cast<std::size_t>(pair->k)] + e.op - 1
               : (e.kind == TimedEvent::Kind::StartB
                      ? m.col_base[static_cast<std::size_t>(pair->l)] + e.op - 1
                      : -1);
  };
  auto lo_of = [&](const TimedEvent& e) {
    const int c = col_of(e);
    return (c < 0 ? 0.0 : m.lb[static_cast<std::size_t>(c)]) + e.offset;
  };
  auto hi_of = [&](const TimedEvent& e) {
    const int c = col_of(e);
    return (c < 0 ? 0.0 : m.ub[static_cast<std::size_t>(c)]) + e.offset;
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
    m.add_row(idx, val, hi);
  };
  for (const PairDisjunctions& pd : pairs) {
    pair = &pd;
    for (const auto& d : timed_disjunctions(*pd.problem)) {
      const bool imp1 = d.first.lhs.kind == TimedEvent::Kind::Infinite;
      const bool imp2 = d.second.lhs.kind == TimedEvent::Kind::Infinite;
      const bool triv1 = !imp1 && d.first.rhs.kind == TimedEvent::Kind::Infinite;
      const bool triv2 = !imp2 && d.second.rhs.kind == TimedEvent::Kind::Infinite;
      if (triv1 || triv2) continue;
      if (imp1 && imp2) {
        return false;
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
      const int z = static_cast<int>(m.lb.size());
      m.lb.push_back(0.0);
      m.ub.push_back(1.0);
      m.obj.push_back(0.0);
      m.binaries.push_back(z);
      add_side(d.first, z, m1, true);    // z = 1 relaxes the first alternative
      add_side(d.second, z, m2, false);  // z = 0 relaxes the second
    }
  }
  return true;
}

// CBC on the model, under the options' stop condition.
ChainsMilpResult solve_model(const ChainsModel& m, const TimingMilpOptions& options) {
  const Termination& stop = options.stop;
  ChainsMilpResult out;
  std::vector<int> row_length;
  for (std::size_t r = 0; r + 1 < m.row_start.size(); ++r)
    row_length.push_back(static_cast<int>(m.row_start[r + 1] - m.row_start[r]));
  const CoinPackedMatrix rows(false, static_cast<int>(m.lb.size()),
                              static_cast<int>(m.row_lb.size()),
                              static_cast<CoinBigIndex>(m.row_index.size()), m.row_value.data(),
                              m.row_index.data(), m.row_start.data(), row_length.data());

  OsiClpSolverInterface si;
  si.messageHandler()->setLogLevel(0);
  si.getModelPtr()->messageHandler()->setLogLevel(0);
  si.loadProblem(rows, m.lb.data(), m.ub.data(), m.obj.data(), m.row_lb.data(), m.row_ub.data());
  for (int z : m.binaries) si.setInteger(z);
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
  out.has_solution = true;
  for (std::size_t k = 0; k + 1 < m.col_base.size(); ++k)
    out.start.emplace_back(sol + m.col_base[k], sol + m.col_base[k + 1]);
  return out;
}

ChainsMilpResult solve_chains_milp(const std::vector<const std::vector<double>*>& chains,
                                   const std::vector<PairDisjunctions>& pairs, double H,
                                   const TimingMilpOptions& options) {
  ChainsModel m = chain_columns(chains, H);
  if (!add_disjunctions(m, pairs)) return {};  // infeasible
  return solve_model(m, options);
}

double chain_end(const std::vector<double>& start, const std::vector<double>& durations) {
  return start.empty() ? 0.0 : start.back() + durations.back();
}

}  // namespace

std::optional<std::string> milp_precision_problem(const TimedEventProblem& p) {
  return precision_problem(p.horizon());
}

std::optional<std::string> milp_precision_problem(const MultiChainProblem& p) {
  return precision_problem(p.horizon());
}

TimedEventSchedule solve_timed_event_milp(const TimedEventProblem& p,
                                          const TimingMilpOptions& options) {
  refuse_imprecise(milp_precision_problem(p));
  const auto r = solve_chains_milp({&p.a(), &p.b()}, {{0, 1, &p}}, p.horizon(), options);
  TimedEventSchedule out;
  out.status = r.status;
  if (!r.has_solution) return out;
  // CBC's own start times (feasible within its tolerances; not necessarily earliest).
  out.start_a = r.start[0];
  out.start_b = r.start[1];
  out.makespan = std::max(chain_end(out.start_a, p.a()), chain_end(out.start_b, p.b()));
  // Never report a schedule the definition rejects: CBC works within tolerances.
  if (const auto violation = check_schedule(p, out, 1e-6))
    throw std::logic_error("MILP schedule fails the timed-event check: " + *violation);
  return out;
}

MultiChainSchedule solve_multi_chain_milp(const MultiChainProblem& p,
                                          const TimingMilpOptions& options) {
  refuse_imprecise(milp_precision_problem(p));
  std::vector<const std::vector<double>*> chains;
  for (const auto& c : p.chains()) chains.push_back(&c);
  std::vector<PairDisjunctions> pairs;
  for (const ChainPair& pr : p.pairs()) pairs.push_back({pr.k, pr.l, &pr.problem});
  auto r = solve_chains_milp(chains, pairs, p.horizon(), options);
  MultiChainSchedule out;
  out.status = r.status;
  if (!r.has_solution) return out;
  out.start = std::move(r.start);
  out.makespan = 0.0;
  for (int k = 0; k < p.size(); ++k)
    out.makespan =
        std::max(out.makespan, chain_end(out.start[static_cast<std::size_t>(k)], p.chain(k)));
  if (const auto violation = check_schedule(p, out, 1e-6))
    throw std::logic_error("MILP schedule fails the timed-event check: " + *violation);
  return out;
}

}  // namespace duet
