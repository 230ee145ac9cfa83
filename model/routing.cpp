#include "model/routing.hpp"
#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace duet {

namespace {
[[noreturn]] void fail(const std::string& what) {
  throw InputError("routing problem", what);
}
}  // namespace

RoutingProblem::RoutingProblem(std::vector<VehicleData> vehicles, std::vector<double> work,
                               bool identical)
    : vehicles_(std::move(vehicles)), work_(std::move(work)), identical_(identical) {
  if (vehicles_.empty()) fail("no vehicle");
  const std::size_t n = work_.size();
  for (std::size_t t = 0; t < n; ++t)
    if (!std::isfinite(work_[t]) || work_[t] < 0.0)
      fail("task " + std::to_string(t) + " has a negative or non-finite work time");
  for (std::size_t k = 0; k < vehicles_.size(); ++k) {
    auto& v = vehicles_[k];
    const std::string who = "vehicle " + std::to_string(k);
    if (v.travel.size() != n + 1)
      fail(who + " travel matrix has " + std::to_string(v.travel.size()) + " rows, expected " +
           std::to_string(n + 1));
    for (std::size_t a = 0; a <= n; ++a) {
      if (v.travel[a].size() != n + 1)
        fail(who + " travel matrix row " + std::to_string(a) + " has " +
             std::to_string(v.travel[a].size()) + " entries, expected " + std::to_string(n + 1));
    }
    for (std::size_t a = 0; a <= n; ++a) {
      for (std::size_t b = 0; b <= n; ++b) {
        const double d = v.travel[a][b];
        if (a == b) continue;
        if (!std::isfinite(d) || d < 0.0)
          fail(who + " travel(" + std::to_string(a) + "," + std::to_string(b) +
               ") is negative or not finite");
        const double e = v.travel[b][a];
        if (std::abs(d - e) > 1e-9 * std::max(1.0, std::abs(d)))
          fail(who + " travel matrix is not symmetric at (" + std::to_string(a) + "," +
               std::to_string(b) + ")");
      }
    }
    if (v.eligible.empty()) v.eligible.assign(n, true);
    if (v.eligible.size() != n)
      fail(who + " eligibility has " + std::to_string(v.eligible.size()) + " entries, expected " +
           std::to_string(n));
  }
  for (std::size_t t = 0; t < n; ++t) {
    bool any = false;
    for (const auto& v : vehicles_) any = any || v.eligible[t];
    if (!any) fail("task " + std::to_string(t) + " has no eligible vehicle");
  }
  if (identical_) {
    for (std::size_t k = 1; k < vehicles_.size(); ++k)
      if (vehicles_[k].travel != vehicles_[0].travel ||
          vehicles_[k].eligible != vehicles_[0].eligible)
        fail("vehicles declared identical but vehicle " + std::to_string(k) +
             " differs from vehicle 0");
  }
}

double vehicle_time(const RoutingProblem& p, int k, const std::vector<int>& tour) {
  if (tour.empty()) return 0.0;  // an unused vehicle; the diagonal travel(k, 0, 0) is not data
  double t = 0.0;
  int at = 0;
  for (int task : tour) {
    t += p.travel(k, at, task + 1) + p.work(task);
    at = task + 1;
  }
  return t + p.travel(k, at, 0);
}

RoutingEvaluation evaluate(const RoutingProblem& p, const RoutingSolution& s) {
  const int n = p.num_tasks();
  if (static_cast<int>(s.tours.size()) != p.num_vehicles())
    throw std::invalid_argument("routing solution: " + std::to_string(s.tours.size()) +
                                " tours for " + std::to_string(p.num_vehicles()) + " vehicles");
  std::vector<int> seen(static_cast<std::size_t>(n), 0);
  RoutingEvaluation ev;
  for (int k = 0; k < p.num_vehicles(); ++k) {
    const auto& tour = s.tours[static_cast<std::size_t>(k)];
    for (int task : tour) {
      if (task < 0 || task >= n)
        throw std::invalid_argument("routing solution: task " + std::to_string(task) +
                                    " out of range");
      if (seen[static_cast<std::size_t>(task)]++)
        throw std::invalid_argument("routing solution: task " + std::to_string(task) +
                                    " served twice");
      if (!p.eligible(k, task))
        throw std::invalid_argument("routing solution: task " + std::to_string(task) +
                                    " served by ineligible vehicle " + std::to_string(k));
    }
    const double t = vehicle_time(p, k, tour);
    ev.vehicle_times.push_back(t);
    ev.makespan = std::max(ev.makespan, t);
  }
  for (int t = 0; t < n; ++t)
    if (!seen[static_cast<std::size_t>(t)])
      throw std::invalid_argument("routing solution: task " + std::to_string(t) + " not served");
  return ev;
}

}  // namespace duet
