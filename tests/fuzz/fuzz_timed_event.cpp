// Fuzz target: the timed-event problem parser (parse_timed_event_problem, `duet coordinate`).
// Problems that parse must repeat no key, round-trip through to_json; small ones are solved with
// the exact method, whose schedule must pass check_schedule, and tiny ones are cross-checked
// against the brute-force reference (tests/timing/brute_force.hpp) and the CBC MILP: a wrong
// optimum or a wrong "infeasible" is a finding (fuzz_timing.hpp).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "model/timed_event.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "tests/fuzz/fuzz_checks.hpp"
#include "tests/fuzz/fuzz_common.hpp"
#include "tests/fuzz/fuzz_timing.hpp"
#include "tests/timing/brute_force.hpp"

using namespace duet;

namespace {

// "Small": the exact solver's grid is (n+1) x (m+1); brute force branches on disjunctions.
constexpr int kMaxSolveOps = 300;
constexpr int kMaxBruteOps = 8;
constexpr std::size_t kMaxBruteConflicts = 12;
// The MILP takes milliseconds even on tiny problems: only these.
constexpr int kMaxMilpOps = 4;
constexpr std::size_t kMaxMilpConflicts = 4;

void solve_and_check(const TimedEventProblem& p) {
  if (p.n() > kMaxSolveOps || p.m() > kMaxSolveOps) return;
  const TimedEventSchedule s = solve_timed_event_exact(p);
  fuzz::check_exact(p, s);
  if (p.n() + p.m() <= kMaxMilpOps && p.conflicts().size() <= kMaxMilpConflicts)
    fuzz::check_milp(p, s, [](const TimedEventProblem& q, const TimingMilpOptions& o) {
      return solve_timed_event_milp(q, o);
    });
  if (p.n() > kMaxBruteOps || p.m() > kMaxBruteOps || p.conflicts().size() > kMaxBruteConflicts)
    return;
  const TimedEventSchedule ref = brute_force(p, 200000);
  if (ref.status != SolveStatus::IterationLimit) fuzz::check_reference(p, s, ref);
}

}  // namespace

int duet::fuzz::check_timed_event_input(const std::uint8_t* data, std::size_t size) {
  return fuzz::check_problem_input(
      data, size, [](std::string_view text) { return parse_timed_event_problem(text); },
      solve_and_check);
}
