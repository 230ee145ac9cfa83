#include "solvers/bounds/tour_moves.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <numeric>

namespace duet {

TourMoves::TourMoves(const RoutingProblem& p, std::size_t neighbours) : p_(p) {
  const int n = p.num_tasks(), K = p.num_vehicles();
  node_neighbours_.resize(static_cast<std::size_t>(n + 1));
  task_neighbours_.resize(static_cast<std::size_t>(n));
  std::vector<std::pair<double, int>> row;
  for (int a = 0; a <= n; ++a) {
    row.clear();
    for (int b = 0; b <= n; ++b) {
      if (b == a) continue;
      double dist = std::numeric_limits<double>::infinity();
      for (int k = 0; k < K; ++k) dist = std::min(dist, p.travel(k, a, b));
      row.push_back({dist, b});
    }
    const std::size_t keep = std::min(neighbours, row.size());
    std::partial_sort(row.begin(), row.begin() + static_cast<std::ptrdiff_t>(keep), row.end());
    auto& list = node_neighbours_[static_cast<std::size_t>(a)];
    for (std::size_t i = 0; i < keep; ++i) list.push_back(row[i].second);
    if (a == 0) continue;
    auto& tasks = task_neighbours_[static_cast<std::size_t>(a - 1)];
    for (int b : list)
      if (b != 0) tasks.push_back(b - 1);
  }
  pos_.assign(static_cast<std::size_t>(n + 1), -1);
  stamp_.assign(static_cast<std::size_t>(n + 1), 0);
}

double TourMoves::insertion_delta(int k, const std::vector<int>& r, int pos, int t) const {
  const int a = node(r, pos - 1), b = node(r, pos);
  return d(k, a, t + 1) + d(k, t + 1, b) - link(k, a, b) + p_.work(t);
}

void TourMoves::index_route(const std::vector<int>& r) {
  if (++stamp_now_ == 0) {  // wrapped: clear the stamps once
    std::fill(stamp_.begin(), stamp_.end(), 0);
    stamp_now_ = 1;
  }
  for (std::size_t i = 0; i < r.size(); ++i) {
    pos_[static_cast<std::size_t>(r[i] + 1)] = static_cast<int>(i);
    stamp_[static_cast<std::size_t>(r[i] + 1)] = stamp_now_;
  }
}

bool TourMoves::two_opt(int k, std::vector<int>& r) {
  const int m = static_cast<int>(r.size());
  if (m < 3) return false;
  index_route(r);
  const double eps = 1e-10 * (1.0 + d(k, 0, r[0] + 1));
  bool improved = false;
  auto reverse = [&](int from, int to) {  // r[from..to], positions re-indexed
    std::reverse(r.begin() + from, r.begin() + to + 1);
    for (int q = from; q <= to; ++q)
      pos_[static_cast<std::size_t>(r[static_cast<std::size_t>(q)] + 1)] = q;
    improved = true;
  };
  for (int i = -1; i <= m; ++i) {
    const int a = node(r, i);
    for (int c : near(a)) {
      if (!in_route(c)) continue;
      const int j = pos_[static_cast<std::size_t>(c)];
      if (j > i + 1 && i < m) {
        // ... a b ... c e ...  ->  ... a c ... b e ...: new edge a-c
        const int b = node(r, i + 1), e = node(r, j + 1);
        if (d(k, a, c) + d(k, b, e) - d(k, a, b) - d(k, c, e) < -eps) {
          reverse(i + 1, j);
          break;
        }
      } else if (j < i - 1 && i >= 0) {
        // ... e c ... b a ...  ->  ... e b ... c a ...: new edge c-a
        const int b = node(r, i - 1), e = node(r, j - 1);
        if (d(k, c, a) + d(k, e, b) - d(k, e, c) - d(k, b, a) < -eps) {
          reverse(j, i - 1);
          break;
        }
      }
    }
  }
  return improved;
}

bool TourMoves::or_opt(int k, std::vector<int>& r) {
  const int m = static_cast<int>(r.size());
  if (m < 2) return false;
  const double eps = 1e-10 * (1.0 + d(k, 0, r[0] + 1));
  bool improved = false;
  index_route(r);
  for (int len = 1; len <= 3; ++len) {
    for (int i = 0; i + len <= m && len < m; ++i) {
      const int f = node(r, i), l = node(r, i + len - 1);
      const int pv = node(r, i - 1), nx = node(r, i + len);
      const double gain = d(k, pv, f) + d(k, l, nx) - link(k, pv, nx);
      // Target edges (node(q), node(q+1)) next to a neighbour of f or l, outside the segment.
      double best = -eps;
      int best_q = -2;
      bool best_rev = false;
      auto consider = [&](int q) {
        if (q < -1 || q >= m || (q >= i - 1 && q <= i + len - 1)) return;
        const int u = node(r, q), v = node(r, q + 1);
        const double base = link(k, u, v);
        const double fwd = d(k, u, f) + d(k, l, v) - base - gain;
        const double rev = d(k, u, l) + d(k, f, v) - base - gain;
        if (fwd < best) {
          best = fwd;
          best_q = q;
          best_rev = false;
        }
        if (rev < best) {
          best = rev;
          best_q = q;
          best_rev = true;
        }
      };
      for (int end : {f, l})
        for (int c : near(end)) {
          if (c == 0) {
            consider(-1);
            consider(m - 1);
          } else if (in_route(c)) {
            const int j = pos_[static_cast<std::size_t>(c)];
            consider(j);
            consider(j - 1);
          }
        }
      if (best_q < -1) continue;
      std::vector<int> seg(r.begin() + i, r.begin() + i + len);
      if (best_rev) std::reverse(seg.begin(), seg.end());
      std::vector<int> next;
      next.reserve(r.size());
      for (int q = -1; q < m; ++q) {
        if (q >= 0 && (q < i || q >= i + len)) next.push_back(r[static_cast<std::size_t>(q)]);
        if (q == best_q) next.insert(next.end(), seg.begin(), seg.end());
      }
      r = std::move(next);
      index_route(r);
      improved = true;
    }
  }
  return improved;
}

bool TourMoves::better_with(const std::vector<double>& times, int a, double ta, int b, double tb) {
  scratch_ = times;
  scratch_[static_cast<std::size_t>(a)] = ta;
  if (b >= 0) scratch_[static_cast<std::size_t>(b)] = tb;
  std::sort(scratch_.begin(), scratch_.end(), std::greater<>());
  const double eps = 1e-10 * (1.0 + sorted_.front());
  for (std::size_t i = 0; i < scratch_.size(); ++i) {
    if (scratch_[i] < sorted_[i] - eps) return true;
    if (scratch_[i] > sorted_[i] + eps) return false;
  }
  return false;
}

bool TourMoves::best_between_tours(std::vector<std::vector<int>>& routes,
                                   std::vector<double>& times) {
  const int K = p_.num_vehicles(), n = p_.num_tasks();
  if (K < 2 || n == 0) return false;
  sorted_ = times;
  std::sort(sorted_.begin(), sorted_.end(), std::greater<>());
  Where w;
  w.route_of.resize(static_cast<std::size_t>(n));
  w.at.resize(static_cast<std::size_t>(n));
  for (int k = 0; k < K; ++k)
    for (std::size_t i = 0; i < routes[static_cast<std::size_t>(k)].size(); ++i) {
      const int t = routes[static_cast<std::size_t>(k)][i];
      w.route_of[static_cast<std::size_t>(t)] = k;
      w.at[static_cast<std::size_t>(t)] = static_cast<int>(i);
    }
  return relocate_between(routes, times, w) || exchange_between(routes, times, w) ||
         two_opt_star(routes, times, w);
}

bool TourMoves::relocate_between(std::vector<std::vector<int>>& routes, std::vector<double>& times,
                                 const Where& w) {
  const int K = p_.num_vehicles(), n = p_.num_tasks();
  auto retime = [&](int k) {
    times[static_cast<std::size_t>(k)] = vehicle_time(p_, k, routes[static_cast<std::size_t>(k)]);
  };
  // Vehicle a's time without the task at position i of its tour.
  auto without = [&](int a, int i) {
    const auto& r = routes[static_cast<std::size_t>(a)];
    if (r.size() == 1) return 0.0;
    const int pv = node(r, i - 1), t = node(r, i), nx = node(r, i + 1);
    return times[static_cast<std::size_t>(a)] + link(a, pv, nx) - d(a, pv, t) - d(a, t, nx) -
           p_.work(t - 1);
  };

  // Relocate: task t next to a neighbour c in another tour (or next to the depot).
  for (int t = 0; t < n; ++t) {
    const int a = w.route_of[static_cast<std::size_t>(t)], i = w.at[static_cast<std::size_t>(t)];
    const double ta = without(a, i);
    for (int c : near(t + 1)) {
      for (int b = 0; b < K; ++b) {
        if (b == a || !p_.eligible(b, t)) continue;
        const auto& rb = routes[static_cast<std::size_t>(b)];
        int positions[2];
        if (c == 0) {
          positions[0] = 0;
          positions[1] = static_cast<int>(rb.size());
        } else {
          if (w.route_of[static_cast<std::size_t>(c - 1)] != b) continue;
          positions[0] = w.at[static_cast<std::size_t>(c - 1)];
          positions[1] = positions[0] + 1;
        }
        for (int pos : positions) {
          const double tb = times[static_cast<std::size_t>(b)] + insertion_delta(b, rb, pos, t);
          if (!better_with(times, a, ta, b, tb)) continue;
          auto& ra = routes[static_cast<std::size_t>(a)];
          ra.erase(ra.begin() + i);
          auto& rbm = routes[static_cast<std::size_t>(b)];
          rbm.insert(rbm.begin() + pos, t);
          retime(a);
          retime(b);
          return true;
        }
      }
    }
  }

  return false;
}

bool TourMoves::exchange_between(std::vector<std::vector<int>>& routes, std::vector<double>& times,
                                 const Where& w) {
  const int n = p_.num_tasks();
  auto retime = [&](int k) {
    times[static_cast<std::size_t>(k)] = vehicle_time(p_, k, routes[static_cast<std::size_t>(k)]);
  };
  // Exchange: task t takes the place of its neighbour u in another tour, and u takes t's.
  for (int t = 0; t < n; ++t) {
    const int a = w.route_of[static_cast<std::size_t>(t)], i = w.at[static_cast<std::size_t>(t)];
    const auto& ra = routes[static_cast<std::size_t>(a)];
    const int pa = node(ra, i - 1), na = node(ra, i + 1);
    for (int u : near_tasks(t)) {
      const int b = w.route_of[static_cast<std::size_t>(u)], j = w.at[static_cast<std::size_t>(u)];
      if (b == a || !p_.eligible(b, t) || !p_.eligible(a, u)) continue;
      const auto& rb = routes[static_cast<std::size_t>(b)];
      const int pb = node(rb, j - 1), nb = node(rb, j + 1);
      const double ta = times[static_cast<std::size_t>(a)] - d(a, pa, t + 1) - d(a, t + 1, na) -
                        p_.work(t) + d(a, pa, u + 1) + d(a, u + 1, na) + p_.work(u);
      const double tb = times[static_cast<std::size_t>(b)] - d(b, pb, u + 1) - d(b, u + 1, nb) -
                        p_.work(u) + d(b, pb, t + 1) + d(b, t + 1, nb) + p_.work(t);
      if (!better_with(times, a, ta, b, tb)) continue;
      std::swap(routes[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)],
                routes[static_cast<std::size_t>(b)][static_cast<std::size_t>(j)]);
      retime(a);
      retime(b);
      return true;
    }
  }

  return false;
}

bool TourMoves::two_opt_star(std::vector<std::vector<int>>& routes, std::vector<double>& times,
                             const Where& w) {
  const int K = p_.num_vehicles(), n = p_.num_tasks();
  auto retime = [&](int k) {
    times[static_cast<std::size_t>(k)] = vehicle_time(p_, k, routes[static_cast<std::size_t>(k)]);
  };
  // 2-opt*: tour a keeps its head up to t and continues with c and the rest of c's tour b;
  // b keeps its head before c and continues with a's tail after t. Tails are driven by their
  // new vehicle: heads per tour, tails per (tour, vehicle), with their eligibility.
  std::vector<std::vector<double>> heads(static_cast<std::size_t>(K));
  std::vector<std::vector<std::vector<double>>> tails(static_cast<std::size_t>(K));
  std::vector<std::vector<std::vector<char>>> tail_ok(static_cast<std::size_t>(K));
  for (int k = 0; k < K; ++k) {
    const auto& r = routes[static_cast<std::size_t>(k)];
    const std::size_t m = r.size();
    auto& h = heads[static_cast<std::size_t>(k)];
    h.assign(m + 1, 0.0);
    for (std::size_t i = 0; i < m; ++i)
      h[i + 1] = h[i] + d(k, node(r, static_cast<int>(i) - 1), r[i] + 1) + p_.work(r[i]);
    tails[static_cast<std::size_t>(k)].resize(static_cast<std::size_t>(K));
    tail_ok[static_cast<std::size_t>(k)].resize(static_cast<std::size_t>(K));
    for (int v = 0; v < K; ++v) {
      auto& tl = tails[static_cast<std::size_t>(k)][static_cast<std::size_t>(v)];
      auto& ok = tail_ok[static_cast<std::size_t>(k)][static_cast<std::size_t>(v)];
      tl.assign(m + 1, 0.0);
      ok.assign(m + 1, 1);
      for (std::size_t i = m; i-- > 0;) {
        tl[i] = tl[i + 1] + d(v, r[i] + 1, node(r, static_cast<int>(i) + 1)) + p_.work(r[i]);
        ok[i] = ok[i + 1] && p_.eligible(v, r[i]);
      }
    }
  }
  for (int t = 0; t < n; ++t) {
    const int a = w.route_of[static_cast<std::size_t>(t)], i = w.at[static_cast<std::size_t>(t)];
    const auto& ra = routes[static_cast<std::size_t>(a)];
    for (int u : near_tasks(t)) {
      const int b = w.route_of[static_cast<std::size_t>(u)], j = w.at[static_cast<std::size_t>(u)];
      if (b == a) continue;
      const auto& rb = routes[static_cast<std::size_t>(b)];
      const auto ai = static_cast<std::size_t>(i), bj = static_cast<std::size_t>(j);
      if (!tail_ok[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)][bj] ||
          !tail_ok[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)][ai + 1])
        continue;
      const double ta = heads[static_cast<std::size_t>(a)][ai + 1] + d(a, t + 1, u + 1) +
                        tails[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)][bj];
      const double tb = heads[static_cast<std::size_t>(b)][bj] +
                        link(b, node(rb, j - 1), node(ra, i + 1)) +
                        tails[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)][ai + 1];
      if (!better_with(times, a, ta, b, tb)) continue;
      std::vector<int> na(ra.begin(), ra.begin() + i + 1), nb(rb.begin(), rb.begin() + j);
      na.insert(na.end(), rb.begin() + j, rb.end());
      nb.insert(nb.end(), ra.begin() + i + 1, ra.end());
      routes[static_cast<std::size_t>(a)] = std::move(na);
      routes[static_cast<std::size_t>(b)] = std::move(nb);
      retime(a);
      retime(b);
      return true;
    }
  }
  return false;
}

}  // namespace duet
