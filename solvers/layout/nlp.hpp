#pragma once
// The layout NLP with fixed sequences (papers/layout.md section 3):
//
//   min z  over the layout y (scaled into [-1, 1]), z and one epigraph variable t_m per move
//   s.t.   t_m >= T_j(dq_j(y))                 each move m of each arm, each joint j
//          z   >= sum_{m of arm a} t_m + W_a   each arm a (W_a: its tasks' work)
//          lo1 <= q1_i(y) - mount_a(y) <= hi1   each task i on arm a's tour (q1 in the arm's frame)
//          c_lo <= cos q2_i(y) <= c_hi         each task i on arm a's tour (q2 limits and reach)
//          |b_a(y) - b_b(y)|^2 >= (r_a + r_b + 2 margin)^2   each pair of arms (bases only)
//
// The IK branch of every task is the one of the incumbent layout: the elbow sign is the arm's,
// q1's multiple of 2 pi is fixed by following the incumbent's angle. T_j is the trapezoidal
// rest-to-rest time of model.md section 2 at the smoothed distance sqrt(dq^2 + eps^2): smooth
// where |dq| is near 0, and never below the true time (at most T_j(eps) above it). First
// derivatives are exact; second derivatives are left to the solver (Ipopt's limited-memory
// quasi-Newton, SLSQP's BFGS). Solver-independent: ipopt.hpp and slsqp.hpp solve it.
#include <array>
#include <vector>

#include "model/instance.hpp"
#include "model/routing.hpp"
#include "solvers/layout/layout.hpp"

namespace duet {

class FixedSequenceNlp {
 public:
  static constexpr double kDefaultEps = 1e-4;  // rad: smoothing of |dq| near 0

  // `tours`: per arm the task indices in visiting order (closed tours from home);
  // `incumbent`: the layout whose IK branches are kept. Requires return_home.
  FixedSequenceNlp(const Instance& today, const LayoutSpace& space,
                   const std::vector<std::vector<int>>& tours, const std::vector<double>& incumbent,
                   double eps = kDefaultEps);

  [[nodiscard]] int num_variables() const { return n_; }
  [[nodiscard]] int num_constraints() const { return static_cast<int>(g_lo_.size()); }
  [[nodiscard]] const std::vector<double>& x_lo() const { return x_lo_; }
  [[nodiscard]] const std::vector<double>& x_hi() const { return x_hi_; }
  [[nodiscard]] const std::vector<double>& g_lo() const { return g_lo_; }  // -inf: none
  [[nodiscard]] const std::vector<double>& g_hi() const { return g_hi_; }  // +inf: none
  // Feasible start: the incumbent layout with z and every t_m at their smoothed values.
  [[nodiscard]] std::vector<double> start() const;

  [[nodiscard]] double objective(const std::vector<double>& x) const { return x[z_index()]; }
  void objective_gradient(std::vector<double>& grad) const;
  void constraints(const std::vector<double>& x, std::vector<double>& g) const;
  // Sparse Jacobian: the same (row, column) pattern for every x.
  [[nodiscard]] const std::vector<int>& jacobian_rows() const { return jac_row_; }
  [[nodiscard]] const std::vector<int>& jacobian_cols() const { return jac_col_; }
  void jacobian(const std::vector<double>& x, std::vector<double>& values) const;

  // The layout (user units) of a point of the NLP, and the reverse.
  [[nodiscard]] std::vector<double> layout_of(const std::vector<double>& x) const;
  [[nodiscard]] std::vector<double> scaled(const std::vector<double>& layout) const;
  // max over arms of the tour's smoothed busy time at layout y: the objective's value at the
  // best z and t for that y (for tests and diagnostics).
  [[nodiscard]] double smoothed_busy(const std::vector<double>& x) const;
  [[nodiscard]] int z_index() const { return layout_size_; }

 private:
  // The constructor's two stages: each arm's tour nodes at the incumbent placement (their
  // reference angles) and the move variables; then the rows and the Jacobian's pattern.
  void build_nodes(const std::vector<std::vector<int>>& tours, const Placement& p);
  void build_rows();
  struct Node {  // a task on a tour, or home (task -1)
    int task = -1;
    // q1 = q1_ref + wrap(raw - raw_ref): the incumbent's multiple of 2 pi, kept.
    double q1_ref = 0.0, raw1_ref = 0.0;
    double q2_shift = 0.0;  // q2 = elbow * acos(c2) + q2_shift
  };
  struct Move {
    int arm = 0;
    int from = 0, to = 0;  // indices into nodes_[arm]
    int t_index = 0;       // its epigraph variable
  };
  // Joint angles of node `v` of arm `a` and their gradients in the scaled layout variables.
  // Also cos q2 by the law of cosines (|c2| > 1 out of reach) and its gradient.
  void angles(const std::vector<double>& x, int a, int v, double q[2], std::vector<double> dq[2],
              double& c2, std::vector<double>& dc2) const;
  [[nodiscard]] std::vector<double> user_layout(const std::vector<double>& x) const;
  struct NodeAngles {  // per arm, per node: (q1, q2) and their gradients
    std::vector<std::vector<std::array<double, 2>>> q;
    std::vector<std::vector<std::array<std::vector<double>, 2>>> dq;
    std::vector<std::vector<double>> c2;
    std::vector<std::vector<std::vector<double>>> dc2;
  };
  [[nodiscard]] NodeAngles node_angles(const std::vector<double>& x) const;
  [[nodiscard]] std::vector<double> start_from(const std::vector<double>& layout_part) const;
  void evaluate(const std::vector<double>& x, std::vector<double>* g,
                std::vector<double>* jac) const;

  const Instance* today_;
  const LayoutSpace* space_;
  double eps_;
  int layout_size_ = 0;
  int n_ = 0;
  std::vector<double> mid_, half_;        // layout = mid + half * y
  std::vector<std::vector<Node>> nodes_;  // per arm: home first, then the tour's tasks
  std::vector<Move> moves_;
  std::vector<double> work_;  // per arm
  std::vector<double> x_lo_, x_hi_, g_lo_, g_hi_;
  std::vector<double> incumbent_scaled_;
  [[nodiscard]] int num_arms() const { return static_cast<int>(nodes_.size()); }
  // Row blocks: moves_ x 2 joints, arms, per tour task 2 (q1, c2), then the base separation of
  // each pair of arms (a < b, in order).
  int rows_busy_ = 0, rows_limits_ = 0, row_separation_ = -1;
  std::vector<int> jac_row_, jac_col_;
};

// One arm's trapezoidal joint time at the smoothed distance s = sqrt(dq^2 + eps^2), and its
// derivative in dq.
double smoothed_joint_time(const JointDynamics& joint, double dq, double eps, double* derivative);

}  // namespace duet
