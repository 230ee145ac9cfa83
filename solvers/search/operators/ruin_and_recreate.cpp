// Ruin and recreate (Schrimpf et al. 2000): remove a few tasks that lie close together
// (where the arms compete), then put each back where it raises the longer arm's busy time
// least (collision-blind; the local search that follows times it exactly). Acts on both
// arms: the drawn arm is not used.
#include <algorithm>
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/registry.hpp"

namespace duet {
namespace {

class RuinAndRecreate final : public Operator {
 public:
  RuinAndRecreate(const Instance& instance, const RuinOptions& options)
      : instance_(instance), options_(options) {}
  [[nodiscard]] std::string_view name() const override { return "ruin-and-recreate"; }

  bool apply(Plan& plan, int /*arm*/, ArmTimes& busy, Rng& rng) const override {
    const auto& tasks = instance_.tasks();
    const int n = instance_.num_tasks();
    const int k = options_.min_tasks + rng.index(std::max(1, n / options_.divisor));
    const Vec2 centre = tasks[static_cast<std::size_t>(rng.index(n))].point;
    std::vector<int> order(static_cast<std::size_t>(n));
    for (int t = 0; t < n; ++t) order[static_cast<std::size_t>(t)] = t;
    std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
      return (tasks[static_cast<std::size_t>(x)].point - centre).squaredNorm() <
             (tasks[static_cast<std::size_t>(y)].point - centre).squaredNorm();
    });
    order.resize(static_cast<std::size_t>(std::min(k, n)));
    for (auto& s : plan.tasks)
      std::erase_if(s,
                    [&](int t) { return std::find(order.begin(), order.end(), t) != order.end(); });
    rng.shuffle(order.begin(), order.end());
    const int arms = plan.arms();
    for (int a = 0; a < arms; ++a)
      busy[static_cast<std::size_t>(a)] =
          arm_busy_time(instance_, a, plan.tasks[static_cast<std::size_t>(a)]);
    const double eps = options_.epsilon;
    for (const int t : order) {
      int best_arm = -1;
      std::size_t best_q = 0;
      double best_max = 0, best_add = 0;
      for (int a = 0; a < arms; ++a) {
        if (!instance_.serves(a, t)) continue;
        const auto& s = plan.tasks[static_cast<std::size_t>(a)];
        for (std::size_t q = 0; q <= s.size(); ++q) {
          const double add = insertion_cost(instance_, a, s, q, t);
          const double mx = std::max(busy[static_cast<std::size_t>(a)] + add, busy.max_except(a));
          if (best_arm < 0 || mx < best_max - eps || (mx <= best_max + eps && add < best_add)) {
            best_arm = a, best_q = q, best_max = mx, best_add = add;
          }
        }
      }
      auto& s = plan.tasks[static_cast<std::size_t>(best_arm)];  // every task has an arm
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(best_q), t);
      busy[static_cast<std::size_t>(best_arm)] += best_add;
    }
    return true;
  }

 private:
  const Instance& instance_;
  RuinOptions options_;
};

}  // namespace

std::unique_ptr<Operator> make_ruin_and_recreate(const Instance& instance,
                                                 const RuinOptions& options) {
  return std::make_unique<RuinAndRecreate>(instance, options);
}

}  // namespace duet
