#include "solvers/timing/coordination.hpp"

#include <algorithm>
#include <bit>
#include <limits>

namespace duet {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Modes of a grid state (A at point i and B at point j at time t). "Now" = arrived at t.
// D: both arrived now. H: A arrived now, B was already waiting. V: B now, A was waiting.
// Hm / Vm: as H / V, and the waiting arm must leave at t (a point-point conflict, or a
// zero-duration operation that touched its waiting interval, forbids it to stay).
enum Mode : int { D = 0, H = 1, Hm = 2, V = 3, Vm = 4 };

constexpr bool a_now(int mode) {
  return mode == D || mode == H || mode == Hm;
}
constexpr bool b_now(int mode) {
  return mode == D || mode == V || mode == Vm;
}

constexpr std::uint8_t kOO = TimedEventProblem::kOpOp, kPO = TimedEventProblem::kPointOp,
                       kOP = TimedEventProblem::kOpPoint, kPP = TimedEventProblem::kPointPoint;

}  // namespace

double* CoordinationSolver::times(int i, int j) {
  const auto c = static_cast<std::size_t>(i * stride_ + j);
  double* t = &time_[c * kModes];
  if (stamp_[c] != gen_) {
    stamp_[c] = gen_;
    reached_[static_cast<std::size_t>(i) * row_words_ + static_cast<std::size_t>(j) / 64] |=
        1ULL << (j % 64);
    for (int mode = 0; mode < kModes; ++mode) t[mode] = kInf;
  }
  return t;
}

double CoordinationSolver::peek(int cell, int mode) const {
  const auto c = static_cast<std::size_t>(cell);
  return stamp_[c] == gen_ ? time_[c * kModes + static_cast<std::size_t>(mode)] : kInf;
}

// Relaxes state (i, j, mode) unless its bound t + max(X_n - X_i, Y_m - Y_j) exceeds limit_.
template <bool Record>
void CoordinationSolver::relax(int i, int j, int mode, double t, int source, int who,
                               double release) {
  const double h = std::max(x_[static_cast<std::size_t>(n_)] - x_[static_cast<std::size_t>(i)],
                            y_[static_cast<std::size_t>(m_)] - y_[static_cast<std::size_t>(j)]);
  if (t + h > limit_) {
    pruned_ = true;
    return;
  }
  const int cell = i * stride_ + j;
  double* tc = times(i, j);
  if (t < tc[mode]) {
    tc[mode] = t;
    if constexpr (Record)
      pred_[static_cast<std::size_t>(cell * kModes + mode)] =
          Pred{source, static_cast<std::int8_t>(who), release};
  }
}

template <bool FollowerB>
bool CoordinationSolver::may_wait(int fpoint, int lop) const {
  if constexpr (FollowerB)
    return fpoint == m_ || last_a_[static_cast<std::size_t>(fpoint + 1)] >= lop;
  else
    return fpoint == n_ || last_b_[static_cast<std::size_t>(fpoint + 1)] >= lop;
}

// One operation of one arm while the other stays at its point.
template <bool Record>
void CoordinationSolver::steps(int i, int j, int mode, double t, int source) {
  const bool anow = a_now(mode), bnow = b_now(mode);
  if (i < n_) {  // A performs op i+1, B stays at point j
    const double a = x_[static_cast<std::size_t>(i + 1)] - x_[static_cast<std::size_t>(i)];
    const bool zero = a == 0.0;
    // B waits a positive time unless the op is instantaneous: the wait filter applies.
    bool ok = zero || (mode != Hm && may_wait<true>(j, i + 1));
    bool must = zero && mode == Hm;
    if (ok && (mask_[(i + 1) * stride_ + j] & kOP)) {
      // A's op overlaps B's waiting interval unless it is instantaneous and B arrived now;
      // an instantaneous op while B was already waiting forces B to leave at once.
      if (!zero)
        ok = false;
      else if (!bnow)
        must = true;
    }
    if (ok) {
      const int cell = (i + 1) * stride_ + j;
      const bool bnow2 = bnow && zero;
      const int m2 = bnow2 ? D : ((must || (mask_[cell] & kPP)) ? Hm : H);
      relax<Record>(i + 1, j, m2, t + a, source, 0, 0.0);
    }
  }
  if (j < m_) {  // B performs op j+1, A stays at point i
    const double b = y_[static_cast<std::size_t>(j + 1)] - y_[static_cast<std::size_t>(j)];
    const bool zero = b == 0.0;
    bool ok = zero || (mode != Vm && may_wait<false>(i, j + 1));
    bool must = zero && mode == Vm;
    if (ok && (mask_[i * stride_ + j + 1] & kPO)) {
      if (!zero)
        ok = false;
      else if (!anow)
        must = true;
    }
    if (ok) {
      const int cell = i * stride_ + j + 1;
      const bool anow2 = anow && zero;
      const int m2 = anow2 ? D : ((must || (mask_[cell] & kPP)) ? Vm : V);
      relax<Record>(i, j + 1, m2, t + b, source, 0, 0.0);
    }
  }
}

// The follower arm has just reached point `fpoint` (relative time rq) while the leader is in
// its operation `lop` (relative span [rs, re], rq < re). Pieces:
//  T2: the follower waits until the leader reaches point lop (a grid state, follower waiting);
//  T3: the follower waits, then performs its next operation so as to arrive exactly when the
//      leader arrives at one of its points (a grid state reached by both "now").
// Relative times are measured from t0, the instant both left grid point (i0, j0).
template <bool Record, bool FollowerB>
void CoordinationSolver::follower_stop(int i0, int j0, double t0, int source, int lop, double rs,
                                       double re, int fpoint, double rq, bool allow_t2) {
  const int nl = FollowerB ? n_ : m_, nf = FollowerB ? m_ : n_;
  const double* lx = FollowerB ? x_.data() : y_.data();
  const double* fx = FollowerB ? y_.data() : x_.data();
  const double lbase = FollowerB ? lx[i0] : lx[j0];
  auto lrel = [&](int k) { return lx[k] - lbase; };
  auto at = [&](int l, int f) {
    return FollowerB ? mask_[l * stride_ + f] : mask_[f * stride_ + l];
  };
  // Bits seen from the leader/follower roles.
  const std::uint8_t lpoint_fop = FollowerB ? kPO : kOP;  // leader at a point vs follower's op
  const std::uint8_t lop_fpoint = FollowerB ? kOP : kPO;  // leader's op vs follower at a point
  auto cell_of = [&](int l, int f) { return FollowerB ? l * stride_ + f : f * stride_ + l; };
  // The follower's waiting interval overlaps the leader's operation lop.
  if (at(lop, fpoint) & lop_fpoint) return;
  if (!may_wait<FollowerB>(fpoint, lop)) return;  // T2 and T3 both wait a positive time
  if (allow_t2) {
    const int mode = (at(lop, fpoint) & kPP) ? (FollowerB ? Hm : Vm) : (FollowerB ? H : V);
    if constexpr (FollowerB)
      relax<Record>(lop, fpoint, mode, t0 + re, source, 0, 0.0);
    else
      relax<Record>(fpoint, lop, mode, t0 + re, source, 0, 0.0);
  }
  if (fpoint >= nf) return;
  const double d = fx[fpoint + 1] - fx[fpoint];  // the follower's next operation
  // Its start w lies in (rq, re]; it ends at a leader arrival lrel(k) = w + d.
  int k = lop;
  while (k <= nl && lrel(k) <= rq + d) ++k;
  for (; k <= nl && lrel(k) <= re + d; ++k) {
    const double w = lrel(k) - d, we = lrel(k);
    const int fop = fpoint + 1;
    // Check the piece only when it would improve its end state (the checks cost more).
    if (!(t0 + we < peek(cell_of(k, fop), D))) continue;
    bool ok = !(rs < we && w < re && (at(lop, fop) & kOO));
    for (int p = lop; ok && p < k; ++p) {  // leader points passed strictly inside the op
      const double tp = lrel(p);
      if (w < tp && tp < we && (at(p, fop) & lpoint_fop)) ok = false;
      const double s2 = tp, e2 = lrel(p + 1);  // leader's op p+1
      if (ok && s2 < we && w < e2 && (at(p + 1, fop) & kOO)) ok = false;
    }
    if (!ok) continue;
    if constexpr (FollowerB)
      relax<Record>(k, fop, D, t0 + we, source, 2, t0 + w);
    else
      relax<Record>(fop, k, D, t0 + we, source, 1, t0 + w);
  }
}

// Both arms leave grid point (i0, j0) at t0 and move without waiting until blocked, until they
// reach a grid point together, or until one of them reaches its end.
template <bool Record>
void CoordinationSolver::ray(int i0, int j0, double t0, int source) {
  if (i0 >= n_ || j0 >= m_) return;
  int ka = i0 + 1, lb = j0 + 1;  // the operations in progress
  const double xb = x_[static_cast<std::size_t>(i0)], yb = y_[static_cast<std::size_t>(j0)];
  for (;;) {
    const double sa = x_[static_cast<std::size_t>(ka - 1)] - xb,
                 ea = x_[static_cast<std::size_t>(ka)] - xb;
    const double sb = y_[static_cast<std::size_t>(lb - 1)] - yb,
                 fb = y_[static_cast<std::size_t>(lb)] - yb;
    const std::uint8_t here = mask_[ka * stride_ + lb];
    if (sa < fb && sb < ea && (here & kOO)) return;
    if (ea < fb) {  // A reaches point ka during B's op lb
      if (here & kPO) {
        if (sb < ea) return;  // A cannot even pass through
      } else {
        follower_stop<Record, false>(i0, j0, t0, source, lb, sb, fb, ka, ea, true);
      }
      if (ka == n_) return;
      ++ka;
    } else if (fb < ea) {  // B reaches point lb during A's op ka
      if (here & kOP) {
        if (sa < fb) return;
      } else {
        follower_stop<Record, true>(i0, j0, t0, source, ka, sa, ea, lb, fb, true);
      }
      if (lb == m_) return;
      ++lb;
    } else {  // both arrive together; zero-duration ops after them happen at the same instant
      int ka2 = ka, lb2 = lb;
      while (ka2 < n_ && x_[static_cast<std::size_t>(ka2 + 1)] == x_[static_cast<std::size_t>(ka)])
        ++ka2;
      while (lb2 < m_ && y_[static_cast<std::size_t>(lb2 + 1)] == y_[static_cast<std::size_t>(lb)])
        ++lb2;
      for (int k = ka; k <= ka2; ++k)
        for (int l = lb; l <= lb2; ++l) relax<Record>(k, l, D, t0 + ea, source, 0, 0.0);
      return;
    }
  }
}

template <bool Record>
double CoordinationSolver::run(double bound) {
  limit_ = bound;
  pruned_ = false;
  if (++gen_ == 0) {  // the stamps wrapped around: forget them all
    std::fill(stamp_.begin(), stamp_.end(), 0u);
    gen_ = 1;
  }
  std::fill(reached_.begin(), reached_.end(), 0ULL);
  relax<Record>(0, 0, D, 0.0, -1, 0, 0.0);  // both at their start points at 0, both "arrived"
  if constexpr (Record) pred_[D] = Pred{-1, 0, 0.0};
  // Reached grid points in index order (every piece increases i or j, so a point is final when
  // its turn comes); a row's bits can still grow while the row is scanned.
  for (int i = 0; i <= n_; ++i) {
    if (stop_ && i % 16 == 0 && stop_->should_stop()) {
      stopped_ = true;
      return kInf;
    }
    const std::uint64_t* row = &reached_[static_cast<std::size_t>(i) * row_words_];
    for (std::size_t w = 0; w < row_words_; ++w) {
      std::uint64_t done = 0;  // bits of this word already processed
      while (const std::uint64_t todo = row[w] & ~done) {
        const int bit = std::countr_zero(todo);
        done |= todo & (~todo + 1);  // the lowest pending bit
        const int j = static_cast<int>(w * 64) + bit;
        const int cell = i * stride_ + j;
        const double* t = &time_[static_cast<std::size_t>(cell * kModes)];
        const double td = t[D];
        const double th = std::min(t[H], td), tv = std::min(t[V], td);
        double best = td;
        int best_mode = D;
        for (int mode = 0; mode < kModes; ++mode) {
          const double tm = t[mode];
          if (!(tm < kInf)) continue;
          // A mode is useful only when it is earlier than every less restricted one.
          if (mode == H && !(tm < td)) continue;
          if (mode == V && !(tm < td)) continue;
          if (mode == Hm && !(tm < th)) continue;
          if (mode == Vm && !(tm < tv)) continue;
          steps<Record>(i, j, mode, tm, cell * kModes + mode);
          if (tm < best) best = tm, best_mode = mode;
        }
        if (!(best < kInf)) continue;
        // Pieces in which one arm keeps waiting here while the other starts its next op.
        if (i < n_ && j < m_) {
          int mb = D;  // B keeps waiting: any mode but Hm
          for (int mode : {H, V, Vm})
            if (t[mode] < t[mb]) mb = mode;
          const double ta = x_[static_cast<std::size_t>(i + 1)] - x_[static_cast<std::size_t>(i)];
          if (t[mb] < kInf && ta > 0)
            follower_stop<Record, true>(i, j, t[mb], cell * kModes + mb, i + 1, 0.0, ta, j, 0.0,
                                        false);
          int ma = D;  // A keeps waiting: any mode but Vm
          for (int mode : {V, H, Hm})
            if (t[mode] < t[ma]) ma = mode;
          const double tb = y_[static_cast<std::size_t>(j + 1)] - y_[static_cast<std::size_t>(j)];
          if (t[ma] < kInf && tb > 0)
            follower_stop<Record, false>(i, j, t[ma], cell * kModes + ma, j + 1, 0.0, tb, i, 0.0,
                                         false);
        }
        // A ray that starts with a zero-duration op is the ray of the next grid point (same line,
        // same instant) plus that point's own waits; skip it once that point is reached as early
        // in a mode that lets the arm which did the zero op wait there.
        if (i < n_ && x_[static_cast<std::size_t>(i + 1)] == x_[static_cast<std::size_t>(i)]) {
          const int u = cell + stride_;
          if (std::min({peek(u, D), peek(u, H), peek(u, Hm)}) <= best) continue;
        }
        if (j < m_ && y_[static_cast<std::size_t>(j + 1)] == y_[static_cast<std::size_t>(j)]) {
          const int u = cell + 1;
          if (std::min({peek(u, D), peek(u, V), peek(u, Vm)}) <= best) continue;
        }
        ray<Record>(i, j, best, cell * kModes + best_mode);
      }
    }
  }
  if (mask_[n_ * stride_ + m_] & kPP) return kInf;
  const int last = n_ * stride_ + m_;
  return std::min({peek(last, D), peek(last, H), peek(last, V)});
}

void CoordinationSolver::setup(const TimedEventProblem& p) {
  n_ = p.n();
  m_ = p.m();
  stride_ = m_ + 1;
  mask_ = p.mask_matrix().data();
  x_.resize(static_cast<std::size_t>(n_ + 1));
  y_.resize(static_cast<std::size_t>(m_ + 1));
  x_[0] = y_[0] = 0.0;
  for (int i = 1; i <= n_; ++i)
    x_[static_cast<std::size_t>(i)] = x_[static_cast<std::size_t>(i - 1)] + p.a(i);
  for (int j = 1; j <= m_; ++j)
    y_[static_cast<std::size_t>(j)] = y_[static_cast<std::size_t>(j - 1)] + p.b(j);
  const auto cells = static_cast<std::size_t>((n_ + 1) * stride_);
  time_.reserve(cells * kModes);
  pred_.reserve(cells * kModes);
  last_b_.assign(static_cast<std::size_t>(n_ + 2), -1);
  last_a_.assign(static_cast<std::size_t>(m_ + 2), -1);
  for (const auto* list : {&p.conflicts().op_op, &p.conflicts().point_op, &p.conflicts().op_point,
                           &p.conflicts().point_point})
    for (const ConflictPair& c : *list) {
      auto& lb = last_b_[static_cast<std::size_t>(c.i)];
      auto& la = last_a_[static_cast<std::size_t>(c.j)];
      lb = std::max(lb, c.j);
      la = std::max(la, c.i);
    }
  // Stamps of earlier runs are all below the next run's generation, whatever the shape was.
  if (stamp_.size() < cells) stamp_.resize(cells, 0u);
  row_words_ = static_cast<std::size_t>(m_ + 1 + 63) / 64;
  reached_.resize(static_cast<std::size_t>(n_ + 1) * row_words_);
}

// Runs with a growing bound until one is exact (see the header and exact_timing.md 2.1).
template <bool Record>
double CoordinationSolver::solve_bounded(const TimedEventProblem& p, double cutoff) {
  setup(p);
  stopped_ = false;
  const double xn = x_[static_cast<std::size_t>(n_)], ym = y_[static_cast<std::size_t>(m_)];
  const double lb = std::max(xn, ym), horizon = xn + ym;
  // Slack for rounding in f: a state of an optimal path has f <= opt up to a few ulps.
  const double slack = 1e-9 * std::max(1.0, horizon);
  if (cutoff + slack < lb) return kInf;  // no schedule is shorter than the longer chain
  double best = kInf;  // best makespan found by a pruned run (a feasible schedule)
  double step = kBoundStep * lb;
  double target = lb;
  for (int runs = 1;; ++runs) {
    // A run bounded by the cutoff decides: its result is the optimum (<= cutoff + slack) or
    // +infinity (the optimum is above the cutoff).
    const bool capped = !(target < cutoff);
    if (capped) target = cutoff;
    // Unbounded from the horizon on, and after a few runs (also guards against a result that
    // rounding puts an ulp above a bound equal to it).
    const bool last = !capped && (!(target < horizon) || runs >= kMaxBoundedRuns);
    const double mk = run<Record>(last ? kInf : target + slack);
    if (stopped_) return kInf;
    if (!pruned_ || mk <= target || last || capped) return mk;
    best = std::min(best, mk);
    target = std::min(best, lb + step);
    step *= kBoundGrowth;
  }
}

double CoordinationSolver::makespan(const TimedEventProblem& problem, double cutoff) {
  return solve_bounded<false>(problem, cutoff);
}

TimedEventSchedule CoordinationSolver::solve(const TimedEventProblem& problem) {
  TimedEventSchedule out;
  const double mk = solve_bounded<true>(problem, kInf);
  if (stopped_) {
    out.status = stop_->status_if_stopped(SolveStatus::TimeLimit);
    return out;
  }
  if (!(mk < kInf)) {
    out.status = SolveStatus::Infeasible;
    return out;
  }
  out.status = SolveStatus::Optimal;
  out.makespan = mk;
  out.start_a.assign(static_cast<std::size_t>(n_), 0.0);
  out.start_b.assign(static_cast<std::size_t>(m_), 0.0);
  const int last = n_ * stride_ + m_;
  int state = last * kModes + D;
  for (int mode : {H, V})
    if (peek(last, mode) < peek(last, state % kModes)) state = last * kModes + mode;
  while (state != D) {
    const Pred& pr = pred_[static_cast<std::size_t>(state)];
    const int cell = state / kModes, src_cell = pr.source / kModes;
    const int i = cell / stride_, j = cell % stride_, pi = src_cell / stride_,
              pj = src_cell % stride_;
    const double t0 = time_[static_cast<std::size_t>(pr.source)];
    for (int k = pi + 1; k <= i; ++k)
      out.start_a[static_cast<std::size_t>(k - 1)] =
          t0 + x_[static_cast<std::size_t>(k - 1)] - x_[static_cast<std::size_t>(pi)];
    for (int l = pj + 1; l <= j; ++l)
      out.start_b[static_cast<std::size_t>(l - 1)] =
          t0 + y_[static_cast<std::size_t>(l - 1)] - y_[static_cast<std::size_t>(pj)];
    if (pr.who == 1) out.start_a[static_cast<std::size_t>(i - 1)] = pr.release;
    if (pr.who == 2) out.start_b[static_cast<std::size_t>(j - 1)] = pr.release;
    state = pr.source;
  }
  return out;
}

TimedEventSchedule solve_timed_event_exact(const TimedEventProblem& problem,
                                           const Termination* stop) {
  CoordinationSolver solver;
  solver.set_termination(stop);
  return solver.solve(problem);
}

}  // namespace duet
