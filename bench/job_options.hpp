#pragma once
// A sweep method's options: the option names of `duet solve` (every table of SolveOptions, and
// the relation's) or of `duet bound`, as JSON. They go through the same option tables as the
// command line, so a bad value is the same one-line error, here naming the spec field.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "bench/spec.hpp"
#include "model/conflict_cache.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/layout/design.hpp"
#include "solvers/layout/layout.hpp"
#include "solvers/pipeline/solve.hpp"

namespace duet::bench {

// Throws InputError(field.KEY, reason) for an unknown option or a bad value; returns the options
// in canonical form (each value as its option table writes it).
nlohmann::json check_run_options(RunKind kind, const nlohmann::json& options,
                                 const std::string& field);

struct SolveSetup {
  SolveOptions solve;
  RelationOptions relation;
};
// The job's options: the method's, then its seed and time limit. A sweep's runs share the
// relation cache in DIR/cache and build with one thread unless the options say otherwise (a
// runner gives each run one core).
SolveSetup solve_setup(const nlohmann::json& options, std::uint64_t seed,
                       std::optional<double> time_limit, const std::string& dir);
BoundOptions bound_setup(const nlohmann::json& options, std::uint64_t seed,
                         std::optional<double> time_limit);

struct LayoutSetup {
  LayoutOptions layout;
  ConflictOptions conflict;
  LayoutRegionDefaults region;
  nlohmann::json space = nlohmann::json::object();  // the layout spec ("vary", "region")
};
// A layout run: `duet layout`'s options, its relation's and region defaults', and "space", a
// layout spec (papers/formats.md); the sweep's time limit is the layout's whole limit.
LayoutSetup layout_setup(const nlohmann::json& options, std::uint64_t seed,
                         std::optional<double> time_limit);

}  // namespace duet::bench
