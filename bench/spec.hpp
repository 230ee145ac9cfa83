#pragma once
// Benchmark sweeps (papers/formats.md, "Sweep spec"): one JSON spec names instances (files,
// generator calls, TSPLIB files), methods with their options, seeds and time limits; planning
// expands it into jobs, one run each, and materializes every instance once in the sweep folder:
//
//   DIR/sweep.json         the expanded sweep: the spec, the instances, methods, seeds and
//                          limits (the jobs are their product, expanded again by each reader)
//   DIR/jobs.txt           one line per job, "ID<TAB>INSTANCE<TAB>METHOD<TAB>SEED<TAB>LIMIT";
//                          line k is Slurm array index k
//   DIR/instances/NAME.*   every instance, copied or generated (the runs read only these)
//   DIR/records/ID.json    one record per run (record.hpp), written atomically
//   DIR/plans/ID.json      the plan of a solve run (verified, plan-file format)
//   DIR/cache/             the conflict-relation cache the runs share
//   DIR/logs/              the runners' logs
//
// Job ids are stable: INSTANCE.METHOD.sSEED.tLIMIT, so re-planning an extended spec keeps the
// ids (and the records) of the jobs it already had; a record is reused only while its job's
// definition (instance fingerprint, method, options, seed, limit) is unchanged.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace duet::bench {

enum class RunKind { Solve, Bound, Layout };
std::string_view to_string(RunKind k);

struct SweepInstance {
  std::string name;    // unique in the sweep; names the files and the report rows
  std::string source;  // how it was made: the file given, or the generator call
  std::string file;    // DIR-relative: instances/NAME.json (cells) or instances/NAME.tsp
  bool tsplib = false;
  int vehicles = 2;               // TSPLIB: identical vehicles (cells: the two arms)
  std::uint64_t fingerprint = 0;  // Instance::fingerprint() of cells; hash of the text for TSPLIB
  int tasks = 0;
  // A published or best-known makespan, rounded to 0.01 (the report refuses a lower bound more
  // than 0.005 above it); not part of the jobs' definitions.
  std::optional<double> best_known;
  // Where that value comes from ("literature", "duet", "LKH-3", ...): the report prints it
  // beside the value, so a reader sees which rows are duet's own numbers.
  std::string best_known_source;
};

struct SweepMethod {
  std::string name;  // unique in the sweep: the report's column
  RunKind kind = RunKind::Solve;
  // The options as given: keys are the option names of `duet solve` / `duet bound` /
  // `duet layout` (snake_case, as in plan files' settings; a layout's "space" is a layout spec),
  // checked when the sweep is planned.
  nlohmann::json options = nlohmann::json::object();
  std::vector<std::optional<double>> time_limits;  // empty: the spec's
};

struct Job {
  std::string id;
  int index = 0;  // 1-based: the line of jobs.txt and the Slurm array index
  int instance = 0;
  int method = 0;
  std::uint64_t seed = 1;
  std::optional<double> time_limit;  // seconds; none: the method's own ending
  std::uint64_t definition = 0;      // hash of everything that determines the run
};

struct Sweep {
  std::string name;
  nlohmann::json spec;  // as given
  std::vector<SweepInstance> instances;
  std::vector<SweepMethod> methods;
  std::vector<Job> jobs;
  bool record_plans = true;  // "record": {"plan": false} keeps no plan files
  std::vector<std::uint64_t> seeds{1};
  std::vector<std::optional<double>> time_limits{std::nullopt};
  int not_applicable = 0;  // instance x method pairs left out: solves and layouts of TSPLIB files

  [[nodiscard]] const Job& job(const std::string& id) const;  // throws UsageError naming --job
  [[nodiscard]] const Job& job_at(int index) const;           // throws UsageError (--index)
  [[nodiscard]] nlohmann::json to_json() const;
  static Sweep from_json(const nlohmann::json& j);  // DIR/sweep.json; throws InputError
};

// Reads and expands a spec; relative instance paths are taken from `base_dir` (the spec's
// folder) first, then from the working folder. Throws InputError naming the spec field.
Sweep expand_spec(const nlohmann::json& spec, const std::string& base_dir);

// `duet sweep plan`: expands `spec_path` and writes DIR (sweep.json, jobs.txt, instances/).
// Returns the sweep. Existing records are left alone (their jobs' definitions decide).
Sweep plan_sweep(const std::string& spec_path, const std::string& dir);

// Reads DIR/sweep.json (throws InputError naming the file).
Sweep load_sweep(const std::string& dir);

// The fingerprint of a TSPLIB instance: its file's text and the number of vehicles.
std::uint64_t tsplib_fingerprint(const std::string& text, int vehicles);

// Expands "1..5" into 1 2 3 4 5; a plain number is itself. Throws InputError(field, ...).
std::vector<std::uint64_t> expand_range(const std::string& text, const std::string& field);

}  // namespace duet::bench
