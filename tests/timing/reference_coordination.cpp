// The exact coordination solver as it was before the bound pruning, kept verbatim as the
// reference the tests compare the pruned solver with (on problems too large for brute force).
#include "tests/timing/reference_coordination.hpp"

#include <algorithm>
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

namespace {

// The algorithm before the bound pruning, kept verbatim as the reference of the tests
// (reference_makespan): every grid state processed, no bound.
class ReferenceCoordinationSolver {
 public:
  double makespan(const TimedEventProblem& problem) { return run<false>(problem); }

 private:
  struct Pred {
    std::int32_t source = -1;
    std::int8_t who = 0;
    double release = 0.0;
  };
  static constexpr int kModes = 5;

  template <bool Record>
  double run(const TimedEventProblem& problem);
  template <bool Record>
  void relax(int cell, int mode, double t, int source, int who, double release);
  template <bool Record>
  void steps(int i, int j, int mode, double t, int source);
  template <bool Record>
  void ray(int i0, int j0, double t0, int source);
  template <bool Record, bool FollowerB>
  void follower_stop(int i0, int j0, double t0, int source, int lop, double rs, double re,
                     int fpoint, double rq, bool allow_t2);

  int n_ = 0, m_ = 0, stride_ = 1;
  const std::uint8_t* mask_ = nullptr;
  std::vector<double> x_, y_;
  std::vector<double> time_;
  std::vector<Pred> pred_;
};

template <bool Record>
void ReferenceCoordinationSolver::relax(int cell, int mode, double t, int source, int who,
                                        double release) {
  const auto idx = static_cast<std::size_t>(cell * kModes + mode);
  if (t < time_[idx]) {
    time_[idx] = t;
    if constexpr (Record) pred_[idx] = Pred{source, static_cast<std::int8_t>(who), release};
  }
}

// One operation of one arm while the other stays at its point.
template <bool Record>
void ReferenceCoordinationSolver::steps(int i, int j, int mode, double t, int source) {
  const bool anow = a_now(mode), bnow = b_now(mode);
  if (i < n_) {  // A performs op i+1, B stays at point j
    const double a = x_[static_cast<std::size_t>(i + 1)] - x_[static_cast<std::size_t>(i)];
    const bool zero = a == 0.0;
    bool ok = zero || mode != Hm;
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
      relax<Record>(cell, m2, t + a, source, 0, 0.0);
    }
  }
  if (j < m_) {  // B performs op j+1, A stays at point i
    const double b = y_[static_cast<std::size_t>(j + 1)] - y_[static_cast<std::size_t>(j)];
    const bool zero = b == 0.0;
    bool ok = zero || mode != Vm;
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
      relax<Record>(cell, m2, t + b, source, 0, 0.0);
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
void ReferenceCoordinationSolver::follower_stop(int i0, int j0, double t0, int source, int lop,
                                                double rs, double re, int fpoint, double rq,
                                                bool allow_t2) {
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
  if (allow_t2) {
    const int cell = cell_of(lop, fpoint);
    const int mode = (at(lop, fpoint) & kPP) ? (FollowerB ? Hm : Vm) : (FollowerB ? H : V);
    relax<Record>(cell, mode, t0 + re, source, 0, 0.0);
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
    if (!(t0 + we < time_[static_cast<std::size_t>(cell_of(k, fop) * kModes + D)])) continue;
    bool ok = !(rs < we && w < re && (at(lop, fop) & kOO));
    for (int p = lop; ok && p < k; ++p) {  // leader points passed strictly inside the op
      const double tp = lrel(p);
      if (w < tp && tp < we && (at(p, fop) & lpoint_fop)) ok = false;
      const double s2 = tp, e2 = lrel(p + 1);  // leader's op p+1
      if (ok && s2 < we && w < e2 && (at(p + 1, fop) & kOO)) ok = false;
    }
    if (!ok) continue;
    relax<Record>(cell_of(k, fop), D, t0 + we, source, FollowerB ? 2 : 1, t0 + w);
  }
}

// Both arms leave grid point (i0, j0) at t0 and move without waiting until blocked, until they
// reach a grid point together, or until one of them reaches its end.
template <bool Record>
void ReferenceCoordinationSolver::ray(int i0, int j0, double t0, int source) {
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
        for (int l = lb; l <= lb2; ++l) relax<Record>(k * stride_ + l, D, t0 + ea, source, 0, 0.0);
      return;
    }
  }
}

template <bool Record>
double ReferenceCoordinationSolver::run(const TimedEventProblem& p) {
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
  const auto states = static_cast<std::size_t>((n_ + 1) * stride_ * kModes);
  time_.assign(states, kInf);
  if constexpr (Record) pred_.resize(states);
  time_[D] = 0.0;  // both at their start points at time 0, both "arrived" at 0
  if constexpr (Record) pred_[D] = Pred{};
  for (int i = 0; i <= n_; ++i) {
    for (int j = 0; j <= m_; ++j) {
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
        const double* u = &time_[static_cast<std::size_t>((cell + stride_) * kModes)];
        if (std::min({u[D], u[H], u[Hm]}) <= best) continue;
      }
      if (j < m_ && y_[static_cast<std::size_t>(j + 1)] == y_[static_cast<std::size_t>(j)]) {
        const double* u = &time_[static_cast<std::size_t>((cell + 1) * kModes)];
        if (std::min({u[D], u[V], u[Vm]}) <= best) continue;
      }
      ray<Record>(i, j, best, cell * kModes + best_mode);
    }
  }
  if (mask_[n_ * stride_ + m_] & kPP) return kInf;
  const double* t = &time_[static_cast<std::size_t>((n_ * stride_ + m_) * kModes)];
  return std::min({t[D], t[H], t[V]});
}

}  // namespace

double reference_makespan(const TimedEventProblem& problem) {
  ReferenceCoordinationSolver solver;
  return solver.makespan(problem);
}

}  // namespace duet
