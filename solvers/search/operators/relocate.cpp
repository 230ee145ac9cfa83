// Relocate: move one task of the arm to another position of the same arm.
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Relocate final : public LocalMove {
 public:
  explicit Relocate(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "relocate"; }
  using LocalMove::apply;

  // i: the task's position; j: its position once moved.
  bool draw(const Plan& plan, int arm, Rng& rng, MoveDraw& m) const override {
    return draw_two_positions(plan, arm, rng, m);
  }

  void evaluate(const Plan& plan, const MoveDraw& m, ArmTimes& busy) const override {
    const auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    double& b = busy[static_cast<std::size_t>(m.arm)];
    b -= removal_cost(instance_, m.arm, s, m.i);
    b += insertion_cost(instance_, m.arm, Removed{s, m.i}, m.j, s[m.i]);
  }

  void apply(Plan& plan, const MoveDraw& m) const override {
    auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    const int t = s[m.i];
    s.erase(s.begin() + static_cast<std::ptrdiff_t>(m.i));
    s.insert(s.begin() + static_cast<std::ptrdiff_t>(m.j), t);
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<LocalMove> make_relocate(const Instance& instance) {
  return std::make_unique<Relocate>(instance);
}

}  // namespace duet
