#include "solvers/search/memetic.hpp"
#include "core/errors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <ostream>

#include "core/rng.hpp"
#include "solvers/common/crossover.hpp"
#include "solvers/search/late_acceptance.hpp"
#include "solvers/search/operators/registry.hpp"

namespace duet {
namespace {

struct Member {
  Plan plan;
  double makespan = 0.0;
  ArmTimes arm_busy;  // full passes (PlanTimer::busy_time)
  double busy = 0.0;  // all arms' busy time: the tie-breaker between equal makespans
};

Cost cost(const Member& m) {
  return {m.makespan, m.busy};
}

class Memetic {
 public:
  Memetic(PlanTimer& timer, const MemeticOptions& opt)
      : timer_(timer),
        inst_(timer.instance()),
        opt_(opt),
        rng_(opt.seed),
        moves_(local_search_moves(inst_)),
        ruin_(make_ruin_and_recreate(
            inst_, RuinOptions{opt.ruin_min_tasks, opt.ruin_divisor, opt.cost_epsilon})) {
    for (const auto& m : moves_) stats_.push_back({std::string(m->name())});
    ruin_stats_.name = ruin_->name();
  }

  ArmTimes arm_busy(const Plan& p) const {
    ArmTimes t(p.arms());
    for (int a = 0; a < p.arms(); ++a)
      t[static_cast<std::size_t>(a)] = timer_.busy_time(a, p.tasks[static_cast<std::size_t>(a)]);
    return t;
  }

  // Sets the busy times of m from full passes.
  void time_busy(Member& m) const {
    m.arm_busy = arm_busy(m.plan);
    m.busy = m.arm_busy.sum();
  }

  // One random move from p: the arm, then the move, then the move's own draws. Returns the
  // move's index, or -1 when the drawn move does not apply.
  int draw(const Plan& p, MoveDraw& move) {
    const int a = rng_.index(p.arms());
    const int k = rng_.index(static_cast<int>(moves_.size()));
    return moves_[static_cast<std::size_t>(k)]->draw(p, a, rng_, move) ? k : -1;
  }

  // A random neighbour of p, made in place: `busy` follows as a delta.
  void neighbour(Plan& p, ArmTimes& busy) {
    MoveDraw move;
    const int k = draw(p, move);
    if (k < 0) return;
    const LocalMove& m = *moves_[static_cast<std::size_t>(k)];
    m.evaluate(p, move, busy);
    m.apply(p, move);
  }

  // Late-acceptance hill climbing. A move whose busy-time bound already exceeds the
  // acceptance threshold is skipped without timing it, evaluated on the current plan without
  // a copy; the candidate plan is made only for the moves that pass. `m` ends as the best plan
  // seen.
  void improve(Member& m, const Termination& stop) {
    const double eps = opt_.cost_epsilon;
    Member cur = m;
    timer_.set_base(cur.plan);  // most moves change one arm of it
    LateAcceptance late(opt_.late_acceptance_length, cost(m), eps);
    Plan cand;  // reused: assigning into its buffers saves allocations
    MoveDraw move;
    for (int it = 0; it < opt_.local_search_moves; ++it) {
      if (it % opt_.stop_check_interval == 0 && stop.should_stop()) return;
      const Cost now = cost(cur);
      const Cost threshold = late.threshold(it, now);
      const int k = draw(cur.plan, move);
      if (k < 0) continue;
      const LocalMove& op = *moves_[static_cast<std::size_t>(k)];
      OperatorStats& stats = stats_[static_cast<std::size_t>(k)];
      ++stats.applied;
      ArmTimes busy = cur.arm_busy;
      op.evaluate(cur.plan, move, busy);
      // exact >= busy-time bound. The delta decides alone only when clearly above the
      // limit, so that every decision is the full pass's.
      const double limit = threshold.makespan + eps;
      if (busy.max() > limit + opt_.delta_margin) {
        ++skipped_;
        continue;
      }
      cand = cur.plan;
      op.apply(cand, move);
      busy = arm_busy(cand);
      if (busy.max() > limit) {
        ++skipped_;
        continue;
      }
      const double b = busy.sum();
      // Polled before every exact timing too: on a large cell one takes a second or more.
      if (stop.should_stop()) return;
      // Only whether the candidate reaches the threshold matters: time it with that cutoff.
      const double ms = timer_.makespan(cand, threshold.makespan + opt_.cutoff_slack);
      const Cost c{ms, b};
      if (late.accepts(c, threshold)) {
        if (better(c, now, eps)) ++stats.improved;
        std::swap(cur.plan, cand);
        cur.makespan = ms, cur.arm_busy = busy, cur.busy = b;
        timer_.set_base(cur.plan);
        if (better(cost(cur), cost(m), eps)) {
          m = cur;
          note(m);
        }
      }
      late.record(it, cost(cur));
    }
  }

  void note(const Member& m) {
    if (m.makespan < best_.makespan - opt_.cost_epsilon) {
      best_ = m;
      history_.emplace_back(elapsed(), m.makespan);
    }
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  bool bound_met() const { return best_.makespan <= opt_.lower_bound + opt_.bound_tolerance; }

  // The search in four stages: time the start plans, fill and improve the population, make
  // children until a limit or the bound, then the result.
  MemeticResult run(const std::vector<Plan>& initial, const Termination& given_stop,
                    std::ostream* progress) {
    best_.makespan = std::numeric_limits<double>::infinity();
    // The timer may have timed plans for its caller before: the search counts its own.
    evaluations0_ = timer_.evaluations();
    double longest_timing = 0.0;  // seconds, of one initial plan
    std::vector<Member> pop = timed_starts(initial, given_stop, longest_timing);
    if (pop.empty()) {  // no plan: stopped first, or every start plan deadlocks
      MemeticResult none;
      none.status = given_stop.status_if_stopped(SolveStatus::NotFound);
      none.evaluations = timer_.evaluations() - evaluations0_;
      none.seconds = elapsed();
      return none;
    }
    // Under a deadline the search ends early enough for the caller's exact timing of the best
    // plan (twice the longest initial timing: on a large cell one takes a second or more).
    Termination stop = given_stop;
    if (const auto deadline = given_stop.deadline())
      stop = given_stop ||
             Termination::at(*deadline -
                             std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(2.0 * longest_timing)));
    fill_and_improve(pop, stop);
    // Children are the search's iterations: the condition's iteration limit counts them.
    const std::uint64_t children = given_stop.iteration_limit();
    long gen = 0;
    double last_report = 0.0;
    bool stopped = false;
    for (; static_cast<std::uint64_t>(gen) < children && !bound_met(); ++gen) {
      if ((stopped = stop.should_stop())) break;
      generation(pop, stop);
      if (progress && elapsed() - last_report >= opt_.progress_interval) {
        last_report = elapsed();
        report(*progress, gen);
      }
    }
    if (progress) report(*progress, gen);
    MemeticResult r;
    r.best = best_.plan;
    r.makespan = best_.makespan;
    r.generations = gen;
    r.evaluations = timer_.evaluations() - evaluations0_;
    r.skipped = skipped_;
    r.seconds = elapsed();
    r.seconds_to_best = history_.empty() ? 0.0 : history_.back().first;
    r.history = history_;
    r.status = bound_met() ? SolveStatus::Optimal
               : stopped   ? stop.status_if_stopped(SolveStatus::TimeLimit)
               : static_cast<std::uint64_t>(gen) >= children ? SolveStatus::IterationLimit
                                                             : SolveStatus::Feasible;
    r.operators = stats_;
    r.operators.push_back(ruin_stats_);
    return r;
  }

  // The best `population` initial plans by makespan (ties: the earlier plan), deadlocked ones
  // dropped, so the result is never worse than the best initial plan. The same population as
  // timing every plan, found faster (a 1 000-task cell has hundreds of start plans at 0.1 s a
  // timing): plans are taken in order of their busy-time bound, which no timing beats; once the
  // population is full, a plan whose bound exceeds its worst makespan cannot enter and is not
  // timed, and the others are timed with that makespan as the cutoff.
  std::vector<Member> timed_starts(const std::vector<Plan>& initial, const Termination& stop,
                                   double& longest_timing) {
    std::vector<std::pair<double, std::size_t>> order;  // (bound, index)
    order.reserve(initial.size());
    for (std::size_t k = 0; k < initial.size(); ++k)
      order.emplace_back(timer_.relaxed(initial[k]), k);
    std::sort(order.begin(), order.end());
    const auto cap = static_cast<std::size_t>(std::max(1, opt_.population));
    std::vector<std::pair<Member, std::size_t>> pop;  // sorted by (makespan, index)
    for (const auto& [bound, k] : order) {
      const double cutoff =
          pop.size() < cap ? std::numeric_limits<double>::infinity() : pop.back().first.makespan;
      // The bounds only grow from here (the margin: a bound summed in another order than the
      // timing's durations).
      if (bound > cutoff + 1e-9 * std::max(1.0, cutoff)) break;
      // Large cells: one timing takes a second or more. Stopped before a single start plan
      // had a timing, the search has nothing to return.
      if (stop.should_stop()) break;
      // Under a deadline, the next timing only if one more (and the final one) fits.
      if (!pop.empty() && stop.remaining_seconds() < 3.0 * longest_timing) break;
      const auto t = std::chrono::steady_clock::now();
      Member m{initial[k], timer_.makespan(initial[k], cutoff), ArmTimes(), 0.0};
      const double seconds =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
      // Above the cutoff (or deadlocked): the plan does not enter.
      if (!std::isfinite(m.makespan)) continue;
      longest_timing = std::max(longest_timing, seconds);
      time_busy(m);
      const auto at = std::upper_bound(
          pop.begin(), pop.end(), std::make_pair(m.makespan, k),
          [](const std::pair<double, std::size_t>& key, const std::pair<Member, std::size_t>& e) {
            return key.first < e.first.makespan ||
                   (key.first == e.first.makespan && key.second < e.second);
          });
      pop.insert(at, {std::move(m), k});
      if (pop.size() > cap) pop.pop_back();
    }
    std::vector<Member> out;
    out.reserve(pop.size());
    for (auto& [m, k] : pop) out.push_back(std::move(m));
    for (const auto& m : out) note(m);
    return out;
  }

  // Fills the population with perturbed copies of the start plans, then improves everyone.
  void fill_and_improve(std::vector<Member>& pop, const Termination& stop) {
    const auto fill_limit = static_cast<std::size_t>(opt_.fill_attempts) *
                            static_cast<std::size_t>(std::max(0, opt_.population));
    for (std::size_t k = 0; static_cast<int>(pop.size()) < opt_.population && k < fill_limit; ++k) {
      if (stop.should_stop()) break;
      Member m = pop[k % pop.size()];
      for (int r = 0; r < opt_.fill_perturbation_moves; ++r) neighbour(m.plan, m.arm_busy);
      m.makespan = timer_.makespan(m.plan);
      time_busy(m);
      if (std::isfinite(m.makespan)) pop.push_back(std::move(m));
    }
    for (auto& m : pop) {
      if (stop.should_stop()) break;
      improve(m, stop);
      note(m);
    }
  }

  // One child: a ruin and recreate of one member or a crossover of two, timed, improved by
  // the local search, and put in place of the worst member when it beats it and is new.
  void generation(std::vector<Member>& pop, const Termination& stop) {
    Member child;
    const bool mutation = rng_.chance(opt_.mutation_rate);
    double parent_makespan = 0.0;
    if (mutation) {
      const Member& parent = tournament(pop);
      child.plan = parent.plan;
      parent_makespan = parent.makespan;
      child.arm_busy = parent.arm_busy;
      ruin_->apply(child.plan, 0, child.arm_busy, rng_);
      if (child.plan != parent.plan) ++ruin_stats_.applied;
    } else {
      const Member& x = tournament(pop);
      const Member& y = tournament(pop);
      child.plan = order_crossover(inst_, x.plan, y.plan, rng_);
    }
    child.makespan = timer_.makespan(child.plan);
    if (mutation && child.makespan < parent_makespan - opt_.cost_epsilon) ++ruin_stats_.improved;
    if (!std::isfinite(child.makespan)) return;  // deadlocked sequences
    time_busy(child);
    improve(child, stop);
    note(child);
    auto worst = std::max_element(pop.begin(), pop.end(), [](const Member& p, const Member& q) {
      return p.makespan < q.makespan || (p.makespan == q.makespan && p.busy < q.busy);
    });
    const bool duplicate =
        std::any_of(pop.begin(), pop.end(), [&](const Member& p) { return p.plan == child.plan; });
    if (!duplicate && (child.makespan < worst->makespan ||
                       (child.makespan == worst->makespan && child.busy < worst->busy)))
      *worst = std::move(child);
  }

  void report(std::ostream& os, long gen) const {
    os << "memetic t=" << static_cast<int>(elapsed()) << "s child " << gen << "  best "
       << best_.makespan << " s";
    if (opt_.lower_bound > 0)
      os << "  bound " << opt_.lower_bound << "  gap "
         << 100.0 * (best_.makespan - opt_.lower_bound) / opt_.lower_bound << " %";
    os << "  "
       << static_cast<long>(static_cast<double>(timer_.evaluations() - evaluations0_) /
                            std::max(1e-9, elapsed()))
       << " timings/s\n";
  }

  const Member& tournament(const std::vector<Member>& pop) {
    const Member& x = pop[static_cast<std::size_t>(rng_.index(static_cast<int>(pop.size())))];
    const Member& y = pop[static_cast<std::size_t>(rng_.index(static_cast<int>(pop.size())))];
    return x.makespan <= y.makespan ? x : y;
  }

 private:
  PlanTimer& timer_;
  const Instance& inst_;
  MemeticOptions opt_;
  Rng rng_;
  std::vector<std::unique_ptr<LocalMove>> moves_;
  std::unique_ptr<Operator> ruin_;
  std::vector<OperatorStats> stats_;  // parallel to moves_
  OperatorStats ruin_stats_;
  Member best_;
  std::uint64_t skipped_ = 0;
  std::uint64_t evaluations0_ = 0;  // the timer's count when the search began
  std::vector<std::pair<double, double>> history_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace

MemeticResult run_memetic(PlanTimer& timer, const std::vector<Plan>& initial,
                          const MemeticOptions& options, const Termination& stop,
                          std::ostream* progress) {
  Memetic m(timer, options);
  return m.run(initial, stop, progress);
}

}  // namespace duet
