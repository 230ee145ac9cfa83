// duet conflict INSTANCE [--arms X,Y] --a FROM,TO --b FROM,TO: one look-up in the conflict
// relation of two arms (A and B unless --arms names others; --a is X's state, --b is Y's).
#include <algorithm>
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"

namespace duet::app {
namespace {

struct ConflictFlags {
  std::string instance;
  std::string a;
  std::string b;
  std::string arms = "A,B";
  bool json = false;
  RelationOptions relation;
};

ArmState parse_state(const Instance& instance, int arm, const std::string& flag,
                     const std::string& text) {
  const auto comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos)
    throw UsageError(flag, "expected FROM,TO (nodes are task ids or 'home')");
  return {instance.node_of_name(arm, text.substr(0, comma), flag),
          instance.node_of_name(arm, text.substr(comma + 1), flag)};
}

void run(const ConflictFlags& f) {
  const Instance instance = Instance::load(f.instance);
  const auto [x, y] = parse_arm_pair(instance, f.arms, "--arms");
  const ArmState a = parse_state(instance, x, "--a", f.a);
  const ArmState b = parse_state(instance, y, "--b", f.b);
  // One look-up needs no full relation: force the on-demand mode.
  RelationOptions flags = f.relation;
  flags.conflict.dense_limit = 0;
  validate_options(flags);
  const ArmPair pair{std::min(x, y), std::max(x, y)};
  const bool meet = instance.num_arms() == 2 || shadows_can_meet(instance, pair, flags.conflict);
  const bool c =
      meet &&
      ConflictRelation(instance, pair, flags.conflict).conflict(x < y ? a : b, x < y ? b : a);
  if (f.json) {
    print_json({{"conflict", c}});
    return;
  }
  std::cout << instance.arm_name(x) << " " << (a.is_pose() ? "at " : "moving ") << f.a << " vs "
            << instance.arm_name(y) << " " << (b.is_pose() ? "at " : "moving ") << f.b << ": "
            << (c ? "conflict" : "no conflict") << (meet ? "" : " (the arms cannot meet)") << "\n";
}

const CommandRegistrar reg{
    22, [](CLI::App& app) {
      auto f = std::make_shared<ConflictFlags>();
      auto* sub = app.add_subcommand(
          "conflict", "whether two arm states conflict (FROM == TO: standing at the pose)");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("--arms", f->arms, "the two arms, by name (X,Y)")->capture_default_str();
      sub->add_option("--a", f->a, "the first arm's state FROM,TO")->required();
      sub->add_option("--b", f->b, "the second arm's state FROM,TO")->required();
      sub->add_flag("--json", f->json, "machine-readable output");
      add_options(sub, f->relation.table());
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
