#include "solvers/seed/sync_ga.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <ostream>
#include <set>

#include "core/hash.hpp"
#include "core/rng.hpp"
#include "solvers/common/crossover.hpp"

namespace duet {
namespace {

struct Individual {
  SyncPlan plan;
  SyncEvaluation eval;
  double cost = 0.0;
  std::uint64_t hash = 0;
};

std::uint64_t hash_of(const SyncPlan& p) {
  Hasher h;
  for (const auto& s : p.steps) h.bytes(s.data(), s.size() * sizeof(int));
  return h.digest();
}

// Removes steps in which both arms idle: they last 0 s and only hide equal plans.
void normalize(SyncPlan& p) {
  std::size_t w = 0;
  for (std::size_t k = 0; k < p.steps[0].size(); ++k)
    if (p.steps[0][k] != kIdle || p.steps[1][k] != kIdle) {
      p.steps[0][w] = p.steps[0][k];
      p.steps[1][w] = p.steps[1][k];
      ++w;
    }
  p.steps[0].resize(w);
  p.steps[1].resize(w);
}

// Thrown inside the GA when an individual's construction is abandoned (its stop fired in the
// middle of an alignment); caught in Ga::run.
struct Abandoned {};

// The home entry (node 0) of an arm must stay its last non-idle step.
bool home_last(const std::vector<int>& s) {
  bool home = false;
  for (const int v : s) {
    if (home && v != kIdle) return false;
    if (v == 0) home = true;
  }
  return true;
}

class Ga {
 public:
  Ga(const SyncEvaluator& eval, const SyncGaOptions& opt)
      : eval_(eval), inst_(eval.instance()), opt_(opt), rng_(opt.seed) {
    for (int t = 0; t < inst_.num_tasks(); ++t) {
      const bool a = inst_.serves(0, t);
      const bool b = inst_.serves(1, t);
      (a && b ? shared_ : (a ? only_[0] : only_[1])).push_back(t);
    }
  }

  Individual make(SyncPlan p) {
    normalize(p);
    Individual ind;
    ind.plan = std::move(p);
    ind.eval = eval_.evaluate(ind.plan);
    ++evaluations_;
    ind.cost = cost(ind.eval);
    ind.hash = hash_of(ind.plan);
    return ind;
  }

  // A random construction: shared tasks split at a random x (with noise), each arm's tasks
  // ordered by nearest neighbour from its home with random tie-breaking noise.
  Individual random_individual() {
    Plan plan(kPaperArms);
    for (int a = 0; a < kPaperArms; ++a) plan.tasks[a] = only_[a];
    const double split = rng_.uniform(-250.0, 250.0);
    const double noise = rng_.uniform(0.0, 200.0);
    for (const int t : shared_)
      plan.tasks[inst_.tasks()[t].point.x() + rng_.uniform(-noise, noise) < split ? 0 : 1]
          .push_back(t);
    for (int a = 0; a < kPaperArms; ++a) plan.tasks[a] = nearest_neighbour(a, plan.tasks[a]);
    return educate(make(align(plan)));
  }

  // The optimal step layout, or Abandoned when the construction's stop fires first.
  SyncPlan align(const Plan& plan) {
    std::optional<SyncPlan> aligned = timed_align(plan);
    if (!aligned) throw Abandoned{};
    return std::move(*aligned);
  }
  // An alignment under the construction's stop, its duration kept (the longest one).
  std::optional<SyncPlan> timed_align(const Plan& plan) {
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<SyncPlan> aligned = eval_.align(plan, *halt_);
    if (aligned)
      longest_alignment_ =
          std::max(longest_alignment_,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return aligned;
  }

  std::vector<int> nearest_neighbour(int a, std::vector<int> tasks) {
    const ArmNodes& nodes = inst_.nodes(a);
    std::vector<int> out;
    int at = 0;
    const double jitter = rng_.uniform(0.0, 0.3);
    while (!tasks.empty()) {
      std::size_t best = 0;
      double best_t = 1e300;
      for (std::size_t i = 0; i < tasks.size(); ++i) {
        const double t = nodes.travel_time(at, nodes.node_of_task[tasks[i]]).value() *
                         (1.0 + jitter * rng_.uniform());
        if (t < best_t) {
          best_t = t;
          best = i;
        }
      }
      out.push_back(tasks[best]);
      at = nodes.node_of_task[tasks[best]];
      tasks.erase(tasks.begin() + static_cast<std::ptrdiff_t>(best));
    }
    return out;
  }

  Individual crossover(const Individual& x, const Individual& y) {
    return make(
        align(order_crossover(inst_, plan_of(inst_, x.plan), plan_of(inst_, y.plan), rng_)));
  }

  // Local search on the step layout: random moves, kept when the cost does not rise. When the
  // construction's stop fires it ends with the layout it has (a valid individual).
  Individual educate(Individual ind) {
    SyncPlan cur = ind.plan;
    double cur_cost = ind.cost;
    for (int it = 0; it < opt_.local_search_moves && cur.size() > 0; ++it) {
      if (halt_->should_stop()) return make(cur);
      SyncPlan cand = cur;
      if (!mutate(cand)) continue;
      const SyncEvaluation e = eval_.evaluate(cand);
      ++evaluations_;
      const double c = cost(e);
      if (c <= cur_cost) {
        normalize(cand);
        cur = std::move(cand);
        cur_cost = c;
      }
    }
    // Re-lay the idle steps of the improved sequences optimally (skipped when stopped).
    Individual out = make(cur);
    std::optional<SyncPlan> relaid = timed_align(plan_of(inst_, out.plan));
    if (!relaid) return out;
    Individual aligned = make(std::move(*relaid));
    return aligned.cost < out.cost ? aligned : out;
  }

  // With return_home, an arm that serves a task goes home once, after its last task, and an
  // arm that serves none has no home step (a hand-over can empty an arm or give a task to an
  // empty one).
  void fix_home(SyncPlan& p, int a) const {
    if (!inst_.return_home()) return;
    auto& s = p.steps[a];
    const bool serves = std::any_of(s.begin(), s.end(), [](int v) { return v > 0; });
    const bool home = std::find(s.begin(), s.end(), 0) != s.end();
    if (!serves && home) {
      std::replace(s.begin(), s.end(), 0, kIdle);
    } else if (serves && !home) {
      s.push_back(0);
      p.steps[1 - a].push_back(kIdle);
    }
  }

  bool mutate(SyncPlan& p) {
    const int m = p.size();
    const int a = rng_.index(kPaperArms);
    auto& s = p.steps[a];
    switch (rng_.index(5)) {
      case 0: {  // swap two steps of one arm (tasks or idle steps)
        const int i = rng_.index(m), j = rng_.index(m);
        if (i == j || s[i] == s[j]) return false;
        std::swap(s[i], s[j]);
        return home_last(s);
      }
      case 1: {  // relocate one step of an arm
        const int i = rng_.index(m), j = rng_.index(m);
        if (i == j) return false;
        const int v = s[i];
        s.erase(s.begin() + i);
        s.insert(s.begin() + j, v);
        return home_last(s);
      }
      case 2: {  // reverse a segment of one arm's steps
        int i = rng_.index(m), j = rng_.index(m);
        if (i > j) std::swap(i, j);
        if (j - i < 1) return false;
        std::reverse(s.begin() + i, s.begin() + j + 1);
        return home_last(s);
      }
      case 3: {  // hand a shared task to the other arm, into an idle step or a new step
        const int i = rng_.index(m);
        const int v = s[i];
        if (v == kIdle || v == 0) return false;
        const int t = inst_.nodes(a).task[v];
        const int w = inst_.nodes(1 - a).node_of_task[t];
        if (w < 0) return false;
        auto& o = p.steps[1 - a];
        s[i] = kIdle;
        const int j = rng_.index(m);
        if (o[j] == kIdle) {
          o[j] = w;
        } else {
          o.insert(o.begin() + j, w);
          s.insert(s.begin() + j, kIdle);
        }
        fix_home(p, 1 - a);
        fix_home(p, a);
        return home_last(o) && home_last(s);
      }
      default: {  // move an idle step of an arm elsewhere (or add one to both arms' layout)
        const int i = rng_.index(m);
        if (s[i] != kIdle) {
          // insert an idle step for this arm; the other arm gets its next move there
          const int j = rng_.index(m + 1);
          s.insert(s.begin() + j, kIdle);
          auto& o = p.steps[1 - a];
          const int k = rng_.index(m + 1);
          o.insert(o.begin() + k, kIdle);
          return home_last(s) && home_last(o);
        }
        const int j = rng_.index(m);
        s.erase(s.begin() + i);
        s.insert(s.begin() + j, kIdle);
        return home_last(s);
      }
    }
  }

  double cost(const SyncEvaluation& e) const {
    return e.makespan + opt_.conflict_penalty * e.conflicts;
  }

  void remember(const Individual& ind) {
    if (!ind.eval.feasible() || seen_.count(ind.hash)) return;
    if (static_cast<int>(archive_.size()) >= opt_.keep_best &&
        ind.eval.makespan >= archive_.rbegin()->first.first)
      return;
    seen_.insert(ind.hash);
    archive_.emplace(std::make_pair(ind.eval.makespan, ind.hash), ind.plan);
    if (static_cast<int>(archive_.size()) > opt_.keep_best)
      archive_.erase(std::prev(archive_.end()));
  }

  SyncGaResult run(const Termination& stop, const Termination& first_stop, std::ostream* progress) {
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    SyncGaResult res;
    std::vector<Individual> pop;
    bool stopped = false;
    // At least one individual even when `stop` has already fired (a loaded machine, a long
    // relation build): a run cut short still returns a plan, unless `first_stop` (a caller's
    // hard limit, a signal) ends even that one.
    halt_ = &first_stop;
    bool abandoned = false;
    try {
      pop.push_back(random_individual());
      remember(pop.back());
    } catch (const Abandoned&) {
      abandoned = stopped = true;
    }
    halt_ = &stop;
    for (int i = 1; i < opt_.population && !stopped && !(stopped = stop.should_stop()); ++i) {
      try {
        pop.push_back(random_individual());
      } catch (const Abandoned&) {
        stopped = true;
        break;
      }
      remember(pop.back());
    }
    auto by_cost = [](const Individual& x, const Individual& y) {
      return x.cost < y.cost || (x.cost == y.cost && x.hash < y.hash);
    };
    long gen = 0;
    for (; gen < opt_.generations && !stopped; ++gen) {
      std::vector<Individual> children;
      for (int c = 0; c < opt_.offspring; ++c) {
        if ((stopped = stop.should_stop())) break;
        try {
          if (rng_.chance(opt_.immigrant_share) || pop.size() < 2) {
            children.push_back(random_individual());
          } else {
            const Individual& x = tournament(pop);
            const Individual& y = tournament(pop);
            children.push_back(educate(crossover(x, y)));
          }
        } catch (const Abandoned&) {
          stopped = true;
          break;
        }
        remember(children.back());
      }
      // (mu + lambda) survival, duplicates removed.
      for (auto& ch : children) pop.push_back(std::move(ch));
      std::sort(pop.begin(), pop.end(), by_cost);
      std::vector<Individual> next;
      std::set<std::uint64_t> hashes;
      for (auto& ind : pop)
        if (static_cast<int>(next.size()) < opt_.population && hashes.insert(ind.hash).second)
          next.push_back(std::move(ind));
      pop = std::move(next);
      if (progress && (gen % 10 == 0 || gen + 1 == opt_.generations))
        *progress << "sync-ga gen " << gen << "  best " << pop.front().eval.makespan << " s"
                  << (pop.front().eval.feasible() ? "" : " (infeasible)") << "  archive "
                  << archive_.size() << "  "
                  << static_cast<long>(static_cast<double>(evaluations_) /
                                       std::max(1e-9, elapsed()))
                  << " evals/s\n";
    }
    res.generations = gen;
    res.evaluations = evaluations_;
    res.seconds = elapsed();
    res.longest_alignment = longest_alignment_;
    for (const auto& [key, plan] : archive_) {
      res.best.push_back(plan);
      res.makespans.push_back(key.first);
    }
    const SolveStatus ended = res.best.empty() ? SolveStatus::NotFound : SolveStatus::Feasible;
    res.status = abandoned ? first_stop.status_if_stopped(SolveStatus::TimeLimit)
                 : stopped ? stop.status_if_stopped(SolveStatus::TimeLimit)
                           : ended;
    return res;
  }

  const Individual& tournament(const std::vector<Individual>& pop) {
    const Individual& x = pop[static_cast<std::size_t>(rng_.index(static_cast<int>(pop.size())))];
    const Individual& y = pop[static_cast<std::size_t>(rng_.index(static_cast<int>(pop.size())))];
    return x.cost <= y.cost ? x : y;
  }

 private:
  const SyncEvaluator& eval_;
  const Instance& inst_;
  SyncGaOptions opt_;
  Rng rng_;
  std::vector<int> shared_;
  std::array<std::vector<int>, kPaperArms> only_;
  std::uint64_t evaluations_ = 0;
  std::map<std::pair<double, std::uint64_t>, SyncPlan> archive_;
  std::set<std::uint64_t> seen_;
  const Termination* halt_ = nullptr;  // the stop of the constructions under way
  double longest_alignment_ = 0.0;
};

}  // namespace

SyncGaResult run_sync_ga(const SyncEvaluator& eval, const SyncGaOptions& options,
                         const Termination& stop, std::ostream* progress,
                         const Termination& first_stop) {
  Ga ga(eval, options);
  return ga.run(stop, first_stop, progress);
}

}  // namespace duet
