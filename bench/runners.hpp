#pragma once
// The sweep runners (papers/sweeps.md): real engines start the jobs, duet only expands the spec,
// runs one job per process (`duet sweep run`) and checks the records afterwards.
//   run_local: GNU parallel on this machine (or many over ssh, --sshloginfile), or one job after
//              another without it;
//   run_slurm: an sbatch job array per block of jobs, optionally submitted (and waited for);
//   run_batch: several jobs in one process, each in a child forked after start-up.
// A stop request (SIGINT, SIGTERM: interrupt_flag()) is passed on to the engine; the records
// that exist stay, and a later call resumes.
#include <chrono>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "bench/spec.hpp"

namespace duet::bench {

// This binary (/proc/self/exe), which the runners start once per job or batch.
std::string self_path();

// After a runner: every job's record read back; prints a count line to `log` and throws
// RunFailure when some job has no valid record or an error record.
void check_records(const std::string& dir, const Sweep& sweep, const std::string& runner,
                   std::ostream& log);

// Runs `run_one(job, start)` for each job: one job in this process (from `start`, when the
// command started); several each in a child forked after start-up (from the fork), so that each
// record has its own clock, CPU time and peak memory while the batch loads duet once. Stops
// starting jobs at a stop request. The result: the first Interrupted exit code, else the first
// non-zero one, else 0.
int run_batch(const std::vector<const Job*>& jobs, std::chrono::steady_clock::time_point start,
              const std::function<int(const Job&, std::chrono::steady_clock::time_point)>& run_one);

struct LocalOptions {
  std::string dir;
  int jobs = 2;             // runs at a time
  bool sequential = false;  // one after another, without GNU parallel
  std::string sshloginfile;
  bool force = false, rerun_interrupted = false;
  int batch = 1;  // jobs per duet process (GNU parallel -N)
};
// Runs the sweep's jobs that a run would not skip (all with `force`) with `exe sweep run`.
void run_local(const LocalOptions& options, const std::string& exe, std::ostream& log);

struct SlurmOptions {
  std::string dir;
  bool submit = false, wait = false, all = false, rerun_interrupted = false;
  int throttle = 0;      // %N on the array (0: none)
  double margin = 60.0;  // seconds added to the longest job's limit
  double time = 0.0;     // seconds for jobs without a time limit
  int cpus = 1;
  long mem = 0;  // MB per run (0: the partition's default)
  std::string partition, account, script;
  int max_array = 1000;  // Slurm's default MaxArraySize is 1001: indices up to 1000
};
// Writes the sbatch script (default DIR/slurm.sbatch), prints one sbatch command per array to
// `out`, and with `submit` runs them (RunFailure when sbatch refuses one).
void run_slurm(const SlurmOptions& options, const std::string& exe, std::ostream& out,
               std::ostream& log);

// "0-00:05:00": Slurm's --time for `seconds`, rounded up to whole minutes (at least one).
std::string slurm_time(double seconds);
// "1-3,5,7-9" from sorted indices.
std::string index_ranges(const std::vector<int>& sorted);

}  // namespace duet::bench
