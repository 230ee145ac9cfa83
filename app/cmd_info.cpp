// duet info INSTANCE: reach per arm, travel-time statistics, conflict densities per pair of arms,
// build time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "bench/conflict_stats.hpp"
#include "core/hash.hpp"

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

nlohmann::json densities_json(const std::array<bench::PairDensity, 4>& densities) {
  nlohmann::json dens;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& d = densities[k];
    dens[to_string(bench::kPairTypes[k])] = {
        {"pairs", d.pairs},       {"tested", d.tested}, {"conflicts", d.conflicts},
        {"density", d.density()}, {"exact", d.exact},   {"std_error", d.std_error()}};
  }
  return dens;
}

void print_densities(const std::array<bench::PairDensity, 4>& densities) {
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& d = densities[k];
    if (d.exact)
      std::printf("  %-9s %12llu pairs, %5.2f %% conflict\n", to_string(bench::kPairTypes[k]),
                  static_cast<unsigned long long>(d.pairs), 100.0 * d.density());
    else
      std::printf("  %-9s %12llu pairs, %5.2f %% +- %.2f %% conflict (sampled %llu)\n",
                  to_string(bench::kPairTypes[k]), static_cast<unsigned long long>(d.pairs),
                  100.0 * d.density(), 100.0 * d.std_error(),
                  static_cast<unsigned long long>(d.tested));
  }
}

nlohmann::json relation_json(const ConflictRelation& rel, const PairLoad& load, double density_s) {
  return {{"mode", rel.never()   ? "disjoint"
                   : rel.dense() ? "dense"
                                 : "on-demand"},
          {"states", {{"A", rel.states(0)}, {"B", rel.states(1)}}},
          {"tolerance_mm", rel.tolerance()},
          {"cache", to_string(load.cache)},
          {"cache_file", load.cache_file},
          {"build_seconds", rel.build_seconds()},
          {"pair_tests", rel.pair_tests()},
          {"density_seconds", density_s}};
}

void run(const InfoFlags& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const Instance instance = Instance::load(f.instance);
  const double load_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const LoadedCell loaded = load_cell(instance, f.relation);
  const CellConflicts& cell = *loaded.conflicts;
  const int arms = instance.num_arms();
  struct PairInfo {
    std::array<bench::PairDensity, 4> densities;
    double seconds = 0.0;
  };
  std::vector<PairInfo> pairs;
  for (const ArmPair p : cell.pairs()) {
    const auto t1 = std::chrono::steady_clock::now();
    PairInfo info{bench::conflict_densities(instance, cell.pair(p.first, p.second), f.samples, 1)};
    info.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    pairs.push_back(info);
  }

  std::vector<int> reach(static_cast<std::size_t>(arms), 0), only(reach.size(), 0);
  int shared = 0;
  for (int t = 0; t < instance.num_tasks(); ++t) {
    int by = 0, last = -1;
    for (int a = 0; a < arms; ++a)
      if (instance.serves(a, t)) ++reach[a], ++by, last = a;
    if (by == 1) ++only[last];
    shared += by > 1;
  }
  nlohmann::json j;
  j["instance"] = instance.name();
  j["fingerprint"] = to_hex(instance.fingerprint());
  j["tasks"] = instance.num_tasks();
  j["arms"] = arms;
  nlohmann::json served, travel;
  for (int a = 0; a < arms; ++a) {
    served[instance.arm_name(a)] = reach[a];
    travel[instance.arm_name(a)] = travel_stats(instance.nodes(a));
  }
  // Two arms: "both"; more: tasks two or more arms may serve.
  served[arms == 2 ? "both" : "shared"] = shared;
  for (int a = 0; a < arms; ++a) served[instance.arm_name(a) + "_only"] = only[a];
  j["served_by"] = served;
  j["travel_time_s"] = travel;
  if (arms == 2) {  // the one pair at the top level, as two-arm tools read it
    j["conflicts"] = densities_json(pairs[0].densities);
    j["relation"] = relation_json(cell.two_arm(), loaded.pairs[0], pairs[0].seconds);
  } else {
    nlohmann::json list = nlohmann::json::array();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const ArmPair p = loaded.pairs[k].arms;
      list.push_back({{"arms", {instance.arm_name(p.first), instance.arm_name(p.second)}},
                      {"can_meet", loaded.pairs[k].can_meet},
                      {"conflicts", densities_json(pairs[k].densities)},
                      {"relation", relation_json(cell.pair(p.first, p.second), loaded.pairs[k],
                                                 pairs[k].seconds)}});
    }
    j["pairs"] = list;
  }
  j["load_seconds"] = load_s;
  if (f.json) {
    print_json(j);
    return;
  }
  std::printf("instance %s (%s): %d tasks\n", instance.name().c_str(),
              to_hex(instance.fingerprint()).c_str(), instance.num_tasks());
  if (arms == 2) {
    std::printf("served by A: %d, by B: %d, by both: %d (A only %d, B only %d)\n", reach[0],
                reach[1], shared, only[0], only[1]);
  } else {
    std::printf("%d arms; served by", arms);
    for (int a = 0; a < arms; ++a)
      std::printf("%s %s: %d (only %d)", a ? "," : "", instance.arm_name(a).c_str(), reach[a],
                  only[a]);
    std::printf("; by two or more: %d\n", shared);
  }
  for (int a = 0; a < arms; ++a) {
    const auto& s = j["travel_time_s"][instance.arm_name(a)];
    std::printf("travel time %s: min %.3f s, mean %.3f s, max %.3f s over %d nodes\n",
                instance.arm_name(a).c_str(), s["min"].get<double>(), s["mean"].get<double>(),
                s["max"].get<double>(), instance.nodes(a).size());
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const ArmPair p = loaded.pairs[k].arms;
    const ConflictRelation& rel = cell.pair(p.first, p.second);
    const std::string who =
        arms == 2 ? "" : " " + instance.arm_name(p.first) + "-" + instance.arm_name(p.second);
    if (rel.never()) {
      std::printf("conflict relation%s: the arms cannot meet (no pair tested)\n", who.c_str());
      continue;
    }
    std::printf("conflict relation%s: %s, %u x %u states, tolerance %.3g mm, cache %s, %.3f s\n",
                who.c_str(), rel.dense() ? "dense" : "on demand", rel.states(0), rel.states(1),
                rel.tolerance(), to_string(loaded.pairs[k].cache), rel.build_seconds());
    if (!loaded.pairs[k].cache_problem.empty())
      std::printf("  (cache file rejected: %s)\n", loaded.pairs[k].cache_problem.c_str());
    print_densities(pairs[k].densities);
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
