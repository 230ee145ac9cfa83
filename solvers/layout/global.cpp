#include "solvers/layout/global.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>

#include "core/hash.hpp"
#include "core/rng.hpp"

namespace duet {

const char* to_string(GlobalMethod m) {
  switch (m) {
    case GlobalMethod::DirectL:
      return "direct-l";
    case GlobalMethod::Crs2:
      return "crs2";
    case GlobalMethod::Isres:
      return "isres";
    case GlobalMethod::Grid:
      return "grid";
    case GlobalMethod::ReachGrid:
      return "reach-grid";
    case GlobalMethod::Random:
      return "random";
    case GlobalMethod::None:
      return "none";
  }
  return "direct-l";
}

namespace {

using Clock = std::chrono::steady_clock;

// Random sampling gives up after this many draws per evaluation of the budget.
constexpr long kDrawsPerEvaluation = 1000;
// The reach grid's finest grid, in points before the reach check.
constexpr double kMaxReachGridPoints = 2e5;
// Points scanned along each free axis for the reach box.
constexpr int kScanPoints = 1001;

// The free variables (lo < hi) of the space, scaled to [0, 1]; fixed ones stay at lo.
struct Search {
  const LayoutProxy* proxy;
  const LayoutSpace* space;
  const Termination* stop;
  long budget;
  std::vector<int> free;
  GlobalResult* result;
  double best = std::numeric_limits<double>::infinity();
  Clock::time_point t0 = Clock::now();
  nlopt::opt* opt = nullptr;

  std::vector<double> layout(const double* u) const {
    std::vector<double> x = space->today();
    const auto& r = space->ranges();
    for (std::size_t k = 0; k < r.size(); ++k)
      if (r[k].fixed()) x[k] = r[k].lo;
    for (std::size_t i = 0; i < free.size(); ++i) {
      const auto k = static_cast<std::size_t>(free[i]);
      x[k] = std::clamp(r[k].lo + u[i] * (r[k].hi - r[k].lo), r[k].lo, r[k].hi);
    }
    return x;
  }
  [[nodiscard]] bool exhausted() const {
    return result->evaluations >= budget || stop->should_stop();
  }
  // `first`: today's layout, evaluated to the end whatever the stop says (the stage always
  // has a result).
  double evaluate(const std::vector<double>& x, bool first = false) {
    // Today's own layout was evaluated by the proxy already.
    const ProxyValue v = first && x == space->today()
                             ? proxy->today()
                             : proxy->evaluate(x, first ? Termination::never() : *stop);
    // A value cut short by the stop is dropped: the result stays what an unstopped run
    // would have found so far.
    if (!first && stop->should_stop()) return best;
    ++result->evaluations;
    const double f = proxy->penalized(v);
    if (v.feasible) {
      ++result->feasible;
      auto& top = result->top;
      const bool known =
          std::any_of(top.begin(), top.end(), [&](const auto& c) { return c.layout == x; });
      if (!known && (top.size() < GlobalResult::kTop || v.value < top.back().value.value)) {
        const auto at = std::find_if(top.begin(), top.end(),
                                     [&](const auto& c) { return v.value < c.value.value; });
        top.insert(at, {x, v});
        if (top.size() > GlobalResult::kTop) top.pop_back();
      }
    }
    if (f < best) {
      best = f;
      result->best = x;
      result->best_value = v;
      result->history.emplace_back(std::chrono::duration<double>(Clock::now() - t0).count(), f);
    }
    return f;
  }
};

double nlopt_objective(unsigned, const double* u, double*, void* data) {
  auto& s = *static_cast<Search*>(data);
  if (s.exhausted()) {
    s.opt->force_stop();
    return s.best;
  }
  return s.evaluate(s.layout(u));
}

// Today's layout (the region's point nearest to it), scaled.
std::vector<double> scaled_today(const Search& s) {
  std::vector<double> u(s.free.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    const auto k = static_cast<std::size_t>(s.free[i]);
    const auto& r = s.space->ranges()[k];
    u[i] = std::clamp((s.space->today()[k] - r.lo) / (r.hi - r.lo), 0.0, 1.0);
  }
  return u;
}

// Where the baselines look, in the scaled variables: over the whole region the reach check
// passes rarely (on paper102 one draw in 80 000). For each free axis, the values at which
// today's layout with only that variable changed passes the reach check (scanned at
// kScanPoints even points), widened by one step on each side; an axis without one keeps [0, 1].
struct ReachBox {
  std::vector<double> lo, hi;
  // The point at v in [0, 1]^dims of the box.
  [[nodiscard]] std::vector<double> at(const std::vector<double>& v) const {
    std::vector<double> u(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) u[i] = lo[i] + v[i] * (hi[i] - lo[i]);
    return u;
  }
};

ReachBox reach_box(const Search& s) {
  const std::vector<double> today = scaled_today(s);
  ReachBox box{std::vector<double>(today.size(), 0.0), std::vector<double>(today.size(), 1.0)};
  const double step = 1.0 / (kScanPoints - 1);
  for (std::size_t i = 0; i < today.size(); ++i) {
    std::vector<double> u = today;
    double first = 2.0, last = -1.0;
    for (int j = 0; j < kScanPoints; ++j) {
      u[i] = j * step;
      if (!s.proxy->reaches(s.layout(u.data()))) continue;
      first = std::min(first, u[i]);
      last = u[i];
    }
    if (last < 0.0) continue;
    box.lo[i] = std::max(0.0, first - step);
    box.hi[i] = std::min(1.0, last + step);
  }
  // The box in user units, every variable (fixed ones as they are), for the report.
  s.result->box = s.space->ranges();
  for (std::size_t i = 0; i < today.size(); ++i) {
    LayoutRange& r = s.result->box[static_cast<std::size_t>(s.free[i])];
    const double lo = r.lo, width = r.hi - r.lo;
    r = {lo + box.lo[i] * width, lo + box.hi[i] * width};
  }
  return box;
}

double product(const std::vector<int>& count) {
  double p = 1.0;
  for (int c : count) p *= c;
  return p;
}

// Calls f(u) at every point of the grid (cell centres, so that an odd count holds the
// centre; the first axis fastest) until f returns false.
template <class F>
void for_each_grid_point(const std::vector<int>& count, F&& f) {
  std::vector<int> index(count.size(), 0);
  std::vector<double> u(count.size());
  for (bool more = true; more;) {
    for (std::size_t i = 0; i < count.size(); ++i) u[i] = (index[i] + 0.5) / count[i];
    if (!f(u)) return;
    more = false;
    for (std::size_t i = 0; i < count.size(); ++i) {
      if (++index[i] < count[i]) {
        more = true;
        break;
      }
      index[i] = 0;
    }
  }
}

// The plain grid: points per axis as even as possible with their product within the budget
// left (one axis at a time gets one more).
void box_grid(Search& s, unsigned dims, long left) {
  std::vector<int> count(dims, 1);
  for (unsigned i = 0;; i = (i + 1) % dims) {
    std::vector<int> more = count;
    ++more[i];
    if (product(more) > static_cast<double>(left)) break;
    count = more;
  }
  s.result->grid_points = count;
  for_each_grid_point(count, [&s](const std::vector<double>& u) {
    s.evaluate(s.layout(u.data()));
    return !s.exhausted();
  });
}

// The layouts of grid `count` over `box` that pass the reach check, in grid order; stops
// after `cap` + 1 of them (or on the stop).
std::vector<std::vector<double>> reachable_points(const Search& s, const ReachBox& box,
                                                  const std::vector<int>& count, long cap) {
  std::vector<std::vector<double>> out;
  for_each_grid_point(count, [&](const std::vector<double>& v) {
    std::vector<double> x = s.layout(box.at(v).data());
    if (s.proxy->reaches(x)) out.push_back(std::move(x));
    return static_cast<long>(out.size()) <= cap && !s.stop->should_stop();
  });
  return out;
}

// The grid over the reach box: points per axis grown as for the plain grid, as long as the
// points that pass the reach check stay within the budget left; those points are evaluated,
// the others refused without an evaluation.
void reach_grid(Search& s, unsigned dims, long left) {
  const ReachBox box = reach_box(s);
  std::vector<int> count(dims, 1);
  std::vector<std::vector<double>> points = reachable_points(s, box, count, left);
  for (unsigned i = 0; !s.stop->should_stop(); i = (i + 1) % dims) {
    std::vector<int> more = count;
    ++more[i];
    if (product(more) > kMaxReachGridPoints) break;
    std::vector<std::vector<double>> next = reachable_points(s, box, more, left);
    if (static_cast<long>(next.size()) > left) break;
    count = std::move(more);
    points = std::move(next);
  }
  s.result->grid_points = count;
  s.result->rejected = static_cast<long>(product(count)) - static_cast<long>(points.size());
  for (const std::vector<double>& x : points) {
    if (s.exhausted()) break;
    s.evaluate(x);
  }
}

// Uniform draws over the reach box; a draw that fails the reach check is refused before the
// proxy.
void random_samples(Search& s, unsigned dims, std::uint64_t seed) {
  const ReachBox box = reach_box(s);
  Rng rng(derive_seed(seed, "layout random"));
  std::vector<double> v(dims);
  const long draws = kDrawsPerEvaluation * s.budget;
  for (long k = 0; k < draws && !s.exhausted(); ++k) {
    for (double& c : v) c = rng.uniform();
    std::vector<double> x = s.layout(box.at(v).data());
    if (s.proxy->reaches(x))
      s.evaluate(x);
    else
      ++s.result->rejected;
  }
}

void nlopt_search(Search& s, const GlobalOptions& options, unsigned dims) {
  const nlopt::algorithm algorithm = options.method == GlobalMethod::DirectL ? nlopt::GN_DIRECT_L
                                     : options.method == GlobalMethod::Crs2  ? nlopt::GN_CRS2_LM
                                                                             : nlopt::GN_ISRES;
  nlopt::opt opt(algorithm, dims);
  s.opt = &opt;
  nlopt::srand(options.seed);
  opt.set_lower_bounds(std::vector<double>(dims, 0.0));
  opt.set_upper_bounds(std::vector<double>(dims, 1.0));
  opt.set_min_objective(nlopt_objective, &s);
  opt.set_maxeval(static_cast<int>(options.evaluations - s.result->evaluations));
  const double left = s.stop->remaining_seconds();
  if (std::isfinite(left)) opt.set_maxtime(std::max(left, 1e-3));
  std::vector<double> u = scaled_today(s);  // CRS2 and ISRES start around it; DIRECT-L ignores it
  double f = 0.0;
  try {
    opt.optimize(u, f);
  } catch (const nlopt::forced_stop&) {
  } catch (const std::runtime_error&) {  // NLopt's roundoff limit: the best point stands
  }
}

}  // namespace

GlobalResult global_layout_search(const LayoutProxy& proxy, const LayoutSpace& space,
                                  const GlobalOptions& options, const Termination& stop) {
  GlobalResult result;
  result.method = options.method;
  Search s{&proxy, &space, &stop, options.evaluations, {}, &result};
  for (int k = 0; k < space.size(); ++k)
    if (!space.ranges()[k].fixed()) s.free.push_back(k);
  s.evaluate(space.clamp(space.today()), true);  // the incumbent first
  if (result.best_value.feasible)
    result.first = GlobalResult::Candidate{result.best, result.best_value};
  const auto dims = static_cast<unsigned>(s.free.size());
  if (dims > 0 && !s.exhausted()) {
    const long left = options.evaluations - result.evaluations;
    switch (options.method) {
      case GlobalMethod::Grid:
        box_grid(s, dims, left);
        break;
      case GlobalMethod::ReachGrid:
        reach_grid(s, dims, left);
        break;
      case GlobalMethod::Random:
        random_samples(s, dims, options.seed);
        break;
      case GlobalMethod::None:
        break;
      case GlobalMethod::DirectL:
      case GlobalMethod::Crs2:
      case GlobalMethod::Isres:
        nlopt_search(s, options, dims);
    }
  }
  result.status = stop.status_if_stopped(SolveStatus::Feasible);
  result.seconds = std::chrono::duration<double>(Clock::now() - s.t0).count();
  return result;
}

}  // namespace duet
