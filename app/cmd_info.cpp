// duet info INSTANCE: reach, travel-time statistics, conflict densities, build time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "model/conflict_stats.hpp"
#include "model/hash.hpp"

namespace duet::app {
namespace {

struct InfoFlags {
  std::string instance;
  bool json = false;
  std::uint64_t samples = 20000;
  RelationOptions relation;
};

nlohmann::json travel_stats(const ArmNodes& nodes) {
  double lo = 1e300, hi = 0.0, sum = 0.0;
  std::uint64_t count = 0;
  for (int u = 0; u < nodes.size(); ++u)
    for (int v = 0; v < nodes.size(); ++v) {
      if (u == v) continue;
      const double t = nodes.travel_time(u, v).value();
      lo = std::min(lo, t);
      hi = std::max(hi, t);
      sum += t;
      ++count;
    }
  if (count == 0) return {{"min", 0.0}, {"mean", 0.0}, {"max", 0.0}};
  return {{"min", lo}, {"mean", sum / static_cast<double>(count)}, {"max", hi}};
}

void run(const InfoFlags& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const Instance instance = Instance::load(f.instance);
  const double load_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const LoadedRelation loaded = load_relation(instance, f.relation);
  const ConflictRelation& rel = *loaded.relation;
  const auto t1 = std::chrono::steady_clock::now();
  const auto densities = conflict_densities(instance, rel, f.samples, 1);
  const double density_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();

  int reach_a = 0, reach_b = 0, both = 0;
  for (int t = 0; t < instance.num_tasks(); ++t) {
    const bool a = instance.serves(0, t);
    const bool b = instance.serves(1, t);
    reach_a += a;
    reach_b += b;
    both += a && b;
  }
  nlohmann::json j;
  j["instance"] = instance.name();
  j["fingerprint"] = to_hex(instance.fingerprint());
  j["tasks"] = instance.num_tasks();
  j["served_by"] = {{"A", reach_a},
                    {"B", reach_b},
                    {"both", both},
                    {"A_only", reach_a - both},
                    {"B_only", reach_b - both}};
  j["travel_time_s"] = {{"A", travel_stats(instance.nodes(0))},
                        {"B", travel_stats(instance.nodes(1))}};
  nlohmann::json dens;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& d = densities[k];
    dens[to_string(kPairTypes[k])] = {{"pairs", d.pairs},         {"tested", d.tested},
                                      {"conflicts", d.conflicts}, {"density", d.density()},
                                      {"exact", d.exact},         {"std_error", d.std_error()}};
  }
  j["conflicts"] = dens;
  j["relation"] = {{"mode", rel.dense() ? "dense" : "on-demand"},
                   {"states", {{"A", rel.states(0)}, {"B", rel.states(1)}}},
                   {"tolerance_mm", rel.tolerance()},
                   {"cache", to_string(loaded.cache)},
                   {"cache_file", loaded.cache_file},
                   {"build_seconds", rel.build_seconds()},
                   {"pair_tests", rel.pair_tests()},
                   {"density_seconds", density_s}};
  j["load_seconds"] = load_s;
  if (f.json) {
    print_json(j);
    return;
  }
  std::printf("instance %s (%s): %d tasks\n", instance.name().c_str(),
              to_hex(instance.fingerprint()).c_str(), instance.num_tasks());
  std::printf("served by A: %d, by B: %d, by both: %d (A only %d, B only %d)\n", reach_a, reach_b,
              both, reach_a - both, reach_b - both);
  for (int a = 0; a < kArms; ++a) {
    const auto& s = j["travel_time_s"][std::string(1, arm_name(a))];
    std::printf("travel time %c: min %.3f s, mean %.3f s, max %.3f s over %d nodes\n", arm_name(a),
                s["min"].get<double>(), s["mean"].get<double>(), s["max"].get<double>(),
                instance.nodes(a).size());
  }
  std::printf("conflict relation: %s, %u x %u states, tolerance %.3g mm, cache %s, %.3f s\n",
              rel.dense() ? "dense" : "on demand", rel.states(0), rel.states(1), rel.tolerance(),
              to_string(loaded.cache), rel.build_seconds());
  if (!loaded.cache_problem.empty())
    std::printf("  (cache file rejected: %s)\n", loaded.cache_problem.c_str());
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& d = densities[k];
    if (d.exact)
      std::printf("  %-9s %12llu pairs, %5.2f %% conflict\n", to_string(kPairTypes[k]),
                  static_cast<unsigned long long>(d.pairs), 100.0 * d.density());
    else
      std::printf("  %-9s %12llu pairs, %5.2f %% +- %.2f %% conflict (sampled %llu)\n",
                  to_string(kPairTypes[k]), static_cast<unsigned long long>(d.pairs),
                  100.0 * d.density(), 100.0 * d.std_error(),
                  static_cast<unsigned long long>(d.tested));
  }
}

const CommandRegistrar reg{
    20, [](CLI::App& app) {
      auto f = std::make_shared<InfoFlags>();
      auto* sub = app.add_subcommand("info", "summarize an instance and its conflict relation");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_flag("--json", f->json, "machine-readable output");
      sub->add_option("--samples", f->samples,
                      "sampled pairs per type when the relation is on demand")
          ->capture_default_str();
      add_options(sub, f->relation.table());
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
