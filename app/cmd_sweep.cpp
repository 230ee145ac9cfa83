// duet sweep plan | run | local | slurm | report: benchmark sweeps (bench/). The runners
// are real engines: GNU parallel (one machine, or many over ssh with --sshloginfile) and Slurm
// job arrays; duet itself only expands the spec, runs one job per process and merges records.
#include <iostream>

#include "app/command.hpp"
#include "app/common.hpp"
#include "bench/record.hpp"
#include "bench/report.hpp"
#include "bench/run.hpp"
#include "bench/runners.hpp"
#include "bench/spec.hpp"
#include "core/termination.hpp"

namespace duet::app {
namespace {

using namespace duet::bench;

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

// One job in this process; several (a runner's batch) each in a forked child (run_batch).
int run(const RunFlagsCli& f, std::chrono::steady_clock::time_point start) {
  const Sweep s = load_sweep(f.dir);
  std::vector<const Job*> jobs;
  for (const std::string& id : f.ids) jobs.push_back(&s.job(id));
  for (int index : f.indices) jobs.push_back(&s.job_at(index));
  if (jobs.empty()) throw UsageError("--job", "give --job ID or --index K");
  return run_batch(jobs, start, [&](const Job& job, std::chrono::steady_clock::time_point from) {
    return run_one(f.dir, s, job, f, from);
  });
}

// ---- report ----
struct ReportFlags {
  std::string dir, out, update, command;
  bool markdown = false, csv = false, figures = false, runs = false, brief = false,
       no_verify = false, allow_missing = false;
};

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
  if (f.figures) write_report_figures(rep, out, std::cerr);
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

      auto lf = std::make_shared<LocalOptions>();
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
      interruptible(l, [lf] { run_local(*lf, self_path(), std::cerr); });

      auto sf = std::make_shared<SlurmOptions>();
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
      interruptible(sl, [sf] { run_slurm(*sf, self_path(), std::cout, std::cerr); });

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
