#include "solvers/common/crossover.hpp"

#include <algorithm>

namespace duet {

Plan order_crossover(const Instance& instance, const Plan& x, const Plan& y, Rng& rng) {
  std::vector<char> used(static_cast<std::size_t>(instance.num_tasks()), 0);
  const int arms = x.arms();
  std::vector<std::pair<int, int>> cut(static_cast<std::size_t>(arms));
  for (int a = 0; a < arms; ++a) {
    const int n = static_cast<int>(x.tasks[a].size());
    if (n == 0) continue;
    int i = rng.index(n), j = rng.index(n);
    if (i > j) std::swap(i, j);
    cut[a] = {i, j + 1};
    for (int k = i; k <= j; ++k) used[x.tasks[a][k]] = 1;
  }
  Plan child(arms);
  for (int a = 0; a < arms; ++a) {
    std::vector<int> fill;
    const auto& ys = y.tasks[a];
    const std::size_t n = ys.size();
    const std::size_t from = n ? static_cast<std::size_t>(cut[a].second) % n : 0;
    for (std::size_t k = 0; k < n; ++k) {
      const int t = ys[(from + k) % n];
      if (!used[t]) fill.push_back(t);
    }
    const auto& keep = x.tasks[a];
    auto& out = child.tasks[a];
    // The kept segment stays at its position when the child is long enough; the filled
    // tasks wrap around it.
    const std::size_t head = std::min(fill.size(), static_cast<std::size_t>(cut[a].first));
    out.insert(out.end(), fill.begin(), fill.begin() + static_cast<std::ptrdiff_t>(head));
    out.insert(out.end(), keep.begin() + cut[a].first, keep.begin() + cut[a].second);
    out.insert(out.end(), fill.begin() + static_cast<std::ptrdiff_t>(head), fill.end());
  }
  return child;
}

}  // namespace duet
