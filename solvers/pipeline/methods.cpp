#include "solvers/pipeline/methods.hpp"

#include <sstream>
#include <stdexcept>

#include "core/errors.hpp"

namespace duet {
namespace {

// Function-local statics: the tables are read by option tables built at any time.
const std::vector<MethodSpec>& specs() {
  static const std::vector<MethodSpec> table = {
      {Method::Memetic, "memetic",
       "search on the exact makespan from the relaxation's tours (and, with two arms, the GA's "
       "plans)",
       2, kMaxArms, NeedsClosedTours::BeyondTwoArms, "closed tours", true,
       "exact-async (K arms: branch-and-bound when the re-timing is cut short)"},
      {Method::SyncGa, "sync-ga", "the seed's synchronized GA, its best plan in synchronized steps",
       2, 2, NeedsClosedTours::Never, "", false, "sync",
       "its synchronized steps align two sequences by dynamic programming over the collision "
       "matrix of task pairs; K sequences would need a K-dimensional alignment, exponential in K"},
      {Method::SeedHeuristic, "paper",
       "the GA's N best plans through the seed's partially asynchronous heuristic", 2, 2,
       NeedsClosedTours::Never, "", false, "paper-async",
       "it starts from the GA's synchronized two-arm plans, and the seed's cases I-IV (Eq. 3-11) "
       "shift one arm's start against the other's"},
      {Method::Exact, "exact", "the GA's N best plans' sequences, each timed optimally", 2, 2,
       NeedsClosedTours::Never, "", false, "exact-async",
       "it times the GA's plans, which are two-arm (see sync-ga)"},
      {Method::Relaxation, "relaxation", "the collision-free relaxation's tours, timed exactly", 2,
       kMaxArms, NeedsClosedTours::Always, "", false,
       "exact-async (K arms: branch-and-bound when the re-timing is cut short)"},
      {Method::Optimal, "optimal",
       "small cells: branch and bound over assignments, sequences and timings from the memetic's "
       "plan; proves the optimum, or reports the best bound when stopped",
       2, kMaxArms, NeedsClosedTours::BeyondTwoArms, "always", true, "exact-async"},
  };
  return table;
}

}  // namespace

std::string_view to_string(Method m) {
  return method_spec(m).name;
}

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const MethodSpec& s : specs()) v.emplace_back(to_string(s.method));
    return v;
  }();
  return names;
}

Method method_from_string(const std::string& name) {
  for (const MethodSpec& s : specs())
    if (to_string(s.method) == name) return s.method;
  throw UsageError("--method", "unknown method '" + name.substr(0, 40) + "'");
}

const std::vector<MethodSpec>& method_specs() {
  return specs();
}

const MethodSpec& method_spec(Method m) {
  for (const MethodSpec& s : specs())
    if (s.method == m) return s;
  throw std::logic_error("method_spec: a method without a row");
}

std::optional<std::string> method_refusal(const Instance& instance, Method method) {
  const MethodSpec& s = method_spec(method);
  const int arms = instance.num_arms();
  const std::string name(to_string(method));
  if (arms < s.min_arms || arms > s.max_arms)
    return s.max_arms == 2
               ? name + " is one of the seed's two-arm methods (" + std::string(s.arms_reason) +
                     "); this cell has " + std::to_string(arms) +
                     " arms (use memetic or relaxation)"
               : name + " plans " + std::to_string(s.min_arms) + " to " +
                     std::to_string(s.max_arms) + " arms; this cell has " + std::to_string(arms);
  if (!instance.return_home()) {
    if (s.closed_tours == NeedsClosedTours::Always)
      return name + " needs closed tours (return_home true)";
    if (s.closed_tours == NeedsClosedTours::BeyondTwoArms && arms > 2)
      return name + " on " + std::to_string(arms) +
             " arms starts from the relaxation's closed tours (return_home true)";
  }
  return std::nullopt;
}

void check_method_applies(const Instance& instance, Method method) {
  if (auto why = method_refusal(instance, method)) throw UsageError("--method", *why);
}

std::string method_table() {
  std::ostringstream o;
  o << "| method | arms | closed tours | proven bound | anytime | timing | what it does |\n"
    << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodSpec& s : specs()) {
    const char* closed = s.closed_tours == NeedsClosedTours::Always          ? "needed"
                         : s.closed_tours == NeedsClosedTours::BeyondTwoArms ? "needed from 3 arms"
                                                                             : "no";
    const std::string arms = s.min_arms == s.max_arms
                                 ? std::to_string(s.min_arms)
                                 : std::to_string(s.min_arms) + "-" + std::to_string(s.max_arms);
    o << "| " << to_string(s.method) << " | " << arms << " | " << closed << " | "
      << (s.proves_bound.empty()       ? std::string("no")
          : s.proves_bound == "always" ? std::string("yes")
                                       : "yes (" + std::string(s.proves_bound) + ")")
      << " | " << (s.anytime ? "yes" : "no") << " | " << s.timing << " | " << s.summary << " |\n";
  }
  for (const MethodSpec& s : specs())
    if (!s.arms_reason.empty())
      o << "\n"
        << to_string(s.method) << ": " << s.max_arms << " arms only: " << s.arms_reason << ".\n";
  return o.str();
}

}  // namespace duet
