#pragma once
// The geometry-free timed-event problem of model.md section 4a: two chains of operations
// with fixed durations, waiting allowed only at the points between operations, and four
// conflict lists (op-op, point-op, op-point, point-point) that each impose a disjunction.
// The problem is a validated value type; JSON I/O uses the format other tools write:
//   {"A": [a_1..a_n], "B": [b_1..b_m],
//    "conflicts": {"op_op": [[i, j], ...], "point_op": [...], "op_point": [...],
//                  "point_point": [...]}}
// Operations are numbered from 1, points from 0 (point i lies after operation i).
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/status.hpp"

namespace duet {

// Invalid problem data throws TimedEventError (core/errors.hpp), one line naming the field,
// e.g. "conflicts.op_op[3]: operation index 7 out of range 1..5".

enum class ConflictKind : std::uint8_t { OpOp = 0, PointOp = 1, OpPoint = 2, PointPoint = 3 };
std::string_view to_string(ConflictKind kind);  // "op_op", "point_op", "op_point", "point_point"

struct ConflictPair {
  int i = 0;  // A's operation (1..n) or point (0..n), depending on the kind
  int j = 0;  // B's operation (1..m) or point (0..m)
  friend bool operator==(const ConflictPair&, const ConflictPair&) = default;
  friend auto operator<=>(const ConflictPair&, const ConflictPair&) = default;
};

struct TimedEventConflicts {
  std::vector<ConflictPair> op_op;        // A's op i vs B's op j
  std::vector<ConflictPair> point_op;     // A waiting at point i vs B's op j
  std::vector<ConflictPair> op_point;     // A's op i vs B waiting at point j
  std::vector<ConflictPair> point_point;  // A at point i vs B at point j
  const std::vector<ConflictPair>& list(ConflictKind kind) const;
  std::vector<ConflictPair>& list(ConflictKind kind);
  std::size_t size() const {
    return op_op.size() + point_op.size() + op_point.size() + point_point.size();
  }
  friend bool operator==(const TimedEventConflicts&, const TimedEventConflicts&) = default;
};

class TimedEventProblem {
 public:
  // Bits of the per-(i, j) conflict mask, see conflict_mask().
  static constexpr std::uint8_t kOpOp = 1, kPointOp = 2, kOpPoint = 4, kPointPoint = 8;

  TimedEventProblem() : TimedEventProblem({}, {}, {}) {}
  // Validates (throws TimedEventError, also when the problem exceeds limits::kMaxTimedEventCells)
  // and normalizes: every list sorted, duplicates removed.
  TimedEventProblem(std::vector<double> a, std::vector<double> b, TimedEventConflicts conflicts);

  int n() const { return static_cast<int>(a_.size()); }
  int m() const { return static_cast<int>(b_.size()); }
  const std::vector<double>& a() const { return a_; }  // a()[i-1] = a_i
  const std::vector<double>& b() const { return b_; }
  double a(int i) const { return a_[static_cast<std::size_t>(i - 1)]; }  // 1-based
  double b(int j) const { return b_[static_cast<std::size_t>(j - 1)]; }
  const TimedEventConflicts& conflicts() const { return conflicts_; }

  // Mask of the kinds listed for the pair (i, j), 0 <= i <= n, 0 <= j <= m (kOpOp etc.);
  // O(1): the solvers' inner loops read it.
  std::uint8_t conflict_mask(int i, int j) const {
    return mask_[static_cast<std::size_t>(i) * static_cast<std::size_t>(m() + 1) +
                 static_cast<std::size_t>(j)];
  }
  bool has(ConflictKind kind, int i, int j) const;
  const std::vector<std::uint8_t>& mask_matrix() const { return mask_; }  // row-major (n+1)x(m+1)

  // Sum of all durations: no event of an optimal earliest-start schedule lies later.
  double horizon() const;

  static TimedEventProblem from_json(const nlohmann::json& j);
  nlohmann::json to_json() const;

  friend bool operator==(const TimedEventProblem& x, const TimedEventProblem& y) {
    return x.a_ == y.a_ && x.b_ == y.b_ && x.conflicts_ == y.conflicts_;
  }

 private:
  std::vector<double> a_, b_;
  TimedEventConflicts conflicts_;
  std::vector<std::uint8_t> mask_;
};

// Parses problem JSON text; malformed JSON is reported as a TimedEventError too (through
// parse_json: depth limit, duplicate keys). Durations must lie in [0, limits::kMaxDuration].
TimedEventProblem parse_timed_event_problem(std::string_view text);
// Reads a problem file; every error starts with the path ("p.json: A[0]: ...").
TimedEventProblem read_timed_event_problem(const std::string& path);

// A solution: status and, when a schedule exists (Optimal/Feasible/TimeLimit with an incumbent),
// the makespan and the start times s_1..s_n (start_a[i-1]) and u_1..u_m (start_b[j-1]).
struct TimedEventSchedule {
  SolveStatus status = SolveStatus::Infeasible;  // until solved: no schedule
  double makespan = std::numeric_limits<double>::infinity();
  std::vector<double> start_a, start_b;
  bool has_schedule() const {
    return status == SolveStatus::Optimal || status == SolveStatus::Feasible ||
           ((status == SolveStatus::TimeLimit || status == SolveStatus::Interrupted ||
             status == SolveStatus::IterationLimit) &&
            start_a.size() + start_b.size() > 0);
  }
};

nlohmann::json to_json(const TimedEventSchedule& schedule);

// Independent check of a schedule against the definition: sizes, finite times, s_1 >= 0,
// chain precedences, every disjunction (each side with tolerance `tol`, scaled by the
// problem's time scale) and the makespan. Returns the first violation as text, or nothing.
std::optional<std::string> check_schedule(const TimedEventProblem& problem,
                                          const TimedEventSchedule& schedule, double tol = 1e-9);

// One side of a disjunction, "lhs <= rhs", over the event times of section 4a. An event is
// a constant (e_0 = f_0 = 0), +infinity (s_{n+1}, u_{m+1}) or a start variable plus a duration.
struct TimedEvent {
  enum class Kind : std::uint8_t { Zero, Infinite, StartA, StartB } kind = Kind::Zero;
  int op = 0;           // the operation whose start is the variable (StartA/StartB), 1-based
  double offset = 0.0;  // the event is start + offset (the duration for an arrival e_i / f_j)
};
struct TimedDisjunct {
  TimedEvent lhs, rhs;  // lhs <= rhs
};
struct TimedDisjunction {
  ConflictKind kind;
  ConflictPair pair;
  TimedDisjunct first, second;  // the spec's two alternatives, in the spec's order
};
// All disjunctions of the problem, in list order (op_op, point_op, op_point, point_point).
std::vector<TimedDisjunction> timed_disjunctions(const TimedEventProblem& problem);

// The readers of the JSON pieces, shared with the K-chain format (model/multi_chain.hpp):
// an array of durations in [0, limits::kMaxDuration], and an array of [i, j] index pairs (the
// indices are range-checked by the problem's constructor). Errors name `name` and the element.
namespace detail {
std::vector<double> parse_durations(const nlohmann::json& j, const std::string& name);
std::vector<ConflictPair> parse_pairs(const nlohmann::json& j, const std::string& name);
}  // namespace detail

}  // namespace duet
