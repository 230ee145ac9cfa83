// duet coordinate PROBLEM.json: the optimal timing of two chains of operations with conflicts
// (model.md 4a), by the exact coordination-diagram algorithm or the CBC MILP.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/command.hpp"
#include "app/common.hpp"
#include "model/timed_event.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"

namespace duet::app {
namespace {

struct CoordinateFlags {
  std::string problem;
  std::string method = "exact";
  double time_limit = 60.0;
  bool json = false;
};

void print_times(const char* arm, const std::vector<double>& t) {
  std::printf("  %s starts:", arm);
  for (double v : t) std::printf(" %.6g", v);
  std::printf("\n");
}

void run(const CoordinateFlags& f) {
  // The limit counts from here, reading the problem included.
  const auto start = Termination::Clock::now();
  const Termination stop = Termination::after_seconds(f.time_limit);
  const TimedEventProblem p = read_timed_event_problem(f.problem);
  TimedEventSchedule s;
  if (f.method == "exact") {
    s = solve_timed_event_exact(p, &stop);
  } else {
    TimingMilpOptions o;
    o.time_limit =
        f.time_limit - std::chrono::duration<double>(Termination::Clock::now() - start).count();
    s = solve_timed_event_milp(p, o);
  }
  if (f.json) {
    print_json(to_json(s));
  } else {
    std::printf("%s: %d + %d operations, %zu conflicts, method %s\n", f.problem.c_str(), p.n(),
                p.m(), p.conflicts().size(), f.method.c_str());
    std::printf("status: %s\n", std::string(to_string(s.status)).c_str());
    if (s.has_schedule()) {
      std::printf("makespan: %.9g\n", s.makespan);
      print_times("A", s.start_a);
      print_times("B", s.start_b);
    }
  }
  std::fflush(stdout);
  if (s.status == SolveStatus::Infeasible)
    throw NoSolution("infeasible: no schedule avoids every conflict");
  if (!s.has_schedule()) throw NoSolution("no schedule found within the time limit");
}

const CommandRegistrar reg{
    40, [](CLI::App& app) {
      auto f = std::make_shared<CoordinateFlags>();
      auto* sub = app.add_subcommand("coordinate",
                                     "optimal timing of two chains with conflicts (model.md 4a)");
      sub->add_option("problem", f->problem, "problem JSON file")->required();
      sub->add_option("--method", f->method, "exact (coordination diagram) or milp (CBC)")
          ->check(CLI::IsMember({"exact", "milp"}))
          ->capture_default_str();
      sub->add_option("--time-limit", f->time_limit, "seconds, reading the problem included")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub->add_flag("--json", f->json, "print the result as JSON");
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
