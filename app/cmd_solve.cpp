// duet solve INSTANCE --method memetic|sync-ga|paper|exact|relaxation: plan, time, verify, write
// the plan file. The solve itself is one library call (solvers/pipeline/solve.hpp).
#include <iomanip>
#include <iostream>
#include <optional>

#include "app/command.hpp"
#include "app/common.hpp"
#include "solvers/pipeline/solve.hpp"

namespace duet::app {
namespace {

struct SolveFlags {
  std::string instance;
  std::string out;
  bool json = false;
  bool quiet = false;
  SolveOptions options;
  RelationOptions relation;
};

void run(const SolveFlags& f) {
  SolveControl control;                       // the time limit counts from here, loading included
  if (!f.out.empty()) check_writable(f.out);  // before the search, not after its time limit
  if (!f.quiet) {
    control.progress = &std::cerr;
    std::vector<std::string> changed = f.options.non_defaults();
    for (const auto& s : options_non_defaults(f.relation)) changed.push_back(s);
    log_settings(changed);
  }
  const Instance instance = Instance::load(f.instance);
  check_method_applies(instance, f.options.method);
  RelationOptions relation = f.relation;
  relation.time_limit = f.options.effective_time_limit();  // a cold dense build must fit it
  const LoadedCell loaded = load_cell(instance, relation);
  if (control.progress)
    for (const PairLoad& p : loaded.pairs)
      if (!p.on_demand_reason.empty())
        *control.progress << "relation of arms " << p.arms.first << " and " << p.arms.second << ": "
                          << p.on_demand_reason << " (not cached; `duet info " << f.instance
                          << "` builds and caches it)\n";
  const SolveResult r = solve(instance, *loaded.conflicts, f.options, control);
  if (!r.has_plan()) {
    // Scripts reading --json still get a status (time_limit: no plan within the limit).
    if (f.json) print_json(summary_json(r));
    throw NoSolution(r.message, r.status);  // exit 3, or 5 after a signal
  }
  if (!f.out.empty()) write_plan_file(instance, *r.file, f.out);
  if (f.json) {
    nlohmann::json summary = summary_json(r);
    summary["out"] = f.out;
    print_json(summary);
    return;
  }
  std::cout << to_string(r.method) << ": makespan " << r.makespan() << " s (" << r.file->timing;
  if (r.ga) std::cout << "; best GA plan " << r.ga->makespans[0] << " s";
  std::cout << "; " << to_string(r.status) << ")" << (f.out.empty() ? "" : ", written to " + f.out)
            << "\n";
  // Say which bound it is (proven within the solve's bound budget, --bound-time), and where a
  // stronger one comes from.
  if (r.lower_bound) {
    const std::string& m = r.lower_bound_method;
    const char* source = m == "plan_search"                   ? "the plan search's"
                         : m.rfind("conflict_clique", 0) == 0 ? "counting collisions"
                                                              : "collision-free relaxation";
    std::cout << "proven lower bound " << *r.lower_bound << " s (" << source << ", " << m
              << "), gap " << std::fixed << std::setprecision(2) << 100.0 * r.gap().value_or(0.0)
              << std::defaultfloat << std::setprecision(6) << " %";
    if (m.rfind("conflict_clique", 0) == 0)
      std::cout << "; `duet bound " << f.instance << " --time-limit 120 --collisions` proves more";
    else if (m != "plan_search")
      std::cout << "; `duet bound " << f.instance
                << " --time-limit 120` proves more of the relaxation";
    std::cout << "\n";
  }
}

const CommandRegistrar reg{
    30, [](CLI::App& app) {
      auto f = std::make_shared<SolveFlags>();
      auto* sub = app.add_subcommand("solve", "plan every arm and write a verified plan file");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("--out", f->out, "plan file to write");
      sub->add_flag("--json", f->json, "machine-readable summary on stdout");
      sub->add_flag("--quiet", f->quiet, "no progress on stderr");
      sub->add_flag_callback(
          "--list-methods",
          [] {
            std::cout << method_table();
            throw CLI::Success();
          },
          "print what each --method plans, needs and proves, and exit");
      for (OptionTable& t : f->options.tables()) add_options(sub, t);
      add_options(sub, f->relation.table());
      interruptible(sub, [f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
