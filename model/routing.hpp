#pragma once
// The collision-free relaxation of the cell: min-max multi-vehicle routing.
//
// K vehicles, n tasks. Vehicle k has its own symmetric travel-time matrix over its depot
// and the tasks: node 0 = the vehicle's depot, node i (1..n) = task i-1. A task may be
// served only by its eligible vehicles and adds its work time to the vehicle that serves
// it. A vehicle's time = its closed tour from the depot through its tasks + their work
// times (0 for a vehicle without tasks); the makespan is the largest vehicle time. Every
// task is served by exactly one eligible vehicle. Matrices need not be metric.
#include <string>
#include <vector>

namespace duet {

struct VehicleData {
  // (n+1)x(n+1), row/column 0 = this vehicle's depot, i = task i-1. Symmetric (up to
  // 1e-9 relative), finite, >= 0; the diagonal is ignored.
  std::vector<std::vector<double>> travel;
  // n entries; empty means "every task".
  std::vector<bool> eligible;
};

class RoutingProblem {
 public:
  // Validates and throws std::invalid_argument with a one-line message on: no vehicle,
  // a matrix of the wrong size or with a negative / non-finite / asymmetric entry, an
  // eligibility list of the wrong size, a task no vehicle may serve, a negative or
  // non-finite work time, or `identical` set while the vehicles differ. `identical`
  // (every vehicle has the same matrix and eligibility) lets solvers break symmetry.
  RoutingProblem(std::vector<VehicleData> vehicles, std::vector<double> work, bool identical);

  [[nodiscard]] int num_tasks() const { return static_cast<int>(work_.size()); }
  [[nodiscard]] int num_vehicles() const { return static_cast<int>(vehicles_.size()); }
  [[nodiscard]] bool identical() const { return identical_; }
  // Travel time of vehicle k between nodes a and b (0 = depot, i = task i-1).
  [[nodiscard]] double travel(int k, int a, int b) const {
    return vehicles_[static_cast<std::size_t>(k)]
        .travel[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)];
  }
  [[nodiscard]] bool eligible(int k, int task) const {
    return vehicles_[static_cast<std::size_t>(k)].eligible[static_cast<std::size_t>(task)];
  }
  [[nodiscard]] double work(int task) const { return work_[static_cast<std::size_t>(task)]; }
  [[nodiscard]] const VehicleData& vehicle(int k) const {
    return vehicles_[static_cast<std::size_t>(k)];
  }

 private:
  std::vector<VehicleData> vehicles_;
  std::vector<double> work_;
  bool identical_;
};

// One tour per vehicle: the tasks (0-based) in visiting order, depot implicit at both ends.
struct RoutingSolution {
  std::vector<std::vector<int>> tours;
};

struct RoutingEvaluation {
  double makespan = 0.0;
  std::vector<double> vehicle_times;  // tour + work, per vehicle
};

// Time of vehicle k driving `tour` (travel in the driven direction + work times).
double vehicle_time(const RoutingProblem& p, int k, const std::vector<int>& tour);

// Re-evaluates a solution from scratch; throws std::invalid_argument if it is not a valid
// solution (wrong number of tours, a task missing, repeated, out of range or served by an
// ineligible vehicle).
RoutingEvaluation evaluate(const RoutingProblem& p, const RoutingSolution& s);

}  // namespace duet
