#include "model/multi_chain.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <utility>

#include "core/files.hpp"
#include "core/json_input.hpp"
#include "core/limits.hpp"
#include "core/printable.hpp"

namespace duet {

namespace {

constexpr ConflictKind kKinds[] = {ConflictKind::OpOp, ConflictKind::PointOp, ConflictKind::OpPoint,
                                   ConflictKind::PointPoint};
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string fmt(double x) {
  std::ostringstream ss;
  ss.precision(17);
  ss << x;
  return ss.str();
}

std::string at(std::size_t p) {
  return "conflicts[" + std::to_string(p) + "]";
}

bool a_is_point(ConflictKind k) {
  return k == ConflictKind::PointOp || k == ConflictKind::PointPoint;
}
bool b_is_point(ConflictKind k) {
  return k == ConflictKind::OpPoint || k == ConflictKind::PointPoint;
}

// Index ranges as the two-chain constructor checks them, with the chains named: the two-chain
// message says "of A", which would not tell which chain of K is meant.
void check_indices(const TimedEventConflicts& c, std::size_t p, int k, int l, int nk, int nl) {
  for (ConflictKind kind : kKinds) {
    const auto& list = c.list(kind);
    const int ilo = a_is_point(kind) ? 0 : 1, jlo = b_is_point(kind) ? 0 : 1;
    for (std::size_t q = 0; q < list.size(); ++q) {
      const auto [i, j] = list[q];
      auto fail = [&](int v, int lo, int hi, const char* role, int chain, bool point) {
        throw TimedEventError(at(p) + "." + std::string(to_string(kind)) + "[" + std::to_string(q) +
                              "]: " + (point ? "point" : "operation") + " index " +
                              std::to_string(v) + " of " + role + " (chain " +
                              std::to_string(chain) + ") out of range " + std::to_string(lo) +
                              ".." + std::to_string(hi));
      };
      if (i < ilo || i > nk) fail(i, ilo, nk, "A", k, ilo == 0);
      if (j < jlo || j > nl) fail(j, jlo, nl, "B", l, jlo == 0);
    }
  }
}

TimedEventConflicts parse_lists(const nlohmann::json& entry, const std::string& where) {
  TimedEventConflicts c;
  for (const auto& [key, value] : entry.items()) {
    if (key == "chains") continue;
    bool known = false;
    for (ConflictKind kind : kKinds)
      if (key == to_string(kind)) {
        c.list(kind) = detail::parse_pairs(value, where + "." + key);
        known = true;
      }
    if (!known)
      throw TimedEventError(where + ": unknown key \"" + printable(key, 60) +
                            "\" (expected chains, op_op, point_op, op_point, point_point)");
  }
  return c;
}

// The [k, l] of a conflicts entry, each index in 0..K-1 (the order is checked by the
// constructor).
std::pair<int, int> parse_chain_pair(const nlohmann::json& entry, const std::string& where, int K) {
  if (!entry.contains("chains"))
    throw TimedEventError(where + ".chains: missing (the pair [k, l] of chain indices)");
  const auto& c = entry.at("chains");
  if (!c.is_array() || c.size() != 2 || !c[0].is_number_integer() || !c[1].is_number_integer())
    throw TimedEventError(where + ".chains: expected a pair [k, l] of integer chain indices");
  int v[2] = {0, 0};
  for (std::size_t q = 0; q < 2; ++q) {
    const bool in_range = c[q].is_number_unsigned()
                              ? c[q].get<std::uint64_t>() < static_cast<std::uint64_t>(K)
                              : c[q].get<std::int64_t>() >= 0 && c[q].get<std::int64_t>() < K;
    if (!in_range)
      throw TimedEventError(where + ".chains: chain index " + c[q].dump() + " out of range 0.." +
                            std::to_string(K - 1));
    v[q] = static_cast<int>(c[q].get<std::int64_t>());
  }
  return {v[0], v[1]};
}

void check_chain_count(std::size_t K) {
  if (K < 2 || K > static_cast<std::size_t>(limits::kMaxChains))
    throw TimedEventError("chains: expected 2 to " + std::to_string(limits::kMaxChains) +
                          " chains (got " + std::to_string(K) + ")");
}

}  // namespace

MultiChainProblem::MultiChainProblem(std::vector<std::vector<double>> chains,
                                     std::vector<ChainConflicts> conflicts)
    : chains_(std::move(chains)) {
  check_chain_count(chains_.size());
  const int K = size();
  for (std::size_t k = 0; k < chains_.size(); ++k)
    for (std::size_t i = 0; i < chains_[k].size(); ++i) {
      const double d = chains_[k][i];
      if (!std::isfinite(d) || d < 0)
        throw TimedEventError("chains[" + std::to_string(k) + "][" + std::to_string(i) +
                              "]: duration must be finite and >= 0 (got " + fmt(d) + ")");
      horizon_ += d;
    }
  // Every pair, with conflicts or not, within the two-chain limit: so a problem of two chains
  // is always one the two-chain format reads back, and no chain is longer than a two-chain one.
  for (int k = 0; k < K; ++k)
    for (int l = k + 1; l < K; ++l) {
      const double cells = (static_cast<double>(ops(k)) + 1) * (static_cast<double>(ops(l)) + 1);
      if (cells > static_cast<double>(limits::kMaxTimedEventCells))
        throw TimedEventError("chains: chains " + std::to_string(k) + " and " + std::to_string(l) +
                              " have " + std::to_string(ops(k)) + " x " + std::to_string(ops(l)) +
                              " operations, " + std::to_string(static_cast<long long>(cells)) +
                              " (i, j) pairs, more than the limit of " +
                              std::to_string(limits::kMaxTimedEventCells));
    }
  std::map<std::pair<int, int>, std::size_t> seen;
  for (std::size_t p = 0; p < conflicts.size(); ++p) {
    const int k = conflicts[p].k, l = conflicts[p].l;
    const std::string where = at(p) + ".chains: ";
    for (int c : {k, l})
      if (c < 0 || c >= K)
        throw TimedEventError(where + "chain index " + std::to_string(c) + " out of range 0.." +
                              std::to_string(K - 1));
    if (k == l)
      throw TimedEventError(where + "a chain cannot conflict with itself ([" + std::to_string(k) +
                            ", " + std::to_string(l) + "])");
    if (k > l)
      throw TimedEventError(where + "expected k < l (got [" + std::to_string(k) + ", " +
                            std::to_string(l) + "]; chain k plays A, chain l plays B)");
    if (const auto it = seen.find({k, l}); it != seen.end())
      throw TimedEventError(where + "pair [" + std::to_string(k) + ", " + std::to_string(l) +
                            "] listed twice (also " + at(it->second) + ")");
    seen[{k, l}] = p;
    check_indices(conflicts[p].conflicts, p, k, l, ops(k), ops(l));
  }
  for (auto& c : conflicts) {
    if (c.conflicts.size() == 0) continue;
    try {
      pairs_.push_back(
          {c.k, c.l, TimedEventProblem(chain(c.k), chain(c.l), std::move(c.conflicts))});
    } catch (const TimedEventError& e) {  // not expected: everything it checks was checked above
      throw TimedEventError(at(static_cast<std::size_t>(&c - conflicts.data())) + ": " + e.what());
    }
  }
  std::sort(pairs_.begin(), pairs_.end(), [](const ChainPair& x, const ChainPair& y) {
    return std::pair(x.k, x.l) < std::pair(y.k, y.l);
  });
}

MultiChainProblem MultiChainProblem::from_pair(const TimedEventProblem& p) {
  std::vector<ChainConflicts> c;
  if (p.conflicts().size() > 0) c.push_back({0, 1, p.conflicts()});
  return MultiChainProblem({p.a(), p.b()}, std::move(c));
}

const TimedEventProblem* MultiChainProblem::pair(int k, int l) const {
  const auto it = std::lower_bound(
      pairs_.begin(), pairs_.end(), std::pair(k, l),
      [](const ChainPair& x, const std::pair<int, int>& y) { return std::pair(x.k, x.l) < y; });
  return it != pairs_.end() && it->k == k && it->l == l ? &it->problem : nullptr;
}

double MultiChainProblem::length(int k) const {
  double s = 0.0;
  for (double d : chain(k)) s += d;
  return s;
}

MultiChainProblem MultiChainProblem::from_json(const nlohmann::json& j) {
  if (!j.is_object())
    throw TimedEventError("problem: expected a JSON object with keys chains, conflicts");
  if (!j.contains("chains")) {
    if (j.contains("A") || j.contains("B")) return from_pair(TimedEventProblem::from_json(j));
    throw TimedEventError(
        "problem: expected the key chains (K chains) or the keys A and B (two chains)");
  }
  for (const auto& [key, value] : j.items())
    if (key != "chains" && key != "conflicts")
      throw TimedEventError("problem: unknown key \"" + printable(key, 60) +
                            "\" (expected chains, conflicts)");
  const auto& cj = j.at("chains");
  if (!cj.is_array())
    throw TimedEventError("chains: expected an array of chains (each an array of durations)");
  std::vector<std::vector<double>> chains;
  for (std::size_t k = 0; k < cj.size(); ++k)
    chains.push_back(detail::parse_durations(cj[k], "chains[" + std::to_string(k) + "]"));
  check_chain_count(chains.size());  // before the conflicts' chain indices are checked
  std::vector<ChainConflicts> conflicts;
  if (j.contains("conflicts")) {
    const auto& list = j.at("conflicts");
    if (!list.is_array())
      throw TimedEventError(
          "conflicts: expected an array of {\"chains\": [k, l], \"op_op\": ...} objects");
    for (std::size_t p = 0; p < list.size(); ++p) {
      const std::string where = at(p);
      if (!list[p].is_object())
        throw TimedEventError(where + ": expected an object {\"chains\": [k, l], \"op_op\": ...}");
      const auto [k, l] = parse_chain_pair(list[p], where, static_cast<int>(chains.size()));
      auto lists = parse_lists(list[p], where);
      conflicts.push_back({k, l, std::move(lists)});
    }
  }
  return MultiChainProblem(std::move(chains), std::move(conflicts));
}

nlohmann::json MultiChainProblem::to_json() const {
  if (size() == 2)  // the two-chain writer itself: byte-identical two-arm files
    return pairs_.empty() ? TimedEventProblem(chains_[0], chains_[1], {}).to_json()
                          : pairs_[0].problem.to_json();
  nlohmann::json j;
  j["chains"] = chains_;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : pairs_) {
    nlohmann::json entry;
    entry["chains"] = {p.k, p.l};
    for (ConflictKind kind : kKinds) {
      nlohmann::json pairs = nlohmann::json::array();
      for (const auto& c : p.problem.conflicts().list(kind)) pairs.push_back({c.i, c.j});
      entry[std::string(to_string(kind))] = std::move(pairs);
    }
    list.push_back(std::move(entry));
  }
  j["conflicts"] = std::move(list);
  return j;
}

MultiChainProblem parse_multi_chain_problem(std::string_view text) {
  return MultiChainProblem::from_json(parse_json_as<TimedEventError>(text, "problem"));
}

MultiChainProblem read_multi_chain_problem(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return MultiChainProblem::from_json(parse_json_as<TimedEventError>(text, path));
  } catch (const TimedEventError& e) {
    const std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) throw;
    throw TimedEventError(path, what);
  }
}

nlohmann::json to_json(const MultiChainSchedule& s) {
  nlohmann::json j;
  j["status"] = std::string(to_string(s.status));
  if (s.has_schedule()) {
    j["makespan"] = s.makespan;
    j["start"] = s.start;
  }
  return j;
}

std::optional<std::string> check_schedule(const MultiChainProblem& p, const MultiChainSchedule& s,
                                          double tol) {
  const int K = p.size();
  if (static_cast<int>(s.start.size()) != K)
    return "schedule has " + std::to_string(s.start.size()) + " chains, the problem " +
           std::to_string(K);
  for (int k = 0; k < K; ++k)
    if (static_cast<int>(s.start[static_cast<std::size_t>(k)].size()) != p.ops(k))
      return "chain " + std::to_string(k) + ": schedule has " +
             std::to_string(s.start[static_cast<std::size_t>(k)].size()) +
             " start times, the problem " + std::to_string(p.ops(k)) + " operations";
  // One tolerance for every comparison, relative to the whole problem's time scale: every event
  // time is a sum of up to all its durations.
  const double eps = tol * std::max(1.0, p.horizon());
  // Event names: s<k>_<i> = start of op i of chain k, e<k>_<i> = its end (e<k>_0 = 0).
  auto name = [](char v, int k, int i) {
    return std::string(1, v) + std::to_string(k) + "_" + std::to_string(i);
  };
  // start(k, i), i = 1..n_k + 1 (+inf past the last op); end(k, i), i = 0..n_k.
  auto start = [&](int k, int i) {
    return i > p.ops(k) ? kInf
                        : s.start[static_cast<std::size_t>(k)][static_cast<std::size_t>(i - 1)];
  };
  auto end = [&](int k, int i) {
    return i == 0 ? 0.0
                  : s.start[static_cast<std::size_t>(k)][static_cast<std::size_t>(i - 1)] +
                        p.chain(k)[static_cast<std::size_t>(i - 1)];
  };
  for (int k = 0; k < K; ++k) {
    for (int i = 1; i <= p.ops(k); ++i)
      if (!std::isfinite(start(k, i))) return name('s', k, i) + " is not finite";
    if (p.ops(k) > 0 && start(k, 1) < -eps)
      return name('s', k, 1) + " = " + fmt(start(k, 1)) + " < 0";
    for (int i = 1; i < p.ops(k); ++i)
      if (start(k, i + 1) < end(k, i) - eps)
        return "chain " + std::to_string(k) + ": " + name('s', k, i + 1) + " = " +
               fmt(start(k, i + 1)) + " < " + name('e', k, i) + " = " + fmt(end(k, i));
  }
  // "x <= y" of an alternative: an infinite left side (a start past the last op) never holds,
  // an infinite right side always does.
  auto le = [&](double x, double y) { return x < kInf && x <= y + eps; };
  struct Event {
    char v;  // 's' or 'e'
    int k, i;
  };
  for (const auto& pr : p.pairs()) {
    const int A = pr.k, B = pr.l;
    auto value = [&](const Event& e) { return e.v == 's' ? start(e.k, e.i) : end(e.k, e.i); };
    for (ConflictKind kind : kKinds)
      for (const auto& c : pr.problem.conflicts().list(kind)) {
        // The table of model.md 4a: alternatives x1 <= y1 or x2 <= y2.
        Event x1{}, y1{}, x2{}, y2{};
        switch (kind) {
          case ConflictKind::OpOp:  // e_i <= u_j or f_j <= s_i
            x1 = {'e', A, c.i}, y1 = {'s', B, c.j}, x2 = {'e', B, c.j}, y2 = {'s', A, c.i};
            break;
          case ConflictKind::PointOp:  // s_{i+1} <= u_j or f_j <= e_i
            x1 = {'s', A, c.i + 1}, y1 = {'s', B, c.j}, x2 = {'e', B, c.j}, y2 = {'e', A, c.i};
            break;
          case ConflictKind::OpPoint:  // e_i <= f_j or u_{j+1} <= s_i
            x1 = {'e', A, c.i}, y1 = {'e', B, c.j}, x2 = {'s', B, c.j + 1}, y2 = {'s', A, c.i};
            break;
          case ConflictKind::PointPoint:  // s_{i+1} <= f_j or u_{j+1} <= e_i
            x1 = {'s', A, c.i + 1}, y1 = {'e', B, c.j}, x2 = {'s', B, c.j + 1}, y2 = {'e', A, c.i};
            break;
        }
        if (le(value(x1), value(y1)) || le(value(x2), value(y2))) continue;
        auto side = [&](const Event& x, const Event& y) {
          return name(x.v, x.k, x.i) + " = " + fmt(value(x)) + " <= " + name(y.v, y.k, y.i) +
                 " = " + fmt(value(y));
        };
        return "chains (" + std::to_string(A) + ", " + std::to_string(B) +
               "): " + std::string(to_string(kind)) + " (" + std::to_string(c.i) + ", " +
               std::to_string(c.j) + "): neither " + side(x1, y1) + " nor " + side(x2, y2);
      }
  }
  double mk = 0.0;
  for (int k = 0; k < K; ++k) mk = std::max(mk, end(k, p.ops(k)));
  if (!(std::abs(mk - s.makespan) <= eps))
    return "makespan " + fmt(s.makespan) + " differs from the latest end of a chain, " + fmt(mk);
  return std::nullopt;
}

}  // namespace duet
