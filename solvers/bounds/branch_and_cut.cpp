#include "solvers/bounds/branch_and_cut.hpp"

#include <CbcModel.hpp>
// CbcModel.hpp first: the other Cbc headers rely on its declarations.
#include <CbcCutGenerator.hpp>
#include <CbcEventHandler.hpp>
#include <CbcFeasibilityBase.hpp>
#include <CglCutGenerator.hpp>
#include <CglGomory.hpp>
#include <CglKnapsackCover.hpp>
#include <CglMixedIntegerRounding2.hpp>
#include <OsiAuxInfo.hpp>
#include <OsiClpSolverInterface.hpp>
#include <OsiCuts.hpp>
#include <OsiRowCut.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "solvers/bounds/formulation.hpp"
#include "solvers/common/coin_stop.hpp"

namespace duet {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kCutoffIncrement = 1e-6;

// A separation cut short by `stop` may miss the cut of a subtour; CBC then stops at its next
// event (limit_cbc), an incumbent with a subtour is refused by decode(), and the
// reported bound is min(best possible, incumbent), so a missed cut never makes it unsafe.
// The extra separators' cuts (collision_cuts.hpp) are added alike, at every node and on every
// integer solution.
class GsecGenerator : public CglCutGenerator {
 public:
  GsecGenerator(const RoutingFormulation& f, const Termination& stop,
                const std::vector<const CutSeparator*>& extra)
      : f_(&f), stop_(stop), extra_(extra) {}
  void generateCuts(const OsiSolverInterface& si, OsiCuts& cs,
                    const CglTreeInfo /*info*/ = CglTreeInfo()) override {
    for (auto& cut : separate_all(*f_, si.getColSolution(), 1e-6, stop_, extra_)) cs.insert(cut);
  }
  CglCutGenerator* clone() const override { return new GsecGenerator(*this); }
  bool mayGenerateRowCutsInTree() const override { return true; }

 private:
  const RoutingFormulation* f_;
  Termination stop_;
  std::vector<const CutSeparator*> extra_;
};

// CBC accepts integer solutions found inside strong branching without calling the cut
// generators; refusing them (as CBC's own lazy-constraint example does) keeps every
// incumbent checked against the GSECs.
class NoStrongSolutions : public CbcFeasibilityBase {
 public:
  int feasible(CbcModel* /*model*/, int mode) override { return mode; }
  CbcFeasibilityBase* clone() const override { return new NoStrongSolutions(*this); }
};

// The start incumbent: `initial`, else each task served by its first eligible vehicle (bounding
// z needs some feasible makespan).
RoutingSolution start_solution(const RoutingProblem& p,
                               const std::optional<RoutingSolution>& initial) {
  if (initial && std::isfinite(evaluate(p, *initial).makespan)) return *initial;
  RoutingSolution trivial;
  trivial.tours.resize(static_cast<std::size_t>(p.num_vehicles()));
  for (int t = 0; t < p.num_tasks(); ++t)
    for (int k = 0; k < p.num_vehicles(); ++k)
      if (p.eligible(k, t)) {
        trivial.tours[static_cast<std::size_t>(k)].push_back(t);
        break;
      }
  return trivial;
}

// Root: separates GSECs on the LP to convergence so that CBC starts from the strong
// relaxation. Returns the bound of the last root LP solved to optimality (a resolve cut short
// may leave weaker duals).
double separate_root(OsiClpSolverInterface& si, const RoutingFormulation& f,
                     const Termination& halt, const std::vector<const CutSeparator*>& extra) {
  double root = 0.0;
  auto take_root = [&] {
    if (si.isProvenOptimal()) root = std::max(root, safe_dual_bound(si) - f.bound_slack());
  };
  limit_clp(si, halt);
  si.initialSolve();
  take_root();
  for (int round = 0; round < 1000 && si.isProvenOptimal() && !halt.should_stop(); ++round) {
    auto cuts = separate_all(f, si.getColSolution(), 1e-6, halt, extra);
    if (cuts.empty() || halt.should_stop()) break;
    std::vector<const OsiRowCut*> ptrs;
    for (const auto& c : cuts) ptrs.push_back(&c);
    si.applyRowCuts(static_cast<int>(ptrs.size()), ptrs.data());
    limit_clp(si, halt);
    si.resolve();
    take_root();
  }
  unlimit_clp(si);  // CBC keeps its own clock and polls `halt` through its event handler
  return root;
}

// Branching on who serves what before on edges; strong branching kept short; exact gaps.
void set_branching(CbcModel& model, const RoutingFormulation& f, const BranchCutOptions& options) {
  model.findIntegers(false);
  std::vector<int> priority(static_cast<std::size_t>(model.numberIntegers()), 1000);
  const int* which = model.integerVariable();
  for (int i = 0; i < model.numberIntegers(); ++i)
    priority[static_cast<std::size_t>(i)] = f.is_assignment_column(which[i]) ? 1 : 10;
  model.passInPriorities(priority.data(), false);
  if (options.number_strong >= 0) model.setNumberStrong(options.number_strong);
  // Strong branching's LPs are not interruptible (CBC checks its clock between nodes): at most
  // 100 dual iterations per candidate keeps a node's round short on large formulations.
  model.solver()->setIntParam(OsiMaxNumIterationHotStart, 100);
  model.setCutoffIncrement(kCutoffIncrement);
  model.setAllowableGap(1e-9);
  model.setAllowableFractionGap(0.0);
  model.setAllowablePercentageGap(0.0);
}

// What CBC's finished (or stopped) search proves: a better incumbent, if it found one, and
// the lower bound. True when they meet and CBC proved it.
bool take_cbc_result(CbcModel& model, const RoutingProblem& p, const RoutingFormulation& f,
                     double found_at, bool with_extra, BranchCutResult& r) {
  // With extra cuts the objective is not the tours' routing makespan: no tours are taken, the
  // upper bound stays the given cap.
  if (model.bestSolution() != nullptr && !with_extra) {
    if (auto tours = f.decode(model.bestSolution())) {
      try {
        const double mk = evaluate(p, *tours).makespan;
        if (mk < r.upper_bound) {
          r.upper_bound = mk;
          r.solution = std::move(tours);
          r.solution_seconds = found_at;
        }
      } catch (const std::invalid_argument&) {
        // not a valid solution: keep the previous one
      }
    }
  }
  // CBC prunes a node when its LP bound reaches incumbent - cutoff increment, so every
  // pruned subtree has optimum >= incumbent - increment; open nodes are covered by the
  // best possible value. The relative 1e-6 covers LP tolerances (primal/dual 1e-7).
  double best_possible = model.getBestPossibleObjValue();
  if (model.bestSolution() != nullptr) best_possible = std::min(best_possible, model.getObjValue());
  best_possible = std::min(best_possible, r.upper_bound);
  const bool proven = model.isProvenOptimal() || model.isProvenInfeasible();
  if (proven && model.bestSolution() == nullptr) best_possible = r.upper_bound;
  r.lower_bound = std::max(
      0.0, best_possible - kCutoffIncrement - 1e-6 * std::abs(best_possible) - f.bound_slack());
  // With extra cuts a finished search has solved the strengthened relaxation, whose optimum is
  // below the cap.
  if (with_extra) return proven;
  const bool closed = r.upper_bound - r.lower_bound <= 1e-5 * std::max(1.0, r.upper_bound);
  return closed && proven;
}

}  // namespace

BranchCutResult branch_and_cut(const RoutingProblem& p,
                               const std::optional<RoutingSolution>& initial,
                               const BranchCutOptions& options, const Termination& stop,
                               const std::vector<const CutSeparator*>& extra, double cap) {
  const auto start = std::chrono::steady_clock::now();
  BranchCutResult r;
  // The time limit covers the root separation and CBC itself.
  const Termination halt = Termination::after_seconds(options.time_limit) || stop;
  r.solution = start_solution(p, initial);
  const bool with_extra = !extra.empty();
  if (with_extra && !(cap >= evaluate(p, *r.solution).makespan && std::isfinite(cap)))
    throw std::logic_error("branch_and_cut: extra cuts need a finite cap above the start tours");
  const double ub = with_extra ? cap : evaluate(p, *r.solution).makespan;
  r.upper_bound = ub;

  const RoutingFormulation f(p, ub * (1 + 1e-9) + 1e-9, options.symmetry_breaking, halt);
  OsiClpSolverInterface si;
  si.messageHandler()->setLogLevel(0);
  si.getModelPtr()->messageHandler()->setLogLevel(0);
  si.setHintParam(OsiDoReducePrint, true, OsiHintTry);
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (!f.load(si, true, halt)) {  // stopped before the model existed: nothing proven
    r.status = halt.status_if_stopped(SolveStatus::TimeLimit);
    r.seconds = seconds();
    return r;
  }
  const double root = separate_root(si, f, halt, extra);
  if (halt.should_stop()) {
    // No time left for CBC (whose setup alone copies the model): the root LP's bound is the
    // one proof there is.
    r.lower_bound = std::min(std::max(0.0, root), r.upper_bound);
    r.status = halt.status_if_stopped(SolveStatus::TimeLimit);
    r.seconds = seconds();
    return r;
  }

  CbcModel model(si);
  model.setLogLevel(options.log_level);
  model.messageHandler()->setLogLevel(options.log_level);
  model.solver()->messageHandler()->setLogLevel(0);
  GsecGenerator gsec(f, halt, extra);
  model.addCutGenerator(&gsec, 1, "GSEC", true, true);
  model.cutGenerator(0)->setMustCallAgain(true);
  model.cutGenerator(0)->setGlobalCuts(true);
  CglGomory gomory;
  CglMixedIntegerRounding2 mir;
  CglKnapsackCover knapsack;
  if (options.cbc_cuts) {
    model.addCutGenerator(&gomory, -1, "Gomory");
    model.addCutGenerator(&mir, -1, "MIR2");
    model.addCutGenerator(&knapsack, -1, "Knapsack");
  }
  // The matrix alone does not define the problem: cuts are needed even at integer points.
  OsiBabSolver characteristics;
  characteristics.setSolverType(4);
  model.passInSolverCharacteristics(&characteristics);
  NoStrongSolutions no_strong;
  model.setProblemFeasibility(no_strong);
  model.setSpecialOptions(model.specialOptions() | 4);

  set_branching(model, f, options);
  // What is left of the limit (and of the caller's deadline, if sooner); incumbents timed.
  double found_at = -1.0;
  limit_cbc(model, halt, [&] { found_at = seconds(); });
  if (r.solution) {
    auto x = f.encode(*r.solution);
    if (with_extra) x[0] = cap;  // above every cut: a cut's terms are parts of the tours' times
    model.setBestSolution(x.data(), f.num_cols(), x[0], false);
  }
  model.branchAndBound();
  r.nodes = model.getNodeCount();
  const bool optimal = take_cbc_result(model, p, f, found_at, with_extra, r);
  r.status = optimal ? SolveStatus::Optimal : halt.status_if_stopped(SolveStatus::TimeLimit);
  r.seconds = seconds();
  return r;
}

}  // namespace duet
