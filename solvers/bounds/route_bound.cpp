#include "solvers/bounds/route_bound.hpp"

#include <CoinPackedVector.hpp>
#include <OsiClpSolverInterface.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "solvers/common/coin_stop.hpp"

namespace duet {
namespace {

// Vehicles with the same matrix and eligibility: one pricing serves them all.
struct VehicleClass {
  int representative = 0;
  int count = 0;
  RouteNetwork net;
  std::vector<int> local;  // task -> local node, -1 if not eligible
};

struct Column {
  int cls = 0;
  std::vector<int> tasks;
  double duration = 0.0;  // on the class's closure
};

enum class Probe { Proven, Covered, Unknown };

class RouteMaster {
 public:
  RouteMaster(int num_tasks, std::vector<VehicleClass> classes, const RouteBoundOptions& options,
              RouteBoundResult& result)
      : num_tasks_(num_tasks), classes_(std::move(classes)), options_(options), result_(result) {}

  // Adds a column to the pool unless one with the same class and visits is as short.
  void offer(int cls, std::vector<int> tasks, double duration) {
    std::vector<int> key = tasks;
    std::sort(key.begin(), key.end());
    key.push_back(-1 - cls);
    const auto it = index_.find(key);
    if (it != index_.end()) {
      Column& c = pool_[static_cast<std::size_t>(it->second)];
      if (duration < c.duration) c = {cls, std::move(tasks), duration};
      return;
    }
    index_.emplace(std::move(key), static_cast<int>(pool_.size()));
    pool_.push_back({cls, std::move(tasks), duration});
  }

  void seed(const RoutingSolution& s) {
    for (std::size_t k = 0; k < s.tours.size(); ++k) {
      const int cls = class_of_[k];
      seed_tours_.push_back({cls, s.tours[k], 0.0});
    }
  }

  [[nodiscard]] const VehicleClass& cls(int c) const {
    return classes_[static_cast<std::size_t>(c)];
  }

  void set_class_of(std::vector<int> class_of) { class_of_ = std::move(class_of); }

  // Is there a fractional cover by routes of duration <= T (Covered), a proof that there is
  // none (Proven), or neither (Unknown: stopped, or the pricing's bounds too loose)?
  Probe probe(double T, const Termination& stop) {
    const double cap = T * (1.0 + 1e-12) + 1e-12;
    const int n = num_tasks_;
    const int C = static_cast<int>(classes_.size());
    add_seed_columns(cap);
    // Every task needs a route within T; one that has none proves T infeasible.
    for (int t = 0; t < n; ++t) {
      bool any = false;
      for (int c = 0; c < C; ++c) {
        const int l = cls(c).local[static_cast<std::size_t>(t)];
        if (l < 0) continue;
        const double d = cls(c).net.duration({l});
        if (d <= cap) {
          offer(c, {t}, d);
          any = true;
        }
      }
      if (!any) return Probe::Proven;
    }

    OsiClpSolverInterface si;
    si.messageHandler()->setLogLevel(0);
    si.getModelPtr()->messageHandler()->setLogLevel(0);
    si.setHintParam(OsiDoReducePrint, true, OsiHintTry);
    const double inf = si.getInfinity();
    for (int t = 0; t < n; ++t) si.addRow(CoinPackedVector(), 1.0, inf);
    for (int c = 0; c < C; ++c) si.addRow(CoinPackedVector(), 0.0, inf);
    {
      CoinPackedVector tcol;
      for (int c = 0; c < C; ++c) tcol.insert(n + c, static_cast<double>(cls(c).count));
      si.addCol(tcol, 0.0, inf, 1.0);
    }
    auto add_column = [&](const Column& col) {
      // A repeated task (an ng-route's) counts as often as it is visited.
      std::map<int, double> visits;
      for (int t : col.tasks) visits[t] += 1.0;
      CoinPackedVector v;
      for (const auto& [t, count] : visits) v.insert(t, count);
      v.insert(n + col.cls, -1.0);
      si.addCol(v, 0.0, inf, 0.0);
    };
    for (const Column& col : pool_)
      if (col.duration <= cap) add_column(col);
    limit_clp(si, stop);
    si.initialSolve();

    // Wentges' dual smoothing: price at alpha * (the prizes of the best certificate so far)
    // + (1 - alpha) * (the master's duals); a priced route is a column if the master's duals
    // price it out. The certificate holds for whatever prizes it is computed at.
    const std::size_t rows = static_cast<std::size_t>(n + C);
    // The centre starts at the previous target's best prizes: a certificate at any T.
    std::vector<double> out(rows), in(rows), center = center_;
    double best_ratio = 0.0;
    for (;;) {
      if (!si.isProvenOptimal() || stop.should_stop()) return Probe::Unknown;
      const double t_master = si.getObjValue();
      if (t_master <= 1.0 + 1e-9) return Probe::Covered;
      const double* dual = si.getRowPrice();
      for (std::size_t r = 0; r < rows; ++r) out[r] = std::max(0.0, dual[r]);
      int added = 0;
      bool exact = true;
      const bool have_center = !center.empty();
      for (int pass = 0; pass < 3 && added == 0; ++pass) {
        // 0: smoothed prizes, a quick labelling; 1: smoothed, the full labelling (its bound is
        // the certificate that counts); 2: the master's own duals, full (a smoothed search may
        // miss what they price out: Wentges' misprice).
        const double alpha = have_center && pass < 2 ? options_.smoothing : 0.0;
        if (pass == 2 && !have_center) break;  // pass 1 was at the duals already
        for (std::size_t r = 0; r < rows; ++r)
          in[r] = alpha > 0.0 ? alpha * center[r] + (1.0 - alpha) * out[r] : out[r];
        PricingOptions po = options_.pricing;
        if (pass == 0) {
          po.max_labels = std::min(po.max_labels, options_.quick_labels);
          po.bidirectional = false;
        }
        double sum_pi = 0.0, denominator = 0.0;
        for (int t = 0; t < n; ++t) sum_pi += in[static_cast<std::size_t>(t)];
        exact = true;
        for (int c = 0; c < C; ++c) {
          const double mu_in = in[static_cast<std::size_t>(n + c)];
          const double mu_out = out[static_cast<std::size_t>(n + c)];
          PricingResult pr = price_routes(cls(c).net, in, T, std::min(mu_in, mu_out), po, stop);
          ++result_.pricings;
          result_.labels += pr.labels;
          exact = exact && pr.exact;
          denominator += cls(c).count * pr.upper;
          for (PricedRoute& r : pr.routes) {
            double prize_out = 0.0;
            for (int t : r.tasks) prize_out += out[static_cast<std::size_t>(t)];
            if (!(prize_out > mu_out + 1e-9 * std::max(1.0, mu_out))) continue;
            Column col{c, std::move(r.tasks), r.duration};
            add_column(col);
            ++added;
            ++result_.columns;
            offer(col.cls, col.tasks, col.duration);
          }
        }
        if (stop.should_stop()) return Probe::Unknown;
        if (pass >= 1) result_.pricing_exact = result_.pricing_exact && exact;
        // The certificate: the prizes scaled by 1 / sum_c m_c M_c are dual feasible.
        const double ratio = denominator > 0.0 ? sum_pi / denominator : 0.0;
        if (ratio > best_ratio || center.empty()) {
          best_ratio = std::max(best_ratio, ratio);
          center.assign(in.begin(), in.end());
          center_ = center;
        }
        if (ratio > 1.0 + 1e-9) return Probe::Proven;
      }
      if (added == 0) return exact ? Probe::Covered : Probe::Unknown;
      limit_clp(si, stop);
      si.setHintParam(OsiDoDualInResolve, false, OsiHintDo);  // columns added: primal warm start
      si.resolve();
    }
  }

 private:
  // The seed's tours, cut into consecutive pieces that fit T.
  void add_seed_columns(double cap) {
    for (const Column& tour : seed_tours_) {
      const VehicleClass& vc = cls(tour.cls);
      std::vector<int> piece, locals;
      for (int t : tour.tasks) {
        const int l = vc.local[static_cast<std::size_t>(t)];
        if (l < 0) continue;
        locals.push_back(l);
        if (vc.net.duration(locals) > cap) {
          locals.pop_back();
          if (!piece.empty()) offer(tour.cls, piece, vc.net.duration(locals));
          piece.clear();
          locals.assign(1, l);
          if (vc.net.duration(locals) > cap) {
            locals.clear();
            continue;
          }
        }
        piece.push_back(t);
      }
      if (!piece.empty()) offer(tour.cls, piece, vc.net.duration(locals));
    }
  }

  int num_tasks_;
  std::vector<VehicleClass> classes_;
  std::vector<int> class_of_;
  const RouteBoundOptions& options_;
  RouteBoundResult& result_;
  std::vector<Column> pool_;
  std::map<std::vector<int>, int> index_;
  std::vector<Column> seed_tours_;
  std::vector<double> center_;  // the best certificate's prizes (and class duals) so far
};

}  // namespace

RouteBoundResult route_bound(const RoutingProblem& p, double lower, double upper,
                             const RoutingSolution& seed, const RouteBoundOptions& options,
                             const Termination& stop) {
  RouteBoundResult res;
  res.bound = lower;
  res.covered_at = std::numeric_limits<double>::infinity();
  const int K = p.num_vehicles(), n = p.num_tasks();
  std::vector<VehicleClass> classes;
  std::vector<int> class_of(static_cast<std::size_t>(K), -1);
  for (int k = 0; k < K; ++k) {
    for (std::size_t c = 0; c < classes.size() && class_of[static_cast<std::size_t>(k)] < 0; ++c) {
      const VehicleData& a = p.vehicle(classes[c].representative);
      const VehicleData& b = p.vehicle(k);
      if (p.identical() || (a.travel == b.travel && a.eligible == b.eligible)) {
        class_of[static_cast<std::size_t>(k)] = static_cast<int>(c);
        ++classes[c].count;
      }
    }
    if (class_of[static_cast<std::size_t>(k)] >= 0) continue;
    auto net = RouteNetwork::build(p, k, stop);
    if (!net) {
      res.status = stop.status_if_stopped(SolveStatus::TimeLimit);
      return res;
    }
    VehicleClass vc{k, 1, std::move(*net), std::vector<int>(static_cast<std::size_t>(n), -1)};
    for (int l = 1; l < vc.net.size(); ++l) vc.local[static_cast<std::size_t>(vc.net.task(l))] = l;
    class_of[static_cast<std::size_t>(k)] = static_cast<int>(classes.size());
    classes.push_back(std::move(vc));
  }
  RouteMaster master(p.num_tasks(), std::move(classes), options, res);
  master.set_class_of(class_of);
  if (static_cast<int>(seed.tours.size()) == K) master.seed(seed);

  // Low targets first (short routes: quick pricing, and far from the LP's limit, quick
  // proofs) until a target is not proven; then bisection. A probe gets at most 40 % of the
  // time left, so a target too hard to settle gives way to a lower one.
  double lo = lower, hi = upper;
  bool bisect = false;
  bool undecided = false;  // a probe ran out of time: above its target nothing was decided
  while (hi - lo > options.precision * hi) {
    if (stop.should_stop()) break;
    const double T = lo + (bisect ? 0.5 : 0.25) * (hi - lo);
    ++res.probes;
    const Termination probe_stop =
        Termination::after_seconds(0.4 * stop.remaining_seconds()) || stop;
    const Probe r = master.probe(T, probe_stop);
    if (r == Probe::Proven) {
      ++res.proofs;
      lo = T;
    } else {
      if (r == Probe::Unknown && stop.should_stop()) break;
      if (r == Probe::Covered) res.covered_at = std::min(res.covered_at, T);
      undecided = undecided || r == Probe::Unknown;
      hi = T;
      bisect = true;
    }
  }
  res.bound = std::max(lower, lo);
  res.status = hi - lo <= options.precision * hi && !undecided && !stop.should_stop()
                   ? SolveStatus::Optimal
                   : stop.status_if_stopped(SolveStatus::Feasible);
  return res;
}

}  // namespace duet
