#pragma once
// The timed-event problem of model.md 4a with K >= 2 chains (issue 15): chain k has operations
// 1..n_k with durations d^k_i >= 0 and points 0..n_k, waiting is allowed only at points, and
// every pair of chains (k < l) may have the four conflict lists of the two-chain problem, read
// with chain k as A and chain l as B. A schedule must satisfy every disjunction of every pair;
// the objective is the makespan max over k of the end of chain k's last operation. From three
// chains on the problem is NP-hard (the solvers are in solvers/timing/multi_chain.hpp).
//
// The problem is an immutable, validated value type; each pair with conflicts is held as a
// two-chain TimedEventProblem (so the two-chain solvers and checks apply to it unchanged).
// JSON:
//   {"chains": [[d..], [d..], [d..]],
//    "conflicts": [{"chains": [k, l], "op_op": [[i, j], ...], "point_op": [...],
//                   "op_point": [...], "point_point": [...]}, ...]}
// A two-chain file ({"A": [...], "B": [...], "conflicts": {...}}) reads as K = 2, and a problem
// of two chains is written in that format, so two-arm files stay byte-identical.
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"
#include "core/status.hpp"
#include "model/timed_event.hpp"

namespace duet {

// The conflicts of chains k < l as given to the constructor (chain k plays A, chain l B).
struct ChainConflicts {
  int k = 0, l = 1;
  TimedEventConflicts conflicts;
};

// A pair of chains with at least one conflict: `problem` has A = chain k, B = chain l.
struct ChainPair {
  int k = 0, l = 1;
  TimedEventProblem problem;
  friend bool operator==(const ChainPair& x, const ChainPair& y) {
    return x.k == y.k && x.l == y.l && x.problem == y.problem;
  }
};

class MultiChainProblem {
 public:
  MultiChainProblem()
      : MultiChainProblem(std::vector<std::vector<double>>(2), {}) {}  // two empty chains
  // Validates and throws TimedEventError, one line naming the field in the JSON's terms
  // ("conflicts[2].chains: chain index 5 out of range 0..2", "chains[1][0]: duration ...",
  // "conflicts[0].op_op[3]: operation index 7 of A (chain 0) out of range 1..5"): 2 to
  // limits::kMaxChains chains, durations finite and >= 0, every pair of chains within the
  // two-chain size limit, pairs k < l listed at most once. Each list is sorted and deduplicated
  // (as the two-chain problem does); pairs without any conflict are dropped.
  MultiChainProblem(std::vector<std::vector<double>> chains, std::vector<ChainConflicts> conflicts);
  // K = 2: chain 0 = A, chain 1 = B.
  static MultiChainProblem from_pair(const TimedEventProblem& problem);

  int size() const { return static_cast<int>(chains_.size()); }  // K
  const std::vector<std::vector<double>>& chains() const { return chains_; }
  const std::vector<double>& chain(int k) const { return chains_[static_cast<std::size_t>(k)]; }
  int ops(int k) const { return static_cast<int>(chain(k).size()); }  // n_k
  // The pairs with conflicts, sorted by (k, l).
  const std::vector<ChainPair>& pairs() const { return pairs_; }
  // The pair (k, l), k < l, or nullptr when the two chains have no conflict.
  const TimedEventProblem* pair(int k, int l) const;
  // Sum of all durations of all chains: no event of an optimal earliest-start schedule lies
  // later (see solvers/timing/multi_chain.hpp).
  double horizon() const { return horizon_; }
  // Sum of chain k's durations.
  double length(int k) const;

  // Either format (see above); `to_json` writes the two-chain format when K = 2.
  static MultiChainProblem from_json(const nlohmann::json& j);
  nlohmann::json to_json() const;

  friend bool operator==(const MultiChainProblem& x, const MultiChainProblem& y) {
    return x.chains_ == y.chains_ && x.pairs_ == y.pairs_;
  }

 private:
  std::vector<std::vector<double>> chains_;
  std::vector<ChainPair> pairs_;
  double horizon_ = 0.0;
};

// Parses problem JSON text (either format) through parse_json (depth limit, duplicate keys);
// malformed JSON is a TimedEventError too.
MultiChainProblem parse_multi_chain_problem(std::string_view text);
// Reads a problem file; every error starts with the path ("p.json: chains[0][1]: ...").
MultiChainProblem read_multi_chain_problem(const std::string& path);

// A solution: status and, when a schedule exists, the makespan and start[k][i-1] = the start of
// operation i of chain k.
struct MultiChainSchedule {
  SolveStatus status = SolveStatus::Infeasible;  // until solved: no schedule
  double makespan = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> start;
  bool has_schedule() const {
    return status == SolveStatus::Optimal || status == SolveStatus::Feasible ||
           ((status == SolveStatus::TimeLimit || status == SolveStatus::Interrupted ||
             status == SolveStatus::IterationLimit) &&
            !start.empty());
  }
};

// {"status": ..., "makespan": ..., "start": [[...], ...]} (no makespan and start without a
// schedule).
nlohmann::json to_json(const MultiChainSchedule& schedule);

// Independent check of a schedule against the definition: sizes, finite times, starts >= 0,
// chain precedences, both alternatives of every disjunction of every pair (each comparison with
// tolerance `tol` scaled by max(1, horizon)), and the makespan. Returns the first violation as
// text, or nothing.
std::optional<std::string> check_schedule(const MultiChainProblem& problem,
                                          const MultiChainSchedule& schedule, double tol = 1e-9);

}  // namespace duet
