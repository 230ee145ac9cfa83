#include "solvers/layout/global.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlopt.hpp>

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
  }
  return "direct-l";
}

namespace {

using Clock = std::chrono::steady_clock;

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
    if (options.method == GlobalMethod::Grid) {
      // Points per axis as even as possible with their product within the budget left (one
      // axis at a time gets one more); cell centres, so that an odd count holds the centre.
      const long left = options.evaluations - result.evaluations;
      std::vector<int> count(dims, 1);
      for (unsigned i = 0;; i = (i + 1) % dims) {
        double product = 1.0;
        for (unsigned j = 0; j < dims; ++j) product *= count[j] + (j == i ? 1 : 0);
        if (product > static_cast<double>(left)) break;
        ++count[i];
      }
      result.grid_points.assign(count.begin(), count.end());
      std::vector<int> index(dims, 0);
      std::vector<double> u(dims);
      for (bool more = true; more && !s.exhausted();) {
        for (unsigned i = 0; i < dims; ++i) u[i] = (index[i] + 0.5) / count[i];
        s.evaluate(s.layout(u.data()));
        more = false;
        for (unsigned i = 0; i < dims; ++i) {
          if (++index[i] < count[i]) {
            more = true;
            break;
          }
          index[i] = 0;
        }
      }
    } else {
      const nlopt::algorithm algorithm = options.method == GlobalMethod::DirectL
                                             ? nlopt::GN_DIRECT_L
                                         : options.method == GlobalMethod::Crs2 ? nlopt::GN_CRS2_LM
                                                                                : nlopt::GN_ISRES;
      nlopt::opt opt(algorithm, dims);
      s.opt = &opt;
      nlopt::srand(options.seed);
      opt.set_lower_bounds(std::vector<double>(dims, 0.0));
      opt.set_upper_bounds(std::vector<double>(dims, 1.0));
      opt.set_min_objective(nlopt_objective, &s);
      opt.set_maxeval(static_cast<int>(options.evaluations - result.evaluations));
      const double left = stop.remaining_seconds();
      if (std::isfinite(left)) opt.set_maxtime(std::max(left, 1e-3));
      // CRS2 and ISRES start around x; DIRECT-L ignores it.
      std::vector<double> u(dims);
      for (unsigned i = 0; i < dims; ++i) {
        const auto& r = space.ranges()[static_cast<std::size_t>(s.free[i])];
        u[i] = std::clamp(
            (space.today()[static_cast<std::size_t>(s.free[i])] - r.lo) / (r.hi - r.lo), 0.0, 1.0);
      }
      double f = 0.0;
      try {
        opt.optimize(u, f);
      } catch (const nlopt::forced_stop&) {
      } catch (const std::runtime_error&) {  // NLopt's roundoff limit: the best point stands
      }
    }
  }
  result.status = stop.status_if_stopped(SolveStatus::Feasible);
  result.seconds = std::chrono::duration<double>(Clock::now() - s.t0).count();
  return result;
}

}  // namespace duet
