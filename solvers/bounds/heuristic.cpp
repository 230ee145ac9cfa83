#include "solvers/bounds/heuristic.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>
#include <vector>

#include "model/rng.hpp"

namespace duet {

namespace {

constexpr double kEps = 1e-9;

// Leximax: the vehicle times sorted in decreasing order, compared lexicographically, so
// that with the makespan tied a move that shortens the next-longest tour still counts.
struct Objective {
  double makespan = 0.0;
  std::vector<double> sorted;
};
bool better(const Objective& a, const Objective& b) {
  for (std::size_t i = 0; i < a.sorted.size() && i < b.sorted.size(); ++i) {
    if (a.sorted[i] < b.sorted[i] - kEps) return true;
    if (a.sorted[i] > b.sorted[i] + kEps) return false;
  }
  return false;
}
Objective make_objective(std::vector<double> times) {
  std::sort(times.begin(), times.end(), std::greater<>());
  Objective o;
  o.makespan = times.empty() ? 0.0 : times.front();
  o.sorted = std::move(times);
  return o;
}

class Search {
 public:
  Search(const RoutingProblem& p, const Termination& stop) : p_(p), stop_(stop) {
    K_ = p.num_vehicles();
    n_ = p.num_tasks();
    routes_.assign(static_cast<std::size_t>(K_), {});
    times_.assign(static_cast<std::size_t>(K_), 0.0);
  }

  double d(int k, int a, int b) const { return p_.travel(k, a, b); }
  // Node of position i in route r of vehicle k, with the depot at -1 and size().
  static int node_at(const std::vector<int>& r, int i) {
    return (i < 0 || i >= static_cast<int>(r.size())) ? 0 : r[static_cast<std::size_t>(i)] + 1;
  }

  Objective objective() const { return make_objective(times_); }
  // Objective if the times of vehicles a and b (b may be -1) were replaced.
  Objective objective_with(int a, double ta, int b, double tb) const {
    std::vector<double> t = times_;
    t[static_cast<std::size_t>(a)] = ta;
    if (b >= 0) t[static_cast<std::size_t>(b)] = tb;
    return make_objective(std::move(t));
  }
  void recompute(int k) {
    times_[static_cast<std::size_t>(k)] = vehicle_time(p_, k, routes_[static_cast<std::size_t>(k)]);
  }

  // Best (vehicle, position) to insert task t by the resulting objective.
  void insert_best(int t) {
    Objective best;
    int bk = -1, bpos = 0;
    for (int k = 0; k < K_; ++k) {
      if (!p_.eligible(k, t)) continue;
      const auto& r = routes_[static_cast<std::size_t>(k)];
      for (int pos = 0; pos <= static_cast<int>(r.size()); ++pos) {
        const int a = node_at(r, pos - 1), b = node_at(r, pos);
        const double delta = d(k, a, t + 1) + d(k, t + 1, b) - d(k, a, b) + p_.work(t);
        const Objective o = objective_with(k, times_[static_cast<std::size_t>(k)] + delta, -1, 0);
        if (bk < 0 || better(o, best)) {
          best = o;
          bk = k;
          bpos = pos;
        }
      }
    }
    auto& r = routes_[static_cast<std::size_t>(bk)];
    r.insert(r.begin() + bpos, t);
    recompute(bk);
  }

  // Cheapest valid placement of task t: the end of the eligible vehicle with the least time
  // so far (O(K)), for the tasks still out when the stop fires during a construction.
  void insert_cheap(int t) {
    int bk = -1;
    for (int k = 0; k < K_; ++k)
      if (p_.eligible(k, t) &&
          (bk < 0 || times_[static_cast<std::size_t>(k)] < times_[static_cast<std::size_t>(bk)]))
        bk = k;
    routes_[static_cast<std::size_t>(bk)].push_back(t);
    recompute(bk);
  }

  // Best insertion of each task in turn (O(n K) each); once `stop` fires the rest are placed
  // by insert_cheap, so that the tours stay a valid solution however early the stop comes.
  void insert_all(const std::vector<int>& tasks) {
    for (int t : tasks) {
      if (!stopped_ && stop_.should_stop()) stopped_ = true;
      if (stopped_)
        insert_cheap(t);
      else
        insert_best(t);
    }
  }
  [[nodiscard]] bool stopped() {
    if (!stopped_ && stop_.should_stop()) stopped_ = true;
    return stopped_;
  }

  // 2-opt and or-opt inside vehicle k's tour until no move shortens it (or the stop fires:
  // each scan is O(m^2), and a long tour takes many).
  bool improve_tour(int k) {
    auto& r = routes_[static_cast<std::size_t>(k)];
    bool any = false;
    bool improved = true;
    while (improved) {
      improved = false;
      const int m = static_cast<int>(r.size());
      // 2-opt: reverse r[i..j].
      for (int i = 0; i < m && !improved; ++i) {
        if (stopped()) return any;
        for (int j = i + 1; j < m && !improved; ++j) {
          const int a = node_at(r, i - 1), b = node_at(r, i), c = node_at(r, j),
                    e = node_at(r, j + 1);
          const double delta = d(k, a, c) + d(k, b, e) - d(k, a, b) - d(k, c, e);
          if (delta < -kEps) {
            std::reverse(r.begin() + i, r.begin() + j + 1);
            improved = true;
          }
        }
      }
      // or-opt: move r[i..i+len-1] elsewhere, possibly reversed.
      for (int len = 1; len <= 3 && !improved; ++len) {
        for (int i = 0; i + len <= m && !improved; ++i) {
          if (stopped()) return any;
          const int a = node_at(r, i - 1), f = node_at(r, i), l = node_at(r, i + len - 1),
                    b = node_at(r, i + len);
          const double removed = d(k, a, b) - d(k, a, f) - d(k, l, b);
          std::vector<int> rest;
          rest.reserve(static_cast<std::size_t>(m - len));
          for (int q = 0; q < m; ++q)
            if (q < i || q >= i + len) rest.push_back(r[static_cast<std::size_t>(q)]);
          for (int j = 0; j <= m - len && !improved; ++j) {
            if (j == i) continue;  // same place
            const int u = node_at(rest, j - 1), v = node_at(rest, j);
            const double fwd = d(k, u, f) + d(k, l, v) - d(k, u, v);
            const double rev = d(k, u, l) + d(k, f, v) - d(k, u, v);
            if (removed + std::min(fwd, rev) < -kEps) {
              std::vector<int> seg(r.begin() + i, r.begin() + i + len);
              if (rev < fwd) std::reverse(seg.begin(), seg.end());
              rest.insert(rest.begin() + j, seg.begin(), seg.end());
              r = std::move(rest);
              improved = true;
            }
          }
        }
      }
      if (improved) {
        const double before = times_[static_cast<std::size_t>(k)];
        recompute(k);
        if (times_[static_cast<std::size_t>(k)] < before - kEps)
          any = true;
        else
          break;  // numerical noise only: stop
      }
    }
    return any;
  }

  // Best relocation of one task to another vehicle; applied if it improves the objective.
  bool relocate() {
    Objective best = objective();
    int bt_from = -1, bi = 0, bto = 0, bj = 0;
    for (int a = 0; a < K_; ++a) {
      const auto& ra = routes_[static_cast<std::size_t>(a)];
      for (int i = 0; i < static_cast<int>(ra.size()); ++i) {
        if (stopped()) return false;
        const int t = ra[static_cast<std::size_t>(i)];
        const int pa = node_at(ra, i - 1), na = node_at(ra, i + 1);
        const double ta = times_[static_cast<std::size_t>(a)] + d(a, pa, na) - d(a, pa, t + 1) -
                          d(a, t + 1, na) - p_.work(t);
        for (int b = 0; b < K_; ++b) {
          if (b == a || !p_.eligible(b, t)) continue;
          const auto& rb = routes_[static_cast<std::size_t>(b)];
          for (int j = 0; j <= static_cast<int>(rb.size()); ++j) {
            const int u = node_at(rb, j - 1), v = node_at(rb, j);
            const double tb = times_[static_cast<std::size_t>(b)] + d(b, u, t + 1) +
                              d(b, t + 1, v) - d(b, u, v) + p_.work(t);
            const Objective o = objective_with(a, ta, b, tb);
            if (better(o, best)) {
              best = o;
              bt_from = a;
              bi = i;
              bto = b;
              bj = j;
            }
          }
        }
      }
    }
    if (bt_from < 0) return false;
    auto& ra = routes_[static_cast<std::size_t>(bt_from)];
    const int t = ra[static_cast<std::size_t>(bi)];
    ra.erase(ra.begin() + bi);
    auto& rb = routes_[static_cast<std::size_t>(bto)];
    rb.insert(rb.begin() + bj, t);
    recompute(bt_from);
    recompute(bto);
    return true;
  }

  // Best exchange of two tasks between vehicles (each takes the other's place).
  bool exchange() {
    Objective best = objective();
    int ba = -1, bi = 0, bb = 0, bj = 0;
    for (int a = 0; a < K_; ++a) {
      const auto& ra = routes_[static_cast<std::size_t>(a)];
      for (int b = a + 1; b < K_; ++b) {
        const auto& rb = routes_[static_cast<std::size_t>(b)];
        for (int i = 0; i < static_cast<int>(ra.size()); ++i) {
          if (stopped()) return false;
          const int t = ra[static_cast<std::size_t>(i)];
          if (!p_.eligible(b, t)) continue;
          const int pa = node_at(ra, i - 1), na = node_at(ra, i + 1);
          const double base_a =
              times_[static_cast<std::size_t>(a)] - d(a, pa, t + 1) - d(a, t + 1, na) - p_.work(t);
          for (int j = 0; j < static_cast<int>(rb.size()); ++j) {
            const int u = rb[static_cast<std::size_t>(j)];
            if (!p_.eligible(a, u)) continue;
            const int pb = node_at(rb, j - 1), nb = node_at(rb, j + 1);
            const double ta = base_a + d(a, pa, u + 1) + d(a, u + 1, na) + p_.work(u);
            const double tb = times_[static_cast<std::size_t>(b)] - d(b, pb, u + 1) -
                              d(b, u + 1, nb) - p_.work(u) + d(b, pb, t + 1) + d(b, t + 1, nb) +
                              p_.work(t);
            const Objective o = objective_with(a, ta, b, tb);
            if (better(o, best)) {
              best = o;
              ba = a;
              bi = i;
              bb = b;
              bj = j;
            }
          }
        }
      }
    }
    if (ba < 0) return false;
    std::swap(routes_[static_cast<std::size_t>(ba)][static_cast<std::size_t>(bi)],
              routes_[static_cast<std::size_t>(bb)][static_cast<std::size_t>(bj)]);
    recompute(ba);
    recompute(bb);
    return true;
  }

  // 2-opt* between vehicles: a keeps its head a[0..i) and takes b's tail b[j..), and vice
  // versa; tails are costed with the receiving vehicle's matrix.
  bool tail_exchange() {
    Objective best = objective();
    int ba = -1, bb = 0, bi = 0, bj = 0;
    for (int a = 0; a < K_; ++a) {
      for (int b = a + 1; b < K_; ++b) {
        const auto& ra = routes_[static_cast<std::size_t>(a)];
        const auto& rb = routes_[static_cast<std::size_t>(b)];
        const auto ha = heads(a, ra), hb = heads(b, rb);
        const auto ta_own = tails(b, ra), tb_own = tails(a, rb);  // tail of ra driven by b, ...
        const auto ea = tail_eligible(b, ra), eb = tail_eligible(a, rb);
        const int ma = static_cast<int>(ra.size()), mb = static_cast<int>(rb.size());
        for (int i = 0; i <= ma; ++i) {
          if (stopped()) return false;
          if (!ea[static_cast<std::size_t>(i)]) continue;
          for (int j = 0; j <= mb; ++j) {
            if (!eb[static_cast<std::size_t>(j)] || (i == ma && j == mb)) continue;
            const double na = ha[static_cast<std::size_t>(i)] +
                              link(a, node_at(ra, i - 1), node_at(rb, j)) +
                              tb_own[static_cast<std::size_t>(j)];
            const double nb = hb[static_cast<std::size_t>(j)] +
                              link(b, node_at(rb, j - 1), node_at(ra, i)) +
                              ta_own[static_cast<std::size_t>(i)];
            const Objective o = objective_with(a, na, b, nb);
            if (better(o, best)) {
              best = o;
              ba = a;
              bb = b;
              bi = i;
              bj = j;
            }
          }
        }
      }
    }
    if (ba < 0) return false;
    auto& ra = routes_[static_cast<std::size_t>(ba)];
    auto& rb = routes_[static_cast<std::size_t>(bb)];
    std::vector<int> na(ra.begin(), ra.begin() + bi), nb(rb.begin(), rb.begin() + bj);
    na.insert(na.end(), rb.begin() + bj, rb.end());
    nb.insert(nb.end(), ra.begin() + bi, ra.end());
    ra = std::move(na);
    rb = std::move(nb);
    recompute(ba);
    recompute(bb);
    return true;
  }
  // Edge cost for vehicle k, 0 for the depot-to-depot "edge" of an empty tour.
  double link(int k, int u, int v) const { return (u == 0 && v == 0) ? 0.0 : d(k, u, v); }
  // heads[i]: time of r[0..i) from the depot, with work, ending at r[i-1].
  std::vector<double> heads(int k, const std::vector<int>& r) const {
    std::vector<double> h(r.size() + 1, 0.0);
    for (std::size_t i = 0; i < r.size(); ++i)
      h[i + 1] = h[i] + d(k, node_at(r, static_cast<int>(i) - 1), r[i] + 1) + p_.work(r[i]);
    return h;
  }
  // tails[i]: time of r[i..) driven by vehicle k from r[i] back to the depot, with work.
  std::vector<double> tails(int k, const std::vector<int>& r) const {
    std::vector<double> t(r.size() + 1, 0.0);
    for (std::size_t i = r.size(); i-- > 0;)
      t[i] = t[i + 1] + d(k, r[i] + 1, node_at(r, static_cast<int>(i) + 1)) + p_.work(r[i]);
    return t;
  }
  std::vector<char> tail_eligible(int k, const std::vector<int>& r) const {
    std::vector<char> e(r.size() + 1, 1);
    for (std::size_t i = r.size(); i-- > 0;) e[i] = e[i + 1] && p_.eligible(k, r[i]);
    return e;
  }

  void local_search() {
    bool improved = true;
    while (improved && !stopped()) {
      improved = false;
      for (int k = 0; k < K_; ++k) improve_tour(k);
      if (relocate())
        improved = true;
      else if (exchange())
        improved = true;
    }
  }

  // Removes q tasks (random ones, or the ones closest to a random task) and reinserts them.
  void ruin_and_recreate(Rng& rng) {
    if (n_ == 0) return;
    // Mostly small ruins, now and then a large one.
    const int span = rng.chance(0.1) ? std::max(1, n_ / 3) : std::max(1, n_ / 6);
    const int q = std::min(n_, 2 + rng.index(span));
    std::vector<int> removed;
    if (rng.chance(0.5)) {
      std::vector<int> all(static_cast<std::size_t>(n_));
      std::iota(all.begin(), all.end(), 0);
      rng.shuffle(all.begin(), all.end());
      removed.assign(all.begin(), all.begin() + q);
    } else {
      const int seed = rng.index(n_);
      std::vector<std::pair<double, int>> near;
      for (int t = 0; t < n_; ++t) {
        double dist = std::numeric_limits<double>::infinity();
        for (int k = 0; k < K_; ++k) dist = std::min(dist, d(k, seed + 1, t + 1));
        near.push_back({t == seed ? -1.0 : dist, t});
      }
      std::sort(near.begin(), near.end());
      for (int i = 0; i < q; ++i) removed.push_back(near[static_cast<std::size_t>(i)].second);
    }
    std::vector<char> out(static_cast<std::size_t>(n_), 0);
    for (int t : removed) out[static_cast<std::size_t>(t)] = 1;
    for (int k = 0; k < K_; ++k) {
      auto& r = routes_[static_cast<std::size_t>(k)];
      r.erase(std::remove_if(r.begin(), r.end(),
                             [&](int t) { return out[static_cast<std::size_t>(t)] != 0; }),
              r.end());
      recompute(k);
    }
    rng.shuffle(removed.begin(), removed.end());
    insert_all(removed);
  }

  const RoutingProblem& p_;
  const Termination& stop_;
  bool stopped_ = false;  // the stop fired (it stays fired: a deadline or an interrupt)
  int K_ = 0, n_ = 0;
  std::vector<std::vector<int>> routes_;
  std::vector<double> times_;
};

}  // namespace

HeuristicResult solve_heuristic(const RoutingProblem& p, const HeuristicOptions& options,
                                const Termination& stop) {
  Rng rng(options.seed);
  Search s(p, stop);
  std::vector<int> order(static_cast<std::size_t>(p.num_tasks()));
  std::iota(order.begin(), order.end(), 0);
  rng.shuffle(order.begin(), order.end());
  s.insert_all(order);
  s.local_search();

  auto best_routes = s.routes_;
  auto best_times = s.times_;
  Objective best = s.objective();
  Objective current = best;
  auto cur_routes = s.routes_;
  auto cur_times = s.times_;
  HeuristicResult result;
  long it = 0;
  long since_best = 0;
  for (; it < options.iterations; ++it) {
    if (stop.should_stop()) {
      result.status = stop.status_if_stopped(SolveStatus::TimeLimit);
      break;
    }
    s.ruin_and_recreate(rng);
    s.local_search();
    const Objective o = s.objective();
    // Threshold acceptance, the threshold shrinking to 0 over the run.
    const double frac = 1.0 - static_cast<double>(it) / static_cast<double>(options.iterations);
    const double threshold = 0.01 * frac * best.makespan;
    if (better(o, best)) {
      best = o;
      best_routes = s.routes_;
      best_times = s.times_;
      since_best = 0;
    } else {
      ++since_best;
    }
    if (better(o, current) || o.makespan < best.makespan + threshold) {
      current = o;
      cur_routes = s.routes_;
      cur_times = s.times_;
    } else {
      s.routes_ = cur_routes;
      s.times_ = cur_times;
    }
    if (since_best > 0 && since_best % 300 == 0) {  // restart from the best
      s.routes_ = best_routes;
      s.times_ = best_times;
      current = best;
      cur_routes = best_routes;
      cur_times = best_times;
    }
  }
  if (s.stopped()) result.status = stop.status_if_stopped(SolveStatus::TimeLimit);
  result.iterations = it;
  result.solution.tours = best_routes;
  result.evaluation = evaluate(p, result.solution);
  return result;
}

}  // namespace duet
