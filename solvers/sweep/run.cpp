#include "solvers/sweep/run.hpp"

#include <sys/resource.h>

#include <ctime>
#include <filesystem>
#include <new>

#include "model/errors.hpp"
#include "model/files.hpp"
#include "model/hash.hpp"
#include "model/instance.hpp"
#include "model/plan_file.hpp"
#include "model/printable.hpp"
#include "model/relaxation.hpp"
#include "model/tsplib.hpp"
#include "model/verify.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/pipeline/solve.hpp"
#include "solvers/sweep/options.hpp"
#include "solvers/sweep/record.hpp"

namespace duet::sweep {
namespace {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// The parts of a record every run has, whatever its outcome.
json record_head(const Sweep& sweep, const Job& job) {
  const SweepInstance& inst = sweep.instances[static_cast<std::size_t>(job.instance)];
  const SweepMethod& m = sweep.methods[static_cast<std::size_t>(job.method)];
  json r = {{"format", kRecordFormat},
            {"version", kRecordVersion},
            {"sweep", sweep.name},
            {"job", job.id},
            {"index", job.index},
            {"definition", to_hex(job.definition)},
            {"instance",
             {{"name", inst.name},
              {"file", inst.file},
              {"fingerprint", to_hex(inst.fingerprint)},
              {"tasks", inst.tasks},
              {"vehicles", inst.vehicles}}},
            {"method",
             {{"name", m.name}, {"kind", std::string(to_string(m.kind))}, {"options", m.options}}},
            {"seed", job.seed},
            {"time_limit", job.time_limit ? json(*job.time_limit) : json(nullptr)},
            {"started_at", utc_now()},
            {"status", "error"},
            {"error", nullptr},
            {"interrupted", false},
            {"makespan", nullptr},
            {"verified", false},
            {"lower_bound", nullptr},
            {"upper_bound", nullptr},
            {"gap", nullptr},
            {"plan", nullptr},
            {"history", json::array()},
            {"phases", json::object()},
            {"counters", json::object()}};
  r.update(build_facts());
  return r;
}

void check_fingerprint(const SweepInstance& inst, std::uint64_t now, const std::string& path) {
  if (now != inst.fingerprint)
    throw InputError(path, "changed since the sweep was planned (fingerprint " + to_hex(now) +
                               ", planned " + to_hex(inst.fingerprint) + "); plan it again");
}

void run_solve(const std::string& dir, const Sweep& sweep, const Job& job, const RunFlags& flags,
               const Termination& stop, Clock::time_point start, json& r) {
  const SweepInstance& inst = sweep.instances[static_cast<std::size_t>(job.instance)];
  const SweepMethod& m = sweep.methods[static_cast<std::size_t>(job.method)];
  const SolveSetup setup = solve_setup(m.options, job.seed, job.time_limit, dir);
  const std::string path = dir + "/" + inst.file;
  const Instance instance = Instance::load(path);
  check_fingerprint(inst, instance.fingerprint(), path);
  const LoadedRelation loaded = load_relation(instance, setup.relation);
  SolveControl control;
  control.stop = stop;
  control.start = start;
  control.progress = flags.progress;
  const double solve_start = std::chrono::duration<double>(Clock::now() - start).count();
  const SolveResult result = solve(instance, *loaded.relation, setup.solve, control);
  // The pipeline verified its plan; the record's flag is the verifier's word, asked again here.
  const VerifyReport check =
      verify_schedule(instance, *loaded.relation, result.file.plan, result.file.schedule);
  const json s = summary_json(result);
  r["status"] = s["status"];
  r["makespan"] = result.makespan();
  r["verified"] = check.ok();
  if (!check.ok()) r["verify_error"] = check.errors.front();
  r["lower_bound"] = s["lower_bound"];
  r["gap"] = s["gap"];
  r["phases"] = s["phases"];
  r["timing"] = s["timing"];
  // The record's history counts from the command's start: the search's own clock starts with
  // its phase, after the phases before it (measured back to back).
  double offset = solve_start;
  for (const PhaseTime& p : result.phases) {
    if (p.phase == "search") break;
    offset += p.seconds;
  }
  json history = json::array();
  for (const auto& [t, v] : result.history) history.push_back(json::array({offset + t, v}));
  if (history.empty())
    history.push_back(json::array({solve_start + result.seconds, result.makespan()}));
  r["history"] = history;
  json counters = json::object();
  for (const char* key : {"ga", "search", "plans", "ga_best"})
    if (s.contains(key)) counters[key] = s[key];
  counters["relation_cache"] = to_string(loaded.cache);
  r["counters"] = counters;
  if (sweep.record_plans) {
    write_plan_file(instance, result.file, plan_path(dir, job));
    r["plan"] = plan_file_name(job);
  }
}

void run_bound(const std::string& dir, const Sweep& sweep, const Job& job, const Termination& stop,
               Clock::time_point start, json& r) {
  const SweepInstance& inst = sweep.instances[static_cast<std::size_t>(job.instance)];
  const SweepMethod& m = sweep.methods[static_cast<std::size_t>(job.method)];
  const BoundOptions options = bound_setup(m.options, job.seed, job.time_limit);
  const std::string path = dir + "/" + inst.file;
  auto read_problem = [&] {
    if (inst.tsplib) {
      const std::string text = read_text_file(path);
      check_fingerprint(inst, tsplib_fingerprint(text, inst.vehicles), path);
      return routing_from_tsplib(parse_tsplib(text, path), inst.vehicles);
    }
    const Instance instance = Instance::load(path);
    check_fingerprint(inst, instance.fingerprint(), path);
    return relaxation_of(instance);
  };
  const RoutingProblem problem = read_problem();
  const double bound_start = std::chrono::duration<double>(Clock::now() - start).count();
  const Termination limit = Termination::after_seconds(options.time_limit) || stop;
  const BoundReport b = compute_bounds(problem, options, limit);
  // The tours' value, re-evaluated from scratch by the routing model.
  bool verified = false;
  try {
    verified = std::abs(evaluate(problem, b.tours).makespan - b.upper_bound) <=
               1e-9 * std::max(1.0, b.upper_bound);
  } catch (const std::invalid_argument&) {
    verified = false;
  }
  r["status"] = std::string(to_string(b.status));
  r["lower_bound"] = b.lower_bound;
  r["upper_bound"] = b.upper_bound;
  r["gap"] = b.gap;
  r["verified"] = verified;
  r["history"] = json::array({json::array({bound_start + b.seconds, b.upper_bound})});
  json lbs = json::object();
  for (const auto& nb : b.lower_bounds) lbs[nb.method] = nb.value;
  r["counters"] = {{"lower_method", b.lower_method},
                   {"upper_method", b.upper_method},
                   {"lower_bounds", lbs},
                   {"bc_nodes", b.bc_nodes}};
  r["phases"] = {{"bounds", b.seconds}};
  r["tours"] = b.tours.tours;
}

}  // namespace

RunOutcome run_job(const std::string& dir, const Sweep& sweep, const Job& job,
                   const RunFlags& flags, const Termination& stop, Clock::time_point start) {
  RunOutcome out;
  std::string why;
  const json existing = read_record(dir, sweep, job, why);
  if (!existing.is_null()) {
    const std::string status = existing["status"];
    if (!flags.force && status != "error" &&
        !(flags.rerun_interrupted && status == "interrupted")) {
      out.skipped = true;
      out.reason = "a valid record exists (" + status + ")";
      out.record = existing;
      return out;
    }
    out.reason = flags.force ? "--force" : "its record says " + status;
  } else {
    out.reason = why;
  }
  json r = record_head(sweep, job);
  try {
    const SweepMethod& m = sweep.methods[static_cast<std::size_t>(job.method)];
    if (m.kind == RunKind::Solve)
      run_solve(dir, sweep, job, flags, stop, start, r);
    else
      run_bound(dir, sweep, job, stop, start, r);
    r["interrupted"] = r["status"] == "interrupted";
    out.exit_code = r["interrupted"] == true ? 5 : 0;
  } catch (const NoSolution& e) {
    r["status"] = "error";
    r["error"] = message_line(e.what());
    r["error_kind"] = "no_solution";
    r["no_solution_status"] = std::string(to_string(e.status()));
    r["interrupted"] = e.status() == SolveStatus::Interrupted;
    out.exit_code = 3;
  } catch (const InputError& e) {
    r["status"] = "error";
    r["error"] = message_line(e.what());
    r["error_kind"] = "input";
    out.exit_code = 1;
  } catch (const UsageError& e) {
    r["status"] = "error";
    r["error"] = message_line(e.what());
    r["error_kind"] = "usage";
    out.exit_code = 2;
  } catch (const std::bad_alloc&) {
    r["status"] = "error";
    r["error"] = "out of memory";
    r["error_kind"] = "internal";
    out.exit_code = 4;
  } catch (const std::exception& e) {
    r["status"] = "error";
    r["error"] = message_line(e.what());
    r["error_kind"] = "internal";
    out.exit_code = 4;
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto secs = [](const timeval& tv) {
    return static_cast<double>(tv.tv_sec) + 1e-6 * static_cast<double>(tv.tv_usec);
  };
  r["wall_seconds"] = std::chrono::duration<double>(Clock::now() - start).count();
  r["cpu_seconds"] = secs(usage.ru_utime) + secs(usage.ru_stime);
  r["peak_memory_mb"] = static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
  write_file_atomic(record_path(dir, job), r.dump(2) + "\n");
  out.record = r;
  return out;
}

}  // namespace duet::sweep
