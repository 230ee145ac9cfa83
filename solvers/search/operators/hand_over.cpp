// Hand over: give one of the arm's tasks that the other arm may serve to the other arm, at
// a random position.
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class HandOver final : public LocalMove {
 public:
  explicit HandOver(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "hand-over"; }
  using LocalMove::apply;

  // other: the receiving arm; i: the task's position on `arm`; q: its position on `other`.
  bool draw(const Plan& plan, int arm, Rng& rng, MoveDraw& m) const override {
    const int other = other_arm(arm, plan.arms(), rng);
    const auto& s = plan.tasks[static_cast<std::size_t>(arm)];
    const int n = static_cast<int>(s.size());
    if (n < 1) return false;
    const int i = rng.index(n);
    if (!instance_.serves(other, s[static_cast<std::size_t>(i)])) return false;
    const int q =
        rng.index(static_cast<int>(plan.tasks[static_cast<std::size_t>(other)].size()) + 1);
    m.arm = arm, m.other = other, m.i = static_cast<std::size_t>(i),
    m.q = static_cast<std::size_t>(q);
    return true;
  }

  void evaluate(const Plan& plan, const MoveDraw& m, ArmTimes& busy) const override {
    const auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    const auto& o = plan.tasks[static_cast<std::size_t>(m.other)];
    busy[static_cast<std::size_t>(m.arm)] -= removal_cost(instance_, m.arm, s, m.i);
    busy[static_cast<std::size_t>(m.other)] += insertion_cost(instance_, m.other, o, m.q, s[m.i]);
  }

  void apply(Plan& plan, const MoveDraw& m) const override {
    auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    auto& o = plan.tasks[static_cast<std::size_t>(m.other)];
    const int t = s[m.i];
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(m.i));
    o.insert(o.begin() + static_cast<std::ptrdiff_t>(m.q), t);
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<LocalMove> make_hand_over(const Instance& instance) {
  return std::make_unique<HandOver>(instance);
}

}  // namespace duet
