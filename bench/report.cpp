#include "bench/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <set>

#include "bench/job_options.hpp"
#include "bench/record.hpp"
#include "core/errors.hpp"
#include "core/hash.hpp"
#include "model/conflict_cache.hpp"
#include "model/instance.hpp"
#include "model/plan_file.hpp"
#include "model/verify.hpp"

namespace duet::bench {
namespace {

using nlohmann::json;

std::optional<double> number(const json& r, const char* key) {
  if (r.contains(key) && r[key].is_number()) return r[key].get<double>();
  return std::nullopt;
}

RunRow row_of(const json& r, const Sweep& sweep, const Job& job) {
  RunRow row;
  row.job = &job;
  row.instance = sweep.instances[static_cast<std::size_t>(job.instance)].name;
  row.method = sweep.methods[static_cast<std::size_t>(job.method)].name;
  row.kind = sweep.methods[static_cast<std::size_t>(job.method)].kind;
  row.status = r["status"].get<std::string>();
  if (r.contains("error") && r["error"].is_string()) row.error = r["error"].get<std::string>();
  row.makespan = number(r, "makespan");
  row.lower_bound = number(r, "lower_bound");
  row.upper_bound = number(r, "upper_bound");
  if (r.contains("lower_bound_method") && r["lower_bound_method"].is_string()) {
    const std::string m = r["lower_bound_method"].get<std::string>();
    row.plans_only_bound = m == "plan_search" || m.rfind("conflict_clique", 0) == 0;
  }
  if (r.contains("counters") && r["counters"].is_object())
    row.lower_seconds = number(r["counters"], "lower_seconds");
  for (const json& p : r["history"])
    row.history.emplace_back(p[0].get<double>(), p[1].get<double>());
  row.wall = number(r, "wall_seconds").value_or(0.0);
  row.cpu = number(r, "cpu_seconds").value_or(0.0);
  row.memory_mb = number(r, "peak_memory_mb").value_or(0.0);
  if (row.kind == RunKind::Layout && r.contains("layout") && r["layout"].is_object()) {
    const json& today = r["layout"].value("today", json::object());
    row.today_makespan = number(today, "makespan");
    row.today_lower = number(today, "lower_bound");
    if (r.contains("cell")) row.cell = text_of(r["cell"], "fingerprint");
    if (r.contains("counters") && r["counters"].is_object() && r["counters"].contains("global") &&
        r["counters"]["global"].is_object())
      row.feasible = number(r["counters"]["global"], "feasible");
  }
  row.host = text_of(r, "host");
  row.commit = text_of(r, "git_commit");
  row.started_at = text_of(r, "started_at");
  return row;
}

// The solve plans of one sweep verified again, one instance and relation at a time.
class PlanChecker {
 public:
  PlanChecker(const std::string& dir, const Sweep& sweep) : dir_(dir), sweep_(sweep) {}

  void check(const Job& job, const json& record) {
    const SweepMethod& m = sweep_.methods[static_cast<std::size_t>(job.method)];
    const SweepInstance& si = sweep_.instances[static_cast<std::size_t>(job.instance)];
    const std::string where = record_path(dir_, job);
    if (!record.contains("plan") || !record["plan"].is_string()) return;  // plans not recorded
    // The cell the plan is of: the sweep's instance, or a layout run's written cell.
    RelationOptions relation;
    std::string file = si.file;
    std::uint64_t fingerprint = si.fingerprint;
    if (m.kind == RunKind::Layout) {
      relation.conflict = layout_setup(m.options, job.seed, job.time_limit).conflict;
      relation.cache_dir = dir_ + "/cache";
      file = record["cell"]["file"].get<std::string>();
      fingerprint = std::stoull(record["cell"]["fingerprint"].get<std::string>(), nullptr, 16);
    } else {
      relation = solve_setup(m.options, job.seed, job.time_limit, dir_).relation;
    }
    const std::string key = file + "@" + std::to_string(relation.conflict.tolerance_mm);
    auto it = loaded_.find(key);
    if (it == loaded_.end()) {
      Entry e;
      e.instance = std::make_unique<Instance>(Instance::load(dir_ + "/" + file));
      if (e.instance->fingerprint() != fingerprint)
        throw InputError(dir_ + "/" + file, "is not the cell its run solved (fingerprint)");
      e.relation = load_cell(*e.instance, relation);
      it = loaded_.emplace(key, std::move(e)).first;
    }
    const Instance& instance = *it->second.instance;
    const PlanFile plan = read_plan_file(instance, dir_ + "/" + record["plan"].get<std::string>());
    const VerifyReport v =
        verify_schedule(instance, *it->second.relation.conflicts, plan.plan, plan.schedule);
    if (!v.ok()) throw InputError(where, "its plan fails verification: " + v.errors.front());
    const double ms = record["makespan"].get<double>();
    if (std::abs(plan.schedule.makespan - ms) > 1e-9 * std::max(1.0, ms))
      throw InputError(where, "its makespan differs from its plan's");
  }

 private:
  struct Entry {
    std::unique_ptr<Instance> instance;
    LoadedCell relation;  // every pair's relation
  };
  std::string dir_;
  const Sweep& sweep_;
  std::map<std::string, Entry> loaded_;
};

double mean(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string fmt(const std::optional<double>& v, int digits = 3) {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, *v);
  return buf;
}
std::string pct(const std::optional<double>& v) {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f %%", 100.0 * *v);
  return buf;
}
std::string secs(const std::optional<double>& v) {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f s", *v);
  return buf;
}

// "222.73 (literature)": the spec's best-known value and its source.
std::string best_known_cell(const MethodSummary& m) {
  if (!m.best_known) return "-";
  const std::string v = fmt(m.best_known, 2);
  return m.best_known_source.empty() ? v : v + " (" + m.best_known_source + ")";
}

// "3", or "3 (1 interrupted, 0 failed)".
std::string runs_cell(const MethodSummary& m) {
  std::string out = std::to_string(m.runs);
  if (m.interrupted || m.errors)
    out.append(" (")
        .append(std::to_string(m.interrupted))
        .append(" interrupted, ")
        .append(std::to_string(m.errors))
        .append(" failed)");
  return out;
}

// " (lo-hi)" in percent, or "" when the range is one value (to the table's two decimals).
std::string range_cell(const std::optional<double>& lo, const std::optional<double>& hi) {
  if (!lo || !hi || !(*hi > *lo + 5e-5)) return "";
  return std::string(" (")
      .append(fmt(100.0 * *lo, 2))
      .append("-")
      .append(fmt(100.0 * *hi, 2))
      .append(")");
}

// One Markdown table row.
std::string md_row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out.append(" ").append(c).append(" |");
  return out.append("\n");
}

// CSV: a field with a comma, a quote or a line break is quoted, quotes doubled (RFC 4180).
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}
std::string csv_number(const std::optional<double>& v) {
  if (!v) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", *v);
  return buf;
}

}  // namespace

namespace {

// Every job's record (a missing or invalid one listed as missing), each solve's plan checked
// again when asked; the commits the records name.
void read_runs(Report& rep, const std::string& dir, const Sweep& sweep,
               const ReportOptions& options) {
  PlanChecker checker(dir, sweep);
  std::set<std::string> commits;
  for (const Job& job : sweep.jobs) {
    std::string why;
    const json r = read_record(dir, sweep, job, why);
    if (r.is_null()) {
      rep.missing.emplace_back(job.id, why);
      continue;
    }
    if (options.verify_plans && r["status"] != "error" &&
        sweep.methods[static_cast<std::size_t>(job.method)].kind != RunKind::Bound)
      checker.check(job, r);
    rep.runs.push_back(row_of(r, sweep, job));
    if (!rep.runs.back().commit.empty()) commits.insert(rep.runs.back().commit);
  }
  rep.commits.assign(commits.begin(), commits.end());
}

// Refuses a report in which a proven bound exceeds a value found on the same cell: a bound
// that is no bound.
void check_bounds(const Report& rep, const std::string& dir, const Sweep& sweep) {
  // Every proven bound against every upper value (makespan, relaxation tours) found on the same
  // cell, by fingerprint: the sweep's instances, and the cells that layout runs wrote.
  struct Fact {
    std::string cell, job;
    std::optional<double> lower, upper;
    bool plans_only = false;  // `lower` bounds plans only (it counts collisions)
    bool plan = true;         // `upper` is a plan's makespan (else a relaxation's value)
  };
  std::vector<Fact> facts;
  for (const RunRow& row : rep.runs) {
    if (row.status == "error") continue;
    const std::string inst =
        to_hex(sweep.instances[static_cast<std::size_t>(row.job->instance)].fingerprint);
    if (row.kind == RunKind::Layout) {
      facts.push_back({row.cell, row.job->id, row.lower_bound, row.makespan, true, true});
      facts.push_back({inst, row.job->id, row.today_lower, row.today_makespan, true, true});
    } else {
      facts.push_back(
          {inst, row.job->id, row.lower_bound, row.makespan, row.plans_only_bound, true});
      // A bound run's upper value is the relaxation's: below no bound that counts collisions.
      if (row.upper_bound)
        facts.push_back({inst, row.job->id, std::nullopt, row.upper_bound, false, false});
    }
  }
  // Per cell the highest bound and the lowest upper value decide, once over every bound against
  // the plans and once over the relaxation's bounds against every value: one pass, any size.
  struct Extremes {
    const Fact *lb = nullptr, *ub = nullptr, *relaxation_lb = nullptr, *plan_ub = nullptr;
  };
  std::map<std::string, Extremes> extremes;
  const auto higher = [](const Fact* x, const Fact& f) { return !x || *f.lower > *x->lower; };
  const auto lower = [](const Fact* x, const Fact& f) { return !x || *f.upper < *x->upper; };
  for (const Fact& f : facts) {
    Extremes& e = extremes[f.cell];
    if (f.lower && higher(e.lb, f)) e.lb = &f;
    if (f.lower && !f.plans_only && higher(e.relaxation_lb, f)) e.relaxation_lb = &f;
    if (f.upper && lower(e.ub, f)) e.ub = &f;
    if (f.upper && f.plan && lower(e.plan_ub, f)) e.plan_ub = &f;
  }
  for (const auto& [cell, e] : extremes)
    for (const auto& [lb, ub] : {std::pair{e.lb, e.plan_ub}, std::pair{e.relaxation_lb, e.ub}})
      if (lb && ub && *lb->lower > *ub->upper + 1e-9 * std::max(1.0, *ub->upper)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "its lower bound %.9g exceeds %.9g, found by job ",
                      *lb->lower, *ub->upper);
        throw InputError(dir + "/records/" + lb->job + ".json",
                         buf + ub->job + ": a bound that is no bound");
      }
  // Against the spec's best-known values (rounded to 0.01): a bound above one is a false proof.
  for (const RunRow& row : rep.runs) {
    const auto& bk = sweep.instances[static_cast<std::size_t>(row.job->instance)].best_known;
    if (row.status == "error" || row.kind == RunKind::Layout || !bk || !row.lower_bound) continue;
    if (*row.lower_bound > *bk + 0.005 + 1e-9 * std::max(1.0, *bk)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "its lower bound %.9g exceeds the best-known value %.9g",
                    *row.lower_bound, *bk);
      throw InputError(dir + "/records/" + row.job->id + ".json",
                       std::string(buf) + " of " + row.instance + ": a bound that is no bound");
    }
  }
}

// Per instance: the best bound and makespan of its solve and bound runs.
void summarize_instances(Report& rep, const Sweep& sweep) {
  for (std::size_t i = 0; i < sweep.instances.size(); ++i) {
    InstanceSummary s;
    s.name = sweep.instances[i].name;
    for (const RunRow& row : rep.runs) {
      if (row.instance != s.name || row.status == "error" || row.kind == RunKind::Layout) continue;
      if (row.lower_bound && (!s.best_lower || *row.lower_bound > *s.best_lower)) {
        s.best_lower = row.lower_bound;
        s.best_lower_job = row.job->id;
      }
      if (row.makespan && (!s.best_makespan || *row.makespan < *s.best_makespan))
        s.best_makespan = row.makespan;
    }
    rep.instances.push_back(s);
  }
}

// The summary of one method's runs on one instance (none when it has no run).
std::optional<MethodSummary> summarize(const Report& rep, const Sweep& sweep, std::size_t i,
                                       const SweepMethod& m) {
  const InstanceSummary& is = rep.instances[i];
  MethodSummary ms;
  ms.instance = is.name;
  ms.method = m.name;
  ms.kind = m.kind;
  std::vector<double> values, uppers, gaps, reach, walls, todays, reductions, lowers;
  std::vector<double> feasibles;
  std::vector<double> upper_at, lower_at, first_at;
  std::vector<std::pair<std::string, int>> status_counts;
  for (const RunRow& row : rep.runs) {
    if (row.instance != is.name || row.method != m.name) continue;
    ++ms.runs;
    walls.push_back(row.wall);
    auto sc = std::find_if(status_counts.begin(), status_counts.end(),
                           [&row](const auto& c) { return c.first == row.status; });
    if (sc == status_counts.end())
      status_counts.emplace_back(row.status, 1);
    else
      ++sc->second;
    if (row.status == "interrupted") ++ms.interrupted;
    if (row.status == "error") {
      ++ms.errors;
      continue;
    }
    const std::optional<double> v = m.kind == RunKind::Bound ? row.lower_bound : row.makespan;
    if (v) values.push_back(*v);
    if (row.upper_bound) uppers.push_back(*row.upper_bound);
    if (m.kind == RunKind::Bound && !row.history.empty())
      upper_at.push_back(row.history.front().first);
    if (m.kind == RunKind::Bound && row.lower_seconds) lower_at.push_back(*row.lower_seconds);
    if (m.kind == RunKind::Solve && !row.history.empty())
      first_at.push_back(row.history.front().first);
    if (m.kind == RunKind::Solve && row.makespan && is.best_lower && *is.best_lower > 0)
      gaps.push_back((*row.makespan - *is.best_lower) / *is.best_lower);
    if (m.kind == RunKind::Layout && row.makespan && row.lower_bound && *row.lower_bound > 0)
      gaps.push_back((*row.makespan - *row.lower_bound) / *row.lower_bound);
    if (m.kind == RunKind::Layout && row.lower_bound) lowers.push_back(*row.lower_bound);
    if (m.kind == RunKind::Layout && row.feasible) feasibles.push_back(*row.feasible);
    if (m.kind == RunKind::Layout && row.today_makespan && row.makespan) {
      todays.push_back(*row.today_makespan);
      reductions.push_back(1.0 - *row.makespan / *row.today_makespan);
    }
    if (m.kind == RunKind::Solve && is.best_makespan)
      for (const auto& [t, value] : row.history)
        if (value <= 1.01 * *is.best_makespan) {
          reach.push_back(t);
          break;
        }
  }
  if (ms.runs == 0) return std::nullopt;
  for (const auto& [status, count] : status_counts) {
    if (!ms.statuses.empty()) ms.statuses += ", ";
    ms.statuses += status_counts.size() == 1 ? status : std::to_string(count) + " " + status;
  }
  if (!values.empty()) {
    ms.mean = mean(values);
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    ms.best = m.kind == RunKind::Bound ? *hi : *lo;
    ms.worst = m.kind == RunKind::Bound ? *lo : *hi;
  }
  if (!lowers.empty()) ms.lower_mean = mean(lowers);
  if (!feasibles.empty()) ms.feasible_mean = mean(feasibles);
  if (!todays.empty()) {
    ms.today_mean = mean(todays);
    ms.reduction_mean = mean(reductions);
    ms.reduction_best = *std::max_element(reductions.begin(), reductions.end());
    ms.reduction_worst = *std::min_element(reductions.begin(), reductions.end());
  }
  if (!uppers.empty()) {
    ms.mean_upper = mean(uppers);
    ms.best_upper = *std::min_element(uppers.begin(), uppers.end());
    ms.worst_upper = *std::max_element(uppers.begin(), uppers.end());
  }
  if (!upper_at.empty()) ms.upper_at = mean(upper_at);
  if (!first_at.empty()) ms.first_at = mean(first_at);
  if (!lower_at.empty()) ms.lower_at = mean(lower_at);
  ms.best_known = sweep.instances[i].best_known;
  ms.best_known_source = sweep.instances[i].best_known_source;
  if (!gaps.empty()) {
    ms.gap_mean = mean(gaps);
    ms.gap_best = *std::min_element(gaps.begin(), gaps.end());
    ms.gap_worst = *std::max_element(gaps.begin(), gaps.end());
  }
  // As `duet bound` reports it: (UB - LB) / UB.
  if (m.kind == RunKind::Bound && ms.best && ms.best_upper && *ms.best_upper > 0)
    ms.gap_best = (*ms.best_upper - *ms.best) / *ms.best_upper;
  ms.reached_1pct = static_cast<int>(reach.size());
  if (!reach.empty()) ms.time_to_1pct = mean(reach);
  ms.mean_wall = mean(walls);
  return ms;
}

}  // namespace

Report build_report(const std::string& dir, const Sweep& sweep, const ReportOptions& options) {
  Report rep;
  rep.name = sweep.name;
  read_runs(rep, dir, sweep, options);
  check_bounds(rep, dir, sweep);
  summarize_instances(rep, sweep);
  for (std::size_t i = 0; i < sweep.instances.size(); ++i)
    for (const SweepMethod& m : sweep.methods)
      if (auto ms = summarize(rep, sweep, i, m)) rep.summary.push_back(std::move(*ms));
  return rep;
}

namespace {

const MethodSummary* find_summary(const Report& rep, const std::string& inst,
                                  const std::string& method) {
  for (const MethodSummary& m : rep.summary)
    if (m.instance == inst && m.method == method) return &m;
  return nullptr;
}

// The solve methods side by side: one row per instance, one column per method.
void side_by_side_table(std::string& out, const Report& rep,
                        const std::vector<std::string>& solve_methods) {
  out +=
      "Mean verified makespan over the seeds (s); LB: the best proven lower bound any run "
      "found; gap: (best makespan - LB) / LB.\n\n";
  std::vector<std::string> head{"instance"}, rule{"---"};
  for (const auto& m : solve_methods) head.push_back(m);
  for (const char* h : {"best", "LB", "gap"}) head.emplace_back(h);
  rule.resize(head.size(), "---");
  out += md_row(head) + md_row(rule);
  for (const InstanceSummary& is : rep.instances) {
    std::vector<std::string> cells{is.name};
    for (const auto& m : solve_methods) {
      const MethodSummary* s = find_summary(rep, is.name, m);
      cells.push_back(s ? fmt(s->mean) : std::string("-"));
    }
    std::optional<double> gap;
    if (is.best_makespan && is.best_lower && *is.best_lower > 0)
      gap = (*is.best_makespan - *is.best_lower) / *is.best_lower;
    cells.push_back(fmt(is.best_makespan));
    cells.push_back(fmt(is.best_lower));
    cells.push_back(pct(gap));
    out += md_row(cells);
  }
}

// Per solve method and instance: runs, makespans, gaps and times.
void per_method_table(std::string& out, const Report& rep) {
  out +=
      "Per method: runs (interrupted, failed), makespans over the seeds, gap to the "
      "instance's LB (mean, range), the mean times from the command's start to the first "
      "verified plan and to within 1 % of the best makespan any run found (runs that got "
      "there), mean wall time.\n\n"
      "| instance | method | runs | mean | best | worst | gap (range) | first plan | "
      "to within 1 % | wall |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodSummary& m : rep.summary) {
    if (m.kind != RunKind::Solve) continue;
    const std::string runs_text = runs_cell(m);
    const std::string gap = pct(m.gap_mean) + range_cell(m.gap_best, m.gap_worst);
    std::string reach = secs(m.time_to_1pct);
    if (m.reached_1pct < m.runs - m.errors)
      reach.append(" (")
          .append(std::to_string(m.reached_1pct))
          .append(" of ")
          .append(std::to_string(m.runs - m.errors))
          .append(")");
    out += md_row({m.instance, m.method, runs_text, fmt(m.mean), fmt(m.best), fmt(m.worst), gap,
                   secs(m.first_at), reach, secs(m.mean_wall)});
  }
}

void bounds_table(std::string& out, const Report& rep) {
  out +=
      "Bounds of the collision-free relaxation: the best proven lower bound and the best "
      "upper bound (verified tours) over the seeds; gap (UB - LB) / UB, as `duet bound` reports "
      "it; the mean LB and the worst UB over the seeds; when the final UB was found and the "
      "final LB proven (means); the spec's best-known value, where it gives one, with its "
      "source (the literature, duet's own runs or LKH-3).\n\n"
      "| instance | method | runs | LB | UB | gap | status | mean LB | worst UB | UB found | "
      "LB proven | best known | wall |\n"
      "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodSummary& m : rep.summary) {
    if (m.kind != RunKind::Bound) continue;
    out += md_row({m.instance, m.method, std::to_string(m.runs), fmt(m.best), fmt(m.best_upper),
                   pct(m.gap_best), m.statuses, fmt(m.mean), fmt(m.worst_upper), secs(m.upper_at),
                   secs(m.lower_at), best_known_cell(m), secs(m.mean_wall)});
  }
}

void layouts_table(std::string& out, const Report& rep) {
  out +=
      "Layout runs: today's cell and the written cell (verified makespans, means over the "
      "seeds), the reduction 1 - new / today (mean, range), the written cell's own proven bound "
      "and gap (mean), and how many of the global stage's evaluations were at feasible "
      "layouts (mean, today's included).\n\n"
      "| instance | method | runs | today | new | reduction (range) | new: LB | new: gap | "
      "feasible | wall |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const MethodSummary& m : rep.summary) {
    if (m.kind != RunKind::Layout) continue;
    const std::string red = pct(m.reduction_mean) + range_cell(m.reduction_worst, m.reduction_best);
    const std::string runs_text = runs_cell(m);
    out += md_row({m.instance, m.method, runs_text, fmt(m.today_mean), fmt(m.mean), red,
                   fmt(m.lower_mean), pct(m.gap_mean), fmt(m.feasible_mean, 0), secs(m.mean_wall)});
  }
}

}  // namespace

std::string markdown_report(const Report& rep, const MarkdownParts& parts) {
  std::string out;
  std::vector<std::string> solve_methods;
  bool any_bound = false, any_layout = false;
  for (const MethodSummary& m : rep.summary) {
    any_bound = any_bound || m.kind == RunKind::Bound;
    any_layout = any_layout || m.kind == RunKind::Layout;
    if (m.kind == RunKind::Solve &&
        std::find(solve_methods.begin(), solve_methods.end(), m.method) == solve_methods.end())
      solve_methods.push_back(m.method);
  }
  auto blank_line = [&out] {
    if (!out.empty()) out += "\n";
  };
  if (!solve_methods.empty() && parts.side_by_side) side_by_side_table(out, rep, solve_methods);
  if (!solve_methods.empty() && parts.per_method) {
    blank_line();
    per_method_table(out, rep);
  }
  if (any_bound && parts.bounds) {
    blank_line();
    bounds_table(out, rep);
  }
  if (any_layout && parts.layouts) {
    blank_line();
    layouts_table(out, rep);
  }
  if (parts.runs) {
    blank_line();
    out +=
        "Every run:\n\n| job | status | makespan | LB | UB | wall | CPU | memory |\n"
        "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const RunRow& r : rep.runs)
      out += md_row({r.job->id, r.status, fmt(r.makespan), fmt(r.lower_bound), fmt(r.upper_bound),
                     secs(r.wall), secs(r.cpu), fmt(r.memory_mb, 1) + " MB"});
  }
  if (!rep.missing.empty()) {
    out += "\nMissing (" + std::to_string(rep.missing.size()) + " jobs without a valid record):";
    for (const auto& [id, why] : rep.missing) out += "\n- " + id + ": " + why;
    out += "\n";
  }
  return out;
}

std::string runs_csv(const Report& rep) {
  std::string out =
      "job,instance,method,kind,seed,time_limit,status,makespan,lower_bound,upper_bound,"
      "wall_seconds,cpu_seconds,peak_memory_mb,host,git_commit,error\n";
  for (const RunRow& r : rep.runs) {
    const std::optional<double> limit = r.job->time_limit;
    out += csv_field(r.job->id) + "," + csv_field(r.instance) + "," + csv_field(r.method) + "," +
           std::string(to_string(r.kind)) + "," + std::to_string(r.job->seed) + "," +
           csv_number(limit) + "," + r.status + "," + csv_number(r.makespan) + "," +
           csv_number(r.lower_bound) + "," + csv_number(r.upper_bound) + "," + csv_number(r.wall) +
           "," + csv_number(r.cpu) + "," + csv_number(r.memory_mb) + "," + csv_field(r.host) + "," +
           csv_field(r.commit) + "," + csv_field(r.error) + "\n";
  }
  return out;
}

std::string summary_csv(const Report& rep) {
  std::string out =
      "instance,method,kind,runs,interrupted,errors,statuses,mean,best,worst,mean_upper,"
      "best_upper,gap_mean,gap_best,gap_worst,time_to_1pct,reached_1pct,mean_wall\n";
  for (const MethodSummary& m : rep.summary)
    out += csv_field(m.instance) + "," + csv_field(m.method) + "," +
           std::string(to_string(m.kind)) + "," + std::to_string(m.runs) + "," +
           std::to_string(m.interrupted) + "," + std::to_string(m.errors) + "," +
           csv_field(m.statuses) + "," + csv_number(m.mean) + "," + csv_number(m.best) + "," +
           csv_number(m.worst) + "," + csv_number(m.mean_upper) + "," + csv_number(m.best_upper) +
           "," + csv_number(m.gap_mean) + "," + csv_number(m.gap_best) + "," +
           csv_number(m.gap_worst) + "," + csv_number(m.time_to_1pct) + "," +
           std::to_string(m.reached_1pct) + "," + csv_number(m.mean_wall) + "\n";
  return out;
}

std::string replace_block(const std::string& document, const std::string& name,
                          const std::string& block, const std::string& what) {
  const std::string open = "<!-- sweep:" + name + " -->", close = "<!-- /sweep:" + name + " -->";
  const std::size_t a = document.find(open);
  const std::size_t b = a == std::string::npos ? a : document.find(close, a);
  if (b == std::string::npos)
    throw InputError(what, "has no block " + open + " ... " + close + " to replace");
  return document.substr(0, a + open.size()) + "\n" + block + document.substr(b);
}

TableStamp sweep_stamp(const Report& report, const std::string& command) {
  const std::string what = "sweep report " + report.name;
  if (report.commits.size() != 1) {
    std::string names;
    for (const std::string& c : report.commits) names += (names.empty() ? "" : ", ") + c;
    throw InputError(what, report.commits.empty()
                               ? "no record names its commit: the table cannot be stamped"
                               : "the records ran at " + std::to_string(report.commits.size()) +
                                     " commits (" + names +
                                     "): a table is stamped with one; run the sweep again "
                                     "at one commit");
  }
  std::string date;
  for (const RunRow& r : report.runs)
    if (r.started_at.size() >= 10) date = std::max(date, r.started_at.substr(0, 10));
  if (date.empty()) throw InputError(what, "no record has its start time: no date to stamp");
  return {report.name, report.commits.front(), date, command};
}

std::string stamp_line(const TableStamp& stamp) {
  if (stamp.command.find('"') != std::string::npos ||
      stamp.command.find("-->") != std::string::npos)
    throw InputError("table stamp " + stamp.name,
                     "the command may not hold '\"' or \"-->\" (it is quoted in an HTML "
                     "comment): " +
                         stamp.command);
  return "<!-- table:" + stamp.name + " commit=" + stamp.commit + " date=" + stamp.date +
         " command=\"" + stamp.command + "\" -->";
}

}  // namespace duet::bench
