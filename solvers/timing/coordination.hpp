#pragma once
// Exact polynomial solver of the timed-event problem (model.md 4a): a shortest path in the
// coordination diagram (Akers 1956; Brucker 1988; O'Donnell & Lozano-Perez 1989) extended to
// point conflicts and zero durations. See papers/exact_timing.md for the algorithm and proof.
//
// States are the grid points (i, j) "A at point i and B at point j at the same instant", each
// with a small mode (who has just arrived, who must leave at once). Grid points are processed
// in index order; from each one the solver shoots one diagonal (both arms move) and, on the way,
// the pieces in which one arm waits once (at its next point, or one operation before the next
// grid point), plus the single-operation steps. Everything is deterministic.
//
// Bound pruning (papers/exact_timing.md 2.1): every state has the admissible lower bound
// f = t + max(X_n - X_i, Y_m - Y_j) on the makespan of its completions; a run with a bound B
// keeps only states with f <= B and is exact whenever its result is <= B (or nothing was
// pruned). Runs are repeated with a growing B (capped by the best schedule found so far),
// starting from the conflict-free bound max(X_n, Y_m); only a band around the diagonal of
// the diagram is kept. Wait filter (exact_timing.md 2.2): an arm waits at a point only if a
// conflict of its next operation or point lies ahead of the other arm, so on sparse problems
// only a few grid points are reached. State storage is initialised lazily per grid point.
//
// Reuse one solver object for many solves: its buffers are kept between calls.
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "core/termination.hpp"
#include "model/timed_event.hpp"

namespace duet {

class CoordinationSolver {
 public:
  // Optimal schedule (status Optimal) or status Infeasible.
  TimedEventSchedule solve(const TimedEventProblem& problem);
  // Optimal makespan only (+infinity when infeasible); skips the schedule bookkeeping.
  // With a cutoff: the optimum when it is <= cutoff, otherwise +infinity (the search only
  // needs to know that a candidate is worse than its threshold; one run bounded by the cutoff
  // decides it).
  double makespan(const TimedEventProblem& problem,
                  double cutoff = std::numeric_limits<double>::infinity());
  // A condition polled every few rows of the diagram (nullptr: none, the search's hot path).
  // When it stops a solve, solve() returns its status (TimeLimit, Interrupted) with no schedule
  // and makespan() returns +infinity with stopped() true.
  void set_termination(const Termination* stop) { stop_ = stop; }
  [[nodiscard]] bool stopped() const { return stopped_; }

 private:
  // Trivial, so that the per-state buffers below are allocated without being written: only the
  // states a run reaches are ever touched (stamp_ says which hold this run's values).
  struct Pred {
    std::int32_t source;  // state index (cell * kModes + mode) the piece starts from; -1: none
    std::int8_t who;      // 0: no wait inside; 1: A's last op starts at `release`; 2: B's
    double release;
  };
  template <class T>
  struct Buffer {  // a grow-only array whose elements start indeterminate
    std::unique_ptr<T[]> data;
    std::size_t size = 0;
    void reserve(std::size_t n) {
      if (n > size) data.reset(new T[n]), size = n;
    }
    T& operator[](std::size_t i) { return data[i]; }
    const T& operator[](std::size_t i) const { return data[i]; }
  };
  static constexpr int kModes = 5;
  // Bound schedule: first max(X_n, Y_m), then that plus kBoundStep * it, growing by
  // kBoundGrowth, capped by the best makespan found so far; unbounded from the horizon on or after
  // kMaxBoundedRuns - 1 bounded runs.
  static constexpr double kBoundStep = 0.15, kBoundGrowth = 2.0;
  static constexpr int kMaxBoundedRuns = 6;

  template <bool Record>
  double solve_bounded(const TimedEventProblem& problem, double cutoff);
  void setup(const TimedEventProblem& problem);
  template <bool Record>
  double run(double bound);
  double* times(int i, int j);            // the point's kModes times, initialised on first use
  double peek(int cell, int mode) const;  // +inf when the cell is untouched in this run
  template <bool Record>
  void relax(int i, int j, int mode, double t, int source, int who, double release);
  template <bool Record>
  void steps(int i, int j, int mode, double t, int source);
  template <bool Record>
  void ray(int i0, int j0, double t0, int source);
  // May the follower (B if FollowerB) wait at its point `fpoint` while the leader is in its
  // operation `lop` (or is at point lop - 1, about to start it)?
  template <bool FollowerB>
  bool may_wait(int fpoint, int lop) const;
  template <bool Record, bool FollowerB>
  void follower_stop(int i0, int j0, double t0, int source, int lop, double rs, double re,
                     int fpoint, double rq, bool allow_t2);

  int n_ = 0, m_ = 0, stride_ = 1;
  const std::uint8_t* mask_ = nullptr;
  std::vector<double> x_, y_;  // prefix sums: x_[i] = a_1 + ... + a_i
  // Wait filter (exact_timing.md 2.2): last_b_[i] = the largest j with any conflict of A's op i
  // or point i against B's op or point j (-1: none), i = 1..n; last_a_[j] likewise for B.
  std::vector<int> last_b_, last_a_;
  Buffer<double> time_;               // earliest time per state, valid where stamp_ == gen_
  std::vector<std::uint32_t> stamp_;  // per grid point: the run that initialised its times
  std::uint32_t gen_ = 0;
  std::vector<std::uint64_t> reached_;  // per row, bit j: grid point (i, j) stamped in this run
  std::size_t row_words_ = 1;
  Buffer<Pred> pred_;
  const Termination* stop_ = nullptr;
  bool stopped_ = false;  // the last solve was cut short by stop_
  double limit_ = 0.0;    // states with t + max(X_n - X_i, Y_m - Y_j) > limit_ are dropped
  bool pruned_ = false;   // some state was dropped in this run
};

// Convenience wrapper (one solve, fresh buffers), optionally under a stop condition.
TimedEventSchedule solve_timed_event_exact(const TimedEventProblem& problem,
                                           const Termination* stop = nullptr);

}  // namespace duet
