#include "model/problem_builder.hpp"

#include <bit>
#include <unordered_map>

namespace duet {

TimedEventBuilder::TimedEventBuilder(const Instance& instance, const ConflictRelation& relation)
    : instance_(&instance), relation_(&relation) {}

TimedEventBuilder::Chain TimedEventBuilder::chain(int side, const std::vector<int>& tasks) const {
  const std::vector<Operation> ops = operation_chain(*instance_, arm_of(side), tasks);
  Chain c;
  c.points.push_back({0, 0});
  c.ops.push_back({0, 0});
  for (const Operation& op : ops) {
    c.durations.push_back(op.end - op.start);
    c.points.push_back({op.to, op.to});
    c.ops.push_back(op.state());
  }
  return c;
}

bool TimedEventBuilder::conflict(int side, ArmState mine, ArmState other) const {
  const ArmState a = side == 0 ? mine : other, b = side == 0 ? other : mine;
  if (relation_->dense())
    return ConflictRelation::row_conflict(relation_->dense_row(a), state_index(b));
  return relation_->conflict(a, b);
}

void TimedEventBuilder::set_base(const Plan& base) {
  for (int side = 0; side < 2; ++side) {
    Rows& r = rows_[static_cast<std::size_t>(side)];
    const auto& fixed = base.tasks[static_cast<std::size_t>(arm_of(1 - side))];
    if (r.valid && r.fixed_tasks == fixed) continue;
    Chain next = chain(1 - side, fixed);
    if (r.slot.empty()) r.slot.assign(relation_->states(side), -1);
    if (r.valid) {
      rebase(side, base.tasks[static_cast<std::size_t>(arm_of(side))], std::move(next));
    } else {
      r.fixed = std::move(next);
      r.words = (r.fixed.points.size() + 63) / 64;
    }
    r.fixed_tasks = fixed;
    r.valid = true;
    if (r.positions) {  // forget the old chain's positions
      for (const ArmState st : r.position_states) {
        r.point_at[state_index(st)] = -1;
        r.op_at[state_index(st)] = -1;
      }
      r.position_states.clear();
      r.positions = false;
    }
  }
}

// The other arm's base chain changed (an accepted move): rows are bit sets over its positions,
// so the rows of this arm's own base states are carried over bit by bit from where each state
// sat in the old chain (a move changes a few states and shifts the rest), looking up only the
// new states; all other rows are dropped.
void TimedEventBuilder::rebase(int side, const std::vector<int>& own_tasks, Chain next) {
  Rows& r = rows_[static_cast<std::size_t>(side)];
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // Bit index, within an old row, of each state of the old chain (points first, then ops).
  std::unordered_map<std::uint32_t, std::size_t> where;
  for (std::size_t j = 0; j < r.fixed.points.size(); ++j)
    where.try_emplace(state_index(r.fixed.points[j]), j);
  for (std::size_t j = 1; j < r.fixed.ops.size(); ++j)
    where.try_emplace(state_index(r.fixed.ops[j]), 64 * r.words + j);
  auto old_bit = [&](ArmState st) {
    const auto it = where.find(state_index(st));
    return it == where.end() ? kNone : it->second;
  };
  const std::size_t len = next.points.size(), words = (len + 63) / 64;
  std::vector<std::size_t> from_point(len), from_op(len, kNone);
  for (std::size_t j = 0; j < len; ++j) {
    from_point[j] = old_bit(next.points[j]);
    if (j > 0) from_op[j] = old_bit(next.ops[j]);
  }
  std::vector<std::uint64_t> pool;
  std::vector<std::uint32_t> used;
  const Chain own = chain(side, own_tasks);
  auto carry = [&](ArmState st) {
    const std::uint32_t index = state_index(st);
    const std::int32_t old_slot = r.slot[index];
    if (old_slot < 0) return;  // no row, or carried already
    const std::uint64_t* old = &r.pool[static_cast<std::size_t>(old_slot) * 2 * r.words];
    const std::size_t at = pool.size();
    pool.resize(at + 2 * words, 0);
    auto bit = [&](std::size_t b, const ArmState& other) {
      return b == kNone ? conflict(side, st, other) : ((old[b / 64] >> (b % 64)) & 1ULL) != 0;
    };
    for (std::size_t j = 0; j < len; ++j) {
      if (bit(from_point[j], next.points[j])) pool[at + j / 64] |= 1ULL << (j % 64);
      if (j > 0 && bit(from_op[j], next.ops[j])) pool[at + words + j / 64] |= 1ULL << (j % 64);
    }
    used.push_back(index);
    r.slot[index] = -2;  // carried (its old row is still in r.pool, not needed again)
  };
  for (std::size_t k = 0; k < own.points.size(); ++k) {
    carry(own.points[k]);
    if (k > 0) carry(own.ops[k]);
  }
  for (const std::uint32_t s : r.used) r.slot[s] = -1;
  for (std::size_t k = 0; k < used.size(); ++k) r.slot[used[k]] = static_cast<std::int32_t>(k);
  r.used = std::move(used);
  r.pool = std::move(pool);
  r.fixed = std::move(next);
  r.words = words;
}

const std::uint64_t* TimedEventBuilder::row(int side, ArmState s) {
  Rows& r = rows_[static_cast<std::size_t>(side)];
  const std::uint32_t index = state_index(s);
  if (r.slot[index] < 0) {
    r.slot[index] = static_cast<std::int32_t>(r.used.size());
    r.used.push_back(index);
    const std::size_t at = r.pool.size();
    r.pool.resize(at + 2 * r.words, 0);
    std::uint64_t* bits = &r.pool[at];
    const std::size_t len = r.fixed.points.size();
    if (relation_->dense()) {
      for (std::size_t j = 0; j < len; ++j) {
        if (conflict(side, s, r.fixed.points[j])) bits[j / 64] |= 1ULL << (j % 64);
        if (j > 0 && conflict(side, s, r.fixed.ops[j])) bits[r.words + j / 64] |= 1ULL << (j % 64);
      }
    } else {  // the other chain's points 0..len-1, then its operations 1..len-1, in one look-up
      others_.assign(r.fixed.points.begin(), r.fixed.points.end());
      others_.insert(others_.end(), r.fixed.ops.begin() + 1, r.fixed.ops.end());
      answers_.resize(others_.size());
      relation_->conflicts(side, s, others_, answers_.data());
      for (std::size_t j = 0; j < len; ++j) {
        if (answers_[j]) bits[j / 64] |= 1ULL << (j % 64);
        if (j > 0 && answers_[len + j - 1]) bits[r.words + j / 64] |= 1ULL << (j % 64);
      }
    }
  }
  return &r.pool[static_cast<std::size_t>(r.slot[index]) * 2 * r.words];
}

namespace {

// Stable counting sort of pairs by their A index (0..points-1), O(pairs + points).
void sort_by_a(std::vector<ConflictPair>& list, std::size_t points) {
  std::vector<std::size_t> start(points + 1, 0);
  for (const ConflictPair& c : list) ++start[static_cast<std::size_t>(c.i) + 1];
  for (std::size_t i = 0; i < points; ++i) start[i + 1] += start[i];
  std::vector<ConflictPair> out(list.size());
  for (const ConflictPair& c : list) out[start[static_cast<std::size_t>(c.i)]++] = c;
  list = std::move(out);
}

}  // namespace

TimedEventProblem TimedEventBuilder::build(const Plan& plan) {
  int side = -1;
  for (int k = 0; k < 2 && side < 0; ++k) {
    const Rows& r = rows_[static_cast<std::size_t>(k)];
    if (r.valid && r.fixed_tasks == plan.tasks[static_cast<std::size_t>(arm_of(1 - k))]) side = k;
  }
  if (side < 0)
    return rows_[0].valid ? build_both(plan) : timed_event_problem(*instance_, *relation_, plan);
  const Chain mine = chain(side, plan.tasks[static_cast<std::size_t>(arm_of(side))]);
  const Rows& r = rows_[static_cast<std::size_t>(side)];
  TimedEventConflicts c;
  // Pairs are (A index, B index); `k` indexes this side's chain, `j` the fixed one.
  auto emit = [&](std::vector<ConflictPair>& list, int k, const std::uint64_t* bits) {
    for (std::size_t w = 0; w < r.words; ++w)
      for (std::uint64_t x = bits[w]; x != 0; x &= x - 1) {
        const int j = static_cast<int>(w * 64) + std::countr_zero(x);
        list.push_back(side == 0 ? ConflictPair{k, j} : ConflictPair{j, k});
      }
  };
  for (std::size_t k = 0; k < mine.points.size(); ++k) {
    const int kk = static_cast<int>(k);
    // Row pointers are used before the next row() call, which may grow the pool.
    const std::uint64_t* at_point = row(side, mine.points[k]);
    emit(c.point_point, kk, at_point);
    emit(side == 0 ? c.point_op : c.op_point, kk, at_point + r.words);
    if (k == 0) continue;
    const std::uint64_t* in_op = row(side, mine.ops[k]);
    emit(side == 0 ? c.op_point : c.point_op, kk, in_op);
    emit(c.op_op, kk, in_op + r.words);
  }
  if (side == 1)  // pairs came B-index first: a stable counting sort by A index restores order
    for (auto* list : {&c.op_op, &c.point_op, &c.op_point, &c.point_point})
      sort_by_a(*list, r.fixed.points.size());
  std::vector<double> a = side == 0 ? mine.durations : r.fixed.durations;
  std::vector<double> b = side == 0 ? r.fixed.durations : mine.durations;
  return {std::move(a), std::move(b), std::move(c)};
}

TimedEventProblem TimedEventBuilder::build_both(const Plan& plan) {
  Rows& r = rows_[0];  // A's states against B's base chain
  if (!r.positions) {
    r.point_at.resize(relation_->states(1), -1);
    r.op_at.resize(relation_->states(1), -1);
    for (std::size_t j = r.fixed.points.size(); j-- > 0;) {  // the first position wins
      r.point_at[state_index(r.fixed.points[j])] = static_cast<std::int32_t>(j);
      r.position_states.push_back(r.fixed.points[j]);
      if (j == 0) continue;
      r.op_at[state_index(r.fixed.ops[j])] = static_cast<std::int32_t>(j);
      r.position_states.push_back(r.fixed.ops[j]);
    }
    r.positions = true;
  }
  const Chain mine = chain(0, plan.tasks[static_cast<std::size_t>(arm_of(0))]);
  const Chain other = chain(1, plan.tasks[static_cast<std::size_t>(arm_of(1))]);
  const std::size_t n1 = mine.points.size(), len = other.points.size();
  // Where each of B's new states sat in the base chain (-1: a state the base did not have).
  std::vector<std::int32_t> from_point(len), from_op(len, -1);
  for (std::size_t j = 0; j < len; ++j) {
    from_point[j] = r.point_at[state_index(other.points[j])];
    if (j > 0) from_op[j] = r.op_at[state_index(other.ops[j])];
  }
  // B's states the base did not have, against all of A's states (points 0..n, ops 1..n).
  std::vector<ArmState> a_states(mine.points.begin(), mine.points.end());
  a_states.insert(a_states.end(), mine.ops.begin() + 1, mine.ops.end());
  std::vector<std::uint8_t> fresh_point, fresh_op;  // (j, A state) answers, row by row
  std::vector<std::int32_t> fresh_row_point(len, -1), fresh_row_op(len, -1);
  auto look_up = [&](ArmState st, std::vector<std::uint8_t>& out) {
    const std::size_t at = out.size();
    out.resize(at + a_states.size());
    relation_->conflicts(1, st, a_states, out.data() + at);
    return static_cast<std::int32_t>(at);
  };
  for (std::size_t j = 0; j < len; ++j) {
    if (from_point[j] < 0) fresh_row_point[j] = look_up(other.points[j], fresh_point);
    if (j > 0 && from_op[j] < 0) fresh_row_op[j] = look_up(other.ops[j], fresh_op);
  }
  TimedEventConflicts c;
  auto bit = [](const std::uint64_t* bits, std::int32_t b) {
    return ((bits[static_cast<std::size_t>(b) / 64] >> (static_cast<std::size_t>(b) % 64)) &
            1ULL) != 0;
  };
  // A's state number `a` (in a_states) with its rows: against B's points and against B's ops.
  auto emit = [&](std::size_t a, const std::uint64_t* at_points, const std::uint64_t* at_ops,
                  std::vector<ConflictPair>& with_points, std::vector<ConflictPair>& with_ops,
                  int i) {
    for (std::size_t j = 0; j < len; ++j) {
      const int jj = static_cast<int>(j);
      if (from_point[j] >= 0 ? bit(at_points, from_point[j])
                             : fresh_point[static_cast<std::size_t>(fresh_row_point[j]) + a] != 0)
        with_points.push_back({i, jj});
      if (j > 0 && (from_op[j] >= 0 ? bit(at_ops, from_op[j])
                                    : fresh_op[static_cast<std::size_t>(fresh_row_op[j]) + a] != 0))
        with_ops.push_back({i, jj});
    }
  };
  for (std::size_t k = 0; k < n1; ++k) {
    const int kk = static_cast<int>(k);
    // Row pointers are used before the next row() call, which may grow the pool.
    const std::uint64_t* at_point = row(0, mine.points[k]);
    emit(k, at_point, at_point + r.words, c.point_point, c.point_op, kk);
    if (k == 0) continue;
    const std::uint64_t* in_op = row(0, mine.ops[k]);
    emit(n1 + k - 1, in_op, in_op + r.words, c.op_point, c.op_op, kk);
  }
  return {mine.durations, other.durations, std::move(c)};
}

TimedEventProblem timed_event_problem(const Instance& instance, const ConflictRelation& relation,
                                      const Plan& plan) {
  const ArmPair arms = relation.arms();
  return timed_event_problem(instance, relation, plan.tasks[static_cast<std::size_t>(arms.first)],
                             plan.tasks[static_cast<std::size_t>(arms.second)]);
}

TimedEventProblem timed_event_problem(const Instance& instance, const ConflictRelation& relation,
                                      const std::vector<int>& tasks_a,
                                      const std::vector<int>& tasks_b) {
  const auto ca = operation_chain(instance, relation.arms().first, tasks_a);
  const auto cb = operation_chain(instance, relation.arms().second, tasks_b);
  std::vector<double> a, b;
  for (const auto& op : ca) a.push_back(op.end - op.start);
  for (const auto& op : cb) b.push_back(op.end - op.start);
  // Point i is the pose after operation i (point 0: home).
  auto point = [](const std::vector<Operation>& c, std::size_t i) {
    const int node = i == 0 ? 0 : c[i - 1].to;
    return ArmState{node, node};
  };
  const std::size_t n = ca.size(), m = cb.size();
  std::vector<ArmState> point_b(m + 1), op_b(m + 1);
  for (std::size_t j = 0; j <= m; ++j) {
    point_b[j] = point(cb, j);
    op_b[j] = j > 0 ? cb[j - 1].state() : point_b[j];
  }
  TimedEventConflicts conflicts;
  auto add = [&](std::size_t i, std::size_t j, bool pp, bool op, bool oo, bool po) {
    const int ii = static_cast<int>(i), jj = static_cast<int>(j);
    if (pp) conflicts.point_point.push_back({ii, jj});
    if (op) conflicts.op_point.push_back({ii, jj});
    if (oo) conflicts.op_op.push_back({ii, jj});
    if (po) conflicts.point_op.push_back({ii, jj});
  };
  if (relation.dense()) {  // one A state's row at a time against B's state indices
    std::vector<std::uint32_t> point_bi(m + 1), op_bi(m + 1);
    for (std::size_t j = 0; j <= m; ++j)
      point_bi[j] = state_index(point_b[j]), op_bi[j] = state_index(op_b[j]);
    for (std::size_t i = 0; i <= n; ++i) {
      const std::uint64_t* at_point = relation.dense_row(point(ca, i));
      const std::uint64_t* in_op = relation.dense_row(i > 0 ? ca[i - 1].state() : point(ca, 0));
      for (std::size_t j = 0; j <= m; ++j)
        add(i, j, ConflictRelation::row_conflict(at_point, point_bi[j]),
            i > 0 && ConflictRelation::row_conflict(in_op, point_bi[j]),
            i > 0 && j > 0 && ConflictRelation::row_conflict(in_op, op_bi[j]),
            j > 0 && ConflictRelation::row_conflict(at_point, op_bi[j]));
    }
  } else {  // each A state against B's points 0..m, then its ops 1..m, in one look-up
    std::vector<ArmState> others(point_b.begin(), point_b.end());
    others.insert(others.end(), op_b.begin() + 1, op_b.end());
    std::vector<std::uint8_t> at_point(others.size()), in_op(others.size(), 0);
    for (std::size_t i = 0; i <= n; ++i) {
      relation.conflicts(0, point(ca, i), others, at_point.data());
      if (i > 0) relation.conflicts(0, ca[i - 1].state(), others, in_op.data());
      for (std::size_t j = 0; j <= m; ++j)
        add(i, j, at_point[j] != 0, i > 0 && in_op[j] != 0, i > 0 && j > 0 && in_op[m + j] != 0,
            j > 0 && at_point[m + j] != 0);
    }
  }
  return {std::move(a), std::move(b), std::move(conflicts)};
}

MultiChainProblem multi_chain_problem(const Instance& instance, const CellConflicts& conflicts,
                                      const Plan& plan) {
  const int arms = plan.arms();
  std::vector<std::vector<double>> chains(static_cast<std::size_t>(arms));
  for (int a = 0; a < arms; ++a)
    for (const Operation& op : operation_chain(instance, a, plan.tasks[a]))
      chains[a].push_back(op.end - op.start);
  std::vector<ChainConflicts> pairs;
  for (const ArmPair p : conflicts.pairs()) {
    if (!conflicts.can_meet(p.first, p.second)) continue;
    TimedEventProblem two = timed_event_problem(instance, conflicts.pair(p.first, p.second),
                                                plan.tasks[p.first], plan.tasks[p.second]);
    pairs.push_back({p.first, p.second, two.conflicts()});
  }
  return {std::move(chains), std::move(pairs)};
}

}  // namespace duet
