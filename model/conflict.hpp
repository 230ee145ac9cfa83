#pragma once
// The shadow-space conflict relation (model.md section 3) between the states of two arms of a
// cell, the pair's first arm ("side A", the lower index) and its second ("side B"); a K-arm
// cell has one per pair (model/cell_conflicts.hpp). A state is a pose (standing at node u) or a
// move between nodes u and v; a move's shadow is the union of the arm's shapes along the straight
// joint-space path, the same in both directions, so states are unordered node pairs.
//
// Guarantee (the "proven cover"): `conflict(a, b)` is true whenever the true shadows
// intersect, and false whenever they are more than `tolerance` apart. Between those the
// answer may be either. The test is a branch and bound over the two path parameters
// (s, t) in [0,1]^2: on a parameter interval of half-width h around s, every point of a
// link axis stays within V*h of its position at s, where V bounds the point's speed
// along the path (link 1: L1|dq1|; link 2: L1|dq1| + L2|dq1 + dq2|, from differentiating
// the forward kinematics). A box is discarded when the centre shapes are farther apart
// than their radii plus V_A*h + V_B*g (a proof that no shapes in it touch); a conflict is
// proven when the centre shapes touch, and declared when V_A*h + V_B*g <= tolerance with
// the centre shapes within that slack. A move-move pair also conflicts when an end pose of
// either move conflicts with the other move (the sweep contains its end poses), so the
// relation is monotone under containment even inside the tolerance band: a schedule that
// is conflict-free move by move is conflict-free pose by pose too.
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <span>
#include <vector>

#include "model/instance.hpp"

namespace duet {

// Two arms of a cell, first < second: the sides A and B of their relation.
struct ArmPair {
  int first = 0;
  int second = 1;
  friend bool operator==(ArmPair, ArmPair) = default;
};

struct ConflictOptions {
  double tolerance_mm = 1.0;  // reported conflicts are at most this far apart
  int threads = 0;            // 0: all hardware threads
  // Above this many state pairs the relation is not precomputed but computed on demand.
  std::uint64_t dense_limit = 40'000'000;
  // On demand, computed pairs are memoized up to this many bytes (then dropped and restarted).
  std::size_t memo_bytes = std::size_t{256} << 20;
};

// Standing at u (u == v) or moving between u and v; node indices of that arm.
struct ArmState {
  int u = 0;
  int v = 0;
  [[nodiscard]] bool is_pose() const { return u == v; }
};

inline std::uint32_t state_index(ArmState s) {
  const auto lo = static_cast<std::uint32_t>(std::min(s.u, s.v));
  const auto hi = static_cast<std::uint32_t>(std::max(s.u, s.v));
  return hi * (hi + 1) / 2 + lo;
}
inline std::uint32_t state_count(int nodes) {
  const auto n = static_cast<std::uint32_t>(nodes);
  return n * (n + 1) / 2;
}

// Every state of an arm with `nodes` nodes, in ascending state_index order.
std::vector<ArmState> all_states(int nodes);

// Precomputed geometry of one state: its path and conservative bounding boxes.
struct StateSweep {
  Config q0;
  Config dq;                    // q(s) = q0 + s dq
  std::array<double, 3> speed;  // bound on axis-point speed per unit s: base, link 1, link 2
  std::array<Box, 3> box;       // bounding box of each shape's sweep (radius and margin included)
  Box all;
  // Forward kinematics at s = i / 2^table_depth, i = 0..2^table_depth (one entry for a
  // pose): the coarse levels of every pair test look up instead of evaluating sin/cos.
  int table_depth = 0;
  std::vector<ArmPose> table;
};

StateSweep make_sweep(const ArmModel& arm, const Config& from, const Config& to, double margin,
                      int table_depth = 0);

// Where a conflict was found: the path parameters (s of A, t of B) whose shapes touch or
// are within the tolerance of touching. Lets tests check each answer independently.
struct ConflictWitness {
  double s = 0.0;
  double t = 0.0;
};

// The pair test itself, on two sweeps. Pure: no caching.
bool sweeps_conflict(const ArmModel& arm_a, const StateSweep& a, const ArmModel& arm_b,
                     const StateSweep& b, double margin, double tolerance,
                     ConflictWitness* witness = nullptr);

// Whether any shape of arm `pair.first` can ever come within the tolerance of any shape of
// arm `pair.second`, over every configuration of their joint-space paths (each lies in the box
// spanned by the arm's node configurations). False is a proof that no two states of the pair
// conflict: a branch and bound over the two boxes discards box pairs whose centre shapes are
// farther apart than the radii, the margin and the boxes' speed bounds (as the pair test does).
bool shadows_can_meet(const Instance& instance, ArmPair pair, const ConflictOptions& options);

// Immutable once made: built by the constructor or, for the disk cache, made from stored bits
// by from_cached_bits (only the on-demand memo changes later, behind a mutex).
class ConflictRelation {
 public:
  // Builds the relation of the pair (of A and B in a two-arm cell): dense (every pair of states
  // precomputed in parallel) when the pair count is at most options.dense_limit, otherwise on
  // demand (memoized). Throws UsageError unless the tolerance is a finite number > 0.
  ConflictRelation(const Instance& instance, ArmPair pair, const ConflictOptions& options);
  ConflictRelation(const Instance& instance, const ConflictOptions& options)
      : ConflictRelation(instance, ArmPair{0, 1}, options) {}

  // The relation of a pair whose shadows never meet (shadows_can_meet() false): every answer is
  // false, no pair of states is tested, nothing is stored.
  [[nodiscard]] static std::unique_ptr<ConflictRelation> disjoint(const Instance& instance,
                                                                  ArmPair pair,
                                                                  const ConflictOptions& options);

  // The sizes the relation of the pair has under `options`, without testing a pair of states:
  // dense or on demand, states per side, words per row of dense bits. Throws as the constructor.
  struct Layout {
    bool dense = true;
    std::array<std::uint32_t, 2> states{};  // sides A and B
    std::size_t row_words = 0;
    [[nodiscard]] std::size_t words() const { return row_words * states[0]; }  // dense bits
  };
  [[nodiscard]] static Layout layout(const Instance& instance, ArmPair pair,
                                     const ConflictOptions& options);
  [[nodiscard]] static Layout layout(const Instance& instance, const ConflictOptions& options) {
    return layout(instance, ArmPair{0, 1}, options);
  }

  // Roughly how many seconds the dense build of the pair would take on this machine: `samples`
  // x `samples` pair tests between random states of the two sides (their sweeps included) timed
  // on one thread and scaled to every pair of states over options.threads. Tens of milliseconds;
  // it errs high (the samples' sweeps weigh more than in a full build). For the choice between
  // a dense build and an on-demand relation when a command's time limit is short.
  [[nodiscard]] static double estimate_dense_seconds(const Instance& instance, ArmPair pair,
                                                     const ConflictOptions& options,
                                                     int samples = 80);

  // The dense relation from bits stored earlier (the disk cache, which checks them against
  // cache_key): `load_seconds` becomes build_seconds(). Throws std::invalid_argument unless the
  // layout is dense and `bits` has layout().words() words.
  [[nodiscard]] static std::unique_ptr<ConflictRelation> from_cached_bits(
      const Instance& instance, ArmPair pair, const ConflictOptions& options,
      std::vector<std::uint64_t> bits, double load_seconds);
  [[nodiscard]] static std::unique_ptr<ConflictRelation> from_cached_bits(
      const Instance& instance, const ConflictOptions& options, std::vector<std::uint64_t> bits,
      double load_seconds) {
    return from_cached_bits(instance, ArmPair{0, 1}, options, std::move(bits), load_seconds);
  }

  [[nodiscard]] bool conflict(ArmState a, ArmState b) const;
  // The same answer as conflict(), without the on-demand memo: for one-off look-ups spread over
  // many A states (sampling), which would otherwise fill the memo with a row per sample.
  [[nodiscard]] bool conflict_unmemoized(ArmState a, ArmState b) const;
  // conflict() of one state against many of the other side: out[k] = conflict(s, others[k])
  // when s is an A state (side 0), conflict(others[k], s) when it is a B state (side 1). The
  // same answers, with one look-up of the memo for the whole list rather than one per pair
  // (the timed-event builders test every state of one chain against the other whole chain).
  void conflicts(int side, ArmState s, std::span<const ArmState> others, std::uint8_t* out) const;
  // Dense relations only: the bits of A's state `a` against every B state, for callers that
  // test one A state against many B states (`row_conflict(row, state_index(b))`).
  [[nodiscard]] const std::uint64_t* dense_row(ArmState a) const {
    return &bits_[state_index(a) * row_words_];
  }
  static bool row_conflict(const std::uint64_t* row, std::uint32_t ib) {
    return (row[ib / 64] >> (ib % 64) & 1ULL) != 0;
  }
  [[nodiscard]] bool dense() const { return dense_; }
  // Made by disjoint(): the two arms can never touch.
  [[nodiscard]] bool never() const { return never_; }
  [[nodiscard]] ArmPair arms() const { return pair_; }
  // States of side 0 (A, the pair's first arm) or 1 (B, its second).
  [[nodiscard]] std::uint32_t states(int side) const { return count_[side]; }
  [[nodiscard]] double tolerance() const { return options_.tolerance_mm; }
  // Seconds spent on the sweeps and, when dense, the full relation (or the cache load).
  [[nodiscard]] double build_seconds() const { return build_seconds_; }
  // Pair tests run so far (build plus on-demand), for statistics.
  [[nodiscard]] std::uint64_t pair_tests() const { return tests_.load(); }

  // Key of everything the relation depends on (the pair's two arms: geometry, node
  // configurations; margin, tolerance, algorithm version), for the disk cache: a pair's key
  // does not change when another arm of the cell does. For A and B of a two-arm cell it is the
  // key earlier versions used.
  [[nodiscard]] static std::uint64_t cache_key(const Instance& instance, ArmPair pair,
                                               const ConflictOptions& options);
  [[nodiscard]] static std::uint64_t cache_key(const Instance& instance,
                                               const ConflictOptions& options) {
    return cache_key(instance, ArmPair{0, 1}, options);
  }

  // Raw dense bits (row per A state, `row_words()` words a row) for the cache.
  [[nodiscard]] const std::vector<std::uint64_t>& bits() const { return bits_; }
  [[nodiscard]] std::size_t row_words() const { return row_words_; }

 private:
  // Sizes, and the sweeps when on demand; the dense bits are left to the caller.
  ConflictRelation(const Instance& instance, ArmPair pair, const ConflictOptions& options,
                   const Layout& layout);
  void build_dense();
  bool compute(std::uint32_t ia, std::uint32_t ib) const;  // dense build: sweeps_ made
  bool compute(ArmState a, ArmState b) const;              // on demand: sweeps made on use
  const StateSweep& sweep_on_demand(int side, ArmState s) const;
  void make_sweeps(int table_depth);

  const Instance* instance_;
  ArmPair pair_;
  std::array<int, 2> arm_{};  // the instance's arm of each side
  ConflictOptions options_;
  std::array<std::uint32_t, 2> count_{};
  std::array<std::vector<StateSweep>, 2> sweeps_;  // during the dense build only
  // On demand, a state's sweep is made at its first pair test: a 3 000-task cell has millions
  // of states, and making every sweep up front took longer than a search's whole time limit.
  mutable std::mutex sweep_mutex_;
  mutable std::array<std::vector<std::unique_ptr<StateSweep>>, 2> lazy_sweeps_;
  bool dense_ = true;
  bool never_ = false;
  std::size_t row_words_ = 0;
  std::vector<std::uint64_t> bits_;
  double build_seconds_ = 0.0;
  mutable std::atomic<std::uint64_t> tests_{0};
  mutable std::mutex memo_mutex_;
  // On-demand memo: per A state a row of known bits and value bits over the B states, made on
  // first use, so that one A state's look-ups against many B states stay in cache; all rows
  // are dropped when they would exceed options_.memo_bytes.
  std::uint64_t* memo_row(std::uint32_t ia, bool create) const;  // caller holds memo_mutex_
  mutable std::vector<std::int32_t> memo_slot_;                  // per A state: row or -1
  mutable std::vector<std::uint32_t> memo_used_;
  mutable std::vector<std::uint64_t> memo_bits_;
};

}  // namespace duet
