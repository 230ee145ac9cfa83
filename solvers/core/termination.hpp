#pragma once
// Composable termination conditions (after OMPL's PlannerTerminationCondition): a solver
// polls `should_stop()`; conditions combine with `||`. Wall-clock deadlines, iteration
// limits and the process-wide interrupt flag (set by SIGINT in the CLI) are provided.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>

namespace duet {

// Set by the CLI's SIGINT handler; solvers see it through `Termination::interrupted()`.
inline std::atomic<bool>& interrupt_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  // Never stops on its own.
  Termination() : fn_(std::make_shared<Fn>([] { return false; })) {}
  explicit Termination(std::function<bool()> fn) : fn_(std::make_shared<Fn>(std::move(fn))) {}

  static Termination never() { return Termination(); }
  static Termination after_seconds(double seconds) {
    if (!(seconds < 1e15)) return never();  // infinite or NaN limit: no deadline
    const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                             std::chrono::duration<double>(seconds));
    return Termination([deadline] { return Clock::now() >= deadline; });
  }
  static Termination interrupted() {
    return Termination([] { return interrupt_flag().load(std::memory_order_relaxed); });
  }
  // Stops once `count` reaches `limit`; the solver owns and increments the counter.
  static Termination after_count(const std::uint64_t* count, std::uint64_t limit) {
    return Termination([count, limit] { return *count >= limit; });
  }

  [[nodiscard]] bool should_stop() const { return (*fn_)(); }

  friend Termination operator||(const Termination& a, const Termination& b) {
    return Termination([a, b] { return a.should_stop() || b.should_stop(); });
  }

 private:
  using Fn = std::function<bool()>;
  std::shared_ptr<Fn> fn_;
};

}  // namespace duet
