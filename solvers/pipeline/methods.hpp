#pragma once
// The solve methods and what each needs and gives (as OMPL's PlannerSpecs do for planners): one
// table answers "can this method solve this cell" for every caller, `solve()`, the sweeps and
// the CLI, with one line naming the option when it cannot. `duet solve --list-methods` prints
// the table. A new method adds an enum value, a row here and its member in solve.cpp's Solver
// (one lane for every number of arms).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/instance.hpp"

namespace duet {

enum class Method { Memetic, SyncGa, SeedHeuristic, Exact, Relaxation, Optimal };
std::string_view to_string(Method m);
Method method_from_string(const std::string& name);  // throws UsageError naming --method
const std::vector<std::string>& method_names();

// When a method needs closed tours (the instance's return_home true).
enum class NeedsClosedTours {
  Never,
  Always,         // it starts from the collision-free relaxation, which models closed tours
  BeyondTwoArms,  // its K-arm lane starts from the relaxation's tours; two arms plan open paths
};

struct MethodSpec {
  Method method;
  std::string_view name;  // --method's value, the plan file's meta "method"
  std::string_view summary;
  int min_arms = 2;
  int max_arms = kMaxArms;
  NeedsClosedTours closed_tours = NeedsClosedTours::Never;
  // Where it also reports a proven lower bound: "" (never), "closed tours" (the relaxation's
  // bound needs them), "always".
  std::string_view proves_bound;
  bool anytime = false;     // improves its plan until its limit (it has a default limit)
  std::string_view timing;  // how its plans are timed: the plan file's "timing"
  // Why it plans no more than max_arms arms (the refusal says it), or "" when it plans any.
  std::string_view arms_reason = {};
};

// Every method, in the order of method_names().
const std::vector<MethodSpec>& method_specs();
const MethodSpec& method_spec(Method m);

// Why `method` cannot solve `instance` (one line, no option name), or none when it can.
std::optional<std::string> method_refusal(const Instance& instance, Method method);
// Throws UsageError("--method", method_refusal(...)) when there is one. Callers check before
// building the relations; solve() checks again.
void check_method_applies(const Instance& instance, Method method);

// The table `duet solve --list-methods` prints (Markdown).
std::string method_table();

}  // namespace duet
