#include "model/timed_event.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/files.hpp"
#include "core/json_input.hpp"
#include "core/limits.hpp"
#include "core/printable.hpp"

namespace duet {

namespace {

constexpr ConflictKind kKinds[] = {ConflictKind::OpOp, ConflictKind::PointOp, ConflictKind::OpPoint,
                                   ConflictKind::PointPoint};

std::string fmt(double x) {
  std::ostringstream ss;
  ss.precision(17);
  ss << x;
  return ss.str();
}

// Index ranges of a kind: operations 1..n, points 0..n.
bool a_is_point(ConflictKind k) {
  return k == ConflictKind::PointOp || k == ConflictKind::PointPoint;
}
bool b_is_point(ConflictKind k) {
  return k == ConflictKind::OpPoint || k == ConflictKind::PointPoint;
}

std::uint8_t bit(ConflictKind k) {
  return static_cast<std::uint8_t>(1u << static_cast<unsigned>(k));
}

void check_durations(const std::vector<double>& d, const char* name) {
  for (std::size_t k = 0; k < d.size(); ++k)
    if (!std::isfinite(d[k]) || d[k] < 0)
      throw TimedEventError(std::string(name) + "[" + std::to_string(k) +
                            "]: duration must be finite and >= 0 (got " + fmt(d[k]) + ")");
}

}  // namespace

// Declared in timed_event.hpp: the K-chain reader (model/multi_chain.cpp) uses them too.
namespace detail {

std::vector<double> parse_durations(const nlohmann::json& j, const std::string& name) {
  if (!j.is_array()) throw TimedEventError(name + ": expected an array of durations");
  std::vector<double> d;
  d.reserve(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    if (!j[k].is_number())
      throw TimedEventError(std::string(name) + "[" + std::to_string(k) +
                            "]: expected a number, got " + j[k].type_name());
    // Bounded at the input (limits.hpp): 1e99 or 1.7976931348623157e308 would make every
    // sum of times, and the MILP's big-M, meaningless.
    const double v = j[k].get<double>();
    if (!(v >= 0.0 && v <= limits::kMaxDuration))
      throw TimedEventError(std::string(name) + "[" + std::to_string(k) +
                            "]: duration must be in [0, " + limits::text(limits::kMaxDuration) +
                            "] s (got " + j[k].dump() + ")");
    d.push_back(v);
  }
  return d;
}

std::vector<ConflictPair> parse_pairs(const nlohmann::json& j, const std::string& name) {
  if (!j.is_array()) throw TimedEventError(name + ": expected an array of [i, j] pairs");
  std::vector<ConflictPair> pairs;
  pairs.reserve(j.size());
  for (std::size_t k = 0; k < j.size(); ++k) {
    const auto& p = j[k];
    const std::string where = name + "[" + std::to_string(k) + "]";
    if (!p.is_array() || p.size() != 2) throw TimedEventError(where + ": expected a pair [i, j]");
    int v[2] = {0, 0};
    for (std::size_t c = 0; c < 2; ++c) {
      if (!p[c].is_number_integer())
        throw TimedEventError(where + ": expected integer indices, got " +
                              std::string(p[c].type_name()) +
                              (p[c].is_number_float() ? " " + fmt(p[c].get<double>()) : ""));
      if (p[c].is_number_unsigned() && p[c].get<std::uint64_t>() > 1000000000u)
        throw TimedEventError(where + ": index " + p[c].dump() + " out of range");
      const auto x = p[c].get<std::int64_t>();
      if (x < -1000000000 || x > 1000000000)
        throw TimedEventError(where + ": index " + std::to_string(x) + " out of range");
      v[c] = static_cast<int>(x);
    }
    pairs.push_back({v[0], v[1]});
  }
  return pairs;
}

}  // namespace detail

std::string_view to_string(ConflictKind kind) {
  switch (kind) {
    case ConflictKind::OpOp:
      return "op_op";
    case ConflictKind::PointOp:
      return "point_op";
    case ConflictKind::OpPoint:
      return "op_point";
    case ConflictKind::PointPoint:
      return "point_point";
  }
  return "?";
}

const std::vector<ConflictPair>& TimedEventConflicts::list(ConflictKind kind) const {
  switch (kind) {
    case ConflictKind::OpOp:
      return op_op;
    case ConflictKind::PointOp:
      return point_op;
    case ConflictKind::OpPoint:
      return op_point;
    case ConflictKind::PointPoint:
      break;
  }
  return point_point;
}

std::vector<ConflictPair>& TimedEventConflicts::list(ConflictKind kind) {
  return const_cast<std::vector<ConflictPair>&>(std::as_const(*this).list(kind));
}

TimedEventProblem::TimedEventProblem(std::vector<double> a, std::vector<double> b,
                                     TimedEventConflicts conflicts)
    : a_(std::move(a)), b_(std::move(b)), conflicts_(std::move(conflicts)) {
  check_durations(a_, "A");
  check_durations(b_, "B");
  const int n_ = n(), m_ = m();
  // Before the (n+1) x (m+1) allocation, and before n * m overflows an int anywhere.
  const double cells = (static_cast<double>(n_) + 1) * (static_cast<double>(m_) + 1);
  if (cells > static_cast<double>(limits::kMaxTimedEventCells))
    throw TimedEventError("problem: " + std::to_string(n_) + " x " + std::to_string(m_) +
                          " operations make " + std::to_string(static_cast<long long>(cells)) +
                          " (i, j) pairs, more than the limit of " +
                          std::to_string(limits::kMaxTimedEventCells));
  mask_.assign(static_cast<std::size_t>(n_ + 1) * static_cast<std::size_t>(m_ + 1), 0);
  for (ConflictKind kind : kKinds) {
    auto& pairs = conflicts_.list(kind);
    const int ilo = a_is_point(kind) ? 0 : 1, jlo = b_is_point(kind) ? 0 : 1;
    // The message is built only on failure: this constructor is on the search's hot path.
    auto where = [&](std::size_t k) {
      return "conflicts." + std::string(to_string(kind)) + "[" + std::to_string(k) + "]: ";
    };
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [i, j] = pairs[k];
      if (i < ilo || i > n_)
        throw TimedEventError(where(k) + (ilo == 0 ? "point" : "operation") + " index " +
                              std::to_string(i) + " of A out of range " + std::to_string(ilo) +
                              ".." + std::to_string(n_));
      if (j < jlo || j > m_)
        throw TimedEventError(where(k) + (jlo == 0 ? "point" : "operation") + " index " +
                              std::to_string(j) + " of B out of range " + std::to_string(jlo) +
                              ".." + std::to_string(m_));
      mask_[static_cast<std::size_t>(i) * static_cast<std::size_t>(m_ + 1) +
            static_cast<std::size_t>(j)] |= bit(kind);
    }
    if (!std::is_sorted(pairs.begin(), pairs.end())) std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  }
}

bool TimedEventProblem::has(ConflictKind kind, int i, int j) const {
  if (i < 0 || j < 0 || i > n() || j > m()) return false;
  return (conflict_mask(i, j) & bit(kind)) != 0;
}

double TimedEventProblem::horizon() const {
  double h = 0;
  for (double x : a_) h += x;
  for (double x : b_) h += x;
  return h;
}

TimedEventProblem TimedEventProblem::from_json(const nlohmann::json& j) {
  if (!j.is_object())
    throw TimedEventError("problem: expected a JSON object with keys A, B, conflicts");
  for (const auto& [key, value] : j.items())
    if (key != "A" && key != "B" && key != "conflicts")
      throw TimedEventError("problem: unknown key \"" + printable(key, 60) +
                            "\" (expected A, B, conflicts)");
  if (!j.contains("A")) throw TimedEventError("A: missing (the durations of chain A)");
  if (!j.contains("B")) throw TimedEventError("B: missing (the durations of chain B)");
  auto a = detail::parse_durations(j.at("A"), "A");
  auto b = detail::parse_durations(j.at("B"), "B");
  TimedEventConflicts c;
  if (j.contains("conflicts")) {
    const auto& cj = j.at("conflicts");
    if (!cj.is_object()) throw TimedEventError("conflicts: expected an object of conflict lists");
    for (const auto& [key, value] : cj.items()) {
      bool known = false;
      for (ConflictKind kind : kKinds)
        if (key == to_string(kind)) {
          c.list(kind) = detail::parse_pairs(value, "conflicts." + key);
          known = true;
        }
      if (!known)
        throw TimedEventError("conflicts: unknown list \"" + printable(key, 60) +
                              "\" (expected op_op, point_op, op_point, point_point)");
    }
  }
  return TimedEventProblem(std::move(a), std::move(b), std::move(c));
}

nlohmann::json TimedEventProblem::to_json() const {
  nlohmann::json j;
  j["A"] = a_;
  j["B"] = b_;
  nlohmann::json c = nlohmann::json::object();
  for (ConflictKind kind : kKinds) {
    nlohmann::json list = nlohmann::json::array();
    for (const auto& p : conflicts_.list(kind)) list.push_back({p.i, p.j});
    c[std::string(to_string(kind))] = std::move(list);
  }
  j["conflicts"] = std::move(c);
  return j;
}

TimedEventProblem parse_timed_event_problem(std::string_view text) {
  return TimedEventProblem::from_json(parse_json_as<TimedEventError>(text, "problem"));
}

TimedEventProblem read_timed_event_problem(const std::string& path) {
  const std::string text = read_text_file(path);
  try {
    return TimedEventProblem::from_json(parse_json_as<TimedEventError>(text, path));
  } catch (const TimedEventError& e) {
    const std::string what = e.what();
    if (what.rfind(path + ": ", 0) == 0) throw;
    throw TimedEventError(path, what);
  }
}

nlohmann::json to_json(const TimedEventSchedule& s) {
  nlohmann::json j;
  j["status"] = std::string(to_string(s.status));
  if (s.has_schedule()) {
    j["makespan"] = s.makespan;
    j["start"] = {{"A", s.start_a}, {"B", s.start_b}};
  }
  return j;
}

std::optional<std::string> check_schedule(const TimedEventProblem& p, const TimedEventSchedule& s,
                                          double tol) {
  const int n = p.n(), m = p.m();
  if (static_cast<int>(s.start_a.size()) != n || static_cast<int>(s.start_b.size()) != m)
    return "schedule has " + std::to_string(s.start_a.size()) + "+" +
           std::to_string(s.start_b.size()) + " start times, the problem " + std::to_string(n) +
           "+" + std::to_string(m);
  // Tolerance relative to the time scale, so that long chains do not fail on rounding.
  const double eps = tol * std::max(1.0, p.horizon());
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 1; i <= n; ++i)
    if (!std::isfinite(s.start_a[static_cast<std::size_t>(i - 1)]))
      return "s_" + std::to_string(i) + " is not finite";
  for (int j = 1; j <= m; ++j)
    if (!std::isfinite(s.start_b[static_cast<std::size_t>(j - 1)]))
      return "u_" + std::to_string(j) + " is not finite";
  // s(i) = start of A's op i, s(n+1) = +inf; e(i) = end of op i, e(0) = 0. Likewise u, f for B.
  auto s_ = [&](int i) { return i > n ? inf : s.start_a[static_cast<std::size_t>(i - 1)]; };
  auto e_ = [&](int i) {
    return i == 0 ? 0.0 : s.start_a[static_cast<std::size_t>(i - 1)] + p.a(i);
  };
  auto u_ = [&](int j) { return j > m ? inf : s.start_b[static_cast<std::size_t>(j - 1)]; };
  auto f_ = [&](int j) {
    return j == 0 ? 0.0 : s.start_b[static_cast<std::size_t>(j - 1)] + p.b(j);
  };
  if (n > 0 && s_(1) < -eps) return "s_1 = " + fmt(s_(1)) + " < 0";
  if (m > 0 && u_(1) < -eps) return "u_1 = " + fmt(u_(1)) + " < 0";
  for (int i = 1; i < n; ++i)
    if (s_(i + 1) < e_(i) - eps)
      return "chain A: s_" + std::to_string(i + 1) + " = " + fmt(s_(i + 1)) + " < e_" +
             std::to_string(i) + " = " + fmt(e_(i));
  for (int j = 1; j < m; ++j)
    if (u_(j + 1) < f_(j) - eps)
      return "chain B: u_" + std::to_string(j + 1) + " = " + fmt(u_(j + 1)) + " < f_" +
             std::to_string(j) + " = " + fmt(f_(j));
  auto le = [&](double x, double y) {
    return x <= y + eps;
  };  // inf <= inf never arises as true here
  auto fail = [&](ConflictKind k, ConflictPair c, const std::string& l1, double x1,
                  const std::string& r1, double y1, const std::string& l2, double x2,
                  const std::string& r2, double y2) {
    return std::string(to_string(k)) + " (" + std::to_string(c.i) + ", " + std::to_string(c.j) +
           "): neither " + l1 + " = " + fmt(x1) + " <= " + r1 + " = " + fmt(y1) + " nor " + l2 +
           " = " + fmt(x2) + " <= " + r2 + " = " + fmt(y2);
  };
  const auto I = [](const char* v, int k) { return std::string(v) + "_" + std::to_string(k); };
  for (const auto& c : p.conflicts().op_op)  // e_i <= u_j or f_j <= s_i
    if (!le(e_(c.i), u_(c.j)) && !le(f_(c.j), s_(c.i)))
      return fail(ConflictKind::OpOp, c, I("e", c.i), e_(c.i), I("u", c.j), u_(c.j), I("f", c.j),
                  f_(c.j), I("s", c.i), s_(c.i));
  for (const auto& c : p.conflicts().point_op)  // s_{i+1} <= u_j or f_j <= e_i
    if (!(s_(c.i + 1) < inf && le(s_(c.i + 1), u_(c.j))) && !le(f_(c.j), e_(c.i)))
      return fail(ConflictKind::PointOp, c, I("s", c.i + 1), s_(c.i + 1), I("u", c.j), u_(c.j),
                  I("f", c.j), f_(c.j), I("e", c.i), e_(c.i));
  for (const auto& c : p.conflicts().op_point)  // e_i <= f_j or u_{j+1} <= s_i
    if (!le(e_(c.i), f_(c.j)) && !(u_(c.j + 1) < inf && le(u_(c.j + 1), s_(c.i))))
      return fail(ConflictKind::OpPoint, c, I("e", c.i), e_(c.i), I("f", c.j), f_(c.j),
                  I("u", c.j + 1), u_(c.j + 1), I("s", c.i), s_(c.i));
  for (const auto& c : p.conflicts().point_point)  // s_{i+1} <= f_j or u_{j+1} <= e_i
    if (!(s_(c.i + 1) < inf && le(s_(c.i + 1), f_(c.j))) &&
        !(u_(c.j + 1) < inf && le(u_(c.j + 1), e_(c.i))))
      return fail(ConflictKind::PointPoint, c, I("s", c.i + 1), s_(c.i + 1), I("f", c.j), f_(c.j),
                  I("u", c.j + 1), u_(c.j + 1), I("e", c.i), e_(c.i));
  const double mk = std::max(e_(n), f_(m));
  if (!(std::abs(mk - s.makespan) <= eps))
    return "makespan " + fmt(s.makespan) + " differs from max(e_n, f_m) = " + fmt(mk);
  return std::nullopt;
}

std::vector<TimedDisjunction> timed_disjunctions(const TimedEventProblem& p) {
  using K = TimedEvent::Kind;
  const int n = p.n(), m = p.m();
  auto s = [&](int i) {
    return i > n ? TimedEvent{K::Infinite, 0, 0} : TimedEvent{K::StartA, i, 0};
  };
  auto e = [&](int i) {
    return i == 0 ? TimedEvent{K::Zero, 0, 0} : TimedEvent{K::StartA, i, p.a(i)};
  };
  auto u = [&](int j) {
    return j > m ? TimedEvent{K::Infinite, 0, 0} : TimedEvent{K::StartB, j, 0};
  };
  auto f = [&](int j) {
    return j == 0 ? TimedEvent{K::Zero, 0, 0} : TimedEvent{K::StartB, j, p.b(j)};
  };
  std::vector<TimedDisjunction> out;
  out.reserve(p.conflicts().size());
  for (const auto& c : p.conflicts().op_op)
    out.push_back({ConflictKind::OpOp, c, {e(c.i), u(c.j)}, {f(c.j), s(c.i)}});
  for (const auto& c : p.conflicts().point_op)
    out.push_back({ConflictKind::PointOp, c, {s(c.i + 1), u(c.j)}, {f(c.j), e(c.i)}});
  for (const auto& c : p.conflicts().op_point)
    out.push_back({ConflictKind::OpPoint, c, {e(c.i), f(c.j)}, {u(c.j + 1), s(c.i)}});
  for (const auto& c : p.conflicts().point_point)
    out.push_back({ConflictKind::PointPoint, c, {s(c.i + 1), f(c.j)}, {u(c.j + 1), e(c.i)}});
  return out;
}

}  // namespace duet
