#include "bench/job_options.hpp"

#include <algorithm>
#include <vector>

#include "core/errors.hpp"
#include "core/printable.hpp"

namespace duet::bench {
namespace {

// Sets each key of `options` in whichever table has an entry of that name; returns the options
// as the tables hold them (60 and "60" alike become 60), so equal settings hash alike.
nlohmann::json apply(std::vector<OptionTable> tables, const nlohmann::json& options,
                     const std::string& field) {
  nlohmann::json canonical = nlohmann::json::object();
  if (!options.is_object()) throw InputError(field, "expected a JSON object of options");
  for (const auto& [key, value] : options.items()) {
    const std::string where = field + "." + printable(key, 60);
    OptionTable::Entry* entry = nullptr;
    for (OptionTable& t : tables)
      for (OptionTable::Entry& e : t.entries())
        if (e.name == key) entry = &e;
    if (!entry) throw InputError(where, "unknown option");
    try {
      entry->from_json(value);
      canonical[key] = entry->to_json();
    } catch (const UsageError& e) {
      // "--flag: reason" -> "field.key: reason"
      const std::string what = e.what();
      const std::size_t colon = what.find(": ");
      throw InputError(where, colon == std::string::npos ? what : what.substr(colon + 2));
    }
  }
  for (const OptionTable& t : tables) {
    try {
      t.validate();
    } catch (const UsageError& e) {
      throw InputError(field, e.what());
    }
  }
  return canonical;
}

std::vector<OptionTable> layout_tables(LayoutSetup& s) {
  return {s.layout.table(), layout_conflict_table(s.conflict), layout_region_table(s.region)};
}

// A layout's options without "space", which is a layout spec, not an option.
nlohmann::json without_space(const nlohmann::json& options) {
  nlohmann::json o = options;
  if (o.is_object()) o.erase("space");
  return o;
}

std::vector<OptionTable> solve_tables(SolveSetup& s) {
  std::vector<OptionTable> tables = s.solve.tables();
  tables.push_back(s.relation.table());
  return tables;
}

}  // namespace

nlohmann::json check_run_options(RunKind kind, const nlohmann::json& options,
                                 const std::string& field) {
  if (kind == RunKind::Solve) {
    SolveSetup s;
    return apply(solve_tables(s), options, field);
  }
  if (kind == RunKind::Bound) {
    BoundOptions b;
    return apply({b.table()}, options, field);
  }
  LayoutSetup s;
  nlohmann::json canonical = apply(layout_tables(s), without_space(options), field);
  if (options.contains("space")) {
    if (!options["space"].is_object())
      throw InputError(field + ".space", "expected a layout spec (a JSON object)");
    canonical["space"] = options["space"];
  }
  return canonical;
}

SolveSetup solve_setup(const nlohmann::json& options, std::uint64_t seed,
                       std::optional<double> time_limit, const std::string& dir) {
  SolveSetup s;
  s.relation.cache_dir = dir + "/cache";
  s.relation.conflict.threads = 1;
  apply(solve_tables(s), options, "options");
  s.solve.seed = seed;
  if (time_limit) s.solve.time_limit = *time_limit;
  return s;
}

BoundOptions bound_setup(const nlohmann::json& options, std::uint64_t seed,
                         std::optional<double> time_limit) {
  BoundOptions b;
  apply({b.table()}, options, "options");
  b.seed = seed;
  if (time_limit) b.time_limit = *time_limit;
  return b;
}

LayoutSetup layout_setup(const nlohmann::json& options, std::uint64_t seed,
                         std::optional<double> time_limit) {
  LayoutSetup s;
  s.conflict.threads = 1;
  apply(layout_tables(s), without_space(options), "options");
  if (options.contains("space")) s.space = options["space"];
  s.layout.seed = seed;
  if (time_limit) s.layout.time_limit = *time_limit;
  return s;
}

}  // namespace duet::bench
