// Exchange: swap a task of the arm with a task of the other arm, when each arm may serve
// the other's task.
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Exchange final : public LocalMove {
 public:
  explicit Exchange(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "exchange"; }
  using LocalMove::apply;

  // other: the second arm; i: the position on `arm`; j: the position on `other`.
  bool draw(const Plan& plan, int arm, Rng& rng, MoveDraw& m) const override {
    const int other = other_arm(arm, plan.arms(), rng);
    const auto& s = plan.tasks[static_cast<std::size_t>(arm)];
    const auto& o = plan.tasks[static_cast<std::size_t>(other)];
    const int n = static_cast<int>(s.size());
    if (n < 1 || o.empty()) return false;
    const auto i = static_cast<std::size_t>(rng.index(n));
    const auto j = static_cast<std::size_t>(rng.index(static_cast<int>(o.size())));
    if (!instance_.serves(other, s[i]) || !instance_.serves(arm, o[j])) return false;
    m.arm = arm, m.other = other, m.i = i, m.j = j;
    return true;
  }

  void evaluate(const Plan& plan, const MoveDraw& m, ArmTimes& busy) const override {
    const auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    const auto& o = plan.tasks[static_cast<std::size_t>(m.other)];
    // Each arm: the edges into and out of the changed position, and the task's work.
    auto local = [&](int a, const auto& seq, std::size_t q) {
      return edge_time(instance_, a, seq, q) + edge_time(instance_, a, seq, q + 1) +
             instance_.tasks()[static_cast<std::size_t>(seq[q])].work.value();
    };
    double& ba = busy[static_cast<std::size_t>(m.arm)];
    double& bo = busy[static_cast<std::size_t>(m.other)];
    ba -= local(m.arm, s, m.i);
    bo -= local(m.other, o, m.j);
    ba += local(m.arm, Replaced{s, m.i, o[m.j]}, m.i);
    bo += local(m.other, Replaced{o, m.j, s[m.i]}, m.j);
  }

  void apply(Plan& plan, const MoveDraw& m) const override {
    std::swap(plan.tasks[static_cast<std::size_t>(m.arm)][m.i],
              plan.tasks[static_cast<std::size_t>(m.other)][m.j]);
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<LocalMove> make_exchange(const Instance& instance) {
  return std::make_unique<Exchange>(instance);
}

}  // namespace duet
