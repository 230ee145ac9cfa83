// Exchange: swap a task of the arm with a task of the other arm, when each arm may serve
// the other's task.
#include <memory>
#include <utility>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Exchange final : public Operator {
 public:
  explicit Exchange(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "exchange"; }

  bool apply(Plan& plan, int arm, ArmTimes& busy, Rng& rng) const override {
    const int other = other_arm(arm, plan.arms(), rng);
    auto& s = plan.tasks[static_cast<std::size_t>(arm)];
    auto& o = plan.tasks[static_cast<std::size_t>(other)];
    const int n = static_cast<int>(s.size());
    if (n < 1 || o.empty()) return false;
    const auto i = static_cast<std::size_t>(rng.index(n));
    const auto j = static_cast<std::size_t>(rng.index(static_cast<int>(o.size())));
    if (!instance_.serves(other, s[i]) || !instance_.serves(arm, o[j])) return false;
    // Each arm: the edges into and out of the changed position, and the task's work.
    auto local = [&](int a, const std::vector<int>& seq, std::size_t q) {
      return edge_time(instance_, a, seq, q) + edge_time(instance_, a, seq, q + 1) +
             instance_.tasks()[static_cast<std::size_t>(seq[q])].work.value();
    };
    busy[static_cast<std::size_t>(arm)] -= local(arm, s, i);
    busy[static_cast<std::size_t>(other)] -= local(other, o, j);
    std::swap(s[i], o[j]);
    busy[static_cast<std::size_t>(arm)] += local(arm, s, i);
    busy[static_cast<std::size_t>(other)] += local(other, o, j);
    return true;
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<Operator> make_exchange(const Instance& instance) {
  return std::make_unique<Exchange>(instance);
}

}  // namespace duet
