#include "solvers/bounds/heuristic.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

#include "core/rng.hpp"
#include "solvers/bounds/tour_moves.hpp"

namespace duet {

namespace {

constexpr double kEps = 1e-9;
// Ruin: on average kMeanRemoved tasks, in strings of at most kMaxString consecutive tasks
// of a tour (SISR, Christiaens and Vanden Berghe 2020). The constants of this file were
// tuned on mTSPLib (eil51, berlin52, eil76, rat99 with 2, 3, 5 vehicles; README "Bounds").
constexpr double kMeanRemoved = 15.0;
constexpr int kMaxString = 10;
constexpr double kBlink = 0.01;  // recreate skips a position with this probability
// Simulated annealing from kStartTemperature to kEndTemperature (fractions of the first
// makespan), geometric over the iterations.
constexpr double kStartTemperature = 0.05;
constexpr double kEndTemperature = 0.0001;
constexpr std::size_t kNeighbours = 40;  // nearest nodes kept per node (ruin and tour moves)

// The mutable search representation: tours and their times.
struct State {
  std::vector<std::vector<int>> routes;
  std::vector<double> times;

  [[nodiscard]] double makespan() const {
    return times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
  }
  [[nodiscard]] double total() const { return std::accumulate(times.begin(), times.end(), 0.0); }
};

// Best so far: the smaller makespan, then the smaller total time.
bool improves(const State& a, const State& best) {
  const double ma = a.makespan(), mb = best.makespan();
  if (ma < mb - kEps * std::max(1.0, mb)) return true;
  if (ma > mb + kEps * std::max(1.0, mb)) return false;
  return a.total() < best.total() - kEps * std::max(1.0, mb);
}

class Search {
 public:
  Search(const RoutingProblem& p, const Termination& stop)
      : p_(p), stop_(stop), K_(p.num_vehicles()), n_(p.num_tasks()), moves_(p, kNeighbours) {}

  [[nodiscard]] bool stopped() {
    if (!stopped_ && stop_.should_stop()) stopped_ = true;
    return stopped_;
  }

  // Route times recomputed from scratch (the moves' deltas are not trusted to accumulate).
  void retime(State& s, int k) const {
    s.times[static_cast<std::size_t>(k)] =
        vehicle_time(p_, k, s.routes[static_cast<std::size_t>(k)]);
  }

  // Min-max best insertion of the tasks in random order.
  State construct(Rng& rng) {
    State s;
    s.routes.assign(static_cast<std::size_t>(K_), {});
    s.times.assign(static_cast<std::size_t>(K_), 0.0);
    std::vector<int> order(static_cast<std::size_t>(n_));
    std::iota(order.begin(), order.end(), 0);
    rng.shuffle(order.begin(), order.end());
    recreate(s, order, rng, 0.0);
    for (int k = 0; k < K_; ++k) improve_route(s, k);
    return s;
  }

  // Inserts each task at the (vehicle, position) of least makespan increase; ties go to the
  // shorter detour (the makespan does not change when a tour other than the longest grows). Blinks
  // skip positions at random. Once the stop fires, a task goes to the end of the eligible vehicle
  // with the least time (O(K)), so the tours stay valid.
  void recreate(State& s, const std::vector<int>& tasks, Rng& rng, double blink) {
    for (int t : tasks) {
      if (stopped()) {
        int bk = -1;
        for (int k = 0; k < K_; ++k)
          if (p_.eligible(k, t) && (bk < 0 || s.times[static_cast<std::size_t>(k)] <
                                                  s.times[static_cast<std::size_t>(bk)]))
            bk = k;
        s.routes[static_cast<std::size_t>(bk)].push_back(t);
        retime(s, bk);
        continue;
      }
      // The largest and second-largest times: the makespan without vehicle k in O(1).
      int top = 0;
      for (int k = 1; k < K_; ++k)
        if (s.times[static_cast<std::size_t>(k)] > s.times[static_cast<std::size_t>(top)]) top = k;
      double second = 0.0;
      for (int k = 0; k < K_; ++k)
        if (k != top) second = std::max(second, s.times[static_cast<std::size_t>(k)]);
      const double max_time = s.times[static_cast<std::size_t>(top)];
      double best_cost = std::numeric_limits<double>::infinity(), best_delta = best_cost;
      int bk = -1, bpos = 0;
      for (int k = 0; k < K_; ++k) {
        if (!p_.eligible(k, t)) continue;
        const auto& r = s.routes[static_cast<std::size_t>(k)];
        const double others = k == top ? second : max_time;
        const double tk = s.times[static_cast<std::size_t>(k)];
        const int m = static_cast<int>(r.size());
        for (int pos = 0; pos <= m; ++pos) {
          if (blink > 0.0 && rng.chance(blink)) continue;
          const double delta = moves_.insertion_delta(k, r, pos, t);
          const double cost = std::max(others, tk + delta) - max_time;
          if (cost < best_cost - kEps || (cost <= best_cost + kEps && delta < best_delta)) {
            best_cost = cost;
            best_delta = delta;
            bk = k;
            bpos = pos;
          }
        }
      }
      if (bk < 0) {  // every position blinked: the first eligible vehicle's end
        for (int k = 0; k < K_ && bk < 0; ++k)
          if (p_.eligible(k, t)) bk = k;
        bpos = static_cast<int>(s.routes[static_cast<std::size_t>(bk)].size());
      }
      auto& r = s.routes[static_cast<std::size_t>(bk)];
      r.insert(r.begin() + bpos, t);
      retime(s, bk);
    }
  }

  // SISR's recreate orders: random, farthest from the depot first, or nearest first.
  void order_for_recreate(std::vector<int>& tasks, Rng& rng) const {
    rng.shuffle(tasks.begin(), tasks.end());
    const double u = rng.uniform();
    if (u < 0.5) return;
    auto depot_distance = [&](int t) {
      double dist = std::numeric_limits<double>::infinity();
      for (int k = 0; k < K_; ++k) dist = std::min(dist, p_.travel(k, 0, t + 1));
      return dist;
    };
    const bool far_first = u < 0.85;
    std::stable_sort(tasks.begin(), tasks.end(), [&](int a, int b) {
      return far_first ? depot_distance(a) > depot_distance(b)
                       : depot_distance(a) < depot_distance(b);
    });
  }

  // SISR string removal around a random seed task (half the time one of the longest
  // tour's), touching at most a few tours; returns the removed tasks and marks the tours.
  std::vector<int> ruin(State& s, Rng& rng, std::vector<char>& touched) {
    std::vector<int> removed;
    if (n_ == 0) return removed;
    double mean_len = static_cast<double>(n_) / static_cast<double>(K_);
    const double max_string = std::min(static_cast<double>(kMaxString), mean_len);
    const double max_strings = std::max(1.0, 4.0 * kMeanRemoved / (1.0 + max_string) - 1.0);
    const int strings = 1 + rng.index(static_cast<int>(std::floor(max_strings)));

    // Where each task is: tour and position.
    std::vector<int> route_of(static_cast<std::size_t>(n_), -1);
    for (int k = 0; k < K_; ++k)
      for (int t : s.routes[static_cast<std::size_t>(k)]) route_of[static_cast<std::size_t>(t)] = k;
    int seed = rng.index(n_);
    if (rng.chance(0.5)) {
      int top = 0;
      for (int k = 1; k < K_; ++k)
        if (s.times[static_cast<std::size_t>(k)] > s.times[static_cast<std::size_t>(top)]) top = k;
      const auto& r = s.routes[static_cast<std::size_t>(top)];
      if (!r.empty()) seed = r[static_cast<std::size_t>(rng.index(static_cast<int>(r.size())))];
    }
    std::vector<char> out(static_cast<std::size_t>(n_), 0);
    int ruined = 0;
    auto visit = [&](int c) {
      const int k = route_of[static_cast<std::size_t>(c)];
      if (out[static_cast<std::size_t>(c)] || touched[static_cast<std::size_t>(k)]) return;
      auto& r = s.routes[static_cast<std::size_t>(k)];
      const int m = static_cast<int>(r.size());
      const int len = 1 + rng.index(std::max(1, static_cast<int>(std::min<double>(m, max_string))));
      const int at = static_cast<int>(std::find(r.begin(), r.end(), c) - r.begin());
      // A string of `len` consecutive tasks containing c, at a random offset.
      const int lo = std::max(0, std::min(at - rng.index(len), m - len));
      for (int i = lo; i < lo + len; ++i) {
        removed.push_back(r[static_cast<std::size_t>(i)]);
        out[static_cast<std::size_t>(r[static_cast<std::size_t>(i)])] = 1;
      }
      r.erase(r.begin() + lo, r.begin() + lo + len);
      touched[static_cast<std::size_t>(k)] = 1;
      ++ruined;
    };
    visit(seed);
    for (int c : moves_.task_neighbours(seed)) {
      if (ruined >= strings) break;
      visit(c);
    }
    for (int k = 0; k < K_; ++k)
      if (touched[static_cast<std::size_t>(k)]) retime(s, k);
    return removed;
  }

  // The tour moves (2-opt and or-opt on candidate lists) on tour k until none improves.
  void improve_route(State& s, int k) {
    auto& r = s.routes[static_cast<std::size_t>(k)];
    for (int pass = 0; pass < 1000 && !stopped(); ++pass)
      if (!moves_.two_opt(k, r) && !moves_.or_opt(k, r)) break;
    retime(s, k);
  }

  // The slower full neighbourhoods between tours, for the best plan: relocate, exchange and
  // 2-opt* by the leximax of the vehicle times, each applied while it improves.
  void polish(State& s) {
    for (int round = 0; round < 100 && !stopped(); ++round) {
      bool any = false;
      for (int k = 0; k < K_; ++k) improve_route(s, k);
      while (!stopped() && moves_.best_between_tours(s.routes, s.times)) any = true;
      if (!any) break;
    }
  }

  [[nodiscard]] int num_vehicles() const { return K_; }

 private:
  const RoutingProblem& p_;
  const Termination& stop_;
  bool stopped_ = false;  // the stop fired (it stays fired: a deadline or an interrupt)
  int K_ = 0, n_ = 0;
  TourMoves moves_;
};

// The best distinct states seen, best first (at most `size`): a state enters when it beats the
// worst kept one and is not kept already.
class ElitePool {
 public:
  explicit ElitePool(int size) : size_(static_cast<std::size_t>(std::max(0, size))) {}

  void offer(const State& s) {
    if (size_ == 0) return;
    if (kept_.size() == size_ && !improves(s, kept_.back())) return;
    for (const State& k : kept_)
      if (k.routes == s.routes) return;
    auto at =
        std::find_if(kept_.begin(), kept_.end(), [&](const State& k) { return improves(s, k); });
    kept_.insert(at, s);
    if (kept_.size() > size_) kept_.pop_back();
  }

  [[nodiscard]] std::vector<RoutingSolution> solutions() const {
    std::vector<RoutingSolution> out;
    for (const State& k : kept_) out.push_back({k.routes});
    return out;
  }

 private:
  std::size_t size_;
  std::vector<State> kept_;
};

}  // namespace

HeuristicResult solve_heuristic(const RoutingProblem& p, const HeuristicOptions& options,
                                const Termination& stop) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  Rng rng(options.seed);
  Search search(p, stop);
  State current = search.construct(rng);
  search.polish(current);
  State best = current;
  State candidate = current;
  ElitePool elite(options.elite);
  elite.offer(current);
  const double start_makespan = std::max(best.makespan(), kEps);
  const double t0 = kStartTemperature * start_makespan;
  const double t1 = kEndTemperature * start_makespan;
  const int K = search.num_vehicles();
  std::vector<char> touched(static_cast<std::size_t>(K), 0);

  HeuristicResult result;
  result.seconds_to_best = elapsed();
  long it = 0;
  // A makespan at a proven lower bound cannot be improved on.
  auto at_target = [&] { return best.makespan() <= options.target * (1 + 1e-12); };
  for (; it < options.iterations && !at_target(); ++it) {
    if (search.stopped()) break;
    const double frac = static_cast<double>(it) / static_cast<double>(options.iterations);
    const double temperature = t0 * std::pow(t1 / t0, frac);
    for (int k = 0; k < K; ++k)
      candidate.routes[static_cast<std::size_t>(k)] = current.routes[static_cast<std::size_t>(k)];
    candidate.times = current.times;
    std::fill(touched.begin(), touched.end(), 0);
    std::vector<int> removed = search.ruin(candidate, rng, touched);
    search.order_for_recreate(removed, rng);
    search.recreate(candidate, removed, rng, kBlink);
    // The tour moves on every tour, then the moves between tours (polish starts with the
    // former): three times the cost of an iteration without them, but better per second on
    // mTSPLib and on paper102's relaxation than more iterations.
    search.polish(candidate);
    // Accept below the current cost plus a random threshold (simulated annealing).
    const double threshold = -temperature * std::log(std::max(rng.uniform(), 1e-300));
    if (candidate.makespan() < current.makespan() + threshold) {
      std::swap(current, candidate);
      elite.offer(current);
    }
    if (improves(current, best)) {
      best = current;
      result.seconds_to_best = elapsed();
    }
  }
  if (search.stopped()) result.status = stop.status_if_stopped(SolveStatus::TimeLimit);
  result.iterations = it;
  result.solution.tours = best.routes;
  result.elite = elite.solutions();
  result.evaluation = evaluate(p, result.solution);
  return result;
}

}  // namespace duet
