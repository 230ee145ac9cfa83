#include "bench/run.hpp"

#include <sys/resource.h>

#include <ctime>
#include <filesystem>
#include <new>

#include "bench/job_options.hpp"
#include "bench/record.hpp"
#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/hash.hpp"
#include "core/printable.hpp"
#include "model/instance.hpp"
#include "model/plan_file.hpp"
#include "model/relaxation.hpp"
#include "model/tsplib.hpp"
#include "model/verify.hpp"
#include "solvers/bounds/bounds.hpp"
#include "solvers/layout/design.hpp"
#include "solvers/pipeline/solve.hpp"

namespace duet::bench {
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
  check_method_applies(instance, setup.solve.method);
  RelationOptions relation = setup.relation;
  relation.time_limit = setup.solve.effective_time_limit();  // a cold dense build must fit it
  const LoadedCell loaded = load_cell(instance, relation);
  SolveControl control;
  control.stop = stop;
  control.start = start;
  control.progress = flags.progress;
  const SolveResult result = solve(instance, *loaded.conflicts, setup.solve, control);
  // A job without a plan is the record of a solve without one (its status, and why).
  if (!result.has_plan()) throw NoSolution(result.message, result.status);
  // The pipeline verified its plan; the record's flag is the verifier's word, asked again here.
  const VerifyReport check =
      verify_schedule(instance, *loaded.conflicts, result.file->plan, result.file->schedule);
  const json s = summary_json(result);
  r["status"] = s["status"];
  r["makespan"] = result.makespan();
  r["verified"] = check.ok();
  if (!check.ok()) r["verify_error"] = check.errors.front();
  r["lower_bound"] = s["lower_bound"];
  if (s.contains("lower_bound_method")) r["lower_bound_method"] = s["lower_bound_method"];
  r["gap"] = s["gap"];
  r["phases"] = s["phases"];
  r["timing"] = s["timing"];
  // The solve's clock is the job's (control.start): its history counts from the command's start.
  json history = json::array();
  for (const auto& [t, v] : result.history) history.push_back(json::array({t, v}));
  if (history.empty()) history.push_back(json::array({result.seconds, result.makespan()}));
  r["history"] = history;
  json counters = json::object();
  for (const char* key : {"ga", "search", "plans", "ga_best"})
    if (s.contains(key)) counters[key] = s[key];
  counters["relation_cache"] = to_string(loaded.cache());
  r["counters"] = counters;
  if (sweep.record_plans) {
    write_plan_file(instance, *result.file, plan_path(dir, job));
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
  // The final tours, at the time they were found.
  r["history"] = json::array({json::array({bound_start + b.upper_seconds, b.upper_bound})});
  json lbs = json::object();
  for (const auto& nb : b.lower_bounds) lbs[nb.method] = nb.value;
  r["counters"] = {{"lower_method", b.lower_method},
                   {"upper_method", b.upper_method},
                   {"lower_bounds", lbs},
                   {"bc_nodes", b.bc_nodes},
                   {"lower_seconds", bound_start + b.lower_seconds}};
  r["phases"] = {{"bounds", b.seconds}};
  r["tours"] = b.tours.tours;
}

// A layout run: duet layout's library call on the job's cell; the written cell (today's or the
// new one) and its verified plan go to plans/ID.cell.json and plans/ID.json, and the record's
// makespan and bound are that cell's.
void run_layout(const std::string& dir, const Sweep& sweep, const Job& job, const RunFlags& flags,
                const Termination& stop, Clock::time_point start, json& r) {
  const SweepInstance& inst = sweep.instances[static_cast<std::size_t>(job.instance)];
  const SweepMethod& m = sweep.methods[static_cast<std::size_t>(job.method)];
  const LayoutSetup setup = layout_setup(m.options, job.seed, job.time_limit);
  const std::string path = dir + "/" + inst.file;
  const Instance today = Instance::load(path);
  check_fingerprint(inst, today.fingerprint(), path);
  const LayoutSpace space = [&] {
    try {
      return LayoutSpace::from_spec(today, setup.space, nullptr, setup.region);
    } catch (const InputError& e) {
      throw InputError("options.space." + std::string(e.what()));
    }
  }();
  SolveControl control;
  control.stop = stop;
  control.start = start;
  control.progress = flags.progress;
  const LayoutResult result = design_layout(today, space, setup.layout, setup.conflict, control);
  const CellReport& chosen = result.chosen_report();
  if (!result.chosen || !chosen.solve || !chosen.solve->has_plan())
    throw NoSolution("layout: no verified plan of the written cell", result.status);
  const Instance& cell = *result.chosen;
  // The written cell's plan, verified again on relations built here for that cell (every pair of
  // a K-arm cell; dense within a share of a solve's time, else on demand: the same answers).
  RelationOptions rel;
  rel.conflict = setup.conflict;
  rel.cache_dir = dir + "/cache";
  if (cell.num_arms() > 2) rel.time_limit = setup.layout.solve_time;
  const LoadedCell loaded = load_cell(cell, rel);
  const VerifyReport check = verify_schedule(cell, *loaded.conflicts, chosen.solve->file->plan,
                                             chosen.solve->file->schedule);
  const json report = layout_json(space, result);
  r["status"] = report["status"];
  r["makespan"] = chosen.solve->makespan();
  r["verified"] = check.ok();
  if (!check.ok()) r["verify_error"] = check.errors.front();
  r["lower_bound"] = chosen.solve->lower_bound ? json(*chosen.solve->lower_bound) : json(nullptr);
  r["gap"] = chosen.solve->gap() ? json(*chosen.solve->gap()) : json(nullptr);
  r["history"] = json::array({json::array({result.seconds, chosen.solve->makespan()})});
  r["phases"] = {{"layout", result.seconds}};
  r["counters"] = {{"global", report["global"]}, {"rounds", report["rounds"].size()}};
  r["layout"] = {
      {"written", report["written"]},     {"improved", report["improved"]},
      {"reduction", report["reduction"]}, {"candidate_reduction", report["candidate_reduction"]},
      {"today", report["today"]},         {"new", report["new"]},
      {"space", space.region_json()}};
  // The cell first, then its plan: the record (written last) names both.
  write_file_atomic(cell_path(dir, job), cell.to_json().dump(2) + "\n");
  r["cell"] = {{"file", cell_file_name(job)}, {"fingerprint", to_hex(cell.fingerprint())}};
  write_plan_file(cell, *chosen.solve->file, plan_path(dir, job));
  r["plan"] = plan_file_name(job);
}

}  // namespace

bool should_run(const json& record, const RunFlags& flags) {
  if (flags.force || record.is_null()) return true;
  const std::string status = record["status"];
  return status == "error" || (flags.rerun_interrupted && status == "interrupted");
}

RunOutcome run_job(const std::string& dir, const Sweep& sweep, const Job& job,
                   const RunFlags& flags, const Termination& stop, Clock::time_point start) {
  RunOutcome out;
  std::string why;
  const json existing = read_record(dir, sweep, job, why);
  if (!existing.is_null()) {
    const std::string status = existing["status"];
    if (!should_run(existing, flags)) {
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
  // The run fills a copy; a failure keeps only the head and the error, never part of a result.
  auto fail = [&r](const std::string& kind, const std::string& message) {
    r["status"] = "error";
    r["error"] = message_line(message);
    r["error_kind"] = kind;
  };
  try {
    json result = r;
    const SweepMethod& m = sweep.methods[static_cast<std::size_t>(job.method)];
    switch (m.kind) {
      case RunKind::Solve:
        run_solve(dir, sweep, job, flags, stop, start, result);
        break;
      case RunKind::Bound:
        run_bound(dir, sweep, job, stop, start, result);
        break;
      case RunKind::Layout:
        run_layout(dir, sweep, job, flags, stop, start, result);
        break;
    }
    if (result["verified"] != true) {
      // The pipeline verified its plan (or tours) itself: a second opinion that disagrees is a bug.
      fail("internal",
           "the result fails the independent check: " +
               (result.contains("verify_error") ? result["verify_error"].get<std::string>()
                                                : std::string("tours re-evaluated differ")));
      out.exit_code = code(ExitCode::Internal);
    } else {
      r = std::move(result);
      r["interrupted"] = r["status"] == "interrupted";
      out.exit_code = code(r["interrupted"] == true ? ExitCode::Interrupted : ExitCode::Ok);
    }
  } catch (const NoSolution& e) {
    fail("no_solution", e.what());
    r["no_solution_status"] = std::string(to_string(e.status()));
    r["interrupted"] = e.status() == SolveStatus::Interrupted;
    out.exit_code = code(exit_code_without_solution(e.status()));
  } catch (const InputError& e) {
    fail("input", e.what());
    out.exit_code = code(ExitCode::InputError);
  } catch (const UsageError& e) {
    fail("usage", e.what());
    out.exit_code = code(ExitCode::UsageError);
  } catch (const std::bad_alloc&) {
    fail("internal", "out of memory");
    out.exit_code = code(ExitCode::Internal);
  } catch (const std::exception& e) {
    fail("internal", e.what());
    out.exit_code = code(ExitCode::Internal);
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

}  // namespace duet::bench
