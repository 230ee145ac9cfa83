#pragma once
// `duet sweep report DIR`: every record of the sweep read back and checked, then the tables.
//
// Checks (a failed one is an InputError naming the record; nothing is written):
//   - each record is complete and current (record.hpp), else its job is listed as missing;
//   - each solve's plan file is read and verified again by the independent verifier, against
//     the sweep's copy of the instance (unless `verify_plans` is off);
//   - on each instance, every proven lower bound is at most every makespan and every upper
//     bound of the relaxation found on it (a violated bound is an error, never a table).
// Tables: per instance x method the runs, mean, best and worst makespan (solves) or bounds
// (bound runs), the gap to the best proven bound of the instance, (makespan - LB) / LB, and the
// time to within 1 % of the best makespan any run found on the instance.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/spec.hpp"

namespace duet::bench {

struct RunRow {
  const Job* job = nullptr;
  std::string instance, method;
  RunKind kind = RunKind::Solve;
  std::string status;  // a solve status, or "error"
  std::string error;
  std::optional<double> makespan, lower_bound, upper_bound;
  // A solve's bound that counts collisions (conflict_clique_*, plan_search) bounds plans only: a
  // bound run's upper value, a relaxation's, may lie below it.
  bool plans_only_bound = false;
  std::vector<std::pair<double, double>> history;  // (seconds since the command's start, value)
  std::optional<double> lower_seconds;             // bound runs: when the lower bound was proven
  double wall = 0.0, cpu = 0.0, memory_mb = 0.0;
  std::string host, commit;
  std::string started_at;  // "YYYY-MM-DDTHH:MM:SSZ", or "" in records without it
  // Layout runs: the makespan and bound above are the written cell's (fingerprint `cell`);
  // today's cell is the sweep's instance.
  std::string cell;
  std::optional<double> today_makespan, today_lower;
  std::optional<double> feasible;  // layout runs: the global stage's feasible evaluations
};

struct InstanceSummary {
  std::string name;
  std::optional<double> best_lower;  // the best proven bound any run found
  std::string best_lower_job;
  std::optional<double> best_makespan;  // the best verified makespan any run found
};

struct MethodSummary {  // one instance x method
  std::string instance, method;
  RunKind kind = RunKind::Solve;
  int runs = 0, errors = 0, interrupted = 0;
  std::string statuses;  // "optimal" when every run's, else "2 optimal, 1 time_limit"
  // Solves: makespans; bound runs: the lower bounds (mean, best = highest, worst = lowest).
  std::optional<double> mean, best, worst;
  std::optional<double> mean_upper, best_upper;  // bound runs: the relaxation's upper bounds
  std::optional<double> worst_upper;
  std::optional<double> upper_at, lower_at;  // bound runs: mean times the final UB / LB came
  std::optional<double> first_at;            // solves: mean time of the first verified plan
  std::optional<double> best_known;          // the instance's, from the spec
  std::string best_known_source;             // and where the spec says it comes from
  // Layout runs: today's mean makespan, and the written cell's reduction 1 - new / today.
  std::optional<double> today_mean, reduction_mean, reduction_best, reduction_worst;
  std::optional<double> lower_mean;     // layout runs: the written cells' proven bounds
  std::optional<double> feasible_mean;  // layout runs: the global stage's feasible evaluations
  std::optional<double> gap_mean, gap_best, gap_worst;  // to the instance's best bound
  // Time to within 1 % of the instance's best makespan: the mean over the runs that got there.
  std::optional<double> time_to_1pct;
  int reached_1pct = 0;
  double mean_wall = 0.0;
};

struct Report {
  std::string name;
  std::vector<RunRow> runs;                                  // job order
  std::vector<std::pair<std::string, std::string>> missing;  // job id, why
  std::vector<InstanceSummary> instances;
  std::vector<MethodSummary> summary;  // instance-major, methods in spec order
  std::vector<std::string> commits;    // distinct git commits of the records
};

struct ReportOptions {
  bool verify_plans = true;
};

Report build_report(const std::string& dir, const Sweep& sweep, const ReportOptions& options = {});

// Which Markdown tables: the side-by-side table (instances x solve methods), the per-method
// table of solves, the bound runs' table, one row per run. Missing jobs are always listed.
struct MarkdownParts {
  bool side_by_side = true;
  bool per_method = true;
  bool bounds = true;
  bool layouts = true;
  bool runs = false;
};
std::string markdown_report(const Report& report, const MarkdownParts& parts = {});
std::string runs_csv(const Report& report);
std::string summary_csv(const Report& report);
// `--figures`: convergence-INSTANCE.svg per instance (the mean best-so-far gap of each method over
// time) and profile.svg (Dolan and More's performance profile) in `out`; returns how many.
int write_report_figures(const Report& report, const std::string& out, std::ostream& log);

// Replaces the text between "<!-- sweep:NAME -->" and "<!-- /sweep:NAME -->" in `document`
// with `block`; throws InputError(what, ...) when the markers are missing.
std::string replace_block(const std::string& document, const std::string& name,
                          const std::string& block, const std::string& what);

// The stamp of a generated table (papers/formats.md, "Table stamps"): the line
//   <!-- table:NAME commit=C date=YYYY-MM-DD command="..." -->
// that `--update` writes as the first line of the block. The commit is the one every record
// ran at (refused, InputError naming them, when the records name several or none: a table
// stands for one build); the date is the latest run's start (UTC).
struct TableStamp {
  std::string name, commit, date, command;
};
TableStamp sweep_stamp(const Report& report, const std::string& command);
// The stamp's line, without a newline; InputError when the command holds '"' or "-->".
std::string stamp_line(const TableStamp& stamp);

}  // namespace duet::bench
