// Swap: exchange two tasks of the arm.
#include <algorithm>
#include <memory>

#include "solvers/search/operators/busy_time.hpp"
#include "solvers/search/operators/operator.hpp"

namespace duet {
namespace {

class Swap final : public LocalMove {
 public:
  explicit Swap(const Instance& instance) : instance_(instance) {}
  [[nodiscard]] std::string_view name() const override { return "swap"; }
  using LocalMove::apply;

  // i, j: the two positions.
  bool draw(const Plan& plan, int arm, Rng& rng, MoveDraw& m) const override {
    return draw_two_positions(plan, arm, rng, m);
  }

  void evaluate(const Plan& plan, const MoveDraw& m, ArmTimes& busy) const override {
    const auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    // The edges into and out of both positions; adjacent positions share one.
    const std::size_t lo = std::min(m.i, m.j), hi = std::max(m.i, m.j);
    auto edges = [&](const auto& seq) {
      double e = edge_time(instance_, m.arm, seq, lo) + edge_time(instance_, m.arm, seq, lo + 1) +
                 edge_time(instance_, m.arm, seq, hi + 1);
      if (hi > lo + 1) e += edge_time(instance_, m.arm, seq, hi);
      return e;
    };
    double& b = busy[static_cast<std::size_t>(m.arm)];
    b -= edges(s);
    b += edges(Swapped{s, m.i, m.j});
  }

  void apply(Plan& plan, const MoveDraw& m) const override {
    auto& s = plan.tasks[static_cast<std::size_t>(m.arm)];
    std::swap(s[m.i], s[m.j]);
  }

 private:
  const Instance& instance_;
};

}  // namespace

std::unique_ptr<LocalMove> make_swap(const Instance& instance) {
  return std::make_unique<Swap>(instance);
}

}  // namespace duet
