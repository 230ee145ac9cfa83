// duet sweep plan | run | local | slurm | report: benchmark sweeps (solvers/sweep/). The runners
// are real engines: GNU parallel (one machine, or many over ssh with --sshloginfile) and Slurm
// job arrays; duet itself only expands the spec, runs one job per process and merges records.
#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "app/command.hpp"
#include "app/common.hpp"
#include "app/plot/figures.hpp"
#include "core/termination.hpp"
#include "solvers/sweep/record.hpp"
#include "solvers/sweep/report.hpp"
#include "solvers/sweep/run.hpp"
#include "solvers/sweep/spec.hpp"

extern char** environ;

namespace duet::app {
namespace {

namespace fs = std::filesystem;
using namespace duet::sweep;

// This binary, for the runners to start one `duet sweep run` per job.
std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the duet binary (/proc/self/exe)");
  return p.string();
}

std::string absolute(const std::string& dir) {
  return fs::absolute(dir).lexically_normal().string();
}

// Waits for a child; a stop request (SIGINT, SIGTERM: the flag) is passed on as SIGTERM, `times`
// times 0.2 s apart (GNU parallel stops starting jobs at the first and stops its running jobs
// at the second). Its exit code, or 128 + the signal that ended it.
int wait_child(pid_t pid, int times) {
  int status = 0, sent = 0;
  auto last = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) break;
    if (r < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
    const auto now = std::chrono::steady_clock::now();
    if (interrupt_flag().load() && sent < times && now - last >= std::chrono::milliseconds(200)) {
      kill(pid, SIGTERM);
      ++sent;
      last = now;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

// Runs a program (searched in PATH) and waits (wait_child). Throws UsageError(what) when the
// program is not installed.
int run_program(const std::vector<std::string>& args, const std::string& what, int forward = 1) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (const int err = posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ); err)
    throw UsageError(what, "cannot start " + args[0] + " (" + std::strerror(err) +
                               "; scripts/setup.sh installs it)");
  return wait_child(pid, forward);
}

// A word for a POSIX shell, single-quoted.
std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// After a runner: every job's record checked; throws RunFailure when some job has none.
void check_records(const std::string& dir, const Sweep& sweep, const std::string& runner) {
  int ok = 0, failed = 0, interrupted = 0;
  std::vector<std::string> missing;
  std::string first_failure;
  for (const Job& job : sweep.jobs) {
    std::string why;
    const nlohmann::json r = read_record(dir, sweep, job, why);
    if (r.is_null()) {
      missing.push_back(job.id + " (" + why + ")");
      continue;
    }
    const std::string status = r["status"];
    (status == "error" ? failed : status == "interrupted" ? interrupted : ok) += 1;
    if (status == "error" && first_failure.empty())
      first_failure = job.id + ": " + text_of(r, "error");
  }
  std::cerr << runner << ": " << sweep.jobs.size() << " jobs: " << ok << " done, " << interrupted
            << " interrupted, " << failed << " failed (error records), " << missing.size()
            << " without a record\n";
  if (!missing.empty())
    throw RunFailure("sweep: " + std::to_string(missing.size()) + " jobs have no valid record, " +
                     "first " + missing.front() + "; run the sweep again to resume");
  if (failed)
    throw RunFailure("sweep: " + std::to_string(failed) + " jobs failed, first " + first_failure +
                     " (their records hold the errors; they run again on a resume)");
}

// ---- plan ----
struct PlanFlags {
  std::string spec, out;
};

void plan(const PlanFlags& f) {
  const Sweep s = plan_sweep(f.spec, f.out);
  int valid = 0;
  for (const Job& job : s.jobs) {
    std::string why;
    if (!read_record(f.out, s, job, why).is_null()) ++valid;
  }
  std::cout << "sweep " << s.name << ": " << s.instances.size() << " instances, "
            << s.methods.size() << " methods, " << s.jobs.size() << " jobs (" << valid
            << " with a valid record) in " << f.out << "/jobs.txt";
  if (s.not_applicable)
    std::cout
        << "; " << s.not_applicable
        << " instance x method pairs left out (solves and layouts of TSPLIB files: bounds only)";
  std::cout << "\n";
}

// ---- run ----
struct RunFlagsCli {
  std::string dir;
  std::vector<std::string> ids;  // positional and --job
  std::vector<int> indices;
  bool force = false, rerun_interrupted = false, progress = false;
};

int run_one(const std::string& dir, const Sweep& s, const Job& job, const RunFlagsCli& f,
            std::chrono::steady_clock::time_point start) {
  RunFlags flags;
  flags.force = f.force;
  flags.rerun_interrupted = f.rerun_interrupted;
  flags.progress = f.progress ? &std::cerr : nullptr;
  const RunOutcome o = run_job(dir, s, job, flags, Termination::interrupted(), start);
  const nlohmann::json& r = o.record;
  std::cout << job.id << ": "
            << (o.skipped ? "skipped, " + o.reason : r["status"].get<std::string>());
  if (!o.skipped) {
    if (r["makespan"].is_number()) std::cout << ", makespan " << r["makespan"].get<double>();
    if (r["lower_bound"].is_number()) std::cout << ", LB " << r["lower_bound"].get<double>();
    if (r["error"].is_string()) std::cout << ", " << r["error"].get<std::string>();
  }
  std::cout << std::endl;
  return o.exit_code;
}

// One job in-process; several (a runner's batch), each in a child forked after start-up, so that
// each record has its own clock, CPU time and peak memory while the batch loads duet once.
int run(const RunFlagsCli& f, std::chrono::steady_clock::time_point start) {
  const Sweep s = load_sweep(f.dir);
  std::vector<const Job*> jobs;
  for (const std::string& id : f.ids) jobs.push_back(&s.job(id));
  for (int index : f.indices) jobs.push_back(&s.job_at(index));
  if (jobs.empty()) throw UsageError("--job", "give --job ID or --index K");
  if (jobs.size() == 1) return run_one(f.dir, s, *jobs[0], f, start);
  int result = 0;
  for (const Job* job : jobs) {
    if (interrupt_flag().load()) break;  // stopped: the rest of the batch waits for a resume
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error("fork failed");
    if (pid == 0) {
      prctl(PR_SET_PDEATHSIG, SIGTERM);  // the batch killed outright: the job still stops cleanly
      int code = 4;
      try {
        code = run_one(f.dir, s, *job, f, std::chrono::steady_clock::now());
      } catch (const std::exception& e) {
        std::cerr << "duet: " << job->id << ": " << e.what() << std::endl;
      }
      std::_Exit(code);  // the record is written; the parent owns everything else
    }
    const int code = wait_child(pid, 1);  // a stop reaches the running job
    if (code == duet::code(ExitCode::Interrupted) || result == 0) result = code;
  }
  return result;
}

// ---- local ----
struct LocalFlags {
  std::string dir;
  int jobs = 2;
  bool sequential = false;
  std::string sshloginfile;
  bool force = false, rerun_interrupted = false;
  int batch = 1;
};

void local(const LocalFlags& f) {
  const Sweep s = load_sweep(f.dir);
  const std::string dir = absolute(f.dir), exe = self_path();
  std::vector<std::string> extra;
  if (f.force) extra.push_back("--force");
  if (f.rerun_interrupted) extra.push_back("--rerun-interrupted");
  fs::create_directories(dir + "/logs");
  if (f.sequential) {
    for (const Job& job : s.jobs) {
      if (interrupt_flag().load()) break;
      std::vector<std::string> args{exe, "sweep", "run", dir, "--job", job.id};
      args.insert(args.end(), extra.begin(), extra.end());
      const int code = run_program(args, "sweep local");
      if (code == duet::code(ExitCode::Interrupted) || code == 128 + SIGINT ||
          code == 128 + SIGTERM)
        break;  // stopped: resume later
    }
    check_records(dir, s, "sweep local (sequential)");
    return;
  }
  // GNU parallel over the job ids, --batch of them per `duet sweep run` (one process loads duet
  // once and forks per job). --halt never: a failed job (it wrote an error record) does not
  // stop the others.
  // Only the jobs a run would not skip (sweep run decides again, so this is only fewer starts).
  std::string ids;
  int count = 0;
  RunFlags pick;
  pick.force = f.force;
  pick.rerun_interrupted = f.rerun_interrupted;
  for (const Job& job : s.jobs) {
    std::string why;
    if (f.force || should_run(read_record(dir, s, job, why), pick)) {
      ids += job.id + "\n";
      ++count;
    }
  }
  if (count == 0) {
    check_records(dir, s, "sweep local: nothing to run");
    return;
  }
  const std::string id_file = dir + "/logs/local-ids.txt";
  write_file_atomic(id_file, ids);
  // -q: the command's words (paths with spaces) reach duet as they are, through parallel's shell.
  // --termseq: a running job stopped by parallel gets SIGTERM and 5 s to write its record.
  std::vector<std::string> args{"parallel",
                                "--will-cite",
                                "-q",
                                "--jobs",
                                std::to_string(f.jobs),
                                "-N",
                                std::to_string(f.batch),
                                "--halt",
                                "never",
                                "--termseq",
                                "TERM,5000,KILL,25",
                                "--joblog",
                                dir + "/logs/parallel.joblog"};
  if (!f.sshloginfile.empty()) {
    // Every host sees the same binary and sweep folder at the same paths (a shared file system).
    args.insert(args.end(), {"--sshloginfile", f.sshloginfile, "--workdir", dir});
  }
  args.insert(args.end(), {exe, "sweep", "run", dir});
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {"--", "{}", "::::", id_file});
  run_program(args, "sweep local", 2);  // its exit code counts failed jobs; the records tell more
  check_records(dir, s, "sweep local (GNU parallel)");
}

// ---- slurm ----
struct SlurmFlags {
  std::string dir;
  bool submit = false, wait = false, all = false, rerun_interrupted = false;
  int throttle = 0;
  double margin = 60.0;
  double time = 0.0;
  int cpus = 1;
  long mem = 0;
  std::string partition, account, script;
  int max_array = 1000;  // Slurm's default MaxArraySize is 1001: indices up to 1000
};

std::string slurm_time(double seconds) {
  const long minutes = std::max(1L, static_cast<long>(std::ceil(seconds / 60.0)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld-%02ld:%02ld:00", minutes / 1440, minutes / 60 % 24,
                minutes % 60);
  return buf;
}

// "1-3,5,7-9" from sorted indices.
std::string ranges(const std::vector<int>& v) {
  std::string out;
  for (std::size_t a = 0; a < v.size();) {
    std::size_t b = a;
    while (b + 1 < v.size() && v[b + 1] == v[b] + 1) ++b;
    out += (out.empty() ? "" : ",") + std::to_string(v[a]) +
           (b > a ? "-" + std::to_string(v[b]) : std::string());
    a = b + 1;
  }
  return out;
}

void slurm(const SlurmFlags& f) {
  const Sweep s = load_sweep(f.dir);
  const std::string dir = absolute(f.dir), exe = self_path();
  double longest = 0.0;
  for (const Job& job : s.jobs) {
    if (!job.time_limit && !(f.time > 0))
      throw UsageError("--time",
                       "job " + job.id + " has no time limit: give --time SECONDS for such jobs");
    longest = std::max(longest, job.time_limit ? *job.time_limit : f.time);
  }
  // The jobs still to run (all with --all); a run started anyway skips a valid record.
  std::vector<int> todo;
  RunFlags pick;
  pick.rerun_interrupted = f.rerun_interrupted;
  for (const Job& job : s.jobs) {
    std::string why;
    if (f.all || should_run(read_record(dir, s, job, why), pick)) todo.push_back(job.index);
  }
  const std::string script = f.script.empty() ? dir + "/slurm.sbatch" : f.script;
  std::string text = "#!/bin/bash\n# Generated by duet sweep slurm: one array task per job of " +
                     dir + "/jobs.txt\n# (array index + DUET_SWEEP_OFFSET = line of jobs.txt).\n";
  text += "#SBATCH --job-name=duet-" + s.name + "\n";
  text += "#SBATCH --time=" + slurm_time(longest + f.margin) + "\n";
  text += "#SBATCH --cpus-per-task=" + std::to_string(f.cpus) + "\n#SBATCH --ntasks=1\n";
  if (f.mem > 0) text += "#SBATCH --mem=" + std::to_string(f.mem) + "M\n";
  if (!f.partition.empty()) text += "#SBATCH --partition=" + f.partition + "\n";
  if (!f.account.empty()) text += "#SBATCH --account=" + f.account + "\n";

  text += "# At the time limit Slurm sends SIGTERM: the run writes its record (interrupted).\n";
  text += "exec " + shell_quote(exe) + " sweep run " + shell_quote(dir) +
          (f.rerun_interrupted ? " --rerun-interrupted" : "") +
          " --index $((SLURM_ARRAY_TASK_ID + ${DUET_SWEEP_OFFSET:-0}))\n";
  fs::create_directories(dir + "/logs");
  write_file_atomic(script, text);
  // One array per block of max_array jobs (Slurm caps the index, not the count).
  std::map<int, std::vector<int>> blocks;
  for (int index : todo) blocks[(index - 1) / f.max_array].push_back(index);
  std::vector<std::vector<std::string>> commands;
  for (const auto& [block, indices] : blocks) {
    const int offset = block * f.max_array;
    std::vector<int> local;
    for (int i : indices) local.push_back(i - offset);
    std::string array = ranges(local);
    if (f.throttle > 0) array += "%" + std::to_string(f.throttle);
    std::vector<std::string> cmd{"sbatch", "--array=" + array,
                                 "--export=ALL,DUET_SWEEP_OFFSET=" + std::to_string(offset),
                                 "--output=" + dir + "/logs/slurm-%A_%a.out"};
    if (f.wait) cmd.push_back("--wait");
    cmd.push_back(script);
    commands.push_back(cmd);
  }
  std::cerr << "wrote " << script << " (" << todo.size() << " of " << s.jobs.size()
            << " jobs to run, " << commands.size() << " array" << (commands.size() == 1 ? "" : "s")
            << ", " << slurm_time(longest + f.margin) << " per task)\n";
  for (const auto& cmd : commands) {
    std::string line;
    for (const auto& a : cmd) line += (line.empty() ? "" : " ") + a;
    std::cout << line << "\n";
  }
  if (!f.submit) return;
  std::cout.flush();
  for (const auto& cmd : commands) {
    // Without --wait a non-zero exit is a refused submission; with it, also a failed task, which
    // the records tell about.
    const int code = run_program(cmd, "sweep slurm");  // --wait: until the array ends
    if (code != 0 && !f.wait)
      throw RunFailure("sweep slurm: sbatch exited with " + std::to_string(code) +
                       " (nothing submitted by this call)");
  }
  if (f.wait) check_records(dir, s, "sweep slurm");
}

// ---- report ----
struct ReportFlags {
  std::string dir, out, update, command;
  bool markdown = false, csv = false, figures = false, runs = false, brief = false,
       no_verify = false, allow_missing = false;
};

// Per method, the mean over its runs of the best-so-far gap to the instance's reference value.
std::vector<plot::Series> gap_series(const Report& rep, const InstanceSummary& is) {
  const double ref =
      is.best_lower && *is.best_lower > 0 ? *is.best_lower : is.best_makespan.value_or(0);
  std::vector<plot::Series> out;
  std::vector<std::string> methods;
  for (const RunRow& r : rep.runs)
    if (r.instance == is.name && r.kind == RunKind::Solve && r.status != "error" &&
        std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  for (const std::string& m : methods) {
    std::vector<const RunRow*> runs;
    std::vector<double> times;
    for (const RunRow& r : rep.runs)
      if (r.instance == is.name && r.method == m && r.status != "error" && !r.history.empty()) {
        runs.push_back(&r);
        for (const auto& p : r.history) times.push_back(p.first);
      }
    std::sort(times.begin(), times.end());
    plot::Series s{m, {}};
    for (double t : times) {  // defined once every run has a value
      double sum = 0.0;
      bool all = true;
      for (const RunRow* r : runs) {
        double best = std::numeric_limits<double>::infinity();
        for (const auto& [pt, v] : r->history)
          if (pt <= t) best = std::min(best, v);
        if (!std::isfinite(best)) all = false;
        sum += best;
      }
      if (!all || !(ref > 0)) continue;
      const double g = 100.0 * (sum / static_cast<double>(runs.size()) - ref) / ref;
      if (s.points.empty() || g < s.points.back().second - 1e-12) s.points.emplace_back(t, g);
    }
    out.push_back(s);
  }
  return out;
}

// Dolan and More's performance profile over instances: per method, the fraction of instances on
// which its mean makespan is within a factor tau of the best method's.
plot::Series profile_series(const Report& rep, const std::string& method, double& tau_max,
                            int& instances) {
  std::vector<double> ratios;
  instances = 0;
  for (const InstanceSummary& is : rep.instances) {
    double best = std::numeric_limits<double>::infinity();
    std::optional<double> mine;
    for (const MethodSummary& m : rep.summary) {
      if (m.instance != is.name || m.kind != RunKind::Solve || !m.mean) continue;
      best = std::min(best, *m.mean);
      if (m.method == method) mine = m.mean;
    }
    if (!std::isfinite(best)) continue;
    ++instances;
    if (mine) ratios.push_back(*mine / best);
  }
  std::sort(ratios.begin(), ratios.end());
  plot::Series s{method, {}};
  for (std::size_t k = 0; k < ratios.size(); ++k) {
    tau_max = std::max(tau_max, ratios[k]);
    s.points.emplace_back(ratios[k], static_cast<double>(k + 1) / std::max(1, instances));
  }
  return s;
}

void report(const ReportFlags& f) {
  const Sweep s = load_sweep(f.dir);
  ReportOptions o;
  o.verify_plans = !f.no_verify;
  const Report rep = build_report(f.dir, s, o);
  const std::string out = f.out.empty() ? f.dir + "/report" : f.out;
  MarkdownParts parts;
  parts.runs = f.runs;
  if (f.brief) parts.per_method = parts.runs = false;
  const std::string md = markdown_report(rep, parts);
  if (f.markdown || (!f.csv && !f.figures && f.update.empty())) std::cout << md;
  if (f.csv) {
    write_file_atomic(out + "/runs.csv", runs_csv(rep));
    write_file_atomic(out + "/summary.csv", summary_csv(rep));
    std::cerr << "wrote " << out << "/runs.csv and summary.csv\n";
  }
  if (f.figures) {
    std::vector<std::string> methods;
    for (const MethodSummary& m : rep.summary)
      if (m.kind == RunKind::Solve &&
          std::find(methods.begin(), methods.end(), m.method) == methods.end())
        methods.push_back(m.method);
    int written = 0;
    for (const InstanceSummary& is : rep.instances) {
      const auto series = gap_series(rep, is);
      if (series.empty()) continue;
      const std::string ref = is.best_lower ? "the best proven bound" : "the best makespan";
      write_file_atomic(out + "/convergence-" + is.name + ".svg",
                        plot::step_chart(is.name + ": mean gap to " + ref + " over the seeds",
                                         "seconds since the command's start", "gap, %", series)
                            .str());
      ++written;
    }
    if (!methods.empty()) {
      std::vector<plot::Series> profile;
      double tau_max = 1.0;
      int instances = 0;
      for (const std::string& m : methods)
        profile.push_back(profile_series(rep, m, tau_max, instances));
      for (plot::Series& p : profile)
        if (!p.points.empty()) p.points.emplace_back(tau_max * 1.02, p.points.back().second);
      write_file_atomic(
          out + "/profile.svg",
          plot::step_chart("performance profile over " + std::to_string(instances) + " instances",
                           "tau: mean makespan / best method's", "fraction of instances", profile,
                           1.0)
              .str());
      ++written;
    }
    std::cerr << "wrote " << written << " figures in " << out << "\n";
  }
  if (!f.update.empty()) {
    // A document's table stands for the whole sweep: not while jobs lack a result.
    int failed = 0;
    for (const RunRow& r : rep.runs) failed += r.status == "error";
    if ((!rep.missing.empty() || failed) && !f.allow_missing)
      throw RunFailure("sweep report: " + std::to_string(rep.missing.size()) +
                       " jobs missing and " + std::to_string(failed) + " failed: " + f.update +
                       " not updated (--allow-missing to update anyway)");
    // The stamp names the command that made the table (default: this one), the records' one
    // commit and the latest run's date (papers/formats.md, "Table stamps").
    const std::string command = !f.command.empty() ? f.command
                                                   : "duet sweep report " + f.dir +
                                                         (f.brief  ? " --brief"
                                                          : f.runs ? " --runs"
                                                                   : "") +
                                                         " --update " + f.update;
    const TableStamp stamp = sweep_stamp(rep, command);
    if (stamp.commit.find("-dirty") != std::string::npos)
      std::cerr << "sweep report: warning: the records ran at " << stamp.commit
                << " (uncommitted changes): scripts/check_docs.py will refuse this stamp\n";
    const std::string doc = read_text_file(f.update);
    write_file_atomic(f.update,
                      replace_block(doc, s.name, stamp_line(stamp) + "\n" + md, f.update));
    std::cerr << "updated the block sweep:" << s.name << " of " << f.update << " (commit "
              << stamp.commit << ", " << stamp.date << ")\n";
  }
}

const CommandRegistrar reg{
    80, [](CLI::App& app) {
      auto* sweep = app.add_subcommand(
          "sweep",
          "benchmark sweeps: plan jobs from a spec, run them (GNU parallel, Slurm), report");
      sweep->require_subcommand(1);

      auto pf = std::make_shared<PlanFlags>();
      auto* p = sweep->add_subcommand("plan", "expand a sweep spec into a job list and instances");
      p->add_option("spec", pf->spec, "sweep spec (JSON, papers/formats.md)")->required();
      p->add_option("--out", pf->out, "sweep folder")->required();
      p->callback([pf] { plan(*pf); });

      auto rf = std::make_shared<RunFlagsCli>();
      auto* r = sweep->add_subcommand("run", "run jobs, one record each");
      r->add_option("dir", rf->dir, "sweep folder")->required();
      r->add_option("ids", rf->ids, "job ids (column 1 of jobs.txt), run one after another");
      r->add_option("--job", rf->ids, "job id (repeatable)");
      r->add_option("--index", rf->indices, "job number: line of jobs.txt, 1-based (repeatable)")
          ->check(CLI::PositiveNumber);
      r->add_flag("--force", rf->force, "run even when a valid record exists");
      r->add_flag("--rerun-interrupted", rf->rerun_interrupted,
                  "run again when the record says interrupted");
      r->add_flag("--progress", rf->progress, "the solve's progress on stderr");
      r->callback([rf] {
        const auto start = std::chrono::steady_clock::now();
        stop_on_signals();
        if (const int code = run(*rf, start); code != 0) std::exit(code);
      });

      auto lf = std::make_shared<LocalFlags>();
      auto* l = sweep->add_subcommand("local", "run every job on this machine (GNU parallel)");
      l->add_option("dir", lf->dir, "sweep folder")->required();
      l->add_option("--jobs", lf->jobs, "runs at a time")
          ->check(CLI::Range(1, 4096))
          ->capture_default_str();
      l->add_flag("--sequential", lf->sequential, "one run after another, without GNU parallel");
      l->add_option("--batch", lf->batch,
                    "jobs per duet process (GNU parallel -N): fewer start-ups for short runs")
          ->check(CLI::Range(1, 100000))
          ->capture_default_str();
      l->add_option("--sshloginfile", lf->sshloginfile,
                    "GNU parallel's host list: run on these machines (shared file system)");
      l->add_flag("--force", lf->force, "run every job again");
      l->add_flag("--rerun-interrupted", lf->rerun_interrupted, "run interrupted jobs again");
      interruptible(l, [lf] { local(*lf); });

      auto sf = std::make_shared<SlurmFlags>();
      auto* sl = sweep->add_subcommand("slurm", "write (and submit) an sbatch job array");
      sl->add_option("dir", sf->dir, "sweep folder")->required();
      sl->add_flag("--submit", sf->submit, "submit the array with sbatch");
      sl->add_flag("--wait", sf->wait,
                   "with --submit: wait until every task ended (sbatch --wait)");
      sl->add_flag("--all", sf->all, "submit every job, not only those without a valid record");
      sl->add_flag("--rerun-interrupted", sf->rerun_interrupted,
                   "also submit (and run again) the jobs whose record says interrupted");
      sl->add_option("--throttle", sf->throttle, "at most this many tasks at once (%N; 0: no cap)")
          ->check(CLI::NonNegativeNumber);
      sl->add_option("--margin", sf->margin, "seconds added to the longest job's limit")
          ->check(CLI::NonNegativeNumber)
          ->capture_default_str();
      sl->add_option("--time", sf->time, "seconds for jobs without a time limit")
          ->check(CLI::PositiveNumber);
      sl->add_option("--cpus-per-task", sf->cpus, "cores per run")
          ->check(CLI::Range(1, 4096))
          ->capture_default_str();
      sl->add_option("--mem", sf->mem, "memory per run, MB (0: the partition's default)")
          ->check(CLI::NonNegativeNumber);
      sl->add_option("--partition", sf->partition, "Slurm partition");
      sl->add_option("--account", sf->account, "Slurm account");
      sl->add_option("--max-array", sf->max_array, "largest array index the cluster allows")
          ->check(CLI::Range(1, 100000000))
          ->capture_default_str();
      sl->add_option("--script", sf->script,
                     "where to write the script (default DIR/slurm.sbatch)");
      interruptible(sl, [sf] { slurm(*sf); });

      auto qf = std::make_shared<ReportFlags>();
      auto* q = sweep->add_subcommand("report", "check every record and write the tables");
      q->add_option("dir", qf->dir, "sweep folder")->required();
      q->add_flag("--markdown", qf->markdown, "the Markdown tables on stdout (the default)");
      q->add_flag("--runs", qf->runs, "with the tables, one row per run");
      q->add_flag("--brief", qf->brief, "only the side-by-side table (and the bound runs')");
      q->add_flag("--csv", qf->csv, "write runs.csv and summary.csv");
      q->add_flag("--figures", qf->figures,
                  "write convergence-INSTANCE.svg (gap over time per method) and profile.svg");
      q->add_option("--out", qf->out, "folder for the CSV files and figures (default DIR/report)");
      q->add_option("--update", qf->update,
                    "replace the block <!-- sweep:NAME --> ... <!-- /sweep:NAME --> of this file, "
                    "stamped with the records' commit and date");
      q->add_option("--command", qf->command,
                    "the command the stamp names as the table's (default: this report command)");
      q->add_flag("--no-verify", qf->no_verify, "do not verify the plans again");
      q->add_flag("--allow-missing", qf->allow_missing,
                  "--update even when jobs are missing or failed (the tables list them)");
      q->callback([qf] { report(*qf); });
    }};

}  // namespace
}  // namespace duet::app
