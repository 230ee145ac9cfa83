#pragma once
// `duet sweep run DIR --job ID`: one job through the library (solve() or compute_bounds()), its
// plan verified by the independent verifier, its record written atomically (record.hpp).
//
// Resuming: a job whose record is complete and current is skipped; a missing, corrupt or stale
// record (its job's definition changed) and an error record are run again. An interrupted
// record (SIGTERM from a scheduler at its time limit, SIGINT) is kept unless
// `rerun_interrupted`: a scheduler's stop at the job's limit would come again.
#include <chrono>
#include <nlohmann/json.hpp>
#include <string>

#include "bench/spec.hpp"
#include "core/termination.hpp"

namespace duet::bench {

struct RunFlags {
  bool force = false;              // run even when a valid record exists
  bool rerun_interrupted = false;  // run again when the record says "interrupted"
  std::ostream* progress = nullptr;
};

// Whether a job runs, given its record (null: no valid one): no valid record, an error record,
// `force`, or an interrupted record with `rerun_interrupted`. The one rule of `sweep run` and
// of the runners that pick the jobs to start.
bool should_run(const nlohmann::json& record, const RunFlags& flags);

struct RunOutcome {
  bool skipped = false;
  std::string reason;  // why the job ran ("no record", "corrupt: ...") or was skipped
  nlohmann::json record;
  int exit_code = 0;  // as `duet solve` would end (ExitCode, core/errors.hpp)
};

// `start`: when the command started (the record's wall time counts from there). `stop`: the
// external stop (SIGTERM, SIGINT); the job's time limit is the solve's own.
RunOutcome run_job(const std::string& dir, const Sweep& sweep, const Job& job,
                   const RunFlags& flags, const Termination& stop,
                   std::chrono::steady_clock::time_point start);

}  // namespace duet::bench
