#include "bench/generator_calls.hpp"

#include <vector>

#include "core/errors.hpp"
#include "core/printable.hpp"

namespace duet::bench {

void add_generator_options(CLI::App& sub, const Generator& generator, GeneratorArgs& args) {
  args.arms = generator.default_arms;
  if (generator.default_arms > 0)
    sub.add_option("--arms", args.arms, std::string(generator.arms_help))->capture_default_str();
  if (!generator.random) return;
  sub.add_option("--tasks", args.tasks, "number of tasks")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub.add_option("--seed", args.seed, "random seed")->capture_default_str();
  if (!generator.restricted_help.empty())
    sub.add_option("--restricted", args.restricted, std::string(generator.restricted_help))
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
  args.cross = generator.default_cross;
  if (!generator.cross_help.empty())
    sub.add_option("--cross", args.cross, std::string(generator.cross_help))
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
  if (generator.band)
    sub.add_option("--band", args.band, "width of the band of tasks, mm (|x| <= band / 2)")
        ->check(CLI::Range(0.0, 2100.0))
        ->capture_default_str();
}

Instance generate_call(const std::string& call, const std::string& field) {
  CLI::App app{"generate"};
  app.allow_windows_style_options(false);
  const std::vector<Generator>& table = generators();
  std::vector<GeneratorArgs> args(table.size());
  std::vector<CLI::App*> subs;
  for (std::size_t g = 0; g < table.size(); ++g) {
    subs.push_back(app.add_subcommand(std::string(table[g].name)));
    add_generator_options(*subs.back(), table[g], args[g]);
  }
  app.require_subcommand(1, 1);
  const std::string what = "generator call \"" + printable(call, 80) + "\": ";
  try {
    app.parse(call, false);
    for (std::size_t g = 0; g < table.size(); ++g)
      if (subs[g]->parsed()) return table[g].make(args[g]);
  } catch (const CLI::ParseError& e) {
    throw InputError(field, what + e.what());
  } catch (const UsageError& e) {  // a value the generator refuses (--arms out of its range)
    throw InputError(field, what + e.what());
  }
  throw InputError(field, what + "no generator");  // require_subcommand makes this unreachable
}

}  // namespace duet::bench
