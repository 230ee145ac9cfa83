// duet conflict INSTANCE --a FROM,TO --b FROM,TO: one look-up in the conflict relation.
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"

namespace duet::app {
namespace {

struct ConflictFlags {
  std::string instance;
  std::string a;
  std::string b;
  bool json = false;
  RelationOptions relation;
};

ArmState parse_state(const Instance& instance, int arm, const std::string& text) {
  const std::string flag = std::string("--") + static_cast<char>(arm_name(arm) + 32);
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw UsageError(flag, "expected FROM,TO (nodes are task ids or 'home')");
  return {instance.node_of_name(arm, text.substr(0, comma), flag),
          instance.node_of_name(arm, text.substr(comma + 1), flag)};
}

void run(const ConflictFlags& f) {
  const Instance instance = Instance::load(f.instance);
  const ArmState a = parse_state(instance, 0, f.a);
  const ArmState b = parse_state(instance, 1, f.b);
  // One look-up needs no full relation: force the on-demand mode.
  RelationOptions flags = f.relation;
  flags.conflict.dense_limit = 0;
  const LoadedRelation loaded = load_relation(instance, flags);
  const bool c = loaded.relation->conflict(a, b);
  if (f.json) {
    print_json({{"conflict", c}});
    return;
  }
  std::cout << "A " << (a.is_pose() ? "at " : "moving ") << f.a << " vs B "
            << (b.is_pose() ? "at " : "moving ") << f.b << ": " << (c ? "conflict" : "no conflict")
            << "\n";
}

const CommandRegistrar reg{
    22, [](CLI::App& app) {
      auto f = std::make_shared<ConflictFlags>();
      auto* sub = app.add_subcommand(
          "conflict", "whether two arm states conflict (FROM == TO: standing at the pose)");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("--a", f->a, "arm A's state FROM,TO")->required();
      sub->add_option("--b", f->b, "arm B's state FROM,TO")->required();
      sub->add_flag("--json", f->json, "machine-readable output");
      add_options(sub, f->relation.table());
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
