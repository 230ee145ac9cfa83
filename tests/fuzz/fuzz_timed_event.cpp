// Fuzz target: the timed-event problem parser (parse_timed_event_problem, `duet coordinate`).
// Problems that parse must repeat no key, round-trip through to_json; small ones are solved with
// the exact method, whose schedule must pass check_schedule, and tiny ones are cross-checked
// against the brute-force reference (tests/timing/brute_force.hpp) and the CBC MILP: a wrong
// optimum or a wrong "infeasible" is a finding.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "model/timed_event.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "tests/fuzz/fuzz_common.hpp"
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

std::string num(double x) {
  return nlohmann::json(x).dump();  // shortest exact text, 1e+99 rather than 100 digits
}

// The MILP (`coordinate --method milp`) on the tiniest problems: it may refuse a problem (an
// InputError or NoSolution saying why, or the UsageError of a problem beyond its precision) but
// never claim "infeasible" or an optimum wrongly.
void check_milp(const TimedEventProblem& p, const TimedEventSchedule& exact) {
  if (p.n() + p.m() > kMaxMilpOps || p.conflicts().size() > kMaxMilpConflicts) return;
  TimingMilpOptions o;
  o.time_limit = 1.0;
  TimedEventSchedule milp;
  try {
    milp = solve_timed_event_milp(p, o);
  } catch (const InputError&) {
    return;
  } catch (const NoSolution&) {
    return;
  } catch (const UsageError& e) {
    // Its documented refusal of problems beyond its precision (exit 2, "use exact"); any
    // other usage error is a finding.
    if (milp_precision_problem(p)) return;
    fuzz::finding(std::string("MILP usage error on a problem it should accept: ") + e.what());
  }
  const std::string on = " on " + p.to_json().dump();
  if (milp.status == SolveStatus::Infeasible && exact.has_schedule())
    fuzz::finding("MILP says infeasible, exact " + num(exact.makespan) + on);
  if (milp.status != SolveStatus::Optimal) return;
  if (!exact.has_schedule()) fuzz::finding("MILP says optimal, exact infeasible" + on);
  if (!(std::abs(milp.makespan - exact.makespan) <= 1e-6 * std::max(1.0, std::abs(exact.makespan))))
    fuzz::finding("MILP optimum " + num(milp.makespan) + ", exact " + num(exact.makespan) + on);
  if (const auto bad = check_schedule(p, milp, 1e-6))
    fuzz::finding("MILP schedule fails check_schedule: " + *bad + on);
}

void solve_and_check(const TimedEventProblem& p) {
  if (p.n() > kMaxSolveOps || p.m() > kMaxSolveOps) return;
  const TimedEventSchedule s = solve_timed_event_exact(p);
  if (s.has_schedule()) {
    if (const auto bad = check_schedule(p, s))
      fuzz::finding("exact schedule fails check_schedule: " + *bad + " on " + p.to_json().dump());
  } else if (s.status != SolveStatus::Infeasible) {
    fuzz::finding("exact solver returned no schedule and status " +
                  std::string(to_string(s.status)));
  }
  check_milp(p, s);
  if (p.n() > kMaxBruteOps || p.m() > kMaxBruteOps || p.conflicts().size() > kMaxBruteConflicts)
    return;
  const TimedEventSchedule ref = brute_force(p, 200000);
  if (ref.status == SolveStatus::IterationLimit) return;
  if (ref.has_schedule() != s.has_schedule())
    fuzz::finding(std::string("exact says ") + std::string(to_string(s.status)) + ", brute force " +
                  std::string(to_string(ref.status)) + " on " + p.to_json().dump());
  if (s.has_schedule()) {
    const double tol = 1e-9 * std::max(1.0, std::abs(ref.makespan));
    if (!(std::abs(s.makespan - ref.makespan) <= tol))
      fuzz::finding("exact makespan " + num(s.makespan) + ", brute force " + num(ref.makespan) +
                    " on " + p.to_json().dump());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return fuzz::run([&] {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    fuzz::expect_input_errors([&] {
      const TimedEventProblem p = parse_timed_event_problem(text);
      fuzz::expect_no_error("accepted problem", [&] {
        fuzz::check_no_duplicate_keys(text);
        if (!(TimedEventProblem::from_json(p.to_json()) == p))
          fuzz::finding("to_json does not read back as the same problem");
        solve_and_check(p);
      });
    });
  });
}
