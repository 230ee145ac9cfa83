#include "solvers/seed/paper_heuristic.hpp"

#include <algorithm>

namespace duet {

int PaperTiming::desynchronized() const {
  return static_cast<int>(std::count(shifted.begin(), shifted.end(), true));
}

PaperTiming partially_asynchronous(const std::array<std::vector<double>, kPaperArms>& t,
                                   const std::function<bool(int k, int pi)>& early_ok) {
  const std::size_t m = t[0].size();
  PaperTiming r;
  auto& d = r.d;
  auto& st = r.st;
  // STEP 2: Eq. (1), (2).
  for (int a = 0; a < kPaperArms; ++a) {
    d[a].resize(m);
    for (std::size_t k = 0; k < m; ++k) d[a][k] = std::max(t[0][k], t[1][k]) - t[a][k];
  }
  // Eq. (4): st_pi(k) = sum_{i<k} [t_pi(i) + d_pi(i)], recomputed where needed.
  auto start = [&](int a, std::size_t k) {
    double s = 0.0;
    for (std::size_t i = 0; i < k; ++i) s += t[a][i] + d[a][i];
    return s;
  };
  r.shifted.assign(m, false);
  // STEP 3.
  for (std::size_t k = 0; k + 1 < m; ++k) {
    const double cond = saving_condition(d[0][k], d[1][k], d[0][k + 1], d[1][k + 1]);
    if (!(cond > 0.0)) continue;
    const int pi = d[0][k] > 0.0 ? 0 : 1;  // the arm that waited at k
    const int other = 1 - pi;
    if (!early_ok(static_cast<int>(k), pi)) {
      ++r.rejected;
      continue;
    }
    r.shifted[k] = true;
    if (d[pi][k] > t[pi][k + 1]) {  // Eq. (8): the exceptional case
      ++r.exceptional;
      d[pi][k] = start(other, k + 1) - start(pi, k) - t[pi][k] - t[pi][k + 1];  // Eq. (9)
      d[pi][k + 1] = t[other][k + 1];                                           // Eq. (10)
      d[other][k] = 0.0;                                                        // Eq. (11)
      d[other][k + 1] = 0.0;
    } else {
      d[0][k] = d[1][k] = 0.0;  // Eq. (5)
      const double ea = start(0, k + 1) + t[0][k + 1];
      const double eb = start(1, k + 1) + t[1][k + 1];
      d[0][k + 1] = std::max(ea, eb) - ea;  // Eq. (6)
      d[1][k + 1] = std::max(ea, eb) - eb;  // Eq. (7)
    }
  }
  for (int a = 0; a < kPaperArms; ++a) {
    st[a].resize(m);
    for (std::size_t k = 0; k < m; ++k) st[a][k] = start(a, k);
  }
  // STEP 4.
  r.end = m == 0 ? 0.0 : std::max(st[0][m - 1] + t[0][m - 1], st[1][m - 1] + t[1][m - 1]);
  return r;
}

PaperResult paper_heuristic(const SyncEvaluator& eval, const SyncPlan& plan) {
  const StepTimes steps = eval.steps(plan);
  const ConflictRelation& rel = eval.relation();
  PaperResult out;
  out.timing = partially_asynchronous(steps.duration, [&](int k, int pi) {
    const auto kk = static_cast<std::size_t>(k);
    const ArmState early = steps.state[pi][kk + 1];
    const ArmState running = steps.state[1 - pi][kk];
    return pi == 0 ? !rel.conflict(early, running) : !rel.conflict(running, early);
  });
  out.schedule = step_schedule(eval, plan, out.timing.st);
  return out;
}

}  // namespace duet
