#include "solvers/sweep/options.hpp"

#include <algorithm>
#include <vector>

#include "model/errors.hpp"
#include "model/printable.hpp"

namespace duet::sweep {
namespace {

// Sets each key of `options` in whichever table has an entry of that name.
void apply(std::vector<OptionTable> tables, const nlohmann::json& options,
           const std::string& field) {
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
}

std::vector<OptionTable> solve_tables(SolveSetup& s) {
  std::vector<OptionTable> tables = s.solve.tables();
  tables.push_back(s.relation.table());
  return tables;
}

}  // namespace

void check_run_options(RunKind kind, const nlohmann::json& options, const std::string& field) {
  if (kind == RunKind::Solve) {
    SolveSetup s;
    apply(solve_tables(s), options, field);
  } else {
    BoundOptions b;
    apply({b.table()}, options, field);
  }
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

}  // namespace duet::sweep
