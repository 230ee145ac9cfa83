// duet plot INSTANCE PLAN --out FILE.svg: standalone SVG figures of a plan file: the cell
// with the tool paths, the Gantt chart of the schedule, or the coordination diagram of the
// plan's timed-event problem with the schedule's path.
#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

#include "app/command.hpp"
#include "app/common.hpp"
#include "model/plan_file.hpp"
#include "model/problem_builder.hpp"
#include "viz/figures.hpp"

namespace duet::app {
namespace {

struct PlotFlags {
  std::string instance;
  std::string plan;
  std::string out;
  std::string kind = "all";
  std::string arms = "A,B";
  RelationOptions relation;
};

// The plan file's schedule of the pair's two arms as start times of their operation chains;
// the schedule must list the chains' operations in order.
TimedEventSchedule timed_schedule(const Instance& instance, const PlanFile& file, ArmPair pair,
                                  const std::string& path) {
  TimedEventSchedule s;
  s.status = SolveStatus::Feasible;
  s.makespan = 0.0;  // the pair's own end
  for (const int a : {pair.first, pair.second}) {
    const auto chain = operation_chain(instance, a, file.plan.tasks[a]);
    const auto& ops = file.schedule.ops[a];
    if (ops.size() != chain.size())
      throw PlanError(path + ": schedule." + instance.arm_name(a) + " has " +
                      std::to_string(ops.size()) + " operations, the sequence's chain " +
                      std::to_string(chain.size()));
    for (std::size_t k = 0; k < ops.size(); ++k) {
      if (ops[k].kind != chain[k].kind || ops[k].from != chain[k].from || ops[k].to != chain[k].to)
        throw PlanError(path + ": schedule." + instance.arm_name(a) + "[" + std::to_string(k) +
                        "]: not the operation the sequence implies");
      (a == pair.first ? s.start_a : s.start_b).push_back(ops[k].start);
      s.makespan = std::max(s.makespan, ops[k].end);
    }
  }
  // Two arms: the plan's makespan, as the file gives it.
  if (instance.num_arms() == 2) s.makespan = file.schedule.makespan;
  return s;
}

void run(const PlotFlags& f) {
  check_writable(f.out);
  const Instance instance = Instance::load(f.instance);
  const PlanFile file = read_plan_file(instance, f.plan);
  std::string svg;
  if (f.kind == "cell") {
    svg = viz::cell_figure(instance, &file.plan);
  } else if (f.kind == "gantt") {
    svg = viz::gantt_figure(instance, file.schedule);
  } else if (f.kind == "coordination") {
    // The pair in index order: x is the arm that comes first in the instance.
    const auto [x, y] = parse_arm_pair(instance, f.arms, "--arms");
    const ArmPair pair{std::min(x, y), std::max(x, y)};
    const TimedEventSchedule schedule = timed_schedule(instance, file, pair, f.plan);
    validate_options(f.relation);
    CacheOptions cache;
    if (!f.relation.no_cache) cache.directory = f.relation.cache_dir;
    const LoadedRelation loaded =
        load_or_build_relation(instance, pair, f.relation.conflict, cache);
    const TimedEventProblem problem = timed_event_problem(instance, *loaded.relation, file.plan);
    svg = viz::coordination_figure(
        problem, &schedule,
        {instance.arm_name(pair.first), instance.arm_name(pair.second), pair.first, pair.second});
  } else {
    svg = viz::stack_figures(
        {viz::cell_svg(instance, &file.plan), viz::gantt_svg(instance, file.schedule)});
  }
  write_file_atomic(f.out, svg);
}

const CommandRegistrar reg{
    60, [](CLI::App& app) {
      auto f = std::make_shared<PlotFlags>();
      auto* sub = app.add_subcommand("plot", "draw a plan as a standalone SVG figure");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("plan", f->plan, "plan JSON file")->required();
      sub->add_option("--out", f->out, "SVG file to write")->required();
      sub->add_option("--kind", f->kind,
                      "cell (reach and tool paths), gantt, coordination (diagram of the "
                      "plan's timed-event problem), all (cell above gantt)")
          ->check(CLI::IsMember({"cell", "gantt", "coordination", "all"}))
          ->capture_default_str();
      sub->add_option("--arms", f->arms,
                      "coordination: the two arms of the diagram, by name (X,Y; drawn in the "
                      "instance's order)")
          ->capture_default_str();
      add_options(sub, f->relation.table());
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
