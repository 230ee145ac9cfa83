#pragma once
// Standalone SVG figures (duet plot):
//  - the cell from above (mm, y up): bases, every arm at home as capsules, the reach regions
//    of each arm and of two or more, every task with its id and, for a plan, each arm's tool path
//    with the step number of every visited task;
//  - the Gantt chart of a schedule: one lane per arm, moves, work and waits, the makespan;
//  - the coordination diagram of a timed-event problem (x = A's elapsed busy time, y = B's),
//    its conflicts as obstacles and, optionally, the path of a schedule.
// Elements carry classes that tests and style sheets can find: "toolpath" (one per arm),
// "task-id" (one label per task), "step", "op move", "op work", "wait", "makespan",
// "obstacle op_op" / "point_op" / "op_point" / "point_point" (one per conflict),
// "schedule-path".
#include <string>
#include <utility>
#include <vector>

#include "model/instance.hpp"
#include "model/plan.hpp"
#include "model/timed_event.hpp"
#include "viz/svg.hpp"

namespace duet::viz {

// The two arms a coordination diagram shows (x: the first, y: the second): names and colours.
struct CoordinationArms {
  std::string name_a = "A", name_b = "B";
  int index_a = 0, index_b = 1;
};

Svg cell_svg(const Instance& instance, const Plan* plan = nullptr);
Svg gantt_svg(const Instance& instance, const Schedule& schedule);
Svg coordination_svg(const TimedEventProblem& problem, const TimedEventSchedule* schedule = nullptr,
                     const CoordinationArms& arms = {});

// The same figures as complete SVG documents.
std::string cell_figure(const Instance& instance, const Plan* plan = nullptr);
std::string gantt_figure(const Instance& instance, const Schedule& schedule);
std::string coordination_figure(const TimedEventProblem& problem,
                                const TimedEventSchedule* schedule = nullptr,
                                const CoordinationArms& arms = {});
// Figures stacked top to bottom in one document (e.g. the cell above the Gantt chart).
std::string stack_figures(const std::vector<Svg>& figures);

// A line chart of best-so-far values over time, one step curve per series (duet layout's
// convergence of the proxy and of the verified makespan).
struct Series {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (seconds, value)
};
Svg convergence_svg(const std::string& title, const std::vector<Series>& series);
// The same chart with its own axes: x from `x_min`, labelled `x_label`; y labelled `y_label`.
// (duet sweep report: gap over time per method, and the performance profile.)
Svg step_chart(const std::string& title, const std::string& x_label, const std::string& y_label,
               const std::vector<Series>& series, double x_min = 0.0);
// duet layout --figure: today's cell and the chosen cell side by side (bases, reach regions,
// tool paths of their plans), the convergence chart below.
std::string layout_figure(const Instance& before, const Plan* before_plan, const Instance& after,
                          const Plan* after_plan, const std::vector<Series>& convergence);

// The schedule's path in the coordination diagram: (A's elapsed busy time, B's) at time 0
// and at every start and end of an operation, in time order, consecutive duplicates removed.
// A's elapsed busy time at wall time t is sum_i clamp(t - s_i, 0, a_i).
std::vector<std::pair<double, double>> coordination_path(const TimedEventProblem& problem,
                                                         const TimedEventSchedule& schedule);

// Which arms reach a point (duet::inverse): bit a for arm a.
int reach_mask(const Instance& instance, const Vec2& point);

}  // namespace duet::viz
