// duet generate paper102 | random | line | table: write instance files.
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "model/generators.hpp"

namespace duet::app {
namespace {

void write_instance(const Instance& instance, const std::string& out) {
  const std::string text = instance.to_json().dump(2) + "\n";
  if (out == "-") {
    std::cout << text;
    return;
  }
  write_file_atomic(out, text);
  std::cerr << "wrote " << out << " (" << instance.num_tasks() << " tasks)\n";
}

struct RandomFlags {
  int arms = 2;
  int tasks = 100;
  std::uint64_t seed = 1;
  double restricted = 0.0;
  std::string out;
};

const CommandRegistrar reg{
    10, [](CLI::App& app) {
      auto* gen = app.add_subcommand(
          "generate", "write an instance file (paper102, a random, line or table cell)");
      gen->require_subcommand(1);

      auto paper_out = std::make_shared<std::string>("instances/paper102.json");
      auto* paper = gen->add_subcommand("paper102", "the default cell of model.md section 6");
      paper->add_option("--out", *paper_out, "output file ('-' for stdout)")->capture_default_str();
      paper->callback([paper_out] { write_instance(paper102(), *paper_out); });

      auto flags = std::make_shared<RandomFlags>();
      auto* random = gen->add_subcommand(
          "random", "random task points over both arms' reach (paper102's arms)");
      random->add_option("--tasks", flags->tasks, "number of tasks")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      random->add_option("--seed", flags->seed, "random seed")->capture_default_str();
      random
          ->add_option("--restricted", flags->restricted, "fraction of tasks given to one arm only")
          ->check(CLI::Range(0.0, 1.0))
          ->capture_default_str();
      random->add_option("--out", flags->out,
                         "output file ('-' for stdout; default instances/NAME.json)");
      random->callback([flags] {
        const Instance instance = random_cell(flags->tasks, flags->seed, flags->restricted);
        write_instance(instance, flags->out.empty()
                                     ? "instances/" + file_name_part(instance.name()) + ".json"
                                     : flags->out);
      });

      // K-arm cells: a row of arms along a board, four arms around a table.
      for (const bool line : {true, false}) {
        auto k = std::make_shared<RandomFlags>();
        k->arms = line ? 3 : 4;
        auto* sub = gen->add_subcommand(
            line ? "line" : "table",
            line ? "K arms of paper102's geometry in a row, neighbours sharing a middle region, "
                   "tasks on a board in front"
                 : "four arms of paper102's geometry around one square table");
        sub->add_option("--arms", k->arms, line ? "number of arms K (2..16)" : "number of arms (4)")
            ->capture_default_str();
        sub->add_option("--tasks", k->tasks, "number of tasks")
            ->check(CLI::PositiveNumber)
            ->capture_default_str();
        sub->add_option("--seed", k->seed, "random seed")->capture_default_str();
        sub->add_option("--restricted", k->restricted,
                        "fraction of the shared tasks given to one of their arms only")
            ->check(CLI::Range(0.0, 1.0))
            ->capture_default_str();
        sub->add_option("--out", k->out,
                        "output file ('-' for stdout; default instances/NAME.json)");
        sub->callback([k, line] {
          const Instance instance = line ? line_cell(k->arms, k->tasks, k->seed, k->restricted)
                                         : table_cell(k->arms, k->tasks, k->seed, k->restricted);
          write_instance(instance, k->out.empty()
                                       ? "instances/" + file_name_part(instance.name()) + ".json"
                                       : k->out);
        });
      }
    }};

}  // namespace
}  // namespace duet::app
