#include "model/conflict.hpp"
#include "core/errors.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

#include "core/hash.hpp"
#include "core/rng.hpp"

namespace duet {
namespace {

constexpr std::uint64_t kAlgorithmVersion = 1;  // bump when the pair test changes
constexpr double kRoundoff = 1e-9;              // mm; keeps pruning safe against rounding

struct Shapes {
  std::array<Vec2, 3> p;  // segment starts: base, base, elbow
  std::array<Vec2, 3> q;  // segment ends:   base, elbow, tool
};

// Shapes at path parameter s, the centre of a box of half-width h (a dyadic rational).
Shapes shapes_at(const ArmModel& arm, const StateSweep& w, double s, double h) {
  ArmPose pose;
  if (w.table.size() == 1) {
    pose = w.table[0];
  } else if (!w.table.empty() && h * static_cast<double>(1 << w.table_depth) >= 1.0) {
    pose = w.table[static_cast<std::size_t>(s * static_cast<double>(1 << w.table_depth))];
  } else {
    pose = forward(arm, {w.q0.q1 + s * w.dq.q1, w.q0.q2 + s * w.dq.q2});
  }
  return {{arm.base, arm.base, pose.elbow}, {arm.base, pose.elbow, pose.tool}};
}

std::array<double, 3> radii(const ArmModel& arm) {
  return {arm.base_radius.value(), arm.link1_radius.value(), arm.link2_radius.value()};
}

// Link pairs (k, l) as bits 3k + l; the base-base pair is never tested: bases do not
// move, and the instance rejects homes (hence bases) that touch.
constexpr unsigned kAllPairs = 0x1FEu;

struct Box2 {
  double s, h, t, g;
  unsigned mask;
};

void parallel_for(std::uint32_t count, int threads, const auto& body) {
  std::atomic<std::uint32_t> next{0};
  auto worker = [&] {
    for (;;) {
      const std::uint32_t begin = next.fetch_add(16);
      if (begin >= count) return;
      const std::uint32_t end = std::min(count, begin + 16);
      for (std::uint32_t i = begin; i < end; ++i) body(i);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();
}

}  // namespace

std::vector<ArmState> all_states(int nodes) {
  std::vector<ArmState> states;
  states.reserve(state_count(nodes));
  for (int v = 0; v < nodes; ++v)
    for (int u = 0; u <= v; ++u) states.push_back({u, v});  // ascending state_index
  return states;
}

StateSweep make_sweep(const ArmModel& arm, const Config& from, const Config& to, double margin,
                      int table_depth) {
  StateSweep w;
  w.q0 = from;
  w.dq = {to.q1 - from.q1, to.q2 - from.q2};
  w.table_depth = table_depth;
  if (from == to) {
    w.table.push_back(forward(arm, from));
  } else if (table_depth > 0) {
    const int n = 1 << table_depth;
    for (int i = 0; i <= n; ++i) {
      const double s = static_cast<double>(i) / n;
      w.table.push_back(forward(arm, {from.q1 + s * w.dq.q1, from.q2 + s * w.dq.q2}));
    }
  }
  const double v1 = arm.link1.value() * std::abs(w.dq.q1);
  w.speed = {0.0, v1, v1 + arm.link2.value() * std::abs(w.dq.q1 + w.dq.q2)};
  // Samples every <= 10 mm of axis travel; any s is within 1/(2K) of a sample.
  const int k = std::max(1, static_cast<int>(std::ceil(w.speed[2] / 10.0)));
  const auto r = radii(arm);
  for (int i = 0; i <= k; ++i) {
    const double s = static_cast<double>(i) / k;
    const ArmPose pose = forward(arm, {from.q1 + s * w.dq.q1, from.q2 + s * w.dq.q2});
    const Shapes sh{{arm.base, arm.base, pose.elbow}, {arm.base, pose.elbow, pose.tool}};
    for (std::size_t c = 0; c < 3; ++c) {
      const double grow = r[c] + margin + w.speed[c] / (2.0 * k) + kRoundoff;
      w.box[c].add(sh.p[c], grow);
      w.box[c].add(sh.q[c], grow);
    }
  }
  for (const auto& b : w.box) w.all.add(b);
  return w;
}

bool sweeps_conflict(const ArmModel& arm_a, const StateSweep& a, const ArmModel& arm_b,
                     const StateSweep& b, double margin, double tolerance,
                     ConflictWitness* witness) {
  if (!a.all.overlaps(b.all)) return false;
  unsigned root = 0;
  for (unsigned k = 0; k < 3; ++k)
    for (unsigned l = 0; l < 3; ++l)
      if ((kAllPairs >> (3 * k + l) & 1u) && a.box[k].overlaps(b.box[l])) root |= 1u << (3 * k + l);
  if (root == 0) return false;

  const auto ra = radii(arm_a);
  const auto rb = radii(arm_b);
  thread_local std::vector<Box2> stack;
  stack.clear();
  stack.push_back({0.5, 0.5, 0.5, 0.5, root});
  while (!stack.empty()) {
    const Box2 box = stack.back();
    stack.pop_back();
    const Shapes sa = shapes_at(arm_a, a, box.s, box.h);
    const Shapes sb = shapes_at(arm_b, b, box.t, box.g);
    unsigned keep = 0;
    double slack_a = 0.0;
    double slack_b = 0.0;
    for (unsigned k = 0; k < 3; ++k) {
      for (unsigned l = 0; l < 3; ++l) {
        if (!(box.mask >> (3 * k + l) & 1u)) continue;
        const double gap =
            segment_distance(sa.p[k], sa.q[k], sb.p[l], sb.q[l]) - ra[k] - rb[l] - 2.0 * margin;
        const double da = a.speed[k] * box.h;
        const double db = b.speed[l] * box.g;
        if (gap > da + db + kRoundoff) continue;  // proven apart on the whole box
        // The shapes at (s, t) touch (a true conflict), or the box is fine enough that
        // they are within the tolerance of touching.
        if (gap <= 0.0 || da + db <= tolerance) {
          if (witness) *witness = {box.s, box.t};
          return true;
        }
        keep |= 1u << (3 * k + l);
        slack_a = std::max(slack_a, da);
        slack_b = std::max(slack_b, db);
      }
    }
    if (keep == 0) continue;
    if (slack_a >= slack_b) {
      const double h = box.h / 2.0;
      stack.push_back({box.s - h, h, box.t, box.g, keep});
      stack.push_back({box.s + h, h, box.t, box.g, keep});
    } else {
      const double g = box.g / 2.0;
      stack.push_back({box.s, box.h, box.t - g, g, keep});
      stack.push_back({box.s, box.h, box.t + g, g, keep});
    }
  }
  return false;
}

bool shadows_can_meet(const Instance& instance, ArmPair pair, const ConflictOptions& options) {
  // Each arm's configurations over its whole plan lie in the box of its node configurations
  // (every state is a straight joint-space path between two nodes). On a sub-box of half-widths
  // (h1, h2) around c, every axis point of link 1 stays within L1 h1 of its place at c and every
  // point of link 2 within L1 h1 + L2 (h1 + h2) (the speed bounds of make_sweep).
  struct Side {
    const ArmModel* arm;
    double c1, c2, h1, h2;
  };
  auto side_of = [&](int a) {
    const auto& cfg = instance.nodes(a).config;
    double lo1 = cfg[0].q1, hi1 = lo1, lo2 = cfg[0].q2, hi2 = lo2;
    for (const Config& q : cfg) {
      lo1 = std::min(lo1, q.q1), hi1 = std::max(hi1, q.q1);
      lo2 = std::min(lo2, q.q2), hi2 = std::max(hi2, q.q2);
    }
    return Side{&instance.arm(a), (lo1 + hi1) / 2, (lo2 + hi2) / 2, (hi1 - lo1) / 2,
                (hi2 - lo2) / 2};
  };
  auto slack = [](const Side& s) {
    const double v1 = s.arm->link1.value() * s.h1;
    return std::array<double, 3>{0.0, v1, v1 + s.arm->link2.value() * (s.h1 + s.h2)};
  };
  const double margin = instance.safety_margin().value();
  const double tolerance = options.tolerance_mm;
  std::vector<std::pair<Side, Side>> stack{{side_of(pair.first), side_of(pair.second)}};
  // Far beyond what separated arms need (a few hundred boxes); past it, "may meet" is the safe
  // answer.
  for (int visited = 0; !stack.empty(); ++visited) {
    if (visited > 200000) return true;
    const auto [a, b] = stack.back();
    stack.pop_back();
    const auto sa = shapes(*a.arm, {a.c1, a.c2}, margin);
    const auto sb = shapes(*b.arm, {b.c1, b.c2}, margin);
    const auto va = slack(a);
    const auto vb = slack(b);
    bool open = false;
    for (unsigned k = 0; k < 3; ++k)
      for (unsigned l = 0; l < 3; ++l) {
        if (!(kAllPairs >> (3 * k + l) & 1u)) continue;
        const double gap = clearance(sa[k], sb[l]);
        if (gap > va[k] + vb[l] + tolerance + kRoundoff) continue;  // apart on these boxes
        if (gap <= 0.0 || va[k] + vb[l] <= tolerance) return true;
        open = true;
      }
    if (!open) continue;
    // Halve the half-width that contributes the most slack.
    const double w[4] = {
        (a.arm->link1.value() + a.arm->link2.value()) * a.h1, a.arm->link2.value() * a.h2,
        (b.arm->link1.value() + b.arm->link2.value()) * b.h1, b.arm->link2.value() * b.h2};
    const int d = static_cast<int>(std::max_element(w, w + 4) - w);
    Side x = d < 2 ? a : b;
    double& c = d % 2 == 0 ? x.c1 : x.c2;
    double& h = d % 2 == 0 ? x.h1 : x.h2;
    h /= 2;
    c -= h;
    Side y = x;
    (d % 2 == 0 ? y.c1 : y.c2) += 2 * h;
    if (d < 2)
      stack.push_back({x, b}), stack.push_back({y, b});
    else
      stack.push_back({a, x}), stack.push_back({a, y});
  }
  return false;
}

ConflictRelation::Layout ConflictRelation::layout(const Instance& instance, ArmPair pair,
                                                  const ConflictOptions& options) {
  if (!(options.tolerance_mm > 0.0) || !std::isfinite(options.tolerance_mm))
    throw UsageError("--tolerance", "must be a finite number > 0 mm");
  if (!(0 <= pair.first && pair.first < pair.second && pair.second < instance.num_arms()))
    throw std::invalid_argument("conflict relation: not a pair of the cell's arms");
  Layout l;
  l.states[0] = state_count(instance.nodes(pair.first).size());
  l.states[1] = state_count(instance.nodes(pair.second).size());
  l.dense = static_cast<std::uint64_t>(l.states[0]) * l.states[1] <= options.dense_limit;
  l.row_words = (l.states[1] + 63) / 64;
  return l;
}

ConflictRelation::ConflictRelation(const Instance& instance, ArmPair pair,
                                   const ConflictOptions& options, const Layout& layout)
    : instance_(&instance),
      pair_(pair),
      arm_{pair.first, pair.second},
      options_(options),
      count_(layout.states),
      dense_(layout.dense),
      row_words_(layout.row_words) {
  if (!dense_) {
    const auto start = std::chrono::steady_clock::now();
    for (int side = 0; side < 2; ++side) lazy_sweeps_[side].resize(count_[side]);
    build_seconds_ =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
}

std::unique_ptr<ConflictRelation> ConflictRelation::disjoint(const Instance& instance, ArmPair pair,
                                                             const ConflictOptions& options) {
  Layout l = layout(instance, pair, options);
  l.dense = false;
  std::unique_ptr<ConflictRelation> rel(new ConflictRelation(instance, pair, options, l));
  rel->never_ = true;
  for (auto& sweeps : rel->lazy_sweeps_) sweeps.clear();  // never made
  return rel;
}

const StateSweep& ConflictRelation::sweep_on_demand(int side, ArmState s) const {
  std::lock_guard lock(sweep_mutex_);
  auto& slot = lazy_sweeps_[side][state_index(s)];
  if (!slot) {
    const auto& nodes = instance_->nodes(arm_[side]);
    slot = std::make_unique<StateSweep>(make_sweep(instance_->arm(arm_[side]), nodes.config[s.u],
                                                   nodes.config[s.v],
                                                   instance_->safety_margin().value(), 0));
  }
  return *slot;
}

bool ConflictRelation::compute(ArmState a, ArmState b) const {
  tests_.fetch_add(1, std::memory_order_relaxed);
  return sweeps_conflict(instance_->arm(arm_[0]), sweep_on_demand(0, a), instance_->arm(arm_[1]),
                         sweep_on_demand(1, b), instance_->safety_margin().value(),
                         options_.tolerance_mm);
}

double ConflictRelation::estimate_dense_seconds(const Instance& instance, ArmPair pair,
                                                const ConflictOptions& options, int samples) {
  ConflictOptions lazy = options;
  lazy.dense_limit = 0;  // sweeps made at first use, nothing precomputed
  const ConflictRelation rel(instance, pair, lazy);
  Rng rng(0x5eed);  // the same states every time: only the clock varies
  auto draw = [&](int side) {
    const int n = static_cast<int>(instance.nodes(rel.arm_[side]).size());
    const int u = rng.index(n), v = rng.index(n);
    return ArmState{std::min(u, v), std::max(u, v)};
  };
  std::vector<ArmState> a, b;
  for (int k = 0; k < samples; ++k) a.push_back(draw(0)), b.push_back(draw(1));
  const auto t0 = std::chrono::steady_clock::now();
  std::uint64_t hits = 0;
  for (const ArmState sa : a)
    for (const ArmState sb : b) hits += rel.conflict_unmemoized(sa, sb) ? 1 : 0;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  (void)hits;
  const Layout l = layout(instance, pair, options);
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double pairs = static_cast<double>(l.states[0]) * static_cast<double>(l.states[1]);
  return seconds / (static_cast<double>(samples) * samples) * pairs / threads;
}

bool ConflictRelation::conflict_unmemoized(ArmState a, ArmState b) const {
  if (dense_ || never_) return conflict(a, b);
  // The monotone rule of conflict(): a move conflicts whenever one of its end poses does.
  return (!a.is_pose() && !b.is_pose() &&
          (conflict_unmemoized({a.u, a.u}, b) || conflict_unmemoized({a.v, a.v}, b) ||
           conflict_unmemoized(a, {b.u, b.u}) || conflict_unmemoized(a, {b.v, b.v}))) ||
         compute(a, b);
}

void ConflictRelation::make_sweeps(int table_depth) {
  const double margin = instance_->safety_margin().value();
  for (int side = 0; side < 2; ++side) {
    const auto& nodes = instance_->nodes(arm_[side]);
    auto& sweeps = sweeps_[side];
    sweeps.resize(count_[side]);
    for (const ArmState st : all_states(nodes.size()))
      sweeps[state_index(st)] = make_sweep(instance_->arm(arm_[side]), nodes.config[st.u],
                                           nodes.config[st.v], margin, table_depth);
  }
}

ConflictRelation::ConflictRelation(const Instance& instance, ArmPair pair,
                                   const ConflictOptions& options)
    : ConflictRelation(instance, pair, options, layout(instance, pair, options)) {
  if (dense_) build_dense();
}

std::unique_ptr<ConflictRelation> ConflictRelation::from_cached_bits(
    const Instance& instance, ArmPair pair, const ConflictOptions& options,
    std::vector<std::uint64_t> bits, double load_seconds) {
  const Layout l = layout(instance, pair, options);
  if (!l.dense)
    throw std::invalid_argument("conflict relation: stored bits for a relation computed on demand");
  if (bits.size() != l.words())
    throw std::invalid_argument("conflict relation: " + std::to_string(bits.size()) +
                                " stored words, expected " + std::to_string(l.words()));
  std::unique_ptr<ConflictRelation> rel(new ConflictRelation(instance, pair, options, l));
  rel->bits_ = std::move(bits);
  rel->build_seconds_ = load_seconds;
  return rel;
}

bool ConflictRelation::compute(std::uint32_t ia, std::uint32_t ib) const {
  tests_.fetch_add(1, std::memory_order_relaxed);
  return sweeps_conflict(instance_->arm(arm_[0]), sweeps_[0][ia], instance_->arm(arm_[1]),
                         sweeps_[1][ib], instance_->safety_margin().value(), options_.tolerance_mm);
}

void ConflictRelation::build_dense() {
  const auto start = std::chrono::steady_clock::now();
  // Every pair test visits the coarse levels of both paths: tabulate them (2^6 + 1 poses a
  // state). Only the dense build tests every pair; the sweeps are dropped after it.
  make_sweeps(6);
  bits_.assign(row_words_ * count_[0], 0);
  auto set = [&](std::uint32_t ia, std::uint32_t ib) {
    bits_[ia * row_words_ + ib / 64] |= 1ULL << (ib % 64);
  };
  auto get = [&](std::uint32_t ia, std::uint32_t ib) {
    return bits_[ia * row_words_ + ib / 64] >> (ib % 64) & 1ULL;
  };
  const int na = instance_->nodes(arm_[0]).size();
  const int nb = instance_->nodes(arm_[1]).size();
  const int threads = options_.threads > 0
                          ? options_.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // A row is one A state; rows are written by one thread each. Phase 1: every pair with
  // a pose on at least one side.
  std::vector<std::uint32_t> pose_b(static_cast<std::size_t>(nb));
  for (int w = 0; w < nb; ++w) pose_b[w] = state_index({w, w});
  const std::vector<ArmState> a_states = all_states(na);
  parallel_for(count_[0], threads, [&](std::uint32_t ia) {
    if (a_states[ia].is_pose()) {
      for (std::uint32_t ib = 0; ib < count_[1]; ++ib)
        if (compute(ia, ib)) set(ia, ib);
    } else {
      for (const auto ib : pose_b)
        if (compute(ia, ib)) set(ia, ib);
    }
  });
  // Phase 2: move-move. A move's shadow contains its end poses, so a conflict of either
  // end pose with the other move implies the move-move conflict without a test.
  std::vector<ArmState> b_moves;
  for (const ArmState sb : all_states(nb))
    if (!sb.is_pose()) b_moves.push_back(sb);
  std::vector<ArmState> a_moves;
  for (const ArmState sa : a_states)
    if (!sa.is_pose()) a_moves.push_back(sa);
  parallel_for(static_cast<std::uint32_t>(a_moves.size()), threads, [&](std::uint32_t m) {
    const ArmState sa = a_moves[m];
    const std::uint32_t ia = state_index(sa);
    const std::uint32_t pu = state_index({sa.u, sa.u});
    const std::uint32_t pv = state_index({sa.v, sa.v});
    for (const ArmState sb : b_moves) {
      const std::uint32_t ib = state_index(sb);
      const bool implied =
          get(pu, ib) || get(pv, ib) || get(ia, pose_b[sb.u]) || get(ia, pose_b[sb.v]);
      if (implied || compute(ia, ib)) set(ia, ib);
    }
  });
  for (auto& sweeps : sweeps_) std::vector<StateSweep>().swap(sweeps);
  build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::uint64_t* ConflictRelation::memo_row(std::uint32_t ia, bool create) const {
  if (memo_slot_.empty()) memo_slot_.assign(count_[0], -1);
  if (memo_slot_[ia] < 0) {
    if (!create) return nullptr;
    const std::size_t row = 2 * row_words_;  // known bits, then value bits
    if ((memo_used_.size() + 1) * row * sizeof(std::uint64_t) > options_.memo_bytes) {
      for (const std::uint32_t u : memo_used_) memo_slot_[u] = -1;
      memo_used_.clear();
      memo_bits_.clear();
    }
    // All the memo's capacity at once: growing by doubling would copy it and peak at 1.5 times
    // memo_bytes.
    if (memo_bits_.capacity() == 0)
      memo_bits_.reserve(std::min(options_.memo_bytes / sizeof(std::uint64_t) / row,
                                  static_cast<std::size_t>(count_[0])) *
                         row);
    memo_slot_[ia] = static_cast<std::int32_t>(memo_used_.size());
    memo_used_.push_back(ia);
    memo_bits_.resize(memo_bits_.size() + row, 0);
  }
  return &memo_bits_[static_cast<std::size_t>(memo_slot_[ia]) * 2 * row_words_];
}

bool ConflictRelation::conflict(ArmState a, ArmState b) const {
  const std::uint32_t ia = state_index(a);
  const std::uint32_t ib = state_index(b);
  if (dense_) return bits_[ia * row_words_ + ib / 64] >> (ib % 64) & 1ULL;
  if (never_) return false;
  const std::size_t w = ib / 64;
  const std::uint64_t bit = 1ULL << (ib % 64);
  {
    std::lock_guard lock(memo_mutex_);
    if (const std::uint64_t* row = memo_row(ia, false); row && (row[w] & bit))
      return (row[row_words_ + w] & bit) != 0;
  }
  // As in the dense build: a move conflicts whenever one of its end poses does, which
  // keeps the relation monotone under containment also inside the tolerance band.
  const bool c = (!a.is_pose() && !b.is_pose() &&
                  (conflict({a.u, a.u}, b) || conflict({a.v, a.v}, b) || conflict(a, {b.u, b.u}) ||
                   conflict(a, {b.v, b.v}))) ||
                 compute(a, b);
  std::lock_guard lock(memo_mutex_);
  std::uint64_t* row = memo_row(ia, true);
  row[w] |= bit;
  if (c) row[row_words_ + w] |= bit;
  return c;
}

void ConflictRelation::conflicts(int side, ArmState s, std::span<const ArmState> others,
                                 std::uint8_t* out) const {
  const std::uint32_t is = state_index(s);
  if (never_) {
    std::fill(out, out + others.size(), std::uint8_t{0});
    return;
  }
  if (dense_) {
    for (std::size_t k = 0; k < others.size(); ++k) {
      const std::uint32_t io = state_index(others[k]);
      const std::uint32_t ia = side == 0 ? is : io, ib = side == 0 ? io : is;
      out[k] = (bits_[ia * row_words_ + ib / 64] >> (ib % 64)) & 1ULL;
    }
    return;
  }
  // The pairs the memo knows, under one lock; the rest through conflict() (which computes and
  // memoizes them), after it is released.
  std::vector<std::size_t> unknown;
  {
    std::lock_guard lock(memo_mutex_);
    const std::uint64_t* fixed_row = side == 0 ? memo_row(is, false) : nullptr;
    for (std::size_t k = 0; k < others.size(); ++k) {
      const std::uint32_t io = state_index(others[k]);
      const std::uint64_t* row = side == 0 ? fixed_row : memo_row(io, false);
      const std::uint32_t ib = side == 0 ? io : is;
      const std::uint64_t bit = 1ULL << (ib % 64);
      if (row && (row[ib / 64] & bit))
        out[k] = (row[row_words_ + ib / 64] & bit) != 0;
      else
        unknown.push_back(k);
    }
  }
  for (const std::size_t k : unknown)
    out[k] = side == 0 ? conflict(s, others[k]) : conflict(others[k], s);
}

std::uint64_t ConflictRelation::cache_key(const Instance& instance, ArmPair pair,
                                          const ConflictOptions& options) {
  Hasher h;
  h.u64(kAlgorithmVersion).f64(options.tolerance_mm).f64(instance.safety_margin().value());
  for (const int a : {pair.first, pair.second}) {
    const ArmModel& arm = instance.arm(a);
    h.f64(arm.base.x()).f64(arm.base.y()).f64(arm.link1.value()).f64(arm.link2.value());
    for (const double r : radii(arm)) h.f64(r);
    const auto& nodes = instance.nodes(a);
    h.u64(static_cast<std::uint64_t>(nodes.size()));
    for (const auto& q : nodes.config) h.f64(q.q1).f64(q.q2);
  }
  return h.digest();
}

}  // namespace duet
