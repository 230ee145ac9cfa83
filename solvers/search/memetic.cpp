#include "solvers/search/memetic.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <ostream>

#include "model/rng.hpp"
#include "solvers/core/crossover.hpp"

namespace duet {
namespace {

struct Member {
  Plan plan;
  double makespan = 0.0;
  double busy = 0.0;  // both arms' busy time: the tie-breaker between equal makespans
};

class Memetic {
 public:
  Memetic(ExactPlanTimer& timer, const MemeticOptions& opt)
      : timer_(timer), inst_(timer.instance()), opt_(opt), rng_(opt.seed) {}

  double busy(const Plan& p) const {
    return timer_.busy_time(0, p.tasks[0]) + timer_.busy_time(1, p.tasks[1]);
  }

  // One random neighbour of p (false when the drawn move does not apply).
  bool neighbour(Plan& p) {
    const int a = rng_.index(kArms);
    auto& s = p.tasks[a];
    const int n = static_cast<int>(s.size());
    switch (rng_.index(5)) {
      case 0: {  // relocate within the arm
        if (n < 2) return false;
        const int i = rng_.index(n), j = rng_.index(n);
        if (i == j) return false;
        const int t = s[i];
        s.erase(s.begin() + i);
        s.insert(s.begin() + j, t);
        return true;
      }
      case 1: {  // swap within the arm
        if (n < 2) return false;
        const int i = rng_.index(n), j = rng_.index(n);
        if (i == j) return false;
        std::swap(s[i], s[j]);
        return true;
      }
      case 2: {  // reverse a segment (2-opt)
        if (n < 3) return false;
        int i = rng_.index(n), j = rng_.index(n);
        if (i > j) std::swap(i, j);
        if (j - i < 1) return false;
        std::reverse(s.begin() + i, s.begin() + j + 1);
        return true;
      }
      case 3: {  // hand a shared task to the other arm
        if (n < 1) return false;
        const int i = rng_.index(n);
        const int t = s[i];
        if (inst_.nodes(1 - a).node_of_task[t] < 0) return false;
        auto& o = p.tasks[1 - a];
        s.erase(s.begin() + i);
        o.insert(o.begin() + rng_.index(static_cast<int>(o.size()) + 1), t);
        return true;
      }
      default: {  // exchange two shared tasks between the arms
        auto& o = p.tasks[1 - a];
        if (n < 1 || o.empty()) return false;
        const int i = rng_.index(n), j = rng_.index(static_cast<int>(o.size()));
        if (inst_.nodes(1 - a).node_of_task[s[i]] < 0 || inst_.nodes(a).node_of_task[o[j]] < 0)
          return false;
        std::swap(s[i], o[j]);
        return true;
      }
    }
  }

  // Busy time added to arm a by doing task t between positions q - 1 and q of sequence s.
  double insertion_cost(int a, const std::vector<int>& s, std::size_t q, int t) const {
    const ArmNodes& nodes = inst_.nodes(a);
    auto node = [&](int task) { return nodes.node_of_task[static_cast<std::size_t>(task)]; };
    const int prev = q == 0 ? 0 : node(s[q - 1]);
    const int v = node(t);
    const double work = inst_.tasks()[static_cast<std::size_t>(t)].work.value();
    if (q == s.size() && !inst_.return_home()) return nodes.travel_time(prev, v).value() + work;
    const int next = q == s.size() ? 0 : node(s[q]);
    return nodes.travel_time(prev, v).value() + work + nodes.travel_time(v, next).value() -
           nodes.travel_time(prev, next).value();
  }

  // Ruin and recreate (Schrimpf et al. 2000): remove a few tasks that lie close together
  // (where the arms compete), then put each back where it raises the longer arm's busy time
  // least (collision-blind; the local search that follows times it exactly).
  void ruin_and_recreate(Plan& p) {
    const int n = inst_.num_tasks();
    const int k = 2 + rng_.index(std::max(1, n / 10));
    const Vec2 centre = inst_.tasks()[static_cast<std::size_t>(rng_.index(n))].point;
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int t = 0; t < n; ++t) order[static_cast<std::size_t>(t)] = t;
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
      return (inst_.tasks()[static_cast<std::size_t>(x)].point - centre).squaredNorm() <
             (inst_.tasks()[static_cast<std::size_t>(y)].point - centre).squaredNorm();
    });
    order.resize(static_cast<std::size_t>(std::min(k, n)));
    for (auto& s : p.tasks)
      std::erase_if(s,
                    [&](int t) { return std::find(order.begin(), order.end(), t) != order.end(); });
    rng_.shuffle(order.begin(), order.end());
    std::array<double, kArms> busy{timer_.busy_time(0, p.tasks[0]),
                                   timer_.busy_time(1, p.tasks[1])};
    for (const int t : order) {
      int best_arm = -1;
      std::size_t best_q = 0;
      double best_max = 0, best_add = 0;
      for (int a = 0; a < kArms; ++a) {
        if (inst_.nodes(a).node_of_task[static_cast<std::size_t>(t)] < 0) continue;
        const auto& s = p.tasks[static_cast<std::size_t>(a)];
        for (std::size_t q = 0; q <= s.size(); ++q) {
          const double add = insertion_cost(a, s, q, t);
          const double mx = std::max(busy[static_cast<std::size_t>(a)] + add,
                                     busy[static_cast<std::size_t>(1 - a)]);
          if (best_arm < 0 || mx < best_max - 1e-12 || (mx <= best_max + 1e-12 && add < best_add)) {
            best_arm = a, best_q = q, best_max = mx, best_add = add;
          }
        }
      }
      auto& s = p.tasks[static_cast<std::size_t>(best_arm)];  // every task has an arm
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(best_q), t);
      busy[static_cast<std::size_t>(best_arm)] += best_add;
    }
  }

  // (makespan, busy time), compared lexicographically: between equal makespans the plan
  // with less total busy time leaves more room to the next improvement.
  using Cost = std::pair<double, double>;
  static bool better(const Cost& x, const Cost& y) {
    return x.first < y.first - 1e-12 || (x.first <= y.first + 1e-12 && x.second < y.second - 1e-12);
  }

  // Late-acceptance hill climbing (Burke and Bykov 2017): a move is accepted when its cost
  // is no worse than the current one or than the current cost `late` moves ago, which lets
  // the search leave the plateaus a makespan objective is made of. A move whose busy-time
  // bound already exceeds that threshold is skipped without timing it. `m` ends as the best
  // plan seen.
  void improve(Member& m, const Termination& stop) {
    constexpr int kLate = 40;
    Member cur = m;
    timer_.set_base(cur.plan);  // most moves change one arm of it
    std::vector<Cost> late(kLate, Cost{m.makespan, m.busy});
    for (int it = 0; it < opt_.local_search_moves; ++it) {
      if ((it & 31) == 0 && stop.should_stop()) return;
      Cost& slot = late[static_cast<std::size_t>(it % kLate)];
      const Cost now{cur.makespan, cur.busy};
      const Cost threshold = better(now, slot) ? slot : now;
      Plan cand = cur.plan;
      if (!neighbour(cand)) continue;
      const double ta = timer_.busy_time(0, cand.tasks[0]);
      const double tb = timer_.busy_time(1, cand.tasks[1]);
      if (std::max(ta, tb) > threshold.first + 1e-12) {  // exact >= busy-time bound
        ++skipped_;
        continue;
      }
      const double b = ta + tb;
      // Only whether the candidate reaches the threshold matters: time it with that cutoff.
      const double ms = timer_.makespan(cand, threshold.first + 1e-9);
      if (!better(threshold, Cost{ms, b})) {  // cost <= threshold
        cur = {std::move(cand), ms, b};
        timer_.set_base(cur.plan);
        if (better(Cost{cur.makespan, cur.busy}, Cost{m.makespan, m.busy})) {
          m = cur;
          note(m);
        }
      }
      slot = Cost{cur.makespan, cur.busy};
    }
  }

  void note(const Member& m) {
    if (m.makespan < best_.makespan - 1e-12) {
      best_ = m;
      history_.emplace_back(elapsed(), m.makespan);
    }
  }

  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }

  MemeticResult run(const std::vector<Plan>& initial, const Termination& stop,
                    std::ostream* progress) {
    best_.makespan = std::numeric_limits<double>::infinity();
    // Every initial plan is timed; the best `population` of them start (so the result is
    // never worse than the best initial plan).
    std::vector<Member> pop;
    for (const Plan& p : initial) {
      if (!pop.empty() && stop.should_stop()) break;  // large cells: timing 80 plans takes a while
      const double ms = timer_.makespan(p);
      if (std::isfinite(ms)) pop.push_back({p, ms, busy(p)});
    }
    if (pop.empty()) throw std::invalid_argument("memetic: no feasible initial plan");
    std::stable_sort(pop.begin(), pop.end(),
                     [](const Member& p, const Member& q) { return p.makespan < q.makespan; });
    if (static_cast<int>(pop.size()) > opt_.population)
      pop.resize(static_cast<std::size_t>(opt_.population));
    for (const auto& m : pop) note(m);
    // Fill the population with perturbed copies, then improve everyone.
    for (std::size_t k = 0;
         static_cast<int>(pop.size()) < opt_.population && k < 50u * opt_.population; ++k) {
      Member m = pop[k % pop.size()];
      for (int r = 0; r < 5; ++r) neighbour(m.plan);
      m.makespan = timer_.makespan(m.plan);
      m.busy = busy(m.plan);
      if (std::isfinite(m.makespan)) pop.push_back(std::move(m));
    }
    for (auto& m : pop) {
      if (stop.should_stop()) break;
      improve(m, stop);
      note(m);
    }
    long gen = 0;
    double last_report = 0.0;
    bool stopped = false;
    for (; gen < opt_.generations && best_.makespan > opt_.lower_bound + 1e-9; ++gen) {
      if ((stopped = stop.should_stop())) break;
      Member child;
      if (rng_.chance(0.5)) {  // a mutation of one member, or a crossover of two
        child.plan = tournament(pop).plan;
        ruin_and_recreate(child.plan);
      } else {
        const Member& x = tournament(pop);
        const Member& y = tournament(pop);
        child.plan = order_crossover(inst_, x.plan, y.plan, rng_);
      }
      child.makespan = timer_.makespan(child.plan);
      if (!std::isfinite(child.makespan)) continue;  // deadlocked sequences
      child.busy = busy(child.plan);
      improve(child, stop);
      note(child);
      // Replace the worst member when the child beats it and is new.
      auto worst = std::max_element(pop.begin(), pop.end(), [](const Member& p, const Member& q) {
        return p.makespan < q.makespan || (p.makespan == q.makespan && p.busy < q.busy);
      });
      const bool duplicate = std::any_of(pop.begin(), pop.end(),
                                         [&](const Member& p) { return p.plan == child.plan; });
      if (!duplicate && (child.makespan < worst->makespan ||
                         (child.makespan == worst->makespan && child.busy < worst->busy)))
        *worst = std::move(child);
      if (progress && elapsed() - last_report >= 2.0) {
        last_report = elapsed();
        report(*progress, gen);
      }
    }
    if (progress) report(*progress, gen);
    MemeticResult r;
    r.best = best_.plan;
    r.makespan = best_.makespan;
    r.generations = gen;
    r.evaluations = timer_.evaluations();
    r.skipped = skipped_;
    r.seconds = elapsed();
    r.seconds_to_best = history_.empty() ? 0.0 : history_.back().first;
    r.history = history_;
    r.status = best_.makespan <= opt_.lower_bound + 1e-9 ? SolveStatus::Optimal
               : stopped ? stop.status_if_stopped(SolveStatus::TimeLimit)
                         : SolveStatus::Feasible;
    return r;
  }

  void report(std::ostream& os, long gen) const {
    os << "memetic t=" << static_cast<int>(elapsed()) << "s child " << gen << "  best "
       << best_.makespan << " s";
    if (opt_.lower_bound > 0)
      os << "  bound " << opt_.lower_bound << "  gap "
         << 100.0 * (best_.makespan - opt_.lower_bound) / opt_.lower_bound << " %";
    os << "  "
       << static_cast<long>(static_cast<double>(timer_.evaluations()) / std::max(1e-9, elapsed()))
       << " timings/s\n";
  }

  const Member& tournament(const std::vector<Member>& pop) {
    const Member& x = pop[static_cast<std::size_t>(rng_.index(static_cast<int>(pop.size())))];
    const Member& y = pop[static_cast<std::size_t>(rng_.index(static_cast<int>(pop.size())))];
    return x.makespan <= y.makespan ? x : y;
  }

 private:
  ExactPlanTimer& timer_;
  const Instance& inst_;
  MemeticOptions opt_;
  Rng rng_;
  Member best_;
  std::uint64_t skipped_ = 0;
  std::vector<std::pair<double, double>> history_;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace

MemeticResult run_memetic(ExactPlanTimer& timer, const std::vector<Plan>& initial,
                          const MemeticOptions& options, const Termination& stop,
                          std::ostream* progress) {
  Memetic m(timer, options);
  return m.run(initial, stop, progress);
}

}  // namespace duet
