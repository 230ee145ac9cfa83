// Fuzz target: the K-chain timed-event problem parser (parse_multi_chain_problem, what `duet
// coordinate` reads: the K-chain format or the two-chain one). Problems that parse must repeat no
// key and round-trip through to_json; small ones are solved by the exact branch and bound within
// a node cap, whose schedule must pass check_schedule and lie between pairwise_lower_bound and
// the priority timing (whose schedules must pass check_schedule too), and tiny ones are
// cross-checked against the brute-force references (tests/timing/multi_chain_brute_force.hpp)
// and the CBC MILP: a wrong optimum or a wrong "infeasible" is a finding (fuzz_timing.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "model/multi_chain.hpp"
#include "solvers/timing/milp.hpp"
#include "solvers/timing/multi_chain.hpp"
#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"
#include "tests/fuzz/fuzz_timing.hpp"
#include "tests/timing/multi_chain_brute_force.hpp"

using namespace duet;

namespace {

// "Small": every input well under the 2 s per input of scripts/fuzz.sh with the sanitizers.
// The branch and bound is exponential in the chains' conflicts: a node cap (a capped solve may
// end with IterationLimit, and then only its schedule is checked); the lower bound solves every
// pair's coordination diagram, the priority timing up to K! orders of K one-chain steps.
constexpr int kMaxSolveOps = 120;  // all chains together
constexpr int kMaxSolveChains = 6;
constexpr std::uint64_t kSolveNodes = 5000;
// The references: enumeration of 2^r orientations, or branching with a node cap.
constexpr std::size_t kMaxEnumerateConflicts = 10;
constexpr int kMaxBruteOps = 16;
constexpr std::size_t kMaxBruteConflicts = 24;
constexpr std::uint64_t kBruteNodes = 20000;
// The MILP takes milliseconds even on tiny problems: only these.
constexpr int kMaxMilpOps = 6;
constexpr std::size_t kMaxMilpConflicts = 4;

int total_ops(const MultiChainProblem& p) {
  int n = 0;
  for (int k = 0; k < p.size(); ++k) n += p.ops(k);
  return n;
}

std::size_t total_conflicts(const MultiChainProblem& p) {
  std::size_t r = 0;
  for (const auto& pr : p.pairs()) r += pr.problem.conflicts().size();
  return r;
}

bool above(double x, double y) {  // x > y beyond the solvers' tolerance
  return x > y + 1e-9 * std::max(1.0, std::abs(y));
}

void solve_and_check(const MultiChainProblem& p) {
  const int ops = total_ops(p);
  if (ops > kMaxSolveOps || p.size() > kMaxSolveChains) return;
  const std::size_t conflicts = total_conflicts(p);
  const MultiChainSchedule s =
      solve_multi_chain_exact(p, Termination::after_iterations(kSolveNodes));
  fuzz::check_exact(p, s, true);
  const bool proven = s.status == SolveStatus::Optimal || s.status == SolveStatus::Infeasible;

  const double lb = pairwise_lower_bound(p);
  if (s.has_schedule() && above(lb, s.makespan))
    fuzz::finding("exact makespan " + fuzz::num(s.makespan) + " below the lower bound " +
                  fuzz::num(lb) + fuzz::on(p));
  if (std::isinf(lb) && s.has_schedule())
    fuzz::finding("a schedule of a problem with an infeasible pair" + fuzz::on(p));
  const MultiChainSchedule prio = solve_multi_chain_priority(p);
  if (prio.has_schedule()) {
    if (const auto bad = check_schedule(p, prio))
      fuzz::finding("priority schedule fails check_schedule: " + *bad + fuzz::on(p));
    if (s.status == SolveStatus::Infeasible)
      fuzz::finding("priority timing found a schedule, exact says infeasible" + fuzz::on(p));
    if (s.status == SolveStatus::Optimal && above(s.makespan, prio.makespan))
      fuzz::finding("exact optimum " + fuzz::num(s.makespan) + " above the priority timing's " +
                    fuzz::num(prio.makespan) + fuzz::on(p));
  }
  if (!proven) return;

  if (ops <= kMaxMilpOps && conflicts <= kMaxMilpConflicts)
    fuzz::check_milp(p, s, [](const MultiChainProblem& q, const TimingMilpOptions& mo) {
      return solve_multi_chain_milp(q, mo);
    });
  MultiChainSchedule ref;
  if (conflicts <= kMaxEnumerateConflicts)
    ref = enumerate_multi_chain(p, static_cast<int>(kMaxEnumerateConflicts));
  else if (ops <= kMaxBruteOps && conflicts <= kMaxBruteConflicts)
    ref = brute_force_multi_chain(p, kBruteNodes);
  else
    return;
  if (ref.status == SolveStatus::IterationLimit) return;
  if (ref.has_schedule())
    if (const auto bad = check_schedule(p, ref))
      fuzz::finding("brute-force schedule fails check_schedule: " + *bad + fuzz::on(p));
  fuzz::check_reference(p, s, ref);
}

}  // namespace

int duet::fuzz::check_multi_chain_input(const std::uint8_t* data, std::size_t size) {
  return fuzz::check_problem_input(
      data, size, [](std::string_view text) { return parse_multi_chain_problem(text); },
      solve_and_check);
}
