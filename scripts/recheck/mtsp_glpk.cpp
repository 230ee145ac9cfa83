// mtsp_glpk: an independent re-check of min-max multiple TSP optimality claims with GLPK.
//
// Written from the problem definition alone (no code of duet's solvers, model or app): a
// TSPLIB EUC_2D file, node 1 the depot, the other nodes customers, m identical vehicles,
// exact Euclidean distances (sqrt in double, not TSPLIB's nint), each customer served once,
// every tour starts and ends at the depot, a one-customer tour is 2 d(1, c), an unused
// vehicle has length 0, and the makespan (longest tour) is minimised.
//
//   mtsp_glpk FILE.tsp M CLAIM [--time-limit S] [--tol T] [--verbose]
//   mtsp_glpk FILE.tsp M --brute-force      (exact enumeration for at most 12 customers)
//   --no-symmetry, --no-edge-elimination    (tests: drop reductions (7) or (8))
//
// It proves, or fails to prove, that no plan has makespan <= T' = CLAIM (1 - tol). The
// default tol is 1e-5: a claim printed to 6 significant digits may sit up to 5e-6 (relative)
// above the true optimum, and such a claim must still be confirmed rather than "refuted" by
// the optimum itself; and T' must lie below the optimum by clearly more than GLPK's primal
// feasibility tolerance (1e-7 relative), or GLPK could accept the optimal plan as meeting
// z <= T'. tol must lie in [1e-6, 0.1]. "proven" thus means OPT > CLAIM (1 - tol); together
// with a plan of makespan CLAIM it confirms optimality to a relative 1e-5. Give claims
// rounded down (or to 7+ digits): a claim rounded up by more than tol is refuted by a plan
// only marginally below it, which is correct but says little.
//
// The model (vehicles k = 0..m-1, customers i = 1..n-1 in file order, edges e = {i, j}):
//   x[k][e]  in {0,1} for customer edges, in {0,1,2} for depot edges (2: one-customer tour)
//   y[k][i]  in {0,1}: vehicle k serves customer i;  L[k] >= 0 its tour length;  z makespan
//   min z  s.t.
//   (1) sum_k y[k][i] = 1                          every customer served once
//   (2) x[k](delta(i)) = 2 y[k][i]                 degree 2 on served customers, 0 elsewhere
//   (3) x[k](delta(depot)) = 2                     every vehicle used (see (A))
//   (4) L[k] = sum_e d_e x[k][e],  L[k] <= z
//   (5) L[k] >= 2 d(depot, i) y[k][i]              the tour is a closed walk through i
//   (6) max_i 2 d(depot, i) <= z <= T'             the farthest round trip; the claim's cut
//   (7) y[k][i] = 0 for i <= k, and for k >= 1:
//       sum_{k' >= k} y[k'][i] <= sum_{j < i} y[k-1][j]            symmetry (see (B))
//   (8) x[k][ij] = 0 if d(depot,i) + d(i,j) + d(j,depot) > T'      (see (C))
//   lazily, in the GLP_IROWGEN callback:
//   (9) x[k][ij] <= y[k][i]                        (GSEC (10) for S = {i, j})
//  (10) x[k](delta(S)) >= 2 y[k][i] for customer sets S and i in S (generalised subtour
//       elimination), or the equivalent x[k](E(S)) <= sum_{j in S} y[k][j] - y[k][i] when
//       that row is shorter; separated exactly on integer LP solutions and by max-flow min
//       cuts (Dinic, every served customer against the depot) on fractional ones.
// An integer point of (1)-(4), (9), (10) is exactly one depot cycle per vehicle (or a depot
// double edge), covering the customers once, with z >= every tour's length.
//
// Why the extra constraints keep every plan of makespan <= T' (up to relabelling):
// (A) If n - 1 >= m, some optimal plan uses every vehicle: while a vehicle is unused, some
//     vehicle has >= 2 customers (else fewer than m customers); take one customer c off it
//     (shortcutting is no longer, by the triangle inequality) and give c its own tour of
//     2 d(depot, c) <= that vehicle's old length (its tour was a closed walk through c).
//     The makespan does not grow. With m > n - 1 vehicles, m - (n - 1) are unused anyway,
//     so the model uses m = n - 1.
// (B) Vehicles are identical, so any relabelling of a plan is a plan of the same makespan.
//     With every vehicle used the customer sets S_k are non-empty and disjoint, their
//     smallest customers distinct: relabel so that min S_0 < min S_1 < ... < min S_{m-1}.
//     Then min S_k >= k + 1, hence y[k][i] = 0 for i <= k; and if i is in S_k' for some
//     k' >= k >= 1, min S_{k-1} < min S_k' <= i, so vehicle k-1 serves a customer j < i.
// (C) A tour using edge {i, j} is depot -> ... -> i - j -> ... -> depot, at least
//     d(depot, i) + d(i, j) + d(j, depot) long by the triangle inequality; above T' no plan
//     of makespan <= T' uses it. (Kept with a 1e-9 relative margin against rounding.)
//
// Fixing z <= T' and proving infeasibility (rather than minimising z and reading the final
// bound) makes the proof a plain "every node LP is infeasible" argument, needs no incumbent
// and no gap tolerance, and lets (8) remove edges. GLPK still minimises z, so the best
// active node's LP value is a valid lower bound on the optimum while the search runs (it is
// reported when the time limit stops it). The search stops at the first integer solution:
// its tours are re-evaluated here in long double; below the claim they refute it.
// GLPK's presolver, own cuts and heuristics are off: only the rows above (and GLPK's bound
// propagation over them) prune the tree; "proven" needs glp_intopt's status GLP_NOFEAS.
//
// Output: one JSON line on stdout. "threshold" is T'; "lower_bound" is T' when proven (or
// the farthest round trip, if that alone exceeds T'), else the best active node's LP bound;
// "nodes" counts GLPK's subproblems, "cuts" the rows (9) and (10) added (a pool cut counts
// each time it enters another subtree); a refutation adds "makespan", "tour_lengths" and
// "tours" (TSPLIB node ids, depot left out). Exit 0 proven, 1 refuted, 2 unfinished (time
// limit or a GLPK failure, see "note"), 3 bad input (one line on stderr).

#include <glpk.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

constexpr int kProven = 0, kRefuted = 1, kUnfinished = 2, kBadInput = 3;

[[noreturn]] void bad_input(const std::string& what) {
  std::fprintf(stderr, "mtsp_glpk: %s\n", what.c_str());
  std::exit(kBadInput);
}

std::string trim(const std::string& s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// ---------------------------------------------------------------- instance

struct Instance {
  std::vector<double> x, y;  // index 0 is the depot (TSPLIB node 1)
  int size() const { return static_cast<int>(x.size()); }
};

bool parse_double(const std::string& s, double& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && std::isfinite(v);
}

bool parse_long(const std::string& s, long& v) {
  if (s.empty()) return false;
  char* end = nullptr;
  v = std::strtol(s.c_str(), &end, 10);
  return end == s.c_str() + s.size();
}

Instance read_tsplib(const std::string& path) {
  std::ifstream in(path);
  if (!in) bad_input(path + ": cannot read the file");
  long dim = -1;
  std::string type;
  bool coords = false;
  std::vector<char> seen;
  Instance inst;
  std::string line;
  long lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    line = trim(line);
    if (line.empty()) continue;
    if (line == "EOF") break;
    if (!coords) {
      if (line.rfind("NODE_COORD_SECTION", 0) == 0) {
        if (type != "EUC_2D")
          bad_input(path + ": EDGE_WEIGHT_TYPE is " + (type.empty() ? "missing" : type) +
                    ", not EUC_2D");
        if (dim < 1) bad_input(path + ": DIMENSION missing or below 1");
        coords = true;
        inst.x.assign(static_cast<size_t>(dim), 0.0);
        inst.y.assign(static_cast<size_t>(dim), 0.0);
        seen.assign(static_cast<size_t>(dim), 0);
        continue;
      }
      const auto colon = line.find(':');
      const std::string key = trim(line.substr(0, colon));
      const std::string value = colon == std::string::npos ? "" : trim(line.substr(colon + 1));
      if (key == "DIMENSION" && (!parse_long(value, dim) || dim < 1 || dim > 100000))
        bad_input(path + ": bad DIMENSION '" + value + "'");
      if (key == "EDGE_WEIGHT_TYPE") type = value;
      continue;
    }
    std::istringstream fields(line);
    std::string id_s, x_s, y_s;
    long id = 0;
    double x = 0, y = 0;
    if (!(fields >> id_s >> x_s >> y_s) || !parse_long(id_s, id) || !parse_double(x_s, x) ||
        !parse_double(y_s, y))
      bad_input(path + ":" + std::to_string(lineno) + ": bad coordinate line '" + line + "'");
    if (id < 1 || id > dim || seen[static_cast<size_t>(id - 1)])
      bad_input(path + ":" + std::to_string(lineno) + ": node id " + id_s +
                " out of range or repeated");
    seen[static_cast<size_t>(id - 1)] = 1;
    inst.x[static_cast<size_t>(id - 1)] = x;
    inst.y[static_cast<size_t>(id - 1)] = y;
  }
  if (!coords) bad_input(path + ": no NODE_COORD_SECTION (or not EUC_2D)");
  if (std::count(seen.begin(), seen.end(), 1) != dim)
    bad_input(path + ": fewer coordinate lines than DIMENSION");
  return inst;
}

// Exact Euclidean distance; long double for the re-evaluation of tours.
long double dist_ld(const Instance& in, int a, int b) {
  const long double dx = static_cast<long double>(in.x[a]) - in.x[b];
  const long double dy = static_cast<long double>(in.y[a]) - in.y[b];
  return std::sqrt(dx * dx + dy * dy);
}

// Length of a tour given as customer node indices (depot implicit at both ends).
long double tour_length(const Instance& in, const std::vector<int>& tour) {
  if (tour.empty()) return 0;
  long double len = dist_ld(in, 0, tour.front()) + dist_ld(in, tour.back(), 0);
  for (size_t t = 0; t + 1 < tour.size(); ++t) len += dist_ld(in, tour[t], tour[t + 1]);
  return len;
}

std::string tours_json(const std::vector<std::vector<int>>& tours) {
  std::string s = "[";
  for (size_t k = 0; k < tours.size(); ++k) {
    s += k ? ",[" : "[";
    for (size_t t = 0; t < tours[k].size(); ++t) {
      if (t) s += ',';
      s += std::to_string(tours[k][t] + 1);  // TSPLIB node ids
    }
    s += "]";
  }
  return s + "]";
}

// ---------------------------------------------------------------- brute force

// Held-Karp over all customer subsets, then the best split into at most m subsets. An
// independent oracle for the tests: no symmetry breaking, no "all vehicles used".
int brute_force(const std::string& file, const Instance& in, int m) {
  const int c = in.size() - 1;
  if (c > 12) bad_input("--brute-force handles at most 12 customers");
  const int full = (1 << c) - 1;
  const long double inf = std::numeric_limits<long double>::infinity();
  // path[mask][last]: shortest depot -> ... -> last path through exactly mask.
  std::vector<std::vector<long double>> path(full + 1, std::vector<long double>(c, inf));
  std::vector<std::vector<int>> prev(full + 1, std::vector<int>(c, -1));
  for (int i = 0; i < c; ++i) path[1 << i][i] = dist_ld(in, 0, i + 1);
  for (int mask = 1; mask <= full; ++mask)
    for (int last = 0; last < c; ++last) {
      if (!(mask >> last & 1) || path[mask][last] == inf) continue;
      for (int nxt = 0; nxt < c; ++nxt) {
        if (mask >> nxt & 1) continue;
        const long double v = path[mask][last] + dist_ld(in, last + 1, nxt + 1);
        if (v < path[mask | 1 << nxt][nxt]) {
          path[mask | 1 << nxt][nxt] = v;
          prev[mask | 1 << nxt][nxt] = last;
        }
      }
    }
  std::vector<long double> tsp(full + 1, 0);
  std::vector<int> tsp_last(full + 1, -1);
  for (int mask = 1; mask <= full; ++mask) {
    tsp[mask] = inf;
    for (int last = 0; last < c; ++last)
      if (mask >> last & 1) {
        const long double v = path[mask][last] + dist_ld(in, last + 1, 0);
        if (v < tsp[mask]) tsp[mask] = v, tsp_last[mask] = last;
      }
  }
  // best[k][mask]: min makespan serving mask with k vehicles (some may stay unused).
  std::vector<std::vector<long double>> best(m + 1, std::vector<long double>(full + 1, inf));
  std::vector<std::vector<int>> pick(m + 1, std::vector<int>(full + 1, 0));
  best[0][0] = 0;
  for (int k = 1; k <= m; ++k)
    for (int mask = 0; mask <= full; ++mask) {
      best[k][mask] = best[k - 1][mask];  // vehicle k unused
      const int low = mask & -mask;
      for (int s = mask; s; s = (s - 1) & mask) {
        if (!(s & low)) continue;  // the subset holding the lowest customer: each split once
        const long double v = std::max(tsp[s], best[k - 1][mask ^ s]);
        if (v < best[k][mask]) best[k][mask] = v, pick[k][mask] = s;
      }
    }
  std::vector<std::vector<int>> tours;
  int mask = full;
  for (int k = m; k >= 1; --k) {
    const int s = pick[k][mask];
    if (!s) continue;
    std::vector<int> tour;
    for (int cur = s, last = tsp_last[s]; last >= 0;) {
      tour.push_back(last + 1);
      const int p = prev[cur][last];
      cur ^= 1 << last;
      last = p;
    }
    std::reverse(tour.begin(), tour.end());
    tours.push_back(tour);
    mask ^= s;
  }
  long double makespan = 0;
  for (const auto& t : tours) makespan = std::max(makespan, tour_length(in, t));
  std::printf("{\"file\":%s,\"vehicles\":%d,\"optimum\":%.15Lg,\"tours\":%s}\n",
              json_string(file).c_str(), m, best[m][full], tours_json(tours).c_str());
  if (std::fabs(makespan - best[m][full]) > 1e-9L * (1 + makespan)) {
    std::fprintf(stderr, "mtsp_glpk: brute force tours disagree with the DP value\n");
    return kUnfinished;
  }
  return kProven;
}

// ---------------------------------------------------------------- max flow

// Dinic on an undirected capacitated graph (each edge two opposite arcs of its capacity).
class MaxFlow {
 public:
  explicit MaxFlow(int n) : head_(n, -1), level_(n), it_(n) {}
  void add_edge(int u, int v, double cap) {
    arcs_.push_back({v, head_[u], cap, cap});
    head_[u] = static_cast<int>(arcs_.size()) - 1;
    arcs_.push_back({u, head_[v], cap, cap});
    head_[v] = static_cast<int>(arcs_.size()) - 1;
  }
  double run(int s, int t) {
    for (auto& a : arcs_) a.res = a.cap;
    double flow = 0;
    while (bfs(s, t)) {
      it_ = head_;
      for (double f; (f = dfs(s, t, std::numeric_limits<double>::infinity())) > 0;) flow += f;
    }
    return flow;
  }
  // Nodes reachable from s in the residual graph: the source side of a minimum cut.
  std::vector<char> source_side(int s) const {
    std::vector<char> in(head_.size(), 0);
    std::vector<int> stack{s};
    in[s] = 1;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int a = head_[u]; a >= 0; a = arcs_[a].next)
        if (arcs_[a].res > kEps && !in[arcs_[a].to])
          in[arcs_[a].to] = 1, stack.push_back(arcs_[a].to);
    }
    return in;
  }

 private:
  static constexpr double kEps = 1e-9;
  struct Arc {
    int to, next;
    double cap, res;
  };
  bool bfs(int s, int t) {
    std::fill(level_.begin(), level_.end(), -1);
    std::vector<int> queue{s};
    level_[s] = 0;
    for (size_t q = 0; q < queue.size(); ++q)
      for (int a = head_[queue[q]]; a >= 0; a = arcs_[a].next)
        if (arcs_[a].res > kEps && level_[arcs_[a].to] < 0) {
          level_[arcs_[a].to] = level_[queue[q]] + 1;
          queue.push_back(arcs_[a].to);
        }
    return level_[t] >= 0;
  }
  double dfs(int u, int t, double limit) {
    if (u == t) return limit;
    for (int& a = it_[u]; a >= 0; a = arcs_[a].next) {
      Arc& arc = arcs_[a];
      if (arc.res <= kEps || level_[arc.to] != level_[u] + 1) continue;
      if (const double f = dfs(arc.to, t, std::min(limit, arc.res)); f > 0) {
        arc.res -= f;
        arcs_[a ^ 1].res += f;
        return f;
      }
    }
    return 0;
  }
  std::vector<int> head_, level_, it_;
  std::vector<Arc> arcs_;
};

// ---------------------------------------------------------------- the model

struct Model {
  const Instance* in = nullptr;
  int n = 0, m = 0;  // nodes (depot 0), vehicles actually modelled
  double threshold = 0;
  std::vector<double> d;            // n*n, double, for the LP
  std::vector<std::vector<int>> x;  // [k][i*n+j] (both orders): column of x[k][ij], 0 = none
  std::vector<std::vector<int>> y;  // [k][i]: column of y[k][i], 0 = none
  std::vector<int> len;             // [k]: column of L[k]
  int z = 0;
  glp_prob* lp = nullptr;
  double dist(int i, int j) const { return d[static_cast<size_t>(i) * n + j]; }
  int xcol(int k, int i, int j) const { return x[k][static_cast<size_t>(i) * n + j]; }
};

// Builds rows (1)-(8); returns false when (6) is already empty (the farthest round trip
// exceeds T'), which proves the claim without any LP.
// Reductions (7) and (8) can be switched off (--no-symmetry, --no-edge-elimination) to test
// that they cut off no better plan.
struct Options {
  bool symmetry = true, edge_elimination = true;
};

bool build(Model& md, const Instance& in, int vehicles, double threshold, const Options& opt,
           double& round_trip) {
  const int n = in.size();
  md.in = &in;
  md.n = n;
  md.m = std::min(vehicles, n - 1);
  md.threshold = threshold;
  md.d.assign(static_cast<size_t>(n) * n, 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      md.d[static_cast<size_t>(i) * n + j] = std::hypot(in.x[i] - in.x[j], in.y[i] - in.y[j]);
  round_trip = 0;
  for (int i = 1; i < n; ++i) round_trip = std::max(round_trip, 2 * md.dist(0, i));
  if (round_trip > threshold) return false;

  glp_prob* lp = md.lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  const int m = md.m;
  md.x.assign(m, std::vector<int>(static_cast<size_t>(n) * n, 0));
  md.y.assign(m, std::vector<int>(n, 0));
  md.len.assign(m, 0);
  const double keep = opt.edge_elimination ? threshold * (1 + 1e-9)  // (8): clearly above T'
                                           : std::numeric_limits<double>::infinity();
  const int sym = opt.symmetry ? 1 : 0;  // (7) fixes y[k][i] = 0 for i <= k
  auto new_col = [&](int kind, int type, double lb, double ub) {
    const int c = glp_add_cols(lp, 1);
    glp_set_col_kind(lp, c, kind);
    glp_set_col_bnds(lp, c, type, lb, ub);
    return c;
  };
  md.z = new_col(GLP_CV, round_trip < threshold ? GLP_DB : GLP_FX, round_trip, threshold);
  glp_set_obj_coef(lp, md.z, 1.0);
  for (int k = 0; k < m; ++k) {
    for (int i = sym * k + 1; i < n; ++i) md.y[k][i] = new_col(GLP_BV, GLP_DB, 0, 1);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(i + 1, sym * k + 1); j < n; ++j) {
        if (i > 0 && (i <= sym * k || md.dist(0, i) + md.dist(i, j) + md.dist(j, 0) > keep))
          continue;
        const int c = i == 0 ? new_col(GLP_IV, GLP_DB, 0, 2) : new_col(GLP_BV, GLP_DB, 0, 1);
        md.x[k][static_cast<size_t>(i) * n + j] = md.x[k][static_cast<size_t>(j) * n + i] = c;
      }
    md.len[k] = new_col(GLP_CV, GLP_LO, 0, 0);
  }

  std::vector<int> ind{0};
  std::vector<double> val{0};
  auto row = [&](int type, double lb, double ub) {
    const int r = glp_add_rows(lp, 1);
    glp_set_mat_row(lp, r, static_cast<int>(ind.size()) - 1, ind.data(), val.data());
    glp_set_row_bnds(lp, r, type, lb, ub);
    ind.assign(1, 0);
    val.assign(1, 0);
  };
  auto term = [&](int col, double coef) {
    if (col) ind.push_back(col), val.push_back(coef);
  };
  for (int i = 1; i < n; ++i) {  // (1)
    for (int k = 0; k < m; ++k) term(md.y[k][i], 1);
    row(GLP_FX, 1, 1);
  }
  for (int k = 0; k < m; ++k) {
    for (int i = 1; i < n; ++i) {  // (2)
      if (!md.y[k][i]) continue;
      for (int j = 0; j < n; ++j) term(j == i ? 0 : md.xcol(k, i, j), 1);
      term(md.y[k][i], -2);
      row(GLP_FX, 0, 0);
    }
    for (int j = 1; j < n; ++j) term(md.xcol(k, 0, j), 1);  // (3)
    row(GLP_FX, 2, 2);
    for (int i = 0; i < n; ++i)  // (4) L[k] = sum d x
      for (int j = i + 1; j < n; ++j) term(md.xcol(k, i, j), md.dist(i, j));
    term(md.len[k], -1);
    row(GLP_FX, 0, 0);
    term(md.len[k], 1);  // (4) L[k] <= z
    term(md.z, -1);
    row(GLP_UP, 0, 0);
    for (int i = 1; i < n; ++i) {  // (5)
      if (!md.y[k][i]) continue;
      term(md.len[k], 1);
      term(md.y[k][i], -2 * md.dist(0, i));
      row(GLP_LO, 0, 0);
    }
    if (k == 0 || !opt.symmetry) continue;
    for (int i = k + 1; i < n; ++i) {  // (7)
      for (int kk = k; kk < m; ++kk) term(md.y[kk][i], 1);
      for (int j = 1; j < i; ++j) term(md.y[k - 1][j], -1);
      row(GLP_UP, 0, 0);
    }
  }
  return true;
}

// ---------------------------------------------------------------- branch and cut

struct Search {
  Model* md = nullptr;
  std::vector<double> v;  // current LP values by column
  struct Cut {
    int k;
    std::vector<int> set;  // customers of S
  };
  std::vector<Cut> pool;  // every GSEC found, re-offered to other subtrees (GLPK's are local)
  std::set<std::pair<int, std::vector<int>>> pooled;
  long gsec = 0, links = 0;
  int node = -1, rounds = 0, nodes = 0, active = 0;
  long lp_solves = 0;
  double bound = 0;
  bool verbose = false, found = false;
  std::chrono::steady_clock::time_point start, last_report;
  std::vector<int> ind;
  std::vector<double> val;
  std::vector<char> in_set;

  double xv(int k, int i, int j) const {
    const int c = md->xcol(k, i, j);
    return c ? v[c] : 0.0;
  }
  double yv(int k, int i) const { return md->y[k][i] ? v[md->y[k][i]] : 0.0; }

  void add_row(glp_prob* P, int type, double rhs) {
    const int r = glp_add_rows(P, 1);
    glp_set_mat_row(P, r, static_cast<int>(ind.size()) - 1, ind.data(), val.data());
    glp_set_row_bnds(P, r, type, rhs, rhs);
    ind.assign(1, 0);
    val.assign(1, 0);
  }

  // 2 max_{i in S} y[k][i] - x[k](delta(S)) and the maximising i; in_set marks S.
  double violation(int k, const std::vector<int>& set, int& rep) {
    const int n = md->n;
    double cut = 0, ymax = -1;
    for (const int i : set) {
      for (int j = 0; j < n; ++j)
        if (!in_set[j]) cut += xv(k, i, j);
      if (yv(k, i) > ymax) ymax = yv(k, i), rep = i;
    }
    return 2 * ymax - cut;
  }

  // Row (10) for S in vehicle k, in whichever form has fewer coefficients.
  void add_gsec(glp_prob* P, int k, const std::vector<int>& set, int rep) {
    const int n = md->n;
    long delta_nz = 1, inner_nz = static_cast<long>(set.size()) - 1;
    for (const int i : set)
      for (int j = 0; j < n; ++j)
        if (md->xcol(k, i, j)) (in_set[j] ? inner_nz : delta_nz) += 1;
    inner_nz -= (inner_nz - static_cast<long>(set.size()) + 1) / 2;  // inner edges counted twice
    ind.assign(1, 0);
    val.assign(1, 0);
    if (delta_nz <= inner_nz) {  // x(delta(S)) - 2 y_rep >= 0
      for (const int i : set)
        for (int j = 0; j < n; ++j)
          if (!in_set[j] && md->xcol(k, i, j)) ind.push_back(md->xcol(k, i, j)), val.push_back(1);
      ind.push_back(md->y[k][rep]), val.push_back(-2);
      add_row(P, GLP_LO, 0);
    } else {  // x(E(S)) - sum_{j in S, j != rep} y_j <= 0
      for (const int i : set) {
        for (const int j : set)
          if (i < j && md->xcol(k, i, j)) ind.push_back(md->xcol(k, i, j)), val.push_back(1);
        if (i != rep && md->y[k][i]) ind.push_back(md->y[k][i]), val.push_back(-1);
      }
      add_row(P, GLP_UP, 0);
    }
    ++gsec;
  }

  void mark(const std::vector<int>& set, char on) {
    for (const int i : set) in_set[i] = on;
  }

  void row_generation(glp_tree* tree) {
    glp_prob* P = glp_ios_get_prob(tree);
    const int n = md->n, m = md->m, ncols = glp_get_num_cols(P);
    v.resize(ncols + 1);
    // Looser than GLPK's tol_int (1e-5): whatever GLPK will accept as integer is separated
    // exactly here, never skipped by the round limit below.
    bool integral = true;
    for (int c = 1; c <= ncols; ++c) {
      v[c] = glp_get_col_prim(P, c);
      if (glp_get_col_kind(P, c) != GLP_CV && std::fabs(v[c] - std::round(v[c])) > 1e-4)
        integral = false;
    }
    const int cur = glp_ios_curr_node(tree);
    if (cur != node) node = cur, rounds = 0;
    ++rounds, ++lp_solves;
    const bool root = glp_ios_node_level(tree, cur) == 0;
    if (!integral && rounds > (root ? 400 : 25)) return;  // tailing off: branch instead
    const double eps = integral ? 1e-6 : 1e-2;
    int added = 0;
    for (int k = 0; k < m; ++k)  // (9)
      for (int i = 1; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const int c = md->xcol(k, i, j);
          if (!c || v[c] < eps) continue;
          for (const int e : {i, j})
            if (v[c] > v[md->y[k][e]] + eps) {
              ind.assign({0, c, md->y[k][e]});
              val.assign({0, 1, -1});
              add_row(P, GLP_UP, 0);
              ++links, ++added;
            }
        }
    for (const Cut& cut : pool) {  // cuts found elsewhere in the tree
      mark(cut.set, 1);
      int rep = -1;
      if (violation(cut.k, cut.set, rep) > eps) add_gsec(P, cut.k, cut.set, rep), ++added;
      mark(cut.set, 0);
    }
    if (added) return;
    for (int k = 0; k < m; ++k) {  // (10) by minimum cuts
      MaxFlow flow(n);
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (xv(k, i, j) > 1e-9) flow.add_edge(i, j, xv(k, i, j));
      std::vector<int> order;
      for (int i = 1; i < n; ++i)
        if (2 * yv(k, i) > eps) order.push_back(i);
      std::sort(order.begin(), order.end(), [&](int a, int b) { return yv(k, a) > yv(k, b); });
      std::vector<char> covered(n, 0);
      for (const int i : order) {
        if (covered[i]) continue;
        if (flow.run(i, 0) >= 2 * yv(k, i) - eps) continue;
        const std::vector<char> side = flow.source_side(i);
        std::vector<int> set;
        for (int j = 1; j < n; ++j)
          if (side[j]) set.push_back(j);
        mark(set, 1);
        int rep = -1;
        if (violation(k, set, rep) > eps) {  // recomputed from x itself, not from the flow
          add_gsec(P, k, set, rep);
          ++added;
          for (const int j : set) covered[j] = 1;
          if (pool.size() < 200000 && pooled.insert({k, set}).second) pool.push_back({k, set});
        }
        mark(set, 0);
      }
    }
  }

  // Branch on an assignment y first, scoring min(y, 1 - y) d(depot, i)^2: far customers
  // decide the makespan, and once every y is integral the node is m separate TSPs. (Tried
  // on eil51 and berlin52, m = 2: GLPK's own rules, or the most fractional y alone, needed
  // 3 to 30 times the nodes.)
  void branching(glp_tree* tree) {
    glp_prob* P = glp_ios_get_prob(tree);
    int best = 0;
    double score = 0;
    for (int k = 0; k < md->m; ++k)
      for (int i = 1; i < md->n; ++i) {
        const int c = md->y[k][i];
        if (!c || !glp_ios_can_branch(tree, c)) continue;
        const double f = glp_get_col_prim(P, c);
        const double s = std::min(f, 1 - f) * md->dist(0, i) * md->dist(0, i);
        if (s > score) score = s, best = c;
      }
    if (best) glp_ios_branch_upon(tree, best, GLP_NO_BRNCH);
  }

  void selection(glp_tree* tree) {
    int a = 0, nn = 0, t = 0;
    glp_ios_tree_size(tree, &a, &nn, &t);
    nodes = t, active = a;
    if (const int p = glp_ios_best_node(tree)) bound = std::max(bound, glp_ios_node_bound(tree, p));
    const auto now = std::chrono::steady_clock::now();
    if (verbose && now - last_report > std::chrono::seconds(10)) {
      last_report = now;
      std::fprintf(stderr, "[%.0fs] nodes %d active %d bound %.6f cuts %ld+%ld pool %zu lps %ld\n",
                   std::chrono::duration<double>(now - start).count(), nodes, active, bound, gsec,
                   links, pool.size(), lp_solves);
    }
  }
};

void callback(glp_tree* tree, void* info) {
  Search& s = *static_cast<Search*>(info);
  switch (glp_ios_reason(tree)) {
    case GLP_IROWGEN:
      s.row_generation(tree);
      break;
    case GLP_IBRANCH:
      s.branching(tree);
      break;
    case GLP_ISELECT:
      s.selection(tree);
      break;
    case GLP_IBINGO:  // one plan below T' settles the question
      s.found = true;
      glp_ios_terminate(tree);
      break;
    default:
      break;
  }
}

int glpk_to_stderr(void*, const char* s) {
  std::fputs(s, stderr);
  return 1;
}

// Follows x[k] from the depot; an empty vector for an unused vehicle.
std::vector<int> extract_tour(const Model& md, int k, bool& ok) {
  const int n = md.n;
  auto xm = [&](int i, int j) {
    const int c = md.xcol(k, i, j);
    return c ? static_cast<int>(std::lround(glp_mip_col_val(md.lp, c))) : 0;
  };
  std::vector<int> tour;
  int prev = 0, cur = -1;
  for (int j = 1; j < n && cur < 0; ++j)
    if (xm(0, j) > 0) cur = j;
  if (cur < 0) return tour;
  if (xm(0, cur) == 2) return {cur};
  while (cur != 0) {
    tour.push_back(cur);
    if (static_cast<int>(tour.size()) > n) {
      ok = false;
      break;
    }
    int nxt = -1;
    for (int j = 0; j < n; ++j)
      if (j != prev && j != cur && xm(cur, j) > 0) nxt = j;
    if (nxt < 0) {
      ok = false;
      break;
    }
    prev = cur, cur = nxt;
  }
  return tour;
}

}  // namespace

int main(int argc, char** argv) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::string> pos;
  double time_limit = -1, tol = 1e-5;
  bool verbose = false, brute = false;
  Options opt;
  for (int a = 1; a < argc; ++a) {
    const std::string arg = argv[a];
    if (arg == "--time-limit" || arg == "--tol") {
      double v = 0;
      if (a + 1 >= argc || !parse_double(argv[a + 1], v) || v <= 0)
        bad_input(arg + " needs a positive number");
      (arg == "--tol" ? tol : time_limit) = v;
      ++a;
    } else if (arg == "--verbose") {
      verbose = true;
    } else if (arg == "--no-symmetry") {
      opt.symmetry = false;
    } else if (arg == "--no-edge-elimination") {
      opt.edge_elimination = false;
    } else if (arg == "--brute-force") {
      brute = true;
    } else if (arg.size() > 1 && arg[0] == '-' && arg[1] == '-') {
      bad_input("unknown option " + arg);
    } else {
      pos.push_back(arg);
    }
  }
  if (pos.size() != (brute ? 2u : 3u))
    bad_input(
        "usage: mtsp_glpk FILE.tsp M CLAIM [--time-limit S] [--tol T] [--verbose] "
        "[--no-symmetry] [--no-edge-elimination] | "
        "mtsp_glpk FILE.tsp M --brute-force");
  long m_long = 0;
  if (!parse_long(pos[1], m_long) || m_long < 1 || m_long > 1000)
    bad_input("M must be an integer >= 1 (got '" + pos[1] + "')");
  const int vehicles = static_cast<int>(m_long);
  if (tol < 1e-6 || tol > 0.1) bad_input("--tol must lie in [1e-6, 0.1]");
  const Instance inst = read_tsplib(pos[0]);
  if (brute) return brute_force(pos[0], inst, vehicles);
  double claim = 0;
  if (!parse_double(pos[2], claim) || claim <= 0)
    bad_input("CLAIM must be a positive number (got '" + pos[2] + "')");
  const double threshold = claim * (1 - tol);

  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  auto report = [&](const char* result, double lower, int nodes, long cuts,
                    const std::string& extra) {
    std::printf(
        "{\"file\":%s,\"vehicles\":%d,\"claim\":%.12g,\"tolerance\":%g,\"threshold\":%.12g,"
        "\"result\":\"%s\",\"lower_bound\":%.12g,\"seconds\":%.2f,\"nodes\":%d,\"cuts\":%ld%s}\n",
        json_string(pos[0]).c_str(), vehicles, claim, tol, threshold, result, lower, seconds(),
        nodes, cuts, extra.c_str());
  };

  if (inst.size() == 1) {  // no customers: the empty plan, makespan 0, is below any claim
    report("refuted", 0, 0, 0, ",\"makespan\":0,\"tours\":[]");
    return kRefuted;
  }
  if (!verbose) glp_term_out(GLP_OFF);
  glp_term_hook(glpk_to_stderr, nullptr);  // stdout carries only the JSON line

  Model md;
  double round_trip = 0;
  if (!build(md, inst, vehicles, threshold, opt, round_trip)) {
    report("proven", round_trip, 0, 0, ",\"note\":\"the farthest round trip exceeds it\"");
    return kProven;
  }
  auto remaining_ms = [&] {
    if (time_limit < 0) return INT_MAX;
    const double ms = (time_limit - seconds()) * 1000;
    return static_cast<int>(std::clamp(ms, 1.0, static_cast<double>(INT_MAX - 1)));
  };

  glp_smcp sp;
  glp_init_smcp(&sp);
  sp.msg_lev = verbose ? GLP_MSG_ON : GLP_MSG_OFF;
  sp.tm_lim = remaining_ms();
  const int sret = glp_simplex(md.lp, &sp);
  if (sret == 0 && glp_get_status(md.lp) == GLP_NOFEAS) {
    report("proven", threshold, 1, 0, ",\"note\":\"the root LP is infeasible\"");
    return kProven;
  }
  if (sret != 0 || glp_get_status(md.lp) != GLP_OPT) {
    report("unfinished", round_trip, 0, 0,
           ",\"note\":\"root LP not solved (glp_simplex " + std::to_string(sret) + ")\"");
    return kUnfinished;
  }

  Search s;
  s.md = &md;
  s.verbose = verbose;
  s.start = s.last_report = start;
  s.bound = std::max(round_trip, glp_get_obj_val(md.lp));
  s.ind.assign(1, 0);
  s.val.assign(1, 0);
  s.in_set.assign(md.n, 0);
  glp_iocp ip;
  glp_init_iocp(&ip);
  ip.msg_lev = verbose ? GLP_MSG_ON : GLP_MSG_OFF;
  ip.out_frq = 10000;
  ip.br_tech = GLP_BR_DTH;  // for the x columns, once every y is integral
  ip.bt_tech = GLP_BT_BLB;  // best bound first: the reported bound rises steadily
  // No presolver (the callback needs the original columns). No GLPK cuts (only rows whose
  // validity is argued above). No heuristics: a rounded point never passes the subtour
  // separation, so an "incumbent" could be a set of subtours that then prunes the tree.
  ip.presolve = GLP_OFF;
  ip.gmi_cuts = ip.mir_cuts = ip.cov_cuts = ip.clq_cuts = GLP_OFF;
  ip.fp_heur = ip.ps_heur = ip.sr_heur = GLP_OFF;
  ip.cb_func = callback;
  ip.cb_info = &s;
  ip.tm_lim = remaining_ms();
  const int ret = glp_intopt(md.lp, &ip);
  const long cuts = s.gsec + s.links;
  if (verbose)
    std::fprintf(stderr, "gsec %ld links %ld pool %zu lp solves %ld\n", s.gsec, s.links,
                 s.pool.size(), s.lp_solves);

  if (s.found) {
    std::vector<std::vector<int>> tours;
    bool ok = true;
    long double makespan = 0;
    std::vector<int> served(md.n, 0);
    std::string lengths;
    char buf[64];
    for (int k = 0; k < md.m; ++k) {
      tours.push_back(extract_tour(md, k, ok));
      for (const int c : tours.back()) ++served[c];
      const long double len = tour_length(inst, tours.back());
      makespan = std::max(makespan, len);
      std::snprintf(buf, sizeof buf, "%s%.12Lg", k ? "," : "", len);
      lengths += buf;
    }
    for (int c = 1; c < md.n; ++c) ok = ok && served[c] == 1;
    std::snprintf(buf, sizeof buf, "%.12Lg", makespan);
    const std::string extra = std::string(",\"makespan\":") + buf + ",\"tour_lengths\":[" +
                              lengths + "],\"tours\":" + tours_json(tours);
    if (ok && makespan < static_cast<long double>(claim)) {
      report("refuted", s.bound, s.nodes, cuts, extra);
      return kRefuted;
    }
    report("unfinished", s.bound, s.nodes, cuts,
           ",\"note\":\"GLPK's integer solution failed the re-evaluation\"" + extra);
    return kUnfinished;
  }
  if (ret == 0 && glp_mip_status(md.lp) == GLP_NOFEAS) {
    report("proven", threshold, s.nodes, cuts, "");
    return kProven;
  }
  const std::string note =
      ret == GLP_ETMLIM ? "time limit" : "glp_intopt returned " + std::to_string(ret);
  report("unfinished", s.bound, s.nodes, cuts,
         ",\"active_nodes\":" + std::to_string(s.active) + ",\"note\":\"" + note + "\"");
  return kUnfinished;
}
