// duet bench-bounds (the table: bench/bounds_bench.cpp): the routing bounds on mTSPLib (eil51,
// berlin52, 2 vehicles, optionally 3), as a Markdown table. Published min-max values (exact
// Euclidean, depot node 1, two vehicles) are shown for reference only.
#include <memory>

#include "app/command.hpp"
#include "app/common.hpp"
#include "bench/bounds_bench.hpp"

namespace duet::app {
namespace {

const CommandRegistrar reg{
    91, [](CLI::App& app) {
      auto f = std::make_shared<bench::BoundsBenchOptions>();
      auto* sub = app.add_subcommand("bench-bounds", "routing bounds on mTSPLib (Markdown table)");
      sub->add_option("--time-limit", f->time_limit, "seconds per instance")->capture_default_str();
      sub->add_option("--dir", f->dir, "folder with eil51.tsp and berlin52.tsp")
          ->capture_default_str();
      sub->add_flag("--three", f->three, "also 3 vehicles");
      sub->add_option("--seed", f->seed, "heuristic seed")->capture_default_str();
      interruptible(sub, [f] { bench::run_bounds_bench(*f); });
    }};

}  // namespace
}  // namespace duet::app
