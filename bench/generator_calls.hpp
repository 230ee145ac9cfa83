#pragma once
// The command-line grammar of the generators (model/generators.hpp, one table): `duet generate`
// builds its subcommands with it, and a sweep spec's "generate" call ("line --arms 3 --tasks
// 150 --seed 1") is parsed by the same options, so the two cannot drift apart.
#include <CLI/CLI.hpp>
#include <string>

#include "model/generators.hpp"

namespace duet::bench {

// Adds the generator's options (--arms, --tasks, --seed, --restricted, --cross, --band, as it
// takes them) to `sub`, writing into `args` (arms and cross preset to the generator's defaults).
void add_generator_options(CLI::App& sub, const Generator& generator, GeneratorArgs& args);

// One call, ranges already expanded: "random --tasks 200 --seed 3 --restricted 0.3". Throws
// InputError(field, ...) naming the call for an unknown generator, flag or value.
Instance generate_call(const std::string& call, const std::string& field);

}  // namespace duet::bench
