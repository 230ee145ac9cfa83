#include "solvers/bounds/route_pricing.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>

namespace duet {

std::optional<RouteNetwork> RouteNetwork::build(const RoutingProblem& p, int k,
                                                const Termination& stop) {
  RouteNetwork net;
  net.task_.push_back(-1);
  net.work_.push_back(0.0);
  for (int t = 0; t < p.num_tasks(); ++t)
    if (p.eligible(k, t)) {
      net.task_.push_back(t);
      net.work_.push_back(p.work(t));
    }
  const std::size_t m = net.task_.size();
  net.dist_.assign(m * m, 0.0);
  auto node = [&](std::size_t a) { return a == 0 ? 0 : net.task_[a] + 1; };
  for (std::size_t a = 0; a < m; ++a)
    for (std::size_t b = 0; b < m; ++b)
      if (a != b)
        net.dist_[a * m + b] = std::min(p.travel(k, node(a), node(b)), p.travel(k, node(b), node(a)));
  // Floyd-Warshall: the matrix need not be metric, the completion bound and dropping zero-prize
  // tasks need the triangle inequality.
  for (std::size_t c = 0; c < m; ++c) {
    if (stop.should_stop()) return std::nullopt;
    for (std::size_t a = 0; a < m; ++a) {
      const double ac = net.dist_[a * m + c];
      double* row = &net.dist_[a * m];
      const double* via = &net.dist_[c * m];
      for (std::size_t b = 0; b < m; ++b) row[b] = std::min(row[b], ac + via[b]);
    }
  }
  return net;
}

double RouteNetwork::duration(const std::vector<int>& locals) const {
  double d = 0.0;
  int at = 0;
  for (int l : locals) {
    d += dist(at, l) + work(l);
    at = l;
  }
  return d + dist(at, 0);
}

namespace {

using Word = std::uint64_t;

struct Label {
  int node = 0;
  int parent = -1;
  double time = 0.0;   // travel + work so far, ending at `node` (its work done)
  double prize = 0.0;  // collected
  double upper = 0.0;  // prize + completion bound
  bool dead = false;   // dominated after it was queued
};

}  // namespace

PricingResult price_routes(const RouteNetwork& net, const std::vector<double>& prize,
                           double budget, double floor, const PricingOptions& options,
                           const Termination& stop) {
  PricingResult res;
  res.upper = std::max(floor, 0.0);
  const int m = net.size();
  // Rounding: accept a route up to a relative hair above the budget, which only relaxes.
  const double cap = budget * (1.0 + 1e-12) + 1e-12;
  // The usable tasks: positive prize and a round trip within the budget. On the closure a
  // route without its zero-prize tasks is no longer and has the same prize.
  std::vector<int> usable;
  std::vector<double> pz(static_cast<std::size_t>(m), 0.0);
  for (int l = 1; l < m; ++l) {
    pz[static_cast<std::size_t>(l)] = prize[static_cast<std::size_t>(net.task(l))];
    if (pz[static_cast<std::size_t>(l)] > 0.0 &&
        net.dist(0, l) + net.work(l) + net.dist(l, 0) <= cap)
      usable.push_back(l);
  }
  if (usable.empty()) {
    res.exact = true;
    return res;
  }
  std::vector<int> ends = usable;
  ends.push_back(0);

  // The walk bound: the largest prize of a walk (tasks may repeat, but never as j, l, j) from a
  // node back to the depot, by dynamic programming over time rounded down to a grid of `grid`
  // steps (rounding down only lengthens what fits, so this bounds every route the labelling below allows). Off
  // when some step would round to zero length (the walk could then loop for free).
  constexpr int kGrid = 4000;
  double step_cost = std::numeric_limits<double>::infinity();
  for (int a : usable)
    for (int b : ends)
      if (a != b) step_cost = std::min(step_cost, net.dist(b, a) + net.work(a));
  const bool walk_on = step_cost > 0.0 && cap / step_cost < 20.0 * kGrid;
  const int grid = walk_on ? std::max(kGrid, static_cast<int>(std::ceil(cap / step_cost)) + 1) : 0;
  const double delta = walk_on ? cap / grid : 1.0;
  auto steps = [&](double length) {  // rounded down, never up
    return static_cast<int>(std::floor(length / delta * (1.0 - 1e-12)));
  };
  // best[j][b], succ[j][b]: the walk bound from j with b steps and its first task (-1: the depot);
  // second[j][b]: the best with another first task (for the no j, l, j rule).
  const std::size_t G = static_cast<std::size_t>(grid) + 1;
  std::vector<double> best_walk, second_walk;
  std::vector<int> succ_walk;
  if (walk_on) {
    constexpr double none = -std::numeric_limits<double>::infinity();
    best_walk.assign(static_cast<std::size_t>(m) * G, none);
    second_walk.assign(static_cast<std::size_t>(m) * G, none);
    succ_walk.assign(static_cast<std::size_t>(m) * G, -2);
    std::vector<int> home(static_cast<std::size_t>(m)), cost(static_cast<std::size_t>(m) * m, 0);
    for (int a : ends) {
      home[static_cast<std::size_t>(a)] = steps(net.dist(a, 0));
      for (int b : usable)
        if (a != b) cost[static_cast<std::size_t>(a) * m + b] = steps(net.dist(a, b) + net.work(b));
    }
    for (std::size_t b = 0; b < G; ++b)
      for (int a : ends) {
        const std::size_t at = static_cast<std::size_t>(a) * G + b;
        double v1 = none, v2 = none;
        int s1 = -2;
        auto consider = [&](double v, int s) {
          if (v > v1) {
            if (s1 != s) v2 = v1;
            v1 = v;
            s1 = s;
          } else if (s != s1 && v > v2) {
            v2 = v;
          }
        };
        if (static_cast<int>(b) >= home[static_cast<std::size_t>(a)]) consider(0.0, -1);
        for (int l : usable) {
          if (l == a) continue;
          const int c = cost[static_cast<std::size_t>(a) * m + l];
          if (c > static_cast<int>(b)) continue;
          const std::size_t from = static_cast<std::size_t>(l) * G + b - static_cast<std::size_t>(c);
          const double cont = succ_walk[from] == a ? second_walk[from] : best_walk[from];
          if (cont == none) continue;
          consider(pz[static_cast<std::size_t>(l)] + cont, l);
        }
        best_walk[at] = v1;
        second_walk[at] = v2;
        succ_walk[at] = s1;
      }
  }
  auto walk_bound = [&](int node, double room) {
    if (!walk_on) return std::numeric_limits<double>::infinity();
    const double r = room / delta * (1.0 + 1e-12);
    if (r < 0.0) return 0.0;
    const std::size_t b = std::min(G - 1, static_cast<std::size_t>(std::floor(r)));
    return std::max(0.0, best_walk[static_cast<std::size_t>(node) * G + b]);
  };

  if (!walk_on) {  // no completion bound: nothing is proven
    res.upper = std::numeric_limits<double>::infinity();
    return res;
  }

  // The ng-route relaxation (Baldacci, Mingozzi and Roberti 2011, Operations Research 59): a
  // route may return to a task only after visiting tasks outside whose neighbourhoods it lies,
  // here the `ng` nearest usable tasks, and never straight back to the task it came from. The
  // memory: M' = (M & N(j)) | {j, the task left}. Every elementary route is an ng-route, and
  // the memory depends only on the previous memory and the step, so a label with a smaller
  // memory, no more time and no less prize dominates.
  const std::size_t words = (static_cast<std::size_t>(m) + 63) / 64;
  std::vector<Word> hood(static_cast<std::size_t>(m) * words, 0);
  auto set_bit = [&](Word* set, int l) { set[l / 64] |= Word{1} << (l % 64); };
  auto has_bit = [](const Word* set, int l) { return ((set[l / 64] >> (l % 64)) & 1U) != 0; };
  {
    std::vector<int> near = usable;
    for (int a : usable) {
      const auto size = std::min(near.size(), static_cast<std::size_t>(options.ng) + 1);
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(size), near.end(),
                        [&](int x, int y) {
                          const double dx = net.dist(a, x), dy = net.dist(a, y);
                          return dx != dy ? dx < dy : x < y;
                        });
      for (std::size_t q = 0; q < size; ++q) set_bit(&hood[static_cast<std::size_t>(a) * words], near[q]);
      set_bit(&hood[static_cast<std::size_t>(a) * words], a);
    }
  }

  std::vector<Label> labels;
  std::vector<Word> memory;  // `words` per label
  auto mem = [&](std::size_t label) { return &memory[label * words]; };
  auto dominates = [&](std::size_t a, std::size_t b) {  // a's memory within b's
    if (labels[a].time > labels[b].time || labels[a].prize < labels[b].prize) return false;
    for (std::size_t w = 0; w < words; ++w)
      if (memory[a * words + w] & ~memory[b * words + w]) return false;
    return true;
  };

  std::vector<std::vector<int>> bucket(static_cast<std::size_t>(m));
  auto cmp = [&](int a, int b) {
    const auto& A = labels[static_cast<std::size_t>(a)];
    const auto& B = labels[static_cast<std::size_t>(b)];
    return A.upper != B.upper ? A.upper < B.upper : a > b;
  };
  std::priority_queue<int, std::vector<int>, decltype(cmp)> open(cmp);
  double best = 0.0;                          // best route prize found
  std::vector<std::pair<double, int>> found;  // (prize, label) of routes above the floor
  auto cutoff = [&] { return std::max(best, floor); };

  labels.push_back({});
  memory.assign(words, 0);
  labels[0].upper = walk_bound(0, cap);
  open.push(0);
  bool finished = true;
  while (!open.empty()) {
    const int li = open.top();
    const Label cur = labels[static_cast<std::size_t>(li)];
    if (cur.upper <= cutoff()) break;  // best first: nothing left can beat the cutoff
    open.pop();
    if (cur.dead) continue;
    if (static_cast<long>(labels.size()) >= options.max_labels || stop.should_stop()) {
      open.push(li);
      finished = false;
      break;
    }
    for (int j : usable) {
      if (has_bit(mem(static_cast<std::size_t>(li)), j)) continue;
      const double time = cur.time + net.dist(cur.node, j) + net.work(j);
      if (time + net.dist(j, 0) > cap) continue;
      Label nl;
      nl.node = j;
      nl.parent = li;
      nl.time = time;
      nl.prize = cur.prize + pz[static_cast<std::size_t>(j)];
      nl.upper = nl.prize + walk_bound(j, cap - time);
      // Every label is a route (back to the depot fits).
      best = std::max(best, nl.prize);
      const std::size_t ni = labels.size();
      labels.push_back(nl);
      memory.resize(memory.size() + words);
      const Word* from = mem(static_cast<std::size_t>(li));
      const Word* nj = &hood[static_cast<std::size_t>(j) * words];
      Word* to = mem(ni);
      for (std::size_t w = 0; w < words; ++w) to[w] = from[w] & nj[w];
      set_bit(to, j);
      if (cur.node != 0) set_bit(to, cur.node);
      if (nl.prize > floor) found.emplace_back(nl.prize, static_cast<int>(ni));
      bool keep = nl.upper > cutoff();
      auto& bk = bucket[static_cast<std::size_t>(j)];
      for (std::size_t q = 0; keep && q < bk.size(); ++q)
        if (dominates(static_cast<std::size_t>(bk[q]), ni)) keep = false;
      if (!keep) {  // not queued; it stays as a route and as a parent of nothing
        labels[ni].dead = true;
        continue;
      }
      std::size_t w = 0;
      for (int q : bk) {
        if (dominates(ni, static_cast<std::size_t>(q)))
          labels[static_cast<std::size_t>(q)].dead = true;
        else
          bk[w++] = q;
      }
      bk.resize(w);
      bk.push_back(static_cast<int>(ni));
      open.push(static_cast<int>(ni));
    }
  }
  res.labels = static_cast<long>(labels.size());
  res.exact = finished;
  res.upper = cutoff();
  // Unfinished: the best open label bounds every route not yet found (a dead label's
  // completions are its dominator's, which is open or was extended).
  if (!finished)
    while (!open.empty()) {
      const auto& L = labels[static_cast<std::size_t>(open.top())];
      open.pop();
      if (L.dead) continue;
      res.upper = std::max(res.upper, L.upper);
      break;
    }
  if (std::getenv("DUET_PRICE_DEBUG"))
    std::fprintf(stderr, "  price: root %.4f best %.4f floor %.4f upper %.4f labels %ld exact %d\n",
                 labels[0].upper, best, floor, res.upper, res.labels, finished ? 1 : 0);
  // The routes as found (an ng-route may repeat a task: its column counts the visits, a
  // column of the relaxation), each followed by its elementary shortcut when that still has
  // prize above the floor (on the closure, skipping a repeated visit is no longer).
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first > b.first : a.second < b.second;
  });
  std::vector<char> seen(static_cast<std::size_t>(m), 0);
  for (const auto& entry : found) {
    if (static_cast<int>(res.routes.size()) >= options.max_routes) break;
    std::vector<int> locals;
    for (int at = entry.second; at > 0; at = labels[static_cast<std::size_t>(at)].parent)
      locals.push_back(labels[static_cast<std::size_t>(at)].node);
    std::reverse(locals.begin(), locals.end());
    std::vector<int> simple;
    for (int l : locals)
      if (!seen[static_cast<std::size_t>(l)]) {
        seen[static_cast<std::size_t>(l)] = 1;
        simple.push_back(l);
      }
    for (int l : simple) seen[static_cast<std::size_t>(l)] = 0;
    auto route = [&](const std::vector<int>& ls) {
      PricedRoute r;
      for (int l : ls) {
        r.tasks.push_back(net.task(l));
        r.prize += pz[static_cast<std::size_t>(l)];
      }
      r.duration = net.duration(ls);
      return r;
    };
    if (simple.size() < locals.size()) {
      res.routes.push_back(route(locals));
      PricedRoute r = route(simple);
      if (r.prize > floor) res.routes.push_back(std::move(r));
    } else {
      res.routes.push_back(route(locals));
    }
  }
  return res;
}

}  // namespace duet
