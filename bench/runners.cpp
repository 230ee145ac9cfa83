#include "bench/runners.hpp"

#include <spawn.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <thread>

#include "bench/record.hpp"
#include "bench/run.hpp"
#include "core/errors.hpp"
#include "core/files.hpp"
#include "core/termination.hpp"

extern char** environ;

namespace duet::bench {
namespace {

namespace fs = std::filesystem;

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
  for (char c : s) {
    if (c == '\'')
      out += "'\\''";
    else
      out += c;
  }
  out += '\'';
  return out;
}

}  // namespace

std::string self_path() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the duet binary (/proc/self/exe)");
  return p.string();
}

void check_records(const std::string& dir, const Sweep& sweep, const std::string& runner,
                   std::ostream& log) {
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
  log << runner << ": " << sweep.jobs.size() << " jobs: " << ok << " done, " << interrupted
      << " interrupted, " << failed << " failed (error records), " << missing.size()
      << " without a record\n";
  if (!missing.empty())
    throw RunFailure("sweep: " + std::to_string(missing.size()) + " jobs have no valid record, " +
                     "first " + missing.front() + "; run the sweep again to resume");
  if (failed)
    throw RunFailure("sweep: " + std::to_string(failed) + " jobs failed, first " + first_failure +
                     " (their records hold the errors; they run again on a resume)");
}

int run_batch(
    const std::vector<const Job*>& jobs, std::chrono::steady_clock::time_point start,
    const std::function<int(const Job&, std::chrono::steady_clock::time_point)>& run_one) {
  if (jobs.size() == 1) return run_one(*jobs[0], start);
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
        code = run_one(*job, std::chrono::steady_clock::now());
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

void run_local(const LocalOptions& f, const std::string& exe, std::ostream& log) {
  const Sweep s = load_sweep(f.dir);
  const std::string dir = absolute(f.dir);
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
    check_records(dir, s, "sweep local (sequential)", log);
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
    check_records(dir, s, "sweep local: nothing to run", log);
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
  check_records(dir, s, "sweep local (GNU parallel)", log);
}

std::string slurm_time(double seconds) {
  const long minutes = std::max(1L, static_cast<long>(std::ceil(seconds / 60.0)));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld-%02ld:%02ld:00", minutes / 1440, minutes / 60 % 24,
                minutes % 60);
  return buf;
}

std::string index_ranges(const std::vector<int>& v) {
  std::string out;
  for (std::size_t a = 0; a < v.size();) {
    std::size_t b = a;
    while (b + 1 < v.size() && v[b + 1] == v[b] + 1) ++b;
    if (!out.empty()) out += ',';
    out += std::to_string(v[a]);
    if (b > a) out.append("-").append(std::to_string(v[b]));
    a = b + 1;
  }
  return out;
}

void run_slurm(const SlurmOptions& f, const std::string& exe, std::ostream& out,
               std::ostream& log) {
  const Sweep s = load_sweep(f.dir);
  const std::string dir = absolute(f.dir);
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
    std::string array = index_ranges(local);
    if (f.throttle > 0) array.append("%").append(std::to_string(f.throttle));
    std::vector<std::string> cmd{"sbatch", "--array=" + array,
                                 "--export=ALL,DUET_SWEEP_OFFSET=" + std::to_string(offset),
                                 "--output=" + dir + "/logs/slurm-%A_%a.out"};
    if (f.wait) cmd.push_back("--wait");
    cmd.push_back(script);
    commands.push_back(cmd);
  }
  log << "wrote " << script << " (" << todo.size() << " of " << s.jobs.size() << " jobs to run, "
      << commands.size() << " array" << (commands.size() == 1 ? "" : "s") << ", "
      << slurm_time(longest + f.margin) << " per task)\n";
  for (const auto& cmd : commands) {
    std::string line;
    for (const auto& a : cmd) line += (line.empty() ? "" : " ") + a;
    out << line << "\n";
  }
  if (!f.submit) return;
  out.flush();
  for (const auto& cmd : commands) {
    // Without --wait a non-zero exit is a refused submission; with it, also a failed task, which
    // the records tell about.
    const int code = run_program(cmd, "sweep slurm");  // --wait: until the array ends
    if (code != 0 && !f.wait)
      throw RunFailure("sweep slurm: sbatch exited with " + std::to_string(code) +
                       " (nothing submitted by this call)");
  }
  if (f.wait) check_records(dir, s, "sweep slurm", log);
}

}  // namespace duet::bench
