// duet generate NAME: write an instance file, one subcommand per generator of
// model/generators.hpp (the same grammar as a sweep spec's "generate" calls).
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "bench/generator_calls.hpp"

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

struct GenerateFlags {
  GeneratorArgs args;
  std::string out;
};

const CommandRegistrar reg{
    10, [](CLI::App& app) {
      auto* gen = app.add_subcommand(
          "generate", "write an instance file (paper102, a random, crossing, line or table cell)");
      gen->require_subcommand(1);
      for (const Generator& g : generators()) {
        auto flags = std::make_shared<GenerateFlags>();
        auto* sub = gen->add_subcommand(std::string(g.name), std::string(g.help));
        bench::add_generator_options(*sub, g, flags->args);
        sub->add_option("--out", flags->out,
                        "output file ('-' for stdout; default instances/NAME.json)");
        sub->callback([flags, &g] {
          const Instance instance = g.make(flags->args);
          write_instance(instance, flags->out.empty()
                                       ? "instances/" + file_name_part(instance.name()) + ".json"
                                       : flags->out);
        });
      }
    }};

}  // namespace
}  // namespace duet::app
