// duet verify INSTANCE PLAN: the independent check of a plan file's schedule.
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "core/hash.hpp"
#include "core/printable.hpp"
#include "model/plan_file.hpp"
#include "model/verify.hpp"

namespace duet::app {
namespace {

struct VerifyFlags {
  std::string instance;
  std::string plan;
  bool json = false;
  RelationOptions relation;
};

void run(const VerifyFlags& f) {
  const Instance instance = Instance::load(f.instance);
  const PlanFile file = read_plan_file(instance, f.plan);
  std::vector<std::string> errors;
  const auto fp = file.meta.find("instance_fingerprint");
  if (fp != file.meta.end() && *fp != to_hex(instance.fingerprint()))
    errors.push_back("the plan was made for another instance (fingerprint " +
                     printable(fp->dump(), 40) + ")");
  const LoadedCell cell = load_cell(instance, f.relation);
  const VerifyReport rep = verify_schedule(instance, *cell.conflicts, file.plan, file.schedule);
  errors.insert(errors.end(), rep.errors.begin(), rep.errors.end());
  if (f.json) {
    print_json(
        {{"valid", errors.empty()}, {"makespan", file.schedule.makespan}, {"errors", errors}});
  } else if (errors.empty()) {
    std::cout << "valid: makespan " << file.schedule.makespan << " s (" << printable(file.timing)
              << ")\n";
  } else {
    for (const auto& e : errors) std::cout << "invalid: " << e << "\n";
  }
  if (!errors.empty()) throw PlanError(f.plan, "invalid plan: " + errors.front());
}

const CommandRegistrar reg{
    35, [](CLI::App& app) {
      auto f = std::make_shared<VerifyFlags>();
      auto* sub = app.add_subcommand(
          "verify", "check a plan file's schedule against the instance (independent verifier)");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("plan", f->plan, "plan JSON file")->required();
      sub->add_flag("--json", f->json, "machine-readable output");
      add_options(sub, f->relation.table());
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
