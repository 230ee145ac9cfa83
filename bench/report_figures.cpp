// `duet sweep report --figures`: per instance the mean gap over time of each method
// (convergence-INSTANCE.svg) and the performance profile over instances (profile.svg).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>

#include "bench/report.hpp"
#include "core/files.hpp"
#include "viz/figures.hpp"

namespace duet::bench {
namespace {

// Per method, the mean over its runs of the best-so-far gap to the instance's reference value.
std::vector<viz::Series> gap_series(const Report& rep, const InstanceSummary& is) {
  const double ref =
      is.best_lower && *is.best_lower > 0 ? *is.best_lower : is.best_makespan.value_or(0);
  std::vector<viz::Series> out;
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
    viz::Series s{m, {}};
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
viz::Series profile_series(const Report& rep, const std::string& method, double& tau_max,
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
  viz::Series s{method, {}};
  for (std::size_t k = 0; k < ratios.size(); ++k) {
    tau_max = std::max(tau_max, ratios[k]);
    s.points.emplace_back(ratios[k], static_cast<double>(k + 1) / std::max(1, instances));
  }
  return s;
}

}  // namespace

int write_report_figures(const Report& rep, const std::string& out, std::ostream& log) {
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
                      viz::step_chart(is.name + ": mean gap to " + ref + " over the seeds",
                                      "seconds since the command's start", "gap, %", series)
                          .str());
    ++written;
  }
  if (!methods.empty()) {
    std::vector<viz::Series> profile;
    double tau_max = 1.0;
    int instances = 0;
    for (const std::string& m : methods)
      profile.push_back(profile_series(rep, m, tau_max, instances));
    for (viz::Series& p : profile)
      if (!p.points.empty()) p.points.emplace_back(tau_max * 1.02, p.points.back().second);
    write_file_atomic(
        out + "/profile.svg",
        viz::step_chart("performance profile over " + std::to_string(instances) + " instances",
                        "tau: mean makespan / best method's", "fraction of instances", profile, 1.0)
            .str());
    ++written;
  }
  log << "wrote " << written << " figures in " << out << "\n";
  return written;
}

}  // namespace duet::bench
