// Hand over: give one of the arm's tasks that the other arm may serve to the other arm, at
// a random position.
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class HandOver final : public Operator {
 public:
  explicit HandOver(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "hand-over"; }

  bool apply(Plan& plan, int arm, ArmTimes& busy, Rng& rng) const override {
    const int other = other_arm(arm, plan.arms(), rng);
    auto& s = plan.tasks[static_cast<std::size_t>(arm)];
    auto& o = plan.tasks[static_cast<std::size_t>(other)];
    const int n = static_cast<int>(s.size());
    if (n < 1) return false;
    const int i = rng.index(n);
    const int t = s[static_cast<std::size_t>(i)];
    if (!instance_.serves(other, t)) return false;
    busy[static_cast<std::size_t>(arm)] -=
        removal_cost(instance_, arm, s, static_cast<std::size_t>(i));
    s.erase(s.begin() + i);
    const int q = rng.index(static_cast<int>(o.size()) + 1);
    busy[static_cast<std::size_t>(other)] +=
        insertion_cost(instance_, other, o, static_cast<std::size_t>(q), t);
    o.insert(o.begin() + q, t);
    return true;
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<Operator> make_hand_over(const Instance& instance) {
  return std::make_unique<HandOver>(instance);
}

}  // namespace duet
