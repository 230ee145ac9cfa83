#include "solvers/bounds/route_pricing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "solvers/bounds/shortest_paths.hpp"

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
        net.dist_[a * m + b] =
            std::min(p.travel(k, node(a), node(b)), p.travel(k, node(b), node(a)));
  // The closure: the matrix need not be metric; dropping zero-prize tasks, the unreachable
  // tasks and the bounds need the triangle inequality.
  if (!close_shortest_paths(net.dist_, m, stop)) return std::nullopt;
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
  double time = 0.0;   // travel + work from the depot, ending at `node` (its work done)
  double prize = 0.0;  // collected
  double upper = 0.0;  // prize + completion bound
  bool dead = false;   // dominated after it was stored
};

// A label kept at its node (the dominance test's fields, stored together for the scan).
struct Stored {
  double time, prize;
  int label;
};

// A route found: label a read forwards, then label b read backwards (b = 0: straight home);
// a < 0: label -1 - a, then task b (best first, a route whose own label was not stored).
struct Join {
  double prize;
  int a, b;
};

// One pricing call.
class Pricer {
 public:
  Pricer(const RouteNetwork& net, const std::vector<double>& prize, double budget, double floor,
         const PricingOptions& options, const Termination& stop)
      : net_(net),
        options_(options),
        stop_(stop),
        m_(net.size()),
        // Rounding: a route up to a relative hair above the budget is accepted, which only relaxes.
        cap_(budget * (1.0 + 1e-12) + 1e-12),
        floor_(std::max(floor, 0.0)),
        words_((static_cast<std::size_t>(net.size()) + 63) / 64) {
    pz_.assign(static_cast<std::size_t>(m_), 0.0);
    // The usable tasks: positive prize and a round trip within the budget. On the closure a
    // route without its zero-prize tasks is no longer and has the same prize.
    for (int l = 1; l < m_; ++l) {
      pz_[static_cast<std::size_t>(l)] = prize[static_cast<std::size_t>(net.task(l))];
      if (pz_[static_cast<std::size_t>(l)] > 0.0 &&
          net.dist(0, l) + net.work(l) + net.dist(l, 0) <= cap_)
        usable_.push_back(l);
    }
    ends_ = usable_;
    ends_.push_back(0);
  }

  PricingResult run() {
    PricingResult res;
    res.upper = floor_;
    if (usable_.empty()) {
      res.exact = true;
      return res;
    }
    if (!build_walk_bound()) {  // no completion bound: nothing is proven
      res.upper = std::numeric_limits<double>::infinity();
      return res;
    }
    build_memory_rules();
    labels_.push_back({});
    memory_.assign(words_, 0);
    bucket_.assign(static_cast<std::size_t>(m_), {});
    labels_[0].upper = walk_bound(0, cap_);
    if (elementary_) labels_[0].upper = std::min(labels_[0].upper, knapsack(0));
    const double root = labels_[0].upper;
    std::vector<Join> found;
    bool finished = options_.bidirectional ? bidirectional(found) : best_first(found);
    if (stop_.should_stop()) finished = false;
    res.labels = static_cast<long>(labels_.size());
    res.exact = finished;
    double best = 0.0;
    for (const Join& j : found) best = std::max(best, j.prize);
    res.upper = std::max(floor_, best);
    if (!finished) res.upper = std::max(res.upper, std::min(root, open_upper_));
    emit(found, res);
    return res;
  }

 private:
  // The walk bound: the largest prize of a walk (tasks may repeat, but never as j, l, j) from a
  // node back to the depot, by dynamic programming over time rounded down to a grid (rounding
  // down only lets more fit, so it bounds every route the labelling allows). Off when some step
  // would round to zero length (a walk could then loop for free).
  bool build_walk_bound() {
    constexpr int kGrid = 4000;
    double step = std::numeric_limits<double>::infinity();
    for (int a : usable_)
      for (int b : ends_)
        if (a != b) step = std::min(step, net_.dist(b, a) + net_.work(a));
    if (!(step > 0.0) || cap_ / step >= 20.0 * kGrid) return false;
    const int grid = std::max(kGrid, static_cast<int>(std::ceil(cap_ / step)) + 1);
    delta_ = cap_ / grid;
    G_ = static_cast<std::size_t>(grid) + 1;
    auto steps = [&](double length) {  // rounded down, never up
      return static_cast<int>(std::floor(length / delta_ * (1.0 - 1e-12)));
    };
    constexpr double none = -std::numeric_limits<double>::infinity();
    const std::size_t m = static_cast<std::size_t>(m_);
    // best_[j][b]: the bound from j with b steps, succ[j][b] its first task (-1: the depot);
    // second[j][b]: the best with another first task (for the no j, l, j rule).
    best_.assign(m * G_, none);
    std::vector<double> second(m * G_, none);
    std::vector<int> succ(m * G_, -2), home(m, 0), cost(m * m, 0);
    for (int a : ends_) {
      home[static_cast<std::size_t>(a)] = steps(net_.dist(a, 0));
      for (int b : usable_)
        if (a != b)
          cost[static_cast<std::size_t>(a) * m + static_cast<std::size_t>(b)] =
              steps(net_.dist(a, b) + net_.work(b));
    }
    for (std::size_t b = 0; b < G_; ++b)
      for (int a : ends_) {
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
        for (int l : usable_) {
          if (l == a) continue;
          const auto c = static_cast<std::size_t>(
              cost[static_cast<std::size_t>(a) * m + static_cast<std::size_t>(l)]);
          if (c > b) continue;
          const std::size_t from = static_cast<std::size_t>(l) * G_ + b - c;
          const double cont = succ[from] == a ? second[from] : best_[from];
          if (cont != none) consider(pz_[static_cast<std::size_t>(l)] + cont, l);
        }
        const std::size_t at = static_cast<std::size_t>(a) * G_ + b;
        best_[at] = v1;
        second[at] = v2;
        succ[at] = s1;
      }
    return true;
  }

  [[nodiscard]] double walk_bound(int node, double room) const {
    const double r = room / delta_ * (1.0 + 1e-12);
    if (r < 0.0) return 0.0;
    const std::size_t b = std::min(G_ - 1, static_cast<std::size_t>(std::floor(r)));
    return std::max(0.0, best_[static_cast<std::size_t>(node) * G_ + b]);
  }

  // The ng-route relaxation (Baldacci, Mingozzi and Roberti 2011, Operations Research 59): a
  // route may return to a task only after visiting tasks outside whose neighbourhoods it lies,
  // here the `ng` nearest usable tasks, and never straight back to the task it came from. The
  // memory: M' = (M & N(j)) | {j, the task left}. Every elementary route is an ng-route, and
  // the memory depends only on the previous memory and the step, so a label with a smaller
  // memory, no more time and no less prize dominates. ng <= 0, or at least the usable tasks:
  // every task is remembered, the routes are elementary and the knapsack bound applies.
  void build_memory_rules() {
    elementary_ = options_.ng <= 0 || static_cast<std::size_t>(options_.ng) + 1 >= usable_.size();
    hood_.assign(static_cast<std::size_t>(m_) * words_, 0);
    std::vector<int> near = usable_;
    for (int a : usable_) {
      Word* h = &hood_[static_cast<std::size_t>(a) * words_];
      const auto size = elementary_
                            ? near.size()
                            : std::min(near.size(), static_cast<std::size_t>(options_.ng) + 1);
      std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(size), near.end(),
                        [&](int x, int y) {
                          const double dx = net_.dist(a, x), dy = net_.dist(a, y);
                          return dx != dy ? dx < dy : x < y;
                        });
      for (std::size_t q = 0; q < size; ++q) set_bit(h, near[q]);
      set_bit(h, a);
    }
    if (!elementary_) return;
    // The knapsack bound of elementary routes: from a label at v with time t, each task j still
    // to visit costs its work plus a half-arc on each side (an arc (a, b) is at least
    // h_a + h_b, h the half distance to the nearest other stop), within cap - t - h_v - h_depot;
    // the fractional knapsack of the prizes bounds what is still to collect.
    half_.assign(static_cast<std::size_t>(m_), std::numeric_limits<double>::infinity());
    for (int a : ends_)
      for (int b : ends_)
        if (a != b)
          half_[static_cast<std::size_t>(a)] =
              std::min(half_[static_cast<std::size_t>(a)], 0.5 * net_.dist(a, b));
    by_ratio_ = usable_;
    std::sort(by_ratio_.begin(), by_ratio_.end(), [&](int a, int b) {
      const double lhs = pz_[static_cast<std::size_t>(a)] * item_cost(b);  // no division by 0
      const double rhs = pz_[static_cast<std::size_t>(b)] * item_cost(a);
      return lhs != rhs ? lhs > rhs : a < b;
    });
  }

  [[nodiscard]] double item_cost(int l) const {
    return net_.work(l) + 2.0 * half_[static_cast<std::size_t>(l)];
  }

  [[nodiscard]] double knapsack(std::size_t label) const {
    const Label& L = labels_[label];
    const Word* visited = mem(label);
    double room = cap_ - L.time - half_[static_cast<std::size_t>(L.node)] - half_[0];
    if (room < 0.0) return 0.0;
    double gain = 0.0;
    for (int l : by_ratio_) {
      if (has_bit(visited, l) ||
          L.time + net_.dist(L.node, l) + net_.work(l) + net_.dist(l, 0) > cap_)
        continue;
      const double c = item_cost(l);
      if (c <= room) {
        room -= c;
        gain += pz_[static_cast<std::size_t>(l)];
      } else {
        gain += pz_[static_cast<std::size_t>(l)] * (room / c);
        break;
      }
    }
    return gain;
  }

  static void set_bit(Word* set, int l) {
    set[static_cast<std::size_t>(l) / 64] |= Word{1} << (l % 64);
  }
  static bool has_bit(const Word* set, int l) {
    return ((set[static_cast<std::size_t>(l) / 64] >> (l % 64)) & 1U) != 0;
  }
  [[nodiscard]] const Word* mem(std::size_t label) const { return &memory_[label * words_]; }
  Word* mem(std::size_t label) { return &memory_[label * words_]; }

  // a's memory within b's: with no more time and no less prize at the same node, a dominates b.
  [[nodiscard]] bool within(std::size_t a, std::size_t b) const {
    const Word* ma = mem(a);
    const Word* mb = mem(b);
    for (std::size_t w = 0; w < words_; ++w)
      if (ma[w] & ~mb[w]) return false;
    return true;
  }

  // Extends label `from` to task j (reachable, not in its memory). Returns the new label's
  // index, or -1 when its completion bound is at most `cutoff` or a stored label dominates it;
  // labels it dominates are marked dead.
  int extend(int from, int j, double cutoff) {
    const Label cur = labels_[static_cast<std::size_t>(from)];
    Label nl;
    nl.node = j;
    nl.parent = from;
    nl.time = cur.time + net_.dist(cur.node, j) + net_.work(j);
    nl.prize = cur.prize + pz_[static_cast<std::size_t>(j)];
    nl.upper = nl.prize + walk_bound(j, cap_ - nl.time);
    if (nl.upper <= cutoff) return -1;
    const std::size_t ni = labels_.size();
    labels_.push_back(nl);
    memory_.resize(memory_.size() + words_);
    const Word* src = mem(static_cast<std::size_t>(from));
    const Word* hood = &hood_[static_cast<std::size_t>(j) * words_];
    Word* to = mem(ni);
    for (std::size_t w = 0; w < words_; ++w) to[w] = src[w] & hood[w];
    set_bit(to, j);
    if (cur.node != 0) set_bit(to, cur.node);
    if (elementary_) labels_[ni].upper = std::min(labels_[ni].upper, nl.prize + knapsack(ni));
    auto& bk = bucket_[static_cast<std::size_t>(j)];
    bool keep = labels_[ni].upper > cutoff;
    for (std::size_t q = 0; keep && q < bk.size(); ++q)
      if (bk[q].time <= nl.time && bk[q].prize >= nl.prize && within(bk[q].label, ni)) keep = false;
    if (!keep) {
      labels_.pop_back();
      memory_.resize(memory_.size() - words_);
      return -1;
    }
    std::size_t w = 0;
    for (const Stored& q : bk) {
      if (nl.time <= q.time && nl.prize >= q.prize && within(ni, q.label))
        labels_[static_cast<std::size_t>(q.label)].dead = true;
      else
        bk[w++] = q;
    }
    bk.resize(w);
    bk.push_back({nl.time, nl.prize, static_cast<int>(ni)});
    return static_cast<int>(ni);
  }

  [[nodiscard]] bool reachable(const Label& L, int j) const {
    return L.time + net_.dist(L.node, j) + net_.work(j) + net_.dist(j, 0) <= cap_;
  }

  // Best first by completion bound; every label is a route (home fits), and the search ends
  // when the best open bound is at most max(floor, the best prize found).
  bool best_first(std::vector<Join>& found) {
    auto lower_bound_first = [&](int a, int b) {
      const auto& A = labels_[static_cast<std::size_t>(a)];
      const auto& B = labels_[static_cast<std::size_t>(b)];
      return A.upper != B.upper ? A.upper < B.upper : a > b;
    };
    std::priority_queue<int, std::vector<int>, decltype(lower_bound_first)> open(lower_bound_first);
    open.push(0);
    double best = 0.0;
    while (!open.empty()) {
      const int li = open.top();
      if (labels_[static_cast<std::size_t>(li)].upper <= std::max(best, floor_)) return true;
      open.pop();
      if (labels_[static_cast<std::size_t>(li)].dead) continue;
      if (static_cast<long>(labels_.size()) >= options_.max_labels || stop_.should_stop()) {
        // The best open bound bounds every route not found (a dead label's are its dominator's).
        open_upper_ = labels_[static_cast<std::size_t>(li)].upper;
        return false;
      }
      for (int j : usable_) {
        const Label& cur = labels_[static_cast<std::size_t>(li)];
        if (has_bit(mem(static_cast<std::size_t>(li)), j) || !reachable(cur, j)) continue;
        const double prize = cur.prize + pz_[static_cast<std::size_t>(j)];
        best = std::max(best, prize);
        const int ni = extend(li, j, std::max(best, floor_));
        // A route even when its label is not stored (then recorded as its parent and j).
        if (prize > floor_) found.push_back(ni >= 0 ? Join{prize, ni, 0} : Join{prize, -1 - li, j});
        if (ni >= 0) open.push(ni);
      }
    }
    return true;
  }

  // Bidirectional: on the symmetric closure a route read backwards is a route, so one search
  // from the depot gives both halves. Only labels with time <= cap / 2 are extended (in order
  // of time); a route of duration <= cap is a label A with time <= cap / 2, an arc, and a label
  // B read backwards, where B's parent has time <= cap / 2 (split the route after its last stop
  // reached by cap / 2: what follows, read backwards, was extended from a label of time
  // <= cap - (more than cap / 2)).
  bool bidirectional(std::vector<Join>& found) {
    const double half = 0.5 * cap_;
    auto earlier_first = [&](int a, int b) {
      const auto& A = labels_[static_cast<std::size_t>(a)];
      const auto& B = labels_[static_cast<std::size_t>(b)];
      return A.time != B.time ? A.time > B.time : a > b;
    };
    std::priority_queue<int, std::vector<int>, decltype(earlier_first)> open(earlier_first);
    bucket_[0].push_back({0.0, 0.0, 0});
    open.push(0);
    bool finished = true;
    while (!open.empty()) {
      const int li = open.top();
      open.pop();
      if (labels_[static_cast<std::size_t>(li)].dead) continue;
      if (static_cast<long>(labels_.size()) >= options_.max_labels || stop_.should_stop()) {
        finished = false;
        open_upper_ = labels_[static_cast<std::size_t>(li)].upper;
        while (!open.empty()) {
          const auto& L = labels_[static_cast<std::size_t>(open.top())];
          if (!L.dead) open_upper_ = std::max(open_upper_, L.upper);
          open.pop();
        }
        break;
      }
      for (int j : usable_) {
        const Label& cur = labels_[static_cast<std::size_t>(li)];
        if (has_bit(mem(static_cast<std::size_t>(li)), j) || !reachable(cur, j)) continue;
        // Bounded by its best completion whichever half it becomes (both 2-cycle-free walks).
        const int ni = extend(li, j, floor_);
        if (ni >= 0 && labels_[static_cast<std::size_t>(ni)].time <= half) open.push(ni);
      }
    }
    // The joins: A (time <= cap / 2) at u, the arc u-v, B at v read backwards, with v outside
    // A's memory, u outside B's (so the walk has no j, l, j) and the memories disjoint (as on
    // every elementary route). A dead label's joins are its dominator's, so only the labels left
    // in the buckets are joined, B in order of prize, keeping the best `max_routes`.
    for (auto& bk : bucket_)
      std::sort(bk.begin(), bk.end(), [](const Stored& a, const Stored& b) {
        return a.prize != b.prize ? a.prize > b.prize : a.label < b.label;
      });
    std::priority_queue<double, std::vector<double>, std::greater<>> top;  // the best prizes
    auto threshold = [&] {
      return static_cast<int>(top.size()) < options_.max_routes ? floor_
                                                                : std::max(floor_, top.top());
    };
    for (int u : ends_)
      for (const Stored& sa : bucket_[static_cast<std::size_t>(u)]) {
        const int a = sa.label;
        const Label& A = labels_[static_cast<std::size_t>(a)];
        if (A.dead || A.time > half) continue;
        if (stop_.should_stop()) return false;
        for (int v : ends_) {
          const auto& bv = bucket_[static_cast<std::size_t>(v)];
          if (v == u || bv.empty() || (v != 0 && has_bit(mem(static_cast<std::size_t>(a)), v)))
            continue;
          const double room = cap_ - A.time - net_.dist(u, v);
          if (room < 0.0) continue;
          for (const Stored& sb : bv) {
            if (A.prize + sb.prize <= threshold()) break;  // in order of prize
            const int b = sb.label;
            if (sb.time > room || (u != 0 && has_bit(mem(static_cast<std::size_t>(b)), u)))
              continue;
            const Label& B = labels_[static_cast<std::size_t>(b)];
            bool apart = true;
            const Word* ma = mem(static_cast<std::size_t>(a));
            const Word* mb = mem(static_cast<std::size_t>(b));
            for (std::size_t w = 0; w < words_ && apart; ++w) apart = (ma[w] & mb[w]) == 0;
            if (!apart) continue;
            found.push_back({A.prize + B.prize, a, b});
            top.push(A.prize + B.prize);
            if (static_cast<int>(top.size()) > options_.max_routes) top.pop();
            break;  // the best B for this A and arc
          }
        }
      }
    return finished;
  }

  std::vector<int> path(int at) const {  // from the label back to the depot
    std::vector<int> ls;
    for (; at > 0; at = labels_[static_cast<std::size_t>(at)].parent)
      ls.push_back(labels_[static_cast<std::size_t>(at)].node);
    return ls;
  }

  // The routes, best first (an ng-route may repeat a task: its column counts the visits, a
  // column of the relaxation), each followed by its elementary shortcut when that still has
  // prize above the floor (on the closure, skipping a repeated visit is no longer).
  void emit(std::vector<Join>& found, PricingResult& res) const {
    std::sort(found.begin(), found.end(), [](const Join& x, const Join& y) {
      return x.prize != y.prize ? x.prize > y.prize : (x.a != y.a ? x.a < y.a : x.b < y.b);
    });
    std::vector<char> seen(static_cast<std::size_t>(m_), 0);
    for (const Join& jn : found) {
      if (static_cast<int>(res.routes.size()) >= options_.max_routes) break;
      std::vector<int> locals;
      if (jn.a >= 0) {
        locals = path(jn.a);
        std::reverse(locals.begin(), locals.end());
        for (int l : path(jn.b)) locals.push_back(l);
      } else {  // best first, not stored: its parent, then the task
        locals = path(-1 - jn.a);
        std::reverse(locals.begin(), locals.end());
        locals.push_back(jn.b);
      }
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
          r.tasks.push_back(net_.task(l));
          r.prize += pz_[static_cast<std::size_t>(l)];
        }
        r.duration = net_.duration(ls);
        return r;
      };
      res.routes.push_back(route(locals));
      if (simple.size() < locals.size()) {
        PricedRoute r = route(simple);
        if (r.prize > floor_) res.routes.push_back(std::move(r));
      }
    }
  }

  const RouteNetwork& net_;
  const PricingOptions& options_;
  const Termination& stop_;
  const int m_;
  const double cap_, floor_;
  const std::size_t words_;
  std::vector<double> pz_;
  std::vector<int> usable_, ends_;
  double delta_ = 1.0;
  std::size_t G_ = 0;
  std::vector<double> best_;  // the walk bound, node x grid
  bool elementary_ = false;
  std::vector<Word> hood_;
  std::vector<double> half_;
  std::vector<int> by_ratio_;
  std::vector<Label> labels_;
  std::vector<Word> memory_;  // words_ per label
  std::vector<std::vector<Stored>> bucket_;
  double open_upper_ = 0.0;
};

}  // namespace

PricingResult price_routes(const RouteNetwork& net, const std::vector<double>& prize, double budget,
                           double floor, const PricingOptions& options, const Termination& stop) {
  return Pricer(net, prize, budget, floor, options, stop).run();
}

}  // namespace duet
