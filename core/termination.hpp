#pragma once
// Composable termination conditions (after OMPL's PlannerTerminationCondition): a solver
// polls `should_stop()`; conditions combine with `||`. Each condition says why it stops
// (`reason()`), so that a solver reports TimeLimit, IterationLimit or Interrupted as its
// status. Provided: wall-clock deadlines, iteration limits and the process-wide interrupt
// flag (set by the CLI on SIGINT and SIGTERM). A condition also knows its earliest wall-clock
// deadline, so that solvers with their own clocks (CLP, CBC) can be given the time that is left,
// and its smallest iteration limit, which the solver that counts the iterations enforces (the
// K-chain branch and bound counts nodes, the memetic search children) and reports as
// IterationLimit. Every limit of every solver is one of these: no solver takes a loose limit
// field.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <utility>

#include "core/status.hpp"

namespace duet {

// Set by the CLI's signal handler; solvers see it through `Termination::interrupted()`.
inline std::atomic<bool>& interrupt_flag() {
  static std::atomic<bool> flag{false};
  return flag;
}

enum class StopReason { None, TimeLimit, IterationLimit, Interrupted };

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  // Never stops on its own.
  Termination() : fn_(std::make_shared<Fn>([] { return StopReason::None; })) {}
  explicit Termination(std::function<StopReason()> fn) : fn_(std::make_shared<Fn>(std::move(fn))) {}

  static Termination never() { return Termination(); }
  static Termination after_seconds(double seconds) {
    if (!(seconds < 1e15)) return never();  // infinite or NaN limit: no deadline
    return at(Clock::now() +
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds)));
  }
  static Termination at(Clock::time_point deadline) {
    Termination t(
        [deadline] { return Clock::now() >= deadline ? StopReason::TimeLimit : StopReason::None; });
    t.deadline_ = deadline;
    return t;
  }
  // Stops the solver it is given to after `n` of its iterations (what an iteration is, each
  // solver says: nodes, children); it never fires when polled.
  static Termination after_iterations(std::uint64_t n) {
    Termination t;
    t.iterations_ = n;
    return t;
  }
  static Termination interrupted() {
    return Termination([] {
      return interrupt_flag().load(std::memory_order_relaxed) ? StopReason::Interrupted
                                                              : StopReason::None;
    });
  }

  [[nodiscard]] StopReason reason() const { return (*fn_)(); }
  [[nodiscard]] bool should_stop() const { return reason() != StopReason::None; }

  // The earliest wall-clock deadline of the combined conditions (none for a condition that
  // is only an interrupt or an iteration count).
  [[nodiscard]] std::optional<Clock::time_point> deadline() const { return deadline_; }
  // Seconds left until deadline(): +infinity without one, 0 once it has passed.
  [[nodiscard]] double remaining_seconds() const {
    if (!deadline_) return std::numeric_limits<double>::infinity();
    return std::max(0.0, std::chrono::duration<double>(*deadline_ - Clock::now()).count());
  }

  // The smallest iteration limit of the combined conditions (the largest integer without one).
  [[nodiscard]] std::uint64_t iteration_limit() const {
    return iterations_.value_or(std::numeric_limits<std::uint64_t>::max());
  }

  // The status of a solve that this condition stopped (`fallback` when it did not stop).
  [[nodiscard]] SolveStatus status_if_stopped(SolveStatus fallback) const {
    switch (reason()) {
      case StopReason::TimeLimit:
        return SolveStatus::TimeLimit;
      case StopReason::IterationLimit:
        return SolveStatus::IterationLimit;
      case StopReason::Interrupted:
        return SolveStatus::Interrupted;
      case StopReason::None:
        break;
    }
    return fallback;
  }

  // The first condition that stops decides the reason; an interrupt is named first.
  friend Termination operator||(const Termination& a, const Termination& b) {
    Termination t([a, b] {
      const StopReason ra = a.reason();
      if (ra == StopReason::Interrupted) return ra;
      const StopReason rb = b.reason();
      if (rb == StopReason::Interrupted || ra == StopReason::None) return rb;
      return ra;
    });
    if (a.deadline_ && b.deadline_)
      t.deadline_ = std::min(*a.deadline_, *b.deadline_);
    else
      t.deadline_ = a.deadline_ ? a.deadline_ : b.deadline_;
    if (a.iterations_ || b.iterations_)
      t.iterations_ = std::min(a.iteration_limit(), b.iteration_limit());
    return t;
  }

 private:
  using Fn = std::function<StopReason()>;
  std::shared_ptr<Fn> fn_;
  std::optional<Clock::time_point> deadline_;
  std::optional<std::uint64_t> iterations_;
};

}  // namespace duet
