// duet coordinate PROBLEM.json: the optimal timing of two or more chains of operations with
// conflicts (model.md 4a): two chains by the exact coordination-diagram algorithm or the CBC
// MILP, K chains by the branch and bound, the CBC MILP or the priority timing.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/command.hpp"
#include "app/common.hpp"
#include "model/multi_chain.hpp"
#include "model/timed_event.hpp"
#include "solvers/timing/coordination.hpp"
#include "solvers/timing/milp.hpp"
#include "solvers/timing/multi_chain.hpp"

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

void run_chains(const CoordinateFlags& f, const MultiChainProblem& p, const Termination& stop) {
  MultiChainSchedule s;
  if (f.method == "exact") {
    s = solve_multi_chain_exact(p, stop || Termination::interrupted());
  } else if (f.method == "priority") {
    s = solve_multi_chain_priority(p);
  } else {
    s = solve_multi_chain_milp(p, {stop});  // the command's deadline, counted from its start
  }
  if (f.json) {
    print_json(to_json(s));
  } else {
    std::size_t conflicts = 0;
    for (const ChainPair& pair : p.pairs()) conflicts += pair.problem.conflicts().size();
    std::printf("%s: %d chains, %zu conflicts, method %s\n", f.problem.c_str(), p.size(), conflicts,
                f.method.c_str());
    std::printf("status: %s\n", std::string(to_string(s.status)).c_str());
    if (s.has_schedule()) {
      std::printf("makespan: %.9g\n", s.makespan);
      for (int k = 0; k < p.size(); ++k)
        print_times(("chain " + std::to_string(k)).c_str(), s.start[static_cast<std::size_t>(k)]);
    }
  }
  std::fflush(stdout);
  // The priority timing's "infeasible" is no proof: it only found no order that works.
  if (s.status == SolveStatus::Infeasible && f.method != "priority")
    throw NoSolution("infeasible: no schedule avoids every conflict");
  if (!s.has_schedule()) throw NoSolution("no schedule found (method " + f.method + ")");
}

void run(const CoordinateFlags& f) {
  // The limit counts from here, reading the problem included.
  const Termination stop = Termination::after_seconds(f.time_limit);
  // A K-chain file has "chains"; a two-chain file ("A", "B") is read as before, messages and all.
  std::optional<TimedEventProblem> two;
  if (read_text_file(f.problem).find("\"chains\"") != std::string::npos) {
    const MultiChainProblem chains = read_multi_chain_problem(f.problem);
    if (chains.size() > 2) {
      run_chains(f, chains, stop);
      return;
    }
    two = chains.pairs().empty() ? TimedEventProblem(chains.chain(0), chains.chain(1), {})
                                 : chains.pairs().front().problem;
  }
  if (f.method == "priority")
    throw UsageError("--method", "priority times three or more chains (two: exact or milp)");
  const TimedEventProblem p = two ? *two : read_timed_event_problem(f.problem);
  TimedEventSchedule s;
  if (f.method == "exact") {
    s = solve_timed_event_exact(p, &stop);
  } else {
    s = solve_timed_event_milp(p, {stop});  // the command's deadline, counted from its start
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
      auto* sub = app.add_subcommand(
          "coordinate", "optimal timing of two or more chains with conflicts (model.md 4a)");
      sub->add_option("problem", f->problem, "problem JSON file")->required();
      sub->add_option("--method", f->method,
                      "exact (two chains: the coordination diagram; more: branch and bound), milp "
                      "(CBC), priority (three or more chains: the fast priority timing)")
          ->check(CLI::IsMember({"exact", "milp", "priority"}))
          ->capture_default_str();
      sub->add_option("--time-limit", f->time_limit, "seconds, reading the problem included")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
      sub->add_flag("--json", f->json, "print the result as JSON");
      sub->callback([f] { run(*f); });
    }};

}  // namespace
}  // namespace duet::app
