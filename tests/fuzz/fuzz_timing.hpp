#pragma once
// What the two timing targets (fuzz_timed_event.cpp: two chains, fuzz_multi_chain.cpp: K chains)
// check alike on an accepted problem: the exact schedule passes check_schedule, the MILP never
// claims "infeasible" or an optimum wrongly, and a brute-force reference agrees with the exact
// method. `Problem` is TimedEventProblem or MultiChainProblem, `Schedule` its schedule type.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "core/errors.hpp"
#include "core/status.hpp"
#include "solvers/timing/milp.hpp"
#include "tests/fuzz/fuzz_common.hpp"

namespace duet::fuzz {

inline std::string num(double x) {
  return nlohmann::json(x).dump();  // shortest exact text, 1e+99 rather than 100 digits
}

template <class Problem>
std::string on(const Problem& p) {
  return " on " + p.to_json().dump();
}

// An exact solve's result: a schedule that passes check_schedule, or status Infeasible (or,
// when `limited`, a limit status without a schedule).
template <class Problem, class Schedule>
void check_exact(const Problem& p, const Schedule& s, bool limited = false) {
  if (s.has_schedule()) {
    if (const auto bad = check_schedule(p, s))
      finding("exact schedule fails check_schedule: " + *bad + on(p));
  } else if (s.status != SolveStatus::Infeasible &&
             !(limited && s.status == SolveStatus::IterationLimit)) {
    finding("exact solver returned no schedule and status " + std::string(to_string(s.status)));
  }
}

// The MILP (`coordinate --method milp`) on the tiniest
// problems: it may refuse a problem (an InputError or NoSolution saying why, or the UsageError
// of a problem beyond its precision) but never claim "infeasible" or an optimum wrongly.
template <class Problem, class Schedule, class Solve>
void check_milp(const Problem& p, const Schedule& exact, Solve&& solve) {
  TimingMilpOptions o;
  o.stop = Termination::after_seconds(1.0);
  Schedule milp;
  try {
    milp = solve(p, o);
  } catch (const InputError&) {
    return;
  } catch (const NoSolution&) {
    return;
  } catch (const UsageError& e) {
    // Its documented refusal of problems beyond its precision (exit 2, "use exact"); any
    // other usage error is a finding.
    if (milp_precision_problem(p)) return;
    finding(std::string("MILP usage error on a problem it should accept: ") + e.what());
  }
  if (milp.status == SolveStatus::Infeasible && exact.has_schedule())
    finding("MILP says infeasible, exact " + num(exact.makespan) + on(p));
  if (milp.status != SolveStatus::Optimal) return;
  if (!exact.has_schedule()) finding("MILP says optimal, exact infeasible" + on(p));
  if (!(std::abs(milp.makespan - exact.makespan) <= 1e-6 * std::max(1.0, std::abs(exact.makespan))))
    finding("MILP optimum " + num(milp.makespan) + ", exact " + num(exact.makespan) + on(p));
  if (const auto bad = check_schedule(p, milp, 1e-6))
    finding("MILP schedule fails check_schedule: " + *bad + on(p));
}

// A proven exact result (Optimal or Infeasible) against a reference's (the caller skips a
// reference that hit its limit).
template <class Problem, class Schedule>
void check_reference(const Problem& p, const Schedule& exact, const Schedule& ref) {
  if (ref.has_schedule() != exact.has_schedule())
    finding(std::string("exact says ") + std::string(to_string(exact.status)) + ", brute force " +
            std::string(to_string(ref.status)) + on(p));
  if (!exact.has_schedule()) return;
  const double tol = 1e-9 * std::max(1.0, std::abs(ref.makespan));
  if (!(std::abs(exact.makespan - ref.makespan) <= tol))
    finding("exact makespan " + num(exact.makespan) + ", brute force " + num(ref.makespan) + on(p));
}

// The check of both targets: `parse` (text to problem) may reject the input only with an
// InputError; an accepted problem repeats no key, reads back from its JSON text as the same
// problem, and passes `solve_and_check`.
template <class Parse, class SolveAndCheck>
int check_problem_input(const std::uint8_t* data, std::size_t size, Parse&& parse,
                        SolveAndCheck&& solve_and_check) {
  return run([&] {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    expect_input_errors([&] {
      const auto p = parse(text);
      expect_no_error("accepted problem", [&] {
        check_no_duplicate_keys(text);
        const std::string dumped = p.to_json().dump();
        if (!(parse(dumped) == p))
          finding("to_json does not read back as the same problem: " + dumped.substr(0, 200));
        solve_and_check(p);
      });
    });
  });
}

}  // namespace duet::fuzz
