#include "solvers/bounds/formulation.hpp"

#include <CoinPackedMatrix.hpp>
#include <CoinPackedVector.hpp>
#include <OsiRowCut.hpp>
#include <OsiSolverInterface.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>

#include "solvers/bounds/maxflow.hpp"

namespace duet {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Largest violation of d(a,c) <= d(a,b) + d(b,c) over vehicle 0's matrix (0 if metric), or
// +infinity as soon as it exceeds `enough` or `stop` fires: O(n^3), so a large problem may not
// finish it, and then the vehicles are not forced (weaker, still valid).
double triangle_violation(const RoutingProblem& p, double enough, const Termination& stop) {
  const int m = p.num_tasks() + 1;
  const auto& d = p.vehicle(0).travel;
  double worst = 0.0;
  for (int a = 0; a < m; ++a) {
    if (stop.should_stop()) return kInf;
    const double* ra = d[static_cast<std::size_t>(a)].data();
    for (int b = 0; b < m; ++b) {
      if (b == a) continue;
      const double* rb = d[static_cast<std::size_t>(b)].data();
      // max over c != a, b of d(a,c) - d(b,c), then - d(a,b) (the diagonal is not a distance)
      const int lo = std::min(a, b), hi = std::max(a, b);
      double gap = -kInf;
      for (int c = 0; c < lo; ++c) gap = std::max(gap, ra[c] - rb[c]);
      for (int c = lo + 1; c < hi; ++c) gap = std::max(gap, ra[c] - rb[c]);
      for (int c = hi + 1; c < m; ++c) gap = std::max(gap, ra[c] - rb[c]);
      worst = std::max(worst, gap - ra[b]);
    }
    if (worst > enough) return kInf;
  }
  return worst;
}
}  // namespace

RoutingFormulation::RoutingFormulation(const RoutingProblem& p, double z_upper,
                                       bool symmetry_breaking, const Termination& stop)
    : p_(&p), z_upper_(z_upper), symmetry_(symmetry_breaking && p.identical()) {
  const auto start = std::chrono::steady_clock::now();
  const int K = p.num_vehicles(), n = p.num_tasks();
  int col = 1;  // column 0 = z
  nodes_.resize(static_cast<std::size_t>(K));
  local_.resize(static_cast<std::size_t>(K));
  x_col_.resize(static_cast<std::size_t>(K));
  cost_.resize(static_cast<std::size_t>(K));
  y_col_.resize(static_cast<std::size_t>(K));
  u_col_.resize(static_cast<std::size_t>(K));
  bool all_eligible = true;
  for (int k = 0; k < K; ++k) {
    if (stop.should_stop()) return;  // complete() stays false
    auto& nodes = nodes_[static_cast<std::size_t>(k)];
    auto& local = local_[static_cast<std::size_t>(k)];
    local.assign(static_cast<std::size_t>(n + 1), -1);
    nodes.push_back(0);
    local[0] = 0;
    for (int t = 0; t < n; ++t) {
      if (p.eligible(k, t)) {
        local[static_cast<std::size_t>(t + 1)] = static_cast<int>(nodes.size());
        nodes.push_back(t + 1);
      } else {
        all_eligible = false;
      }
    }
    const int m = static_cast<int>(nodes.size());
    auto& xc = x_col_[static_cast<std::size_t>(k)];
    auto& cc = cost_[static_cast<std::size_t>(k)];
    xc.assign(static_cast<std::size_t>(m * m), -1);
    cc.assign(static_cast<std::size_t>(m * m), 0.0);
    for (int a = 0; a < m; ++a) {
      if (stop.should_stop()) return;  // complete() stays false
      for (int b = a + 1; b < m; ++b) {
        const int na = nodes[static_cast<std::size_t>(a)], nb = nodes[static_cast<std::size_t>(b)];
        const double c = std::min(p.travel(k, na, nb), p.travel(k, nb, na));
        xc[static_cast<std::size_t>(a * m + b)] = xc[static_cast<std::size_t>(b * m + a)] = col++;
        cc[static_cast<std::size_t>(a * m + b)] = cc[static_cast<std::size_t>(b * m + a)] = c;
      }
    }
    auto& yc = y_col_[static_cast<std::size_t>(k)];
    yc.assign(static_cast<std::size_t>(m), -1);
    for (int a = 1; a < m; ++a) yc[static_cast<std::size_t>(a)] = col++;
    u_col_[static_cast<std::size_t>(k)] = col++;
  }
  num_cols_ = col;
  assignment_col_.assign(static_cast<std::size_t>(num_cols_), 0);
  for (int k = 0; k < K; ++k) {
    for (int y : y_col_[static_cast<std::size_t>(k)])
      if (y >= 0) assignment_col_[static_cast<std::size_t>(y)] = 1;
    assignment_col_[static_cast<std::size_t>(u_col_[static_cast<std::size_t>(k)])] = 1;
  }
  if (p.identical() && all_eligible && n >= K && K > 1) {
    double scale = 0.0;
    for (int a = 0; a <= n; ++a)
      for (int b = 0; b <= n; ++b) scale = std::max(scale, p.travel(0, a, b));
    const double enough = 1e-9 * std::max(1.0, scale);
    // At most a fifth of the time left: on a large problem a weaker LP is better than none.
    const double v = triangle_violation(
        p, enough, Termination::after_seconds(0.2 * stop.remaining_seconds()) || stop);
    if (v <= enough) {
      force_all_ = true;
      slack_ = 2.0 * K * (n + 1) * v;
    }
  }
  complete_ = true;
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int RoutingFormulation::x_index(int k, int la, int lb) const {
  const int m = static_cast<int>(nodes_[static_cast<std::size_t>(k)].size());
  return x_col_[static_cast<std::size_t>(k)][static_cast<std::size_t>(la * m + lb)];
}

bool RoutingFormulation::load(OsiSolverInterface& si, bool integer, const Termination& stop) const {
  // Allocating the column bounds alone (3 x 8 B a column, not interruptible) takes about as
  // long as building the formulation did (2 000 nodes, 2 vehicles: 0.3 s each here).
  if (!complete_ || stop.should_stop() || stop.remaining_seconds() < 2.0 * build_seconds_)
    return false;
  const auto arrays_start = std::chrono::steady_clock::now();
  const RoutingProblem& p = *p_;
  const int K = p.num_vehicles(), n = p.num_tasks();
  std::vector<double> lo(static_cast<std::size_t>(num_cols_), 0.0),
      up(static_cast<std::size_t>(num_cols_), 1.0), obj(static_cast<std::size_t>(num_cols_), 0.0);
  obj[0] = 1.0;
  up[0] = z_upper_;
  for (int k = 0; k < K; ++k) {
    const int m = static_cast<int>(nodes_[static_cast<std::size_t>(k)].size());
    for (int b = 1; b < m; ++b) up[static_cast<std::size_t>(x_index(k, 0, b))] = 2.0;
    if (force_all_) lo[static_cast<std::size_t>(u_col_[static_cast<std::size_t>(k)])] = 1.0;
  }
  // Row-major arrays, handed to CLP in one piece (appending rows to a CoinPackedMatrix one
  // by one copies the whole matrix each time: quadratic on large problems).
  std::vector<CoinBigIndex> starts;
  std::vector<int> lengths, indices;
  std::vector<double> elements, rlo, rup;
  auto entry = [&](int col, double value) {
    indices.push_back(col);
    elements.push_back(value);
  };
  auto row = [&](double l, double u) {  // closes the row of the entries since the last one
    const CoinBigIndex begin = starts.empty() ? 0 : starts.back() + lengths.back();
    starts.push_back(begin);
    lengths.push_back(static_cast<int>(static_cast<CoinBigIndex>(indices.size()) - begin));
    rlo.push_back(l);
    rup.push_back(u);
  };
  for (int t = 0; t < n; ++t) {  // assignment
    for (int k = 0; k < K; ++k) {
      const int l = local_[static_cast<std::size_t>(k)][static_cast<std::size_t>(t + 1)];
      if (l >= 0) entry(y_col_[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)], 1.0);
    }
    row(1.0, 1.0);
  }
  for (int k = 0; k < K; ++k) {
    const auto& nodes = nodes_[static_cast<std::size_t>(k)];
    const auto& yc = y_col_[static_cast<std::size_t>(k)];
    const int m = static_cast<int>(nodes.size());
    const int u = u_col_[static_cast<std::size_t>(k)];
    for (int a = 0; a < m; ++a) {  // degrees
      if (stop.should_stop()) return false;
      for (int b = 0; b < m; ++b)
        if (b != a) entry(x_index(k, a, b), 1.0);
      entry(a == 0 ? u : yc[static_cast<std::size_t>(a)], -2.0);
      row(0.0, 0.0);
    }
    for (int a = 1; a < m; ++a) {  // y <= u
      entry(yc[static_cast<std::size_t>(a)], 1.0);
      entry(u, -1.0);
      row(-kInf, 0.0);
    }
    // makespan
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        entry(x_index(k, a, b),
              cost_[static_cast<std::size_t>(k)][static_cast<std::size_t>(a * m + b)]);
    for (int a = 1; a < m; ++a) {
      const double w = p.work(nodes[static_cast<std::size_t>(a)] - 1);
      if (w != 0.0) entry(yc[static_cast<std::size_t>(a)], w);
    }
    entry(0, -1.0);
    row(-kInf, 0.0);
  }
  if (symmetry_) {
    // Identical vehicles (same local numbering): vehicle k may serve task t only if
    // vehicle k-1 serves a task before t.
    for (int k = 1; k < K; ++k)
      for (int t = 0; t < n; ++t) {
        if (stop.should_stop()) return false;
        entry(y_col_[static_cast<std::size_t>(k)][static_cast<std::size_t>(t + 1)], 1.0);
        for (int s = 0; s < t; ++s)
          entry(y_col_[static_cast<std::size_t>(k - 1)][static_cast<std::size_t>(s + 1)], -1.0);
        row(-kInf, 0.0);
      }
  }
  // From here nothing can be interrupted: the copy into a matrix, CLP's own copy and
  // transpose, its set-up before the first iteration. Measured on 2 000 nodes, 2 vehicles
  // (14 M nonzeros): the arrays above 4.1 s, the copy 1.9 s, CLP's load 7.3 s, then ~2 s to
  // the first iteration. Without time for that, the LP could only overrun the limit.
  const auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  if (stop.should_stop() || stop.remaining_seconds() < 3.0 * since(arrays_start)) return false;
  const auto copy_start = std::chrono::steady_clock::now();
  const CoinPackedMatrix rows(false, num_cols_, static_cast<int>(starts.size()),
                              static_cast<CoinBigIndex>(indices.size()), elements.data(),
                              indices.data(), starts.data(), lengths.data());
  if (stop.should_stop() || stop.remaining_seconds() < 6.0 * since(copy_start)) return false;
  si.loadProblem(rows, lo.data(), up.data(), obj.data(), rlo.data(), rup.data());
  si.setObjSense(1.0);
  if (integer)
    for (int c = 1; c < num_cols_; ++c) si.setInteger(c);
  return true;
}

std::vector<OsiRowCut> RoutingFormulation::separate(const double* sol, double eps,
                                                    const Termination& stop) const {
  std::vector<OsiRowCut> cuts;
  const int K = p_->num_vehicles();
  for (int k = 0; k < K && !stop.should_stop(); ++k) {
    const int m = static_cast<int>(nodes_[static_cast<std::size_t>(k)].size());
    const auto& yc = y_col_[static_cast<std::size_t>(k)];
    auto xval = [&](int a, int b) { return sol[x_index(k, a, b)]; };
    DenseMaxFlow base(m);
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        if (xval(a, b) > 1e-12) base.add_undirected(a, b, xval(a, b));
    std::set<std::vector<int>> seen;
    for (int i = 1; i < m; ++i) {
      const double yi = sol[yc[static_cast<std::size_t>(i)]];
      if (yi <= eps) continue;
      if (stop.should_stop()) break;  // one min cut per task: a round can be long
      DenseMaxFlow flow = base;
      const double f = flow.solve(i, 0);
      if (f >= 2.0 * yi - eps) continue;
      const auto& side = flow.source_side();
      std::vector<int> S;
      for (int a = 1; a < m; ++a)
        if (side[static_cast<std::size_t>(a)]) S.push_back(a);
      // The cut value recomputed from x itself (not the flow) decides.
      double cut_value = 0.0;
      int best = i;
      for (int a : S) {
        if (sol[yc[static_cast<std::size_t>(a)]] > sol[yc[static_cast<std::size_t>(best)]])
          best = a;
        for (int b = 0; b < m; ++b)
          if (!side[static_cast<std::size_t>(b)]) cut_value += xval(a, b);
      }
      const double ybest = sol[yc[static_cast<std::size_t>(best)]];
      if (cut_value >= 2.0 * ybest - eps) continue;
      if (!seen.insert(S).second) continue;
      const std::size_t s = S.size();
      const std::size_t inner = s * (s - 1) / 2, boundary = s * (static_cast<std::size_t>(m) - s);
      CoinPackedVector v;
      OsiRowCut cut;
      if (inner + s <= boundary + 1) {
        // x(E(S)) <= sum_{a in S} y_a - y_best  (equal to the boundary form given degrees)
        for (std::size_t ia = 0; ia < s; ++ia)
          for (std::size_t ib = ia + 1; ib < s; ++ib) v.insert(x_index(k, S[ia], S[ib]), 1.0);
        for (int a : S)
          if (a != best) v.insert(yc[static_cast<std::size_t>(a)], -1.0);
        cut.setLb(-kInf);
        cut.setUb(0.0);
      } else {
        // x(delta(S)) >= 2 y_best
        for (int a : S)
          for (int b = 0; b < m; ++b)
            if (!side[static_cast<std::size_t>(b)]) v.insert(x_index(k, a, b), 1.0);
        v.insert(yc[static_cast<std::size_t>(best)], -2.0);
        cut.setLb(0.0);
        cut.setUb(kInf);
      }
      cut.setRow(v);
      cut.setGloballyValid(true);
      cuts.push_back(cut);
    }
  }
  return cuts;
}

RoutingSolution RoutingFormulation::canonical(const RoutingSolution& given) const {
  RoutingSolution s = given;
  if (force_all_) {
    // Give every empty vehicle a task from a tour with >= 2 tasks (the move behind
    // forces_all_vehicles); take the task whose removal shortens its tour most.
    for (auto& empty : s.tours) {
      if (!empty.empty()) continue;
      int from = -1, pos = -1, k = 0;
      double gain = -std::numeric_limits<double>::infinity();
      for (auto& tour : s.tours) {
        const int m = static_cast<int>(tour.size());
        for (int i = 0; m >= 2 && i < m; ++i) {
          const int a = i == 0 ? 0 : tour[static_cast<std::size_t>(i - 1)] + 1;
          const int b = i + 1 == m ? 0 : tour[static_cast<std::size_t>(i + 1)] + 1;
          const int t = tour[static_cast<std::size_t>(i)] + 1;
          const double g = p_->travel(0, a, t) + p_->travel(0, t, b) - p_->travel(0, a, b);
          if (g > gain) {
            gain = g;
            from = k;
            pos = i;
          }
        }
        ++k;
      }
      auto& donor = s.tours[static_cast<std::size_t>(from)];
      empty.push_back(donor[static_cast<std::size_t>(pos)]);
      donor.erase(donor.begin() + pos);
    }
  }
  if (symmetry_) {
    // Identical vehicles: order tours by smallest task, empty tours last.
    auto key = [](const std::vector<int>& t) {
      return t.empty() ? std::numeric_limits<int>::max() : *std::min_element(t.begin(), t.end());
    };
    std::stable_sort(s.tours.begin(), s.tours.end(),
                     [&](const auto& a, const auto& b) { return key(a) < key(b); });
  }
  return s;
}

std::vector<double> RoutingFormulation::encode(const RoutingSolution& given) const {
  const RoutingSolution s = canonical(given);
  const int K = p_->num_vehicles();
  std::vector<double> x(static_cast<std::size_t>(num_cols_), 0.0);
  double z = 0.0;
  for (int k = 0; k < K; ++k) {
    const auto& tour = s.tours[static_cast<std::size_t>(k)];
    if (tour.empty()) continue;
    const auto& local = local_[static_cast<std::size_t>(k)];
    const int m = static_cast<int>(nodes_[static_cast<std::size_t>(k)].size());
    x[static_cast<std::size_t>(u_col_[static_cast<std::size_t>(k)])] = 1.0;
    double time = 0.0;
    int at = 0;
    auto use = [&](int la, int lb) {
      x[static_cast<std::size_t>(x_index(k, la, lb))] += 1.0;
      time += cost_[static_cast<std::size_t>(k)][static_cast<std::size_t>(la * m + lb)];
    };
    for (int t : tour) {
      const int l = local[static_cast<std::size_t>(t + 1)];
      x[static_cast<std::size_t>(
          y_col_[static_cast<std::size_t>(k)][static_cast<std::size_t>(l)])] = 1.0;
      time += p_->work(t);
      use(at, l);
      at = l;
    }
    use(at, 0);
    z = std::max(z, time);
  }
  x[0] = z;
  return x;
}

std::optional<RoutingSolution> RoutingFormulation::decode(const double* sol) const {
  const int K = p_->num_vehicles();
  RoutingSolution s;
  s.tours.resize(static_cast<std::size_t>(K));
  for (int k = 0; k < K; ++k) {
    const auto& nodes = nodes_[static_cast<std::size_t>(k)];
    const auto& yc = y_col_[static_cast<std::size_t>(k)];
    const int m = static_cast<int>(nodes.size());
    std::vector<int> assigned;
    for (int a = 1; a < m; ++a)
      if (sol[yc[static_cast<std::size_t>(a)]] > 0.5) assigned.push_back(a);
    if (assigned.empty()) continue;
    auto xr = [&](int a, int b) { return static_cast<int>(std::lround(sol[x_index(k, a, b)])); };
    auto& tour = s.tours[static_cast<std::size_t>(k)];
    std::vector<char> visited(static_cast<std::size_t>(m), 0);
    int prev = 0, at = -1;
    for (int b = 1; b < m; ++b)
      if (xr(0, b) > 0) {
        at = b;
        break;
      }
    while (at > 0) {
      if (visited[static_cast<std::size_t>(at)]) return std::nullopt;
      visited[static_cast<std::size_t>(at)] = 1;
      tour.push_back(nodes[static_cast<std::size_t>(at)] - 1);
      int next = -1;
      if (xr(at, 0) == 2) next = 0;
      for (int b = 0; b < m && next < 0; ++b)
        if (b != at && b != prev && xr(at, b) > 0) next = b;
      if (next < 0 && xr(at, 0) > 0) next = 0;
      if (next < 0) return std::nullopt;
      prev = at;
      at = next;
    }
    if (tour.size() != assigned.size()) return std::nullopt;
    for (int a : assigned)
      if (!visited[static_cast<std::size_t>(a)]) return std::nullopt;
  }
  return s;
}

double safe_dual_bound(const OsiSolverInterface& si) {
  const int nr = si.getNumRows(), nc = si.getNumCols();
  const double* price = si.getRowPrice();
  const double* rlo = si.getRowLower();
  const double* rup = si.getRowUpper();
  const double* clo = si.getColLower();
  const double* cup = si.getColUpper();
  const double* obj = si.getObjCoefficients();
  const double big = si.getInfinity();
  std::vector<double> y(static_cast<std::size_t>(nr), 0.0);
  double sum = 0.0, magnitude = 0.0;
  for (int r = 0; r < nr; ++r) {
    const double pr = price[r];
    double term = 0.0;
    if (pr > 0.0 && rlo[r] > -big) {
      y[static_cast<std::size_t>(r)] = pr;
      term = pr * rlo[r];
    } else if (pr < 0.0 && rup[r] < big) {
      y[static_cast<std::size_t>(r)] = pr;
      term = pr * rup[r];
    }
    sum += term;
    magnitude += std::abs(term);
  }
  const CoinPackedMatrix* cols = si.getMatrixByCol();
  const double* el = cols->getElements();
  const int* ind = cols->getIndices();
  const CoinBigIndex* start = cols->getVectorStarts();
  const int* len = cols->getVectorLengths();
  for (int c = 0; c < nc; ++c) {
    double d = obj[c];
    for (CoinBigIndex e = start[c]; e < start[c] + len[c]; ++e)
      d -= el[e] * y[static_cast<std::size_t>(ind[e])];
    double work = std::abs(obj[c]);  // size of the reduced-cost computation, for rounding
    for (CoinBigIndex e = start[c]; e < start[c] + len[c]; ++e)
      work += std::abs(el[e] * y[static_cast<std::size_t>(ind[e])]);
    const double reach = std::max(std::abs(clo[c]) < big ? std::abs(clo[c]) : 0.0,
                                  std::abs(cup[c]) < big ? std::abs(cup[c]) : 0.0);
    magnitude += work * reach;
    double term = 0.0;
    if (d > 0.0) {
      if (clo[c] <= -big) return -kInf;
      term = d * clo[c];
    } else if (d < 0.0) {
      if (cup[c] >= big) return -kInf;
      term = d * cup[c];
    }
    sum += term;
    magnitude += std::abs(term);
  }
  return sum - 1e-9 * magnitude - 1e-9;
}

}  // namespace duet
