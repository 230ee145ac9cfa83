// duet reproduce INSTANCE --plans 80 --seed S: the seed paper's Tables 3 and 4 with duet's
// exact timing, bound and search beside them (solvers/pipeline/reproduce.hpp), written with
// the CSV, the best plans and figures to out/NAME/.
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "model/problem_builder.hpp"
#include "solvers/pipeline/reproduce.hpp"
#include "viz/figures.hpp"

namespace duet::app {
namespace {

struct ReproduceFlags {
  std::string instance;
  std::string out_dir;
  bool quiet = false;
  ReproduceOptions options;
  RelationOptions relation;
};

void run(const ReproduceFlags& f) {
  SolveControl control;
  if (!f.quiet) control.progress = &std::cerr;
  const Instance instance = Instance::load(f.instance);
  // Before building the relations: the pipeline runs sync-ga, paper and exact, two-arm methods.
  if (method_refusal(instance, Method::SeedHeuristic))
    throw UsageError("reproduce", "the seed's pipeline plans two arms; this cell has " +
                                      std::to_string(instance.num_arms()));
  const LoadedRelation loaded = load_relation(instance, f.relation);
  const ConflictRelation& rel = *loaded.relation;
  const std::string dir = f.out_dir.empty() ? "out/" + file_name_part(instance.name()) : f.out_dir;
  check_writable(dir + "/reproduce.md");  // before the runs, not after them
  const ReproduceResult r = reproduce(instance, rel, f.options, control);
  if (!r.complete) throw NoSolution(r.message, r.status);

  write_plan_file(instance, r.best_sync, dir + "/best_sync.json");
  write_plan_file(instance, r.best_paper_file, dir + "/best_paper.json");
  write_plan_file(instance, r.best_exact_file, dir + "/best_exact.json");
  write_plan_file(instance, r.best_memetic, dir + "/best_memetic.json");
  // Figures: the best heuristic plan and the memetic plan (cell, paths, Gantt), and the
  // memetic plan's coordination diagram.
  const PlanFile& paper = r.best_paper_file;
  const PlanFile& mem = r.best_memetic;
  write_file_atomic(dir + "/best_paper.svg",
                    viz::stack_figures({viz::cell_svg(instance, &paper.plan),
                                        viz::gantt_svg(instance, paper.schedule)}));
  write_file_atomic(dir + "/best_memetic.svg",
                    viz::stack_figures({viz::cell_svg(instance, &mem.plan),
                                        viz::gantt_svg(instance, mem.schedule)}));
  write_file_atomic(
      dir + "/best_memetic_coordination.svg",
      viz::coordination_figure(timed_event_problem(instance, rel, mem.plan), &r.memetic_timing));

  const std::string md = reproduction_markdown(instance, r, f.options, command_line());
  write_file_atomic(dir + "/reproduce.md", md);
  write_file_atomic(dir + "/reproduce.csv", reproduction_csv(r));
  std::cout << md.substr(0, md.find("### Table 3")) << "Tables, CSV and plans written to " << dir
            << "/\n";
}

const CommandRegistrar reg{
    45, [](CLI::App& app) {
      auto f = std::make_shared<ReproduceFlags>();
      auto* sub = app.add_subcommand(
          "reproduce", "regenerate the seed paper's Tables 3 and 4 (plus exact timing and bounds)");
      sub->add_option("instance", f->instance, "instance JSON file")->required();
      sub->add_option("--out-dir", f->out_dir, "output folder (default out/NAME)");
      sub->add_flag("--quiet", f->quiet, "no progress on stderr");
      add_options(sub, f->options.table());
      add_options(sub, f->options.ga.table());
      add_options(sub, f->options.relaxation.table());
      add_options(sub, f->options.memetic.table());
      add_options(sub, f->relation.table());
      interruptible(sub, [f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
