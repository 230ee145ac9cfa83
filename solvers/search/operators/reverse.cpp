// Reverse (2-opt within the arm): reverse a segment of the arm's sequence.
#include <algorithm>
#include <memory>
#include <utility>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Reverse final : public Operator {
 public:
  explicit Reverse(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "reverse"; }

  bool apply(Plan& plan, int arm, ArmTimes& busy, Rng& rng) const override {
    auto& s = plan.tasks[static_cast<std::size_t>(arm)];
    const int n = static_cast<int>(s.size());
    if (n < 3) return false;
    int i = rng.index(n), j = rng.index(n);
    if (i > j) std::swap(i, j);
    if (j - i < 1) return false;
    // Travel times are symmetric: only the segment's two outer edges change.
    const auto first = static_cast<std::size_t>(i), after = static_cast<std::size_t>(j) + 1;
    auto edges = [&] {
      return edge_time(instance_, arm, s, first) + edge_time(instance_, arm, s, after);
    };
    double& b = busy[static_cast<std::size_t>(arm)];
    b -= edges();
    std::reverse(s.begin() + i, s.begin() + j + 1);
    b += edges();
    return true;
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<Operator> make_reverse(const Instance& instance) {
  return std::make_unique<Reverse>(instance);
}

}  // namespace duet
