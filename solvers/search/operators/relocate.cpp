// Relocate: move one task of the arm to another position of the same arm.
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Relocate final : public Operator {
 public:
  explicit Relocate(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "relocate"; }

  bool apply(Plan& plan, int arm, ArmTimes& busy, Rng& rng) const override {
    auto& s = plan.tasks[static_cast<std::size_t>(arm)];
    const int n = static_cast<int>(s.size());
    if (n < 2) return false;
    const int i = rng.index(n), j = rng.index(n);
    if (i == j) return false;
    const int t = s[static_cast<std::size_t>(i)];
    double& b = busy[static_cast<std::size_t>(arm)];
    b -= removal_cost(instance_, arm, s, static_cast<std::size_t>(i));
    s.erase(s.begin() + i);
    b += insertion_cost(instance_, arm, s, static_cast<std::size_t>(j), t);
    s.insert(s.begin() + j, t);
    return true;
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<Operator> make_relocate(const Instance& instance) {
  return std::make_unique<Relocate>(instance);
}

}  // namespace duet
