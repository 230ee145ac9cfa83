// Reverse (2-opt within the arm): reverse a segment of the arm's sequence.
#include <algorithm>
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Reverse final : public LocalMove {
 public:
  explicit Reverse(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "reverse"; }
  using LocalMove::apply;

  // i < j: the segment's first and last positions.
  bool draw(const Plan& plan, int arm, Rng& rng, MoveDraw& m) const override {
    const int n = static_cast<int>(plan.tasks[static_cast<std::size_t>(arm)].size());
    if (n < 3) return false;
    int i = rng.index(n), j = rng.index(n);
    if (i > j) std::swap(i, j);
    if (j - i < 1) return false;
    m.arm = arm, m.i = static_cast<std::size_t>(i), m.j = static_cast<std::size_t>(j);
    return true;
  }

  void evaluate(const Plan& plan, const MoveDraw& m, ArmTimes& busy) const override {
    const auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    // Travel times are symmetric: only the segment's two outer edges change.
    auto edges = [&](const auto& seq) {
      return edge_time(instance_, m.arm, seq, m.i) + edge_time(instance_, m.arm, seq, m.j + 1);
    };
    double& b = busy[static_cast<std::size_t>(m.arm)];
    b -= edges(s);
    b += edges(Reversed{s, m.i, m.j});
  }

  void apply(Plan& plan, const MoveDraw& m) const override {
    auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    std::reverse(s.begin() + static_cast<std::ptrdiff_t>(m.i),
                 s.begin() + static_cast<std::ptrdiff_t>(m.j) + 1);
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<LocalMove> make_reverse(const Instance& instance) {
  return std::make_unique<Reverse>(instance);
}

}  // namespace duet
