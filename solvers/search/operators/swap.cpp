// Swap: exchange two tasks of the arm.
#include <algorithm>
#include <memory>
#include <utility>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Swap final : public Operator {
 public:
  explicit Swap(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "swap"; }

  bool apply(Plan& plan, int arm, ArmTimes& busy, Rng& rng) const override {
    auto& s = plan.tasks[static_cast<std::size_t>(arm)];
    const int n = static_cast<int>(s.size());
    if (n < 2) return false;
    const int i = rng.index(n), j = rng.index(n);
    if (i == j) return false;
    // The edges into and out of both positions; adjacent positions share one.
    const auto lo = static_cast<std::size_t>(std::min(i, j));
    const auto hi = static_cast<std::size_t>(std::max(i, j));
    auto edges = [&] {
      double e = edge_time(instance_, arm, s, lo) + edge_time(instance_, arm, s, lo + 1) +
                 edge_time(instance_, arm, s, hi + 1);
      if (hi > lo + 1) e += edge_time(instance_, arm, s, hi);
      return e;
    };
    double& b = busy[static_cast<std::size_t>(arm)];
    b -= edges();
    std::swap(s[static_cast<std::size_t>(i)], s[static_cast<std::size_t>(j)]);
    b += edges();
    return true;
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<Operator> make_swap(const Instance& instance) {
  return std::make_unique<Swap>(instance);
}

}  // namespace duet
