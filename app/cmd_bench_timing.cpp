// duet bench-timing (the tables: bench/timing_bench.cpp): time per solve of the exact
// coordination-diagram algorithm on random cell-like problems (moves alternating with zero-duration
// work, clustered conflicts), and its speed against the CBC MILP of the same problems (same optimum
// checked); with --instance also on the plans of a cell: the sync GA's best plans, neighbours of
// the best one, random plans (cells of three or more arms: the K-chain priority timing and branch
// and bound on the K-arm search's plans); with --search-plan the local search's timings of one
// plan's moves. Markdown tables.
#include <memory>

#include "app/command.hpp"
#include "app/common.hpp"
#include "bench/timing_bench.hpp"

namespace duet::app {
namespace {

const CommandRegistrar reg{
    90, [](CLI::App& app) {
      auto f = std::make_shared<bench::TimingBenchOptions>();
      auto* sub =
          app.add_subcommand("bench-timing", "exact timing solver speed, and against the CBC MILP");
      sub->add_option("--problems", f->problems, "random problems per size")->capture_default_str();
      sub->add_option("--milp-problems", f->milp_problems,
                      "problems per size for the MILP comparison")
          ->capture_default_str();
      sub->add_option("--milp-time-limit", f->milp_time_limit, "seconds per MILP")
          ->capture_default_str();
      sub->add_option("--threshold", f->threshold, "conflict depth threshold (lower: denser)")
          ->capture_default_str();
      sub->add_option("--instance", f->instance,
                      "also time the plans of this cell (sync GA plans, neighbours, random)");
      sub->add_flag("--cell-only", f->cell_only, "skip the random-problem tables");
      sub->add_flag("--multi-chain", f->multi_chain,
                    "only the K-chain table: the branch and bound on random cell-like problems of "
                    "3 and 4 chains (--problems a row)");
      sub->add_option("--search-plan", f->search_plan,
                      "only the local-search table: --problems moves of this plan file's plan "
                      "(of --instance) timed as the memetic search times them")
          ->check(CLI::ExistingFile);
      sub->add_option("--search-cutoff", f->search_cutoff,
                      "with --search-plan: moves are timed with a cutoff this share above the "
                      "plan's makespan (a late-acceptance threshold)")
          ->check(CLI::Range(0.0, 1.0))
          ->capture_default_str();
      add_options(sub, f->relation.table());
      sub->add_option("--seed", f->seed, "random seed")->capture_default_str();
      sub->add_option("--time-limit", f->time_limit, "seconds for the GA");
      sub->add_flag("--quiet", f->quiet, "no progress on stderr");
      add_options(sub, f->ga.table());
      sub->callback([f] {
        stop_on_signals();
        bench::run_timing_bench(*f);
      });
    }};

}  // namespace
}  // namespace duet::app
